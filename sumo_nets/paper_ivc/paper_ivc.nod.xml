<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="r1c1" x="0.00" y="-0.00" type="priority"/>
    <node id="r1c20" x="51.30" y="-0.00" type="priority"/>
    <node id="r2c1" x="0.00" y="-19.00" type="priority"/>
    <node id="r2c20" x="51.30" y="-19.00" type="priority"/>
    <node id="r3c1" x="0.00" y="-38.00" type="priority"/>
    <node id="r3c20" x="51.30" y="-38.00" type="priority"/>
    <node id="r4c1" x="0.00" y="-57.00" type="priority"/>
    <node id="r4c20" x="51.30" y="-57.00" type="priority"/>
    <node id="r5c1" x="0.00" y="-76.00" type="priority"/>
    <node id="r5c20" x="51.30" y="-76.00" type="priority"/>
    <node id="gate" x="63.30" y="-76.00" type="priority"/>
    <node id="outside" x="83.30" y="-76.00" type="priority" fringe="outer"/>
</nodes>
