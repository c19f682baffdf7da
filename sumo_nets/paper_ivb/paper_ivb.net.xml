<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,-38.00,48.20,0.00" origBoundary="0.00,-38.00,48.20,-0.00" projParameter="!"/>

    <edge id="entrance" from="outside" to="gate" priority="-1" length="20.00">
        <lane id="entrance_0" index="0" speed="13.89" length="20.00" width="3.20" shape="48.20,-36.40 28.20,-36.40"/>
    </edge>
    <edge id="exit" from="r3c7" to="gate" priority="-1" length="2.70">
        <lane id="exit_0" index="0" speed="13.89" length="2.70" width="3.20" shape="23.40,-39.60 28.20,-39.60"/>
    </edge>
    <edge id="leave" from="gate" to="outside" priority="-1" length="20.00">
        <lane id="leave_0" index="0" speed="13.89" length="20.00" width="3.20" shape="28.20,-39.60 48.20,-39.60"/>
    </edge>
    <edge id="r1.e" from="r1c1" to="r1c7" priority="-1" length="16.20">
        <lane id="r1.e_0" index="0" speed="13.89" length="16.20" width="3.20" shape="3.20,-1.60 13.00,-1.60"/>
    </edge>
    <edge id="r1.w" from="r1c7" to="r1c1" priority="-1" length="16.20">
        <lane id="r1.w_0" index="0" speed="13.89" length="16.20" width="3.20" shape="13.00,1.60 3.20,1.60"/>
    </edge>
    <edge id="r1c1.n" from="r2c1" to="r1c1" priority="-1" length="19.00">
        <lane id="r1c1.n_0" index="0" speed="13.89" length="19.00" width="3.20" shape="1.60,-11.80 1.60,-3.20"/>
    </edge>
    <edge id="r1c7.n" from="r2c7" to="r1c7" priority="-1" length="19.00">
        <lane id="r1c7.n_0" index="0" speed="13.89" length="19.00" width="3.20" shape="17.80,-11.80 17.80,-3.20"/>
    </edge>
    <edge id="r2.e" from="r2c1" to="r2c7" priority="-1" length="16.20">
        <lane id="r2.e_0" index="0" speed="13.89" length="16.20" width="3.20" shape="7.20,-20.60 9.00,-20.60"/>
    </edge>
    <edge id="r2.w" from="r2c7" to="r2c1" priority="-1" length="16.20">
        <lane id="r2.w_0" index="0" speed="13.89" length="16.20" width="3.20" shape="9.00,-17.40 7.20,-17.40"/>
    </edge>
    <edge id="r2c1.n" from="r3c1" to="r2c1" priority="-1" length="19.00">
        <lane id="r2c1.n_0" index="0" speed="13.89" length="19.00" width="3.20" shape="1.60,-34.80 1.60,-26.20"/>
    </edge>
    <edge id="r2c1.s" from="r1c1" to="r2c1" priority="-1" length="19.00">
        <lane id="r2c1.s_0" index="0" speed="13.89" length="19.00" width="3.20" shape="-1.60,-3.20 -1.60,-11.80"/>
    </edge>
    <edge id="r2c7.n" from="r3c7" to="r2c7" priority="-1" length="19.00">
        <lane id="r2c7.n_0" index="0" speed="13.89" length="19.00" width="3.20" shape="17.80,-30.80 17.80,-26.20"/>
    </edge>
    <edge id="r2c7.s" from="r1c7" to="r2c7" priority="-1" length="19.00">
        <lane id="r2c7.s_0" index="0" speed="13.89" length="19.00" width="3.20" shape="14.60,-3.20 14.60,-11.80"/>
    </edge>
    <edge id="r3.e" from="r3c1" to="r3c7" priority="-1" length="16.20">
        <lane id="r3.e_0" index="0" speed="13.89" length="16.20" width="3.20" shape="3.20,-39.60 9.00,-39.60"/>
    </edge>
    <edge id="r3.w" from="r3c7" to="r3c1" priority="-1" length="16.20">
        <lane id="r3.w_0" index="0" speed="13.89" length="16.20" width="3.20" shape="9.00,-36.40 3.20,-36.40"/>
    </edge>
    <edge id="r3c1.s" from="r2c1" to="r3c1" priority="-1" length="19.00">
        <lane id="r3c1.s_0" index="0" speed="13.89" length="19.00" width="3.20" shape="-1.60,-26.20 -1.60,-34.80"/>
    </edge>
    <edge id="r3c7.s" from="r2c7" to="r3c7" priority="-1" length="19.00">
        <lane id="r3c7.s_0" index="0" speed="13.89" length="19.00" width="3.20" shape="14.60,-26.20 14.60,-30.80"/>
    </edge>
    <edge id="r3c7.w" from="gate" to="r3c7" priority="-1" length="2.70">
        <lane id="r3c7.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="28.20,-36.40 23.40,-36.40"/>
    </edge>

    <junction id="gate" type="priority" x="28.20" y="-38.00" incLanes="entrance_0 exit_0" intLanes="" shape="28.20,-34.80 28.20,-41.20 28.20,-34.80">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>
    <junction id="outside" type="dead_end" x="48.20" y="-38.00" incLanes="leave_0" intLanes="" shape="48.20,-38.00 48.20,-41.20 48.20,-38.00" fringe="outer"/>
    <junction id="r1c1" type="priority" x="0.00" y="0.00" incLanes="r1.w_0 r1c1.n_0" intLanes="" shape="3.20,3.20 3.20,-3.20 -3.20,-3.20 -2.49,0.36 -1.60,1.60 -0.36,2.49 1.24,3.02">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>
    <junction id="r1c7" type="priority" x="16.20" y="0.00" incLanes="r1c7.n_0 r1.e_0" intLanes="" shape="19.40,-3.20 13.00,-3.20 13.00,3.20 16.56,2.49 17.80,1.60 18.69,0.36 19.22,-1.24">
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
    <junction id="r2c7" type="priority" x="16.20" y="-19.00" incLanes="r2c7.s_0 r2c7.n_0 r2.e_0" intLanes="" shape="13.00,-11.80 19.40,-11.80 19.40,-26.20 13.00,-26.20 12.56,-23.98 12.00,-23.20 11.22,-22.64 10.22,-22.31 9.00,-22.20 9.00,-15.80 11.22,-15.36 12.00,-14.80 12.56,-14.02 12.89,-13.02">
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
    <junction id="r3c7" type="priority" x="16.20" y="-38.00" incLanes="r3c7.s_0 r3c7.w_0 r3.e_0" intLanes="" shape="13.00,-30.80 19.40,-30.80 19.84,-33.02 20.40,-33.80 21.18,-34.36 22.18,-34.69 23.40,-34.80 23.40,-41.20 9.00,-41.20 9.00,-34.80 11.22,-34.36 12.00,-33.80 12.56,-33.02 12.89,-32.02">
        <request index="0" response="001000" foes="001000"/>
        <request index="1" response="111000" foes="111000"/>
        <request index="2" response="000000" foes="100000"/>
        <request index="3" response="000000" foes="100011"/>
        <request index="4" response="000000" foes="000010"/>
        <request index="5" response="001100" foes="001110"/>
    </junction>

    <connection from="entrance" to="r3c7.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="exit" to="leave" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r1.e" to="r2c7.s" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r1.w" to="r2c1.s" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from="r1c1.n" to="r1.e" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r1c7.n" to="r1.w" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from="r2.e" to="r3c7.s" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="r2.e" to="r1c7.n" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r2.w" to="r1c1.n" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="r2.w" to="r3c1.s" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r2c1.n" to="r2.e" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r2c1.n" to="r1c1.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r2c1.s" to="r3c1.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r2c1.s" to="r2.e" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r2c7.n" to="r1c7.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r2c7.n" to="r2.w" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r2c7.s" to="r2.w" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r2c7.s" to="r3c7.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r3.e" to="exit" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r3.e" to="r2c7.n" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r3.w" to="r2c1.n" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r3c1.s" to="r3.e" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from="r3c7.s" to="r3.w" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="r3c7.s" to="exit" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r3c7.w" to="r2c7.n" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r3c7.w" to="r3.w" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
