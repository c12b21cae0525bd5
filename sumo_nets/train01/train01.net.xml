<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T04:52:45.319068+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="train01.nod.xml"/>
        <edge-files value="train01.edg.xml"/>
        <type-files value="train01.typ.xml"/>
    </input>

    <output>
        <output-file value="train01.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,700.00,700.00" origBoundary="0.00,0.00,700.00,700.00" projParameter="!"/>

    <type id="inner" priority="2" numLanes="1" speed="11.11" width="3.25"/>
    <type id="radial" priority="3" numLanes="2" speed="13.89" width="3.25"/>
    <type id="ring" priority="4" numLanes="1" speed="13.89" width="3.25"/>
    <type id="roundabout" priority="5" numLanes="1" speed="8.33" spreadType="center" oneway="1" width="4.00"/>
    <type id="spoke" priority="3" numLanes="1" speed="11.11" width="3.25"/>

    <edge id=":m_e_0" function="internal">
        <lane id=":m_e_0_0" index="0" disallow="pedestrian" speed="9.46" length="6.52" width="3.25" shape="521.90,410.95 519.92,410.71 517.64,411.16 515.63,412.05"/>
    </edge>
    <edge id=":m_e_1" function="internal">
        <lane id=":m_e_1_0" index="0" disallow="pedestrian" speed="12.50" length="15.09" width="3.25" shape="521.90,410.95 517.88,409.11 515.45,407.15 513.01,405.18 508.99,403.34"/>
    </edge>
    <edge id=":m_e_2" function="internal">
        <lane id=":m_e_2_0" index="0" disallow="pedestrian" speed="11.38" length="2.08" width="3.25" shape="522.90,407.86 521.34,406.66 521.28,406.57"/>
    </edge>
    <edge id=":m_e_13" function="internal">
        <lane id=":m_e_13_0" index="0" disallow="pedestrian" speed="9.46" length="4.02" width="3.25" shape="515.63,412.05 515.07,412.30 512.20,414.15"/>
    </edge>
    <edge id=":m_e_14" function="internal">
        <lane id=":m_e_14_0" index="0" disallow="pedestrian" speed="11.38" length="13.38" width="3.25" shape="521.28,406.57 519.64,404.01 517.81,399.92 515.85,394.40"/>
    </edge>
    <edge id=":m_e_3" function="internal">
        <lane id=":m_e_3_0" index="0" disallow="pedestrian" speed="9.47" length="6.23" width="3.25" shape="518.94,393.39 520.18,396.57 521.59,399.01"/>
    </edge>
    <edge id=":m_e_4" function="internal">
        <lane id=":m_e_4_0" index="0" disallow="pedestrian" speed="11.11" length="19.48" width="3.25" shape="518.94,393.39 520.08,399.50 519.34,405.00 516.71,409.88 515.13,411.37"/>
    </edge>
    <edge id=":m_e_5" function="internal">
        <lane id=":m_e_5_0" index="0" disallow="pedestrian" speed="7.89" length="9.40" width="3.25" shape="518.94,393.39 520.12,399.54 519.10,402.51"/>
    </edge>
    <edge id=":m_e_15" function="internal">
        <lane id=":m_e_15_0" index="0" disallow="pedestrian" speed="9.47" length="4.32" width="3.25" shape="521.59,399.01 523.16,400.72 524.91,401.68"/>
    </edge>
    <edge id=":m_e_16" function="internal">
        <lane id=":m_e_16_0" index="0" disallow="pedestrian" speed="11.11" length="4.03" width="3.25" shape="515.13,411.37 512.20,414.15"/>
    </edge>
    <edge id=":m_e_17" function="internal">
        <lane id=":m_e_17_0" index="0" disallow="pedestrian" speed="7.89" length="10.95" width="3.25" shape="519.10,402.51 518.85,403.25 515.14,404.52 508.99,403.34"/>
    </edge>
    <edge id=":m_e_6" function="internal">
        <lane id=":m_e_6_0" index="0" disallow="pedestrian" speed="6.20" length="7.86" width="3.25" shape="510.00,400.25 513.62,400.94 515.80,400.20 516.40,398.43"/>
    </edge>
    <edge id=":m_e_7" function="internal">
        <lane id=":m_e_7_0" index="0" disallow="pedestrian" speed="12.50" length="14.86" width="3.25" shape="510.00,400.25 514.33,401.13 517.46,400.97 520.58,400.81 524.91,401.68"/>
        <lane id=":m_e_7_1" index="1" disallow="pedestrian" speed="12.50" length="14.86" width="3.25" shape="510.00,400.25 523.91,404.77"/>
    </edge>
    <edge id=":m_e_9" function="internal">
        <lane id=":m_e_9_0" index="0" disallow="pedestrian" speed="7.89" length="9.20" width="3.25" shape="510.00,400.25 515.66,402.92 517.36,405.32"/>
    </edge>
    <edge id=":m_e_18" function="internal">
        <lane id=":m_e_18_0" index="0" disallow="pedestrian" speed="6.20" length="4.12" width="3.25" shape="516.40,398.43 516.54,398.02 515.85,394.40"/>
    </edge>
    <edge id=":m_e_19" function="internal">
        <lane id=":m_e_19_0" index="0" disallow="pedestrian" speed="7.89" length="11.15" width="3.25" shape="517.36,405.32 517.92,406.12 516.76,409.86 512.20,414.15"/>
    </edge>
    <edge id=":m_e_10" function="internal">
        <lane id=":m_e_10_0" index="0" disallow="pedestrian" speed="6.20" length="7.86" width="3.25" shape="510.29,411.52 512.98,409.00 513.65,406.79 512.58,405.26"/>
    </edge>
    <edge id=":m_e_11" function="internal">
        <lane id=":m_e_11_0" index="0" disallow="pedestrian" speed="10.57" length="15.36" width="3.25" shape="510.29,411.52 514.01,408.00 516.18,403.97 516.79,399.44 516.59,398.36"/>
    </edge>
    <edge id=":m_e_12" function="internal">
        <lane id=":m_e_12_0" index="0" disallow="pedestrian" speed="11.37" length="4.55" width="3.25" shape="510.29,411.52 514.04,408.95"/>
    </edge>
    <edge id=":m_e_20" function="internal">
        <lane id=":m_e_20_0" index="0" disallow="pedestrian" speed="6.20" length="4.12" width="3.25" shape="512.58,405.26 512.33,404.91 508.99,403.34"/>
    </edge>
    <edge id=":m_e_21" function="internal">
        <lane id=":m_e_21_0" index="0" disallow="pedestrian" speed="10.57" length="4.03" width="3.25" shape="516.59,398.36 515.85,394.40"/>
    </edge>
    <edge id=":m_e_22" function="internal">
        <lane id=":m_e_22_0" index="0" disallow="pedestrian" speed="11.37" length="10.91" width="3.25" shape="514.04,408.95 515.13,408.20 519.01,405.97 521.93,404.83 523.91,404.77"/>
    </edge>
    <edge id=":m_e_c0" function="crossing" crossingEdges="m_e_o_e o_e_m_e">
        <lane id=":m_e_c0_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="523.51,399.52 519.49,411.88" outlineShape="525.41,400.14 521.39,412.50 520.37,412.32 519.20,412.41 517.90,412.77 516.97,413.18 522.23,396.99 522.74,397.86 523.59,398.91 524.48,399.67"/>
    </edge>
    <edge id=":m_e_c1" function="crossing" crossingEdges="m_e_m_se m_se_m_e">
        <lane id=":m_e_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="514.92,396.80 521.11,394.79" outlineShape="514.31,394.90 520.49,392.89 521.19,394.85 521.95,396.50 522.01,396.60 521.72,396.70 515.54,398.71 513.50,399.06 514.27,398.67 514.70,397.83 514.71,396.57"/>
    </edge>
    <edge id=":m_e_c2" function="crossing" crossingEdges="m_e_rb_e rb_e_m_e">
        <lane id=":m_e_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="510.39,405.51 512.40,399.32" outlineShape="508.49,404.89 510.50,398.71 510.53,398.61 510.50,398.71 512.17,399.11 513.43,399.10 514.27,398.67 514.66,397.91 514.31,399.94 512.30,406.12 511.39,407.98 511.52,407.13 511.09,406.29 510.08,405.54"/>
    </edge>
    <edge id=":m_e_c3" function="crossing" crossingEdges="m_e_m_n m_n_m_e">
        <lane id=":m_e_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="514.78,414.29 510.96,409.03" outlineShape="513.22,415.54 509.34,410.20 510.65,409.09 511.37,408.06 511.52,407.13 511.13,406.37 512.57,407.85 516.39,413.11 516.57,413.35 516.46,413.40 514.88,414.30"/>
    </edge>
    <edge id=":m_e_w0" function="walkingarea">
        <lane id=":m_e_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.20" width="4.00" shape="513.16,415.46 514.33,417.08 520.77,414.40 521.39,412.50 520.37,412.32 519.20,412.41 517.90,412.77 516.46,413.40 514.88,414.30"/>
    </edge>
    <edge id=":m_e_w1" function="walkingarea">
        <lane id=":m_e_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.21" width="4.00" shape="525.41,400.14 526.03,398.23 522.39,392.27 520.49,392.89 521.19,394.85 521.95,396.50 522.74,397.86 523.59,398.91 524.48,399.67"/>
    </edge>
    <edge id=":m_e_w2" function="walkingarea">
        <lane id=":m_e_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="514.31,394.90 512.40,395.52 511.12,396.80 510.50,398.71 512.17,399.11 513.43,399.10 514.27,398.67 514.70,397.83 514.71,396.57"/>
    </edge>
    <edge id=":m_e_w3" function="walkingarea">
        <lane id=":m_e_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="508.49,404.89 507.87,406.79 508.16,408.58 509.34,410.20 510.65,409.09 511.37,408.06 511.52,407.13 511.09,406.29 510.08,405.54"/>
    </edge>
    <edge id=":m_n_0" function="internal">
        <lane id=":m_n_0_0" index="0" disallow="pedestrian" speed="9.47" length="6.52" width="3.25" shape="345.12,532.31 344.75,530.36 343.62,528.33 342.14,526.69"/>
    </edge>
    <edge id=":m_n_1" function="internal">
        <lane id=":m_n_1_0" index="0" disallow="pedestrian" speed="12.50" length="15.09" width="3.25" shape="345.12,532.31 345.63,527.92 346.75,525.00 347.87,522.09 348.38,517.70"/>
    </edge>
    <edge id=":m_n_2" function="internal">
        <lane id=":m_n_2_0" index="0" disallow="pedestrian" speed="11.37" length="2.08" width="3.25" shape="348.38,532.31 349.04,530.46 349.11,530.37"/>
    </edge>
    <edge id=":m_n_13" function="internal">
        <lane id=":m_n_13_0" index="0" disallow="pedestrian" speed="9.47" length="4.02" width="3.25" shape="342.14,526.69 341.73,526.24 339.09,524.08"/>
    </edge>
    <edge id=":m_n_14" function="internal">
        <lane id=":m_n_14_0" index="0" disallow="pedestrian" speed="11.37" length="13.37" width="3.25" shape="349.11,530.37 351.03,528.03 354.35,525.03 359.00,521.45"/>
    </edge>
    <edge id=":m_n_3" function="internal">
        <lane id=":m_n_3_0" index="0" disallow="pedestrian" speed="9.47" length="6.23" width="3.25" shape="360.91,524.08 358.27,526.24 356.38,528.33"/>
    </edge>
    <edge id=":m_n_4" function="internal">
        <lane id=":m_n_4_0" index="0" disallow="pedestrian" speed="11.11" length="19.48" width="3.25" shape="360.91,524.08 355.45,527.05 350.00,528.05 344.55,527.05 342.63,526.01"/>
    </edge>
    <edge id=":m_n_5" function="internal">
        <lane id=":m_n_5_0" index="0" disallow="pedestrian" speed="7.89" length="9.40" width="3.25" shape="360.91,524.08 355.43,527.10 352.28,527.05"/>
    </edge>
    <edge id=":m_n_15" function="internal">
        <lane id=":m_n_15_0" index="0" disallow="pedestrian" speed="9.47" length="4.31" width="3.25" shape="356.38,528.33 355.25,530.36 354.88,532.31"/>
    </edge>
    <edge id=":m_n_16" function="internal">
        <lane id=":m_n_16_0" index="0" disallow="pedestrian" speed="11.11" length="4.03" width="3.25" shape="342.63,526.01 339.09,524.08"/>
    </edge>
    <edge id=":m_n_17" function="internal">
        <lane id=":m_n_17_0" index="0" disallow="pedestrian" speed="7.89" length="10.95" width="3.25" shape="352.28,527.05 351.51,527.04 349.16,523.90 348.38,517.70"/>
    </edge>
    <edge id=":m_n_6" function="internal">
        <lane id=":m_n_6_0" index="0" disallow="pedestrian" speed="6.20" length="7.86" width="3.25" shape="351.62,517.70 352.09,521.35 353.47,523.19 355.34,523.22"/>
    </edge>
    <edge id=":m_n_7" function="internal">
        <lane id=":m_n_7_0" index="0" disallow="pedestrian" speed="12.50" length="14.85" width="3.25" shape="351.62,517.70 352.13,522.09 353.25,525.00 354.37,527.92 354.88,532.31"/>
        <lane id=":m_n_7_1" index="1" disallow="pedestrian" speed="12.50" length="14.85" width="3.25" shape="351.62,517.70 351.62,532.31"/>
    </edge>
    <edge id=":m_n_9" function="internal">
        <lane id=":m_n_9_0" index="0" disallow="pedestrian" speed="7.89" length="9.20" width="3.25" shape="351.62,517.70 350.84,523.90 349.08,526.26"/>
    </edge>
    <edge id=":m_n_18" function="internal">
        <lane id=":m_n_18_0" index="0" disallow="pedestrian" speed="6.20" length="4.12" width="3.25" shape="355.34,523.22 355.77,523.23 359.00,521.45"/>
    </edge>
    <edge id=":m_n_19" function="internal">
        <lane id=":m_n_19_0" index="0" disallow="pedestrian" speed="7.89" length="11.15" width="3.25" shape="349.08,526.26 348.49,527.04 344.57,527.10 339.09,524.08"/>
    </edge>
    <edge id=":m_n_10" function="internal">
        <lane id=":m_n_10_0" index="0" disallow="pedestrian" speed="6.20" length="7.86" width="3.25" shape="341.00,521.45 344.23,523.23 346.53,523.19 347.65,521.70"/>
    </edge>
    <edge id=":m_n_11" function="internal">
        <lane id=":m_n_11_0" index="0" disallow="pedestrian" speed="10.57" length="15.36" width="3.25" shape="341.00,521.45 345.50,523.90 350.00,524.72 354.50,523.90 355.46,523.38"/>
    </edge>
    <edge id=":m_n_12" function="internal">
        <lane id=":m_n_12_0" index="0" disallow="pedestrian" speed="11.37" length="4.55" width="3.25" shape="341.00,521.45 344.61,524.22"/>
    </edge>
    <edge id=":m_n_20" function="internal">
        <lane id=":m_n_20_0" index="0" disallow="pedestrian" speed="6.20" length="4.12" width="3.25" shape="347.65,521.70 347.91,521.35 348.38,517.70"/>
    </edge>
    <edge id=":m_n_21" function="internal">
        <lane id=":m_n_21_0" index="0" disallow="pedestrian" speed="10.57" length="4.03" width="3.25" shape="355.46,523.38 359.00,521.45"/>
    </edge>
    <edge id=":m_n_22" function="internal">
        <lane id=":m_n_22_0" index="0" disallow="pedestrian" speed="11.37" length="10.90" width="3.25" shape="344.61,524.22 345.65,525.03 348.97,528.03 350.96,530.46 351.62,532.31"/>
    </edge>
    <edge id=":m_n_c0" function="crossing" crossingEdges="m_n_o_n o_n_m_n">
        <lane id=":m_n_c0_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="356.50,530.31 343.50,530.31" outlineShape="356.50,532.31 343.50,532.31 343.35,531.28 342.90,530.20 342.16,529.07 341.48,528.31 358.52,528.31 357.84,529.07 357.10,530.20 356.65,531.28"/>
    </edge>
    <edge id=":m_n_c1" function="crossing" crossingEdges="m_n_m_e m_e_m_n">
        <lane id=":m_n_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="356.43,521.31 360.25,526.57" outlineShape="358.04,520.14 361.86,525.40 360.23,526.67 358.88,527.90 358.80,527.99 358.63,527.75 354.81,522.49 353.84,520.66 354.45,521.27 355.38,521.41 356.58,521.04"/>
    </edge>
    <edge id=":m_n_c2" function="crossing" crossingEdges="m_n_rb_n rb_n_m_n">
        <lane id=":m_n_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="346.75,519.70 353.25,519.70" outlineShape="346.75,517.70 353.25,517.70 353.38,519.41 353.78,520.60 354.45,521.27 355.30,521.40 353.25,521.70 346.75,521.70 344.70,521.40 345.55,521.27 346.22,520.60 346.62,519.41"/>
    </edge>
    <edge id=":m_n_c3" function="crossing" crossingEdges="m_n_m_w m_w_m_n">
        <lane id=":m_n_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="339.75,526.57 343.57,521.31" outlineShape="338.14,525.40 341.96,520.14 343.42,521.04 344.62,521.41 345.55,521.27 346.16,520.66 345.19,522.49 341.37,527.75 341.20,527.99 341.12,527.90 339.77,526.67"/>
    </edge>
    <edge id=":m_n_w0" function="walkingarea">
        <lane id=":m_n_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.20" width="4.00" shape="338.14,525.40 336.96,527.01 341.50,532.31 343.50,532.31 343.35,531.28 342.90,530.20 342.16,529.07 341.12,527.90 339.77,526.67"/>
    </edge>
    <edge id=":m_n_w1" function="walkingarea">
        <lane id=":m_n_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.20" width="4.00" shape="356.50,532.31 358.50,532.31 363.04,527.01 361.86,525.40 360.23,526.67 358.88,527.90 357.84,529.07 357.10,530.20 356.65,531.28"/>
    </edge>
    <edge id=":m_n_w2" function="walkingarea">
        <lane id=":m_n_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="358.04,520.14 356.87,518.52 355.25,517.70 353.25,517.70 353.38,519.41 353.78,520.60 354.45,521.27 355.38,521.41 356.58,521.04"/>
    </edge>
    <edge id=":m_n_w3" function="walkingarea">
        <lane id=":m_n_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="346.75,517.70 344.75,517.70 343.13,518.52 341.96,520.14 343.42,521.04 344.62,521.41 345.55,521.27 346.22,520.60 346.62,519.41"/>
    </edge>
    <edge id=":m_se_0" function="internal">
        <lane id=":m_se_0_0" index="0" disallow="pedestrian" speed="6.20" length="7.86" width="3.25" shape="458.06,216.60 456.49,213.27 454.61,211.95 452.82,212.50"/>
    </edge>
    <edge id=":m_se_1" function="internal">
        <lane id=":m_se_1_0" index="0" disallow="pedestrian" speed="10.57" length="15.36" width="3.25" shape="458.06,216.60 455.86,211.97 452.70,208.67 448.58,206.69 447.50,206.55"/>
    </edge>
    <edge id=":m_se_2" function="internal">
        <lane id=":m_se_2_0" index="0" disallow="pedestrian" speed="11.37" length="4.55" width="3.25" shape="458.06,216.60 456.77,212.24"/>
    </edge>
    <edge id=":m_se_13" function="internal">
        <lane id=":m_se_13_0" index="0" disallow="pedestrian" speed="6.20" length="4.12" width="3.25" shape="452.82,212.50 452.40,212.62 449.88,215.31"/>
    </edge>
    <edge id=":m_se_14" function="internal">
        <lane id=":m_se_14_0" index="0" disallow="pedestrian" speed="10.57" length="4.03" width="3.25" shape="447.50,206.55 443.50,206.03"/>
    </edge>
    <edge id=":m_se_15" function="internal">
        <lane id=":m_se_15_0" index="0" disallow="pedestrian" speed="11.37" length="10.91" width="3.25" shape="456.77,212.24 456.40,210.98 455.48,206.60 455.29,203.46 455.85,201.57"/>
    </edge>
    <edge id=":m_se_3" function="internal">
        <lane id=":m_se_3_0" index="0" disallow="pedestrian" speed="9.47" length="6.52" width="3.25" shape="461.11,205.39 460.26,207.20 459.99,209.50 460.22,211.69"/>
    </edge>
    <edge id=":m_se_4" function="internal">
        <lane id=":m_se_4_0" index="0" disallow="pedestrian" speed="12.50" length="15.09" width="3.25" shape="461.11,205.39 458.12,208.64 455.50,210.35 452.88,212.06 449.88,215.31"/>
    </edge>
    <edge id=":m_se_5" function="internal">
        <lane id=":m_se_5_0" index="0" disallow="pedestrian" speed="11.37" length="2.08" width="3.25" shape="458.48,203.48 456.85,204.59 456.74,204.62"/>
    </edge>
    <edge id=":m_se_16" function="internal">
        <lane id=":m_se_16_0" index="0" disallow="pedestrian" speed="9.47" length="4.02" width="3.25" shape="460.22,211.69 460.28,212.30 461.15,215.60"/>
    </edge>
    <edge id=":m_se_17" function="internal">
        <lane id=":m_se_17_0" index="0" disallow="pedestrian" speed="11.37" length="13.37" width="3.25" shape="456.74,204.62 453.81,205.39 449.36,205.87 443.50,206.03"/>
    </edge>
    <edge id=":m_se_6" function="internal">
        <lane id=":m_se_6_0" index="0" disallow="pedestrian" speed="9.46" length="6.23" width="3.25" shape="443.50,202.78 446.90,202.58 449.66,202.00"/>
    </edge>
    <edge id=":m_se_7" function="internal">
        <lane id=":m_se_7_0" index="0" disallow="pedestrian" speed="11.11" length="19.48" width="3.25" shape="443.50,202.78 449.66,203.58 454.65,205.98 458.48,209.99 459.42,211.95"/>
    </edge>
    <edge id=":m_se_8" function="internal">
        <lane id=":m_se_8_0" index="0" disallow="pedestrian" speed="7.89" length="9.40" width="3.25" shape="443.50,202.78 449.71,203.56 452.22,205.44"/>
    </edge>
    <edge id=":m_se_18" function="internal">
        <lane id=":m_se_18_0" index="0" disallow="pedestrian" speed="9.46" length="4.31" width="3.25" shape="449.66,202.00 451.76,201.02 453.22,199.66"/>
    </edge>
    <edge id=":m_se_19" function="internal">
        <lane id=":m_se_19_0" index="0" disallow="pedestrian" speed="11.11" length="4.03" width="3.25" shape="459.42,211.95 461.15,215.60"/>
    </edge>
    <edge id=":m_se_20" function="internal">
        <lane id=":m_se_20_0" index="0" disallow="pedestrian" speed="7.89" length="10.95" width="3.25" shape="452.22,205.44 452.84,205.91 452.90,209.83 449.88,215.31"/>
    </edge>
    <edge id=":m_se_9" function="internal">
        <lane id=":m_se_9_0" index="0" disallow="pedestrian" speed="6.20" length="7.86" width="3.25" shape="447.25,213.40 449.03,210.17 448.99,207.87 447.50,206.75"/>
    </edge>
    <edge id=":m_se_10" function="internal">
        <lane id=":m_se_10_0" index="0" disallow="pedestrian" speed="12.50" length="14.85" width="3.25" shape="447.25,213.40 449.42,209.55 450.24,206.53 451.05,203.51 453.22,199.66"/>
        <lane id=":m_se_10_1" index="1" disallow="pedestrian" speed="12.50" length="14.85" width="3.25" shape="447.25,213.40 455.85,201.57"/>
    </edge>
    <edge id=":m_se_12" function="internal">
        <lane id=":m_se_12_0" index="0" disallow="pedestrian" speed="7.89" length="9.20" width="3.25" shape="447.25,213.40 451.54,208.84 454.35,207.97"/>
    </edge>
    <edge id=":m_se_21" function="internal">
        <lane id=":m_se_21_0" index="0" disallow="pedestrian" speed="6.20" length="4.12" width="3.25" shape="447.50,206.75 447.15,206.49 443.50,206.03"/>
    </edge>
    <edge id=":m_se_22" function="internal">
        <lane id=":m_se_22_0" index="0" disallow="pedestrian" speed="7.89" length="11.15" width="3.25" shape="454.35,207.97 455.28,207.68 458.48,209.94 461.15,215.60"/>
    </edge>
    <edge id=":m_se_c0" function="crossing" crossingEdges="m_se_m_e m_e_m_se">
        <lane id=":m_se_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="462.08,213.19 455.89,215.20" outlineShape="462.79,215.06 456.51,217.10 455.86,215.52 455.11,214.51 454.27,214.08 453.42,214.21 455.28,213.30 461.46,211.29 461.74,211.20 461.75,211.32 462.12,213.10"/>
    </edge>
    <edge id=":m_se_c1" function="crossing" crossingEdges="m_se_o_se o_se_m_se">
        <lane id=":m_se_c1_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="450.73,200.33 461.25,207.96" outlineShape="451.90,198.71 462.42,206.34 461.94,207.27 461.66,208.40 461.60,209.76 461.70,210.76 447.92,200.76 448.91,200.54 450.18,200.06 451.17,199.45"/>
    </edge>
    <edge id=":m_se_c2" function="crossing" crossingEdges="m_se_m_sw m_sw_m_se">
        <lane id=":m_se_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="445.50,207.65 445.50,201.15" outlineShape="443.50,207.75 443.50,201.05 445.57,201.08 447.38,200.88 447.50,200.85 447.50,201.15 447.50,207.65 447.20,209.70 447.07,208.85 446.40,208.18 445.21,207.78"/>
    </edge>
    <edge id=":m_se_c3" function="crossing" crossingEdges="m_se_rb_se rb_se_m_se">
        <lane id=":m_se_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="452.37,214.65 447.11,210.83" outlineShape="451.20,216.26 445.94,212.44 446.84,210.98 447.22,209.78 447.07,208.85 446.46,208.24 448.29,209.21 453.55,213.03 455.03,214.47 454.27,214.08 453.34,214.23 452.31,214.96"/>
    </edge>
    <edge id=":m_se_w0" function="walkingarea">
        <lane id=":m_se_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="451.20,216.26 452.82,217.44 454.61,217.72 456.51,217.10 455.86,215.52 455.11,214.51 454.27,214.08 453.34,214.23 452.31,214.96"/>
    </edge>
    <edge id=":m_se_w1" function="walkingarea">
        <lane id=":m_se_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.21" width="4.00" shape="462.69,215.10 464.60,214.48 464.04,207.52 462.42,206.34 461.94,207.27 461.66,208.40 461.60,209.76 461.75,211.32 462.12,213.10"/>
    </edge>
    <edge id=":m_se_w2" function="walkingarea">
        <lane id=":m_se_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.20" width="4.00" shape="451.90,198.71 450.28,197.53 443.50,199.15 443.50,201.15 445.57,201.08 447.38,200.88 448.91,200.54 450.18,200.06 451.17,199.45"/>
    </edge>
    <edge id=":m_se_w3" function="walkingarea">
        <lane id=":m_se_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="443.50,207.65 443.50,209.65 444.32,211.27 445.94,212.44 446.84,210.98 447.22,209.78 447.07,208.85 446.40,208.18 445.21,207.78"/>
    </edge>
    <edge id=":m_sw_0" function="internal">
        <lane id=":m_sw_0_0" index="0" disallow="pedestrian" speed="6.20" length="7.86" width="3.25" shape="250.12,215.31 247.60,212.62 245.39,211.95 243.86,213.02"/>
    </edge>
    <edge id=":m_sw_1" function="internal">
        <lane id=":m_sw_1_0" index="0" disallow="pedestrian" speed="12.50" length="14.86" width="3.25" shape="250.12,215.31 247.12,212.06 244.50,210.35 241.88,208.64 238.89,205.39"/>
        <lane id=":m_sw_1_1" index="1" disallow="pedestrian" speed="12.50" length="14.86" width="3.25" shape="250.12,215.31 241.52,203.48"/>
    </edge>
    <edge id=":m_sw_3" function="internal">
        <lane id=":m_sw_3_0" index="0" disallow="pedestrian" speed="7.89" length="9.20" width="3.25" shape="250.12,215.31 247.10,209.83 247.15,206.89"/>
    </edge>
    <edge id=":m_sw_13" function="internal">
        <lane id=":m_sw_13_0" index="0" disallow="pedestrian" speed="6.20" length="4.12" width="3.25" shape="243.86,213.02 243.51,213.27 241.94,216.60"/>
    </edge>
    <edge id=":m_sw_14" function="internal">
        <lane id=":m_sw_14_0" index="0" disallow="pedestrian" speed="7.89" length="11.15" width="3.25" shape="247.15,206.89 247.16,205.91 250.29,203.56 256.50,202.78"/>
    </edge>
    <edge id=":m_sw_4" function="internal">
        <lane id=":m_sw_4_0" index="0" disallow="pedestrian" speed="6.20" length="7.86" width="3.25" shape="256.50,206.03 252.85,206.49 251.01,207.87 250.98,209.74"/>
    </edge>
    <edge id=":m_sw_5" function="internal">
        <lane id=":m_sw_5_0" index="0" disallow="pedestrian" speed="10.57" length="15.36" width="3.25" shape="256.50,206.03 251.42,206.69 247.30,208.67 244.14,211.97 243.67,212.96"/>
    </edge>
    <edge id=":m_sw_6" function="internal">
        <lane id=":m_sw_6_0" index="0" disallow="pedestrian" speed="11.37" length="4.55" width="3.25" shape="256.50,206.03 251.96,205.90"/>
    </edge>
    <edge id=":m_sw_15" function="internal">
        <lane id=":m_sw_15_0" index="0" disallow="pedestrian" speed="6.20" length="4.12" width="3.25" shape="250.98,209.74 250.97,210.17 252.75,213.40"/>
    </edge>
    <edge id=":m_sw_16" function="internal">
        <lane id=":m_sw_16_0" index="0" disallow="pedestrian" speed="10.57" length="4.03" width="3.25" shape="243.67,212.96 241.94,216.60"/>
    </edge>
    <edge id=":m_sw_17" function="internal">
        <lane id=":m_sw_17_0" index="0" disallow="pedestrian" speed="11.37" length="10.91" width="3.25" shape="251.96,205.90 250.64,205.87 246.19,205.39 243.15,204.59 241.52,203.48"/>
    </edge>
    <edge id=":m_sw_7" function="internal">
        <lane id=":m_sw_7_0" index="0" disallow="pedestrian" speed="9.46" length="6.52" width="3.25" shape="246.78,199.66 248.24,201.02 250.34,202.00 252.50,202.45"/>
    </edge>
    <edge id=":m_sw_8" function="internal">
        <lane id=":m_sw_8_0" index="0" disallow="pedestrian" speed="12.50" length="15.09" width="3.25" shape="246.78,199.66 248.95,203.51 249.76,206.53 250.58,209.55 252.75,213.40"/>
    </edge>
    <edge id=":m_sw_9" function="internal">
        <lane id=":m_sw_9_0" index="0" disallow="pedestrian" speed="11.37" length="2.08" width="3.25" shape="244.15,201.57 244.71,203.46 244.70,203.57"/>
    </edge>
    <edge id=":m_sw_18" function="internal">
        <lane id=":m_sw_18_0" index="0" disallow="pedestrian" speed="9.46" length="4.02" width="3.25" shape="252.50,202.45 253.10,202.58 256.50,202.78"/>
    </edge>
    <edge id=":m_sw_19" function="internal">
        <lane id=":m_sw_19_0" index="0" disallow="pedestrian" speed="11.37" length="13.37" width="3.25" shape="244.70,203.57 244.52,206.60 243.60,210.98 241.94,216.60"/>
    </edge>
    <edge id=":m_sw_10" function="internal">
        <lane id=":m_sw_10_0" index="0" disallow="pedestrian" speed="9.47" length="6.23" width="3.25" shape="238.85,215.60 239.72,212.30 240.01,209.50"/>
    </edge>
    <edge id=":m_sw_11" function="internal">
        <lane id=":m_sw_11_0" index="0" disallow="pedestrian" speed="11.11" length="19.48" width="3.25" shape="238.85,215.60 241.52,209.99 245.35,205.98 250.34,203.58 252.50,203.30"/>
    </edge>
    <edge id=":m_sw_12" function="internal">
        <lane id=":m_sw_12_0" index="0" disallow="pedestrian" speed="7.89" length="9.40" width="3.25" shape="238.85,215.60 241.52,209.94 244.08,208.13"/>
    </edge>
    <edge id=":m_sw_20" function="internal">
        <lane id=":m_sw_20_0" index="0" disallow="pedestrian" speed="9.47" length="4.31" width="3.25" shape="240.01,209.50 239.74,207.20 238.89,205.39"/>
    </edge>
    <edge id=":m_sw_21" function="internal">
        <lane id=":m_sw_21_0" index="0" disallow="pedestrian" speed="11.11" length="4.03" width="3.25" shape="252.50,203.30 256.50,202.78"/>
    </edge>
    <edge id=":m_sw_22" function="internal">
        <lane id=":m_sw_22_0" index="0" disallow="pedestrian" speed="7.89" length="10.95" width="3.25" shape="244.08,208.13 244.72,207.68 248.46,208.84 252.75,213.40"/>
    </edge>
    <edge id=":m_sw_c0" function="crossing" crossingEdges="m_sw_rb_sw rb_sw_m_sw">
        <lane id=":m_sw_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="252.89,210.83 247.63,214.65" outlineShape="254.06,212.44 248.80,216.26 248.72,216.32 247.69,214.96 246.66,214.23 245.73,214.08 244.97,214.47 246.45,213.03 251.71,209.21 253.54,208.24 252.93,208.85 252.78,209.78 253.16,210.98"/>
    </edge>
    <edge id=":m_sw_c1" function="crossing" crossingEdges="m_sw_m_se m_se_m_sw">
        <lane id=":m_sw_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="254.50,201.15 254.50,207.65" outlineShape="256.50,201.05 256.50,207.75 254.79,207.78 253.60,208.18 252.93,208.85 252.80,209.70 252.50,207.65 252.50,201.15 252.50,200.85 252.62,200.88 254.43,201.08"/>
    </edge>
    <edge id=":m_sw_c2" function="crossing" crossingEdges="m_sw_o_sw o_sw_m_sw">
        <lane id=":m_sw_c2_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="238.75,207.96 249.27,200.33" outlineShape="237.58,206.34 248.10,198.71 248.83,199.45 249.82,200.06 251.09,200.54 252.08,200.76 238.30,210.76 238.40,209.76 238.34,208.40 238.06,207.27"/>
    </edge>
    <edge id=":m_sw_c3" function="crossing" crossingEdges="m_sw_m_w m_w_m_sw">
        <lane id=":m_sw_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="244.11,215.20 237.92,213.19" outlineShape="243.49,217.10 237.31,215.10 237.21,215.06 237.31,215.10 237.88,213.10 238.25,211.32 238.26,211.20 238.54,211.29 244.72,213.30 246.58,214.21 245.73,214.08 244.89,214.51 244.14,215.52"/>
    </edge>
    <edge id=":m_sw_w0" function="walkingarea">
        <lane id=":m_sw_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="243.49,217.10 245.39,217.72 247.18,217.44 248.80,216.26 247.69,214.96 246.66,214.23 245.73,214.08 244.89,214.51 244.14,215.52"/>
    </edge>
    <edge id=":m_sw_w1" function="walkingarea">
        <lane id=":m_sw_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="254.06,212.44 255.68,211.27 256.50,209.65 256.50,207.65 254.79,207.78 253.60,208.18 252.93,208.85 252.78,209.78 253.16,210.98"/>
    </edge>
    <edge id=":m_sw_w2" function="walkingarea">
        <lane id=":m_sw_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.20" width="4.00" shape="256.50,201.15 256.50,199.15 249.72,197.53 248.10,198.71 248.83,199.45 249.82,200.06 251.09,200.54 252.62,200.88 254.43,201.08"/>
    </edge>
    <edge id=":m_sw_w3" function="walkingarea">
        <lane id=":m_sw_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.21" width="4.00" shape="237.58,206.34 235.96,207.52 235.40,214.48 237.31,215.10 237.88,213.10 238.25,211.32 238.40,209.76 238.34,208.40 238.06,207.27"/>
    </edge>
    <edge id=":m_w_0" function="internal">
        <lane id=":m_w_0_0" index="0" disallow="pedestrian" speed="9.46" length="6.23" width="3.25" shape="187.80,414.15 184.93,412.30 182.36,411.16"/>
    </edge>
    <edge id=":m_w_1" function="internal">
        <lane id=":m_w_1_0" index="0" disallow="pedestrian" speed="11.11" length="19.48" width="3.25" shape="187.80,414.15 183.29,409.88 180.66,405.00 179.92,399.50 180.32,397.36"/>
    </edge>
    <edge id=":m_w_2" function="internal">
        <lane id=":m_w_2_0" index="0" disallow="pedestrian" speed="7.89" length="9.40" width="3.25" shape="187.80,414.15 183.24,409.86 182.31,406.86"/>
    </edge>
    <edge id=":m_w_13" function="internal">
        <lane id=":m_w_13_0" index="0" disallow="pedestrian" speed="9.46" length="4.31" width="3.25" shape="182.36,411.16 180.08,410.71 178.10,410.95"/>
    </edge>
    <edge id=":m_w_14" function="internal">
        <lane id=":m_w_14_0" index="0" disallow="pedestrian" speed="11.11" length="4.03" width="3.25" shape="180.32,397.36 181.06,393.39"/>
    </edge>
    <edge id=":m_w_15" function="internal">
        <lane id=":m_w_15_0" index="0" disallow="pedestrian" speed="7.89" length="10.95" width="3.25" shape="182.31,406.86 182.08,406.12 184.34,402.92 190.00,400.25"/>
    </edge>
    <edge id=":m_w_3" function="internal">
        <lane id=":m_w_3_0" index="0" disallow="pedestrian" speed="6.20" length="7.86" width="3.25" shape="191.01,403.34 187.67,404.91 186.35,406.79 186.90,408.58"/>
    </edge>
    <edge id=":m_w_4" function="internal">
        <lane id=":m_w_4_0" index="0" disallow="pedestrian" speed="12.50" length="14.86" width="3.25" shape="191.01,403.34 186.99,405.18 184.55,407.15 182.12,409.11 178.10,410.95"/>
        <lane id=":m_w_4_1" index="1" disallow="pedestrian" speed="12.50" length="14.86" width="3.25" shape="191.01,403.34 177.10,407.86"/>
    </edge>
    <edge id=":m_w_6" function="internal">
        <lane id=":m_w_6_0" index="0" disallow="pedestrian" speed="7.89" length="9.20" width="3.25" shape="191.01,403.34 184.86,404.52 182.08,403.57"/>
    </edge>
    <edge id=":m_w_16" function="internal">
        <lane id=":m_w_16_0" index="0" disallow="pedestrian" speed="6.20" length="4.12" width="3.25" shape="186.90,408.58 187.02,409.00 189.71,411.52"/>
    </edge>
    <edge id=":m_w_17" function="internal">
        <lane id=":m_w_17_0" index="0" disallow="pedestrian" speed="7.89" length="11.15" width="3.25" shape="182.08,403.57 181.15,403.25 179.88,399.54 181.06,393.39"/>
    </edge>
    <edge id=":m_w_7" function="internal">
        <lane id=":m_w_7_0" index="0" disallow="pedestrian" speed="6.20" length="7.86" width="3.25" shape="184.15,394.40 183.46,398.02 184.20,400.20 185.97,400.80"/>
    </edge>
    <edge id=":m_w_8" function="internal">
        <lane id=":m_w_8_0" index="0" disallow="pedestrian" speed="10.57" length="15.36" width="3.25" shape="184.15,394.40 183.21,399.44 183.82,403.97 185.99,408.00 186.78,408.74"/>
    </edge>
    <edge id=":m_w_9" function="internal">
        <lane id=":m_w_9_0" index="0" disallow="pedestrian" speed="11.38" length="4.55" width="3.25" shape="184.15,394.40 182.63,398.69"/>
    </edge>
    <edge id=":m_w_18" function="internal">
        <lane id=":m_w_18_0" index="0" disallow="pedestrian" speed="6.20" length="4.12" width="3.25" shape="185.97,400.80 186.38,400.94 190.00,400.25"/>
    </edge>
    <edge id=":m_w_19" function="internal">
        <lane id=":m_w_19_0" index="0" disallow="pedestrian" speed="10.57" length="4.03" width="3.25" shape="186.78,408.74 189.71,411.52"/>
    </edge>
    <edge id=":m_w_20" function="internal">
        <lane id=":m_w_20_0" index="0" disallow="pedestrian" speed="11.38" length="10.91" width="3.25" shape="182.63,398.69 182.19,399.92 180.36,404.01 178.66,406.66 177.10,407.86"/>
    </edge>
    <edge id=":m_w_10" function="internal">
        <lane id=":m_w_10_0" index="0" disallow="pedestrian" speed="9.47" length="6.53" width="3.25" shape="175.09,401.68 176.84,400.72 178.41,399.01 179.52,397.10"/>
    </edge>
    <edge id=":m_w_11" function="internal">
        <lane id=":m_w_11_0" index="0" disallow="pedestrian" speed="12.50" length="15.10" width="3.25" shape="175.09,401.68 179.42,400.81 182.54,400.97 185.67,401.13 190.00,400.25"/>
    </edge>
    <edge id=":m_w_12" function="internal">
        <lane id=":m_w_12_0" index="0" disallow="pedestrian" speed="11.37" length="2.08" width="3.25" shape="176.09,404.77 178.07,404.83 178.17,404.87"/>
    </edge>
    <edge id=":m_w_21" function="internal">
        <lane id=":m_w_21_0" index="0" disallow="pedestrian" speed="9.47" length="4.02" width="3.25" shape="179.52,397.10 179.82,396.57 181.06,393.39"/>
    </edge>
    <edge id=":m_w_22" function="internal">
        <lane id=":m_w_22_0" index="0" disallow="pedestrian" speed="11.37" length="13.37" width="3.25" shape="178.17,404.87 180.99,405.97 184.87,408.20 189.71,411.52"/>
    </edge>
    <edge id=":m_w_c0" function="crossing" crossingEdges="m_w_m_n m_n_m_w">
        <lane id=":m_w_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="189.04,409.03 185.22,414.29" outlineShape="190.66,410.20 186.84,415.46 186.78,415.54 186.84,415.46 185.12,414.30 183.54,413.40 183.43,413.35 183.61,413.11 187.43,407.85 188.87,406.37 188.48,407.13 188.63,408.06 189.35,409.09"/>
    </edge>
    <edge id=":m_w_c1" function="crossing" crossingEdges="m_w_rb_w rb_w_m_w">
        <lane id=":m_w_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="187.60,399.32 189.61,405.51" outlineShape="189.50,398.71 191.51,404.89 189.92,405.54 188.91,406.29 188.48,407.13 188.61,407.98 187.70,406.12 185.69,399.94 185.34,397.91 185.73,398.67 186.57,399.10 187.83,399.11"/>
    </edge>
    <edge id=":m_w_c2" function="crossing" crossingEdges="m_w_m_sw m_sw_m_w">
        <lane id=":m_w_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="178.89,394.79 185.08,396.80" outlineShape="179.51,392.89 185.69,394.90 185.29,396.57 185.30,397.83 185.73,398.67 186.50,399.06 184.46,398.71 178.28,396.70 177.99,396.60 178.05,396.50 178.81,394.85"/>
    </edge>
    <edge id=":m_w_c3" function="crossing" crossingEdges="m_w_o_w o_w_m_w">
        <lane id=":m_w_c3_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="180.51,411.88 176.49,399.52" outlineShape="178.61,412.50 174.59,400.14 175.52,399.67 176.41,398.91 177.26,397.86 177.77,396.99 183.03,413.18 182.10,412.77 180.80,412.41 179.63,412.32"/>
    </edge>
    <edge id=":m_w_w0" function="walkingarea">
        <lane id=":m_w_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.20" width="4.00" shape="178.61,412.50 179.23,414.40 185.67,417.08 186.84,415.46 185.12,414.30 183.54,413.40 182.10,412.77 180.80,412.41 179.63,412.32"/>
    </edge>
    <edge id=":m_w_w1" function="walkingarea">
        <lane id=":m_w_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="190.66,410.20 191.84,408.58 192.13,406.79 191.51,404.89 189.92,405.54 188.91,406.29 188.48,407.13 188.63,408.06 189.35,409.09"/>
    </edge>
    <edge id=":m_w_w2" function="walkingarea">
        <lane id=":m_w_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="189.50,398.71 188.88,396.80 187.60,395.52 185.69,394.90 185.29,396.57 185.30,397.83 185.73,398.67 186.57,399.10 187.83,399.11"/>
    </edge>
    <edge id=":m_w_w3" function="walkingarea">
        <lane id=":m_w_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.21" width="4.00" shape="179.51,392.89 177.61,392.27 173.97,398.23 174.59,400.14 175.52,399.67 176.41,398.91 177.26,397.86 178.05,396.50 178.81,394.85"/>
    </edge>
    <edge id=":o_e_0" function="internal">
        <lane id=":o_e_0_0" index="0" disallow="pedestrian" speed="13.89" length="21.10" width="3.25" shape="687.51,448.60 680.99,468.67"/>
    </edge>
    <edge id=":o_e_1" function="internal">
        <lane id=":o_e_1_0" index="0" disallow="pedestrian" speed="8.65" length="6.09" width="3.25" shape="687.51,448.60 685.49,453.55 685.01,454.11"/>
    </edge>
    <edge id=":o_e_6" function="internal">
        <lane id=":o_e_6_0" index="0" disallow="pedestrian" speed="8.65" length="11.10" width="3.25" shape="685.01,454.11 682.79,456.67 679.41,457.97 675.35,457.45"/>
    </edge>
    <edge id=":o_e_2" function="internal">
        <lane id=":o_e_2_0" index="0" disallow="pedestrian" speed="6.47" length="9.13" width="3.25" shape="677.36,451.27 679.86,451.71 681.87,451.25 683.39,449.89 684.41,447.62"/>
    </edge>
    <edge id=":o_e_3" function="internal">
        <lane id=":o_e_3_0" index="0" disallow="pedestrian" speed="8.65" length="17.20" width="3.25" shape="676.36,454.36 679.96,456.33 681.93,459.38 682.28,463.49 680.99,468.67"/>
    </edge>
    <edge id=":o_e_4" function="internal">
        <lane id=":o_e_4_0" index="0" disallow="pedestrian" speed="6.47" length="4.87" width="3.25" shape="677.91,467.65 678.42,465.21 677.99,463.22 677.77,462.96"/>
    </edge>
    <edge id=":o_e_5" function="internal">
        <lane id=":o_e_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.05" width="3.25" shape="677.91,467.65 684.41,447.62"/>
    </edge>
    <edge id=":o_e_7" function="internal">
        <lane id=":o_e_7_0" index="0" disallow="pedestrian" speed="6.47" length="4.27" width="3.25" shape="677.77,462.96 676.64,461.66 674.35,460.54"/>
    </edge>
    <edge id=":o_e_c0" function="crossing" crossingEdges="o_e_o_se o_se_o_e">
        <lane id=":o_e_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="682.30,449.10 688.52,450.97" outlineShape="682.88,447.18 689.10,449.06 689.76,453.43 690.98,449.67 689.18,449.15 687.95,452.89 681.72,451.01 679.81,450.01 680.15,450.01 681.06,449.72 681.81,449.15 682.41,448.31"/>
    </edge>
    <edge id=":o_e_c1" function="crossing" crossingEdges="o_e_m_e m_e_o_e">
        <lane id=":o_e_c1_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="675.75,462.71 679.77,450.35" outlineShape="673.85,462.09 677.87,449.73 679.09,450.01 680.15,450.01 681.06,449.72 681.81,449.15 682.01,448.87 681.67,450.96 677.65,463.33 676.70,465.22 676.71,464.87 676.43,463.97 675.86,463.21 675.00,462.58"/>
    </edge>
    <edge id=":o_e_c2" function="crossing" crossingEdges="o_e_o_n o_n_o_e">
        <lane id=":o_e_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="683.21,467.36 677.07,465.21" outlineShape="682.55,469.24 676.41,467.10 676.69,465.91 676.71,464.87 676.43,463.97 675.86,463.21 675.59,463.01 677.73,463.32 683.87,465.47 682.67,469.20 684.42,469.85 685.65,466.09"/>
    </edge>
    <edge id=":o_e_w0" function="walkingarea">
        <lane id=":o_e_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.52" width="4.00" shape="683.87,465.47 682.55,469.16 684.42,469.85 690.98,449.67 689.05,449.12 687.95,452.89"/>
    </edge>
    <edge id=":o_e_w1" function="walkingarea">
        <lane id=":o_e_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="682.87,447.10 680.95,446.55 678.49,447.83 677.87,449.73 679.09,450.01 680.15,450.01 681.06,449.72 681.81,449.15 682.41,448.31"/>
    </edge>
    <edge id=":o_e_w2" function="walkingarea">
        <lane id=":o_e_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="673.85,462.09 673.23,463.99 674.48,466.47 676.36,467.16 676.69,465.91 676.71,464.87 676.43,463.97 675.86,463.21 675.00,462.58"/>
    </edge>
    <edge id=":o_n_0" function="internal">
        <lane id=":o_n_0_0" index="0" disallow="pedestrian" speed="13.89" length="21.11" width="3.25" shape="360.55,701.47 339.45,701.47"/>
    </edge>
    <edge id=":o_n_1" function="internal">
        <lane id=":o_n_1_0" index="0" disallow="pedestrian" speed="8.65" length="6.10" width="3.25" shape="360.55,701.47 355.23,701.08 354.53,700.78"/>
    </edge>
    <edge id=":o_n_6" function="internal">
        <lane id=":o_n_6_0" index="0" disallow="pedestrian" speed="8.65" length="11.09" width="3.25" shape="354.53,700.78 351.42,699.48 349.14,696.67 348.38,692.64"/>
    </edge>
    <edge id=":o_n_2" function="internal">
        <lane id=":o_n_2_0" index="0" disallow="pedestrian" speed="6.47" length="9.13" width="3.25" shape="354.88,692.64 355.23,695.15 356.29,696.92 358.05,697.94 360.53,698.21"/>
    </edge>
    <edge id=":o_n_3" function="internal">
        <lane id=":o_n_3_0" index="0" disallow="pedestrian" speed="8.65" length="17.19" width="3.25" shape="351.62,692.64 350.86,696.67 348.58,699.48 344.77,701.08 339.45,701.47"/>
    </edge>
    <edge id=":o_n_4" function="internal">
        <lane id=":o_n_4_0" index="0" disallow="pedestrian" speed="6.47" length="4.86" width="3.25" shape="339.47,698.21 341.94,697.94 343.71,696.92 343.88,696.64"/>
    </edge>
    <edge id=":o_n_5" function="internal">
        <lane id=":o_n_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.06" width="3.25" shape="339.47,698.21 360.53,698.21"/>
    </edge>
    <edge id=":o_n_7" function="internal">
        <lane id=":o_n_7_0" index="0" disallow="pedestrian" speed="6.47" length="4.27" width="3.25" shape="343.88,696.64 344.77,695.15 345.12,692.64"/>
    </edge>
    <edge id=":o_n_c0" function="crossing" crossingEdges="o_n_o_e o_e_o_n">
        <lane id=":o_n_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="358.47,696.66 358.61,703.16" outlineShape="360.47,696.62 360.61,703.12 356.66,705.09 360.61,705.09 360.54,703.22 356.61,703.21 356.47,696.71 356.84,694.57 356.94,694.90 357.49,695.67 358.26,696.22 359.26,696.52"/>
    </edge>
    <edge id=":o_n_c1" function="crossing" crossingEdges="o_n_m_n m_n_o_n">
        <lane id=":o_n_c1_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="343.50,694.64 356.50,694.64" outlineShape="343.50,692.64 356.50,692.64 356.61,693.89 356.94,694.90 357.49,695.67 358.26,696.22 358.60,696.32 356.50,696.64 343.50,696.64 341.40,696.32 341.74,696.22 342.51,695.67 343.06,694.90 343.39,693.89"/>
    </edge>
    <edge id=":o_n_c2" function="crossing" crossingEdges="o_n_o_w o_w_o_n">
        <lane id=":o_n_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="341.39,703.16 341.53,696.66" outlineShape="339.39,703.12 339.53,696.62 340.74,696.52 341.74,696.22 342.51,695.67 343.06,694.90 343.16,694.57 343.53,696.71 343.39,703.21 339.46,703.09 339.46,703.22"/>
    </edge>
    <edge id=":o_n_w0" function="walkingarea">
        <lane id=":o_n_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.52" width="4.00" shape="343.39,703.21 339.46,703.09 339.39,705.09 360.61,705.09 360.54,703.09 356.61,703.21"/>
    </edge>
    <edge id=":o_n_w1" function="walkingarea">
        <lane id=":o_n_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="360.54,696.59 360.47,694.59 358.50,692.64 356.50,692.64 356.61,693.89 356.94,694.90 357.49,695.67 358.26,696.22 359.26,696.52"/>
    </edge>
    <edge id=":o_n_w2" function="walkingarea">
        <lane id=":o_n_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="343.50,692.64 341.50,692.64 339.53,694.59 339.46,696.59 340.74,696.52 341.74,696.22 342.51,695.67 343.06,694.90 343.39,693.89"/>
    </edge>
    <edge id=":o_se_0" function="internal">
        <lane id=":o_se_0_0" index="0" disallow="pedestrian" speed="6.46" length="4.86" width="3.25" shape="563.16,74.44 561.00,73.21 558.97,73.00 558.66,73.13"/>
    </edge>
    <edge id=":o_se_1" function="internal">
        <lane id=":o_se_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.05" width="3.25" shape="563.16,74.44 546.12,62.07"/>
    </edge>
    <edge id=":o_se_6" function="internal">
        <lane id=":o_se_6_0" index="0" disallow="pedestrian" speed="6.46" length="4.27" width="3.25" shape="558.66,73.13 557.07,73.81 555.31,75.64"/>
    </edge>
    <edge id=":o_se_2" function="internal">
        <lane id=":o_se_2_0" index="0" disallow="pedestrian" speed="13.89" length="21.10" width="3.25" shape="548.01,59.43 565.09,71.83"/>
    </edge>
    <edge id=":o_se_3" function="internal">
        <lane id=":o_se_3_0" index="0" disallow="pedestrian" speed="8.65" length="6.11" width="3.25" shape="548.01,59.43 552.10,62.87 552.49,63.52"/>
    </edge>
    <edge id=":o_se_7" function="internal">
        <lane id=":o_se_7_0" index="0" disallow="pedestrian" speed="8.65" length="11.09" width="3.25" shape="552.49,63.52 554.24,66.40 554.43,70.02 552.68,73.73"/>
    </edge>
    <edge id=":o_se_4" function="internal">
        <lane id=":o_se_4_0" index="0" disallow="pedestrian" speed="6.47" length="9.13" width="3.25" shape="547.42,69.91 548.61,67.66 548.79,65.61 547.96,63.75 546.12,62.07"/>
    </edge>
    <edge id=":o_se_5" function="internal">
        <lane id=":o_se_5_0" index="0" disallow="pedestrian" speed="8.64" length="17.19" width="3.25" shape="550.05,71.82 553.03,69.00 556.53,68.07 560.55,69.01 565.09,71.83"/>
    </edge>
    <edge id=":o_se_c0" function="crossing" crossingEdges="o_se_o_e o_e_o_se">
        <lane id=":o_se_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="564.51,69.31 560.58,74.49" outlineShape="566.11,70.53 562.17,75.70 561.13,75.07 560.15,74.73 559.21,74.72 558.31,75.02 558.03,75.22 558.99,73.28 562.92,68.10 566.03,70.50 566.11,70.40"/>
    </edge>
    <edge id=":o_se_c1" function="crossing" crossingEdges="o_se_o_sw o_sw_o_se">
        <lane id=":o_se_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="546.88,64.54 550.58,59.19" outlineShape="545.23,63.40 548.94,58.05 553.30,58.78 550.10,56.46 549.05,58.01 552.22,60.33 548.52,65.68 546.97,67.19 547.08,66.86 547.09,65.91 546.78,65.02 546.16,64.19"/>
    </edge>
    <edge id=":o_se_c2" function="crossing" crossingEdges="o_se_m_se m_se_o_se">
        <lane id=":o_se_c2_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="557.80,74.97 547.28,67.34" outlineShape="556.62,76.59 546.10,68.95 546.75,67.88 547.08,66.86 547.09,65.91 546.78,65.02 546.57,64.74 548.45,65.72 558.97,73.35 560.48,74.85 560.15,74.73 559.21,74.72 558.31,75.02 557.45,75.65"/>
    </edge>
    <edge id=":o_se_w0" function="walkingarea">
        <lane id=":o_se_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="556.62,76.59 558.24,77.77 560.98,77.35 562.22,75.77 561.13,75.07 560.15,74.73 559.21,74.72 558.31,75.02 557.45,75.65"/>
    </edge>
    <edge id=":o_se_w1" function="walkingarea">
        <lane id=":o_se_w1_0" index="0" allow="pedestrian" speed="2.78" length="13.52" width="4.00" shape="562.92,68.10 566.03,70.50 567.26,68.93 550.10,56.46 548.98,58.12 552.22,60.33"/>
    </edge>
    <edge id=":o_se_w2" function="walkingarea">
        <lane id=":o_se_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="545.15,63.38 544.04,65.04 544.49,67.78 546.10,68.95 546.75,67.88 547.08,66.86 547.09,65.91 546.78,65.02 546.16,64.19"/>
    </edge>
    <edge id=":o_sw_0" function="internal">
        <lane id=":o_sw_0_0" index="0" disallow="pedestrian" speed="6.46" length="9.13" width="3.25" shape="144.69,75.64 142.93,73.81 141.03,73.00 139.00,73.21 136.84,74.44"/>
    </edge>
    <edge id=":o_sw_1" function="internal">
        <lane id=":o_sw_1_0" index="0" disallow="pedestrian" speed="8.65" length="17.19" width="3.25" shape="147.32,73.73 145.57,70.02 145.76,66.40 147.90,62.87 151.99,59.43"/>
    </edge>
    <edge id=":o_sw_2" function="internal">
        <lane id=":o_sw_2_0" index="0" disallow="pedestrian" speed="6.47" length="4.86" width="3.25" shape="153.88,62.07 152.04,63.75 151.21,65.61 151.24,65.94"/>
    </edge>
    <edge id=":o_sw_3" function="internal">
        <lane id=":o_sw_3_0" index="0" disallow="pedestrian" speed="13.89" length="21.05" width="3.25" shape="153.88,62.07 136.84,74.44"/>
    </edge>
    <edge id=":o_sw_6" function="internal">
        <lane id=":o_sw_6_0" index="0" disallow="pedestrian" speed="6.47" length="4.27" width="3.25" shape="151.24,65.94 151.39,67.66 152.58,69.91"/>
    </edge>
    <edge id=":o_sw_4" function="internal">
        <lane id=":o_sw_4_0" index="0" disallow="pedestrian" speed="13.89" length="21.10" width="3.25" shape="134.91,71.83 151.99,59.43"/>
    </edge>
    <edge id=":o_sw_5" function="internal">
        <lane id=":o_sw_5_0" index="0" disallow="pedestrian" speed="8.64" length="6.11" width="3.25" shape="134.91,71.83 139.45,69.01 140.20,68.83"/>
    </edge>
    <edge id=":o_sw_7" function="internal">
        <lane id=":o_sw_7_0" index="0" disallow="pedestrian" speed="8.64" length="11.08" width="3.25" shape="140.20,68.83 143.47,68.07 146.97,69.00 149.95,71.82"/>
    </edge>
    <edge id=":o_sw_c0" function="crossing" crossingEdges="o_sw_m_sw m_sw_o_sw">
        <lane id=":o_sw_c0_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="152.72,67.34 142.20,74.97" outlineShape="153.90,68.95 143.38,76.59 142.55,75.65 141.69,75.02 140.79,74.72 139.85,74.73 139.52,74.85 141.03,73.35 151.55,65.72 153.43,64.74 153.22,65.02 152.91,65.91 152.92,66.86 153.25,67.88"/>
    </edge>
    <edge id=":o_sw_c1" function="crossing" crossingEdges="o_sw_o_se o_se_o_sw">
        <lane id=":o_sw_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="149.42,59.19 153.12,64.54" outlineShape="151.06,58.05 154.77,63.40 153.84,64.19 153.22,65.02 152.91,65.91 152.92,66.86 153.03,67.19 151.48,65.68 147.78,60.33 150.95,58.01 149.90,56.46 146.70,58.78"/>
    </edge>
    <edge id=":o_sw_c2" function="crossing" crossingEdges="o_sw_o_w o_w_o_sw">
        <lane id=":o_sw_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="139.42,74.49 135.49,69.31" outlineShape="137.83,75.70 133.89,70.52 135.94,66.60 132.74,68.93 133.89,70.40 137.08,68.10 141.01,73.28 141.97,75.22 141.69,75.02 140.79,74.72 139.85,74.73 138.87,75.07"/>
    </edge>
    <edge id=":o_sw_w0" function="walkingarea">
        <lane id=":o_sw_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="137.78,75.77 139.02,77.35 141.76,77.77 143.38,76.59 142.55,75.65 141.69,75.02 140.79,74.72 139.85,74.73 138.87,75.07"/>
    </edge>
    <edge id=":o_sw_w1" function="walkingarea">
        <lane id=":o_sw_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="153.90,68.95 155.51,67.78 155.96,65.04 154.85,63.38 153.84,64.19 153.22,65.02 152.91,65.91 152.92,66.86 153.25,67.88"/>
    </edge>
    <edge id=":o_sw_w2" function="walkingarea">
        <lane id=":o_sw_w2_0" index="0" allow="pedestrian" speed="2.78" length="13.52" width="4.00" shape="147.78,60.33 151.02,58.12 149.90,56.46 132.74,68.93 133.97,70.50 137.08,68.10"/>
    </edge>
    <edge id=":o_w_0" function="internal">
        <lane id=":o_w_0_0" index="0" disallow="pedestrian" speed="13.89" length="21.10" width="3.25" shape="19.01,468.67 12.49,448.60"/>
    </edge>
    <edge id=":o_w_1" function="internal">
        <lane id=":o_w_1_0" index="0" disallow="pedestrian" speed="8.65" length="6.12" width="3.25" shape="19.01,468.67 17.72,463.49 17.79,462.72"/>
    </edge>
    <edge id=":o_w_6" function="internal">
        <lane id=":o_w_6_0" index="0" disallow="pedestrian" speed="8.65" length="11.08" width="3.25" shape="17.79,462.72 18.07,459.38 20.04,456.33 23.64,454.36"/>
    </edge>
    <edge id=":o_w_2" function="internal">
        <lane id=":o_w_2_0" index="0" disallow="pedestrian" speed="6.47" length="9.14" width="3.25" shape="25.65,460.54 23.36,461.66 22.01,463.22 21.58,465.21 22.09,467.65"/>
    </edge>
    <edge id=":o_w_3" function="internal">
        <lane id=":o_w_3_0" index="0" disallow="pedestrian" speed="8.65" length="17.19" width="3.25" shape="24.65,457.45 20.59,457.97 17.21,456.67 14.51,453.55 12.49,448.60"/>
    </edge>
    <edge id=":o_w_4" function="internal">
        <lane id=":o_w_4_0" index="0" disallow="pedestrian" speed="6.47" length="4.85" width="3.25" shape="15.59,447.62 16.61,449.89 18.13,451.25 18.45,451.33"/>
    </edge>
    <edge id=":o_w_5" function="internal">
        <lane id=":o_w_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.05" width="3.25" shape="15.59,447.62 22.09,467.65"/>
    </edge>
    <edge id=":o_w_7" function="internal">
        <lane id=":o_w_7_0" index="0" disallow="pedestrian" speed="6.47" length="4.27" width="3.25" shape="18.45,451.33 20.14,451.71 22.64,451.27"/>
    </edge>
    <edge id=":o_w_c0" function="crossing" crossingEdges="o_w_o_n o_n_o_w">
        <lane id=":o_w_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="22.93,465.21 16.79,467.36" outlineShape="23.59,467.10 17.45,469.24 14.35,466.09 15.58,469.85 17.33,469.20 16.13,465.47 22.27,463.32 24.41,463.01 24.14,463.21 23.57,463.97 23.29,464.87 23.31,465.91"/>
    </edge>
    <edge id=":o_w_c1" function="crossing" crossingEdges="o_w_m_w m_w_o_w">
        <lane id=":o_w_c1_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="20.23,450.35 24.25,462.71" outlineShape="22.10,449.63 26.19,462.18 25.00,462.58 24.14,463.21 23.57,463.97 23.29,464.87 23.30,465.22 22.35,463.33 18.33,450.96 17.99,448.87 18.19,449.15 18.94,449.72 19.85,450.01 20.91,450.01"/>
    </edge>
    <edge id=":o_w_c2" function="crossing" crossingEdges="o_w_o_sw o_sw_o_w">
        <lane id=":o_w_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="11.48,450.97 17.70,449.10" outlineShape="10.90,449.06 17.12,447.18 17.59,448.30 18.19,449.15 18.94,449.72 19.85,450.01 20.19,450.01 18.28,451.01 12.05,452.89 10.94,449.12 10.82,449.15"/>
    </edge>
    <edge id=":o_w_w0" function="walkingarea">
        <lane id=":o_w_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.52" width="4.00" shape="12.05,452.89 10.94,449.12 9.02,449.67 15.58,469.85 17.45,469.16 16.13,465.47"/>
    </edge>
    <edge id=":o_w_w1" function="walkingarea">
        <lane id=":o_w_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="23.64,467.16 25.52,466.47 26.77,463.99 26.15,462.09 25.00,462.58 24.14,463.21 23.57,463.97 23.29,464.87 23.31,465.91"/>
    </edge>
    <edge id=":o_w_w2" function="walkingarea">
        <lane id=":o_w_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="22.13,449.73 21.51,447.83 19.05,446.55 17.13,447.10 17.59,448.30 18.19,449.15 18.94,449.72 19.85,450.01 20.91,450.01"/>
    </edge>
    <edge id=":rb_e_0" function="internal">
        <lane id=":rb_e_0_0" index="0" disallow="pedestrian" speed="7.20" length="8.91" width="4.00" shape="378.38,360.90 376.17,360.52 374.16,360.91 372.35,362.04 370.74,363.93"/>
    </edge>
    <edge id=":rb_e_1" function="internal">
        <lane id=":rb_e_1_0" index="0" disallow="pedestrian" speed="7.27" length="4.62" width="3.25" shape="374.97,350.86 375.16,353.33 375.96,355.31"/>
    </edge>
    <edge id=":rb_e_2" function="internal">
        <lane id=":rb_e_2_0" index="0" disallow="pedestrian" speed="8.33" length="14.05" width="4.00" shape="374.97,350.86 374.72,354.99 374.18,357.83 372.97,360.44 370.74,363.93"/>
    </edge>
    <edge id=":rb_e_3" function="internal">
        <lane id=":rb_e_3_0" index="0" disallow="pedestrian" speed="7.27" length="4.30" width="3.25" shape="375.96,355.31 377.37,356.81 379.38,357.81"/>
    </edge>
    <edge id=":rb_e_c0" function="crossing" crossingEdges="rb_e_m_e m_e_rb_e">
        <lane id=":rb_e_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="377.98,355.64 375.98,361.82" outlineShape="379.89,356.26 377.88,362.44 376.87,362.24 375.90,362.29 374.97,362.59 374.08,363.15 373.22,363.97 373.15,364.05 376.99,352.23 377.21,353.45 377.61,354.43 378.18,355.22 378.94,355.83"/>
    </edge>
    <edge id=":rb_e_w0" function="walkingarea">
        <lane id=":rb_e_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="372.79,364.46 374.46,365.57 377.26,364.34 377.88,362.44 376.87,362.24 375.90,362.29 374.97,362.59 374.08,363.15 373.22,363.97"/>
    </edge>
    <edge id=":rb_e_w1" function="walkingarea">
        <lane id=":rb_e_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="379.89,356.26 380.50,354.36 378.93,351.72 376.93,351.64 377.00,352.28 377.21,353.45 377.61,354.43 378.18,355.22 378.94,355.83"/>
    </edge>
    <edge id=":rb_n_0" function="internal">
        <lane id=":rb_n_0_0" index="0" disallow="pedestrian" speed="7.19" length="8.90" width="4.00" shape="348.38,380.34 348.05,378.13 347.06,376.34 345.43,374.97 343.13,374.02"/>
    </edge>
    <edge id=":rb_n_1" function="internal">
        <lane id=":rb_n_1_0" index="0" disallow="pedestrian" speed="7.26" length="4.62" width="3.25" shape="356.87,374.02 354.57,374.97 352.94,376.34"/>
    </edge>
    <edge id=":rb_n_2" function="internal">
        <lane id=":rb_n_2_0" index="0" disallow="pedestrian" speed="8.33" length="14.04" width="4.00" shape="356.87,374.02 352.86,375.07 350.00,375.41 347.14,375.07 343.13,374.02"/>
    </edge>
    <edge id=":rb_n_3" function="internal">
        <lane id=":rb_n_3_0" index="0" disallow="pedestrian" speed="7.26" length="4.28" width="3.25" shape="352.94,376.34 351.95,378.13 351.62,380.34"/>
    </edge>
    <edge id=":rb_n_c0" function="crossing" crossingEdges="rb_n_m_n m_n_rb_n">
        <lane id=":rb_n_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="353.25,378.34 346.75,378.34" outlineShape="353.25,380.34 346.75,380.34 346.63,379.32 346.29,378.42 345.71,377.63 344.90,376.95 343.86,376.39 343.75,376.34 356.25,376.34 356.14,376.39 355.10,376.95 354.29,377.63 353.71,378.42 353.37,379.32"/>
    </edge>
    <edge id=":rb_n_w0" function="walkingarea">
        <lane id=":rb_n_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.48" width="4.00" shape="343.27,376.14 342.73,378.06 344.75,380.34 346.75,380.34 346.63,379.32 346.29,378.42 345.71,377.63 344.90,376.95 343.86,376.39"/>
    </edge>
    <edge id=":rb_n_w1" function="walkingarea">
        <lane id=":rb_n_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.48" width="4.00" shape="353.25,380.34 355.25,380.34 357.27,378.06 356.73,376.14 356.14,376.39 355.10,376.95 354.29,377.63 353.71,378.42 353.37,379.32"/>
    </edge>
    <edge id=":rb_se_0" function="internal">
        <lane id=":rb_se_0_0" index="0" disallow="pedestrian" speed="7.21" length="8.93" width="4.00" shape="369.18,326.40 368.14,328.39 367.88,330.43 368.40,332.51 369.70,334.63"/>
    </edge>
    <edge id=":rb_se_1" function="internal">
        <lane id=":rb_se_1_0" index="0" disallow="pedestrian" speed="7.27" length="4.63" width="3.25" shape="358.57,326.53 360.99,327.11 363.12,326.97"/>
    </edge>
    <edge id=":rb_se_2" function="internal">
        <lane id=":rb_se_2_0" index="0" disallow="pedestrian" speed="8.33" length="14.08" width="4.00" shape="358.57,326.53 362.43,328.04 364.96,329.45 367.07,331.42 369.70,334.63"/>
    </edge>
    <edge id=":rb_se_3" function="internal">
        <lane id=":rb_se_3_0" index="0" disallow="pedestrian" speed="7.27" length="4.29" width="3.25" shape="363.12,326.97 364.98,326.09 366.55,324.49"/>
    </edge>
    <edge id=":rb_se_c0" function="crossing" crossingEdges="rb_se_m_se m_se_rb_se">
        <lane id=":rb_se_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="364.06,325.16 369.32,328.98" outlineShape="365.23,323.54 370.49,327.36 369.98,328.26 369.73,329.20 369.73,330.18 369.99,331.21 370.50,332.28 360.47,325.02 361.73,325.20 362.79,325.13 363.72,324.83 364.54,324.30"/>
    </edge>
    <edge id=":rb_se_w0" function="walkingarea">
        <lane id=":rb_se_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="370.83,332.84 372.40,331.60 372.11,328.53 370.49,327.36 369.98,328.26 369.73,329.20 369.73,330.18 369.99,331.21 370.50,332.28"/>
    </edge>
    <edge id=":rb_se_w1" function="walkingarea">
        <lane id=":rb_se_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="365.23,323.54 363.61,322.36 360.62,323.02 359.93,324.90 360.56,325.04 361.73,325.20 362.79,325.13 363.72,324.83 364.54,324.30"/>
    </edge>
    <edge id=":rb_sw_0" function="internal">
        <lane id=":rb_sw_0_0" index="0" disallow="pedestrian" speed="7.20" length="8.92" width="4.00" shape="333.45,324.49 335.02,326.09 336.88,326.97 339.01,327.11 341.43,326.53"/>
    </edge>
    <edge id=":rb_sw_1" function="internal">
        <lane id=":rb_sw_1_0" index="0" disallow="pedestrian" speed="7.28" length="4.63" width="3.25" shape="330.30,334.63 331.60,332.51 332.12,330.43"/>
    </edge>
    <edge id=":rb_sw_2" function="internal">
        <lane id=":rb_sw_2_0" index="0" disallow="pedestrian" speed="8.33" length="14.08" width="4.00" shape="330.30,334.63 332.93,331.42 335.04,329.45 337.57,328.04 341.43,326.53"/>
    </edge>
    <edge id=":rb_sw_3" function="internal">
        <lane id=":rb_sw_3_0" index="0" disallow="pedestrian" speed="7.28" length="4.30" width="3.25" shape="332.12,330.43 331.86,328.39 330.82,326.40"/>
    </edge>
    <edge id=":rb_sw_c0" function="crossing" crossingEdges="rb_sw_m_sw m_sw_rb_sw">
        <lane id=":rb_sw_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="330.68,328.98 335.94,325.16" outlineShape="329.43,327.42 334.77,323.54 335.46,324.30 336.28,324.83 337.21,325.13 338.27,325.20 339.44,325.04 329.47,332.33 330.01,331.21 330.27,330.18 330.27,329.20 330.02,328.26"/>
    </edge>
    <edge id=":rb_sw_w0" function="walkingarea">
        <lane id=":rb_sw_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="340.07,324.90 339.38,323.02 336.39,322.36 334.77,323.54 335.46,324.30 336.28,324.83 337.21,325.13 338.27,325.20 339.44,325.04"/>
    </edge>
    <edge id=":rb_sw_w1" function="walkingarea">
        <lane id=":rb_sw_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="329.51,327.36 327.89,328.53 327.60,331.60 329.17,332.84 329.50,332.28 330.01,331.21 330.27,330.18 330.27,329.20 330.02,328.26"/>
    </edge>
    <edge id=":rb_w_0" function="internal">
        <lane id=":rb_w_0_0" index="0" disallow="pedestrian" speed="7.27" length="4.62" width="3.25" shape="329.26,363.93 327.65,362.04 325.84,360.91"/>
    </edge>
    <edge id=":rb_w_1" function="internal">
        <lane id=":rb_w_1_0" index="0" disallow="pedestrian" speed="8.33" length="14.05" width="4.00" shape="329.26,363.93 327.03,360.44 325.82,357.83 325.28,354.99 325.03,350.86"/>
    </edge>
    <edge id=":rb_w_3" function="internal">
        <lane id=":rb_w_3_0" index="0" disallow="pedestrian" speed="7.27" length="4.28" width="3.25" shape="325.84,360.91 323.83,360.52 321.62,360.90"/>
    </edge>
    <edge id=":rb_w_2" function="internal">
        <lane id=":rb_w_2_0" index="0" disallow="pedestrian" speed="7.20" length="8.92" width="4.00" shape="320.62,357.81 322.63,356.81 324.04,355.31 324.84,353.33 325.03,350.86"/>
    </edge>
    <edge id=":rb_w_c0" function="crossing" crossingEdges="rb_w_m_w m_w_rb_w">
        <lane id=":rb_w_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="324.02,361.82 322.02,355.64" outlineShape="322.12,362.44 320.11,356.26 321.06,355.83 321.82,355.22 322.39,354.43 322.79,353.45 323.00,352.28 326.85,364.05 326.78,363.97 325.92,363.15 325.03,362.59 324.10,362.29 323.13,362.24"/>
    </edge>
    <edge id=":rb_w_w0" function="walkingarea">
        <lane id=":rb_w_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="322.12,362.44 322.74,364.34 325.54,365.57 327.21,364.46 326.78,363.97 325.92,363.15 325.03,362.59 324.10,362.29 323.13,362.24"/>
    </edge>
    <edge id=":rb_w_w1" function="walkingarea">
        <lane id=":rb_w_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="323.07,351.64 321.07,351.72 319.50,354.36 320.11,356.26 321.06,355.83 321.82,355.22 322.39,354.43 322.79,353.45 323.00,352.28"/>
    </edge>

    <edge id="m_e_m_n" from="m_e" to="m_n" priority="2" type="inner">
        <lane id="m_e_m_n_0" index="0" allow="pedestrian" speed="11.11" length="187.02" width="2.00" shape="513.75,416.27 362.45,526.21"/>
        <lane id="m_e_m_n_1" index="1" disallow="pedestrian" speed="11.11" length="187.02" width="3.25" shape="512.20,414.15 360.91,524.08"/>
    </edge>
    <edge id="m_e_m_se" from="m_e" to="m_se" priority="2" type="inner">
        <lane id="m_e_m_se_0" index="0" allow="pedestrian" speed="11.11" length="186.95" width="2.00" shape="513.35,395.21 455.56,217.41"/>
        <lane id="m_e_m_se_1" index="1" disallow="pedestrian" speed="11.11" length="186.95" width="3.25" shape="515.85,394.40 458.06,216.60"/>
    </edge>
    <edge id="m_e_o_e" from="m_e" to="o_e" priority="3" type="radial">
        <lane id="m_e_o_e_0" index="0" allow="pedestrian" speed="13.89" length="160.32" width="2.00" shape="525.72,399.18 678.18,448.78"/>
        <lane id="m_e_o_e_1" index="1" disallow="pedestrian" speed="13.89" length="160.32" width="3.25" shape="524.91,401.68 677.36,451.27"/>
        <lane id="m_e_o_e_2" index="2" disallow="pedestrian" speed="13.89" length="160.32" width="3.25" shape="523.91,404.77 676.36,454.36"/>
    </edge>
    <edge id="m_e_rb_e" from="m_e" to="rb_e" priority="3" type="spoke">
        <lane id="m_e_rb_e_0" index="0" allow="pedestrian" speed="11.11" length="137.34" width="2.00" shape="508.18,405.84 377.57,363.39"/>
        <lane id="m_e_rb_e_1" index="1" disallow="pedestrian" speed="11.11" length="137.34" width="3.25" shape="508.99,403.34 378.38,360.90"/>
    </edge>
    <edge id="m_n_m_e" from="m_n" to="m_e" priority="2" type="inner">
        <lane id="m_n_m_e_0" index="0" allow="pedestrian" speed="11.11" length="187.02" width="2.00" shape="357.46,519.33 508.75,409.39"/>
        <lane id="m_n_m_e_1" index="1" disallow="pedestrian" speed="11.11" length="187.02" width="3.25" shape="359.00,521.45 510.29,411.52"/>
    </edge>
    <edge id="m_n_m_w" from="m_n" to="m_w" priority="2" type="inner">
        <lane id="m_n_m_w_0" index="0" allow="pedestrian" speed="11.11" length="187.02" width="2.00" shape="337.55,526.21 186.25,416.27"/>
        <lane id="m_n_m_w_1" index="1" disallow="pedestrian" speed="11.11" length="187.02" width="3.25" shape="339.09,524.08 187.80,414.15"/>
    </edge>
    <edge id="m_n_o_n" from="m_n" to="o_n" priority="3" type="radial">
        <lane id="m_n_o_n_0" index="0" allow="pedestrian" speed="13.89" length="160.33" width="2.00" shape="357.50,532.31 357.50,692.64"/>
        <lane id="m_n_o_n_1" index="1" disallow="pedestrian" speed="13.89" length="160.33" width="3.25" shape="354.88,532.31 354.88,692.64"/>
        <lane id="m_n_o_n_2" index="2" disallow="pedestrian" speed="13.89" length="160.33" width="3.25" shape="351.62,532.31 351.62,692.64"/>
    </edge>
    <edge id="m_n_rb_n" from="m_n" to="rb_n" priority="3" type="spoke">
        <lane id="m_n_rb_n_0" index="0" allow="pedestrian" speed="11.11" length="137.35" width="2.00" shape="345.75,517.70 345.75,380.34"/>
        <lane id="m_n_rb_n_1" index="1" disallow="pedestrian" speed="11.11" length="137.35" width="3.25" shape="348.38,517.70 348.38,380.34"/>
    </edge>
    <edge id="m_se_m_e" from="m_se" to="m_e" priority="2" type="inner">
        <lane id="m_se_m_e_0" index="0" allow="pedestrian" speed="11.11" length="186.95" width="2.00" shape="463.64,214.79 521.44,392.58"/>
        <lane id="m_se_m_e_1" index="1" disallow="pedestrian" speed="11.11" length="186.95" width="3.25" shape="461.15,215.60 518.94,393.39"/>
    </edge>
    <edge id="m_se_m_sw" from="m_se" to="m_sw" priority="2" type="inner">
        <lane id="m_se_m_sw_0" index="0" allow="pedestrian" speed="11.11" length="186.99" width="2.00" shape="443.50,208.65 256.50,208.65"/>
        <lane id="m_se_m_sw_1" index="1" disallow="pedestrian" speed="11.11" length="186.99" width="3.25" shape="443.50,206.03 256.50,206.03"/>
    </edge>
    <edge id="m_se_o_se" from="m_se" to="o_se" priority="3" type="radial">
        <lane id="m_se_o_se_0" index="0" allow="pedestrian" speed="13.89" length="160.34" width="2.00" shape="451.09,198.12 545.29,68.37"/>
        <lane id="m_se_o_se_1" index="1" disallow="pedestrian" speed="13.89" length="160.34" width="3.25" shape="453.22,199.66 547.42,69.91"/>
        <lane id="m_se_o_se_2" index="2" disallow="pedestrian" speed="13.89" length="160.34" width="3.25" shape="455.85,201.57 550.05,71.82"/>
    </edge>
    <edge id="m_se_rb_se" from="m_se" to="rb_se" priority="3" type="spoke">
        <lane id="m_se_rb_se_0" index="0" allow="pedestrian" speed="11.11" length="137.32" width="2.00" shape="452.01,216.85 371.30,327.95"/>
        <lane id="m_se_rb_se_1" index="1" disallow="pedestrian" speed="11.11" length="137.32" width="3.25" shape="449.88,215.31 369.18,326.40"/>
    </edge>
    <edge id="m_sw_m_se" from="m_sw" to="m_se" priority="2" type="inner">
        <lane id="m_sw_m_se_0" index="0" allow="pedestrian" speed="11.11" length="186.99" width="2.00" shape="256.50,200.15 443.50,200.15"/>
        <lane id="m_sw_m_se_1" index="1" disallow="pedestrian" speed="11.11" length="186.99" width="3.25" shape="256.50,202.78 443.50,202.78"/>
    </edge>
    <edge id="m_sw_m_w" from="m_sw" to="m_w" priority="2" type="inner">
        <lane id="m_sw_m_w_0" index="0" allow="pedestrian" speed="11.11" length="186.95" width="2.00" shape="244.44,217.41 186.65,395.21"/>
        <lane id="m_sw_m_w_1" index="1" disallow="pedestrian" speed="11.11" length="186.95" width="3.25" shape="241.94,216.60 184.15,394.40"/>
    </edge>
    <edge id="m_sw_o_sw" from="m_sw" to="o_sw" priority="3" type="radial">
        <lane id="m_sw_o_sw_0" index="0" allow="pedestrian" speed="13.89" length="160.34" width="2.00" shape="236.77,206.93 142.57,77.18"/>
        <lane id="m_sw_o_sw_1" index="1" disallow="pedestrian" speed="13.89" length="160.34" width="3.25" shape="238.89,205.39 144.69,75.64"/>
        <lane id="m_sw_o_sw_2" index="2" disallow="pedestrian" speed="13.89" length="160.34" width="3.25" shape="241.52,203.48 147.32,73.73"/>
    </edge>
    <edge id="m_sw_rb_sw" from="m_sw" to="rb_sw" priority="3" type="spoke">
        <lane id="m_sw_rb_sw_0" index="0" allow="pedestrian" speed="11.11" length="137.32" width="2.00" shape="254.87,211.86 335.58,322.95"/>
        <lane id="m_sw_rb_sw_1" index="1" disallow="pedestrian" speed="11.11" length="137.32" width="3.25" shape="252.75,213.40 333.45,324.49"/>
    </edge>
    <edge id="m_w_m_n" from="m_w" to="m_n" priority="2" type="inner">
        <lane id="m_w_m_n_0" index="0" allow="pedestrian" speed="11.11" length="187.02" width="2.00" shape="191.25,409.39 342.54,519.33"/>
        <lane id="m_w_m_n_1" index="1" disallow="pedestrian" speed="11.11" length="187.02" width="3.25" shape="189.71,411.52 341.00,521.45"/>
    </edge>
    <edge id="m_w_m_sw" from="m_w" to="m_sw" priority="2" type="inner">
        <lane id="m_w_m_sw_0" index="0" allow="pedestrian" speed="11.11" length="186.95" width="2.00" shape="178.56,392.58 236.36,214.79"/>
        <lane id="m_w_m_sw_1" index="1" disallow="pedestrian" speed="11.11" length="186.95" width="3.25" shape="181.06,393.39 238.85,215.60"/>
    </edge>
    <edge id="m_w_o_w" from="m_w" to="o_w" priority="3" type="radial">
        <lane id="m_w_o_w_0" index="0" allow="pedestrian" speed="13.89" length="160.32" width="2.00" shape="178.92,413.45 26.46,463.04"/>
        <lane id="m_w_o_w_1" index="1" disallow="pedestrian" speed="13.89" length="160.32" width="3.25" shape="178.10,410.95 25.65,460.54"/>
        <lane id="m_w_o_w_2" index="2" disallow="pedestrian" speed="13.89" length="160.32" width="3.25" shape="177.10,407.86 24.65,457.45"/>
    </edge>
    <edge id="m_w_rb_w" from="m_w" to="rb_w" priority="3" type="spoke">
        <lane id="m_w_rb_w_0" index="0" allow="pedestrian" speed="11.11" length="137.34" width="2.00" shape="189.19,397.75 319.80,355.31"/>
        <lane id="m_w_rb_w_1" index="1" disallow="pedestrian" speed="11.11" length="137.34" width="3.25" shape="190.00,400.25 320.62,357.81"/>
    </edge>
    <edge id="o_e_m_e" from="o_e" to="m_e" priority="3" type="radial">
        <lane id="o_e_m_e_0" index="0" allow="pedestrian" speed="13.89" length="160.32" width="2.00" shape="673.54,463.04 521.08,413.45"/>
        <lane id="o_e_m_e_1" index="1" disallow="pedestrian" speed="13.89" length="160.32" width="3.25" shape="674.35,460.54 521.90,410.95"/>
        <lane id="o_e_m_e_2" index="2" disallow="pedestrian" speed="13.89" length="160.32" width="3.25" shape="675.35,457.45 522.90,407.86"/>
    </edge>
    <edge id="o_e_o_n" from="o_e" to="o_n" priority="4" type="ring" shape="682.87,458.16 681.29,462.90 679.65,467.62 677.93,472.31 676.15,476.98 674.31,481.63 672.39,486.24 670.41,490.83 668.37,495.40 666.26,499.93 664.09,504.43 661.85,508.90 659.55,513.33 657.19,517.74 654.76,522.11 652.27,526.44 649.72,530.74 647.11,535.00 644.44,539.22 641.71,543.41 638.92,547.56 636.06,551.66 633.16,555.72 630.19,559.75 627.17,563.73 624.09,567.66 620.95,571.55 617.76,575.40 614.51,579.20 611.21,582.95 607.86,586.66 604.45,590.32 601.00,593.93 597.49,597.49 593.93,601.00 590.32,604.45 586.66,607.86 582.95,611.21 579.20,614.51 575.40,617.76 571.55,620.95 567.66,624.09 563.73,627.17 559.75,630.19 555.72,633.16 551.66,636.06 547.56,638.92 543.41,641.71 539.22,644.44 535.00,647.11 530.74,649.72 526.44,652.27 522.11,654.76 517.74,657.19 513.33,659.55 508.90,661.85 504.43,664.09 499.93,666.26 495.40,668.37 490.83,670.41 486.24,672.39 481.63,674.31 476.98,676.15 472.31,677.93 467.62,679.65 462.90,681.29 458.16,682.87 453.39,684.38 448.61,685.82 443.80,687.20 438.98,688.50 434.13,689.74 429.27,690.90 424.40,692.00 419.51,693.03 414.60,693.99 409.68,694.87 404.75,695.69 399.81,696.44 394.86,697.11 389.90,697.72 384.93,698.25 379.95,698.72 374.97,699.11 369.98,699.43 364.99,699.68 359.99,699.86 355.00,699.96 350.00,700.00">
        <lane id="o_e_o_n_0" index="0" allow="pedestrian" speed="13.89" length="422.35" width="2.00" shape="683.49,469.50 681.91,473.80 680.11,478.52 678.25,483.23 676.30,487.90 674.30,492.54 672.24,497.16 670.10,501.75 667.90,506.31 665.64,510.83 663.31,515.31 660.92,519.78 658.46,524.20 655.94,528.58 653.36,532.93 650.72,537.25 648.02,541.52 645.25,545.76 642.43,549.96 639.53,554.11 636.60,558.22 633.59,562.30 630.54,566.33 627.42,570.31 624.24,574.24 621.01,578.14 617.72,581.99 614.38,585.78 610.99,589.53 607.54,593.24 604.05,596.89 600.50,600.50 596.89,604.05 593.24,607.54 589.53,610.99 585.78,614.38 581.99,617.72 578.14,621.01 574.24,624.24 570.31,627.42 566.33,630.54 562.30,633.59 558.22,636.60 554.11,639.53 549.96,642.43 545.76,645.25 541.52,648.02 537.25,650.72 532.93,653.36 528.58,655.94 524.20,658.46 519.78,660.92 515.31,663.31 510.83,665.64 506.31,667.90 501.75,670.10 497.16,672.24 492.54,674.30 487.90,676.30 483.23,678.25 478.52,680.11 473.80,681.91 469.05,683.65 464.27,685.31 459.47,686.91 454.64,688.44 449.81,689.90 444.94,691.29 440.06,692.61 435.15,693.87 430.23,695.04 425.31,696.15 420.36,697.19 415.38,698.17 410.40,699.06 405.42,699.89 400.41,700.65 395.40,701.32 390.38,701.94 385.35,702.48 380.32,702.95 375.27,703.35 370.22,703.67 365.17,703.93 360.58,704.09"/>
        <lane id="o_e_o_n_1" index="1" disallow="pedestrian" speed="13.89" length="422.35" width="3.25" shape="680.99,468.67 679.45,472.88 677.66,477.57 675.82,482.24 673.89,486.87 671.90,491.48 669.85,496.07 667.73,500.63 665.55,505.15 663.30,509.64 660.99,514.09 658.62,518.52 656.17,522.91 653.67,527.26 651.11,531.58 648.49,535.86 645.81,540.10 643.07,544.31 640.26,548.48 637.39,552.60 634.48,556.67 631.49,560.72 628.46,564.72 625.36,568.67 622.21,572.58 619.00,576.45 615.74,580.26 612.42,584.03 609.06,587.76 605.63,591.44 602.17,595.06 598.64,598.64 595.06,602.17 591.44,605.63 587.76,609.06 584.03,612.42 580.26,615.74 576.45,619.00 572.58,622.21 568.67,625.36 564.72,628.46 560.72,631.49 556.67,634.48 552.60,637.39 548.48,640.26 544.31,643.07 540.10,645.81 535.86,648.49 531.58,651.11 527.26,653.67 522.91,656.17 518.52,658.62 514.09,660.99 509.64,663.30 505.15,665.55 500.63,667.73 496.07,669.85 491.48,671.90 486.87,673.89 482.24,675.82 477.57,677.66 472.88,679.45 468.17,681.18 463.42,682.83 458.66,684.42 453.87,685.93 449.07,687.38 444.24,688.77 439.39,690.07 434.52,691.32 429.64,692.48 424.75,693.59 419.83,694.62 414.90,695.59 409.96,696.47 405.01,697.29 400.04,698.05 395.07,698.72 390.09,699.33 385.09,699.87 380.09,700.34 375.09,700.73 370.07,701.05 365.06,701.30 360.55,701.47"/>
    </edge>
    <edge id="o_e_o_se" from="o_e" to="o_se" priority="4" type="ring" shape="682.87,458.16 684.38,453.39 685.82,448.61 687.20,443.80 688.50,438.98 689.74,434.13 690.90,429.27 692.00,424.40 693.03,419.51 693.99,414.60 694.87,409.68 695.69,404.75 696.44,399.81 697.11,394.86 697.72,389.90 698.25,384.93 698.72,379.95 699.11,374.97 699.43,369.98 699.68,364.99 699.86,359.99 699.96,355.00 700.00,350.00 699.96,345.00 699.86,340.01 699.68,335.01 699.43,330.02 699.11,325.03 698.72,320.05 698.25,315.07 697.72,310.10 697.11,305.14 696.44,300.19 695.69,295.25 694.87,290.32 693.99,285.40 693.03,280.49 692.00,275.60 690.90,270.73 689.74,265.87 688.50,261.02 687.20,256.20 685.82,251.39 684.38,246.61 682.87,241.84 681.29,237.10 679.65,232.38 677.93,227.69 676.15,223.02 674.31,218.37 672.39,213.76 670.41,209.17 668.37,204.60 666.26,200.07 664.09,195.57 661.85,191.10 659.55,186.67 657.19,182.26 654.76,177.89 652.27,173.56 649.72,169.26 647.11,165.00 644.44,160.78 641.71,156.59 638.92,152.44 636.06,148.34 633.16,144.28 630.19,140.25 627.17,136.27 624.09,132.34 620.95,128.45 617.76,124.60 614.51,120.80 611.21,117.05 607.86,113.34 604.45,109.68 601.00,106.07 597.49,102.51 593.93,99.00 590.32,95.55 586.66,92.14 582.95,88.79 579.20,85.49 575.40,82.24 571.55,79.05 567.66,75.91 563.73,72.83 559.75,69.81 555.72,66.84">
        <lane id="o_e_o_se_0" index="0" allow="pedestrian" speed="13.89" length="415.17" width="2.00" shape="681.91,446.83 683.11,442.66 684.39,437.90 685.61,433.11 686.76,428.31 687.85,423.49 688.87,418.66 689.81,413.82 690.68,408.96 691.49,404.08 692.23,399.21 692.90,394.32 693.50,389.42 694.02,384.51 694.49,379.58 694.87,374.67 695.19,369.74 695.43,364.81 695.61,359.87 695.71,354.94 695.75,350.00 695.71,345.06 695.61,340.13 695.43,335.19 695.19,330.26 694.87,325.33 694.49,320.42 694.02,315.49 693.50,310.58 692.90,305.68 692.23,300.79 691.49,295.92 690.68,291.04 689.81,286.18 688.87,281.34 687.85,276.51 686.76,271.69 685.61,266.89 684.39,262.10 683.11,257.34 681.74,252.59 680.32,247.86 678.83,243.15 677.27,238.47 675.65,233.81 673.95,229.18 672.19,224.56 670.37,219.97 668.48,215.42 666.52,210.88 664.50,206.36 662.42,201.89 660.28,197.45 658.06,193.03 655.79,188.65 653.46,184.30 651.06,179.98 648.60,175.70 646.08,171.45 643.50,167.25 640.86,163.08 638.17,158.94 635.41,154.84 632.59,150.79 629.72,146.78 626.79,142.80 623.80,138.87 620.76,134.99 617.66,131.14 614.51,127.34 611.30,123.59 608.04,119.88 604.73,116.21 601.36,112.60 597.95,109.03 594.48,105.52 590.97,102.05 587.40,98.64 583.79,95.27 580.12,91.96 576.41,88.70 572.66,85.49 568.86,82.34 565.01,79.24 561.60,76.56"/>
        <lane id="o_e_o_se_1" index="1" disallow="pedestrian" speed="13.89" length="415.17" width="3.25" shape="684.41,447.62 685.63,443.36 686.93,438.57 688.16,433.74 689.32,428.90 690.41,424.05 691.44,419.19 692.39,414.30 693.27,409.40 694.09,404.49 694.83,399.58 695.50,394.65 696.11,389.71 696.63,384.77 697.10,379.81 697.49,374.85 697.81,369.89 698.06,364.92 698.24,359.94 698.34,354.98 698.38,350.00 698.34,345.02 698.24,340.06 698.06,335.08 697.81,330.11 697.49,325.15 697.10,320.19 696.63,315.23 696.11,310.29 695.50,305.35 694.83,300.42 694.09,295.51 693.27,290.60 692.39,285.70 691.44,280.81 690.41,275.95 689.32,271.10 688.16,266.26 686.93,261.43 685.63,256.64 684.26,251.85 682.83,247.09 681.32,242.34 679.75,237.62 678.12,232.93 676.41,228.26 674.64,223.61 672.80,218.98 670.89,214.39 668.92,209.82 666.89,205.27 664.79,200.77 662.63,196.29 660.40,191.84 658.11,187.43 655.76,183.04 653.35,178.69 650.87,174.38 648.33,170.10 645.73,165.86 643.07,161.66 640.35,157.49 637.58,153.36 634.73,149.28 631.84,145.23 628.89,141.22 625.88,137.26 622.82,133.35 619.69,129.48 616.52,125.65 613.28,121.86 610.00,118.13 606.66,114.44 603.27,110.80 599.83,107.20 596.34,103.66 592.80,100.17 589.20,96.73 585.56,93.34 581.87,90.00 578.14,86.72 574.35,83.48 570.52,80.31 566.65,77.18 563.16,74.44"/>
    </edge>
    <edge id="o_n_m_n" from="o_n" to="m_n" priority="3" type="radial">
        <lane id="o_n_m_n_0" index="0" allow="pedestrian" speed="13.89" length="160.33" width="2.00" shape="342.50,692.64 342.50,532.31"/>
        <lane id="o_n_m_n_1" index="1" disallow="pedestrian" speed="13.89" length="160.33" width="3.25" shape="345.12,692.64 345.12,532.31"/>
        <lane id="o_n_m_n_2" index="2" disallow="pedestrian" speed="13.89" length="160.33" width="3.25" shape="348.38,692.64 348.38,532.31"/>
    </edge>
    <edge id="o_n_o_e" from="o_n" to="o_e" priority="4" type="ring" shape="350.00,700.00 355.00,699.96 359.99,699.86 364.99,699.68 369.98,699.43 374.97,699.11 379.95,698.72 384.93,698.25 389.90,697.72 394.86,697.11 399.81,696.44 404.75,695.69 409.68,694.87 414.60,693.99 419.51,693.03 424.40,692.00 429.27,690.90 434.13,689.74 438.98,688.50 443.80,687.20 448.61,685.82 453.39,684.38 458.16,682.87 462.90,681.29 467.62,679.65 472.31,677.93 476.98,676.15 481.63,674.31 486.24,672.39 490.83,670.41 495.40,668.37 499.93,666.26 504.43,664.09 508.90,661.85 513.33,659.55 517.74,657.19 522.11,654.76 526.44,652.27 530.74,649.72 535.00,647.11 539.22,644.44 543.41,641.71 547.56,638.92 551.66,636.06 555.72,633.16 559.75,630.19 563.73,627.17 567.66,624.09 571.55,620.95 575.40,617.76 579.20,614.51 582.95,611.21 586.66,607.86 590.32,604.45 593.93,601.00 597.49,597.49 601.00,593.93 604.45,590.32 607.86,586.66 611.21,582.95 614.51,579.20 617.76,575.40 620.95,571.55 624.09,567.66 627.17,563.73 630.19,559.75 633.16,555.72 636.06,551.66 638.92,547.56 641.71,543.41 644.44,539.22 647.11,535.00 649.72,530.74 652.27,526.44 654.76,522.11 657.19,517.74 659.55,513.33 661.85,508.90 664.09,504.43 666.26,499.93 668.37,495.40 670.41,490.83 672.39,486.24 674.31,481.63 676.15,476.98 677.93,472.31 679.65,467.62 681.29,462.90 682.87,458.16">
        <lane id="o_n_o_e_0" index="0" allow="pedestrian" speed="13.89" length="415.06" width="2.00" shape="360.51,695.59 364.81,695.43 369.74,695.19 374.67,694.87 379.58,694.49 384.51,694.02 389.42,693.50 394.32,692.90 399.21,692.23 404.08,691.49 408.96,690.68 413.82,689.81 418.66,688.87 423.49,687.85 428.31,686.76 433.11,685.61 437.90,684.39 442.66,683.11 447.41,681.74 452.14,680.32 456.85,678.83 461.53,677.27 466.19,675.65 470.82,673.95 475.44,672.19 480.03,670.37 484.58,668.48 489.12,666.52 493.64,664.50 498.11,662.42 502.55,660.28 506.97,658.06 511.35,655.79 515.70,653.46 520.02,651.06 524.30,648.60 528.55,646.08 532.75,643.50 536.92,640.86 541.06,638.17 545.16,635.41 549.21,632.59 553.22,629.72 557.20,626.79 561.13,623.80 565.01,620.76 568.86,617.66 572.66,614.51 576.41,611.30 580.12,608.04 583.79,604.73 587.40,601.36 590.97,597.95 594.48,594.48 597.95,590.97 601.36,587.40 604.73,583.79 608.04,580.12 611.30,576.41 614.51,572.66 617.66,568.86 620.76,565.01 623.80,561.13 626.79,557.20 629.72,553.22 632.59,549.21 635.41,545.16 638.17,541.06 640.86,536.92 643.50,532.75 646.08,528.55 648.60,524.30 651.06,520.02 653.46,515.70 655.79,511.35 658.06,506.97 660.28,502.55 662.42,498.11 664.50,493.64 666.52,489.12 668.48,484.58 670.37,480.03 672.19,475.44 673.95,470.82 675.42,466.81"/>
        <lane id="o_n_o_e_1" index="1" disallow="pedestrian" speed="13.89" length="415.06" width="3.25" shape="360.53,698.21 364.92,698.06 369.89,697.81 374.85,697.49 379.81,697.10 384.77,696.63 389.71,696.11 394.65,695.50 399.58,694.83 404.49,694.09 409.40,693.27 414.30,692.39 419.19,691.44 424.05,690.41 428.90,689.32 433.74,688.16 438.57,686.93 443.36,685.63 448.15,684.26 452.91,682.83 457.66,681.32 462.38,679.75 467.07,678.12 471.74,676.41 476.39,674.64 481.02,672.80 485.61,670.89 490.18,668.92 494.73,666.89 499.23,664.79 503.71,662.63 508.16,660.40 512.57,658.11 516.96,655.76 521.31,653.35 525.62,650.87 529.90,648.33 534.14,645.73 538.34,643.07 542.51,640.35 546.64,637.58 550.72,634.73 554.77,631.84 558.78,628.89 562.74,625.88 566.65,622.82 570.52,619.69 574.35,616.52 578.14,613.28 581.87,610.00 585.56,606.66 589.20,603.27 592.80,599.83 596.34,596.34 599.83,592.80 603.27,589.20 606.66,585.56 610.00,581.87 613.28,578.14 616.52,574.35 619.69,570.52 622.82,566.65 625.88,562.74 628.89,558.78 631.84,554.77 634.73,550.72 637.58,546.64 640.35,542.51 643.07,538.34 645.73,534.14 648.33,529.90 650.87,525.62 653.35,521.31 655.76,516.96 658.11,512.57 660.40,508.16 662.63,503.71 664.79,499.23 666.89,494.73 668.92,490.18 670.89,485.61 672.80,481.02 674.64,476.39 676.41,471.74 677.91,467.65"/>
    </edge>
    <edge id="o_n_o_w" from="o_n" to="o_w" priority="4" type="ring" shape="350.00,700.00 345.00,699.96 340.01,699.86 335.01,699.68 330.02,699.43 325.03,699.11 320.05,698.72 315.07,698.25 310.10,697.72 305.14,697.11 300.19,696.44 295.25,695.69 290.32,694.87 285.40,693.99 280.49,693.03 275.60,692.00 270.73,690.90 265.87,689.74 261.02,688.50 256.20,687.20 251.39,685.82 246.61,684.38 241.84,682.87 237.10,681.29 232.38,679.65 227.69,677.93 223.02,676.15 218.37,674.31 213.76,672.39 209.17,670.41 204.60,668.37 200.07,666.26 195.57,664.09 191.10,661.85 186.67,659.55 182.26,657.19 177.89,654.76 173.56,652.27 169.26,649.72 165.00,647.11 160.78,644.44 156.59,641.71 152.44,638.92 148.34,636.06 144.28,633.16 140.25,630.19 136.27,627.17 132.34,624.09 128.45,620.95 124.60,617.76 120.80,614.51 117.05,611.21 113.34,607.86 109.68,604.45 106.07,601.00 102.51,597.49 99.00,593.93 95.55,590.32 92.14,586.66 88.79,582.95 85.49,579.20 82.24,575.40 79.05,571.55 75.91,567.66 72.83,563.73 69.81,559.75 66.84,555.72 63.94,551.66 61.08,547.56 58.29,543.41 55.56,539.22 52.89,535.00 50.28,530.74 47.73,526.44 45.24,522.11 42.81,517.74 40.45,513.33 38.15,508.90 35.91,504.43 33.74,499.93 31.63,495.40 29.59,490.83 27.61,486.24 25.69,481.63 23.85,476.98 22.07,472.31 20.35,467.62 18.71,462.90 17.13,458.16">
        <lane id="o_n_o_w_0" index="0" allow="pedestrian" speed="13.89" length="422.35" width="2.00" shape="339.42,704.09 334.83,703.93 329.78,703.67 324.73,703.35 319.68,702.95 314.65,702.48 309.62,701.94 304.60,701.32 299.59,700.65 294.58,699.89 289.60,699.06 284.62,698.17 279.64,697.19 274.69,696.15 269.77,695.04 264.85,693.87 259.94,692.61 255.06,691.29 250.19,689.90 245.36,688.44 240.53,686.91 235.73,685.31 230.95,683.65 226.20,681.91 221.48,680.11 216.77,678.25 212.10,676.30 207.46,674.30 202.84,672.24 198.25,670.10 193.69,667.90 189.17,665.64 184.69,663.31 180.22,660.92 175.80,658.46 171.42,655.94 167.07,653.36 162.75,650.72 158.48,648.02 154.24,645.25 150.04,642.43 145.89,639.53 141.78,636.60 137.70,633.59 133.67,630.54 129.69,627.42 125.76,624.24 121.86,621.01 118.01,617.72 114.22,614.38 110.47,610.99 106.76,607.54 103.11,604.05 99.50,600.50 95.95,596.89 92.46,593.24 89.01,589.53 85.62,585.78 82.28,581.99 78.99,578.14 75.76,574.24 72.58,570.31 69.46,566.33 66.41,562.30 63.40,558.22 60.47,554.11 57.57,549.96 54.75,545.76 51.98,541.52 49.28,537.25 46.64,532.93 44.06,528.58 41.54,524.20 39.08,519.78 36.69,515.31 34.36,510.83 32.10,506.31 29.90,501.75 27.76,497.16 25.70,492.54 23.70,487.90 21.75,483.23 19.89,478.52 18.09,473.80 16.51,469.50"/>
        <lane id="o_n_o_w_1" index="1" disallow="pedestrian" speed="13.89" length="422.35" width="3.25" shape="339.45,701.47 334.94,701.30 329.93,701.05 324.91,700.73 319.91,700.34 314.91,699.87 309.91,699.33 304.93,698.72 299.96,698.05 294.99,697.29 290.04,696.47 285.10,695.59 280.17,694.62 275.25,693.59 270.36,692.48 265.48,691.32 260.61,690.07 255.76,688.77 250.93,687.38 246.13,685.93 241.34,684.42 236.58,682.83 231.83,681.18 227.12,679.45 222.43,677.66 217.76,675.82 213.13,673.89 208.52,671.90 203.93,669.85 199.37,667.73 194.85,665.55 190.36,663.30 185.91,660.99 181.48,658.62 177.09,656.17 172.74,653.67 168.42,651.11 164.14,648.49 159.90,645.81 155.69,643.07 151.52,640.26 147.40,637.39 143.33,634.48 139.28,631.49 135.28,628.46 131.33,625.36 127.42,622.21 123.55,619.00 119.74,615.74 115.97,612.42 112.24,609.06 108.56,605.63 104.94,602.17 101.36,598.64 97.83,595.06 94.37,591.44 90.94,587.76 87.58,584.03 84.26,580.26 81.00,576.45 77.79,572.58 74.64,568.67 71.54,564.72 68.51,560.72 65.52,556.67 62.61,552.60 59.74,548.48 56.93,544.31 54.19,540.10 51.51,535.86 48.89,531.58 46.33,527.26 43.83,522.91 41.38,518.52 39.01,514.09 36.70,509.64 34.45,505.15 32.27,500.63 30.15,496.07 28.10,491.48 26.11,486.87 24.18,482.24 22.34,477.57 20.55,472.88 19.01,468.67"/>
    </edge>
    <edge id="o_se_m_se" from="o_se" to="m_se" priority="3" type="radial">
        <lane id="o_se_m_se_0" index="0" allow="pedestrian" speed="13.89" length="160.34" width="2.00" shape="557.43,77.18 463.23,206.93"/>
        <lane id="o_se_m_se_1" index="1" disallow="pedestrian" speed="13.89" length="160.34" width="3.25" shape="555.31,75.64 461.11,205.39"/>
        <lane id="o_se_m_se_2" index="2" disallow="pedestrian" speed="13.89" length="160.34" width="3.25" shape="552.68,73.73 458.48,203.48"/>
    </edge>
    <edge id="o_se_o_e" from="o_se" to="o_e" priority="4" type="ring" shape="555.72,66.84 559.75,69.81 563.73,72.83 567.66,75.91 571.55,79.05 575.40,82.24 579.20,85.49 582.95,88.79 586.66,92.14 590.32,95.55 593.93,99.00 597.49,102.51 601.00,106.07 604.45,109.68 607.86,113.34 611.21,117.05 614.51,120.80 617.76,124.60 620.95,128.45 624.09,132.34 627.17,136.27 630.19,140.25 633.16,144.28 636.06,148.34 638.92,152.44 641.71,156.59 644.44,160.78 647.11,165.00 649.72,169.26 652.27,173.56 654.76,177.89 657.19,182.26 659.55,186.67 661.85,191.10 664.09,195.57 666.26,200.07 668.37,204.60 670.41,209.17 672.39,213.76 674.31,218.37 676.15,223.02 677.93,227.69 679.65,232.38 681.29,237.10 682.87,241.84 684.38,246.61 685.82,251.39 687.20,256.20 688.50,261.02 689.74,265.87 690.90,270.73 692.00,275.60 693.03,280.49 693.99,285.40 694.87,290.32 695.69,295.25 696.44,300.19 697.11,305.14 697.72,310.10 698.25,315.07 698.72,320.05 699.11,325.03 699.43,330.02 699.68,335.01 699.86,340.01 699.96,345.00 700.00,350.00 699.96,355.00 699.86,359.99 699.68,364.99 699.43,369.98 699.11,374.97 698.72,379.95 698.25,384.93 697.72,389.90 697.11,394.86 696.44,399.81 695.69,404.75 694.87,409.68 693.99,414.60 693.03,419.51 692.00,424.40 690.90,429.27 689.74,434.13 688.50,438.98 687.20,443.80 685.82,448.61 684.38,453.39 682.87,458.16">
        <lane id="o_se_o_e_0" index="0" allow="pedestrian" speed="13.89" length="422.47" width="2.00" shape="566.64,69.71 570.31,72.58 574.24,75.76 578.14,78.99 581.99,82.28 585.78,85.62 589.53,89.01 593.24,92.46 596.89,95.95 600.50,99.50 604.05,103.11 607.54,106.76 610.99,110.47 614.38,114.22 617.72,118.01 621.01,121.86 624.24,125.76 627.42,129.69 630.54,133.67 633.59,137.70 636.60,141.78 639.53,145.89 642.43,150.04 645.25,154.24 648.02,158.48 650.72,162.75 653.36,167.07 655.94,171.42 658.46,175.80 660.92,180.22 663.31,184.69 665.64,189.17 667.90,193.69 670.10,198.25 672.24,202.84 674.30,207.46 676.30,212.10 678.25,216.77 680.11,221.48 681.91,226.20 683.65,230.95 685.31,235.73 686.91,240.53 688.44,245.36 689.90,250.19 691.29,255.06 692.61,259.94 693.87,264.85 695.04,269.77 696.15,274.69 697.19,279.64 698.17,284.62 699.06,289.60 699.89,294.58 700.65,299.59 701.32,304.60 701.94,309.62 702.48,314.65 702.95,319.68 703.35,324.73 703.67,329.78 703.93,334.83 704.11,339.89 704.21,344.94 704.25,350.00 704.21,355.06 704.11,360.11 703.93,365.17 703.67,370.22 703.35,375.27 702.95,380.32 702.48,385.35 701.94,390.38 701.32,395.40 700.65,400.41 699.89,405.42 699.06,410.40 698.17,415.38 697.19,420.36 696.15,425.31 695.04,430.23 693.87,435.15 692.61,440.06 691.29,444.94 690.02,449.40"/>
        <lane id="o_se_o_e_1" index="1" disallow="pedestrian" speed="13.89" length="422.47" width="3.25" shape="565.09,71.83 568.67,74.64 572.58,77.79 576.45,81.00 580.26,84.26 584.03,87.58 587.76,90.94 591.44,94.37 595.06,97.83 598.64,101.36 602.17,104.94 605.63,108.56 609.06,112.24 612.42,115.97 615.74,119.74 619.00,123.55 622.21,127.42 625.36,131.33 628.46,135.28 631.49,139.28 634.48,143.33 637.39,147.40 640.26,151.52 643.07,155.69 645.81,159.90 648.49,164.14 651.11,168.42 653.67,172.74 656.17,177.09 658.62,181.48 660.99,185.91 663.30,190.36 665.55,194.85 667.73,199.37 669.85,203.93 671.90,208.52 673.89,213.13 675.82,217.76 677.66,222.43 679.45,227.12 681.18,231.83 682.83,236.58 684.42,241.34 685.93,246.13 687.38,250.93 688.77,255.76 690.07,260.61 691.32,265.48 692.48,270.36 693.59,275.25 694.62,280.17 695.59,285.10 696.47,290.04 697.29,294.99 698.05,299.96 698.72,304.93 699.33,309.91 699.87,314.91 700.34,319.91 700.73,324.91 701.05,329.93 701.30,334.94 701.48,339.96 701.58,344.98 701.62,350.00 701.58,355.02 701.48,360.04 701.30,365.06 701.05,370.07 700.73,375.09 700.34,380.09 699.87,385.09 699.33,390.09 698.72,395.07 698.05,400.04 697.29,405.01 696.47,409.96 695.59,414.90 694.62,419.83 693.59,424.75 692.48,429.64 691.32,434.52 690.07,439.39 688.77,444.24 687.51,448.60"/>
    </edge>
    <edge id="o_se_o_sw" from="o_se" to="o_sw" priority="4" type="ring" shape="555.72,66.84 551.66,63.94 547.56,61.08 543.41,58.29 539.22,55.56 535.00,52.89 530.74,50.28 526.44,47.73 522.11,45.24 517.74,42.81 513.33,40.45 508.90,38.15 504.43,35.91 499.93,33.74 495.40,31.63 490.83,29.59 486.24,27.61 481.63,25.69 476.98,23.85 472.31,22.07 467.62,20.35 462.90,18.71 458.16,17.13 453.39,15.62 448.61,14.18 443.80,12.80 438.98,11.50 434.13,10.26 429.27,9.10 424.40,8.00 419.51,6.97 414.60,6.01 409.68,5.13 404.75,4.31 399.81,3.56 394.86,2.89 389.90,2.28 384.93,1.75 379.95,1.28 374.97,0.89 369.98,0.57 364.99,0.32 359.99,0.14 355.00,0.04 350.00,0.00 345.00,0.04 340.01,0.14 335.01,0.32 330.02,0.57 325.03,0.89 320.05,1.28 315.07,1.75 310.10,2.28 305.14,2.89 300.19,3.56 295.25,4.31 290.32,5.13 285.40,6.01 280.49,6.97 275.60,8.00 270.73,9.10 265.87,10.26 261.02,11.50 256.20,12.80 251.39,14.18 246.61,15.62 241.84,17.13 237.10,18.71 232.38,20.35 227.69,22.07 223.02,23.85 218.37,25.69 213.76,27.61 209.17,29.59 204.60,31.63 200.07,33.74 195.57,35.91 191.10,38.15 186.67,40.45 182.26,42.81 177.89,45.24 173.56,47.73 169.26,50.28 165.00,52.89 160.78,55.56 156.59,58.29 152.44,61.08 148.34,63.94 144.28,66.84">
        <lane id="o_se_o_sw_0" index="0" allow="pedestrian" speed="13.89" length="415.00" width="2.00" shape="544.60,64.21 541.06,61.83 536.92,59.14 532.75,56.50 528.55,53.92 524.30,51.40 520.02,48.94 515.70,46.54 511.35,44.21 506.97,41.94 502.55,39.72 498.11,37.58 493.64,35.50 489.12,33.48 484.58,31.52 480.03,29.63 475.44,27.81 470.82,26.05 466.19,24.35 461.53,22.73 456.85,21.17 452.14,19.68 447.41,18.26 442.66,16.89 437.90,15.61 433.11,14.39 428.31,13.24 423.49,12.15 418.66,11.13 413.82,10.19 408.96,9.32 404.08,8.51 399.21,7.77 394.32,7.10 389.42,6.50 384.51,5.98 379.58,5.51 374.67,5.13 369.74,4.81 364.81,4.57 359.87,4.39 354.94,4.29 350.00,4.25 345.06,4.29 340.13,4.39 335.19,4.57 330.26,4.81 325.33,5.13 320.42,5.51 315.49,5.98 310.58,6.50 305.68,7.10 300.79,7.77 295.92,8.51 291.04,9.32 286.18,10.19 281.34,11.13 276.51,12.15 271.69,13.24 266.89,14.39 262.10,15.61 257.34,16.89 252.59,18.26 247.86,19.68 243.15,21.17 238.47,22.73 233.81,24.35 229.18,26.05 224.56,27.81 219.97,29.63 215.42,31.52 210.88,33.48 206.36,35.50 201.89,37.58 197.45,39.72 193.03,41.94 188.65,44.21 184.30,46.54 179.98,48.94 175.70,51.40 171.45,53.92 167.25,56.50 163.08,59.14 158.94,61.83 155.40,64.21"/>
        <lane id="o_se_o_sw_1" index="1" disallow="pedestrian" speed="13.89" length="415.00" width="3.25" shape="546.12,62.07 542.51,59.65 538.34,56.93 534.14,54.27 529.90,51.67 525.62,49.13 521.31,46.65 516.96,44.24 512.57,41.89 508.16,39.60 503.71,37.37 499.23,35.21 494.73,33.11 490.18,31.08 485.61,29.11 481.02,27.20 476.39,25.36 471.74,23.59 467.07,21.88 462.38,20.25 457.66,18.68 452.91,17.17 448.15,15.74 443.36,14.37 438.57,13.07 433.74,11.84 428.90,10.68 424.05,9.59 419.19,8.56 414.30,7.61 409.40,6.73 404.49,5.91 399.58,5.17 394.65,4.50 389.71,3.89 384.77,3.37 379.81,2.90 374.85,2.51 369.89,2.19 364.92,1.94 359.94,1.76 354.98,1.66 350.00,1.62 345.02,1.66 340.06,1.76 335.08,1.94 330.11,2.19 325.15,2.51 320.19,2.90 315.23,3.37 310.29,3.89 305.35,4.50 300.42,5.17 295.51,5.91 290.60,6.73 285.70,7.61 280.81,8.56 275.95,9.59 271.10,10.68 266.26,11.84 261.43,13.07 256.64,14.37 251.85,15.74 247.09,17.17 242.34,18.68 237.62,20.25 232.93,21.88 228.26,23.59 223.61,25.36 218.98,27.20 214.39,29.11 209.82,31.08 205.27,33.11 200.77,35.21 196.29,37.37 191.84,39.60 187.43,41.89 183.04,44.24 178.69,46.65 174.38,49.13 170.10,51.67 165.86,54.27 161.66,56.93 157.49,59.65 153.88,62.07"/>
    </edge>
    <edge id="o_sw_m_sw" from="o_sw" to="m_sw" priority="3" type="radial">
        <lane id="o_sw_m_sw_0" index="0" allow="pedestrian" speed="13.89" length="160.34" width="2.00" shape="154.71,68.37 248.91,198.12"/>
        <lane id="o_sw_m_sw_1" index="1" disallow="pedestrian" speed="13.89" length="160.34" width="3.25" shape="152.58,69.91 246.78,199.66"/>
        <lane id="o_sw_m_sw_2" index="2" disallow="pedestrian" speed="13.89" length="160.34" width="3.25" shape="149.95,71.82 244.15,201.57"/>
    </edge>
    <edge id="o_sw_o_se" from="o_sw" to="o_se" priority="4" type="ring" shape="144.28,66.84 148.34,63.94 152.44,61.08 156.59,58.29 160.78,55.56 165.00,52.89 169.26,50.28 173.56,47.73 177.89,45.24 182.26,42.81 186.67,40.45 191.10,38.15 195.57,35.91 200.07,33.74 204.60,31.63 209.17,29.59 213.76,27.61 218.37,25.69 223.02,23.85 227.69,22.07 232.38,20.35 237.10,18.71 241.84,17.13 246.61,15.62 251.39,14.18 256.20,12.80 261.02,11.50 265.87,10.26 270.73,9.10 275.60,8.00 280.49,6.97 285.40,6.01 290.32,5.13 295.25,4.31 300.19,3.56 305.14,2.89 310.10,2.28 315.07,1.75 320.05,1.28 325.03,0.89 330.02,0.57 335.01,0.32 340.01,0.14 345.00,0.04 350.00,0.00 355.00,0.04 359.99,0.14 364.99,0.32 369.98,0.57 374.97,0.89 379.95,1.28 384.93,1.75 389.90,2.28 394.86,2.89 399.81,3.56 404.75,4.31 409.68,5.13 414.60,6.01 419.51,6.97 424.40,8.00 429.27,9.10 434.13,10.26 438.98,11.50 443.80,12.80 448.61,14.18 453.39,15.62 458.16,17.13 462.90,18.71 467.62,20.35 472.31,22.07 476.98,23.85 481.63,25.69 486.24,27.61 490.83,29.59 495.40,31.63 499.93,33.74 504.43,35.91 508.90,38.15 513.33,40.45 517.74,42.81 522.11,45.24 526.44,47.73 530.74,50.28 535.00,52.89 539.22,55.56 543.41,58.29 547.56,61.08 551.66,63.94 555.72,66.84">
        <lane id="o_sw_o_se_0" index="0" allow="pedestrian" speed="13.89" length="422.29" width="2.00" shape="150.46,57.29 154.24,54.75 158.48,51.98 162.75,49.28 167.07,46.64 171.42,44.06 175.80,41.54 180.22,39.08 184.69,36.69 189.17,34.36 193.69,32.10 198.25,29.90 202.84,27.76 207.46,25.70 212.10,23.70 216.77,21.75 221.48,19.89 226.20,18.09 230.95,16.35 235.73,14.69 240.53,13.09 245.36,11.56 250.19,10.10 255.06,8.71 259.94,7.39 264.85,6.13 269.77,4.96 274.69,3.85 279.64,2.81 284.62,1.83 289.60,0.94 294.58,0.11 299.59,-0.65 304.60,-1.32 309.62,-1.94 314.65,-2.48 319.68,-2.95 324.73,-3.35 329.78,-3.67 334.83,-3.93 339.89,-4.11 344.94,-4.21 350.00,-4.25 355.06,-4.21 360.11,-4.11 365.17,-3.93 370.22,-3.67 375.27,-3.35 380.32,-2.95 385.35,-2.48 390.38,-1.94 395.40,-1.32 400.41,-0.65 405.42,0.11 410.40,0.94 415.38,1.83 420.36,2.81 425.31,3.85 430.23,4.96 435.15,6.13 440.06,7.39 444.94,8.71 449.81,10.10 454.64,11.56 459.47,13.09 464.27,14.69 469.05,16.35 473.80,18.09 478.52,19.89 483.23,21.75 487.90,23.70 492.54,25.70 497.16,27.76 501.75,29.90 506.31,32.10 510.83,34.36 515.31,36.69 519.78,39.08 524.20,41.54 528.58,44.06 532.93,46.64 537.25,49.28 541.52,51.98 545.76,54.75 549.54,57.29"/>
        <lane id="o_sw_o_se_1" index="1" disallow="pedestrian" speed="13.89" length="422.29" width="3.25" shape="151.99,59.43 155.69,56.93 159.90,54.19 164.14,51.51 168.42,48.89 172.74,46.33 177.09,43.83 181.48,41.38 185.91,39.01 190.36,36.70 194.85,34.45 199.37,32.27 203.93,30.15 208.52,28.10 213.13,26.11 217.76,24.18 222.43,22.34 227.12,20.55 231.83,18.82 236.58,17.17 241.34,15.58 246.13,14.07 250.93,12.62 255.76,11.23 260.61,9.93 265.48,8.68 270.36,7.52 275.25,6.41 280.17,5.38 285.10,4.41 290.04,3.53 294.99,2.71 299.96,1.95 304.93,1.28 309.91,0.67 314.91,0.13 319.91,-0.34 324.91,-0.73 329.93,-1.05 334.94,-1.30 339.96,-1.48 344.98,-1.58 350.00,-1.62 355.02,-1.58 360.04,-1.48 365.06,-1.30 370.07,-1.05 375.09,-0.73 380.09,-0.34 385.09,0.13 390.09,0.67 395.07,1.28 400.04,1.95 405.01,2.71 409.96,3.53 414.90,4.41 419.83,5.38 424.75,6.41 429.64,7.52 434.52,8.68 439.39,9.93 444.24,11.23 449.07,12.62 453.87,14.07 458.66,15.58 463.42,17.17 468.17,18.82 472.88,20.55 477.57,22.34 482.24,24.18 486.87,26.11 491.48,28.10 496.07,30.15 500.63,32.27 505.15,34.45 509.64,36.70 514.09,39.01 518.52,41.38 522.91,43.83 527.26,46.33 531.58,48.89 535.86,51.51 540.10,54.19 544.31,56.93 548.01,59.43"/>
    </edge>
    <edge id="o_sw_o_w" from="o_sw" to="o_w" priority="4" type="ring" shape="144.28,66.84 140.25,69.81 136.27,72.83 132.34,75.91 128.45,79.05 124.60,82.24 120.80,85.49 117.05,88.79 113.34,92.14 109.68,95.55 106.07,99.00 102.51,102.51 99.00,106.07 95.55,109.68 92.14,113.34 88.79,117.05 85.49,120.80 82.24,124.60 79.05,128.45 75.91,132.34 72.83,136.27 69.81,140.25 66.84,144.28 63.94,148.34 61.08,152.44 58.29,156.59 55.56,160.78 52.89,165.00 50.28,169.26 47.73,173.56 45.24,177.89 42.81,182.26 40.45,186.67 38.15,191.10 35.91,195.57 33.74,200.07 31.63,204.60 29.59,209.17 27.61,213.76 25.69,218.37 23.85,223.02 22.07,227.69 20.35,232.38 18.71,237.10 17.13,241.84 15.62,246.61 14.18,251.39 12.80,256.20 11.50,261.02 10.26,265.87 9.10,270.73 8.00,275.60 6.97,280.49 6.01,285.40 5.13,290.32 4.31,295.25 3.56,300.19 2.89,305.14 2.28,310.10 1.75,315.07 1.28,320.05 0.89,325.03 0.57,330.02 0.32,335.01 0.14,340.01 0.04,345.00 0.00,350.00 0.04,355.00 0.14,359.99 0.32,364.99 0.57,369.98 0.89,374.97 1.28,379.95 1.75,384.93 2.28,389.90 2.89,394.86 3.56,399.81 4.31,404.75 5.13,409.68 6.01,414.60 6.97,419.51 8.00,424.40 9.10,429.27 10.26,434.13 11.50,438.98 12.80,443.80 14.18,448.61 15.62,453.39 17.13,458.16">
        <lane id="o_sw_o_w_0" index="0" allow="pedestrian" speed="13.89" length="415.17" width="2.00" shape="138.40,76.56 134.99,79.24 131.14,82.34 127.34,85.49 123.59,88.70 119.88,91.96 116.21,95.27 112.60,98.64 109.03,102.05 105.52,105.52 102.05,109.03 98.64,112.60 95.27,116.21 91.96,119.88 88.70,123.59 85.49,127.34 82.34,131.14 79.24,134.99 76.20,138.87 73.21,142.80 70.28,146.78 67.41,150.79 64.59,154.84 61.83,158.94 59.14,163.08 56.50,167.25 53.92,171.45 51.40,175.70 48.94,179.98 46.54,184.30 44.21,188.65 41.94,193.03 39.72,197.45 37.58,201.89 35.50,206.36 33.48,210.88 31.52,215.42 29.63,219.97 27.81,224.56 26.05,229.18 24.35,233.81 22.73,238.47 21.17,243.15 19.68,247.86 18.26,252.59 16.89,257.34 15.61,262.10 14.39,266.89 13.24,271.69 12.15,276.51 11.13,281.34 10.19,286.18 9.32,291.04 8.51,295.92 7.77,300.79 7.10,305.68 6.50,310.58 5.98,315.49 5.51,320.42 5.13,325.33 4.81,330.26 4.57,335.19 4.39,340.13 4.29,345.06 4.25,350.00 4.29,354.94 4.39,359.87 4.57,364.81 4.81,369.74 5.13,374.67 5.51,379.58 5.98,384.51 6.50,389.42 7.10,394.32 7.77,399.21 8.51,404.08 9.32,408.96 10.19,413.82 11.13,418.66 12.15,423.49 13.24,428.31 14.39,433.11 15.61,437.90 16.89,442.66 18.09,446.83"/>
        <lane id="o_sw_o_w_1" index="1" disallow="pedestrian" speed="13.89" length="415.17" width="3.25" shape="136.84,74.44 133.35,77.18 129.48,80.31 125.65,83.48 121.86,86.72 118.13,90.00 114.44,93.34 110.80,96.73 107.20,100.17 103.66,103.66 100.17,107.20 96.73,110.80 93.34,114.44 90.00,118.13 86.72,121.86 83.48,125.65 80.31,129.48 77.18,133.35 74.12,137.26 71.11,141.22 68.16,145.23 65.27,149.28 62.42,153.36 59.65,157.49 56.93,161.66 54.27,165.86 51.67,170.10 49.13,174.38 46.65,178.69 44.24,183.04 41.89,187.43 39.60,191.84 37.37,196.29 35.21,200.77 33.11,205.27 31.08,209.82 29.11,214.39 27.20,218.98 25.36,223.61 23.59,228.26 21.88,232.93 20.25,237.62 18.68,242.34 17.17,247.09 15.74,251.85 14.37,256.64 13.07,261.43 11.84,266.26 10.68,271.10 9.59,275.95 8.56,280.81 7.61,285.70 6.73,290.60 5.91,295.51 5.17,300.42 4.50,305.35 3.89,310.29 3.37,315.23 2.90,320.19 2.51,325.15 2.19,330.11 1.94,335.08 1.76,340.06 1.66,345.02 1.62,350.00 1.66,354.98 1.76,359.94 1.94,364.92 2.19,369.89 2.51,374.85 2.90,379.81 3.37,384.77 3.89,389.71 4.50,394.65 5.17,399.58 5.91,404.49 6.73,409.40 7.61,414.30 8.56,419.19 9.59,424.05 10.68,428.90 11.84,433.74 13.07,438.57 14.37,443.36 15.59,447.62"/>
    </edge>
    <edge id="o_w_m_w" from="o_w" to="m_w" priority="3" type="radial">
        <lane id="o_w_m_w_0" index="0" allow="pedestrian" speed="13.89" length="160.32" width="2.00" shape="21.82,448.78 174.28,399.18"/>
        <lane id="o_w_m_w_1" index="1" disallow="pedestrian" speed="13.89" length="160.32" width="3.25" shape="22.64,451.27 175.09,401.68"/>
        <lane id="o_w_m_w_2" index="2" disallow="pedestrian" speed="13.89" length="160.32" width="3.25" shape="23.64,454.36 176.09,404.77"/>
    </edge>
    <edge id="o_w_o_n" from="o_w" to="o_n" priority="4" type="ring" shape="17.13,458.16 18.71,462.90 20.35,467.62 22.07,472.31 23.85,476.98 25.69,481.63 27.61,486.24 29.59,490.83 31.63,495.40 33.74,499.93 35.91,504.43 38.15,508.90 40.45,513.33 42.81,517.74 45.24,522.11 47.73,526.44 50.28,530.74 52.89,535.00 55.56,539.22 58.29,543.41 61.08,547.56 63.94,551.66 66.84,555.72 69.81,559.75 72.83,563.73 75.91,567.66 79.05,571.55 82.24,575.40 85.49,579.20 88.79,582.95 92.14,586.66 95.55,590.32 99.00,593.93 102.51,597.49 106.07,601.00 109.68,604.45 113.34,607.86 117.05,611.21 120.80,614.51 124.60,617.76 128.45,620.95 132.34,624.09 136.27,627.17 140.25,630.19 144.28,633.16 148.34,636.06 152.44,638.92 156.59,641.71 160.78,644.44 165.00,647.11 169.26,649.72 173.56,652.27 177.89,654.76 182.26,657.19 186.67,659.55 191.10,661.85 195.57,664.09 200.07,666.26 204.60,668.37 209.17,670.41 213.76,672.39 218.37,674.31 223.02,676.15 227.69,677.93 232.38,679.65 237.10,681.29 241.84,682.87 246.61,684.38 251.39,685.82 256.20,687.20 261.02,688.50 265.87,689.74 270.73,690.90 275.60,692.00 280.49,693.03 285.40,693.99 290.32,694.87 295.25,695.69 300.19,696.44 305.14,697.11 310.10,697.72 315.07,698.25 320.05,698.72 325.03,699.11 330.02,699.43 335.01,699.68 340.01,699.86 345.00,699.96 350.00,700.00">
        <lane id="o_w_o_n_0" index="0" allow="pedestrian" speed="13.89" length="415.06" width="2.00" shape="24.58,466.81 26.05,470.82 27.81,475.44 29.63,480.03 31.52,484.58 33.48,489.12 35.50,493.64 37.58,498.11 39.72,502.55 41.94,506.97 44.21,511.35 46.54,515.70 48.94,520.02 51.40,524.30 53.92,528.55 56.50,532.75 59.14,536.92 61.83,541.06 64.59,545.16 67.41,549.21 70.28,553.22 73.21,557.20 76.20,561.13 79.24,565.01 82.34,568.86 85.49,572.66 88.70,576.41 91.96,580.12 95.27,583.79 98.64,587.40 102.05,590.97 105.52,594.48 109.03,597.95 112.60,601.36 116.21,604.73 119.88,608.04 123.59,611.30 127.34,614.51 131.14,617.66 134.99,620.76 138.87,623.80 142.80,626.79 146.78,629.72 150.79,632.59 154.84,635.41 158.94,638.17 163.08,640.86 167.25,643.50 171.45,646.08 175.70,648.60 179.98,651.06 184.30,653.46 188.65,655.79 193.03,658.06 197.45,660.28 201.89,662.42 206.36,664.50 210.88,666.52 215.42,668.48 219.97,670.37 224.56,672.19 229.18,673.95 233.81,675.65 238.47,677.27 243.15,678.83 247.86,680.32 252.59,681.74 257.34,683.11 262.10,684.39 266.89,685.61 271.69,686.76 276.51,687.85 281.34,688.87 286.18,689.81 291.04,690.68 295.92,691.49 300.79,692.23 305.68,692.90 310.58,693.50 315.49,694.02 320.42,694.49 325.33,694.87 330.26,695.19 335.19,695.43 339.49,695.59"/>
        <lane id="o_w_o_n_1" index="1" disallow="pedestrian" speed="13.89" length="415.06" width="3.25" shape="22.09,467.65 23.59,471.74 25.36,476.39 27.20,481.02 29.11,485.61 31.08,490.18 33.11,494.73 35.21,499.23 37.37,503.71 39.60,508.16 41.89,512.57 44.24,516.96 46.65,521.31 49.13,525.62 51.67,529.90 54.27,534.14 56.93,538.34 59.65,542.51 62.42,546.64 65.27,550.72 68.16,554.77 71.11,558.78 74.12,562.74 77.18,566.65 80.31,570.52 83.48,574.35 86.72,578.14 90.00,581.87 93.34,585.56 96.73,589.20 100.17,592.80 103.66,596.34 107.20,599.83 110.80,603.27 114.44,606.66 118.13,610.00 121.86,613.28 125.65,616.52 129.48,619.69 133.35,622.82 137.26,625.88 141.22,628.89 145.23,631.84 149.28,634.73 153.36,637.58 157.49,640.35 161.66,643.07 165.86,645.73 170.10,648.33 174.38,650.87 178.69,653.35 183.04,655.76 187.43,658.11 191.84,660.40 196.29,662.63 200.77,664.79 205.27,666.89 209.82,668.92 214.39,670.89 218.98,672.80 223.61,674.64 228.26,676.41 232.93,678.12 237.62,679.75 242.34,681.32 247.09,682.83 251.85,684.26 256.64,685.63 261.43,686.93 266.26,688.16 271.10,689.32 275.95,690.41 280.81,691.44 285.70,692.39 290.60,693.27 295.51,694.09 300.42,694.83 305.35,695.50 310.29,696.11 315.23,696.63 320.19,697.10 325.15,697.49 330.11,697.81 335.08,698.06 339.47,698.21"/>
    </edge>
    <edge id="o_w_o_sw" from="o_w" to="o_sw" priority="4" type="ring" shape="17.13,458.16 15.62,453.39 14.18,448.61 12.80,443.80 11.50,438.98 10.26,434.13 9.10,429.27 8.00,424.40 6.97,419.51 6.01,414.60 5.13,409.68 4.31,404.75 3.56,399.81 2.89,394.86 2.28,389.90 1.75,384.93 1.28,379.95 0.89,374.97 0.57,369.98 0.32,364.99 0.14,359.99 0.04,355.00 0.00,350.00 0.04,345.00 0.14,340.01 0.32,335.01 0.57,330.02 0.89,325.03 1.28,320.05 1.75,315.07 2.28,310.10 2.89,305.14 3.56,300.19 4.31,295.25 5.13,290.32 6.01,285.40 6.97,280.49 8.00,275.60 9.10,270.73 10.26,265.87 11.50,261.02 12.80,256.20 14.18,251.39 15.62,246.61 17.13,241.84 18.71,237.10 20.35,232.38 22.07,227.69 23.85,223.02 25.69,218.37 27.61,213.76 29.59,209.17 31.63,204.60 33.74,200.07 35.91,195.57 38.15,191.10 40.45,186.67 42.81,182.26 45.24,177.89 47.73,173.56 50.28,169.26 52.89,165.00 55.56,160.78 58.29,156.59 61.08,152.44 63.94,148.34 66.84,144.28 69.81,140.25 72.83,136.27 75.91,132.34 79.05,128.45 82.24,124.60 85.49,120.80 88.79,117.05 92.14,113.34 95.55,109.68 99.00,106.07 102.51,102.51 106.07,99.00 109.68,95.55 113.34,92.14 117.05,88.79 120.80,85.49 124.60,82.24 128.45,79.05 132.34,75.91 136.27,72.83 140.25,69.81 144.28,66.84">
        <lane id="o_w_o_sw_0" index="0" allow="pedestrian" speed="13.89" length="422.47" width="2.00" shape="9.98,449.39 8.71,444.94 7.39,440.06 6.13,435.15 4.96,430.23 3.85,425.31 2.81,420.36 1.83,415.38 0.94,410.40 0.11,405.42 -0.65,400.41 -1.32,395.40 -1.94,390.38 -2.48,385.35 -2.95,380.32 -3.35,375.27 -3.67,370.22 -3.93,365.17 -4.11,360.11 -4.21,355.06 -4.25,350.00 -4.21,344.94 -4.11,339.89 -3.93,334.83 -3.67,329.78 -3.35,324.73 -2.95,319.68 -2.48,314.65 -1.94,309.62 -1.32,304.60 -0.65,299.59 0.11,294.58 0.94,289.60 1.83,284.62 2.81,279.64 3.85,274.69 4.96,269.77 6.13,264.85 7.39,259.94 8.71,255.06 10.10,250.19 11.56,245.36 13.09,240.53 14.69,235.73 16.35,230.95 18.09,226.20 19.89,221.48 21.75,216.77 23.70,212.10 25.70,207.46 27.76,202.84 29.90,198.25 32.10,193.69 34.36,189.17 36.69,184.69 39.08,180.22 41.54,175.80 44.06,171.42 46.64,167.07 49.28,162.75 51.98,158.48 54.75,154.24 57.57,150.04 60.47,145.89 63.40,141.78 66.41,137.70 69.46,133.67 72.58,129.69 75.76,125.76 78.99,121.86 82.28,118.01 85.62,114.22 89.01,110.47 92.46,106.76 95.95,103.11 99.50,99.50 103.11,95.95 106.76,92.46 110.47,89.01 114.22,85.62 118.01,82.28 121.86,78.99 125.76,75.76 129.69,72.58 133.36,69.71"/>
        <lane id="o_w_o_sw_1" index="1" disallow="pedestrian" speed="13.89" length="422.47" width="3.25" shape="12.49,448.60 11.23,444.24 9.93,439.39 8.68,434.52 7.52,429.64 6.41,424.75 5.38,419.83 4.41,414.90 3.53,409.96 2.71,405.01 1.95,400.04 1.28,395.07 0.67,390.09 0.13,385.09 -0.34,380.09 -0.73,375.09 -1.05,370.07 -1.30,365.06 -1.48,360.04 -1.58,355.02 -1.62,350.00 -1.58,344.98 -1.48,339.96 -1.30,334.94 -1.05,329.93 -0.73,324.91 -0.34,319.91 0.13,314.91 0.67,309.91 1.28,304.93 1.95,299.96 2.71,294.99 3.53,290.04 4.41,285.10 5.38,280.17 6.41,275.25 7.52,270.36 8.68,265.48 9.93,260.61 11.23,255.76 12.62,250.93 14.07,246.13 15.58,241.34 17.17,236.58 18.82,231.83 20.55,227.12 22.34,222.43 24.18,217.76 26.11,213.13 28.10,208.52 30.15,203.93 32.27,199.37 34.45,194.85 36.70,190.36 39.01,185.91 41.38,181.48 43.83,177.09 46.33,172.74 48.89,168.42 51.51,164.14 54.19,159.90 56.93,155.69 59.74,151.52 62.61,147.40 65.52,143.33 68.51,139.28 71.54,135.28 74.64,131.33 77.79,127.42 81.00,123.55 84.26,119.74 87.58,115.97 90.94,112.24 94.37,108.56 97.83,104.94 101.36,101.36 104.94,97.83 108.56,94.37 112.24,90.94 115.97,87.58 119.74,84.26 123.55,81.00 127.42,77.79 131.33,74.64 134.91,71.83"/>
    </edge>
    <edge id="rb_e_m_e" from="rb_e" to="m_e" priority="3" type="spoke">
        <lane id="rb_e_m_e_0" index="0" allow="pedestrian" speed="11.11" length="137.34" width="2.00" shape="380.20,355.31 510.81,397.75"/>
        <lane id="rb_e_m_e_1" index="1" disallow="pedestrian" speed="11.11" length="137.34" width="3.25" shape="379.38,357.81 510.00,400.25"/>
    </edge>
    <edge id="rb_e_rb_n" from="rb_e" to="rb_n" priority="5" type="roundabout" spreadType="center" shape="374.72,358.08 374.02,359.95 373.17,361.80 372.17,363.58 371.04,365.28 369.77,366.89 368.39,368.39 366.89,369.77 365.28,371.04 363.58,372.17 361.80,373.17 359.95,374.02 358.04,374.73 356.07,375.28 354.07,375.68 352.04,375.92 350.04,376.00">
        <lane id="rb_e_rb_n_0" index="0" allow="pedestrian" speed="8.33" length="19.28" width="2.00" shape="373.62,365.01 372.66,366.45 371.29,368.19 369.80,369.80 368.19,371.29 366.45,372.66 364.63,373.88 362.71,374.95 360.72,375.87 358.66,376.64 357.00,377.10"/>
        <lane id="rb_e_rb_n_1" index="1" disallow="pedestrian" speed="8.33" length="19.28" width="4.00" shape="370.74,363.93 370.23,364.69 369.01,366.24 367.68,367.68 366.24,369.01 364.69,370.23 363.06,371.32 361.35,372.28 359.57,373.10 357.73,373.78 356.87,374.02"/>
    </edge>
    <edge id="rb_n_m_n" from="rb_n" to="m_n" priority="3" type="spoke">
        <lane id="rb_n_m_n_0" index="0" allow="pedestrian" speed="11.11" length="137.35" width="2.00" shape="354.25,380.34 354.25,517.70"/>
        <lane id="rb_n_m_n_1" index="1" disallow="pedestrian" speed="11.11" length="137.35" width="3.25" shape="351.62,380.34 351.62,517.70"/>
    </edge>
    <edge id="rb_n_rb_w" from="rb_n" to="rb_w" priority="5" type="roundabout" spreadType="center" shape="349.96,376.00 347.96,375.92 345.93,375.68 343.93,375.28 341.96,374.73 340.05,374.02 338.20,373.17 336.42,372.17 334.72,371.04 333.11,369.77 331.61,368.39 330.23,366.89 328.96,365.28 327.83,363.58 326.83,361.80 325.98,359.95 325.28,358.08">
        <lane id="rb_n_rb_w_0" index="0" allow="pedestrian" speed="8.33" length="19.28" width="2.00" shape="343.00,377.10 341.34,376.64 339.28,375.87 337.29,374.95 335.37,373.88 333.55,372.66 331.81,371.29 330.20,369.80 328.71,368.19 327.34,366.45 326.38,365.01"/>
        <lane id="rb_n_rb_w_1" index="1" disallow="pedestrian" speed="8.33" length="19.28" width="4.00" shape="343.13,374.02 342.27,373.78 340.43,373.10 338.65,372.28 336.94,371.32 335.31,370.23 333.76,369.01 332.32,367.68 330.99,366.24 329.77,364.69 329.26,363.93"/>
    </edge>
    <edge id="rb_se_m_se" from="rb_se" to="m_se" priority="3" type="spoke">
        <lane id="rb_se_m_se_0" index="0" allow="pedestrian" speed="11.11" length="137.32" width="2.00" shape="364.42,322.95 445.13,211.86"/>
        <lane id="rb_se_m_se_1" index="1" disallow="pedestrian" speed="11.11" length="137.32" width="3.25" shape="366.55,324.49 447.25,213.40"/>
    </edge>
    <edge id="rb_se_rb_e" from="rb_se" to="rb_e" priority="5" type="roundabout" spreadType="center" shape="365.31,328.98 366.89,330.23 368.39,331.61 369.77,333.11 371.04,334.72 372.17,336.42 373.17,338.20 374.02,340.05 374.73,341.96 375.28,343.93 375.68,345.93 375.92,347.96 376.00,350.00 375.92,352.04 375.68,354.07 375.28,356.07 374.74,358.00">
        <lane id="rb_se_rb_e_0" index="0" allow="pedestrian" speed="8.33" length="19.19" width="2.00" shape="371.61,332.22 372.66,333.55 373.88,335.37 374.95,337.29 375.87,339.28 376.64,341.34 377.23,343.46 377.66,345.62 377.91,347.80 378.00,350.00 377.93,351.68"/>
        <lane id="rb_se_rb_e_1" index="1" disallow="pedestrian" speed="8.33" length="19.19" width="4.00" shape="369.70,334.63 370.23,335.31 371.32,336.94 372.28,338.65 373.10,340.43 373.78,342.27 374.31,344.16 374.69,346.09 374.92,348.04 375.00,350.00 374.97,350.86"/>
    </edge>
    <edge id="rb_sw_m_sw" from="rb_sw" to="m_sw" priority="3" type="spoke">
        <lane id="rb_sw_m_sw_0" index="0" allow="pedestrian" speed="11.11" length="137.32" width="2.00" shape="328.70,327.95 247.99,216.85"/>
        <lane id="rb_sw_m_sw_1" index="1" disallow="pedestrian" speed="11.11" length="137.32" width="3.25" shape="330.82,326.40 250.12,215.31"/>
    </edge>
    <edge id="rb_sw_rb_se" from="rb_sw" to="rb_se" priority="5" type="roundabout" spreadType="center" shape="334.75,328.94 336.42,327.83 338.20,326.83 340.05,325.98 341.96,325.27 343.93,324.72 345.93,324.32 347.96,324.08 350.00,324.00 352.04,324.08 354.07,324.32 356.07,324.72 358.04,325.27 359.95,325.98 361.80,326.83 363.58,327.83 365.25,328.94">
        <lane id="rb_sw_rb_se_0" index="0" allow="pedestrian" speed="8.33" length="19.27" width="2.00" shape="339.73,323.96 341.34,323.36 343.46,322.77 345.62,322.34 347.80,322.09 350.00,322.00 352.20,322.09 354.38,322.34 356.54,322.77 358.66,323.36 360.27,323.96"/>
        <lane id="rb_sw_rb_se_1" index="1" disallow="pedestrian" speed="8.33" length="19.27" width="4.00" shape="341.43,326.53 342.27,326.22 344.16,325.69 346.09,325.31 348.04,325.08 350.00,325.00 351.96,325.08 353.91,325.31 355.84,325.69 357.73,326.22 358.57,326.53"/>
    </edge>
    <edge id="rb_w_m_w" from="rb_w" to="m_w" priority="3" type="spoke">
        <lane id="rb_w_m_w_0" index="0" allow="pedestrian" speed="11.11" length="137.34" width="2.00" shape="322.43,363.39 191.82,405.84"/>
        <lane id="rb_w_m_w_1" index="1" disallow="pedestrian" speed="11.11" length="137.34" width="3.25" shape="321.62,360.90 191.01,403.34"/>
    </edge>
    <edge id="rb_w_rb_sw" from="rb_w" to="rb_sw" priority="5" type="roundabout" spreadType="center" shape="325.26,358.00 324.72,356.07 324.32,354.07 324.08,352.04 324.00,350.00 324.08,347.96 324.32,345.93 324.72,343.93 325.27,341.96 325.98,340.05 326.83,338.20 327.83,336.42 328.96,334.72 330.23,333.11 331.61,331.61 333.11,330.23 334.69,328.98">
        <lane id="rb_w_rb_sw_0" index="0" allow="pedestrian" speed="8.33" length="19.19" width="2.00" shape="322.07,351.68 322.00,350.00 322.09,347.80 322.34,345.62 322.77,343.46 323.36,341.34 324.13,339.28 325.05,337.29 326.12,335.37 327.34,333.55 328.39,332.22"/>
        <lane id="rb_w_rb_sw_1" index="1" disallow="pedestrian" speed="8.33" length="19.19" width="4.00" shape="325.03,350.86 325.00,350.00 325.08,348.04 325.31,346.09 325.69,344.16 326.22,342.27 326.90,340.43 327.72,338.65 328.68,336.94 329.77,335.31 330.30,334.63"/>
    </edge>

    <tlLogic id="m_e" type="static" programID="0" offset="0">
        <phase duration="33" state="gGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yygrrryyygrrrrrrr"/>
        <phase duration="6"  state="rrGrrrrrrGrrrrrrr"/>
        <phase duration="3"  state="rryrrrrrryrrrrrrr"/>
        <phase duration="32" state="rrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="m_n" type="static" programID="0" offset="0">
        <phase duration="33" state="gGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yygrrryyygrrrrrrr"/>
        <phase duration="6"  state="rrGrrrrrrGrrrrrrr"/>
        <phase duration="3"  state="rryrrrrrryrrrrrrr"/>
        <phase duration="32" state="rrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="m_se" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrgGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryygrrryyygrrrr"/>
        <phase duration="6"  state="rrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrryrrrrrryrrrr"/>
        <phase duration="32" state="gGgrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="m_sw" type="static" programID="0" offset="0">
        <phase duration="33" state="gGGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyygrrryygrrrrrrr"/>
        <phase duration="6"  state="rrrGrrrrrGrrrrrrr"/>
        <phase duration="3"  state="rrryrrrrryrrrrrrr"/>
        <phase duration="32" state="rrrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="m_w" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrgGGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyygrrryygrrrr"/>
        <phase duration="6"  state="rrrrrrGrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrrryrrrr"/>
        <phase duration="32" state="gGgrrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrrrrr"/>
    </tlLogic>

    <junction id="m_e" type="traffic_light" x="521.20" y="405.60" incLanes="o_e_m_e_0 o_e_m_e_1 o_e_m_e_2 m_se_m_e_0 m_se_m_e_1 rb_e_m_e_0 rb_e_m_e_1 m_n_m_e_0 m_n_m_e_1 :m_e_w1_0 :m_e_w2_0 :m_e_w3_0 :m_e_w0_0" intLanes=":m_e_13_0 :m_e_1_0 :m_e_14_0 :m_e_15_0 :m_e_16_0 :m_e_17_0 :m_e_18_0 :m_e_7_0 :m_e_7_1 :m_e_19_0 :m_e_20_0 :m_e_21_0 :m_e_22_0 :m_e_c0_0 :m_e_c1_0 :m_e_c2_0 :m_e_c3_0" shape="520.77,414.40 526.03,398.23 524.78,397.30 524.17,396.43 523.56,395.31 522.97,393.92 522.39,392.27 512.40,395.52 512.54,396.51 512.39,396.79 512.11,396.94 511.68,396.94 511.12,396.80 507.87,406.79 508.75,407.26 508.90,407.55 508.85,407.86 508.60,408.21 508.16,408.58 514.33,417.08 517.07,415.32 518.21,414.76 519.21,414.42 520.07,414.30">
        <request index="0"  response="10010000000010000" foes="10010001000010000" cont="1"/>
        <request index="1"  response="01011110000110000" foes="01011111000110000" cont="0"/>
        <request index="2"  response="00111100111110000" foes="00111100111110000" cont="1"/>
        <request index="3"  response="00110000110000000" foes="00110000110000000" cont="1"/>
        <request index="4"  response="10100001110000111" foes="10101001110000111" cont="1"/>
        <request index="5"  response="01100111110000110" foes="01100111110000110" cont="1"/>
        <request index="6"  response="01100100000000000" foes="01100100000000100" cont="1"/>
        <request index="7"  response="01010100000111000" foes="01011100000111100" cont="0"/>
        <request index="8"  response="01011100000110000" foes="01011100000111100" cont="0"/>
        <request index="9"  response="11001100000110011" foes="11001100000110011" cont="1"/>
        <request index="10" response="11000000000000010" foes="11000000000100010" cont="1"/>
        <request index="11" response="10100001111000110" foes="10100001111100110" cont="1"/>
        <request index="12" response="10010001110010110" foes="10010001110010110" cont="1"/>
        <request index="13" response="00000000000000000" foes="00001000110001111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000100001111100" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000011111100010" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111000010001" cont="0"/>
    </junction>
    <junction id="m_n" type="traffic_light" x="350.00" y="530.00" incLanes="o_n_m_n_0 o_n_m_n_1 o_n_m_n_2 m_e_m_n_0 m_e_m_n_1 rb_n_m_n_0 rb_n_m_n_1 m_w_m_n_0 m_w_m_n_1 :m_n_w1_0 :m_n_w2_0 :m_n_w3_0 :m_n_w0_0" intLanes=":m_n_13_0 :m_n_1_0 :m_n_14_0 :m_n_15_0 :m_n_16_0 :m_n_17_0 :m_n_18_0 :m_n_7_0 :m_n_7_1 :m_n_19_0 :m_n_20_0 :m_n_21_0 :m_n_22_0 :m_n_c0_0 :m_n_c1_0 :m_n_c2_0 :m_n_c3_0" shape="341.50,532.31 358.50,532.31 359.00,530.84 359.64,529.99 360.52,529.07 361.65,528.08 363.04,527.01 356.87,518.52 355.97,518.95 355.65,518.90 355.43,518.68 355.29,518.27 355.25,517.70 344.75,517.70 344.57,518.68 344.35,518.90 344.03,518.95 343.63,518.82 343.13,518.52 336.96,527.01 339.48,529.07 340.36,529.99 341.00,530.84 341.37,531.61">
        <request index="0"  response="10010000000010000" foes="10010001000010000" cont="1"/>
        <request index="1"  response="01011110000110000" foes="01011111000110000" cont="0"/>
        <request index="2"  response="00111100111110000" foes="00111100111110000" cont="1"/>
        <request index="3"  response="00110000110000000" foes="00110000110000000" cont="1"/>
        <request index="4"  response="10100001110000111" foes="10101001110000111" cont="1"/>
        <request index="5"  response="01100111110000110" foes="01100111110000110" cont="1"/>
        <request index="6"  response="01100100000000000" foes="01100100000000100" cont="1"/>
        <request index="7"  response="01010100000111000" foes="01011100000111100" cont="0"/>
        <request index="8"  response="01011100000110000" foes="01011100000111100" cont="0"/>
        <request index="9"  response="11001100000110011" foes="11001100000110011" cont="1"/>
        <request index="10" response="11000000000000010" foes="11000000000100010" cont="1"/>
        <request index="11" response="10100001111000110" foes="10100001111100110" cont="1"/>
        <request index="12" response="10010001110010110" foes="10010001110010110" cont="1"/>
        <request index="13" response="00000000000000000" foes="00001000110001111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000100001111100" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000011111100010" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111000010001" cont="0"/>
    </junction>
    <junction id="m_se" type="traffic_light" x="455.80" y="204.40" incLanes="m_e_m_se_0 m_e_m_se_1 o_se_m_se_0 o_se_m_se_1 o_se_m_se_2 m_sw_m_se_0 m_sw_m_se_1 rb_se_m_se_0 rb_se_m_se_1 :m_se_w1_0 :m_se_w2_0 :m_se_w3_0 :m_se_w0_0" intLanes=":m_se_13_0 :m_se_14_0 :m_se_15_0 :m_se_16_0 :m_se_4_0 :m_se_17_0 :m_se_18_0 :m_se_19_0 :m_se_20_0 :m_se_21_0 :m_se_10_0 :m_se_10_1 :m_se_22_0 :m_se_c0_0 :m_se_c1_0 :m_se_c2_0 :m_se_c3_0" shape="454.61,217.72 464.60,214.48 463.76,211.33 463.59,210.07 463.58,209.01 463.73,208.16 464.04,207.52 450.28,197.53 449.01,198.43 448.00,198.75 446.74,198.97 445.24,199.11 443.50,199.15 443.50,209.65 444.48,209.83 444.70,210.05 444.75,210.37 444.62,210.77 444.32,211.27 452.82,217.44 453.54,216.75 453.85,216.70 454.14,216.85 454.39,217.19">
        <request index="0"  response="10010000000010000" foes="10010000100010000" cont="1"/>
        <request index="1"  response="01011111000110000" foes="01011111100110000" cont="1"/>
        <request index="2"  response="00111110010110000" foes="00111110010110000" cont="1"/>
        <request index="3"  response="00110000010000000" foes="00111000010000000" cont="1"/>
        <request index="4"  response="10100000110000111" foes="10101000110000111" cont="0"/>
        <request index="5"  response="01100111110000110" foes="01100111110000110" cont="1"/>
        <request index="6"  response="01100110000000000" foes="01100110000000000" cont="1"/>
        <request index="7"  response="01011110000111000" foes="01011110000111100" cont="1"/>
        <request index="8"  response="11001110000110011" foes="11001110000110011" cont="1"/>
        <request index="9"  response="11000000000000010" foes="11000000000100010" cont="1"/>
        <request index="10" response="10100000111000010" foes="10100000111100110" cont="0"/>
        <request index="11" response="10100000110000110" foes="10100000111100110" cont="0"/>
        <request index="12" response="10010000110011110" foes="10010000110011110" cont="1"/>
        <request index="13" response="00000000000000000" foes="00001000010001111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000110001111100" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000001111100010" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111100010001" cont="0"/>
    </junction>
    <junction id="m_sw" type="traffic_light" x="244.20" y="204.40" incLanes="rb_sw_m_sw_0 rb_sw_m_sw_1 m_se_m_sw_0 m_se_m_sw_1 o_sw_m_sw_0 o_sw_m_sw_1 o_sw_m_sw_2 m_w_m_sw_0 m_w_m_sw_1 :m_sw_w1_0 :m_sw_w2_0 :m_sw_w3_0 :m_sw_w0_0" intLanes=":m_sw_13_0 :m_sw_1_0 :m_sw_1_1 :m_sw_14_0 :m_sw_15_0 :m_sw_16_0 :m_sw_17_0 :m_sw_18_0 :m_sw_8_0 :m_sw_19_0 :m_sw_20_0 :m_sw_21_0 :m_sw_22_0 :m_sw_c0_0 :m_sw_c1_0 :m_sw_c2_0 :m_sw_c3_0" shape="247.18,217.44 255.68,211.27 255.25,210.37 255.30,210.05 255.52,209.83 255.92,209.69 256.50,209.65 256.50,199.15 253.26,198.97 252.00,198.75 250.99,198.43 250.23,198.03 249.72,197.53 235.96,207.52 236.42,209.01 236.41,210.07 236.24,211.33 235.90,212.80 235.40,214.48 245.39,217.72 245.86,216.85 246.15,216.70 246.46,216.75 246.81,217.00">
        <request index="0"  response="10010000000100000" foes="10010001000100000" cont="1"/>
        <request index="1"  response="01011110000100000" foes="01011111001100000" cont="0"/>
        <request index="2"  response="01011100001100000" foes="01011111001100000" cont="0"/>
        <request index="3"  response="00111100111100000" foes="00111100111100000" cont="1"/>
        <request index="4"  response="00110000100000000" foes="00111000100000000" cont="1"/>
        <request index="5"  response="10100001100001111" foes="10101001100001111" cont="1"/>
        <request index="6"  response="01100101100001110" foes="01100101100001110" cont="1"/>
        <request index="7"  response="01100100000000000" foes="01100100000001000" cont="1"/>
        <request index="8"  response="01011100001110000" foes="01011100001111000" cont="0"/>
        <request index="9"  response="11001100001100111" foes="11001100001100111" cont="1"/>
        <request index="10" response="11000000000000110" foes="11000000000000110" cont="1"/>
        <request index="11" response="10100001110001110" foes="10100001111001110" cont="1"/>
        <request index="12" response="10010001100111110" foes="10010001100111110" cont="1"/>
        <request index="13" response="00000000000000000" foes="00001000100011111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000100011111000" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000011111000110" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111000100001" cont="0"/>
    </junction>
    <junction id="m_w" type="traffic_light" x="178.80" y="405.60" incLanes="m_n_m_w_0 m_n_m_w_1 rb_w_m_w_0 rb_w_m_w_1 m_sw_m_w_0 m_sw_m_w_1 o_w_m_w_0 o_w_m_w_1 o_w_m_w_2 :m_w_w1_0 :m_w_w2_0 :m_w_w3_0 :m_w_w0_0" intLanes=":m_w_13_0 :m_w_14_0 :m_w_15_0 :m_w_16_0 :m_w_4_0 :m_w_4_1 :m_w_17_0 :m_w_18_0 :m_w_19_0 :m_w_20_0 :m_w_21_0 :m_w_11_0 :m_w_22_0 :m_w_c0_0 :m_w_c1_0 :m_w_c2_0 :m_w_c3_0" shape="185.67,417.08 191.84,408.58 191.15,407.86 191.10,407.55 191.25,407.26 191.59,407.01 192.13,406.79 188.88,396.80 187.89,396.94 187.61,396.79 187.46,396.51 187.46,396.08 187.60,395.52 177.61,392.27 176.44,395.31 175.83,396.43 175.22,397.30 174.60,397.90 173.97,398.23 179.23,414.40 180.79,414.42 181.79,414.76 182.93,415.32 184.23,416.09">
        <request index="0"  response="10010000000110000" foes="10010000000110000" cont="1"/>
        <request index="1"  response="01011110001110000" foes="01011111001110000" cont="1"/>
        <request index="2"  response="00111100111110000" foes="00111100111110000" cont="1"/>
        <request index="3"  response="00110000100000000" foes="00111000100000000" cont="1"/>
        <request index="4"  response="10100000100000111" foes="10101001100000111" cont="0"/>
        <request index="5"  response="10100001100000110" foes="10101001100000111" cont="0"/>
        <request index="6"  response="01100111100000110" foes="01100111100000110" cont="1"/>
        <request index="7"  response="01100100000000000" foes="01100100000000100" cont="1"/>
        <request index="8"  response="01011100001111000" foes="01011100001111100" cont="1"/>
        <request index="9"  response="11001100001110010" foes="11001100001110010" cont="1"/>
        <request index="10" response="11000000000000010" foes="11000000001000010" cont="1"/>
        <request index="11" response="10100001110000110" foes="10100001111000110" cont="0"/>
        <request index="12" response="10010001100111110" foes="10010001100111110" cont="1"/>
        <request index="13" response="00000000000000000" foes="00001000100001111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000100011111100" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000011111000010" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111000110001" cont="0"/>
    </junction>
    <junction id="o_e" type="priority" x="682.90" y="458.20" incLanes="o_se_o_e_0 o_se_o_e_1 m_e_o_e_0 m_e_o_e_1 m_e_o_e_2 o_n_o_e_0 o_n_o_e_1 :o_e_w1_0 :o_e_w2_0 :o_e_w0_0" intLanes=":o_e_0_0 :o_e_6_0 :o_e_2_0 :o_e_3_0 :o_e_7_0 :o_e_5_0 :o_e_c0_0 :o_e_c1_0 :o_e_c2_0" shape="690.97,449.70 680.96,446.53 680.44,447.53 680.06,447.81 679.61,447.96 679.09,447.96 678.49,447.83 673.23,463.99 674.22,464.55 674.50,464.93 674.64,465.39 674.63,465.91 674.47,466.50 684.43,469.82">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010100000" foes="011101000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000000" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="o_n" type="priority" x="350.00" y="700.00" incLanes="o_e_o_n_0 o_e_o_n_1 m_n_o_n_0 m_n_o_n_1 m_n_o_n_2 o_w_o_n_0 o_w_o_n_1 :o_n_w1_0 :o_n_w2_0 :o_n_w0_0" intLanes=":o_n_0_0 :o_n_6_0 :o_n_2_0 :o_n_3_0 :o_n_7_0 :o_n_5_0 :o_n_c0_0 :o_n_c1_0 :o_n_c2_0" shape="360.58,705.09 360.50,694.59 359.39,694.40 359.00,694.14 358.72,693.75 358.56,693.25 358.50,692.64 341.50,692.64 341.28,693.75 341.00,694.14 340.61,694.40 340.11,694.55 339.50,694.59 339.42,705.09">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010100000" foes="011101000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000000" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="o_se" type="priority" x="555.70" y="66.80" incLanes="o_e_o_se_0 o_e_o_se_1 o_sw_o_se_0 o_sw_o_se_1 m_se_o_se_0 m_se_o_se_1 m_se_o_se_2 :o_se_w1_0 :o_se_w2_0 :o_se_w0_0" intLanes=":o_se_6_0 :o_se_1_0 :o_se_2_0 :o_se_7_0 :o_se_4_0 :o_se_5_0 :o_se_c0_0 :o_se_c1_0 :o_se_c2_0" shape="561.00,77.36 567.24,68.91 550.12,56.48 544.02,65.02 544.81,65.83 544.96,66.27 544.96,66.74 544.80,67.25 544.49,67.78 558.24,77.77 559.08,76.99 559.53,76.85 560.00,76.86 560.49,77.03">
        <request index="0" response="100000000" foes="101000000" cont="1"/>
        <request index="1" response="000000000" foes="011111000" cont="0"/>
        <request index="2" response="000000000" foes="011100000" cont="0"/>
        <request index="3" response="100000010" foes="110100010" cont="1"/>
        <request index="4" response="010000010" foes="110000010" cont="0"/>
        <request index="5" response="001001110" foes="101001110" cont="0"/>
        <request index="6" response="000000111" foes="000100111" cont="0"/>
        <request index="7" response="000001110" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="o_sw" type="priority" x="144.30" y="66.80" incLanes="m_sw_o_sw_0 m_sw_o_sw_1 m_sw_o_sw_2 o_se_o_sw_0 o_se_o_sw_1 o_w_o_sw_0 o_w_o_sw_1 :o_sw_w1_0 :o_sw_w2_0 :o_sw_w0_0" intLanes=":o_sw_0_0 :o_sw_1_0 :o_sw_6_0 :o_sw_3_0 :o_sw_4_0 :o_sw_7_0 :o_sw_c0_0 :o_sw_c1_0 :o_sw_c2_0" shape="141.76,77.77 155.51,67.78 155.04,66.74 155.04,66.27 155.19,65.83 155.51,65.41 155.98,65.02 149.88,56.48 132.76,68.91 139.00,77.36 140.00,76.86 140.47,76.85 140.92,76.99 141.35,77.30">
        <request index="0" response="100001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011000000" cont="1"/>
        <request index="3" response="000000000" foes="110100011" cont="0"/>
        <request index="4" response="000000000" foes="110000010" cont="0"/>
        <request index="5" response="001001000" foes="101001010" cont="1"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000011100" foes="000011110" cont="0"/>
        <request index="8" response="000111000" foes="000111001" cont="0"/>
    </junction>
    <junction id="o_w" type="priority" x="17.10" y="458.20" incLanes="o_n_o_w_0 o_n_o_w_1 m_w_o_w_0 m_w_o_w_1 m_w_o_w_2 o_sw_o_w_0 o_sw_o_w_1 :o_w_w1_0 :o_w_w2_0 :o_w_w0_0" intLanes=":o_w_0_0 :o_w_6_0 :o_w_2_0 :o_w_3_0 :o_w_7_0 :o_w_5_0 :o_w_c0_0 :o_w_c1_0 :o_w_c2_0" shape="15.57,469.82 25.53,466.50 25.36,465.39 25.50,464.93 25.78,464.55 26.20,464.24 26.77,463.99 21.51,447.83 20.39,447.96 19.94,447.81 19.56,447.53 19.27,447.10 19.04,446.53 9.03,449.70">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010100000" foes="011101000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000000" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="rb_e" type="priority" x="373.80" y="357.70" incLanes="m_e_rb_e_0 m_e_rb_e_1 rb_se_rb_e_0 rb_se_rb_e_1 :rb_e_w1_0" intLanes=":rb_e_0_0 :rb_e_3_0 :rb_e_2_0 :rb_e_c0_0" shape="377.26,364.34 380.50,354.36 379.59,353.85 379.28,353.49 379.07,353.05 378.95,352.54 378.92,351.95 372.99,350.31 372.84,353.23 372.62,355.41 372.21,357.19 371.51,358.87 370.41,360.77 368.81,363.21 374.59,365.37 375.35,364.57 375.78,364.34 376.24,364.22 376.73,364.23">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="rb_n" type="priority" x="350.00" y="375.00" incLanes="m_n_rb_n_0 m_n_rb_n_1 rb_e_rb_n_0 rb_e_rb_n_1 :rb_n_w1_0" intLanes=":rb_n_0_0 :rb_n_3_0 :rb_n_2_0 :rb_n_c0_0" shape="344.75,380.34 355.25,380.34 355.45,379.34 355.70,378.93 356.05,378.60 356.50,378.33 357.05,378.12 356.77,371.97 353.96,372.73 351.81,373.19 350.00,373.34 348.19,373.19 346.04,372.73 343.23,371.97 342.95,378.12 343.95,378.60 344.30,378.93 344.55,379.34 344.70,379.81">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="rb_se" type="priority" x="364.70" y="329.80" incLanes="m_se_rb_se_0 m_se_rb_se_1 rb_sw_rb_se_0 rb_sw_rb_se_1 :rb_se_w1_0" intLanes=":rb_se_0_0 :rb_se_3_0 :rb_se_2_0 :rb_se_c0_0" shape="368.42,336.24 372.25,331.41 371.72,330.44 371.64,329.95 371.67,329.48 371.83,329.00 372.11,328.53 363.61,322.36 362.86,323.06 362.41,323.24 361.93,323.31 361.41,323.27 360.84,323.10 357.43,328.24 360.17,329.28 362.18,330.18 363.74,331.12 365.12,332.32 366.59,333.96">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="rb_sw" type="priority" x="335.30" y="329.80" incLanes="m_sw_rb_sw_0 m_sw_rb_sw_1 rb_w_rb_sw_0 rb_w_rb_sw_1 :rb_sw_w1_0" intLanes=":rb_sw_0_0 :rb_sw_3_0 :rb_sw_2_0 :rb_sw_c0_0" shape="342.57,328.24 339.16,323.10 338.07,323.31 337.59,323.24 337.14,323.06 336.74,322.77 336.39,322.36 327.89,328.53 328.33,329.48 328.36,329.95 328.28,330.44 328.07,330.92 327.75,331.41 331.58,336.24 333.41,333.96 334.88,332.32 336.26,331.12 337.82,330.18 339.83,329.28">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="rb_w" type="priority" x="326.20" y="357.70" incLanes="rb_n_rb_w_0 rb_n_rb_w_1 m_w_rb_w_0 m_w_rb_w_1 :rb_w_w0_0" intLanes=":rb_w_3_0 :rb_w_1_0 :rb_w_2_0 :rb_w_c0_0" shape="325.41,365.37 331.19,363.21 329.59,360.77 328.49,358.87 327.79,357.19 327.38,355.41 327.16,353.23 327.01,350.31 321.08,351.95 320.93,353.05 320.72,353.49 320.41,353.85 320.00,354.14 319.50,354.36 322.74,364.34 323.76,364.22 324.22,364.34 324.65,364.57 325.05,364.91">
        <request index="0" response="1000" foes="1000" cont="1"/>
        <request index="1" response="0000" foes="0100" cont="0"/>
        <request index="2" response="1010" foes="1010" cont="0"/>
        <request index="3" response="0000" foes="0101" cont="0"/>
    </junction>

    <junction id=":m_e_13_0" type="internal" x="515.63" y="412.05" incLanes=":m_e_0_0" intLanes=":m_e_4_0 :m_e_9_0 :m_e_c0_0 :m_e_c3_0"/>
    <junction id=":m_e_14_0" type="internal" x="521.28" y="406.57" incLanes=":m_e_2_0 rb_e_m_e_1" intLanes=":m_e_4_0 :m_e_5_0 :m_e_6_0 :m_e_7_0 :m_e_7_1 :m_e_11_0 :m_e_12_0 :m_e_c0_0 :m_e_c1_0"/>
    <junction id=":m_e_15_0" type="internal" x="521.59" y="399.01" incLanes=":m_e_3_0" intLanes=":m_e_7_0 :m_e_7_1 :m_e_12_0 :m_e_c0_0 :m_e_c1_0"/>
    <junction id=":m_e_16_0" type="internal" x="515.13" y="411.37" incLanes=":m_e_4_0" intLanes=":m_e_0_0 :m_e_1_0 :m_e_2_0 :m_e_7_0 :m_e_7_1 :m_e_9_0 :m_e_12_0 :m_e_c1_0 :m_e_c3_0"/>
    <junction id=":m_e_17_0" type="internal" x="519.10" y="402.51" incLanes=":m_e_5_0 m_n_m_e_1" intLanes=":m_e_1_0 :m_e_2_0 :m_e_7_0 :m_e_7_1 :m_e_9_0 :m_e_10_0 :m_e_11_0 :m_e_c1_0 :m_e_c2_0"/>
    <junction id=":m_e_18_0" type="internal" x="516.40" y="398.43" incLanes=":m_e_6_0" intLanes=":m_e_2_0 :m_e_11_0 :m_e_c1_0 :m_e_c2_0"/>
    <junction id=":m_e_19_0" type="internal" x="517.36" y="405.32" incLanes=":m_e_9_0 o_e_m_e_1" intLanes=":m_e_0_0 :m_e_1_0 :m_e_4_0 :m_e_5_0 :m_e_11_0 :m_e_12_0 :m_e_c2_0 :m_e_c3_0"/>
    <junction id=":m_e_20_0" type="internal" x="512.58" y="405.26" incLanes=":m_e_10_0" intLanes=":m_e_1_0 :m_e_5_0 :m_e_c2_0 :m_e_c3_0"/>
    <junction id=":m_e_21_0" type="internal" x="516.59" y="398.36" incLanes=":m_e_11_0" intLanes=":m_e_1_0 :m_e_2_0 :m_e_5_0 :m_e_6_0 :m_e_7_0 :m_e_7_1 :m_e_9_0 :m_e_c1_0 :m_e_c3_0"/>
    <junction id=":m_e_22_0" type="internal" x="514.04" y="408.95" incLanes=":m_e_12_0 m_se_m_e_1" intLanes=":m_e_1_0 :m_e_2_0 :m_e_3_0 :m_e_4_0 :m_e_7_0 :m_e_7_1 :m_e_9_0 :m_e_c0_0 :m_e_c3_0"/>
    <junction id=":m_n_13_0" type="internal" x="342.14" y="526.69" incLanes=":m_n_0_0" intLanes=":m_n_4_0 :m_n_9_0 :m_n_c0_0 :m_n_c3_0"/>
    <junction id=":m_n_14_0" type="internal" x="349.11" y="530.37" incLanes=":m_n_2_0 rb_n_m_n_1" intLanes=":m_n_4_0 :m_n_5_0 :m_n_6_0 :m_n_7_0 :m_n_7_1 :m_n_11_0 :m_n_12_0 :m_n_c0_0 :m_n_c1_0"/>
    <junction id=":m_n_15_0" type="internal" x="356.38" y="528.33" incLanes=":m_n_3_0" intLanes=":m_n_7_0 :m_n_7_1 :m_n_12_0 :m_n_c0_0 :m_n_c1_0"/>
    <junction id=":m_n_16_0" type="internal" x="342.63" y="526.01" incLanes=":m_n_4_0" intLanes=":m_n_0_0 :m_n_1_0 :m_n_2_0 :m_n_7_0 :m_n_7_1 :m_n_9_0 :m_n_12_0 :m_n_c1_0 :m_n_c3_0"/>
    <junction id=":m_n_17_0" type="internal" x="352.28" y="527.05" incLanes=":m_n_5_0 m_w_m_n_1" intLanes=":m_n_1_0 :m_n_2_0 :m_n_7_0 :m_n_7_1 :m_n_9_0 :m_n_10_0 :m_n_11_0 :m_n_c1_0 :m_n_c2_0"/>
    <junction id=":m_n_18_0" type="internal" x="355.34" y="523.22" incLanes=":m_n_6_0" intLanes=":m_n_2_0 :m_n_11_0 :m_n_c1_0 :m_n_c2_0"/>
    <junction id=":m_n_19_0" type="internal" x="349.08" y="526.26" incLanes=":m_n_9_0 o_n_m_n_1" intLanes=":m_n_0_0 :m_n_1_0 :m_n_4_0 :m_n_5_0 :m_n_11_0 :m_n_12_0 :m_n_c2_0 :m_n_c3_0"/>
    <junction id=":m_n_20_0" type="internal" x="347.65" y="521.70" incLanes=":m_n_10_0" intLanes=":m_n_1_0 :m_n_5_0 :m_n_c2_0 :m_n_c3_0"/>
    <junction id=":m_n_21_0" type="internal" x="355.46" y="523.38" incLanes=":m_n_11_0" intLanes=":m_n_1_0 :m_n_2_0 :m_n_5_0 :m_n_6_0 :m_n_7_0 :m_n_7_1 :m_n_9_0 :m_n_c1_0 :m_n_c3_0"/>
    <junction id=":m_n_22_0" type="internal" x="344.61" y="524.22" incLanes=":m_n_12_0 m_e_m_n_1" intLanes=":m_n_1_0 :m_n_2_0 :m_n_3_0 :m_n_4_0 :m_n_7_0 :m_n_7_1 :m_n_9_0 :m_n_c0_0 :m_n_c3_0"/>
    <junction id=":m_se_13_0" type="internal" x="452.82" y="212.50" incLanes=":m_se_0_0" intLanes=":m_se_4_0 :m_se_8_0 :m_se_c0_0 :m_se_c3_0"/>
    <junction id=":m_se_14_0" type="internal" x="447.50" y="206.55" incLanes=":m_se_1_0" intLanes=":m_se_4_0 :m_se_5_0 :m_se_8_0 :m_se_9_0 :m_se_10_0 :m_se_10_1 :m_se_12_0 :m_se_c0_0 :m_se_c2_0"/>
    <junction id=":m_se_15_0" type="internal" x="456.77" y="212.24" incLanes=":m_se_2_0 m_sw_m_se_1" intLanes=":m_se_4_0 :m_se_5_0 :m_se_6_0 :m_se_7_0 :m_se_10_0 :m_se_10_1 :m_se_12_0 :m_se_c0_0 :m_se_c1_0"/>
    <junction id=":m_se_16_0" type="internal" x="460.22" y="211.69" incLanes=":m_se_3_0" intLanes=":m_se_7_0 :m_se_12_0 :m_se_c0_0 :m_se_c1_0"/>
    <junction id=":m_se_17_0" type="internal" x="456.74" y="204.62" incLanes=":m_se_5_0 rb_se_m_se_1" intLanes=":m_se_1_0 :m_se_2_0 :m_se_7_0 :m_se_8_0 :m_se_9_0 :m_se_10_0 :m_se_10_1 :m_se_c1_0 :m_se_c2_0"/>
    <junction id=":m_se_18_0" type="internal" x="449.66" y="202.00" incLanes=":m_se_6_0" intLanes=":m_se_2_0 :m_se_10_0 :m_se_10_1 :m_se_c1_0 :m_se_c2_0"/>
    <junction id=":m_se_19_0" type="internal" x="459.42" y="211.95" incLanes=":m_se_7_0" intLanes=":m_se_2_0 :m_se_3_0 :m_se_4_0 :m_se_5_0 :m_se_10_0 :m_se_10_1 :m_se_12_0 :m_se_c0_0 :m_se_c2_0"/>
    <junction id=":m_se_20_0" type="internal" x="452.22" y="205.44" incLanes=":m_se_8_0 m_e_m_se_1" intLanes=":m_se_0_0 :m_se_1_0 :m_se_4_0 :m_se_5_0 :m_se_10_0 :m_se_10_1 :m_se_12_0 :m_se_c2_0 :m_se_c3_0"/>
    <junction id=":m_se_21_0" type="internal" x="447.50" y="206.75" incLanes=":m_se_9_0" intLanes=":m_se_1_0 :m_se_5_0 :m_se_c2_0 :m_se_c3_0"/>
    <junction id=":m_se_22_0" type="internal" x="454.35" y="207.97" incLanes=":m_se_12_0 o_se_m_se_1" intLanes=":m_se_1_0 :m_se_2_0 :m_se_3_0 :m_se_4_0 :m_se_7_0 :m_se_8_0 :m_se_c0_0 :m_se_c3_0"/>
    <junction id=":m_sw_13_0" type="internal" x="243.86" y="213.02" incLanes=":m_sw_0_0" intLanes=":m_sw_5_0 :m_sw_9_0 :m_sw_c0_0 :m_sw_c3_0"/>
    <junction id=":m_sw_14_0" type="internal" x="247.15" y="206.89" incLanes=":m_sw_3_0 o_sw_m_sw_1" intLanes=":m_sw_5_0 :m_sw_6_0 :m_sw_7_0 :m_sw_8_0 :m_sw_11_0 :m_sw_12_0 :m_sw_c0_0 :m_sw_c1_0"/>
    <junction id=":m_sw_15_0" type="internal" x="250.98" y="209.74" incLanes=":m_sw_4_0" intLanes=":m_sw_8_0 :m_sw_12_0 :m_sw_c0_0 :m_sw_c1_0"/>
    <junction id=":m_sw_16_0" type="internal" x="243.67" y="212.96" incLanes=":m_sw_5_0" intLanes=":m_sw_0_0 :m_sw_1_0 :m_sw_1_1 :m_sw_3_0 :m_sw_8_0 :m_sw_9_0 :m_sw_12_0 :m_sw_c1_0 :m_sw_c3_0"/>
    <junction id=":m_sw_17_0" type="internal" x="251.96" y="205.90" incLanes=":m_sw_6_0 m_w_m_sw_1" intLanes=":m_sw_1_0 :m_sw_1_1 :m_sw_3_0 :m_sw_8_0 :m_sw_9_0 :m_sw_10_0 :m_sw_11_0 :m_sw_c1_0 :m_sw_c2_0"/>
    <junction id=":m_sw_18_0" type="internal" x="252.50" y="202.45" incLanes=":m_sw_7_0" intLanes=":m_sw_3_0 :m_sw_11_0 :m_sw_c1_0 :m_sw_c2_0"/>
    <junction id=":m_sw_19_0" type="internal" x="244.70" y="203.57" incLanes=":m_sw_9_0 rb_sw_m_sw_1" intLanes=":m_sw_0_0 :m_sw_1_0 :m_sw_1_1 :m_sw_5_0 :m_sw_6_0 :m_sw_11_0 :m_sw_12_0 :m_sw_c2_0 :m_sw_c3_0"/>
    <junction id=":m_sw_20_0" type="internal" x="240.01" y="209.50" incLanes=":m_sw_10_0" intLanes=":m_sw_1_0 :m_sw_1_1 :m_sw_6_0 :m_sw_c2_0 :m_sw_c3_0"/>
    <junction id=":m_sw_21_0" type="internal" x="252.50" y="203.30" incLanes=":m_sw_11_0" intLanes=":m_sw_1_0 :m_sw_1_1 :m_sw_3_0 :m_sw_6_0 :m_sw_7_0 :m_sw_8_0 :m_sw_9_0 :m_sw_c1_0 :m_sw_c3_0"/>
    <junction id=":m_sw_22_0" type="internal" x="244.08" y="208.13" incLanes=":m_sw_12_0 m_se_m_sw_1" intLanes=":m_sw_1_0 :m_sw_1_1 :m_sw_3_0 :m_sw_4_0 :m_sw_5_0 :m_sw_8_0 :m_sw_9_0 :m_sw_c0_0 :m_sw_c3_0"/>
    <junction id=":m_w_13_0" type="internal" x="182.36" y="411.16" incLanes=":m_w_0_0" intLanes=":m_w_4_0 :m_w_4_1 :m_w_9_0 :m_w_c0_0 :m_w_c3_0"/>
    <junction id=":m_w_14_0" type="internal" x="180.32" y="397.36" incLanes=":m_w_1_0" intLanes=":m_w_4_0 :m_w_4_1 :m_w_6_0 :m_w_9_0 :m_w_10_0 :m_w_11_0 :m_w_12_0 :m_w_c0_0 :m_w_c2_0"/>
    <junction id=":m_w_15_0" type="internal" x="182.31" y="406.86" incLanes=":m_w_2_0 m_sw_m_w_1" intLanes=":m_w_4_0 :m_w_4_1 :m_w_6_0 :m_w_7_0 :m_w_8_0 :m_w_11_0 :m_w_12_0 :m_w_c0_0 :m_w_c1_0"/>
    <junction id=":m_w_16_0" type="internal" x="186.90" y="408.58" incLanes=":m_w_3_0" intLanes=":m_w_8_0 :m_w_12_0 :m_w_c0_0 :m_w_c1_0"/>
    <junction id=":m_w_17_0" type="internal" x="182.08" y="403.57" incLanes=":m_w_6_0 o_w_m_w_1" intLanes=":m_w_1_0 :m_w_2_0 :m_w_8_0 :m_w_9_0 :m_w_10_0 :m_w_11_0 :m_w_c1_0 :m_w_c2_0"/>
    <junction id=":m_w_18_0" type="internal" x="185.97" y="400.80" incLanes=":m_w_7_0" intLanes=":m_w_2_0 :m_w_11_0 :m_w_c1_0 :m_w_c2_0"/>
    <junction id=":m_w_19_0" type="internal" x="186.78" y="408.74" incLanes=":m_w_8_0" intLanes=":m_w_2_0 :m_w_3_0 :m_w_4_0 :m_w_4_1 :m_w_6_0 :m_w_11_0 :m_w_12_0 :m_w_c0_0 :m_w_c2_0"/>
    <junction id=":m_w_20_0" type="internal" x="182.63" y="398.69" incLanes=":m_w_9_0 m_n_m_w_1" intLanes=":m_w_0_0 :m_w_1_0 :m_w_4_0 :m_w_4_1 :m_w_6_0 :m_w_11_0 :m_w_12_0 :m_w_c2_0 :m_w_c3_0"/>
    <junction id=":m_w_21_0" type="internal" x="179.52" y="397.10" incLanes=":m_w_10_0" intLanes=":m_w_1_0 :m_w_6_0 :m_w_c2_0 :m_w_c3_0"/>
    <junction id=":m_w_22_0" type="internal" x="178.17" y="404.87" incLanes=":m_w_12_0 rb_w_m_w_1" intLanes=":m_w_1_0 :m_w_2_0 :m_w_3_0 :m_w_4_0 :m_w_4_1 :m_w_8_0 :m_w_9_0 :m_w_c0_0 :m_w_c3_0"/>
    <junction id=":o_e_6_0" type="internal" x="685.01" y="454.11" incLanes=":o_e_1_0 o_n_o_e_1" intLanes=":o_e_3_0 :o_e_5_0 :o_e_c0_0 :o_e_c1_0"/>
    <junction id=":o_e_7_0" type="internal" x="677.77" y="462.96" incLanes=":o_e_4_0" intLanes=":o_e_c1_0 :o_e_c2_0"/>
    <junction id=":o_n_6_0" type="internal" x="354.53" y="700.78" incLanes=":o_n_1_0 o_w_o_n_1" intLanes=":o_n_3_0 :o_n_5_0 :o_n_c0_0 :o_n_c1_0"/>
    <junction id=":o_n_7_0" type="internal" x="343.88" y="696.64" incLanes=":o_n_4_0" intLanes=":o_n_c1_0 :o_n_c2_0"/>
    <junction id=":o_se_6_0" type="internal" x="558.66" y="73.13" incLanes=":o_se_0_0" intLanes=":o_se_c0_0 :o_se_c2_0"/>
    <junction id=":o_se_7_0" type="internal" x="552.49" y="63.52" incLanes=":o_se_3_0 o_e_o_se_1" intLanes=":o_se_1_0 :o_se_5_0 :o_se_c1_0 :o_se_c2_0"/>
    <junction id=":o_sw_6_0" type="internal" x="151.24" y="65.94" incLanes=":o_sw_2_0" intLanes=":o_sw_c0_0 :o_sw_c1_0"/>
    <junction id=":o_sw_7_0" type="internal" x="140.20" y="68.83" incLanes=":o_sw_5_0 o_se_o_sw_1" intLanes=":o_sw_1_0 :o_sw_3_0 :o_sw_c0_0 :o_sw_c2_0"/>
    <junction id=":o_w_6_0" type="internal" x="17.79" y="462.72" incLanes=":o_w_1_0 o_sw_o_w_1" intLanes=":o_w_3_0 :o_w_5_0 :o_w_c0_0 :o_w_c1_0"/>
    <junction id=":o_w_7_0" type="internal" x="18.45" y="451.33" incLanes=":o_w_4_0" intLanes=":o_w_c1_0 :o_w_c2_0"/>
    <junction id=":rb_e_3_0" type="internal" x="375.96" y="355.31" incLanes=":rb_e_1_0" intLanes=":rb_e_c0_0"/>
    <junction id=":rb_n_3_0" type="internal" x="352.94" y="376.34" incLanes=":rb_n_1_0" intLanes=":rb_n_c0_0"/>
    <junction id=":rb_se_3_0" type="internal" x="363.12" y="326.97" incLanes=":rb_se_1_0" intLanes=":rb_se_c0_0"/>
    <junction id=":rb_sw_3_0" type="internal" x="332.12" y="330.43" incLanes=":rb_sw_1_0" intLanes=":rb_sw_c0_0"/>
    <junction id=":rb_w_3_0" type="internal" x="325.84" y="360.91" incLanes=":rb_w_0_0" intLanes=":rb_w_c0_0"/>

    <connection from="m_e_m_n" to="m_n_o_n" fromLane="1" toLane="1" via=":m_n_3_0" tl="m_n" linkIndex="3" dir="r" state="o"/>
    <connection from="m_e_m_n" to="m_n_m_w" fromLane="1" toLane="1" via=":m_n_4_0" tl="m_n" linkIndex="4" dir="L" state="o"/>
    <connection from="m_e_m_n" to="m_n_rb_n" fromLane="1" toLane="1" via=":m_n_5_0" tl="m_n" linkIndex="5" dir="l" state="o"/>
    <connection from="m_e_m_se" to="m_se_rb_se" fromLane="1" toLane="1" via=":m_se_0_0" tl="m_se" linkIndex="0" dir="r" state="o"/>
    <connection from="m_e_m_se" to="m_se_m_sw" fromLane="1" toLane="1" via=":m_se_1_0" tl="m_se" linkIndex="1" dir="R" state="o"/>
    <connection from="m_e_m_se" to="m_se_o_se" fromLane="1" toLane="2" via=":m_se_2_0" tl="m_se" linkIndex="2" dir="l" state="o"/>
    <connection from="m_e_o_e" to="o_e_o_se" fromLane="1" toLane="1" via=":o_e_2_0" dir="r" state="m"/>
    <connection from="m_e_o_e" to="o_e_o_n" fromLane="2" toLane="1" via=":o_e_3_0" dir="l" state="m"/>
    <connection from="m_e_rb_e" to="rb_e_rb_n" fromLane="1" toLane="1" via=":rb_e_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="m_n_m_e" to="m_e_rb_e" fromLane="1" toLane="1" via=":m_e_10_0" tl="m_e" linkIndex="10" dir="r" state="o"/>
    <connection from="m_n_m_e" to="m_e_m_se" fromLane="1" toLane="1" via=":m_e_11_0" tl="m_e" linkIndex="11" dir="R" state="o"/>
    <connection from="m_n_m_e" to="m_e_o_e" fromLane="1" toLane="2" via=":m_e_12_0" tl="m_e" linkIndex="12" dir="l" state="o"/>
    <connection from="m_n_m_w" to="m_w_o_w" fromLane="1" toLane="1" via=":m_w_0_0" tl="m_w" linkIndex="0" dir="r" state="o"/>
    <connection from="m_n_m_w" to="m_w_m_sw" fromLane="1" toLane="1" via=":m_w_1_0" tl="m_w" linkIndex="1" dir="L" state="o"/>
    <connection from="m_n_m_w" to="m_w_rb_w" fromLane="1" toLane="1" via=":m_w_2_0" tl="m_w" linkIndex="2" dir="l" state="o"/>
    <connection from="m_n_o_n" to="o_n_o_e" fromLane="1" toLane="1" via=":o_n_2_0" dir="r" state="m"/>
    <connection from="m_n_o_n" to="o_n_o_w" fromLane="2" toLane="1" via=":o_n_3_0" dir="l" state="m"/>
    <connection from="m_n_rb_n" to="rb_n_rb_w" fromLane="1" toLane="1" via=":rb_n_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="m_se_m_e" to="m_e_o_e" fromLane="1" toLane="1" via=":m_e_3_0" tl="m_e" linkIndex="3" dir="r" state="o"/>
    <connection from="m_se_m_e" to="m_e_m_n" fromLane="1" toLane="1" via=":m_e_4_0" tl="m_e" linkIndex="4" dir="L" state="o"/>
    <connection from="m_se_m_e" to="m_e_rb_e" fromLane="1" toLane="1" via=":m_e_5_0" tl="m_e" linkIndex="5" dir="l" state="o"/>
    <connection from="m_se_m_sw" to="m_sw_rb_sw" fromLane="1" toLane="1" via=":m_sw_4_0" tl="m_sw" linkIndex="4" dir="r" state="o"/>
    <connection from="m_se_m_sw" to="m_sw_m_w" fromLane="1" toLane="1" via=":m_sw_5_0" tl="m_sw" linkIndex="5" dir="R" state="o"/>
    <connection from="m_se_m_sw" to="m_sw_o_sw" fromLane="1" toLane="2" via=":m_sw_6_0" tl="m_sw" linkIndex="6" dir="l" state="o"/>
    <connection from="m_se_o_se" to="o_se_o_sw" fromLane="1" toLane="1" via=":o_se_4_0" dir="r" state="m"/>
    <connection from="m_se_o_se" to="o_se_o_e" fromLane="2" toLane="1" via=":o_se_5_0" dir="l" state="m"/>
    <connection from="m_se_rb_se" to="rb_se_rb_e" fromLane="1" toLane="1" via=":rb_se_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="m_sw_m_se" to="m_se_o_se" fromLane="1" toLane="1" via=":m_se_6_0" tl="m_se" linkIndex="6" dir="r" state="o"/>
    <connection from="m_sw_m_se" to="m_se_m_e" fromLane="1" toLane="1" via=":m_se_7_0" tl="m_se" linkIndex="7" dir="L" state="o"/>
    <connection from="m_sw_m_se" to="m_se_rb_se" fromLane="1" toLane="1" via=":m_se_8_0" tl="m_se" linkIndex="8" dir="l" state="o"/>
    <connection from="m_sw_m_w" to="m_w_rb_w" fromLane="1" toLane="1" via=":m_w_7_0" tl="m_w" linkIndex="7" dir="r" state="o"/>
    <connection from="m_sw_m_w" to="m_w_m_n" fromLane="1" toLane="1" via=":m_w_8_0" tl="m_w" linkIndex="8" dir="R" state="o"/>
    <connection from="m_sw_m_w" to="m_w_o_w" fromLane="1" toLane="2" via=":m_w_9_0" tl="m_w" linkIndex="9" dir="l" state="o"/>
    <connection from="m_sw_o_sw" to="o_sw_o_w" fromLane="1" toLane="1" via=":o_sw_0_0" dir="r" state="m"/>
    <connection from="m_sw_o_sw" to="o_sw_o_se" fromLane="2" toLane="1" via=":o_sw_1_0" dir="l" state="m"/>
    <connection from="m_sw_rb_sw" to="rb_sw_rb_se" fromLane="1" toLane="1" via=":rb_sw_0_0" dir="r" state="m" visibility="9.00"/>
    <connection from="m_w_m_n" to="m_n_rb_n" fromLane="1" toLane="1" via=":m_n_10_0" tl="m_n" linkIndex="10" dir="r" state="o"/>
    <connection from="m_w_m_n" to="m_n_m_e" fromLane="1" toLane="1" via=":m_n_11_0" tl="m_n" linkIndex="11" dir="R" state="o"/>
    <connection from="m_w_m_n" to="m_n_o_n" fromLane="1" toLane="2" via=":m_n_12_0" tl="m_n" linkIndex="12" dir="l" state="o"/>
    <connection from="m_w_m_sw" to="m_sw_o_sw" fromLane="1" toLane="1" via=":m_sw_10_0" tl="m_sw" linkIndex="10" dir="r" state="o"/>
    <connection from="m_w_m_sw" to="m_sw_m_se" fromLane="1" toLane="1" via=":m_sw_11_0" tl="m_sw" linkIndex="11" dir="L" state="o"/>
    <connection from="m_w_m_sw" to="m_sw_rb_sw" fromLane="1" toLane="1" via=":m_sw_12_0" tl="m_sw" linkIndex="12" dir="l" state="o"/>
    <connection from="m_w_o_w" to="o_w_o_n" fromLane="1" toLane="1" via=":o_w_2_0" dir="r" state="m"/>
    <connection from="m_w_o_w" to="o_w_o_sw" fromLane="2" toLane="1" via=":o_w_3_0" dir="l" state="m"/>
    <connection from="m_w_rb_w" to="rb_w_rb_sw" fromLane="1" toLane="1" via=":rb_w_2_0" dir="r" state="m" visibility="9.00"/>
    <connection from="o_e_m_e" to="m_e_m_n" fromLane="1" toLane="1" via=":m_e_0_0" tl="m_e" linkIndex="0" dir="r" state="o"/>
    <connection from="o_e_m_e" to="m_e_rb_e" fromLane="1" toLane="1" via=":m_e_1_0" tl="m_e" linkIndex="1" dir="s" state="o"/>
    <connection from="o_e_m_e" to="m_e_m_se" fromLane="2" toLane="1" via=":m_e_2_0" tl="m_e" linkIndex="2" dir="l" state="o"/>
    <connection from="o_e_o_n" to="o_n_o_w" fromLane="1" toLane="1" via=":o_n_0_0" dir="s" state="M"/>
    <connection from="o_e_o_n" to="o_n_m_n" fromLane="1" toLane="2" via=":o_n_1_0" dir="l" state="m"/>
    <connection from="o_e_o_se" to="o_se_m_se" fromLane="1" toLane="1" via=":o_se_0_0" dir="r" state="m"/>
    <connection from="o_e_o_se" to="o_se_o_sw" fromLane="1" toLane="1" via=":o_se_1_0" dir="s" state="M"/>
    <connection from="o_n_m_n" to="m_n_m_w" fromLane="1" toLane="1" via=":m_n_0_0" tl="m_n" linkIndex="0" dir="r" state="o"/>
    <connection from="o_n_m_n" to="m_n_rb_n" fromLane="1" toLane="1" via=":m_n_1_0" tl="m_n" linkIndex="1" dir="s" state="o"/>
    <connection from="o_n_m_n" to="m_n_m_e" fromLane="2" toLane="1" via=":m_n_2_0" tl="m_n" linkIndex="2" dir="l" state="o"/>
    <connection from="o_n_o_e" to="o_e_m_e" fromLane="1" toLane="1" via=":o_e_4_0" dir="r" state="m"/>
    <connection from="o_n_o_e" to="o_e_o_se" fromLane="1" toLane="1" via=":o_e_5_0" dir="s" state="M"/>
    <connection from="o_n_o_w" to="o_w_o_sw" fromLane="1" toLane="1" via=":o_w_0_0" dir="s" state="M"/>
    <connection from="o_n_o_w" to="o_w_m_w" fromLane="1" toLane="2" via=":o_w_1_0" dir="l" state="m"/>
    <connection from="o_se_m_se" to="m_se_m_e" fromLane="1" toLane="1" via=":m_se_3_0" tl="m_se" linkIndex="3" dir="r" state="o"/>
    <connection from="o_se_m_se" to="m_se_rb_se" fromLane="1" toLane="1" via=":m_se_4_0" tl="m_se" linkIndex="4" dir="s" state="o"/>
    <connection from="o_se_m_se" to="m_se_m_sw" fromLane="2" toLane="1" via=":m_se_5_0" tl="m_se" linkIndex="5" dir="l" state="o"/>
    <connection from="o_se_o_e" to="o_e_o_n" fromLane="1" toLane="1" via=":o_e_0_0" dir="s" state="M"/>
    <connection from="o_se_o_e" to="o_e_m_e" fromLane="1" toLane="2" via=":o_e_1_0" dir="l" state="m"/>
    <connection from="o_se_o_sw" to="o_sw_m_sw" fromLane="1" toLane="1" via=":o_sw_2_0" dir="r" state="m"/>
    <connection from="o_se_o_sw" to="o_sw_o_w" fromLane="1" toLane="1" via=":o_sw_3_0" dir="s" state="M"/>
    <connection from="o_sw_m_sw" to="m_sw_m_se" fromLane="1" toLane="1" via=":m_sw_7_0" tl="m_sw" linkIndex="7" dir="r" state="o"/>
    <connection from="o_sw_m_sw" to="m_sw_rb_sw" fromLane="1" toLane="1" via=":m_sw_8_0" tl="m_sw" linkIndex="8" dir="s" state="o"/>
    <connection from="o_sw_m_sw" to="m_sw_m_w" fromLane="2" toLane="1" via=":m_sw_9_0" tl="m_sw" linkIndex="9" dir="l" state="o"/>
    <connection from="o_sw_o_se" to="o_se_o_e" fromLane="1" toLane="1" via=":o_se_2_0" dir="s" state="M"/>
    <connection from="o_sw_o_se" to="o_se_m_se" fromLane="1" toLane="2" via=":o_se_3_0" dir="l" state="m"/>
    <connection from="o_sw_o_w" to="o_w_m_w" fromLane="1" toLane="1" via=":o_w_4_0" dir="r" state="m"/>
    <connection from="o_sw_o_w" to="o_w_o_n" fromLane="1" toLane="1" via=":o_w_5_0" dir="s" state="M"/>
    <connection from="o_w_m_w" to="m_w_m_sw" fromLane="1" toLane="1" via=":m_w_10_0" tl="m_w" linkIndex="10" dir="r" state="o"/>
    <connection from="o_w_m_w" to="m_w_rb_w" fromLane="1" toLane="1" via=":m_w_11_0" tl="m_w" linkIndex="11" dir="s" state="o"/>
    <connection from="o_w_m_w" to="m_w_m_n" fromLane="2" toLane="1" via=":m_w_12_0" tl="m_w" linkIndex="12" dir="l" state="o"/>
    <connection from="o_w_o_n" to="o_n_m_n" fromLane="1" toLane="1" via=":o_n_4_0" dir="r" state="m"/>
    <connection from="o_w_o_n" to="o_n_o_e" fromLane="1" toLane="1" via=":o_n_5_0" dir="s" state="M"/>
    <connection from="o_w_o_sw" to="o_sw_o_se" fromLane="1" toLane="1" via=":o_sw_4_0" dir="s" state="M"/>
    <connection from="o_w_o_sw" to="o_sw_m_sw" fromLane="1" toLane="2" via=":o_sw_5_0" dir="l" state="m"/>
    <connection from="rb_e_m_e" to="m_e_m_se" fromLane="1" toLane="1" via=":m_e_6_0" tl="m_e" linkIndex="6" dir="r" state="o"/>
    <connection from="rb_e_m_e" to="m_e_o_e" fromLane="1" toLane="1" via=":m_e_7_0" tl="m_e" linkIndex="7" dir="s" state="o"/>
    <connection from="rb_e_m_e" to="m_e_o_e" fromLane="1" toLane="2" via=":m_e_7_1" tl="m_e" linkIndex="8" dir="s" state="o"/>
    <connection from="rb_e_m_e" to="m_e_m_n" fromLane="1" toLane="1" via=":m_e_9_0" tl="m_e" linkIndex="9" dir="l" state="o"/>
    <connection from="rb_e_rb_n" to="rb_n_m_n" fromLane="1" toLane="1" via=":rb_n_1_0" dir="r" state="m"/>
    <connection from="rb_e_rb_n" to="rb_n_rb_w" fromLane="1" toLane="1" via=":rb_n_2_0" dir="s" state="M"/>
    <connection from="rb_n_m_n" to="m_n_m_e" fromLane="1" toLane="1" via=":m_n_6_0" tl="m_n" linkIndex="6" dir="r" state="o"/>
    <connection from="rb_n_m_n" to="m_n_o_n" fromLane="1" toLane="1" via=":m_n_7_0" tl="m_n" linkIndex="7" dir="s" state="o"/>
    <connection from="rb_n_m_n" to="m_n_o_n" fromLane="1" toLane="2" via=":m_n_7_1" tl="m_n" linkIndex="8" dir="s" state="o"/>
    <connection from="rb_n_m_n" to="m_n_m_w" fromLane="1" toLane="1" via=":m_n_9_0" tl="m_n" linkIndex="9" dir="l" state="o"/>
    <connection from="rb_n_rb_w" to="rb_w_m_w" fromLane="1" toLane="1" via=":rb_w_0_0" dir="r" state="m"/>
    <connection from="rb_n_rb_w" to="rb_w_rb_sw" fromLane="1" toLane="1" via=":rb_w_1_0" dir="s" state="M"/>
    <connection from="rb_se_m_se" to="m_se_m_sw" fromLane="1" toLane="1" via=":m_se_9_0" tl="m_se" linkIndex="9" dir="r" state="o"/>
    <connection from="rb_se_m_se" to="m_se_o_se" fromLane="1" toLane="1" via=":m_se_10_0" tl="m_se" linkIndex="10" dir="s" state="o"/>
    <connection from="rb_se_m_se" to="m_se_o_se" fromLane="1" toLane="2" via=":m_se_10_1" tl="m_se" linkIndex="11" dir="s" state="o"/>
    <connection from="rb_se_m_se" to="m_se_m_e" fromLane="1" toLane="1" via=":m_se_12_0" tl="m_se" linkIndex="12" dir="l" state="o"/>
    <connection from="rb_se_rb_e" to="rb_e_m_e" fromLane="1" toLane="1" via=":rb_e_1_0" dir="r" state="m"/>
    <connection from="rb_se_rb_e" to="rb_e_rb_n" fromLane="1" toLane="1" via=":rb_e_2_0" dir="s" state="M"/>
    <connection from="rb_sw_m_sw" to="m_sw_m_w" fromLane="1" toLane="1" via=":m_sw_0_0" tl="m_sw" linkIndex="0" dir="r" state="o"/>
    <connection from="rb_sw_m_sw" to="m_sw_o_sw" fromLane="1" toLane="1" via=":m_sw_1_0" tl="m_sw" linkIndex="1" dir="s" state="o"/>
    <connection from="rb_sw_m_sw" to="m_sw_o_sw" fromLane="1" toLane="2" via=":m_sw_1_1" tl="m_sw" linkIndex="2" dir="s" state="o"/>
    <connection from="rb_sw_m_sw" to="m_sw_m_se" fromLane="1" toLane="1" via=":m_sw_3_0" tl="m_sw" linkIndex="3" dir="l" state="o"/>
    <connection from="rb_sw_rb_se" to="rb_se_m_se" fromLane="1" toLane="1" via=":rb_se_1_0" dir="r" state="m"/>
    <connection from="rb_sw_rb_se" to="rb_se_rb_e" fromLane="1" toLane="1" via=":rb_se_2_0" dir="s" state="M"/>
    <connection from="rb_w_m_w" to="m_w_m_n" fromLane="1" toLane="1" via=":m_w_3_0" tl="m_w" linkIndex="3" dir="r" state="o"/>
    <connection from="rb_w_m_w" to="m_w_o_w" fromLane="1" toLane="1" via=":m_w_4_0" tl="m_w" linkIndex="4" dir="s" state="o"/>
    <connection from="rb_w_m_w" to="m_w_o_w" fromLane="1" toLane="2" via=":m_w_4_1" tl="m_w" linkIndex="5" dir="s" state="o"/>
    <connection from="rb_w_m_w" to="m_w_m_sw" fromLane="1" toLane="1" via=":m_w_6_0" tl="m_w" linkIndex="6" dir="l" state="o"/>
    <connection from="rb_w_rb_sw" to="rb_sw_m_sw" fromLane="1" toLane="1" via=":rb_sw_1_0" dir="r" state="m"/>
    <connection from="rb_w_rb_sw" to="rb_sw_rb_se" fromLane="1" toLane="1" via=":rb_sw_2_0" dir="s" state="M"/>

    <connection from=":m_e_0" to="m_e_m_n" fromLane="0" toLane="1" via=":m_e_13_0" dir="r" state="m"/>
    <connection from=":m_e_13" to="m_e_m_n" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":m_e_1" to="m_e_rb_e" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m_e_2" to="m_e_m_se" fromLane="0" toLane="1" via=":m_e_14_0" dir="l" state="m"/>
    <connection from=":m_e_14" to="m_e_m_se" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":m_e_3" to="m_e_o_e" fromLane="0" toLane="1" via=":m_e_15_0" dir="r" state="m"/>
    <connection from=":m_e_15" to="m_e_o_e" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":m_e_4" to="m_e_m_n" fromLane="0" toLane="1" via=":m_e_16_0" dir="L" state="m"/>
    <connection from=":m_e_16" to="m_e_m_n" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":m_e_5" to="m_e_rb_e" fromLane="0" toLane="1" via=":m_e_17_0" dir="l" state="m"/>
    <connection from=":m_e_17" to="m_e_rb_e" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":m_e_6" to="m_e_m_se" fromLane="0" toLane="1" via=":m_e_18_0" dir="r" state="m"/>
    <connection from=":m_e_18" to="m_e_m_se" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":m_e_7" to="m_e_o_e" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m_e_7" to="m_e_o_e" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":m_e_9" to="m_e_m_n" fromLane="0" toLane="1" via=":m_e_19_0" dir="l" state="m"/>
    <connection from=":m_e_19" to="m_e_m_n" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":m_e_10" to="m_e_rb_e" fromLane="0" toLane="1" via=":m_e_20_0" dir="r" state="m"/>
    <connection from=":m_e_20" to="m_e_rb_e" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":m_e_11" to="m_e_m_se" fromLane="0" toLane="1" via=":m_e_21_0" dir="R" state="m"/>
    <connection from=":m_e_21" to="m_e_m_se" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":m_e_12" to="m_e_o_e" fromLane="0" toLane="2" via=":m_e_22_0" dir="l" state="m"/>
    <connection from=":m_e_22" to="m_e_o_e" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":m_n_0" to="m_n_m_w" fromLane="0" toLane="1" via=":m_n_13_0" dir="r" state="m"/>
    <connection from=":m_n_13" to="m_n_m_w" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":m_n_1" to="m_n_rb_n" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m_n_2" to="m_n_m_e" fromLane="0" toLane="1" via=":m_n_14_0" dir="l" state="m"/>
    <connection from=":m_n_14" to="m_n_m_e" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":m_n_3" to="m_n_o_n" fromLane="0" toLane="1" via=":m_n_15_0" dir="r" state="m"/>
    <connection from=":m_n_15" to="m_n_o_n" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":m_n_4" to="m_n_m_w" fromLane="0" toLane="1" via=":m_n_16_0" dir="L" state="m"/>
    <connection from=":m_n_16" to="m_n_m_w" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":m_n_5" to="m_n_rb_n" fromLane="0" toLane="1" via=":m_n_17_0" dir="l" state="m"/>
    <connection from=":m_n_17" to="m_n_rb_n" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":m_n_6" to="m_n_m_e" fromLane="0" toLane="1" via=":m_n_18_0" dir="r" state="m"/>
    <connection from=":m_n_18" to="m_n_m_e" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":m_n_7" to="m_n_o_n" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m_n_7" to="m_n_o_n" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":m_n_9" to="m_n_m_w" fromLane="0" toLane="1" via=":m_n_19_0" dir="l" state="m"/>
    <connection from=":m_n_19" to="m_n_m_w" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":m_n_10" to="m_n_rb_n" fromLane="0" toLane="1" via=":m_n_20_0" dir="r" state="m"/>
    <connection from=":m_n_20" to="m_n_rb_n" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":m_n_11" to="m_n_m_e" fromLane="0" toLane="1" via=":m_n_21_0" dir="R" state="m"/>
    <connection from=":m_n_21" to="m_n_m_e" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":m_n_12" to="m_n_o_n" fromLane="0" toLane="2" via=":m_n_22_0" dir="l" state="m"/>
    <connection from=":m_n_22" to="m_n_o_n" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":m_se_0" to="m_se_rb_se" fromLane="0" toLane="1" via=":m_se_13_0" dir="r" state="m"/>
    <connection from=":m_se_13" to="m_se_rb_se" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":m_se_1" to="m_se_m_sw" fromLane="0" toLane="1" via=":m_se_14_0" dir="R" state="m"/>
    <connection from=":m_se_14" to="m_se_m_sw" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":m_se_2" to="m_se_o_se" fromLane="0" toLane="2" via=":m_se_15_0" dir="l" state="m"/>
    <connection from=":m_se_15" to="m_se_o_se" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":m_se_3" to="m_se_m_e" fromLane="0" toLane="1" via=":m_se_16_0" dir="r" state="m"/>
    <connection from=":m_se_16" to="m_se_m_e" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":m_se_4" to="m_se_rb_se" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m_se_5" to="m_se_m_sw" fromLane="0" toLane="1" via=":m_se_17_0" dir="l" state="m"/>
    <connection from=":m_se_17" to="m_se_m_sw" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":m_se_6" to="m_se_o_se" fromLane="0" toLane="1" via=":m_se_18_0" dir="r" state="m"/>
    <connection from=":m_se_18" to="m_se_o_se" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":m_se_7" to="m_se_m_e" fromLane="0" toLane="1" via=":m_se_19_0" dir="L" state="m"/>
    <connection from=":m_se_19" to="m_se_m_e" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":m_se_8" to="m_se_rb_se" fromLane="0" toLane="1" via=":m_se_20_0" dir="l" state="m"/>
    <connection from=":m_se_20" to="m_se_rb_se" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":m_se_9" to="m_se_m_sw" fromLane="0" toLane="1" via=":m_se_21_0" dir="r" state="m"/>
    <connection from=":m_se_21" to="m_se_m_sw" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":m_se_10" to="m_se_o_se" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m_se_10" to="m_se_o_se" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":m_se_12" to="m_se_m_e" fromLane="0" toLane="1" via=":m_se_22_0" dir="l" state="m"/>
    <connection from=":m_se_22" to="m_se_m_e" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":m_sw_0" to="m_sw_m_w" fromLane="0" toLane="1" via=":m_sw_13_0" dir="r" state="m"/>
    <connection from=":m_sw_13" to="m_sw_m_w" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":m_sw_1" to="m_sw_o_sw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m_sw_1" to="m_sw_o_sw" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":m_sw_3" to="m_sw_m_se" fromLane="0" toLane="1" via=":m_sw_14_0" dir="l" state="m"/>
    <connection from=":m_sw_14" to="m_sw_m_se" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":m_sw_4" to="m_sw_rb_sw" fromLane="0" toLane="1" via=":m_sw_15_0" dir="r" state="m"/>
    <connection from=":m_sw_15" to="m_sw_rb_sw" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":m_sw_5" to="m_sw_m_w" fromLane="0" toLane="1" via=":m_sw_16_0" dir="R" state="m"/>
    <connection from=":m_sw_16" to="m_sw_m_w" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":m_sw_6" to="m_sw_o_sw" fromLane="0" toLane="2" via=":m_sw_17_0" dir="l" state="m"/>
    <connection from=":m_sw_17" to="m_sw_o_sw" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":m_sw_7" to="m_sw_m_se" fromLane="0" toLane="1" via=":m_sw_18_0" dir="r" state="m"/>
    <connection from=":m_sw_18" to="m_sw_m_se" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":m_sw_8" to="m_sw_rb_sw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m_sw_9" to="m_sw_m_w" fromLane="0" toLane="1" via=":m_sw_19_0" dir="l" state="m"/>
    <connection from=":m_sw_19" to="m_sw_m_w" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":m_sw_10" to="m_sw_o_sw" fromLane="0" toLane="1" via=":m_sw_20_0" dir="r" state="m"/>
    <connection from=":m_sw_20" to="m_sw_o_sw" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":m_sw_11" to="m_sw_m_se" fromLane="0" toLane="1" via=":m_sw_21_0" dir="L" state="m"/>
    <connection from=":m_sw_21" to="m_sw_m_se" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":m_sw_12" to="m_sw_rb_sw" fromLane="0" toLane="1" via=":m_sw_22_0" dir="l" state="m"/>
    <connection from=":m_sw_22" to="m_sw_rb_sw" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":m_w_0" to="m_w_o_w" fromLane="0" toLane="1" via=":m_w_13_0" dir="r" state="m"/>
    <connection from=":m_w_13" to="m_w_o_w" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":m_w_1" to="m_w_m_sw" fromLane="0" toLane="1" via=":m_w_14_0" dir="L" state="m"/>
    <connection from=":m_w_14" to="m_w_m_sw" fromLane="0" toLane="1" dir="L" state="m"/>
    <connection from=":m_w_2" to="m_w_rb_w" fromLane="0" toLane="1" via=":m_w_15_0" dir="l" state="m"/>
    <connection from=":m_w_15" to="m_w_rb_w" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":m_w_3" to="m_w_m_n" fromLane="0" toLane="1" via=":m_w_16_0" dir="r" state="m"/>
    <connection from=":m_w_16" to="m_w_m_n" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":m_w_4" to="m_w_o_w" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m_w_4" to="m_w_o_w" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":m_w_6" to="m_w_m_sw" fromLane="0" toLane="1" via=":m_w_17_0" dir="l" state="m"/>
    <connection from=":m_w_17" to="m_w_m_sw" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":m_w_7" to="m_w_rb_w" fromLane="0" toLane="1" via=":m_w_18_0" dir="r" state="m"/>
    <connection from=":m_w_18" to="m_w_rb_w" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":m_w_8" to="m_w_m_n" fromLane="0" toLane="1" via=":m_w_19_0" dir="R" state="m"/>
    <connection from=":m_w_19" to="m_w_m_n" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":m_w_9" to="m_w_o_w" fromLane="0" toLane="2" via=":m_w_20_0" dir="l" state="m"/>
    <connection from=":m_w_20" to="m_w_o_w" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":m_w_10" to="m_w_m_sw" fromLane="0" toLane="1" via=":m_w_21_0" dir="r" state="m"/>
    <connection from=":m_w_21" to="m_w_m_sw" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":m_w_11" to="m_w_rb_w" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m_w_12" to="m_w_m_n" fromLane="0" toLane="1" via=":m_w_22_0" dir="l" state="m"/>
    <connection from=":m_w_22" to="m_w_m_n" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":o_e_0" to="o_e_o_n" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":o_e_1" to="o_e_m_e" fromLane="0" toLane="2" via=":o_e_6_0" dir="l" state="m"/>
    <connection from=":o_e_6" to="o_e_m_e" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":o_e_2" to="o_e_o_se" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":o_e_3" to="o_e_o_n" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":o_e_4" to="o_e_m_e" fromLane="0" toLane="1" via=":o_e_7_0" dir="r" state="m"/>
    <connection from=":o_e_7" to="o_e_m_e" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":o_e_5" to="o_e_o_se" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":o_n_0" to="o_n_o_w" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":o_n_1" to="o_n_m_n" fromLane="0" toLane="2" via=":o_n_6_0" dir="l" state="m"/>
    <connection from=":o_n_6" to="o_n_m_n" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":o_n_2" to="o_n_o_e" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":o_n_3" to="o_n_o_w" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":o_n_4" to="o_n_m_n" fromLane="0" toLane="1" via=":o_n_7_0" dir="r" state="m"/>
    <connection from=":o_n_7" to="o_n_m_n" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":o_n_5" to="o_n_o_e" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":o_se_0" to="o_se_m_se" fromLane="0" toLane="1" via=":o_se_6_0" dir="r" state="m"/>
    <connection from=":o_se_6" to="o_se_m_se" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":o_se_1" to="o_se_o_sw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":o_se_2" to="o_se_o_e" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":o_se_3" to="o_se_m_se" fromLane="0" toLane="2" via=":o_se_7_0" dir="l" state="m"/>
    <connection from=":o_se_7" to="o_se_m_se" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":o_se_4" to="o_se_o_sw" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":o_se_5" to="o_se_o_e" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":o_sw_0" to="o_sw_o_w" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":o_sw_1" to="o_sw_o_se" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":o_sw_2" to="o_sw_m_sw" fromLane="0" toLane="1" via=":o_sw_6_0" dir="r" state="m"/>
    <connection from=":o_sw_6" to="o_sw_m_sw" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":o_sw_3" to="o_sw_o_w" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":o_sw_4" to="o_sw_o_se" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":o_sw_5" to="o_sw_m_sw" fromLane="0" toLane="2" via=":o_sw_7_0" dir="l" state="m"/>
    <connection from=":o_sw_7" to="o_sw_m_sw" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":o_w_0" to="o_w_o_sw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":o_w_1" to="o_w_m_w" fromLane="0" toLane="2" via=":o_w_6_0" dir="l" state="m"/>
    <connection from=":o_w_6" to="o_w_m_w" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":o_w_2" to="o_w_o_n" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":o_w_3" to="o_w_o_sw" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":o_w_4" to="o_w_m_w" fromLane="0" toLane="1" via=":o_w_7_0" dir="r" state="m"/>
    <connection from=":o_w_7" to="o_w_m_w" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":o_w_5" to="o_w_o_n" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rb_e_0" to="rb_e_rb_n" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rb_e_1" to="rb_e_m_e" fromLane="0" toLane="1" via=":rb_e_3_0" dir="r" state="m"/>
    <connection from=":rb_e_3" to="rb_e_m_e" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rb_e_2" to="rb_e_rb_n" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rb_n_0" to="rb_n_rb_w" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rb_n_1" to="rb_n_m_n" fromLane="0" toLane="1" via=":rb_n_3_0" dir="r" state="m"/>
    <connection from=":rb_n_3" to="rb_n_m_n" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rb_n_2" to="rb_n_rb_w" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rb_se_0" to="rb_se_rb_e" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rb_se_1" to="rb_se_m_se" fromLane="0" toLane="1" via=":rb_se_3_0" dir="r" state="m"/>
    <connection from=":rb_se_3" to="rb_se_m_se" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rb_se_2" to="rb_se_rb_e" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rb_sw_0" to="rb_sw_rb_se" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rb_sw_1" to="rb_sw_m_sw" fromLane="0" toLane="1" via=":rb_sw_3_0" dir="r" state="m"/>
    <connection from=":rb_sw_3" to="rb_sw_m_sw" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rb_sw_2" to="rb_sw_rb_se" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rb_w_0" to="rb_w_m_w" fromLane="0" toLane="1" via=":rb_w_3_0" dir="r" state="m"/>
    <connection from=":rb_w_3" to="rb_w_m_w" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":rb_w_1" to="rb_w_rb_sw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rb_w_2" to="rb_w_rb_sw" fromLane="0" toLane="1" dir="r" state="M"/>

    <connection from=":m_e_c0" to=":m_e_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_e_c1" to=":m_e_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_e_c2" to=":m_e_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_e_c3" to=":m_e_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_e_w0" to=":m_e_c3" fromLane="0" toLane="0" tl="m_e" linkIndex="16" dir="s" state="M"/>
    <connection from=":m_e_w0" to="m_e_m_n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o_e_m_e" to=":m_e_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_e_w1" to=":m_e_c0" fromLane="0" toLane="0" tl="m_e" linkIndex="13" dir="s" state="M"/>
    <connection from=":m_e_w1" to="m_e_o_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m_se_m_e" to=":m_e_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_e_w2" to=":m_e_c1" fromLane="0" toLane="0" tl="m_e" linkIndex="14" dir="s" state="M"/>
    <connection from=":m_e_w2" to="m_e_m_se" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rb_e_m_e" to=":m_e_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_e_w3" to=":m_e_c2" fromLane="0" toLane="0" tl="m_e" linkIndex="15" dir="s" state="M"/>
    <connection from=":m_e_w3" to="m_e_rb_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m_n_m_e" to=":m_e_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_n_c0" to=":m_n_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_n_c1" to=":m_n_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_n_c2" to=":m_n_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_n_c3" to=":m_n_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_n_w0" to=":m_n_c3" fromLane="0" toLane="0" tl="m_n" linkIndex="16" dir="s" state="M"/>
    <connection from=":m_n_w0" to="m_n_m_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o_n_m_n" to=":m_n_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_n_w1" to=":m_n_c0" fromLane="0" toLane="0" tl="m_n" linkIndex="13" dir="s" state="M"/>
    <connection from=":m_n_w1" to="m_n_o_n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m_e_m_n" to=":m_n_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_n_w2" to=":m_n_c1" fromLane="0" toLane="0" tl="m_n" linkIndex="14" dir="s" state="M"/>
    <connection from=":m_n_w2" to="m_n_m_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rb_n_m_n" to=":m_n_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_n_w3" to=":m_n_c2" fromLane="0" toLane="0" tl="m_n" linkIndex="15" dir="s" state="M"/>
    <connection from=":m_n_w3" to="m_n_rb_n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m_w_m_n" to=":m_n_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_se_c0" to=":m_se_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_se_c1" to=":m_se_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_se_c2" to=":m_se_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_se_c3" to=":m_se_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_se_w0" to=":m_se_c3" fromLane="0" toLane="0" tl="m_se" linkIndex="16" dir="s" state="M"/>
    <connection from=":m_se_w0" to="m_se_rb_se" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m_e_m_se" to=":m_se_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_se_w1" to=":m_se_c0" fromLane="0" toLane="0" tl="m_se" linkIndex="13" dir="s" state="M"/>
    <connection from=":m_se_w1" to="m_se_m_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o_se_m_se" to=":m_se_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_se_w2" to=":m_se_c1" fromLane="0" toLane="0" tl="m_se" linkIndex="14" dir="s" state="M"/>
    <connection from=":m_se_w2" to="m_se_o_se" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m_sw_m_se" to=":m_se_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_se_w3" to=":m_se_c2" fromLane="0" toLane="0" tl="m_se" linkIndex="15" dir="s" state="M"/>
    <connection from=":m_se_w3" to="m_se_m_sw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rb_se_m_se" to=":m_se_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_sw_c0" to=":m_sw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_sw_c1" to=":m_sw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_sw_c2" to=":m_sw_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_sw_c3" to=":m_sw_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_sw_w0" to=":m_sw_c3" fromLane="0" toLane="0" tl="m_sw" linkIndex="16" dir="s" state="M"/>
    <connection from=":m_sw_w0" to="m_sw_m_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rb_sw_m_sw" to=":m_sw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_sw_w1" to=":m_sw_c0" fromLane="0" toLane="0" tl="m_sw" linkIndex="13" dir="s" state="M"/>
    <connection from=":m_sw_w1" to="m_sw_rb_sw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m_se_m_sw" to=":m_sw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_sw_w2" to=":m_sw_c1" fromLane="0" toLane="0" tl="m_sw" linkIndex="14" dir="s" state="M"/>
    <connection from=":m_sw_w2" to="m_sw_m_se" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o_sw_m_sw" to=":m_sw_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_sw_w3" to=":m_sw_c2" fromLane="0" toLane="0" tl="m_sw" linkIndex="15" dir="s" state="M"/>
    <connection from=":m_sw_w3" to="m_sw_o_sw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m_w_m_sw" to=":m_sw_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_w_c0" to=":m_w_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_w_c1" to=":m_w_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_w_c2" to=":m_w_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_w_c3" to=":m_w_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_w_w0" to=":m_w_c3" fromLane="0" toLane="0" tl="m_w" linkIndex="16" dir="s" state="M"/>
    <connection from=":m_w_w0" to="m_w_o_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m_n_m_w" to=":m_w_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_w_w1" to=":m_w_c0" fromLane="0" toLane="0" tl="m_w" linkIndex="13" dir="s" state="M"/>
    <connection from=":m_w_w1" to="m_w_m_n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rb_w_m_w" to=":m_w_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_w_w2" to=":m_w_c1" fromLane="0" toLane="0" tl="m_w" linkIndex="14" dir="s" state="M"/>
    <connection from=":m_w_w2" to="m_w_rb_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m_sw_m_w" to=":m_w_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m_w_w3" to=":m_w_c2" fromLane="0" toLane="0" tl="m_w" linkIndex="15" dir="s" state="M"/>
    <connection from=":m_w_w3" to="m_w_m_sw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o_w_m_w" to=":m_w_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o_e_c0" to=":o_e_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o_e_c1" to=":o_e_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o_e_c2" to=":o_e_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o_e_w0" to=":o_e_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":o_e_w0" to="o_e_o_n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o_se_o_e" to=":o_e_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o_e_w1" to=":o_e_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":o_e_w1" to="o_e_o_se" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m_e_o_e" to=":o_e_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o_e_w2" to=":o_e_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":o_e_w2" to="o_e_m_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o_n_o_e" to=":o_e_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o_n_c0" to=":o_n_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o_n_c1" to=":o_n_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o_n_c2" to=":o_n_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o_n_w0" to=":o_n_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":o_n_w0" to="o_n_o_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o_e_o_n" to=":o_n_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o_n_w1" to=":o_n_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":o_n_w1" to="o_n_o_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m_n_o_n" to=":o_n_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o_n_w2" to=":o_n_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":o_n_w2" to="o_n_m_n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o_w_o_n" to=":o_n_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o_se_c0" to=":o_se_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o_se_c1" to=":o_se_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o_se_c2" to=":o_se_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o_se_w0" to=":o_se_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":o_se_w0" to="o_se_m_se" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o_e_o_se" to=":o_se_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o_se_w1" to=":o_se_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":o_se_w1" to="o_se_o_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o_sw_o_se" to=":o_se_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o_se_w2" to=":o_se_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":o_se_w2" to="o_se_o_sw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m_se_o_se" to=":o_se_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o_sw_c0" to=":o_sw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o_sw_c1" to=":o_sw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o_sw_c2" to=":o_sw_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o_sw_w0" to=":o_sw_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":o_sw_w0" to="o_sw_o_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m_sw_o_sw" to=":o_sw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o_sw_w1" to=":o_sw_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":o_sw_w1" to="o_sw_m_sw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o_se_o_sw" to=":o_sw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o_sw_w2" to=":o_sw_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":o_sw_w2" to="o_sw_o_se" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o_w_o_sw" to=":o_sw_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o_w_c0" to=":o_w_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o_w_c1" to=":o_w_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o_w_c2" to=":o_w_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o_w_w0" to=":o_w_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":o_w_w0" to="o_w_o_sw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o_n_o_w" to=":o_w_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o_w_w1" to=":o_w_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":o_w_w1" to="o_w_o_n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m_w_o_w" to=":o_w_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":o_w_w2" to=":o_w_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":o_w_w2" to="o_w_m_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="o_sw_o_w" to=":o_w_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb_e_c0" to=":rb_e_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb_e_w0" to="rb_e_rb_n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m_e_rb_e" to=":rb_e_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb_e_w1" to=":rb_e_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb_e_w1" to="rb_e_m_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rb_se_rb_e" to=":rb_e_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb_n_c0" to=":rb_n_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb_n_w0" to="rb_n_rb_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m_n_rb_n" to=":rb_n_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb_n_w1" to=":rb_n_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb_n_w1" to="rb_n_m_n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rb_e_rb_n" to=":rb_n_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb_se_c0" to=":rb_se_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb_se_w0" to="rb_se_rb_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m_se_rb_se" to=":rb_se_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb_se_w1" to=":rb_se_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb_se_w1" to="rb_se_m_se" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rb_sw_rb_se" to=":rb_se_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb_sw_c0" to=":rb_sw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb_sw_w0" to="rb_sw_rb_se" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m_sw_rb_sw" to=":rb_sw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb_sw_w1" to=":rb_sw_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb_sw_w1" to="rb_sw_m_sw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rb_w_rb_sw" to=":rb_sw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb_w_c0" to=":rb_w_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb_w_w0" to=":rb_w_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb_w_w0" to="rb_w_m_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rb_n_rb_w" to=":rb_w_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rb_w_w1" to="rb_w_rb_sw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="m_w_rb_w" to=":rb_w_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <roundabout nodes="rb_e rb_n rb_se rb_sw rb_w" edges="rb_e_rb_n rb_n_rb_w rb_se_rb_e rb_sw_rb_se rb_w_rb_sw"/>

</net>
