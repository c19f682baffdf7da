<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,-38.00,49.50,0.00" origBoundary="0.00,-38.00,49.50,-0.00" projParameter="!"/>

    <edge id="entrance" from="outside" to="gate" priority="-1" length="20.00">
        <lane id="entrance_0" index="0" speed="13.89" length="20.00" width="3.20" shape="49.50,-36.40 29.50,-36.40"/>
    </edge>
    <edge id="exit" from="r3c8" to="gate" priority="-1" length="2.50">
        <lane id="exit_0" index="0" speed="13.89" length="2.50" width="3.20" shape="24.70,-39.60 29.50,-39.60"/>
    </edge>
    <edge id="leave" from="gate" to="outside" priority="-1" length="20.00">
        <lane id="leave_0" index="0" speed="13.89" length="20.00" width="3.20" shape="29.50,-39.60 49.50,-39.60"/>
    </edge>
    <edge id="r1.e" from="r1c1" to="r1c8" priority="-1" length="17.50">
        <lane id="r1.e_0" index="0" speed="13.89" length="17.50" width="3.20" shape="3.20,-1.60 14.30,-1.60"/>
    </edge>
    <edge id="r1.w" from="r1c8" to="r1c1" priority="-1" length="17.50">
        <lane id="r1.w_0" index="0" speed="13.89" length="17.50" width="3.20" shape="14.30,1.60 3.20,1.60"/>
    </edge>
    <edge id="r1c1.n" from="r2c1" to="r1c1" priority="-1" length="19.00">
        <lane id="r1c1.n_0" index="0" speed="13.89" length="19.00" width="3.20" shape="1.60,-11.80 1.60,-3.20"/>
    </edge>
    <edge id="r1c8.n" from="r2c8" to="r1c8" priority="-1" length="19.00">
        <lane id="r1c8.n_0" index="0" speed="13.89" length="19.00" width="3.20" shape="19.10,-11.80 19.10,-3.20"/>
    </edge>
    <edge id="r2.e" from="r2c1" to="r2c8" priority="-1" length="17.50">
        <lane id="r2.e_0" index="0" speed="13.89" length="17.50" width="3.20" shape="7.20,-20.60 10.30,-20.60"/>
    </edge>
    <edge id="r2.w" from="r2c8" to="r2c1" priority="-1" length="17.50">
        <lane id="r2.w_0" index="0" speed="13.89" length="17.50" width="3.20" shape="10.30,-17.40 7.20,-17.40"/>
    </edge>
    <edge id="r2c1.n" from="r3c1" to="r2c1" priority="-1" length="19.00">
        <lane id="r2c1.n_0" index="0" speed="13.89" length="19.00" width="3.20" shape="1.60,-34.80 1.60,-26.20"/>
    </edge>
    <edge id="r2c1.s" from="r1c1" to="r2c1" priority="-1" length="19.00">
        <lane id="r2c1.s_0" index="0" speed="13.89" length="19.00" width="3.20" shape="-1.60,-3.20 -1.60,-11.80"/>
    </edge>
    <edge id="r2c8.n" from="r3c8" to="r2c8" priority="-1" length="19.00">
        <lane id="r2c8.n_0" index="0" speed="13.89" length="19.00" width="3.20" shape="19.10,-30.80 19.10,-26.20"/>
    </edge>
    <edge id="r2c8.s" from="r1c8" to="r2c8" priority="-1" length="19.00">
        <lane id="r2c8.s_0" index="0" speed="13.89" length="19.00" width="3.20" shape="15.90,-3.20 15.90,-11.80"/>
    </edge>
    <edge id="r3.e" from="r3c1" to="r3c8" priority="-1" length="17.50">
        <lane id="r3.e_0" index="0" speed="13.89" length="17.50" width="3.20" shape="3.20,-39.60 10.30,-39.60"/>
    </edge>
    <edge id="r3.w" from="r3c8" to="r3c1" priority="-1" length="17.50">
        <lane id="r3.w_0" index="0" speed="13.89" length="17.50" width="3.20" shape="10.30,-36.40 3.20,-36.40"/>
    </edge>
    <edge id="r3c1.s" from="r2c1" to="r3c1" priority="-1" length="19.00">
        <lane id="r3c1.s_0" index="0" speed="13.89" length="19.00" width="3.20" shape="-1.60,-26.20 -1.60,-34.80"/>
    </edge>
    <edge id="r3c8.s" from="r2c8" to="r3c8" priority="-1" length="19.00">
        <lane id="r3c8.s_0" index="0" speed="13.89" length="19.00" width="3.20" shape="15.90,-26.20 15.90,-30.80"/>
    </edge>
    <edge id="r3c8.w" from="gate" to="r3c8" priority="-1" length="2.50">
        <lane id="r3c8.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="29.50,-36.40 24.70,-36.40"/>
    </edge>

    <junction id="gate" type="priority" x="29.50" y="-38.00" incLanes="entrance_0 exit_0" intLanes="" shape="29.50,-34.80 29.50,-41.20 29.50,-34.80">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>
    <junction id="outside" type="dead_end" x="49.50" y="-38.00" incLanes="leave_0" intLanes="" shape="49.50,-38.00 49.50,-41.20 49.50,-38.00" fringe="outer"/>
    <junction id="r1c1" type="priority" x="0.00" y="0.00" incLanes="r1.w_0 r1c1.n_0" intLanes="" shape="3.20,3.20 3.20,-3.20 -3.20,-3.20 -2.49,0.36 -1.60,1.60 -0.36,2.49 1.24,3.02">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>
    <junction id="r1c8" type="priority" x="17.50" y="0.00" incLanes="r1c8.n_0 r1.e_0" intLanes="" shape="20.70,-3.20 14.30,-3.20 14.30,3.20 17.86,2.49 19.10,1.60 19.99,0.36 20.52,-1.24">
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
    <junction id="r2c8" type="priority" x="17.50" y="-19.00" incLanes="r2c8.s_0 r2c8.n_0 r2.e_0" intLanes="" shape="14.30,-11.80 20.70,-11.80 20.70,-26.20 14.30,-26.20 13.86,-23.98 13.30,-23.20 12.52,-22.64 11.52,-22.31 10.30,-22.20 10.30,-15.80 12.52,-15.36 13.30,-14.80 13.86,-14.02 14.19,-13.02">
        <request index="0" response="000000" foes="001000"/>
        <request index="1" response="000000" foes="111000"/>
        <request index="2" response="000000" foes="100000"/>
        <request index="3" response="000011" foes="100011"/>
        <request index="4" response="000010" foes="000010"/>
        <request index="5" response="001110" foes="001110"/>
    </junction>
    <junction id="r3c1" type="priority" x="0.00" y="-38.00" incLanes="r3c1.s_0 r3.w_0" intLanes="" shape="-3.20,-34.80 3.20,-34.80 3.20,-41.20 -0.36,-40.49 -1.60,-39.60 -2.49,-38.36 -3.02,-36.76">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>
    <junction id="r3c8" type="priority" x="17.50" y="-38.00" incLanes="r3c8.s_0 r3c8.w_0 r3.e_0" intLanes="" shape="14.30,-30.80 20.70,-30.80 21.14,-33.02 21.70,-33.80 22.48,-34.36 23.48,-34.69 24.70,-34.80 24.70,-41.20 10.30,-41.20 10.30,-34.80 12.52,-34.36 13.30,-33.80 13.86,-33.02 14.19,-32.02">
        <request index="0" response="001000" foes="001000"/>
        <request index="1" response="111000" foes="111000"/>
        <request index="2" response="000000" foes="100000"/>
        <request index="3" response="000000" foes="100011"/>
        <request index="4" response="000000" foes="000010"/>
        <request index="5" response="001100" foes="001110"/>
    </junction>

    <connection from="entrance" to="r3c8.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="exit" to="leave" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r1.e" to="r2c8.s" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r1.w" to="r2c1.s" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from="r1c1.n" to="r1.e" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r1c8.n" to="r1.w" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from="r2.e" to="r3c8.s" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="r2.e" to="r1c8.n" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r2.w" to="r1c1.n" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="r2.w" to="r3c1.s" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r2c1.n" to="r2.e" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r2c1.n" to="r1c1.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r2c1.s" to="r3c1.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r2c1.s" to="r2.e" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r2c8.n" to="r1c8.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r2c8.n" to="r2.w" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r2c8.s" to="r2.w" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r2c8.s" to="r3c8.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r3.e" to="exit" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r3.e" to="r2c8.n" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r3.w" to="r2c1.n" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r3c1.s" to="r3.e" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from="r3c8.s" to="r3.w" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="r3c8.s" to="exit" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r3c8.w" to="r2c8.n" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r3c8.w" to="r3.w" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
