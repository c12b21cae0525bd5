<?xml version="1.0" encoding="UTF-8"?>
<!-- Street types of Town05 (m/s). Old-town lanes are 2.8 m wide, 30 km/h.
     Every street allows bicycles; the car park aisle is 20 km/h. -->
<types xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/types_file.xsd">
    <type id="main"     priority="3" numLanes="1" speed="11.11" width="3.25"/>
    <type id="lane"     priority="2" numLanes="1" speed="8.33"  width="2.8"/>
    <type id="alley"    priority="1" numLanes="1" speed="8.33"  width="2.8"/>
    <type id="cycleway" priority="1" numLanes="1" speed="5.56"  width="1.6" allow="bicycle"/>
    <type id="aisle"    priority="1" numLanes="1" speed="5.56"  width="3.5" disallow="pedestrian" oneway="true"/>
</types>
