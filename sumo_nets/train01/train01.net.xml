<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T04:57:37.252498+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="train01.nod.xml"/>
        <edge-files value="train01.edg.xml"/>
        <type-files value="train01.typ.xml"/>
    </input>

    <output>
        <output-file value="train01.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,700.00,700.00" origBoundary="0.00,0.00,700.00,700.00" projParameter="!"/>

    <type id="inner" priority="2" numLanes="1" speed="11.11" width="3.25"/>
    <type id="radial" priority="3" numLanes="2" speed="13.89" width="3.25"/>
    <type id="ring" priority="4" numLanes="1" speed="13.89" width="3.25"/>
    <type id="roundabout" priority="5" numLanes="1" speed="8.33" spreadType="center" oneway="1" width="4.00"/>
    <type id="spoke" priority="3" numLanes="1" speed="11.11" width="3.25"/>

    <edge id=":m_e_0" function="internal">
        <lane id=":m_e_0_0" index="0" disallow="pedestrian" speed="12.50" length="15.75" width="3.25" shape="526.65,412.50 522.34,411.76 517.82,412.28 513.09,414.05 511.58,414.98"/>
    </edge>
    <edge id=":m_e_1" function="internal">
        <lane id=":m_e_1_0" index="0" disallow="pedestrian" speed="12.50" length="24.89" width="3.25" shape="526.65,412.50 519.50,409.64 514.58,406.87 510.09,404.23 504.24,401.80"/>
    </edge>
    <edge id=":m_e_2" function="internal">
        <lane id=":m_e_2_0" index="0" disallow="pedestrian" speed="12.50" length="3.52" width="3.25" shape="527.66,409.41 524.62,407.64"/>
    </edge>
    <edge id=":m_e_13" function="internal">
        <lane id=":m_e_13_0" index="0" disallow="pedestrian" speed="12.50" length="4.01" width="3.25" shape="511.58,414.98 508.16,417.09"/>
    </edge>
    <edge id=":m_e_14" function="internal">
        <lane id=":m_e_14_0" index="0" disallow="pedestrian" speed="12.50" length="21.05" width="3.25" shape="524.62,407.64 523.92,407.23 520.45,403.21 517.24,397.35 514.30,389.64"/>
    </edge>
    <edge id=":m_e_3" function="internal">
        <lane id=":m_e_3_0" index="0" disallow="pedestrian" speed="12.50" length="15.73" width="3.25" shape="517.40,388.64 519.61,393.99 522.39,398.21 525.74,401.29 526.04,401.44"/>
    </edge>
    <edge id=":m_e_4" function="internal">
        <lane id=":m_e_4_0" index="0" disallow="pedestrian" speed="11.11" length="28.20" width="3.25" shape="517.40,388.64 518.96,397.01 517.94,404.54 514.34,411.23 511.09,414.31"/>
    </edge>
    <edge id=":m_e_5" function="internal">
        <lane id=":m_e_5_0" index="0" disallow="pedestrian" speed="8.54" length="6.69" width="3.25" shape="517.40,388.64 518.07,395.29"/>
    </edge>
    <edge id=":m_e_15" function="internal">
        <lane id=":m_e_15_0" index="0" disallow="pedestrian" speed="12.50" length="4.04" width="3.25" shape="526.04,401.44 529.67,403.23"/>
    </edge>
    <edge id=":m_e_16" function="internal">
        <lane id=":m_e_16_0" index="0" disallow="pedestrian" speed="11.11" length="4.03" width="3.25" shape="511.09,414.31 508.16,417.09"/>
    </edge>
    <edge id=":m_e_17" function="internal">
        <lane id=":m_e_17_0" index="0" disallow="pedestrian" speed="8.54" length="17.41" width="3.25" shape="518.07,395.29 515.70,400.10 510.89,402.47 504.24,401.80"/>
    </edge>
    <edge id=":m_e_6" function="internal">
        <lane id=":m_e_6_0" index="0" disallow="pedestrian" speed="7.56" length="14.51" width="3.25" shape="505.24,398.71 510.84,399.78 514.22,398.62 515.37,395.24 515.06,393.60"/>
    </edge>
    <edge id=":m_e_7" function="internal">
        <lane id=":m_e_7_0" index="0" disallow="pedestrian" speed="12.50" length="24.76" width="3.25" shape="505.24,398.71 511.41,400.18 516.59,400.69 522.21,401.34 529.67,403.23"/>
        <lane id=":m_e_7_1" index="1" disallow="pedestrian" speed="12.50" length="24.76" width="3.25" shape="505.24,398.71 528.66,406.32"/>
    </edge>
    <edge id=":m_e_9" function="internal">
        <lane id=":m_e_9_0" index="0" disallow="pedestrian" speed="8.54" length="5.45" width="3.25" shape="505.24,398.71 509.96,401.45"/>
    </edge>
    <edge id=":m_e_18" function="internal">
        <lane id=":m_e_18_0" index="0" disallow="pedestrian" speed="7.56" length="4.03" width="3.25" shape="515.06,393.60 514.30,389.64"/>
    </edge>
    <edge id=":m_e_19" function="internal">
        <lane id=":m_e_19_0" index="0" disallow="pedestrian" speed="8.54" length="18.65" width="3.25" shape="509.96,401.45 511.02,402.07 513.52,406.82 512.61,412.10 508.16,417.09"/>
    </edge>
    <edge id=":m_e_10" function="internal">
        <lane id=":m_e_10_0" index="0" disallow="pedestrian" speed="7.56" length="14.51" width="3.25" shape="506.25,414.46 510.40,410.55 511.45,407.14 509.40,404.22 507.89,403.51"/>
    </edge>
    <edge id=":m_e_11" function="internal">
        <lane id=":m_e_11_0" index="0" disallow="pedestrian" speed="11.11" length="24.08" width="3.25" shape="506.25,414.46 511.64,409.35 514.78,403.51 515.67,396.95 515.05,393.61"/>
    </edge>
    <edge id=":m_e_12" function="internal">
        <lane id=":m_e_12_0" index="0" disallow="pedestrian" speed="12.50" length="3.99" width="3.25" shape="506.25,414.46 509.59,412.27"/>
    </edge>
    <edge id=":m_e_20" function="internal">
        <lane id=":m_e_20_0" index="0" disallow="pedestrian" speed="7.56" length="4.03" width="3.25" shape="507.89,403.51 504.24,401.80"/>
    </edge>
    <edge id=":m_e_21" function="internal">
        <lane id=":m_e_21_0" index="0" disallow="pedestrian" speed="11.11" length="4.03" width="3.25" shape="515.05,393.61 514.30,389.64"/>
    </edge>
    <edge id=":m_e_22" function="internal">
        <lane id=":m_e_22_0" index="0" disallow="pedestrian" speed="12.50" length="20.57" width="3.25" shape="509.59,412.27 513.15,409.95 519.18,407.09 524.36,405.88 528.66,406.32"/>
    </edge>
    <edge id=":m_e_c0" function="crossing" crossingEdges="m_e_o_e o_e_m_e">
        <lane id=":m_e_c0_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="528.27,401.06 524.25,413.43" outlineShape="530.17,401.68 526.15,414.04 524.43,413.61 522.67,413.40 522.15,413.41 526.56,399.84 526.98,400.16 528.52,401.02"/>
    </edge>
    <edge id=":m_e_c1" function="crossing" crossingEdges="m_e_m_se m_se_m_e">
        <lane id=":m_e_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="513.38,392.05 519.56,390.04" outlineShape="512.76,390.15 518.94,388.14 519.79,390.49 520.40,391.87 513.58,394.09 513.34,392.29"/>
    </edge>
    <edge id=":m_e_c2" function="crossing" crossingEdges="m_e_rb_e rb_e_m_e">
        <lane id=":m_e_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="505.64,403.96 507.65,397.78" outlineShape="503.71,403.44 505.75,397.16 507.89,397.74 509.68,397.98 507.41,404.99 505.81,404.13"/>
    </edge>
    <edge id=":m_e_c3" function="crossing" crossingEdges="m_e_m_n m_n_m_e">
        <lane id=":m_e_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="510.73,417.22 506.91,411.97" outlineShape="509.11,418.40 505.29,413.14 507.02,411.75 508.27,410.44 512.49,416.24 511.18,417.00"/>
    </edge>
    <edge id=":m_e_w0" function="walkingarea">
        <lane id=":m_e_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.02" width="4.00" shape="509.11,418.40 510.29,420.02 525.53,415.95 526.15,414.04 524.43,413.61 522.67,413.40 520.87,413.43 519.02,413.68 517.12,414.16 515.19,414.88 513.21,415.82 511.18,417.00"/>
    </edge>
    <edge id=":m_e_w1" function="walkingarea">
        <lane id=":m_e_w1_0" index="0" allow="pedestrian" speed="2.78" length="11.03" width="4.00" shape="530.17,401.68 530.79,399.78 520.84,387.52 518.94,388.14 519.79,390.49 520.74,392.63 521.79,394.56 522.93,396.28 524.18,397.78 525.53,399.07 526.98,400.16 528.52,401.02"/>
    </edge>
    <edge id=":m_e_w2" function="walkingarea">
        <lane id=":m_e_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.26" width="4.00" shape="512.76,390.15 510.86,390.76 506.36,395.26 505.75,397.16 507.89,397.74 509.68,397.98 511.14,397.88 512.26,397.44 513.04,396.66 513.48,395.54 513.58,394.08 513.34,392.29"/>
    </edge>
    <edge id=":m_e_w3" function="walkingarea">
        <lane id=":m_e_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.26" width="4.00" shape="503.74,403.34 503.12,405.24 504.12,411.52 505.29,413.14 507.02,411.75 508.27,410.44 509.05,409.20 509.35,408.03 509.18,406.95 508.53,405.93 507.41,404.99 505.81,404.13"/>
    </edge>
    <edge id=":m_n_0" function="internal">
        <lane id=":m_n_0_0" index="0" disallow="pedestrian" speed="12.50" length="15.75" width="3.25" shape="345.12,537.31 344.50,532.98 342.61,528.85 339.46,524.90 338.10,523.74"/>
    </edge>
    <edge id=":m_n_1" function="internal">
        <lane id=":m_n_1_0" index="0" disallow="pedestrian" speed="12.50" length="24.89" width="3.25" shape="345.12,537.31 345.63,529.64 346.75,524.10 347.87,519.01 348.38,512.70"/>
    </edge>
    <edge id=":m_n_2" function="internal">
        <lane id=":m_n_2_0" index="0" disallow="pedestrian" speed="12.50" length="3.52" width="3.25" shape="348.38,537.31 349.12,533.88"/>
    </edge>
    <edge id=":m_n_13" function="internal">
        <lane id=":m_n_13_0" index="0" disallow="pedestrian" speed="12.50" length="4.01" width="3.25" shape="338.10,523.74 335.05,521.14"/>
    </edge>
    <edge id=":m_n_14" function="internal">
        <lane id=":m_n_14_0" index="0" disallow="pedestrian" speed="12.50" length="21.04" width="3.25" shape="349.12,533.88 349.29,533.09 352.04,528.54 356.63,523.69 363.04,518.51"/>
    </edge>
    <edge id=":m_n_3" function="internal">
        <lane id=":m_n_3_0" index="0" disallow="pedestrian" speed="12.50" length="15.72" width="3.25" shape="364.95,521.14 360.54,524.90 357.39,528.85 355.50,532.98 355.46,533.31"/>
    </edge>
    <edge id=":m_n_4" function="internal">
        <lane id=":m_n_4_0" index="0" disallow="pedestrian" speed="11.11" length="28.20" width="3.25" shape="364.95,521.14 357.48,525.22 350.00,526.58 342.52,525.22 338.59,523.07"/>
    </edge>
    <edge id=":m_n_5" function="internal">
        <lane id=":m_n_5_0" index="0" disallow="pedestrian" speed="8.54" length="6.69" width="3.25" shape="364.95,521.14 358.84,523.84"/>
    </edge>
    <edge id=":m_n_15" function="internal">
        <lane id=":m_n_15_0" index="0" disallow="pedestrian" speed="12.50" length="4.04" width="3.25" shape="355.46,533.31 354.88,537.31"/>
    </edge>
    <edge id=":m_n_16" function="internal">
        <lane id=":m_n_16_0" index="0" disallow="pedestrian" speed="11.11" length="4.03" width="3.25" shape="338.59,523.07 335.05,521.14"/>
    </edge>
    <edge id=":m_n_17" function="internal">
        <lane id=":m_n_17_0" index="0" disallow="pedestrian" speed="8.54" length="17.41" width="3.25" shape="358.84,523.84 353.53,523.07 349.79,519.23 348.38,512.70"/>
    </edge>
    <edge id=":m_n_6" function="internal">
        <lane id=":m_n_6_0" index="0" disallow="pedestrian" speed="7.56" length="14.51" width="3.25" shape="351.62,512.70 352.34,518.35 354.48,521.21 358.05,521.26 359.51,520.46"/>
    </edge>
    <edge id=":m_n_7" function="internal">
        <lane id=":m_n_7_0" index="0" disallow="pedestrian" speed="12.50" length="24.75" width="3.25" shape="351.62,512.70 352.13,519.01 353.25,524.10 354.37,529.64 354.88,537.31"/>
        <lane id=":m_n_7_1" index="1" disallow="pedestrian" speed="12.50" length="24.75" width="3.25" shape="351.62,512.70 351.62,537.31"/>
    </edge>
    <edge id=":m_n_9" function="internal">
        <lane id=":m_n_9_0" index="0" disallow="pedestrian" speed="8.54" length="5.45" width="3.25" shape="351.62,512.70 350.47,518.02"/>
    </edge>
    <edge id=":m_n_18" function="internal">
        <lane id=":m_n_18_0" index="0" disallow="pedestrian" speed="7.56" length="4.03" width="3.25" shape="359.51,520.46 363.04,518.51"/>
    </edge>
    <edge id=":m_n_19" function="internal">
        <lane id=":m_n_19_0" index="0" disallow="pedestrian" speed="8.54" length="18.65" width="3.25" shape="350.47,518.02 350.21,519.23 346.47,523.07 341.16,523.84 335.05,521.14"/>
    </edge>
    <edge id=":m_n_10" function="internal">
        <lane id=":m_n_10_0" index="0" disallow="pedestrian" speed="7.56" length="14.51" width="3.25" shape="336.96,518.51 341.95,521.26 345.52,521.21 347.66,518.35 347.87,516.70"/>
    </edge>
    <edge id=":m_n_11" function="internal">
        <lane id=":m_n_11_0" index="0" disallow="pedestrian" speed="11.11" length="24.08" width="3.25" shape="336.96,518.51 343.48,522.07 350.00,523.25 356.52,522.07 359.50,520.44"/>
    </edge>
    <edge id=":m_n_12" function="internal">
        <lane id=":m_n_12_0" index="0" disallow="pedestrian" speed="12.50" length="3.99" width="3.25" shape="336.96,518.51 340.06,521.02"/>
    </edge>
    <edge id=":m_n_20" function="internal">
        <lane id=":m_n_20_0" index="0" disallow="pedestrian" speed="7.56" length="4.03" width="3.25" shape="347.87,516.70 348.38,512.70"/>
    </edge>
    <edge id=":m_n_21" function="internal">
        <lane id=":m_n_21_0" index="0" disallow="pedestrian" speed="11.11" length="4.03" width="3.25" shape="359.50,520.44 363.04,518.51"/>
    </edge>
    <edge id=":m_n_22" function="internal">
        <lane id=":m_n_22_0" index="0" disallow="pedestrian" speed="12.50" length="20.57" width="3.25" shape="340.06,521.02 343.37,523.69 347.96,528.54 350.71,533.09 351.62,537.31"/>
    </edge>
    <edge id=":m_n_c0" function="crossing" crossingEdges="m_n_o_n o_n_m_n">
        <lane id=":m_n_c0_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="356.50,535.31 343.50,535.31" outlineShape="356.50,537.31 343.50,537.31 343.38,535.55 343.04,533.81 342.87,533.31 357.13,533.31 356.96,533.81 356.62,535.55"/>
    </edge>
    <edge id=":m_n_c1" function="crossing" crossingEdges="m_n_m_e m_e_m_n">
        <lane id=":m_n_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="360.47,518.37 364.29,523.63" outlineShape="362.09,517.20 365.91,522.46 363.93,523.99 362.81,525.00 358.60,519.20 360.23,518.41"/>
    </edge>
    <edge id=":m_n_c2" function="crossing" crossingEdges="m_n_rb_n rb_n_m_n">
        <lane id=":m_n_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="346.75,514.70 353.25,514.70" outlineShape="346.75,512.70 353.25,512.70 353.36,514.91 353.69,516.69 346.31,516.70 346.64,514.91"/>
    </edge>
    <edge id=":m_n_c3" function="crossing" crossingEdges="m_n_m_w m_w_m_n">
        <lane id=":m_n_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="335.71,523.63 339.53,518.37" outlineShape="334.03,522.54 337.97,517.12 339.77,518.41 341.40,519.20 337.19,525.00 336.07,523.99"/>
    </edge>
    <edge id=":m_n_w0" function="walkingarea">
        <lane id=":m_n_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.02" width="4.00" shape="334.09,522.46 332.91,524.07 341.50,537.31 343.50,537.31 343.38,535.55 343.04,533.81 342.45,532.10 341.64,530.42 340.60,528.77 339.32,527.15 337.81,525.55 336.07,523.99"/>
    </edge>
    <edge id=":m_n_w1" function="walkingarea">
        <lane id=":m_n_w1_0" index="0" allow="pedestrian" speed="2.78" length="11.02" width="4.00" shape="356.50,537.31 358.50,537.31 367.09,524.07 365.91,522.46 363.93,523.99 362.19,525.55 360.68,527.15 359.40,528.77 358.36,530.42 357.55,532.10 356.96,533.81 356.62,535.55"/>
    </edge>
    <edge id=":m_n_w2" function="walkingarea">
        <lane id=":m_n_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.26" width="4.00" shape="362.09,517.20 360.91,515.58 355.25,512.70 353.25,512.70 353.36,514.91 353.69,516.69 354.23,518.05 355.00,518.98 355.98,519.48 357.18,519.55 358.60,519.20 360.23,518.41"/>
    </edge>
    <edge id=":m_n_w3" function="walkingarea">
        <lane id=":m_n_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.26" width="4.00" shape="346.75,512.70 344.75,512.70 339.09,515.58 337.91,517.20 339.77,518.41 341.40,519.20 342.82,519.55 344.02,519.48 345.00,518.98 345.77,518.05 346.31,516.69 346.64,514.91"/>
    </edge>
    <edge id=":m_se_0" function="internal">
        <lane id=":m_se_0_0" index="0" disallow="pedestrian" speed="7.56" length="14.51" width="3.25" shape="459.60,221.36 457.18,216.20 454.26,214.15 450.85,215.20 449.70,216.41"/>
    </edge>
    <edge id=":m_se_1" function="internal">
        <lane id=":m_se_1_0" index="0" disallow="pedestrian" speed="11.11" length="24.08" width="3.25" shape="459.60,221.36 456.42,214.65 451.83,209.86 445.86,206.98 442.50,206.55"/>
    </edge>
    <edge id=":m_se_2" function="internal">
        <lane id=":m_se_2_0" index="0" disallow="pedestrian" speed="12.50" length="3.99" width="3.25" shape="459.60,221.36 458.56,217.50"/>
    </edge>
    <edge id=":m_se_13" function="internal">
        <lane id=":m_se_13_0" index="0" disallow="pedestrian" speed="7.56" length="4.03" width="3.25" shape="449.70,216.41 446.94,219.35"/>
    </edge>
    <edge id=":m_se_14" function="internal">
        <lane id=":m_se_14_0" index="0" disallow="pedestrian" speed="11.11" length="4.03" width="3.25" shape="442.50,206.55 438.50,206.03"/>
    </edge>
    <edge id=":m_se_15" function="internal">
        <lane id=":m_se_15_0" index="0" disallow="pedestrian" speed="12.50" length="20.57" width="3.25" shape="458.56,217.50 457.45,213.40 456.60,206.78 457.04,201.49 458.78,197.52"/>
    </edge>
    <edge id=":m_se_3" function="internal">
        <lane id=":m_se_3_0" index="0" disallow="pedestrian" speed="12.50" length="15.76" width="3.25" shape="464.04,201.34 462.01,205.22 461.11,209.68 461.33,214.72 461.75,216.45"/>
    </edge>
    <edge id=":m_se_4" function="internal">
        <lane id=":m_se_4_0" index="0" disallow="pedestrian" speed="12.50" length="24.89" width="3.25" shape="464.04,201.34 459.12,207.26 454.96,211.08 451.07,214.54 446.94,219.35"/>
    </edge>
    <edge id=":m_se_5" function="internal">
        <lane id=":m_se_5_0" index="0" disallow="pedestrian" speed="12.50" length="3.52" width="3.25" shape="461.41,199.43 458.79,201.78"/>
    </edge>
    <edge id=":m_se_16" function="internal">
        <lane id=":m_se_16_0" index="0" disallow="pedestrian" speed="12.50" length="4.01" width="3.25" shape="461.75,216.45 462.69,220.35"/>
    </edge>
    <edge id=":m_se_17" function="internal">
        <lane id=":m_se_17_0" index="0" disallow="pedestrian" speed="12.50" length="21.04" width="3.25" shape="458.79,201.78 458.19,202.32 453.29,204.38 446.73,205.61 438.50,206.03"/>
    </edge>
    <edge id=":m_se_6" function="internal">
        <lane id=":m_se_6_0" index="0" disallow="pedestrian" speed="12.50" length="15.72" width="3.25" shape="438.50,202.78 444.27,202.33 449.14,200.99 453.10,198.75 453.33,198.51"/>
    </edge>
    <edge id=":m_se_7" function="internal">
        <lane id=":m_se_7_0" index="0" disallow="pedestrian" speed="11.11" length="28.19" width="3.25" shape="438.50,202.78 446.94,203.87 453.79,207.17 459.04,212.66 460.96,216.71"/>
    </edge>
    <edge id=":m_se_8" function="internal">
        <lane id=":m_se_8_0" index="0" disallow="pedestrian" speed="8.54" length="6.69" width="3.25" shape="438.50,202.78 445.03,204.19"/>
    </edge>
    <edge id=":m_se_18" function="internal">
        <lane id=":m_se_18_0" index="0" disallow="pedestrian" speed="12.50" length="4.04" width="3.25" shape="453.33,198.51 456.15,195.62"/>
    </edge>
    <edge id=":m_se_19" function="internal">
        <lane id=":m_se_19_0" index="0" disallow="pedestrian" speed="11.11" length="4.03" width="3.25" shape="460.96,216.71 462.69,220.35"/>
    </edge>
    <edge id=":m_se_20" function="internal">
        <lane id=":m_se_20_0" index="0" disallow="pedestrian" speed="8.54" length="17.41" width="3.25" shape="445.03,204.19 448.88,207.93 449.64,213.24 446.94,219.35"/>
    </edge>
    <edge id=":m_se_9" function="internal">
        <lane id=":m_se_9_0" index="0" disallow="pedestrian" speed="7.56" length="14.51" width="3.25" shape="444.32,217.44 447.06,212.45 447.01,208.88 444.15,206.74 442.50,206.53"/>
    </edge>
    <edge id=":m_se_10" function="internal">
        <lane id=":m_se_10_0" index="0" disallow="pedestrian" speed="12.50" length="24.75" width="3.25" shape="444.32,217.44 447.62,212.03 449.70,207.26 452.05,202.13 456.15,195.62"/>
        <lane id=":m_se_10_1" index="1" disallow="pedestrian" speed="12.50" length="24.75" width="3.25" shape="444.32,217.44 458.78,197.52"/>
    </edge>
    <edge id=":m_se_12" function="internal">
        <lane id=":m_se_12_0" index="0" disallow="pedestrian" speed="8.54" length="5.45" width="3.25" shape="444.32,217.44 448.38,213.81"/>
    </edge>
    <edge id=":m_se_21" function="internal">
        <lane id=":m_se_21_0" index="0" disallow="pedestrian" speed="7.56" length="4.03" width="3.25" shape="442.50,206.53 438.50,206.03"/>
    </edge>
    <edge id=":m_se_22" function="internal">
        <lane id=":m_se_22_0" index="0" disallow="pedestrian" speed="8.54" length="18.65" width="3.25" shape="448.38,213.81 449.30,212.99 454.58,212.08 459.33,214.57 462.69,220.35"/>
    </edge>
    <edge id=":m_se_c0" function="crossing" crossingEdges="m_se_m_e m_e_m_se">
        <lane id=":m_se_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="463.62,217.95 457.44,219.96" outlineShape="464.33,219.82 458.06,221.86 457.27,219.79 456.41,218.19 463.23,215.97 463.54,217.45"/>
    </edge>
    <edge id=":m_se_c1" function="crossing" crossingEdges="m_se_o_se o_se_m_se">
        <lane id=":m_se_c1_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="453.66,196.28 464.18,203.92" outlineShape="454.84,194.66 465.36,202.30 464.41,203.80 463.67,205.41 463.52,205.91 451.98,197.53 452.40,197.22 453.71,196.02"/>
    </edge>
    <edge id=":m_se_c2" function="crossing" crossingEdges="m_se_m_sw m_sw_m_se">
        <lane id=":m_se_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="440.50,207.65 440.50,201.15" outlineShape="438.50,207.75 438.50,201.05 441.00,201.07 442.50,200.91 442.50,208.09 440.71,207.76"/>
    </edge>
    <edge id=":m_se_c3" function="crossing" crossingEdges="m_se_rb_se rb_se_m_se">
        <lane id=":m_se_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="449.43,218.69 444.18,214.87" outlineShape="448.26,220.31 443.00,216.49 442.92,216.43 444.21,214.63 445.00,213.00 450.96,217.33 449.65,218.58"/>
    </edge>
    <edge id=":m_se_w0" function="walkingarea">
        <lane id=":m_se_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.26" width="4.00" shape="448.26,220.31 449.88,221.48 456.16,222.48 458.06,221.86 457.27,219.79 456.41,218.19 455.47,217.07 454.45,216.42 453.37,216.25 452.20,216.55 450.96,217.33 449.65,218.58"/>
    </edge>
    <edge id=":m_se_w1" function="walkingarea">
        <lane id=":m_se_w1_0" index="0" allow="pedestrian" speed="2.78" length="11.02" width="4.00" shape="464.24,219.85 466.14,219.23 466.98,203.47 465.36,202.30 464.41,203.80 463.67,205.41 463.14,207.13 462.81,208.97 462.69,210.92 462.77,212.98 463.05,215.16 463.54,217.45"/>
    </edge>
    <edge id=":m_se_w2" function="walkingarea">
        <lane id=":m_se_w2_0" index="0" allow="pedestrian" speed="2.78" length="11.02" width="4.00" shape="454.84,194.66 453.22,193.49 438.50,199.15 438.50,201.15 441.00,201.07 443.32,200.83 445.48,200.43 447.47,199.87 449.28,199.15 450.93,198.27 452.40,197.22 453.71,196.02"/>
    </edge>
    <edge id=":m_se_w3" function="walkingarea">
        <lane id=":m_se_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.26" width="4.00" shape="438.50,207.65 438.50,209.65 441.38,215.31 443.00,216.49 444.21,214.63 445.00,213.00 445.35,211.58 445.28,210.38 444.78,209.40 443.85,208.63 442.50,208.09 440.71,207.76"/>
    </edge>
    <edge id=":m_sw_0" function="internal">
        <lane id=":m_sw_0_0" index="0" disallow="pedestrian" speed="7.56" length="14.51" width="3.25" shape="253.06,219.35 249.15,215.20 245.74,214.15 242.82,216.20 242.11,217.71"/>
    </edge>
    <edge id=":m_sw_1" function="internal">
        <lane id=":m_sw_1_0" index="0" disallow="pedestrian" speed="12.50" length="24.76" width="3.25" shape="253.06,219.35 248.93,214.54 245.04,211.08 240.88,207.26 235.96,201.34"/>
        <lane id=":m_sw_1_1" index="1" disallow="pedestrian" speed="12.50" length="24.76" width="3.25" shape="253.06,219.35 238.59,199.43"/>
    </edge>
    <edge id=":m_sw_3" function="internal">
        <lane id=":m_sw_3_0" index="0" disallow="pedestrian" speed="8.54" length="5.45" width="3.25" shape="253.06,219.35 250.86,214.37"/>
    </edge>
    <edge id=":m_sw_13" function="internal">
        <lane id=":m_sw_13_0" index="0" disallow="pedestrian" speed="7.56" length="4.03" width="3.25" shape="242.11,217.71 240.40,221.36"/>
    </edge>
    <edge id=":m_sw_14" function="internal">
        <lane id=":m_sw_14_0" index="0" disallow="pedestrian" speed="8.54" length="18.65" width="3.25" shape="250.86,214.37 250.36,213.24 251.12,207.93 254.97,204.19 261.50,202.78"/>
    </edge>
    <edge id=":m_sw_4" function="internal">
        <lane id=":m_sw_4_0" index="0" disallow="pedestrian" speed="7.56" length="14.51" width="3.25" shape="261.50,206.03 255.85,206.74 252.99,208.88 252.94,212.45 253.74,213.91"/>
    </edge>
    <edge id=":m_sw_5" function="internal">
        <lane id=":m_sw_5_0" index="0" disallow="pedestrian" speed="11.11" length="24.08" width="3.25" shape="261.50,206.03 254.14,206.98 248.17,209.86 243.58,214.65 242.13,217.71"/>
    </edge>
    <edge id=":m_sw_6" function="internal">
        <lane id=":m_sw_6_0" index="0" disallow="pedestrian" speed="12.50" length="3.99" width="3.25" shape="261.50,206.03 257.52,205.83"/>
    </edge>
    <edge id=":m_sw_15" function="internal">
        <lane id=":m_sw_15_0" index="0" disallow="pedestrian" speed="7.56" length="4.03" width="3.25" shape="253.74,213.91 255.68,217.44"/>
    </edge>
    <edge id=":m_sw_16" function="internal">
        <lane id=":m_sw_16_0" index="0" disallow="pedestrian" speed="11.11" length="4.03" width="3.25" shape="242.13,217.71 240.40,221.36"/>
    </edge>
    <edge id=":m_sw_17" function="internal">
        <lane id=":m_sw_17_0" index="0" disallow="pedestrian" speed="12.50" length="20.57" width="3.25" shape="257.52,205.83 253.27,205.61 246.71,204.38 241.81,202.32 238.59,199.43"/>
    </edge>
    <edge id=":m_sw_7" function="internal">
        <lane id=":m_sw_7_0" index="0" disallow="pedestrian" speed="12.50" length="15.75" width="3.25" shape="243.85,195.62 246.90,198.75 250.86,200.99 255.73,202.33 257.50,202.47"/>
    </edge>
    <edge id=":m_sw_8" function="internal">
        <lane id=":m_sw_8_0" index="0" disallow="pedestrian" speed="12.50" length="24.89" width="3.25" shape="243.85,195.62 247.95,202.13 250.30,207.26 252.38,212.03 255.68,217.44"/>
    </edge>
    <edge id=":m_sw_9" function="internal">
        <lane id=":m_sw_9_0" index="0" disallow="pedestrian" speed="12.50" length="3.52" width="3.25" shape="241.22,197.52 242.63,200.74"/>
    </edge>
    <edge id=":m_sw_18" function="internal">
        <lane id=":m_sw_18_0" index="0" disallow="pedestrian" speed="12.50" length="4.01" width="3.25" shape="257.50,202.47 261.50,202.78"/>
    </edge>
    <edge id=":m_sw_19" function="internal">
        <lane id=":m_sw_19_0" index="0" disallow="pedestrian" speed="12.50" length="21.04" width="3.25" shape="242.63,200.74 242.96,201.49 243.40,206.78 242.55,213.40 240.40,221.36"/>
    </edge>
    <edge id=":m_sw_10" function="internal">
        <lane id=":m_sw_10_0" index="0" disallow="pedestrian" speed="12.50" length="15.73" width="3.25" shape="237.31,220.35 238.67,214.72 238.89,209.68 237.99,205.22 237.84,204.92"/>
    </edge>
    <edge id=":m_sw_11" function="internal">
        <lane id=":m_sw_11_0" index="0" disallow="pedestrian" speed="11.11" length="28.19" width="3.25" shape="237.31,220.35 240.96,212.66 246.21,207.17 253.06,203.87 257.50,203.30"/>
    </edge>
    <edge id=":m_sw_12" function="internal">
        <lane id=":m_sw_12_0" index="0" disallow="pedestrian" speed="8.54" length="6.69" width="3.25" shape="237.31,220.35 240.67,214.57"/>
    </edge>
    <edge id=":m_sw_20" function="internal">
        <lane id=":m_sw_20_0" index="0" disallow="pedestrian" speed="12.50" length="4.04" width="3.25" shape="237.84,204.92 235.96,201.34"/>
    </edge>
    <edge id=":m_sw_21" function="internal">
        <lane id=":m_sw_21_0" index="0" disallow="pedestrian" speed="11.11" length="4.03" width="3.25" shape="257.50,203.30 261.50,202.78"/>
    </edge>
    <edge id=":m_sw_22" function="internal">
        <lane id=":m_sw_22_0" index="0" disallow="pedestrian" speed="8.54" length="17.41" width="3.25" shape="240.67,214.57 245.42,212.08 250.70,212.99 255.68,217.44"/>
    </edge>
    <edge id=":m_sw_c0" function="crossing" crossingEdges="m_sw_rb_sw rb_sw_m_sw">
        <lane id=":m_sw_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="255.82,214.87 250.57,218.69" outlineShape="257.00,216.49 251.74,220.31 251.66,220.37 250.35,218.58 249.04,217.33 255.00,213.00 255.79,214.63"/>
    </edge>
    <edge id=":m_sw_c1" function="crossing" crossingEdges="m_sw_m_se m_se_m_sw">
        <lane id=":m_sw_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="259.50,201.15 259.50,207.65" outlineShape="261.50,201.05 261.50,207.75 259.29,207.76 257.50,208.09 257.50,200.91 259.00,201.07"/>
    </edge>
    <edge id=":m_sw_c2" function="crossing" crossingEdges="m_sw_o_sw o_sw_m_sw">
        <lane id=":m_sw_c2_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="235.82,203.92 246.34,196.28" outlineShape="234.64,202.30 245.16,194.66 246.29,196.02 247.60,197.22 248.02,197.53 236.48,205.91 236.33,205.41 235.59,203.80"/>
    </edge>
    <edge id=":m_sw_c3" function="crossing" crossingEdges="m_sw_m_w m_w_m_sw">
        <lane id=":m_sw_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="242.56,219.96 236.38,217.95" outlineShape="241.94,221.86 235.76,219.85 235.67,219.82 235.76,219.85 236.46,217.45 236.77,215.97 243.59,218.19 242.73,219.79"/>
    </edge>
    <edge id=":m_sw_w0" function="walkingarea">
        <lane id=":m_sw_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.26" width="4.00" shape="241.94,221.86 243.84,222.48 250.12,221.48 251.74,220.31 250.35,218.58 249.04,217.33 247.80,216.55 246.63,216.25 245.55,216.42 244.53,217.07 243.59,218.19 242.73,219.79"/>
    </edge>
    <edge id=":m_sw_w1" function="walkingarea">
        <lane id=":m_sw_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.26" width="4.00" shape="257.00,216.49 258.62,215.31 261.50,209.65 261.50,207.65 259.29,207.76 257.50,208.09 256.15,208.63 255.22,209.40 254.72,210.38 254.65,211.58 255.00,213.00 255.79,214.63"/>
    </edge>
    <edge id=":m_sw_w2" function="walkingarea">
        <lane id=":m_sw_w2_0" index="0" allow="pedestrian" speed="2.78" length="11.02" width="4.00" shape="261.50,201.15 261.50,199.15 246.78,193.49 245.16,194.66 246.29,196.02 247.60,197.22 249.07,198.27 250.72,199.15 252.53,199.87 254.52,200.43 256.68,200.83 259.00,201.07"/>
    </edge>
    <edge id=":m_sw_w3" function="walkingarea">
        <lane id=":m_sw_w3_0" index="0" allow="pedestrian" speed="2.78" length="11.02" width="4.00" shape="234.64,202.30 233.02,203.47 233.86,219.23 235.76,219.85 236.46,217.45 236.95,215.16 237.23,212.98 237.31,210.92 237.19,208.97 236.86,207.13 236.33,205.41 235.59,203.80"/>
    </edge>
    <edge id=":m_w_0" function="internal">
        <lane id=":m_w_0_0" index="0" disallow="pedestrian" speed="12.50" length="15.72" width="3.25" shape="191.84,417.09 186.91,414.05 182.18,412.28 177.66,411.76 177.33,411.82"/>
    </edge>
    <edge id=":m_w_1" function="internal">
        <lane id=":m_w_1_0" index="0" disallow="pedestrian" speed="11.11" length="28.20" width="3.25" shape="191.84,417.09 185.66,411.23 182.06,404.54 181.04,397.01 181.86,392.60"/>
    </edge>
    <edge id=":m_w_2" function="internal">
        <lane id=":m_w_2_0" index="0" disallow="pedestrian" speed="8.54" length="6.69" width="3.25" shape="191.84,417.09 187.39,412.10"/>
    </edge>
    <edge id=":m_w_13" function="internal">
        <lane id=":m_w_13_0" index="0" disallow="pedestrian" speed="12.50" length="4.04" width="3.25" shape="177.33,411.82 173.35,412.50"/>
    </edge>
    <edge id=":m_w_14" function="internal">
        <lane id=":m_w_14_0" index="0" disallow="pedestrian" speed="11.11" length="4.03" width="3.25" shape="181.86,392.60 182.60,388.64"/>
    </edge>
    <edge id=":m_w_15" function="internal">
        <lane id=":m_w_15_0" index="0" disallow="pedestrian" speed="8.54" length="17.41" width="3.25" shape="187.39,412.10 186.48,406.82 188.98,402.07 194.76,398.71"/>
    </edge>
    <edge id=":m_w_3" function="internal">
        <lane id=":m_w_3_0" index="0" disallow="pedestrian" speed="7.56" length="14.51" width="3.25" shape="195.76,401.80 190.60,404.22 188.55,407.14 189.60,410.55 190.81,411.70"/>
    </edge>
    <edge id=":m_w_4" function="internal">
        <lane id=":m_w_4_0" index="0" disallow="pedestrian" speed="12.50" length="24.76" width="3.25" shape="195.76,401.80 189.91,404.23 185.42,406.87 180.50,409.64 173.35,412.50"/>
        <lane id=":m_w_4_1" index="1" disallow="pedestrian" speed="12.50" length="24.76" width="3.25" shape="195.76,401.80 172.34,409.41"/>
    </edge>
    <edge id=":m_w_6" function="internal">
        <lane id=":m_w_6_0" index="0" disallow="pedestrian" speed="8.54" length="5.45" width="3.25" shape="195.76,401.80 190.34,402.35"/>
    </edge>
    <edge id=":m_w_16" function="internal">
        <lane id=":m_w_16_0" index="0" disallow="pedestrian" speed="7.56" length="4.03" width="3.25" shape="190.81,411.70 193.75,414.46"/>
    </edge>
    <edge id=":m_w_17" function="internal">
        <lane id=":m_w_17_0" index="0" disallow="pedestrian" speed="8.54" length="18.65" width="3.25" shape="190.34,402.35 189.11,402.47 184.30,400.10 181.93,395.29 182.60,388.64"/>
    </edge>
    <edge id=":m_w_7" function="internal">
        <lane id=":m_w_7_0" index="0" disallow="pedestrian" speed="7.56" length="14.51" width="3.25" shape="185.70,389.64 184.63,395.24 185.78,398.62 189.16,399.78 190.80,399.46"/>
    </edge>
    <edge id=":m_w_8" function="internal">
        <lane id=":m_w_8_0" index="0" disallow="pedestrian" speed="11.11" length="24.08" width="3.25" shape="185.70,389.64 184.33,396.95 185.22,403.51 188.36,409.35 190.82,411.68"/>
    </edge>
    <edge id=":m_w_9" function="internal">
        <lane id=":m_w_9_0" index="0" disallow="pedestrian" speed="12.50" length="3.99" width="3.25" shape="185.70,389.64 184.27,393.38"/>
    </edge>
    <edge id=":m_w_18" function="internal">
        <lane id=":m_w_18_0" index="0" disallow="pedestrian" speed="7.56" length="4.03" width="3.25" shape="190.80,399.46 194.76,398.71"/>
    </edge>
    <edge id=":m_w_19" function="internal">
        <lane id=":m_w_19_0" index="0" disallow="pedestrian" speed="11.11" length="4.03" width="3.25" shape="190.82,411.68 193.75,414.46"/>
    </edge>
    <edge id=":m_w_20" function="internal">
        <lane id=":m_w_20_0" index="0" disallow="pedestrian" speed="12.50" length="20.57" width="3.25" shape="184.27,393.38 182.76,397.35 179.55,403.21 176.08,407.23 172.34,409.41"/>
    </edge>
    <edge id=":m_w_10" function="internal">
        <lane id=":m_w_10_0" index="0" disallow="pedestrian" speed="12.50" length="15.76" width="3.25" shape="170.33,403.23 174.26,401.29 177.61,398.21 180.39,393.99 181.07,392.35"/>
    </edge>
    <edge id=":m_w_11" function="internal">
        <lane id=":m_w_11_0" index="0" disallow="pedestrian" speed="12.50" length="24.89" width="3.25" shape="170.33,403.23 177.79,401.34 183.41,400.69 188.59,400.18 194.76,398.71"/>
    </edge>
    <edge id=":m_w_12" function="internal">
        <lane id=":m_w_12_0" index="0" disallow="pedestrian" speed="12.50" length="3.52" width="3.25" shape="171.34,406.32 174.84,405.96"/>
    </edge>
    <edge id=":m_w_21" function="internal">
        <lane id=":m_w_21_0" index="0" disallow="pedestrian" speed="12.50" length="4.01" width="3.25" shape="181.07,392.35 182.60,388.64"/>
    </edge>
    <edge id=":m_w_22" function="internal">
        <lane id=":m_w_22_0" index="0" disallow="pedestrian" speed="12.50" length="21.04" width="3.25" shape="174.84,405.96 175.64,405.88 180.82,407.09 186.85,409.95 193.75,414.46"/>
    </edge>
    <edge id=":m_w_c0" function="crossing" crossingEdges="m_w_m_n m_n_m_w">
        <lane id=":m_w_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="193.09,411.97 189.27,417.22" outlineShape="194.71,413.14 190.89,418.40 188.82,417.00 187.51,416.24 191.73,410.44 192.98,411.75"/>
    </edge>
    <edge id=":m_w_c1" function="crossing" crossingEdges="m_w_rb_w rb_w_m_w">
        <lane id=":m_w_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="192.35,397.78 194.36,403.96" outlineShape="194.25,397.16 196.26,403.34 194.19,404.13 192.59,404.99 190.31,397.98 192.11,397.74"/>
    </edge>
    <edge id=":m_w_c2" function="crossing" crossingEdges="m_w_m_sw m_sw_m_w">
        <lane id=":m_w_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="180.44,390.04 186.62,392.05" outlineShape="181.06,388.14 187.24,390.15 186.66,392.29 186.42,394.08 179.60,391.87 180.21,390.49"/>
    </edge>
    <edge id=":m_w_c3" function="crossing" crossingEdges="m_w_o_w o_w_m_w">
        <lane id=":m_w_c3_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="175.75,413.43 171.73,401.06" outlineShape="173.85,414.04 169.83,401.68 171.48,401.02 173.02,400.16 173.44,399.84 177.85,413.41 177.33,413.40 175.57,413.61"/>
    </edge>
    <edge id=":m_w_w0" function="walkingarea">
        <lane id=":m_w_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.02" width="4.00" shape="173.85,414.04 174.47,415.95 189.71,420.02 190.89,418.40 188.82,417.00 186.79,415.82 184.81,414.88 182.88,414.16 180.98,413.68 179.13,413.43 177.33,413.40 175.57,413.61"/>
    </edge>
    <edge id=":m_w_w1" function="walkingarea">
        <lane id=":m_w_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.26" width="4.00" shape="194.71,413.14 195.88,411.52 196.88,405.24 196.26,403.34 194.19,404.13 192.59,404.99 191.47,405.93 190.82,406.95 190.65,408.03 190.95,409.20 191.73,410.44 192.98,411.75"/>
    </edge>
    <edge id=":m_w_w2" function="walkingarea">
        <lane id=":m_w_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.26" width="4.00" shape="194.25,397.16 193.64,395.26 189.14,390.76 187.24,390.15 186.66,392.29 186.42,394.08 186.52,395.54 186.96,396.66 187.74,397.44 188.86,397.88 190.32,397.98 192.11,397.74"/>
    </edge>
    <edge id=":m_w_w3" function="walkingarea">
        <lane id=":m_w_w3_0" index="0" allow="pedestrian" speed="2.78" length="11.03" width="4.00" shape="181.06,388.14 179.16,387.52 169.21,399.78 169.83,401.68 171.48,401.02 173.02,400.16 174.47,399.07 175.82,397.78 177.07,396.28 178.21,394.56 179.26,392.63 180.21,390.49"/>
    </edge>
    <edge id=":o_e_0" function="internal">
        <lane id=":o_e_0_0" index="0" disallow="pedestrian" speed="13.89" length="31.11" width="3.25" shape="688.88,443.79 686.78,451.17 684.43,458.70 681.91,466.16 679.27,473.37"/>
    </edge>
    <edge id=":o_e_1" function="internal">
        <lane id=":o_e_1_0" index="0" disallow="pedestrian" speed="10.32" length="6.86" width="3.25" shape="688.88,443.79 686.31,450.16"/>
    </edge>
    <edge id=":o_e_6" function="internal">
        <lane id=":o_e_6_0" index="0" disallow="pedestrian" speed="10.32" length="18.39" width="3.25" shape="686.31,450.16 686.06,450.78 682.07,455.12 676.92,456.83 670.60,455.91"/>
    </edge>
    <edge id=":o_e_2" function="internal">
        <lane id=":o_e_2_0" index="0" disallow="pedestrian" speed="8.60" length="17.17" width="3.25" shape="672.61,449.73 677.33,450.56 681.10,449.69 683.92,447.11 685.78,442.81"/>
    </edge>
    <edge id=":o_e_3" function="internal">
        <lane id=":o_e_3_0" index="0" disallow="pedestrian" speed="10.33" length="25.24" width="3.25" shape="671.60,452.82 677.25,455.78 680.41,460.20 681.08,466.06 679.27,473.37"/>
    </edge>
    <edge id=":o_e_4" function="internal">
        <lane id=":o_e_4_0" index="0" disallow="pedestrian" speed="8.60" length="13.12" width="3.25" shape="676.18,472.34 677.19,467.77 676.43,464.02 673.90,461.10 673.22,460.77"/>
    </edge>
    <edge id=":o_e_5" function="internal">
        <lane id=":o_e_5_0" index="0" disallow="pedestrian" speed="13.89" length="31.06" width="3.25" shape="676.18,472.34 678.82,465.14 681.34,457.69 683.69,450.19 685.78,442.81"/>
    </edge>
    <edge id=":o_e_7" function="internal">
        <lane id=":o_e_7_0" index="0" disallow="pedestrian" speed="8.60" length="4.04" width="3.25" shape="673.22,460.77 669.59,459.00"/>
    </edge>
    <edge id=":o_e_c0" function="crossing" crossingEdges="o_e_o_se o_se_o_e">
        <lane id=":o_e_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="683.69,444.32 689.93,446.15" outlineShape="684.26,442.40 690.49,444.23 689.42,448.08 682.55,446.07 684.26,442.40 684.24,442.28 682.31,441.76 673.73,446.28 673.11,448.18 674.98,448.67 676.69,448.88 678.24,448.81 679.64,448.45 680.87,447.80 681.94,446.87 682.55,446.07"/>
    </edge>
    <edge id=":o_e_c1" function="crossing" crossingEdges="o_e_m_e m_e_o_e">
        <lane id=":o_e_c1_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="670.99,461.16 675.01,448.80" outlineShape="669.09,460.54 673.11,448.18 674.98,448.67 676.69,448.88 677.10,448.86 672.71,462.34 672.39,462.08 670.89,461.24"/>
    </edge>
    <edge id=":o_e_c2" function="crossing" crossingEdges="o_e_o_n o_n_o_e">
        <lane id=":o_e_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="681.50,472.08 675.37,469.89" outlineShape="680.92,473.99 674.61,471.74 675.22,469.97 675.49,468.31 675.48,467.80 682.21,470.21"/>
    </edge>
    <edge id=":o_e_w0" function="walkingarea">
        <lane id=":o_e_w0_0" index="0" allow="pedestrian" speed="2.78" length="20.18" width="4.00" shape="680.82,473.96 680.82,473.84 682.69,474.55 692.35,444.85 690.42,444.33 690.49,444.23 689.23,448.73 688.23,452.37 687.37,455.39 686.58,458.02 685.77,460.51 684.86,463.10 683.78,466.04 682.45,469.58"/>
    </edge>
    <edge id=":o_e_w1" function="walkingarea">
        <lane id=":o_e_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.81" width="4.00" shape="684.26,442.40 684.24,442.28 682.31,441.76 673.73,446.28 673.11,448.18 674.98,448.67 676.69,448.88 678.24,448.81 679.64,448.45 680.87,447.80 681.94,446.87 682.86,445.66 683.62,444.17"/>
    </edge>
    <edge id=":o_e_w2" function="walkingarea">
        <lane id=":o_e_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.81" width="4.00" shape="669.09,460.54 668.47,462.44 672.75,471.15 674.62,471.86 674.70,471.77 675.22,469.97 675.49,468.31 675.46,466.79 675.14,465.41 674.52,464.17 673.60,463.06 672.39,462.08 670.89,461.24"/>
    </edge>
    <edge id=":o_n_0" function="internal">
        <lane id=":o_n_0_0" index="0" disallow="pedestrian" speed="13.89" length="31.11" width="3.25" shape="365.55,701.28 357.88,701.56 350.00,701.65 342.12,701.56 334.45,701.28"/>
    </edge>
    <edge id=":o_n_1" function="internal">
        <lane id=":o_n_1_0" index="0" disallow="pedestrian" speed="10.33" length="6.84" width="3.25" shape="365.55,701.28 358.72,700.80"/>
    </edge>
    <edge id=":o_n_6" function="internal">
        <lane id=":o_n_6_0" index="0" disallow="pedestrian" speed="10.33" length="18.40" width="3.25" shape="358.72,700.80 358.04,700.75 352.67,698.30 349.45,693.93 348.38,687.64"/>
    </edge>
    <edge id=":o_n_2" function="internal">
        <lane id=":o_n_2_0" index="0" disallow="pedestrian" speed="8.60" length="17.16" width="3.25" shape="354.88,687.64 355.54,692.38 357.54,695.70 360.87,697.58 365.52,698.03"/>
    </edge>
    <edge id=":o_n_3" function="internal">
        <lane id=":o_n_3_0" index="0" disallow="pedestrian" speed="10.33" length="25.24" width="3.25" shape="351.62,687.64 350.55,693.93 347.33,698.30 341.96,700.75 334.45,701.28"/>
    </edge>
    <edge id=":o_n_4" function="internal">
        <lane id=":o_n_4_0" index="0" disallow="pedestrian" speed="8.60" length="13.12" width="3.25" shape="334.48,698.03 339.13,697.58 342.46,695.70 344.46,692.38 344.56,691.64"/>
    </edge>
    <edge id=":o_n_5" function="internal">
        <lane id=":o_n_5_0" index="0" disallow="pedestrian" speed="13.89" length="31.06" width="3.25" shape="334.48,698.03 342.14,698.31 350.00,698.40 357.86,698.31 365.52,698.03"/>
    </edge>
    <edge id=":o_n_7" function="internal">
        <lane id=":o_n_7_0" index="0" disallow="pedestrian" speed="8.60" length="4.04" width="3.25" shape="344.56,691.64 345.12,687.64"/>
    </edge>
    <edge id=":o_n_c0" function="crossing" crossingEdges="o_n_o_e o_e_o_n">
        <lane id=":o_n_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="363.45,696.50 363.63,703.00" outlineShape="365.45,696.45 365.63,702.94 361.64,703.11 361.43,695.96 361.91,696.13 363.57,696.38"/>
    </edge>
    <edge id=":o_n_c1" function="crossing" crossingEdges="o_n_m_n m_n_o_n">
        <lane id=":o_n_c1_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="343.50,689.64 356.50,689.64" outlineShape="343.50,687.64 356.50,687.64 356.61,689.57 356.94,691.26 357.09,691.64 342.91,691.64 343.06,691.26 343.39,689.57"/>
    </edge>
    <edge id=":o_n_c2" function="crossing" crossingEdges="o_n_o_w o_w_o_n">
        <lane id=":o_n_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="336.37,703.00 336.55,696.50" outlineShape="334.37,702.94 334.55,696.45 336.43,696.38 338.09,696.13 338.57,695.96 338.36,703.11"/>
    </edge>
    <edge id=":o_n_w0" function="walkingarea">
        <lane id=":o_n_w0_0" index="0" allow="pedestrian" speed="2.78" length="20.19" width="4.00" shape="334.37,702.94 334.48,702.91 334.38,704.90 365.62,704.90 365.52,702.91 365.63,702.94 360.96,703.13 357.19,703.31 354.06,703.42 351.31,703.48 348.69,703.48 345.94,703.42 342.81,703.31 339.04,703.13"/>
    </edge>
    <edge id=":o_n_w1" function="walkingarea">
        <lane id=":o_n_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.81" width="4.00" shape="365.45,696.45 365.55,696.40 365.45,694.40 358.50,687.64 356.50,687.64 356.61,689.57 356.94,691.26 357.49,692.71 358.27,693.92 359.26,694.89 360.47,695.63 361.91,696.13 363.57,696.38"/>
    </edge>
    <edge id=":o_n_w2" function="walkingarea">
        <lane id=":o_n_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.81" width="4.00" shape="343.50,687.64 341.50,687.64 334.55,694.40 334.45,696.40 334.55,696.45 336.43,696.38 338.09,696.13 339.53,695.63 340.74,694.89 341.73,693.92 342.51,692.71 343.06,691.26 343.39,689.57"/>
    </edge>
    <edge id=":o_se_0" function="internal">
        <lane id=":o_se_0_0" index="0" disallow="pedestrian" speed="8.59" length="13.12" width="3.25" shape="567.09,77.54 563.06,75.16 559.26,74.72 555.70,76.23 555.18,76.78"/>
    </edge>
    <edge id=":o_se_1" function="internal">
        <lane id=":o_se_1_0" index="0" disallow="pedestrian" speed="13.89" length="31.06" width="3.25" shape="567.09,77.54 561.06,72.80 554.75,68.10 548.33,63.56 541.97,59.29"/>
    </edge>
    <edge id=":o_se_6" function="internal">
        <lane id=":o_se_6_0" index="0" disallow="pedestrian" speed="8.59" length="4.04" width="3.25" shape="555.18,76.78 552.37,79.68"/>
    </edge>
    <edge id=":o_se_2" function="internal">
        <lane id=":o_se_2_0" index="0" disallow="pedestrian" speed="13.89" length="31.11" width="3.25" shape="543.86,56.64 550.23,60.92 556.66,65.47 562.98,70.18 569.02,74.92"/>
    </edge>
    <edge id=":o_se_3" function="internal">
        <lane id=":o_se_3_0" index="0" disallow="pedestrian" speed="10.32" length="6.85" width="3.25" shape="543.86,56.64 549.10,61.04"/>
    </edge>
    <edge id=":o_se_7" function="internal">
        <lane id=":o_se_7_0" index="0" disallow="pedestrian" speed="10.32" length="18.40" width="3.25" shape="549.10,61.04 549.63,61.48 552.53,66.62 552.57,72.05 549.74,77.77"/>
    </edge>
    <edge id=":o_se_4" function="internal">
        <lane id=":o_se_4_0" index="0" disallow="pedestrian" speed="8.60" length="17.17" width="3.25" shape="544.48,73.95 546.73,69.72 547.06,65.87 545.48,62.39 541.97,59.29"/>
    </edge>
    <edge id=":o_se_5" function="internal">
        <lane id=":o_se_5_0" index="0" disallow="pedestrian" speed="10.32" length="25.24" width="3.25" shape="547.11,75.86 551.68,71.40 556.85,69.75 562.63,70.93 569.02,74.92"/>
    </edge>
    <edge id=":o_se_c0" function="crossing" crossingEdges="o_se_o_e o_e_o_se">
        <lane id=":o_se_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="568.48,72.40 564.51,77.54" outlineShape="570.13,73.54 566.03,78.84 564.54,77.71 563.05,76.95 562.56,76.80 566.93,71.14"/>
    </edge>
    <edge id=":o_se_c1" function="crossing" crossingEdges="o_se_o_sw o_sw_o_se">
        <lane id=":o_se_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="542.76,61.74 546.42,56.37" outlineShape="541.11,60.62 544.77,55.25 548.10,57.46 544.07,63.37 543.78,62.95 542.59,61.77"/>
    </edge>
    <edge id=":o_se_c2" function="crossing" crossingEdges="o_se_m_se m_se_o_se">
        <lane id=":o_se_c2_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="554.86,79.02 544.34,71.38" outlineShape="553.69,80.64 543.17,73.00 544.21,71.37 544.94,69.81 545.04,69.42 556.51,77.74 556.17,77.97 554.91,79.14"/>
    </edge>
    <edge id=":o_se_w0" function="walkingarea">
        <lane id=":o_se_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.81" width="4.00" shape="553.69,80.64 555.30,81.81 564.90,80.43 566.16,78.87 566.09,78.77 564.54,77.71 563.05,76.95 561.60,76.51 560.18,76.39 558.81,76.59 557.47,77.12 556.17,77.97 554.91,79.14"/>
    </edge>
    <edge id=":o_se_w1" function="walkingarea">
        <lane id=":o_se_w1_0" index="0" allow="pedestrian" speed="2.78" length="20.18" width="4.00" shape="570.06,73.62 569.95,73.58 571.20,72.02 545.93,53.67 544.84,55.34 544.77,55.25 548.66,57.84 551.82,59.91 554.42,61.66 556.68,63.22 558.80,64.76 560.99,66.42 563.45,68.36 566.40,70.72"/>
    </edge>
    <edge id=":o_se_w2" function="walkingarea">
        <lane id=":o_se_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.81" width="4.00" shape="541.11,60.62 540.99,60.59 539.90,62.27 541.55,71.82 543.17,73.00 544.21,71.37 544.94,69.81 545.34,68.31 545.43,66.88 545.20,65.50 544.65,64.20 543.78,62.95 542.59,61.77"/>
    </edge>
    <edge id=":o_sw_0" function="internal">
        <lane id=":o_sw_0_0" index="0" disallow="pedestrian" speed="8.59" length="17.16" width="3.25" shape="147.63,79.68 144.30,76.23 140.74,74.72 136.94,75.16 132.91,77.54"/>
    </edge>
    <edge id=":o_sw_1" function="internal">
        <lane id=":o_sw_1_0" index="0" disallow="pedestrian" speed="10.33" length="25.25" width="3.25" shape="150.26,77.77 147.43,72.05 147.47,66.62 150.37,61.48 156.14,56.64"/>
    </edge>
    <edge id=":o_sw_2" function="internal">
        <lane id=":o_sw_2_0" index="0" disallow="pedestrian" speed="8.60" length="13.13" width="3.25" shape="158.03,59.29 154.52,62.39 152.94,65.87 153.27,69.72 153.62,70.39"/>
    </edge>
    <edge id=":o_sw_3" function="internal">
        <lane id=":o_sw_3_0" index="0" disallow="pedestrian" speed="13.89" length="31.06" width="3.25" shape="158.03,59.29 151.67,63.56 145.25,68.10 138.94,72.80 132.91,77.54"/>
    </edge>
    <edge id=":o_sw_6" function="internal">
        <lane id=":o_sw_6_0" index="0" disallow="pedestrian" speed="8.60" length="4.04" width="3.25" shape="153.62,70.39 155.52,73.95"/>
    </edge>
    <edge id=":o_sw_4" function="internal">
        <lane id=":o_sw_4_0" index="0" disallow="pedestrian" speed="13.89" length="31.11" width="3.25" shape="130.98,74.92 137.02,70.18 143.34,65.47 149.77,60.92 156.14,56.64"/>
    </edge>
    <edge id=":o_sw_5" function="internal">
        <lane id=":o_sw_5_0" index="0" disallow="pedestrian" speed="10.32" length="6.85" width="3.25" shape="130.98,74.92 136.79,71.29"/>
    </edge>
    <edge id=":o_sw_7" function="internal">
        <lane id=":o_sw_7_0" index="0" disallow="pedestrian" speed="10.32" length="18.39" width="3.25" shape="136.79,71.29 137.37,70.93 143.15,69.75 148.32,71.40 152.89,75.86"/>
    </edge>
    <edge id=":o_sw_c0" function="crossing" crossingEdges="o_sw_m_sw m_sw_o_sw">
        <lane id=":o_sw_c0_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="155.66,71.38 145.14,79.02" outlineShape="156.83,73.00 146.31,80.64 145.09,79.14 143.83,77.97 143.49,77.74 154.96,69.42 155.06,69.81 155.79,71.37"/>
    </edge>
    <edge id=":o_sw_c1" function="crossing" crossingEdges="o_sw_o_se o_se_o_sw">
        <lane id=":o_sw_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="153.58,56.37 157.24,61.74" outlineShape="155.23,55.25 158.89,60.62 157.41,61.77 156.22,62.95 155.93,63.37 151.90,57.46"/>
    </edge>
    <edge id=":o_sw_c2" function="crossing" crossingEdges="o_sw_o_w o_w_o_sw">
        <lane id=":o_sw_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="135.49,77.54 131.52,72.40" outlineShape="133.97,78.84 129.87,73.54 133.07,71.14 137.44,76.80 133.91,78.77 133.84,78.87 135.10,80.43 144.70,81.81 146.31,80.64 145.09,79.14 143.83,77.97 142.53,77.12 141.19,76.59 139.82,76.39 138.40,76.51 137.44,76.80"/>
    </edge>
    <edge id=":o_sw_w0" function="walkingarea">
        <lane id=":o_sw_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.81" width="4.00" shape="133.91,78.77 133.84,78.87 135.10,80.43 144.70,81.81 146.31,80.64 145.09,79.14 143.83,77.97 142.53,77.12 141.19,76.59 139.82,76.39 138.40,76.51 136.95,76.95 135.46,77.71"/>
    </edge>
    <edge id=":o_sw_w1" function="walkingarea">
        <lane id=":o_sw_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.81" width="4.00" shape="156.83,73.00 158.45,71.82 160.10,62.27 159.01,60.59 158.89,60.62 157.41,61.77 156.22,62.95 155.35,64.20 154.80,65.50 154.57,66.88 154.66,68.31 155.06,69.81 155.79,71.37"/>
    </edge>
    <edge id=":o_sw_w2" function="walkingarea">
        <lane id=":o_sw_w2_0" index="0" allow="pedestrian" speed="2.78" length="20.18" width="4.00" shape="155.23,55.25 155.16,55.34 154.07,53.67 128.80,72.02 130.05,73.58 129.94,73.62 133.60,70.72 136.55,68.36 139.01,66.42 141.20,64.76 143.32,63.22 145.58,61.65 148.18,59.91 151.34,57.84"/>
    </edge>
    <edge id=":o_w_0" function="internal">
        <lane id=":o_w_0_0" index="0" disallow="pedestrian" speed="13.89" length="31.11" width="3.25" shape="20.73,473.37 18.09,466.16 15.57,458.70 13.22,451.17 11.12,443.79"/>
    </edge>
    <edge id=":o_w_1" function="internal">
        <lane id=":o_w_1_0" index="0" disallow="pedestrian" speed="10.33" length="6.82" width="3.25" shape="20.73,473.37 19.09,466.75"/>
    </edge>
    <edge id=":o_w_6" function="internal">
        <lane id=":o_w_6_0" index="0" disallow="pedestrian" speed="10.33" length="18.42" width="3.25" shape="19.09,466.75 18.92,466.06 19.59,460.20 22.75,455.78 28.40,452.82"/>
    </edge>
    <edge id=":o_w_2" function="internal">
        <lane id=":o_w_2_0" index="0" disallow="pedestrian" speed="8.60" length="17.16" width="3.25" shape="30.41,459.00 26.10,461.10 23.57,464.02 22.81,467.77 23.82,472.34"/>
    </edge>
    <edge id=":o_w_3" function="internal">
        <lane id=":o_w_3_0" index="0" disallow="pedestrian" speed="10.32" length="25.25" width="3.25" shape="29.40,455.91 23.08,456.83 17.93,455.12 13.94,450.78 11.12,443.79"/>
    </edge>
    <edge id=":o_w_4" function="internal">
        <lane id=":o_w_4_0" index="0" disallow="pedestrian" speed="8.60" length="13.13" width="3.25" shape="14.22,442.81 16.08,447.11 18.90,449.69 22.67,450.56 23.41,450.43"/>
    </edge>
    <edge id=":o_w_5" function="internal">
        <lane id=":o_w_5_0" index="0" disallow="pedestrian" speed="13.89" length="31.06" width="3.25" shape="14.22,442.81 16.31,450.18 18.66,457.69 21.18,465.14 23.82,472.34"/>
    </edge>
    <edge id=":o_w_7" function="internal">
        <lane id=":o_w_7_0" index="0" disallow="pedestrian" speed="8.60" length="4.04" width="3.25" shape="23.41,450.43 27.39,449.73"/>
    </edge>
    <edge id=":o_w_c0" function="crossing" crossingEdges="o_w_o_n o_n_o_w">
        <lane id=":o_w_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="24.63,469.89 18.50,472.08" outlineShape="25.30,471.77 19.17,473.96 17.79,470.21 24.52,467.80 24.51,468.31 24.78,469.97"/>
    </edge>
    <edge id=":o_w_c1" function="crossing" crossingEdges="o_w_m_w m_w_o_w">
        <lane id=":o_w_c1_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="24.99,448.80 29.01,461.16" outlineShape="26.89,448.18 30.91,460.54 29.11,461.24 27.61,462.08 27.29,462.34 22.90,448.86 23.31,448.88 25.02,448.67"/>
    </edge>
    <edge id=":o_w_c2" function="crossing" crossingEdges="o_w_o_sw o_sw_o_w">
        <lane id=":o_w_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="10.07,446.15 16.31,444.32" outlineShape="9.50,444.23 15.74,442.40 16.38,444.17 17.14,445.66 17.45,446.07 10.58,448.08"/>
    </edge>
    <edge id=":o_w_w0" function="walkingarea">
        <lane id=":o_w_w0_0" index="0" allow="pedestrian" speed="2.78" length="20.18" width="4.00" shape="9.50,444.23 9.58,444.33 7.65,444.85 17.31,474.55 19.18,473.84 19.17,473.96 17.55,469.57 16.22,466.04 15.14,463.10 14.23,460.51 13.42,458.02 12.62,455.39 11.77,452.37 10.77,448.73"/>
    </edge>
    <edge id=":o_w_w1" function="walkingarea">
        <lane id=":o_w_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.81" width="4.00" shape="25.30,471.77 25.38,471.86 27.25,471.15 31.53,462.44 30.91,460.54 29.11,461.24 27.61,462.08 26.40,463.06 25.48,464.17 24.86,465.41 24.54,466.79 24.51,468.31 24.78,469.97"/>
    </edge>
    <edge id=":o_w_w2" function="walkingarea">
        <lane id=":o_w_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.81" width="4.00" shape="26.89,448.18 26.27,446.28 17.69,441.76 15.76,442.28 15.74,442.40 16.38,444.17 17.14,445.66 18.06,446.87 19.13,447.80 20.36,448.45 21.76,448.81 23.31,448.88 25.02,448.67"/>
    </edge>
    <edge id=":rb_e_0" function="internal">
        <lane id=":rb_e_0_0" index="0" disallow="pedestrian" speed="9.72" length="16.89" width="4.00" shape="382.95,362.38 379.34,361.85 375.60,362.54 371.73,364.47 367.72,367.64"/>
    </edge>
    <edge id=":rb_e_1" function="internal">
        <lane id=":rb_e_1_0" index="0" disallow="pedestrian" speed="9.72" length="12.80" width="3.25" shape="374.69,346.09 376.07,351.00 378.08,354.83 380.40,357.28"/>
    </edge>
    <edge id=":rb_e_2" function="internal">
        <lane id=":rb_e_2_0" index="0" disallow="pedestrian" speed="8.33" length="23.71" width="4.00" shape="374.69,346.09 375.20,352.22 374.20,357.85 371.71,362.99 367.72,367.64"/>
    </edge>
    <edge id=":rb_e_3" function="internal">
        <lane id=":rb_e_3_0" index="0" disallow="pedestrian" speed="9.72" length="4.10" width="3.25" shape="380.40,357.28 380.70,357.60 383.95,359.29"/>
    </edge>
    <edge id=":rb_e_c0" function="crossing" crossingEdges="rb_e_m_e m_e_rb_e">
        <lane id=":rb_e_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="382.55,357.13 380.55,363.31" outlineShape="384.46,357.75 382.45,363.93 381.14,363.62 379.79,363.53 378.40,363.67 380.97,355.52 382.06,356.50 383.21,357.22"/>
    </edge>
    <edge id=":rb_e_w0" function="walkingarea">
        <lane id=":rb_e_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.53" width="4.00" shape="369.98,368.14 371.45,369.50 381.83,365.83 382.45,363.93 381.14,363.62 379.79,363.53 378.40,363.67 376.96,364.02 375.47,364.60 373.94,365.39 372.37,366.41 370.75,367.65"/>
    </edge>
    <edge id=":rb_e_w1" function="walkingarea">
        <lane id=":rb_e_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.54" width="4.00" shape="384.46,357.75 385.07,355.84 378.80,346.77 376.81,347.00 377.14,347.86 377.73,349.81 378.41,351.55 379.18,353.10 380.05,354.43 381.01,355.57 382.06,356.50 383.21,357.22"/>
    </edge>
    <edge id=":rb_n_0" function="internal">
        <lane id=":rb_n_0_0" index="0" disallow="pedestrian" speed="9.72" length="16.86" width="4.00" shape="348.38,385.14 347.77,381.56 345.95,378.22 342.92,375.13 338.68,372.30"/>
    </edge>
    <edge id=":rb_n_1" function="internal">
        <lane id=":rb_n_1_0" index="0" disallow="pedestrian" speed="9.72" length="12.76" width="3.25" shape="361.32,372.30 357.08,375.13 354.05,378.22 352.46,381.14"/>
    </edge>
    <edge id=":rb_n_2" function="internal">
        <lane id=":rb_n_2_0" index="0" disallow="pedestrian" speed="8.33" length="23.70" width="4.00" shape="361.32,372.30 355.66,374.67 350.00,375.46 344.34,374.67 338.68,372.30"/>
    </edge>
    <edge id=":rb_n_3" function="internal">
        <lane id=":rb_n_3_0" index="0" disallow="pedestrian" speed="9.72" length="4.11" width="3.25" shape="352.46,381.14 352.23,381.56 351.62,385.14"/>
    </edge>
    <edge id=":rb_n_c0" function="crossing" crossingEdges="rb_n_m_n m_n_rb_n">
        <lane id=":rb_n_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="353.25,383.14 346.75,383.14" outlineShape="353.25,385.14 346.75,385.14 346.64,383.81 346.30,382.51 345.75,381.22 354.30,381.14 353.70,382.51 353.36,383.81"/>
    </edge>
    <edge id=":rb_n_w0" function="walkingarea">
        <lane id=":rb_n_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.52" width="4.00" shape="338.90,374.60 338.06,376.41 344.75,385.14 346.75,385.14 346.64,383.81 346.30,382.51 345.75,381.22 344.96,379.97 343.96,378.73 342.73,377.52 341.28,376.34 339.61,375.18"/>
    </edge>
    <edge id=":rb_n_w1" function="walkingarea">
        <lane id=":rb_n_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.52" width="4.00" shape="353.25,385.14 355.25,385.14 361.94,376.41 361.10,374.60 360.39,375.18 358.72,376.34 357.27,377.52 356.04,378.73 355.04,379.97 354.25,381.22 353.70,382.51 353.36,383.81"/>
    </edge>
    <edge id=":rb_se_0" function="internal">
        <lane id=":rb_se_0_0" index="0" disallow="pedestrian" speed="9.72" length="16.92" width="4.00" shape="372.00,322.51 370.38,325.78 369.88,329.56 370.52,333.85 372.28,338.65"/>
    </edge>
    <edge id=":rb_se_1" function="internal">
        <lane id=":rb_se_1_0" index="0" disallow="pedestrian" speed="9.72" length="12.80" width="3.25" shape="353.94,325.32 359.05,325.52 363.32,324.80 366.36,323.35"/>
    </edge>
    <edge id=":rb_se_2" function="internal">
        <lane id=":rb_se_2_0" index="0" disallow="pedestrian" speed="8.33" length="23.75" width="4.00" shape="353.94,325.32 359.93,326.73 364.98,329.42 369.10,333.40 372.28,338.65"/>
    </edge>
    <edge id=":rb_se_3" function="internal">
        <lane id=":rb_se_3_0" index="0" disallow="pedestrian" speed="9.72" length="4.11" width="3.25" shape="366.36,323.35 366.77,323.16 369.37,320.60"/>
    </edge>
    <edge id=":rb_se_c0" function="crossing" crossingEdges="rb_se_m_se m_se_rb_se">
        <lane id=":rb_se_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="366.88,321.26 372.14,325.08" outlineShape="368.06,319.65 373.32,323.47 373.40,323.53 373.32,323.47 372.62,324.61 372.12,325.87 371.82,327.24 364.86,322.27 366.14,321.53 367.18,320.66"/>
    </edge>
    <edge id=":rb_se_w0" function="walkingarea">
        <lane id=":rb_se_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.55" width="4.00" shape="373.46,336.66 375.20,335.68 374.94,324.64 373.32,323.47 372.62,324.61 372.12,325.87 371.82,327.24 371.71,328.73 371.80,330.32 372.08,332.03 372.56,333.85 373.23,335.78"/>
    </edge>
    <edge id=":rb_se_w1" function="walkingarea">
        <lane id=":rb_se_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.55" width="4.00" shape="368.06,319.65 366.44,318.47 355.86,321.62 355.48,323.58 356.39,323.53 358.43,323.57 360.30,323.47 362.01,323.21 363.55,322.80 364.93,322.24 366.14,321.53 367.18,320.66"/>
    </edge>
    <edge id=":rb_sw_0" function="internal">
        <lane id=":rb_sw_0_0" index="0" disallow="pedestrian" speed="9.72" length="16.91" width="4.00" shape="330.63,320.60 333.23,323.16 336.68,324.80 340.95,325.52 346.06,325.32"/>
    </edge>
    <edge id=":rb_sw_1" function="internal">
        <lane id=":rb_sw_1_0" index="0" disallow="pedestrian" speed="9.72" length="12.81" width="3.25" shape="327.72,338.65 329.48,333.85 330.12,329.56 329.68,326.23"/>
    </edge>
    <edge id=":rb_sw_2" function="internal">
        <lane id=":rb_sw_2_0" index="0" disallow="pedestrian" speed="8.33" length="23.75" width="4.00" shape="327.72,338.65 330.90,333.40 335.02,329.42 340.07,326.73 346.06,325.32"/>
    </edge>
    <edge id=":rb_sw_3" function="internal">
        <lane id=":rb_sw_3_0" index="0" disallow="pedestrian" speed="9.72" length="4.11" width="3.25" shape="329.68,326.23 329.62,325.78 328.00,322.51"/>
    </edge>
    <edge id=":rb_sw_c0" function="crossing" crossingEdges="rb_sw_m_sw m_sw_rb_sw">
        <lane id=":rb_sw_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="327.86,325.08 333.12,321.26" outlineShape="326.60,323.53 331.94,319.65 332.82,320.66 333.86,321.53 335.07,322.24 328.19,327.32 327.88,325.87 327.38,324.61"/>
    </edge>
    <edge id=":rb_sw_w0" function="walkingarea">
        <lane id=":rb_sw_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.55" width="4.00" shape="344.52,323.58 344.14,321.62 333.56,318.47 331.94,319.65 332.82,320.66 333.86,321.53 335.07,322.24 336.45,322.80 337.99,323.21 339.70,323.47 341.57,323.57 343.61,323.53"/>
    </edge>
    <edge id=":rb_sw_w1" function="walkingarea">
        <lane id=":rb_sw_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.55" width="4.00" shape="326.68,323.47 325.06,324.64 324.80,335.68 326.54,336.66 326.77,335.78 327.44,333.85 327.92,332.03 328.20,330.32 328.29,328.73 328.18,327.24 327.88,325.87 327.38,324.61"/>
    </edge>
    <edge id=":rb_w_0" function="internal">
        <lane id=":rb_w_0_0" index="0" disallow="pedestrian" speed="9.72" length="12.78" width="3.25" shape="332.28,367.64 328.27,364.47 324.40,362.54 321.11,361.93"/>
    </edge>
    <edge id=":rb_w_1" function="internal">
        <lane id=":rb_w_1_0" index="0" disallow="pedestrian" speed="8.33" length="23.71" width="4.00" shape="332.28,367.64 328.29,362.99 325.80,357.85 324.80,352.22 325.31,346.09"/>
    </edge>
    <edge id=":rb_w_3" function="internal">
        <lane id=":rb_w_3_0" index="0" disallow="pedestrian" speed="9.72" length="4.11" width="3.25" shape="321.11,361.93 320.66,361.85 317.05,362.38"/>
    </edge>
    <edge id=":rb_w_2" function="internal">
        <lane id=":rb_w_2_0" index="0" disallow="pedestrian" speed="9.72" length="16.91" width="4.00" shape="316.05,359.29 319.30,357.60 321.92,354.83 323.93,351.00 325.31,346.09"/>
    </edge>
    <edge id=":rb_w_c0" function="crossing" crossingEdges="rb_w_m_w m_w_rb_w">
        <lane id=":rb_w_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="319.45,363.31 317.45,357.13" outlineShape="317.55,363.93 315.54,357.75 316.79,357.22 317.94,356.50 318.99,355.57 321.68,363.69 320.21,363.53 318.86,363.62"/>
    </edge>
    <edge id=":rb_w_w0" function="walkingarea">
        <lane id=":rb_w_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.53" width="4.00" shape="317.55,363.93 318.17,365.83 328.55,369.50 330.02,368.14 329.25,367.65 327.63,366.41 326.06,365.39 324.53,364.60 323.04,364.02 321.60,363.67 320.21,363.53 318.86,363.62"/>
    </edge>
    <edge id=":rb_w_w1" function="walkingarea">
        <lane id=":rb_w_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.54" width="4.00" shape="323.19,347.00 321.20,346.77 314.93,355.84 315.54,357.75 316.79,357.22 317.94,356.50 318.99,355.57 319.95,354.43 320.82,353.10 321.59,351.55 322.27,349.81 322.86,347.86"/>
    </edge>

    <edge id="m_e_m_n" from="m_e" to="m_n" priority="2" type="inner">
        <lane id="m_e_m_n_0" index="0" allow="pedestrian" speed="11.11" length="177.02" width="2.00" shape="509.70,419.21 366.50,523.27"/>
        <lane id="m_e_m_n_1" index="1" disallow="pedestrian" speed="11.11" length="177.02" width="3.25" shape="508.16,417.09 364.95,521.14"/>
    </edge>
    <edge id="m_e_m_se" from="m_e" to="m_se" priority="2" type="inner">
        <lane id="m_e_m_se_0" index="0" allow="pedestrian" speed="11.11" length="176.95" width="2.00" shape="511.81,390.46 457.11,222.17"/>
        <lane id="m_e_m_se_1" index="1" disallow="pedestrian" speed="11.11" length="176.95" width="3.25" shape="514.30,389.64 459.60,221.36"/>
    </edge>
    <edge id="m_e_o_e" from="m_e" to="o_e" priority="3" type="radial">
        <lane id="m_e_o_e_0" index="0" allow="pedestrian" speed="13.89" length="150.32" width="2.00" shape="530.48,400.73 673.42,447.23"/>
        <lane id="m_e_o_e_1" index="1" disallow="pedestrian" speed="13.89" length="150.32" width="3.25" shape="529.67,403.23 672.61,449.73"/>
        <lane id="m_e_o_e_2" index="2" disallow="pedestrian" speed="13.89" length="150.32" width="3.25" shape="528.66,406.32 671.60,452.82"/>
    </edge>
    <edge id="m_e_rb_e" from="m_e" to="rb_e" priority="3" type="spoke">
        <lane id="m_e_rb_e_0" index="0" allow="pedestrian" speed="11.11" length="127.53" width="2.00" shape="503.43,404.29 382.14,364.88"/>
        <lane id="m_e_rb_e_1" index="1" disallow="pedestrian" speed="11.11" length="127.53" width="3.25" shape="504.24,401.80 382.95,362.38"/>
    </edge>
    <edge id="m_n_m_e" from="m_n" to="m_e" priority="2" type="inner">
        <lane id="m_n_m_e_0" index="0" allow="pedestrian" speed="11.11" length="177.02" width="2.00" shape="361.50,516.39 504.70,412.33"/>
        <lane id="m_n_m_e_1" index="1" disallow="pedestrian" speed="11.11" length="177.02" width="3.25" shape="363.04,518.51 506.25,414.46"/>
    </edge>
    <edge id="m_n_m_w" from="m_n" to="m_w" priority="2" type="inner">
        <lane id="m_n_m_w_0" index="0" allow="pedestrian" speed="11.11" length="177.02" width="2.00" shape="333.50,523.27 190.30,419.21"/>
        <lane id="m_n_m_w_1" index="1" disallow="pedestrian" speed="11.11" length="177.02" width="3.25" shape="335.05,521.14 191.84,417.09"/>
    </edge>
    <edge id="m_n_o_n" from="m_n" to="o_n" priority="3" type="radial">
        <lane id="m_n_o_n_0" index="0" allow="pedestrian" speed="13.89" length="150.33" width="2.00" shape="357.50,537.31 357.50,687.64"/>
        <lane id="m_n_o_n_1" index="1" disallow="pedestrian" speed="13.89" length="150.33" width="3.25" shape="354.88,537.31 354.88,687.64"/>
        <lane id="m_n_o_n_2" index="2" disallow="pedestrian" speed="13.89" length="150.33" width="3.25" shape="351.62,537.31 351.62,687.64"/>
    </edge>
    <edge id="m_n_rb_n" from="m_n" to="rb_n" priority="3" type="spoke">
        <lane id="m_n_rb_n_0" index="0" allow="pedestrian" speed="11.11" length="127.55" width="2.00" shape="345.75,512.70 345.75,385.14"/>
        <lane id="m_n_rb_n_1" index="1" disallow="pedestrian" speed="11.11" length="127.55" width="3.25" shape="348.38,512.70 348.38,385.14"/>
    </edge>
    <edge id="m_se_m_e" from="m_se" to="m_e" priority="2" type="inner">
        <lane id="m_se_m_e_0" index="0" allow="pedestrian" speed="11.11" length="176.95" width="2.00" shape="465.19,219.54 519.89,387.83"/>
        <lane id="m_se_m_e_1" index="1" disallow="pedestrian" speed="11.11" length="176.95" width="3.25" shape="462.69,220.35 517.40,388.64"/>
    </edge>
    <edge id="m_se_m_sw" from="m_se" to="m_sw" priority="2" type="inner">
        <lane id="m_se_m_sw_0" index="0" allow="pedestrian" speed="11.11" length="176.99" width="2.00" shape="438.50,208.65 261.50,208.65"/>
        <lane id="m_se_m_sw_1" index="1" disallow="pedestrian" speed="11.11" length="176.99" width="3.25" shape="438.50,206.03 261.50,206.03"/>
    </edge>
    <edge id="m_se_o_se" from="m_se" to="o_se" priority="3" type="radial">
        <lane id="m_se_o_se_0" index="0" allow="pedestrian" speed="13.89" length="150.34" width="2.00" shape="454.03,194.07 542.36,72.41"/>
        <lane id="m_se_o_se_1" index="1" disallow="pedestrian" speed="13.89" length="150.34" width="3.25" shape="456.15,195.62 544.48,73.95"/>
        <lane id="m_se_o_se_2" index="2" disallow="pedestrian" speed="13.89" length="150.34" width="3.25" shape="458.78,197.52 547.11,75.86"/>
    </edge>
    <edge id="m_se_rb_se" from="m_se" to="rb_se" priority="3" type="spoke">
        <lane id="m_se_rb_se_0" index="0" allow="pedestrian" speed="11.11" length="127.51" width="2.00" shape="449.07,220.90 374.13,324.05"/>
        <lane id="m_se_rb_se_1" index="1" disallow="pedestrian" speed="11.11" length="127.51" width="3.25" shape="446.94,219.35 372.00,322.51"/>
    </edge>
    <edge id="m_sw_m_se" from="m_sw" to="m_se" priority="2" type="inner">
        <lane id="m_sw_m_se_0" index="0" allow="pedestrian" speed="11.11" length="176.99" width="2.00" shape="261.50,200.15 438.50,200.15"/>
        <lane id="m_sw_m_se_1" index="1" disallow="pedestrian" speed="11.11" length="176.99" width="3.25" shape="261.50,202.78 438.50,202.78"/>
    </edge>
    <edge id="m_sw_m_w" from="m_sw" to="m_w" priority="2" type="inner">
        <lane id="m_sw_m_w_0" index="0" allow="pedestrian" speed="11.11" length="176.95" width="2.00" shape="242.89,222.17 188.19,390.46"/>
        <lane id="m_sw_m_w_1" index="1" disallow="pedestrian" speed="11.11" length="176.95" width="3.25" shape="240.40,221.36 185.70,389.64"/>
    </edge>
    <edge id="m_sw_o_sw" from="m_sw" to="o_sw" priority="3" type="radial">
        <lane id="m_sw_o_sw_0" index="0" allow="pedestrian" speed="13.89" length="150.34" width="2.00" shape="233.83,202.89 145.50,81.22"/>
        <lane id="m_sw_o_sw_1" index="1" disallow="pedestrian" speed="13.89" length="150.34" width="3.25" shape="235.96,201.34 147.63,79.68"/>
        <lane id="m_sw_o_sw_2" index="2" disallow="pedestrian" speed="13.89" length="150.34" width="3.25" shape="238.59,199.43 150.26,77.77"/>
    </edge>
    <edge id="m_sw_rb_sw" from="m_sw" to="rb_sw" priority="3" type="spoke">
        <lane id="m_sw_rb_sw_0" index="0" allow="pedestrian" speed="11.11" length="127.51" width="2.00" shape="257.81,215.90 332.75,319.06"/>
        <lane id="m_sw_rb_sw_1" index="1" disallow="pedestrian" speed="11.11" length="127.51" width="3.25" shape="255.68,217.44 330.63,320.60"/>
    </edge>
    <edge id="m_w_m_n" from="m_w" to="m_n" priority="2" type="inner">
        <lane id="m_w_m_n_0" index="0" allow="pedestrian" speed="11.11" length="177.02" width="2.00" shape="195.30,412.33 338.50,516.39"/>
        <lane id="m_w_m_n_1" index="1" disallow="pedestrian" speed="11.11" length="177.02" width="3.25" shape="193.75,414.46 336.96,518.51"/>
    </edge>
    <edge id="m_w_m_sw" from="m_w" to="m_sw" priority="2" type="inner">
        <lane id="m_w_m_sw_0" index="0" allow="pedestrian" speed="11.11" length="176.95" width="2.00" shape="180.11,387.83 234.81,219.54"/>
        <lane id="m_w_m_sw_1" index="1" disallow="pedestrian" speed="11.11" length="176.95" width="3.25" shape="182.60,388.64 237.31,220.35"/>
    </edge>
    <edge id="m_w_o_w" from="m_w" to="o_w" priority="3" type="radial">
        <lane id="m_w_o_w_0" index="0" allow="pedestrian" speed="13.89" length="150.32" width="2.00" shape="174.16,415.00 31.22,461.49"/>
        <lane id="m_w_o_w_1" index="1" disallow="pedestrian" speed="13.89" length="150.32" width="3.25" shape="173.35,412.50 30.41,459.00"/>
        <lane id="m_w_o_w_2" index="2" disallow="pedestrian" speed="13.89" length="150.32" width="3.25" shape="172.34,409.41 29.40,455.91"/>
    </edge>
    <edge id="m_w_rb_w" from="m_w" to="rb_w" priority="3" type="spoke">
        <lane id="m_w_rb_w_0" index="0" allow="pedestrian" speed="11.11" length="127.53" width="2.00" shape="193.95,396.21 315.23,356.79"/>
        <lane id="m_w_rb_w_1" index="1" disallow="pedestrian" speed="11.11" length="127.53" width="3.25" shape="194.76,398.71 316.05,359.29"/>
    </edge>
    <edge id="o_e_m_e" from="o_e" to="m_e" priority="3" type="radial">
        <lane id="o_e_m_e_0" index="0" allow="pedestrian" speed="13.89" length="150.32" width="2.00" shape="668.78,461.49 525.84,415.00"/>
        <lane id="o_e_m_e_1" index="1" disallow="pedestrian" speed="13.89" length="150.32" width="3.25" shape="669.59,459.00 526.65,412.50"/>
        <lane id="o_e_m_e_2" index="2" disallow="pedestrian" speed="13.89" length="150.32" width="3.25" shape="670.60,455.91 527.66,409.41"/>
    </edge>
    <edge id="o_e_o_n" from="o_e" to="o_n" priority="4" type="ring" shape="682.87,458.16 681.29,462.90 679.65,467.62 677.93,472.31 676.15,476.98 674.31,481.63 672.39,486.24 670.41,490.83 668.37,495.40 666.26,499.93 664.09,504.43 661.85,508.90 659.55,513.33 657.19,517.74 654.76,522.11 652.27,526.44 649.72,530.74 647.11,535.00 644.44,539.22 641.71,543.41 638.92,547.56 636.06,551.66 633.16,555.72 630.19,559.75 627.17,563.73 624.09,567.66 620.95,571.55 617.76,575.40 614.51,579.20 611.21,582.95 607.86,586.66 604.45,590.32 601.00,593.93 597.49,597.49 593.93,601.00 590.32,604.45 586.66,607.86 582.95,611.21 579.20,614.51 575.40,617.76 571.55,620.95 567.66,624.09 563.73,627.17 559.75,630.19 555.72,633.16 551.66,636.06 547.56,638.92 543.41,641.71 539.22,644.44 535.00,647.11 530.74,649.72 526.44,652.27 522.11,654.76 517.74,657.19 513.33,659.55 508.90,661.85 504.43,664.09 499.93,666.26 495.40,668.37 490.83,670.41 486.24,672.39 481.63,674.31 476.98,676.15 472.31,677.93 467.62,679.65 462.90,681.29 458.16,682.87 453.39,684.38 448.61,685.82 443.80,687.20 438.98,688.50 434.13,689.74 429.27,690.90 424.40,692.00 419.51,693.03 414.60,693.99 409.68,694.87 404.75,695.69 399.81,696.44 394.86,697.11 389.90,697.72 384.93,698.25 379.95,698.72 374.97,699.11 369.98,699.43 364.99,699.68 359.99,699.86 355.00,699.96 350.00,700.00">
        <lane id="o_e_o_n_0" index="0" allow="pedestrian" speed="13.89" length="412.35" width="2.00" shape="681.76,474.20 680.11,478.52 678.25,483.23 676.30,487.90 674.30,492.54 672.24,497.16 670.10,501.75 667.90,506.31 665.64,510.83 663.31,515.31 660.92,519.78 658.46,524.20 655.94,528.58 653.36,532.93 650.72,537.25 648.02,541.52 645.25,545.76 642.43,549.96 639.53,554.11 636.60,558.22 633.59,562.30 630.54,566.33 627.42,570.31 624.24,574.24 621.01,578.14 617.72,581.99 614.38,585.78 610.99,589.53 607.54,593.24 604.05,596.89 600.50,600.50 596.89,604.05 593.24,607.54 589.53,610.99 585.78,614.38 581.99,617.72 578.14,621.01 574.24,624.24 570.31,627.42 566.33,630.54 562.30,633.59 558.22,636.60 554.11,639.53 549.96,642.43 545.76,645.25 541.52,648.02 537.25,650.72 532.93,653.36 528.58,655.94 524.20,658.46 519.78,660.92 515.31,663.31 510.83,665.64 506.31,667.90 501.75,670.10 497.16,672.24 492.54,674.30 487.90,676.30 483.23,678.25 478.52,680.11 473.80,681.91 469.05,683.65 464.27,685.31 459.47,686.91 454.64,688.44 449.81,689.90 444.94,691.29 440.06,692.61 435.15,693.87 430.23,695.04 425.31,696.15 420.36,697.19 415.38,698.17 410.40,699.06 405.42,699.89 400.41,700.65 395.40,701.32 390.38,701.94 385.35,702.48 380.32,702.95 375.27,703.35 370.22,703.67 365.57,703.91"/>
        <lane id="o_e_o_n_1" index="1" disallow="pedestrian" speed="13.89" length="412.35" width="3.25" shape="679.27,473.37 677.66,477.57 675.82,482.24 673.89,486.87 671.90,491.48 669.85,496.07 667.73,500.63 665.55,505.15 663.30,509.64 660.99,514.09 658.62,518.52 656.17,522.91 653.67,527.26 651.11,531.58 648.49,535.86 645.81,540.10 643.07,544.31 640.26,548.48 637.39,552.60 634.48,556.67 631.49,560.72 628.46,564.72 625.36,568.67 622.21,572.58 619.00,576.45 615.74,580.26 612.42,584.03 609.06,587.76 605.63,591.44 602.17,595.06 598.64,598.64 595.06,602.17 591.44,605.63 587.76,609.06 584.03,612.42 580.26,615.74 576.45,619.00 572.58,622.21 568.67,625.36 564.72,628.46 560.72,631.49 556.67,634.48 552.60,637.39 548.48,640.26 544.31,643.07 540.10,645.81 535.86,648.49 531.58,651.11 527.26,653.67 522.91,656.17 518.52,658.62 514.09,660.99 509.64,663.30 505.15,665.55 500.63,667.73 496.07,669.85 491.48,671.90 486.87,673.89 482.24,675.82 477.57,677.66 472.88,679.45 468.17,681.18 463.42,682.83 458.66,684.42 453.87,685.93 449.07,687.38 444.24,688.77 439.39,690.07 434.52,691.32 429.64,692.48 424.75,693.59 419.83,694.62 414.90,695.59 409.96,696.47 405.01,697.29 400.04,698.05 395.07,698.72 390.09,699.33 385.09,699.87 380.09,700.34 375.09,700.73 370.07,701.05 365.55,701.28"/>
    </edge>
    <edge id="o_e_o_se" from="o_e" to="o_se" priority="4" type="ring" shape="682.87,458.16 684.38,453.39 685.82,448.61 687.20,443.80 688.50,438.98 689.74,434.13 690.90,429.27 692.00,424.40 693.03,419.51 693.99,414.60 694.87,409.68 695.69,404.75 696.44,399.81 697.11,394.86 697.72,389.90 698.25,384.93 698.72,379.95 699.11,374.97 699.43,369.98 699.68,364.99 699.86,359.99 699.96,355.00 700.00,350.00 699.96,345.00 699.86,340.01 699.68,335.01 699.43,330.02 699.11,325.03 698.72,320.05 698.25,315.07 697.72,310.10 697.11,305.14 696.44,300.19 695.69,295.25 694.87,290.32 693.99,285.40 693.03,280.49 692.00,275.60 690.90,270.73 689.74,265.87 688.50,261.02 687.20,256.20 685.82,251.39 684.38,246.61 682.87,241.84 681.29,237.10 679.65,232.38 677.93,227.69 676.15,223.02 674.31,218.37 672.39,213.76 670.41,209.17 668.37,204.60 666.26,200.07 664.09,195.57 661.85,191.10 659.55,186.67 657.19,182.26 654.76,177.89 652.27,173.56 649.72,169.26 647.11,165.00 644.44,160.78 641.71,156.59 638.92,152.44 636.06,148.34 633.16,144.28 630.19,140.25 627.17,136.27 624.09,132.34 620.95,128.45 617.76,124.60 614.51,120.80 611.21,117.05 607.86,113.34 604.45,109.68 601.00,106.07 597.49,102.51 593.93,99.00 590.32,95.55 586.66,92.14 582.95,88.79 579.20,85.49 575.40,82.24 571.55,79.05 567.66,75.91 563.73,72.83 559.75,69.81 555.72,66.84">
        <lane id="o_e_o_se_0" index="0" allow="pedestrian" speed="13.89" length="405.17" width="2.00" shape="683.28,442.02 684.39,437.90 685.61,433.11 686.76,428.31 687.85,423.49 688.87,418.66 689.81,413.82 690.68,408.96 691.49,404.08 692.23,399.21 692.90,394.32 693.50,389.42 694.02,384.51 694.49,379.58 694.87,374.67 695.19,369.74 695.43,364.81 695.61,359.87 695.71,354.94 695.75,350.00 695.71,345.06 695.61,340.13 695.43,335.19 695.19,330.26 694.87,325.33 694.49,320.42 694.02,315.49 693.50,310.58 692.90,305.68 692.23,300.79 691.49,295.92 690.68,291.04 689.81,286.18 688.87,281.34 687.85,276.51 686.76,271.69 685.61,266.89 684.39,262.10 683.11,257.34 681.74,252.59 680.32,247.86 678.83,243.15 677.27,238.47 675.65,233.81 673.95,229.18 672.19,224.56 670.37,219.97 668.48,215.42 666.52,210.88 664.50,206.36 662.42,201.89 660.28,197.45 658.06,193.03 655.79,188.65 653.46,184.30 651.06,179.98 648.60,175.70 646.08,171.45 643.50,167.25 640.86,163.08 638.17,158.94 635.41,154.84 632.59,150.79 629.72,146.78 626.79,142.80 623.80,138.87 620.76,134.99 617.66,131.14 614.51,127.34 611.30,123.59 608.04,119.88 604.73,116.21 601.36,112.60 597.95,109.03 594.48,105.52 590.97,102.05 587.40,98.64 583.79,95.27 580.12,91.96 576.41,88.70 572.66,85.49 568.86,82.34 565.53,79.65"/>
        <lane id="o_e_o_se_1" index="1" disallow="pedestrian" speed="13.89" length="405.17" width="3.25" shape="685.78,442.81 686.93,438.57 688.16,433.74 689.32,428.90 690.41,424.05 691.44,419.19 692.39,414.30 693.27,409.40 694.09,404.49 694.83,399.58 695.50,394.65 696.11,389.71 696.63,384.77 697.10,379.81 697.49,374.85 697.81,369.89 698.06,364.92 698.24,359.94 698.34,354.98 698.38,350.00 698.34,345.02 698.24,340.06 698.06,335.08 697.81,330.11 697.49,325.15 697.10,320.19 696.63,315.23 696.11,310.29 695.50,305.35 694.83,300.42 694.09,295.51 693.27,290.60 692.39,285.70 691.44,280.81 690.41,275.95 689.32,271.10 688.16,266.26 686.93,261.43 685.63,256.64 684.26,251.85 682.83,247.09 681.32,242.34 679.75,237.62 678.12,232.93 676.41,228.26 674.64,223.61 672.80,218.98 670.89,214.39 668.92,209.82 666.89,205.27 664.79,200.77 662.63,196.29 660.40,191.84 658.11,187.43 655.76,183.04 653.35,178.69 650.87,174.38 648.33,170.10 645.73,165.86 643.07,161.66 640.35,157.49 637.58,153.36 634.73,149.28 631.84,145.23 628.89,141.22 625.88,137.26 622.82,133.35 619.69,129.48 616.52,125.65 613.28,121.86 610.00,118.13 606.66,114.44 603.27,110.80 599.83,107.20 596.34,103.66 592.80,100.17 589.20,96.73 585.56,93.34 581.87,90.00 578.14,86.72 574.35,83.48 570.52,80.31 567.09,77.54"/>
    </edge>
    <edge id="o_n_m_n" from="o_n" to="m_n" priority="3" type="radial">
        <lane id="o_n_m_n_0" index="0" allow="pedestrian" speed="13.89" length="150.33" width="2.00" shape="342.50,687.64 342.50,537.31"/>
        <lane id="o_n_m_n_1" index="1" disallow="pedestrian" speed="13.89" length="150.33" width="3.25" shape="345.12,687.64 345.12,537.31"/>
        <lane id="o_n_m_n_2" index="2" disallow="pedestrian" speed="13.89" length="150.33" width="3.25" shape="348.38,687.64 348.38,537.31"/>
    </edge>
    <edge id="o_n_o_e" from="o_n" to="o_e" priority="4" type="ring" shape="350.00,700.00 355.00,699.96 359.99,699.86 364.99,699.68 369.98,699.43 374.97,699.11 379.95,698.72 384.93,698.25 389.90,697.72 394.86,697.11 399.81,696.44 404.75,695.69 409.68,694.87 414.60,693.99 419.51,693.03 424.40,692.00 429.27,690.90 434.13,689.74 438.98,688.50 443.80,687.20 448.61,685.82 453.39,684.38 458.16,682.87 462.90,681.29 467.62,679.65 472.31,677.93 476.98,676.15 481.63,674.31 486.24,672.39 490.83,670.41 495.40,668.37 499.93,666.26 504.43,664.09 508.90,661.85 513.33,659.55 517.74,657.19 522.11,654.76 526.44,652.27 530.74,649.72 535.00,647.11 539.22,644.44 543.41,641.71 547.56,638.92 551.66,636.06 555.72,633.16 559.75,630.19 563.73,627.17 567.66,624.09 571.55,620.95 575.40,617.76 579.20,614.51 582.95,611.21 586.66,607.86 590.32,604.45 593.93,601.00 597.49,597.49 601.00,593.93 604.45,590.32 607.86,586.66 611.21,582.95 614.51,579.20 617.76,575.40 620.95,571.55 624.09,567.66 627.17,563.73 630.19,559.75 633.16,555.72 636.06,551.66 638.92,547.56 641.71,543.41 644.44,539.22 647.11,535.00 649.72,530.74 652.27,526.44 654.76,522.11 657.19,517.74 659.55,513.33 661.85,508.90 664.09,504.43 666.26,499.93 668.37,495.40 670.41,490.83 672.39,486.24 674.31,481.63 676.15,476.98 677.93,472.31 679.65,467.62 681.29,462.90 682.87,458.16">
        <lane id="o_n_o_e_0" index="0" allow="pedestrian" speed="13.89" length="405.06" width="2.00" shape="365.50,695.40 369.74,695.19 374.67,694.87 379.58,694.49 384.51,694.02 389.42,693.50 394.32,692.90 399.21,692.23 404.08,691.49 408.96,690.68 413.82,689.81 418.66,688.87 423.49,687.85 428.31,686.76 433.11,685.61 437.90,684.39 442.66,683.11 447.41,681.74 452.14,680.32 456.85,678.83 461.53,677.27 466.19,675.65 470.82,673.95 475.44,672.19 480.03,670.37 484.58,668.48 489.12,666.52 493.64,664.50 498.11,662.42 502.55,660.28 506.97,658.06 511.35,655.79 515.70,653.46 520.02,651.06 524.30,648.60 528.55,646.08 532.75,643.50 536.92,640.86 541.06,638.17 545.16,635.41 549.21,632.59 553.22,629.72 557.20,626.79 561.13,623.80 565.01,620.76 568.86,617.66 572.66,614.51 576.41,611.30 580.12,608.04 583.79,604.73 587.40,601.36 590.97,597.95 594.48,594.48 597.95,590.97 601.36,587.40 604.73,583.79 608.04,580.12 611.30,576.41 614.51,572.66 617.66,568.86 620.76,565.01 623.80,561.13 626.79,557.20 629.72,553.22 632.59,549.21 635.41,545.16 638.17,541.06 640.86,536.92 643.50,532.75 646.08,528.55 648.60,524.30 651.06,520.02 653.46,515.70 655.79,511.35 658.06,506.97 660.28,502.55 662.42,498.11 664.50,493.64 666.52,489.12 668.48,484.58 670.37,480.03 672.19,475.44 673.69,471.51"/>
        <lane id="o_n_o_e_1" index="1" disallow="pedestrian" speed="13.89" length="405.06" width="3.25" shape="365.52,698.03 369.89,697.81 374.85,697.49 379.81,697.10 384.77,696.63 389.71,696.11 394.65,695.50 399.58,694.83 404.49,694.09 409.40,693.27 414.30,692.39 419.19,691.44 424.05,690.41 428.90,689.32 433.74,688.16 438.57,686.93 443.36,685.63 448.15,684.26 452.91,682.83 457.66,681.32 462.38,679.75 467.07,678.12 471.74,676.41 476.39,674.64 481.02,672.80 485.61,670.89 490.18,668.92 494.73,666.89 499.23,664.79 503.71,662.63 508.16,660.40 512.57,658.11 516.96,655.76 521.31,653.35 525.62,650.87 529.90,648.33 534.14,645.73 538.34,643.07 542.51,640.35 546.64,637.58 550.72,634.73 554.77,631.84 558.78,628.89 562.74,625.88 566.65,622.82 570.52,619.69 574.35,616.52 578.14,613.28 581.87,610.00 585.56,606.66 589.20,603.27 592.80,599.83 596.34,596.34 599.83,592.80 603.27,589.20 606.66,585.56 610.00,581.87 613.28,578.14 616.52,574.35 619.69,570.52 622.82,566.65 625.88,562.74 628.89,558.78 631.84,554.77 634.73,550.72 637.58,546.64 640.35,542.51 643.07,538.34 645.73,534.14 648.33,529.90 650.87,525.62 653.35,521.31 655.76,516.96 658.11,512.57 660.40,508.16 662.63,503.71 664.79,499.23 666.89,494.73 668.92,490.18 670.89,485.61 672.80,481.02 674.64,476.39 676.18,472.34"/>
    </edge>
    <edge id="o_n_o_w" from="o_n" to="o_w" priority="4" type="ring" shape="350.00,700.00 345.00,699.96 340.01,699.86 335.01,699.68 330.02,699.43 325.03,699.11 320.05,698.72 315.07,698.25 310.10,697.72 305.14,697.11 300.19,696.44 295.25,695.69 290.32,694.87 285.40,693.99 280.49,693.03 275.60,692.00 270.73,690.90 265.87,689.74 261.02,688.50 256.20,687.20 251.39,685.82 246.61,684.38 241.84,682.87 237.10,681.29 232.38,679.65 227.69,677.93 223.02,676.15 218.37,674.31 213.76,672.39 209.17,670.41 204.60,668.37 200.07,666.26 195.57,664.09 191.10,661.85 186.67,659.55 182.26,657.19 177.89,654.76 173.56,652.27 169.26,649.72 165.00,647.11 160.78,644.44 156.59,641.71 152.44,638.92 148.34,636.06 144.28,633.16 140.25,630.19 136.27,627.17 132.34,624.09 128.45,620.95 124.60,617.76 120.80,614.51 117.05,611.21 113.34,607.86 109.68,604.45 106.07,601.00 102.51,597.49 99.00,593.93 95.55,590.32 92.14,586.66 88.79,582.95 85.49,579.20 82.24,575.40 79.05,571.55 75.91,567.66 72.83,563.73 69.81,559.75 66.84,555.72 63.94,551.66 61.08,547.56 58.29,543.41 55.56,539.22 52.89,535.00 50.28,530.74 47.73,526.44 45.24,522.11 42.81,517.74 40.45,513.33 38.15,508.90 35.91,504.43 33.74,499.93 31.63,495.40 29.59,490.83 27.61,486.24 25.69,481.63 23.85,476.98 22.07,472.31 20.35,467.62 18.71,462.90 17.13,458.16">
        <lane id="o_n_o_w_0" index="0" allow="pedestrian" speed="13.89" length="412.35" width="2.00" shape="334.43,703.91 329.78,703.67 324.73,703.35 319.68,702.95 314.65,702.48 309.62,701.94 304.60,701.32 299.59,700.65 294.58,699.89 289.60,699.06 284.62,698.17 279.64,697.19 274.69,696.15 269.77,695.04 264.85,693.87 259.94,692.61 255.06,691.29 250.19,689.90 245.36,688.44 240.53,686.91 235.73,685.31 230.95,683.65 226.20,681.91 221.48,680.11 216.77,678.25 212.10,676.30 207.46,674.30 202.84,672.24 198.25,670.10 193.69,667.90 189.17,665.64 184.69,663.31 180.22,660.92 175.80,658.46 171.42,655.94 167.07,653.36 162.75,650.72 158.48,648.02 154.24,645.25 150.04,642.43 145.89,639.53 141.78,636.60 137.70,633.59 133.67,630.54 129.69,627.42 125.76,624.24 121.86,621.01 118.01,617.72 114.22,614.38 110.47,610.99 106.76,607.54 103.11,604.05 99.50,600.50 95.95,596.89 92.46,593.24 89.01,589.53 85.62,585.78 82.28,581.99 78.99,578.14 75.76,574.24 72.58,570.31 69.46,566.33 66.41,562.30 63.40,558.22 60.47,554.11 57.57,549.96 54.75,545.76 51.98,541.52 49.28,537.25 46.64,532.93 44.06,528.58 41.54,524.20 39.08,519.78 36.69,515.31 34.36,510.83 32.10,506.31 29.90,501.75 27.76,497.16 25.70,492.54 23.70,487.90 21.75,483.23 19.89,478.52 18.24,474.20"/>
        <lane id="o_n_o_w_1" index="1" disallow="pedestrian" speed="13.89" length="412.35" width="3.25" shape="334.45,701.28 329.93,701.05 324.91,700.73 319.91,700.34 314.91,699.87 309.91,699.33 304.93,698.72 299.96,698.05 294.99,697.29 290.04,696.47 285.10,695.59 280.17,694.62 275.25,693.59 270.36,692.48 265.48,691.32 260.61,690.07 255.76,688.77 250.93,687.38 246.13,685.93 241.34,684.42 236.58,682.83 231.83,681.18 227.12,679.45 222.43,677.66 217.76,675.82 213.13,673.89 208.52,671.90 203.93,669.85 199.37,667.73 194.85,665.55 190.36,663.30 185.91,660.99 181.48,658.62 177.09,656.17 172.74,653.67 168.42,651.11 164.14,648.49 159.90,645.81 155.69,643.07 151.52,640.26 147.40,637.39 143.33,634.48 139.28,631.49 135.28,628.46 131.33,625.36 127.42,622.21 123.55,619.00 119.74,615.74 115.97,612.42 112.24,609.06 108.56,605.63 104.94,602.17 101.36,598.64 97.83,595.06 94.37,591.44 90.94,587.76 87.58,584.03 84.26,580.26 81.00,576.45 77.79,572.58 74.64,568.67 71.54,564.72 68.51,560.72 65.52,556.67 62.61,552.60 59.74,548.48 56.93,544.31 54.19,540.10 51.51,535.86 48.89,531.58 46.33,527.26 43.83,522.91 41.38,518.52 39.01,514.09 36.70,509.64 34.45,505.15 32.27,500.63 30.15,496.07 28.10,491.48 26.11,486.87 24.18,482.24 22.34,477.57 20.73,473.37"/>
    </edge>
    <edge id="o_se_m_se" from="o_se" to="m_se" priority="3" type="radial">
        <lane id="o_se_m_se_0" index="0" allow="pedestrian" speed="13.89" length="150.34" width="2.00" shape="554.50,81.22 466.17,202.89"/>
        <lane id="o_se_m_se_1" index="1" disallow="pedestrian" speed="13.89" length="150.34" width="3.25" shape="552.37,79.68 464.04,201.34"/>
        <lane id="o_se_m_se_2" index="2" disallow="pedestrian" speed="13.89" length="150.34" width="3.25" shape="549.74,77.77 461.41,199.43"/>
    </edge>
    <edge id="o_se_o_e" from="o_se" to="o_e" priority="4" type="ring" shape="555.72,66.84 559.75,69.81 563.73,72.83 567.66,75.91 571.55,79.05 575.40,82.24 579.20,85.49 582.95,88.79 586.66,92.14 590.32,95.55 593.93,99.00 597.49,102.51 601.00,106.07 604.45,109.68 607.86,113.34 611.21,117.05 614.51,120.80 617.76,124.60 620.95,128.45 624.09,132.34 627.17,136.27 630.19,140.25 633.16,144.28 636.06,148.34 638.92,152.44 641.71,156.59 644.44,160.78 647.11,165.00 649.72,169.26 652.27,173.56 654.76,177.89 657.19,182.26 659.55,186.67 661.85,191.10 664.09,195.57 666.26,200.07 668.37,204.60 670.41,209.17 672.39,213.76 674.31,218.37 676.15,223.02 677.93,227.69 679.65,232.38 681.29,237.10 682.87,241.84 684.38,246.61 685.82,251.39 687.20,256.20 688.50,261.02 689.74,265.87 690.90,270.73 692.00,275.60 693.03,280.49 693.99,285.40 694.87,290.32 695.69,295.25 696.44,300.19 697.11,305.14 697.72,310.10 698.25,315.07 698.72,320.05 699.11,325.03 699.43,330.02 699.68,335.01 699.86,340.01 699.96,345.00 700.00,350.00 699.96,355.00 699.86,359.99 699.68,364.99 699.43,369.98 699.11,374.97 698.72,379.95 698.25,384.93 697.72,389.90 697.11,394.86 696.44,399.81 695.69,404.75 694.87,409.68 693.99,414.60 693.03,419.51 692.00,424.40 690.90,429.27 689.74,434.13 688.50,438.98 687.20,443.80 685.82,448.61 684.38,453.39 682.87,458.16">
        <lane id="o_se_o_e_0" index="0" allow="pedestrian" speed="13.89" length="412.47" width="2.00" shape="570.58,72.80 574.24,75.76 578.14,78.99 581.99,82.28 585.78,85.62 589.53,89.01 593.24,92.46 596.89,95.95 600.50,99.50 604.05,103.11 607.54,106.76 610.99,110.47 614.38,114.22 617.72,118.01 621.01,121.86 624.24,125.76 627.42,129.69 630.54,133.67 633.59,137.70 636.60,141.78 639.53,145.89 642.43,150.04 645.25,154.24 648.02,158.48 650.72,162.75 653.36,167.07 655.94,171.42 658.46,175.80 660.92,180.22 663.31,184.69 665.64,189.17 667.90,193.69 670.10,198.25 672.24,202.84 674.30,207.46 676.30,212.10 678.25,216.77 680.11,221.48 681.91,226.20 683.65,230.95 685.31,235.73 686.91,240.53 688.44,245.36 689.90,250.19 691.29,255.06 692.61,259.94 693.87,264.85 695.04,269.77 696.15,274.69 697.19,279.64 698.17,284.62 699.06,289.60 699.89,294.58 700.65,299.59 701.32,304.60 701.94,309.62 702.48,314.65 702.95,319.68 703.35,324.73 703.67,329.78 703.93,334.83 704.11,339.89 704.21,344.94 704.25,350.00 704.21,355.06 704.11,360.11 703.93,365.17 703.67,370.22 703.35,375.27 702.95,380.32 702.48,385.35 701.94,390.38 701.32,395.40 700.65,400.41 699.89,405.42 699.06,410.40 698.17,415.38 697.19,420.36 696.15,425.31 695.04,430.23 693.87,435.15 692.61,440.06 691.39,444.59"/>
        <lane id="o_se_o_e_1" index="1" disallow="pedestrian" speed="13.89" length="412.47" width="3.25" shape="569.02,74.92 572.58,77.79 576.45,81.00 580.26,84.26 584.03,87.58 587.76,90.94 591.44,94.37 595.06,97.83 598.64,101.36 602.17,104.94 605.63,108.56 609.06,112.24 612.42,115.97 615.74,119.74 619.00,123.55 622.21,127.42 625.36,131.33 628.46,135.28 631.49,139.28 634.48,143.33 637.39,147.40 640.26,151.52 643.07,155.69 645.81,159.90 648.49,164.14 651.11,168.42 653.67,172.74 656.17,177.09 658.62,181.48 660.99,185.91 663.30,190.36 665.55,194.85 667.73,199.37 669.85,203.93 671.90,208.52 673.89,213.13 675.82,217.76 677.66,222.43 679.45,227.12 681.18,231.83 682.83,236.58 684.42,241.34 685.93,246.13 687.38,250.93 688.77,255.76 690.07,260.61 691.32,265.48 692.48,270.36 693.59,275.25 694.62,280.17 695.59,285.10 696.47,290.04 697.29,294.99 698.05,299.96 698.72,304.93 699.33,309.91 699.87,314.91 700.34,319.91 700.73,324.91 701.05,329.93 701.30,334.94 701.48,339.96 701.58,344.98 701.62,350.00 701.58,355.02 701.48,360.04 701.30,365.06 701.05,370.07 700.73,375.09 700.34,380.09 699.87,385.09 699.33,390.09 698.72,395.07 698.05,400.04 697.29,405.01 696.47,409.96 695.59,414.90 694.62,419.83 693.59,424.75 692.48,429.64 691.32,434.52 690.07,439.39 688.88,443.79"/>
    </edge>
    <edge id="o_se_o_sw" from="o_se" to="o_sw" priority="4" type="ring" shape="555.72,66.84 551.66,63.94 547.56,61.08 543.41,58.29 539.22,55.56 535.00,52.89 530.74,50.28 526.44,47.73 522.11,45.24 517.74,42.81 513.33,40.45 508.90,38.15 504.43,35.91 499.93,33.74 495.40,31.63 490.83,29.59 486.24,27.61 481.63,25.69 476.98,23.85 472.31,22.07 467.62,20.35 462.90,18.71 458.16,17.13 453.39,15.62 448.61,14.18 443.80,12.80 438.98,11.50 434.13,10.26 429.27,9.10 424.40,8.00 419.51,6.97 414.60,6.01 409.68,5.13 404.75,4.31 399.81,3.56 394.86,2.89 389.90,2.28 384.93,1.75 379.95,1.28 374.97,0.89 369.98,0.57 364.99,0.32 359.99,0.14 355.00,0.04 350.00,0.00 345.00,0.04 340.01,0.14 335.01,0.32 330.02,0.57 325.03,0.89 320.05,1.28 315.07,1.75 310.10,2.28 305.14,2.89 300.19,3.56 295.25,4.31 290.32,5.13 285.40,6.01 280.49,6.97 275.60,8.00 270.73,9.10 265.87,10.26 261.02,11.50 256.20,12.80 251.39,14.18 246.61,15.62 241.84,17.13 237.10,18.71 232.38,20.35 227.69,22.07 223.02,23.85 218.37,25.69 213.76,27.61 209.17,29.59 204.60,31.63 200.07,33.74 195.57,35.91 191.10,38.15 186.67,40.45 182.26,42.81 177.89,45.24 173.56,47.73 169.26,50.28 165.00,52.89 160.78,55.56 156.59,58.29 152.44,61.08 148.34,63.94 144.28,66.84">
        <lane id="o_se_o_sw_0" index="0" allow="pedestrian" speed="13.89" length="405.00" width="2.00" shape="540.44,61.43 536.92,59.14 532.75,56.50 528.55,53.92 524.30,51.40 520.02,48.94 515.70,46.54 511.35,44.21 506.97,41.94 502.55,39.72 498.11,37.58 493.64,35.50 489.12,33.48 484.58,31.52 480.03,29.63 475.44,27.81 470.82,26.05 466.19,24.35 461.53,22.73 456.85,21.17 452.14,19.68 447.41,18.26 442.66,16.89 437.90,15.61 433.11,14.39 428.31,13.24 423.49,12.15 418.66,11.13 413.82,10.19 408.96,9.32 404.08,8.51 399.21,7.77 394.32,7.10 389.42,6.50 384.51,5.98 379.58,5.51 374.67,5.13 369.74,4.81 364.81,4.57 359.87,4.39 354.94,4.29 350.00,4.25 345.06,4.29 340.13,4.39 335.19,4.57 330.26,4.81 325.33,5.13 320.42,5.51 315.49,5.98 310.58,6.50 305.68,7.10 300.79,7.77 295.92,8.51 291.04,9.32 286.18,10.19 281.34,11.13 276.51,12.15 271.69,13.24 266.89,14.39 262.10,15.61 257.34,16.89 252.59,18.26 247.86,19.68 243.15,21.17 238.47,22.73 233.81,24.35 229.18,26.05 224.56,27.81 219.97,29.63 215.42,31.52 210.88,33.48 206.36,35.50 201.89,37.58 197.45,39.72 193.03,41.94 188.65,44.21 184.30,46.54 179.98,48.94 175.70,51.40 171.45,53.92 167.25,56.50 163.08,59.14 159.56,61.43"/>
        <lane id="o_se_o_sw_1" index="1" disallow="pedestrian" speed="13.89" length="405.00" width="3.25" shape="541.97,59.29 538.34,56.93 534.14,54.27 529.90,51.67 525.62,49.13 521.31,46.65 516.96,44.24 512.57,41.89 508.16,39.60 503.71,37.37 499.23,35.21 494.73,33.11 490.18,31.08 485.61,29.11 481.02,27.20 476.39,25.36 471.74,23.59 467.07,21.88 462.38,20.25 457.66,18.68 452.91,17.17 448.15,15.74 443.36,14.37 438.57,13.07 433.74,11.84 428.90,10.68 424.05,9.59 419.19,8.56 414.30,7.61 409.40,6.73 404.49,5.91 399.58,5.17 394.65,4.50 389.71,3.89 384.77,3.37 379.81,2.90 374.85,2.51 369.89,2.19 364.92,1.94 359.94,1.76 354.98,1.66 350.00,1.62 345.02,1.66 340.06,1.76 335.08,1.94 330.11,2.19 325.15,2.51 320.19,2.90 315.23,3.37 310.29,3.89 305.35,4.50 300.42,5.17 295.51,5.91 290.60,6.73 285.70,7.61 280.81,8.56 275.95,9.59 271.10,10.68 266.26,11.84 261.43,13.07 256.64,14.37 251.85,15.74 247.09,17.17 242.34,18.68 237.62,20.25 232.93,21.88 228.26,23.59 223.61,25.36 218.98,27.20 214.39,29.11 209.82,31.08 205.27,33.11 200.77,35.21 196.29,37.37 191.84,39.60 187.43,41.89 183.04,44.24 178.69,46.65 174.38,49.13 170.10,51.67 165.86,54.27 161.66,56.93 158.03,59.29"/>
    </edge>
    <edge id="o_sw_m_sw" from="o_sw" to="m_sw" priority="3" type="radial">
        <lane id="o_sw_m_sw_0" index="0" allow="pedestrian" speed="13.89" length="150.34" width="2.00" shape="157.64,72.41 245.97,194.07"/>
        <lane id="o_sw_m_sw_1" index="1" disallow="pedestrian" speed="13.89" length="150.34" width="3.25" shape="155.52,73.95 243.85,195.62"/>
        <lane id="o_sw_m_sw_2" index="2" disallow="pedestrian" speed="13.89" length="150.34" width="3.25" shape="152.89,75.86 241.22,197.52"/>
    </edge>
    <edge id="o_sw_o_se" from="o_sw" to="o_se" priority="4" type="ring" shape="144.28,66.84 148.34,63.94 152.44,61.08 156.59,58.29 160.78,55.56 165.00,52.89 169.26,50.28 173.56,47.73 177.89,45.24 182.26,42.81 186.67,40.45 191.10,38.15 195.57,35.91 200.07,33.74 204.60,31.63 209.17,29.59 213.76,27.61 218.37,25.69 223.02,23.85 227.69,22.07 232.38,20.35 237.10,18.71 241.84,17.13 246.61,15.62 251.39,14.18 256.20,12.80 261.02,11.50 265.87,10.26 270.73,9.10 275.60,8.00 280.49,6.97 285.40,6.01 290.32,5.13 295.25,4.31 300.19,3.56 305.14,2.89 310.10,2.28 315.07,1.75 320.05,1.28 325.03,0.89 330.02,0.57 335.01,0.32 340.01,0.14 345.00,0.04 350.00,0.00 355.00,0.04 359.99,0.14 364.99,0.32 369.98,0.57 374.97,0.89 379.95,1.28 384.93,1.75 389.90,2.28 394.86,2.89 399.81,3.56 404.75,4.31 409.68,5.13 414.60,6.01 419.51,6.97 424.40,8.00 429.27,9.10 434.13,10.26 438.98,11.50 443.80,12.80 448.61,14.18 453.39,15.62 458.16,17.13 462.90,18.71 467.62,20.35 472.31,22.07 476.98,23.85 481.63,25.69 486.24,27.61 490.83,29.59 495.40,31.63 499.93,33.74 504.43,35.91 508.90,38.15 513.33,40.45 517.74,42.81 522.11,45.24 526.44,47.73 530.74,50.28 535.00,52.89 539.22,55.56 543.41,58.29 547.56,61.08 551.66,63.94 555.72,66.84">
        <lane id="o_sw_o_se_0" index="0" allow="pedestrian" speed="13.89" length="412.29" width="2.00" shape="154.61,54.51 158.48,51.98 162.75,49.28 167.07,46.64 171.42,44.06 175.80,41.54 180.22,39.08 184.69,36.69 189.17,34.36 193.69,32.10 198.25,29.90 202.84,27.76 207.46,25.70 212.10,23.70 216.77,21.75 221.48,19.89 226.20,18.09 230.95,16.35 235.73,14.69 240.53,13.09 245.36,11.56 250.19,10.10 255.06,8.71 259.94,7.39 264.85,6.13 269.77,4.96 274.69,3.85 279.64,2.81 284.62,1.83 289.60,0.94 294.58,0.11 299.59,-0.65 304.60,-1.32 309.62,-1.94 314.65,-2.48 319.68,-2.95 324.73,-3.35 329.78,-3.67 334.83,-3.93 339.89,-4.11 344.94,-4.21 350.00,-4.25 355.06,-4.21 360.11,-4.11 365.17,-3.93 370.22,-3.67 375.27,-3.35 380.32,-2.95 385.35,-2.48 390.38,-1.94 395.40,-1.32 400.41,-0.65 405.42,0.11 410.40,0.94 415.38,1.83 420.36,2.81 425.31,3.85 430.23,4.96 435.15,6.13 440.06,7.39 444.94,8.71 449.81,10.10 454.64,11.56 459.47,13.09 464.27,14.69 469.05,16.35 473.80,18.09 478.52,19.89 483.23,21.75 487.90,23.70 492.54,25.70 497.16,27.76 501.75,29.90 506.31,32.10 510.83,34.36 515.31,36.69 519.78,39.08 524.20,41.54 528.58,44.06 532.93,46.64 537.25,49.28 541.52,51.98 545.39,54.51"/>
        <lane id="o_sw_o_se_1" index="1" disallow="pedestrian" speed="13.89" length="412.29" width="3.25" shape="156.14,56.64 159.90,54.19 164.14,51.51 168.42,48.89 172.74,46.33 177.09,43.83 181.48,41.38 185.91,39.01 190.36,36.70 194.85,34.45 199.37,32.27 203.93,30.15 208.52,28.10 213.13,26.11 217.76,24.18 222.43,22.34 227.12,20.55 231.83,18.82 236.58,17.17 241.34,15.58 246.13,14.07 250.93,12.62 255.76,11.23 260.61,9.93 265.48,8.68 270.36,7.52 275.25,6.41 280.17,5.38 285.10,4.41 290.04,3.53 294.99,2.71 299.96,1.95 304.93,1.28 309.91,0.67 314.91,0.13 319.91,-0.34 324.91,-0.73 329.93,-1.05 334.94,-1.30 339.96,-1.48 344.98,-1.58 350.00,-1.62 355.02,-1.58 360.04,-1.48 365.06,-1.30 370.07,-1.05 375.09,-0.73 380.09,-0.34 385.09,0.13 390.09,0.67 395.07,1.28 400.04,1.95 405.01,2.71 409.96,3.53 414.90,4.41 419.83,5.38 424.75,6.41 429.64,7.52 434.52,8.68 439.39,9.93 444.24,11.23 449.07,12.62 453.87,14.07 458.66,15.58 463.42,17.17 468.17,18.82 472.88,20.55 477.57,22.34 482.24,24.18 486.87,26.11 491.48,28.10 496.07,30.15 500.63,32.27 505.15,34.45 509.64,36.70 514.09,39.01 518.52,41.38 522.91,43.83 527.26,46.33 531.58,48.89 535.86,51.51 540.10,54.19 543.86,56.64"/>
    </edge>
    <edge id="o_sw_o_w" from="o_sw" to="o_w" priority="4" type="ring" shape="144.28,66.84 140.25,69.81 136.27,72.83 132.34,75.91 128.45,79.05 124.60,82.24 120.80,85.49 117.05,88.79 113.34,92.14 109.68,95.55 106.07,99.00 102.51,102.51 99.00,106.07 95.55,109.68 92.14,113.34 88.79,117.05 85.49,120.80 82.24,124.60 79.05,128.45 75.91,132.34 72.83,136.27 69.81,140.25 66.84,144.28 63.94,148.34 61.08,152.44 58.29,156.59 55.56,160.78 52.89,165.00 50.28,169.26 47.73,173.56 45.24,177.89 42.81,182.26 40.45,186.67 38.15,191.10 35.91,195.57 33.74,200.07 31.63,204.60 29.59,209.17 27.61,213.76 25.69,218.37 23.85,223.02 22.07,227.69 20.35,232.38 18.71,237.10 17.13,241.84 15.62,246.61 14.18,251.39 12.80,256.20 11.50,261.02 10.26,265.87 9.10,270.73 8.00,275.60 6.97,280.49 6.01,285.40 5.13,290.32 4.31,295.25 3.56,300.19 2.89,305.14 2.28,310.10 1.75,315.07 1.28,320.05 0.89,325.03 0.57,330.02 0.32,335.01 0.14,340.01 0.04,345.00 0.00,350.00 0.04,355.00 0.14,359.99 0.32,364.99 0.57,369.98 0.89,374.97 1.28,379.95 1.75,384.93 2.28,389.90 2.89,394.86 3.56,399.81 4.31,404.75 5.13,409.68 6.01,414.60 6.97,419.51 8.00,424.40 9.10,429.27 10.26,434.13 11.50,438.98 12.80,443.80 14.18,448.61 15.62,453.39 17.13,458.16">
        <lane id="o_sw_o_w_0" index="0" allow="pedestrian" speed="13.89" length="405.17" width="2.00" shape="134.47,79.65 131.14,82.34 127.34,85.49 123.59,88.70 119.88,91.96 116.21,95.27 112.60,98.64 109.03,102.05 105.52,105.52 102.05,109.03 98.64,112.60 95.27,116.21 91.96,119.88 88.70,123.59 85.49,127.34 82.34,131.14 79.24,134.99 76.20,138.87 73.21,142.80 70.28,146.78 67.41,150.79 64.59,154.84 61.83,158.94 59.14,163.08 56.50,167.25 53.92,171.45 51.40,175.70 48.94,179.98 46.54,184.30 44.21,188.65 41.94,193.03 39.72,197.45 37.58,201.89 35.50,206.36 33.48,210.88 31.52,215.42 29.63,219.97 27.81,224.56 26.05,229.18 24.35,233.81 22.73,238.47 21.17,243.15 19.68,247.86 18.26,252.59 16.89,257.34 15.61,262.10 14.39,266.89 13.24,271.69 12.15,276.51 11.13,281.34 10.19,286.18 9.32,291.04 8.51,295.92 7.77,300.79 7.10,305.68 6.50,310.58 5.98,315.49 5.51,320.42 5.13,325.33 4.81,330.26 4.57,335.19 4.39,340.13 4.29,345.06 4.25,350.00 4.29,354.94 4.39,359.87 4.57,364.81 4.81,369.74 5.13,374.67 5.51,379.58 5.98,384.51 6.50,389.42 7.10,394.32 7.77,399.21 8.51,404.08 9.32,408.96 10.19,413.82 11.13,418.66 12.15,423.49 13.24,428.31 14.39,433.11 15.61,437.90 16.72,442.02"/>
        <lane id="o_sw_o_w_1" index="1" disallow="pedestrian" speed="13.89" length="405.17" width="3.25" shape="132.91,77.54 129.48,80.31 125.65,83.48 121.86,86.72 118.13,90.00 114.44,93.34 110.80,96.73 107.20,100.17 103.66,103.66 100.17,107.20 96.73,110.80 93.34,114.44 90.00,118.13 86.72,121.86 83.48,125.65 80.31,129.48 77.18,133.35 74.12,137.26 71.11,141.22 68.16,145.23 65.27,149.28 62.42,153.36 59.65,157.49 56.93,161.66 54.27,165.86 51.67,170.10 49.13,174.38 46.65,178.69 44.24,183.04 41.89,187.43 39.60,191.84 37.37,196.29 35.21,200.77 33.11,205.27 31.08,209.82 29.11,214.39 27.20,218.98 25.36,223.61 23.59,228.26 21.88,232.93 20.25,237.62 18.68,242.34 17.17,247.09 15.74,251.85 14.37,256.64 13.07,261.43 11.84,266.26 10.68,271.10 9.59,275.95 8.56,280.81 7.61,285.70 6.73,290.60 5.91,295.51 5.17,300.42 4.50,305.35 3.89,310.29 3.37,315.23 2.90,320.19 2.51,325.15 2.19,330.11 1.94,335.08 1.76,340.06 1.66,345.02 1.62,350.00 1.66,354.98 1.76,359.94 1.94,364.92 2.19,369.89 2.51,374.85 2.90,379.81 3.37,384.77 3.89,389.71 4.50,394.65 5.17,399.58 5.91,404.49 6.73,409.40 7.61,414.30 8.56,419.19 9.59,424.05 10.68,428.90 11.84,433.74 13.07,438.57 14.22,442.81"/>
    </edge>
    <edge id="o_w_m_w" from="o_w" to="m_w" priority="3" type="radial">
        <lane id="o_w_m_w_0" index="0" allow="pedestrian" speed="13.89" length="150.32" width="2.00" shape="26.58,447.23 169.52,400.73"/>
        <lane id="o_w_m_w_1" index="1" disallow="pedestrian" speed="13.89" length="150.32" width="3.25" shape="27.39,449.73 170.33,403.23"/>
        <lane id="o_w_m_w_2" index="2" disallow="pedestrian" speed="13.89" length="150.32" width="3.25" shape="28.40,452.82 171.34,406.32"/>
    </edge>
    <edge id="o_w_o_n" from="o_w" to="o_n" priority="4" type="ring" shape="17.13,458.16 18.71,462.90 20.35,467.62 22.07,472.31 23.85,476.98 25.69,481.63 27.61,486.24 29.59,490.83 31.63,495.40 33.74,499.93 35.91,504.43 38.15,508.90 40.45,513.33 42.81,517.74 45.24,522.11 47.73,526.44 50.28,530.74 52.89,535.00 55.56,539.22 58.29,543.41 61.08,547.56 63.94,551.66 66.84,555.72 69.81,559.75 72.83,563.73 75.91,567.66 79.05,571.55 82.24,575.40 85.49,579.20 88.79,582.95 92.14,586.66 95.55,590.32 99.00,593.93 102.51,597.49 106.07,601.00 109.68,604.45 113.34,607.86 117.05,611.21 120.80,614.51 124.60,617.76 128.45,620.95 132.34,624.09 136.27,627.17 140.25,630.19 144.28,633.16 148.34,636.06 152.44,638.92 156.59,641.71 160.78,644.44 165.00,647.11 169.26,649.72 173.56,652.27 177.89,654.76 182.26,657.19 186.67,659.55 191.10,661.85 195.57,664.09 200.07,666.26 204.60,668.37 209.17,670.41 213.76,672.39 218.37,674.31 223.02,676.15 227.69,677.93 232.38,679.65 237.10,681.29 241.84,682.87 246.61,684.38 251.39,685.82 256.20,687.20 261.02,688.50 265.87,689.74 270.73,690.90 275.60,692.00 280.49,693.03 285.40,693.99 290.32,694.87 295.25,695.69 300.19,696.44 305.14,697.11 310.10,697.72 315.07,698.25 320.05,698.72 325.03,699.11 330.02,699.43 335.01,699.68 340.01,699.86 345.00,699.96 350.00,700.00">
        <lane id="o_w_o_n_0" index="0" allow="pedestrian" speed="13.89" length="405.06" width="2.00" shape="26.31,471.51 27.81,475.44 29.63,480.03 31.52,484.58 33.48,489.12 35.50,493.64 37.58,498.11 39.72,502.55 41.94,506.97 44.21,511.35 46.54,515.70 48.94,520.02 51.40,524.30 53.92,528.55 56.50,532.75 59.14,536.92 61.83,541.06 64.59,545.16 67.41,549.21 70.28,553.22 73.21,557.20 76.20,561.13 79.24,565.01 82.34,568.86 85.49,572.66 88.70,576.41 91.96,580.12 95.27,583.79 98.64,587.40 102.05,590.97 105.52,594.48 109.03,597.95 112.60,601.36 116.21,604.73 119.88,608.04 123.59,611.30 127.34,614.51 131.14,617.66 134.99,620.76 138.87,623.80 142.80,626.79 146.78,629.72 150.79,632.59 154.84,635.41 158.94,638.17 163.08,640.86 167.25,643.50 171.45,646.08 175.70,648.60 179.98,651.06 184.30,653.46 188.65,655.79 193.03,658.06 197.45,660.28 201.89,662.42 206.36,664.50 210.88,666.52 215.42,668.48 219.97,670.37 224.56,672.19 229.18,673.95 233.81,675.65 238.47,677.27 243.15,678.83 247.86,680.32 252.59,681.74 257.34,683.11 262.10,684.39 266.89,685.61 271.69,686.76 276.51,687.85 281.34,688.87 286.18,689.81 291.04,690.68 295.92,691.49 300.79,692.23 305.68,692.90 310.58,693.50 315.49,694.02 320.42,694.49 325.33,694.87 330.26,695.19 334.50,695.40"/>
        <lane id="o_w_o_n_1" index="1" disallow="pedestrian" speed="13.89" length="405.06" width="3.25" shape="23.82,472.34 25.36,476.39 27.20,481.02 29.11,485.61 31.08,490.18 33.11,494.73 35.21,499.23 37.37,503.71 39.60,508.16 41.89,512.57 44.24,516.96 46.65,521.31 49.13,525.62 51.67,529.90 54.27,534.14 56.93,538.34 59.65,542.51 62.42,546.64 65.27,550.72 68.16,554.77 71.11,558.78 74.12,562.74 77.18,566.65 80.31,570.52 83.48,574.35 86.72,578.14 90.00,581.87 93.34,585.56 96.73,589.20 100.17,592.80 103.66,596.34 107.20,599.83 110.80,603.27 114.44,606.66 118.13,610.00 121.86,613.28 125.65,616.52 129.48,619.69 133.35,622.82 137.26,625.88 141.22,628.89 145.23,631.84 149.28,634.73 153.36,637.58 157.49,640.35 161.66,643.07 165.86,645.73 170.10,648.33 174.38,650.87 178.69,653.35 183.04,655.76 187.43,658.11 191.84,660.40 196.29,662.63 200.77,664.79 205.27,666.89 209.82,668.92 214.39,670.89 218.98,672.80 223.61,674.64 228.26,676.41 232.93,678.12 237.62,679.75 242.34,681.32 247.09,682.83 251.85,684.26 256.64,685.63 261.43,686.93 266.26,688.16 271.10,689.32 275.95,690.41 280.81,691.44 285.70,692.39 290.60,693.27 295.51,694.09 300.42,694.83 305.35,695.50 310.29,696.11 315.23,696.63 320.19,697.10 325.15,697.49 330.11,697.81 334.48,698.03"/>
    </edge>
    <edge id="o_w_o_sw" from="o_w" to="o_sw" priority="4" type="ring" shape="17.13,458.16 15.62,453.39 14.18,448.61 12.80,443.80 11.50,438.98 10.26,434.13 9.10,429.27 8.00,424.40 6.97,419.51 6.01,414.60 5.13,409.68 4.31,404.75 3.56,399.81 2.89,394.86 2.28,389.90 1.75,384.93 1.28,379.95 0.89,374.97 0.57,369.98 0.32,364.99 0.14,359.99 0.04,355.00 0.00,350.00 0.04,345.00 0.14,340.01 0.32,335.01 0.57,330.02 0.89,325.03 1.28,320.05 1.75,315.07 2.28,310.10 2.89,305.14 3.56,300.19 4.31,295.25 5.13,290.32 6.01,285.40 6.97,280.49 8.00,275.60 9.10,270.73 10.26,265.87 11.50,261.02 12.80,256.20 14.18,251.39 15.62,246.61 17.13,241.84 18.71,237.10 20.35,232.38 22.07,227.69 23.85,223.02 25.69,218.37 27.61,213.76 29.59,209.17 31.63,204.60 33.74,200.07 35.91,195.57 38.15,191.10 40.45,186.67 42.81,182.26 45.24,177.89 47.73,173.56 50.28,169.26 52.89,165.00 55.56,160.78 58.29,156.59 61.08,152.44 63.94,148.34 66.84,144.28 69.81,140.25 72.83,136.27 75.91,132.34 79.05,128.45 82.24,124.60 85.49,120.80 88.79,117.05 92.14,113.34 95.55,109.68 99.00,106.07 102.51,102.51 106.07,99.00 109.68,95.55 113.34,92.14 117.05,88.79 120.80,85.49 124.60,82.24 128.45,79.05 132.34,75.91 136.27,72.83 140.25,69.81 144.28,66.84">
        <lane id="o_w_o_sw_0" index="0" allow="pedestrian" speed="13.89" length="412.47" width="2.00" shape="8.61,444.59 7.39,440.06 6.13,435.15 4.96,430.23 3.85,425.31 2.81,420.36 1.83,415.38 0.94,410.40 0.11,405.42 -0.65,400.41 -1.32,395.40 -1.94,390.38 -2.48,385.35 -2.95,380.32 -3.35,375.27 -3.67,370.22 -3.93,365.17 -4.11,360.11 -4.21,355.06 -4.25,350.00 -4.21,344.94 -4.11,339.89 -3.93,334.83 -3.67,329.78 -3.35,324.73 -2.95,319.68 -2.48,314.65 -1.94,309.62 -1.32,304.60 -0.65,299.59 0.11,294.58 0.94,289.60 1.83,284.62 2.81,279.64 3.85,274.69 4.96,269.77 6.13,264.85 7.39,259.94 8.71,255.06 10.10,250.19 11.56,245.36 13.09,240.53 14.69,235.73 16.35,230.95 18.09,226.20 19.89,221.48 21.75,216.77 23.70,212.10 25.70,207.46 27.76,202.84 29.90,198.25 32.10,193.69 34.36,189.17 36.69,184.69 39.08,180.22 41.54,175.80 44.06,171.42 46.64,167.07 49.28,162.75 51.98,158.48 54.75,154.24 57.57,150.04 60.47,145.89 63.40,141.78 66.41,137.70 69.46,133.67 72.58,129.69 75.76,125.76 78.99,121.86 82.28,118.01 85.62,114.22 89.01,110.47 92.46,106.76 95.95,103.11 99.50,99.50 103.11,95.95 106.76,92.46 110.47,89.01 114.22,85.62 118.01,82.28 121.86,78.99 125.76,75.76 129.42,72.80"/>
        <lane id="o_w_o_sw_1" index="1" disallow="pedestrian" speed="13.89" length="412.47" width="3.25" shape="11.12,443.79 9.93,439.39 8.68,434.52 7.52,429.64 6.41,424.75 5.38,419.83 4.41,414.90 3.53,409.96 2.71,405.01 1.95,400.04 1.28,395.07 0.67,390.09 0.13,385.09 -0.34,380.09 -0.73,375.09 -1.05,370.07 -1.30,365.06 -1.48,360.04 -1.58,355.02 -1.62,350.00 -1.58,344.98 -1.48,339.96 -1.30,334.94 -1.05,329.93 -0.73,324.91 -0.34,319.91 0.13,314.91 0.67,309.91 1.28,304.93 1.95,299.96 2.71,294.99 3.53,290.04 4.41,285.10 5.38,280.17 6.41,275.25 7.52,270.36 8.68,265.48 9.93,260.61 11.23,255.76 12.62,250.93 14.07,246.13 15.58,241.34 17.17,236.58 18.82,231.83 20.55,227.12 22.34,222.43 24.18,217.76 26.11,213.13 28.10,208.52 30.15,203.93 32.27,199.37 34.45,194.85 36.70,190.36 39.01,185.91 41.38,181.48 43.83,177.09 46.33,172.74 48.89,168.42 51.51,164.14 54.19,159.90 56.93,155.69 59.74,151.52 62.61,147.40 65.52,143.33 68.51,139.28 71.54,135.28 74.64,131.33 77.79,127.42 81.00,123.55 84.26,119.74 87.58,115.97 90.94,112.24 94.37,108.56 97.83,104.94 101.36,101.36 104.94,97.83 108.56,94.37 112.24,90.94 115.97,87.58 119.74,84.26 123.55,81.00 127.42,77.79 130.98,74.92"/>
    </edge>
    <edge id="rb_e_m_e" from="rb_e" to="m_e" priority="3" type="spoke">
        <lane id="rb_e_m_e_0" index="0" allow="pedestrian" speed="11.11" length="127.53" width="2.00" shape="384.77,356.79 506.05,396.21"/>
        <lane id="rb_e_m_e_1" index="1" disallow="pedestrian" speed="11.11" length="127.53" width="3.25" shape="383.95,359.29 505.24,398.71"/>
    </edge>
    <edge id="rb_e_rb_n" from="rb_e" to="rb_n" priority="5" type="roundabout" spreadType="center" shape="374.72,358.08 374.02,359.95 373.17,361.80 372.17,363.58 371.04,365.28 369.77,366.89 368.39,368.39 366.89,369.77 365.28,371.04 363.58,372.17 361.80,373.17 359.95,374.02 358.04,374.73 356.07,375.28 354.07,375.68 352.04,375.92 350.04,376.00">
        <lane id="rb_e_rb_n_0" index="0" allow="pedestrian" speed="8.33" length="9.70" width="2.00" shape="370.71,368.82 369.80,369.80 368.19,371.29 366.45,372.66 364.63,373.88 362.71,374.95 361.52,375.51"/>
        <lane id="rb_e_rb_n_1" index="1" disallow="pedestrian" speed="8.33" length="9.70" width="4.00" shape="367.72,367.64 366.24,369.01 364.69,370.23 363.06,371.32 361.32,372.30"/>
    </edge>
    <edge id="rb_n_m_n" from="rb_n" to="m_n" priority="3" type="spoke">
        <lane id="rb_n_m_n_0" index="0" allow="pedestrian" speed="11.11" length="127.55" width="2.00" shape="354.25,385.14 354.25,512.70"/>
        <lane id="rb_n_m_n_1" index="1" disallow="pedestrian" speed="11.11" length="127.55" width="3.25" shape="351.62,385.14 351.62,512.70"/>
    </edge>
    <edge id="rb_n_rb_w" from="rb_n" to="rb_w" priority="5" type="roundabout" spreadType="center" shape="349.96,376.00 347.96,375.92 345.93,375.68 343.93,375.28 341.96,374.73 340.05,374.02 338.20,373.17 336.42,372.17 334.72,371.04 333.11,369.77 331.61,368.39 330.23,366.89 328.96,365.28 327.83,363.58 326.83,361.80 325.98,359.95 325.28,358.08">
        <lane id="rb_n_rb_w_0" index="0" allow="pedestrian" speed="8.33" length="9.70" width="2.00" shape="338.48,375.51 337.29,374.95 335.37,373.88 333.55,372.66 331.81,371.29 330.20,369.80 329.29,368.82"/>
        <lane id="rb_n_rb_w_1" index="1" disallow="pedestrian" speed="8.33" length="9.70" width="4.00" shape="338.68,372.30 336.94,371.32 335.31,370.23 333.76,369.01 332.28,367.64"/>
    </edge>
    <edge id="rb_se_m_se" from="rb_se" to="m_se" priority="3" type="spoke">
        <lane id="rb_se_m_se_0" index="0" allow="pedestrian" speed="11.11" length="127.51" width="2.00" shape="367.25,319.06 442.19,215.90"/>
        <lane id="rb_se_m_se_1" index="1" disallow="pedestrian" speed="11.11" length="127.51" width="3.25" shape="369.37,320.60 444.32,217.44"/>
    </edge>
    <edge id="rb_se_rb_e" from="rb_se" to="rb_e" priority="5" type="roundabout" spreadType="center" shape="365.31,328.98 366.89,330.23 368.39,331.61 369.77,333.11 371.04,334.72 372.17,336.42 373.17,338.20 374.02,340.05 374.73,341.96 375.28,343.93 375.68,345.93 375.92,347.96 376.00,350.00 375.92,352.04 375.68,354.07 375.28,356.07 374.74,358.00">
        <lane id="rb_se_rb_e_0" index="0" allow="pedestrian" speed="8.33" length="9.59" width="2.00" shape="374.33,336.17 374.95,337.29 375.87,339.28 376.64,341.34 377.23,343.46 377.66,345.62 377.80,346.89"/>
        <lane id="rb_se_rb_e_1" index="1" disallow="pedestrian" speed="8.33" length="9.59" width="4.00" shape="372.28,338.65 373.10,340.43 373.78,342.27 374.31,344.16 374.69,346.09"/>
    </edge>
    <edge id="rb_sw_m_sw" from="rb_sw" to="m_sw" priority="3" type="spoke">
        <lane id="rb_sw_m_sw_0" index="0" allow="pedestrian" speed="11.11" length="127.51" width="2.00" shape="325.87,324.05 250.93,220.90"/>
        <lane id="rb_sw_m_sw_1" index="1" disallow="pedestrian" speed="11.11" length="127.51" width="3.25" shape="328.00,322.51 253.06,219.35"/>
    </edge>
    <edge id="rb_sw_rb_se" from="rb_sw" to="rb_se" priority="5" type="roundabout" spreadType="center" shape="334.75,328.94 336.42,327.83 338.20,326.83 340.05,325.98 341.96,325.27 343.93,324.72 345.93,324.32 347.96,324.08 350.00,324.00 352.04,324.08 354.07,324.32 356.07,324.72 358.04,325.27 359.95,325.98 361.80,326.83 363.58,327.83 365.25,328.94">
        <lane id="rb_sw_rb_se_0" index="0" allow="pedestrian" speed="8.33" length="9.67" width="2.00" shape="344.33,322.60 345.62,322.34 347.80,322.09 350.00,322.00 352.20,322.09 354.38,322.34 355.67,322.60"/>
        <lane id="rb_sw_rb_se_1" index="1" disallow="pedestrian" speed="8.33" length="9.67" width="4.00" shape="346.06,325.32 348.04,325.08 350.00,325.00 351.96,325.08 353.94,325.32"/>
    </edge>
    <edge id="rb_w_m_w" from="rb_w" to="m_w" priority="3" type="spoke">
        <lane id="rb_w_m_w_0" index="0" allow="pedestrian" speed="11.11" length="127.53" width="2.00" shape="317.86,364.88 196.57,404.29"/>
        <lane id="rb_w_m_w_1" index="1" disallow="pedestrian" speed="11.11" length="127.53" width="3.25" shape="317.05,362.38 195.76,401.80"/>
    </edge>
    <edge id="rb_w_rb_sw" from="rb_w" to="rb_sw" priority="5" type="roundabout" spreadType="center" shape="325.26,358.00 324.72,356.07 324.32,354.07 324.08,352.04 324.00,350.00 324.08,347.96 324.32,345.93 324.72,343.93 325.27,341.96 325.98,340.05 326.83,338.20 327.83,336.42 328.96,334.72 330.23,333.11 331.61,331.61 333.11,330.23 334.69,328.98">
        <lane id="rb_w_rb_sw_0" index="0" allow="pedestrian" speed="8.33" length="9.59" width="2.00" shape="322.20,346.89 322.34,345.62 322.77,343.46 323.36,341.34 324.13,339.28 325.05,337.29 325.67,336.17"/>
        <lane id="rb_w_rb_sw_1" index="1" disallow="pedestrian" speed="8.33" length="9.59" width="4.00" shape="325.31,346.09 325.69,344.16 326.22,342.27 326.90,340.43 327.72,338.65"/>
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

    <junction id="m_e" type="traffic_light" x="521.20" y="405.60" incLanes="o_e_m_e_0 o_e_m_e_1 o_e_m_e_2 m_se_m_e_0 m_se_m_e_1 rb_e_m_e_0 rb_e_m_e_1 m_n_m_e_0 m_n_m_e_1 :m_e_w1_0 :m_e_w2_0 :m_e_w3_0 :m_e_w0_0" intLanes=":m_e_13_0 :m_e_1_0 :m_e_14_0 :m_e_15_0 :m_e_16_0 :m_e_17_0 :m_e_18_0 :m_e_7_0 :m_e_7_1 :m_e_19_0 :m_e_20_0 :m_e_21_0 :m_e_22_0 :m_e_c0_0 :m_e_c1_0 :m_e_c2_0 :m_e_c3_0" shape="525.53,415.95 530.79,399.78 527.99,398.43 526.72,397.45 525.53,396.29 524.43,394.93 523.41,393.37 522.47,391.61 521.61,389.66 520.84,387.52 510.86,390.76 511.38,393.29 511.32,394.22 511.04,394.94 510.54,395.44 509.82,395.72 508.89,395.78 507.73,395.63 506.36,395.26 503.12,405.24 505.47,406.30 506.19,406.90 506.61,407.55 506.72,408.25 506.52,409.00 506.02,409.79 505.22,410.63 504.12,411.52 510.29,420.02 512.17,418.74 514.01,417.66 515.80,416.79 517.54,416.13 519.23,415.68 520.88,415.44 522.48,415.40 524.03,415.57" radius="7.00">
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
    <junction id="m_n" type="traffic_light" x="350.00" y="530.00" incLanes="o_n_m_n_0 o_n_m_n_1 o_n_m_n_2 m_e_m_n_0 m_e_m_n_1 rb_n_m_n_0 rb_n_m_n_1 m_w_m_n_0 m_w_m_n_1 :m_n_w1_0 :m_n_w2_0 :m_n_w3_0 :m_n_w0_0" intLanes=":m_n_13_0 :m_n_1_0 :m_n_14_0 :m_n_15_0 :m_n_16_0 :m_n_17_0 :m_n_18_0 :m_n_7_0 :m_n_7_1 :m_n_19_0 :m_n_20_0 :m_n_21_0 :m_n_22_0 :m_n_c0_0 :m_n_c1_0 :m_n_c2_0 :m_n_c3_0" shape="341.50,537.31 358.50,537.31 358.92,534.24 359.45,532.73 360.20,531.24 361.15,529.77 362.32,528.32 363.69,526.89 365.28,525.47 367.09,524.07 360.91,515.58 358.68,516.86 357.77,517.09 357.00,517.04 356.37,516.72 355.88,516.13 355.53,515.26 355.32,514.11 355.25,512.70 344.75,512.70 344.47,515.26 344.12,516.13 343.63,516.72 343.00,517.04 342.23,517.09 341.32,516.86 340.28,516.36 339.09,515.58 332.91,524.07 334.72,525.47 336.31,526.89 337.68,528.32 338.85,529.77 339.80,531.24 340.55,532.73 341.08,534.24 341.39,535.77" radius="7.00">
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
    <junction id="m_se" type="traffic_light" x="455.80" y="204.40" incLanes="m_e_m_se_0 m_e_m_se_1 o_se_m_se_0 o_se_m_se_1 o_se_m_se_2 m_sw_m_se_0 m_sw_m_se_1 rb_se_m_se_0 rb_se_m_se_1 :m_se_w1_0 :m_se_w2_0 :m_se_w3_0 :m_se_w0_0" intLanes=":m_se_13_0 :m_se_14_0 :m_se_15_0 :m_se_16_0 :m_se_4_0 :m_se_17_0 :m_se_18_0 :m_se_19_0 :m_se_20_0 :m_se_21_0 :m_se_10_0 :m_se_10_1 :m_se_22_0 :m_se_c0_0 :m_se_c1_0 :m_se_c2_0 :m_se_c3_0" shape="456.16,222.48 466.14,219.23 465.50,217.04 465.05,214.97 464.78,213.00 464.69,211.14 464.78,209.39 465.06,207.74 465.51,206.21 466.15,204.79 466.98,203.47 453.22,193.49 451.07,195.72 449.76,196.63 448.28,197.40 446.65,198.03 444.85,198.52 442.89,198.87 440.77,199.08 438.50,199.15 438.50,209.65 441.06,209.93 441.93,210.28 442.52,210.77 442.84,211.40 442.89,212.17 442.66,213.08 442.16,214.12 441.38,215.31 449.88,221.48 451.61,219.58 452.40,219.08 453.15,218.88 453.85,218.99 454.50,219.41 455.10,220.13 455.65,221.15" radius="7.00">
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
    <junction id="m_sw" type="traffic_light" x="244.20" y="204.40" incLanes="rb_sw_m_sw_0 rb_sw_m_sw_1 m_se_m_sw_0 m_se_m_sw_1 o_sw_m_sw_0 o_sw_m_sw_1 o_sw_m_sw_2 m_w_m_sw_0 m_w_m_sw_1 :m_sw_w1_0 :m_sw_w2_0 :m_sw_w3_0 :m_sw_w0_0" intLanes=":m_sw_13_0 :m_sw_1_0 :m_sw_1_1 :m_sw_14_0 :m_sw_15_0 :m_sw_16_0 :m_sw_17_0 :m_sw_18_0 :m_sw_8_0 :m_sw_19_0 :m_sw_20_0 :m_sw_21_0 :m_sw_22_0 :m_sw_c0_0 :m_sw_c1_0 :m_sw_c2_0 :m_sw_c3_0" shape="250.12,221.48 258.62,215.31 257.34,213.08 257.11,212.17 257.16,211.40 257.48,210.77 258.07,210.28 258.94,209.93 260.08,209.72 261.50,209.65 261.50,199.15 259.23,199.08 257.11,198.87 255.15,198.52 253.35,198.03 251.72,197.40 250.24,196.63 248.93,195.72 247.77,194.67 246.78,193.49 233.02,203.47 234.49,206.21 234.94,207.74 235.22,209.39 235.31,211.14 235.22,213.00 234.95,214.97 234.50,217.04 233.86,219.23 243.84,222.48 244.90,220.13 245.50,219.41 246.15,218.99 246.85,218.88 247.60,219.08 248.39,219.58 249.23,220.38" radius="7.00">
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
    <junction id="m_w" type="traffic_light" x="178.80" y="405.60" incLanes="m_n_m_w_0 m_n_m_w_1 rb_w_m_w_0 rb_w_m_w_1 m_sw_m_w_0 m_sw_m_w_1 o_w_m_w_0 o_w_m_w_1 o_w_m_w_2 :m_w_w1_0 :m_w_w2_0 :m_w_w3_0 :m_w_w0_0" intLanes=":m_w_13_0 :m_w_14_0 :m_w_15_0 :m_w_16_0 :m_w_4_0 :m_w_4_1 :m_w_17_0 :m_w_18_0 :m_w_19_0 :m_w_20_0 :m_w_21_0 :m_w_11_0 :m_w_22_0 :m_w_c0_0 :m_w_c1_0 :m_w_c2_0 :m_w_c3_0" shape="189.71,420.02 195.88,411.52 193.98,409.79 193.48,409.00 193.28,408.25 193.39,407.55 193.81,406.90 194.53,406.30 195.55,405.75 196.88,405.24 193.64,395.26 191.11,395.78 190.18,395.72 189.46,395.44 188.96,394.94 188.68,394.22 188.62,393.29 188.77,392.14 189.14,390.76 179.16,387.52 178.39,389.66 177.53,391.61 176.59,393.37 175.57,394.93 174.47,396.29 173.28,397.45 172.01,398.43 170.65,399.20 169.21,399.78 174.47,415.95 177.52,415.40 179.12,415.44 180.77,415.68 182.46,416.13 184.20,416.79 185.99,417.66 187.83,418.74" radius="7.00">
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
    <junction id="o_e" type="priority" x="682.90" y="458.20" incLanes="o_se_o_e_0 o_se_o_e_1 m_e_o_e_0 m_e_o_e_1 m_e_o_e_2 o_n_o_e_0 o_n_o_e_1 :o_e_w1_0 :o_e_w2_0 :o_e_w0_0" intLanes=":o_e_0_0 :o_e_6_0 :o_e_2_0 :o_e_3_0 :o_e_7_0 :o_e_5_0 :o_e_c0_0 :o_e_c1_0 :o_e_c2_0" shape="692.34,444.89 682.32,441.72 681.27,444.28 680.56,445.23 679.73,445.96 678.77,446.47 677.69,446.75 676.49,446.81 675.17,446.66 673.73,446.28 668.47,462.44 671.02,463.64 671.95,464.39 672.65,465.26 673.13,466.23 673.37,467.31 673.39,468.50 673.18,469.79 672.74,471.19 682.71,474.51 684.37,470.16 685.69,466.64 686.77,463.71 687.67,461.12 688.48,458.64 689.28,456.02 690.13,453.02 691.13,449.39" radius="7.00">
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
    <junction id="o_n" type="priority" x="350.00" y="700.00" incLanes="o_e_o_n_0 o_e_o_n_1 m_n_o_n_0 m_n_o_n_1 m_n_o_n_2 o_w_o_n_0 o_w_o_n_1 :o_n_w1_0 :o_n_w2_0 :o_n_w0_0" intLanes=":o_n_0_0 :o_n_6_0 :o_n_2_0 :o_n_3_0 :o_n_7_0 :o_n_5_0 :o_n_c0_0 :o_n_c1_0 :o_n_c2_0" shape="365.58,704.91 365.50,694.40 362.73,694.19 361.61,693.80 360.66,693.24 359.88,692.49 359.28,691.55 358.85,690.43 358.59,689.13 358.50,687.64 341.50,687.64 341.15,690.43 340.72,691.55 340.12,692.49 339.34,693.24 338.39,693.80 337.27,694.19 335.97,694.38 334.50,694.40 334.42,704.91 339.07,705.14 342.83,705.31 345.96,705.43 348.69,705.48 351.31,705.48 354.04,705.43 357.16,705.31 360.93,705.14" radius="7.00">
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
    <junction id="o_se" type="priority" x="555.70" y="66.80" incLanes="o_e_o_se_0 o_e_o_se_1 o_sw_o_se_0 o_sw_o_se_1 m_se_o_se_0 m_se_o_se_1 m_se_o_se_2 :o_se_w1_0 :o_se_w2_0 :o_se_w0_0" intLanes=":o_se_6_0 :o_se_1_0 :o_se_2_0 :o_se_7_0 :o_se_4_0 :o_se_5_0 :o_se_c0_0 :o_se_c1_0 :o_se_c2_0" shape="564.93,80.46 571.17,72.00 567.54,69.07 564.61,66.72 562.15,64.79 559.97,63.14 557.86,61.60 555.61,60.04 553.01,58.30 549.87,56.24 545.97,53.69 539.86,62.24 541.97,64.04 542.66,65.01 543.09,66.02 543.28,67.09 543.22,68.20 542.91,69.36 542.35,70.57 541.55,71.82 555.30,81.81 557.22,79.76 558.23,79.10 559.27,78.70 560.34,78.55 561.44,78.65 562.57,79.00 563.74,79.60" radius="7.00">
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
    <junction id="o_sw" type="priority" x="144.30" y="66.80" incLanes="m_sw_o_sw_0 m_sw_o_sw_1 m_sw_o_sw_2 o_se_o_sw_0 o_se_o_sw_1 o_w_o_sw_0 o_w_o_sw_1 :o_sw_w1_0 :o_sw_w2_0 :o_sw_w0_0" intLanes=":o_sw_0_0 :o_sw_1_0 :o_sw_6_0 :o_sw_3_0 :o_sw_4_0 :o_sw_7_0 :o_sw_c0_0 :o_sw_c1_0 :o_sw_c2_0" shape="144.70,81.81 158.45,71.82 157.09,69.36 156.78,68.20 156.72,67.09 156.91,66.02 157.34,65.01 158.03,64.04 158.96,63.12 160.14,62.24 154.03,53.69 150.13,56.24 146.99,58.30 144.39,60.04 142.14,61.60 140.03,63.14 137.85,64.79 135.40,66.72 132.46,69.07 128.83,72.00 135.07,80.46 137.43,79.00 138.56,78.65 139.66,78.55 140.73,78.70 141.77,79.10 142.78,79.76 143.75,80.66" radius="7.00">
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
    <junction id="o_w" type="priority" x="17.10" y="458.20" incLanes="o_n_o_w_0 o_n_o_w_1 m_w_o_w_0 m_w_o_w_1 m_w_o_w_2 o_sw_o_w_0 o_sw_o_w_1 :o_w_w1_0 :o_w_w2_0 :o_w_w0_0" intLanes=":o_w_0_0 :o_w_6_0 :o_w_2_0 :o_w_3_0 :o_w_7_0 :o_w_5_0 :o_w_c0_0 :o_w_c1_0 :o_w_c2_0" shape="17.29,474.51 27.26,471.19 26.61,468.50 26.63,467.31 26.87,466.23 27.35,465.26 28.05,464.39 28.98,463.64 30.14,462.99 31.53,462.44 26.27,446.28 23.51,446.81 22.31,446.75 21.23,446.47 20.27,445.96 19.44,445.23 18.73,444.28 18.14,443.11 17.68,441.72 7.66,444.89 8.87,449.39 9.87,453.02 10.72,456.02 11.52,458.64 12.33,461.12 13.23,463.71 14.31,466.64 15.63,470.16" radius="7.00">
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
    <junction id="rb_e" type="priority" x="373.80" y="357.70" incLanes="m_e_rb_e_0 m_e_rb_e_1 rb_se_rb_e_0 rb_se_rb_e_1 :rb_e_w1_0" intLanes=":rb_e_0_0 :rb_e_3_0 :rb_e_2_0 :rb_e_c0_0" shape="381.83,365.83 385.07,355.84 382.90,354.81 381.98,354.10 381.17,353.26 380.48,352.29 379.90,351.20 379.43,349.98 379.08,348.63 378.84,347.15 372.54,345.54 372.95,348.29 373.06,350.95 372.88,353.52 372.41,355.98 371.65,358.34 370.59,360.61 369.24,362.78 367.60,364.85 365.66,366.82 371.71,369.21 373.85,367.27 374.94,366.56 376.05,366.01 377.17,365.63 378.31,365.43 379.47,365.39 380.64,365.53" radius="6.65">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="rb_n" type="priority" x="350.00" y="375.00" incLanes="m_n_rb_n_0 m_n_rb_n_1 rb_e_rb_n_0 rb_e_rb_n_1 :rb_n_w1_0" intLanes=":rb_n_0_0 :rb_n_3_0 :rb_n_2_0 :rb_n_c0_0" shape="344.75,385.14 355.25,385.14 355.56,382.77 355.95,381.68 356.50,380.66 357.21,379.71 358.07,378.82 359.08,378.01 360.26,377.26 361.59,376.58 361.18,370.08 358.69,371.32 356.21,372.25 353.73,372.87 351.24,373.18 348.76,373.18 346.27,372.87 343.79,372.25 341.31,371.32 338.82,370.08 338.41,376.58 340.92,378.01 341.93,378.82 342.79,379.71 343.50,380.66 344.05,381.68 344.44,382.77 344.67,383.92" radius="6.64">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="rb_se" type="priority" x="364.70" y="329.80" incLanes="m_se_rb_se_0 m_se_rb_se_1 rb_sw_rb_se_0 rb_sw_rb_se_1 :rb_se_w1_0" intLanes=":rb_se_0_0 :rb_se_3_0 :rb_se_2_0 :rb_se_c0_0" shape="370.87,340.37 375.01,335.34 373.82,332.71 373.48,331.45 373.31,330.22 373.30,329.03 373.46,327.88 373.78,326.76 374.28,325.68 374.94,324.64 366.44,318.47 364.79,320.21 363.83,320.86 362.79,321.37 361.65,321.72 360.43,321.94 359.13,322.00 357.73,321.92 356.25,321.69 352.75,327.19 355.49,327.65 358.05,328.36 360.43,329.32 362.62,330.53 364.63,332.00 366.47,333.71 368.12,335.68 369.58,337.90" radius="6.66">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="rb_sw" type="priority" x="335.30" y="329.80" incLanes="m_sw_rb_sw_0 m_sw_rb_sw_1 rb_w_rb_sw_0 rb_w_rb_sw_1 :rb_sw_w1_0" intLanes=":rb_sw_0_0 :rb_sw_3_0 :rb_sw_2_0 :rb_sw_c0_0" shape="347.25,327.19 343.75,321.69 340.87,322.00 339.57,321.94 338.35,321.72 337.21,321.37 336.17,320.86 335.21,320.21 334.34,319.41 333.56,318.47 325.06,324.64 326.22,326.76 326.54,327.88 326.70,329.03 326.69,330.22 326.52,331.45 326.18,332.71 325.67,334.01 324.99,335.34 329.13,340.37 330.42,337.90 331.88,335.68 333.53,333.71 335.37,332.00 337.38,330.53 339.57,329.32 341.95,328.36 344.51,327.65" radius="6.66">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="1"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="rb_w" type="priority" x="326.20" y="357.70" incLanes="rb_n_rb_w_0 rb_n_rb_w_1 m_w_rb_w_0 m_w_rb_w_1 :rb_w_w0_0" intLanes=":rb_w_3_0 :rb_w_1_0 :rb_w_2_0 :rb_w_c0_0" shape="328.29,369.21 334.34,366.82 332.40,364.85 330.76,362.78 329.41,360.61 328.35,358.34 327.59,355.98 327.12,353.52 326.94,350.95 327.05,348.29 327.46,345.54 321.16,347.15 320.57,349.98 320.10,351.20 319.52,352.29 318.83,353.26 318.02,354.10 317.10,354.81 316.07,355.39 314.93,355.84 318.17,365.83 320.53,365.39 321.69,365.43 322.83,365.63 323.95,366.01 325.06,366.56 326.15,367.27 327.23,368.16" radius="6.65">
        <request index="0" response="1000" foes="1000" cont="1"/>
        <request index="1" response="0000" foes="0100" cont="0"/>
        <request index="2" response="1010" foes="1010" cont="0"/>
        <request index="3" response="0000" foes="0101" cont="0"/>
    </junction>

    <junction id=":m_e_13_0" type="internal" x="511.58" y="414.98" incLanes=":m_e_0_0" intLanes=":m_e_4_0 :m_e_9_0 :m_e_c0_0 :m_e_c3_0"/>
    <junction id=":m_e_14_0" type="internal" x="524.62" y="407.64" incLanes=":m_e_2_0 rb_e_m_e_1" intLanes=":m_e_4_0 :m_e_5_0 :m_e_6_0 :m_e_7_0 :m_e_7_1 :m_e_11_0 :m_e_12_0 :m_e_c0_0 :m_e_c1_0"/>
    <junction id=":m_e_15_0" type="internal" x="526.04" y="401.44" incLanes=":m_e_3_0" intLanes=":m_e_7_0 :m_e_7_1 :m_e_12_0 :m_e_c0_0 :m_e_c1_0"/>
    <junction id=":m_e_16_0" type="internal" x="511.09" y="414.31" incLanes=":m_e_4_0" intLanes=":m_e_0_0 :m_e_1_0 :m_e_2_0 :m_e_7_0 :m_e_7_1 :m_e_9_0 :m_e_12_0 :m_e_c1_0 :m_e_c3_0"/>
    <junction id=":m_e_17_0" type="internal" x="518.07" y="395.29" incLanes=":m_e_5_0 m_n_m_e_1" intLanes=":m_e_1_0 :m_e_2_0 :m_e_7_0 :m_e_7_1 :m_e_9_0 :m_e_10_0 :m_e_11_0 :m_e_c1_0 :m_e_c2_0"/>
    <junction id=":m_e_18_0" type="internal" x="515.06" y="393.60" incLanes=":m_e_6_0" intLanes=":m_e_2_0 :m_e_11_0 :m_e_c1_0 :m_e_c2_0"/>
    <junction id=":m_e_19_0" type="internal" x="509.96" y="401.45" incLanes=":m_e_9_0 o_e_m_e_1" intLanes=":m_e_0_0 :m_e_1_0 :m_e_4_0 :m_e_5_0 :m_e_11_0 :m_e_12_0 :m_e_c2_0 :m_e_c3_0"/>
    <junction id=":m_e_20_0" type="internal" x="507.89" y="403.51" incLanes=":m_e_10_0" intLanes=":m_e_1_0 :m_e_5_0 :m_e_c2_0 :m_e_c3_0"/>
    <junction id=":m_e_21_0" type="internal" x="515.05" y="393.61" incLanes=":m_e_11_0" intLanes=":m_e_1_0 :m_e_2_0 :m_e_5_0 :m_e_6_0 :m_e_7_0 :m_e_7_1 :m_e_9_0 :m_e_c1_0 :m_e_c3_0"/>
    <junction id=":m_e_22_0" type="internal" x="509.59" y="412.27" incLanes=":m_e_12_0 m_se_m_e_1" intLanes=":m_e_1_0 :m_e_2_0 :m_e_3_0 :m_e_4_0 :m_e_7_0 :m_e_7_1 :m_e_9_0 :m_e_c0_0 :m_e_c3_0"/>
    <junction id=":m_n_13_0" type="internal" x="338.10" y="523.74" incLanes=":m_n_0_0" intLanes=":m_n_4_0 :m_n_9_0 :m_n_c0_0 :m_n_c3_0"/>
    <junction id=":m_n_14_0" type="internal" x="349.12" y="533.88" incLanes=":m_n_2_0 rb_n_m_n_1" intLanes=":m_n_4_0 :m_n_5_0 :m_n_6_0 :m_n_7_0 :m_n_7_1 :m_n_11_0 :m_n_12_0 :m_n_c0_0 :m_n_c1_0"/>
    <junction id=":m_n_15_0" type="internal" x="355.46" y="533.31" incLanes=":m_n_3_0" intLanes=":m_n_7_0 :m_n_7_1 :m_n_12_0 :m_n_c0_0 :m_n_c1_0"/>
    <junction id=":m_n_16_0" type="internal" x="338.59" y="523.07" incLanes=":m_n_4_0" intLanes=":m_n_0_0 :m_n_1_0 :m_n_2_0 :m_n_7_0 :m_n_7_1 :m_n_9_0 :m_n_12_0 :m_n_c1_0 :m_n_c3_0"/>
    <junction id=":m_n_17_0" type="internal" x="358.84" y="523.84" incLanes=":m_n_5_0 m_w_m_n_1" intLanes=":m_n_1_0 :m_n_2_0 :m_n_7_0 :m_n_7_1 :m_n_9_0 :m_n_10_0 :m_n_11_0 :m_n_c1_0 :m_n_c2_0"/>
    <junction id=":m_n_18_0" type="internal" x="359.51" y="520.46" incLanes=":m_n_6_0" intLanes=":m_n_2_0 :m_n_11_0 :m_n_c1_0 :m_n_c2_0"/>
    <junction id=":m_n_19_0" type="internal" x="350.47" y="518.02" incLanes=":m_n_9_0 o_n_m_n_1" intLanes=":m_n_0_0 :m_n_1_0 :m_n_4_0 :m_n_5_0 :m_n_11_0 :m_n_12_0 :m_n_c2_0 :m_n_c3_0"/>
    <junction id=":m_n_20_0" type="internal" x="347.87" y="516.70" incLanes=":m_n_10_0" intLanes=":m_n_1_0 :m_n_5_0 :m_n_c2_0 :m_n_c3_0"/>
    <junction id=":m_n_21_0" type="internal" x="359.50" y="520.44" incLanes=":m_n_11_0" intLanes=":m_n_1_0 :m_n_2_0 :m_n_5_0 :m_n_6_0 :m_n_7_0 :m_n_7_1 :m_n_9_0 :m_n_c1_0 :m_n_c3_0"/>
    <junction id=":m_n_22_0" type="internal" x="340.06" y="521.02" incLanes=":m_n_12_0 m_e_m_n_1" intLanes=":m_n_1_0 :m_n_2_0 :m_n_3_0 :m_n_4_0 :m_n_7_0 :m_n_7_1 :m_n_9_0 :m_n_c0_0 :m_n_c3_0"/>
    <junction id=":m_se_13_0" type="internal" x="449.70" y="216.41" incLanes=":m_se_0_0" intLanes=":m_se_4_0 :m_se_8_0 :m_se_c0_0 :m_se_c3_0"/>
    <junction id=":m_se_14_0" type="internal" x="442.50" y="206.55" incLanes=":m_se_1_0" intLanes=":m_se_4_0 :m_se_5_0 :m_se_8_0 :m_se_9_0 :m_se_10_0 :m_se_10_1 :m_se_12_0 :m_se_c0_0 :m_se_c2_0"/>
    <junction id=":m_se_15_0" type="internal" x="458.56" y="217.50" incLanes=":m_se_2_0 m_sw_m_se_1" intLanes=":m_se_4_0 :m_se_5_0 :m_se_6_0 :m_se_7_0 :m_se_10_0 :m_se_10_1 :m_se_12_0 :m_se_c0_0 :m_se_c1_0"/>
    <junction id=":m_se_16_0" type="internal" x="461.75" y="216.45" incLanes=":m_se_3_0" intLanes=":m_se_7_0 :m_se_12_0 :m_se_c0_0 :m_se_c1_0"/>
    <junction id=":m_se_17_0" type="internal" x="458.79" y="201.78" incLanes=":m_se_5_0 rb_se_m_se_1" intLanes=":m_se_1_0 :m_se_2_0 :m_se_7_0 :m_se_8_0 :m_se_9_0 :m_se_10_0 :m_se_10_1 :m_se_c1_0 :m_se_c2_0"/>
    <junction id=":m_se_18_0" type="internal" x="453.33" y="198.51" incLanes=":m_se_6_0" intLanes=":m_se_2_0 :m_se_10_0 :m_se_10_1 :m_se_c1_0 :m_se_c2_0"/>
    <junction id=":m_se_19_0" type="internal" x="460.96" y="216.71" incLanes=":m_se_7_0" intLanes=":m_se_2_0 :m_se_3_0 :m_se_4_0 :m_se_5_0 :m_se_10_0 :m_se_10_1 :m_se_12_0 :m_se_c0_0 :m_se_c2_0"/>
    <junction id=":m_se_20_0" type="internal" x="445.03" y="204.19" incLanes=":m_se_8_0 m_e_m_se_1" intLanes=":m_se_0_0 :m_se_1_0 :m_se_4_0 :m_se_5_0 :m_se_10_0 :m_se_10_1 :m_se_12_0 :m_se_c2_0 :m_se_c3_0"/>
    <junction id=":m_se_21_0" type="internal" x="442.50" y="206.53" incLanes=":m_se_9_0" intLanes=":m_se_1_0 :m_se_5_0 :m_se_c2_0 :m_se_c3_0"/>
    <junction id=":m_se_22_0" type="internal" x="448.38" y="213.81" incLanes=":m_se_12_0 o_se_m_se_1" intLanes=":m_se_1_0 :m_se_2_0 :m_se_3_0 :m_se_4_0 :m_se_7_0 :m_se_8_0 :m_se_c0_0 :m_se_c3_0"/>
    <junction id=":m_sw_13_0" type="internal" x="242.11" y="217.71" incLanes=":m_sw_0_0" intLanes=":m_sw_5_0 :m_sw_9_0 :m_sw_c0_0 :m_sw_c3_0"/>
    <junction id=":m_sw_14_0" type="internal" x="250.86" y="214.37" incLanes=":m_sw_3_0 o_sw_m_sw_1" intLanes=":m_sw_5_0 :m_sw_6_0 :m_sw_7_0 :m_sw_8_0 :m_sw_11_0 :m_sw_12_0 :m_sw_c0_0 :m_sw_c1_0"/>
    <junction id=":m_sw_15_0" type="internal" x="253.74" y="213.91" incLanes=":m_sw_4_0" intLanes=":m_sw_8_0 :m_sw_12_0 :m_sw_c0_0 :m_sw_c1_0"/>
    <junction id=":m_sw_16_0" type="internal" x="242.13" y="217.71" incLanes=":m_sw_5_0" intLanes=":m_sw_0_0 :m_sw_1_0 :m_sw_1_1 :m_sw_3_0 :m_sw_8_0 :m_sw_9_0 :m_sw_12_0 :m_sw_c1_0 :m_sw_c3_0"/>
    <junction id=":m_sw_17_0" type="internal" x="257.52" y="205.83" incLanes=":m_sw_6_0 m_w_m_sw_1" intLanes=":m_sw_1_0 :m_sw_1_1 :m_sw_3_0 :m_sw_8_0 :m_sw_9_0 :m_sw_10_0 :m_sw_11_0 :m_sw_c1_0 :m_sw_c2_0"/>
    <junction id=":m_sw_18_0" type="internal" x="257.50" y="202.47" incLanes=":m_sw_7_0" intLanes=":m_sw_3_0 :m_sw_11_0 :m_sw_c1_0 :m_sw_c2_0"/>
    <junction id=":m_sw_19_0" type="internal" x="242.63" y="200.74" incLanes=":m_sw_9_0 rb_sw_m_sw_1" intLanes=":m_sw_0_0 :m_sw_1_0 :m_sw_1_1 :m_sw_5_0 :m_sw_6_0 :m_sw_11_0 :m_sw_12_0 :m_sw_c2_0 :m_sw_c3_0"/>
    <junction id=":m_sw_20_0" type="internal" x="237.84" y="204.92" incLanes=":m_sw_10_0" intLanes=":m_sw_1_0 :m_sw_1_1 :m_sw_6_0 :m_sw_c2_0 :m_sw_c3_0"/>
    <junction id=":m_sw_21_0" type="internal" x="257.50" y="203.30" incLanes=":m_sw_11_0" intLanes=":m_sw_1_0 :m_sw_1_1 :m_sw_3_0 :m_sw_6_0 :m_sw_7_0 :m_sw_8_0 :m_sw_9_0 :m_sw_c1_0 :m_sw_c3_0"/>
    <junction id=":m_sw_22_0" type="internal" x="240.67" y="214.57" incLanes=":m_sw_12_0 m_se_m_sw_1" intLanes=":m_sw_1_0 :m_sw_1_1 :m_sw_3_0 :m_sw_4_0 :m_sw_5_0 :m_sw_8_0 :m_sw_9_0 :m_sw_c0_0 :m_sw_c3_0"/>
    <junction id=":m_w_13_0" type="internal" x="177.33" y="411.82" incLanes=":m_w_0_0" intLanes=":m_w_4_0 :m_w_4_1 :m_w_9_0 :m_w_c0_0 :m_w_c3_0"/>
    <junction id=":m_w_14_0" type="internal" x="181.86" y="392.60" incLanes=":m_w_1_0" intLanes=":m_w_4_0 :m_w_4_1 :m_w_6_0 :m_w_9_0 :m_w_10_0 :m_w_11_0 :m_w_12_0 :m_w_c0_0 :m_w_c2_0"/>
    <junction id=":m_w_15_0" type="internal" x="187.39" y="412.10" incLanes=":m_w_2_0 m_sw_m_w_1" intLanes=":m_w_4_0 :m_w_4_1 :m_w_6_0 :m_w_7_0 :m_w_8_0 :m_w_11_0 :m_w_12_0 :m_w_c0_0 :m_w_c1_0"/>
    <junction id=":m_w_16_0" type="internal" x="190.81" y="411.70" incLanes=":m_w_3_0" intLanes=":m_w_8_0 :m_w_12_0 :m_w_c0_0 :m_w_c1_0"/>
    <junction id=":m_w_17_0" type="internal" x="190.34" y="402.35" incLanes=":m_w_6_0 o_w_m_w_1" intLanes=":m_w_1_0 :m_w_2_0 :m_w_8_0 :m_w_9_0 :m_w_10_0 :m_w_11_0 :m_w_c1_0 :m_w_c2_0"/>
    <junction id=":m_w_18_0" type="internal" x="190.80" y="399.46" incLanes=":m_w_7_0" intLanes=":m_w_2_0 :m_w_11_0 :m_w_c1_0 :m_w_c2_0"/>
    <junction id=":m_w_19_0" type="internal" x="190.82" y="411.68" incLanes=":m_w_8_0" intLanes=":m_w_2_0 :m_w_3_0 :m_w_4_0 :m_w_4_1 :m_w_6_0 :m_w_11_0 :m_w_12_0 :m_w_c0_0 :m_w_c2_0"/>
    <junction id=":m_w_20_0" type="internal" x="184.27" y="393.38" incLanes=":m_w_9_0 m_n_m_w_1" intLanes=":m_w_0_0 :m_w_1_0 :m_w_4_0 :m_w_4_1 :m_w_6_0 :m_w_11_0 :m_w_12_0 :m_w_c2_0 :m_w_c3_0"/>
    <junction id=":m_w_21_0" type="internal" x="181.07" y="392.35" incLanes=":m_w_10_0" intLanes=":m_w_1_0 :m_w_6_0 :m_w_c2_0 :m_w_c3_0"/>
    <junction id=":m_w_22_0" type="internal" x="174.84" y="405.96" incLanes=":m_w_12_0 rb_w_m_w_1" intLanes=":m_w_1_0 :m_w_2_0 :m_w_3_0 :m_w_4_0 :m_w_4_1 :m_w_8_0 :m_w_9_0 :m_w_c0_0 :m_w_c3_0"/>
    <junction id=":o_e_6_0" type="internal" x="686.31" y="450.16" incLanes=":o_e_1_0 o_n_o_e_1" intLanes=":o_e_3_0 :o_e_5_0 :o_e_c0_0 :o_e_c1_0"/>
    <junction id=":o_e_7_0" type="internal" x="673.22" y="460.77" incLanes=":o_e_4_0" intLanes=":o_e_c1_0 :o_e_c2_0"/>
    <junction id=":o_n_6_0" type="internal" x="358.72" y="700.80" incLanes=":o_n_1_0 o_w_o_n_1" intLanes=":o_n_3_0 :o_n_5_0 :o_n_c0_0 :o_n_c1_0"/>
    <junction id=":o_n_7_0" type="internal" x="344.56" y="691.64" incLanes=":o_n_4_0" intLanes=":o_n_c1_0 :o_n_c2_0"/>
    <junction id=":o_se_6_0" type="internal" x="555.18" y="76.78" incLanes=":o_se_0_0" intLanes=":o_se_c0_0 :o_se_c2_0"/>
    <junction id=":o_se_7_0" type="internal" x="549.10" y="61.04" incLanes=":o_se_3_0 o_e_o_se_1" intLanes=":o_se_1_0 :o_se_5_0 :o_se_c1_0 :o_se_c2_0"/>
    <junction id=":o_sw_6_0" type="internal" x="153.62" y="70.39" incLanes=":o_sw_2_0" intLanes=":o_sw_c0_0 :o_sw_c1_0"/>
    <junction id=":o_sw_7_0" type="internal" x="136.79" y="71.29" incLanes=":o_sw_5_0 o_se_o_sw_1" intLanes=":o_sw_1_0 :o_sw_3_0 :o_sw_c0_0 :o_sw_c2_0"/>
    <junction id=":o_w_6_0" type="internal" x="19.09" y="466.75" incLanes=":o_w_1_0 o_sw_o_w_1" intLanes=":o_w_3_0 :o_w_5_0 :o_w_c0_0 :o_w_c1_0"/>
    <junction id=":o_w_7_0" type="internal" x="23.41" y="450.43" incLanes=":o_w_4_0" intLanes=":o_w_c1_0 :o_w_c2_0"/>
    <junction id=":rb_e_3_0" type="internal" x="380.40" y="357.28" incLanes=":rb_e_1_0" intLanes=":rb_e_c0_0"/>
    <junction id=":rb_n_3_0" type="internal" x="352.46" y="381.14" incLanes=":rb_n_1_0" intLanes=":rb_n_c0_0"/>
    <junction id=":rb_se_3_0" type="internal" x="366.36" y="323.35" incLanes=":rb_se_1_0" intLanes=":rb_se_c0_0"/>
    <junction id=":rb_sw_3_0" type="internal" x="329.68" y="326.23" incLanes=":rb_sw_1_0" intLanes=":rb_sw_c0_0"/>
    <junction id=":rb_w_3_0" type="internal" x="321.11" y="361.93" incLanes=":rb_w_0_0" intLanes=":rb_w_c0_0"/>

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
