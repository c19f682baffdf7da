<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <parkingArea id="r1c2u.e" lane="r1.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="2.70" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c2u.w" lane="r1.w_0" startPos="10.80" endPos="13.50" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="2.70" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c2d.e" lane="r1.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="2.70" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c2d.w" lane="r1.w_0" startPos="10.80" endPos="13.50" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="2.70" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c3u.e" lane="r1.e_0" startPos="2.70" endPos="5.40" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="5.40" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c3u.w" lane="r1.w_0" startPos="8.10" endPos="10.80" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="5.40" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c3d.e" lane="r1.e_0" startPos="2.70" endPos="5.40" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="5.40" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c3d.w" lane="r1.w_0" startPos="8.10" endPos="10.80" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="5.40" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c4u.e" lane="r1.e_0" startPos="5.40" endPos="8.10" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="8.10" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c4u.w" lane="r1.w_0" startPos="5.40" endPos="8.10" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="8.10" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c4d.e" lane="r1.e_0" startPos="5.40" endPos="8.10" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="8.10" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c4d.w" lane="r1.w_0" startPos="5.40" endPos="8.10" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="8.10" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c5u.e" lane="r1.e_0" startPos="8.10" endPos="10.80" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="10.80" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c5u.w" lane="r1.w_0" startPos="2.70" endPos="5.40" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="10.80" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c5d.e" lane="r1.e_0" startPos="8.10" endPos="10.80" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="10.80" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c5d.w" lane="r1.w_0" startPos="2.70" endPos="5.40" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="10.80" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c6u.e" lane="r1.e_0" startPos="10.80" endPos="13.50" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="13.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c6u.w" lane="r1.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="13.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c6d.e" lane="r1.e_0" startPos="10.80" endPos="13.50" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="13.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c6d.w" lane="r1.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="13.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c2u.e" lane="r2.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="2.70" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c2u.w" lane="r2.w_0" startPos="10.80" endPos="13.50" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="2.70" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c2d.e" lane="r2.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="2.70" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c2d.w" lane="r2.w_0" startPos="10.80" endPos="13.50" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="2.70" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c3u.e" lane="r2.e_0" startPos="2.70" endPos="5.40" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="5.40" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c3u.w" lane="r2.w_0" startPos="8.10" endPos="10.80" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="5.40" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c3d.e" lane="r2.e_0" startPos="2.70" endPos="5.40" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="5.40" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c3d.w" lane="r2.w_0" startPos="8.10" endPos="10.80" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="5.40" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c4u.e" lane="r2.e_0" startPos="5.40" endPos="8.10" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="8.10" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c4u.w" lane="r2.w_0" startPos="5.40" endPos="8.10" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="8.10" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c4d.e" lane="r2.e_0" startPos="5.40" endPos="8.10" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="8.10" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c4d.w" lane="r2.w_0" startPos="5.40" endPos="8.10" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="8.10" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c5u.e" lane="r2.e_0" startPos="8.10" endPos="10.80" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="10.80" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c5u.w" lane="r2.w_0" startPos="2.70" endPos="5.40" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="10.80" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c5d.e" lane="r2.e_0" startPos="8.10" endPos="10.80" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="10.80" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c5d.w" lane="r2.w_0" startPos="2.70" endPos="5.40" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="10.80" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c6u.e" lane="r2.e_0" startPos="10.80" endPos="13.50" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="13.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c6u.w" lane="r2.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="13.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c6d.e" lane="r2.e_0" startPos="10.80" endPos="13.50" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="13.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c6d.w" lane="r2.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="13.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c2u.e" lane="r3.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="2.70" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c2u.w" lane="r3.w_0" startPos="10.80" endPos="13.50" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="2.70" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c2d.e" lane="r3.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="2.70" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c2d.w" lane="r3.w_0" startPos="10.80" endPos="13.50" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="2.70" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c3u.e" lane="r3.e_0" startPos="2.70" endPos="5.40" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="5.40" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c3u.w" lane="r3.w_0" startPos="8.10" endPos="10.80" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="5.40" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c3d.e" lane="r3.e_0" startPos="2.70" endPos="5.40" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="5.40" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c3d.w" lane="r3.w_0" startPos="8.10" endPos="10.80" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="5.40" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c4u.e" lane="r3.e_0" startPos="5.40" endPos="8.10" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="8.10" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c4u.w" lane="r3.w_0" startPos="5.40" endPos="8.10" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="8.10" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c4d.e" lane="r3.e_0" startPos="5.40" endPos="8.10" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="8.10" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c4d.w" lane="r3.w_0" startPos="5.40" endPos="8.10" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="8.10" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c5u.e" lane="r3.e_0" startPos="8.10" endPos="10.80" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="10.80" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c5u.w" lane="r3.w_0" startPos="2.70" endPos="5.40" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="10.80" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c5d.e" lane="r3.e_0" startPos="8.10" endPos="10.80" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="10.80" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c5d.w" lane="r3.w_0" startPos="2.70" endPos="5.40" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="10.80" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c6u.e" lane="r3.e_0" startPos="10.80" endPos="13.50" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="13.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c6u.w" lane="r3.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="13.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c6d.e" lane="r3.e_0" startPos="10.80" endPos="13.50" roadsideCapacity="0" width="2.7" length="5.0">
        <space x="13.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c6d.w" lane="r3.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.7" length="5.0">
        <space x="13.50" y="-43.70" angle="180"/>
    </parkingArea>
</additional>
