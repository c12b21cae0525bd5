<?xml version="1.0" encoding="UTF-8"?>
<!-- Train01 "Starcross" (training only): a five-arm roundabout at the centre,
     five radial roads, an inner pentagon of signalised crossroads (m_*) and an
     outer circular ring road with right-of-way T-junctions (o_*). Directions:
     n, w, sw, se, e (counter-clockwise, 72 degrees apart). -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <!-- roundabout, radius 25 m -->
    <node id="rb_n" x="350.0" y="375.0" type="priority"/>
    <node id="rb_w" x="326.2" y="357.7" type="priority"/>
    <node id="rb_sw" x="335.3" y="329.8" type="priority"/>
    <node id="rb_se" x="364.7" y="329.8" type="priority"/>
    <node id="rb_e" x="373.8" y="357.7" type="priority"/>

    <!-- inner pentagon: signalised crossroads, 180 m from the centre -->
    <node id="m_n" x="350.0" y="530.0" type="traffic_light"/>
    <node id="m_w" x="178.8" y="405.6" type="traffic_light"/>
    <node id="m_sw" x="244.2" y="204.4" type="traffic_light"/>
    <node id="m_se" x="455.8" y="204.4" type="traffic_light"/>
    <node id="m_e" x="521.2" y="405.6" type="traffic_light"/>

    <!-- outer ring road: T-junctions, 350 m from the centre -->
    <node id="o_n" x="350.0" y="700.0" type="priority"/>
    <node id="o_w" x="17.1" y="458.2" type="priority"/>
    <node id="o_sw" x="144.3" y="66.8" type="priority"/>
    <node id="o_se" x="555.7" y="66.8" type="priority"/>
    <node id="o_e" x="682.9" y="458.2" type="priority"/>
</nodes>
