<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="entrance" from="outside" to="gate" numLanes="1" speed="13.89" width="3.2" length="20.0000"/>
    <edge id="r5c20.w" from="gate" to="r5c20" numLanes="1" speed="13.89" width="3.2" length="2.7000"/>
    <edge id="exit" from="r5c20" to="gate" numLanes="1" speed="13.89" width="3.2" length="2.7000"/>
    <edge id="leave" from="gate" to="outside" numLanes="1" speed="13.89" width="3.2" length="20.0000"/>
    <edge id="r1.e" from="r1c1" to="r1c20" numLanes="1" speed="13.89" width="3.2" length="51.3000"/>
    <edge id="r1.w" from="r1c20" to="r1c1" numLanes="1" speed="13.89" width="3.2" length="51.3000"/>
    <edge id="r2.e" from="r2c1" to="r2c20" numLanes="1" speed="13.89" width="3.2" length="51.3000"/>
    <edge id="r2.w" from="r2c20" to="r2c1" numLanes="1" speed="13.89" width="3.2" length="51.3000"/>
    <edge id="r3.e" from="r3c1" to="r3c20" numLanes="1" speed="13.89" width="3.2" length="51.3000"/>
    <edge id="r3.w" from="r3c20" to="r3c1" numLanes="1" speed="13.89" width="3.2" length="51.3000"/>
    <edge id="r4.e" from="r4c1" to="r4c20" numLanes="1" speed="13.89" width="3.2" length="51.3000"/>
    <edge id="r4.w" from="r4c20" to="r4c1" numLanes="1" speed="13.89" width="3.2" length="51.3000"/>
    <edge id="r5.e" from="r5c1" to="r5c20" numLanes="1" speed="13.89" width="3.2" length="51.3000"/>
    <edge id="r5.w" from="r5c20" to="r5c1" numLanes="1" speed="13.89" width="3.2" length="51.3000"/>
    <edge id="r2c1.s" from="r1c1" to="r2c1" numLanes="1" speed="13.89" width="3.2" length="19.0000"/>
    <edge id="r2c20.s" from="r1c20" to="r2c20" numLanes="1" speed="13.89" width="3.2" length="19.0000"/>
    <edge id="r1c1.n" from="r2c1" to="r1c1" numLanes="1" speed="13.89" width="3.2" length="19.0000"/>
    <edge id="r3c1.s" from="r2c1" to="r3c1" numLanes="1" speed="13.89" width="3.2" length="19.0000"/>
    <edge id="r1c20.n" from="r2c20" to="r1c20" numLanes="1" speed="13.89" width="3.2" length="19.0000"/>
    <edge id="r3c20.s" from="r2c20" to="r3c20" numLanes="1" speed="13.89" width="3.2" length="19.0000"/>
    <edge id="r2c1.n" from="r3c1" to="r2c1" numLanes="1" speed="13.89" width="3.2" length="19.0000"/>
    <edge id="r4c1.s" from="r3c1" to="r4c1" numLanes="1" speed="13.89" width="3.2" length="19.0000"/>
    <edge id="r2c20.n" from="r3c20" to="r2c20" numLanes="1" speed="13.89" width="3.2" length="19.0000"/>
    <edge id="r4c20.s" from="r3c20" to="r4c20" numLanes="1" speed="13.89" width="3.2" length="19.0000"/>
    <edge id="r3c1.n" from="r4c1" to="r3c1" numLanes="1" speed="13.89" width="3.2" length="19.0000"/>
    <edge id="r5c1.s" from="r4c1" to="r5c1" numLanes="1" speed="13.89" width="3.2" length="19.0000"/>
    <edge id="r3c20.n" from="r4c20" to="r3c20" numLanes="1" speed="13.89" width="3.2" length="19.0000"/>
    <edge id="r5c20.s" from="r4c20" to="r5c20" numLanes="1" speed="13.89" width="3.2" length="19.0000"/>
    <edge id="r4c1.n" from="r5c1" to="r4c1" numLanes="1" speed="13.89" width="3.2" length="19.0000"/>
    <edge id="r4c20.n" from="r5c20" to="r4c20" numLanes="1" speed="13.89" width="3.2" length="19.0000"/>
</edges>
