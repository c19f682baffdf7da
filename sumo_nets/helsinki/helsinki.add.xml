<?xml version="1.0" encoding="UTF-8"?>
<!-- Map data (c) OpenStreetMap contributors, ODbL 1.0 (openstreetmap.org/copyright) -->
<additional>
    <parkingArea id="pa-27558515_R00" lane="-27558515_0" startPos="0.06" endPos="2.56" roadsideCapacity="0" width="2.5" length="5">
        <space x="95.03" y="107.58" angle="84.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa-27558515_R01" lane="-27558515_0" startPos="2.56" endPos="5.06" roadsideCapacity="0" width="2.5" length="5">
        <space x="94.77" y="110.07" angle="84.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa-27558515_R02" lane="-27558515_0" startPos="5.06" endPos="7.56" roadsideCapacity="0" width="2.5" length="5">
        <space x="94.51" y="112.55" angle="84.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa-27558515_R03" lane="-27558515_0" startPos="7.56" endPos="10.06" roadsideCapacity="0" width="2.5" length="5">
        <space x="94.25" y="115.04" angle="84.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa-27558515_R04" lane="-27558515_0" startPos="10.06" endPos="12.56" roadsideCapacity="0" width="2.5" length="5">
        <space x="93.99" y="117.53" angle="84.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa-27558515_R05" lane="-27558515_0" startPos="12.56" endPos="15.06" roadsideCapacity="0" width="2.5" length="5">
        <space x="93.73" y="120.01" angle="84.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa-27558515_R06" lane="-27558515_0" startPos="15.06" endPos="17.56" roadsideCapacity="0" width="2.5" length="5">
        <space x="93.46" y="122.50" angle="84.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa-27558515_R07" lane="-27558515_0" startPos="17.56" endPos="20.06" roadsideCapacity="0" width="2.5" length="5">
        <space x="93.20" y="124.98" angle="84.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa-27558515_R08" lane="-27558515_0" startPos="20.06" endPos="22.56" roadsideCapacity="0" width="2.5" length="5">
        <space x="92.94" y="127.47" angle="84.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa-27558515_R09" lane="-27558515_0" startPos="22.56" endPos="25.06" roadsideCapacity="0" width="2.5" length="5">
        <space x="92.68" y="129.96" angle="84.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa-27558515_R10" lane="-27558515_0" startPos="25.06" endPos="27.56" roadsideCapacity="0" width="2.5" length="5">
        <space x="92.42" y="132.44" angle="84.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa-27558515_R11" lane="-27558515_0" startPos="27.56" endPos="30.06" roadsideCapacity="0" width="2.5" length="5">
        <space x="92.16" y="134.93" angle="84.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa-27558515_R12" lane="-27558515_0" startPos="30.06" endPos="32.56" roadsideCapacity="0" width="2.5" length="5">
        <space x="91.90" y="137.41" angle="84.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa-27558515_R13" lane="-27558515_0" startPos="32.56" endPos="35.06" roadsideCapacity="0" width="2.5" length="5">
        <space x="91.64" y="139.90" angle="84.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa-27558515_R14" lane="-27558515_0" startPos="35.06" endPos="37.56" roadsideCapacity="0" width="2.5" length="5">
        <space x="91.38" y="142.39" angle="84.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa-27558515_R15" lane="-27558515_0" startPos="42.56" endPos="45.06" roadsideCapacity="0" width="2.5" length="5">
        <space x="90.59" y="149.85" angle="84.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa-27558515_R16" lane="-27558515_0" startPos="45.06" endPos="47.56" roadsideCapacity="0" width="2.5" length="5">
        <space x="90.33" y="152.33" angle="84.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa-27558515_R17" lane="-27558515_0" startPos="47.56" endPos="50.06" roadsideCapacity="0" width="2.5" length="5">
        <space x="90.07" y="154.82" angle="84.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa-27558515_R18" lane="-27558515_0" startPos="50.06" endPos="52.56" roadsideCapacity="0" width="2.5" length="5">
        <space x="89.81" y="157.30" angle="84.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa-27558515_R19" lane="-27558515_0" startPos="52.56" endPos="55.06" roadsideCapacity="0" width="2.5" length="5">
        <space x="89.55" y="159.79" angle="84.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa-27558515_R20" lane="-27558515_0" startPos="55.06" endPos="57.56" roadsideCapacity="0" width="2.5" length="5">
        <space x="89.29" y="162.28" angle="84.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa-27558515_R21" lane="-27558515_0" startPos="57.56" endPos="60.06" roadsideCapacity="0" width="2.5" length="5">
        <space x="89.02" y="164.76" angle="84.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa-27558515_R22" lane="-27558515_0" startPos="60.06" endPos="62.56" roadsideCapacity="0" width="2.5" length="5">
        <space x="88.76" y="167.25" angle="84.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa-27558515_R23" lane="-27558515_0" startPos="62.56" endPos="65.06" roadsideCapacity="0" width="2.5" length="5">
        <space x="88.50" y="169.73" angle="84.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa-27558515_R24" lane="-27558515_0" startPos="65.06" endPos="67.56" roadsideCapacity="0" width="2.5" length="5">
        <space x="88.24" y="172.22" angle="84.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa-27558515_R25" lane="-27558515_0" startPos="67.56" endPos="70.06" roadsideCapacity="0" width="2.5" length="5">
        <space x="87.98" y="174.71" angle="84.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa27558515_R00" lane="27558515_0" startPos="7.58" endPos="10.08" roadsideCapacity="0" width="2.5" length="5">
        <space x="77.43" y="166.07" angle="264.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa27558515_R01" lane="27558515_0" startPos="10.08" endPos="12.58" roadsideCapacity="0" width="2.5" length="5">
        <space x="77.69" y="163.59" angle="264.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa27558515_R02" lane="27558515_0" startPos="12.58" endPos="15.08" roadsideCapacity="0" width="2.5" length="5">
        <space x="77.95" y="161.10" angle="264.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa27558515_R03" lane="27558515_0" startPos="15.08" endPos="17.58" roadsideCapacity="0" width="2.5" length="5">
        <space x="78.21" y="158.61" angle="264.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa27558515_R04" lane="27558515_0" startPos="17.58" endPos="20.08" roadsideCapacity="0" width="2.5" length="5">
        <space x="78.47" y="156.13" angle="264.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa27558515_R05" lane="27558515_0" startPos="20.08" endPos="22.58" roadsideCapacity="0" width="2.5" length="5">
        <space x="78.73" y="153.64" angle="264.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa27558515_R06" lane="27558515_0" startPos="37.58" endPos="40.08" roadsideCapacity="0" width="2.5" length="5">
        <space x="80.56" y="136.24" angle="264.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa27558515_R07" lane="27558515_0" startPos="40.08" endPos="42.58" roadsideCapacity="0" width="2.5" length="5">
        <space x="80.82" y="133.75" angle="264.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa27558515_R08" lane="27558515_0" startPos="42.58" endPos="45.08" roadsideCapacity="0" width="2.5" length="5">
        <space x="81.08" y="131.26" angle="264.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa27558515_R09" lane="27558515_0" startPos="45.08" endPos="47.58" roadsideCapacity="0" width="2.5" length="5">
        <space x="81.34" y="128.78" angle="264.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa27558515_R10" lane="27558515_0" startPos="47.58" endPos="50.08" roadsideCapacity="0" width="2.5" length="5">
        <space x="81.61" y="126.29" angle="264.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa27558515_R11" lane="27558515_0" startPos="50.08" endPos="52.58" roadsideCapacity="0" width="2.5" length="5">
        <space x="81.87" y="123.81" angle="264.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa27558515_R12" lane="27558515_0" startPos="52.58" endPos="55.08" roadsideCapacity="0" width="2.5" length="5">
        <space x="82.13" y="121.32" angle="264.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa27558515_R13" lane="27558515_0" startPos="55.08" endPos="57.58" roadsideCapacity="0" width="2.5" length="5">
        <space x="82.39" y="118.83" angle="264.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa27558515_R14" lane="27558515_0" startPos="57.58" endPos="60.08" roadsideCapacity="0" width="2.5" length="5">
        <space x="82.65" y="116.35" angle="264.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa27558515_R15" lane="27558515_0" startPos="60.08" endPos="62.58" roadsideCapacity="0" width="2.5" length="5">
        <space x="82.91" y="113.86" angle="264.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
    <parkingArea id="pa27558515_R16" lane="27558515_0" startPos="62.58" endPos="65.08" roadsideCapacity="0" width="2.5" length="5">
        <space x="83.17" y="111.37" angle="264.0"/>
        <param key="osm.lot" value="27558514"/>
    </parkingArea>
</additional>
