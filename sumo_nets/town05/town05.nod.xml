<?xml version="1.0" encoding="UTF-8"?>
<!-- Town05 "Old Quay": an old town of narrow streets inside a main road.
     Side streets stop where they meet the main road (priority_stop); in the
     old town there are two all-way stops (ma, sq), a stop-controlled T (mb)
     and a stop-controlled crossroads (mc). No junction is signalised:
     pedestrians cross on unsignalised crossings. A car park (lot_a -> lot_b)
     opens off the south main road. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">

    <!-- corners of the outer main road -->
    <node id="nw" x="0.0" y="600.0" type="priority"/>
    <node id="ne" x="680.0" y="600.0" type="priority"/>
    <node id="se" x="680.0" y="0.0" type="priority"/>
    <node id="sw" x="0.0" y="0.0" type="priority"/>

    <!-- T-junctions on the main road: the side street stops -->
    <node id="nm" x="300.0" y="620.0" type="priority_stop"/>
    <node id="w1" x="0.0" y="400.0" type="priority_stop"/>
    <node id="w2" x="0.0" y="200.0" type="priority_stop"/>
    <node id="e1" x="680.0" y="420.0" type="priority_stop"/>
    <node id="e2" x="680.0" y="220.0" type="priority_stop"/>
    <node id="s1" x="300.0" y="0.0" type="priority_stop"/>
    <node id="s2" x="500.0" y="0.0" type="priority_stop"/>

    <!-- car park entrance (free) and exit (stop) on the south main road -->
    <node id="lot_a" x="360.0" y="0.0" type="priority"/>
    <node id="lot_b" x="450.0" y="0.0" type="priority_stop"/>

    <!-- corners of the car park aisle -->
    <node id="pk_w" x="360.0" y="48.0" type="priority"/>
    <node id="pk_e" x="450.0" y="48.0" type="priority"/>

    <!-- old town: two all-way stops, a stop-controlled T and a stop-controlled crossroads -->
    <node id="ma" x="280.0" y="420.0" type="allway_stop"/>
    <node id="sq" x="300.0" y="220.0" type="allway_stop"/>
    <node id="mb" x="450.0" y="400.0" type="priority_stop"/>
    <node id="mc" x="470.0" y="200.0" type="priority_stop"/>
</nodes>
