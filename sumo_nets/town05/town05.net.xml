<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T04:57:36.361907+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="town05.nod.xml"/>
        <edge-files value="town05.edg.xml"/>
        <type-files value="town05.typ.xml"/>
    </input>

    <output>
        <output-file value="town05.net.xml"/>
    </output>

    <building_defaults>
        <default.junctions.radius value="9"/>
    </building_defaults>

    <tls_building>
        <tls.default-type value="static"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
        <no-turnarounds.except-deadend value="true"/>
        <junctions.corner-detail value="8"/>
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

<net version="1.20" junctionCornerDetail="8" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,680.00,620.00" origBoundary="0.00,0.00,680.00,620.00" projParameter="!"/>

    <type id="aisle" priority="1" numLanes="1" speed="5.56" disallow="pedestrian" oneway="1" width="3.50"/>
    <type id="alley" priority="1" numLanes="1" speed="8.33" width="2.80"/>
    <type id="cycleway" priority="1" numLanes="1" speed="5.56" allow="bicycle" width="1.60"/>
    <type id="lane" priority="2" numLanes="1" speed="8.33" width="2.80"/>
    <type id="main" priority="3" numLanes="1" speed="11.11" width="3.25"/>

    <edge id=":e1_0" function="internal">
        <lane id=":e1_0_0" index="0" disallow="pedestrian" speed="9.58" length="14.14" width="2.80" shape="678.38,430.99 677.65,426.56 675.49,423.13 671.88,420.68 670.70,420.34"/>
    </edge>
    <edge id=":e1_1" function="internal">
        <lane id=":e1_1_0" index="0" disallow="pedestrian" speed="11.11" length="23.73" width="3.25" shape="678.38,430.99 678.38,407.26"/>
    </edge>
    <edge id=":e1_6" function="internal">
        <lane id=":e1_6_0" index="0" disallow="pedestrian" speed="9.58" length="4.03" width="2.80" shape="670.70,420.34 666.83,419.22"/>
    </edge>
    <edge id=":e1_2" function="internal">
        <lane id=":e1_2_0" index="0" disallow="pedestrian" speed="11.11" length="23.73" width="3.25" shape="681.62,407.26 681.62,430.99"/>
    </edge>
    <edge id=":e1_3" function="internal">
        <lane id=":e1_3_0" index="0" disallow="pedestrian" speed="9.43" length="4.95" width="2.80" shape="681.62,407.26 680.89,412.15"/>
    </edge>
    <edge id=":e1_7" function="internal">
        <lane id=":e1_7_0" index="0" disallow="pedestrian" speed="9.43" length="17.68" width="2.80" shape="680.89,412.15 680.70,413.42 677.93,417.47 673.30,419.40 666.83,419.22"/>
    </edge>
    <edge id=":e1_4" function="internal">
        <lane id=":e1_4_0" index="0" disallow="pedestrian" speed="8.23" length="17.13" width="3.25" shape="667.29,416.46 672.14,416.58 675.60,415.09 677.68,411.98 678.38,407.26"/>
    </edge>
    <edge id=":e1_5" function="internal">
        <lane id=":e1_5_0" index="0" disallow="pedestrian" speed="9.72" length="22.49" width="3.25" shape="667.29,416.46 673.56,418.27 678.04,421.29 680.73,425.53 681.62,430.99"/>
    </edge>
    <edge id=":e1_c0" function="crossing" crossingEdges="e1_ne ne_e1">
        <lane id=":e1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="683.25,428.99 676.75,428.99" outlineShape="683.25,430.99 676.75,430.99 676.62,429.15 676.25,427.47 676.05,426.99 683.25,426.99"/>
    </edge>
    <edge id=":e1_c1" function="crossing" crossingEdges="e1_e2 e2_e1">
        <lane id=":e1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="676.75,409.26 683.25,409.26" outlineShape="676.75,407.26 683.25,407.26 683.25,411.26 676.14,411.26 676.29,410.88 676.64,409.20"/>
    </edge>
    <edge id=":e1_c2" function="crossing" crossingEdges="e1_mb mb_e1">
        <lane id=":e1_c2_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="668.57,420.93 669.49,415.41" outlineShape="666.60,420.60 667.52,415.08 669.45,415.29 671.16,415.23 671.56,415.14 670.48,421.66 668.73,421.07"/>
    </edge>
    <edge id=":e1_w0" function="walkingarea">
        <lane id=":e1_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.04" width="4.00" shape="666.60,420.60 666.27,422.58 674.75,430.99 676.75,430.99 676.62,429.15 676.25,427.47 675.62,425.97 674.74,424.65 673.62,423.49 672.24,422.51 670.61,421.70 668.73,421.07"/>
    </edge>
    <edge id=":e1_w1" function="walkingarea">
        <lane id=":e1_w1_0" index="0" allow="pedestrian" speed="2.78" length="15.24" width="4.00" shape="683.25,426.99 683.25,430.99 685.25,430.99 685.25,407.26 683.25,407.26 683.25,411.26"/>
    </edge>
    <edge id=":e1_w2" function="walkingarea">
        <lane id=":e1_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.52" width="4.00" shape="676.75,407.26 674.75,407.26 667.85,413.11 667.52,415.08 669.45,415.29 671.16,415.23 672.65,414.90 673.90,414.30 674.93,413.43 675.72,412.29 676.29,410.88 676.64,409.20"/>
    </edge>
    <edge id=":e2_0" function="internal">
        <lane id=":e2_0_0" index="0" disallow="pedestrian" speed="9.72" length="14.40" width="2.80" shape="678.38,230.85 677.64,226.44 675.45,222.95 671.79,220.40 670.50,219.99"/>
    </edge>
    <edge id=":e2_1" function="internal">
        <lane id=":e2_1_0" index="0" disallow="pedestrian" speed="11.11" length="23.79" width="3.25" shape="678.38,230.85 678.38,207.06"/>
    </edge>
    <edge id=":e2_6" function="internal">
        <lane id=":e2_6_0" index="0" disallow="pedestrian" speed="9.72" length="4.02" width="2.80" shape="670.50,219.99 666.67,218.76"/>
    </edge>
    <edge id=":e2_2" function="internal">
        <lane id=":e2_2_0" index="0" disallow="pedestrian" speed="11.11" length="23.79" width="3.25" shape="681.62,207.06 681.62,230.85"/>
    </edge>
    <edge id=":e2_3" function="internal">
        <lane id=":e2_3_0" index="0" disallow="pedestrian" speed="9.36" length="4.96" width="2.80" shape="681.62,207.06 680.89,211.96"/>
    </edge>
    <edge id=":e2_7" function="internal">
        <lane id=":e2_7_0" index="0" disallow="pedestrian" speed="9.36" length="17.83" width="2.80" shape="680.89,211.96 680.69,213.30 677.89,217.33 673.21,219.15 666.67,218.76"/>
    </edge>
    <edge id=":e2_4" function="internal">
        <lane id=":e2_4_0" index="0" disallow="pedestrian" speed="8.16" length="17.18" width="3.25" shape="667.22,216.02 672.10,216.29 675.59,214.89 677.68,211.81 678.38,207.06"/>
    </edge>
    <edge id=":e2_5" function="internal">
        <lane id=":e2_5_0" index="0" disallow="pedestrian" speed="9.72" length="22.64" width="3.25" shape="667.22,216.02 673.52,218.02 678.02,221.16 680.72,225.44 681.62,230.85"/>
    </edge>
    <edge id=":e2_c0" function="crossing" crossingEdges="e2_e1 e1_e2">
        <lane id=":e2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="683.25,228.85 676.75,228.85" outlineShape="683.25,230.85 676.75,230.85 676.62,229.01 676.24,227.33 676.03,226.85 683.25,226.85"/>
    </edge>
    <edge id=":e2_c1" function="crossing" crossingEdges="e2_se se_e2">
        <lane id=":e2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="676.75,209.06 683.25,209.06" outlineShape="676.75,207.06 683.25,207.06 683.25,211.06 676.15,211.06 676.29,210.69 676.64,209.01"/>
    </edge>
    <edge id=":e2_c2" function="crossing" crossingEdges="e2_mc mc_e2">
        <lane id=":e2_c2_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="668.36,220.53 669.45,215.04" outlineShape="666.40,220.14 667.49,214.64 669.44,214.92 671.15,214.91 671.53,214.84 670.24,221.29 668.57,220.68"/>
    </edge>
    <edge id=":e2_w0" function="walkingarea">
        <lane id=":e2_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.28" width="4.00" shape="666.40,220.14 666.00,222.10 674.75,230.85 676.75,230.85 676.62,229.01 676.24,227.33 675.60,225.82 674.70,224.46 673.55,223.27 672.15,222.25 670.49,221.38 668.57,220.68"/>
    </edge>
    <edge id=":e2_w1" function="walkingarea">
        <lane id=":e2_w1_0" index="0" allow="pedestrian" speed="2.78" length="15.28" width="4.00" shape="683.25,226.85 683.25,230.85 685.25,230.85 685.25,207.06 683.25,207.06 683.25,211.06"/>
    </edge>
    <edge id=":e2_w2" function="walkingarea">
        <lane id=":e2_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.44" width="4.00" shape="676.75,207.06 674.75,207.06 667.89,212.68 667.49,214.64 669.44,214.92 671.15,214.91 672.64,214.62 673.89,214.06 674.92,213.22 675.72,212.09 676.29,210.69 676.64,209.01"/>
    </edge>
    <edge id=":lot_a_0" function="internal">
        <lane id=":lot_a_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.62" width="3.50" shape="370.50,1.62 366.67,2.29 363.94,4.28 362.30,7.60 362.22,8.25"/>
    </edge>
    <edge id=":lot_a_1" function="internal">
        <lane id=":lot_a_1_0" index="0" disallow="pedestrian" speed="11.11" length="17.50" width="3.25" shape="370.50,1.62 353.00,1.62"/>
    </edge>
    <edge id=":lot_a_4" function="internal">
        <lane id=":lot_a_4_0" index="0" disallow="pedestrian" speed="8.33" length="4.03" width="3.50" shape="362.22,8.25 361.75,12.25"/>
    </edge>
    <edge id=":lot_a_2" function="internal">
        <lane id=":lot_a_2_0" index="0" disallow="pedestrian" speed="11.11" length="17.50" width="3.25" shape="353.00,-1.62 370.50,-1.62"/>
    </edge>
    <edge id=":lot_a_3" function="internal">
        <lane id=":lot_a_3_0" index="0" disallow="pedestrian" speed="8.33" length="3.38" width="3.50" shape="353.00,-1.62 356.30,-0.88"/>
    </edge>
    <edge id=":lot_a_5" function="internal">
        <lane id=":lot_a_5_0" index="0" disallow="pedestrian" speed="8.33" length="15.05" width="3.50" shape="356.30,-0.88 356.83,-0.76 359.56,1.84 361.20,6.18 361.75,12.25"/>
    </edge>
    <edge id=":lot_a_c0" function="crossing" crossingEdges="lot_a_pk_w">
        <lane id=":lot_a_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="363.50,10.25 360.00,10.25" outlineShape="363.50,12.25 360.00,12.25 359.91,10.36 359.65,8.69 359.52,8.25 363.98,8.25 363.85,8.69 363.59,10.36"/>
    </edge>
    <edge id=":lot_a_c1" function="crossing" crossingEdges="lot_a_lot_b lot_b_lot_a">
        <lane id=":lot_a_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="368.50,-3.25 368.50,3.25" outlineShape="370.50,-3.25 370.50,3.25 369.03,3.36 367.73,3.69 366.61,4.25 366.50,4.34 366.50,-3.25"/>
    </edge>
    <edge id=":lot_a_c2" function="crossing" crossingEdges="lot_a_s1 s1_lot_a">
        <lane id=":lot_a_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="355.00,3.25 355.00,-3.25" outlineShape="353.00,3.25 353.00,-3.25 357.00,-3.25 357.00,4.34 356.89,4.25 355.77,3.69 354.47,3.36"/>
    </edge>
    <edge id=":lot_a_w0" function="walkingarea">
        <lane id=":lot_a_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.69" width="4.00" shape="363.50,12.25 370.50,5.25 370.50,3.25 369.03,3.36 367.73,3.69 366.61,4.25 365.66,5.03 364.88,6.03 364.28,7.25 363.85,8.69 363.59,10.36"/>
    </edge>
    <edge id=":lot_a_w1" function="walkingarea">
        <lane id=":lot_a_w1_0" index="0" allow="pedestrian" speed="2.78" length="11.09" width="4.00" shape="366.50,-3.25 370.50,-3.25 370.50,-5.25 353.00,-5.25 353.00,-3.25 357.00,-3.25"/>
    </edge>
    <edge id=":lot_a_w2" function="walkingarea">
        <lane id=":lot_a_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.69" width="4.00" shape="353.00,3.25 353.00,5.25 360.00,12.25 359.91,10.36 359.65,8.69 359.22,7.25 358.62,6.03 357.84,5.03 356.89,4.25 355.77,3.69 354.47,3.36"/>
    </edge>
    <edge id=":lot_b_0" function="internal">
        <lane id=":lot_b_0_0" index="0" disallow="pedestrian" speed="8.33" length="15.65" width="3.25" shape="448.25,12.25 447.70,7.60 446.06,4.28 443.33,2.29 439.50,1.62"/>
    </edge>
    <edge id=":lot_b_1" function="internal">
        <lane id=":lot_b_1_0" index="0" disallow="pedestrian" speed="8.33" length="18.43" width="3.25" shape="448.25,12.25 448.80,6.18 450.44,1.84 453.17,-0.76 457.00,-1.62"/>
    </edge>
    <edge id=":lot_b_2" function="internal">
        <lane id=":lot_b_2_0" index="0" disallow="pedestrian" speed="11.11" length="17.50" width="3.25" shape="457.00,1.62 439.50,1.62"/>
    </edge>
    <edge id=":lot_b_3" function="internal">
        <lane id=":lot_b_3_0" index="0" disallow="pedestrian" speed="11.11" length="17.50" width="3.25" shape="439.50,-1.62 457.00,-1.62"/>
    </edge>
    <edge id=":lot_b_c0" function="crossing" crossingEdges="pk_e_lot_b">
        <lane id=":lot_b_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="450.00,10.25 446.50,10.25" outlineShape="450.00,12.25 446.50,12.25 446.41,10.36 446.15,8.69 446.02,8.25 450.48,8.25 450.35,8.69 450.09,10.36"/>
    </edge>
    <edge id=":lot_b_c1" function="crossing" crossingEdges="lot_b_s2 s2_lot_b">
        <lane id=":lot_b_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="455.00,-3.25 455.00,3.25" outlineShape="457.00,-3.25 457.00,3.25 455.53,3.36 454.23,3.69 453.11,4.25 453.00,4.34 453.00,-3.25"/>
    </edge>
    <edge id=":lot_b_c2" function="crossing" crossingEdges="lot_b_lot_a lot_a_lot_b">
        <lane id=":lot_b_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="441.50,3.25 441.50,-3.25" outlineShape="439.50,3.25 439.50,-3.25 443.50,-3.25 443.50,4.34 443.39,4.25 442.27,3.69 440.97,3.36"/>
    </edge>
    <edge id=":lot_b_w0" function="walkingarea">
        <lane id=":lot_b_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.69" width="4.00" shape="450.00,12.25 457.00,5.25 457.00,3.25 455.53,3.36 454.23,3.69 453.11,4.25 452.16,5.03 451.38,6.03 450.78,7.25 450.35,8.69 450.09,10.36"/>
    </edge>
    <edge id=":lot_b_w1" function="walkingarea">
        <lane id=":lot_b_w1_0" index="0" allow="pedestrian" speed="2.78" length="11.09" width="4.00" shape="453.00,-3.25 457.00,-3.25 457.00,-5.25 439.50,-5.25 439.50,-3.25 443.50,-3.25"/>
    </edge>
    <edge id=":lot_b_w2" function="walkingarea">
        <lane id=":lot_b_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.69" width="4.00" shape="439.50,3.25 439.50,5.25 446.50,12.25 446.41,10.36 446.15,8.69 445.72,7.25 445.12,6.03 444.34,5.03 443.39,4.25 442.27,3.69 440.97,3.36"/>
    </edge>
    <edge id=":ma_0" function="internal">
        <lane id=":ma_0_0" index="0" disallow="pedestrian" speed="8.33" length="18.71" width="2.80" shape="279.80,432.08 278.65,427.24 276.29,423.56 272.71,421.04 267.92,419.69"/>
    </edge>
    <edge id=":ma_1" function="internal">
        <lane id=":ma_1_0" index="0" disallow="pedestrian" speed="8.33" length="24.84" width="2.80" shape="279.80,432.08 279.25,425.41 279.09,419.69 279.29,413.97 279.86,407.30"/>
    </edge>
    <edge id=":ma_2" function="internal">
        <lane id=":ma_2_0" index="0" disallow="pedestrian" speed="8.33" length="21.96" width="2.80" shape="279.80,432.08 280.09,426.17 282.31,421.83 286.46,419.06 292.52,417.86"/>
    </edge>
    <edge id=":ma_3" function="internal">
        <lane id=":ma_3_0" index="0" disallow="pedestrian" speed="8.33" length="17.31" width="2.80" shape="292.69,420.66 287.88,421.60 284.59,423.77 282.83,427.17 282.59,431.80"/>
    </edge>
    <edge id=":ma_4" function="internal">
        <lane id=":ma_4_0" index="0" disallow="pedestrian" speed="8.33" length="24.85" width="2.80" shape="292.69,420.66 286.00,420.95 280.27,420.92 274.56,420.52 267.92,419.69"/>
    </edge>
    <edge id=":ma_5" function="internal">
        <lane id=":ma_5_0" index="0" disallow="pedestrian" speed="8.33" length="21.98" width="2.80" shape="292.69,420.66 286.55,420.13 282.36,417.73 280.13,413.45 279.86,407.30"/>
    </edge>
    <edge id=":ma_6" function="internal">
        <lane id=":ma_6_0" index="0" disallow="pedestrian" speed="8.20" length="16.92" width="2.80" shape="282.65,407.57 282.86,412.32 284.57,415.61 287.79,417.46 292.52,417.86"/>
    </edge>
    <edge id=":ma_7" function="internal">
        <lane id=":ma_7_0" index="0" disallow="pedestrian" speed="8.33" length="24.28" width="2.80" shape="282.65,407.57 282.08,414.16 281.87,419.69 282.04,425.22 282.59,431.80"/>
    </edge>
    <edge id=":ma_8" function="internal">
        <lane id=":ma_8_0" index="0" disallow="pedestrian" speed="8.33" length="21.96" width="2.80" shape="282.65,407.57 281.20,413.59 278.27,417.61 273.84,419.64 267.92,419.69"/>
    </edge>
    <edge id=":ma_9" function="internal">
        <lane id=":ma_9_0" index="0" disallow="pedestrian" speed="8.33" length="17.31" width="2.80" shape="268.31,416.92 272.95,416.87 276.42,415.26 278.72,412.06 279.86,407.30"/>
    </edge>
    <edge id=":ma_10" function="internal">
        <lane id=":ma_10_0" index="0" disallow="pedestrian" speed="8.33" length="24.29" width="2.80" shape="268.31,416.92 274.87,417.74 280.39,418.14 285.92,418.16 292.52,417.86"/>
    </edge>
    <edge id=":ma_11" function="internal">
        <lane id=":ma_11_0" index="0" disallow="pedestrian" speed="8.33" length="22.47" width="2.80" shape="268.31,416.92 274.07,418.54 278.37,421.56 281.21,425.98 282.59,431.80"/>
    </edge>
    <edge id=":ma_c0" function="crossing" crossingEdges="ma_nm nm_ma">
        <lane id=":ma_c0_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="283.78,429.67 278.21,430.23" outlineShape="283.98,431.66 278.41,432.22 278.08,430.15 277.54,428.30 284.24,427.62 284.10,428.06 283.91,429.76"/>
    </edge>
    <edge id=":ma_c1" function="crossing" crossingEdges="ma_mb mb_ma">
        <lane id=":ma_c1_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="290.45,416.58 290.77,422.17" outlineShape="292.44,416.46 292.77,422.05 292.78,422.15 292.77,422.05 290.75,422.28 288.99,422.72 288.81,422.80 288.41,416.09 288.80,416.22 290.50,416.46"/>
    </edge>
    <edge id=":ma_c2" function="crossing" crossingEdges="ma_sq sq_ma">
        <lane id=":ma_c2_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="278.27,409.15 283.84,409.70" outlineShape="278.47,407.16 284.04,407.71 284.14,407.72 284.04,407.71 283.96,409.66 284.14,411.36 284.25,411.75 277.56,411.08 277.64,410.91 278.16,409.17"/>
    </edge>
    <edge id=":ma_c3" function="crossing" crossingEdges="ma_w1 w1_ma">
        <lane id=":ma_c3_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="269.70,421.36 270.49,415.81" outlineShape="267.72,421.07 268.51,415.53 268.52,415.43 268.51,415.53 270.41,415.68 272.11,415.56 272.56,415.44 271.61,422.11 269.77,421.49"/>
    </edge>
    <edge id=":ma_w0" function="walkingarea">
        <lane id=":ma_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.63" width="4.00" shape="267.72,421.07 267.43,423.05 276.42,432.42 278.41,432.22 278.08,430.15 277.54,428.30 276.79,426.64 275.81,425.20 274.63,423.96 273.22,422.93 271.60,422.10 269.77,421.49"/>
    </edge>
    <edge id=":ma_w1" function="walkingarea">
        <lane id=":ma_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.09" width="4.00" shape="283.98,431.66 285.97,431.46 292.89,424.05 292.77,422.05 290.75,422.28 288.99,422.72 287.49,423.37 286.25,424.23 285.27,425.30 284.56,426.58 284.10,428.06 283.91,429.76"/>
    </edge>
    <edge id=":ma_w2" function="walkingarea">
        <lane id=":ma_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.54" width="4.00" shape="292.44,416.46 292.32,414.47 286.03,407.91 284.04,407.71 283.96,409.66 284.14,411.36 284.56,412.82 285.24,414.03 286.18,415.01 287.36,415.73 288.80,416.22 290.50,416.46"/>
    </edge>
    <edge id=":ma_w3" function="walkingarea">
        <lane id=":ma_w3_0" index="0" allow="pedestrian" speed="2.78" length="8.09" width="4.00" shape="278.47,407.16 276.48,406.96 268.79,413.55 268.51,415.53 270.41,415.68 272.11,415.56 273.61,415.17 274.92,414.51 276.03,413.58 276.93,412.38 277.64,410.91 278.16,409.17"/>
    </edge>
    <edge id=":mb_0" function="internal">
        <lane id=":mb_0_0" index="0" disallow="pedestrian" speed="8.33" length="19.46" width="2.80" shape="462.30,401.40 456.53,401.36 452.56,401.40 448.63,401.76 442.94,402.67"/>
    </edge>
    <edge id=":mb_1" function="internal">
        <lane id=":mb_1_0" index="0" allow="bicycle" speed="6.95" length="7.55" width="1.60" shape="462.30,400.80 456.62,399.98 455.09,399.01"/>
    </edge>
    <edge id=":mb_6" function="internal">
        <lane id=":mb_6_0" index="0" allow="bicycle" speed="6.95" length="13.12" width="1.60" shape="455.09,399.01 452.74,397.52 450.68,393.42 450.43,387.68"/>
    </edge>
    <edge id=":mb_2" function="internal">
        <lane id=":mb_2_0" index="0" disallow="pedestrian" speed="8.33" length="16.86" width="2.80" shape="452.62,387.90 452.82,392.58 454.50,395.92 457.66,397.93 462.30,398.60"/>
    </edge>
    <edge id=":mb_3" function="internal">
        <lane id=":mb_3_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="2.80" shape="452.62,387.90 451.51,393.81 449.53,398.24 446.67,401.19 442.94,402.67"/>
    </edge>
    <edge id=":mb_4" function="internal">
        <lane id=":mb_4_0" index="0" allow="bicycle" speed="6.95" length="11.26" width="1.60" shape="442.35,399.32 445.49,398.13 447.89,395.79 449.53,392.30 449.67,391.62"/>
    </edge>
    <edge id=":mb_5" function="internal">
        <lane id=":mb_5_0" index="0" disallow="pedestrian" speed="8.33" length="19.95" width="2.80" shape="442.45,399.91 448.29,398.98 452.32,398.61 456.38,398.56 462.30,398.60"/>
    </edge>
    <edge id=":mb_7" function="internal">
        <lane id=":mb_7_0" index="0" allow="bicycle" speed="6.95" length="4.02" width="1.60" shape="449.67,391.62 450.43,387.68"/>
    </edge>
    <edge id=":mb_c0" function="crossing" crossingEdges="mb_e1 e1_mb">
        <lane id=":mb_c0_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="460.30,397.20 460.30,402.80" outlineShape="462.30,397.20 462.30,402.80 462.30,402.90 462.30,402.80 459.43,402.79 458.30,402.78 458.30,396.59 458.71,396.75 460.38,397.09"/>
    </edge>
    <edge id=":mb_c1" function="crossing" crossingEdges="mb_mc mc_mb">
        <lane id=":mb_c1_0" index="0" allow="pedestrian" speed="2.78" length="4.40" width="4.00" shape="449.43,389.59 453.81,390.03" outlineShape="449.63,387.60 454.01,388.04 454.11,388.05 454.01,388.04 453.93,389.96 454.10,391.66 454.22,392.08 448.92,391.55 449.35,389.67"/>
    </edge>
    <edge id=":mb_c2" function="crossing" crossingEdges="mb_ma ma_mb">
        <lane id=":mb_c2_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="445.15,403.70 444.18,398.18" outlineShape="443.18,404.05 442.21,398.53 442.19,398.43 442.21,398.53 443.57,398.17 444.80,397.60 445.90,396.81 447.13,403.40 446.00,403.57"/>
    </edge>
    <edge id=":mb_w0" function="walkingarea">
        <lane id=":mb_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.15" width="4.00" shape="443.18,404.05 443.53,406.02 462.30,404.80 462.30,402.80 459.43,402.79 457.11,402.77 455.18,402.75 453.49,402.77 451.88,402.84 450.20,402.98 448.29,403.22 446.00,403.57"/>
    </edge>
    <edge id=":mb_w1" function="walkingarea">
        <lane id=":mb_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.67" width="4.00" shape="462.30,397.20 462.30,395.20 456.00,388.23 454.01,388.04 453.93,389.96 454.10,391.66 454.52,393.13 455.20,394.37 456.12,395.39 457.29,396.18 458.71,396.75 460.38,397.09"/>
    </edge>
    <edge id=":mb_w2" function="walkingarea">
        <lane id=":mb_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.73" width="4.00" shape="449.63,387.60 441.86,396.56 442.21,398.53 443.57,398.17 444.80,397.60 445.90,396.81 446.86,395.81 447.68,394.60 448.37,393.17 448.93,391.52 449.35,389.67"/>
    </edge>
    <edge id=":mc_0" function="internal">
        <lane id=":mc_0_0" index="0" disallow="pedestrian" speed="8.33" length="14.43" width="2.80" shape="482.57,201.40 477.56,202.08 473.82,204.14 471.36,207.56 471.14,208.42"/>
    </edge>
    <edge id=":mc_1" function="internal">
        <lane id=":mc_1_0" index="0" disallow="pedestrian" speed="8.33" length="23.06" width="2.80" shape="482.57,201.40 476.16,201.43 471.05,201.58 465.95,201.95 459.57,202.64"/>
    </edge>
    <edge id=":mc_2" function="internal">
        <lane id=":mc_2_0" index="0" disallow="pedestrian" speed="8.33" length="3.45" width="2.80" shape="482.57,201.40 479.16,200.91"/>
    </edge>
    <edge id=":mc_12" function="internal">
        <lane id=":mc_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="2.80" shape="471.14,208.42 470.17,212.35"/>
    </edge>
    <edge id=":mc_13" function="internal">
        <lane id=":mc_13_0" index="0" disallow="pedestrian" speed="8.33" length="18.48" width="2.80" shape="479.16,200.91 476.49,200.52 472.45,197.89 470.45,193.50 470.48,187.36"/>
    </edge>
    <edge id=":mc_3" function="internal">
        <lane id=":mc_3_0" index="0" disallow="pedestrian" speed="8.23" length="16.91" width="2.80" shape="473.25,187.77 473.22,192.51 474.77,195.89 477.89,197.92 482.57,198.60"/>
    </edge>
    <edge id=":mc_4" function="internal">
        <lane id=":mc_4_0" index="0" disallow="pedestrian" speed="8.33" length="24.76" width="2.80" shape="473.25,187.77 470.17,212.35"/>
    </edge>
    <edge id=":mc_5" function="internal">
        <lane id=":mc_5_0" index="0" disallow="pedestrian" speed="8.33" length="21.90" width="2.80" shape="473.25,187.77 471.64,193.76 468.82,198.24 464.80,201.19 459.57,202.64"/>
    </edge>
    <edge id=":mc_6" function="internal">
        <lane id=":mc_6_0" index="0" disallow="pedestrian" speed="8.33" length="14.19" width="2.80" shape="459.24,199.86 463.52,198.65 466.82,196.17 469.14,192.41 469.45,191.25"/>
    </edge>
    <edge id=":mc_7" function="internal">
        <lane id=":mc_7_0" index="0" disallow="pedestrian" speed="8.33" length="23.38" width="2.80" shape="459.24,199.86 465.67,199.17 470.88,198.79 476.11,198.63 482.57,198.60"/>
    </edge>
    <edge id=":mc_8" function="internal">
        <lane id=":mc_8_0" index="0" disallow="pedestrian" speed="8.33" length="3.37" width="2.80" shape="459.24,199.86 462.61,200.01"/>
    </edge>
    <edge id=":mc_14" function="internal">
        <lane id=":mc_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.02" width="2.80" shape="469.45,191.25 470.48,187.36"/>
    </edge>
    <edge id=":mc_15" function="internal">
        <lane id=":mc_15_0" index="0" disallow="pedestrian" speed="8.33" length="16.63" width="2.80" shape="462.61,200.01 464.55,200.09 468.14,202.25 470.01,206.34 470.17,212.35"/>
    </edge>
    <edge id=":mc_9" function="internal">
        <lane id=":mc_9_0" index="0" allow="bicycle" speed="6.95" length="14.72" width="1.60" shape="467.98,212.13 467.84,207.82 466.40,204.91 463.66,203.38 459.64,203.23"/>
    </edge>
    <edge id=":mc_10" function="internal">
        <lane id=":mc_10_0" index="0" allow="bicycle" speed="6.95" length="24.93" width="1.60" shape="467.98,212.13 469.89,187.27"/>
    </edge>
    <edge id=":mc_11" function="internal">
        <lane id=":mc_11_0" index="0" allow="bicycle" speed="6.95" length="22.68" width="1.60" shape="467.98,212.13 469.42,205.95 472.34,201.53 476.72,198.88 482.57,198.00"/>
    </edge>
    <edge id=":mc_c0" function="crossing" crossingEdges="mc_e2 e2_mc">
        <lane id=":mc_c0_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="480.57,197.20 480.57,202.80" outlineShape="482.57,197.10 482.57,202.90 480.45,202.92 478.57,203.28 478.57,196.59 478.96,196.74 480.63,197.09"/>
    </edge>
    <edge id=":mc_c1" function="crossing" crossingEdges="mc_s2 s2_mc">
        <lane id=":mc_c1_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="468.80,189.13 474.34,189.96" outlineShape="469.10,187.15 474.63,187.98 474.73,188.00 474.63,187.98 474.46,189.92 474.55,191.62 474.64,192.03 468.14,191.05 468.67,189.33"/>
    </edge>
    <edge id=":mc_c2" function="crossing" crossingEdges="mc_sq sq_mc">
        <lane id=":mc_c2_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="461.72,203.79 461.07,198.23" outlineShape="459.73,204.03 459.08,198.47 460.88,198.13 462.50,197.56 462.97,197.31 463.80,204.33 462.99,204.08 461.48,203.93"/>
    </edge>
    <edge id=":mc_c3" function="crossing" crossingEdges="mc_mb mb_mc">
        <lane id=":mc_c3_0" index="0" allow="pedestrian" speed="2.78" length="4.40" width="4.00" shape="471.76,210.50 467.39,210.06" outlineShape="471.57,212.49 467.19,212.05 467.27,210.17 467.13,208.54 466.99,208.01 472.49,208.56 472.44,208.66 471.89,210.45"/>
    </edge>
    <edge id=":mc_w0" function="walkingarea">
        <lane id=":mc_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.14" width="4.00" shape="471.57,212.49 473.56,212.68 482.57,204.80 482.57,202.80 480.45,202.92 478.56,203.28 476.89,203.88 475.44,204.71 474.22,205.79 473.22,207.10 472.44,208.66 471.89,210.45"/>
    </edge>
    <edge id=":mc_w1" function="walkingarea">
        <lane id=":mc_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.56" width="4.00" shape="482.57,197.20 482.57,195.20 476.61,188.28 474.63,187.98 474.46,189.92 474.55,191.62 474.90,193.10 475.52,194.35 476.40,195.38 477.55,196.18 478.96,196.74 480.63,197.09"/>
    </edge>
    <edge id=":mc_w2" function="walkingarea">
        <lane id=":mc_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.41" width="4.00" shape="469.10,187.15 467.12,186.85 458.85,196.48 459.08,198.47 460.88,198.13 462.50,197.56 463.96,196.77 465.24,195.74 466.35,194.48 467.30,192.99 468.07,191.28 468.67,189.33"/>
    </edge>
    <edge id=":mc_w3" function="walkingarea">
        <lane id=":mc_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.58" width="4.00" shape="459.73,204.03 459.97,206.01 467.19,212.05 467.27,210.17 467.13,208.54 466.76,207.15 466.16,206.02 465.33,205.13 464.27,204.48 462.99,204.08 461.48,203.93"/>
    </edge>
    <edge id=":ne_0" function="internal">
        <lane id=":ne_0_0" index="0" disallow="pedestrian" speed="7.16" length="10.43" width="3.25" shape="681.62,595.17 681.23,597.97 680.05,600.05 678.08,601.40 675.32,602.02"/>
    </edge>
    <edge id=":ne_1" function="internal">
        <lane id=":ne_1_0" index="0" disallow="pedestrian" speed="5.40" length="5.50" width="3.25" shape="675.05,598.78 676.51,598.45 677.54,597.74 678.17,596.65 678.38,595.17"/>
    </edge>
    <edge id=":ne_c0" function="crossing" crossingEdges="ne_e1 e1_ne">
        <lane id=":ne_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="676.75,597.17 683.25,597.17" outlineShape="676.75,595.17 683.25,595.17 684.72,599.17 684.77,599.03 685.13,597.21 685.25,595.17 683.25,595.17 683.25,599.17 676.75,599.17 674.92,597.16 675.30,597.11 675.64,597.01 675.93,596.87 676.18,596.69 676.39,596.47 676.55,596.21 676.66,595.90 676.73,595.56"/>
    </edge>
    <edge id=":ne_w0" function="walkingarea">
        <lane id=":ne_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.61" width="4.00" shape="675.46,603.64 675.62,605.63 677.64,605.35 679.43,604.84 680.97,604.11 682.28,603.17 683.35,602.01 684.18,600.63 684.77,599.03 685.13,597.21 685.25,595.17 683.25,595.17 683.15,596.82 682.87,598.29 682.38,599.59 681.71,600.70 680.84,601.65 679.79,602.41 678.54,603.00 677.09,603.41"/>
    </edge>
    <edge id=":ne_w1" function="walkingarea">
        <lane id=":ne_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.92" width="4.00" shape="676.75,595.17 674.75,595.17 674.92,597.16 675.30,597.11 675.64,597.01 675.93,596.87 676.18,596.69 676.39,596.47 676.55,596.21 676.66,595.90 676.73,595.56"/>
    </edge>
    <edge id=":nm_0" function="internal">
        <lane id=":nm_0_0" index="0" disallow="pedestrian" speed="11.11" length="24.05" width="3.25" shape="311.46,621.34 287.41,621.21"/>
    </edge>
    <edge id=":nm_1" function="internal">
        <lane id=":nm_1_0" index="0" disallow="pedestrian" speed="9.72" length="5.56" width="2.80" shape="311.46,621.34 305.95,620.60"/>
    </edge>
    <edge id=":nm_6" function="internal">
        <lane id=":nm_6_0" index="0" disallow="pedestrian" speed="9.72" length="16.81" width="2.80" shape="305.95,620.60 305.81,620.58 301.57,617.98 298.74,613.54 297.32,607.26"/>
    </edge>
    <edge id=":nm_2" function="internal">
        <lane id=":nm_2_0" index="0" disallow="pedestrian" speed="9.11" length="17.74" width="3.25" shape="300.11,606.99 301.24,611.94 303.49,615.44 306.87,617.49 311.38,618.09"/>
    </edge>
    <edge id=":nm_3" function="internal">
        <lane id=":nm_3_0" index="0" disallow="pedestrian" speed="9.46" length="22.46" width="3.25" shape="300.11,606.99 299.86,613.38 297.67,617.89 293.51,620.49 287.41,621.21"/>
    </edge>
    <edge id=":nm_4" function="internal">
        <lane id=":nm_4_0" index="0" disallow="pedestrian" speed="8.35" length="13.06" width="2.80" shape="287.52,617.96 292.22,617.43 295.42,615.47 297.12,612.08 297.15,611.30"/>
    </edge>
    <edge id=":nm_5" function="internal">
        <lane id=":nm_5_0" index="0" disallow="pedestrian" speed="11.11" length="23.86" width="3.25" shape="287.52,617.96 311.38,618.09"/>
    </edge>
    <edge id=":nm_7" function="internal">
        <lane id=":nm_7_0" index="0" disallow="pedestrian" speed="8.35" length="4.04" width="2.80" shape="297.15,611.30 297.32,607.26"/>
    </edge>
    <edge id=":nm_c0" function="crossing" crossingEdges="nm_ne ne_nm">
        <lane id=":nm_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="309.34,616.52 309.50,623.01" outlineShape="311.34,616.47 311.50,622.96 307.50,623.06 307.32,615.89 307.79,616.07 309.47,616.39"/>
    </edge>
    <edge id=":nm_c1" function="crossing" crossingEdges="nm_ma ma_nm">
        <lane id=":nm_c1_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="296.13,609.39 301.70,608.84" outlineShape="295.93,607.40 301.50,606.85 301.81,608.91 302.32,610.72 295.72,611.45 295.83,611.04 296.01,609.34"/>
    </edge>
    <edge id=":nm_c2" function="crossing" crossingEdges="nm_nw nw_nm">
        <lane id=":nm_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="289.35,622.90 289.57,616.40" outlineShape="287.35,622.83 287.57,616.33 289.51,616.28 291.19,616.00 291.59,615.86 291.35,622.96 287.35,622.83 287.29,624.83 311.55,624.96 311.50,622.96 307.50,623.06 291.35,622.96"/>
    </edge>
    <edge id=":nm_w0" function="walkingarea">
        <lane id=":nm_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.54" width="4.00" shape="291.35,622.96 287.35,622.83 287.29,624.83 311.55,624.96 311.50,622.96 307.50,623.06"/>
    </edge>
    <edge id=":nm_w1" function="walkingarea">
        <lane id=":nm_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.55" width="4.00" shape="311.34,616.47 311.29,614.47 303.49,606.65 301.50,606.85 301.81,608.91 302.32,610.72 303.03,612.29 303.93,613.61 305.02,614.67 306.31,615.50 307.79,616.07 309.47,616.39"/>
    </edge>
    <edge id=":nm_w2" function="walkingarea">
        <lane id=":nm_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.59" width="4.00" shape="295.93,607.40 293.94,607.60 287.64,614.34 287.57,616.33 289.51,616.28 291.19,616.00 292.62,615.48 293.80,614.72 294.73,613.73 295.41,612.50 295.83,611.04 296.01,609.34"/>
    </edge>
    <edge id=":nw_0" function="internal">
        <lane id=":nw_0_0" index="0" disallow="pedestrian" speed="7.16" length="10.31" width="3.25" shape="4.57,602.09 1.86,601.43 -0.08,600.07 -1.24,598.01 -1.62,595.25"/>
    </edge>
    <edge id=":nw_1" function="internal">
        <lane id=":nw_1_0" index="0" disallow="pedestrian" speed="5.40" length="5.43" width="3.25" shape="1.62,595.25 1.83,596.70 2.44,597.79 3.46,598.51 4.89,598.86"/>
    </edge>
    <edge id=":nw_c0" function="crossing" crossingEdges="nw_nm nm_nw">
        <lane id=":nw_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="3.06,597.04 2.41,603.51" outlineShape="5.05,597.24 4.40,603.71 0.28,604.76 0.47,604.85 2.22,605.38 4.21,605.70 4.39,603.81 0.42,603.31 1.07,596.84 3.25,595.25 3.27,595.63 3.34,595.97 3.45,596.27 3.61,596.54 3.81,596.76 4.05,596.94 4.34,597.08 4.67,597.18"/>
    </edge>
    <edge id=":nw_w0" function="walkingarea">
        <lane id=":nw_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.53" width="4.00" shape="-3.25,595.25 -5.25,595.25 -5.13,597.25 -4.78,599.05 -4.20,600.63 -3.38,602.01 -2.33,603.17 -1.05,604.12 0.47,604.85 2.22,605.38 4.21,605.70 4.40,603.71 2.80,603.45 1.38,603.02 0.15,602.43 -0.89,601.66 -1.74,600.72 -2.40,599.61 -2.87,598.33 -3.16,596.87"/>
    </edge>
    <edge id=":nw_w1" function="walkingarea">
        <lane id=":nw_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.91" width="4.00" shape="5.05,597.24 5.25,595.25 3.25,595.25 3.27,595.63 3.34,595.97 3.45,596.27 3.61,596.54 3.81,596.76 4.05,596.94 4.34,597.08 4.67,597.18"/>
    </edge>
    <edge id=":pk_e_0" function="internal">
        <lane id=":pk_e_0_0" index="0" disallow="pedestrian" speed="4.08" length="2.82" width="3.50" shape="446.50,46.25 447.27,46.14 447.81,45.81 448.14,45.27 448.25,44.50"/>
    </edge>
    <edge id=":pk_w_0" function="internal">
        <lane id=":pk_w_0_0" index="0" disallow="pedestrian" speed="4.08" length="2.82" width="3.50" shape="361.75,44.50 361.86,45.27 362.19,45.81 362.73,46.14 363.50,46.25"/>
    </edge>
    <edge id=":s1_0" function="internal">
        <lane id=":s1_0_0" index="0" disallow="pedestrian" speed="9.13" length="17.60" width="3.25" shape="299.76,12.78 298.68,7.90 296.47,4.41 293.13,2.32 288.66,1.62"/>
    </edge>
    <edge id=":s1_1" function="internal">
        <lane id=":s1_1_0" index="0" disallow="pedestrian" speed="9.56" length="22.26" width="3.25" shape="299.76,12.78 300.05,6.48 302.24,1.98 306.32,-0.72 312.30,-1.62"/>
    </edge>
    <edge id=":s1_2" function="internal">
        <lane id=":s1_2_0" index="0" disallow="pedestrian" speed="8.45" length="13.01" width="2.80" shape="312.30,1.62 307.66,2.31 304.49,4.35 302.78,7.76 302.75,8.49"/>
    </edge>
    <edge id=":s1_3" function="internal">
        <lane id=":s1_3_0" index="0" disallow="pedestrian" speed="11.11" length="23.64" width="3.25" shape="312.30,1.62 288.66,1.62"/>
    </edge>
    <edge id=":s1_6" function="internal">
        <lane id=":s1_6_0" index="0" disallow="pedestrian" speed="8.45" length="4.04" width="2.80" shape="302.75,8.49 302.55,12.53"/>
    </edge>
    <edge id=":s1_4" function="internal">
        <lane id=":s1_4_0" index="0" disallow="pedestrian" speed="11.11" length="23.64" width="3.25" shape="288.66,-1.62 312.30,-1.62"/>
    </edge>
    <edge id=":s1_5" function="internal">
        <lane id=":s1_5_0" index="0" disallow="pedestrian" speed="9.72" length="4.71" width="2.80" shape="288.66,-1.62 293.31,-0.89"/>
    </edge>
    <edge id=":s1_7" function="internal">
        <lane id=":s1_7_0" index="0" disallow="pedestrian" speed="9.72" length="17.46" width="2.80" shape="293.31,-0.89 294.25,-0.74 298.43,1.91 301.19,6.34 302.55,12.53"/>
    </edge>
    <edge id=":s1_c0" function="crossing" crossingEdges="s1_sq sq_s1">
        <lane id=":s1_c0_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="303.76,10.41 298.18,10.92" outlineShape="303.94,12.40 298.36,12.91 298.07,10.88 297.58,9.09 297.52,8.97 304.19,8.36 304.06,8.79 303.88,10.48"/>
    </edge>
    <edge id=":s1_c1" function="crossing" crossingEdges="s1_lot_a lot_a_s1">
        <lane id=":s1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="310.30,-3.25 310.30,3.25" outlineShape="312.30,-3.25 312.30,3.25 310.38,3.36 308.71,3.70 308.30,3.86 308.30,-3.25"/>
    </edge>
    <edge id=":s1_c2" function="crossing" crossingEdges="s1_sw sw_s1">
        <lane id=":s1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="290.66,3.25 290.66,-3.25" outlineShape="288.66,3.25 288.66,-3.25 292.66,-3.25 292.66,3.92 292.19,3.73 290.52,3.37"/>
    </edge>
    <edge id=":s1_w0" function="walkingarea">
        <lane id=":s1_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.50" width="4.00" shape="288.66,3.25 288.66,5.25 296.37,13.09 298.36,12.91 298.07,10.88 297.58,9.09 296.89,7.54 296.01,6.23 294.93,5.16 293.66,4.32 292.19,3.73 290.52,3.37"/>
    </edge>
    <edge id=":s1_w1" function="walkingarea">
        <lane id=":s1_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.69" width="4.00" shape="303.94,12.40 305.93,12.22 312.30,5.25 312.30,3.25 310.38,3.36 308.71,3.70 307.28,4.27 306.11,5.06 305.18,6.07 304.50,7.32 304.06,8.79 303.88,10.48"/>
    </edge>
    <edge id=":s1_w2" function="walkingarea">
        <lane id=":s1_w2_0" index="0" allow="pedestrian" speed="2.78" length="15.18" width="4.00" shape="308.30,-3.25 312.30,-3.25 312.30,-5.25 288.66,-5.25 288.66,-3.25 292.66,-3.25"/>
    </edge>
    <edge id=":s2_0" function="internal">
        <lane id=":s2_0_0" index="0" disallow="pedestrian" speed="9.49" length="14.01" width="2.80" shape="511.07,1.62 506.63,2.34 503.22,4.49 500.82,8.08 500.51,9.21"/>
    </edge>
    <edge id=":s2_1" function="internal">
        <lane id=":s2_1_0" index="0" disallow="pedestrian" speed="11.11" length="23.71" width="3.25" shape="511.07,1.62 487.36,1.62"/>
    </edge>
    <edge id=":s2_6" function="internal">
        <lane id=":s2_6_0" index="0" disallow="pedestrian" speed="9.49" length="4.03" width="2.80" shape="500.51,9.21 499.45,13.09"/>
    </edge>
    <edge id=":s2_2" function="internal">
        <lane id=":s2_2_0" index="0" disallow="pedestrian" speed="11.11" length="23.71" width="3.25" shape="487.36,-1.62 511.07,-1.62"/>
    </edge>
    <edge id=":s2_3" function="internal">
        <lane id=":s2_3_0" index="0" disallow="pedestrian" speed="9.46" length="4.94" width="2.80" shape="487.36,-1.62 492.25,-0.89"/>
    </edge>
    <edge id=":s2_7" function="internal">
        <lane id=":s2_7_0" index="0" disallow="pedestrian" speed="9.46" length="17.60" width="2.80" shape="492.25,-0.89 493.48,-0.71 497.53,2.05 499.52,6.65 499.45,13.09"/>
    </edge>
    <edge id=":s2_4" function="internal">
        <lane id=":s2_4_0" index="0" disallow="pedestrian" speed="8.27" length="17.11" width="3.25" shape="496.68,12.68 496.72,7.84 495.18,4.39 492.06,2.32 487.36,1.62"/>
    </edge>
    <edge id=":s2_5" function="internal">
        <lane id=":s2_5_0" index="0" disallow="pedestrian" speed="9.72" length="22.41" width="3.25" shape="496.68,12.68 498.39,6.42 501.35,1.95 505.58,-0.73 511.07,-1.62"/>
    </edge>
    <edge id=":s2_c0" function="crossing" crossingEdges="s2_se se_s2">
        <lane id=":s2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="509.07,-3.25 509.07,3.25" outlineShape="511.07,-3.25 511.07,3.25 509.22,3.37 507.55,3.75 507.07,3.95 507.07,-3.25"/>
    </edge>
    <edge id=":s2_c1" function="crossing" crossingEdges="s2_lot_b lot_b_s2">
        <lane id=":s2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="489.36,3.25 489.36,-3.25" outlineShape="487.36,3.25 487.36,-3.25 491.36,-3.25 491.36,3.86 490.97,3.71 489.30,3.36"/>
    </edge>
    <edge id=":s2_c2" function="crossing" crossingEdges="s2_mc mc_s2">
        <lane id=":s2_c2_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="501.13,11.32 495.59,10.49" outlineShape="500.84,13.30 495.30,12.47 495.20,12.45 495.30,12.47 495.47,10.53 495.38,8.83 495.29,8.42 501.84,9.41 501.26,11.19"/>
    </edge>
    <edge id=":s2_w0" function="walkingarea">
        <lane id=":s2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.92" width="4.00" shape="500.84,13.30 502.81,13.60 511.07,5.25 511.07,3.25 509.22,3.37 507.55,3.75 506.05,4.37 504.74,5.24 503.60,6.35 502.64,7.72 501.86,9.33 501.26,11.19"/>
    </edge>
    <edge id=":s2_w1" function="walkingarea">
        <lane id=":s2_w1_0" index="0" allow="pedestrian" speed="2.78" length="15.22" width="4.00" shape="507.07,-3.25 511.07,-3.25 511.07,-5.25 487.36,-5.25 487.36,-3.25 491.36,-3.25"/>
    </edge>
    <edge id=":s2_w2" function="walkingarea">
        <lane id=":s2_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.56" width="4.00" shape="487.36,3.25 487.36,5.25 493.32,12.17 495.30,12.47 495.47,10.53 495.38,8.83 495.03,7.35 494.41,6.10 493.53,5.07 492.38,4.27 490.97,3.71 489.30,3.36"/>
    </edge>
    <edge id=":se_0" function="internal">
        <lane id=":se_0_0" index="0" disallow="pedestrian" speed="5.39" length="5.85" width="3.25" shape="678.38,5.25 678.15,3.66 677.47,2.53 676.34,1.85 674.75,1.62"/>
    </edge>
    <edge id=":se_1" function="internal">
        <lane id=":se_1_0" index="0" disallow="pedestrian" speed="7.15" length="11.09" width="3.25" shape="674.75,-1.62 677.76,-1.20 679.91,0.09 681.20,2.24 681.62,5.25"/>
    </edge>
    <edge id=":se_c0" function="crossing" crossingEdges="se_e2 e2_se">
        <lane id=":se_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="683.25,3.25 676.75,3.25" outlineShape="683.25,5.25 676.75,5.25 674.75,3.25 674.75,5.25 676.70,5.25 676.75,1.25 683.25,1.25 684.76,1.25 684.73,1.10 684.08,-0.58 683.18,-2.01 682.01,-3.18 680.58,-4.08 678.90,-4.73 676.95,-5.12 674.75,-5.25 674.75,-3.25 676.53,-3.15 678.11,-2.83 679.47,-2.31 680.63,-1.57 681.57,-0.63 682.31,0.53 682.83,1.89 683.15,3.47"/>
    </edge>
    <edge id=":se_w0" function="walkingarea">
        <lane id=":se_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="674.75,3.25 674.75,5.25 676.75,5.25 676.73,4.83 676.65,4.46 676.53,4.14 676.35,3.87 676.13,3.65 675.86,3.47 675.54,3.35 675.17,3.27"/>
    </edge>
    <edge id=":se_w1" function="walkingarea">
        <lane id=":se_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.00" width="4.00" shape="683.25,5.25 685.25,5.25 685.12,3.05 684.73,1.10 684.08,-0.58 683.18,-2.01 682.01,-3.18 680.58,-4.08 678.90,-4.73 676.95,-5.12 674.75,-5.25 674.75,-3.25 676.53,-3.15 678.11,-2.83 679.47,-2.31 680.63,-1.57 681.57,-0.63 682.31,0.53 682.83,1.89 683.15,3.47"/>
    </edge>
    <edge id=":sq_0" function="internal">
        <lane id=":sq_0_0" index="0" disallow="pedestrian" speed="8.33" length="19.44" width="2.80" shape="312.99,219.88 307.80,221.17 303.94,223.65 301.40,227.33 300.19,232.21"/>
    </edge>
    <edge id=":sq_1" function="internal">
        <lane id=":sq_1_0" index="0" disallow="pedestrian" speed="8.33" length="25.22" width="2.80" shape="312.99,219.88 306.28,220.59 300.44,221.00 294.58,221.13 287.83,221.00"/>
    </edge>
    <edge id=":sq_2" function="internal">
        <lane id=":sq_2_0" index="0" disallow="pedestrian" speed="8.33" length="22.22" width="2.80" shape="312.99,219.88 306.71,219.72 302.42,217.52 300.10,213.28 299.78,207.01"/>
    </edge>
    <edge id=":sq_3" function="internal">
        <lane id=":sq_3_0" index="0" disallow="pedestrian" speed="8.09" length="16.98" width="2.80" shape="302.56,207.26 302.82,212.06 304.58,215.29 307.87,216.98 312.67,217.10"/>
    </edge>
    <edge id=":sq_4" function="internal">
        <lane id=":sq_4_0" index="0" disallow="pedestrian" speed="8.33" length="25.06" width="2.80" shape="302.56,207.26 300.19,232.21"/>
    </edge>
    <edge id=":sq_5" function="internal">
        <lane id=":sq_5_0" index="0" disallow="pedestrian" speed="8.33" length="22.68" width="2.80" shape="302.56,207.26 301.16,213.44 298.24,217.79 293.79,220.31 287.83,221.00"/>
    </edge>
    <edge id=":sq_6" function="internal">
        <lane id=":sq_6_0" index="0" disallow="pedestrian" speed="8.33" length="18.35" width="2.80" shape="287.92,218.20 292.72,217.63 296.29,215.58 298.64,212.04 299.78,207.01"/>
    </edge>
    <edge id=":sq_7" function="internal">
        <lane id=":sq_7_0" index="0" disallow="pedestrian" speed="8.33" length="24.80" width="2.80" shape="287.92,218.20 294.61,218.33 300.32,218.21 306.02,217.81 312.67,217.10"/>
    </edge>
    <edge id=":sq_8" function="internal">
        <lane id=":sq_8_0" index="0" disallow="pedestrian" speed="8.33" length="21.57" width="2.80" shape="287.92,218.20 293.80,219.24 297.80,221.93 299.93,226.25 300.19,232.21"/>
    </edge>
    <edge id=":sq_9" function="internal">
        <lane id=":sq_9_0" index="0" disallow="pedestrian" speed="8.33" length="16.83" width="2.80" shape="297.40,231.93 297.20,227.28 295.54,223.91 292.41,221.81 287.83,221.00"/>
    </edge>
    <edge id=":sq_10" function="internal">
        <lane id=":sq_10_0" index="0" disallow="pedestrian" speed="8.33" length="25.03" width="2.80" shape="297.40,231.93 299.78,207.01"/>
    </edge>
    <edge id=":sq_11" function="internal">
        <lane id=":sq_11_0" index="0" disallow="pedestrian" speed="8.33" length="23.28" width="2.80" shape="297.40,231.93 298.85,226.06 301.88,221.63 306.48,218.64 312.67,217.10"/>
    </edge>
    <edge id=":sq_c0" function="crossing" crossingEdges="sq_mc mc_sq">
        <lane id=":sq_c0_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="310.52,215.94 311.17,221.51" outlineShape="312.50,215.71 313.16,221.27 310.92,221.65 309.23,222.16 308.46,215.58 308.83,215.68 310.54,215.83"/>
    </edge>
    <edge id=":sq_c1" function="crossing" crossingEdges="sq_s1 s1_sq">
        <lane id=":sq_c1_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="298.20,208.87 303.78,209.38" outlineShape="298.38,206.88 303.96,207.39 303.89,209.35 304.08,211.06 304.20,211.43 297.57,210.82 298.07,209.03"/>
    </edge>
    <edge id=":sq_c2" function="crossing" crossingEdges="sq_w2 w2_sq">
        <lane id=":sq_c2_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="289.78,222.46 289.97,216.86" outlineShape="287.78,222.39 287.97,216.80 287.97,216.70 287.97,216.80 289.97,216.74 291.76,216.42 291.99,216.33 291.76,223.14 291.35,222.96 289.69,222.57"/>
    </edge>
    <edge id=":sq_c3" function="crossing" crossingEdges="sq_ma ma_sq">
        <lane id=":sq_c3_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="301.78,230.36 296.21,229.80" outlineShape="301.58,232.35 296.01,231.79 296.09,229.88 295.92,228.18 295.79,227.75 302.49,228.42 301.92,230.27"/>
    </edge>
    <edge id=":sq_w0" function="walkingarea">
        <lane id=":sq_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.02" width="4.00" shape="301.58,232.35 303.57,232.55 313.39,223.26 313.16,221.27 310.92,221.65 308.92,222.25 307.16,223.06 305.64,224.07 304.35,225.31 303.30,226.75 302.49,228.40 301.92,230.27"/>
    </edge>
    <edge id=":sq_w1" function="walkingarea">
        <lane id=":sq_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.42" width="4.00" shape="312.50,215.71 312.27,213.72 305.95,207.57 303.96,207.39 303.89,209.35 304.08,211.06 304.53,212.50 305.22,213.69 306.17,214.61 307.37,215.28 308.83,215.68 310.54,215.83"/>
    </edge>
    <edge id=":sq_w2" function="walkingarea">
        <lane id=":sq_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.96" width="4.00" shape="298.38,206.88 296.39,206.70 288.04,214.80 287.97,216.80 289.97,216.74 291.76,216.42 293.34,215.84 294.71,215.00 295.87,213.89 296.81,212.53 297.55,210.91 298.07,209.03"/>
    </edge>
    <edge id=":sq_w3" function="walkingarea">
        <lane id=":sq_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.74" width="4.00" shape="287.78,222.39 287.72,224.39 294.02,231.59 296.01,231.79 296.09,229.88 295.92,228.18 295.50,226.71 294.83,225.44 293.92,224.40 292.76,223.57 291.35,222.96 289.69,222.57"/>
    </edge>
    <edge id=":sw_0" function="internal">
        <lane id=":sw_0_0" index="0" disallow="pedestrian" speed="7.15" length="11.09" width="3.25" shape="-1.62,5.25 -1.20,2.24 0.09,0.09 2.24,-1.20 5.25,-1.62"/>
    </edge>
    <edge id=":sw_1" function="internal">
        <lane id=":sw_1_0" index="0" disallow="pedestrian" speed="5.39" length="5.85" width="3.25" shape="5.25,1.62 3.66,1.85 2.53,2.53 1.85,3.66 1.62,5.25"/>
    </edge>
    <edge id=":sw_c0" function="crossing" crossingEdges="sw_w2 w2_sw">
        <lane id=":sw_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="3.25,3.25 -3.25,3.25" outlineShape="3.25,5.25 -3.25,5.25 -4.76,1.25 -5.12,3.05 -5.25,5.25 -3.25,5.25 -3.25,1.25 3.25,1.25 5.25,3.25 4.83,3.27 4.46,3.35 4.14,3.47 3.87,3.65 3.65,3.87 3.47,4.14 3.35,4.46 3.27,4.83"/>
    </edge>
    <edge id=":sw_w0" function="walkingarea">
        <lane id=":sw_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.00" width="4.00" shape="5.25,-3.25 5.25,-5.25 3.05,-5.12 1.10,-4.73 -0.58,-4.08 -2.01,-3.18 -3.18,-2.01 -4.08,-0.58 -4.73,1.10 -5.12,3.05 -5.25,5.25 -3.25,5.25 -3.15,3.47 -2.83,1.89 -2.31,0.53 -1.57,-0.63 -0.63,-1.57 0.53,-2.31 1.89,-2.83 3.47,-3.15"/>
    </edge>
    <edge id=":sw_w1" function="walkingarea">
        <lane id=":sw_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="3.25,5.25 5.25,5.25 5.25,3.25 4.83,3.27 4.46,3.35 4.14,3.47 3.87,3.65 3.65,3.87 3.47,4.14 3.35,4.46 3.27,4.83"/>
    </edge>
    <edge id=":w1_0" function="internal">
        <lane id=":w1_0_0" index="0" disallow="pedestrian" speed="11.11" length="23.60" width="3.25" shape="-1.62,411.80 -1.62,388.20"/>
    </edge>
    <edge id=":w1_1" function="internal">
        <lane id=":w1_1_0" index="0" disallow="pedestrian" speed="9.72" length="4.95" width="2.80" shape="-1.62,411.80 -0.89,406.91"/>
    </edge>
    <edge id=":w1_6" function="internal">
        <lane id=":w1_6_0" index="0" disallow="pedestrian" speed="9.72" length="16.89" width="2.80" shape="-0.89,406.91 -0.76,406.02 1.84,401.90 6.18,399.43 12.25,398.60"/>
    </edge>
    <edge id=":w1_2" function="internal">
        <lane id=":w1_2_0" index="0" disallow="pedestrian" speed="8.67" length="16.95" width="3.25" shape="12.25,401.40 7.60,402.05 4.28,404.00 2.29,407.25 1.62,411.80"/>
    </edge>
    <edge id=":w1_3" function="internal">
        <lane id=":w1_3_0" index="0" disallow="pedestrian" speed="9.72" length="21.84" width="3.25" shape="12.25,401.40 6.18,400.58 1.84,398.10 -0.76,393.98 -1.62,388.20"/>
    </edge>
    <edge id=":w1_4" function="internal">
        <lane id=":w1_4_0" index="0" disallow="pedestrian" speed="8.70" length="12.92" width="2.80" shape="1.62,388.20 2.29,392.75 4.28,396.00 7.60,397.95 8.25,398.04"/>
    </edge>
    <edge id=":w1_5" function="internal">
        <lane id=":w1_5_0" index="0" disallow="pedestrian" speed="11.11" length="23.60" width="3.25" shape="1.62,388.20 1.62,411.80"/>
    </edge>
    <edge id=":w1_7" function="internal">
        <lane id=":w1_7_0" index="0" disallow="pedestrian" speed="8.70" length="4.04" width="2.80" shape="8.25,398.04 12.25,398.60"/>
    </edge>
    <edge id=":w1_c0" function="crossing" crossingEdges="w1_nw nw_w1">
        <lane id=":w1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="3.25,409.80 -3.25,409.80" outlineShape="3.25,411.80 -3.25,411.80 -3.25,407.80 3.87,407.80 3.69,408.24 3.36,409.91"/>
    </edge>
    <edge id=":w1_c1" function="crossing" crossingEdges="w1_ma ma_w1">
        <lane id=":w1_c1_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="10.25,397.20 10.25,402.80" outlineShape="12.25,397.20 12.25,402.80 12.25,402.90 12.25,402.80 10.36,402.91 8.69,403.24 8.25,403.42 8.25,396.58 8.69,396.76 10.36,397.09"/>
    </edge>
    <edge id=":w1_c2" function="crossing" crossingEdges="w1_w2 w2_w1">
        <lane id=":w1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="-3.25,390.20 3.25,390.20" outlineShape="-3.25,388.20 3.25,388.20 3.36,390.09 3.69,391.76 3.87,392.20 -3.25,392.20"/>
    </edge>
    <edge id=":w1_w0" function="walkingarea">
        <lane id=":w1_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.15" width="4.00" shape="-3.25,392.20 -3.25,388.20 -5.25,388.20 -5.25,411.80 -3.25,411.80 -3.25,407.80"/>
    </edge>
    <edge id=":w1_w1" function="walkingarea">
        <lane id=":w1_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="3.25,411.80 5.25,411.80 12.25,404.80 12.25,402.80 10.36,402.91 8.69,403.24 7.25,403.80 6.03,404.58 5.03,405.58 4.25,406.80 3.69,408.24 3.36,409.91"/>
    </edge>
    <edge id=":w1_w2" function="walkingarea">
        <lane id=":w1_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="12.25,397.20 12.25,395.20 5.25,388.20 3.25,388.20 3.36,390.09 3.69,391.76 4.25,393.20 5.03,394.42 6.03,395.42 7.25,396.20 8.69,396.76 10.36,397.09"/>
    </edge>
    <edge id=":w2_0" function="internal">
        <lane id=":w2_0_0" index="0" disallow="pedestrian" speed="11.11" length="23.65" width="3.25" shape="-1.62,212.35 -1.62,188.70"/>
    </edge>
    <edge id=":w2_1" function="internal">
        <lane id=":w2_1_0" index="0" disallow="pedestrian" speed="9.57" length="4.94" width="2.80" shape="-1.62,212.35 -0.89,207.47"/>
    </edge>
    <edge id=":w2_6" function="internal">
        <lane id=":w2_6_0" index="0" disallow="pedestrian" speed="9.57" length="17.36" width="2.80" shape="-0.89,207.47 -0.72,206.35 1.99,202.27 6.51,200.11 12.83,199.88"/>
    </edge>
    <edge id=":w2_2" function="internal">
        <lane id=":w2_2_0" index="0" disallow="pedestrian" speed="8.39" length="17.06" width="3.25" shape="12.55,202.66 7.77,202.86 4.36,204.54 2.31,207.70 1.62,212.35"/>
    </edge>
    <edge id=":w2_3" function="internal">
        <lane id=":w2_3_0" index="0" disallow="pedestrian" speed="9.72" length="22.20" width="3.25" shape="12.55,202.66 6.35,201.26 1.92,198.46 -0.74,194.28 -1.62,188.70"/>
    </edge>
    <edge id=":w2_4" function="internal">
        <lane id=":w2_4_0" index="0" disallow="pedestrian" speed="9.21" length="13.63" width="2.80" shape="1.62,188.70 2.33,193.17 4.43,196.52 7.93,198.76 8.90,198.98"/>
    </edge>
    <edge id=":w2_5" function="internal">
        <lane id=":w2_5_0" index="0" disallow="pedestrian" speed="11.11" length="23.65" width="3.25" shape="1.62,188.70 1.62,212.35"/>
    </edge>
    <edge id=":w2_7" function="internal">
        <lane id=":w2_7_0" index="0" disallow="pedestrian" speed="9.21" length="4.03" width="2.80" shape="8.90,198.98 12.83,199.88"/>
    </edge>
    <edge id=":w2_c0" function="crossing" crossingEdges="w2_w1 w1_w2">
        <lane id=":w2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="3.25,210.35 -3.25,210.35" outlineShape="3.25,212.35 -3.25,212.35 -3.25,208.35 3.86,208.35 3.70,208.76 3.36,210.43"/>
    </edge>
    <edge id=":w2_c1" function="crossing" crossingEdges="w2_sq sq_w2">
        <lane id=":w2_c1_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="10.98,198.28 10.42,203.86" outlineShape="12.97,198.48 12.41,204.06 10.49,203.98 8.79,204.15 8.37,204.27 9.04,197.62 9.13,197.66 10.93,198.17"/>
    </edge>
    <edge id=":w2_c2" function="crossing" crossingEdges="w2_sw sw_w2">
        <lane id=":w2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="-3.25,190.70 3.25,190.70" outlineShape="-3.25,188.70 3.25,188.70 3.37,190.56 3.73,192.23 3.92,192.70 -3.25,192.70"/>
    </edge>
    <edge id=":w2_w0" function="walkingarea">
        <lane id=":w2_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.18" width="4.00" shape="-3.25,192.70 -3.25,188.70 -5.25,188.70 -5.25,212.35 -3.25,212.35 -3.25,208.35"/>
    </edge>
    <edge id=":w2_w1" function="walkingarea">
        <lane id=":w2_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.67" width="4.00" shape="3.25,212.35 5.25,212.35 12.22,206.05 12.41,204.06 10.49,203.98 8.79,204.15 7.32,204.57 6.08,205.24 5.06,206.16 4.27,207.33 3.70,208.76 3.36,210.43"/>
    </edge>
    <edge id=":w2_w2" function="walkingarea">
        <lane id=":w2_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.57" width="4.00" shape="12.97,198.48 13.17,196.49 5.25,188.70 3.25,188.70 3.37,190.56 3.73,192.23 4.33,193.70 5.17,194.98 6.25,196.07 7.57,196.96 9.13,197.66 10.93,198.17"/>
    </edge>

    <edge id="e1_e2" from="e1" to="e2" priority="3" type="main">
        <lane id="e1_e2_0" index="0" allow="pedestrian" speed="11.11" length="176.41" width="2.00" shape="675.75,407.26 675.75,230.85"/>
        <lane id="e1_e2_1" index="1" disallow="pedestrian" speed="11.11" length="176.41" width="3.25" shape="678.38,407.26 678.38,230.85"/>
    </edge>
    <edge id="e1_mb" from="e1" to="mb" priority="2" type="lane" shape="680.00,420.00 564.90,400.82 561.63,400.36 558.34,400.09 555.03,400.00 450.00,400.00">
        <lane id="e1_mb_0" index="0" allow="pedestrian" speed="8.33" length="205.78" width="2.00" shape="666.43,421.59 564.28,404.57 561.21,404.14 558.13,403.89 554.98,403.80 462.30,403.80"/>
        <lane id="e1_mb_1" index="1" disallow="pedestrian" speed="8.33" length="205.78" width="2.80" shape="666.83,419.22 564.67,402.20 561.48,401.75 558.26,401.49 555.01,401.40 462.30,401.40"/>
    </edge>
    <edge id="e1_ne" from="e1" to="ne" priority="3" type="main">
        <lane id="e1_ne_0" index="0" allow="pedestrian" speed="11.11" length="164.18" width="2.00" shape="684.25,430.99 684.25,595.17"/>
        <lane id="e1_ne_1" index="1" disallow="pedestrian" speed="11.11" length="164.18" width="3.25" shape="681.62,430.99 681.62,595.17"/>
    </edge>
    <edge id="e2_e1" from="e2" to="e1" priority="3" type="main">
        <lane id="e2_e1_0" index="0" allow="pedestrian" speed="11.11" length="176.41" width="2.00" shape="684.25,230.85 684.25,407.26"/>
        <lane id="e2_e1_1" index="1" disallow="pedestrian" speed="11.11" length="176.41" width="3.25" shape="681.62,230.85 681.62,407.26"/>
    </edge>
    <edge id="e2_mc" from="e2" to="mc" priority="2" type="lane" shape="680.00,220.00 585.83,201.17 581.93,200.52 578.00,200.13 574.06,200.00 470.00,200.00">
        <lane id="e2_mc_0" index="0" allow="pedestrian" speed="8.33" length="185.54" width="2.00" shape="666.20,221.12 585.14,204.91 581.43,204.29 577.75,203.92 574.00,203.80 482.57,203.80"/>
        <lane id="e2_mc_1" index="1" disallow="pedestrian" speed="8.33" length="185.54" width="2.80" shape="666.67,218.76 585.58,202.55 581.75,201.91 577.91,201.53 574.04,201.40 482.57,201.40"/>
    </edge>
    <edge id="e2_se" from="e2" to="se" priority="3" type="main">
        <lane id="e2_se_0" index="0" allow="pedestrian" speed="11.11" length="201.81" width="2.00" shape="675.75,207.06 675.75,5.25"/>
        <lane id="e2_se_1" index="1" disallow="pedestrian" speed="11.11" length="201.81" width="3.25" shape="678.38,207.06 678.38,5.25"/>
    </edge>
    <edge id="lot_a_lot_b" from="lot_a" to="lot_b" priority="3" type="main">
        <lane id="lot_a_lot_b_0" index="0" allow="pedestrian" speed="11.11" length="69.00" width="2.00" shape="370.50,-4.25 439.50,-4.25"/>
        <lane id="lot_a_lot_b_1" index="1" disallow="pedestrian" speed="11.11" length="69.00" width="3.25" shape="370.50,-1.62 439.50,-1.62"/>
    </edge>
    <edge id="lot_a_pk_w" from="lot_a" to="pk_w" priority="1" type="aisle">
        <lane id="lot_a_pk_w_0" index="0" disallow="pedestrian" speed="5.56" length="32.25" width="3.50" shape="361.75,12.25 361.75,44.50"/>
    </edge>
    <edge id="lot_a_s1" from="lot_a" to="s1" priority="3" type="main">
        <lane id="lot_a_s1_0" index="0" allow="pedestrian" speed="11.11" length="40.70" width="2.00" shape="353.00,4.25 312.30,4.25"/>
        <lane id="lot_a_s1_1" index="1" disallow="pedestrian" speed="11.11" length="40.70" width="3.25" shape="353.00,1.62 312.30,1.62"/>
    </edge>
    <edge id="lot_b_lot_a" from="lot_b" to="lot_a" priority="3" type="main">
        <lane id="lot_b_lot_a_0" index="0" allow="pedestrian" speed="11.11" length="69.00" width="2.00" shape="439.50,4.25 370.50,4.25"/>
        <lane id="lot_b_lot_a_1" index="1" disallow="pedestrian" speed="11.11" length="69.00" width="3.25" shape="439.50,1.62 370.50,1.62"/>
    </edge>
    <edge id="lot_b_s2" from="lot_b" to="s2" priority="3" type="main">
        <lane id="lot_b_s2_0" index="0" allow="pedestrian" speed="11.11" length="30.36" width="2.00" shape="457.00,-4.25 487.36,-4.25"/>
        <lane id="lot_b_s2_1" index="1" disallow="pedestrian" speed="11.11" length="30.36" width="3.25" shape="457.00,-1.62 487.36,-1.62"/>
    </edge>
    <edge id="ma_mb" from="ma" to="mb" priority="2" type="lane" shape="280.00,420.00 361.52,415.20 364.99,414.90 368.43,414.39 450.00,400.00">
        <lane id="ma_mb_0" index="0" allow="pedestrian" speed="8.33" length="151.10" width="2.00" shape="292.38,415.46 361.29,411.41 364.55,411.12 367.82,410.64 442.03,397.55"/>
        <lane id="ma_mb_1" index="1" disallow="pedestrian" speed="8.33" length="151.10" width="2.80" shape="292.52,417.86 361.44,413.80 364.83,413.51 368.21,413.01 442.45,399.91"/>
    </edge>
    <edge id="ma_nm" from="ma" to="nm" priority="1" type="alley" shape="280.00,420.00 290.00,520.00 300.00,620.00">
        <lane id="ma_nm_0" index="0" allow="pedestrian" speed="8.33" length="176.06" width="2.00" shape="284.98,431.56 293.78,519.62 302.49,606.75"/>
        <lane id="ma_nm_1" index="1" disallow="pedestrian" speed="8.33" length="176.06" width="2.80" shape="282.59,431.80 291.39,519.86 300.11,606.99"/>
    </edge>
    <edge id="ma_sq" from="ma" to="sq" priority="1" type="alley" shape="280.00,420.00 290.00,320.00 300.00,220.00">
        <lane id="ma_sq_0" index="0" allow="pedestrian" speed="8.33" length="176.24" width="2.00" shape="277.48,407.06 286.22,319.62 295.01,231.69"/>
        <lane id="ma_sq_1" index="1" disallow="pedestrian" speed="8.33" length="176.24" width="2.80" shape="279.86,407.30 288.61,319.86 297.40,231.93"/>
    </edge>
    <edge id="ma_w1" from="ma" to="w1" priority="2" type="lane" shape="280.00,420.00 144.22,400.60 141.40,400.27 138.57,400.07 135.74,400.00 0.00,400.00">
        <lane id="ma_w1_0" index="0" allow="pedestrian" speed="8.33" length="256.78" width="2.00" shape="267.58,422.06 143.68,404.36 141.05,404.05 138.39,403.87 135.69,403.80 12.25,403.80"/>
        <lane id="ma_w1_1" index="1" disallow="pedestrian" speed="8.33" length="256.78" width="2.80" shape="267.92,419.69 144.02,401.99 141.27,401.66 138.50,401.47 135.72,401.40 12.25,401.40"/>
    </edge>
    <edge id="mb_e1" from="mb" to="e1" priority="2" type="lane" shape="450.00,400.00 555.03,400.00 558.34,400.09 561.63,400.36 564.90,400.82 680.00,420.00">
        <lane id="mb_e1_0" index="0" allow="pedestrian" speed="8.33" length="206.63" width="2.00" shape="462.30,396.20 555.03,396.20 558.55,396.29 562.05,396.58 565.48,397.06 667.68,414.09"/>
        <lane id="mb_e1_1" index="1" disallow="pedestrian" speed="8.33" length="206.63" width="2.80" shape="462.30,398.60 555.03,398.60 558.42,398.69 561.78,398.97 565.11,399.44 667.29,416.46"/>
    </edge>
    <edge id="mb_ma" from="mb" to="ma" priority="2" type="lane" shape="450.00,400.00 368.43,414.39 364.99,414.90 361.52,415.20 280.00,420.00">
        <lane id="mb_ma_0" index="0" allow="pedestrian" speed="8.33" length="151.70" width="2.00" shape="443.35,405.03 369.09,418.13 365.43,418.68 361.80,418.99 292.83,423.05"/>
        <lane id="mb_ma_1" index="1" disallow="pedestrian" speed="8.33" length="151.70" width="2.80" shape="442.94,402.67 368.67,415.77 365.15,416.29 361.62,416.60 292.69,420.66"/>
    </edge>
    <edge id="mb_mc" from="mb" to="mc" priority="1" type="cycleway">
        <lane id="mb_mc_0" index="0" allow="bicycle" speed="5.56" length="176.43" width="1.60" shape="450.43,387.68 467.98,212.13"/>
    </edge>
    <edge id="mc_e2" from="mc" to="e2" priority="2" type="lane" shape="470.00,200.00 574.06,200.00 578.00,200.13 581.93,200.52 585.83,201.17 680.00,220.00">
        <lane id="mc_e2_0" index="0" allow="pedestrian" speed="8.33" length="186.57" width="2.00" shape="482.57,196.20 574.12,196.20 578.25,196.34 582.43,196.75 586.52,197.43 667.69,213.66"/>
        <lane id="mc_e2_1" index="1" disallow="pedestrian" speed="8.33" length="186.57" width="2.80" shape="482.57,198.60 574.08,198.60 578.09,198.73 582.11,199.13 586.08,199.79 667.22,216.02"/>
    </edge>
    <edge id="mc_mb" from="mc" to="mb" priority="1" type="alley">
        <lane id="mc_mb_0" index="0" allow="pedestrian" speed="8.33" length="176.43" width="2.00" shape="472.56,212.58 455.01,388.14"/>
        <lane id="mc_mb_1" index="1" disallow="pedestrian" speed="8.33" length="176.43" width="2.80" shape="470.17,212.35 452.62,387.90"/>
    </edge>
    <edge id="mc_s2" from="mc" to="s2" priority="1" type="alley">
        <lane id="mc_s2_0" index="0" allow="pedestrian" speed="8.33" length="176.64" width="2.00" shape="468.11,187.00 494.31,12.32"/>
        <lane id="mc_s2_1" index="1" disallow="pedestrian" speed="8.33" length="176.64" width="2.80" shape="470.48,187.36 496.68,12.68"/>
    </edge>
    <edge id="mc_sq" from="mc" to="sq" priority="2" type="lane">
        <lane id="mc_sq_0" index="0" allow="pedestrian" speed="8.33" length="147.59" width="2.00" shape="459.85,205.02 313.27,222.26"/>
        <lane id="mc_sq_1" index="1" disallow="pedestrian" speed="8.33" length="147.59" width="2.80" shape="459.57,202.64 312.99,219.88"/>
    </edge>
    <edge id="ne_e1" from="ne" to="e1" priority="3" type="main">
        <lane id="ne_e1_0" index="0" allow="pedestrian" speed="11.11" length="164.18" width="2.00" shape="675.75,595.17 675.75,430.99"/>
        <lane id="ne_e1_1" index="1" disallow="pedestrian" speed="11.11" length="164.18" width="3.25" shape="678.38,595.17 678.38,430.99"/>
    </edge>
    <edge id="ne_nm" from="ne" to="nm" priority="3" type="main" shape="680.00,600.00 501.74,614.86 500.00,614.97 498.26,615.04 300.00,620.00">
        <lane id="ne_nm_0" index="0" allow="pedestrian" speed="11.11" length="364.60" width="2.00" shape="675.54,604.64 502.09,619.10 500.22,619.21 498.40,619.29 311.52,623.96"/>
        <lane id="ne_nm_1" index="1" disallow="pedestrian" speed="11.11" length="364.60" width="3.25" shape="675.32,602.02 501.87,616.48 500.08,616.59 498.31,616.66 311.46,621.34"/>
    </edge>
    <edge id="nm_ma" from="nm" to="ma" priority="1" type="alley" shape="300.00,620.00 290.00,520.00 280.00,420.00">
        <lane id="nm_ma_0" index="0" allow="pedestrian" speed="8.33" length="176.06" width="2.00" shape="294.93,607.50 286.22,520.38 277.41,432.32"/>
        <lane id="nm_ma_1" index="1" disallow="pedestrian" speed="8.33" length="176.06" width="2.80" shape="297.32,607.26 288.61,520.14 279.80,432.08"/>
    </edge>
    <edge id="nm_ne" from="nm" to="ne" priority="3" type="main" shape="300.00,620.00 498.26,615.04 500.00,614.97 501.74,614.86 680.00,600.00">
        <lane id="nm_ne_0" index="0" allow="pedestrian" speed="11.11" length="364.26" width="2.00" shape="311.31,615.47 498.15,610.79 499.78,610.73 501.43,610.62 674.83,596.17"/>
        <lane id="nm_ne_1" index="1" disallow="pedestrian" speed="11.11" length="364.26" width="3.25" shape="311.38,618.09 498.22,613.42 499.92,613.35 501.62,613.24 675.05,598.78"/>
    </edge>
    <edge id="nm_nw" from="nm" to="nw" priority="3" type="main" shape="300.00,620.00 151.99,615.07 150.00,614.97 148.02,614.80 0.00,600.00">
        <lane id="nm_nw_0" index="0" allow="pedestrian" speed="11.11" length="283.73" width="2.00" shape="287.32,623.83 151.85,619.32 149.71,619.21 147.63,619.03 4.30,604.70"/>
        <lane id="nm_nw_1" index="1" disallow="pedestrian" speed="11.11" length="283.73" width="3.25" shape="287.41,621.21 151.94,616.69 149.89,616.59 147.87,616.42 4.57,602.09"/>
    </edge>
    <edge id="nw_nm" from="nw" to="nm" priority="3" type="main" shape="0.00,600.00 148.02,614.80 150.00,614.97 151.99,615.07 300.00,620.00">
        <lane id="nw_nm_0" index="0" allow="pedestrian" speed="11.11" length="283.34" width="2.00" shape="5.15,596.24 148.44,610.57 150.29,610.73 152.17,610.82 287.60,615.33"/>
        <lane id="nw_nm_1" index="1" disallow="pedestrian" speed="11.11" length="283.34" width="3.25" shape="4.89,598.86 148.18,613.18 150.11,613.35 152.06,613.45 287.52,617.96"/>
    </edge>
    <edge id="nw_w1" from="nw" to="w1" priority="3" type="main">
        <lane id="nw_w1_0" index="0" allow="pedestrian" speed="11.11" length="183.45" width="2.00" shape="-4.25,595.25 -4.25,411.80"/>
        <lane id="nw_w1_1" index="1" disallow="pedestrian" speed="11.11" length="183.45" width="3.25" shape="-1.62,595.25 -1.62,411.80"/>
    </edge>
    <edge id="pk_e_lot_b" from="pk_e" to="lot_b" priority="1" type="aisle">
        <lane id="pk_e_lot_b_0" index="0" disallow="pedestrian" speed="5.56" length="32.25" width="3.50" shape="448.25,44.50 448.25,12.25"/>
    </edge>
    <edge id="pk_w_pk_e" from="pk_w" to="pk_e" priority="1" type="aisle">
        <lane id="pk_w_pk_e_0" index="0" disallow="pedestrian" speed="5.56" length="83.00" width="3.50" shape="363.50,46.25 446.50,46.25"/>
    </edge>
    <edge id="s1_lot_a" from="s1" to="lot_a" priority="3" type="main">
        <lane id="s1_lot_a_0" index="0" allow="pedestrian" speed="11.11" length="40.70" width="2.00" shape="312.30,-4.25 353.00,-4.25"/>
        <lane id="s1_lot_a_1" index="1" disallow="pedestrian" speed="11.11" length="40.70" width="3.25" shape="312.30,-1.62 353.00,-1.62"/>
    </edge>
    <edge id="s1_sq" from="s1" to="sq" priority="1" type="alley" shape="300.00,0.00 309.51,104.57 309.73,108.19 309.73,111.81 309.51,115.43 300.00,220.00">
        <lane id="s1_sq_0" index="0" allow="pedestrian" speed="8.33" length="195.72" width="2.00" shape="304.94,12.31 313.30,104.28 313.53,108.07 313.53,111.93 313.30,115.72 304.95,207.48"/>
        <lane id="s1_sq_1" index="1" disallow="pedestrian" speed="8.33" length="195.72" width="2.80" shape="302.55,12.53 310.91,104.46 311.13,108.15 311.13,111.85 310.91,115.54 302.56,207.26"/>
    </edge>
    <edge id="s1_sw" from="s1" to="sw" priority="3" type="main">
        <lane id="s1_sw_0" index="0" allow="pedestrian" speed="11.11" length="283.41" width="2.00" shape="288.66,4.25 5.25,4.25"/>
        <lane id="s1_sw_1" index="1" disallow="pedestrian" speed="11.11" length="283.41" width="3.25" shape="288.66,1.62 5.25,1.62"/>
    </edge>
    <edge id="s2_lot_b" from="s2" to="lot_b" priority="3" type="main">
        <lane id="s2_lot_b_0" index="0" allow="pedestrian" speed="11.11" length="30.36" width="2.00" shape="487.36,4.25 457.00,4.25"/>
        <lane id="s2_lot_b_1" index="1" disallow="pedestrian" speed="11.11" length="30.36" width="3.25" shape="487.36,1.62 457.00,1.62"/>
    </edge>
    <edge id="s2_mc" from="s2" to="mc" priority="1" type="alley">
        <lane id="s2_mc_0" index="0" allow="pedestrian" speed="8.33" length="176.64" width="2.00" shape="501.83,13.45 475.62,188.13"/>
        <lane id="s2_mc_1" index="1" disallow="pedestrian" speed="8.33" length="176.64" width="2.80" shape="499.45,13.09 473.25,187.77"/>
    </edge>
    <edge id="s2_se" from="s2" to="se" priority="3" type="main">
        <lane id="s2_se_0" index="0" allow="pedestrian" speed="11.11" length="163.68" width="2.00" shape="511.07,-4.25 674.75,-4.25"/>
        <lane id="s2_se_1" index="1" disallow="pedestrian" speed="11.11" length="163.68" width="3.25" shape="511.07,-1.62 674.75,-1.62"/>
    </edge>
    <edge id="se_e2" from="se" to="e2" priority="3" type="main">
        <lane id="se_e2_0" index="0" allow="pedestrian" speed="11.11" length="201.81" width="2.00" shape="684.25,5.25 684.25,207.06"/>
        <lane id="se_e2_1" index="1" disallow="pedestrian" speed="11.11" length="201.81" width="3.25" shape="681.62,5.25 681.62,207.06"/>
    </edge>
    <edge id="se_s2" from="se" to="s2" priority="3" type="main">
        <lane id="se_s2_0" index="0" allow="pedestrian" speed="11.11" length="163.68" width="2.00" shape="674.75,4.25 511.07,4.25"/>
        <lane id="se_s2_1" index="1" disallow="pedestrian" speed="11.11" length="163.68" width="3.25" shape="674.75,1.62 511.07,1.62"/>
    </edge>
    <edge id="sq_ma" from="sq" to="ma" priority="1" type="alley" shape="300.00,220.00 290.00,320.00 280.00,420.00">
        <lane id="sq_ma_0" index="0" allow="pedestrian" speed="8.33" length="176.24" width="2.00" shape="302.57,232.45 293.78,320.38 285.04,407.81"/>
        <lane id="sq_ma_1" index="1" disallow="pedestrian" speed="8.33" length="176.24" width="2.80" shape="300.19,232.21 291.39,320.14 282.65,407.57"/>
    </edge>
    <edge id="sq_mc" from="sq" to="mc" priority="2" type="lane">
        <lane id="sq_mc_0" index="0" allow="pedestrian" speed="8.33" length="147.59" width="2.00" shape="312.39,214.72 458.96,197.47"/>
        <lane id="sq_mc_1" index="1" disallow="pedestrian" speed="8.33" length="147.59" width="2.80" shape="312.67,217.10 459.24,199.86"/>
    </edge>
    <edge id="sq_s1" from="sq" to="s1" priority="1" type="alley" shape="300.00,220.00 309.51,115.43 309.73,111.81 309.73,108.19 309.51,104.57 300.00,0.00">
        <lane id="sq_s1_0" index="0" allow="pedestrian" speed="8.33" length="194.78" width="2.00" shape="297.39,206.79 305.72,115.14 305.93,111.69 305.93,108.31 305.72,104.86 297.37,13.00"/>
        <lane id="sq_s1_1" index="1" disallow="pedestrian" speed="8.33" length="194.78" width="2.80" shape="299.78,207.01 308.11,115.32 308.33,111.77 308.33,108.23 308.11,104.68 299.76,12.78"/>
    </edge>
    <edge id="sq_w2" from="sq" to="w2" priority="2" type="lane" shape="300.00,220.00 151.99,215.07 150.00,214.97 148.02,214.80 0.00,200.00">
        <lane id="sq_w2_0" index="0" allow="pedestrian" speed="8.33" length="276.12" width="2.00" shape="287.75,223.39 151.86,218.87 149.74,218.76 147.67,218.58 12.31,205.05"/>
        <lane id="sq_w2_1" index="1" disallow="pedestrian" speed="8.33" length="276.12" width="2.80" shape="287.83,221.00 151.94,216.47 149.91,216.37 147.89,216.19 12.55,202.66"/>
    </edge>
    <edge id="sw_s1" from="sw" to="s1" priority="3" type="main">
        <lane id="sw_s1_0" index="0" allow="pedestrian" speed="11.11" length="283.41" width="2.00" shape="5.25,-4.25 288.66,-4.25"/>
        <lane id="sw_s1_1" index="1" disallow="pedestrian" speed="11.11" length="283.41" width="3.25" shape="5.25,-1.62 288.66,-1.62"/>
    </edge>
    <edge id="sw_w2" from="sw" to="w2" priority="3" type="main">
        <lane id="sw_w2_0" index="0" allow="pedestrian" speed="11.11" length="183.45" width="2.00" shape="4.25,5.25 4.25,188.70"/>
        <lane id="sw_w2_1" index="1" disallow="pedestrian" speed="11.11" length="183.45" width="3.25" shape="1.62,5.25 1.62,188.70"/>
    </edge>
    <edge id="w1_ma" from="w1" to="ma" priority="2" type="lane" shape="0.00,400.00 135.74,400.00 138.57,400.07 141.40,400.27 144.22,400.60 280.00,420.00">
        <lane id="w1_ma_0" index="0" allow="pedestrian" speed="8.33" length="257.52" width="2.00" shape="12.25,396.20 135.74,396.20 138.75,396.27 141.75,396.49 144.71,396.83 268.65,414.54"/>
        <lane id="w1_ma_1" index="1" disallow="pedestrian" speed="8.33" length="257.52" width="2.80" shape="12.25,398.60 135.74,398.60 138.64,398.67 141.53,398.88 144.40,399.21 268.31,416.92"/>
    </edge>
    <edge id="w1_nw" from="w1" to="nw" priority="3" type="main">
        <lane id="w1_nw_0" index="0" allow="pedestrian" speed="11.11" length="183.45" width="2.00" shape="4.25,411.80 4.25,595.25"/>
        <lane id="w1_nw_1" index="1" disallow="pedestrian" speed="11.11" length="183.45" width="3.25" shape="1.62,411.80 1.62,595.25"/>
    </edge>
    <edge id="w1_w2" from="w1" to="w2" priority="3" type="main">
        <lane id="w1_w2_0" index="0" allow="pedestrian" speed="11.11" length="175.85" width="2.00" shape="-4.25,388.20 -4.25,212.35"/>
        <lane id="w1_w2_1" index="1" disallow="pedestrian" speed="11.11" length="175.85" width="3.25" shape="-1.62,388.20 -1.62,212.35"/>
    </edge>
    <edge id="w2_sq" from="w2" to="sq" priority="2" type="lane" shape="0.00,200.00 148.02,214.80 150.00,214.97 151.99,215.07 300.00,220.00">
        <lane id="w2_sq_0" index="0" allow="pedestrian" speed="8.33" length="275.77" width="2.00" shape="13.07,197.49 148.40,211.02 150.26,211.18 152.15,211.27 288.00,215.80"/>
        <lane id="w2_sq_1" index="1" disallow="pedestrian" speed="8.33" length="275.77" width="2.80" shape="12.83,199.88 148.16,213.41 150.09,213.57 152.05,213.67 287.92,218.20"/>
    </edge>
    <edge id="w2_sw" from="w2" to="sw" priority="3" type="main">
        <lane id="w2_sw_0" index="0" allow="pedestrian" speed="11.11" length="183.45" width="2.00" shape="-4.25,188.70 -4.25,5.25"/>
        <lane id="w2_sw_1" index="1" disallow="pedestrian" speed="11.11" length="183.45" width="3.25" shape="-1.62,188.70 -1.62,5.25"/>
    </edge>
    <edge id="w2_w1" from="w2" to="w1" priority="3" type="main">
        <lane id="w2_w1_0" index="0" allow="pedestrian" speed="11.11" length="175.85" width="2.00" shape="4.25,212.35 4.25,388.20"/>
        <lane id="w2_w1_1" index="1" disallow="pedestrian" speed="11.11" length="175.85" width="3.25" shape="1.62,212.35 1.62,388.20"/>
    </edge>

    <junction id="e1" type="priority_stop" x="680.00" y="420.00" incLanes="ne_e1_0 ne_e1_1 e2_e1_0 e2_e1_1 mb_e1_0 mb_e1_1 :e1_w1_0 :e1_w2_0 :e1_w0_0" intLanes=":e1_6_0 :e1_1_0 :e1_2_0 :e1_7_0 :e1_4_0 :e1_5_0 :e1_c0_0 :e1_c1_0 :e1_c2_0" shape="674.75,430.99 685.25,430.99 685.25,407.26 674.75,407.26 674.41,409.97 673.98,411.02 673.39,411.87 672.62,412.52 671.68,412.97 670.57,413.22 669.29,413.26 667.85,413.11 666.27,422.58 669.62,423.48 670.98,424.14 672.13,424.94 673.07,425.87 673.81,426.95 674.33,428.16 674.65,429.50" radius="7.00">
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
    <junction id="e2" type="priority_stop" x="680.00" y="220.00" incLanes="e1_e2_0 e1_e2_1 se_e2_0 se_e2_1 mc_e2_0 mc_e2_1 :e2_w1_0 :e2_w2_0 :e2_w0_0" intLanes=":e2_6_0 :e2_1_0 :e2_2_0 :e2_7_0 :e2_4_0 :e2_5_0 :e2_c0_0 :e2_c1_0 :e2_c2_0" shape="674.75,230.85 685.25,230.85 685.25,207.06 674.75,207.06 674.41,209.75 673.99,210.79 673.39,211.62 672.63,212.25 671.70,212.67 670.60,212.88 669.33,212.88 667.89,212.68 666.00,222.10 669.46,223.13 670.86,223.85 672.05,224.69 673.02,225.66 673.78,226.76 674.32,227.99 674.64,229.35" radius="7.00">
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
    <junction id="lot_a" type="priority" x="360.00" y="0.00" incLanes="lot_b_lot_a_0 lot_b_lot_a_1 s1_lot_a_0 s1_lot_a_1 :lot_a_w0_0 :lot_a_w1_0 :lot_a_w2_0" intLanes=":lot_a_4_0 :lot_a_1_0 :lot_a_2_0 :lot_a_5_0 :lot_a_c0_0 :lot_a_c1_0 :lot_a_c2_0" shape="360.00,12.25 363.50,12.25 363.85,9.48 364.28,8.36 364.88,7.41 365.66,6.63 366.61,6.03 367.73,5.60 369.03,5.34 370.50,5.25 370.50,-5.25 353.00,-5.25 353.00,5.25 355.77,5.60 356.89,6.03 357.84,6.63 358.62,7.41 359.22,8.36 359.65,9.48 359.91,10.78" radius="7.00">
        <request index="0" response="0010000" foes="0111000" cont="1"/>
        <request index="1" response="0000000" foes="1101000" cont="0"/>
        <request index="2" response="0000000" foes="1100000" cont="0"/>
        <request index="3" response="0010011" foes="1010011" cont="1"/>
        <request index="4" response="0000000" foes="0001001" cont="0"/>
        <request index="5" response="0000111" foes="0000111" cont="0"/>
        <request index="6" response="0001110" foes="0001110" cont="0"/>
    </junction>
    <junction id="lot_b" type="priority_stop" x="450.00" y="0.00" incLanes="pk_e_lot_b_0 s2_lot_b_0 s2_lot_b_1 lot_a_lot_b_0 lot_a_lot_b_1 :lot_b_w0_0 :lot_b_w1_0 :lot_b_w2_0" intLanes=":lot_b_0_0 :lot_b_1_0 :lot_b_2_0 :lot_b_3_0 :lot_b_c0_0 :lot_b_c1_0 :lot_b_c2_0" shape="446.50,12.25 450.00,12.25 450.35,9.48 450.78,8.36 451.38,7.41 452.16,6.63 453.11,6.03 454.23,5.60 455.53,5.34 457.00,5.25 457.00,-5.25 439.50,-5.25 439.50,5.25 442.27,5.60 443.39,6.03 444.34,6.63 445.12,7.41 445.72,8.36 446.15,9.48 446.41,10.78" radius="7.00">
        <request index="0" response="1000100" foes="1010100" cont="0"/>
        <request index="1" response="0101100" foes="0111100" cont="0"/>
        <request index="2" response="0000000" foes="1100011" cont="0"/>
        <request index="3" response="0000000" foes="1100010" cont="0"/>
        <request index="4" response="0000011" foes="0000011" cont="0"/>
        <request index="5" response="0001100" foes="0001110" cont="0"/>
        <request index="6" response="0001100" foes="0001101" cont="0"/>
    </junction>
    <junction id="ma" type="allway_stop" x="280.00" y="420.00" incLanes="nm_ma_0 nm_ma_1 mb_ma_0 mb_ma_1 sq_ma_0 sq_ma_1 w1_ma_0 w1_ma_1 :ma_w1_0 :ma_w2_0 :ma_w3_0 :ma_w0_0" intLanes=":ma_0_0 :ma_1_0 :ma_2_0 :ma_3_0 :ma_4_0 :ma_5_0 :ma_6_0 :ma_7_0 :ma_8_0 :ma_9_0 :ma_10_0 :ma_11_0 :ma_c0_0 :ma_c1_0 :ma_c2_0 :ma_c3_0" shape="276.42,432.42 285.97,431.46 286.07,428.69 286.43,427.54 286.99,426.56 287.76,425.74 288.74,425.07 289.91,424.57 291.30,424.23 292.89,424.05 292.32,414.47 289.60,414.28 288.52,413.92 287.63,413.37 286.93,412.65 286.42,411.74 286.10,410.64 285.97,409.37 286.03,407.91 276.48,406.96 275.84,409.90 275.29,411.06 274.59,412.00 273.73,412.74 272.73,413.26 271.57,413.57 270.26,413.66 268.79,413.55 267.43,423.05 270.70,423.92 272.06,424.61 273.24,425.48 274.24,426.52 275.06,427.73 275.69,429.12 276.15,430.68" radius="7.00">
        <request index="0"  response="1000000100010000" foes="1001000100010000" cont="0"/>
        <request index="1"  response="0000111100110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010110011110000" foes="0011110011110000" cont="0"/>
        <request index="3"  response="0001100010000000" foes="0011100010000000" cont="0"/>
        <request index="4"  response="0000100110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100011110000110" foes="0110011110000110" cont="0"/>
        <request index="6"  response="0010010000000100" foes="0110010000000100" cont="0"/>
        <request index="7"  response="0000110000111100" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000110000110011" foes="1100110000110011" cont="0"/>
        <request index="9"  response="0100000000100010" foes="1100000000100010" cont="0"/>
        <request index="10" response="0000000111100110" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000110011110" foes="1001000110011110" cont="0"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="mb" type="priority_stop" x="450.00" y="400.00" incLanes="e1_mb_0 e1_mb_1 mc_mb_0 mc_mb_1 ma_mb_0 ma_mb_1 :mb_w1_0 :mb_w2_0 :mb_w0_0" intLanes=":mb_0_0 :mb_6_0 :mb_2_0 :mb_3_0 :mb_7_0 :mb_5_0 :mb_c0_0 :mb_c1_0 :mb_c2_0" shape="462.30,404.80 462.30,395.20 459.57,394.86 458.49,394.43 457.60,393.82 456.90,393.05 456.39,392.10 456.07,390.99 455.94,389.70 456.00,388.23 449.63,387.60 448.98,390.71 448.42,392.03 447.72,393.19 446.85,394.18 445.83,395.02 444.66,395.69 443.34,396.21 441.86,396.56 443.53,406.02 446.30,405.54 448.55,405.20 450.42,404.97 452.07,404.84 453.65,404.77 455.31,404.75 457.21,404.77 459.49,404.79" radius="7.00">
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
    <junction id="mc" type="priority_stop" x="470.00" y="200.00" incLanes="e2_mc_0 e2_mc_1 s2_mc_0 s2_mc_1 sq_mc_0 sq_mc_1 mb_mc_0 :mc_w1_0 :mc_w2_0 :mc_w3_0 :mc_w0_0" intLanes=":mc_12_0 :mc_1_0 :mc_13_0 :mc_3_0 :mc_4_0 :mc_5_0 :mc_14_0 :mc_7_0 :mc_15_0 :mc_9_0 :mc_10_0 :mc_11_0 :mc_c0_0 :mc_c1_0 :mc_c2_0 :mc_c3_0" shape="482.57,204.80 482.57,195.20 479.86,194.86 478.80,194.43 477.94,193.83 477.28,193.06 476.81,192.12 476.55,191.01 476.48,189.73 476.61,188.28 467.12,186.85 466.25,190.37 465.61,191.84 464.83,193.10 463.91,194.17 462.85,195.05 461.66,195.72 460.32,196.20 458.85,196.48 459.97,206.01 463.06,205.99 464.29,206.27 465.30,206.75 466.10,207.42 466.69,208.28 467.07,209.34 467.24,210.60 467.19,212.05 473.56,212.68 474.27,209.57 474.91,208.30 475.73,207.23 476.73,206.36 477.91,205.68 479.28,205.19 480.84,204.90" radius="7.00">
        <request index="0"  response="1000000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0000000000000000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010000011000000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0001000010000000" foes="0011100010000000" cont="0"/>
        <request index="4"  response="0000000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100011110000110" foes="0110011110000110" cont="0"/>
        <request index="6"  response="0010000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0000000000000000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000000000000011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="0100000000000010" foes="1100000000100010" cont="0"/>
        <request index="10" response="0000000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000110011110" foes="1001000110011110" cont="0"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="ne" type="priority" x="680.00" y="600.00" incLanes="e1_ne_0 e1_ne_1 nm_ne_0 nm_ne_1 :ne_w1_0" intLanes=":ne_0_0 :ne_1_0 :ne_c0_0" shape="685.25,595.17 674.75,595.17 675.62,605.63 677.64,605.35 679.43,604.84 680.97,604.11 682.28,603.17 683.35,602.01 684.18,600.63 684.77,599.03 685.13,597.21" radius="6.28">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="nm" type="priority_stop" x="300.00" y="620.00" incLanes="ne_nm_0 ne_nm_1 ma_nm_0 ma_nm_1 nw_nm_0 nw_nm_1 :nm_w1_0 :nm_w2_0 :nm_w0_0" intLanes=":nm_0_0 :nm_6_0 :nm_2_0 :nm_3_0 :nm_7_0 :nm_5_0 :nm_c0_0 :nm_c1_0 :nm_c2_0" shape="311.55,624.96 311.29,614.47 308.48,614.14 307.31,613.68 306.29,613.01 305.42,612.14 304.71,611.07 304.15,609.80 303.74,608.32 303.49,606.65 293.94,607.60 293.87,610.34 293.55,611.45 293.04,612.37 292.34,613.12 291.45,613.69 290.37,614.08 289.10,614.30 287.64,614.34 287.29,624.83" radius="7.00">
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
    <junction id="nw" type="priority" x="0.00" y="600.00" incLanes="nm_nw_0 nm_nw_1 w1_nw_0 w1_nw_1 :nw_w1_0" intLanes=":nw_0_0 :nw_1_0 :nw_c0_0" shape="4.21,605.70 5.25,595.25 -5.25,595.25 -5.13,597.25 -4.78,599.05 -4.20,600.63 -3.38,602.01 -2.33,603.17 -1.05,604.12 0.47,604.85 2.22,605.38" radius="6.14">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="pk_e" type="priority" x="450.00" y="48.00" incLanes="pk_w_pk_e_0" intLanes=":pk_e_0_0" shape="450.00,44.50 446.50,44.50 446.50,48.00 447.88,47.83 448.44,47.61 448.92,47.31 449.31,46.92 449.61,46.44 449.83,45.88 449.96,45.23" radius="9.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="pk_w" type="priority" x="360.00" y="48.00" incLanes="lot_a_pk_w_0" intLanes=":pk_w_0_0" shape="363.50,48.00 363.50,44.50 360.00,44.50 360.17,45.88 360.39,46.44 360.69,46.92 361.08,47.31 361.56,47.61 362.12,47.83 362.77,47.96" radius="9.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="s1" type="priority_stop" x="300.00" y="0.00" incLanes="sq_s1_0 sq_s1_1 lot_a_s1_0 lot_a_s1_1 sw_s1_0 sw_s1_1 :s1_w1_0 :s1_w2_0 :s1_w0_0" intLanes=":s1_0_0 :s1_1_0 :s1_6_0 :s1_3_0 :s1_4_0 :s1_7_0 :s1_c0_0 :s1_c1_0 :s1_c2_0" shape="296.37,13.09 305.93,12.22 306.03,9.47 306.36,8.35 306.88,7.40 307.58,6.63 308.48,6.02 309.56,5.59 310.84,5.34 312.30,5.25 312.30,-5.25 288.66,-5.25 288.66,5.25 291.46,5.64 292.63,6.12 293.64,6.80 294.50,7.67 295.20,8.73 295.74,9.99 296.13,11.45" radius="7.00">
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
    <junction id="s2" type="priority_stop" x="500.00" y="0.00" incLanes="se_s2_0 se_s2_1 lot_b_s2_0 lot_b_s2_1 mc_s2_0 mc_s2_1 :s2_w1_0 :s2_w2_0 :s2_w0_0" intLanes=":s2_6_0 :s2_1_0 :s2_2_0 :s2_7_0 :s2_4_0 :s2_5_0 :s2_c0_0 :s2_c1_0 :s2_c2_0" shape="511.07,5.25 511.07,-5.25 487.36,-5.25 487.36,5.25 490.07,5.59 491.13,6.02 491.99,6.62 492.66,7.39 493.12,8.33 493.38,9.44 493.45,10.72 493.32,12.17 502.81,13.60 503.65,10.30 504.29,8.96 505.06,7.83 505.98,6.90 507.04,6.18 508.24,5.66 509.58,5.35" radius="7.00">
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
    <junction id="se" type="priority" x="680.00" y="0.00" incLanes="e2_se_0 e2_se_1 s2_se_0 s2_se_1 :se_w1_0" intLanes=":se_0_0 :se_1_0 :se_c0_0" shape="674.75,5.25 685.25,5.25 685.12,3.05 684.73,1.10 684.08,-0.58 683.18,-2.01 682.01,-3.18 680.58,-4.08 678.90,-4.73 676.95,-5.12 674.75,-5.25" radius="7.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="sq" type="allway_stop" x="300.00" y="220.00" incLanes="mc_sq_0 mc_sq_1 s1_sq_0 s1_sq_1 w2_sq_0 w2_sq_1 ma_sq_0 ma_sq_1 :sq_w1_0 :sq_w2_0 :sq_w3_0 :sq_w0_0" intLanes=":sq_0_0 :sq_1_0 :sq_2_0 :sq_3_0 :sq_4_0 :sq_5_0 :sq_6_0 :sq_7_0 :sq_8_0 :sq_9_0 :sq_10_0 :sq_11_0 :sq_c0_0 :sq_c1_0 :sq_c2_0 :sq_c3_0" shape="313.39,223.26 312.27,213.72 309.55,213.70 308.48,213.40 307.59,212.91 306.89,212.23 306.37,211.35 306.04,210.28 305.90,209.02 305.95,207.57 296.39,206.70 295.71,209.99 295.12,211.31 294.36,212.42 293.44,213.32 292.34,214.01 291.07,214.49 289.64,214.75 288.04,214.80 287.72,224.39 290.45,224.83 291.53,225.30 292.42,225.93 293.12,226.73 293.63,227.70 293.95,228.83 294.08,230.13 294.02,231.59 303.57,232.55 304.34,229.24 305.03,227.86 305.92,226.65 307.01,225.62 308.30,224.76 309.79,224.08 311.49,223.58" radius="7.00">
        <request index="0"  response="1000000100010000" foes="1001000100010000" cont="0"/>
        <request index="1"  response="0000111100110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010110011110000" foes="0011110011110000" cont="0"/>
        <request index="3"  response="0001100010000000" foes="0011100010000000" cont="0"/>
        <request index="4"  response="0000100110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100011110000110" foes="0110011110000110" cont="0"/>
        <request index="6"  response="0010010000000100" foes="0110010000000100" cont="0"/>
        <request index="7"  response="0000110000111100" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000110000110011" foes="1100110000110011" cont="0"/>
        <request index="9"  response="0100000000100010" foes="1100000000100010" cont="0"/>
        <request index="10" response="0000000111100110" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000110011110" foes="1001000110011110" cont="0"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="sw" type="priority" x="0.00" y="0.00" incLanes="w2_sw_0 w2_sw_1 s1_sw_0 s1_sw_1 :sw_w1_0" intLanes=":sw_0_0 :sw_1_0 :sw_c0_0" shape="-5.25,5.25 5.25,5.25 5.25,-5.25 3.05,-5.12 1.10,-4.73 -0.58,-4.08 -2.01,-3.18 -3.18,-2.01 -4.08,-0.58 -4.73,1.10 -5.12,3.05" radius="7.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="w1" type="priority_stop" x="0.00" y="400.00" incLanes="nw_w1_0 nw_w1_1 ma_w1_0 ma_w1_1 w2_w1_0 w2_w1_1 :w1_w1_0 :w1_w2_0 :w1_w0_0" intLanes=":w1_0_0 :w1_6_0 :w1_2_0 :w1_3_0 :w1_7_0 :w1_5_0 :w1_c0_0 :w1_c1_0 :w1_c2_0" shape="-5.25,411.80 5.25,411.80 5.60,409.03 6.03,407.91 6.63,406.96 7.41,406.18 8.36,405.58 9.48,405.15 10.78,404.89 12.25,404.80 12.25,395.20 9.48,394.85 8.36,394.42 7.41,393.82 6.63,393.04 6.03,392.09 5.60,390.97 5.34,389.67 5.25,388.20 -5.25,388.20" radius="7.00">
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
    <junction id="w2" type="priority_stop" x="0.00" y="200.00" incLanes="w1_w2_0 w1_w2_1 sq_w2_0 sq_w2_1 sw_w2_0 sw_w2_1 :w2_w1_0 :w2_w2_0 :w2_w0_0" intLanes=":w2_0_0 :w2_6_0 :w2_2_0 :w2_3_0 :w2_7_0 :w2_5_0 :w2_c0_0 :w2_c1_0 :w2_c2_0" shape="-5.25,212.35 5.25,212.35 5.59,209.62 6.02,208.54 6.63,207.65 7.40,206.95 8.35,206.44 9.46,206.12 10.75,205.99 12.22,206.05 13.17,196.49 10.04,195.83 8.77,195.28 7.69,194.56 6.81,193.70 6.13,192.68 5.64,191.51 5.35,190.18 5.25,188.70 -5.25,188.70" radius="7.00">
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

    <junction id=":e1_6_0" type="internal" x="670.70" y="420.34" incLanes=":e1_0_0" intLanes=":e1_3_0 :e1_c0_0 :e1_c2_0"/>
    <junction id=":e1_7_0" type="internal" x="680.89" y="412.15" incLanes=":e1_3_0 ne_e1_1" intLanes=":e1_0_0 :e1_1_0 :e1_5_0 :e1_c1_0 :e1_c2_0"/>
    <junction id=":e2_6_0" type="internal" x="670.50" y="219.99" incLanes=":e2_0_0" intLanes=":e2_3_0 :e2_c0_0 :e2_c2_0"/>
    <junction id=":e2_7_0" type="internal" x="680.89" y="211.96" incLanes=":e2_3_0 e1_e2_1" intLanes=":e2_0_0 :e2_1_0 :e2_5_0 :e2_c1_0 :e2_c2_0"/>
    <junction id=":lot_a_4_0" type="internal" x="362.22" y="8.25" incLanes=":lot_a_0_0" intLanes=":lot_a_3_0 :lot_a_c0_0 :lot_a_c1_0"/>
    <junction id=":lot_a_5_0" type="internal" x="356.30" y="-0.88" incLanes=":lot_a_3_0 lot_b_lot_a_1" intLanes=":lot_a_0_0 :lot_a_1_0 :lot_a_c0_0 :lot_a_c2_0"/>
    <junction id=":mb_6_0" type="internal" x="455.09" y="399.01" incLanes=":mb_1_0 ma_mb_1" intLanes=":mb_3_0 :mb_4_0 :mb_5_0 :mb_c0_0 :mb_c1_0"/>
    <junction id=":mb_7_0" type="internal" x="449.67" y="391.62" incLanes=":mb_4_0" intLanes=":mb_1_0 :mb_c1_0 :mb_c2_0"/>
    <junction id=":mc_12_0" type="internal" x="471.14" y="208.42" incLanes=":mc_0_0" intLanes=":mc_4_0 :mc_8_0 :mc_c0_0 :mc_c3_0"/>
    <junction id=":mc_13_0" type="internal" x="479.16" y="200.91" incLanes=":mc_2_0 sq_mc_1" intLanes=":mc_4_0 :mc_5_0 :mc_6_0 :mc_7_0 :mc_10_0 :mc_11_0 :mc_c0_0 :mc_c1_0"/>
    <junction id=":mc_14_0" type="internal" x="469.45" y="191.25" incLanes=":mc_6_0" intLanes=":mc_2_0 :mc_10_0 :mc_c1_0 :mc_c2_0"/>
    <junction id=":mc_15_0" type="internal" x="462.61" y="200.01" incLanes=":mc_8_0 e2_mc_1" intLanes=":mc_0_0 :mc_1_0 :mc_4_0 :mc_5_0 :mc_10_0 :mc_11_0 :mc_c2_0 :mc_c3_0"/>
    <junction id=":nm_6_0" type="internal" x="305.95" y="620.60" incLanes=":nm_1_0 nw_nm_1" intLanes=":nm_3_0 :nm_4_0 :nm_5_0 :nm_c0_0 :nm_c1_0"/>
    <junction id=":nm_7_0" type="internal" x="297.15" y="611.30" incLanes=":nm_4_0" intLanes=":nm_1_0 :nm_c1_0 :nm_c2_0"/>
    <junction id=":s1_6_0" type="internal" x="302.75" y="8.49" incLanes=":s1_2_0" intLanes=":s1_5_0 :s1_c0_0 :s1_c1_0"/>
    <junction id=":s1_7_0" type="internal" x="293.31" y="-0.89" incLanes=":s1_5_0 lot_a_s1_1" intLanes=":s1_1_0 :s1_2_0 :s1_3_0 :s1_c0_0 :s1_c2_0"/>
    <junction id=":s2_6_0" type="internal" x="500.51" y="9.21" incLanes=":s2_0_0" intLanes=":s2_3_0 :s2_c0_0 :s2_c2_0"/>
    <junction id=":s2_7_0" type="internal" x="492.25" y="-0.89" incLanes=":s2_3_0 se_s2_1" intLanes=":s2_0_0 :s2_1_0 :s2_5_0 :s2_c1_0 :s2_c2_0"/>
    <junction id=":w1_6_0" type="internal" x="-0.89" y="406.91" incLanes=":w1_1_0 w2_w1_1" intLanes=":w1_3_0 :w1_4_0 :w1_5_0 :w1_c0_0 :w1_c1_0"/>
    <junction id=":w1_7_0" type="internal" x="8.25" y="398.04" incLanes=":w1_4_0" intLanes=":w1_1_0 :w1_c1_0 :w1_c2_0"/>
    <junction id=":w2_6_0" type="internal" x="-0.89" y="207.47" incLanes=":w2_1_0 sw_w2_1" intLanes=":w2_3_0 :w2_4_0 :w2_5_0 :w2_c0_0 :w2_c1_0"/>
    <junction id=":w2_7_0" type="internal" x="8.90" y="198.98" incLanes=":w2_4_0" intLanes=":w2_1_0 :w2_c1_0 :w2_c2_0"/>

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
