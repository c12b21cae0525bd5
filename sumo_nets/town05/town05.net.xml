<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T04:51:00.145912+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="town05.nod.xml"/>
        <edge-files value="town05.edg.xml"/>
        <type-files value="town05.typ.xml"/>
    </input>

    <output>
        <output-file value="town05.net.xml"/>
    </output>

    <tls_building>
        <tls.default-type value="static"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
        <no-turnarounds.except-deadend value="true"/>
        <junctions.corner-detail value="5"/>
        <junctions.limit-turn-speed value="5.5"/>
    </junctions>

    <pedestrian>
        <sidewalks.guess value="true"/>
        <crossings.guess value="true"/>
    </pedestrian>

    <report>
        <verbose value="false"/>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,680.00,620.00" origBoundary="0.00,0.00,680.00,620.00" projParameter="!"/>

    <type id="aisle" priority="1" numLanes="1" speed="5.56" disallow="pedestrian" oneway="1" width="3.50"/>
    <type id="alley" priority="1" numLanes="1" speed="8.33" width="2.80"/>
    <type id="cycleway" priority="1" numLanes="1" speed="5.56" allow="bicycle" width="1.60"/>
    <type id="lane" priority="2" numLanes="1" speed="8.33" width="2.80"/>
    <type id="main" priority="3" numLanes="1" speed="11.11" width="3.25"/>

    <edge id=":e1_0" function="internal">
        <lane id=":e1_0_0" index="0" disallow="pedestrian" speed="7.17" length="5.67" width="2.80" shape="678.38,425.99 677.96,423.80 676.72,422.08 675.59,421.40"/>
    </edge>
    <edge id=":e1_1" function="internal">
        <lane id=":e1_1_0" index="0" disallow="pedestrian" speed="11.11" length="13.73" width="3.25" shape="678.38,425.99 678.38,412.26"/>
    </edge>
    <edge id=":e1_6" function="internal">
        <lane id=":e1_6_0" index="0" disallow="pedestrian" speed="7.17" length="4.09" width="2.80" shape="675.59,421.40 674.65,420.83 671.76,420.05"/>
    </edge>
    <edge id=":e1_2" function="internal">
        <lane id=":e1_2_0" index="0" disallow="pedestrian" speed="11.11" length="13.73" width="3.25" shape="681.62,412.26 681.62,425.99"/>
    </edge>
    <edge id=":e1_3" function="internal">
        <lane id=":e1_3_0" index="0" disallow="pedestrian" speed="7.76" length="4.07" width="2.80" shape="681.62,412.26 681.01,416.28"/>
    </edge>
    <edge id=":e1_7" function="internal">
        <lane id=":e1_7_0" index="0" disallow="pedestrian" speed="7.76" length="10.87" width="2.80" shape="681.01,416.28 679.16,418.92 676.07,420.18 671.76,420.05"/>
    </edge>
    <edge id=":e1_4" function="internal">
        <lane id=":e1_4_0" index="0" disallow="pedestrian" speed="6.25" length="9.45" width="3.25" shape="672.22,417.28 674.91,417.35 676.84,416.54 677.99,414.84 678.38,412.26"/>
    </edge>
    <edge id=":e1_5" function="internal">
        <lane id=":e1_5_0" index="0" disallow="pedestrian" speed="8.46" length="14.09" width="3.25" shape="672.22,417.28 676.33,418.42 679.27,420.24 681.04,422.77 681.62,425.99"/>
    </edge>
    <edge id=":e1_c0" function="crossing" crossingEdges="e1_ne ne_e1">
        <lane id=":e1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="683.25,423.99 676.75,423.99" outlineShape="683.25,425.99 676.75,425.99 676.60,424.84 676.17,423.84 675.44,423.00 674.43,422.32 673.61,421.99 683.25,421.99"/>
    </edge>
    <edge id=":e1_c1" function="crossing" crossingEdges="e1_e2 e2_e1">
        <lane id=":e1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="676.75,414.26 683.25,414.26" outlineShape="676.75,412.26 683.25,412.26 685.25,416.26 685.25,412.26 683.25,412.26 683.25,416.26 676.75,416.26 674.68,415.84 674.84,415.82 675.67,415.35 676.27,414.60 676.63,413.57"/>
    </edge>
    <edge id=":e1_c2" function="crossing" crossingEdges="e1_mb mb_e1">
        <lane id=":e1_c2_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="673.50,421.76 674.42,416.23" outlineShape="671.53,421.43 672.45,415.90 673.76,416.00 674.84,415.82 675.67,415.35 676.27,414.60 676.33,414.45 676.39,416.56 675.47,422.08 675.33,422.93 674.43,422.32 673.12,421.80"/>
    </edge>
    <edge id=":e1_w0" function="walkingarea">
        <lane id=":e1_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.08" width="4.00" shape="671.53,421.43 671.20,423.40 674.75,425.99 676.75,425.99 676.60,424.84 676.17,423.84 675.44,423.00 674.43,422.32 673.12,421.80"/>
    </edge>
    <edge id=":e1_w1" function="walkingarea">
        <lane id=":e1_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.58" width="4.00" shape="683.25,421.99 683.25,425.99 685.25,425.99 685.25,412.26 683.25,412.26 683.25,416.26"/>
    </edge>
    <edge id=":e1_w2" function="walkingarea">
        <lane id=":e1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="676.75,412.26 674.75,412.26 672.78,413.93 672.45,415.90 673.76,416.00 674.84,415.82 675.67,415.35 676.27,414.60 676.63,413.57"/>
    </edge>
    <edge id=":e2_0" function="internal">
        <lane id=":e2_0_0" index="0" disallow="pedestrian" speed="7.33" length="5.89" width="2.80" shape="678.38,225.85 677.95,223.69 676.67,221.95 675.37,221.14"/>
    </edge>
    <edge id=":e2_1" function="internal">
        <lane id=":e2_1_0" index="0" disallow="pedestrian" speed="11.11" length="13.79" width="3.25" shape="678.38,225.85 678.38,212.06"/>
    </edge>
    <edge id=":e2_6" function="internal">
        <lane id=":e2_6_0" index="0" disallow="pedestrian" speed="7.33" length="4.07" width="2.80" shape="675.37,221.14 674.55,220.63 671.57,219.74"/>
    </edge>
    <edge id=":e2_2" function="internal">
        <lane id=":e2_2_0" index="0" disallow="pedestrian" speed="11.11" length="13.79" width="3.25" shape="681.62,212.06 681.62,225.85"/>
    </edge>
    <edge id=":e2_3" function="internal">
        <lane id=":e2_3_0" index="0" disallow="pedestrian" speed="7.74" length="4.16" width="2.80" shape="681.62,212.06 681.00,216.17"/>
    </edge>
    <edge id=":e2_7" function="internal">
        <lane id=":e2_7_0" index="0" disallow="pedestrian" speed="7.74" length="11.02" width="2.80" shape="681.00,216.17 679.11,218.83 675.97,220.02 671.57,219.74"/>
    </edge>
    <edge id=":e2_4" function="internal">
        <lane id=":e2_4_0" index="0" disallow="pedestrian" speed="6.23" length="9.57" width="3.25" shape="672.12,217.00 674.86,217.16 676.81,216.39 677.98,214.69 678.38,212.06"/>
    </edge>
    <edge id=":e2_5" function="internal">
        <lane id=":e2_5_0" index="0" disallow="pedestrian" speed="8.60" length="14.18" width="3.25" shape="672.12,217.00 676.28,218.26 679.25,220.16 681.03,222.69 681.62,225.85"/>
    </edge>
    <edge id=":e2_c0" function="crossing" crossingEdges="e2_e1 e1_e2">
        <lane id=":e2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="683.25,223.85 676.75,223.85" outlineShape="683.25,225.85 676.75,225.85 676.60,224.70 676.14,223.70 675.39,222.84 674.33,222.13 673.66,221.85 683.25,221.85"/>
    </edge>
    <edge id=":e2_c1" function="crossing" crossingEdges="e2_se se_e2">
        <lane id=":e2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="676.75,214.06 683.25,214.06" outlineShape="676.75,212.06 683.25,212.06 685.25,216.06 685.25,212.06 683.25,212.06 683.25,216.06 676.75,216.06 674.69,215.63 674.82,215.61 675.66,215.17 676.27,214.42 676.63,213.39"/>
    </edge>
    <edge id=":e2_c2" function="crossing" crossingEdges="e2_mc mc_e2">
        <lane id=":e2_c2_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="673.26,221.51 674.36,216.02" outlineShape="671.30,221.12 672.40,215.62 673.73,215.77 674.82,215.61 675.66,215.17 676.27,214.42 676.31,214.31 676.32,216.41 675.22,221.90 675.07,222.63 674.33,222.13 672.96,221.55"/>
    </edge>
    <edge id=":e2_w0" function="walkingarea">
        <lane id=":e2_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.26" width="4.00" shape="671.30,221.12 670.91,223.08 674.75,225.85 676.75,225.85 676.60,224.70 676.14,223.70 675.39,222.84 674.33,222.13 672.96,221.55"/>
    </edge>
    <edge id=":e2_w1" function="walkingarea">
        <lane id=":e2_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.62" width="4.00" shape="683.25,221.85 683.25,225.85 685.25,225.85 685.25,212.06 683.25,212.06 683.25,216.06"/>
    </edge>
    <edge id=":e2_w2" function="walkingarea">
        <lane id=":e2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="676.75,212.06 674.75,212.06 672.79,213.66 672.40,215.62 673.73,215.77 674.82,215.61 675.66,215.17 676.27,214.42 676.63,213.39"/>
    </edge>
    <edge id=":lot_a_0" function="internal">
        <lane id=":lot_a_0_0" index="0" disallow="pedestrian" speed="6.04" length="3.49" width="3.50" shape="365.50,1.62 363.86,1.98 362.69,3.03 362.60,3.25"/>
    </edge>
    <edge id=":lot_a_1" function="internal">
        <lane id=":lot_a_1_0" index="0" disallow="pedestrian" speed="11.11" length="7.50" width="3.25" shape="365.50,1.62 358.00,1.62"/>
    </edge>
    <edge id=":lot_a_4" function="internal">
        <lane id=":lot_a_4_0" index="0" disallow="pedestrian" speed="6.04" length="4.13" width="3.50" shape="362.60,3.25 361.98,4.79 361.75,7.25"/>
    </edge>
    <edge id=":lot_a_2" function="internal">
        <lane id=":lot_a_2_0" index="0" disallow="pedestrian" speed="11.11" length="7.50" width="3.25" shape="358.00,-1.62 365.50,-1.62"/>
    </edge>
    <edge id=":lot_a_3" function="internal">
        <lane id=":lot_a_3_0" index="0" disallow="pedestrian" speed="6.98" length="1.73" width="3.50" shape="358.00,-1.62 359.64,-1.07"/>
    </edge>
    <edge id=":lot_a_5" function="internal">
        <lane id=":lot_a_5_0" index="0" disallow="pedestrian" speed="6.98" length="8.79" width="3.50" shape="359.64,-1.07 360.81,0.59 361.52,3.37 361.75,7.25"/>
    </edge>
    <edge id=":lot_a_c0" function="crossing" crossingEdges="lot_a_pk_w">
        <lane id=":lot_a_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="363.50,5.25 360.00,5.25" outlineShape="363.50,7.25 360.00,7.25 358.00,3.25 358.00,5.25 360.00,7.25 358.00,3.25 365.50,3.25 364.89,3.36 364.39,3.69 364.00,4.25 363.72,5.03 363.56,6.03"/>
    </edge>
    <edge id=":lot_a_c1" function="crossing" crossingEdges="lot_a_lot_b lot_b_lot_a">
        <lane id=":lot_a_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="363.50,-3.25 363.50,3.25" outlineShape="365.50,-3.25 365.50,3.25 364.89,3.36 364.39,3.69 364.00,4.25 363.72,5.03 363.63,5.60 361.50,3.25 361.50,-3.25"/>
    </edge>
    <edge id=":lot_a_c2" function="crossing" crossingEdges="lot_a_s1 s1_lot_a">
        <lane id=":lot_a_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="360.00,3.25 360.00,-3.25" outlineShape="358.00,3.25 358.00,-3.25 362.00,-3.25 365.50,-3.25 365.50,-5.25 358.00,-5.25 358.00,-3.25 362.00,-3.25 362.00,3.25 359.87,5.60 359.78,5.03 359.50,4.25 359.11,3.69 358.61,3.36"/>
    </edge>
    <edge id=":lot_a_w0" function="walkingarea">
        <lane id=":lot_a_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="363.50,7.25 365.50,5.25 365.50,3.25 364.89,3.36 364.39,3.69 364.00,4.25 363.72,5.03 363.56,6.03"/>
    </edge>
    <edge id=":lot_a_w1" function="walkingarea">
        <lane id=":lot_a_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.44" width="4.00" shape="361.50,-3.25 365.50,-3.25 365.50,-5.25 358.00,-5.25 358.00,-3.25 362.00,-3.25"/>
    </edge>
    <edge id=":lot_a_w2" function="walkingarea">
        <lane id=":lot_a_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="358.00,3.25 358.00,5.25 360.00,7.25 359.94,6.03 359.78,5.03 359.50,4.25 359.11,3.69 358.61,3.36"/>
    </edge>
    <edge id=":lot_b_0" function="internal">
        <lane id=":lot_b_0_0" index="0" disallow="pedestrian" speed="6.07" length="7.62" width="3.25" shape="448.25,7.25 448.02,4.79 447.31,3.03 446.14,1.98 444.50,1.62"/>
    </edge>
    <edge id=":lot_b_1" function="internal">
        <lane id=":lot_b_1_0" index="0" disallow="pedestrian" speed="7.00" length="10.52" width="3.25" shape="448.25,7.25 448.48,3.37 449.19,0.59 450.36,-1.07 452.00,-1.62"/>
    </edge>
    <edge id=":lot_b_2" function="internal">
        <lane id=":lot_b_2_0" index="0" disallow="pedestrian" speed="11.11" length="7.50" width="3.25" shape="452.00,1.62 444.50,1.62"/>
    </edge>
    <edge id=":lot_b_3" function="internal">
        <lane id=":lot_b_3_0" index="0" disallow="pedestrian" speed="11.11" length="7.50" width="3.25" shape="444.50,-1.62 452.00,-1.62"/>
    </edge>
    <edge id=":lot_b_c0" function="crossing" crossingEdges="pk_e_lot_b">
        <lane id=":lot_b_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="450.00,5.25 446.50,5.25" outlineShape="450.00,7.25 446.50,7.25 444.50,3.25 444.50,5.25 446.50,7.25 444.50,3.25 452.00,3.25 451.39,3.36 450.89,3.69 450.50,4.25 450.22,5.03 450.06,6.03"/>
    </edge>
    <edge id=":lot_b_c1" function="crossing" crossingEdges="lot_b_s2 s2_lot_b">
        <lane id=":lot_b_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="450.00,-3.25 450.00,3.25" outlineShape="452.00,-3.25 452.00,3.25 451.39,3.36 450.89,3.69 450.50,4.25 450.22,5.03 450.13,5.60 448.00,3.25 448.00,-3.25"/>
    </edge>
    <edge id=":lot_b_c2" function="crossing" crossingEdges="lot_b_lot_a lot_a_lot_b">
        <lane id=":lot_b_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="446.50,3.25 446.50,-3.25" outlineShape="444.50,3.25 444.50,-3.25 448.50,-3.25 452.00,-3.25 452.00,-5.25 444.50,-5.25 444.50,-3.25 448.50,-3.25 448.50,3.25 446.37,5.60 446.28,5.03 446.00,4.25 445.61,3.69 445.11,3.36"/>
    </edge>
    <edge id=":lot_b_w0" function="walkingarea">
        <lane id=":lot_b_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="450.00,7.25 452.00,5.25 452.00,3.25 451.39,3.36 450.89,3.69 450.50,4.25 450.22,5.03 450.06,6.03"/>
    </edge>
    <edge id=":lot_b_w1" function="walkingarea">
        <lane id=":lot_b_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.44" width="4.00" shape="448.00,-3.25 452.00,-3.25 452.00,-5.25 444.50,-5.25 444.50,-3.25 448.50,-3.25"/>
    </edge>
    <edge id=":lot_b_w2" function="walkingarea">
        <lane id=":lot_b_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="444.50,3.25 444.50,5.25 446.50,7.25 446.44,6.03 446.28,5.03 446.00,4.25 445.61,3.69 445.11,3.36"/>
    </edge>
    <edge id=":ma_0" function="internal">
        <lane id=":ma_0_0" index="0" disallow="pedestrian" speed="7.49" length="10.13" width="2.80" shape="279.30,427.10 278.68,424.48 277.40,422.49 275.46,421.13 272.87,420.39"/>
    </edge>
    <edge id=":ma_1" function="internal">
        <lane id=":ma_1_0" index="0" disallow="pedestrian" speed="8.33" length="14.88" width="2.80" shape="279.30,427.10 278.90,422.71 278.78,419.69 278.94,416.66 279.37,412.27"/>
    </edge>
    <edge id=":ma_2" function="internal">
        <lane id=":ma_2_0" index="0" disallow="pedestrian" speed="7.80" length="13.99" width="2.80" shape="279.30,427.10 279.50,423.39 280.94,420.66 283.62,418.91 287.53,418.15"/>
    </edge>
    <edge id=":ma_3" function="internal">
        <lane id=":ma_3_0" index="0" disallow="pedestrian" speed="6.47" length="9.34" width="2.80" shape="287.70,420.95 285.04,421.45 283.22,422.60 282.23,424.39 282.09,426.83"/>
    </edge>
    <edge id=":ma_4" function="internal">
        <lane id=":ma_4_0" index="0" disallow="pedestrian" speed="8.33" length="14.89" width="2.80" shape="287.70,420.95 283.29,421.19 280.26,421.23 277.24,420.99 272.87,420.39"/>
    </edge>
    <edge id=":ma_5" function="internal">
        <lane id=":ma_5_0" index="0" disallow="pedestrian" speed="7.57" length="14.28" width="2.80" shape="287.70,420.95 283.71,420.61 280.99,419.05 279.54,416.27 279.37,412.27"/>
    </edge>
    <edge id=":ma_6" function="internal">
        <lane id=":ma_6_0" index="0" disallow="pedestrian" speed="6.20" length="9.22" width="2.80" shape="282.15,412.55 282.26,415.13 283.20,416.93 284.96,417.94 287.53,418.15"/>
    </edge>
    <edge id=":ma_7" function="internal">
        <lane id=":ma_7_0" index="0" disallow="pedestrian" speed="8.33" length="14.32" width="2.80" shape="282.15,412.55 281.74,416.78 281.59,419.69 281.70,422.60 282.09,426.83"/>
    </edge>
    <edge id=":ma_8" function="internal">
        <lane id=":ma_8_0" index="0" disallow="pedestrian" speed="7.80" length="13.99" width="2.80" shape="282.15,412.55 281.23,416.43 279.38,419.03 276.59,420.35 272.87,420.39"/>
    </edge>
    <edge id=":ma_9" function="internal">
        <lane id=":ma_9_0" index="0" disallow="pedestrian" speed="6.47" length="9.34" width="2.80" shape="273.26,417.62 275.70,417.58 277.53,416.68 278.75,414.91 279.37,412.27"/>
    </edge>
    <edge id=":ma_10" function="internal">
        <lane id=":ma_10_0" index="0" disallow="pedestrian" speed="8.33" length="14.33" width="2.80" shape="273.26,417.62 277.47,418.19 280.37,418.42 283.29,418.39 287.53,418.15"/>
    </edge>
    <edge id=":ma_11" function="internal">
        <lane id=":ma_11_0" index="0" disallow="pedestrian" speed="8.33" length="13.89" width="2.80" shape="273.26,417.62 276.82,418.63 279.48,420.50 281.24,423.23 282.09,426.83"/>
    </edge>
    <edge id=":ma_c0" function="crossing" crossingEdges="ma_nm nm_ma">
        <lane id=":ma_c0_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="283.28,424.70 277.71,425.25" outlineShape="283.48,426.69 277.91,427.24 277.63,425.76 277.12,424.51 276.36,423.49 276.24,423.39 277.51,423.26 283.08,422.71 285.23,422.95 284.35,423.57 283.78,424.40 283.49,425.44"/>
    </edge>
    <edge id=":ma_c1" function="crossing" crossingEdges="ma_mb mb_ma">
        <lane id=":ma_c1_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="285.45,416.87 285.78,422.46" outlineShape="287.45,416.76 287.78,422.35 287.79,422.45 287.78,422.35 286.35,422.54 285.21,422.95 284.35,423.57 283.88,424.25 283.79,422.58 283.46,416.99 283.75,414.90 283.79,415.06 284.31,415.87 285.09,416.42 286.14,416.71"/>
    </edge>
    <edge id=":ma_c2" function="crossing" crossingEdges="ma_sq sq_ma">
        <lane id=":ma_c2_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="277.77,414.12 283.35,414.68" outlineShape="277.97,412.13 283.55,412.69 283.64,412.70 283.55,412.69 283.53,414.00 283.79,415.06 284.31,415.87 285.09,416.42 285.25,416.46 283.15,416.67 277.57,416.11 275.91,415.94 276.61,415.50 277.26,414.67 277.72,413.55"/>
    </edge>
    <edge id=":ma_c3" function="crossing" crossingEdges="ma_w1 w1_ma">
        <lane id=":ma_c3_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="274.65,422.06 275.44,416.52" outlineShape="272.67,421.78 273.46,416.24 273.47,416.14 273.46,416.24 274.71,416.28 275.76,416.04 276.61,415.50 277.26,414.67 277.42,416.80 276.63,422.35 276.45,423.60 276.36,423.49 275.37,422.69 274.14,422.12"/>
    </edge>
    <edge id=":ma_w0" function="walkingarea">
        <lane id=":ma_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.46" width="4.00" shape="272.67,421.78 272.38,423.76 275.92,427.44 277.91,427.24 277.63,425.76 277.12,424.51 276.36,423.49 275.37,422.69 274.14,422.12"/>
    </edge>
    <edge id=":ma_w1" function="walkingarea">
        <lane id=":ma_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.59" width="4.00" shape="283.48,426.69 285.47,426.49 287.90,424.34 287.78,422.35 286.35,422.54 285.21,422.95 284.35,423.57 283.78,424.40 283.49,425.44"/>
    </edge>
    <edge id=":ma_w2" function="walkingarea">
        <lane id=":ma_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="287.45,416.76 287.33,414.76 285.54,412.89 283.55,412.69 283.53,414.00 283.79,415.06 284.31,415.87 285.09,416.42 286.14,416.71"/>
    </edge>
    <edge id=":ma_w3" function="walkingarea">
        <lane id=":ma_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.59" width="4.00" shape="277.97,412.13 275.98,411.93 273.74,414.26 273.46,416.24 274.71,416.28 275.76,416.04 276.61,415.50 277.26,414.67 277.72,413.55"/>
    </edge>
    <edge id=":mb_0" function="internal">
        <lane id=":mb_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.48" width="2.80" shape="457.30,401.40 454.49,401.35 452.55,401.29 450.63,401.39 447.86,401.80"/>
    </edge>
    <edge id=":mb_1" function="internal">
        <lane id=":mb_1_0" index="0" allow="bicycle" speed="6.95" length="6.02" width="1.60" shape="457.30,400.80 453.77,400.29 451.70,398.97"/>
    </edge>
    <edge id=":mb_6" function="internal">
        <lane id=":mb_6_0" index="0" allow="bicycle" speed="6.95" length="6.81" width="1.60" shape="451.70,398.97 451.37,398.76 450.09,396.22 449.93,392.65"/>
    </edge>
    <edge id=":mb_2" function="internal">
        <lane id=":mb_2_0" index="0" disallow="pedestrian" speed="6.25" length="9.02" width="2.80" shape="452.12,392.87 452.23,395.38 453.13,397.17 454.82,398.24 457.30,398.60"/>
    </edge>
    <edge id=":mb_3" function="internal">
        <lane id=":mb_3_0" index="0" disallow="pedestrian" speed="7.71" length="10.46" width="2.80" shape="452.12,392.87 451.54,396.55 450.64,399.26 449.41,401.01 447.86,401.80"/>
    </edge>
    <edge id=":mb_4" function="internal">
        <lane id=":mb_4_0" index="0" allow="bicycle" speed="6.29" length="2.69" width="1.60" shape="447.27,398.45 448.23,397.95 448.99,396.81 449.07,396.59"/>
    </edge>
    <edge id=":mb_5" function="internal">
        <lane id=":mb_5_0" index="0" disallow="pedestrian" speed="8.33" length="9.97" width="2.80" shape="447.37,399.04 450.29,398.61 452.31,398.50 454.34,398.55 457.30,398.60"/>
    </edge>
    <edge id=":mb_7" function="internal">
        <lane id=":mb_7_0" index="0" allow="bicycle" speed="6.29" length="4.04" width="1.60" shape="449.07,396.59 449.56,395.05 449.93,392.65"/>
    </edge>
    <edge id=":mb_c0" function="crossing" crossingEdges="mb_e1 e1_mb">
        <lane id=":mb_c0_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="455.30,397.20 455.30,402.80" outlineShape="457.30,397.20 457.30,402.80 457.30,402.90 457.30,402.80 455.34,402.77 453.88,402.72 453.30,402.71 453.30,397.20 453.69,395.11 453.75,395.34 454.25,396.15 455.01,396.73 456.03,397.08"/>
    </edge>
    <edge id=":mb_c1" function="crossing" crossingEdges="mb_mc mc_mb">
        <lane id=":mb_c1_0" index="0" allow="pedestrian" speed="2.78" length="4.40" width="4.00" shape="448.94,394.56 453.31,395.00" outlineShape="449.13,392.57 453.51,393.01 453.61,393.02 453.51,393.01 453.50,394.29 453.75,395.34 454.25,396.15 455.01,396.73 455.23,396.81 453.11,396.99 448.74,396.55 448.27,396.51 448.39,396.26 448.70,395.28 448.95,394.05"/>
    </edge>
    <edge id=":mb_c2" function="crossing" crossingEdges="mb_ma ma_mb">
        <lane id=":mb_c2_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="450.07,402.83 449.10,397.32" outlineShape="448.10,403.18 447.13,397.66 447.11,397.56 447.13,397.66 447.61,397.45 448.03,396.98 448.39,396.26 448.70,395.28 448.83,394.62 451.07,396.97 452.04,402.48 452.08,402.71 451.48,402.72 450.04,402.87"/>
    </edge>
    <edge id=":mb_w0" function="walkingarea">
        <lane id=":mb_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.53" width="4.00" shape="448.10,403.18 448.45,405.15 457.30,404.80 457.30,402.80 455.34,402.77 453.88,402.72 452.68,402.69 451.48,402.72 450.04,402.87"/>
    </edge>
    <edge id=":mb_w1" function="walkingarea">
        <lane id=":mb_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="457.30,397.20 457.30,395.20 455.50,393.21 453.51,393.01 453.50,394.29 453.75,395.34 454.25,396.15 455.01,396.73 456.03,397.08"/>
    </edge>
    <edge id=":mb_w2" function="walkingarea">
        <lane id=":mb_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.63" width="4.00" shape="449.13,392.57 446.78,395.69 447.13,397.66 447.61,397.45 448.03,396.98 448.39,396.26 448.70,395.28 448.95,394.05"/>
    </edge>
    <edge id=":mc_0" function="internal">
        <lane id=":mc_0_0" index="0" disallow="pedestrian" speed="7.09" length="5.95" width="2.80" shape="477.57,201.40 474.78,201.77 472.69,202.89 472.24,203.51"/>
    </edge>
    <edge id=":mc_1" function="internal">
        <lane id=":mc_1_0" index="0" disallow="pedestrian" speed="8.33" length="13.07" width="2.80" shape="477.57,201.40 473.69,201.39 471.04,201.44 468.39,201.63 464.54,202.05"/>
    </edge>
    <edge id=":mc_2" function="internal">
        <lane id=":mc_2_0" index="0" disallow="pedestrian" speed="7.58" length="3.59" width="2.80" shape="477.57,201.40 474.02,200.89"/>
    </edge>
    <edge id=":mc_12" function="internal">
        <lane id=":mc_12_0" index="0" disallow="pedestrian" speed="7.09" length="4.24" width="2.80" shape="472.24,203.51 471.33,204.76 470.67,207.37"/>
    </edge>
    <edge id=":mc_13" function="internal">
        <lane id=":mc_13_0" index="0" disallow="pedestrian" speed="7.58" length="10.62" width="2.80" shape="474.02,200.89 473.63,200.83 471.02,199.13 469.72,196.28 469.74,192.30"/>
    </edge>
    <edge id=":mc_3" function="internal">
        <lane id=":mc_3_0" index="0" disallow="pedestrian" speed="6.21" length="9.19" width="2.80" shape="472.51,192.72 472.49,195.29 473.33,197.13 475.03,198.23 477.57,198.60"/>
    </edge>
    <edge id=":mc_4" function="internal">
        <lane id=":mc_4_0" index="0" disallow="pedestrian" speed="8.33" length="14.77" width="2.80" shape="472.51,192.72 470.67,207.37"/>
    </edge>
    <edge id=":mc_5" function="internal">
        <lane id=":mc_5_0" index="0" disallow="pedestrian" speed="8.33" length="13.29" width="2.80" shape="472.51,192.72 471.53,196.51 469.87,199.33 467.54,201.17 464.54,202.05"/>
    </edge>
    <edge id=":mc_6" function="internal">
        <lane id=":mc_6_0" index="0" disallow="pedestrian" speed="7.38" length="5.53" width="2.80" shape="464.21,199.27 466.27,198.63 467.87,197.26 468.48,196.16"/>
    </edge>
    <edge id=":mc_7" function="internal">
        <lane id=":mc_7_0" index="0" disallow="pedestrian" speed="8.33" length="13.40" width="2.80" shape="464.21,199.27 468.16,198.84 470.87,198.64 473.60,198.60 477.57,198.60"/>
    </edge>
    <edge id=":mc_8" function="internal">
        <lane id=":mc_8_0" index="0" disallow="pedestrian" speed="6.98" length="2.97" width="2.80" shape="464.21,199.27 467.17,199.44"/>
    </edge>
    <edge id=":mc_14" function="internal">
        <lane id=":mc_14_0" index="0" disallow="pedestrian" speed="7.38" length="4.08" width="2.80" shape="468.48,196.16 469.03,195.15 469.74,192.30"/>
    </edge>
    <edge id=":mc_15" function="internal">
        <lane id=":mc_15_0" index="0" disallow="pedestrian" speed="6.98" length="9.48" width="2.80" shape="467.17,199.44 467.37,199.45 469.50,200.86 470.60,203.50 470.67,207.37"/>
    </edge>
    <edge id=":mc_9" function="internal">
        <lane id=":mc_9_0" index="0" allow="bicycle" speed="5.29" length="7.16" width="1.60" shape="468.48,207.15 468.43,204.99 467.76,203.52 466.49,202.74 464.61,202.65"/>
    </edge>
    <edge id=":mc_10" function="internal">
        <lane id=":mc_10_0" index="0" allow="bicycle" speed="6.95" length="14.95" width="1.60" shape="468.48,207.15 469.15,192.21"/>
    </edge>
    <edge id=":mc_11" function="internal">
        <lane id=":mc_11_0" index="0" allow="bicycle" speed="6.95" length="14.40" width="1.60" shape="468.48,207.15 469.39,203.15 471.21,200.29 473.94,198.57 477.57,198.00"/>
    </edge>
    <edge id=":mc_c0" function="crossing" crossingEdges="mc_e2 e2_mc">
        <lane id=":mc_c0_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="475.57,197.20 475.57,202.80" outlineShape="477.57,197.10 477.57,202.90 476.02,202.93 474.72,203.32 473.68,203.98 473.57,204.10 473.57,202.80 473.57,197.20 473.98,195.12 474.02,195.30 474.49,196.13 475.24,196.73 476.27,197.08"/>
    </edge>
    <edge id=":mc_c1" function="crossing" crossingEdges="mc_s2 s2_mc">
        <lane id=":mc_c1_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="468.06,194.07 473.60,194.90" outlineShape="468.35,192.09 473.89,192.93 473.99,192.94 473.89,192.93 473.82,194.23 474.02,195.30 474.49,196.13 475.24,196.73 475.41,196.78 473.30,196.88 467.76,196.05 467.04,195.94 467.52,195.13 468.01,193.75"/>
    </edge>
    <edge id=":mc_c2" function="crossing" crossingEdges="mc_sq sq_mc">
        <lane id=":mc_c2_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="466.69,203.21 466.03,197.65" outlineShape="464.70,203.44 464.04,197.88 465.14,197.61 466.08,197.06 466.87,196.23 467.45,195.24 468.02,197.41 468.67,202.98 467.59,205.21 467.53,204.88 467.14,204.15 466.54,203.67 465.72,203.43"/>
    </edge>
    <edge id=":mc_c3" function="crossing" crossingEdges="mc_mb mb_mc">
        <lane id=":mc_c3_0" index="0" allow="pedestrian" speed="2.78" length="4.40" width="4.00" shape="472.26,205.52 467.88,205.08" outlineShape="472.06,207.51 467.68,207.07 467.71,205.85 467.53,204.88 467.14,204.15 466.54,203.67 465.92,203.49 468.08,203.09 472.46,203.53 474.13,203.70 473.68,203.98 472.88,204.89 472.35,206.07"/>
    </edge>
    <edge id=":mc_w0" function="walkingarea">
        <lane id=":mc_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.28" width="4.00" shape="472.06,207.51 474.05,207.71 477.57,204.80 477.57,202.80 476.02,202.93 474.72,203.32 473.68,203.98 472.88,204.89 472.35,206.07"/>
    </edge>
    <edge id=":mc_w1" function="walkingarea">
        <lane id=":mc_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="477.57,197.20 477.57,195.20 475.87,193.22 473.89,192.93 473.82,194.23 474.02,195.30 474.49,196.13 475.24,196.73 476.27,197.08"/>
    </edge>
    <edge id=":mc_w2" function="walkingarea">
        <lane id=":mc_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.24" width="4.00" shape="468.35,192.09 466.38,191.80 463.81,195.90 464.04,197.88 465.14,197.61 466.08,197.06 466.87,196.23 467.52,195.13 468.01,193.75"/>
    </edge>
    <edge id=":mc_w3" function="walkingarea">
        <lane id=":mc_w3_0" index="0" allow="pedestrian" speed="2.78" length="2.53" width="4.00" shape="464.70,203.44 464.93,205.43 467.68,207.07 467.71,205.85 467.53,204.88 467.14,204.15 466.54,203.67 465.72,203.43"/>
    </edge>
    <edge id=":ne_0" function="internal">
        <lane id=":ne_0_0" index="0" disallow="pedestrian" speed="7.16" length="10.43" width="3.25" shape="681.62,595.17 681.23,597.97 680.05,600.05 678.08,601.40 675.32,602.02"/>
    </edge>
    <edge id=":ne_1" function="internal">
        <lane id=":ne_1_0" index="0" disallow="pedestrian" speed="5.40" length="5.50" width="3.25" shape="675.05,598.78 676.51,598.45 677.54,597.74 678.17,596.65 678.38,595.17"/>
    </edge>
    <edge id=":ne_c0" function="crossing" crossingEdges="ne_e1 e1_ne">
        <lane id=":ne_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="676.75,597.17 683.25,597.17" outlineShape="676.75,595.17 683.25,595.17 684.65,599.17 684.98,598.14 685.25,595.17 683.25,595.17 683.25,599.17 676.75,599.17 674.92,597.16 675.48,597.06 675.93,596.87 676.29,596.59 676.55,596.21 676.70,595.74"/>
    </edge>
    <edge id=":ne_w0" function="walkingarea">
        <lane id=":ne_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.61" width="4.00" shape="675.46,603.64 675.62,605.63 678.56,605.12 680.97,604.11 682.84,602.62 684.18,600.63 684.98,598.14 685.25,595.17 683.25,595.17 683.03,597.58 682.38,599.59 681.30,601.20 679.79,602.41 677.84,603.22"/>
    </edge>
    <edge id=":ne_w1" function="walkingarea">
        <lane id=":ne_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.92" width="4.00" shape="676.75,595.17 674.75,595.17 674.92,597.16 675.48,597.06 675.93,596.87 676.29,596.59 676.55,596.21 676.70,595.74"/>
    </edge>
    <edge id=":nm_0" function="internal">
        <lane id=":nm_0_0" index="0" disallow="pedestrian" speed="11.11" length="14.05" width="3.25" shape="306.46,621.46 292.41,621.37"/>
    </edge>
    <edge id=":nm_1" function="internal">
        <lane id=":nm_1_0" index="0" disallow="pedestrian" speed="8.22" length="3.77" width="2.80" shape="306.46,621.46 303.03,620.96 302.77,620.79"/>
    </edge>
    <edge id=":nm_6" function="internal">
        <lane id=":nm_6_0" index="0" disallow="pedestrian" speed="8.22" length="10.38" width="2.80" shape="302.77,620.79 300.45,619.25 298.71,616.35 297.82,612.24"/>
    </edge>
    <edge id=":nm_2" function="internal">
        <lane id=":nm_2_0" index="0" disallow="pedestrian" speed="6.80" length="9.53" width="3.25" shape="300.60,611.96 301.20,614.75 302.37,616.72 304.09,617.87 306.38,618.21"/>
    </edge>
    <edge id=":nm_3" function="internal">
        <lane id=":nm_3_0" index="0" disallow="pedestrian" speed="7.74" length="14.70" width="3.25" shape="300.60,611.96 300.46,616.19 299.04,619.17 296.36,620.90 292.41,621.37"/>
    </edge>
    <edge id=":nm_4" function="internal">
        <lane id=":nm_4_0" index="0" disallow="pedestrian" speed="6.33" length="5.06" width="2.80" shape="292.51,618.12 295.06,617.83 296.80,616.75 297.00,616.34"/>
    </edge>
    <edge id=":nm_5" function="internal">
        <lane id=":nm_5_0" index="0" disallow="pedestrian" speed="11.11" length="13.87" width="3.25" shape="292.51,618.12 306.38,618.21"/>
    </edge>
    <edge id=":nm_7" function="internal">
        <lane id=":nm_7_0" index="0" disallow="pedestrian" speed="6.33" length="4.27" width="2.80" shape="297.00,616.34 297.71,614.89 297.82,612.24"/>
    </edge>
    <edge id=":nm_c0" function="crossing" crossingEdges="nm_ne ne_nm">
        <lane id=":nm_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="304.34,616.64 304.50,623.14" outlineShape="306.34,616.59 306.50,623.09 302.50,623.19 302.25,613.31 302.69,614.51 303.32,615.45 304.14,616.10 305.15,616.48"/>
    </edge>
    <edge id=":nm_c1" function="crossing" crossingEdges="nm_ma ma_nm">
        <lane id=":nm_c1_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="296.62,614.37 302.20,613.81" outlineShape="296.42,612.38 302.00,611.82 302.25,613.31 302.69,614.51 303.32,615.45 303.62,615.68 302.39,615.80 296.82,616.36 294.71,616.16 294.90,616.11 295.67,615.54 296.18,614.73 296.44,613.68"/>
    </edge>
    <edge id=":nm_c2" function="crossing" crossingEdges="nm_nw nw_nm">
        <lane id=":nm_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="294.35,623.06 294.57,616.57" outlineShape="292.35,623.00 292.57,616.50 293.86,616.43 294.90,616.11 295.67,615.54 296.18,614.73 296.23,614.54 296.57,616.63 296.35,623.13 292.35,623.00 292.28,625.00 296.29,625.02"/>
    </edge>
    <edge id=":nm_w0" function="walkingarea">
        <lane id=":nm_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.88" width="4.00" shape="296.35,623.13 292.35,623.00 292.28,625.00 306.55,625.09 306.50,623.09 302.50,623.19"/>
    </edge>
    <edge id=":nm_w1" function="walkingarea">
        <lane id=":nm_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.78" width="4.00" shape="306.34,616.59 306.29,614.59 303.99,611.62 302.00,611.82 302.25,613.31 302.69,614.51 303.32,615.45 304.14,616.10 305.15,616.48"/>
    </edge>
    <edge id=":nm_w2" function="walkingarea">
        <lane id=":nm_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="296.42,612.38 294.43,612.58 292.63,614.50 292.57,616.50 293.86,616.43 294.90,616.11 295.67,615.54 296.18,614.73 296.44,613.68"/>
    </edge>
    <edge id=":nw_0" function="internal">
        <lane id=":nw_0_0" index="0" disallow="pedestrian" speed="7.16" length="10.31" width="3.25" shape="4.57,602.09 1.86,601.43 -0.08,600.07 -1.24,598.01 -1.62,595.25"/>
    </edge>
    <edge id=":nw_1" function="internal">
        <lane id=":nw_1_0" index="0" disallow="pedestrian" speed="5.40" length="5.43" width="3.25" shape="1.62,595.25 1.83,596.70 2.44,597.79 3.46,598.51 4.89,598.86"/>
    </edge>
    <edge id=":nw_c0" function="crossing" crossingEdges="nw_nm nm_nw">
        <lane id=":nw_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="3.06,597.04 2.41,603.51" outlineShape="5.05,597.24 4.40,603.71 0.29,604.70 1.32,605.14 4.21,605.70 4.39,603.81 0.42,603.31 1.07,596.84 3.25,595.25 3.30,595.81 3.45,596.27 3.70,596.65 4.05,596.94 4.50,597.13"/>
    </edge>
    <edge id=":nw_w0" function="walkingarea">
        <lane id=":nw_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.53" width="4.00" shape="-3.25,595.25 -5.25,595.25 -4.99,598.18 -4.20,600.63 -2.89,602.61 -1.05,604.12 1.32,605.14 4.21,605.70 4.40,603.71 2.07,603.26 0.15,602.43 -1.34,601.21 -2.40,599.61 -3.04,597.62"/>
    </edge>
    <edge id=":nw_w1" function="walkingarea">
        <lane id=":nw_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.91" width="4.00" shape="5.05,597.24 5.25,595.25 3.25,595.25 3.30,595.81 3.45,596.27 3.70,596.65 4.05,596.94 4.50,597.13"/>
    </edge>
    <edge id=":pk_e_0" function="internal">
        <lane id=":pk_e_0_0" index="0" disallow="pedestrian" speed="4.08" length="2.82" width="3.50" shape="446.50,46.25 447.27,46.14 447.81,45.81 448.14,45.27 448.25,44.50"/>
    </edge>
    <edge id=":pk_w_0" function="internal">
        <lane id=":pk_w_0_0" index="0" disallow="pedestrian" speed="4.08" length="2.82" width="3.50" shape="361.75,44.50 361.86,45.27 362.19,45.81 362.73,46.14 363.50,46.25"/>
    </edge>
    <edge id=":s1_0" function="internal">
        <lane id=":s1_0_0" index="0" disallow="pedestrian" speed="6.78" length="9.34" width="3.25" shape="299.30,7.80 298.74,5.10 297.61,3.17 295.92,2.01 293.66,1.62"/>
    </edge>
    <edge id=":s1_1" function="internal">
        <lane id=":s1_1_0" index="0" disallow="pedestrian" speed="7.77" length="14.40" width="3.25" shape="299.30,7.80 299.48,3.68 300.87,0.73 303.48,-1.04 307.30,-1.62"/>
    </edge>
    <edge id=":s1_2" function="internal">
        <lane id=":s1_2_0" index="0" disallow="pedestrian" speed="6.37" length="4.92" width="2.80" shape="307.30,1.62 304.82,2.00 303.12,3.11 302.95,3.45"/>
    </edge>
    <edge id=":s1_3" function="internal">
        <lane id=":s1_3_0" index="0" disallow="pedestrian" speed="11.11" length="13.64" width="3.25" shape="307.30,1.62 293.66,1.62"/>
    </edge>
    <edge id=":s1_6" function="internal">
        <lane id=":s1_6_0" index="0" disallow="pedestrian" speed="6.37" length="4.27" width="2.80" shape="302.95,3.45 302.22,4.96 302.09,7.55"/>
    </edge>
    <edge id=":s1_4" function="internal">
        <lane id=":s1_4_0" index="0" disallow="pedestrian" speed="11.11" length="13.64" width="3.25" shape="293.66,-1.62 307.30,-1.62"/>
    </edge>
    <edge id=":s1_5" function="internal">
        <lane id=":s1_5_0" index="0" disallow="pedestrian" speed="8.20" length="3.58" width="2.80" shape="293.66,-1.62 297.03,-1.05 297.16,-0.96"/>
    </edge>
    <edge id=":s1_7" function="internal">
        <lane id=":s1_7_0" index="0" disallow="pedestrian" speed="8.20" length="10.33" width="2.80" shape="297.16,-0.96 299.57,0.67 301.25,3.54 302.09,7.55"/>
    </edge>
    <edge id=":s1_c0" function="crossing" crossingEdges="s1_sq sq_s1">
        <lane id=":s1_c0_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="303.31,5.43 297.73,5.94" outlineShape="303.49,7.42 297.91,7.93 297.67,6.50 297.25,5.33 296.63,4.42 296.20,4.07 297.55,3.95 303.12,3.44 305.24,3.63 305.01,3.71 304.25,4.29 303.74,5.10 303.49,6.15"/>
    </edge>
    <edge id=":s1_c1" function="crossing" crossingEdges="s1_lot_a lot_a_s1">
        <lane id=":s1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="305.30,-3.25 305.30,3.25" outlineShape="307.30,-3.25 307.30,3.25 306.03,3.37 305.01,3.71 304.25,4.29 303.74,5.10 303.68,5.34 303.30,3.25 303.30,-3.25"/>
    </edge>
    <edge id=":s1_c2" function="crossing" crossingEdges="s1_sw sw_s1">
        <lane id=":s1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="295.66,3.25 295.66,-3.25" outlineShape="293.66,3.25 293.66,-3.25 297.66,-3.25 297.66,6.46 297.25,5.33 296.63,4.42 295.83,3.77 294.84,3.38"/>
    </edge>
    <edge id=":s1_w0" function="walkingarea">
        <lane id=":s1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.70" width="4.00" shape="293.66,3.25 293.66,5.25 295.92,8.11 297.91,7.93 297.67,6.50 297.25,5.33 296.63,4.42 295.83,3.77 294.84,3.38"/>
    </edge>
    <edge id=":s1_w1" function="walkingarea">
        <lane id=":s1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="303.49,7.42 305.48,7.24 307.30,5.25 307.30,3.25 306.03,3.37 305.01,3.71 304.25,4.29 303.74,5.10 303.49,6.15"/>
    </edge>
    <edge id=":s1_w2" function="walkingarea">
        <lane id=":s1_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.52" width="4.00" shape="303.30,-3.25 307.30,-3.25 307.30,-5.25 293.66,-5.25 293.66,-3.25 297.66,-3.25"/>
    </edge>
    <edge id=":s2_0" function="internal">
        <lane id=":s2_0_0" index="0" disallow="pedestrian" speed="7.09" length="5.57" width="2.80" shape="506.07,1.62 503.86,2.03 502.15,3.26 501.52,4.30"/>
    </edge>
    <edge id=":s2_1" function="internal">
        <lane id=":s2_1_0" index="0" disallow="pedestrian" speed="11.11" length="13.71" width="3.25" shape="506.07,1.62 492.36,1.62"/>
    </edge>
    <edge id=":s2_6" function="internal">
        <lane id=":s2_6_0" index="0" disallow="pedestrian" speed="7.09" length="4.10" width="2.80" shape="501.52,4.30 500.93,5.29 500.19,8.15"/>
    </edge>
    <edge id=":s2_2" function="internal">
        <lane id=":s2_2_0" index="0" disallow="pedestrian" speed="11.11" length="13.71" width="3.25" shape="492.36,-1.62 506.07,-1.62"/>
    </edge>
    <edge id=":s2_3" function="internal">
        <lane id=":s2_3_0" index="0" disallow="pedestrian" speed="7.77" length="4.02" width="2.80" shape="492.36,-1.62 496.34,-1.01"/>
    </edge>
    <edge id=":s2_7" function="internal">
        <lane id=":s2_7_0" index="0" disallow="pedestrian" speed="7.77" length="10.80" width="2.80" shape="496.34,-1.01 498.97,0.82 500.25,3.87 500.19,8.15"/>
    </edge>
    <edge id=":s2_4" function="internal">
        <lane id=":s2_4_0" index="0" disallow="pedestrian" speed="6.27" length="9.39" width="3.25" shape="497.42,7.73 497.45,5.06 496.62,3.15 494.92,2.01 492.36,1.62"/>
    </edge>
    <edge id=":s2_5" function="internal">
        <lane id=":s2_5_0" index="0" disallow="pedestrian" speed="8.39" length="14.04" width="3.25" shape="497.42,7.73 498.49,3.64 500.29,0.71 502.81,-1.04 506.07,-1.62"/>
    </edge>
    <edge id=":s2_c0" function="crossing" crossingEdges="s2_se se_s2">
        <lane id=":s2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="504.07,-3.25 504.07,3.25" outlineShape="506.07,-3.25 506.07,3.25 504.91,3.39 503.91,3.82 503.08,4.53 502.42,5.52 502.07,6.41 502.07,-3.25"/>
    </edge>
    <edge id=":s2_c1" function="crossing" crossingEdges="s2_lot_b lot_b_s2">
        <lane id=":s2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="494.36,3.25 494.36,-3.25" outlineShape="492.36,3.25 492.36,-3.25 496.36,-5.25 492.36,-5.25 492.36,-3.25 496.36,-3.25 496.36,3.25 495.95,5.33 495.92,5.15 495.44,4.32 494.69,3.72 493.66,3.37"/>
    </edge>
    <edge id=":s2_c2" function="crossing" crossingEdges="s2_mc mc_s2">
        <lane id=":s2_c2_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="501.87,6.38 496.34,5.55" outlineShape="501.58,8.36 496.04,7.52 495.94,7.51 496.04,7.52 496.12,6.22 495.92,5.15 495.44,4.32 494.69,3.72 494.52,3.67 496.63,3.57 502.17,4.40 503.08,4.54 502.42,5.52 501.92,6.80"/>
    </edge>
    <edge id=":s2_w0" function="walkingarea">
        <lane id=":s2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.99" width="4.00" shape="501.58,8.36 503.56,8.65 506.07,5.25 506.07,3.25 504.91,3.39 503.91,3.82 503.08,4.53 502.42,5.52 501.92,6.80"/>
    </edge>
    <edge id=":s2_w1" function="walkingarea">
        <lane id=":s2_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.56" width="4.00" shape="502.07,-3.25 506.07,-3.25 506.07,-5.25 492.36,-5.25 492.36,-3.25 496.36,-3.25"/>
    </edge>
    <edge id=":s2_w2" function="walkingarea">
        <lane id=":s2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="492.36,3.25 492.36,5.25 494.06,7.23 496.04,7.52 496.12,6.22 495.92,5.15 495.44,4.32 494.69,3.72 493.66,3.37"/>
    </edge>
    <edge id=":se_0" function="internal">
        <lane id=":se_0_0" index="0" disallow="pedestrian" speed="5.39" length="5.85" width="3.25" shape="678.38,5.25 678.15,3.66 677.47,2.53 676.34,1.85 674.75,1.62"/>
    </edge>
    <edge id=":se_1" function="internal">
        <lane id=":se_1_0" index="0" disallow="pedestrian" speed="7.15" length="11.09" width="3.25" shape="674.75,-1.62 677.76,-1.20 679.91,0.09 681.20,2.24 681.62,5.25"/>
    </edge>
    <edge id=":se_c0" function="crossing" crossingEdges="se_e2 e2_se">
        <lane id=":se_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="683.25,3.25 676.75,3.25" outlineShape="683.25,5.25 676.75,5.25 674.75,3.25 674.75,5.25 676.70,5.25 676.75,1.25 683.25,1.25 684.69,1.25 684.08,-0.58 682.62,-2.62 680.58,-4.08 677.96,-4.96 674.75,-5.25 674.75,-3.25 677.35,-3.01 679.47,-2.31 681.12,-1.12 682.31,0.53 683.01,2.65"/>
    </edge>
    <edge id=":se_w0" function="walkingarea">
        <lane id=":se_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="674.75,3.25 674.75,5.25 676.75,5.25 676.69,4.64 676.53,4.14 676.25,3.75 675.86,3.47 675.36,3.31"/>
    </edge>
    <edge id=":se_w1" function="walkingarea">
        <lane id=":se_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.00" width="4.00" shape="683.25,5.25 685.25,5.25 684.96,2.04 684.08,-0.58 682.62,-2.62 680.58,-4.08 677.96,-4.96 674.75,-5.25 674.75,-3.25 677.35,-3.01 679.47,-2.31 681.12,-1.12 682.31,0.53 683.01,2.65"/>
    </edge>
    <edge id=":sq_0" function="internal">
        <lane id=":sq_0_0" index="0" disallow="pedestrian" speed="7.67" length="10.92" width="2.80" shape="308.03,220.47 305.04,221.19 302.82,222.55 301.37,224.57 300.68,227.23"/>
    </edge>
    <edge id=":sq_1" function="internal">
        <lane id=":sq_1_0" index="0" disallow="pedestrian" speed="8.33" length="15.24" width="2.80" shape="308.03,220.47 303.53,220.98 300.45,221.24 297.35,221.28 292.83,221.16"/>
    </edge>
    <edge id=":sq_2" function="internal">
        <lane id=":sq_2_0" index="0" disallow="pedestrian" speed="7.54" length="14.63" width="2.80" shape="308.03,220.47 303.89,220.36 301.06,218.91 299.54,216.12 299.32,211.99"/>
    </edge>
    <edge id=":sq_3" function="internal">
        <lane id=":sq_3_0" index="0" disallow="pedestrian" speed="6.16" length="9.39" width="2.80" shape="302.11,212.24 302.25,214.89 303.23,216.69 305.04,217.62 307.70,217.68"/>
    </edge>
    <edge id=":sq_4" function="internal">
        <lane id=":sq_4_0" index="0" disallow="pedestrian" speed="8.33" length="15.06" width="2.80" shape="302.11,212.24 300.68,227.23"/>
    </edge>
    <edge id=":sq_5" function="internal">
        <lane id=":sq_5_0" index="0" disallow="pedestrian" speed="8.22" length="14.49" width="2.80" shape="302.11,212.24 301.22,216.25 299.37,219.07 296.58,220.71 292.83,221.16"/>
    </edge>
    <edge id=":sq_6" function="internal">
        <lane id=":sq_6_0" index="0" disallow="pedestrian" speed="6.97" length="10.17" width="2.80" shape="292.92,218.36 295.50,218.04 297.42,216.87 298.70,214.85 299.32,211.99"/>
    </edge>
    <edge id=":sq_7" function="internal">
        <lane id=":sq_7_0" index="0" disallow="pedestrian" speed="8.33" length="14.82" width="2.80" shape="292.92,218.36 297.32,218.48 300.33,218.44 303.33,218.19 307.70,217.68"/>
    </edge>
    <edge id=":sq_8" function="internal">
        <lane id=":sq_8_0" index="0" disallow="pedestrian" speed="7.65" length="13.65" width="2.80" shape="292.92,218.36 296.64,219.03 299.17,220.72 300.52,223.46 300.68,227.23"/>
    </edge>
    <edge id=":sq_9" function="internal">
        <lane id=":sq_9_0" index="0" disallow="pedestrian" speed="6.29" length="8.92" width="2.80" shape="297.90,226.95 297.79,224.49 296.91,222.70 295.26,221.59 292.83,221.16"/>
    </edge>
    <edge id=":sq_10" function="internal">
        <lane id=":sq_10_0" index="0" disallow="pedestrian" speed="8.33" length="15.03" width="2.80" shape="297.90,226.95 299.32,211.99"/>
    </edge>
    <edge id=":sq_11" function="internal">
        <lane id=":sq_11_0" index="0" disallow="pedestrian" speed="8.33" length="14.75" width="2.80" shape="297.90,226.95 298.82,223.30 300.76,220.53 303.72,218.66 307.70,217.68"/>
    </edge>
    <edge id=":sq_c0" function="crossing" crossingEdges="sq_mc mc_sq">
        <lane id=":sq_c0_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="305.55,216.53 306.20,222.09" outlineShape="307.54,216.29 308.19,221.86 306.46,222.19 305.01,222.76 304.33,223.24 304.22,222.32 303.56,216.76 303.75,214.67 303.77,214.78 304.31,215.57 305.12,216.09 306.19,216.33"/>
    </edge>
    <edge id=":sq_c1" function="crossing" crossingEdges="sq_s1 s1_sq">
        <lane id=":sq_c1_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="297.75,213.85 303.32,214.36" outlineShape="297.93,211.86 303.51,212.37 303.51,213.71 303.77,214.78 304.31,215.57 305.12,216.09 305.23,216.11 303.14,216.35 297.57,215.84 296.46,215.74 297.17,214.76 297.66,213.46"/>
    </edge>
    <edge id=":sq_c2" function="crossing" crossingEdges="sq_w2 w2_sq">
        <lane id=":sq_c2_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="294.78,222.63 294.97,217.03" outlineShape="292.78,222.56 292.97,216.96 294.35,216.86 295.51,216.46 296.45,215.76 296.96,215.05 296.97,217.10 296.78,222.69 296.34,224.78 296.27,224.51 295.78,223.69 295.03,223.10 294.03,222.72"/>
    </edge>
    <edge id=":sq_c3" function="crossing" crossingEdges="sq_ma ma_sq">
        <lane id=":sq_c3_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="302.28,225.38 296.70,224.83" outlineShape="302.08,227.37 296.50,226.82 296.52,225.55 296.27,224.51 295.78,223.69 295.03,223.10 294.78,223.00 296.90,222.84 302.47,223.39 303.89,223.53 302.97,224.60 302.38,225.87"/>
    </edge>
    <edge id=":sq_w0" function="walkingarea">
        <lane id=":sq_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.89" width="4.00" shape="302.08,227.37 304.07,227.57 308.42,223.84 308.19,221.86 306.46,222.19 305.01,222.76 303.85,223.57 302.97,224.60 302.38,225.87"/>
    </edge>
    <edge id=":sq_w1" function="walkingarea">
        <lane id=":sq_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="307.54,216.29 307.30,214.31 305.50,212.55 303.51,212.37 303.51,213.71 303.77,214.78 304.31,215.57 305.12,216.09 306.19,216.33"/>
    </edge>
    <edge id=":sq_w2" function="walkingarea">
        <lane id=":sq_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.21" width="4.00" shape="297.93,211.86 295.94,211.68 293.03,214.97 292.97,216.96 294.35,216.86 295.51,216.46 296.45,215.76 297.17,214.76 297.66,213.46"/>
    </edge>
    <edge id=":sq_w3" function="walkingarea">
        <lane id=":sq_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="292.78,222.56 292.71,224.56 294.51,226.62 296.50,226.82 296.52,225.55 296.27,224.51 295.78,223.69 295.03,223.10 294.03,222.72"/>
    </edge>
    <edge id=":sw_0" function="internal">
        <lane id=":sw_0_0" index="0" disallow="pedestrian" speed="7.15" length="11.09" width="3.25" shape="-1.62,5.25 -1.20,2.24 0.09,0.09 2.24,-1.20 5.25,-1.62"/>
    </edge>
    <edge id=":sw_1" function="internal">
        <lane id=":sw_1_0" index="0" disallow="pedestrian" speed="5.39" length="5.85" width="3.25" shape="5.25,1.62 3.66,1.85 2.53,2.53 1.85,3.66 1.62,5.25"/>
    </edge>
    <edge id=":sw_c0" function="crossing" crossingEdges="sw_w2 w2_sw">
        <lane id=":sw_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="3.25,3.25 -3.25,3.25" outlineShape="3.25,5.25 -3.25,5.25 -4.69,1.25 -4.96,2.04 -5.25,5.25 -3.25,5.25 -3.25,1.25 3.25,1.25 5.25,3.25 4.64,3.31 4.14,3.47 3.75,3.75 3.47,4.14 3.31,4.64"/>
    </edge>
    <edge id=":sw_w0" function="walkingarea">
        <lane id=":sw_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.00" width="4.00" shape="5.25,-3.25 5.25,-5.25 2.04,-4.96 -0.58,-4.08 -2.62,-2.62 -4.08,-0.58 -4.96,2.04 -5.25,5.25 -3.25,5.25 -3.01,2.65 -2.31,0.53 -1.12,-1.12 0.53,-2.31 2.65,-3.01"/>
    </edge>
    <edge id=":sw_w1" function="walkingarea">
        <lane id=":sw_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="3.25,5.25 5.25,5.25 5.25,3.25 4.64,3.31 4.14,3.47 3.75,3.75 3.47,4.14 3.31,4.64"/>
    </edge>
    <edge id=":w1_0" function="internal">
        <lane id=":w1_0_0" index="0" disallow="pedestrian" speed="11.11" length="13.60" width="3.25" shape="-1.62,406.80 -1.62,393.20"/>
    </edge>
    <edge id=":w1_1" function="internal">
        <lane id=":w1_1_0" index="0" disallow="pedestrian" speed="7.90" length="3.82" width="2.80" shape="-1.62,406.80 -1.07,403.21 -0.97,403.05"/>
    </edge>
    <edge id=":w1_6" function="internal">
        <lane id=":w1_6_0" index="0" disallow="pedestrian" speed="7.90" length="9.95" width="2.80" shape="-0.97,403.05 0.59,400.65 3.37,399.11 7.25,398.60"/>
    </edge>
    <edge id=":w1_2" function="internal">
        <lane id=":w1_2_0" index="0" disallow="pedestrian" speed="6.42" length="8.89" width="3.25" shape="7.25,401.40 4.79,401.74 3.03,402.75 1.98,404.44 1.62,406.80"/>
    </edge>
    <edge id=":w1_3" function="internal">
        <lane id=":w1_3_0" index="0" disallow="pedestrian" speed="7.86" length="13.77" width="3.25" shape="7.25,401.40 3.37,400.89 0.59,399.35 -1.07,396.79 -1.62,393.20"/>
    </edge>
    <edge id=":w1_4" function="internal">
        <lane id=":w1_4_0" index="0" disallow="pedestrian" speed="6.47" length="4.63" width="2.80" shape="1.62,393.20 1.98,395.56 3.03,397.25 3.25,397.38"/>
    </edge>
    <edge id=":w1_5" function="internal">
        <lane id=":w1_5_0" index="0" disallow="pedestrian" speed="11.11" length="13.60" width="3.25" shape="1.62,393.20 1.62,406.80"/>
    </edge>
    <edge id=":w1_7" function="internal">
        <lane id=":w1_7_0" index="0" disallow="pedestrian" speed="6.47" length="4.26" width="2.80" shape="3.25,397.38 4.79,398.26 7.25,398.60"/>
    </edge>
    <edge id=":w1_c0" function="crossing" crossingEdges="w1_nw nw_w1">
        <lane id=":w1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="3.25,404.80 -3.25,404.80" outlineShape="3.25,406.80 -3.25,406.80 -5.25,402.80 -5.25,406.80 -3.25,406.80 -3.25,402.80 3.25,402.80 5.36,403.13 5.03,403.24 4.25,403.80 3.69,404.58 3.36,405.58"/>
    </edge>
    <edge id=":w1_c1" function="crossing" crossingEdges="w1_ma ma_w1">
        <lane id=":w1_c1_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="5.25,397.20 5.25,402.80" outlineShape="7.25,397.20 7.25,402.80 3.25,406.80 5.25,406.80 7.25,404.80 7.25,402.90 3.25,406.80 3.25,393.20 3.36,394.42 3.69,395.42 4.25,396.20 5.03,396.76 6.03,397.09"/>
    </edge>
    <edge id=":w1_c2" function="crossing" crossingEdges="w1_w2 w2_w1">
        <lane id=":w1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="-3.25,395.20 3.25,395.20" outlineShape="-3.25,393.20 3.25,393.20 3.36,394.42 3.69,395.42 4.25,396.20 5.03,396.76 5.36,396.87 3.25,397.20 -3.25,397.20"/>
    </edge>
    <edge id=":w1_w0" function="walkingarea">
        <lane id=":w1_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.49" width="4.00" shape="-3.25,397.20 -3.25,393.20 -5.25,393.20 -5.25,406.80 -3.25,406.80 -3.25,402.80"/>
    </edge>
    <edge id=":w1_w1" function="walkingarea">
        <lane id=":w1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="3.25,406.80 5.25,406.80 7.25,404.80 7.25,402.80 6.03,402.91 5.03,403.24 4.25,403.80 3.69,404.58 3.36,405.58"/>
    </edge>
    <edge id=":w1_w2" function="walkingarea">
        <lane id=":w1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="7.25,397.20 7.25,395.20 5.25,393.20 3.25,393.20 3.36,394.42 3.69,395.42 4.25,396.20 5.03,396.76 6.03,397.09"/>
    </edge>
    <edge id=":w2_0" function="internal">
        <lane id=":w2_0_0" index="0" disallow="pedestrian" speed="11.11" length="13.65" width="3.25" shape="-1.62,207.35 -1.62,193.70"/>
    </edge>
    <edge id=":w2_1" function="internal">
        <lane id=":w2_1_0" index="0" disallow="pedestrian" speed="7.81" length="3.99" width="2.80" shape="-1.62,207.35 -1.03,203.51 -0.97,203.42"/>
    </edge>
    <edge id=":w2_6" function="internal">
        <lane id=":w2_6_0" index="0" disallow="pedestrian" speed="7.81" length="10.47" width="2.80" shape="-0.97,203.42 0.75,200.90 3.71,199.52 7.86,199.38"/>
    </edge>
    <edge id=":w2_2" function="internal">
        <lane id=":w2_2_0" index="0" disallow="pedestrian" speed="6.31" length="9.22" width="3.25" shape="7.58,202.16 4.97,202.27 3.11,203.16 2.00,204.86 1.62,207.35"/>
    </edge>
    <edge id=":w2_3" function="internal">
        <lane id=":w2_3_0" index="0" disallow="pedestrian" speed="8.20" length="13.93" width="3.25" shape="7.58,202.16 3.55,201.29 0.68,199.59 -1.05,197.06 -1.62,193.70"/>
    </edge>
    <edge id=":w2_4" function="internal">
        <lane id=":w2_4_0" index="0" disallow="pedestrian" speed="6.87" length="5.25" width="2.80" shape="1.62,193.70 2.01,195.95 3.18,197.65 3.96,198.11"/>
    </edge>
    <edge id=":w2_5" function="internal">
        <lane id=":w2_5_0" index="0" disallow="pedestrian" speed="11.11" length="13.65" width="3.25" shape="1.62,193.70 1.62,207.35"/>
    </edge>
    <edge id=":w2_7" function="internal">
        <lane id=":w2_7_0" index="0" disallow="pedestrian" speed="6.87" length="4.14" width="2.80" shape="3.96,198.11 5.13,198.79 7.86,199.38"/>
    </edge>
    <edge id=":w2_c0" function="crossing" crossingEdges="w2_w1 w1_w2">
        <lane id=":w2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="3.25,205.35 -3.25,205.35" outlineShape="3.25,207.35 -3.25,207.35 -5.25,203.35 -5.25,207.35 -3.25,207.35 -3.25,203.35 3.25,203.35 5.34,203.74 5.11,203.79 4.30,204.30 3.72,205.06 3.37,206.07"/>
    </edge>
    <edge id=":w2_c1" function="crossing" crossingEdges="w2_sq sq_w2">
        <lane id=":w2_c1_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="6.01,197.79 5.45,203.36" outlineShape="8.00,197.99 7.44,203.56 6.16,203.55 5.11,203.79 4.30,204.30 3.72,205.06 3.64,205.28 3.46,203.16 4.02,197.59 4.14,196.32 4.44,196.68 5.36,197.30 6.55,197.73"/>
    </edge>
    <edge id=":w2_c2" function="crossing" crossingEdges="w2_sw sw_w2">
        <lane id=":w2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="-3.25,195.70 3.25,195.70" outlineShape="-3.25,193.70 3.25,193.70 3.38,194.88 3.78,195.87 4.44,196.68 5.36,197.30 6.45,197.70 -3.25,197.70"/>
    </edge>
    <edge id=":w2_w0" function="walkingarea">
        <lane id=":w2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.52" width="4.00" shape="-3.25,197.70 -3.25,193.70 -5.25,193.70 -5.25,207.35 -3.25,207.35 -3.25,203.35"/>
    </edge>
    <edge id=":w2_w1" function="walkingarea">
        <lane id=":w2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="3.25,207.35 5.25,207.35 7.24,205.55 7.44,203.56 6.16,203.55 5.11,203.79 4.30,204.30 3.72,205.06 3.37,206.07"/>
    </edge>
    <edge id=":w2_w2" function="walkingarea">
        <lane id=":w2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.74" width="4.00" shape="8.00,197.99 8.20,196.00 5.25,193.70 3.25,193.70 3.38,194.88 3.78,195.87 4.44,196.68 5.36,197.30 6.55,197.73"/>
    </edge>

    <edge id="e1_e2" from="e1" to="e2" priority="3" type="main">
        <lane id="e1_e2_0" index="0" allow="pedestrian" speed="11.11" length="186.41" width="2.00" shape="675.75,412.26 675.75,225.85"/>
        <lane id="e1_e2_1" index="1" disallow="pedestrian" speed="11.11" length="186.41" width="3.25" shape="678.38,412.26 678.38,225.85"/>
    </edge>
    <edge id="e1_mb" from="e1" to="mb" priority="2" type="lane" shape="680.00,420.00 564.90,400.82 561.63,400.36 558.34,400.09 555.03,400.00 450.00,400.00">
        <lane id="e1_mb_0" index="0" allow="pedestrian" speed="8.33" length="215.78" width="2.00" shape="671.36,422.41 564.28,404.57 561.21,404.14 558.13,403.89 554.98,403.80 457.30,403.80"/>
        <lane id="e1_mb_1" index="1" disallow="pedestrian" speed="8.33" length="215.78" width="2.80" shape="671.76,420.05 564.67,402.20 561.48,401.75 558.26,401.49 555.01,401.40 457.30,401.40"/>
    </edge>
    <edge id="e1_ne" from="e1" to="ne" priority="3" type="main">
        <lane id="e1_ne_0" index="0" allow="pedestrian" speed="11.11" length="169.18" width="2.00" shape="684.25,425.99 684.25,595.17"/>
        <lane id="e1_ne_1" index="1" disallow="pedestrian" speed="11.11" length="169.18" width="3.25" shape="681.62,425.99 681.62,595.17"/>
    </edge>
    <edge id="e2_e1" from="e2" to="e1" priority="3" type="main">
        <lane id="e2_e1_0" index="0" allow="pedestrian" speed="11.11" length="186.41" width="2.00" shape="684.25,225.85 684.25,412.26"/>
        <lane id="e2_e1_1" index="1" disallow="pedestrian" speed="11.11" length="186.41" width="3.25" shape="681.62,225.85 681.62,412.26"/>
    </edge>
    <edge id="e2_mc" from="e2" to="mc" priority="2" type="lane" shape="680.00,220.00 585.83,201.17 581.93,200.52 578.00,200.13 574.06,200.00 470.00,200.00">
        <lane id="e2_mc_0" index="0" allow="pedestrian" speed="8.33" length="195.54" width="2.00" shape="671.10,222.10 585.14,204.91 581.43,204.29 577.75,203.92 574.00,203.80 477.57,203.80"/>
        <lane id="e2_mc_1" index="1" disallow="pedestrian" speed="8.33" length="195.54" width="2.80" shape="671.57,219.74 585.58,202.55 581.75,201.91 577.91,201.53 574.04,201.40 477.57,201.40"/>
    </edge>
    <edge id="e2_se" from="e2" to="se" priority="3" type="main">
        <lane id="e2_se_0" index="0" allow="pedestrian" speed="11.11" length="206.81" width="2.00" shape="675.75,212.06 675.75,5.25"/>
        <lane id="e2_se_1" index="1" disallow="pedestrian" speed="11.11" length="206.81" width="3.25" shape="678.38,212.06 678.38,5.25"/>
    </edge>
    <edge id="lot_a_lot_b" from="lot_a" to="lot_b" priority="3" type="main">
        <lane id="lot_a_lot_b_0" index="0" allow="pedestrian" speed="11.11" length="79.00" width="2.00" shape="365.50,-4.25 444.50,-4.25"/>
        <lane id="lot_a_lot_b_1" index="1" disallow="pedestrian" speed="11.11" length="79.00" width="3.25" shape="365.50,-1.62 444.50,-1.62"/>
    </edge>
    <edge id="lot_a_pk_w" from="lot_a" to="pk_w" priority="1" type="aisle">
        <lane id="lot_a_pk_w_0" index="0" disallow="pedestrian" speed="5.56" length="37.25" width="3.50" shape="361.75,7.25 361.75,44.50"/>
    </edge>
    <edge id="lot_a_s1" from="lot_a" to="s1" priority="3" type="main">
        <lane id="lot_a_s1_0" index="0" allow="pedestrian" speed="11.11" length="50.70" width="2.00" shape="358.00,4.25 307.30,4.25"/>
        <lane id="lot_a_s1_1" index="1" disallow="pedestrian" speed="11.11" length="50.70" width="3.25" shape="358.00,1.62 307.30,1.62"/>
    </edge>
    <edge id="lot_b_lot_a" from="lot_b" to="lot_a" priority="3" type="main">
        <lane id="lot_b_lot_a_0" index="0" allow="pedestrian" speed="11.11" length="79.00" width="2.00" shape="444.50,4.25 365.50,4.25"/>
        <lane id="lot_b_lot_a_1" index="1" disallow="pedestrian" speed="11.11" length="79.00" width="3.25" shape="444.50,1.62 365.50,1.62"/>
    </edge>
    <edge id="lot_b_s2" from="lot_b" to="s2" priority="3" type="main">
        <lane id="lot_b_s2_0" index="0" allow="pedestrian" speed="11.11" length="40.36" width="2.00" shape="452.00,-4.25 492.36,-4.25"/>
        <lane id="lot_b_s2_1" index="1" disallow="pedestrian" speed="11.11" length="40.36" width="3.25" shape="452.00,-1.62 492.36,-1.62"/>
    </edge>
    <edge id="ma_mb" from="ma" to="mb" priority="2" type="lane" shape="280.00,420.00 361.52,415.20 364.99,414.90 368.43,414.39 450.00,400.00">
        <lane id="ma_mb_0" index="0" allow="pedestrian" speed="8.33" length="161.10" width="2.00" shape="287.39,415.76 361.29,411.41 364.55,411.12 367.82,410.64 446.96,396.68"/>
        <lane id="ma_mb_1" index="1" disallow="pedestrian" speed="8.33" length="161.10" width="2.80" shape="287.53,418.15 361.44,413.80 364.83,413.51 368.21,413.01 447.37,399.04"/>
    </edge>
    <edge id="ma_nm" from="ma" to="nm" priority="1" type="alley" shape="280.00,420.00 290.00,520.00 300.00,620.00">
        <lane id="ma_nm_0" index="0" allow="pedestrian" speed="8.33" length="186.06" width="2.00" shape="284.48,426.59 293.78,519.62 302.99,611.72"/>
        <lane id="ma_nm_1" index="1" disallow="pedestrian" speed="8.33" length="186.06" width="2.80" shape="282.09,426.83 291.39,519.86 300.60,611.96"/>
    </edge>
    <edge id="ma_sq" from="ma" to="sq" priority="1" type="alley" shape="280.00,420.00 290.00,320.00 300.00,220.00">
        <lane id="ma_sq_0" index="0" allow="pedestrian" speed="8.33" length="186.24" width="2.00" shape="276.98,412.03 286.22,319.62 295.51,226.72"/>
        <lane id="ma_sq_1" index="1" disallow="pedestrian" speed="8.33" length="186.24" width="2.80" shape="279.37,412.27 288.61,319.86 297.90,226.95"/>
    </edge>
    <edge id="ma_w1" from="ma" to="w1" priority="2" type="lane" shape="280.00,420.00 144.22,400.60 141.40,400.27 138.57,400.07 135.74,400.00 0.00,400.00">
        <lane id="ma_w1_0" index="0" allow="pedestrian" speed="8.33" length="266.78" width="2.00" shape="272.53,422.77 143.68,404.36 141.05,404.05 138.39,403.87 135.69,403.80 7.25,403.80"/>
        <lane id="ma_w1_1" index="1" disallow="pedestrian" speed="8.33" length="266.78" width="2.80" shape="272.87,420.39 144.02,401.99 141.27,401.66 138.50,401.47 135.72,401.40 7.25,401.40"/>
    </edge>
    <edge id="mb_e1" from="mb" to="e1" priority="2" type="lane" shape="450.00,400.00 555.03,400.00 558.34,400.09 561.63,400.36 564.90,400.82 680.00,420.00">
        <lane id="mb_e1_0" index="0" allow="pedestrian" speed="8.33" length="216.63" width="2.00" shape="457.30,396.20 555.03,396.20 558.55,396.29 562.05,396.58 565.48,397.06 672.61,414.92"/>
        <lane id="mb_e1_1" index="1" disallow="pedestrian" speed="8.33" length="216.63" width="2.80" shape="457.30,398.60 555.03,398.60 558.42,398.69 561.78,398.97 565.11,399.44 672.22,417.28"/>
    </edge>
    <edge id="mb_ma" from="mb" to="ma" priority="2" type="lane" shape="450.00,400.00 368.43,414.39 364.99,414.90 361.52,415.20 280.00,420.00">
        <lane id="mb_ma_0" index="0" allow="pedestrian" speed="8.33" length="161.70" width="2.00" shape="448.28,404.16 369.09,418.13 365.43,418.68 361.80,418.99 287.84,423.35"/>
        <lane id="mb_ma_1" index="1" disallow="pedestrian" speed="8.33" length="161.70" width="2.80" shape="447.86,401.80 368.67,415.77 365.15,416.29 361.62,416.60 287.70,420.95"/>
    </edge>
    <edge id="mb_mc" from="mb" to="mc" priority="1" type="cycleway">
        <lane id="mb_mc_0" index="0" allow="bicycle" speed="5.56" length="186.43" width="1.60" shape="449.93,392.65 468.48,207.15"/>
    </edge>
    <edge id="mc_e2" from="mc" to="e2" priority="2" type="lane" shape="470.00,200.00 574.06,200.00 578.00,200.13 581.93,200.52 585.83,201.17 680.00,220.00">
        <lane id="mc_e2_0" index="0" allow="pedestrian" speed="8.33" length="196.57" width="2.00" shape="477.57,196.20 574.12,196.20 578.25,196.34 582.43,196.75 586.52,197.43 672.59,214.64"/>
        <lane id="mc_e2_1" index="1" disallow="pedestrian" speed="8.33" length="196.57" width="2.80" shape="477.57,198.60 574.08,198.60 578.09,198.73 582.11,199.13 586.08,199.79 672.12,217.00"/>
    </edge>
    <edge id="mc_mb" from="mc" to="mb" priority="1" type="alley">
        <lane id="mc_mb_0" index="0" allow="pedestrian" speed="8.33" length="186.43" width="2.00" shape="473.06,207.61 454.51,393.11"/>
        <lane id="mc_mb_1" index="1" disallow="pedestrian" speed="8.33" length="186.43" width="2.80" shape="470.67,207.37 452.12,392.87"/>
    </edge>
    <edge id="mc_s2" from="mc" to="s2" priority="1" type="alley">
        <lane id="mc_s2_0" index="0" allow="pedestrian" speed="8.33" length="186.64" width="2.00" shape="467.37,191.95 495.05,7.38"/>
        <lane id="mc_s2_1" index="1" disallow="pedestrian" speed="8.33" length="186.64" width="2.80" shape="469.74,192.30 497.42,7.73"/>
    </edge>
    <edge id="mc_sq" from="mc" to="sq" priority="2" type="lane">
        <lane id="mc_sq_0" index="0" allow="pedestrian" speed="8.33" length="157.59" width="2.00" shape="464.82,204.44 308.31,222.85"/>
        <lane id="mc_sq_1" index="1" disallow="pedestrian" speed="8.33" length="157.59" width="2.80" shape="464.54,202.05 308.03,220.47"/>
    </edge>
    <edge id="ne_e1" from="ne" to="e1" priority="3" type="main">
        <lane id="ne_e1_0" index="0" allow="pedestrian" speed="11.11" length="169.18" width="2.00" shape="675.75,595.17 675.75,425.99"/>
        <lane id="ne_e1_1" index="1" disallow="pedestrian" speed="11.11" length="169.18" width="3.25" shape="678.38,595.17 678.38,425.99"/>
    </edge>
    <edge id="ne_nm" from="ne" to="nm" priority="3" type="main" shape="680.00,600.00 501.74,614.86 500.00,614.97 498.26,615.04 300.00,620.00">
        <lane id="ne_nm_0" index="0" allow="pedestrian" speed="11.11" length="369.60" width="2.00" shape="675.54,604.64 502.09,619.10 500.22,619.21 498.40,619.29 306.53,624.09"/>
        <lane id="ne_nm_1" index="1" disallow="pedestrian" speed="11.11" length="369.60" width="3.25" shape="675.32,602.02 501.87,616.48 500.08,616.59 498.31,616.66 306.46,621.46"/>
    </edge>
    <edge id="nm_ma" from="nm" to="ma" priority="1" type="alley" shape="300.00,620.00 290.00,520.00 280.00,420.00">
        <lane id="nm_ma_0" index="0" allow="pedestrian" speed="8.33" length="186.06" width="2.00" shape="295.43,612.48 286.22,520.38 276.92,427.34"/>
        <lane id="nm_ma_1" index="1" disallow="pedestrian" speed="8.33" length="186.06" width="2.80" shape="297.82,612.24 288.61,520.14 279.30,427.10"/>
    </edge>
    <edge id="nm_ne" from="nm" to="ne" priority="3" type="main" shape="300.00,620.00 498.26,615.04 500.00,614.97 501.74,614.86 680.00,600.00">
        <lane id="nm_ne_0" index="0" allow="pedestrian" speed="11.11" length="369.26" width="2.00" shape="306.31,615.59 498.15,610.79 499.78,610.73 501.43,610.62 674.83,596.17"/>
        <lane id="nm_ne_1" index="1" disallow="pedestrian" speed="11.11" length="369.26" width="3.25" shape="306.38,618.21 498.22,613.42 499.92,613.35 501.62,613.24 675.05,598.78"/>
    </edge>
    <edge id="nm_nw" from="nm" to="nw" priority="3" type="main" shape="300.00,620.00 151.99,615.07 150.00,614.97 148.02,614.80 0.00,600.00">
        <lane id="nm_nw_0" index="0" allow="pedestrian" speed="11.11" length="288.73" width="2.00" shape="292.32,624.00 151.85,619.32 149.71,619.21 147.63,619.03 4.30,604.70"/>
        <lane id="nm_nw_1" index="1" disallow="pedestrian" speed="11.11" length="288.73" width="3.25" shape="292.41,621.37 151.94,616.69 149.89,616.59 147.87,616.42 4.57,602.09"/>
    </edge>
    <edge id="nw_nm" from="nw" to="nm" priority="3" type="main" shape="0.00,600.00 148.02,614.80 150.00,614.97 151.99,615.07 300.00,620.00">
        <lane id="nw_nm_0" index="0" allow="pedestrian" speed="11.11" length="288.34" width="2.00" shape="5.15,596.24 148.44,610.57 150.29,610.73 152.17,610.82 292.60,615.50"/>
        <lane id="nw_nm_1" index="1" disallow="pedestrian" speed="11.11" length="288.34" width="3.25" shape="4.89,598.86 148.18,613.18 150.11,613.35 152.06,613.45 292.51,618.12"/>
    </edge>
    <edge id="nw_w1" from="nw" to="w1" priority="3" type="main">
        <lane id="nw_w1_0" index="0" allow="pedestrian" speed="11.11" length="188.45" width="2.00" shape="-4.25,595.25 -4.25,406.80"/>
        <lane id="nw_w1_1" index="1" disallow="pedestrian" speed="11.11" length="188.45" width="3.25" shape="-1.62,595.25 -1.62,406.80"/>
    </edge>
    <edge id="pk_e_lot_b" from="pk_e" to="lot_b" priority="1" type="aisle">
        <lane id="pk_e_lot_b_0" index="0" disallow="pedestrian" speed="5.56" length="37.25" width="3.50" shape="448.25,44.50 448.25,7.25"/>
    </edge>
    <edge id="pk_w_pk_e" from="pk_w" to="pk_e" priority="1" type="aisle">
        <lane id="pk_w_pk_e_0" index="0" disallow="pedestrian" speed="5.56" length="83.00" width="3.50" shape="363.50,46.25 446.50,46.25"/>
    </edge>
    <edge id="s1_lot_a" from="s1" to="lot_a" priority="3" type="main">
        <lane id="s1_lot_a_0" index="0" allow="pedestrian" speed="11.11" length="50.70" width="2.00" shape="307.30,-4.25 358.00,-4.25"/>
        <lane id="s1_lot_a_1" index="1" disallow="pedestrian" speed="11.11" length="50.70" width="3.25" shape="307.30,-1.62 358.00,-1.62"/>
    </edge>
    <edge id="s1_sq" from="s1" to="sq" priority="1" type="alley" shape="300.00,0.00 309.51,104.57 309.73,108.19 309.73,111.81 309.51,115.43 300.00,220.00">
        <lane id="s1_sq_0" index="0" allow="pedestrian" speed="8.33" length="205.72" width="2.00" shape="304.48,7.33 313.30,104.28 313.53,108.07 313.53,111.93 313.30,115.72 304.50,212.46"/>
        <lane id="s1_sq_1" index="1" disallow="pedestrian" speed="8.33" length="205.72" width="2.80" shape="302.09,7.55 310.91,104.46 311.13,108.15 311.13,111.85 310.91,115.54 302.11,212.24"/>
    </edge>
    <edge id="s1_sw" from="s1" to="sw" priority="3" type="main">
        <lane id="s1_sw_0" index="0" allow="pedestrian" speed="11.11" length="288.41" width="2.00" shape="293.66,4.25 5.25,4.25"/>
        <lane id="s1_sw_1" index="1" disallow="pedestrian" speed="11.11" length="288.41" width="3.25" shape="293.66,1.62 5.25,1.62"/>
    </edge>
    <edge id="s2_lot_b" from="s2" to="lot_b" priority="3" type="main">
        <lane id="s2_lot_b_0" index="0" allow="pedestrian" speed="11.11" length="40.36" width="2.00" shape="492.36,4.25 452.00,4.25"/>
        <lane id="s2_lot_b_1" index="1" disallow="pedestrian" speed="11.11" length="40.36" width="3.25" shape="492.36,1.62 452.00,1.62"/>
    </edge>
    <edge id="s2_mc" from="s2" to="mc" priority="1" type="alley">
        <lane id="s2_mc_0" index="0" allow="pedestrian" speed="8.33" length="186.64" width="2.00" shape="502.57,8.50 474.88,193.07"/>
        <lane id="s2_mc_1" index="1" disallow="pedestrian" speed="8.33" length="186.64" width="2.80" shape="500.19,8.15 472.51,192.72"/>
    </edge>
    <edge id="s2_se" from="s2" to="se" priority="3" type="main">
        <lane id="s2_se_0" index="0" allow="pedestrian" speed="11.11" length="168.68" width="2.00" shape="506.07,-4.25 674.75,-4.25"/>
        <lane id="s2_se_1" index="1" disallow="pedestrian" speed="11.11" length="168.68" width="3.25" shape="506.07,-1.62 674.75,-1.62"/>
    </edge>
    <edge id="se_e2" from="se" to="e2" priority="3" type="main">
        <lane id="se_e2_0" index="0" allow="pedestrian" speed="11.11" length="206.81" width="2.00" shape="684.25,5.25 684.25,212.06"/>
        <lane id="se_e2_1" index="1" disallow="pedestrian" speed="11.11" length="206.81" width="3.25" shape="681.62,5.25 681.62,212.06"/>
    </edge>
    <edge id="se_s2" from="se" to="s2" priority="3" type="main">
        <lane id="se_s2_0" index="0" allow="pedestrian" speed="11.11" length="168.68" width="2.00" shape="674.75,4.25 506.07,4.25"/>
        <lane id="se_s2_1" index="1" disallow="pedestrian" speed="11.11" length="168.68" width="3.25" shape="674.75,1.62 506.07,1.62"/>
    </edge>
    <edge id="sq_ma" from="sq" to="ma" priority="1" type="alley" shape="300.00,220.00 290.00,320.00 280.00,420.00">
        <lane id="sq_ma_0" index="0" allow="pedestrian" speed="8.33" length="186.24" width="2.00" shape="303.07,227.47 293.78,320.38 284.54,412.79"/>
        <lane id="sq_ma_1" index="1" disallow="pedestrian" speed="8.33" length="186.24" width="2.80" shape="300.68,227.23 291.39,320.14 282.15,412.55"/>
    </edge>
    <edge id="sq_mc" from="sq" to="mc" priority="2" type="lane">
        <lane id="sq_mc_0" index="0" allow="pedestrian" speed="8.33" length="157.59" width="2.00" shape="307.42,215.30 463.93,196.89"/>
        <lane id="sq_mc_1" index="1" disallow="pedestrian" speed="8.33" length="157.59" width="2.80" shape="307.70,217.68 464.21,199.27"/>
    </edge>
    <edge id="sq_s1" from="sq" to="s1" priority="1" type="alley" shape="300.00,220.00 309.51,115.43 309.73,111.81 309.73,108.19 309.51,104.57 300.00,0.00">
        <lane id="sq_s1_0" index="0" allow="pedestrian" speed="8.33" length="204.78" width="2.00" shape="296.93,211.77 305.72,115.14 305.93,111.69 305.93,108.31 305.72,104.86 296.91,8.02"/>
        <lane id="sq_s1_1" index="1" disallow="pedestrian" speed="8.33" length="204.78" width="2.80" shape="299.32,211.99 308.11,115.32 308.33,111.77 308.33,108.23 308.11,104.68 299.30,7.80"/>
    </edge>
    <edge id="sq_w2" from="sq" to="w2" priority="2" type="lane" shape="300.00,220.00 151.99,215.07 150.00,214.97 148.02,214.80 0.00,200.00">
        <lane id="sq_w2_0" index="0" allow="pedestrian" speed="8.33" length="286.12" width="2.00" shape="292.75,223.56 151.86,218.87 149.74,218.76 147.67,218.58 7.34,204.55"/>
        <lane id="sq_w2_1" index="1" disallow="pedestrian" speed="8.33" length="286.12" width="2.80" shape="292.83,221.16 151.94,216.47 149.91,216.37 147.89,216.19 7.58,202.16"/>
    </edge>
    <edge id="sw_s1" from="sw" to="s1" priority="3" type="main">
        <lane id="sw_s1_0" index="0" allow="pedestrian" speed="11.11" length="288.41" width="2.00" shape="5.25,-4.25 293.66,-4.25"/>
        <lane id="sw_s1_1" index="1" disallow="pedestrian" speed="11.11" length="288.41" width="3.25" shape="5.25,-1.62 293.66,-1.62"/>
    </edge>
    <edge id="sw_w2" from="sw" to="w2" priority="3" type="main">
        <lane id="sw_w2_0" index="0" allow="pedestrian" speed="11.11" length="188.45" width="2.00" shape="4.25,5.25 4.25,193.70"/>
        <lane id="sw_w2_1" index="1" disallow="pedestrian" speed="11.11" length="188.45" width="3.25" shape="1.62,5.25 1.62,193.70"/>
    </edge>
    <edge id="w1_ma" from="w1" to="ma" priority="2" type="lane" shape="0.00,400.00 135.74,400.00 138.57,400.07 141.40,400.27 144.22,400.60 280.00,420.00">
        <lane id="w1_ma_0" index="0" allow="pedestrian" speed="8.33" length="267.52" width="2.00" shape="7.25,396.20 135.74,396.20 138.75,396.27 141.75,396.49 144.71,396.83 273.60,415.25"/>
        <lane id="w1_ma_1" index="1" disallow="pedestrian" speed="8.33" length="267.52" width="2.80" shape="7.25,398.60 135.74,398.60 138.64,398.67 141.53,398.88 144.40,399.21 273.26,417.62"/>
    </edge>
    <edge id="w1_nw" from="w1" to="nw" priority="3" type="main">
        <lane id="w1_nw_0" index="0" allow="pedestrian" speed="11.11" length="188.45" width="2.00" shape="4.25,406.80 4.25,595.25"/>
        <lane id="w1_nw_1" index="1" disallow="pedestrian" speed="11.11" length="188.45" width="3.25" shape="1.62,406.80 1.62,595.25"/>
    </edge>
    <edge id="w1_w2" from="w1" to="w2" priority="3" type="main">
        <lane id="w1_w2_0" index="0" allow="pedestrian" speed="11.11" length="185.85" width="2.00" shape="-4.25,393.20 -4.25,207.35"/>
        <lane id="w1_w2_1" index="1" disallow="pedestrian" speed="11.11" length="185.85" width="3.25" shape="-1.62,393.20 -1.62,207.35"/>
    </edge>
    <edge id="w2_sq" from="w2" to="sq" priority="2" type="lane" shape="0.00,200.00 148.02,214.80 150.00,214.97 151.99,215.07 300.00,220.00">
        <lane id="w2_sq_0" index="0" allow="pedestrian" speed="8.33" length="285.77" width="2.00" shape="8.10,196.99 148.40,211.02 150.26,211.18 152.15,211.27 293.00,215.96"/>
        <lane id="w2_sq_1" index="1" disallow="pedestrian" speed="8.33" length="285.77" width="2.80" shape="7.86,199.38 148.16,213.41 150.09,213.57 152.05,213.67 292.92,218.36"/>
    </edge>
    <edge id="w2_sw" from="w2" to="sw" priority="3" type="main">
        <lane id="w2_sw_0" index="0" allow="pedestrian" speed="11.11" length="188.45" width="2.00" shape="-4.25,193.70 -4.25,5.25"/>
        <lane id="w2_sw_1" index="1" disallow="pedestrian" speed="11.11" length="188.45" width="3.25" shape="-1.62,193.70 -1.62,5.25"/>
    </edge>
    <edge id="w2_w1" from="w2" to="w1" priority="3" type="main">
        <lane id="w2_w1_0" index="0" allow="pedestrian" speed="11.11" length="185.85" width="2.00" shape="4.25,207.35 4.25,393.20"/>
        <lane id="w2_w1_1" index="1" disallow="pedestrian" speed="11.11" length="185.85" width="3.25" shape="1.62,207.35 1.62,393.20"/>
    </edge>

    <junction id="e1" type="priority_stop" x="680.00" y="420.00" incLanes="ne_e1_0 ne_e1_1 e2_e1_0 e2_e1_1 mb_e1_0 mb_e1_1 :e1_w1_0 :e1_w2_0 :e1_w0_0" intLanes=":e1_6_0 :e1_1_0 :e1_2_0 :e1_7_0 :e1_4_0 :e1_5_0 :e1_c0_0 :e1_c1_0 :e1_c2_0" shape="674.75,425.99 685.25,425.99 685.25,412.26 674.75,412.26 674.53,413.33 674.26,413.68 673.87,413.89 673.38,413.98 672.78,413.93 671.20,423.40 673.17,423.95 673.86,424.34 674.36,424.81 674.65,425.36">
        <request index="0" response="100000000" foes="101001000" cont="1"/>
        <request index="1" response="000000000" foes="011111000" cont="0"/>
        <request index="2" response="000000000" foes="011100000" cont="0"/>
        <request index="3" response="100000011" foes="110100011" cont="1"/>
        <request index="4" response="010000010" foes="110000010" cont="0"/>
        <request index="5" response="001001110" foes="101001110" cont="0"/>
        <request index="6" response="000000111" foes="000100111" cont="0"/>
        <request index="7" response="000001110" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="e2" type="priority_stop" x="680.00" y="220.00" incLanes="e1_e2_0 e1_e2_1 se_e2_0 se_e2_1 mc_e2_0 mc_e2_1 :e2_w1_0 :e2_w2_0 :e2_w0_0" intLanes=":e2_6_0 :e2_1_0 :e2_2_0 :e2_7_0 :e2_4_0 :e2_5_0 :e2_c0_0 :e2_c1_0 :e2_c2_0" shape="674.75,225.85 685.25,225.85 685.25,212.06 674.75,212.06 674.53,213.12 674.26,213.46 673.88,213.66 673.39,213.73 672.79,213.66 670.91,223.08 673.04,223.73 673.79,224.15 674.32,224.65 674.64,225.21">
        <request index="0" response="100000000" foes="101001000" cont="1"/>
        <request index="1" response="000000000" foes="011111000" cont="0"/>
        <request index="2" response="000000000" foes="011100000" cont="0"/>
        <request index="3" response="100000011" foes="110100011" cont="1"/>
        <request index="4" response="010000010" foes="110000010" cont="0"/>
        <request index="5" response="001001110" foes="101001110" cont="0"/>
        <request index="6" response="000000111" foes="000100111" cont="0"/>
        <request index="7" response="000001110" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="lot_a" type="priority" x="360.00" y="0.00" incLanes="lot_b_lot_a_0 lot_b_lot_a_1 s1_lot_a_0 s1_lot_a_1 :lot_a_w0_0 :lot_a_w1_0 :lot_a_w2_0" intLanes=":lot_a_4_0 :lot_a_1_0 :lot_a_2_0 :lot_a_5_0 :lot_a_c0_0 :lot_a_c1_0 :lot_a_c2_0" shape="360.00,7.25 363.50,7.25 363.72,6.14 364.00,5.75 364.39,5.47 364.89,5.31 365.50,5.25 365.50,-5.25 358.00,-5.25 358.00,5.25 359.11,5.47 359.50,5.75 359.78,6.14 359.94,6.64">
        <request index="0" response="0010000" foes="0111000" cont="1"/>
        <request index="1" response="0000000" foes="1101000" cont="0"/>
        <request index="2" response="0000000" foes="1100000" cont="0"/>
        <request index="3" response="0010011" foes="1010011" cont="1"/>
        <request index="4" response="0000000" foes="0001001" cont="0"/>
        <request index="5" response="0000111" foes="0000111" cont="0"/>
        <request index="6" response="0001110" foes="0001110" cont="0"/>
    </junction>
    <junction id="lot_b" type="priority_stop" x="450.00" y="0.00" incLanes="pk_e_lot_b_0 s2_lot_b_0 s2_lot_b_1 lot_a_lot_b_0 lot_a_lot_b_1 :lot_b_w0_0 :lot_b_w1_0 :lot_b_w2_0" intLanes=":lot_b_0_0 :lot_b_1_0 :lot_b_2_0 :lot_b_3_0 :lot_b_c0_0 :lot_b_c1_0 :lot_b_c2_0" shape="446.50,7.25 450.00,7.25 450.22,6.14 450.50,5.75 450.89,5.47 451.39,5.31 452.00,5.25 452.00,-5.25 444.50,-5.25 444.50,5.25 445.61,5.47 446.00,5.75 446.28,6.14 446.44,6.64">
        <request index="0" response="1000100" foes="1010100" cont="0"/>
        <request index="1" response="0101100" foes="0111100" cont="0"/>
        <request index="2" response="0000000" foes="1100011" cont="0"/>
        <request index="3" response="0000000" foes="1100010" cont="0"/>
        <request index="4" response="0000011" foes="0000011" cont="0"/>
        <request index="5" response="0001100" foes="0001110" cont="0"/>
        <request index="6" response="0001100" foes="0001101" cont="0"/>
    </junction>
    <junction id="ma" type="allway_stop" x="280.00" y="420.00" incLanes="nm_ma_0 nm_ma_1 mb_ma_0 mb_ma_1 sq_ma_0 sq_ma_1 w1_ma_0 w1_ma_1 :ma_w1_0 :ma_w2_0 :ma_w3_0 :ma_w0_0" intLanes=":ma_0_0 :ma_1_0 :ma_2_0 :ma_3_0 :ma_4_0 :ma_5_0 :ma_6_0 :ma_7_0 :ma_8_0 :ma_9_0 :ma_10_0 :ma_11_0 :ma_c0_0 :ma_c1_0 :ma_c2_0 :ma_c3_0" shape="275.92,427.44 285.47,426.49 285.65,425.37 285.98,424.96 286.46,424.65 287.10,424.45 287.90,424.34 287.33,414.76 286.25,414.60 285.89,414.35 285.65,413.98 285.53,413.49 285.54,412.89 275.98,411.93 275.62,413.35 275.29,413.82 274.87,414.12 274.35,414.27 273.74,414.26 272.38,423.76 274.21,424.37 274.88,424.91 275.38,425.60 275.73,426.45">
        <request index="0"  response="1000000100010000" foes="1001000100010000" cont="0"/>
        <request index="1"  response="0000111100110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010110111110000" foes="0011110111110000" cont="0"/>
        <request index="3"  response="0001100010000000" foes="0011100010000000" cont="0"/>
        <request index="4"  response="0000100110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100111110000110" foes="0110111110000110" cont="0"/>
        <request index="6"  response="0010010000000100" foes="0110010000000100" cont="0"/>
        <request index="7"  response="0000110000111100" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000110000110011" foes="1100110000110111" cont="0"/>
        <request index="9"  response="0100000000100010" foes="1100000000100010" cont="0"/>
        <request index="10" response="0000000111100110" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000110011110" foes="1001000110111110" cont="0"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="mb" type="priority_stop" x="450.00" y="400.00" incLanes="e1_mb_0 e1_mb_1 mc_mb_0 mc_mb_1 ma_mb_0 ma_mb_1 :mb_w1_0 :mb_w2_0 :mb_w0_0" intLanes=":mb_0_0 :mb_6_0 :mb_2_0 :mb_3_0 :mb_7_0 :mb_5_0 :mb_c0_0 :mb_c1_0 :mb_c2_0" shape="457.30,404.80 457.30,395.20 456.21,394.98 455.85,394.70 455.61,394.32 455.50,393.82 455.50,393.21 449.13,392.57 448.75,394.14 448.41,394.73 447.97,395.18 447.42,395.51 446.78,395.69 448.45,405.15 451.70,404.72 452.85,404.69 454.01,404.72 455.41,404.77">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="mc" type="priority_stop" x="470.00" y="200.00" incLanes="e2_mc_0 e2_mc_1 s2_mc_0 s2_mc_1 sq_mc_0 sq_mc_1 mb_mc_0 :mc_w1_0 :mc_w2_0 :mc_w3_0 :mc_w0_0" intLanes=":mc_12_0 :mc_1_0 :mc_13_0 :mc_3_0 :mc_4_0 :mc_5_0 :mc_14_0 :mc_7_0 :mc_15_0 :mc_9_0 :mc_10_0 :mc_11_0 :mc_c0_0 :mc_c1_0 :mc_c2_0 :mc_c3_0" shape="477.57,204.80 477.57,195.20 476.50,194.98 476.15,194.71 475.93,194.32 475.84,193.83 475.87,193.22 466.38,191.80 465.83,193.97 465.45,194.75 464.98,195.34 464.43,195.72 463.81,195.90 464.93,205.43 466.55,205.46 467.10,205.67 467.47,206.01 467.66,206.47 467.68,207.07 474.05,207.71 474.57,206.09 475.08,205.53 475.75,205.12 476.58,204.88">
        <request index="0"  response="1000000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0000000000000000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010000111000000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0001000010000000" foes="0011100010000000" cont="0"/>
        <request index="4"  response="0000000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100011110000110" foes="0110111110000110" cont="0"/>
        <request index="6"  response="0010000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0000000000000000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000000000000011" foes="1100110000110111" cont="1"/>
        <request index="9"  response="0100000000000010" foes="1100000000100010" cont="0"/>
        <request index="10" response="0000000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000110111110" foes="1001000110111110" cont="0"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="ne" type="priority" x="680.00" y="600.00" incLanes="e1_ne_0 e1_ne_1 nm_ne_0 nm_ne_1 :ne_w1_0" intLanes=":ne_0_0 :ne_1_0 :ne_c0_0" shape="685.25,595.17 674.75,595.17 675.62,605.63 678.56,605.12 680.97,604.11 682.84,602.62 684.18,600.63 684.98,598.14">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="nm" type="priority_stop" x="300.00" y="620.00" incLanes="ne_nm_0 ne_nm_1 ma_nm_0 ma_nm_1 nw_nm_0 nw_nm_1 :nm_w1_0 :nm_w2_0 :nm_w0_0" intLanes=":nm_0_0 :nm_6_0 :nm_2_0 :nm_3_0 :nm_7_0 :nm_5_0 :nm_c0_0 :nm_c1_0 :nm_c2_0" shape="306.55,625.09 306.29,614.59 305.14,614.28 304.71,613.87 304.38,613.29 304.13,612.54 303.99,611.62 294.43,612.58 294.32,613.68 294.08,614.05 293.72,614.32 293.24,614.47 292.63,614.50 292.28,625.00">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="nw" type="priority" x="0.00" y="600.00" incLanes="nm_nw_0 nm_nw_1 w1_nw_0 w1_nw_1 :nw_w1_0" intLanes=":nw_0_0 :nw_1_0 :nw_c0_0" shape="4.21,605.70 5.25,595.25 -5.25,595.25 -4.99,598.18 -4.20,600.63 -2.89,602.61 -1.05,604.12 1.32,605.14">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="pk_e" type="priority" x="450.00" y="48.00" incLanes="pk_w_pk_e_0" intLanes=":pk_e_0_0" shape="450.00,44.50 446.50,44.50 446.50,48.00 448.44,47.61 449.12,47.12 449.61,46.44 449.90,45.57">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="pk_w" type="priority" x="360.00" y="48.00" incLanes="lot_a_pk_w_0" intLanes=":pk_w_0_0" shape="363.50,48.00 363.50,44.50 360.00,44.50 360.39,46.44 360.88,47.12 361.56,47.61 362.43,47.90">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="s1" type="priority_stop" x="300.00" y="0.00" incLanes="sq_s1_0 sq_s1_1 lot_a_s1_0 lot_a_s1_1 sw_s1_0 sw_s1_1 :s1_w1_0 :s1_w2_0 :s1_w0_0" intLanes=":s1_0_0 :s1_1_0 :s1_6_0 :s1_3_0 :s1_4_0 :s1_7_0 :s1_c0_0 :s1_c1_0 :s1_c2_0" shape="295.92,8.11 305.48,7.24 305.60,6.14 305.84,5.75 306.21,5.47 306.69,5.31 307.30,5.25 307.30,-5.25 293.66,-5.25 293.66,5.25 294.80,5.57 295.22,5.97 295.55,6.52 295.78,7.24">
        <request index="0" response="100001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="000000000" foes="110100011" cont="0"/>
        <request index="4" response="000000000" foes="110000010" cont="0"/>
        <request index="5" response="001001100" foes="101001110" cont="1"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000011100" foes="000011110" cont="0"/>
        <request index="8" response="000111000" foes="000111001" cont="0"/>
    </junction>
    <junction id="s2" type="priority_stop" x="500.00" y="0.00" incLanes="se_s2_0 se_s2_1 lot_b_s2_0 lot_b_s2_1 mc_s2_0 mc_s2_1 :s2_w1_0 :s2_w2_0 :s2_w0_0" intLanes=":s2_6_0 :s2_1_0 :s2_2_0 :s2_7_0 :s2_4_0 :s2_5_0 :s2_c0_0 :s2_c1_0 :s2_c2_0" shape="506.07,5.25 506.07,-5.25 492.36,-5.25 492.36,5.25 493.44,5.47 493.78,5.74 494.00,6.13 494.10,6.62 494.06,7.23 503.56,8.65 504.06,6.76 504.44,6.10 504.90,5.63 505.44,5.34">
        <request index="0" response="100000000" foes="101001000" cont="1"/>
        <request index="1" response="000000000" foes="011111000" cont="0"/>
        <request index="2" response="000000000" foes="011100000" cont="0"/>
        <request index="3" response="100000011" foes="110100011" cont="1"/>
        <request index="4" response="010000010" foes="110000010" cont="0"/>
        <request index="5" response="001001110" foes="101001110" cont="0"/>
        <request index="6" response="000000111" foes="000100111" cont="0"/>
        <request index="7" response="000001110" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="se" type="priority" x="680.00" y="0.00" incLanes="e2_se_0 e2_se_1 s2_se_0 s2_se_1 :se_w1_0" intLanes=":se_0_0 :se_1_0 :se_c0_0" shape="674.75,5.25 685.25,5.25 684.96,2.04 684.08,-0.58 682.62,-2.62 680.58,-4.08 677.96,-4.96 674.75,-5.25">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="sq" type="allway_stop" x="300.00" y="220.00" incLanes="mc_sq_0 mc_sq_1 s1_sq_0 s1_sq_1 w2_sq_0 w2_sq_1 ma_sq_0 ma_sq_1 :sq_w1_0 :sq_w2_0 :sq_w3_0 :sq_w0_0" intLanes=":sq_0_0 :sq_1_0 :sq_2_0 :sq_3_0 :sq_4_0 :sq_5_0 :sq_6_0 :sq_7_0 :sq_8_0 :sq_9_0 :sq_10_0 :sq_11_0 :sq_c0_0 :sq_c1_0 :sq_c2_0 :sq_c3_0" shape="308.42,223.84 307.30,214.31 306.22,214.22 305.86,213.99 305.62,213.63 305.50,213.15 305.50,212.55 295.94,211.68 295.48,213.54 295.06,214.19 294.51,214.64 293.84,214.90 293.03,214.97 292.71,224.56 293.80,224.82 294.16,225.11 294.40,225.50 294.52,226.01 294.51,226.62 304.07,227.57 304.70,225.71 305.32,225.01 306.15,224.47 307.18,224.08">
        <request index="0"  response="1000000100010000" foes="1001000100010000" cont="0"/>
        <request index="1"  response="0000111100110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010110011110000" foes="0011110011110000" cont="0"/>
        <request index="3"  response="0001100010000000" foes="0011100010000000" cont="0"/>
        <request index="4"  response="0000100110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100011110000110" foes="0110111110000110" cont="0"/>
        <request index="6"  response="0010010000000100" foes="0110010000000100" cont="0"/>
        <request index="7"  response="0000110000111100" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000110000110011" foes="1100110000110011" cont="0"/>
        <request index="9"  response="0100000000100010" foes="1100000000100010" cont="0"/>
        <request index="10" response="0000000111100110" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000110111110" foes="1001000110111110" cont="0"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="sw" type="priority" x="0.00" y="0.00" incLanes="w2_sw_0 w2_sw_1 s1_sw_0 s1_sw_1 :sw_w1_0" intLanes=":sw_0_0 :sw_1_0 :sw_c0_0" shape="-5.25,5.25 5.25,5.25 5.25,-5.25 2.04,-4.96 -0.58,-4.08 -2.62,-2.62 -4.08,-0.58 -4.96,2.04">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="w1" type="priority_stop" x="0.00" y="400.00" incLanes="nw_w1_0 nw_w1_1 ma_w1_0 ma_w1_1 w2_w1_0 w2_w1_1 :w1_w1_0 :w1_w2_0 :w1_w0_0" intLanes=":w1_0_0 :w1_6_0 :w1_2_0 :w1_3_0 :w1_7_0 :w1_5_0 :w1_c0_0 :w1_c1_0 :w1_c2_0" shape="-5.25,406.80 5.25,406.80 5.47,405.69 5.75,405.30 6.14,405.02 6.64,404.86 7.25,404.80 7.25,395.20 6.14,394.98 5.75,394.70 5.47,394.31 5.31,393.81 5.25,393.20 -5.25,393.20">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="w2" type="priority_stop" x="0.00" y="200.00" incLanes="w1_w2_0 w1_w2_1 sq_w2_0 sq_w2_1 sw_w2_0 sw_w2_1 :w2_w1_0 :w2_w2_0 :w2_w0_0" intLanes=":w2_0_0 :w2_6_0 :w2_2_0 :w2_3_0 :w2_7_0 :w2_5_0 :w2_c0_0 :w2_c1_0 :w2_c2_0" shape="-5.25,207.35 5.25,207.35 5.47,206.26 5.75,205.90 6.13,205.66 6.63,205.54 7.24,205.55 8.20,196.00 6.56,195.61 5.99,195.27 5.58,194.84 5.33,194.32 5.25,193.70 -5.25,193.70">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>

    <junction id=":e1_6_0" type="internal" x="675.59" y="421.40" incLanes=":e1_0_0" intLanes=":e1_3_0 :e1_c0_0 :e1_c2_0"/>
    <junction id=":e1_7_0" type="internal" x="681.01" y="416.28" incLanes=":e1_3_0 ne_e1_1" intLanes=":e1_0_0 :e1_1_0 :e1_5_0 :e1_c1_0 :e1_c2_0"/>
    <junction id=":e2_6_0" type="internal" x="675.37" y="221.14" incLanes=":e2_0_0" intLanes=":e2_3_0 :e2_c0_0 :e2_c2_0"/>
    <junction id=":e2_7_0" type="internal" x="681.00" y="216.17" incLanes=":e2_3_0 e1_e2_1" intLanes=":e2_0_0 :e2_1_0 :e2_5_0 :e2_c1_0 :e2_c2_0"/>
    <junction id=":lot_a_4_0" type="internal" x="362.60" y="3.25" incLanes=":lot_a_0_0" intLanes=":lot_a_3_0 :lot_a_c0_0 :lot_a_c1_0"/>
    <junction id=":lot_a_5_0" type="internal" x="359.64" y="-1.07" incLanes=":lot_a_3_0 lot_b_lot_a_1" intLanes=":lot_a_0_0 :lot_a_1_0 :lot_a_c0_0 :lot_a_c2_0"/>
    <junction id=":mb_6_0" type="internal" x="451.70" y="398.97" incLanes=":mb_1_0 ma_mb_1" intLanes=":mb_3_0 :mb_4_0 :mb_5_0 :mb_c0_0 :mb_c1_0"/>
    <junction id=":mb_7_0" type="internal" x="449.07" y="396.59" incLanes=":mb_4_0" intLanes=":mb_1_0 :mb_c1_0 :mb_c2_0"/>
    <junction id=":mc_12_0" type="internal" x="472.24" y="203.51" incLanes=":mc_0_0" intLanes=":mc_4_0 :mc_8_0 :mc_c0_0 :mc_c3_0"/>
    <junction id=":mc_13_0" type="internal" x="474.02" y="200.89" incLanes=":mc_2_0 sq_mc_1" intLanes=":mc_4_0 :mc_5_0 :mc_6_0 :mc_7_0 :mc_10_0 :mc_11_0 :mc_c0_0 :mc_c1_0"/>
    <junction id=":mc_14_0" type="internal" x="468.48" y="196.16" incLanes=":mc_6_0" intLanes=":mc_2_0 :mc_10_0 :mc_c1_0 :mc_c2_0"/>
    <junction id=":mc_15_0" type="internal" x="467.17" y="199.44" incLanes=":mc_8_0 e2_mc_1" intLanes=":mc_0_0 :mc_1_0 :mc_4_0 :mc_5_0 :mc_10_0 :mc_11_0 :mc_c2_0 :mc_c3_0"/>
    <junction id=":nm_6_0" type="internal" x="302.77" y="620.79" incLanes=":nm_1_0 nw_nm_1" intLanes=":nm_3_0 :nm_4_0 :nm_5_0 :nm_c0_0 :nm_c1_0"/>
    <junction id=":nm_7_0" type="internal" x="297.00" y="616.34" incLanes=":nm_4_0" intLanes=":nm_1_0 :nm_c1_0 :nm_c2_0"/>
    <junction id=":s1_6_0" type="internal" x="302.95" y="3.45" incLanes=":s1_2_0" intLanes=":s1_5_0 :s1_c0_0 :s1_c1_0"/>
    <junction id=":s1_7_0" type="internal" x="297.16" y="-0.96" incLanes=":s1_5_0 lot_a_s1_1" intLanes=":s1_1_0 :s1_2_0 :s1_3_0 :s1_c0_0 :s1_c2_0"/>
    <junction id=":s2_6_0" type="internal" x="501.52" y="4.30" incLanes=":s2_0_0" intLanes=":s2_3_0 :s2_c0_0 :s2_c2_0"/>
    <junction id=":s2_7_0" type="internal" x="496.34" y="-1.01" incLanes=":s2_3_0 se_s2_1" intLanes=":s2_0_0 :s2_1_0 :s2_5_0 :s2_c1_0 :s2_c2_0"/>
    <junction id=":w1_6_0" type="internal" x="-0.97" y="403.05" incLanes=":w1_1_0 w2_w1_1" intLanes=":w1_3_0 :w1_4_0 :w1_5_0 :w1_c0_0 :w1_c1_0"/>
    <junction id=":w1_7_0" type="internal" x="3.25" y="397.38" incLanes=":w1_4_0" intLanes=":w1_1_0 :w1_c1_0 :w1_c2_0"/>
    <junction id=":w2_6_0" type="internal" x="-0.97" y="203.42" incLanes=":w2_1_0 sw_w2_1" intLanes=":w2_3_0 :w2_4_0 :w2_5_0 :w2_c0_0 :w2_c1_0"/>
    <junction id=":w2_7_0" type="internal" x="3.96" y="198.11" incLanes=":w2_4_0" intLanes=":w2_1_0 :w2_c1_0 :w2_c2_0"/>

    <connection from="e1_e2" to="e2_mc" fromLane="1" toLane="1" via=":e2_0_0" dir="r" state="m"/>
    <connection from="e1_e2" to="e2_se" fromLane="1" toLane="1" via=":e2_1_0" dir="s" state="M"/>
    <connection from="e1_mb" to="mb_ma" fromLane="1" toLane="1" via=":mb_0_0" dir="s" state="M"/>
    <connection from="e1_mb" to="mb_mc" fromLane="1" toLane="0" via=":mb_1_0" dir="l" state="m"/>
    <connection from="e1_ne" to="ne_nm" fromLane="1" toLane="1" via=":ne_0_0" dir="l" state="M"/>
    <connection from="e2_e1" to="e1_ne" fromLane="1" toLane="1" via=":e1_2_0" dir="s" state="M"/>
    <connection from="e2_e1" to="e1_mb" fromLane="1" toLane="1" via=":e1_3_0" dir="l" state="m"/>
    <connection from="e2_mc" to="mc_mb" fromLane="1" toLane="1" via=":mc_0_0" dir="r" state="m"/>
    <connection from="e2_mc" to="mc_sq" fromLane="1" toLane="1" via=":mc_1_0" dir="s" state="M"/>
    <connection from="e2_mc" to="mc_s2" fromLane="1" toLane="1" via=":mc_2_0" dir="l" state="m"/>
    <connection from="e2_se" to="se_s2" fromLane="1" toLane="1" via=":se_0_0" dir="r" state="M"/>
    <connection from="lot_a_lot_b" to="lot_b_s2" fromLane="1" toLane="1" via=":lot_b_3_0" dir="s" state="M"/>
    <connection from="lot_a_pk_w" to="pk_w_pk_e" fromLane="0" toLane="0" via=":pk_w_0_0" dir="r" state="M"/>
    <connection from="lot_a_s1" to="s1_sq" fromLane="1" toLane="1" via=":s1_2_0" dir="r" state="m"/>
    <connection from="lot_a_s1" to="s1_sw" fromLane="1" toLane="1" via=":s1_3_0" dir="s" state="M"/>
    <connection from="lot_b_lot_a" to="lot_a_pk_w" fromLane="1" toLane="0" via=":lot_a_0_0" dir="r" state="m"/>
    <connection from="lot_b_lot_a" to="lot_a_s1" fromLane="1" toLane="1" via=":lot_a_1_0" dir="s" state="M"/>
    <connection from="lot_b_s2" to="s2_se" fromLane="1" toLane="1" via=":s2_2_0" dir="s" state="M"/>
    <connection from="lot_b_s2" to="s2_mc" fromLane="1" toLane="1" via=":s2_3_0" dir="l" state="m"/>
    <connection from="ma_mb" to="mb_mc" fromLane="1" toLane="0" via=":mb_4_0" dir="r" state="m"/>
    <connection from="ma_mb" to="mb_e1" fromLane="1" toLane="1" via=":mb_5_0" dir="s" state="M"/>
    <connection from="ma_nm" to="nm_ne" fromLane="1" toLane="1" via=":nm_2_0" dir="r" state="s"/>
    <connection from="ma_nm" to="nm_nw" fromLane="1" toLane="1" via=":nm_3_0" dir="l" state="s"/>
    <connection from="ma_sq" to="sq_w2" fromLane="1" toLane="1" via=":sq_9_0" dir="r" state="w"/>
    <connection from="ma_sq" to="sq_s1" fromLane="1" toLane="1" via=":sq_10_0" dir="s" state="w"/>
    <connection from="ma_sq" to="sq_mc" fromLane="1" toLane="1" via=":sq_11_0" dir="l" state="w"/>
    <connection from="ma_w1" to="w1_nw" fromLane="1" toLane="1" via=":w1_2_0" dir="r" state="s"/>
    <connection from="ma_w1" to="w1_w2" fromLane="1" toLane="1" via=":w1_3_0" dir="l" state="s"/>
    <connection from="mb_e1" to="e1_e2" fromLane="1" toLane="1" via=":e1_4_0" dir="r" state="s"/>
    <connection from="mb_e1" to="e1_ne" fromLane="1" toLane="1" via=":e1_5_0" dir="l" state="s"/>
    <connection from="mb_ma" to="ma_nm" fromLane="1" toLane="1" via=":ma_3_0" dir="r" state="w"/>
    <connection from="mb_ma" to="ma_w1" fromLane="1" toLane="1" via=":ma_4_0" dir="s" state="w"/>
    <connection from="mb_ma" to="ma_sq" fromLane="1" toLane="1" via=":ma_5_0" dir="l" state="w"/>
    <connection from="mb_mc" to="mc_sq" fromLane="0" toLane="1" via=":mc_9_0" dir="r" state="s"/>
    <connection from="mb_mc" to="mc_s2" fromLane="0" toLane="1" via=":mc_10_0" dir="s" state="s"/>
    <connection from="mb_mc" to="mc_e2" fromLane="0" toLane="1" via=":mc_11_0" dir="l" state="s"/>
    <connection from="mc_e2" to="e2_se" fromLane="1" toLane="1" via=":e2_4_0" dir="r" state="s"/>
    <connection from="mc_e2" to="e2_e1" fromLane="1" toLane="1" via=":e2_5_0" dir="l" state="s"/>
    <connection from="mc_mb" to="mb_e1" fromLane="1" toLane="1" via=":mb_2_0" dir="r" state="s"/>
    <connection from="mc_mb" to="mb_ma" fromLane="1" toLane="1" via=":mb_3_0" dir="l" state="s"/>
    <connection from="mc_s2" to="s2_lot_b" fromLane="1" toLane="1" via=":s2_4_0" dir="r" state="s"/>
    <connection from="mc_s2" to="s2_se" fromLane="1" toLane="1" via=":s2_5_0" dir="l" state="s"/>
    <connection from="mc_sq" to="sq_ma" fromLane="1" toLane="1" via=":sq_0_0" dir="r" state="w"/>
    <connection from="mc_sq" to="sq_w2" fromLane="1" toLane="1" via=":sq_1_0" dir="s" state="w"/>
    <connection from="mc_sq" to="sq_s1" fromLane="1" toLane="1" via=":sq_2_0" dir="l" state="w"/>
    <connection from="ne_e1" to="e1_mb" fromLane="1" toLane="1" via=":e1_0_0" dir="r" state="m"/>
    <connection from="ne_e1" to="e1_e2" fromLane="1" toLane="1" via=":e1_1_0" dir="s" state="M"/>
    <connection from="ne_nm" to="nm_nw" fromLane="1" toLane="1" via=":nm_0_0" dir="s" state="M"/>
    <connection from="ne_nm" to="nm_ma" fromLane="1" toLane="1" via=":nm_1_0" dir="l" state="m"/>
    <connection from="nm_ma" to="ma_w1" fromLane="1" toLane="1" via=":ma_0_0" dir="r" state="w"/>
    <connection from="nm_ma" to="ma_sq" fromLane="1" toLane="1" via=":ma_1_0" dir="s" state="w"/>
    <connection from="nm_ma" to="ma_mb" fromLane="1" toLane="1" via=":ma_2_0" dir="l" state="w"/>
    <connection from="nm_ne" to="ne_e1" fromLane="1" toLane="1" via=":ne_1_0" dir="r" state="m"/>
    <connection from="nm_nw" to="nw_w1" fromLane="1" toLane="1" via=":nw_0_0" dir="l" state="M"/>
    <connection from="nw_nm" to="nm_ma" fromLane="1" toLane="1" via=":nm_4_0" dir="r" state="m"/>
    <connection from="nw_nm" to="nm_ne" fromLane="1" toLane="1" via=":nm_5_0" dir="s" state="M"/>
    <connection from="nw_w1" to="w1_w2" fromLane="1" toLane="1" via=":w1_0_0" dir="s" state="M"/>
    <connection from="nw_w1" to="w1_ma" fromLane="1" toLane="1" via=":w1_1_0" dir="l" state="m"/>
    <connection from="pk_e_lot_b" to="lot_b_lot_a" fromLane="0" toLane="1" via=":lot_b_0_0" dir="r" state="s"/>
    <connection from="pk_e_lot_b" to="lot_b_s2" fromLane="0" toLane="1" via=":lot_b_1_0" dir="l" state="s"/>
    <connection from="pk_w_pk_e" to="pk_e_lot_b" fromLane="0" toLane="0" via=":pk_e_0_0" dir="r" state="M"/>
    <connection from="s1_lot_a" to="lot_a_lot_b" fromLane="1" toLane="1" via=":lot_a_2_0" dir="s" state="M"/>
    <connection from="s1_lot_a" to="lot_a_pk_w" fromLane="1" toLane="0" via=":lot_a_3_0" dir="l" state="m"/>
    <connection from="s1_sq" to="sq_mc" fromLane="1" toLane="1" via=":sq_3_0" dir="r" state="w"/>
    <connection from="s1_sq" to="sq_ma" fromLane="1" toLane="1" via=":sq_4_0" dir="s" state="w"/>
    <connection from="s1_sq" to="sq_w2" fromLane="1" toLane="1" via=":sq_5_0" dir="l" state="w"/>
    <connection from="s1_sw" to="sw_w2" fromLane="1" toLane="1" via=":sw_1_0" dir="r" state="m"/>
    <connection from="s2_lot_b" to="lot_b_lot_a" fromLane="1" toLane="1" via=":lot_b_2_0" dir="s" state="M"/>
    <connection from="s2_mc" to="mc_e2" fromLane="1" toLane="1" via=":mc_3_0" dir="r" state="s"/>
    <connection from="s2_mc" to="mc_mb" fromLane="1" toLane="1" via=":mc_4_0" dir="s" state="s"/>
    <connection from="s2_mc" to="mc_sq" fromLane="1" toLane="1" via=":mc_5_0" dir="l" state="s"/>
    <connection from="s2_se" to="se_e2" fromLane="1" toLane="1" via=":se_1_0" dir="l" state="m"/>
    <connection from="se_e2" to="e2_e1" fromLane="1" toLane="1" via=":e2_2_0" dir="s" state="M"/>
    <connection from="se_e2" to="e2_mc" fromLane="1" toLane="1" via=":e2_3_0" dir="l" state="m"/>
    <connection from="se_s2" to="s2_mc" fromLane="1" toLane="1" via=":s2_0_0" dir="r" state="m"/>
    <connection from="se_s2" to="s2_lot_b" fromLane="1" toLane="1" via=":s2_1_0" dir="s" state="M"/>
    <connection from="sq_ma" to="ma_mb" fromLane="1" toLane="1" via=":ma_6_0" dir="r" state="w"/>
    <connection from="sq_ma" to="ma_nm" fromLane="1" toLane="1" via=":ma_7_0" dir="s" state="w"/>
    <connection from="sq_ma" to="ma_w1" fromLane="1" toLane="1" via=":ma_8_0" dir="l" state="w"/>
    <connection from="sq_mc" to="mc_s2" fromLane="1" toLane="1" via=":mc_6_0" dir="r" state="m"/>
    <connection from="sq_mc" to="mc_e2" fromLane="1" toLane="1" via=":mc_7_0" dir="s" state="M"/>
    <connection from="sq_mc" to="mc_mb" fromLane="1" toLane="1" via=":mc_8_0" dir="l" state="m"/>
    <connection from="sq_s1" to="s1_sw" fromLane="1" toLane="1" via=":s1_0_0" dir="r" state="s"/>
    <connection from="sq_s1" to="s1_lot_a" fromLane="1" toLane="1" via=":s1_1_0" dir="l" state="s"/>
    <connection from="sq_w2" to="w2_w1" fromLane="1" toLane="1" via=":w2_2_0" dir="r" state="s"/>
    <connection from="sq_w2" to="w2_sw" fromLane="1" toLane="1" via=":w2_3_0" dir="l" state="s"/>
    <connection from="sw_s1" to="s1_lot_a" fromLane="1" toLane="1" via=":s1_4_0" dir="s" state="M"/>
    <connection from="sw_s1" to="s1_sq" fromLane="1" toLane="1" via=":s1_5_0" dir="l" state="m"/>
    <connection from="sw_w2" to="w2_sq" fromLane="1" toLane="1" via=":w2_4_0" dir="r" state="m"/>
    <connection from="sw_w2" to="w2_w1" fromLane="1" toLane="1" via=":w2_5_0" dir="s" state="M"/>
    <connection from="w1_ma" to="ma_sq" fromLane="1" toLane="1" via=":ma_9_0" dir="r" state="w"/>
    <connection from="w1_ma" to="ma_mb" fromLane="1" toLane="1" via=":ma_10_0" dir="s" state="w"/>
    <connection from="w1_ma" to="ma_nm" fromLane="1" toLane="1" via=":ma_11_0" dir="l" state="w"/>
    <connection from="w1_nw" to="nw_nm" fromLane="1" toLane="1" via=":nw_1_0" dir="r" state="m"/>
    <connection from="w1_w2" to="w2_sw" fromLane="1" toLane="1" via=":w2_0_0" dir="s" state="M"/>
    <connection from="w1_w2" to="w2_sq" fromLane="1" toLane="1" via=":w2_1_0" dir="l" state="m"/>
    <connection from="w2_sq" to="sq_s1" fromLane="1" toLane="1" via=":sq_6_0" dir="r" state="w"/>
    <connection from="w2_sq" to="sq_mc" fromLane="1" toLane="1" via=":sq_7_0" dir="s" state="w"/>
    <connection from="w2_sq" to="sq_ma" fromLane="1" toLane="1" via=":sq_8_0" dir="l" state="w"/>
    <connection from="w2_sw" to="sw_s1" fromLane="1" toLane="1" via=":sw_0_0" dir="l" state="M"/>
    <connection from="w2_w1" to="w1_ma" fromLane="1" toLane="1" via=":w1_4_0" dir="r" state="m"/>
    <connection from="w2_w1" to="w1_nw" fromLane="1" toLane="1" via=":w1_5_0" dir="s" state="M"/>

    <connection from=":e1_0" to="e1_mb" fromLane="0" toLane="1" via=":e1_6_0" dir="r" state="m"/>
    <connection from=":e1_6" to="e1_mb" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":e1_1" to="e1_e2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":e1_2" to="e1_ne" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":e1_3" to="e1_mb" fromLane="0" toLane="1" via=":e1_7_0" dir="l" state="m"/>
    <connection from=":e1_7" to="e1_mb" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":e1_4" to="e1_e2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":e1_5" to="e1_ne" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":e2_0" to="e2_mc" fromLane="0" toLane="1" via=":e2_6_0" dir="r" state="m"/>
    <connection from=":e2_6" to="e2_mc" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":e2_1" to="e2_se" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":e2_2" to="e2_e1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":e2_3" to="e2_mc" fromLane="0" toLane="1" via=":e2_7_0" dir="l" state="m"/>
    <connection from=":e2_7" to="e2_mc" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":e2_4" to="e2_se" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":e2_5" to="e2_e1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":lot_a_0" to="lot_a_pk_w" fromLane="0" toLane="0" via=":lot_a_4_0" dir="r" state="m"/>
    <connection from=":lot_a_4" to="lot_a_pk_w" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":lot_a_1" to="lot_a_s1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":lot_a_2" to="lot_a_lot_b" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":lot_a_3" to="lot_a_pk_w" fromLane="0" toLane="0" via=":lot_a_5_0" dir="l" state="m"/>
    <connection from=":lot_a_5" to="lot_a_pk_w" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":lot_b_0" to="lot_b_lot_a" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":lot_b_1" to="lot_b_s2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":lot_b_2" to="lot_b_lot_a" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":lot_b_3" to="lot_b_s2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":ma_0" to="ma_w1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":ma_1" to="ma_sq" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":ma_2" to="ma_mb" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":ma_3" to="ma_nm" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":ma_4" to="ma_w1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":ma_5" to="ma_sq" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":ma_6" to="ma_mb" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":ma_7" to="ma_nm" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":ma_8" to="ma_w1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":ma_9" to="ma_sq" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":ma_10" to="ma_mb" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":ma_11" to="ma_nm" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":mb_0" to="mb_ma" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":mb_1" to="mb_mc" fromLane="0" toLane="0" via=":mb_6_0" dir="l" state="m"/>
    <connection from=":mb_6" to="mb_mc" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":mb_2" to="mb_e1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":mb_3" to="mb_ma" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":mb_4" to="mb_mc" fromLane="0" toLane="0" via=":mb_7_0" dir="r" state="m"/>
    <connection from=":mb_7" to="mb_mc" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":mb_5" to="mb_e1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":mc_0" to="mc_mb" fromLane="0" toLane="1" via=":mc_12_0" dir="r" state="m"/>
    <connection from=":mc_12" to="mc_mb" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":mc_1" to="mc_sq" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":mc_2" to="mc_s2" fromLane="0" toLane="1" via=":mc_13_0" dir="l" state="m"/>
    <connection from=":mc_13" to="mc_s2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":mc_3" to="mc_e2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":mc_4" to="mc_mb" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":mc_5" to="mc_sq" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":mc_6" to="mc_s2" fromLane="0" toLane="1" via=":mc_14_0" dir="r" state="m"/>
    <connection from=":mc_14" to="mc_s2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":mc_7" to="mc_e2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":mc_8" to="mc_mb" fromLane="0" toLane="1" via=":mc_15_0" dir="l" state="m"/>
    <connection from=":mc_15" to="mc_mb" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":mc_9" to="mc_sq" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":mc_10" to="mc_s2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":mc_11" to="mc_e2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":ne_0" to="ne_nm" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":ne_1" to="ne_e1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":nm_0" to="nm_nw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":nm_1" to="nm_ma" fromLane="0" toLane="1" via=":nm_6_0" dir="l" state="m"/>
    <connection from=":nm_6" to="nm_ma" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":nm_2" to="nm_ne" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":nm_3" to="nm_nw" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":nm_4" to="nm_ma" fromLane="0" toLane="1" via=":nm_7_0" dir="r" state="m"/>
    <connection from=":nm_7" to="nm_ma" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":nm_5" to="nm_ne" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":nw_0" to="nw_w1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":nw_1" to="nw_nm" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":pk_e_0" to="pk_e_lot_b" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":pk_w_0" to="pk_w_pk_e" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":s1_0" to="s1_sw" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":s1_1" to="s1_lot_a" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":s1_2" to="s1_sq" fromLane="0" toLane="1" via=":s1_6_0" dir="r" state="m"/>
    <connection from=":s1_6" to="s1_sq" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":s1_3" to="s1_sw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":s1_4" to="s1_lot_a" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":s1_5" to="s1_sq" fromLane="0" toLane="1" via=":s1_7_0" dir="l" state="m"/>
    <connection from=":s1_7" to="s1_sq" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":s2_0" to="s2_mc" fromLane="0" toLane="1" via=":s2_6_0" dir="r" state="m"/>
    <connection from=":s2_6" to="s2_mc" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":s2_1" to="s2_lot_b" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":s2_2" to="s2_se" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":s2_3" to="s2_mc" fromLane="0" toLane="1" via=":s2_7_0" dir="l" state="m"/>
    <connection from=":s2_7" to="s2_mc" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":s2_4" to="s2_lot_b" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":s2_5" to="s2_se" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":se_0" to="se_s2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":se_1" to="se_e2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":sq_0" to="sq_ma" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":sq_1" to="sq_w2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":sq_2" to="sq_s1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":sq_3" to="sq_mc" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":sq_4" to="sq_ma" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":sq_5" to="sq_w2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":sq_6" to="sq_s1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":sq_7" to="sq_mc" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":sq_8" to="sq_ma" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":sq_9" to="sq_w2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":sq_10" to="sq_s1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":sq_11" to="sq_mc" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":sw_0" to="sw_s1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":sw_1" to="sw_w2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":w1_0" to="w1_w2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":w1_1" to="w1_ma" fromLane="0" toLane="1" via=":w1_6_0" dir="l" state="m"/>
    <connection from=":w1_6" to="w1_ma" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":w1_2" to="w1_nw" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":w1_3" to="w1_w2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":w1_4" to="w1_ma" fromLane="0" toLane="1" via=":w1_7_0" dir="r" state="m"/>
    <connection from=":w1_7" to="w1_ma" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":w1_5" to="w1_nw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":w2_0" to="w2_sw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":w2_1" to="w2_sq" fromLane="0" toLane="1" via=":w2_6_0" dir="l" state="m"/>
    <connection from=":w2_6" to="w2_sq" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":w2_2" to="w2_w1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":w2_3" to="w2_sw" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":w2_4" to="w2_sq" fromLane="0" toLane="1" via=":w2_7_0" dir="r" state="m"/>
    <connection from=":w2_7" to="w2_sq" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":w2_5" to="w2_w1" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":e1_c0" to=":e1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e1_c1" to=":e1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e1_c2" to=":e1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e1_w0" to=":e1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":e1_w0" to="e1_mb" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ne_e1" to=":e1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e1_w1" to=":e1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":e1_w1" to="e1_ne" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e2_e1" to=":e1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e1_w2" to=":e1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":e1_w2" to="e1_e2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="mb_e1" to=":e1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e2_c0" to=":e2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e2_c1" to=":e2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e2_c2" to=":e2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e2_w0" to=":e2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":e2_w0" to="e2_mc" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e1_e2" to=":e2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e2_w1" to=":e2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":e2_w1" to="e2_e1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="se_e2" to=":e2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e2_w2" to=":e2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":e2_w2" to="e2_se" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="mc_e2" to=":e2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":lot_a_c0" to=":lot_a_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":lot_a_c1" to=":lot_a_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":lot_a_c2" to=":lot_a_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":lot_a_w0" to=":lot_a_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="lot_b_lot_a" to=":lot_a_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":lot_a_w1" to=":lot_a_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":lot_a_w1" to="lot_a_lot_b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s1_lot_a" to=":lot_a_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":lot_a_w2" to=":lot_a_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":lot_a_w2" to="lot_a_s1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":lot_b_c0" to=":lot_b_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":lot_b_c1" to=":lot_b_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":lot_b_c2" to=":lot_b_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":lot_b_w0" to=":lot_b_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="s2_lot_b" to=":lot_b_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":lot_b_w1" to=":lot_b_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":lot_b_w1" to="lot_b_s2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="lot_a_lot_b" to=":lot_b_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":lot_b_w2" to=":lot_b_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":lot_b_w2" to="lot_b_lot_a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ma_c0" to=":ma_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ma_c1" to=":ma_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ma_c2" to=":ma_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ma_c3" to=":ma_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ma_w0" to=":ma_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":ma_w0" to="ma_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nm_ma" to=":ma_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ma_w1" to=":ma_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":ma_w1" to="ma_nm" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="mb_ma" to=":ma_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ma_w2" to=":ma_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":ma_w2" to="ma_mb" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sq_ma" to=":ma_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ma_w3" to=":ma_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":ma_w3" to="ma_sq" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="w1_ma" to=":ma_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mb_c0" to=":mb_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mb_c1" to=":mb_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mb_c2" to=":mb_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mb_w0" to=":mb_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":mb_w0" to="mb_ma" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e1_mb" to=":mb_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mb_w1" to=":mb_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":mb_w1" to="mb_e1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="mc_mb" to=":mb_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mb_w2" to=":mb_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="ma_mb" to=":mb_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mc_c0" to=":mc_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mc_c1" to=":mc_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mc_c2" to=":mc_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mc_c3" to=":mc_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mc_w0" to=":mc_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":mc_w0" to="mc_mb" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e2_mc" to=":mc_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mc_w1" to=":mc_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":mc_w1" to="mc_e2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s2_mc" to=":mc_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mc_w2" to=":mc_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":mc_w2" to="mc_s2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sq_mc" to=":mc_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mc_w3" to=":mc_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":mc_w3" to="mc_sq" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ne_c0" to=":ne_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ne_w0" to="ne_nm" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e1_ne" to=":ne_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ne_w1" to=":ne_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":ne_w1" to="ne_e1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nm_ne" to=":ne_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nm_c0" to=":nm_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nm_c1" to=":nm_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nm_c2" to=":nm_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nm_w0" to=":nm_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":nm_w0" to="nm_nw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ne_nm" to=":nm_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nm_w1" to=":nm_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":nm_w1" to="nm_ne" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ma_nm" to=":nm_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nm_w2" to=":nm_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":nm_w2" to="nm_ma" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nw_nm" to=":nm_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nw_c0" to=":nw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nw_w0" to="nw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nm_nw" to=":nw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nw_w1" to=":nw_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":nw_w1" to="nw_nm" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="w1_nw" to=":nw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1_c0" to=":s1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1_c1" to=":s1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1_c2" to=":s1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1_w0" to=":s1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":s1_w0" to="s1_sw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sq_s1" to=":s1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1_w1" to=":s1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":s1_w1" to="s1_sq" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="lot_a_s1" to=":s1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1_w2" to=":s1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":s1_w2" to="s1_lot_a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sw_s1" to=":s1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2_c0" to=":s2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2_c1" to=":s2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2_c2" to=":s2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2_w0" to=":s2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":s2_w0" to="s2_mc" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="se_s2" to=":s2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2_w1" to=":s2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":s2_w1" to="s2_se" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="lot_b_s2" to=":s2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2_w2" to=":s2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":s2_w2" to="s2_lot_b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="mc_s2" to=":s2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":se_c0" to=":se_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":se_w0" to="se_s2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e2_se" to=":se_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":se_w1" to=":se_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":se_w1" to="se_e2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s2_se" to=":se_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sq_c0" to=":sq_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sq_c1" to=":sq_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sq_c2" to=":sq_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sq_c3" to=":sq_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sq_w0" to=":sq_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":sq_w0" to="sq_ma" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="mc_sq" to=":sq_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sq_w1" to=":sq_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":sq_w1" to="sq_mc" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s1_sq" to=":sq_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sq_w2" to=":sq_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":sq_w2" to="sq_s1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="w2_sq" to=":sq_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sq_w3" to=":sq_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":sq_w3" to="sq_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ma_sq" to=":sq_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sw_c0" to=":sw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sw_w0" to="sw_s1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="w2_sw" to=":sw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sw_w1" to=":sw_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":sw_w1" to="sw_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s1_sw" to=":sw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w1_c0" to=":w1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w1_c1" to=":w1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w1_c2" to=":w1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w1_w0" to=":w1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":w1_w0" to="w1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nw_w1" to=":w1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w1_w1" to=":w1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":w1_w1" to="w1_nw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ma_w1" to=":w1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w1_w2" to=":w1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":w1_w2" to="w1_ma" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="w2_w1" to=":w1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w2_c0" to=":w2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w2_c1" to=":w2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w2_c2" to=":w2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w2_w0" to=":w2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":w2_w0" to="w2_sw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="w1_w2" to=":w2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w2_w1" to=":w2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":w2_w1" to="w2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sq_w2" to=":w2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w2_w2" to=":w2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":w2_w2" to="w2_sq" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sw_w2" to=":w2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
