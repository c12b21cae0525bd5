<?xml version="1.0" encoding="UTF-8"?>
<!-- Town02 "Gridley": a dense downtown grid. 5 x 5 nodes, blocks 150 m (E-W)
     by 125 m (N-S). Columns a..e run west to east (x = 0..600), rows 0..4 run
     south to north (y = 0..500); a node is named column+row, e.g. c2.
     Main avenues: row 2 (y = 250, with a bicycle lane) and column c (x = 300).
     Every junction on an avenue is signalised; the two one-way crossings b3
     and d1 are unsignalised right-of-way junctions. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="a4" x="0.0" y="500.0" type="priority"/>
    <node id="b4" x="150.0" y="500.0" type="priority"/>
    <node id="c4" x="300.0" y="500.0" type="traffic_light"/>
    <node id="d4" x="450.0" y="500.0" type="priority"/>
    <node id="e4" x="600.0" y="500.0" type="priority"/>

    <node id="a3" x="0.0" y="375.0" type="priority"/>
    <node id="b3" x="150.0" y="375.0" type="priority"/>
    <node id="c3" x="300.0" y="375.0" type="traffic_light"/>
    <node id="d3" x="450.0" y="375.0" type="traffic_light"/>
    <node id="e3" x="600.0" y="375.0" type="priority"/>

    <node id="a2" x="0.0" y="250.0" type="traffic_light"/>
    <node id="b2" x="150.0" y="250.0" type="traffic_light"/>
    <node id="c2" x="300.0" y="250.0" type="traffic_light"/>
    <node id="d2" x="450.0" y="250.0" type="traffic_light"/>
    <node id="e2" x="600.0" y="250.0" type="traffic_light"/>

    <node id="a1" x="0.0" y="125.0" type="priority"/>
    <node id="b1" x="150.0" y="125.0" type="traffic_light"/>
    <node id="c1" x="300.0" y="125.0" type="traffic_light"/>
    <node id="d1" x="450.0" y="125.0" type="priority"/>
    <node id="e1" x="600.0" y="125.0" type="priority"/>

    <node id="a0" x="0.0" y="0.0" type="priority"/>
    <node id="b0" x="150.0" y="0.0" type="priority"/>
    <node id="c0" x="300.0" y="0.0" type="traffic_light"/>
    <node id="d0" x="450.0" y="0.0" type="priority"/>
    <node id="e0" x="600.0" y="0.0" type="priority"/>
</nodes>
