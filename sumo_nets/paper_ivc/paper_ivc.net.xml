<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-10.65,-76.00,93.95,0.00" origBoundary="-10.65,-76.00,93.95,-0.00" projParameter="!"/>

    <edge id=":gate_0" function="internal">
        <lane id=":gate_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="73.95,-74.40 73.95,-74.40"/>
    </edge>
    <edge id=":gate_1" function="internal">
        <lane id=":gate_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="73.95,-77.60 73.95,-77.60"/>
    </edge>
    <edge id=":r1b1_0" function="internal">
        <lane id=":r1b1_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.35,1.60 1.35,1.60"/>
    </edge>
    <edge id=":r1b1_1" function="internal">
        <lane id=":r1b1_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.35,-1.60 1.35,-1.60"/>
    </edge>
    <edge id=":r1b10_0" function="internal">
        <lane id=":r1b10_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="25.65,1.60 25.65,1.60"/>
    </edge>
    <edge id=":r1b10_1" function="internal">
        <lane id=":r1b10_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="25.65,-1.60 25.65,-1.60"/>
    </edge>
    <edge id=":r1b11_0" function="internal">
        <lane id=":r1b11_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="28.35,1.60 28.35,1.60"/>
    </edge>
    <edge id=":r1b11_1" function="internal">
        <lane id=":r1b11_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="28.35,-1.60 28.35,-1.60"/>
    </edge>
    <edge id=":r1b12_0" function="internal">
        <lane id=":r1b12_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="31.05,1.60 31.05,1.60"/>
    </edge>
    <edge id=":r1b12_1" function="internal">
        <lane id=":r1b12_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="31.05,-1.60 31.05,-1.60"/>
    </edge>
    <edge id=":r1b13_0" function="internal">
        <lane id=":r1b13_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="33.75,1.60 33.75,1.60"/>
    </edge>
    <edge id=":r1b13_1" function="internal">
        <lane id=":r1b13_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="33.75,-1.60 33.75,-1.60"/>
    </edge>
    <edge id=":r1b14_0" function="internal">
        <lane id=":r1b14_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="36.45,1.60 36.45,1.60"/>
    </edge>
    <edge id=":r1b14_1" function="internal">
        <lane id=":r1b14_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="36.45,-1.60 36.45,-1.60"/>
    </edge>
    <edge id=":r1b15_0" function="internal">
        <lane id=":r1b15_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="39.15,1.60 39.15,1.60"/>
    </edge>
    <edge id=":r1b15_1" function="internal">
        <lane id=":r1b15_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="39.15,-1.60 39.15,-1.60"/>
    </edge>
    <edge id=":r1b16_0" function="internal">
        <lane id=":r1b16_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="41.85,1.60 41.85,1.60"/>
    </edge>
    <edge id=":r1b16_1" function="internal">
        <lane id=":r1b16_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="41.85,-1.60 41.85,-1.60"/>
    </edge>
    <edge id=":r1b17_0" function="internal">
        <lane id=":r1b17_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="44.55,1.60 44.55,1.60"/>
    </edge>
    <edge id=":r1b17_1" function="internal">
        <lane id=":r1b17_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="44.55,-1.60 44.55,-1.60"/>
    </edge>
    <edge id=":r1b18_0" function="internal">
        <lane id=":r1b18_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="47.25,1.60 47.25,1.60"/>
    </edge>
    <edge id=":r1b18_1" function="internal">
        <lane id=":r1b18_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="47.25,-1.60 47.25,-1.60"/>
    </edge>
    <edge id=":r1b19_0" function="internal">
        <lane id=":r1b19_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="49.95,1.60 49.95,1.60"/>
    </edge>
    <edge id=":r1b19_1" function="internal">
        <lane id=":r1b19_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="49.95,-1.60 49.95,-1.60"/>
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
    <edge id=":r1b7_0" function="internal">
        <lane id=":r1b7_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="17.55,1.60 17.55,1.60"/>
    </edge>
    <edge id=":r1b7_1" function="internal">
        <lane id=":r1b7_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="17.55,-1.60 17.55,-1.60"/>
    </edge>
    <edge id=":r1b8_0" function="internal">
        <lane id=":r1b8_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="20.25,1.60 20.25,1.60"/>
    </edge>
    <edge id=":r1b8_1" function="internal">
        <lane id=":r1b8_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="20.25,-1.60 20.25,-1.60"/>
    </edge>
    <edge id=":r1b9_0" function="internal">
        <lane id=":r1b9_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="22.95,1.60 22.95,1.60"/>
    </edge>
    <edge id=":r1b9_1" function="internal">
        <lane id=":r1b9_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="22.95,-1.60 22.95,-1.60"/>
    </edge>
    <edge id=":r1c1_0" function="internal">
        <lane id=":r1c1_0_0" index="0" speed="6.08" length="7.74" width="3.20" shape="-7.45,1.60 -9.55,1.30 -11.05,0.40 -11.95,-1.10 -12.25,-3.20"/>
    </edge>
    <edge id=":r1c1_1" function="internal">
        <lane id=":r1c1_1_0" index="0" speed="3.90" length="2.58" width="3.20" shape="-9.05,-3.20 -8.95,-2.50 -8.65,-2.00 -8.15,-1.70 -7.45,-1.60"/>
    </edge>
    <edge id=":r1c20_0" function="internal">
        <lane id=":r1c20_0_0" index="0" speed="6.08" length="7.74" width="3.20" shape="63.55,-3.20 63.25,-1.10 62.35,0.40 60.85,1.30 58.75,1.60"/>
    </edge>
    <edge id=":r1c20_1" function="internal">
        <lane id=":r1c20_1_0" index="0" speed="3.90" length="2.58" width="3.20" shape="58.75,-1.60 59.45,-1.70 59.95,-2.00 60.25,-2.50 60.35,-3.20"/>
    </edge>
    <edge id=":r2b1_0" function="internal">
        <lane id=":r2b1_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.35,-17.40 1.35,-17.40"/>
    </edge>
    <edge id=":r2b1_1" function="internal">
        <lane id=":r2b1_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.35,-20.60 1.35,-20.60"/>
    </edge>
    <edge id=":r2b10_0" function="internal">
        <lane id=":r2b10_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="25.65,-17.40 25.65,-17.40"/>
    </edge>
    <edge id=":r2b10_1" function="internal">
        <lane id=":r2b10_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="25.65,-20.60 25.65,-20.60"/>
    </edge>
    <edge id=":r2b11_0" function="internal">
        <lane id=":r2b11_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="28.35,-17.40 28.35,-17.40"/>
    </edge>
    <edge id=":r2b11_1" function="internal">
        <lane id=":r2b11_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="28.35,-20.60 28.35,-20.60"/>
    </edge>
    <edge id=":r2b12_0" function="internal">
        <lane id=":r2b12_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="31.05,-17.40 31.05,-17.40"/>
    </edge>
    <edge id=":r2b12_1" function="internal">
        <lane id=":r2b12_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="31.05,-20.60 31.05,-20.60"/>
    </edge>
    <edge id=":r2b13_0" function="internal">
        <lane id=":r2b13_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="33.75,-17.40 33.75,-17.40"/>
    </edge>
    <edge id=":r2b13_1" function="internal">
        <lane id=":r2b13_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="33.75,-20.60 33.75,-20.60"/>
    </edge>
    <edge id=":r2b14_0" function="internal">
        <lane id=":r2b14_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="36.45,-17.40 36.45,-17.40"/>
    </edge>
    <edge id=":r2b14_1" function="internal">
        <lane id=":r2b14_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="36.45,-20.60 36.45,-20.60"/>
    </edge>
    <edge id=":r2b15_0" function="internal">
        <lane id=":r2b15_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="39.15,-17.40 39.15,-17.40"/>
    </edge>
    <edge id=":r2b15_1" function="internal">
        <lane id=":r2b15_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="39.15,-20.60 39.15,-20.60"/>
    </edge>
    <edge id=":r2b16_0" function="internal">
        <lane id=":r2b16_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="41.85,-17.40 41.85,-17.40"/>
    </edge>
    <edge id=":r2b16_1" function="internal">
        <lane id=":r2b16_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="41.85,-20.60 41.85,-20.60"/>
    </edge>
    <edge id=":r2b17_0" function="internal">
        <lane id=":r2b17_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="44.55,-17.40 44.55,-17.40"/>
    </edge>
    <edge id=":r2b17_1" function="internal">
        <lane id=":r2b17_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="44.55,-20.60 44.55,-20.60"/>
    </edge>
    <edge id=":r2b18_0" function="internal">
        <lane id=":r2b18_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="47.25,-17.40 47.25,-17.40"/>
    </edge>
    <edge id=":r2b18_1" function="internal">
        <lane id=":r2b18_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="47.25,-20.60 47.25,-20.60"/>
    </edge>
    <edge id=":r2b19_0" function="internal">
        <lane id=":r2b19_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="49.95,-17.40 49.95,-17.40"/>
    </edge>
    <edge id=":r2b19_1" function="internal">
        <lane id=":r2b19_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="49.95,-20.60 49.95,-20.60"/>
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
    <edge id=":r2b7_0" function="internal">
        <lane id=":r2b7_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="17.55,-17.40 17.55,-17.40"/>
    </edge>
    <edge id=":r2b7_1" function="internal">
        <lane id=":r2b7_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="17.55,-20.60 17.55,-20.60"/>
    </edge>
    <edge id=":r2b8_0" function="internal">
        <lane id=":r2b8_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="20.25,-17.40 20.25,-17.40"/>
    </edge>
    <edge id=":r2b8_1" function="internal">
        <lane id=":r2b8_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="20.25,-20.60 20.25,-20.60"/>
    </edge>
    <edge id=":r2b9_0" function="internal">
        <lane id=":r2b9_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="22.95,-17.40 22.95,-17.40"/>
    </edge>
    <edge id=":r2b9_1" function="internal">
        <lane id=":r2b9_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="22.95,-20.60 22.95,-20.60"/>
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
    <edge id=":r2c20_0" function="internal">
        <lane id=":r2c20_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="60.35,-11.80 60.00,-14.25 58.95,-16.00 57.20,-17.05 54.75,-17.40"/>
    </edge>
    <edge id=":r2c20_1" function="internal">
        <lane id=":r2c20_1_0" index="0" speed="13.89" length="14.40" width="3.20" shape="60.35,-11.80 60.35,-26.20"/>
    </edge>
    <edge id=":r2c20_2" function="internal">
        <lane id=":r2c20_2_0" index="0" speed="13.89" length="14.40" width="3.20" shape="63.55,-26.20 63.55,-11.80"/>
    </edge>
    <edge id=":r2c20_3" function="internal">
        <lane id=":r2c20_3_0" index="0" speed="8.00" length="4.07" width="3.20" shape="63.55,-26.20 63.00,-22.35 62.91,-22.20"/>
    </edge>
    <edge id=":r2c20_6" function="internal">
        <lane id=":r2c20_6_0" index="0" speed="8.00" length="10.13" width="3.20" shape="62.91,-22.20 61.35,-19.60 58.60,-17.95 54.75,-17.40"/>
    </edge>
    <edge id=":r2c20_4" function="internal">
        <lane id=":r2c20_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="54.75,-20.60 57.20,-20.95 58.95,-22.00 60.00,-23.75 60.35,-26.20"/>
    </edge>
    <edge id=":r2c20_5" function="internal">
        <lane id=":r2c20_5_0" index="0" speed="8.00" length="14.19" width="3.20" shape="54.75,-20.60 58.60,-20.05 61.35,-18.40 63.00,-15.65 63.55,-11.80"/>
    </edge>
    <edge id=":r3b1_0" function="internal">
        <lane id=":r3b1_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.35,-36.40 1.35,-36.40"/>
    </edge>
    <edge id=":r3b1_1" function="internal">
        <lane id=":r3b1_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.35,-39.60 1.35,-39.60"/>
    </edge>
    <edge id=":r3b10_0" function="internal">
        <lane id=":r3b10_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="25.65,-36.40 25.65,-36.40"/>
    </edge>
    <edge id=":r3b10_1" function="internal">
        <lane id=":r3b10_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="25.65,-39.60 25.65,-39.60"/>
    </edge>
    <edge id=":r3b11_0" function="internal">
        <lane id=":r3b11_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="28.35,-36.40 28.35,-36.40"/>
    </edge>
    <edge id=":r3b11_1" function="internal">
        <lane id=":r3b11_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="28.35,-39.60 28.35,-39.60"/>
    </edge>
    <edge id=":r3b12_0" function="internal">
        <lane id=":r3b12_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="31.05,-36.40 31.05,-36.40"/>
    </edge>
    <edge id=":r3b12_1" function="internal">
        <lane id=":r3b12_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="31.05,-39.60 31.05,-39.60"/>
    </edge>
    <edge id=":r3b13_0" function="internal">
        <lane id=":r3b13_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="33.75,-36.40 33.75,-36.40"/>
    </edge>
    <edge id=":r3b13_1" function="internal">
        <lane id=":r3b13_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="33.75,-39.60 33.75,-39.60"/>
    </edge>
    <edge id=":r3b14_0" function="internal">
        <lane id=":r3b14_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="36.45,-36.40 36.45,-36.40"/>
    </edge>
    <edge id=":r3b14_1" function="internal">
        <lane id=":r3b14_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="36.45,-39.60 36.45,-39.60"/>
    </edge>
    <edge id=":r3b15_0" function="internal">
        <lane id=":r3b15_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="39.15,-36.40 39.15,-36.40"/>
    </edge>
    <edge id=":r3b15_1" function="internal">
        <lane id=":r3b15_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="39.15,-39.60 39.15,-39.60"/>
    </edge>
    <edge id=":r3b16_0" function="internal">
        <lane id=":r3b16_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="41.85,-36.40 41.85,-36.40"/>
    </edge>
    <edge id=":r3b16_1" function="internal">
        <lane id=":r3b16_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="41.85,-39.60 41.85,-39.60"/>
    </edge>
    <edge id=":r3b17_0" function="internal">
        <lane id=":r3b17_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="44.55,-36.40 44.55,-36.40"/>
    </edge>
    <edge id=":r3b17_1" function="internal">
        <lane id=":r3b17_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="44.55,-39.60 44.55,-39.60"/>
    </edge>
    <edge id=":r3b18_0" function="internal">
        <lane id=":r3b18_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="47.25,-36.40 47.25,-36.40"/>
    </edge>
    <edge id=":r3b18_1" function="internal">
        <lane id=":r3b18_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="47.25,-39.60 47.25,-39.60"/>
    </edge>
    <edge id=":r3b19_0" function="internal">
        <lane id=":r3b19_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="49.95,-36.40 49.95,-36.40"/>
    </edge>
    <edge id=":r3b19_1" function="internal">
        <lane id=":r3b19_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="49.95,-39.60 49.95,-39.60"/>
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
    <edge id=":r3b7_0" function="internal">
        <lane id=":r3b7_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="17.55,-36.40 17.55,-36.40"/>
    </edge>
    <edge id=":r3b7_1" function="internal">
        <lane id=":r3b7_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="17.55,-39.60 17.55,-39.60"/>
    </edge>
    <edge id=":r3b8_0" function="internal">
        <lane id=":r3b8_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="20.25,-36.40 20.25,-36.40"/>
    </edge>
    <edge id=":r3b8_1" function="internal">
        <lane id=":r3b8_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="20.25,-39.60 20.25,-39.60"/>
    </edge>
    <edge id=":r3b9_0" function="internal">
        <lane id=":r3b9_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="22.95,-36.40 22.95,-36.40"/>
    </edge>
    <edge id=":r3b9_1" function="internal">
        <lane id=":r3b9_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="22.95,-39.60 22.95,-39.60"/>
    </edge>
    <edge id=":r3c1_0" function="internal">
        <lane id=":r3c1_0_0" index="0" speed="13.89" length="14.40" width="3.20" shape="-12.25,-30.80 -12.25,-45.20"/>
    </edge>
    <edge id=":r3c1_1" function="internal">
        <lane id=":r3c1_1_0" index="0" speed="8.00" length="4.07" width="3.20" shape="-12.25,-30.80 -11.70,-34.65 -11.61,-34.80"/>
    </edge>
    <edge id=":r3c1_6" function="internal">
        <lane id=":r3c1_6_0" index="0" speed="8.00" length="10.13" width="3.20" shape="-11.61,-34.80 -10.05,-37.40 -7.30,-39.05 -3.45,-39.60"/>
    </edge>
    <edge id=":r3c1_2" function="internal">
        <lane id=":r3c1_2_0" index="0" speed="6.51" length="9.03" width="3.20" shape="-3.45,-36.40 -5.90,-36.05 -7.65,-35.00 -8.70,-33.25 -9.05,-30.80"/>
    </edge>
    <edge id=":r3c1_3" function="internal">
        <lane id=":r3c1_3_0" index="0" speed="8.00" length="14.19" width="3.20" shape="-3.45,-36.40 -7.30,-36.95 -10.05,-38.60 -11.70,-41.35 -12.25,-45.20"/>
    </edge>
    <edge id=":r3c1_4" function="internal">
        <lane id=":r3c1_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="-9.05,-45.20 -8.70,-42.75 -7.65,-41.00 -5.90,-39.95 -3.45,-39.60"/>
    </edge>
    <edge id=":r3c1_5" function="internal">
        <lane id=":r3c1_5_0" index="0" speed="13.89" length="14.40" width="3.20" shape="-9.05,-45.20 -9.05,-30.80"/>
    </edge>
    <edge id=":r3c20_0" function="internal">
        <lane id=":r3c20_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="60.35,-30.80 60.00,-33.25 58.95,-35.00 57.20,-36.05 54.75,-36.40"/>
    </edge>
    <edge id=":r3c20_1" function="internal">
        <lane id=":r3c20_1_0" index="0" speed="13.89" length="14.40" width="3.20" shape="60.35,-30.80 60.35,-45.20"/>
    </edge>
    <edge id=":r3c20_2" function="internal">
        <lane id=":r3c20_2_0" index="0" speed="13.89" length="14.40" width="3.20" shape="63.55,-45.20 63.55,-30.80"/>
    </edge>
    <edge id=":r3c20_3" function="internal">
        <lane id=":r3c20_3_0" index="0" speed="8.00" length="4.07" width="3.20" shape="63.55,-45.20 63.00,-41.35 62.91,-41.20"/>
    </edge>
    <edge id=":r3c20_6" function="internal">
        <lane id=":r3c20_6_0" index="0" speed="8.00" length="10.13" width="3.20" shape="62.91,-41.20 61.35,-38.60 58.60,-36.95 54.75,-36.40"/>
    </edge>
    <edge id=":r3c20_4" function="internal">
        <lane id=":r3c20_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="54.75,-39.60 57.20,-39.95 58.95,-41.00 60.00,-42.75 60.35,-45.20"/>
    </edge>
    <edge id=":r3c20_5" function="internal">
        <lane id=":r3c20_5_0" index="0" speed="8.00" length="14.19" width="3.20" shape="54.75,-39.60 58.60,-39.05 61.35,-37.40 63.00,-34.65 63.55,-30.80"/>
    </edge>
    <edge id=":r4b1_0" function="internal">
        <lane id=":r4b1_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.35,-55.40 1.35,-55.40"/>
    </edge>
    <edge id=":r4b1_1" function="internal">
        <lane id=":r4b1_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.35,-58.60 1.35,-58.60"/>
    </edge>
    <edge id=":r4b10_0" function="internal">
        <lane id=":r4b10_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="25.65,-55.40 25.65,-55.40"/>
    </edge>
    <edge id=":r4b10_1" function="internal">
        <lane id=":r4b10_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="25.65,-58.60 25.65,-58.60"/>
    </edge>
    <edge id=":r4b11_0" function="internal">
        <lane id=":r4b11_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="28.35,-55.40 28.35,-55.40"/>
    </edge>
    <edge id=":r4b11_1" function="internal">
        <lane id=":r4b11_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="28.35,-58.60 28.35,-58.60"/>
    </edge>
    <edge id=":r4b12_0" function="internal">
        <lane id=":r4b12_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="31.05,-55.40 31.05,-55.40"/>
    </edge>
    <edge id=":r4b12_1" function="internal">
        <lane id=":r4b12_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="31.05,-58.60 31.05,-58.60"/>
    </edge>
    <edge id=":r4b13_0" function="internal">
        <lane id=":r4b13_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="33.75,-55.40 33.75,-55.40"/>
    </edge>
    <edge id=":r4b13_1" function="internal">
        <lane id=":r4b13_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="33.75,-58.60 33.75,-58.60"/>
    </edge>
    <edge id=":r4b14_0" function="internal">
        <lane id=":r4b14_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="36.45,-55.40 36.45,-55.40"/>
    </edge>
    <edge id=":r4b14_1" function="internal">
        <lane id=":r4b14_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="36.45,-58.60 36.45,-58.60"/>
    </edge>
    <edge id=":r4b15_0" function="internal">
        <lane id=":r4b15_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="39.15,-55.40 39.15,-55.40"/>
    </edge>
    <edge id=":r4b15_1" function="internal">
        <lane id=":r4b15_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="39.15,-58.60 39.15,-58.60"/>
    </edge>
    <edge id=":r4b16_0" function="internal">
        <lane id=":r4b16_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="41.85,-55.40 41.85,-55.40"/>
    </edge>
    <edge id=":r4b16_1" function="internal">
        <lane id=":r4b16_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="41.85,-58.60 41.85,-58.60"/>
    </edge>
    <edge id=":r4b17_0" function="internal">
        <lane id=":r4b17_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="44.55,-55.40 44.55,-55.40"/>
    </edge>
    <edge id=":r4b17_1" function="internal">
        <lane id=":r4b17_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="44.55,-58.60 44.55,-58.60"/>
    </edge>
    <edge id=":r4b18_0" function="internal">
        <lane id=":r4b18_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="47.25,-55.40 47.25,-55.40"/>
    </edge>
    <edge id=":r4b18_1" function="internal">
        <lane id=":r4b18_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="47.25,-58.60 47.25,-58.60"/>
    </edge>
    <edge id=":r4b19_0" function="internal">
        <lane id=":r4b19_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="49.95,-55.40 49.95,-55.40"/>
    </edge>
    <edge id=":r4b19_1" function="internal">
        <lane id=":r4b19_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="49.95,-58.60 49.95,-58.60"/>
    </edge>
    <edge id=":r4b2_0" function="internal">
        <lane id=":r4b2_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="4.05,-55.40 4.05,-55.40"/>
    </edge>
    <edge id=":r4b2_1" function="internal">
        <lane id=":r4b2_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="4.05,-58.60 4.05,-58.60"/>
    </edge>
    <edge id=":r4b3_0" function="internal">
        <lane id=":r4b3_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="6.75,-55.40 6.75,-55.40"/>
    </edge>
    <edge id=":r4b3_1" function="internal">
        <lane id=":r4b3_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="6.75,-58.60 6.75,-58.60"/>
    </edge>
    <edge id=":r4b4_0" function="internal">
        <lane id=":r4b4_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="9.45,-55.40 9.45,-55.40"/>
    </edge>
    <edge id=":r4b4_1" function="internal">
        <lane id=":r4b4_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="9.45,-58.60 9.45,-58.60"/>
    </edge>
    <edge id=":r4b5_0" function="internal">
        <lane id=":r4b5_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="12.15,-55.40 12.15,-55.40"/>
    </edge>
    <edge id=":r4b5_1" function="internal">
        <lane id=":r4b5_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="12.15,-58.60 12.15,-58.60"/>
    </edge>
    <edge id=":r4b6_0" function="internal">
        <lane id=":r4b6_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="14.85,-55.40 14.85,-55.40"/>
    </edge>
    <edge id=":r4b6_1" function="internal">
        <lane id=":r4b6_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="14.85,-58.60 14.85,-58.60"/>
    </edge>
    <edge id=":r4b7_0" function="internal">
        <lane id=":r4b7_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="17.55,-55.40 17.55,-55.40"/>
    </edge>
    <edge id=":r4b7_1" function="internal">
        <lane id=":r4b7_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="17.55,-58.60 17.55,-58.60"/>
    </edge>
    <edge id=":r4b8_0" function="internal">
        <lane id=":r4b8_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="20.25,-55.40 20.25,-55.40"/>
    </edge>
    <edge id=":r4b8_1" function="internal">
        <lane id=":r4b8_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="20.25,-58.60 20.25,-58.60"/>
    </edge>
    <edge id=":r4b9_0" function="internal">
        <lane id=":r4b9_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="22.95,-55.40 22.95,-55.40"/>
    </edge>
    <edge id=":r4b9_1" function="internal">
        <lane id=":r4b9_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="22.95,-58.60 22.95,-58.60"/>
    </edge>
    <edge id=":r4c1_0" function="internal">
        <lane id=":r4c1_0_0" index="0" speed="13.89" length="14.40" width="3.20" shape="-12.25,-49.80 -12.25,-64.20"/>
    </edge>
    <edge id=":r4c1_1" function="internal">
        <lane id=":r4c1_1_0" index="0" speed="8.00" length="4.07" width="3.20" shape="-12.25,-49.80 -11.70,-53.65 -11.61,-53.80"/>
    </edge>
    <edge id=":r4c1_6" function="internal">
        <lane id=":r4c1_6_0" index="0" speed="8.00" length="10.13" width="3.20" shape="-11.61,-53.80 -10.05,-56.40 -7.30,-58.05 -3.45,-58.60"/>
    </edge>
    <edge id=":r4c1_2" function="internal">
        <lane id=":r4c1_2_0" index="0" speed="6.51" length="9.03" width="3.20" shape="-3.45,-55.40 -5.90,-55.05 -7.65,-54.00 -8.70,-52.25 -9.05,-49.80"/>
    </edge>
    <edge id=":r4c1_3" function="internal">
        <lane id=":r4c1_3_0" index="0" speed="8.00" length="14.19" width="3.20" shape="-3.45,-55.40 -7.30,-55.95 -10.05,-57.60 -11.70,-60.35 -12.25,-64.20"/>
    </edge>
    <edge id=":r4c1_4" function="internal">
        <lane id=":r4c1_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="-9.05,-64.20 -8.70,-61.75 -7.65,-60.00 -5.90,-58.95 -3.45,-58.60"/>
    </edge>
    <edge id=":r4c1_5" function="internal">
        <lane id=":r4c1_5_0" index="0" speed="13.89" length="14.40" width="3.20" shape="-9.05,-64.20 -9.05,-49.80"/>
    </edge>
    <edge id=":r4c20_0" function="internal">
        <lane id=":r4c20_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="60.35,-49.80 60.00,-52.25 58.95,-54.00 57.20,-55.05 54.75,-55.40"/>
    </edge>
    <edge id=":r4c20_1" function="internal">
        <lane id=":r4c20_1_0" index="0" speed="13.89" length="14.40" width="3.20" shape="60.35,-49.80 60.35,-64.20"/>
    </edge>
    <edge id=":r4c20_2" function="internal">
        <lane id=":r4c20_2_0" index="0" speed="13.89" length="14.40" width="3.20" shape="63.55,-64.20 63.55,-49.80"/>
    </edge>
    <edge id=":r4c20_3" function="internal">
        <lane id=":r4c20_3_0" index="0" speed="8.00" length="4.07" width="3.20" shape="63.55,-64.20 63.00,-60.35 62.91,-60.20"/>
    </edge>
    <edge id=":r4c20_6" function="internal">
        <lane id=":r4c20_6_0" index="0" speed="8.00" length="10.13" width="3.20" shape="62.91,-60.20 61.35,-57.60 58.60,-55.95 54.75,-55.40"/>
    </edge>
    <edge id=":r4c20_4" function="internal">
        <lane id=":r4c20_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="54.75,-58.60 57.20,-58.95 58.95,-60.00 60.00,-61.75 60.35,-64.20"/>
    </edge>
    <edge id=":r4c20_5" function="internal">
        <lane id=":r4c20_5_0" index="0" speed="8.00" length="14.19" width="3.20" shape="54.75,-58.60 58.60,-58.05 61.35,-56.40 63.00,-53.65 63.55,-49.80"/>
    </edge>
    <edge id=":r5b1_0" function="internal">
        <lane id=":r5b1_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.35,-74.40 1.35,-74.40"/>
    </edge>
    <edge id=":r5b1_1" function="internal">
        <lane id=":r5b1_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.35,-77.60 1.35,-77.60"/>
    </edge>
    <edge id=":r5b10_0" function="internal">
        <lane id=":r5b10_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="25.65,-74.40 25.65,-74.40"/>
    </edge>
    <edge id=":r5b10_1" function="internal">
        <lane id=":r5b10_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="25.65,-77.60 25.65,-77.60"/>
    </edge>
    <edge id=":r5b11_0" function="internal">
        <lane id=":r5b11_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="28.35,-74.40 28.35,-74.40"/>
    </edge>
    <edge id=":r5b11_1" function="internal">
        <lane id=":r5b11_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="28.35,-77.60 28.35,-77.60"/>
    </edge>
    <edge id=":r5b12_0" function="internal">
        <lane id=":r5b12_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="31.05,-74.40 31.05,-74.40"/>
    </edge>
    <edge id=":r5b12_1" function="internal">
        <lane id=":r5b12_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="31.05,-77.60 31.05,-77.60"/>
    </edge>
    <edge id=":r5b13_0" function="internal">
        <lane id=":r5b13_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="33.75,-74.40 33.75,-74.40"/>
    </edge>
    <edge id=":r5b13_1" function="internal">
        <lane id=":r5b13_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="33.75,-77.60 33.75,-77.60"/>
    </edge>
    <edge id=":r5b14_0" function="internal">
        <lane id=":r5b14_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="36.45,-74.40 36.45,-74.40"/>
    </edge>
    <edge id=":r5b14_1" function="internal">
        <lane id=":r5b14_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="36.45,-77.60 36.45,-77.60"/>
    </edge>
    <edge id=":r5b15_0" function="internal">
        <lane id=":r5b15_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="39.15,-74.40 39.15,-74.40"/>
    </edge>
    <edge id=":r5b15_1" function="internal">
        <lane id=":r5b15_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="39.15,-77.60 39.15,-77.60"/>
    </edge>
    <edge id=":r5b16_0" function="internal">
        <lane id=":r5b16_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="41.85,-74.40 41.85,-74.40"/>
    </edge>
    <edge id=":r5b16_1" function="internal">
        <lane id=":r5b16_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="41.85,-77.60 41.85,-77.60"/>
    </edge>
    <edge id=":r5b17_0" function="internal">
        <lane id=":r5b17_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="44.55,-74.40 44.55,-74.40"/>
    </edge>
    <edge id=":r5b17_1" function="internal">
        <lane id=":r5b17_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="44.55,-77.60 44.55,-77.60"/>
    </edge>
    <edge id=":r5b18_0" function="internal">
        <lane id=":r5b18_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="47.25,-74.40 47.25,-74.40"/>
    </edge>
    <edge id=":r5b18_1" function="internal">
        <lane id=":r5b18_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="47.25,-77.60 47.25,-77.60"/>
    </edge>
    <edge id=":r5b19_0" function="internal">
        <lane id=":r5b19_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="49.95,-74.40 49.95,-74.40"/>
    </edge>
    <edge id=":r5b19_1" function="internal">
        <lane id=":r5b19_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="49.95,-77.60 49.95,-77.60"/>
    </edge>
    <edge id=":r5b2_0" function="internal">
        <lane id=":r5b2_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="4.05,-74.40 4.05,-74.40"/>
    </edge>
    <edge id=":r5b2_1" function="internal">
        <lane id=":r5b2_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="4.05,-77.60 4.05,-77.60"/>
    </edge>
    <edge id=":r5b3_0" function="internal">
        <lane id=":r5b3_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="6.75,-74.40 6.75,-74.40"/>
    </edge>
    <edge id=":r5b3_1" function="internal">
        <lane id=":r5b3_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="6.75,-77.60 6.75,-77.60"/>
    </edge>
    <edge id=":r5b4_0" function="internal">
        <lane id=":r5b4_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="9.45,-74.40 9.45,-74.40"/>
    </edge>
    <edge id=":r5b4_1" function="internal">
        <lane id=":r5b4_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="9.45,-77.60 9.45,-77.60"/>
    </edge>
    <edge id=":r5b5_0" function="internal">
        <lane id=":r5b5_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="12.15,-74.40 12.15,-74.40"/>
    </edge>
    <edge id=":r5b5_1" function="internal">
        <lane id=":r5b5_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="12.15,-77.60 12.15,-77.60"/>
    </edge>
    <edge id=":r5b6_0" function="internal">
        <lane id=":r5b6_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="14.85,-74.40 14.85,-74.40"/>
    </edge>
    <edge id=":r5b6_1" function="internal">
        <lane id=":r5b6_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="14.85,-77.60 14.85,-77.60"/>
    </edge>
    <edge id=":r5b7_0" function="internal">
        <lane id=":r5b7_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="17.55,-74.40 17.55,-74.40"/>
    </edge>
    <edge id=":r5b7_1" function="internal">
        <lane id=":r5b7_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="17.55,-77.60 17.55,-77.60"/>
    </edge>
    <edge id=":r5b8_0" function="internal">
        <lane id=":r5b8_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="20.25,-74.40 20.25,-74.40"/>
    </edge>
    <edge id=":r5b8_1" function="internal">
        <lane id=":r5b8_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="20.25,-77.60 20.25,-77.60"/>
    </edge>
    <edge id=":r5b9_0" function="internal">
        <lane id=":r5b9_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="22.95,-74.40 22.95,-74.40"/>
    </edge>
    <edge id=":r5b9_1" function="internal">
        <lane id=":r5b9_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="22.95,-77.60 22.95,-77.60"/>
    </edge>
    <edge id=":r5c1_0" function="internal">
        <lane id=":r5c1_0_0" index="0" speed="6.08" length="7.74" width="3.20" shape="-12.25,-72.80 -11.95,-74.90 -11.05,-76.40 -9.55,-77.30 -7.45,-77.60"/>
    </edge>
    <edge id=":r5c1_1" function="internal">
        <lane id=":r5c1_1_0" index="0" speed="3.90" length="2.58" width="3.20" shape="-7.45,-74.40 -8.15,-74.30 -8.65,-74.00 -8.95,-73.50 -9.05,-72.80"/>
    </edge>
    <edge id=":r5c20_0" function="internal">
        <lane id=":r5c20_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="60.35,-68.80 60.00,-71.25 58.95,-73.00 57.20,-74.05 54.75,-74.40"/>
    </edge>
    <edge id=":r5c20_1" function="internal">
        <lane id=":r5c20_1_0" index="0" speed="8.00" length="14.19" width="3.20" shape="60.35,-68.80 60.90,-72.65 62.55,-75.40 65.30,-77.05 69.15,-77.60"/>
    </edge>
    <edge id=":r5c20_2" function="internal">
        <lane id=":r5c20_2_0" index="0" speed="6.51" length="9.03" width="3.20" shape="69.15,-74.40 66.70,-74.05 64.95,-73.00 63.90,-71.25 63.55,-68.80"/>
    </edge>
    <edge id=":r5c20_3" function="internal">
        <lane id=":r5c20_3_0" index="0" speed="13.89" length="14.40" width="3.20" shape="69.15,-74.40 54.75,-74.40"/>
    </edge>
    <edge id=":r5c20_4" function="internal">
        <lane id=":r5c20_4_0" index="0" speed="13.89" length="14.40" width="3.20" shape="54.75,-77.60 69.15,-77.60"/>
    </edge>
    <edge id=":r5c20_5" function="internal">
        <lane id=":r5c20_5_0" index="0" speed="8.00" length="4.07" width="3.20" shape="54.75,-77.60 58.60,-77.05 58.75,-76.96"/>
    </edge>
    <edge id=":r5c20_6" function="internal">
        <lane id=":r5c20_6_0" index="0" speed="8.00" length="10.13" width="3.20" shape="58.75,-76.96 61.35,-75.40 63.00,-72.65 63.55,-68.80"/>
    </edge>

    <edge id="entrance" from="outside" to="gate" priority="-1">
        <lane id="entrance_0" index="0" speed="13.89" length="20.00" width="3.20" shape="93.95,-74.40 73.95,-74.40"/>
    </edge>
    <edge id="exit" from="r5c20" to="gate" priority="-1">
        <lane id="exit_0" index="0" speed="13.89" length="4.80" width="3.20" shape="69.15,-77.60 73.95,-77.60"/>
    </edge>
    <edge id="leave" from="gate" to="outside" priority="-1">
        <lane id="leave_0" index="0" speed="13.89" length="20.00" width="3.20" shape="73.95,-77.60 93.95,-77.60"/>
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
    <edge id="r1c10.e" from="r1b9" to="r1b10" priority="-1">
        <lane id="r1c10.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="22.95,-1.60 25.65,-1.60"/>
    </edge>
    <edge id="r1c10.w" from="r1b10" to="r1b9" priority="-1">
        <lane id="r1c10.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="25.65,1.60 22.95,1.60"/>
    </edge>
    <edge id="r1c11.e" from="r1b10" to="r1b11" priority="-1">
        <lane id="r1c11.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="25.65,-1.60 28.35,-1.60"/>
    </edge>
    <edge id="r1c11.w" from="r1b11" to="r1b10" priority="-1">
        <lane id="r1c11.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="28.35,1.60 25.65,1.60"/>
    </edge>
    <edge id="r1c12.e" from="r1b11" to="r1b12" priority="-1">
        <lane id="r1c12.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="28.35,-1.60 31.05,-1.60"/>
    </edge>
    <edge id="r1c12.w" from="r1b12" to="r1b11" priority="-1">
        <lane id="r1c12.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="31.05,1.60 28.35,1.60"/>
    </edge>
    <edge id="r1c13.e" from="r1b12" to="r1b13" priority="-1">
        <lane id="r1c13.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="31.05,-1.60 33.75,-1.60"/>
    </edge>
    <edge id="r1c13.w" from="r1b13" to="r1b12" priority="-1">
        <lane id="r1c13.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="33.75,1.60 31.05,1.60"/>
    </edge>
    <edge id="r1c14.e" from="r1b13" to="r1b14" priority="-1">
        <lane id="r1c14.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="33.75,-1.60 36.45,-1.60"/>
    </edge>
    <edge id="r1c14.w" from="r1b14" to="r1b13" priority="-1">
        <lane id="r1c14.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="36.45,1.60 33.75,1.60"/>
    </edge>
    <edge id="r1c15.e" from="r1b14" to="r1b15" priority="-1">
        <lane id="r1c15.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="36.45,-1.60 39.15,-1.60"/>
    </edge>
    <edge id="r1c15.w" from="r1b15" to="r1b14" priority="-1">
        <lane id="r1c15.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="39.15,1.60 36.45,1.60"/>
    </edge>
    <edge id="r1c16.e" from="r1b15" to="r1b16" priority="-1">
        <lane id="r1c16.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="39.15,-1.60 41.85,-1.60"/>
    </edge>
    <edge id="r1c16.w" from="r1b16" to="r1b15" priority="-1">
        <lane id="r1c16.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="41.85,1.60 39.15,1.60"/>
    </edge>
    <edge id="r1c17.e" from="r1b16" to="r1b17" priority="-1">
        <lane id="r1c17.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="41.85,-1.60 44.55,-1.60"/>
    </edge>
    <edge id="r1c17.w" from="r1b17" to="r1b16" priority="-1">
        <lane id="r1c17.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="44.55,1.60 41.85,1.60"/>
    </edge>
    <edge id="r1c18.e" from="r1b17" to="r1b18" priority="-1">
        <lane id="r1c18.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="44.55,-1.60 47.25,-1.60"/>
    </edge>
    <edge id="r1c18.w" from="r1b18" to="r1b17" priority="-1">
        <lane id="r1c18.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="47.25,1.60 44.55,1.60"/>
    </edge>
    <edge id="r1c19.e" from="r1b18" to="r1b19" priority="-1">
        <lane id="r1c19.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="47.25,-1.60 49.95,-1.60"/>
    </edge>
    <edge id="r1c19.w" from="r1b19" to="r1b18" priority="-1">
        <lane id="r1c19.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="49.95,1.60 47.25,1.60"/>
    </edge>
    <edge id="r1c2.e" from="r1b1" to="r1b2" priority="-1">
        <lane id="r1c2.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="1.35,-1.60 4.05,-1.60"/>
    </edge>
    <edge id="r1c2.w" from="r1b2" to="r1b1" priority="-1">
        <lane id="r1c2.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="4.05,1.60 1.35,1.60"/>
    </edge>
    <edge id="r1c20-r1c19" from="r1c20" to="r1b19" priority="-1">
        <lane id="r1c20-r1c19_0" index="0" speed="13.89" length="8.80" width="3.20" shape="58.75,1.60 49.95,1.60"/>
    </edge>
    <edge id="r1c20.e" from="r1b19" to="r1c20" priority="-1">
        <lane id="r1c20.e_0" index="0" speed="13.89" length="8.80" width="3.20" shape="49.95,-1.60 58.75,-1.60"/>
    </edge>
    <edge id="r1c20.n" from="r2c20" to="r1c20" priority="-1">
        <lane id="r1c20.n_0" index="0" speed="13.89" length="8.60" width="3.20" shape="63.55,-11.80 63.55,-3.20"/>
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
    <edge id="r1c7.e" from="r1b6" to="r1b7" priority="-1">
        <lane id="r1c7.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="14.85,-1.60 17.55,-1.60"/>
    </edge>
    <edge id="r1c7.w" from="r1b7" to="r1b6" priority="-1">
        <lane id="r1c7.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="17.55,1.60 14.85,1.60"/>
    </edge>
    <edge id="r1c8.e" from="r1b7" to="r1b8" priority="-1">
        <lane id="r1c8.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="17.55,-1.60 20.25,-1.60"/>
    </edge>
    <edge id="r1c8.w" from="r1b8" to="r1b7" priority="-1">
        <lane id="r1c8.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="20.25,1.60 17.55,1.60"/>
    </edge>
    <edge id="r1c9.e" from="r1b8" to="r1b9" priority="-1">
        <lane id="r1c9.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="20.25,-1.60 22.95,-1.60"/>
    </edge>
    <edge id="r1c9.w" from="r1b9" to="r1b8" priority="-1">
        <lane id="r1c9.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="22.95,1.60 20.25,1.60"/>
    </edge>
    <edge id="r2c1-r2c2" from="r2c1" to="r2b1" priority="-1">
        <lane id="r2c1-r2c2_0" index="0" speed="13.89" length="4.80" width="3.20" shape="-3.45,-20.60 1.35,-20.60"/>
    </edge>
    <edge id="r2c1.n" from="r3c1" to="r2c1" priority="-1">
        <lane id="r2c1.n_0" index="0" speed="13.89" length="4.60" width="3.20" shape="-9.05,-30.80 -9.05,-26.20"/>
    </edge>
    <edge id="r2c1.s" from="r1c1" to="r2c1" priority="-1">
        <lane id="r2c1.s_0" index="0" speed="13.89" length="8.60" width="3.20" shape="-12.25,-3.20 -12.25,-11.80"/>
    </edge>
    <edge id="r2c1.w" from="r2b1" to="r2c1" priority="-1">
        <lane id="r2c1.w_0" index="0" speed="13.89" length="4.80" width="3.20" shape="1.35,-17.40 -3.45,-17.40"/>
    </edge>
    <edge id="r2c10.e" from="r2b9" to="r2b10" priority="-1">
        <lane id="r2c10.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="22.95,-20.60 25.65,-20.60"/>
    </edge>
    <edge id="r2c10.w" from="r2b10" to="r2b9" priority="-1">
        <lane id="r2c10.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="25.65,-17.40 22.95,-17.40"/>
    </edge>
    <edge id="r2c11.e" from="r2b10" to="r2b11" priority="-1">
        <lane id="r2c11.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="25.65,-20.60 28.35,-20.60"/>
    </edge>
    <edge id="r2c11.w" from="r2b11" to="r2b10" priority="-1">
        <lane id="r2c11.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="28.35,-17.40 25.65,-17.40"/>
    </edge>
    <edge id="r2c12.e" from="r2b11" to="r2b12" priority="-1">
        <lane id="r2c12.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="28.35,-20.60 31.05,-20.60"/>
    </edge>
    <edge id="r2c12.w" from="r2b12" to="r2b11" priority="-1">
        <lane id="r2c12.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="31.05,-17.40 28.35,-17.40"/>
    </edge>
    <edge id="r2c13.e" from="r2b12" to="r2b13" priority="-1">
        <lane id="r2c13.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="31.05,-20.60 33.75,-20.60"/>
    </edge>
    <edge id="r2c13.w" from="r2b13" to="r2b12" priority="-1">
        <lane id="r2c13.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="33.75,-17.40 31.05,-17.40"/>
    </edge>
    <edge id="r2c14.e" from="r2b13" to="r2b14" priority="-1">
        <lane id="r2c14.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="33.75,-20.60 36.45,-20.60"/>
    </edge>
    <edge id="r2c14.w" from="r2b14" to="r2b13" priority="-1">
        <lane id="r2c14.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="36.45,-17.40 33.75,-17.40"/>
    </edge>
    <edge id="r2c15.e" from="r2b14" to="r2b15" priority="-1">
        <lane id="r2c15.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="36.45,-20.60 39.15,-20.60"/>
    </edge>
    <edge id="r2c15.w" from="r2b15" to="r2b14" priority="-1">
        <lane id="r2c15.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="39.15,-17.40 36.45,-17.40"/>
    </edge>
    <edge id="r2c16.e" from="r2b15" to="r2b16" priority="-1">
        <lane id="r2c16.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="39.15,-20.60 41.85,-20.60"/>
    </edge>
    <edge id="r2c16.w" from="r2b16" to="r2b15" priority="-1">
        <lane id="r2c16.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="41.85,-17.40 39.15,-17.40"/>
    </edge>
    <edge id="r2c17.e" from="r2b16" to="r2b17" priority="-1">
        <lane id="r2c17.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="41.85,-20.60 44.55,-20.60"/>
    </edge>
    <edge id="r2c17.w" from="r2b17" to="r2b16" priority="-1">
        <lane id="r2c17.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="44.55,-17.40 41.85,-17.40"/>
    </edge>
    <edge id="r2c18.e" from="r2b17" to="r2b18" priority="-1">
        <lane id="r2c18.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="44.55,-20.60 47.25,-20.60"/>
    </edge>
    <edge id="r2c18.w" from="r2b18" to="r2b17" priority="-1">
        <lane id="r2c18.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="47.25,-17.40 44.55,-17.40"/>
    </edge>
    <edge id="r2c19.e" from="r2b18" to="r2b19" priority="-1">
        <lane id="r2c19.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="47.25,-20.60 49.95,-20.60"/>
    </edge>
    <edge id="r2c19.w" from="r2b19" to="r2b18" priority="-1">
        <lane id="r2c19.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="49.95,-17.40 47.25,-17.40"/>
    </edge>
    <edge id="r2c2.e" from="r2b1" to="r2b2" priority="-1">
        <lane id="r2c2.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="1.35,-20.60 4.05,-20.60"/>
    </edge>
    <edge id="r2c2.w" from="r2b2" to="r2b1" priority="-1">
        <lane id="r2c2.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="4.05,-17.40 1.35,-17.40"/>
    </edge>
    <edge id="r2c20-r2c19" from="r2c20" to="r2b19" priority="-1">
        <lane id="r2c20-r2c19_0" index="0" speed="13.89" length="4.80" width="3.20" shape="54.75,-17.40 49.95,-17.40"/>
    </edge>
    <edge id="r2c20.e" from="r2b19" to="r2c20" priority="-1">
        <lane id="r2c20.e_0" index="0" speed="13.89" length="4.80" width="3.20" shape="49.95,-20.60 54.75,-20.60"/>
    </edge>
    <edge id="r2c20.n" from="r3c20" to="r2c20" priority="-1">
        <lane id="r2c20.n_0" index="0" speed="13.89" length="4.60" width="3.20" shape="63.55,-30.80 63.55,-26.20"/>
    </edge>
    <edge id="r2c20.s" from="r1c20" to="r2c20" priority="-1">
        <lane id="r2c20.s_0" index="0" speed="13.89" length="8.60" width="3.20" shape="60.35,-3.20 60.35,-11.80"/>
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
    <edge id="r2c7.e" from="r2b6" to="r2b7" priority="-1">
        <lane id="r2c7.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="14.85,-20.60 17.55,-20.60"/>
    </edge>
    <edge id="r2c7.w" from="r2b7" to="r2b6" priority="-1">
        <lane id="r2c7.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="17.55,-17.40 14.85,-17.40"/>
    </edge>
    <edge id="r2c8.e" from="r2b7" to="r2b8" priority="-1">
        <lane id="r2c8.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="17.55,-20.60 20.25,-20.60"/>
    </edge>
    <edge id="r2c8.w" from="r2b8" to="r2b7" priority="-1">
        <lane id="r2c8.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="20.25,-17.40 17.55,-17.40"/>
    </edge>
    <edge id="r2c9.e" from="r2b8" to="r2b9" priority="-1">
        <lane id="r2c9.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="20.25,-20.60 22.95,-20.60"/>
    </edge>
    <edge id="r2c9.w" from="r2b9" to="r2b8" priority="-1">
        <lane id="r2c9.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="22.95,-17.40 20.25,-17.40"/>
    </edge>
    <edge id="r3c1-r3c2" from="r3c1" to="r3b1" priority="-1">
        <lane id="r3c1-r3c2_0" index="0" speed="13.89" length="4.80" width="3.20" shape="-3.45,-39.60 1.35,-39.60"/>
    </edge>
    <edge id="r3c1.n" from="r4c1" to="r3c1" priority="-1">
        <lane id="r3c1.n_0" index="0" speed="13.89" length="4.60" width="3.20" shape="-9.05,-49.80 -9.05,-45.20"/>
    </edge>
    <edge id="r3c1.s" from="r2c1" to="r3c1" priority="-1">
        <lane id="r3c1.s_0" index="0" speed="13.89" length="4.60" width="3.20" shape="-12.25,-26.20 -12.25,-30.80"/>
    </edge>
    <edge id="r3c1.w" from="r3b1" to="r3c1" priority="-1">
        <lane id="r3c1.w_0" index="0" speed="13.89" length="4.80" width="3.20" shape="1.35,-36.40 -3.45,-36.40"/>
    </edge>
    <edge id="r3c10.e" from="r3b9" to="r3b10" priority="-1">
        <lane id="r3c10.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="22.95,-39.60 25.65,-39.60"/>
    </edge>
    <edge id="r3c10.w" from="r3b10" to="r3b9" priority="-1">
        <lane id="r3c10.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="25.65,-36.40 22.95,-36.40"/>
    </edge>
    <edge id="r3c11.e" from="r3b10" to="r3b11" priority="-1">
        <lane id="r3c11.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="25.65,-39.60 28.35,-39.60"/>
    </edge>
    <edge id="r3c11.w" from="r3b11" to="r3b10" priority="-1">
        <lane id="r3c11.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="28.35,-36.40 25.65,-36.40"/>
    </edge>
    <edge id="r3c12.e" from="r3b11" to="r3b12" priority="-1">
        <lane id="r3c12.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="28.35,-39.60 31.05,-39.60"/>
    </edge>
    <edge id="r3c12.w" from="r3b12" to="r3b11" priority="-1">
        <lane id="r3c12.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="31.05,-36.40 28.35,-36.40"/>
    </edge>
    <edge id="r3c13.e" from="r3b12" to="r3b13" priority="-1">
        <lane id="r3c13.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="31.05,-39.60 33.75,-39.60"/>
    </edge>
    <edge id="r3c13.w" from="r3b13" to="r3b12" priority="-1">
        <lane id="r3c13.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="33.75,-36.40 31.05,-36.40"/>
    </edge>
    <edge id="r3c14.e" from="r3b13" to="r3b14" priority="-1">
        <lane id="r3c14.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="33.75,-39.60 36.45,-39.60"/>
    </edge>
    <edge id="r3c14.w" from="r3b14" to="r3b13" priority="-1">
        <lane id="r3c14.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="36.45,-36.40 33.75,-36.40"/>
    </edge>
    <edge id="r3c15.e" from="r3b14" to="r3b15" priority="-1">
        <lane id="r3c15.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="36.45,-39.60 39.15,-39.60"/>
    </edge>
    <edge id="r3c15.w" from="r3b15" to="r3b14" priority="-1">
        <lane id="r3c15.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="39.15,-36.40 36.45,-36.40"/>
    </edge>
    <edge id="r3c16.e" from="r3b15" to="r3b16" priority="-1">
        <lane id="r3c16.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="39.15,-39.60 41.85,-39.60"/>
    </edge>
    <edge id="r3c16.w" from="r3b16" to="r3b15" priority="-1">
        <lane id="r3c16.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="41.85,-36.40 39.15,-36.40"/>
    </edge>
    <edge id="r3c17.e" from="r3b16" to="r3b17" priority="-1">
        <lane id="r3c17.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="41.85,-39.60 44.55,-39.60"/>
    </edge>
    <edge id="r3c17.w" from="r3b17" to="r3b16" priority="-1">
        <lane id="r3c17.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="44.55,-36.40 41.85,-36.40"/>
    </edge>
    <edge id="r3c18.e" from="r3b17" to="r3b18" priority="-1">
        <lane id="r3c18.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="44.55,-39.60 47.25,-39.60"/>
    </edge>
    <edge id="r3c18.w" from="r3b18" to="r3b17" priority="-1">
        <lane id="r3c18.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="47.25,-36.40 44.55,-36.40"/>
    </edge>
    <edge id="r3c19.e" from="r3b18" to="r3b19" priority="-1">
        <lane id="r3c19.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="47.25,-39.60 49.95,-39.60"/>
    </edge>
    <edge id="r3c19.w" from="r3b19" to="r3b18" priority="-1">
        <lane id="r3c19.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="49.95,-36.40 47.25,-36.40"/>
    </edge>
    <edge id="r3c2.e" from="r3b1" to="r3b2" priority="-1">
        <lane id="r3c2.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="1.35,-39.60 4.05,-39.60"/>
    </edge>
    <edge id="r3c2.w" from="r3b2" to="r3b1" priority="-1">
        <lane id="r3c2.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="4.05,-36.40 1.35,-36.40"/>
    </edge>
    <edge id="r3c20-r3c19" from="r3c20" to="r3b19" priority="-1">
        <lane id="r3c20-r3c19_0" index="0" speed="13.89" length="4.80" width="3.20" shape="54.75,-36.40 49.95,-36.40"/>
    </edge>
    <edge id="r3c20.e" from="r3b19" to="r3c20" priority="-1">
        <lane id="r3c20.e_0" index="0" speed="13.89" length="4.80" width="3.20" shape="49.95,-39.60 54.75,-39.60"/>
    </edge>
    <edge id="r3c20.n" from="r4c20" to="r3c20" priority="-1">
        <lane id="r3c20.n_0" index="0" speed="13.89" length="4.60" width="3.20" shape="63.55,-49.80 63.55,-45.20"/>
    </edge>
    <edge id="r3c20.s" from="r2c20" to="r3c20" priority="-1">
        <lane id="r3c20.s_0" index="0" speed="13.89" length="4.60" width="3.20" shape="60.35,-26.20 60.35,-30.80"/>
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
    <edge id="r3c7.e" from="r3b6" to="r3b7" priority="-1">
        <lane id="r3c7.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="14.85,-39.60 17.55,-39.60"/>
    </edge>
    <edge id="r3c7.w" from="r3b7" to="r3b6" priority="-1">
        <lane id="r3c7.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="17.55,-36.40 14.85,-36.40"/>
    </edge>
    <edge id="r3c8.e" from="r3b7" to="r3b8" priority="-1">
        <lane id="r3c8.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="17.55,-39.60 20.25,-39.60"/>
    </edge>
    <edge id="r3c8.w" from="r3b8" to="r3b7" priority="-1">
        <lane id="r3c8.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="20.25,-36.40 17.55,-36.40"/>
    </edge>
    <edge id="r3c9.e" from="r3b8" to="r3b9" priority="-1">
        <lane id="r3c9.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="20.25,-39.60 22.95,-39.60"/>
    </edge>
    <edge id="r3c9.w" from="r3b9" to="r3b8" priority="-1">
        <lane id="r3c9.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="22.95,-36.40 20.25,-36.40"/>
    </edge>
    <edge id="r4c1-r4c2" from="r4c1" to="r4b1" priority="-1">
        <lane id="r4c1-r4c2_0" index="0" speed="13.89" length="4.80" width="3.20" shape="-3.45,-58.60 1.35,-58.60"/>
    </edge>
    <edge id="r4c1.n" from="r5c1" to="r4c1" priority="-1">
        <lane id="r4c1.n_0" index="0" speed="13.89" length="8.60" width="3.20" shape="-9.05,-72.80 -9.05,-64.20"/>
    </edge>
    <edge id="r4c1.s" from="r3c1" to="r4c1" priority="-1">
        <lane id="r4c1.s_0" index="0" speed="13.89" length="4.60" width="3.20" shape="-12.25,-45.20 -12.25,-49.80"/>
    </edge>
    <edge id="r4c1.w" from="r4b1" to="r4c1" priority="-1">
        <lane id="r4c1.w_0" index="0" speed="13.89" length="4.80" width="3.20" shape="1.35,-55.40 -3.45,-55.40"/>
    </edge>
    <edge id="r4c10.e" from="r4b9" to="r4b10" priority="-1">
        <lane id="r4c10.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="22.95,-58.60 25.65,-58.60"/>
    </edge>
    <edge id="r4c10.w" from="r4b10" to="r4b9" priority="-1">
        <lane id="r4c10.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="25.65,-55.40 22.95,-55.40"/>
    </edge>
    <edge id="r4c11.e" from="r4b10" to="r4b11" priority="-1">
        <lane id="r4c11.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="25.65,-58.60 28.35,-58.60"/>
    </edge>
    <edge id="r4c11.w" from="r4b11" to="r4b10" priority="-1">
        <lane id="r4c11.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="28.35,-55.40 25.65,-55.40"/>
    </edge>
    <edge id="r4c12.e" from="r4b11" to="r4b12" priority="-1">
        <lane id="r4c12.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="28.35,-58.60 31.05,-58.60"/>
    </edge>
    <edge id="r4c12.w" from="r4b12" to="r4b11" priority="-1">
        <lane id="r4c12.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="31.05,-55.40 28.35,-55.40"/>
    </edge>
    <edge id="r4c13.e" from="r4b12" to="r4b13" priority="-1">
        <lane id="r4c13.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="31.05,-58.60 33.75,-58.60"/>
    </edge>
    <edge id="r4c13.w" from="r4b13" to="r4b12" priority="-1">
        <lane id="r4c13.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="33.75,-55.40 31.05,-55.40"/>
    </edge>
    <edge id="r4c14.e" from="r4b13" to="r4b14" priority="-1">
        <lane id="r4c14.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="33.75,-58.60 36.45,-58.60"/>
    </edge>
    <edge id="r4c14.w" from="r4b14" to="r4b13" priority="-1">
        <lane id="r4c14.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="36.45,-55.40 33.75,-55.40"/>
    </edge>
    <edge id="r4c15.e" from="r4b14" to="r4b15" priority="-1">
        <lane id="r4c15.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="36.45,-58.60 39.15,-58.60"/>
    </edge>
    <edge id="r4c15.w" from="r4b15" to="r4b14" priority="-1">
        <lane id="r4c15.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="39.15,-55.40 36.45,-55.40"/>
    </edge>
    <edge id="r4c16.e" from="r4b15" to="r4b16" priority="-1">
        <lane id="r4c16.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="39.15,-58.60 41.85,-58.60"/>
    </edge>
    <edge id="r4c16.w" from="r4b16" to="r4b15" priority="-1">
        <lane id="r4c16.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="41.85,-55.40 39.15,-55.40"/>
    </edge>
    <edge id="r4c17.e" from="r4b16" to="r4b17" priority="-1">
        <lane id="r4c17.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="41.85,-58.60 44.55,-58.60"/>
    </edge>
    <edge id="r4c17.w" from="r4b17" to="r4b16" priority="-1">
        <lane id="r4c17.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="44.55,-55.40 41.85,-55.40"/>
    </edge>
    <edge id="r4c18.e" from="r4b17" to="r4b18" priority="-1">
        <lane id="r4c18.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="44.55,-58.60 47.25,-58.60"/>
    </edge>
    <edge id="r4c18.w" from="r4b18" to="r4b17" priority="-1">
        <lane id="r4c18.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="47.25,-55.40 44.55,-55.40"/>
    </edge>
    <edge id="r4c19.e" from="r4b18" to="r4b19" priority="-1">
        <lane id="r4c19.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="47.25,-58.60 49.95,-58.60"/>
    </edge>
    <edge id="r4c19.w" from="r4b19" to="r4b18" priority="-1">
        <lane id="r4c19.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="49.95,-55.40 47.25,-55.40"/>
    </edge>
    <edge id="r4c2.e" from="r4b1" to="r4b2" priority="-1">
        <lane id="r4c2.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="1.35,-58.60 4.05,-58.60"/>
    </edge>
    <edge id="r4c2.w" from="r4b2" to="r4b1" priority="-1">
        <lane id="r4c2.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="4.05,-55.40 1.35,-55.40"/>
    </edge>
    <edge id="r4c20-r4c19" from="r4c20" to="r4b19" priority="-1">
        <lane id="r4c20-r4c19_0" index="0" speed="13.89" length="4.80" width="3.20" shape="54.75,-55.40 49.95,-55.40"/>
    </edge>
    <edge id="r4c20.e" from="r4b19" to="r4c20" priority="-1">
        <lane id="r4c20.e_0" index="0" speed="13.89" length="4.80" width="3.20" shape="49.95,-58.60 54.75,-58.60"/>
    </edge>
    <edge id="r4c20.n" from="r5c20" to="r4c20" priority="-1">
        <lane id="r4c20.n_0" index="0" speed="13.89" length="4.60" width="3.20" shape="63.55,-68.80 63.55,-64.20"/>
    </edge>
    <edge id="r4c20.s" from="r3c20" to="r4c20" priority="-1">
        <lane id="r4c20.s_0" index="0" speed="13.89" length="4.60" width="3.20" shape="60.35,-45.20 60.35,-49.80"/>
    </edge>
    <edge id="r4c3.e" from="r4b2" to="r4b3" priority="-1">
        <lane id="r4c3.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="4.05,-58.60 6.75,-58.60"/>
    </edge>
    <edge id="r4c3.w" from="r4b3" to="r4b2" priority="-1">
        <lane id="r4c3.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="6.75,-55.40 4.05,-55.40"/>
    </edge>
    <edge id="r4c4.e" from="r4b3" to="r4b4" priority="-1">
        <lane id="r4c4.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="6.75,-58.60 9.45,-58.60"/>
    </edge>
    <edge id="r4c4.w" from="r4b4" to="r4b3" priority="-1">
        <lane id="r4c4.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="9.45,-55.40 6.75,-55.40"/>
    </edge>
    <edge id="r4c5.e" from="r4b4" to="r4b5" priority="-1">
        <lane id="r4c5.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="9.45,-58.60 12.15,-58.60"/>
    </edge>
    <edge id="r4c5.w" from="r4b5" to="r4b4" priority="-1">
        <lane id="r4c5.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="12.15,-55.40 9.45,-55.40"/>
    </edge>
    <edge id="r4c6.e" from="r4b5" to="r4b6" priority="-1">
        <lane id="r4c6.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="12.15,-58.60 14.85,-58.60"/>
    </edge>
    <edge id="r4c6.w" from="r4b6" to="r4b5" priority="-1">
        <lane id="r4c6.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="14.85,-55.40 12.15,-55.40"/>
    </edge>
    <edge id="r4c7.e" from="r4b6" to="r4b7" priority="-1">
        <lane id="r4c7.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="14.85,-58.60 17.55,-58.60"/>
    </edge>
    <edge id="r4c7.w" from="r4b7" to="r4b6" priority="-1">
        <lane id="r4c7.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="17.55,-55.40 14.85,-55.40"/>
    </edge>
    <edge id="r4c8.e" from="r4b7" to="r4b8" priority="-1">
        <lane id="r4c8.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="17.55,-58.60 20.25,-58.60"/>
    </edge>
    <edge id="r4c8.w" from="r4b8" to="r4b7" priority="-1">
        <lane id="r4c8.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="20.25,-55.40 17.55,-55.40"/>
    </edge>
    <edge id="r4c9.e" from="r4b8" to="r4b9" priority="-1">
        <lane id="r4c9.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="20.25,-58.60 22.95,-58.60"/>
    </edge>
    <edge id="r4c9.w" from="r4b9" to="r4b8" priority="-1">
        <lane id="r4c9.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="22.95,-55.40 20.25,-55.40"/>
    </edge>
    <edge id="r5c1-r5c2" from="r5c1" to="r5b1" priority="-1">
        <lane id="r5c1-r5c2_0" index="0" speed="13.89" length="8.80" width="3.20" shape="-7.45,-77.60 1.35,-77.60"/>
    </edge>
    <edge id="r5c1.s" from="r4c1" to="r5c1" priority="-1">
        <lane id="r5c1.s_0" index="0" speed="13.89" length="8.60" width="3.20" shape="-12.25,-64.20 -12.25,-72.80"/>
    </edge>
    <edge id="r5c1.w" from="r5b1" to="r5c1" priority="-1">
        <lane id="r5c1.w_0" index="0" speed="13.89" length="8.80" width="3.20" shape="1.35,-74.40 -7.45,-74.40"/>
    </edge>
    <edge id="r5c10.e" from="r5b9" to="r5b10" priority="-1">
        <lane id="r5c10.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="22.95,-77.60 25.65,-77.60"/>
    </edge>
    <edge id="r5c10.w" from="r5b10" to="r5b9" priority="-1">
        <lane id="r5c10.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="25.65,-74.40 22.95,-74.40"/>
    </edge>
    <edge id="r5c11.e" from="r5b10" to="r5b11" priority="-1">
        <lane id="r5c11.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="25.65,-77.60 28.35,-77.60"/>
    </edge>
    <edge id="r5c11.w" from="r5b11" to="r5b10" priority="-1">
        <lane id="r5c11.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="28.35,-74.40 25.65,-74.40"/>
    </edge>
    <edge id="r5c12.e" from="r5b11" to="r5b12" priority="-1">
        <lane id="r5c12.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="28.35,-77.60 31.05,-77.60"/>
    </edge>
    <edge id="r5c12.w" from="r5b12" to="r5b11" priority="-1">
        <lane id="r5c12.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="31.05,-74.40 28.35,-74.40"/>
    </edge>
    <edge id="r5c13.e" from="r5b12" to="r5b13" priority="-1">
        <lane id="r5c13.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="31.05,-77.60 33.75,-77.60"/>
    </edge>
    <edge id="r5c13.w" from="r5b13" to="r5b12" priority="-1">
        <lane id="r5c13.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="33.75,-74.40 31.05,-74.40"/>
    </edge>
    <edge id="r5c14.e" from="r5b13" to="r5b14" priority="-1">
        <lane id="r5c14.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="33.75,-77.60 36.45,-77.60"/>
    </edge>
    <edge id="r5c14.w" from="r5b14" to="r5b13" priority="-1">
        <lane id="r5c14.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="36.45,-74.40 33.75,-74.40"/>
    </edge>
    <edge id="r5c15.e" from="r5b14" to="r5b15" priority="-1">
        <lane id="r5c15.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="36.45,-77.60 39.15,-77.60"/>
    </edge>
    <edge id="r5c15.w" from="r5b15" to="r5b14" priority="-1">
        <lane id="r5c15.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="39.15,-74.40 36.45,-74.40"/>
    </edge>
    <edge id="r5c16.e" from="r5b15" to="r5b16" priority="-1">
        <lane id="r5c16.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="39.15,-77.60 41.85,-77.60"/>
    </edge>
    <edge id="r5c16.w" from="r5b16" to="r5b15" priority="-1">
        <lane id="r5c16.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="41.85,-74.40 39.15,-74.40"/>
    </edge>
    <edge id="r5c17.e" from="r5b16" to="r5b17" priority="-1">
        <lane id="r5c17.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="41.85,-77.60 44.55,-77.60"/>
    </edge>
    <edge id="r5c17.w" from="r5b17" to="r5b16" priority="-1">
        <lane id="r5c17.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="44.55,-74.40 41.85,-74.40"/>
    </edge>
    <edge id="r5c18.e" from="r5b17" to="r5b18" priority="-1">
        <lane id="r5c18.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="44.55,-77.60 47.25,-77.60"/>
    </edge>
    <edge id="r5c18.w" from="r5b18" to="r5b17" priority="-1">
        <lane id="r5c18.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="47.25,-74.40 44.55,-74.40"/>
    </edge>
    <edge id="r5c19.e" from="r5b18" to="r5b19" priority="-1">
        <lane id="r5c19.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="47.25,-77.60 49.95,-77.60"/>
    </edge>
    <edge id="r5c19.w" from="r5b19" to="r5b18" priority="-1">
        <lane id="r5c19.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="49.95,-74.40 47.25,-74.40"/>
    </edge>
    <edge id="r5c2.e" from="r5b1" to="r5b2" priority="-1">
        <lane id="r5c2.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="1.35,-77.60 4.05,-77.60"/>
    </edge>
    <edge id="r5c2.w" from="r5b2" to="r5b1" priority="-1">
        <lane id="r5c2.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="4.05,-74.40 1.35,-74.40"/>
    </edge>
    <edge id="r5c20-r5c19" from="r5c20" to="r5b19" priority="-1">
        <lane id="r5c20-r5c19_0" index="0" speed="13.89" length="4.80" width="3.20" shape="54.75,-74.40 49.95,-74.40"/>
    </edge>
    <edge id="r5c20.e" from="r5b19" to="r5c20" priority="-1">
        <lane id="r5c20.e_0" index="0" speed="13.89" length="4.80" width="3.20" shape="49.95,-77.60 54.75,-77.60"/>
    </edge>
    <edge id="r5c20.s" from="r4c20" to="r5c20" priority="-1">
        <lane id="r5c20.s_0" index="0" speed="13.89" length="4.60" width="3.20" shape="60.35,-64.20 60.35,-68.80"/>
    </edge>
    <edge id="r5c20.w" from="gate" to="r5c20" priority="-1">
        <lane id="r5c20.w_0" index="0" speed="13.89" length="4.80" width="3.20" shape="73.95,-74.40 69.15,-74.40"/>
    </edge>
    <edge id="r5c3.e" from="r5b2" to="r5b3" priority="-1">
        <lane id="r5c3.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="4.05,-77.60 6.75,-77.60"/>
    </edge>
    <edge id="r5c3.w" from="r5b3" to="r5b2" priority="-1">
        <lane id="r5c3.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="6.75,-74.40 4.05,-74.40"/>
    </edge>
    <edge id="r5c4.e" from="r5b3" to="r5b4" priority="-1">
        <lane id="r5c4.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="6.75,-77.60 9.45,-77.60"/>
    </edge>
    <edge id="r5c4.w" from="r5b4" to="r5b3" priority="-1">
        <lane id="r5c4.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="9.45,-74.40 6.75,-74.40"/>
    </edge>
    <edge id="r5c5.e" from="r5b4" to="r5b5" priority="-1">
        <lane id="r5c5.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="9.45,-77.60 12.15,-77.60"/>
    </edge>
    <edge id="r5c5.w" from="r5b5" to="r5b4" priority="-1">
        <lane id="r5c5.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="12.15,-74.40 9.45,-74.40"/>
    </edge>
    <edge id="r5c6.e" from="r5b5" to="r5b6" priority="-1">
        <lane id="r5c6.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="12.15,-77.60 14.85,-77.60"/>
    </edge>
    <edge id="r5c6.w" from="r5b6" to="r5b5" priority="-1">
        <lane id="r5c6.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="14.85,-74.40 12.15,-74.40"/>
    </edge>
    <edge id="r5c7.e" from="r5b6" to="r5b7" priority="-1">
        <lane id="r5c7.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="14.85,-77.60 17.55,-77.60"/>
    </edge>
    <edge id="r5c7.w" from="r5b7" to="r5b6" priority="-1">
        <lane id="r5c7.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="17.55,-74.40 14.85,-74.40"/>
    </edge>
    <edge id="r5c8.e" from="r5b7" to="r5b8" priority="-1">
        <lane id="r5c8.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="17.55,-77.60 20.25,-77.60"/>
    </edge>
    <edge id="r5c8.w" from="r5b8" to="r5b7" priority="-1">
        <lane id="r5c8.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="20.25,-74.40 17.55,-74.40"/>
    </edge>
    <edge id="r5c9.e" from="r5b8" to="r5b9" priority="-1">
        <lane id="r5c9.e_0" index="0" speed="13.89" length="2.70" width="3.20" shape="20.25,-77.60 22.95,-77.60"/>
    </edge>
    <edge id="r5c9.w" from="r5b9" to="r5b8" priority="-1">
        <lane id="r5c9.w_0" index="0" speed="13.89" length="2.70" width="3.20" shape="22.95,-74.40 20.25,-74.40"/>
    </edge>

    <junction id="gate" type="priority" x="73.95" y="-76.00" incLanes="entrance_0 exit_0" intLanes=":gate_0_0 :gate_1_0" shape="73.95,-72.80 73.95,-79.20 73.95,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="outside" type="dead_end" x="93.95" y="-76.00" incLanes="leave_0" intLanes="" shape="93.95,-76.00 93.95,-79.20 93.95,-76.00"/>
    <junction id="r1b1" type="priority" x="1.35" y="0.00" incLanes="r1c2.w_0 r1c1-r1c2_0" intLanes=":r1b1_0_0 :r1b1_1_0" shape="1.35,3.20 1.35,-3.20 1.35,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b10" type="priority" x="25.65" y="0.00" incLanes="r1c11.w_0 r1c10.e_0" intLanes=":r1b10_0_0 :r1b10_1_0" shape="25.65,3.20 25.65,-3.20 25.65,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b11" type="priority" x="28.35" y="0.00" incLanes="r1c12.w_0 r1c11.e_0" intLanes=":r1b11_0_0 :r1b11_1_0" shape="28.35,3.20 28.35,-3.20 28.35,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b12" type="priority" x="31.05" y="0.00" incLanes="r1c13.w_0 r1c12.e_0" intLanes=":r1b12_0_0 :r1b12_1_0" shape="31.05,3.20 31.05,-3.20 31.05,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b13" type="priority" x="33.75" y="0.00" incLanes="r1c14.w_0 r1c13.e_0" intLanes=":r1b13_0_0 :r1b13_1_0" shape="33.75,3.20 33.75,-3.20 33.75,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b14" type="priority" x="36.45" y="0.00" incLanes="r1c15.w_0 r1c14.e_0" intLanes=":r1b14_0_0 :r1b14_1_0" shape="36.45,3.20 36.45,-3.20 36.45,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b15" type="priority" x="39.15" y="0.00" incLanes="r1c16.w_0 r1c15.e_0" intLanes=":r1b15_0_0 :r1b15_1_0" shape="39.15,3.20 39.15,-3.20 39.15,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b16" type="priority" x="41.85" y="0.00" incLanes="r1c17.w_0 r1c16.e_0" intLanes=":r1b16_0_0 :r1b16_1_0" shape="41.85,3.20 41.85,-3.20 41.85,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b17" type="priority" x="44.55" y="0.00" incLanes="r1c18.w_0 r1c17.e_0" intLanes=":r1b17_0_0 :r1b17_1_0" shape="44.55,3.20 44.55,-3.20 44.55,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b18" type="priority" x="47.25" y="0.00" incLanes="r1c19.w_0 r1c18.e_0" intLanes=":r1b18_0_0 :r1b18_1_0" shape="47.25,3.20 47.25,-3.20 47.25,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b19" type="priority" x="49.95" y="0.00" incLanes="r1c20-r1c19_0 r1c19.e_0" intLanes=":r1b19_0_0 :r1b19_1_0" shape="49.95,3.20 49.95,-3.20 49.95,3.20" radius="1.50">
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
    <junction id="r1b6" type="priority" x="14.85" y="0.00" incLanes="r1c7.w_0 r1c6.e_0" intLanes=":r1b6_0_0 :r1b6_1_0" shape="14.85,3.20 14.85,-3.20 14.85,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b7" type="priority" x="17.55" y="0.00" incLanes="r1c8.w_0 r1c7.e_0" intLanes=":r1b7_0_0 :r1b7_1_0" shape="17.55,3.20 17.55,-3.20 17.55,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b8" type="priority" x="20.25" y="0.00" incLanes="r1c9.w_0 r1c8.e_0" intLanes=":r1b8_0_0 :r1b8_1_0" shape="20.25,3.20 20.25,-3.20 20.25,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b9" type="priority" x="22.95" y="0.00" incLanes="r1c10.w_0 r1c9.e_0" intLanes=":r1b9_0_0 :r1b9_1_0" shape="22.95,3.20 22.95,-3.20 22.95,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1c1" type="priority" x="-10.65" y="0.00" incLanes="r1c1.w_0 r1c1.n_0" intLanes=":r1c1_0_0 :r1c1_1_0" shape="-7.45,3.20 -7.45,-3.20 -13.85,-3.20 -13.14,0.36 -12.25,1.60 -11.01,2.49 -9.41,3.02" radius="4.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1c20" type="priority" x="61.95" y="0.00" incLanes="r1c20.n_0 r1c20.e_0" intLanes=":r1c20_0_0 :r1c20_1_0" shape="65.15,-3.20 58.75,-3.20 58.75,3.20 62.31,2.49 63.55,1.60 64.44,0.36 64.97,-1.24" radius="4.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b1" type="priority" x="1.35" y="-19.00" incLanes="r2c2.w_0 r2c1-r2c2_0" intLanes=":r2b1_0_0 :r2b1_1_0" shape="1.35,-15.80 1.35,-22.20 1.35,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b10" type="priority" x="25.65" y="-19.00" incLanes="r2c11.w_0 r2c10.e_0" intLanes=":r2b10_0_0 :r2b10_1_0" shape="25.65,-15.80 25.65,-22.20 25.65,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b11" type="priority" x="28.35" y="-19.00" incLanes="r2c12.w_0 r2c11.e_0" intLanes=":r2b11_0_0 :r2b11_1_0" shape="28.35,-15.80 28.35,-22.20 28.35,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b12" type="priority" x="31.05" y="-19.00" incLanes="r2c13.w_0 r2c12.e_0" intLanes=":r2b12_0_0 :r2b12_1_0" shape="31.05,-15.80 31.05,-22.20 31.05,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b13" type="priority" x="33.75" y="-19.00" incLanes="r2c14.w_0 r2c13.e_0" intLanes=":r2b13_0_0 :r2b13_1_0" shape="33.75,-15.80 33.75,-22.20 33.75,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b14" type="priority" x="36.45" y="-19.00" incLanes="r2c15.w_0 r2c14.e_0" intLanes=":r2b14_0_0 :r2b14_1_0" shape="36.45,-15.80 36.45,-22.20 36.45,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b15" type="priority" x="39.15" y="-19.00" incLanes="r2c16.w_0 r2c15.e_0" intLanes=":r2b15_0_0 :r2b15_1_0" shape="39.15,-15.80 39.15,-22.20 39.15,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b16" type="priority" x="41.85" y="-19.00" incLanes="r2c17.w_0 r2c16.e_0" intLanes=":r2b16_0_0 :r2b16_1_0" shape="41.85,-15.80 41.85,-22.20 41.85,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b17" type="priority" x="44.55" y="-19.00" incLanes="r2c18.w_0 r2c17.e_0" intLanes=":r2b17_0_0 :r2b17_1_0" shape="44.55,-15.80 44.55,-22.20 44.55,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b18" type="priority" x="47.25" y="-19.00" incLanes="r2c19.w_0 r2c18.e_0" intLanes=":r2b18_0_0 :r2b18_1_0" shape="47.25,-15.80 47.25,-22.20 47.25,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b19" type="priority" x="49.95" y="-19.00" incLanes="r2c20-r2c19_0 r2c19.e_0" intLanes=":r2b19_0_0 :r2b19_1_0" shape="49.95,-15.80 49.95,-22.20 49.95,-15.80" radius="1.50">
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
    <junction id="r2b6" type="priority" x="14.85" y="-19.00" incLanes="r2c7.w_0 r2c6.e_0" intLanes=":r2b6_0_0 :r2b6_1_0" shape="14.85,-15.80 14.85,-22.20 14.85,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b7" type="priority" x="17.55" y="-19.00" incLanes="r2c8.w_0 r2c7.e_0" intLanes=":r2b7_0_0 :r2b7_1_0" shape="17.55,-15.80 17.55,-22.20 17.55,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b8" type="priority" x="20.25" y="-19.00" incLanes="r2c9.w_0 r2c8.e_0" intLanes=":r2b8_0_0 :r2b8_1_0" shape="20.25,-15.80 20.25,-22.20 20.25,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b9" type="priority" x="22.95" y="-19.00" incLanes="r2c10.w_0 r2c9.e_0" intLanes=":r2b9_0_0 :r2b9_1_0" shape="22.95,-15.80 22.95,-22.20 22.95,-15.80" radius="1.50">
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
    <junction id="r2c20" type="priority" x="61.95" y="-19.00" incLanes="r2c20.s_0 r2c20.n_0 r2c20.e_0" intLanes=":r2c20_0_0 :r2c20_1_0 :r2c20_2_0 :r2c20_6_0 :r2c20_4_0 :r2c20_5_0" shape="58.75,-11.80 65.15,-11.80 65.15,-26.20 58.75,-26.20 58.31,-23.98 57.75,-23.20 56.97,-22.64 55.97,-22.31 54.75,-22.20 54.75,-15.80 56.97,-15.36 57.75,-14.80 58.31,-14.02 58.64,-13.02" radius="4.00">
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
    <junction id="r3b10" type="priority" x="25.65" y="-38.00" incLanes="r3c11.w_0 r3c10.e_0" intLanes=":r3b10_0_0 :r3b10_1_0" shape="25.65,-34.80 25.65,-41.20 25.65,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b11" type="priority" x="28.35" y="-38.00" incLanes="r3c12.w_0 r3c11.e_0" intLanes=":r3b11_0_0 :r3b11_1_0" shape="28.35,-34.80 28.35,-41.20 28.35,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b12" type="priority" x="31.05" y="-38.00" incLanes="r3c13.w_0 r3c12.e_0" intLanes=":r3b12_0_0 :r3b12_1_0" shape="31.05,-34.80 31.05,-41.20 31.05,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b13" type="priority" x="33.75" y="-38.00" incLanes="r3c14.w_0 r3c13.e_0" intLanes=":r3b13_0_0 :r3b13_1_0" shape="33.75,-34.80 33.75,-41.20 33.75,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b14" type="priority" x="36.45" y="-38.00" incLanes="r3c15.w_0 r3c14.e_0" intLanes=":r3b14_0_0 :r3b14_1_0" shape="36.45,-34.80 36.45,-41.20 36.45,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b15" type="priority" x="39.15" y="-38.00" incLanes="r3c16.w_0 r3c15.e_0" intLanes=":r3b15_0_0 :r3b15_1_0" shape="39.15,-34.80 39.15,-41.20 39.15,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b16" type="priority" x="41.85" y="-38.00" incLanes="r3c17.w_0 r3c16.e_0" intLanes=":r3b16_0_0 :r3b16_1_0" shape="41.85,-34.80 41.85,-41.20 41.85,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b17" type="priority" x="44.55" y="-38.00" incLanes="r3c18.w_0 r3c17.e_0" intLanes=":r3b17_0_0 :r3b17_1_0" shape="44.55,-34.80 44.55,-41.20 44.55,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b18" type="priority" x="47.25" y="-38.00" incLanes="r3c19.w_0 r3c18.e_0" intLanes=":r3b18_0_0 :r3b18_1_0" shape="47.25,-34.80 47.25,-41.20 47.25,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b19" type="priority" x="49.95" y="-38.00" incLanes="r3c20-r3c19_0 r3c19.e_0" intLanes=":r3b19_0_0 :r3b19_1_0" shape="49.95,-34.80 49.95,-41.20 49.95,-34.80" radius="1.50">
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
    <junction id="r3b6" type="priority" x="14.85" y="-38.00" incLanes="r3c7.w_0 r3c6.e_0" intLanes=":r3b6_0_0 :r3b6_1_0" shape="14.85,-34.80 14.85,-41.20 14.85,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b7" type="priority" x="17.55" y="-38.00" incLanes="r3c8.w_0 r3c7.e_0" intLanes=":r3b7_0_0 :r3b7_1_0" shape="17.55,-34.80 17.55,-41.20 17.55,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b8" type="priority" x="20.25" y="-38.00" incLanes="r3c9.w_0 r3c8.e_0" intLanes=":r3b8_0_0 :r3b8_1_0" shape="20.25,-34.80 20.25,-41.20 20.25,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b9" type="priority" x="22.95" y="-38.00" incLanes="r3c10.w_0 r3c9.e_0" intLanes=":r3b9_0_0 :r3b9_1_0" shape="22.95,-34.80 22.95,-41.20 22.95,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3c1" type="priority" x="-10.65" y="-38.00" incLanes="r3c1.s_0 r3c1.w_0 r3c1.n_0" intLanes=":r3c1_0_0 :r3c1_6_0 :r3c1_2_0 :r3c1_3_0 :r3c1_4_0 :r3c1_5_0" shape="-13.85,-30.80 -7.45,-30.80 -7.01,-33.02 -6.45,-33.80 -5.67,-34.36 -4.67,-34.69 -3.45,-34.80 -3.45,-41.20 -5.67,-41.64 -6.45,-42.20 -7.01,-42.98 -7.34,-43.98 -7.45,-45.20 -13.85,-45.20" radius="4.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="r3c20" type="priority" x="61.95" y="-38.00" incLanes="r3c20.s_0 r3c20.n_0 r3c20.e_0" intLanes=":r3c20_0_0 :r3c20_1_0 :r3c20_2_0 :r3c20_6_0 :r3c20_4_0 :r3c20_5_0" shape="58.75,-30.80 65.15,-30.80 65.15,-45.20 58.75,-45.20 58.31,-42.98 57.75,-42.20 56.97,-41.64 55.97,-41.31 54.75,-41.20 54.75,-34.80 56.97,-34.36 57.75,-33.80 58.31,-33.02 58.64,-32.02" radius="4.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="r4b1" type="priority" x="1.35" y="-57.00" incLanes="r4c2.w_0 r4c1-r4c2_0" intLanes=":r4b1_0_0 :r4b1_1_0" shape="1.35,-53.80 1.35,-60.20 1.35,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b10" type="priority" x="25.65" y="-57.00" incLanes="r4c11.w_0 r4c10.e_0" intLanes=":r4b10_0_0 :r4b10_1_0" shape="25.65,-53.80 25.65,-60.20 25.65,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b11" type="priority" x="28.35" y="-57.00" incLanes="r4c12.w_0 r4c11.e_0" intLanes=":r4b11_0_0 :r4b11_1_0" shape="28.35,-53.80 28.35,-60.20 28.35,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b12" type="priority" x="31.05" y="-57.00" incLanes="r4c13.w_0 r4c12.e_0" intLanes=":r4b12_0_0 :r4b12_1_0" shape="31.05,-53.80 31.05,-60.20 31.05,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b13" type="priority" x="33.75" y="-57.00" incLanes="r4c14.w_0 r4c13.e_0" intLanes=":r4b13_0_0 :r4b13_1_0" shape="33.75,-53.80 33.75,-60.20 33.75,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b14" type="priority" x="36.45" y="-57.00" incLanes="r4c15.w_0 r4c14.e_0" intLanes=":r4b14_0_0 :r4b14_1_0" shape="36.45,-53.80 36.45,-60.20 36.45,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b15" type="priority" x="39.15" y="-57.00" incLanes="r4c16.w_0 r4c15.e_0" intLanes=":r4b15_0_0 :r4b15_1_0" shape="39.15,-53.80 39.15,-60.20 39.15,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b16" type="priority" x="41.85" y="-57.00" incLanes="r4c17.w_0 r4c16.e_0" intLanes=":r4b16_0_0 :r4b16_1_0" shape="41.85,-53.80 41.85,-60.20 41.85,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b17" type="priority" x="44.55" y="-57.00" incLanes="r4c18.w_0 r4c17.e_0" intLanes=":r4b17_0_0 :r4b17_1_0" shape="44.55,-53.80 44.55,-60.20 44.55,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b18" type="priority" x="47.25" y="-57.00" incLanes="r4c19.w_0 r4c18.e_0" intLanes=":r4b18_0_0 :r4b18_1_0" shape="47.25,-53.80 47.25,-60.20 47.25,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b19" type="priority" x="49.95" y="-57.00" incLanes="r4c20-r4c19_0 r4c19.e_0" intLanes=":r4b19_0_0 :r4b19_1_0" shape="49.95,-53.80 49.95,-60.20 49.95,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b2" type="priority" x="4.05" y="-57.00" incLanes="r4c3.w_0 r4c2.e_0" intLanes=":r4b2_0_0 :r4b2_1_0" shape="4.05,-53.80 4.05,-60.20 4.05,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b3" type="priority" x="6.75" y="-57.00" incLanes="r4c4.w_0 r4c3.e_0" intLanes=":r4b3_0_0 :r4b3_1_0" shape="6.75,-53.80 6.75,-60.20 6.75,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b4" type="priority" x="9.45" y="-57.00" incLanes="r4c5.w_0 r4c4.e_0" intLanes=":r4b4_0_0 :r4b4_1_0" shape="9.45,-53.80 9.45,-60.20 9.45,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b5" type="priority" x="12.15" y="-57.00" incLanes="r4c6.w_0 r4c5.e_0" intLanes=":r4b5_0_0 :r4b5_1_0" shape="12.15,-53.80 12.15,-60.20 12.15,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b6" type="priority" x="14.85" y="-57.00" incLanes="r4c7.w_0 r4c6.e_0" intLanes=":r4b6_0_0 :r4b6_1_0" shape="14.85,-53.80 14.85,-60.20 14.85,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b7" type="priority" x="17.55" y="-57.00" incLanes="r4c8.w_0 r4c7.e_0" intLanes=":r4b7_0_0 :r4b7_1_0" shape="17.55,-53.80 17.55,-60.20 17.55,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b8" type="priority" x="20.25" y="-57.00" incLanes="r4c9.w_0 r4c8.e_0" intLanes=":r4b8_0_0 :r4b8_1_0" shape="20.25,-53.80 20.25,-60.20 20.25,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b9" type="priority" x="22.95" y="-57.00" incLanes="r4c10.w_0 r4c9.e_0" intLanes=":r4b9_0_0 :r4b9_1_0" shape="22.95,-53.80 22.95,-60.20 22.95,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4c1" type="priority" x="-10.65" y="-57.00" incLanes="r4c1.s_0 r4c1.w_0 r4c1.n_0" intLanes=":r4c1_0_0 :r4c1_6_0 :r4c1_2_0 :r4c1_3_0 :r4c1_4_0 :r4c1_5_0" shape="-13.85,-49.80 -7.45,-49.80 -7.01,-52.02 -6.45,-52.80 -5.67,-53.36 -4.67,-53.69 -3.45,-53.80 -3.45,-60.20 -5.67,-60.64 -6.45,-61.20 -7.01,-61.98 -7.34,-62.98 -7.45,-64.20 -13.85,-64.20" radius="4.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="r4c20" type="priority" x="61.95" y="-57.00" incLanes="r4c20.s_0 r4c20.n_0 r4c20.e_0" intLanes=":r4c20_0_0 :r4c20_1_0 :r4c20_2_0 :r4c20_6_0 :r4c20_4_0 :r4c20_5_0" shape="58.75,-49.80 65.15,-49.80 65.15,-64.20 58.75,-64.20 58.31,-61.98 57.75,-61.20 56.97,-60.64 55.97,-60.31 54.75,-60.20 54.75,-53.80 56.97,-53.36 57.75,-52.80 58.31,-52.02 58.64,-51.02" radius="4.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="r5b1" type="priority" x="1.35" y="-76.00" incLanes="r5c2.w_0 r5c1-r5c2_0" intLanes=":r5b1_0_0 :r5b1_1_0" shape="1.35,-72.80 1.35,-79.20 1.35,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b10" type="priority" x="25.65" y="-76.00" incLanes="r5c11.w_0 r5c10.e_0" intLanes=":r5b10_0_0 :r5b10_1_0" shape="25.65,-72.80 25.65,-79.20 25.65,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b11" type="priority" x="28.35" y="-76.00" incLanes="r5c12.w_0 r5c11.e_0" intLanes=":r5b11_0_0 :r5b11_1_0" shape="28.35,-72.80 28.35,-79.20 28.35,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b12" type="priority" x="31.05" y="-76.00" incLanes="r5c13.w_0 r5c12.e_0" intLanes=":r5b12_0_0 :r5b12_1_0" shape="31.05,-72.80 31.05,-79.20 31.05,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b13" type="priority" x="33.75" y="-76.00" incLanes="r5c14.w_0 r5c13.e_0" intLanes=":r5b13_0_0 :r5b13_1_0" shape="33.75,-72.80 33.75,-79.20 33.75,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b14" type="priority" x="36.45" y="-76.00" incLanes="r5c15.w_0 r5c14.e_0" intLanes=":r5b14_0_0 :r5b14_1_0" shape="36.45,-72.80 36.45,-79.20 36.45,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b15" type="priority" x="39.15" y="-76.00" incLanes="r5c16.w_0 r5c15.e_0" intLanes=":r5b15_0_0 :r5b15_1_0" shape="39.15,-72.80 39.15,-79.20 39.15,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b16" type="priority" x="41.85" y="-76.00" incLanes="r5c17.w_0 r5c16.e_0" intLanes=":r5b16_0_0 :r5b16_1_0" shape="41.85,-72.80 41.85,-79.20 41.85,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b17" type="priority" x="44.55" y="-76.00" incLanes="r5c18.w_0 r5c17.e_0" intLanes=":r5b17_0_0 :r5b17_1_0" shape="44.55,-72.80 44.55,-79.20 44.55,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b18" type="priority" x="47.25" y="-76.00" incLanes="r5c19.w_0 r5c18.e_0" intLanes=":r5b18_0_0 :r5b18_1_0" shape="47.25,-72.80 47.25,-79.20 47.25,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b19" type="priority" x="49.95" y="-76.00" incLanes="r5c20-r5c19_0 r5c19.e_0" intLanes=":r5b19_0_0 :r5b19_1_0" shape="49.95,-72.80 49.95,-79.20 49.95,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b2" type="priority" x="4.05" y="-76.00" incLanes="r5c3.w_0 r5c2.e_0" intLanes=":r5b2_0_0 :r5b2_1_0" shape="4.05,-72.80 4.05,-79.20 4.05,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b3" type="priority" x="6.75" y="-76.00" incLanes="r5c4.w_0 r5c3.e_0" intLanes=":r5b3_0_0 :r5b3_1_0" shape="6.75,-72.80 6.75,-79.20 6.75,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b4" type="priority" x="9.45" y="-76.00" incLanes="r5c5.w_0 r5c4.e_0" intLanes=":r5b4_0_0 :r5b4_1_0" shape="9.45,-72.80 9.45,-79.20 9.45,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b5" type="priority" x="12.15" y="-76.00" incLanes="r5c6.w_0 r5c5.e_0" intLanes=":r5b5_0_0 :r5b5_1_0" shape="12.15,-72.80 12.15,-79.20 12.15,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b6" type="priority" x="14.85" y="-76.00" incLanes="r5c7.w_0 r5c6.e_0" intLanes=":r5b6_0_0 :r5b6_1_0" shape="14.85,-72.80 14.85,-79.20 14.85,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b7" type="priority" x="17.55" y="-76.00" incLanes="r5c8.w_0 r5c7.e_0" intLanes=":r5b7_0_0 :r5b7_1_0" shape="17.55,-72.80 17.55,-79.20 17.55,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b8" type="priority" x="20.25" y="-76.00" incLanes="r5c9.w_0 r5c8.e_0" intLanes=":r5b8_0_0 :r5b8_1_0" shape="20.25,-72.80 20.25,-79.20 20.25,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b9" type="priority" x="22.95" y="-76.00" incLanes="r5c10.w_0 r5c9.e_0" intLanes=":r5b9_0_0 :r5b9_1_0" shape="22.95,-72.80 22.95,-79.20 22.95,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5c1" type="priority" x="-10.65" y="-76.00" incLanes="r5c1.s_0 r5c1.w_0" intLanes=":r5c1_0_0 :r5c1_1_0" shape="-13.85,-72.80 -7.45,-72.80 -7.45,-79.20 -11.01,-78.49 -12.25,-77.60 -13.14,-76.36 -13.67,-74.76" radius="4.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5c20" type="priority" x="61.95" y="-76.00" incLanes="r5c20.s_0 r5c20.w_0 r5c20.e_0" intLanes=":r5c20_0_0 :r5c20_1_0 :r5c20_2_0 :r5c20_3_0 :r5c20_4_0 :r5c20_6_0" shape="58.75,-68.80 65.15,-68.80 65.59,-71.02 66.15,-71.80 66.93,-72.36 67.93,-72.69 69.15,-72.80 69.15,-79.20 54.75,-79.20 54.75,-72.80 56.97,-72.36 57.75,-71.80 58.31,-71.02 58.64,-70.02" radius="4.00">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>

    <junction id=":r2c1_6_0" type="internal" x="-11.61" y="-15.80" incLanes=":r2c1_1_0 r2c1.n_0" intLanes=":r2c1_3_0 :r2c1_4_0 :r2c1_5_0"/>
    <junction id=":r2c20_6_0" type="internal" x="62.91" y="-22.20" incLanes=":r2c20_3_0 r2c20.s_0" intLanes=":r2c20_0_0 :r2c20_1_0 :r2c20_5_0"/>
    <junction id=":r3c1_6_0" type="internal" x="-11.61" y="-34.80" incLanes=":r3c1_1_0 r3c1.n_0" intLanes=":r3c1_3_0 :r3c1_4_0 :r3c1_5_0"/>
    <junction id=":r3c20_6_0" type="internal" x="62.91" y="-41.20" incLanes=":r3c20_3_0 r3c20.s_0" intLanes=":r3c20_0_0 :r3c20_1_0 :r3c20_5_0"/>
    <junction id=":r4c1_6_0" type="internal" x="-11.61" y="-53.80" incLanes=":r4c1_1_0 r4c1.n_0" intLanes=":r4c1_3_0 :r4c1_4_0 :r4c1_5_0"/>
    <junction id=":r4c20_6_0" type="internal" x="62.91" y="-60.20" incLanes=":r4c20_3_0 r4c20.s_0" intLanes=":r4c20_0_0 :r4c20_1_0 :r4c20_5_0"/>
    <junction id=":r5c20_6_0" type="internal" x="58.75" y="-76.96" incLanes=":r5c20_5_0 r5c20.w_0" intLanes=":r5c20_1_0 :r5c20_2_0 :r5c20_3_0"/>

    <connection from="entrance" to="r5c20.w" fromLane="0" toLane="0" via=":gate_0_0" dir="s" state="M"/>
    <connection from="exit" to="leave" fromLane="0" toLane="0" via=":gate_1_0" dir="s" state="M"/>
    <connection from="r1c1-r1c2" to="r1c2.e" fromLane="0" toLane="0" via=":r1b1_1_0" dir="s" state="M"/>
    <connection from="r1c1.n" to="r1c1-r1c2" fromLane="0" toLane="0" via=":r1c1_1_0" dir="r" state="M"/>
    <connection from="r1c1.w" to="r2c1.s" fromLane="0" toLane="0" via=":r1c1_0_0" dir="l" state="M"/>
    <connection from="r1c10.e" to="r1c11.e" fromLane="0" toLane="0" via=":r1b10_1_0" dir="s" state="M"/>
    <connection from="r1c10.w" to="r1c9.w" fromLane="0" toLane="0" via=":r1b9_0_0" dir="s" state="M"/>
    <connection from="r1c11.e" to="r1c12.e" fromLane="0" toLane="0" via=":r1b11_1_0" dir="s" state="M"/>
    <connection from="r1c11.w" to="r1c10.w" fromLane="0" toLane="0" via=":r1b10_0_0" dir="s" state="M"/>
    <connection from="r1c12.e" to="r1c13.e" fromLane="0" toLane="0" via=":r1b12_1_0" dir="s" state="M"/>
    <connection from="r1c12.w" to="r1c11.w" fromLane="0" toLane="0" via=":r1b11_0_0" dir="s" state="M"/>
    <connection from="r1c13.e" to="r1c14.e" fromLane="0" toLane="0" via=":r1b13_1_0" dir="s" state="M"/>
    <connection from="r1c13.w" to="r1c12.w" fromLane="0" toLane="0" via=":r1b12_0_0" dir="s" state="M"/>
    <connection from="r1c14.e" to="r1c15.e" fromLane="0" toLane="0" via=":r1b14_1_0" dir="s" state="M"/>
    <connection from="r1c14.w" to="r1c13.w" fromLane="0" toLane="0" via=":r1b13_0_0" dir="s" state="M"/>
    <connection from="r1c15.e" to="r1c16.e" fromLane="0" toLane="0" via=":r1b15_1_0" dir="s" state="M"/>
    <connection from="r1c15.w" to="r1c14.w" fromLane="0" toLane="0" via=":r1b14_0_0" dir="s" state="M"/>
    <connection from="r1c16.e" to="r1c17.e" fromLane="0" toLane="0" via=":r1b16_1_0" dir="s" state="M"/>
    <connection from="r1c16.w" to="r1c15.w" fromLane="0" toLane="0" via=":r1b15_0_0" dir="s" state="M"/>
    <connection from="r1c17.e" to="r1c18.e" fromLane="0" toLane="0" via=":r1b17_1_0" dir="s" state="M"/>
    <connection from="r1c17.w" to="r1c16.w" fromLane="0" toLane="0" via=":r1b16_0_0" dir="s" state="M"/>
    <connection from="r1c18.e" to="r1c19.e" fromLane="0" toLane="0" via=":r1b18_1_0" dir="s" state="M"/>
    <connection from="r1c18.w" to="r1c17.w" fromLane="0" toLane="0" via=":r1b17_0_0" dir="s" state="M"/>
    <connection from="r1c19.e" to="r1c20.e" fromLane="0" toLane="0" via=":r1b19_1_0" dir="s" state="M"/>
    <connection from="r1c19.w" to="r1c18.w" fromLane="0" toLane="0" via=":r1b18_0_0" dir="s" state="M"/>
    <connection from="r1c2.e" to="r1c3.e" fromLane="0" toLane="0" via=":r1b2_1_0" dir="s" state="M"/>
    <connection from="r1c2.w" to="r1c1.w" fromLane="0" toLane="0" via=":r1b1_0_0" dir="s" state="M"/>
    <connection from="r1c20-r1c19" to="r1c19.w" fromLane="0" toLane="0" via=":r1b19_0_0" dir="s" state="M"/>
    <connection from="r1c20.e" to="r2c20.s" fromLane="0" toLane="0" via=":r1c20_1_0" dir="r" state="M"/>
    <connection from="r1c20.n" to="r1c20-r1c19" fromLane="0" toLane="0" via=":r1c20_0_0" dir="l" state="M"/>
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
    <connection from="r1c8.e" to="r1c9.e" fromLane="0" toLane="0" via=":r1b8_1_0" dir="s" state="M"/>
    <connection from="r1c8.w" to="r1c7.w" fromLane="0" toLane="0" via=":r1b7_0_0" dir="s" state="M"/>
    <connection from="r1c9.e" to="r1c10.e" fromLane="0" toLane="0" via=":r1b9_1_0" dir="s" state="M"/>
    <connection from="r1c9.w" to="r1c8.w" fromLane="0" toLane="0" via=":r1b8_0_0" dir="s" state="M"/>
    <connection from="r2c1-r2c2" to="r2c2.e" fromLane="0" toLane="0" via=":r2b1_1_0" dir="s" state="M"/>
    <connection from="r2c1.n" to="r2c1-r2c2" fromLane="0" toLane="0" via=":r2c1_4_0" dir="r" state="M"/>
    <connection from="r2c1.n" to="r1c1.n" fromLane="0" toLane="0" via=":r2c1_5_0" dir="s" state="M"/>
    <connection from="r2c1.s" to="r3c1.s" fromLane="0" toLane="0" via=":r2c1_0_0" dir="s" state="M"/>
    <connection from="r2c1.s" to="r2c1-r2c2" fromLane="0" toLane="0" via=":r2c1_1_0" dir="l" state="m"/>
    <connection from="r2c1.w" to="r1c1.n" fromLane="0" toLane="0" via=":r2c1_2_0" dir="r" state="m"/>
    <connection from="r2c1.w" to="r3c1.s" fromLane="0" toLane="0" via=":r2c1_3_0" dir="l" state="m"/>
    <connection from="r2c10.e" to="r2c11.e" fromLane="0" toLane="0" via=":r2b10_1_0" dir="s" state="M"/>
    <connection from="r2c10.w" to="r2c9.w" fromLane="0" toLane="0" via=":r2b9_0_0" dir="s" state="M"/>
    <connection from="r2c11.e" to="r2c12.e" fromLane="0" toLane="0" via=":r2b11_1_0" dir="s" state="M"/>
    <connection from="r2c11.w" to="r2c10.w" fromLane="0" toLane="0" via=":r2b10_0_0" dir="s" state="M"/>
    <connection from="r2c12.e" to="r2c13.e" fromLane="0" toLane="0" via=":r2b12_1_0" dir="s" state="M"/>
    <connection from="r2c12.w" to="r2c11.w" fromLane="0" toLane="0" via=":r2b11_0_0" dir="s" state="M"/>
    <connection from="r2c13.e" to="r2c14.e" fromLane="0" toLane="0" via=":r2b13_1_0" dir="s" state="M"/>
    <connection from="r2c13.w" to="r2c12.w" fromLane="0" toLane="0" via=":r2b12_0_0" dir="s" state="M"/>
    <connection from="r2c14.e" to="r2c15.e" fromLane="0" toLane="0" via=":r2b14_1_0" dir="s" state="M"/>
    <connection from="r2c14.w" to="r2c13.w" fromLane="0" toLane="0" via=":r2b13_0_0" dir="s" state="M"/>
    <connection from="r2c15.e" to="r2c16.e" fromLane="0" toLane="0" via=":r2b15_1_0" dir="s" state="M"/>
    <connection from="r2c15.w" to="r2c14.w" fromLane="0" toLane="0" via=":r2b14_0_0" dir="s" state="M"/>
    <connection from="r2c16.e" to="r2c17.e" fromLane="0" toLane="0" via=":r2b16_1_0" dir="s" state="M"/>
    <connection from="r2c16.w" to="r2c15.w" fromLane="0" toLane="0" via=":r2b15_0_0" dir="s" state="M"/>
    <connection from="r2c17.e" to="r2c18.e" fromLane="0" toLane="0" via=":r2b17_1_0" dir="s" state="M"/>
    <connection from="r2c17.w" to="r2c16.w" fromLane="0" toLane="0" via=":r2b16_0_0" dir="s" state="M"/>
    <connection from="r2c18.e" to="r2c19.e" fromLane="0" toLane="0" via=":r2b18_1_0" dir="s" state="M"/>
    <connection from="r2c18.w" to="r2c17.w" fromLane="0" toLane="0" via=":r2b17_0_0" dir="s" state="M"/>
    <connection from="r2c19.e" to="r2c20.e" fromLane="0" toLane="0" via=":r2b19_1_0" dir="s" state="M"/>
    <connection from="r2c19.w" to="r2c18.w" fromLane="0" toLane="0" via=":r2b18_0_0" dir="s" state="M"/>
    <connection from="r2c2.e" to="r2c3.e" fromLane="0" toLane="0" via=":r2b2_1_0" dir="s" state="M"/>
    <connection from="r2c2.w" to="r2c1.w" fromLane="0" toLane="0" via=":r2b1_0_0" dir="s" state="M"/>
    <connection from="r2c20-r2c19" to="r2c19.w" fromLane="0" toLane="0" via=":r2b19_0_0" dir="s" state="M"/>
    <connection from="r2c20.e" to="r3c20.s" fromLane="0" toLane="0" via=":r2c20_4_0" dir="r" state="m"/>
    <connection from="r2c20.e" to="r1c20.n" fromLane="0" toLane="0" via=":r2c20_5_0" dir="l" state="m"/>
    <connection from="r2c20.n" to="r1c20.n" fromLane="0" toLane="0" via=":r2c20_2_0" dir="s" state="M"/>
    <connection from="r2c20.n" to="r2c20-r2c19" fromLane="0" toLane="0" via=":r2c20_3_0" dir="l" state="m"/>
    <connection from="r2c20.s" to="r2c20-r2c19" fromLane="0" toLane="0" via=":r2c20_0_0" dir="r" state="M"/>
    <connection from="r2c20.s" to="r3c20.s" fromLane="0" toLane="0" via=":r2c20_1_0" dir="s" state="M"/>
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
    <connection from="r2c8.e" to="r2c9.e" fromLane="0" toLane="0" via=":r2b8_1_0" dir="s" state="M"/>
    <connection from="r2c8.w" to="r2c7.w" fromLane="0" toLane="0" via=":r2b7_0_0" dir="s" state="M"/>
    <connection from="r2c9.e" to="r2c10.e" fromLane="0" toLane="0" via=":r2b9_1_0" dir="s" state="M"/>
    <connection from="r2c9.w" to="r2c8.w" fromLane="0" toLane="0" via=":r2b8_0_0" dir="s" state="M"/>
    <connection from="r3c1-r3c2" to="r3c2.e" fromLane="0" toLane="0" via=":r3b1_1_0" dir="s" state="M"/>
    <connection from="r3c1.n" to="r3c1-r3c2" fromLane="0" toLane="0" via=":r3c1_4_0" dir="r" state="M"/>
    <connection from="r3c1.n" to="r2c1.n" fromLane="0" toLane="0" via=":r3c1_5_0" dir="s" state="M"/>
    <connection from="r3c1.s" to="r4c1.s" fromLane="0" toLane="0" via=":r3c1_0_0" dir="s" state="M"/>
    <connection from="r3c1.s" to="r3c1-r3c2" fromLane="0" toLane="0" via=":r3c1_1_0" dir="l" state="m"/>
    <connection from="r3c1.w" to="r2c1.n" fromLane="0" toLane="0" via=":r3c1_2_0" dir="r" state="m"/>
    <connection from="r3c1.w" to="r4c1.s" fromLane="0" toLane="0" via=":r3c1_3_0" dir="l" state="m"/>
    <connection from="r3c10.e" to="r3c11.e" fromLane="0" toLane="0" via=":r3b10_1_0" dir="s" state="M"/>
    <connection from="r3c10.w" to="r3c9.w" fromLane="0" toLane="0" via=":r3b9_0_0" dir="s" state="M"/>
    <connection from="r3c11.e" to="r3c12.e" fromLane="0" toLane="0" via=":r3b11_1_0" dir="s" state="M"/>
    <connection from="r3c11.w" to="r3c10.w" fromLane="0" toLane="0" via=":r3b10_0_0" dir="s" state="M"/>
    <connection from="r3c12.e" to="r3c13.e" fromLane="0" toLane="0" via=":r3b12_1_0" dir="s" state="M"/>
    <connection from="r3c12.w" to="r3c11.w" fromLane="0" toLane="0" via=":r3b11_0_0" dir="s" state="M"/>
    <connection from="r3c13.e" to="r3c14.e" fromLane="0" toLane="0" via=":r3b13_1_0" dir="s" state="M"/>
    <connection from="r3c13.w" to="r3c12.w" fromLane="0" toLane="0" via=":r3b12_0_0" dir="s" state="M"/>
    <connection from="r3c14.e" to="r3c15.e" fromLane="0" toLane="0" via=":r3b14_1_0" dir="s" state="M"/>
    <connection from="r3c14.w" to="r3c13.w" fromLane="0" toLane="0" via=":r3b13_0_0" dir="s" state="M"/>
    <connection from="r3c15.e" to="r3c16.e" fromLane="0" toLane="0" via=":r3b15_1_0" dir="s" state="M"/>
    <connection from="r3c15.w" to="r3c14.w" fromLane="0" toLane="0" via=":r3b14_0_0" dir="s" state="M"/>
    <connection from="r3c16.e" to="r3c17.e" fromLane="0" toLane="0" via=":r3b16_1_0" dir="s" state="M"/>
    <connection from="r3c16.w" to="r3c15.w" fromLane="0" toLane="0" via=":r3b15_0_0" dir="s" state="M"/>
    <connection from="r3c17.e" to="r3c18.e" fromLane="0" toLane="0" via=":r3b17_1_0" dir="s" state="M"/>
    <connection from="r3c17.w" to="r3c16.w" fromLane="0" toLane="0" via=":r3b16_0_0" dir="s" state="M"/>
    <connection from="r3c18.e" to="r3c19.e" fromLane="0" toLane="0" via=":r3b18_1_0" dir="s" state="M"/>
    <connection from="r3c18.w" to="r3c17.w" fromLane="0" toLane="0" via=":r3b17_0_0" dir="s" state="M"/>
    <connection from="r3c19.e" to="r3c20.e" fromLane="0" toLane="0" via=":r3b19_1_0" dir="s" state="M"/>
    <connection from="r3c19.w" to="r3c18.w" fromLane="0" toLane="0" via=":r3b18_0_0" dir="s" state="M"/>
    <connection from="r3c2.e" to="r3c3.e" fromLane="0" toLane="0" via=":r3b2_1_0" dir="s" state="M"/>
    <connection from="r3c2.w" to="r3c1.w" fromLane="0" toLane="0" via=":r3b1_0_0" dir="s" state="M"/>
    <connection from="r3c20-r3c19" to="r3c19.w" fromLane="0" toLane="0" via=":r3b19_0_0" dir="s" state="M"/>
    <connection from="r3c20.e" to="r4c20.s" fromLane="0" toLane="0" via=":r3c20_4_0" dir="r" state="m"/>
    <connection from="r3c20.e" to="r2c20.n" fromLane="0" toLane="0" via=":r3c20_5_0" dir="l" state="m"/>
    <connection from="r3c20.n" to="r2c20.n" fromLane="0" toLane="0" via=":r3c20_2_0" dir="s" state="M"/>
    <connection from="r3c20.n" to="r3c20-r3c19" fromLane="0" toLane="0" via=":r3c20_3_0" dir="l" state="m"/>
    <connection from="r3c20.s" to="r3c20-r3c19" fromLane="0" toLane="0" via=":r3c20_0_0" dir="r" state="M"/>
    <connection from="r3c20.s" to="r4c20.s" fromLane="0" toLane="0" via=":r3c20_1_0" dir="s" state="M"/>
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
    <connection from="r3c8.e" to="r3c9.e" fromLane="0" toLane="0" via=":r3b8_1_0" dir="s" state="M"/>
    <connection from="r3c8.w" to="r3c7.w" fromLane="0" toLane="0" via=":r3b7_0_0" dir="s" state="M"/>
    <connection from="r3c9.e" to="r3c10.e" fromLane="0" toLane="0" via=":r3b9_1_0" dir="s" state="M"/>
    <connection from="r3c9.w" to="r3c8.w" fromLane="0" toLane="0" via=":r3b8_0_0" dir="s" state="M"/>
    <connection from="r4c1-r4c2" to="r4c2.e" fromLane="0" toLane="0" via=":r4b1_1_0" dir="s" state="M"/>
    <connection from="r4c1.n" to="r4c1-r4c2" fromLane="0" toLane="0" via=":r4c1_4_0" dir="r" state="M"/>
    <connection from="r4c1.n" to="r3c1.n" fromLane="0" toLane="0" via=":r4c1_5_0" dir="s" state="M"/>
    <connection from="r4c1.s" to="r5c1.s" fromLane="0" toLane="0" via=":r4c1_0_0" dir="s" state="M"/>
    <connection from="r4c1.s" to="r4c1-r4c2" fromLane="0" toLane="0" via=":r4c1_1_0" dir="l" state="m"/>
    <connection from="r4c1.w" to="r3c1.n" fromLane="0" toLane="0" via=":r4c1_2_0" dir="r" state="m"/>
    <connection from="r4c1.w" to="r5c1.s" fromLane="0" toLane="0" via=":r4c1_3_0" dir="l" state="m"/>
    <connection from="r4c10.e" to="r4c11.e" fromLane="0" toLane="0" via=":r4b10_1_0" dir="s" state="M"/>
    <connection from="r4c10.w" to="r4c9.w" fromLane="0" toLane="0" via=":r4b9_0_0" dir="s" state="M"/>
    <connection from="r4c11.e" to="r4c12.e" fromLane="0" toLane="0" via=":r4b11_1_0" dir="s" state="M"/>
    <connection from="r4c11.w" to="r4c10.w" fromLane="0" toLane="0" via=":r4b10_0_0" dir="s" state="M"/>
    <connection from="r4c12.e" to="r4c13.e" fromLane="0" toLane="0" via=":r4b12_1_0" dir="s" state="M"/>
    <connection from="r4c12.w" to="r4c11.w" fromLane="0" toLane="0" via=":r4b11_0_0" dir="s" state="M"/>
    <connection from="r4c13.e" to="r4c14.e" fromLane="0" toLane="0" via=":r4b13_1_0" dir="s" state="M"/>
    <connection from="r4c13.w" to="r4c12.w" fromLane="0" toLane="0" via=":r4b12_0_0" dir="s" state="M"/>
    <connection from="r4c14.e" to="r4c15.e" fromLane="0" toLane="0" via=":r4b14_1_0" dir="s" state="M"/>
    <connection from="r4c14.w" to="r4c13.w" fromLane="0" toLane="0" via=":r4b13_0_0" dir="s" state="M"/>
    <connection from="r4c15.e" to="r4c16.e" fromLane="0" toLane="0" via=":r4b15_1_0" dir="s" state="M"/>
    <connection from="r4c15.w" to="r4c14.w" fromLane="0" toLane="0" via=":r4b14_0_0" dir="s" state="M"/>
    <connection from="r4c16.e" to="r4c17.e" fromLane="0" toLane="0" via=":r4b16_1_0" dir="s" state="M"/>
    <connection from="r4c16.w" to="r4c15.w" fromLane="0" toLane="0" via=":r4b15_0_0" dir="s" state="M"/>
    <connection from="r4c17.e" to="r4c18.e" fromLane="0" toLane="0" via=":r4b17_1_0" dir="s" state="M"/>
    <connection from="r4c17.w" to="r4c16.w" fromLane="0" toLane="0" via=":r4b16_0_0" dir="s" state="M"/>
    <connection from="r4c18.e" to="r4c19.e" fromLane="0" toLane="0" via=":r4b18_1_0" dir="s" state="M"/>
    <connection from="r4c18.w" to="r4c17.w" fromLane="0" toLane="0" via=":r4b17_0_0" dir="s" state="M"/>
    <connection from="r4c19.e" to="r4c20.e" fromLane="0" toLane="0" via=":r4b19_1_0" dir="s" state="M"/>
    <connection from="r4c19.w" to="r4c18.w" fromLane="0" toLane="0" via=":r4b18_0_0" dir="s" state="M"/>
    <connection from="r4c2.e" to="r4c3.e" fromLane="0" toLane="0" via=":r4b2_1_0" dir="s" state="M"/>
    <connection from="r4c2.w" to="r4c1.w" fromLane="0" toLane="0" via=":r4b1_0_0" dir="s" state="M"/>
    <connection from="r4c20-r4c19" to="r4c19.w" fromLane="0" toLane="0" via=":r4b19_0_0" dir="s" state="M"/>
    <connection from="r4c20.e" to="r5c20.s" fromLane="0" toLane="0" via=":r4c20_4_0" dir="r" state="m"/>
    <connection from="r4c20.e" to="r3c20.n" fromLane="0" toLane="0" via=":r4c20_5_0" dir="l" state="m"/>
    <connection from="r4c20.n" to="r3c20.n" fromLane="0" toLane="0" via=":r4c20_2_0" dir="s" state="M"/>
    <connection from="r4c20.n" to="r4c20-r4c19" fromLane="0" toLane="0" via=":r4c20_3_0" dir="l" state="m"/>
    <connection from="r4c20.s" to="r4c20-r4c19" fromLane="0" toLane="0" via=":r4c20_0_0" dir="r" state="M"/>
    <connection from="r4c20.s" to="r5c20.s" fromLane="0" toLane="0" via=":r4c20_1_0" dir="s" state="M"/>
    <connection from="r4c3.e" to="r4c4.e" fromLane="0" toLane="0" via=":r4b3_1_0" dir="s" state="M"/>
    <connection from="r4c3.w" to="r4c2.w" fromLane="0" toLane="0" via=":r4b2_0_0" dir="s" state="M"/>
    <connection from="r4c4.e" to="r4c5.e" fromLane="0" toLane="0" via=":r4b4_1_0" dir="s" state="M"/>
    <connection from="r4c4.w" to="r4c3.w" fromLane="0" toLane="0" via=":r4b3_0_0" dir="s" state="M"/>
    <connection from="r4c5.e" to="r4c6.e" fromLane="0" toLane="0" via=":r4b5_1_0" dir="s" state="M"/>
    <connection from="r4c5.w" to="r4c4.w" fromLane="0" toLane="0" via=":r4b4_0_0" dir="s" state="M"/>
    <connection from="r4c6.e" to="r4c7.e" fromLane="0" toLane="0" via=":r4b6_1_0" dir="s" state="M"/>
    <connection from="r4c6.w" to="r4c5.w" fromLane="0" toLane="0" via=":r4b5_0_0" dir="s" state="M"/>
    <connection from="r4c7.e" to="r4c8.e" fromLane="0" toLane="0" via=":r4b7_1_0" dir="s" state="M"/>
    <connection from="r4c7.w" to="r4c6.w" fromLane="0" toLane="0" via=":r4b6_0_0" dir="s" state="M"/>
    <connection from="r4c8.e" to="r4c9.e" fromLane="0" toLane="0" via=":r4b8_1_0" dir="s" state="M"/>
    <connection from="r4c8.w" to="r4c7.w" fromLane="0" toLane="0" via=":r4b7_0_0" dir="s" state="M"/>
    <connection from="r4c9.e" to="r4c10.e" fromLane="0" toLane="0" via=":r4b9_1_0" dir="s" state="M"/>
    <connection from="r4c9.w" to="r4c8.w" fromLane="0" toLane="0" via=":r4b8_0_0" dir="s" state="M"/>
    <connection from="r5c1-r5c2" to="r5c2.e" fromLane="0" toLane="0" via=":r5b1_1_0" dir="s" state="M"/>
    <connection from="r5c1.s" to="r5c1-r5c2" fromLane="0" toLane="0" via=":r5c1_0_0" dir="l" state="M"/>
    <connection from="r5c1.w" to="r4c1.n" fromLane="0" toLane="0" via=":r5c1_1_0" dir="r" state="M"/>
    <connection from="r5c10.e" to="r5c11.e" fromLane="0" toLane="0" via=":r5b10_1_0" dir="s" state="M"/>
    <connection from="r5c10.w" to="r5c9.w" fromLane="0" toLane="0" via=":r5b9_0_0" dir="s" state="M"/>
    <connection from="r5c11.e" to="r5c12.e" fromLane="0" toLane="0" via=":r5b11_1_0" dir="s" state="M"/>
    <connection from="r5c11.w" to="r5c10.w" fromLane="0" toLane="0" via=":r5b10_0_0" dir="s" state="M"/>
    <connection from="r5c12.e" to="r5c13.e" fromLane="0" toLane="0" via=":r5b12_1_0" dir="s" state="M"/>
    <connection from="r5c12.w" to="r5c11.w" fromLane="0" toLane="0" via=":r5b11_0_0" dir="s" state="M"/>
    <connection from="r5c13.e" to="r5c14.e" fromLane="0" toLane="0" via=":r5b13_1_0" dir="s" state="M"/>
    <connection from="r5c13.w" to="r5c12.w" fromLane="0" toLane="0" via=":r5b12_0_0" dir="s" state="M"/>
    <connection from="r5c14.e" to="r5c15.e" fromLane="0" toLane="0" via=":r5b14_1_0" dir="s" state="M"/>
    <connection from="r5c14.w" to="r5c13.w" fromLane="0" toLane="0" via=":r5b13_0_0" dir="s" state="M"/>
    <connection from="r5c15.e" to="r5c16.e" fromLane="0" toLane="0" via=":r5b15_1_0" dir="s" state="M"/>
    <connection from="r5c15.w" to="r5c14.w" fromLane="0" toLane="0" via=":r5b14_0_0" dir="s" state="M"/>
    <connection from="r5c16.e" to="r5c17.e" fromLane="0" toLane="0" via=":r5b16_1_0" dir="s" state="M"/>
    <connection from="r5c16.w" to="r5c15.w" fromLane="0" toLane="0" via=":r5b15_0_0" dir="s" state="M"/>
    <connection from="r5c17.e" to="r5c18.e" fromLane="0" toLane="0" via=":r5b17_1_0" dir="s" state="M"/>
    <connection from="r5c17.w" to="r5c16.w" fromLane="0" toLane="0" via=":r5b16_0_0" dir="s" state="M"/>
    <connection from="r5c18.e" to="r5c19.e" fromLane="0" toLane="0" via=":r5b18_1_0" dir="s" state="M"/>
    <connection from="r5c18.w" to="r5c17.w" fromLane="0" toLane="0" via=":r5b17_0_0" dir="s" state="M"/>
    <connection from="r5c19.e" to="r5c20.e" fromLane="0" toLane="0" via=":r5b19_1_0" dir="s" state="M"/>
    <connection from="r5c19.w" to="r5c18.w" fromLane="0" toLane="0" via=":r5b18_0_0" dir="s" state="M"/>
    <connection from="r5c2.e" to="r5c3.e" fromLane="0" toLane="0" via=":r5b2_1_0" dir="s" state="M"/>
    <connection from="r5c2.w" to="r5c1.w" fromLane="0" toLane="0" via=":r5b1_0_0" dir="s" state="M"/>
    <connection from="r5c20-r5c19" to="r5c19.w" fromLane="0" toLane="0" via=":r5b19_0_0" dir="s" state="M"/>
    <connection from="r5c20.e" to="exit" fromLane="0" toLane="0" via=":r5c20_4_0" dir="s" state="M"/>
    <connection from="r5c20.e" to="r4c20.n" fromLane="0" toLane="0" via=":r5c20_5_0" dir="l" state="m"/>
    <connection from="r5c20.s" to="r5c20-r5c19" fromLane="0" toLane="0" via=":r5c20_0_0" dir="r" state="m"/>
    <connection from="r5c20.s" to="exit" fromLane="0" toLane="0" via=":r5c20_1_0" dir="l" state="m"/>
    <connection from="r5c20.w" to="r4c20.n" fromLane="0" toLane="0" via=":r5c20_2_0" dir="r" state="M"/>
    <connection from="r5c20.w" to="r5c20-r5c19" fromLane="0" toLane="0" via=":r5c20_3_0" dir="s" state="M"/>
    <connection from="r5c3.e" to="r5c4.e" fromLane="0" toLane="0" via=":r5b3_1_0" dir="s" state="M"/>
    <connection from="r5c3.w" to="r5c2.w" fromLane="0" toLane="0" via=":r5b2_0_0" dir="s" state="M"/>
    <connection from="r5c4.e" to="r5c5.e" fromLane="0" toLane="0" via=":r5b4_1_0" dir="s" state="M"/>
    <connection from="r5c4.w" to="r5c3.w" fromLane="0" toLane="0" via=":r5b3_0_0" dir="s" state="M"/>
    <connection from="r5c5.e" to="r5c6.e" fromLane="0" toLane="0" via=":r5b5_1_0" dir="s" state="M"/>
    <connection from="r5c5.w" to="r5c4.w" fromLane="0" toLane="0" via=":r5b4_0_0" dir="s" state="M"/>
    <connection from="r5c6.e" to="r5c7.e" fromLane="0" toLane="0" via=":r5b6_1_0" dir="s" state="M"/>
    <connection from="r5c6.w" to="r5c5.w" fromLane="0" toLane="0" via=":r5b5_0_0" dir="s" state="M"/>
    <connection from="r5c7.e" to="r5c8.e" fromLane="0" toLane="0" via=":r5b7_1_0" dir="s" state="M"/>
    <connection from="r5c7.w" to="r5c6.w" fromLane="0" toLane="0" via=":r5b6_0_0" dir="s" state="M"/>
    <connection from="r5c8.e" to="r5c9.e" fromLane="0" toLane="0" via=":r5b8_1_0" dir="s" state="M"/>
    <connection from="r5c8.w" to="r5c7.w" fromLane="0" toLane="0" via=":r5b7_0_0" dir="s" state="M"/>
    <connection from="r5c9.e" to="r5c10.e" fromLane="0" toLane="0" via=":r5b9_1_0" dir="s" state="M"/>
    <connection from="r5c9.w" to="r5c8.w" fromLane="0" toLane="0" via=":r5b8_0_0" dir="s" state="M"/>

    <connection from=":gate_0" to="r5c20.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":gate_1" to="leave" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b1_0" to="r1c1.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b1_1" to="r1c2.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b10_0" to="r1c10.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b10_1" to="r1c11.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b11_0" to="r1c11.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b11_1" to="r1c12.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b12_0" to="r1c12.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b12_1" to="r1c13.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b13_0" to="r1c13.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b13_1" to="r1c14.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b14_0" to="r1c14.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b14_1" to="r1c15.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b15_0" to="r1c15.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b15_1" to="r1c16.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b16_0" to="r1c16.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b16_1" to="r1c17.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b17_0" to="r1c17.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b17_1" to="r1c18.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b18_0" to="r1c18.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b18_1" to="r1c19.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b19_0" to="r1c19.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b19_1" to="r1c20.e" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":r1b8_0" to="r1c8.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b8_1" to="r1c9.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b9_0" to="r1c9.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b9_1" to="r1c10.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1c1_0" to="r2c1.s" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r1c1_1" to="r1c1-r1c2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r1c20_0" to="r1c20-r1c19" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r1c20_1" to="r2c20.s" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r2b1_0" to="r2c1.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b1_1" to="r2c2.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b10_0" to="r2c10.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b10_1" to="r2c11.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b11_0" to="r2c11.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b11_1" to="r2c12.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b12_0" to="r2c12.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b12_1" to="r2c13.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b13_0" to="r2c13.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b13_1" to="r2c14.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b14_0" to="r2c14.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b14_1" to="r2c15.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b15_0" to="r2c15.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b15_1" to="r2c16.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b16_0" to="r2c16.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b16_1" to="r2c17.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b17_0" to="r2c17.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b17_1" to="r2c18.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b18_0" to="r2c18.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b18_1" to="r2c19.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b19_0" to="r2c19.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b19_1" to="r2c20.e" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":r2b8_0" to="r2c8.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b8_1" to="r2c9.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b9_0" to="r2c9.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b9_1" to="r2c10.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2c1_0" to="r3c1.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2c1_1" to="r2c1-r2c2" fromLane="0" toLane="0" via=":r2c1_6_0" dir="l" state="m"/>
    <connection from=":r2c1_6" to="r2c1-r2c2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r2c1_2" to="r1c1.n" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r2c1_3" to="r3c1.s" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r2c1_4" to="r2c1-r2c2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r2c1_5" to="r1c1.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2c20_0" to="r2c20-r2c19" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r2c20_1" to="r3c20.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2c20_2" to="r1c20.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2c20_3" to="r2c20-r2c19" fromLane="0" toLane="0" via=":r2c20_6_0" dir="l" state="m"/>
    <connection from=":r2c20_6" to="r2c20-r2c19" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r2c20_4" to="r3c20.s" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r2c20_5" to="r1c20.n" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r3b1_0" to="r3c1.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b1_1" to="r3c2.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b10_0" to="r3c10.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b10_1" to="r3c11.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b11_0" to="r3c11.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b11_1" to="r3c12.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b12_0" to="r3c12.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b12_1" to="r3c13.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b13_0" to="r3c13.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b13_1" to="r3c14.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b14_0" to="r3c14.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b14_1" to="r3c15.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b15_0" to="r3c15.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b15_1" to="r3c16.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b16_0" to="r3c16.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b16_1" to="r3c17.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b17_0" to="r3c17.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b17_1" to="r3c18.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b18_0" to="r3c18.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b18_1" to="r3c19.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b19_0" to="r3c19.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b19_1" to="r3c20.e" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":r3b8_0" to="r3c8.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b8_1" to="r3c9.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b9_0" to="r3c9.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b9_1" to="r3c10.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3c1_0" to="r4c1.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3c1_1" to="r3c1-r3c2" fromLane="0" toLane="0" via=":r3c1_6_0" dir="l" state="m"/>
    <connection from=":r3c1_6" to="r3c1-r3c2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r3c1_2" to="r2c1.n" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r3c1_3" to="r4c1.s" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r3c1_4" to="r3c1-r3c2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r3c1_5" to="r2c1.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3c20_0" to="r3c20-r3c19" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r3c20_1" to="r4c20.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3c20_2" to="r2c20.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3c20_3" to="r3c20-r3c19" fromLane="0" toLane="0" via=":r3c20_6_0" dir="l" state="m"/>
    <connection from=":r3c20_6" to="r3c20-r3c19" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r3c20_4" to="r4c20.s" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r3c20_5" to="r2c20.n" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r4b1_0" to="r4c1.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b1_1" to="r4c2.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b10_0" to="r4c10.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b10_1" to="r4c11.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b11_0" to="r4c11.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b11_1" to="r4c12.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b12_0" to="r4c12.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b12_1" to="r4c13.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b13_0" to="r4c13.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b13_1" to="r4c14.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b14_0" to="r4c14.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b14_1" to="r4c15.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b15_0" to="r4c15.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b15_1" to="r4c16.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b16_0" to="r4c16.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b16_1" to="r4c17.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b17_0" to="r4c17.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b17_1" to="r4c18.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b18_0" to="r4c18.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b18_1" to="r4c19.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b19_0" to="r4c19.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b19_1" to="r4c20.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b2_0" to="r4c2.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b2_1" to="r4c3.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b3_0" to="r4c3.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b3_1" to="r4c4.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b4_0" to="r4c4.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b4_1" to="r4c5.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b5_0" to="r4c5.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b5_1" to="r4c6.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b6_0" to="r4c6.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b6_1" to="r4c7.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b7_0" to="r4c7.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b7_1" to="r4c8.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b8_0" to="r4c8.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b8_1" to="r4c9.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b9_0" to="r4c9.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b9_1" to="r4c10.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4c1_0" to="r5c1.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4c1_1" to="r4c1-r4c2" fromLane="0" toLane="0" via=":r4c1_6_0" dir="l" state="m"/>
    <connection from=":r4c1_6" to="r4c1-r4c2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r4c1_2" to="r3c1.n" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r4c1_3" to="r5c1.s" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r4c1_4" to="r4c1-r4c2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r4c1_5" to="r3c1.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4c20_0" to="r4c20-r4c19" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r4c20_1" to="r5c20.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4c20_2" to="r3c20.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4c20_3" to="r4c20-r4c19" fromLane="0" toLane="0" via=":r4c20_6_0" dir="l" state="m"/>
    <connection from=":r4c20_6" to="r4c20-r4c19" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r4c20_4" to="r5c20.s" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r4c20_5" to="r3c20.n" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r5b1_0" to="r5c1.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b1_1" to="r5c2.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b10_0" to="r5c10.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b10_1" to="r5c11.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b11_0" to="r5c11.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b11_1" to="r5c12.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b12_0" to="r5c12.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b12_1" to="r5c13.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b13_0" to="r5c13.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b13_1" to="r5c14.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b14_0" to="r5c14.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b14_1" to="r5c15.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b15_0" to="r5c15.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b15_1" to="r5c16.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b16_0" to="r5c16.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b16_1" to="r5c17.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b17_0" to="r5c17.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b17_1" to="r5c18.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b18_0" to="r5c18.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b18_1" to="r5c19.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b19_0" to="r5c19.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b19_1" to="r5c20.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b2_0" to="r5c2.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b2_1" to="r5c3.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b3_0" to="r5c3.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b3_1" to="r5c4.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b4_0" to="r5c4.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b4_1" to="r5c5.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b5_0" to="r5c5.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b5_1" to="r5c6.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b6_0" to="r5c6.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b6_1" to="r5c7.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b7_0" to="r5c7.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b7_1" to="r5c8.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b8_0" to="r5c8.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b8_1" to="r5c9.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b9_0" to="r5c9.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b9_1" to="r5c10.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5c1_0" to="r5c1-r5c2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r5c1_1" to="r4c1.n" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r5c20_0" to="r5c20-r5c19" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r5c20_1" to="exit" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r5c20_2" to="r4c20.n" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r5c20_3" to="r5c20-r5c19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5c20_4" to="exit" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5c20_5" to="r4c20.n" fromLane="0" toLane="0" via=":r5c20_6_0" dir="l" state="m"/>
    <connection from=":r5c20_6" to="r4c20.n" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
