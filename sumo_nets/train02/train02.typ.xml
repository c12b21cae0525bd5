<?xml version="1.0" encoding="UTF-8"?>
<!-- Street types of Train02 (m/s). -->
<types xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/types_file.xsd">
    <type id="main" priority="2" numLanes="1" speed="11.11" width="3.25"/>
    <type id="side" priority="1" numLanes="1" speed="11.11" width="3.0"/>
</types>
