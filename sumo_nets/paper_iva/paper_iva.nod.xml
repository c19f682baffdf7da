<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="r1c1" x="-10.75" y="-0.00" type="priority"/>
    <node id="r1c8" x="28.25" y="-0.00" type="priority"/>
    <node id="r1b1" x="1.25" y="-0.00" type="priority"/>
    <node id="r1b2" x="3.75" y="-0.00" type="priority"/>
    <node id="r1b3" x="6.25" y="-0.00" type="priority"/>
    <node id="r1b4" x="8.75" y="-0.00" type="priority"/>
    <node id="r1b5" x="11.25" y="-0.00" type="priority"/>
    <node id="r1b6" x="13.75" y="-0.00" type="priority"/>
    <node id="r1b7" x="16.25" y="-0.00" type="priority"/>
    <node id="r2c1" x="-10.75" y="-19.00" type="priority"/>
    <node id="r2c8" x="28.25" y="-19.00" type="priority"/>
    <node id="r2b1" x="1.25" y="-19.00" type="priority"/>
    <node id="r2b2" x="3.75" y="-19.00" type="priority"/>
    <node id="r2b3" x="6.25" y="-19.00" type="priority"/>
    <node id="r2b4" x="8.75" y="-19.00" type="priority"/>
    <node id="r2b5" x="11.25" y="-19.00" type="priority"/>
    <node id="r2b6" x="13.75" y="-19.00" type="priority"/>
    <node id="r2b7" x="16.25" y="-19.00" type="priority"/>
    <node id="r3c1" x="-10.75" y="-38.00" type="priority"/>
    <node id="r3c8" x="28.25" y="-38.00" type="priority"/>
    <node id="r3b1" x="1.25" y="-38.00" type="priority"/>
    <node id="r3b2" x="3.75" y="-38.00" type="priority"/>
    <node id="r3b3" x="6.25" y="-38.00" type="priority"/>
    <node id="r3b4" x="8.75" y="-38.00" type="priority"/>
    <node id="r3b5" x="11.25" y="-38.00" type="priority"/>
    <node id="r3b6" x="13.75" y="-38.00" type="priority"/>
    <node id="r3b7" x="16.25" y="-38.00" type="priority"/>
    <node id="gate" x="40.25" y="-38.00" type="priority"/>
    <node id="outside" x="60.25" y="-38.00" type="priority"/>
</nodes>
