<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="r1c1" x="-10.65" y="-0.00" type="priority"/>
    <node id="r1c7" x="26.85" y="-0.00" type="priority"/>
    <node id="r1b1" x="1.35" y="-0.00" type="priority"/>
    <node id="r1b2" x="4.05" y="-0.00" type="priority"/>
    <node id="r1b3" x="6.75" y="-0.00" type="priority"/>
    <node id="r1b4" x="9.45" y="-0.00" type="priority"/>
    <node id="r1b5" x="12.15" y="-0.00" type="priority"/>
    <node id="r1b6" x="14.85" y="-0.00" type="priority"/>
    <node id="r2c1" x="-10.65" y="-19.00" type="priority"/>
    <node id="r2c7" x="26.85" y="-19.00" type="priority"/>
    <node id="r2b1" x="1.35" y="-19.00" type="priority"/>
    <node id="r2b2" x="4.05" y="-19.00" type="priority"/>
    <node id="r2b3" x="6.75" y="-19.00" type="priority"/>
    <node id="r2b4" x="9.45" y="-19.00" type="priority"/>
    <node id="r2b5" x="12.15" y="-19.00" type="priority"/>
    <node id="r2b6" x="14.85" y="-19.00" type="priority"/>
    <node id="r3c1" x="-10.65" y="-38.00" type="priority"/>
    <node id="r3c7" x="26.85" y="-38.00" type="priority"/>
    <node id="r3b1" x="1.35" y="-38.00" type="priority"/>
    <node id="r3b2" x="4.05" y="-38.00" type="priority"/>
    <node id="r3b3" x="6.75" y="-38.00" type="priority"/>
    <node id="r3b4" x="9.45" y="-38.00" type="priority"/>
    <node id="r3b5" x="12.15" y="-38.00" type="priority"/>
    <node id="r3b6" x="14.85" y="-38.00" type="priority"/>
    <node id="gate" x="38.85" y="-38.00" type="priority"/>
    <node id="outside" x="58.85" y="-38.00" type="priority"/>
</nodes>
