<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <parkingArea id="r1c2u.e" lane="r1c2.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c2u.w" lane="r1c2.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c2d.e" lane="r1c2.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c2d.w" lane="r1c2.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c3u.e" lane="r1c3.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c3u.w" lane="r1c3.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c3d.e" lane="r1c3.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c3d.w" lane="r1c3.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c4u.e" lane="r1c4.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="7.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c4u.w" lane="r1c4.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="7.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c4d.e" lane="r1c4.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="7.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c4d.w" lane="r1c4.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="7.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c5u.e" lane="r1c5.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c5u.w" lane="r1c5.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c5d.e" lane="r1c5.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c5d.w" lane="r1c5.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c6u.e" lane="r1c6.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="12.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c6u.w" lane="r1c6.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="12.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c6d.e" lane="r1c6.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="12.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c6d.w" lane="r1c6.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="12.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c7u.e" lane="r1c7.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="15.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c7u.w" lane="r1c7.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="15.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c7d.e" lane="r1c7.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="15.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c7d.w" lane="r1c7.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="15.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c8u.e" lane="r1c8.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="17.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c8u.w" lane="r1c8.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="17.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c8d.e" lane="r1c8.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="17.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c8d.w" lane="r1c8.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="17.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c9u.e" lane="r1c9.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="20.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c9u.w" lane="r1c9.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="20.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c9d.e" lane="r1c9.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="20.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c9d.w" lane="r1c9.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="20.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c10u.e" lane="r1c10.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="22.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c10u.w" lane="r1c10.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="22.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c10d.e" lane="r1c10.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="22.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c10d.w" lane="r1c10.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="22.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c11u.e" lane="r1c11.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="25.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c11u.w" lane="r1c11.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="25.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c11d.e" lane="r1c11.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="25.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c11d.w" lane="r1c11.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="25.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c12u.e" lane="r1c12.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="27.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c12u.w" lane="r1c12.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="27.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c12d.e" lane="r1c12.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="27.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c12d.w" lane="r1c12.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="27.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c13u.e" lane="r1c13.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="30.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c13u.w" lane="r1c13.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="30.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c13d.e" lane="r1c13.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="30.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c13d.w" lane="r1c13.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="30.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c14u.e" lane="r1c14.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="32.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c14u.w" lane="r1c14.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="32.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c14d.e" lane="r1c14.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="32.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c14d.w" lane="r1c14.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="32.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c15u.e" lane="r1c15.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="35.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c15u.w" lane="r1c15.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="35.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c15d.e" lane="r1c15.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="35.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c15d.w" lane="r1c15.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="35.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c16u.e" lane="r1c16.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="37.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c16u.w" lane="r1c16.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="37.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c16d.e" lane="r1c16.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="37.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c16d.w" lane="r1c16.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="37.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c17u.e" lane="r1c17.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="40.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c17u.w" lane="r1c17.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="40.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c17d.e" lane="r1c17.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="40.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c17d.w" lane="r1c17.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="40.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c18u.e" lane="r1c18.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="42.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c18u.w" lane="r1c18.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="42.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c18d.e" lane="r1c18.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="42.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c18d.w" lane="r1c18.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="42.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c19u.e" lane="r1c19.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="45.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c19u.w" lane="r1c19.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="45.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c19d.e" lane="r1c19.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="45.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c19d.w" lane="r1c19.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="45.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c20u.e" lane="r1c20.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="47.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c20u.w" lane="r1c20.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="47.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c20d.e" lane="r1c20.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="47.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c20d.w" lane="r1c20.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="47.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c21u.e" lane="r1c21.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="50.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c21u.w" lane="r1c21.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="50.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c21d.e" lane="r1c21.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="50.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c21d.w" lane="r1c21.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="50.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c22u.e" lane="r1c22.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="52.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c22u.w" lane="r1c22.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="52.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c22d.e" lane="r1c22.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="52.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c22d.w" lane="r1c22.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="52.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c23u.e" lane="r1c23.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="55.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c23u.w" lane="r1c23.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="55.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c23d.e" lane="r1c23.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="55.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c23d.w" lane="r1c23.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="55.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c24u.e" lane="r1c24.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="57.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c24u.w" lane="r1c24.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="57.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c24d.e" lane="r1c24.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="57.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c24d.w" lane="r1c24.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="57.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c25u.e" lane="r1c25.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="60.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c25u.w" lane="r1c25.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="60.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c25d.e" lane="r1c25.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="60.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c25d.w" lane="r1c25.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="60.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c26u.e" lane="r1c26.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="62.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c26u.w" lane="r1c26.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="62.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c26d.e" lane="r1c26.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="62.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c26d.w" lane="r1c26.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="62.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c2u.e" lane="r2c2.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c2u.w" lane="r2c2.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c2d.e" lane="r2c2.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c2d.w" lane="r2c2.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c3u.e" lane="r2c3.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.00" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c3u.w" lane="r2c3.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.00" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c3d.e" lane="r2c3.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.00" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c3d.w" lane="r2c3.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.00" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c4u.e" lane="r2c4.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="7.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c4u.w" lane="r2c4.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="7.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c4d.e" lane="r2c4.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="7.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c4d.w" lane="r2c4.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="7.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c5u.e" lane="r2c5.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.00" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c5u.w" lane="r2c5.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.00" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c5d.e" lane="r2c5.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.00" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c5d.w" lane="r2c5.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.00" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c6u.e" lane="r2c6.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="12.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c6u.w" lane="r2c6.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="12.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c6d.e" lane="r2c6.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="12.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c6d.w" lane="r2c6.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="12.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c7u.e" lane="r2c7.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="15.00" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c7u.w" lane="r2c7.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="15.00" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c7d.e" lane="r2c7.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="15.00" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c7d.w" lane="r2c7.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="15.00" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c8u.e" lane="r2c8.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="17.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c8u.w" lane="r2c8.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="17.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c8d.e" lane="r2c8.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="17.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c8d.w" lane="r2c8.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="17.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c9u.e" lane="r2c9.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="20.00" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c9u.w" lane="r2c9.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="20.00" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c9d.e" lane="r2c9.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="20.00" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c9d.w" lane="r2c9.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="20.00" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c10u.e" lane="r2c10.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="22.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c10u.w" lane="r2c10.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="22.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c10d.e" lane="r2c10.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="22.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c10d.w" lane="r2c10.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="22.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c11u.e" lane="r2c11.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="25.00" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c11u.w" lane="r2c11.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="25.00" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c11d.e" lane="r2c11.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="25.00" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c11d.w" lane="r2c11.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="25.00" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c12u.e" lane="r2c12.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="27.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c12u.w" lane="r2c12.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="27.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c12d.e" lane="r2c12.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="27.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c12d.w" lane="r2c12.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="27.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c13u.e" lane="r2c13.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="30.00" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c13u.w" lane="r2c13.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="30.00" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c13d.e" lane="r2c13.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="30.00" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c13d.w" lane="r2c13.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="30.00" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c14u.e" lane="r2c14.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="32.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c14u.w" lane="r2c14.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="32.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c14d.e" lane="r2c14.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="32.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c14d.w" lane="r2c14.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="32.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c15u.e" lane="r2c15.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="35.00" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c15u.w" lane="r2c15.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="35.00" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c15d.e" lane="r2c15.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="35.00" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c15d.w" lane="r2c15.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="35.00" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c16u.e" lane="r2c16.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="37.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c16u.w" lane="r2c16.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="37.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c16d.e" lane="r2c16.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="37.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c16d.w" lane="r2c16.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="37.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c17u.e" lane="r2c17.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="40.00" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c17u.w" lane="r2c17.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="40.00" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c17d.e" lane="r2c17.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="40.00" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c17d.w" lane="r2c17.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="40.00" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c18u.e" lane="r2c18.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="42.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c18u.w" lane="r2c18.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="42.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c18d.e" lane="r2c18.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="42.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c18d.w" lane="r2c18.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="42.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c19u.e" lane="r2c19.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="45.00" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c19u.w" lane="r2c19.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="45.00" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c19d.e" lane="r2c19.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="45.00" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c19d.w" lane="r2c19.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="45.00" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c20u.e" lane="r2c20.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="47.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c20u.w" lane="r2c20.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="47.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c20d.e" lane="r2c20.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="47.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c20d.w" lane="r2c20.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="47.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c21u.e" lane="r2c21.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="50.00" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c21u.w" lane="r2c21.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="50.00" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c21d.e" lane="r2c21.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="50.00" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c21d.w" lane="r2c21.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="50.00" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c22u.e" lane="r2c22.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="52.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c22u.w" lane="r2c22.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="52.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c22d.e" lane="r2c22.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="52.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c22d.w" lane="r2c22.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="52.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c23u.e" lane="r2c23.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="55.00" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c23u.w" lane="r2c23.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="55.00" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c23d.e" lane="r2c23.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="55.00" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c23d.w" lane="r2c23.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="55.00" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c24u.e" lane="r2c24.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="57.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c24u.w" lane="r2c24.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="57.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c24d.e" lane="r2c24.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="57.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c24d.w" lane="r2c24.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="57.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c25u.e" lane="r2c25.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="60.00" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c25u.w" lane="r2c25.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="60.00" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c25d.e" lane="r2c25.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="60.00" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c25d.w" lane="r2c25.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="60.00" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c26u.e" lane="r2c26.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="62.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c26u.w" lane="r2c26.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="62.50" y="-13.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c26d.e" lane="r2c26.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="62.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c26d.w" lane="r2c26.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="62.50" y="-24.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c2u.e" lane="r3c2.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c2u.w" lane="r3c2.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c2d.e" lane="r3c2.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c2d.w" lane="r3c2.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c3u.e" lane="r3c3.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.00" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c3u.w" lane="r3c3.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.00" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c3d.e" lane="r3c3.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.00" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c3d.w" lane="r3c3.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.00" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c4u.e" lane="r3c4.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="7.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c4u.w" lane="r3c4.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="7.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c4d.e" lane="r3c4.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="7.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c4d.w" lane="r3c4.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="7.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c5u.e" lane="r3c5.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.00" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c5u.w" lane="r3c5.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.00" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c5d.e" lane="r3c5.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.00" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c5d.w" lane="r3c5.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.00" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c6u.e" lane="r3c6.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="12.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c6u.w" lane="r3c6.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="12.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c6d.e" lane="r3c6.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="12.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c6d.w" lane="r3c6.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="12.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c7u.e" lane="r3c7.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="15.00" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c7u.w" lane="r3c7.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="15.00" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c7d.e" lane="r3c7.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="15.00" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c7d.w" lane="r3c7.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="15.00" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c8u.e" lane="r3c8.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="17.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c8u.w" lane="r3c8.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="17.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c8d.e" lane="r3c8.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="17.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c8d.w" lane="r3c8.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="17.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c9u.e" lane="r3c9.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="20.00" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c9u.w" lane="r3c9.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="20.00" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c9d.e" lane="r3c9.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="20.00" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c9d.w" lane="r3c9.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="20.00" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c10u.e" lane="r3c10.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="22.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c10u.w" lane="r3c10.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="22.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c10d.e" lane="r3c10.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="22.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c10d.w" lane="r3c10.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="22.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c11u.e" lane="r3c11.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="25.00" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c11u.w" lane="r3c11.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="25.00" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c11d.e" lane="r3c11.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="25.00" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c11d.w" lane="r3c11.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="25.00" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c12u.e" lane="r3c12.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="27.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c12u.w" lane="r3c12.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="27.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c12d.e" lane="r3c12.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="27.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c12d.w" lane="r3c12.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="27.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c13u.e" lane="r3c13.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="30.00" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c13u.w" lane="r3c13.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="30.00" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c13d.e" lane="r3c13.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="30.00" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c13d.w" lane="r3c13.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="30.00" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c14u.e" lane="r3c14.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="32.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c14u.w" lane="r3c14.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="32.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c14d.e" lane="r3c14.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="32.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c14d.w" lane="r3c14.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="32.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c15u.e" lane="r3c15.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="35.00" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c15u.w" lane="r3c15.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="35.00" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c15d.e" lane="r3c15.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="35.00" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c15d.w" lane="r3c15.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="35.00" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c16u.e" lane="r3c16.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="37.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c16u.w" lane="r3c16.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="37.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c16d.e" lane="r3c16.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="37.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c16d.w" lane="r3c16.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="37.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c17u.e" lane="r3c17.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="40.00" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c17u.w" lane="r3c17.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="40.00" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c17d.e" lane="r3c17.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="40.00" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c17d.w" lane="r3c17.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="40.00" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c18u.e" lane="r3c18.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="42.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c18u.w" lane="r3c18.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="42.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c18d.e" lane="r3c18.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="42.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c18d.w" lane="r3c18.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="42.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c19u.e" lane="r3c19.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="45.00" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c19u.w" lane="r3c19.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="45.00" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c19d.e" lane="r3c19.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="45.00" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c19d.w" lane="r3c19.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="45.00" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c20u.e" lane="r3c20.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="47.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c20u.w" lane="r3c20.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="47.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c20d.e" lane="r3c20.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="47.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c20d.w" lane="r3c20.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="47.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c21u.e" lane="r3c21.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="50.00" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c21u.w" lane="r3c21.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="50.00" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c21d.e" lane="r3c21.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="50.00" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c21d.w" lane="r3c21.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="50.00" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c22u.e" lane="r3c22.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="52.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c22u.w" lane="r3c22.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="52.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c22d.e" lane="r3c22.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="52.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c22d.w" lane="r3c22.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="52.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c23u.e" lane="r3c23.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="55.00" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c23u.w" lane="r3c23.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="55.00" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c23d.e" lane="r3c23.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="55.00" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c23d.w" lane="r3c23.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="55.00" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c24u.e" lane="r3c24.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="57.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c24u.w" lane="r3c24.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="57.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c24d.e" lane="r3c24.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="57.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c24d.w" lane="r3c24.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="57.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c25u.e" lane="r3c25.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="60.00" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c25u.w" lane="r3c25.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="60.00" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c25d.e" lane="r3c25.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="60.00" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c25d.w" lane="r3c25.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="60.00" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c26u.e" lane="r3c26.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="62.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c26u.w" lane="r3c26.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="62.50" y="-32.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c26d.e" lane="r3c26.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="62.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c26d.w" lane="r3c26.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="62.50" y="-43.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c2u.e" lane="r4c2.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.50" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c2u.w" lane="r4c2.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.50" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c2d.e" lane="r4c2.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.50" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c2d.w" lane="r4c2.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.50" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c3u.e" lane="r4c3.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.00" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c3u.w" lane="r4c3.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.00" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c3d.e" lane="r4c3.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.00" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c3d.w" lane="r4c3.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.00" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c4u.e" lane="r4c4.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="7.50" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c4u.w" lane="r4c4.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="7.50" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c4d.e" lane="r4c4.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="7.50" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c4d.w" lane="r4c4.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="7.50" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c5u.e" lane="r4c5.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.00" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c5u.w" lane="r4c5.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.00" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c5d.e" lane="r4c5.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.00" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c5d.w" lane="r4c5.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.00" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c6u.e" lane="r4c6.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="12.50" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c6u.w" lane="r4c6.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="12.50" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c6d.e" lane="r4c6.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="12.50" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c6d.w" lane="r4c6.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="12.50" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c7u.e" lane="r4c7.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="15.00" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c7u.w" lane="r4c7.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="15.00" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c7d.e" lane="r4c7.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="15.00" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c7d.w" lane="r4c7.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="15.00" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c8u.e" lane="r4c8.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="17.50" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c8u.w" lane="r4c8.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="17.50" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c8d.e" lane="r4c8.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="17.50" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c8d.w" lane="r4c8.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="17.50" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c9u.e" lane="r4c9.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="20.00" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c9u.w" lane="r4c9.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="20.00" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c9d.e" lane="r4c9.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="20.00" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c9d.w" lane="r4c9.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="20.00" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c10u.e" lane="r4c10.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="22.50" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c10u.w" lane="r4c10.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="22.50" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c10d.e" lane="r4c10.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="22.50" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c10d.w" lane="r4c10.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="22.50" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c11u.e" lane="r4c11.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="25.00" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c11u.w" lane="r4c11.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="25.00" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c11d.e" lane="r4c11.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="25.00" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c11d.w" lane="r4c11.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="25.00" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c12u.e" lane="r4c12.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="27.50" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c12u.w" lane="r4c12.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="27.50" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c12d.e" lane="r4c12.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="27.50" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c12d.w" lane="r4c12.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="27.50" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c13u.e" lane="r4c13.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="30.00" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c13u.w" lane="r4c13.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="30.00" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c13d.e" lane="r4c13.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="30.00" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c13d.w" lane="r4c13.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="30.00" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c14u.e" lane="r4c14.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="32.50" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c14u.w" lane="r4c14.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="32.50" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c14d.e" lane="r4c14.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="32.50" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c14d.w" lane="r4c14.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="32.50" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c15u.e" lane="r4c15.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="35.00" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c15u.w" lane="r4c15.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="35.00" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c15d.e" lane="r4c15.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="35.00" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c15d.w" lane="r4c15.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="35.00" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c16u.e" lane="r4c16.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="37.50" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c16u.w" lane="r4c16.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="37.50" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c16d.e" lane="r4c16.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="37.50" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c16d.w" lane="r4c16.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="37.50" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c17u.e" lane="r4c17.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="40.00" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c17u.w" lane="r4c17.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="40.00" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c17d.e" lane="r4c17.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="40.00" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c17d.w" lane="r4c17.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="40.00" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c18u.e" lane="r4c18.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="42.50" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c18u.w" lane="r4c18.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="42.50" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c18d.e" lane="r4c18.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="42.50" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c18d.w" lane="r4c18.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="42.50" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c19u.e" lane="r4c19.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="45.00" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c19u.w" lane="r4c19.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="45.00" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c19d.e" lane="r4c19.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="45.00" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c19d.w" lane="r4c19.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="45.00" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c20u.e" lane="r4c20.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="47.50" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c20u.w" lane="r4c20.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="47.50" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c20d.e" lane="r4c20.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="47.50" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c20d.w" lane="r4c20.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="47.50" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c21u.e" lane="r4c21.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="50.00" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c21u.w" lane="r4c21.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="50.00" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c21d.e" lane="r4c21.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="50.00" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c21d.w" lane="r4c21.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="50.00" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c22u.e" lane="r4c22.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="52.50" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c22u.w" lane="r4c22.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="52.50" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c22d.e" lane="r4c22.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="52.50" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c22d.w" lane="r4c22.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="52.50" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c23u.e" lane="r4c23.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="55.00" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c23u.w" lane="r4c23.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="55.00" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c23d.e" lane="r4c23.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="55.00" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c23d.w" lane="r4c23.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="55.00" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c24u.e" lane="r4c24.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="57.50" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c24u.w" lane="r4c24.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="57.50" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c24d.e" lane="r4c24.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="57.50" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c24d.w" lane="r4c24.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="57.50" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c25u.e" lane="r4c25.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="60.00" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c25u.w" lane="r4c25.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="60.00" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c25d.e" lane="r4c25.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="60.00" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c25d.w" lane="r4c25.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="60.00" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c26u.e" lane="r4c26.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="62.50" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c26u.w" lane="r4c26.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="62.50" y="-51.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c26d.e" lane="r4c26.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="62.50" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c26d.w" lane="r4c26.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="62.50" y="-62.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c2u.e" lane="r5c2.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.50" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c2u.w" lane="r5c2.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.50" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c2d.e" lane="r5c2.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.50" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c2d.w" lane="r5c2.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.50" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c3u.e" lane="r5c3.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.00" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c3u.w" lane="r5c3.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.00" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c3d.e" lane="r5c3.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.00" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c3d.w" lane="r5c3.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.00" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c4u.e" lane="r5c4.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="7.50" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c4u.w" lane="r5c4.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="7.50" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c4d.e" lane="r5c4.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="7.50" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c4d.w" lane="r5c4.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="7.50" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c5u.e" lane="r5c5.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.00" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c5u.w" lane="r5c5.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.00" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c5d.e" lane="r5c5.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.00" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c5d.w" lane="r5c5.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.00" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c6u.e" lane="r5c6.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="12.50" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c6u.w" lane="r5c6.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="12.50" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c6d.e" lane="r5c6.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="12.50" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c6d.w" lane="r5c6.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="12.50" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c7u.e" lane="r5c7.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="15.00" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c7u.w" lane="r5c7.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="15.00" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c7d.e" lane="r5c7.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="15.00" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c7d.w" lane="r5c7.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="15.00" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c8u.e" lane="r5c8.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="17.50" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c8u.w" lane="r5c8.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="17.50" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c8d.e" lane="r5c8.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="17.50" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c8d.w" lane="r5c8.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="17.50" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c9u.e" lane="r5c9.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="20.00" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c9u.w" lane="r5c9.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="20.00" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c9d.e" lane="r5c9.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="20.00" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c9d.w" lane="r5c9.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="20.00" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c10u.e" lane="r5c10.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="22.50" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c10u.w" lane="r5c10.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="22.50" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c10d.e" lane="r5c10.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="22.50" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c10d.w" lane="r5c10.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="22.50" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c11u.e" lane="r5c11.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="25.00" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c11u.w" lane="r5c11.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="25.00" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c11d.e" lane="r5c11.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="25.00" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c11d.w" lane="r5c11.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="25.00" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c12u.e" lane="r5c12.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="27.50" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c12u.w" lane="r5c12.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="27.50" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c12d.e" lane="r5c12.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="27.50" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c12d.w" lane="r5c12.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="27.50" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c13u.e" lane="r5c13.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="30.00" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c13u.w" lane="r5c13.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="30.00" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c13d.e" lane="r5c13.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="30.00" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c13d.w" lane="r5c13.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="30.00" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c14u.e" lane="r5c14.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="32.50" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c14u.w" lane="r5c14.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="32.50" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c14d.e" lane="r5c14.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="32.50" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c14d.w" lane="r5c14.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="32.50" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c15u.e" lane="r5c15.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="35.00" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c15u.w" lane="r5c15.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="35.00" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c15d.e" lane="r5c15.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="35.00" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c15d.w" lane="r5c15.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="35.00" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c16u.e" lane="r5c16.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="37.50" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c16u.w" lane="r5c16.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="37.50" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c16d.e" lane="r5c16.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="37.50" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c16d.w" lane="r5c16.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="37.50" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c17u.e" lane="r5c17.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="40.00" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c17u.w" lane="r5c17.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="40.00" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c17d.e" lane="r5c17.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="40.00" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c17d.w" lane="r5c17.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="40.00" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c18u.e" lane="r5c18.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="42.50" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c18u.w" lane="r5c18.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="42.50" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c18d.e" lane="r5c18.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="42.50" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c18d.w" lane="r5c18.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="42.50" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c19u.e" lane="r5c19.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="45.00" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c19u.w" lane="r5c19.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="45.00" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c19d.e" lane="r5c19.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="45.00" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c19d.w" lane="r5c19.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="45.00" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c20u.e" lane="r5c20.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="47.50" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c20u.w" lane="r5c20.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="47.50" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c20d.e" lane="r5c20.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="47.50" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c20d.w" lane="r5c20.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="47.50" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c21u.e" lane="r5c21.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="50.00" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c21u.w" lane="r5c21.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="50.00" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c21d.e" lane="r5c21.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="50.00" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c21d.w" lane="r5c21.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="50.00" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c22u.e" lane="r5c22.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="52.50" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c22u.w" lane="r5c22.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="52.50" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c22d.e" lane="r5c22.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="52.50" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c22d.w" lane="r5c22.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="52.50" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c23u.e" lane="r5c23.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="55.00" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c23u.w" lane="r5c23.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="55.00" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c23d.e" lane="r5c23.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="55.00" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c23d.w" lane="r5c23.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="55.00" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c24u.e" lane="r5c24.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="57.50" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c24u.w" lane="r5c24.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="57.50" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c24d.e" lane="r5c24.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="57.50" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c24d.w" lane="r5c24.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="57.50" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c25u.e" lane="r5c25.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="60.00" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c25u.w" lane="r5c25.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="60.00" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c25d.e" lane="r5c25.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="60.00" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c25d.w" lane="r5c25.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="60.00" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c26u.e" lane="r5c26.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="62.50" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c26u.w" lane="r5c26.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="62.50" y="-70.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c26d.e" lane="r5c26.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="62.50" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c26d.w" lane="r5c26.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="62.50" y="-81.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c2u.e" lane="r6c2.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.50" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c2u.w" lane="r6c2.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.50" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c2d.e" lane="r6c2.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.50" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c2d.w" lane="r6c2.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="2.50" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c3u.e" lane="r6c3.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.00" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c3u.w" lane="r6c3.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.00" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c3d.e" lane="r6c3.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.00" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c3d.w" lane="r6c3.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="5.00" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c4u.e" lane="r6c4.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="7.50" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c4u.w" lane="r6c4.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="7.50" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c4d.e" lane="r6c4.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="7.50" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c4d.w" lane="r6c4.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="7.50" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c5u.e" lane="r6c5.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.00" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c5u.w" lane="r6c5.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.00" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c5d.e" lane="r6c5.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.00" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c5d.w" lane="r6c5.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="10.00" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c6u.e" lane="r6c6.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="12.50" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c6u.w" lane="r6c6.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="12.50" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c6d.e" lane="r6c6.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="12.50" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c6d.w" lane="r6c6.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="12.50" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c7u.e" lane="r6c7.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="15.00" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c7u.w" lane="r6c7.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="15.00" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c7d.e" lane="r6c7.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="15.00" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c7d.w" lane="r6c7.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="15.00" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c8u.e" lane="r6c8.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="17.50" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c8u.w" lane="r6c8.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="17.50" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c8d.e" lane="r6c8.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="17.50" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c8d.w" lane="r6c8.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="17.50" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c9u.e" lane="r6c9.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="20.00" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c9u.w" lane="r6c9.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="20.00" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c9d.e" lane="r6c9.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="20.00" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c9d.w" lane="r6c9.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="20.00" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c10u.e" lane="r6c10.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="22.50" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c10u.w" lane="r6c10.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="22.50" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c10d.e" lane="r6c10.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="22.50" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c10d.w" lane="r6c10.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="22.50" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c11u.e" lane="r6c11.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="25.00" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c11u.w" lane="r6c11.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="25.00" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c11d.e" lane="r6c11.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="25.00" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c11d.w" lane="r6c11.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="25.00" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c12u.e" lane="r6c12.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="27.50" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c12u.w" lane="r6c12.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="27.50" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c12d.e" lane="r6c12.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="27.50" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c12d.w" lane="r6c12.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="27.50" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c13u.e" lane="r6c13.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="30.00" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c13u.w" lane="r6c13.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="30.00" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c13d.e" lane="r6c13.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="30.00" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c13d.w" lane="r6c13.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="30.00" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c14u.e" lane="r6c14.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="32.50" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c14u.w" lane="r6c14.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="32.50" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c14d.e" lane="r6c14.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="32.50" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c14d.w" lane="r6c14.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="32.50" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c15u.e" lane="r6c15.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="35.00" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c15u.w" lane="r6c15.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="35.00" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c15d.e" lane="r6c15.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="35.00" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c15d.w" lane="r6c15.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="35.00" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c16u.e" lane="r6c16.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="37.50" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c16u.w" lane="r6c16.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="37.50" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c16d.e" lane="r6c16.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="37.50" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c16d.w" lane="r6c16.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="37.50" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c17u.e" lane="r6c17.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="40.00" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c17u.w" lane="r6c17.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="40.00" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c17d.e" lane="r6c17.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="40.00" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c17d.w" lane="r6c17.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="40.00" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c18u.e" lane="r6c18.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="42.50" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c18u.w" lane="r6c18.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="42.50" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c18d.e" lane="r6c18.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="42.50" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c18d.w" lane="r6c18.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="42.50" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c19u.e" lane="r6c19.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="45.00" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c19u.w" lane="r6c19.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="45.00" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c19d.e" lane="r6c19.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="45.00" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c19d.w" lane="r6c19.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="45.00" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c20u.e" lane="r6c20.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="47.50" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c20u.w" lane="r6c20.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="47.50" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c20d.e" lane="r6c20.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="47.50" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c20d.w" lane="r6c20.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="47.50" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c21u.e" lane="r6c21.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="50.00" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c21u.w" lane="r6c21.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="50.00" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c21d.e" lane="r6c21.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="50.00" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c21d.w" lane="r6c21.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="50.00" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c22u.e" lane="r6c22.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="52.50" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c22u.w" lane="r6c22.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="52.50" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c22d.e" lane="r6c22.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="52.50" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c22d.w" lane="r6c22.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="52.50" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c23u.e" lane="r6c23.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="55.00" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c23u.w" lane="r6c23.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="55.00" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c23d.e" lane="r6c23.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="55.00" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c23d.w" lane="r6c23.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="55.00" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c24u.e" lane="r6c24.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="57.50" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c24u.w" lane="r6c24.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="57.50" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c24d.e" lane="r6c24.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="57.50" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c24d.w" lane="r6c24.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="57.50" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c25u.e" lane="r6c25.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="60.00" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c25u.w" lane="r6c25.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="60.00" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c25d.e" lane="r6c25.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="60.00" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c25d.w" lane="r6c25.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="60.00" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c26u.e" lane="r6c26.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="62.50" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c26u.w" lane="r6c26.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="62.50" y="-89.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c26d.e" lane="r6c26.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0" friendlyPos="true">
        <space x="62.50" y="-100.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c26d.w" lane="r6c26.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0" friendlyPos="true">
        <space x="62.50" y="-100.70" angle="180"/>
    </parkingArea>
</additional>
