<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="r1c1" x="0.00" y="-0.00" type="priority"/>
    <node id="r1c8" x="17.50" y="-0.00" type="priority"/>
    <node id="r2c1" x="0.00" y="-19.00" type="priority"/>
    <node id="r2c8" x="17.50" y="-19.00" type="priority"/>
    <node id="r3c1" x="0.00" y="-38.00" type="priority"/>
    <node id="r3c8" x="17.50" y="-38.00" type="priority"/>
    <node id="gate" x="29.50" y="-38.00" type="priority"/>
    <node id="outside" x="49.50" y="-38.00" type="priority" fringe="outer"/>
</nodes>
