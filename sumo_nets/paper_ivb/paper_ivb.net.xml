<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-10.65,-38.00,58.85,0.00" origBoundary="-10.65,-38.00,58.85,-0.00" projParameter="!"/>

    <edge id=":gate_0" function="internal">
        <lane id=":gate_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="38.85,-36.40 38.85,-36.40"/>
    </edge>
    <edge id=":gate_1" function="internal">
        <lane id=":gate_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="38.85,-39.60 38.85,-39.60"/>
    </edge>
    <edge id=":r1b1_0" function="internal">
        <lane id=":r1b1_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.35,1.60 1.35,1.60"/>
    </edge>
    <edge id=":r1b1_1" function="internal">
        <lane id=":r1b1_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.35,-1.60 1.35,-1.60"/>
    </edge>
    <edge id=":r1b2_0" function="internal">
        <lane id=":r1b2_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="4.05,1.60 4.05,1.60"/>
    </edge>
    <edge id=":r1b2_1" function="internal">
        <lane id=":r1b2_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="4.05,-1.60 4.05,-1.60"/>
    </edge>
    <edge id=":r1b3_0" function="internal">
        <lane id=":r1b3_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="6.75,1.60 6.75,1.60"/>
    </edge>
    <edge id=":r1b3_1" function="internal">
        <lane id=":r1b3_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="6.75,-1.60 6.75,-1.60"/>
    </edge>
    <edge id=":r1b4_0" function="internal">
        <lane id=":r1b4_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="9.45,1.60 9.45,1.60"/>
    </edge>
    <edge id=":r1b4_1" function="internal">
        <lane id=":r1b4_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="9.45,-1.60 9.45,-1.60"/>
    </edge>
    <edge id=":r1b5_0" function="internal">
        <lane id=":r1b5_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="12.15,1.60 12.15,1.60"/>
    </edge>
    <edge id=":r1b5_1" function="internal">
        <lane id=":r1b5_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="12.15,-1.60 12.15,-1.60"/>
    </edge>
    <edge id=":r1b6_0" function="internal">
        <lane id=":r1b6_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="14.85,1.60 14.85,1.60"/>
    </edge>
    <edge id=":r1b6_1" function="internal">
        <lane id=":r1b6_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="14.85,-1.60 14.85,-1.60"/>
    </edge>
    <edge id=":r1c1_0" function="internal">
        <lane id=":r1c1_0_0" index="0" speed="6.08" length="7.74" width="3.20" shape="-7.45,1.60 -9.55,1.30 -11.05,0.40 -11.95,-1.10 -12.25,-3.20"/>
    </edge>
    <edge id=":r1c1_1" function="internal">
        <lane id=":r1c1_1_0" index="0" speed="3.90" length="2.58" width="3.20" shape="-9.05,-3.20 -8.95,-2.50 -8.65,-2.00 -8.15,-1.70 -7.45,-1.60"/>
    </edge>
    <edge id=":r1c7_0" function="internal">
        <lane id=":r1c7_0_0" index="0" speed="6.08" length="7.74" width="3.20" shape="28.45,-3.20 28.15,-1.10 27.25,0.40 25.75,1.30 23.65,1.60"/>
    </edge>
    <edge id=":r1c7_1" function="internal">
        <lane id=":r1c7_1_0" index="0" speed="3.90" length="2.58" width="3.20" shape="23.65,-1.60 24.35,-1.70 24.85,-2.00 25.15,-2.50 25.25,-3.20"/>
    </edge>
    <edge id=":r2b1_0" function="internal">
        <lane id=":r2b1_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.35,-17.40 1.35,-17.40"/>
    </edge>
    <edge id=":r2b1_1" function="internal">
        <lane id=":r2b1_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.35,-20.60 1.35,-20.60"/>
    </edge>
    <edge id=":r2b2_0" function="internal">
        <lane id=":r2b2_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="4.05,-17.40 4.05,-17.40"/>
    </edge>
    <edge id=":r2b2_1" function="internal">
        <lane id=":r2b2_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="4.05,-20.60 4.05,-20.60"/>
    </edge>
    <edge id=":r2b3_0" function="internal">
        <lane id=":r2b3_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="6.75,-17.40 6.75,-17.40"/>
    </edge>
    <edge id=":r2b3_1" function="internal">
        <lane id=":r2b3_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="6.75,-20.60 6.75,-20.60"/>
    </edge>
    <edge id=":r2b4_0" function="internal">
        <lane id=":r2b4_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="9.45,-17.40 9.45,-17.40"/>
    </edge>
    <edge id=":r2b4_1" function="internal">
        <lane id=":r2b4_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="9.45,-20.60 9.45,-20.60"/>
    </edge>
    <edge id=":r2b5_0" function="internal">
        <lane id=":r2b5_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="12.15,-17.40 12.15,-17.40"/>
    </edge>
    <edge id=":r2b5_1" function="internal">
        <lane id=":r2b5_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="12.15,-20.60 12.15,-20.60"/>
    </edge>
    <edge id=":r2b6_0" function="internal">
        <lane id=":r2b6_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="14.85,-17.40 14.85,-17.40"/>
    </edge>
    <edge id=":r2b6_1" function="internal">
        <lane id=":r2b6_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="14.85,-20.60 14.85,-20.60"/>
    </edge>
    <edge id=":r2c1_0" function="internal">
        <lane id=":r2c1_0_0" index="0" speed="13.89" length="14.40" width="3.20" shape="-12.25,-11.80 -12.25,-26.20"/>
    </edge>
    <edge id=":r2c1_1" function="internal">
        <lane id=":r2c1_1_0" index="0" speed="8.00" length="4.07" width="3.20" shape="-12.25,-11.80 -11.70,-15.65 -11.61,-15.80"/>
    </edge>
    <edge id=":r2c1_6" function="internal">
        <lane id=":r2c1_6_0" index="0" speed="8.00" length="10.13" width="3.20" shape="-11.61,-15.80 -10.05,-18.40 -7.30,-20.05 -3.45,-20.60"/>
    </edge>
    <edge id=":r2c1_2" function="internal">
        <lane id=":r2c1_2_0" index="0" speed="6.51" length="9.03" width="3.20" shape="-3.45,-17.40 -5.90,-17.05 -7.65,-16.00 -8.70,-14.25 -9.05,-11.80"/>
    </edge>
    <edge id=":r2c1_3" function="internal">
        <lane id=":r2c1_3_0" index="0" speed="8.00" length="14.19" width="3.20" shape="-3.45,-17.40 -7.30,-17.95 -10.05,-19.60 -11.70,-22.35 -12.25,-26.20"/>
    </edge>
    <edge id=":r2c1_4" function="internal">
        <lane id=":r2c1_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="-9.05,-26.20 -8.70,-23.75 -7.65,-22.00 -5.90,-20.95 -3.45,-20.60"/>
    </edge>
    <edge id=":r2c1_5" function="internal">
        <lane id=":r2c1_5_0" index="0" speed="13.89" length="14.40" width="3.20" shape="-9.05,-26.20 -9.05,-11.80"/>
    </edge>
    <edge id=":r2c7_0" function="internal">
        <lane id=":r2c7_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="25.25,-11.80 24.90,-14.25 23.85,-16.00 22.10,-17.05 19.65,-17.40"/>
    </edge>
    <edge id=":r2c7_1" function="internal">
        <lane id=":r2c7_1_0" index="0" speed="13.89" length="14.40" width="3.20" shape="25.25,-11.80 25.25,-26.20"/>
    </edge>
    <edge id=":r2c7_2" function="internal">
        <lane id=":r2c7_2_0" index="0" speed="13.89" length="14.40" width="3.20" shape="28.45,-26.20 28.45,-11.80"/>
    </edge>
    <edge id=":r2c7_3" function="internal">
        <lane id=":r2c7_3_0" index="0" speed="8.00" length="4.07" width="3.20" shape="28.45,-26.20 27.90,-22.35 27.81,-22.20"/>
    </edge>
    <edge id=":r2c7_6" function="internal">
        <lane id=":r2c7_6_0" index="0" speed="8.00" length="10.13" width="3.20" shape="27.81,-22.20 26.25,-19.60 23.50,-17.95 19.65,-17.40"/>
    </edge>
    <edge id=":r2c7_4" function="internal">
        <lane id=":r2c7_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="19.65,-20.60 22.10,-20.95 23.85,-22.00 24.90,-23.75 25.25,-26.20"/>
    </edge>
    <edge id=":r2c7_5" function="internal">
        <lane id=":r2c7_5_0" index="0" speed="8.00" length="14.19" width="3.20" shape="19.65,-20.60 23.50,-20.05 26.25,-18.40 27.90,-15.65 28.45,-11.80"/>
    </edge>
    <edge id=":r3b1_0" function="internal">
        <lane id=":r3b1_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.35,-36.40 1.35,-36.40"/>
    </edge>
    <edge id=":r3b1_1" function="internal">
        <lane id=":r3b1_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.35,-39.60 1.35,-39.60"/>
    </edge>
    <edge id=":r3b2_0" function="internal">
        <lane id=":r3b2_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="4.05,-36.40 4.05,-36.40"/>
    </edge>
    <edge id=":r3b2_1" function="internal">
        <lane id=":r3b2_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="4.05,-39.60 4.05,-39.60"/>
    </edge>
    <edge id=":r3b3_0" function="internal">
        <lane id=":r3b3_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="6.75,-36.40 6.75,-36.40"/>
    </edge>
    <edge id=":r3b3_1" function="internal">
        <lane id=":r3b3_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="6.75,-39.60 6.75,-39.60"/>
    </edge>
    <edge id=":r3b4_0" function="internal">
        <lane id=":r3b4_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="9.45,-36.40 9.45,-36.40"/>
    </edge>
    <edge id=":r3b4_1" function="internal">
        <lane id=":r3b4_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="9.45,-39.60 9.45,-39.60"/>
    </edge>
    <edge id=":r3b5_0" function="internal">
        <lane id=":r3b5_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="12.15,-36.40 12.15,-36.40"/>
    </edge>
    <edge id=":r3b5_1" function="internal">
        <lane id=":r3b5_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="12.15,-39.60 12.15,-39.60"/>
    </edge>
    <edge id=":r3b6_0" function="internal">
        <lane id=":r3b6_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="14.85,-36.40 14.85,-36.40"/>
    </edge>
    <edge id=":r3b6_1" function="internal">
        <lane id=":r3b6_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="14.85,-39.60 14.85,-39.60"/>
    </edge>
    <edge id=":r3c1_0" function="internal">
        <lane id=":r3c1_0_0" index="0" speed="6.08" length="7.74" width="3.20" shape="-12.25,-34.80 -11.95,-36.90 -11.05,-38.40 -9.55,-39.30 -7.45,-39.60"/>
    </edge>
    <edge id=":r3c1_1" function="internal">
        <lane id=":r3c1_1_0" index="0" speed="3.90" length="2.58" width="3.20" shape="-7.45,-36.40 -8.15,-36.30 -8.65,-36.00 -8.95,-35.50 -9.05,-34.80"/>
    </edge>
    <edge id=":r3c7_0" function="internal">
        <lane id=":r3c7_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="25.25,-30.80 24.90,-33.25 23.85,-35.00 22.10,-36.05 19.65,-36.40"/>
    </edge>
    <edge id=":r3c7_1" function="internal">
        <lane id=":r3c7_1_0" index="0" speed="8.00" length="14.19" width="3.20" shape="25.25,-30.80 25.80,-34.65 27.45,-37.40 30.20,-39.05 34.05,-39.60"/>
    </edge>
    <edge id=":r3c7_2" function="internal">
        <lane id=":r3c7_2_0" index="0" speed="6.51" length="9.03" width="3.20" shape="34.05,-36.40 31.60,-36.05 29.85,-35.00 28.80,-33.25 28.45,-30.80"/>
    </edge>
    <edge id=":r3c7_3" function="internal">
        <lane id=":r3c7_3_0" index="0" speed="13.89" length="14.40" width="3.20" shape="34.05,-36.40 19.65,-36.40"/>
    </edge>
    <edge id=":r3c7_4" function="internal">
        <lane id=":r3c7_4_0" index="0" speed="13.89" length="14.40" width="3.20" shape="19.65,-39.60 34.05,-39.60"/>
    </edge>
    <edge id=":r3c7_5" function="internal">
        <lane id=":r3c7_5_0" index="0" speed="8.00" length="4.07" width="3.20" shape="19.65,-39.60 23.50,-39.05 23.65,-38.96"/>
    </edge>
    <edge id=":r3c7_6" function="internal">
        <lane id=":r3c7_6_0" index="0" speed="8.00" length="10.13" width="3.20" shape="23.65,-38.96 26.25,-37.40 27.90,-34.65 28.45,-30.80"/>
    </edge>

    <edge id="entrance" from="outside" to="gate" priority="-1">
        <lane id="entrance_0" index="0" speed="13.89" length="20.00" width="3.20" shape="58.85,-36.40 38.85,-36.40"/>
    </edge>
    <edge id="exit" from="r3c7" to="gate" priority="-1">
        <lane id="exit_0" index="0" speed="13.89" length="4.80" width="3.20" shape="34.05,-39.60 38.85,-39.60"/>
    </edge>
    <edge id="leave" from="gate" to="outside" priority="-1">
        <lane id="leave_0" index="0" speed="13.89" length="20.00" width="3.20" shape="38.85,-39.60 58.85,-39.60"/>
    </edge>
    <edge id="r1c1-r1c2" from="r1c1" to="r1b1" priority="-1">
        <lane id="r1c1-r1c2_0" index="0" speed="13.89" length="8.80" width="3.20" shape="-7.45,-1.60 1.35,-1.60"/>
    </edge>
    <edge id="r1c1.n" from="r2c1" to="r1c1" priority="-1">
        <lane id="r1c1.n_0" index="0" speed="13.89" length="8.60" width="3.20" shape="-9.05,-11.80 -9.05,-3.20"/>
    </edge>
    <edge id="r1c1.w" from="r1b1" to="r1c1" priority="-1">
        <lane id="r1c1.w_0" index="0" speed="13.89" length="8.80" width="3.20" shape="1.35,1.60 -7.45,1.60"/>
    </edge>
    <edge id="r1c2.e" from="r1b1" to="r1b2" priority="-1">
        <lane id="r1c2.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="1.35,-1.60 4.05,-1.60"/>
    </edge>
    <edge id="r1c2.w" from="r1b2" to="r1b1" priority="-1">
        <lane id="r1c2.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="4.05,1.60 1.35,1.60"/>
    </edge>
    <edge id="r1c3.e" from="r1b2" to="r1b3" priority="-1">
        <lane id="r1c3.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="4.05,-1.60 6.75,-1.60"/>
    </edge>
    <edge id="r1c3.w" from="r1b3" to="r1b2" priority="-1">
        <lane id="r1c3.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="6.75,1.60 4.05,1.60"/>
    </edge>
    <edge id="r1c4.e" from="r1b3" to="r1b4" priority="-1">
        <lane id="r1c4.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="6.75,-1.60 9.45,-1.60"/>
    </edge>
    <edge id="r1c4.w" from="r1b4" to="r1b3" priority="-1">
        <lane id="r1c4.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="9.45,1.60 6.75,1.60"/>
    </edge>
    <edge id="r1c5.e" from="r1b4" to="r1b5" priority="-1">
        <lane id="r1c5.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="9.45,-1.60 12.15,-1.60"/>
    </edge>
    <edge id="r1c5.w" from="r1b5" to="r1b4" priority="-1">
        <lane id="r1c5.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="12.15,1.60 9.45,1.60"/>
    </edge>
    <edge id="r1c6.e" from="r1b5" to="r1b6" priority="-1">
        <lane id="r1c6.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="12.15,-1.60 14.85,-1.60"/>
    </edge>
    <edge id="r1c6.w" from="r1b6" to="r1b5" priority="-1">
        <lane id="r1c6.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="14.85,1.60 12.15,1.60"/>
    </edge>
    <edge id="r1c7-r1c6" from="r1c7" to="r1b6" priority="-1">
        <lane id="r1c7-r1c6_0" index="0" speed="13.89" length="8.80" width="3.20" shape="23.65,1.60 14.85,1.60"/>
    </edge>
    <edge id="r1c7.e" from="r1b6" to="r1c7" priority="-1">
        <lane id="r1c7.e_0" index="0" speed="13.89" length="8.80" width="3.20" shape="14.85,-1.60 23.65,-1.60"/>
    </edge>
    <edge id="r1c7.n" from="r2c7" to="r1c7" priority="-1">
        <lane id="r1c7.n_0" index="0" speed="13.89" length="8.60" width="3.20" shape="28.45,-11.80 28.45,-3.20"/>
    </edge>
    <edge id="r2c1-r2c2" from="r2c1" to="r2b1" priority="-1">
        <lane id="r2c1-r2c2_0" index="0" speed="13.89" length="4.80" width="3.20" shape="-3.45,-20.60 1.35,-20.60"/>
    </edge>
    <edge id="r2c1.n" from="r3c1" to="r2c1" priority="-1">
        <lane id="r2c1.n_0" index="0" speed="13.89" length="8.60" width="3.20" shape="-9.05,-34.80 -9.05,-26.20"/>
    </edge>
    <edge id="r2c1.s" from="r1c1" to="r2c1" priority="-1">
        <lane id="r2c1.s_0" index="0" speed="13.89" length="8.60" width="3.20" shape="-12.25,-3.20 -12.25,-11.80"/>
    </edge>
    <edge id="r2c1.w" from="r2b1" to="r2c1" priority="-1">
        <lane id="r2c1.w_0" index="0" speed="13.89" length="4.80" width="3.20" shape="1.35,-17.40 -3.45,-17.40"/>
    </edge>
    <edge id="r2c2.e" from="r2b1" to="r2b2" priority="-1">
        <lane id="r2c2.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="1.35,-20.60 4.05,-20.60"/>
    </edge>
    <edge id="r2c2.w" from="r2b2" to="r2b1" priority="-1">
        <lane id="r2c2.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="4.05,-17.40 1.35,-17.40"/>
    </edge>
    <edge id="r2c3.e" from="r2b2" to="r2b3" priority="-1">
        <lane id="r2c3.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="4.05,-20.60 6.75,-20.60"/>
    </edge>
    <edge id="r2c3.w" from="r2b3" to="r2b2" priority="-1">
        <lane id="r2c3.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="6.75,-17.40 4.05,-17.40"/>
    </edge>
    <edge id="r2c4.e" from="r2b3" to="r2b4" priority="-1">
        <lane id="r2c4.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="6.75,-20.60 9.45,-20.60"/>
    </edge>
    <edge id="r2c4.w" from="r2b4" to="r2b3" priority="-1">
        <lane id="r2c4.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="9.45,-17.40 6.75,-17.40"/>
    </edge>
    <edge id="r2c5.e" from="r2b4" to="r2b5" priority="-1">
        <lane id="r2c5.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="9.45,-20.60 12.15,-20.60"/>
    </edge>
    <edge id="r2c5.w" from="r2b5" to="r2b4" priority="-1">
        <lane id="r2c5.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="12.15,-17.40 9.45,-17.40"/>
    </edge>
    <edge id="r2c6.e" from="r2b5" to="r2b6" priority="-1">
        <lane id="r2c6.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="12.15,-20.60 14.85,-20.60"/>
    </edge>
    <edge id="r2c6.w" from="r2b6" to="r2b5" priority="-1">
        <lane id="r2c6.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="14.85,-17.40 12.15,-17.40"/>
    </edge>
    <edge id="r2c7-r2c6" from="r2c7" to="r2b6" priority="-1">
        <lane id="r2c7-r2c6_0" index="0" speed="13.89" length="4.80" width="3.20" shape="19.65,-17.40 14.85,-17.40"/>
    </edge>
    <edge id="r2c7.e" from="r2b6" to="r2c7" priority="-1">
        <lane id="r2c7.e_0" index="0" speed="13.89" length="4.80" width="3.20" shape="14.85,-20.60 19.65,-20.60"/>
    </edge>
    <edge id="r2c7.n" from="r3c7" to="r2c7" priority="-1">
        <lane id="r2c7.n_0" index="0" speed="13.89" length="4.60" width="3.20" shape="28.45,-30.80 28.45,-26.20"/>
    </edge>
    <edge id="r2c7.s" from="r1c7" to="r2c7" priority="-1">
        <lane id="r2c7.s_0" index="0" speed="13.89" length="8.60" width="3.20" shape="25.25,-3.20 25.25,-11.80"/>
    </edge>
    <edge id="r3c1-r3c2" from="r3c1" to="r3b1" priority="-1">
        <lane id="r3c1-r3c2_0" index="0" speed="13.89" length="8.80" width="3.20" shape="-7.45,-39.60 1.35,-39.60"/>
    </edge>
    <edge id="r3c1.s" from="r2c1" to="r3c1" priority="-1">
        <lane id="r3c1.s_0" index="0" speed="13.89" length="8.60" width="3.20" shape="-12.25,-26.20 -12.25,-34.80"/>
    </edge>
    <edge id="r3c1.w" from="r3b1" to="r3c1" priority="-1">
        <lane id="r3c1.w_0" index="0" speed="13.89" length="8.80" width="3.20" shape="1.35,-36.40 -7.45,-36.40"/>
    </edge>
    <edge id="r3c2.e" from="r3b1" to="r3b2" priority="-1">
        <lane id="r3c2.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="1.35,-39.60 4.05,-39.60"/>
    </edge>
    <edge id="r3c2.w" from="r3b2" to="r3b1" priority="-1">
        <lane id="r3c2.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="4.05,-36.40 1.35,-36.40"/>
    </edge>
    <edge id="r3c3.e" from="r3b2" to="r3b3" priority="-1">
        <lane id="r3c3.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="4.05,-39.60 6.75,-39.60"/>
    </edge>
    <edge id="r3c3.w" from="r3b3" to="r3b2" priority="-1">
        <lane id="r3c3.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="6.75,-36.40 4.05,-36.40"/>
    </edge>
    <edge id="r3c4.e" from="r3b3" to="r3b4" priority="-1">
        <lane id="r3c4.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="6.75,-39.60 9.45,-39.60"/>
    </edge>
    <edge id="r3c4.w" from="r3b4" to="r3b3" priority="-1">
        <lane id="r3c4.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="9.45,-36.40 6.75,-36.40"/>
    </edge>
    <edge id="r3c5.e" from="r3b4" to="r3b5" priority="-1">
        <lane id="r3c5.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="9.45,-39.60 12.15,-39.60"/>
    </edge>
    <edge id="r3c5.w" from="r3b5" to="r3b4" priority="-1">
        <lane id="r3c5.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="12.15,-36.40 9.45,-36.40"/>
    </edge>
    <edge id="r3c6.e" from="r3b5" to="r3b6" priority="-1">
        <lane id="r3c6.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="12.15,-39.60 14.85,-39.60"/>
    </edge>
    <edge id="r3c6.w" from="r3b6" to="r3b5" priority="-1">
        <lane id="r3c6.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="14.85,-36.40 12.15,-36.40"/>
    </edge>
    <edge id="r3c7-r3c6" from="r3c7" to="r3b6" priority="-1">
        <lane id="r3c7-r3c6_0" index="0" speed="13.89" length="4.80" width="3.20" shape="19.65,-36.40 14.85,-36.40"/>
    </edge>
    <edge id="r3c7.e" from="r3b6" to="r3c7" priority="-1">
        <lane id="r3c7.e_0" index="0" speed="13.89" length="4.80" width="3.20" shape="14.85,-39.60 19.65,-39.60"/>
    </edge>
    <edge id="r3c7.s" from="r2c7" to="r3c7" priority="-1">
        <lane id="r3c7.s_0" index="0" speed="13.89" length="4.60" width="3.20" shape="25.25,-26.20 25.25,-30.80"/>
    </edge>
    <edge id="r3c7.w" from="gate" to="r3c7" priority="-1">
        <lane id="r3c7.w_0" index="0" speed="13.89" length="4.80" width="3.20" shape="38.85,-36.40 34.05,-36.40"/>
    </edge>

    <junction id="gate" type="priority" x="38.85" y="-38.00" incLanes="entrance_0 exit_0" intLanes=":gate_0_0 :gate_1_0" shape="38.85,-34.80 38.85,-41.20 38.85,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="outside" type="dead_end" x="58.85" y="-38.00" incLanes="leave_0" intLanes="" shape="58.85,-38.00 58.85,-41.20 58.85,-38.00"/>
    <junction id="r1b1" type="priority" x="1.35" y="0.00" incLanes="r1c2.w_0 r1c1-r1c2_0" intLanes=":r1b1_0_0 :r1b1_1_0" shape="1.35,3.20 1.35,-3.20 1.35,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b2" type="priority" x="4.05" y="0.00" incLanes="r1c3.w_0 r1c2.e_0" intLanes=":r1b2_0_0 :r1b2_1_0" shape="4.05,3.20 4.05,-3.20 4.05,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b3" type="priority" x="6.75" y="0.00" incLanes="r1c4.w_0 r1c3.e_0" intLanes=":r1b3_0_0 :r1b3_1_0" shape="6.75,3.20 6.75,-3.20 6.75,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b4" type="priority" x="9.45" y="0.00" incLanes="r1c5.w_0 r1c4.e_0" intLanes=":r1b4_0_0 :r1b4_1_0" shape="9.45,3.20 9.45,-3.20 9.45,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b5" type="priority" x="12.15" y="0.00" incLanes="r1c6.w_0 r1c5.e_0" intLanes=":r1b5_0_0 :r1b5_1_0" shape="12.15,3.20 12.15,-3.20 12.15,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b6" type="priority" x="14.85" y="0.00" incLanes="r1c7-r1c6_0 r1c6.e_0" intLanes=":r1b6_0_0 :r1b6_1_0" shape="14.85,3.20 14.85,-3.20 14.85,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1c1" type="priority" x="-10.65" y="0.00" incLanes="r1c1.w_0 r1c1.n_0" intLanes=":r1c1_0_0 :r1c1_1_0" shape="-7.45,3.20 -7.45,-3.20 -13.85,-3.20 -13.14,0.36 -12.25,1.60 -11.01,2.49 -9.41,3.02" radius="4.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1c7" type="priority" x="26.85" y="0.00" incLanes="r1c7.n_0 r1c7.e_0" intLanes=":r1c7_0_0 :r1c7_1_0" shape="30.05,-3.20 23.65,-3.20 23.65,3.20 27.21,2.49 28.45,1.60 29.34,0.36 29.87,-1.24" radius="4.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b1" type="priority" x="1.35" y="-19.00" incLanes="r2c2.w_0 r2c1-r2c2_0" intLanes=":r2b1_0_0 :r2b1_1_0" shape="1.35,-15.80 1.35,-22.20 1.35,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b2" type="priority" x="4.05" y="-19.00" incLanes="r2c3.w_0 r2c2.e_0" intLanes=":r2b2_0_0 :r2b2_1_0" shape="4.05,-15.80 4.05,-22.20 4.05,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b3" type="priority" x="6.75" y="-19.00" incLanes="r2c4.w_0 r2c3.e_0" intLanes=":r2b3_0_0 :r2b3_1_0" shape="6.75,-15.80 6.75,-22.20 6.75,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b4" type="priority" x="9.45" y="-19.00" incLanes="r2c5.w_0 r2c4.e_0" intLanes=":r2b4_0_0 :r2b4_1_0" shape="9.45,-15.80 9.45,-22.20 9.45,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b5" type="priority" x="12.15" y="-19.00" incLanes="r2c6.w_0 r2c5.e_0" intLanes=":r2b5_0_0 :r2b5_1_0" shape="12.15,-15.80 12.15,-22.20 12.15,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b6" type="priority" x="14.85" y="-19.00" incLanes="r2c7-r2c6_0 r2c6.e_0" intLanes=":r2b6_0_0 :r2b6_1_0" shape="14.85,-15.80 14.85,-22.20 14.85,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2c1" type="priority" x="-10.65" y="-19.00" incLanes="r2c1.s_0 r2c1.w_0 r2c1.n_0" intLanes=":r2c1_0_0 :r2c1_6_0 :r2c1_2_0 :r2c1_3_0 :r2c1_4_0 :r2c1_5_0" shape="-13.85,-11.80 -7.45,-11.80 -7.01,-14.02 -6.45,-14.80 -5.67,-15.36 -4.67,-15.69 -3.45,-15.80 -3.45,-22.20 -5.67,-22.64 -6.45,-23.20 -7.01,-23.98 -7.34,-24.98 -7.45,-26.20 -13.85,-26.20" radius="4.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="r2c7" type="priority" x="26.85" y="-19.00" incLanes="r2c7.s_0 r2c7.n_0 r2c7.e_0" intLanes=":r2c7_0_0 :r2c7_1_0 :r2c7_2_0 :r2c7_6_0 :r2c7_4_0 :r2c7_5_0" shape="23.65,-11.80 30.05,-11.80 30.05,-26.20 23.65,-26.20 23.21,-23.98 22.65,-23.20 21.87,-22.64 20.87,-22.31 19.65,-22.20 19.65,-15.80 21.87,-15.36 22.65,-14.80 23.21,-14.02 23.54,-13.02" radius="4.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="r3b1" type="priority" x="1.35" y="-38.00" incLanes="r3c2.w_0 r3c1-r3c2_0" intLanes=":r3b1_0_0 :r3b1_1_0" shape="1.35,-34.80 1.35,-41.20 1.35,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b2" type="priority" x="4.05" y="-38.00" incLanes="r3c3.w_0 r3c2.e_0" intLanes=":r3b2_0_0 :r3b2_1_0" shape="4.05,-34.80 4.05,-41.20 4.05,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b3" type="priority" x="6.75" y="-38.00" incLanes="r3c4.w_0 r3c3.e_0" intLanes=":r3b3_0_0 :r3b3_1_0" shape="6.75,-34.80 6.75,-41.20 6.75,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b4" type="priority" x="9.45" y="-38.00" incLanes="r3c5.w_0 r3c4.e_0" intLanes=":r3b4_0_0 :r3b4_1_0" shape="9.45,-34.80 9.45,-41.20 9.45,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b5" type="priority" x="12.15" y="-38.00" incLanes="r3c6.w_0 r3c5.e_0" intLanes=":r3b5_0_0 :r3b5_1_0" shape="12.15,-34.80 12.15,-41.20 12.15,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b6" type="priority" x="14.85" y="-38.00" incLanes="r3c7-r3c6_0 r3c6.e_0" intLanes=":r3b6_0_0 :r3b6_1_0" shape="14.85,-34.80 14.85,-41.20 14.85,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3c1" type="priority" x="-10.65" y="-38.00" incLanes="r3c1.s_0 r3c1.w_0" intLanes=":r3c1_0_0 :r3c1_1_0" shape="-13.85,-34.80 -7.45,-34.80 -7.45,-41.20 -11.01,-40.49 -12.25,-39.60 -13.14,-38.36 -13.67,-36.76" radius="4.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3c7" type="priority" x="26.85" y="-38.00" incLanes="r3c7.s_0 r3c7.w_0 r3c7.e_0" intLanes=":r3c7_0_0 :r3c7_1_0 :r3c7_2_0 :r3c7_3_0 :r3c7_4_0 :r3c7_6_0" shape="23.65,-30.80 30.05,-30.80 30.49,-33.02 31.05,-33.80 31.83,-34.36 32.83,-34.69 34.05,-34.80 34.05,-41.20 19.65,-41.20 19.65,-34.80 21.87,-34.36 22.65,-33.80 23.21,-33.02 23.54,-32.02" radius="4.00">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>

    <junction id=":r2c1_6_0" type="internal" x="-11.61" y="-15.80" incLanes=":r2c1_1_0 r2c1.n_0" intLanes=":r2c1_3_0 :r2c1_4_0 :r2c1_5_0"/>
    <junction id=":r2c7_6_0" type="internal" x="27.81" y="-22.20" incLanes=":r2c7_3_0 r2c7.s_0" intLanes=":r2c7_0_0 :r2c7_1_0 :r2c7_5_0"/>
    <junction id=":r3c7_6_0" type="internal" x="23.65" y="-38.96" incLanes=":r3c7_5_0 r3c7.w_0" intLanes=":r3c7_1_0 :r3c7_2_0 :r3c7_3_0"/>

    <connection from="entrance" to="r3c7.w" fromLane="0" toLane="0" via=":gate_0_0" dir="s" state="M"/>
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
    <connection from="r1c7-r1c6" to="r1c6.w" fromLane="0" toLane="0" via=":r1b6_0_0" dir="s" state="M"/>
    <connection from="r1c7.e" to="r2c7.s" fromLane="0" toLane="0" via=":r1c7_1_0" dir="r" state="M"/>
    <connection from="r1c7.n" to="r1c7-r1c6" fromLane="0" toLane="0" via=":r1c7_0_0" dir="l" state="M"/>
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
    <connection from="r2c7-r2c6" to="r2c6.w" fromLane="0" toLane="0" via=":r2b6_0_0" dir="s" state="M"/>
    <connection from="r2c7.e" to="r3c7.s" fromLane="0" toLane="0" via=":r2c7_4_0" dir="r" state="m"/>
    <connection from="r2c7.e" to="r1c7.n" fromLane="0" toLane="0" via=":r2c7_5_0" dir="l" state="m"/>
    <connection from="r2c7.n" to="r1c7.n" fromLane="0" toLane="0" via=":r2c7_2_0" dir="s" state="M"/>
    <connection from="r2c7.n" to="r2c7-r2c6" fromLane="0" toLane="0" via=":r2c7_3_0" dir="l" state="m"/>
    <connection from="r2c7.s" to="r2c7-r2c6" fromLane="0" toLane="0" via=":r2c7_0_0" dir="r" state="M"/>
    <connection from="r2c7.s" to="r3c7.s" fromLane="0" toLane="0" via=":r2c7_1_0" dir="s" state="M"/>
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
    <connection from="r3c7-r3c6" to="r3c6.w" fromLane="0" toLane="0" via=":r3b6_0_0" dir="s" state="M"/>
    <connection from="r3c7.e" to="exit" fromLane="0" toLane="0" via=":r3c7_4_0" dir="s" state="M"/>
    <connection from="r3c7.e" to="r2c7.n" fromLane="0" toLane="0" via=":r3c7_5_0" dir="l" state="m"/>
    <connection from="r3c7.s" to="r3c7-r3c6" fromLane="0" toLane="0" via=":r3c7_0_0" dir="r" state="m"/>
    <connection from="r3c7.s" to="exit" fromLane="0" toLane="0" via=":r3c7_1_0" dir="l" state="m"/>
    <connection from="r3c7.w" to="r2c7.n" fromLane="0" toLane="0" via=":r3c7_2_0" dir="r" state="M"/>
    <connection from="r3c7.w" to="r3c7-r3c6" fromLane="0" toLane="0" via=":r3c7_3_0" dir="s" state="M"/>

    <connection from=":gate_0" to="r3c7.w" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":r1c1_0" to="r2c1.s" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r1c1_1" to="r1c1-r1c2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r1c7_0" to="r1c7-r1c6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r1c7_1" to="r2c7.s" fromLane="0" toLane="0" dir="r" state="M"/>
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
    <connection from=":r2c1_0" to="r3c1.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2c1_1" to="r2c1-r2c2" fromLane="0" toLane="0" via=":r2c1_6_0" dir="l" state="m"/>
    <connection from=":r2c1_6" to="r2c1-r2c2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r2c1_2" to="r1c1.n" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r2c1_3" to="r3c1.s" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r2c1_4" to="r2c1-r2c2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r2c1_5" to="r1c1.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2c7_0" to="r2c7-r2c6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r2c7_1" to="r3c7.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2c7_2" to="r1c7.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2c7_3" to="r2c7-r2c6" fromLane="0" toLane="0" via=":r2c7_6_0" dir="l" state="m"/>
    <connection from=":r2c7_6" to="r2c7-r2c6" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r2c7_4" to="r3c7.s" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r2c7_5" to="r1c7.n" fromLane="0" toLane="0" dir="l" state="M"/>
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
    <connection from=":r3c1_0" to="r3c1-r3c2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r3c1_1" to="r2c1.n" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r3c7_0" to="r3c7-r3c6" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r3c7_1" to="exit" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r3c7_2" to="r2c7.n" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r3c7_3" to="r3c7-r3c6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3c7_4" to="exit" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3c7_5" to="r2c7.n" fromLane="0" toLane="0" via=":r3c7_6_0" dir="l" state="m"/>
    <connection from=":r3c7_6" to="r2c7.n" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
