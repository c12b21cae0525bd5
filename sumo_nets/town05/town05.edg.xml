<?xml version="1.0" encoding="UTF-8"?>
<!-- Edges of Town05. An edge a_b runs from node a to node b; two-way streets
     have both directions along the same (reversed) shape. The alley mc_mb is
     one-way for cars with a contra-flow cycle lane mb_mc beside it. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">

    <!-- main road around the old town -->
    <edge id="nw_nm" from="nw" to="nm" type="main" shape="0.00,600.00 148.02,614.80 150.00,614.97 151.99,615.07 300.00,620.00"/>
    <edge id="nm_nw" from="nm" to="nw" type="main" shape="300.00,620.00 151.99,615.07 150.00,614.97 148.02,614.80 0.00,600.00"/>
    <edge id="nm_ne" from="nm" to="ne" type="main" shape="300.00,620.00 498.26,615.04 500.00,614.97 501.74,614.86 680.00,600.00"/>
    <edge id="ne_nm" from="ne" to="nm" type="main" shape="680.00,600.00 501.74,614.86 500.00,614.97 498.26,615.04 300.00,620.00"/>
    <edge id="ne_e1" from="ne" to="e1" type="main"/>
    <edge id="e1_ne" from="e1" to="ne" type="main"/>
    <edge id="e1_e2" from="e1" to="e2" type="main"/>
    <edge id="e2_e1" from="e2" to="e1" type="main"/>
    <edge id="e2_se" from="e2" to="se" type="main"/>
    <edge id="se_e2" from="se" to="e2" type="main"/>
    <edge id="se_s2" from="se" to="s2" type="main"/>
    <edge id="s2_se" from="s2" to="se" type="main"/>
    <edge id="s2_lot_b" from="s2" to="lot_b" type="main"/>
    <edge id="lot_b_s2" from="lot_b" to="s2" type="main"/>
    <edge id="lot_b_lot_a" from="lot_b" to="lot_a" type="main"/>
    <edge id="lot_a_lot_b" from="lot_a" to="lot_b" type="main"/>
    <edge id="lot_a_s1" from="lot_a" to="s1" type="main"/>
    <edge id="s1_lot_a" from="s1" to="lot_a" type="main"/>
    <edge id="s1_sw" from="s1" to="sw" type="main"/>
    <edge id="sw_s1" from="sw" to="s1" type="main"/>
    <edge id="sw_w2" from="sw" to="w2" type="main"/>
    <edge id="w2_sw" from="w2" to="sw" type="main"/>
    <edge id="w2_w1" from="w2" to="w1" type="main"/>
    <edge id="w1_w2" from="w1" to="w2" type="main"/>
    <edge id="w1_nw" from="w1" to="nw" type="main"/>
    <edge id="nw_w1" from="nw" to="w1" type="main"/>

    <!-- old-town lanes -->
    <edge id="w1_ma" from="w1" to="ma" type="lane" shape="0.00,400.00 135.74,400.00 138.57,400.07 141.40,400.27 144.22,400.60 280.00,420.00"/>
    <edge id="ma_w1" from="ma" to="w1" type="lane" shape="280.00,420.00 144.22,400.60 141.40,400.27 138.57,400.07 135.74,400.00 0.00,400.00"/>
    <edge id="ma_mb" from="ma" to="mb" type="lane" shape="280.00,420.00 361.52,415.20 364.99,414.90 368.43,414.39 450.00,400.00"/>
    <edge id="mb_ma" from="mb" to="ma" type="lane" shape="450.00,400.00 368.43,414.39 364.99,414.90 361.52,415.20 280.00,420.00"/>
    <edge id="mb_e1" from="mb" to="e1" type="lane" shape="450.00,400.00 555.03,400.00 558.34,400.09 561.63,400.36 564.90,400.82 680.00,420.00"/>
    <edge id="e1_mb" from="e1" to="mb" type="lane" shape="680.00,420.00 564.90,400.82 561.63,400.36 558.34,400.09 555.03,400.00 450.00,400.00"/>
    <edge id="w2_sq" from="w2" to="sq" type="lane" shape="0.00,200.00 148.02,214.80 150.00,214.97 151.99,215.07 300.00,220.00"/>
    <edge id="sq_w2" from="sq" to="w2" type="lane" shape="300.00,220.00 151.99,215.07 150.00,214.97 148.02,214.80 0.00,200.00"/>
    <edge id="sq_mc" from="sq" to="mc" type="lane"/>
    <edge id="mc_sq" from="mc" to="sq" type="lane"/>
    <edge id="mc_e2" from="mc" to="e2" type="lane" shape="470.00,200.00 574.06,200.00 578.00,200.13 581.93,200.52 585.83,201.17 680.00,220.00"/>
    <edge id="e2_mc" from="e2" to="mc" type="lane" shape="680.00,220.00 585.83,201.17 581.93,200.52 578.00,200.13 574.06,200.00 470.00,200.00"/>
    <edge id="nm_ma" from="nm" to="ma" type="alley" shape="300.00,620.00 290.00,520.00 280.00,420.00"/>
    <edge id="ma_nm" from="ma" to="nm" type="alley" shape="280.00,420.00 290.00,520.00 300.00,620.00"/>
    <edge id="ma_sq" from="ma" to="sq" type="alley" shape="280.00,420.00 290.00,320.00 300.00,220.00"/>
    <edge id="sq_ma" from="sq" to="ma" type="alley" shape="300.00,220.00 290.00,320.00 280.00,420.00"/>
    <edge id="sq_s1" from="sq" to="s1" type="alley" shape="300.00,220.00 309.51,115.43 309.73,111.81 309.73,108.19 309.51,104.57 300.00,0.00"/>
    <edge id="s1_sq" from="s1" to="sq" type="alley" shape="300.00,0.00 309.51,104.57 309.73,108.19 309.73,111.81 309.51,115.43 300.00,220.00"/>
    <edge id="mc_s2" from="mc" to="s2" type="alley"/>
    <edge id="s2_mc" from="s2" to="mc" type="alley"/>

    <!-- one-way alley (northbound for cars) with a contra-flow cycle lane -->
    <edge id="mc_mb" from="mc" to="mb" type="alley"/>
    <edge id="mb_mc" from="mb" to="mc" type="cycleway"/>

    <!-- car park: a one-way aisle looping into the block north of the south
         main road; the parking bays lie along pk_w_pk_e (town05.add.xml) -->
    <edge id="lot_a_pk_w" from="lot_a" to="pk_w" type="aisle"/>
    <edge id="pk_w_pk_e" from="pk_w" to="pk_e" type="aisle"/>
    <edge id="pk_e_lot_b" from="pk_e" to="lot_b" type="aisle"/>
</edges>
