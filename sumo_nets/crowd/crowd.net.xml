<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,-80.00,97.00,0.00" origBoundary="0.00,-80.00,97.00,-0.00" projParameter="!"/>

    <edge id="entrance" from="outside" to="gate" priority="-1" length="20.00">
        <lane id="entrance_0" index="0" speed="13.89" length="20.00" width="3.20" shape="97.00,-78.40 77.00,-78.40"/>
    </edge>
    <edge id="exit" from="r6c27" to="gate" priority="-1" length="2.50">
        <lane id="exit_0" index="0" speed="13.89" length="2.50" width="3.20" shape="72.20,-81.60 77.00,-81.60"/>
    </edge>
    <edge id="leave" from="gate" to="outside" priority="-1" length="20.00">
        <lane id="leave_0" index="0" speed="13.89" length="20.00" width="3.20" shape="77.00,-81.60 97.00,-81.60"/>
    </edge>
    <edge id="r1.e" from="r1c1" to="r1c27" priority="-1" length="65.00">
        <lane id="r1.e_0" index="0" speed="13.89" length="65.00" width="3.20" shape="3.20,-1.60 61.80,-1.60"/>
    </edge>
    <edge id="r1.w" from="r1c27" to="r1c1" priority="-1" length="65.00">
        <lane id="r1.w_0" index="0" speed="13.89" length="65.00" width="3.20" shape="61.80,1.60 3.20,1.60"/>
    </edge>
    <edge id="r1c1.n" from="r2c1" to="r1c1" priority="-1" length="16.00">
        <lane id="r1c1.n_0" index="0" speed="13.89" length="16.00" width="3.20" shape="1.60,-8.80 1.60,-3.20"/>
    </edge>
    <edge id="r1c27.n" from="r2c27" to="r1c27" priority="-1" length="16.00">
        <lane id="r1c27.n_0" index="0" speed="13.89" length="16.00" width="3.20" shape="66.60,-8.80 66.60,-3.20"/>
    </edge>
    <edge id="r2.e" from="r2c1" to="r2c27" priority="-1" length="65.00">
        <lane id="r2.e_0" index="0" speed="13.89" length="65.00" width="3.20" shape="7.20,-17.60 57.80,-17.60"/>
    </edge>
    <edge id="r2.w" from="r2c27" to="r2c1" priority="-1" length="65.00">
        <lane id="r2.w_0" index="0" speed="13.89" length="65.00" width="3.20" shape="57.80,-14.40 7.20,-14.40"/>
    </edge>
    <edge id="r2c1.n" from="r3c1" to="r2c1" priority="-1" length="16.00">
        <lane id="r2c1.n_0" index="0" speed="13.89" length="16.00" width="3.20" shape="1.60,-24.80 1.60,-23.20"/>
    </edge>
    <edge id="r2c1.s" from="r1c1" to="r2c1" priority="-1" length="16.00">
        <lane id="r2c1.s_0" index="0" speed="13.89" length="16.00" width="3.20" shape="-1.60,-3.20 -1.60,-8.80"/>
    </edge>
    <edge id="r2c27.n" from="r3c27" to="r2c27" priority="-1" length="16.00">
        <lane id="r2c27.n_0" index="0" speed="13.89" length="16.00" width="3.20" shape="66.60,-24.80 66.60,-23.20"/>
    </edge>
    <edge id="r2c27.s" from="r1c27" to="r2c27" priority="-1" length="16.00">
        <lane id="r2c27.s_0" index="0" speed="13.89" length="16.00" width="3.20" shape="63.40,-3.20 63.40,-8.80"/>
    </edge>
    <edge id="r3.e" from="r3c1" to="r3c27" priority="-1" length="65.00">
        <lane id="r3.e_0" index="0" speed="13.89" length="65.00" width="3.20" shape="7.20,-33.60 57.80,-33.60"/>
    </edge>
    <edge id="r3.w" from="r3c27" to="r3c1" priority="-1" length="65.00">
        <lane id="r3.w_0" index="0" speed="13.89" length="65.00" width="3.20" shape="57.80,-30.40 7.20,-30.40"/>
    </edge>
    <edge id="r3c1.n" from="r4c1" to="r3c1" priority="-1" length="16.00">
        <lane id="r3c1.n_0" index="0" speed="13.89" length="16.00" width="3.20" shape="1.60,-40.80 1.60,-39.20"/>
    </edge>
    <edge id="r3c1.s" from="r2c1" to="r3c1" priority="-1" length="16.00">
        <lane id="r3c1.s_0" index="0" speed="13.89" length="16.00" width="3.20" shape="-1.60,-23.20 -1.60,-24.80"/>
    </edge>
    <edge id="r3c27.n" from="r4c27" to="r3c27" priority="-1" length="16.00">
        <lane id="r3c27.n_0" index="0" speed="13.89" length="16.00" width="3.20" shape="66.60,-40.80 66.60,-39.20"/>
    </edge>
    <edge id="r3c27.s" from="r2c27" to="r3c27" priority="-1" length="16.00">
        <lane id="r3c27.s_0" index="0" speed="13.89" length="16.00" width="3.20" shape="63.40,-23.20 63.40,-24.80"/>
    </edge>
    <edge id="r4.e" from="r4c1" to="r4c27" priority="-1" length="65.00">
        <lane id="r4.e_0" index="0" speed="13.89" length="65.00" width="3.20" shape="7.20,-49.60 57.80,-49.60"/>
    </edge>
    <edge id="r4.w" from="r4c27" to="r4c1" priority="-1" length="65.00">
        <lane id="r4.w_0" index="0" speed="13.89" length="65.00" width="3.20" shape="57.80,-46.40 7.20,-46.40"/>
    </edge>
    <edge id="r4c1.n" from="r5c1" to="r4c1" priority="-1" length="16.00">
        <lane id="r4c1.n_0" index="0" speed="13.89" length="16.00" width="3.20" shape="1.60,-56.80 1.60,-55.20"/>
    </edge>
    <edge id="r4c1.s" from="r3c1" to="r4c1" priority="-1" length="16.00">
        <lane id="r4c1.s_0" index="0" speed="13.89" length="16.00" width="3.20" shape="-1.60,-39.20 -1.60,-40.80"/>
    </edge>
    <edge id="r4c27.n" from="r5c27" to="r4c27" priority="-1" length="16.00">
        <lane id="r4c27.n_0" index="0" speed="13.89" length="16.00" width="3.20" shape="66.60,-56.80 66.60,-55.20"/>
    </edge>
    <edge id="r4c27.s" from="r3c27" to="r4c27" priority="-1" length="16.00">
        <lane id="r4c27.s_0" index="0" speed="13.89" length="16.00" width="3.20" shape="63.40,-39.20 63.40,-40.80"/>
    </edge>
    <edge id="r5.e" from="r5c1" to="r5c27" priority="-1" length="65.00">
        <lane id="r5.e_0" index="0" speed="13.89" length="65.00" width="3.20" shape="7.20,-65.60 57.80,-65.60"/>
    </edge>
    <edge id="r5.w" from="r5c27" to="r5c1" priority="-1" length="65.00">
        <lane id="r5.w_0" index="0" speed="13.89" length="65.00" width="3.20" shape="57.80,-62.40 7.20,-62.40"/>
    </edge>
    <edge id="r5c1.n" from="r6c1" to="r5c1" priority="-1" length="16.00">
        <lane id="r5c1.n_0" index="0" speed="13.89" length="16.00" width="3.20" shape="1.60,-76.80 1.60,-71.20"/>
    </edge>
    <edge id="r5c1.s" from="r4c1" to="r5c1" priority="-1" length="16.00">
        <lane id="r5c1.s_0" index="0" speed="13.89" length="16.00" width="3.20" shape="-1.60,-55.20 -1.60,-56.80"/>
    </edge>
    <edge id="r5c27.n" from="r6c27" to="r5c27" priority="-1" length="16.00">
        <lane id="r5c27.n_0" index="0" speed="13.89" length="16.00" width="3.20" shape="66.60,-72.80 66.60,-71.20"/>
    </edge>
    <edge id="r5c27.s" from="r4c27" to="r5c27" priority="-1" length="16.00">
        <lane id="r5c27.s_0" index="0" speed="13.89" length="16.00" width="3.20" shape="63.40,-55.20 63.40,-56.80"/>
    </edge>
    <edge id="r6.e" from="r6c1" to="r6c27" priority="-1" length="65.00">
        <lane id="r6.e_0" index="0" speed="13.89" length="65.00" width="3.20" shape="3.20,-81.60 57.80,-81.60"/>
    </edge>
    <edge id="r6.w" from="r6c27" to="r6c1" priority="-1" length="65.00">
        <lane id="r6.w_0" index="0" speed="13.89" length="65.00" width="3.20" shape="57.80,-78.40 3.20,-78.40"/>
    </edge>
    <edge id="r6c1.s" from="r5c1" to="r6c1" priority="-1" length="16.00">
        <lane id="r6c1.s_0" index="0" speed="13.89" length="16.00" width="3.20" shape="-1.60,-71.20 -1.60,-76.80"/>
    </edge>
    <edge id="r6c27.s" from="r5c27" to="r6c27" priority="-1" length="16.00">
        <lane id="r6c27.s_0" index="0" speed="13.89" length="16.00" width="3.20" shape="63.40,-71.20 63.40,-72.80"/>
    </edge>
    <edge id="r6c27.w" from="gate" to="r6c27" priority="-1" length="2.50">
        <lane id="r6c27.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="77.00,-78.40 72.20,-78.40"/>
    </edge>

    <junction id="gate" type="priority" x="77.00" y="-80.00" incLanes="entrance_0 exit_0" intLanes="" shape="77.00,-76.80 77.00,-83.20 77.00,-76.80">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>
    <junction id="outside" type="dead_end" x="97.00" y="-80.00" incLanes="leave_0" intLanes="" shape="97.00,-80.00 97.00,-83.20 97.00,-80.00" fringe="outer"/>
    <junction id="r1c1" type="priority" x="0.00" y="0.00" incLanes="r1.w_0 r1c1.n_0" intLanes="" shape="3.20,3.20 3.20,-3.20 -3.20,-3.20 -2.49,0.36 -1.60,1.60 -0.36,2.49 1.24,3.02">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>
    <junction id="r1c27" type="priority" x="65.00" y="0.00" incLanes="r1c27.n_0 r1.e_0" intLanes="" shape="68.20,-3.20 61.80,-3.20 61.80,3.20 65.36,2.49 66.60,1.60 67.49,0.36 68.02,-1.24">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>
    <junction id="r2c1" type="priority" x="0.00" y="-16.00" incLanes="r2c1.s_0 r2.w_0 r2c1.n_0" intLanes="" shape="-3.20,-8.80 3.20,-8.80 3.64,-11.02 4.20,-11.80 4.98,-12.36 5.98,-12.69 7.20,-12.80 7.20,-19.20 4.98,-19.64 4.20,-20.20 3.64,-20.98 3.31,-21.98 3.20,-23.20 -3.20,-23.20">
        <request index="0" response="000000" foes="001000"/>
        <request index="1" response="110000" foes="111000"/>
        <request index="2" response="100000" foes="100000"/>
        <request index="3" response="100011" foes="100011"/>
        <request index="4" response="000000" foes="000010"/>
        <request index="5" response="000000" foes="001110"/>
    </junction>
    <junction id="r2c27" type="priority" x="65.00" y="-16.00" incLanes="r2c27.s_0 r2c27.n_0 r2.e_0" intLanes="" shape="61.80,-8.80 68.20,-8.80 68.20,-23.20 61.80,-23.20 61.36,-20.98 60.80,-20.20 60.02,-19.64 59.02,-19.31 57.80,-19.20 57.80,-12.80 60.02,-12.36 60.80,-11.80 61.36,-11.02 61.69,-10.02">
        <request index="0" response="000000" foes="001000"/>
        <request index="1" response="000000" foes="111000"/>
        <request index="2" response="000000" foes="100000"/>
        <request index="3" response="000011" foes="100011"/>
        <request index="4" response="000010" foes="000010"/>
        <request index="5" response="001110" foes="001110"/>
    </junction>
    <junction id="r3c1" type="priority" x="0.00" y="-32.00" incLanes="r3c1.s_0 r3.w_0 r3c1.n_0" intLanes="" shape="-3.20,-24.80 3.20,-24.80 3.64,-27.02 4.20,-27.80 4.98,-28.36 5.98,-28.69 7.20,-28.80 7.20,-35.20 4.98,-35.64 4.20,-36.20 3.64,-36.98 3.31,-37.98 3.20,-39.20 -3.20,-39.20">
        <request index="0" response="000000" foes="001000"/>
        <request index="1" response="110000" foes="111000"/>
        <request index="2" response="100000" foes="100000"/>
        <request index="3" response="100011" foes="100011"/>
        <request index="4" response="000000" foes="000010"/>
        <request index="5" response="000000" foes="001110"/>
    </junction>
    <junction id="r3c27" type="priority" x="65.00" y="-32.00" incLanes="r3c27.s_0 r3c27.n_0 r3.e_0" intLanes="" shape="61.80,-24.80 68.20,-24.80 68.20,-39.20 61.80,-39.20 61.36,-36.98 60.80,-36.20 60.02,-35.64 59.02,-35.31 57.80,-35.20 57.80,-28.80 60.02,-28.36 60.80,-27.80 61.36,-27.02 61.69,-26.02">
        <request index="0" response="000000" foes="001000"/>
        <request index="1" response="000000" foes="111000"/>
        <request index="2" response="000000" foes="100000"/>
        <request index="3" response="000011" foes="100011"/>
        <request index="4" response="000010" foes="000010"/>
        <request index="5" response="001110" foes="001110"/>
    </junction>
    <junction id="r4c1" type="priority" x="0.00" y="-48.00" incLanes="r4c1.s_0 r4.w_0 r4c1.n_0" intLanes="" shape="-3.20,-40.80 3.20,-40.80 3.64,-43.02 4.20,-43.80 4.98,-44.36 5.98,-44.69 7.20,-44.80 7.20,-51.20 4.98,-51.64 4.20,-52.20 3.64,-52.98 3.31,-53.98 3.20,-55.20 -3.20,-55.20">
        <request index="0" response="000000" foes="001000"/>
        <request index="1" response="110000" foes="111000"/>
        <request index="2" response="100000" foes="100000"/>
        <request index="3" response="100011" foes="100011"/>
        <request index="4" response="000000" foes="000010"/>
        <request index="5" response="000000" foes="001110"/>
    </junction>
    <junction id="r4c27" type="priority" x="65.00" y="-48.00" incLanes="r4c27.s_0 r4c27.n_0 r4.e_0" intLanes="" shape="61.80,-40.80 68.20,-40.80 68.20,-55.20 61.80,-55.20 61.36,-52.98 60.80,-52.20 60.02,-51.64 59.02,-51.31 57.80,-51.20 57.80,-44.80 60.02,-44.36 60.80,-43.80 61.36,-43.02 61.69,-42.02">
        <request index="0" response="000000" foes="001000"/>
        <request index="1" response="000000" foes="111000"/>
        <request index="2" response="000000" foes="100000"/>
        <request index="3" response="000011" foes="100011"/>
        <request index="4" response="000010" foes="000010"/>
        <request index="5" response="001110" foes="001110"/>
    </junction>
    <junction id="r5c1" type="priority" x="0.00" y="-64.00" incLanes="r5c1.s_0 r5.w_0 r5c1.n_0" intLanes="" shape="-3.20,-56.80 3.20,-56.80 3.64,-59.02 4.20,-59.80 4.98,-60.36 5.98,-60.69 7.20,-60.80 7.20,-67.20 4.98,-67.64 4.20,-68.20 3.64,-68.98 3.31,-69.98 3.20,-71.20 -3.20,-71.20">
        <request index="0" response="000000" foes="001000"/>
        <request index="1" response="110000" foes="111000"/>
        <request index="2" response="100000" foes="100000"/>
        <request index="3" response="100011" foes="100011"/>
        <request index="4" response="000000" foes="000010"/>
        <request index="5" response="000000" foes="001110"/>
    </junction>
    <junction id="r5c27" type="priority" x="65.00" y="-64.00" incLanes="r5c27.s_0 r5c27.n_0 r5.e_0" intLanes="" shape="61.80,-56.80 68.20,-56.80 68.20,-71.20 61.80,-71.20 61.36,-68.98 60.80,-68.20 60.02,-67.64 59.02,-67.31 57.80,-67.20 57.80,-60.80 60.02,-60.36 60.80,-59.80 61.36,-59.02 61.69,-58.02">
        <request index="0" response="000000" foes="001000"/>
        <request index="1" response="000000" foes="111000"/>
        <request index="2" response="000000" foes="100000"/>
        <request index="3" response="000011" foes="100011"/>
        <request index="4" response="000010" foes="000010"/>
        <request index="5" response="001110" foes="001110"/>
    </junction>
    <junction id="r6c1" type="priority" x="0.00" y="-80.00" incLanes="r6c1.s_0 r6.w_0" intLanes="" shape="-3.20,-76.80 3.20,-76.80 3.20,-83.20 -0.36,-82.49 -1.60,-81.60 -2.49,-80.36 -3.02,-78.76">
        <request index="0" response="00" foes="00"/>
        <request index="1" response="00" foes="00"/>
    </junction>
    <junction id="r6c27" type="priority" x="65.00" y="-80.00" incLanes="r6c27.s_0 r6c27.w_0 r6.e_0" intLanes="" shape="61.80,-72.80 68.20,-72.80 68.64,-75.02 69.20,-75.80 69.98,-76.36 70.98,-76.69 72.20,-76.80 72.20,-83.20 57.80,-83.20 57.80,-76.80 60.02,-76.36 60.80,-75.80 61.36,-75.02 61.69,-74.02">
        <request index="0" response="001000" foes="001000"/>
        <request index="1" response="111000" foes="111000"/>
        <request index="2" response="000000" foes="100000"/>
        <request index="3" response="000000" foes="100011"/>
        <request index="4" response="000000" foes="000010"/>
        <request index="5" response="001100" foes="001110"/>
    </junction>

    <connection from="entrance" to="r6c27.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="exit" to="leave" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r1.e" to="r2c27.s" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r1.w" to="r2c1.s" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from="r1c1.n" to="r1.e" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r1c27.n" to="r1.w" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from="r2.e" to="r3c27.s" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="r2.e" to="r1c27.n" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r2.w" to="r1c1.n" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="r2.w" to="r3c1.s" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r2c1.n" to="r2.e" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r2c1.n" to="r1c1.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r2c1.s" to="r3c1.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r2c1.s" to="r2.e" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r2c27.n" to="r1c27.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r2c27.n" to="r2.w" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r2c27.s" to="r2.w" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r2c27.s" to="r3c27.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r3.e" to="r4c27.s" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="r3.e" to="r2c27.n" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r3.w" to="r2c1.n" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="r3.w" to="r4c1.s" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r3c1.n" to="r3.e" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r3c1.n" to="r2c1.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r3c1.s" to="r4c1.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r3c1.s" to="r3.e" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r3c27.n" to="r2c27.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r3c27.n" to="r3.w" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r3c27.s" to="r3.w" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r3c27.s" to="r4c27.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r4.e" to="r5c27.s" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="r4.e" to="r3c27.n" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r4.w" to="r3c1.n" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="r4.w" to="r5c1.s" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r4c1.n" to="r4.e" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r4c1.n" to="r3c1.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r4c1.s" to="r5c1.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r4c1.s" to="r4.e" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r4c27.n" to="r3c27.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r4c27.n" to="r4.w" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r4c27.s" to="r4.w" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r4c27.s" to="r5c27.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r5.e" to="r6c27.s" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="r5.e" to="r4c27.n" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r5.w" to="r4c1.n" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="r5.w" to="r6c1.s" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r5c1.n" to="r5.e" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r5c1.n" to="r4c1.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r5c1.s" to="r6c1.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r5c1.s" to="r5.e" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r5c27.n" to="r4c27.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r5c27.n" to="r5.w" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r5c27.s" to="r5.w" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r5c27.s" to="r6c27.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r6.e" to="exit" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="r6.e" to="r5c27.n" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r6.w" to="r5c1.n" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r6c1.s" to="r6.e" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from="r6c27.s" to="r6.w" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from="r6c27.s" to="exit" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from="r6c27.w" to="r5c27.n" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from="r6c27.w" to="r6.w" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
