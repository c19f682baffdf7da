<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="r1c1" x="0.00" y="-0.00" type="priority"/>
    <node id="r1c7" x="16.20" y="-0.00" type="priority"/>
    <node id="r2c1" x="0.00" y="-19.00" type="priority"/>
    <node id="r2c7" x="16.20" y="-19.00" type="priority"/>
    <node id="r3c1" x="0.00" y="-38.00" type="priority"/>
    <node id="r3c7" x="16.20" y="-38.00" type="priority"/>
    <node id="gate" x="28.20" y="-38.00" type="priority"/>
    <node id="outside" x="48.20" y="-38.00" type="priority" fringe="outer"/>
</nodes>
