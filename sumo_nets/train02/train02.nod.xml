<?xml version="1.0" encoding="UTF-8"?>
<!-- Train02 "Wendham" (training only): a 3 x 3 block grid of winding streets,
     blocks 220 m. Columns a..d run west to east, rows 1..4 south to north.
     No signals: side streets stop at the edge of the grid (priority_stop),
     inside there are two all-way stops (b2, c3) and two stop-controlled
     crossroads (c2, b3) where the east-west street has priority. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="a4" x="0.0" y="660.0" type="priority"/>
    <node id="b4" x="220.0" y="660.0" type="priority_stop"/>
    <node id="c4" x="440.0" y="660.0" type="priority_stop"/>
    <node id="d4" x="660.0" y="660.0" type="priority"/>

    <node id="a3" x="0.0" y="440.0" type="priority_stop"/>
    <node id="b3" x="220.0" y="440.0" type="priority_stop"/>
    <node id="c3" x="440.0" y="440.0" type="allway_stop"/>
    <node id="d3" x="660.0" y="440.0" type="priority_stop"/>

    <node id="a2" x="0.0" y="220.0" type="priority_stop"/>
    <node id="b2" x="220.0" y="220.0" type="allway_stop"/>
    <node id="c2" x="440.0" y="220.0" type="priority_stop"/>
    <node id="d2" x="660.0" y="220.0" type="priority_stop"/>

    <node id="a1" x="0.0" y="0.0" type="priority"/>
    <node id="b1" x="220.0" y="0.0" type="priority_stop"/>
    <node id="c1" x="440.0" y="0.0" type="priority_stop"/>
    <node id="d1" x="660.0" y="0.0" type="priority"/>
</nodes>
