<?xml version="1.0" encoding="UTF-8"?>

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-10.75,-95.00,107.75,0.00" origBoundary="-10.75,-95.00,107.75,-0.00" projParameter="!"/>

    <edge id=":gate_0" function="internal">
        <lane id=":gate_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="87.75,-93.40 87.75,-93.40"/>
    </edge>
    <edge id=":gate_1" function="internal">
        <lane id=":gate_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="87.75,-96.60 87.75,-96.60"/>
    </edge>
    <edge id=":r1b1_0" function="internal">
        <lane id=":r1b1_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.25,1.60 1.25,1.60"/>
    </edge>
    <edge id=":r1b1_1" function="internal">
        <lane id=":r1b1_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.25,-1.60 1.25,-1.60"/>
    </edge>
    <edge id=":r1b10_0" function="internal">
        <lane id=":r1b10_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="23.75,1.60 23.75,1.60"/>
    </edge>
    <edge id=":r1b10_1" function="internal">
        <lane id=":r1b10_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="23.75,-1.60 23.75,-1.60"/>
    </edge>
    <edge id=":r1b11_0" function="internal">
        <lane id=":r1b11_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="26.25,1.60 26.25,1.60"/>
    </edge>
    <edge id=":r1b11_1" function="internal">
        <lane id=":r1b11_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="26.25,-1.60 26.25,-1.60"/>
    </edge>
    <edge id=":r1b12_0" function="internal">
        <lane id=":r1b12_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="28.75,1.60 28.75,1.60"/>
    </edge>
    <edge id=":r1b12_1" function="internal">
        <lane id=":r1b12_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="28.75,-1.60 28.75,-1.60"/>
    </edge>
    <edge id=":r1b13_0" function="internal">
        <lane id=":r1b13_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="31.25,1.60 31.25,1.60"/>
    </edge>
    <edge id=":r1b13_1" function="internal">
        <lane id=":r1b13_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="31.25,-1.60 31.25,-1.60"/>
    </edge>
    <edge id=":r1b14_0" function="internal">
        <lane id=":r1b14_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="33.75,1.60 33.75,1.60"/>
    </edge>
    <edge id=":r1b14_1" function="internal">
        <lane id=":r1b14_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="33.75,-1.60 33.75,-1.60"/>
    </edge>
    <edge id=":r1b15_0" function="internal">
        <lane id=":r1b15_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="36.25,1.60 36.25,1.60"/>
    </edge>
    <edge id=":r1b15_1" function="internal">
        <lane id=":r1b15_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="36.25,-1.60 36.25,-1.60"/>
    </edge>
    <edge id=":r1b16_0" function="internal">
        <lane id=":r1b16_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="38.75,1.60 38.75,1.60"/>
    </edge>
    <edge id=":r1b16_1" function="internal">
        <lane id=":r1b16_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="38.75,-1.60 38.75,-1.60"/>
    </edge>
    <edge id=":r1b17_0" function="internal">
        <lane id=":r1b17_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="41.25,1.60 41.25,1.60"/>
    </edge>
    <edge id=":r1b17_1" function="internal">
        <lane id=":r1b17_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="41.25,-1.60 41.25,-1.60"/>
    </edge>
    <edge id=":r1b18_0" function="internal">
        <lane id=":r1b18_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="43.75,1.60 43.75,1.60"/>
    </edge>
    <edge id=":r1b18_1" function="internal">
        <lane id=":r1b18_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="43.75,-1.60 43.75,-1.60"/>
    </edge>
    <edge id=":r1b19_0" function="internal">
        <lane id=":r1b19_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="46.25,1.60 46.25,1.60"/>
    </edge>
    <edge id=":r1b19_1" function="internal">
        <lane id=":r1b19_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="46.25,-1.60 46.25,-1.60"/>
    </edge>
    <edge id=":r1b2_0" function="internal">
        <lane id=":r1b2_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="3.75,1.60 3.75,1.60"/>
    </edge>
    <edge id=":r1b2_1" function="internal">
        <lane id=":r1b2_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="3.75,-1.60 3.75,-1.60"/>
    </edge>
    <edge id=":r1b20_0" function="internal">
        <lane id=":r1b20_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="48.75,1.60 48.75,1.60"/>
    </edge>
    <edge id=":r1b20_1" function="internal">
        <lane id=":r1b20_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="48.75,-1.60 48.75,-1.60"/>
    </edge>
    <edge id=":r1b21_0" function="internal">
        <lane id=":r1b21_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="51.25,1.60 51.25,1.60"/>
    </edge>
    <edge id=":r1b21_1" function="internal">
        <lane id=":r1b21_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="51.25,-1.60 51.25,-1.60"/>
    </edge>
    <edge id=":r1b22_0" function="internal">
        <lane id=":r1b22_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="53.75,1.60 53.75,1.60"/>
    </edge>
    <edge id=":r1b22_1" function="internal">
        <lane id=":r1b22_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="53.75,-1.60 53.75,-1.60"/>
    </edge>
    <edge id=":r1b23_0" function="internal">
        <lane id=":r1b23_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="56.25,1.60 56.25,1.60"/>
    </edge>
    <edge id=":r1b23_1" function="internal">
        <lane id=":r1b23_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="56.25,-1.60 56.25,-1.60"/>
    </edge>
    <edge id=":r1b24_0" function="internal">
        <lane id=":r1b24_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="58.75,1.60 58.75,1.60"/>
    </edge>
    <edge id=":r1b24_1" function="internal">
        <lane id=":r1b24_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="58.75,-1.60 58.75,-1.60"/>
    </edge>
    <edge id=":r1b25_0" function="internal">
        <lane id=":r1b25_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="61.25,1.60 61.25,1.60"/>
    </edge>
    <edge id=":r1b25_1" function="internal">
        <lane id=":r1b25_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="61.25,-1.60 61.25,-1.60"/>
    </edge>
    <edge id=":r1b26_0" function="internal">
        <lane id=":r1b26_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="63.75,1.60 63.75,1.60"/>
    </edge>
    <edge id=":r1b26_1" function="internal">
        <lane id=":r1b26_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="63.75,-1.60 63.75,-1.60"/>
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
    <edge id=":r1b8_0" function="internal">
        <lane id=":r1b8_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="18.75,1.60 18.75,1.60"/>
    </edge>
    <edge id=":r1b8_1" function="internal">
        <lane id=":r1b8_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="18.75,-1.60 18.75,-1.60"/>
    </edge>
    <edge id=":r1b9_0" function="internal">
        <lane id=":r1b9_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="21.25,1.60 21.25,1.60"/>
    </edge>
    <edge id=":r1b9_1" function="internal">
        <lane id=":r1b9_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="21.25,-1.60 21.25,-1.60"/>
    </edge>
    <edge id=":r1c1_0" function="internal">
        <lane id=":r1c1_0_0" index="0" speed="6.08" length="7.74" width="3.20" shape="-7.55,1.60 -9.65,1.30 -11.15,0.40 -12.05,-1.10 -12.35,-3.20"/>
    </edge>
    <edge id=":r1c1_1" function="internal">
        <lane id=":r1c1_1_0" index="0" speed="3.90" length="2.58" width="3.20" shape="-9.15,-3.20 -9.05,-2.50 -8.75,-2.00 -8.25,-1.70 -7.55,-1.60"/>
    </edge>
    <edge id=":r1c27_0" function="internal">
        <lane id=":r1c27_0_0" index="0" speed="6.08" length="7.74" width="3.20" shape="77.35,-3.20 77.05,-1.10 76.15,0.40 74.65,1.30 72.55,1.60"/>
    </edge>
    <edge id=":r1c27_1" function="internal">
        <lane id=":r1c27_1_0" index="0" speed="3.90" length="2.58" width="3.20" shape="72.55,-1.60 73.25,-1.70 73.75,-2.00 74.05,-2.50 74.15,-3.20"/>
    </edge>
    <edge id=":r2b1_0" function="internal">
        <lane id=":r2b1_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.25,-17.40 1.25,-17.40"/>
    </edge>
    <edge id=":r2b1_1" function="internal">
        <lane id=":r2b1_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.25,-20.60 1.25,-20.60"/>
    </edge>
    <edge id=":r2b10_0" function="internal">
        <lane id=":r2b10_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="23.75,-17.40 23.75,-17.40"/>
    </edge>
    <edge id=":r2b10_1" function="internal">
        <lane id=":r2b10_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="23.75,-20.60 23.75,-20.60"/>
    </edge>
    <edge id=":r2b11_0" function="internal">
        <lane id=":r2b11_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="26.25,-17.40 26.25,-17.40"/>
    </edge>
    <edge id=":r2b11_1" function="internal">
        <lane id=":r2b11_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="26.25,-20.60 26.25,-20.60"/>
    </edge>
    <edge id=":r2b12_0" function="internal">
        <lane id=":r2b12_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="28.75,-17.40 28.75,-17.40"/>
    </edge>
    <edge id=":r2b12_1" function="internal">
        <lane id=":r2b12_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="28.75,-20.60 28.75,-20.60"/>
    </edge>
    <edge id=":r2b13_0" function="internal">
        <lane id=":r2b13_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="31.25,-17.40 31.25,-17.40"/>
    </edge>
    <edge id=":r2b13_1" function="internal">
        <lane id=":r2b13_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="31.25,-20.60 31.25,-20.60"/>
    </edge>
    <edge id=":r2b14_0" function="internal">
        <lane id=":r2b14_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="33.75,-17.40 33.75,-17.40"/>
    </edge>
    <edge id=":r2b14_1" function="internal">
        <lane id=":r2b14_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="33.75,-20.60 33.75,-20.60"/>
    </edge>
    <edge id=":r2b15_0" function="internal">
        <lane id=":r2b15_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="36.25,-17.40 36.25,-17.40"/>
    </edge>
    <edge id=":r2b15_1" function="internal">
        <lane id=":r2b15_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="36.25,-20.60 36.25,-20.60"/>
    </edge>
    <edge id=":r2b16_0" function="internal">
        <lane id=":r2b16_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="38.75,-17.40 38.75,-17.40"/>
    </edge>
    <edge id=":r2b16_1" function="internal">
        <lane id=":r2b16_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="38.75,-20.60 38.75,-20.60"/>
    </edge>
    <edge id=":r2b17_0" function="internal">
        <lane id=":r2b17_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="41.25,-17.40 41.25,-17.40"/>
    </edge>
    <edge id=":r2b17_1" function="internal">
        <lane id=":r2b17_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="41.25,-20.60 41.25,-20.60"/>
    </edge>
    <edge id=":r2b18_0" function="internal">
        <lane id=":r2b18_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="43.75,-17.40 43.75,-17.40"/>
    </edge>
    <edge id=":r2b18_1" function="internal">
        <lane id=":r2b18_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="43.75,-20.60 43.75,-20.60"/>
    </edge>
    <edge id=":r2b19_0" function="internal">
        <lane id=":r2b19_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="46.25,-17.40 46.25,-17.40"/>
    </edge>
    <edge id=":r2b19_1" function="internal">
        <lane id=":r2b19_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="46.25,-20.60 46.25,-20.60"/>
    </edge>
    <edge id=":r2b2_0" function="internal">
        <lane id=":r2b2_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="3.75,-17.40 3.75,-17.40"/>
    </edge>
    <edge id=":r2b2_1" function="internal">
        <lane id=":r2b2_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="3.75,-20.60 3.75,-20.60"/>
    </edge>
    <edge id=":r2b20_0" function="internal">
        <lane id=":r2b20_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="48.75,-17.40 48.75,-17.40"/>
    </edge>
    <edge id=":r2b20_1" function="internal">
        <lane id=":r2b20_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="48.75,-20.60 48.75,-20.60"/>
    </edge>
    <edge id=":r2b21_0" function="internal">
        <lane id=":r2b21_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="51.25,-17.40 51.25,-17.40"/>
    </edge>
    <edge id=":r2b21_1" function="internal">
        <lane id=":r2b21_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="51.25,-20.60 51.25,-20.60"/>
    </edge>
    <edge id=":r2b22_0" function="internal">
        <lane id=":r2b22_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="53.75,-17.40 53.75,-17.40"/>
    </edge>
    <edge id=":r2b22_1" function="internal">
        <lane id=":r2b22_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="53.75,-20.60 53.75,-20.60"/>
    </edge>
    <edge id=":r2b23_0" function="internal">
        <lane id=":r2b23_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="56.25,-17.40 56.25,-17.40"/>
    </edge>
    <edge id=":r2b23_1" function="internal">
        <lane id=":r2b23_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="56.25,-20.60 56.25,-20.60"/>
    </edge>
    <edge id=":r2b24_0" function="internal">
        <lane id=":r2b24_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="58.75,-17.40 58.75,-17.40"/>
    </edge>
    <edge id=":r2b24_1" function="internal">
        <lane id=":r2b24_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="58.75,-20.60 58.75,-20.60"/>
    </edge>
    <edge id=":r2b25_0" function="internal">
        <lane id=":r2b25_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="61.25,-17.40 61.25,-17.40"/>
    </edge>
    <edge id=":r2b25_1" function="internal">
        <lane id=":r2b25_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="61.25,-20.60 61.25,-20.60"/>
    </edge>
    <edge id=":r2b26_0" function="internal">
        <lane id=":r2b26_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="63.75,-17.40 63.75,-17.40"/>
    </edge>
    <edge id=":r2b26_1" function="internal">
        <lane id=":r2b26_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="63.75,-20.60 63.75,-20.60"/>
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
    <edge id=":r2b8_0" function="internal">
        <lane id=":r2b8_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="18.75,-17.40 18.75,-17.40"/>
    </edge>
    <edge id=":r2b8_1" function="internal">
        <lane id=":r2b8_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="18.75,-20.60 18.75,-20.60"/>
    </edge>
    <edge id=":r2b9_0" function="internal">
        <lane id=":r2b9_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="21.25,-17.40 21.25,-17.40"/>
    </edge>
    <edge id=":r2b9_1" function="internal">
        <lane id=":r2b9_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="21.25,-20.60 21.25,-20.60"/>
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
    <edge id=":r2c27_0" function="internal">
        <lane id=":r2c27_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="74.15,-11.80 73.80,-14.25 72.75,-16.00 71.00,-17.05 68.55,-17.40"/>
    </edge>
    <edge id=":r2c27_1" function="internal">
        <lane id=":r2c27_1_0" index="0" speed="13.89" length="14.40" width="3.20" shape="74.15,-11.80 74.15,-26.20"/>
    </edge>
    <edge id=":r2c27_2" function="internal">
        <lane id=":r2c27_2_0" index="0" speed="13.89" length="14.40" width="3.20" shape="77.35,-26.20 77.35,-11.80"/>
    </edge>
    <edge id=":r2c27_3" function="internal">
        <lane id=":r2c27_3_0" index="0" speed="8.00" length="4.07" width="3.20" shape="77.35,-26.20 76.80,-22.35 76.71,-22.20"/>
    </edge>
    <edge id=":r2c27_6" function="internal">
        <lane id=":r2c27_6_0" index="0" speed="8.00" length="10.13" width="3.20" shape="76.71,-22.20 75.15,-19.60 72.40,-17.95 68.55,-17.40"/>
    </edge>
    <edge id=":r2c27_4" function="internal">
        <lane id=":r2c27_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="68.55,-20.60 71.00,-20.95 72.75,-22.00 73.80,-23.75 74.15,-26.20"/>
    </edge>
    <edge id=":r2c27_5" function="internal">
        <lane id=":r2c27_5_0" index="0" speed="8.00" length="14.19" width="3.20" shape="68.55,-20.60 72.40,-20.05 75.15,-18.40 76.80,-15.65 77.35,-11.80"/>
    </edge>
    <edge id=":r3b1_0" function="internal">
        <lane id=":r3b1_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.25,-36.40 1.25,-36.40"/>
    </edge>
    <edge id=":r3b1_1" function="internal">
        <lane id=":r3b1_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.25,-39.60 1.25,-39.60"/>
    </edge>
    <edge id=":r3b10_0" function="internal">
        <lane id=":r3b10_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="23.75,-36.40 23.75,-36.40"/>
    </edge>
    <edge id=":r3b10_1" function="internal">
        <lane id=":r3b10_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="23.75,-39.60 23.75,-39.60"/>
    </edge>
    <edge id=":r3b11_0" function="internal">
        <lane id=":r3b11_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="26.25,-36.40 26.25,-36.40"/>
    </edge>
    <edge id=":r3b11_1" function="internal">
        <lane id=":r3b11_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="26.25,-39.60 26.25,-39.60"/>
    </edge>
    <edge id=":r3b12_0" function="internal">
        <lane id=":r3b12_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="28.75,-36.40 28.75,-36.40"/>
    </edge>
    <edge id=":r3b12_1" function="internal">
        <lane id=":r3b12_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="28.75,-39.60 28.75,-39.60"/>
    </edge>
    <edge id=":r3b13_0" function="internal">
        <lane id=":r3b13_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="31.25,-36.40 31.25,-36.40"/>
    </edge>
    <edge id=":r3b13_1" function="internal">
        <lane id=":r3b13_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="31.25,-39.60 31.25,-39.60"/>
    </edge>
    <edge id=":r3b14_0" function="internal">
        <lane id=":r3b14_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="33.75,-36.40 33.75,-36.40"/>
    </edge>
    <edge id=":r3b14_1" function="internal">
        <lane id=":r3b14_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="33.75,-39.60 33.75,-39.60"/>
    </edge>
    <edge id=":r3b15_0" function="internal">
        <lane id=":r3b15_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="36.25,-36.40 36.25,-36.40"/>
    </edge>
    <edge id=":r3b15_1" function="internal">
        <lane id=":r3b15_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="36.25,-39.60 36.25,-39.60"/>
    </edge>
    <edge id=":r3b16_0" function="internal">
        <lane id=":r3b16_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="38.75,-36.40 38.75,-36.40"/>
    </edge>
    <edge id=":r3b16_1" function="internal">
        <lane id=":r3b16_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="38.75,-39.60 38.75,-39.60"/>
    </edge>
    <edge id=":r3b17_0" function="internal">
        <lane id=":r3b17_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="41.25,-36.40 41.25,-36.40"/>
    </edge>
    <edge id=":r3b17_1" function="internal">
        <lane id=":r3b17_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="41.25,-39.60 41.25,-39.60"/>
    </edge>
    <edge id=":r3b18_0" function="internal">
        <lane id=":r3b18_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="43.75,-36.40 43.75,-36.40"/>
    </edge>
    <edge id=":r3b18_1" function="internal">
        <lane id=":r3b18_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="43.75,-39.60 43.75,-39.60"/>
    </edge>
    <edge id=":r3b19_0" function="internal">
        <lane id=":r3b19_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="46.25,-36.40 46.25,-36.40"/>
    </edge>
    <edge id=":r3b19_1" function="internal">
        <lane id=":r3b19_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="46.25,-39.60 46.25,-39.60"/>
    </edge>
    <edge id=":r3b2_0" function="internal">
        <lane id=":r3b2_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="3.75,-36.40 3.75,-36.40"/>
    </edge>
    <edge id=":r3b2_1" function="internal">
        <lane id=":r3b2_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="3.75,-39.60 3.75,-39.60"/>
    </edge>
    <edge id=":r3b20_0" function="internal">
        <lane id=":r3b20_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="48.75,-36.40 48.75,-36.40"/>
    </edge>
    <edge id=":r3b20_1" function="internal">
        <lane id=":r3b20_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="48.75,-39.60 48.75,-39.60"/>
    </edge>
    <edge id=":r3b21_0" function="internal">
        <lane id=":r3b21_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="51.25,-36.40 51.25,-36.40"/>
    </edge>
    <edge id=":r3b21_1" function="internal">
        <lane id=":r3b21_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="51.25,-39.60 51.25,-39.60"/>
    </edge>
    <edge id=":r3b22_0" function="internal">
        <lane id=":r3b22_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="53.75,-36.40 53.75,-36.40"/>
    </edge>
    <edge id=":r3b22_1" function="internal">
        <lane id=":r3b22_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="53.75,-39.60 53.75,-39.60"/>
    </edge>
    <edge id=":r3b23_0" function="internal">
        <lane id=":r3b23_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="56.25,-36.40 56.25,-36.40"/>
    </edge>
    <edge id=":r3b23_1" function="internal">
        <lane id=":r3b23_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="56.25,-39.60 56.25,-39.60"/>
    </edge>
    <edge id=":r3b24_0" function="internal">
        <lane id=":r3b24_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="58.75,-36.40 58.75,-36.40"/>
    </edge>
    <edge id=":r3b24_1" function="internal">
        <lane id=":r3b24_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="58.75,-39.60 58.75,-39.60"/>
    </edge>
    <edge id=":r3b25_0" function="internal">
        <lane id=":r3b25_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="61.25,-36.40 61.25,-36.40"/>
    </edge>
    <edge id=":r3b25_1" function="internal">
        <lane id=":r3b25_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="61.25,-39.60 61.25,-39.60"/>
    </edge>
    <edge id=":r3b26_0" function="internal">
        <lane id=":r3b26_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="63.75,-36.40 63.75,-36.40"/>
    </edge>
    <edge id=":r3b26_1" function="internal">
        <lane id=":r3b26_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="63.75,-39.60 63.75,-39.60"/>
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
    <edge id=":r3b8_0" function="internal">
        <lane id=":r3b8_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="18.75,-36.40 18.75,-36.40"/>
    </edge>
    <edge id=":r3b8_1" function="internal">
        <lane id=":r3b8_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="18.75,-39.60 18.75,-39.60"/>
    </edge>
    <edge id=":r3b9_0" function="internal">
        <lane id=":r3b9_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="21.25,-36.40 21.25,-36.40"/>
    </edge>
    <edge id=":r3b9_1" function="internal">
        <lane id=":r3b9_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="21.25,-39.60 21.25,-39.60"/>
    </edge>
    <edge id=":r3c1_0" function="internal">
        <lane id=":r3c1_0_0" index="0" speed="13.89" length="14.40" width="3.20" shape="-12.35,-30.80 -12.35,-45.20"/>
    </edge>
    <edge id=":r3c1_1" function="internal">
        <lane id=":r3c1_1_0" index="0" speed="8.00" length="4.07" width="3.20" shape="-12.35,-30.80 -11.80,-34.65 -11.71,-34.80"/>
    </edge>
    <edge id=":r3c1_6" function="internal">
        <lane id=":r3c1_6_0" index="0" speed="8.00" length="10.13" width="3.20" shape="-11.71,-34.80 -10.15,-37.40 -7.40,-39.05 -3.55,-39.60"/>
    </edge>
    <edge id=":r3c1_2" function="internal">
        <lane id=":r3c1_2_0" index="0" speed="6.51" length="9.03" width="3.20" shape="-3.55,-36.40 -6.00,-36.05 -7.75,-35.00 -8.80,-33.25 -9.15,-30.80"/>
    </edge>
    <edge id=":r3c1_3" function="internal">
        <lane id=":r3c1_3_0" index="0" speed="8.00" length="14.19" width="3.20" shape="-3.55,-36.40 -7.40,-36.95 -10.15,-38.60 -11.80,-41.35 -12.35,-45.20"/>
    </edge>
    <edge id=":r3c1_4" function="internal">
        <lane id=":r3c1_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="-9.15,-45.20 -8.80,-42.75 -7.75,-41.00 -6.00,-39.95 -3.55,-39.60"/>
    </edge>
    <edge id=":r3c1_5" function="internal">
        <lane id=":r3c1_5_0" index="0" speed="13.89" length="14.40" width="3.20" shape="-9.15,-45.20 -9.15,-30.80"/>
    </edge>
    <edge id=":r3c27_0" function="internal">
        <lane id=":r3c27_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="74.15,-30.80 73.80,-33.25 72.75,-35.00 71.00,-36.05 68.55,-36.40"/>
    </edge>
    <edge id=":r3c27_1" function="internal">
        <lane id=":r3c27_1_0" index="0" speed="13.89" length="14.40" width="3.20" shape="74.15,-30.80 74.15,-45.20"/>
    </edge>
    <edge id=":r3c27_2" function="internal">
        <lane id=":r3c27_2_0" index="0" speed="13.89" length="14.40" width="3.20" shape="77.35,-45.20 77.35,-30.80"/>
    </edge>
    <edge id=":r3c27_3" function="internal">
        <lane id=":r3c27_3_0" index="0" speed="8.00" length="4.07" width="3.20" shape="77.35,-45.20 76.80,-41.35 76.71,-41.20"/>
    </edge>
    <edge id=":r3c27_6" function="internal">
        <lane id=":r3c27_6_0" index="0" speed="8.00" length="10.13" width="3.20" shape="76.71,-41.20 75.15,-38.60 72.40,-36.95 68.55,-36.40"/>
    </edge>
    <edge id=":r3c27_4" function="internal">
        <lane id=":r3c27_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="68.55,-39.60 71.00,-39.95 72.75,-41.00 73.80,-42.75 74.15,-45.20"/>
    </edge>
    <edge id=":r3c27_5" function="internal">
        <lane id=":r3c27_5_0" index="0" speed="8.00" length="14.19" width="3.20" shape="68.55,-39.60 72.40,-39.05 75.15,-37.40 76.80,-34.65 77.35,-30.80"/>
    </edge>
    <edge id=":r4b1_0" function="internal">
        <lane id=":r4b1_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.25,-55.40 1.25,-55.40"/>
    </edge>
    <edge id=":r4b1_1" function="internal">
        <lane id=":r4b1_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.25,-58.60 1.25,-58.60"/>
    </edge>
    <edge id=":r4b10_0" function="internal">
        <lane id=":r4b10_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="23.75,-55.40 23.75,-55.40"/>
    </edge>
    <edge id=":r4b10_1" function="internal">
        <lane id=":r4b10_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="23.75,-58.60 23.75,-58.60"/>
    </edge>
    <edge id=":r4b11_0" function="internal">
        <lane id=":r4b11_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="26.25,-55.40 26.25,-55.40"/>
    </edge>
    <edge id=":r4b11_1" function="internal">
        <lane id=":r4b11_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="26.25,-58.60 26.25,-58.60"/>
    </edge>
    <edge id=":r4b12_0" function="internal">
        <lane id=":r4b12_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="28.75,-55.40 28.75,-55.40"/>
    </edge>
    <edge id=":r4b12_1" function="internal">
        <lane id=":r4b12_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="28.75,-58.60 28.75,-58.60"/>
    </edge>
    <edge id=":r4b13_0" function="internal">
        <lane id=":r4b13_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="31.25,-55.40 31.25,-55.40"/>
    </edge>
    <edge id=":r4b13_1" function="internal">
        <lane id=":r4b13_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="31.25,-58.60 31.25,-58.60"/>
    </edge>
    <edge id=":r4b14_0" function="internal">
        <lane id=":r4b14_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="33.75,-55.40 33.75,-55.40"/>
    </edge>
    <edge id=":r4b14_1" function="internal">
        <lane id=":r4b14_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="33.75,-58.60 33.75,-58.60"/>
    </edge>
    <edge id=":r4b15_0" function="internal">
        <lane id=":r4b15_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="36.25,-55.40 36.25,-55.40"/>
    </edge>
    <edge id=":r4b15_1" function="internal">
        <lane id=":r4b15_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="36.25,-58.60 36.25,-58.60"/>
    </edge>
    <edge id=":r4b16_0" function="internal">
        <lane id=":r4b16_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="38.75,-55.40 38.75,-55.40"/>
    </edge>
    <edge id=":r4b16_1" function="internal">
        <lane id=":r4b16_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="38.75,-58.60 38.75,-58.60"/>
    </edge>
    <edge id=":r4b17_0" function="internal">
        <lane id=":r4b17_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="41.25,-55.40 41.25,-55.40"/>
    </edge>
    <edge id=":r4b17_1" function="internal">
        <lane id=":r4b17_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="41.25,-58.60 41.25,-58.60"/>
    </edge>
    <edge id=":r4b18_0" function="internal">
        <lane id=":r4b18_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="43.75,-55.40 43.75,-55.40"/>
    </edge>
    <edge id=":r4b18_1" function="internal">
        <lane id=":r4b18_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="43.75,-58.60 43.75,-58.60"/>
    </edge>
    <edge id=":r4b19_0" function="internal">
        <lane id=":r4b19_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="46.25,-55.40 46.25,-55.40"/>
    </edge>
    <edge id=":r4b19_1" function="internal">
        <lane id=":r4b19_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="46.25,-58.60 46.25,-58.60"/>
    </edge>
    <edge id=":r4b2_0" function="internal">
        <lane id=":r4b2_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="3.75,-55.40 3.75,-55.40"/>
    </edge>
    <edge id=":r4b2_1" function="internal">
        <lane id=":r4b2_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="3.75,-58.60 3.75,-58.60"/>
    </edge>
    <edge id=":r4b20_0" function="internal">
        <lane id=":r4b20_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="48.75,-55.40 48.75,-55.40"/>
    </edge>
    <edge id=":r4b20_1" function="internal">
        <lane id=":r4b20_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="48.75,-58.60 48.75,-58.60"/>
    </edge>
    <edge id=":r4b21_0" function="internal">
        <lane id=":r4b21_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="51.25,-55.40 51.25,-55.40"/>
    </edge>
    <edge id=":r4b21_1" function="internal">
        <lane id=":r4b21_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="51.25,-58.60 51.25,-58.60"/>
    </edge>
    <edge id=":r4b22_0" function="internal">
        <lane id=":r4b22_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="53.75,-55.40 53.75,-55.40"/>
    </edge>
    <edge id=":r4b22_1" function="internal">
        <lane id=":r4b22_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="53.75,-58.60 53.75,-58.60"/>
    </edge>
    <edge id=":r4b23_0" function="internal">
        <lane id=":r4b23_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="56.25,-55.40 56.25,-55.40"/>
    </edge>
    <edge id=":r4b23_1" function="internal">
        <lane id=":r4b23_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="56.25,-58.60 56.25,-58.60"/>
    </edge>
    <edge id=":r4b24_0" function="internal">
        <lane id=":r4b24_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="58.75,-55.40 58.75,-55.40"/>
    </edge>
    <edge id=":r4b24_1" function="internal">
        <lane id=":r4b24_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="58.75,-58.60 58.75,-58.60"/>
    </edge>
    <edge id=":r4b25_0" function="internal">
        <lane id=":r4b25_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="61.25,-55.40 61.25,-55.40"/>
    </edge>
    <edge id=":r4b25_1" function="internal">
        <lane id=":r4b25_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="61.25,-58.60 61.25,-58.60"/>
    </edge>
    <edge id=":r4b26_0" function="internal">
        <lane id=":r4b26_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="63.75,-55.40 63.75,-55.40"/>
    </edge>
    <edge id=":r4b26_1" function="internal">
        <lane id=":r4b26_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="63.75,-58.60 63.75,-58.60"/>
    </edge>
    <edge id=":r4b3_0" function="internal">
        <lane id=":r4b3_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="6.25,-55.40 6.25,-55.40"/>
    </edge>
    <edge id=":r4b3_1" function="internal">
        <lane id=":r4b3_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="6.25,-58.60 6.25,-58.60"/>
    </edge>
    <edge id=":r4b4_0" function="internal">
        <lane id=":r4b4_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="8.75,-55.40 8.75,-55.40"/>
    </edge>
    <edge id=":r4b4_1" function="internal">
        <lane id=":r4b4_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="8.75,-58.60 8.75,-58.60"/>
    </edge>
    <edge id=":r4b5_0" function="internal">
        <lane id=":r4b5_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="11.25,-55.40 11.25,-55.40"/>
    </edge>
    <edge id=":r4b5_1" function="internal">
        <lane id=":r4b5_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="11.25,-58.60 11.25,-58.60"/>
    </edge>
    <edge id=":r4b6_0" function="internal">
        <lane id=":r4b6_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="13.75,-55.40 13.75,-55.40"/>
    </edge>
    <edge id=":r4b6_1" function="internal">
        <lane id=":r4b6_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="13.75,-58.60 13.75,-58.60"/>
    </edge>
    <edge id=":r4b7_0" function="internal">
        <lane id=":r4b7_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="16.25,-55.40 16.25,-55.40"/>
    </edge>
    <edge id=":r4b7_1" function="internal">
        <lane id=":r4b7_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="16.25,-58.60 16.25,-58.60"/>
    </edge>
    <edge id=":r4b8_0" function="internal">
        <lane id=":r4b8_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="18.75,-55.40 18.75,-55.40"/>
    </edge>
    <edge id=":r4b8_1" function="internal">
        <lane id=":r4b8_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="18.75,-58.60 18.75,-58.60"/>
    </edge>
    <edge id=":r4b9_0" function="internal">
        <lane id=":r4b9_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="21.25,-55.40 21.25,-55.40"/>
    </edge>
    <edge id=":r4b9_1" function="internal">
        <lane id=":r4b9_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="21.25,-58.60 21.25,-58.60"/>
    </edge>
    <edge id=":r4c1_0" function="internal">
        <lane id=":r4c1_0_0" index="0" speed="13.89" length="14.40" width="3.20" shape="-12.35,-49.80 -12.35,-64.20"/>
    </edge>
    <edge id=":r4c1_1" function="internal">
        <lane id=":r4c1_1_0" index="0" speed="8.00" length="4.07" width="3.20" shape="-12.35,-49.80 -11.80,-53.65 -11.71,-53.80"/>
    </edge>
    <edge id=":r4c1_6" function="internal">
        <lane id=":r4c1_6_0" index="0" speed="8.00" length="10.13" width="3.20" shape="-11.71,-53.80 -10.15,-56.40 -7.40,-58.05 -3.55,-58.60"/>
    </edge>
    <edge id=":r4c1_2" function="internal">
        <lane id=":r4c1_2_0" index="0" speed="6.51" length="9.03" width="3.20" shape="-3.55,-55.40 -6.00,-55.05 -7.75,-54.00 -8.80,-52.25 -9.15,-49.80"/>
    </edge>
    <edge id=":r4c1_3" function="internal">
        <lane id=":r4c1_3_0" index="0" speed="8.00" length="14.19" width="3.20" shape="-3.55,-55.40 -7.40,-55.95 -10.15,-57.60 -11.80,-60.35 -12.35,-64.20"/>
    </edge>
    <edge id=":r4c1_4" function="internal">
        <lane id=":r4c1_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="-9.15,-64.20 -8.80,-61.75 -7.75,-60.00 -6.00,-58.95 -3.55,-58.60"/>
    </edge>
    <edge id=":r4c1_5" function="internal">
        <lane id=":r4c1_5_0" index="0" speed="13.89" length="14.40" width="3.20" shape="-9.15,-64.20 -9.15,-49.80"/>
    </edge>
    <edge id=":r4c27_0" function="internal">
        <lane id=":r4c27_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="74.15,-49.80 73.80,-52.25 72.75,-54.00 71.00,-55.05 68.55,-55.40"/>
    </edge>
    <edge id=":r4c27_1" function="internal">
        <lane id=":r4c27_1_0" index="0" speed="13.89" length="14.40" width="3.20" shape="74.15,-49.80 74.15,-64.20"/>
    </edge>
    <edge id=":r4c27_2" function="internal">
        <lane id=":r4c27_2_0" index="0" speed="13.89" length="14.40" width="3.20" shape="77.35,-64.20 77.35,-49.80"/>
    </edge>
    <edge id=":r4c27_3" function="internal">
        <lane id=":r4c27_3_0" index="0" speed="8.00" length="4.07" width="3.20" shape="77.35,-64.20 76.80,-60.35 76.71,-60.20"/>
    </edge>
    <edge id=":r4c27_6" function="internal">
        <lane id=":r4c27_6_0" index="0" speed="8.00" length="10.13" width="3.20" shape="76.71,-60.20 75.15,-57.60 72.40,-55.95 68.55,-55.40"/>
    </edge>
    <edge id=":r4c27_4" function="internal">
        <lane id=":r4c27_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="68.55,-58.60 71.00,-58.95 72.75,-60.00 73.80,-61.75 74.15,-64.20"/>
    </edge>
    <edge id=":r4c27_5" function="internal">
        <lane id=":r4c27_5_0" index="0" speed="8.00" length="14.19" width="3.20" shape="68.55,-58.60 72.40,-58.05 75.15,-56.40 76.80,-53.65 77.35,-49.80"/>
    </edge>
    <edge id=":r5b1_0" function="internal">
        <lane id=":r5b1_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.25,-74.40 1.25,-74.40"/>
    </edge>
    <edge id=":r5b1_1" function="internal">
        <lane id=":r5b1_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.25,-77.60 1.25,-77.60"/>
    </edge>
    <edge id=":r5b10_0" function="internal">
        <lane id=":r5b10_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="23.75,-74.40 23.75,-74.40"/>
    </edge>
    <edge id=":r5b10_1" function="internal">
        <lane id=":r5b10_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="23.75,-77.60 23.75,-77.60"/>
    </edge>
    <edge id=":r5b11_0" function="internal">
        <lane id=":r5b11_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="26.25,-74.40 26.25,-74.40"/>
    </edge>
    <edge id=":r5b11_1" function="internal">
        <lane id=":r5b11_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="26.25,-77.60 26.25,-77.60"/>
    </edge>
    <edge id=":r5b12_0" function="internal">
        <lane id=":r5b12_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="28.75,-74.40 28.75,-74.40"/>
    </edge>
    <edge id=":r5b12_1" function="internal">
        <lane id=":r5b12_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="28.75,-77.60 28.75,-77.60"/>
    </edge>
    <edge id=":r5b13_0" function="internal">
        <lane id=":r5b13_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="31.25,-74.40 31.25,-74.40"/>
    </edge>
    <edge id=":r5b13_1" function="internal">
        <lane id=":r5b13_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="31.25,-77.60 31.25,-77.60"/>
    </edge>
    <edge id=":r5b14_0" function="internal">
        <lane id=":r5b14_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="33.75,-74.40 33.75,-74.40"/>
    </edge>
    <edge id=":r5b14_1" function="internal">
        <lane id=":r5b14_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="33.75,-77.60 33.75,-77.60"/>
    </edge>
    <edge id=":r5b15_0" function="internal">
        <lane id=":r5b15_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="36.25,-74.40 36.25,-74.40"/>
    </edge>
    <edge id=":r5b15_1" function="internal">
        <lane id=":r5b15_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="36.25,-77.60 36.25,-77.60"/>
    </edge>
    <edge id=":r5b16_0" function="internal">
        <lane id=":r5b16_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="38.75,-74.40 38.75,-74.40"/>
    </edge>
    <edge id=":r5b16_1" function="internal">
        <lane id=":r5b16_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="38.75,-77.60 38.75,-77.60"/>
    </edge>
    <edge id=":r5b17_0" function="internal">
        <lane id=":r5b17_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="41.25,-74.40 41.25,-74.40"/>
    </edge>
    <edge id=":r5b17_1" function="internal">
        <lane id=":r5b17_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="41.25,-77.60 41.25,-77.60"/>
    </edge>
    <edge id=":r5b18_0" function="internal">
        <lane id=":r5b18_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="43.75,-74.40 43.75,-74.40"/>
    </edge>
    <edge id=":r5b18_1" function="internal">
        <lane id=":r5b18_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="43.75,-77.60 43.75,-77.60"/>
    </edge>
    <edge id=":r5b19_0" function="internal">
        <lane id=":r5b19_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="46.25,-74.40 46.25,-74.40"/>
    </edge>
    <edge id=":r5b19_1" function="internal">
        <lane id=":r5b19_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="46.25,-77.60 46.25,-77.60"/>
    </edge>
    <edge id=":r5b2_0" function="internal">
        <lane id=":r5b2_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="3.75,-74.40 3.75,-74.40"/>
    </edge>
    <edge id=":r5b2_1" function="internal">
        <lane id=":r5b2_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="3.75,-77.60 3.75,-77.60"/>
    </edge>
    <edge id=":r5b20_0" function="internal">
        <lane id=":r5b20_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="48.75,-74.40 48.75,-74.40"/>
    </edge>
    <edge id=":r5b20_1" function="internal">
        <lane id=":r5b20_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="48.75,-77.60 48.75,-77.60"/>
    </edge>
    <edge id=":r5b21_0" function="internal">
        <lane id=":r5b21_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="51.25,-74.40 51.25,-74.40"/>
    </edge>
    <edge id=":r5b21_1" function="internal">
        <lane id=":r5b21_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="51.25,-77.60 51.25,-77.60"/>
    </edge>
    <edge id=":r5b22_0" function="internal">
        <lane id=":r5b22_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="53.75,-74.40 53.75,-74.40"/>
    </edge>
    <edge id=":r5b22_1" function="internal">
        <lane id=":r5b22_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="53.75,-77.60 53.75,-77.60"/>
    </edge>
    <edge id=":r5b23_0" function="internal">
        <lane id=":r5b23_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="56.25,-74.40 56.25,-74.40"/>
    </edge>
    <edge id=":r5b23_1" function="internal">
        <lane id=":r5b23_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="56.25,-77.60 56.25,-77.60"/>
    </edge>
    <edge id=":r5b24_0" function="internal">
        <lane id=":r5b24_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="58.75,-74.40 58.75,-74.40"/>
    </edge>
    <edge id=":r5b24_1" function="internal">
        <lane id=":r5b24_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="58.75,-77.60 58.75,-77.60"/>
    </edge>
    <edge id=":r5b25_0" function="internal">
        <lane id=":r5b25_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="61.25,-74.40 61.25,-74.40"/>
    </edge>
    <edge id=":r5b25_1" function="internal">
        <lane id=":r5b25_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="61.25,-77.60 61.25,-77.60"/>
    </edge>
    <edge id=":r5b26_0" function="internal">
        <lane id=":r5b26_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="63.75,-74.40 63.75,-74.40"/>
    </edge>
    <edge id=":r5b26_1" function="internal">
        <lane id=":r5b26_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="63.75,-77.60 63.75,-77.60"/>
    </edge>
    <edge id=":r5b3_0" function="internal">
        <lane id=":r5b3_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="6.25,-74.40 6.25,-74.40"/>
    </edge>
    <edge id=":r5b3_1" function="internal">
        <lane id=":r5b3_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="6.25,-77.60 6.25,-77.60"/>
    </edge>
    <edge id=":r5b4_0" function="internal">
        <lane id=":r5b4_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="8.75,-74.40 8.75,-74.40"/>
    </edge>
    <edge id=":r5b4_1" function="internal">
        <lane id=":r5b4_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="8.75,-77.60 8.75,-77.60"/>
    </edge>
    <edge id=":r5b5_0" function="internal">
        <lane id=":r5b5_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="11.25,-74.40 11.25,-74.40"/>
    </edge>
    <edge id=":r5b5_1" function="internal">
        <lane id=":r5b5_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="11.25,-77.60 11.25,-77.60"/>
    </edge>
    <edge id=":r5b6_0" function="internal">
        <lane id=":r5b6_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="13.75,-74.40 13.75,-74.40"/>
    </edge>
    <edge id=":r5b6_1" function="internal">
        <lane id=":r5b6_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="13.75,-77.60 13.75,-77.60"/>
    </edge>
    <edge id=":r5b7_0" function="internal">
        <lane id=":r5b7_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="16.25,-74.40 16.25,-74.40"/>
    </edge>
    <edge id=":r5b7_1" function="internal">
        <lane id=":r5b7_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="16.25,-77.60 16.25,-77.60"/>
    </edge>
    <edge id=":r5b8_0" function="internal">
        <lane id=":r5b8_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="18.75,-74.40 18.75,-74.40"/>
    </edge>
    <edge id=":r5b8_1" function="internal">
        <lane id=":r5b8_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="18.75,-77.60 18.75,-77.60"/>
    </edge>
    <edge id=":r5b9_0" function="internal">
        <lane id=":r5b9_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="21.25,-74.40 21.25,-74.40"/>
    </edge>
    <edge id=":r5b9_1" function="internal">
        <lane id=":r5b9_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="21.25,-77.60 21.25,-77.60"/>
    </edge>
    <edge id=":r5c1_0" function="internal">
        <lane id=":r5c1_0_0" index="0" speed="13.89" length="14.40" width="3.20" shape="-12.35,-68.80 -12.35,-83.20"/>
    </edge>
    <edge id=":r5c1_1" function="internal">
        <lane id=":r5c1_1_0" index="0" speed="8.00" length="4.07" width="3.20" shape="-12.35,-68.80 -11.80,-72.65 -11.71,-72.80"/>
    </edge>
    <edge id=":r5c1_6" function="internal">
        <lane id=":r5c1_6_0" index="0" speed="8.00" length="10.13" width="3.20" shape="-11.71,-72.80 -10.15,-75.40 -7.40,-77.05 -3.55,-77.60"/>
    </edge>
    <edge id=":r5c1_2" function="internal">
        <lane id=":r5c1_2_0" index="0" speed="6.51" length="9.03" width="3.20" shape="-3.55,-74.40 -6.00,-74.05 -7.75,-73.00 -8.80,-71.25 -9.15,-68.80"/>
    </edge>
    <edge id=":r5c1_3" function="internal">
        <lane id=":r5c1_3_0" index="0" speed="8.00" length="14.19" width="3.20" shape="-3.55,-74.40 -7.40,-74.95 -10.15,-76.60 -11.80,-79.35 -12.35,-83.20"/>
    </edge>
    <edge id=":r5c1_4" function="internal">
        <lane id=":r5c1_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="-9.15,-83.20 -8.80,-80.75 -7.75,-79.00 -6.00,-77.95 -3.55,-77.60"/>
    </edge>
    <edge id=":r5c1_5" function="internal">
        <lane id=":r5c1_5_0" index="0" speed="13.89" length="14.40" width="3.20" shape="-9.15,-83.20 -9.15,-68.80"/>
    </edge>
    <edge id=":r5c27_0" function="internal">
        <lane id=":r5c27_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="74.15,-68.80 73.80,-71.25 72.75,-73.00 71.00,-74.05 68.55,-74.40"/>
    </edge>
    <edge id=":r5c27_1" function="internal">
        <lane id=":r5c27_1_0" index="0" speed="13.89" length="14.40" width="3.20" shape="74.15,-68.80 74.15,-83.20"/>
    </edge>
    <edge id=":r5c27_2" function="internal">
        <lane id=":r5c27_2_0" index="0" speed="13.89" length="14.40" width="3.20" shape="77.35,-83.20 77.35,-68.80"/>
    </edge>
    <edge id=":r5c27_3" function="internal">
        <lane id=":r5c27_3_0" index="0" speed="8.00" length="4.07" width="3.20" shape="77.35,-83.20 76.80,-79.35 76.71,-79.20"/>
    </edge>
    <edge id=":r5c27_6" function="internal">
        <lane id=":r5c27_6_0" index="0" speed="8.00" length="10.13" width="3.20" shape="76.71,-79.20 75.15,-76.60 72.40,-74.95 68.55,-74.40"/>
    </edge>
    <edge id=":r5c27_4" function="internal">
        <lane id=":r5c27_4_0" index="0" speed="6.51" length="9.03" width="3.20" shape="68.55,-77.60 71.00,-77.95 72.75,-79.00 73.80,-80.75 74.15,-83.20"/>
    </edge>
    <edge id=":r5c27_5" function="internal">
        <lane id=":r5c27_5_0" index="0" speed="8.00" length="14.19" width="3.20" shape="68.55,-77.60 72.40,-77.05 75.15,-75.40 76.80,-72.65 77.35,-68.80"/>
    </edge>
    <edge id=":r6b1_0" function="internal">
        <lane id=":r6b1_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.25,-93.40 1.25,-93.40"/>
    </edge>
    <edge id=":r6b1_1" function="internal">
        <lane id=":r6b1_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="1.25,-96.60 1.25,-96.60"/>
    </edge>
    <edge id=":r6b10_0" function="internal">
        <lane id=":r6b10_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="23.75,-93.40 23.75,-93.40"/>
    </edge>
    <edge id=":r6b10_1" function="internal">
        <lane id=":r6b10_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="23.75,-96.60 23.75,-96.60"/>
    </edge>
    <edge id=":r6b11_0" function="internal">
        <lane id=":r6b11_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="26.25,-93.40 26.25,-93.40"/>
    </edge>
    <edge id=":r6b11_1" function="internal">
        <lane id=":r6b11_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="26.25,-96.60 26.25,-96.60"/>
    </edge>
    <edge id=":r6b12_0" function="internal">
        <lane id=":r6b12_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="28.75,-93.40 28.75,-93.40"/>
    </edge>
    <edge id=":r6b12_1" function="internal">
        <lane id=":r6b12_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="28.75,-96.60 28.75,-96.60"/>
    </edge>
    <edge id=":r6b13_0" function="internal">
        <lane id=":r6b13_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="31.25,-93.40 31.25,-93.40"/>
    </edge>
    <edge id=":r6b13_1" function="internal">
        <lane id=":r6b13_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="31.25,-96.60 31.25,-96.60"/>
    </edge>
    <edge id=":r6b14_0" function="internal">
        <lane id=":r6b14_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="33.75,-93.40 33.75,-93.40"/>
    </edge>
    <edge id=":r6b14_1" function="internal">
        <lane id=":r6b14_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="33.75,-96.60 33.75,-96.60"/>
    </edge>
    <edge id=":r6b15_0" function="internal">
        <lane id=":r6b15_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="36.25,-93.40 36.25,-93.40"/>
    </edge>
    <edge id=":r6b15_1" function="internal">
        <lane id=":r6b15_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="36.25,-96.60 36.25,-96.60"/>
    </edge>
    <edge id=":r6b16_0" function="internal">
        <lane id=":r6b16_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="38.75,-93.40 38.75,-93.40"/>
    </edge>
    <edge id=":r6b16_1" function="internal">
        <lane id=":r6b16_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="38.75,-96.60 38.75,-96.60"/>
    </edge>
    <edge id=":r6b17_0" function="internal">
        <lane id=":r6b17_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="41.25,-93.40 41.25,-93.40"/>
    </edge>
    <edge id=":r6b17_1" function="internal">
        <lane id=":r6b17_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="41.25,-96.60 41.25,-96.60"/>
    </edge>
    <edge id=":r6b18_0" function="internal">
        <lane id=":r6b18_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="43.75,-93.40 43.75,-93.40"/>
    </edge>
    <edge id=":r6b18_1" function="internal">
        <lane id=":r6b18_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="43.75,-96.60 43.75,-96.60"/>
    </edge>
    <edge id=":r6b19_0" function="internal">
        <lane id=":r6b19_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="46.25,-93.40 46.25,-93.40"/>
    </edge>
    <edge id=":r6b19_1" function="internal">
        <lane id=":r6b19_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="46.25,-96.60 46.25,-96.60"/>
    </edge>
    <edge id=":r6b2_0" function="internal">
        <lane id=":r6b2_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="3.75,-93.40 3.75,-93.40"/>
    </edge>
    <edge id=":r6b2_1" function="internal">
        <lane id=":r6b2_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="3.75,-96.60 3.75,-96.60"/>
    </edge>
    <edge id=":r6b20_0" function="internal">
        <lane id=":r6b20_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="48.75,-93.40 48.75,-93.40"/>
    </edge>
    <edge id=":r6b20_1" function="internal">
        <lane id=":r6b20_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="48.75,-96.60 48.75,-96.60"/>
    </edge>
    <edge id=":r6b21_0" function="internal">
        <lane id=":r6b21_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="51.25,-93.40 51.25,-93.40"/>
    </edge>
    <edge id=":r6b21_1" function="internal">
        <lane id=":r6b21_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="51.25,-96.60 51.25,-96.60"/>
    </edge>
    <edge id=":r6b22_0" function="internal">
        <lane id=":r6b22_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="53.75,-93.40 53.75,-93.40"/>
    </edge>
    <edge id=":r6b22_1" function="internal">
        <lane id=":r6b22_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="53.75,-96.60 53.75,-96.60"/>
    </edge>
    <edge id=":r6b23_0" function="internal">
        <lane id=":r6b23_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="56.25,-93.40 56.25,-93.40"/>
    </edge>
    <edge id=":r6b23_1" function="internal">
        <lane id=":r6b23_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="56.25,-96.60 56.25,-96.60"/>
    </edge>
    <edge id=":r6b24_0" function="internal">
        <lane id=":r6b24_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="58.75,-93.40 58.75,-93.40"/>
    </edge>
    <edge id=":r6b24_1" function="internal">
        <lane id=":r6b24_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="58.75,-96.60 58.75,-96.60"/>
    </edge>
    <edge id=":r6b25_0" function="internal">
        <lane id=":r6b25_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="61.25,-93.40 61.25,-93.40"/>
    </edge>
    <edge id=":r6b25_1" function="internal">
        <lane id=":r6b25_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="61.25,-96.60 61.25,-96.60"/>
    </edge>
    <edge id=":r6b26_0" function="internal">
        <lane id=":r6b26_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="63.75,-93.40 63.75,-93.40"/>
    </edge>
    <edge id=":r6b26_1" function="internal">
        <lane id=":r6b26_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="63.75,-96.60 63.75,-96.60"/>
    </edge>
    <edge id=":r6b3_0" function="internal">
        <lane id=":r6b3_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="6.25,-93.40 6.25,-93.40"/>
    </edge>
    <edge id=":r6b3_1" function="internal">
        <lane id=":r6b3_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="6.25,-96.60 6.25,-96.60"/>
    </edge>
    <edge id=":r6b4_0" function="internal">
        <lane id=":r6b4_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="8.75,-93.40 8.75,-93.40"/>
    </edge>
    <edge id=":r6b4_1" function="internal">
        <lane id=":r6b4_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="8.75,-96.60 8.75,-96.60"/>
    </edge>
    <edge id=":r6b5_0" function="internal">
        <lane id=":r6b5_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="11.25,-93.40 11.25,-93.40"/>
    </edge>
    <edge id=":r6b5_1" function="internal">
        <lane id=":r6b5_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="11.25,-96.60 11.25,-96.60"/>
    </edge>
    <edge id=":r6b6_0" function="internal">
        <lane id=":r6b6_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="13.75,-93.40 13.75,-93.40"/>
    </edge>
    <edge id=":r6b6_1" function="internal">
        <lane id=":r6b6_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="13.75,-96.60 13.75,-96.60"/>
    </edge>
    <edge id=":r6b7_0" function="internal">
        <lane id=":r6b7_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="16.25,-93.40 16.25,-93.40"/>
    </edge>
    <edge id=":r6b7_1" function="internal">
        <lane id=":r6b7_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="16.25,-96.60 16.25,-96.60"/>
    </edge>
    <edge id=":r6b8_0" function="internal">
        <lane id=":r6b8_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="18.75,-93.40 18.75,-93.40"/>
    </edge>
    <edge id=":r6b8_1" function="internal">
        <lane id=":r6b8_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="18.75,-96.60 18.75,-96.60"/>
    </edge>
    <edge id=":r6b9_0" function="internal">
        <lane id=":r6b9_0_0" index="0" speed="13.89" length="0.10" width="3.20" shape="21.25,-93.40 21.25,-93.40"/>
    </edge>
    <edge id=":r6b9_1" function="internal">
        <lane id=":r6b9_1_0" index="0" speed="13.89" length="0.10" width="3.20" shape="21.25,-96.60 21.25,-96.60"/>
    </edge>
    <edge id=":r6c1_0" function="internal">
        <lane id=":r6c1_0_0" index="0" speed="6.08" length="7.74" width="3.20" shape="-12.35,-91.80 -12.05,-93.90 -11.15,-95.40 -9.65,-96.30 -7.55,-96.60"/>
    </edge>
    <edge id=":r6c1_1" function="internal">
        <lane id=":r6c1_1_0" index="0" speed="3.90" length="2.58" width="3.20" shape="-7.55,-93.40 -8.25,-93.30 -8.75,-93.00 -9.05,-92.50 -9.15,-91.80"/>
    </edge>
    <edge id=":r6c27_0" function="internal">
        <lane id=":r6c27_0_0" index="0" speed="6.51" length="9.03" width="3.20" shape="74.15,-87.80 73.80,-90.25 72.75,-92.00 71.00,-93.05 68.55,-93.40"/>
    </edge>
    <edge id=":r6c27_1" function="internal">
        <lane id=":r6c27_1_0" index="0" speed="8.00" length="14.19" width="3.20" shape="74.15,-87.80 74.70,-91.65 76.35,-94.40 79.10,-96.05 82.95,-96.60"/>
    </edge>
    <edge id=":r6c27_2" function="internal">
        <lane id=":r6c27_2_0" index="0" speed="6.51" length="9.03" width="3.20" shape="82.95,-93.40 80.50,-93.05 78.75,-92.00 77.70,-90.25 77.35,-87.80"/>
    </edge>
    <edge id=":r6c27_3" function="internal">
        <lane id=":r6c27_3_0" index="0" speed="13.89" length="14.40" width="3.20" shape="82.95,-93.40 68.55,-93.40"/>
    </edge>
    <edge id=":r6c27_4" function="internal">
        <lane id=":r6c27_4_0" index="0" speed="13.89" length="14.40" width="3.20" shape="68.55,-96.60 82.95,-96.60"/>
    </edge>
    <edge id=":r6c27_5" function="internal">
        <lane id=":r6c27_5_0" index="0" speed="8.00" length="4.07" width="3.20" shape="68.55,-96.60 72.40,-96.05 72.55,-95.96"/>
    </edge>
    <edge id=":r6c27_6" function="internal">
        <lane id=":r6c27_6_0" index="0" speed="8.00" length="10.13" width="3.20" shape="72.55,-95.96 75.15,-94.40 76.80,-91.65 77.35,-87.80"/>
    </edge>

    <edge id="entrance" from="outside" to="gate" priority="-1">
        <lane id="entrance_0" index="0" speed="13.89" length="20.00" width="3.20" shape="107.75,-93.40 87.75,-93.40"/>
    </edge>
    <edge id="exit" from="r6c27" to="gate" priority="-1">
        <lane id="exit_0" index="0" speed="13.89" length="4.80" width="3.20" shape="82.95,-96.60 87.75,-96.60"/>
    </edge>
    <edge id="leave" from="gate" to="outside" priority="-1">
        <lane id="leave_0" index="0" speed="13.89" length="20.00" width="3.20" shape="87.75,-96.60 107.75,-96.60"/>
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
    <edge id="r1c10.e" from="r1b9" to="r1b10" priority="-1">
        <lane id="r1c10.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="21.25,-1.60 23.75,-1.60"/>
    </edge>
    <edge id="r1c10.w" from="r1b10" to="r1b9" priority="-1">
        <lane id="r1c10.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="23.75,1.60 21.25,1.60"/>
    </edge>
    <edge id="r1c11.e" from="r1b10" to="r1b11" priority="-1">
        <lane id="r1c11.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="23.75,-1.60 26.25,-1.60"/>
    </edge>
    <edge id="r1c11.w" from="r1b11" to="r1b10" priority="-1">
        <lane id="r1c11.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="26.25,1.60 23.75,1.60"/>
    </edge>
    <edge id="r1c12.e" from="r1b11" to="r1b12" priority="-1">
        <lane id="r1c12.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="26.25,-1.60 28.75,-1.60"/>
    </edge>
    <edge id="r1c12.w" from="r1b12" to="r1b11" priority="-1">
        <lane id="r1c12.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="28.75,1.60 26.25,1.60"/>
    </edge>
    <edge id="r1c13.e" from="r1b12" to="r1b13" priority="-1">
        <lane id="r1c13.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="28.75,-1.60 31.25,-1.60"/>
    </edge>
    <edge id="r1c13.w" from="r1b13" to="r1b12" priority="-1">
        <lane id="r1c13.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="31.25,1.60 28.75,1.60"/>
    </edge>
    <edge id="r1c14.e" from="r1b13" to="r1b14" priority="-1">
        <lane id="r1c14.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="31.25,-1.60 33.75,-1.60"/>
    </edge>
    <edge id="r1c14.w" from="r1b14" to="r1b13" priority="-1">
        <lane id="r1c14.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="33.75,1.60 31.25,1.60"/>
    </edge>
    <edge id="r1c15.e" from="r1b14" to="r1b15" priority="-1">
        <lane id="r1c15.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="33.75,-1.60 36.25,-1.60"/>
    </edge>
    <edge id="r1c15.w" from="r1b15" to="r1b14" priority="-1">
        <lane id="r1c15.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="36.25,1.60 33.75,1.60"/>
    </edge>
    <edge id="r1c16.e" from="r1b15" to="r1b16" priority="-1">
        <lane id="r1c16.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="36.25,-1.60 38.75,-1.60"/>
    </edge>
    <edge id="r1c16.w" from="r1b16" to="r1b15" priority="-1">
        <lane id="r1c16.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="38.75,1.60 36.25,1.60"/>
    </edge>
    <edge id="r1c17.e" from="r1b16" to="r1b17" priority="-1">
        <lane id="r1c17.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="38.75,-1.60 41.25,-1.60"/>
    </edge>
    <edge id="r1c17.w" from="r1b17" to="r1b16" priority="-1">
        <lane id="r1c17.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="41.25,1.60 38.75,1.60"/>
    </edge>
    <edge id="r1c18.e" from="r1b17" to="r1b18" priority="-1">
        <lane id="r1c18.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="41.25,-1.60 43.75,-1.60"/>
    </edge>
    <edge id="r1c18.w" from="r1b18" to="r1b17" priority="-1">
        <lane id="r1c18.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="43.75,1.60 41.25,1.60"/>
    </edge>
    <edge id="r1c19.e" from="r1b18" to="r1b19" priority="-1">
        <lane id="r1c19.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="43.75,-1.60 46.25,-1.60"/>
    </edge>
    <edge id="r1c19.w" from="r1b19" to="r1b18" priority="-1">
        <lane id="r1c19.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="46.25,1.60 43.75,1.60"/>
    </edge>
    <edge id="r1c2.e" from="r1b1" to="r1b2" priority="-1">
        <lane id="r1c2.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="1.25,-1.60 3.75,-1.60"/>
    </edge>
    <edge id="r1c2.w" from="r1b2" to="r1b1" priority="-1">
        <lane id="r1c2.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="3.75,1.60 1.25,1.60"/>
    </edge>
    <edge id="r1c20.e" from="r1b19" to="r1b20" priority="-1">
        <lane id="r1c20.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="46.25,-1.60 48.75,-1.60"/>
    </edge>
    <edge id="r1c20.w" from="r1b20" to="r1b19" priority="-1">
        <lane id="r1c20.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="48.75,1.60 46.25,1.60"/>
    </edge>
    <edge id="r1c21.e" from="r1b20" to="r1b21" priority="-1">
        <lane id="r1c21.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="48.75,-1.60 51.25,-1.60"/>
    </edge>
    <edge id="r1c21.w" from="r1b21" to="r1b20" priority="-1">
        <lane id="r1c21.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="51.25,1.60 48.75,1.60"/>
    </edge>
    <edge id="r1c22.e" from="r1b21" to="r1b22" priority="-1">
        <lane id="r1c22.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="51.25,-1.60 53.75,-1.60"/>
    </edge>
    <edge id="r1c22.w" from="r1b22" to="r1b21" priority="-1">
        <lane id="r1c22.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="53.75,1.60 51.25,1.60"/>
    </edge>
    <edge id="r1c23.e" from="r1b22" to="r1b23" priority="-1">
        <lane id="r1c23.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="53.75,-1.60 56.25,-1.60"/>
    </edge>
    <edge id="r1c23.w" from="r1b23" to="r1b22" priority="-1">
        <lane id="r1c23.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="56.25,1.60 53.75,1.60"/>
    </edge>
    <edge id="r1c24.e" from="r1b23" to="r1b24" priority="-1">
        <lane id="r1c24.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="56.25,-1.60 58.75,-1.60"/>
    </edge>
    <edge id="r1c24.w" from="r1b24" to="r1b23" priority="-1">
        <lane id="r1c24.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="58.75,1.60 56.25,1.60"/>
    </edge>
    <edge id="r1c25.e" from="r1b24" to="r1b25" priority="-1">
        <lane id="r1c25.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="58.75,-1.60 61.25,-1.60"/>
    </edge>
    <edge id="r1c25.w" from="r1b25" to="r1b24" priority="-1">
        <lane id="r1c25.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="61.25,1.60 58.75,1.60"/>
    </edge>
    <edge id="r1c26.e" from="r1b25" to="r1b26" priority="-1">
        <lane id="r1c26.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="61.25,-1.60 63.75,-1.60"/>
    </edge>
    <edge id="r1c26.w" from="r1b26" to="r1b25" priority="-1">
        <lane id="r1c26.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="63.75,1.60 61.25,1.60"/>
    </edge>
    <edge id="r1c27-r1c26" from="r1c27" to="r1b26" priority="-1">
        <lane id="r1c27-r1c26_0" index="0" speed="13.89" length="8.80" width="3.20" shape="72.55,1.60 63.75,1.60"/>
    </edge>
    <edge id="r1c27.e" from="r1b26" to="r1c27" priority="-1">
        <lane id="r1c27.e_0" index="0" speed="13.89" length="8.80" width="3.20" shape="63.75,-1.60 72.55,-1.60"/>
    </edge>
    <edge id="r1c27.n" from="r2c27" to="r1c27" priority="-1">
        <lane id="r1c27.n_0" index="0" speed="13.89" length="8.60" width="3.20" shape="77.35,-11.80 77.35,-3.20"/>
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
    <edge id="r1c8.e" from="r1b7" to="r1b8" priority="-1">
        <lane id="r1c8.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="16.25,-1.60 18.75,-1.60"/>
    </edge>
    <edge id="r1c8.w" from="r1b8" to="r1b7" priority="-1">
        <lane id="r1c8.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="18.75,1.60 16.25,1.60"/>
    </edge>
    <edge id="r1c9.e" from="r1b8" to="r1b9" priority="-1">
        <lane id="r1c9.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="18.75,-1.60 21.25,-1.60"/>
    </edge>
    <edge id="r1c9.w" from="r1b9" to="r1b8" priority="-1">
        <lane id="r1c9.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="21.25,1.60 18.75,1.60"/>
    </edge>
    <edge id="r2c1-r2c2" from="r2c1" to="r2b1" priority="-1">
        <lane id="r2c1-r2c2_0" index="0" speed="13.89" length="4.80" width="3.20" shape="-3.55,-20.60 1.25,-20.60"/>
    </edge>
    <edge id="r2c1.n" from="r3c1" to="r2c1" priority="-1">
        <lane id="r2c1.n_0" index="0" speed="13.89" length="4.60" width="3.20" shape="-9.15,-30.80 -9.15,-26.20"/>
    </edge>
    <edge id="r2c1.s" from="r1c1" to="r2c1" priority="-1">
        <lane id="r2c1.s_0" index="0" speed="13.89" length="8.60" width="3.20" shape="-12.35,-3.20 -12.35,-11.80"/>
    </edge>
    <edge id="r2c1.w" from="r2b1" to="r2c1" priority="-1">
        <lane id="r2c1.w_0" index="0" speed="13.89" length="4.80" width="3.20" shape="1.25,-17.40 -3.55,-17.40"/>
    </edge>
    <edge id="r2c10.e" from="r2b9" to="r2b10" priority="-1">
        <lane id="r2c10.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="21.25,-20.60 23.75,-20.60"/>
    </edge>
    <edge id="r2c10.w" from="r2b10" to="r2b9" priority="-1">
        <lane id="r2c10.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="23.75,-17.40 21.25,-17.40"/>
    </edge>
    <edge id="r2c11.e" from="r2b10" to="r2b11" priority="-1">
        <lane id="r2c11.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="23.75,-20.60 26.25,-20.60"/>
    </edge>
    <edge id="r2c11.w" from="r2b11" to="r2b10" priority="-1">
        <lane id="r2c11.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="26.25,-17.40 23.75,-17.40"/>
    </edge>
    <edge id="r2c12.e" from="r2b11" to="r2b12" priority="-1">
        <lane id="r2c12.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="26.25,-20.60 28.75,-20.60"/>
    </edge>
    <edge id="r2c12.w" from="r2b12" to="r2b11" priority="-1">
        <lane id="r2c12.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="28.75,-17.40 26.25,-17.40"/>
    </edge>
    <edge id="r2c13.e" from="r2b12" to="r2b13" priority="-1">
        <lane id="r2c13.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="28.75,-20.60 31.25,-20.60"/>
    </edge>
    <edge id="r2c13.w" from="r2b13" to="r2b12" priority="-1">
        <lane id="r2c13.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="31.25,-17.40 28.75,-17.40"/>
    </edge>
    <edge id="r2c14.e" from="r2b13" to="r2b14" priority="-1">
        <lane id="r2c14.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="31.25,-20.60 33.75,-20.60"/>
    </edge>
    <edge id="r2c14.w" from="r2b14" to="r2b13" priority="-1">
        <lane id="r2c14.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="33.75,-17.40 31.25,-17.40"/>
    </edge>
    <edge id="r2c15.e" from="r2b14" to="r2b15" priority="-1">
        <lane id="r2c15.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="33.75,-20.60 36.25,-20.60"/>
    </edge>
    <edge id="r2c15.w" from="r2b15" to="r2b14" priority="-1">
        <lane id="r2c15.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="36.25,-17.40 33.75,-17.40"/>
    </edge>
    <edge id="r2c16.e" from="r2b15" to="r2b16" priority="-1">
        <lane id="r2c16.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="36.25,-20.60 38.75,-20.60"/>
    </edge>
    <edge id="r2c16.w" from="r2b16" to="r2b15" priority="-1">
        <lane id="r2c16.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="38.75,-17.40 36.25,-17.40"/>
    </edge>
    <edge id="r2c17.e" from="r2b16" to="r2b17" priority="-1">
        <lane id="r2c17.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="38.75,-20.60 41.25,-20.60"/>
    </edge>
    <edge id="r2c17.w" from="r2b17" to="r2b16" priority="-1">
        <lane id="r2c17.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="41.25,-17.40 38.75,-17.40"/>
    </edge>
    <edge id="r2c18.e" from="r2b17" to="r2b18" priority="-1">
        <lane id="r2c18.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="41.25,-20.60 43.75,-20.60"/>
    </edge>
    <edge id="r2c18.w" from="r2b18" to="r2b17" priority="-1">
        <lane id="r2c18.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="43.75,-17.40 41.25,-17.40"/>
    </edge>
    <edge id="r2c19.e" from="r2b18" to="r2b19" priority="-1">
        <lane id="r2c19.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="43.75,-20.60 46.25,-20.60"/>
    </edge>
    <edge id="r2c19.w" from="r2b19" to="r2b18" priority="-1">
        <lane id="r2c19.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="46.25,-17.40 43.75,-17.40"/>
    </edge>
    <edge id="r2c2.e" from="r2b1" to="r2b2" priority="-1">
        <lane id="r2c2.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="1.25,-20.60 3.75,-20.60"/>
    </edge>
    <edge id="r2c2.w" from="r2b2" to="r2b1" priority="-1">
        <lane id="r2c2.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="3.75,-17.40 1.25,-17.40"/>
    </edge>
    <edge id="r2c20.e" from="r2b19" to="r2b20" priority="-1">
        <lane id="r2c20.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="46.25,-20.60 48.75,-20.60"/>
    </edge>
    <edge id="r2c20.w" from="r2b20" to="r2b19" priority="-1">
        <lane id="r2c20.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="48.75,-17.40 46.25,-17.40"/>
    </edge>
    <edge id="r2c21.e" from="r2b20" to="r2b21" priority="-1">
        <lane id="r2c21.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="48.75,-20.60 51.25,-20.60"/>
    </edge>
    <edge id="r2c21.w" from="r2b21" to="r2b20" priority="-1">
        <lane id="r2c21.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="51.25,-17.40 48.75,-17.40"/>
    </edge>
    <edge id="r2c22.e" from="r2b21" to="r2b22" priority="-1">
        <lane id="r2c22.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="51.25,-20.60 53.75,-20.60"/>
    </edge>
    <edge id="r2c22.w" from="r2b22" to="r2b21" priority="-1">
        <lane id="r2c22.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="53.75,-17.40 51.25,-17.40"/>
    </edge>
    <edge id="r2c23.e" from="r2b22" to="r2b23" priority="-1">
        <lane id="r2c23.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="53.75,-20.60 56.25,-20.60"/>
    </edge>
    <edge id="r2c23.w" from="r2b23" to="r2b22" priority="-1">
        <lane id="r2c23.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="56.25,-17.40 53.75,-17.40"/>
    </edge>
    <edge id="r2c24.e" from="r2b23" to="r2b24" priority="-1">
        <lane id="r2c24.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="56.25,-20.60 58.75,-20.60"/>
    </edge>
    <edge id="r2c24.w" from="r2b24" to="r2b23" priority="-1">
        <lane id="r2c24.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="58.75,-17.40 56.25,-17.40"/>
    </edge>
    <edge id="r2c25.e" from="r2b24" to="r2b25" priority="-1">
        <lane id="r2c25.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="58.75,-20.60 61.25,-20.60"/>
    </edge>
    <edge id="r2c25.w" from="r2b25" to="r2b24" priority="-1">
        <lane id="r2c25.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="61.25,-17.40 58.75,-17.40"/>
    </edge>
    <edge id="r2c26.e" from="r2b25" to="r2b26" priority="-1">
        <lane id="r2c26.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="61.25,-20.60 63.75,-20.60"/>
    </edge>
    <edge id="r2c26.w" from="r2b26" to="r2b25" priority="-1">
        <lane id="r2c26.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="63.75,-17.40 61.25,-17.40"/>
    </edge>
    <edge id="r2c27-r2c26" from="r2c27" to="r2b26" priority="-1">
        <lane id="r2c27-r2c26_0" index="0" speed="13.89" length="4.80" width="3.20" shape="68.55,-17.40 63.75,-17.40"/>
    </edge>
    <edge id="r2c27.e" from="r2b26" to="r2c27" priority="-1">
        <lane id="r2c27.e_0" index="0" speed="13.89" length="4.80" width="3.20" shape="63.75,-20.60 68.55,-20.60"/>
    </edge>
    <edge id="r2c27.n" from="r3c27" to="r2c27" priority="-1">
        <lane id="r2c27.n_0" index="0" speed="13.89" length="4.60" width="3.20" shape="77.35,-30.80 77.35,-26.20"/>
    </edge>
    <edge id="r2c27.s" from="r1c27" to="r2c27" priority="-1">
        <lane id="r2c27.s_0" index="0" speed="13.89" length="8.60" width="3.20" shape="74.15,-3.20 74.15,-11.80"/>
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
    <edge id="r2c8.e" from="r2b7" to="r2b8" priority="-1">
        <lane id="r2c8.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="16.25,-20.60 18.75,-20.60"/>
    </edge>
    <edge id="r2c8.w" from="r2b8" to="r2b7" priority="-1">
        <lane id="r2c8.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="18.75,-17.40 16.25,-17.40"/>
    </edge>
    <edge id="r2c9.e" from="r2b8" to="r2b9" priority="-1">
        <lane id="r2c9.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="18.75,-20.60 21.25,-20.60"/>
    </edge>
    <edge id="r2c9.w" from="r2b9" to="r2b8" priority="-1">
        <lane id="r2c9.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="21.25,-17.40 18.75,-17.40"/>
    </edge>
    <edge id="r3c1-r3c2" from="r3c1" to="r3b1" priority="-1">
        <lane id="r3c1-r3c2_0" index="0" speed="13.89" length="4.80" width="3.20" shape="-3.55,-39.60 1.25,-39.60"/>
    </edge>
    <edge id="r3c1.n" from="r4c1" to="r3c1" priority="-1">
        <lane id="r3c1.n_0" index="0" speed="13.89" length="4.60" width="3.20" shape="-9.15,-49.80 -9.15,-45.20"/>
    </edge>
    <edge id="r3c1.s" from="r2c1" to="r3c1" priority="-1">
        <lane id="r3c1.s_0" index="0" speed="13.89" length="4.60" width="3.20" shape="-12.35,-26.20 -12.35,-30.80"/>
    </edge>
    <edge id="r3c1.w" from="r3b1" to="r3c1" priority="-1">
        <lane id="r3c1.w_0" index="0" speed="13.89" length="4.80" width="3.20" shape="1.25,-36.40 -3.55,-36.40"/>
    </edge>
    <edge id="r3c10.e" from="r3b9" to="r3b10" priority="-1">
        <lane id="r3c10.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="21.25,-39.60 23.75,-39.60"/>
    </edge>
    <edge id="r3c10.w" from="r3b10" to="r3b9" priority="-1">
        <lane id="r3c10.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="23.75,-36.40 21.25,-36.40"/>
    </edge>
    <edge id="r3c11.e" from="r3b10" to="r3b11" priority="-1">
        <lane id="r3c11.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="23.75,-39.60 26.25,-39.60"/>
    </edge>
    <edge id="r3c11.w" from="r3b11" to="r3b10" priority="-1">
        <lane id="r3c11.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="26.25,-36.40 23.75,-36.40"/>
    </edge>
    <edge id="r3c12.e" from="r3b11" to="r3b12" priority="-1">
        <lane id="r3c12.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="26.25,-39.60 28.75,-39.60"/>
    </edge>
    <edge id="r3c12.w" from="r3b12" to="r3b11" priority="-1">
        <lane id="r3c12.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="28.75,-36.40 26.25,-36.40"/>
    </edge>
    <edge id="r3c13.e" from="r3b12" to="r3b13" priority="-1">
        <lane id="r3c13.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="28.75,-39.60 31.25,-39.60"/>
    </edge>
    <edge id="r3c13.w" from="r3b13" to="r3b12" priority="-1">
        <lane id="r3c13.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="31.25,-36.40 28.75,-36.40"/>
    </edge>
    <edge id="r3c14.e" from="r3b13" to="r3b14" priority="-1">
        <lane id="r3c14.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="31.25,-39.60 33.75,-39.60"/>
    </edge>
    <edge id="r3c14.w" from="r3b14" to="r3b13" priority="-1">
        <lane id="r3c14.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="33.75,-36.40 31.25,-36.40"/>
    </edge>
    <edge id="r3c15.e" from="r3b14" to="r3b15" priority="-1">
        <lane id="r3c15.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="33.75,-39.60 36.25,-39.60"/>
    </edge>
    <edge id="r3c15.w" from="r3b15" to="r3b14" priority="-1">
        <lane id="r3c15.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="36.25,-36.40 33.75,-36.40"/>
    </edge>
    <edge id="r3c16.e" from="r3b15" to="r3b16" priority="-1">
        <lane id="r3c16.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="36.25,-39.60 38.75,-39.60"/>
    </edge>
    <edge id="r3c16.w" from="r3b16" to="r3b15" priority="-1">
        <lane id="r3c16.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="38.75,-36.40 36.25,-36.40"/>
    </edge>
    <edge id="r3c17.e" from="r3b16" to="r3b17" priority="-1">
        <lane id="r3c17.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="38.75,-39.60 41.25,-39.60"/>
    </edge>
    <edge id="r3c17.w" from="r3b17" to="r3b16" priority="-1">
        <lane id="r3c17.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="41.25,-36.40 38.75,-36.40"/>
    </edge>
    <edge id="r3c18.e" from="r3b17" to="r3b18" priority="-1">
        <lane id="r3c18.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="41.25,-39.60 43.75,-39.60"/>
    </edge>
    <edge id="r3c18.w" from="r3b18" to="r3b17" priority="-1">
        <lane id="r3c18.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="43.75,-36.40 41.25,-36.40"/>
    </edge>
    <edge id="r3c19.e" from="r3b18" to="r3b19" priority="-1">
        <lane id="r3c19.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="43.75,-39.60 46.25,-39.60"/>
    </edge>
    <edge id="r3c19.w" from="r3b19" to="r3b18" priority="-1">
        <lane id="r3c19.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="46.25,-36.40 43.75,-36.40"/>
    </edge>
    <edge id="r3c2.e" from="r3b1" to="r3b2" priority="-1">
        <lane id="r3c2.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="1.25,-39.60 3.75,-39.60"/>
    </edge>
    <edge id="r3c2.w" from="r3b2" to="r3b1" priority="-1">
        <lane id="r3c2.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="3.75,-36.40 1.25,-36.40"/>
    </edge>
    <edge id="r3c20.e" from="r3b19" to="r3b20" priority="-1">
        <lane id="r3c20.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="46.25,-39.60 48.75,-39.60"/>
    </edge>
    <edge id="r3c20.w" from="r3b20" to="r3b19" priority="-1">
        <lane id="r3c20.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="48.75,-36.40 46.25,-36.40"/>
    </edge>
    <edge id="r3c21.e" from="r3b20" to="r3b21" priority="-1">
        <lane id="r3c21.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="48.75,-39.60 51.25,-39.60"/>
    </edge>
    <edge id="r3c21.w" from="r3b21" to="r3b20" priority="-1">
        <lane id="r3c21.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="51.25,-36.40 48.75,-36.40"/>
    </edge>
    <edge id="r3c22.e" from="r3b21" to="r3b22" priority="-1">
        <lane id="r3c22.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="51.25,-39.60 53.75,-39.60"/>
    </edge>
    <edge id="r3c22.w" from="r3b22" to="r3b21" priority="-1">
        <lane id="r3c22.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="53.75,-36.40 51.25,-36.40"/>
    </edge>
    <edge id="r3c23.e" from="r3b22" to="r3b23" priority="-1">
        <lane id="r3c23.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="53.75,-39.60 56.25,-39.60"/>
    </edge>
    <edge id="r3c23.w" from="r3b23" to="r3b22" priority="-1">
        <lane id="r3c23.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="56.25,-36.40 53.75,-36.40"/>
    </edge>
    <edge id="r3c24.e" from="r3b23" to="r3b24" priority="-1">
        <lane id="r3c24.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="56.25,-39.60 58.75,-39.60"/>
    </edge>
    <edge id="r3c24.w" from="r3b24" to="r3b23" priority="-1">
        <lane id="r3c24.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="58.75,-36.40 56.25,-36.40"/>
    </edge>
    <edge id="r3c25.e" from="r3b24" to="r3b25" priority="-1">
        <lane id="r3c25.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="58.75,-39.60 61.25,-39.60"/>
    </edge>
    <edge id="r3c25.w" from="r3b25" to="r3b24" priority="-1">
        <lane id="r3c25.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="61.25,-36.40 58.75,-36.40"/>
    </edge>
    <edge id="r3c26.e" from="r3b25" to="r3b26" priority="-1">
        <lane id="r3c26.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="61.25,-39.60 63.75,-39.60"/>
    </edge>
    <edge id="r3c26.w" from="r3b26" to="r3b25" priority="-1">
        <lane id="r3c26.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="63.75,-36.40 61.25,-36.40"/>
    </edge>
    <edge id="r3c27-r3c26" from="r3c27" to="r3b26" priority="-1">
        <lane id="r3c27-r3c26_0" index="0" speed="13.89" length="4.80" width="3.20" shape="68.55,-36.40 63.75,-36.40"/>
    </edge>
    <edge id="r3c27.e" from="r3b26" to="r3c27" priority="-1">
        <lane id="r3c27.e_0" index="0" speed="13.89" length="4.80" width="3.20" shape="63.75,-39.60 68.55,-39.60"/>
    </edge>
    <edge id="r3c27.n" from="r4c27" to="r3c27" priority="-1">
        <lane id="r3c27.n_0" index="0" speed="13.89" length="4.60" width="3.20" shape="77.35,-49.80 77.35,-45.20"/>
    </edge>
    <edge id="r3c27.s" from="r2c27" to="r3c27" priority="-1">
        <lane id="r3c27.s_0" index="0" speed="13.89" length="4.60" width="3.20" shape="74.15,-26.20 74.15,-30.80"/>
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
    <edge id="r3c8.e" from="r3b7" to="r3b8" priority="-1">
        <lane id="r3c8.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="16.25,-39.60 18.75,-39.60"/>
    </edge>
    <edge id="r3c8.w" from="r3b8" to="r3b7" priority="-1">
        <lane id="r3c8.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="18.75,-36.40 16.25,-36.40"/>
    </edge>
    <edge id="r3c9.e" from="r3b8" to="r3b9" priority="-1">
        <lane id="r3c9.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="18.75,-39.60 21.25,-39.60"/>
    </edge>
    <edge id="r3c9.w" from="r3b9" to="r3b8" priority="-1">
        <lane id="r3c9.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="21.25,-36.40 18.75,-36.40"/>
    </edge>
    <edge id="r4c1-r4c2" from="r4c1" to="r4b1" priority="-1">
        <lane id="r4c1-r4c2_0" index="0" speed="13.89" length="4.80" width="3.20" shape="-3.55,-58.60 1.25,-58.60"/>
    </edge>
    <edge id="r4c1.n" from="r5c1" to="r4c1" priority="-1">
        <lane id="r4c1.n_0" index="0" speed="13.89" length="4.60" width="3.20" shape="-9.15,-68.80 -9.15,-64.20"/>
    </edge>
    <edge id="r4c1.s" from="r3c1" to="r4c1" priority="-1">
        <lane id="r4c1.s_0" index="0" speed="13.89" length="4.60" width="3.20" shape="-12.35,-45.20 -12.35,-49.80"/>
    </edge>
    <edge id="r4c1.w" from="r4b1" to="r4c1" priority="-1">
        <lane id="r4c1.w_0" index="0" speed="13.89" length="4.80" width="3.20" shape="1.25,-55.40 -3.55,-55.40"/>
    </edge>
    <edge id="r4c10.e" from="r4b9" to="r4b10" priority="-1">
        <lane id="r4c10.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="21.25,-58.60 23.75,-58.60"/>
    </edge>
    <edge id="r4c10.w" from="r4b10" to="r4b9" priority="-1">
        <lane id="r4c10.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="23.75,-55.40 21.25,-55.40"/>
    </edge>
    <edge id="r4c11.e" from="r4b10" to="r4b11" priority="-1">
        <lane id="r4c11.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="23.75,-58.60 26.25,-58.60"/>
    </edge>
    <edge id="r4c11.w" from="r4b11" to="r4b10" priority="-1">
        <lane id="r4c11.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="26.25,-55.40 23.75,-55.40"/>
    </edge>
    <edge id="r4c12.e" from="r4b11" to="r4b12" priority="-1">
        <lane id="r4c12.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="26.25,-58.60 28.75,-58.60"/>
    </edge>
    <edge id="r4c12.w" from="r4b12" to="r4b11" priority="-1">
        <lane id="r4c12.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="28.75,-55.40 26.25,-55.40"/>
    </edge>
    <edge id="r4c13.e" from="r4b12" to="r4b13" priority="-1">
        <lane id="r4c13.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="28.75,-58.60 31.25,-58.60"/>
    </edge>
    <edge id="r4c13.w" from="r4b13" to="r4b12" priority="-1">
        <lane id="r4c13.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="31.25,-55.40 28.75,-55.40"/>
    </edge>
    <edge id="r4c14.e" from="r4b13" to="r4b14" priority="-1">
        <lane id="r4c14.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="31.25,-58.60 33.75,-58.60"/>
    </edge>
    <edge id="r4c14.w" from="r4b14" to="r4b13" priority="-1">
        <lane id="r4c14.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="33.75,-55.40 31.25,-55.40"/>
    </edge>
    <edge id="r4c15.e" from="r4b14" to="r4b15" priority="-1">
        <lane id="r4c15.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="33.75,-58.60 36.25,-58.60"/>
    </edge>
    <edge id="r4c15.w" from="r4b15" to="r4b14" priority="-1">
        <lane id="r4c15.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="36.25,-55.40 33.75,-55.40"/>
    </edge>
    <edge id="r4c16.e" from="r4b15" to="r4b16" priority="-1">
        <lane id="r4c16.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="36.25,-58.60 38.75,-58.60"/>
    </edge>
    <edge id="r4c16.w" from="r4b16" to="r4b15" priority="-1">
        <lane id="r4c16.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="38.75,-55.40 36.25,-55.40"/>
    </edge>
    <edge id="r4c17.e" from="r4b16" to="r4b17" priority="-1">
        <lane id="r4c17.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="38.75,-58.60 41.25,-58.60"/>
    </edge>
    <edge id="r4c17.w" from="r4b17" to="r4b16" priority="-1">
        <lane id="r4c17.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="41.25,-55.40 38.75,-55.40"/>
    </edge>
    <edge id="r4c18.e" from="r4b17" to="r4b18" priority="-1">
        <lane id="r4c18.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="41.25,-58.60 43.75,-58.60"/>
    </edge>
    <edge id="r4c18.w" from="r4b18" to="r4b17" priority="-1">
        <lane id="r4c18.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="43.75,-55.40 41.25,-55.40"/>
    </edge>
    <edge id="r4c19.e" from="r4b18" to="r4b19" priority="-1">
        <lane id="r4c19.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="43.75,-58.60 46.25,-58.60"/>
    </edge>
    <edge id="r4c19.w" from="r4b19" to="r4b18" priority="-1">
        <lane id="r4c19.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="46.25,-55.40 43.75,-55.40"/>
    </edge>
    <edge id="r4c2.e" from="r4b1" to="r4b2" priority="-1">
        <lane id="r4c2.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="1.25,-58.60 3.75,-58.60"/>
    </edge>
    <edge id="r4c2.w" from="r4b2" to="r4b1" priority="-1">
        <lane id="r4c2.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="3.75,-55.40 1.25,-55.40"/>
    </edge>
    <edge id="r4c20.e" from="r4b19" to="r4b20" priority="-1">
        <lane id="r4c20.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="46.25,-58.60 48.75,-58.60"/>
    </edge>
    <edge id="r4c20.w" from="r4b20" to="r4b19" priority="-1">
        <lane id="r4c20.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="48.75,-55.40 46.25,-55.40"/>
    </edge>
    <edge id="r4c21.e" from="r4b20" to="r4b21" priority="-1">
        <lane id="r4c21.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="48.75,-58.60 51.25,-58.60"/>
    </edge>
    <edge id="r4c21.w" from="r4b21" to="r4b20" priority="-1">
        <lane id="r4c21.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="51.25,-55.40 48.75,-55.40"/>
    </edge>
    <edge id="r4c22.e" from="r4b21" to="r4b22" priority="-1">
        <lane id="r4c22.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="51.25,-58.60 53.75,-58.60"/>
    </edge>
    <edge id="r4c22.w" from="r4b22" to="r4b21" priority="-1">
        <lane id="r4c22.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="53.75,-55.40 51.25,-55.40"/>
    </edge>
    <edge id="r4c23.e" from="r4b22" to="r4b23" priority="-1">
        <lane id="r4c23.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="53.75,-58.60 56.25,-58.60"/>
    </edge>
    <edge id="r4c23.w" from="r4b23" to="r4b22" priority="-1">
        <lane id="r4c23.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="56.25,-55.40 53.75,-55.40"/>
    </edge>
    <edge id="r4c24.e" from="r4b23" to="r4b24" priority="-1">
        <lane id="r4c24.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="56.25,-58.60 58.75,-58.60"/>
    </edge>
    <edge id="r4c24.w" from="r4b24" to="r4b23" priority="-1">
        <lane id="r4c24.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="58.75,-55.40 56.25,-55.40"/>
    </edge>
    <edge id="r4c25.e" from="r4b24" to="r4b25" priority="-1">
        <lane id="r4c25.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="58.75,-58.60 61.25,-58.60"/>
    </edge>
    <edge id="r4c25.w" from="r4b25" to="r4b24" priority="-1">
        <lane id="r4c25.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="61.25,-55.40 58.75,-55.40"/>
    </edge>
    <edge id="r4c26.e" from="r4b25" to="r4b26" priority="-1">
        <lane id="r4c26.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="61.25,-58.60 63.75,-58.60"/>
    </edge>
    <edge id="r4c26.w" from="r4b26" to="r4b25" priority="-1">
        <lane id="r4c26.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="63.75,-55.40 61.25,-55.40"/>
    </edge>
    <edge id="r4c27-r4c26" from="r4c27" to="r4b26" priority="-1">
        <lane id="r4c27-r4c26_0" index="0" speed="13.89" length="4.80" width="3.20" shape="68.55,-55.40 63.75,-55.40"/>
    </edge>
    <edge id="r4c27.e" from="r4b26" to="r4c27" priority="-1">
        <lane id="r4c27.e_0" index="0" speed="13.89" length="4.80" width="3.20" shape="63.75,-58.60 68.55,-58.60"/>
    </edge>
    <edge id="r4c27.n" from="r5c27" to="r4c27" priority="-1">
        <lane id="r4c27.n_0" index="0" speed="13.89" length="4.60" width="3.20" shape="77.35,-68.80 77.35,-64.20"/>
    </edge>
    <edge id="r4c27.s" from="r3c27" to="r4c27" priority="-1">
        <lane id="r4c27.s_0" index="0" speed="13.89" length="4.60" width="3.20" shape="74.15,-45.20 74.15,-49.80"/>
    </edge>
    <edge id="r4c3.e" from="r4b2" to="r4b3" priority="-1">
        <lane id="r4c3.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="3.75,-58.60 6.25,-58.60"/>
    </edge>
    <edge id="r4c3.w" from="r4b3" to="r4b2" priority="-1">
        <lane id="r4c3.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="6.25,-55.40 3.75,-55.40"/>
    </edge>
    <edge id="r4c4.e" from="r4b3" to="r4b4" priority="-1">
        <lane id="r4c4.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="6.25,-58.60 8.75,-58.60"/>
    </edge>
    <edge id="r4c4.w" from="r4b4" to="r4b3" priority="-1">
        <lane id="r4c4.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="8.75,-55.40 6.25,-55.40"/>
    </edge>
    <edge id="r4c5.e" from="r4b4" to="r4b5" priority="-1">
        <lane id="r4c5.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="8.75,-58.60 11.25,-58.60"/>
    </edge>
    <edge id="r4c5.w" from="r4b5" to="r4b4" priority="-1">
        <lane id="r4c5.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="11.25,-55.40 8.75,-55.40"/>
    </edge>
    <edge id="r4c6.e" from="r4b5" to="r4b6" priority="-1">
        <lane id="r4c6.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="11.25,-58.60 13.75,-58.60"/>
    </edge>
    <edge id="r4c6.w" from="r4b6" to="r4b5" priority="-1">
        <lane id="r4c6.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="13.75,-55.40 11.25,-55.40"/>
    </edge>
    <edge id="r4c7.e" from="r4b6" to="r4b7" priority="-1">
        <lane id="r4c7.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="13.75,-58.60 16.25,-58.60"/>
    </edge>
    <edge id="r4c7.w" from="r4b7" to="r4b6" priority="-1">
        <lane id="r4c7.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="16.25,-55.40 13.75,-55.40"/>
    </edge>
    <edge id="r4c8.e" from="r4b7" to="r4b8" priority="-1">
        <lane id="r4c8.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="16.25,-58.60 18.75,-58.60"/>
    </edge>
    <edge id="r4c8.w" from="r4b8" to="r4b7" priority="-1">
        <lane id="r4c8.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="18.75,-55.40 16.25,-55.40"/>
    </edge>
    <edge id="r4c9.e" from="r4b8" to="r4b9" priority="-1">
        <lane id="r4c9.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="18.75,-58.60 21.25,-58.60"/>
    </edge>
    <edge id="r4c9.w" from="r4b9" to="r4b8" priority="-1">
        <lane id="r4c9.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="21.25,-55.40 18.75,-55.40"/>
    </edge>
    <edge id="r5c1-r5c2" from="r5c1" to="r5b1" priority="-1">
        <lane id="r5c1-r5c2_0" index="0" speed="13.89" length="4.80" width="3.20" shape="-3.55,-77.60 1.25,-77.60"/>
    </edge>
    <edge id="r5c1.n" from="r6c1" to="r5c1" priority="-1">
        <lane id="r5c1.n_0" index="0" speed="13.89" length="8.60" width="3.20" shape="-9.15,-91.80 -9.15,-83.20"/>
    </edge>
    <edge id="r5c1.s" from="r4c1" to="r5c1" priority="-1">
        <lane id="r5c1.s_0" index="0" speed="13.89" length="4.60" width="3.20" shape="-12.35,-64.20 -12.35,-68.80"/>
    </edge>
    <edge id="r5c1.w" from="r5b1" to="r5c1" priority="-1">
        <lane id="r5c1.w_0" index="0" speed="13.89" length="4.80" width="3.20" shape="1.25,-74.40 -3.55,-74.40"/>
    </edge>
    <edge id="r5c10.e" from="r5b9" to="r5b10" priority="-1">
        <lane id="r5c10.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="21.25,-77.60 23.75,-77.60"/>
    </edge>
    <edge id="r5c10.w" from="r5b10" to="r5b9" priority="-1">
        <lane id="r5c10.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="23.75,-74.40 21.25,-74.40"/>
    </edge>
    <edge id="r5c11.e" from="r5b10" to="r5b11" priority="-1">
        <lane id="r5c11.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="23.75,-77.60 26.25,-77.60"/>
    </edge>
    <edge id="r5c11.w" from="r5b11" to="r5b10" priority="-1">
        <lane id="r5c11.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="26.25,-74.40 23.75,-74.40"/>
    </edge>
    <edge id="r5c12.e" from="r5b11" to="r5b12" priority="-1">
        <lane id="r5c12.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="26.25,-77.60 28.75,-77.60"/>
    </edge>
    <edge id="r5c12.w" from="r5b12" to="r5b11" priority="-1">
        <lane id="r5c12.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="28.75,-74.40 26.25,-74.40"/>
    </edge>
    <edge id="r5c13.e" from="r5b12" to="r5b13" priority="-1">
        <lane id="r5c13.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="28.75,-77.60 31.25,-77.60"/>
    </edge>
    <edge id="r5c13.w" from="r5b13" to="r5b12" priority="-1">
        <lane id="r5c13.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="31.25,-74.40 28.75,-74.40"/>
    </edge>
    <edge id="r5c14.e" from="r5b13" to="r5b14" priority="-1">
        <lane id="r5c14.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="31.25,-77.60 33.75,-77.60"/>
    </edge>
    <edge id="r5c14.w" from="r5b14" to="r5b13" priority="-1">
        <lane id="r5c14.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="33.75,-74.40 31.25,-74.40"/>
    </edge>
    <edge id="r5c15.e" from="r5b14" to="r5b15" priority="-1">
        <lane id="r5c15.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="33.75,-77.60 36.25,-77.60"/>
    </edge>
    <edge id="r5c15.w" from="r5b15" to="r5b14" priority="-1">
        <lane id="r5c15.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="36.25,-74.40 33.75,-74.40"/>
    </edge>
    <edge id="r5c16.e" from="r5b15" to="r5b16" priority="-1">
        <lane id="r5c16.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="36.25,-77.60 38.75,-77.60"/>
    </edge>
    <edge id="r5c16.w" from="r5b16" to="r5b15" priority="-1">
        <lane id="r5c16.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="38.75,-74.40 36.25,-74.40"/>
    </edge>
    <edge id="r5c17.e" from="r5b16" to="r5b17" priority="-1">
        <lane id="r5c17.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="38.75,-77.60 41.25,-77.60"/>
    </edge>
    <edge id="r5c17.w" from="r5b17" to="r5b16" priority="-1">
        <lane id="r5c17.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="41.25,-74.40 38.75,-74.40"/>
    </edge>
    <edge id="r5c18.e" from="r5b17" to="r5b18" priority="-1">
        <lane id="r5c18.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="41.25,-77.60 43.75,-77.60"/>
    </edge>
    <edge id="r5c18.w" from="r5b18" to="r5b17" priority="-1">
        <lane id="r5c18.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="43.75,-74.40 41.25,-74.40"/>
    </edge>
    <edge id="r5c19.e" from="r5b18" to="r5b19" priority="-1">
        <lane id="r5c19.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="43.75,-77.60 46.25,-77.60"/>
    </edge>
    <edge id="r5c19.w" from="r5b19" to="r5b18" priority="-1">
        <lane id="r5c19.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="46.25,-74.40 43.75,-74.40"/>
    </edge>
    <edge id="r5c2.e" from="r5b1" to="r5b2" priority="-1">
        <lane id="r5c2.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="1.25,-77.60 3.75,-77.60"/>
    </edge>
    <edge id="r5c2.w" from="r5b2" to="r5b1" priority="-1">
        <lane id="r5c2.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="3.75,-74.40 1.25,-74.40"/>
    </edge>
    <edge id="r5c20.e" from="r5b19" to="r5b20" priority="-1">
        <lane id="r5c20.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="46.25,-77.60 48.75,-77.60"/>
    </edge>
    <edge id="r5c20.w" from="r5b20" to="r5b19" priority="-1">
        <lane id="r5c20.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="48.75,-74.40 46.25,-74.40"/>
    </edge>
    <edge id="r5c21.e" from="r5b20" to="r5b21" priority="-1">
        <lane id="r5c21.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="48.75,-77.60 51.25,-77.60"/>
    </edge>
    <edge id="r5c21.w" from="r5b21" to="r5b20" priority="-1">
        <lane id="r5c21.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="51.25,-74.40 48.75,-74.40"/>
    </edge>
    <edge id="r5c22.e" from="r5b21" to="r5b22" priority="-1">
        <lane id="r5c22.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="51.25,-77.60 53.75,-77.60"/>
    </edge>
    <edge id="r5c22.w" from="r5b22" to="r5b21" priority="-1">
        <lane id="r5c22.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="53.75,-74.40 51.25,-74.40"/>
    </edge>
    <edge id="r5c23.e" from="r5b22" to="r5b23" priority="-1">
        <lane id="r5c23.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="53.75,-77.60 56.25,-77.60"/>
    </edge>
    <edge id="r5c23.w" from="r5b23" to="r5b22" priority="-1">
        <lane id="r5c23.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="56.25,-74.40 53.75,-74.40"/>
    </edge>
    <edge id="r5c24.e" from="r5b23" to="r5b24" priority="-1">
        <lane id="r5c24.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="56.25,-77.60 58.75,-77.60"/>
    </edge>
    <edge id="r5c24.w" from="r5b24" to="r5b23" priority="-1">
        <lane id="r5c24.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="58.75,-74.40 56.25,-74.40"/>
    </edge>
    <edge id="r5c25.e" from="r5b24" to="r5b25" priority="-1">
        <lane id="r5c25.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="58.75,-77.60 61.25,-77.60"/>
    </edge>
    <edge id="r5c25.w" from="r5b25" to="r5b24" priority="-1">
        <lane id="r5c25.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="61.25,-74.40 58.75,-74.40"/>
    </edge>
    <edge id="r5c26.e" from="r5b25" to="r5b26" priority="-1">
        <lane id="r5c26.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="61.25,-77.60 63.75,-77.60"/>
    </edge>
    <edge id="r5c26.w" from="r5b26" to="r5b25" priority="-1">
        <lane id="r5c26.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="63.75,-74.40 61.25,-74.40"/>
    </edge>
    <edge id="r5c27-r5c26" from="r5c27" to="r5b26" priority="-1">
        <lane id="r5c27-r5c26_0" index="0" speed="13.89" length="4.80" width="3.20" shape="68.55,-74.40 63.75,-74.40"/>
    </edge>
    <edge id="r5c27.e" from="r5b26" to="r5c27" priority="-1">
        <lane id="r5c27.e_0" index="0" speed="13.89" length="4.80" width="3.20" shape="63.75,-77.60 68.55,-77.60"/>
    </edge>
    <edge id="r5c27.n" from="r6c27" to="r5c27" priority="-1">
        <lane id="r5c27.n_0" index="0" speed="13.89" length="4.60" width="3.20" shape="77.35,-87.80 77.35,-83.20"/>
    </edge>
    <edge id="r5c27.s" from="r4c27" to="r5c27" priority="-1">
        <lane id="r5c27.s_0" index="0" speed="13.89" length="4.60" width="3.20" shape="74.15,-64.20 74.15,-68.80"/>
    </edge>
    <edge id="r5c3.e" from="r5b2" to="r5b3" priority="-1">
        <lane id="r5c3.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="3.75,-77.60 6.25,-77.60"/>
    </edge>
    <edge id="r5c3.w" from="r5b3" to="r5b2" priority="-1">
        <lane id="r5c3.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="6.25,-74.40 3.75,-74.40"/>
    </edge>
    <edge id="r5c4.e" from="r5b3" to="r5b4" priority="-1">
        <lane id="r5c4.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="6.25,-77.60 8.75,-77.60"/>
    </edge>
    <edge id="r5c4.w" from="r5b4" to="r5b3" priority="-1">
        <lane id="r5c4.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="8.75,-74.40 6.25,-74.40"/>
    </edge>
    <edge id="r5c5.e" from="r5b4" to="r5b5" priority="-1">
        <lane id="r5c5.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="8.75,-77.60 11.25,-77.60"/>
    </edge>
    <edge id="r5c5.w" from="r5b5" to="r5b4" priority="-1">
        <lane id="r5c5.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="11.25,-74.40 8.75,-74.40"/>
    </edge>
    <edge id="r5c6.e" from="r5b5" to="r5b6" priority="-1">
        <lane id="r5c6.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="11.25,-77.60 13.75,-77.60"/>
    </edge>
    <edge id="r5c6.w" from="r5b6" to="r5b5" priority="-1">
        <lane id="r5c6.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="13.75,-74.40 11.25,-74.40"/>
    </edge>
    <edge id="r5c7.e" from="r5b6" to="r5b7" priority="-1">
        <lane id="r5c7.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="13.75,-77.60 16.25,-77.60"/>
    </edge>
    <edge id="r5c7.w" from="r5b7" to="r5b6" priority="-1">
        <lane id="r5c7.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="16.25,-74.40 13.75,-74.40"/>
    </edge>
    <edge id="r5c8.e" from="r5b7" to="r5b8" priority="-1">
        <lane id="r5c8.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="16.25,-77.60 18.75,-77.60"/>
    </edge>
    <edge id="r5c8.w" from="r5b8" to="r5b7" priority="-1">
        <lane id="r5c8.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="18.75,-74.40 16.25,-74.40"/>
    </edge>
    <edge id="r5c9.e" from="r5b8" to="r5b9" priority="-1">
        <lane id="r5c9.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="18.75,-77.60 21.25,-77.60"/>
    </edge>
    <edge id="r5c9.w" from="r5b9" to="r5b8" priority="-1">
        <lane id="r5c9.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="21.25,-74.40 18.75,-74.40"/>
    </edge>
    <edge id="r6c1-r6c2" from="r6c1" to="r6b1" priority="-1">
        <lane id="r6c1-r6c2_0" index="0" speed="13.89" length="8.80" width="3.20" shape="-7.55,-96.60 1.25,-96.60"/>
    </edge>
    <edge id="r6c1.s" from="r5c1" to="r6c1" priority="-1">
        <lane id="r6c1.s_0" index="0" speed="13.89" length="8.60" width="3.20" shape="-12.35,-83.20 -12.35,-91.80"/>
    </edge>
    <edge id="r6c1.w" from="r6b1" to="r6c1" priority="-1">
        <lane id="r6c1.w_0" index="0" speed="13.89" length="8.80" width="3.20" shape="1.25,-93.40 -7.55,-93.40"/>
    </edge>
    <edge id="r6c10.e" from="r6b9" to="r6b10" priority="-1">
        <lane id="r6c10.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="21.25,-96.60 23.75,-96.60"/>
    </edge>
    <edge id="r6c10.w" from="r6b10" to="r6b9" priority="-1">
        <lane id="r6c10.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="23.75,-93.40 21.25,-93.40"/>
    </edge>
    <edge id="r6c11.e" from="r6b10" to="r6b11" priority="-1">
        <lane id="r6c11.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="23.75,-96.60 26.25,-96.60"/>
    </edge>
    <edge id="r6c11.w" from="r6b11" to="r6b10" priority="-1">
        <lane id="r6c11.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="26.25,-93.40 23.75,-93.40"/>
    </edge>
    <edge id="r6c12.e" from="r6b11" to="r6b12" priority="-1">
        <lane id="r6c12.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="26.25,-96.60 28.75,-96.60"/>
    </edge>
    <edge id="r6c12.w" from="r6b12" to="r6b11" priority="-1">
        <lane id="r6c12.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="28.75,-93.40 26.25,-93.40"/>
    </edge>
    <edge id="r6c13.e" from="r6b12" to="r6b13" priority="-1">
        <lane id="r6c13.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="28.75,-96.60 31.25,-96.60"/>
    </edge>
    <edge id="r6c13.w" from="r6b13" to="r6b12" priority="-1">
        <lane id="r6c13.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="31.25,-93.40 28.75,-93.40"/>
    </edge>
    <edge id="r6c14.e" from="r6b13" to="r6b14" priority="-1">
        <lane id="r6c14.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="31.25,-96.60 33.75,-96.60"/>
    </edge>
    <edge id="r6c14.w" from="r6b14" to="r6b13" priority="-1">
        <lane id="r6c14.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="33.75,-93.40 31.25,-93.40"/>
    </edge>
    <edge id="r6c15.e" from="r6b14" to="r6b15" priority="-1">
        <lane id="r6c15.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="33.75,-96.60 36.25,-96.60"/>
    </edge>
    <edge id="r6c15.w" from="r6b15" to="r6b14" priority="-1">
        <lane id="r6c15.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="36.25,-93.40 33.75,-93.40"/>
    </edge>
    <edge id="r6c16.e" from="r6b15" to="r6b16" priority="-1">
        <lane id="r6c16.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="36.25,-96.60 38.75,-96.60"/>
    </edge>
    <edge id="r6c16.w" from="r6b16" to="r6b15" priority="-1">
        <lane id="r6c16.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="38.75,-93.40 36.25,-93.40"/>
    </edge>
    <edge id="r6c17.e" from="r6b16" to="r6b17" priority="-1">
        <lane id="r6c17.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="38.75,-96.60 41.25,-96.60"/>
    </edge>
    <edge id="r6c17.w" from="r6b17" to="r6b16" priority="-1">
        <lane id="r6c17.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="41.25,-93.40 38.75,-93.40"/>
    </edge>
    <edge id="r6c18.e" from="r6b17" to="r6b18" priority="-1">
        <lane id="r6c18.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="41.25,-96.60 43.75,-96.60"/>
    </edge>
    <edge id="r6c18.w" from="r6b18" to="r6b17" priority="-1">
        <lane id="r6c18.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="43.75,-93.40 41.25,-93.40"/>
    </edge>
    <edge id="r6c19.e" from="r6b18" to="r6b19" priority="-1">
        <lane id="r6c19.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="43.75,-96.60 46.25,-96.60"/>
    </edge>
    <edge id="r6c19.w" from="r6b19" to="r6b18" priority="-1">
        <lane id="r6c19.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="46.25,-93.40 43.75,-93.40"/>
    </edge>
    <edge id="r6c2.e" from="r6b1" to="r6b2" priority="-1">
        <lane id="r6c2.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="1.25,-96.60 3.75,-96.60"/>
    </edge>
    <edge id="r6c2.w" from="r6b2" to="r6b1" priority="-1">
        <lane id="r6c2.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="3.75,-93.40 1.25,-93.40"/>
    </edge>
    <edge id="r6c20.e" from="r6b19" to="r6b20" priority="-1">
        <lane id="r6c20.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="46.25,-96.60 48.75,-96.60"/>
    </edge>
    <edge id="r6c20.w" from="r6b20" to="r6b19" priority="-1">
        <lane id="r6c20.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="48.75,-93.40 46.25,-93.40"/>
    </edge>
    <edge id="r6c21.e" from="r6b20" to="r6b21" priority="-1">
        <lane id="r6c21.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="48.75,-96.60 51.25,-96.60"/>
    </edge>
    <edge id="r6c21.w" from="r6b21" to="r6b20" priority="-1">
        <lane id="r6c21.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="51.25,-93.40 48.75,-93.40"/>
    </edge>
    <edge id="r6c22.e" from="r6b21" to="r6b22" priority="-1">
        <lane id="r6c22.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="51.25,-96.60 53.75,-96.60"/>
    </edge>
    <edge id="r6c22.w" from="r6b22" to="r6b21" priority="-1">
        <lane id="r6c22.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="53.75,-93.40 51.25,-93.40"/>
    </edge>
    <edge id="r6c23.e" from="r6b22" to="r6b23" priority="-1">
        <lane id="r6c23.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="53.75,-96.60 56.25,-96.60"/>
    </edge>
    <edge id="r6c23.w" from="r6b23" to="r6b22" priority="-1">
        <lane id="r6c23.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="56.25,-93.40 53.75,-93.40"/>
    </edge>
    <edge id="r6c24.e" from="r6b23" to="r6b24" priority="-1">
        <lane id="r6c24.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="56.25,-96.60 58.75,-96.60"/>
    </edge>
    <edge id="r6c24.w" from="r6b24" to="r6b23" priority="-1">
        <lane id="r6c24.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="58.75,-93.40 56.25,-93.40"/>
    </edge>
    <edge id="r6c25.e" from="r6b24" to="r6b25" priority="-1">
        <lane id="r6c25.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="58.75,-96.60 61.25,-96.60"/>
    </edge>
    <edge id="r6c25.w" from="r6b25" to="r6b24" priority="-1">
        <lane id="r6c25.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="61.25,-93.40 58.75,-93.40"/>
    </edge>
    <edge id="r6c26.e" from="r6b25" to="r6b26" priority="-1">
        <lane id="r6c26.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="61.25,-96.60 63.75,-96.60"/>
    </edge>
    <edge id="r6c26.w" from="r6b26" to="r6b25" priority="-1">
        <lane id="r6c26.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="63.75,-93.40 61.25,-93.40"/>
    </edge>
    <edge id="r6c27-r6c26" from="r6c27" to="r6b26" priority="-1">
        <lane id="r6c27-r6c26_0" index="0" speed="13.89" length="4.80" width="3.20" shape="68.55,-93.40 63.75,-93.40"/>
    </edge>
    <edge id="r6c27.e" from="r6b26" to="r6c27" priority="-1">
        <lane id="r6c27.e_0" index="0" speed="13.89" length="4.80" width="3.20" shape="63.75,-96.60 68.55,-96.60"/>
    </edge>
    <edge id="r6c27.s" from="r5c27" to="r6c27" priority="-1">
        <lane id="r6c27.s_0" index="0" speed="13.89" length="4.60" width="3.20" shape="74.15,-83.20 74.15,-87.80"/>
    </edge>
    <edge id="r6c27.w" from="gate" to="r6c27" priority="-1">
        <lane id="r6c27.w_0" index="0" speed="13.89" length="4.80" width="3.20" shape="87.75,-93.40 82.95,-93.40"/>
    </edge>
    <edge id="r6c3.e" from="r6b2" to="r6b3" priority="-1">
        <lane id="r6c3.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="3.75,-96.60 6.25,-96.60"/>
    </edge>
    <edge id="r6c3.w" from="r6b3" to="r6b2" priority="-1">
        <lane id="r6c3.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="6.25,-93.40 3.75,-93.40"/>
    </edge>
    <edge id="r6c4.e" from="r6b3" to="r6b4" priority="-1">
        <lane id="r6c4.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="6.25,-96.60 8.75,-96.60"/>
    </edge>
    <edge id="r6c4.w" from="r6b4" to="r6b3" priority="-1">
        <lane id="r6c4.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="8.75,-93.40 6.25,-93.40"/>
    </edge>
    <edge id="r6c5.e" from="r6b4" to="r6b5" priority="-1">
        <lane id="r6c5.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="8.75,-96.60 11.25,-96.60"/>
    </edge>
    <edge id="r6c5.w" from="r6b5" to="r6b4" priority="-1">
        <lane id="r6c5.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="11.25,-93.40 8.75,-93.40"/>
    </edge>
    <edge id="r6c6.e" from="r6b5" to="r6b6" priority="-1">
        <lane id="r6c6.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="11.25,-96.60 13.75,-96.60"/>
    </edge>
    <edge id="r6c6.w" from="r6b6" to="r6b5" priority="-1">
        <lane id="r6c6.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="13.75,-93.40 11.25,-93.40"/>
    </edge>
    <edge id="r6c7.e" from="r6b6" to="r6b7" priority="-1">
        <lane id="r6c7.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="13.75,-96.60 16.25,-96.60"/>
    </edge>
    <edge id="r6c7.w" from="r6b7" to="r6b6" priority="-1">
        <lane id="r6c7.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="16.25,-93.40 13.75,-93.40"/>
    </edge>
    <edge id="r6c8.e" from="r6b7" to="r6b8" priority="-1">
        <lane id="r6c8.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="16.25,-96.60 18.75,-96.60"/>
    </edge>
    <edge id="r6c8.w" from="r6b8" to="r6b7" priority="-1">
        <lane id="r6c8.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="18.75,-93.40 16.25,-93.40"/>
    </edge>
    <edge id="r6c9.e" from="r6b8" to="r6b9" priority="-1">
        <lane id="r6c9.e_0" index="0" speed="13.89" length="2.50" width="3.20" shape="18.75,-96.60 21.25,-96.60"/>
    </edge>
    <edge id="r6c9.w" from="r6b9" to="r6b8" priority="-1">
        <lane id="r6c9.w_0" index="0" speed="13.89" length="2.50" width="3.20" shape="21.25,-93.40 18.75,-93.40"/>
    </edge>

    <junction id="gate" type="priority" x="87.75" y="-95.00" incLanes="entrance_0 exit_0" intLanes=":gate_0_0 :gate_1_0" shape="87.75,-91.80 87.75,-98.20 87.75,-91.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="outside" type="dead_end" x="107.75" y="-95.00" incLanes="leave_0" intLanes="" shape="107.75,-95.00 107.75,-98.20 107.75,-95.00"/>
    <junction id="r1b1" type="priority" x="1.25" y="0.00" incLanes="r1c2.w_0 r1c1-r1c2_0" intLanes=":r1b1_0_0 :r1b1_1_0" shape="1.25,3.20 1.25,-3.20 1.25,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b10" type="priority" x="23.75" y="0.00" incLanes="r1c11.w_0 r1c10.e_0" intLanes=":r1b10_0_0 :r1b10_1_0" shape="23.75,3.20 23.75,-3.20 23.75,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b11" type="priority" x="26.25" y="0.00" incLanes="r1c12.w_0 r1c11.e_0" intLanes=":r1b11_0_0 :r1b11_1_0" shape="26.25,3.20 26.25,-3.20 26.25,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b12" type="priority" x="28.75" y="0.00" incLanes="r1c13.w_0 r1c12.e_0" intLanes=":r1b12_0_0 :r1b12_1_0" shape="28.75,3.20 28.75,-3.20 28.75,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b13" type="priority" x="31.25" y="0.00" incLanes="r1c14.w_0 r1c13.e_0" intLanes=":r1b13_0_0 :r1b13_1_0" shape="31.25,3.20 31.25,-3.20 31.25,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b14" type="priority" x="33.75" y="0.00" incLanes="r1c15.w_0 r1c14.e_0" intLanes=":r1b14_0_0 :r1b14_1_0" shape="33.75,3.20 33.75,-3.20 33.75,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b15" type="priority" x="36.25" y="0.00" incLanes="r1c16.w_0 r1c15.e_0" intLanes=":r1b15_0_0 :r1b15_1_0" shape="36.25,3.20 36.25,-3.20 36.25,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b16" type="priority" x="38.75" y="0.00" incLanes="r1c17.w_0 r1c16.e_0" intLanes=":r1b16_0_0 :r1b16_1_0" shape="38.75,3.20 38.75,-3.20 38.75,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b17" type="priority" x="41.25" y="0.00" incLanes="r1c18.w_0 r1c17.e_0" intLanes=":r1b17_0_0 :r1b17_1_0" shape="41.25,3.20 41.25,-3.20 41.25,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b18" type="priority" x="43.75" y="0.00" incLanes="r1c19.w_0 r1c18.e_0" intLanes=":r1b18_0_0 :r1b18_1_0" shape="43.75,3.20 43.75,-3.20 43.75,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b19" type="priority" x="46.25" y="0.00" incLanes="r1c20.w_0 r1c19.e_0" intLanes=":r1b19_0_0 :r1b19_1_0" shape="46.25,3.20 46.25,-3.20 46.25,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b2" type="priority" x="3.75" y="0.00" incLanes="r1c3.w_0 r1c2.e_0" intLanes=":r1b2_0_0 :r1b2_1_0" shape="3.75,3.20 3.75,-3.20 3.75,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b20" type="priority" x="48.75" y="0.00" incLanes="r1c21.w_0 r1c20.e_0" intLanes=":r1b20_0_0 :r1b20_1_0" shape="48.75,3.20 48.75,-3.20 48.75,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b21" type="priority" x="51.25" y="0.00" incLanes="r1c22.w_0 r1c21.e_0" intLanes=":r1b21_0_0 :r1b21_1_0" shape="51.25,3.20 51.25,-3.20 51.25,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b22" type="priority" x="53.75" y="0.00" incLanes="r1c23.w_0 r1c22.e_0" intLanes=":r1b22_0_0 :r1b22_1_0" shape="53.75,3.20 53.75,-3.20 53.75,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b23" type="priority" x="56.25" y="0.00" incLanes="r1c24.w_0 r1c23.e_0" intLanes=":r1b23_0_0 :r1b23_1_0" shape="56.25,3.20 56.25,-3.20 56.25,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b24" type="priority" x="58.75" y="0.00" incLanes="r1c25.w_0 r1c24.e_0" intLanes=":r1b24_0_0 :r1b24_1_0" shape="58.75,3.20 58.75,-3.20 58.75,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b25" type="priority" x="61.25" y="0.00" incLanes="r1c26.w_0 r1c25.e_0" intLanes=":r1b25_0_0 :r1b25_1_0" shape="61.25,3.20 61.25,-3.20 61.25,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b26" type="priority" x="63.75" y="0.00" incLanes="r1c27-r1c26_0 r1c26.e_0" intLanes=":r1b26_0_0 :r1b26_1_0" shape="63.75,3.20 63.75,-3.20 63.75,3.20" radius="1.50">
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
    <junction id="r1b7" type="priority" x="16.25" y="0.00" incLanes="r1c8.w_0 r1c7.e_0" intLanes=":r1b7_0_0 :r1b7_1_0" shape="16.25,3.20 16.25,-3.20 16.25,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b8" type="priority" x="18.75" y="0.00" incLanes="r1c9.w_0 r1c8.e_0" intLanes=":r1b8_0_0 :r1b8_1_0" shape="18.75,3.20 18.75,-3.20 18.75,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1b9" type="priority" x="21.25" y="0.00" incLanes="r1c10.w_0 r1c9.e_0" intLanes=":r1b9_0_0 :r1b9_1_0" shape="21.25,3.20 21.25,-3.20 21.25,3.20" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1c1" type="priority" x="-10.75" y="0.00" incLanes="r1c1.w_0 r1c1.n_0" intLanes=":r1c1_0_0 :r1c1_1_0" shape="-7.55,3.20 -7.55,-3.20 -13.95,-3.20 -13.24,0.36 -12.35,1.60 -11.11,2.49 -9.51,3.02" radius="4.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r1c27" type="priority" x="75.75" y="0.00" incLanes="r1c27.n_0 r1c27.e_0" intLanes=":r1c27_0_0 :r1c27_1_0" shape="78.95,-3.20 72.55,-3.20 72.55,3.20 76.11,2.49 77.35,1.60 78.24,0.36 78.77,-1.24" radius="4.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b1" type="priority" x="1.25" y="-19.00" incLanes="r2c2.w_0 r2c1-r2c2_0" intLanes=":r2b1_0_0 :r2b1_1_0" shape="1.25,-15.80 1.25,-22.20 1.25,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b10" type="priority" x="23.75" y="-19.00" incLanes="r2c11.w_0 r2c10.e_0" intLanes=":r2b10_0_0 :r2b10_1_0" shape="23.75,-15.80 23.75,-22.20 23.75,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b11" type="priority" x="26.25" y="-19.00" incLanes="r2c12.w_0 r2c11.e_0" intLanes=":r2b11_0_0 :r2b11_1_0" shape="26.25,-15.80 26.25,-22.20 26.25,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b12" type="priority" x="28.75" y="-19.00" incLanes="r2c13.w_0 r2c12.e_0" intLanes=":r2b12_0_0 :r2b12_1_0" shape="28.75,-15.80 28.75,-22.20 28.75,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b13" type="priority" x="31.25" y="-19.00" incLanes="r2c14.w_0 r2c13.e_0" intLanes=":r2b13_0_0 :r2b13_1_0" shape="31.25,-15.80 31.25,-22.20 31.25,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b14" type="priority" x="33.75" y="-19.00" incLanes="r2c15.w_0 r2c14.e_0" intLanes=":r2b14_0_0 :r2b14_1_0" shape="33.75,-15.80 33.75,-22.20 33.75,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b15" type="priority" x="36.25" y="-19.00" incLanes="r2c16.w_0 r2c15.e_0" intLanes=":r2b15_0_0 :r2b15_1_0" shape="36.25,-15.80 36.25,-22.20 36.25,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b16" type="priority" x="38.75" y="-19.00" incLanes="r2c17.w_0 r2c16.e_0" intLanes=":r2b16_0_0 :r2b16_1_0" shape="38.75,-15.80 38.75,-22.20 38.75,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b17" type="priority" x="41.25" y="-19.00" incLanes="r2c18.w_0 r2c17.e_0" intLanes=":r2b17_0_0 :r2b17_1_0" shape="41.25,-15.80 41.25,-22.20 41.25,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b18" type="priority" x="43.75" y="-19.00" incLanes="r2c19.w_0 r2c18.e_0" intLanes=":r2b18_0_0 :r2b18_1_0" shape="43.75,-15.80 43.75,-22.20 43.75,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b19" type="priority" x="46.25" y="-19.00" incLanes="r2c20.w_0 r2c19.e_0" intLanes=":r2b19_0_0 :r2b19_1_0" shape="46.25,-15.80 46.25,-22.20 46.25,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b2" type="priority" x="3.75" y="-19.00" incLanes="r2c3.w_0 r2c2.e_0" intLanes=":r2b2_0_0 :r2b2_1_0" shape="3.75,-15.80 3.75,-22.20 3.75,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b20" type="priority" x="48.75" y="-19.00" incLanes="r2c21.w_0 r2c20.e_0" intLanes=":r2b20_0_0 :r2b20_1_0" shape="48.75,-15.80 48.75,-22.20 48.75,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b21" type="priority" x="51.25" y="-19.00" incLanes="r2c22.w_0 r2c21.e_0" intLanes=":r2b21_0_0 :r2b21_1_0" shape="51.25,-15.80 51.25,-22.20 51.25,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b22" type="priority" x="53.75" y="-19.00" incLanes="r2c23.w_0 r2c22.e_0" intLanes=":r2b22_0_0 :r2b22_1_0" shape="53.75,-15.80 53.75,-22.20 53.75,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b23" type="priority" x="56.25" y="-19.00" incLanes="r2c24.w_0 r2c23.e_0" intLanes=":r2b23_0_0 :r2b23_1_0" shape="56.25,-15.80 56.25,-22.20 56.25,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b24" type="priority" x="58.75" y="-19.00" incLanes="r2c25.w_0 r2c24.e_0" intLanes=":r2b24_0_0 :r2b24_1_0" shape="58.75,-15.80 58.75,-22.20 58.75,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b25" type="priority" x="61.25" y="-19.00" incLanes="r2c26.w_0 r2c25.e_0" intLanes=":r2b25_0_0 :r2b25_1_0" shape="61.25,-15.80 61.25,-22.20 61.25,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b26" type="priority" x="63.75" y="-19.00" incLanes="r2c27-r2c26_0 r2c26.e_0" intLanes=":r2b26_0_0 :r2b26_1_0" shape="63.75,-15.80 63.75,-22.20 63.75,-15.80" radius="1.50">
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
    <junction id="r2b7" type="priority" x="16.25" y="-19.00" incLanes="r2c8.w_0 r2c7.e_0" intLanes=":r2b7_0_0 :r2b7_1_0" shape="16.25,-15.80 16.25,-22.20 16.25,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b8" type="priority" x="18.75" y="-19.00" incLanes="r2c9.w_0 r2c8.e_0" intLanes=":r2b8_0_0 :r2b8_1_0" shape="18.75,-15.80 18.75,-22.20 18.75,-15.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r2b9" type="priority" x="21.25" y="-19.00" incLanes="r2c10.w_0 r2c9.e_0" intLanes=":r2b9_0_0 :r2b9_1_0" shape="21.25,-15.80 21.25,-22.20 21.25,-15.80" radius="1.50">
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
    <junction id="r2c27" type="priority" x="75.75" y="-19.00" incLanes="r2c27.s_0 r2c27.n_0 r2c27.e_0" intLanes=":r2c27_0_0 :r2c27_1_0 :r2c27_2_0 :r2c27_6_0 :r2c27_4_0 :r2c27_5_0" shape="72.55,-11.80 78.95,-11.80 78.95,-26.20 72.55,-26.20 72.11,-23.98 71.55,-23.20 70.77,-22.64 69.77,-22.31 68.55,-22.20 68.55,-15.80 70.77,-15.36 71.55,-14.80 72.11,-14.02 72.44,-13.02" radius="4.00">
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
    <junction id="r3b10" type="priority" x="23.75" y="-38.00" incLanes="r3c11.w_0 r3c10.e_0" intLanes=":r3b10_0_0 :r3b10_1_0" shape="23.75,-34.80 23.75,-41.20 23.75,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b11" type="priority" x="26.25" y="-38.00" incLanes="r3c12.w_0 r3c11.e_0" intLanes=":r3b11_0_0 :r3b11_1_0" shape="26.25,-34.80 26.25,-41.20 26.25,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b12" type="priority" x="28.75" y="-38.00" incLanes="r3c13.w_0 r3c12.e_0" intLanes=":r3b12_0_0 :r3b12_1_0" shape="28.75,-34.80 28.75,-41.20 28.75,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b13" type="priority" x="31.25" y="-38.00" incLanes="r3c14.w_0 r3c13.e_0" intLanes=":r3b13_0_0 :r3b13_1_0" shape="31.25,-34.80 31.25,-41.20 31.25,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b14" type="priority" x="33.75" y="-38.00" incLanes="r3c15.w_0 r3c14.e_0" intLanes=":r3b14_0_0 :r3b14_1_0" shape="33.75,-34.80 33.75,-41.20 33.75,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b15" type="priority" x="36.25" y="-38.00" incLanes="r3c16.w_0 r3c15.e_0" intLanes=":r3b15_0_0 :r3b15_1_0" shape="36.25,-34.80 36.25,-41.20 36.25,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b16" type="priority" x="38.75" y="-38.00" incLanes="r3c17.w_0 r3c16.e_0" intLanes=":r3b16_0_0 :r3b16_1_0" shape="38.75,-34.80 38.75,-41.20 38.75,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b17" type="priority" x="41.25" y="-38.00" incLanes="r3c18.w_0 r3c17.e_0" intLanes=":r3b17_0_0 :r3b17_1_0" shape="41.25,-34.80 41.25,-41.20 41.25,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b18" type="priority" x="43.75" y="-38.00" incLanes="r3c19.w_0 r3c18.e_0" intLanes=":r3b18_0_0 :r3b18_1_0" shape="43.75,-34.80 43.75,-41.20 43.75,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b19" type="priority" x="46.25" y="-38.00" incLanes="r3c20.w_0 r3c19.e_0" intLanes=":r3b19_0_0 :r3b19_1_0" shape="46.25,-34.80 46.25,-41.20 46.25,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b2" type="priority" x="3.75" y="-38.00" incLanes="r3c3.w_0 r3c2.e_0" intLanes=":r3b2_0_0 :r3b2_1_0" shape="3.75,-34.80 3.75,-41.20 3.75,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b20" type="priority" x="48.75" y="-38.00" incLanes="r3c21.w_0 r3c20.e_0" intLanes=":r3b20_0_0 :r3b20_1_0" shape="48.75,-34.80 48.75,-41.20 48.75,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b21" type="priority" x="51.25" y="-38.00" incLanes="r3c22.w_0 r3c21.e_0" intLanes=":r3b21_0_0 :r3b21_1_0" shape="51.25,-34.80 51.25,-41.20 51.25,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b22" type="priority" x="53.75" y="-38.00" incLanes="r3c23.w_0 r3c22.e_0" intLanes=":r3b22_0_0 :r3b22_1_0" shape="53.75,-34.80 53.75,-41.20 53.75,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b23" type="priority" x="56.25" y="-38.00" incLanes="r3c24.w_0 r3c23.e_0" intLanes=":r3b23_0_0 :r3b23_1_0" shape="56.25,-34.80 56.25,-41.20 56.25,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b24" type="priority" x="58.75" y="-38.00" incLanes="r3c25.w_0 r3c24.e_0" intLanes=":r3b24_0_0 :r3b24_1_0" shape="58.75,-34.80 58.75,-41.20 58.75,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b25" type="priority" x="61.25" y="-38.00" incLanes="r3c26.w_0 r3c25.e_0" intLanes=":r3b25_0_0 :r3b25_1_0" shape="61.25,-34.80 61.25,-41.20 61.25,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b26" type="priority" x="63.75" y="-38.00" incLanes="r3c27-r3c26_0 r3c26.e_0" intLanes=":r3b26_0_0 :r3b26_1_0" shape="63.75,-34.80 63.75,-41.20 63.75,-34.80" radius="1.50">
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
    <junction id="r3b7" type="priority" x="16.25" y="-38.00" incLanes="r3c8.w_0 r3c7.e_0" intLanes=":r3b7_0_0 :r3b7_1_0" shape="16.25,-34.80 16.25,-41.20 16.25,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b8" type="priority" x="18.75" y="-38.00" incLanes="r3c9.w_0 r3c8.e_0" intLanes=":r3b8_0_0 :r3b8_1_0" shape="18.75,-34.80 18.75,-41.20 18.75,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3b9" type="priority" x="21.25" y="-38.00" incLanes="r3c10.w_0 r3c9.e_0" intLanes=":r3b9_0_0 :r3b9_1_0" shape="21.25,-34.80 21.25,-41.20 21.25,-34.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r3c1" type="priority" x="-10.75" y="-38.00" incLanes="r3c1.s_0 r3c1.w_0 r3c1.n_0" intLanes=":r3c1_0_0 :r3c1_6_0 :r3c1_2_0 :r3c1_3_0 :r3c1_4_0 :r3c1_5_0" shape="-13.95,-30.80 -7.55,-30.80 -7.11,-33.02 -6.55,-33.80 -5.77,-34.36 -4.77,-34.69 -3.55,-34.80 -3.55,-41.20 -5.77,-41.64 -6.55,-42.20 -7.11,-42.98 -7.44,-43.98 -7.55,-45.20 -13.95,-45.20" radius="4.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="r3c27" type="priority" x="75.75" y="-38.00" incLanes="r3c27.s_0 r3c27.n_0 r3c27.e_0" intLanes=":r3c27_0_0 :r3c27_1_0 :r3c27_2_0 :r3c27_6_0 :r3c27_4_0 :r3c27_5_0" shape="72.55,-30.80 78.95,-30.80 78.95,-45.20 72.55,-45.20 72.11,-42.98 71.55,-42.20 70.77,-41.64 69.77,-41.31 68.55,-41.20 68.55,-34.80 70.77,-34.36 71.55,-33.80 72.11,-33.02 72.44,-32.02" radius="4.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="r4b1" type="priority" x="1.25" y="-57.00" incLanes="r4c2.w_0 r4c1-r4c2_0" intLanes=":r4b1_0_0 :r4b1_1_0" shape="1.25,-53.80 1.25,-60.20 1.25,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b10" type="priority" x="23.75" y="-57.00" incLanes="r4c11.w_0 r4c10.e_0" intLanes=":r4b10_0_0 :r4b10_1_0" shape="23.75,-53.80 23.75,-60.20 23.75,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b11" type="priority" x="26.25" y="-57.00" incLanes="r4c12.w_0 r4c11.e_0" intLanes=":r4b11_0_0 :r4b11_1_0" shape="26.25,-53.80 26.25,-60.20 26.25,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b12" type="priority" x="28.75" y="-57.00" incLanes="r4c13.w_0 r4c12.e_0" intLanes=":r4b12_0_0 :r4b12_1_0" shape="28.75,-53.80 28.75,-60.20 28.75,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b13" type="priority" x="31.25" y="-57.00" incLanes="r4c14.w_0 r4c13.e_0" intLanes=":r4b13_0_0 :r4b13_1_0" shape="31.25,-53.80 31.25,-60.20 31.25,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b14" type="priority" x="33.75" y="-57.00" incLanes="r4c15.w_0 r4c14.e_0" intLanes=":r4b14_0_0 :r4b14_1_0" shape="33.75,-53.80 33.75,-60.20 33.75,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b15" type="priority" x="36.25" y="-57.00" incLanes="r4c16.w_0 r4c15.e_0" intLanes=":r4b15_0_0 :r4b15_1_0" shape="36.25,-53.80 36.25,-60.20 36.25,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b16" type="priority" x="38.75" y="-57.00" incLanes="r4c17.w_0 r4c16.e_0" intLanes=":r4b16_0_0 :r4b16_1_0" shape="38.75,-53.80 38.75,-60.20 38.75,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b17" type="priority" x="41.25" y="-57.00" incLanes="r4c18.w_0 r4c17.e_0" intLanes=":r4b17_0_0 :r4b17_1_0" shape="41.25,-53.80 41.25,-60.20 41.25,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b18" type="priority" x="43.75" y="-57.00" incLanes="r4c19.w_0 r4c18.e_0" intLanes=":r4b18_0_0 :r4b18_1_0" shape="43.75,-53.80 43.75,-60.20 43.75,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b19" type="priority" x="46.25" y="-57.00" incLanes="r4c20.w_0 r4c19.e_0" intLanes=":r4b19_0_0 :r4b19_1_0" shape="46.25,-53.80 46.25,-60.20 46.25,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b2" type="priority" x="3.75" y="-57.00" incLanes="r4c3.w_0 r4c2.e_0" intLanes=":r4b2_0_0 :r4b2_1_0" shape="3.75,-53.80 3.75,-60.20 3.75,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b20" type="priority" x="48.75" y="-57.00" incLanes="r4c21.w_0 r4c20.e_0" intLanes=":r4b20_0_0 :r4b20_1_0" shape="48.75,-53.80 48.75,-60.20 48.75,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b21" type="priority" x="51.25" y="-57.00" incLanes="r4c22.w_0 r4c21.e_0" intLanes=":r4b21_0_0 :r4b21_1_0" shape="51.25,-53.80 51.25,-60.20 51.25,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b22" type="priority" x="53.75" y="-57.00" incLanes="r4c23.w_0 r4c22.e_0" intLanes=":r4b22_0_0 :r4b22_1_0" shape="53.75,-53.80 53.75,-60.20 53.75,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b23" type="priority" x="56.25" y="-57.00" incLanes="r4c24.w_0 r4c23.e_0" intLanes=":r4b23_0_0 :r4b23_1_0" shape="56.25,-53.80 56.25,-60.20 56.25,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b24" type="priority" x="58.75" y="-57.00" incLanes="r4c25.w_0 r4c24.e_0" intLanes=":r4b24_0_0 :r4b24_1_0" shape="58.75,-53.80 58.75,-60.20 58.75,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b25" type="priority" x="61.25" y="-57.00" incLanes="r4c26.w_0 r4c25.e_0" intLanes=":r4b25_0_0 :r4b25_1_0" shape="61.25,-53.80 61.25,-60.20 61.25,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b26" type="priority" x="63.75" y="-57.00" incLanes="r4c27-r4c26_0 r4c26.e_0" intLanes=":r4b26_0_0 :r4b26_1_0" shape="63.75,-53.80 63.75,-60.20 63.75,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b3" type="priority" x="6.25" y="-57.00" incLanes="r4c4.w_0 r4c3.e_0" intLanes=":r4b3_0_0 :r4b3_1_0" shape="6.25,-53.80 6.25,-60.20 6.25,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b4" type="priority" x="8.75" y="-57.00" incLanes="r4c5.w_0 r4c4.e_0" intLanes=":r4b4_0_0 :r4b4_1_0" shape="8.75,-53.80 8.75,-60.20 8.75,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b5" type="priority" x="11.25" y="-57.00" incLanes="r4c6.w_0 r4c5.e_0" intLanes=":r4b5_0_0 :r4b5_1_0" shape="11.25,-53.80 11.25,-60.20 11.25,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b6" type="priority" x="13.75" y="-57.00" incLanes="r4c7.w_0 r4c6.e_0" intLanes=":r4b6_0_0 :r4b6_1_0" shape="13.75,-53.80 13.75,-60.20 13.75,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b7" type="priority" x="16.25" y="-57.00" incLanes="r4c8.w_0 r4c7.e_0" intLanes=":r4b7_0_0 :r4b7_1_0" shape="16.25,-53.80 16.25,-60.20 16.25,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b8" type="priority" x="18.75" y="-57.00" incLanes="r4c9.w_0 r4c8.e_0" intLanes=":r4b8_0_0 :r4b8_1_0" shape="18.75,-53.80 18.75,-60.20 18.75,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4b9" type="priority" x="21.25" y="-57.00" incLanes="r4c10.w_0 r4c9.e_0" intLanes=":r4b9_0_0 :r4b9_1_0" shape="21.25,-53.80 21.25,-60.20 21.25,-53.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r4c1" type="priority" x="-10.75" y="-57.00" incLanes="r4c1.s_0 r4c1.w_0 r4c1.n_0" intLanes=":r4c1_0_0 :r4c1_6_0 :r4c1_2_0 :r4c1_3_0 :r4c1_4_0 :r4c1_5_0" shape="-13.95,-49.80 -7.55,-49.80 -7.11,-52.02 -6.55,-52.80 -5.77,-53.36 -4.77,-53.69 -3.55,-53.80 -3.55,-60.20 -5.77,-60.64 -6.55,-61.20 -7.11,-61.98 -7.44,-62.98 -7.55,-64.20 -13.95,-64.20" radius="4.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="r4c27" type="priority" x="75.75" y="-57.00" incLanes="r4c27.s_0 r4c27.n_0 r4c27.e_0" intLanes=":r4c27_0_0 :r4c27_1_0 :r4c27_2_0 :r4c27_6_0 :r4c27_4_0 :r4c27_5_0" shape="72.55,-49.80 78.95,-49.80 78.95,-64.20 72.55,-64.20 72.11,-61.98 71.55,-61.20 70.77,-60.64 69.77,-60.31 68.55,-60.20 68.55,-53.80 70.77,-53.36 71.55,-52.80 72.11,-52.02 72.44,-51.02" radius="4.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="r5b1" type="priority" x="1.25" y="-76.00" incLanes="r5c2.w_0 r5c1-r5c2_0" intLanes=":r5b1_0_0 :r5b1_1_0" shape="1.25,-72.80 1.25,-79.20 1.25,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b10" type="priority" x="23.75" y="-76.00" incLanes="r5c11.w_0 r5c10.e_0" intLanes=":r5b10_0_0 :r5b10_1_0" shape="23.75,-72.80 23.75,-79.20 23.75,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b11" type="priority" x="26.25" y="-76.00" incLanes="r5c12.w_0 r5c11.e_0" intLanes=":r5b11_0_0 :r5b11_1_0" shape="26.25,-72.80 26.25,-79.20 26.25,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b12" type="priority" x="28.75" y="-76.00" incLanes="r5c13.w_0 r5c12.e_0" intLanes=":r5b12_0_0 :r5b12_1_0" shape="28.75,-72.80 28.75,-79.20 28.75,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b13" type="priority" x="31.25" y="-76.00" incLanes="r5c14.w_0 r5c13.e_0" intLanes=":r5b13_0_0 :r5b13_1_0" shape="31.25,-72.80 31.25,-79.20 31.25,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b14" type="priority" x="33.75" y="-76.00" incLanes="r5c15.w_0 r5c14.e_0" intLanes=":r5b14_0_0 :r5b14_1_0" shape="33.75,-72.80 33.75,-79.20 33.75,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b15" type="priority" x="36.25" y="-76.00" incLanes="r5c16.w_0 r5c15.e_0" intLanes=":r5b15_0_0 :r5b15_1_0" shape="36.25,-72.80 36.25,-79.20 36.25,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b16" type="priority" x="38.75" y="-76.00" incLanes="r5c17.w_0 r5c16.e_0" intLanes=":r5b16_0_0 :r5b16_1_0" shape="38.75,-72.80 38.75,-79.20 38.75,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b17" type="priority" x="41.25" y="-76.00" incLanes="r5c18.w_0 r5c17.e_0" intLanes=":r5b17_0_0 :r5b17_1_0" shape="41.25,-72.80 41.25,-79.20 41.25,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b18" type="priority" x="43.75" y="-76.00" incLanes="r5c19.w_0 r5c18.e_0" intLanes=":r5b18_0_0 :r5b18_1_0" shape="43.75,-72.80 43.75,-79.20 43.75,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b19" type="priority" x="46.25" y="-76.00" incLanes="r5c20.w_0 r5c19.e_0" intLanes=":r5b19_0_0 :r5b19_1_0" shape="46.25,-72.80 46.25,-79.20 46.25,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b2" type="priority" x="3.75" y="-76.00" incLanes="r5c3.w_0 r5c2.e_0" intLanes=":r5b2_0_0 :r5b2_1_0" shape="3.75,-72.80 3.75,-79.20 3.75,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b20" type="priority" x="48.75" y="-76.00" incLanes="r5c21.w_0 r5c20.e_0" intLanes=":r5b20_0_0 :r5b20_1_0" shape="48.75,-72.80 48.75,-79.20 48.75,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b21" type="priority" x="51.25" y="-76.00" incLanes="r5c22.w_0 r5c21.e_0" intLanes=":r5b21_0_0 :r5b21_1_0" shape="51.25,-72.80 51.25,-79.20 51.25,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b22" type="priority" x="53.75" y="-76.00" incLanes="r5c23.w_0 r5c22.e_0" intLanes=":r5b22_0_0 :r5b22_1_0" shape="53.75,-72.80 53.75,-79.20 53.75,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b23" type="priority" x="56.25" y="-76.00" incLanes="r5c24.w_0 r5c23.e_0" intLanes=":r5b23_0_0 :r5b23_1_0" shape="56.25,-72.80 56.25,-79.20 56.25,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b24" type="priority" x="58.75" y="-76.00" incLanes="r5c25.w_0 r5c24.e_0" intLanes=":r5b24_0_0 :r5b24_1_0" shape="58.75,-72.80 58.75,-79.20 58.75,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b25" type="priority" x="61.25" y="-76.00" incLanes="r5c26.w_0 r5c25.e_0" intLanes=":r5b25_0_0 :r5b25_1_0" shape="61.25,-72.80 61.25,-79.20 61.25,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b26" type="priority" x="63.75" y="-76.00" incLanes="r5c27-r5c26_0 r5c26.e_0" intLanes=":r5b26_0_0 :r5b26_1_0" shape="63.75,-72.80 63.75,-79.20 63.75,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b3" type="priority" x="6.25" y="-76.00" incLanes="r5c4.w_0 r5c3.e_0" intLanes=":r5b3_0_0 :r5b3_1_0" shape="6.25,-72.80 6.25,-79.20 6.25,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b4" type="priority" x="8.75" y="-76.00" incLanes="r5c5.w_0 r5c4.e_0" intLanes=":r5b4_0_0 :r5b4_1_0" shape="8.75,-72.80 8.75,-79.20 8.75,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b5" type="priority" x="11.25" y="-76.00" incLanes="r5c6.w_0 r5c5.e_0" intLanes=":r5b5_0_0 :r5b5_1_0" shape="11.25,-72.80 11.25,-79.20 11.25,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b6" type="priority" x="13.75" y="-76.00" incLanes="r5c7.w_0 r5c6.e_0" intLanes=":r5b6_0_0 :r5b6_1_0" shape="13.75,-72.80 13.75,-79.20 13.75,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b7" type="priority" x="16.25" y="-76.00" incLanes="r5c8.w_0 r5c7.e_0" intLanes=":r5b7_0_0 :r5b7_1_0" shape="16.25,-72.80 16.25,-79.20 16.25,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b8" type="priority" x="18.75" y="-76.00" incLanes="r5c9.w_0 r5c8.e_0" intLanes=":r5b8_0_0 :r5b8_1_0" shape="18.75,-72.80 18.75,-79.20 18.75,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5b9" type="priority" x="21.25" y="-76.00" incLanes="r5c10.w_0 r5c9.e_0" intLanes=":r5b9_0_0 :r5b9_1_0" shape="21.25,-72.80 21.25,-79.20 21.25,-72.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r5c1" type="priority" x="-10.75" y="-76.00" incLanes="r5c1.s_0 r5c1.w_0 r5c1.n_0" intLanes=":r5c1_0_0 :r5c1_6_0 :r5c1_2_0 :r5c1_3_0 :r5c1_4_0 :r5c1_5_0" shape="-13.95,-68.80 -7.55,-68.80 -7.11,-71.02 -6.55,-71.80 -5.77,-72.36 -4.77,-72.69 -3.55,-72.80 -3.55,-79.20 -5.77,-79.64 -6.55,-80.20 -7.11,-80.98 -7.44,-81.98 -7.55,-83.20 -13.95,-83.20" radius="4.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="r5c27" type="priority" x="75.75" y="-76.00" incLanes="r5c27.s_0 r5c27.n_0 r5c27.e_0" intLanes=":r5c27_0_0 :r5c27_1_0 :r5c27_2_0 :r5c27_6_0 :r5c27_4_0 :r5c27_5_0" shape="72.55,-68.80 78.95,-68.80 78.95,-83.20 72.55,-83.20 72.11,-80.98 71.55,-80.20 70.77,-79.64 69.77,-79.31 68.55,-79.20 68.55,-72.80 70.77,-72.36 71.55,-71.80 72.11,-71.02 72.44,-70.02" radius="4.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="000000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000011" foes="100011" cont="1"/>
        <request index="4" response="000010" foes="000010" cont="0"/>
        <request index="5" response="001110" foes="001110" cont="0"/>
    </junction>
    <junction id="r6b1" type="priority" x="1.25" y="-95.00" incLanes="r6c2.w_0 r6c1-r6c2_0" intLanes=":r6b1_0_0 :r6b1_1_0" shape="1.25,-91.80 1.25,-98.20 1.25,-91.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r6b10" type="priority" x="23.75" y="-95.00" incLanes="r6c11.w_0 r6c10.e_0" intLanes=":r6b10_0_0 :r6b10_1_0" shape="23.75,-91.80 23.75,-98.20 23.75,-91.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r6b11" type="priority" x="26.25" y="-95.00" incLanes="r6c12.w_0 r6c11.e_0" intLanes=":r6b11_0_0 :r6b11_1_0" shape="26.25,-91.80 26.25,-98.20 26.25,-91.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r6b12" type="priority" x="28.75" y="-95.00" incLanes="r6c13.w_0 r6c12.e_0" intLanes=":r6b12_0_0 :r6b12_1_0" shape="28.75,-91.80 28.75,-98.20 28.75,-91.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r6b13" type="priority" x="31.25" y="-95.00" incLanes="r6c14.w_0 r6c13.e_0" intLanes=":r6b13_0_0 :r6b13_1_0" shape="31.25,-91.80 31.25,-98.20 31.25,-91.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r6b14" type="priority" x="33.75" y="-95.00" incLanes="r6c15.w_0 r6c14.e_0" intLanes=":r6b14_0_0 :r6b14_1_0" shape="33.75,-91.80 33.75,-98.20 33.75,-91.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r6b15" type="priority" x="36.25" y="-95.00" incLanes="r6c16.w_0 r6c15.e_0" intLanes=":r6b15_0_0 :r6b15_1_0" shape="36.25,-91.80 36.25,-98.20 36.25,-91.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r6b16" type="priority" x="38.75" y="-95.00" incLanes="r6c17.w_0 r6c16.e_0" intLanes=":r6b16_0_0 :r6b16_1_0" shape="38.75,-91.80 38.75,-98.20 38.75,-91.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r6b17" type="priority" x="41.25" y="-95.00" incLanes="r6c18.w_0 r6c17.e_0" intLanes=":r6b17_0_0 :r6b17_1_0" shape="41.25,-91.80 41.25,-98.20 41.25,-91.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r6b18" type="priority" x="43.75" y="-95.00" incLanes="r6c19.w_0 r6c18.e_0" intLanes=":r6b18_0_0 :r6b18_1_0" shape="43.75,-91.80 43.75,-98.20 43.75,-91.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r6b19" type="priority" x="46.25" y="-95.00" incLanes="r6c20.w_0 r6c19.e_0" intLanes=":r6b19_0_0 :r6b19_1_0" shape="46.25,-91.80 46.25,-98.20 46.25,-91.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r6b2" type="priority" x="3.75" y="-95.00" incLanes="r6c3.w_0 r6c2.e_0" intLanes=":r6b2_0_0 :r6b2_1_0" shape="3.75,-91.80 3.75,-98.20 3.75,-91.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r6b20" type="priority" x="48.75" y="-95.00" incLanes="r6c21.w_0 r6c20.e_0" intLanes=":r6b20_0_0 :r6b20_1_0" shape="48.75,-91.80 48.75,-98.20 48.75,-91.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r6b21" type="priority" x="51.25" y="-95.00" incLanes="r6c22.w_0 r6c21.e_0" intLanes=":r6b21_0_0 :r6b21_1_0" shape="51.25,-91.80 51.25,-98.20 51.25,-91.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r6b22" type="priority" x="53.75" y="-95.00" incLanes="r6c23.w_0 r6c22.e_0" intLanes=":r6b22_0_0 :r6b22_1_0" shape="53.75,-91.80 53.75,-98.20 53.75,-91.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r6b23" type="priority" x="56.25" y="-95.00" incLanes="r6c24.w_0 r6c23.e_0" intLanes=":r6b23_0_0 :r6b23_1_0" shape="56.25,-91.80 56.25,-98.20 56.25,-91.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r6b24" type="priority" x="58.75" y="-95.00" incLanes="r6c25.w_0 r6c24.e_0" intLanes=":r6b24_0_0 :r6b24_1_0" shape="58.75,-91.80 58.75,-98.20 58.75,-91.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r6b25" type="priority" x="61.25" y="-95.00" incLanes="r6c26.w_0 r6c25.e_0" intLanes=":r6b25_0_0 :r6b25_1_0" shape="61.25,-91.80 61.25,-98.20 61.25,-91.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r6b26" type="priority" x="63.75" y="-95.00" incLanes="r6c27-r6c26_0 r6c26.e_0" intLanes=":r6b26_0_0 :r6b26_1_0" shape="63.75,-91.80 63.75,-98.20 63.75,-91.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r6b3" type="priority" x="6.25" y="-95.00" incLanes="r6c4.w_0 r6c3.e_0" intLanes=":r6b3_0_0 :r6b3_1_0" shape="6.25,-91.80 6.25,-98.20 6.25,-91.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r6b4" type="priority" x="8.75" y="-95.00" incLanes="r6c5.w_0 r6c4.e_0" intLanes=":r6b4_0_0 :r6b4_1_0" shape="8.75,-91.80 8.75,-98.20 8.75,-91.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r6b5" type="priority" x="11.25" y="-95.00" incLanes="r6c6.w_0 r6c5.e_0" intLanes=":r6b5_0_0 :r6b5_1_0" shape="11.25,-91.80 11.25,-98.20 11.25,-91.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r6b6" type="priority" x="13.75" y="-95.00" incLanes="r6c7.w_0 r6c6.e_0" intLanes=":r6b6_0_0 :r6b6_1_0" shape="13.75,-91.80 13.75,-98.20 13.75,-91.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r6b7" type="priority" x="16.25" y="-95.00" incLanes="r6c8.w_0 r6c7.e_0" intLanes=":r6b7_0_0 :r6b7_1_0" shape="16.25,-91.80 16.25,-98.20 16.25,-91.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r6b8" type="priority" x="18.75" y="-95.00" incLanes="r6c9.w_0 r6c8.e_0" intLanes=":r6b8_0_0 :r6b8_1_0" shape="18.75,-91.80 18.75,-98.20 18.75,-91.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r6b9" type="priority" x="21.25" y="-95.00" incLanes="r6c10.w_0 r6c9.e_0" intLanes=":r6b9_0_0 :r6b9_1_0" shape="21.25,-91.80 21.25,-98.20 21.25,-91.80" radius="1.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r6c1" type="priority" x="-10.75" y="-95.00" incLanes="r6c1.s_0 r6c1.w_0" intLanes=":r6c1_0_0 :r6c1_1_0" shape="-13.95,-91.80 -7.55,-91.80 -7.55,-98.20 -11.11,-97.49 -12.35,-96.60 -13.24,-95.36 -13.77,-93.76" radius="4.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="r6c27" type="priority" x="75.75" y="-95.00" incLanes="r6c27.s_0 r6c27.w_0 r6c27.e_0" intLanes=":r6c27_0_0 :r6c27_1_0 :r6c27_2_0 :r6c27_3_0 :r6c27_4_0 :r6c27_6_0" shape="72.55,-87.80 78.95,-87.80 79.39,-90.02 79.95,-90.80 80.73,-91.36 81.73,-91.69 82.95,-91.80 82.95,-98.20 68.55,-98.20 68.55,-91.80 70.77,-91.36 71.55,-90.80 72.11,-90.02 72.44,-89.02" radius="4.00">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>

    <junction id=":r2c1_6_0" type="internal" x="-11.71" y="-15.80" incLanes=":r2c1_1_0 r2c1.n_0" intLanes=":r2c1_3_0 :r2c1_4_0 :r2c1_5_0"/>
    <junction id=":r2c27_6_0" type="internal" x="76.71" y="-22.20" incLanes=":r2c27_3_0 r2c27.s_0" intLanes=":r2c27_0_0 :r2c27_1_0 :r2c27_5_0"/>
    <junction id=":r3c1_6_0" type="internal" x="-11.71" y="-34.80" incLanes=":r3c1_1_0 r3c1.n_0" intLanes=":r3c1_3_0 :r3c1_4_0 :r3c1_5_0"/>
    <junction id=":r3c27_6_0" type="internal" x="76.71" y="-41.20" incLanes=":r3c27_3_0 r3c27.s_0" intLanes=":r3c27_0_0 :r3c27_1_0 :r3c27_5_0"/>
    <junction id=":r4c1_6_0" type="internal" x="-11.71" y="-53.80" incLanes=":r4c1_1_0 r4c1.n_0" intLanes=":r4c1_3_0 :r4c1_4_0 :r4c1_5_0"/>
    <junction id=":r4c27_6_0" type="internal" x="76.71" y="-60.20" incLanes=":r4c27_3_0 r4c27.s_0" intLanes=":r4c27_0_0 :r4c27_1_0 :r4c27_5_0"/>
    <junction id=":r5c1_6_0" type="internal" x="-11.71" y="-72.80" incLanes=":r5c1_1_0 r5c1.n_0" intLanes=":r5c1_3_0 :r5c1_4_0 :r5c1_5_0"/>
    <junction id=":r5c27_6_0" type="internal" x="76.71" y="-79.20" incLanes=":r5c27_3_0 r5c27.s_0" intLanes=":r5c27_0_0 :r5c27_1_0 :r5c27_5_0"/>
    <junction id=":r6c27_6_0" type="internal" x="72.55" y="-95.96" incLanes=":r6c27_5_0 r6c27.w_0" intLanes=":r6c27_1_0 :r6c27_2_0 :r6c27_3_0"/>

    <connection from="entrance" to="r6c27.w" fromLane="0" toLane="0" via=":gate_0_0" dir="s" state="M"/>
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
    <connection from="r1c20.e" to="r1c21.e" fromLane="0" toLane="0" via=":r1b20_1_0" dir="s" state="M"/>
    <connection from="r1c20.w" to="r1c19.w" fromLane="0" toLane="0" via=":r1b19_0_0" dir="s" state="M"/>
    <connection from="r1c21.e" to="r1c22.e" fromLane="0" toLane="0" via=":r1b21_1_0" dir="s" state="M"/>
    <connection from="r1c21.w" to="r1c20.w" fromLane="0" toLane="0" via=":r1b20_0_0" dir="s" state="M"/>
    <connection from="r1c22.e" to="r1c23.e" fromLane="0" toLane="0" via=":r1b22_1_0" dir="s" state="M"/>
    <connection from="r1c22.w" to="r1c21.w" fromLane="0" toLane="0" via=":r1b21_0_0" dir="s" state="M"/>
    <connection from="r1c23.e" to="r1c24.e" fromLane="0" toLane="0" via=":r1b23_1_0" dir="s" state="M"/>
    <connection from="r1c23.w" to="r1c22.w" fromLane="0" toLane="0" via=":r1b22_0_0" dir="s" state="M"/>
    <connection from="r1c24.e" to="r1c25.e" fromLane="0" toLane="0" via=":r1b24_1_0" dir="s" state="M"/>
    <connection from="r1c24.w" to="r1c23.w" fromLane="0" toLane="0" via=":r1b23_0_0" dir="s" state="M"/>
    <connection from="r1c25.e" to="r1c26.e" fromLane="0" toLane="0" via=":r1b25_1_0" dir="s" state="M"/>
    <connection from="r1c25.w" to="r1c24.w" fromLane="0" toLane="0" via=":r1b24_0_0" dir="s" state="M"/>
    <connection from="r1c26.e" to="r1c27.e" fromLane="0" toLane="0" via=":r1b26_1_0" dir="s" state="M"/>
    <connection from="r1c26.w" to="r1c25.w" fromLane="0" toLane="0" via=":r1b25_0_0" dir="s" state="M"/>
    <connection from="r1c27-r1c26" to="r1c26.w" fromLane="0" toLane="0" via=":r1b26_0_0" dir="s" state="M"/>
    <connection from="r1c27.e" to="r2c27.s" fromLane="0" toLane="0" via=":r1c27_1_0" dir="r" state="M"/>
    <connection from="r1c27.n" to="r1c27-r1c26" fromLane="0" toLane="0" via=":r1c27_0_0" dir="l" state="M"/>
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
    <connection from="r2c20.e" to="r2c21.e" fromLane="0" toLane="0" via=":r2b20_1_0" dir="s" state="M"/>
    <connection from="r2c20.w" to="r2c19.w" fromLane="0" toLane="0" via=":r2b19_0_0" dir="s" state="M"/>
    <connection from="r2c21.e" to="r2c22.e" fromLane="0" toLane="0" via=":r2b21_1_0" dir="s" state="M"/>
    <connection from="r2c21.w" to="r2c20.w" fromLane="0" toLane="0" via=":r2b20_0_0" dir="s" state="M"/>
    <connection from="r2c22.e" to="r2c23.e" fromLane="0" toLane="0" via=":r2b22_1_0" dir="s" state="M"/>
    <connection from="r2c22.w" to="r2c21.w" fromLane="0" toLane="0" via=":r2b21_0_0" dir="s" state="M"/>
    <connection from="r2c23.e" to="r2c24.e" fromLane="0" toLane="0" via=":r2b23_1_0" dir="s" state="M"/>
    <connection from="r2c23.w" to="r2c22.w" fromLane="0" toLane="0" via=":r2b22_0_0" dir="s" state="M"/>
    <connection from="r2c24.e" to="r2c25.e" fromLane="0" toLane="0" via=":r2b24_1_0" dir="s" state="M"/>
    <connection from="r2c24.w" to="r2c23.w" fromLane="0" toLane="0" via=":r2b23_0_0" dir="s" state="M"/>
    <connection from="r2c25.e" to="r2c26.e" fromLane="0" toLane="0" via=":r2b25_1_0" dir="s" state="M"/>
    <connection from="r2c25.w" to="r2c24.w" fromLane="0" toLane="0" via=":r2b24_0_0" dir="s" state="M"/>
    <connection from="r2c26.e" to="r2c27.e" fromLane="0" toLane="0" via=":r2b26_1_0" dir="s" state="M"/>
    <connection from="r2c26.w" to="r2c25.w" fromLane="0" toLane="0" via=":r2b25_0_0" dir="s" state="M"/>
    <connection from="r2c27-r2c26" to="r2c26.w" fromLane="0" toLane="0" via=":r2b26_0_0" dir="s" state="M"/>
    <connection from="r2c27.e" to="r3c27.s" fromLane="0" toLane="0" via=":r2c27_4_0" dir="r" state="m"/>
    <connection from="r2c27.e" to="r1c27.n" fromLane="0" toLane="0" via=":r2c27_5_0" dir="l" state="m"/>
    <connection from="r2c27.n" to="r1c27.n" fromLane="0" toLane="0" via=":r2c27_2_0" dir="s" state="M"/>
    <connection from="r2c27.n" to="r2c27-r2c26" fromLane="0" toLane="0" via=":r2c27_3_0" dir="l" state="m"/>
    <connection from="r2c27.s" to="r2c27-r2c26" fromLane="0" toLane="0" via=":r2c27_0_0" dir="r" state="M"/>
    <connection from="r2c27.s" to="r3c27.s" fromLane="0" toLane="0" via=":r2c27_1_0" dir="s" state="M"/>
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
    <connection from="r3c20.e" to="r3c21.e" fromLane="0" toLane="0" via=":r3b20_1_0" dir="s" state="M"/>
    <connection from="r3c20.w" to="r3c19.w" fromLane="0" toLane="0" via=":r3b19_0_0" dir="s" state="M"/>
    <connection from="r3c21.e" to="r3c22.e" fromLane="0" toLane="0" via=":r3b21_1_0" dir="s" state="M"/>
    <connection from="r3c21.w" to="r3c20.w" fromLane="0" toLane="0" via=":r3b20_0_0" dir="s" state="M"/>
    <connection from="r3c22.e" to="r3c23.e" fromLane="0" toLane="0" via=":r3b22_1_0" dir="s" state="M"/>
    <connection from="r3c22.w" to="r3c21.w" fromLane="0" toLane="0" via=":r3b21_0_0" dir="s" state="M"/>
    <connection from="r3c23.e" to="r3c24.e" fromLane="0" toLane="0" via=":r3b23_1_0" dir="s" state="M"/>
    <connection from="r3c23.w" to="r3c22.w" fromLane="0" toLane="0" via=":r3b22_0_0" dir="s" state="M"/>
    <connection from="r3c24.e" to="r3c25.e" fromLane="0" toLane="0" via=":r3b24_1_0" dir="s" state="M"/>
    <connection from="r3c24.w" to="r3c23.w" fromLane="0" toLane="0" via=":r3b23_0_0" dir="s" state="M"/>
    <connection from="r3c25.e" to="r3c26.e" fromLane="0" toLane="0" via=":r3b25_1_0" dir="s" state="M"/>
    <connection from="r3c25.w" to="r3c24.w" fromLane="0" toLane="0" via=":r3b24_0_0" dir="s" state="M"/>
    <connection from="r3c26.e" to="r3c27.e" fromLane="0" toLane="0" via=":r3b26_1_0" dir="s" state="M"/>
    <connection from="r3c26.w" to="r3c25.w" fromLane="0" toLane="0" via=":r3b25_0_0" dir="s" state="M"/>
    <connection from="r3c27-r3c26" to="r3c26.w" fromLane="0" toLane="0" via=":r3b26_0_0" dir="s" state="M"/>
    <connection from="r3c27.e" to="r4c27.s" fromLane="0" toLane="0" via=":r3c27_4_0" dir="r" state="m"/>
    <connection from="r3c27.e" to="r2c27.n" fromLane="0" toLane="0" via=":r3c27_5_0" dir="l" state="m"/>
    <connection from="r3c27.n" to="r2c27.n" fromLane="0" toLane="0" via=":r3c27_2_0" dir="s" state="M"/>
    <connection from="r3c27.n" to="r3c27-r3c26" fromLane="0" toLane="0" via=":r3c27_3_0" dir="l" state="m"/>
    <connection from="r3c27.s" to="r3c27-r3c26" fromLane="0" toLane="0" via=":r3c27_0_0" dir="r" state="M"/>
    <connection from="r3c27.s" to="r4c27.s" fromLane="0" toLane="0" via=":r3c27_1_0" dir="s" state="M"/>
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
    <connection from="r4c20.e" to="r4c21.e" fromLane="0" toLane="0" via=":r4b20_1_0" dir="s" state="M"/>
    <connection from="r4c20.w" to="r4c19.w" fromLane="0" toLane="0" via=":r4b19_0_0" dir="s" state="M"/>
    <connection from="r4c21.e" to="r4c22.e" fromLane="0" toLane="0" via=":r4b21_1_0" dir="s" state="M"/>
    <connection from="r4c21.w" to="r4c20.w" fromLane="0" toLane="0" via=":r4b20_0_0" dir="s" state="M"/>
    <connection from="r4c22.e" to="r4c23.e" fromLane="0" toLane="0" via=":r4b22_1_0" dir="s" state="M"/>
    <connection from="r4c22.w" to="r4c21.w" fromLane="0" toLane="0" via=":r4b21_0_0" dir="s" state="M"/>
    <connection from="r4c23.e" to="r4c24.e" fromLane="0" toLane="0" via=":r4b23_1_0" dir="s" state="M"/>
    <connection from="r4c23.w" to="r4c22.w" fromLane="0" toLane="0" via=":r4b22_0_0" dir="s" state="M"/>
    <connection from="r4c24.e" to="r4c25.e" fromLane="0" toLane="0" via=":r4b24_1_0" dir="s" state="M"/>
    <connection from="r4c24.w" to="r4c23.w" fromLane="0" toLane="0" via=":r4b23_0_0" dir="s" state="M"/>
    <connection from="r4c25.e" to="r4c26.e" fromLane="0" toLane="0" via=":r4b25_1_0" dir="s" state="M"/>
    <connection from="r4c25.w" to="r4c24.w" fromLane="0" toLane="0" via=":r4b24_0_0" dir="s" state="M"/>
    <connection from="r4c26.e" to="r4c27.e" fromLane="0" toLane="0" via=":r4b26_1_0" dir="s" state="M"/>
    <connection from="r4c26.w" to="r4c25.w" fromLane="0" toLane="0" via=":r4b25_0_0" dir="s" state="M"/>
    <connection from="r4c27-r4c26" to="r4c26.w" fromLane="0" toLane="0" via=":r4b26_0_0" dir="s" state="M"/>
    <connection from="r4c27.e" to="r5c27.s" fromLane="0" toLane="0" via=":r4c27_4_0" dir="r" state="m"/>
    <connection from="r4c27.e" to="r3c27.n" fromLane="0" toLane="0" via=":r4c27_5_0" dir="l" state="m"/>
    <connection from="r4c27.n" to="r3c27.n" fromLane="0" toLane="0" via=":r4c27_2_0" dir="s" state="M"/>
    <connection from="r4c27.n" to="r4c27-r4c26" fromLane="0" toLane="0" via=":r4c27_3_0" dir="l" state="m"/>
    <connection from="r4c27.s" to="r4c27-r4c26" fromLane="0" toLane="0" via=":r4c27_0_0" dir="r" state="M"/>
    <connection from="r4c27.s" to="r5c27.s" fromLane="0" toLane="0" via=":r4c27_1_0" dir="s" state="M"/>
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
    <connection from="r5c1.n" to="r5c1-r5c2" fromLane="0" toLane="0" via=":r5c1_4_0" dir="r" state="M"/>
    <connection from="r5c1.n" to="r4c1.n" fromLane="0" toLane="0" via=":r5c1_5_0" dir="s" state="M"/>
    <connection from="r5c1.s" to="r6c1.s" fromLane="0" toLane="0" via=":r5c1_0_0" dir="s" state="M"/>
    <connection from="r5c1.s" to="r5c1-r5c2" fromLane="0" toLane="0" via=":r5c1_1_0" dir="l" state="m"/>
    <connection from="r5c1.w" to="r4c1.n" fromLane="0" toLane="0" via=":r5c1_2_0" dir="r" state="m"/>
    <connection from="r5c1.w" to="r6c1.s" fromLane="0" toLane="0" via=":r5c1_3_0" dir="l" state="m"/>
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
    <connection from="r5c20.e" to="r5c21.e" fromLane="0" toLane="0" via=":r5b20_1_0" dir="s" state="M"/>
    <connection from="r5c20.w" to="r5c19.w" fromLane="0" toLane="0" via=":r5b19_0_0" dir="s" state="M"/>
    <connection from="r5c21.e" to="r5c22.e" fromLane="0" toLane="0" via=":r5b21_1_0" dir="s" state="M"/>
    <connection from="r5c21.w" to="r5c20.w" fromLane="0" toLane="0" via=":r5b20_0_0" dir="s" state="M"/>
    <connection from="r5c22.e" to="r5c23.e" fromLane="0" toLane="0" via=":r5b22_1_0" dir="s" state="M"/>
    <connection from="r5c22.w" to="r5c21.w" fromLane="0" toLane="0" via=":r5b21_0_0" dir="s" state="M"/>
    <connection from="r5c23.e" to="r5c24.e" fromLane="0" toLane="0" via=":r5b23_1_0" dir="s" state="M"/>
    <connection from="r5c23.w" to="r5c22.w" fromLane="0" toLane="0" via=":r5b22_0_0" dir="s" state="M"/>
    <connection from="r5c24.e" to="r5c25.e" fromLane="0" toLane="0" via=":r5b24_1_0" dir="s" state="M"/>
    <connection from="r5c24.w" to="r5c23.w" fromLane="0" toLane="0" via=":r5b23_0_0" dir="s" state="M"/>
    <connection from="r5c25.e" to="r5c26.e" fromLane="0" toLane="0" via=":r5b25_1_0" dir="s" state="M"/>
    <connection from="r5c25.w" to="r5c24.w" fromLane="0" toLane="0" via=":r5b24_0_0" dir="s" state="M"/>
    <connection from="r5c26.e" to="r5c27.e" fromLane="0" toLane="0" via=":r5b26_1_0" dir="s" state="M"/>
    <connection from="r5c26.w" to="r5c25.w" fromLane="0" toLane="0" via=":r5b25_0_0" dir="s" state="M"/>
    <connection from="r5c27-r5c26" to="r5c26.w" fromLane="0" toLane="0" via=":r5b26_0_0" dir="s" state="M"/>
    <connection from="r5c27.e" to="r6c27.s" fromLane="0" toLane="0" via=":r5c27_4_0" dir="r" state="m"/>
    <connection from="r5c27.e" to="r4c27.n" fromLane="0" toLane="0" via=":r5c27_5_0" dir="l" state="m"/>
    <connection from="r5c27.n" to="r4c27.n" fromLane="0" toLane="0" via=":r5c27_2_0" dir="s" state="M"/>
    <connection from="r5c27.n" to="r5c27-r5c26" fromLane="0" toLane="0" via=":r5c27_3_0" dir="l" state="m"/>
    <connection from="r5c27.s" to="r5c27-r5c26" fromLane="0" toLane="0" via=":r5c27_0_0" dir="r" state="M"/>
    <connection from="r5c27.s" to="r6c27.s" fromLane="0" toLane="0" via=":r5c27_1_0" dir="s" state="M"/>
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
    <connection from="r6c1-r6c2" to="r6c2.e" fromLane="0" toLane="0" via=":r6b1_1_0" dir="s" state="M"/>
    <connection from="r6c1.s" to="r6c1-r6c2" fromLane="0" toLane="0" via=":r6c1_0_0" dir="l" state="M"/>
    <connection from="r6c1.w" to="r5c1.n" fromLane="0" toLane="0" via=":r6c1_1_0" dir="r" state="M"/>
    <connection from="r6c10.e" to="r6c11.e" fromLane="0" toLane="0" via=":r6b10_1_0" dir="s" state="M"/>
    <connection from="r6c10.w" to="r6c9.w" fromLane="0" toLane="0" via=":r6b9_0_0" dir="s" state="M"/>
    <connection from="r6c11.e" to="r6c12.e" fromLane="0" toLane="0" via=":r6b11_1_0" dir="s" state="M"/>
    <connection from="r6c11.w" to="r6c10.w" fromLane="0" toLane="0" via=":r6b10_0_0" dir="s" state="M"/>
    <connection from="r6c12.e" to="r6c13.e" fromLane="0" toLane="0" via=":r6b12_1_0" dir="s" state="M"/>
    <connection from="r6c12.w" to="r6c11.w" fromLane="0" toLane="0" via=":r6b11_0_0" dir="s" state="M"/>
    <connection from="r6c13.e" to="r6c14.e" fromLane="0" toLane="0" via=":r6b13_1_0" dir="s" state="M"/>
    <connection from="r6c13.w" to="r6c12.w" fromLane="0" toLane="0" via=":r6b12_0_0" dir="s" state="M"/>
    <connection from="r6c14.e" to="r6c15.e" fromLane="0" toLane="0" via=":r6b14_1_0" dir="s" state="M"/>
    <connection from="r6c14.w" to="r6c13.w" fromLane="0" toLane="0" via=":r6b13_0_0" dir="s" state="M"/>
    <connection from="r6c15.e" to="r6c16.e" fromLane="0" toLane="0" via=":r6b15_1_0" dir="s" state="M"/>
    <connection from="r6c15.w" to="r6c14.w" fromLane="0" toLane="0" via=":r6b14_0_0" dir="s" state="M"/>
    <connection from="r6c16.e" to="r6c17.e" fromLane="0" toLane="0" via=":r6b16_1_0" dir="s" state="M"/>
    <connection from="r6c16.w" to="r6c15.w" fromLane="0" toLane="0" via=":r6b15_0_0" dir="s" state="M"/>
    <connection from="r6c17.e" to="r6c18.e" fromLane="0" toLane="0" via=":r6b17_1_0" dir="s" state="M"/>
    <connection from="r6c17.w" to="r6c16.w" fromLane="0" toLane="0" via=":r6b16_0_0" dir="s" state="M"/>
    <connection from="r6c18.e" to="r6c19.e" fromLane="0" toLane="0" via=":r6b18_1_0" dir="s" state="M"/>
    <connection from="r6c18.w" to="r6c17.w" fromLane="0" toLane="0" via=":r6b17_0_0" dir="s" state="M"/>
    <connection from="r6c19.e" to="r6c20.e" fromLane="0" toLane="0" via=":r6b19_1_0" dir="s" state="M"/>
    <connection from="r6c19.w" to="r6c18.w" fromLane="0" toLane="0" via=":r6b18_0_0" dir="s" state="M"/>
    <connection from="r6c2.e" to="r6c3.e" fromLane="0" toLane="0" via=":r6b2_1_0" dir="s" state="M"/>
    <connection from="r6c2.w" to="r6c1.w" fromLane="0" toLane="0" via=":r6b1_0_0" dir="s" state="M"/>
    <connection from="r6c20.e" to="r6c21.e" fromLane="0" toLane="0" via=":r6b20_1_0" dir="s" state="M"/>
    <connection from="r6c20.w" to="r6c19.w" fromLane="0" toLane="0" via=":r6b19_0_0" dir="s" state="M"/>
    <connection from="r6c21.e" to="r6c22.e" fromLane="0" toLane="0" via=":r6b21_1_0" dir="s" state="M"/>
    <connection from="r6c21.w" to="r6c20.w" fromLane="0" toLane="0" via=":r6b20_0_0" dir="s" state="M"/>
    <connection from="r6c22.e" to="r6c23.e" fromLane="0" toLane="0" via=":r6b22_1_0" dir="s" state="M"/>
    <connection from="r6c22.w" to="r6c21.w" fromLane="0" toLane="0" via=":r6b21_0_0" dir="s" state="M"/>
    <connection from="r6c23.e" to="r6c24.e" fromLane="0" toLane="0" via=":r6b23_1_0" dir="s" state="M"/>
    <connection from="r6c23.w" to="r6c22.w" fromLane="0" toLane="0" via=":r6b22_0_0" dir="s" state="M"/>
    <connection from="r6c24.e" to="r6c25.e" fromLane="0" toLane="0" via=":r6b24_1_0" dir="s" state="M"/>
    <connection from="r6c24.w" to="r6c23.w" fromLane="0" toLane="0" via=":r6b23_0_0" dir="s" state="M"/>
    <connection from="r6c25.e" to="r6c26.e" fromLane="0" toLane="0" via=":r6b25_1_0" dir="s" state="M"/>
    <connection from="r6c25.w" to="r6c24.w" fromLane="0" toLane="0" via=":r6b24_0_0" dir="s" state="M"/>
    <connection from="r6c26.e" to="r6c27.e" fromLane="0" toLane="0" via=":r6b26_1_0" dir="s" state="M"/>
    <connection from="r6c26.w" to="r6c25.w" fromLane="0" toLane="0" via=":r6b25_0_0" dir="s" state="M"/>
    <connection from="r6c27-r6c26" to="r6c26.w" fromLane="0" toLane="0" via=":r6b26_0_0" dir="s" state="M"/>
    <connection from="r6c27.e" to="exit" fromLane="0" toLane="0" via=":r6c27_4_0" dir="s" state="M"/>
    <connection from="r6c27.e" to="r5c27.n" fromLane="0" toLane="0" via=":r6c27_5_0" dir="l" state="m"/>
    <connection from="r6c27.s" to="r6c27-r6c26" fromLane="0" toLane="0" via=":r6c27_0_0" dir="r" state="m"/>
    <connection from="r6c27.s" to="exit" fromLane="0" toLane="0" via=":r6c27_1_0" dir="l" state="m"/>
    <connection from="r6c27.w" to="r5c27.n" fromLane="0" toLane="0" via=":r6c27_2_0" dir="r" state="M"/>
    <connection from="r6c27.w" to="r6c27-r6c26" fromLane="0" toLane="0" via=":r6c27_3_0" dir="s" state="M"/>
    <connection from="r6c3.e" to="r6c4.e" fromLane="0" toLane="0" via=":r6b3_1_0" dir="s" state="M"/>
    <connection from="r6c3.w" to="r6c2.w" fromLane="0" toLane="0" via=":r6b2_0_0" dir="s" state="M"/>
    <connection from="r6c4.e" to="r6c5.e" fromLane="0" toLane="0" via=":r6b4_1_0" dir="s" state="M"/>
    <connection from="r6c4.w" to="r6c3.w" fromLane="0" toLane="0" via=":r6b3_0_0" dir="s" state="M"/>
    <connection from="r6c5.e" to="r6c6.e" fromLane="0" toLane="0" via=":r6b5_1_0" dir="s" state="M"/>
    <connection from="r6c5.w" to="r6c4.w" fromLane="0" toLane="0" via=":r6b4_0_0" dir="s" state="M"/>
    <connection from="r6c6.e" to="r6c7.e" fromLane="0" toLane="0" via=":r6b6_1_0" dir="s" state="M"/>
    <connection from="r6c6.w" to="r6c5.w" fromLane="0" toLane="0" via=":r6b5_0_0" dir="s" state="M"/>
    <connection from="r6c7.e" to="r6c8.e" fromLane="0" toLane="0" via=":r6b7_1_0" dir="s" state="M"/>
    <connection from="r6c7.w" to="r6c6.w" fromLane="0" toLane="0" via=":r6b6_0_0" dir="s" state="M"/>
    <connection from="r6c8.e" to="r6c9.e" fromLane="0" toLane="0" via=":r6b8_1_0" dir="s" state="M"/>
    <connection from="r6c8.w" to="r6c7.w" fromLane="0" toLane="0" via=":r6b7_0_0" dir="s" state="M"/>
    <connection from="r6c9.e" to="r6c10.e" fromLane="0" toLane="0" via=":r6b9_1_0" dir="s" state="M"/>
    <connection from="r6c9.w" to="r6c8.w" fromLane="0" toLane="0" via=":r6b8_0_0" dir="s" state="M"/>

    <connection from=":gate_0" to="r6c27.w" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":r1b20_0" to="r1c20.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b20_1" to="r1c21.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b21_0" to="r1c21.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b21_1" to="r1c22.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b22_0" to="r1c22.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b22_1" to="r1c23.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b23_0" to="r1c23.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b23_1" to="r1c24.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b24_0" to="r1c24.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b24_1" to="r1c25.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b25_0" to="r1c25.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b25_1" to="r1c26.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b26_0" to="r1c26.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r1b26_1" to="r1c27.e" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":r1c27_0" to="r1c27-r1c26" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r1c27_1" to="r2c27.s" fromLane="0" toLane="0" dir="r" state="M"/>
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
    <connection from=":r2b20_0" to="r2c20.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b20_1" to="r2c21.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b21_0" to="r2c21.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b21_1" to="r2c22.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b22_0" to="r2c22.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b22_1" to="r2c23.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b23_0" to="r2c23.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b23_1" to="r2c24.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b24_0" to="r2c24.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b24_1" to="r2c25.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b25_0" to="r2c25.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b25_1" to="r2c26.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b26_0" to="r2c26.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2b26_1" to="r2c27.e" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":r2c27_0" to="r2c27-r2c26" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r2c27_1" to="r3c27.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2c27_2" to="r1c27.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r2c27_3" to="r2c27-r2c26" fromLane="0" toLane="0" via=":r2c27_6_0" dir="l" state="m"/>
    <connection from=":r2c27_6" to="r2c27-r2c26" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r2c27_4" to="r3c27.s" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r2c27_5" to="r1c27.n" fromLane="0" toLane="0" dir="l" state="M"/>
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
    <connection from=":r3b20_0" to="r3c20.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b20_1" to="r3c21.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b21_0" to="r3c21.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b21_1" to="r3c22.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b22_0" to="r3c22.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b22_1" to="r3c23.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b23_0" to="r3c23.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b23_1" to="r3c24.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b24_0" to="r3c24.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b24_1" to="r3c25.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b25_0" to="r3c25.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b25_1" to="r3c26.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b26_0" to="r3c26.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3b26_1" to="r3c27.e" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":r3c27_0" to="r3c27-r3c26" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r3c27_1" to="r4c27.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3c27_2" to="r2c27.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r3c27_3" to="r3c27-r3c26" fromLane="0" toLane="0" via=":r3c27_6_0" dir="l" state="m"/>
    <connection from=":r3c27_6" to="r3c27-r3c26" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r3c27_4" to="r4c27.s" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r3c27_5" to="r2c27.n" fromLane="0" toLane="0" dir="l" state="M"/>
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
    <connection from=":r4b20_0" to="r4c20.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b20_1" to="r4c21.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b21_0" to="r4c21.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b21_1" to="r4c22.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b22_0" to="r4c22.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b22_1" to="r4c23.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b23_0" to="r4c23.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b23_1" to="r4c24.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b24_0" to="r4c24.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b24_1" to="r4c25.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b25_0" to="r4c25.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b25_1" to="r4c26.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b26_0" to="r4c26.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4b26_1" to="r4c27.e" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":r4c27_0" to="r4c27-r4c26" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r4c27_1" to="r5c27.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4c27_2" to="r3c27.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r4c27_3" to="r4c27-r4c26" fromLane="0" toLane="0" via=":r4c27_6_0" dir="l" state="m"/>
    <connection from=":r4c27_6" to="r4c27-r4c26" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r4c27_4" to="r5c27.s" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r4c27_5" to="r3c27.n" fromLane="0" toLane="0" dir="l" state="M"/>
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
    <connection from=":r5b20_0" to="r5c20.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b20_1" to="r5c21.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b21_0" to="r5c21.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b21_1" to="r5c22.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b22_0" to="r5c22.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b22_1" to="r5c23.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b23_0" to="r5c23.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b23_1" to="r5c24.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b24_0" to="r5c24.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b24_1" to="r5c25.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b25_0" to="r5c25.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b25_1" to="r5c26.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b26_0" to="r5c26.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5b26_1" to="r5c27.e" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":r5c1_0" to="r6c1.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5c1_1" to="r5c1-r5c2" fromLane="0" toLane="0" via=":r5c1_6_0" dir="l" state="m"/>
    <connection from=":r5c1_6" to="r5c1-r5c2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r5c1_2" to="r4c1.n" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r5c1_3" to="r6c1.s" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r5c1_4" to="r5c1-r5c2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r5c1_5" to="r4c1.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5c27_0" to="r5c27-r5c26" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r5c27_1" to="r6c27.s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5c27_2" to="r4c27.n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r5c27_3" to="r5c27-r5c26" fromLane="0" toLane="0" via=":r5c27_6_0" dir="l" state="m"/>
    <connection from=":r5c27_6" to="r5c27-r5c26" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r5c27_4" to="r6c27.s" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r5c27_5" to="r4c27.n" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r6b1_0" to="r6c1.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b1_1" to="r6c2.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b10_0" to="r6c10.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b10_1" to="r6c11.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b11_0" to="r6c11.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b11_1" to="r6c12.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b12_0" to="r6c12.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b12_1" to="r6c13.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b13_0" to="r6c13.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b13_1" to="r6c14.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b14_0" to="r6c14.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b14_1" to="r6c15.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b15_0" to="r6c15.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b15_1" to="r6c16.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b16_0" to="r6c16.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b16_1" to="r6c17.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b17_0" to="r6c17.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b17_1" to="r6c18.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b18_0" to="r6c18.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b18_1" to="r6c19.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b19_0" to="r6c19.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b19_1" to="r6c20.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b2_0" to="r6c2.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b2_1" to="r6c3.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b20_0" to="r6c20.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b20_1" to="r6c21.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b21_0" to="r6c21.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b21_1" to="r6c22.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b22_0" to="r6c22.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b22_1" to="r6c23.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b23_0" to="r6c23.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b23_1" to="r6c24.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b24_0" to="r6c24.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b24_1" to="r6c25.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b25_0" to="r6c25.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b25_1" to="r6c26.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b26_0" to="r6c26.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b26_1" to="r6c27.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b3_0" to="r6c3.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b3_1" to="r6c4.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b4_0" to="r6c4.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b4_1" to="r6c5.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b5_0" to="r6c5.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b5_1" to="r6c6.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b6_0" to="r6c6.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b6_1" to="r6c7.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b7_0" to="r6c7.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b7_1" to="r6c8.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b8_0" to="r6c8.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b8_1" to="r6c9.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b9_0" to="r6c9.w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6b9_1" to="r6c10.e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6c1_0" to="r6c1-r6c2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r6c1_1" to="r5c1.n" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r6c27_0" to="r6c27-r6c26" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r6c27_1" to="exit" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":r6c27_2" to="r5c27.n" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":r6c27_3" to="r6c27-r6c26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6c27_4" to="exit" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":r6c27_5" to="r5c27.n" fromLane="0" toLane="0" via=":r6c27_6_0" dir="l" state="m"/>
    <connection from=":r6c27_6" to="r5c27.n" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
