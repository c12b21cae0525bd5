<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T04:57:35.049899+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="town03.nod.xml"/>
        <edge-files value="town03.edg.xml"/>
        <type-files value="town03.typ.xml"/>
    </input>

    <output>
        <output-file value="town03.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,900.00,840.00" origBoundary="0.00,0.00,900.00,840.00" projParameter="!"/>

    <type id="arm" priority="2" numLanes="1" speed="11.11" width="3.25"/>
    <type id="crescent" priority="1" numLanes="1" speed="8.33" width="3.00"/>
    <type id="ring" priority="3" numLanes="1" speed="13.89" width="3.25"/>
    <type id="roundabout" priority="4" numLanes="1" speed="8.33" spreadType="center" oneway="1" width="4.00"/>

    <edge id=":et_0" function="internal">
        <lane id=":et_0_0" index="0" disallow="pedestrian" speed="8.74" length="13.09" width="3.25" shape="898.38,422.25 897.71,417.60 895.72,414.28 892.40,412.29 891.75,412.20"/>
    </edge>
    <edge id=":et_1" function="internal">
        <lane id=":et_1_0" index="0" disallow="pedestrian" speed="13.89" length="24.50" width="3.25" shape="898.38,422.25 898.38,397.75"/>
    </edge>
    <edge id=":et_6" function="internal">
        <lane id=":et_6_0" index="0" disallow="pedestrian" speed="8.74" length="4.04" width="3.25" shape="891.75,412.20 887.75,411.62"/>
    </edge>
    <edge id=":et_2" function="internal">
        <lane id=":et_2_0" index="0" disallow="pedestrian" speed="13.89" length="24.50" width="3.25" shape="901.62,397.75 901.62,422.25"/>
    </edge>
    <edge id=":et_3" function="internal">
        <lane id=":et_3_0" index="0" disallow="pedestrian" speed="9.92" length="5.19" width="3.25" shape="901.62,397.75 900.89,402.89"/>
    </edge>
    <edge id=":et_7" function="internal">
        <lane id=":et_7_0" index="0" disallow="pedestrian" speed="9.92" length="17.19" width="3.25" shape="900.89,402.89 900.76,403.82 898.16,408.16 893.82,410.76 887.75,411.62"/>
    </edge>
    <edge id=":et_4" function="internal">
        <lane id=":et_4_0" index="0" disallow="pedestrian" speed="8.74" length="17.14" width="3.25" shape="887.75,408.38 892.40,407.71 895.72,405.72 897.71,402.40 898.38,397.75"/>
    </edge>
    <edge id=":et_5" function="internal">
        <lane id=":et_5_0" index="0" disallow="pedestrian" speed="9.92" length="22.38" width="3.25" shape="887.75,408.38 893.82,409.24 898.16,411.84 900.76,416.18 901.62,422.25"/>
    </edge>
    <edge id=":et_c0" function="crossing" crossingEdges="et_nt nt_et">
        <lane id=":et_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="903.25,420.25 896.75,420.25" outlineShape="903.25,422.25 896.75,422.25 896.64,420.36 896.31,418.69 896.13,418.25 903.25,418.25"/>
    </edge>
    <edge id=":et_c1" function="crossing" crossingEdges="et_yse yse_et">
        <lane id=":et_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="896.75,399.75 903.25,399.75" outlineShape="896.75,397.75 903.25,397.75 903.25,401.75 896.13,401.75 896.31,401.31 896.64,399.64"/>
    </edge>
    <edge id=":et_c2" function="crossing" crossingEdges="et_ra_e ra_e_et">
        <lane id=":et_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="889.75,413.25 889.75,406.75" outlineShape="887.75,413.25 887.75,406.75 889.64,406.64 891.31,406.31 891.75,406.13 891.75,413.87 891.31,413.69 889.64,413.36"/>
    </edge>
    <edge id=":et_w0" function="walkingarea">
        <lane id=":et_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="887.75,413.25 887.75,415.25 894.75,422.25 896.75,422.25 896.64,420.36 896.31,418.69 895.75,417.25 894.97,416.03 893.97,415.03 892.75,414.25 891.31,413.69 889.64,413.36"/>
    </edge>
    <edge id=":et_w1" function="walkingarea">
        <lane id=":et_w1_0" index="0" allow="pedestrian" speed="2.78" length="15.75" width="4.00" shape="903.25,418.25 903.25,422.25 905.25,422.25 905.25,397.75 903.25,397.75 903.25,401.75"/>
    </edge>
    <edge id=":et_w2" function="walkingarea">
        <lane id=":et_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="896.75,397.75 894.75,397.75 887.75,404.75 887.75,406.75 889.64,406.64 891.31,406.31 892.75,405.75 893.97,404.97 894.97,403.97 895.75,402.75 896.31,401.31 896.64,399.64"/>
    </edge>
    <edge id=":nm_0" function="internal">
        <lane id=":nm_0_0" index="0" disallow="pedestrian" speed="8.72" length="13.00" width="3.00" shape="448.38,652.00 447.71,647.41 445.72,644.12 442.40,642.16 441.75,642.06"/>
    </edge>
    <edge id=":nm_1" function="internal">
        <lane id=":nm_1_0" index="0" disallow="pedestrian" speed="11.11" length="24.00" width="3.25" shape="448.38,652.00 448.38,628.00"/>
    </edge>
    <edge id=":nm_6" function="internal">
        <lane id=":nm_6_0" index="0" disallow="pedestrian" speed="8.72" length="4.04" width="3.00" shape="441.75,642.06 437.75,641.50"/>
    </edge>
    <edge id=":nm_2" function="internal">
        <lane id=":nm_2_0" index="0" disallow="pedestrian" speed="11.11" length="24.00" width="3.25" shape="451.62,628.00 451.62,652.00"/>
    </edge>
    <edge id=":nm_3" function="internal">
        <lane id=":nm_3_0" index="0" disallow="pedestrian" speed="9.72" length="5.06" width="3.00" shape="451.62,628.00 450.89,633.00"/>
    </edge>
    <edge id=":nm_7" function="internal">
        <lane id=":nm_7_0" index="0" disallow="pedestrian" speed="9.72" length="17.02" width="3.00" shape="450.89,633.00 450.76,633.91 448.16,638.12 443.82,640.66 437.75,641.50"/>
    </edge>
    <edge id=":nm_4" function="internal">
        <lane id=":nm_4_0" index="0" disallow="pedestrian" speed="8.70" length="17.03" width="3.25" shape="437.75,638.50 442.40,637.84 445.72,635.88 447.71,632.59 448.38,628.00"/>
    </edge>
    <edge id=":nm_5" function="internal">
        <lane id=":nm_5_0" index="0" disallow="pedestrian" speed="9.72" length="22.08" width="3.25" shape="437.75,638.50 443.82,639.34 448.16,641.88 450.76,646.09 451.62,652.00"/>
    </edge>
    <edge id=":nm_c0" function="crossing" crossingEdges="nm_nt nt_nm">
        <lane id=":nm_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="453.25,650.00 446.75,650.00" outlineShape="453.25,652.00 446.75,652.00 446.64,650.11 446.31,648.44 446.13,648.00 453.25,648.00"/>
    </edge>
    <edge id=":nm_c1" function="crossing" crossingEdges="nm_ra_n ra_n_nm">
        <lane id=":nm_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="446.75,630.00 453.25,630.00" outlineShape="446.75,628.00 453.25,628.00 453.25,632.00 446.13,632.00 446.31,631.56 446.64,629.89"/>
    </edge>
    <edge id=":nm_c2" function="crossing" crossingEdges="nm_wm wm_nm">
        <lane id=":nm_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="439.75,643.00 439.75,637.00" outlineShape="437.75,643.00 437.75,637.00 439.64,636.89 441.31,636.56 441.75,636.38 441.75,643.62 441.31,643.44 439.64,643.11"/>
    </edge>
    <edge id=":nm_w0" function="walkingarea">
        <lane id=":nm_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="437.75,643.00 437.75,645.00 444.75,652.00 446.75,652.00 446.64,650.11 446.31,648.44 445.75,647.00 444.97,645.78 443.97,644.78 442.75,644.00 441.31,643.44 439.64,643.11"/>
    </edge>
    <edge id=":nm_w1" function="walkingarea">
        <lane id=":nm_w1_0" index="0" allow="pedestrian" speed="2.78" length="15.42" width="4.00" shape="453.25,648.00 453.25,652.00 455.25,652.00 455.25,628.00 453.25,628.00 453.25,632.00"/>
    </edge>
    <edge id=":nm_w2" function="walkingarea">
        <lane id=":nm_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="446.75,628.00 444.75,628.00 437.75,635.00 437.75,637.00 439.64,636.89 441.31,636.56 442.75,636.00 443.97,635.22 444.97,634.22 445.75,633.00 446.31,631.56 446.64,629.89"/>
    </edge>
    <edge id=":nt_0" function="internal">
        <lane id=":nt_0_0" index="0" disallow="pedestrian" speed="13.89" length="24.50" width="3.25" shape="462.25,841.62 437.75,841.62"/>
    </edge>
    <edge id=":nt_1" function="internal">
        <lane id=":nt_1_0" index="0" disallow="pedestrian" speed="9.92" length="5.19" width="3.25" shape="462.25,841.62 457.11,840.89"/>
    </edge>
    <edge id=":nt_6" function="internal">
        <lane id=":nt_6_0" index="0" disallow="pedestrian" speed="9.92" length="17.19" width="3.25" shape="457.11,840.89 456.18,840.76 451.84,838.16 449.24,833.82 448.38,827.75"/>
    </edge>
    <edge id=":nt_2" function="internal">
        <lane id=":nt_2_0" index="0" disallow="pedestrian" speed="8.74" length="17.14" width="3.25" shape="451.62,827.75 452.29,832.40 454.28,835.72 457.60,837.71 462.25,838.38"/>
    </edge>
    <edge id=":nt_3" function="internal">
        <lane id=":nt_3_0" index="0" disallow="pedestrian" speed="9.92" length="22.38" width="3.25" shape="451.62,827.75 450.76,833.82 448.16,838.16 443.82,840.76 437.75,841.62"/>
    </edge>
    <edge id=":nt_4" function="internal">
        <lane id=":nt_4_0" index="0" disallow="pedestrian" speed="8.74" length="13.09" width="3.25" shape="437.75,838.38 442.40,837.71 445.72,835.72 447.71,832.40 447.80,831.75"/>
    </edge>
    <edge id=":nt_5" function="internal">
        <lane id=":nt_5_0" index="0" disallow="pedestrian" speed="13.89" length="24.50" width="3.25" shape="437.75,838.38 462.25,838.38"/>
    </edge>
    <edge id=":nt_7" function="internal">
        <lane id=":nt_7_0" index="0" disallow="pedestrian" speed="8.74" length="4.04" width="3.25" shape="447.80,831.75 448.38,827.75"/>
    </edge>
    <edge id=":nt_c0" function="crossing" crossingEdges="nt_et et_nt">
        <lane id=":nt_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="460.25,836.75 460.25,843.25" outlineShape="462.25,836.75 462.25,843.25 462.25,843.35 462.25,843.25 458.25,843.25 458.25,836.13 458.69,836.31 460.36,836.64"/>
    </edge>
    <edge id=":nt_c1" function="crossing" crossingEdges="nt_nm nm_nt">
        <lane id=":nt_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="446.75,829.75 453.25,829.75" outlineShape="446.75,827.75 453.25,827.75 453.36,829.64 453.69,831.31 453.87,831.75 446.13,831.75 446.31,831.31 446.64,829.64"/>
    </edge>
    <edge id=":nt_c2" function="crossing" crossingEdges="nt_wt wt_nt">
        <lane id=":nt_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="439.75,843.25 439.75,836.75" outlineShape="437.75,843.25 437.75,836.75 439.64,836.64 441.31,836.31 441.75,836.13 441.75,843.25"/>
    </edge>
    <edge id=":nt_w0" function="walkingarea">
        <lane id=":nt_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.75" width="4.00" shape="441.75,843.25 437.75,843.25 437.75,845.25 462.25,845.25 462.25,843.25 458.25,843.25"/>
    </edge>
    <edge id=":nt_w1" function="walkingarea">
        <lane id=":nt_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="462.25,836.75 462.25,834.75 455.25,827.75 453.25,827.75 453.36,829.64 453.69,831.31 454.25,832.75 455.03,833.97 456.03,834.97 457.25,835.75 458.69,836.31 460.36,836.64"/>
    </edge>
    <edge id=":nt_w2" function="walkingarea">
        <lane id=":nt_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="446.75,827.75 444.75,827.75 437.75,834.75 437.75,836.75 439.64,836.64 441.31,836.31 442.75,835.75 443.97,834.97 444.97,833.97 445.75,832.75 446.31,831.31 446.64,829.64"/>
    </edge>
    <edge id=":ra_e_0" function="internal">
        <lane id=":ra_e_0_0" index="0" disallow="pedestrian" speed="9.72" length="16.94" width="4.00" shape="479.96,411.62 476.27,412.21 472.83,413.96 469.65,416.88 466.71,420.97"/>
    </edge>
    <edge id=":ra_e_1" function="internal">
        <lane id=":ra_e_1_0" index="0" disallow="pedestrian" speed="9.72" length="12.86" width="3.25" shape="466.71,399.03 469.65,403.12 472.83,406.04 475.96,407.63"/>
    </edge>
    <edge id=":ra_e_2" function="internal">
        <lane id=":ra_e_2_0" index="0" disallow="pedestrian" speed="8.33" length="23.13" width="4.00" shape="466.71,399.03 469.19,404.52 470.01,410.00 469.19,415.48 466.71,420.97"/>
    </edge>
    <edge id=":ra_e_3" function="internal">
        <lane id=":ra_e_3_0" index="0" disallow="pedestrian" speed="9.72" length="4.08" width="3.25" shape="475.96,407.63 476.27,407.79 479.96,408.38"/>
    </edge>
    <edge id=":ra_e_c0" function="crossing" crossingEdges="ra_e_et et_ra_e">
        <lane id=":ra_e_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="477.96,406.75 477.96,413.25" outlineShape="479.96,406.75 479.96,413.25 478.58,413.36 477.22,413.68 475.96,414.19 475.96,405.81 477.22,406.32 478.58,406.64"/>
    </edge>
    <edge id=":ra_e_w0" function="walkingarea">
        <lane id=":ra_e_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.56" width="4.00" shape="469.17,420.76 470.89,421.79 479.96,415.25 479.96,413.25 478.58,413.36 477.22,413.68 475.89,414.22 474.58,414.98 473.30,415.95 472.05,417.14 470.82,418.54 469.61,420.16"/>
    </edge>
    <edge id=":ra_e_w1" function="walkingarea">
        <lane id=":ra_e_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.56" width="4.00" shape="479.96,406.75 479.96,404.75 470.89,398.21 469.17,399.24 469.61,399.84 470.82,401.46 472.05,402.86 473.30,404.05 474.58,405.02 475.89,405.78 477.22,406.32 478.58,406.64"/>
    </edge>
    <edge id=":ra_n_0" function="internal">
        <lane id=":ra_n_0_0" index="0" disallow="pedestrian" speed="9.72" length="16.94" width="4.00" shape="448.38,439.96 447.79,436.27 446.04,432.83 443.12,429.65 439.03,426.71"/>
    </edge>
    <edge id=":ra_n_1" function="internal">
        <lane id=":ra_n_1_0" index="0" disallow="pedestrian" speed="9.72" length="12.86" width="3.25" shape="460.97,426.71 456.88,429.65 453.96,432.83 452.37,435.96"/>
    </edge>
    <edge id=":ra_n_2" function="internal">
        <lane id=":ra_n_2_0" index="0" disallow="pedestrian" speed="8.33" length="23.13" width="4.00" shape="460.97,426.71 455.48,429.19 450.00,430.01 444.52,429.19 439.03,426.71"/>
    </edge>
    <edge id=":ra_n_3" function="internal">
        <lane id=":ra_n_3_0" index="0" disallow="pedestrian" speed="9.72" length="4.08" width="3.25" shape="452.37,435.96 452.21,436.27 451.62,439.96"/>
    </edge>
    <edge id=":ra_n_c0" function="crossing" crossingEdges="ra_n_nm nm_ra_n">
        <lane id=":ra_n_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="453.25,437.96 446.75,437.96" outlineShape="453.25,439.96 446.75,439.96 446.64,438.58 446.32,437.22 445.81,435.96 454.19,435.96 453.68,437.22 453.36,438.58"/>
    </edge>
    <edge id=":ra_n_w0" function="walkingarea">
        <lane id=":ra_n_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.56" width="4.00" shape="439.24,429.17 438.21,430.89 444.75,439.96 446.75,439.96 446.64,438.58 446.32,437.22 445.78,435.89 445.02,434.58 444.05,433.30 442.86,432.05 441.46,430.82 439.84,429.61"/>
    </edge>
    <edge id=":ra_n_w1" function="walkingarea">
        <lane id=":ra_n_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.56" width="4.00" shape="453.25,439.96 455.25,439.96 461.79,430.89 460.76,429.17 460.16,429.61 458.54,430.82 457.14,432.05 455.95,433.30 454.98,434.58 454.22,435.89 453.68,437.22 453.36,438.58"/>
    </edge>
    <edge id=":ra_s_0" function="internal">
        <lane id=":ra_s_0_0" index="0" disallow="pedestrian" speed="9.72" length="16.94" width="4.00" shape="451.62,380.04 452.21,383.73 453.96,387.17 456.88,390.35 460.97,393.29"/>
    </edge>
    <edge id=":ra_s_1" function="internal">
        <lane id=":ra_s_1_0" index="0" disallow="pedestrian" speed="9.72" length="12.86" width="3.25" shape="439.03,393.29 443.12,390.35 446.04,387.17 447.63,384.04"/>
    </edge>
    <edge id=":ra_s_2" function="internal">
        <lane id=":ra_s_2_0" index="0" disallow="pedestrian" speed="8.33" length="23.13" width="4.00" shape="439.03,393.29 444.52,390.81 450.00,389.99 455.48,390.81 460.97,393.29"/>
    </edge>
    <edge id=":ra_s_3" function="internal">
        <lane id=":ra_s_3_0" index="0" disallow="pedestrian" speed="9.72" length="4.08" width="3.25" shape="447.63,384.04 447.79,383.73 448.38,380.04"/>
    </edge>
    <edge id=":ra_s_c0" function="crossing" crossingEdges="ra_s_yj yj_ra_s">
        <lane id=":ra_s_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="446.75,382.04 453.25,382.04" outlineShape="446.75,380.04 453.25,380.04 453.36,381.42 453.68,382.78 454.19,384.04 445.81,384.04 446.32,382.78 446.64,381.42"/>
    </edge>
    <edge id=":ra_s_w0" function="walkingarea">
        <lane id=":ra_s_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.56" width="4.00" shape="460.76,390.83 461.79,389.11 455.25,380.04 453.25,380.04 453.36,381.42 453.68,382.78 454.22,384.11 454.98,385.42 455.95,386.70 457.14,387.95 458.54,389.18 460.16,390.39"/>
    </edge>
    <edge id=":ra_s_w1" function="walkingarea">
        <lane id=":ra_s_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.56" width="4.00" shape="446.75,380.04 444.75,380.04 438.21,389.11 439.24,390.83 439.84,390.39 441.46,389.18 442.86,387.95 444.05,386.70 445.02,385.42 445.78,384.11 446.32,382.78 446.64,381.42"/>
    </edge>
    <edge id=":ra_w_0" function="internal">
        <lane id=":ra_w_0_0" index="0" disallow="pedestrian" speed="9.72" length="12.86" width="3.25" shape="433.29,420.97 430.35,416.88 427.17,413.96 424.04,412.37"/>
    </edge>
    <edge id=":ra_w_1" function="internal">
        <lane id=":ra_w_1_0" index="0" disallow="pedestrian" speed="8.33" length="23.13" width="4.00" shape="433.29,420.97 430.81,415.48 429.99,410.00 430.81,404.52 433.29,399.03"/>
    </edge>
    <edge id=":ra_w_3" function="internal">
        <lane id=":ra_w_3_0" index="0" disallow="pedestrian" speed="9.72" length="4.08" width="3.25" shape="424.04,412.37 423.73,412.21 420.04,411.62"/>
    </edge>
    <edge id=":ra_w_2" function="internal">
        <lane id=":ra_w_2_0" index="0" disallow="pedestrian" speed="9.72" length="16.94" width="4.00" shape="420.04,408.38 423.73,407.79 427.17,406.04 430.35,403.12 433.29,399.03"/>
    </edge>
    <edge id=":ra_w_c0" function="crossing" crossingEdges="ra_w_wm wm_ra_w">
        <lane id=":ra_w_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="422.04,413.25 422.04,406.75" outlineShape="420.04,413.25 420.04,406.75 421.42,406.64 422.78,406.32 424.04,405.81 424.04,414.19 422.78,413.68 421.42,413.36"/>
    </edge>
    <edge id=":ra_w_w0" function="walkingarea">
        <lane id=":ra_w_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.56" width="4.00" shape="420.04,413.25 420.04,415.25 429.11,421.79 430.83,420.76 430.39,420.16 429.18,418.54 427.95,417.14 426.70,415.95 425.42,414.98 424.11,414.22 422.78,413.68 421.42,413.36"/>
    </edge>
    <edge id=":ra_w_w1" function="walkingarea">
        <lane id=":ra_w_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.56" width="4.00" shape="430.83,399.24 429.11,398.21 420.04,404.75 420.04,406.75 421.42,406.64 422.78,406.32 424.11,405.78 425.42,405.02 426.70,404.05 427.95,402.86 429.18,401.46 430.39,399.84"/>
    </edge>
    <edge id=":wm_0" function="internal">
        <lane id=":wm_0_0" index="0" disallow="pedestrian" speed="8.70" length="17.03" width="3.25" shape="218.50,422.25 217.84,417.60 215.88,414.28 212.59,412.29 208.00,411.62"/>
    </edge>
    <edge id=":wm_1" function="internal">
        <lane id=":wm_1_0" index="0" disallow="pedestrian" speed="9.72" length="22.08" width="3.25" shape="218.50,422.25 219.34,416.18 221.88,411.84 226.09,409.24 232.00,408.38"/>
    </edge>
    <edge id=":wm_2" function="internal">
        <lane id=":wm_2_0" index="0" disallow="pedestrian" speed="8.72" length="13.00" width="3.00" shape="232.00,411.62 227.41,412.29 224.12,414.28 222.16,417.60 222.06,418.25"/>
    </edge>
    <edge id=":wm_3" function="internal">
        <lane id=":wm_3_0" index="0" disallow="pedestrian" speed="11.11" length="24.00" width="3.25" shape="232.00,411.62 208.00,411.62"/>
    </edge>
    <edge id=":wm_6" function="internal">
        <lane id=":wm_6_0" index="0" disallow="pedestrian" speed="8.72" length="4.04" width="3.00" shape="222.06,418.25 221.50,422.25"/>
    </edge>
    <edge id=":wm_4" function="internal">
        <lane id=":wm_4_0" index="0" disallow="pedestrian" speed="11.11" length="24.00" width="3.25" shape="208.00,408.38 232.00,408.38"/>
    </edge>
    <edge id=":wm_5" function="internal">
        <lane id=":wm_5_0" index="0" disallow="pedestrian" speed="9.72" length="5.06" width="3.00" shape="208.00,408.38 213.00,409.11"/>
    </edge>
    <edge id=":wm_7" function="internal">
        <lane id=":wm_7_0" index="0" disallow="pedestrian" speed="9.72" length="17.02" width="3.00" shape="213.00,409.11 213.91,409.24 218.12,411.84 220.66,416.18 221.50,422.25"/>
    </edge>
    <edge id=":wm_c0" function="crossing" crossingEdges="wm_nm nm_wm">
        <lane id=":wm_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="223.00,420.25 217.00,420.25" outlineShape="223.10,422.25 216.90,422.25 216.89,420.36 216.56,418.69 216.38,418.25 223.62,418.25 223.44,418.69 223.11,420.36"/>
    </edge>
    <edge id=":wm_c1" function="crossing" crossingEdges="wm_ra_w ra_w_wm">
        <lane id=":wm_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="230.00,406.75 230.00,413.25" outlineShape="232.00,406.75 232.00,413.25 232.00,413.35 232.00,413.25 230.11,413.36 228.44,413.69 228.00,413.87 228.00,406.75"/>
    </edge>
    <edge id=":wm_c2" function="crossing" crossingEdges="wm_wt wt_wm">
        <lane id=":wm_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="210.00,413.25 210.00,406.75" outlineShape="208.00,413.25 208.00,406.75 212.00,406.75 212.00,413.87 211.56,413.69 209.89,413.36"/>
    </edge>
    <edge id=":wm_w0" function="walkingarea">
        <lane id=":wm_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="208.00,413.25 208.00,415.25 215.00,422.25 217.00,422.25 216.89,420.36 216.56,418.69 216.00,417.25 215.22,416.03 214.22,415.03 213.00,414.25 211.56,413.69 209.89,413.36"/>
    </edge>
    <edge id=":wm_w1" function="walkingarea">
        <lane id=":wm_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="223.00,422.25 225.00,422.25 232.00,415.25 232.00,413.25 230.11,413.36 228.44,413.69 227.00,414.25 225.78,415.03 224.78,416.03 224.00,417.25 223.44,418.69 223.11,420.36"/>
    </edge>
    <edge id=":wm_w2" function="walkingarea">
        <lane id=":wm_w2_0" index="0" allow="pedestrian" speed="2.78" length="15.42" width="4.00" shape="228.00,406.75 232.00,406.75 232.00,404.75 208.00,404.75 208.00,406.75 212.00,406.75"/>
    </edge>
    <edge id=":wt_0" function="internal">
        <lane id=":wt_0_0" index="0" disallow="pedestrian" speed="13.89" length="24.50" width="3.25" shape="-1.62,462.25 -1.62,437.75"/>
    </edge>
    <edge id=":wt_1" function="internal">
        <lane id=":wt_1_0" index="0" disallow="pedestrian" speed="9.92" length="5.19" width="3.25" shape="-1.62,462.25 -0.89,457.11"/>
    </edge>
    <edge id=":wt_6" function="internal">
        <lane id=":wt_6_0" index="0" disallow="pedestrian" speed="9.92" length="17.19" width="3.25" shape="-0.89,457.11 -0.76,456.18 1.84,451.84 6.18,449.24 12.25,448.38"/>
    </edge>
    <edge id=":wt_2" function="internal">
        <lane id=":wt_2_0" index="0" disallow="pedestrian" speed="8.74" length="17.14" width="3.25" shape="12.25,451.62 7.60,452.29 4.28,454.28 2.29,457.60 1.62,462.25"/>
    </edge>
    <edge id=":wt_3" function="internal">
        <lane id=":wt_3_0" index="0" disallow="pedestrian" speed="9.92" length="22.38" width="3.25" shape="12.25,451.62 6.18,450.76 1.84,448.16 -0.76,443.82 -1.62,437.75"/>
    </edge>
    <edge id=":wt_4" function="internal">
        <lane id=":wt_4_0" index="0" disallow="pedestrian" speed="8.74" length="13.09" width="3.25" shape="1.62,437.75 2.29,442.40 4.28,445.72 7.60,447.71 8.25,447.80"/>
    </edge>
    <edge id=":wt_5" function="internal">
        <lane id=":wt_5_0" index="0" disallow="pedestrian" speed="13.89" length="24.50" width="3.25" shape="1.62,437.75 1.62,462.25"/>
    </edge>
    <edge id=":wt_7" function="internal">
        <lane id=":wt_7_0" index="0" disallow="pedestrian" speed="8.74" length="4.04" width="3.25" shape="8.25,447.80 12.25,448.38"/>
    </edge>
    <edge id=":wt_c0" function="crossing" crossingEdges="wt_nt nt_wt">
        <lane id=":wt_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="3.25,460.25 -3.25,460.25" outlineShape="3.25,462.25 -3.25,462.25 -3.25,458.25 3.87,458.25 3.69,458.69 3.36,460.36"/>
    </edge>
    <edge id=":wt_c1" function="crossing" crossingEdges="wt_wm wm_wt">
        <lane id=":wt_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="10.25,446.75 10.25,453.25" outlineShape="12.25,446.75 12.25,453.25 10.36,453.36 8.69,453.69 8.25,453.87 8.25,446.13 8.69,446.31 10.36,446.64"/>
    </edge>
    <edge id=":wt_c2" function="crossing" crossingEdges="wt_ysw ysw_wt">
        <lane id=":wt_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="-3.25,439.75 3.25,439.75" outlineShape="-3.25,437.75 3.25,437.75 3.36,439.64 3.69,441.31 3.87,441.75 -3.25,441.75"/>
    </edge>
    <edge id=":wt_w0" function="walkingarea">
        <lane id=":wt_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.75" width="4.00" shape="-3.25,441.75 -3.25,437.75 -5.25,437.75 -5.25,462.25 -3.25,462.25 -3.25,458.25"/>
    </edge>
    <edge id=":wt_w1" function="walkingarea">
        <lane id=":wt_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="3.25,462.25 5.25,462.25 12.25,455.25 12.25,453.25 10.36,453.36 8.69,453.69 7.25,454.25 6.03,455.03 5.03,456.03 4.25,457.25 3.69,458.69 3.36,460.36"/>
    </edge>
    <edge id=":wt_w2" function="walkingarea">
        <lane id=":wt_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="12.25,446.75 12.25,444.75 5.25,437.75 3.25,437.75 3.36,439.64 3.69,441.31 4.25,442.75 5.03,443.97 6.03,444.97 7.25,445.75 8.69,446.31 10.36,446.64"/>
    </edge>
    <edge id=":yj_0" function="internal">
        <lane id=":yj_0_0" index="0" disallow="pedestrian" speed="9.72" length="28.32" width="3.00" shape="448.38,226.73 447.71,218.94 446.05,210.82 443.90,202.77 442.85,199.03"/>
    </edge>
    <edge id=":yj_1" function="internal">
        <lane id=":yj_1_0" index="0" disallow="pedestrian" speed="11.11" length="33.10" width="3.25" shape="448.38,226.73 449.07,218.82 450.81,210.45 453.03,202.14 455.19,194.43"/>
    </edge>
    <edge id=":yj_6" function="internal">
        <lane id=":yj_6_0" index="0" disallow="pedestrian" speed="9.72" length="4.00" width="3.00" shape="442.85,199.03 441.78,195.18"/>
    </edge>
    <edge id=":yj_2" function="internal">
        <lane id=":yj_2_0" index="0" disallow="pedestrian" speed="11.11" length="32.25" width="3.25" shape="458.33,195.27 456.18,202.86 454.00,210.87 452.31,218.95 451.62,226.73"/>
    </edge>
    <edge id=":yj_3" function="internal">
        <lane id=":yj_3_0" index="0" disallow="pedestrian" speed="7.55" length="2.54" width="3.00" shape="458.33,195.27 456.93,197.40"/>
    </edge>
    <edge id=":yj_7" function="internal">
        <lane id=":yj_7_0" index="0" disallow="pedestrian" speed="7.55" length="19.96" width="3.00" shape="456.93,197.40 455.07,200.25 450.05,201.88 445.03,200.19 441.78,195.18"/>
    </edge>
    <edge id=":yj_4" function="internal">
        <lane id=":yj_4_0" index="0" disallow="pedestrian" speed="7.57" length="22.77" width="3.25" shape="444.67,194.40 447.30,201.74 449.93,204.20 452.56,201.76 455.19,194.43"/>
    </edge>
    <edge id=":yj_5" function="internal">
        <lane id=":yj_5_0" index="0" disallow="pedestrian" speed="9.72" length="33.16" width="3.25" shape="444.67,194.40 446.85,202.12 449.12,210.43 450.90,218.82 451.62,226.73"/>
    </edge>
    <edge id=":yj_c0" function="crossing" crossingEdges="yj_ra_s ra_s_yj">
        <lane id=":yj_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="453.25,224.73 446.75,224.73" outlineShape="453.25,226.73 446.75,226.73 446.68,222.73 453.33,222.73"/>
    </edge>
    <edge id=":yj_c1" function="crossing" crossingEdges="yj_yse yse_yj">
        <lane id=":yj_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="453.10,195.94 459.38,197.63" outlineShape="453.62,194.01 459.90,195.69 458.79,199.54 452.58,197.87 450.44,195.80 451.53,195.62 452.49,195.26 453.21,194.72"/>
    </edge>
    <edge id=":yj_c2" function="crossing" crossingEdges="yj_ysw ysw_yj">
        <lane id=":yj_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="440.85,197.50 446.64,195.94" outlineShape="440.33,195.56 446.12,194.01 446.53,194.72 447.26,195.26 448.21,195.62 449.30,195.80 447.16,197.87 441.37,199.43"/>
    </edge>
    <edge id=":yj_w0" function="walkingarea">
        <lane id=":yj_w0_0" index="0" allow="pedestrian" speed="2.78" length="20.56" width="4.00" shape="440.33,195.56 438.40,196.08 444.75,226.73 446.75,226.73 446.67,221.98 446.42,218.15 446.00,214.99 445.43,212.24 444.71,209.65 443.83,206.94 442.80,203.86 441.64,200.16"/>
    </edge>
    <edge id=":yj_w1" function="walkingarea">
        <lane id=":yj_w1_0" index="0" allow="pedestrian" speed="2.78" length="20.51" width="4.00" shape="453.25,226.73 455.25,226.73 461.83,196.21 459.90,195.69 458.58,200.27 457.40,203.96 456.34,207.03 455.43,209.72 454.67,212.30 454.06,215.04 453.61,218.18 453.34,221.99"/>
    </edge>
    <edge id=":yj_w2" function="walkingarea">
        <lane id=":yj_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.88" width="4.00" shape="453.62,194.01 451.69,193.49 448.05,193.49 446.12,194.01 446.53,194.72 447.26,195.26 448.21,195.62 449.30,195.80 450.44,195.80 451.53,195.62 452.49,195.26 453.21,194.72"/>
    </edge>
    <edge id=":yse_0" function="internal">
        <lane id=":yse_0_0" index="0" disallow="pedestrian" speed="10.41" length="15.45" width="3.25" shape="630.96,1.62 626.48,2.39 622.78,4.69 619.87,8.51 619.22,10.14"/>
    </edge>
    <edge id=":yse_1" function="internal">
        <lane id=":yse_1_0" index="0" disallow="pedestrian" speed="13.89" length="24.92" width="3.25" shape="630.96,1.62 606.04,1.63"/>
    </edge>
    <edge id=":yse_6" function="internal">
        <lane id=":yse_6_0" index="0" disallow="pedestrian" speed="10.41" length="4.02" width="3.25" shape="619.22,10.14 617.73,13.87"/>
    </edge>
    <edge id=":yse_2" function="internal">
        <lane id=":yse_2_0" index="0" disallow="pedestrian" speed="13.89" length="24.92" width="3.25" shape="606.04,-1.63 630.96,-1.62"/>
    </edge>
    <edge id=":yse_3" function="internal">
        <lane id=":yse_3_0" index="0" disallow="pedestrian" speed="9.34" length="5.19" width="3.25" shape="606.04,-1.63 611.17,-0.89"/>
    </edge>
    <edge id=":yse_7" function="internal">
        <lane id=":yse_7_0" index="0" disallow="pedestrian" speed="9.34" length="18.72" width="3.25" shape="611.17,-0.89 612.81,-0.66 617.02,2.25 618.66,7.09 617.73,13.87"/>
    </edge>
    <edge id=":yse_4" function="internal">
        <lane id=":yse_4_0" index="0" disallow="pedestrian" speed="8.07" length="17.52" width="3.25" shape="614.60,12.98 615.28,8.01 614.08,4.46 611.00,2.33 606.04,1.63"/>
    </edge>
    <edge id=":yse_5" function="internal">
        <lane id=":yse_5_0" index="0" disallow="pedestrian" speed="11.44" length="23.71" width="3.25" shape="614.60,12.98 617.19,6.59 620.78,2.03 625.37,-0.71 630.96,-1.62"/>
    </edge>
    <edge id=":yse_c0" function="crossing" crossingEdges="yse_et et_yse">
        <lane id=":yse_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="628.96,-3.25 628.96,3.25" outlineShape="630.96,-3.25 630.96,3.25 629.14,3.39 627.44,3.80 626.96,4.01 626.96,-3.25"/>
    </edge>
    <edge id=":yse_c1" function="crossing" crossingEdges="yse_ysw ysw_yse">
        <lane id=":yse_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="608.04,3.25 608.04,-3.25" outlineShape="606.04,3.25 606.04,-3.25 610.04,-3.25 610.04,3.84 609.72,3.71 608.03,3.36"/>
    </edge>
    <edge id=":yse_c2" function="crossing" crossingEdges="yse_yj yj_yse">
        <lane id=":yse_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="619.84,12.39 613.59,10.61" outlineShape="619.29,14.32 613.04,12.53 612.94,12.50 613.48,10.58 613.61,8.86 613.57,8.52 620.69,10.56 620.06,11.99"/>
    </edge>
    <edge id=":yse_w0" function="walkingarea">
        <lane id=":yse_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.06" width="4.00" shape="619.29,14.32 621.21,14.87 630.96,5.25 630.96,3.25 629.14,3.39 627.44,3.80 625.88,4.48 624.45,5.44 623.16,6.67 621.99,8.17 620.96,9.94 620.06,11.99"/>
    </edge>
    <edge id=":yse_w1" function="walkingarea">
        <lane id=":yse_w1_0" index="0" allow="pedestrian" speed="2.78" length="16.03" width="4.00" shape="626.96,-3.25 630.96,-3.25 630.96,-5.25 606.04,-5.25 606.04,-3.25 610.04,-3.25"/>
    </edge>
    <edge id=":yse_w2" function="walkingarea">
        <lane id=":yse_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.24" width="4.00" shape="606.04,3.25 606.04,5.25 611.12,11.98 613.04,12.53 613.48,10.58 613.61,8.86 613.44,7.37 612.97,6.11 612.19,5.08 611.11,4.28 609.72,3.71 608.03,3.36"/>
    </edge>
    <edge id=":ysw_0" function="internal">
        <lane id=":ysw_0_0" index="0" disallow="pedestrian" speed="10.34" length="19.27" width="3.25" shape="282.37,13.77 280.26,8.45 277.37,4.66 273.72,2.38 269.30,1.62"/>
    </edge>
    <edge id=":ysw_1" function="internal">
        <lane id=":ysw_1_0" index="0" disallow="pedestrian" speed="9.26" length="23.54" width="3.25" shape="282.37,13.77 281.43,7.03 283.01,2.22 287.10,-0.66 293.70,-1.63"/>
    </edge>
    <edge id=":ysw_2" function="internal">
        <lane id=":ysw_2_0" index="0" disallow="pedestrian" speed="8.05" length="13.35" width="3.00" shape="293.70,1.63 288.79,2.33 285.75,4.45 284.57,7.99 284.70,8.94"/>
    </edge>
    <edge id=":ysw_3" function="internal">
        <lane id=":ysw_3_0" index="0" disallow="pedestrian" speed="13.89" length="24.40" width="3.25" shape="293.70,1.63 269.30,1.62"/>
    </edge>
    <edge id=":ysw_6" function="internal">
        <lane id=":ysw_6_0" index="0" disallow="pedestrian" speed="8.05" length="4.04" width="3.00" shape="284.70,8.94 285.26,12.94"/>
    </edge>
    <edge id=":ysw_4" function="internal">
        <lane id=":ysw_4_0" index="0" disallow="pedestrian" speed="13.89" length="24.40" width="3.25" shape="269.30,-1.62 293.70,-1.63"/>
    </edge>
    <edge id=":ysw_5" function="internal">
        <lane id=":ysw_5_0" index="0" disallow="pedestrian" speed="11.11" length="4.45" width="3.00" shape="269.30,-1.62 273.69,-0.89"/>
    </edge>
    <edge id=":ysw_7" function="internal">
        <lane id=":ysw_7_0" index="0" disallow="pedestrian" speed="11.11" length="18.90" width="3.00" shape="273.69,-0.89 274.72,-0.71 279.19,2.02 282.70,6.57 285.26,12.94"/>
    </edge>
    <edge id=":ysw_c0" function="crossing" crossingEdges="ysw_yj yj_ysw">
        <lane id=":ysw_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="286.15,10.61 280.38,12.26" outlineShape="286.70,12.53 280.93,14.18 280.17,11.88 279.52,10.42 286.17,8.52 286.13,8.86 286.26,10.58"/>
    </edge>
    <edge id=":ysw_c1" function="crossing" crossingEdges="ysw_yse yse_ysw">
        <lane id=":ysw_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="291.70,-3.25 291.70,3.25" outlineShape="293.70,-3.25 293.70,3.25 291.71,3.36 290.02,3.71 289.70,3.84 289.70,-3.25"/>
    </edge>
    <edge id=":ysw_c2" function="crossing" crossingEdges="ysw_wt wt_ysw">
        <lane id=":ysw_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="271.30,3.25 271.30,-3.25" outlineShape="269.30,3.25 269.30,-3.25 273.30,-3.25 273.30,4.00 272.82,3.79 271.12,3.38"/>
    </edge>
    <edge id=":ysw_w0" function="walkingarea">
        <lane id=":ysw_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.98" width="4.00" shape="269.30,3.25 269.30,5.25 279.01,14.73 280.93,14.18 280.17,11.88 279.28,9.86 278.25,8.11 277.09,6.62 275.80,5.41 274.37,4.46 272.82,3.79 271.12,3.38"/>
    </edge>
    <edge id=":ysw_w1" function="walkingarea">
        <lane id=":ysw_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.24" width="4.00" shape="286.70,12.53 288.62,11.98 293.70,5.25 293.70,3.25 291.71,3.36 290.02,3.71 288.63,4.28 287.55,5.08 286.77,6.11 286.30,7.37 286.13,8.86 286.26,10.58"/>
    </edge>
    <edge id=":ysw_w2" function="walkingarea">
        <lane id=":ysw_w2_0" index="0" allow="pedestrian" speed="2.78" length="15.69" width="4.00" shape="289.70,-3.25 293.70,-3.25 293.70,-5.25 269.30,-5.25 269.30,-3.25 273.30,-3.25"/>
    </edge>

    <edge id="et_nt" from="et" to="nt" priority="3" type="ring" shape="900.00,410.00 900.00,712.61 899.89,716.57 899.55,720.53 898.99,724.45 898.21,728.34 897.21,732.18 895.99,735.96 894.56,739.66 892.93,743.27 891.09,746.79 889.05,750.19 886.83,753.48 884.42,756.63 881.84,759.64 879.09,762.51 876.19,765.21 873.13,767.74 869.94,770.09 866.62,772.26 863.18,774.24 859.64,776.02 856.00,777.60 712.52,834.99 708.95,836.31 705.31,837.43 701.62,838.35 697.88,839.07 694.11,839.59 690.32,839.90 686.52,840.00 450.00,840.00">
        <lane id="et_nt_0" index="0" allow="pedestrian" speed="13.89" length="783.72" width="2.00" shape="904.25,422.25 904.25,712.67 904.13,716.81 903.77,721.01 903.18,725.17 902.35,729.29 901.29,733.37 900.00,737.38 898.48,741.30 896.75,745.13 894.80,748.87 892.64,752.47 890.28,755.96 887.72,759.31 884.99,762.50 882.07,765.54 878.99,768.41 875.75,771.09 872.36,773.58 868.84,775.88 865.20,777.98 861.44,779.87 857.64,781.52 714.05,838.96 710.31,840.34 706.45,841.53 702.54,842.50 698.57,843.26 694.57,843.82 690.55,844.15 686.58,844.25 462.25,844.25"/>
        <lane id="et_nt_1" index="1" disallow="pedestrian" speed="13.89" length="783.72" width="3.25" shape="901.62,422.25 901.62,712.63 901.51,716.66 901.17,720.71 900.59,724.72 899.79,728.70 898.77,732.63 897.52,736.50 896.06,740.29 894.39,743.98 892.51,747.59 890.42,751.06 888.15,754.43 885.68,757.65 883.04,760.73 880.23,763.67 877.26,766.43 874.13,769.02 870.87,771.43 867.47,773.65 863.95,775.67 860.33,777.49 856.63,779.10 713.10,836.51 709.47,837.85 705.75,839.00 701.97,839.94 698.14,840.67 694.29,841.21 690.41,841.52 686.54,841.62 462.25,841.62"/>
    </edge>
    <edge id="et_ra_e" from="et" to="ra_e" priority="2" type="arm" shape="900.00,410.00 804.85,410.00 800.93,410.13 797.02,410.51 793.15,411.15 789.32,412.04 785.57,413.18 781.89,414.57 778.32,416.19 774.85,418.04 771.52,420.11 768.33,422.40 765.29,424.89 762.43,427.57 737.57,452.43 734.71,455.11 731.67,457.60 728.48,459.89 725.15,461.96 721.68,463.81 718.11,465.43 714.43,466.82 710.68,467.96 706.85,468.85 702.98,469.49 699.07,469.87 695.15,470.00 644.85,470.00 640.93,469.87 637.02,469.49 633.15,468.85 629.32,467.96 625.57,466.82 621.89,465.43 618.32,463.81 614.85,461.96 611.52,459.89 608.33,457.60 605.29,455.11 602.43,452.43 577.57,427.57 574.71,424.89 571.67,422.40 568.48,420.11 565.15,418.04 561.68,416.19 558.11,414.57 554.43,413.18 550.68,412.04 546.85,411.15 542.98,410.51 539.07,410.13 535.15,410.00 470.00,410.00">
        <lane id="et_ra_e_0" index="0" allow="pedestrian" speed="11.11" length="447.14" width="2.00" shape="887.75,414.25 804.92,414.25 801.21,414.37 797.57,414.73 793.98,415.32 790.42,416.15 786.94,417.21 783.52,418.50 780.20,420.00 776.97,421.72 773.88,423.64 770.92,425.77 768.09,428.09 765.39,430.62 740.53,455.48 737.51,458.31 734.26,460.97 730.84,463.42 727.27,465.64 723.56,467.62 719.74,469.36 715.80,470.85 711.78,472.07 707.68,473.02 703.53,473.71 699.35,474.11 695.22,474.25 644.78,474.25 640.65,474.11 636.47,473.71 632.32,473.02 628.22,472.07 624.20,470.85 620.26,469.36 616.44,467.62 612.73,465.64 609.16,463.42 605.74,460.97 602.49,458.31 599.47,455.48 574.61,430.62 571.91,428.09 569.08,425.77 566.12,423.64 563.03,421.72 559.80,420.00 556.48,418.50 553.06,417.21 549.58,416.15 546.02,415.32 542.43,414.73 538.79,414.37 535.08,414.25 479.96,414.25"/>
        <lane id="et_ra_e_1" index="1" disallow="pedestrian" speed="11.11" length="447.14" width="3.25" shape="887.75,411.62 804.88,411.62 801.04,411.75 797.23,412.12 793.47,412.74 789.74,413.61 786.09,414.72 782.51,416.07 779.04,417.65 775.66,419.45 772.42,421.46 769.32,423.69 766.36,426.11 763.56,428.74 738.70,453.60 735.78,456.33 732.66,458.89 729.38,461.24 725.96,463.37 722.40,465.27 718.73,466.93 714.95,468.36 711.10,469.53 707.17,470.44 703.19,471.10 699.18,471.49 695.18,471.62 644.82,471.62 640.82,471.49 636.81,471.10 632.83,470.44 628.90,469.53 625.05,468.36 621.27,466.93 617.60,465.27 614.04,463.37 610.62,461.24 607.34,458.89 604.22,456.33 601.30,453.60 576.44,428.74 573.64,426.11 570.68,423.69 567.58,421.46 564.34,419.45 560.96,417.65 557.49,416.07 553.91,414.72 550.26,413.61 546.53,412.74 542.77,412.12 538.96,411.75 535.12,411.62 479.96,411.62"/>
    </edge>
    <edge id="et_yse" from="et" to="yse" priority="3" type="ring" shape="900.00,410.00 900.00,338.17 899.87,334.25 899.49,330.35 898.85,326.48 897.96,322.66 896.83,318.91 895.45,315.24 893.83,311.67 891.99,308.21 889.92,304.88 870.08,275.12 868.01,271.79 866.17,268.33 864.55,264.76 863.17,261.09 862.04,257.34 861.15,253.52 860.51,249.65 860.13,245.75 860.00,241.83 860.00,108.17 859.87,104.25 859.49,100.35 858.85,96.48 857.96,92.66 856.83,88.91 855.45,85.24 853.83,81.67 851.99,78.21 849.92,74.88 817.81,26.72 815.53,23.52 813.04,20.48 810.35,17.61 807.48,14.92 804.45,12.42 801.25,10.13 797.92,8.06 794.45,6.20 790.87,4.58 787.20,3.19 783.43,2.05 779.61,1.16 775.73,0.51 771.82,0.13 767.89,0.00 620.00,0.00">
        <lane id="et_yse_0" index="0" allow="pedestrian" speed="13.89" length="584.01" width="2.00" shape="895.75,397.75 895.75,338.24 895.63,334.53 895.27,330.90 894.68,327.31 893.85,323.76 892.80,320.27 891.52,316.87 890.01,313.55 888.30,310.33 886.35,307.18 866.51,277.42 864.32,273.91 862.35,270.21 860.62,266.39 859.14,262.45 857.93,258.44 856.98,254.35 856.29,250.20 855.89,246.03 855.75,241.90 855.75,108.24 855.63,104.53 855.27,100.90 854.68,97.31 853.85,93.76 852.80,90.27 851.52,86.87 850.01,83.55 848.30,80.33 846.35,77.18 814.31,29.13 812.15,26.10 809.84,23.28 807.34,20.62 804.67,18.11 801.86,15.79 798.89,13.67 795.79,11.74 792.57,10.01 789.24,8.51 785.83,7.22 782.33,6.16 778.78,5.33 775.17,4.73 771.54,4.37 767.82,4.25 630.96,4.25"/>
        <lane id="et_yse_1" index="1" disallow="pedestrian" speed="13.89" length="584.01" width="3.25" shape="898.38,397.75 898.38,338.20 898.25,334.36 897.88,330.56 897.26,326.80 896.39,323.08 895.29,319.43 893.95,315.86 892.37,312.39 890.58,309.02 888.55,305.76 868.71,276.00 866.60,272.60 864.71,269.05 863.05,265.38 861.63,261.61 860.47,257.76 859.56,253.84 858.90,249.86 858.51,245.86 858.38,241.86 858.38,108.20 858.25,104.36 857.88,100.56 857.26,96.80 856.39,93.08 855.29,89.43 853.95,85.86 852.37,82.39 850.58,79.02 848.55,75.76 816.47,27.64 814.24,24.51 811.82,21.55 809.20,18.76 806.41,16.14 803.46,13.71 800.35,11.48 797.11,9.47 793.73,7.66 790.25,6.08 786.68,4.73 783.01,3.62 779.29,2.75 775.52,2.12 771.71,1.75 767.86,1.62 630.96,1.62"/>
    </edge>
    <edge id="nm_nt" from="nm" to="nt" priority="2" type="arm" shape="450.00,640.00 450.00,663.43 449.81,667.35 449.23,671.24 448.28,675.04 446.96,678.74 445.28,682.29 443.26,685.65 440.92,688.81 438.28,691.72 421.72,708.28 419.08,711.19 416.74,714.35 414.72,717.71 413.04,721.26 411.72,724.96 410.77,728.76 410.19,732.65 410.00,736.57 410.00,743.43 410.19,747.35 410.77,751.24 411.72,755.04 413.04,758.74 414.72,762.29 416.74,765.65 419.08,768.81 421.72,771.72 438.28,788.28 440.92,791.19 443.26,794.35 445.28,797.71 446.96,801.26 448.28,804.96 449.23,808.76 449.81,812.65 450.00,816.57 450.00,840.00">
        <lane id="nm_nt_0" index="0" allow="pedestrian" speed="11.11" length="201.96" width="2.00" shape="454.25,652.00 454.25,663.53 454.04,667.77 453.40,672.07 452.35,676.27 450.89,680.37 449.03,684.30 446.80,688.01 444.21,691.51 441.36,694.65 424.80,711.21 422.37,713.89 420.28,716.71 418.47,719.72 416.97,722.89 415.79,726.19 414.94,729.59 414.42,733.07 414.25,736.67 414.25,743.33 414.42,746.93 414.94,750.41 415.79,753.81 416.97,757.11 418.47,760.28 420.28,763.29 422.37,766.11 424.80,768.79 441.36,785.35 444.21,788.49 446.80,791.99 449.03,795.70 450.89,799.63 452.35,803.73 453.40,807.93 454.04,812.23 454.25,816.47 454.25,827.75"/>
        <lane id="nm_nt_1" index="1" disallow="pedestrian" speed="11.11" length="201.96" width="3.25" shape="451.62,652.00 451.62,663.47 451.43,667.51 450.83,671.56 449.84,675.51 448.46,679.36 446.71,683.06 444.61,686.55 442.18,689.84 439.46,692.84 422.90,709.40 420.34,712.22 418.09,715.25 416.15,718.48 414.54,721.88 413.28,725.43 412.37,729.08 411.81,732.81 411.62,736.61 411.62,743.39 411.81,747.19 412.37,750.92 413.28,754.57 414.54,758.12 416.15,761.52 418.09,764.75 420.34,767.78 422.90,770.60 439.46,787.16 442.18,790.16 444.61,793.45 446.71,796.94 448.46,800.64 449.84,804.49 450.83,808.44 451.43,812.49 451.62,816.53 451.62,827.75"/>
    </edge>
    <edge id="nm_ra_n" from="nm" to="ra_n" priority="2" type="arm" shape="450.00,640.00 450.00,625.35 450.17,621.69 450.67,618.06 451.50,614.50 452.66,611.02 454.12,607.66 455.89,604.46 457.95,601.42 460.27,598.59 484.73,571.41 487.05,568.58 489.11,565.54 490.88,562.34 492.34,558.98 493.50,555.50 494.33,551.94 494.83,548.31 495.00,544.65 495.00,535.35 494.83,531.69 494.33,528.06 493.50,524.50 492.34,521.02 490.88,517.66 489.11,514.46 487.05,511.42 484.73,508.59 460.27,481.41 457.95,478.58 455.89,475.54 454.12,472.34 452.66,468.98 451.50,465.50 450.67,461.94 450.17,458.31 450.00,454.65 450.00,430.00">
        <lane id="nm_ra_n_0" index="0" allow="pedestrian" speed="11.11" length="216.99" width="2.00" shape="445.75,628.00 445.75,625.25 445.93,621.30 446.49,617.29 447.41,613.34 448.69,609.50 450.30,605.78 452.26,602.23 454.54,598.88 457.05,595.82 481.51,568.64 483.64,566.04 485.48,563.31 487.06,560.46 488.37,557.46 489.41,554.34 490.15,551.17 490.59,547.92 490.75,544.55 490.75,535.45 490.59,532.08 490.15,528.83 489.41,525.66 488.37,522.54 487.06,519.54 485.48,516.69 483.64,513.96 481.51,511.36 457.05,484.18 454.54,481.12 452.26,477.77 450.30,474.22 448.69,470.50 447.41,466.66 446.49,462.71 445.93,458.70 445.75,454.75 445.75,439.96"/>
        <lane id="nm_ra_n_1" index="1" disallow="pedestrian" speed="11.11" length="216.99" width="3.25" shape="448.38,628.00 448.38,625.31 448.55,621.54 449.07,617.76 449.93,614.06 451.14,610.44 452.66,606.94 454.50,603.61 456.65,600.45 459.04,597.53 483.50,570.35 485.75,567.61 487.72,564.69 489.42,561.62 490.82,558.40 491.93,555.06 492.73,551.64 493.21,548.16 493.38,544.61 493.38,535.39 493.21,531.84 492.73,528.36 491.93,524.94 490.82,521.60 489.42,518.38 487.72,515.31 485.75,512.39 483.50,509.65 459.04,482.47 456.65,479.55 454.50,476.39 452.66,473.06 451.14,469.56 449.93,465.94 449.07,462.24 448.55,458.46 448.38,454.69 448.38,439.96"/>
    </edge>
    <edge id="nm_wm" from="nm" to="wm" priority="1" type="crescent" shape="450.00,640.00 358.10,640.00 354.25,639.85 350.41,639.41 346.63,638.67 342.91,637.64 339.28,636.32 335.76,634.73 332.38,632.88 329.15,630.77 326.09,628.41 237.99,554.99 235.04,552.32 232.30,549.43 229.81,546.33 227.57,543.03 225.60,539.57 223.91,535.97 222.52,532.24 221.42,528.41 220.63,524.51 220.16,520.56 220.00,516.58 220.00,410.00">
        <lane id="nm_wm_0" index="0" allow="pedestrian" speed="8.33" length="371.50" width="2.00" shape="437.75,644.00 358.02,644.00 353.94,643.84 349.80,643.37 345.71,642.57 341.69,641.45 337.77,640.03 333.97,638.31 330.32,636.31 326.83,634.03 323.59,631.53 235.37,558.01 232.24,555.18 229.28,552.06 226.59,548.71 224.17,545.15 222.05,541.41 220.22,537.52 218.72,533.49 217.53,529.36 216.68,525.14 216.17,520.88 216.00,516.66 216.00,422.25"/>
        <lane id="nm_wm_1" index="1" disallow="pedestrian" speed="8.33" length="371.50" width="3.00" shape="437.75,641.50 358.07,641.50 354.14,641.35 350.18,640.89 346.29,640.13 342.45,639.07 338.71,637.71 335.09,636.07 331.61,634.17 328.28,631.99 325.15,629.58 237.01,556.12 233.99,553.39 231.17,550.42 228.60,547.22 226.30,543.82 224.27,540.26 222.53,536.55 221.09,532.71 219.96,528.77 219.15,524.75 218.66,520.68 218.50,516.61 218.50,422.25"/>
    </edge>
    <edge id="nt_et" from="nt" to="et" priority="3" type="ring" shape="450.00,840.00 686.52,840.00 690.32,839.90 694.11,839.59 697.88,839.07 701.62,838.35 705.31,837.43 708.95,836.31 712.52,834.99 856.00,777.60 859.64,776.02 863.18,774.24 866.62,772.26 869.94,770.09 873.13,767.74 876.19,765.21 879.09,762.51 881.84,759.64 884.42,756.63 886.83,753.48 889.05,750.19 891.09,746.79 892.93,743.27 894.56,739.66 895.99,735.96 897.21,732.18 898.21,728.34 898.99,724.45 899.55,720.53 899.89,716.57 900.00,712.61 900.00,410.00">
        <lane id="nt_et_0" index="0" allow="pedestrian" speed="13.89" length="774.49" width="2.00" shape="462.25,835.75 686.46,835.75 690.09,835.65 693.65,835.36 697.19,834.88 700.70,834.20 704.17,833.33 707.59,832.28 710.99,831.02 854.36,773.68 857.84,772.17 861.16,770.50 864.40,768.64 867.52,766.60 870.51,764.39 873.39,762.01 876.11,759.48 878.69,756.78 881.12,753.95 883.38,751.00 885.46,747.91 887.38,744.71 889.11,741.41 890.64,738.02 891.98,734.54 893.13,730.99 894.07,727.39 894.80,723.73 895.33,720.05 895.65,716.33 895.75,712.55 895.75,422.25"/>
        <lane id="nt_et_1" index="1" disallow="pedestrian" speed="13.89" length="774.49" width="3.25" shape="462.25,838.38 686.50,838.38 690.23,838.28 693.93,837.97 697.62,837.47 701.27,836.76 704.87,835.86 708.43,834.77 711.94,833.47 855.37,776.10 858.95,774.55 862.41,772.81 865.77,770.87 869.01,768.75 872.13,766.46 875.12,763.99 877.95,761.35 880.64,758.55 883.16,755.61 885.51,752.53 887.68,749.32 889.67,745.99 891.47,742.56 893.06,739.03 894.46,735.42 895.65,731.73 896.63,727.98 897.39,724.18 897.93,720.35 898.27,716.48 898.38,712.59 898.38,422.25"/>
    </edge>
    <edge id="nt_nm" from="nt" to="nm" priority="2" type="arm" shape="450.00,840.00 450.00,816.57 449.81,812.65 449.23,808.76 448.28,804.96 446.96,801.26 445.28,797.71 443.26,794.35 440.92,791.19 438.28,788.28 421.72,771.72 419.08,768.81 416.74,765.65 414.72,762.29 413.04,758.74 411.72,755.04 410.77,751.24 410.19,747.35 410.00,743.43 410.00,736.57 410.19,732.65 410.77,728.76 411.72,724.96 413.04,721.26 414.72,717.71 416.74,714.35 419.08,711.19 421.72,708.28 438.28,691.72 440.92,688.81 443.26,685.65 445.28,682.29 446.96,678.74 448.28,675.04 449.23,671.24 449.81,667.35 450.00,663.43 450.00,640.00">
        <lane id="nt_nm_0" index="0" allow="pedestrian" speed="11.11" length="201.96" width="2.00" shape="445.75,827.75 445.75,816.67 445.58,813.07 445.06,809.59 444.21,806.19 443.03,802.89 441.53,799.72 439.72,796.71 437.63,793.89 435.20,791.21 418.64,774.65 415.79,771.51 413.20,768.01 410.97,764.30 409.11,760.37 407.65,756.27 406.60,752.07 405.96,747.77 405.75,743.53 405.75,736.47 405.96,732.23 406.60,727.93 407.65,723.73 409.11,719.63 410.97,715.70 413.20,711.99 415.79,708.49 418.64,705.35 435.20,688.79 437.63,686.11 439.72,683.29 441.53,680.28 443.03,677.11 444.21,673.81 445.06,670.41 445.58,666.93 445.75,663.33 445.75,652.00"/>
        <lane id="nt_nm_1" index="1" disallow="pedestrian" speed="11.11" length="201.96" width="3.25" shape="448.38,827.75 448.38,816.61 448.19,812.81 447.63,809.08 446.72,805.43 445.46,801.88 443.85,798.48 441.91,795.25 439.66,792.22 437.10,789.40 420.54,772.84 417.82,769.84 415.39,766.55 413.29,763.06 411.54,759.36 410.16,755.51 409.17,751.56 408.57,747.51 408.38,743.47 408.38,736.53 408.57,732.49 409.17,728.44 410.16,724.49 411.54,720.64 413.29,716.94 415.39,713.45 417.82,710.16 420.54,707.16 437.10,690.60 439.66,687.78 441.91,684.75 443.85,681.52 445.46,678.12 446.72,674.57 447.63,670.92 448.19,667.19 448.38,663.39 448.38,652.00"/>
    </edge>
    <edge id="nt_wt" from="nt" to="wt" priority="3" type="ring" shape="450.00,840.00 110.45,840.00 106.48,839.89 102.52,839.55 98.59,838.99 94.69,838.20 90.85,837.20 87.07,835.98 83.36,834.54 79.74,832.90 76.22,831.06 72.81,829.02 69.52,826.79 66.37,824.37 63.35,821.78 60.49,819.03 57.79,816.11 55.26,813.05 52.90,809.85 50.73,806.52 48.76,803.07 46.98,799.52 45.41,795.87 44.05,792.14 3.59,670.78 2.50,667.19 1.60,663.54 0.90,659.85 0.40,656.13 0.10,652.39 0.00,648.64 0.00,450.00">
        <lane id="nt_wt_0" index="0" allow="pedestrian" speed="13.89" length="756.17" width="2.00" shape="437.75,844.25 110.39,844.25 106.24,844.13 102.04,843.77 97.87,843.18 93.73,842.34 89.66,841.28 85.65,839.99 81.71,838.46 77.88,836.72 74.14,834.77 70.52,832.61 67.03,830.24 63.69,827.67 60.49,824.93 57.45,822.01 54.59,818.91 51.91,815.67 49.41,812.27 47.10,808.74 45.01,805.08 43.13,801.31 41.46,797.44 40.04,793.54 -0.46,672.07 -1.60,668.32 -2.55,664.45 -3.30,660.53 -3.83,656.58 -4.15,652.62 -4.25,648.70 -4.25,462.25"/>
        <lane id="nt_wt_1" index="1" disallow="pedestrian" speed="13.89" length="756.17" width="3.25" shape="437.75,841.62 110.43,841.62 106.39,841.51 102.34,841.17 98.31,840.59 94.32,839.78 90.40,838.76 86.53,837.51 82.73,836.04 79.03,834.36 75.43,832.48 71.94,830.39 68.57,828.11 65.35,825.63 62.26,822.98 59.33,820.17 56.57,817.18 53.98,814.05 51.56,810.78 49.34,807.37 47.33,803.84 45.51,800.21 43.90,796.47 42.52,792.68 2.04,671.27 0.93,667.62 0.01,663.89 -0.70,660.11 -1.22,656.30 -1.52,652.48 -1.62,648.66 -1.62,462.25"/>
    </edge>
    <edge id="ra_e_et" from="ra_e" to="et" priority="2" type="arm" shape="470.00,410.00 535.15,410.00 539.07,410.13 542.98,410.51 546.85,411.15 550.68,412.04 554.43,413.18 558.11,414.57 561.68,416.19 565.15,418.04 568.48,420.11 571.67,422.40 574.71,424.89 577.57,427.57 602.43,452.43 605.29,455.11 608.33,457.60 611.52,459.89 614.85,461.96 618.32,463.81 621.89,465.43 625.57,466.82 629.32,467.96 633.15,468.85 637.02,469.49 640.93,469.87 644.85,470.00 695.15,470.00 699.07,469.87 702.98,469.49 706.85,468.85 710.68,467.96 714.43,466.82 718.11,465.43 721.68,463.81 725.15,461.96 728.48,459.89 731.67,457.60 734.71,455.11 737.57,452.43 762.43,427.57 765.29,424.89 768.33,422.40 771.52,420.11 774.85,418.04 778.32,416.19 781.89,414.57 785.57,413.18 789.32,412.04 793.15,411.15 797.02,410.51 800.93,410.13 804.85,410.00 900.00,410.00">
        <lane id="ra_e_et_0" index="0" allow="pedestrian" speed="11.11" length="447.14" width="2.00" shape="479.96,405.75 535.22,405.75 539.35,405.89 543.53,406.29 547.68,406.98 551.78,407.93 555.80,409.15 559.74,410.64 563.56,412.38 567.27,414.36 570.84,416.58 574.26,419.03 577.51,421.69 580.53,424.52 605.39,449.38 608.09,451.91 610.92,454.23 613.88,456.36 616.97,458.28 620.20,460.00 623.52,461.50 626.94,462.79 630.42,463.85 633.98,464.68 637.57,465.27 641.21,465.63 644.92,465.75 695.08,465.75 698.79,465.63 702.43,465.27 706.02,464.68 709.58,463.85 713.06,462.79 716.48,461.50 719.80,460.00 723.03,458.28 726.12,456.36 729.08,454.23 731.91,451.91 734.61,449.38 759.47,424.52 762.49,421.69 765.74,419.03 769.16,416.58 772.73,414.36 776.44,412.38 780.26,410.64 784.20,409.15 788.22,407.93 792.32,406.98 796.47,406.29 800.65,405.89 804.78,405.75 887.75,405.75"/>
        <lane id="ra_e_et_1" index="1" disallow="pedestrian" speed="11.11" length="447.14" width="3.25" shape="479.96,408.38 535.18,408.38 539.18,408.51 543.19,408.90 547.17,409.56 551.10,410.47 554.95,411.64 558.73,413.07 562.40,414.73 565.96,416.63 569.38,418.76 572.66,421.11 575.78,423.67 578.70,426.40 603.56,451.26 606.36,453.89 609.32,456.31 612.42,458.54 615.66,460.55 619.04,462.35 622.51,463.93 626.09,465.28 629.74,466.39 633.47,467.26 637.23,467.88 641.04,468.25 644.88,468.38 695.12,468.38 698.96,468.25 702.77,467.88 706.53,467.26 710.26,466.39 713.91,465.28 717.49,463.93 720.96,462.35 724.34,460.55 727.58,458.54 730.68,456.31 733.64,453.89 736.44,451.26 761.30,426.40 764.22,423.67 767.34,421.11 770.62,418.76 774.04,416.63 777.60,414.73 781.27,413.07 785.05,411.64 788.90,410.47 792.83,409.56 796.81,408.90 800.82,408.51 804.82,408.38 887.75,408.38"/>
    </edge>
    <edge id="ra_e_ra_n" from="ra_e" to="ra_n" priority="4" type="roundabout" spreadType="center" shape="471.00,410.05 470.90,412.06 470.60,414.09 470.10,416.10 469.40,418.03 468.52,419.90 467.46,421.67 466.23,423.33 464.85,424.85 463.33,426.23 461.67,427.46 459.90,428.52 458.03,429.40 456.10,430.10 454.09,430.60 452.06,430.90 450.05,431.00">
        <lane id="ra_e_ra_n_0" index="0" allow="pedestrian" speed="8.33" length="10.36" width="2.00" shape="470.03,421.27 469.13,422.78 467.78,424.60 466.26,426.26 464.60,427.78 462.78,429.13 461.27,430.03"/>
        <lane id="ra_e_ra_n_1" index="1" disallow="pedestrian" speed="8.33" length="10.36" width="4.00" shape="466.71,420.97 466.63,421.11 465.46,422.69 464.14,424.14 462.69,425.46 461.11,426.63 460.97,426.71"/>
    </edge>
    <edge id="ra_n_nm" from="ra_n" to="nm" priority="2" type="arm" shape="450.00,430.00 450.00,454.65 450.17,458.31 450.67,461.94 451.50,465.50 452.66,468.98 454.12,472.34 455.89,475.54 457.95,478.58 460.27,481.41 484.73,508.59 487.05,511.42 489.11,514.46 490.88,517.66 492.34,521.02 493.50,524.50 494.33,528.06 494.83,531.69 495.00,535.35 495.00,544.65 494.83,548.31 494.33,551.94 493.50,555.50 492.34,558.98 490.88,562.34 489.11,565.54 487.05,568.58 484.73,571.41 460.27,598.59 457.95,601.42 455.89,604.46 454.12,607.66 452.66,611.02 451.50,614.50 450.67,618.06 450.17,621.69 450.00,625.35 450.00,640.00">
        <lane id="ra_n_nm_0" index="0" allow="pedestrian" speed="11.11" length="216.99" width="2.00" shape="454.25,439.96 454.25,454.55 454.41,457.92 454.85,461.17 455.59,464.34 456.63,467.46 457.94,470.46 459.52,473.31 461.36,476.04 463.49,478.64 487.95,505.82 490.46,508.88 492.74,512.23 494.70,515.78 496.31,519.50 497.59,523.34 498.51,527.29 499.07,531.30 499.25,535.25 499.25,544.75 499.07,548.70 498.51,552.71 497.59,556.66 496.31,560.50 494.70,564.22 492.74,567.77 490.46,571.12 487.95,574.18 463.49,601.36 461.36,603.96 459.52,606.69 457.94,609.54 456.63,612.54 455.59,615.66 454.85,618.83 454.41,622.08 454.25,625.45 454.25,628.00"/>
        <lane id="ra_n_nm_1" index="1" disallow="pedestrian" speed="11.11" length="216.99" width="3.25" shape="451.62,439.96 451.62,454.61 451.79,458.16 452.27,461.64 453.07,465.06 454.18,468.40 455.58,471.62 457.28,474.69 459.25,477.61 461.50,480.35 485.96,507.53 488.35,510.45 490.50,513.61 492.34,516.94 493.86,520.44 495.07,524.06 495.93,527.76 496.45,531.54 496.62,535.31 496.62,544.69 496.45,548.46 495.93,552.24 495.07,555.94 493.86,559.56 492.34,563.06 490.50,566.39 488.35,569.55 485.96,572.47 461.50,599.65 459.25,602.39 457.28,605.31 455.58,608.38 454.18,611.60 453.07,614.94 452.27,618.36 451.79,621.84 451.62,625.39 451.62,628.00"/>
    </edge>
    <edge id="ra_n_ra_w" from="ra_n" to="ra_w" priority="4" type="roundabout" spreadType="center" shape="449.95,431.00 447.94,430.90 445.91,430.60 443.90,430.10 441.97,429.40 440.10,428.52 438.33,427.46 436.67,426.23 435.15,424.85 433.77,423.33 432.54,421.67 431.48,419.90 430.60,418.03 429.90,416.10 429.40,414.09 429.10,412.06 429.00,410.05">
        <lane id="ra_n_ra_w_0" index="0" allow="pedestrian" speed="8.33" length="10.36" width="2.00" shape="438.73,430.03 437.22,429.13 435.40,427.78 433.74,426.26 432.22,424.60 430.87,422.78 429.97,421.27"/>
        <lane id="ra_n_ra_w_1" index="1" disallow="pedestrian" speed="8.33" length="10.36" width="4.00" shape="439.03,426.71 438.89,426.63 437.31,425.46 435.86,424.14 434.54,422.69 433.37,421.11 433.29,420.97"/>
    </edge>
    <edge id="ra_s_ra_e" from="ra_s" to="ra_e" priority="4" type="roundabout" spreadType="center" shape="450.05,389.00 452.06,389.10 454.09,389.40 456.10,389.90 458.03,390.60 459.90,391.48 461.67,392.54 463.33,393.77 464.85,395.15 466.23,396.67 467.46,398.33 468.52,400.10 469.40,401.97 470.10,403.90 470.60,405.91 470.90,407.94 471.00,409.95">
        <lane id="ra_s_ra_e_0" index="0" allow="pedestrian" speed="8.33" length="10.36" width="2.00" shape="461.27,389.97 462.78,390.87 464.60,392.22 466.26,393.74 467.78,395.40 469.13,397.22 470.03,398.73"/>
        <lane id="ra_s_ra_e_1" index="1" disallow="pedestrian" speed="8.33" length="10.36" width="4.00" shape="460.97,393.29 461.11,393.37 462.69,394.54 464.14,395.86 465.46,397.31 466.63,398.89 466.71,399.03"/>
    </edge>
    <edge id="ra_s_yj" from="ra_s" to="yj" priority="2" type="arm">
        <lane id="ra_s_yj_0" index="0" allow="pedestrian" speed="11.11" length="153.31" width="2.00" shape="445.75,380.04 445.75,226.73"/>
        <lane id="ra_s_yj_1" index="1" disallow="pedestrian" speed="11.11" length="153.31" width="3.25" shape="448.38,380.04 448.38,226.73"/>
    </edge>
    <edge id="ra_w_ra_s" from="ra_w" to="ra_s" priority="4" type="roundabout" spreadType="center" shape="429.00,409.95 429.10,407.94 429.40,405.91 429.90,403.90 430.60,401.97 431.48,400.10 432.54,398.33 433.77,396.67 435.15,395.15 436.67,393.77 438.33,392.54 440.10,391.48 441.97,390.60 443.90,389.90 445.91,389.40 447.94,389.10 449.95,389.00">
        <lane id="ra_w_ra_s_0" index="0" allow="pedestrian" speed="8.33" length="10.36" width="2.00" shape="429.97,398.73 430.87,397.22 432.22,395.40 433.74,393.74 435.40,392.22 437.22,390.87 438.73,389.97"/>
        <lane id="ra_w_ra_s_1" index="1" disallow="pedestrian" speed="8.33" length="10.36" width="4.00" shape="433.29,399.03 433.37,398.89 434.54,397.31 435.86,395.86 437.31,394.54 438.89,393.37 439.03,393.29"/>
    </edge>
    <edge id="ra_w_wm" from="ra_w" to="wm" priority="2" type="arm" shape="430.00,410.00 404.03,410.00 400.18,409.81 396.37,409.26 392.62,408.34 388.99,407.06 385.49,405.44 382.17,403.49 379.04,401.23 350.96,378.77 347.83,376.51 344.51,374.56 341.01,372.94 337.38,371.66 333.63,370.74 329.82,370.19 325.97,370.00 306.57,370.00 302.65,370.19 298.76,370.77 294.96,371.72 291.26,373.04 287.71,374.72 284.35,376.74 281.19,379.08 278.28,381.72 261.72,398.28 258.81,400.92 255.65,403.26 252.29,405.28 248.74,406.96 245.04,408.28 241.24,409.23 237.35,409.81 233.43,410.00 220.00,410.00">
        <lane id="ra_w_wm_0" index="0" allow="pedestrian" speed="11.11" length="213.01" width="2.00" shape="420.04,414.25 403.93,414.25 399.77,414.04 395.56,413.44 391.40,412.42 387.39,411.00 383.52,409.21 379.84,407.05 376.47,404.61 348.39,382.15 345.50,380.07 342.54,378.33 339.41,376.88 336.16,375.74 332.82,374.92 329.41,374.42 325.87,374.25 306.67,374.25 303.07,374.42 299.59,374.94 296.19,375.79 292.89,376.97 289.72,378.47 286.71,380.28 283.89,382.37 281.21,384.80 264.65,401.36 261.51,404.21 258.01,406.80 254.30,409.03 250.37,410.89 246.27,412.35 242.07,413.40 237.77,414.04 233.53,414.25 232.00,414.25"/>
        <lane id="ra_w_wm_1" index="1" disallow="pedestrian" speed="11.11" length="213.01" width="3.25" shape="420.04,411.62 403.99,411.62 400.02,411.43 396.06,410.86 392.16,409.90 388.38,408.57 384.74,406.88 381.28,404.85 378.06,402.52 349.98,380.06 346.94,377.87 343.76,376.00 340.40,374.45 336.92,373.22 333.32,372.34 329.66,371.81 325.93,371.62 306.61,371.62 302.81,371.81 299.08,372.37 295.43,373.28 291.88,374.54 288.48,376.15 285.25,378.09 282.22,380.34 279.40,382.90 262.84,399.46 259.84,402.18 256.55,404.61 253.06,406.71 249.36,408.46 245.51,409.84 241.56,410.83 237.51,411.43 233.47,411.62 232.00,411.62"/>
    </edge>
    <edge id="wm_nm" from="wm" to="nm" priority="1" type="crescent" shape="220.00,410.00 220.00,516.58 220.16,520.56 220.63,524.51 221.42,528.41 222.52,532.24 223.91,535.97 225.60,539.57 227.57,543.03 229.81,546.33 232.30,549.43 235.04,552.32 237.99,554.99 326.09,628.41 329.15,630.77 332.38,632.88 335.76,634.73 339.28,636.32 342.91,637.64 346.63,638.67 350.41,639.41 354.25,639.85 358.10,640.00 450.00,640.00">
        <lane id="wm_nm_0" index="0" allow="pedestrian" speed="8.33" length="362.86" width="2.00" shape="224.00,422.25 224.00,516.50 224.15,520.24 224.58,523.88 225.31,527.46 226.32,530.99 227.60,534.42 229.15,537.73 230.97,540.91 233.03,543.95 235.32,546.80 237.84,549.46 240.61,551.97 328.59,625.29 331.47,627.51 334.44,629.45 337.55,631.15 340.79,632.61 344.13,633.83 347.55,634.77 351.02,635.45 354.56,635.86 358.18,636.00 437.75,636.00"/>
        <lane id="wm_nm_1" index="1" disallow="pedestrian" speed="8.33" length="362.86" width="3.00" shape="221.50,422.25 221.50,516.55 221.66,520.44 222.11,524.27 222.88,528.05 223.95,531.77 225.29,535.39 226.93,538.88 228.84,542.24 231.02,545.44 233.43,548.44 236.09,551.25 238.97,553.86 327.03,627.24 330.02,629.55 333.15,631.59 336.43,633.39 339.85,634.93 343.37,636.21 346.97,637.21 350.64,637.93 354.36,638.35 358.13,638.50 437.75,638.50"/>
    </edge>
    <edge id="wm_ra_w" from="wm" to="ra_w" priority="2" type="arm" shape="220.00,410.00 233.43,410.00 237.35,409.81 241.24,409.23 245.04,408.28 248.74,406.96 252.29,405.28 255.65,403.26 258.81,400.92 261.72,398.28 278.28,381.72 281.19,379.08 284.35,376.74 287.71,374.72 291.26,373.04 294.96,371.72 298.76,370.77 302.65,370.19 306.57,370.00 325.97,370.00 329.82,370.19 333.63,370.74 337.38,371.66 341.01,372.94 344.51,374.56 347.83,376.51 350.96,378.77 379.04,401.23 382.17,403.49 385.49,405.44 388.99,407.06 392.62,408.34 396.37,409.26 400.18,409.81 404.03,410.00 430.00,410.00">
        <lane id="wm_ra_w_0" index="0" allow="pedestrian" speed="11.11" length="213.01" width="2.00" shape="232.00,405.75 233.33,405.75 236.93,405.58 240.41,405.06 243.81,404.21 247.11,403.03 250.28,401.53 253.29,399.72 256.11,397.63 258.79,395.20 275.35,378.64 278.49,375.79 281.99,373.20 285.70,370.97 289.63,369.11 293.73,367.65 297.93,366.60 302.23,365.96 306.47,365.75 326.07,365.75 330.23,365.96 334.44,366.56 338.60,367.58 342.61,369.00 346.48,370.79 350.16,372.95 353.53,375.39 381.61,397.85 384.50,399.93 387.46,401.67 390.59,403.12 393.84,404.26 397.18,405.08 400.59,405.58 404.13,405.75 420.04,405.75"/>
        <lane id="wm_ra_w_1" index="1" disallow="pedestrian" speed="11.11" length="213.01" width="3.25" shape="232.00,408.38 233.39,408.38 237.19,408.19 240.92,407.63 244.57,406.72 248.12,405.46 251.52,403.85 254.75,401.91 257.78,399.66 260.60,397.10 277.16,380.54 280.16,377.82 283.45,375.39 286.94,373.29 290.64,371.54 294.49,370.16 298.44,369.17 302.49,368.57 306.53,368.38 326.01,368.38 329.98,368.57 333.94,369.14 337.84,370.10 341.62,371.43 345.26,373.12 348.72,375.15 351.94,377.48 380.02,399.94 383.06,402.13 386.24,404.00 389.60,405.55 393.08,406.78 396.68,407.66 400.34,408.19 404.07,408.38 420.04,408.38"/>
    </edge>
    <edge id="wm_wt" from="wm" to="wt" priority="2" type="arm" shape="220.00,410.00 167.54,410.00 163.79,410.14 160.07,410.56 156.39,411.26 152.77,412.23 149.23,413.47 145.80,414.97 142.49,416.73 139.32,418.73 136.30,420.96 113.70,439.04 110.68,441.27 107.51,443.27 104.20,445.03 100.77,446.53 97.23,447.77 93.61,448.74 89.93,449.44 86.21,449.86 82.46,450.00 0.00,450.00">
        <lane id="wm_wt_0" index="0" allow="pedestrian" speed="11.11" length="207.08" width="2.00" shape="208.00,414.25 167.62,414.25 164.11,414.38 160.71,414.77 157.34,415.41 154.02,416.29 150.79,417.43 147.65,418.80 144.62,420.41 141.72,422.24 138.89,424.33 116.29,442.41 113.08,444.78 109.64,446.95 106.05,448.86 102.33,450.49 98.48,451.83 94.56,452.89 90.57,453.65 86.53,454.10 82.54,454.25 12.25,454.25"/>
        <lane id="wm_wt_1" index="1" disallow="pedestrian" speed="11.11" length="207.08" width="3.25" shape="208.00,411.62 167.57,411.62 163.91,411.76 160.31,412.17 156.75,412.85 153.25,413.78 149.82,414.98 146.51,416.43 143.31,418.14 140.24,420.07 137.29,422.25 114.69,440.33 111.60,442.61 108.33,444.68 104.91,446.49 101.36,448.04 97.71,449.32 93.97,450.33 90.17,451.05 86.33,451.48 82.49,451.62 12.25,451.62"/>
    </edge>
    <edge id="wt_nt" from="wt" to="nt" priority="3" type="ring" shape="0.00,450.00 0.00,648.64 0.10,652.39 0.40,656.13 0.90,659.85 1.60,663.54 2.50,667.19 3.59,670.78 44.05,792.14 45.41,795.87 46.98,799.52 48.76,803.07 50.73,806.52 52.90,809.85 55.26,813.05 57.79,816.11 60.49,819.03 63.35,821.78 66.37,824.37 69.52,826.79 72.81,829.02 76.22,831.06 79.74,832.90 83.36,834.54 87.07,835.98 90.85,837.20 94.69,838.20 98.59,838.99 102.52,839.55 106.48,839.89 110.45,840.00 450.00,840.00">
        <lane id="wt_nt_0" index="0" allow="pedestrian" speed="13.89" length="746.94" width="2.00" shape="4.25,462.25 4.25,648.58 4.35,652.16 4.63,655.68 5.10,659.17 5.75,662.63 6.60,666.06 7.64,669.49 48.06,790.74 49.36,794.30 50.83,797.73 52.51,801.06 54.36,804.30 56.39,807.43 58.61,810.43 60.99,813.31 63.53,816.05 66.21,818.63 69.05,821.07 72.01,823.34 75.10,825.43 78.30,827.35 81.60,829.08 85.01,830.62 88.49,831.97 92.04,833.12 95.65,834.06 99.31,834.80 103.00,835.33 106.72,835.65 110.51,835.75 437.75,835.75"/>
        <lane id="wt_nt_1" index="1" disallow="pedestrian" speed="13.89" length="746.94" width="3.25" shape="1.62,462.25 1.62,648.62 1.72,652.30 2.02,655.96 2.50,659.59 3.19,663.19 4.07,666.76 5.14,670.29 45.58,791.60 46.92,795.27 48.45,798.83 50.19,802.30 52.12,805.67 54.24,808.92 56.54,812.05 59.01,815.04 61.65,817.89 64.44,820.58 67.39,823.11 70.47,825.47 73.68,827.65 77.01,829.64 80.45,831.44 83.99,833.04 87.61,834.45 91.30,835.64 95.06,836.62 98.87,837.39 102.70,837.93 106.57,838.27 110.47,838.38 437.75,838.38"/>
    </edge>
    <edge id="wt_wm" from="wt" to="wm" priority="2" type="arm" shape="0.00,450.00 82.46,450.00 86.21,449.86 89.93,449.44 93.61,448.74 97.23,447.77 100.77,446.53 104.20,445.03 107.51,443.27 110.68,441.27 113.70,439.04 136.30,420.96 139.32,418.73 142.49,416.73 145.80,414.97 149.23,413.47 152.77,412.23 156.39,411.26 160.07,410.56 163.79,410.14 167.54,410.00 220.00,410.00">
        <lane id="wt_wm_0" index="0" allow="pedestrian" speed="11.11" length="207.08" width="2.00" shape="12.25,445.75 82.38,445.75 85.89,445.62 89.29,445.23 92.66,444.59 95.98,443.71 99.21,442.57 102.35,441.20 105.38,439.59 108.28,437.76 111.11,435.67 133.71,417.59 136.92,415.22 140.36,413.05 143.95,411.14 147.67,409.51 151.52,408.17 155.44,407.11 159.43,406.35 163.47,405.90 167.46,405.75 208.00,405.75"/>
        <lane id="wt_wm_1" index="1" disallow="pedestrian" speed="11.11" length="207.08" width="3.25" shape="12.25,448.38 82.43,448.38 86.09,448.24 89.69,447.83 93.25,447.15 96.75,446.22 100.18,445.02 103.49,443.57 106.69,441.86 109.76,439.93 112.71,437.75 135.31,419.67 138.40,417.39 141.67,415.32 145.09,413.51 148.64,411.96 152.29,410.68 156.03,409.67 159.83,408.95 163.67,408.52 167.51,408.38 208.00,408.38"/>
    </edge>
    <edge id="wt_ysw" from="wt" to="ysw" priority="3" type="ring" shape="0.00,450.00 0.00,140.79 0.11,136.93 0.43,133.07 0.96,129.24 1.70,125.45 2.65,121.70 3.81,118.01 5.17,114.39 6.73,110.85 8.48,107.40 10.42,104.05 12.54,100.82 14.83,97.70 17.30,94.72 19.92,91.88 22.70,89.19 99.93,18.40 102.95,15.79 106.11,13.35 109.41,11.09 112.83,9.03 116.37,7.17 120.00,5.51 123.72,4.06 127.52,2.83 131.39,1.82 135.30,1.02 139.26,0.46 143.24,0.11 147.23,0.00 280.00,0.00">
        <lane id="wt_ysw_0" index="0" allow="pedestrian" speed="13.89" length="638.35" width="2.00" shape="-4.25,437.75 -4.25,140.73 -4.13,136.69 -3.80,132.60 -3.23,128.54 -2.45,124.52 -1.44,120.54 -0.21,116.62 1.23,112.78 2.89,109.03 4.74,105.37 6.80,101.82 9.05,98.39 11.48,95.08 14.10,91.92 16.88,88.91 19.79,86.10 97.10,15.23 100.26,12.50 103.61,9.91 107.11,7.51 110.74,5.33 114.50,3.35 118.34,1.59 122.29,0.05 126.33,-1.25 130.43,-2.32 134.58,-3.17 138.78,-3.76 143.00,-4.13 147.17,-4.25 269.30,-4.25"/>
        <lane id="wt_ysw_1" index="1" disallow="pedestrian" speed="13.89" length="638.35" width="3.25" shape="-1.62,437.75 -1.62,140.77 -1.51,136.84 -1.19,132.89 -0.64,128.97 0.11,125.09 1.09,121.26 2.27,117.48 3.66,113.78 5.26,110.15 7.05,106.62 9.04,103.20 11.20,99.89 13.55,96.70 16.08,93.65 18.76,90.74 21.59,88.01 98.85,17.19 101.92,14.53 105.15,12.04 108.53,9.72 112.03,7.61 115.65,5.71 119.37,4.01 123.17,2.53 127.06,1.27 131.02,0.24 135.02,-0.58 139.07,-1.15 143.15,-1.51 147.21,-1.62 269.30,-1.62"/>
    </edge>
    <edge id="yj_ra_s" from="yj" to="ra_s" priority="2" type="arm">
        <lane id="yj_ra_s_0" index="0" allow="pedestrian" speed="11.11" length="153.31" width="2.00" shape="454.25,226.73 454.25,380.04"/>
        <lane id="yj_ra_s_1" index="1" disallow="pedestrian" speed="11.11" length="153.31" width="3.25" shape="451.62,226.73 451.62,380.04"/>
    </edge>
    <edge id="yj_yse" from="yj" to="yse" priority="2" type="arm" shape="450.00,220.00 461.90,175.71 462.98,172.13 464.28,168.63 465.80,165.22 467.52,161.91 469.45,158.71 471.57,155.64 473.89,152.71 476.37,149.92 479.03,147.30 481.85,144.84 484.81,142.57 487.91,140.48 580.56,82.23 583.86,79.99 587.01,77.54 589.99,74.89 592.78,72.05 595.38,69.03 597.77,65.84 599.95,62.50 601.90,59.02 603.62,55.42 605.09,51.71 606.31,47.92 620.00,0.00">
        <lane id="yj_yse_0" index="0" allow="pedestrian" speed="11.11" length="253.86" width="2.00" shape="452.65,193.75 457.81,174.54 458.95,170.78 460.34,167.02 461.97,163.37 463.81,159.83 465.88,156.40 468.15,153.11 470.63,149.98 473.29,146.99 476.14,144.18 479.16,141.55 482.33,139.12 485.59,136.92 578.23,78.67 581.36,76.55 584.29,74.27 587.06,71.81 589.65,69.17 592.07,66.37 594.29,63.40 596.31,60.30 598.12,57.06 599.72,53.72 601.09,50.27 602.24,46.68 612.08,12.26"/>
        <lane id="yj_yse_1" index="1" disallow="pedestrian" speed="11.11" length="253.86" width="3.25" shape="455.19,194.43 460.34,175.26 461.44,171.61 462.77,168.02 464.34,164.51 466.10,161.11 468.08,157.83 470.26,154.67 472.64,151.66 475.19,148.80 477.92,146.11 480.82,143.58 483.86,141.25 487.02,139.12 579.67,80.87 582.90,78.68 585.97,76.29 588.87,73.71 591.58,70.95 594.11,68.01 596.44,64.91 598.56,61.66 600.46,58.27 602.13,54.77 603.56,51.16 604.75,47.45 614.60,12.98"/>
    </edge>
    <edge id="yj_ysw" from="yj" to="ysw" priority="1" type="crescent" shape="450.00,220.00 438.10,175.71 437.02,172.13 435.72,168.63 434.20,165.22 432.48,161.91 430.55,158.71 428.43,155.64 426.11,152.71 423.63,149.92 420.97,147.30 418.15,144.84 415.19,142.57 412.09,140.48 319.44,82.23 316.14,79.99 312.99,77.54 310.01,74.89 307.22,72.05 304.62,69.03 302.23,65.84 300.05,62.50 298.10,59.02 296.38,55.42 294.91,51.71 293.69,47.92 280.00,0.00">
        <lane id="yj_ysw_0" index="0" allow="pedestrian" speed="8.33" length="253.78" width="2.00" shape="439.36,195.82 434.25,176.81 433.23,173.41 432.01,170.14 430.60,166.96 428.99,163.87 427.19,160.88 425.21,158.02 423.04,155.28 420.73,152.68 418.25,150.23 415.62,147.94 412.85,145.82 409.91,143.83 317.25,85.58 313.79,83.23 310.43,80.62 307.25,77.79 304.27,74.76 301.50,71.54 298.95,68.13 296.63,64.57 294.55,60.86 292.71,57.02 291.14,53.06 289.86,49.08 279.97,14.45"/>
        <lane id="yj_ysw_1" index="1" disallow="pedestrian" speed="8.33" length="253.78" width="3.00" shape="441.78,195.18 436.66,176.12 435.60,172.61 434.33,169.20 432.85,165.87 431.17,162.64 429.29,159.52 427.22,156.53 424.96,153.67 422.54,150.95 419.95,148.40 417.20,146.00 414.31,143.79 411.27,141.74 318.62,83.49 315.26,81.20 312.03,78.69 308.98,75.98 306.12,73.07 303.45,69.97 301.00,66.70 298.77,63.28 296.77,59.71 295.00,56.02 293.50,52.22 292.25,48.36 282.37,13.77"/>
    </edge>
    <edge id="yse_et" from="yse" to="et" priority="3" type="ring" shape="620.00,0.00 767.89,0.00 771.82,0.13 775.73,0.51 779.61,1.16 783.43,2.05 787.20,3.19 790.87,4.58 794.45,6.20 797.92,8.06 801.25,10.13 804.45,12.42 807.48,14.92 810.35,17.61 813.04,20.48 815.53,23.52 817.81,26.72 849.92,74.88 851.99,78.21 853.83,81.67 855.45,85.24 856.83,88.91 857.96,92.66 858.85,96.48 859.49,100.35 859.87,104.25 860.00,108.17 860.00,241.83 860.13,245.75 860.51,249.65 861.15,253.52 862.04,257.34 863.17,261.09 864.55,264.76 866.17,268.33 868.01,271.79 870.08,275.12 889.92,304.88 891.99,308.21 893.83,311.67 895.45,315.24 896.83,318.91 897.96,322.66 898.85,326.48 899.49,330.35 899.87,334.25 900.00,338.17 900.00,410.00">
        <lane id="yse_et_0" index="0" allow="pedestrian" speed="13.89" length="593.24" width="2.00" shape="630.96,-4.25 767.96,-4.25 772.10,-4.11 776.29,-3.71 780.44,-3.01 784.53,-2.06 788.57,-0.84 792.50,0.65 796.33,2.39 800.05,4.38 803.61,6.59 807.04,9.05 810.29,11.73 813.36,14.60 816.24,17.68 818.91,20.94 821.31,24.31 853.49,72.58 855.68,76.09 857.65,79.79 859.38,83.61 860.86,87.55 862.07,91.56 863.02,95.65 863.71,99.80 864.11,103.97 864.25,108.10 864.25,241.76 864.37,245.47 864.73,249.10 865.32,252.69 866.15,256.24 867.20,259.73 868.48,263.13 869.99,266.45 871.70,269.67 873.65,272.82 893.49,302.58 895.68,306.09 897.65,309.79 899.38,313.61 900.86,317.55 902.07,321.56 903.02,325.65 903.71,329.80 904.11,333.97 904.25,338.10 904.25,397.75"/>
        <lane id="yse_et_1" index="1" disallow="pedestrian" speed="13.89" length="593.24" width="3.25" shape="630.96,-1.62 767.92,-1.62 771.93,-1.49 775.94,-1.10 779.93,-0.43 783.85,0.48 787.72,1.65 791.49,3.08 795.17,4.74 798.73,6.65 802.15,8.78 805.44,11.13 808.55,13.70 811.50,16.46 814.26,19.41 816.82,22.53 819.15,25.80 851.29,74.00 853.40,77.40 855.29,80.95 856.95,84.62 858.37,88.39 859.53,92.24 860.44,96.16 861.10,100.14 861.49,104.14 861.62,108.14 861.62,241.80 861.75,245.64 862.12,249.44 862.74,253.20 863.61,256.92 864.71,260.57 866.05,264.14 867.63,267.61 869.42,270.98 871.45,274.24 891.29,304.00 893.40,307.40 895.29,310.95 896.95,314.62 898.37,318.39 899.53,322.24 900.44,326.16 901.10,330.14 901.49,334.14 901.62,338.14 901.62,397.75"/>
    </edge>
    <edge id="yse_yj" from="yse" to="yj" priority="2" type="arm" shape="620.00,0.00 606.31,47.92 605.09,51.71 603.62,55.42 601.90,59.02 599.95,62.50 597.77,65.84 595.38,69.03 592.78,72.05 589.99,74.89 587.01,77.54 583.86,79.99 580.56,82.23 487.91,140.48 484.81,142.57 481.85,144.84 479.03,147.30 476.37,149.92 473.89,152.71 471.57,155.64 469.45,158.71 467.52,161.91 465.80,165.22 464.28,168.63 462.98,172.13 461.90,175.71 450.00,220.00">
        <lane id="yse_yj_0" index="0" allow="pedestrian" speed="11.11" length="253.77" width="2.00" shape="620.25,14.59 610.38,49.16 609.09,53.15 607.52,57.12 605.68,60.98 603.59,64.70 601.25,68.28 598.69,71.69 595.91,74.93 592.92,77.97 589.73,80.81 586.36,83.43 582.89,85.79 490.23,144.04 487.29,146.02 484.54,148.13 481.92,150.42 479.45,152.85 477.15,155.44 474.99,158.17 473.02,161.02 471.23,163.99 469.63,167.07 468.22,170.24 467.01,173.48 465.99,176.88 460.86,195.95"/>
        <lane id="yse_yj_1" index="1" disallow="pedestrian" speed="11.11" length="253.77" width="3.25" shape="617.73,13.87 607.87,48.39 606.62,52.26 605.11,56.07 603.34,59.77 601.34,63.34 599.10,66.77 596.65,70.05 593.98,73.15 591.11,76.07 588.05,78.79 584.82,81.30 581.45,83.59 488.80,141.84 485.76,143.89 482.88,146.10 480.14,148.49 477.55,151.04 475.14,153.76 472.88,156.61 470.82,159.59 468.94,162.71 467.26,165.93 465.79,169.24 464.52,172.65 463.46,176.16 458.33,195.27"/>
    </edge>
    <edge id="yse_ysw" from="yse" to="ysw" priority="3" type="ring">
        <lane id="yse_ysw_0" index="0" allow="pedestrian" speed="13.89" length="312.34" width="2.00" shape="606.04,4.25 293.70,4.25"/>
        <lane id="yse_ysw_1" index="1" disallow="pedestrian" speed="13.89" length="312.34" width="3.25" shape="606.04,1.63 293.70,1.63"/>
    </edge>
    <edge id="ysw_wt" from="ysw" to="wt" priority="3" type="ring" shape="280.00,0.00 147.23,0.00 143.24,0.11 139.26,0.46 135.30,1.02 131.39,1.82 127.52,2.83 123.72,4.06 120.00,5.51 116.37,7.17 112.83,9.03 109.41,11.09 106.11,13.35 102.95,15.79 99.93,18.40 22.70,89.19 19.92,91.88 17.30,94.72 14.83,97.70 12.54,100.82 10.42,104.05 8.48,107.40 6.73,110.85 5.17,114.39 3.81,118.01 2.65,121.70 1.70,125.45 0.96,129.24 0.43,133.07 0.11,136.93 0.00,140.79 0.00,450.00">
        <lane id="ysw_wt_0" index="0" allow="pedestrian" speed="13.89" length="629.12" width="2.00" shape="269.30,4.25 147.29,4.25 143.48,4.35 139.74,4.68 136.02,5.21 132.35,5.96 128.71,6.91 125.15,8.07 121.66,9.43 118.24,10.99 114.92,12.73 111.71,14.67 108.61,16.79 105.64,19.08 102.76,21.57 25.61,92.28 22.96,94.85 20.50,97.52 18.18,100.32 16.03,103.25 14.04,106.28 12.22,109.43 10.57,112.67 9.11,116.00 7.83,119.40 6.74,122.86 5.85,126.38 5.15,129.94 4.66,133.54 4.35,137.17 4.25,140.85 4.25,437.75"/>
        <lane id="ysw_wt_1" index="1" disallow="pedestrian" speed="13.89" length="629.12" width="3.25" shape="269.30,1.62 147.25,1.62 143.33,1.73 139.45,2.07 135.58,2.62 131.76,3.40 127.98,4.39 124.27,5.59 120.63,7.01 117.09,8.63 113.63,10.45 110.29,12.46 107.07,14.66 103.98,17.05 101.01,19.61 23.81,90.37 21.08,93.02 18.52,95.79 16.11,98.70 13.88,101.75 11.80,104.90 9.91,108.18 8.20,111.55 6.68,115.00 5.35,118.54 4.21,122.14 3.29,125.81 2.56,129.51 2.05,133.25 1.73,137.02 1.62,140.81 1.62,437.75"/>
    </edge>
    <edge id="ysw_yj" from="ysw" to="yj" priority="1" type="crescent" shape="280.00,0.00 293.69,47.92 294.91,51.71 296.38,55.42 298.10,59.02 300.05,62.50 302.23,65.84 304.62,69.03 307.22,72.05 310.01,74.89 312.99,77.54 316.14,79.99 319.44,82.23 412.09,140.48 415.19,142.57 418.15,144.84 420.97,147.30 423.63,149.92 426.11,152.71 428.43,155.64 430.55,158.71 432.48,161.91 434.20,165.22 435.72,168.63 437.02,172.13 438.10,175.71 450.00,220.00">
        <lane id="ysw_yj_0" index="0" allow="pedestrian" speed="8.33" length="253.86" width="2.00" shape="287.66,12.26 297.52,46.76 298.68,50.36 300.05,53.82 301.65,57.18 303.47,60.43 305.51,63.55 307.74,66.52 310.17,69.34 312.77,71.99 315.55,74.46 318.49,76.75 321.63,78.88 414.27,137.13 417.53,139.32 420.68,141.74 423.69,144.37 426.53,147.16 429.18,150.14 431.65,153.26 433.91,156.54 435.97,159.95 437.80,163.48 439.43,167.12 440.81,170.85 441.95,174.61 447.09,193.75"/>
        <lane id="ysw_yj_1" index="1" disallow="pedestrian" speed="8.33" length="253.86" width="3.00" shape="285.26,12.94 295.13,47.48 296.32,51.20 297.76,54.82 299.43,58.33 301.33,61.72 303.46,64.98 305.79,68.09 308.32,71.03 311.04,73.80 313.95,76.39 317.02,78.78 320.26,80.97 412.91,139.22 416.07,141.35 419.10,143.68 421.99,146.20 424.72,148.89 427.26,151.75 429.64,154.75 431.81,157.90 433.79,161.18 435.55,164.57 437.11,168.06 438.44,171.65 439.54,175.30 444.67,194.40"/>
    </edge>
    <edge id="ysw_yse" from="ysw" to="yse" priority="3" type="ring">
        <lane id="ysw_yse_0" index="0" allow="pedestrian" speed="13.89" length="312.34" width="2.00" shape="293.70,-4.25 606.04,-4.25"/>
        <lane id="ysw_yse_1" index="1" disallow="pedestrian" speed="13.89" length="312.34" width="3.25" shape="293.70,-1.63 606.04,-1.63"/>
    </edge>

    <junction id="et" type="priority" x="900.00" y="410.00" incLanes="nt_et_0 nt_et_1 yse_et_0 yse_et_1 ra_e_et_0 ra_e_et_1 :et_w1_0 :et_w2_0 :et_w0_0" intLanes=":et_6_0 :et_1_0 :et_2_0 :et_7_0 :et_4_0 :et_5_0 :et_c0_0 :et_c1_0 :et_c2_0" shape="894.75,422.25 905.25,422.25 905.25,397.75 894.75,397.75 894.40,400.52 893.97,401.64 893.37,402.59 892.59,403.37 891.64,403.97 890.52,404.40 889.22,404.66 887.75,404.75 887.75,415.25 890.52,415.60 891.64,416.03 892.59,416.63 893.37,417.41 893.97,418.36 894.40,419.48 894.66,420.78" radius="7.00">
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
    <junction id="nm" type="priority" x="450.00" y="640.00" incLanes="nt_nm_0 nt_nm_1 ra_n_nm_0 ra_n_nm_1 wm_nm_0 wm_nm_1 :nm_w1_0 :nm_w2_0 :nm_w0_0" intLanes=":nm_6_0 :nm_1_0 :nm_2_0 :nm_7_0 :nm_4_0 :nm_5_0 :nm_c0_0 :nm_c1_0 :nm_c2_0" shape="444.75,652.00 455.25,652.00 455.25,628.00 444.75,628.00 444.40,630.77 443.97,631.89 443.37,632.84 442.59,633.62 441.64,634.22 440.52,634.65 439.22,634.91 437.75,635.00 437.75,645.00 440.52,645.35 441.64,645.78 442.59,646.38 443.37,647.16 443.97,648.11 444.40,649.23 444.66,650.53" radius="7.00">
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
    <junction id="nt" type="priority" x="450.00" y="840.00" incLanes="et_nt_0 et_nt_1 nm_nt_0 nm_nt_1 wt_nt_0 wt_nt_1 :nt_w1_0 :nt_w2_0 :nt_w0_0" intLanes=":nt_0_0 :nt_6_0 :nt_2_0 :nt_3_0 :nt_7_0 :nt_5_0 :nt_c0_0 :nt_c1_0 :nt_c2_0" shape="462.25,845.25 462.25,834.75 459.48,834.40 458.36,833.97 457.41,833.37 456.63,832.59 456.03,831.64 455.60,830.52 455.34,829.22 455.25,827.75 444.75,827.75 444.40,830.52 443.97,831.64 443.37,832.59 442.59,833.37 441.64,833.97 440.52,834.40 439.22,834.66 437.75,834.75 437.75,845.25" radius="7.00">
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
    <junction id="ra_e" type="priority" x="470.00" y="410.00" incLanes="et_ra_e_0 et_ra_e_1 ra_s_ra_e_0 ra_s_ra_e_1 :ra_e_w1_0" intLanes=":ra_e_0_0 :ra_e_3_0 :ra_e_2_0 :ra_e_c0_0" shape="479.96,415.25 479.96,404.75 477.75,404.45 476.70,404.08 475.69,403.55 474.71,402.88 473.77,402.05 472.87,401.08 472.00,399.95 471.14,398.62 464.40,399.24 465.98,401.63 467.16,404.02 467.94,406.41 468.34,408.80 468.34,411.20 467.94,413.59 467.16,415.98 465.98,418.37 464.40,420.76 471.14,421.38 472.87,418.92 473.77,417.95 474.71,417.12 475.69,416.45 476.70,415.92 477.75,415.55 478.83,415.32" radius="6.55">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="ra_n" type="priority" x="450.00" y="430.00" incLanes="nm_ra_n_0 nm_ra_n_1 ra_e_ra_n_0 ra_e_ra_n_1 :ra_n_w1_0" intLanes=":ra_n_0_0 :ra_n_3_0 :ra_n_2_0 :ra_n_c0_0" shape="444.75,439.96 455.25,439.96 455.55,437.75 455.92,436.70 456.45,435.69 457.12,434.71 457.95,433.77 458.92,432.87 460.05,432.00 461.38,431.14 460.76,424.40 458.37,425.98 455.98,427.16 453.59,427.94 451.20,428.34 448.80,428.34 446.41,427.94 444.02,427.16 441.63,425.98 439.24,424.40 438.62,431.14 441.08,432.87 442.05,433.77 442.88,434.71 443.55,435.69 444.08,436.70 444.45,437.75 444.68,438.83" radius="6.55">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="ra_s" type="priority" x="450.00" y="390.00" incLanes="yj_ra_s_0 yj_ra_s_1 ra_w_ra_s_0 ra_w_ra_s_1 :ra_s_w1_0" intLanes=":ra_s_0_0 :ra_s_3_0 :ra_s_2_0 :ra_s_c0_0" shape="460.76,395.60 461.38,388.86 458.92,387.13 457.95,386.23 457.12,385.29 456.45,384.31 455.92,383.30 455.55,382.25 455.32,381.17 455.25,380.04 444.75,380.04 444.45,382.25 444.08,383.30 443.55,384.31 442.88,385.29 442.05,386.23 441.08,387.13 439.95,388.00 438.62,388.86 439.24,395.60 441.63,394.02 444.02,392.84 446.41,392.06 448.80,391.66 451.20,391.66 453.59,392.06 455.98,392.84 458.37,394.02" radius="6.55">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="ra_w" type="priority" x="430.00" y="410.00" incLanes="ra_n_ra_w_0 ra_n_ra_w_1 wm_ra_w_0 wm_ra_w_1 :ra_w_w0_0" intLanes=":ra_w_3_0 :ra_w_1_0 :ra_w_2_0 :ra_w_c0_0" shape="428.86,421.38 435.60,420.76 434.02,418.37 432.84,415.98 432.06,413.59 431.66,411.20 431.66,408.80 432.06,406.41 432.84,404.02 434.02,401.63 435.60,399.24 428.86,398.62 427.13,401.08 426.23,402.05 425.29,402.88 424.31,403.55 423.30,404.08 422.25,404.45 421.17,404.68 420.04,404.75 420.04,415.25 422.25,415.55 423.30,415.92 424.31,416.45 425.29,417.12 426.23,417.95 427.13,418.92 428.00,420.05" radius="6.55">
        <request index="0" response="1000" foes="1000" cont="1"/>
        <request index="1" response="0000" foes="0100" cont="0"/>
        <request index="2" response="1010" foes="1010" cont="0"/>
        <request index="3" response="0000" foes="0101" cont="0"/>
    </junction>
    <junction id="wm" type="priority" x="220.00" y="410.00" incLanes="nm_wm_0 nm_wm_1 ra_w_wm_0 ra_w_wm_1 wt_wm_0 wt_wm_1 :wm_w1_0 :wm_w2_0 :wm_w0_0" intLanes=":wm_0_0 :wm_1_0 :wm_6_0 :wm_3_0 :wm_4_0 :wm_7_0 :wm_c0_0 :wm_c1_0 :wm_c2_0" shape="215.00,422.25 225.00,422.25 225.35,419.48 225.78,418.36 226.38,417.41 227.16,416.63 228.11,416.03 229.23,415.60 230.53,415.34 232.00,415.25 232.00,404.75 208.00,404.75 208.00,415.25 210.77,415.60 211.89,416.03 212.84,416.63 213.62,417.41 214.22,418.36 214.65,419.48 214.91,420.78" radius="7.00">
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
    <junction id="wt" type="priority" x="0.00" y="450.00" incLanes="nt_wt_0 nt_wt_1 wm_wt_0 wm_wt_1 ysw_wt_0 ysw_wt_1 :wt_w1_0 :wt_w2_0 :wt_w0_0" intLanes=":wt_0_0 :wt_6_0 :wt_2_0 :wt_3_0 :wt_7_0 :wt_5_0 :wt_c0_0 :wt_c1_0 :wt_c2_0" shape="-5.25,462.25 5.25,462.25 5.60,459.48 6.03,458.36 6.63,457.41 7.41,456.63 8.36,456.03 9.48,455.60 10.78,455.34 12.25,455.25 12.25,444.75 9.48,444.40 8.36,443.97 7.41,443.37 6.63,442.59 6.03,441.64 5.60,440.52 5.34,439.22 5.25,437.75 -5.25,437.75" radius="7.00">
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
    <junction id="yj" type="priority" x="450.00" y="220.00" incLanes="ra_s_yj_0 ra_s_yj_1 yse_yj_0 yse_yj_1 ysw_yj_0 ysw_yj_1 :yj_w1_0 :yj_w2_0 :yj_w0_0" intLanes=":yj_6_0 :yj_1_0 :yj_2_0 :yj_7_0 :yj_4_0 :yj_5_0 :yj_c0_0 :yj_c1_0 :yj_c2_0" shape="444.75,226.73 455.25,226.73 455.34,222.07 455.61,218.32 456.06,215.23 456.66,212.54 457.42,210.00 458.32,207.36 459.36,204.35 460.54,200.72 461.83,196.21 451.69,193.49 448.05,193.49 438.40,196.08 439.68,200.60 440.84,204.24 441.85,207.27 442.72,209.93 443.44,212.49 444.01,215.19 444.42,218.29 444.67,222.05" radius="7.00">
        <request index="0" response="000000000" foes="101001000" cont="1"/>
        <request index="1" response="000000000" foes="011111000" cont="0"/>
        <request index="2" response="000000000" foes="011100000" cont="0"/>
        <request index="3" response="100000011" foes="110100011" cont="1"/>
        <request index="4" response="010000010" foes="110000010" cont="0"/>
        <request index="5" response="000001110" foes="101001110" cont="0"/>
        <request index="6" response="000100111" foes="000100111" cont="0"/>
        <request index="7" response="000001110" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="yse" type="priority" x="620.00" y="0.00" incLanes="et_yse_0 et_yse_1 ysw_yse_0 ysw_yse_1 yj_yse_0 yj_yse_1 :yse_w1_0 :yse_w2_0 :yse_w0_0" intLanes=":yse_6_0 :yse_1_0 :yse_2_0 :yse_7_0 :yse_4_0 :yse_5_0 :yse_c0_0 :yse_c1_0 :yse_c2_0" shape="630.96,5.25 630.96,-5.25 606.04,-5.25 606.04,5.25 608.71,5.58 609.72,6.00 610.50,6.58 611.06,7.33 611.41,8.24 611.53,9.32 611.43,10.57 611.12,11.98 621.21,14.87 621.88,12.85 622.64,11.07 623.52,9.52 624.50,8.22 625.58,7.15 626.77,6.32 628.06,5.72 629.46,5.37" radius="7.00">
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
    <junction id="ysw" type="priority" x="280.00" y="0.00" incLanes="yj_ysw_0 yj_ysw_1 yse_ysw_0 yse_ysw_1 wt_ysw_0 wt_ysw_1 :ysw_w1_0 :ysw_w2_0 :ysw_w0_0" intLanes=":ysw_0_0 :ysw_1_0 :ysw_6_0 :ysw_3_0 :ysw_4_0 :ysw_7_0 :ysw_c0_0 :ysw_c1_0 :ysw_c2_0" shape="279.01,14.73 288.62,11.98 288.21,9.32 288.33,8.24 288.68,7.33 289.24,6.58 290.02,6.00 291.03,5.58 292.25,5.33 293.70,5.25 293.70,-5.25 269.30,-5.25 269.30,5.25 272.20,5.72 273.49,6.30 274.67,7.12 275.75,8.18 276.73,9.46 277.59,10.98 278.35,12.74" radius="7.00">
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

    <junction id=":et_6_0" type="internal" x="891.75" y="412.20" incLanes=":et_0_0" intLanes=":et_3_0 :et_c0_0 :et_c2_0"/>
    <junction id=":et_7_0" type="internal" x="900.89" y="402.89" incLanes=":et_3_0 nt_et_1" intLanes=":et_0_0 :et_1_0 :et_5_0 :et_c1_0 :et_c2_0"/>
    <junction id=":nm_6_0" type="internal" x="441.75" y="642.06" incLanes=":nm_0_0" intLanes=":nm_3_0 :nm_c0_0 :nm_c2_0"/>
    <junction id=":nm_7_0" type="internal" x="450.89" y="633.00" incLanes=":nm_3_0 nt_nm_1" intLanes=":nm_0_0 :nm_1_0 :nm_5_0 :nm_c1_0 :nm_c2_0"/>
    <junction id=":nt_6_0" type="internal" x="457.11" y="840.89" incLanes=":nt_1_0 wt_nt_1" intLanes=":nt_3_0 :nt_4_0 :nt_5_0 :nt_c0_0 :nt_c1_0"/>
    <junction id=":nt_7_0" type="internal" x="447.80" y="831.75" incLanes=":nt_4_0" intLanes=":nt_1_0 :nt_c1_0 :nt_c2_0"/>
    <junction id=":ra_e_3_0" type="internal" x="475.96" y="407.63" incLanes=":ra_e_1_0" intLanes=":ra_e_c0_0"/>
    <junction id=":ra_n_3_0" type="internal" x="452.37" y="435.96" incLanes=":ra_n_1_0" intLanes=":ra_n_c0_0"/>
    <junction id=":ra_s_3_0" type="internal" x="447.63" y="384.04" incLanes=":ra_s_1_0" intLanes=":ra_s_c0_0"/>
    <junction id=":ra_w_3_0" type="internal" x="424.04" y="412.37" incLanes=":ra_w_0_0" intLanes=":ra_w_c0_0"/>
    <junction id=":wm_6_0" type="internal" x="222.06" y="418.25" incLanes=":wm_2_0" intLanes=":wm_5_0 :wm_c0_0 :wm_c1_0"/>
    <junction id=":wm_7_0" type="internal" x="213.00" y="409.11" incLanes=":wm_5_0 ra_w_wm_1" intLanes=":wm_1_0 :wm_2_0 :wm_3_0 :wm_c0_0 :wm_c2_0"/>
    <junction id=":wt_6_0" type="internal" x="-0.89" y="457.11" incLanes=":wt_1_0 ysw_wt_1" intLanes=":wt_3_0 :wt_4_0 :wt_5_0 :wt_c0_0 :wt_c1_0"/>
    <junction id=":wt_7_0" type="internal" x="8.25" y="447.80" incLanes=":wt_4_0" intLanes=":wt_1_0 :wt_c1_0 :wt_c2_0"/>
    <junction id=":yj_6_0" type="internal" x="442.85" y="199.03" incLanes=":yj_0_0" intLanes=":yj_3_0 :yj_c0_0 :yj_c2_0"/>
    <junction id=":yj_7_0" type="internal" x="456.93" y="197.40" incLanes=":yj_3_0 ra_s_yj_1" intLanes=":yj_0_0 :yj_1_0 :yj_5_0 :yj_c1_0 :yj_c2_0"/>
    <junction id=":yse_6_0" type="internal" x="619.22" y="10.14" incLanes=":yse_0_0" intLanes=":yse_3_0 :yse_c0_0 :yse_c2_0"/>
    <junction id=":yse_7_0" type="internal" x="611.17" y="-0.89" incLanes=":yse_3_0 et_yse_1" intLanes=":yse_0_0 :yse_1_0 :yse_5_0 :yse_c1_0 :yse_c2_0"/>
    <junction id=":ysw_6_0" type="internal" x="284.70" y="8.94" incLanes=":ysw_2_0" intLanes=":ysw_5_0 :ysw_c0_0 :ysw_c1_0"/>
    <junction id=":ysw_7_0" type="internal" x="273.69" y="-0.89" incLanes=":ysw_5_0 yse_ysw_1" intLanes=":ysw_1_0 :ysw_2_0 :ysw_3_0 :ysw_c0_0 :ysw_c2_0"/>

    <connection from="et_nt" to="nt_wt" fromLane="1" toLane="1" via=":nt_0_0" dir="s" state="M"/>
    <connection from="et_nt" to="nt_nm" fromLane="1" toLane="1" via=":nt_1_0" dir="l" state="m"/>
    <connection from="et_ra_e" to="ra_e_ra_n" fromLane="1" toLane="1" via=":ra_e_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="et_yse" to="yse_yj" fromLane="1" toLane="1" via=":yse_0_0" dir="r" state="m"/>
    <connection from="et_yse" to="yse_ysw" fromLane="1" toLane="1" via=":yse_1_0" dir="s" state="M"/>
    <connection from="nm_nt" to="nt_et" fromLane="1" toLane="1" via=":nt_2_0" dir="r" state="m"/>
    <connection from="nm_nt" to="nt_wt" fromLane="1" toLane="1" via=":nt_3_0" dir="l" state="m"/>
    <connection from="nm_ra_n" to="ra_n_ra_w" fromLane="1" toLane="1" via=":ra_n_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="nm_wm" to="wm_wt" fromLane="1" toLane="1" via=":wm_0_0" dir="r" state="m"/>
    <connection from="nm_wm" to="wm_ra_w" fromLane="1" toLane="1" via=":wm_1_0" dir="l" state="m"/>
    <connection from="nt_et" to="et_ra_e" fromLane="1" toLane="1" via=":et_0_0" dir="r" state="m"/>
    <connection from="nt_et" to="et_yse" fromLane="1" toLane="1" via=":et_1_0" dir="s" state="M"/>
    <connection from="nt_nm" to="nm_wm" fromLane="1" toLane="1" via=":nm_0_0" dir="r" state="m"/>
    <connection from="nt_nm" to="nm_ra_n" fromLane="1" toLane="1" via=":nm_1_0" dir="s" state="M"/>
    <connection from="nt_wt" to="wt_ysw" fromLane="1" toLane="1" via=":wt_0_0" dir="s" state="M"/>
    <connection from="nt_wt" to="wt_wm" fromLane="1" toLane="1" via=":wt_1_0" dir="l" state="m"/>
    <connection from="ra_e_et" to="et_yse" fromLane="1" toLane="1" via=":et_4_0" dir="r" state="m"/>
    <connection from="ra_e_et" to="et_nt" fromLane="1" toLane="1" via=":et_5_0" dir="l" state="m"/>
    <connection from="ra_e_ra_n" to="ra_n_nm" fromLane="1" toLane="1" via=":ra_n_1_0" dir="r" state="m"/>
    <connection from="ra_e_ra_n" to="ra_n_ra_w" fromLane="1" toLane="1" via=":ra_n_2_0" dir="s" state="M"/>
    <connection from="ra_n_nm" to="nm_nt" fromLane="1" toLane="1" via=":nm_2_0" dir="s" state="M"/>
    <connection from="ra_n_nm" to="nm_wm" fromLane="1" toLane="1" via=":nm_3_0" dir="l" state="m"/>
    <connection from="ra_n_ra_w" to="ra_w_wm" fromLane="1" toLane="1" via=":ra_w_0_0" dir="r" state="m"/>
    <connection from="ra_n_ra_w" to="ra_w_ra_s" fromLane="1" toLane="1" via=":ra_w_1_0" dir="s" state="M"/>
    <connection from="ra_s_ra_e" to="ra_e_et" fromLane="1" toLane="1" via=":ra_e_1_0" dir="r" state="m"/>
    <connection from="ra_s_ra_e" to="ra_e_ra_n" fromLane="1" toLane="1" via=":ra_e_2_0" dir="s" state="M"/>
    <connection from="ra_s_yj" to="yj_ysw" fromLane="1" toLane="1" via=":yj_0_0" dir="R" state="M"/>
    <connection from="ra_s_yj" to="yj_yse" fromLane="1" toLane="1" via=":yj_1_0" dir="s" state="M"/>
    <connection from="ra_w_ra_s" to="ra_s_yj" fromLane="1" toLane="1" via=":ra_s_1_0" dir="r" state="m"/>
    <connection from="ra_w_ra_s" to="ra_s_ra_e" fromLane="1" toLane="1" via=":ra_s_2_0" dir="s" state="M"/>
    <connection from="ra_w_wm" to="wm_nm" fromLane="1" toLane="1" via=":wm_2_0" dir="r" state="m"/>
    <connection from="ra_w_wm" to="wm_wt" fromLane="1" toLane="1" via=":wm_3_0" dir="s" state="M"/>
    <connection from="wm_nm" to="nm_ra_n" fromLane="1" toLane="1" via=":nm_4_0" dir="r" state="m"/>
    <connection from="wm_nm" to="nm_nt" fromLane="1" toLane="1" via=":nm_5_0" dir="l" state="m"/>
    <connection from="wm_ra_w" to="ra_w_ra_s" fromLane="1" toLane="1" via=":ra_w_2_0" dir="r" state="m" visibility="9.00"/>
    <connection from="wm_wt" to="wt_nt" fromLane="1" toLane="1" via=":wt_2_0" dir="r" state="m"/>
    <connection from="wm_wt" to="wt_ysw" fromLane="1" toLane="1" via=":wt_3_0" dir="l" state="m"/>
    <connection from="wt_nt" to="nt_nm" fromLane="1" toLane="1" via=":nt_4_0" dir="r" state="m"/>
    <connection from="wt_nt" to="nt_et" fromLane="1" toLane="1" via=":nt_5_0" dir="s" state="M"/>
    <connection from="wt_wm" to="wm_ra_w" fromLane="1" toLane="1" via=":wm_4_0" dir="s" state="M"/>
    <connection from="wt_wm" to="wm_nm" fromLane="1" toLane="1" via=":wm_5_0" dir="l" state="m"/>
    <connection from="wt_ysw" to="ysw_yse" fromLane="1" toLane="1" via=":ysw_4_0" dir="s" state="M"/>
    <connection from="wt_ysw" to="ysw_yj" fromLane="1" toLane="1" via=":ysw_5_0" dir="l" state="m"/>
    <connection from="yj_ra_s" to="ra_s_ra_e" fromLane="1" toLane="1" via=":ra_s_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="yj_yse" to="yse_ysw" fromLane="1" toLane="1" via=":yse_4_0" dir="r" state="m"/>
    <connection from="yj_yse" to="yse_et" fromLane="1" toLane="1" via=":yse_5_0" dir="l" state="m"/>
    <connection from="yj_ysw" to="ysw_wt" fromLane="1" toLane="1" via=":ysw_0_0" dir="r" state="m"/>
    <connection from="yj_ysw" to="ysw_yse" fromLane="1" toLane="1" via=":ysw_1_0" dir="l" state="m"/>
    <connection from="yse_et" to="et_nt" fromLane="1" toLane="1" via=":et_2_0" dir="s" state="M"/>
    <connection from="yse_et" to="et_ra_e" fromLane="1" toLane="1" via=":et_3_0" dir="l" state="m"/>
    <connection from="yse_yj" to="yj_ra_s" fromLane="1" toLane="1" via=":yj_2_0" dir="s" state="M"/>
    <connection from="yse_yj" to="yj_ysw" fromLane="1" toLane="1" via=":yj_3_0" dir="l" state="m"/>
    <connection from="yse_ysw" to="ysw_yj" fromLane="1" toLane="1" via=":ysw_2_0" dir="r" state="m"/>
    <connection from="yse_ysw" to="ysw_wt" fromLane="1" toLane="1" via=":ysw_3_0" dir="s" state="M"/>
    <connection from="ysw_wt" to="wt_wm" fromLane="1" toLane="1" via=":wt_4_0" dir="r" state="m"/>
    <connection from="ysw_wt" to="wt_nt" fromLane="1" toLane="1" via=":wt_5_0" dir="s" state="M"/>
    <connection from="ysw_yj" to="yj_yse" fromLane="1" toLane="1" via=":yj_4_0" dir="r" state="m"/>
    <connection from="ysw_yj" to="yj_ra_s" fromLane="1" toLane="1" via=":yj_5_0" dir="s" state="m"/>
    <connection from="ysw_yse" to="yse_et" fromLane="1" toLane="1" via=":yse_2_0" dir="s" state="M"/>
    <connection from="ysw_yse" to="yse_yj" fromLane="1" toLane="1" via=":yse_3_0" dir="l" state="m"/>

    <connection from=":et_0" to="et_ra_e" fromLane="0" toLane="1" via=":et_6_0" dir="r" state="m"/>
    <connection from=":et_6" to="et_ra_e" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":et_1" to="et_yse" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":et_2" to="et_nt" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":et_3" to="et_ra_e" fromLane="0" toLane="1" via=":et_7_0" dir="l" state="m"/>
    <connection from=":et_7" to="et_ra_e" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":et_4" to="et_yse" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":et_5" to="et_nt" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":nm_0" to="nm_wm" fromLane="0" toLane="1" via=":nm_6_0" dir="r" state="m"/>
    <connection from=":nm_6" to="nm_wm" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":nm_1" to="nm_ra_n" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":nm_2" to="nm_nt" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":nm_3" to="nm_wm" fromLane="0" toLane="1" via=":nm_7_0" dir="l" state="m"/>
    <connection from=":nm_7" to="nm_wm" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":nm_4" to="nm_ra_n" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":nm_5" to="nm_nt" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":nt_0" to="nt_wt" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":nt_1" to="nt_nm" fromLane="0" toLane="1" via=":nt_6_0" dir="l" state="m"/>
    <connection from=":nt_6" to="nt_nm" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":nt_2" to="nt_et" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":nt_3" to="nt_wt" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":nt_4" to="nt_nm" fromLane="0" toLane="1" via=":nt_7_0" dir="r" state="m"/>
    <connection from=":nt_7" to="nt_nm" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":nt_5" to="nt_et" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":ra_e_0" to="ra_e_ra_n" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":ra_e_1" to="ra_e_et" fromLane="0" toLane="1" via=":ra_e_3_0" dir="r" state="m"/>
    <connection from=":ra_e_3" to="ra_e_et" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":ra_e_2" to="ra_e_ra_n" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":ra_n_0" to="ra_n_ra_w" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":ra_n_1" to="ra_n_nm" fromLane="0" toLane="1" via=":ra_n_3_0" dir="r" state="m"/>
    <connection from=":ra_n_3" to="ra_n_nm" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":ra_n_2" to="ra_n_ra_w" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":ra_s_0" to="ra_s_ra_e" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":ra_s_1" to="ra_s_yj" fromLane="0" toLane="1" via=":ra_s_3_0" dir="r" state="m"/>
    <connection from=":ra_s_3" to="ra_s_yj" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":ra_s_2" to="ra_s_ra_e" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":ra_w_0" to="ra_w_wm" fromLane="0" toLane="1" via=":ra_w_3_0" dir="r" state="m"/>
    <connection from=":ra_w_3" to="ra_w_wm" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":ra_w_1" to="ra_w_ra_s" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":ra_w_2" to="ra_w_ra_s" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":wm_0" to="wm_wt" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":wm_1" to="wm_ra_w" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":wm_2" to="wm_nm" fromLane="0" toLane="1" via=":wm_6_0" dir="r" state="m"/>
    <connection from=":wm_6" to="wm_nm" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":wm_3" to="wm_wt" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":wm_4" to="wm_ra_w" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":wm_5" to="wm_nm" fromLane="0" toLane="1" via=":wm_7_0" dir="l" state="m"/>
    <connection from=":wm_7" to="wm_nm" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":wt_0" to="wt_ysw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":wt_1" to="wt_wm" fromLane="0" toLane="1" via=":wt_6_0" dir="l" state="m"/>
    <connection from=":wt_6" to="wt_wm" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":wt_2" to="wt_nt" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":wt_3" to="wt_ysw" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":wt_4" to="wt_wm" fromLane="0" toLane="1" via=":wt_7_0" dir="r" state="m"/>
    <connection from=":wt_7" to="wt_wm" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":wt_5" to="wt_nt" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":yj_0" to="yj_ysw" fromLane="0" toLane="1" via=":yj_6_0" dir="R" state="m"/>
    <connection from=":yj_6" to="yj_ysw" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":yj_1" to="yj_yse" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":yj_2" to="yj_ra_s" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":yj_3" to="yj_ysw" fromLane="0" toLane="1" via=":yj_7_0" dir="l" state="m"/>
    <connection from=":yj_7" to="yj_ysw" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":yj_4" to="yj_yse" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":yj_5" to="yj_ra_s" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":yse_0" to="yse_yj" fromLane="0" toLane="1" via=":yse_6_0" dir="r" state="m"/>
    <connection from=":yse_6" to="yse_yj" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":yse_1" to="yse_ysw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":yse_2" to="yse_et" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":yse_3" to="yse_yj" fromLane="0" toLane="1" via=":yse_7_0" dir="l" state="m"/>
    <connection from=":yse_7" to="yse_yj" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":yse_4" to="yse_ysw" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":yse_5" to="yse_et" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":ysw_0" to="ysw_wt" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":ysw_1" to="ysw_yse" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":ysw_2" to="ysw_yj" fromLane="0" toLane="1" via=":ysw_6_0" dir="r" state="m"/>
    <connection from=":ysw_6" to="ysw_yj" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":ysw_3" to="ysw_wt" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":ysw_4" to="ysw_yse" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":ysw_5" to="ysw_yj" fromLane="0" toLane="1" via=":ysw_7_0" dir="l" state="m"/>
    <connection from=":ysw_7" to="ysw_yj" fromLane="0" toLane="1" dir="l" state="m"/>

    <connection from=":et_c0" to=":et_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":et_c1" to=":et_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":et_c2" to=":et_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":et_w0" to=":et_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":et_w0" to="et_ra_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nt_et" to=":et_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":et_w1" to=":et_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":et_w1" to="et_nt" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="yse_et" to=":et_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":et_w2" to=":et_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":et_w2" to="et_yse" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ra_e_et" to=":et_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nm_c0" to=":nm_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nm_c1" to=":nm_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nm_c2" to=":nm_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nm_w0" to=":nm_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":nm_w0" to="nm_wm" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nt_nm" to=":nm_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nm_w1" to=":nm_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":nm_w1" to="nm_nt" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ra_n_nm" to=":nm_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nm_w2" to=":nm_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":nm_w2" to="nm_ra_n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="wm_nm" to=":nm_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nt_c0" to=":nt_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nt_c1" to=":nt_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nt_c2" to=":nt_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nt_w0" to=":nt_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":nt_w0" to="nt_wt" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="et_nt" to=":nt_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nt_w1" to=":nt_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":nt_w1" to="nt_et" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nm_nt" to=":nt_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nt_w2" to=":nt_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":nt_w2" to="nt_nm" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="wt_nt" to=":nt_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ra_e_c0" to=":ra_e_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ra_e_w0" to="ra_e_ra_n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="et_ra_e" to=":ra_e_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ra_e_w1" to=":ra_e_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ra_e_w1" to="ra_e_et" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ra_s_ra_e" to=":ra_e_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ra_n_c0" to=":ra_n_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ra_n_w0" to="ra_n_ra_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nm_ra_n" to=":ra_n_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ra_n_w1" to=":ra_n_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ra_n_w1" to="ra_n_nm" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ra_e_ra_n" to=":ra_n_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ra_s_c0" to=":ra_s_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ra_s_w0" to="ra_s_ra_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="yj_ra_s" to=":ra_s_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ra_s_w1" to=":ra_s_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ra_s_w1" to="ra_s_yj" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ra_w_ra_s" to=":ra_s_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ra_w_c0" to=":ra_w_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ra_w_w0" to=":ra_w_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ra_w_w0" to="ra_w_wm" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ra_n_ra_w" to=":ra_w_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ra_w_w1" to="ra_w_ra_s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="wm_ra_w" to=":ra_w_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wm_c0" to=":wm_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wm_c1" to=":wm_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wm_c2" to=":wm_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wm_w0" to=":wm_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":wm_w0" to="wm_wt" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nm_wm" to=":wm_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wm_w1" to=":wm_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":wm_w1" to="wm_nm" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ra_w_wm" to=":wm_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wm_w2" to=":wm_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":wm_w2" to="wm_ra_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="wt_wm" to=":wm_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wt_c0" to=":wt_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wt_c1" to=":wt_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wt_c2" to=":wt_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wt_w0" to=":wt_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":wt_w0" to="wt_ysw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nt_wt" to=":wt_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wt_w1" to=":wt_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":wt_w1" to="wt_nt" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="wm_wt" to=":wt_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wt_w2" to=":wt_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":wt_w2" to="wt_wm" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ysw_wt" to=":wt_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":yj_c0" to=":yj_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":yj_c1" to=":yj_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":yj_c2" to=":yj_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":yj_w0" to=":yj_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":yj_w0" to="yj_ysw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ra_s_yj" to=":yj_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":yj_w1" to=":yj_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":yj_w1" to="yj_ra_s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="yse_yj" to=":yj_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":yj_w2" to=":yj_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":yj_w2" to="yj_yse" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ysw_yj" to=":yj_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":yse_c0" to=":yse_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":yse_c1" to=":yse_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":yse_c2" to=":yse_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":yse_w0" to=":yse_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":yse_w0" to="yse_yj" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="et_yse" to=":yse_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":yse_w1" to=":yse_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":yse_w1" to="yse_et" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ysw_yse" to=":yse_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":yse_w2" to=":yse_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":yse_w2" to="yse_ysw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="yj_yse" to=":yse_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ysw_c0" to=":ysw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ysw_c1" to=":ysw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ysw_c2" to=":ysw_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ysw_w0" to=":ysw_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":ysw_w0" to="ysw_wt" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="yj_ysw" to=":ysw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ysw_w1" to=":ysw_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":ysw_w1" to="ysw_yj" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="yse_ysw" to=":ysw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ysw_w2" to=":ysw_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":ysw_w2" to="ysw_yse" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="wt_ysw" to=":ysw_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <roundabout nodes="ra_e ra_n ra_s ra_w" edges="ra_e_ra_n ra_n_ra_w ra_s_ra_e ra_w_ra_s"/>

</net>
