<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T04:57:36.810396+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="town06.nod.xml"/>
        <edge-files value="town06.edg.xml"/>
        <type-files value="town06.typ.xml"/>
    </input>

    <output>
        <output-file value="town06.net.xml"/>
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
        <crossings.guess.speed-threshold value="13.5"/>
    </pedestrian>

    <report>
        <verbose value="false"/>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="8" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,1400.00,650.00" origBoundary="0.00,0.00,1400.00,650.00" projParameter="!"/>

    <type id="arterial" priority="4" numLanes="2" speed="13.89" width="3.25"/>
    <type id="collector" priority="3" numLanes="1" speed="13.89" width="3.25"/>
    <type id="side" priority="2" numLanes="1" speed="11.11" width="3.00"/>

    <edge id=":a0_0" function="internal">
        <lane id=":a0_0_0" index="0" disallow="pedestrian" speed="13.89" length="31.00" width="3.25" shape="-1.62,315.50 -1.62,284.50"/>
    </edge>
    <edge id=":a0_1" function="internal">
        <lane id=":a0_1_0" index="0" disallow="pedestrian" speed="10.48" length="6.36" width="3.25" shape="-1.62,315.50 -0.89,309.18"/>
    </edge>
    <edge id=":a0_6" function="internal">
        <lane id=":a0_6_0" index="0" disallow="pedestrian" speed="10.48" length="18.69" width="3.25" shape="-0.89,309.18 -0.76,308.01 1.84,302.66 6.18,299.45 12.25,298.38"/>
    </edge>
    <edge id=":a0_2" function="internal">
        <lane id=":a0_2_0" index="0" disallow="pedestrian" speed="8.74" length="13.09" width="3.25" shape="12.25,304.88 7.60,305.54 4.28,307.53 2.29,310.85 2.20,311.50"/>
    </edge>
    <edge id=":a0_3" function="internal">
        <lane id=":a0_3_0" index="0" disallow="pedestrian" speed="10.48" length="21.03" width="3.25" shape="12.25,301.62 6.18,300.55 1.84,297.34 -0.76,291.99 -1.16,288.50"/>
    </edge>
    <edge id=":a0_7" function="internal">
        <lane id=":a0_7_0" index="0" disallow="pedestrian" speed="8.74" length="4.04" width="3.25" shape="2.20,311.50 1.62,315.50"/>
    </edge>
    <edge id=":a0_8" function="internal">
        <lane id=":a0_8_0" index="0" disallow="pedestrian" speed="10.48" length="4.03" width="3.25" shape="-1.16,288.50 -1.62,284.50"/>
    </edge>
    <edge id=":a0_4" function="internal">
        <lane id=":a0_4_0" index="0" disallow="pedestrian" speed="8.74" length="13.09" width="3.25" shape="1.62,284.50 2.29,289.15 4.28,292.47 7.60,294.46 8.25,294.55"/>
    </edge>
    <edge id=":a0_5" function="internal">
        <lane id=":a0_5_0" index="0" disallow="pedestrian" speed="13.89" length="31.00" width="3.25" shape="1.62,284.50 1.62,315.50"/>
    </edge>
    <edge id=":a0_9" function="internal">
        <lane id=":a0_9_0" index="0" disallow="pedestrian" speed="8.74" length="4.04" width="3.25" shape="8.25,294.55 12.25,295.12"/>
    </edge>
    <edge id=":a0_c0" function="crossing" crossingEdges="a0_n0 n0_a0">
        <lane id=":a0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="3.25,313.50 -3.25,313.50" outlineShape="3.25,315.50 -3.25,315.50 -3.25,311.50 3.87,311.50 3.69,311.94 3.36,313.61"/>
    </edge>
    <edge id=":a0_c1" function="crossing" crossingEdges="a0_a1 a1_a0">
        <lane id=":a0_c1_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="10.25,293.50 10.25,306.50" outlineShape="12.25,293.50 12.25,306.50 10.36,306.61 8.69,306.94 8.25,307.12 8.25,292.88 8.69,293.06 10.36,293.39"/>
    </edge>
    <edge id=":a0_c2" function="crossing" crossingEdges="a0_s0 s0_a0">
        <lane id=":a0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="-3.25,286.50 3.25,286.50" outlineShape="-3.25,284.50 3.25,284.50 3.36,286.39 3.69,288.06 3.87,288.50 -3.25,288.50"/>
    </edge>
    <edge id=":a0_w0" function="walkingarea">
        <lane id=":a0_w0_0" index="0" allow="pedestrian" speed="2.78" length="20.08" width="4.00" shape="-3.25,288.50 -3.25,284.50 -5.25,284.50 -5.25,315.50 -3.25,315.50 -3.25,311.50"/>
    </edge>
    <edge id=":a0_w1" function="walkingarea">
        <lane id=":a0_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="3.25,315.50 5.25,315.50 12.25,308.50 12.25,306.50 10.36,306.61 8.69,306.94 7.25,307.50 6.03,308.28 5.03,309.28 4.25,310.50 3.69,311.94 3.36,313.61"/>
    </edge>
    <edge id=":a0_w2" function="walkingarea">
        <lane id=":a0_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="12.25,293.50 12.25,291.50 5.25,284.50 3.25,284.50 3.36,286.39 3.69,288.06 4.25,289.50 5.03,290.72 6.03,291.72 7.25,292.50 8.69,293.06 10.36,293.39"/>
    </edge>
    <edge id=":a1_0" function="internal">
        <lane id=":a1_0_0" index="0" disallow="pedestrian" speed="8.70" length="12.99" width="3.25" shape="248.50,315.50 247.84,310.85 245.88,307.53 242.59,305.54 242.00,305.45"/>
    </edge>
    <edge id=":a1_1" function="internal">
        <lane id=":a1_1_0" index="0" disallow="pedestrian" speed="10.40" length="20.70" width="3.25" shape="248.50,315.50 249.34,308.01 251.88,302.66 256.09,299.45 258.00,299.10"/>
    </edge>
    <edge id=":a1_8" function="internal">
        <lane id=":a1_8_0" index="0" disallow="pedestrian" speed="8.70" length="4.04" width="3.25" shape="242.00,305.45 238.00,304.88"/>
    </edge>
    <edge id=":a1_9" function="internal">
        <lane id=":a1_9_0" index="0" disallow="pedestrian" speed="10.40" length="4.07" width="3.25" shape="258.00,299.10 262.00,298.38"/>
    </edge>
    <edge id=":a1_2" function="internal">
        <lane id=":a1_2_0" index="0" disallow="pedestrian" speed="8.72" length="13.00" width="3.00" shape="262.00,304.88 257.41,305.54 254.12,307.53 252.16,310.85 252.06,311.50"/>
    </edge>
    <edge id=":a1_3" function="internal">
        <lane id=":a1_3_0" index="0" disallow="pedestrian" speed="13.89" length="24.00" width="3.25" shape="262.00,304.88 238.00,304.88"/>
        <lane id=":a1_3_1" index="1" disallow="pedestrian" speed="13.89" length="24.00" width="3.25" shape="262.00,301.62 238.00,301.62"/>
    </edge>
    <edge id=":a1_10" function="internal">
        <lane id=":a1_10_0" index="0" disallow="pedestrian" speed="8.72" length="4.04" width="3.00" shape="252.06,311.50 251.50,315.50"/>
    </edge>
    <edge id=":a1_5" function="internal">
        <lane id=":a1_5_0" index="0" disallow="pedestrian" speed="13.89" length="24.00" width="3.25" shape="238.00,295.12 262.00,295.12"/>
        <lane id=":a1_5_1" index="1" disallow="pedestrian" speed="13.89" length="24.00" width="3.25" shape="238.00,298.38 262.00,298.38"/>
    </edge>
    <edge id=":a1_7" function="internal">
        <lane id=":a1_7_0" index="0" disallow="pedestrian" speed="10.42" length="4.15" width="3.00" shape="238.00,298.38 242.08,299.11"/>
    </edge>
    <edge id=":a1_11" function="internal">
        <lane id=":a1_11_0" index="0" disallow="pedestrian" speed="10.42" length="20.62" width="3.00" shape="242.08,299.11 243.91,299.45 248.12,302.66 250.66,308.01 251.50,315.50"/>
    </edge>
    <edge id=":a1_c0" function="crossing" crossingEdges="a1_n1 n1_a1">
        <lane id=":a1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="253.00,313.50 247.00,313.50" outlineShape="253.10,315.50 246.90,315.50 246.89,313.61 246.56,311.94 246.38,311.50 253.62,311.50 253.44,311.94 253.11,313.61"/>
    </edge>
    <edge id=":a1_c1" function="crossing" crossingEdges="a1_a2w a2w_a1">
        <lane id=":a1_c1_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="260.00,293.50 260.00,306.50" outlineShape="262.00,293.50 262.00,306.50 260.11,306.61 258.44,306.94 258.00,307.12 258.00,293.50"/>
    </edge>
    <edge id=":a1_c2" function="crossing" crossingEdges="a1_a0 a0_a1">
        <lane id=":a1_c2_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="240.00,306.50 240.00,293.50" outlineShape="238.00,306.50 238.00,293.50 242.00,293.50 242.00,307.12 241.56,306.94 239.89,306.61"/>
    </edge>
    <edge id=":a1_w0" function="walkingarea">
        <lane id=":a1_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="238.00,306.50 238.00,308.50 245.00,315.50 247.00,315.50 246.89,313.61 246.56,311.94 246.00,310.50 245.22,309.28 244.22,308.28 243.00,307.50 241.56,306.94 239.89,306.61"/>
    </edge>
    <edge id=":a1_w1" function="walkingarea">
        <lane id=":a1_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="253.00,315.50 255.00,315.50 262.00,308.50 262.00,306.50 260.11,306.61 258.44,306.94 257.00,307.50 255.78,308.28 254.78,309.28 254.00,310.50 253.44,311.94 253.11,313.61"/>
    </edge>
    <edge id=":a1_w2" function="walkingarea">
        <lane id=":a1_w2_0" index="0" allow="pedestrian" speed="2.78" length="15.42" width="4.00" shape="258.00,293.50 262.00,293.50 262.00,291.50 238.00,291.50 238.00,293.50 242.00,293.50"/>
    </edge>
    <edge id=":a2_0" function="internal">
        <lane id=":a2_0_0" index="0" disallow="pedestrian" speed="9.37" length="15.76" width="3.25" shape="598.38,318.75 597.71,312.68 595.72,308.34 592.40,305.74 591.75,305.62"/>
    </edge>
    <edge id=":a2_1" function="internal">
        <lane id=":a2_1_0" index="0" disallow="pedestrian" speed="13.89" length="37.50" width="3.25" shape="598.38,318.75 598.38,281.25"/>
    </edge>
    <edge id=":a2_2" function="internal">
        <lane id=":a2_2_0" index="0" disallow="pedestrian" speed="11.02" length="7.53" width="3.25" shape="598.38,318.75 599.10,311.25"/>
    </edge>
    <edge id=":a2_14" function="internal">
        <lane id=":a2_14_0" index="0" disallow="pedestrian" speed="9.37" length="4.07" width="3.25" shape="591.75,305.62 587.75,304.88"/>
    </edge>
    <edge id=":a2_15" function="internal">
        <lane id=":a2_15_0" index="0" disallow="pedestrian" speed="11.02" length="20.28" width="3.25" shape="599.10,311.25 599.24,309.84 601.84,303.47 606.18,299.65 612.25,298.38"/>
    </edge>
    <edge id=":a2_3" function="internal">
        <lane id=":a2_3_0" index="0" disallow="pedestrian" speed="8.74" length="13.09" width="3.25" shape="612.25,308.12 607.60,308.79 604.28,310.78 602.29,314.10 602.20,314.75"/>
    </edge>
    <edge id=":a2_4" function="internal">
        <lane id=":a2_4_0" index="0" disallow="pedestrian" speed="13.89" length="24.78" width="3.25" shape="612.25,308.12 604.95,307.62 600.00,306.50 595.05,305.38 587.75,304.88"/>
        <lane id=":a2_4_1" index="1" disallow="pedestrian" speed="13.89" length="24.78" width="3.25" shape="612.25,304.88 604.95,304.37 600.00,303.25 595.05,302.13 587.75,301.62"/>
    </edge>
    <edge id=":a2_6" function="internal">
        <lane id=":a2_6_0" index="0" disallow="pedestrian" speed="11.02" length="5.30" width="3.25" shape="612.25,301.62 607.06,300.54"/>
    </edge>
    <edge id=":a2_16" function="internal">
        <lane id=":a2_16_0" index="0" disallow="pedestrian" speed="8.74" length="4.04" width="3.25" shape="602.20,314.75 601.62,318.75"/>
    </edge>
    <edge id=":a2_17" function="internal">
        <lane id=":a2_17_0" index="0" disallow="pedestrian" speed="11.02" length="22.52" width="3.25" shape="607.06,300.54 606.18,300.35 601.84,296.53 599.24,290.16 598.38,281.25"/>
    </edge>
    <edge id=":a2_7" function="internal">
        <lane id=":a2_7_0" index="0" disallow="pedestrian" speed="9.37" length="15.76" width="3.25" shape="601.62,281.25 602.29,287.32 604.28,291.66 607.60,294.26 608.25,294.38"/>
    </edge>
    <edge id=":a2_8" function="internal">
        <lane id=":a2_8_0" index="0" disallow="pedestrian" speed="13.89" length="37.50" width="3.25" shape="601.62,281.25 601.62,318.75"/>
    </edge>
    <edge id=":a2_9" function="internal">
        <lane id=":a2_9_0" index="0" disallow="pedestrian" speed="11.02" length="7.53" width="3.25" shape="601.62,281.25 600.90,288.75"/>
    </edge>
    <edge id=":a2_18" function="internal">
        <lane id=":a2_18_0" index="0" disallow="pedestrian" speed="9.37" length="4.07" width="3.25" shape="608.25,294.38 612.25,295.12"/>
    </edge>
    <edge id=":a2_19" function="internal">
        <lane id=":a2_19_0" index="0" disallow="pedestrian" speed="11.02" length="20.28" width="3.25" shape="600.90,288.75 600.76,290.16 598.16,296.53 593.82,300.35 587.75,301.62"/>
    </edge>
    <edge id=":a2_10" function="internal">
        <lane id=":a2_10_0" index="0" disallow="pedestrian" speed="8.74" length="13.09" width="3.25" shape="587.75,291.88 592.40,291.21 595.72,289.22 597.71,285.90 597.80,285.25"/>
    </edge>
    <edge id=":a2_11" function="internal">
        <lane id=":a2_11_0" index="0" disallow="pedestrian" speed="13.89" length="24.78" width="3.25" shape="587.75,291.88 595.05,292.38 600.00,293.50 604.95,294.62 612.25,295.12"/>
        <lane id=":a2_11_1" index="1" disallow="pedestrian" speed="13.89" length="24.78" width="3.25" shape="587.75,295.12 595.05,295.63 600.00,296.75 604.95,297.87 612.25,298.38"/>
    </edge>
    <edge id=":a2_13" function="internal">
        <lane id=":a2_13_0" index="0" disallow="pedestrian" speed="11.02" length="5.30" width="3.25" shape="587.75,298.38 592.94,299.46"/>
    </edge>
    <edge id=":a2_20" function="internal">
        <lane id=":a2_20_0" index="0" disallow="pedestrian" speed="8.74" length="4.04" width="3.25" shape="597.80,285.25 598.38,281.25"/>
    </edge>
    <edge id=":a2_21" function="internal">
        <lane id=":a2_21_0" index="0" disallow="pedestrian" speed="11.02" length="22.52" width="3.25" shape="592.94,299.46 593.82,299.65 598.16,303.47 600.76,309.84 601.62,318.75"/>
    </edge>
    <edge id=":a2_c0" function="crossing" crossingEdges="a2_cn cn_a2">
        <lane id=":a2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="603.25,316.75 596.75,316.75" outlineShape="603.25,318.75 596.75,318.75 596.64,316.18 596.43,314.75 603.87,314.75 603.69,315.19 603.36,316.86"/>
    </edge>
    <edge id=":a2_c1" function="crossing" crossingEdges="a2_a2e a2e_a2">
        <lane id=":a2_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.25" width="4.00" shape="610.25,293.50 610.25,309.75" outlineShape="612.25,293.50 612.25,309.75 610.36,309.86 608.69,310.19 608.25,310.37 608.25,292.66 608.69,292.90 610.36,293.35"/>
    </edge>
    <edge id=":a2_c2" function="crossing" crossingEdges="a2_cs cs_a2">
        <lane id=":a2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="596.75,283.25 603.25,283.25" outlineShape="596.75,281.25 603.25,281.25 603.36,283.82 603.57,285.25 596.13,285.25 596.31,284.81 596.64,283.14"/>
    </edge>
    <edge id=":a2_c3" function="crossing" crossingEdges="a2_a2w a2w_a2">
        <lane id=":a2_c3_0" index="0" allow="pedestrian" speed="2.78" length="16.25" width="4.00" shape="589.75,306.50 589.75,290.25" outlineShape="587.75,306.50 587.75,290.25 589.64,290.14 591.31,289.81 591.75,289.63 591.75,307.34 591.31,307.10 589.64,306.65"/>
    </edge>
    <edge id=":a2_w0" function="walkingarea">
        <lane id=":a2_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.54" width="4.00" shape="587.75,306.50 587.75,308.50 594.75,318.75 596.75,318.75 596.64,316.18 596.31,313.91 595.75,311.94 594.97,310.28 593.97,308.92 592.75,307.86 591.31,307.10 589.64,306.65"/>
    </edge>
    <edge id=":a2_w1" function="walkingarea">
        <lane id=":a2_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="603.25,318.75 605.25,318.75 612.25,311.75 612.25,309.75 610.36,309.86 608.69,310.19 607.25,310.75 606.03,311.53 605.03,312.53 604.25,313.75 603.69,315.19 603.36,316.86"/>
    </edge>
    <edge id=":a2_w2" function="walkingarea">
        <lane id=":a2_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.54" width="4.00" shape="612.25,293.50 612.25,291.50 605.25,281.25 603.25,281.25 603.36,283.82 603.69,286.09 604.25,288.06 605.03,289.72 606.03,291.08 607.25,292.14 608.69,292.90 610.36,293.35"/>
    </edge>
    <edge id=":a2_w3" function="walkingarea">
        <lane id=":a2_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="596.75,281.25 594.75,281.25 587.75,288.25 587.75,290.25 589.64,290.14 591.31,289.81 592.75,289.25 593.97,288.47 594.97,287.47 595.75,286.25 596.31,284.81 596.64,283.14"/>
    </edge>
    <edge id=":a2e_0" function="internal">
        <lane id=":a2e_0_0" index="0" disallow="pedestrian" speed="13.89" length="18.26" width="3.25" shape="699.00,304.88 693.62,305.38 690.00,306.50 686.38,307.62 681.00,308.12"/>
        <lane id=":a2e_0_1" index="1" disallow="pedestrian" speed="13.89" length="18.26" width="3.25" shape="699.00,301.62 693.62,302.13 690.00,303.25 686.38,304.37 681.00,304.88"/>
        <lane id=":a2e_0_2" index="2" disallow="pedestrian" speed="13.89" length="18.26" width="3.25" shape="699.00,301.62 681.00,301.62"/>
    </edge>
    <edge id=":a2e_3" function="internal">
        <lane id=":a2e_3_0" index="0" disallow="pedestrian" speed="13.89" length="18.00" width="3.25" shape="681.00,295.12 699.00,295.12"/>
        <lane id=":a2e_3_1" index="1" disallow="pedestrian" speed="13.89" length="18.00" width="3.25" shape="681.00,298.38 699.00,298.38"/>
    </edge>
    <edge id=":a2e_w0" function="walkingarea">
        <lane id=":a2e_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.29" width="2.00" shape="681.00,309.75 681.00,311.75 699.00,308.50 699.00,306.50 696.28,306.61 694.09,306.91 692.30,307.34 690.74,307.86 689.26,308.39 687.70,308.91 685.91,309.34 683.72,309.64"/>
    </edge>
    <edge id=":a2e_w1" function="walkingarea">
        <lane id=":a2e_w1_0" index="0" allow="pedestrian" speed="2.78" length="18.00" width="2.00" shape="699.00,293.50 699.00,291.50 681.00,291.50 681.00,293.50"/>
    </edge>
    <edge id=":a2w_0" function="internal">
        <lane id=":a2w_0_0" index="0" disallow="pedestrian" speed="13.89" length="18.00" width="3.25" shape="519.00,304.88 501.00,304.88"/>
        <lane id=":a2w_0_1" index="1" disallow="pedestrian" speed="13.89" length="18.00" width="3.25" shape="519.00,301.62 501.00,301.62"/>
    </edge>
    <edge id=":a2w_2" function="internal">
        <lane id=":a2w_2_0" index="0" disallow="pedestrian" speed="13.89" length="18.26" width="3.25" shape="501.00,295.12 506.38,294.62 510.00,293.50 513.62,292.38 519.00,291.88"/>
        <lane id=":a2w_2_1" index="1" disallow="pedestrian" speed="13.89" length="18.26" width="3.25" shape="501.00,298.38 506.38,297.87 510.00,296.75 513.62,295.63 519.00,295.12"/>
        <lane id=":a2w_2_2" index="2" disallow="pedestrian" speed="13.89" length="18.26" width="3.25" shape="501.00,298.38 519.00,298.38"/>
    </edge>
    <edge id=":a2w_w0" function="walkingarea">
        <lane id=":a2w_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.00" width="2.00" shape="501.00,306.50 501.00,308.50 519.00,308.50 519.00,306.50"/>
    </edge>
    <edge id=":a2w_w1" function="walkingarea">
        <lane id=":a2w_w1_0" index="0" allow="pedestrian" speed="2.78" length="18.29" width="2.00" shape="519.00,290.25 519.00,288.25 501.00,291.50 501.00,293.50 503.72,293.39 505.91,293.09 507.70,292.66 509.26,292.14 510.74,291.61 512.30,291.09 514.09,290.66 516.28,290.36"/>
    </edge>
    <edge id=":a3_0" function="internal">
        <lane id=":a3_0_0" index="0" disallow="pedestrian" speed="13.89" length="24.00" width="3.25" shape="912.00,304.88 888.00,304.88"/>
        <lane id=":a3_0_1" index="1" disallow="pedestrian" speed="13.89" length="24.00" width="3.25" shape="912.00,301.62 888.00,301.62"/>
    </edge>
    <edge id=":a3_2" function="internal">
        <lane id=":a3_2_0" index="0" disallow="pedestrian" speed="10.42" length="4.15" width="3.00" shape="912.00,301.62 907.92,300.89"/>
    </edge>
    <edge id=":a3_8" function="internal">
        <lane id=":a3_8_0" index="0" disallow="pedestrian" speed="10.42" length="20.62" width="3.00" shape="907.92,300.89 906.09,300.55 901.88,297.34 899.34,291.99 898.50,284.50"/>
    </edge>
    <edge id=":a3_3" function="internal">
        <lane id=":a3_3_0" index="0" disallow="pedestrian" speed="8.70" length="17.03" width="3.25" shape="901.50,284.50 902.16,289.15 904.12,292.47 907.41,294.46 912.00,295.12"/>
    </edge>
    <edge id=":a3_4" function="internal">
        <lane id=":a3_4_0" index="0" disallow="pedestrian" speed="10.40" length="24.76" width="3.25" shape="901.50,284.50 900.66,291.99 898.12,297.34 893.91,300.55 888.00,301.62"/>
    </edge>
    <edge id=":a3_5" function="internal">
        <lane id=":a3_5_0" index="0" disallow="pedestrian" speed="8.72" length="13.00" width="3.00" shape="888.00,295.12 892.59,294.46 895.88,292.47 897.84,289.15 897.94,288.50"/>
    </edge>
    <edge id=":a3_6" function="internal">
        <lane id=":a3_6_0" index="0" disallow="pedestrian" speed="13.89" length="24.00" width="3.25" shape="888.00,295.12 912.00,295.12"/>
        <lane id=":a3_6_1" index="1" disallow="pedestrian" speed="13.89" length="24.00" width="3.25" shape="888.00,298.38 912.00,298.38"/>
    </edge>
    <edge id=":a3_9" function="internal">
        <lane id=":a3_9_0" index="0" disallow="pedestrian" speed="8.72" length="4.04" width="3.00" shape="897.94,288.50 898.50,284.50"/>
    </edge>
    <edge id=":a3_c0" function="crossing" crossingEdges="a3_s3 s3_a3">
        <lane id=":a3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="897.00,286.50 903.00,286.50" outlineShape="897.00,284.50 903.00,284.50 903.11,286.39 903.44,288.06 903.62,288.50 896.38,288.50 896.56,288.06 896.89,286.39"/>
    </edge>
    <edge id=":a3_w0" function="walkingarea">
        <lane id=":a3_w0_0" index="0" allow="pedestrian" speed="2.78" length="24.00" width="2.00" shape="888.00,306.50 888.00,308.50 912.00,308.50 912.00,306.50"/>
    </edge>
    <edge id=":a3_w1" function="walkingarea">
        <lane id=":a3_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.12" width="4.00" shape="912.00,293.50 912.00,291.50 905.00,284.50 903.00,284.50 903.11,286.39 903.44,288.06 904.00,289.50 904.78,290.72 905.78,291.72 907.00,292.50 908.44,293.06 910.11,293.39"/>
    </edge>
    <edge id=":a3_w2" function="walkingarea">
        <lane id=":a3_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.12" width="4.00" shape="897.00,284.50 895.00,284.50 888.00,291.50 888.00,293.50 889.89,293.39 891.56,293.06 893.00,292.50 894.22,291.72 895.22,290.72 896.00,289.50 896.56,288.06 896.89,286.39"/>
    </edge>
    <edge id=":a4_0" function="internal">
        <lane id=":a4_0_0" index="0" disallow="pedestrian" speed="13.89" length="43.98" width="3.25" shape="1192.93,317.35 1184.52,313.96 1174.07,309.83 1162.56,306.34 1151.00,304.88"/>
    </edge>
    <edge id=":a4_1" function="internal">
        <lane id=":a4_1_0" index="0" disallow="pedestrian" speed="7.88" length="26.51" width="3.25" shape="1192.93,317.35 1187.64,312.85 1186.56,306.50 1189.36,300.83 1195.70,298.38"/>
    </edge>
    <edge id=":a4_2" function="internal">
        <lane id=":a4_2_0" index="0" disallow="pedestrian" speed="8.24" length="29.21" width="3.25" shape="1195.70,304.88 1185.26,305.46 1181.51,307.23 1184.43,310.18 1194.04,314.30"/>
    </edge>
    <edge id=":a4_3" function="internal">
        <lane id=":a4_3_0" index="0" disallow="pedestrian" speed="13.89" length="44.70" width="3.25" shape="1195.70,304.88 1151.00,304.88"/>
        <lane id=":a4_3_1" index="1" disallow="pedestrian" speed="13.89" length="44.70" width="3.25" shape="1195.70,301.62 1151.00,301.62"/>
    </edge>
    <edge id=":a4_5" function="internal">
        <lane id=":a4_5_0" index="0" disallow="pedestrian" speed="13.89" length="44.70" width="3.25" shape="1151.00,295.12 1195.70,295.12"/>
        <lane id=":a4_5_1" index="1" disallow="pedestrian" speed="13.89" length="44.70" width="3.25" shape="1151.00,298.38 1195.70,298.38"/>
    </edge>
    <edge id=":a4_7" function="internal">
        <lane id=":a4_7_0" index="0" disallow="pedestrian" speed="13.89" length="4.37" width="3.25" shape="1151.00,298.38 1155.32,299.11"/>
    </edge>
    <edge id=":a4_8" function="internal">
        <lane id=":a4_8_0" index="0" disallow="pedestrian" speed="13.89" length="41.81" width="3.25" shape="1155.32,299.11 1162.73,300.38 1174.62,305.06 1185.46,310.37 1194.04,314.30"/>
    </edge>
    <edge id=":a4_w0" function="walkingarea">
        <lane id=":a4_w0_0" index="0" allow="pedestrian" speed="2.78" length="42.84" width="2.00" shape="1151.00,306.50 1151.00,308.50 1191.69,320.76 1192.37,318.88 1186.32,316.51 1181.46,314.34 1177.43,312.39 1173.88,310.68 1170.46,309.23 1166.82,308.07 1162.59,307.21 1157.44,306.68"/>
    </edge>
    <edge id=":a4_w1" function="walkingarea">
        <lane id=":a4_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.40" width="2.00" shape="1194.60,312.77 1195.28,310.89 1195.70,308.50 1195.70,306.50 1195.04,306.69 1194.48,307.21 1194.03,307.97 1193.71,308.88 1193.54,309.86 1193.52,310.82 1193.69,311.69 1194.04,312.37"/>
    </edge>
    <edge id=":a4_w2" function="walkingarea">
        <lane id=":a4_w2_0" index="0" allow="pedestrian" speed="2.78" length="44.70" width="2.00" shape="1195.70,293.50 1195.70,291.50 1151.00,291.50 1151.00,293.50"/>
    </edge>
    <edge id=":a5_0" function="internal">
        <lane id=":a5_0_0" index="0" disallow="pedestrian" speed="8.74" length="17.14" width="3.25" shape="1398.38,315.50 1397.71,310.85 1395.72,307.53 1392.40,305.54 1387.75,304.88"/>
    </edge>
    <edge id=":a5_1" function="internal">
        <lane id=":a5_1_0" index="0" disallow="pedestrian" speed="13.89" length="31.00" width="3.25" shape="1398.38,315.50 1398.38,284.50"/>
    </edge>
    <edge id=":a5_2" function="internal">
        <lane id=":a5_2_0" index="0" disallow="pedestrian" speed="13.89" length="31.00" width="3.25" shape="1401.62,284.50 1401.62,315.50"/>
    </edge>
    <edge id=":a5_3" function="internal">
        <lane id=":a5_3_0" index="0" disallow="pedestrian" speed="10.48" length="25.05" width="3.25" shape="1401.62,284.50 1400.76,291.99 1398.16,297.34 1393.82,300.55 1387.75,301.62"/>
    </edge>
    <edge id=":a5_4" function="internal">
        <lane id=":a5_4_0" index="0" disallow="pedestrian" speed="8.74" length="17.14" width="3.25" shape="1387.75,295.12 1392.40,294.46 1395.72,292.47 1397.71,289.15 1398.38,284.50"/>
    </edge>
    <edge id=":a5_5" function="internal">
        <lane id=":a5_5_0" index="0" disallow="pedestrian" speed="10.48" length="25.05" width="3.25" shape="1387.75,298.38 1393.82,299.45 1398.16,302.66 1400.76,308.01 1401.62,315.50"/>
    </edge>
    <edge id=":a5_w0" function="walkingarea">
        <lane id=":a5_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.31" width="2.00" shape="1387.75,306.50 1387.75,308.50 1394.75,315.50 1396.75,315.50 1396.64,313.61 1396.31,311.94 1395.75,310.50 1394.97,309.28 1393.97,308.28 1392.75,307.50 1391.31,306.94 1389.64,306.61"/>
    </edge>
    <edge id=":a5_w1" function="walkingarea">
        <lane id=":a5_w1_0" index="0" allow="pedestrian" speed="2.78" length="31.00" width="2.00" shape="1403.25,315.50 1405.25,315.50 1405.25,284.50 1403.25,284.50"/>
    </edge>
    <edge id=":a5_w2" function="walkingarea">
        <lane id=":a5_w2_0" index="0" allow="pedestrian" speed="2.78" length="11.31" width="2.00" shape="1396.75,284.50 1394.75,284.50 1387.75,291.50 1387.75,293.50 1389.64,293.39 1391.31,293.06 1392.75,292.50 1393.97,291.72 1394.97,290.72 1395.75,289.50 1396.31,288.06 1396.64,286.39"/>
    </edge>
    <edge id=":cn_0" function="internal">
        <lane id=":cn_0_0" index="0" disallow="pedestrian" speed="13.89" length="24.50" width="3.25" shape="612.25,651.62 587.75,651.62"/>
    </edge>
    <edge id=":cn_1" function="internal">
        <lane id=":cn_1_0" index="0" disallow="pedestrian" speed="9.92" length="5.19" width="3.25" shape="612.25,651.62 607.11,650.89"/>
    </edge>
    <edge id=":cn_6" function="internal">
        <lane id=":cn_6_0" index="0" disallow="pedestrian" speed="9.92" length="17.19" width="3.25" shape="607.11,650.89 606.18,650.76 601.84,648.16 599.24,643.82 598.38,637.75"/>
    </edge>
    <edge id=":cn_2" function="internal">
        <lane id=":cn_2_0" index="0" disallow="pedestrian" speed="8.74" length="17.14" width="3.25" shape="601.62,637.75 602.29,642.40 604.28,645.72 607.60,647.71 612.25,648.38"/>
    </edge>
    <edge id=":cn_3" function="internal">
        <lane id=":cn_3_0" index="0" disallow="pedestrian" speed="9.92" length="22.38" width="3.25" shape="601.62,637.75 600.76,643.82 598.16,648.16 593.82,650.76 587.75,651.62"/>
    </edge>
    <edge id=":cn_4" function="internal">
        <lane id=":cn_4_0" index="0" disallow="pedestrian" speed="8.74" length="17.14" width="3.25" shape="587.75,648.38 592.40,647.71 595.72,645.72 597.71,642.40 598.38,637.75"/>
    </edge>
    <edge id=":cn_5" function="internal">
        <lane id=":cn_5_0" index="0" disallow="pedestrian" speed="13.89" length="24.50" width="3.25" shape="587.75,648.38 612.25,648.38"/>
    </edge>
    <edge id=":cn_w0" function="walkingarea">
        <lane id=":cn_w0_0" index="0" allow="pedestrian" speed="2.78" length="24.50" width="2.00" shape="587.75,653.25 587.75,655.25 612.25,655.25 612.25,653.25"/>
    </edge>
    <edge id=":cn_w1" function="walkingarea">
        <lane id=":cn_w1_0" index="0" allow="pedestrian" speed="2.78" length="11.31" width="2.00" shape="612.25,646.75 612.25,644.75 605.25,637.75 603.25,637.75 603.36,639.64 603.69,641.31 604.25,642.75 605.03,643.97 606.03,644.97 607.25,645.75 608.69,646.31 610.36,646.64"/>
    </edge>
    <edge id=":cn_w2" function="walkingarea">
        <lane id=":cn_w2_0" index="0" allow="pedestrian" speed="2.78" length="11.31" width="2.00" shape="596.75,637.75 594.75,637.75 587.75,644.75 587.75,646.75 589.64,646.64 591.31,646.31 592.75,645.75 593.97,644.97 594.97,643.97 595.75,642.75 596.31,641.31 596.64,639.64"/>
    </edge>
    <edge id=":cs_0" function="internal">
        <lane id=":cs_0_0" index="0" disallow="pedestrian" speed="8.74" length="17.14" width="3.25" shape="598.38,12.25 597.71,7.60 595.72,4.28 592.40,2.29 587.75,1.62"/>
    </edge>
    <edge id=":cs_1" function="internal">
        <lane id=":cs_1_0" index="0" disallow="pedestrian" speed="9.92" length="22.38" width="3.25" shape="598.38,12.25 599.24,6.18 601.84,1.84 606.18,-0.76 612.25,-1.62"/>
    </edge>
    <edge id=":cs_2" function="internal">
        <lane id=":cs_2_0" index="0" disallow="pedestrian" speed="8.74" length="17.14" width="3.25" shape="612.25,1.62 607.60,2.29 604.28,4.28 602.29,7.60 601.62,12.25"/>
    </edge>
    <edge id=":cs_3" function="internal">
        <lane id=":cs_3_0" index="0" disallow="pedestrian" speed="13.89" length="24.50" width="3.25" shape="612.25,1.62 587.75,1.62"/>
    </edge>
    <edge id=":cs_4" function="internal">
        <lane id=":cs_4_0" index="0" disallow="pedestrian" speed="13.89" length="24.50" width="3.25" shape="587.75,-1.62 612.25,-1.62"/>
    </edge>
    <edge id=":cs_5" function="internal">
        <lane id=":cs_5_0" index="0" disallow="pedestrian" speed="9.92" length="5.19" width="3.25" shape="587.75,-1.62 592.89,-0.89"/>
    </edge>
    <edge id=":cs_6" function="internal">
        <lane id=":cs_6_0" index="0" disallow="pedestrian" speed="9.92" length="17.19" width="3.25" shape="592.89,-0.89 593.82,-0.76 598.16,1.84 600.76,6.18 601.62,12.25"/>
    </edge>
    <edge id=":cs_w0" function="walkingarea">
        <lane id=":cs_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.31" width="2.00" shape="587.75,3.25 587.75,5.25 594.75,12.25 596.75,12.25 596.64,10.36 596.31,8.69 595.75,7.25 594.97,6.03 593.97,5.03 592.75,4.25 591.31,3.69 589.64,3.36"/>
    </edge>
    <edge id=":cs_w1" function="walkingarea">
        <lane id=":cs_w1_0" index="0" allow="pedestrian" speed="2.78" length="11.31" width="2.00" shape="603.25,12.25 605.25,12.25 612.25,5.25 612.25,3.25 610.36,3.36 608.69,3.69 607.25,4.25 606.03,5.03 605.03,6.03 604.25,7.25 603.69,8.69 603.36,10.36"/>
    </edge>
    <edge id=":cs_w2" function="walkingarea">
        <lane id=":cs_w2_0" index="0" allow="pedestrian" speed="2.78" length="24.50" width="2.00" shape="612.25,-3.25 612.25,-5.25 587.75,-5.25 587.75,-3.25"/>
    </edge>
    <edge id=":n0_0" function="internal">
        <lane id=":n0_0_0" index="0" disallow="pedestrian" speed="7.15" length="11.09" width="3.25" shape="5.25,651.62 2.24,651.20 0.09,649.91 -1.20,647.76 -1.62,644.75"/>
    </edge>
    <edge id=":n0_1" function="internal">
        <lane id=":n0_1_0" index="0" disallow="pedestrian" speed="5.39" length="5.85" width="3.25" shape="1.62,644.75 1.85,646.34 2.53,647.47 3.66,648.15 5.25,648.38"/>
    </edge>
    <edge id=":n0_w0" function="walkingarea">
        <lane id=":n0_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.44" width="2.00" shape="-3.25,644.75 -5.25,644.75 -5.12,646.95 -4.73,648.90 -4.08,650.58 -3.18,652.01 -2.01,653.18 -0.58,654.08 1.10,654.73 3.05,655.12 5.25,655.25 5.25,653.25 3.47,653.15 1.89,652.83 0.53,652.31 -0.63,651.57 -1.57,650.63 -2.31,649.47 -2.83,648.11 -3.15,646.53"/>
    </edge>
    <edge id=":n0_w1" function="walkingarea">
        <lane id=":n0_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.41" width="2.00" shape="5.25,646.75 5.25,644.75 3.25,644.75 3.27,645.17 3.35,645.54 3.47,645.86 3.65,646.13 3.87,646.35 4.14,646.53 4.46,646.65 4.83,646.73"/>
    </edge>
    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" disallow="pedestrian" speed="13.89" length="24.00" width="3.25" shape="262.00,651.62 238.00,651.62"/>
    </edge>
    <edge id=":n1_1" function="internal">
        <lane id=":n1_1_0" index="0" disallow="pedestrian" speed="9.86" length="5.06" width="3.00" shape="262.00,651.62 257.00,650.89"/>
    </edge>
    <edge id=":n1_6" function="internal">
        <lane id=":n1_6_0" index="0" disallow="pedestrian" speed="9.86" length="17.02" width="3.00" shape="257.00,650.89 256.09,650.76 251.88,648.16 249.34,643.82 248.50,637.75"/>
    </edge>
    <edge id=":n1_2" function="internal">
        <lane id=":n1_2_0" index="0" disallow="pedestrian" speed="8.70" length="17.03" width="3.25" shape="251.50,637.75 252.16,642.40 254.12,645.72 257.41,647.71 262.00,648.38"/>
    </edge>
    <edge id=":n1_3" function="internal">
        <lane id=":n1_3_0" index="0" disallow="pedestrian" speed="9.84" length="22.08" width="3.25" shape="251.50,637.75 250.66,643.82 248.12,648.16 243.91,650.76 238.00,651.62"/>
    </edge>
    <edge id=":n1_4" function="internal">
        <lane id=":n1_4_0" index="0" disallow="pedestrian" speed="8.72" length="13.00" width="3.00" shape="238.00,648.38 242.59,647.71 245.88,645.72 247.84,642.40 247.94,641.75"/>
    </edge>
    <edge id=":n1_5" function="internal">
        <lane id=":n1_5_0" index="0" disallow="pedestrian" speed="13.89" length="24.00" width="3.25" shape="238.00,648.38 262.00,648.38"/>
    </edge>
    <edge id=":n1_7" function="internal">
        <lane id=":n1_7_0" index="0" disallow="pedestrian" speed="8.72" length="4.04" width="3.00" shape="247.94,641.75 248.50,637.75"/>
    </edge>
    <edge id=":n1_c0" function="crossing" crossingEdges="n1_a1 a1_n1">
        <lane id=":n1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="247.00,639.75 253.00,639.75" outlineShape="246.90,637.75 253.10,637.75 253.11,639.64 253.44,641.31 253.62,641.75 246.38,641.75 246.56,641.31 246.89,639.64"/>
    </edge>
    <edge id=":n1_w0" function="walkingarea">
        <lane id=":n1_w0_0" index="0" allow="pedestrian" speed="2.78" length="24.00" width="2.00" shape="238.00,653.25 238.00,655.25 262.00,655.25 262.00,653.25"/>
    </edge>
    <edge id=":n1_w1" function="walkingarea">
        <lane id=":n1_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.12" width="4.00" shape="262.00,646.75 262.00,644.75 255.00,637.75 253.00,637.75 253.11,639.64 253.44,641.31 254.00,642.75 254.78,643.97 255.78,644.97 257.00,645.75 258.44,646.31 260.11,646.64"/>
    </edge>
    <edge id=":n1_w2" function="walkingarea">
        <lane id=":n1_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.12" width="4.00" shape="247.00,637.75 245.00,637.75 238.00,644.75 238.00,646.75 239.89,646.64 241.56,646.31 243.00,645.75 244.22,644.97 245.22,643.97 246.00,642.75 246.56,641.31 246.89,639.64"/>
    </edge>
    <edge id=":n4_0" function="internal">
        <lane id=":n4_0_0" index="0" disallow="pedestrian" speed="13.89" length="24.50" width="3.25" shape="1292.25,651.62 1267.75,651.62"/>
    </edge>
    <edge id=":n4_1" function="internal">
        <lane id=":n4_1_0" index="0" disallow="pedestrian" speed="9.92" length="5.19" width="3.25" shape="1292.25,651.62 1287.11,650.89"/>
    </edge>
    <edge id=":n4_6" function="internal">
        <lane id=":n4_6_0" index="0" disallow="pedestrian" speed="9.92" length="17.19" width="3.25" shape="1287.11,650.89 1286.18,650.76 1281.84,648.16 1279.24,643.82 1278.38,637.75"/>
    </edge>
    <edge id=":n4_2" function="internal">
        <lane id=":n4_2_0" index="0" disallow="pedestrian" speed="8.74" length="17.14" width="3.25" shape="1281.62,637.75 1282.29,642.40 1284.28,645.72 1287.60,647.71 1292.25,648.38"/>
    </edge>
    <edge id=":n4_3" function="internal">
        <lane id=":n4_3_0" index="0" disallow="pedestrian" speed="9.92" length="22.38" width="3.25" shape="1281.62,637.75 1280.76,643.82 1278.16,648.16 1273.82,650.76 1267.75,651.62"/>
    </edge>
    <edge id=":n4_4" function="internal">
        <lane id=":n4_4_0" index="0" disallow="pedestrian" speed="8.74" length="17.14" width="3.25" shape="1267.75,648.38 1272.40,647.71 1275.72,645.72 1277.71,642.40 1278.38,637.75"/>
    </edge>
    <edge id=":n4_5" function="internal">
        <lane id=":n4_5_0" index="0" disallow="pedestrian" speed="13.89" length="24.50" width="3.25" shape="1267.75,648.38 1292.25,648.38"/>
    </edge>
    <edge id=":n4_w0" function="walkingarea">
        <lane id=":n4_w0_0" index="0" allow="pedestrian" speed="2.78" length="24.50" width="2.00" shape="1267.75,653.25 1267.75,655.25 1292.25,655.25 1292.25,653.25"/>
    </edge>
    <edge id=":n4_w1" function="walkingarea">
        <lane id=":n4_w1_0" index="0" allow="pedestrian" speed="2.78" length="11.31" width="2.00" shape="1292.25,646.75 1292.25,644.75 1285.25,637.75 1283.25,637.75 1283.36,639.64 1283.69,641.31 1284.25,642.75 1285.03,643.97 1286.03,644.97 1287.25,645.75 1288.69,646.31 1290.36,646.64"/>
    </edge>
    <edge id=":n4_w2" function="walkingarea">
        <lane id=":n4_w2_0" index="0" allow="pedestrian" speed="2.78" length="11.31" width="2.00" shape="1276.75,637.75 1274.75,637.75 1267.75,644.75 1267.75,646.75 1269.64,646.64 1271.31,646.31 1272.75,645.75 1273.97,644.97 1274.97,643.97 1275.75,642.75 1276.31,641.31 1276.64,639.64"/>
    </edge>
    <edge id=":n5_0" function="internal">
        <lane id=":n5_0_0" index="0" disallow="pedestrian" speed="7.15" length="11.09" width="3.25" shape="1401.62,644.75 1401.20,647.76 1399.91,649.91 1397.76,651.20 1394.75,651.62"/>
    </edge>
    <edge id=":n5_1" function="internal">
        <lane id=":n5_1_0" index="0" disallow="pedestrian" speed="5.39" length="5.85" width="3.25" shape="1394.75,648.38 1396.34,648.15 1397.47,647.47 1398.15,646.34 1398.38,644.75"/>
    </edge>
    <edge id=":n5_w0" function="walkingarea">
        <lane id=":n5_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.44" width="2.00" shape="1394.75,653.25 1394.75,655.25 1396.95,655.12 1398.90,654.73 1400.58,654.08 1402.01,653.18 1403.18,652.01 1404.08,650.58 1404.73,648.90 1405.12,646.95 1405.25,644.75 1403.25,644.75 1403.15,646.53 1402.83,648.11 1402.31,649.47 1401.57,650.63 1400.63,651.57 1399.47,652.31 1398.11,652.83 1396.53,653.15"/>
    </edge>
    <edge id=":n5_w1" function="walkingarea">
        <lane id=":n5_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.41" width="2.00" shape="1396.75,644.75 1394.75,644.75 1394.75,646.75 1395.17,646.73 1395.54,646.65 1395.86,646.53 1396.13,646.35 1396.35,646.13 1396.53,645.86 1396.65,645.54 1396.73,645.17"/>
    </edge>
    <edge id=":s0_0" function="internal">
        <lane id=":s0_0_0" index="0" disallow="pedestrian" speed="7.15" length="11.09" width="3.25" shape="-1.62,5.25 -1.20,2.24 0.09,0.09 2.24,-1.20 5.25,-1.62"/>
    </edge>
    <edge id=":s0_1" function="internal">
        <lane id=":s0_1_0" index="0" disallow="pedestrian" speed="5.39" length="5.85" width="3.25" shape="5.25,1.62 3.66,1.85 2.53,2.53 1.85,3.66 1.62,5.25"/>
    </edge>
    <edge id=":s0_w0" function="walkingarea">
        <lane id=":s0_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.44" width="2.00" shape="5.25,-3.25 5.25,-5.25 3.05,-5.12 1.10,-4.73 -0.58,-4.08 -2.01,-3.18 -3.18,-2.01 -4.08,-0.58 -4.73,1.10 -5.12,3.05 -5.25,5.25 -3.25,5.25 -3.15,3.47 -2.83,1.89 -2.31,0.53 -1.57,-0.63 -0.63,-1.57 0.53,-2.31 1.89,-2.83 3.47,-3.15"/>
    </edge>
    <edge id=":s0_w1" function="walkingarea">
        <lane id=":s0_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.41" width="2.00" shape="3.25,5.25 5.25,5.25 5.25,3.25 4.83,3.27 4.46,3.35 4.14,3.47 3.87,3.65 3.65,3.87 3.47,4.14 3.35,4.46 3.27,4.83"/>
    </edge>
    <edge id=":s3_0" function="internal">
        <lane id=":s3_0_0" index="0" disallow="pedestrian" speed="8.70" length="17.03" width="3.25" shape="898.50,12.25 897.84,7.60 895.88,4.28 892.59,2.29 888.00,1.62"/>
    </edge>
    <edge id=":s3_1" function="internal">
        <lane id=":s3_1_0" index="0" disallow="pedestrian" speed="9.84" length="22.08" width="3.25" shape="898.50,12.25 899.34,6.18 901.88,1.84 906.09,-0.76 912.00,-1.62"/>
    </edge>
    <edge id=":s3_2" function="internal">
        <lane id=":s3_2_0" index="0" disallow="pedestrian" speed="8.72" length="13.00" width="3.00" shape="912.00,1.62 907.41,2.29 904.12,4.28 902.16,7.60 902.06,8.25"/>
    </edge>
    <edge id=":s3_3" function="internal">
        <lane id=":s3_3_0" index="0" disallow="pedestrian" speed="13.89" length="24.00" width="3.25" shape="912.00,1.62 888.00,1.62"/>
    </edge>
    <edge id=":s3_6" function="internal">
        <lane id=":s3_6_0" index="0" disallow="pedestrian" speed="8.72" length="4.04" width="3.00" shape="902.06,8.25 901.50,12.25"/>
    </edge>
    <edge id=":s3_4" function="internal">
        <lane id=":s3_4_0" index="0" disallow="pedestrian" speed="13.89" length="24.00" width="3.25" shape="888.00,-1.62 912.00,-1.62"/>
    </edge>
    <edge id=":s3_5" function="internal">
        <lane id=":s3_5_0" index="0" disallow="pedestrian" speed="9.86" length="5.06" width="3.00" shape="888.00,-1.62 893.00,-0.89"/>
    </edge>
    <edge id=":s3_7" function="internal">
        <lane id=":s3_7_0" index="0" disallow="pedestrian" speed="9.86" length="17.02" width="3.00" shape="893.00,-0.89 893.91,-0.76 898.12,1.84 900.66,6.18 901.50,12.25"/>
    </edge>
    <edge id=":s3_c0" function="crossing" crossingEdges="s3_a3 a3_s3">
        <lane id=":s3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="903.00,10.25 897.00,10.25" outlineShape="903.00,12.25 897.00,12.25 896.89,10.36 896.56,8.69 896.38,8.25 903.62,8.25 903.44,8.69 903.11,10.36"/>
    </edge>
    <edge id=":s3_w0" function="walkingarea">
        <lane id=":s3_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.12" width="4.00" shape="888.00,3.25 888.00,5.25 895.00,12.25 897.00,12.25 896.89,10.36 896.56,8.69 896.00,7.25 895.22,6.03 894.22,5.03 893.00,4.25 891.56,3.69 889.89,3.36"/>
    </edge>
    <edge id=":s3_w1" function="walkingarea">
        <lane id=":s3_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.12" width="4.00" shape="903.00,12.25 905.00,12.25 912.00,5.25 912.00,3.25 910.11,3.36 908.44,3.69 907.00,4.25 905.78,5.03 904.78,6.03 904.00,7.25 903.44,8.69 903.11,10.36"/>
    </edge>
    <edge id=":s3_w2" function="walkingarea">
        <lane id=":s3_w2_0" index="0" allow="pedestrian" speed="2.78" length="24.00" width="2.00" shape="912.00,-3.25 912.00,-5.25 888.00,-5.25 888.00,-3.25"/>
    </edge>
    <edge id=":s5_0" function="internal">
        <lane id=":s5_0_0" index="0" disallow="pedestrian" speed="5.39" length="5.85" width="3.25" shape="1398.38,5.25 1398.15,3.66 1397.47,2.53 1396.34,1.85 1394.75,1.62"/>
    </edge>
    <edge id=":s5_1" function="internal">
        <lane id=":s5_1_0" index="0" disallow="pedestrian" speed="7.15" length="11.09" width="3.25" shape="1394.75,-1.62 1397.76,-1.20 1399.91,0.09 1401.20,2.24 1401.62,5.25"/>
    </edge>
    <edge id=":s5_w0" function="walkingarea">
        <lane id=":s5_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.41" width="2.00" shape="1394.75,3.25 1394.75,5.25 1396.75,5.25 1396.73,4.83 1396.65,4.46 1396.53,4.14 1396.35,3.87 1396.13,3.65 1395.86,3.47 1395.54,3.35 1395.17,3.27"/>
    </edge>
    <edge id=":s5_w1" function="walkingarea">
        <lane id=":s5_w1_0" index="0" allow="pedestrian" speed="2.78" length="13.44" width="2.00" shape="1403.25,5.25 1405.25,5.25 1405.12,3.05 1404.73,1.10 1404.08,-0.58 1403.18,-2.01 1402.01,-3.18 1400.58,-4.08 1398.90,-4.73 1396.95,-5.12 1394.75,-5.25 1394.75,-3.25 1396.53,-3.15 1398.11,-2.83 1399.47,-2.31 1400.63,-1.57 1401.57,-0.63 1402.31,0.53 1402.83,1.89 1403.15,3.47"/>
    </edge>

    <edge id="a0_a1" from="a0" to="a1" priority="4" type="arterial">
        <lane id="a0_a1_0" index="0" allow="pedestrian" speed="13.89" length="225.75" width="2.00" shape="12.25,292.50 238.00,292.50"/>
        <lane id="a0_a1_1" index="1" disallow="pedestrian" speed="13.89" length="225.75" width="3.25" shape="12.25,295.12 238.00,295.12"/>
        <lane id="a0_a1_2" index="2" disallow="pedestrian" speed="13.89" length="225.75" width="3.25" shape="12.25,298.38 238.00,298.38"/>
    </edge>
    <edge id="a0_n0" from="a0" to="n0" priority="3" type="collector">
        <lane id="a0_n0_0" index="0" allow="pedestrian" speed="13.89" length="329.25" width="2.00" shape="4.25,315.50 4.25,644.75"/>
        <lane id="a0_n0_1" index="1" disallow="pedestrian" speed="13.89" length="329.25" width="3.25" shape="1.62,315.50 1.62,644.75"/>
    </edge>
    <edge id="a0_s0" from="a0" to="s0" priority="3" type="collector">
        <lane id="a0_s0_0" index="0" allow="pedestrian" speed="13.89" length="279.25" width="2.00" shape="-4.25,284.50 -4.25,5.25"/>
        <lane id="a0_s0_1" index="1" disallow="pedestrian" speed="13.89" length="279.25" width="3.25" shape="-1.62,284.50 -1.62,5.25"/>
    </edge>
    <edge id="a1_a0" from="a1" to="a0" priority="4" type="arterial">
        <lane id="a1_a0_0" index="0" allow="pedestrian" speed="13.89" length="225.75" width="2.00" shape="238.00,307.50 12.25,307.50"/>
        <lane id="a1_a0_1" index="1" disallow="pedestrian" speed="13.89" length="225.75" width="3.25" shape="238.00,304.88 12.25,304.88"/>
        <lane id="a1_a0_2" index="2" disallow="pedestrian" speed="13.89" length="225.75" width="3.25" shape="238.00,301.62 12.25,301.62"/>
    </edge>
    <edge id="a1_a2w" from="a1" to="a2w" priority="4" type="arterial">
        <lane id="a1_a2w_0" index="0" allow="pedestrian" speed="13.89" length="239.00" width="2.00" shape="262.00,292.50 501.00,292.50"/>
        <lane id="a1_a2w_1" index="1" disallow="pedestrian" speed="13.89" length="239.00" width="3.25" shape="262.00,295.12 501.00,295.12"/>
        <lane id="a1_a2w_2" index="2" disallow="pedestrian" speed="13.89" length="239.00" width="3.25" shape="262.00,298.38 501.00,298.38"/>
    </edge>
    <edge id="a1_n1" from="a1" to="n1" priority="2" type="side">
        <lane id="a1_n1_0" index="0" allow="pedestrian" speed="11.11" length="322.25" width="2.00" shape="254.00,315.50 254.00,637.75"/>
        <lane id="a1_n1_1" index="1" disallow="pedestrian" speed="11.11" length="322.25" width="3.00" shape="251.50,315.50 251.50,637.75"/>
    </edge>
    <edge id="a2_a2e" from="a2" to="a2e" priority="4" type="arterial">
        <lane id="a2_a2e_0" index="0" allow="pedestrian" speed="13.89" length="68.75" width="2.00" shape="612.25,292.50 681.00,292.50"/>
        <lane id="a2_a2e_1" index="1" disallow="pedestrian" speed="13.89" length="68.75" width="3.25" shape="612.25,295.12 681.00,295.12"/>
        <lane id="a2_a2e_2" index="2" disallow="pedestrian" speed="13.89" length="68.75" width="3.25" shape="612.25,298.38 681.00,298.38"/>
    </edge>
    <edge id="a2_a2w" from="a2" to="a2w" priority="4" type="arterial">
        <lane id="a2_a2w_0" index="0" allow="pedestrian" speed="13.89" length="68.75" width="2.00" shape="587.75,307.50 519.00,307.50"/>
        <lane id="a2_a2w_1" index="1" disallow="pedestrian" speed="13.89" length="68.75" width="3.25" shape="587.75,304.88 519.00,304.88"/>
        <lane id="a2_a2w_2" index="2" disallow="pedestrian" speed="13.89" length="68.75" width="3.25" shape="587.75,301.62 519.00,301.62"/>
    </edge>
    <edge id="a2_cn" from="a2" to="cn" priority="3" type="collector">
        <lane id="a2_cn_0" index="0" allow="pedestrian" speed="13.89" length="319.00" width="2.00" shape="604.25,318.75 604.25,637.75"/>
        <lane id="a2_cn_1" index="1" disallow="pedestrian" speed="13.89" length="319.00" width="3.25" shape="601.62,318.75 601.62,637.75"/>
    </edge>
    <edge id="a2_cs" from="a2" to="cs" priority="3" type="collector">
        <lane id="a2_cs_0" index="0" allow="pedestrian" speed="13.89" length="269.00" width="2.00" shape="595.75,281.25 595.75,12.25"/>
        <lane id="a2_cs_1" index="1" disallow="pedestrian" speed="13.89" length="269.00" width="3.25" shape="598.38,281.25 598.38,12.25"/>
    </edge>
    <edge id="a2e_a2" from="a2e" to="a2" priority="4" type="arterial">
        <lane id="a2e_a2_0" index="0" allow="pedestrian" speed="13.89" length="68.75" width="2.00" shape="681.00,310.75 612.25,310.75"/>
        <lane id="a2e_a2_1" index="1" disallow="pedestrian" speed="13.89" length="68.75" width="3.25" shape="681.00,308.12 612.25,308.12"/>
        <lane id="a2e_a2_2" index="2" disallow="pedestrian" speed="13.89" length="68.75" width="3.25" shape="681.00,304.88 612.25,304.88"/>
        <lane id="a2e_a2_3" index="3" disallow="pedestrian" speed="13.89" length="68.75" width="3.25" shape="681.00,301.62 612.25,301.62"/>
    </edge>
    <edge id="a2e_a3" from="a2e" to="a3" priority="4" type="arterial">
        <lane id="a2e_a3_0" index="0" allow="pedestrian" speed="13.89" length="189.00" width="2.00" shape="699.00,292.50 888.00,292.50"/>
        <lane id="a2e_a3_1" index="1" disallow="pedestrian" speed="13.89" length="189.00" width="3.25" shape="699.00,295.12 888.00,295.12"/>
        <lane id="a2e_a3_2" index="2" disallow="pedestrian" speed="13.89" length="189.00" width="3.25" shape="699.00,298.38 888.00,298.38"/>
    </edge>
    <edge id="a2w_a1" from="a2w" to="a1" priority="4" type="arterial">
        <lane id="a2w_a1_0" index="0" allow="pedestrian" speed="13.89" length="239.00" width="2.00" shape="501.00,307.50 262.00,307.50"/>
        <lane id="a2w_a1_1" index="1" disallow="pedestrian" speed="13.89" length="239.00" width="3.25" shape="501.00,304.88 262.00,304.88"/>
        <lane id="a2w_a1_2" index="2" disallow="pedestrian" speed="13.89" length="239.00" width="3.25" shape="501.00,301.62 262.00,301.62"/>
    </edge>
    <edge id="a2w_a2" from="a2w" to="a2" priority="4" type="arterial">
        <lane id="a2w_a2_0" index="0" allow="pedestrian" speed="13.89" length="68.75" width="2.00" shape="519.00,289.25 587.75,289.25"/>
        <lane id="a2w_a2_1" index="1" disallow="pedestrian" speed="13.89" length="68.75" width="3.25" shape="519.00,291.88 587.75,291.88"/>
        <lane id="a2w_a2_2" index="2" disallow="pedestrian" speed="13.89" length="68.75" width="3.25" shape="519.00,295.12 587.75,295.12"/>
        <lane id="a2w_a2_3" index="3" disallow="pedestrian" speed="13.89" length="68.75" width="3.25" shape="519.00,298.38 587.75,298.38"/>
    </edge>
    <edge id="a3_a2e" from="a3" to="a2e" priority="4" type="arterial">
        <lane id="a3_a2e_0" index="0" allow="pedestrian" speed="13.89" length="189.00" width="2.00" shape="888.00,307.50 699.00,307.50"/>
        <lane id="a3_a2e_1" index="1" disallow="pedestrian" speed="13.89" length="189.00" width="3.25" shape="888.00,304.88 699.00,304.88"/>
        <lane id="a3_a2e_2" index="2" disallow="pedestrian" speed="13.89" length="189.00" width="3.25" shape="888.00,301.62 699.00,301.62"/>
    </edge>
    <edge id="a3_a4" from="a3" to="a4" priority="4" type="arterial">
        <lane id="a3_a4_0" index="0" allow="pedestrian" speed="13.89" length="239.00" width="2.00" shape="912.00,292.50 1151.00,292.50"/>
        <lane id="a3_a4_1" index="1" disallow="pedestrian" speed="13.89" length="239.00" width="3.25" shape="912.00,295.12 1151.00,295.12"/>
        <lane id="a3_a4_2" index="2" disallow="pedestrian" speed="13.89" length="239.00" width="3.25" shape="912.00,298.38 1151.00,298.38"/>
    </edge>
    <edge id="a3_s3" from="a3" to="s3" priority="2" type="side">
        <lane id="a3_s3_0" index="0" allow="pedestrian" speed="11.11" length="272.25" width="2.00" shape="896.00,284.50 896.00,12.25"/>
        <lane id="a3_s3_1" index="1" disallow="pedestrian" speed="11.11" length="272.25" width="3.00" shape="898.50,284.50 898.50,12.25"/>
    </edge>
    <edge id="a4_a3" from="a4" to="a3" priority="4" type="arterial">
        <lane id="a4_a3_0" index="0" allow="pedestrian" speed="13.89" length="239.00" width="2.00" shape="1151.00,307.50 912.00,307.50"/>
        <lane id="a4_a3_1" index="1" disallow="pedestrian" speed="13.89" length="239.00" width="3.25" shape="1151.00,304.88 912.00,304.88"/>
        <lane id="a4_a3_2" index="2" disallow="pedestrian" speed="13.89" length="239.00" width="3.25" shape="1151.00,301.62 912.00,301.62"/>
    </edge>
    <edge id="a4_a5" from="a4" to="a5" priority="4" type="arterial">
        <lane id="a4_a5_0" index="0" allow="pedestrian" speed="13.89" length="192.05" width="2.00" shape="1195.70,292.50 1387.75,292.50"/>
        <lane id="a4_a5_1" index="1" disallow="pedestrian" speed="13.89" length="192.05" width="3.25" shape="1195.70,295.12 1387.75,295.12"/>
        <lane id="a4_a5_2" index="2" disallow="pedestrian" speed="13.89" length="192.05" width="3.25" shape="1195.70,298.38 1387.75,298.38"/>
    </edge>
    <edge id="a4_n4" from="a4" to="n4" priority="3" type="collector" shape="1150.00,300.00 1208.82,321.41 1212.46,322.87 1215.99,324.57 1219.41,326.49 1222.69,328.63 1225.83,330.98 1228.80,333.53 1231.61,336.27 1234.23,339.18 1236.65,342.27 1238.86,345.50 1240.87,348.87 1272.57,406.49 1274.28,409.85 1275.78,413.31 1277.06,416.86 1278.11,420.48 1278.94,424.17 1279.53,427.89 1279.88,431.65 1280.00,435.42 1280.00,650.00">
        <lane id="a4_n4_0" index="0" allow="pedestrian" speed="13.89" length="361.30" width="2.00" shape="1194.94,311.83 1210.34,317.44 1214.18,318.98 1217.95,320.80 1221.61,322.85 1225.13,325.15 1228.49,327.66 1231.67,330.39 1234.68,333.32 1237.49,336.44 1240.08,339.76 1242.44,343.21 1244.56,346.76 1276.33,404.50 1278.13,408.04 1279.73,411.74 1281.10,415.55 1282.23,419.42 1283.12,423.37 1283.75,427.36 1284.12,431.39 1284.25,435.35 1284.25,637.75"/>
        <lane id="a4_n4_1" index="1" disallow="pedestrian" speed="13.89" length="361.30" width="3.25" shape="1194.04,314.30 1209.40,319.89 1213.12,321.38 1216.74,323.13 1220.25,325.10 1223.62,327.30 1226.85,329.71 1229.90,332.33 1232.78,335.14 1235.47,338.13 1237.96,341.31 1240.23,344.62 1242.28,348.06 1274.01,405.73 1275.75,409.16 1277.29,412.71 1278.61,416.36 1279.68,420.07 1280.54,423.86 1281.14,427.69 1281.50,431.55 1281.62,435.39 1281.62,637.75"/>
    </edge>
    <edge id="a5_a4" from="a5" to="a4" priority="4" type="arterial">
        <lane id="a5_a4_0" index="0" allow="pedestrian" speed="13.89" length="192.05" width="2.00" shape="1387.75,307.50 1195.70,307.50"/>
        <lane id="a5_a4_1" index="1" disallow="pedestrian" speed="13.89" length="192.05" width="3.25" shape="1387.75,304.88 1195.70,304.88"/>
        <lane id="a5_a4_2" index="2" disallow="pedestrian" speed="13.89" length="192.05" width="3.25" shape="1387.75,301.62 1195.70,301.62"/>
    </edge>
    <edge id="a5_n5" from="a5" to="n5" priority="3" type="collector">
        <lane id="a5_n5_0" index="0" allow="pedestrian" speed="13.89" length="329.25" width="2.00" shape="1404.25,315.50 1404.25,644.75"/>
        <lane id="a5_n5_1" index="1" disallow="pedestrian" speed="13.89" length="329.25" width="3.25" shape="1401.62,315.50 1401.62,644.75"/>
    </edge>
    <edge id="a5_s5" from="a5" to="s5" priority="3" type="collector">
        <lane id="a5_s5_0" index="0" allow="pedestrian" speed="13.89" length="279.25" width="2.00" shape="1395.75,284.50 1395.75,5.25"/>
        <lane id="a5_s5_1" index="1" disallow="pedestrian" speed="13.89" length="279.25" width="3.25" shape="1398.38,284.50 1398.38,5.25"/>
    </edge>
    <edge id="cn_a2" from="cn" to="a2" priority="3" type="collector">
        <lane id="cn_a2_0" index="0" allow="pedestrian" speed="13.89" length="319.00" width="2.00" shape="595.75,637.75 595.75,318.75"/>
        <lane id="cn_a2_1" index="1" disallow="pedestrian" speed="13.89" length="319.00" width="3.25" shape="598.38,637.75 598.38,318.75"/>
    </edge>
    <edge id="cn_n1" from="cn" to="n1" priority="3" type="collector">
        <lane id="cn_n1_0" index="0" allow="pedestrian" speed="13.89" length="325.75" width="2.00" shape="587.75,654.25 262.00,654.25"/>
        <lane id="cn_n1_1" index="1" disallow="pedestrian" speed="13.89" length="325.75" width="3.25" shape="587.75,651.62 262.00,651.62"/>
    </edge>
    <edge id="cn_n4" from="cn" to="n4" priority="3" type="collector">
        <lane id="cn_n4_0" index="0" allow="pedestrian" speed="13.89" length="655.50" width="2.00" shape="612.25,645.75 1267.75,645.75"/>
        <lane id="cn_n4_1" index="1" disallow="pedestrian" speed="13.89" length="655.50" width="3.25" shape="612.25,648.38 1267.75,648.38"/>
    </edge>
    <edge id="cs_a2" from="cs" to="a2" priority="3" type="collector">
        <lane id="cs_a2_0" index="0" allow="pedestrian" speed="13.89" length="269.00" width="2.00" shape="604.25,12.25 604.25,281.25"/>
        <lane id="cs_a2_1" index="1" disallow="pedestrian" speed="13.89" length="269.00" width="3.25" shape="601.62,12.25 601.62,281.25"/>
    </edge>
    <edge id="cs_s0" from="cs" to="s0" priority="3" type="collector">
        <lane id="cs_s0_0" index="0" allow="pedestrian" speed="13.89" length="582.50" width="2.00" shape="587.75,4.25 5.25,4.25"/>
        <lane id="cs_s0_1" index="1" disallow="pedestrian" speed="13.89" length="582.50" width="3.25" shape="587.75,1.62 5.25,1.62"/>
    </edge>
    <edge id="cs_s3" from="cs" to="s3" priority="3" type="collector">
        <lane id="cs_s3_0" index="0" allow="pedestrian" speed="13.89" length="275.75" width="2.00" shape="612.25,-4.25 888.00,-4.25"/>
        <lane id="cs_s3_1" index="1" disallow="pedestrian" speed="13.89" length="275.75" width="3.25" shape="612.25,-1.62 888.00,-1.62"/>
    </edge>
    <edge id="n0_a0" from="n0" to="a0" priority="3" type="collector">
        <lane id="n0_a0_0" index="0" allow="pedestrian" speed="13.89" length="329.25" width="2.00" shape="-4.25,644.75 -4.25,315.50"/>
        <lane id="n0_a0_1" index="1" disallow="pedestrian" speed="13.89" length="329.25" width="3.25" shape="-1.62,644.75 -1.62,315.50"/>
    </edge>
    <edge id="n0_n1" from="n0" to="n1" priority="3" type="collector">
        <lane id="n0_n1_0" index="0" allow="pedestrian" speed="13.89" length="232.75" width="2.00" shape="5.25,645.75 238.00,645.75"/>
        <lane id="n0_n1_1" index="1" disallow="pedestrian" speed="13.89" length="232.75" width="3.25" shape="5.25,648.38 238.00,648.38"/>
    </edge>
    <edge id="n1_a1" from="n1" to="a1" priority="2" type="side">
        <lane id="n1_a1_0" index="0" allow="pedestrian" speed="11.11" length="322.25" width="2.00" shape="246.00,637.75 246.00,315.50"/>
        <lane id="n1_a1_1" index="1" disallow="pedestrian" speed="11.11" length="322.25" width="3.00" shape="248.50,637.75 248.50,315.50"/>
    </edge>
    <edge id="n1_cn" from="n1" to="cn" priority="3" type="collector">
        <lane id="n1_cn_0" index="0" allow="pedestrian" speed="13.89" length="325.75" width="2.00" shape="262.00,645.75 587.75,645.75"/>
        <lane id="n1_cn_1" index="1" disallow="pedestrian" speed="13.89" length="325.75" width="3.25" shape="262.00,648.38 587.75,648.38"/>
    </edge>
    <edge id="n1_n0" from="n1" to="n0" priority="3" type="collector">
        <lane id="n1_n0_0" index="0" allow="pedestrian" speed="13.89" length="232.75" width="2.00" shape="238.00,654.25 5.25,654.25"/>
        <lane id="n1_n0_1" index="1" disallow="pedestrian" speed="13.89" length="232.75" width="3.25" shape="238.00,651.62 5.25,651.62"/>
    </edge>
    <edge id="n4_a4" from="n4" to="a4" priority="3" type="collector" shape="1280.00,650.00 1280.00,435.42 1279.88,431.65 1279.53,427.89 1278.94,424.17 1278.11,420.48 1277.06,416.86 1275.78,413.31 1274.28,409.85 1272.57,406.49 1240.87,348.87 1238.86,345.50 1236.65,342.27 1234.23,339.18 1231.61,336.27 1228.80,333.53 1225.83,330.98 1222.69,328.63 1219.41,326.49 1215.99,324.57 1212.46,322.87 1208.82,321.41 1150.00,300.00">
        <lane id="n4_a4_0" index="0" allow="pedestrian" speed="13.89" length="354.12" width="2.00" shape="1275.75,637.75 1275.75,435.49 1275.64,431.91 1275.31,428.42 1274.76,424.97 1273.99,421.54 1273.02,418.17 1271.83,414.88 1270.43,411.66 1268.81,408.48 1237.18,350.98 1235.28,347.79 1233.22,344.78 1230.97,341.92 1228.54,339.22 1225.93,336.67 1223.17,334.30 1220.25,332.11 1217.21,330.13 1214.03,328.34 1210.74,326.76 1207.30,325.38 1192.03,319.82"/>
        <lane id="n4_a4_1" index="1" disallow="pedestrian" speed="13.89" length="354.12" width="3.25" shape="1278.38,637.75 1278.38,435.45 1278.26,431.75 1277.92,428.09 1277.34,424.48 1276.54,420.89 1275.51,417.36 1274.27,413.91 1272.81,410.54 1271.13,407.25 1239.46,349.68 1237.49,346.38 1235.34,343.23 1232.99,340.23 1230.44,337.40 1227.70,334.73 1224.81,332.25 1221.76,329.96 1218.57,327.88 1215.24,326.01 1211.80,324.36 1208.24,322.93 1192.93,317.35"/>
    </edge>
    <edge id="n4_cn" from="n4" to="cn" priority="3" type="collector">
        <lane id="n4_cn_0" index="0" allow="pedestrian" speed="13.89" length="655.50" width="2.00" shape="1267.75,654.25 612.25,654.25"/>
        <lane id="n4_cn_1" index="1" disallow="pedestrian" speed="13.89" length="655.50" width="3.25" shape="1267.75,651.62 612.25,651.62"/>
    </edge>
    <edge id="n4_n5" from="n4" to="n5" priority="3" type="collector">
        <lane id="n4_n5_0" index="0" allow="pedestrian" speed="13.89" length="102.50" width="2.00" shape="1292.25,645.75 1394.75,645.75"/>
        <lane id="n4_n5_1" index="1" disallow="pedestrian" speed="13.89" length="102.50" width="3.25" shape="1292.25,648.38 1394.75,648.38"/>
    </edge>
    <edge id="n5_a5" from="n5" to="a5" priority="3" type="collector">
        <lane id="n5_a5_0" index="0" allow="pedestrian" speed="13.89" length="329.25" width="2.00" shape="1395.75,644.75 1395.75,315.50"/>
        <lane id="n5_a5_1" index="1" disallow="pedestrian" speed="13.89" length="329.25" width="3.25" shape="1398.38,644.75 1398.38,315.50"/>
    </edge>
    <edge id="n5_n4" from="n5" to="n4" priority="3" type="collector">
        <lane id="n5_n4_0" index="0" allow="pedestrian" speed="13.89" length="102.50" width="2.00" shape="1394.75,654.25 1292.25,654.25"/>
        <lane id="n5_n4_1" index="1" disallow="pedestrian" speed="13.89" length="102.50" width="3.25" shape="1394.75,651.62 1292.25,651.62"/>
    </edge>
    <edge id="s0_a0" from="s0" to="a0" priority="3" type="collector">
        <lane id="s0_a0_0" index="0" allow="pedestrian" speed="13.89" length="279.25" width="2.00" shape="4.25,5.25 4.25,284.50"/>
        <lane id="s0_a0_1" index="1" disallow="pedestrian" speed="13.89" length="279.25" width="3.25" shape="1.62,5.25 1.62,284.50"/>
    </edge>
    <edge id="s0_cs" from="s0" to="cs" priority="3" type="collector">
        <lane id="s0_cs_0" index="0" allow="pedestrian" speed="13.89" length="582.50" width="2.00" shape="5.25,-4.25 587.75,-4.25"/>
        <lane id="s0_cs_1" index="1" disallow="pedestrian" speed="13.89" length="582.50" width="3.25" shape="5.25,-1.62 587.75,-1.62"/>
    </edge>
    <edge id="s3_a3" from="s3" to="a3" priority="2" type="side">
        <lane id="s3_a3_0" index="0" allow="pedestrian" speed="11.11" length="272.25" width="2.00" shape="904.00,12.25 904.00,284.50"/>
        <lane id="s3_a3_1" index="1" disallow="pedestrian" speed="11.11" length="272.25" width="3.00" shape="901.50,12.25 901.50,284.50"/>
    </edge>
    <edge id="s3_cs" from="s3" to="cs" priority="3" type="collector">
        <lane id="s3_cs_0" index="0" allow="pedestrian" speed="13.89" length="275.75" width="2.00" shape="888.00,4.25 612.25,4.25"/>
        <lane id="s3_cs_1" index="1" disallow="pedestrian" speed="13.89" length="275.75" width="3.25" shape="888.00,1.62 612.25,1.62"/>
    </edge>
    <edge id="s3_s5" from="s3" to="s5" priority="3" type="collector">
        <lane id="s3_s5_0" index="0" allow="pedestrian" speed="13.89" length="482.75" width="2.00" shape="912.00,-4.25 1394.75,-4.25"/>
        <lane id="s3_s5_1" index="1" disallow="pedestrian" speed="13.89" length="482.75" width="3.25" shape="912.00,-1.62 1394.75,-1.62"/>
    </edge>
    <edge id="s5_a5" from="s5" to="a5" priority="3" type="collector">
        <lane id="s5_a5_0" index="0" allow="pedestrian" speed="13.89" length="279.25" width="2.00" shape="1404.25,5.25 1404.25,284.50"/>
        <lane id="s5_a5_1" index="1" disallow="pedestrian" speed="13.89" length="279.25" width="3.25" shape="1401.62,5.25 1401.62,284.50"/>
    </edge>
    <edge id="s5_s3" from="s5" to="s3" priority="3" type="collector">
        <lane id="s5_s3_0" index="0" allow="pedestrian" speed="13.89" length="482.75" width="2.00" shape="1394.75,4.25 912.00,4.25"/>
        <lane id="s5_s3_1" index="1" disallow="pedestrian" speed="13.89" length="482.75" width="3.25" shape="1394.75,1.62 912.00,1.62"/>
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

    <junction id="a0" type="traffic_light" x="0.00" y="300.00" incLanes="n0_a0_0 n0_a0_1 a1_a0_0 a1_a0_1 a1_a0_2 s0_a0_0 s0_a0_1 :a0_w1_0 :a0_w2_0 :a0_w0_0" intLanes=":a0_0_0 :a0_6_0 :a0_7_0 :a0_8_0 :a0_9_0 :a0_5_0 :a0_c0_0 :a0_c1_0 :a0_c2_0" shape="-5.25,315.50 5.25,315.50 5.60,312.73 6.03,311.61 6.63,310.66 7.41,309.88 8.36,309.28 9.48,308.85 10.78,308.59 12.25,308.50 12.25,291.50 9.48,291.15 8.36,290.72 7.41,290.12 6.63,289.34 6.03,288.39 5.60,287.27 5.34,285.97 5.25,284.50 -5.25,284.50" radius="7.00">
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
    <junction id="a1" type="traffic_light" x="250.00" y="300.00" incLanes="n1_a1_0 n1_a1_1 a2w_a1_0 a2w_a1_1 a2w_a1_2 a0_a1_0 a0_a1_1 a0_a1_2 :a1_w1_0 :a1_w2_0 :a1_w0_0" intLanes=":a1_8_0 :a1_9_0 :a1_10_0 :a1_3_0 :a1_3_1 :a1_5_0 :a1_5_1 :a1_11_0 :a1_c0_0 :a1_c1_0 :a1_c2_0" shape="245.00,315.50 255.00,315.50 255.35,312.73 255.78,311.61 256.38,310.66 257.16,309.88 258.11,309.28 259.23,308.85 260.53,308.59 262.00,308.50 262.00,291.50 238.00,291.50 238.00,308.50 240.77,308.85 241.89,309.28 242.84,309.88 243.62,310.66 244.22,311.61 244.65,312.73 244.91,314.03" radius="7.00">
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
    <junction id="a2" type="traffic_light" x="600.00" y="300.00" incLanes="cn_a2_0 cn_a2_1 a2e_a2_0 a2e_a2_1 a2e_a2_2 a2e_a2_3 cs_a2_0 cs_a2_1 a2w_a2_0 a2w_a2_1 a2w_a2_2 a2w_a2_3 :a2_w1_0 :a2_w2_0 :a2_w3_0 :a2_w0_0" intLanes=":a2_14_0 :a2_1_0 :a2_15_0 :a2_16_0 :a2_4_0 :a2_4_1 :a2_17_0 :a2_18_0 :a2_8_0 :a2_19_0 :a2_20_0 :a2_11_0 :a2_11_1 :a2_21_0 :a2_c0_0 :a2_c1_0 :a2_c2_0 :a2_c3_0" shape="594.75,318.75 605.25,318.75 605.60,315.98 606.03,314.86 606.63,313.91 607.41,313.13 608.36,312.53 609.48,312.10 610.78,311.84 612.25,311.75 612.25,291.50 609.48,290.99 608.36,290.36 607.41,289.48 606.63,288.34 606.03,286.94 605.60,285.30 605.34,283.40 605.25,281.25 594.75,281.25 594.40,284.02 593.97,285.14 593.37,286.09 592.59,286.87 591.64,287.47 590.52,287.90 589.22,288.16 587.75,288.25 587.75,308.50 590.52,309.01 591.64,309.64 592.59,310.52 593.37,311.66 593.97,313.06 594.40,314.70 594.66,316.60" radius="7.00">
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
    <junction id="a2e" type="priority" x="690.00" y="300.00" incLanes="a3_a2e_0 a3_a2e_1 a3_a2e_2 a2_a2e_0 a2_a2e_1 a2_a2e_2" intLanes=":a2e_0_0 :a2e_0_1 :a2e_0_2 :a2e_3_0 :a2e_3_1" shape="699.00,308.50 699.00,291.50 681.00,291.50 681.00,311.75 683.72,311.64 685.91,311.34 687.70,310.91 689.26,310.39 690.74,309.86 692.30,309.34 694.09,308.91 696.28,308.61" radius="9.00">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="a2w" type="priority" x="510.00" y="300.00" incLanes="a2_a2w_0 a2_a2w_1 a2_a2w_2 a1_a2w_0 a1_a2w_1 a1_a2w_2" intLanes=":a2w_0_0 :a2w_0_1 :a2w_2_0 :a2w_2_1 :a2w_2_2" shape="519.00,308.50 519.00,288.25 516.28,288.36 514.09,288.66 512.30,289.09 510.74,289.61 509.26,290.14 507.70,290.66 505.91,291.09 503.72,291.39 501.00,291.50 501.00,308.50" radius="9.00">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="a3" type="priority_stop" x="900.00" y="300.00" incLanes="a4_a3_0 a4_a3_1 a4_a3_2 s3_a3_0 s3_a3_1 a2e_a3_0 a2e_a3_1 a2e_a3_2 :a3_w2_0" intLanes=":a3_0_0 :a3_0_1 :a3_8_0 :a3_3_0 :a3_4_0 :a3_9_0 :a3_6_0 :a3_6_1 :a3_c0_0" shape="912.00,308.50 912.00,291.50 909.23,291.15 908.11,290.72 907.16,290.12 906.38,289.34 905.78,288.39 905.35,287.27 905.09,285.97 905.00,284.50 895.00,284.50 894.65,287.27 894.22,288.39 893.62,289.34 892.84,290.12 891.89,290.72 890.77,291.15 889.47,291.41 888.00,291.50 888.00,308.50" radius="7.00">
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
    <junction id="a4" type="priority" x="1150.00" y="300.00" incLanes="n4_a4_0 n4_a4_1 a5_a4_0 a5_a4_1 a5_a4_2 a3_a4_0 a3_a4_1 a3_a4_2" intLanes=":a4_0_0 :a4_1_0 :a4_2_0 :a4_3_0 :a4_3_1 :a4_5_0 :a4_5_1 :a4_8_0" shape="1191.69,320.76 1195.28,310.89 1195.70,308.50 1195.70,291.50 1151.00,291.50 1151.00,308.50 1157.34,308.68 1162.41,309.21 1166.56,310.06 1170.14,311.22 1173.50,312.66 1176.99,314.35 1180.95,316.28 1185.73,318.43" radius="7.00">
        <request index="0" response="00011000" foes="00011000" cont="0"/>
        <request index="1" response="11111000" foes="11111000" cont="0"/>
        <request index="2" response="00000000" foes="10000000" cont="0"/>
        <request index="3" response="00000000" foes="10000011" cont="0"/>
        <request index="4" response="00000000" foes="10000011" cont="0"/>
        <request index="5" response="00000000" foes="00000010" cont="0"/>
        <request index="6" response="00000000" foes="00000010" cont="0"/>
        <request index="7" response="00011100" foes="00011110" cont="1"/>
    </junction>
    <junction id="a5" type="priority" x="1400.00" y="300.00" incLanes="n5_a5_0 n5_a5_1 s5_a5_0 s5_a5_1 a4_a5_0 a4_a5_1 a4_a5_2" intLanes=":a5_0_0 :a5_1_0 :a5_2_0 :a5_3_0 :a5_4_0 :a5_5_0" shape="1394.75,315.50 1405.25,315.50 1405.25,284.50 1394.75,284.50 1394.40,287.27 1393.97,288.39 1393.37,289.34 1392.59,290.12 1391.64,290.72 1390.52,291.15 1389.22,291.41 1387.75,291.50 1387.75,308.50 1390.52,308.85 1391.64,309.28 1392.59,309.88 1393.37,310.66 1393.97,311.61 1394.40,312.73 1394.66,314.03" radius="7.00">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="0"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100010" foes="100010" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="cn" type="priority" x="600.00" y="650.00" incLanes="n4_cn_0 n4_cn_1 a2_cn_0 a2_cn_1 n1_cn_0 n1_cn_1" intLanes=":cn_0_0 :cn_6_0 :cn_2_0 :cn_3_0 :cn_4_0 :cn_5_0" shape="612.25,655.25 612.25,644.75 609.48,644.40 608.36,643.97 607.41,643.37 606.63,642.59 606.03,641.64 605.60,640.52 605.34,639.22 605.25,637.75 594.75,637.75 594.40,640.52 593.97,641.64 593.37,642.59 592.59,643.37 591.64,643.97 590.52,644.40 589.22,644.66 587.75,644.75 587.75,655.25" radius="7.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="cs" type="priority" x="600.00" y="0.00" incLanes="a2_cs_0 a2_cs_1 s3_cs_0 s3_cs_1 s0_cs_0 s0_cs_1" intLanes=":cs_0_0 :cs_1_0 :cs_2_0 :cs_3_0 :cs_4_0 :cs_6_0" shape="594.75,12.25 605.25,12.25 605.60,9.48 606.03,8.36 606.63,7.41 607.41,6.63 608.36,6.03 609.48,5.60 610.78,5.34 612.25,5.25 612.25,-5.25 587.75,-5.25 587.75,5.25 590.52,5.60 591.64,6.03 592.59,6.63 593.37,7.41 593.97,8.36 594.40,9.48 594.66,10.78" radius="7.00">
        <request index="0" response="001000" foes="001000" cont="0"/>
        <request index="1" response="111000" foes="111000" cont="0"/>
        <request index="2" response="000000" foes="100000" cont="0"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="001100" foes="001110" cont="1"/>
    </junction>
    <junction id="n0" type="priority" x="0.00" y="650.00" incLanes="n1_n0_0 n1_n0_1 a0_n0_0 a0_n0_1" intLanes=":n0_0_0 :n0_1_0" shape="5.25,655.25 5.25,644.75 -5.25,644.75 -5.12,646.95 -4.73,648.90 -4.08,650.58 -3.18,652.01 -2.01,653.18 -0.58,654.08 1.10,654.73 3.05,655.12" radius="7.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n1" type="priority" x="250.00" y="650.00" incLanes="cn_n1_0 cn_n1_1 a1_n1_0 a1_n1_1 n0_n1_0 n0_n1_1 :n1_w2_0" intLanes=":n1_0_0 :n1_6_0 :n1_2_0 :n1_3_0 :n1_7_0 :n1_5_0 :n1_c0_0" shape="262.00,655.25 262.00,644.75 259.23,644.40 258.11,643.97 257.16,643.37 256.38,642.59 255.78,641.64 255.35,640.52 255.09,639.22 255.00,637.75 245.00,637.75 244.65,640.52 244.22,641.64 243.62,642.59 242.84,643.37 241.89,643.97 240.77,644.40 239.47,644.66 238.00,644.75 238.00,655.25" radius="7.00">
        <request index="0" response="0000000" foes="0001000" cont="0"/>
        <request index="1" response="1110000" foes="1111000" cont="1"/>
        <request index="2" response="0100000" foes="1100000" cont="0"/>
        <request index="3" response="0100011" foes="1100011" cont="0"/>
        <request index="4" response="1000000" foes="1000010" cont="1"/>
        <request index="5" response="0000000" foes="0001110" cont="0"/>
        <request index="6" response="0001100" foes="0011110" cont="0"/>
    </junction>
    <junction id="n4" type="priority" x="1280.00" y="650.00" incLanes="n5_n4_0 n5_n4_1 a4_n4_0 a4_n4_1 cn_n4_0 cn_n4_1" intLanes=":n4_0_0 :n4_6_0 :n4_2_0 :n4_3_0 :n4_4_0 :n4_5_0" shape="1292.25,655.25 1292.25,644.75 1289.48,644.40 1288.36,643.97 1287.41,643.37 1286.63,642.59 1286.03,641.64 1285.60,640.52 1285.34,639.22 1285.25,637.75 1274.75,637.75 1274.40,640.52 1273.97,641.64 1273.37,642.59 1272.59,643.37 1271.64,643.97 1270.52,644.40 1269.22,644.66 1267.75,644.75 1267.75,655.25" radius="7.00">
        <request index="0" response="000000" foes="001000" cont="0"/>
        <request index="1" response="110000" foes="111000" cont="1"/>
        <request index="2" response="100000" foes="100000" cont="0"/>
        <request index="3" response="100011" foes="100011" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="001110" cont="0"/>
    </junction>
    <junction id="n5" type="priority" x="1400.00" y="650.00" incLanes="a5_n5_0 a5_n5_1 n4_n5_0 n4_n5_1" intLanes=":n5_0_0 :n5_1_0" shape="1405.25,644.75 1394.75,644.75 1394.75,655.25 1396.95,655.12 1398.90,654.73 1400.58,654.08 1402.01,653.18 1403.18,652.01 1404.08,650.58 1404.73,648.90 1405.12,646.95" radius="7.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="s0" type="priority" x="0.00" y="0.00" incLanes="a0_s0_0 a0_s0_1 cs_s0_0 cs_s0_1" intLanes=":s0_0_0 :s0_1_0" shape="-5.25,5.25 5.25,5.25 5.25,-5.25 3.05,-5.12 1.10,-4.73 -0.58,-4.08 -2.01,-3.18 -3.18,-2.01 -4.08,-0.58 -4.73,1.10 -5.12,3.05" radius="7.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="s3" type="priority" x="900.00" y="0.00" incLanes="a3_s3_0 a3_s3_1 s5_s3_0 s5_s3_1 cs_s3_0 cs_s3_1 :s3_w1_0" intLanes=":s3_0_0 :s3_1_0 :s3_6_0 :s3_3_0 :s3_4_0 :s3_7_0 :s3_c0_0" shape="895.00,12.25 905.00,12.25 905.35,9.48 905.78,8.36 906.38,7.41 907.16,6.63 908.11,6.03 909.23,5.60 910.53,5.34 912.00,5.25 912.00,-5.25 888.00,-5.25 888.00,5.25 890.77,5.60 891.89,6.03 892.84,6.63 893.62,7.41 894.22,8.36 894.65,9.48 894.91,10.78" radius="7.00">
        <request index="0" response="0001000" foes="1001000" cont="0"/>
        <request index="1" response="0111000" foes="1111000" cont="0"/>
        <request index="2" response="1000000" foes="1100000" cont="1"/>
        <request index="3" response="0000000" foes="0100011" cont="0"/>
        <request index="4" response="0000000" foes="0000010" cont="0"/>
        <request index="5" response="1001100" foes="1001110" cont="1"/>
        <request index="6" response="0000011" foes="0100111" cont="0"/>
    </junction>
    <junction id="s5" type="priority" x="1400.00" y="0.00" incLanes="a5_s5_0 a5_s5_1 s3_s5_0 s3_s5_1" intLanes=":s5_0_0 :s5_1_0" shape="1394.75,5.25 1405.25,5.25 1405.12,3.05 1404.73,1.10 1404.08,-0.58 1403.18,-2.01 1402.01,-3.18 1400.58,-4.08 1398.90,-4.73 1396.95,-5.12 1394.75,-5.25" radius="7.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <junction id=":a0_6_0" type="internal" x="-0.89" y="309.18" incLanes=":a0_1_0 s0_a0_1" intLanes=":a0_3_0 :a0_5_0 :a0_c0_0 :a0_c1_0"/>
    <junction id=":a0_7_0" type="internal" x="2.20" y="311.50" incLanes=":a0_2_0" intLanes=":a0_5_0 :a0_c0_0 :a0_c1_0"/>
    <junction id=":a0_8_0" type="internal" x="-1.16" y="288.50" incLanes=":a0_3_0" intLanes=":a0_0_0 :a0_1_0 :a0_5_0 :a0_c1_0 :a0_c2_0"/>
    <junction id=":a0_9_0" type="internal" x="8.25" y="294.55" incLanes=":a0_4_0" intLanes=":a0_c1_0 :a0_c2_0"/>
    <junction id=":a1_8_0" type="internal" x="242.00" y="305.45" incLanes=":a1_0_0" intLanes=":a1_3_0 :a1_3_1 :a1_c0_0 :a1_c2_0"/>
    <junction id=":a1_9_0" type="internal" x="258.00" y="299.10" incLanes=":a1_1_0" intLanes=":a1_3_0 :a1_3_1 :a1_5_0 :a1_5_1 :a1_7_0 :a1_c0_0 :a1_c1_0"/>
    <junction id=":a1_10_0" type="internal" x="252.06" y="311.50" incLanes=":a1_2_0" intLanes=":a1_7_0 :a1_c0_0 :a1_c1_0"/>
    <junction id=":a1_11_0" type="internal" x="242.08" y="299.11" incLanes=":a1_7_0 a2w_a1_1 a2w_a1_2" intLanes=":a1_1_0 :a1_2_0 :a1_3_0 :a1_3_1 :a1_c0_0 :a1_c2_0"/>
    <junction id=":a2_14_0" type="internal" x="591.75" y="305.62" incLanes=":a2_0_0" intLanes=":a2_4_0 :a2_4_1 :a2_9_0 :a2_c0_0 :a2_c3_0"/>
    <junction id=":a2_15_0" type="internal" x="599.10" y="311.25" incLanes=":a2_2_0 cs_a2_1" intLanes=":a2_4_0 :a2_4_1 :a2_6_0 :a2_7_0 :a2_8_0 :a2_11_0 :a2_11_1 :a2_13_0 :a2_c0_0 :a2_c1_0"/>
    <junction id=":a2_16_0" type="internal" x="602.20" y="314.75" incLanes=":a2_3_0" intLanes=":a2_8_0 :a2_13_0 :a2_c0_0 :a2_c1_0"/>
    <junction id=":a2_17_0" type="internal" x="607.06" y="300.54" incLanes=":a2_6_0 a2w_a2_1 a2w_a2_2" intLanes=":a2_1_0 :a2_2_0 :a2_8_0 :a2_9_0 :a2_10_0 :a2_11_0 :a2_11_1 :a2_c1_0 :a2_c2_0"/>
    <junction id=":a2_18_0" type="internal" x="608.25" y="294.38" incLanes=":a2_7_0" intLanes=":a2_2_0 :a2_11_0 :a2_11_1 :a2_c1_0 :a2_c2_0"/>
    <junction id=":a2_19_0" type="internal" x="600.90" y="288.75" incLanes=":a2_9_0 cn_a2_1" intLanes=":a2_0_0 :a2_1_0 :a2_4_0 :a2_4_1 :a2_6_0 :a2_11_0 :a2_11_1 :a2_13_0 :a2_c2_0 :a2_c3_0"/>
    <junction id=":a2_20_0" type="internal" x="597.80" y="285.25" incLanes=":a2_10_0" intLanes=":a2_1_0 :a2_6_0 :a2_c2_0 :a2_c3_0"/>
    <junction id=":a2_21_0" type="internal" x="592.94" y="299.46" incLanes=":a2_13_0 a2e_a2_1 a2e_a2_2" intLanes=":a2_1_0 :a2_2_0 :a2_3_0 :a2_4_0 :a2_4_1 :a2_8_0 :a2_9_0 :a2_c0_0 :a2_c3_0"/>
    <junction id=":a3_8_0" type="internal" x="907.92" y="300.89" incLanes=":a3_2_0 a2e_a3_1 a2e_a3_2" intLanes=":a3_4_0 :a3_5_0 :a3_6_0 :a3_6_1 :a3_c0_0"/>
    <junction id=":a3_9_0" type="internal" x="897.94" y="288.50" incLanes=":a3_5_0" intLanes=":a3_2_0 :a3_c0_0"/>
    <junction id=":a4_8_0" type="internal" x="1155.32" y="299.11" incLanes=":a4_7_0 a5_a4_1 a5_a4_2" intLanes=":a4_1_0 :a4_2_0 :a4_3_0 :a4_3_1"/>
    <junction id=":cn_6_0" type="internal" x="607.11" y="650.89" incLanes=":cn_1_0 n1_cn_1" intLanes=":cn_3_0 :cn_4_0 :cn_5_0"/>
    <junction id=":cs_6_0" type="internal" x="592.89" y="-0.89" incLanes=":cs_5_0 s3_cs_1" intLanes=":cs_1_0 :cs_2_0 :cs_3_0"/>
    <junction id=":n1_6_0" type="internal" x="257.00" y="650.89" incLanes=":n1_1_0 n0_n1_1" intLanes=":n1_3_0 :n1_4_0 :n1_5_0 :n1_c0_0"/>
    <junction id=":n1_7_0" type="internal" x="247.94" y="641.75" incLanes=":n1_4_0" intLanes=":n1_1_0 :n1_c0_0"/>
    <junction id=":n4_6_0" type="internal" x="1287.11" y="650.89" incLanes=":n4_1_0 cn_n4_1" intLanes=":n4_3_0 :n4_4_0 :n4_5_0"/>
    <junction id=":s3_6_0" type="internal" x="902.06" y="8.25" incLanes=":s3_2_0" intLanes=":s3_5_0 :s3_c0_0"/>
    <junction id=":s3_7_0" type="internal" x="893.00" y="-0.89" incLanes=":s3_5_0 s5_s3_1" intLanes=":s3_1_0 :s3_2_0 :s3_3_0 :s3_c0_0"/>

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
