<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <parkingArea id="r1c2u.e" lane="r1.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="2.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c2u.w" lane="r1.w_0" startPos="60.00" endPos="62.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="2.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c2d.e" lane="r1.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="2.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c2d.w" lane="r1.w_0" startPos="60.00" endPos="62.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="2.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c3u.e" lane="r1.e_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="5.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c3u.w" lane="r1.w_0" startPos="57.50" endPos="60.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="5.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c3d.e" lane="r1.e_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="5.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c3d.w" lane="r1.w_0" startPos="57.50" endPos="60.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="5.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c4u.e" lane="r1.e_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="7.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c4u.w" lane="r1.w_0" startPos="55.00" endPos="57.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="7.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c4d.e" lane="r1.e_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="7.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c4d.w" lane="r1.w_0" startPos="55.00" endPos="57.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="7.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c5u.e" lane="r1.e_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="10.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c5u.w" lane="r1.w_0" startPos="52.50" endPos="55.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="10.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c5d.e" lane="r1.e_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="10.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c5d.w" lane="r1.w_0" startPos="52.50" endPos="55.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="10.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c6u.e" lane="r1.e_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="12.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c6u.w" lane="r1.w_0" startPos="50.00" endPos="52.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="12.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c6d.e" lane="r1.e_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="12.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c6d.w" lane="r1.w_0" startPos="50.00" endPos="52.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="12.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c7u.e" lane="r1.e_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="15.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c7u.w" lane="r1.w_0" startPos="47.50" endPos="50.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="15.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c7d.e" lane="r1.e_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="15.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c7d.w" lane="r1.w_0" startPos="47.50" endPos="50.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="15.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c8u.e" lane="r1.e_0" startPos="15.00" endPos="17.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="17.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c8u.w" lane="r1.w_0" startPos="45.00" endPos="47.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="17.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c8d.e" lane="r1.e_0" startPos="15.00" endPos="17.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="17.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c8d.w" lane="r1.w_0" startPos="45.00" endPos="47.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="17.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c9u.e" lane="r1.e_0" startPos="17.50" endPos="20.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="20.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c9u.w" lane="r1.w_0" startPos="42.50" endPos="45.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="20.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c9d.e" lane="r1.e_0" startPos="17.50" endPos="20.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="20.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c9d.w" lane="r1.w_0" startPos="42.50" endPos="45.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="20.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c10u.e" lane="r1.e_0" startPos="20.00" endPos="22.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="22.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c10u.w" lane="r1.w_0" startPos="40.00" endPos="42.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="22.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c10d.e" lane="r1.e_0" startPos="20.00" endPos="22.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="22.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c10d.w" lane="r1.w_0" startPos="40.00" endPos="42.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="22.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c11u.e" lane="r1.e_0" startPos="22.50" endPos="25.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="25.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c11u.w" lane="r1.w_0" startPos="37.50" endPos="40.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="25.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c11d.e" lane="r1.e_0" startPos="22.50" endPos="25.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="25.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c11d.w" lane="r1.w_0" startPos="37.50" endPos="40.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="25.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c12u.e" lane="r1.e_0" startPos="25.00" endPos="27.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="27.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c12u.w" lane="r1.w_0" startPos="35.00" endPos="37.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="27.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c12d.e" lane="r1.e_0" startPos="25.00" endPos="27.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="27.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c12d.w" lane="r1.w_0" startPos="35.00" endPos="37.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="27.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c13u.e" lane="r1.e_0" startPos="27.50" endPos="30.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="30.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c13u.w" lane="r1.w_0" startPos="32.50" endPos="35.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="30.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c13d.e" lane="r1.e_0" startPos="27.50" endPos="30.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="30.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c13d.w" lane="r1.w_0" startPos="32.50" endPos="35.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="30.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c14u.e" lane="r1.e_0" startPos="30.00" endPos="32.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="32.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c14u.w" lane="r1.w_0" startPos="30.00" endPos="32.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="32.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c14d.e" lane="r1.e_0" startPos="30.00" endPos="32.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="32.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c14d.w" lane="r1.w_0" startPos="30.00" endPos="32.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="32.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c15u.e" lane="r1.e_0" startPos="32.50" endPos="35.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="35.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c15u.w" lane="r1.w_0" startPos="27.50" endPos="30.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="35.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c15d.e" lane="r1.e_0" startPos="32.50" endPos="35.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="35.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c15d.w" lane="r1.w_0" startPos="27.50" endPos="30.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="35.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c16u.e" lane="r1.e_0" startPos="35.00" endPos="37.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="37.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c16u.w" lane="r1.w_0" startPos="25.00" endPos="27.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="37.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c16d.e" lane="r1.e_0" startPos="35.00" endPos="37.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="37.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c16d.w" lane="r1.w_0" startPos="25.00" endPos="27.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="37.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c17u.e" lane="r1.e_0" startPos="37.50" endPos="40.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="40.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c17u.w" lane="r1.w_0" startPos="22.50" endPos="25.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="40.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c17d.e" lane="r1.e_0" startPos="37.50" endPos="40.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="40.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c17d.w" lane="r1.w_0" startPos="22.50" endPos="25.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="40.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c18u.e" lane="r1.e_0" startPos="40.00" endPos="42.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="42.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c18u.w" lane="r1.w_0" startPos="20.00" endPos="22.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="42.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c18d.e" lane="r1.e_0" startPos="40.00" endPos="42.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="42.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c18d.w" lane="r1.w_0" startPos="20.00" endPos="22.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="42.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c19u.e" lane="r1.e_0" startPos="42.50" endPos="45.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="45.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c19u.w" lane="r1.w_0" startPos="17.50" endPos="20.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="45.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c19d.e" lane="r1.e_0" startPos="42.50" endPos="45.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="45.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c19d.w" lane="r1.w_0" startPos="17.50" endPos="20.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="45.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c20u.e" lane="r1.e_0" startPos="45.00" endPos="47.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="47.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c20u.w" lane="r1.w_0" startPos="15.00" endPos="17.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="47.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c20d.e" lane="r1.e_0" startPos="45.00" endPos="47.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="47.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c20d.w" lane="r1.w_0" startPos="15.00" endPos="17.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="47.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c21u.e" lane="r1.e_0" startPos="47.50" endPos="50.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="50.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c21u.w" lane="r1.w_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="50.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c21d.e" lane="r1.e_0" startPos="47.50" endPos="50.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="50.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c21d.w" lane="r1.w_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="50.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c22u.e" lane="r1.e_0" startPos="50.00" endPos="52.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="52.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c22u.w" lane="r1.w_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="52.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c22d.e" lane="r1.e_0" startPos="50.00" endPos="52.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="52.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c22d.w" lane="r1.w_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="52.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c23u.e" lane="r1.e_0" startPos="52.50" endPos="55.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="55.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c23u.w" lane="r1.w_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="55.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c23d.e" lane="r1.e_0" startPos="52.50" endPos="55.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="55.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c23d.w" lane="r1.w_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="55.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c24u.e" lane="r1.e_0" startPos="55.00" endPos="57.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="57.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c24u.w" lane="r1.w_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="57.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c24d.e" lane="r1.e_0" startPos="55.00" endPos="57.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="57.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c24d.w" lane="r1.w_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="57.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c25u.e" lane="r1.e_0" startPos="57.50" endPos="60.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="60.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c25u.w" lane="r1.w_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="60.00" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c25d.e" lane="r1.e_0" startPos="57.50" endPos="60.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="60.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c25d.w" lane="r1.w_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="60.00" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c26u.e" lane="r1.e_0" startPos="60.00" endPos="62.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="62.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c26u.w" lane="r1.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="62.50" y="5.70" angle="0"/>
    </parkingArea>
    <parkingArea id="r1c26d.e" lane="r1.e_0" startPos="60.00" endPos="62.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="62.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r1c26d.w" lane="r1.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="62.50" y="-5.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c2u.e" lane="r2.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="2.50" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c2u.w" lane="r2.w_0" startPos="60.00" endPos="62.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="2.50" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c2d.e" lane="r2.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="2.50" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c2d.w" lane="r2.w_0" startPos="60.00" endPos="62.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="2.50" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c3u.e" lane="r2.e_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="5.00" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c3u.w" lane="r2.w_0" startPos="57.50" endPos="60.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="5.00" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c3d.e" lane="r2.e_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="5.00" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c3d.w" lane="r2.w_0" startPos="57.50" endPos="60.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="5.00" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c4u.e" lane="r2.e_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="7.50" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c4u.w" lane="r2.w_0" startPos="55.00" endPos="57.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="7.50" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c4d.e" lane="r2.e_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="7.50" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c4d.w" lane="r2.w_0" startPos="55.00" endPos="57.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="7.50" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c5u.e" lane="r2.e_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="10.00" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c5u.w" lane="r2.w_0" startPos="52.50" endPos="55.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="10.00" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c5d.e" lane="r2.e_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="10.00" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c5d.w" lane="r2.w_0" startPos="52.50" endPos="55.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="10.00" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c6u.e" lane="r2.e_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="12.50" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c6u.w" lane="r2.w_0" startPos="50.00" endPos="52.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="12.50" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c6d.e" lane="r2.e_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="12.50" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c6d.w" lane="r2.w_0" startPos="50.00" endPos="52.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="12.50" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c7u.e" lane="r2.e_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="15.00" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c7u.w" lane="r2.w_0" startPos="47.50" endPos="50.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="15.00" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c7d.e" lane="r2.e_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="15.00" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c7d.w" lane="r2.w_0" startPos="47.50" endPos="50.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="15.00" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c8u.e" lane="r2.e_0" startPos="15.00" endPos="17.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="17.50" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c8u.w" lane="r2.w_0" startPos="45.00" endPos="47.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="17.50" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c8d.e" lane="r2.e_0" startPos="15.00" endPos="17.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="17.50" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c8d.w" lane="r2.w_0" startPos="45.00" endPos="47.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="17.50" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c9u.e" lane="r2.e_0" startPos="17.50" endPos="20.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="20.00" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c9u.w" lane="r2.w_0" startPos="42.50" endPos="45.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="20.00" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c9d.e" lane="r2.e_0" startPos="17.50" endPos="20.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="20.00" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c9d.w" lane="r2.w_0" startPos="42.50" endPos="45.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="20.00" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c10u.e" lane="r2.e_0" startPos="20.00" endPos="22.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="22.50" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c10u.w" lane="r2.w_0" startPos="40.00" endPos="42.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="22.50" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c10d.e" lane="r2.e_0" startPos="20.00" endPos="22.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="22.50" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c10d.w" lane="r2.w_0" startPos="40.00" endPos="42.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="22.50" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c11u.e" lane="r2.e_0" startPos="22.50" endPos="25.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="25.00" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c11u.w" lane="r2.w_0" startPos="37.50" endPos="40.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="25.00" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c11d.e" lane="r2.e_0" startPos="22.50" endPos="25.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="25.00" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c11d.w" lane="r2.w_0" startPos="37.50" endPos="40.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="25.00" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c12u.e" lane="r2.e_0" startPos="25.00" endPos="27.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="27.50" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c12u.w" lane="r2.w_0" startPos="35.00" endPos="37.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="27.50" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c12d.e" lane="r2.e_0" startPos="25.00" endPos="27.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="27.50" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c12d.w" lane="r2.w_0" startPos="35.00" endPos="37.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="27.50" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c13u.e" lane="r2.e_0" startPos="27.50" endPos="30.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="30.00" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c13u.w" lane="r2.w_0" startPos="32.50" endPos="35.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="30.00" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c13d.e" lane="r2.e_0" startPos="27.50" endPos="30.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="30.00" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c13d.w" lane="r2.w_0" startPos="32.50" endPos="35.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="30.00" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c14u.e" lane="r2.e_0" startPos="30.00" endPos="32.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="32.50" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c14u.w" lane="r2.w_0" startPos="30.00" endPos="32.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="32.50" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c14d.e" lane="r2.e_0" startPos="30.00" endPos="32.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="32.50" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c14d.w" lane="r2.w_0" startPos="30.00" endPos="32.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="32.50" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c15u.e" lane="r2.e_0" startPos="32.50" endPos="35.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="35.00" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c15u.w" lane="r2.w_0" startPos="27.50" endPos="30.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="35.00" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c15d.e" lane="r2.e_0" startPos="32.50" endPos="35.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="35.00" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c15d.w" lane="r2.w_0" startPos="27.50" endPos="30.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="35.00" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c16u.e" lane="r2.e_0" startPos="35.00" endPos="37.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="37.50" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c16u.w" lane="r2.w_0" startPos="25.00" endPos="27.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="37.50" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c16d.e" lane="r2.e_0" startPos="35.00" endPos="37.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="37.50" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c16d.w" lane="r2.w_0" startPos="25.00" endPos="27.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="37.50" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c17u.e" lane="r2.e_0" startPos="37.50" endPos="40.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="40.00" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c17u.w" lane="r2.w_0" startPos="22.50" endPos="25.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="40.00" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c17d.e" lane="r2.e_0" startPos="37.50" endPos="40.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="40.00" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c17d.w" lane="r2.w_0" startPos="22.50" endPos="25.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="40.00" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c18u.e" lane="r2.e_0" startPos="40.00" endPos="42.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="42.50" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c18u.w" lane="r2.w_0" startPos="20.00" endPos="22.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="42.50" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c18d.e" lane="r2.e_0" startPos="40.00" endPos="42.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="42.50" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c18d.w" lane="r2.w_0" startPos="20.00" endPos="22.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="42.50" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c19u.e" lane="r2.e_0" startPos="42.50" endPos="45.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="45.00" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c19u.w" lane="r2.w_0" startPos="17.50" endPos="20.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="45.00" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c19d.e" lane="r2.e_0" startPos="42.50" endPos="45.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="45.00" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c19d.w" lane="r2.w_0" startPos="17.50" endPos="20.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="45.00" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c20u.e" lane="r2.e_0" startPos="45.00" endPos="47.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="47.50" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c20u.w" lane="r2.w_0" startPos="15.00" endPos="17.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="47.50" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c20d.e" lane="r2.e_0" startPos="45.00" endPos="47.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="47.50" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c20d.w" lane="r2.w_0" startPos="15.00" endPos="17.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="47.50" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c21u.e" lane="r2.e_0" startPos="47.50" endPos="50.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="50.00" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c21u.w" lane="r2.w_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="50.00" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c21d.e" lane="r2.e_0" startPos="47.50" endPos="50.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="50.00" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c21d.w" lane="r2.w_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="50.00" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c22u.e" lane="r2.e_0" startPos="50.00" endPos="52.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="52.50" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c22u.w" lane="r2.w_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="52.50" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c22d.e" lane="r2.e_0" startPos="50.00" endPos="52.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="52.50" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c22d.w" lane="r2.w_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="52.50" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c23u.e" lane="r2.e_0" startPos="52.50" endPos="55.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="55.00" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c23u.w" lane="r2.w_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="55.00" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c23d.e" lane="r2.e_0" startPos="52.50" endPos="55.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="55.00" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c23d.w" lane="r2.w_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="55.00" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c24u.e" lane="r2.e_0" startPos="55.00" endPos="57.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="57.50" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c24u.w" lane="r2.w_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="57.50" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c24d.e" lane="r2.e_0" startPos="55.00" endPos="57.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="57.50" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c24d.w" lane="r2.w_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="57.50" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c25u.e" lane="r2.e_0" startPos="57.50" endPos="60.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="60.00" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c25u.w" lane="r2.w_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="60.00" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c25d.e" lane="r2.e_0" startPos="57.50" endPos="60.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="60.00" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c25d.w" lane="r2.w_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="60.00" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c26u.e" lane="r2.e_0" startPos="60.00" endPos="62.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="62.50" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c26u.w" lane="r2.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="62.50" y="-10.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r2c26d.e" lane="r2.e_0" startPos="60.00" endPos="62.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="62.50" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r2c26d.w" lane="r2.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="62.50" y="-21.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c2u.e" lane="r3.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="2.50" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c2u.w" lane="r3.w_0" startPos="60.00" endPos="62.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="2.50" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c2d.e" lane="r3.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="2.50" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c2d.w" lane="r3.w_0" startPos="60.00" endPos="62.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="2.50" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c3u.e" lane="r3.e_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="5.00" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c3u.w" lane="r3.w_0" startPos="57.50" endPos="60.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="5.00" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c3d.e" lane="r3.e_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="5.00" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c3d.w" lane="r3.w_0" startPos="57.50" endPos="60.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="5.00" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c4u.e" lane="r3.e_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="7.50" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c4u.w" lane="r3.w_0" startPos="55.00" endPos="57.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="7.50" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c4d.e" lane="r3.e_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="7.50" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c4d.w" lane="r3.w_0" startPos="55.00" endPos="57.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="7.50" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c5u.e" lane="r3.e_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="10.00" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c5u.w" lane="r3.w_0" startPos="52.50" endPos="55.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="10.00" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c5d.e" lane="r3.e_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="10.00" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c5d.w" lane="r3.w_0" startPos="52.50" endPos="55.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="10.00" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c6u.e" lane="r3.e_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="12.50" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c6u.w" lane="r3.w_0" startPos="50.00" endPos="52.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="12.50" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c6d.e" lane="r3.e_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="12.50" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c6d.w" lane="r3.w_0" startPos="50.00" endPos="52.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="12.50" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c7u.e" lane="r3.e_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="15.00" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c7u.w" lane="r3.w_0" startPos="47.50" endPos="50.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="15.00" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c7d.e" lane="r3.e_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="15.00" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c7d.w" lane="r3.w_0" startPos="47.50" endPos="50.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="15.00" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c8u.e" lane="r3.e_0" startPos="15.00" endPos="17.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="17.50" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c8u.w" lane="r3.w_0" startPos="45.00" endPos="47.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="17.50" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c8d.e" lane="r3.e_0" startPos="15.00" endPos="17.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="17.50" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c8d.w" lane="r3.w_0" startPos="45.00" endPos="47.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="17.50" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c9u.e" lane="r3.e_0" startPos="17.50" endPos="20.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="20.00" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c9u.w" lane="r3.w_0" startPos="42.50" endPos="45.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="20.00" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c9d.e" lane="r3.e_0" startPos="17.50" endPos="20.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="20.00" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c9d.w" lane="r3.w_0" startPos="42.50" endPos="45.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="20.00" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c10u.e" lane="r3.e_0" startPos="20.00" endPos="22.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="22.50" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c10u.w" lane="r3.w_0" startPos="40.00" endPos="42.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="22.50" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c10d.e" lane="r3.e_0" startPos="20.00" endPos="22.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="22.50" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c10d.w" lane="r3.w_0" startPos="40.00" endPos="42.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="22.50" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c11u.e" lane="r3.e_0" startPos="22.50" endPos="25.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="25.00" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c11u.w" lane="r3.w_0" startPos="37.50" endPos="40.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="25.00" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c11d.e" lane="r3.e_0" startPos="22.50" endPos="25.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="25.00" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c11d.w" lane="r3.w_0" startPos="37.50" endPos="40.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="25.00" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c12u.e" lane="r3.e_0" startPos="25.00" endPos="27.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="27.50" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c12u.w" lane="r3.w_0" startPos="35.00" endPos="37.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="27.50" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c12d.e" lane="r3.e_0" startPos="25.00" endPos="27.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="27.50" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c12d.w" lane="r3.w_0" startPos="35.00" endPos="37.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="27.50" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c13u.e" lane="r3.e_0" startPos="27.50" endPos="30.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="30.00" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c13u.w" lane="r3.w_0" startPos="32.50" endPos="35.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="30.00" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c13d.e" lane="r3.e_0" startPos="27.50" endPos="30.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="30.00" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c13d.w" lane="r3.w_0" startPos="32.50" endPos="35.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="30.00" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c14u.e" lane="r3.e_0" startPos="30.00" endPos="32.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="32.50" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c14u.w" lane="r3.w_0" startPos="30.00" endPos="32.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="32.50" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c14d.e" lane="r3.e_0" startPos="30.00" endPos="32.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="32.50" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c14d.w" lane="r3.w_0" startPos="30.00" endPos="32.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="32.50" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c15u.e" lane="r3.e_0" startPos="32.50" endPos="35.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="35.00" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c15u.w" lane="r3.w_0" startPos="27.50" endPos="30.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="35.00" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c15d.e" lane="r3.e_0" startPos="32.50" endPos="35.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="35.00" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c15d.w" lane="r3.w_0" startPos="27.50" endPos="30.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="35.00" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c16u.e" lane="r3.e_0" startPos="35.00" endPos="37.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="37.50" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c16u.w" lane="r3.w_0" startPos="25.00" endPos="27.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="37.50" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c16d.e" lane="r3.e_0" startPos="35.00" endPos="37.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="37.50" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c16d.w" lane="r3.w_0" startPos="25.00" endPos="27.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="37.50" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c17u.e" lane="r3.e_0" startPos="37.50" endPos="40.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="40.00" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c17u.w" lane="r3.w_0" startPos="22.50" endPos="25.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="40.00" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c17d.e" lane="r3.e_0" startPos="37.50" endPos="40.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="40.00" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c17d.w" lane="r3.w_0" startPos="22.50" endPos="25.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="40.00" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c18u.e" lane="r3.e_0" startPos="40.00" endPos="42.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="42.50" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c18u.w" lane="r3.w_0" startPos="20.00" endPos="22.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="42.50" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c18d.e" lane="r3.e_0" startPos="40.00" endPos="42.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="42.50" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c18d.w" lane="r3.w_0" startPos="20.00" endPos="22.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="42.50" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c19u.e" lane="r3.e_0" startPos="42.50" endPos="45.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="45.00" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c19u.w" lane="r3.w_0" startPos="17.50" endPos="20.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="45.00" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c19d.e" lane="r3.e_0" startPos="42.50" endPos="45.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="45.00" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c19d.w" lane="r3.w_0" startPos="17.50" endPos="20.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="45.00" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c20u.e" lane="r3.e_0" startPos="45.00" endPos="47.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="47.50" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c20u.w" lane="r3.w_0" startPos="15.00" endPos="17.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="47.50" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c20d.e" lane="r3.e_0" startPos="45.00" endPos="47.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="47.50" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c20d.w" lane="r3.w_0" startPos="15.00" endPos="17.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="47.50" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c21u.e" lane="r3.e_0" startPos="47.50" endPos="50.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="50.00" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c21u.w" lane="r3.w_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="50.00" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c21d.e" lane="r3.e_0" startPos="47.50" endPos="50.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="50.00" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c21d.w" lane="r3.w_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="50.00" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c22u.e" lane="r3.e_0" startPos="50.00" endPos="52.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="52.50" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c22u.w" lane="r3.w_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="52.50" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c22d.e" lane="r3.e_0" startPos="50.00" endPos="52.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="52.50" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c22d.w" lane="r3.w_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="52.50" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c23u.e" lane="r3.e_0" startPos="52.50" endPos="55.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="55.00" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c23u.w" lane="r3.w_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="55.00" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c23d.e" lane="r3.e_0" startPos="52.50" endPos="55.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="55.00" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c23d.w" lane="r3.w_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="55.00" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c24u.e" lane="r3.e_0" startPos="55.00" endPos="57.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="57.50" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c24u.w" lane="r3.w_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="57.50" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c24d.e" lane="r3.e_0" startPos="55.00" endPos="57.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="57.50" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c24d.w" lane="r3.w_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="57.50" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c25u.e" lane="r3.e_0" startPos="57.50" endPos="60.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="60.00" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c25u.w" lane="r3.w_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="60.00" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c25d.e" lane="r3.e_0" startPos="57.50" endPos="60.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="60.00" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c25d.w" lane="r3.w_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="60.00" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c26u.e" lane="r3.e_0" startPos="60.00" endPos="62.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="62.50" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c26u.w" lane="r3.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="62.50" y="-26.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r3c26d.e" lane="r3.e_0" startPos="60.00" endPos="62.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="62.50" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r3c26d.w" lane="r3.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="62.50" y="-37.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c2u.e" lane="r4.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="2.50" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c2u.w" lane="r4.w_0" startPos="60.00" endPos="62.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="2.50" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c2d.e" lane="r4.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="2.50" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c2d.w" lane="r4.w_0" startPos="60.00" endPos="62.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="2.50" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c3u.e" lane="r4.e_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="5.00" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c3u.w" lane="r4.w_0" startPos="57.50" endPos="60.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="5.00" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c3d.e" lane="r4.e_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="5.00" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c3d.w" lane="r4.w_0" startPos="57.50" endPos="60.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="5.00" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c4u.e" lane="r4.e_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="7.50" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c4u.w" lane="r4.w_0" startPos="55.00" endPos="57.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="7.50" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c4d.e" lane="r4.e_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="7.50" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c4d.w" lane="r4.w_0" startPos="55.00" endPos="57.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="7.50" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c5u.e" lane="r4.e_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="10.00" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c5u.w" lane="r4.w_0" startPos="52.50" endPos="55.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="10.00" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c5d.e" lane="r4.e_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="10.00" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c5d.w" lane="r4.w_0" startPos="52.50" endPos="55.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="10.00" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c6u.e" lane="r4.e_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="12.50" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c6u.w" lane="r4.w_0" startPos="50.00" endPos="52.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="12.50" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c6d.e" lane="r4.e_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="12.50" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c6d.w" lane="r4.w_0" startPos="50.00" endPos="52.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="12.50" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c7u.e" lane="r4.e_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="15.00" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c7u.w" lane="r4.w_0" startPos="47.50" endPos="50.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="15.00" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c7d.e" lane="r4.e_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="15.00" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c7d.w" lane="r4.w_0" startPos="47.50" endPos="50.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="15.00" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c8u.e" lane="r4.e_0" startPos="15.00" endPos="17.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="17.50" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c8u.w" lane="r4.w_0" startPos="45.00" endPos="47.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="17.50" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c8d.e" lane="r4.e_0" startPos="15.00" endPos="17.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="17.50" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c8d.w" lane="r4.w_0" startPos="45.00" endPos="47.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="17.50" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c9u.e" lane="r4.e_0" startPos="17.50" endPos="20.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="20.00" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c9u.w" lane="r4.w_0" startPos="42.50" endPos="45.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="20.00" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c9d.e" lane="r4.e_0" startPos="17.50" endPos="20.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="20.00" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c9d.w" lane="r4.w_0" startPos="42.50" endPos="45.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="20.00" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c10u.e" lane="r4.e_0" startPos="20.00" endPos="22.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="22.50" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c10u.w" lane="r4.w_0" startPos="40.00" endPos="42.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="22.50" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c10d.e" lane="r4.e_0" startPos="20.00" endPos="22.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="22.50" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c10d.w" lane="r4.w_0" startPos="40.00" endPos="42.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="22.50" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c11u.e" lane="r4.e_0" startPos="22.50" endPos="25.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="25.00" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c11u.w" lane="r4.w_0" startPos="37.50" endPos="40.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="25.00" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c11d.e" lane="r4.e_0" startPos="22.50" endPos="25.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="25.00" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c11d.w" lane="r4.w_0" startPos="37.50" endPos="40.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="25.00" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c12u.e" lane="r4.e_0" startPos="25.00" endPos="27.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="27.50" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c12u.w" lane="r4.w_0" startPos="35.00" endPos="37.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="27.50" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c12d.e" lane="r4.e_0" startPos="25.00" endPos="27.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="27.50" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c12d.w" lane="r4.w_0" startPos="35.00" endPos="37.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="27.50" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c13u.e" lane="r4.e_0" startPos="27.50" endPos="30.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="30.00" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c13u.w" lane="r4.w_0" startPos="32.50" endPos="35.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="30.00" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c13d.e" lane="r4.e_0" startPos="27.50" endPos="30.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="30.00" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c13d.w" lane="r4.w_0" startPos="32.50" endPos="35.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="30.00" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c14u.e" lane="r4.e_0" startPos="30.00" endPos="32.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="32.50" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c14u.w" lane="r4.w_0" startPos="30.00" endPos="32.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="32.50" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c14d.e" lane="r4.e_0" startPos="30.00" endPos="32.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="32.50" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c14d.w" lane="r4.w_0" startPos="30.00" endPos="32.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="32.50" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c15u.e" lane="r4.e_0" startPos="32.50" endPos="35.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="35.00" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c15u.w" lane="r4.w_0" startPos="27.50" endPos="30.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="35.00" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c15d.e" lane="r4.e_0" startPos="32.50" endPos="35.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="35.00" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c15d.w" lane="r4.w_0" startPos="27.50" endPos="30.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="35.00" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c16u.e" lane="r4.e_0" startPos="35.00" endPos="37.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="37.50" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c16u.w" lane="r4.w_0" startPos="25.00" endPos="27.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="37.50" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c16d.e" lane="r4.e_0" startPos="35.00" endPos="37.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="37.50" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c16d.w" lane="r4.w_0" startPos="25.00" endPos="27.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="37.50" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c17u.e" lane="r4.e_0" startPos="37.50" endPos="40.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="40.00" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c17u.w" lane="r4.w_0" startPos="22.50" endPos="25.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="40.00" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c17d.e" lane="r4.e_0" startPos="37.50" endPos="40.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="40.00" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c17d.w" lane="r4.w_0" startPos="22.50" endPos="25.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="40.00" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c18u.e" lane="r4.e_0" startPos="40.00" endPos="42.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="42.50" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c18u.w" lane="r4.w_0" startPos="20.00" endPos="22.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="42.50" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c18d.e" lane="r4.e_0" startPos="40.00" endPos="42.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="42.50" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c18d.w" lane="r4.w_0" startPos="20.00" endPos="22.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="42.50" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c19u.e" lane="r4.e_0" startPos="42.50" endPos="45.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="45.00" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c19u.w" lane="r4.w_0" startPos="17.50" endPos="20.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="45.00" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c19d.e" lane="r4.e_0" startPos="42.50" endPos="45.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="45.00" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c19d.w" lane="r4.w_0" startPos="17.50" endPos="20.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="45.00" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c20u.e" lane="r4.e_0" startPos="45.00" endPos="47.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="47.50" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c20u.w" lane="r4.w_0" startPos="15.00" endPos="17.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="47.50" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c20d.e" lane="r4.e_0" startPos="45.00" endPos="47.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="47.50" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c20d.w" lane="r4.w_0" startPos="15.00" endPos="17.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="47.50" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c21u.e" lane="r4.e_0" startPos="47.50" endPos="50.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="50.00" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c21u.w" lane="r4.w_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="50.00" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c21d.e" lane="r4.e_0" startPos="47.50" endPos="50.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="50.00" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c21d.w" lane="r4.w_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="50.00" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c22u.e" lane="r4.e_0" startPos="50.00" endPos="52.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="52.50" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c22u.w" lane="r4.w_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="52.50" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c22d.e" lane="r4.e_0" startPos="50.00" endPos="52.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="52.50" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c22d.w" lane="r4.w_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="52.50" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c23u.e" lane="r4.e_0" startPos="52.50" endPos="55.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="55.00" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c23u.w" lane="r4.w_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="55.00" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c23d.e" lane="r4.e_0" startPos="52.50" endPos="55.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="55.00" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c23d.w" lane="r4.w_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="55.00" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c24u.e" lane="r4.e_0" startPos="55.00" endPos="57.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="57.50" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c24u.w" lane="r4.w_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="57.50" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c24d.e" lane="r4.e_0" startPos="55.00" endPos="57.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="57.50" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c24d.w" lane="r4.w_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="57.50" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c25u.e" lane="r4.e_0" startPos="57.50" endPos="60.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="60.00" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c25u.w" lane="r4.w_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="60.00" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c25d.e" lane="r4.e_0" startPos="57.50" endPos="60.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="60.00" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c25d.w" lane="r4.w_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="60.00" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c26u.e" lane="r4.e_0" startPos="60.00" endPos="62.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="62.50" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c26u.w" lane="r4.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="62.50" y="-42.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r4c26d.e" lane="r4.e_0" startPos="60.00" endPos="62.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="62.50" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r4c26d.w" lane="r4.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="62.50" y="-53.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c2u.e" lane="r5.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="2.50" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c2u.w" lane="r5.w_0" startPos="60.00" endPos="62.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="2.50" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c2d.e" lane="r5.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="2.50" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c2d.w" lane="r5.w_0" startPos="60.00" endPos="62.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="2.50" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c3u.e" lane="r5.e_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="5.00" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c3u.w" lane="r5.w_0" startPos="57.50" endPos="60.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="5.00" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c3d.e" lane="r5.e_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="5.00" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c3d.w" lane="r5.w_0" startPos="57.50" endPos="60.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="5.00" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c4u.e" lane="r5.e_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="7.50" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c4u.w" lane="r5.w_0" startPos="55.00" endPos="57.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="7.50" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c4d.e" lane="r5.e_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="7.50" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c4d.w" lane="r5.w_0" startPos="55.00" endPos="57.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="7.50" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c5u.e" lane="r5.e_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="10.00" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c5u.w" lane="r5.w_0" startPos="52.50" endPos="55.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="10.00" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c5d.e" lane="r5.e_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="10.00" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c5d.w" lane="r5.w_0" startPos="52.50" endPos="55.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="10.00" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c6u.e" lane="r5.e_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="12.50" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c6u.w" lane="r5.w_0" startPos="50.00" endPos="52.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="12.50" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c6d.e" lane="r5.e_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="12.50" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c6d.w" lane="r5.w_0" startPos="50.00" endPos="52.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="12.50" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c7u.e" lane="r5.e_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="15.00" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c7u.w" lane="r5.w_0" startPos="47.50" endPos="50.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="15.00" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c7d.e" lane="r5.e_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="15.00" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c7d.w" lane="r5.w_0" startPos="47.50" endPos="50.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="15.00" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c8u.e" lane="r5.e_0" startPos="15.00" endPos="17.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="17.50" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c8u.w" lane="r5.w_0" startPos="45.00" endPos="47.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="17.50" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c8d.e" lane="r5.e_0" startPos="15.00" endPos="17.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="17.50" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c8d.w" lane="r5.w_0" startPos="45.00" endPos="47.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="17.50" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c9u.e" lane="r5.e_0" startPos="17.50" endPos="20.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="20.00" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c9u.w" lane="r5.w_0" startPos="42.50" endPos="45.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="20.00" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c9d.e" lane="r5.e_0" startPos="17.50" endPos="20.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="20.00" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c9d.w" lane="r5.w_0" startPos="42.50" endPos="45.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="20.00" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c10u.e" lane="r5.e_0" startPos="20.00" endPos="22.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="22.50" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c10u.w" lane="r5.w_0" startPos="40.00" endPos="42.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="22.50" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c10d.e" lane="r5.e_0" startPos="20.00" endPos="22.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="22.50" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c10d.w" lane="r5.w_0" startPos="40.00" endPos="42.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="22.50" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c11u.e" lane="r5.e_0" startPos="22.50" endPos="25.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="25.00" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c11u.w" lane="r5.w_0" startPos="37.50" endPos="40.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="25.00" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c11d.e" lane="r5.e_0" startPos="22.50" endPos="25.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="25.00" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c11d.w" lane="r5.w_0" startPos="37.50" endPos="40.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="25.00" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c12u.e" lane="r5.e_0" startPos="25.00" endPos="27.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="27.50" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c12u.w" lane="r5.w_0" startPos="35.00" endPos="37.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="27.50" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c12d.e" lane="r5.e_0" startPos="25.00" endPos="27.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="27.50" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c12d.w" lane="r5.w_0" startPos="35.00" endPos="37.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="27.50" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c13u.e" lane="r5.e_0" startPos="27.50" endPos="30.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="30.00" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c13u.w" lane="r5.w_0" startPos="32.50" endPos="35.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="30.00" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c13d.e" lane="r5.e_0" startPos="27.50" endPos="30.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="30.00" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c13d.w" lane="r5.w_0" startPos="32.50" endPos="35.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="30.00" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c14u.e" lane="r5.e_0" startPos="30.00" endPos="32.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="32.50" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c14u.w" lane="r5.w_0" startPos="30.00" endPos="32.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="32.50" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c14d.e" lane="r5.e_0" startPos="30.00" endPos="32.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="32.50" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c14d.w" lane="r5.w_0" startPos="30.00" endPos="32.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="32.50" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c15u.e" lane="r5.e_0" startPos="32.50" endPos="35.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="35.00" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c15u.w" lane="r5.w_0" startPos="27.50" endPos="30.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="35.00" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c15d.e" lane="r5.e_0" startPos="32.50" endPos="35.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="35.00" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c15d.w" lane="r5.w_0" startPos="27.50" endPos="30.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="35.00" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c16u.e" lane="r5.e_0" startPos="35.00" endPos="37.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="37.50" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c16u.w" lane="r5.w_0" startPos="25.00" endPos="27.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="37.50" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c16d.e" lane="r5.e_0" startPos="35.00" endPos="37.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="37.50" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c16d.w" lane="r5.w_0" startPos="25.00" endPos="27.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="37.50" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c17u.e" lane="r5.e_0" startPos="37.50" endPos="40.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="40.00" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c17u.w" lane="r5.w_0" startPos="22.50" endPos="25.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="40.00" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c17d.e" lane="r5.e_0" startPos="37.50" endPos="40.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="40.00" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c17d.w" lane="r5.w_0" startPos="22.50" endPos="25.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="40.00" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c18u.e" lane="r5.e_0" startPos="40.00" endPos="42.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="42.50" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c18u.w" lane="r5.w_0" startPos="20.00" endPos="22.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="42.50" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c18d.e" lane="r5.e_0" startPos="40.00" endPos="42.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="42.50" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c18d.w" lane="r5.w_0" startPos="20.00" endPos="22.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="42.50" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c19u.e" lane="r5.e_0" startPos="42.50" endPos="45.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="45.00" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c19u.w" lane="r5.w_0" startPos="17.50" endPos="20.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="45.00" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c19d.e" lane="r5.e_0" startPos="42.50" endPos="45.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="45.00" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c19d.w" lane="r5.w_0" startPos="17.50" endPos="20.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="45.00" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c20u.e" lane="r5.e_0" startPos="45.00" endPos="47.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="47.50" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c20u.w" lane="r5.w_0" startPos="15.00" endPos="17.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="47.50" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c20d.e" lane="r5.e_0" startPos="45.00" endPos="47.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="47.50" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c20d.w" lane="r5.w_0" startPos="15.00" endPos="17.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="47.50" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c21u.e" lane="r5.e_0" startPos="47.50" endPos="50.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="50.00" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c21u.w" lane="r5.w_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="50.00" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c21d.e" lane="r5.e_0" startPos="47.50" endPos="50.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="50.00" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c21d.w" lane="r5.w_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="50.00" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c22u.e" lane="r5.e_0" startPos="50.00" endPos="52.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="52.50" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c22u.w" lane="r5.w_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="52.50" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c22d.e" lane="r5.e_0" startPos="50.00" endPos="52.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="52.50" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c22d.w" lane="r5.w_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="52.50" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c23u.e" lane="r5.e_0" startPos="52.50" endPos="55.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="55.00" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c23u.w" lane="r5.w_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="55.00" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c23d.e" lane="r5.e_0" startPos="52.50" endPos="55.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="55.00" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c23d.w" lane="r5.w_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="55.00" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c24u.e" lane="r5.e_0" startPos="55.00" endPos="57.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="57.50" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c24u.w" lane="r5.w_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="57.50" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c24d.e" lane="r5.e_0" startPos="55.00" endPos="57.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="57.50" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c24d.w" lane="r5.w_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="57.50" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c25u.e" lane="r5.e_0" startPos="57.50" endPos="60.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="60.00" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c25u.w" lane="r5.w_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="60.00" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c25d.e" lane="r5.e_0" startPos="57.50" endPos="60.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="60.00" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c25d.w" lane="r5.w_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="60.00" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c26u.e" lane="r5.e_0" startPos="60.00" endPos="62.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="62.50" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c26u.w" lane="r5.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="62.50" y="-58.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r5c26d.e" lane="r5.e_0" startPos="60.00" endPos="62.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="62.50" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r5c26d.w" lane="r5.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="62.50" y="-69.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c2u.e" lane="r6.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="2.50" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c2u.w" lane="r6.w_0" startPos="60.00" endPos="62.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="2.50" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c2d.e" lane="r6.e_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="2.50" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c2d.w" lane="r6.w_0" startPos="60.00" endPos="62.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="2.50" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c3u.e" lane="r6.e_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="5.00" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c3u.w" lane="r6.w_0" startPos="57.50" endPos="60.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="5.00" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c3d.e" lane="r6.e_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="5.00" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c3d.w" lane="r6.w_0" startPos="57.50" endPos="60.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="5.00" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c4u.e" lane="r6.e_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="7.50" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c4u.w" lane="r6.w_0" startPos="55.00" endPos="57.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="7.50" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c4d.e" lane="r6.e_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="7.50" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c4d.w" lane="r6.w_0" startPos="55.00" endPos="57.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="7.50" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c5u.e" lane="r6.e_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="10.00" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c5u.w" lane="r6.w_0" startPos="52.50" endPos="55.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="10.00" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c5d.e" lane="r6.e_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="10.00" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c5d.w" lane="r6.w_0" startPos="52.50" endPos="55.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="10.00" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c6u.e" lane="r6.e_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="12.50" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c6u.w" lane="r6.w_0" startPos="50.00" endPos="52.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="12.50" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c6d.e" lane="r6.e_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="12.50" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c6d.w" lane="r6.w_0" startPos="50.00" endPos="52.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="12.50" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c7u.e" lane="r6.e_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="15.00" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c7u.w" lane="r6.w_0" startPos="47.50" endPos="50.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="15.00" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c7d.e" lane="r6.e_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="15.00" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c7d.w" lane="r6.w_0" startPos="47.50" endPos="50.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="15.00" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c8u.e" lane="r6.e_0" startPos="15.00" endPos="17.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="17.50" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c8u.w" lane="r6.w_0" startPos="45.00" endPos="47.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="17.50" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c8d.e" lane="r6.e_0" startPos="15.00" endPos="17.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="17.50" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c8d.w" lane="r6.w_0" startPos="45.00" endPos="47.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="17.50" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c9u.e" lane="r6.e_0" startPos="17.50" endPos="20.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="20.00" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c9u.w" lane="r6.w_0" startPos="42.50" endPos="45.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="20.00" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c9d.e" lane="r6.e_0" startPos="17.50" endPos="20.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="20.00" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c9d.w" lane="r6.w_0" startPos="42.50" endPos="45.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="20.00" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c10u.e" lane="r6.e_0" startPos="20.00" endPos="22.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="22.50" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c10u.w" lane="r6.w_0" startPos="40.00" endPos="42.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="22.50" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c10d.e" lane="r6.e_0" startPos="20.00" endPos="22.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="22.50" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c10d.w" lane="r6.w_0" startPos="40.00" endPos="42.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="22.50" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c11u.e" lane="r6.e_0" startPos="22.50" endPos="25.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="25.00" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c11u.w" lane="r6.w_0" startPos="37.50" endPos="40.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="25.00" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c11d.e" lane="r6.e_0" startPos="22.50" endPos="25.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="25.00" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c11d.w" lane="r6.w_0" startPos="37.50" endPos="40.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="25.00" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c12u.e" lane="r6.e_0" startPos="25.00" endPos="27.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="27.50" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c12u.w" lane="r6.w_0" startPos="35.00" endPos="37.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="27.50" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c12d.e" lane="r6.e_0" startPos="25.00" endPos="27.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="27.50" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c12d.w" lane="r6.w_0" startPos="35.00" endPos="37.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="27.50" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c13u.e" lane="r6.e_0" startPos="27.50" endPos="30.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="30.00" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c13u.w" lane="r6.w_0" startPos="32.50" endPos="35.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="30.00" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c13d.e" lane="r6.e_0" startPos="27.50" endPos="30.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="30.00" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c13d.w" lane="r6.w_0" startPos="32.50" endPos="35.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="30.00" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c14u.e" lane="r6.e_0" startPos="30.00" endPos="32.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="32.50" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c14u.w" lane="r6.w_0" startPos="30.00" endPos="32.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="32.50" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c14d.e" lane="r6.e_0" startPos="30.00" endPos="32.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="32.50" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c14d.w" lane="r6.w_0" startPos="30.00" endPos="32.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="32.50" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c15u.e" lane="r6.e_0" startPos="32.50" endPos="35.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="35.00" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c15u.w" lane="r6.w_0" startPos="27.50" endPos="30.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="35.00" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c15d.e" lane="r6.e_0" startPos="32.50" endPos="35.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="35.00" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c15d.w" lane="r6.w_0" startPos="27.50" endPos="30.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="35.00" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c16u.e" lane="r6.e_0" startPos="35.00" endPos="37.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="37.50" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c16u.w" lane="r6.w_0" startPos="25.00" endPos="27.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="37.50" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c16d.e" lane="r6.e_0" startPos="35.00" endPos="37.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="37.50" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c16d.w" lane="r6.w_0" startPos="25.00" endPos="27.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="37.50" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c17u.e" lane="r6.e_0" startPos="37.50" endPos="40.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="40.00" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c17u.w" lane="r6.w_0" startPos="22.50" endPos="25.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="40.00" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c17d.e" lane="r6.e_0" startPos="37.50" endPos="40.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="40.00" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c17d.w" lane="r6.w_0" startPos="22.50" endPos="25.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="40.00" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c18u.e" lane="r6.e_0" startPos="40.00" endPos="42.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="42.50" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c18u.w" lane="r6.w_0" startPos="20.00" endPos="22.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="42.50" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c18d.e" lane="r6.e_0" startPos="40.00" endPos="42.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="42.50" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c18d.w" lane="r6.w_0" startPos="20.00" endPos="22.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="42.50" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c19u.e" lane="r6.e_0" startPos="42.50" endPos="45.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="45.00" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c19u.w" lane="r6.w_0" startPos="17.50" endPos="20.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="45.00" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c19d.e" lane="r6.e_0" startPos="42.50" endPos="45.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="45.00" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c19d.w" lane="r6.w_0" startPos="17.50" endPos="20.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="45.00" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c20u.e" lane="r6.e_0" startPos="45.00" endPos="47.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="47.50" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c20u.w" lane="r6.w_0" startPos="15.00" endPos="17.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="47.50" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c20d.e" lane="r6.e_0" startPos="45.00" endPos="47.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="47.50" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c20d.w" lane="r6.w_0" startPos="15.00" endPos="17.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="47.50" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c21u.e" lane="r6.e_0" startPos="47.50" endPos="50.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="50.00" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c21u.w" lane="r6.w_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="50.00" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c21d.e" lane="r6.e_0" startPos="47.50" endPos="50.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="50.00" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c21d.w" lane="r6.w_0" startPos="12.50" endPos="15.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="50.00" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c22u.e" lane="r6.e_0" startPos="50.00" endPos="52.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="52.50" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c22u.w" lane="r6.w_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="52.50" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c22d.e" lane="r6.e_0" startPos="50.00" endPos="52.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="52.50" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c22d.w" lane="r6.w_0" startPos="10.00" endPos="12.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="52.50" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c23u.e" lane="r6.e_0" startPos="52.50" endPos="55.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="55.00" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c23u.w" lane="r6.w_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="55.00" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c23d.e" lane="r6.e_0" startPos="52.50" endPos="55.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="55.00" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c23d.w" lane="r6.w_0" startPos="7.50" endPos="10.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="55.00" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c24u.e" lane="r6.e_0" startPos="55.00" endPos="57.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="57.50" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c24u.w" lane="r6.w_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="57.50" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c24d.e" lane="r6.e_0" startPos="55.00" endPos="57.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="57.50" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c24d.w" lane="r6.w_0" startPos="5.00" endPos="7.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="57.50" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c25u.e" lane="r6.e_0" startPos="57.50" endPos="60.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="60.00" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c25u.w" lane="r6.w_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="60.00" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c25d.e" lane="r6.e_0" startPos="57.50" endPos="60.00" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="60.00" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c25d.w" lane="r6.w_0" startPos="2.50" endPos="5.00" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="60.00" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c26u.e" lane="r6.e_0" startPos="60.00" endPos="62.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="62.50" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c26u.w" lane="r6.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="62.50" y="-74.30" angle="0"/>
    </parkingArea>
    <parkingArea id="r6c26d.e" lane="r6.e_0" startPos="60.00" endPos="62.50" roadsideCapacity="0" width="2.5" length="5.0">
        <space x="62.50" y="-85.70" angle="180"/>
    </parkingArea>
    <parkingArea id="r6c26d.w" lane="r6.w_0" startPos="0.00" endPos="2.50" roadsideCapacity="0" lefthand="true" width="2.5" length="5.0">
        <space x="62.50" y="-85.70" angle="180"/>
    </parkingArea>
</additional>
