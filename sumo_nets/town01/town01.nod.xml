<?xml version="1.0" encoding="UTF-8"?>
<!-- Town01 "Millbrook": a small town of T-junctions around one signalised
     crossroads. 3 x 3 nodes, 200 m apart. Junction types are chosen so the
     town holds one of each control a driver meets in a small town. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="nw" x="8.79" y="391.21" type="priority"/>
    <node id="n"  x="200.0" y="400.0" type="allway_stop"/>
    <node id="ne" x="391.21" y="391.21" type="priority"/>
    <node id="w"  x="0.0"   y="200.0" type="priority_stop"/>
    <node id="c"  x="200.0" y="200.0" type="traffic_light"/>
    <node id="e"  x="400.0" y="200.0" type="priority"/>
    <node id="sw" x="8.79" y="8.79"   type="priority"/>
    <node id="s"  x="200.0" y="0.0"   type="traffic_light"/>
    <node id="se" x="391.21" y="8.79"   type="priority"/>
</nodes>
