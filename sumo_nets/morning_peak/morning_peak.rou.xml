<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="bg" maxSpeed="4" speedDev="0"/>
    <vType id="ego" maxSpeed="4" speedDev="0" emissionClass="HBEFA4/PC_petrol_Euro-4" color="red"/>
    <vType id="shadow" length="1" minGap="0"/>
    <vehicle id="p233" type="bg" depart="0.00" departPos="55.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c23u.e" duration="16.59" parking="1" />
    </vehicle>
    <vehicle id="p143" type="bg" depart="0.00" departPos="32.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c14u.e" duration="46.03" parking="1" />
    </vehicle>
    <vehicle id="p180" type="bg" depart="0.00" departPos="32.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c14u.e" duration="132.05" parking="1" />
    </vehicle>
    <vehicle id="p1" type="bg" depart="0.00" departPos="5.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c3d.e" duration="131.67" parking="1" />
    </vehicle>
    <vehicle id="p227" type="bg" depart="0.00" departPos="40.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c17u.e" duration="193.60" parking="1" />
    </vehicle>
    <vehicle id="p46" type="bg" depart="0.00" departPos="10.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c5d.e" duration="168.97" parking="1" />
    </vehicle>
    <vehicle id="p73" type="bg" depart="0.00" departPos="57.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c24u.e" duration="189.72" parking="1" />
    </vehicle>
    <vehicle id="p40" type="bg" depart="0.00" departPos="2.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c2u.e" duration="179.98" parking="1" />
    </vehicle>
    <vehicle id="p170" type="bg" depart="0.00" departPos="17.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c8u.e" duration="217.46" parking="1" />
    </vehicle>
    <vehicle id="p175" type="bg" depart="0.00" departPos="25.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c11u.e" duration="299.35" parking="1" />
    </vehicle>
    <vehicle id="p68" type="bg" depart="0.00" departPos="50.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c21u.e" duration="412.91" parking="1" />
    </vehicle>
    <vehicle id="p137" type="bg" depart="0.00" departPos="25.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c11u.e" duration="416.29" parking="1" />
    </vehicle>
    <vehicle id="p160" type="bg" depart="0.00" departPos="62.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c26u.e" duration="450.79" parking="1" />
    </vehicle>
    <vehicle id="p222" type="bg" depart="0.00" departPos="32.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c14u.e" duration="483.03" parking="1" />
    </vehicle>
    <vehicle id="p109" type="bg" depart="0.00" departPos="50.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c21u.e" duration="578.01" parking="1" />
    </vehicle>
    <vehicle id="p6" type="bg" depart="0.00" departPos="12.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c6u.e" duration="2962.65" parking="1" />
    </vehicle>
    <vehicle id="p10" type="bg" depart="0.00" departPos="22.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c10u.e" duration="898.24" parking="1" />
    </vehicle>
    <vehicle id="p15" type="bg" depart="0.00" departPos="30.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c13u.e" duration="2895.52" parking="1" />
    </vehicle>
    <vehicle id="p21" type="bg" depart="0.00" departPos="37.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c16d.e" duration="3623.00" parking="1" />
    </vehicle>
    <vehicle id="p26" type="bg" depart="0.00" departPos="45.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c19d.e" duration="1746.11" parking="1" />
    </vehicle>
    <vehicle id="p31" type="bg" depart="0.00" departPos="52.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c22u.e" duration="1441.25" parking="1" />
    </vehicle>
    <vehicle id="p37" type="bg" depart="0.00" departPos="60.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c25d.e" duration="1264.89" parking="1" />
    </vehicle>
    <vehicle id="p49" type="bg" depart="0.00" departPos="17.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c8u.e" duration="1453.31" parking="1" />
    </vehicle>
    <vehicle id="p53" type="bg" depart="0.00" departPos="27.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c12u.e" duration="2591.66" parking="1" />
    </vehicle>
    <vehicle id="p57" type="bg" depart="0.00" departPos="35.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c15u.e" duration="1525.64" parking="1" />
    </vehicle>
    <vehicle id="p63" type="bg" depart="0.00" departPos="42.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c18u.e" duration="1254.92" parking="1" />
    </vehicle>
    <vehicle id="p79" type="bg" depart="0.00" departPos="2.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c2u.e" duration="2236.05" parking="1" />
    </vehicle>
    <vehicle id="p83" type="bg" depart="0.00" departPos="10.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c5u.e" duration="841.35" parking="1" />
    </vehicle>
    <vehicle id="p89" type="bg" depart="0.00" departPos="17.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c8u.e" duration="5651.27" parking="1" />
    </vehicle>
    <vehicle id="p94" type="bg" depart="0.00" departPos="25.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c11u.e" duration="2016.62" parking="1" />
    </vehicle>
    <vehicle id="p100" type="bg" depart="0.00" departPos="35.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c15d.e" duration="1211.75" parking="1" />
    </vehicle>
    <vehicle id="p104" type="bg" depart="0.00" departPos="42.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c18u.e" duration="1016.31" parking="1" />
    </vehicle>
    <vehicle id="p115" type="bg" depart="0.00" departPos="57.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c24u.e" duration="2175.42" parking="1" />
    </vehicle>
    <vehicle id="p121" type="bg" depart="0.00" departPos="2.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c2u.e" duration="1881.26" parking="1" />
    </vehicle>
    <vehicle id="p127" type="bg" depart="0.00" departPos="10.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c5u.e" duration="3869.50" parking="1" />
    </vehicle>
    <vehicle id="p131" type="bg" depart="0.00" departPos="17.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c8u.e" duration="808.37" parking="1" />
    </vehicle>
    <vehicle id="p147" type="bg" depart="0.00" departPos="40.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c17u.e" duration="1646.52" parking="1" />
    </vehicle>
    <vehicle id="p152" type="bg" depart="0.00" departPos="47.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c20u.e" duration="2275.47" parking="1" />
    </vehicle>
    <vehicle id="p156" type="bg" depart="0.00" departPos="55.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c23u.e" duration="800.71" parking="1" />
    </vehicle>
    <vehicle id="p161" type="bg" depart="0.00" departPos="2.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c2d.e" duration="1417.71" parking="1" />
    </vehicle>
    <vehicle id="p165" type="bg" depart="0.00" departPos="10.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c5u.e" duration="1811.21" parking="1" />
    </vehicle>
    <vehicle id="p186" type="bg" depart="0.00" departPos="40.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c17u.e" duration="1856.67" parking="1" />
    </vehicle>
    <vehicle id="p192" type="bg" depart="0.00" departPos="50.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c21u.e" duration="3563.14" parking="1" />
    </vehicle>
    <vehicle id="p197" type="bg" depart="0.00" departPos="57.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c24u.e" duration="612.46" parking="1" />
    </vehicle>
    <vehicle id="p201" type="bg" depart="0.00" departPos="2.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c2u.e" duration="6174.15" parking="1" />
    </vehicle>
    <vehicle id="p206" type="bg" depart="0.00" departPos="10.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c5u.e" duration="2127.41" parking="1" />
    </vehicle>
    <vehicle id="p211" type="bg" depart="0.00" departPos="17.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c8u.e" duration="2434.81" parking="1" />
    </vehicle>
    <vehicle id="p217" type="bg" depart="0.00" departPos="25.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c11u.e" duration="8274.35" parking="1" />
    </vehicle>
    <vehicle id="p230" type="bg" depart="0.00" departPos="47.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c20u.e" duration="1451.95" parking="1" />
    </vehicle>
    <vehicle id="p239" type="bg" depart="0.00" departPos="62.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c26u.e" duration="1103.35" parking="1" />
    </vehicle>
    <vehicle id="p11" type="bg" depart="0.50" departPos="22.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c10d.e" duration="29.46" parking="1" />
    </vehicle>
    <vehicle id="p235" type="bg" depart="0.50" departPos="57.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c24u.e" duration="88.52" parking="1" />
    </vehicle>
    <vehicle id="p41" type="bg" depart="0.50" departPos="2.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c2d.e" duration="77.87" parking="1" />
    </vehicle>
    <vehicle id="p7" type="bg" depart="0.50" departPos="15.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c7u.e" duration="89.72" parking="1" />
    </vehicle>
    <vehicle id="p172" type="bg" depart="0.50" departPos="20.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c9u.e" duration="131.28" parking="1" />
    </vehicle>
    <vehicle id="p38" type="bg" depart="0.50" departPos="62.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c26u.e" duration="228.84" parking="1" />
    </vehicle>
    <vehicle id="p182" type="bg" depart="0.50" departPos="35.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c15u.e" duration="326.26" parking="1" />
    </vehicle>
    <vehicle id="p198" type="bg" depart="0.50" departPos="57.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c24d.e" duration="343.68" parking="1" />
    </vehicle>
    <vehicle id="p58" type="bg" depart="0.50" departPos="35.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c15d.e" duration="342.04" parking="1" />
    </vehicle>
    <vehicle id="p47" type="bg" depart="0.50" departPos="12.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c6u.e" duration="352.16" parking="1" />
    </vehicle>
    <vehicle id="p232" type="bg" depart="0.50" departPos="50.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c21u.e" duration="420.15" parking="1" />
    </vehicle>
    <vehicle id="p2" type="bg" depart="0.50" departPos="7.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c4u.e" duration="2997.21" parking="1" />
    </vehicle>
    <vehicle id="p16" type="bg" depart="0.50" departPos="30.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c13d.e" duration="9255.51" parking="1" />
    </vehicle>
    <vehicle id="p22" type="bg" depart="0.50" departPos="40.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c17u.e" duration="736.05" parking="1" />
    </vehicle>
    <vehicle id="p27" type="bg" depart="0.50" departPos="47.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c20u.e" duration="2386.06" parking="1" />
    </vehicle>
    <vehicle id="p33" type="bg" depart="0.50" departPos="55.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c23u.e" duration="2007.36" parking="1" />
    </vehicle>
    <vehicle id="p50" type="bg" depart="0.50" departPos="20.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c9d.e" duration="5259.82" parking="1" />
    </vehicle>
    <vehicle id="p54" type="bg" depart="0.50" departPos="27.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c12d.e" duration="1034.44" parking="1" />
    </vehicle>
    <vehicle id="p64" type="bg" depart="0.50" departPos="42.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c18d.e" duration="2129.36" parking="1" />
    </vehicle>
    <vehicle id="p69" type="bg" depart="0.50" departPos="50.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c21d.e" duration="1697.17" parking="1" />
    </vehicle>
    <vehicle id="p74" type="bg" depart="0.50" departPos="57.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c24d.e" duration="4788.25" parking="1" />
    </vehicle>
    <vehicle id="p80" type="bg" depart="0.50" departPos="2.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c2d.e" duration="726.36" parking="1" />
    </vehicle>
    <vehicle id="p84" type="bg" depart="0.50" departPos="10.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c5d.e" duration="1182.36" parking="1" />
    </vehicle>
    <vehicle id="p90" type="bg" depart="0.50" departPos="17.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c8d.e" duration="2995.79" parking="1" />
    </vehicle>
    <vehicle id="p95" type="bg" depart="0.50" departPos="25.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c11d.e" duration="781.11" parking="1" />
    </vehicle>
    <vehicle id="p101" type="bg" depart="0.50" departPos="37.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c16u.e" duration="4380.85" parking="1" />
    </vehicle>
    <vehicle id="p106" type="bg" depart="0.50" departPos="45.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c19u.e" duration="6584.12" parking="1" />
    </vehicle>
    <vehicle id="p111" type="bg" depart="0.50" departPos="52.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c22u.e" duration="2816.42" parking="1" />
    </vehicle>
    <vehicle id="p117" type="bg" depart="0.50" departPos="60.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c25u.e" duration="2065.09" parking="1" />
    </vehicle>
    <vehicle id="p122" type="bg" depart="0.50" departPos="2.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c2d.e" duration="3971.56" parking="1" />
    </vehicle>
    <vehicle id="p128" type="bg" depart="0.50" departPos="10.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c5d.e" duration="4762.13" parking="1" />
    </vehicle>
    <vehicle id="p132" type="bg" depart="0.50" departPos="17.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c8d.e" duration="4494.39" parking="1" />
    </vehicle>
    <vehicle id="p138" type="bg" depart="0.50" departPos="25.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c11d.e" duration="1718.30" parking="1" />
    </vehicle>
    <vehicle id="p144" type="bg" depart="0.50" departPos="32.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c14d.e" duration="1663.49" parking="1" />
    </vehicle>
    <vehicle id="p148" type="bg" depart="0.50" departPos="40.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c17d.e" duration="1396.55" parking="1" />
    </vehicle>
    <vehicle id="p153" type="bg" depart="0.50" departPos="50.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c21d.e" duration="5171.56" parking="1" />
    </vehicle>
    <vehicle id="p158" type="bg" depart="0.50" departPos="57.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c24d.e" duration="993.08" parking="1" />
    </vehicle>
    <vehicle id="p162" type="bg" depart="0.50" departPos="5.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c3u.e" duration="1873.76" parking="1" />
    </vehicle>
    <vehicle id="p167" type="bg" depart="0.50" departPos="12.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c6u.e" duration="2510.94" parking="1" />
    </vehicle>
    <vehicle id="p177" type="bg" depart="0.50" departPos="27.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c12u.e" duration="1498.93" parking="1" />
    </vehicle>
    <vehicle id="p188" type="bg" depart="0.50" departPos="42.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c18u.e" duration="3212.00" parking="1" />
    </vehicle>
    <vehicle id="p193" type="bg" depart="0.50" departPos="50.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c21d.e" duration="1131.34" parking="1" />
    </vehicle>
    <vehicle id="p202" type="bg" depart="0.50" departPos="2.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c2d.e" duration="3755.39" parking="1" />
    </vehicle>
    <vehicle id="p207" type="bg" depart="0.50" departPos="10.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c5d.e" duration="1558.36" parking="1" />
    </vehicle>
    <vehicle id="p212" type="bg" depart="0.50" departPos="17.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c8d.e" duration="5536.76" parking="1" />
    </vehicle>
    <vehicle id="p218" type="bg" depart="0.50" departPos="25.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c11d.e" duration="1332.41" parking="1" />
    </vehicle>
    <vehicle id="p223" type="bg" depart="0.50" departPos="32.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c14d.e" duration="4011.70" parking="1" />
    </vehicle>
    <vehicle id="p228" type="bg" depart="0.50" departPos="42.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c18d.e" duration="2749.92" parking="1" />
    </vehicle>
    <vehicle id="p102" type="bg" depart="1.00" departPos="40.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c17u.e" duration="10.37" parking="1" />
    </vehicle>
    <vehicle id="p199" type="bg" depart="1.00" departPos="60.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c25u.e" duration="59.46" parking="1" />
    </vehicle>
    <vehicle id="p28" type="bg" depart="1.00" departPos="47.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c20d.e" duration="56.79" parking="1" />
    </vehicle>
    <vehicle id="p119" type="bg" depart="1.00" departPos="62.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c26u.e" duration="65.87" parking="1" />
    </vehicle>
    <vehicle id="p168" type="bg" depart="1.00" departPos="12.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c6d.e" duration="201.85" parking="1" />
    </vehicle>
    <vehicle id="p145" type="bg" depart="1.00" departPos="37.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c16u.e" duration="228.34" parking="1" />
    </vehicle>
    <vehicle id="p194" type="bg" depart="1.00" departPos="52.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c22u.e" duration="240.58" parking="1" />
    </vehicle>
    <vehicle id="p70" type="bg" depart="1.00" departPos="52.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c22u.e" duration="377.91" parking="1" />
    </vehicle>
    <vehicle id="p163" type="bg" depart="1.00" departPos="5.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c3d.e" duration="381.91" parking="1" />
    </vehicle>
    <vehicle id="p3" type="bg" depart="1.00" departPos="7.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c4d.e" duration="464.92" parking="1" />
    </vehicle>
    <vehicle id="p85" type="bg" depart="1.00" departPos="12.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c6u.e" duration="488.59" parking="1" />
    </vehicle>
    <vehicle id="p173" type="bg" depart="1.00" departPos="22.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c10u.e" duration="538.61" parking="1" />
    </vehicle>
    <vehicle id="p8" type="bg" depart="1.00" departPos="15.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c7d.e" duration="5419.94" parking="1" />
    </vehicle>
    <vehicle id="p12" type="bg" depart="1.00" departPos="25.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c11u.e" duration="2305.05" parking="1" />
    </vehicle>
    <vehicle id="p17" type="bg" depart="1.00" departPos="32.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c14u.e" duration="7440.68" parking="1" />
    </vehicle>
    <vehicle id="p23" type="bg" depart="1.00" departPos="40.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c17d.e" duration="776.52" parking="1" />
    </vehicle>
    <vehicle id="p34" type="bg" depart="1.00" departPos="55.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c23d.e" duration="2241.62" parking="1" />
    </vehicle>
    <vehicle id="p39" type="bg" depart="1.00" departPos="62.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c26d.e" duration="7035.57" parking="1" />
    </vehicle>
    <vehicle id="p42" type="bg" depart="1.00" departPos="5.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c3u.e" duration="2893.34" parking="1" />
    </vehicle>
    <vehicle id="p48" type="bg" depart="1.00" departPos="15.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c7d.e" duration="738.02" parking="1" />
    </vehicle>
    <vehicle id="p51" type="bg" depart="1.00" departPos="22.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c10u.e" duration="1980.42" parking="1" />
    </vehicle>
    <vehicle id="p55" type="bg" depart="1.00" departPos="30.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c13u.e" duration="4189.29" parking="1" />
    </vehicle>
    <vehicle id="p59" type="bg" depart="1.00" departPos="37.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c16u.e" duration="1762.48" parking="1" />
    </vehicle>
    <vehicle id="p65" type="bg" depart="1.00" departPos="45.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c19u.e" duration="2278.52" parking="1" />
    </vehicle>
    <vehicle id="p75" type="bg" depart="1.00" departPos="60.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c25u.e" duration="4510.46" parking="1" />
    </vehicle>
    <vehicle id="p81" type="bg" depart="1.00" departPos="5.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c3u.e" duration="4481.75" parking="1" />
    </vehicle>
    <vehicle id="p91" type="bg" depart="1.00" departPos="20.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c9u.e" duration="1237.64" parking="1" />
    </vehicle>
    <vehicle id="p96" type="bg" depart="1.00" departPos="27.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c12u.e" duration="3686.05" parking="1" />
    </vehicle>
    <vehicle id="p107" type="bg" depart="1.00" departPos="47.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c20u.e" duration="1053.98" parking="1" />
    </vehicle>
    <vehicle id="p113" type="bg" depart="1.00" departPos="55.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c23u.e" duration="1677.08" parking="1" />
    </vehicle>
    <vehicle id="p123" type="bg" depart="1.00" departPos="5.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c3u.e" duration="2815.34" parking="1" />
    </vehicle>
    <vehicle id="p129" type="bg" depart="1.00" departPos="12.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c6d.e" duration="1219.64" parking="1" />
    </vehicle>
    <vehicle id="p133" type="bg" depart="1.00" departPos="20.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c9u.e" duration="999.17" parking="1" />
    </vehicle>
    <vehicle id="p139" type="bg" depart="1.00" departPos="27.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c12u.e" duration="1012.64" parking="1" />
    </vehicle>
    <vehicle id="p150" type="bg" depart="1.00" departPos="45.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c19u.e" duration="1529.97" parking="1" />
    </vehicle>
    <vehicle id="p154" type="bg" depart="1.00" departPos="52.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c22u.e" duration="2972.71" parking="1" />
    </vehicle>
    <vehicle id="p159" type="bg" depart="1.00" departPos="60.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c25u.e" duration="1586.25" parking="1" />
    </vehicle>
    <vehicle id="p178" type="bg" depart="1.00" departPos="30.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c13u.e" duration="4741.76" parking="1" />
    </vehicle>
    <vehicle id="p184" type="bg" depart="1.00" departPos="37.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c16u.e" duration="3034.11" parking="1" />
    </vehicle>
    <vehicle id="p190" type="bg" depart="1.00" departPos="45.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c19u.e" duration="3889.50" parking="1" />
    </vehicle>
    <vehicle id="p203" type="bg" depart="1.00" departPos="5.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c3d.e" duration="1090.45" parking="1" />
    </vehicle>
    <vehicle id="p208" type="bg" depart="1.00" departPos="12.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c6d.e" duration="4228.25" parking="1" />
    </vehicle>
    <vehicle id="p213" type="bg" depart="1.00" departPos="20.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c9u.e" duration="4434.64" parking="1" />
    </vehicle>
    <vehicle id="p219" type="bg" depart="1.00" departPos="27.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c12u.e" duration="1463.64" parking="1" />
    </vehicle>
    <vehicle id="p224" type="bg" depart="1.00" departPos="35.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c15u.e" duration="2211.50" parking="1" />
    </vehicle>
    <vehicle id="p229" type="bg" depart="1.00" departPos="45.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c19d.e" duration="1153.88" parking="1" />
    </vehicle>
    <vehicle id="p234" type="bg" depart="1.00" departPos="55.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c23d.e" duration="6502.54" parking="1" />
    </vehicle>
    <vehicle id="p240" type="bg" depart="1.00" departPos="62.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c26d.e" duration="2189.61" parking="1" />
    </vehicle>
    <vehicle id="p236" type="bg" depart="1.50" departPos="57.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c24d.e" duration="46.62" parking="1" />
    </vehicle>
    <vehicle id="p60" type="bg" depart="1.50" departPos="37.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c16d.e" duration="30.52" parking="1" />
    </vehicle>
    <vehicle id="p225" type="bg" depart="1.50" departPos="37.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c16u.e" duration="97.57" parking="1" />
    </vehicle>
    <vehicle id="p87" type="bg" depart="1.50" departPos="15.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c7u.e" duration="87.66" parking="1" />
    </vehicle>
    <vehicle id="p204" type="bg" depart="1.50" departPos="7.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c4u.e" duration="210.50" parking="1" />
    </vehicle>
    <vehicle id="p151" type="bg" depart="1.50" departPos="45.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c19d.e" duration="194.05" parking="1" />
    </vehicle>
    <vehicle id="p29" type="bg" depart="1.50" departPos="50.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c21u.e" duration="245.84" parking="1" />
    </vehicle>
    <vehicle id="p18" type="bg" depart="1.50" departPos="32.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c14d.e" duration="343.46" parking="1" />
    </vehicle>
    <vehicle id="p185" type="bg" depart="1.50" departPos="37.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c16d.e" duration="521.70" parking="1" />
    </vehicle>
    <vehicle id="p130" type="bg" depart="1.50" departPos="15.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c7d.e" duration="544.36" parking="1" />
    </vehicle>
    <vehicle id="p164" type="bg" depart="1.50" departPos="7.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c4d.e" duration="544.67" parking="1" />
    </vehicle>
    <vehicle id="p4" type="bg" depart="1.50" departPos="10.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c5u.e" duration="892.36" parking="1" />
    </vehicle>
    <vehicle id="p9" type="bg" depart="1.50" departPos="17.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c8u.e" duration="1575.06" parking="1" />
    </vehicle>
    <vehicle id="p13" type="bg" depart="1.50" departPos="25.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c11d.e" duration="695.60" parking="1" />
    </vehicle>
    <vehicle id="p24" type="bg" depart="1.50" departPos="42.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c18u.e" duration="655.61" parking="1" />
    </vehicle>
    <vehicle id="p35" type="bg" depart="1.50" departPos="57.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c24u.e" duration="999.99" parking="1" />
    </vehicle>
    <vehicle id="p43" type="bg" depart="1.50" departPos="5.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c3d.e" duration="8580.23" parking="1" />
    </vehicle>
    <vehicle id="p52" type="bg" depart="1.50" departPos="22.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c10d.e" duration="876.48" parking="1" />
    </vehicle>
    <vehicle id="p56" type="bg" depart="1.50" departPos="30.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c13d.e" duration="6402.15" parking="1" />
    </vehicle>
    <vehicle id="p66" type="bg" depart="1.50" departPos="45.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c19d.e" duration="860.22" parking="1" />
    </vehicle>
    <vehicle id="p71" type="bg" depart="1.50" departPos="52.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c22d.e" duration="1027.01" parking="1" />
    </vehicle>
    <vehicle id="p76" type="bg" depart="1.50" departPos="60.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c25d.e" duration="1490.96" parking="1" />
    </vehicle>
    <vehicle id="p82" type="bg" depart="1.50" departPos="7.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c4u.e" duration="2234.83" parking="1" />
    </vehicle>
    <vehicle id="p92" type="bg" depart="1.50" departPos="22.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c10u.e" duration="2228.33" parking="1" />
    </vehicle>
    <vehicle id="p98" type="bg" depart="1.50" departPos="30.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c13u.e" duration="5120.59" parking="1" />
    </vehicle>
    <vehicle id="p103" type="bg" depart="1.50" departPos="40.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c17d.e" duration="796.49" parking="1" />
    </vehicle>
    <vehicle id="p108" type="bg" depart="1.50" departPos="47.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c20d.e" duration="678.98" parking="1" />
    </vehicle>
    <vehicle id="p114" type="bg" depart="1.50" departPos="55.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c23d.e" duration="1865.20" parking="1" />
    </vehicle>
    <vehicle id="p120" type="bg" depart="1.50" departPos="62.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c26d.e" duration="1371.19" parking="1" />
    </vehicle>
    <vehicle id="p124" type="bg" depart="1.50" departPos="5.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c3d.e" duration="985.53" parking="1" />
    </vehicle>
    <vehicle id="p135" type="bg" depart="1.50" departPos="22.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c10u.e" duration="1361.07" parking="1" />
    </vehicle>
    <vehicle id="p141" type="bg" depart="1.50" departPos="30.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c13u.e" duration="3035.92" parking="1" />
    </vehicle>
    <vehicle id="p146" type="bg" depart="1.50" departPos="37.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c16d.e" duration="1683.72" parking="1" />
    </vehicle>
    <vehicle id="p155" type="bg" depart="1.50" departPos="52.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c22d.e" duration="2034.54" parking="1" />
    </vehicle>
    <vehicle id="p169" type="bg" depart="1.50" departPos="15.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c7d.e" duration="1509.41" parking="1" />
    </vehicle>
    <vehicle id="p174" type="bg" depart="1.50" departPos="22.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c10d.e" duration="1599.42" parking="1" />
    </vehicle>
    <vehicle id="p179" type="bg" depart="1.50" departPos="30.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c13d.e" duration="1956.51" parking="1" />
    </vehicle>
    <vehicle id="p191" type="bg" depart="1.50" departPos="45.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c19d.e" duration="1902.96" parking="1" />
    </vehicle>
    <vehicle id="p195" type="bg" depart="1.50" departPos="55.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c23u.e" duration="1590.52" parking="1" />
    </vehicle>
    <vehicle id="p200" type="bg" depart="1.50" departPos="62.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c26u.e" duration="5279.73" parking="1" />
    </vehicle>
    <vehicle id="p209" type="bg" depart="1.50" departPos="15.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c7u.e" duration="5884.50" parking="1" />
    </vehicle>
    <vehicle id="p215" type="bg" depart="1.50" departPos="22.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c10u.e" duration="2253.66" parking="1" />
    </vehicle>
    <vehicle id="p220" type="bg" depart="1.50" departPos="30.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c13u.e" duration="1086.03" parking="1" />
    </vehicle>
    <vehicle id="p231" type="bg" depart="1.50" departPos="47.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c20d.e" duration="613.02" parking="1" />
    </vehicle>
    <vehicle id="p99" type="bg" depart="2.00" departPos="30.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c13d.e" duration="14.68" parking="1" />
    </vehicle>
    <vehicle id="p157" type="bg" depart="2.00" departPos="55.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c23d.e" duration="106.26" parking="1" />
    </vehicle>
    <vehicle id="p5" type="bg" depart="2.00" departPos="10.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c5d.e" duration="104.86" parking="1" />
    </vehicle>
    <vehicle id="p67" type="bg" depart="2.00" departPos="47.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c20d.e" duration="130.94" parking="1" />
    </vehicle>
    <vehicle id="p221" type="bg" depart="2.00" departPos="30.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c13d.e" duration="233.99" parking="1" />
    </vehicle>
    <vehicle id="p110" type="bg" depart="2.00" departPos="50.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c21d.e" duration="264.78" parking="1" />
    </vehicle>
    <vehicle id="p61" type="bg" depart="2.00" departPos="40.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c17u.e" duration="312.23" parking="1" />
    </vehicle>
    <vehicle id="p105" type="bg" depart="2.00" departPos="42.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c18d.e" duration="364.04" parking="1" />
    </vehicle>
    <vehicle id="p44" type="bg" depart="2.00" departPos="7.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c4u.e" duration="428.88" parking="1" />
    </vehicle>
    <vehicle id="p171" type="bg" depart="2.00" departPos="17.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c8d.e" duration="499.82" parking="1" />
    </vehicle>
    <vehicle id="p14" type="bg" depart="2.00" departPos="27.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c12d.e" duration="1642.76" parking="1" />
    </vehicle>
    <vehicle id="p19" type="bg" depart="2.00" departPos="35.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c15u.e" duration="1679.63" parking="1" />
    </vehicle>
    <vehicle id="p25" type="bg" depart="2.00" departPos="42.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c18d.e" duration="1534.89" parking="1" />
    </vehicle>
    <vehicle id="p30" type="bg" depart="2.00" departPos="50.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c21d.e" duration="3166.18" parking="1" />
    </vehicle>
    <vehicle id="p36" type="bg" depart="2.00" departPos="57.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c24d.e" duration="2350.68" parking="1" />
    </vehicle>
    <vehicle id="p72" type="bg" depart="2.00" departPos="55.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c23u.e" duration="872.09" parking="1" />
    </vehicle>
    <vehicle id="p77" type="bg" depart="2.00" departPos="62.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c26u.e" duration="2362.06" parking="1" />
    </vehicle>
    <vehicle id="p86" type="bg" depart="2.00" departPos="12.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c6d.e" duration="632.56" parking="1" />
    </vehicle>
    <vehicle id="p93" type="bg" depart="2.00" departPos="22.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c10d.e" duration="3451.34" parking="1" />
    </vehicle>
    <vehicle id="p116" type="bg" depart="2.00" departPos="57.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c24d.e" duration="2112.74" parking="1" />
    </vehicle>
    <vehicle id="p125" type="bg" depart="2.00" departPos="7.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c4u.e" duration="939.22" parking="1" />
    </vehicle>
    <vehicle id="p134" type="bg" depart="2.00" departPos="20.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c9d.e" duration="1637.50" parking="1" />
    </vehicle>
    <vehicle id="p140" type="bg" depart="2.00" departPos="27.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c12d.e" duration="2873.06" parking="1" />
    </vehicle>
    <vehicle id="p149" type="bg" depart="2.00" departPos="42.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c18u.e" duration="1163.01" parking="1" />
    </vehicle>
    <vehicle id="p166" type="bg" depart="2.00" departPos="10.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c5d.e" duration="1263.69" parking="1" />
    </vehicle>
    <vehicle id="p176" type="bg" depart="2.00" departPos="25.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c11d.e" duration="880.31" parking="1" />
    </vehicle>
    <vehicle id="p181" type="bg" depart="2.00" departPos="32.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c14d.e" duration="4743.18" parking="1" />
    </vehicle>
    <vehicle id="p187" type="bg" depart="2.00" departPos="40.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c17d.e" duration="2378.71" parking="1" />
    </vehicle>
    <vehicle id="p196" type="bg" depart="2.00" departPos="55.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c23d.e" duration="657.53" parking="1" />
    </vehicle>
    <vehicle id="p205" type="bg" depart="2.00" departPos="7.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c4d.e" duration="3102.04" parking="1" />
    </vehicle>
    <vehicle id="p210" type="bg" depart="2.00" departPos="15.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c7d.e" duration="757.47" parking="1" />
    </vehicle>
    <vehicle id="p216" type="bg" depart="2.00" departPos="22.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c10d.e" duration="3097.17" parking="1" />
    </vehicle>
    <vehicle id="p226" type="bg" depart="2.00" departPos="37.50">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c16d.e" duration="818.27" parking="1" />
    </vehicle>
    <vehicle id="p237" type="bg" depart="2.00" departPos="60.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c25u.e" duration="1831.42" parking="1" />
    </vehicle>
    <vehicle id="p45" type="bg" depart="2.50" departPos="7.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c4d.e" duration="64.62" parking="1" />
    </vehicle>
    <vehicle id="p32" type="bg" depart="2.50" departPos="52.50">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c22d.e" duration="193.39" parking="1" />
    </vehicle>
    <vehicle id="p20" type="bg" depart="2.50" departPos="35.00">
        <route edges="r1.e r2c27.s r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r1c15d.e" duration="294.14" parking="1" />
    </vehicle>
    <vehicle id="p62" type="bg" depart="2.50" departPos="40.00">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c17d.e" duration="329.61" parking="1" />
    </vehicle>
    <vehicle id="p142" type="bg" depart="2.50" departPos="30.00">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c13d.e" duration="476.34" parking="1" />
    </vehicle>
    <vehicle id="p78" type="bg" depart="2.50" departPos="62.50">
        <route edges="r2.e r3c27.s r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r2c26d.e" duration="2334.40" parking="1" />
    </vehicle>
    <vehicle id="p88" type="bg" depart="2.50" departPos="15.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c7d.e" duration="1845.11" parking="1" />
    </vehicle>
    <vehicle id="p97" type="bg" depart="2.50" departPos="27.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c12d.e" duration="717.40" parking="1" />
    </vehicle>
    <vehicle id="p112" type="bg" depart="2.50" departPos="52.50">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c22d.e" duration="7373.89" parking="1" />
    </vehicle>
    <vehicle id="p118" type="bg" depart="2.50" departPos="60.00">
        <route edges="r3.e r4c27.s r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r3c25d.e" duration="1438.78" parking="1" />
    </vehicle>
    <vehicle id="p126" type="bg" depart="2.50" departPos="7.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c4d.e" duration="3074.34" parking="1" />
    </vehicle>
    <vehicle id="p136" type="bg" depart="2.50" departPos="22.50">
        <route edges="r4.e r5c27.s r6c27.s exit leave" />
        <stop parkingArea="r4c10d.e" duration="2214.66" parking="1" />
    </vehicle>
    <vehicle id="p183" type="bg" depart="2.50" departPos="35.00">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c15d.e" duration="6813.30" parking="1" />
    </vehicle>
    <vehicle id="p189" type="bg" depart="2.50" departPos="42.50">
        <route edges="r5.e r6c27.s exit leave" />
        <stop parkingArea="r5c18d.e" duration="2894.30" parking="1" />
    </vehicle>
    <vehicle id="p214" type="bg" depart="2.50" departPos="20.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c9d.e" duration="1365.22" parking="1" />
    </vehicle>
    <vehicle id="p238" type="bg" depart="2.50" departPos="60.00">
        <route edges="r6.e exit leave" />
        <stop parkingArea="r6c25d.e" duration="1763.71" parking="1" />
    </vehicle>
    <vehicle id="a241" type="bg" depart="41.00">
        <route edges="entrance r6c27.w r5c27.n r5.w r6c1.s r6.e exit leave" />
        <stop parkingArea="r5c20d.w" duration="847.08" parking="1" />
    </vehicle>
    <vehicle id="a242" type="bg" depart="84.50">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r2c27.n r1c27.n r1.w r2c1.s r3c1.s r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r1c8d.w" duration="1102.97" parking="1" />
    </vehicle>
    <vehicle id="a243" type="bg" depart="112.00">
        <route edges="entrance r6c27.w r5c27.n r5.w r6c1.s r6.e exit leave" />
        <stop parkingArea="r5c4u.w" duration="1755.76" parking="1" />
    </vehicle>
    <vehicle id="a244" type="bg" depart="139.50">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r2c27.n r2.w r3c1.s r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r2c5u.w" duration="722.46" parking="1" />
    </vehicle>
    <vehicle id="a245" type="bg" depart="174.50">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r2c27.n r2.w r3c1.s r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r2c14u.w" duration="3052.05" parking="1" />
    </vehicle>
    <vehicle id="a246" type="bg" depart="208.00">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r2c27.n r1c27.n r1.w r2c1.s r3c1.s r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r1c3u.w" duration="1652.72" parking="1" />
    </vehicle>
    <vehicle id="a247" type="bg" depart="233.00">
        <route edges="entrance r6c27.w r5c27.n r5.w r6c1.s r6.e exit leave" />
        <stop parkingArea="r5c6d.w" duration="2118.38" parking="1" />
    </vehicle>
    <vehicle id="a248" type="bg" depart="301.00">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r2c27.n r2.w r3c1.s r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r2c9u.w" duration="266.70" parking="1" />
    </vehicle>
    <vehicle id="a249" type="bg" depart="304.00">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r2c27.n r1c27.n r1.w r2c1.s r3c1.s r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r1c15d.w" duration="2484.24" parking="1" />
    </vehicle>
    <vehicle id="a250" type="bg" depart="307.00">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r4.w r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r4c16u.w" duration="528.39" parking="1" />
    </vehicle>
    <vehicle id="a251" type="bg" depart="342.00">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r4.w r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r4c14u.w" duration="137.05" parking="1" />
    </vehicle>
    <vehicle id="a252" type="bg" depart="352.00">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r2c27.n r2.w r3c1.s r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r2c7u.w" duration="404.75" parking="1" />
    </vehicle>
    <vehicle id="a253" type="bg" depart="356.00">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r4.w r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r4c23d.w" duration="322.20" parking="1" />
    </vehicle>
    <vehicle id="a254" type="bg" depart="359.00">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r2c27.n r1c27.n r1.w r2c1.s r3c1.s r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r1c16u.w" duration="359.50" parking="1" />
    </vehicle>
    <vehicle id="a255" type="bg" depart="372.00">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r3.w r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r3c14u.w" duration="346.48" parking="1" />
    </vehicle>
    <vehicle id="a256" type="bg" depart="375.00">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r4.w r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r4c18d.w" duration="138.11" parking="1" />
    </vehicle>
    <vehicle id="a257" type="bg" depart="378.00">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r2c27.n r2.w r3c1.s r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r2c11u.w" duration="83.94" parking="1" />
    </vehicle>
    <vehicle id="a258" type="bg" depart="381.00">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r2c27.n r2.w r3c1.s r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r2c14d.w" duration="421.93" parking="1" />
    </vehicle>
    <vehicle id="a259" type="bg" depart="384.50">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r2c27.n r1c27.n r1.w r2c1.s r3c1.s r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r1c2u.w" duration="1905.52" parking="1" />
    </vehicle>
    <vehicle id="a260" type="bg" depart="388.00">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r2c27.n r2.w r3c1.s r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r2c20d.w" duration="4481.49" parking="1" />
    </vehicle>
    <vehicle id="a261" type="bg" depart="401.00">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r2c27.n r2.w r3c1.s r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r2c11d.w" duration="1771.62" parking="1" />
    </vehicle>
    <vehicle id="a262" type="bg" depart="404.50">
        <route edges="entrance r6c27.w r6.w r5c1.n r5.e r6c27.s exit leave" />
        <stop parkingArea="r6c6u.w" duration="2443.86" parking="1" />
    </vehicle>
    <vehicle id="a263" type="bg" depart="414.00">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r2c27.n r1c27.n r1.w r2c1.s r3c1.s r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r1c3d.w" duration="4813.12" parking="1" />
    </vehicle>
    <vehicle id="a264" type="bg" depart="418.50">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r2c27.n r1c27.n r1.w r2c1.s r3c1.s r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r1c9u.w" duration="820.41" parking="1" />
    </vehicle>
    <vehicle id="a265" type="bg" depart="421.50">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r4.w r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r4c15d.w" duration="411.47" parking="1" />
    </vehicle>
    <vehicle id="a266" type="bg" depart="425.00">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r2c27.n r1c27.n r1.w r2c1.s r3c1.s r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r1c14d.w" duration="3584.00" parking="1" />
    </vehicle>
    <vehicle id="a267" type="bg" depart="428.00">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r2c27.n r2.w r3c1.s r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r2c4d.w" duration="181.17" parking="1" />
    </vehicle>
    <vehicle id="a268" type="bg" depart="431.00">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r2c27.n r2.w r3c1.s r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r2c24u.w" duration="405.03" parking="1" />
    </vehicle>
    <vehicle id="a269" type="bg" depart="434.50">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r2c27.n r1c27.n r1.w r2c1.s r3c1.s r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r1c20d.w" duration="2992.76" parking="1" />
    </vehicle>
    <vehicle id="a270" type="bg" depart="437.50">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r4.w r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r4c21u.w" duration="1392.36" parking="1" />
    </vehicle>
    <vehicle id="a271" type="bg" depart="454.50">
        <route edges="entrance r6c27.w r5c27.n r5.w r6c1.s r6.e exit leave" />
        <stop parkingArea="r5c22d.w" duration="3199.75" parking="1" />
    </vehicle>
    <vehicle id="a272" type="bg" depart="457.50">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r2c27.n r1c27.n r1.w r2c1.s r3c1.s r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r1c12u.w" duration="831.19" parking="1" />
    </vehicle>
    <vehicle id="a273" type="bg" depart="462.00">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r2c27.n r2.w r3c1.s r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r2c16d.w" duration="3941.83" parking="1" />
    </vehicle>
    <vehicle id="a274" type="bg" depart="465.00">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r2c27.n r2.w r3c1.s r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r2c5d.w" duration="150.88" parking="1" />
    </vehicle>
    <vehicle id="a275" type="bg" depart="468.00">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r3.w r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r3c17u.w" duration="107.42" parking="1" />
    </vehicle>
    <vehicle id="a276" type="bg" depart="476.00">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r4.w r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r4c15u.w" duration="316.97" parking="1" />
    </vehicle>
    <vehicle id="a277" type="bg" depart="480.00">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r2c27.n r2.w r3c1.s r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r2c2d.w" duration="328.27" parking="1" />
    </vehicle>
    <vehicle id="a278" type="bg" depart="483.00">
        <route edges="entrance r6c27.w r6.w r5c1.n r5.e r6c27.s exit leave" />
        <stop parkingArea="r6c16u.w" duration="29.49" parking="1" />
    </vehicle>
    <vehicle id="a279" type="bg" depart="486.00">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r2c27.n r2.w r3c1.s r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r2c6d.w" duration="815.68" parking="1" />
    </vehicle>
    <vehicle id="a280" type="bg" depart="498.00">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r3.w r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r3c6u.w" duration="2575.90" parking="1" />
    </vehicle>
    <vehicle id="a281" type="bg" depart="504.00">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r2c27.n r2.w r3c1.s r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r2c4u.w" duration="14.66" parking="1" />
    </vehicle>
    <vehicle id="a282" type="bg" depart="515.50">
        <route edges="entrance r6c27.w r5c27.n r5.w r6c1.s r6.e exit leave" />
        <stop parkingArea="r5c8u.w" duration="1944.31" parking="1" />
    </vehicle>
    <vehicle id="a283" type="bg" depart="519.50">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r3.w r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r3c26u.w" duration="4672.54" parking="1" />
    </vehicle>
    <vehicle id="a284" type="bg" depart="522.50">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r2c27.n r1c27.n r1.w r2c1.s r3c1.s r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r1c26u.w" duration="2107.33" parking="1" />
    </vehicle>
    <vehicle id="a285" type="bg" depart="525.50">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r2c27.n r1c27.n r1.w r2c1.s r3c1.s r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r1c4d.w" duration="2211.24" parking="1" />
    </vehicle>
    <vehicle id="a286" type="bg" depart="538.00">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r2c27.n r1c27.n r1.w r2c1.s r3c1.s r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r1c25u.w" duration="399.51" parking="1" />
    </vehicle>
    <vehicle id="a287" type="bg" depart="548.00">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r2c27.n r1c27.n r1.w r2c1.s r3c1.s r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r1c7u.w" duration="482.95" parking="1" />
    </vehicle>
    <vehicle id="a288" type="bg" depart="557.00">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r2c27.n r1c27.n r1.w r2c1.s r3c1.s r4c1.s r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r1c21u.w" duration="749.75" parking="1" />
    </vehicle>
    <vehicle id="a289" type="bg" depart="586.00">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r4.w r5c1.s r6c1.s r6.e exit leave" />
        <stop parkingArea="r4c19d.w" duration="6588.65" parking="1" />
    </vehicle>
    <vehicle id="a290" type="bg" depart="600.50">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r2c27.n r2.w r3c1.s r4c1.s r5c1.s r6c1.s r6.e exit leave" />
    </vehicle>
    <vehicle id="a291" type="bg" depart="603.50">
        <route edges="entrance r6c27.w r5c27.n r5.w r6c1.s r6.e exit leave" />
    </vehicle>
    <vehicle id="ego" type="ego" depart="606.50" departSpeed="1.6475" speedFactor="1.0000">
        <route edges="entrance r6c27.w r5c27.n r5.w" />
        <stop parkingArea="r5c15u.w" duration="1000000.00" parking="1" />
    </vehicle>
    <vehicle id="a292" type="bg" depart="611.50">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r3c27.n r3.w r4c1.s r5c1.s r6c1.s r6.e exit leave" />
    </vehicle>
    <vehicle id="a293" type="bg" depart="621.00">
        <route edges="entrance r6c27.w r5c27.n r5.w r6c1.s r6.e exit leave" />
    </vehicle>
    <vehicle id="a294" type="bg" depart="624.00">
        <route edges="entrance r6c27.w r5c27.n r4c27.n r4.w r5c1.s r6c1.s r6.e exit leave" />
    </vehicle>
</routes>
