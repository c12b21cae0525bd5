<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T04:52:24.855138+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="town06.nod.xml"/>
        <edge-files value="town06.edg.xml"/>
        <type-files value="town06.typ.xml"/>
    </input>

    <output>
        <output-file value="town06.net.xml"/>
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
        <crossings.guess.speed-threshold value="13.5"/>
    </pedestrian>

    <report>
        <verbose value="false"/>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,1400.00,650.00" origBoundary="0.00,0.00,1400.00,650.00" projParameter="!"/>

    <type id="arterial" priority="4" numLanes="2" speed="13.89" width="3.25"/>
    <type id="collector" priority="3" numLanes="1" speed="13.89" width="3.25"/>
    <type id="side" priority="2" numLanes="1" speed="11.11" width="3.00"/>

    <edge id=":a0_0" function="internal">
        <lane id=":a0_0_0" index="0" disallow="pedestrian" speed="13.89" length="21.00" width="3.25" shape="-1.62,310.50 -1.62,289.50"/>
    </edge>
    <edge id=":a0_1" function="internal">
        <lane id=":a0_1_0" index="0" disallow="pedestrian" speed="8.72" length="5.67" width="3.25" shape="-1.62,310.50 -1.07,305.20 -0.94,304.89"/>
    </edge>
    <edge id=":a0_6" function="internal">
        <lane id=":a0_6_0" index="0" disallow="pedestrian" speed="8.72" length="11.35" width="3.25" shape="-0.94,304.89 0.59,301.41 3.37,299.13 7.25,298.38"/>
    </edge>
    <edge id=":a0_2" function="internal">
        <lane id=":a0_2_0" index="0" disallow="pedestrian" speed="6.53" length="4.79" width="3.25" shape="7.25,304.88 4.79,305.23 3.03,306.28 2.90,306.50"/>
    </edge>
    <edge id=":a0_3" function="internal">
        <lane id=":a0_3_0" index="0" disallow="pedestrian" speed="8.72" length="12.99" width="3.25" shape="7.25,301.62 3.37,300.87 0.59,298.59 -1.07,294.80 -1.21,293.50"/>
    </edge>
    <edge id=":a0_7" function="internal">
        <lane id=":a0_7_0" index="0" disallow="pedestrian" speed="6.53" length="4.28" width="3.25" shape="2.90,306.50 1.98,308.04 1.62,310.50"/>
    </edge>
    <edge id=":a0_8" function="internal">
        <lane id=":a0_8_0" index="0" disallow="pedestrian" speed="8.72" length="4.02" width="3.25" shape="-1.21,293.50 -1.62,289.50"/>
    </edge>
    <edge id=":a0_4" function="internal">
        <lane id=":a0_4_0" index="0" disallow="pedestrian" speed="6.53" length="4.79" width="3.25" shape="1.62,289.50 1.98,291.96 3.03,293.72 3.25,293.85"/>
    </edge>
    <edge id=":a0_5" function="internal">
        <lane id=":a0_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.00" width="3.25" shape="1.62,289.50 1.62,310.50"/>
    </edge>
    <edge id=":a0_9" function="internal">
        <lane id=":a0_9_0" index="0" disallow="pedestrian" speed="6.53" length="4.28" width="3.25" shape="3.25,293.85 4.79,294.77 7.25,295.12"/>
    </edge>
    <edge id=":a0_c0" function="crossing" crossingEdges="a0_n0 n0_a0">
        <lane id=":a0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="3.25,308.50 -3.25,308.50" outlineShape="3.25,310.50 -3.25,310.50 -5.25,306.50 -5.25,310.50 -3.25,310.50 -3.25,306.50 3.25,306.50 5.36,306.83 5.03,306.94 4.25,307.50 3.69,308.28 3.36,309.28"/>
    </edge>
    <edge id=":a0_c1" function="crossing" crossingEdges="a0_a1 a1_a0">
        <lane id=":a0_c1_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="5.25,293.50 5.25,306.50" outlineShape="7.25,293.50 7.25,306.50 3.25,310.50 5.25,310.50 7.25,308.50 7.25,306.50 3.25,310.50 3.25,289.50 3.36,290.72 3.69,291.72 4.25,292.50 5.03,293.06 6.03,293.39"/>
    </edge>
    <edge id=":a0_c2" function="crossing" crossingEdges="a0_s0 s0_a0">
        <lane id=":a0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="-3.25,291.50 3.25,291.50" outlineShape="-3.25,289.50 3.25,289.50 3.36,290.72 3.69,291.72 4.25,292.50 5.03,293.06 5.36,293.17 3.25,293.50 -3.25,293.50"/>
    </edge>
    <edge id=":a0_w0" function="walkingarea">
        <lane id=":a0_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.42" width="4.00" shape="-3.25,293.50 -3.25,289.50 -5.25,289.50 -5.25,310.50 -3.25,310.50 -3.25,306.50"/>
    </edge>
    <edge id=":a0_w1" function="walkingarea">
        <lane id=":a0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="3.25,310.50 5.25,310.50 7.25,308.50 7.25,306.50 6.03,306.61 5.03,306.94 4.25,307.50 3.69,308.28 3.36,309.28"/>
    </edge>
    <edge id=":a0_w2" function="walkingarea">
        <lane id=":a0_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="7.25,293.50 7.25,291.50 5.25,289.50 3.25,289.50 3.36,290.72 3.69,291.72 4.25,292.50 5.03,293.06 6.03,293.39"/>
    </edge>
    <edge id=":a1_0" function="internal">
        <lane id=":a1_0_0" index="0" disallow="pedestrian" speed="6.47" length="4.67" width="3.25" shape="248.50,310.50 248.16,308.04 247.12,306.28 247.00,306.20"/>
    </edge>
    <edge id=":a1_1" function="internal">
        <lane id=":a1_1_0" index="0" disallow="pedestrian" speed="8.63" length="12.57" width="3.25" shape="248.50,310.50 249.03,305.20 250.62,301.41 253.00,299.37"/>
    </edge>
    <edge id=":a1_8" function="internal">
        <lane id=":a1_8_0" index="0" disallow="pedestrian" speed="6.47" length="4.30" width="3.25" shape="247.00,306.20 245.41,305.23 243.00,304.88"/>
    </edge>
    <edge id=":a1_9" function="internal">
        <lane id=":a1_9_0" index="0" disallow="pedestrian" speed="8.63" length="4.17" width="3.25" shape="253.00,299.37 253.28,299.13 257.00,298.38"/>
    </edge>
    <edge id=":a1_2" function="internal">
        <lane id=":a1_2_0" index="0" disallow="pedestrian" speed="6.49" length="4.70" width="3.00" shape="257.00,304.88 254.59,305.23 252.88,306.28 252.75,306.50"/>
    </edge>
    <edge id=":a1_3" function="internal">
        <lane id=":a1_3_0" index="0" disallow="pedestrian" speed="13.89" length="14.00" width="3.25" shape="257.00,304.88 243.00,304.88"/>
        <lane id=":a1_3_1" index="1" disallow="pedestrian" speed="13.89" length="14.00" width="3.25" shape="257.00,301.62 243.00,301.62"/>
    </edge>
    <edge id=":a1_10" function="internal">
        <lane id=":a1_10_0" index="0" disallow="pedestrian" speed="6.49" length="4.27" width="3.00" shape="252.75,306.50 251.84,308.04 251.50,310.50"/>
    </edge>
    <edge id=":a1_5" function="internal">
        <lane id=":a1_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.00" width="3.25" shape="243.00,295.12 257.00,295.12"/>
        <lane id=":a1_5_1" index="1" disallow="pedestrian" speed="13.89" length="14.00" width="3.25" shape="243.00,298.38 257.00,298.38"/>
    </edge>
    <edge id=":a1_7" function="internal">
        <lane id=":a1_7_0" index="0" disallow="pedestrian" speed="8.65" length="3.61" width="3.00" shape="243.00,298.38 246.54,299.10"/>
    </edge>
    <edge id=":a1_11" function="internal">
        <lane id=":a1_11_0" index="0" disallow="pedestrian" speed="8.65" length="13.12" width="3.00" shape="246.54,299.10 246.72,299.13 249.38,301.41 250.97,305.20 251.50,310.50"/>
    </edge>
    <edge id=":a1_c0" function="crossing" crossingEdges="a1_n1 n1_a1">
        <lane id=":a1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="253.00,308.50 247.00,308.50" outlineShape="253.10,310.50 246.90,310.50 243.00,306.50 243.00,308.50 245.00,310.50 247.00,310.50 243.00,306.50 257.00,306.50 255.78,306.61 254.78,306.94 254.00,307.50 253.44,308.28 253.11,309.28"/>
    </edge>
    <edge id=":a1_c1" function="crossing" crossingEdges="a1_a2w a2w_a1">
        <lane id=":a1_c1_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="255.00,293.50 255.00,306.50" outlineShape="257.00,293.50 257.00,306.50 253.00,310.50 255.00,310.50 257.00,308.50 257.00,306.50 253.00,310.50 253.00,293.50"/>
    </edge>
    <edge id=":a1_c2" function="crossing" crossingEdges="a1_a0 a0_a1">
        <lane id=":a1_c2_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="245.00,306.50 245.00,293.50" outlineShape="243.00,306.50 243.00,293.50 247.00,293.50 247.00,310.50 246.89,309.28 246.56,308.28 246.00,307.50 245.22,306.94 244.22,306.61"/>
    </edge>
    <edge id=":a1_w0" function="walkingarea">
        <lane id=":a1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="243.00,306.50 243.00,308.50 245.00,310.50 247.00,310.50 246.89,309.28 246.56,308.28 246.00,307.50 245.22,306.94 244.22,306.61"/>
    </edge>
    <edge id=":a1_w1" function="walkingarea">
        <lane id=":a1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="253.00,310.50 255.00,310.50 257.00,308.50 257.00,306.50 255.78,306.61 254.78,306.94 254.00,307.50 253.44,308.28 253.11,309.28"/>
    </edge>
    <edge id=":a1_w2" function="walkingarea">
        <lane id=":a1_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.76" width="4.00" shape="253.00,293.50 257.00,293.50 257.00,291.50 243.00,291.50 243.00,293.50 247.00,293.50"/>
    </edge>
    <edge id=":a2_0" function="internal">
        <lane id=":a2_0_0" index="0" disallow="pedestrian" speed="7.35" length="7.17" width="3.25" shape="598.38,313.75 598.02,309.87 596.97,307.09 596.75,306.89"/>
    </edge>
    <edge id=":a2_1" function="internal">
        <lane id=":a2_1_0" index="0" disallow="pedestrian" speed="13.89" length="27.50" width="3.25" shape="598.38,313.75 598.38,286.25"/>
    </edge>
    <edge id=":a2_2" function="internal">
        <lane id=":a2_2_0" index="0" disallow="pedestrian" speed="9.37" length="7.19" width="3.25" shape="598.38,313.75 598.93,307.02 599.08,306.60"/>
    </edge>
    <edge id=":a2_14" function="internal">
        <lane id=":a2_14_0" index="0" disallow="pedestrian" speed="7.35" length="4.64" width="3.25" shape="596.75,306.89 595.21,305.43 592.75,304.88"/>
    </edge>
    <edge id=":a2_15" function="internal">
        <lane id=":a2_15_0" index="0" disallow="pedestrian" speed="9.37" length="12.64" width="3.25" shape="599.08,306.60 600.59,302.22 603.37,299.34 607.25,298.38"/>
    </edge>
    <edge id=":a2_3" function="internal">
        <lane id=":a2_3_0" index="0" disallow="pedestrian" speed="6.53" length="4.79" width="3.25" shape="607.25,308.12 604.79,308.48 603.03,309.53 602.90,309.75"/>
    </edge>
    <edge id=":a2_4" function="internal">
        <lane id=":a2_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.98" width="3.25" shape="607.25,308.12 602.89,307.62 600.00,306.50 597.11,305.38 592.75,304.88"/>
        <lane id=":a2_4_1" index="1" disallow="pedestrian" speed="13.89" length="14.98" width="3.25" shape="607.25,304.88 602.89,304.37 600.00,303.25 597.11,302.13 592.75,301.62"/>
    </edge>
    <edge id=":a2_6" function="internal">
        <lane id=":a2_6_0" index="0" disallow="pedestrian" speed="9.37" length="4.12" width="3.25" shape="607.25,301.62 603.37,300.66 603.29,300.58"/>
    </edge>
    <edge id=":a2_16" function="internal">
        <lane id=":a2_16_0" index="0" disallow="pedestrian" speed="6.53" length="4.28" width="3.25" shape="602.90,309.75 601.98,311.29 601.62,313.75"/>
    </edge>
    <edge id=":a2_17" function="internal">
        <lane id=":a2_17_0" index="0" disallow="pedestrian" speed="9.37" length="15.72" width="3.25" shape="603.29,300.58 600.59,297.78 598.93,292.98 598.38,286.25"/>
    </edge>
    <edge id=":a2_7" function="internal">
        <lane id=":a2_7_0" index="0" disallow="pedestrian" speed="7.35" length="7.17" width="3.25" shape="601.62,286.25 601.98,290.13 603.03,292.91 603.25,293.11"/>
    </edge>
    <edge id=":a2_8" function="internal">
        <lane id=":a2_8_0" index="0" disallow="pedestrian" speed="13.89" length="27.50" width="3.25" shape="601.62,286.25 601.62,313.75"/>
    </edge>
    <edge id=":a2_9" function="internal">
        <lane id=":a2_9_0" index="0" disallow="pedestrian" speed="9.37" length="7.19" width="3.25" shape="601.62,286.25 601.07,292.98 600.92,293.40"/>
    </edge>
    <edge id=":a2_18" function="internal">
        <lane id=":a2_18_0" index="0" disallow="pedestrian" speed="7.35" length="4.64" width="3.25" shape="603.25,293.11 604.79,294.57 607.25,295.12"/>
    </edge>
    <edge id=":a2_19" function="internal">
        <lane id=":a2_19_0" index="0" disallow="pedestrian" speed="9.37" length="12.64" width="3.25" shape="600.92,293.40 599.41,297.78 596.63,300.66 592.75,301.62"/>
    </edge>
    <edge id=":a2_10" function="internal">
        <lane id=":a2_10_0" index="0" disallow="pedestrian" speed="6.53" length="4.79" width="3.25" shape="592.75,291.88 595.21,291.52 596.97,290.47 597.10,290.25"/>
    </edge>
    <edge id=":a2_11" function="internal">
        <lane id=":a2_11_0" index="0" disallow="pedestrian" speed="13.89" length="14.98" width="3.25" shape="592.75,291.88 597.11,292.38 600.00,293.50 602.89,294.62 607.25,295.12"/>
        <lane id=":a2_11_1" index="1" disallow="pedestrian" speed="13.89" length="14.98" width="3.25" shape="592.75,295.12 597.11,295.63 600.00,296.75 602.89,297.87 607.25,298.38"/>
    </edge>
    <edge id=":a2_13" function="internal">
        <lane id=":a2_13_0" index="0" disallow="pedestrian" speed="9.37" length="4.12" width="3.25" shape="592.75,298.38 596.63,299.34 596.71,299.42"/>
    </edge>
    <edge id=":a2_20" function="internal">
        <lane id=":a2_20_0" index="0" disallow="pedestrian" speed="6.53" length="4.28" width="3.25" shape="597.10,290.25 598.02,288.71 598.38,286.25"/>
    </edge>
    <edge id=":a2_21" function="internal">
        <lane id=":a2_21_0" index="0" disallow="pedestrian" speed="9.37" length="15.72" width="3.25" shape="596.71,299.42 599.41,302.22 601.07,307.02 601.62,313.75"/>
    </edge>
    <edge id=":a2_c0" function="crossing" crossingEdges="a2_cn cn_a2">
        <lane id=":a2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="603.25,311.75 596.75,311.75" outlineShape="603.25,313.75 596.75,313.75 596.64,311.53 596.31,309.75 607.25,309.75 606.03,309.86 605.03,310.19 604.25,310.75 603.69,311.53 603.36,312.53"/>
    </edge>
    <edge id=":a2_c1" function="crossing" crossingEdges="a2_a2e a2e_a2">
        <lane id=":a2_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.25" width="4.00" shape="605.25,293.50 605.25,309.75" outlineShape="607.25,293.50 607.25,309.75 606.03,309.86 605.03,310.19 604.25,310.75 603.69,311.53 603.58,311.86 603.25,309.75 603.25,293.50 604.05,291.18 604.25,291.69 605.03,292.69 606.03,293.30"/>
    </edge>
    <edge id=":a2_c2" function="crossing" crossingEdges="a2_cs cs_a2">
        <lane id=":a2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="596.75,288.25 603.25,288.25" outlineShape="596.75,286.25 603.25,286.25 603.36,288.47 603.69,290.25 592.75,290.25 593.97,290.14 594.97,289.81 595.75,289.25 596.31,288.47 596.64,287.47"/>
    </edge>
    <edge id=":a2_c3" function="crossing" crossingEdges="a2_a2w a2w_a2">
        <lane id=":a2_c3_0" index="0" allow="pedestrian" speed="2.78" length="16.25" width="4.00" shape="594.75,306.50 594.75,290.25" outlineShape="592.75,306.50 592.75,290.25 593.97,290.14 594.97,289.81 595.75,289.25 596.31,288.47 596.42,288.14 596.75,290.25 596.75,306.50 595.95,308.82 595.75,308.31 594.97,307.31 593.97,306.70"/>
    </edge>
    <edge id=":a2_w0" function="walkingarea">
        <lane id=":a2_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.03" width="4.00" shape="592.75,306.50 592.75,308.50 594.75,313.75 596.75,313.75 596.64,311.53 596.31,309.72 595.75,308.31 594.97,307.31 593.97,306.70"/>
    </edge>
    <edge id=":a2_w1" function="walkingarea">
        <lane id=":a2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="603.25,313.75 605.25,313.75 607.25,311.75 607.25,309.75 606.03,309.86 605.03,310.19 604.25,310.75 603.69,311.53 603.36,312.53"/>
    </edge>
    <edge id=":a2_w2" function="walkingarea">
        <lane id=":a2_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.03" width="4.00" shape="607.25,293.50 607.25,291.50 605.25,286.25 603.25,286.25 603.36,288.47 603.69,290.28 604.25,291.69 605.03,292.69 606.03,293.30"/>
    </edge>
    <edge id=":a2_w3" function="walkingarea">
        <lane id=":a2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="596.75,286.25 594.75,286.25 592.75,288.25 592.75,290.25 593.97,290.14 594.97,289.81 595.75,289.25 596.31,288.47 596.64,287.47"/>
    </edge>
    <edge id=":a2e_0" function="internal">
        <lane id=":a2e_0_0" index="0" disallow="pedestrian" speed="13.89" length="8.55" width="3.25" shape="664.00,304.88 661.54,305.38 660.00,306.50 658.46,307.62 656.00,308.12"/>
        <lane id=":a2e_0_1" index="1" disallow="pedestrian" speed="13.89" length="8.55" width="3.25" shape="664.00,301.62 661.54,302.13 660.00,303.25 658.46,304.37 656.00,304.88"/>
        <lane id=":a2e_0_2" index="2" disallow="pedestrian" speed="13.89" length="8.55" width="3.25" shape="664.00,301.62 656.00,301.62"/>
    </edge>
    <edge id=":a2e_3" function="internal">
        <lane id=":a2e_3_0" index="0" disallow="pedestrian" speed="13.89" length="8.00" width="3.25" shape="656.00,295.12 664.00,295.12"/>
        <lane id=":a2e_3_1" index="1" disallow="pedestrian" speed="13.89" length="8.00" width="3.25" shape="656.00,298.38 664.00,298.38"/>
    </edge>
    <edge id=":a2e_w0" function="walkingarea">
        <lane id=":a2e_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.63" width="2.00" shape="656.00,309.75 656.00,311.75 664.00,308.50 664.00,306.50 662.21,306.74 660.97,307.34 660.00,308.12 659.03,308.91 657.79,309.51"/>
    </edge>
    <edge id=":a2e_w1" function="walkingarea">
        <lane id=":a2e_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="2.00" shape="664.00,293.50 664.00,291.50 656.00,291.50 656.00,293.50"/>
    </edge>
    <edge id=":a2w_0" function="internal">
        <lane id=":a2w_0_0" index="0" disallow="pedestrian" speed="13.89" length="8.00" width="3.25" shape="544.00,304.88 536.00,304.88"/>
        <lane id=":a2w_0_1" index="1" disallow="pedestrian" speed="13.89" length="8.00" width="3.25" shape="544.00,301.62 536.00,301.62"/>
    </edge>
    <edge id=":a2w_2" function="internal">
        <lane id=":a2w_2_0" index="0" disallow="pedestrian" speed="13.89" length="8.55" width="3.25" shape="536.00,295.12 538.46,294.62 540.00,293.50 541.54,292.38 544.00,291.88"/>
        <lane id=":a2w_2_1" index="1" disallow="pedestrian" speed="13.89" length="8.55" width="3.25" shape="536.00,298.38 538.46,297.87 540.00,296.75 541.54,295.63 544.00,295.12"/>
        <lane id=":a2w_2_2" index="2" disallow="pedestrian" speed="13.89" length="8.55" width="3.25" shape="536.00,298.38 544.00,298.38"/>
    </edge>
    <edge id=":a2w_w0" function="walkingarea">
        <lane id=":a2w_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.00" width="2.00" shape="536.00,306.50 536.00,308.50 544.00,308.50 544.00,306.50"/>
    </edge>
    <edge id=":a2w_w1" function="walkingarea">
        <lane id=":a2w_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.63" width="2.00" shape="544.00,290.25 544.00,288.25 536.00,291.50 536.00,293.50 537.79,293.26 539.03,292.66 540.00,291.88 540.97,291.09 542.21,290.49"/>
    </edge>
    <edge id=":a3_0" function="internal">
        <lane id=":a3_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.00" width="3.25" shape="907.00,304.88 893.00,304.88"/>
        <lane id=":a3_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.00" width="3.25" shape="907.00,301.62 893.00,301.62"/>
    </edge>
    <edge id=":a3_2" function="internal">
        <lane id=":a3_2_0" index="0" disallow="pedestrian" speed="8.65" length="3.61" width="3.00" shape="907.00,301.62 903.46,300.90"/>
    </edge>
    <edge id=":a3_8" function="internal">
        <lane id=":a3_8_0" index="0" disallow="pedestrian" speed="8.65" length="13.12" width="3.00" shape="903.46,300.90 903.28,300.87 900.62,298.59 899.03,294.80 898.50,289.50"/>
    </edge>
    <edge id=":a3_3" function="internal">
        <lane id=":a3_3_0" index="0" disallow="pedestrian" speed="6.47" length="8.97" width="3.25" shape="901.50,289.50 901.84,291.96 902.88,293.72 904.59,294.77 907.00,295.12"/>
    </edge>
    <edge id=":a3_4" function="internal">
        <lane id=":a3_4_0" index="0" disallow="pedestrian" speed="8.63" length="16.73" width="3.25" shape="901.50,289.50 900.97,294.80 899.38,298.59 896.72,300.87 893.00,301.62"/>
    </edge>
    <edge id=":a3_5" function="internal">
        <lane id=":a3_5_0" index="0" disallow="pedestrian" speed="6.49" length="4.70" width="3.00" shape="893.00,295.12 895.41,294.77 897.12,293.72 897.25,293.50"/>
    </edge>
    <edge id=":a3_6" function="internal">
        <lane id=":a3_6_0" index="0" disallow="pedestrian" speed="13.89" length="14.00" width="3.25" shape="893.00,295.12 907.00,295.12"/>
        <lane id=":a3_6_1" index="1" disallow="pedestrian" speed="13.89" length="14.00" width="3.25" shape="893.00,298.38 907.00,298.38"/>
    </edge>
    <edge id=":a3_9" function="internal">
        <lane id=":a3_9_0" index="0" disallow="pedestrian" speed="6.49" length="4.27" width="3.00" shape="897.25,293.50 898.16,291.96 898.50,289.50"/>
    </edge>
    <edge id=":a3_c0" function="crossing" crossingEdges="a3_s3 s3_a3">
        <lane id=":a3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="897.00,291.50 903.00,291.50" outlineShape="897.00,289.50 903.00,289.50 907.00,293.50 907.00,291.50 905.00,289.50 903.00,289.50 907.00,293.50 893.00,293.50 894.22,293.39 895.22,293.06 896.00,292.50 896.56,291.72 896.89,290.72"/>
    </edge>
    <edge id=":a3_w0" function="walkingarea">
        <lane id=":a3_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="2.00" shape="893.00,306.50 893.00,308.50 907.00,308.50 907.00,306.50"/>
    </edge>
    <edge id=":a3_w1" function="walkingarea">
        <lane id=":a3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.53" width="4.00" shape="907.00,293.50 907.00,291.50 905.00,289.50 903.00,289.50 903.11,290.72 903.44,291.72 904.00,292.50 904.78,293.06 905.78,293.39"/>
    </edge>
    <edge id=":a3_w2" function="walkingarea">
        <lane id=":a3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.53" width="4.00" shape="897.00,289.50 895.00,289.50 893.00,291.50 893.00,293.50 894.22,293.39 895.22,293.06 896.00,292.50 896.56,291.72 896.89,290.72"/>
    </edge>
    <edge id=":a4_0" function="internal">
        <lane id=":a4_0_0" index="0" disallow="pedestrian" speed="13.89" length="34.31" width="3.25" shape="1188.23,315.64 1181.34,312.52 1174.22,308.98 1166.05,306.08 1156.00,304.88"/>
    </edge>
    <edge id=":a4_1" function="internal">
        <lane id=":a4_1_0" index="0" disallow="pedestrian" speed="7.54" length="24.11" width="3.25" shape="1188.23,315.64 1183.41,311.55 1182.42,305.77 1184.95,300.61 1190.70,298.38"/>
    </edge>
    <edge id=":a4_2" function="internal">
        <lane id=":a4_2_0" index="0" disallow="pedestrian" speed="7.51" length="23.91" width="3.25" shape="1190.70,304.88 1182.16,305.36 1179.08,306.80 1181.48,309.21 1189.34,312.59"/>
    </edge>
    <edge id=":a4_3" function="internal">
        <lane id=":a4_3_0" index="0" disallow="pedestrian" speed="13.89" length="34.70" width="3.25" shape="1190.70,304.88 1156.00,304.88"/>
        <lane id=":a4_3_1" index="1" disallow="pedestrian" speed="13.89" length="34.70" width="3.25" shape="1190.70,301.62 1156.00,301.62"/>
    </edge>
    <edge id=":a4_5" function="internal">
        <lane id=":a4_5_0" index="0" disallow="pedestrian" speed="13.89" length="34.70" width="3.25" shape="1156.00,295.12 1190.70,295.12"/>
        <lane id=":a4_5_1" index="1" disallow="pedestrian" speed="13.89" length="34.70" width="3.25" shape="1156.00,298.38 1190.70,298.38"/>
    </edge>
    <edge id=":a4_7" function="internal">
        <lane id=":a4_7_0" index="0" disallow="pedestrian" speed="13.89" length="4.39" width="3.25" shape="1156.00,298.38 1160.33,299.11"/>
    </edge>
    <edge id=":a4_8" function="internal">
        <lane id=":a4_8_0" index="0" disallow="pedestrian" speed="13.89" length="32.27" width="3.25" shape="1160.33,299.11 1166.22,300.12 1174.77,304.20 1182.28,308.93 1189.34,312.59"/>
    </edge>
    <edge id=":a4_w0" function="walkingarea">
        <lane id=":a4_w0_0" index="0" allow="pedestrian" speed="2.78" length="33.08" width="2.00" shape="1156.00,306.50 1156.00,308.50 1186.99,319.05 1187.67,317.17 1181.04,314.40 1176.20,311.86 1172.22,309.69 1168.15,308.00 1163.06,306.89"/>
    </edge>
    <edge id=":a4_w1" function="walkingarea">
        <lane id=":a4_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.66" width="2.00" shape="1189.90,311.06 1190.58,309.18 1190.70,308.50 1190.70,306.50 1190.00,306.80 1189.48,307.57 1189.18,308.58 1189.12,309.65 1189.35,310.54"/>
    </edge>
    <edge id=":a4_w2" function="walkingarea">
        <lane id=":a4_w2_0" index="0" allow="pedestrian" speed="2.78" length="34.70" width="2.00" shape="1190.70,293.50 1190.70,291.50 1156.00,291.50 1156.00,293.50"/>
    </edge>
    <edge id=":a5_0" function="internal">
        <lane id=":a5_0_0" index="0" disallow="pedestrian" speed="6.53" length="9.07" width="3.25" shape="1398.38,310.50 1398.02,308.04 1396.97,306.28 1395.21,305.23 1392.75,304.88"/>
    </edge>
    <edge id=":a5_1" function="internal">
        <lane id=":a5_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.00" width="3.25" shape="1398.38,310.50 1398.38,289.50"/>
    </edge>
    <edge id=":a5_2" function="internal">
        <lane id=":a5_2_0" index="0" disallow="pedestrian" speed="13.89" length="21.00" width="3.25" shape="1401.62,289.50 1401.62,310.50"/>
    </edge>
    <edge id=":a5_3" function="internal">
        <lane id=":a5_3_0" index="0" disallow="pedestrian" speed="8.72" length="17.01" width="3.25" shape="1401.62,289.50 1401.07,294.80 1399.41,298.59 1396.63,300.87 1392.75,301.62"/>
    </edge>
    <edge id=":a5_4" function="internal">
        <lane id=":a5_4_0" index="0" disallow="pedestrian" speed="6.53" length="9.07" width="3.25" shape="1392.75,295.12 1395.21,294.77 1396.97,293.72 1398.02,291.96 1398.38,289.50"/>
    </edge>
    <edge id=":a5_5" function="internal">
        <lane id=":a5_5_0" index="0" disallow="pedestrian" speed="8.72" length="17.01" width="3.25" shape="1392.75,298.38 1396.63,299.13 1399.41,301.41 1401.07,305.20 1401.62,310.50"/>
    </edge>
    <edge id=":a5_w0" function="walkingarea">
        <lane id=":a5_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.24" width="2.00" shape="1392.75,306.50 1392.75,308.50 1394.75,310.50 1396.75,310.50 1396.64,309.28 1396.31,308.28 1395.75,307.50 1394.97,306.94 1393.97,306.61"/>
    </edge>
    <edge id=":a5_w1" function="walkingarea">
        <lane id=":a5_w1_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="2.00" shape="1403.25,310.50 1405.25,310.50 1405.25,289.50 1403.25,289.50"/>
    </edge>
    <edge id=":a5_w2" function="walkingarea">
        <lane id=":a5_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.24" width="2.00" shape="1396.75,289.50 1394.75,289.50 1392.75,291.50 1392.75,293.50 1393.97,293.39 1394.97,293.06 1395.75,292.50 1396.31,291.72 1396.64,290.72"/>
    </edge>
    <edge id=":cn_0" function="internal">
        <lane id=":cn_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.50" width="3.25" shape="607.25,651.62 592.75,651.62"/>
    </edge>
    <edge id=":cn_1" function="internal">
        <lane id=":cn_1_0" index="0" disallow="pedestrian" speed="8.04" length="4.14" width="3.25" shape="607.25,651.62 603.37,651.07 603.18,650.96"/>
    </edge>
    <edge id=":cn_6" function="internal">
        <lane id=":cn_6_0" index="0" disallow="pedestrian" speed="8.04" length="10.17" width="3.25" shape="603.18,650.96 600.59,649.41 598.93,646.63 598.38,642.75"/>
    </edge>
    <edge id=":cn_2" function="internal">
        <lane id=":cn_2_0" index="0" disallow="pedestrian" speed="6.53" length="9.07" width="3.25" shape="601.62,642.75 601.98,645.21 603.03,646.97 604.79,648.02 607.25,648.38"/>
    </edge>
    <edge id=":cn_3" function="internal">
        <lane id=":cn_3_0" index="0" disallow="pedestrian" speed="8.04" length="14.31" width="3.25" shape="601.62,642.75 601.07,646.63 599.41,649.41 596.63,651.07 592.75,651.62"/>
    </edge>
    <edge id=":cn_4" function="internal">
        <lane id=":cn_4_0" index="0" disallow="pedestrian" speed="6.53" length="9.07" width="3.25" shape="592.75,648.38 595.21,648.02 596.97,646.97 598.02,645.21 598.38,642.75"/>
    </edge>
    <edge id=":cn_5" function="internal">
        <lane id=":cn_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.50" width="3.25" shape="592.75,648.38 607.25,648.38"/>
    </edge>
    <edge id=":cn_w0" function="walkingarea">
        <lane id=":cn_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.50" width="2.00" shape="592.75,653.25 592.75,655.25 607.25,655.25 607.25,653.25"/>
    </edge>
    <edge id=":cn_w1" function="walkingarea">
        <lane id=":cn_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.24" width="2.00" shape="607.25,646.75 607.25,644.75 605.25,642.75 603.25,642.75 603.36,643.97 603.69,644.97 604.25,645.75 605.03,646.31 606.03,646.64"/>
    </edge>
    <edge id=":cn_w2" function="walkingarea">
        <lane id=":cn_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.24" width="2.00" shape="596.75,642.75 594.75,642.75 592.75,644.75 592.75,646.75 593.97,646.64 594.97,646.31 595.75,645.75 596.31,644.97 596.64,643.97"/>
    </edge>
    <edge id=":cs_0" function="internal">
        <lane id=":cs_0_0" index="0" disallow="pedestrian" speed="6.53" length="9.07" width="3.25" shape="598.38,7.25 598.02,4.79 596.97,3.03 595.21,1.98 592.75,1.62"/>
    </edge>
    <edge id=":cs_1" function="internal">
        <lane id=":cs_1_0" index="0" disallow="pedestrian" speed="8.04" length="14.31" width="3.25" shape="598.38,7.25 598.93,3.37 600.59,0.59 603.37,-1.07 607.25,-1.62"/>
    </edge>
    <edge id=":cs_2" function="internal">
        <lane id=":cs_2_0" index="0" disallow="pedestrian" speed="6.53" length="9.07" width="3.25" shape="607.25,1.62 604.79,1.98 603.03,3.03 601.98,4.79 601.62,7.25"/>
    </edge>
    <edge id=":cs_3" function="internal">
        <lane id=":cs_3_0" index="0" disallow="pedestrian" speed="13.89" length="14.50" width="3.25" shape="607.25,1.62 592.75,1.62"/>
    </edge>
    <edge id=":cs_4" function="internal">
        <lane id=":cs_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.50" width="3.25" shape="592.75,-1.62 607.25,-1.62"/>
    </edge>
    <edge id=":cs_5" function="internal">
        <lane id=":cs_5_0" index="0" disallow="pedestrian" speed="8.04" length="4.14" width="3.25" shape="592.75,-1.62 596.63,-1.07 596.82,-0.96"/>
    </edge>
    <edge id=":cs_6" function="internal">
        <lane id=":cs_6_0" index="0" disallow="pedestrian" speed="8.04" length="10.17" width="3.25" shape="596.82,-0.96 599.41,0.59 601.07,3.37 601.62,7.25"/>
    </edge>
    <edge id=":cs_w0" function="walkingarea">
        <lane id=":cs_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.24" width="2.00" shape="592.75,3.25 592.75,5.25 594.75,7.25 596.75,7.25 596.64,6.03 596.31,5.03 595.75,4.25 594.97,3.69 593.97,3.36"/>
    </edge>
    <edge id=":cs_w1" function="walkingarea">
        <lane id=":cs_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.24" width="2.00" shape="603.25,7.25 605.25,7.25 607.25,5.25 607.25,3.25 606.03,3.36 605.03,3.69 604.25,4.25 603.69,5.03 603.36,6.03"/>
    </edge>
    <edge id=":cs_w2" function="walkingarea">
        <lane id=":cs_w2_0" index="0" allow="pedestrian" speed="2.78" length="14.50" width="2.00" shape="607.25,-3.25 607.25,-5.25 592.75,-5.25 592.75,-3.25"/>
    </edge>
    <edge id=":n0_0" function="internal">
        <lane id=":n0_0_0" index="0" disallow="pedestrian" speed="7.15" length="11.09" width="3.25" shape="5.25,651.62 2.24,651.20 0.09,649.91 -1.20,647.76 -1.62,644.75"/>
    </edge>
    <edge id=":n0_1" function="internal">
        <lane id=":n0_1_0" index="0" disallow="pedestrian" speed="5.39" length="5.85" width="3.25" shape="1.62,644.75 1.85,646.34 2.53,647.47 3.66,648.15 5.25,648.38"/>
    </edge>
    <edge id=":n0_w0" function="walkingarea">
        <lane id=":n0_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.44" width="2.00" shape="-3.25,644.75 -5.25,644.75 -4.96,647.96 -4.08,650.58 -2.62,652.62 -0.58,654.08 2.04,654.96 5.25,655.25 5.25,653.25 2.65,653.01 0.53,652.31 -1.12,651.12 -2.31,649.47 -3.01,647.35"/>
    </edge>
    <edge id=":n0_w1" function="walkingarea">
        <lane id=":n0_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.41" width="2.00" shape="5.25,646.75 5.25,644.75 3.25,644.75 3.31,645.36 3.47,645.86 3.75,646.25 4.14,646.53 4.64,646.69"/>
    </edge>
    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.00" width="3.25" shape="257.00,651.62 243.00,651.62"/>
    </edge>
    <edge id=":n1_1" function="internal">
        <lane id=":n1_1_0" index="0" disallow="pedestrian" speed="7.96" length="3.96" width="3.00" shape="257.00,651.62 253.28,651.07 253.11,650.96"/>
    </edge>
    <edge id=":n1_6" function="internal">
        <lane id=":n1_6_0" index="0" disallow="pedestrian" speed="7.96" length="10.05" width="3.00" shape="253.11,650.96 250.62,649.41 249.03,646.63 248.50,642.75"/>
    </edge>
    <edge id=":n1_2" function="internal">
        <lane id=":n1_2_0" index="0" disallow="pedestrian" speed="6.47" length="8.97" width="3.25" shape="251.50,642.75 251.84,645.21 252.88,646.97 254.59,648.02 257.00,648.38"/>
    </edge>
    <edge id=":n1_3" function="internal">
        <lane id=":n1_3_0" index="0" disallow="pedestrian" speed="7.94" length="14.01" width="3.25" shape="251.50,642.75 250.97,646.63 249.38,649.41 246.72,651.07 243.00,651.62"/>
    </edge>
    <edge id=":n1_4" function="internal">
        <lane id=":n1_4_0" index="0" disallow="pedestrian" speed="6.49" length="4.70" width="3.00" shape="243.00,648.38 245.41,648.02 247.12,646.97 247.25,646.75"/>
    </edge>
    <edge id=":n1_5" function="internal">
        <lane id=":n1_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.00" width="3.25" shape="243.00,648.38 257.00,648.38"/>
    </edge>
    <edge id=":n1_7" function="internal">
        <lane id=":n1_7_0" index="0" disallow="pedestrian" speed="6.49" length="4.27" width="3.00" shape="247.25,646.75 248.16,645.21 248.50,642.75"/>
    </edge>
    <edge id=":n1_c0" function="crossing" crossingEdges="n1_a1 a1_n1">
        <lane id=":n1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="247.00,644.75 253.00,644.75" outlineShape="246.90,642.75 253.10,642.75 257.00,646.75 257.00,644.75 255.00,642.75 253.00,642.75 257.00,646.75 243.00,646.75 244.22,646.64 245.22,646.31 246.00,645.75 246.56,644.97 246.89,643.97"/>
    </edge>
    <edge id=":n1_w0" function="walkingarea">
        <lane id=":n1_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="2.00" shape="243.00,653.25 243.00,655.25 257.00,655.25 257.00,653.25"/>
    </edge>
    <edge id=":n1_w1" function="walkingarea">
        <lane id=":n1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.53" width="4.00" shape="257.00,646.75 257.00,644.75 255.00,642.75 253.00,642.75 253.11,643.97 253.44,644.97 254.00,645.75 254.78,646.31 255.78,646.64"/>
    </edge>
    <edge id=":n1_w2" function="walkingarea">
        <lane id=":n1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.53" width="4.00" shape="247.00,642.75 245.00,642.75 243.00,644.75 243.00,646.75 244.22,646.64 245.22,646.31 246.00,645.75 246.56,644.97 246.89,643.97"/>
    </edge>
    <edge id=":n4_0" function="internal">
        <lane id=":n4_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.50" width="3.25" shape="1287.25,651.62 1272.75,651.62"/>
    </edge>
    <edge id=":n4_1" function="internal">
        <lane id=":n4_1_0" index="0" disallow="pedestrian" speed="8.04" length="4.14" width="3.25" shape="1287.25,651.62 1283.37,651.07 1283.18,650.96"/>
    </edge>
    <edge id=":n4_6" function="internal">
        <lane id=":n4_6_0" index="0" disallow="pedestrian" speed="8.04" length="10.17" width="3.25" shape="1283.18,650.96 1280.59,649.41 1278.93,646.63 1278.38,642.75"/>
    </edge>
    <edge id=":n4_2" function="internal">
        <lane id=":n4_2_0" index="0" disallow="pedestrian" speed="6.53" length="9.07" width="3.25" shape="1281.62,642.75 1281.98,645.21 1283.03,646.97 1284.79,648.02 1287.25,648.38"/>
    </edge>
    <edge id=":n4_3" function="internal">
        <lane id=":n4_3_0" index="0" disallow="pedestrian" speed="8.04" length="14.31" width="3.25" shape="1281.62,642.75 1281.07,646.63 1279.41,649.41 1276.63,651.07 1272.75,651.62"/>
    </edge>
    <edge id=":n4_4" function="internal">
        <lane id=":n4_4_0" index="0" disallow="pedestrian" speed="6.53" length="9.07" width="3.25" shape="1272.75,648.38 1275.21,648.02 1276.97,646.97 1278.02,645.21 1278.38,642.75"/>
    </edge>
    <edge id=":n4_5" function="internal">
        <lane id=":n4_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.50" width="3.25" shape="1272.75,648.38 1287.25,648.38"/>
    </edge>
    <edge id=":n4_w0" function="walkingarea">
        <lane id=":n4_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.50" width="2.00" shape="1272.75,653.25 1272.75,655.25 1287.25,655.25 1287.25,653.25"/>
    </edge>
    <edge id=":n4_w1" function="walkingarea">
        <lane id=":n4_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.24" width="2.00" shape="1287.25,646.75 1287.25,644.75 1285.25,642.75 1283.25,642.75 1283.36,643.97 1283.69,644.97 1284.25,645.75 1285.03,646.31 1286.03,646.64"/>
    </edge>
    <edge id=":n4_w2" function="walkingarea">
        <lane id=":n4_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.24" width="2.00" shape="1276.75,642.75 1274.75,642.75 1272.75,644.75 1272.75,646.75 1273.97,646.64 1274.97,646.31 1275.75,645.75 1276.31,644.97 1276.64,643.97"/>
    </edge>
    <edge id=":n5_0" function="internal">
        <lane id=":n5_0_0" index="0" disallow="pedestrian" speed="7.15" length="11.09" width="3.25" shape="1401.62,644.75 1401.20,647.76 1399.91,649.91 1397.76,651.20 1394.75,651.62"/>
    </edge>
    <edge id=":n5_1" function="internal">
        <lane id=":n5_1_0" index="0" disallow="pedestrian" speed="5.39" length="5.85" width="3.25" shape="1394.75,648.38 1396.34,648.15 1397.47,647.47 1398.15,646.34 1398.38,644.75"/>
    </edge>
    <edge id=":n5_w0" function="walkingarea">
        <lane id=":n5_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.44" width="2.00" shape="1394.75,653.25 1394.75,655.25 1397.96,654.96 1400.58,654.08 1402.62,652.62 1404.08,650.58 1404.96,647.96 1405.25,644.75 1403.25,644.75 1403.01,647.35 1402.31,649.47 1401.12,651.12 1399.47,652.31 1397.35,653.01"/>
    </edge>
    <edge id=":n5_w1" function="walkingarea">
        <lane id=":n5_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.41" width="2.00" shape="1396.75,644.75 1394.75,644.75 1394.75,646.75 1395.36,646.69 1395.86,646.53 1396.25,646.25 1396.53,645.86 1396.69,645.36"/>
    </edge>
    <edge id=":s0_0" function="internal">
        <lane id=":s0_0_0" index="0" disallow="pedestrian" speed="7.15" length="11.09" width="3.25" shape="-1.62,5.25 -1.20,2.24 0.09,0.09 2.24,-1.20 5.25,-1.62"/>
    </edge>
    <edge id=":s0_1" function="internal">
        <lane id=":s0_1_0" index="0" disallow="pedestrian" speed="5.39" length="5.85" width="3.25" shape="5.25,1.62 3.66,1.85 2.53,2.53 1.85,3.66 1.62,5.25"/>
    </edge>
    <edge id=":s0_w0" function="walkingarea">
        <lane id=":s0_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.44" width="2.00" shape="5.25,-3.25 5.25,-5.25 2.04,-4.96 -0.58,-4.08 -2.62,-2.62 -4.08,-0.58 -4.96,2.04 -5.25,5.25 -3.25,5.25 -3.01,2.65 -2.31,0.53 -1.12,-1.12 0.53,-2.31 2.65,-3.01"/>
    </edge>
    <edge id=":s0_w1" function="walkingarea">
        <lane id=":s0_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.41" width="2.00" shape="3.25,5.25 5.25,5.25 5.25,3.25 4.64,3.31 4.14,3.47 3.75,3.75 3.47,4.14 3.31,4.64"/>
    </edge>
    <edge id=":s3_0" function="internal">
        <lane id=":s3_0_0" index="0" disallow="pedestrian" speed="6.47" length="8.97" width="3.25" shape="898.50,7.25 898.16,4.79 897.12,3.03 895.41,1.98 893.00,1.62"/>
    </edge>
    <edge id=":s3_1" function="internal">
        <lane id=":s3_1_0" index="0" disallow="pedestrian" speed="7.94" length="14.01" width="3.25" shape="898.50,7.25 899.03,3.37 900.62,0.59 903.28,-1.07 907.00,-1.62"/>
    </edge>
    <edge id=":s3_2" function="internal">
        <lane id=":s3_2_0" index="0" disallow="pedestrian" speed="6.49" length="4.70" width="3.00" shape="907.00,1.62 904.59,1.98 902.88,3.03 902.75,3.25"/>
    </edge>
    <edge id=":s3_3" function="internal">
        <lane id=":s3_3_0" index="0" disallow="pedestrian" speed="13.89" length="14.00" width="3.25" shape="907.00,1.62 893.00,1.62"/>
    </edge>
    <edge id=":s3_6" function="internal">
        <lane id=":s3_6_0" index="0" disallow="pedestrian" speed="6.49" length="4.27" width="3.00" shape="902.75,3.25 901.84,4.79 901.50,7.25"/>
    </edge>
    <edge id=":s3_4" function="internal">
        <lane id=":s3_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.00" width="3.25" shape="893.00,-1.62 907.00,-1.62"/>
    </edge>
    <edge id=":s3_5" function="internal">
        <lane id=":s3_5_0" index="0" disallow="pedestrian" speed="7.96" length="3.96" width="3.00" shape="893.00,-1.62 896.72,-1.07 896.89,-0.96"/>
    </edge>
    <edge id=":s3_7" function="internal">
        <lane id=":s3_7_0" index="0" disallow="pedestrian" speed="7.96" length="10.05" width="3.00" shape="896.89,-0.96 899.38,0.59 900.97,3.37 901.50,7.25"/>
    </edge>
    <edge id=":s3_c0" function="crossing" crossingEdges="s3_a3 a3_s3">
        <lane id=":s3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="903.00,5.25 897.00,5.25" outlineShape="903.00,7.25 897.00,7.25 893.00,3.25 893.00,5.25 895.00,7.25 897.00,7.25 893.00,3.25 907.00,3.25 905.78,3.36 904.78,3.69 904.00,4.25 903.44,5.03 903.11,6.03"/>
    </edge>
    <edge id=":s3_w0" function="walkingarea">
        <lane id=":s3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.53" width="4.00" shape="893.00,3.25 893.00,5.25 895.00,7.25 897.00,7.25 896.89,6.03 896.56,5.03 896.00,4.25 895.22,3.69 894.22,3.36"/>
    </edge>
    <edge id=":s3_w1" function="walkingarea">
        <lane id=":s3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.53" width="4.00" shape="903.00,7.25 905.00,7.25 907.00,5.25 907.00,3.25 905.78,3.36 904.78,3.69 904.00,4.25 903.44,5.03 903.11,6.03"/>
    </edge>
    <edge id=":s3_w2" function="walkingarea">
        <lane id=":s3_w2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="2.00" shape="907.00,-3.25 907.00,-5.25 893.00,-5.25 893.00,-3.25"/>
    </edge>
    <edge id=":s5_0" function="internal">
        <lane id=":s5_0_0" index="0" disallow="pedestrian" speed="5.39" length="5.85" width="3.25" shape="1398.38,5.25 1398.15,3.66 1397.47,2.53 1396.34,1.85 1394.75,1.62"/>
    </edge>
    <edge id=":s5_1" function="internal">
        <lane id=":s5_1_0" index="0" disallow="pedestrian" speed="7.15" length="11.09" width="3.25" shape="1394.75,-1.62 1397.76,-1.20 1399.91,0.09 1401.20,2.24 1401.62,5.25"/>
    </edge>
    <edge id=":s5_w0" function="walkingarea">
        <lane id=":s5_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.41" width="2.00" shape="1394.75,3.25 1394.75,5.25 1396.75,5.25 1396.69,4.64 1396.53,4.14 1396.25,3.75 1395.86,3.47 1395.36,3.31"/>
    </edge>
    <edge id=":s5_w1" function="walkingarea">
        <lane id=":s5_w1_0" index="0" allow="pedestrian" speed="2.78" length="13.44" width="2.00" shape="1403.25,5.25 1405.25,5.25 1404.96,2.04 1404.08,-0.58 1402.62,-2.62 1400.58,-4.08 1397.96,-4.96 1394.75,-5.25 1394.75,-3.25 1397.35,-3.01 1399.47,-2.31 1401.12,-1.12 1402.31,0.53 1403.01,2.65"/>
    </edge>

    <edge id="a0_a1" from="a0" to="a1" priority="4" type="arterial">
        <lane id="a0_a1_0" index="0" allow="pedestrian" speed="13.89" length="235.75" width="2.00" shape="7.25,292.50 243.00,292.50"/>
        <lane id="a0_a1_1" index="1" disallow="pedestrian" speed="13.89" length="235.75" width="3.25" shape="7.25,295.12 243.00,295.12"/>
        <lane id="a0_a1_2" index="2" disallow="pedestrian" speed="13.89" length="235.75" width="3.25" shape="7.25,298.38 243.00,298.38"/>
    </edge>
    <edge id="a0_n0" from="a0" to="n0" priority="3" type="collector">
        <lane id="a0_n0_0" index="0" allow="pedestrian" speed="13.89" length="334.25" width="2.00" shape="4.25,310.50 4.25,644.75"/>
        <lane id="a0_n0_1" index="1" disallow="pedestrian" speed="13.89" length="334.25" width="3.25" shape="1.62,310.50 1.62,644.75"/>
    </edge>
    <edge id="a0_s0" from="a0" to="s0" priority="3" type="collector">
        <lane id="a0_s0_0" index="0" allow="pedestrian" speed="13.89" length="284.25" width="2.00" shape="-4.25,289.50 -4.25,5.25"/>
        <lane id="a0_s0_1" index="1" disallow="pedestrian" speed="13.89" length="284.25" width="3.25" shape="-1.62,289.50 -1.62,5.25"/>
    </edge>
    <edge id="a1_a0" from="a1" to="a0" priority="4" type="arterial">
        <lane id="a1_a0_0" index="0" allow="pedestrian" speed="13.89" length="235.75" width="2.00" shape="243.00,307.50 7.25,307.50"/>
        <lane id="a1_a0_1" index="1" disallow="pedestrian" speed="13.89" length="235.75" width="3.25" shape="243.00,304.88 7.25,304.88"/>
        <lane id="a1_a0_2" index="2" disallow="pedestrian" speed="13.89" length="235.75" width="3.25" shape="243.00,301.62 7.25,301.62"/>
    </edge>
    <edge id="a1_a2w" from="a1" to="a2w" priority="4" type="arterial">
        <lane id="a1_a2w_0" index="0" allow="pedestrian" speed="13.89" length="279.00" width="2.00" shape="257.00,292.50 536.00,292.50"/>
        <lane id="a1_a2w_1" index="1" disallow="pedestrian" speed="13.89" length="279.00" width="3.25" shape="257.00,295.12 536.00,295.12"/>
        <lane id="a1_a2w_2" index="2" disallow="pedestrian" speed="13.89" length="279.00" width="3.25" shape="257.00,298.38 536.00,298.38"/>
    </edge>
    <edge id="a1_n1" from="a1" to="n1" priority="2" type="side">
        <lane id="a1_n1_0" index="0" allow="pedestrian" speed="11.11" length="332.25" width="2.00" shape="254.00,310.50 254.00,642.75"/>
        <lane id="a1_n1_1" index="1" disallow="pedestrian" speed="11.11" length="332.25" width="3.00" shape="251.50,310.50 251.50,642.75"/>
    </edge>
    <edge id="a2_a2e" from="a2" to="a2e" priority="4" type="arterial">
        <lane id="a2_a2e_0" index="0" allow="pedestrian" speed="13.89" length="48.75" width="2.00" shape="607.25,292.50 656.00,292.50"/>
        <lane id="a2_a2e_1" index="1" disallow="pedestrian" speed="13.89" length="48.75" width="3.25" shape="607.25,295.12 656.00,295.12"/>
        <lane id="a2_a2e_2" index="2" disallow="pedestrian" speed="13.89" length="48.75" width="3.25" shape="607.25,298.38 656.00,298.38"/>
    </edge>
    <edge id="a2_a2w" from="a2" to="a2w" priority="4" type="arterial">
        <lane id="a2_a2w_0" index="0" allow="pedestrian" speed="13.89" length="48.75" width="2.00" shape="592.75,307.50 544.00,307.50"/>
        <lane id="a2_a2w_1" index="1" disallow="pedestrian" speed="13.89" length="48.75" width="3.25" shape="592.75,304.88 544.00,304.88"/>
        <lane id="a2_a2w_2" index="2" disallow="pedestrian" speed="13.89" length="48.75" width="3.25" shape="592.75,301.62 544.00,301.62"/>
    </edge>
    <edge id="a2_cn" from="a2" to="cn" priority="3" type="collector">
        <lane id="a2_cn_0" index="0" allow="pedestrian" speed="13.89" length="329.00" width="2.00" shape="604.25,313.75 604.25,642.75"/>
        <lane id="a2_cn_1" index="1" disallow="pedestrian" speed="13.89" length="329.00" width="3.25" shape="601.62,313.75 601.62,642.75"/>
    </edge>
    <edge id="a2_cs" from="a2" to="cs" priority="3" type="collector">
        <lane id="a2_cs_0" index="0" allow="pedestrian" speed="13.89" length="279.00" width="2.00" shape="595.75,286.25 595.75,7.25"/>
        <lane id="a2_cs_1" index="1" disallow="pedestrian" speed="13.89" length="279.00" width="3.25" shape="598.38,286.25 598.38,7.25"/>
    </edge>
    <edge id="a2e_a2" from="a2e" to="a2" priority="4" type="arterial">
        <lane id="a2e_a2_0" index="0" allow="pedestrian" speed="13.89" length="48.75" width="2.00" shape="656.00,310.75 607.25,310.75"/>
        <lane id="a2e_a2_1" index="1" disallow="pedestrian" speed="13.89" length="48.75" width="3.25" shape="656.00,308.12 607.25,308.12"/>
        <lane id="a2e_a2_2" index="2" disallow="pedestrian" speed="13.89" length="48.75" width="3.25" shape="656.00,304.88 607.25,304.88"/>
        <lane id="a2e_a2_3" index="3" disallow="pedestrian" speed="13.89" length="48.75" width="3.25" shape="656.00,301.62 607.25,301.62"/>
    </edge>
    <edge id="a2e_a3" from="a2e" to="a3" priority="4" type="arterial">
        <lane id="a2e_a3_0" index="0" allow="pedestrian" speed="13.89" length="229.00" width="2.00" shape="664.00,292.50 893.00,292.50"/>
        <lane id="a2e_a3_1" index="1" disallow="pedestrian" speed="13.89" length="229.00" width="3.25" shape="664.00,295.12 893.00,295.12"/>
        <lane id="a2e_a3_2" index="2" disallow="pedestrian" speed="13.89" length="229.00" width="3.25" shape="664.00,298.38 893.00,298.38"/>
    </edge>
    <edge id="a2w_a1" from="a2w" to="a1" priority="4" type="arterial">
        <lane id="a2w_a1_0" index="0" allow="pedestrian" speed="13.89" length="279.00" width="2.00" shape="536.00,307.50 257.00,307.50"/>
        <lane id="a2w_a1_1" index="1" disallow="pedestrian" speed="13.89" length="279.00" width="3.25" shape="536.00,304.88 257.00,304.88"/>
        <lane id="a2w_a1_2" index="2" disallow="pedestrian" speed="13.89" length="279.00" width="3.25" shape="536.00,301.62 257.00,301.62"/>
    </edge>
    <edge id="a2w_a2" from="a2w" to="a2" priority="4" type="arterial">
        <lane id="a2w_a2_0" index="0" allow="pedestrian" speed="13.89" length="48.75" width="2.00" shape="544.00,289.25 592.75,289.25"/>
        <lane id="a2w_a2_1" index="1" disallow="pedestrian" speed="13.89" length="48.75" width="3.25" shape="544.00,291.88 592.75,291.88"/>
        <lane id="a2w_a2_2" index="2" disallow="pedestrian" speed="13.89" length="48.75" width="3.25" shape="544.00,295.12 592.75,295.12"/>
        <lane id="a2w_a2_3" index="3" disallow="pedestrian" speed="13.89" length="48.75" width="3.25" shape="544.00,298.38 592.75,298.38"/>
    </edge>
    <edge id="a3_a2e" from="a3" to="a2e" priority="4" type="arterial">
        <lane id="a3_a2e_0" index="0" allow="pedestrian" speed="13.89" length="229.00" width="2.00" shape="893.00,307.50 664.00,307.50"/>
        <lane id="a3_a2e_1" index="1" disallow="pedestrian" speed="13.89" length="229.00" width="3.25" shape="893.00,304.88 664.00,304.88"/>
        <lane id="a3_a2e_2" index="2" disallow="pedestrian" speed="13.89" length="229.00" width="3.25" shape="893.00,301.62 664.00,301.62"/>
    </edge>
    <edge id="a3_a4" from="a3" to="a4" priority="4" type="arterial">
        <lane id="a3_a4_0" index="0" allow="pedestrian" speed="13.89" length="249.00" width="2.00" shape="907.00,292.50 1156.00,292.50"/>
        <lane id="a3_a4_1" index="1" disallow="pedestrian" speed="13.89" length="249.00" width="3.25" shape="907.00,295.12 1156.00,295.12"/>
        <lane id="a3_a4_2" index="2" disallow="pedestrian" speed="13.89" length="249.00" width="3.25" shape="907.00,298.38 1156.00,298.38"/>
    </edge>
    <edge id="a3_s3" from="a3" to="s3" priority="2" type="side">
        <lane id="a3_s3_0" index="0" allow="pedestrian" speed="11.11" length="282.25" width="2.00" shape="896.00,289.50 896.00,7.25"/>
        <lane id="a3_s3_1" index="1" disallow="pedestrian" speed="11.11" length="282.25" width="3.00" shape="898.50,289.50 898.50,7.25"/>
    </edge>
    <edge id="a4_a3" from="a4" to="a3" priority="4" type="arterial">
        <lane id="a4_a3_0" index="0" allow="pedestrian" speed="13.89" length="249.00" width="2.00" shape="1156.00,307.50 907.00,307.50"/>
        <lane id="a4_a3_1" index="1" disallow="pedestrian" speed="13.89" length="249.00" width="3.25" shape="1156.00,304.88 907.00,304.88"/>
        <lane id="a4_a3_2" index="2" disallow="pedestrian" speed="13.89" length="249.00" width="3.25" shape="1156.00,301.62 907.00,301.62"/>
    </edge>
    <edge id="a4_a5" from="a4" to="a5" priority="4" type="arterial">
        <lane id="a4_a5_0" index="0" allow="pedestrian" speed="13.89" length="202.05" width="2.00" shape="1190.70,292.50 1392.75,292.50"/>
        <lane id="a4_a5_1" index="1" disallow="pedestrian" speed="13.89" length="202.05" width="3.25" shape="1190.70,295.12 1392.75,295.12"/>
        <lane id="a4_a5_2" index="2" disallow="pedestrian" speed="13.89" length="202.05" width="3.25" shape="1190.70,298.38 1392.75,298.38"/>
    </edge>
    <edge id="a4_n4" from="a4" to="n4" priority="3" type="collector" shape="1150.00,300.00 1208.82,321.41 1212.46,322.87 1215.99,324.57 1219.41,326.49 1222.69,328.63 1225.83,330.98 1228.80,333.53 1231.61,336.27 1234.23,339.18 1236.65,342.27 1238.86,345.50 1240.87,348.87 1272.57,406.49 1274.28,409.85 1275.78,413.31 1277.06,416.86 1278.11,420.48 1278.94,424.17 1279.53,427.89 1279.88,431.65 1280.00,435.42 1280.00,650.00">
        <lane id="a4_n4_0" index="0" allow="pedestrian" speed="13.89" length="371.30" width="2.00" shape="1190.24,310.12 1210.34,317.44 1214.18,318.98 1217.95,320.80 1221.61,322.85 1225.13,325.15 1228.49,327.66 1231.67,330.39 1234.68,333.32 1237.49,336.44 1240.08,339.76 1242.44,343.21 1244.56,346.76 1276.33,404.50 1278.13,408.04 1279.73,411.74 1281.10,415.55 1282.23,419.42 1283.12,423.37 1283.75,427.36 1284.12,431.39 1284.25,435.35 1284.25,642.75"/>
        <lane id="a4_n4_1" index="1" disallow="pedestrian" speed="13.89" length="371.30" width="3.25" shape="1189.34,312.59 1209.40,319.89 1213.12,321.38 1216.74,323.13 1220.25,325.10 1223.62,327.30 1226.85,329.71 1229.90,332.33 1232.78,335.14 1235.47,338.13 1237.96,341.31 1240.23,344.62 1242.28,348.06 1274.01,405.73 1275.75,409.16 1277.29,412.71 1278.61,416.36 1279.68,420.07 1280.54,423.86 1281.14,427.69 1281.50,431.55 1281.62,435.39 1281.62,642.75"/>
    </edge>
    <edge id="a5_a4" from="a5" to="a4" priority="4" type="arterial">
        <lane id="a5_a4_0" index="0" allow="pedestrian" speed="13.89" length="202.05" width="2.00" shape="1392.75,307.50 1190.70,307.50"/>
        <lane id="a5_a4_1" index="1" disallow="pedestrian" speed="13.89" length="202.05" width="3.25" shape="1392.75,304.88 1190.70,304.88"/>
        <lane id="a5_a4_2" index="2" disallow="pedestrian" speed="13.89" length="202.05" width="3.25" shape="1392.75,301.62 1190.70,301.62"/>
    </edge>
    <edge id="a5_n5" from="a5" to="n5" priority="3" type="collector">
        <lane id="a5_n5_0" index="0" allow="pedestrian" speed="13.89" length="334.25" width="2.00" shape="1404.25,310.50 1404.25,644.75"/>
        <lane id="a5_n5_1" index="1" disallow="pedestrian" speed="13.89" length="334.25" width="3.25" shape="1401.62,310.50 1401.62,644.75"/>
    </edge>
    <edge id="a5_s5" from="a5" to="s5" priority="3" type="collector">
        <lane id="a5_s5_0" index="0" allow="pedestrian" speed="13.89" length="284.25" width="2.00" shape="1395.75,289.50 1395.75,5.25"/>
        <lane id="a5_s5_1" index="1" disallow="pedestrian" speed="13.89" length="284.25" width="3.25" shape="1398.38,289.50 1398.38,5.25"/>
    </edge>
    <edge id="cn_a2" from="cn" to="a2" priority="3" type="collector">
        <lane id="cn_a2_0" index="0" allow="pedestrian" speed="13.89" length="329.00" width="2.00" shape="595.75,642.75 595.75,313.75"/>
        <lane id="cn_a2_1" index="1" disallow="pedestrian" speed="13.89" length="329.00" width="3.25" shape="598.38,642.75 598.38,313.75"/>
    </edge>
    <edge id="cn_n1" from="cn" to="n1" priority="3" type="collector">
        <lane id="cn_n1_0" index="0" allow="pedestrian" speed="13.89" length="335.75" width="2.00" shape="592.75,654.25 257.00,654.25"/>
        <lane id="cn_n1_1" index="1" disallow="pedestrian" speed="13.89" length="335.75" width="3.25" shape="592.75,651.62 257.00,651.62"/>
    </edge>
    <edge id="cn_n4" from="cn" to="n4" priority="3" type="collector">
        <lane id="cn_n4_0" index="0" allow="pedestrian" speed="13.89" length="665.50" width="2.00" shape="607.25,645.75 1272.75,645.75"/>
        <lane id="cn_n4_1" index="1" disallow="pedestrian" speed="13.89" length="665.50" width="3.25" shape="607.25,648.38 1272.75,648.38"/>
    </edge>
    <edge id="cs_a2" from="cs" to="a2" priority="3" type="collector">
        <lane id="cs_a2_0" index="0" allow="pedestrian" speed="13.89" length="279.00" width="2.00" shape="604.25,7.25 604.25,286.25"/>
        <lane id="cs_a2_1" index="1" disallow="pedestrian" speed="13.89" length="279.00" width="3.25" shape="601.62,7.25 601.62,286.25"/>
    </edge>
    <edge id="cs_s0" from="cs" to="s0" priority="3" type="collector">
        <lane id="cs_s0_0" index="0" allow="pedestrian" speed="13.89" length="587.50" width="2.00" shape="592.75,4.25 5.25,4.25"/>
        <lane id="cs_s0_1" index="1" disallow="pedestrian" speed="13.89" length="587.50" width="3.25" shape="592.75,1.62 5.25,1.62"/>
    </edge>
    <edge id="cs_s3" from="cs" to="s3" priority="3" type="collector">
        <lane id="cs_s3_0" index="0" allow="pedestrian" speed="13.89" length="285.75" width="2.00" shape="607.25,-4.25 893.00,-4.25"/>
        <lane id="cs_s3_1" index="1" disallow="pedestrian" speed="13.89" length="285.75" width="3.25" shape="607.25,-1.62 893.00,-1.62"/>
    </edge>
    <edge id="n0_a0" from="n0" to="a0" priority="3" type="collector">
        <lane id="n0_a0_0" index="0" allow="pedestrian" speed="13.89" length="334.25" width="2.00" shape="-4.25,644.75 -4.25,310.50"/>
        <lane id="n0_a0_1" index="1" disallow="pedestrian" speed="13.89" length="334.25" width="3.25" shape="-1.62,644.75 -1.62,310.50"/>
    </edge>
    <edge id="n0_n1" from="n0" to="n1" priority="3" type="collector">
        <lane id="n0_n1_0" index="0" allow="pedestrian" speed="13.89" length="237.75" width="2.00" shape="5.25,645.75 243.00,645.75"/>
        <lane id="n0_n1_1" index="1" disallow="pedestrian" speed="13.89" length="237.75" width="3.25" shape="5.25,648.38 243.00,648.38"/>
    </edge>
    <edge id="n1_a1" from="n1" to="a1" priority="2" type="side">
        <lane id="n1_a1_0" index="0" allow="pedestrian" speed="11.11" length="332.25" width="2.00" shape="246.00,642.75 246.00,310.50"/>
        <lane id="n1_a1_1" index="1" disallow="pedestrian" speed="11.11" length="332.25" width="3.00" shape="248.50,642.75 248.50,310.50"/>
    </edge>
    <edge id="n1_cn" from="n1" to="cn" priority="3" type="collector">
        <lane id="n1_cn_0" index="0" allow="pedestrian" speed="13.89" length="335.75" width="2.00" shape="257.00,645.75 592.75,645.75"/>
        <lane id="n1_cn_1" index="1" disallow="pedestrian" speed="13.89" length="335.75" width="3.25" shape="257.00,648.38 592.75,648.38"/>
    </edge>
    <edge id="n1_n0" from="n1" to="n0" priority="3" type="collector">
        <lane id="n1_n0_0" index="0" allow="pedestrian" speed="13.89" length="237.75" width="2.00" shape="243.00,654.25 5.25,654.25"/>
        <lane id="n1_n0_1" index="1" disallow="pedestrian" speed="13.89" length="237.75" width="3.25" shape="243.00,651.62 5.25,651.62"/>
    </edge>
    <edge id="n4_a4" from="n4" to="a4" priority="3" type="collector" shape="1280.00,650.00 1280.00,435.42 1279.88,431.65 1279.53,427.89 1278.94,424.17 1278.11,420.48 1277.06,416.86 1275.78,413.31 1274.28,409.85 1272.57,406.49 1240.87,348.87 1238.86,345.50 1236.65,342.27 1234.23,339.18 1231.61,336.27 1228.80,333.53 1225.83,330.98 1222.69,328.63 1219.41,326.49 1215.99,324.57 1212.46,322.87 1208.82,321.41 1150.00,300.00">
        <lane id="n4_a4_0" index="0" allow="pedestrian" speed="13.89" length="364.12" width="2.00" shape="1275.75,642.75 1275.75,435.49 1275.64,431.91 1275.31,428.42 1274.76,424.97 1273.99,421.54 1273.02,418.17 1271.83,414.88 1270.43,411.66 1268.81,408.48 1237.18,350.98 1235.28,347.79 1233.22,344.78 1230.97,341.92 1228.54,339.22 1225.93,336.67 1223.17,334.30 1220.25,332.11 1217.21,330.13 1214.03,328.34 1210.74,326.76 1207.30,325.38 1187.33,318.11"/>
        <lane id="n4_a4_1" index="1" disallow="pedestrian" speed="13.89" length="364.12" width="3.25" shape="1278.38,642.75 1278.38,435.45 1278.26,431.75 1277.92,428.09 1277.34,424.48 1276.54,420.89 1275.51,417.36 1274.27,413.91 1272.81,410.54 1271.13,407.25 1239.46,349.68 1237.49,346.38 1235.34,343.23 1232.99,340.23 1230.44,337.40 1227.70,334.73 1224.81,332.25 1221.76,329.96 1218.57,327.88 1215.24,326.01 1211.80,324.36 1208.24,322.93 1188.23,315.64"/>
    </edge>
    <edge id="n4_cn" from="n4" to="cn" priority="3" type="collector">
        <lane id="n4_cn_0" index="0" allow="pedestrian" speed="13.89" length="665.50" width="2.00" shape="1272.75,654.25 607.25,654.25"/>
        <lane id="n4_cn_1" index="1" disallow="pedestrian" speed="13.89" length="665.50" width="3.25" shape="1272.75,651.62 607.25,651.62"/>
    </edge>
    <edge id="n4_n5" from="n4" to="n5" priority="3" type="collector">
        <lane id="n4_n5_0" index="0" allow="pedestrian" speed="13.89" length="107.50" width="2.00" shape="1287.25,645.75 1394.75,645.75"/>
        <lane id="n4_n5_1" index="1" disallow="pedestrian" speed="13.89" length="107.50" width="3.25" shape="1287.25,648.38 1394.75,648.38"/>
    </edge>
    <edge id="n5_a5" from="n5" to="a5" priority="3" type="collector">
        <lane id="n5_a5_0" index="0" allow="pedestrian" speed="13.89" length="334.25" width="2.00" shape="1395.75,644.75 1395.75,310.50"/>
        <lane id="n5_a5_1" index="1" disallow="pedestrian" speed="13.89" length="334.25" width="3.25" shape="1398.38,644.75 1398.38,310.50"/>
    </edge>
    <edge id="n5_n4" from="n5" to="n4" priority="3" type="collector">
        <lane id="n5_n4_0" index="0" allow="pedestrian" speed="13.89" length="107.50" width="2.00" shape="1394.75,654.25 1287.25,654.25"/>
        <lane id="n5_n4_1" index="1" disallow="pedestrian" speed="13.89" length="107.50" width="3.25" shape="1394.75,651.62 1287.25,651.62"/>
    </edge>
    <edge id="s0_a0" from="s0" to="a0" priority="3" type="collector">
        <lane id="s0_a0_0" index="0" allow="pedestrian" speed="13.89" length="284.25" width="2.00" shape="4.25,5.25 4.25,289.50"/>
        <lane id="s0_a0_1" index="1" disallow="pedestrian" speed="13.89" length="284.25" width="3.25" shape="1.62,5.25 1.62,289.50"/>
    </edge>
    <edge id="s0_cs" from="s0" to="cs" priority="3" type="collector">
        <lane id="s0_cs_0" index="0" allow="pedestrian" speed="13.89" length="587.50" width="2.00" shape="5.25,-4.25 592.75,-4.25"/>
        <lane id="s0_cs_1" index="1" disallow="pedestrian" speed="13.89" length="587.50" width="3.25" shape="5.25,-1.62 592.75,-1.62"/>
    </edge>
    <edge id="s3_a3" from="s3" to="a3" priority="2" type="side">
        <lane id="s3_a3_0" index="0" allow="pedestrian" speed="11.11" length="282.25" width="2.00" shape="904.00,7.25 904.00,289.50"/>
        <lane id="s3_a3_1" index="1" disallow="pedestrian" speed="11.11" length="282.25" width="3.00" shape="901.50,7.25 901.50,289.50"/>
    </edge>
    <edge id="s3_cs" from="s3" to="cs" priority="3" type="collector">
        <lane id="s3_cs_0" index="0" allow="pedestrian" speed="13.89" length="285.75" width="2.00" shape="893.00,4.25 607.25,4.25"/>
        <lane id="s3_cs_1" index="1" disallow="pedestrian" speed="13.89" length="285.75" width="3.25" shape="893.00,1.62 607.25,1.62"/>
    </edge>
    <edge id="s3_s5" from="s3" to="s5" priority="3" type="collector">
        <lane id="s3_s5_0" index="0" allow="pedestrian" speed="13.89" length="487.75" width="2.00" shape="907.00,-4.25 1394.75,-4.25"/>
        <lane id="s3_s5_1" index="1" disallow="pedestrian" speed="13.89" length="487.75" width="3.25" shape="907.00,-1.62 1394.75,-1.62"/>
    </edge>
    <edge id="s5_a5" from="s5" to="a5" priority="3" type="collector">
        <lane id="s5_a5_0" index="0" allow="pedestrian" speed="13.89" length="284.25" width="2.00" shape="1404.25,5.25 1404.25,289.50"/>
        <lane id="s5_a5_1" index="1" disallow="pedestrian" speed="13.89" length="284.25" width="3.25" shape="1401.62,5.25 1401.62,289.50"/>
    </edge>
    <edge id="s5_s3" from="s5" to="s3" priority="3" type="collector">
        <lane id="s5_s3_0" index="0" allow="pedestrian" speed="13.89" length="487.75" width="2.00" shape="1394.75,4.25 907.00,4.25"/>
        <lane id="s5_s3_1" index="1" disallow="pedestrian" speed="13.89" length="487.75" width="3.25" shape="1394.75,1.62 907.00,1.62"/>
    </edge>

    <tlLogic id="a0" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="37" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="a1" type="static" programID="0" offset="0">
        <phase duration="37" state="rrgGGGGgGrr"/>
        <phase duration="5"  state="rrgGGGGgrrr"/>
        <phase duration="3"  state="rryyyyyyrrr"/>
        <phase duration="37" state="ggrrrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="a2" type="static" programID="0" offset="0">
        <phase duration="33" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyygrrryyygrrrr"/>
        <phase duration="6"  state="rrrrrrGrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrryrrrrrryrrrr"/>
        <phase duration="32" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrrrrrr"/>
    </tlLogic>

    <junction id="a0" type="traffic_light" x="0.00" y="300.00" incLanes="n0_a0_0 n0_a0_1 a1_a0_0 a1_a0_1 a1_a0_2 s0_a0_0 s0_a0_1 :a0_w1_0 :a0_w2_0 :a0_w0_0" intLanes=":a0_0_0 :a0_6_0 :a0_7_0 :a0_8_0 :a0_9_0 :a0_5_0 :a0_c0_0 :a0_c1_0 :a0_c2_0" shape="-5.25,310.50 5.25,310.50 5.47,309.39 5.75,309.00 6.14,308.72 6.64,308.56 7.25,308.50 7.25,291.50 6.14,291.28 5.75,291.00 5.47,290.61 5.31,290.11 5.25,289.50 -5.25,289.50">
        <request index="0" response="101001000" foes="101001000" cont="0"/>
        <request index="1" response="011101000" foes="011101000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000000" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="0"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="a1" type="traffic_light" x="250.00" y="300.00" incLanes="n1_a1_0 n1_a1_1 a2w_a1_0 a2w_a1_1 a2w_a1_2 a0_a1_0 a0_a1_1 a0_a1_2 :a1_w1_0 :a1_w2_0 :a1_w0_0" intLanes=":a1_8_0 :a1_9_0 :a1_10_0 :a1_3_0 :a1_3_1 :a1_5_0 :a1_5_1 :a1_11_0 :a1_c0_0 :a1_c1_0 :a1_c2_0" shape="245.00,310.50 255.00,310.50 255.22,309.39 255.50,309.00 255.89,308.72 256.39,308.56 257.00,308.50 257.00,291.50 243.00,291.50 243.00,308.50 244.11,308.72 244.50,309.00 244.78,309.39 244.94,309.89">
        <request index="0"  response="10100011000" foes="10100011000" cont="1"/>
        <request index="1"  response="01111111000" foes="01111111000" cont="1"/>
        <request index="2"  response="01100000000" foes="01110000000" cont="1"/>
        <request index="3"  response="11000000011" foes="11010000011" cont="0"/>
        <request index="4"  response="11000000010" foes="11010000011" cont="0"/>
        <request index="5"  response="11000000000" foes="11000000010" cont="0"/>
        <request index="6"  response="11000000010" foes="11000000010" cont="0"/>
        <request index="7"  response="10100011110" foes="10100011110" cont="1"/>
        <request index="8"  response="00000000000" foes="00010000111" cont="0"/>
        <request index="9"  response="00000000000" foes="00001111110" cont="0"/>
        <request index="10" response="00000000000" foes="00011111001" cont="0"/>
    </junction>
    <junction id="a2" type="traffic_light" x="600.00" y="300.00" incLanes="cn_a2_0 cn_a2_1 a2e_a2_0 a2e_a2_1 a2e_a2_2 a2e_a2_3 cs_a2_0 cs_a2_1 a2w_a2_0 a2w_a2_1 a2w_a2_2 a2w_a2_3 :a2_w1_0 :a2_w2_0 :a2_w3_0 :a2_w0_0" intLanes=":a2_14_0 :a2_1_0 :a2_15_0 :a2_16_0 :a2_4_0 :a2_4_1 :a2_17_0 :a2_18_0 :a2_8_0 :a2_19_0 :a2_20_0 :a2_11_0 :a2_11_1 :a2_21_0 :a2_c0_0 :a2_c1_0 :a2_c2_0 :a2_c3_0" shape="594.75,313.75 605.25,313.75 605.47,312.64 605.75,312.25 606.14,311.97 606.64,311.81 607.25,311.75 607.25,291.50 606.14,290.92 605.75,290.19 605.47,289.17 605.31,287.85 605.25,286.25 594.75,286.25 594.53,287.36 594.25,287.75 593.86,288.03 593.36,288.19 592.75,288.25 592.75,308.50 593.86,309.08 594.25,309.81 594.53,310.83 594.69,312.15">
        <request index="0"  response="100100000000110000" foes="100100000000110000" cont="1"/>
        <request index="1"  response="010111110001110000" foes="010111111001110000" cont="0"/>
        <request index="2"  response="001111100101110000" foes="001111100101110000" cont="1"/>
        <request index="3"  response="001100000000000000" foes="001110000100000000" cont="1"/>
        <request index="4"  response="101000000000000101" foes="101010001100000111" cont="0"/>
        <request index="5"  response="101000001000000100" foes="101010001100000111" cont="0"/>
        <request index="6"  response="011001111000000100" foes="011001111100000110" cont="1"/>
        <request index="7"  response="011001100000000000" foes="011001100000000000" cont="1"/>
        <request index="8"  response="010111100001111000" foes="010111100001111100" cont="0"/>
        <request index="9"  response="110011100001110010" foes="110011100001110010" cont="1"/>
        <request index="10" response="110000000000000000" foes="110000000001000010" cont="1"/>
        <request index="11" response="101000001010000000" foes="101000001111000110" cont="0"/>
        <request index="12" response="101000001000000100" foes="101000001111000110" cont="0"/>
        <request index="13" response="100100001000111100" foes="100100001100111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010000100001111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001100011111100" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000011111000010" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011111000110001" cont="0"/>
    </junction>
    <junction id="a2e" type="priority" x="660.00" y="300.00" incLanes="a3_a2e_0 a3_a2e_1 a3_a2e_2 a2_a2e_0 a2_a2e_1 a2_a2e_2" intLanes=":a2e_0_0 :a2e_0_1 :a2e_0_2 :a2e_3_0 :a2e_3_1" shape="664.00,308.50 664.00,291.50 656.00,291.50 656.00,311.75 659.03,310.91 660.97,309.34 662.21,308.74">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="a2w" type="priority" x="540.00" y="300.00" incLanes="a2_a2w_0 a2_a2w_1 a2_a2w_2 a1_a2w_0 a1_a2w_1 a1_a2w_2" intLanes=":a2w_0_0 :a2w_0_1 :a2w_2_0 :a2w_2_1 :a2w_2_2" shape="544.00,308.50 544.00,288.25 540.97,289.09 539.03,290.66 537.79,291.26 536.00,291.50 536.00,308.50">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="a3" type="priority_stop" x="900.00" y="300.00" incLanes="a4_a3_0 a4_a3_1 a4_a3_2 s3_a3_0 s3_a3_1 a2e_a3_0 a2e_a3_1 a2e_a3_2 :a3_w2_0" intLanes=":a3_0_0 :a3_0_1 :a3_8_0 :a3_3_0 :a3_4_0 :a3_9_0 :a3_6_0 :a3_6_1 :a3_c0_0" shape="907.00,308.50 907.00,291.50 905.89,291.28 905.50,291.00 905.22,290.61 905.06,290.11 905.00,289.50 895.00,289.50 894.78,290.61 894.50,291.00 894.11,291.28 893.61,291.44 893.00,291.50 893.00,308.50">
        <request index="0" response="000000000" foes="000010000" cont="0"/>
        <request index="1" response="000000000" foes="000010000" cont="0"/>
        <request index="2" response="111100000" foes="111110000" cont="1"/>
        <request index="3" response="011000000" foes="111000000" cont="0"/>
        <request index="4" response="011000111" foes="111000111" cont="0"/>
        <request index="5" response="100000000" foes="100000100" cont="1"/>
        <request index="6" response="000000000" foes="000011100" cont="0"/>
        <request index="7" response="000000000" foes="000011100" cont="0"/>
        <request index="8" response="000011000" foes="000111100" cont="0"/>
    </junction>
    <junction id="a4" type="priority" x="1150.00" y="300.00" incLanes="n4_a4_0 n4_a4_1 a5_a4_0 a5_a4_1 a5_a4_2 a3_a4_0 a3_a4_1 a3_a4_2" intLanes=":a4_0_0 :a4_1_0 :a4_2_0 :a4_3_0 :a4_3_1 :a4_5_0 :a4_5_1 :a4_8_0" shape="1186.99,319.05 1190.58,309.18 1190.70,308.50 1190.70,291.50 1156.00,291.50 1156.00,308.50 1162.91,308.89 1167.89,309.99 1171.87,311.68 1175.76,313.83 1180.49,316.33">
        <request index="0" response="00011000" foes="00011000" cont="0"/>
        <request index="1" response="11111000" foes="11111000" cont="0"/>
        <request index="2" response="00000000" foes="10000000" cont="0"/>
        <request index="3" response="00000000" foes="10000011" cont="0"/>
        <request index="4" response="00000000" foes="10000011" cont="0"/>
        <request index="5" response="00000000" foes="00000010" cont="0"/>
        <request index="6" response="00000000" foes="00000010" cont="0"/>
        <request index="7" response="00011100" foes="00011110" cont="1"/>
    </junction>
    <junction id="a5" type="priority" x="1400.00" y="300.00" incLanes="n5_a5_0 n5_a5_1 s5_a5_0 s5_a5_1 a4_a5_0 a4_a5_1 a4_a5_2" intLanes=":a5_0_0 :a5_1_0 :a5_2_0 :a5_3_0 :a5_4_0 :a5_5_0" shape="1394.75,310.50 1405.25,310.50 1405.25,289.50 1394.75,289.50 1394.53,290.61 1394.25,291.00 1393.86,291.28 1393.36,291.44 1392.75,291.50 1392.75,308.50 1393.86,308.72 1394.25,309.00 1394.53,309.39 1394.69,309.89">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100010" foes="100010" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="cn" type="priority" x="600.00" y="650.00" incLanes="n4_cn_0 n4_cn_1 a2_cn_0 a2_cn_1 n1_cn_0 n1_cn_1" intLanes=":cn_0_0 :cn_6_0 :cn_2_0 :cn_3_0 :cn_4_0 :cn_5_0" shape="607.25,655.25 607.25,644.75 606.14,644.53 605.75,644.25 605.47,643.86 605.31,643.36 605.25,642.75 594.75,642.75 594.53,643.86 594.25,644.25 593.86,644.53 593.36,644.69 592.75,644.75 592.75,655.25">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="cs" type="priority" x="600.00" y="0.00" incLanes="a2_cs_0 a2_cs_1 s3_cs_0 s3_cs_1 s0_cs_0 s0_cs_1" intLanes=":cs_0_0 :cs_1_0 :cs_2_0 :cs_3_0 :cs_4_0 :cs_6_0" shape="594.75,7.25 605.25,7.25 605.47,6.14 605.75,5.75 606.14,5.47 606.64,5.31 607.25,5.25 607.25,-5.25 592.75,-5.25 592.75,5.25 593.86,5.47 594.25,5.75 594.53,6.14 594.69,6.64">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="n0" type="priority" x="0.00" y="650.00" incLanes="n1_n0_0 n1_n0_1 a0_n0_0 a0_n0_1" intLanes=":n0_0_0 :n0_1_0" shape="5.25,655.25 5.25,644.75 -5.25,644.75 -4.96,647.96 -4.08,650.58 -2.62,652.62 -0.58,654.08 2.04,654.96">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n1" type="priority" x="250.00" y="650.00" incLanes="cn_n1_0 cn_n1_1 a1_n1_0 a1_n1_1 n0_n1_0 n0_n1_1 :n1_w2_0" intLanes=":n1_0_0 :n1_6_0 :n1_2_0 :n1_3_0 :n1_7_0 :n1_5_0 :n1_c0_0" shape="257.00,655.25 257.00,644.75 255.89,644.53 255.50,644.25 255.22,643.86 255.06,643.36 255.00,642.75 245.00,642.75 244.78,643.86 244.50,644.25 244.11,644.53 243.61,644.69 243.00,644.75 243.00,655.25">
        <request index="0" response="0000000" foes="0001000" cont="0"/>
        <request index="1" response="1110000" foes="1111000" cont="1"/>
        <request index="2" response="0100000" foes="1100000" cont="0"/>
        <request index="3" response="0100011" foes="1100011" cont="0"/>
        <request index="4" response="1000000" foes="1000010" cont="1"/>
        <request index="5" response="0000000" foes="0001110" cont="0"/>
        <request index="6" response="0001100" foes="0011110" cont="0"/>
    </junction>
    <junction id="n4" type="priority" x="1280.00" y="650.00" incLanes="n5_n4_0 n5_n4_1 a4_n4_0 a4_n4_1 cn_n4_0 cn_n4_1" intLanes=":n4_0_0 :n4_6_0 :n4_2_0 :n4_3_0 :n4_4_0 :n4_5_0" shape="1287.25,655.25 1287.25,644.75 1286.14,644.53 1285.75,644.25 1285.47,643.86 1285.31,643.36 1285.25,642.75 1274.75,642.75 1274.53,643.86 1274.25,644.25 1273.86,644.53 1273.36,644.69 1272.75,644.75 1272.75,655.25">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="n5" type="priority" x="1400.00" y="650.00" incLanes="a5_n5_0 a5_n5_1 n4_n5_0 n4_n5_1" intLanes=":n5_0_0 :n5_1_0" shape="1405.25,644.75 1394.75,644.75 1394.75,655.25 1397.96,654.96 1400.58,654.08 1402.62,652.62 1404.08,650.58 1404.96,647.96">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="s0" type="priority" x="0.00" y="0.00" incLanes="a0_s0_0 a0_s0_1 cs_s0_0 cs_s0_1" intLanes=":s0_0_0 :s0_1_0" shape="-5.25,5.25 5.25,5.25 5.25,-5.25 2.04,-4.96 -0.58,-4.08 -2.62,-2.62 -4.08,-0.58 -4.96,2.04">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="s3" type="priority" x="900.00" y="0.00" incLanes="a3_s3_0 a3_s3_1 s5_s3_0 s5_s3_1 cs_s3_0 cs_s3_1 :s3_w1_0" intLanes=":s3_0_0 :s3_1_0 :s3_6_0 :s3_3_0 :s3_4_0 :s3_7_0 :s3_c0_0" shape="895.00,7.25 905.00,7.25 905.22,6.14 905.50,5.75 905.89,5.47 906.39,5.31 907.00,5.25 907.00,-5.25 893.00,-5.25 893.00,5.25 894.11,5.47 894.50,5.75 894.78,6.14 894.94,6.64">
        <request index="0" response="0001000" foes="1001000" cont="0"/>
        <request index="1" response="0111000" foes="1111000" cont="0"/>
        <request index="2" response="1000000" foes="1100000" cont="1"/>
        <request index="3" response="0000000" foes="0100011" cont="0"/>
        <request index="4" response="0000000" foes="0000010" cont="0"/>
        <request index="5" response="1001100" foes="1001110" cont="1"/>
        <request index="6" response="0000011" foes="0100111" cont="0"/>
    </junction>
    <junction id="s5" type="priority" x="1400.00" y="0.00" incLanes="a5_s5_0 a5_s5_1 s3_s5_0 s3_s5_1" intLanes=":s5_0_0 :s5_1_0" shape="1394.75,5.25 1405.25,5.25 1404.96,2.04 1404.08,-0.58 1402.62,-2.62 1400.58,-4.08 1397.96,-4.96 1394.75,-5.25">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <junction id=":a0_6_0" type="internal" x="-0.94" y="304.89" incLanes=":a0_1_0 s0_a0_1" intLanes=":a0_3_0 :a0_5_0 :a0_c0_0 :a0_c1_0"/>
    <junction id=":a0_7_0" type="internal" x="2.90" y="306.50" incLanes=":a0_2_0" intLanes=":a0_5_0 :a0_c0_0 :a0_c1_0"/>
    <junction id=":a0_8_0" type="internal" x="-1.21" y="293.50" incLanes=":a0_3_0" intLanes=":a0_0_0 :a0_1_0 :a0_5_0 :a0_c1_0 :a0_c2_0"/>
    <junction id=":a0_9_0" type="internal" x="3.25" y="293.85" incLanes=":a0_4_0" intLanes=":a0_c1_0 :a0_c2_0"/>
    <junction id=":a1_8_0" type="internal" x="247.00" y="306.20" incLanes=":a1_0_0" intLanes=":a1_3_0 :a1_3_1 :a1_c0_0 :a1_c2_0"/>
    <junction id=":a1_9_0" type="internal" x="253.00" y="299.37" incLanes=":a1_1_0" intLanes=":a1_3_0 :a1_3_1 :a1_5_0 :a1_5_1 :a1_7_0 :a1_c0_0 :a1_c1_0"/>
    <junction id=":a1_10_0" type="internal" x="252.75" y="306.50" incLanes=":a1_2_0" intLanes=":a1_7_0 :a1_c0_0 :a1_c1_0"/>
    <junction id=":a1_11_0" type="internal" x="246.54" y="299.10" incLanes=":a1_7_0 a2w_a1_1 a2w_a1_2" intLanes=":a1_1_0 :a1_2_0 :a1_3_0 :a1_3_1 :a1_c0_0 :a1_c2_0"/>
    <junction id=":a2_14_0" type="internal" x="596.75" y="306.89" incLanes=":a2_0_0" intLanes=":a2_4_0 :a2_4_1 :a2_9_0 :a2_c0_0 :a2_c3_0"/>
    <junction id=":a2_15_0" type="internal" x="599.08" y="306.60" incLanes=":a2_2_0 cs_a2_1" intLanes=":a2_4_0 :a2_4_1 :a2_6_0 :a2_7_0 :a2_8_0 :a2_11_0 :a2_11_1 :a2_13_0 :a2_c0_0 :a2_c1_0"/>
    <junction id=":a2_16_0" type="internal" x="602.90" y="309.75" incLanes=":a2_3_0" intLanes=":a2_8_0 :a2_13_0 :a2_c0_0 :a2_c1_0"/>
    <junction id=":a2_17_0" type="internal" x="603.29" y="300.58" incLanes=":a2_6_0 a2w_a2_1 a2w_a2_2" intLanes=":a2_1_0 :a2_2_0 :a2_8_0 :a2_9_0 :a2_10_0 :a2_11_0 :a2_11_1 :a2_c1_0 :a2_c2_0"/>
    <junction id=":a2_18_0" type="internal" x="603.25" y="293.11" incLanes=":a2_7_0" intLanes=":a2_2_0 :a2_11_0 :a2_11_1 :a2_c1_0 :a2_c2_0"/>
    <junction id=":a2_19_0" type="internal" x="600.92" y="293.40" incLanes=":a2_9_0 cn_a2_1" intLanes=":a2_0_0 :a2_1_0 :a2_4_0 :a2_4_1 :a2_6_0 :a2_11_0 :a2_11_1 :a2_13_0 :a2_c2_0 :a2_c3_0"/>
    <junction id=":a2_20_0" type="internal" x="597.10" y="290.25" incLanes=":a2_10_0" intLanes=":a2_1_0 :a2_6_0 :a2_c2_0 :a2_c3_0"/>
    <junction id=":a2_21_0" type="internal" x="596.71" y="299.42" incLanes=":a2_13_0 a2e_a2_1 a2e_a2_2" intLanes=":a2_1_0 :a2_2_0 :a2_3_0 :a2_4_0 :a2_4_1 :a2_8_0 :a2_9_0 :a2_c0_0 :a2_c3_0"/>
    <junction id=":a3_8_0" type="internal" x="903.46" y="300.90" incLanes=":a3_2_0 a2e_a3_1 a2e_a3_2" intLanes=":a3_4_0 :a3_5_0 :a3_6_0 :a3_6_1 :a3_c0_0"/>
    <junction id=":a3_9_0" type="internal" x="897.25" y="293.50" incLanes=":a3_5_0" intLanes=":a3_2_0 :a3_c0_0"/>
    <junction id=":a4_8_0" type="internal" x="1160.33" y="299.11" incLanes=":a4_7_0 a5_a4_1 a5_a4_2" intLanes=":a4_1_0 :a4_2_0 :a4_3_0 :a4_3_1"/>
    <junction id=":cn_6_0" type="internal" x="603.18" y="650.96" incLanes=":cn_1_0 n1_cn_1" intLanes=":cn_3_0 :cn_4_0 :cn_5_0"/>
    <junction id=":cs_6_0" type="internal" x="596.82" y="-0.96" incLanes=":cs_5_0 s3_cs_1" intLanes=":cs_1_0 :cs_2_0 :cs_3_0"/>
    <junction id=":n1_6_0" type="internal" x="253.11" y="650.96" incLanes=":n1_1_0 n0_n1_1" intLanes=":n1_3_0 :n1_4_0 :n1_5_0 :n1_c0_0"/>
    <junction id=":n1_7_0" type="internal" x="247.25" y="646.75" incLanes=":n1_4_0" intLanes=":n1_1_0 :n1_c0_0"/>
    <junction id=":n4_6_0" type="internal" x="1283.18" y="650.96" incLanes=":n4_1_0 cn_n4_1" intLanes=":n4_3_0 :n4_4_0 :n4_5_0"/>
    <junction id=":s3_6_0" type="internal" x="902.75" y="3.25" incLanes=":s3_2_0" intLanes=":s3_5_0 :s3_c0_0"/>
    <junction id=":s3_7_0" type="internal" x="896.89" y="-0.96" incLanes=":s3_5_0 s5_s3_1" intLanes=":s3_1_0 :s3_2_0 :s3_3_0 :s3_c0_0"/>

    <connection from="a0_a1" to="a1_a2w" fromLane="1" toLane="1" via=":a1_5_0" tl="a1" linkIndex="5" dir="s" state="o"/>
    <connection from="a0_a1" to="a1_a2w" fromLane="2" toLane="2" via=":a1_5_1" tl="a1" linkIndex="6" dir="s" state="o"/>
    <connection from="a0_a1" to="a1_n1" fromLane="2" toLane="1" via=":a1_7_0" tl="a1" linkIndex="7" dir="l" state="o"/>
    <connection from="a0_n0" to="n0_n1" fromLane="1" toLane="1" via=":n0_1_0" dir="r" state="M"/>
    <connection from="a0_s0" to="s0_cs" fromLane="1" toLane="1" via=":s0_0_0" dir="l" state="M"/>
    <connection from="a1_a0" to="a0_n0" fromLane="1" toLane="1" via=":a0_2_0" tl="a0" linkIndex="2" dir="r" state="o"/>
    <connection from="a1_a0" to="a0_s0" fromLane="2" toLane="1" via=":a0_3_0" tl="a0" linkIndex="3" dir="l" state="o"/>
    <connection from="a1_a2w" to="a2w_a2" fromLane="1" toLane="1" via=":a2w_2_0" dir="s" state="M"/>
    <connection from="a1_a2w" to="a2w_a2" fromLane="2" toLane="2" via=":a2w_2_1" dir="s" state="M"/>
    <connection from="a1_a2w" to="a2w_a2" fromLane="2" toLane="3" via=":a2w_2_2" dir="s" state="M"/>
    <connection from="a1_n1" to="n1_cn" fromLane="1" toLane="1" via=":n1_2_0" dir="r" state="m"/>
    <connection from="a1_n1" to="n1_n0" fromLane="1" toLane="1" via=":n1_3_0" dir="l" state="m"/>
    <connection from="a2_a2e" to="a2e_a3" fromLane="1" toLane="1" via=":a2e_3_0" dir="s" state="M"/>
    <connection from="a2_a2e" to="a2e_a3" fromLane="2" toLane="2" via=":a2e_3_1" dir="s" state="M"/>
    <connection from="a2_a2w" to="a2w_a1" fromLane="1" toLane="1" via=":a2w_0_0" dir="s" state="M"/>
    <connection from="a2_a2w" to="a2w_a1" fromLane="2" toLane="2" via=":a2w_0_1" dir="s" state="M"/>
    <connection from="a2_cn" to="cn_n4" fromLane="1" toLane="1" via=":cn_2_0" dir="r" state="m"/>
    <connection from="a2_cn" to="cn_n1" fromLane="1" toLane="1" via=":cn_3_0" dir="l" state="m"/>
    <connection from="a2_cs" to="cs_s0" fromLane="1" toLane="1" via=":cs_0_0" dir="r" state="m"/>
    <connection from="a2_cs" to="cs_s3" fromLane="1" toLane="1" via=":cs_1_0" dir="l" state="m"/>
    <connection from="a2e_a2" to="a2_cn" fromLane="1" toLane="1" via=":a2_3_0" tl="a2" linkIndex="3" dir="r" state="o"/>
    <connection from="a2e_a2" to="a2_a2w" fromLane="1" toLane="1" via=":a2_4_0" tl="a2" linkIndex="4" dir="s" state="o"/>
    <connection from="a2e_a2" to="a2_a2w" fromLane="2" toLane="2" via=":a2_4_1" tl="a2" linkIndex="5" dir="s" state="o"/>
    <connection from="a2e_a2" to="a2_cs" fromLane="3" toLane="1" via=":a2_6_0" tl="a2" linkIndex="6" dir="l" state="o"/>
    <connection from="a2e_a3" to="a3_s3" fromLane="1" toLane="1" via=":a3_5_0" dir="r" state="m"/>
    <connection from="a2e_a3" to="a3_a4" fromLane="1" toLane="1" via=":a3_6_0" dir="s" state="M"/>
    <connection from="a2e_a3" to="a3_a4" fromLane="2" toLane="2" via=":a3_6_1" dir="s" state="M"/>
    <connection from="a2w_a1" to="a1_n1" fromLane="1" toLane="1" via=":a1_2_0" tl="a1" linkIndex="2" dir="r" state="o"/>
    <connection from="a2w_a1" to="a1_a0" fromLane="1" toLane="1" via=":a1_3_0" tl="a1" linkIndex="3" dir="s" state="o"/>
    <connection from="a2w_a1" to="a1_a0" fromLane="2" toLane="2" via=":a1_3_1" tl="a1" linkIndex="4" dir="s" state="o"/>
    <connection from="a2w_a2" to="a2_cs" fromLane="1" toLane="1" via=":a2_10_0" tl="a2" linkIndex="10" dir="r" state="o"/>
    <connection from="a2w_a2" to="a2_a2e" fromLane="1" toLane="1" via=":a2_11_0" tl="a2" linkIndex="11" dir="s" state="o"/>
    <connection from="a2w_a2" to="a2_a2e" fromLane="2" toLane="2" via=":a2_11_1" tl="a2" linkIndex="12" dir="s" state="o"/>
    <connection from="a2w_a2" to="a2_cn" fromLane="3" toLane="1" via=":a2_13_0" tl="a2" linkIndex="13" dir="l" state="o"/>
    <connection from="a3_a2e" to="a2e_a2" fromLane="1" toLane="1" via=":a2e_0_0" dir="s" state="M"/>
    <connection from="a3_a2e" to="a2e_a2" fromLane="2" toLane="2" via=":a2e_0_1" dir="s" state="M"/>
    <connection from="a3_a2e" to="a2e_a2" fromLane="2" toLane="3" via=":a2e_0_2" dir="s" state="M"/>
    <connection from="a3_a4" to="a4_a5" fromLane="1" toLane="1" via=":a4_5_0" dir="s" state="M"/>
    <connection from="a3_a4" to="a4_a5" fromLane="2" toLane="2" via=":a4_5_1" dir="s" state="M"/>
    <connection from="a3_a4" to="a4_n4" fromLane="2" toLane="1" via=":a4_7_0" dir="L" state="m"/>
    <connection from="a3_s3" to="s3_cs" fromLane="1" toLane="1" via=":s3_0_0" dir="r" state="m"/>
    <connection from="a3_s3" to="s3_s5" fromLane="1" toLane="1" via=":s3_1_0" dir="l" state="m"/>
    <connection from="a4_a3" to="a3_a2e" fromLane="1" toLane="1" via=":a3_0_0" dir="s" state="M"/>
    <connection from="a4_a3" to="a3_a2e" fromLane="2" toLane="2" via=":a3_0_1" dir="s" state="M"/>
    <connection from="a4_a3" to="a3_s3" fromLane="2" toLane="1" via=":a3_2_0" dir="l" state="m"/>
    <connection from="a4_a5" to="a5_s5" fromLane="1" toLane="1" via=":a5_4_0" dir="r" state="M"/>
    <connection from="a4_a5" to="a5_n5" fromLane="2" toLane="1" via=":a5_5_0" dir="l" state="M"/>
    <connection from="a4_n4" to="n4_n5" fromLane="1" toLane="1" via=":n4_2_0" dir="r" state="m"/>
    <connection from="a4_n4" to="n4_cn" fromLane="1" toLane="1" via=":n4_3_0" dir="l" state="m"/>
    <connection from="a5_a4" to="a4_n4" fromLane="1" toLane="1" via=":a4_2_0" dir="r" state="M"/>
    <connection from="a5_a4" to="a4_a3" fromLane="1" toLane="1" via=":a4_3_0" dir="s" state="M"/>
    <connection from="a5_a4" to="a4_a3" fromLane="2" toLane="2" via=":a4_3_1" dir="s" state="M"/>
    <connection from="a5_n5" to="n5_n4" fromLane="1" toLane="1" via=":n5_0_0" dir="l" state="M"/>
    <connection from="a5_s5" to="s5_s3" fromLane="1" toLane="1" via=":s5_0_0" dir="r" state="M"/>
    <connection from="cn_a2" to="a2_a2w" fromLane="1" toLane="1" via=":a2_0_0" tl="a2" linkIndex="0" dir="r" state="o"/>
    <connection from="cn_a2" to="a2_cs" fromLane="1" toLane="1" via=":a2_1_0" tl="a2" linkIndex="1" dir="s" state="o"/>
    <connection from="cn_a2" to="a2_a2e" fromLane="1" toLane="2" via=":a2_2_0" tl="a2" linkIndex="2" dir="l" state="o"/>
    <connection from="cn_n1" to="n1_n0" fromLane="1" toLane="1" via=":n1_0_0" dir="s" state="M"/>
    <connection from="cn_n1" to="n1_a1" fromLane="1" toLane="1" via=":n1_1_0" dir="l" state="m"/>
    <connection from="cn_n4" to="n4_a4" fromLane="1" toLane="1" via=":n4_4_0" dir="r" state="M"/>
    <connection from="cn_n4" to="n4_n5" fromLane="1" toLane="1" via=":n4_5_0" dir="s" state="M"/>
    <connection from="cs_a2" to="a2_a2e" fromLane="1" toLane="1" via=":a2_7_0" tl="a2" linkIndex="7" dir="r" state="o"/>
    <connection from="cs_a2" to="a2_cn" fromLane="1" toLane="1" via=":a2_8_0" tl="a2" linkIndex="8" dir="s" state="o"/>
    <connection from="cs_a2" to="a2_a2w" fromLane="1" toLane="2" via=":a2_9_0" tl="a2" linkIndex="9" dir="l" state="o"/>
    <connection from="cs_s0" to="s0_a0" fromLane="1" toLane="1" via=":s0_1_0" dir="r" state="M"/>
    <connection from="cs_s3" to="s3_s5" fromLane="1" toLane="1" via=":s3_4_0" dir="s" state="M"/>
    <connection from="cs_s3" to="s3_a3" fromLane="1" toLane="1" via=":s3_5_0" dir="l" state="m"/>
    <connection from="n0_a0" to="a0_s0" fromLane="1" toLane="1" via=":a0_0_0" tl="a0" linkIndex="0" dir="s" state="o"/>
    <connection from="n0_a0" to="a0_a1" fromLane="1" toLane="2" via=":a0_1_0" tl="a0" linkIndex="1" dir="l" state="o"/>
    <connection from="n0_n1" to="n1_a1" fromLane="1" toLane="1" via=":n1_4_0" dir="r" state="m"/>
    <connection from="n0_n1" to="n1_cn" fromLane="1" toLane="1" via=":n1_5_0" dir="s" state="M"/>
    <connection from="n1_a1" to="a1_a0" fromLane="1" toLane="1" via=":a1_0_0" tl="a1" linkIndex="0" dir="r" state="o"/>
    <connection from="n1_a1" to="a1_a2w" fromLane="1" toLane="2" via=":a1_1_0" tl="a1" linkIndex="1" dir="l" state="o"/>
    <connection from="n1_cn" to="cn_a2" fromLane="1" toLane="1" via=":cn_4_0" dir="r" state="M"/>
    <connection from="n1_cn" to="cn_n4" fromLane="1" toLane="1" via=":cn_5_0" dir="s" state="M"/>
    <connection from="n1_n0" to="n0_a0" fromLane="1" toLane="1" via=":n0_0_0" dir="l" state="M"/>
    <connection from="n4_a4" to="a4_a3" fromLane="1" toLane="1" via=":a4_0_0" dir="s" state="m"/>
    <connection from="n4_a4" to="a4_a5" fromLane="1" toLane="2" via=":a4_1_0" dir="l" state="m"/>
    <connection from="n4_cn" to="cn_n1" fromLane="1" toLane="1" via=":cn_0_0" dir="s" state="M"/>
    <connection from="n4_cn" to="cn_a2" fromLane="1" toLane="1" via=":cn_1_0" dir="l" state="m"/>
    <connection from="n4_n5" to="n5_a5" fromLane="1" toLane="1" via=":n5_1_0" dir="r" state="M"/>
    <connection from="n5_a5" to="a5_a4" fromLane="1" toLane="1" via=":a5_0_0" dir="r" state="M"/>
    <connection from="n5_a5" to="a5_s5" fromLane="1" toLane="1" via=":a5_1_0" dir="s" state="m"/>
    <connection from="n5_n4" to="n4_cn" fromLane="1" toLane="1" via=":n4_0_0" dir="s" state="M"/>
    <connection from="n5_n4" to="n4_a4" fromLane="1" toLane="1" via=":n4_1_0" dir="l" state="m"/>
    <connection from="s0_a0" to="a0_a1" fromLane="1" toLane="1" via=":a0_4_0" tl="a0" linkIndex="4" dir="r" state="o"/>
    <connection from="s0_a0" to="a0_n0" fromLane="1" toLane="1" via=":a0_5_0" tl="a0" linkIndex="5" dir="s" state="o"/>
    <connection from="s0_cs" to="cs_s3" fromLane="1" toLane="1" via=":cs_4_0" dir="s" state="M"/>
    <connection from="s0_cs" to="cs_a2" fromLane="1" toLane="1" via=":cs_5_0" dir="l" state="m"/>
    <connection from="s3_a3" to="a3_a4" fromLane="1" toLane="1" via=":a3_3_0" dir="r" state="s"/>
    <connection from="s3_a3" to="a3_a2e" fromLane="1" toLane="2" via=":a3_4_0" dir="l" state="s"/>
    <connection from="s3_cs" to="cs_a2" fromLane="1" toLane="1" via=":cs_2_0" dir="r" state="M"/>
    <connection from="s3_cs" to="cs_s0" fromLane="1" toLane="1" via=":cs_3_0" dir="s" state="M"/>
    <connection from="s3_s5" to="s5_a5" fromLane="1" toLane="1" via=":s5_1_0" dir="l" state="M"/>
    <connection from="s5_a5" to="a5_n5" fromLane="1" toLane="1" via=":a5_2_0" dir="s" state="m"/>
    <connection from="s5_a5" to="a5_a4" fromLane="1" toLane="2" via=":a5_3_0" dir="l" state="m"/>
    <connection from="s5_s3" to="s3_a3" fromLane="1" toLane="1" via=":s3_2_0" dir="r" state="m"/>
    <connection from="s5_s3" to="s3_cs" fromLane="1" toLane="1" via=":s3_3_0" dir="s" state="M"/>

    <connection from=":a0_0" to="a0_s0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":a0_1" to="a0_a1" fromLane="0" toLane="2" via=":a0_6_0" dir="l" state="m"/>
    <connection from=":a0_6" to="a0_a1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":a0_2" to="a0_n0" fromLane="0" toLane="1" via=":a0_7_0" dir="r" state="m"/>
    <connection from=":a0_7" to="a0_n0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":a0_3" to="a0_s0" fromLane="0" toLane="1" via=":a0_8_0" dir="l" state="m"/>
    <connection from=":a0_8" to="a0_s0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":a0_4" to="a0_a1" fromLane="0" toLane="1" via=":a0_9_0" dir="r" state="m"/>
    <connection from=":a0_9" to="a0_a1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":a0_5" to="a0_n0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":a1_0" to="a1_a0" fromLane="0" toLane="1" via=":a1_8_0" dir="r" state="m"/>
    <connection from=":a1_8" to="a1_a0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":a1_1" to="a1_a2w" fromLane="0" toLane="2" via=":a1_9_0" dir="l" state="m"/>
    <connection from=":a1_9" to="a1_a2w" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":a1_2" to="a1_n1" fromLane="0" toLane="1" via=":a1_10_0" dir="r" state="m"/>
    <connection from=":a1_10" to="a1_n1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":a1_3" to="a1_a0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":a1_3" to="a1_a0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":a1_5" to="a1_a2w" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":a1_5" to="a1_a2w" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":a1_7" to="a1_n1" fromLane="0" toLane="1" via=":a1_11_0" dir="l" state="m"/>
    <connection from=":a1_11" to="a1_n1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":a2_0" to="a2_a2w" fromLane="0" toLane="1" via=":a2_14_0" dir="r" state="m"/>
    <connection from=":a2_14" to="a2_a2w" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":a2_1" to="a2_cs" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":a2_2" to="a2_a2e" fromLane="0" toLane="2" via=":a2_15_0" dir="l" state="m"/>
    <connection from=":a2_15" to="a2_a2e" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":a2_3" to="a2_cn" fromLane="0" toLane="1" via=":a2_16_0" dir="r" state="m"/>
    <connection from=":a2_16" to="a2_cn" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":a2_4" to="a2_a2w" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":a2_4" to="a2_a2w" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":a2_6" to="a2_cs" fromLane="0" toLane="1" via=":a2_17_0" dir="l" state="m"/>
    <connection from=":a2_17" to="a2_cs" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":a2_7" to="a2_a2e" fromLane="0" toLane="1" via=":a2_18_0" dir="r" state="m"/>
    <connection from=":a2_18" to="a2_a2e" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":a2_8" to="a2_cn" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":a2_9" to="a2_a2w" fromLane="0" toLane="2" via=":a2_19_0" dir="l" state="m"/>
    <connection from=":a2_19" to="a2_a2w" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":a2_10" to="a2_cs" fromLane="0" toLane="1" via=":a2_20_0" dir="r" state="m"/>
    <connection from=":a2_20" to="a2_cs" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":a2_11" to="a2_a2e" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":a2_11" to="a2_a2e" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":a2_13" to="a2_cn" fromLane="0" toLane="1" via=":a2_21_0" dir="l" state="m"/>
    <connection from=":a2_21" to="a2_cn" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":a2e_0" to="a2e_a2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":a2e_0" to="a2e_a2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":a2e_0" to="a2e_a2" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":a2e_3" to="a2e_a3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":a2e_3" to="a2e_a3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":a2w_0" to="a2w_a1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":a2w_0" to="a2w_a1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":a2w_2" to="a2w_a2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":a2w_2" to="a2w_a2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":a2w_2" to="a2w_a2" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":a3_0" to="a3_a2e" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":a3_0" to="a3_a2e" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":a3_2" to="a3_s3" fromLane="0" toLane="1" via=":a3_8_0" dir="l" state="m"/>
    <connection from=":a3_8" to="a3_s3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":a3_3" to="a3_a4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":a3_4" to="a3_a2e" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":a3_5" to="a3_s3" fromLane="0" toLane="1" via=":a3_9_0" dir="r" state="m"/>
    <connection from=":a3_9" to="a3_s3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":a3_6" to="a3_a4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":a3_6" to="a3_a4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":a4_0" to="a4_a3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":a4_1" to="a4_a5" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":a4_2" to="a4_n4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":a4_3" to="a4_a3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":a4_3" to="a4_a3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":a4_5" to="a4_a5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":a4_5" to="a4_a5" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":a4_7" to="a4_n4" fromLane="0" toLane="1" via=":a4_8_0" dir="L" state="m"/>
    <connection from=":a4_8" to="a4_n4" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":a5_0" to="a5_a4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":a5_1" to="a5_s5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":a5_2" to="a5_n5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":a5_3" to="a5_a4" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":a5_4" to="a5_s5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":a5_5" to="a5_n5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cn_0" to="cn_n1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cn_1" to="cn_a2" fromLane="0" toLane="1" via=":cn_6_0" dir="l" state="m"/>
    <connection from=":cn_6" to="cn_a2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cn_2" to="cn_n4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cn_3" to="cn_n1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cn_4" to="cn_a2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cn_5" to="cn_n4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cs_0" to="cs_s0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cs_1" to="cs_s3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cs_2" to="cs_a2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cs_3" to="cs_s0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cs_4" to="cs_s3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cs_5" to="cs_a2" fromLane="0" toLane="1" via=":cs_6_0" dir="l" state="m"/>
    <connection from=":cs_6" to="cs_a2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n0_0" to="n0_a0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n0_1" to="n0_n1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n1_0" to="n1_n0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n1_1" to="n1_a1" fromLane="0" toLane="1" via=":n1_6_0" dir="l" state="m"/>
    <connection from=":n1_6" to="n1_a1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":n1_2" to="n1_cn" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n1_3" to="n1_n0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n1_4" to="n1_a1" fromLane="0" toLane="1" via=":n1_7_0" dir="r" state="m"/>
    <connection from=":n1_7" to="n1_a1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n1_5" to="n1_cn" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n4_0" to="n4_cn" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n4_1" to="n4_a4" fromLane="0" toLane="1" via=":n4_6_0" dir="l" state="m"/>
    <connection from=":n4_6" to="n4_a4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n4_2" to="n4_n5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n4_3" to="n4_cn" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n4_4" to="n4_a4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n4_5" to="n4_n5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n5_0" to="n5_n4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n5_1" to="n5_a5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":s0_0" to="s0_cs" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":s0_1" to="s0_a0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":s3_0" to="s3_cs" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":s3_1" to="s3_s5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":s3_2" to="s3_a3" fromLane="0" toLane="1" via=":s3_6_0" dir="r" state="m"/>
    <connection from=":s3_6" to="s3_a3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":s3_3" to="s3_cs" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":s3_4" to="s3_s5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":s3_5" to="s3_a3" fromLane="0" toLane="1" via=":s3_7_0" dir="l" state="m"/>
    <connection from=":s3_7" to="s3_a3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":s5_0" to="s5_s3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":s5_1" to="s5_a5" fromLane="0" toLane="1" dir="l" state="M"/>

    <connection from=":a0_c0" to=":a0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a0_c1" to=":a0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a0_c2" to=":a0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a0_w0" to=":a0_c2" fromLane="0" toLane="0" tl="a0" linkIndex="8" dir="s" state="M"/>
    <connection from=":a0_w0" to="a0_s0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n0_a0" to=":a0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a0_w1" to=":a0_c0" fromLane="0" toLane="0" tl="a0" linkIndex="6" dir="s" state="M"/>
    <connection from=":a0_w1" to="a0_n0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a1_a0" to=":a0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a0_w2" to=":a0_c1" fromLane="0" toLane="0" tl="a0" linkIndex="7" dir="s" state="M"/>
    <connection from=":a0_w2" to="a0_a1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s0_a0" to=":a0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a1_c0" to=":a1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a1_c1" to=":a1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a1_c2" to=":a1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a1_w0" to=":a1_c2" fromLane="0" toLane="0" tl="a1" linkIndex="10" dir="s" state="M"/>
    <connection from=":a1_w0" to="a1_a0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n1_a1" to=":a1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a1_w1" to=":a1_c0" fromLane="0" toLane="0" tl="a1" linkIndex="8" dir="s" state="M"/>
    <connection from=":a1_w1" to="a1_n1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a2w_a1" to=":a1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a1_w2" to=":a1_c1" fromLane="0" toLane="0" tl="a1" linkIndex="9" dir="s" state="M"/>
    <connection from=":a1_w2" to="a1_a2w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a0_a1" to=":a1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a2_c0" to=":a2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a2_c1" to=":a2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a2_c2" to=":a2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a2_c3" to=":a2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a2_w0" to=":a2_c3" fromLane="0" toLane="0" tl="a2" linkIndex="17" dir="s" state="M"/>
    <connection from=":a2_w0" to="a2_a2w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="cn_a2" to=":a2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a2_w1" to=":a2_c0" fromLane="0" toLane="0" tl="a2" linkIndex="14" dir="s" state="M"/>
    <connection from=":a2_w1" to="a2_cn" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a2e_a2" to=":a2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a2_w2" to=":a2_c1" fromLane="0" toLane="0" tl="a2" linkIndex="15" dir="s" state="M"/>
    <connection from=":a2_w2" to="a2_a2e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="cs_a2" to=":a2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a2_w3" to=":a2_c2" fromLane="0" toLane="0" tl="a2" linkIndex="16" dir="s" state="M"/>
    <connection from=":a2_w3" to="a2_cs" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a2w_a2" to=":a2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a2e_w0" to="a2e_a2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a3_a2e" to=":a2e_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a2e_w1" to="a2e_a3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a2_a2e" to=":a2e_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a2w_w0" to="a2w_a1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a2_a2w" to=":a2w_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a2w_w1" to="a2w_a2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a1_a2w" to=":a2w_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a3_c0" to=":a3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a3_w0" to="a3_a2e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a4_a3" to=":a3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a3_w1" to="a3_a4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s3_a3" to=":a3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a3_w2" to=":a3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":a3_w2" to="a3_s3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a2e_a3" to=":a3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a4_w0" to="a4_a3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n4_a4" to=":a4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a4_w1" to="a4_n4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a5_a4" to=":a4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a4_w2" to="a4_a5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a3_a4" to=":a4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a5_w0" to="a5_a4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n5_a5" to=":a5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a5_w1" to="a5_n5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s5_a5" to=":a5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a5_w2" to="a5_s5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a4_a5" to=":a5_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cn_w0" to="cn_n1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n4_cn" to=":cn_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cn_w1" to="cn_n4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a2_cn" to=":cn_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cn_w2" to="cn_a2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n1_cn" to=":cn_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cs_w0" to="cs_s0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a2_cs" to=":cs_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cs_w1" to="cs_a2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s3_cs" to=":cs_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cs_w2" to="cs_s3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s0_cs" to=":cs_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n0_w0" to="n0_a0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n1_n0" to=":n0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n0_w1" to="n0_n1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a0_n0" to=":n0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_c0" to=":n1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_w0" to="n1_n0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="cn_n1" to=":n1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_w1" to="n1_cn" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a1_n1" to=":n1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_w2" to=":n1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n1_w2" to="n1_a1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n0_n1" to=":n1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_w0" to="n4_cn" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n5_n4" to=":n4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_w1" to="n4_n5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a4_n4" to=":n4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_w2" to="n4_a4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="cn_n4" to=":n4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n5_w0" to="n5_n4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a5_n5" to=":n5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n5_w1" to="n5_a5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n4_n5" to=":n5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s0_w0" to="s0_cs" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a0_s0" to=":s0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s0_w1" to="s0_a0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="cs_s0" to=":s0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s3_c0" to=":s3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s3_w0" to="s3_cs" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a3_s3" to=":s3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s3_w1" to=":s3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":s3_w1" to="s3_a3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s5_s3" to=":s3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s3_w2" to="s3_s5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="cs_s3" to=":s3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s5_w0" to="s5_s3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a5_s5" to=":s5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s5_w1" to="s5_a5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s3_s5" to=":s5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
