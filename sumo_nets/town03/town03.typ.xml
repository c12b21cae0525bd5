<?xml version="1.0" encoding="UTF-8"?>
<!-- Road types of Town03 (m/s). -->
<types xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/types_file.xsd">
    <type id="ring"       priority="3" numLanes="1" speed="13.89" width="3.25"/>
    <type id="arm"        priority="2" numLanes="1" speed="11.11" width="3.25"/>
    <type id="crescent"   priority="1" numLanes="1" speed="8.33"  width="3.0"/>
    <type id="roundabout" priority="4" numLanes="1" speed="8.33"  width="4.0" oneway="true" spreadType="center"/>
</types>
