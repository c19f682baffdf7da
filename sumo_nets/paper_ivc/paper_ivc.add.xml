<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <parkingArea id="r1c2u.e" lane="r1.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="2.70" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c2u.w" lane="r1.w_0" startPos="45.90" endPos="48.60" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="2.70" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c2d.e" lane="r1.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="2.70" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c2d.w" lane="r1.w_0" startPos="45.90" endPos="48.60" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="2.70" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c3u.e" lane="r1.e_0" startPos="2.70" endPos="5.40" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="5.40" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c3u.w" lane="r1.w_0" startPos="43.20" endPos="45.90" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="5.40" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c3d.e" lane="r1.e_0" startPos="2.70" endPos="5.40" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="5.40" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c3d.w" lane="r1.w_0" startPos="43.20" endPos="45.90" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="5.40" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c4u.e" lane="r1.e_0" startPos="5.40" endPos="8.10" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="8.10" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c4u.w" lane="r1.w_0" startPos="40.50" endPos="43.20" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="8.10" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c4d.e" lane="r1.e_0" startPos="5.40" endPos="8.10" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="8.10" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c4d.w" lane="r1.w_0" startPos="40.50" endPos="43.20" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="8.10" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c5u.e" lane="r1.e_0" startPos="8.10" endPos="10.80" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="10.80" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c5u.w" lane="r1.w_0" startPos="37.80" endPos="40.50" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="10.80" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c5d.e" lane="r1.e_0" startPos="8.10" endPos="10.80" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="10.80" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c5d.w" lane="r1.w_0" startPos="37.80" endPos="40.50" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="10.80" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c6u.e" lane="r1.e_0" startPos="10.80" endPos="13.50" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="13.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c6u.w" lane="r1.w_0" startPos="35.10" endPos="37.80" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="13.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c6d.e" lane="r1.e_0" startPos="10.80" endPos="13.50" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="13.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c6d.w" lane="r1.w_0" startPos="35.10" endPos="37.80" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="13.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c7u.e" lane="r1.e_0" startPos="13.50" endPos="16.20" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="16.20" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c7u.w" lane="r1.w_0" startPos="32.40" endPos="35.10" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="16.20" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c7d.e" lane="r1.e_0" startPos="13.50" endPos="16.20" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="16.20" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c7d.w" lane="r1.w_0" startPos="32.40" endPos="35.10" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="16.20" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c8u.e" lane="r1.e_0" startPos="16.20" endPos="18.90" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="18.90" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c8u.w" lane="r1.w_0" startPos="29.70" endPos="32.40" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="18.90" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c8d.e" lane="r1.e_0" startPos="16.20" endPos="18.90" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="18.90" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c8d.w" lane="r1.w_0" startPos="29.70" endPos="32.40" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="18.90" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c9u.e" lane="r1.e_0" startPos="18.90" endPos="21.60" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="21.60" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c9u.w" lane="r1.w_0" startPos="27.00" endPos="29.70" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="21.60" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c9d.e" lane="r1.e_0" startPos="18.90" endPos="21.60" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="21.60" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c9d.w" lane="r1.w_0" startPos="27.00" endPos="29.70" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="21.60" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c10u.e" lane="r1.e_0" startPos="21.60" endPos="24.30" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="24.30" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c10u.w" lane="r1.w_0" startPos="24.30" endPos="27.00" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="24.30" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c10d.e" lane="r1.e_0" startPos="21.60" endPos="24.30" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="24.30" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c10d.w" lane="r1.w_0" startPos="24.30" endPos="27.00" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="24.30" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c11u.e" lane="r1.e_0" startPos="24.30" endPos="27.00" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="27.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c11u.w" lane="r1.w_0" startPos="21.60" endPos="24.30" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="27.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c11d.e" lane="r1.e_0" startPos="24.30" endPos="27.00" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="27.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c11d.w" lane="r1.w_0" startPos="21.60" endPos="24.30" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="27.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c12u.e" lane="r1.e_0" startPos="27.00" endPos="29.70" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="29.70" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c12u.w" lane="r1.w_0" startPos="18.90" endPos="21.60" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="29.70" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c12d.e" lane="r1.e_0" startPos="27.00" endPos="29.70" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="29.70" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c12d.w" lane="r1.w_0" startPos="18.90" endPos="21.60" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="29.70" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c13u.e" lane="r1.e_0" startPos="29.70" endPos="32.40" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="32.40" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c13u.w" lane="r1.w_0" startPos="16.20" endPos="18.90" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="32.40" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c13d.e" lane="r1.e_0" startPos="29.70" endPos="32.40" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="32.40" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c13d.w" lane="r1.w_0" startPos="16.20" endPos="18.90" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="32.40" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c14u.e" lane="r1.e_0" startPos="32.40" endPos="35.10" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="35.10" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c14u.w" lane="r1.w_0" startPos="13.50" endPos="16.20" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="35.10" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c14d.e" lane="r1.e_0" startPos="32.40" endPos="35.10" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="35.10" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c14d.w" lane="r1.w_0" startPos="13.50" endPos="16.20" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="35.10" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c15u.e" lane="r1.e_0" startPos="35.10" endPos="37.80" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="37.80" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c15u.w" lane="r1.w_0" startPos="10.80" endPos="13.50" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="37.80" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c15d.e" lane="r1.e_0" startPos="35.10" endPos="37.80" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="37.80" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c15d.w" lane="r1.w_0" startPos="10.80" endPos="13.50" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="37.80" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c16u.e" lane="r1.e_0" startPos="37.80" endPos="40.50" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="40.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c16u.w" lane="r1.w_0" startPos="8.10" endPos="10.80" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="40.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c16d.e" lane="r1.e_0" startPos="37.80" endPos="40.50" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="40.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c16d.w" lane="r1.w_0" startPos="8.10" endPos="10.80" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="40.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c17u.e" lane="r1.e_0" startPos="40.50" endPos="43.20" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="43.20" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c17u.w" lane="r1.w_0" startPos="5.40" endPos="8.10" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="43.20" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c17d.e" lane="r1.e_0" startPos="40.50" endPos="43.20" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="43.20" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c17d.w" lane="r1.w_0" startPos="5.40" endPos="8.10" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="43.20" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c18u.e" lane="r1.e_0" startPos="43.20" endPos="45.90" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="45.90" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c18u.w" lane="r1.w_0" startPos="2.70" endPos="5.40" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="45.90" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c18d.e" lane="r1.e_0" startPos="43.20" endPos="45.90" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="45.90" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c18d.w" lane="r1.w_0" startPos="2.70" endPos="5.40" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="45.90" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c19u.e" lane="r1.e_0" startPos="45.90" endPos="48.60" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="48.60" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c19u.w" lane="r1.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="48.60" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c19d.e" lane="r1.e_0" startPos="45.90" endPos="48.60" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="48.60" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c19d.w" lane="r1.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="48.60" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c2u.e" lane="r2.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="2.70" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c2u.w" lane="r2.w_0" startPos="45.90" endPos="48.60" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="2.70" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c2d.e" lane="r2.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="2.70" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c2d.w" lane="r2.w_0" startPos="45.90" endPos="48.60" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="2.70" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c3u.e" lane="r2.e_0" startPos="2.70" endPos="5.40" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="5.40" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c3u.w" lane="r2.w_0" startPos="43.20" endPos="45.90" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="5.40" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c3d.e" lane="r2.e_0" startPos="2.70" endPos="5.40" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="5.40" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c3d.w" lane="r2.w_0" startPos="43.20" endPos="45.90" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="5.40" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c4u.e" lane="r2.e_0" startPos="5.40" endPos="8.10" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="8.10" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c4u.w" lane="r2.w_0" startPos="40.50" endPos="43.20" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="8.10" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c4d.e" lane="r2.e_0" startPos="5.40" endPos="8.10" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="8.10" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c4d.w" lane="r2.w_0" startPos="40.50" endPos="43.20" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="8.10" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c5u.e" lane="r2.e_0" startPos="8.10" endPos="10.80" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="10.80" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c5u.w" lane="r2.w_0" startPos="37.80" endPos="40.50" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="10.80" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c5d.e" lane="r2.e_0" startPos="8.10" endPos="10.80" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="10.80" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c5d.w" lane="r2.w_0" startPos="37.80" endPos="40.50" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="10.80" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c6u.e" lane="r2.e_0" startPos="10.80" endPos="13.50" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="13.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c6u.w" lane="r2.w_0" startPos="35.10" endPos="37.80" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="13.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c6d.e" lane="r2.e_0" startPos="10.80" endPos="13.50" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="13.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c6d.w" lane="r2.w_0" startPos="35.10" endPos="37.80" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="13.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c7u.e" lane="r2.e_0" startPos="13.50" endPos="16.20" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="16.20" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c7u.w" lane="r2.w_0" startPos="32.40" endPos="35.10" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="16.20" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c7d.e" lane="r2.e_0" startPos="13.50" endPos="16.20" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="16.20" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c7d.w" lane="r2.w_0" startPos="32.40" endPos="35.10" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="16.20" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c8u.e" lane="r2.e_0" startPos="16.20" endPos="18.90" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="18.90" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c8u.w" lane="r2.w_0" startPos="29.70" endPos="32.40" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="18.90" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c8d.e" lane="r2.e_0" startPos="16.20" endPos="18.90" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="18.90" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c8d.w" lane="r2.w_0" startPos="29.70" endPos="32.40" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="18.90" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c9u.e" lane="r2.e_0" startPos="18.90" endPos="21.60" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="21.60" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c9u.w" lane="r2.w_0" startPos="27.00" endPos="29.70" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="21.60" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c9d.e" lane="r2.e_0" startPos="18.90" endPos="21.60" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="21.60" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c9d.w" lane="r2.w_0" startPos="27.00" endPos="29.70" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="21.60" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c10u.e" lane="r2.e_0" startPos="21.60" endPos="24.30" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="24.30" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c10u.w" lane="r2.w_0" startPos="24.30" endPos="27.00" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="24.30" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c10d.e" lane="r2.e_0" startPos="21.60" endPos="24.30" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="24.30" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c10d.w" lane="r2.w_0" startPos="24.30" endPos="27.00" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="24.30" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c11u.e" lane="r2.e_0" startPos="24.30" endPos="27.00" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="27.00" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c11u.w" lane="r2.w_0" startPos="21.60" endPos="24.30" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="27.00" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c11d.e" lane="r2.e_0" startPos="24.30" endPos="27.00" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="27.00" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c11d.w" lane="r2.w_0" startPos="21.60" endPos="24.30" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="27.00" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c12u.e" lane="r2.e_0" startPos="27.00" endPos="29.70" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="29.70" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c12u.w" lane="r2.w_0" startPos="18.90" endPos="21.60" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="29.70" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c12d.e" lane="r2.e_0" startPos="27.00" endPos="29.70" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="29.70" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c12d.w" lane="r2.w_0" startPos="18.90" endPos="21.60" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="29.70" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c13u.e" lane="r2.e_0" startPos="29.70" endPos="32.40" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="32.40" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c13u.w" lane="r2.w_0" startPos="16.20" endPos="18.90" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="32.40" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c13d.e" lane="r2.e_0" startPos="29.70" endPos="32.40" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="32.40" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c13d.w" lane="r2.w_0" startPos="16.20" endPos="18.90" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="32.40" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c14u.e" lane="r2.e_0" startPos="32.40" endPos="35.10" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="35.10" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c14u.w" lane="r2.w_0" startPos="13.50" endPos="16.20" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="35.10" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c14d.e" lane="r2.e_0" startPos="32.40" endPos="35.10" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="35.10" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c14d.w" lane="r2.w_0" startPos="13.50" endPos="16.20" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="35.10" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c15u.e" lane="r2.e_0" startPos="35.10" endPos="37.80" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="37.80" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c15u.w" lane="r2.w_0" startPos="10.80" endPos="13.50" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="37.80" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c15d.e" lane="r2.e_0" startPos="35.10" endPos="37.80" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="37.80" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c15d.w" lane="r2.w_0" startPos="10.80" endPos="13.50" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="37.80" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c16u.e" lane="r2.e_0" startPos="37.80" endPos="40.50" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="40.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c16u.w" lane="r2.w_0" startPos="8.10" endPos="10.80" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="40.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c16d.e" lane="r2.e_0" startPos="37.80" endPos="40.50" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="40.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c16d.w" lane="r2.w_0" startPos="8.10" endPos="10.80" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="40.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c17u.e" lane="r2.e_0" startPos="40.50" endPos="43.20" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="43.20" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c17u.w" lane="r2.w_0" startPos="5.40" endPos="8.10" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="43.20" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c17d.e" lane="r2.e_0" startPos="40.50" endPos="43.20" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="43.20" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c17d.w" lane="r2.w_0" startPos="5.40" endPos="8.10" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="43.20" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c18u.e" lane="r2.e_0" startPos="43.20" endPos="45.90" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="45.90" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c18u.w" lane="r2.w_0" startPos="2.70" endPos="5.40" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="45.90" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c18d.e" lane="r2.e_0" startPos="43.20" endPos="45.90" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="45.90" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c18d.w" lane="r2.w_0" startPos="2.70" endPos="5.40" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="45.90" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c19u.e" lane="r2.e_0" startPos="45.90" endPos="48.60" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="48.60" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c19u.w" lane="r2.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="48.60" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c19d.e" lane="r2.e_0" startPos="45.90" endPos="48.60" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="48.60" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c19d.w" lane="r2.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="48.60" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c2u.e" lane="r3.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="2.70" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c2u.w" lane="r3.w_0" startPos="45.90" endPos="48.60" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="2.70" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c2d.e" lane="r3.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="2.70" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c2d.w" lane="r3.w_0" startPos="45.90" endPos="48.60" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="2.70" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c3u.e" lane="r3.e_0" startPos="2.70" endPos="5.40" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="5.40" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c3u.w" lane="r3.w_0" startPos="43.20" endPos="45.90" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="5.40" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c3d.e" lane="r3.e_0" startPos="2.70" endPos="5.40" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="5.40" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c3d.w" lane="r3.w_0" startPos="43.20" endPos="45.90" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="5.40" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c4u.e" lane="r3.e_0" startPos="5.40" endPos="8.10" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="8.10" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c4u.w" lane="r3.w_0" startPos="40.50" endPos="43.20" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="8.10" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c4d.e" lane="r3.e_0" startPos="5.40" endPos="8.10" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="8.10" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c4d.w" lane="r3.w_0" startPos="40.50" endPos="43.20" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="8.10" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c5u.e" lane="r3.e_0" startPos="8.10" endPos="10.80" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="10.80" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c5u.w" lane="r3.w_0" startPos="37.80" endPos="40.50" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="10.80" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c5d.e" lane="r3.e_0" startPos="8.10" endPos="10.80" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="10.80" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c5d.w" lane="r3.w_0" startPos="37.80" endPos="40.50" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="10.80" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c6u.e" lane="r3.e_0" startPos="10.80" endPos="13.50" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="13.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c6u.w" lane="r3.w_0" startPos="35.10" endPos="37.80" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="13.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c6d.e" lane="r3.e_0" startPos="10.80" endPos="13.50" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="13.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c6d.w" lane="r3.w_0" startPos="35.10" endPos="37.80" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="13.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c7u.e" lane="r3.e_0" startPos="13.50" endPos="16.20" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="16.20" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c7u.w" lane="r3.w_0" startPos="32.40" endPos="35.10" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="16.20" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c7d.e" lane="r3.e_0" startPos="13.50" endPos="16.20" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="16.20" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c7d.w" lane="r3.w_0" startPos="32.40" endPos="35.10" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="16.20" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c8u.e" lane="r3.e_0" startPos="16.20" endPos="18.90" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="18.90" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c8u.w" lane="r3.w_0" startPos="29.70" endPos="32.40" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="18.90" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c8d.e" lane="r3.e_0" startPos="16.20" endPos="18.90" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="18.90" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c8d.w" lane="r3.w_0" startPos="29.70" endPos="32.40" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="18.90" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c9u.e" lane="r3.e_0" startPos="18.90" endPos="21.60" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="21.60" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c9u.w" lane="r3.w_0" startPos="27.00" endPos="29.70" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="21.60" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c9d.e" lane="r3.e_0" startPos="18.90" endPos="21.60" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="21.60" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c9d.w" lane="r3.w_0" startPos="27.00" endPos="29.70" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="21.60" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c10u.e" lane="r3.e_0" startPos="21.60" endPos="24.30" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="24.30" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c10u.w" lane="r3.w_0" startPos="24.30" endPos="27.00" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="24.30" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c10d.e" lane="r3.e_0" startPos="21.60" endPos="24.30" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="24.30" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c10d.w" lane="r3.w_0" startPos="24.30" endPos="27.00" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="24.30" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c11u.e" lane="r3.e_0" startPos="24.30" endPos="27.00" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="27.00" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c11u.w" lane="r3.w_0" startPos="21.60" endPos="24.30" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="27.00" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c11d.e" lane="r3.e_0" startPos="24.30" endPos="27.00" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="27.00" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c11d.w" lane="r3.w_0" startPos="21.60" endPos="24.30" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="27.00" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c12u.e" lane="r3.e_0" startPos="27.00" endPos="29.70" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="29.70" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c12u.w" lane="r3.w_0" startPos="18.90" endPos="21.60" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="29.70" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c12d.e" lane="r3.e_0" startPos="27.00" endPos="29.70" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="29.70" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c12d.w" lane="r3.w_0" startPos="18.90" endPos="21.60" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="29.70" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c13u.e" lane="r3.e_0" startPos="29.70" endPos="32.40" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="32.40" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c13u.w" lane="r3.w_0" startPos="16.20" endPos="18.90" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="32.40" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c13d.e" lane="r3.e_0" startPos="29.70" endPos="32.40" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="32.40" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c13d.w" lane="r3.w_0" startPos="16.20" endPos="18.90" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="32.40" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c14u.e" lane="r3.e_0" startPos="32.40" endPos="35.10" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="35.10" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c14u.w" lane="r3.w_0" startPos="13.50" endPos="16.20" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="35.10" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c14d.e" lane="r3.e_0" startPos="32.40" endPos="35.10" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="35.10" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c14d.w" lane="r3.w_0" startPos="13.50" endPos="16.20" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="35.10" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c15u.e" lane="r3.e_0" startPos="35.10" endPos="37.80" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="37.80" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c15u.w" lane="r3.w_0" startPos="10.80" endPos="13.50" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="37.80" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c15d.e" lane="r3.e_0" startPos="35.10" endPos="37.80" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="37.80" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c15d.w" lane="r3.w_0" startPos="10.80" endPos="13.50" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="37.80" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c16u.e" lane="r3.e_0" startPos="37.80" endPos="40.50" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="40.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c16u.w" lane="r3.w_0" startPos="8.10" endPos="10.80" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="40.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c16d.e" lane="r3.e_0" startPos="37.80" endPos="40.50" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="40.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c16d.w" lane="r3.w_0" startPos="8.10" endPos="10.80" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="40.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c17u.e" lane="r3.e_0" startPos="40.50" endPos="43.20" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="43.20" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c17u.w" lane="r3.w_0" startPos="5.40" endPos="8.10" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="43.20" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c17d.e" lane="r3.e_0" startPos="40.50" endPos="43.20" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="43.20" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c17d.w" lane="r3.w_0" startPos="5.40" endPos="8.10" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="43.20" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c18u.e" lane="r3.e_0" startPos="43.20" endPos="45.90" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="45.90" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c18u.w" lane="r3.w_0" startPos="2.70" endPos="5.40" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="45.90" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c18d.e" lane="r3.e_0" startPos="43.20" endPos="45.90" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="45.90" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c18d.w" lane="r3.w_0" startPos="2.70" endPos="5.40" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="45.90" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c19u.e" lane="r3.e_0" startPos="45.90" endPos="48.60" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="48.60" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c19u.w" lane="r3.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="48.60" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c19d.e" lane="r3.e_0" startPos="45.90" endPos="48.60" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="48.60" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c19d.w" lane="r3.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="48.60" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c2u.e" lane="r4.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="2.70" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c2u.w" lane="r4.w_0" startPos="45.90" endPos="48.60" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="2.70" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c2d.e" lane="r4.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="2.70" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c2d.w" lane="r4.w_0" startPos="45.90" endPos="48.60" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="2.70" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c3u.e" lane="r4.e_0" startPos="2.70" endPos="5.40" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="5.40" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c3u.w" lane="r4.w_0" startPos="43.20" endPos="45.90" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="5.40" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c3d.e" lane="r4.e_0" startPos="2.70" endPos="5.40" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="5.40" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c3d.w" lane="r4.w_0" startPos="43.20" endPos="45.90" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="5.40" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c4u.e" lane="r4.e_0" startPos="5.40" endPos="8.10" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="8.10" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c4u.w" lane="r4.w_0" startPos="40.50" endPos="43.20" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="8.10" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c4d.e" lane="r4.e_0" startPos="5.40" endPos="8.10" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="8.10" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c4d.w" lane="r4.w_0" startPos="40.50" endPos="43.20" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="8.10" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c5u.e" lane="r4.e_0" startPos="8.10" endPos="10.80" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="10.80" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c5u.w" lane="r4.w_0" startPos="37.80" endPos="40.50" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="10.80" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c5d.e" lane="r4.e_0" startPos="8.10" endPos="10.80" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="10.80" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c5d.w" lane="r4.w_0" startPos="37.80" endPos="40.50" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="10.80" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c6u.e" lane="r4.e_0" startPos="10.80" endPos="13.50" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="13.50" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c6u.w" lane="r4.w_0" startPos="35.10" endPos="37.80" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="13.50" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c6d.e" lane="r4.e_0" startPos="10.80" endPos="13.50" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="13.50" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c6d.w" lane="r4.w_0" startPos="35.10" endPos="37.80" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="13.50" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c7u.e" lane="r4.e_0" startPos="13.50" endPos="16.20" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="16.20" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c7u.w" lane="r4.w_0" startPos="32.40" endPos="35.10" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="16.20" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c7d.e" lane="r4.e_0" startPos="13.50" endPos="16.20" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="16.20" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c7d.w" lane="r4.w_0" startPos="32.40" endPos="35.10" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="16.20" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c8u.e" lane="r4.e_0" startPos="16.20" endPos="18.90" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="18.90" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c8u.w" lane="r4.w_0" startPos="29.70" endPos="32.40" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="18.90" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c8d.e" lane="r4.e_0" startPos="16.20" endPos="18.90" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="18.90" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c8d.w" lane="r4.w_0" startPos="29.70" endPos="32.40" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="18.90" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c9u.e" lane="r4.e_0" startPos="18.90" endPos="21.60" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="21.60" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c9u.w" lane="r4.w_0" startPos="27.00" endPos="29.70" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="21.60" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c9d.e" lane="r4.e_0" startPos="18.90" endPos="21.60" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="21.60" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c9d.w" lane="r4.w_0" startPos="27.00" endPos="29.70" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="21.60" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c10u.e" lane="r4.e_0" startPos="21.60" endPos="24.30" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="24.30" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c10u.w" lane="r4.w_0" startPos="24.30" endPos="27.00" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="24.30" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c10d.e" lane="r4.e_0" startPos="21.60" endPos="24.30" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="24.30" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c10d.w" lane="r4.w_0" startPos="24.30" endPos="27.00" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="24.30" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c11u.e" lane="r4.e_0" startPos="24.30" endPos="27.00" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="27.00" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c11u.w" lane="r4.w_0" startPos="21.60" endPos="24.30" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="27.00" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c11d.e" lane="r4.e_0" startPos="24.30" endPos="27.00" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="27.00" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c11d.w" lane="r4.w_0" startPos="21.60" endPos="24.30" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="27.00" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c12u.e" lane="r4.e_0" startPos="27.00" endPos="29.70" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="29.70" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c12u.w" lane="r4.w_0" startPos="18.90" endPos="21.60" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="29.70" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c12d.e" lane="r4.e_0" startPos="27.00" endPos="29.70" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="29.70" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c12d.w" lane="r4.w_0" startPos="18.90" endPos="21.60" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="29.70" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c13u.e" lane="r4.e_0" startPos="29.70" endPos="32.40" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="32.40" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c13u.w" lane="r4.w_0" startPos="16.20" endPos="18.90" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="32.40" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c13d.e" lane="r4.e_0" startPos="29.70" endPos="32.40" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="32.40" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c13d.w" lane="r4.w_0" startPos="16.20" endPos="18.90" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="32.40" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c14u.e" lane="r4.e_0" startPos="32.40" endPos="35.10" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="35.10" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c14u.w" lane="r4.w_0" startPos="13.50" endPos="16.20" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="35.10" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c14d.e" lane="r4.e_0" startPos="32.40" endPos="35.10" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="35.10" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c14d.w" lane="r4.w_0" startPos="13.50" endPos="16.20" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="35.10" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c15u.e" lane="r4.e_0" startPos="35.10" endPos="37.80" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="37.80" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c15u.w" lane="r4.w_0" startPos="10.80" endPos="13.50" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="37.80" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c15d.e" lane="r4.e_0" startPos="35.10" endPos="37.80" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="37.80" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c15d.w" lane="r4.w_0" startPos="10.80" endPos="13.50" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="37.80" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c16u.e" lane="r4.e_0" startPos="37.80" endPos="40.50" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="40.50" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c16u.w" lane="r4.w_0" startPos="8.10" endPos="10.80" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="40.50" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c16d.e" lane="r4.e_0" startPos="37.80" endPos="40.50" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="40.50" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c16d.w" lane="r4.w_0" startPos="8.10" endPos="10.80" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="40.50" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c17u.e" lane="r4.e_0" startPos="40.50" endPos="43.20" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="43.20" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c17u.w" lane="r4.w_0" startPos="5.40" endPos="8.10" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="43.20" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c17d.e" lane="r4.e_0" startPos="40.50" endPos="43.20" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="43.20" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c17d.w" lane="r4.w_0" startPos="5.40" endPos="8.10" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="43.20" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c18u.e" lane="r4.e_0" startPos="43.20" endPos="45.90" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="45.90" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c18u.w" lane="r4.w_0" startPos="2.70" endPos="5.40" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="45.90" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c18d.e" lane="r4.e_0" startPos="43.20" endPos="45.90" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="45.90" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c18d.w" lane="r4.w_0" startPos="2.70" endPos="5.40" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="45.90" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c19u.e" lane="r4.e_0" startPos="45.90" endPos="48.60" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="48.60" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c19u.w" lane="r4.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="48.60" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c19d.e" lane="r4.e_0" startPos="45.90" endPos="48.60" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="48.60" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c19d.w" lane="r4.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="48.60" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c2u.e" lane="r5.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="2.70" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c2u.w" lane="r5.w_0" startPos="45.90" endPos="48.60" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="2.70" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c2d.e" lane="r5.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="2.70" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c2d.w" lane="r5.w_0" startPos="45.90" endPos="48.60" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="2.70" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c3u.e" lane="r5.e_0" startPos="2.70" endPos="5.40" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="5.40" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c3u.w" lane="r5.w_0" startPos="43.20" endPos="45.90" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="5.40" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c3d.e" lane="r5.e_0" startPos="2.70" endPos="5.40" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="5.40" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c3d.w" lane="r5.w_0" startPos="43.20" endPos="45.90" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="5.40" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c4u.e" lane="r5.e_0" startPos="5.40" endPos="8.10" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="8.10" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c4u.w" lane="r5.w_0" startPos="40.50" endPos="43.20" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="8.10" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c4d.e" lane="r5.e_0" startPos="5.40" endPos="8.10" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="8.10" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c4d.w" lane="r5.w_0" startPos="40.50" endPos="43.20" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="8.10" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c5u.e" lane="r5.e_0" startPos="8.10" endPos="10.80" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="10.80" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c5u.w" lane="r5.w_0" startPos="37.80" endPos="40.50" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="10.80" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c5d.e" lane="r5.e_0" startPos="8.10" endPos="10.80" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="10.80" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c5d.w" lane="r5.w_0" startPos="37.80" endPos="40.50" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="10.80" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c6u.e" lane="r5.e_0" startPos="10.80" endPos="13.50" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="13.50" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c6u.w" lane="r5.w_0" startPos="35.10" endPos="37.80" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="13.50" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c6d.e" lane="r5.e_0" startPos="10.80" endPos="13.50" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="13.50" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c6d.w" lane="r5.w_0" startPos="35.10" endPos="37.80" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="13.50" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c7u.e" lane="r5.e_0" startPos="13.50" endPos="16.20" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="16.20" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c7u.w" lane="r5.w_0" startPos="32.40" endPos="35.10" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="16.20" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c7d.e" lane="r5.e_0" startPos="13.50" endPos="16.20" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="16.20" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c7d.w" lane="r5.w_0" startPos="32.40" endPos="35.10" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="16.20" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c8u.e" lane="r5.e_0" startPos="16.20" endPos="18.90" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="18.90" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c8u.w" lane="r5.w_0" startPos="29.70" endPos="32.40" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="18.90" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c8d.e" lane="r5.e_0" startPos="16.20" endPos="18.90" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="18.90" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c8d.w" lane="r5.w_0" startPos="29.70" endPos="32.40" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="18.90" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c9u.e" lane="r5.e_0" startPos="18.90" endPos="21.60" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="21.60" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c9u.w" lane="r5.w_0" startPos="27.00" endPos="29.70" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="21.60" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c9d.e" lane="r5.e_0" startPos="18.90" endPos="21.60" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="21.60" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c9d.w" lane="r5.w_0" startPos="27.00" endPos="29.70" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="21.60" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c10u.e" lane="r5.e_0" startPos="21.60" endPos="24.30" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="24.30" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c10u.w" lane="r5.w_0" startPos="24.30" endPos="27.00" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="24.30" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c10d.e" lane="r5.e_0" startPos="21.60" endPos="24.30" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="24.30" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c10d.w" lane="r5.w_0" startPos="24.30" endPos="27.00" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="24.30" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c11u.e" lane="r5.e_0" startPos="24.30" endPos="27.00" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="27.00" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c11u.w" lane="r5.w_0" startPos="21.60" endPos="24.30" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="27.00" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c11d.e" lane="r5.e_0" startPos="24.30" endPos="27.00" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="27.00" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c11d.w" lane="r5.w_0" startPos="21.60" endPos="24.30" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="27.00" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c12u.e" lane="r5.e_0" startPos="27.00" endPos="29.70" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="29.70" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c12u.w" lane="r5.w_0" startPos="18.90" endPos="21.60" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="29.70" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c12d.e" lane="r5.e_0" startPos="27.00" endPos="29.70" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="29.70" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c12d.w" lane="r5.w_0" startPos="18.90" endPos="21.60" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="29.70" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c13u.e" lane="r5.e_0" startPos="29.70" endPos="32.40" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="32.40" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c13u.w" lane="r5.w_0" startPos="16.20" endPos="18.90" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="32.40" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c13d.e" lane="r5.e_0" startPos="29.70" endPos="32.40" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="32.40" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c13d.w" lane="r5.w_0" startPos="16.20" endPos="18.90" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="32.40" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c14u.e" lane="r5.e_0" startPos="32.40" endPos="35.10" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="35.10" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c14u.w" lane="r5.w_0" startPos="13.50" endPos="16.20" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="35.10" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c14d.e" lane="r5.e_0" startPos="32.40" endPos="35.10" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="35.10" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c14d.w" lane="r5.w_0" startPos="13.50" endPos="16.20" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="35.10" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c15u.e" lane="r5.e_0" startPos="35.10" endPos="37.80" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="37.80" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c15u.w" lane="r5.w_0" startPos="10.80" endPos="13.50" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="37.80" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c15d.e" lane="r5.e_0" startPos="35.10" endPos="37.80" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="37.80" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c15d.w" lane="r5.w_0" startPos="10.80" endPos="13.50" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="37.80" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c16u.e" lane="r5.e_0" startPos="37.80" endPos="40.50" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="40.50" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c16u.w" lane="r5.w_0" startPos="8.10" endPos="10.80" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="40.50" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c16d.e" lane="r5.e_0" startPos="37.80" endPos="40.50" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="40.50" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c16d.w" lane="r5.w_0" startPos="8.10" endPos="10.80" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="40.50" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c17u.e" lane="r5.e_0" startPos="40.50" endPos="43.20" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="43.20" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c17u.w" lane="r5.w_0" startPos="5.40" endPos="8.10" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="43.20" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c17d.e" lane="r5.e_0" startPos="40.50" endPos="43.20" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="43.20" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c17d.w" lane="r5.w_0" startPos="5.40" endPos="8.10" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="43.20" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c18u.e" lane="r5.e_0" startPos="43.20" endPos="45.90" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="45.90" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c18u.w" lane="r5.w_0" startPos="2.70" endPos="5.40" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="45.90" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c18d.e" lane="r5.e_0" startPos="43.20" endPos="45.90" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="45.90" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c18d.w" lane="r5.w_0" startPos="2.70" endPos="5.40" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="45.90" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c19u.e" lane="r5.e_0" startPos="45.90" endPos="48.60" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="48.60" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c19u.w" lane="r5.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="48.60" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c19d.e" lane="r5.e_0" startPos="45.90" endPos="48.60" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="48.60" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c19d.w" lane="r5.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="48.60" y="-81.70" angle="180"/>
    </parkingArea>
</additional>
