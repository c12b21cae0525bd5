<?xml version="1.0" encoding="UTF-8"?>
<!-- Edges of Town06. An edge a_b runs from node a to node b. The arterial
     edges into a2 (a2w_a2, a2e_a2) carry a third, left-turn-only lane. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">

    <!-- arterial -->
    <edge id="a0_a1" from="a0" to="a1" type="arterial"/>
    <edge id="a1_a0" from="a1" to="a0" type="arterial"/>
    <edge id="a1_a2w" from="a1" to="a2w" type="arterial"/>
    <edge id="a2w_a1" from="a2w" to="a1" type="arterial"/>
    <edge id="a2w_a2" from="a2w" to="a2" type="arterial" numLanes="3"/>
    <edge id="a2_a2w" from="a2" to="a2w" type="arterial"/>
    <edge id="a2_a2e" from="a2" to="a2e" type="arterial"/>
    <edge id="a2e_a2" from="a2e" to="a2" type="arterial" numLanes="3"/>
    <edge id="a2e_a3" from="a2e" to="a3" type="arterial"/>
    <edge id="a3_a2e" from="a3" to="a2e" type="arterial"/>
    <edge id="a3_a4" from="a3" to="a4" type="arterial"/>
    <edge id="a4_a3" from="a4" to="a3" type="arterial"/>
    <edge id="a4_a5" from="a4" to="a5" type="arterial"/>
    <edge id="a5_a4" from="a5" to="a4" type="arterial"/>

    <!-- Y branch: leaves the arterial at 20 degrees, bends north to the collector -->
    <edge id="a4_n4" from="a4" to="n4" type="collector" shape="1150.00,300.00 1208.82,321.41 1212.46,322.87 1215.99,324.57 1219.41,326.49 1222.69,328.63 1225.83,330.98 1228.80,333.53 1231.61,336.27 1234.23,339.18 1236.65,342.27 1238.86,345.50 1240.87,348.87 1272.57,406.49 1274.28,409.85 1275.78,413.31 1277.06,416.86 1278.11,420.48 1278.94,424.17 1279.53,427.89 1279.88,431.65 1280.00,435.42 1280.00,650.00"/>
    <edge id="n4_a4" from="n4" to="a4" type="collector" shape="1280.00,650.00 1280.00,435.42 1279.88,431.65 1279.53,427.89 1278.94,424.17 1278.11,420.48 1277.06,416.86 1275.78,413.31 1274.28,409.85 1272.57,406.49 1240.87,348.87 1238.86,345.50 1236.65,342.27 1234.23,339.18 1231.61,336.27 1228.80,333.53 1225.83,330.98 1222.69,328.63 1219.41,326.49 1215.99,324.57 1212.46,322.87 1208.82,321.41 1150.00,300.00"/>

    <!-- collector road north -->
    <edge id="n0_n1" from="n0" to="n1" type="collector"/>
    <edge id="n1_n0" from="n1" to="n0" type="collector"/>
    <edge id="n1_cn" from="n1" to="cn" type="collector"/>
    <edge id="cn_n1" from="cn" to="n1" type="collector"/>
    <edge id="cn_n4" from="cn" to="n4" type="collector"/>
    <edge id="n4_cn" from="n4" to="cn" type="collector"/>
    <edge id="n4_n5" from="n4" to="n5" type="collector"/>
    <edge id="n5_n4" from="n5" to="n4" type="collector"/>

    <!-- local street south -->
    <edge id="s0_cs" from="s0" to="cs" type="collector"/>
    <edge id="cs_s0" from="cs" to="s0" type="collector"/>
    <edge id="cs_s3" from="cs" to="s3" type="collector"/>
    <edge id="s3_cs" from="s3" to="cs" type="collector"/>
    <edge id="s3_s5" from="s3" to="s5" type="collector"/>
    <edge id="s5_s3" from="s5" to="s3" type="collector"/>

    <!-- cross streets -->
    <edge id="a0_n0" from="a0" to="n0" type="collector"/>
    <edge id="n0_a0" from="n0" to="a0" type="collector"/>
    <edge id="a0_s0" from="a0" to="s0" type="collector"/>
    <edge id="s0_a0" from="s0" to="a0" type="collector"/>
    <edge id="a5_n5" from="a5" to="n5" type="collector"/>
    <edge id="n5_a5" from="n5" to="a5" type="collector"/>
    <edge id="a5_s5" from="a5" to="s5" type="collector"/>
    <edge id="s5_a5" from="s5" to="a5" type="collector"/>
    <edge id="a1_n1" from="a1" to="n1" type="side"/>
    <edge id="n1_a1" from="n1" to="a1" type="side"/>
    <edge id="a2_cn" from="a2" to="cn" type="collector"/>
    <edge id="cn_a2" from="cn" to="a2" type="collector"/>
    <edge id="a2_cs" from="a2" to="cs" type="collector"/>
    <edge id="cs_a2" from="cs" to="a2" type="collector"/>
    <edge id="a3_s3" from="a3" to="s3" type="side"/>
    <edge id="s3_a3" from="s3" to="a3" type="side"/>
</edges>
