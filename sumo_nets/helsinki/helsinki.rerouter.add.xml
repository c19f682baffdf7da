<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <rerouter id="parking" edges="-122595217 -16961928 -27558515 -30141049 -30329872 -363115917 122595217 16961928 27558515 30141049 30329872 363115917" vTypes="ego">
        <interval begin="0" end="1e9">
            <parkingAreaReroute id="pa-27558515_R00" visible="false"/>
            <parkingAreaReroute id="pa-27558515_R01" visible="false"/>
            <parkingAreaReroute id="pa-27558515_R02" visible="false"/>
            <parkingAreaReroute id="pa-27558515_R03" visible="false"/>
            <parkingAreaReroute id="pa-27558515_R04" visible="false"/>
            <parkingAreaReroute id="pa-27558515_R05" visible="false"/>
            <parkingAreaReroute id="pa-27558515_R06" visible="false"/>
            <parkingAreaReroute id="pa-27558515_R07" visible="false"/>
            <parkingAreaReroute id="pa-27558515_R08" visible="false"/>
            <parkingAreaReroute id="pa-27558515_R09" visible="false"/>
            <parkingAreaReroute id="pa-27558515_R10" visible="false"/>
            <parkingAreaReroute id="pa-27558515_R11" visible="false"/>
            <parkingAreaReroute id="pa-27558515_R12" visible="false"/>
            <parkingAreaReroute id="pa-27558515_R13" visible="false"/>
            <parkingAreaReroute id="pa-27558515_R14" visible="false"/>
            <parkingAreaReroute id="pa-27558515_R15" visible="false"/>
            <parkingAreaReroute id="pa-27558515_R16" visible="false"/>
            <parkingAreaReroute id="pa-27558515_R17" visible="false"/>
            <parkingAreaReroute id="pa-27558515_R18" visible="false"/>
            <parkingAreaReroute id="pa-27558515_R19" visible="false"/>
            <parkingAreaReroute id="pa-27558515_R20" visible="false"/>
            <parkingAreaReroute id="pa-27558515_R21" visible="false"/>
            <parkingAreaReroute id="pa-27558515_R22" visible="false"/>
            <parkingAreaReroute id="pa-27558515_R23" visible="false"/>
            <parkingAreaReroute id="pa-27558515_R24" visible="false"/>
            <parkingAreaReroute id="pa-27558515_R25" visible="false"/>
            <parkingAreaReroute id="pa27558515_R00" visible="false"/>
            <parkingAreaReroute id="pa27558515_R01" visible="false"/>
            <parkingAreaReroute id="pa27558515_R02" visible="false"/>
            <parkingAreaReroute id="pa27558515_R03" visible="false"/>
            <parkingAreaReroute id="pa27558515_R04" visible="false"/>
            <parkingAreaReroute id="pa27558515_R05" visible="false"/>
            <parkingAreaReroute id="pa27558515_R06" visible="false"/>
            <parkingAreaReroute id="pa27558515_R07" visible="false"/>
            <parkingAreaReroute id="pa27558515_R08" visible="false"/>
            <parkingAreaReroute id="pa27558515_R09" visible="false"/>
            <parkingAreaReroute id="pa27558515_R10" visible="false"/>
            <parkingAreaReroute id="pa27558515_R11" visible="false"/>
            <parkingAreaReroute id="pa27558515_R12" visible="false"/>
            <parkingAreaReroute id="pa27558515_R13" visible="false"/>
            <parkingAreaReroute id="pa27558515_R14" visible="false"/>
            <parkingAreaReroute id="pa27558515_R15" visible="false"/>
            <parkingAreaReroute id="pa27558515_R16" visible="false"/>
        </interval>
    </rerouter>
</additional>
