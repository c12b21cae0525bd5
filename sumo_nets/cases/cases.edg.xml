<?xml version="1.0" encoding="UTF-8"?>
<!-- Two-way streets, one 3.5 m lane each way, 50 km/h (cases.typ.xml). -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <!-- A: case 1 -->
    <edge id="a_e" from="a0" to="a1" type="street"/>
    <edge id="a_w" from="a1" to="a0" type="street"/>

    <!-- B: case 2; the east-west road has priority over the side street -->
    <edge id="bw_bj" from="bw" to="bj" type="main"/>
    <edge id="bj_bw" from="bj" to="bw" type="main"/>
    <edge id="bj_be" from="bj" to="be" type="main"/>
    <edge id="be_bj" from="be" to="bj" type="main"/>
    <edge id="bj_bn" from="bj" to="bn" type="street"/>
    <edge id="bn_bj" from="bn" to="bj" type="street"/>

    <!-- C: case 3; the corner is part of the edge shape (no junction) -->
    <edge id="c_in" from="c0" to="c1" type="street" shape="0.00,-600.00 100.00,-600.00 101.96,-599.87 103.88,-599.49 105.74,-598.86 107.50,-597.99 109.13,-596.90 110.61,-595.61 111.90,-594.13 112.99,-592.50 113.86,-590.74 114.49,-588.88 114.87,-586.96 115.00,-585.00 115.00,-435.00"/>
    <edge id="c_out" from="c1" to="c0" type="street" shape="115.00,-435.00 115.00,-585.00 114.87,-586.96 114.49,-588.88 113.86,-590.74 112.99,-592.50 111.90,-594.13 110.61,-595.61 109.13,-596.90 107.50,-597.99 105.74,-598.86 103.88,-599.49 101.96,-599.87 100.00,-600.00 0.00,-600.00"/>
</edges>
