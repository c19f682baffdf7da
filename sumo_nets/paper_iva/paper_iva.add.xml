<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <parkingArea id="r1c2u.e" lane="r1.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="2.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c2u.w" lane="r1.w_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="2.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c2d.e" lane="r1.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="2.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c2d.w" lane="r1.w_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="2.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c3u.e" lane="r1.e_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="5.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c3u.w" lane="r1.w_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="5.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c3d.e" lane="r1.e_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="5.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c3d.w" lane="r1.w_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="5.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c4u.e" lane="r1.e_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="7.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c4u.w" lane="r1.w_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="7.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c4d.e" lane="r1.e_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="7.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c4d.w" lane="r1.w_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="7.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c5u.e" lane="r1.e_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="10.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c5u.w" lane="r1.w_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="10.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c5d.e" lane="r1.e_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="10.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c5d.w" lane="r1.w_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="10.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c6u.e" lane="r1.e_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="12.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c6u.w" lane="r1.w_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="12.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c6d.e" lane="r1.e_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="12.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c6d.w" lane="r1.w_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="12.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c7u.e" lane="r1.e_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="15.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c7u.w" lane="r1.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="15.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c7d.e" lane="r1.e_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="15.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c7d.w" lane="r1.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="15.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c2u.e" lane="r2.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="2.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c2u.w" lane="r2.w_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="2.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c2d.e" lane="r2.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="2.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c2d.w" lane="r2.w_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="2.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c3u.e" lane="r2.e_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="5.00" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c3u.w" lane="r2.w_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="5.00" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c3d.e" lane="r2.e_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="5.00" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c3d.w" lane="r2.w_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="5.00" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c4u.e" lane="r2.e_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="7.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c4u.w" lane="r2.w_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="7.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c4d.e" lane="r2.e_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="7.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c4d.w" lane="r2.w_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="7.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c5u.e" lane="r2.e_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="10.00" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c5u.w" lane="r2.w_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="10.00" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c5d.e" lane="r2.e_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="10.00" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c5d.w" lane="r2.w_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="10.00" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c6u.e" lane="r2.e_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="12.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c6u.w" lane="r2.w_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="12.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c6d.e" lane="r2.e_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="12.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c6d.w" lane="r2.w_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="12.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c7u.e" lane="r2.e_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="15.00" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c7u.w" lane="r2.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="15.00" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c7d.e" lane="r2.e_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="15.00" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c7d.w" lane="r2.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="15.00" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c2u.e" lane="r3.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="2.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c2u.w" lane="r3.w_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="2.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c2d.e" lane="r3.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="2.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c2d.w" lane="r3.w_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="2.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c3u.e" lane="r3.e_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="5.00" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c3u.w" lane="r3.w_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="5.00" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c3d.e" lane="r3.e_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="5.00" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c3d.w" lane="r3.w_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="5.00" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c4u.e" lane="r3.e_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="7.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c4u.w" lane="r3.w_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="7.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c4d.e" lane="r3.e_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="7.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c4d.w" lane="r3.w_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="7.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c5u.e" lane="r3.e_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="10.00" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c5u.w" lane="r3.w_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="10.00" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c5d.e" lane="r3.e_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="10.00" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c5d.w" lane="r3.w_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="10.00" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c6u.e" lane="r3.e_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="12.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c6u.w" lane="r3.w_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="12.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c6d.e" lane="r3.e_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="12.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c6d.w" lane="r3.w_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="12.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c7u.e" lane="r3.e_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="15.00" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c7u.w" lane="r3.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="15.00" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c7d.e" lane="r3.e_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="15.00" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c7d.w" lane="r3.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="15.00" y="-43.70" angle="180"/>
    </parkingArea>
</additional>
