<?xml version="1.0" encoding="UTF-8"?>
<!-- Town03 "Curlew Hills": a suburb of curving single-carriageway roads.
     A four-arm roundabout (ra_*) sits in the middle; its arms wind out to an
     outer ring road with rounded corners. The south arm splits at a shallow
     Y (yj); a crescent links the west and north arms. All junctions are
     unsignalised right-of-way (priority) junctions. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <!-- roundabout, radius 20 m, centre (450, 410) -->
    <node id="ra_n" x="450.0" y="430.0" type="priority"/>
    <node id="ra_w" x="430.0" y="410.0" type="priority"/>
    <node id="ra_s" x="450.0" y="390.0" type="priority"/>
    <node id="ra_e" x="470.0" y="410.0" type="priority"/>

    <!-- T-junctions where the arms meet the crescent and the ring road -->
    <node id="nm" x="450.0" y="640.0" type="priority"/>
    <node id="wm" x="220.0" y="410.0" type="priority"/>
    <node id="nt" x="450.0" y="840.0" type="priority"/>
    <node id="wt" x="0.0" y="450.0" type="priority"/>
    <node id="et" x="900.0" y="410.0" type="priority"/>
    <node id="yse" x="620.0" y="0.0" type="priority"/>
    <node id="ysw" x="280.0" y="0.0" type="priority"/>

    <!-- Y-junction: the south arm forks into two roads at a shallow angle -->
    <node id="yj" x="450.0" y="220.0" type="priority"/>
</nodes>
