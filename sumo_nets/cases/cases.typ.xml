<?xml version="1.0" encoding="UTF-8"?>
<types xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/types_file.xsd">
    <type id="street" priority="2" numLanes="1" speed="13.89" width="3.5"/>
    <type id="main" priority="3" numLanes="1" speed="13.89" width="3.5"/>
</types>
