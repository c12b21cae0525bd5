<?xml version="1.0" encoding="UTF-8"?>
<!-- Road types of Town06 (m/s). -->
<types xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/types_file.xsd">
    <type id="arterial"  priority="4" numLanes="2" speed="13.89" width="3.25"/>
    <type id="collector" priority="3" numLanes="1" speed="13.89" width="3.25"/>
    <type id="side"      priority="2" numLanes="1" speed="11.11" width="3.0"/>
</types>
