<?xml version="1.0" encoding="UTF-8"?>
<!-- Road types of Train01 (m/s). -->
<types xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/types_file.xsd">
    <type id="radial"     priority="3" numLanes="2" speed="13.89" width="3.25"/>
    <type id="spoke"      priority="3" numLanes="1" speed="11.11" width="3.25"/>
    <type id="inner"      priority="2" numLanes="1" speed="11.11" width="3.25"/>
    <type id="ring"       priority="4" numLanes="1" speed="13.89" width="3.25"/>
    <type id="roundabout" priority="5" numLanes="1" speed="8.33"  width="4.0" oneway="true" spreadType="center"/>
</types>
