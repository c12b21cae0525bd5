<?xml version="1.0" encoding="UTF-8"?>
<!-- Road types of Town04 (m/s). -->
<types xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/types_file.xsd">
    <type id="motorway"       priority="10" numLanes="3" speed="30.56" width="3.5" oneway="true" disallow="pedestrian bicycle moped"/>
    <type id="motorway_curve" priority="10" numLanes="3" speed="27.78" width="3.5" oneway="true" disallow="pedestrian bicycle moped"/>
    <type id="ramp"           priority="6"  numLanes="1" speed="16.67" width="3.5" oneway="true" disallow="pedestrian bicycle moped"/>
    <type id="main"           priority="4"  numLanes="2" speed="13.89" width="3.25"/>
    <type id="street"         priority="3"  numLanes="1" speed="13.89" width="3.25"/>
</types>
