<?xml version="1.0" encoding="UTF-8"?>
<!-- Two-way streets, one lane each way, 50 km/h. Sidewalks and crossings are
     added by netconvert (see town01.netccfg); road types in town01.typ.xml. The outer corners are rounded
     by edge shapes so the ring reads as streets, not a box. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <!-- the west street is the main road through the stop-controlled T -->
    <edge id="nw_w" from="nw" to="w" type="main"/>
    <edge id="w_nw" from="w" to="nw" type="main"/>
    <edge id="w_sw" from="w" to="sw" type="main"/>
    <edge id="sw_w" from="sw" to="w" type="main"/>

    <edge id="nw_n" from="nw" to="n" type="street"/>
    <edge id="n_nw" from="n" to="nw" type="street"/>
    <edge id="n_ne" from="n" to="ne" type="street"/>
    <edge id="ne_n" from="ne" to="n" type="street"/>

    <edge id="ne_e" from="ne" to="e" type="main"/>
    <edge id="e_ne" from="e" to="ne" type="main"/>
    <edge id="e_se" from="e" to="se" type="main"/>
    <edge id="se_e" from="se" to="e" type="main"/>

    <edge id="sw_s" from="sw" to="s" type="street"/>
    <edge id="s_sw" from="s" to="sw" type="street"/>
    <edge id="s_se" from="s" to="se" type="street"/>
    <edge id="se_s" from="se" to="s" type="street"/>

    <edge id="w_c" from="w" to="c" type="street"/>
    <edge id="c_w" from="c" to="w" type="street"/>
    <edge id="c_e" from="c" to="e" type="street"/>
    <edge id="e_c" from="e" to="c" type="street"/>
    <edge id="n_c" from="n" to="c" type="street"/>
    <edge id="c_n" from="c" to="n" type="street"/>
    <edge id="c_s" from="c" to="s" type="street"/>
    <edge id="s_c" from="s" to="c" type="street"/>
</edges>
