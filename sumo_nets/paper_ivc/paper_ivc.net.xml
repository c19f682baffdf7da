<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,-76.00,83.30,0.00" origBoundary="0.00,-76.00,83.30,-0.00" projParameter="!"/>

    <edge id="entrance" from="outside" to="gate" priority="-1" length="20.00">
        <lane id="entrance_0" index="0" speed="13.89" length="20.00" width="3.20" shape="83.30,-74.40 63.30,-74.40"/>
    </edge>
    <edge id="exit" from="r5c20" to="gate" priority="-1" length="2.70">
        <lane id="exit_0" index="0" speed="13.89" length="2.70" width="3.20" shape="58.50,-77.60 63.30,-77.60"/>
    </edge>
    <edge id="leave" from="gate" to="outside" priority="-1" length="20.00">
        <lane id="leave_0" index="0" speed="13.89" length="20.00" width="3.20" shape="63.30,-77.60 83.30,-77.60"/>
    </edge>
    <edge id="r1.e" from="r1c1" to="r1c20" priority="-1" length="51.30">
        <lane id="r1.e_0" index="0" speed="13.89" length="51.30" width="3.20" shape="3.20,-1.60 48.10,-1.60"/>
    </edge>
    <edge id="r1.w" from="r1c20" to="r1c1" priority="-1" length="51.30">
        <lane id="r1.w_0" index="0" speed="13.89" length="51.30" width="3.20" shape="48.10,1.60 3.20,1.60"/>
    </edge>
    <edge id="r1c1.n" from="r2c1" to="r1c1" priority="-1" length="19.00">
        <lane id="r1c1.n_0" index="0" speed="13.89" length="19.00" width="3.20" shape="1.60,-11.80 1.60,-3.20"/>
    </edge>
    <edge id="r1c20.n" from="r2c20" to="r1c20" priority="-1" length="19.00">
        <lane id="r1c20.n_0" index="0" speed="13.89" length="19.00" width="3.20" shape="52.90,-11.80 52.90,-3.20"/>
    </edge>
    <edge id="r2.e" from="r2c1" to="r2c20" priority="-1" length="51.30">
        <lane id="r2.e_0" index="0" speed="13.89" length="51.30" width="3.20" shape="7.20,-20.60 44.10,-20.60"/>
    </edge>
    <edge id="r2.w" from="r2c20" to="r2c1" priority="-1" length="51.30">
        <lane id="r2.w_0" index="0" speed="13.89" length="51.30" width="3.20" shape="44.10,-17.40 7.20,-17.40"/>
    </edge>
    <edge id="r2c1.n" from="r3c1" to="r2c1" priority="-1" length="19.00">
        <lane id="r2c1.n_0" index="0" speed="13.89" length="19.00" width="3.20" shape="1.60,-30.80 1.60,-26.20"/>
    </edge>
    <edge id="r2c1.s" from="r1c1" to="r2c1" priority="-1" length="19.00">
        <lane id="r2c1.s_0" index="0" speed="13.89" length="19.00" width="3.20" shape="-1.60,-3.20 -1.60,-11.80"/>
    </edge>
    <edge id="r2c20.n" from="r3c20" to="r2c20" priority="-1" length="19.00">
        <lane id="r2c20.n_0" index="0" speed="13.89" length="19.00" width="3.20" shape="52.90,-30.80 52.90,-26.20"/>
    </edge>
    <edge id="r2c20.s" from="r1c20" to="r2c20" priority="-1" length="19.00">
        <lane id="r2c20.s_0" index="0" speed="13.89" length="19.00" width="3.20" shape="49.70,-3.20 49.70,-11.80"/>
    </edge>
    <edge id="r3.e" from="r3c1" to="r3c20" priority="-1" length="51.30">
        <lane id="r3.e_0" index="0" speed="13.89" length="51.30" width="3.20" shape="7.20,-39.60 44.10,-39.60"/>
    </edge>
    <edge id="r3.w" from="r3c20" to="r3c1" priority="-1" length="51.30">
        <lane id="r3.w_0" index="0" speed="13.89" length="51.30" width="3.20" shape="44.10,-36.40 7.20,-36.40"/>
    </edge>
    <edge id="r3c1.n" from="r4c1" to="r3c1" priority="-1" length="19.00">
        <lane id="r3c1.n_0" index="0" speed="13.89" length="19.00" width="3.20" shape="1.60,-49.80 1.60,-45.20"/>
    </edge>
    <edge id="r3c1.s" from="r2c1" to="r3c1" priority="-1" length="19.00">
        <lane id="r3c1.s_0" index="0" speed="13.89" length="19.00" width="3.20" shape="-1.60,-26.20 -1.60,-30.80"/>
    </edge>
    <edge id="r3c20.n" from="r4c20" to="r3c20" priority="-1" length="19.00">
        <lane id="r3c20.n_0" index="0" speed="13.89" length="19.00" width="3.20" shape="52.90,-49.80 52.90,-45.20"/>
    </edge>
    <edge id="r3c20.s" from="r2c20" to="r3c20" priority="-1" length="19.00">
        <lane id="r3c20.s_0" index="0" speed="13.89" length="19.00" width="3.20" shape="49.70,-26.20 49.70,-30.80"/>
    </edge>
    <edge id="r4.e" from="r4c1" to="r4c20" priority="-1" length="51.30">
        <lane id="r4.e_0" index="0" speed="13.89" length="51.30" width="3.20" shape="7.20,-58.60 44.10,-58.60"/>
    </edge>
    <edge id="r4.w" from="r4c20" to="r4c1" priority="-1" length="51.30">
        <lane id="r4.w_0" index="0" speed="13.89" length="51.30" width="3.20" shape="44.10,-55.40 7.20,-55.40"/>
    </edge>
    <edge id="r4c1.n" from="r5c1" to="r4c1" priority="-1" length="19.00">
        <lane id="r4c1.n_0" index="0" speed="13.89" length="19.00" width="3.20" shape="1.60,-72.80 1.60,-64.20"/>
    </edge>
    <edge id="r4c1.s" from="r3c1" to="r4c1" priority="-1" length="19.00">
        <lane id="r4c1.s_0" index="0" speed="13.89" length="19.00" width="3.20" shape="-1.60,-45.20 -1.60,-49.80"/>
    </edge>
    <edge id="r4c20.n" from="r5c20" to="r4c20" priority="-1" length="19.00">
        <lane id="r4c20.n_0" index="0" speed="13.89" length="19.00" width="3.20" shape="52.90,-68.80 52.90,-64.20"/>
    </edge>
    <edge id="r4c20.s" from="r3c20" to="r4c20" priority="-1" length="19.00">
        <lane id="r4c20.s_0" index="0" speed="13.89" length="19.00" width="3.20" shape="49.70,-45.20 49.70,-49.80"/>
    </edge>
    <edge id="r5.e" from="r5c1" to="r5c20" priority="-1" length="51.30">
        <lane id="r5.e_0" index="0" speed="13.89" length="51.30" width="3.20" shape="3.20,-77.60 44.10,-77.60"/>
    </edge>
    <edge id="r5.w" from="r5c20" to="r5c1" priority="-1" length="51.30">
        <lane id="r5.w_0" index="0" speed="13.89" length="51.30" width="3.20" shape="44.10,-74.40 3.20,-74.40"/>
    </edge>
    <edge id="r5c1.s" from="r4c1" to="r5c1" priority="-1" length="19.00">
        <lane id="r5c1.s_0" index="0" speed="13.89" length="19.00" width="3.20" shape="-1.60,-64.20 -1.60,-72.80"/>
    </edge>
    <edge id="r5c20.s" from="r4c20" to="r5c20" priority="-1" length="19.00">
        <lane id="r5c20.s_0" index="0" speed="13.89" length="19.00" width="3.20" shape="49.70,-64.20 49.70,-68.80"/>
    </edge>
    <edge id="r5c20.w" from="gate" to="r5c20" priority="-1" length="2.70">
        <lane id="r5c20.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="63.30,-74.40 58.50,-74.40"/>
    </edge>

    <junction id="gate" type="priority" x="63.30" y="-76.00" incLanes="entrance_0 exit_0" intLanes="" shape="63.30,-72.80 63.30,-79.20 63.30,-72.80">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>
    <junction id="outside" type="dead_end" x="83.30" y="-76.00" incLanes="leave_0" intLanes="" shape="83.30,-76.00 83.30,-79.20 83.30,-76.00" fringe="outer"/>
    <junction id="r1c1" type="priority" x="0.00" y="0.00" incLanes="r1.w_0 r1c1.n_0" intLanes="" shape="3.20,3.20 3.20,-3.20 -3.20,-3.20 -2.49,0.36 -1.60,1.60 -0.36,2.49 1.24,3.02">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>
    <junction id="r1c20" type="priority" x="51.30" y="0.00" incLanes="r1c20.n_0 r1.e_0" intLanes="" shape="54.50,-3.20 48.10,-3.20 48.10,3.20 51.66,2.49 52.90,1.60 53.79,0.36 54.32,-1.24">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>
    <junction id="r2c1" type="priority" x="0.00" y="-19.00" incLanes="r2c1.s_0 r2.w_0 r2c1.n_0" intLanes="" shape="-3.20,-11.80 3.20,-11.80 3.64,-14.02 4.20,-14.80 4.98,-15.36 5.98,-15.69 7.20,-15.80 7.20,-22.20 4.98,-22.64 4.20,-23.20 3.64,-23.98 3.31,-24.98 3.20,-26.20 -3.20,-26.20">
        <request index="0" response="000000" foes="001000"/>
        <request index="1" response="110000" foes="111000"/>
        <request index="2" response="100000" foes="100000"/>
        <request index="3" response="100011" foes="100011"/>
        <request index="4" response="000000" foes="000010"/>
        <request index="5" response="000000" foes="001110"/>
    </junction>
    <junction id="r2c20" type="priority" x="51.30" y="-19.00" incLanes="r2c20.s_0 r2c20.n_0 r2.e_0" intLanes="" shape="48.10,-11.80 54.50,-11.80 54.50,-26.20 48.10,-26.20 47.66,-23.98 47.10,-23.20 46.32,-22.64 45.32,-22.31 44.10,-22.20 44.10,-15.80 46.32,-15.36 47.10,-14.80 47.66,-14.02 47.99,-13.02">
        <request index="0" response="000000" foes="001000"/>
        <request index="1" response="000000" foes="111000"/>
        <request index="2" response="000000" foes="100000"/>
        <request index="3" response="000011" foes="100011"/>
        <request index="4" response="000010" foes="000010"/>
        <request index="5" response="001110" foes="001110"/>
    </junction>
    <junction id="r3c1" type="priority" x="0.00" y="-38.00" incLanes="r3c1.s_0 r3.w_0 r3c1.n_0" intLanes="" shape="-3.20,-30.80 3.20,-30.80 3.64,-33.02 4.20,-33.80 4.98,-34.36 5.98,-34.69 7.20,-34.80 7.20,-41.20 4.98,-41.64 4.20,-42.20 3.64,-42.98 3.31,-43.98 3.20,-45.20 -3.20,-45.20">
        <request index="0" response="000000" foes="001000"/>
        <request index="1" response="110000" foes="111000"/>
        <request index="2" response="100000" foes="100000"/>
        <request index="3" response="100011" foes="100011"/>
        <request index="4" response="000000" foes="000010"/>
        <request index="5" response="000000" foes="001110"/>
    </junction>
    <junction id="r3c20" type="priority" x="51.30" y="-38.00" incLanes="r3c20.s_0 r3c20.n_0 r3.e_0" intLanes="" shape="48.10,-30.80 54.50,-30.80 54.50,-45.20 48.10,-45.20 47.66,-42.98 47.10,-42.20 46.32,-41.64 45.32,-41.31 44.10,-41.20 44.10,-34.80 46.32,-34.36 47.10,-33.80 47.66,-33.02 47.99,-32.02">
        <request index="0" response="000000" foes="001000"/>
        <request index="1" response="000000" foes="111000"/>
        <request index="2" response="000000" foes="100000"/>
        <request index="3" response="000011" foes="100011"/>
        <request index="4" response="000010" foes="000010"/>
        <request index="5" response="001110" foes="001110"/>
    </junction>
    <junction id="r4c1" type="priority" x="0.00" y="-57.00" incLanes="r4c1.s_0 r4.w_0 r4c1.n_0" intLanes="" shape="-3.20,-49.80 3.20,-49.80 3.64,-52.02 4.20,-52.80 4.98,-53.36 5.98,-53.69 7.20,-53.80 7.20,-60.20 4.98,-60.64 4.20,-61.20 3.64,-61.98 3.31,-62.98 3.20,-64.20 -3.20,-64.20">
        <request index="0" response="000000" foes="001000"/>
        <request index="1" response="110000" foes="111000"/>
        <request index="2" response="100000" foes="100000"/>
        <request index="3" response="100011" foes="100011"/>
        <request index="4" response="000000" foes="000010"/>
        <request index="5" response="000000" foes="001110"/>
    </junction>
    <junction id="r4c20" type="priority" x="51.30" y="-57.00" incLanes="r4c20.s_0 r4c20.n_0 r4.e_0" intLanes="" shape="48.10,-49.80 54.50,-49.80 54.50,-64.20 48.10,-64.20 47.66,-61.98 47.10,-61.20 46.32,-60.64 45.32,-60.31 44.10,-60.20 44.10,-53.80 46.32,-53.36 47.10,-52.80 47.66,-52.02 47.99,-51.02">
        <request index="0" response="000000" foes="001000"/>
        <request index="1" response="000000" foes="111000"/>
        <request index="2" response="000000" foes="100000"/>
        <request index="3" response="000011" foes="100011"/>
        <request index="4" response="000010" foes="000010"/>
        <request index="5" response="001110" foes="001110"/>
    </junction>
    <junction id="r5c1" type="priority" x="0.00" y="-76.00" incLanes="r5c1.s_0 r5.w_0" intLanes="" shape="-3.20,-72.80 3.20,-72.80 3.20,-79.20 -0.36,-78.49 -1.60,-77.60 -2.49,-76.36 -3.02,-74.76">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>
    <junction id="r5c20" type="priority" x="51.30" y="-76.00" incLanes="r5c20.s_0 r5c20.w_0 r5.e_0" intLanes="" shape="48.10,-68.80 54.50,-68.80 54.94,-71.02 55.50,-71.80 56.28,-72.36 57.28,-72.69 58.50,-72.80 58.50,-79.20 44.10,-79.20 44.10,-72.80 46.32,-72.36 47.10,-71.80 47.66,-71.02 47.99,-70.02">
        <request index="0" response="001000" foes="001000"/>
        <request index="1" response="111000" foes="111000"/>
        <request index="2" response="000000" foes="100000"/>
        <request index="3" response="000000" foes="100011"/>
        <request index="4" response="000000" foes="000010"/>
        <request index="5" response="001100" foes="001110"/>
    </junction>

    <connection from="entrance" to="r5c20.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="exit" to="leave" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r1.e" to="r2c20.s" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r1.w" to="r2c1.s" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from="r1c1.n" to="r1.e" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r1c20.n" to="r1.w" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from="r2.e" to="r3c20.s" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="r2.e" to="r1c20.n" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r2.w" to="r1c1.n" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="r2.w" to="r3c1.s" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r2c1.n" to="r2.e" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r2c1.n" to="r1c1.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r2c1.s" to="r3c1.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r2c1.s" to="r2.e" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r2c20.n" to="r1c20.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r2c20.n" to="r2.w" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r2c20.s" to="r2.w" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r2c20.s" to="r3c20.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r3.e" to="r4c20.s" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="r3.e" to="r2c20.n" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r3.w" to="r2c1.n" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="r3.w" to="r4c1.s" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r3c1.n" to="r3.e" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r3c1.n" to="r2c1.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r3c1.s" to="r4c1.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r3c1.s" to="r3.e" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r3c20.n" to="r2c20.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r3c20.n" to="r3.w" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r3c20.s" to="r3.w" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r3c20.s" to="r4c20.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r4.e" to="r5c20.s" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="r4.e" to="r3c20.n" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r4.w" to="r3c1.n" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="r4.w" to="r5c1.s" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r4c1.n" to="r4.e" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r4c1.n" to="r3c1.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r4c1.s" to="r5c1.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r4c1.s" to="r4.e" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r4c20.n" to="r3c20.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r4c20.n" to="r4.w" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r4c20.s" to="r4.w" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r4c20.s" to="r5c20.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r5.e" to="exit" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r5.e" to="r4c20.n" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r5.w" to="r4c1.n" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r5c1.s" to="r5.e" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from="r5c20.s" to="r5.w" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="r5c20.s" to="exit" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r5c20.w" to="r4c20.n" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r5c20.w" to="r5.w" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
