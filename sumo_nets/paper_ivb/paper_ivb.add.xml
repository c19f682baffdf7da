<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <parkingArea id="r1c2u.e" lane="r1c2.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.70" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c2u.w" lane="r1c2.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.70" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c2d.e" lane="r1c2.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.70" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c2d.w" lane="r1c2.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.70" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c3u.e" lane="r1c3.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.40" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c3u.w" lane="r1c3.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.40" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c3d.e" lane="r1c3.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.40" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c3d.w" lane="r1c3.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.40" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c4u.e" lane="r1c4.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="8.10" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c4u.w" lane="r1c4.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="8.10" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c4d.e" lane="r1c4.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="8.10" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c4d.w" lane="r1c4.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="8.10" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c5u.e" lane="r1c5.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.80" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c5u.w" lane="r1c5.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.80" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c5d.e" lane="r1c5.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.80" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c5d.w" lane="r1c5.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.80" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c6u.e" lane="r1c6.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="13.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c6u.w" lane="r1c6.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="13.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c6d.e" lane="r1c6.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="13.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c6d.w" lane="r1c6.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="13.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c2u.e" lane="r2c2.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.70" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c2u.w" lane="r2c2.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.70" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c2d.e" lane="r2c2.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.70" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c2d.w" lane="r2c2.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.70" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c3u.e" lane="r2c3.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.40" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c3u.w" lane="r2c3.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.40" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c3d.e" lane="r2c3.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.40" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c3d.w" lane="r2c3.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.40" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c4u.e" lane="r2c4.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="8.10" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c4u.w" lane="r2c4.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="8.10" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c4d.e" lane="r2c4.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="8.10" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c4d.w" lane="r2c4.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="8.10" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c5u.e" lane="r2c5.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.80" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c5u.w" lane="r2c5.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.80" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c5d.e" lane="r2c5.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.80" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c5d.w" lane="r2c5.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.80" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c6u.e" lane="r2c6.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="13.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c6u.w" lane="r2c6.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="13.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c6d.e" lane="r2c6.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="13.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c6d.w" lane="r2c6.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="13.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c2u.e" lane="r3c2.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.70" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c2u.w" lane="r3c2.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.70" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c2d.e" lane="r3c2.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.70" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c2d.w" lane="r3c2.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.70" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c3u.e" lane="r3c3.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.40" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c3u.w" lane="r3c3.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.40" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c3d.e" lane="r3c3.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.40" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c3d.w" lane="r3c3.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.40" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c4u.e" lane="r3c4.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="8.10" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c4u.w" lane="r3c4.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="8.10" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c4d.e" lane="r3c4.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="8.10" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c4d.w" lane="r3c4.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="8.10" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c5u.e" lane="r3c5.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.80" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c5u.w" lane="r3c5.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.80" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c5d.e" lane="r3c5.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.80" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c5d.w" lane="r3c5.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.80" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c6u.e" lane="r3c6.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="13.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c6u.w" lane="r3c6.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="13.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c6d.e" lane="r3c6.e_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="13.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c6d.w" lane="r3c6.w_0" startPos="0.00" endPos="2.70" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="13.50" y="-43.70" angle="180"/>
    </parkingArea>
</additional>
