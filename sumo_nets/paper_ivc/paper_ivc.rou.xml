<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="bg" maxSpeed="4" speedDev="0"/>
    <vType id="ego" maxSpeed="4" speedDev="0" emissionClass="HBEFA4/PC_petrol_Euro-4" color="red"/>
    <vType id="shadow" length="1" minGap="0"/>
    <vehicle id="p102" type="bg" depart="0.00" departPos="35.10">
        <route edges="r4.e r5c20.s exit leave" />
        <stop parkingArea="r4c14u.e" duration="5.19" parking="1" />
    </vehicle>
    <vehicle id="p60" type="bg" depart="0.00" departPos="13.50">
        <route edges="r3.e r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r3c6u.e" duration="15.26" parking="1" />
    </vehicle>
    <vehicle id="p5" type="bg" depart="0.00" departPos="16.20">
        <route edges="r1.e r2c20.s r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r1c7u.e" duration="52.43" parking="1" />
    </vehicle>
    <vehicle id="p1" type="bg" depart="0.00" departPos="5.40">
        <route edges="r1.e r2c20.s r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r1c3u.e" duration="65.83" parking="1" />
    </vehicle>
    <vehicle id="p10" type="bg" depart="0.00" departPos="24.30">
        <route edges="r1.e r2c20.s r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r1c10u.e" duration="449.12" parking="1" />
    </vehicle>
    <vehicle id="p14" type="bg" depart="0.00" departPos="32.40">
        <route edges="r1.e r2c20.s r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r1c13u.e" duration="821.38" parking="1" />
    </vehicle>
    <vehicle id="p20" type="bg" depart="0.00" departPos="40.50">
        <route edges="r1.e r2c20.s r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r1c16u.e" duration="147.07" parking="1" />
    </vehicle>
    <vehicle id="p25" type="bg" depart="0.00" departPos="48.60">
        <route edges="r1.e r2c20.s r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r1c19u.e" duration="767.45" parking="1" />
    </vehicle>
    <vehicle id="p26" type="bg" depart="0.00" departPos="2.70">
        <route edges="r2.e r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r2c2u.e" duration="873.05" parking="1" />
    </vehicle>
    <vehicle id="p30" type="bg" depart="0.00" departPos="10.80">
        <route edges="r2.e r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r2c5u.e" duration="1583.09" parking="1" />
    </vehicle>
    <vehicle id="p34" type="bg" depart="0.00" departPos="18.90">
        <route edges="r2.e r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r2c8u.e" duration="1120.81" parking="1" />
    </vehicle>
    <vehicle id="p40" type="bg" depart="0.00" departPos="27.00">
        <route edges="r2.e r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r2c11d.e" duration="89.99" parking="1" />
    </vehicle>
    <vehicle id="p44" type="bg" depart="0.00" departPos="35.10">
        <route edges="r2.e r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r2c14u.e" duration="214.44" parking="1" />
    </vehicle>
    <vehicle id="p50" type="bg" depart="0.00" departPos="43.20">
        <route edges="r2.e r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r2c17d.e" duration="2629.91" parking="1" />
    </vehicle>
    <vehicle id="p55" type="bg" depart="0.00" departPos="2.70">
        <route edges="r3.e r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r3c2d.e" duration="2094.65" parking="1" />
    </vehicle>
    <vehicle id="p66" type="bg" depart="0.00" departPos="21.60">
        <route edges="r3.e r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r3c9u.e" duration="430.11" parking="1" />
    </vehicle>
    <vehicle id="p72" type="bg" depart="0.00" departPos="29.70">
        <route edges="r3.e r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r3c12u.e" duration="436.05" parking="1" />
    </vehicle>
    <vehicle id="p77" type="bg" depart="0.00" departPos="37.80">
        <route edges="r3.e r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r3c15u.e" duration="1181.03" parking="1" />
    </vehicle>
    <vehicle id="p82" type="bg" depart="0.00" departPos="45.90">
        <route edges="r3.e r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r3c18u.e" duration="1117.42" parking="1" />
    </vehicle>
    <vehicle id="p86" type="bg" depart="0.00" departPos="2.70">
        <route edges="r4.e r5c20.s exit leave" />
        <stop parkingArea="r4c2u.e" duration="316.28" parking="1" />
    </vehicle>
    <vehicle id="p90" type="bg" depart="0.00" departPos="10.80">
        <route edges="r4.e r5c20.s exit leave" />
        <stop parkingArea="r4c5u.e" duration="1497.90" parking="1" />
    </vehicle>
    <vehicle id="p94" type="bg" depart="0.00" departPos="18.90">
        <route edges="r4.e r5c20.s exit leave" />
        <stop parkingArea="r4c8u.e" duration="1008.31" parking="1" />
    </vehicle>
    <vehicle id="p98" type="bg" depart="0.00" departPos="27.00">
        <route edges="r4.e r5c20.s exit leave" />
        <stop parkingArea="r4c11d.e" duration="2560.30" parking="1" />
    </vehicle>
    <vehicle id="p107" type="bg" depart="0.00" departPos="43.20">
        <route edges="r4.e r5c20.s exit leave" />
        <stop parkingArea="r4c17u.e" duration="526.99" parking="1" />
    </vehicle>
    <vehicle id="p111" type="bg" depart="0.00" departPos="2.70">
        <route edges="r5.e exit leave" />
        <stop parkingArea="r5c2u.e" duration="1408.21" parking="1" />
    </vehicle>
    <vehicle id="p117" type="bg" depart="0.00" departPos="10.80">
        <route edges="r5.e exit leave" />
        <stop parkingArea="r5c5d.e" duration="1032.55" parking="1" />
    </vehicle>
    <vehicle id="p121" type="bg" depart="0.00" departPos="18.90">
        <route edges="r5.e exit leave" />
        <stop parkingArea="r5c8u.e" duration="940.63" parking="1" />
    </vehicle>
    <vehicle id="p125" type="bg" depart="0.00" departPos="27.00">
        <route edges="r5.e exit leave" />
        <stop parkingArea="r5c11d.e" duration="469.61" parking="1" />
    </vehicle>
    <vehicle id="p129" type="bg" depart="0.00" departPos="35.10">
        <route edges="r5.e exit leave" />
        <stop parkingArea="r5c14u.e" duration="609.82" parking="1" />
    </vehicle>
    <vehicle id="p133" type="bg" depart="0.00" departPos="43.20">
        <route edges="r5.e exit leave" />
        <stop parkingArea="r5c17u.e" duration="499.59" parking="1" />
    </vehicle>
    <vehicle id="p99" type="bg" depart="0.50" departPos="29.70">
        <route edges="r4.e r5c20.s exit leave" />
        <stop parkingArea="r4c12u.e" duration="7.34" parking="1" />
    </vehicle>
    <vehicle id="p11" type="bg" depart="0.50" departPos="27.00">
        <route edges="r1.e r2c20.s r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r1c11u.e" duration="14.73" parking="1" />
    </vehicle>
    <vehicle id="p41" type="bg" depart="0.50" departPos="29.70">
        <route edges="r2.e r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r2c12u.e" duration="38.94" parking="1" />
    </vehicle>
    <vehicle id="p87" type="bg" depart="0.50" departPos="2.70">
        <route edges="r4.e r5c20.s exit leave" />
        <stop parkingArea="r4c2d.e" duration="43.83" parking="1" />
    </vehicle>
    <vehicle id="p67" type="bg" depart="0.50" departPos="21.60">
        <route edges="r3.e r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r3c9d.e" duration="65.47" parking="1" />
    </vehicle>
    <vehicle id="p2" type="bg" depart="0.50" departPos="5.40">
        <route edges="r1.e r2c20.s r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r1c3d.e" duration="1498.60" parking="1" />
    </vehicle>
    <vehicle id="p6" type="bg" depart="0.50" departPos="16.20">
        <route edges="r1.e r2c20.s r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r1c7d.e" duration="1481.32" parking="1" />
    </vehicle>
    <vehicle id="p16" type="bg" depart="0.50" departPos="35.10">
        <route edges="r1.e r2c20.s r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r1c14u.e" duration="4627.76" parking="1" />
    </vehicle>
    <vehicle id="p22" type="bg" depart="0.50" departPos="43.20">
        <route edges="r1.e r2c20.s r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r1c17u.e" duration="368.03" parking="1" />
    </vehicle>
    <vehicle id="p27" type="bg" depart="0.50" departPos="5.40">
        <route edges="r2.e r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r2c3d.e" duration="1193.03" parking="1" />
    </vehicle>
    <vehicle id="p31" type="bg" depart="0.50" departPos="13.50">
        <route edges="r2.e r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r2c6u.e" duration="720.63" parking="1" />
    </vehicle>
    <vehicle id="p36" type="bg" depart="0.50" departPos="21.60">
        <route edges="r2.e r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r2c9u.e" duration="1175.34" parking="1" />
    </vehicle>
    <vehicle id="p46" type="bg" depart="0.50" departPos="37.80">
        <route edges="r2.e r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r2c15u.e" duration="84.48" parking="1" />
    </vehicle>
    <vehicle id="p51" type="bg" depart="0.50" departPos="45.90">
        <route edges="r2.e r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r2c18u.e" duration="990.21" parking="1" />
    </vehicle>
    <vehicle id="p56" type="bg" depart="0.50" departPos="5.40">
        <route edges="r3.e r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r3c3u.e" duration="3201.08" parking="1" />
    </vehicle>
    <vehicle id="p61" type="bg" depart="0.50" departPos="13.50">
        <route edges="r3.e r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r3c6d.e" duration="156.12" parking="1" />
    </vehicle>
    <vehicle id="p73" type="bg" depart="0.50" departPos="29.70">
        <route edges="r3.e r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r3c12d.e" duration="94.86" parking="1" />
    </vehicle>
    <vehicle id="p78" type="bg" depart="0.50" departPos="40.50">
        <route edges="r3.e r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r3c16u.e" duration="1167.20" parking="1" />
    </vehicle>
    <vehicle id="p84" type="bg" depart="0.50" departPos="48.60">
        <route edges="r3.e r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r3c19u.e" duration="591.18" parking="1" />
    </vehicle>
    <vehicle id="p91" type="bg" depart="0.50" departPos="13.50">
        <route edges="r4.e r5c20.s exit leave" />
        <stop parkingArea="r4c6u.e" duration="618.82" parking="1" />
    </vehicle>
    <vehicle id="p96" type="bg" depart="0.50" departPos="21.60">
        <route edges="r4.e r5c20.s exit leave" />
        <stop parkingArea="r4c9d.e" duration="1843.03" parking="1" />
    </vehicle>
    <vehicle id="p104" type="bg" depart="0.50" departPos="37.80">
        <route edges="r4.e r5c20.s exit leave" />
        <stop parkingArea="r4c15d.e" duration="508.15" parking="1" />
    </vehicle>
    <vehicle id="p108" type="bg" depart="0.50" departPos="45.90">
        <route edges="r4.e r5c20.s exit leave" />
        <stop parkingArea="r4c18d.e" duration="339.49" parking="1" />
    </vehicle>
    <vehicle id="p112" type="bg" depart="0.50" departPos="2.70">
        <route edges="r5.e exit leave" />
        <stop parkingArea="r5c2d.e" duration="3686.95" parking="1" />
    </vehicle>
    <vehicle id="p118" type="bg" depart="0.50" departPos="13.50">
        <route edges="r5.e exit leave" />
        <stop parkingArea="r5c6u.e" duration="719.39" parking="1" />
    </vehicle>
    <vehicle id="p123" type="bg" depart="0.50" departPos="21.60">
        <route edges="r5.e exit leave" />
        <stop parkingArea="r5c9u.e" duration="1407.67" parking="1" />
    </vehicle>
    <vehicle id="p126" type="bg" depart="0.50" departPos="29.70">
        <route edges="r5.e exit leave" />
        <stop parkingArea="r5c12d.e" duration="1537.17" parking="1" />
    </vehicle>
    <vehicle id="p130" type="bg" depart="0.50" departPos="37.80">
        <route edges="r5.e exit leave" />
        <stop parkingArea="r5c15d.e" duration="272.18" parking="1" />
    </vehicle>
    <vehicle id="p135" type="bg" depart="0.50" departPos="45.90">
        <route edges="r5.e exit leave" />
        <stop parkingArea="r5c18u.e" duration="680.54" parking="1" />
    </vehicle>
    <vehicle id="p119" type="bg" depart="1.00" departPos="13.50">
        <route edges="r5.e exit leave" />
        <stop parkingArea="r5c6d.e" duration="32.93" parking="1" />
    </vehicle>
    <vehicle id="p28" type="bg" depart="1.00" departPos="8.10">
        <route edges="r2.e r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r2c4u.e" duration="28.39" parking="1" />
    </vehicle>
    <vehicle id="p7" type="bg" depart="1.00" departPos="18.90">
        <route edges="r1.e r2c20.s r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r1c8u.e" duration="44.86" parking="1" />
    </vehicle>
    <vehicle id="p3" type="bg" depart="1.00" departPos="8.10">
        <route edges="r1.e r2c20.s r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r1c4u.e" duration="232.46" parking="1" />
    </vehicle>
    <vehicle id="p12" type="bg" depart="1.00" departPos="27.00">
        <route edges="r1.e r2c20.s r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r1c11d.e" duration="1152.53" parking="1" />
    </vehicle>
    <vehicle id="p17" type="bg" depart="1.00" departPos="35.10">
        <route edges="r1.e r2c20.s r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r1c14d.e" duration="3720.34" parking="1" />
    </vehicle>
    <vehicle id="p23" type="bg" depart="1.00" departPos="43.20">
        <route edges="r1.e r2c20.s r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r1c17d.e" duration="388.26" parking="1" />
    </vehicle>
    <vehicle id="p33" type="bg" depart="1.00" departPos="16.20">
        <route edges="r2.e r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r2c7u.e" duration="1003.68" parking="1" />
    </vehicle>
    <vehicle id="p38" type="bg" depart="1.00" departPos="24.30">
        <route edges="r2.e r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r2c10u.e" duration="114.42" parking="1" />
    </vehicle>
    <vehicle id="p43" type="bg" depart="1.00" departPos="32.40">
        <route edges="r2.e r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r2c13u.e" duration="4290.12" parking="1" />
    </vehicle>
    <vehicle id="p48" type="bg" depart="1.00" departPos="40.50">
        <route edges="r2.e r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r2c16u.e" duration="369.01" parking="1" />
    </vehicle>
    <vehicle id="p53" type="bg" depart="1.00" departPos="48.60">
        <route edges="r2.e r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r2c19u.e" duration="1295.83" parking="1" />
    </vehicle>
    <vehicle id="p57" type="bg" depart="1.00" departPos="5.40">
        <route edges="r3.e r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r3c3d.e" duration="762.82" parking="1" />
    </vehicle>
    <vehicle id="p62" type="bg" depart="1.00" departPos="16.20">
        <route edges="r3.e r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r3c7u.e" duration="164.80" parking="1" />
    </vehicle>
    <vehicle id="p68" type="bg" depart="1.00" departPos="24.30">
        <route edges="r3.e r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r3c10u.e" duration="206.45" parking="1" />
    </vehicle>
    <vehicle id="p74" type="bg" depart="1.00" departPos="32.40">
        <route edges="r3.e r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r3c13u.e" duration="2394.12" parking="1" />
    </vehicle>
    <vehicle id="p79" type="bg" depart="1.00" departPos="40.50">
        <route edges="r3.e r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r3c16d.e" duration="1118.02" parking="1" />
    </vehicle>
    <vehicle id="p85" type="bg" depart="1.00" departPos="48.60">
        <route edges="r3.e r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r3c19d.e" duration="244.29" parking="1" />
    </vehicle>
    <vehicle id="p88" type="bg" depart="1.00" departPos="5.40">
        <route edges="r4.e r5c20.s exit leave" />
        <stop parkingArea="r4c3u.e" duration="922.55" parking="1" />
    </vehicle>
    <vehicle id="p92" type="bg" depart="1.00" departPos="13.50">
        <route edges="r4.e r5c20.s exit leave" />
        <stop parkingArea="r4c6d.e" duration="1114.16" parking="1" />
    </vehicle>
    <vehicle id="p97" type="bg" depart="1.00" departPos="24.30">
        <route edges="r4.e r5c20.s exit leave" />
        <stop parkingArea="r4c10d.e" duration="358.70" parking="1" />
    </vehicle>
    <vehicle id="p101" type="bg" depart="1.00" departPos="32.40">
        <route edges="r4.e r5c20.s exit leave" />
        <stop parkingArea="r4c13u.e" duration="2190.43" parking="1" />
    </vehicle>
    <vehicle id="p105" type="bg" depart="1.00" departPos="40.50">
        <route edges="r4.e r5c20.s exit leave" />
        <stop parkingArea="r4c16u.e" duration="182.02" parking="1" />
    </vehicle>
    <vehicle id="p109" type="bg" depart="1.00" departPos="48.60">
        <route edges="r4.e r5c20.s exit leave" />
        <stop parkingArea="r4c19u.e" duration="289.01" parking="1" />
    </vehicle>
    <vehicle id="p113" type="bg" depart="1.00" departPos="5.40">
        <route edges="r5.e exit leave" />
        <stop parkingArea="r5c3u.e" duration="838.54" parking="1" />
    </vehicle>
    <vehicle id="p124" type="bg" depart="1.00" departPos="24.30">
        <route edges="r5.e exit leave" />
        <stop parkingArea="r5c10u.e" duration="492.76" parking="1" />
    </vehicle>
    <vehicle id="p127" type="bg" depart="1.00" departPos="32.40">
        <route edges="r5.e exit leave" />
        <stop parkingArea="r5c13u.e" duration="1934.75" parking="1" />
    </vehicle>
    <vehicle id="p131" type="bg" depart="1.00" departPos="40.50">
        <route edges="r5.e exit leave" />
        <stop parkingArea="r5c16u.e" duration="404.19" parking="1" />
    </vehicle>
    <vehicle id="p137" type="bg" depart="1.00" departPos="48.60">
        <route edges="r5.e exit leave" />
        <stop parkingArea="r5c19u.e" duration="208.14" parking="1" />
    </vehicle>
    <vehicle id="p4" type="bg" depart="1.50" departPos="10.80">
        <route edges="r1.e r2c20.s r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r1c5d.e" duration="446.18" parking="1" />
    </vehicle>
    <vehicle id="p8" type="bg" depart="1.50" departPos="21.60">
        <route edges="r1.e r2c20.s r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r1c9u.e" duration="2709.97" parking="1" />
    </vehicle>
    <vehicle id="p13" type="bg" depart="1.50" departPos="29.70">
        <route edges="r1.e r2c20.s r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r1c12u.e" duration="347.80" parking="1" />
    </vehicle>
    <vehicle id="p18" type="bg" depart="1.50" departPos="37.80">
        <route edges="r1.e r2c20.s r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r1c15u.e" duration="171.73" parking="1" />
    </vehicle>
    <vehicle id="p24" type="bg" depart="1.50" departPos="45.90">
        <route edges="r1.e r2c20.s r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r1c18u.e" duration="327.80" parking="1" />
    </vehicle>
    <vehicle id="p29" type="bg" depart="1.50" departPos="8.10">
        <route edges="r2.e r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r2c4d.e" duration="122.92" parking="1" />
    </vehicle>
    <vehicle id="p35" type="bg" depart="1.50" departPos="18.90">
        <route edges="r2.e r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r2c8d.e" duration="499.99" parking="1" />
    </vehicle>
    <vehicle id="p42" type="bg" depart="1.50" departPos="29.70">
        <route edges="r2.e r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r2c12d.e" duration="1446.67" parking="1" />
    </vehicle>
    <vehicle id="p47" type="bg" depart="1.50" departPos="37.80">
        <route edges="r2.e r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r2c15d.e" duration="176.08" parking="1" />
    </vehicle>
    <vehicle id="p52" type="bg" depart="1.50" departPos="45.90">
        <route edges="r2.e r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r2c18d.e" duration="438.24" parking="1" />
    </vehicle>
    <vehicle id="p58" type="bg" depart="1.50" departPos="8.10">
        <route edges="r3.e r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r3c4u.e" duration="171.02" parking="1" />
    </vehicle>
    <vehicle id="p63" type="bg" depart="1.50" departPos="16.20">
        <route edges="r3.e r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r3c7d.e" duration="627.46" parking="1" />
    </vehicle>
    <vehicle id="p69" type="bg" depart="1.50" departPos="24.30">
        <route edges="r3.e r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r3c10d.e" duration="848.59" parking="1" />
    </vehicle>
    <vehicle id="p75" type="bg" depart="1.50" departPos="32.40">
        <route edges="r3.e r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r3c13d.e" duration="2255.23" parking="1" />
    </vehicle>
    <vehicle id="p80" type="bg" depart="1.50" departPos="43.20">
        <route edges="r3.e r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r3c17u.e" duration="363.18" parking="1" />
    </vehicle>
    <vehicle id="p89" type="bg" depart="1.50" departPos="5.40">
        <route edges="r4.e r5c20.s exit leave" />
        <stop parkingArea="r4c3d.e" duration="2825.64" parking="1" />
    </vehicle>
    <vehicle id="p93" type="bg" depart="1.50" departPos="16.20">
        <route edges="r4.e r5c20.s exit leave" />
        <stop parkingArea="r4c7u.e" duration="1725.67" parking="1" />
    </vehicle>
    <vehicle id="p100" type="bg" depart="1.50" departPos="29.70">
        <route edges="r4.e r5c20.s exit leave" />
        <stop parkingArea="r4c12d.e" duration="605.88" parking="1" />
    </vehicle>
    <vehicle id="p106" type="bg" depart="1.50" departPos="40.50">
        <route edges="r4.e r5c20.s exit leave" />
        <stop parkingArea="r4c16d.e" duration="3292.06" parking="1" />
    </vehicle>
    <vehicle id="p110" type="bg" depart="1.50" departPos="48.60">
        <route edges="r4.e r5c20.s exit leave" />
        <stop parkingArea="r4c19d.e" duration="132.39" parking="1" />
    </vehicle>
    <vehicle id="p114" type="bg" depart="1.50" departPos="5.40">
        <route edges="r5.e exit leave" />
        <stop parkingArea="r5c3d.e" duration="932.60" parking="1" />
    </vehicle>
    <vehicle id="p120" type="bg" depart="1.50" departPos="16.20">
        <route edges="r5.e exit leave" />
        <stop parkingArea="r5c7d.e" duration="685.60" parking="1" />
    </vehicle>
    <vehicle id="p128" type="bg" depart="1.50" departPos="32.40">
        <route edges="r5.e exit leave" />
        <stop parkingArea="r5c13d.e" duration="2381.06" parking="1" />
    </vehicle>
    <vehicle id="p132" type="bg" depart="1.50" departPos="40.50">
        <route edges="r5.e exit leave" />
        <stop parkingArea="r5c16d.e" duration="2247.20" parking="1" />
    </vehicle>
    <vehicle id="p138" type="bg" depart="1.50" departPos="48.60">
        <route edges="r5.e exit leave" />
        <stop parkingArea="r5c19d.e" duration="859.15" parking="1" />
    </vehicle>
    <vehicle id="p45" type="bg" depart="2.00" departPos="35.10">
        <route edges="r2.e r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r2c14d.e" duration="32.31" parking="1" />
    </vehicle>
    <vehicle id="p9" type="bg" depart="2.00" departPos="21.60">
        <route edges="r1.e r2c20.s r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r1c9d.e" duration="787.53" parking="1" />
    </vehicle>
    <vehicle id="p15" type="bg" depart="2.00" departPos="32.40">
        <route edges="r1.e r2c20.s r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r1c13d.e" duration="1447.76" parking="1" />
    </vehicle>
    <vehicle id="p21" type="bg" depart="2.00" departPos="40.50">
        <route edges="r1.e r2c20.s r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r1c16d.e" duration="1811.50" parking="1" />
    </vehicle>
    <vehicle id="p32" type="bg" depart="2.00" departPos="13.50">
        <route edges="r2.e r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r2c6d.e" duration="96.69" parking="1" />
    </vehicle>
    <vehicle id="p37" type="bg" depart="2.00" departPos="21.60">
        <route edges="r2.e r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r2c9d.e" duration="632.44" parking="1" />
    </vehicle>
    <vehicle id="p54" type="bg" depart="2.00" departPos="48.60">
        <route edges="r2.e r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r2c19d.e" duration="517.22" parking="1" />
    </vehicle>
    <vehicle id="p59" type="bg" depart="2.00" departPos="8.10">
        <route edges="r3.e r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r3c4d.e" duration="881.24" parking="1" />
    </vehicle>
    <vehicle id="p64" type="bg" depart="2.00" departPos="18.90">
        <route edges="r3.e r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r3c8u.e" duration="1064.68" parking="1" />
    </vehicle>
    <vehicle id="p70" type="bg" depart="2.00" departPos="27.00">
        <route edges="r3.e r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r3c11u.e" duration="188.96" parking="1" />
    </vehicle>
    <vehicle id="p76" type="bg" depart="2.00" departPos="35.10">
        <route edges="r3.e r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r3c14u.e" duration="745.48" parking="1" />
    </vehicle>
    <vehicle id="p81" type="bg" depart="2.00" departPos="43.20">
        <route edges="r3.e r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r3c17d.e" duration="2240.88" parking="1" />
    </vehicle>
    <vehicle id="p95" type="bg" depart="2.00" departPos="18.90">
        <route edges="r4.e r5c20.s exit leave" />
        <stop parkingArea="r4c8d.e" duration="390.56" parking="1" />
    </vehicle>
    <vehicle id="p103" type="bg" depart="2.00" departPos="35.10">
        <route edges="r4.e r5c20.s exit leave" />
        <stop parkingArea="r4c14d.e" duration="398.24" parking="1" />
    </vehicle>
    <vehicle id="p115" type="bg" depart="2.00" departPos="8.10">
        <route edges="r5.e exit leave" />
        <stop parkingArea="r5c4u.e" duration="1087.71" parking="1" />
    </vehicle>
    <vehicle id="p122" type="bg" depart="2.00" departPos="18.90">
        <route edges="r5.e exit leave" />
        <stop parkingArea="r5c8d.e" duration="1985.78" parking="1" />
    </vehicle>
    <vehicle id="p134" type="bg" depart="2.00" departPos="43.20">
        <route edges="r5.e exit leave" />
        <stop parkingArea="r5c17d.e" duration="818.75" parking="1" />
    </vehicle>
    <vehicle id="p19" type="bg" depart="2.50" departPos="37.80">
        <route edges="r1.e r2c20.s r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r1c15d.e" duration="839.82" parking="1" />
    </vehicle>
    <vehicle id="p39" type="bg" depart="2.50" departPos="24.30">
        <route edges="r2.e r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r2c10d.e" duration="3517.79" parking="1" />
    </vehicle>
    <vehicle id="p49" type="bg" depart="2.50" departPos="40.50">
        <route edges="r2.e r3c20.s r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r2c16d.e" duration="726.66" parking="1" />
    </vehicle>
    <vehicle id="p65" type="bg" depart="2.50" departPos="18.90">
        <route edges="r3.e r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r3c8d.e" duration="1139.26" parking="1" />
    </vehicle>
    <vehicle id="p71" type="bg" depart="2.50" departPos="27.00">
        <route edges="r3.e r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r3c11d.e" duration="513.51" parking="1" />
    </vehicle>
    <vehicle id="p83" type="bg" depart="2.50" departPos="45.90">
        <route edges="r3.e r4c20.s r5c20.s exit leave" />
        <stop parkingArea="r3c18d.e" duration="420.67" parking="1" />
    </vehicle>
    <vehicle id="p116" type="bg" depart="2.50" departPos="8.10">
        <route edges="r5.e exit leave" />
        <stop parkingArea="r5c4d.e" duration="1056.37" parking="1" />
    </vehicle>
    <vehicle id="p136" type="bg" depart="2.50" departPos="45.90">
        <route edges="r5.e exit leave" />
        <stop parkingArea="r5c18d.e" duration="1107.33" parking="1" />
    </vehicle>
    <vehicle id="a139" type="bg" depart="41.00">
        <route edges="entrance r5c20.w r4c20.n r4.w r5c1.s r5.e exit leave" />
        <stop parkingArea="r4c15u.w" duration="506.32" parking="1" />
    </vehicle>
    <vehicle id="ego" type="ego" depart="63.50" departSpeed="4.00" speedFactor="1.0000">
        <route edges="entrance r5c20.w r4c20.n r3c20.n r2c20.n r2.w" />
        <stop parkingArea="r2c7d.w" duration="1000000.00" parking="1" />
    </vehicle>
    <vehicle id="a140" type="bg" depart="84.50">
        <route edges="entrance r5c20.w r4c20.n r3c20.n r2c20.n r1c20.n r1.w r2c1.s r3c1.s r4c1.s r4.e r5c20.s exit leave" />
    </vehicle>
</routes>
