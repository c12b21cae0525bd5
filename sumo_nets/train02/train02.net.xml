<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T04:57:37.723573+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="train02.nod.xml"/>
        <edge-files value="train02.edg.xml"/>
        <type-files value="train02.typ.xml"/>
    </input>

    <output>
        <output-file value="train02.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,660.00,660.00" origBoundary="0.00,0.00,660.00,660.00" projParameter="!"/>

    <type id="main" priority="2" numLanes="1" speed="11.11" width="3.25"/>
    <type id="side" priority="1" numLanes="1" speed="11.11" width="3.00"/>

    <edge id=":a1_0" function="internal">
        <lane id=":a1_0_0" index="0" disallow="pedestrian" speed="9.30" length="22.55" width="3.25" shape="-0.85,12.48 -0.58,6.05 1.69,1.65 5.97,-0.69 12.25,-1.00"/>
    </edge>
    <edge id=":a1_1" function="internal">
        <lane id=":a1_1_0" index="0" disallow="pedestrian" speed="8.19" length="13.05" width="3.00" shape="12.19,2.26 7.38,2.48 4.11,4.25 2.37,7.56 2.33,8.34"/>
    </edge>
    <edge id=":a1_2" function="internal">
        <lane id=":a1_2_0" index="0" disallow="pedestrian" speed="8.19" length="4.08" width="3.00" shape="2.33,8.34 2.15,12.42"/>
    </edge>
    <edge id=":a1_c0" function="crossing" crossingEdges="a1_a2 a2_a1">
        <lane id=":a1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="3.45,10.28 -2.54,10.63" outlineShape="3.67,12.27 -2.52,12.64 -2.49,9.11 -2.44,8.62 3.86,8.25 3.57,12.28 3.67,12.46 5.66,12.27 12.03,5.88 12.23,3.89 10.09,3.80 8.40,3.97 6.97,4.40 5.78,5.08 4.85,6.02 4.17,7.20 3.86,8.25"/>
    </edge>
    <edge id=":a1_w0" function="walkingarea">
        <lane id=":a1_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.05" width="4.00" shape="12.21,-2.64 12.40,-4.63 8.51,-4.78 5.13,-4.41 2.26,-3.52 -0.11,-2.12 -1.97,-0.21 -3.33,2.23 -4.18,5.18 -4.52,8.64 -4.36,12.63 -2.37,12.43 -2.42,12.63 -2.49,9.11 -2.19,6.05 -1.44,3.44 -0.25,1.29 1.39,-0.40 3.48,-1.64 6.01,-2.42 8.99,-2.75"/>
    </edge>
    <edge id=":a1_w1" function="walkingarea">
        <lane id=":a1_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.73" width="4.00" shape="3.57,12.28 3.67,12.46 5.66,12.27 12.03,5.88 12.23,3.89 10.09,3.80 8.40,3.97 6.97,4.40 5.78,5.08 4.85,6.02 4.17,7.20 3.75,8.64 3.57,10.33"/>
    </edge>
    <edge id=":a2_0" function="internal">
        <lane id=":a2_0_0" index="0" disallow="pedestrian" speed="11.11" length="24.77" width="3.00" shape="-0.87,232.34 -1.42,225.68 -1.60,219.98 -1.41,214.28 -0.86,207.62"/>
    </edge>
    <edge id=":a2_1" function="internal">
        <lane id=":a2_1_0" index="0" disallow="pedestrian" speed="9.74" length="22.16" width="3.25" shape="-0.87,232.34 -0.55,226.44 1.73,222.10 5.96,219.32 12.14,218.10"/>
    </edge>
    <edge id=":a2_2" function="internal">
        <lane id=":a2_2_0" index="0" disallow="pedestrian" speed="8.61" length="12.94" width="3.00" shape="12.15,221.35 7.39,222.29 4.14,224.43 2.39,227.76 2.37,228.20"/>
    </edge>
    <edge id=":a2_3" function="internal">
        <lane id=":a2_3_0" index="0" disallow="pedestrian" speed="9.41" length="22.47" width="3.00" shape="12.15,221.35 5.92,220.83 1.67,218.37 -0.59,213.96 -0.86,207.62"/>
    </edge>
    <edge id=":a2_6" function="internal">
        <lane id=":a2_6_0" index="0" disallow="pedestrian" speed="8.61" length="4.08" width="3.00" shape="2.37,228.20 2.14,232.28"/>
    </edge>
    <edge id=":a2_4" function="internal">
        <lane id=":a2_4_0" index="0" disallow="pedestrian" speed="8.27" length="17.14" width="3.25" shape="2.14,207.68 2.36,212.49 4.10,215.84 7.36,217.71 12.14,218.10"/>
    </edge>
    <edge id=":a2_5" function="internal">
        <lane id=":a2_5_0" index="0" disallow="pedestrian" speed="11.11" length="24.65" width="3.00" shape="2.14,207.68 1.60,214.32 1.41,219.98 1.59,225.63 2.14,232.28"/>
    </edge>
    <edge id=":a2_c0" function="crossing" crossingEdges="a2_a3 a3_a2">
        <lane id=":a2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="3.44,230.14 -2.56,230.49" outlineShape="3.56,232.14 -2.44,232.49 -2.72,228.76 -2.75,228.50 3.96,228.11 3.77,228.72 3.57,230.33"/>
    </edge>
    <edge id=":a2_c1" function="crossing" crossingEdges="a2_b2 b2_a2">
        <lane id=":a2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="10.04,216.60 10.25,223.10" outlineShape="12.04,216.54 12.25,223.03 10.28,223.21 8.56,223.63 8.27,223.75 8.02,216.12 12.04,216.54 12.19,216.47 12.06,214.47 5.65,207.82 3.66,207.63 3.56,207.82 3.56,209.75 3.74,211.44 4.17,212.89 4.85,214.09 5.78,215.05 6.97,215.77 8.02,216.12"/>
    </edge>
    <edge id=":a2_c2" function="crossing" crossingEdges="a2_a1 a1_a2">
        <lane id=":a2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="-2.55,209.46 3.44,209.81" outlineShape="-2.43,207.46 3.56,207.82 3.56,209.75 3.74,211.44 3.86,211.84 -2.74,211.45 -2.72,211.20"/>
    </edge>
    <edge id=":a2_w0" function="walkingarea">
        <lane id=":a2_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.98" width="4.00" shape="-2.43,207.46 -4.37,207.47 -4.65,210.62 -4.87,213.49 -5.02,216.17 -5.09,218.72 -5.09,221.23 -5.02,223.79 -4.88,226.46 -4.66,229.34 -4.37,232.49 -4.37,232.49 -2.38,232.29 -2.44,232.49 -2.72,228.76 -2.99,225.74 -3.17,223.23 -3.26,221.03 -3.26,218.93 -3.17,216.72 -2.99,214.21 -2.72,211.20"/>
    </edge>
    <edge id=":a2_w1" function="walkingarea">
        <lane id=":a2_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.81" width="4.00" shape="3.56,232.14 3.65,232.33 5.64,232.13 12.22,224.98 12.10,222.99 12.25,223.03 10.28,223.21 8.56,223.63 7.09,224.25 5.88,225.07 4.92,226.09 4.22,227.31 3.77,228.72 3.57,230.33"/>
    </edge>
    <edge id=":a2_w2" function="walkingarea">
        <lane id=":a2_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.63" width="4.00" shape="12.04,216.54 12.19,216.47 12.06,214.47 5.65,207.82 3.66,207.63 3.56,207.82 3.56,209.75 3.74,211.44 4.17,212.89 4.85,214.09 5.78,215.05 6.97,215.77 8.40,216.25 10.09,216.48"/>
    </edge>
    <edge id=":a3_0" function="internal">
        <lane id=":a3_0_0" index="0" disallow="pedestrian" speed="11.11" length="24.77" width="3.00" shape="-0.86,452.38 -1.41,445.72 -1.60,440.02 -1.42,434.32 -0.87,427.66"/>
    </edge>
    <edge id=":a3_1" function="internal">
        <lane id=":a3_1_0" index="0" disallow="pedestrian" speed="9.39" length="22.47" width="3.25" shape="-0.86,452.38 -0.59,446.04 1.67,441.63 5.92,439.17 12.15,438.65"/>
    </edge>
    <edge id=":a3_2" function="internal">
        <lane id=":a3_2_0" index="0" disallow="pedestrian" speed="8.29" length="13.06" width="3.00" shape="12.14,441.90 7.36,442.29 4.10,444.16 2.36,447.51 2.33,448.25"/>
    </edge>
    <edge id=":a3_3" function="internal">
        <lane id=":a3_3_0" index="0" disallow="pedestrian" speed="9.75" length="22.16" width="3.00" shape="12.14,441.90 5.96,440.68 1.73,437.90 -0.55,433.56 -0.87,427.66"/>
    </edge>
    <edge id=":a3_6" function="internal">
        <lane id=":a3_6_0" index="0" disallow="pedestrian" speed="8.29" length="4.08" width="3.00" shape="2.33,448.25 2.14,452.32"/>
    </edge>
    <edge id=":a3_4" function="internal">
        <lane id=":a3_4_0" index="0" disallow="pedestrian" speed="8.59" length="17.03" width="3.25" shape="2.14,427.72 2.39,432.24 4.14,435.57 7.39,437.71 12.15,438.65"/>
    </edge>
    <edge id=":a3_5" function="internal">
        <lane id=":a3_5_0" index="0" disallow="pedestrian" speed="11.11" length="24.65" width="3.00" shape="2.14,427.72 1.59,434.36 1.41,440.02 1.60,445.68 2.14,452.32"/>
    </edge>
    <edge id=":a3_c0" function="crossing" crossingEdges="a3_a4 a4_a3">
        <lane id=":a3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="3.44,450.19 -2.55,450.54" outlineShape="3.66,452.18 -2.53,452.54 -2.72,448.80 -2.74,448.55 3.86,448.16 3.74,448.56 3.56,450.25"/>
    </edge>
    <edge id=":a3_c1" function="crossing" crossingEdges="a3_b3 b3_a3">
        <lane id=":a3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="10.25,436.90 10.04,443.40" outlineShape="12.25,436.97 12.04,443.46 10.09,443.52 8.40,443.75 8.02,443.88 8.27,436.25 8.56,436.37 10.28,436.79"/>
    </edge>
    <edge id=":a3_c2" function="crossing" crossingEdges="a3_a2 a2_a3">
        <lane id=":a3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="-2.56,429.51 3.44,429.86" outlineShape="-2.54,427.50 3.66,427.87 3.57,429.67 3.77,431.28 3.96,431.89 -2.75,431.50 -2.72,431.24"/>
    </edge>
    <edge id=":a3_w0" function="walkingarea">
        <lane id=":a3_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.98" width="4.00" shape="-2.44,427.51 -4.37,427.51 -4.66,430.66 -4.88,433.54 -5.02,436.21 -5.09,438.77 -5.09,441.28 -5.02,443.83 -4.87,446.51 -4.65,449.38 -4.37,452.53 -4.37,452.53 -2.38,452.34 -2.43,452.54 -2.72,448.80 -2.99,445.79 -3.17,443.28 -3.26,441.07 -3.26,438.97 -3.17,436.77 -2.99,434.26 -2.72,431.24"/>
    </edge>
    <edge id=":a3_w1" function="walkingarea">
        <lane id=":a3_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.63" width="4.00" shape="3.56,452.18 3.66,452.37 5.65,452.18 12.06,445.53 12.19,443.53 12.04,443.46 10.09,443.52 8.40,443.75 6.97,444.23 5.78,444.95 4.85,445.91 4.17,447.11 3.74,448.56 3.56,450.25"/>
    </edge>
    <edge id=":a3_w2" function="walkingarea">
        <lane id=":a3_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.81" width="4.00" shape="12.25,436.97 12.10,437.01 12.22,435.02 5.64,427.87 3.65,427.67 3.56,427.86 3.57,429.67 3.77,431.28 4.22,432.69 4.92,433.91 5.88,434.93 7.09,435.75 8.56,436.37 10.28,436.79"/>
    </edge>
    <edge id=":a4_0" function="internal">
        <lane id=":a4_0_0" index="0" disallow="pedestrian" speed="9.32" length="22.55" width="3.00" shape="12.25,661.00 5.97,660.69 1.69,658.35 -0.58,653.95 -0.85,647.52"/>
    </edge>
    <edge id=":a4_1" function="internal">
        <lane id=":a4_1_0" index="0" disallow="pedestrian" speed="8.17" length="17.13" width="3.25" shape="2.15,647.58 2.37,652.44 4.11,655.75 7.38,657.52 12.19,657.74"/>
    </edge>
    <edge id=":a4_c0" function="crossing" crossingEdges="a4_b4 b4_a4">
        <lane id=":a4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="10.04,656.32 10.42,662.81" outlineShape="12.03,656.20 12.42,662.70 8.99,662.75 8.41,662.69 8.01,655.91 8.40,656.03 10.09,656.20"/>
    </edge>
    <edge id=":a4_w0" function="walkingarea">
        <lane id=":a4_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.06" width="4.00" shape="-2.37,647.57 -4.36,647.37 -4.52,651.36 -4.18,654.82 -3.33,657.77 -1.97,660.21 -0.11,662.12 2.26,663.52 5.13,664.41 8.51,664.78 12.40,664.63 12.21,662.64 12.42,662.70 8.99,662.75 6.01,662.42 3.48,661.64 1.39,660.40 -0.25,658.71 -1.44,656.56 -2.19,653.95 -2.49,650.89"/>
    </edge>
    <edge id=":a4_w1" function="walkingarea">
        <lane id=":a4_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.74" width="4.00" shape="12.03,656.20 12.23,656.11 12.03,654.12 5.66,647.73 3.67,647.54 3.57,649.67 3.75,651.36 4.17,652.80 4.85,653.98 5.78,654.92 6.97,655.60 8.40,656.03 10.09,656.20"/>
    </edge>
    <edge id=":b1_0" function="internal">
        <lane id=":b1_0_0" index="0" disallow="pedestrian" speed="8.89" length="17.25" width="3.25" shape="219.41,12.51 218.11,7.66 215.79,4.32 212.46,2.51 208.10,2.23"/>
    </edge>
    <edge id=":b1_1" function="internal">
        <lane id=":b1_1_0" index="0" disallow="pedestrian" speed="9.21" length="22.70" width="3.25" shape="219.41,12.51 219.43,6.05 221.58,1.65 225.88,-0.70 232.31,-1.00"/>
    </edge>
    <edge id=":b1_2" function="internal">
        <lane id=":b1_2_0" index="0" disallow="pedestrian" speed="8.10" length="13.08" width="3.00" shape="232.24,2.26 227.36,2.48 224.09,4.25 222.45,7.56 222.44,8.33"/>
    </edge>
    <edge id=":b1_3" function="internal">
        <lane id=":b1_3_0" index="0" disallow="pedestrian" speed="11.11" length="24.20" width="3.25" shape="232.24,2.26 225.67,1.71 220.17,1.51 214.67,1.69 208.10,2.23"/>
    </edge>
    <edge id=":b1_6" function="internal">
        <lane id=":b1_6_0" index="0" disallow="pedestrian" speed="8.10" length="4.10" width="3.00" shape="222.44,8.33 222.42,12.43"/>
    </edge>
    <edge id=":b1_4" function="internal">
        <lane id=":b1_4_0" index="0" disallow="pedestrian" speed="11.11" length="24.33" width="3.25" shape="208.03,-1.03 214.62,-1.57 220.17,-1.74 225.72,-1.55 232.31,-1.00"/>
    </edge>
    <edge id=":b1_5" function="internal">
        <lane id=":b1_5_0" index="0" disallow="pedestrian" speed="10.04" length="4.86" width="3.00" shape="208.03,-1.03 212.88,-0.69"/>
    </edge>
    <edge id=":b1_7" function="internal">
        <lane id=":b1_7_0" index="0" disallow="pedestrian" speed="10.04" length="17.36" width="3.00" shape="212.88,-0.69 213.56,-0.64 217.80,1.73 220.76,6.09 222.42,12.43"/>
    </edge>
    <edge id=":b1_c0" function="crossing" crossingEdges="b1_b2 b2_b1">
        <lane id=":b1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.01" width="4.00" shape="223.63,10.24 217.64,10.74" outlineShape="223.80,12.23 217.81,12.73 217.53,10.70 216.98,8.93 216.91,8.80 223.97,8.20 223.80,12.23 223.95,12.50 225.93,12.22 232.09,5.89 232.29,3.90 232.09,3.80 230.11,3.80 228.41,3.97 226.97,4.39 225.79,5.07 224.88,6.00 224.24,7.17 223.97,8.20"/>
    </edge>
    <edge id=":b1_c1" function="crossing" crossingEdges="b1_c1 c1_b1">
        <lane id=":b1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="230.48,-2.81 230.09,3.68" outlineShape="232.47,-2.69 232.09,3.80 230.11,3.80 228.41,3.97 228.07,4.07 228.48,-3.00 228.80,-2.97"/>
    </edge>
    <edge id=":b1_c2" function="crossing" crossingEdges="b1_a1 a1_b1">
        <lane id=":b1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="210.25,3.65 209.86,-2.84" outlineShape="208.25,3.77 207.87,-2.72 211.54,-3.00 211.86,-3.03 212.28,4.23 211.61,4.00 210.02,3.80"/>
    </edge>
    <edge id=":b1_w0" function="walkingarea">
        <lane id=":b1_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.10" width="4.00" shape="208.25,3.77 208.05,3.87 208.25,5.86 215.90,12.72 217.88,12.45 217.81,12.73 217.53,10.70 216.98,8.93 216.25,7.43 215.34,6.18 214.27,5.20 213.02,4.47 211.61,4.00 210.02,3.80"/>
    </edge>
    <edge id=":b1_w1" function="walkingarea">
        <lane id=":b1_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.45" width="4.00" shape="223.80,12.23 223.95,12.50 225.93,12.22 232.09,5.89 232.29,3.90 232.09,3.80 230.11,3.80 228.41,3.97 226.97,4.39 225.79,5.07 224.88,6.00 224.24,7.17 223.87,8.60 223.75,10.29"/>
    </edge>
    <edge id=":b1_w2" function="walkingarea">
        <lane id=":b1_w2_0" index="0" allow="pedestrian" speed="2.78" length="15.69" width="4.00" shape="232.47,-2.69 232.26,-2.63 232.46,-4.62 207.88,-4.66 208.08,-2.67 207.87,-2.72 211.54,-3.00 214.50,-3.26 216.97,-3.44 219.14,-3.52 221.20,-3.52 223.37,-3.42 225.84,-3.24 228.80,-2.97"/>
    </edge>
    <edge id=":b2_0" function="internal">
        <lane id=":b2_0_0" index="0" disallow="pedestrian" speed="9.09" length="17.50" width="3.00" shape="232.14,221.90 227.68,222.33 224.27,224.22 221.91,227.59 220.61,232.42"/>
    </edge>
    <edge id=":b2_1" function="internal">
        <lane id=":b2_1_0" index="0" disallow="pedestrian" speed="11.11" length="24.36" width="3.25" shape="232.14,221.90 225.54,221.55 219.98,221.44 214.42,221.56 207.81,221.90"/>
    </edge>
    <edge id=":b2_2" function="internal">
        <lane id=":b2_2_0" index="0" disallow="pedestrian" speed="9.62" length="22.22" width="3.00" shape="232.14,221.90 225.86,220.67 221.64,217.88 219.48,213.53 219.39,207.63"/>
    </edge>
    <edge id=":b2_3" function="internal">
        <lane id=":b2_3_0" index="0" disallow="pedestrian" speed="8.46" length="17.00" width="3.25" shape="222.40,207.72 222.48,212.24 224.13,215.57 227.35,217.70 232.16,218.65"/>
    </edge>
    <edge id=":b2_4" function="internal">
        <lane id=":b2_4_0" index="0" disallow="pedestrian" speed="11.11" length="24.77" width="3.00" shape="222.40,207.72 220.61,232.42"/>
    </edge>
    <edge id=":b2_5" function="internal">
        <lane id=":b2_5_0" index="0" disallow="pedestrian" speed="10.72" length="22.32" width="3.25" shape="222.40,207.72 220.79,213.63 217.82,217.96 213.49,220.72 207.81,221.90"/>
    </edge>
    <edge id=":b2_6" function="internal">
        <lane id=":b2_6_0" index="0" disallow="pedestrian" speed="9.57" length="17.54" width="3.00" shape="207.80,218.65 212.32,217.72 215.76,215.58 218.12,212.21 219.39,207.63"/>
    </edge>
    <edge id=":b2_7" function="internal">
        <lane id=":b2_7_0" index="0" disallow="pedestrian" speed="11.11" length="24.38" width="3.25" shape="207.80,218.65 214.41,218.30 219.98,218.18 225.54,218.30 232.16,218.65"/>
    </edge>
    <edge id=":b2_8" function="internal">
        <lane id=":b2_8_0" index="0" disallow="pedestrian" speed="9.32" length="22.60" width="3.00" shape="207.80,218.65 214.17,219.16 218.43,221.63 220.58,226.05 220.61,232.42"/>
    </edge>
    <edge id=":b2_9" function="internal">
        <lane id=":b2_9_0" index="0" disallow="pedestrian" speed="8.17" length="17.18" width="3.25" shape="217.59,232.33 217.56,227.51 215.92,224.16 212.67,222.29 207.81,221.90"/>
    </edge>
    <edge id=":b2_10" function="internal">
        <lane id=":b2_10_0" index="0" disallow="pedestrian" speed="11.11" length="24.77" width="3.00" shape="217.59,232.33 219.39,207.63"/>
    </edge>
    <edge id=":b2_11" function="internal">
        <lane id=":b2_11_0" index="0" disallow="pedestrian" speed="10.20" length="22.40" width="3.25" shape="217.59,232.33 219.26,226.05 222.24,221.68 226.54,219.21 232.16,218.65"/>
    </edge>
    <edge id=":b2_c0" function="crossing" crossingEdges="b2_c2 c2_b2">
        <lane id=":b2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="230.26,216.90 230.05,223.40" outlineShape="232.26,216.97 232.05,223.47 230.22,223.53 228.58,223.79 228.03,223.98 228.28,216.26 228.54,216.37 230.27,216.79"/>
    </edge>
    <edge id=":b2_c1" function="crossing" crossingEdges="b2_b1 b1_b2">
        <lane id=":b2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.01" width="4.00" shape="217.62,209.40 223.61,209.90" outlineShape="217.79,207.41 223.78,207.91 223.76,209.72 223.89,211.31 224.07,211.95 216.80,211.34 216.96,211.02 217.53,209.33"/>
    </edge>
    <edge id=":b2_c2" function="crossing" crossingEdges="b2_a2 a2_b2">
        <lane id=":b2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="209.91,223.40 209.69,216.90" outlineShape="207.91,223.47 207.69,216.97 209.59,216.80 211.29,216.36 211.67,216.20 211.92,223.86 207.91,223.47 207.76,223.54 207.88,225.53 214.08,232.12 216.06,232.40 216.21,232.14 216.26,230.20 216.14,228.52 215.76,227.09 215.12,225.89 214.21,224.93 213.03,224.22 211.92,223.86"/>
    </edge>
    <edge id=":b2_c3" function="crossing" crossingEdges="b2_b3 b3_b2">
        <lane id=":b2_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.01" width="4.00" shape="222.37,230.65 216.38,230.14" outlineShape="222.20,232.64 216.21,232.14 216.26,230.20 216.14,228.52 216.03,228.11 223.12,228.70 223.05,228.85 222.48,230.61"/>
    </edge>
    <edge id=":b2_w0" function="walkingarea">
        <lane id=":b2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.32" width="4.00" shape="222.20,232.64 222.13,232.35 224.11,232.63 232.07,225.53 232.20,223.53 232.05,223.47 230.22,223.53 228.58,223.79 227.11,224.30 225.83,225.06 224.72,226.07 223.80,227.33 223.05,228.85 222.48,230.61"/>
    </edge>
    <edge id=":b2_w1" function="walkingarea">
        <lane id=":b2_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.71" width="4.00" shape="232.26,216.97 232.11,217.01 232.23,215.02 225.91,207.93 223.93,207.65 223.78,207.91 223.76,209.72 223.89,211.31 224.29,212.72 224.95,213.92 225.88,214.93 227.08,215.75 228.54,216.37 230.27,216.79"/>
    </edge>
    <edge id=":b2_w2" function="walkingarea">
        <lane id=":b2_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.51" width="4.00" shape="217.79,207.41 217.86,207.70 215.88,207.42 207.72,215.02 207.85,217.02 207.69,216.97 209.59,216.80 211.29,216.36 212.80,215.71 214.13,214.86 215.26,213.79 216.20,212.51 216.96,211.02 217.53,209.33"/>
    </edge>
    <edge id=":b2_w3" function="walkingarea">
        <lane id=":b2_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.55" width="4.00" shape="207.91,223.47 207.76,223.54 207.88,225.53 214.08,232.12 216.06,232.40 216.21,232.14 216.26,230.20 216.14,228.52 215.76,227.09 215.12,225.89 214.21,224.93 213.03,224.22 211.59,223.75 209.88,223.52"/>
    </edge>
    <edge id=":b3_0" function="internal">
        <lane id=":b3_0_0" index="0" disallow="pedestrian" speed="9.55" length="17.54" width="3.25" shape="219.39,452.37 218.12,447.79 215.76,444.42 212.32,442.28 207.80,441.35"/>
    </edge>
    <edge id=":b3_1" function="internal">
        <lane id=":b3_1_0" index="0" disallow="pedestrian" speed="11.11" length="24.77" width="3.00" shape="219.39,452.37 217.59,427.67"/>
    </edge>
    <edge id=":b3_2" function="internal">
        <lane id=":b3_2_0" index="0" disallow="pedestrian" speed="9.61" length="22.22" width="3.25" shape="219.39,452.37 219.48,446.47 221.64,442.12 225.86,439.33 232.14,438.10"/>
    </edge>
    <edge id=":b3_3" function="internal">
        <lane id=":b3_3_0" index="0" disallow="pedestrian" speed="8.48" length="12.90" width="3.00" shape="232.16,441.35 227.35,442.30 224.13,444.43 222.48,447.76 222.47,448.18"/>
    </edge>
    <edge id=":b3_4" function="internal">
        <lane id=":b3_4_0" index="0" disallow="pedestrian" speed="11.11" length="24.38" width="3.25" shape="232.16,441.35 225.54,441.70 219.98,441.82 214.41,441.70 207.80,441.35"/>
    </edge>
    <edge id=":b3_5" function="internal">
        <lane id=":b3_5_0" index="0" disallow="pedestrian" speed="10.22" length="4.85" width="3.00" shape="232.16,441.35 227.33,440.87"/>
    </edge>
    <edge id=":b3_12" function="internal">
        <lane id=":b3_12_0" index="0" disallow="pedestrian" speed="8.48" length="4.10" width="3.00" shape="222.47,448.18 222.40,452.28"/>
    </edge>
    <edge id=":b3_13" function="internal">
        <lane id=":b3_13_0" index="0" disallow="pedestrian" speed="10.22" length="17.55" width="3.00" shape="227.33,440.87 226.54,440.79 222.24,438.32 219.26,433.95 217.59,427.67"/>
    </edge>
    <edge id=":b3_6" function="internal">
        <lane id=":b3_6_0" index="0" disallow="pedestrian" speed="9.07" length="17.50" width="3.25" shape="220.61,427.58 221.91,432.41 224.27,435.78 227.68,437.67 232.14,438.10"/>
    </edge>
    <edge id=":b3_7" function="internal">
        <lane id=":b3_7_0" index="0" disallow="pedestrian" speed="11.11" length="24.77" width="3.00" shape="220.61,427.58 222.40,452.28"/>
    </edge>
    <edge id=":b3_8" function="internal">
        <lane id=":b3_8_0" index="0" disallow="pedestrian" speed="9.30" length="22.60" width="3.25" shape="220.61,427.58 220.58,433.95 218.43,438.37 214.17,440.84 207.80,441.35"/>
    </edge>
    <edge id=":b3_9" function="internal">
        <lane id=":b3_9_0" index="0" disallow="pedestrian" speed="8.19" length="13.08" width="3.00" shape="207.81,438.10 212.67,437.71 215.92,435.84 217.56,432.49 217.57,431.76"/>
    </edge>
    <edge id=":b3_10" function="internal">
        <lane id=":b3_10_0" index="0" disallow="pedestrian" speed="11.11" length="24.36" width="3.25" shape="207.81,438.10 214.42,438.44 219.98,438.56 225.54,438.45 232.14,438.10"/>
    </edge>
    <edge id=":b3_11" function="internal">
        <lane id=":b3_11_0" index="0" disallow="pedestrian" speed="10.74" length="4.85" width="3.00" shape="207.81,438.10 212.56,439.08"/>
    </edge>
    <edge id=":b3_14" function="internal">
        <lane id=":b3_14_0" index="0" disallow="pedestrian" speed="8.19" length="4.10" width="3.00" shape="217.57,431.76 217.59,427.67"/>
    </edge>
    <edge id=":b3_15" function="internal">
        <lane id=":b3_15_0" index="0" disallow="pedestrian" speed="10.74" length="17.47" width="3.00" shape="212.56,439.08 213.49,439.28 217.82,442.04 220.79,446.37 222.40,452.28"/>
    </edge>
    <edge id=":b3_c0" function="crossing" crossingEdges="b3_b4 b4_b3">
        <lane id=":b3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.01" width="4.00" shape="223.61,450.10 217.62,450.60" outlineShape="223.78,452.09 217.79,452.59 217.53,450.67 216.96,448.98 216.80,448.66 224.07,448.05 223.89,448.69 223.76,450.28"/>
    </edge>
    <edge id=":b3_c1" function="crossing" crossingEdges="b3_c3 c3_b3">
        <lane id=":b3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="230.05,436.60 230.26,443.10" outlineShape="232.05,436.53 232.26,443.03 230.27,443.21 228.54,443.63 228.28,443.74 228.03,436.02 232.05,436.53 232.20,436.47 232.07,434.47 224.11,427.37 222.13,427.65 222.20,427.36 222.48,429.39 223.05,431.15 223.80,432.67 224.72,433.93 225.83,434.94 227.11,435.70 228.03,436.02"/>
    </edge>
    <edge id=":b3_c2" function="crossing" crossingEdges="b3_b2 b2_b3">
        <lane id=":b3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.01" width="4.00" shape="216.38,429.86 222.37,429.35" outlineShape="216.21,427.86 222.20,427.36 222.48,429.39 223.05,431.15 223.12,431.30 216.03,431.89 216.14,431.48 216.26,429.80"/>
    </edge>
    <edge id=":b3_c3" function="crossing" crossingEdges="b3_a3 a3_b3">
        <lane id=":b3_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="209.69,443.10 209.91,436.60" outlineShape="207.69,443.03 207.91,436.53 209.88,436.48 211.59,436.25 211.92,436.14 211.67,443.80 211.29,443.64 209.59,443.20"/>
    </edge>
    <edge id=":b3_w0" function="walkingarea">
        <lane id=":b3_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.51" width="4.00" shape="207.69,443.03 207.85,442.98 207.72,444.98 215.88,452.58 217.86,452.30 217.79,452.59 217.53,450.67 216.96,448.98 216.20,447.49 215.26,446.21 214.13,445.14 212.80,444.29 211.29,443.64 209.59,443.20"/>
    </edge>
    <edge id=":b3_w1" function="walkingarea">
        <lane id=":b3_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.71" width="4.00" shape="223.78,452.09 223.93,452.35 225.91,452.07 232.23,444.98 232.11,442.99 232.26,443.03 230.27,443.21 228.54,443.63 227.08,444.25 225.88,445.07 224.95,446.08 224.29,447.28 223.89,448.69 223.76,450.28"/>
    </edge>
    <edge id=":b3_w2" function="walkingarea">
        <lane id=":b3_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.32" width="4.00" shape="232.05,436.53 232.20,436.47 232.07,434.47 224.11,427.37 222.13,427.65 222.20,427.36 222.48,429.39 223.05,431.15 223.80,432.67 224.72,433.93 225.83,434.94 227.11,435.70 228.58,436.21 230.22,436.47"/>
    </edge>
    <edge id=":b3_w3" function="walkingarea">
        <lane id=":b3_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.55" width="4.00" shape="216.21,427.86 216.06,427.60 214.08,427.88 207.88,434.47 207.76,436.46 207.91,436.53 209.88,436.48 211.59,436.25 213.03,435.78 214.21,435.07 215.12,434.11 215.76,432.91 216.14,431.48 216.26,429.80"/>
    </edge>
    <edge id=":b4_0" function="internal">
        <lane id=":b4_0_0" index="0" disallow="pedestrian" speed="11.11" length="24.33" width="3.25" shape="232.31,661.00 225.72,661.55 220.17,661.74 214.62,661.57 208.03,661.03"/>
    </edge>
    <edge id=":b4_1" function="internal">
        <lane id=":b4_1_0" index="0" disallow="pedestrian" speed="9.23" length="5.69" width="3.00" shape="232.31,661.00 226.62,660.74"/>
    </edge>
    <edge id=":b4_6" function="internal">
        <lane id=":b4_6_0" index="0" disallow="pedestrian" speed="9.23" length="17.01" width="3.00" shape="226.62,660.74 225.88,660.70 221.58,658.35 219.43,653.95 219.41,647.49"/>
    </edge>
    <edge id=":b4_2" function="internal">
        <lane id=":b4_2_0" index="0" disallow="pedestrian" speed="8.08" length="17.17" width="3.25" shape="222.42,647.57 222.45,652.44 224.09,655.75 227.36,657.52 232.24,657.74"/>
    </edge>
    <edge id=":b4_3" function="internal">
        <lane id=":b4_3_0" index="0" disallow="pedestrian" speed="10.03" length="22.22" width="3.25" shape="222.42,647.57 220.76,653.91 217.80,658.27 213.56,660.64 208.03,661.03"/>
    </edge>
    <edge id=":b4_4" function="internal">
        <lane id=":b4_4_0" index="0" disallow="pedestrian" speed="8.91" length="13.27" width="3.00" shape="208.10,657.77 212.46,657.49 215.79,655.68 218.11,652.34 218.38,651.33"/>
    </edge>
    <edge id=":b4_5" function="internal">
        <lane id=":b4_5_0" index="0" disallow="pedestrian" speed="11.11" length="24.20" width="3.25" shape="208.10,657.77 214.67,658.31 220.17,658.49 225.67,658.29 232.24,657.74"/>
    </edge>
    <edge id=":b4_7" function="internal">
        <lane id=":b4_7_0" index="0" disallow="pedestrian" speed="8.91" length="3.98" width="3.00" shape="218.38,651.33 219.41,647.49"/>
    </edge>
    <edge id=":b4_c0" function="crossing" crossingEdges="b4_c4 c4_b4">
        <lane id=":b4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="230.09,656.32 230.48,662.81" outlineShape="232.09,656.20 232.47,662.69 228.80,662.97 228.48,663.00 228.07,655.93 228.41,656.03 230.11,656.20"/>
    </edge>
    <edge id=":b4_c1" function="crossing" crossingEdges="b4_b3 b3_b4">
        <lane id=":b4_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.01" width="4.00" shape="217.64,649.26 223.63,649.76" outlineShape="217.81,647.27 223.90,647.78 223.75,649.71 223.87,651.40 223.97,651.80 216.91,651.20 216.98,651.07 217.53,649.30"/>
    </edge>
    <edge id=":b4_c2" function="crossing" crossingEdges="b4_a4 a4_b4">
        <lane id=":b4_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="209.86,662.84 210.25,656.35" outlineShape="207.87,662.72 208.25,656.23 210.02,656.20 211.61,656.00 212.28,655.77 211.86,663.03 211.54,663.00"/>
    </edge>
    <edge id=":b4_w0" function="walkingarea">
        <lane id=":b4_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.69" width="4.00" shape="207.87,662.72 208.08,662.67 207.88,664.66 232.46,664.62 232.26,662.63 232.47,662.69 228.80,662.97 225.84,663.24 223.37,663.42 221.20,663.52 219.14,663.52 216.97,663.44 214.50,663.26 211.54,663.00"/>
    </edge>
    <edge id=":b4_w1" function="walkingarea">
        <lane id=":b4_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.45" width="4.00" shape="232.09,656.20 232.29,656.10 232.09,654.11 225.93,647.78 223.95,647.50 223.80,647.77 223.75,649.71 223.87,651.40 224.24,652.83 224.88,654.00 225.79,654.93 226.97,655.61 228.41,656.03 230.11,656.20"/>
    </edge>
    <edge id=":b4_w2" function="walkingarea">
        <lane id=":b4_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.10" width="4.00" shape="217.81,647.27 217.88,647.55 215.90,647.28 208.25,654.14 208.05,656.13 208.25,656.23 210.02,656.20 211.61,656.00 213.02,655.53 214.27,654.80 215.34,653.82 216.25,652.57 216.98,651.07 217.53,649.30"/>
    </edge>
    <edge id=":c1_0" function="internal">
        <lane id=":c1_0_0" index="0" disallow="pedestrian" speed="8.91" length="13.27" width="3.00" shape="451.90,2.23 447.54,2.51 444.21,4.32 441.89,7.66 441.62,8.67"/>
    </edge>
    <edge id=":c1_1" function="internal">
        <lane id=":c1_1_0" index="0" disallow="pedestrian" speed="11.11" length="24.20" width="3.25" shape="451.90,2.23 445.33,1.69 439.83,1.51 434.33,1.71 427.76,2.26"/>
    </edge>
    <edge id=":c1_6" function="internal">
        <lane id=":c1_6_0" index="0" disallow="pedestrian" speed="8.91" length="3.98" width="3.00" shape="441.62,8.67 440.59,12.51"/>
    </edge>
    <edge id=":c1_2" function="internal">
        <lane id=":c1_2_0" index="0" disallow="pedestrian" speed="11.11" length="24.33" width="3.25" shape="427.69,-1.00 434.28,-1.55 439.83,-1.74 445.38,-1.57 451.97,-1.03"/>
    </edge>
    <edge id=":c1_3" function="internal">
        <lane id=":c1_3_0" index="0" disallow="pedestrian" speed="9.23" length="5.69" width="3.00" shape="427.69,-1.00 433.38,-0.74"/>
    </edge>
    <edge id=":c1_7" function="internal">
        <lane id=":c1_7_0" index="0" disallow="pedestrian" speed="9.23" length="17.01" width="3.00" shape="433.38,-0.74 434.12,-0.70 438.42,1.65 440.57,6.05 440.59,12.51"/>
    </edge>
    <edge id=":c1_4" function="internal">
        <lane id=":c1_4_0" index="0" disallow="pedestrian" speed="8.08" length="17.17" width="3.25" shape="437.58,12.43 437.55,7.56 435.91,4.25 432.64,2.48 427.76,2.26"/>
    </edge>
    <edge id=":c1_5" function="internal">
        <lane id=":c1_5_0" index="0" disallow="pedestrian" speed="10.03" length="22.22" width="3.25" shape="437.58,12.43 439.24,6.09 442.20,1.73 446.44,-0.64 451.97,-1.03"/>
    </edge>
    <edge id=":c1_c0" function="crossing" crossingEdges="c1_d1 d1_c1">
        <lane id=":c1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="450.14,-2.84 449.75,3.65" outlineShape="452.13,-2.72 451.75,3.77 449.98,3.80 448.39,4.00 447.72,4.23 448.14,-3.03 448.46,-3.00"/>
    </edge>
    <edge id=":c1_c1" function="crossing" crossingEdges="c1_b1 b1_c1">
        <lane id=":c1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="429.91,3.68 429.52,-2.81" outlineShape="427.91,3.80 427.53,-2.69 431.20,-2.97 431.52,-3.00 431.93,4.07 431.59,3.97 429.89,3.80"/>
    </edge>
    <edge id=":c1_c2" function="crossing" crossingEdges="c1_c2 c2_c1">
        <lane id=":c1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.01" width="4.00" shape="442.36,10.74 436.37,10.24" outlineShape="442.19,12.73 436.20,12.23 436.25,10.29 436.13,8.60 436.03,8.20 443.09,8.80 443.02,8.93 442.47,10.70"/>
    </edge>
    <edge id=":c1_w0" function="walkingarea">
        <lane id=":c1_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.10" width="4.00" shape="442.19,12.73 442.12,12.45 444.10,12.72 451.75,5.86 451.95,3.87 451.75,3.77 449.98,3.80 448.39,4.00 446.98,4.47 445.73,5.20 444.66,6.18 443.75,7.43 443.02,8.93 442.47,10.70"/>
    </edge>
    <edge id=":c1_w1" function="walkingarea">
        <lane id=":c1_w1_0" index="0" allow="pedestrian" speed="2.78" length="15.69" width="4.00" shape="452.13,-2.72 451.92,-2.67 452.12,-4.66 427.54,-4.62 427.74,-2.63 427.53,-2.69 431.20,-2.97 434.16,-3.24 436.63,-3.42 438.80,-3.52 440.86,-3.52 443.03,-3.44 445.50,-3.26 448.46,-3.00"/>
    </edge>
    <edge id=":c1_w2" function="walkingarea">
        <lane id=":c1_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.45" width="4.00" shape="427.91,3.80 427.71,3.90 427.91,5.89 434.07,12.22 436.05,12.50 436.20,12.23 436.25,10.29 436.13,8.60 435.76,7.17 435.12,6.00 434.21,5.07 433.03,4.39 431.59,3.97 429.89,3.80"/>
    </edge>
    <edge id=":c2_0" function="internal">
        <lane id=":c2_0_0" index="0" disallow="pedestrian" speed="9.55" length="17.54" width="3.25" shape="439.39,232.37 438.12,227.79 435.76,224.42 432.32,222.28 427.80,221.35"/>
    </edge>
    <edge id=":c2_1" function="internal">
        <lane id=":c2_1_0" index="0" disallow="pedestrian" speed="11.11" length="24.77" width="3.00" shape="439.39,232.37 437.59,207.67"/>
    </edge>
    <edge id=":c2_2" function="internal">
        <lane id=":c2_2_0" index="0" disallow="pedestrian" speed="9.61" length="22.22" width="3.25" shape="439.39,232.37 439.48,226.47 441.64,222.12 445.86,219.33 452.14,218.10"/>
    </edge>
    <edge id=":c2_3" function="internal">
        <lane id=":c2_3_0" index="0" disallow="pedestrian" speed="8.48" length="12.90" width="3.00" shape="452.16,221.35 447.35,222.30 444.13,224.43 442.48,227.76 442.47,228.18"/>
    </edge>
    <edge id=":c2_4" function="internal">
        <lane id=":c2_4_0" index="0" disallow="pedestrian" speed="11.11" length="24.38" width="3.25" shape="452.16,221.35 445.54,221.70 439.98,221.82 434.41,221.70 427.80,221.35"/>
    </edge>
    <edge id=":c2_5" function="internal">
        <lane id=":c2_5_0" index="0" disallow="pedestrian" speed="10.22" length="4.85" width="3.00" shape="452.16,221.35 447.33,220.87"/>
    </edge>
    <edge id=":c2_12" function="internal">
        <lane id=":c2_12_0" index="0" disallow="pedestrian" speed="8.48" length="4.10" width="3.00" shape="442.47,228.18 442.40,232.28"/>
    </edge>
    <edge id=":c2_13" function="internal">
        <lane id=":c2_13_0" index="0" disallow="pedestrian" speed="10.22" length="17.55" width="3.00" shape="447.33,220.87 446.54,220.79 442.24,218.32 439.26,213.95 437.59,207.67"/>
    </edge>
    <edge id=":c2_6" function="internal">
        <lane id=":c2_6_0" index="0" disallow="pedestrian" speed="9.07" length="17.50" width="3.25" shape="440.61,207.58 441.91,212.41 444.27,215.78 447.68,217.67 452.14,218.10"/>
    </edge>
    <edge id=":c2_7" function="internal">
        <lane id=":c2_7_0" index="0" disallow="pedestrian" speed="11.11" length="24.77" width="3.00" shape="440.61,207.58 442.40,232.28"/>
    </edge>
    <edge id=":c2_8" function="internal">
        <lane id=":c2_8_0" index="0" disallow="pedestrian" speed="9.30" length="22.60" width="3.25" shape="440.61,207.58 440.58,213.95 438.43,218.37 434.17,220.84 427.80,221.35"/>
    </edge>
    <edge id=":c2_9" function="internal">
        <lane id=":c2_9_0" index="0" disallow="pedestrian" speed="8.19" length="13.08" width="3.00" shape="427.81,218.10 432.67,217.71 435.92,215.84 437.56,212.49 437.57,211.76"/>
    </edge>
    <edge id=":c2_10" function="internal">
        <lane id=":c2_10_0" index="0" disallow="pedestrian" speed="11.11" length="24.36" width="3.25" shape="427.81,218.10 434.42,218.44 439.98,218.56 445.54,218.45 452.14,218.10"/>
    </edge>
    <edge id=":c2_11" function="internal">
        <lane id=":c2_11_0" index="0" disallow="pedestrian" speed="10.74" length="4.85" width="3.00" shape="427.81,218.10 432.56,219.08"/>
    </edge>
    <edge id=":c2_14" function="internal">
        <lane id=":c2_14_0" index="0" disallow="pedestrian" speed="8.19" length="4.10" width="3.00" shape="437.57,211.76 437.59,207.67"/>
    </edge>
    <edge id=":c2_15" function="internal">
        <lane id=":c2_15_0" index="0" disallow="pedestrian" speed="10.74" length="17.47" width="3.00" shape="432.56,219.08 433.49,219.28 437.82,222.04 440.79,226.37 442.40,232.28"/>
    </edge>
    <edge id=":c2_c0" function="crossing" crossingEdges="c2_c3 c3_c2">
        <lane id=":c2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.01" width="4.00" shape="443.61,230.10 437.62,230.60" outlineShape="443.88,232.08 437.69,232.60 437.53,230.67 436.96,228.98 436.80,228.66 444.07,228.05 443.78,232.09 443.93,232.35 445.91,232.07 452.23,224.98 452.11,222.99 452.26,223.03 450.27,223.21 448.54,223.63 447.08,224.25 445.88,225.07 444.95,226.08 444.29,227.28 444.07,228.05"/>
    </edge>
    <edge id=":c2_c1" function="crossing" crossingEdges="c2_d2 d2_c2">
        <lane id=":c2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="450.05,216.60 450.26,223.10" outlineShape="452.05,216.53 452.26,223.03 450.27,223.21 448.54,223.63 448.28,223.74 448.03,216.02 448.58,216.21 450.22,216.47"/>
    </edge>
    <edge id=":c2_c2" function="crossing" crossingEdges="c2_c1 c1_c2">
        <lane id=":c2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.01" width="4.00" shape="436.38,209.86 442.37,209.35" outlineShape="436.11,207.87 442.30,207.35 442.48,209.39 443.05,211.15 443.12,211.30 436.03,211.89 436.21,207.86 436.06,207.60 434.08,207.88 427.88,214.47 427.76,216.46 427.91,216.53 429.88,216.48 431.59,216.25 433.03,215.78 434.21,215.07 435.12,214.11 435.76,212.91 436.03,211.89"/>
    </edge>
    <edge id=":c2_c3" function="crossing" crossingEdges="c2_b2 b2_c2">
        <lane id=":c2_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="429.69,223.10 429.91,216.60" outlineShape="427.69,223.13 427.91,216.43 429.88,216.48 431.59,216.25 431.92,216.14 431.67,223.80 431.29,223.64 429.59,223.20"/>
    </edge>
    <edge id=":c2_w0" function="walkingarea">
        <lane id=":c2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.51" width="4.00" shape="427.69,223.03 427.85,222.98 427.72,224.98 435.88,232.58 437.86,232.30 437.79,232.59 437.53,230.67 436.96,228.98 436.20,227.49 435.26,226.21 434.13,225.14 432.80,224.29 431.29,223.64 429.59,223.20"/>
    </edge>
    <edge id=":c2_w1" function="walkingarea">
        <lane id=":c2_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.71" width="4.00" shape="443.78,232.09 443.93,232.35 445.91,232.07 452.23,224.98 452.11,222.99 452.26,223.03 450.27,223.21 448.54,223.63 447.08,224.25 445.88,225.07 444.95,226.08 444.29,227.28 443.89,228.69 443.76,230.28"/>
    </edge>
    <edge id=":c2_w2" function="walkingarea">
        <lane id=":c2_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.32" width="4.00" shape="452.05,216.53 452.20,216.47 452.07,214.47 444.11,207.37 442.13,207.65 442.20,207.36 442.48,209.39 443.05,211.15 443.80,212.67 444.72,213.93 445.83,214.94 447.11,215.70 448.58,216.21 450.22,216.47"/>
    </edge>
    <edge id=":c2_w3" function="walkingarea">
        <lane id=":c2_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.55" width="4.00" shape="436.21,207.86 436.06,207.60 434.08,207.88 427.88,214.47 427.76,216.46 427.91,216.53 429.88,216.48 431.59,216.25 433.03,215.78 434.21,215.07 435.12,214.11 435.76,212.91 436.14,211.48 436.26,209.80"/>
    </edge>
    <edge id=":c3_0" function="internal">
        <lane id=":c3_0_0" index="0" disallow="pedestrian" speed="9.09" length="17.50" width="3.00" shape="452.14,441.90 447.68,442.33 444.27,444.22 441.91,447.59 440.61,452.42"/>
    </edge>
    <edge id=":c3_1" function="internal">
        <lane id=":c3_1_0" index="0" disallow="pedestrian" speed="11.11" length="24.36" width="3.25" shape="452.14,441.90 445.54,441.55 439.98,441.44 434.42,441.56 427.81,441.90"/>
    </edge>
    <edge id=":c3_2" function="internal">
        <lane id=":c3_2_0" index="0" disallow="pedestrian" speed="9.62" length="22.22" width="3.00" shape="452.14,441.90 445.86,440.67 441.64,437.88 439.48,433.53 439.39,427.63"/>
    </edge>
    <edge id=":c3_3" function="internal">
        <lane id=":c3_3_0" index="0" disallow="pedestrian" speed="8.46" length="17.00" width="3.25" shape="442.40,427.72 442.48,432.24 444.13,435.57 447.35,437.70 452.16,438.65"/>
    </edge>
    <edge id=":c3_4" function="internal">
        <lane id=":c3_4_0" index="0" disallow="pedestrian" speed="11.11" length="24.77" width="3.00" shape="442.40,427.72 440.61,452.42"/>
    </edge>
    <edge id=":c3_5" function="internal">
        <lane id=":c3_5_0" index="0" disallow="pedestrian" speed="10.72" length="22.32" width="3.25" shape="442.40,427.72 440.79,433.63 437.82,437.96 433.49,440.72 427.81,441.90"/>
    </edge>
    <edge id=":c3_6" function="internal">
        <lane id=":c3_6_0" index="0" disallow="pedestrian" speed="9.57" length="17.54" width="3.00" shape="427.80,438.65 432.32,437.72 435.76,435.58 438.12,432.21 439.39,427.63"/>
    </edge>
    <edge id=":c3_7" function="internal">
        <lane id=":c3_7_0" index="0" disallow="pedestrian" speed="11.11" length="24.38" width="3.25" shape="427.80,438.65 434.41,438.30 439.98,438.18 445.54,438.30 452.16,438.65"/>
    </edge>
    <edge id=":c3_8" function="internal">
        <lane id=":c3_8_0" index="0" disallow="pedestrian" speed="9.32" length="22.60" width="3.00" shape="427.80,438.65 434.17,439.16 438.43,441.63 440.58,446.05 440.61,452.42"/>
    </edge>
    <edge id=":c3_9" function="internal">
        <lane id=":c3_9_0" index="0" disallow="pedestrian" speed="8.17" length="17.18" width="3.25" shape="437.59,452.33 437.56,447.51 435.92,444.16 432.67,442.29 427.81,441.90"/>
    </edge>
    <edge id=":c3_10" function="internal">
        <lane id=":c3_10_0" index="0" disallow="pedestrian" speed="11.11" length="24.77" width="3.00" shape="437.59,452.33 439.39,427.63"/>
    </edge>
    <edge id=":c3_11" function="internal">
        <lane id=":c3_11_0" index="0" disallow="pedestrian" speed="10.20" length="22.40" width="3.25" shape="437.59,452.33 439.26,446.05 442.24,441.68 446.54,439.21 452.16,438.65"/>
    </edge>
    <edge id=":c3_c0" function="crossing" crossingEdges="c3_d3 d3_c3">
        <lane id=":c3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="450.26,436.90 450.05,443.40" outlineShape="452.26,436.87 452.04,443.57 450.22,443.53 448.58,443.79 448.03,443.98 448.28,436.26 448.54,436.37 450.27,436.79"/>
    </edge>
    <edge id=":c3_c1" function="crossing" crossingEdges="c3_c2 c2_c3">
        <lane id=":c3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.01" width="4.00" shape="437.62,429.40 443.61,429.90" outlineShape="437.79,427.41 443.78,427.91 443.76,429.72 443.89,431.31 444.07,431.95 436.80,431.34 436.96,431.02 437.53,429.33"/>
    </edge>
    <edge id=":c3_c2" function="crossing" crossingEdges="c3_b3 b3_c3">
        <lane id=":c3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="429.91,443.40 429.69,436.90" outlineShape="427.91,443.47 427.69,436.97 429.59,436.80 431.29,436.36 431.67,436.20 431.92,443.86 431.59,443.75 429.88,443.52"/>
    </edge>
    <edge id=":c3_c3" function="crossing" crossingEdges="c3_c4 c4_c3">
        <lane id=":c3_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.01" width="4.00" shape="442.37,450.65 436.38,450.14" outlineShape="442.20,452.64 436.21,452.14 436.26,450.20 436.14,448.52 436.03,448.11 443.12,448.70 443.05,448.85 442.48,450.61"/>
    </edge>
    <edge id=":c3_w0" function="walkingarea">
        <lane id=":c3_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.32" width="4.00" shape="442.20,452.64 442.13,452.35 444.11,452.63 452.07,445.53 452.20,443.53 452.05,443.47 450.22,443.53 448.58,443.79 447.11,444.30 445.83,445.06 444.72,446.07 443.80,447.33 443.05,448.85 442.48,450.61"/>
    </edge>
    <edge id=":c3_w1" function="walkingarea">
        <lane id=":c3_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.71" width="4.00" shape="452.26,436.97 452.11,437.01 452.23,435.02 445.91,427.93 443.93,427.65 443.78,427.91 443.76,429.72 443.89,431.31 444.29,432.72 444.95,433.92 445.88,434.93 447.08,435.75 448.54,436.37 450.27,436.79"/>
    </edge>
    <edge id=":c3_w2" function="walkingarea">
        <lane id=":c3_w2_0" index="0" allow="pedestrian" speed="2.78" length="8.51" width="4.00" shape="437.79,427.41 437.86,427.70 435.88,427.42 427.72,435.02 427.85,437.02 427.69,436.97 429.59,436.80 431.29,436.36 432.80,435.71 434.13,434.86 435.26,433.79 436.20,432.51 436.96,431.02 437.53,429.33"/>
    </edge>
    <edge id=":c3_w3" function="walkingarea">
        <lane id=":c3_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.55" width="4.00" shape="427.91,443.47 427.76,443.54 427.88,445.53 434.08,452.12 436.06,452.40 436.21,452.14 436.26,450.20 436.14,448.52 435.76,447.09 435.12,445.89 434.21,444.93 433.03,444.22 431.59,443.75 429.88,443.52"/>
    </edge>
    <edge id=":c4_0" function="internal">
        <lane id=":c4_0_0" index="0" disallow="pedestrian" speed="11.11" length="24.33" width="3.25" shape="451.97,661.03 445.38,661.57 439.83,661.74 434.28,661.55 427.69,661.00"/>
    </edge>
    <edge id=":c4_1" function="internal">
        <lane id=":c4_1_0" index="0" disallow="pedestrian" speed="10.04" length="4.86" width="3.00" shape="451.97,661.03 447.12,660.69"/>
    </edge>
    <edge id=":c4_6" function="internal">
        <lane id=":c4_6_0" index="0" disallow="pedestrian" speed="10.04" length="17.36" width="3.00" shape="447.12,660.69 446.44,660.64 442.20,658.27 439.24,653.91 437.58,647.57"/>
    </edge>
    <edge id=":c4_2" function="internal">
        <lane id=":c4_2_0" index="0" disallow="pedestrian" speed="8.89" length="17.25" width="3.25" shape="440.59,647.49 441.89,652.34 444.21,655.68 447.54,657.49 451.90,657.77"/>
    </edge>
    <edge id=":c4_3" function="internal">
        <lane id=":c4_3_0" index="0" disallow="pedestrian" speed="9.21" length="22.70" width="3.25" shape="440.59,647.49 440.57,653.95 438.42,658.35 434.12,660.70 427.69,661.00"/>
    </edge>
    <edge id=":c4_4" function="internal">
        <lane id=":c4_4_0" index="0" disallow="pedestrian" speed="8.10" length="13.08" width="3.00" shape="427.76,657.74 432.64,657.52 435.91,655.75 437.55,652.44 437.56,651.67"/>
    </edge>
    <edge id=":c4_5" function="internal">
        <lane id=":c4_5_0" index="0" disallow="pedestrian" speed="11.11" length="24.20" width="3.25" shape="427.76,657.74 434.33,658.29 439.83,658.49 445.33,658.31 451.90,657.77"/>
    </edge>
    <edge id=":c4_7" function="internal">
        <lane id=":c4_7_0" index="0" disallow="pedestrian" speed="8.10" length="4.10" width="3.00" shape="437.56,651.67 437.58,647.57"/>
    </edge>
    <edge id=":c4_c0" function="crossing" crossingEdges="c4_d4 d4_c4">
        <lane id=":c4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="449.75,656.35 450.14,662.84" outlineShape="451.75,656.23 452.13,662.72 448.46,663.00 448.14,663.03 447.72,655.77 448.39,656.00 449.98,656.20"/>
    </edge>
    <edge id=":c4_c1" function="crossing" crossingEdges="c4_c3 c3_c4">
        <lane id=":c4_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.01" width="4.00" shape="436.37,649.76 442.36,649.26" outlineShape="436.10,647.78 442.29,647.26 442.47,649.30 443.02,651.07 443.09,651.20 436.03,651.80 436.20,647.77 436.05,647.50 434.07,647.78 427.91,654.11 427.71,656.10 427.91,656.20 429.89,656.20 431.59,656.03 433.03,655.61 434.21,654.93 435.12,654.00 435.76,652.83 436.03,651.80"/>
    </edge>
    <edge id=":c4_c2" function="crossing" crossingEdges="c4_b4 b4_c4">
        <lane id=":c4_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="429.52,662.81 429.91,656.32" outlineShape="427.53,662.69 427.91,656.20 429.89,656.20 431.59,656.03 431.93,655.93 431.52,663.00 431.20,662.97"/>
    </edge>
    <edge id=":c4_w0" function="walkingarea">
        <lane id=":c4_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.69" width="4.00" shape="427.53,662.69 427.74,662.63 427.54,664.62 452.12,664.66 451.92,662.67 452.13,662.72 448.46,663.00 445.50,663.26 443.03,663.44 440.86,663.52 438.80,663.52 436.63,663.42 434.16,663.24 431.20,662.97"/>
    </edge>
    <edge id=":c4_w1" function="walkingarea">
        <lane id=":c4_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.10" width="4.00" shape="451.75,656.23 451.95,656.13 451.75,654.14 444.10,647.28 442.12,647.55 442.19,647.27 442.47,649.30 443.02,651.07 443.75,652.57 444.66,653.82 445.73,654.80 446.98,655.53 448.39,656.00 449.98,656.20"/>
    </edge>
    <edge id=":c4_w2" function="walkingarea">
        <lane id=":c4_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.45" width="4.00" shape="436.20,647.77 436.05,647.50 434.07,647.78 427.91,654.11 427.71,656.10 427.91,656.20 429.89,656.20 431.59,656.03 433.03,655.61 434.21,654.93 435.12,654.00 435.76,652.83 436.13,651.40 436.25,649.71"/>
    </edge>
    <edge id=":d1_0" function="internal">
        <lane id=":d1_0_0" index="0" disallow="pedestrian" speed="9.32" length="22.55" width="3.00" shape="647.75,-1.00 654.03,-0.69 658.31,1.65 660.58,6.05 660.85,12.48"/>
    </edge>
    <edge id=":d1_1" function="internal">
        <lane id=":d1_1_0" index="0" disallow="pedestrian" speed="8.17" length="17.13" width="3.25" shape="657.85,12.42 657.63,7.56 655.89,4.25 652.62,2.48 647.81,2.26"/>
    </edge>
    <edge id=":d1_c0" function="crossing" crossingEdges="d1_c1 c1_d1">
        <lane id=":d1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="649.96,3.68 649.58,-2.81" outlineShape="647.97,3.90 647.58,-2.70 651.01,-2.75 651.59,-2.69 651.99,4.09 647.97,3.80 647.77,3.89 647.97,5.88 654.34,12.27 656.33,12.46 656.43,10.33 656.25,8.64 655.83,7.20 655.15,6.02 654.22,5.08 653.03,4.40 651.99,4.09"/>
    </edge>
    <edge id=":d1_w0" function="walkingarea">
        <lane id=":d1_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.06" width="4.00" shape="662.37,12.43 664.36,12.63 664.52,8.64 664.18,5.18 663.33,2.23 661.97,-0.21 660.11,-2.12 657.74,-3.52 654.87,-4.41 651.49,-4.78 647.60,-4.63 647.79,-2.64 647.58,-2.70 651.01,-2.75 653.99,-2.42 656.52,-1.64 658.61,-0.40 660.25,1.29 661.44,3.44 662.19,6.05 662.49,9.11"/>
    </edge>
    <edge id=":d1_w1" function="walkingarea">
        <lane id=":d1_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.74" width="4.00" shape="647.97,3.80 647.77,3.89 647.97,5.88 654.34,12.27 656.33,12.46 656.43,10.33 656.25,8.64 655.83,7.20 655.15,6.02 654.22,5.08 653.03,4.40 651.60,3.97 649.91,3.80"/>
    </edge>
    <edge id=":d2_0" function="internal">
        <lane id=":d2_0_0" index="0" disallow="pedestrian" speed="11.11" length="24.77" width="3.00" shape="660.87,207.66 661.42,214.32 661.60,220.02 661.41,225.72 660.86,232.38"/>
    </edge>
    <edge id=":d2_1" function="internal">
        <lane id=":d2_1_0" index="0" disallow="pedestrian" speed="9.74" length="22.16" width="3.25" shape="660.87,207.66 660.55,213.56 658.27,217.90 654.04,220.68 647.86,221.90"/>
    </edge>
    <edge id=":d2_2" function="internal">
        <lane id=":d2_2_0" index="0" disallow="pedestrian" speed="8.61" length="12.94" width="3.00" shape="647.85,218.65 652.61,217.71 655.86,215.57 657.61,212.24 657.63,211.80"/>
    </edge>
    <edge id=":d2_3" function="internal">
        <lane id=":d2_3_0" index="0" disallow="pedestrian" speed="9.41" length="22.47" width="3.00" shape="647.85,218.65 654.08,219.17 658.33,221.63 660.59,226.04 660.86,232.38"/>
    </edge>
    <edge id=":d2_6" function="internal">
        <lane id=":d2_6_0" index="0" disallow="pedestrian" speed="8.61" length="4.08" width="3.00" shape="657.63,211.80 657.86,207.72"/>
    </edge>
    <edge id=":d2_4" function="internal">
        <lane id=":d2_4_0" index="0" disallow="pedestrian" speed="8.27" length="17.14" width="3.25" shape="657.86,232.32 657.64,227.51 655.90,224.16 652.64,222.29 647.86,221.90"/>
    </edge>
    <edge id=":d2_5" function="internal">
        <lane id=":d2_5_0" index="0" disallow="pedestrian" speed="11.11" length="24.65" width="3.00" shape="657.86,232.32 658.40,225.68 658.59,220.02 658.41,214.37 657.86,207.72"/>
    </edge>
    <edge id=":d2_c0" function="crossing" crossingEdges="d2_d1 d1_d2">
        <lane id=":d2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="656.56,209.86 662.56,209.51" outlineShape="656.44,207.86 662.44,207.51 662.72,211.24 662.75,211.50 656.04,211.89 656.23,211.28 656.43,209.67"/>
    </edge>
    <edge id=":d2_c1" function="crossing" crossingEdges="d2_c2 c2_d2">
        <lane id=":d2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="649.96,223.40 649.75,216.90" outlineShape="647.96,223.46 647.75,216.97 649.72,216.79 651.44,216.37 651.73,216.25 651.98,223.88 651.60,223.75 649.91,223.52"/>
    </edge>
    <edge id=":d2_c2" function="crossing" crossingEdges="d2_d3 d3_d2">
        <lane id=":d2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="662.55,230.54 656.56,230.19" outlineShape="662.43,232.54 656.44,232.18 656.44,230.25 656.26,228.56 656.14,228.16 662.74,228.55 662.72,228.80"/>
    </edge>
    <edge id=":d2_w0" function="walkingarea">
        <lane id=":d2_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.98" width="4.00" shape="662.43,232.54 664.37,232.53 664.65,229.38 664.87,226.51 665.02,223.83 665.09,221.28 665.09,218.77 665.02,216.21 664.88,213.54 664.66,210.66 664.37,207.51 664.37,207.51 662.38,207.71 662.44,207.51 662.72,211.24 662.99,214.26 663.17,216.77 663.26,218.97 663.26,221.07 663.17,223.28 662.99,225.79 662.72,228.80"/>
    </edge>
    <edge id=":d2_w1" function="walkingarea">
        <lane id=":d2_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.81" width="4.00" shape="656.44,207.86 656.35,207.67 654.36,207.87 647.78,215.02 647.90,217.01 647.75,216.97 649.72,216.79 651.44,216.37 652.91,215.75 654.12,214.93 655.08,213.91 655.78,212.69 656.23,211.28 656.43,209.67"/>
    </edge>
    <edge id=":d2_w2" function="walkingarea">
        <lane id=":d2_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.63" width="4.00" shape="647.96,223.46 647.81,223.53 647.94,225.53 654.35,232.18 656.34,232.37 656.44,232.18 656.44,230.25 656.26,228.56 655.83,227.11 655.15,225.91 654.22,224.95 653.03,224.23 651.60,223.75 649.91,223.52"/>
    </edge>
    <edge id=":d3_0" function="internal">
        <lane id=":d3_0_0" index="0" disallow="pedestrian" speed="11.11" length="24.77" width="3.00" shape="660.86,427.62 661.41,434.28 661.60,439.98 661.42,445.68 660.87,452.34"/>
    </edge>
    <edge id=":d3_1" function="internal">
        <lane id=":d3_1_0" index="0" disallow="pedestrian" speed="9.39" length="22.47" width="3.25" shape="660.86,427.62 660.59,433.96 658.33,438.37 654.08,440.83 647.85,441.35"/>
    </edge>
    <edge id=":d3_2" function="internal">
        <lane id=":d3_2_0" index="0" disallow="pedestrian" speed="8.29" length="13.06" width="3.00" shape="647.86,438.10 652.64,437.71 655.90,435.84 657.64,432.49 657.67,431.75"/>
    </edge>
    <edge id=":d3_3" function="internal">
        <lane id=":d3_3_0" index="0" disallow="pedestrian" speed="9.75" length="22.16" width="3.00" shape="647.86,438.10 654.04,439.32 658.27,442.10 660.55,446.44 660.87,452.34"/>
    </edge>
    <edge id=":d3_6" function="internal">
        <lane id=":d3_6_0" index="0" disallow="pedestrian" speed="8.29" length="4.08" width="3.00" shape="657.67,431.75 657.86,427.68"/>
    </edge>
    <edge id=":d3_4" function="internal">
        <lane id=":d3_4_0" index="0" disallow="pedestrian" speed="8.59" length="17.03" width="3.25" shape="657.86,452.28 657.61,447.76 655.86,444.43 652.61,442.29 647.85,441.35"/>
    </edge>
    <edge id=":d3_5" function="internal">
        <lane id=":d3_5_0" index="0" disallow="pedestrian" speed="11.11" length="24.65" width="3.00" shape="657.86,452.28 658.41,445.64 658.59,439.98 658.40,434.32 657.86,427.68"/>
    </edge>
    <edge id=":d3_c0" function="crossing" crossingEdges="d3_d2 d2_d3">
        <lane id=":d3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="656.56,429.81 662.55,429.46" outlineShape="656.44,427.82 662.43,427.46 662.72,431.20 662.74,431.45 656.14,431.84 656.26,431.44 656.44,429.75"/>
    </edge>
    <edge id=":d3_c1" function="crossing" crossingEdges="d3_c3 c3_d3">
        <lane id=":d3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="649.75,443.10 649.96,436.60" outlineShape="647.75,443.03 647.96,436.54 649.91,436.48 651.60,436.25 651.98,436.12 651.73,443.75 651.44,443.63 649.72,443.21"/>
    </edge>
    <edge id=":d3_c2" function="crossing" crossingEdges="d3_d4 d4_d3">
        <lane id=":d3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="662.56,450.49 656.56,450.14" outlineShape="662.44,452.49 656.44,452.14 656.43,450.33 656.23,448.72 656.04,448.11 662.75,448.50 662.72,448.76"/>
    </edge>
    <edge id=":d3_w0" function="walkingarea">
        <lane id=":d3_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.98" width="4.00" shape="662.44,452.49 664.37,452.49 664.66,449.34 664.88,446.46 665.02,443.79 665.09,441.23 665.09,438.72 665.02,436.17 664.87,433.49 664.65,430.62 664.37,427.47 664.37,427.47 662.38,427.66 662.43,427.46 662.72,431.20 662.99,434.21 663.17,436.72 663.26,438.93 663.26,441.03 663.17,443.23 662.99,445.74 662.72,448.76"/>
    </edge>
    <edge id=":d3_w1" function="walkingarea">
        <lane id=":d3_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.63" width="4.00" shape="656.44,427.82 656.34,427.63 654.35,427.82 647.94,434.47 647.81,436.47 647.96,436.54 649.91,436.48 651.60,436.25 653.03,435.77 654.22,435.05 655.15,434.09 655.83,432.89 656.26,431.44 656.44,429.75"/>
    </edge>
    <edge id=":d3_w2" function="walkingarea">
        <lane id=":d3_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.81" width="4.00" shape="647.75,443.03 647.90,442.99 647.78,444.98 654.36,452.13 656.35,452.33 656.44,452.14 656.43,450.33 656.23,448.72 655.78,447.31 655.08,446.09 654.12,445.07 652.91,444.25 651.44,443.63 649.72,443.21"/>
    </edge>
    <edge id=":d4_0" function="internal">
        <lane id=":d4_0_0" index="0" disallow="pedestrian" speed="9.30" length="22.55" width="3.25" shape="660.85,647.52 660.58,653.95 658.31,658.35 654.03,660.69 647.75,661.00"/>
    </edge>
    <edge id=":d4_1" function="internal">
        <lane id=":d4_1_0" index="0" disallow="pedestrian" speed="8.19" length="13.05" width="3.00" shape="647.81,657.74 652.62,657.52 655.89,655.75 657.63,652.44 657.67,651.66"/>
    </edge>
    <edge id=":d4_2" function="internal">
        <lane id=":d4_2_0" index="0" disallow="pedestrian" speed="8.19" length="4.08" width="3.00" shape="657.67,651.66 657.85,647.58"/>
    </edge>
    <edge id=":d4_c0" function="crossing" crossingEdges="d4_d3 d3_d4">
        <lane id=":d4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.00" width="4.00" shape="656.55,649.72 662.54,649.37" outlineShape="656.43,647.72 662.42,647.37 662.49,650.89 662.44,651.38 656.14,651.75 656.25,651.36 656.43,649.67"/>
    </edge>
    <edge id=":d4_w0" function="walkingarea">
        <lane id=":d4_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.05" width="4.00" shape="647.79,662.64 647.60,664.63 651.49,664.78 654.87,664.41 657.74,663.52 660.11,662.12 661.97,660.21 663.33,657.77 664.18,654.82 664.52,651.36 664.36,647.37 662.37,647.57 662.42,647.37 662.49,650.89 662.19,653.95 661.44,656.56 660.25,658.71 658.61,660.40 656.52,661.64 653.99,662.42 651.01,662.75"/>
    </edge>
    <edge id=":d4_w1" function="walkingarea">
        <lane id=":d4_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.73" width="4.00" shape="656.43,647.72 656.33,647.54 654.34,647.73 647.97,654.12 647.77,656.11 649.91,656.20 651.60,656.03 653.03,655.60 654.22,654.92 655.15,653.98 655.83,652.80 656.25,651.36 656.43,649.67"/>
    </edge>

    <edge id="a1_a2" from="a1" to="a2" priority="1" type="side" shape="0.00,0.00 0.10,5.00 0.41,10.00 0.90,15.00 1.59,20.00 2.44,25.00 3.45,30.00 4.59,35.00 5.85,40.00 7.18,45.00 8.58,50.00 10.00,55.00 11.42,60.00 12.82,65.00 14.15,70.00 15.41,75.00 16.55,80.00 17.56,85.00 18.41,90.00 19.10,95.00 19.59,100.00 19.90,105.00 20.00,110.00 19.90,115.00 19.59,120.00 19.10,125.00 18.41,130.00 17.56,135.00 16.55,140.00 15.41,145.00 14.15,150.00 12.82,155.00 11.42,160.00 10.00,165.00 8.58,170.00 7.18,175.00 5.85,180.00 4.59,185.00 3.45,190.00 2.44,195.00 1.59,200.00 0.90,205.00 0.41,210.00 0.10,215.00 0.00,220.00">
        <lane id="a1_a2_0" index="0" allow="pedestrian" speed="11.11" length="199.68" width="2.00" shape="4.66,12.37 4.87,14.53 5.54,19.39 6.37,24.27 7.36,29.16 8.48,34.07 9.72,39.00 11.04,43.95 12.43,48.91 13.85,53.91 15.27,58.91 16.68,63.95 18.02,69.00 19.30,74.07 20.46,79.16 21.49,84.27 22.36,89.39 23.07,94.53 23.58,99.68 23.90,104.84 24.00,110.00 23.90,115.16 23.58,120.32 23.07,125.47 22.36,130.61 21.49,135.73 20.46,140.84 19.30,145.93 18.02,151.00 16.68,156.05 15.27,161.09 13.85,166.09 12.43,171.09 11.04,176.05 9.72,181.00 8.48,185.93 7.36,190.84 6.37,195.73 5.54,200.61 4.87,205.47 4.65,207.73"/>
        <lane id="a1_a2_1" index="1" disallow="pedestrian" speed="11.11" length="199.68" width="3.00" shape="2.15,12.42 2.39,14.82 3.07,19.77 3.91,24.73 4.92,29.68 6.05,34.65 7.30,39.62 8.63,44.60 10.02,49.59 11.44,54.59 12.86,59.59 14.27,64.60 15.60,69.62 16.87,74.65 18.02,79.68 19.03,84.73 19.89,89.77 20.59,94.82 21.09,99.88 21.40,104.94 21.50,110.00 21.40,115.06 21.09,120.12 20.59,125.18 19.89,130.23 19.03,135.27 18.02,140.32 16.87,145.35 15.60,150.38 14.27,155.40 12.86,160.41 11.44,165.41 10.02,170.41 8.63,175.40 7.30,180.38 6.05,185.35 4.92,190.32 3.91,195.27 3.07,200.23 2.39,205.18 2.14,207.68"/>
    </edge>
    <edge id="a1_b1" from="a1" to="b1" priority="2" type="main" shape="0.00,0.00 5.00,0.10 10.00,0.41 15.00,0.90 20.00,1.59 25.00,2.44 30.00,3.45 35.00,4.59 40.00,5.85 45.00,7.18 50.00,8.58 55.00,10.00 60.00,11.42 65.00,12.82 70.00,14.15 75.00,15.41 80.00,16.55 85.00,17.56 90.00,18.41 95.00,19.10 100.00,19.59 105.00,19.90 110.00,20.00 115.00,19.90 120.00,19.59 125.00,19.10 130.00,18.41 135.00,17.56 140.00,16.55 145.00,15.41 150.00,14.15 155.00,12.82 160.00,11.42 165.00,10.00 170.00,8.58 175.00,7.18 180.00,5.85 185.00,4.59 190.00,3.45 195.00,2.44 200.00,1.59 205.00,0.90 210.00,0.41 215.00,0.10 220.00,0.00">
        <lane id="a1_b1_0" index="0" allow="pedestrian" speed="11.11" length="200.10" width="2.00" shape="12.30,-3.63 15.50,-3.32 20.65,-2.61 25.78,-1.74 30.89,-0.71 35.99,0.46 41.07,1.74 46.12,3.08 51.15,4.49 56.16,5.91 61.15,7.33 66.12,8.72 71.07,10.04 75.99,11.28 80.89,12.39 85.78,13.38 90.65,14.21 95.50,14.88 100.34,15.35 105.17,15.65 110.00,15.75 114.83,15.65 119.66,15.35 124.50,14.88 129.35,14.21 134.22,13.38 139.11,12.39 144.01,11.28 148.93,10.04 153.88,8.72 158.85,7.33 163.84,5.91 168.85,4.49 173.88,3.08 178.93,1.74 184.01,0.46 189.11,-0.71 194.22,-1.74 199.35,-2.61 204.50,-3.32 207.98,-3.66"/>
        <lane id="a1_b1_1" index="1" disallow="pedestrian" speed="11.11" length="200.10" width="3.25" shape="12.25,-1.00 15.19,-0.71 20.25,-0.02 25.30,0.84 30.34,1.86 35.38,3.01 40.41,4.28 45.43,5.61 50.44,7.02 55.44,8.44 60.44,9.86 65.43,11.25 70.41,12.58 75.38,13.83 80.34,14.96 85.30,15.96 90.25,16.80 95.19,17.49 100.13,17.97 105.07,18.28 110.00,18.37 114.93,18.28 119.87,17.97 124.81,17.49 129.75,16.80 134.70,15.96 139.66,14.96 144.62,13.83 149.59,12.58 154.57,11.25 159.56,9.86 164.56,8.44 169.56,7.02 174.57,5.61 179.59,4.28 184.62,3.01 189.66,1.86 194.70,0.84 199.75,-0.02 204.81,-0.71 208.03,-1.03"/>
    </edge>
    <edge id="a2_a1" from="a2" to="a1" priority="1" type="side" shape="0.00,220.00 0.10,215.00 0.41,210.00 0.90,205.00 1.59,200.00 2.44,195.00 3.45,190.00 4.59,185.00 5.85,180.00 7.18,175.00 8.58,170.00 10.00,165.00 11.42,160.00 12.82,155.00 14.15,150.00 15.41,145.00 16.55,140.00 17.56,135.00 18.41,130.00 19.10,125.00 19.59,120.00 19.90,115.00 20.00,110.00 19.90,105.00 19.59,100.00 19.10,95.00 18.41,90.00 17.56,85.00 16.55,80.00 15.41,75.00 14.15,70.00 12.82,65.00 11.42,60.00 10.00,55.00 8.58,50.00 7.18,45.00 5.85,40.00 4.59,35.00 3.45,30.00 2.44,25.00 1.59,20.00 0.90,15.00 0.41,10.00 0.10,5.00 0.00,0.00">
        <lane id="a2_a1_0" index="0" allow="pedestrian" speed="11.11" length="199.46" width="2.00" shape="-3.37,207.56 -3.07,204.53 -2.36,199.39 -1.49,194.27 -0.46,189.16 0.70,184.07 1.98,179.00 3.32,173.95 4.73,168.91 6.15,163.91 7.57,158.91 8.96,153.95 10.28,149.00 11.52,144.07 12.64,139.16 13.63,134.27 14.46,129.39 15.13,124.53 15.60,119.68 15.90,114.84 16.00,110.00 15.90,105.16 15.60,100.32 15.13,95.47 14.46,90.61 13.63,85.73 12.64,80.84 11.52,75.93 10.28,71.00 8.96,66.05 7.57,61.09 6.15,56.09 4.73,51.09 3.32,46.05 1.98,41.00 0.70,35.93 -0.46,30.84 -1.49,25.73 -2.36,20.61 -3.07,15.47 -3.36,12.53"/>
        <lane id="a2_a1_1" index="1" disallow="pedestrian" speed="11.11" length="199.46" width="3.00" shape="-0.86,207.62 -0.59,204.82 0.11,199.77 0.97,194.73 1.98,189.68 3.13,184.65 4.40,179.62 5.73,174.60 7.14,169.59 8.56,164.59 9.98,159.59 11.37,154.60 12.70,149.62 13.95,144.65 15.08,139.68 16.09,134.73 16.93,129.77 17.61,124.82 18.09,119.88 18.40,114.94 18.50,110.00 18.40,105.06 18.09,100.12 17.61,95.18 16.93,90.23 16.09,85.27 15.08,80.32 13.95,75.35 12.70,70.38 11.37,65.40 9.98,60.41 8.56,55.41 7.14,50.41 5.73,45.40 4.40,40.38 3.13,35.35 1.98,30.32 0.97,25.27 0.11,20.23 -0.59,15.18 -0.85,12.48"/>
    </edge>
    <edge id="a2_a3" from="a2" to="a3" priority="1" type="side" shape="0.00,220.00 0.10,225.00 0.41,230.00 0.90,235.00 1.59,240.00 2.44,245.00 3.45,250.00 4.59,255.00 5.85,260.00 7.18,265.00 8.58,270.00 10.00,275.00 11.42,280.00 12.82,285.00 14.15,290.00 15.41,295.00 16.55,300.00 17.56,305.00 18.41,310.00 19.10,315.00 19.59,320.00 19.90,325.00 20.00,330.00 19.90,335.00 19.59,340.00 19.10,345.00 18.41,350.00 17.56,355.00 16.55,360.00 15.41,365.00 14.15,370.00 12.82,375.00 11.42,380.00 10.00,385.00 8.58,390.00 7.18,395.00 5.85,400.00 4.59,405.00 3.45,410.00 2.44,415.00 1.59,420.00 0.90,425.00 0.41,430.00 0.10,435.00 0.00,440.00">
        <lane id="a2_a3_0" index="0" allow="pedestrian" speed="11.11" length="199.86" width="2.00" shape="4.65,232.23 4.87,234.53 5.54,239.39 6.37,244.27 7.36,249.16 8.48,254.07 9.72,259.00 11.04,263.95 12.43,268.91 13.85,273.91 15.27,278.91 16.68,283.95 18.02,289.00 19.30,294.07 20.46,299.16 21.49,304.27 22.36,309.39 23.07,314.53 23.58,319.68 23.90,324.84 24.00,330.00 23.90,335.16 23.58,340.32 23.07,345.47 22.36,350.61 21.49,355.73 20.46,360.84 19.30,365.93 18.02,371.00 16.68,376.05 15.27,381.09 13.85,386.09 12.43,391.09 11.04,396.05 9.72,401.00 8.48,405.93 7.36,410.84 6.37,415.73 5.54,420.61 4.87,425.47 4.65,427.77"/>
        <lane id="a2_a3_1" index="1" disallow="pedestrian" speed="11.11" length="199.86" width="3.00" shape="2.14,232.28 2.39,234.82 3.07,239.77 3.91,244.73 4.92,249.68 6.05,254.65 7.30,259.62 8.63,264.60 10.02,269.59 11.44,274.59 12.86,279.59 14.27,284.60 15.60,289.62 16.87,294.65 18.02,299.68 19.03,304.73 19.89,309.77 20.59,314.82 21.09,319.88 21.40,324.94 21.50,330.00 21.40,335.06 21.09,340.12 20.59,345.18 19.89,350.23 19.03,355.27 18.02,360.32 16.87,365.35 15.60,370.38 14.27,375.40 12.86,380.41 11.44,385.41 10.02,390.41 8.63,395.40 7.30,400.38 6.05,405.35 4.92,410.32 3.91,415.27 3.07,420.23 2.39,425.18 2.14,427.72"/>
    </edge>
    <edge id="a2_b2" from="a2" to="b2" priority="2" type="main" shape="0.00,220.00 5.00,219.98 10.00,219.86 15.00,219.55 20.00,218.97 25.00,218.08 30.00,216.87 35.00,215.36 40.00,213.62 45.00,211.73 50.00,209.81 55.00,208.00 60.00,206.43 65.00,205.24 70.00,204.55 75.00,204.45 80.00,204.99 85.00,206.20 90.00,208.05 95.00,210.48 100.00,213.38 105.00,216.60 110.00,220.00 115.00,223.40 120.00,226.62 125.00,229.52 130.00,231.95 135.00,233.80 140.00,235.01 145.00,235.55 150.00,235.45 155.00,234.76 160.00,233.57 165.00,232.00 170.00,230.19 175.00,228.27 180.00,226.38 185.00,224.64 190.00,223.13 195.00,221.92 200.00,221.03 205.00,220.45 210.00,220.14 215.00,220.02 220.00,220.00">
        <lane id="a2_b2_0" index="0" allow="pedestrian" speed="11.11" length="207.79" width="2.00" shape="12.12,215.47 14.62,215.32 19.38,214.76 24.13,213.92 28.88,212.77 33.69,211.32 38.55,209.62 43.49,207.76 48.51,205.83 53.64,203.97 58.87,202.33 64.22,201.06 69.67,200.31 75.19,200.20 80.73,200.79 86.24,202.13 91.67,204.14 97.00,206.73 102.22,209.75 107.35,213.06 112.39,216.49 117.35,219.86 122.22,222.99 127.00,225.77 131.67,228.04 136.24,229.73 140.73,230.81 145.19,231.30 149.67,231.21 154.22,230.58 158.87,229.47 163.64,227.97 168.51,226.21 173.49,224.30 178.55,222.38 183.69,220.60 188.88,219.03 194.13,217.76 199.38,216.82 204.62,216.22 207.79,216.02"/>
        <lane id="a2_b2_1" index="1" disallow="pedestrian" speed="11.11" length="207.79" width="3.25" shape="12.14,218.10 14.86,217.93 19.76,217.36 24.67,216.49 29.57,215.30 34.50,213.81 39.45,212.09 44.42,210.21 49.43,208.29 54.48,206.46 59.57,204.86 64.70,203.64 69.87,202.93 75.07,202.82 80.28,203.39 85.47,204.64 90.64,206.55 95.76,209.04 100.85,211.99 105.90,215.24 110.91,218.66 115.90,222.04 120.85,225.23 125.76,228.08 130.64,230.45 135.47,232.24 140.28,233.41 145.07,233.92 149.87,233.83 154.70,233.16 159.57,232.00 164.48,230.46 169.43,228.67 174.42,226.75 179.45,224.85 184.50,223.09 189.57,221.56 194.67,220.33 199.76,219.42 204.86,218.83 207.80,218.65"/>
    </edge>
    <edge id="a3_a2" from="a3" to="a2" priority="1" type="side" shape="0.00,440.00 0.10,435.00 0.41,430.00 0.90,425.00 1.59,420.00 2.44,415.00 3.45,410.00 4.59,405.00 5.85,400.00 7.18,395.00 8.58,390.00 10.00,385.00 11.42,380.00 12.82,375.00 14.15,370.00 15.41,365.00 16.55,360.00 17.56,355.00 18.41,350.00 19.10,345.00 19.59,340.00 19.90,335.00 20.00,330.00 19.90,325.00 19.59,320.00 19.10,315.00 18.41,310.00 17.56,305.00 16.55,300.00 15.41,295.00 14.15,290.00 12.82,285.00 11.42,280.00 10.00,275.00 8.58,270.00 7.18,265.00 5.85,260.00 4.59,255.00 3.45,250.00 2.44,245.00 1.59,240.00 0.90,235.00 0.41,230.00 0.10,225.00 0.00,220.00">
        <lane id="a3_a2_0" index="0" allow="pedestrian" speed="11.11" length="199.64" width="2.00" shape="-3.37,427.61 -3.07,424.53 -2.36,419.39 -1.49,414.27 -0.46,409.16 0.70,404.07 1.98,399.00 3.32,393.95 4.73,388.91 6.15,383.91 7.57,378.91 8.96,373.95 10.28,369.00 11.52,364.07 12.64,359.16 13.63,354.27 14.46,349.39 15.13,344.53 15.60,339.68 15.90,334.84 16.00,330.00 15.90,325.16 15.60,320.32 15.13,315.47 14.46,310.61 13.63,305.73 12.64,300.84 11.52,295.93 10.28,291.00 8.96,286.05 7.57,281.09 6.15,276.09 4.73,271.09 3.32,266.05 1.98,261.00 0.70,255.93 -0.46,250.84 -1.49,245.73 -2.36,240.61 -3.07,235.47 -3.38,232.39"/>
        <lane id="a3_a2_1" index="1" disallow="pedestrian" speed="11.11" length="199.64" width="3.00" shape="-0.87,427.66 -0.59,424.82 0.11,419.77 0.97,414.73 1.98,409.68 3.13,404.65 4.40,399.62 5.73,394.60 7.14,389.59 8.56,384.59 9.98,379.59 11.37,374.60 12.70,369.62 13.95,364.65 15.08,359.68 16.09,354.73 16.93,349.77 17.61,344.82 18.09,339.88 18.40,334.94 18.50,330.00 18.40,325.06 18.09,320.12 17.61,315.18 16.93,310.23 16.09,305.27 15.08,300.32 13.95,295.35 12.70,290.38 11.37,285.40 9.98,280.41 8.56,275.41 7.14,270.41 5.73,265.40 4.40,260.38 3.13,255.35 1.98,250.32 0.97,245.27 0.11,240.23 -0.59,235.18 -0.87,232.34"/>
    </edge>
    <edge id="a3_a4" from="a3" to="a4" priority="1" type="side" shape="0.00,440.00 0.10,445.00 0.41,450.00 0.90,455.00 1.59,460.00 2.44,465.00 3.45,470.00 4.59,475.00 5.85,480.00 7.18,485.00 8.58,490.00 10.00,495.00 11.42,500.00 12.82,505.00 14.15,510.00 15.41,515.00 16.55,520.00 17.56,525.00 18.41,530.00 19.10,535.00 19.59,540.00 19.90,545.00 20.00,550.00 19.90,555.00 19.59,560.00 19.10,565.00 18.41,570.00 17.56,575.00 16.55,580.00 15.41,585.00 14.15,590.00 12.82,595.00 11.42,600.00 10.00,605.00 8.58,610.00 7.18,615.00 5.85,620.00 4.59,625.00 3.45,630.00 2.44,635.00 1.59,640.00 0.90,645.00 0.41,650.00 0.10,655.00 0.00,660.00">
        <lane id="a3_a4_0" index="0" allow="pedestrian" speed="11.11" length="199.68" width="2.00" shape="4.65,452.27 4.87,454.53 5.54,459.39 6.37,464.27 7.36,469.16 8.48,474.07 9.72,479.00 11.04,483.95 12.43,488.91 13.85,493.91 15.27,498.91 16.68,503.95 18.02,509.00 19.30,514.07 20.46,519.16 21.49,524.27 22.36,529.39 23.07,534.53 23.58,539.68 23.90,544.84 24.00,550.00 23.90,555.16 23.58,560.32 23.07,565.47 22.36,570.61 21.49,575.73 20.46,580.84 19.30,585.93 18.02,591.00 16.68,596.05 15.27,601.09 13.85,606.09 12.43,611.09 11.04,616.05 9.72,621.00 8.48,625.93 7.36,630.84 6.37,635.73 5.54,640.61 4.87,645.47 4.66,647.63"/>
        <lane id="a3_a4_1" index="1" disallow="pedestrian" speed="11.11" length="199.68" width="3.00" shape="2.14,452.32 2.39,454.82 3.07,459.77 3.91,464.73 4.92,469.68 6.05,474.65 7.30,479.62 8.63,484.60 10.02,489.59 11.44,494.59 12.86,499.59 14.27,504.60 15.60,509.62 16.87,514.65 18.02,519.68 19.03,524.73 19.89,529.77 20.59,534.82 21.09,539.88 21.40,544.94 21.50,550.00 21.40,555.06 21.09,560.12 20.59,565.18 19.89,570.23 19.03,575.27 18.02,580.32 16.87,585.35 15.60,590.38 14.27,595.40 12.86,600.41 11.44,605.41 10.02,610.41 8.63,615.40 7.30,620.38 6.05,625.35 4.92,630.32 3.91,635.27 3.07,640.23 2.39,645.18 2.15,647.58"/>
    </edge>
    <edge id="a3_b3" from="a3" to="b3" priority="2" type="main" shape="0.00,440.00 5.00,440.02 10.00,440.14 15.00,440.45 20.00,441.03 25.00,441.92 30.00,443.13 35.00,444.64 40.00,446.38 45.00,448.27 50.00,450.19 55.00,452.00 60.00,453.57 65.00,454.76 70.00,455.45 75.00,455.55 80.00,455.01 85.00,453.80 90.00,451.95 95.00,449.52 100.00,446.62 105.00,443.40 110.00,440.00 115.00,436.60 120.00,433.38 125.00,430.48 130.00,428.05 135.00,426.20 140.00,424.99 145.00,424.45 150.00,424.55 155.00,425.24 160.00,426.43 165.00,428.00 170.00,429.81 175.00,431.73 180.00,433.62 185.00,435.36 190.00,436.87 195.00,438.08 200.00,438.97 205.00,439.55 210.00,439.86 215.00,439.98 220.00,440.00">
        <lane id="a3_b3_0" index="0" allow="pedestrian" speed="11.11" length="207.79" width="2.00" shape="12.16,436.02 15.38,436.22 20.62,436.82 25.87,437.76 31.12,439.03 36.31,440.60 41.45,442.38 46.51,444.30 51.49,446.21 56.36,447.97 61.13,449.47 65.78,450.58 70.33,451.21 74.81,451.30 79.27,450.81 83.76,449.73 88.33,448.04 93.00,445.77 97.78,442.99 102.65,439.86 107.61,436.49 112.65,433.06 117.78,429.75 123.00,426.73 128.33,424.14 133.76,422.13 139.27,420.79 144.81,420.20 150.33,420.31 155.78,421.06 161.13,422.33 166.36,423.97 171.49,425.83 176.51,427.76 181.45,429.62 186.31,431.32 191.12,432.77 195.87,433.92 200.62,434.76 205.38,435.32 207.82,435.47"/>
        <lane id="a3_b3_1" index="1" disallow="pedestrian" speed="11.11" length="207.79" width="3.25" shape="12.15,438.65 15.14,438.83 20.24,439.42 25.33,440.33 30.43,441.56 35.50,443.09 40.55,444.85 45.58,446.75 50.57,448.67 55.52,450.46 60.43,452.00 65.30,453.16 70.13,453.83 74.93,453.92 79.72,453.41 84.53,452.24 89.36,450.45 94.24,448.08 99.15,445.23 104.10,442.04 109.09,438.66 114.10,435.24 119.15,431.99 124.24,429.04 129.36,426.55 134.53,424.64 139.72,423.39 144.93,422.82 150.13,422.93 155.30,423.64 160.43,424.86 165.52,426.46 170.57,428.29 175.58,430.21 180.55,432.09 185.50,433.81 190.43,435.30 195.33,436.49 200.24,437.36 205.14,437.93 207.81,438.10"/>
    </edge>
    <edge id="a4_a3" from="a4" to="a3" priority="1" type="side" shape="0.00,660.00 0.10,655.00 0.41,650.00 0.90,645.00 1.59,640.00 2.44,635.00 3.45,630.00 4.59,625.00 5.85,620.00 7.18,615.00 8.58,610.00 10.00,605.00 11.42,600.00 12.82,595.00 14.15,590.00 15.41,585.00 16.55,580.00 17.56,575.00 18.41,570.00 19.10,565.00 19.59,560.00 19.90,555.00 20.00,550.00 19.90,545.00 19.59,540.00 19.10,535.00 18.41,530.00 17.56,525.00 16.55,520.00 15.41,515.00 14.15,510.00 12.82,505.00 11.42,500.00 10.00,495.00 8.58,490.00 7.18,485.00 5.85,480.00 4.59,475.00 3.45,470.00 2.44,465.00 1.59,460.00 0.90,455.00 0.41,450.00 0.10,445.00 0.00,440.00">
        <lane id="a4_a3_0" index="0" allow="pedestrian" speed="11.11" length="199.46" width="2.00" shape="-3.36,647.47 -3.07,644.53 -2.36,639.39 -1.49,634.27 -0.46,629.16 0.70,624.07 1.98,619.00 3.32,613.95 4.73,608.91 6.15,603.91 7.57,598.91 8.96,593.95 10.28,589.00 11.52,584.07 12.64,579.16 13.63,574.27 14.46,569.39 15.13,564.53 15.60,559.68 15.90,554.84 16.00,550.00 15.90,545.16 15.60,540.32 15.13,535.47 14.46,530.61 13.63,525.73 12.64,520.84 11.52,515.93 10.28,511.00 8.96,506.05 7.57,501.09 6.15,496.09 4.73,491.09 3.32,486.05 1.98,481.00 0.70,475.93 -0.46,470.84 -1.49,465.73 -2.36,460.61 -3.07,455.47 -3.37,452.44"/>
        <lane id="a4_a3_1" index="1" disallow="pedestrian" speed="11.11" length="199.46" width="3.00" shape="-0.85,647.52 -0.59,644.82 0.11,639.77 0.97,634.73 1.98,629.68 3.13,624.65 4.40,619.62 5.73,614.60 7.14,609.59 8.56,604.59 9.98,599.59 11.37,594.60 12.70,589.62 13.95,584.65 15.08,579.68 16.09,574.73 16.93,569.77 17.61,564.82 18.09,559.88 18.40,554.94 18.50,550.00 18.40,545.06 18.09,540.12 17.61,535.18 16.93,530.23 16.09,525.27 15.08,520.32 13.95,515.35 12.70,510.38 11.37,505.40 9.98,500.41 8.56,495.41 7.14,490.41 5.73,485.40 4.40,480.38 3.13,475.35 1.98,470.32 0.97,465.27 0.11,460.23 -0.59,455.18 -0.86,452.38"/>
    </edge>
    <edge id="a4_b4" from="a4" to="b4" priority="2" type="main" shape="0.00,660.00 5.00,659.90 10.00,659.59 15.00,659.10 20.00,658.41 25.00,657.56 30.00,656.55 35.00,655.41 40.00,654.15 45.00,652.82 50.00,651.42 55.00,650.00 60.00,648.58 65.00,647.18 70.00,645.85 75.00,644.59 80.00,643.45 85.00,642.44 90.00,641.59 95.00,640.90 100.00,640.41 105.00,640.10 110.00,640.00 115.00,640.10 120.00,640.41 125.00,640.90 130.00,641.59 135.00,642.44 140.00,643.45 145.00,644.59 150.00,645.85 155.00,647.18 160.00,648.58 165.00,650.00 170.00,651.42 175.00,652.82 180.00,654.15 185.00,655.41 190.00,656.55 195.00,657.56 200.00,658.41 205.00,659.10 210.00,659.59 215.00,659.90 220.00,660.00">
        <lane id="a4_b4_0" index="0" allow="pedestrian" speed="11.11" length="200.34" width="2.00" shape="12.13,655.11 14.50,654.88 19.35,654.21 24.22,653.38 29.11,652.39 34.01,651.28 38.93,650.04 43.88,648.72 48.85,647.33 53.84,645.91 58.85,644.49 63.88,643.08 68.93,641.74 74.01,640.46 79.11,639.29 84.22,638.26 89.35,637.39 94.50,636.68 99.66,636.17 104.83,635.85 110.00,635.75 115.17,635.85 120.34,636.17 125.50,636.68 130.65,637.39 135.78,638.26 140.89,639.29 145.99,640.46 151.07,641.74 156.12,643.08 161.15,644.49 166.16,645.91 171.15,647.33 176.12,648.72 181.07,650.04 185.99,651.28 190.89,652.39 195.78,653.38 200.65,654.21 205.50,654.88 208.15,655.14"/>
        <lane id="a4_b4_1" index="1" disallow="pedestrian" speed="11.11" length="200.34" width="3.25" shape="12.19,657.74 14.81,657.49 19.75,656.80 24.70,655.96 29.66,654.96 34.62,653.83 39.59,652.58 44.57,651.25 49.56,649.86 54.56,648.44 59.56,647.02 64.57,645.61 69.59,644.28 74.62,643.01 79.66,641.86 84.70,640.84 89.75,639.98 94.81,639.29 99.87,638.79 104.93,638.48 110.00,638.37 115.07,638.48 120.13,638.79 125.19,639.29 130.25,639.98 135.30,640.84 140.34,641.86 145.38,643.01 150.41,644.28 155.43,645.61 160.44,647.02 165.44,648.44 170.44,649.86 175.43,651.25 180.41,652.58 185.38,653.83 190.34,654.96 195.30,655.96 200.25,656.80 205.19,657.49 208.10,657.77"/>
    </edge>
    <edge id="b1_a1" from="b1" to="a1" priority="2" type="main" shape="220.00,0.00 215.00,0.10 210.00,0.41 205.00,0.90 200.00,1.59 195.00,2.44 190.00,3.45 185.00,4.59 180.00,5.85 175.00,7.18 170.00,8.58 165.00,10.00 160.00,11.42 155.00,12.82 150.00,14.15 145.00,15.41 140.00,16.55 135.00,17.56 130.00,18.41 125.00,19.10 120.00,19.59 115.00,19.90 110.00,20.00 105.00,19.90 100.00,19.59 95.00,19.10 90.00,18.41 85.00,17.56 80.00,16.55 75.00,15.41 70.00,14.15 65.00,12.82 60.00,11.42 55.00,10.00 50.00,8.58 45.00,7.18 40.00,5.85 35.00,4.59 30.00,3.45 25.00,2.44 20.00,1.59 15.00,0.90 10.00,0.41 5.00,0.10 0.00,0.00">
        <lane id="b1_a1_0" index="0" allow="pedestrian" speed="11.11" length="200.34" width="2.00" shape="208.15,4.86 205.50,5.12 200.65,5.79 195.78,6.62 190.89,7.61 185.99,8.72 181.07,9.96 176.12,11.28 171.15,12.67 166.16,14.09 161.15,15.51 156.12,16.92 151.07,18.26 145.99,19.54 140.89,20.71 135.78,21.74 130.65,22.61 125.50,23.32 120.34,23.83 115.17,24.15 110.00,24.25 104.83,24.15 99.66,23.83 94.50,23.32 89.35,22.61 84.22,21.74 79.11,20.71 74.01,19.54 68.93,18.26 63.88,16.92 58.85,15.51 53.84,14.09 48.85,12.67 43.88,11.28 38.93,9.96 34.01,8.72 29.11,7.61 24.22,6.62 19.35,5.79 14.50,5.12 12.13,4.89"/>
        <lane id="b1_a1_1" index="1" disallow="pedestrian" speed="11.11" length="200.34" width="3.25" shape="208.10,2.23 205.19,2.51 200.25,3.20 195.30,4.04 190.34,5.04 185.38,6.17 180.41,7.42 175.43,8.75 170.44,10.14 165.44,11.56 160.44,12.98 155.43,14.39 150.41,15.72 145.38,16.99 140.34,18.14 135.30,19.16 130.25,20.02 125.19,20.71 120.13,21.21 115.07,21.52 110.00,21.63 104.93,21.52 99.87,21.21 94.81,20.71 89.75,20.02 84.70,19.16 79.66,18.14 74.62,16.99 69.59,15.72 64.57,14.39 59.56,12.98 54.56,11.56 49.56,10.14 44.57,8.75 39.59,7.42 34.62,6.17 29.66,5.04 24.70,4.04 19.75,3.20 14.81,2.51 12.19,2.26"/>
    </edge>
    <edge id="b1_b2" from="b1" to="b2" priority="1" type="side" shape="220.00,0.00 220.14,5.00 220.57,10.00 221.27,15.00 222.22,20.00 223.42,25.00 224.83,30.00 226.43,35.00 228.18,40.00 230.06,45.00 232.01,50.00 234.00,55.00 235.99,60.00 237.94,65.00 239.82,70.00 241.57,75.00 243.17,80.00 244.58,85.00 245.78,90.00 246.73,95.00 247.43,100.00 247.86,105.00 248.00,110.00 247.86,115.00 247.43,120.00 246.73,125.00 245.78,130.00 244.58,135.00 243.17,140.00 241.57,145.00 239.82,150.00 237.94,155.00 235.99,160.00 234.00,165.00 232.01,170.00 230.06,175.00 228.18,180.00 226.43,185.00 224.83,190.00 223.42,195.00 222.22,200.00 221.27,205.00 220.57,210.00 220.14,215.00 220.00,220.00">
        <lane id="b1_b2_0" index="0" allow="pedestrian" speed="11.11" length="203.80" width="2.00" shape="224.94,12.36 225.22,14.35 226.13,19.16 227.29,23.99 228.66,28.85 230.22,33.73 231.94,38.64 233.80,43.57 235.73,48.53 237.72,53.52 239.71,58.53 241.68,63.57 243.58,68.64 245.36,73.73 247.00,78.85 248.45,83.99 249.69,89.16 250.68,94.35 251.41,99.55 251.86,104.77 252.00,110.00 251.86,115.23 251.41,120.45 250.68,125.65 249.69,130.84 248.45,136.01 247.00,141.15 245.36,146.27 243.58,151.36 241.68,156.43 239.71,161.47 237.72,166.48 235.73,171.47 233.80,176.43 231.94,181.36 230.22,186.27 228.66,191.15 227.29,196.01 226.13,200.84 225.22,205.65 224.92,207.79"/>
        <lane id="b1_b2_1" index="1" disallow="pedestrian" speed="11.11" length="203.80" width="3.00" shape="222.42,12.43 222.75,14.76 223.69,19.68 224.87,24.62 226.27,29.57 227.85,34.52 229.59,39.49 231.46,44.46 233.41,49.45 235.39,54.45 237.39,59.45 239.34,64.46 241.23,69.49 242.99,74.52 244.61,79.57 246.03,84.62 247.25,89.68 248.21,94.76 248.92,99.83 249.36,104.91 249.50,110.00 249.36,115.09 248.92,120.17 248.21,125.24 247.25,130.32 246.03,135.38 244.61,140.43 242.99,145.48 241.23,150.51 239.34,155.54 237.39,160.55 235.39,165.55 233.41,170.55 231.46,175.54 229.59,180.51 227.85,185.48 226.27,190.43 224.87,195.38 223.69,200.32 222.75,205.24 222.40,207.72"/>
    </edge>
    <edge id="b1_c1" from="b1" to="c1" priority="2" type="main" shape="220.00,0.00 225.00,0.10 230.00,0.41 235.00,0.90 240.00,1.59 245.00,2.44 250.00,3.45 255.00,4.59 260.00,5.85 265.00,7.18 270.00,8.58 275.00,10.00 280.00,11.42 285.00,12.82 290.00,14.15 295.00,15.41 300.00,16.55 305.00,17.56 310.00,18.41 315.00,19.10 320.00,19.59 325.00,19.90 330.00,20.00 335.00,19.90 340.00,19.59 345.00,19.10 350.00,18.41 355.00,17.56 360.00,16.55 365.00,15.41 370.00,14.15 375.00,12.82 380.00,11.42 385.00,10.00 390.00,8.58 395.00,7.18 400.00,5.85 405.00,4.59 410.00,3.45 415.00,2.44 420.00,1.59 425.00,0.90 430.00,0.41 435.00,0.10 440.00,0.00">
        <lane id="b1_c1_0" index="0" allow="pedestrian" speed="11.11" length="199.70" width="2.00" shape="232.36,-3.63 235.50,-3.32 240.65,-2.61 245.78,-1.74 250.89,-0.71 255.99,0.46 261.07,1.74 266.12,3.08 271.15,4.49 276.16,5.91 281.15,7.33 286.12,8.72 291.07,10.04 295.99,11.28 300.89,12.39 305.78,13.38 310.65,14.21 315.50,14.88 320.34,15.35 325.17,15.65 330.00,15.75 334.83,15.65 339.66,15.35 344.50,14.88 349.35,14.21 354.22,13.38 359.11,12.39 364.01,11.28 368.93,10.04 373.88,8.72 378.85,7.33 383.84,5.91 388.85,4.49 393.88,3.08 398.93,1.74 404.01,0.46 409.11,-0.71 414.22,-1.74 419.35,-2.61 424.50,-3.32 427.64,-3.63"/>
        <lane id="b1_c1_1" index="1" disallow="pedestrian" speed="11.11" length="199.70" width="3.25" shape="232.31,-1.00 235.19,-0.71 240.25,-0.02 245.30,0.84 250.34,1.86 255.38,3.01 260.41,4.28 265.43,5.61 270.44,7.02 275.44,8.44 280.44,9.86 285.43,11.25 290.41,12.58 295.38,13.83 300.34,14.96 305.30,15.96 310.25,16.80 315.19,17.49 320.13,17.97 325.07,18.28 330.00,18.37 334.93,18.28 339.87,17.97 344.81,17.49 349.75,16.80 354.70,15.96 359.66,14.96 364.62,13.83 369.59,12.58 374.57,11.25 379.56,9.86 384.56,8.44 389.56,7.02 394.57,5.61 399.59,4.28 404.62,3.01 409.66,1.86 414.70,0.84 419.75,-0.02 424.81,-0.71 427.69,-1.00"/>
    </edge>
    <edge id="b2_a2" from="b2" to="a2" priority="2" type="main" shape="220.00,220.00 215.00,220.02 210.00,220.14 205.00,220.45 200.00,221.03 195.00,221.92 190.00,223.13 185.00,224.64 180.00,226.38 175.00,228.27 170.00,230.19 165.00,232.00 160.00,233.57 155.00,234.76 150.00,235.45 145.00,235.55 140.00,235.01 135.00,233.80 130.00,231.95 125.00,229.52 120.00,226.62 115.00,223.40 110.00,220.00 105.00,216.60 100.00,213.38 95.00,210.48 90.00,208.05 85.00,206.20 80.00,204.99 75.00,204.45 70.00,204.55 65.00,205.24 60.00,206.43 55.00,208.00 50.00,209.81 45.00,211.73 40.00,213.62 35.00,215.36 30.00,216.87 25.00,218.08 20.00,218.97 15.00,219.55 10.00,219.86 5.00,219.98 0.00,220.00">
        <lane id="b2_a2_0" index="0" allow="pedestrian" speed="11.11" length="207.79" width="2.00" shape="207.82,224.53 205.38,224.68 200.62,225.24 195.87,226.08 191.12,227.23 186.31,228.68 181.45,230.38 176.51,232.24 171.49,234.17 166.36,236.03 161.13,237.67 155.78,238.94 150.33,239.69 144.81,239.80 139.27,239.21 133.76,237.87 128.33,235.86 123.00,233.27 117.78,230.25 112.65,226.94 107.61,223.51 102.65,220.14 97.78,217.01 93.00,214.23 88.33,211.96 83.76,210.27 79.27,209.19 74.81,208.70 70.33,208.79 65.78,209.42 61.13,210.53 56.36,212.03 51.49,213.79 46.51,215.70 41.45,217.62 36.31,219.40 31.12,220.97 25.87,222.24 20.62,223.18 15.38,223.78 12.16,223.98"/>
        <lane id="b2_a2_1" index="1" disallow="pedestrian" speed="11.11" length="207.79" width="3.25" shape="207.81,221.90 205.14,222.07 200.24,222.64 195.33,223.51 190.43,224.70 185.50,226.19 180.55,227.91 175.58,229.79 170.57,231.71 165.52,233.54 160.43,235.14 155.30,236.36 150.13,237.07 144.93,237.18 139.72,236.61 134.53,235.36 129.36,233.45 124.24,230.96 119.15,228.01 114.10,224.76 109.09,221.34 104.10,217.96 99.15,214.77 94.24,211.92 89.36,209.55 84.53,207.76 79.72,206.59 74.93,206.08 70.13,206.17 65.30,206.84 60.43,208.00 55.52,209.54 50.57,211.33 45.58,213.25 40.55,215.15 35.50,216.91 30.43,218.44 25.33,219.67 20.24,220.58 15.14,221.17 12.15,221.35"/>
    </edge>
    <edge id="b2_b1" from="b2" to="b1" priority="1" type="side" shape="220.00,220.00 220.14,215.00 220.57,210.00 221.27,205.00 222.22,200.00 223.42,195.00 224.83,190.00 226.43,185.00 228.18,180.00 230.06,175.00 232.01,170.00 234.00,165.00 235.99,160.00 237.94,155.00 239.82,150.00 241.57,145.00 243.17,140.00 244.58,135.00 245.78,130.00 246.73,125.00 247.43,120.00 247.86,115.00 248.00,110.00 247.86,105.00 247.43,100.00 246.73,95.00 245.78,90.00 244.58,85.00 243.17,80.00 241.57,75.00 239.82,70.00 237.94,65.00 235.99,60.00 234.00,55.00 232.01,50.00 230.06,45.00 228.18,40.00 226.43,35.00 224.83,30.00 223.42,25.00 222.22,20.00 221.27,15.00 220.57,10.00 220.14,5.00 220.00,0.00">
        <lane id="b2_b1_0" index="0" allow="pedestrian" speed="11.11" length="203.49" width="2.00" shape="216.87,207.56 217.32,204.35 218.31,199.16 219.55,193.99 221.00,188.85 222.64,183.73 224.42,178.64 226.32,173.57 228.29,168.53 230.28,163.52 232.27,158.53 234.20,153.57 236.06,148.64 237.78,143.73 239.34,138.85 240.71,133.99 241.87,129.16 242.78,124.35 243.45,119.55 243.86,114.77 244.00,110.00 243.86,105.23 243.45,100.45 242.78,95.65 241.87,90.84 240.71,86.01 239.34,81.15 237.78,76.27 236.06,71.36 234.20,66.43 232.27,61.47 230.28,56.48 228.29,51.47 226.32,46.43 224.42,41.36 222.64,36.27 221.00,31.15 219.55,26.01 218.31,20.84 217.32,15.65 216.89,12.59"/>
        <lane id="b2_b1_1" index="1" disallow="pedestrian" speed="11.11" length="203.49" width="3.00" shape="219.39,207.63 219.79,204.76 220.75,199.68 221.97,194.62 223.39,189.57 225.01,184.52 226.77,179.49 228.66,174.46 230.61,169.45 232.61,164.45 234.59,159.45 236.54,154.46 238.41,149.49 240.15,144.52 241.73,139.57 243.13,134.62 244.31,129.68 245.25,124.76 245.94,119.83 246.36,114.91 246.50,110.00 246.36,105.09 245.94,100.17 245.25,95.24 244.31,90.32 243.13,85.38 241.73,80.43 240.15,75.48 238.41,70.51 236.54,65.54 234.59,60.55 232.61,55.55 230.61,50.55 228.66,45.54 226.77,40.51 225.01,35.48 223.39,30.43 221.97,25.38 220.75,20.32 219.79,15.24 219.41,12.51"/>
    </edge>
    <edge id="b2_b3" from="b2" to="b3" priority="1" type="side" shape="220.00,220.00 219.86,225.00 219.43,230.00 218.73,235.00 217.78,240.00 216.58,245.00 215.17,250.00 213.57,255.00 211.82,260.00 209.94,265.00 207.99,270.00 206.00,275.00 204.01,280.00 202.06,285.00 200.18,290.00 198.43,295.00 196.83,300.00 195.42,305.00 194.22,310.00 193.27,315.00 192.57,320.00 192.14,325.00 192.00,330.00 192.14,335.00 192.57,340.00 193.27,345.00 194.22,350.00 195.42,355.00 196.83,360.00 198.43,365.00 200.18,370.00 202.06,375.00 204.01,380.00 206.00,385.00 207.99,390.00 209.94,395.00 211.82,400.00 213.57,405.00 215.17,410.00 216.58,415.00 217.78,420.00 218.73,425.00 219.43,430.00 219.86,435.00 220.00,440.00">
        <lane id="b2_b3_0" index="0" allow="pedestrian" speed="11.11" length="203.54" width="2.00" shape="223.12,232.49 222.68,235.65 221.69,240.84 220.45,246.01 219.00,251.15 217.36,256.27 215.58,261.36 213.68,266.43 211.71,271.47 209.72,276.48 207.73,281.47 205.80,286.43 203.94,291.36 202.22,296.27 200.66,301.15 199.29,306.01 198.13,310.84 197.22,315.65 196.55,320.45 196.14,325.23 196.00,330.00 196.14,334.77 196.55,339.55 197.22,344.35 198.13,349.16 199.29,353.99 200.66,358.85 202.22,363.73 203.94,368.64 205.80,373.57 207.73,378.53 209.72,383.52 211.71,388.53 213.68,393.57 215.58,398.64 217.36,403.73 219.00,408.85 220.45,413.99 221.69,419.16 222.68,424.35 223.12,427.51"/>
        <lane id="b2_b3_1" index="1" disallow="pedestrian" speed="11.11" length="203.54" width="3.00" shape="220.61,232.42 220.21,235.24 219.25,240.32 218.03,245.38 216.61,250.43 214.99,255.48 213.23,260.51 211.34,265.54 209.39,270.55 207.39,275.55 205.41,280.55 203.46,285.54 201.59,290.51 199.85,295.48 198.27,300.43 196.87,305.38 195.69,310.32 194.75,315.24 194.06,320.17 193.64,325.09 193.50,330.00 193.64,334.91 194.06,339.83 194.75,344.76 195.69,349.68 196.87,354.62 198.27,359.57 199.85,364.52 201.59,369.49 203.46,374.46 205.41,379.45 207.39,384.45 209.39,389.45 211.34,394.46 213.23,399.49 214.99,404.52 216.61,409.57 218.03,414.62 219.25,419.68 220.21,424.76 220.61,427.58"/>
    </edge>
    <edge id="b2_c2" from="b2" to="c2" priority="2" type="main" shape="220.00,220.00 225.00,220.02 230.00,220.14 235.00,220.45 240.00,221.03 245.00,221.92 250.00,223.13 255.00,224.64 260.00,226.38 265.00,228.27 270.00,230.19 275.00,232.00 280.00,233.57 285.00,234.76 290.00,235.45 295.00,235.55 300.00,235.01 305.00,233.80 310.00,231.95 315.00,229.52 320.00,226.62 325.00,223.40 330.00,220.00 335.00,216.60 340.00,213.38 345.00,210.48 350.00,208.05 355.00,206.20 360.00,204.99 365.00,204.45 370.00,204.55 375.00,205.24 380.00,206.43 385.00,208.00 390.00,209.81 395.00,211.73 400.00,213.62 405.00,215.36 410.00,216.87 415.00,218.08 420.00,218.97 425.00,219.55 430.00,219.86 435.00,219.98 440.00,220.00">
        <lane id="b2_c2_0" index="0" allow="pedestrian" speed="11.11" length="207.78" width="2.00" shape="232.17,216.02 235.38,216.22 240.62,216.82 245.87,217.76 251.12,219.03 256.31,220.60 261.45,222.38 266.51,224.30 271.49,226.21 276.36,227.97 281.13,229.47 285.78,230.58 290.33,231.21 294.81,231.30 299.27,230.81 303.76,229.73 308.33,228.04 313.00,225.77 317.78,222.99 322.65,219.86 327.61,216.49 332.65,213.06 337.78,209.75 343.00,206.73 348.33,204.14 353.76,202.13 359.27,200.79 364.81,200.20 370.33,200.31 375.78,201.06 381.13,202.33 386.36,203.97 391.49,205.83 396.51,207.76 401.45,209.62 406.31,211.32 411.12,212.77 415.87,213.92 420.62,214.76 425.38,215.32 427.82,215.47"/>
        <lane id="b2_c2_1" index="1" disallow="pedestrian" speed="11.11" length="207.78" width="3.25" shape="232.16,218.65 235.14,218.83 240.24,219.42 245.33,220.33 250.43,221.56 255.50,223.09 260.55,224.85 265.58,226.75 270.57,228.67 275.52,230.46 280.43,232.00 285.30,233.16 290.13,233.83 294.93,233.92 299.72,233.41 304.53,232.24 309.36,230.45 314.24,228.08 319.15,225.23 324.10,222.04 329.09,218.66 334.10,215.24 339.15,211.99 344.24,209.04 349.36,206.55 354.53,204.64 359.72,203.39 364.93,202.82 370.13,202.93 375.30,203.64 380.43,204.86 385.52,206.46 390.57,208.29 395.58,210.21 400.55,212.09 405.50,213.81 410.43,215.30 415.33,216.49 420.24,217.36 425.14,217.93 427.81,218.10"/>
    </edge>
    <edge id="b3_a3" from="b3" to="a3" priority="2" type="main" shape="220.00,440.00 215.00,439.98 210.00,439.86 205.00,439.55 200.00,438.97 195.00,438.08 190.00,436.87 185.00,435.36 180.00,433.62 175.00,431.73 170.00,429.81 165.00,428.00 160.00,426.43 155.00,425.24 150.00,424.55 145.00,424.45 140.00,424.99 135.00,426.20 130.00,428.05 125.00,430.48 120.00,433.38 115.00,436.60 110.00,440.00 105.00,443.40 100.00,446.62 95.00,449.52 90.00,451.95 85.00,453.80 80.00,455.01 75.00,455.55 70.00,455.45 65.00,454.76 60.00,453.57 55.00,452.00 50.00,450.19 45.00,448.27 40.00,446.38 35.00,444.64 30.00,443.13 25.00,441.92 20.00,441.03 15.00,440.45 10.00,440.14 5.00,440.02 0.00,440.00">
        <lane id="b3_a3_0" index="0" allow="pedestrian" speed="11.11" length="207.79" width="2.00" shape="207.79,443.98 204.62,443.78 199.38,443.18 194.13,442.24 188.88,440.97 183.69,439.40 178.55,437.62 173.49,435.70 168.51,433.79 163.64,432.03 158.87,430.53 154.22,429.42 149.67,428.79 145.19,428.70 140.73,429.19 136.24,430.27 131.67,431.96 127.00,434.23 122.22,437.01 117.35,440.14 112.39,443.51 107.35,446.94 102.22,450.25 97.00,453.27 91.67,455.86 86.24,457.87 80.73,459.21 75.19,459.80 69.67,459.69 64.22,458.94 58.87,457.67 53.64,456.03 48.51,454.17 43.49,452.24 38.55,450.38 33.69,448.68 28.88,447.23 24.13,446.08 19.38,445.24 14.62,444.68 12.12,444.53"/>
        <lane id="b3_a3_1" index="1" disallow="pedestrian" speed="11.11" length="207.79" width="3.25" shape="207.80,441.35 204.86,441.17 199.76,440.58 194.67,439.67 189.57,438.44 184.50,436.91 179.45,435.15 174.42,433.25 169.43,431.33 164.48,429.54 159.57,428.00 154.70,426.84 149.87,426.17 145.07,426.08 140.28,426.59 135.47,427.76 130.64,429.55 125.76,431.92 120.85,434.77 115.90,437.96 110.91,441.34 105.90,444.76 100.85,448.01 95.76,450.96 90.64,453.45 85.47,455.36 80.28,456.61 75.07,457.18 69.87,457.07 64.70,456.36 59.57,455.14 54.48,453.54 49.43,451.71 44.42,449.79 39.45,447.91 34.50,446.19 29.57,444.70 24.67,443.51 19.76,442.64 14.86,442.07 12.14,441.90"/>
    </edge>
    <edge id="b3_b2" from="b3" to="b2" priority="1" type="side" shape="220.00,440.00 219.86,435.00 219.43,430.00 218.73,425.00 217.78,420.00 216.58,415.00 215.17,410.00 213.57,405.00 211.82,400.00 209.94,395.00 207.99,390.00 206.00,385.00 204.01,380.00 202.06,375.00 200.18,370.00 198.43,365.00 196.83,360.00 195.42,355.00 194.22,350.00 193.27,345.00 192.57,340.00 192.14,335.00 192.00,330.00 192.14,325.00 192.57,320.00 193.27,315.00 194.22,310.00 195.42,305.00 196.83,300.00 198.43,295.00 200.18,290.00 202.06,285.00 204.01,280.00 206.00,275.00 207.99,270.00 209.94,265.00 211.82,260.00 213.57,255.00 215.17,250.00 216.58,245.00 217.78,240.00 218.73,235.00 219.43,230.00 219.86,225.00 220.00,220.00">
        <lane id="b3_b2_0" index="0" allow="pedestrian" speed="11.11" length="203.85" width="2.00" shape="215.07,427.74 214.78,425.65 213.87,420.84 212.71,416.01 211.34,411.15 209.78,406.27 208.06,401.36 206.20,396.43 204.27,391.47 202.28,386.48 200.29,381.47 198.32,376.43 196.42,371.36 194.64,366.27 193.00,361.15 191.55,356.01 190.31,350.84 189.32,345.65 188.59,340.45 188.14,335.23 188.00,330.00 188.14,324.77 188.59,319.55 189.32,314.35 190.31,309.16 191.55,303.99 193.00,298.85 194.64,293.73 196.42,288.64 198.32,283.57 200.29,278.53 202.28,273.52 204.27,268.53 206.20,263.57 208.06,258.64 209.78,253.73 211.34,248.85 212.71,243.99 213.87,239.16 214.78,234.35 215.07,232.26"/>
        <lane id="b3_b2_1" index="1" disallow="pedestrian" speed="11.11" length="203.85" width="3.00" shape="217.59,427.67 217.25,425.24 216.31,420.32 215.13,415.38 213.73,410.43 212.15,405.48 210.41,400.51 208.54,395.54 206.59,390.55 204.61,385.55 202.61,380.55 200.66,375.54 198.77,370.51 197.01,365.48 195.39,360.43 193.97,355.38 192.75,350.32 191.79,345.24 191.08,340.17 190.64,335.09 190.50,330.00 190.64,324.91 191.08,319.83 191.79,314.76 192.75,309.68 193.97,304.62 195.39,299.57 197.01,294.52 198.77,289.49 200.66,284.46 202.61,279.45 204.61,274.45 206.59,269.45 208.54,264.46 210.41,259.49 212.15,254.52 213.73,249.57 215.13,244.62 216.31,239.68 217.25,234.76 217.59,232.33"/>
    </edge>
    <edge id="b3_b4" from="b3" to="b4" priority="1" type="side" shape="220.00,440.00 220.14,445.00 220.57,450.00 221.27,455.00 222.22,460.00 223.42,465.00 224.83,470.00 226.43,475.00 228.18,480.00 230.06,485.00 232.01,490.00 234.00,495.00 235.99,500.00 237.94,505.00 239.82,510.00 241.57,515.00 243.17,520.00 244.58,525.00 245.78,530.00 246.73,535.00 247.43,540.00 247.86,545.00 248.00,550.00 247.86,555.00 247.43,560.00 246.73,565.00 245.78,570.00 244.58,575.00 243.17,580.00 241.57,585.00 239.82,590.00 237.94,595.00 235.99,600.00 234.00,605.00 232.01,610.00 230.06,615.00 228.18,620.00 226.43,625.00 224.83,630.00 223.42,635.00 222.22,640.00 221.27,645.00 220.57,650.00 220.14,655.00 220.00,660.00">
        <lane id="b3_b4_0" index="0" allow="pedestrian" speed="11.11" length="203.80" width="2.00" shape="224.92,452.21 225.22,454.35 226.13,459.16 227.29,463.99 228.66,468.85 230.22,473.73 231.94,478.64 233.80,483.57 235.73,488.53 237.72,493.52 239.71,498.53 241.68,503.57 243.58,508.64 245.36,513.73 247.00,518.85 248.45,523.99 249.69,529.16 250.68,534.35 251.41,539.55 251.86,544.77 252.00,550.00 251.86,555.23 251.41,560.45 250.68,565.65 249.69,570.84 248.45,576.01 247.00,581.15 245.36,586.27 243.58,591.36 241.68,596.43 239.71,601.47 237.72,606.48 235.73,611.47 233.80,616.43 231.94,621.36 230.22,626.27 228.66,631.15 227.29,636.01 226.13,640.84 225.22,645.65 224.94,647.64"/>
        <lane id="b3_b4_1" index="1" disallow="pedestrian" speed="11.11" length="203.80" width="3.00" shape="222.40,452.28 222.75,454.76 223.69,459.68 224.87,464.62 226.27,469.57 227.85,474.52 229.59,479.49 231.46,484.46 233.41,489.45 235.39,494.45 237.39,499.45 239.34,504.46 241.23,509.49 242.99,514.52 244.61,519.57 246.03,524.62 247.25,529.68 248.21,534.76 248.92,539.83 249.36,544.91 249.50,550.00 249.36,555.09 248.92,560.17 248.21,565.24 247.25,570.32 246.03,575.38 244.61,580.43 242.99,585.48 241.23,590.51 239.34,595.54 237.39,600.55 235.39,605.55 233.41,610.55 231.46,615.54 229.59,620.51 227.85,625.48 226.27,630.43 224.87,635.38 223.69,640.32 222.75,645.24 222.42,647.57"/>
    </edge>
    <edge id="b3_c3" from="b3" to="c3" priority="2" type="main" shape="220.00,440.00 225.00,439.98 230.00,439.86 235.00,439.55 240.00,438.97 245.00,438.08 250.00,436.87 255.00,435.36 260.00,433.62 265.00,431.73 270.00,429.81 275.00,428.00 280.00,426.43 285.00,425.24 290.00,424.55 295.00,424.45 300.00,424.99 305.00,426.20 310.00,428.05 315.00,430.48 320.00,433.38 325.00,436.60 330.00,440.00 335.00,443.40 340.00,446.62 345.00,449.52 350.00,451.95 355.00,453.80 360.00,455.01 365.00,455.55 370.00,455.45 375.00,454.76 380.00,453.57 385.00,452.00 390.00,450.19 395.00,448.27 400.00,446.38 405.00,444.64 410.00,443.13 415.00,441.92 420.00,441.03 425.00,440.45 430.00,440.14 435.00,440.02 440.00,440.00">
        <lane id="b3_c3_0" index="0" allow="pedestrian" speed="11.11" length="207.78" width="2.00" shape="232.13,435.47 234.62,435.32 239.38,434.76 244.13,433.92 248.88,432.77 253.69,431.32 258.55,429.62 263.49,427.76 268.51,425.83 273.64,423.97 278.87,422.33 284.22,421.06 289.67,420.31 295.19,420.20 300.73,420.79 306.24,422.13 311.67,424.14 317.00,426.73 322.22,429.75 327.35,433.06 332.39,436.49 337.35,439.86 342.22,442.99 347.00,445.77 351.67,448.04 356.24,449.73 360.73,450.81 365.19,451.30 369.67,451.21 374.22,450.58 378.87,449.47 383.64,447.97 388.51,446.21 393.49,444.30 398.55,442.38 403.69,440.60 408.88,439.03 414.13,437.76 419.38,436.82 424.62,436.22 427.79,436.02"/>
        <lane id="b3_c3_1" index="1" disallow="pedestrian" speed="11.11" length="207.78" width="3.25" shape="232.14,438.10 234.86,437.93 239.76,437.36 244.67,436.49 249.57,435.30 254.50,433.81 259.45,432.09 264.42,430.21 269.43,428.29 274.48,426.46 279.57,424.86 284.70,423.64 289.87,422.93 295.07,422.82 300.28,423.39 305.47,424.64 310.64,426.55 315.76,429.04 320.85,431.99 325.90,435.24 330.91,438.66 335.90,442.04 340.85,445.23 345.76,448.08 350.64,450.45 355.47,452.24 360.28,453.41 365.07,453.92 369.87,453.83 374.70,453.16 379.57,452.00 384.48,450.46 389.43,448.67 394.42,446.75 399.45,444.85 404.50,443.09 409.57,441.56 414.67,440.33 419.76,439.42 424.86,438.83 427.80,438.65"/>
    </edge>
    <edge id="b4_a4" from="b4" to="a4" priority="2" type="main" shape="220.00,660.00 215.00,659.90 210.00,659.59 205.00,659.10 200.00,658.41 195.00,657.56 190.00,656.55 185.00,655.41 180.00,654.15 175.00,652.82 170.00,651.42 165.00,650.00 160.00,648.58 155.00,647.18 150.00,645.85 145.00,644.59 140.00,643.45 135.00,642.44 130.00,641.59 125.00,640.90 120.00,640.41 115.00,640.10 110.00,640.00 105.00,640.10 100.00,640.41 95.00,640.90 90.00,641.59 85.00,642.44 80.00,643.45 75.00,644.59 70.00,645.85 65.00,647.18 60.00,648.58 55.00,650.00 50.00,651.42 45.00,652.82 40.00,654.15 35.00,655.41 30.00,656.55 25.00,657.56 20.00,658.41 15.00,659.10 10.00,659.59 5.00,659.90 0.00,660.00">
        <lane id="b4_a4_0" index="0" allow="pedestrian" speed="11.11" length="200.10" width="2.00" shape="207.98,663.66 204.50,663.32 199.35,662.61 194.22,661.74 189.11,660.71 184.01,659.54 178.93,658.26 173.88,656.92 168.85,655.51 163.84,654.09 158.85,652.67 153.88,651.28 148.93,649.96 144.01,648.72 139.11,647.61 134.22,646.62 129.35,645.79 124.50,645.12 119.66,644.65 114.83,644.35 110.00,644.25 105.17,644.35 100.34,644.65 95.50,645.12 90.65,645.79 85.78,646.62 80.89,647.61 75.99,648.72 71.07,649.96 66.12,651.28 61.15,652.67 56.16,654.09 51.15,655.51 46.12,656.92 41.07,658.26 35.99,659.54 30.89,660.71 25.78,661.74 20.65,662.61 15.50,663.32 12.30,663.63"/>
        <lane id="b4_a4_1" index="1" disallow="pedestrian" speed="11.11" length="200.10" width="3.25" shape="208.03,661.03 204.81,660.71 199.75,660.02 194.70,659.16 189.66,658.14 184.62,656.99 179.59,655.72 174.57,654.39 169.56,652.98 164.56,651.56 159.56,650.14 154.57,648.75 149.59,647.42 144.62,646.17 139.66,645.04 134.70,644.04 129.75,643.20 124.81,642.51 119.87,642.03 114.93,641.72 110.00,641.63 105.07,641.72 100.13,642.03 95.19,642.51 90.25,643.20 85.30,644.04 80.34,645.04 75.38,646.17 70.41,647.42 65.43,648.75 60.44,650.14 55.44,651.56 50.44,652.98 45.43,654.39 40.41,655.72 35.38,656.99 30.34,658.14 25.30,659.16 20.25,660.02 15.19,660.71 12.25,661.00"/>
    </edge>
    <edge id="b4_b3" from="b4" to="b3" priority="1" type="side" shape="220.00,660.00 220.14,655.00 220.57,650.00 221.27,645.00 222.22,640.00 223.42,635.00 224.83,630.00 226.43,625.00 228.18,620.00 230.06,615.00 232.01,610.00 234.00,605.00 235.99,600.00 237.94,595.00 239.82,590.00 241.57,585.00 243.17,580.00 244.58,575.00 245.78,570.00 246.73,565.00 247.43,560.00 247.86,555.00 248.00,550.00 247.86,545.00 247.43,540.00 246.73,535.00 245.78,530.00 244.58,525.00 243.17,520.00 241.57,515.00 239.82,510.00 237.94,505.00 235.99,500.00 234.00,495.00 232.01,490.00 230.06,485.00 228.18,480.00 226.43,475.00 224.83,470.00 223.42,465.00 222.22,460.00 221.27,455.00 220.57,450.00 220.14,445.00 220.00,440.00">
        <lane id="b4_b3_0" index="0" allow="pedestrian" speed="11.11" length="203.49" width="2.00" shape="216.89,647.41 217.32,644.35 218.31,639.16 219.55,633.99 221.00,628.85 222.64,623.73 224.42,618.64 226.32,613.57 228.29,608.53 230.28,603.52 232.27,598.53 234.20,593.57 236.06,588.64 237.78,583.73 239.34,578.85 240.71,573.99 241.87,569.16 242.78,564.35 243.45,559.55 243.86,554.77 244.00,550.00 243.86,545.23 243.45,540.45 242.78,535.65 241.87,530.84 240.71,526.01 239.34,521.15 237.78,516.27 236.06,511.36 234.20,506.43 232.27,501.47 230.28,496.48 228.29,491.47 226.32,486.43 224.42,481.36 222.64,476.27 221.00,471.15 219.55,466.01 218.31,460.84 217.32,455.65 216.87,452.44"/>
        <lane id="b4_b3_1" index="1" disallow="pedestrian" speed="11.11" length="203.49" width="3.00" shape="219.41,647.49 219.79,644.76 220.75,639.68 221.97,634.62 223.39,629.57 225.01,624.52 226.77,619.49 228.66,614.46 230.61,609.45 232.61,604.45 234.59,599.45 236.54,594.46 238.41,589.49 240.15,584.52 241.73,579.57 243.13,574.62 244.31,569.68 245.25,564.76 245.94,559.83 246.36,554.91 246.50,550.00 246.36,545.09 245.94,540.17 245.25,535.24 244.31,530.32 243.13,525.38 241.73,520.43 240.15,515.48 238.41,510.51 236.54,505.54 234.59,500.55 232.61,495.55 230.61,490.55 228.66,485.54 226.77,480.51 225.01,475.48 223.39,470.43 221.97,465.38 220.75,460.32 219.79,455.24 219.39,452.37"/>
    </edge>
    <edge id="b4_c4" from="b4" to="c4" priority="2" type="main" shape="220.00,660.00 225.00,659.90 230.00,659.59 235.00,659.10 240.00,658.41 245.00,657.56 250.00,656.55 255.00,655.41 260.00,654.15 265.00,652.82 270.00,651.42 275.00,650.00 280.00,648.58 285.00,647.18 290.00,645.85 295.00,644.59 300.00,643.45 305.00,642.44 310.00,641.59 315.00,640.90 320.00,640.41 325.00,640.10 330.00,640.00 335.00,640.10 340.00,640.41 345.00,640.90 350.00,641.59 355.00,642.44 360.00,643.45 365.00,644.59 370.00,645.85 375.00,647.18 380.00,648.58 385.00,650.00 390.00,651.42 395.00,652.82 400.00,654.15 405.00,655.41 410.00,656.55 415.00,657.56 420.00,658.41 425.00,659.10 430.00,659.59 435.00,659.90 440.00,660.00">
        <lane id="b4_c4_0" index="0" allow="pedestrian" speed="11.11" length="199.94" width="2.00" shape="232.19,655.11 234.50,654.88 239.35,654.21 244.22,653.38 249.11,652.39 254.01,651.28 258.93,650.04 263.88,648.72 268.85,647.33 273.84,645.91 278.85,644.49 283.88,643.08 288.93,641.74 294.01,640.46 299.11,639.29 304.22,638.26 309.35,637.39 314.50,636.68 319.66,636.17 324.83,635.85 330.00,635.75 335.17,635.85 340.34,636.17 345.50,636.68 350.65,637.39 355.78,638.26 360.89,639.29 365.99,640.46 371.07,641.74 376.12,643.08 381.15,644.49 386.16,645.91 391.15,647.33 396.12,648.72 401.07,650.04 405.99,651.28 410.89,652.39 415.78,653.38 420.65,654.21 425.50,654.88 427.81,655.11"/>
        <lane id="b4_c4_1" index="1" disallow="pedestrian" speed="11.11" length="199.94" width="3.25" shape="232.24,657.74 234.81,657.49 239.75,656.80 244.70,655.96 249.66,654.96 254.62,653.83 259.59,652.58 264.57,651.25 269.56,649.86 274.56,648.44 279.56,647.02 284.57,645.61 289.59,644.28 294.62,643.01 299.66,641.86 304.70,640.84 309.75,639.98 314.81,639.29 319.87,638.79 324.93,638.48 330.00,638.37 335.07,638.48 340.13,638.79 345.19,639.29 350.25,639.98 355.30,640.84 360.34,641.86 365.38,643.01 370.41,644.28 375.43,645.61 380.44,647.02 385.44,648.44 390.44,649.86 395.43,651.25 400.41,652.58 405.38,653.83 410.34,654.96 415.30,655.96 420.25,656.80 425.19,657.49 427.76,657.74"/>
    </edge>
    <edge id="c1_b1" from="c1" to="b1" priority="2" type="main" shape="440.00,0.00 435.00,0.10 430.00,0.41 425.00,0.90 420.00,1.59 415.00,2.44 410.00,3.45 405.00,4.59 400.00,5.85 395.00,7.18 390.00,8.58 385.00,10.00 380.00,11.42 375.00,12.82 370.00,14.15 365.00,15.41 360.00,16.55 355.00,17.56 350.00,18.41 345.00,19.10 340.00,19.59 335.00,19.90 330.00,20.00 325.00,19.90 320.00,19.59 315.00,19.10 310.00,18.41 305.00,17.56 300.00,16.55 295.00,15.41 290.00,14.15 285.00,12.82 280.00,11.42 275.00,10.00 270.00,8.58 265.00,7.18 260.00,5.85 255.00,4.59 250.00,3.45 245.00,2.44 240.00,1.59 235.00,0.90 230.00,0.41 225.00,0.10 220.00,0.00">
        <lane id="c1_b1_0" index="0" allow="pedestrian" speed="11.11" length="199.94" width="2.00" shape="427.81,4.89 425.50,5.12 420.65,5.79 415.78,6.62 410.89,7.61 405.99,8.72 401.07,9.96 396.12,11.28 391.15,12.67 386.16,14.09 381.15,15.51 376.12,16.92 371.07,18.26 365.99,19.54 360.89,20.71 355.78,21.74 350.65,22.61 345.50,23.32 340.34,23.83 335.17,24.15 330.00,24.25 324.83,24.15 319.66,23.83 314.50,23.32 309.35,22.61 304.22,21.74 299.11,20.71 294.01,19.54 288.93,18.26 283.88,16.92 278.85,15.51 273.84,14.09 268.85,12.67 263.88,11.28 258.93,9.96 254.01,8.72 249.11,7.61 244.22,6.62 239.35,5.79 234.50,5.12 232.19,4.89"/>
        <lane id="c1_b1_1" index="1" disallow="pedestrian" speed="11.11" length="199.94" width="3.25" shape="427.76,2.26 425.19,2.51 420.25,3.20 415.30,4.04 410.34,5.04 405.38,6.17 400.41,7.42 395.43,8.75 390.44,10.14 385.44,11.56 380.44,12.98 375.43,14.39 370.41,15.72 365.38,16.99 360.34,18.14 355.30,19.16 350.25,20.02 345.19,20.71 340.13,21.21 335.07,21.52 330.00,21.63 324.93,21.52 319.87,21.21 314.81,20.71 309.75,20.02 304.70,19.16 299.66,18.14 294.62,16.99 289.59,15.72 284.57,14.39 279.56,12.98 274.56,11.56 269.56,10.14 264.57,8.75 259.59,7.42 254.62,6.17 249.66,5.04 244.70,4.04 239.75,3.20 234.81,2.51 232.24,2.26"/>
    </edge>
    <edge id="c1_c2" from="c1" to="c2" priority="1" type="side" shape="440.00,0.00 439.86,5.00 439.43,10.00 438.73,15.00 437.78,20.00 436.58,25.00 435.17,30.00 433.57,35.00 431.82,40.00 429.94,45.00 427.99,50.00 426.00,55.00 424.01,60.00 422.06,65.00 420.18,70.00 418.43,75.00 416.83,80.00 415.42,85.00 414.22,90.00 413.27,95.00 412.57,100.00 412.14,105.00 412.00,110.00 412.14,115.00 412.57,120.00 413.27,125.00 414.22,130.00 415.42,135.00 416.83,140.00 418.43,145.00 420.18,150.00 422.06,155.00 424.01,160.00 426.00,165.00 427.99,170.00 429.94,175.00 431.82,180.00 433.57,185.00 435.17,190.00 436.58,195.00 437.78,200.00 438.73,205.00 439.43,210.00 439.86,215.00 440.00,220.00">
        <lane id="c1_c2_0" index="0" allow="pedestrian" speed="11.11" length="203.44" width="2.00" shape="443.11,12.59 442.68,15.65 441.69,20.84 440.45,26.01 439.00,31.15 437.36,36.27 435.58,41.36 433.68,46.43 431.71,51.47 429.72,56.48 427.73,61.47 425.80,66.43 423.94,71.36 422.22,76.27 420.66,81.15 419.29,86.01 418.13,90.84 417.22,95.65 416.55,100.45 416.14,105.23 416.00,110.00 416.14,114.77 416.55,119.55 417.22,124.35 418.13,129.16 419.29,133.99 420.66,138.85 422.22,143.73 423.94,148.64 425.80,153.57 427.73,158.53 429.72,163.52 431.71,168.53 433.68,173.57 435.58,178.64 437.36,183.73 439.00,188.85 440.45,193.99 441.69,199.16 442.68,204.35 443.12,207.51"/>
        <lane id="c1_c2_1" index="1" disallow="pedestrian" speed="11.11" length="203.44" width="3.00" shape="440.59,12.51 440.21,15.24 439.25,20.32 438.03,25.38 436.61,30.43 434.99,35.48 433.23,40.51 431.34,45.54 429.39,50.55 427.39,55.55 425.41,60.55 423.46,65.54 421.59,70.51 419.85,75.48 418.27,80.43 416.87,85.38 415.69,90.32 414.75,95.24 414.06,100.17 413.64,105.09 413.50,110.00 413.64,114.91 414.06,119.83 414.75,124.76 415.69,129.68 416.87,134.62 418.27,139.57 419.85,144.52 421.59,149.49 423.46,154.46 425.41,159.45 427.39,164.45 429.39,169.45 431.34,174.46 433.23,179.49 434.99,184.52 436.61,189.57 438.03,194.62 439.25,199.68 440.21,204.76 440.61,207.58"/>
    </edge>
    <edge id="c1_d1" from="c1" to="d1" priority="2" type="main" shape="440.00,0.00 445.00,0.10 450.00,0.41 455.00,0.90 460.00,1.59 465.00,2.44 470.00,3.45 475.00,4.59 480.00,5.85 485.00,7.18 490.00,8.58 495.00,10.00 500.00,11.42 505.00,12.82 510.00,14.15 515.00,15.41 520.00,16.55 525.00,17.56 530.00,18.41 535.00,19.10 540.00,19.59 545.00,19.90 550.00,20.00 555.00,19.90 560.00,19.59 565.00,19.10 570.00,18.41 575.00,17.56 580.00,16.55 585.00,15.41 590.00,14.15 595.00,12.82 600.00,11.42 605.00,10.00 610.00,8.58 615.00,7.18 620.00,5.85 625.00,4.59 630.00,3.45 635.00,2.44 640.00,1.59 645.00,0.90 650.00,0.41 655.00,0.10 660.00,0.00">
        <lane id="c1_d1_0" index="0" allow="pedestrian" speed="11.11" length="200.10" width="2.00" shape="452.02,-3.66 455.50,-3.32 460.65,-2.61 465.78,-1.74 470.89,-0.71 475.99,0.46 481.07,1.74 486.12,3.08 491.15,4.49 496.16,5.91 501.15,7.33 506.12,8.72 511.07,10.04 515.99,11.28 520.89,12.39 525.78,13.38 530.65,14.21 535.50,14.88 540.34,15.35 545.17,15.65 550.00,15.75 554.83,15.65 559.66,15.35 564.50,14.88 569.35,14.21 574.22,13.38 579.11,12.39 584.01,11.28 588.93,10.04 593.88,8.72 598.85,7.33 603.84,5.91 608.85,4.49 613.88,3.08 618.93,1.74 624.01,0.46 629.11,-0.71 634.22,-1.74 639.35,-2.61 644.50,-3.32 647.70,-3.63"/>
        <lane id="c1_d1_1" index="1" disallow="pedestrian" speed="11.11" length="200.10" width="3.25" shape="451.97,-1.03 455.19,-0.71 460.25,-0.02 465.30,0.84 470.34,1.86 475.38,3.01 480.41,4.28 485.43,5.61 490.44,7.02 495.44,8.44 500.44,9.86 505.43,11.25 510.41,12.58 515.38,13.83 520.34,14.96 525.30,15.96 530.25,16.80 535.19,17.49 540.13,17.97 545.07,18.28 550.00,18.37 554.93,18.28 559.87,17.97 564.81,17.49 569.75,16.80 574.70,15.96 579.66,14.96 584.62,13.83 589.59,12.58 594.57,11.25 599.56,9.86 604.56,8.44 609.56,7.02 614.57,5.61 619.59,4.28 624.62,3.01 629.66,1.86 634.70,0.84 639.75,-0.02 644.81,-0.71 647.75,-1.00"/>
    </edge>
    <edge id="c2_b2" from="c2" to="b2" priority="2" type="main" shape="440.00,220.00 435.00,219.98 430.00,219.86 425.00,219.55 420.00,218.97 415.00,218.08 410.00,216.87 405.00,215.36 400.00,213.62 395.00,211.73 390.00,209.81 385.00,208.00 380.00,206.43 375.00,205.24 370.00,204.55 365.00,204.45 360.00,204.99 355.00,206.20 350.00,208.05 345.00,210.48 340.00,213.38 335.00,216.60 330.00,220.00 325.00,223.40 320.00,226.62 315.00,229.52 310.00,231.95 305.00,233.80 300.00,235.01 295.00,235.55 290.00,235.45 285.00,234.76 280.00,233.57 275.00,232.00 270.00,230.19 265.00,228.27 260.00,226.38 255.00,224.64 250.00,223.13 245.00,221.92 240.00,221.03 235.00,220.45 230.00,220.14 225.00,220.02 220.00,220.00">
        <lane id="c2_b2_0" index="0" allow="pedestrian" speed="11.11" length="207.78" width="2.00" shape="427.79,223.98 424.62,223.78 419.38,223.18 414.13,222.24 408.88,220.97 403.69,219.40 398.55,217.62 393.49,215.70 388.51,213.79 383.64,212.03 378.87,210.53 374.22,209.42 369.67,208.79 365.19,208.70 360.73,209.19 356.24,210.27 351.67,211.96 347.00,214.23 342.22,217.01 337.35,220.14 332.39,223.51 327.35,226.94 322.22,230.25 317.00,233.27 311.67,235.86 306.24,237.87 300.73,239.21 295.19,239.80 289.67,239.69 284.22,238.94 278.87,237.67 273.64,236.03 268.51,234.17 263.49,232.24 258.55,230.38 253.69,228.68 248.88,227.23 244.13,226.08 239.38,225.24 234.62,224.68 232.13,224.53"/>
        <lane id="c2_b2_1" index="1" disallow="pedestrian" speed="11.11" length="207.78" width="3.25" shape="427.80,221.35 424.86,221.17 419.76,220.58 414.67,219.67 409.57,218.44 404.50,216.91 399.45,215.15 394.42,213.25 389.43,211.33 384.48,209.54 379.57,208.00 374.70,206.84 369.87,206.17 365.07,206.08 360.28,206.59 355.47,207.76 350.64,209.55 345.76,211.92 340.85,214.77 335.90,217.96 330.91,221.34 325.90,224.76 320.85,228.01 315.76,230.96 310.64,233.45 305.47,235.36 300.28,236.61 295.07,237.18 289.87,237.07 284.70,236.36 279.57,235.14 274.48,233.54 269.43,231.71 264.42,229.79 259.45,227.91 254.50,226.19 249.57,224.70 244.67,223.51 239.76,222.64 234.86,222.07 232.14,221.90"/>
    </edge>
    <edge id="c2_c1" from="c2" to="c1" priority="1" type="side" shape="440.00,220.00 439.86,215.00 439.43,210.00 438.73,205.00 437.78,200.00 436.58,195.00 435.17,190.00 433.57,185.00 431.82,180.00 429.94,175.00 427.99,170.00 426.00,165.00 424.01,160.00 422.06,155.00 420.18,150.00 418.43,145.00 416.83,140.00 415.42,135.00 414.22,130.00 413.27,125.00 412.57,120.00 412.14,115.00 412.00,110.00 412.14,105.00 412.57,100.00 413.27,95.00 414.22,90.00 415.42,85.00 416.83,80.00 418.43,75.00 420.18,70.00 422.06,65.00 424.01,60.00 426.00,55.00 427.99,50.00 429.94,45.00 431.82,40.00 433.57,35.00 435.17,30.00 436.58,25.00 437.78,20.00 438.73,15.00 439.43,10.00 439.86,5.00 440.00,0.00">
        <lane id="c2_c1_0" index="0" allow="pedestrian" speed="11.11" length="203.75" width="2.00" shape="435.07,207.74 434.78,205.65 433.87,200.84 432.71,196.01 431.34,191.15 429.78,186.27 428.06,181.36 426.20,176.43 424.27,171.47 422.28,166.48 420.29,161.47 418.32,156.43 416.42,151.36 414.64,146.27 413.00,141.15 411.55,136.01 410.31,130.84 409.32,125.65 408.59,120.45 408.14,115.23 408.00,110.00 408.14,104.77 408.59,99.55 409.32,94.35 410.31,89.16 411.55,83.99 413.00,78.85 414.64,73.73 416.42,68.64 418.32,63.57 420.29,58.53 422.28,53.52 424.27,48.53 426.20,43.57 428.06,38.64 429.78,33.73 431.34,28.85 432.71,23.99 433.87,19.16 434.78,14.35 435.06,12.36"/>
        <lane id="c2_c1_1" index="1" disallow="pedestrian" speed="11.11" length="203.75" width="3.00" shape="437.59,207.67 437.25,205.24 436.31,200.32 435.13,195.38 433.73,190.43 432.15,185.48 430.41,180.51 428.54,175.54 426.59,170.55 424.61,165.55 422.61,160.55 420.66,155.54 418.77,150.51 417.01,145.48 415.39,140.43 413.97,135.38 412.75,130.32 411.79,125.24 411.08,120.17 410.64,115.09 410.50,110.00 410.64,104.91 411.08,99.83 411.79,94.76 412.75,89.68 413.97,84.62 415.39,79.57 417.01,74.52 418.77,69.49 420.66,64.46 422.61,59.45 424.61,54.45 426.59,49.45 428.54,44.46 430.41,39.49 432.15,34.52 433.73,29.57 435.13,24.62 436.31,19.68 437.25,14.76 437.58,12.43"/>
    </edge>
    <edge id="c2_c3" from="c2" to="c3" priority="1" type="side" shape="440.00,220.00 440.14,225.00 440.57,230.00 441.27,235.00 442.22,240.00 443.42,245.00 444.83,250.00 446.43,255.00 448.18,260.00 450.06,265.00 452.01,270.00 454.00,275.00 455.99,280.00 457.94,285.00 459.82,290.00 461.57,295.00 463.17,300.00 464.58,305.00 465.78,310.00 466.73,315.00 467.43,320.00 467.86,325.00 468.00,330.00 467.86,335.00 467.43,340.00 466.73,345.00 465.78,350.00 464.58,355.00 463.17,360.00 461.57,365.00 459.82,370.00 457.94,375.00 455.99,380.00 454.00,385.00 452.01,390.00 450.06,395.00 448.18,400.00 446.43,405.00 444.83,410.00 443.42,415.00 442.22,420.00 441.27,425.00 440.57,430.00 440.14,435.00 440.00,440.00">
        <lane id="c2_c3_0" index="0" allow="pedestrian" speed="11.11" length="203.94" width="2.00" shape="444.92,232.21 445.22,234.35 446.13,239.16 447.29,243.99 448.66,248.85 450.22,253.73 451.94,258.64 453.80,263.57 455.73,268.53 457.72,273.52 459.71,278.53 461.68,283.57 463.58,288.64 465.36,293.73 467.00,298.85 468.45,303.99 469.69,309.16 470.68,314.35 471.41,319.55 471.86,324.77 472.00,330.00 471.86,335.23 471.41,340.45 470.68,345.65 469.69,350.84 468.45,356.01 467.00,361.15 465.36,366.27 463.58,371.36 461.68,376.43 459.71,381.47 457.72,386.48 455.73,391.47 453.80,396.43 451.94,401.36 450.22,406.27 448.66,411.15 447.29,416.01 446.13,420.84 445.22,425.65 444.92,427.79"/>
        <lane id="c2_c3_1" index="1" disallow="pedestrian" speed="11.11" length="203.94" width="3.00" shape="442.40,232.28 442.75,234.76 443.69,239.68 444.87,244.62 446.27,249.57 447.85,254.52 449.59,259.49 451.46,264.46 453.41,269.45 455.39,274.45 457.39,279.45 459.34,284.46 461.23,289.49 462.99,294.52 464.61,299.57 466.03,304.62 467.25,309.68 468.21,314.76 468.92,319.83 469.36,324.91 469.50,330.00 469.36,335.09 468.92,340.17 468.21,345.24 467.25,350.32 466.03,355.38 464.61,360.43 462.99,365.48 461.23,370.51 459.34,375.54 457.39,380.55 455.39,385.55 453.41,390.55 451.46,395.54 449.59,400.51 447.85,405.48 446.27,410.43 444.87,415.38 443.69,420.32 442.75,425.24 442.40,427.72"/>
    </edge>
    <edge id="c2_d2" from="c2" to="d2" priority="2" type="main" shape="440.00,220.00 445.00,219.98 450.00,219.86 455.00,219.55 460.00,218.97 465.00,218.08 470.00,216.87 475.00,215.36 480.00,213.62 485.00,211.73 490.00,209.81 495.00,208.00 500.00,206.43 505.00,205.24 510.00,204.55 515.00,204.45 520.00,204.99 525.00,206.20 530.00,208.05 535.00,210.48 540.00,213.38 545.00,216.60 550.00,220.00 555.00,223.40 560.00,226.62 565.00,229.52 570.00,231.95 575.00,233.80 580.00,235.01 585.00,235.55 590.00,235.45 595.00,234.76 600.00,233.57 605.00,232.00 610.00,230.19 615.00,228.27 620.00,226.38 625.00,224.64 630.00,223.13 635.00,221.92 640.00,221.03 645.00,220.45 650.00,220.14 655.00,220.02 660.00,220.00">
        <lane id="c2_d2_0" index="0" allow="pedestrian" speed="11.11" length="207.83" width="2.00" shape="452.13,215.47 454.62,215.32 459.38,214.76 464.13,213.92 468.88,212.77 473.69,211.32 478.55,209.62 483.49,207.76 488.51,205.83 493.64,203.97 498.87,202.33 504.22,201.06 509.67,200.31 515.19,200.20 520.73,200.79 526.24,202.13 531.67,204.14 537.00,206.73 542.22,209.75 547.35,213.06 552.39,216.49 557.35,219.86 562.22,222.99 567.00,225.77 571.67,228.04 576.24,229.73 580.73,230.81 585.19,231.30 589.67,231.21 594.22,230.58 598.87,229.47 603.64,227.97 608.51,226.21 613.49,224.30 618.55,222.38 623.69,220.60 628.88,219.03 634.13,217.76 639.38,216.82 644.62,216.22 647.84,216.02"/>
        <lane id="c2_d2_1" index="1" disallow="pedestrian" speed="11.11" length="207.83" width="3.25" shape="452.14,218.10 454.86,217.93 459.76,217.36 464.67,216.49 469.57,215.30 474.50,213.81 479.45,212.09 484.42,210.21 489.43,208.29 494.48,206.46 499.57,204.86 504.70,203.64 509.87,202.93 515.07,202.82 520.28,203.39 525.47,204.64 530.64,206.55 535.76,209.04 540.85,211.99 545.90,215.24 550.91,218.66 555.90,222.04 560.85,225.23 565.76,228.08 570.64,230.45 575.47,232.24 580.28,233.41 585.07,233.92 589.87,233.83 594.70,233.16 599.57,232.00 604.48,230.46 609.43,228.67 614.42,226.75 619.45,224.85 624.50,223.09 629.57,221.56 634.67,220.33 639.76,219.42 644.86,218.83 647.85,218.65"/>
    </edge>
    <edge id="c3_b3" from="c3" to="b3" priority="2" type="main" shape="440.00,440.00 435.00,440.02 430.00,440.14 425.00,440.45 420.00,441.03 415.00,441.92 410.00,443.13 405.00,444.64 400.00,446.38 395.00,448.27 390.00,450.19 385.00,452.00 380.00,453.57 375.00,454.76 370.00,455.45 365.00,455.55 360.00,455.01 355.00,453.80 350.00,451.95 345.00,449.52 340.00,446.62 335.00,443.40 330.00,440.00 325.00,436.60 320.00,433.38 315.00,430.48 310.00,428.05 305.00,426.20 300.00,424.99 295.00,424.45 290.00,424.55 285.00,425.24 280.00,426.43 275.00,428.00 270.00,429.81 265.00,431.73 260.00,433.62 255.00,435.36 250.00,436.87 245.00,438.08 240.00,438.97 235.00,439.55 230.00,439.86 225.00,439.98 220.00,440.00">
        <lane id="c3_b3_0" index="0" allow="pedestrian" speed="11.11" length="207.78" width="2.00" shape="427.82,444.53 425.38,444.68 420.62,445.24 415.87,446.08 411.12,447.23 406.31,448.68 401.45,450.38 396.51,452.24 391.49,454.17 386.36,456.03 381.13,457.67 375.78,458.94 370.33,459.69 364.81,459.80 359.27,459.21 353.76,457.87 348.33,455.86 343.00,453.27 337.78,450.25 332.65,446.94 327.61,443.51 322.65,440.14 317.78,437.01 313.00,434.23 308.33,431.96 303.76,430.27 299.27,429.19 294.81,428.70 290.33,428.79 285.78,429.42 281.13,430.53 276.36,432.03 271.49,433.79 266.51,435.70 261.45,437.62 256.31,439.40 251.12,440.97 245.87,442.24 240.62,443.18 235.38,443.78 232.17,443.98"/>
        <lane id="c3_b3_1" index="1" disallow="pedestrian" speed="11.11" length="207.78" width="3.25" shape="427.81,441.90 425.14,442.07 420.24,442.64 415.33,443.51 410.43,444.70 405.50,446.19 400.55,447.91 395.58,449.79 390.57,451.71 385.52,453.54 380.43,455.14 375.30,456.36 370.13,457.07 364.93,457.18 359.72,456.61 354.53,455.36 349.36,453.45 344.24,450.96 339.15,448.01 334.10,444.76 329.09,441.34 324.10,437.96 319.15,434.77 314.24,431.92 309.36,429.55 304.53,427.76 299.72,426.59 294.93,426.08 290.13,426.17 285.30,426.84 280.43,428.00 275.52,429.54 270.57,431.33 265.58,433.25 260.55,435.15 255.50,436.91 250.43,438.44 245.33,439.67 240.24,440.58 235.14,441.17 232.16,441.35"/>
    </edge>
    <edge id="c3_c2" from="c3" to="c2" priority="1" type="side" shape="440.00,440.00 440.14,435.00 440.57,430.00 441.27,425.00 442.22,420.00 443.42,415.00 444.83,410.00 446.43,405.00 448.18,400.00 450.06,395.00 452.01,390.00 454.00,385.00 455.99,380.00 457.94,375.00 459.82,370.00 461.57,365.00 463.17,360.00 464.58,355.00 465.78,350.00 466.73,345.00 467.43,340.00 467.86,335.00 468.00,330.00 467.86,325.00 467.43,320.00 466.73,315.00 465.78,310.00 464.58,305.00 463.17,300.00 461.57,295.00 459.82,290.00 457.94,285.00 455.99,280.00 454.00,275.00 452.01,270.00 450.06,265.00 448.18,260.00 446.43,255.00 444.83,250.00 443.42,245.00 442.22,240.00 441.27,235.00 440.57,230.00 440.14,225.00 440.00,220.00">
        <lane id="c3_c2_0" index="0" allow="pedestrian" speed="11.11" length="203.64" width="2.00" shape="436.87,427.56 437.32,424.35 438.31,419.16 439.55,413.99 441.00,408.85 442.64,403.73 444.42,398.64 446.32,393.57 448.29,388.53 450.28,383.52 452.27,378.53 454.20,373.57 456.06,368.64 457.78,363.73 459.34,358.85 460.71,353.99 461.87,349.16 462.78,344.35 463.45,339.55 463.86,334.77 464.00,330.00 463.86,325.23 463.45,320.45 462.78,315.65 461.87,310.84 460.71,306.01 459.34,301.15 457.78,296.27 456.06,291.36 454.20,286.43 452.27,281.47 450.28,276.48 448.29,271.47 446.32,266.43 444.42,261.36 442.64,256.27 441.00,251.15 439.55,246.01 438.31,240.84 437.32,235.65 436.87,232.44"/>
        <lane id="c3_c2_1" index="1" disallow="pedestrian" speed="11.11" length="203.64" width="3.00" shape="439.39,427.63 439.79,424.76 440.75,419.68 441.97,414.62 443.39,409.57 445.01,404.52 446.77,399.49 448.66,394.46 450.61,389.45 452.61,384.45 454.59,379.45 456.54,374.46 458.41,369.49 460.15,364.52 461.73,359.57 463.13,354.62 464.31,349.68 465.25,344.76 465.94,339.83 466.36,334.91 466.50,330.00 466.36,325.09 465.94,320.17 465.25,315.24 464.31,310.32 463.13,305.38 461.73,300.43 460.15,295.48 458.41,290.51 456.54,285.54 454.59,280.55 452.61,275.55 450.61,270.55 448.66,265.54 446.77,260.51 445.01,255.48 443.39,250.43 441.97,245.38 440.75,240.32 439.79,235.24 439.39,232.37"/>
    </edge>
    <edge id="c3_c4" from="c3" to="c4" priority="1" type="side" shape="440.00,440.00 439.86,445.00 439.43,450.00 438.73,455.00 437.78,460.00 436.58,465.00 435.17,470.00 433.57,475.00 431.82,480.00 429.94,485.00 427.99,490.00 426.00,495.00 424.01,500.00 422.06,505.00 420.18,510.00 418.43,515.00 416.83,520.00 415.42,525.00 414.22,530.00 413.27,535.00 412.57,540.00 412.14,545.00 412.00,550.00 412.14,555.00 412.57,560.00 413.27,565.00 414.22,570.00 415.42,575.00 416.83,580.00 418.43,585.00 420.18,590.00 422.06,595.00 424.01,600.00 426.00,605.00 427.99,610.00 429.94,615.00 431.82,620.00 433.57,625.00 435.17,630.00 436.58,635.00 437.78,640.00 438.73,645.00 439.43,650.00 439.86,655.00 440.00,660.00">
        <lane id="c3_c4_0" index="0" allow="pedestrian" speed="11.11" length="203.44" width="2.00" shape="443.12,452.49 442.68,455.65 441.69,460.84 440.45,466.01 439.00,471.15 437.36,476.27 435.58,481.36 433.68,486.43 431.71,491.47 429.72,496.48 427.73,501.47 425.80,506.43 423.94,511.36 422.22,516.27 420.66,521.15 419.29,526.01 418.13,530.84 417.22,535.65 416.55,540.45 416.14,545.23 416.00,550.00 416.14,554.77 416.55,559.55 417.22,564.35 418.13,569.16 419.29,573.99 420.66,578.85 422.22,583.73 423.94,588.64 425.80,593.57 427.73,598.53 429.72,603.52 431.71,608.53 433.68,613.57 435.58,618.64 437.36,623.73 439.00,628.85 440.45,633.99 441.69,639.16 442.68,644.35 443.11,647.41"/>
        <lane id="c3_c4_1" index="1" disallow="pedestrian" speed="11.11" length="203.44" width="3.00" shape="440.61,452.42 440.21,455.24 439.25,460.32 438.03,465.38 436.61,470.43 434.99,475.48 433.23,480.51 431.34,485.54 429.39,490.55 427.39,495.55 425.41,500.55 423.46,505.54 421.59,510.51 419.85,515.48 418.27,520.43 416.87,525.38 415.69,530.32 414.75,535.24 414.06,540.17 413.64,545.09 413.50,550.00 413.64,554.91 414.06,559.83 414.75,564.76 415.69,569.68 416.87,574.62 418.27,579.57 419.85,584.52 421.59,589.49 423.46,594.46 425.41,599.45 427.39,604.45 429.39,609.45 431.34,614.46 433.23,619.49 434.99,624.52 436.61,629.57 438.03,634.62 439.25,639.68 440.21,644.76 440.59,647.49"/>
    </edge>
    <edge id="c3_d3" from="c3" to="d3" priority="2" type="main" shape="440.00,440.00 445.00,440.02 450.00,440.14 455.00,440.45 460.00,441.03 465.00,441.92 470.00,443.13 475.00,444.64 480.00,446.38 485.00,448.27 490.00,450.19 495.00,452.00 500.00,453.57 505.00,454.76 510.00,455.45 515.00,455.55 520.00,455.01 525.00,453.80 530.00,451.95 535.00,449.52 540.00,446.62 545.00,443.40 550.00,440.00 555.00,436.60 560.00,433.38 565.00,430.48 570.00,428.05 575.00,426.20 580.00,424.99 585.00,424.45 590.00,424.55 595.00,425.24 600.00,426.43 605.00,428.00 610.00,429.81 615.00,431.73 620.00,433.62 625.00,435.36 630.00,436.87 635.00,438.08 640.00,438.97 645.00,439.55 650.00,439.86 655.00,439.98 660.00,440.00">
        <lane id="c3_d3_0" index="0" allow="pedestrian" speed="11.11" length="207.83" width="2.00" shape="452.17,436.02 455.38,436.22 460.62,436.82 465.87,437.76 471.12,439.03 476.31,440.60 481.45,442.38 486.51,444.30 491.49,446.21 496.36,447.97 501.13,449.47 505.78,450.58 510.33,451.21 514.81,451.30 519.27,450.81 523.76,449.73 528.33,448.04 533.00,445.77 537.78,442.99 542.65,439.86 547.61,436.49 552.65,433.06 557.78,429.75 563.00,426.73 568.33,424.14 573.76,422.13 579.27,420.79 584.81,420.20 590.33,420.31 595.78,421.06 601.13,422.33 606.36,423.97 611.49,425.83 616.51,427.76 621.45,429.62 626.31,431.32 631.12,432.77 635.87,433.92 640.62,434.76 645.38,435.32 647.88,435.47"/>
        <lane id="c3_d3_1" index="1" disallow="pedestrian" speed="11.11" length="207.83" width="3.25" shape="452.16,438.65 455.14,438.83 460.24,439.42 465.33,440.33 470.43,441.56 475.50,443.09 480.55,444.85 485.58,446.75 490.57,448.67 495.52,450.46 500.43,452.00 505.30,453.16 510.13,453.83 514.93,453.92 519.72,453.41 524.53,452.24 529.36,450.45 534.24,448.08 539.15,445.23 544.10,442.04 549.09,438.66 554.10,435.24 559.15,431.99 564.24,429.04 569.36,426.55 574.53,424.64 579.72,423.39 584.93,422.82 590.13,422.93 595.30,423.64 600.43,424.86 605.52,426.46 610.57,428.29 615.58,430.21 620.55,432.09 625.50,433.81 630.43,435.30 635.33,436.49 640.24,437.36 645.14,437.93 647.86,438.10"/>
    </edge>
    <edge id="c4_b4" from="c4" to="b4" priority="2" type="main" shape="440.00,660.00 435.00,659.90 430.00,659.59 425.00,659.10 420.00,658.41 415.00,657.56 410.00,656.55 405.00,655.41 400.00,654.15 395.00,652.82 390.00,651.42 385.00,650.00 380.00,648.58 375.00,647.18 370.00,645.85 365.00,644.59 360.00,643.45 355.00,642.44 350.00,641.59 345.00,640.90 340.00,640.41 335.00,640.10 330.00,640.00 325.00,640.10 320.00,640.41 315.00,640.90 310.00,641.59 305.00,642.44 300.00,643.45 295.00,644.59 290.00,645.85 285.00,647.18 280.00,648.58 275.00,650.00 270.00,651.42 265.00,652.82 260.00,654.15 255.00,655.41 250.00,656.55 245.00,657.56 240.00,658.41 235.00,659.10 230.00,659.59 225.00,659.90 220.00,660.00">
        <lane id="c4_b4_0" index="0" allow="pedestrian" speed="11.11" length="199.70" width="2.00" shape="427.64,663.63 424.50,663.32 419.35,662.61 414.22,661.74 409.11,660.71 404.01,659.54 398.93,658.26 393.88,656.92 388.85,655.51 383.84,654.09 378.85,652.67 373.88,651.28 368.93,649.96 364.01,648.72 359.11,647.61 354.22,646.62 349.35,645.79 344.50,645.12 339.66,644.65 334.83,644.35 330.00,644.25 325.17,644.35 320.34,644.65 315.50,645.12 310.65,645.79 305.78,646.62 300.89,647.61 295.99,648.72 291.07,649.96 286.12,651.28 281.15,652.67 276.16,654.09 271.15,655.51 266.12,656.92 261.07,658.26 255.99,659.54 250.89,660.71 245.78,661.74 240.65,662.61 235.50,663.32 232.36,663.63"/>
        <lane id="c4_b4_1" index="1" disallow="pedestrian" speed="11.11" length="199.70" width="3.25" shape="427.69,661.00 424.81,660.71 419.75,660.02 414.70,659.16 409.66,658.14 404.62,656.99 399.59,655.72 394.57,654.39 389.56,652.98 384.56,651.56 379.56,650.14 374.57,648.75 369.59,647.42 364.62,646.17 359.66,645.04 354.70,644.04 349.75,643.20 344.81,642.51 339.87,642.03 334.93,641.72 330.00,641.63 325.07,641.72 320.13,642.03 315.19,642.51 310.25,643.20 305.30,644.04 300.34,645.04 295.38,646.17 290.41,647.42 285.43,648.75 280.44,650.14 275.44,651.56 270.44,652.98 265.43,654.39 260.41,655.72 255.38,656.99 250.34,658.14 245.30,659.16 240.25,660.02 235.19,660.71 232.31,661.00"/>
    </edge>
    <edge id="c4_c3" from="c4" to="c3" priority="1" type="side" shape="440.00,660.00 439.86,655.00 439.43,650.00 438.73,645.00 437.78,640.00 436.58,635.00 435.17,630.00 433.57,625.00 431.82,620.00 429.94,615.00 427.99,610.00 426.00,605.00 424.01,600.00 422.06,595.00 420.18,590.00 418.43,585.00 416.83,580.00 415.42,575.00 414.22,570.00 413.27,565.00 412.57,560.00 412.14,555.00 412.00,550.00 412.14,545.00 412.57,540.00 413.27,535.00 414.22,530.00 415.42,525.00 416.83,520.00 418.43,515.00 420.18,510.00 422.06,505.00 424.01,500.00 426.00,495.00 427.99,490.00 429.94,485.00 431.82,480.00 433.57,475.00 435.17,470.00 436.58,465.00 437.78,460.00 438.73,455.00 439.43,450.00 439.86,445.00 440.00,440.00">
        <lane id="c4_c3_0" index="0" allow="pedestrian" speed="11.11" length="203.75" width="2.00" shape="435.06,647.64 434.78,645.65 433.87,640.84 432.71,636.01 431.34,631.15 429.78,626.27 428.06,621.36 426.20,616.43 424.27,611.47 422.28,606.48 420.29,601.47 418.32,596.43 416.42,591.36 414.64,586.27 413.00,581.15 411.55,576.01 410.31,570.84 409.32,565.65 408.59,560.45 408.14,555.23 408.00,550.00 408.14,544.77 408.59,539.55 409.32,534.35 410.31,529.16 411.55,523.99 413.00,518.85 414.64,513.73 416.42,508.64 418.32,503.57 420.29,498.53 422.28,493.52 424.27,488.53 426.20,483.57 428.06,478.64 429.78,473.73 431.34,468.85 432.71,463.99 433.87,459.16 434.78,454.35 435.07,452.26"/>
        <lane id="c4_c3_1" index="1" disallow="pedestrian" speed="11.11" length="203.75" width="3.00" shape="437.58,647.57 437.25,645.24 436.31,640.32 435.13,635.38 433.73,630.43 432.15,625.48 430.41,620.51 428.54,615.54 426.59,610.55 424.61,605.55 422.61,600.55 420.66,595.54 418.77,590.51 417.01,585.48 415.39,580.43 413.97,575.38 412.75,570.32 411.79,565.24 411.08,560.17 410.64,555.09 410.50,550.00 410.64,544.91 411.08,539.83 411.79,534.76 412.75,529.68 413.97,524.62 415.39,519.57 417.01,514.52 418.77,509.49 420.66,504.46 422.61,499.45 424.61,494.45 426.59,489.45 428.54,484.46 430.41,479.49 432.15,474.52 433.73,469.57 435.13,464.62 436.31,459.68 437.25,454.76 437.59,452.33"/>
    </edge>
    <edge id="c4_d4" from="c4" to="d4" priority="2" type="main" shape="440.00,660.00 445.00,659.90 450.00,659.59 455.00,659.10 460.00,658.41 465.00,657.56 470.00,656.55 475.00,655.41 480.00,654.15 485.00,652.82 490.00,651.42 495.00,650.00 500.00,648.58 505.00,647.18 510.00,645.85 515.00,644.59 520.00,643.45 525.00,642.44 530.00,641.59 535.00,640.90 540.00,640.41 545.00,640.10 550.00,640.00 555.00,640.10 560.00,640.41 565.00,640.90 570.00,641.59 575.00,642.44 580.00,643.45 585.00,644.59 590.00,645.85 595.00,647.18 600.00,648.58 605.00,650.00 610.00,651.42 615.00,652.82 620.00,654.15 625.00,655.41 630.00,656.55 635.00,657.56 640.00,658.41 645.00,659.10 650.00,659.59 655.00,659.90 660.00,660.00">
        <lane id="c4_d4_0" index="0" allow="pedestrian" speed="11.11" length="200.34" width="2.00" shape="451.85,655.14 454.50,654.88 459.35,654.21 464.22,653.38 469.11,652.39 474.01,651.28 478.93,650.04 483.88,648.72 488.85,647.33 493.84,645.91 498.85,644.49 503.88,643.08 508.93,641.74 514.01,640.46 519.11,639.29 524.22,638.26 529.35,637.39 534.50,636.68 539.66,636.17 544.83,635.85 550.00,635.75 555.17,635.85 560.34,636.17 565.50,636.68 570.65,637.39 575.78,638.26 580.89,639.29 585.99,640.46 591.07,641.74 596.12,643.08 601.15,644.49 606.16,645.91 611.15,647.33 616.12,648.72 621.07,650.04 625.99,651.28 630.89,652.39 635.78,653.38 640.65,654.21 645.50,654.88 647.87,655.11"/>
        <lane id="c4_d4_1" index="1" disallow="pedestrian" speed="11.11" length="200.34" width="3.25" shape="451.90,657.77 454.81,657.49 459.75,656.80 464.70,655.96 469.66,654.96 474.62,653.83 479.59,652.58 484.57,651.25 489.56,649.86 494.56,648.44 499.56,647.02 504.57,645.61 509.59,644.28 514.62,643.01 519.66,641.86 524.70,640.84 529.75,639.98 534.81,639.29 539.87,638.79 544.93,638.48 550.00,638.37 555.07,638.48 560.13,638.79 565.19,639.29 570.25,639.98 575.30,640.84 580.34,641.86 585.38,643.01 590.41,644.28 595.43,645.61 600.44,647.02 605.44,648.44 610.44,649.86 615.43,651.25 620.41,652.58 625.38,653.83 630.34,654.96 635.30,655.96 640.25,656.80 645.19,657.49 647.81,657.74"/>
    </edge>
    <edge id="d1_c1" from="d1" to="c1" priority="2" type="main" shape="660.00,0.00 655.00,0.10 650.00,0.41 645.00,0.90 640.00,1.59 635.00,2.44 630.00,3.45 625.00,4.59 620.00,5.85 615.00,7.18 610.00,8.58 605.00,10.00 600.00,11.42 595.00,12.82 590.00,14.15 585.00,15.41 580.00,16.55 575.00,17.56 570.00,18.41 565.00,19.10 560.00,19.59 555.00,19.90 550.00,20.00 545.00,19.90 540.00,19.59 535.00,19.10 530.00,18.41 525.00,17.56 520.00,16.55 515.00,15.41 510.00,14.15 505.00,12.82 500.00,11.42 495.00,10.00 490.00,8.58 485.00,7.18 480.00,5.85 475.00,4.59 470.00,3.45 465.00,2.44 460.00,1.59 455.00,0.90 450.00,0.41 445.00,0.10 440.00,0.00">
        <lane id="d1_c1_0" index="0" allow="pedestrian" speed="11.11" length="200.34" width="2.00" shape="647.87,4.89 645.50,5.12 640.65,5.79 635.78,6.62 630.89,7.61 625.99,8.72 621.07,9.96 616.12,11.28 611.15,12.67 606.16,14.09 601.15,15.51 596.12,16.92 591.07,18.26 585.99,19.54 580.89,20.71 575.78,21.74 570.65,22.61 565.50,23.32 560.34,23.83 555.17,24.15 550.00,24.25 544.83,24.15 539.66,23.83 534.50,23.32 529.35,22.61 524.22,21.74 519.11,20.71 514.01,19.54 508.93,18.26 503.88,16.92 498.85,15.51 493.84,14.09 488.85,12.67 483.88,11.28 478.93,9.96 474.01,8.72 469.11,7.61 464.22,6.62 459.35,5.79 454.50,5.12 451.85,4.86"/>
        <lane id="d1_c1_1" index="1" disallow="pedestrian" speed="11.11" length="200.34" width="3.25" shape="647.81,2.26 645.19,2.51 640.25,3.20 635.30,4.04 630.34,5.04 625.38,6.17 620.41,7.42 615.43,8.75 610.44,10.14 605.44,11.56 600.44,12.98 595.43,14.39 590.41,15.72 585.38,16.99 580.34,18.14 575.30,19.16 570.25,20.02 565.19,20.71 560.13,21.21 555.07,21.52 550.00,21.63 544.93,21.52 539.87,21.21 534.81,20.71 529.75,20.02 524.70,19.16 519.66,18.14 514.62,16.99 509.59,15.72 504.57,14.39 499.56,12.98 494.56,11.56 489.56,10.14 484.57,8.75 479.59,7.42 474.62,6.17 469.66,5.04 464.70,4.04 459.75,3.20 454.81,2.51 451.90,2.23"/>
    </edge>
    <edge id="d1_d2" from="d1" to="d2" priority="1" type="side" shape="660.00,0.00 659.90,5.00 659.59,10.00 659.10,15.00 658.41,20.00 657.56,25.00 656.55,30.00 655.41,35.00 654.15,40.00 652.82,45.00 651.42,50.00 650.00,55.00 648.58,60.00 647.18,65.00 645.85,70.00 644.59,75.00 643.45,80.00 642.44,85.00 641.59,90.00 640.90,95.00 640.41,100.00 640.10,105.00 640.00,110.00 640.10,115.00 640.41,120.00 640.90,125.00 641.59,130.00 642.44,135.00 643.45,140.00 644.59,145.00 645.85,150.00 647.18,155.00 648.58,160.00 650.00,165.00 651.42,170.00 652.82,175.00 654.15,180.00 655.41,185.00 656.55,190.00 657.56,195.00 658.41,200.00 659.10,205.00 659.59,210.00 659.90,215.00 660.00,220.00">
        <lane id="d1_d2_0" index="0" allow="pedestrian" speed="11.11" length="199.50" width="2.00" shape="663.36,12.53 663.07,15.47 662.36,20.61 661.49,25.73 660.46,30.84 659.30,35.93 658.02,41.00 656.68,46.05 655.27,51.09 653.85,56.09 652.43,61.09 651.04,66.05 649.72,71.00 648.48,75.93 647.36,80.84 646.37,85.73 645.54,90.61 644.87,95.47 644.40,100.32 644.10,105.16 644.00,110.00 644.10,114.84 644.40,119.68 644.87,124.53 645.54,129.39 646.37,134.27 647.36,139.16 648.48,144.07 649.72,149.00 651.04,153.95 652.43,158.91 653.85,163.91 655.27,168.91 656.68,173.95 658.02,179.00 659.30,184.07 660.46,189.16 661.49,194.27 662.36,199.39 663.07,204.53 663.38,207.61"/>
        <lane id="d1_d2_1" index="1" disallow="pedestrian" speed="11.11" length="199.50" width="3.00" shape="660.85,12.48 660.59,15.18 659.89,20.23 659.03,25.27 658.02,30.32 656.87,35.35 655.60,40.38 654.27,45.40 652.86,50.41 651.44,55.41 650.02,60.41 648.63,65.40 647.30,70.38 646.05,75.35 644.92,80.32 643.91,85.27 643.07,90.23 642.39,95.18 641.91,100.12 641.60,105.06 641.50,110.00 641.60,114.94 641.91,119.88 642.39,124.82 643.07,129.77 643.91,134.73 644.92,139.68 646.05,144.65 647.30,149.62 648.63,154.60 650.02,159.59 651.44,164.59 652.86,169.59 654.27,174.60 655.60,179.62 656.87,184.65 658.02,189.68 659.03,194.73 659.89,199.77 660.59,204.82 660.87,207.66"/>
    </edge>
    <edge id="d2_c2" from="d2" to="c2" priority="2" type="main" shape="660.00,220.00 655.00,220.02 650.00,220.14 645.00,220.45 640.00,221.03 635.00,221.92 630.00,223.13 625.00,224.64 620.00,226.38 615.00,228.27 610.00,230.19 605.00,232.00 600.00,233.57 595.00,234.76 590.00,235.45 585.00,235.55 580.00,235.01 575.00,233.80 570.00,231.95 565.00,229.52 560.00,226.62 555.00,223.40 550.00,220.00 545.00,216.60 540.00,213.38 535.00,210.48 530.00,208.05 525.00,206.20 520.00,204.99 515.00,204.45 510.00,204.55 505.00,205.24 500.00,206.43 495.00,208.00 490.00,209.81 485.00,211.73 480.00,213.62 475.00,215.36 470.00,216.87 465.00,218.08 460.00,218.97 455.00,219.55 450.00,219.86 445.00,219.98 440.00,220.00">
        <lane id="d2_c2_0" index="0" allow="pedestrian" speed="11.11" length="207.83" width="2.00" shape="647.88,224.53 645.38,224.68 640.62,225.24 635.87,226.08 631.12,227.23 626.31,228.68 621.45,230.38 616.51,232.24 611.49,234.17 606.36,236.03 601.13,237.67 595.78,238.94 590.33,239.69 584.81,239.80 579.27,239.21 573.76,237.87 568.33,235.86 563.00,233.27 557.78,230.25 552.65,226.94 547.61,223.51 542.65,220.14 537.78,217.01 533.00,214.23 528.33,211.96 523.76,210.27 519.27,209.19 514.81,208.70 510.33,208.79 505.78,209.42 501.13,210.53 496.36,212.03 491.49,213.79 486.51,215.70 481.45,217.62 476.31,219.40 471.12,220.97 465.87,222.24 460.62,223.18 455.38,223.78 452.17,223.98"/>
        <lane id="d2_c2_1" index="1" disallow="pedestrian" speed="11.11" length="207.83" width="3.25" shape="647.86,221.90 645.14,222.07 640.24,222.64 635.33,223.51 630.43,224.70 625.50,226.19 620.55,227.91 615.58,229.79 610.57,231.71 605.52,233.54 600.43,235.14 595.30,236.36 590.13,237.07 584.93,237.18 579.72,236.61 574.53,235.36 569.36,233.45 564.24,230.96 559.15,228.01 554.10,224.76 549.09,221.34 544.10,217.96 539.15,214.77 534.24,211.92 529.36,209.55 524.53,207.76 519.72,206.59 514.93,206.08 510.13,206.17 505.30,206.84 500.43,208.00 495.52,209.54 490.57,211.33 485.58,213.25 480.55,215.15 475.50,216.91 470.43,218.44 465.33,219.67 460.24,220.58 455.14,221.17 452.16,221.35"/>
    </edge>
    <edge id="d2_d1" from="d2" to="d1" priority="1" type="side" shape="660.00,220.00 659.90,215.00 659.59,210.00 659.10,205.00 658.41,200.00 657.56,195.00 656.55,190.00 655.41,185.00 654.15,180.00 652.82,175.00 651.42,170.00 650.00,165.00 648.58,160.00 647.18,155.00 645.85,150.00 644.59,145.00 643.45,140.00 642.44,135.00 641.59,130.00 640.90,125.00 640.41,120.00 640.10,115.00 640.00,110.00 640.10,105.00 640.41,100.00 640.90,95.00 641.59,90.00 642.44,85.00 643.45,80.00 644.59,75.00 645.85,70.00 647.18,65.00 648.58,60.00 650.00,55.00 651.42,50.00 652.82,45.00 654.15,40.00 655.41,35.00 656.55,30.00 657.56,25.00 658.41,20.00 659.10,15.00 659.59,10.00 659.90,5.00 660.00,0.00">
        <lane id="d2_d1_0" index="0" allow="pedestrian" speed="11.11" length="199.72" width="2.00" shape="655.35,207.77 655.13,205.47 654.46,200.61 653.63,195.73 652.64,190.84 651.52,185.93 650.28,181.00 648.96,176.05 647.57,171.09 646.15,166.09 644.73,161.09 643.32,156.05 641.98,151.00 640.70,145.93 639.54,140.84 638.51,135.73 637.64,130.61 636.93,125.47 636.42,120.32 636.10,115.16 636.00,110.00 636.10,104.84 636.42,99.68 636.93,94.53 637.64,89.39 638.51,84.27 639.54,79.16 640.70,74.07 641.98,69.00 643.32,63.95 644.73,58.91 646.15,53.91 647.57,48.91 648.96,43.95 650.28,39.00 651.52,34.07 652.64,29.16 653.63,24.27 654.46,19.39 655.13,14.53 655.34,12.37"/>
        <lane id="d2_d1_1" index="1" disallow="pedestrian" speed="11.11" length="199.72" width="3.00" shape="657.86,207.72 657.61,205.18 656.93,200.23 656.09,195.27 655.08,190.32 653.95,185.35 652.70,180.38 651.37,175.40 649.98,170.41 648.56,165.41 647.14,160.41 645.73,155.40 644.40,150.38 643.13,145.35 641.98,140.32 640.97,135.27 640.11,130.23 639.41,125.18 638.91,120.12 638.60,115.06 638.50,110.00 638.60,104.94 638.91,99.88 639.41,94.82 640.11,89.77 640.97,84.73 641.98,79.68 643.13,74.65 644.40,69.62 645.73,64.60 647.14,59.59 648.56,54.59 649.98,49.59 651.37,44.60 652.70,39.62 653.95,34.65 655.08,29.68 656.09,24.73 656.93,19.77 657.61,14.82 657.85,12.42"/>
    </edge>
    <edge id="d2_d3" from="d2" to="d3" priority="1" type="side" shape="660.00,220.00 659.90,225.00 659.59,230.00 659.10,235.00 658.41,240.00 657.56,245.00 656.55,250.00 655.41,255.00 654.15,260.00 652.82,265.00 651.42,270.00 650.00,275.00 648.58,280.00 647.18,285.00 645.85,290.00 644.59,295.00 643.45,300.00 642.44,305.00 641.59,310.00 640.90,315.00 640.41,320.00 640.10,325.00 640.00,330.00 640.10,335.00 640.41,340.00 640.90,345.00 641.59,350.00 642.44,355.00 643.45,360.00 644.59,365.00 645.85,370.00 647.18,375.00 648.58,380.00 650.00,385.00 651.42,390.00 652.82,395.00 654.15,400.00 655.41,405.00 656.55,410.00 657.56,415.00 658.41,420.00 659.10,425.00 659.59,430.00 659.90,435.00 660.00,440.00">
        <lane id="d2_d3_0" index="0" allow="pedestrian" speed="11.11" length="199.55" width="2.00" shape="663.37,232.44 663.07,235.47 662.36,240.61 661.49,245.73 660.46,250.84 659.30,255.93 658.02,261.00 656.68,266.05 655.27,271.09 653.85,276.09 652.43,281.09 651.04,286.05 649.72,291.00 648.48,295.93 647.36,300.84 646.37,305.73 645.54,310.61 644.87,315.47 644.40,320.32 644.10,325.16 644.00,330.00 644.10,334.84 644.40,339.68 644.87,344.53 645.54,349.39 646.37,354.27 647.36,359.16 648.48,364.07 649.72,369.00 651.04,373.95 652.43,378.91 653.85,383.91 655.27,388.91 656.68,393.95 658.02,399.00 659.30,404.07 660.46,409.16 661.49,414.27 662.36,419.39 663.07,424.53 663.37,427.56"/>
        <lane id="d2_d3_1" index="1" disallow="pedestrian" speed="11.11" length="199.55" width="3.00" shape="660.86,232.38 660.59,235.18 659.89,240.23 659.03,245.27 658.02,250.32 656.87,255.35 655.60,260.38 654.27,265.40 652.86,270.41 651.44,275.41 650.02,280.41 648.63,285.40 647.30,290.38 646.05,295.35 644.92,300.32 643.91,305.27 643.07,310.23 642.39,315.18 641.91,320.12 641.60,325.06 641.50,330.00 641.60,334.94 641.91,339.88 642.39,344.82 643.07,349.77 643.91,354.73 644.92,359.68 646.05,364.65 647.30,369.62 648.63,374.60 650.02,379.59 651.44,384.59 652.86,389.59 654.27,394.60 655.60,399.62 656.87,404.65 658.02,409.68 659.03,414.73 659.89,419.77 660.59,424.82 660.86,427.62"/>
    </edge>
    <edge id="d3_c3" from="d3" to="c3" priority="2" type="main" shape="660.00,440.00 655.00,439.98 650.00,439.86 645.00,439.55 640.00,438.97 635.00,438.08 630.00,436.87 625.00,435.36 620.00,433.62 615.00,431.73 610.00,429.81 605.00,428.00 600.00,426.43 595.00,425.24 590.00,424.55 585.00,424.45 580.00,424.99 575.00,426.20 570.00,428.05 565.00,430.48 560.00,433.38 555.00,436.60 550.00,440.00 545.00,443.40 540.00,446.62 535.00,449.52 530.00,451.95 525.00,453.80 520.00,455.01 515.00,455.55 510.00,455.45 505.00,454.76 500.00,453.57 495.00,452.00 490.00,450.19 485.00,448.27 480.00,446.38 475.00,444.64 470.00,443.13 465.00,441.92 460.00,441.03 455.00,440.45 450.00,440.14 445.00,440.02 440.00,440.00">
        <lane id="d3_c3_0" index="0" allow="pedestrian" speed="11.11" length="207.83" width="2.00" shape="647.84,443.98 644.62,443.78 639.38,443.18 634.13,442.24 628.88,440.97 623.69,439.40 618.55,437.62 613.49,435.70 608.51,433.79 603.64,432.03 598.87,430.53 594.22,429.42 589.67,428.79 585.19,428.70 580.73,429.19 576.24,430.27 571.67,431.96 567.00,434.23 562.22,437.01 557.35,440.14 552.39,443.51 547.35,446.94 542.22,450.25 537.00,453.27 531.67,455.86 526.24,457.87 520.73,459.21 515.19,459.80 509.67,459.69 504.22,458.94 498.87,457.67 493.64,456.03 488.51,454.17 483.49,452.24 478.55,450.38 473.69,448.68 468.88,447.23 464.13,446.08 459.38,445.24 454.62,444.68 452.13,444.53"/>
        <lane id="d3_c3_1" index="1" disallow="pedestrian" speed="11.11" length="207.83" width="3.25" shape="647.85,441.35 644.86,441.17 639.76,440.58 634.67,439.67 629.57,438.44 624.50,436.91 619.45,435.15 614.42,433.25 609.43,431.33 604.48,429.54 599.57,428.00 594.70,426.84 589.87,426.17 585.07,426.08 580.28,426.59 575.47,427.76 570.64,429.55 565.76,431.92 560.85,434.77 555.90,437.96 550.91,441.34 545.90,444.76 540.85,448.01 535.76,450.96 530.64,453.45 525.47,455.36 520.28,456.61 515.07,457.18 509.87,457.07 504.70,456.36 499.57,455.14 494.48,453.54 489.43,451.71 484.42,449.79 479.45,447.91 474.50,446.19 469.57,444.70 464.67,443.51 459.76,442.64 454.86,442.07 452.14,441.90"/>
    </edge>
    <edge id="d3_d2" from="d3" to="d2" priority="1" type="side" shape="660.00,440.00 659.90,435.00 659.59,430.00 659.10,425.00 658.41,420.00 657.56,415.00 656.55,410.00 655.41,405.00 654.15,400.00 652.82,395.00 651.42,390.00 650.00,385.00 648.58,380.00 647.18,375.00 645.85,370.00 644.59,365.00 643.45,360.00 642.44,355.00 641.59,350.00 640.90,345.00 640.41,340.00 640.10,335.00 640.00,330.00 640.10,325.00 640.41,320.00 640.90,315.00 641.59,310.00 642.44,305.00 643.45,300.00 644.59,295.00 645.85,290.00 647.18,285.00 648.58,280.00 650.00,275.00 651.42,270.00 652.82,265.00 654.15,260.00 655.41,255.00 656.55,250.00 657.56,245.00 658.41,240.00 659.10,235.00 659.59,230.00 659.90,225.00 660.00,220.00">
        <lane id="d3_d2_0" index="0" allow="pedestrian" speed="11.11" length="199.77" width="2.00" shape="655.35,427.73 655.13,425.47 654.46,420.61 653.63,415.73 652.64,410.84 651.52,405.93 650.28,401.00 648.96,396.05 647.57,391.09 646.15,386.09 644.73,381.09 643.32,376.05 641.98,371.00 640.70,365.93 639.54,360.84 638.51,355.73 637.64,350.61 636.93,345.47 636.42,340.32 636.10,335.16 636.00,330.00 636.10,324.84 636.42,319.68 636.93,314.53 637.64,309.39 638.51,304.27 639.54,299.16 640.70,294.07 641.98,289.00 643.32,283.95 644.73,278.91 646.15,273.91 647.57,268.91 648.96,263.95 650.28,259.00 651.52,254.07 652.64,249.16 653.63,244.27 654.46,239.39 655.13,234.53 655.35,232.27"/>
        <lane id="d3_d2_1" index="1" disallow="pedestrian" speed="11.11" length="199.77" width="3.00" shape="657.86,427.68 657.61,425.18 656.93,420.23 656.09,415.27 655.08,410.32 653.95,405.35 652.70,400.38 651.37,395.40 649.98,390.41 648.56,385.41 647.14,380.41 645.73,375.40 644.40,370.38 643.13,365.35 641.98,360.32 640.97,355.27 640.11,350.23 639.41,345.18 638.91,340.12 638.60,335.06 638.50,330.00 638.60,324.94 638.91,319.88 639.41,314.82 640.11,309.77 640.97,304.73 641.98,299.68 643.13,294.65 644.40,289.62 645.73,284.60 647.14,279.59 648.56,274.59 649.98,269.59 651.37,264.60 652.70,259.62 653.95,254.65 655.08,249.68 656.09,244.73 656.93,239.77 657.61,234.82 657.86,232.32"/>
    </edge>
    <edge id="d3_d4" from="d3" to="d4" priority="1" type="side" shape="660.00,440.00 659.90,445.00 659.59,450.00 659.10,455.00 658.41,460.00 657.56,465.00 656.55,470.00 655.41,475.00 654.15,480.00 652.82,485.00 651.42,490.00 650.00,495.00 648.58,500.00 647.18,505.00 645.85,510.00 644.59,515.00 643.45,520.00 642.44,525.00 641.59,530.00 640.90,535.00 640.41,540.00 640.10,545.00 640.00,550.00 640.10,555.00 640.41,560.00 640.90,565.00 641.59,570.00 642.44,575.00 643.45,580.00 644.59,585.00 645.85,590.00 647.18,595.00 648.58,600.00 650.00,605.00 651.42,610.00 652.82,615.00 654.15,620.00 655.41,625.00 656.55,630.00 657.56,635.00 658.41,640.00 659.10,645.00 659.59,650.00 659.90,655.00 660.00,660.00">
        <lane id="d3_d4_0" index="0" allow="pedestrian" speed="11.11" length="199.50" width="2.00" shape="663.37,452.39 663.07,455.47 662.36,460.61 661.49,465.73 660.46,470.84 659.30,475.93 658.02,481.00 656.68,486.05 655.27,491.09 653.85,496.09 652.43,501.09 651.04,506.05 649.72,511.00 648.48,515.93 647.36,520.84 646.37,525.73 645.54,530.61 644.87,535.47 644.40,540.32 644.10,545.16 644.00,550.00 644.10,554.84 644.40,559.68 644.87,564.53 645.54,569.39 646.37,574.27 647.36,579.16 648.48,584.07 649.72,589.00 651.04,593.95 652.43,598.91 653.85,603.91 655.27,608.91 656.68,613.95 658.02,619.00 659.30,624.07 660.46,629.16 661.49,634.27 662.36,639.39 663.07,644.53 663.36,647.47"/>
        <lane id="d3_d4_1" index="1" disallow="pedestrian" speed="11.11" length="199.50" width="3.00" shape="660.87,452.34 660.59,455.18 659.89,460.23 659.03,465.27 658.02,470.32 656.87,475.35 655.60,480.38 654.27,485.40 652.86,490.41 651.44,495.41 650.02,500.41 648.63,505.40 647.30,510.38 646.05,515.35 644.92,520.32 643.91,525.27 643.07,530.23 642.39,535.18 641.91,540.12 641.60,545.06 641.50,550.00 641.60,554.94 641.91,559.88 642.39,564.82 643.07,569.77 643.91,574.73 644.92,579.68 646.05,584.65 647.30,589.62 648.63,594.60 650.02,599.59 651.44,604.59 652.86,609.59 654.27,614.60 655.60,619.62 656.87,624.65 658.02,629.68 659.03,634.73 659.89,639.77 660.59,644.82 660.85,647.52"/>
    </edge>
    <edge id="d4_c4" from="d4" to="c4" priority="2" type="main" shape="660.00,660.00 655.00,659.90 650.00,659.59 645.00,659.10 640.00,658.41 635.00,657.56 630.00,656.55 625.00,655.41 620.00,654.15 615.00,652.82 610.00,651.42 605.00,650.00 600.00,648.58 595.00,647.18 590.00,645.85 585.00,644.59 580.00,643.45 575.00,642.44 570.00,641.59 565.00,640.90 560.00,640.41 555.00,640.10 550.00,640.00 545.00,640.10 540.00,640.41 535.00,640.90 530.00,641.59 525.00,642.44 520.00,643.45 515.00,644.59 510.00,645.85 505.00,647.18 500.00,648.58 495.00,650.00 490.00,651.42 485.00,652.82 480.00,654.15 475.00,655.41 470.00,656.55 465.00,657.56 460.00,658.41 455.00,659.10 450.00,659.59 445.00,659.90 440.00,660.00">
        <lane id="d4_c4_0" index="0" allow="pedestrian" speed="11.11" length="200.10" width="2.00" shape="647.70,663.63 644.50,663.32 639.35,662.61 634.22,661.74 629.11,660.71 624.01,659.54 618.93,658.26 613.88,656.92 608.85,655.51 603.84,654.09 598.85,652.67 593.88,651.28 588.93,649.96 584.01,648.72 579.11,647.61 574.22,646.62 569.35,645.79 564.50,645.12 559.66,644.65 554.83,644.35 550.00,644.25 545.17,644.35 540.34,644.65 535.50,645.12 530.65,645.79 525.78,646.62 520.89,647.61 515.99,648.72 511.07,649.96 506.12,651.28 501.15,652.67 496.16,654.09 491.15,655.51 486.12,656.92 481.07,658.26 475.99,659.54 470.89,660.71 465.78,661.74 460.65,662.61 455.50,663.32 452.02,663.66"/>
        <lane id="d4_c4_1" index="1" disallow="pedestrian" speed="11.11" length="200.10" width="3.25" shape="647.75,661.00 644.81,660.71 639.75,660.02 634.70,659.16 629.66,658.14 624.62,656.99 619.59,655.72 614.57,654.39 609.56,652.98 604.56,651.56 599.56,650.14 594.57,648.75 589.59,647.42 584.62,646.17 579.66,645.04 574.70,644.04 569.75,643.20 564.81,642.51 559.87,642.03 554.93,641.72 550.00,641.63 545.07,641.72 540.13,642.03 535.19,642.51 530.25,643.20 525.30,644.04 520.34,645.04 515.38,646.17 510.41,647.42 505.43,648.75 500.44,650.14 495.44,651.56 490.44,652.98 485.43,654.39 480.41,655.72 475.38,656.99 470.34,658.14 465.30,659.16 460.25,660.02 455.19,660.71 451.97,661.03"/>
    </edge>
    <edge id="d4_d3" from="d4" to="d3" priority="1" type="side" shape="660.00,660.00 659.90,655.00 659.59,650.00 659.10,645.00 658.41,640.00 657.56,635.00 656.55,630.00 655.41,625.00 654.15,620.00 652.82,615.00 651.42,610.00 650.00,605.00 648.58,600.00 647.18,595.00 645.85,590.00 644.59,585.00 643.45,580.00 642.44,575.00 641.59,570.00 640.90,565.00 640.41,560.00 640.10,555.00 640.00,550.00 640.10,545.00 640.41,540.00 640.90,535.00 641.59,530.00 642.44,525.00 643.45,520.00 644.59,515.00 645.85,510.00 647.18,505.00 648.58,500.00 650.00,495.00 651.42,490.00 652.82,485.00 654.15,480.00 655.41,475.00 656.55,470.00 657.56,465.00 658.41,460.00 659.10,455.00 659.59,450.00 659.90,445.00 660.00,440.00">
        <lane id="d4_d3_0" index="0" allow="pedestrian" speed="11.11" length="199.72" width="2.00" shape="655.34,647.63 655.13,645.47 654.46,640.61 653.63,635.73 652.64,630.84 651.52,625.93 650.28,621.00 648.96,616.05 647.57,611.09 646.15,606.09 644.73,601.09 643.32,596.05 641.98,591.00 640.70,585.93 639.54,580.84 638.51,575.73 637.64,570.61 636.93,565.47 636.42,560.32 636.10,555.16 636.00,550.00 636.10,544.84 636.42,539.68 636.93,534.53 637.64,529.39 638.51,524.27 639.54,519.16 640.70,514.07 641.98,509.00 643.32,503.95 644.73,498.91 646.15,493.91 647.57,488.91 648.96,483.95 650.28,479.00 651.52,474.07 652.64,469.16 653.63,464.27 654.46,459.39 655.13,454.53 655.35,452.23"/>
        <lane id="d4_d3_1" index="1" disallow="pedestrian" speed="11.11" length="199.72" width="3.00" shape="657.85,647.58 657.61,645.18 656.93,640.23 656.09,635.27 655.08,630.32 653.95,625.35 652.70,620.38 651.37,615.40 649.98,610.41 648.56,605.41 647.14,600.41 645.73,595.40 644.40,590.38 643.13,585.35 641.98,580.32 640.97,575.27 640.11,570.23 639.41,565.18 638.91,560.12 638.60,555.06 638.50,550.00 638.60,544.94 638.91,539.88 639.41,534.82 640.11,529.77 640.97,524.73 641.98,519.68 643.13,514.65 644.40,509.62 645.73,504.60 647.14,499.59 648.56,494.59 649.98,489.59 651.37,484.60 652.70,479.62 653.95,474.65 655.08,469.68 656.09,464.73 656.93,459.77 657.61,454.82 657.86,452.28"/>
    </edge>

    <junction id="a1" type="priority" x="0.00" y="0.00" incLanes="a2_a1_0 a2_a1_1 b1_a1_0 b1_a1_1 :a1_w1_0" intLanes=":a1_0_0 :a1_2_0 :a1_c0_0" shape="-4.36,12.55 5.66,12.35 5.74,9.55 6.07,8.45 6.59,7.54 7.31,6.82 8.22,6.30 9.32,5.97 10.62,5.83 12.11,5.89 12.32,-4.64 8.45,-4.78 5.09,-4.42 2.23,-3.54 -0.13,-2.14 -1.99,-0.23 -3.34,2.19 -4.18,5.13 -4.53,8.58" radius="7.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="1"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="a2" type="priority_stop" x="0.00" y="220.00" incLanes="a3_a2_0 a3_a2_1 b2_a2_0 b2_a2_1 a1_a2_0 a1_a2_1 :a2_w1_0 :a2_w2_0 :a2_w0_0" intLanes=":a2_0_0 :a2_1_0 :a2_6_0 :a2_3_0 :a2_4_0 :a2_5_0 :a2_c0_0 :a2_c1_0 :a2_c2_0" shape="-4.38,232.41 5.65,232.21 5.74,229.51 6.08,228.39 6.61,227.43 7.33,226.63 8.25,225.99 9.36,225.50 10.67,225.16 12.16,224.99 12.12,214.47 9.32,214.29 8.22,213.92 7.30,213.36 6.59,212.61 6.06,211.68 5.73,210.56 5.60,209.25 5.65,207.75 -4.37,207.54 -4.73,211.25 -5.00,214.25 -5.18,216.74 -5.27,218.93 -5.27,221.02 -5.19,223.21 -5.01,225.71 -4.74,228.71" radius="7.00">
        <request index="0" response="000001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="100000000" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="0"/>
        <request index="5" response="000001100" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="a3" type="priority_stop" x="0.00" y="440.00" incLanes="a4_a3_0 a4_a3_1 b3_a3_0 b3_a3_1 a2_a3_0 a2_a3_1 :a3_w1_0 :a3_w2_0 :a3_w0_0" intLanes=":a3_0_0 :a3_1_0 :a3_6_0 :a3_3_0 :a3_4_0 :a3_5_0 :a3_c0_0 :a3_c1_0 :a3_c2_0" shape="-4.37,452.46 5.65,452.25 5.73,449.44 6.06,448.32 6.59,447.39 7.30,446.64 8.22,446.08 9.32,445.71 10.62,445.53 12.12,445.53 12.16,435.01 9.36,434.50 8.25,434.01 7.33,433.37 6.61,432.57 6.08,431.61 5.74,430.49 5.60,429.22 5.65,427.79 -4.38,427.59 -4.74,431.29 -5.01,434.29 -5.19,436.79 -5.27,438.98 -5.27,441.07 -5.18,443.26 -5.00,445.75 -4.73,448.75" radius="7.00">
        <request index="0" response="000001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="100000000" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="0"/>
        <request index="5" response="000001100" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="a4" type="priority" x="0.00" y="660.00" incLanes="b4_a4_0 b4_a4_1 a3_a4_0 a3_a4_1 :a4_w1_0" intLanes=":a4_0_0 :a4_1_0 :a4_c0_0" shape="12.32,664.64 12.11,654.11 9.32,654.03 8.22,653.70 7.31,653.18 6.59,652.46 6.07,651.55 5.74,650.45 5.61,649.15 5.66,647.65 -4.36,647.45 -4.53,651.42 -4.18,654.87 -3.34,657.81 -1.99,660.23 -0.13,662.14 2.23,663.54 5.09,664.42 8.45,664.78" radius="7.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="b1" type="priority_stop" x="220.00" y="0.00" incLanes="b2_b1_0 b2_b1_1 c1_b1_0 c1_b1_1 a1_b1_0 a1_b1_1 :b1_w1_0 :b1_w2_0 :b1_w0_0" intLanes=":b1_0_0 :b1_1_0 :b1_6_0 :b1_3_0 :b1_4_0 :b1_7_0 :b1_c0_0 :b1_c1_0 :b1_c2_0" shape="215.89,12.61 225.94,12.33 225.91,9.54 226.19,8.44 226.68,7.53 227.37,6.82 228.27,6.30 229.36,5.97 230.67,5.84 232.17,5.90 232.38,-4.63 228.74,-4.99 225.80,-5.25 223.35,-5.43 221.20,-5.53 219.14,-5.53 216.99,-5.45 214.54,-5.28 211.60,-5.02 207.96,-4.67 208.17,5.86 210.86,5.97 212.00,6.32 212.99,6.87 213.85,7.62 214.57,8.57 215.15,9.72 215.59,11.07" radius="7.00">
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
    <junction id="b2" type="allway_stop" x="220.00" y="220.00" incLanes="c2_b2_0 c2_b2_1 b1_b2_0 b1_b2_1 a2_b2_0 a2_b2_1 b3_b2_0 b3_b2_1 :b2_w1_0 :b2_w2_0 :b2_w3_0 :b2_w0_0" intLanes=":b2_0_0 :b2_1_0 :b2_2_0 :b2_3_0 :b2_4_0 :b2_5_0 :b2_6_0 :b2_7_0 :b2_8_0 :b2_9_0 :b2_10_0 :b2_11_0 :b2_c0_0 :b2_c1_0 :b2_c2_0 :b2_c3_0" shape="232.13,225.53 232.17,215.01 229.38,214.50 228.28,214.02 227.39,213.37 226.69,212.57 226.20,211.62 225.91,210.51 225.82,209.24 225.92,207.82 215.87,207.53 215.13,210.34 214.53,211.49 213.78,212.49 212.88,213.32 211.83,213.99 210.63,214.50 209.28,214.84 207.78,215.02 207.82,225.54 210.64,225.71 211.74,226.08 212.64,226.64 213.33,227.38 213.82,228.31 214.11,229.43 214.19,230.74 214.07,232.23 224.13,232.52 224.88,229.61 225.48,228.45 226.22,227.48 227.11,226.70 228.15,226.12 229.33,225.73 230.66,225.53" radius="7.00">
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
    <junction id="b3" type="priority_stop" x="220.00" y="440.00" incLanes="b4_b3_0 b4_b3_1 c3_b3_0 c3_b3_1 b2_b3_0 b2_b3_1 a3_b3_0 a3_b3_1 :b3_w1_0 :b3_w2_0 :b3_w3_0 :b3_w0_0" intLanes=":b3_0_0 :b3_1_0 :b3_2_0 :b3_12_0 :b3_4_0 :b3_13_0 :b3_6_0 :b3_7_0 :b3_8_0 :b3_14_0 :b3_10_0 :b3_15_0 :b3_c0_0 :b3_c1_0 :b3_c2_0 :b3_c3_0" shape="215.87,452.47 225.92,452.18 225.91,449.49 226.20,448.38 226.69,447.43 227.39,446.63 228.28,445.98 229.38,445.50 230.67,445.16 232.17,444.99 232.13,434.47 229.33,434.27 228.15,433.88 227.11,433.30 226.22,432.52 225.48,431.55 224.88,430.39 224.43,429.03 224.13,427.48 214.07,427.77 214.11,430.57 213.82,431.69 213.33,432.62 212.64,433.36 211.74,433.92 210.64,434.29 209.33,434.47 207.82,434.46 207.78,444.98 210.63,445.50 211.83,446.01 212.88,446.68 213.78,447.51 214.53,448.51 215.13,449.66 215.57,450.99" radius="7.00">
        <request index="0"  response="1000000000010000" foes="1001000100010000" cont="0"/>
        <request index="1"  response="0000111000110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010110011110000" foes="0011110011110000" cont="0"/>
        <request index="3"  response="0001000000000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100011000000000" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0010010000000000" foes="0110010000000100" cont="0"/>
        <request index="7"  response="0000110000111000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000110000110011" foes="1100110000110011" cont="0"/>
        <request index="9"  response="0100000000000000" foes="1100000000100010" cont="1"/>
        <request index="10" response="0000000000000000" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000000011000" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="b4" type="priority_stop" x="220.00" y="660.00" incLanes="c4_b4_0 c4_b4_1 b3_b4_0 b3_b4_1 a4_b4_0 a4_b4_1 :b4_w1_0 :b4_w2_0 :b4_w0_0" intLanes=":b4_0_0 :b4_6_0 :b4_2_0 :b4_3_0 :b4_7_0 :b4_5_0 :b4_c0_0 :b4_c1_0 :b4_c2_0" shape="232.38,664.63 232.17,654.10 229.36,654.03 228.27,653.70 227.37,653.18 226.68,652.47 226.19,651.56 225.91,650.46 225.82,649.16 225.94,647.67 215.89,647.39 215.15,650.28 214.57,651.43 213.85,652.38 212.99,653.13 212.00,653.68 210.86,654.03 209.59,654.18 208.17,654.14 207.96,664.67 211.60,665.02 214.54,665.28 216.99,665.45 219.14,665.53 221.20,665.53 223.35,665.43 225.80,665.25 228.74,664.99" radius="7.00">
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
    <junction id="c1" type="priority_stop" x="440.00" y="0.00" incLanes="d1_c1_0 d1_c1_1 b1_c1_0 b1_c1_1 c2_c1_0 c2_c1_1 :c1_w1_0 :c1_w2_0 :c1_w0_0" intLanes=":c1_6_0 :c1_1_0 :c1_2_0 :c1_7_0 :c1_4_0 :c1_5_0 :c1_c0_0 :c1_c1_0 :c1_c2_0" shape="451.83,5.86 452.04,-4.67 448.40,-5.02 445.46,-5.28 443.01,-5.45 440.86,-5.53 438.80,-5.53 436.65,-5.43 434.20,-5.25 431.26,-4.99 427.62,-4.63 427.83,5.90 430.64,5.97 431.73,6.30 432.63,6.82 433.32,7.53 433.81,8.44 434.09,9.54 434.18,10.84 434.06,12.33 444.11,12.61 444.85,9.72 445.43,8.57 446.15,7.62 447.01,6.87 448.00,6.32 449.14,5.97 450.41,5.82" radius="7.00">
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
    <junction id="c2" type="priority_stop" x="440.00" y="220.00" incLanes="c3_c2_0 c3_c2_1 d2_c2_0 d2_c2_1 c1_c2_0 c1_c2_1 b2_c2_0 b2_c2_1 :c2_w1_0 :c2_w2_0 :c2_w3_0 :c2_w0_0" intLanes=":c2_0_0 :c2_1_0 :c2_2_0 :c2_12_0 :c2_4_0 :c2_13_0 :c2_6_0 :c2_7_0 :c2_8_0 :c2_14_0 :c2_10_0 :c2_15_0 :c2_c0_0 :c2_c1_0 :c2_c2_0 :c2_c3_0" shape="435.87,232.47 445.92,232.18 445.91,229.49 446.20,228.38 446.69,227.43 447.39,226.63 448.28,225.98 449.38,225.50 450.67,225.16 452.17,224.99 452.13,214.47 449.33,214.27 448.15,213.88 447.11,213.30 446.22,212.52 445.48,211.55 444.88,210.39 444.43,209.03 444.13,207.48 434.07,207.77 434.11,210.57 433.82,211.69 433.33,212.62 432.64,213.36 431.74,213.92 430.64,214.29 429.33,214.47 427.82,214.46 427.78,224.98 430.63,225.50 431.83,226.01 432.88,226.68 433.78,227.51 434.53,228.51 435.13,229.66 435.57,230.99" radius="7.00">
        <request index="0"  response="1000000000010000" foes="1001000100010000" cont="0"/>
        <request index="1"  response="0000111000110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010110011110000" foes="0011110011110000" cont="0"/>
        <request index="3"  response="0001000000000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100011000000000" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0010010000000000" foes="0110010000000100" cont="0"/>
        <request index="7"  response="0000110000111000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000110000110011" foes="1100110000110011" cont="0"/>
        <request index="9"  response="0100000000000000" foes="1100000000100010" cont="1"/>
        <request index="10" response="0000000000000000" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000000011000" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="c3" type="allway_stop" x="440.00" y="440.00" incLanes="d3_c3_0 d3_c3_1 c2_c3_0 c2_c3_1 b3_c3_0 b3_c3_1 c4_c3_0 c4_c3_1 :c3_w1_0 :c3_w2_0 :c3_w3_0 :c3_w0_0" intLanes=":c3_0_0 :c3_1_0 :c3_2_0 :c3_3_0 :c3_4_0 :c3_5_0 :c3_6_0 :c3_7_0 :c3_8_0 :c3_9_0 :c3_10_0 :c3_11_0 :c3_c0_0 :c3_c1_0 :c3_c2_0 :c3_c3_0" shape="452.13,445.53 452.17,435.01 449.38,434.50 448.28,434.02 447.39,433.37 446.69,432.57 446.20,431.62 445.91,430.51 445.82,429.24 445.92,427.82 435.87,427.53 435.13,430.34 434.53,431.49 433.78,432.49 432.88,433.32 431.83,433.99 430.63,434.50 429.28,434.84 427.78,435.02 427.82,445.54 430.64,445.71 431.74,446.08 432.64,446.64 433.33,447.38 433.82,448.31 434.11,449.43 434.19,450.74 434.07,452.23 444.13,452.52 444.88,449.61 445.48,448.45 446.22,447.48 447.11,446.70 448.15,446.12 449.33,445.73 450.66,445.53" radius="7.00">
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
    <junction id="c4" type="priority_stop" x="440.00" y="660.00" incLanes="d4_c4_0 d4_c4_1 c3_c4_0 c3_c4_1 b4_c4_0 b4_c4_1 :c4_w1_0 :c4_w2_0 :c4_w0_0" intLanes=":c4_0_0 :c4_6_0 :c4_2_0 :c4_3_0 :c4_7_0 :c4_5_0 :c4_c0_0 :c4_c1_0 :c4_c2_0" shape="452.04,664.67 451.83,654.14 449.14,654.03 448.00,653.68 447.01,653.13 446.15,652.38 445.43,651.43 444.85,650.28 444.41,648.93 444.11,647.39 434.06,647.67 434.09,650.46 433.81,651.56 433.32,652.47 432.63,653.18 431.73,653.70 430.64,654.03 429.33,654.16 427.83,654.10 427.62,664.63 431.26,664.99 434.20,665.25 436.65,665.43 438.80,665.53 440.86,665.53 443.01,665.45 445.46,665.28 448.40,665.02" radius="7.00">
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
    <junction id="d1" type="priority" x="660.00" y="0.00" incLanes="c1_d1_0 c1_d1_1 d2_d1_0 d2_d1_1 :d1_w1_0" intLanes=":d1_0_0 :d1_1_0 :d1_c0_0" shape="647.68,-4.64 647.89,5.89 650.68,5.97 651.78,6.30 652.69,6.82 653.41,7.54 653.93,8.45 654.26,9.55 654.39,10.85 654.34,12.35 664.36,12.55 664.53,8.58 664.18,5.13 663.34,2.19 661.99,-0.23 660.13,-2.14 657.77,-3.54 654.91,-4.42 651.55,-4.78" radius="7.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="d2" type="priority_stop" x="660.00" y="220.00" incLanes="d1_d2_0 d1_d2_1 c2_d2_0 c2_d2_1 d3_d2_0 d3_d2_1 :d2_w1_0 :d2_w2_0 :d2_w0_0" intLanes=":d2_0_0 :d2_1_0 :d2_6_0 :d2_3_0 :d2_4_0 :d2_5_0 :d2_c0_0 :d2_c1_0 :d2_c2_0" shape="664.38,207.59 654.35,207.79 654.26,210.49 653.92,211.61 653.39,212.57 652.67,213.37 651.75,214.01 650.64,214.50 649.33,214.84 647.84,215.01 647.88,225.53 650.68,225.71 651.78,226.08 652.70,226.64 653.41,227.39 653.94,228.32 654.27,229.44 654.40,230.75 654.35,232.25 664.37,232.46 664.73,228.75 665.00,225.75 665.18,223.26 665.27,221.07 665.27,218.98 665.19,216.79 665.01,214.29 664.74,211.29" radius="7.00">
        <request index="0" response="000001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="100000000" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="0"/>
        <request index="5" response="000001100" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="d3" type="priority_stop" x="660.00" y="440.00" incLanes="d2_d3_0 d2_d3_1 c3_d3_0 c3_d3_1 d4_d3_0 d4_d3_1 :d3_w1_0 :d3_w2_0 :d3_w0_0" intLanes=":d3_0_0 :d3_1_0 :d3_6_0 :d3_3_0 :d3_4_0 :d3_5_0 :d3_c0_0 :d3_c1_0 :d3_c2_0" shape="664.37,427.54 654.35,427.75 654.27,430.56 653.94,431.68 653.41,432.61 652.70,433.36 651.78,433.92 650.68,434.29 649.38,434.47 647.88,434.47 647.84,444.99 650.64,445.50 651.75,445.99 652.67,446.63 653.39,447.43 653.92,448.39 654.26,449.51 654.40,450.78 654.35,452.21 664.38,452.41 664.74,448.71 665.01,445.71 665.19,443.21 665.27,441.02 665.27,438.93 665.18,436.74 665.00,434.25 664.73,431.25" radius="7.00">
        <request index="0" response="000001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="100000000" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="0"/>
        <request index="5" response="000001100" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="d4" type="priority" x="660.00" y="660.00" incLanes="d3_d4_0 d3_d4_1 c4_d4_0 c4_d4_1 :d4_w1_0" intLanes=":d4_0_0 :d4_2_0 :d4_c0_0" shape="664.36,647.45 654.34,647.65 654.26,650.45 653.93,651.55 653.41,652.46 652.69,653.18 651.78,653.70 650.68,654.03 649.38,654.17 647.89,654.11 647.68,664.64 651.55,664.78 654.91,664.42 657.77,663.54 660.13,662.14 661.99,660.23 663.34,657.81 664.18,654.87 664.53,651.42" radius="7.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="1"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>

    <junction id=":a1_2_0" type="internal" x="2.33" y="8.34" incLanes=":a1_1_0" intLanes=":a1_c0_0"/>
    <junction id=":a2_6_0" type="internal" x="2.37" y="228.20" incLanes=":a2_2_0" intLanes=":a2_5_0 :a2_c0_0 :a2_c1_0"/>
    <junction id=":a3_6_0" type="internal" x="2.33" y="448.25" incLanes=":a3_2_0" intLanes=":a3_5_0 :a3_c0_0 :a3_c1_0"/>
    <junction id=":b1_6_0" type="internal" x="222.44" y="8.33" incLanes=":b1_2_0" intLanes=":b1_5_0 :b1_c0_0 :b1_c1_0"/>
    <junction id=":b1_7_0" type="internal" x="212.88" y="-0.69" incLanes=":b1_5_0 c1_b1_1" intLanes=":b1_1_0 :b1_2_0 :b1_3_0 :b1_c0_0 :b1_c2_0"/>
    <junction id=":b3_12_0" type="internal" x="222.47" y="448.18" incLanes=":b3_3_0" intLanes=":b3_7_0 :b3_11_0 :b3_c0_0 :b3_c1_0"/>
    <junction id=":b3_13_0" type="internal" x="227.33" y="440.87" incLanes=":b3_5_0 a3_b3_1" intLanes=":b3_1_0 :b3_2_0 :b3_7_0 :b3_8_0 :b3_9_0 :b3_10_0 :b3_c1_0 :b3_c2_0"/>
    <junction id=":b3_14_0" type="internal" x="217.57" y="431.76" incLanes=":b3_9_0" intLanes=":b3_1_0 :b3_5_0 :b3_c2_0 :b3_c3_0"/>
    <junction id=":b3_15_0" type="internal" x="212.56" y="439.08" incLanes=":b3_11_0 c3_b3_1" intLanes=":b3_1_0 :b3_2_0 :b3_3_0 :b3_4_0 :b3_7_0 :b3_8_0 :b3_c0_0 :b3_c3_0"/>
    <junction id=":b4_6_0" type="internal" x="226.62" y="660.74" incLanes=":b4_1_0 a4_b4_1" intLanes=":b4_3_0 :b4_4_0 :b4_5_0 :b4_c0_0 :b4_c1_0"/>
    <junction id=":b4_7_0" type="internal" x="218.38" y="651.33" incLanes=":b4_4_0" intLanes=":b4_1_0 :b4_c1_0 :b4_c2_0"/>
    <junction id=":c1_6_0" type="internal" x="441.62" y="8.67" incLanes=":c1_0_0" intLanes=":c1_3_0 :c1_c0_0 :c1_c2_0"/>
    <junction id=":c1_7_0" type="internal" x="433.38" y="-0.74" incLanes=":c1_3_0 d1_c1_1" intLanes=":c1_0_0 :c1_1_0 :c1_5_0 :c1_c1_0 :c1_c2_0"/>
    <junction id=":c2_12_0" type="internal" x="442.47" y="228.18" incLanes=":c2_3_0" intLanes=":c2_7_0 :c2_11_0 :c2_c0_0 :c2_c1_0"/>
    <junction id=":c2_13_0" type="internal" x="447.33" y="220.87" incLanes=":c2_5_0 b2_c2_1" intLanes=":c2_1_0 :c2_2_0 :c2_7_0 :c2_8_0 :c2_9_0 :c2_10_0 :c2_c1_0 :c2_c2_0"/>
    <junction id=":c2_14_0" type="internal" x="437.57" y="211.76" incLanes=":c2_9_0" intLanes=":c2_1_0 :c2_5_0 :c2_c2_0 :c2_c3_0"/>
    <junction id=":c2_15_0" type="internal" x="432.56" y="219.08" incLanes=":c2_11_0 d2_c2_1" intLanes=":c2_1_0 :c2_2_0 :c2_3_0 :c2_4_0 :c2_7_0 :c2_8_0 :c2_c0_0 :c2_c3_0"/>
    <junction id=":c4_6_0" type="internal" x="447.12" y="660.69" incLanes=":c4_1_0 b4_c4_1" intLanes=":c4_3_0 :c4_4_0 :c4_5_0 :c4_c0_0 :c4_c1_0"/>
    <junction id=":c4_7_0" type="internal" x="437.56" y="651.67" incLanes=":c4_4_0" intLanes=":c4_1_0 :c4_c1_0 :c4_c2_0"/>
    <junction id=":d2_6_0" type="internal" x="657.63" y="211.80" incLanes=":d2_2_0" intLanes=":d2_5_0 :d2_c0_0 :d2_c1_0"/>
    <junction id=":d3_6_0" type="internal" x="657.67" y="431.75" incLanes=":d3_2_0" intLanes=":d3_5_0 :d3_c0_0 :d3_c1_0"/>
    <junction id=":d4_2_0" type="internal" x="657.67" y="651.66" incLanes=":d4_1_0" intLanes=":d4_c0_0"/>

    <connection from="a1_a2" to="a2_b2" fromLane="1" toLane="1" via=":a2_4_0" dir="r" state="s"/>
    <connection from="a1_a2" to="a2_a3" fromLane="1" toLane="1" via=":a2_5_0" dir="s" state="s"/>
    <connection from="a1_b1" to="b1_c1" fromLane="1" toLane="1" via=":b1_4_0" dir="s" state="M"/>
    <connection from="a1_b1" to="b1_b2" fromLane="1" toLane="1" via=":b1_5_0" dir="l" state="m"/>
    <connection from="a2_a1" to="a1_b1" fromLane="1" toLane="1" via=":a1_0_0" dir="l" state="M"/>
    <connection from="a2_a3" to="a3_b3" fromLane="1" toLane="1" via=":a3_4_0" dir="r" state="s"/>
    <connection from="a2_a3" to="a3_a4" fromLane="1" toLane="1" via=":a3_5_0" dir="s" state="s"/>
    <connection from="a2_b2" to="b2_b1" fromLane="1" toLane="1" via=":b2_6_0" dir="r" state="w"/>
    <connection from="a2_b2" to="b2_c2" fromLane="1" toLane="1" via=":b2_7_0" dir="s" state="w"/>
    <connection from="a2_b2" to="b2_b3" fromLane="1" toLane="1" via=":b2_8_0" dir="l" state="w"/>
    <connection from="a3_a2" to="a2_a1" fromLane="1" toLane="1" via=":a2_0_0" dir="s" state="s"/>
    <connection from="a3_a2" to="a2_b2" fromLane="1" toLane="1" via=":a2_1_0" dir="l" state="s"/>
    <connection from="a3_a4" to="a4_b4" fromLane="1" toLane="1" via=":a4_1_0" dir="r" state="m"/>
    <connection from="a3_b3" to="b3_b2" fromLane="1" toLane="1" via=":b3_9_0" dir="r" state="m"/>
    <connection from="a3_b3" to="b3_c3" fromLane="1" toLane="1" via=":b3_10_0" dir="s" state="M"/>
    <connection from="a3_b3" to="b3_b4" fromLane="1" toLane="1" via=":b3_11_0" dir="l" state="m"/>
    <connection from="a4_a3" to="a3_a2" fromLane="1" toLane="1" via=":a3_0_0" dir="s" state="s"/>
    <connection from="a4_a3" to="a3_b3" fromLane="1" toLane="1" via=":a3_1_0" dir="l" state="s"/>
    <connection from="a4_b4" to="b4_b3" fromLane="1" toLane="1" via=":b4_4_0" dir="r" state="m"/>
    <connection from="a4_b4" to="b4_c4" fromLane="1" toLane="1" via=":b4_5_0" dir="s" state="M"/>
    <connection from="b1_a1" to="a1_a2" fromLane="1" toLane="1" via=":a1_1_0" dir="r" state="m"/>
    <connection from="b1_b2" to="b2_c2" fromLane="1" toLane="1" via=":b2_3_0" dir="r" state="w"/>
    <connection from="b1_b2" to="b2_b3" fromLane="1" toLane="1" via=":b2_4_0" dir="s" state="w"/>
    <connection from="b1_b2" to="b2_a2" fromLane="1" toLane="1" via=":b2_5_0" dir="l" state="w"/>
    <connection from="b1_c1" to="c1_d1" fromLane="1" toLane="1" via=":c1_2_0" dir="s" state="M"/>
    <connection from="b1_c1" to="c1_c2" fromLane="1" toLane="1" via=":c1_3_0" dir="l" state="m"/>
    <connection from="b2_a2" to="a2_a3" fromLane="1" toLane="1" via=":a2_2_0" dir="r" state="m"/>
    <connection from="b2_a2" to="a2_a1" fromLane="1" toLane="1" via=":a2_3_0" dir="l" state="m"/>
    <connection from="b2_b1" to="b1_a1" fromLane="1" toLane="1" via=":b1_0_0" dir="r" state="s"/>
    <connection from="b2_b1" to="b1_c1" fromLane="1" toLane="1" via=":b1_1_0" dir="l" state="s"/>
    <connection from="b2_b3" to="b3_c3" fromLane="1" toLane="1" via=":b3_6_0" dir="r" state="s"/>
    <connection from="b2_b3" to="b3_b4" fromLane="1" toLane="1" via=":b3_7_0" dir="s" state="s"/>
    <connection from="b2_b3" to="b3_a3" fromLane="1" toLane="1" via=":b3_8_0" dir="l" state="s"/>
    <connection from="b2_c2" to="c2_c1" fromLane="1" toLane="1" via=":c2_9_0" dir="r" state="m"/>
    <connection from="b2_c2" to="c2_d2" fromLane="1" toLane="1" via=":c2_10_0" dir="s" state="M"/>
    <connection from="b2_c2" to="c2_c3" fromLane="1" toLane="1" via=":c2_11_0" dir="l" state="m"/>
    <connection from="b3_a3" to="a3_a4" fromLane="1" toLane="1" via=":a3_2_0" dir="r" state="m"/>
    <connection from="b3_a3" to="a3_a2" fromLane="1" toLane="1" via=":a3_3_0" dir="l" state="m"/>
    <connection from="b3_b2" to="b2_a2" fromLane="1" toLane="1" via=":b2_9_0" dir="r" state="w"/>
    <connection from="b3_b2" to="b2_b1" fromLane="1" toLane="1" via=":b2_10_0" dir="s" state="w"/>
    <connection from="b3_b2" to="b2_c2" fromLane="1" toLane="1" via=":b2_11_0" dir="l" state="w"/>
    <connection from="b3_b4" to="b4_c4" fromLane="1" toLane="1" via=":b4_2_0" dir="r" state="s"/>
    <connection from="b3_b4" to="b4_a4" fromLane="1" toLane="1" via=":b4_3_0" dir="l" state="s"/>
    <connection from="b3_c3" to="c3_c2" fromLane="1" toLane="1" via=":c3_6_0" dir="r" state="w"/>
    <connection from="b3_c3" to="c3_d3" fromLane="1" toLane="1" via=":c3_7_0" dir="s" state="w"/>
    <connection from="b3_c3" to="c3_c4" fromLane="1" toLane="1" via=":c3_8_0" dir="l" state="w"/>
    <connection from="b4_a4" to="a4_a3" fromLane="1" toLane="1" via=":a4_0_0" dir="l" state="M"/>
    <connection from="b4_b3" to="b3_a3" fromLane="1" toLane="1" via=":b3_0_0" dir="r" state="s"/>
    <connection from="b4_b3" to="b3_b2" fromLane="1" toLane="1" via=":b3_1_0" dir="s" state="s"/>
    <connection from="b4_b3" to="b3_c3" fromLane="1" toLane="1" via=":b3_2_0" dir="l" state="s"/>
    <connection from="b4_c4" to="c4_c3" fromLane="1" toLane="1" via=":c4_4_0" dir="r" state="m"/>
    <connection from="b4_c4" to="c4_d4" fromLane="1" toLane="1" via=":c4_5_0" dir="s" state="M"/>
    <connection from="c1_b1" to="b1_b2" fromLane="1" toLane="1" via=":b1_2_0" dir="r" state="m"/>
    <connection from="c1_b1" to="b1_a1" fromLane="1" toLane="1" via=":b1_3_0" dir="s" state="M"/>
    <connection from="c1_c2" to="c2_d2" fromLane="1" toLane="1" via=":c2_6_0" dir="r" state="s"/>
    <connection from="c1_c2" to="c2_c3" fromLane="1" toLane="1" via=":c2_7_0" dir="s" state="s"/>
    <connection from="c1_c2" to="c2_b2" fromLane="1" toLane="1" via=":c2_8_0" dir="l" state="s"/>
    <connection from="c1_d1" to="d1_d2" fromLane="1" toLane="1" via=":d1_0_0" dir="l" state="M"/>
    <connection from="c2_b2" to="b2_b3" fromLane="1" toLane="1" via=":b2_0_0" dir="r" state="w"/>
    <connection from="c2_b2" to="b2_a2" fromLane="1" toLane="1" via=":b2_1_0" dir="s" state="w"/>
    <connection from="c2_b2" to="b2_b1" fromLane="1" toLane="1" via=":b2_2_0" dir="l" state="w"/>
    <connection from="c2_c1" to="c1_b1" fromLane="1" toLane="1" via=":c1_4_0" dir="r" state="s"/>
    <connection from="c2_c1" to="c1_d1" fromLane="1" toLane="1" via=":c1_5_0" dir="l" state="s"/>
    <connection from="c2_c3" to="c3_d3" fromLane="1" toLane="1" via=":c3_3_0" dir="r" state="w"/>
    <connection from="c2_c3" to="c3_c4" fromLane="1" toLane="1" via=":c3_4_0" dir="s" state="w"/>
    <connection from="c2_c3" to="c3_b3" fromLane="1" toLane="1" via=":c3_5_0" dir="l" state="w"/>
    <connection from="c2_d2" to="d2_d1" fromLane="1" toLane="1" via=":d2_2_0" dir="r" state="m"/>
    <connection from="c2_d2" to="d2_d3" fromLane="1" toLane="1" via=":d2_3_0" dir="l" state="m"/>
    <connection from="c3_b3" to="b3_b4" fromLane="1" toLane="1" via=":b3_3_0" dir="r" state="m"/>
    <connection from="c3_b3" to="b3_a3" fromLane="1" toLane="1" via=":b3_4_0" dir="s" state="M"/>
    <connection from="c3_b3" to="b3_b2" fromLane="1" toLane="1" via=":b3_5_0" dir="l" state="m"/>
    <connection from="c3_c2" to="c2_b2" fromLane="1" toLane="1" via=":c2_0_0" dir="r" state="s"/>
    <connection from="c3_c2" to="c2_c1" fromLane="1" toLane="1" via=":c2_1_0" dir="s" state="s"/>
    <connection from="c3_c2" to="c2_d2" fromLane="1" toLane="1" via=":c2_2_0" dir="l" state="s"/>
    <connection from="c3_c4" to="c4_d4" fromLane="1" toLane="1" via=":c4_2_0" dir="r" state="s"/>
    <connection from="c3_c4" to="c4_b4" fromLane="1" toLane="1" via=":c4_3_0" dir="l" state="s"/>
    <connection from="c3_d3" to="d3_d2" fromLane="1" toLane="1" via=":d3_2_0" dir="r" state="m"/>
    <connection from="c3_d3" to="d3_d4" fromLane="1" toLane="1" via=":d3_3_0" dir="l" state="m"/>
    <connection from="c4_b4" to="b4_a4" fromLane="1" toLane="1" via=":b4_0_0" dir="s" state="M"/>
    <connection from="c4_b4" to="b4_b3" fromLane="1" toLane="1" via=":b4_1_0" dir="l" state="m"/>
    <connection from="c4_c3" to="c3_b3" fromLane="1" toLane="1" via=":c3_9_0" dir="r" state="w"/>
    <connection from="c4_c3" to="c3_c2" fromLane="1" toLane="1" via=":c3_10_0" dir="s" state="w"/>
    <connection from="c4_c3" to="c3_d3" fromLane="1" toLane="1" via=":c3_11_0" dir="l" state="w"/>
    <connection from="c4_d4" to="d4_d3" fromLane="1" toLane="1" via=":d4_1_0" dir="r" state="m"/>
    <connection from="d1_c1" to="c1_c2" fromLane="1" toLane="1" via=":c1_0_0" dir="r" state="m"/>
    <connection from="d1_c1" to="c1_b1" fromLane="1" toLane="1" via=":c1_1_0" dir="s" state="M"/>
    <connection from="d1_d2" to="d2_d3" fromLane="1" toLane="1" via=":d2_0_0" dir="s" state="s"/>
    <connection from="d1_d2" to="d2_c2" fromLane="1" toLane="1" via=":d2_1_0" dir="l" state="s"/>
    <connection from="d2_c2" to="c2_c3" fromLane="1" toLane="1" via=":c2_3_0" dir="r" state="m"/>
    <connection from="d2_c2" to="c2_b2" fromLane="1" toLane="1" via=":c2_4_0" dir="s" state="M"/>
    <connection from="d2_c2" to="c2_c1" fromLane="1" toLane="1" via=":c2_5_0" dir="l" state="m"/>
    <connection from="d2_d1" to="d1_c1" fromLane="1" toLane="1" via=":d1_1_0" dir="r" state="m"/>
    <connection from="d2_d3" to="d3_d4" fromLane="1" toLane="1" via=":d3_0_0" dir="s" state="s"/>
    <connection from="d2_d3" to="d3_c3" fromLane="1" toLane="1" via=":d3_1_0" dir="l" state="s"/>
    <connection from="d3_c3" to="c3_c4" fromLane="1" toLane="1" via=":c3_0_0" dir="r" state="w"/>
    <connection from="d3_c3" to="c3_b3" fromLane="1" toLane="1" via=":c3_1_0" dir="s" state="w"/>
    <connection from="d3_c3" to="c3_c2" fromLane="1" toLane="1" via=":c3_2_0" dir="l" state="w"/>
    <connection from="d3_d2" to="d2_c2" fromLane="1" toLane="1" via=":d2_4_0" dir="r" state="s"/>
    <connection from="d3_d2" to="d2_d1" fromLane="1" toLane="1" via=":d2_5_0" dir="s" state="s"/>
    <connection from="d3_d4" to="d4_c4" fromLane="1" toLane="1" via=":d4_0_0" dir="l" state="M"/>
    <connection from="d4_c4" to="c4_b4" fromLane="1" toLane="1" via=":c4_0_0" dir="s" state="M"/>
    <connection from="d4_c4" to="c4_c3" fromLane="1" toLane="1" via=":c4_1_0" dir="l" state="m"/>
    <connection from="d4_d3" to="d3_c3" fromLane="1" toLane="1" via=":d3_4_0" dir="r" state="s"/>
    <connection from="d4_d3" to="d3_d2" fromLane="1" toLane="1" via=":d3_5_0" dir="s" state="s"/>

    <connection from=":a1_0" to="a1_b1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a1_1" to="a1_a2" fromLane="0" toLane="1" via=":a1_2_0" dir="r" state="m"/>
    <connection from=":a1_2" to="a1_a2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":a2_0" to="a2_a1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":a2_1" to="a2_b2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a2_2" to="a2_a3" fromLane="0" toLane="1" via=":a2_6_0" dir="r" state="m"/>
    <connection from=":a2_6" to="a2_a3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":a2_3" to="a2_a1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a2_4" to="a2_b2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":a2_5" to="a2_a3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":a3_0" to="a3_a2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":a3_1" to="a3_b3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a3_2" to="a3_a4" fromLane="0" toLane="1" via=":a3_6_0" dir="r" state="m"/>
    <connection from=":a3_6" to="a3_a4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":a3_3" to="a3_a2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a3_4" to="a3_b3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":a3_5" to="a3_a4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":a4_0" to="a4_a3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a4_1" to="a4_b4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":b1_0" to="b1_a1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":b1_1" to="b1_c1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":b1_2" to="b1_b2" fromLane="0" toLane="1" via=":b1_6_0" dir="r" state="m"/>
    <connection from=":b1_6" to="b1_b2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":b1_3" to="b1_a1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b1_4" to="b1_c1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b1_5" to="b1_b2" fromLane="0" toLane="1" via=":b1_7_0" dir="l" state="m"/>
    <connection from=":b1_7" to="b1_b2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":b2_0" to="b2_b3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":b2_1" to="b2_a2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b2_2" to="b2_b1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":b2_3" to="b2_c2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":b2_4" to="b2_b3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b2_5" to="b2_a2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":b2_6" to="b2_b1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":b2_7" to="b2_c2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b2_8" to="b2_b3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":b2_9" to="b2_a2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":b2_10" to="b2_b1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b2_11" to="b2_c2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":b3_0" to="b3_a3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":b3_1" to="b3_b2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b3_2" to="b3_c3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":b3_3" to="b3_b4" fromLane="0" toLane="1" via=":b3_12_0" dir="r" state="m"/>
    <connection from=":b3_12" to="b3_b4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":b3_4" to="b3_a3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b3_5" to="b3_b2" fromLane="0" toLane="1" via=":b3_13_0" dir="l" state="m"/>
    <connection from=":b3_13" to="b3_b2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":b3_6" to="b3_c3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":b3_7" to="b3_b4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b3_8" to="b3_a3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":b3_9" to="b3_b2" fromLane="0" toLane="1" via=":b3_14_0" dir="r" state="m"/>
    <connection from=":b3_14" to="b3_b2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":b3_10" to="b3_c3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b3_11" to="b3_b4" fromLane="0" toLane="1" via=":b3_15_0" dir="l" state="m"/>
    <connection from=":b3_15" to="b3_b4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":b4_0" to="b4_a4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b4_1" to="b4_b3" fromLane="0" toLane="1" via=":b4_6_0" dir="l" state="m"/>
    <connection from=":b4_6" to="b4_b3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":b4_2" to="b4_c4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":b4_3" to="b4_a4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":b4_4" to="b4_b3" fromLane="0" toLane="1" via=":b4_7_0" dir="r" state="m"/>
    <connection from=":b4_7" to="b4_b3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":b4_5" to="b4_c4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c1_0" to="c1_c2" fromLane="0" toLane="1" via=":c1_6_0" dir="r" state="m"/>
    <connection from=":c1_6" to="c1_c2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c1_1" to="c1_b1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c1_2" to="c1_d1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c1_3" to="c1_c2" fromLane="0" toLane="1" via=":c1_7_0" dir="l" state="m"/>
    <connection from=":c1_7" to="c1_c2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c1_4" to="c1_b1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c1_5" to="c1_d1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c2_0" to="c2_b2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c2_1" to="c2_c1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c2_2" to="c2_d2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c2_3" to="c2_c3" fromLane="0" toLane="1" via=":c2_12_0" dir="r" state="m"/>
    <connection from=":c2_12" to="c2_c3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c2_4" to="c2_b2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c2_5" to="c2_c1" fromLane="0" toLane="1" via=":c2_13_0" dir="l" state="m"/>
    <connection from=":c2_13" to="c2_c1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c2_6" to="c2_d2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c2_7" to="c2_c3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c2_8" to="c2_b2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c2_9" to="c2_c1" fromLane="0" toLane="1" via=":c2_14_0" dir="r" state="m"/>
    <connection from=":c2_14" to="c2_c1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c2_10" to="c2_d2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c2_11" to="c2_c3" fromLane="0" toLane="1" via=":c2_15_0" dir="l" state="m"/>
    <connection from=":c2_15" to="c2_c3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c3_0" to="c3_c4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c3_1" to="c3_b3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c3_2" to="c3_c2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c3_3" to="c3_d3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c3_4" to="c3_c4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c3_5" to="c3_b3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c3_6" to="c3_c2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c3_7" to="c3_d3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c3_8" to="c3_c4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c3_9" to="c3_b3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c3_10" to="c3_c2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c3_11" to="c3_d3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c4_0" to="c4_b4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c4_1" to="c4_c3" fromLane="0" toLane="1" via=":c4_6_0" dir="l" state="m"/>
    <connection from=":c4_6" to="c4_c3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c4_2" to="c4_d4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c4_3" to="c4_b4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c4_4" to="c4_c3" fromLane="0" toLane="1" via=":c4_7_0" dir="r" state="m"/>
    <connection from=":c4_7" to="c4_c3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c4_5" to="c4_d4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":d1_0" to="d1_d2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":d1_1" to="d1_c1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":d2_0" to="d2_d3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":d2_1" to="d2_c2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":d2_2" to="d2_d1" fromLane="0" toLane="1" via=":d2_6_0" dir="r" state="m"/>
    <connection from=":d2_6" to="d2_d1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":d2_3" to="d2_d3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":d2_4" to="d2_c2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":d2_5" to="d2_d1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":d3_0" to="d3_d4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":d3_1" to="d3_c3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":d3_2" to="d3_d2" fromLane="0" toLane="1" via=":d3_6_0" dir="r" state="m"/>
    <connection from=":d3_6" to="d3_d2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":d3_3" to="d3_d4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":d3_4" to="d3_c3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":d3_5" to="d3_d2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":d4_0" to="d4_c4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":d4_1" to="d4_d3" fromLane="0" toLane="1" via=":d4_2_0" dir="r" state="m"/>
    <connection from=":d4_2" to="d4_d3" fromLane="0" toLane="1" dir="r" state="m"/>

    <connection from=":a1_c0" to=":a1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a1_w0" to="a1_b1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a2_a1" to=":a1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a1_w1" to=":a1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":a1_w1" to="a1_a2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b1_a1" to=":a1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a2_c0" to=":a2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a2_c1" to=":a2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a2_c2" to=":a2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a2_w0" to=":a2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":a2_w0" to="a2_a1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a3_a2" to=":a2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a2_w1" to=":a2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":a2_w1" to="a2_a3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b2_a2" to=":a2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a2_w2" to=":a2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":a2_w2" to="a2_b2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a1_a2" to=":a2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a3_c0" to=":a3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a3_c1" to=":a3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a3_c2" to=":a3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a3_w0" to=":a3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":a3_w0" to="a3_a2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a4_a3" to=":a3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a3_w1" to=":a3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":a3_w1" to="a3_a4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b3_a3" to=":a3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a3_w2" to=":a3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":a3_w2" to="a3_b3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a2_a3" to=":a3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a4_c0" to=":a4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a4_w0" to="a4_a3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b4_a4" to=":a4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a4_w1" to=":a4_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":a4_w1" to="a4_b4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a3_a4" to=":a4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b1_c0" to=":b1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b1_c1" to=":b1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b1_c2" to=":b1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b1_w0" to=":b1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":b1_w0" to="b1_a1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b2_b1" to=":b1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b1_w1" to=":b1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":b1_w1" to="b1_b2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c1_b1" to=":b1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b1_w2" to=":b1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":b1_w2" to="b1_c1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a1_b1" to=":b1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b2_c0" to=":b2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b2_c1" to=":b2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b2_c2" to=":b2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b2_c3" to=":b2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b2_w0" to=":b2_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":b2_w0" to="b2_b3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c2_b2" to=":b2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b2_w1" to=":b2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":b2_w1" to="b2_c2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b1_b2" to=":b2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b2_w2" to=":b2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":b2_w2" to="b2_b1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a2_b2" to=":b2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b2_w3" to=":b2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":b2_w3" to="b2_a2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b3_b2" to=":b2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b3_c0" to=":b3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b3_c1" to=":b3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b3_c2" to=":b3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b3_c3" to=":b3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b3_w0" to=":b3_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":b3_w0" to="b3_a3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b4_b3" to=":b3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b3_w1" to=":b3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":b3_w1" to="b3_b4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c3_b3" to=":b3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b3_w2" to=":b3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":b3_w2" to="b3_c3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b2_b3" to=":b3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b3_w3" to=":b3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":b3_w3" to="b3_b2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a3_b3" to=":b3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b4_c0" to=":b4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b4_c1" to=":b4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b4_c2" to=":b4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b4_w0" to=":b4_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":b4_w0" to="b4_a4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c4_b4" to=":b4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b4_w1" to=":b4_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":b4_w1" to="b4_c4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b3_b4" to=":b4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b4_w2" to=":b4_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":b4_w2" to="b4_b3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a4_b4" to=":b4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1_c0" to=":c1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1_c1" to=":c1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1_c2" to=":c1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1_w0" to=":c1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c1_w0" to="c1_c2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="d1_c1" to=":c1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1_w1" to=":c1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c1_w1" to="c1_d1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b1_c1" to=":c1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1_w2" to=":c1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c1_w2" to="c1_b1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c2_c1" to=":c1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2_c0" to=":c2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2_c1" to=":c2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2_c2" to=":c2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2_c3" to=":c2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2_w0" to=":c2_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c2_w0" to="c2_b2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c3_c2" to=":c2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2_w1" to=":c2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c2_w1" to="c2_c3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="d2_c2" to=":c2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2_w2" to=":c2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c2_w2" to="c2_d2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c1_c2" to=":c2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2_w3" to=":c2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c2_w3" to="c2_c1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b2_c2" to=":c2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3_c0" to=":c3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3_c1" to=":c3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3_c2" to=":c3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3_c3" to=":c3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3_w0" to=":c3_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c3_w0" to="c3_c4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="d3_c3" to=":c3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3_w1" to=":c3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c3_w1" to="c3_d3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c2_c3" to=":c3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3_w2" to=":c3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c3_w2" to="c3_c2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b3_c3" to=":c3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3_w3" to=":c3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c3_w3" to="c3_b3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c4_c3" to=":c3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4_c0" to=":c4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4_c1" to=":c4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4_c2" to=":c4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4_w0" to=":c4_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c4_w0" to="c4_b4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="d4_c4" to=":c4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4_w1" to=":c4_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c4_w1" to="c4_d4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c3_c4" to=":c4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4_w2" to=":c4_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c4_w2" to="c4_c3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b4_c4" to=":c4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d1_c0" to=":d1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d1_w0" to="d1_d2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c1_d1" to=":d1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d1_w1" to=":d1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":d1_w1" to="d1_c1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="d2_d1" to=":d1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d2_c0" to=":d2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d2_c1" to=":d2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d2_c2" to=":d2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d2_w0" to=":d2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":d2_w0" to="d2_d3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="d1_d2" to=":d2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d2_w1" to=":d2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":d2_w1" to="d2_d1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c2_d2" to=":d2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d2_w2" to=":d2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":d2_w2" to="d2_c2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="d3_d2" to=":d2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d3_c0" to=":d3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d3_c1" to=":d3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d3_c2" to=":d3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d3_w0" to=":d3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":d3_w0" to="d3_d4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="d2_d3" to=":d3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d3_w1" to=":d3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":d3_w1" to="d3_d2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c3_d3" to=":d3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d3_w2" to=":d3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":d3_w2" to="d3_c3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="d4_d3" to=":d3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d4_c0" to=":d4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d4_w0" to="d4_c4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="d3_d4" to=":d4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d4_w1" to=":d4_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":d4_w1" to="d4_d3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c4_d4" to=":d4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
