<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="entrance" from="outside" to="gate" numLanes="1" speed="13.89" width="3.2" length="20.0000"/>
    <edge id="r3c7.w" from="gate" to="r3c7" numLanes="1" speed="13.89" width="3.2" length="2.7000"/>
    <edge id="exit" from="r3c7" to="gate" numLanes="1" speed="13.89" width="3.2" length="2.7000"/>
    <edge id="leave" from="gate" to="outside" numLanes="1" speed="13.89" width="3.2" length="20.0000"/>
    <edge id="r1.e" from="r1c1" to="r1c7" numLanes="1" speed="13.89" width="3.2" length="16.2000"/>
    <edge id="r1.w" from="r1c7" to="r1c1" numLanes="1" speed="13.89" width="3.2" length="16.2000"/>
    <edge id="r2.e" from="r2c1" to="r2c7" numLanes="1" speed="13.89" width="3.2" length="16.2000"/>
    <edge id="r2.w" from="r2c7" to="r2c1" numLanes="1" speed="13.89" width="3.2" length="16.2000"/>
    <edge id="r3.e" from="r3c1" to="r3c7" numLanes="1" speed="13.89" width="3.2" length="16.2000"/>
    <edge id="r3.w" from="r3c7" to="r3c1" numLanes="1" speed="13.89" width="3.2" length="16.2000"/>
    <edge id="r2c1.s" from="r1c1" to="r2c1" numLanes="1" speed="13.89" width="3.2" length="19.0000"/>
    <edge id="r2c7.s" from="r1c7" to="r2c7" numLanes="1" speed="13.89" width="3.2" length="19.0000"/>
    <edge id="r1c1.n" from="r2c1" to="r1c1" numLanes="1" speed="13.89" width="3.2" length="19.0000"/>
    <edge id="r3c1.s" from="r2c1" to="r3c1" numLanes="1" speed="13.89" width="3.2" length="19.0000"/>
    <edge id="r1c7.n" from="r2c7" to="r1c7" numLanes="1" speed="13.89" width="3.2" length="19.0000"/>
    <edge id="r3c7.s" from="r2c7" to="r3c7" numLanes="1" speed="13.89" width="3.2" length="19.0000"/>
    <edge id="r2c1.n" from="r3c1" to="r2c1" numLanes="1" speed="13.89" width="3.2" length="19.0000"/>
    <edge id="r2c7.n" from="r3c7" to="r2c7" numLanes="1" speed="13.89" width="3.2" length="19.0000"/>
</edges>
