<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="bg" maxSpeed="4" speedDev="0"/>
    <vType id="ego" maxSpeed="4" speedDev="0" emissionClass="HBEFA4/PC_petrol_Euro-4" color="red"/>
    <vType id="shadow" length="1" minGap="0"/>
    <vehicle id="p1" type="bg" depart="0.00" departPos="2.70">
        <route edges="r1c2.e r1c3.e r1c4.e r1c5.e r1c6.e r1c7.e r2c7.s r3c7.s exit leave" />
        <stop parkingArea="r1c2u.e" duration="10000000.00" parking="1" />
    </vehicle>
    <vehicle id="p7" type="bg" depart="0.00" departPos="2.70">
        <route edges="r1c5.e r1c6.e r1c7.e r2c7.s r3c7.s exit leave" />
        <stop parkingArea="r1c5u.e" duration="10000000.00" parking="1" />
    </vehicle>
    <vehicle id="p10" type="bg" depart="0.00" departPos="2.70">
        <route edges="r2c2.e r2c3.e r2c4.e r2c5.e r2c6.e r2c7.e r3c7.s exit leave" />
        <stop parkingArea="r2c2d.e" duration="10000000.00" parking="1" />
    </vehicle>
    <vehicle id="p13" type="bg" depart="0.00" departPos="2.70">
        <route edges="r2c5.e r2c6.e r2c7.e r3c7.s exit leave" />
        <stop parkingArea="r2c5u.e" duration="10000000.00" parking="1" />
    </vehicle>
    <vehicle id="p17" type="bg" depart="0.00" departPos="2.70">
        <route edges="r3c2.e r3c3.e r3c4.e r3c5.e r3c6.e r3c7.e exit leave" />
        <stop parkingArea="r3c2u.e" duration="10000000.00" parking="1" />
    </vehicle>
    <vehicle id="p22" type="bg" depart="0.00" departPos="2.70">
        <route edges="r3c5.e r3c6.e r3c7.e exit leave" />
        <stop parkingArea="r3c5d.e" duration="10000000.00" parking="1" />
    </vehicle>
    <vehicle id="p2" type="bg" depart="0.25" departPos="2.70">
        <route edges="r1c2.e r1c3.e r1c4.e r1c5.e r1c6.e r1c7.e r2c7.s r3c7.s exit leave" />
        <stop parkingArea="r1c2d.e" duration="10000000.00" parking="1" />
    </vehicle>
    <vehicle id="p8" type="bg" depart="0.25" departPos="2.70">
        <route edges="r1c5.e r1c6.e r1c7.e r2c7.s r3c7.s exit leave" />
        <stop parkingArea="r1c5d.e" duration="10000000.00" parking="1" />
    </vehicle>
    <vehicle id="p11" type="bg" depart="0.25" departPos="2.70">
        <route edges="r2c3.e r2c4.e r2c5.e r2c6.e r2c7.e r3c7.s exit leave" />
        <stop parkingArea="r2c3d.e" duration="10000000.00" parking="1" />
    </vehicle>
    <vehicle id="p15" type="bg" depart="0.25" departPos="2.70">
        <route edges="r2c6.e r2c7.e r3c7.s exit leave" />
        <stop parkingArea="r2c6u.e" duration="10000000.00" parking="1" />
    </vehicle>
    <vehicle id="p18" type="bg" depart="0.25" departPos="2.70">
        <route edges="r3c2.e r3c3.e r3c4.e r3c5.e r3c6.e r3c7.e exit leave" />
        <stop parkingArea="r3c2d.e" duration="10000000.00" parking="1" />
    </vehicle>
    <vehicle id="p23" type="bg" depart="0.25" departPos="2.70">
        <route edges="r3c6.e r3c7.e exit leave" />
        <stop parkingArea="r3c6d.e" duration="10000000.00" parking="1" />
    </vehicle>
    <vehicle id="p3" type="bg" depart="0.50" departPos="2.70">
        <route edges="r1c3.e r1c4.e r1c5.e r1c6.e r1c7.e r2c7.s r3c7.s exit leave" />
        <stop parkingArea="r1c3u.e" duration="10000000.00" parking="1" />
    </vehicle>
    <vehicle id="p9" type="bg" depart="0.50" departPos="2.70">
        <route edges="r1c6.e r1c7.e r2c7.s r3c7.s exit leave" />
        <stop parkingArea="r1c6d.e" duration="10000000.00" parking="1" />
    </vehicle>
    <vehicle id="p12" type="bg" depart="0.50" departPos="2.70">
        <route edges="r2c4.e r2c5.e r2c6.e r2c7.e r3c7.s exit leave" />
        <stop parkingArea="r2c4d.e" duration="10000000.00" parking="1" />
    </vehicle>
    <vehicle id="p19" type="bg" depart="0.50" departPos="2.70">
        <route edges="r3c3.e r3c4.e r3c5.e r3c6.e r3c7.e exit leave" />
        <stop parkingArea="r3c3d.e" duration="10000000.00" parking="1" />
    </vehicle>
    <vehicle id="p4" type="bg" depart="0.75" departPos="2.70">
        <route edges="r1c3.e r1c4.e r1c5.e r1c6.e r1c7.e r2c7.s r3c7.s exit leave" />
        <stop parkingArea="r1c3d.e" duration="10000000.00" parking="1" />
    </vehicle>
    <vehicle id="p14" type="bg" depart="0.75" departPos="2.70">
        <route edges="r2c5.e r2c6.e r2c7.e r3c7.s exit leave" />
        <stop parkingArea="r2c5d.e" duration="10000000.00" parking="1" />
    </vehicle>
    <vehicle id="p20" type="bg" depart="0.75" departPos="2.70">
        <route edges="r3c4.e r3c5.e r3c6.e r3c7.e exit leave" />
        <stop parkingArea="r3c4u.e" duration="10000000.00" parking="1" />
    </vehicle>
    <vehicle id="p5" type="bg" depart="1.00" departPos="2.70">
        <route edges="r1c4.e r1c5.e r1c6.e r1c7.e r2c7.s r3c7.s exit leave" />
        <stop parkingArea="r1c4u.e" duration="10000000.00" parking="1" />
    </vehicle>
    <vehicle id="p16" type="bg" depart="1.00" departPos="2.70">
        <route edges="r2c6.e r2c7.e r3c7.s exit leave" />
        <stop parkingArea="r2c6d.e" duration="10000000.00" parking="1" />
    </vehicle>
    <vehicle id="p21" type="bg" depart="1.00" departPos="2.70">
        <route edges="r3c4.e r3c5.e r3c6.e r3c7.e exit leave" />
        <stop parkingArea="r3c4d.e" duration="10000000.00" parking="1" />
    </vehicle>
    <vehicle id="p6" type="bg" depart="1.25" departPos="2.70">
        <route edges="r1c4.e r1c5.e r1c6.e r1c7.e r2c7.s r3c7.s exit leave" />
        <stop parkingArea="r1c4d.e" duration="10000000.00" parking="1" />
    </vehicle>
    <vehicle id="ego" type="ego" depart="1.75" departSpeed="4.00" speedFactor="1.0000">
        <route edges="entrance r3c7.w r3c7-r3c6 r3c6.w r3c5.w r3c4.w r3c3.w r3c2.w r3c1.w r2c1.n r2c1-r2c2 r2c2.e" />
        <stop parkingArea="r2c2u.e" duration="1000000.00" parking="1" />
    </vehicle>
</routes>
