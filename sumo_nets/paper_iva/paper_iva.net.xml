<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-10.75,-38.00,60.25,0.00" origBoundary="-10.75,-38.00,60.25,-0.00" projParameter="!"/>

    <edge id=":gate_0" function="internal">
        <lane id=":gate_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="40.25,-36.40 40.25,-36.40"/>
    </edge>
    <edge id=":gate_1" function="internal">
        <lane id=":gate_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="40.25,-39.60 40.25,-39.60"/>
    </edge>
    <edge id=":r1b1_0" function="internal">
        <lane id=":r1b1_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.25,1.60 1.25,1.60"/>
    </edge>
    <edge id=":r1b1_1" function="internal">
        <lane id=":r1b1_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.25,-1.60 1.25,-1.60"/>
    </edge>
    <edge id=":r1b2_0" function="internal">
        <lane id=":r1b2_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="3.75,1.60 3.75,1.60"/>
    </edge>
    <edge id=":r1b2_1" function="internal">
        <lane id=":r1b2_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="3.75,-1.60 3.75,-1.60"/>
    </edge>
    <edge id=":r1b3_0" function="internal">
        <lane id=":r1b3_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="6.25,1.60 6.25,1.60"/>
    </edge>
    <edge id=":r1b3_1" function="internal">
        <lane id=":r1b3_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="6.25,-1.60 6.25,-1.60"/>
    </edge>
    <edge id=":r1b4_0" function="internal">
        <lane id=":r1b4_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="8.75,1.60 8.75,1.60"/>
    </edge>
    <edge id=":r1b4_1" function="internal">
        <lane id=":r1b4_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="8.75,-1.60 8.75,-1.60"/>
    </edge>
    <edge id=":r1b5_0" function="internal">
        <lane id=":r1b5_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="11.25,1.60 11.25,1.60"/>
    </edge>
    <edge id=":r1b5_1" function="internal">
        <lane id=":r1b5_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="11.25,-1.60 11.25,-1.60"/>
    </edge>
    <edge id=":r1b6_0" function="internal">
        <lane id=":r1b6_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="13.75,1.60 13.75,1.60"/>
    </edge>
    <edge id=":r1b6_1" function="internal">
        <lane id=":r1b6_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="13.75,-1.60 13.75,-1.60"/>
    </edge>
    <edge id=":r1b7_0" function="internal">
        <lane id=":r1b7_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="16.25,1.60 16.25,1.60"/>
    </edge>
    <edge id=":r1b7_1" function="internal">
        <lane id=":r1b7_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="16.25,-1.60 16.25,-1.60"/>
    </edge>
    <edge id=":r1c1_0" function="internal">
        <lane id=":r1c1_0_0" index="0" speed="6.08" length="7.74" width="3.20" shape="-7.55,1.60 -9.65,1.30 -11.15,0.40 -12.05,-1.10 -12.35,-3.20"/>
    </edge>
    <edge id=":r1c1_1" function="internal">
        <lane id=":r1c1_1_0" index="0" speed="3.90" length="2.58" width="3.20" shape="-9.15,-3.20 -9.05,-2.50 -8.75,-2.00 -8.25,-1.70 -7.55,-1.60"/>
    </edge>
    <edge id=":r1c8_0" function="internal">
        <lane id=":r1c8_0_0" index="0" speed="6.08" length="7.74" width="3.20" shape="29.85,-3.20 29.55,-1.10 28.65,0.40 27.15,1.30 25.05,1.60"/>
    </edge>
    <edge id=":r1c8_1" function="internal">
        <lane id=":r1c8_1_0" index="0" speed="3.90" length="2.58" width="3.20" shape="25.05,-1.60 25.75,-1.70 26.25,-2.00 26.55,-2.50 26.65,-3.20"/>
    </edge>
    <edge id=":r2b1_0" function="internal">
        <lane id=":r2b1_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.25,-17.40 1.25,-17.40"/>
    </edge>
    <edge id=":r2b1_1" function="internal">
        <lane id=":r2b1_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.25,-20.60 1.25,-20.60"/>
    </edge>
    <edge id=":r2b2_0" function="internal">
        <lane id=":r2b2_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="3.75,-17.40 3.75,-17.40"/>
    </edge>
    <edge id=":r2b2_1" function="internal">
        <lane id=":r2b2_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="3.75,-20.60 3.75,-20.60"/>
    </edge>
    <edge id=":r2b3_0" function="internal">
        <lane id=":r2b3_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="6.25,-17.40 6.25,-17.40"/>
    </edge>
    <edge id=":r2b3_1" function="internal">
        <lane id=":r2b3_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="6.25,-20.60 6.25,-20.60"/>
    </edge>
    <edge id=":r2b4_0" function="internal">
        <lane id=":r2b4_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="8.75,-17.40 8.75,-17.40"/>
    </edge>
    <edge id=":r2b4_1" function="internal">
        <lane id=":r2b4_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="8.75,-20.60 8.75,-20.60"/>
    </edge>
    <edge id=":r2b5_0" function="internal">
        <lane id=":r2b5_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="11.25,-17.40 11.25,-17.40"/>
    </edge>
    <edge id=":r2b5_1" function="internal">
        <lane id=":r2b5_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="11.25,-20.60 11.25,-20.60"/>
    </edge>
    <edge id=":r2b6_0" function="internal">
        <lane id=":r2b6_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="13.75,-17.40 13.75,-17.40"/>
    </edge>
    <edge id=":r2b6_1" function="internal">
        <lane id=":r2b6_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="13.75,-20.60 13.75,-20.60"/>
    </edge>
    <edge id=":r2b7_0" function="internal">
        <lane id=":r2b7_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="16.25,-17.40 16.25,-17.40"/>
    </edge>
    <edge id=":r2b7_1" function="internal">
        <lane id=":r2b7_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="16.25,-20.60 16.25,-20.60"/>
    </edge>
    <edge id=":r2c1_0" function="internal">
        <lane id=":r2c1_0_0" index="0" speed="13.89" length="14.40" width="3.20" shape="-12.35,-11.80 -12.35,-26.20"/>
    </edge>
    <edge id=":r2c1_1" function="internal">
        <lane id=":r2c1_1_0" index="0" speed="8.00" length="4.07" width="3.20" shape="-12.35,-11.80 -11.80,-15.65 -11.71,-15.80"/>
    </edge>
    <edge id=":r2c1_6" function="internal">
        <lane id=":r2c1_6_0" index="0" speed="8.00" length="10.13" width="3.20" shape="-11.71,-15.80 -10.15,-18.40 -7.40,-20.05 -3.55,-20.60"/>
    </edge>
    <edge id=":r2c1_2" function="internal">
        <lane id=":r2c1_2_0" index="0" speed="6.51" length="9.03" width="3.20" shape="-3.55,-17.40 -6.00,-17.05 -7.75,-16.00 -8.80,-14.25 -9.15,-11.80"/>
    </edge>
    <edge id=":r2c1_3" function="internal">
        <lane id=":r2c1_3_0" index="0" speed="8.00" length="14.19" width="3.20" shape="-3.55,-17.40 -7.40,-17.95 -10.15,-19.60 -11.80,-22.35 -12.35,-26.20"/>
    </edge>
    <edge id=":r2c1_4" function="internal">
        <lane id=":r2c1_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="-9.15,-26.20 -8.80,-23.75 -7.75,-22.00 -6.00,-20.95 -3.55,-20.60"/>
    </edge>
    <edge id=":r2c1_5" function="internal">
        <lane id=":r2c1_5_0" index="0" speed="13.89" length="14.40" width="3.20" shape="-9.15,-26.20 -9.15,-11.80"/>
    </edge>
    <edge id=":r2c8_0" function="internal">
        <lane id=":r2c8_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="26.65,-11.80 26.30,-14.25 25.25,-16.00 23.50,-17.05 21.05,-17.40"/>
    </edge>
    <edge id=":r2c8_1" function="internal">
        <lane id=":r2c8_1_0" index="0" speed="13.89" length="14.40" width="3.20" shape="26.65,-11.80 26.65,-26.20"/>
    </edge>
    <edge id=":r2c8_2" function="internal">
        <lane id=":r2c8_2_0" index="0" speed="13.89" length="14.40" width="3.20" shape="29.85,-26.20 29.85,-11.80"/>
    </edge>
    <edge id=":r2c8_3" function="internal">
        <lane id=":r2c8_3_0" index="0" speed="8.00" length="4.07" width="3.20" shape="29.85,-26.20 29.30,-22.35 29.21,-22.20"/>
    </edge>
    <edge id=":r2c8_6" function="internal">
        <lane id=":r2c8_6_0" index="0" speed="8.00" length="10.13" width="3.20" shape="29.21,-22.20 27.65,-19.60 24.90,-17.95 21.05,-17.40"/>
    </edge>
    <edge id=":r2c8_4" function="internal">
        <lane id=":r2c8_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="21.05,-20.60 23.50,-20.95 25.25,-22.00 26.30,-23.75 26.65,-26.20"/>
    </edge>
    <edge id=":r2c8_5" function="internal">
        <lane id=":r2c8_5_0" index="0" speed="8.00" length="14.19" width="3.20" shape="21.05,-20.60 24.90,-20.05 27.65,-18.40 29.30,-15.65 29.85,-11.80"/>
    </edge>
    <edge id=":r3b1_0" function="internal">
        <lane id=":r3b1_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.25,-36.40 1.25,-36.40"/>
    </edge>
    <edge id=":r3b1_1" function="internal">
        <lane id=":r3b1_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.25,-39.60 1.25,-39.60"/>
    </edge>
    <edge id=":r3b2_0" function="internal">
        <lane id=":r3b2_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="3.75,-36.40 3.75,-36.40"/>
    </edge>
    <edge id=":r3b2_1" function="internal">
        <lane id=":r3b2_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="3.75,-39.60 3.75,-39.60"/>
    </edge>
    <edge id=":r3b3_0" function="internal">
        <lane id=":r3b3_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="6.25,-36.40 6.25,-36.40"/>
    </edge>
    <edge id=":r3b3_1" function="internal">
        <lane id=":r3b3_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="6.25,-39.60 6.25,-39.60"/>
    </edge>
    <edge id=":r3b4_0" function="internal">
        <lane id=":r3b4_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="8.75,-36.40 8.75,-36.40"/>
    </edge>
    <edge id=":r3b4_1" function="internal">
        <lane id=":r3b4_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="8.75,-39.60 8.75,-39.60"/>
    </edge>
    <edge id=":r3b5_0" function="internal">
        <lane id=":r3b5_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="11.25,-36.40 11.25,-36.40"/>
    </edge>
    <edge id=":r3b5_1" function="internal">
        <lane id=":r3b5_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="11.25,-39.60 11.25,-39.60"/>
    </edge>
    <edge id=":r3b6_0" function="internal">
        <lane id=":r3b6_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="13.75,-36.40 13.75,-36.40"/>
    </edge>
    <edge id=":r3b6_1" function="internal">
        <lane id=":r3b6_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="13.75,-39.60 13.75,-39.60"/>
    </edge>
    <edge id=":r3b7_0" function="internal">
        <lane id=":r3b7_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="16.25,-36.40 16.25,-36.40"/>
    </edge>
    <edge id=":r3b7_1" function="internal">
        <lane id=":r3b7_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="16.25,-39.60 16.25,-39.60"/>
    </edge>
    <edge id=":r3c1_0" function="internal">
        <lane id=":r3c1_0_0" index="0" speed="6.08" length="7.74" width="3.20" shape="-12.35,-34.80 -12.05,-36.90 -11.15,-38.40 -9.65,-39.30 -7.55,-39.60"/>
    </edge>
    <edge id=":r3c1_1" function="internal">
        <lane id=":r3c1_1_0" index="0" speed="3.90" length="2.58" width="3.20" shape="-7.55,-36.40 -8.25,-36.30 -8.75,-36.00 -9.05,-35.50 -9.15,-34.80"/>
    </edge>
    <edge id=":r3c8_0" function="internal">
        <lane id=":r3c8_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="26.65,-30.80 26.30,-33.25 25.25,-35.00 23.50,-36.05 21.05,-36.40"/>
    </edge>
    <edge id=":r3c8_1" function="internal">
        <lane id=":r3c8_1_0" index="0" speed="8.00" length="14.19" width="3.20" shape="26.65,-30.80 27.20,-34.65 28.85,-37.40 31.60,-39.05 35.45,-39.60"/>
    </edge>
    <edge id=":r3c8_2" function="internal">
        <lane id=":r3c8_2_0" index="0" speed="6.51" length="9.03" width="3.20" shape="35.45,-36.40 33.00,-36.05 31.25,-35.00 30.20,-33.25 29.85,-30.80"/>
    </edge>
    <edge id=":r3c8_3" function="internal">
        <lane id=":r3c8_3_0" index="0" speed="13.89" length="14.40" width="3.20" shape="35.45,-36.40 21.05,-36.40"/>
    </edge>
    <edge id=":r3c8_4" function="internal">
        <lane id=":r3c8_4_0" index="0" speed="13.89" length="14.40" width="3.20" shape="21.05,-39.60 35.45,-39.60"/>
    </edge>
    <edge id=":r3c8_5" function="internal">
        <lane id=":r3c8_5_0" index="0" speed="8.00" length="4.07" width="3.20" shape="21.05,-39.60 24.90,-39.05 25.05,-38.96"/>
    </edge>
    <edge id=":r3c8_6" function="internal">
        <lane id=":r3c8_6_0" index="0" speed="8.00" length="10.13" width="3.20" shape="25.05,-38.96 27.65,-37.40 29.30,-34.65 29.85,-30.80"/>
    </edge>

    <edge id="entrance" from="outside" to="gate" priority="-1">
        <lane id="entrance_0" index="0" speed="13.89" length="20.00" width="3.20" shape="60.25,-36.40 40.25,-36.40"/>
    </edge>
    <edge id="exit" from="r3c8" to="gate" priority="-1">
        <lane id="exit_0" index="0" speed="13.89" length="4.80" width="3.20" shape="35.45,-39.60 40.25,-39.60"/>
    </edge>
    <edge id="leave" from="gate" to="outside" priority="-1">
        <lane id="leave_0" index="0" speed="13.89" length="20.00" width="3.20" shape="40.25,-39.60 60.25,-39.60"/>
    </edge>
    <edge id="r1c1-r1c2" from="r1c1" to="r1b1" priority="-1">
        <lane id="r1c1-r1c2_0" index="0" speed="13.89" length="8.80" width="3.20" shape="-7.55,-1.60 1.25,-1.60"/>
    </edge>
    <edge id="r1c1.n" from="r2c1" to="r1c1" priority="-1">
        <lane id="r1c1.n_0" index="0" speed="13.89" length="8.60" width="3.20" shape="-9.15,-11.80 -9.15,-3.20"/>
    </edge>
    <edge id="r1c1.w" from="r1b1" to="r1c1" priority="-1">
        <lane id="r1c1.w_0" index="0" speed="13.89" length="8.80" width="3.20" shape="1.25,1.60 -7.55,1.60"/>
    </edge>
    <edge id="r1c2.e" from="r1b1" to="r1b2" priority="-1">
        <lane id="r1c2.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="1.25,-1.60 3.75,-1.60"/>
    </edge>
    <edge id="r1c2.w" from="r1b2" to="r1b1" priority="-1">
        <lane id="r1c2.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="3.75,1.60 1.25,1.60"/>
    </edge>
    <edge id="r1c3.e" from="r1b2" to="r1b3" priority="-1">
        <lane id="r1c3.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="3.75,-1.60 6.25,-1.60"/>
    </edge>
    <edge id="r1c3.w" from="r1b3" to="r1b2" priority="-1">
        <lane id="r1c3.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="6.25,1.60 3.75,1.60"/>
    </edge>
    <edge id="r1c4.e" from="r1b3" to="r1b4" priority="-1">
        <lane id="r1c4.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="6.25,-1.60 8.75,-1.60"/>
    </edge>
    <edge id="r1c4.w" from="r1b4" to="r1b3" priority="-1">
        <lane id="r1c4.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="8.75,1.60 6.25,1.60"/>
    </edge>
    <edge id="r1c5.e" from="r1b4" to="r1b5" priority="-1">
        <lane id="r1c5.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="8.75,-1.60 11.25,-1.60"/>
    </edge>
    <edge id="r1c5.w" from="r1b5" to="r1b4" priority="-1">
        <lane id="r1c5.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="11.25,1.60 8.75,1.60"/>
    </edge>
    <edge id="r1c6.e" from="r1b5" to="r1b6" priority="-1">
        <lane id="r1c6.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="11.25,-1.60 13.75,-1.60"/>
    </edge>
    <edge id="r1c6.w" from="r1b6" to="r1b5" priority="-1">
        <lane id="r1c6.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="13.75,1.60 11.25,1.60"/>
    </edge>
    <edge id="r1c7.e" from="r1b6" to="r1b7" priority="-1">
        <lane id="r1c7.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="13.75,-1.60 16.25,-1.60"/>
    </edge>
    <edge id="r1c7.w" from="r1b7" to="r1b6" priority="-1">
        <lane id="r1c7.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="16.25,1.60 13.75,1.60"/>
    </edge>
    <edge id="r1c8-r1c7" from="r1c8" to="r1b7" priority="-1">
        <lane id="r1c8-r1c7_0" index="0" speed="13.89" length="8.80" width="3.20" shape="25.05,1.60 16.25,1.60"/>
    </edge>
    <edge id="r1c8.e" from="r1b7" to="r1c8" priority="-1">
        <lane id="r1c8.e_0" index="0" speed="13.89" length="8.80" width="3.20" shape="16.25,-1.60 25.05,-1.60"/>
    </edge>
    <edge id="r1c8.n" from="r2c8" to="r1c8" priority="-1">
        <lane id="r1c8.n_0" index="0" speed="13.89" length="8.60" width="3.20" shape="29.85,-11.80 29.85,-3.20"/>
    </edge>
    <edge id="r2c1-r2c2" from="r2c1" to="r2b1" priority="-1">
        <lane id="r2c1-r2c2_0" index="0" speed="13.89" length="4.80" width="3.20" shape="-3.55,-20.60 1.25,-20.60"/>
    </edge>
    <edge id="r2c1.n" from="r3c1" to="r2c1" priority="-1">
        <lane id="r2c1.n_0" index="0" speed="13.89" length="8.60" width="3.20" shape="-9.15,-34.80 -9.15,-26.20"/>
    </edge>
    <edge id="r2c1.s" from="r1c1" to="r2c1" priority="-1">
        <lane id="r2c1.s_0" index="0" speed="13.89" length="8.60" width="3.20" shape="-12.35,-3.20 -12.35,-11.80"/>
    </edge>
    <edge id="r2c1.w" from="r2b1" to="r2c1" priority="-1">
        <lane id="r2c1.w_0" index="0" speed="13.89" length="4.80" width="3.20" shape="1.25,-17.40 -3.55,-17.40"/>
    </edge>
    <edge id="r2c2.e" from="r2b1" to="r2b2" priority="-1">
        <lane id="r2c2.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="1.25,-20.60 3.75,-20.60"/>
    </edge>
    <edge id="r2c2.w" from="r2b2" to="r2b1" priority="-1">
        <lane id="r2c2.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="3.75,-17.40 1.25,-17.40"/>
    </edge>
    <edge id="r2c3.e" from="r2b2" to="r2b3" priority="-1">
        <lane id="r2c3.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="3.75,-20.60 6.25,-20.60"/>
    </edge>
    <edge id="r2c3.w" from="r2b3" to="r2b2" priority="-1">
        <lane id="r2c3.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="6.25,-17.40 3.75,-17.40"/>
    </edge>
    <edge id="r2c4.e" from="r2b3" to="r2b4" priority="-1">
        <lane id="r2c4.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="6.25,-20.60 8.75,-20.60"/>
    </edge>
    <edge id="r2c4.w" from="r2b4" to="r2b3" priority="-1">
        <lane id="r2c4.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="8.75,-17.40 6.25,-17.40"/>
    </edge>
    <edge id="r2c5.e" from="r2b4" to="r2b5" priority="-1">
        <lane id="r2c5.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="8.75,-20.60 11.25,-20.60"/>
    </edge>
    <edge id="r2c5.w" from="r2b5" to="r2b4" priority="-1">
        <lane id="r2c5.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="11.25,-17.40 8.75,-17.40"/>
    </edge>
    <edge id="r2c6.e" from="r2b5" to="r2b6" priority="-1">
        <lane id="r2c6.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="11.25,-20.60 13.75,-20.60"/>
    </edge>
    <edge id="r2c6.w" from="r2b6" to="r2b5" priority="-1">
        <lane id="r2c6.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="13.75,-17.40 11.25,-17.40"/>
    </edge>
    <edge id="r2c7.e" from="r2b6" to="r2b7" priority="-1">
        <lane id="r2c7.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="13.75,-20.60 16.25,-20.60"/>
    </edge>
    <edge id="r2c7.w" from="r2b7" to="r2b6" priority="-1">
        <lane id="r2c7.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="16.25,-17.40 13.75,-17.40"/>
    </edge>
    <edge id="r2c8-r2c7" from="r2c8" to="r2b7" priority="-1">
        <lane id="r2c8-r2c7_0" index="0" speed="13.89" length="4.80" width="3.20" shape="21.05,-17.40 16.25,-17.40"/>
    </edge>
    <edge id="r2c8.e" from="r2b7" to="r2c8" priority="-1">
        <lane id="r2c8.e_0" index="0" speed="13.89" length="4.80" width="3.20" shape="16.25,-20.60 21.05,-20.60"/>
    </edge>
    <edge id="r2c8.n" from="r3c8" to="r2c8" priority="-1">
        <lane id="r2c8.n_0" index="0" speed="13.89" length="4.60" width="3.20" shape="29.85,-30.80 29.85,-26.20"/>
    </edge>
    <edge id="r2c8.s" from="r1c8" to="r2c8" priority="-1">
        <lane id="r2c8.s_0" index="0" speed="13.89" length="8.60" width="3.20" shape="26.65,-3.20 26.65,-11.80"/>
    </edge>
    <edge id="r3c1-r3c2" from="r3c1" to="r3b1" priority="-1">
        <lane id="r3c1-r3c2_0" index="0" speed="13.89" length="8.80" width="3.20" shape="-7.55,-39.60 1.25,-39.60"/>
    </edge>
    <edge id="r3c1.s" from="r2c1" to="r3c1" priority="-1">
        <lane id="r3c1.s_0" index="0" speed="13.89" length="8.60" width="3.20" shape="-12.35,-26.20 -12.35,-34.80"/>
    </edge>
    <edge id="r3c1.w" from="r3b1" to="r3c1" priority="-1">
        <lane id="r3c1.w_0" index="0" speed="13.89" length="8.80" width="3.20" shape="1.25,-36.40 -7.55,-36.40"/>
    </edge>
    <edge id="r3c2.e" from="r3b1" to="r3b2" priority="-1">
        <lane id="r3c2.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="1.25,-39.60 3.75,-39.60"/>
    </edge>
    <edge id="r3c2.w" from="r3b2" to="r3b1" priority="-1">
        <lane id="r3c2.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="3.75,-36.40 1.25,-36.40"/>
    </edge>
    <edge id="r3c3.e" from="r3b2" to="r3b3" priority="-1">
        <lane id="r3c3.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="3.75,-39.60 6.25,-39.60"/>
    </edge>
    <edge id="r3c3.w" from="r3b3" to="r3b2" priority="-1">
        <lane id="r3c3.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="6.25,-36.40 3.75,-36.40"/>
    </edge>
    <edge id="r3c4.e" from="r3b3" to="r3b4" priority="-1">
        <lane id="r3c4.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="6.25,-39.60 8.75,-39.60"/>
    </edge>
    <edge id="r3c4.w" from="r3b4" to="r3b3" priority="-1">
        <lane id="r3c4.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="8.75,-36.40 6.25,-36.40"/>
    </edge>
    <edge id="r3c5.e" from="r3b4" to="r3b5" priority="-1">
        <lane id="r3c5.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="8.75,-39.60 11.25,-39.60"/>
    </edge>
    <edge id="r3c5.w" from="r3b5" to="r3b4" priority="-1">
        <lane id="r3c5.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="11.25,-36.40 8.75,-36.40"/>
    </edge>
    <edge id="r3c6.e" from="r3b5" to="r3b6" priority="-1">
        <lane id="r3c6.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="11.25,-39.60 13.75,-39.60"/>
    </edge>
    <edge id="r3c6.w" from="r3b6" to="r3b5" priority="-1">
        <lane id="r3c6.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="13.75,-36.40 11.25,-36.40"/>
    </edge>
    <edge id="r3c7.e" from="r3b6" to="r3b7" priority="-1">
        <lane id="r3c7.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="13.75,-39.60 16.25,-39.60"/>
    </edge>
    <edge id="r3c7.w" from="r3b7" to="r3b6" priority="-1">
        <lane id="r3c7.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="16.25,-36.40 13.75,-36.40"/>
    </edge>
    <edge id="r3c8-r3c7" from="r3c8" to="r3b7" priority="-1">
        <lane id="r3c8-r3c7_0" index="0" speed="13.89" length="4.80" width="3.20" shape="21.05,-36.40 16.25,-36.40"/>
    </edge>
    <edge id="r3c8.e" from="r3b7" to="r3c8" priority="-1">
        <lane id="r3c8.e_0" index="0" speed="13.89" length="4.80" width="3.20" shape="16.25,-39.60 21.05,-39.60"/>
    </edge>
    <edge id="r3c8.s" from="r2c8" to="r3c8" priority="-1">
        <lane id="r3c8.s_0" index="0" speed="13.89" length="4.60" width="3.20" shape="26.65,-26.20 26.65,-30.80"/>
    </edge>
    <edge id="r3c8.w" from="gate" to="r3c8" priority="-1">
        <lane id="r3c8.w_0" index="0" speed="13.89" length="4.80" width="3.20" shape="40.25,-36.40 35.45,-36.40"/>
    </edge>

    <junction id="gate" type="priority" x="40.25" y="-38.00" incLanes="entrance_0 exit_0" intLanes=":gate_0_0 :gate_1_0" shape="40.25,-34.80 40.25,-41.20 40.25,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="outside" type="dead_end" x="60.25" y="-38.00" incLanes="leave_0" intLanes="" shape="60.25,-38.00 60.25,-41.20 60.25,-38.00"/>
    <junction id="r1b1" type="priority" x="1.25" y="0.00" incLanes="r1c2.w_0 r1c1-r1c2_0" intLanes=":r1b1_0_0 :r1b1_1_0" shape="1.25,3.20 1.25,-3.20 1.25,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b2" type="priority" x="3.75" y="0.00" incLanes="r1c3.w_0 r1c2.e_0" intLanes=":r1b2_0_0 :r1b2_1_0" shape="3.75,3.20 3.75,-3.20 3.75,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b3" type="priority" x="6.25" y="0.00" incLanes="r1c4.w_0 r1c3.e_0" intLanes=":r1b3_0_0 :r1b3_1_0" shape="6.25,3.20 6.25,-3.20 6.25,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b4" type="priority" x="8.75" y="0.00" incLanes="r1c5.w_0 r1c4.e_0" intLanes=":r1b4_0_0 :r1b4_1_0" shape="8.75,3.20 8.75,-3.20 8.75,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b5" type="priority" x="11.25" y="0.00" incLanes="r1c6.w_0 r1c5.e_0" intLanes=":r1b5_0_0 :r1b5_1_0" shape="11.25,3.20 11.25,-3.20 11.25,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b6" type="priority" x="13.75" y="0.00" incLanes="r1c7.w_0 r1c6.e_0" intLanes=":r1b6_0_0 :r1b6_1_0" shape="13.75,3.20 13.75,-3.20 13.75,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b7" type="priority" x="16.25" y="0.00" incLanes="r1c8-r1c7_0 r1c7.e_0" intLanes=":r1b7_0_0 :r1b7_1_0" shape="16.25,3.20 16.25,-3.20 16.25,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1c1" type="priority" x="-10.75" y="0.00" incLanes="r1c1.w_0 r1c1.n_0" intLanes=":r1c1_0_0 :r1c1_1_0" shape="-7.55,3.20 -7.55,-3.20 -13.95,-3.20 -13.24,0.36 -12.35,1.60 -11.11,2.49 -9.51,3.02" radius="4.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1c8" type="priority" x="28.25" y="0.00" incLanes="r1c8.n_0 r1c8.e_0" intLanes=":r1c8_0_0 :r1c8_1_0" shape="31.45,-3.20 25.05,-3.20 25.05,3.20 28.61,2.49 29.85,1.60 30.74,0.36 31.27,-1.24" radius="4.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b1" type="priority" x="1.25" y="-19.00" incLanes="r2c2.w_0 r2c1-r2c2_0" intLanes=":r2b1_0_0 :r2b1_1_0" shape="1.25,-15.80 1.25,-22.20 1.25,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b2" type="priority" x="3.75" y="-19.00" incLanes="r2c3.w_0 r2c2.e_0" intLanes=":r2b2_0_0 :r2b2_1_0" shape="3.75,-15.80 3.75,-22.20 3.75,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b3" type="priority" x="6.25" y="-19.00" incLanes="r2c4.w_0 r2c3.e_0" intLanes=":r2b3_0_0 :r2b3_1_0" shape="6.25,-15.80 6.25,-22.20 6.25,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b4" type="priority" x="8.75" y="-19.00" incLanes="r2c5.w_0 r2c4.e_0" intLanes=":r2b4_0_0 :r2b4_1_0" shape="8.75,-15.80 8.75,-22.20 8.75,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b5" type="priority" x="11.25" y="-19.00" incLanes="r2c6.w_0 r2c5.e_0" intLanes=":r2b5_0_0 :r2b5_1_0" shape="11.25,-15.80 11.25,-22.20 11.25,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b6" type="priority" x="13.75" y="-19.00" incLanes="r2c7.w_0 r2c6.e_0" intLanes=":r2b6_0_0 :r2b6_1_0" shape="13.75,-15.80 13.75,-22.20 13.75,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b7" type="priority" x="16.25" y="-19.00" incLanes="r2c8-r2c7_0 r2c7.e_0" intLanes=":r2b7_0_0 :r2b7_1_0" shape="16.25,-15.80 16.25,-22.20 16.25,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2c1" type="priority" x="-10.75" y="-19.00" incLanes="r2c1.s_0 r2c1.w_0 r2c1.n_0" intLanes=":r2c1_0_0 :r2c1_6_0 :r2c1_2_0 :r2c1_3_0 :r2c1_4_0 :r2c1_5_0" shape="-13.95,-11.80 -7.55,-11.80 -7.11,-14.02 -6.55,-14.80 -5.77,-15.36 -4.77,-15.69 -3.55,-15.80 -3.55,-22.20 -5.77,-22.64 -6.55,-23.20 -7.11,-23.98 -7.44,-24.98 -7.55,-26.20 -13.95,-26.20" radius="4.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="r2c8" type="priority" x="28.25" y="-19.00" incLanes="r2c8.s_0 r2c8.n_0 r2c8.e_0" intLanes=":r2c8_0_0 :r2c8_1_0 :r2c8_2_0 :r2c8_6_0 :r2c8_4_0 :r2c8_5_0" shape="25.05,-11.80 31.45,-11.80 31.45,-26.20 25.05,-26.20 24.61,-23.98 24.05,-23.20 23.27,-22.64 22.27,-22.31 21.05,-22.20 21.05,-15.80 23.27,-15.36 24.05,-14.80 24.61,-14.02 24.94,-13.02" radius="4.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="r3b1" type="priority" x="1.25" y="-38.00" incLanes="r3c2.w_0 r3c1-r3c2_0" intLanes=":r3b1_0_0 :r3b1_1_0" shape="1.25,-34.80 1.25,-41.20 1.25,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b2" type="priority" x="3.75" y="-38.00" incLanes="r3c3.w_0 r3c2.e_0" intLanes=":r3b2_0_0 :r3b2_1_0" shape="3.75,-34.80 3.75,-41.20 3.75,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b3" type="priority" x="6.25" y="-38.00" incLanes="r3c4.w_0 r3c3.e_0" intLanes=":r3b3_0_0 :r3b3_1_0" shape="6.25,-34.80 6.25,-41.20 6.25,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b4" type="priority" x="8.75" y="-38.00" incLanes="r3c5.w_0 r3c4.e_0" intLanes=":r3b4_0_0 :r3b4_1_0" shape="8.75,-34.80 8.75,-41.20 8.75,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b5" type="priority" x="11.25" y="-38.00" incLanes="r3c6.w_0 r3c5.e_0" intLanes=":r3b5_0_0 :r3b5_1_0" shape="11.25,-34.80 11.25,-41.20 11.25,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b6" type="priority" x="13.75" y="-38.00" incLanes="r3c7.w_0 r3c6.e_0" intLanes=":r3b6_0_0 :r3b6_1_0" shape="13.75,-34.80 13.75,-41.20 13.75,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b7" type="priority" x="16.25" y="-38.00" incLanes="r3c8-r3c7_0 r3c7.e_0" intLanes=":r3b7_0_0 :r3b7_1_0" shape="16.25,-34.80 16.25,-41.20 16.25,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3c1" type="priority" x="-10.75" y="-38.00" incLanes="r3c1.s_0 r3c1.w_0" intLanes=":r3c1_0_0 :r3c1_1_0" shape="-13.95,-34.80 -7.55,-34.80 -7.55,-41.20 -11.11,-40.49 -12.35,-39.60 -13.24,-38.36 -13.77,-36.76" radius="4.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3c8" type="priority" x="28.25" y="-38.00" incLanes="r3c8.s_0 r3c8.w_0 r3c8.e_0" intLanes=":r3c8_0_0 :r3c8_1_0 :r3c8_2_0 :r3c8_3_0 :r3c8_4_0 :r3c8_6_0" shape="25.05,-30.80 31.45,-30.80 31.89,-33.02 32.45,-33.80 33.23,-34.36 34.23,-34.69 35.45,-34.80 35.45,-41.20 21.05,-41.20 21.05,-34.80 23.27,-34.36 24.05,-33.80 24.61,-33.02 24.94,-32.02" radius="4.00">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>

    <junction id=":r2c1_6_0" type="internal" x="-11.71" y="-15.80" incLanes=":r2c1_1_0 r2c1.n_0" intLanes=":r2c1_3_0 :r2c1_4_0 :r2c1_5_0"/>
    <junction id=":r2c8_6_0" type="internal" x="29.21" y="-22.20" incLanes=":r2c8_3_0 r2c8.s_0" intLanes=":r2c8_0_0 :r2c8_1_0 :r2c8_5_0"/>
    <junction id=":r3c8_6_0" type="internal" x="25.05" y="-38.96" incLanes=":r3c8_5_0 r3c8.w_0" intLanes=":r3c8_1_0 :r3c8_2_0 :r3c8_3_0"/>

    <connection from="entrance" to="r3c8.w" fromLane="0" toLane="0" via=":gate_0_0" dir="s" state="M"/>
    <connection from="exit" to="leave" fromLane="0" toLane="0" via=":gate_1_0" dir="s" state="M"/>
    <connection from="r1c1-r1c2" to="r1c2.e" fromLane="0" toLane="0" via=":r1b1_1_0" dir="s" state="M"/>
    <connection from="r1c1.n" to="r1c1-r1c2" fromLane="0" toLane="0" via=":r1c1_1_0" dir="r" state="M"/>
    <connection from="r1c1.w" to="r2c1.s" fromLane="0" toLane="0" via=":r1c1_0_0" dir="l" state="M"/>
    <connection from="r1c2.e" to="r1c3.e" fromLane="0" toLane="0" via=":r1b2_1_0" dir="s" state="M"/>
    <connection from="r1c2.w" to="r1c1.w" fromLane="0" toLane="0" via=":r1b1_0_0" dir="s" state="M"/>
    <connection from="r1c3.e" to="r1c4.e" fromLane="0" toLane="0" via=":r1b3_1_0" dir="s" state="M"/>
    <connection from="r1c3.w" to="r1c2.w" fromLane="0" toLane="0" via=":r1b2_0_0" dir="s" state="M"/>
    <connection from="r1c4.e" to="r1c5.e" fromLane="0" toLane="0" via=":r1b4_1_0" dir="s" state="M"/>
    <connection from="r1c4.w" to="r1c3.w" fromLane="0" toLane="0" via=":r1b3_0_0" dir="s" state="M"/>
    <connection from="r1c5.e" to="r1c6.e" fromLane="0" toLane="0" via=":r1b5_1_0" dir="s" state="M"/>
    <connection from="r1c5.w" to="r1c4.w" fromLane="0" toLane="0" via=":r1b4_0_0" dir="s" state="M"/>
    <connection from="r1c6.e" to="r1c7.e" fromLane="0" toLane="0" via=":r1b6_1_0" dir="s" state="M"/>
    <connection from="r1c6.w" to="r1c5.w" fromLane="0" toLane="0" via=":r1b5_0_0" dir="s" state="M"/>
    <connection from="r1c7.e" to="r1c8.e" fromLane="0" toLane="0" via=":r1b7_1_0" dir="s" state="M"/>
    <connection from="r1c7.w" to="r1c6.w" fromLane="0" toLane="0" via=":r1b6_0_0" dir="s" state="M"/>
    <connection from="r1c8-r1c7" to="r1c7.w" fromLane="0" toLane="0" via=":r1b7_0_0" dir="s" state="M"/>
    <connection from="r1c8.e" to="r2c8.s" fromLane="0" toLane="0" via=":r1c8_1_0" dir="r" state="M"/>
    <connection from="r1c8.n" to="r1c8-r1c7" fromLane="0" toLane="0" via=":r1c8_0_0" dir="l" state="M"/>
    <connection from="r2c1-r2c2" to="r2c2.e" fromLane="0" toLane="0" via=":r2b1_1_0" dir="s" state="M"/>
    <connection from="r2c1.n" to="r2c1-r2c2" fromLane="0" toLane="0" via=":r2c1_4_0" dir="r" state="M"/>
    <connection from="r2c1.n" to="r1c1.n" fromLane="0" toLane="0" via=":r2c1_5_0" dir="s" state="M"/>
    <connection from="r2c1.s" to="r3c1.s" fromLane="0" toLane="0" via=":r2c1_0_0" dir="s" state="M"/>
    <connection from="r2c1.s" to="r2c1-r2c2" fromLane="0" toLane="0" via=":r2c1_1_0" dir="l" state="m"/>
    <connection from="r2c1.w" to="r1c1.n" fromLane="0" toLane="0" via=":r2c1_2_0" dir="r" state="m"/>
    <connection from="r2c1.w" to="r3c1.s" fromLane="0" toLane="0" via=":r2c1_3_0" dir="l" state="m"/>
    <connection from="r2c2.e" to="r2c3.e" fromLane="0" toLane="0" via=":r2b2_1_0" dir="s" state="M"/>
    <connection from="r2c2.w" to="r2c1.w" fromLane="0" toLane="0" via=":r2b1_0_0" dir="s" state="M"/>
    <connection from="r2c3.e" to="r2c4.e" fromLane="0" toLane="0" via=":r2b3_1_0" dir="s" state="M"/>
    <connection from="r2c3.w" to="r2c2.w" fromLane="0" toLane="0" via=":r2b2_0_0" dir="s" state="M"/>
    <connection from="r2c4.e" to="r2c5.e" fromLane="0" toLane="0" via=":r2b4_1_0" dir="s" state="M"/>
    <connection from="r2c4.w" to="r2c3.w" fromLane="0" toLane="0" via=":r2b3_0_0" dir="s" state="M"/>
    <connection from="r2c5.e" to="r2c6.e" fromLane="0" toLane="0" via=":r2b5_1_0" dir="s" state="M"/>
    <connection from="r2c5.w" to="r2c4.w" fromLane="0" toLane="0" via=":r2b4_0_0" dir="s" state="M"/>
    <connection from="r2c6.e" to="r2c7.e" fromLane="0" toLane="0" via=":r2b6_1_0" dir="s" state="M"/>
    <connection from="r2c6.w" to="r2c5.w" fromLane="0" toLane="0" via=":r2b5_0_0" dir="s" state="M"/>
    <connection from="r2c7.e" to="r2c8.e" fromLane="0" toLane="0" via=":r2b7_1_0" dir="s" state="M"/>
    <connection from="r2c7.w" to="r2c6.w" fromLane="0" toLane="0" via=":r2b6_0_0" dir="s" state="M"/>
    <connection from="r2c8-r2c7" to="r2c7.w" fromLane="0" toLane="0" via=":r2b7_0_0" dir="s" state="M"/>
    <connection from="r2c8.e" to="r3c8.s" fromLane="0" toLane="0" via=":r2c8_4_0" dir="r" state="m"/>
    <connection from="r2c8.e" to="r1c8.n" fromLane="0" toLane="0" via=":r2c8_5_0" dir="l" state="m"/>
    <connection from="r2c8.n" to="r1c8.n" fromLane="0" toLane="0" via=":r2c8_2_0" dir="s" state="M"/>
    <connection from="r2c8.n" to="r2c8-r2c7" fromLane="0" toLane="0" via=":r2c8_3_0" dir="l" state="m"/>
    <connection from="r2c8.s" to="r2c8-r2c7" fromLane="0" toLane="0" via=":r2c8_0_0" dir="r" state="M"/>
    <connection from="r2c8.s" to="r3c8.s" fromLane="0" toLane="0" via=":r2c8_1_0" dir="s" state="M"/>
    <connection from="r3c1-r3c2" to="r3c2.e" fromLane="0" toLane="0" via=":r3b1_1_0" dir="s" state="M"/>
    <connection from="r3c1.s" to="r3c1-r3c2" fromLane="0" toLane="0" via=":r3c1_0_0" dir="l" state="M"/>
    <connection from="r3c1.w" to="r2c1.n" fromLane="0" toLane="0" via=":r3c1_1_0" dir="r" state="M"/>
    <connection from="r3c2.e" to="r3c3.e" fromLane="0" toLane="0" via=":r3b2_1_0" dir="s" state="M"/>
    <connection from="r3c2.w" to="r3c1.w" fromLane="0" toLane="0" via=":r3b1_0_0" dir="s" state="M"/>
    <connection from="r3c3.e" to="r3c4.e" fromLane="0" toLane="0" via=":r3b3_1_0" dir="s" state="M"/>
    <connection from="r3c3.w" to="r3c2.w" fromLane="0" toLane="0" via=":r3b2_0_0" dir="s" state="M"/>
    <connection from="r3c4.e" to="r3c5.e" fromLane="0" toLane="0" via=":r3b4_1_0" dir="s" state="M"/>
    <connection from="r3c4.w" to="r3c3.w" fromLane="0" toLane="0" via=":r3b3_0_0" dir="s" state="M"/>
    <connection from="r3c5.e" to="r3c6.e" fromLane="0" toLane="0" via=":r3b5_1_0" dir="s" state="M"/>
    <connection from="r3c5.w" to="r3c4.w" fromLane="0" toLane="0" via=":r3b4_0_0" dir="s" state="M"/>
    <connection from="r3c6.e" to="r3c7.e" fromLane="0" toLane="0" via=":r3b6_1_0" dir="s" state="M"/>
    <connection from="r3c6.w" to="r3c5.w" fromLane="0" toLane="0" via=":r3b5_0_0" dir="s" state="M"/>
    <connection from="r3c7.e" to="r3c8.e" fromLane="0" toLane="0" via=":r3b7_1_0" dir="s" state="M"/>
    <connection from="r3c7.w" to="r3c6.w" fromLane="0" toLane="0" via=":r3b6_0_0" dir="s" state="M"/>
    <connection from="r3c8-r3c7" to="r3c7.w" fromLane="0" toLane="0" via=":r3b7_0_0" dir="s" state="M"/>
    <connection from="r3c8.e" to="exit" fromLane="0" toLane="0" via=":r3c8_4_0" dir="s" state="M"/>
    <connection from="r3c8.e" to="r2c8.n" fromLane="0" toLane="0" via=":r3c8_5_0" dir="l" state="m"/>
    <connection from="r3c8.s" to="r3c8-r3c7" fromLane="0" toLane="0" via=":r3c8_0_0" dir="r" state="m"/>
    <connection from="r3c8.s" to="exit" fromLane="0" toLane="0" via=":r3c8_1_0" dir="l" state="m"/>
    <connection from="r3c8.w" to="r2c8.n" fromLane="0" toLane="0" via=":r3c8_2_0" dir="r" state="M"/>
    <connection from="r3c8.w" to="r3c8-r3c7" fromLane="0" toLane="0" via=":r3c8_3_0" dir="s" state="M"/>

    <connection from=":gate_0" to="r3c8.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gate_1" to="leave" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b1_0" to="r1c1.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b1_1" to="r1c2.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b2_0" to="r1c2.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b2_1" to="r1c3.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b3_0" to="r1c3.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b3_1" to="r1c4.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b4_0" to="r1c4.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b4_1" to="r1c5.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b5_0" to="r1c5.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b5_1" to="r1c6.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b6_0" to="r1c6.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b6_1" to="r1c7.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b7_0" to="r1c7.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b7_1" to="r1c8.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1c1_0" to="r2c1.s" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r1c1_1" to="r1c1-r1c2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r1c8_0" to="r1c8-r1c7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r1c8_1" to="r2c8.s" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r2b1_0" to="r2c1.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b1_1" to="r2c2.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b2_0" to="r2c2.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b2_1" to="r2c3.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b3_0" to="r2c3.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b3_1" to="r2c4.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b4_0" to="r2c4.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b4_1" to="r2c5.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b5_0" to="r2c5.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b5_1" to="r2c6.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b6_0" to="r2c6.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b6_1" to="r2c7.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b7_0" to="r2c7.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b7_1" to="r2c8.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2c1_0" to="r3c1.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2c1_1" to="r2c1-r2c2" fromLane="0" toLane="0" via=":r2c1_6_0" dir="l" state="m"/>
    <connection from=":r2c1_6" to="r2c1-r2c2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r2c1_2" to="r1c1.n" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r2c1_3" to="r3c1.s" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r2c1_4" to="r2c1-r2c2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r2c1_5" to="r1c1.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2c8_0" to="r2c8-r2c7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r2c8_1" to="r3c8.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2c8_2" to="r1c8.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2c8_3" to="r2c8-r2c7" fromLane="0" toLane="0" via=":r2c8_6_0" dir="l" state="m"/>
    <connection from=":r2c8_6" to="r2c8-r2c7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r2c8_4" to="r3c8.s" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r2c8_5" to="r1c8.n" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r3b1_0" to="r3c1.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b1_1" to="r3c2.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b2_0" to="r3c2.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b2_1" to="r3c3.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b3_0" to="r3c3.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b3_1" to="r3c4.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b4_0" to="r3c4.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b4_1" to="r3c5.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b5_0" to="r3c5.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b5_1" to="r3c6.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b6_0" to="r3c6.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b6_1" to="r3c7.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b7_0" to="r3c7.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b7_1" to="r3c8.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3c1_0" to="r3c1-r3c2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r3c1_1" to="r2c1.n" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r3c8_0" to="r3c8-r3c7" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r3c8_1" to="exit" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r3c8_2" to="r2c8.n" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r3c8_3" to="r3c8-r3c7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3c8_4" to="exit" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3c8_5" to="r2c8.n" fromLane="0" toLane="0" via=":r3c8_6_0" dir="l" state="m"/>
    <connection from=":r3c8_6" to="r2c8.n" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
