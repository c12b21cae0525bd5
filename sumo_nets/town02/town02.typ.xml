<?xml version="1.0" encoding="UTF-8"?>
<!-- Street types of Town02. Speeds in m/s (13.89 = 50 km/h). -->
<types xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/types_file.xsd">
    <type id="avenue"   priority="4" numLanes="2" speed="13.89" width="3.25"/>
    <type id="street"   priority="3" numLanes="1" speed="13.89" width="3.25"/>
    <type id="oneway"   priority="2" numLanes="1" speed="11.11" width="3.5" oneway="true" spreadType="center"/>
    <type id="oneway_minor" priority="1" numLanes="1" speed="11.11" width="3.5" oneway="true" spreadType="center"/>
</types>
