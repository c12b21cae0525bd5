<?xml version="1.0" encoding="UTF-8"?>
<!-- The corner-case sites of the paper's section IV-B (scenarios/cases/), one
     network with three separate sites:
     A  case 1: a straight two-way street, 300 m (anomalous trajectory)
     B  case 2: a priority T-junction; the main road runs east-west, the
        side street leaves it to the north (left-turn deadlock)
     C  case 3: a single carriageway with a 90 degree left corner of 15 m
        radius (corner cutting against an oncoming car turning wide) -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="a0" x="0.0"   y="0.0"    type="priority"/>
    <node id="a1" x="300.0" y="0.0"    type="priority"/>

    <node id="bw" x="0.0"   y="-300.0" type="priority"/>
    <node id="bj" x="80.0"  y="-300.0" type="priority"/>
    <node id="be" x="280.0" y="-300.0" type="priority"/>
    <node id="bn" x="80.0"  y="-100.0" type="priority"/>

    <node id="c0" x="0.0"   y="-600.0" type="priority"/>
    <node id="c1" x="115.0" y="-435.0" type="priority"/>
</nodes>
