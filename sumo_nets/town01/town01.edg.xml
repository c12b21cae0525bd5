<?xml version="1.0" encoding="UTF-8"?>
<!-- Two-way streets, one lane each way, 50 km/h. Sidewalks and crossings are
     added by netconvert (see town01.netccfg); road types in town01.typ.xml. The outer corners are rounded
     (30 m radius) by edge shapes: the corner nodes sit on the arcs. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <!-- the west street is the main road through the stop-controlled T -->
    <edge id="nw_w" from="nw" to="w" type="main" shape="8.79,391.21 6.20,388.26 4.02,385.00 2.28,381.48 1.02,377.76 0.26,373.92 0.00,370.00 0.00,200.00"/>
    <edge id="w_nw" from="w" to="nw" type="main" shape="0.00,200.00 0.00,370.00 0.26,373.92 1.02,377.76 2.28,381.48 4.02,385.00 6.20,388.26 8.79,391.21"/>
    <edge id="w_sw" from="w" to="sw" type="main" shape="0.00,200.00 0.00,30.00 0.26,26.08 1.02,22.24 2.28,18.52 4.02,15.00 6.20,11.74 8.79,8.79"/>
    <edge id="sw_w" from="sw" to="w" type="main" shape="8.79,8.79 6.20,11.74 4.02,15.00 2.28,18.52 1.02,22.24 0.26,26.08 0.00,30.00 0.00,200.00"/>

    <edge id="nw_n" from="nw" to="n" type="street" shape="8.79,391.21 11.74,393.80 15.00,395.98 18.52,397.72 22.24,398.98 26.08,399.74 30.00,400.00 200.00,400.00"/>
    <edge id="n_nw" from="n" to="nw" type="street" shape="200.00,400.00 30.00,400.00 26.08,399.74 22.24,398.98 18.52,397.72 15.00,395.98 11.74,393.80 8.79,391.21"/>
    <edge id="n_ne" from="n" to="ne" type="street" shape="200.00,400.00 370.00,400.00 373.92,399.74 377.76,398.98 381.48,397.72 385.00,395.98 388.26,393.80 391.21,391.21"/>
    <edge id="ne_n" from="ne" to="n" type="street" shape="391.21,391.21 388.26,393.80 385.00,395.98 381.48,397.72 377.76,398.98 373.92,399.74 370.00,400.00 200.00,400.00"/>

    <edge id="ne_e" from="ne" to="e" type="main" shape="391.21,391.21 393.80,388.26 395.98,385.00 397.72,381.48 398.98,377.76 399.74,373.92 400.00,370.00 400.00,200.00"/>
    <edge id="e_ne" from="e" to="ne" type="main" shape="400.00,200.00 400.00,370.00 399.74,373.92 398.98,377.76 397.72,381.48 395.98,385.00 393.80,388.26 391.21,391.21"/>
    <edge id="e_se" from="e" to="se" type="main" shape="400.00,200.00 400.00,30.00 399.74,26.08 398.98,22.24 397.72,18.52 395.98,15.00 393.80,11.74 391.21,8.79"/>
    <edge id="se_e" from="se" to="e" type="main" shape="391.21,8.79 393.80,11.74 395.98,15.00 397.72,18.52 398.98,22.24 399.74,26.08 400.00,30.00 400.00,200.00"/>

    <edge id="sw_s" from="sw" to="s" type="street" shape="8.79,8.79 11.74,6.20 15.00,4.02 18.52,2.28 22.24,1.02 26.08,0.26 30.00,0.00 200.00,0.00"/>
    <edge id="s_sw" from="s" to="sw" type="street" shape="200.00,0.00 30.00,0.00 26.08,0.26 22.24,1.02 18.52,2.28 15.00,4.02 11.74,6.20 8.79,8.79"/>
    <edge id="s_se" from="s" to="se" type="street" shape="200.00,0.00 370.00,0.00 373.92,0.26 377.76,1.02 381.48,2.28 385.00,4.02 388.26,6.20 391.21,8.79"/>
    <edge id="se_s" from="se" to="s" type="street" shape="391.21,8.79 388.26,6.20 385.00,4.02 381.48,2.28 377.76,1.02 373.92,0.26 370.00,0.00 200.00,0.00"/>

    <edge id="w_c" from="w" to="c" type="street"/>
    <edge id="c_w" from="c" to="w" type="street"/>
    <edge id="c_e" from="c" to="e" type="street"/>
    <edge id="e_c" from="e" to="c" type="street"/>
    <edge id="n_c" from="n" to="c" type="street"/>
    <edge id="c_n" from="c" to="n" type="street"/>
    <edge id="c_s" from="c" to="s" type="street"/>
    <edge id="s_c" from="s" to="c" type="street"/>
</edges>
