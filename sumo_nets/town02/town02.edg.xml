<?xml version="1.0" encoding="UTF-8"?>
<!-- Edges of Town02. An edge a_b runs from node a to node b.
     - perimeter streets: two-way, one lane each way
     - avenue row 2 (a2..e2): two lanes each way plus a bicycle-only lane
       (lane index 0 in this file; netconvert puts the guessed sidewalk
       outside it)
     - avenue column c (c0..c4): two lanes each way
     - one-way streets: row 1 eastbound, row 3 westbound, column b
       northbound, column d southbound -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">

    <!-- perimeter -->
    <edge id="a0_b0" from="a0" to="b0" type="street"/>
    <edge id="b0_a0" from="b0" to="a0" type="street"/>
    <edge id="b0_c0" from="b0" to="c0" type="street"/>
    <edge id="c0_b0" from="c0" to="b0" type="street"/>
    <edge id="c0_d0" from="c0" to="d0" type="street"/>
    <edge id="d0_c0" from="d0" to="c0" type="street"/>
    <edge id="d0_e0" from="d0" to="e0" type="street"/>
    <edge id="e0_d0" from="e0" to="d0" type="street"/>
    <edge id="a4_b4" from="a4" to="b4" type="street"/>
    <edge id="b4_a4" from="b4" to="a4" type="street"/>
    <edge id="b4_c4" from="b4" to="c4" type="street"/>
    <edge id="c4_b4" from="c4" to="b4" type="street"/>
    <edge id="c4_d4" from="c4" to="d4" type="street"/>
    <edge id="d4_c4" from="d4" to="c4" type="street"/>
    <edge id="d4_e4" from="d4" to="e4" type="street"/>
    <edge id="e4_d4" from="e4" to="d4" type="street"/>
    <edge id="a0_a1" from="a0" to="a1" type="street"/>
    <edge id="a1_a0" from="a1" to="a0" type="street"/>
    <edge id="a1_a2" from="a1" to="a2" type="street"/>
    <edge id="a2_a1" from="a2" to="a1" type="street"/>
    <edge id="a2_a3" from="a2" to="a3" type="street"/>
    <edge id="a3_a2" from="a3" to="a2" type="street"/>
    <edge id="a3_a4" from="a3" to="a4" type="street"/>
    <edge id="a4_a3" from="a4" to="a3" type="street"/>
    <edge id="e0_e1" from="e0" to="e1" type="street"/>
    <edge id="e1_e0" from="e1" to="e0" type="street"/>
    <edge id="e1_e2" from="e1" to="e2" type="street"/>
    <edge id="e2_e1" from="e2" to="e1" type="street"/>
    <edge id="e2_e3" from="e2" to="e3" type="street"/>
    <edge id="e3_e2" from="e3" to="e2" type="street"/>
    <edge id="e3_e4" from="e3" to="e4" type="street"/>
    <edge id="e4_e3" from="e4" to="e3" type="street"/>

    <!-- avenue row 2 with a bicycle lane on each side -->
    <edge id="a2_b2" from="a2" to="b2" type="avenue" numLanes="3">
        <lane index="0" allow="bicycle" width="1.8"/>
    </edge>
    <edge id="b2_c2" from="b2" to="c2" type="avenue" numLanes="3">
        <lane index="0" allow="bicycle" width="1.8"/>
    </edge>
    <edge id="c2_d2" from="c2" to="d2" type="avenue" numLanes="3">
        <lane index="0" allow="bicycle" width="1.8"/>
    </edge>
    <edge id="d2_e2" from="d2" to="e2" type="avenue" numLanes="3">
        <lane index="0" allow="bicycle" width="1.8"/>
    </edge>
    <edge id="e2_d2" from="e2" to="d2" type="avenue" numLanes="3">
        <lane index="0" allow="bicycle" width="1.8"/>
    </edge>
    <edge id="d2_c2" from="d2" to="c2" type="avenue" numLanes="3">
        <lane index="0" allow="bicycle" width="1.8"/>
    </edge>
    <edge id="c2_b2" from="c2" to="b2" type="avenue" numLanes="3">
        <lane index="0" allow="bicycle" width="1.8"/>
    </edge>
    <edge id="b2_a2" from="b2" to="a2" type="avenue" numLanes="3">
        <lane index="0" allow="bicycle" width="1.8"/>
    </edge>

    <!-- avenue column c -->
    <edge id="c0_c1" from="c0" to="c1" type="avenue"/>
    <edge id="c1_c0" from="c1" to="c0" type="avenue"/>
    <edge id="c1_c2" from="c1" to="c2" type="avenue"/>
    <edge id="c2_c1" from="c2" to="c1" type="avenue"/>
    <edge id="c2_c3" from="c2" to="c3" type="avenue"/>
    <edge id="c3_c2" from="c3" to="c2" type="avenue"/>
    <edge id="c3_c4" from="c3" to="c4" type="avenue"/>
    <edge id="c4_c3" from="c4" to="c3" type="avenue"/>

    <!-- one-way streets -->
    <edge id="a1_b1" from="a1" to="b1" type="oneway"/>
    <edge id="b1_c1" from="b1" to="c1" type="oneway"/>
    <edge id="c1_d1" from="c1" to="d1" type="oneway"/>
    <edge id="d1_e1" from="d1" to="e1" type="oneway"/>
    <edge id="e3_d3" from="e3" to="d3" type="oneway"/>
    <edge id="d3_c3" from="d3" to="c3" type="oneway"/>
    <edge id="c3_b3" from="c3" to="b3" type="oneway"/>
    <edge id="b3_a3" from="b3" to="a3" type="oneway"/>
    <edge id="b0_b1" from="b0" to="b1" type="oneway_minor"/>
    <edge id="b1_b2" from="b1" to="b2" type="oneway_minor"/>
    <edge id="b2_b3" from="b2" to="b3" type="oneway_minor"/>
    <edge id="b3_b4" from="b3" to="b4" type="oneway_minor"/>
    <edge id="d4_d3" from="d4" to="d3" type="oneway_minor"/>
    <edge id="d3_d2" from="d3" to="d2" type="oneway_minor"/>
    <edge id="d2_d1" from="d2" to="d1" type="oneway_minor"/>
    <edge id="d1_d0" from="d1" to="d0" type="oneway_minor"/>
</edges>
