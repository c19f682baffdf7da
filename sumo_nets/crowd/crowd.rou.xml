<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="bg" maxSpeed="4" speedDev="0"/>
    <vType id="ego" maxSpeed="4" speedDev="0" emissionClass="HBEFA4/PC_petrol_Euro-4" color="red"/>
    <vType id="shadow" length="1" minGap="0"/>
    <vehicle id="p236" type="bg" depart="0.00" departPos="32.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c14u.e" duration="31.08" parking="1" />
    </vehicle>
    <vehicle id="p60" type="bg" depart="0.00" departPos="32.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c14u.e" duration="20.35" parking="1" />
    </vehicle>
    <vehicle id="p1" type="bg" depart="0.00" departPos="5.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c3d.e" duration="87.78" parking="1" />
    </vehicle>
    <vehicle id="p6" type="bg" depart="0.00" departPos="12.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c6u.e" duration="1975.10" parking="1" />
    </vehicle>
    <vehicle id="p10" type="bg" depart="0.00" departPos="22.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c10d.e" duration="598.83" parking="1" />
    </vehicle>
    <vehicle id="p15" type="bg" depart="0.00" departPos="30.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c13d.e" duration="1930.35" parking="1" />
    </vehicle>
    <vehicle id="p20" type="bg" depart="0.00" departPos="37.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c16u.e" duration="196.10" parking="1" />
    </vehicle>
    <vehicle id="p25" type="bg" depart="0.00" departPos="45.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c19u.e" duration="1023.26" parking="1" />
    </vehicle>
    <vehicle id="p30" type="bg" depart="0.00" departPos="52.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c22u.e" duration="2110.79" parking="1" />
    </vehicle>
    <vehicle id="p36" type="bg" depart="0.00" departPos="60.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c25u.e" duration="1567.12" parking="1" />
    </vehicle>
    <vehicle id="p40" type="bg" depart="0.00" departPos="2.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c2u.e" duration="119.98" parking="1" />
    </vehicle>
    <vehicle id="p46" type="bg" depart="0.00" departPos="10.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c5u.e" duration="112.64" parking="1" />
    </vehicle>
    <vehicle id="p51" type="bg" depart="0.00" departPos="17.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c8u.e" duration="1320.28" parking="1" />
    </vehicle>
    <vehicle id="p55" type="bg" depart="0.00" departPos="25.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c11d.e" duration="2792.86" parking="1" />
    </vehicle>
    <vehicle id="p65" type="bg" depart="0.00" departPos="40.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c17u.e" duration="1519.01" parking="1" />
    </vehicle>
    <vehicle id="p71" type="bg" depart="0.00" departPos="47.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c20u.e" duration="684.68" parking="1" />
    </vehicle>
    <vehicle id="p76" type="bg" depart="0.00" departPos="55.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c23u.e" duration="993.97" parking="1" />
    </vehicle>
    <vehicle id="p82" type="bg" depart="0.00" departPos="62.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c26d.e" duration="1489.89" parking="1" />
    </vehicle>
    <vehicle id="p83" type="bg" depart="0.00" departPos="2.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c2u.e" duration="560.90" parking="1" />
    </vehicle>
    <vehicle id="p89" type="bg" depart="0.00" departPos="10.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c5u.e" duration="3767.52" parking="1" />
    </vehicle>
    <vehicle id="p94" type="bg" depart="0.00" departPos="17.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c8u.e" duration="1344.42" parking="1" />
    </vehicle>
    <vehicle id="p100" type="bg" depart="0.00" departPos="25.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c11u.e" duration="807.84" parking="1" />
    </vehicle>
    <vehicle id="p106" type="bg" depart="0.00" departPos="32.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c14u.e" duration="4389.41" parking="1" />
    </vehicle>
    <vehicle id="p112" type="bg" depart="0.00" departPos="40.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c17u.e" duration="4915.93" parking="1" />
    </vehicle>
    <vehicle id="p117" type="bg" depart="0.00" departPos="47.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c20d.e" duration="1376.73" parking="1" />
    </vehicle>
    <vehicle id="p122" type="bg" depart="0.00" departPos="55.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c23d.e" duration="2647.71" parking="1" />
    </vehicle>
    <vehicle id="p126" type="bg" depart="0.00" departPos="62.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c26u.e" duration="2049.56" parking="1" />
    </vehicle>
    <vehicle id="p128" type="bg" depart="0.00" departPos="2.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c2u.e" duration="3174.75" parking="1" />
    </vehicle>
    <vehicle id="p134" type="bg" depart="0.00" departPos="10.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c5u.e" duration="1091.67" parking="1" />
    </vehicle>
    <vehicle id="p140" type="bg" depart="0.00" departPos="17.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c8u.e" duration="1915.37" parking="1" />
    </vehicle>
    <vehicle id="p145" type="bg" depart="0.00" departPos="25.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c11u.e" duration="152.22" parking="1" />
    </vehicle>
    <vehicle id="p150" type="bg" depart="0.00" departPos="32.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c14u.e" duration="1019.98" parking="1" />
    </vehicle>
    <vehicle id="p156" type="bg" depart="0.00" departPos="40.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c17u.e" duration="533.81" parking="1" />
    </vehicle>
    <vehicle id="p162" type="bg" depart="0.00" departPos="47.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c20d.e" duration="1249.18" parking="1" />
    </vehicle>
    <vehicle id="p167" type="bg" depart="0.00" departPos="55.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c23u.e" duration="1673.96" parking="1" />
    </vehicle>
    <vehicle id="p173" type="bg" depart="0.00" departPos="62.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c26d.e" duration="359.08" parking="1" />
    </vehicle>
    <vehicle id="p174" type="bg" depart="0.00" departPos="2.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c2u.e" duration="1066.28" parking="1" />
    </vehicle>
    <vehicle id="p179" type="bg" depart="0.00" departPos="10.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c5u.e" duration="1304.34" parking="1" />
    </vehicle>
    <vehicle id="p183" type="bg" depart="0.00" departPos="17.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c8u.e" duration="4542.20" parking="1" />
    </vehicle>
    <vehicle id="p188" type="bg" depart="0.00" departPos="25.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c11u.e" duration="2141.33" parking="1" />
    </vehicle>
    <vehicle id="p193" type="bg" depart="0.00" departPos="32.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c14u.e" duration="754.23" parking="1" />
    </vehicle>
    <vehicle id="p198" type="bg" depart="0.00" departPos="40.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c17u.e" duration="229.12" parking="1" />
    </vehicle>
    <vehicle id="p203" type="bg" depart="0.00" departPos="47.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c20u.e" duration="726.97" parking="1" />
    </vehicle>
    <vehicle id="p209" type="bg" depart="0.00" departPos="55.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c23u.e" duration="3923.00" parking="1" />
    </vehicle>
    <vehicle id="p215" type="bg" depart="0.00" departPos="62.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c26u.e" duration="1502.44" parking="1" />
    </vehicle>
    <vehicle id="p217" type="bg" depart="0.00" departPos="2.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c2u.e" duration="5516.24" parking="1" />
    </vehicle>
    <vehicle id="p222" type="bg" depart="0.00" departPos="10.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c5d.e" duration="322.02" parking="1" />
    </vehicle>
    <vehicle id="p227" type="bg" depart="0.00" departPos="17.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c8d.e" duration="129.07" parking="1" />
    </vehicle>
    <vehicle id="p231" type="bg" depart="0.00" departPos="25.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c11u.e" duration="408.68" parking="1" />
    </vehicle>
    <vehicle id="p242" type="bg" depart="0.00" departPos="40.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c17u.e" duration="735.31" parking="1" />
    </vehicle>
    <vehicle id="p247" type="bg" depart="0.00" departPos="50.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c21u.e" duration="1412.25" parking="1" />
    </vehicle>
    <vehicle id="p253" type="bg" depart="0.00" departPos="57.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c24u.e" duration="214.80" parking="1" />
    </vehicle>
    <vehicle id="p233" type="bg" depart="0.50" departPos="27.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c12u.e" duration="11.06" parking="1" />
    </vehicle>
    <vehicle id="p11" type="bg" depart="0.50" departPos="25.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c11u.e" duration="19.64" parking="1" />
    </vehicle>
    <vehicle id="p2" type="bg" depart="0.50" departPos="7.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c4u.e" duration="1998.14" parking="1" />
    </vehicle>
    <vehicle id="p7" type="bg" depart="0.50" departPos="15.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c7d.e" duration="59.81" parking="1" />
    </vehicle>
    <vehicle id="p16" type="bg" depart="0.50" departPos="32.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c14u.e" duration="6170.34" parking="1" />
    </vehicle>
    <vehicle id="p22" type="bg" depart="0.50" departPos="40.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c17d.e" duration="490.70" parking="1" />
    </vehicle>
    <vehicle id="p27" type="bg" depart="0.50" departPos="47.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c20d.e" duration="1590.71" parking="1" />
    </vehicle>
    <vehicle id="p32" type="bg" depart="0.50" departPos="55.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c23u.e" duration="128.93" parking="1" />
    </vehicle>
    <vehicle id="p38" type="bg" depart="0.50" departPos="62.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c26u.e" duration="152.56" parking="1" />
    </vehicle>
    <vehicle id="p41" type="bg" depart="0.50" departPos="2.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c2d.e" duration="51.92" parking="1" />
    </vehicle>
    <vehicle id="p47" type="bg" depart="0.50" departPos="10.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c5d.e" duration="234.78" parking="1" />
    </vehicle>
    <vehicle id="p52" type="bg" depart="0.50" departPos="20.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c9u.e" duration="584.32" parking="1" />
    </vehicle>
    <vehicle id="p56" type="bg" depart="0.50" departPos="27.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c12u.e" duration="4268.10" parking="1" />
    </vehicle>
    <vehicle id="p62" type="bg" depart="0.50" departPos="35.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c15u.e" duration="219.74" parking="1" />
    </vehicle>
    <vehicle id="p67" type="bg" depart="0.50" departPos="42.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c18u.e" duration="87.29" parking="1" />
    </vehicle>
    <vehicle id="p73" type="bg" depart="0.50" departPos="50.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c21u.e" duration="126.48" parking="1" />
    </vehicle>
    <vehicle id="p78" type="bg" depart="0.50" departPos="57.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c24u.e" duration="1556.27" parking="1" />
    </vehicle>
    <vehicle id="p84" type="bg" depart="0.50" departPos="2.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c2d.e" duration="788.24" parking="1" />
    </vehicle>
    <vehicle id="p90" type="bg" depart="0.50" departPos="10.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c5d.e" duration="1997.19" parking="1" />
    </vehicle>
    <vehicle id="p95" type="bg" depart="0.50" departPos="17.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c8d.e" duration="520.74" parking="1" />
    </vehicle>
    <vehicle id="p101" type="bg" depart="0.50" departPos="25.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c11d.e" duration="2920.57" parking="1" />
    </vehicle>
    <vehicle id="p107" type="bg" depart="0.50" departPos="32.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c14d.e" duration="702.66" parking="1" />
    </vehicle>
    <vehicle id="p113" type="bg" depart="0.50" departPos="40.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c17d.e" duration="1118.05" parking="1" />
    </vehicle>
    <vehicle id="p118" type="bg" depart="0.50" departPos="50.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c21u.e" duration="959.19" parking="1" />
    </vehicle>
    <vehicle id="p123" type="bg" depart="0.50" departPos="57.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c24d.e" duration="1876.90" parking="1" />
    </vehicle>
    <vehicle id="p129" type="bg" depart="0.50" departPos="2.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c2d.e" duration="813.09" parking="1" />
    </vehicle>
    <vehicle id="p135" type="bg" depart="0.50" departPos="10.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c5d.e" duration="907.38" parking="1" />
    </vehicle>
    <vehicle id="p141" type="bg" depart="0.50" departPos="17.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c8d.e" duration="2023.95" parking="1" />
    </vehicle>
    <vehicle id="p146" type="bg" depart="0.50" departPos="25.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c11d.e" duration="1122.48" parking="1" />
    </vehicle>
    <vehicle id="p151" type="bg" depart="0.50" departPos="32.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c14d.e" duration="129.37" parking="1" />
    </vehicle>
    <vehicle id="p157" type="bg" depart="0.50" departPos="40.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c17d.e" duration="70.84" parking="1" />
    </vehicle>
    <vehicle id="p163" type="bg" depart="0.50" departPos="50.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c21u.e" duration="254.61" parking="1" />
    </vehicle>
    <vehicle id="p169" type="bg" depart="0.50" departPos="57.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c24u.e" duration="1006.27" parking="1" />
    </vehicle>
    <vehicle id="p175" type="bg" depart="0.50" departPos="2.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c2d.e" duration="199.57" parking="1" />
    </vehicle>
    <vehicle id="p180" type="bg" depart="0.50" departPos="10.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c5d.e" duration="88.03" parking="1" />
    </vehicle>
    <vehicle id="p184" type="bg" depart="0.50" departPos="17.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c8d.e" duration="2022.74" parking="1" />
    </vehicle>
    <vehicle id="p189" type="bg" depart="0.50" departPos="25.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c11d.e" duration="1929.54" parking="1" />
    </vehicle>
    <vehicle id="p194" type="bg" depart="0.50" departPos="32.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c14d.e" duration="160.39" parking="1" />
    </vehicle>
    <vehicle id="p199" type="bg" depart="0.50" departPos="40.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c17d.e" duration="39.64" parking="1" />
    </vehicle>
    <vehicle id="p204" type="bg" depart="0.50" departPos="47.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c20d.e" duration="140.33" parking="1" />
    </vehicle>
    <vehicle id="p210" type="bg" depart="0.50" departPos="55.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c23d.e" duration="504.98" parking="1" />
    </vehicle>
    <vehicle id="p216" type="bg" depart="0.50" departPos="62.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c26d.e" duration="2064.78" parking="1" />
    </vehicle>
    <vehicle id="p218" type="bg" depart="0.50" departPos="5.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c3u.e" duration="888.28" parking="1" />
    </vehicle>
    <vehicle id="p223" type="bg" depart="0.50" departPos="12.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c6u.e" duration="2674.47" parking="1" />
    </vehicle>
    <vehicle id="p228" type="bg" depart="0.50" departPos="20.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c9u.e" duration="1833.28" parking="1" />
    </vehicle>
    <vehicle id="p238" type="bg" depart="0.50" departPos="35.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c15u.e" duration="1175.81" parking="1" />
    </vehicle>
    <vehicle id="p243" type="bg" depart="0.50" departPos="42.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c18u.e" duration="1170.51" parking="1" />
    </vehicle>
    <vehicle id="p248" type="bg" depart="0.50" departPos="50.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c21d.e" duration="177.80" parking="1" />
    </vehicle>
    <vehicle id="p254" type="bg" depart="0.50" departPos="57.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c24d.e" duration="239.66" parking="1" />
    </vehicle>
    <vehicle id="p102" type="bg" depart="1.00" departPos="27.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c12u.e" duration="6.92" parking="1" />
    </vehicle>
    <vehicle id="p3" type="bg" depart="1.00" departPos="7.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c4d.e" duration="309.95" parking="1" />
    </vehicle>
    <vehicle id="p8" type="bg" depart="1.00" departPos="17.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c8u.e" duration="3613.29" parking="1" />
    </vehicle>
    <vehicle id="p12" type="bg" depart="1.00" departPos="25.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c11d.e" duration="1536.70" parking="1" />
    </vehicle>
    <vehicle id="p17" type="bg" depart="1.00" departPos="32.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c14d.e" duration="4960.45" parking="1" />
    </vehicle>
    <vehicle id="p23" type="bg" depart="1.00" departPos="42.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c18u.e" duration="517.68" parking="1" />
    </vehicle>
    <vehicle id="p28" type="bg" depart="1.00" departPos="50.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c21u.e" duration="37.86" parking="1" />
    </vehicle>
    <vehicle id="p34" type="bg" depart="1.00" departPos="57.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c24u.e" duration="1494.42" parking="1" />
    </vehicle>
    <vehicle id="p42" type="bg" depart="1.00" departPos="5.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c3u.e" duration="1928.89" parking="1" />
    </vehicle>
    <vehicle id="p48" type="bg" depart="1.00" departPos="12.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c6u.e" duration="492.01" parking="1" />
    </vehicle>
    <vehicle id="p53" type="bg" depart="1.00" departPos="20.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c9d.e" duration="1727.77" parking="1" />
    </vehicle>
    <vehicle id="p57" type="bg" depart="1.00" departPos="27.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c12d.e" duration="1017.10" parking="1" />
    </vehicle>
    <vehicle id="p63" type="bg" depart="1.00" departPos="35.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c15d.e" duration="836.61" parking="1" />
    </vehicle>
    <vehicle id="p68" type="bg" depart="1.00" departPos="42.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c18d.e" duration="275.27" parking="1" />
    </vehicle>
    <vehicle id="p74" type="bg" depart="1.00" departPos="50.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c21d.e" duration="3192.17" parking="1" />
    </vehicle>
    <vehicle id="p79" type="bg" depart="1.00" departPos="57.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c24d.e" duration="1490.70" parking="1" />
    </vehicle>
    <vehicle id="p85" type="bg" depart="1.00" departPos="5.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c3u.e" duration="325.72" parking="1" />
    </vehicle>
    <vehicle id="p91" type="bg" depart="1.00" departPos="12.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c6u.e" duration="825.09" parking="1" />
    </vehicle>
    <vehicle id="p96" type="bg" depart="1.00" departPos="20.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c9u.e" duration="2457.37" parking="1" />
    </vehicle>
    <vehicle id="p108" type="bg" depart="1.00" departPos="35.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c15u.e" duration="452.65" parking="1" />
    </vehicle>
    <vehicle id="p114" type="bg" depart="1.00" departPos="42.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c18u.e" duration="1243.47" parking="1" />
    </vehicle>
    <vehicle id="p119" type="bg" depart="1.00" departPos="50.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c21d.e" duration="43.91" parking="1" />
    </vehicle>
    <vehicle id="p124" type="bg" depart="1.00" departPos="60.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c25u.e" duration="657.02" parking="1" />
    </vehicle>
    <vehicle id="p130" type="bg" depart="1.00" departPos="5.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c3u.e" duration="362.91" parking="1" />
    </vehicle>
    <vehicle id="p136" type="bg" depart="1.00" departPos="12.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c6u.e" duration="1476.44" parking="1" />
    </vehicle>
    <vehicle id="p142" type="bg" depart="1.00" departPos="20.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c9u.e" duration="317.56" parking="1" />
    </vehicle>
    <vehicle id="p147" type="bg" depart="1.00" departPos="27.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c12d.e" duration="1097.68" parking="1" />
    </vehicle>
    <vehicle id="p152" type="bg" depart="1.00" departPos="35.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c15u.e" duration="1516.98" parking="1" />
    </vehicle>
    <vehicle id="p158" type="bg" depart="1.00" departPos="42.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c18u.e" duration="662.06" parking="1" />
    </vehicle>
    <vehicle id="p164" type="bg" depart="1.00" departPos="50.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c21d.e" duration="363.11" parking="1" />
    </vehicle>
    <vehicle id="p170" type="bg" depart="1.00" departPos="57.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c24d.e" duration="144.98" parking="1" />
    </vehicle>
    <vehicle id="p176" type="bg" depart="1.00" departPos="5.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c3u.e" duration="586.87" parking="1" />
    </vehicle>
    <vehicle id="p181" type="bg" depart="1.00" departPos="12.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c6u.e" duration="3162.12" parking="1" />
    </vehicle>
    <vehicle id="p185" type="bg" depart="1.00" departPos="20.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c9u.e" duration="347.80" parking="1" />
    </vehicle>
    <vehicle id="p190" type="bg" depart="1.00" departPos="27.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c12u.e" duration="2593.00" parking="1" />
    </vehicle>
    <vehicle id="p195" type="bg" depart="1.00" departPos="35.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c15u.e" duration="1060.35" parking="1" />
    </vehicle>
    <vehicle id="p200" type="bg" depart="1.00" departPos="42.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c18u.e" duration="3519.82" parking="1" />
    </vehicle>
    <vehicle id="p205" type="bg" depart="1.00" departPos="50.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c21u.e" duration="2068.02" parking="1" />
    </vehicle>
    <vehicle id="p211" type="bg" depart="1.00" departPos="57.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c24u.e" duration="1623.21" parking="1" />
    </vehicle>
    <vehicle id="p219" type="bg" depart="1.00" departPos="5.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c3d.e" duration="975.76" parking="1" />
    </vehicle>
    <vehicle id="p224" type="bg" depart="1.00" departPos="12.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c6d.e" duration="1474.33" parking="1" />
    </vehicle>
    <vehicle id="p229" type="bg" depart="1.00" departPos="20.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c9d.e" duration="769.25" parking="1" />
    </vehicle>
    <vehicle id="p234" type="bg" depart="1.00" departPos="27.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c12d.e" duration="4335.03" parking="1" />
    </vehicle>
    <vehicle id="p239" type="bg" depart="1.00" departPos="35.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c15d.e" duration="735.57" parking="1" />
    </vehicle>
    <vehicle id="p244" type="bg" depart="1.00" departPos="42.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c18d.e" duration="481.64" parking="1" />
    </vehicle>
    <vehicle id="p249" type="bg" depart="1.00" departPos="52.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c22u.e" duration="1656.16" parking="1" />
    </vehicle>
    <vehicle id="p255" type="bg" depart="1.00" departPos="62.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c26d.e" duration="230.99" parking="1" />
    </vehicle>
    <vehicle id="p235" type="bg" depart="1.50" departPos="30.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c13u.e" duration="59.01" parking="1" />
    </vehicle>
    <vehicle id="p4" type="bg" depart="1.50" departPos="10.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c5u.e" duration="594.90" parking="1" />
    </vehicle>
    <vehicle id="p9" type="bg" depart="1.50" departPos="17.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c8d.e" duration="1050.04" parking="1" />
    </vehicle>
    <vehicle id="p13" type="bg" depart="1.50" departPos="27.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c12u.e" duration="463.74" parking="1" />
    </vehicle>
    <vehicle id="p18" type="bg" depart="1.50" departPos="35.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c15u.e" duration="228.97" parking="1" />
    </vehicle>
    <vehicle id="p24" type="bg" depart="1.50" departPos="42.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c18d.e" duration="437.07" parking="1" />
    </vehicle>
    <vehicle id="p29" type="bg" depart="1.50" departPos="50.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c21d.e" duration="163.89" parking="1" />
    </vehicle>
    <vehicle id="p35" type="bg" depart="1.50" departPos="57.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c24d.e" duration="666.66" parking="1" />
    </vehicle>
    <vehicle id="p43" type="bg" depart="1.50" departPos="5.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c3d.e" duration="5720.15" parking="1" />
    </vehicle>
    <vehicle id="p49" type="bg" depart="1.50" departPos="15.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c7u.e" duration="968.88" parking="1" />
    </vehicle>
    <vehicle id="p54" type="bg" depart="1.50" departPos="22.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c10u.e" duration="689.63" parking="1" />
    </vehicle>
    <vehicle id="p58" type="bg" depart="1.50" departPos="30.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c13u.e" duration="228.03" parking="1" />
    </vehicle>
    <vehicle id="p64" type="bg" depart="1.50" departPos="37.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c16d.e" duration="1419.58" parking="1" />
    </vehicle>
    <vehicle id="p69" type="bg" depart="1.50" departPos="45.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c19u.e" duration="1131.45" parking="1" />
    </vehicle>
    <vehicle id="p75" type="bg" depart="1.50" departPos="52.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c22u.e" duration="3006.97" parking="1" />
    </vehicle>
    <vehicle id="p80" type="bg" depart="1.50" departPos="60.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c25u.e" duration="484.24" parking="1" />
    </vehicle>
    <vehicle id="p86" type="bg" depart="1.50" departPos="5.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c3d.e" duration="421.71" parking="1" />
    </vehicle>
    <vehicle id="p92" type="bg" depart="1.50" departPos="12.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c6d.e" duration="1485.55" parking="1" />
    </vehicle>
    <vehicle id="p97" type="bg" depart="1.50" departPos="20.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c9d.e" duration="478.26" parking="1" />
    </vehicle>
    <vehicle id="p103" type="bg" depart="1.50" departPos="27.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c12d.e" duration="530.99" parking="1" />
    </vehicle>
    <vehicle id="p109" type="bg" depart="1.50" departPos="35.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c15d.e" duration="385.34" parking="1" />
    </vehicle>
    <vehicle id="p115" type="bg" depart="1.50" departPos="45.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c19u.e" duration="1450.28" parking="1" />
    </vehicle>
    <vehicle id="p120" type="bg" depart="1.50" departPos="52.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c22u.e" duration="914.13" parking="1" />
    </vehicle>
    <vehicle id="p125" type="bg" depart="1.50" departPos="60.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c25d.e" duration="626.15" parking="1" />
    </vehicle>
    <vehicle id="p131" type="bg" depart="1.50" departPos="5.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c3d.e" duration="538.91" parking="1" />
    </vehicle>
    <vehicle id="p137" type="bg" depart="1.50" departPos="12.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c6d.e" duration="277.53" parking="1" />
    </vehicle>
    <vehicle id="p143" type="bg" depart="1.50" departPos="20.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c9d.e" duration="30.69" parking="1" />
    </vehicle>
    <vehicle id="p148" type="bg" depart="1.50" departPos="30.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c13u.e" duration="931.03" parking="1" />
    </vehicle>
    <vehicle id="p154" type="bg" depart="1.50" departPos="37.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c16u.e" duration="1981.81" parking="1" />
    </vehicle>
    <vehicle id="p160" type="bg" depart="1.50" departPos="45.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c19u.e" duration="300.53" parking="1" />
    </vehicle>
    <vehicle id="p165" type="bg" depart="1.50" departPos="52.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c22u.e" duration="1207.47" parking="1" />
    </vehicle>
    <vehicle id="p171" type="bg" depart="1.50" departPos="60.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c25u.e" duration="333.22" parking="1" />
    </vehicle>
    <vehicle id="p177" type="bg" depart="1.50" departPos="5.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c3d.e" duration="999.28" parking="1" />
    </vehicle>
    <vehicle id="p182" type="bg" depart="1.50" departPos="15.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c7u.e" duration="217.51" parking="1" />
    </vehicle>
    <vehicle id="p186" type="bg" depart="1.50" departPos="22.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c10u.e" duration="1237.78" parking="1" />
    </vehicle>
    <vehicle id="p191" type="bg" depart="1.50" departPos="30.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c13u.e" duration="1268.64" parking="1" />
    </vehicle>
    <vehicle id="p197" type="bg" depart="1.50" departPos="37.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c16d.e" duration="408.31" parking="1" />
    </vehicle>
    <vehicle id="p202" type="bg" depart="1.50" departPos="45.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c19u.e" duration="2503.59" parking="1" />
    </vehicle>
    <vehicle id="p207" type="bg" depart="1.50" departPos="52.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c22u.e" duration="1038.91" parking="1" />
    </vehicle>
    <vehicle id="p213" type="bg" depart="1.50" departPos="60.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c25u.e" duration="2956.43" parking="1" />
    </vehicle>
    <vehicle id="p220" type="bg" depart="1.50" departPos="7.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c4u.e" duration="724.02" parking="1" />
    </vehicle>
    <vehicle id="p225" type="bg" depart="1.50" departPos="15.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c7u.e" duration="65.05" parking="1" />
    </vehicle>
    <vehicle id="p230" type="bg" depart="1.50" departPos="22.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c10u.e" duration="967.97" parking="1" />
    </vehicle>
    <vehicle id="p240" type="bg" depart="1.50" departPos="37.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c16u.e" duration="1459.74" parking="1" />
    </vehicle>
    <vehicle id="p245" type="bg" depart="1.50" departPos="45.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c19u.e" duration="2034.70" parking="1" />
    </vehicle>
    <vehicle id="p250" type="bg" depart="1.50" departPos="52.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c22d.e" duration="352.26" parking="1" />
    </vehicle>
    <vehicle id="p5" type="bg" depart="2.00" departPos="10.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c5d.e" duration="69.91" parking="1" />
    </vehicle>
    <vehicle id="p14" type="bg" depart="2.00" departPos="27.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c12d.e" duration="1095.17" parking="1" />
    </vehicle>
    <vehicle id="p19" type="bg" depart="2.00" departPos="35.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c15d.e" duration="1119.75" parking="1" />
    </vehicle>
    <vehicle id="p26" type="bg" depart="2.00" departPos="45.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c19d.e" duration="1164.07" parking="1" />
    </vehicle>
    <vehicle id="p31" type="bg" depart="2.00" departPos="52.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c22d.e" duration="960.83" parking="1" />
    </vehicle>
    <vehicle id="p37" type="bg" depart="2.00" departPos="60.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c25d.e" duration="843.26" parking="1" />
    </vehicle>
    <vehicle id="p44" type="bg" depart="2.00" departPos="7.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c4u.e" duration="285.92" parking="1" />
    </vehicle>
    <vehicle id="p50" type="bg" depart="2.00" departPos="15.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c7d.e" duration="3506.54" parking="1" />
    </vehicle>
    <vehicle id="p59" type="bg" depart="2.00" departPos="30.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c13d.e" duration="1174.98" parking="1" />
    </vehicle>
    <vehicle id="p66" type="bg" depart="2.00" departPos="40.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c17d.e" duration="573.48" parking="1" />
    </vehicle>
    <vehicle id="p72" type="bg" depart="2.00" departPos="47.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c20d.e" duration="581.40" parking="1" />
    </vehicle>
    <vehicle id="p77" type="bg" depart="2.00" departPos="55.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c23d.e" duration="1574.70" parking="1" />
    </vehicle>
    <vehicle id="p87" type="bg" depart="2.00" departPos="7.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c4u.e" duration="58.44" parking="1" />
    </vehicle>
    <vehicle id="p93" type="bg" depart="2.00" departPos="15.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c7d.e" duration="2300.89" parking="1" />
    </vehicle>
    <vehicle id="p98" type="bg" depart="2.00" departPos="22.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c10u.e" duration="3413.73" parking="1" />
    </vehicle>
    <vehicle id="p104" type="bg" depart="2.00" departPos="30.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c13u.e" duration="677.54" parking="1" />
    </vehicle>
    <vehicle id="p110" type="bg" depart="2.00" departPos="37.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c16u.e" duration="176.52" parking="1" />
    </vehicle>
    <vehicle id="p116" type="bg" depart="2.00" departPos="45.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c19d.e" duration="1408.49" parking="1" />
    </vehicle>
    <vehicle id="p121" type="bg" depart="2.00" departPos="52.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c22d.e" duration="1254.17" parking="1" />
    </vehicle>
    <vehicle id="p127" type="bg" depart="2.00" departPos="62.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c26d.e" duration="2579.66" parking="1" />
    </vehicle>
    <vehicle id="p132" type="bg" depart="2.00" departPos="7.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c4u.e" duration="2996.26" parking="1" />
    </vehicle>
    <vehicle id="p138" type="bg" depart="2.00" departPos="15.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c7u.e" duration="1145.53" parking="1" />
    </vehicle>
    <vehicle id="p144" type="bg" depart="2.00" departPos="22.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c10u.e" duration="1109.00" parking="1" />
    </vehicle>
    <vehicle id="p149" type="bg" depart="2.00" departPos="30.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c13d.e" duration="775.34" parking="1" />
    </vehicle>
    <vehicle id="p155" type="bg" depart="2.00" departPos="37.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c16d.e" duration="1356.36" parking="1" />
    </vehicle>
    <vehicle id="p161" type="bg" depart="2.00" departPos="45.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c19d.e" duration="945.14" parking="1" />
    </vehicle>
    <vehicle id="p166" type="bg" depart="2.00" departPos="52.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c22d.e" duration="842.46" parking="1" />
    </vehicle>
    <vehicle id="p172" type="bg" depart="2.00" departPos="60.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c25d.e" duration="87.52" parking="1" />
    </vehicle>
    <vehicle id="p178" type="bg" depart="2.00" departPos="7.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c4u.e" duration="3161.17" parking="1" />
    </vehicle>
    <vehicle id="p187" type="bg" depart="2.00" departPos="22.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c10d.e" duration="1585.81" parking="1" />
    </vehicle>
    <vehicle id="p192" type="bg" depart="2.00" departPos="30.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c13d.e" duration="2375.43" parking="1" />
    </vehicle>
    <vehicle id="p201" type="bg" depart="2.00" departPos="42.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c18d.e" duration="4116.10" parking="1" />
    </vehicle>
    <vehicle id="p206" type="bg" depart="2.00" departPos="50.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c21d.e" duration="1418.27" parking="1" />
    </vehicle>
    <vehicle id="p212" type="bg" depart="2.00" departPos="57.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c24d.e" duration="3691.17" parking="1" />
    </vehicle>
    <vehicle id="p221" type="bg" depart="2.00" departPos="7.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c4d.e" duration="155.99" parking="1" />
    </vehicle>
    <vehicle id="p226" type="bg" depart="2.00" departPos="15.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c7d.e" duration="545.51" parking="1" />
    </vehicle>
    <vehicle id="p232" type="bg" depart="2.00" departPos="25.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c11d.e" duration="280.10" parking="1" />
    </vehicle>
    <vehicle id="p237" type="bg" depart="2.00" departPos="32.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c14d.e" duration="1220.95" parking="1" />
    </vehicle>
    <vehicle id="p246" type="bg" depart="2.00" departPos="45.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c19d.e" duration="1101.81" parking="1" />
    </vehicle>
    <vehicle id="p251" type="bg" depart="2.00" departPos="55.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c23u.e" duration="91.37" parking="1" />
    </vehicle>
    <vehicle id="p99" type="bg" depart="2.50" departPos="22.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c10d.e" duration="9.79" parking="1" />
    </vehicle>
    <vehicle id="p21" type="bg" depart="2.50" departPos="37.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c16d.e" duration="2415.33" parking="1" />
    </vehicle>
    <vehicle id="p33" type="bg" depart="2.50" departPos="55.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c23d.e" duration="1338.24" parking="1" />
    </vehicle>
    <vehicle id="p39" type="bg" depart="2.50" departPos="62.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c26d.e" duration="4690.38" parking="1" />
    </vehicle>
    <vehicle id="p45" type="bg" depart="2.50" departPos="7.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c4d.e" duration="43.08" parking="1" />
    </vehicle>
    <vehicle id="p61" type="bg" depart="2.50" departPos="32.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c14d.e" duration="208.16" parking="1" />
    </vehicle>
    <vehicle id="p70" type="bg" depart="2.50" departPos="45.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c19d.e" duration="251.94" parking="1" />
    </vehicle>
    <vehicle id="p81" type="bg" depart="2.50" departPos="60.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c25d.e" duration="2987.83" parking="1" />
    </vehicle>
    <vehicle id="p88" type="bg" depart="2.50" departPos="7.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c4d.e" duration="1230.07" parking="1" />
    </vehicle>
    <vehicle id="p105" type="bg" depart="2.50" departPos="30.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c13d.e" duration="242.69" parking="1" />
    </vehicle>
    <vehicle id="p111" type="bg" depart="2.50" departPos="37.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c16d.e" duration="1877.61" parking="1" />
    </vehicle>
    <vehicle id="p133" type="bg" depart="2.50" departPos="7.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c4d.e" duration="666.12" parking="1" />
    </vehicle>
    <vehicle id="p139" type="bg" depart="2.50" departPos="15.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c7d.e" duration="675.09" parking="1" />
    </vehicle>
    <vehicle id="p153" type="bg" depart="2.50" departPos="35.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c15d.e" duration="3447.71" parking="1" />
    </vehicle>
    <vehicle id="p159" type="bg" depart="2.50" departPos="42.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c18d.e" duration="1057.50" parking="1" />
    </vehicle>
    <vehicle id="p168" type="bg" depart="2.50" departPos="55.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c23d.e" duration="134.57" parking="1" />
    </vehicle>
    <vehicle id="p196" type="bg" depart="2.50" departPos="35.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c15d.e" duration="438.36" parking="1" />
    </vehicle>
    <vehicle id="p208" type="bg" depart="2.50" departPos="52.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c22d.e" duration="2818.83" parking="1" />
    </vehicle>
    <vehicle id="p214" type="bg" depart="2.50" departPos="60.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c25d.e" duration="910.14" parking="1" />
    </vehicle>
    <vehicle id="p241" type="bg" depart="2.50" departPos="37.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c16d.e" duration="564.72" parking="1" />
    </vehicle>
    <vehicle id="p252" type="bg" depart="2.50" departPos="55.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c23d.e" duration="269.84" parking="1" />
    </vehicle>
    <vehicle id="a256" type="bg" depart="27.50">
        <route edges="entrance r6c27.w r6.w r5c1.n r5.e r6c27.s exit leave" />
        <stop parkingArea="r6c2d.w" duration="92.08" parking="1" />
    </vehicle>
    <vehicle id="a257" type="bg" depart="56.50">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r2c27.n r1c27.n r1.w r2c1.s r3c1.s r4c1.s r5c1.s r6c1.s r6.e exit leave" />
    </vehicle>
    <vehicle id="ego" type="ego" depart="63.50" departSpeed="4.00" speedFactor="1.0000">
        <route edges="entrance r6c27.w r5c27.n r5.w" />
        <stop parkingArea="r5c19d.w" duration="1000000.00" parking="1" />
    </vehicle>
    <vehicle id="a258" type="bg" depart="74.50">
        <route edges="entrance r6c27.w r5c27.n r5.w r6c1.s r6.e exit leave" />
    </vehicle>
</routes>
