<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="r1c1" x="0.00" y="-0.00" type="priority"/>
    <node id="r1c27" x="65.00" y="-0.00" type="priority"/>
    <node id="r2c1" x="0.00" y="-16.00" type="priority"/>
    <node id="r2c27" x="65.00" y="-16.00" type="priority"/>
    <node id="r3c1" x="0.00" y="-32.00" type="priority"/>
    <node id="r3c27" x="65.00" y="-32.00" type="priority"/>
    <node id="r4c1" x="0.00" y="-48.00" type="priority"/>
    <node id="r4c27" x="65.00" y="-48.00" type="priority"/>
    <node id="r5c1" x="0.00" y="-64.00" type="priority"/>
    <node id="r5c27" x="65.00" y="-64.00" type="priority"/>
    <node id="r6c1" x="0.00" y="-80.00" type="priority"/>
    <node id="r6c27" x="65.00" y="-80.00" type="priority"/>
    <node id="gate" x="77.00" y="-80.00" type="priority"/>
    <node id="outside" x="97.00" y="-80.00" type="priority" fringe="outer"/>
</nodes>
