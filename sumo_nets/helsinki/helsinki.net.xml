<?xml version="1.0" encoding="UTF-8"?>

<!-- Map data (c) OpenStreetMap contributors, ODbL 1.0 (openstreetmap.org/copyright); built by `parksim import-osm scenarios/osm/helsinki_27558514.osm` -->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-385547.92,-6672180.37" convBoundary="0.00,0.00,156.55,252.29" origBoundary="24.937194,60.170449,24.940070,60.173106" projParameter="+proj=utm +zone=35 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.secondary" priority="11" numLanes="1" speed="27.78" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0"/>
    <type id="highway.service" priority="1" numLanes="1" speed="5.56" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" oneway="0"/>
    <type id="highway.unclassified" priority="4" numLanes="1" speed="13.89" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0"/>

    <edge id=":1369465901_0" function="internal">
        <lane id=":1369465901_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.07" length="7.84" shape="100.30,182.80 102.39,183.31 103.81,184.37 104.55,185.98 104.61,188.13"/>
    </edge>
    <edge id=":1369465901_1" function="internal">
        <lane id=":1369465901_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.90" length="2.61" shape="101.43,187.77 101.41,187.05 101.16,186.51 100.69,186.16 99.99,185.99"/>
    </edge>
    <edge id=":1369465908_0" function="internal">
        <lane id=":1369465908_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="0.10" shape="103.36,198.22 103.36,198.22"/>
    </edge>
    <edge id=":1369465908_1" function="internal">
        <lane id=":1369465908_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="0.10" shape="100.18,197.80 100.18,197.80"/>
    </edge>
    <edge id=":1458153325_0" function="internal">
        <lane id=":1458153325_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="8.17" shape="97.43,60.05 95.05,59.98 93.41,60.33 91.76,60.70 89.37,60.70"/>
        <lane id=":1458153325_0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="8.17" shape="97.43,60.05 95.09,59.48 93.57,58.74 92.05,58.01 89.70,57.52"/>
    </edge>
    <edge id=":1650748914_0" function="internal">
        <lane id=":1650748914_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="5.56" length="5.68" shape="129.28,59.58 134.88,60.56"/>
    </edge>
    <edge id=":175873101_0" function="internal">
        <lane id=":175873101_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.65" length="4.67" shape="97.95,252.44 97.05,253.56 96.21,253.88 95.45,253.41 94.77,252.14"/>
    </edge>
    <edge id=":178596398_0" function="internal">
        <lane id=":178596398_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="0.27" shape="24.14,43.54 24.37,43.57"/>
        <lane id=":178596398_0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="0.27" shape="23.77,46.72 24.08,46.76"/>
    </edge>
    <edge id=":257750496_0" function="internal">
        <lane id=":257750496_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="5.56" length="11.01" shape="130.60,65.50 126.57,65.10 124.31,64.05 123.82,62.34 125.10,59.98"/>
    </edge>
    <edge id=":257750496_1" function="internal">
        <lane id=":257750496_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="3.61" length="3.34" shape="127.31,62.42 130.65,62.30"/>
    </edge>
    <edge id=":257750497_0" function="internal">
        <lane id=":257750497_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="5.56" length="7.71" shape="134.68,60.52 132.55,60.35 130.63,60.58 128.94,61.23 127.46,62.28"/>
    </edge>
    <edge id=":257750497_1" function="internal">
        <lane id=":257750497_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="5.56" length="14.20" shape="134.68,60.52 120.70,58.03"/>
    </edge>
    <edge id=":257750497_2" function="internal">
        <lane id=":257750497_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="5.56" length="8.07" shape="134.68,60.52 138.87,53.62"/>
    </edge>
    <edge id=":257750497_3" function="internal">
        <lane id=":257750497_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="5.56" length="13.99" shape="140.32,57.72 136.72,57.93 133.39,58.71 130.31,60.13 127.46,62.28"/>
    </edge>
    <edge id=":257750497_4" function="internal">
        <lane id=":257750497_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="5.56" length="19.64" shape="140.32,57.72 135.84,57.87 130.48,58.19 125.14,58.36 120.70,58.03"/>
    </edge>
    <edge id=":257750497_5" function="internal">
        <lane id=":257750497_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="4.48" length="5.14" shape="125.22,59.82 125.19,59.40 124.42,58.96 122.93,58.50 120.70,58.03"/>
    </edge>
    <edge id=":257750497_6" function="internal">
        <lane id=":257750497_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="5.56" length="14.99" shape="125.22,59.82 138.87,53.62"/>
    </edge>
    <edge id=":302561525_0" function="internal">
        <lane id=":302561525_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.40" shape="88.49,184.89 74.16,183.50"/>
    </edge>
    <edge id=":302561525_1" function="internal">
        <lane id=":302561525_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.95" length="4.08" shape="88.49,184.89 84.70,183.97 84.55,183.86"/>
    </edge>
    <edge id=":302561525_6" function="internal">
        <lane id=":302561525_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.95" length="10.13" shape="84.55,183.86 82.11,182.06 80.74,179.16 80.58,175.28"/>
    </edge>
    <edge id=":302561525_2" function="internal">
        <lane id=":302561525_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.50" length="9.04" shape="83.77,175.58 83.87,178.06 84.74,179.90 86.38,181.12 88.80,181.70"/>
    </edge>
    <edge id=":302561525_3" function="internal">
        <lane id=":302561525_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.95" length="14.19" shape="83.77,175.58 82.83,179.36 80.92,181.94 78.03,183.32 74.16,183.50"/>
    </edge>
    <edge id=":302561525_4" function="internal">
        <lane id=":302561525_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.52" length="9.03" shape="74.46,180.31 76.93,180.20 78.77,179.32 79.99,177.68 80.58,175.28"/>
    </edge>
    <edge id=":302561525_5" function="internal">
        <lane id=":302561525_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.40" shape="74.46,180.31 88.80,181.70"/>
    </edge>
    <edge id=":302745651_0" function="internal">
        <lane id=":302745651_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="5.56" length="0.10" shape="137.36,54.41 137.36,54.41"/>
    </edge>
    <edge id=":315280754_0" function="internal">
        <lane id=":315280754_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="0.28" shape="94.18,50.08 94.49,50.12"/>
        <lane id=":315280754_0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="0.28" shape="93.88,53.27 94.13,53.30"/>
    </edge>
    <edge id=":315280763_0" function="internal">
        <lane id=":315280763_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="0.10" shape="105.17,60.85 105.17,60.85"/>
    </edge>
    <edge id=":334436993_0" function="internal">
        <lane id=":334436993_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.95" length="3.41" shape="56.89,181.83 53.57,181.02"/>
    </edge>
    <edge id=":334436993_4" function="internal">
        <lane id=":334436993_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.95" length="10.78" shape="53.57,181.02 53.11,180.91 50.53,179.00 49.16,176.10 48.98,172.21"/>
    </edge>
    <edge id=":334436993_1" function="internal">
        <lane id=":334436993_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="9.03" shape="52.17,172.53 52.28,175.00 53.15,176.84 54.79,178.06 57.20,178.64"/>
    </edge>
    <edge id=":334436993_2" function="internal">
        <lane id=":334436993_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.93" length="10.36" shape="42.71,178.85 45.19,178.63 47.06,177.46 48.33,175.32 48.98,172.21"/>
    </edge>
    <edge id=":334436993_3" function="internal">
        <lane id=":334436993_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.50" shape="42.71,178.85 46.37,178.95 49.95,178.74 53.53,178.54 57.20,178.64"/>
    </edge>
    <edge id=":335032894_0" function="internal">
        <lane id=":335032894_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="5.22" length="5.43" shape="138.70,24.95 138.14,25.62 137.87,27.17 137.79,28.91 137.77,30.15"/>
    </edge>
    <edge id=":335032894_1" function="internal">
        <lane id=":335032894_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="5.56" length="8.81" shape="138.70,24.95 136.09,24.88 134.29,24.84 132.50,24.90 129.90,25.14"/>
    </edge>
    <edge id=":335032894_2" function="internal">
        <lane id=":335032894_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="4.24" length="6.64" shape="135.98,16.23 139.65,21.77"/>
    </edge>
    <edge id=":335032894_3" function="internal">
        <lane id=":335032894_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="5.56" length="14.35" shape="135.98,16.23 136.85,17.13 137.44,19.75 137.75,24.09 137.77,30.15"/>
    </edge>
    <edge id=":335032894_4" function="internal">
        <lane id=":335032894_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="5.56" length="8.64" shape="134.17,31.23 133.96,28.39 133.18,26.42 131.83,25.34 129.90,25.14"/>
    </edge>
    <edge id=":335032894_5" function="internal">
        <lane id=":335032894_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="5.56" length="11.92" shape="134.17,31.23 134.59,27.40 135.64,24.55 137.33,22.67 139.65,21.77"/>
    </edge>
    <edge id=":335032894_6" function="internal">
        <lane id=":335032894_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="3.41" length="3.76" shape="134.17,31.23 137.77,30.15"/>
    </edge>
    <edge id=":335033118_0" function="internal">
        <lane id=":335033118_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="3.65" length="4.67" shape="87.91,105.51 88.83,104.40 89.67,104.09 90.42,104.57 91.09,105.85"/>
    </edge>
    <edge id=":337282872_0" function="internal">
        <lane id=":337282872_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="0.10" shape="69.39,47.77 69.39,47.77"/>
        <lane id=":337282872_0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="0.10" shape="69.09,50.95 69.09,50.95"/>
    </edge>
    <edge id=":337282876_0" function="internal">
        <lane id=":337282876_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="0.29" shape="68.28,58.50 67.97,58.46"/>
        <lane id=":337282876_0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="0.29" shape="68.61,55.31 68.34,55.28"/>
    </edge>
    <edge id=":3673096873_0" function="internal">
        <lane id=":3673096873_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="3.65" length="4.67" shape="51.37,147.78 52.28,146.67 53.12,146.35 53.87,146.82 54.55,148.10"/>
    </edge>
    <edge id=":60069305_0" function="internal">
        <lane id=":60069305_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.51" length="9.03" shape="6.37,169.71 6.48,172.18 7.36,174.03 9.00,175.24 11.40,175.82"/>
    </edge>
    <edge id=":6138118843_0" function="internal">
        <lane id=":6138118843_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="5.56" length="0.10" shape="133.66,54.30 133.66,54.30"/>
    </edge>
    <edge id=":733251962_0" function="internal">
        <lane id=":733251962_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="8.33" length="0.78" shape="17.10,57.89 17.18,57.12"/>
    </edge>
    <edge id=":733251962_1" function="internal">
        <lane id=":733251962_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="8.33" length="0.80" shape="13.99,56.78 13.92,57.57"/>
    </edge>
    <edge id=":cluster_25414150_315280752_0" function="internal">
        <lane id=":cluster_25414150_315280752_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.70" length="1.66" shape="120.51,57.99 119.83,59.51"/>
    </edge>
    <edge id=":cluster_25414150_315280752_1" function="internal">
        <lane id=":cluster_25414150_315280752_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.82" length="12.19" shape="120.51,57.99 117.41,56.88 115.76,54.98 115.56,52.29 116.80,48.82"/>
    </edge>
    <edge id=":cluster_25414150_315280752_2" function="internal">
        <lane id=":cluster_25414150_315280752_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="8.41" shape="124.51,52.73 123.48,55.01 122.75,56.63 121.74,57.99 119.83,59.51"/>
    </edge>
    <edge id=":cluster_25414150_315280752_3" function="internal">
        <lane id=":cluster_25414150_315280752_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.98" length="3.05" shape="112.91,49.29 113.40,48.88 113.59,48.48 113.71,48.00 113.95,47.37"/>
        <lane id=":cluster_25414150_315280752_3_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="3.05" shape="114.71,51.94 115.59,51.26 116.03,50.63 116.34,49.87 116.80,48.82"/>
    </edge>
    <edge id=":cluster_257749148_315280758_733251933_0" function="internal">
        <lane id=":cluster_257749148_315280758_733251933_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="16.03" shape="31.51,54.20 25.41,53.81 20.97,54.26 18.21,55.55 17.12,57.69"/>
    </edge>
    <edge id=":cluster_257749148_315280758_733251933_1" function="internal">
        <lane id=":cluster_257749148_315280758_733251933_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.01" shape="31.51,54.20 8.69,52.58"/>
        <lane id=":cluster_257749148_315280758_733251933_1_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="23.01" shape="31.89,51.02 8.80,49.38"/>
    </edge>
    <edge id=":cluster_257749148_315280758_733251933_3" function="internal">
        <lane id=":cluster_257749148_315280758_733251933_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.10" length="8.20" shape="13.94,57.38 13.78,55.35 12.85,53.88 11.15,52.95 8.69,52.58"/>
    </edge>

    <edge id="-122595217" from="302561525" to="1369465901" priority="4" type="highway.unclassified" shape="81.48,182.60 94.19,183.83 97.16,184.11 103.39,184.71">
        <lane id="-122595217_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="11.56" shape="88.80,181.70 94.34,182.24 97.31,182.52 100.30,182.80">
            <param key="origId" value="122595217"/>
        </lane>
    </edge>
    <edge id="-16961928" from="1369465901" to="1369465908" priority="4" type="highway.unclassified" shape="103.39,184.71 102.59,191.69 101.77,198.01">
        <lane id="-16961928_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="10.16" shape="104.61,188.13 104.18,191.88 103.36,198.22">
            <param key="origId" value="16961928"/>
        </lane>
    </edge>
    <edge id="-245060395" from="60069305" to="733251962" priority="1" type="highway.service" shape="4.24,175.13 9.62,118.90 9.86,116.38 10.04,114.49 15.23,60.32 15.60,56.80">
        <lane id="-245060395_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="8.33" length="113.15" shape="3.18,169.41 8.03,118.75 8.27,116.23 8.45,114.34 13.64,60.17 13.99,56.78">
            <param key="origId" value="245060395"/>
        </lane>
    </edge>
    <edge id="-27558515" from="335033118" to="302561525" priority="1" type="highway.service" shape="89.50,105.68 85.29,145.78 82.29,174.30 82.02,176.96 81.48,182.60">
        <lane id="-27558515_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="5.56" length="70.12" shape="91.09,105.85 86.88,145.95 83.88,174.47 83.77,175.58">
            <param key="origId" value="27558515"/>
        </lane>
    </edge>
    <edge id="-30141049" from="175873101" to="1369465908" priority="4" type="highway.unclassified" shape="96.36,252.29 100.05,211.92 100.27,209.57 101.77,198.01">
        <lane id="-30141049_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="54.62" shape="94.77,252.14 98.46,211.77 98.68,209.39 100.18,197.80">
            <param key="origId" value="30141049"/>
        </lane>
    </edge>
    <edge id="-30329872" from="302561525" to="334436993" priority="4" type="highway.unclassified">
        <lane id="-30329872_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.35" shape="74.16,183.50 56.89,181.83">
            <param key="origId" value="30329872"/>
        </lane>
    </edge>
    <edge id="-30368636#0" from="335032894" to="257750496" priority="1" type="highway.service" shape="136.12,23.31 132.40,23.26 130.08,23.51 131.10,18.94 132.57,13.71 133.85,14.56 149.36,15.09 150.95,15.35 152.30,15.84 153.55,16.61 154.70,17.47 155.67,18.71 156.27,20.09 156.55,21.58 155.75,58.12 155.48,59.46 154.85,60.55 153.81,61.78 152.65,62.79 151.45,63.53 149.70,64.18 123.45,63.80">
        <lane id="-30368636#0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="5.56" length="115.10" shape="129.90,25.14 128.03,25.34 129.55,18.55 131.62,11.16 134.36,12.98 149.52,13.49 151.36,13.80 153.00,14.39 154.45,15.29 155.83,16.32 157.06,17.88 157.81,19.62 158.15,21.45 157.35,58.30 157.00,60.03 156.16,61.47 154.95,62.91 153.60,64.08 152.16,64.97 149.98,65.78 130.60,65.50">
            <param key="origId" value="30368636"/>
        </lane>
    </edge>
    <edge id="-30368636#1" from="257750497" to="335032894" priority="1" type="highway.service" shape="127.67,59.33 129.48,55.98 140.45,56.12 140.67,23.23 139.78,23.37 136.12,23.31">
        <lane id="-30368636#1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="5.56" length="30.55" shape="138.87,53.62 139.06,25.10 139.89,24.97 138.70,24.95">
            <param key="origId" value="30368636"/>
        </lane>
    </edge>
    <edge id="-30368636#2" from="257750496" to="257750497" priority="1" type="highway.service" shape="123.45,63.80 125.87,61.57 127.67,59.33">
        <lane id="-30368636#2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="5.56" length="0.20" shape="125.10,59.98 125.22,59.82">
            <param key="origId" value="30368636"/>
        </lane>
    </edge>
    <edge id="-363115917" from="3673096873" to="334436993" priority="1" type="highway.service" shape="52.96,147.94 50.40,174.16 49.87,179.54">
        <lane id="-363115917_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="5.56" length="24.55" shape="54.55,148.10 52.17,172.53">
            <param key="origId" value="363115917"/>
        </lane>
    </edge>
    <edge id="-50343385" from="733251962" to="cluster_257749148_315280758_733251933" priority="1" type="highway.service" shape="15.60,56.80 16.15,51.24">
        <lane id="-50343385_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="8.33" length="0.20" shape="13.92,57.57 13.94,57.38">
            <param key="origId" value="50343385"/>
        </lane>
        <param key="origTo" value="733251933"/>
    </edge>
    <edge id="122595217" from="1369465901" to="302561525" priority="4" type="highway.unclassified" shape="103.39,184.71 97.16,184.11 94.19,183.83 81.48,182.60">
        <lane id="122595217_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="11.56" shape="99.99,185.99 97.01,185.70 94.04,185.42 88.49,184.89">
            <param key="origId" value="122595217"/>
        </lane>
    </edge>
    <edge id="152248212#0" from="1650748914" to="257750497" priority="1" type="highway.service" spreadType="center">
        <lane id="152248212#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="5.56" length="0.20" shape="134.88,60.56 134.68,60.52">
            <param key="origId" value="152248212"/>
        </lane>
    </edge>
    <edge id="152248212#1" from="257750497" to="cluster_25414150_315280752" priority="1" type="highway.service" spreadType="center" shape="127.67,59.33 121.74,58.22">
        <lane id="152248212#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="5.56" length="0.20" shape="120.70,58.03 120.51,57.99">
            <param key="origId" value="152248212"/>
        </lane>
        <param key="origTo" value="315280752"/>
    </edge>
    <edge id="152248214" from="1650748910" to="1650748914" priority="1" type="highway.service" spreadType="center" shape="132.51,19.10 136.19,19.16 145.39,19.43 148.14,20.46 149.51,22.01 150.35,24.50 150.42,28.06 149.49,54.96 148.27,57.19 146.48,58.74 144.15,59.48 131.51,59.56 129.14,59.58">
        <lane id="152248214_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="5.56" length="73.22" shape="132.51,19.10 136.19,19.16 145.39,19.43 148.14,20.46 149.51,22.01 150.35,24.50 150.42,28.06 149.49,54.96 148.27,57.19 146.48,58.74 144.15,59.48 131.51,59.56 129.28,59.58">
            <param key="origId" value="152248214"/>
        </lane>
    </edge>
    <edge id="16961928" from="1369465908" to="1369465901" priority="4" type="highway.unclassified" shape="101.77,198.01 102.59,191.69 103.39,184.71">
        <lane id="16961928_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="10.12" shape="100.18,197.80 101.00,191.50 101.43,187.77">
            <param key="origId" value="16961928"/>
        </lane>
    </edge>
    <edge id="245060395" from="733251962" to="60069305" priority="1" type="highway.service" shape="15.60,56.80 15.23,60.32 10.04,114.49 9.86,116.38 9.62,118.90 4.24,175.13">
        <lane id="245060395_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="8.33" length="113.12" shape="17.18,57.12 16.82,60.48 11.63,114.64 11.45,116.53 11.21,119.05 6.37,169.71">
            <param key="origId" value="245060395"/>
        </lane>
    </edge>
    <edge id="27558515" from="302561525" to="335033118" priority="1" type="highway.service" shape="81.48,182.60 82.02,176.96 82.29,174.30 85.29,145.78 89.50,105.68">
        <lane id="27558515_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="5.56" length="70.15" shape="80.58,175.28 80.70,174.14 83.70,145.61 87.91,105.51">
            <param key="origId" value="27558515"/>
        </lane>
    </edge>
    <edge id="27572905" from="302745651" to="6138118843" priority="1" type="highway.service" spreadType="center" shape="137.36,54.41 135.02,73.51 133.66,54.30">
        <lane id="27572905_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="5.56" length="38.50" shape="137.36,54.41 135.02,73.51 133.66,54.30">
            <param key="origId" value="27572905"/>
        </lane>
    </edge>
    <edge id="28684237#0" from="cluster_25414150_315280752" to="315280763" priority="11" type="highway.secondary" spreadType="center" shape="121.74,58.22 118.80,60.21 113.53,61.05 105.17,60.85">
        <lane id="28684237#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="14.95" shape="119.83,59.51 118.80,60.21 113.53,61.05 105.17,60.85">
            <param key="origId" value="28684237"/>
        </lane>
        <param key="origFrom" value="315280752"/>
    </edge>
    <edge id="28684237#1" from="315280763" to="1458153325" priority="11" type="highway.secondary" spreadType="center" shape="105.17,60.85 98.94,60.25 93.49,59.52">
        <lane id="28684237#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="7.78" shape="105.17,60.85 98.94,60.25 97.43,60.05">
            <param key="origId" value="28684237"/>
        </lane>
    </edge>
    <edge id="28920789" from="1458153325" to="337282876" priority="11" type="highway.secondary" spreadType="center">
        <lane id="28920789_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.20" shape="89.37,60.70 68.28,58.50">
            <param key="origId" value="28920789"/>
        </lane>
        <lane id="28920789_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.20" shape="89.70,57.52 68.61,55.31">
            <param key="origId" value="28920789"/>
        </lane>
    </edge>
    <edge id="30141049" from="1369465908" to="175873101" priority="4" type="highway.unclassified" shape="101.77,198.01 100.27,209.57 100.05,211.92 96.36,252.29">
        <lane id="30141049_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="54.49" shape="103.36,198.22 101.86,209.77 101.64,212.07 97.95,252.44">
            <param key="origId" value="30141049"/>
        </lane>
    </edge>
    <edge id="30259987#0" from="175882281" to="178596398" priority="11" type="highway.secondary" spreadType="center">
        <lane id="30259987#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.02" shape="6.24,41.46 24.14,43.54">
            <param key="origId" value="30259987"/>
        </lane>
        <lane id="30259987#0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="18.02" shape="5.86,44.64 23.77,46.72">
            <param key="origId" value="30259987"/>
        </lane>
    </edge>
    <edge id="30259987#1" from="178596398" to="337282872" priority="11" type="highway.secondary" spreadType="center">
        <lane id="30259987#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="45.21" shape="24.37,43.57 69.39,47.77">
            <param key="origId" value="30259987"/>
        </lane>
        <lane id="30259987#1_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="45.21" shape="24.08,46.76 69.09,50.95">
            <param key="origId" value="30259987"/>
        </lane>
    </edge>
    <edge id="30329870" from="60069305" to="334436993" priority="4" type="highway.unclassified" spreadType="center" shape="4.24,175.13 13.87,176.06 49.87,179.54">
        <lane id="30329870_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="31.45" shape="11.40,175.82 13.87,176.06 42.71,178.85">
            <param key="origId" value="30329870"/>
        </lane>
    </edge>
    <edge id="30329872" from="334436993" to="302561525" priority="4" type="highway.unclassified">
        <lane id="30329872_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="17.35" shape="57.20,178.64 74.46,180.31">
            <param key="origId" value="30329872"/>
        </lane>
    </edge>
    <edge id="30368636#0" from="257750496" to="335032894" priority="1" type="highway.service" shape="123.45,63.80 149.70,64.18 151.45,63.53 152.65,62.79 153.81,61.78 154.85,60.55 155.48,59.46 155.75,58.12 156.55,21.58 156.27,20.09 155.67,18.71 154.70,17.47 153.55,16.61 152.30,15.84 150.95,15.35 149.36,15.09 133.85,14.56 132.57,13.71 131.10,18.94 130.08,23.51 132.40,23.26 136.12,23.31">
        <lane id="30368636#0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="5.56" length="83.54" shape="130.65,62.30 149.42,62.58 150.74,62.09 151.70,61.50 152.67,60.65 153.54,59.63 153.96,58.89 154.15,57.94 154.95,21.71 154.73,20.56 154.28,19.54 153.57,18.62 152.65,17.93 151.60,17.29 150.54,16.90 149.20,16.69 135.98,16.23">
            <param key="origId" value="30368636"/>
        </lane>
    </edge>
    <edge id="30368636#1" from="335032894" to="257750497" priority="1" type="highway.service" shape="136.12,23.31 139.78,23.37 140.67,23.23 140.45,56.12 129.48,55.98 127.67,59.33">
        <lane id="30368636#1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="5.56" length="40.77" shape="139.65,21.77 142.28,21.36 142.04,57.74 140.32,57.72">
            <param key="origId" value="30368636"/>
        </lane>
    </edge>
    <edge id="30368636#2" from="257750497" to="257750496" priority="1" type="highway.service" shape="127.67,59.33 125.87,61.57 123.45,63.80">
        <lane id="30368636#2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="5.56" length="0.20" shape="127.46,62.28 127.31,62.42">
            <param key="origId" value="30368636"/>
        </lane>
    </edge>
    <edge id="30530172#0" from="337282876" to="cluster_257749148_315280758_733251933" priority="11" type="highway.secondary" spreadType="center" shape="68.30,56.89 31.70,52.61">
        <lane id="30530172#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="36.70" shape="67.97,58.46 31.51,54.20">
            <param key="origId" value="30530172"/>
        </lane>
        <lane id="30530172#0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="36.70" shape="68.34,55.28 31.89,51.02">
            <param key="origId" value="30530172"/>
        </lane>
        <param key="origTo" value="257749148"/>
    </edge>
    <edge id="30530172#3" from="cluster_257749148_315280758_733251933" to="317915077" priority="11" type="highway.secondary" spreadType="center" shape="16.15,51.24 7.60,50.94 0.00,51.60">
        <lane id="30530172#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="8.77" shape="8.69,52.58 7.64,52.54 0.14,53.19">
            <param key="origId" value="30530172"/>
        </lane>
        <lane id="30530172#3_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="8.77" shape="8.80,49.38 7.56,49.34 -0.14,50.01">
            <param key="origId" value="30530172"/>
        </lane>
        <param key="origFrom" value="733251933"/>
    </edge>
    <edge id="30530173#0" from="337282872" to="315280754" priority="11" type="highway.secondary" spreadType="center">
        <lane id="30530173#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="24.90" shape="69.39,47.77 94.18,50.08">
            <param key="origId" value="30530173"/>
        </lane>
        <lane id="30530173#0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="24.90" shape="69.09,50.95 93.88,53.27">
            <param key="origId" value="30530173"/>
        </lane>
    </edge>
    <edge id="30530173#1" from="315280754" to="cluster_25414150_315280752" priority="11" type="highway.secondary" spreadType="center" shape="94.17,51.69 99.64,52.30 107.40,52.77 111.83,51.86 114.23,50.35">
        <lane id="30530173#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.00" shape="94.49,50.12 99.78,50.71 107.29,51.16 111.22,50.35 112.91,49.29">
            <param key="origId" value="30530173"/>
        </lane>
        <lane id="30530173#1_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="20.00" shape="94.13,53.30 99.50,53.89 107.51,54.38 112.44,53.37 114.71,51.94">
            <param key="origId" value="30530173"/>
        </lane>
        <param key="origTo" value="25414150"/>
    </edge>
    <edge id="33971193" from="299270141" to="cluster_25414150_315280752" priority="11" type="highway.secondary" spreadType="center" shape="132.64,3.50 130.43,6.42 128.86,9.73 127.83,14.67 127.05,18.58 125.84,28.04 125.47,47.10 124.89,51.97 121.74,58.22">
        <lane id="33971193_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="50.71" shape="132.64,3.50 130.43,6.42 128.86,9.73 127.83,14.67 127.05,18.58 125.84,28.04 125.47,47.10 124.89,51.97 124.51,52.73">
            <param key="origId" value="33971193"/>
        </lane>
        <param key="origTo" value="315280752"/>
    </edge>
    <edge id="363115917" from="334436993" to="3673096873" priority="1" type="highway.service" shape="49.87,179.54 50.40,174.16 52.96,147.94">
        <lane id="363115917_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="5.56" length="24.54" shape="48.98,172.21 51.37,147.78">
            <param key="origId" value="363115917"/>
        </lane>
    </edge>
    <edge id="50343385" from="cluster_257749148_315280758_733251933" to="733251962" priority="1" type="highway.service" shape="16.15,51.24 15.60,56.80">
        <lane id="50343385_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="8.33" length="0.20" shape="17.12,57.69 17.10,57.89">
            <param key="origId" value="50343385"/>
        </lane>
        <param key="origFrom" value="733251933"/>
    </edge>
    <edge id="655097873" from="6138118843" to="335032894" priority="1" type="highway.service" spreadType="center" shape="133.66,54.30 134.27,26.90 136.12,23.31">
        <lane id="655097873_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="5.56" length="23.07" shape="133.66,54.30 134.17,31.23">
            <param key="origId" value="655097873"/>
        </lane>
    </edge>
    <edge id="655097874" from="335032894" to="302745651" priority="1" type="highway.service" spreadType="center" shape="136.12,23.31 137.83,26.89 137.36,54.41">
        <lane id="655097874_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft scooter drone" speed="5.56" length="24.27" shape="137.77,30.15 137.36,54.41">
            <param key="origId" value="655097874"/>
        </lane>
    </edge>
    <edge id="8046423#0" from="cluster_25414150_315280752" to="cluster_25414152_299270142" priority="11" type="highway.secondary" spreadType="center" shape="114.23,50.35 115.61,47.63 116.67,43.10 118.09,17.33 119.07,8.52 120.49,2.68">
        <lane id="8046423#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="48.81" shape="113.95,47.37 114.10,47.08 115.08,42.87 116.49,17.20 117.49,8.24 119.63,-0.57">
            <param key="origId" value="8046423"/>
        </lane>
        <lane id="8046423#0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="48.81" shape="116.80,48.82 117.12,48.18 118.26,43.33 119.69,17.46 120.65,8.80 122.74,0.19">
            <param key="origId" value="8046423"/>
        </lane>
        <param key="origFrom" value="25414150"/>
        <param key="origTo" value="25414152"/>
    </edge>

    <tlLogic id="178596398" type="static" programID="0" offset="0">
        <phase duration="82" state="GG"/>
        <phase duration="3"  state="yy"/>
        <phase duration="5"  state="rr"/>
    </tlLogic>
    <tlLogic id="315280754" type="static" programID="0" offset="0">
        <phase duration="82" state="GG"/>
        <phase duration="3"  state="yy"/>
        <phase duration="5"  state="rr"/>
    </tlLogic>
    <tlLogic id="315280763" type="static" programID="0" offset="0">
        <phase duration="82" state="G"/>
        <phase duration="3"  state="y"/>
        <phase duration="5"  state="r"/>
    </tlLogic>
    <tlLogic id="cluster_257749148_315280758_733251933" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGr"/>
        <phase duration="3"  state="Gyyr"/>
        <phase duration="42" state="GrrG"/>
        <phase duration="3"  state="Grry"/>
    </tlLogic>

    <junction id="1369465901" type="priority" x="103.39" y="184.71" incLanes="-122595217_0 16961928_0" intLanes=":1369465901_0_0 :1369465901_1_0" shape="100.45,181.21 99.84,187.58 106.20,188.31 105.89,184.65 105.13,183.30 103.97,182.28 102.41,181.58">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1369465908" type="priority" x="101.77" y="198.01" incLanes="-16961928_0 -30141049_0" intLanes=":1369465908_0_0 :1369465908_1_0" shape="104.94,198.42 98.60,197.60 104.94,198.42">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1458153325" type="priority" x="93.49" y="59.52" incLanes="28684237#1_0" intLanes=":1458153325_0_0 :1458153325_0_1" shape="97.22,61.63 97.65,58.46 94.73,57.66 93.76,57.15 92.79,56.65 91.57,56.22 89.87,55.92 89.20,62.29 92.17,62.19 93.22,61.92 94.26,61.66 95.52,61.53">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1650748910" type="dead_end" x="132.51" y="19.10" incLanes="" intLanes="" shape="132.48,20.70 132.54,17.50"/>
    <junction id="1650748914" type="priority" x="129.14" y="59.58" incLanes="152248214_0" intLanes=":1650748914_0_0" shape="129.30,61.18 129.27,57.98 128.73,61.13 128.94,61.17 129.01,61.17 129.09,61.18">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="175873101" type="priority" x="96.36" y="252.29" incLanes="30141049_0" intLanes=":175873101_0_0" shape="96.36,252.29 99.55,252.58 96.36,252.29">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="175882281" type="dead_end" x="6.05" y="43.05" incLanes="" intLanes="" shape="5.68,46.23 6.42,39.87"/>
    <junction id="178596398" type="traffic_light" x="24.09" y="45.15" incLanes="30259987#0_0 30259987#0_1" intLanes=":178596398_0_0 :178596398_0_1" shape="23.93,48.35 24.52,41.98 24.32,41.96 23.58,48.31">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="257750496" type="priority" x="123.45" y="63.80" incLanes="-30368636#0_0 30368636#2_0" intLanes=":257750496_0_0 :257750496_1_0" shape="130.58,67.10 130.67,60.70 126.28,55.95">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="257750497" type="right_before_left" x="127.67" y="59.33" incLanes="152248212#0_0 30368636#1_0 -30368636#2_0" intLanes=":257750497_0_0 :257750497_1_0 :257750497_2_0 :257750497_3_0 :257750497_4_0 :257750497_5_0 :257750497_6_0" shape="140.30,63.10 140.83,59.95 140.89,59.33 137.30,49.18 116.06,55.53 115.47,58.67 123.73,63.55 124.02,63.88">
        <request index="0" response="1100000" foes="1101000" cont="0"/>
        <request index="1" response="1100000" foes="1111000" cont="0"/>
        <request index="2" response="1000000" foes="1011000" cont="0"/>
        <request index="3" response="1100111" foes="1100111" cont="0"/>
        <request index="4" response="1100110" foes="1100110" cont="0"/>
        <request index="5" response="0000000" foes="0011011" cont="0"/>
        <request index="6" response="0000000" foes="0011111" cont="0"/>
    </junction>
    <junction id="299270141" type="dead_end" x="132.64" y="3.50" incLanes="" intLanes="" shape="131.36,2.53 133.92,4.47"/>
    <junction id="302561525" type="priority" x="81.48" y="182.60" incLanes="122595217_0 -27558515_0 30329872_0" intLanes=":302561525_0_0 :302561525_6_0 :302561525_2_0 :302561525_3_0 :302561525_4_0 :302561525_5_0" shape="88.34,186.48 88.95,180.11 86.78,179.45 86.06,178.82 85.58,177.99 85.35,176.96 85.36,175.74 78.99,175.13 78.32,177.29 77.70,178.01 76.87,178.49 75.84,178.73 74.62,178.72 74.00,185.09">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="302745651" type="priority" x="137.36" y="54.41" incLanes="655097874_0" intLanes=":302745651_0_0" shape="138.96,54.35 135.76,54.30 138.94,54.69 138.96,54.52">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="315280754" type="traffic_light" x="94.17" y="51.69" incLanes="30530173#0_0 30530173#0_1" intLanes=":315280754_0_0 :315280754_0_1" shape="93.96,54.89 94.67,48.53 94.33,48.49 93.73,54.86">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="315280763" type="traffic_light" x="105.17" y="60.85" incLanes="28684237#0_0" intLanes=":315280763_0_0" shape="105.19,62.45 105.27,59.25 104.96,62.44">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="317915077" type="dead_end" x="0.00" y="51.60" incLanes="30530172#3_0 30530172#3_1" intLanes="" shape="0.28,54.79 -0.28,48.41"/>
    <junction id="334436993" type="priority" x="49.87" y="179.54" incLanes="-30329872_0 -363115917_0 30329870_0" intLanes=":334436993_4_0 :334436993_1_0 :334436993_2_0 :334436993_3_0" shape="56.73,183.42 57.35,177.05 55.18,176.39 54.46,175.76 53.99,174.94 53.75,173.91 53.76,172.68 47.39,172.06 46.64,175.12 45.99,176.15 45.13,176.85 44.09,177.22 42.86,177.25 42.55,180.44 45.61,180.85 47.83,181.37 51.45,182.49 53.68,183.00">
        <request index="0" response="1100" foes="1100" cont="1"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="335032894" type="right_before_left" x="136.12" y="23.31" incLanes="-30368636#1_0 30368636#0_0 655097873_0" intLanes=":335032894_0_0 :335032894_1_0 :335032894_2_0 :335032894_3_0 :335032894_4_0 :335032894_5_0 :335032894_6_0" shape="136.16,30.87 139.39,29.42 137.43,29.21 140.16,20.07 136.73,20.31 135.61,20.10 134.89,19.69 134.56,19.05 134.63,18.21 128.72,26.88 130.91,27.08 131.67,27.56 132.20,28.28 132.51,29.25 132.59,30.46 135.76,32.01 135.87,31.27 135.97,30.94 136.07,30.72 136.14,30.68">
        <request index="0" response="0000000" foes="1001000" cont="0"/>
        <request index="1" response="0110000" foes="0111000" cont="0"/>
        <request index="2" response="0000000" foes="0100000" cont="0"/>
        <request index="3" response="0000011" foes="1100011" cont="0"/>
        <request index="4" response="0000000" foes="0000010" cont="0"/>
        <request index="5" response="0001100" foes="0001110" cont="0"/>
        <request index="6" response="0001001" foes="0001001" cont="0"/>
    </junction>
    <junction id="335033118" type="priority" x="89.50" y="105.68" incLanes="27558515_0" intLanes=":335033118_0_0" shape="89.50,105.68 86.32,105.35 89.50,105.68">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="337282872" type="priority" x="69.24" y="49.36" incLanes="30259987#1_0 30259987#1_1" intLanes=":337282872_0_0 :337282872_0_1" shape="68.94,52.55 69.54,46.17 68.94,52.55">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="337282876" type="priority" x="68.30" y="56.89" incLanes="28920789_0 28920789_1" intLanes=":337282876_0_0 :337282876_0_1" shape="68.11,60.09 68.78,53.72 68.53,53.69 67.78,60.05">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="3673096873" type="priority" x="52.96" y="147.94" incLanes="363115917_0" intLanes=":3673096873_0_0" shape="52.96,147.94 49.78,147.63 52.96,147.94">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="60069305" type="priority" x="4.24" y="175.13" incLanes="245060395_0" intLanes=":60069305_0_0" shape="11.25,177.41 11.56,174.23 9.39,173.57 8.67,172.95 8.19,172.12 7.95,171.09 7.96,169.87 1.59,169.26 1.67,171.47 2.36,173.34 3.66,174.88 5.58,176.06 8.11,176.91">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="6138118843" type="priority" x="133.66" y="54.30" incLanes="27572905_0" intLanes=":6138118843_0_0" shape="132.07,54.49 135.26,54.26 132.06,54.19 132.06,54.34">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="733251962" type="priority" x="15.60" y="56.80" incLanes="50343385_0 -245060395_0" intLanes=":733251962_0_0 :733251962_1_0" shape="18.80,56.97 12.43,56.34 12.40,56.61 18.77,57.28">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="cluster_25414150_315280752" type="priority" x="117.98" y="54.29" incLanes="152248212#1_0 33971193_0 30530173#1_0 30530173#1_1" intLanes=":cluster_25414150_315280752_0_0 :cluster_25414150_315280752_1_0 :cluster_25414150_315280752_2_0 :cluster_25414150_315280752_3_0 :cluster_25414150_315280752_3_1" shape="125.15,60.49 125.74,57.34 125.05,56.77 124.98,56.22 125.11,55.48 125.43,54.56 125.93,53.45 112.52,46.65 112.02,47.96 120.73,60.84 122.21,60.10 122.81,60.04 123.45,60.12 124.20,60.28">
        <request index="0" response="00100" foes="00100" cont="0"/>
        <request index="1" response="11100" foes="11100" cont="0"/>
        <request index="2" response="00000" foes="00011" cont="0"/>
        <request index="3" response="00000" foes="00010" cont="0"/>
        <request index="4" response="00000" foes="00010" cont="0"/>
        <param key="origEdgeIds" value="152248212#2"/>
        <param key="origId" value="25414150 315280752"/>
    </junction>
    <junction id="cluster_25414152_299270142" type="dead_end" x="121.97" y="0.00" incLanes="8046423#0_0 8046423#0_1" intLanes="" shape="118.08,-0.95 124.30,0.57">
        <param key="origEdgeIds" value="8046423#1"/>
        <param key="origId" value="25414152 299270142"/>
    </junction>
    <junction id="cluster_257749148_315280758_733251933" type="traffic_light" x="23.77" y="51.87" incLanes="30530172#0_0 30530172#0_1 -50343385_0" intLanes=":cluster_257749148_315280758_733251933_0_0 :cluster_257749148_315280758_733251933_1_0 :cluster_257749148_315280758_733251933_1_1 :cluster_257749148_315280758_733251933_3_0" shape="31.33,55.79 32.07,49.43 8.86,47.78 8.63,54.18 12.24,58.30 18.61,58.93">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="1000" cont="0"/>
        <request index="3" response="0110" foes="0110" cont="0"/>
        <param key="origEdgeIds" value="30530172#1 30530172#2"/>
        <param key="origId" value="257749148 315280758 733251933"/>
    </junction>

    <junction id=":302561525_6_0" type="internal" x="84.55" y="183.86" incLanes=":302561525_1_0 30329872_0" intLanes=":302561525_3_0 :302561525_4_0 :302561525_5_0"/>
    <junction id=":334436993_4_0" type="internal" x="53.57" y="181.02" incLanes=":334436993_0_0 30329870_0" intLanes=":334436993_2_0 :334436993_3_0"/>

    <connection from="-122595217" to="-16961928" fromLane="0" toLane="0" via=":1369465901_0_0" dir="l" state="M"/>
    <connection from="-16961928" to="30141049" fromLane="0" toLane="0" via=":1369465908_0_0" dir="s" state="M"/>
    <connection from="-245060395" to="-50343385" fromLane="0" toLane="0" via=":733251962_1_0" dir="s" state="M"/>
    <connection from="-27558515" to="-122595217" fromLane="0" toLane="0" via=":302561525_2_0" dir="r" state="m"/>
    <connection from="-27558515" to="-30329872" fromLane="0" toLane="0" via=":302561525_3_0" dir="l" state="m"/>
    <connection from="-30141049" to="16961928" fromLane="0" toLane="0" via=":1369465908_1_0" dir="s" state="M"/>
    <connection from="-30329872" to="363115917" fromLane="0" toLane="0" via=":334436993_0_0" dir="l" state="m"/>
    <connection from="-30368636#0" to="-30368636#2" fromLane="0" toLane="0" via=":257750496_0_0" dir="l" state="M"/>
    <connection from="-30368636#1" to="655097874" fromLane="0" toLane="0" via=":335032894_0_0" dir="r" state="M"/>
    <connection from="-30368636#1" to="-30368636#0" fromLane="0" toLane="0" via=":335032894_1_0" dir="s" state="="/>
    <connection from="-30368636#2" to="152248212#1" fromLane="0" toLane="0" via=":257750497_5_0" dir="r" state="M"/>
    <connection from="-30368636#2" to="-30368636#1" fromLane="0" toLane="0" via=":257750497_6_0" dir="s" state="M"/>
    <connection from="-363115917" to="30329872" fromLane="0" toLane="0" via=":334436993_1_0" dir="r" state="m"/>
    <connection from="-50343385" to="30530172#3" fromLane="0" toLane="0" via=":cluster_257749148_315280758_733251933_3_0" tl="cluster_257749148_315280758_733251933" linkIndex="3" dir="r" state="o"/>
    <connection from="122595217" to="-30329872" fromLane="0" toLane="0" via=":302561525_0_0" dir="s" state="M"/>
    <connection from="122595217" to="27558515" fromLane="0" toLane="0" via=":302561525_1_0" dir="l" state="m"/>
    <connection from="152248212#0" to="30368636#2" fromLane="0" toLane="0" via=":257750497_0_0" dir="r" state="="/>
    <connection from="152248212#0" to="152248212#1" fromLane="0" toLane="0" via=":257750497_1_0" dir="s" state="="/>
    <connection from="152248212#0" to="-30368636#1" fromLane="0" toLane="0" via=":257750497_2_0" dir="l" state="="/>
    <connection from="152248212#1" to="28684237#0" fromLane="0" toLane="0" via=":cluster_25414150_315280752_0_0" dir="r" state="m"/>
    <connection from="152248212#1" to="8046423#0" fromLane="0" toLane="1" via=":cluster_25414150_315280752_1_0" dir="l" state="m"/>
    <connection from="152248214" to="152248212#0" fromLane="0" toLane="0" via=":1650748914_0_0" dir="s" state="M"/>
    <connection from="16961928" to="122595217" fromLane="0" toLane="0" via=":1369465901_1_0" dir="r" state="M"/>
    <connection from="245060395" to="30329870" fromLane="0" toLane="0" via=":60069305_0_0" dir="r" state="M"/>
    <connection from="27558515" to="-27558515" fromLane="0" toLane="0" via=":335033118_0_0" dir="t" state="M"/>
    <connection from="27572905" to="655097873" fromLane="0" toLane="0" via=":6138118843_0_0" dir="s" state="M"/>
    <connection from="28684237#0" to="28684237#1" fromLane="0" toLane="0" via=":315280763_0_0" tl="315280763" linkIndex="0" dir="s" state="O"/>
    <connection from="28684237#1" to="28920789" fromLane="0" toLane="0" via=":1458153325_0_0" dir="s" state="M"/>
    <connection from="28684237#1" to="28920789" fromLane="0" toLane="1" via=":1458153325_0_1" dir="s" state="M"/>
    <connection from="28920789" to="30530172#0" fromLane="0" toLane="0" via=":337282876_0_0" dir="s" state="M"/>
    <connection from="28920789" to="30530172#0" fromLane="1" toLane="1" via=":337282876_0_1" dir="s" state="M"/>
    <connection from="30141049" to="-30141049" fromLane="0" toLane="0" via=":175873101_0_0" dir="t" state="M"/>
    <connection from="30259987#0" to="30259987#1" fromLane="0" toLane="0" via=":178596398_0_0" tl="178596398" linkIndex="0" dir="s" state="O"/>
    <connection from="30259987#0" to="30259987#1" fromLane="1" toLane="1" via=":178596398_0_1" tl="178596398" linkIndex="1" dir="s" state="O"/>
    <connection from="30259987#1" to="30530173#0" fromLane="0" toLane="0" via=":337282872_0_0" dir="s" state="M"/>
    <connection from="30259987#1" to="30530173#0" fromLane="1" toLane="1" via=":337282872_0_1" dir="s" state="M"/>
    <connection from="30329870" to="363115917" fromLane="0" toLane="0" via=":334436993_2_0" dir="r" state="M"/>
    <connection from="30329870" to="30329872" fromLane="0" toLane="0" via=":334436993_3_0" dir="s" state="M"/>
    <connection from="30329872" to="27558515" fromLane="0" toLane="0" via=":302561525_4_0" dir="r" state="M"/>
    <connection from="30329872" to="-122595217" fromLane="0" toLane="0" via=":302561525_5_0" dir="s" state="M"/>
    <connection from="30368636#0" to="30368636#1" fromLane="0" toLane="0" via=":335032894_2_0" dir="s" state="M"/>
    <connection from="30368636#0" to="655097874" fromLane="0" toLane="0" via=":335032894_3_0" dir="l" state="="/>
    <connection from="30368636#1" to="30368636#2" fromLane="0" toLane="0" via=":257750497_3_0" dir="s" state="="/>
    <connection from="30368636#1" to="152248212#1" fromLane="0" toLane="0" via=":257750497_4_0" dir="l" state="="/>
    <connection from="30368636#2" to="30368636#0" fromLane="0" toLane="0" via=":257750496_1_0" dir="r" state="M"/>
    <connection from="30530172#0" to="50343385" fromLane="0" toLane="0" via=":cluster_257749148_315280758_733251933_0_0" tl="cluster_257749148_315280758_733251933" linkIndex="0" dir="r" state="O"/>
    <connection from="30530172#0" to="30530172#3" fromLane="0" toLane="0" via=":cluster_257749148_315280758_733251933_1_0" tl="cluster_257749148_315280758_733251933" linkIndex="1" dir="s" state="O"/>
    <connection from="30530172#0" to="30530172#3" fromLane="1" toLane="1" via=":cluster_257749148_315280758_733251933_1_1" tl="cluster_257749148_315280758_733251933" linkIndex="2" dir="s" state="O"/>
    <connection from="30530173#0" to="30530173#1" fromLane="0" toLane="0" via=":315280754_0_0" tl="315280754" linkIndex="0" dir="s" state="O"/>
    <connection from="30530173#0" to="30530173#1" fromLane="1" toLane="1" via=":315280754_0_1" tl="315280754" linkIndex="1" dir="s" state="O"/>
    <connection from="30530173#1" to="8046423#0" fromLane="0" toLane="0" via=":cluster_25414150_315280752_3_0" dir="s" state="M"/>
    <connection from="30530173#1" to="8046423#0" fromLane="1" toLane="1" via=":cluster_25414150_315280752_3_1" dir="s" state="M"/>
    <connection from="33971193" to="28684237#0" fromLane="0" toLane="0" via=":cluster_25414150_315280752_2_0" dir="s" state="M"/>
    <connection from="363115917" to="-363115917" fromLane="0" toLane="0" via=":3673096873_0_0" dir="t" state="M"/>
    <connection from="50343385" to="245060395" fromLane="0" toLane="0" via=":733251962_0_0" dir="s" state="M"/>
    <connection from="655097873" to="-30368636#0" fromLane="0" toLane="0" via=":335032894_4_0" dir="r" state="M"/>
    <connection from="655097873" to="30368636#1" fromLane="0" toLane="0" via=":335032894_5_0" dir="L" state="="/>
    <connection from="655097873" to="655097874" fromLane="0" toLane="0" via=":335032894_6_0" dir="l" state="="/>
    <connection from="655097874" to="27572905" fromLane="0" toLane="0" via=":302745651_0_0" dir="s" state="M"/>

    <connection from=":1369465901_0" to="-16961928" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1369465901_1" to="122595217" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1369465908_0" to="30141049" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1369465908_1" to="16961928" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1458153325_0" to="28920789" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1458153325_0" to="28920789" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1650748914_0" to="152248212#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":175873101_0" to="-30141049" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":178596398_0" to="30259987#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":178596398_0" to="30259987#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":257750496_0" to="-30368636#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":257750496_1" to="30368636#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":257750497_0" to="30368636#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":257750497_1" to="152248212#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":257750497_2" to="-30368636#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":257750497_3" to="30368636#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":257750497_4" to="152248212#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":257750497_5" to="152248212#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":257750497_6" to="-30368636#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":302561525_0" to="-30329872" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":302561525_1" to="27558515" fromLane="0" toLane="0" via=":302561525_6_0" dir="l" state="m"/>
    <connection from=":302561525_6" to="27558515" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":302561525_2" to="-122595217" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":302561525_3" to="-30329872" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":302561525_4" to="27558515" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":302561525_5" to="-122595217" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":302745651_0" to="27572905" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":315280754_0" to="30530173#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":315280754_0" to="30530173#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":315280763_0" to="28684237#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":334436993_0" to="363115917" fromLane="0" toLane="0" via=":334436993_4_0" dir="l" state="m"/>
    <connection from=":334436993_4" to="363115917" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":334436993_1" to="30329872" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":334436993_2" to="363115917" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":334436993_3" to="30329872" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":335032894_0" to="655097874" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":335032894_1" to="-30368636#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":335032894_2" to="30368636#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":335032894_3" to="655097874" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":335032894_4" to="-30368636#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":335032894_5" to="30368636#1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":335032894_6" to="655097874" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":335033118_0" to="-27558515" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":337282872_0" to="30530173#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":337282872_0" to="30530173#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":337282876_0" to="30530172#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":337282876_0" to="30530172#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":3673096873_0" to="-363115917" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":60069305_0" to="30329870" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6138118843_0" to="655097873" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":733251962_0" to="245060395" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":733251962_1" to="-50343385" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_25414150_315280752_0" to="28684237#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_25414150_315280752_1" to="8046423#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_25414150_315280752_2" to="28684237#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_25414150_315280752_3" to="8046423#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_25414150_315280752_3" to="8046423#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_257749148_315280758_733251933_0" to="50343385" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_257749148_315280758_733251933_1" to="30530172#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_257749148_315280758_733251933_1" to="30530172#3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_257749148_315280758_733251933_3" to="30530172#3" fromLane="0" toLane="0" dir="r" state="M"/>

</net>
