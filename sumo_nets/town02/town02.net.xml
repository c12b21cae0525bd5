<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T04:57:34.379310+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="town02.nod.xml"/>
        <edge-files value="town02.edg.xml"/>
        <type-files value="town02.typ.xml"/>
    </input>

    <output>
        <output-file value="town02.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,600.00,500.00" origBoundary="0.00,0.00,600.00,500.00" projParameter="!"/>

    <type id="avenue" priority="4" numLanes="2" speed="13.89" width="3.25"/>
    <type id="oneway" priority="2" numLanes="1" speed="11.11" spreadType="center" oneway="1" width="3.50"/>
    <type id="oneway_minor" priority="1" numLanes="1" speed="11.11" spreadType="center" oneway="1" width="3.50"/>
    <type id="street" priority="3" numLanes="1" speed="13.89" width="3.25"/>

    <edge id=":a0_0" function="internal">
        <lane id=":a0_0_0" index="0" disallow="pedestrian" speed="7.15" length="11.09" width="3.25" shape="-1.62,5.25 -1.20,2.24 0.09,0.09 2.24,-1.20 5.25,-1.62"/>
    </edge>
    <edge id=":a0_1" function="internal">
        <lane id=":a0_1_0" index="0" disallow="pedestrian" speed="5.39" length="5.85" width="3.25" shape="5.25,1.62 3.66,1.85 2.53,2.53 1.85,3.66 1.62,5.25"/>
    </edge>
    <edge id=":a0_c0" function="crossing" crossingEdges="a0_a1 a1_a0">
        <lane id=":a0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="3.25,3.25 -3.25,3.25" outlineShape="3.25,5.25 -3.25,5.25 -4.76,1.25 -5.12,3.05 -5.25,5.25 -3.25,5.25 -3.25,1.25 3.25,1.25 5.25,3.25 4.83,3.27 4.46,3.35 4.14,3.47 3.87,3.65 3.65,3.87 3.47,4.14 3.35,4.46 3.27,4.83"/>
    </edge>
    <edge id=":a0_w0" function="walkingarea">
        <lane id=":a0_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.00" width="4.00" shape="5.25,-3.25 5.25,-5.25 3.05,-5.12 1.10,-4.73 -0.58,-4.08 -2.01,-3.18 -3.18,-2.01 -4.08,-0.58 -4.73,1.10 -5.12,3.05 -5.25,5.25 -3.25,5.25 -3.15,3.47 -2.83,1.89 -2.31,0.53 -1.57,-0.63 -0.63,-1.57 0.53,-2.31 1.89,-2.83 3.47,-3.15"/>
    </edge>
    <edge id=":a0_w1" function="walkingarea">
        <lane id=":a0_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="3.25,5.25 5.25,5.25 5.25,3.25 4.83,3.27 4.46,3.35 4.14,3.47 3.87,3.65 3.65,3.87 3.47,4.14 3.35,4.46 3.27,4.83"/>
    </edge>
    <edge id=":a1_0" function="internal">
        <lane id=":a1_0_0" index="0" disallow="pedestrian" speed="13.89" length="19.50" width="3.25" shape="-1.62,133.75 -1.62,114.25"/>
    </edge>
    <edge id=":a1_1" function="internal">
        <lane id=":a1_1_0" index="0" disallow="pedestrian" speed="9.05" length="3.38" width="3.50" shape="-1.62,133.75 -0.88,130.45"/>
    </edge>
    <edge id=":a1_4" function="internal">
        <lane id=":a1_4_0" index="0" disallow="pedestrian" speed="9.05" length="15.05" width="3.50" shape="-0.88,130.45 -0.76,129.92 1.84,127.19 6.18,125.55 12.25,125.00"/>
    </edge>
    <edge id=":a1_2" function="internal">
        <lane id=":a1_2_0" index="0" disallow="pedestrian" speed="8.77" length="13.19" width="3.50" shape="1.62,114.25 2.29,118.95 4.28,122.31 7.60,124.33 8.25,124.42"/>
    </edge>
    <edge id=":a1_3" function="internal">
        <lane id=":a1_3_0" index="0" disallow="pedestrian" speed="13.89" length="19.50" width="3.25" shape="1.62,114.25 1.62,133.75"/>
    </edge>
    <edge id=":a1_5" function="internal">
        <lane id=":a1_5_0" index="0" disallow="pedestrian" speed="8.77" length="4.04" width="3.50" shape="8.25,124.42 12.25,125.00"/>
    </edge>
    <edge id=":a1_c0" function="crossing" crossingEdges="a1_a2 a2_a1">
        <lane id=":a1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="3.25,131.75 -3.25,131.75" outlineShape="3.25,133.75 -3.25,133.75 -3.25,129.75 4.34,129.75 4.25,129.86 3.69,130.98 3.36,132.28"/>
    </edge>
    <edge id=":a1_c1" function="crossing" crossingEdges="a1_b1">
        <lane id=":a1_c1_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="10.25,123.25 10.25,126.75" outlineShape="12.25,123.15 12.25,126.85 10.36,126.84 8.69,127.10 8.25,127.23 8.25,122.63 8.69,122.81 10.36,123.14"/>
    </edge>
    <edge id=":a1_c2" function="crossing" crossingEdges="a1_a0 a0_a1">
        <lane id=":a1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="-3.25,116.25 3.25,116.25" outlineShape="-3.25,114.25 3.25,114.25 3.36,116.14 3.69,117.81 3.87,118.25 -3.25,118.25"/>
    </edge>
    <edge id=":a1_w0" function="walkingarea">
        <lane id=":a1_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.42" width="4.00" shape="-3.25,118.25 -3.25,114.25 -5.25,114.25 -5.25,133.75 -3.25,133.75 -3.25,129.75"/>
    </edge>
    <edge id=":a1_w1" function="walkingarea">
        <lane id=":a1_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.69" width="4.00" shape="3.25,133.75 5.25,133.75 12.25,126.75 10.36,126.84 8.69,127.10 7.25,127.53 6.03,128.13 5.03,128.91 4.25,129.86 3.69,130.98 3.36,132.28"/>
    </edge>
    <edge id=":a1_w2" function="walkingarea">
        <lane id=":a1_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="12.25,123.25 12.25,121.25 5.25,114.25 3.25,114.25 3.36,116.14 3.69,117.81 4.25,119.25 5.03,120.47 6.03,121.47 7.25,122.25 8.69,122.81 10.36,123.14"/>
    </edge>
    <edge id=":a2_0" function="internal">
        <lane id=":a2_0_0" index="0" disallow="pedestrian" speed="13.89" length="31.00" width="3.25" shape="-1.62,265.50 -1.62,234.50"/>
    </edge>
    <edge id=":a2_1" function="internal">
        <lane id=":a2_1_0" index="0" disallow="pedestrian" speed="10.20" length="7.28" width="3.25" shape="-1.62,265.50 -0.90,258.26"/>
    </edge>
    <edge id=":a2_8" function="internal">
        <lane id=":a2_8_0" index="0" disallow="pedestrian" speed="10.20" length="16.41" width="3.25" shape="-0.90,258.26 -0.87,258.01 1.39,252.66 5.17,249.45 10.45,248.38"/>
    </edge>
    <edge id=":a2_2" function="internal">
        <lane id=":a2_2_0" index="0" allow="bicycle" speed="7.57" length="8.95" width="1.80" shape="10.45,257.40 6.91,257.91 4.37,259.42 3.13,261.50"/>
        <lane id=":a2_2_1" index="1" disallow="pedestrian" speed="8.40" length="11.68" width="3.25" shape="10.45,254.88 6.59,255.54 3.83,257.53 2.18,260.85 2.10,261.50"/>
    </edge>
    <edge id=":a2_4" function="internal">
        <lane id=":a2_4_0" index="0" disallow="pedestrian" speed="10.20" length="19.67" width="3.25" shape="10.45,251.62 5.17,250.55 1.39,247.34 -0.87,241.99 -1.22,238.50"/>
    </edge>
    <edge id=":a2_9" function="internal">
        <lane id=":a2_9_0" index="0" allow="bicycle" speed="7.57" length="4.11" width="1.80" shape="3.13,261.50 2.86,261.96 2.35,265.50"/>
        <lane id=":a2_9_1" index="1" disallow="pedestrian" speed="8.40" length="4.03" width="3.25" shape="2.10,261.50 1.62,265.50"/>
    </edge>
    <edge id=":a2_10" function="internal">
        <lane id=":a2_10_0" index="0" disallow="pedestrian" speed="10.20" length="4.02" width="3.25" shape="-1.22,238.50 -1.62,234.50"/>
    </edge>
    <edge id=":a2_5" function="internal">
        <lane id=":a2_5_0" index="0" allow="bicycle" speed="7.70" length="8.95" width="1.80" shape="2.35,234.50 2.86,238.04 4.38,240.58 6.45,241.82"/>
        <lane id=":a2_5_1" index="1" disallow="pedestrian" speed="8.40" length="11.62" width="3.25" shape="1.62,234.50 2.18,239.15 3.83,242.47 6.45,244.36"/>
    </edge>
    <edge id=":a2_7" function="internal">
        <lane id=":a2_7_0" index="0" disallow="pedestrian" speed="13.89" length="31.00" width="3.25" shape="1.62,234.50 1.62,265.50"/>
    </edge>
    <edge id=":a2_11" function="internal">
        <lane id=":a2_11_0" index="0" allow="bicycle" speed="7.70" length="4.11" width="1.80" shape="6.45,241.82 6.91,242.09 10.45,242.60"/>
        <lane id=":a2_11_1" index="1" disallow="pedestrian" speed="8.40" length="4.09" width="3.25" shape="6.45,244.36 6.59,244.46 10.45,245.12"/>
    </edge>
    <edge id=":a2_c0" function="crossing" crossingEdges="a2_a3 a3_a2">
        <lane id=":a2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="3.25,263.50 -3.25,263.50" outlineShape="3.25,265.50 -3.25,265.50 -3.25,261.50 4.05,261.50 3.61,262.66 3.34,263.99"/>
    </edge>
    <edge id=":a2_c1" function="crossing" crossingEdges="a2_b2 b2_a2">
        <lane id=":a2_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.60" width="4.00" shape="8.45,241.70 8.45,258.30" outlineShape="10.45,241.60 10.45,258.40 8.94,258.39 7.61,258.66 6.45,259.10 6.45,240.90 7.61,241.34 8.94,241.61"/>
    </edge>
    <edge id=":a2_c2" function="crossing" crossingEdges="a2_a1 a1_a2">
        <lane id=":a2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="-3.25,236.50 3.25,236.50" outlineShape="-3.25,234.50 3.25,234.50 3.34,236.01 3.61,237.34 4.05,238.50 -3.25,238.50"/>
    </edge>
    <edge id=":a2_w0" function="walkingarea">
        <lane id=":a2_w0_0" index="0" allow="pedestrian" speed="2.78" length="20.08" width="4.00" shape="-3.25,238.50 -3.25,234.50 -5.25,234.50 -5.25,265.50 -3.25,265.50 -3.25,261.50"/>
    </edge>
    <edge id=":a2_w1" function="walkingarea">
        <lane id=":a2_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.21" width="4.00" shape="3.25,265.50 5.25,265.50 10.45,260.30 10.45,258.30 8.94,258.39 7.61,258.66 6.45,259.10 5.47,259.72 4.67,260.52 4.05,261.50 3.61,262.66 3.34,263.99"/>
    </edge>
    <edge id=":a2_w2" function="walkingarea">
        <lane id=":a2_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.21" width="4.00" shape="10.45,241.70 10.45,239.70 5.25,234.50 3.25,234.50 3.34,236.01 3.61,237.34 4.05,238.50 4.67,239.48 5.47,240.28 6.45,240.90 7.61,241.34 8.94,241.61"/>
    </edge>
    <edge id=":a3_0" function="internal">
        <lane id=":a3_0_0" index="0" disallow="pedestrian" speed="13.89" length="19.50" width="3.25" shape="-1.62,385.75 -1.62,366.25"/>
    </edge>
    <edge id=":a3_1" function="internal">
        <lane id=":a3_1_0" index="0" disallow="pedestrian" speed="8.79" length="17.24" width="3.25" shape="12.25,375.00 7.60,375.67 4.28,377.69 2.29,381.05 1.62,385.75"/>
    </edge>
    <edge id=":a3_2" function="internal">
        <lane id=":a3_2_0" index="0" disallow="pedestrian" speed="9.07" length="18.43" width="3.25" shape="12.25,375.00 6.18,374.45 1.84,372.81 -0.76,370.08 -1.62,366.25"/>
    </edge>
    <edge id=":a3_3" function="internal">
        <lane id=":a3_3_0" index="0" disallow="pedestrian" speed="13.89" length="19.50" width="3.25" shape="1.62,366.25 1.62,385.75"/>
    </edge>
    <edge id=":a3_c0" function="crossing" crossingEdges="a3_a4 a4_a3">
        <lane id=":a3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="3.25,383.75 -3.25,383.75" outlineShape="3.25,385.75 -3.25,385.75 -3.25,381.75 3.87,381.75 3.69,382.19 3.36,383.86"/>
    </edge>
    <edge id=":a3_c1" function="crossing" crossingEdges="b3_a3">
        <lane id=":a3_c1_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="10.25,373.25 10.25,376.75" outlineShape="12.25,373.25 12.25,376.75 10.36,376.86 8.69,377.19 8.25,377.37 8.25,372.77 8.69,372.90 10.36,373.16"/>
    </edge>
    <edge id=":a3_c2" function="crossing" crossingEdges="a3_a2 a2_a3">
        <lane id=":a3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="-3.25,368.25 3.25,368.25" outlineShape="-3.25,366.25 3.25,366.25 3.36,367.72 3.69,369.02 4.25,370.14 4.34,370.25 -3.25,370.25"/>
    </edge>
    <edge id=":a3_w0" function="walkingarea">
        <lane id=":a3_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.42" width="4.00" shape="-3.25,370.25 -3.25,366.25 -5.25,366.25 -5.25,385.75 -3.25,385.75 -3.25,381.75"/>
    </edge>
    <edge id=":a3_w1" function="walkingarea">
        <lane id=":a3_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="3.25,385.75 5.25,385.75 12.25,378.75 12.25,376.75 10.36,376.86 8.69,377.19 7.25,377.75 6.03,378.53 5.03,379.53 4.25,380.75 3.69,382.19 3.36,383.86"/>
    </edge>
    <edge id=":a3_w2" function="walkingarea">
        <lane id=":a3_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.69" width="4.00" shape="12.25,373.25 5.25,366.25 3.25,366.25 3.36,367.72 3.69,369.02 4.25,370.14 5.03,371.09 6.03,371.87 7.25,372.47 8.69,372.90 10.36,373.16"/>
    </edge>
    <edge id=":a4_0" function="internal">
        <lane id=":a4_0_0" index="0" disallow="pedestrian" speed="7.15" length="11.09" width="3.25" shape="5.25,501.62 2.24,501.20 0.09,499.91 -1.20,497.76 -1.62,494.75"/>
    </edge>
    <edge id=":a4_1" function="internal">
        <lane id=":a4_1_0" index="0" disallow="pedestrian" speed="5.39" length="5.85" width="3.25" shape="1.62,494.75 1.85,496.34 2.53,497.47 3.66,498.15 5.25,498.38"/>
    </edge>
    <edge id=":a4_c0" function="crossing" crossingEdges="a4_b4 b4_a4">
        <lane id=":a4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="3.25,496.75 3.25,503.25" outlineShape="5.25,496.75 5.25,503.25 1.25,504.76 3.05,505.12 5.25,505.25 5.25,503.25 1.25,503.25 1.25,496.75 3.25,494.75 3.27,495.17 3.35,495.54 3.47,495.86 3.65,496.13 3.87,496.35 4.14,496.53 4.46,496.65 4.83,496.73"/>
    </edge>
    <edge id=":a4_w0" function="walkingarea">
        <lane id=":a4_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.00" width="4.00" shape="-3.25,494.75 -5.25,494.75 -5.12,496.95 -4.73,498.90 -4.08,500.58 -3.18,502.01 -2.01,503.18 -0.58,504.08 1.10,504.73 3.05,505.12 5.25,505.25 5.25,503.25 3.47,503.15 1.89,502.83 0.53,502.31 -0.63,501.57 -1.57,500.63 -2.31,499.47 -2.83,498.11 -3.15,496.53"/>
    </edge>
    <edge id=":a4_w1" function="walkingarea">
        <lane id=":a4_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="5.25,496.75 5.25,494.75 3.25,494.75 3.27,495.17 3.35,495.54 3.47,495.86 3.65,496.13 3.87,496.35 4.14,496.53 4.46,496.65 4.83,496.73"/>
    </edge>
    <edge id=":b0_0" function="internal">
        <lane id=":b0_0_0" index="0" disallow="pedestrian" speed="8.77" length="13.19" width="3.50" shape="160.75,1.62 156.05,2.29 152.69,4.28 150.67,7.60 150.58,8.25"/>
    </edge>
    <edge id=":b0_1" function="internal">
        <lane id=":b0_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.50" width="3.25" shape="160.75,1.62 141.25,1.62"/>
    </edge>
    <edge id=":b0_4" function="internal">
        <lane id=":b0_4_0" index="0" disallow="pedestrian" speed="8.77" length="4.04" width="3.50" shape="150.58,8.25 150.00,12.25"/>
    </edge>
    <edge id=":b0_2" function="internal">
        <lane id=":b0_2_0" index="0" disallow="pedestrian" speed="13.89" length="19.50" width="3.25" shape="141.25,-1.62 160.75,-1.62"/>
    </edge>
    <edge id=":b0_3" function="internal">
        <lane id=":b0_3_0" index="0" disallow="pedestrian" speed="9.05" length="3.38" width="3.50" shape="141.25,-1.62 144.55,-0.88"/>
    </edge>
    <edge id=":b0_5" function="internal">
        <lane id=":b0_5_0" index="0" disallow="pedestrian" speed="9.05" length="15.05" width="3.50" shape="144.55,-0.88 145.08,-0.76 147.81,1.84 149.45,6.18 150.00,12.25"/>
    </edge>
    <edge id=":b0_c0" function="crossing" crossingEdges="b0_b1">
        <lane id=":b0_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="151.75,10.25 148.25,10.25" outlineShape="151.85,12.25 148.15,12.25 148.16,10.36 147.90,8.69 147.77,8.25 152.37,8.25 152.19,8.69 151.86,10.36"/>
    </edge>
    <edge id=":b0_c1" function="crossing" crossingEdges="b0_c0 c0_b0">
        <lane id=":b0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="158.75,-3.25 158.75,3.25" outlineShape="160.75,-3.25 160.75,3.25 158.86,3.36 157.19,3.69 156.75,3.87 156.75,-3.25"/>
    </edge>
    <edge id=":b0_c2" function="crossing" crossingEdges="b0_a0 a0_b0">
        <lane id=":b0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="143.25,3.25 143.25,-3.25" outlineShape="141.25,3.25 141.25,-3.25 145.25,-3.25 145.25,4.34 145.14,4.25 144.02,3.69 142.72,3.36"/>
    </edge>
    <edge id=":b0_w0" function="walkingarea">
        <lane id=":b0_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="151.75,12.25 153.75,12.25 160.75,5.25 160.75,3.25 158.86,3.36 157.19,3.69 155.75,4.25 154.53,5.03 153.53,6.03 152.75,7.25 152.19,8.69 151.86,10.36"/>
    </edge>
    <edge id=":b0_w1" function="walkingarea">
        <lane id=":b0_w1_0" index="0" allow="pedestrian" speed="2.78" length="12.42" width="4.00" shape="156.75,-3.25 160.75,-3.25 160.75,-5.25 141.25,-5.25 141.25,-3.25 145.25,-3.25"/>
    </edge>
    <edge id=":b0_w2" function="walkingarea">
        <lane id=":b0_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.69" width="4.00" shape="141.25,3.25 141.25,5.25 148.25,12.25 148.16,10.36 147.90,8.69 147.47,7.25 146.87,6.03 146.09,5.03 145.14,4.25 144.02,3.69 142.72,3.36"/>
    </edge>
    <edge id=":b1_0" function="internal">
        <lane id=":b1_0_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="150.00,114.25 150.67,118.95 152.69,122.31 156.05,124.33 156.75,124.43"/>
    </edge>
    <edge id=":b1_1" function="internal">
        <lane id=":b1_1_0" index="0" disallow="pedestrian" speed="11.11" length="19.50" width="3.50" shape="150.00,114.25 150.00,133.75"/>
    </edge>
    <edge id=":b1_4" function="internal">
        <lane id=":b1_4_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="156.75,124.43 160.75,125.00"/>
    </edge>
    <edge id=":b1_2" function="internal">
        <lane id=":b1_2_0" index="0" disallow="pedestrian" speed="11.11" length="19.50" width="3.50" shape="141.25,125.00 160.75,125.00"/>
    </edge>
    <edge id=":b1_3" function="internal">
        <lane id=":b1_3_0" index="0" disallow="pedestrian" speed="8.01" length="14.11" width="3.50" shape="141.25,125.00 145.08,125.55 147.81,127.19 149.45,129.92 150.00,133.75"/>
    </edge>
    <edge id=":b1_c0" function="crossing" crossingEdges="b1_c1">
        <lane id=":b1_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="158.75,123.25 158.75,126.75" outlineShape="160.75,123.15 160.75,126.85 158.86,126.84 157.19,127.10 156.75,127.23 156.75,122.63 157.19,122.81 158.86,123.14"/>
    </edge>
    <edge id=":b1_c1" function="crossing" crossingEdges="b0_b1">
        <lane id=":b1_c1_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="148.25,116.25 151.75,116.25" outlineShape="148.15,114.25 151.85,114.25 151.86,116.14 152.19,117.81 152.37,118.25 147.77,118.25 147.90,117.81 148.16,116.14"/>
    </edge>
    <edge id=":b1_w0" function="walkingarea">
        <lane id=":b1_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.22" width="4.00" shape="151.75,133.75 153.75,133.75 160.75,126.75 158.86,126.84 157.19,127.10 155.75,127.53 154.53,128.13 153.53,128.91 152.75,129.86 152.19,130.98 151.86,132.28"/>
    </edge>
    <edge id=":b1_w1" function="walkingarea">
        <lane id=":b1_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="160.75,123.25 160.75,121.25 153.75,114.25 151.75,114.25 151.86,116.14 152.19,117.81 152.75,119.25 153.53,120.47 154.53,121.47 155.75,122.25 157.19,122.81 158.86,123.14"/>
    </edge>
    <edge id=":b1_w2" function="walkingarea">
        <lane id=":b1_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.22" width="4.00" shape="148.25,114.25 141.25,121.25 141.25,123.25 142.72,123.14 144.02,122.81 145.14,122.25 146.09,121.47 146.87,120.47 147.47,119.25 147.90,117.81 148.16,116.14"/>
    </edge>
    <edge id=":b2_0" function="internal">
        <lane id=":b2_0_0" index="0" allow="bicycle" speed="7.57" length="8.95" width="1.80" shape="158.95,257.40 155.41,257.91 152.88,259.42 151.63,261.50"/>
    </edge>
    <edge id=":b2_1" function="internal">
        <lane id=":b2_1_0" index="0" allow="bicycle" speed="13.89" length="15.90" width="1.80" shape="158.95,257.40 143.05,257.40"/>
    </edge>
    <edge id=":b2_2" function="internal">
        <lane id=":b2_2_0" index="0" disallow="pedestrian" speed="8.42" length="5.75" width="3.50" shape="158.95,254.88 155.03,255.54 153.58,256.57"/>
    </edge>
    <edge id=":b2_3" function="internal">
        <lane id=":b2_3_0" index="0" disallow="pedestrian" speed="13.89" length="15.90" width="3.25" shape="158.95,254.88 143.05,254.88"/>
        <lane id=":b2_3_1" index="1" disallow="pedestrian" speed="13.89" length="15.90" width="3.25" shape="158.95,251.62 143.05,251.62"/>
    </edge>
    <edge id=":b2_13" function="internal">
        <lane id=":b2_13_0" index="0" allow="bicycle" speed="7.57" length="4.11" width="1.80" shape="151.63,261.50 151.36,261.96 150.85,265.50"/>
    </edge>
    <edge id=":b2_14" function="internal">
        <lane id=":b2_14_0" index="0" disallow="pedestrian" speed="8.42" length="10.05" width="3.50" shape="153.58,256.57 152.24,257.53 150.56,260.85 150.00,265.50"/>
    </edge>
    <edge id=":b2_5" function="internal">
        <lane id=":b2_5_0" index="0" allow="bicycle" speed="7.73" length="8.95" width="1.80" shape="150.85,234.50 151.36,238.04 152.88,240.58 154.95,241.82"/>
        <lane id=":b2_5_1" index="1" disallow="pedestrian" speed="8.44" length="11.73" width="3.25" shape="150.00,234.50 150.56,239.15 152.24,242.47 154.95,244.40"/>
    </edge>
    <edge id=":b2_7" function="internal">
        <lane id=":b2_7_0" index="0" disallow="pedestrian" speed="11.11" length="31.00" width="3.50" shape="150.00,234.50 150.00,265.50"/>
    </edge>
    <edge id=":b2_8" function="internal">
        <lane id=":b2_8_0" index="0" disallow="pedestrian" speed="9.45" length="15.18" width="3.25" shape="150.00,234.50 149.57,241.99 148.26,247.34 147.05,249.14"/>
    </edge>
    <edge id=":b2_15" function="internal">
        <lane id=":b2_15_0" index="0" allow="bicycle" speed="7.73" length="4.11" width="1.80" shape="154.95,241.82 155.41,242.09 158.95,242.60"/>
        <lane id=":b2_15_1" index="1" disallow="pedestrian" speed="8.44" length="4.08" width="3.25" shape="154.95,244.40 155.03,244.46 158.95,245.12"/>
    </edge>
    <edge id=":b2_16" function="internal">
        <lane id=":b2_16_0" index="0" disallow="pedestrian" speed="9.45" length="4.94" width="3.25" shape="147.05,249.14 146.09,250.55 143.05,251.62"/>
    </edge>
    <edge id=":b2_9" function="internal">
        <lane id=":b2_9_0" index="0" allow="bicycle" speed="13.89" length="15.90" width="1.80" shape="143.05,242.60 158.95,242.60"/>
        <lane id=":b2_9_1" index="1" disallow="pedestrian" speed="13.89" length="15.90" width="3.25" shape="143.05,245.12 158.95,245.12"/>
        <lane id=":b2_9_2" index="2" disallow="pedestrian" speed="13.89" length="15.90" width="3.25" shape="143.05,248.38 158.95,248.38"/>
    </edge>
    <edge id=":b2_12" function="internal">
        <lane id=":b2_12_0" index="0" disallow="pedestrian" speed="9.43" length="2.34" width="3.50" shape="143.05,248.38 145.25,249.15"/>
    </edge>
    <edge id=":b2_17" function="internal">
        <lane id=":b2_17_0" index="0" disallow="pedestrian" speed="9.43" length="17.78" width="3.50" shape="145.25,249.15 146.09,249.45 148.26,252.66 149.57,258.01 150.00,265.50"/>
    </edge>
    <edge id=":b2_c0" function="crossing" crossingEdges="b2_b3">
        <lane id=":b2_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="151.75,263.50 148.25,263.50" outlineShape="151.85,265.50 148.15,265.50 148.19,263.99 147.99,262.66 147.67,261.50 152.55,261.50 152.11,262.66 151.84,263.99"/>
    </edge>
    <edge id=":b2_c1" function="crossing" crossingEdges="b2_c2 c2_b2">
        <lane id=":b2_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.60" width="4.00" shape="156.95,241.70 156.95,258.30" outlineShape="158.95,241.60 158.95,258.40 157.44,258.39 156.11,258.66 154.95,259.10 154.95,240.90 156.11,241.34 157.44,241.61"/>
    </edge>
    <edge id=":b2_c2" function="crossing" crossingEdges="b1_b2">
        <lane id=":b2_c2_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="148.25,236.50 151.75,236.50" outlineShape="148.15,234.50 151.85,234.50 151.84,236.01 152.11,237.34 152.55,238.50 147.67,238.50 147.99,237.34 148.19,236.01"/>
    </edge>
    <edge id=":b2_c3" function="crossing" crossingEdges="b2_a2 a2_b2">
        <lane id=":b2_c3_0" index="0" allow="pedestrian" speed="2.78" length="16.60" width="4.00" shape="145.05,258.30 145.05,241.70" outlineShape="143.05,258.40 143.05,241.60 144.14,241.61 145.10,241.34 145.94,240.90 146.65,240.28 147.05,239.72 147.05,260.28 146.65,259.72 145.94,259.10 145.10,258.66 144.14,258.39"/>
    </edge>
    <edge id=":b2_w0" function="walkingarea">
        <lane id=":b2_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.21" width="4.00" shape="151.75,265.50 153.75,265.50 158.95,260.30 158.95,258.30 157.44,258.39 156.11,258.66 154.95,259.10 153.97,259.72 153.17,260.52 152.55,261.50 152.11,262.66 151.84,263.99"/>
    </edge>
    <edge id=":b2_w1" function="walkingarea">
        <lane id=":b2_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.21" width="4.00" shape="158.95,241.70 158.95,239.70 153.75,234.50 151.75,234.50 151.84,236.01 152.11,237.34 152.55,238.50 153.17,239.48 153.97,240.28 154.95,240.90 156.11,241.34 157.44,241.61"/>
    </edge>
    <edge id=":b2_w2" function="walkingarea">
        <lane id=":b2_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.01" width="4.00" shape="148.25,234.50 143.05,239.70 143.05,241.70 144.14,241.61 145.10,241.34 145.94,240.90 146.65,240.28 147.22,239.48 147.67,238.50 147.99,237.34 148.19,236.01"/>
    </edge>
    <edge id=":b2_w3" function="walkingarea">
        <lane id=":b2_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.01" width="4.00" shape="143.05,258.30 143.05,260.30 148.25,265.50 148.19,263.99 147.99,262.66 147.67,261.50 147.22,260.52 146.65,259.72 145.94,259.10 145.10,258.66 144.14,258.39"/>
    </edge>
    <edge id=":b3_0" function="internal">
        <lane id=":b3_0_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="160.75,375.00 156.05,375.67 152.69,377.69 150.67,381.05 150.57,381.75"/>
    </edge>
    <edge id=":b3_1" function="internal">
        <lane id=":b3_1_0" index="0" disallow="pedestrian" speed="11.11" length="19.50" width="3.50" shape="160.75,375.00 141.25,375.00"/>
    </edge>
    <edge id=":b3_4" function="internal">
        <lane id=":b3_4_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="150.57,381.75 150.00,385.75"/>
    </edge>
    <edge id=":b3_2" function="internal">
        <lane id=":b3_2_0" index="0" disallow="pedestrian" speed="11.11" length="19.50" width="3.50" shape="150.00,366.25 150.00,385.75"/>
    </edge>
    <edge id=":b3_3" function="internal">
        <lane id=":b3_3_0" index="0" disallow="pedestrian" speed="8.01" length="14.11" width="3.50" shape="150.00,366.25 149.45,370.08 147.81,372.81 145.08,374.45 141.25,375.00"/>
    </edge>
    <edge id=":b3_c0" function="crossing" crossingEdges="b3_b4">
        <lane id=":b3_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="151.75,383.75 148.25,383.75" outlineShape="151.85,385.75 148.15,385.75 148.16,383.86 147.90,382.19 147.77,381.75 152.37,381.75 152.19,382.19 151.86,383.86"/>
    </edge>
    <edge id=":b3_c1" function="crossing" crossingEdges="c3_b3">
        <lane id=":b3_c1_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="158.75,373.25 158.75,376.75" outlineShape="160.75,373.25 160.75,376.75 158.86,376.86 157.19,377.19 156.75,377.37 156.75,372.77 157.19,372.90 158.86,373.16"/>
    </edge>
    <edge id=":b3_w0" function="walkingarea">
        <lane id=":b3_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="151.75,385.75 153.75,385.75 160.75,378.75 160.75,376.75 158.86,376.86 157.19,377.19 155.75,377.75 154.53,378.53 153.53,379.53 152.75,380.75 152.19,382.19 151.86,383.86"/>
    </edge>
    <edge id=":b3_w1" function="walkingarea">
        <lane id=":b3_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.22" width="4.00" shape="160.75,373.25 153.75,366.25 151.75,366.25 151.86,367.72 152.19,369.02 152.75,370.14 153.53,371.09 154.53,371.87 155.75,372.47 157.19,372.90 158.86,373.16"/>
    </edge>
    <edge id=":b3_w2" function="walkingarea">
        <lane id=":b3_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.22" width="4.00" shape="141.25,376.75 141.25,378.75 148.25,385.75 148.16,383.86 147.90,382.19 147.47,380.75 146.87,379.53 146.09,378.53 145.14,377.75 144.02,377.19 142.72,376.86"/>
    </edge>
    <edge id=":b4_0" function="internal">
        <lane id=":b4_0_0" index="0" disallow="pedestrian" speed="13.89" length="19.50" width="3.25" shape="160.75,501.62 141.25,501.62"/>
    </edge>
    <edge id=":b4_1" function="internal">
        <lane id=":b4_1_0" index="0" disallow="pedestrian" speed="8.79" length="17.24" width="3.25" shape="150.00,487.75 150.67,492.40 152.69,495.72 156.05,497.71 160.75,498.38"/>
    </edge>
    <edge id=":b4_2" function="internal">
        <lane id=":b4_2_0" index="0" disallow="pedestrian" speed="9.07" length="18.43" width="3.25" shape="150.00,487.75 149.45,493.82 147.81,498.16 145.08,500.76 141.25,501.62"/>
    </edge>
    <edge id=":b4_3" function="internal">
        <lane id=":b4_3_0" index="0" disallow="pedestrian" speed="13.89" length="19.50" width="3.25" shape="141.25,498.38 160.75,498.38"/>
    </edge>
    <edge id=":b4_c0" function="crossing" crossingEdges="b4_c4 c4_b4">
        <lane id=":b4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="158.75,496.75 158.75,503.25" outlineShape="160.75,496.75 160.75,503.25 156.75,503.25 156.75,496.13 157.19,496.31 158.86,496.64"/>
    </edge>
    <edge id=":b4_c1" function="crossing" crossingEdges="b3_b4">
        <lane id=":b4_c1_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="148.25,489.75 151.75,489.75" outlineShape="148.15,487.75 151.85,487.75 151.86,489.64 152.19,491.31 152.37,491.75 147.77,491.75 147.90,491.31 148.16,489.64"/>
    </edge>
    <edge id=":b4_c2" function="crossing" crossingEdges="b4_a4 a4_b4">
        <lane id=":b4_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="143.25,503.25 143.25,496.75" outlineShape="141.25,503.25 141.25,496.75 142.72,496.64 144.02,496.31 145.14,495.75 145.25,495.66 145.25,503.25"/>
    </edge>
    <edge id=":b4_w0" function="walkingarea">
        <lane id=":b4_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.42" width="4.00" shape="145.25,503.25 141.25,503.25 141.25,505.25 160.75,505.25 160.75,503.25 156.75,503.25"/>
    </edge>
    <edge id=":b4_w1" function="walkingarea">
        <lane id=":b4_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="160.75,496.75 160.75,494.75 153.75,487.75 151.75,487.75 151.86,489.64 152.19,491.31 152.75,492.75 153.53,493.97 154.53,494.97 155.75,495.75 157.19,496.31 158.86,496.64"/>
    </edge>
    <edge id=":b4_w2" function="walkingarea">
        <lane id=":b4_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.69" width="4.00" shape="148.25,487.75 141.25,494.75 141.25,496.75 142.72,496.64 144.02,496.31 145.14,495.75 146.09,494.97 146.87,493.97 147.47,492.75 147.90,491.31 148.16,489.64"/>
    </edge>
    <edge id=":c0_0" function="internal">
        <lane id=":c0_0_0" index="0" disallow="pedestrian" speed="8.74" length="13.09" width="3.25" shape="295.12,12.25 294.46,7.60 292.47,4.28 289.15,2.29 288.50,2.20"/>
    </edge>
    <edge id=":c0_1" function="internal">
        <lane id=":c0_1_0" index="0" disallow="pedestrian" speed="10.48" length="21.03" width="3.25" shape="298.38,12.25 299.45,6.18 302.66,1.84 308.01,-0.76 311.50,-1.16"/>
    </edge>
    <edge id=":c0_6" function="internal">
        <lane id=":c0_6_0" index="0" disallow="pedestrian" speed="8.74" length="4.04" width="3.25" shape="288.50,2.20 284.50,1.62"/>
    </edge>
    <edge id=":c0_7" function="internal">
        <lane id=":c0_7_0" index="0" disallow="pedestrian" speed="10.48" length="4.03" width="3.25" shape="311.50,-1.16 315.50,-1.62"/>
    </edge>
    <edge id=":c0_2" function="internal">
        <lane id=":c0_2_0" index="0" disallow="pedestrian" speed="8.74" length="13.09" width="3.25" shape="315.50,1.62 310.85,2.29 307.53,4.28 305.54,7.60 305.45,8.25"/>
    </edge>
    <edge id=":c0_3" function="internal">
        <lane id=":c0_3_0" index="0" disallow="pedestrian" speed="13.89" length="31.00" width="3.25" shape="315.50,1.62 284.50,1.62"/>
    </edge>
    <edge id=":c0_8" function="internal">
        <lane id=":c0_8_0" index="0" disallow="pedestrian" speed="8.74" length="4.04" width="3.25" shape="305.45,8.25 304.88,12.25"/>
    </edge>
    <edge id=":c0_4" function="internal">
        <lane id=":c0_4_0" index="0" disallow="pedestrian" speed="13.89" length="31.00" width="3.25" shape="284.50,-1.62 315.50,-1.62"/>
    </edge>
    <edge id=":c0_5" function="internal">
        <lane id=":c0_5_0" index="0" disallow="pedestrian" speed="10.48" length="6.36" width="3.25" shape="284.50,-1.62 290.82,-0.89"/>
    </edge>
    <edge id=":c0_9" function="internal">
        <lane id=":c0_9_0" index="0" disallow="pedestrian" speed="10.48" length="18.69" width="3.25" shape="290.82,-0.89 291.99,-0.76 297.34,1.84 300.55,6.18 301.62,12.25"/>
    </edge>
    <edge id=":c0_c0" function="crossing" crossingEdges="c0_c1 c1_c0">
        <lane id=":c0_c0_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="306.50,10.25 293.50,10.25" outlineShape="306.50,12.25 293.50,12.25 293.39,10.36 293.06,8.69 292.88,8.25 307.12,8.25 306.94,8.69 306.61,10.36"/>
    </edge>
    <edge id=":c0_c1" function="crossing" crossingEdges="c0_d0 d0_c0">
        <lane id=":c0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="313.50,-3.25 313.50,3.25" outlineShape="315.50,-3.25 315.50,3.25 313.61,3.36 311.94,3.69 311.50,3.87 311.50,-3.25"/>
    </edge>
    <edge id=":c0_c2" function="crossing" crossingEdges="c0_b0 b0_c0">
        <lane id=":c0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="286.50,3.25 286.50,-3.25" outlineShape="284.50,3.25 284.50,-3.25 288.50,-3.25 288.50,3.87 288.06,3.69 286.39,3.36"/>
    </edge>
    <edge id=":c0_w0" function="walkingarea">
        <lane id=":c0_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="284.50,3.25 284.50,5.25 291.50,12.25 293.50,12.25 293.39,10.36 293.06,8.69 292.50,7.25 291.72,6.03 290.72,5.03 289.50,4.25 288.06,3.69 286.39,3.36"/>
    </edge>
    <edge id=":c0_w1" function="walkingarea">
        <lane id=":c0_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="306.50,12.25 308.50,12.25 315.50,5.25 315.50,3.25 313.61,3.36 311.94,3.69 310.50,4.25 309.28,5.03 308.28,6.03 307.50,7.25 306.94,8.69 306.61,10.36"/>
    </edge>
    <edge id=":c0_w2" function="walkingarea">
        <lane id=":c0_w2_0" index="0" allow="pedestrian" speed="2.78" length="20.08" width="4.00" shape="311.50,-3.25 315.50,-3.25 315.50,-5.25 284.50,-5.25 284.50,-3.25 288.50,-3.25"/>
    </edge>
    <edge id=":c1_0" function="internal">
        <lane id=":c1_0_0" index="0" disallow="pedestrian" speed="13.89" length="19.50" width="3.25" shape="295.12,133.75 295.12,114.25"/>
        <lane id=":c1_0_1" index="1" disallow="pedestrian" speed="13.89" length="19.50" width="3.25" shape="298.38,133.75 298.38,114.25"/>
    </edge>
    <edge id=":c1_2" function="internal">
        <lane id=":c1_2_0" index="0" disallow="pedestrian" speed="9.69" length="2.82" width="3.50" shape="298.38,133.75 299.13,131.04"/>
    </edge>
    <edge id=":c1_9" function="internal">
        <lane id=":c1_9_0" index="0" disallow="pedestrian" speed="9.69" length="18.49" width="3.50" shape="299.13,131.04 299.45,129.92 302.66,127.19 308.01,125.55 315.50,125.00"/>
    </edge>
    <edge id=":c1_3" function="internal">
        <lane id=":c1_3_0" index="0" disallow="pedestrian" speed="8.77" length="13.19" width="3.50" shape="304.88,114.25 305.54,118.95 307.53,122.31 310.85,124.33 311.50,124.42"/>
    </edge>
    <edge id=":c1_4" function="internal">
        <lane id=":c1_4_0" index="0" disallow="pedestrian" speed="13.89" length="19.50" width="3.25" shape="304.88,114.25 304.88,133.75"/>
        <lane id=":c1_4_1" index="1" disallow="pedestrian" speed="13.89" length="19.50" width="3.25" shape="301.62,114.25 301.62,133.75"/>
    </edge>
    <edge id=":c1_10" function="internal">
        <lane id=":c1_10_0" index="0" disallow="pedestrian" speed="8.77" length="4.04" width="3.50" shape="311.50,124.42 315.50,125.00"/>
    </edge>
    <edge id=":c1_6" function="internal">
        <lane id=":c1_6_0" index="0" disallow="pedestrian" speed="8.79" length="13.20" width="3.25" shape="284.50,125.00 289.15,124.33 292.47,122.31 294.46,118.95 294.56,118.25"/>
    </edge>
    <edge id=":c1_7" function="internal">
        <lane id=":c1_7_0" index="0" disallow="pedestrian" speed="11.11" length="31.00" width="3.50" shape="284.50,125.00 315.50,125.00"/>
    </edge>
    <edge id=":c1_8" function="internal">
        <lane id=":c1_8_0" index="0" disallow="pedestrian" speed="9.71" length="17.06" width="3.25" shape="284.50,125.00 291.99,125.55 297.34,127.19 300.35,129.75"/>
    </edge>
    <edge id=":c1_11" function="internal">
        <lane id=":c1_11_0" index="0" disallow="pedestrian" speed="8.79" length="4.04" width="3.25" shape="294.56,118.25 295.12,114.25"/>
    </edge>
    <edge id=":c1_12" function="internal">
        <lane id=":c1_12_0" index="0" disallow="pedestrian" speed="9.71" length="4.24" width="3.25" shape="300.35,129.75 300.55,129.92 301.62,133.75"/>
    </edge>
    <edge id=":c1_c0" function="crossing" crossingEdges="c1_c2 c2_c1">
        <lane id=":c1_c0_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="306.50,131.75 293.50,131.75" outlineShape="306.50,133.75 293.50,133.75 293.39,132.28 293.06,130.98 292.50,129.86 292.41,129.75 307.59,129.75 307.50,129.86 306.94,130.98 306.61,132.28"/>
    </edge>
    <edge id=":c1_c1" function="crossing" crossingEdges="c1_d1">
        <lane id=":c1_c1_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="313.50,123.25 313.50,126.75" outlineShape="315.50,123.15 315.50,126.85 313.61,126.84 311.94,127.10 311.50,127.23 311.50,122.63 311.94,122.81 313.61,123.14"/>
    </edge>
    <edge id=":c1_c2" function="crossing" crossingEdges="c1_c0 c0_c1">
        <lane id=":c1_c2_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="293.50,116.25 306.50,116.25" outlineShape="293.50,114.25 306.50,114.25 306.61,116.14 306.94,117.81 307.12,118.25 292.88,118.25 293.06,117.81 293.39,116.14"/>
    </edge>
    <edge id=":c1_c3" function="crossing" crossingEdges="b1_c1">
        <lane id=":c1_c3_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="286.50,126.75 286.50,123.25" outlineShape="284.50,126.85 284.50,123.15 286.39,123.14 288.06,122.81 288.50,122.63 288.50,127.23 288.06,127.10 286.39,126.84"/>
    </edge>
    <edge id=":c1_w0" function="walkingarea">
        <lane id=":c1_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.69" width="4.00" shape="284.50,126.75 291.50,133.75 293.50,133.75 293.39,132.28 293.06,130.98 292.50,129.86 291.72,128.91 290.72,128.13 289.50,127.53 288.06,127.10 286.39,126.84"/>
    </edge>
    <edge id=":c1_w1" function="walkingarea">
        <lane id=":c1_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.69" width="4.00" shape="306.50,133.75 308.50,133.75 315.50,126.75 313.61,126.84 311.94,127.10 310.50,127.53 309.28,128.13 308.28,128.91 307.50,129.86 306.94,130.98 306.61,132.28"/>
    </edge>
    <edge id=":c1_w2" function="walkingarea">
        <lane id=":c1_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="315.50,123.25 315.50,121.25 308.50,114.25 306.50,114.25 306.61,116.14 306.94,117.81 307.50,119.25 308.28,120.47 309.28,121.47 310.50,122.25 311.94,122.81 313.61,123.14"/>
    </edge>
    <edge id=":c1_w3" function="walkingarea">
        <lane id=":c1_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="293.50,114.25 291.50,114.25 284.50,121.25 284.50,123.25 286.39,123.14 288.06,122.81 289.50,122.25 290.72,121.47 291.72,120.47 292.50,119.25 293.06,117.81 293.39,116.14"/>
    </edge>
    <edge id=":c2_0" function="internal">
        <lane id=":c2_0_0" index="0" allow="bicycle" speed="7.70" length="8.95" width="1.80" shape="294.40,265.50 293.89,261.96 292.38,259.42 290.30,258.18"/>
        <lane id=":c2_0_1" index="1" disallow="pedestrian" speed="8.40" length="11.62" width="3.25" shape="295.12,265.50 294.57,260.85 292.92,257.53 290.30,255.64"/>
    </edge>
    <edge id=":c2_2" function="internal">
        <lane id=":c2_2_0" index="0" disallow="pedestrian" speed="13.89" length="31.00" width="3.25" shape="295.12,265.50 295.12,234.50"/>
        <lane id=":c2_2_1" index="1" disallow="pedestrian" speed="13.89" length="31.00" width="3.25" shape="298.38,265.50 298.38,234.50"/>
    </edge>
    <edge id=":c2_4" function="internal">
        <lane id=":c2_4_0" index="0" disallow="pedestrian" speed="10.70" length="5.77" width="3.25" shape="298.38,265.50 299.11,259.77"/>
    </edge>
    <edge id=":c2_22" function="internal">
        <lane id=":c2_22_0" index="0" allow="bicycle" speed="7.70" length="4.11" width="1.80" shape="290.30,258.18 289.84,257.91 286.30,257.40"/>
        <lane id=":c2_22_1" index="1" disallow="pedestrian" speed="8.40" length="4.09" width="3.25" shape="290.30,255.64 290.16,255.54 286.30,254.88"/>
    </edge>
    <edge id=":c2_23" function="internal">
        <lane id=":c2_23_0" index="0" disallow="pedestrian" speed="10.70" length="20.41" width="3.25" shape="299.11,259.77 299.33,258.01 302.21,252.66 307.00,249.45 313.70,248.38"/>
    </edge>
    <edge id=":c2_5" function="internal">
        <lane id=":c2_5_0" index="0" allow="bicycle" speed="7.57" length="8.95" width="1.80" shape="313.70,257.40 310.16,257.91 307.62,259.42 306.38,261.50"/>
    </edge>
    <edge id=":c2_6" function="internal">
        <lane id=":c2_6_0" index="0" allow="bicycle" speed="13.89" length="27.40" width="1.80" shape="313.70,257.40 286.30,257.40"/>
    </edge>
    <edge id=":c2_7" function="internal">
        <lane id=":c2_7_0" index="0" disallow="pedestrian" speed="8.40" length="5.68" width="3.25" shape="313.70,254.88 309.84,255.54 308.41,256.57"/>
    </edge>
    <edge id=":c2_8" function="internal">
        <lane id=":c2_8_0" index="0" disallow="pedestrian" speed="13.89" length="27.40" width="3.25" shape="313.70,254.88 286.30,254.88"/>
        <lane id=":c2_8_1" index="1" disallow="pedestrian" speed="13.89" length="27.40" width="3.25" shape="313.70,251.62 286.30,251.62"/>
    </edge>
    <edge id=":c2_10" function="internal">
        <lane id=":c2_10_0" index="0" disallow="pedestrian" speed="10.70" length="4.67" width="3.25" shape="313.70,251.62 309.09,250.89"/>
    </edge>
    <edge id=":c2_24" function="internal">
        <lane id=":c2_24_0" index="0" allow="bicycle" speed="7.57" length="4.11" width="1.80" shape="306.38,261.50 306.11,261.96 305.60,265.50"/>
    </edge>
    <edge id=":c2_25" function="internal">
        <lane id=":c2_25_0" index="0" disallow="pedestrian" speed="8.40" length="10.03" width="3.25" shape="308.41,256.57 307.08,257.53 305.43,260.85 304.88,265.50"/>
    </edge>
    <edge id=":c2_26" function="internal">
        <lane id=":c2_26_0" index="0" disallow="pedestrian" speed="10.70" length="21.51" width="3.25" shape="309.09,250.89 307.00,250.55 302.21,247.34 299.33,241.99 298.38,234.50"/>
    </edge>
    <edge id=":c2_11" function="internal">
        <lane id=":c2_11_0" index="0" allow="bicycle" speed="7.70" length="8.95" width="1.80" shape="305.60,234.50 306.11,238.04 307.62,240.58 309.70,241.82"/>
        <lane id=":c2_11_1" index="1" disallow="pedestrian" speed="8.40" length="11.62" width="3.25" shape="304.88,234.50 305.43,239.15 307.08,242.47 309.70,244.36"/>
    </edge>
    <edge id=":c2_13" function="internal">
        <lane id=":c2_13_0" index="0" disallow="pedestrian" speed="13.89" length="31.00" width="3.25" shape="304.88,234.50 304.88,265.50"/>
        <lane id=":c2_13_1" index="1" disallow="pedestrian" speed="13.89" length="31.00" width="3.25" shape="301.62,234.50 301.62,265.50"/>
    </edge>
    <edge id=":c2_15" function="internal">
        <lane id=":c2_15_0" index="0" disallow="pedestrian" speed="10.70" length="5.77" width="3.25" shape="301.62,234.50 300.89,240.23"/>
    </edge>
    <edge id=":c2_27" function="internal">
        <lane id=":c2_27_0" index="0" allow="bicycle" speed="7.70" length="4.11" width="1.80" shape="309.70,241.82 310.16,242.09 313.70,242.60"/>
        <lane id=":c2_27_1" index="1" disallow="pedestrian" speed="8.40" length="4.09" width="3.25" shape="309.70,244.36 309.84,244.46 313.70,245.12"/>
    </edge>
    <edge id=":c2_28" function="internal">
        <lane id=":c2_28_0" index="0" disallow="pedestrian" speed="10.70" length="20.41" width="3.25" shape="300.89,240.23 300.67,241.99 297.79,247.34 293.00,250.55 286.30,251.62"/>
    </edge>
    <edge id=":c2_16" function="internal">
        <lane id=":c2_16_0" index="0" allow="bicycle" speed="7.57" length="8.95" width="1.80" shape="286.30,242.60 289.84,242.09 292.38,240.57 293.62,238.50"/>
    </edge>
    <edge id=":c2_17" function="internal">
        <lane id=":c2_17_0" index="0" allow="bicycle" speed="13.89" length="27.40" width="1.80" shape="286.30,242.60 313.70,242.60"/>
    </edge>
    <edge id=":c2_18" function="internal">
        <lane id=":c2_18_0" index="0" disallow="pedestrian" speed="8.40" length="5.68" width="3.25" shape="286.30,245.12 290.16,244.46 291.59,243.43"/>
    </edge>
    <edge id=":c2_19" function="internal">
        <lane id=":c2_19_0" index="0" disallow="pedestrian" speed="13.89" length="27.40" width="3.25" shape="286.30,245.12 313.70,245.12"/>
        <lane id=":c2_19_1" index="1" disallow="pedestrian" speed="13.89" length="27.40" width="3.25" shape="286.30,248.38 313.70,248.38"/>
    </edge>
    <edge id=":c2_21" function="internal">
        <lane id=":c2_21_0" index="0" disallow="pedestrian" speed="10.70" length="4.67" width="3.25" shape="286.30,248.38 290.91,249.11"/>
    </edge>
    <edge id=":c2_29" function="internal">
        <lane id=":c2_29_0" index="0" allow="bicycle" speed="7.57" length="4.11" width="1.80" shape="293.62,238.50 293.89,238.04 294.40,234.50"/>
    </edge>
    <edge id=":c2_30" function="internal">
        <lane id=":c2_30_0" index="0" disallow="pedestrian" speed="8.40" length="10.03" width="3.25" shape="291.59,243.43 292.92,242.47 294.57,239.15 295.12,234.50"/>
    </edge>
    <edge id=":c2_31" function="internal">
        <lane id=":c2_31_0" index="0" disallow="pedestrian" speed="10.70" length="21.51" width="3.25" shape="290.91,249.11 293.00,249.45 297.79,252.66 300.67,258.01 301.62,265.50"/>
    </edge>
    <edge id=":c2_c0" function="crossing" crossingEdges="c2_c3 c3_c2">
        <lane id=":c2_c0_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="306.50,263.50 293.50,263.50" outlineShape="306.50,265.50 293.50,265.50 293.41,263.99 293.14,262.66 292.70,261.50 307.30,261.50 306.86,262.66 306.59,263.99"/>
    </edge>
    <edge id=":c2_c1" function="crossing" crossingEdges="c2_d2 d2_c2">
        <lane id=":c2_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.60" width="4.00" shape="311.70,241.70 311.70,258.30" outlineShape="313.70,241.60 313.70,258.40 312.19,258.39 310.86,258.66 309.70,259.10 309.70,240.90 310.86,241.34 312.19,241.61"/>
    </edge>
    <edge id=":c2_c2" function="crossing" crossingEdges="c2_c1 c1_c2">
        <lane id=":c2_c2_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="293.50,236.50 306.50,236.50" outlineShape="293.50,234.50 306.50,234.50 306.59,236.01 306.86,237.34 307.30,238.50 292.70,238.50 293.14,237.34 293.41,236.01"/>
    </edge>
    <edge id=":c2_c3" function="crossing" crossingEdges="c2_b2 b2_c2">
        <lane id=":c2_c3_0" index="0" allow="pedestrian" speed="2.78" length="16.60" width="4.00" shape="288.30,258.30 288.30,241.70" outlineShape="286.30,258.40 286.30,241.60 287.81,241.61 289.14,241.34 290.30,240.90 290.30,259.10 289.14,258.66 287.81,258.39"/>
    </edge>
    <edge id=":c2_w0" function="walkingarea">
        <lane id=":c2_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.21" width="4.00" shape="286.30,258.30 286.30,260.30 291.50,265.50 293.50,265.50 293.41,263.99 293.14,262.66 292.70,261.50 292.08,260.52 291.28,259.72 290.30,259.10 289.14,258.66 287.81,258.39"/>
    </edge>
    <edge id=":c2_w1" function="walkingarea">
        <lane id=":c2_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.21" width="4.00" shape="306.50,265.50 308.50,265.50 313.70,260.30 313.70,258.30 312.19,258.39 310.86,258.66 309.70,259.10 308.72,259.72 307.92,260.52 307.30,261.50 306.86,262.66 306.59,263.99"/>
    </edge>
    <edge id=":c2_w2" function="walkingarea">
        <lane id=":c2_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.21" width="4.00" shape="313.70,241.70 313.70,239.70 308.50,234.50 306.50,234.50 306.59,236.01 306.86,237.34 307.30,238.50 307.92,239.48 308.72,240.28 309.70,240.90 310.86,241.34 312.19,241.61"/>
    </edge>
    <edge id=":c2_w3" function="walkingarea">
        <lane id=":c2_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.21" width="4.00" shape="293.50,234.50 291.50,234.50 286.30,239.70 286.30,241.70 287.81,241.61 289.14,241.34 290.30,240.90 291.28,240.28 292.08,239.48 292.70,238.50 293.14,237.34 293.41,236.01"/>
    </edge>
    <edge id=":c3_0" function="internal">
        <lane id=":c3_0_0" index="0" disallow="pedestrian" speed="8.77" length="13.19" width="3.50" shape="295.12,385.75 294.46,381.05 292.47,377.69 289.15,375.67 288.50,375.58"/>
    </edge>
    <edge id=":c3_1" function="internal">
        <lane id=":c3_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.50" width="3.25" shape="295.12,385.75 295.12,366.25"/>
        <lane id=":c3_1_1" index="1" disallow="pedestrian" speed="13.89" length="19.50" width="3.25" shape="298.38,385.75 298.38,366.25"/>
    </edge>
    <edge id=":c3_9" function="internal">
        <lane id=":c3_9_0" index="0" disallow="pedestrian" speed="8.77" length="4.04" width="3.50" shape="288.50,375.58 284.50,375.00"/>
    </edge>
    <edge id=":c3_3" function="internal">
        <lane id=":c3_3_0" index="0" disallow="pedestrian" speed="8.79" length="13.20" width="3.25" shape="315.50,375.00 310.85,375.67 307.53,377.69 305.54,381.05 305.44,381.75"/>
    </edge>
    <edge id=":c3_4" function="internal">
        <lane id=":c3_4_0" index="0" disallow="pedestrian" speed="11.11" length="31.00" width="3.50" shape="315.50,375.00 284.50,375.00"/>
    </edge>
    <edge id=":c3_5" function="internal">
        <lane id=":c3_5_0" index="0" disallow="pedestrian" speed="9.71" length="17.06" width="3.25" shape="315.50,375.00 308.01,374.45 302.66,372.81 299.65,370.25"/>
    </edge>
    <edge id=":c3_10" function="internal">
        <lane id=":c3_10_0" index="0" disallow="pedestrian" speed="8.79" length="4.04" width="3.25" shape="305.44,381.75 304.88,385.75"/>
    </edge>
    <edge id=":c3_11" function="internal">
        <lane id=":c3_11_0" index="0" disallow="pedestrian" speed="9.71" length="4.24" width="3.25" shape="299.65,370.25 299.45,370.08 298.38,366.25"/>
    </edge>
    <edge id=":c3_6" function="internal">
        <lane id=":c3_6_0" index="0" disallow="pedestrian" speed="13.89" length="19.50" width="3.25" shape="304.88,366.25 304.88,385.75"/>
        <lane id=":c3_6_1" index="1" disallow="pedestrian" speed="13.89" length="19.50" width="3.25" shape="301.62,366.25 301.62,385.75"/>
    </edge>
    <edge id=":c3_8" function="internal">
        <lane id=":c3_8_0" index="0" disallow="pedestrian" speed="9.69" length="2.82" width="3.50" shape="301.62,366.25 300.87,368.96"/>
    </edge>
    <edge id=":c3_12" function="internal">
        <lane id=":c3_12_0" index="0" disallow="pedestrian" speed="9.69" length="18.49" width="3.50" shape="300.87,368.96 300.55,370.08 297.34,372.81 291.99,374.45 284.50,375.00"/>
    </edge>
    <edge id=":c3_c0" function="crossing" crossingEdges="c3_c4 c4_c3">
        <lane id=":c3_c0_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="306.50,383.75 293.50,383.75" outlineShape="306.50,385.75 293.50,385.75 293.39,383.86 293.06,382.19 292.88,381.75 307.12,381.75 306.94,382.19 306.61,383.86"/>
    </edge>
    <edge id=":c3_c1" function="crossing" crossingEdges="d3_c3">
        <lane id=":c3_c1_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="313.50,373.25 313.50,376.75" outlineShape="315.50,373.25 315.50,376.75 313.61,376.86 311.94,377.19 311.50,377.37 311.50,372.77 311.94,372.90 313.61,373.16"/>
    </edge>
    <edge id=":c3_c2" function="crossing" crossingEdges="c3_c2 c2_c3">
        <lane id=":c3_c2_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="293.50,368.25 306.50,368.25" outlineShape="293.50,366.25 306.50,366.25 306.61,367.72 306.94,369.02 307.50,370.14 307.59,370.25 292.41,370.25 292.50,370.14 293.06,369.02 293.39,367.72"/>
    </edge>
    <edge id=":c3_c3" function="crossing" crossingEdges="c3_b3">
        <lane id=":c3_c3_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="286.50,376.75 286.50,373.25" outlineShape="284.50,376.75 284.50,373.25 286.39,373.16 288.06,372.90 288.50,372.77 288.50,377.37 288.06,377.19 286.39,376.86"/>
    </edge>
    <edge id=":c3_w0" function="walkingarea">
        <lane id=":c3_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="284.50,376.75 284.50,378.75 291.50,385.75 293.50,385.75 293.39,383.86 293.06,382.19 292.50,380.75 291.72,379.53 290.72,378.53 289.50,377.75 288.06,377.19 286.39,376.86"/>
    </edge>
    <edge id=":c3_w1" function="walkingarea">
        <lane id=":c3_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="306.50,385.75 308.50,385.75 315.50,378.75 315.50,376.75 313.61,376.86 311.94,377.19 310.50,377.75 309.28,378.53 308.28,379.53 307.50,380.75 306.94,382.19 306.61,383.86"/>
    </edge>
    <edge id=":c3_w2" function="walkingarea">
        <lane id=":c3_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.69" width="4.00" shape="315.50,373.25 308.50,366.25 306.50,366.25 306.61,367.72 306.94,369.02 307.50,370.14 308.28,371.09 309.28,371.87 310.50,372.47 311.94,372.90 313.61,373.16"/>
    </edge>
    <edge id=":c3_w3" function="walkingarea">
        <lane id=":c3_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.69" width="4.00" shape="293.50,366.25 291.50,366.25 284.50,373.25 286.39,373.16 288.06,372.90 289.50,372.47 290.72,371.87 291.72,371.09 292.50,370.14 293.06,369.02 293.39,367.72"/>
    </edge>
    <edge id=":c4_0" function="internal">
        <lane id=":c4_0_0" index="0" disallow="pedestrian" speed="13.89" length="31.00" width="3.25" shape="315.50,501.62 284.50,501.62"/>
    </edge>
    <edge id=":c4_1" function="internal">
        <lane id=":c4_1_0" index="0" disallow="pedestrian" speed="10.48" length="6.36" width="3.25" shape="315.50,501.62 309.18,500.89"/>
    </edge>
    <edge id=":c4_6" function="internal">
        <lane id=":c4_6_0" index="0" disallow="pedestrian" speed="10.48" length="18.69" width="3.25" shape="309.18,500.89 308.01,500.76 302.66,498.16 299.45,493.82 298.38,487.75"/>
    </edge>
    <edge id=":c4_2" function="internal">
        <lane id=":c4_2_0" index="0" disallow="pedestrian" speed="8.74" length="13.09" width="3.25" shape="304.88,487.75 305.54,492.40 307.53,495.72 310.85,497.71 311.50,497.80"/>
    </edge>
    <edge id=":c4_3" function="internal">
        <lane id=":c4_3_0" index="0" disallow="pedestrian" speed="10.48" length="21.03" width="3.25" shape="301.62,487.75 300.55,493.82 297.34,498.16 291.99,500.76 288.50,501.16"/>
    </edge>
    <edge id=":c4_7" function="internal">
        <lane id=":c4_7_0" index="0" disallow="pedestrian" speed="8.74" length="4.04" width="3.25" shape="311.50,497.80 315.50,498.38"/>
    </edge>
    <edge id=":c4_8" function="internal">
        <lane id=":c4_8_0" index="0" disallow="pedestrian" speed="10.48" length="4.03" width="3.25" shape="288.50,501.16 284.50,501.62"/>
    </edge>
    <edge id=":c4_4" function="internal">
        <lane id=":c4_4_0" index="0" disallow="pedestrian" speed="8.74" length="13.09" width="3.25" shape="284.50,498.38 289.15,497.71 292.47,495.72 294.46,492.40 294.55,491.75"/>
    </edge>
    <edge id=":c4_5" function="internal">
        <lane id=":c4_5_0" index="0" disallow="pedestrian" speed="13.89" length="31.00" width="3.25" shape="284.50,498.38 315.50,498.38"/>
    </edge>
    <edge id=":c4_9" function="internal">
        <lane id=":c4_9_0" index="0" disallow="pedestrian" speed="8.74" length="4.04" width="3.25" shape="294.55,491.75 295.12,487.75"/>
    </edge>
    <edge id=":c4_c0" function="crossing" crossingEdges="c4_d4 d4_c4">
        <lane id=":c4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="313.50,496.75 313.50,503.25" outlineShape="315.50,496.75 315.50,503.25 311.50,503.25 311.50,496.13 311.94,496.31 313.61,496.64"/>
    </edge>
    <edge id=":c4_c1" function="crossing" crossingEdges="c4_c3 c3_c4">
        <lane id=":c4_c1_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="293.50,489.75 306.50,489.75" outlineShape="293.50,487.75 306.50,487.75 306.61,489.64 306.94,491.31 307.12,491.75 292.88,491.75 293.06,491.31 293.39,489.64"/>
    </edge>
    <edge id=":c4_c2" function="crossing" crossingEdges="c4_b4 b4_c4">
        <lane id=":c4_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="286.50,503.25 286.50,496.75" outlineShape="284.50,503.25 284.50,496.75 286.39,496.64 288.06,496.31 288.50,496.13 288.50,503.25"/>
    </edge>
    <edge id=":c4_w0" function="walkingarea">
        <lane id=":c4_w0_0" index="0" allow="pedestrian" speed="2.78" length="20.08" width="4.00" shape="288.50,503.25 284.50,503.25 284.50,505.25 315.50,505.25 315.50,503.25 311.50,503.25"/>
    </edge>
    <edge id=":c4_w1" function="walkingarea">
        <lane id=":c4_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="315.50,496.75 315.50,494.75 308.50,487.75 306.50,487.75 306.61,489.64 306.94,491.31 307.50,492.75 308.28,493.97 309.28,494.97 310.50,495.75 311.94,496.31 313.61,496.64"/>
    </edge>
    <edge id=":c4_w2" function="walkingarea">
        <lane id=":c4_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="293.50,487.75 291.50,487.75 284.50,494.75 284.50,496.75 286.39,496.64 288.06,496.31 289.50,495.75 290.72,494.97 291.72,493.97 292.50,492.75 293.06,491.31 293.39,489.64"/>
    </edge>
    <edge id=":d0_0" function="internal">
        <lane id=":d0_0_0" index="0" disallow="pedestrian" speed="8.79" length="17.24" width="3.25" shape="450.00,12.25 449.33,7.60 447.31,4.28 443.95,2.29 439.25,1.62"/>
    </edge>
    <edge id=":d0_1" function="internal">
        <lane id=":d0_1_0" index="0" disallow="pedestrian" speed="9.07" length="18.43" width="3.25" shape="450.00,12.25 450.55,6.18 452.19,1.84 454.92,-0.76 458.75,-1.62"/>
    </edge>
    <edge id=":d0_2" function="internal">
        <lane id=":d0_2_0" index="0" disallow="pedestrian" speed="13.89" length="19.50" width="3.25" shape="458.75,1.62 439.25,1.62"/>
    </edge>
    <edge id=":d0_3" function="internal">
        <lane id=":d0_3_0" index="0" disallow="pedestrian" speed="13.89" length="19.50" width="3.25" shape="439.25,-1.62 458.75,-1.62"/>
    </edge>
    <edge id=":d0_c0" function="crossing" crossingEdges="d1_d0">
        <lane id=":d0_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="451.75,10.25 448.25,10.25" outlineShape="451.75,12.25 448.25,12.25 448.14,10.36 447.81,8.69 447.63,8.25 452.23,8.25 452.10,8.69 451.84,10.36"/>
    </edge>
    <edge id=":d0_c1" function="crossing" crossingEdges="d0_e0 e0_d0">
        <lane id=":d0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="456.75,-3.25 456.75,3.25" outlineShape="458.75,-3.25 458.75,3.25 457.28,3.36 455.98,3.69 454.86,4.25 454.75,4.34 454.75,-3.25"/>
    </edge>
    <edge id=":d0_c2" function="crossing" crossingEdges="d0_c0 c0_d0">
        <lane id=":d0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="441.25,3.25 441.25,-3.25" outlineShape="439.25,3.25 439.25,-3.25 443.25,-3.25 443.25,3.87 442.81,3.69 441.14,3.36"/>
    </edge>
    <edge id=":d0_w0" function="walkingarea">
        <lane id=":d0_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="439.25,3.25 439.25,5.25 446.25,12.25 448.25,12.25 448.14,10.36 447.81,8.69 447.25,7.25 446.47,6.03 445.47,5.03 444.25,4.25 442.81,3.69 441.14,3.36"/>
    </edge>
    <edge id=":d0_w1" function="walkingarea">
        <lane id=":d0_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.69" width="4.00" shape="451.75,12.25 458.75,5.25 458.75,3.25 457.28,3.36 455.98,3.69 454.86,4.25 453.91,5.03 453.13,6.03 452.53,7.25 452.10,8.69 451.84,10.36"/>
    </edge>
    <edge id=":d0_w2" function="walkingarea">
        <lane id=":d0_w2_0" index="0" allow="pedestrian" speed="2.78" length="12.42" width="4.00" shape="454.75,-3.25 458.75,-3.25 458.75,-5.25 439.25,-5.25 439.25,-3.25 443.25,-3.25"/>
    </edge>
    <edge id=":d1_0" function="internal">
        <lane id=":d1_0_0" index="0" disallow="pedestrian" speed="11.11" length="19.50" width="3.50" shape="450.00,133.75 450.00,114.25"/>
    </edge>
    <edge id=":d1_1" function="internal">
        <lane id=":d1_1_0" index="0" disallow="pedestrian" speed="8.01" length="14.11" width="3.50" shape="450.00,133.75 450.55,129.92 452.19,127.19 454.92,125.55 458.75,125.00"/>
    </edge>
    <edge id=":d1_2" function="internal">
        <lane id=":d1_2_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="439.25,125.00 443.95,124.33 447.31,122.31 449.33,118.95 449.43,118.25"/>
    </edge>
    <edge id=":d1_3" function="internal">
        <lane id=":d1_3_0" index="0" disallow="pedestrian" speed="11.11" length="19.50" width="3.50" shape="439.25,125.00 458.75,125.00"/>
    </edge>
    <edge id=":d1_4" function="internal">
        <lane id=":d1_4_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="449.43,118.25 450.00,114.25"/>
    </edge>
    <edge id=":d1_c0" function="crossing" crossingEdges="d1_d0">
        <lane id=":d1_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="448.25,116.25 451.75,116.25" outlineShape="448.25,114.25 451.75,114.25 451.84,116.14 452.10,117.81 452.23,118.25 447.63,118.25 447.81,117.81 448.14,116.14"/>
    </edge>
    <edge id=":d1_c1" function="crossing" crossingEdges="c1_d1">
        <lane id=":d1_c1_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="441.25,126.75 441.25,123.25" outlineShape="439.25,126.85 439.25,123.15 441.14,123.14 442.81,122.81 443.25,122.63 443.25,127.23 442.81,127.10 441.14,126.84"/>
    </edge>
    <edge id=":d1_w0" function="walkingarea">
        <lane id=":d1_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.22" width="4.00" shape="439.25,126.75 446.25,133.75 448.25,133.75 448.14,132.28 447.81,130.98 447.25,129.86 446.47,128.91 445.47,128.13 444.25,127.53 442.81,127.10 441.14,126.84"/>
    </edge>
    <edge id=":d1_w1" function="walkingarea">
        <lane id=":d1_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.22" width="4.00" shape="458.75,123.25 458.75,121.25 451.75,114.25 451.84,116.14 452.10,117.81 452.53,119.25 453.13,120.47 453.91,121.47 454.86,122.25 455.98,122.81 457.28,123.14"/>
    </edge>
    <edge id=":d1_w2" function="walkingarea">
        <lane id=":d1_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="448.25,114.25 446.25,114.25 439.25,121.25 439.25,123.25 441.14,123.14 442.81,122.81 444.25,122.25 445.47,121.47 446.47,120.47 447.25,119.25 447.81,117.81 448.14,116.14"/>
    </edge>
    <edge id=":d2_0" function="internal">
        <lane id=":d2_0_0" index="0" allow="bicycle" speed="7.73" length="8.95" width="1.80" shape="449.15,265.50 448.64,261.96 447.12,259.42 445.05,258.18"/>
        <lane id=":d2_0_1" index="1" disallow="pedestrian" speed="8.44" length="11.73" width="3.25" shape="450.00,265.50 449.44,260.85 447.76,257.53 445.05,255.60"/>
    </edge>
    <edge id=":d2_2" function="internal">
        <lane id=":d2_2_0" index="0" disallow="pedestrian" speed="11.11" length="31.00" width="3.50" shape="450.00,265.50 450.00,234.50"/>
    </edge>
    <edge id=":d2_3" function="internal">
        <lane id=":d2_3_0" index="0" disallow="pedestrian" speed="9.45" length="15.18" width="3.25" shape="450.00,265.50 450.43,258.01 451.74,252.66 452.95,250.86"/>
    </edge>
    <edge id=":d2_13" function="internal">
        <lane id=":d2_13_0" index="0" allow="bicycle" speed="7.73" length="4.11" width="1.80" shape="445.05,258.18 444.59,257.91 441.05,257.40"/>
        <lane id=":d2_13_1" index="1" disallow="pedestrian" speed="8.44" length="4.08" width="3.25" shape="445.05,255.60 444.97,255.54 441.05,254.88"/>
    </edge>
    <edge id=":d2_14" function="internal">
        <lane id=":d2_14_0" index="0" disallow="pedestrian" speed="9.45" length="4.94" width="3.25" shape="452.95,250.86 453.91,249.45 456.95,248.38"/>
    </edge>
    <edge id=":d2_4" function="internal">
        <lane id=":d2_4_0" index="0" allow="bicycle" speed="13.89" length="15.90" width="1.80" shape="456.95,257.40 441.05,257.40"/>
        <lane id=":d2_4_1" index="1" disallow="pedestrian" speed="13.89" length="15.90" width="3.25" shape="456.95,254.88 441.05,254.88"/>
        <lane id=":d2_4_2" index="2" disallow="pedestrian" speed="13.89" length="15.90" width="3.25" shape="456.95,251.62 441.05,251.62"/>
    </edge>
    <edge id=":d2_7" function="internal">
        <lane id=":d2_7_0" index="0" disallow="pedestrian" speed="9.43" length="2.34" width="3.50" shape="456.95,251.62 454.75,250.85"/>
    </edge>
    <edge id=":d2_15" function="internal">
        <lane id=":d2_15_0" index="0" disallow="pedestrian" speed="9.43" length="17.78" width="3.50" shape="454.75,250.85 453.91,250.55 451.74,247.34 450.43,241.99 450.00,234.50"/>
    </edge>
    <edge id=":d2_8" function="internal">
        <lane id=":d2_8_0" index="0" allow="bicycle" speed="7.57" length="8.95" width="1.80" shape="441.05,242.60 444.59,242.09 447.12,240.57 448.37,238.50"/>
    </edge>
    <edge id=":d2_9" function="internal">
        <lane id=":d2_9_0" index="0" allow="bicycle" speed="13.89" length="15.90" width="1.80" shape="441.05,242.60 456.95,242.60"/>
    </edge>
    <edge id=":d2_10" function="internal">
        <lane id=":d2_10_0" index="0" disallow="pedestrian" speed="8.42" length="5.75" width="3.50" shape="441.05,245.12 444.97,244.46 446.42,243.43"/>
    </edge>
    <edge id=":d2_11" function="internal">
        <lane id=":d2_11_0" index="0" disallow="pedestrian" speed="13.89" length="15.90" width="3.25" shape="441.05,245.12 456.95,245.12"/>
        <lane id=":d2_11_1" index="1" disallow="pedestrian" speed="13.89" length="15.90" width="3.25" shape="441.05,248.38 456.95,248.38"/>
    </edge>
    <edge id=":d2_16" function="internal">
        <lane id=":d2_16_0" index="0" allow="bicycle" speed="7.57" length="4.11" width="1.80" shape="448.37,238.50 448.64,238.04 449.15,234.50"/>
    </edge>
    <edge id=":d2_17" function="internal">
        <lane id=":d2_17_0" index="0" disallow="pedestrian" speed="8.42" length="10.05" width="3.50" shape="446.42,243.43 447.76,242.47 449.44,239.15 450.00,234.50"/>
    </edge>
    <edge id=":d2_c0" function="crossing" crossingEdges="d3_d2">
        <lane id=":d2_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="451.75,263.50 448.25,263.50" outlineShape="451.75,265.50 448.25,265.50 448.16,263.99 447.89,262.66 447.45,261.50 452.33,261.50 452.01,262.66 451.81,263.99"/>
    </edge>
    <edge id=":d2_c1" function="crossing" crossingEdges="d2_e2 e2_d2">
        <lane id=":d2_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.60" width="4.00" shape="454.95,241.70 454.95,258.30" outlineShape="456.95,241.60 456.95,258.40 455.86,258.39 454.90,258.66 454.06,259.10 453.35,259.72 452.95,260.28 452.95,239.72 453.35,240.28 454.06,240.90 454.90,241.34 455.86,241.61"/>
    </edge>
    <edge id=":d2_c2" function="crossing" crossingEdges="d2_d1">
        <lane id=":d2_c2_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="448.25,236.50 451.75,236.50" outlineShape="448.25,234.50 451.75,234.50 451.81,236.01 452.01,237.34 452.33,238.50 447.45,238.50 447.89,237.34 448.16,236.01"/>
    </edge>
    <edge id=":d2_c3" function="crossing" crossingEdges="d2_c2 c2_d2">
        <lane id=":d2_c3_0" index="0" allow="pedestrian" speed="2.78" length="16.60" width="4.00" shape="443.05,258.30 443.05,241.70" outlineShape="441.05,258.40 441.05,241.60 442.56,241.61 443.89,241.34 445.05,240.90 445.05,259.10 443.89,258.66 442.56,258.39"/>
    </edge>
    <edge id=":d2_w0" function="walkingarea">
        <lane id=":d2_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.21" width="4.00" shape="441.05,258.30 441.05,260.30 446.25,265.50 448.25,265.50 448.16,263.99 447.89,262.66 447.45,261.50 446.83,260.52 446.03,259.72 445.05,259.10 443.89,258.66 442.56,258.39"/>
    </edge>
    <edge id=":d2_w1" function="walkingarea">
        <lane id=":d2_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.01" width="4.00" shape="451.75,265.50 456.95,260.30 456.95,258.30 455.86,258.39 454.90,258.66 454.06,259.10 453.35,259.72 452.78,260.52 452.33,261.50 452.01,262.66 451.81,263.99"/>
    </edge>
    <edge id=":d2_w2" function="walkingarea">
        <lane id=":d2_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.01" width="4.00" shape="456.95,241.70 456.95,239.70 451.75,234.50 451.81,236.01 452.01,237.34 452.33,238.50 452.78,239.48 453.35,240.28 454.06,240.90 454.90,241.34 455.86,241.61"/>
    </edge>
    <edge id=":d2_w3" function="walkingarea">
        <lane id=":d2_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.21" width="4.00" shape="448.25,234.50 446.25,234.50 441.05,239.70 441.05,241.70 442.56,241.61 443.89,241.34 445.05,240.90 446.03,240.28 446.83,239.48 447.45,238.50 447.89,237.34 448.16,236.01"/>
    </edge>
    <edge id=":d3_0" function="internal">
        <lane id=":d3_0_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="450.00,385.75 449.33,381.05 447.31,377.69 443.95,375.67 443.25,375.57"/>
    </edge>
    <edge id=":d3_1" function="internal">
        <lane id=":d3_1_0" index="0" disallow="pedestrian" speed="11.11" length="19.50" width="3.50" shape="450.00,385.75 450.00,366.25"/>
    </edge>
    <edge id=":d3_4" function="internal">
        <lane id=":d3_4_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="443.25,375.57 439.25,375.00"/>
    </edge>
    <edge id=":d3_2" function="internal">
        <lane id=":d3_2_0" index="0" disallow="pedestrian" speed="11.11" length="19.50" width="3.50" shape="458.75,375.00 439.25,375.00"/>
    </edge>
    <edge id=":d3_3" function="internal">
        <lane id=":d3_3_0" index="0" disallow="pedestrian" speed="8.01" length="14.11" width="3.50" shape="458.75,375.00 454.92,374.45 452.19,372.81 450.55,370.08 450.00,366.25"/>
    </edge>
    <edge id=":d3_c0" function="crossing" crossingEdges="d4_d3">
        <lane id=":d3_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="451.75,383.75 448.25,383.75" outlineShape="451.75,385.75 448.25,385.75 448.14,383.86 447.81,382.19 447.63,381.75 452.23,381.75 452.10,382.19 451.84,383.86"/>
    </edge>
    <edge id=":d3_c1" function="crossing" crossingEdges="d3_c3">
        <lane id=":d3_c1_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="441.25,376.75 441.25,373.25" outlineShape="439.25,376.75 439.25,373.25 441.14,373.16 442.81,372.90 443.25,372.77 443.25,377.37 442.81,377.19 441.14,376.86"/>
    </edge>
    <edge id=":d3_w0" function="walkingarea">
        <lane id=":d3_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="439.25,376.75 439.25,378.75 446.25,385.75 448.25,385.75 448.14,383.86 447.81,382.19 447.25,380.75 446.47,379.53 445.47,378.53 444.25,377.75 442.81,377.19 441.14,376.86"/>
    </edge>
    <edge id=":d3_w1" function="walkingarea">
        <lane id=":d3_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.22" width="4.00" shape="451.75,385.75 458.75,378.75 458.75,376.75 457.28,376.86 455.98,377.19 454.86,377.75 453.91,378.53 453.13,379.53 452.53,380.75 452.10,382.19 451.84,383.86"/>
    </edge>
    <edge id=":d3_w2" function="walkingarea">
        <lane id=":d3_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.22" width="4.00" shape="448.25,366.25 446.25,366.25 439.25,373.25 441.14,373.16 442.81,372.90 444.25,372.47 445.47,371.87 446.47,371.09 447.25,370.14 447.81,369.02 448.14,367.72"/>
    </edge>
    <edge id=":d4_0" function="internal">
        <lane id=":d4_0_0" index="0" disallow="pedestrian" speed="13.89" length="19.50" width="3.25" shape="458.75,501.62 439.25,501.62"/>
    </edge>
    <edge id=":d4_1" function="internal">
        <lane id=":d4_1_0" index="0" disallow="pedestrian" speed="9.05" length="3.38" width="3.50" shape="458.75,501.62 455.45,500.88"/>
    </edge>
    <edge id=":d4_4" function="internal">
        <lane id=":d4_4_0" index="0" disallow="pedestrian" speed="9.05" length="15.05" width="3.50" shape="455.45,500.88 454.92,500.76 452.19,498.16 450.55,493.82 450.00,487.75"/>
    </edge>
    <edge id=":d4_2" function="internal">
        <lane id=":d4_2_0" index="0" disallow="pedestrian" speed="8.77" length="13.19" width="3.50" shape="439.25,498.38 443.95,497.71 447.31,495.72 449.33,492.40 449.42,491.75"/>
    </edge>
    <edge id=":d4_3" function="internal">
        <lane id=":d4_3_0" index="0" disallow="pedestrian" speed="13.89" length="19.50" width="3.25" shape="439.25,498.38 458.75,498.38"/>
    </edge>
    <edge id=":d4_5" function="internal">
        <lane id=":d4_5_0" index="0" disallow="pedestrian" speed="8.77" length="4.04" width="3.50" shape="449.42,491.75 450.00,487.75"/>
    </edge>
    <edge id=":d4_c0" function="crossing" crossingEdges="d4_e4 e4_d4">
        <lane id=":d4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="456.75,496.75 456.75,503.25" outlineShape="458.75,496.75 458.75,503.25 454.75,503.25 454.75,495.66 454.86,495.75 455.98,496.31 457.28,496.64"/>
    </edge>
    <edge id=":d4_c1" function="crossing" crossingEdges="d4_d3">
        <lane id=":d4_c1_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="448.25,489.75 451.75,489.75" outlineShape="448.25,487.75 451.75,487.75 451.84,489.64 452.10,491.31 452.23,491.75 447.63,491.75 447.81,491.31 448.14,489.64"/>
    </edge>
    <edge id=":d4_c2" function="crossing" crossingEdges="d4_c4 c4_d4">
        <lane id=":d4_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="441.25,503.25 441.25,496.75" outlineShape="439.25,503.25 439.25,496.75 441.14,496.64 442.81,496.31 443.25,496.13 443.25,503.25"/>
    </edge>
    <edge id=":d4_w0" function="walkingarea">
        <lane id=":d4_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.42" width="4.00" shape="443.25,503.25 439.25,503.25 439.25,505.25 458.75,505.25 458.75,503.25 454.75,503.25"/>
    </edge>
    <edge id=":d4_w1" function="walkingarea">
        <lane id=":d4_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.69" width="4.00" shape="458.75,496.75 458.75,494.75 451.75,487.75 451.84,489.64 452.10,491.31 452.53,492.75 453.13,493.97 453.91,494.97 454.86,495.75 455.98,496.31 457.28,496.64"/>
    </edge>
    <edge id=":d4_w2" function="walkingarea">
        <lane id=":d4_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="448.25,487.75 446.25,487.75 439.25,494.75 439.25,496.75 441.14,496.64 442.81,496.31 444.25,495.75 445.47,494.97 446.47,493.97 447.25,492.75 447.81,491.31 448.14,489.64"/>
    </edge>
    <edge id=":e0_0" function="internal">
        <lane id=":e0_0_0" index="0" disallow="pedestrian" speed="5.39" length="5.85" width="3.25" shape="598.38,5.25 598.15,3.66 597.47,2.53 596.34,1.85 594.75,1.62"/>
    </edge>
    <edge id=":e0_1" function="internal">
        <lane id=":e0_1_0" index="0" disallow="pedestrian" speed="7.15" length="11.09" width="3.25" shape="594.75,-1.62 597.76,-1.20 599.91,0.09 601.20,2.24 601.62,5.25"/>
    </edge>
    <edge id=":e0_c0" function="crossing" crossingEdges="e0_e1 e1_e0">
        <lane id=":e0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="603.25,3.25 596.75,3.25" outlineShape="603.25,5.25 596.75,5.25 594.75,3.25 594.75,5.25 596.70,5.25 596.75,1.25 603.25,1.25 604.76,1.25 604.73,1.10 604.08,-0.58 603.18,-2.01 602.01,-3.18 600.58,-4.08 598.90,-4.73 596.95,-5.12 594.75,-5.25 594.75,-3.25 596.53,-3.15 598.11,-2.83 599.47,-2.31 600.63,-1.57 601.57,-0.63 602.31,0.53 602.83,1.89 603.15,3.47"/>
    </edge>
    <edge id=":e0_w0" function="walkingarea">
        <lane id=":e0_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="594.75,3.25 594.75,5.25 596.75,5.25 596.73,4.83 596.65,4.46 596.53,4.14 596.35,3.87 596.13,3.65 595.86,3.47 595.54,3.35 595.17,3.27"/>
    </edge>
    <edge id=":e0_w1" function="walkingarea">
        <lane id=":e0_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.00" width="4.00" shape="603.25,5.25 605.25,5.25 605.12,3.05 604.73,1.10 604.08,-0.58 603.18,-2.01 602.01,-3.18 600.58,-4.08 598.90,-4.73 596.95,-5.12 594.75,-5.25 594.75,-3.25 596.53,-3.15 598.11,-2.83 599.47,-2.31 600.63,-1.57 601.57,-0.63 602.31,0.53 602.83,1.89 603.15,3.47"/>
    </edge>
    <edge id=":e1_0" function="internal">
        <lane id=":e1_0_0" index="0" disallow="pedestrian" speed="13.89" length="19.50" width="3.25" shape="598.38,133.75 598.38,114.25"/>
    </edge>
    <edge id=":e1_1" function="internal">
        <lane id=":e1_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.50" width="3.25" shape="601.62,114.25 601.62,133.75"/>
    </edge>
    <edge id=":e1_2" function="internal">
        <lane id=":e1_2_0" index="0" disallow="pedestrian" speed="8.79" length="17.24" width="3.25" shape="587.75,125.00 592.40,124.33 595.72,122.31 597.71,118.95 598.38,114.25"/>
    </edge>
    <edge id=":e1_3" function="internal">
        <lane id=":e1_3_0" index="0" disallow="pedestrian" speed="9.07" length="18.43" width="3.25" shape="587.75,125.00 593.82,125.55 598.16,127.19 600.76,129.92 601.62,133.75"/>
    </edge>
    <edge id=":e1_c0" function="crossing" crossingEdges="e1_e2 e2_e1">
        <lane id=":e1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="603.25,131.75 596.75,131.75" outlineShape="603.25,133.75 596.75,133.75 596.64,132.28 596.31,130.98 595.75,129.86 595.66,129.75 603.25,129.75"/>
    </edge>
    <edge id=":e1_c1" function="crossing" crossingEdges="e1_e0 e0_e1">
        <lane id=":e1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="596.75,116.25 603.25,116.25" outlineShape="596.75,114.25 603.25,114.25 603.25,118.25 596.13,118.25 596.31,117.81 596.64,116.14"/>
    </edge>
    <edge id=":e1_c2" function="crossing" crossingEdges="d1_e1">
        <lane id=":e1_c2_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="589.75,126.75 589.75,123.25" outlineShape="587.75,126.85 587.75,123.15 589.64,123.14 591.31,122.81 591.75,122.63 591.75,127.23 591.31,127.10 589.64,126.84"/>
    </edge>
    <edge id=":e1_w0" function="walkingarea">
        <lane id=":e1_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.69" width="4.00" shape="587.75,126.75 594.75,133.75 596.75,133.75 596.64,132.28 596.31,130.98 595.75,129.86 594.97,128.91 593.97,128.13 592.75,127.53 591.31,127.10 589.64,126.84"/>
    </edge>
    <edge id=":e1_w1" function="walkingarea">
        <lane id=":e1_w1_0" index="0" allow="pedestrian" speed="2.78" length="12.42" width="4.00" shape="603.25,129.75 603.25,133.75 605.25,133.75 605.25,114.25 603.25,114.25 603.25,118.25"/>
    </edge>
    <edge id=":e1_w2" function="walkingarea">
        <lane id=":e1_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="596.75,114.25 594.75,114.25 587.75,121.25 587.75,123.25 589.64,123.14 591.31,122.81 592.75,122.25 593.97,121.47 594.97,120.47 595.75,119.25 596.31,117.81 596.64,116.14"/>
    </edge>
    <edge id=":e2_0" function="internal">
        <lane id=":e2_0_0" index="0" allow="bicycle" speed="7.70" length="8.95" width="1.80" shape="597.65,265.50 597.14,261.96 595.62,259.42 593.55,258.18"/>
        <lane id=":e2_0_1" index="1" disallow="pedestrian" speed="8.40" length="11.62" width="3.25" shape="598.38,265.50 597.82,260.85 596.17,257.53 593.55,255.64"/>
    </edge>
    <edge id=":e2_2" function="internal">
        <lane id=":e2_2_0" index="0" disallow="pedestrian" speed="13.89" length="31.00" width="3.25" shape="598.38,265.50 598.38,234.50"/>
    </edge>
    <edge id=":e2_8" function="internal">
        <lane id=":e2_8_0" index="0" allow="bicycle" speed="7.70" length="4.11" width="1.80" shape="593.55,258.18 593.09,257.91 589.55,257.40"/>
        <lane id=":e2_8_1" index="1" disallow="pedestrian" speed="8.40" length="4.09" width="3.25" shape="593.55,255.64 593.41,255.54 589.55,254.88"/>
    </edge>
    <edge id=":e2_3" function="internal">
        <lane id=":e2_3_0" index="0" disallow="pedestrian" speed="13.89" length="31.00" width="3.25" shape="601.62,234.50 601.62,265.50"/>
    </edge>
    <edge id=":e2_4" function="internal">
        <lane id=":e2_4_0" index="0" disallow="pedestrian" speed="10.20" length="7.28" width="3.25" shape="601.62,234.50 600.90,241.74"/>
    </edge>
    <edge id=":e2_9" function="internal">
        <lane id=":e2_9_0" index="0" disallow="pedestrian" speed="10.20" length="16.41" width="3.25" shape="600.90,241.74 600.87,241.99 598.61,247.34 594.83,250.55 589.55,251.62"/>
    </edge>
    <edge id=":e2_5" function="internal">
        <lane id=":e2_5_0" index="0" allow="bicycle" speed="7.57" length="8.95" width="1.80" shape="589.55,242.60 593.09,242.09 595.62,240.57 596.87,238.50"/>
        <lane id=":e2_5_1" index="1" disallow="pedestrian" speed="8.40" length="11.68" width="3.25" shape="589.55,245.12 593.41,244.46 596.17,242.47 597.82,239.15 597.90,238.50"/>
    </edge>
    <edge id=":e2_7" function="internal">
        <lane id=":e2_7_0" index="0" disallow="pedestrian" speed="10.20" length="19.67" width="3.25" shape="589.55,248.38 594.83,249.45 598.61,252.66 600.87,258.01 601.22,261.50"/>
    </edge>
    <edge id=":e2_10" function="internal">
        <lane id=":e2_10_0" index="0" allow="bicycle" speed="7.57" length="4.11" width="1.80" shape="596.87,238.50 597.14,238.04 597.65,234.50"/>
        <lane id=":e2_10_1" index="1" disallow="pedestrian" speed="8.40" length="4.03" width="3.25" shape="597.90,238.50 598.38,234.50"/>
    </edge>
    <edge id=":e2_11" function="internal">
        <lane id=":e2_11_0" index="0" disallow="pedestrian" speed="10.20" length="4.02" width="3.25" shape="601.22,261.50 601.62,265.50"/>
    </edge>
    <edge id=":e2_c0" function="crossing" crossingEdges="e2_e3 e3_e2">
        <lane id=":e2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="603.25,263.50 596.75,263.50" outlineShape="603.25,265.50 596.75,265.50 596.66,263.99 596.39,262.66 595.95,261.50 603.25,261.50"/>
    </edge>
    <edge id=":e2_c1" function="crossing" crossingEdges="e2_e1 e1_e2">
        <lane id=":e2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="596.75,236.50 603.25,236.50" outlineShape="596.75,234.50 603.25,234.50 603.25,238.50 595.95,238.50 596.39,237.34 596.66,236.01"/>
    </edge>
    <edge id=":e2_c2" function="crossing" crossingEdges="e2_d2 d2_e2">
        <lane id=":e2_c2_0" index="0" allow="pedestrian" speed="2.78" length="16.60" width="4.00" shape="591.55,258.30 591.55,241.70" outlineShape="589.55,258.40 589.55,241.60 591.06,241.61 592.39,241.34 593.55,240.90 593.55,259.10 592.39,258.66 591.06,258.39"/>
    </edge>
    <edge id=":e2_w0" function="walkingarea">
        <lane id=":e2_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.21" width="4.00" shape="589.55,258.30 589.55,260.30 594.75,265.50 596.75,265.50 596.66,263.99 596.39,262.66 595.95,261.50 595.33,260.52 594.53,259.72 593.55,259.10 592.39,258.66 591.06,258.39"/>
    </edge>
    <edge id=":e2_w1" function="walkingarea">
        <lane id=":e2_w1_0" index="0" allow="pedestrian" speed="2.78" length="20.08" width="4.00" shape="603.25,261.50 603.25,265.50 605.25,265.50 605.25,234.50 603.25,234.50 603.25,238.50"/>
    </edge>
    <edge id=":e2_w2" function="walkingarea">
        <lane id=":e2_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.21" width="4.00" shape="596.75,234.50 594.75,234.50 589.55,239.70 589.55,241.70 591.06,241.61 592.39,241.34 593.55,240.90 594.53,240.28 595.33,239.48 595.95,238.50 596.39,237.34 596.66,236.01"/>
    </edge>
    <edge id=":e3_0" function="internal">
        <lane id=":e3_0_0" index="0" disallow="pedestrian" speed="8.77" length="13.19" width="3.50" shape="598.38,385.75 597.71,381.05 595.72,377.69 592.40,375.67 591.75,375.58"/>
    </edge>
    <edge id=":e3_1" function="internal">
        <lane id=":e3_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.50" width="3.25" shape="598.38,385.75 598.38,366.25"/>
    </edge>
    <edge id=":e3_4" function="internal">
        <lane id=":e3_4_0" index="0" disallow="pedestrian" speed="8.77" length="4.04" width="3.50" shape="591.75,375.58 587.75,375.00"/>
    </edge>
    <edge id=":e3_2" function="internal">
        <lane id=":e3_2_0" index="0" disallow="pedestrian" speed="13.89" length="19.50" width="3.25" shape="601.62,366.25 601.62,385.75"/>
    </edge>
    <edge id=":e3_3" function="internal">
        <lane id=":e3_3_0" index="0" disallow="pedestrian" speed="9.05" length="3.38" width="3.50" shape="601.62,366.25 600.88,369.55"/>
    </edge>
    <edge id=":e3_5" function="internal">
        <lane id=":e3_5_0" index="0" disallow="pedestrian" speed="9.05" length="15.05" width="3.50" shape="600.88,369.55 600.76,370.08 598.16,372.81 593.82,374.45 587.75,375.00"/>
    </edge>
    <edge id=":e3_c0" function="crossing" crossingEdges="e3_e4 e4_e3">
        <lane id=":e3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="603.25,383.75 596.75,383.75" outlineShape="603.25,385.75 596.75,385.75 596.64,383.86 596.31,382.19 596.13,381.75 603.25,381.75"/>
    </edge>
    <edge id=":e3_c1" function="crossing" crossingEdges="e3_e2 e2_e3">
        <lane id=":e3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="596.75,368.25 603.25,368.25" outlineShape="596.75,366.25 603.25,366.25 603.25,370.25 595.66,370.25 595.75,370.14 596.31,369.02 596.64,367.72"/>
    </edge>
    <edge id=":e3_c2" function="crossing" crossingEdges="e3_d3">
        <lane id=":e3_c2_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="589.75,376.75 589.75,373.25" outlineShape="587.75,376.75 587.75,373.25 589.64,373.16 591.31,372.90 591.75,372.77 591.75,377.37 591.31,377.19 589.64,376.86"/>
    </edge>
    <edge id=":e3_w0" function="walkingarea">
        <lane id=":e3_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="587.75,376.75 587.75,378.75 594.75,385.75 596.75,385.75 596.64,383.86 596.31,382.19 595.75,380.75 594.97,379.53 593.97,378.53 592.75,377.75 591.31,377.19 589.64,376.86"/>
    </edge>
    <edge id=":e3_w1" function="walkingarea">
        <lane id=":e3_w1_0" index="0" allow="pedestrian" speed="2.78" length="12.42" width="4.00" shape="603.25,381.75 603.25,385.75 605.25,385.75 605.25,366.25 603.25,366.25 603.25,370.25"/>
    </edge>
    <edge id=":e3_w2" function="walkingarea">
        <lane id=":e3_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.69" width="4.00" shape="596.75,366.25 594.75,366.25 587.75,373.25 589.64,373.16 591.31,372.90 592.75,372.47 593.97,371.87 594.97,371.09 595.75,370.14 596.31,369.02 596.64,367.72"/>
    </edge>
    <edge id=":e4_0" function="internal">
        <lane id=":e4_0_0" index="0" disallow="pedestrian" speed="7.15" length="11.09" width="3.25" shape="601.62,494.75 601.20,497.76 599.91,499.91 597.76,501.20 594.75,501.62"/>
    </edge>
    <edge id=":e4_1" function="internal">
        <lane id=":e4_1_0" index="0" disallow="pedestrian" speed="5.39" length="5.85" width="3.25" shape="594.75,498.38 596.34,498.15 597.47,497.47 598.15,496.34 598.38,494.75"/>
    </edge>
    <edge id=":e4_c0" function="crossing" crossingEdges="e4_e3 e3_e4">
        <lane id=":e4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="596.75,496.75 603.25,496.75" outlineShape="596.75,494.75 603.25,494.75 604.76,498.75 605.12,496.95 605.25,494.75 603.25,494.75 603.25,498.75 596.75,498.75 594.75,496.75 595.17,496.73 595.54,496.65 595.86,496.53 596.13,496.35 596.35,496.13 596.53,495.86 596.65,495.54 596.73,495.17"/>
    </edge>
    <edge id=":e4_w0" function="walkingarea">
        <lane id=":e4_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.00" width="4.00" shape="594.75,503.25 594.75,505.25 596.95,505.12 598.90,504.73 600.58,504.08 602.01,503.18 603.18,502.01 604.08,500.58 604.73,498.90 605.12,496.95 605.25,494.75 603.25,494.75 603.15,496.53 602.83,498.11 602.31,499.47 601.57,500.63 600.63,501.57 599.47,502.31 598.11,502.83 596.53,503.15"/>
    </edge>
    <edge id=":e4_w1" function="walkingarea">
        <lane id=":e4_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="596.75,494.75 594.75,494.75 594.75,496.75 595.17,496.73 595.54,496.65 595.86,496.53 596.13,496.35 596.35,496.13 596.53,495.86 596.65,495.54 596.73,495.17"/>
    </edge>

    <edge id="a0_a1" from="a0" to="a1" priority="3" type="street">
        <lane id="a0_a1_0" index="0" allow="pedestrian" speed="13.89" length="109.00" width="2.00" shape="4.25,5.25 4.25,114.25"/>
        <lane id="a0_a1_1" index="1" disallow="pedestrian" speed="13.89" length="109.00" width="3.25" shape="1.62,5.25 1.62,114.25"/>
    </edge>
    <edge id="a0_b0" from="a0" to="b0" priority="3" type="street">
        <lane id="a0_b0_0" index="0" allow="pedestrian" speed="13.89" length="136.00" width="2.00" shape="5.25,-4.25 141.25,-4.25"/>
        <lane id="a0_b0_1" index="1" disallow="pedestrian" speed="13.89" length="136.00" width="3.25" shape="5.25,-1.62 141.25,-1.62"/>
    </edge>
    <edge id="a1_a0" from="a1" to="a0" priority="3" type="street">
        <lane id="a1_a0_0" index="0" allow="pedestrian" speed="13.89" length="109.00" width="2.00" shape="-4.25,114.25 -4.25,5.25"/>
        <lane id="a1_a0_1" index="1" disallow="pedestrian" speed="13.89" length="109.00" width="3.25" shape="-1.62,114.25 -1.62,5.25"/>
    </edge>
    <edge id="a1_a2" from="a1" to="a2" priority="3" type="street">
        <lane id="a1_a2_0" index="0" allow="pedestrian" speed="13.89" length="100.75" width="2.00" shape="4.25,133.75 4.25,234.50"/>
        <lane id="a1_a2_1" index="1" disallow="pedestrian" speed="13.89" length="100.75" width="3.25" shape="1.62,133.75 1.62,234.50"/>
    </edge>
    <edge id="a1_b1" from="a1" to="b1" priority="2" type="oneway" spreadType="center" shape="0.00,124.00 150.00,124.00">
        <lane id="a1_b1_0" index="0" allow="pedestrian" speed="11.11" length="129.00" width="2.00" shape="12.25,122.25 141.25,122.25"/>
        <lane id="a1_b1_1" index="1" disallow="pedestrian" speed="11.11" length="129.00" width="3.50" shape="12.25,125.00 141.25,125.00"/>
    </edge>
    <edge id="a2_a1" from="a2" to="a1" priority="3" type="street">
        <lane id="a2_a1_0" index="0" allow="pedestrian" speed="13.89" length="100.75" width="2.00" shape="-4.25,234.50 -4.25,133.75"/>
        <lane id="a2_a1_1" index="1" disallow="pedestrian" speed="13.89" length="100.75" width="3.25" shape="-1.62,234.50 -1.62,133.75"/>
    </edge>
    <edge id="a2_a3" from="a2" to="a3" priority="3" type="street">
        <lane id="a2_a3_0" index="0" allow="pedestrian" speed="13.89" length="100.75" width="2.00" shape="4.25,265.50 4.25,366.25"/>
        <lane id="a2_a3_1" index="1" disallow="pedestrian" speed="13.89" length="100.75" width="3.25" shape="1.62,265.50 1.62,366.25"/>
    </edge>
    <edge id="a2_b2" from="a2" to="b2" priority="4" type="avenue">
        <lane id="a2_b2_0" index="0" allow="pedestrian" speed="13.89" length="132.60" width="2.00" shape="10.45,240.70 143.05,240.70"/>
        <lane id="a2_b2_1" index="1" allow="bicycle" speed="13.89" length="132.60" width="1.80" shape="10.45,242.60 143.05,242.60"/>
        <lane id="a2_b2_2" index="2" disallow="pedestrian" speed="13.89" length="132.60" width="3.25" shape="10.45,245.12 143.05,245.12"/>
        <lane id="a2_b2_3" index="3" disallow="pedestrian" speed="13.89" length="132.60" width="3.25" shape="10.45,248.38 143.05,248.38"/>
    </edge>
    <edge id="a3_a2" from="a3" to="a2" priority="3" type="street">
        <lane id="a3_a2_0" index="0" allow="pedestrian" speed="13.89" length="100.75" width="2.00" shape="-4.25,366.25 -4.25,265.50"/>
        <lane id="a3_a2_1" index="1" disallow="pedestrian" speed="13.89" length="100.75" width="3.25" shape="-1.62,366.25 -1.62,265.50"/>
    </edge>
    <edge id="a3_a4" from="a3" to="a4" priority="3" type="street">
        <lane id="a3_a4_0" index="0" allow="pedestrian" speed="13.89" length="109.00" width="2.00" shape="4.25,385.75 4.25,494.75"/>
        <lane id="a3_a4_1" index="1" disallow="pedestrian" speed="13.89" length="109.00" width="3.25" shape="1.62,385.75 1.62,494.75"/>
    </edge>
    <edge id="a4_a3" from="a4" to="a3" priority="3" type="street">
        <lane id="a4_a3_0" index="0" allow="pedestrian" speed="13.89" length="109.00" width="2.00" shape="-4.25,494.75 -4.25,385.75"/>
        <lane id="a4_a3_1" index="1" disallow="pedestrian" speed="13.89" length="109.00" width="3.25" shape="-1.62,494.75 -1.62,385.75"/>
    </edge>
    <edge id="a4_b4" from="a4" to="b4" priority="3" type="street">
        <lane id="a4_b4_0" index="0" allow="pedestrian" speed="13.89" length="136.00" width="2.00" shape="5.25,495.75 141.25,495.75"/>
        <lane id="a4_b4_1" index="1" disallow="pedestrian" speed="13.89" length="136.00" width="3.25" shape="5.25,498.38 141.25,498.38"/>
    </edge>
    <edge id="b0_a0" from="b0" to="a0" priority="3" type="street">
        <lane id="b0_a0_0" index="0" allow="pedestrian" speed="13.89" length="136.00" width="2.00" shape="141.25,4.25 5.25,4.25"/>
        <lane id="b0_a0_1" index="1" disallow="pedestrian" speed="13.89" length="136.00" width="3.25" shape="141.25,1.62 5.25,1.62"/>
    </edge>
    <edge id="b0_b1" from="b0" to="b1" priority="1" type="oneway_minor" spreadType="center" shape="151.00,0.00 151.00,125.00">
        <lane id="b0_b1_0" index="0" allow="pedestrian" speed="11.11" length="102.00" width="2.00" shape="152.75,12.25 152.75,114.25"/>
        <lane id="b0_b1_1" index="1" disallow="pedestrian" speed="11.11" length="102.00" width="3.50" shape="150.00,12.25 150.00,114.25"/>
    </edge>
    <edge id="b0_c0" from="b0" to="c0" priority="3" type="street">
        <lane id="b0_c0_0" index="0" allow="pedestrian" speed="13.89" length="123.75" width="2.00" shape="160.75,-4.25 284.50,-4.25"/>
        <lane id="b0_c0_1" index="1" disallow="pedestrian" speed="13.89" length="123.75" width="3.25" shape="160.75,-1.62 284.50,-1.62"/>
    </edge>
    <edge id="b1_b2" from="b1" to="b2" priority="1" type="oneway_minor" spreadType="center" shape="151.00,125.00 151.00,250.00">
        <lane id="b1_b2_0" index="0" allow="pedestrian" speed="11.11" length="100.75" width="2.00" shape="152.75,133.75 152.75,234.50"/>
        <lane id="b1_b2_1" index="1" disallow="pedestrian" speed="11.11" length="100.75" width="3.50" shape="150.00,133.75 150.00,234.50"/>
    </edge>
    <edge id="b1_c1" from="b1" to="c1" priority="2" type="oneway" spreadType="center" shape="150.00,124.00 300.00,124.00">
        <lane id="b1_c1_0" index="0" allow="pedestrian" speed="11.11" length="123.75" width="2.00" shape="160.75,122.25 284.50,122.25"/>
        <lane id="b1_c1_1" index="1" disallow="pedestrian" speed="11.11" length="123.75" width="3.50" shape="160.75,125.00 284.50,125.00"/>
    </edge>
    <edge id="b2_a2" from="b2" to="a2" priority="4" type="avenue">
        <lane id="b2_a2_0" index="0" allow="pedestrian" speed="13.89" length="132.60" width="2.00" shape="143.05,259.30 10.45,259.30"/>
        <lane id="b2_a2_1" index="1" allow="bicycle" speed="13.89" length="132.60" width="1.80" shape="143.05,257.40 10.45,257.40"/>
        <lane id="b2_a2_2" index="2" disallow="pedestrian" speed="13.89" length="132.60" width="3.25" shape="143.05,254.88 10.45,254.88"/>
        <lane id="b2_a2_3" index="3" disallow="pedestrian" speed="13.89" length="132.60" width="3.25" shape="143.05,251.62 10.45,251.62"/>
    </edge>
    <edge id="b2_b3" from="b2" to="b3" priority="1" type="oneway_minor" spreadType="center" shape="151.00,250.00 151.00,375.00">
        <lane id="b2_b3_0" index="0" allow="pedestrian" speed="11.11" length="100.75" width="2.00" shape="152.75,265.50 152.75,366.25"/>
        <lane id="b2_b3_1" index="1" disallow="pedestrian" speed="11.11" length="100.75" width="3.50" shape="150.00,265.50 150.00,366.25"/>
    </edge>
    <edge id="b2_c2" from="b2" to="c2" priority="4" type="avenue">
        <lane id="b2_c2_0" index="0" allow="pedestrian" speed="13.89" length="127.35" width="2.00" shape="158.95,240.70 286.30,240.70"/>
        <lane id="b2_c2_1" index="1" allow="bicycle" speed="13.89" length="127.35" width="1.80" shape="158.95,242.60 286.30,242.60"/>
        <lane id="b2_c2_2" index="2" disallow="pedestrian" speed="13.89" length="127.35" width="3.25" shape="158.95,245.12 286.30,245.12"/>
        <lane id="b2_c2_3" index="3" disallow="pedestrian" speed="13.89" length="127.35" width="3.25" shape="158.95,248.38 286.30,248.38"/>
    </edge>
    <edge id="b3_a3" from="b3" to="a3" priority="2" type="oneway" spreadType="center" shape="150.00,376.00 0.00,376.00">
        <lane id="b3_a3_0" index="0" allow="pedestrian" speed="11.11" length="129.00" width="2.00" shape="141.25,377.75 12.25,377.75"/>
        <lane id="b3_a3_1" index="1" disallow="pedestrian" speed="11.11" length="129.00" width="3.50" shape="141.25,375.00 12.25,375.00"/>
    </edge>
    <edge id="b3_b4" from="b3" to="b4" priority="1" type="oneway_minor" spreadType="center" shape="151.00,375.00 151.00,500.00">
        <lane id="b3_b4_0" index="0" allow="pedestrian" speed="11.11" length="102.00" width="2.00" shape="152.75,385.75 152.75,487.75"/>
        <lane id="b3_b4_1" index="1" disallow="pedestrian" speed="11.11" length="102.00" width="3.50" shape="150.00,385.75 150.00,487.75"/>
    </edge>
    <edge id="b4_a4" from="b4" to="a4" priority="3" type="street">
        <lane id="b4_a4_0" index="0" allow="pedestrian" speed="13.89" length="136.00" width="2.00" shape="141.25,504.25 5.25,504.25"/>
        <lane id="b4_a4_1" index="1" disallow="pedestrian" speed="13.89" length="136.00" width="3.25" shape="141.25,501.62 5.25,501.62"/>
    </edge>
    <edge id="b4_c4" from="b4" to="c4" priority="3" type="street">
        <lane id="b4_c4_0" index="0" allow="pedestrian" speed="13.89" length="123.75" width="2.00" shape="160.75,495.75 284.50,495.75"/>
        <lane id="b4_c4_1" index="1" disallow="pedestrian" speed="13.89" length="123.75" width="3.25" shape="160.75,498.38 284.50,498.38"/>
    </edge>
    <edge id="c0_b0" from="c0" to="b0" priority="3" type="street">
        <lane id="c0_b0_0" index="0" allow="pedestrian" speed="13.89" length="123.75" width="2.00" shape="284.50,4.25 160.75,4.25"/>
        <lane id="c0_b0_1" index="1" disallow="pedestrian" speed="13.89" length="123.75" width="3.25" shape="284.50,1.62 160.75,1.62"/>
    </edge>
    <edge id="c0_c1" from="c0" to="c1" priority="4" type="avenue">
        <lane id="c0_c1_0" index="0" allow="pedestrian" speed="13.89" length="102.00" width="2.00" shape="307.50,12.25 307.50,114.25"/>
        <lane id="c0_c1_1" index="1" disallow="pedestrian" speed="13.89" length="102.00" width="3.25" shape="304.88,12.25 304.88,114.25"/>
        <lane id="c0_c1_2" index="2" disallow="pedestrian" speed="13.89" length="102.00" width="3.25" shape="301.62,12.25 301.62,114.25"/>
    </edge>
    <edge id="c0_d0" from="c0" to="d0" priority="3" type="street">
        <lane id="c0_d0_0" index="0" allow="pedestrian" speed="13.89" length="123.75" width="2.00" shape="315.50,-4.25 439.25,-4.25"/>
        <lane id="c0_d0_1" index="1" disallow="pedestrian" speed="13.89" length="123.75" width="3.25" shape="315.50,-1.62 439.25,-1.62"/>
    </edge>
    <edge id="c1_c0" from="c1" to="c0" priority="4" type="avenue">
        <lane id="c1_c0_0" index="0" allow="pedestrian" speed="13.89" length="102.00" width="2.00" shape="292.50,114.25 292.50,12.25"/>
        <lane id="c1_c0_1" index="1" disallow="pedestrian" speed="13.89" length="102.00" width="3.25" shape="295.12,114.25 295.12,12.25"/>
        <lane id="c1_c0_2" index="2" disallow="pedestrian" speed="13.89" length="102.00" width="3.25" shape="298.38,114.25 298.38,12.25"/>
    </edge>
    <edge id="c1_c2" from="c1" to="c2" priority="4" type="avenue">
        <lane id="c1_c2_0" index="0" allow="pedestrian" speed="13.89" length="100.75" width="2.00" shape="307.50,133.75 307.50,234.50"/>
        <lane id="c1_c2_1" index="1" disallow="pedestrian" speed="13.89" length="100.75" width="3.25" shape="304.88,133.75 304.88,234.50"/>
        <lane id="c1_c2_2" index="2" disallow="pedestrian" speed="13.89" length="100.75" width="3.25" shape="301.62,133.75 301.62,234.50"/>
    </edge>
    <edge id="c1_d1" from="c1" to="d1" priority="2" type="oneway" spreadType="center" shape="300.00,124.00 450.00,124.00">
        <lane id="c1_d1_0" index="0" allow="pedestrian" speed="11.11" length="123.75" width="2.00" shape="315.50,122.25 439.25,122.25"/>
        <lane id="c1_d1_1" index="1" disallow="pedestrian" speed="11.11" length="123.75" width="3.50" shape="315.50,125.00 439.25,125.00"/>
    </edge>
    <edge id="c2_b2" from="c2" to="b2" priority="4" type="avenue">
        <lane id="c2_b2_0" index="0" allow="pedestrian" speed="13.89" length="127.35" width="2.00" shape="286.30,259.30 158.95,259.30"/>
        <lane id="c2_b2_1" index="1" allow="bicycle" speed="13.89" length="127.35" width="1.80" shape="286.30,257.40 158.95,257.40"/>
        <lane id="c2_b2_2" index="2" disallow="pedestrian" speed="13.89" length="127.35" width="3.25" shape="286.30,254.88 158.95,254.88"/>
        <lane id="c2_b2_3" index="3" disallow="pedestrian" speed="13.89" length="127.35" width="3.25" shape="286.30,251.62 158.95,251.62"/>
    </edge>
    <edge id="c2_c1" from="c2" to="c1" priority="4" type="avenue">
        <lane id="c2_c1_0" index="0" allow="pedestrian" speed="13.89" length="100.75" width="2.00" shape="292.50,234.50 292.50,133.75"/>
        <lane id="c2_c1_1" index="1" disallow="pedestrian" speed="13.89" length="100.75" width="3.25" shape="295.12,234.50 295.12,133.75"/>
        <lane id="c2_c1_2" index="2" disallow="pedestrian" speed="13.89" length="100.75" width="3.25" shape="298.38,234.50 298.38,133.75"/>
    </edge>
    <edge id="c2_c3" from="c2" to="c3" priority="4" type="avenue">
        <lane id="c2_c3_0" index="0" allow="pedestrian" speed="13.89" length="100.75" width="2.00" shape="307.50,265.50 307.50,366.25"/>
        <lane id="c2_c3_1" index="1" disallow="pedestrian" speed="13.89" length="100.75" width="3.25" shape="304.88,265.50 304.88,366.25"/>
        <lane id="c2_c3_2" index="2" disallow="pedestrian" speed="13.89" length="100.75" width="3.25" shape="301.62,265.50 301.62,366.25"/>
    </edge>
    <edge id="c2_d2" from="c2" to="d2" priority="4" type="avenue">
        <lane id="c2_d2_0" index="0" allow="pedestrian" speed="13.89" length="127.35" width="2.00" shape="313.70,240.70 441.05,240.70"/>
        <lane id="c2_d2_1" index="1" allow="bicycle" speed="13.89" length="127.35" width="1.80" shape="313.70,242.60 441.05,242.60"/>
        <lane id="c2_d2_2" index="2" disallow="pedestrian" speed="13.89" length="127.35" width="3.25" shape="313.70,245.12 441.05,245.12"/>
        <lane id="c2_d2_3" index="3" disallow="pedestrian" speed="13.89" length="127.35" width="3.25" shape="313.70,248.38 441.05,248.38"/>
    </edge>
    <edge id="c3_b3" from="c3" to="b3" priority="2" type="oneway" spreadType="center" shape="300.00,376.00 150.00,376.00">
        <lane id="c3_b3_0" index="0" allow="pedestrian" speed="11.11" length="123.75" width="2.00" shape="284.50,377.75 160.75,377.75"/>
        <lane id="c3_b3_1" index="1" disallow="pedestrian" speed="11.11" length="123.75" width="3.50" shape="284.50,375.00 160.75,375.00"/>
    </edge>
    <edge id="c3_c2" from="c3" to="c2" priority="4" type="avenue">
        <lane id="c3_c2_0" index="0" allow="pedestrian" speed="13.89" length="100.75" width="2.00" shape="292.50,366.25 292.50,265.50"/>
        <lane id="c3_c2_1" index="1" disallow="pedestrian" speed="13.89" length="100.75" width="3.25" shape="295.12,366.25 295.12,265.50"/>
        <lane id="c3_c2_2" index="2" disallow="pedestrian" speed="13.89" length="100.75" width="3.25" shape="298.38,366.25 298.38,265.50"/>
    </edge>
    <edge id="c3_c4" from="c3" to="c4" priority="4" type="avenue">
        <lane id="c3_c4_0" index="0" allow="pedestrian" speed="13.89" length="102.00" width="2.00" shape="307.50,385.75 307.50,487.75"/>
        <lane id="c3_c4_1" index="1" disallow="pedestrian" speed="13.89" length="102.00" width="3.25" shape="304.88,385.75 304.88,487.75"/>
        <lane id="c3_c4_2" index="2" disallow="pedestrian" speed="13.89" length="102.00" width="3.25" shape="301.62,385.75 301.62,487.75"/>
    </edge>
    <edge id="c4_b4" from="c4" to="b4" priority="3" type="street">
        <lane id="c4_b4_0" index="0" allow="pedestrian" speed="13.89" length="123.75" width="2.00" shape="284.50,504.25 160.75,504.25"/>
        <lane id="c4_b4_1" index="1" disallow="pedestrian" speed="13.89" length="123.75" width="3.25" shape="284.50,501.62 160.75,501.62"/>
    </edge>
    <edge id="c4_c3" from="c4" to="c3" priority="4" type="avenue">
        <lane id="c4_c3_0" index="0" allow="pedestrian" speed="13.89" length="102.00" width="2.00" shape="292.50,487.75 292.50,385.75"/>
        <lane id="c4_c3_1" index="1" disallow="pedestrian" speed="13.89" length="102.00" width="3.25" shape="295.12,487.75 295.12,385.75"/>
        <lane id="c4_c3_2" index="2" disallow="pedestrian" speed="13.89" length="102.00" width="3.25" shape="298.38,487.75 298.38,385.75"/>
    </edge>
    <edge id="c4_d4" from="c4" to="d4" priority="3" type="street">
        <lane id="c4_d4_0" index="0" allow="pedestrian" speed="13.89" length="123.75" width="2.00" shape="315.50,495.75 439.25,495.75"/>
        <lane id="c4_d4_1" index="1" disallow="pedestrian" speed="13.89" length="123.75" width="3.25" shape="315.50,498.38 439.25,498.38"/>
    </edge>
    <edge id="d0_c0" from="d0" to="c0" priority="3" type="street">
        <lane id="d0_c0_0" index="0" allow="pedestrian" speed="13.89" length="123.75" width="2.00" shape="439.25,4.25 315.50,4.25"/>
        <lane id="d0_c0_1" index="1" disallow="pedestrian" speed="13.89" length="123.75" width="3.25" shape="439.25,1.62 315.50,1.62"/>
    </edge>
    <edge id="d0_e0" from="d0" to="e0" priority="3" type="street">
        <lane id="d0_e0_0" index="0" allow="pedestrian" speed="13.89" length="136.00" width="2.00" shape="458.75,-4.25 594.75,-4.25"/>
        <lane id="d0_e0_1" index="1" disallow="pedestrian" speed="13.89" length="136.00" width="3.25" shape="458.75,-1.62 594.75,-1.62"/>
    </edge>
    <edge id="d1_d0" from="d1" to="d0" priority="1" type="oneway_minor" spreadType="center" shape="449.00,125.00 449.00,0.00">
        <lane id="d1_d0_0" index="0" allow="pedestrian" speed="11.11" length="102.00" width="2.00" shape="447.25,114.25 447.25,12.25"/>
        <lane id="d1_d0_1" index="1" disallow="pedestrian" speed="11.11" length="102.00" width="3.50" shape="450.00,114.25 450.00,12.25"/>
    </edge>
    <edge id="d1_e1" from="d1" to="e1" priority="2" type="oneway" spreadType="center" shape="450.00,124.00 600.00,124.00">
        <lane id="d1_e1_0" index="0" allow="pedestrian" speed="11.11" length="129.00" width="2.00" shape="458.75,122.25 587.75,122.25"/>
        <lane id="d1_e1_1" index="1" disallow="pedestrian" speed="11.11" length="129.00" width="3.50" shape="458.75,125.00 587.75,125.00"/>
    </edge>
    <edge id="d2_c2" from="d2" to="c2" priority="4" type="avenue">
        <lane id="d2_c2_0" index="0" allow="pedestrian" speed="13.89" length="127.35" width="2.00" shape="441.05,259.30 313.70,259.30"/>
        <lane id="d2_c2_1" index="1" allow="bicycle" speed="13.89" length="127.35" width="1.80" shape="441.05,257.40 313.70,257.40"/>
        <lane id="d2_c2_2" index="2" disallow="pedestrian" speed="13.89" length="127.35" width="3.25" shape="441.05,254.88 313.70,254.88"/>
        <lane id="d2_c2_3" index="3" disallow="pedestrian" speed="13.89" length="127.35" width="3.25" shape="441.05,251.62 313.70,251.62"/>
    </edge>
    <edge id="d2_d1" from="d2" to="d1" priority="1" type="oneway_minor" spreadType="center" shape="449.00,250.00 449.00,125.00">
        <lane id="d2_d1_0" index="0" allow="pedestrian" speed="11.11" length="100.75" width="2.00" shape="447.25,234.50 447.25,133.75"/>
        <lane id="d2_d1_1" index="1" disallow="pedestrian" speed="11.11" length="100.75" width="3.50" shape="450.00,234.50 450.00,133.75"/>
    </edge>
    <edge id="d2_e2" from="d2" to="e2" priority="4" type="avenue">
        <lane id="d2_e2_0" index="0" allow="pedestrian" speed="13.89" length="132.60" width="2.00" shape="456.95,240.70 589.55,240.70"/>
        <lane id="d2_e2_1" index="1" allow="bicycle" speed="13.89" length="132.60" width="1.80" shape="456.95,242.60 589.55,242.60"/>
        <lane id="d2_e2_2" index="2" disallow="pedestrian" speed="13.89" length="132.60" width="3.25" shape="456.95,245.12 589.55,245.12"/>
        <lane id="d2_e2_3" index="3" disallow="pedestrian" speed="13.89" length="132.60" width="3.25" shape="456.95,248.38 589.55,248.38"/>
    </edge>
    <edge id="d3_c3" from="d3" to="c3" priority="2" type="oneway" spreadType="center" shape="450.00,376.00 300.00,376.00">
        <lane id="d3_c3_0" index="0" allow="pedestrian" speed="11.11" length="123.75" width="2.00" shape="439.25,377.75 315.50,377.75"/>
        <lane id="d3_c3_1" index="1" disallow="pedestrian" speed="11.11" length="123.75" width="3.50" shape="439.25,375.00 315.50,375.00"/>
    </edge>
    <edge id="d3_d2" from="d3" to="d2" priority="1" type="oneway_minor" spreadType="center" shape="449.00,375.00 449.00,250.00">
        <lane id="d3_d2_0" index="0" allow="pedestrian" speed="11.11" length="100.75" width="2.00" shape="447.25,366.25 447.25,265.50"/>
        <lane id="d3_d2_1" index="1" disallow="pedestrian" speed="11.11" length="100.75" width="3.50" shape="450.00,366.25 450.00,265.50"/>
    </edge>
    <edge id="d4_c4" from="d4" to="c4" priority="3" type="street">
        <lane id="d4_c4_0" index="0" allow="pedestrian" speed="13.89" length="123.75" width="2.00" shape="439.25,504.25 315.50,504.25"/>
        <lane id="d4_c4_1" index="1" disallow="pedestrian" speed="13.89" length="123.75" width="3.25" shape="439.25,501.62 315.50,501.62"/>
    </edge>
    <edge id="d4_d3" from="d4" to="d3" priority="1" type="oneway_minor" spreadType="center" shape="449.00,500.00 449.00,375.00">
        <lane id="d4_d3_0" index="0" allow="pedestrian" speed="11.11" length="102.00" width="2.00" shape="447.25,487.75 447.25,385.75"/>
        <lane id="d4_d3_1" index="1" disallow="pedestrian" speed="11.11" length="102.00" width="3.50" shape="450.00,487.75 450.00,385.75"/>
    </edge>
    <edge id="d4_e4" from="d4" to="e4" priority="3" type="street">
        <lane id="d4_e4_0" index="0" allow="pedestrian" speed="13.89" length="136.00" width="2.00" shape="458.75,495.75 594.75,495.75"/>
        <lane id="d4_e4_1" index="1" disallow="pedestrian" speed="13.89" length="136.00" width="3.25" shape="458.75,498.38 594.75,498.38"/>
    </edge>
    <edge id="e0_d0" from="e0" to="d0" priority="3" type="street">
        <lane id="e0_d0_0" index="0" allow="pedestrian" speed="13.89" length="136.00" width="2.00" shape="594.75,4.25 458.75,4.25"/>
        <lane id="e0_d0_1" index="1" disallow="pedestrian" speed="13.89" length="136.00" width="3.25" shape="594.75,1.62 458.75,1.62"/>
    </edge>
    <edge id="e0_e1" from="e0" to="e1" priority="3" type="street">
        <lane id="e0_e1_0" index="0" allow="pedestrian" speed="13.89" length="109.00" width="2.00" shape="604.25,5.25 604.25,114.25"/>
        <lane id="e0_e1_1" index="1" disallow="pedestrian" speed="13.89" length="109.00" width="3.25" shape="601.62,5.25 601.62,114.25"/>
    </edge>
    <edge id="e1_e0" from="e1" to="e0" priority="3" type="street">
        <lane id="e1_e0_0" index="0" allow="pedestrian" speed="13.89" length="109.00" width="2.00" shape="595.75,114.25 595.75,5.25"/>
        <lane id="e1_e0_1" index="1" disallow="pedestrian" speed="13.89" length="109.00" width="3.25" shape="598.38,114.25 598.38,5.25"/>
    </edge>
    <edge id="e1_e2" from="e1" to="e2" priority="3" type="street">
        <lane id="e1_e2_0" index="0" allow="pedestrian" speed="13.89" length="100.75" width="2.00" shape="604.25,133.75 604.25,234.50"/>
        <lane id="e1_e2_1" index="1" disallow="pedestrian" speed="13.89" length="100.75" width="3.25" shape="601.62,133.75 601.62,234.50"/>
    </edge>
    <edge id="e2_d2" from="e2" to="d2" priority="4" type="avenue">
        <lane id="e2_d2_0" index="0" allow="pedestrian" speed="13.89" length="132.60" width="2.00" shape="589.55,259.30 456.95,259.30"/>
        <lane id="e2_d2_1" index="1" allow="bicycle" speed="13.89" length="132.60" width="1.80" shape="589.55,257.40 456.95,257.40"/>
        <lane id="e2_d2_2" index="2" disallow="pedestrian" speed="13.89" length="132.60" width="3.25" shape="589.55,254.88 456.95,254.88"/>
        <lane id="e2_d2_3" index="3" disallow="pedestrian" speed="13.89" length="132.60" width="3.25" shape="589.55,251.62 456.95,251.62"/>
    </edge>
    <edge id="e2_e1" from="e2" to="e1" priority="3" type="street">
        <lane id="e2_e1_0" index="0" allow="pedestrian" speed="13.89" length="100.75" width="2.00" shape="595.75,234.50 595.75,133.75"/>
        <lane id="e2_e1_1" index="1" disallow="pedestrian" speed="13.89" length="100.75" width="3.25" shape="598.38,234.50 598.38,133.75"/>
    </edge>
    <edge id="e2_e3" from="e2" to="e3" priority="3" type="street">
        <lane id="e2_e3_0" index="0" allow="pedestrian" speed="13.89" length="100.75" width="2.00" shape="604.25,265.50 604.25,366.25"/>
        <lane id="e2_e3_1" index="1" disallow="pedestrian" speed="13.89" length="100.75" width="3.25" shape="601.62,265.50 601.62,366.25"/>
    </edge>
    <edge id="e3_d3" from="e3" to="d3" priority="2" type="oneway" spreadType="center" shape="600.00,376.00 450.00,376.00">
        <lane id="e3_d3_0" index="0" allow="pedestrian" speed="11.11" length="129.00" width="2.00" shape="587.75,377.75 458.75,377.75"/>
        <lane id="e3_d3_1" index="1" disallow="pedestrian" speed="11.11" length="129.00" width="3.50" shape="587.75,375.00 458.75,375.00"/>
    </edge>
    <edge id="e3_e2" from="e3" to="e2" priority="3" type="street">
        <lane id="e3_e2_0" index="0" allow="pedestrian" speed="13.89" length="100.75" width="2.00" shape="595.75,366.25 595.75,265.50"/>
        <lane id="e3_e2_1" index="1" disallow="pedestrian" speed="13.89" length="100.75" width="3.25" shape="598.38,366.25 598.38,265.50"/>
    </edge>
    <edge id="e3_e4" from="e3" to="e4" priority="3" type="street">
        <lane id="e3_e4_0" index="0" allow="pedestrian" speed="13.89" length="109.00" width="2.00" shape="604.25,385.75 604.25,494.75"/>
        <lane id="e3_e4_1" index="1" disallow="pedestrian" speed="13.89" length="109.00" width="3.25" shape="601.62,385.75 601.62,494.75"/>
    </edge>
    <edge id="e4_d4" from="e4" to="d4" priority="3" type="street">
        <lane id="e4_d4_0" index="0" allow="pedestrian" speed="13.89" length="136.00" width="2.00" shape="594.75,504.25 458.75,504.25"/>
        <lane id="e4_d4_1" index="1" disallow="pedestrian" speed="13.89" length="136.00" width="3.25" shape="594.75,501.62 458.75,501.62"/>
    </edge>
    <edge id="e4_e3" from="e4" to="e3" priority="3" type="street">
        <lane id="e4_e3_0" index="0" allow="pedestrian" speed="13.89" length="109.00" width="2.00" shape="595.75,494.75 595.75,385.75"/>
        <lane id="e4_e3_1" index="1" disallow="pedestrian" speed="13.89" length="109.00" width="3.25" shape="598.38,494.75 598.38,385.75"/>
    </edge>

    <tlLogic id="a2" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrrggGrGr"/>
        <phase duration="5"  state="GgrrrggGrrr"/>
        <phase duration="3"  state="yyrrryyyrrr"/>
        <phase duration="37" state="rrgggrrrGrG"/>
        <phase duration="5"  state="rrgggrrrrrr"/>
        <phase duration="3"  state="rryyyrrrrrr"/>
    </tlLogic>
    <tlLogic id="b1" type="static" programID="0" offset="0">
        <phase duration="37" state="gGrrGr"/>
        <phase duration="5"  state="gGrrrr"/>
        <phase duration="3"  state="yyrrrr"/>
        <phase duration="37" state="rrGGrG"/>
        <phase duration="5"  state="rrGGrr"/>
        <phase duration="3"  state="rryyrr"/>
    </tlLogic>
    <tlLogic id="b2" type="static" programID="0" offset="0">
        <phase duration="37" state="gGgGGrrrrGGGgGrGr"/>
        <phase duration="5"  state="gGgGGrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyyrrrryyyyrrrr"/>
        <phase duration="37" state="rrrrrggGgrrrrrGrG"/>
        <phase duration="5"  state="rrrrrggGgrrrrrrrr"/>
        <phase duration="3"  state="rrrrryyyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="c0" type="static" programID="0" offset="0">
        <phase duration="37" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="37" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="c1" type="static" programID="0" offset="0">
        <phase duration="37" state="GGggGGrrrrGrG"/>
        <phase duration="5"  state="GGggGGrrrrrrr"/>
        <phase duration="3"  state="yyyyyyrrrrrrr"/>
        <phase duration="37" state="rrrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="c2" type="static" programID="0" offset="0">
        <phase duration="37" state="ggGGgrrrrrrggGGgrrrrrrrGrG"/>
        <phase duration="5"  state="ggGGgrrrrrrggGGgrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrrryyyyyrrrrrrrrrr"/>
        <phase duration="37" state="rrrrrgGgGGgrrrrrgGgGGgGrGr"/>
        <phase duration="5"  state="rrrrrgGgGGgrrrrrgGgGGgrrrr"/>
        <phase duration="3"  state="rrrrryyyyyyrrrrryyyyyyrrrr"/>
    </tlLogic>
    <tlLogic id="c3" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGrrrGGgrGrG"/>
        <phase duration="5"  state="gGGrrrGGgrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrr"/>
        <phase duration="37" state="rrrgGgrrrGrGr"/>
        <phase duration="5"  state="rrrgGgrrrrrrr"/>
        <phase duration="3"  state="rrryyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="c4" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="37" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="d2" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrrGGGggGgGGGrGr"/>
        <phase duration="5"  state="rrrrGGGggGgGGrrrr"/>
        <phase duration="3"  state="rrrryyyyyyyyyrrrr"/>
        <phase duration="37" state="ggGgrrrrrrrrrrGrG"/>
        <phase duration="5"  state="ggGgrrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="d3" type="static" programID="0" offset="0">
        <phase duration="37" state="gGrrrG"/>
        <phase duration="5"  state="gGrrrr"/>
        <phase duration="3"  state="yyrrrr"/>
        <phase duration="37" state="rrGGGr"/>
        <phase duration="5"  state="rrGGrr"/>
        <phase duration="3"  state="rryyrr"/>
    </tlLogic>
    <tlLogic id="e2" type="static" programID="0" offset="0">
        <phase duration="37" state="ggGGgrrrrrG"/>
        <phase duration="5"  state="ggGGgrrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrrr"/>
        <phase duration="37" state="rrrrrgggGGr"/>
        <phase duration="5"  state="rrrrrgggrrr"/>
        <phase duration="3"  state="rrrrryyyrrr"/>
    </tlLogic>

    <junction id="a0" type="priority" x="0.00" y="0.00" incLanes="a1_a0_0 a1_a0_1 b0_a0_0 b0_a0_1 :a0_w1_0" intLanes=":a0_0_0 :a0_1_0 :a0_c0_0" shape="-5.25,5.25 5.25,5.25 5.25,-5.25 3.05,-5.12 1.10,-4.73 -0.58,-4.08 -2.01,-3.18 -3.18,-2.01 -4.08,-0.58 -4.73,1.10 -5.12,3.05" radius="7.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="a1" type="priority" x="0.00" y="125.00" incLanes="a2_a1_0 a2_a1_1 a0_a1_0 a0_a1_1 :a1_w1_0 :a1_w2_0 :a1_w0_0" intLanes=":a1_0_0 :a1_4_0 :a1_5_0 :a1_3_0 :a1_c0_0 :a1_c1_0 :a1_c2_0" shape="-5.25,133.75 5.25,133.75 5.60,130.98 6.03,129.86 6.63,128.91 7.41,128.13 8.36,127.53 9.48,127.10 10.78,126.84 12.25,126.75 12.25,121.25 9.48,120.90 8.36,120.47 7.41,119.87 6.63,119.09 6.03,118.14 5.60,117.02 5.34,115.72 5.25,114.25 -5.25,114.25" radius="7.00">
        <request index="0" response="0000000" foes="1010000" cont="0"/>
        <request index="1" response="0101100" foes="0111100" cont="1"/>
        <request index="2" response="0100000" foes="1100010" cont="1"/>
        <request index="3" response="0000000" foes="1010010" cont="0"/>
        <request index="4" response="0001011" foes="0001011" cont="0"/>
        <request index="5" response="0000000" foes="0000110" cont="0"/>
        <request index="6" response="0001101" foes="0001101" cont="0"/>
    </junction>
    <junction id="a2" type="traffic_light" x="0.00" y="250.00" incLanes="a3_a2_0 a3_a2_1 b2_a2_0 b2_a2_1 b2_a2_2 b2_a2_3 a1_a2_0 a1_a2_1 :a2_w1_0 :a2_w2_0 :a2_w0_0" intLanes=":a2_0_0 :a2_8_0 :a2_9_0 :a2_9_1 :a2_10_0 :a2_11_0 :a2_11_1 :a2_7_0 :a2_c0_0 :a2_c1_0 :a2_c2_0" shape="-5.25,265.50 5.25,265.50 5.51,263.45 5.83,262.61 6.28,261.90 6.85,261.33 7.56,260.88 8.40,260.56 9.36,260.36 10.45,260.30 10.45,239.70 8.40,239.44 7.56,239.12 6.85,238.67 6.28,238.10 5.83,237.39 5.51,236.55 5.31,235.59 5.25,234.50 -5.25,234.50" radius="5.20">
        <request index="0"  response="10100010000" foes="10100010000" cont="0"/>
        <request index="1"  response="01110010000" foes="01110010000" cont="1"/>
        <request index="2"  response="01110000000" foes="01110001000" cont="1"/>
        <request index="3"  response="01110000100" foes="01110000100" cont="1"/>
        <request index="4"  response="11010000011" foes="11010000011" cont="1"/>
        <request index="5"  response="11000000000" foes="11000000000" cont="1"/>
        <request index="6"  response="11000000000" foes="11000000000" cont="1"/>
        <request index="7"  response="10100011100" foes="10100011110" cont="0"/>
        <request index="8"  response="00000000000" foes="00010001111" cont="0"/>
        <request index="9"  response="00000000000" foes="00001111110" cont="0"/>
        <request index="10" response="00000000000" foes="00011110001" cont="0"/>
    </junction>
    <junction id="a3" type="priority" x="0.00" y="375.00" incLanes="a4_a3_0 a4_a3_1 b3_a3_0 b3_a3_1 a2_a3_0 a2_a3_1 :a3_w1_0 :a3_w2_0 :a3_w0_0" intLanes=":a3_0_0 :a3_1_0 :a3_2_0 :a3_3_0 :a3_c0_0 :a3_c1_0 :a3_c2_0" shape="-5.25,385.75 5.25,385.75 5.60,382.98 6.03,381.86 6.63,380.91 7.41,380.13 8.36,379.53 9.48,379.10 10.78,378.84 12.25,378.75 12.25,373.25 9.48,372.90 8.36,372.47 7.41,371.87 6.63,371.09 6.03,370.14 5.60,369.02 5.34,367.72 5.25,366.25 -5.25,366.25" radius="7.00">
        <request index="0" response="0000000" foes="1010100" cont="0"/>
        <request index="1" response="0011000" foes="0111000" cont="0"/>
        <request index="2" response="1001001" foes="1101001" cont="0"/>
        <request index="3" response="0000000" foes="1010110" cont="0"/>
        <request index="4" response="0001001" foes="0001011" cont="0"/>
        <request index="5" response="0000110" foes="0000110" cont="0"/>
        <request index="6" response="0001001" foes="0001101" cont="0"/>
    </junction>
    <junction id="a4" type="priority" x="0.00" y="500.00" incLanes="b4_a4_0 b4_a4_1 a3_a4_0 a3_a4_1 :a4_w1_0" intLanes=":a4_0_0 :a4_1_0 :a4_c0_0" shape="5.25,505.25 5.25,494.75 -5.25,494.75 -5.12,496.95 -4.73,498.90 -4.08,500.58 -3.18,502.01 -2.01,503.18 -0.58,504.08 1.10,504.73 3.05,505.12" radius="7.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="b0" type="priority" x="150.00" y="0.00" incLanes="c0_b0_0 c0_b0_1 a0_b0_0 a0_b0_1 :b0_w0_0 :b0_w1_0 :b0_w2_0" intLanes=":b0_4_0 :b0_1_0 :b0_2_0 :b0_5_0 :b0_c0_0 :b0_c1_0 :b0_c2_0" shape="148.25,12.25 153.75,12.25 154.10,9.48 154.53,8.36 155.13,7.41 155.91,6.63 156.86,6.03 157.98,5.60 159.28,5.34 160.75,5.25 160.75,-5.25 141.25,-5.25 141.25,5.25 144.02,5.60 145.14,6.03 146.09,6.63 146.87,7.41 147.47,8.36 147.90,9.48 148.16,10.78" radius="7.00">
        <request index="0" response="0010000" foes="0111000" cont="1"/>
        <request index="1" response="0000000" foes="1101000" cont="0"/>
        <request index="2" response="0000000" foes="1100000" cont="0"/>
        <request index="3" response="0010011" foes="1010011" cont="1"/>
        <request index="4" response="0000000" foes="0001001" cont="0"/>
        <request index="5" response="0000111" foes="0000111" cont="0"/>
        <request index="6" response="0001110" foes="0001110" cont="0"/>
    </junction>
    <junction id="b1" type="traffic_light" x="150.00" y="125.00" incLanes="b0_b1_0 b0_b1_1 a1_b1_0 a1_b1_1 :b1_w1_0 :b1_w2_0" intLanes=":b1_4_0 :b1_1_0 :b1_2_0 :b1_3_0 :b1_c0_0 :b1_c1_0" shape="148.25,133.75 153.75,133.75 154.10,130.98 154.53,129.86 155.13,128.91 155.91,128.13 156.86,127.53 157.98,127.10 159.28,126.84 160.75,126.75 160.75,121.25 157.98,120.90 156.86,120.47 155.91,119.87 155.13,119.09 154.53,118.14 154.10,117.02 153.84,115.72 153.75,114.25 148.25,114.25 147.90,117.02 147.47,118.14 146.87,119.09 146.09,119.87 145.14,120.47 144.02,120.90 142.72,121.16 141.25,121.25 141.25,126.75 144.02,127.10 145.14,127.53 146.09,128.13 146.87,128.91 147.47,129.86 147.90,130.98 148.16,132.28" radius="7.00">
        <request index="0" response="110100" foes="110100" cont="1"/>
        <request index="1" response="101100" foes="101100" cont="0"/>
        <request index="2" response="010001" foes="010011" cont="0"/>
        <request index="3" response="000000" foes="000010" cont="0"/>
        <request index="4" response="000000" foes="000101" cont="0"/>
        <request index="5" response="000000" foes="000011" cont="0"/>
    </junction>
    <junction id="b2" type="traffic_light" x="150.00" y="250.00" incLanes="c2_b2_0 c2_b2_1 c2_b2_2 c2_b2_3 b1_b2_0 b1_b2_1 a2_b2_0 a2_b2_1 a2_b2_2 a2_b2_3 :b2_w0_0 :b2_w1_0 :b2_w2_0 :b2_w3_0" intLanes=":b2_13_0 :b2_1_0 :b2_14_0 :b2_3_0 :b2_3_1 :b2_15_0 :b2_15_1 :b2_7_0 :b2_16_0 :b2_9_0 :b2_9_1 :b2_9_2 :b2_17_0 :b2_c0_0 :b2_c1_0 :b2_c2_0 :b2_c3_0" shape="148.25,265.50 153.75,265.50 154.01,263.45 154.33,262.61 154.78,261.90 155.35,261.33 156.06,260.88 156.90,260.56 157.86,260.36 158.95,260.30 158.95,239.70 156.90,239.44 156.06,239.12 155.35,238.67 154.78,238.10 154.33,237.39 154.01,236.55 153.81,235.59 153.75,234.50 148.25,234.50 147.99,236.55 147.67,237.39 147.22,238.10 146.65,238.67 145.94,239.12 145.10,239.44 144.14,239.64 143.05,239.70 143.05,260.30 145.10,260.56 145.94,260.88 146.65,261.33 147.22,261.90 147.67,262.61 147.99,263.45 148.19,264.41" radius="5.20">
        <request index="0"  response="00110000000000000" foes="00111000010000100" cont="1"/>
        <request index="1"  response="10100000000000000" foes="10101000010000100" cont="0"/>
        <request index="2"  response="00110000000000011" foes="00111000010000011" cont="1"/>
        <request index="3"  response="10100000000000000" foes="10101000110000000" cont="0"/>
        <request index="4"  response="10100000100000000" foes="10101000110000000" cont="0"/>
        <request index="5"  response="01100001000000000" foes="01100001000000000" cont="1"/>
        <request index="6"  response="01100111000000000" foes="01100111000000000" cont="1"/>
        <request index="7"  response="01011111000011111" foes="01011111000011111" cont="0"/>
        <request index="8"  response="11001111000011000" foes="11001111000011000" cont="1"/>
        <request index="9"  response="10100000101100000" foes="10100000111100000" cont="0"/>
        <request index="10" response="10100000101000000" foes="10100000111000000" cont="0"/>
        <request index="11" response="10100000100000000" foes="10100000111000000" cont="0"/>
        <request index="12" response="10010000100011111" foes="10010000110011111" cont="1"/>
        <request index="13" response="00000000000000000" foes="00001000010000101" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000111001111111" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000000111100000" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111100011010" cont="0"/>
    </junction>
    <junction id="b3" type="priority" x="150.00" y="375.00" incLanes="c3_b3_0 c3_b3_1 b2_b3_0 b2_b3_1 :b3_w0_0 :b3_w1_0" intLanes=":b3_4_0 :b3_1_0 :b3_2_0 :b3_3_0 :b3_c0_0 :b3_c1_0" shape="148.25,385.75 153.75,385.75 154.10,382.98 154.53,381.86 155.13,380.91 155.91,380.13 156.86,379.53 157.98,379.10 159.28,378.84 160.75,378.75 160.75,373.25 157.98,372.90 156.86,372.47 155.91,371.87 155.13,371.09 154.53,370.14 154.10,369.02 153.84,367.72 153.75,366.25 148.25,366.25 147.90,369.02 147.47,370.14 146.87,371.09 146.09,371.87 145.14,372.47 144.02,372.90 142.72,373.16 141.25,373.25 141.25,378.75 144.02,379.10 145.14,379.53 146.09,380.13 146.87,380.91 147.47,381.86 147.90,382.98 148.16,384.28" radius="7.00">
        <request index="0" response="010000" foes="110100" cont="1"/>
        <request index="1" response="000000" foes="101100" cont="0"/>
        <request index="2" response="000011" foes="010011" cont="0"/>
        <request index="3" response="000010" foes="000010" cont="0"/>
        <request index="4" response="000100" foes="000101" cont="0"/>
        <request index="5" response="000011" foes="000011" cont="0"/>
    </junction>
    <junction id="b4" type="priority" x="150.00" y="500.00" incLanes="c4_b4_0 c4_b4_1 b3_b4_0 b3_b4_1 a4_b4_0 a4_b4_1 :b4_w1_0 :b4_w2_0 :b4_w0_0" intLanes=":b4_0_0 :b4_1_0 :b4_2_0 :b4_3_0 :b4_c0_0 :b4_c1_0 :b4_c2_0" shape="160.75,505.25 160.75,494.75 157.98,494.40 156.86,493.97 155.91,493.37 155.13,492.59 154.53,491.64 154.10,490.52 153.84,489.22 153.75,487.75 148.25,487.75 147.90,490.52 147.47,491.64 146.87,492.59 146.09,493.37 145.14,493.97 144.02,494.40 142.72,494.66 141.25,494.75 141.25,505.25" radius="7.00">
        <request index="0" response="0000000" foes="1010100" cont="0"/>
        <request index="1" response="0011000" foes="0111000" cont="0"/>
        <request index="2" response="1001001" foes="1101001" cont="0"/>
        <request index="3" response="0000000" foes="1010110" cont="0"/>
        <request index="4" response="0001001" foes="0001011" cont="0"/>
        <request index="5" response="0000110" foes="0000110" cont="0"/>
        <request index="6" response="0001001" foes="0001101" cont="0"/>
    </junction>
    <junction id="c0" type="traffic_light" x="300.00" y="0.00" incLanes="c1_c0_0 c1_c0_1 c1_c0_2 d0_c0_0 d0_c0_1 b0_c0_0 b0_c0_1 :c0_w1_0 :c0_w2_0 :c0_w0_0" intLanes=":c0_6_0 :c0_7_0 :c0_8_0 :c0_3_0 :c0_4_0 :c0_9_0 :c0_c0_0 :c0_c1_0 :c0_c2_0" shape="291.50,12.25 308.50,12.25 308.85,9.48 309.28,8.36 309.88,7.41 310.66,6.63 311.61,6.03 312.73,5.60 314.03,5.34 315.50,5.25 315.50,-5.25 284.50,-5.25 284.50,5.25 287.27,5.60 288.39,6.03 289.34,6.63 290.12,7.41 290.72,8.36 291.15,9.48 291.41,10.78" radius="7.00">
        <request index="0" response="101001000" foes="101001000" cont="1"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011000000" foes="011000000" cont="1"/>
        <request index="3" response="110000011" foes="110100011" cont="0"/>
        <request index="4" response="110000010" foes="110000010" cont="0"/>
        <request index="5" response="101001010" foes="101001010" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="c1" type="traffic_light" x="300.00" y="125.00" incLanes="c2_c1_0 c2_c1_1 c2_c1_2 c0_c1_0 c0_c1_1 c0_c1_2 b1_c1_0 b1_c1_1 :c1_w1_0 :c1_w2_0 :c1_w3_0 :c1_w0_0" intLanes=":c1_0_0 :c1_0_1 :c1_9_0 :c1_10_0 :c1_4_0 :c1_4_1 :c1_11_0 :c1_7_0 :c1_12_0 :c1_c0_0 :c1_c1_0 :c1_c2_0 :c1_c3_0" shape="291.50,133.75 308.50,133.75 308.85,130.98 309.28,129.86 309.88,128.91 310.66,128.13 311.61,127.53 312.73,127.10 314.03,126.84 315.50,126.75 315.50,121.25 312.73,120.90 311.61,120.47 310.66,119.87 309.88,119.09 309.28,118.14 308.85,117.02 308.59,115.72 308.50,114.25 291.50,114.25 291.15,117.02 290.72,118.14 290.12,119.09 289.34,119.87 288.39,120.47 287.27,120.90 285.97,121.16 284.50,121.25 284.50,126.75 287.27,127.10 288.39,127.53 289.34,128.13 290.12,128.91 290.72,129.86 291.15,130.98 291.41,132.28" radius="7.00">
        <request index="0"  response="0101101000000" foes="0101111000000" cont="0"/>
        <request index="1"  response="0101100000000" foes="0101111000000" cont="0"/>
        <request index="2"  response="0011100111000" foes="0011110111000" cont="1"/>
        <request index="3"  response="0110000000000" foes="0110010000100" cont="1"/>
        <request index="4"  response="0101000000000" foes="0101110000100" cont="0"/>
        <request index="5"  response="0101100000000" foes="0101110000100" cont="0"/>
        <request index="6"  response="1100000000011" foes="1100000000011" cont="1"/>
        <request index="7"  response="1010000111111" foes="1010000111111" cont="0"/>
        <request index="8"  response="1001000110111" foes="1001000110111" cont="1"/>
        <request index="9"  response="0000000000000" foes="0000100110111" cont="0"/>
        <request index="10" response="0000000000000" foes="0000010001100" cont="0"/>
        <request index="11" response="0000000000000" foes="0000001111011" cont="0"/>
        <request index="12" response="0000000000000" foes="0000111000000" cont="0"/>
    </junction>
    <junction id="c2" type="traffic_light" x="300.00" y="250.00" incLanes="c3_c2_0 c3_c2_1 c3_c2_2 d2_c2_0 d2_c2_1 d2_c2_2 d2_c2_3 c1_c2_0 c1_c2_1 c1_c2_2 b2_c2_0 b2_c2_1 b2_c2_2 b2_c2_3 :c2_w1_0 :c2_w2_0 :c2_w3_0 :c2_w0_0" intLanes=":c2_22_0 :c2_22_1 :c2_2_0 :c2_2_1 :c2_23_0 :c2_24_0 :c2_6_0 :c2_25_0 :c2_8_0 :c2_8_1 :c2_26_0 :c2_27_0 :c2_27_1 :c2_13_0 :c2_13_1 :c2_28_0 :c2_29_0 :c2_17_0 :c2_30_0 :c2_19_0 :c2_19_1 :c2_31_0 :c2_c0_0 :c2_c1_0 :c2_c2_0 :c2_c3_0" shape="291.50,265.50 308.50,265.50 308.76,263.45 309.08,262.61 309.53,261.90 310.10,261.33 310.81,260.88 311.65,260.56 312.61,260.36 313.70,260.30 313.70,239.70 311.65,239.44 310.81,239.12 310.10,238.67 309.53,238.10 309.08,237.39 308.76,236.55 308.56,235.59 308.50,234.50 291.50,234.50 291.24,236.55 290.92,237.39 290.47,238.10 289.90,238.67 289.19,239.12 288.35,239.44 287.39,239.64 286.30,239.70 286.30,260.30 288.35,260.56 289.19,260.88 289.90,261.33 290.47,261.90 290.92,262.61 291.24,263.45 291.44,264.41" radius="5.20">
        <request index="0"  response="10010000000000000000000000" foes="10010000000000000001000000" cont="1"/>
        <request index="1"  response="10010000000000000000000000" foes="10010000000000001101000000" cont="1"/>
        <request index="2"  response="01011001010000000000000000" foes="01011111111000011101000000" cont="0"/>
        <request index="3"  response="01011000000000010000000000" foes="01011111101000011101000000" cont="0"/>
        <request index="4"  response="00111000000110010000000000" foes="00111110000110011101000000" cont="1"/>
        <request index="5"  response="00110000000110000000000000" foes="00110000000110000010000000" cont="1"/>
        <request index="6"  response="10100000000110000000011111" foes="10101000000110000010011111" cont="0"/>
        <request index="7"  response="00110000000110000001100000" foes="00110000000110000001100000" cont="1"/>
        <request index="8"  response="10100000001110000000011110" foes="10101000001110000000011110" cont="0"/>
        <request index="9"  response="10100000001110000000011110" foes="10101000001110000000011110" cont="0"/>
        <request index="10" response="01100110101110000000011100" foes="01100110101110000000011100" cont="1"/>
        <request index="11" response="01100000000000000000000000" foes="01100000100000000000000000" cont="1"/>
        <request index="12" response="01100000000000000000000000" foes="01100110100000000000000000" cont="1"/>
        <request index="13" response="01010000000000010010100000" foes="01011110100000011111110000" cont="0"/>
        <request index="14" response="01011000000000010000000000" foes="01011110100000011111010000" cont="0"/>
        <request index="15" response="11001000000000010000001100" foes="11001110100000011100001100" cont="1"/>
        <request index="16" response="11000000000000000000001100" foes="11000001000000000000001100" cont="1"/>
        <request index="17" response="10100000001111100000001100" foes="10100001001111110000001100" cont="0"/>
        <request index="18" response="11000000110000000000001100" foes="11000000110000000000001100" cont="1"/>
        <request index="19" response="10100000001111000000011100" foes="10100000001111010000011100" cont="0"/>
        <request index="20" response="10100000001111000000011100" foes="10100000001111010000011100" cont="0"/>
        <request index="21" response="10010000001110001101011100" foes="10010000001110001101011100" cont="1"/>
        <request index="22" response="00000000000000000000000000" foes="00001000000110000010111111" cont="0"/>
        <request index="23" response="00000000000000000000000000" foes="00000110100001111111110000" cont="0"/>
        <request index="24" response="00000000000000000000000000" foes="00000001011111110000001100" cont="0"/>
        <request index="25" response="00000000000000000000000000" foes="00001111111000001101000011" cont="0"/>
    </junction>
    <junction id="c3" type="traffic_light" x="300.00" y="375.00" incLanes="c4_c3_0 c4_c3_1 c4_c3_2 d3_c3_0 d3_c3_1 c2_c3_0 c2_c3_1 c2_c3_2 :c3_w1_0 :c3_w2_0 :c3_w3_0 :c3_w0_0" intLanes=":c3_9_0 :c3_1_0 :c3_1_1 :c3_10_0 :c3_4_0 :c3_11_0 :c3_6_0 :c3_6_1 :c3_12_0 :c3_c0_0 :c3_c1_0 :c3_c2_0 :c3_c3_0" shape="291.50,385.75 308.50,385.75 308.85,382.98 309.28,381.86 309.88,380.91 310.66,380.13 311.61,379.53 312.73,379.10 314.03,378.84 315.50,378.75 315.50,373.25 312.73,372.90 311.61,372.47 310.66,371.87 309.88,371.09 309.28,370.14 308.85,369.02 308.59,367.72 308.50,366.25 291.50,366.25 291.15,369.02 290.72,370.14 290.12,371.09 289.34,371.87 288.39,372.47 287.27,372.90 285.97,373.16 284.50,373.25 284.50,378.75 287.27,379.10 288.39,379.53 289.34,380.13 290.12,380.91 290.72,381.86 291.15,382.98 291.41,384.28" radius="7.00">
        <request index="0"  response="1001000000000" foes="1001100010000" cont="1"/>
        <request index="1"  response="0101000000000" foes="0101100110000" cont="0"/>
        <request index="2"  response="0101000100000" foes="0101100110000" cont="0"/>
        <request index="3"  response="0011011000000" foes="0011011000000" cont="1"/>
        <request index="4"  response="1010111000111" foes="1010111000111" cont="0"/>
        <request index="5"  response="0110111000110" foes="0110111000110" cont="1"/>
        <request index="6"  response="0101000101000" foes="0101000111000" cont="0"/>
        <request index="7"  response="0101000100000" foes="0101000111000" cont="0"/>
        <request index="8"  response="1100000100111" foes="1100000110111" cont="1"/>
        <request index="9"  response="0000000000000" foes="0000011001111" cont="0"/>
        <request index="10" response="0000000000000" foes="0000000111000" cont="0"/>
        <request index="11" response="0000000000000" foes="0000111100110" cont="0"/>
        <request index="12" response="0000000000000" foes="0000100010001" cont="0"/>
    </junction>
    <junction id="c4" type="traffic_light" x="300.00" y="500.00" incLanes="d4_c4_0 d4_c4_1 c3_c4_0 c3_c4_1 c3_c4_2 b4_c4_0 b4_c4_1 :c4_w1_0 :c4_w2_0 :c4_w0_0" intLanes=":c4_0_0 :c4_6_0 :c4_7_0 :c4_8_0 :c4_9_0 :c4_5_0 :c4_c0_0 :c4_c1_0 :c4_c2_0" shape="315.50,505.25 315.50,494.75 312.73,494.40 311.61,493.97 310.66,493.37 309.88,492.59 309.28,491.64 308.85,490.52 308.59,489.22 308.50,487.75 291.50,487.75 291.15,490.52 290.72,491.64 290.12,492.59 289.34,493.37 288.39,493.97 287.27,494.40 285.97,494.66 284.50,494.75 284.50,505.25" radius="7.00">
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
    <junction id="d0" type="priority" x="450.00" y="0.00" incLanes="d1_d0_0 d1_d0_1 e0_d0_0 e0_d0_1 c0_d0_0 c0_d0_1 :d0_w1_0 :d0_w2_0 :d0_w0_0" intLanes=":d0_0_0 :d0_1_0 :d0_2_0 :d0_3_0 :d0_c0_0 :d0_c1_0 :d0_c2_0" shape="446.25,12.25 451.75,12.25 452.10,9.48 452.53,8.36 453.13,7.41 453.91,6.63 454.86,6.03 455.98,5.60 457.28,5.34 458.75,5.25 458.75,-5.25 439.25,-5.25 439.25,5.25 442.02,5.60 443.14,6.03 444.09,6.63 444.87,7.41 445.47,8.36 445.90,9.48 446.16,10.78" radius="7.00">
        <request index="0" response="1000100" foes="1010100" cont="0"/>
        <request index="1" response="0101100" foes="0111100" cont="0"/>
        <request index="2" response="0000000" foes="1100011" cont="0"/>
        <request index="3" response="0000000" foes="1100010" cont="0"/>
        <request index="4" response="0000011" foes="0000011" cont="0"/>
        <request index="5" response="0001100" foes="0001110" cont="0"/>
        <request index="6" response="0001100" foes="0001101" cont="0"/>
    </junction>
    <junction id="d1" type="priority" x="450.00" y="125.00" incLanes="d2_d1_0 d2_d1_1 c1_d1_0 c1_d1_1 :d1_w2_0 :d1_w0_0" intLanes=":d1_0_0 :d1_1_0 :d1_4_0 :d1_3_0 :d1_c0_0 :d1_c1_0" shape="446.25,133.75 451.75,133.75 452.10,130.98 452.53,129.86 453.13,128.91 453.91,128.13 454.86,127.53 455.98,127.10 457.28,126.84 458.75,126.75 458.75,121.25 455.98,120.90 454.86,120.47 453.91,119.87 453.13,119.09 452.53,118.14 452.10,117.02 451.84,115.72 451.75,114.25 446.25,114.25 445.90,117.02 445.47,118.14 444.87,119.09 444.09,119.87 443.14,120.47 442.02,120.90 440.72,121.16 439.25,121.25 439.25,126.75 442.02,127.10 443.14,127.53 444.09,128.13 444.87,128.91 445.47,129.86 445.90,130.98 446.16,132.28" radius="7.00">
        <request index="0" response="001100" foes="011100" cont="0"/>
        <request index="1" response="001000" foes="001000" cont="0"/>
        <request index="2" response="010000" foes="110001" cont="1"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000001" foes="000101" cont="0"/>
        <request index="5" response="001100" foes="001100" cont="0"/>
    </junction>
    <junction id="d2" type="traffic_light" x="450.00" y="250.00" incLanes="d3_d2_0 d3_d2_1 e2_d2_0 e2_d2_1 e2_d2_2 e2_d2_3 c2_d2_0 c2_d2_1 c2_d2_2 c2_d2_3 :d2_w1_0 :d2_w2_0 :d2_w3_0 :d2_w0_0" intLanes=":d2_13_0 :d2_13_1 :d2_2_0 :d2_14_0 :d2_4_0 :d2_4_1 :d2_4_2 :d2_15_0 :d2_16_0 :d2_9_0 :d2_17_0 :d2_11_0 :d2_11_1 :d2_c0_0 :d2_c1_0 :d2_c2_0 :d2_c3_0" shape="446.25,265.50 451.75,265.50 452.01,263.45 452.33,262.61 452.78,261.90 453.35,261.33 454.06,260.88 454.90,260.56 455.86,260.36 456.95,260.30 456.95,239.70 454.90,239.44 454.06,239.12 453.35,238.67 452.78,238.10 452.33,237.39 452.01,236.55 451.81,235.59 451.75,234.50 446.25,234.50 445.99,236.55 445.67,237.39 445.22,238.10 444.65,238.67 443.94,239.12 443.10,239.44 442.14,239.64 441.05,239.70 441.05,260.30 443.10,260.56 443.94,260.88 444.65,261.33 445.22,261.90 445.67,262.61 445.99,263.45 446.19,264.41" radius="5.20">
        <request index="0"  response="10010000000010000" foes="10010000000010000" cont="1"/>
        <request index="1"  response="10010000001110000" foes="10010000001110000" cont="1"/>
        <request index="2"  response="01011111111110000" foes="01011111111110000" cont="0"/>
        <request index="3"  response="00111100011110000" foes="00111100011110000" cont="1"/>
        <request index="4"  response="10100000000001011" foes="10100000000001111" cont="0"/>
        <request index="5"  response="10100000000001010" foes="10100000000001110" cont="0"/>
        <request index="6"  response="10100000000001000" foes="10100000000001110" cont="0"/>
        <request index="7"  response="01101111100001000" foes="01101111100001100" cont="1"/>
        <request index="8"  response="11000000000000000" foes="11000010010000100" cont="1"/>
        <request index="9"  response="10100000000000000" foes="10100010010000100" cont="0"/>
        <request index="10" response="11000001100000000" foes="11000001110000100" cont="1"/>
        <request index="11" response="10100000000000000" foes="10100000010001100" cont="0"/>
        <request index="12" response="10100000000001000" foes="10100000010001100" cont="0"/>
        <request index="13" response="00000000000000000" foes="00000000000001111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00001101011111000" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000010110000100" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111101110011" cont="0"/>
    </junction>
    <junction id="d3" type="traffic_light" x="450.00" y="375.00" incLanes="d4_d3_0 d4_d3_1 e3_d3_0 e3_d3_1 :d3_w1_0 :d3_w0_0" intLanes=":d3_4_0 :d3_1_0 :d3_2_0 :d3_3_0 :d3_c0_0 :d3_c1_0" shape="446.25,385.75 451.75,385.75 452.10,382.98 452.53,381.86 453.13,380.91 453.91,380.13 454.86,379.53 455.98,379.10 457.28,378.84 458.75,378.75 458.75,373.25 455.98,372.90 454.86,372.47 453.91,371.87 453.13,371.09 452.53,370.14 452.10,369.02 451.84,367.72 451.75,366.25 446.25,366.25 445.90,369.02 445.47,370.14 444.87,371.09 444.09,371.87 443.14,372.47 442.02,372.90 440.72,373.16 439.25,373.25 439.25,378.75 442.02,379.10 443.14,379.53 444.09,380.13 444.87,380.91 445.47,381.86 445.90,382.98 446.16,384.28" radius="7.00">
        <request index="0" response="110100" foes="110100" cont="1"/>
        <request index="1" response="011100" foes="011100" cont="0"/>
        <request index="2" response="100001" foes="100011" cont="0"/>
        <request index="3" response="000000" foes="000010" cont="0"/>
        <request index="4" response="000000" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="000101" cont="0"/>
    </junction>
    <junction id="d4" type="priority" x="450.00" y="500.00" incLanes="e4_d4_0 e4_d4_1 c4_d4_0 c4_d4_1 :d4_w1_0 :d4_w2_0 :d4_w0_0" intLanes=":d4_0_0 :d4_4_0 :d4_5_0 :d4_3_0 :d4_c0_0 :d4_c1_0 :d4_c2_0" shape="458.75,505.25 458.75,494.75 455.98,494.40 454.86,493.97 453.91,493.37 453.13,492.59 452.53,491.64 452.10,490.52 451.84,489.22 451.75,487.75 446.25,487.75 445.90,490.52 445.47,491.64 444.87,492.59 444.09,493.37 443.14,493.97 442.02,494.40 440.72,494.66 439.25,494.75 439.25,505.25" radius="7.00">
        <request index="0" response="0000000" foes="1010000" cont="0"/>
        <request index="1" response="0101100" foes="0111100" cont="1"/>
        <request index="2" response="0100000" foes="1100010" cont="1"/>
        <request index="3" response="0000000" foes="1010010" cont="0"/>
        <request index="4" response="0001011" foes="0001011" cont="0"/>
        <request index="5" response="0000000" foes="0000110" cont="0"/>
        <request index="6" response="0001101" foes="0001101" cont="0"/>
    </junction>
    <junction id="e0" type="priority" x="600.00" y="0.00" incLanes="e1_e0_0 e1_e0_1 d0_e0_0 d0_e0_1 :e0_w1_0" intLanes=":e0_0_0 :e0_1_0 :e0_c0_0" shape="594.75,5.25 605.25,5.25 605.12,3.05 604.73,1.10 604.08,-0.58 603.18,-2.01 602.01,-3.18 600.58,-4.08 598.90,-4.73 596.95,-5.12 594.75,-5.25" radius="7.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="e1" type="priority" x="600.00" y="125.00" incLanes="e2_e1_0 e2_e1_1 e0_e1_0 e0_e1_1 d1_e1_0 d1_e1_1 :e1_w1_0 :e1_w2_0 :e1_w0_0" intLanes=":e1_0_0 :e1_1_0 :e1_2_0 :e1_3_0 :e1_c0_0 :e1_c1_0 :e1_c2_0" shape="594.75,133.75 605.25,133.75 605.25,114.25 594.75,114.25 594.40,117.02 593.97,118.14 593.37,119.09 592.59,119.87 591.64,120.47 590.52,120.90 589.22,121.16 587.75,121.25 587.75,126.75 590.52,127.10 591.64,127.53 592.59,128.13 593.37,128.91 593.97,129.86 594.40,130.98 594.66,132.28" radius="7.00">
        <request index="0" response="0000000" foes="0111100" cont="0"/>
        <request index="1" response="0000000" foes="0111000" cont="0"/>
        <request index="2" response="0100001" foes="1100001" cont="0"/>
        <request index="3" response="0010011" foes="1010011" cont="0"/>
        <request index="4" response="0000011" foes="0001011" cont="0"/>
        <request index="5" response="0000011" foes="0000111" cont="0"/>
        <request index="6" response="0001100" foes="0001100" cont="0"/>
    </junction>
    <junction id="e2" type="traffic_light" x="600.00" y="250.00" incLanes="e3_e2_0 e3_e2_1 e1_e2_0 e1_e2_1 d2_e2_0 d2_e2_1 d2_e2_2 d2_e2_3 :e2_w1_0 :e2_w2_0 :e2_w0_0" intLanes=":e2_8_0 :e2_8_1 :e2_2_0 :e2_3_0 :e2_9_0 :e2_10_0 :e2_10_1 :e2_11_0 :e2_c0_0 :e2_c1_0 :e2_c2_0" shape="594.75,265.50 605.25,265.50 605.25,234.50 594.75,234.50 594.49,236.55 594.17,237.39 593.72,238.10 593.15,238.67 592.44,239.12 591.60,239.44 590.64,239.64 589.55,239.70 589.55,260.30 591.60,260.56 592.44,260.88 593.15,261.33 593.72,261.90 594.17,262.61 594.49,263.45 594.69,264.41" radius="5.20">
        <request index="0"  response="10100000000" foes="10100000000" cont="1"/>
        <request index="1"  response="10100000000" foes="10100000000" cont="1"/>
        <request index="2"  response="01111100000" foes="01111110000" cont="0"/>
        <request index="3"  response="01110000000" foes="01110000000" cont="0"/>
        <request index="4"  response="11010000100" foes="11010000100" cont="1"/>
        <request index="5"  response="11000000100" foes="11001000100" cont="1"/>
        <request index="6"  response="11000100100" foes="11000100100" cont="1"/>
        <request index="7"  response="10100011100" foes="10100011100" cont="1"/>
        <request index="8"  response="00000000000" foes="00010001111" cont="0"/>
        <request index="9"  response="00000000000" foes="00001111100" cont="0"/>
        <request index="10" response="00000000000" foes="00011110011" cont="0"/>
    </junction>
    <junction id="e3" type="priority" x="600.00" y="375.00" incLanes="e4_e3_0 e4_e3_1 e2_e3_0 e2_e3_1 :e3_w1_0 :e3_w2_0 :e3_w0_0" intLanes=":e3_4_0 :e3_1_0 :e3_2_0 :e3_5_0 :e3_c0_0 :e3_c1_0 :e3_c2_0" shape="594.75,385.75 605.25,385.75 605.25,366.25 594.75,366.25 594.40,369.02 593.97,370.14 593.37,371.09 592.59,371.87 591.64,372.47 590.52,372.90 589.22,373.16 587.75,373.25 587.75,378.75 590.52,379.10 591.64,379.53 592.59,380.13 593.37,380.91 593.97,381.86 594.40,382.98 594.66,384.28" radius="7.00">
        <request index="0" response="1000000" foes="1011000" cont="1"/>
        <request index="1" response="0000000" foes="0111000" cont="0"/>
        <request index="2" response="0000000" foes="0110000" cont="0"/>
        <request index="3" response="1000011" foes="1100011" cont="1"/>
        <request index="4" response="0000111" foes="0000111" cont="0"/>
        <request index="5" response="0001110" foes="0001110" cont="0"/>
        <request index="6" response="0000000" foes="0001001" cont="0"/>
    </junction>
    <junction id="e4" type="priority" x="600.00" y="500.00" incLanes="e3_e4_0 e3_e4_1 d4_e4_0 d4_e4_1 :e4_w1_0" intLanes=":e4_0_0 :e4_1_0 :e4_c0_0" shape="605.25,494.75 594.75,494.75 594.75,505.25 596.95,505.12 598.90,504.73 600.58,504.08 602.01,503.18 603.18,502.01 604.08,500.58 604.73,498.90 605.12,496.95" radius="7.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>

    <junction id=":a1_4_0" type="internal" x="-0.88" y="130.45" incLanes=":a1_1_0 a0_a1_1" intLanes=":a1_2_0 :a1_3_0 :a1_c0_0 :a1_c1_0"/>
    <junction id=":a1_5_0" type="internal" x="8.25" y="124.42" incLanes=":a1_2_0" intLanes=":a1_1_0 :a1_c1_0 :a1_c2_0"/>
    <junction id=":a2_8_0" type="internal" x="-0.90" y="258.26" incLanes=":a2_1_0 a1_a2_1" intLanes=":a2_4_0 :a2_7_0 :a2_c0_0 :a2_c1_0"/>
    <junction id=":a2_9_0" type="internal" x="3.13" y="261.50" incLanes=":a2_2_0" intLanes=":a2_2_1 :a2_7_0 :a2_c0_0 :a2_c1_0"/>
    <junction id=":a2_9_1" type="internal" x="2.10" y="261.50" incLanes=":a2_2_1" intLanes=":a2_2_0 :a2_7_0 :a2_c0_0 :a2_c1_0"/>
    <junction id=":a2_10_0" type="internal" x="-1.22" y="238.50" incLanes=":a2_4_0" intLanes=":a2_0_0 :a2_1_0 :a2_7_0 :a2_c1_0 :a2_c2_0"/>
    <junction id=":a2_11_0" type="internal" x="6.45" y="241.82" incLanes=":a2_5_0" intLanes=":a2_c1_0 :a2_c2_0"/>
    <junction id=":a2_11_1" type="internal" x="6.45" y="244.36" incLanes=":a2_5_1" intLanes=":a2_c1_0 :a2_c2_0"/>
    <junction id=":b0_4_0" type="internal" x="150.58" y="8.25" incLanes=":b0_0_0" intLanes=":b0_3_0 :b0_c0_0 :b0_c1_0"/>
    <junction id=":b0_5_0" type="internal" x="144.55" y="-0.88" incLanes=":b0_3_0 c0_b0_1" intLanes=":b0_0_0 :b0_1_0 :b0_c0_0 :b0_c2_0"/>
    <junction id=":b1_4_0" type="internal" x="156.75" y="124.43" incLanes=":b1_0_0" intLanes=":b1_2_0 :b1_c0_0 :b1_c1_0"/>
    <junction id=":b2_13_0" type="internal" x="151.63" y="261.50" incLanes=":b2_0_0" intLanes=":b2_2_0 :b2_7_0 :b2_12_0 :b2_c0_0 :b2_c1_0"/>
    <junction id=":b2_14_0" type="internal" x="153.58" y="256.57" incLanes=":b2_2_0 c2_b2_1" intLanes=":b2_0_0 :b2_1_0 :b2_7_0 :b2_12_0 :b2_c0_0 :b2_c1_0"/>
    <junction id=":b2_15_0" type="internal" x="154.95" y="241.82" incLanes=":b2_5_0" intLanes=":b2_9_0 :b2_9_1 :b2_9_2 :b2_c1_0 :b2_c2_0"/>
    <junction id=":b2_15_1" type="internal" x="154.95" y="244.40" incLanes=":b2_5_1" intLanes=":b2_9_0 :b2_9_1 :b2_9_2 :b2_c1_0 :b2_c2_0"/>
    <junction id=":b2_16_0" type="internal" x="147.05" y="249.14" incLanes=":b2_8_0" intLanes=":b2_1_0 :b2_3_0 :b2_3_1 :b2_9_0 :b2_9_1 :b2_9_2 :b2_12_0 :b2_c2_0 :b2_c3_0"/>
    <junction id=":b2_17_0" type="internal" x="145.25" y="249.15" incLanes=":b2_12_0 c2_b2_1 c2_b2_2 c2_b2_3" intLanes=":b2_0_0 :b2_1_0 :b2_2_0 :b2_3_0 :b2_3_1 :b2_7_0 :b2_8_0 :b2_c0_0 :b2_c3_0"/>
    <junction id=":b3_4_0" type="internal" x="150.57" y="381.75" incLanes=":b3_0_0" intLanes=":b3_2_0 :b3_c0_0 :b3_c1_0"/>
    <junction id=":c0_6_0" type="internal" x="288.50" y="2.20" incLanes=":c0_0_0" intLanes=":c0_3_0 :c0_c0_0 :c0_c2_0"/>
    <junction id=":c0_7_0" type="internal" x="311.50" y="-1.16" incLanes=":c0_1_0" intLanes=":c0_3_0 :c0_4_0 :c0_5_0 :c0_c0_0 :c0_c1_0"/>
    <junction id=":c0_8_0" type="internal" x="305.45" y="8.25" incLanes=":c0_2_0" intLanes=":c0_c0_0 :c0_c1_0"/>
    <junction id=":c0_9_0" type="internal" x="290.82" y="-0.89" incLanes=":c0_5_0 d0_c0_1" intLanes=":c0_1_0 :c0_3_0 :c0_c0_0 :c0_c2_0"/>
    <junction id=":c1_9_0" type="internal" x="299.13" y="131.04" incLanes=":c1_2_0 c0_c1_1 c0_c1_2" intLanes=":c1_3_0 :c1_4_0 :c1_4_1 :c1_7_0 :c1_8_0 :c1_c0_0 :c1_c1_0"/>
    <junction id=":c1_10_0" type="internal" x="311.50" y="124.42" incLanes=":c1_3_0" intLanes=":c1_2_0 :c1_7_0 :c1_c1_0 :c1_c2_0"/>
    <junction id=":c1_11_0" type="internal" x="294.56" y="118.25" incLanes=":c1_6_0" intLanes=":c1_0_0 :c1_0_1 :c1_c2_0 :c1_c3_0"/>
    <junction id=":c1_12_0" type="internal" x="300.35" y="129.75" incLanes=":c1_8_0" intLanes=":c1_0_0 :c1_0_1 :c1_2_0 :c1_4_0 :c1_4_1 :c1_c0_0 :c1_c3_0"/>
    <junction id=":c2_22_0" type="internal" x="290.30" y="258.18" incLanes=":c2_0_0" intLanes=":c2_6_0 :c2_8_0 :c2_8_1 :c2_15_0 :c2_c0_0 :c2_c3_0"/>
    <junction id=":c2_22_1" type="internal" x="290.30" y="255.64" incLanes=":c2_0_1" intLanes=":c2_6_0 :c2_8_0 :c2_8_1 :c2_15_0 :c2_c0_0 :c2_c3_0"/>
    <junction id=":c2_23_0" type="internal" x="299.11" y="259.77" incLanes=":c2_4_0 c1_c2_1 c1_c2_2" intLanes=":c2_6_0 :c2_8_0 :c2_8_1 :c2_10_0 :c2_11_0 :c2_11_1 :c2_13_0 :c2_13_1 :c2_17_0 :c2_19_0 :c2_19_1 :c2_21_0 :c2_c0_0 :c2_c1_0"/>
    <junction id=":c2_24_0" type="internal" x="306.38" y="261.50" incLanes=":c2_5_0" intLanes=":c2_7_0 :c2_13_0 :c2_13_1 :c2_21_0 :c2_c0_0 :c2_c1_0"/>
    <junction id=":c2_25_0" type="internal" x="308.41" y="256.57" incLanes=":c2_7_0 d2_c2_1" intLanes=":c2_5_0 :c2_6_0 :c2_13_0 :c2_13_1 :c2_21_0 :c2_c0_0 :c2_c1_0"/>
    <junction id=":c2_26_0" type="internal" x="309.09" y="250.89" incLanes=":c2_10_0 b2_c2_1 b2_c2_2 b2_c2_3" intLanes=":c2_2_0 :c2_2_1 :c2_4_0 :c2_13_0 :c2_13_1 :c2_15_0 :c2_16_0 :c2_17_0 :c2_18_0 :c2_19_0 :c2_19_1 :c2_c1_0 :c2_c2_0"/>
    <junction id=":c2_27_0" type="internal" x="309.70" y="241.82" incLanes=":c2_11_0" intLanes=":c2_4_0 :c2_17_0 :c2_19_0 :c2_19_1 :c2_c1_0 :c2_c2_0"/>
    <junction id=":c2_27_1" type="internal" x="309.70" y="244.36" incLanes=":c2_11_1" intLanes=":c2_4_0 :c2_17_0 :c2_19_0 :c2_19_1 :c2_c1_0 :c2_c2_0"/>
    <junction id=":c2_28_0" type="internal" x="300.89" y="240.23" incLanes=":c2_15_0 c3_c2_1 c3_c2_2" intLanes=":c2_0_0 :c2_0_1 :c2_2_0 :c2_2_1 :c2_6_0 :c2_8_0 :c2_8_1 :c2_10_0 :c2_17_0 :c2_19_0 :c2_19_1 :c2_21_0 :c2_c2_0 :c2_c3_0"/>
    <junction id=":c2_29_0" type="internal" x="293.62" y="238.50" incLanes=":c2_16_0" intLanes=":c2_2_0 :c2_2_1 :c2_10_0 :c2_18_0 :c2_c2_0 :c2_c3_0"/>
    <junction id=":c2_30_0" type="internal" x="291.59" y="243.43" incLanes=":c2_18_0 b2_c2_1" intLanes=":c2_2_0 :c2_2_1 :c2_10_0 :c2_16_0 :c2_17_0 :c2_c2_0 :c2_c3_0"/>
    <junction id=":c2_31_0" type="internal" x="290.91" y="249.11" incLanes=":c2_21_0 d2_c2_1 d2_c2_2 d2_c2_3" intLanes=":c2_2_0 :c2_2_1 :c2_4_0 :c2_5_0 :c2_6_0 :c2_7_0 :c2_8_0 :c2_8_1 :c2_13_0 :c2_13_1 :c2_15_0 :c2_c0_0 :c2_c3_0"/>
    <junction id=":c3_9_0" type="internal" x="288.50" y="375.58" incLanes=":c3_0_0" intLanes=":c3_4_0 :c3_8_0 :c3_c0_0 :c3_c3_0"/>
    <junction id=":c3_10_0" type="internal" x="305.44" y="381.75" incLanes=":c3_3_0" intLanes=":c3_6_0 :c3_6_1 :c3_c0_0 :c3_c1_0"/>
    <junction id=":c3_11_0" type="internal" x="299.65" y="370.25" incLanes=":c3_5_0" intLanes=":c3_1_0 :c3_1_1 :c3_6_0 :c3_6_1 :c3_8_0 :c3_c1_0 :c3_c2_0"/>
    <junction id=":c3_12_0" type="internal" x="300.87" y="368.96" incLanes=":c3_8_0 c4_c3_1 c4_c3_2" intLanes=":c3_0_0 :c3_1_0 :c3_1_1 :c3_4_0 :c3_5_0 :c3_c2_0 :c3_c3_0"/>
    <junction id=":c4_6_0" type="internal" x="309.18" y="500.89" incLanes=":c4_1_0 b4_c4_1" intLanes=":c4_3_0 :c4_5_0 :c4_c0_0 :c4_c1_0"/>
    <junction id=":c4_7_0" type="internal" x="311.50" y="497.80" incLanes=":c4_2_0" intLanes=":c4_5_0 :c4_c0_0 :c4_c1_0"/>
    <junction id=":c4_8_0" type="internal" x="288.50" y="501.16" incLanes=":c4_3_0" intLanes=":c4_0_0 :c4_1_0 :c4_5_0 :c4_c1_0 :c4_c2_0"/>
    <junction id=":c4_9_0" type="internal" x="294.55" y="491.75" incLanes=":c4_4_0" intLanes=":c4_c1_0 :c4_c2_0"/>
    <junction id=":d1_4_0" type="internal" x="449.43" y="118.25" incLanes=":d1_2_0" intLanes=":d1_0_0 :d1_c0_0 :d1_c1_0"/>
    <junction id=":d2_13_0" type="internal" x="445.05" y="258.18" incLanes=":d2_0_0" intLanes=":d2_4_0 :d2_4_1 :d2_4_2 :d2_c0_0 :d2_c3_0"/>
    <junction id=":d2_13_1" type="internal" x="445.05" y="255.60" incLanes=":d2_0_1" intLanes=":d2_4_0 :d2_4_1 :d2_4_2 :d2_c0_0 :d2_c3_0"/>
    <junction id=":d2_14_0" type="internal" x="452.95" y="250.86" incLanes=":d2_3_0" intLanes=":d2_4_0 :d2_4_1 :d2_4_2 :d2_7_0 :d2_9_0 :d2_11_0 :d2_11_1 :d2_c0_0 :d2_c1_0"/>
    <junction id=":d2_15_0" type="internal" x="454.75" y="250.85" incLanes=":d2_7_0 c2_d2_1 c2_d2_2 c2_d2_3" intLanes=":d2_2_0 :d2_3_0 :d2_8_0 :d2_9_0 :d2_10_0 :d2_11_0 :d2_11_1 :d2_c1_0 :d2_c2_0"/>
    <junction id=":d2_16_0" type="internal" x="448.37" y="238.50" incLanes=":d2_8_0" intLanes=":d2_2_0 :d2_7_0 :d2_10_0 :d2_c2_0 :d2_c3_0"/>
    <junction id=":d2_17_0" type="internal" x="446.42" y="243.43" incLanes=":d2_10_0 c2_d2_1" intLanes=":d2_2_0 :d2_7_0 :d2_8_0 :d2_9_0 :d2_c2_0 :d2_c3_0"/>
    <junction id=":d3_4_0" type="internal" x="443.25" y="375.57" incLanes=":d3_0_0" intLanes=":d3_2_0 :d3_c0_0 :d3_c1_0"/>
    <junction id=":d4_4_0" type="internal" x="455.45" y="500.88" incLanes=":d4_1_0 c4_d4_1" intLanes=":d4_2_0 :d4_3_0 :d4_c0_0 :d4_c1_0"/>
    <junction id=":d4_5_0" type="internal" x="449.42" y="491.75" incLanes=":d4_2_0" intLanes=":d4_1_0 :d4_c1_0 :d4_c2_0"/>
    <junction id=":e2_8_0" type="internal" x="593.55" y="258.18" incLanes=":e2_0_0" intLanes=":e2_c0_0 :e2_c2_0"/>
    <junction id=":e2_8_1" type="internal" x="593.55" y="255.64" incLanes=":e2_0_1" intLanes=":e2_c0_0 :e2_c2_0"/>
    <junction id=":e2_9_0" type="internal" x="600.90" y="241.74" incLanes=":e2_4_0 e3_e2_1" intLanes=":e2_2_0 :e2_7_0 :e2_c1_0 :e2_c2_0"/>
    <junction id=":e2_10_0" type="internal" x="596.87" y="238.50" incLanes=":e2_5_0" intLanes=":e2_2_0 :e2_5_1 :e2_c1_0 :e2_c2_0"/>
    <junction id=":e2_10_1" type="internal" x="597.90" y="238.50" incLanes=":e2_5_1" intLanes=":e2_2_0 :e2_5_0 :e2_c1_0 :e2_c2_0"/>
    <junction id=":e2_11_0" type="internal" x="601.22" y="261.50" incLanes=":e2_7_0" intLanes=":e2_2_0 :e2_3_0 :e2_4_0 :e2_c0_0 :e2_c2_0"/>
    <junction id=":e3_4_0" type="internal" x="591.75" y="375.58" incLanes=":e3_0_0" intLanes=":e3_3_0 :e3_c0_0 :e3_c2_0"/>
    <junction id=":e3_5_0" type="internal" x="600.88" y="369.55" incLanes=":e3_3_0 e4_e3_1" intLanes=":e3_0_0 :e3_1_0 :e3_c1_0 :e3_c2_0"/>

    <connection from="a0_a1" to="a1_b1" fromLane="1" toLane="1" via=":a1_2_0" dir="r" state="m"/>
    <connection from="a0_a1" to="a1_a2" fromLane="1" toLane="1" via=":a1_3_0" dir="s" state="M"/>
    <connection from="a0_b0" to="b0_c0" fromLane="1" toLane="1" via=":b0_2_0" dir="s" state="M"/>
    <connection from="a0_b0" to="b0_b1" fromLane="1" toLane="1" via=":b0_3_0" dir="l" state="m"/>
    <connection from="a1_a0" to="a0_b0" fromLane="1" toLane="1" via=":a0_0_0" dir="l" state="M"/>
    <connection from="a1_a2" to="a2_b2" fromLane="1" toLane="1" via=":a2_5_0" tl="a2" linkIndex="5" dir="r" state="o"/>
    <connection from="a1_a2" to="a2_b2" fromLane="1" toLane="2" via=":a2_5_1" tl="a2" linkIndex="6" dir="r" state="o"/>
    <connection from="a1_a2" to="a2_a3" fromLane="1" toLane="1" via=":a2_7_0" tl="a2" linkIndex="7" dir="s" state="o"/>
    <connection from="a1_b1" to="b1_c1" fromLane="1" toLane="1" via=":b1_2_0" tl="b1" linkIndex="2" dir="s" state="o"/>
    <connection from="a1_b1" to="b1_b2" fromLane="1" toLane="1" via=":b1_3_0" tl="b1" linkIndex="3" dir="l" state="O"/>
    <connection from="a2_a1" to="a1_a0" fromLane="1" toLane="1" via=":a1_0_0" dir="s" state="M"/>
    <connection from="a2_a1" to="a1_b1" fromLane="1" toLane="1" via=":a1_1_0" dir="l" state="m"/>
    <connection from="a2_a3" to="a3_a4" fromLane="1" toLane="1" via=":a3_3_0" dir="s" state="M"/>
    <connection from="a2_b2" to="b2_c2" fromLane="1" toLane="1" via=":b2_9_0" tl="b2" linkIndex="9" dir="s" state="o"/>
    <connection from="a2_b2" to="b2_c2" fromLane="2" toLane="2" via=":b2_9_1" tl="b2" linkIndex="10" dir="s" state="o"/>
    <connection from="a2_b2" to="b2_c2" fromLane="3" toLane="3" via=":b2_9_2" tl="b2" linkIndex="11" dir="s" state="o"/>
    <connection from="a2_b2" to="b2_b3" fromLane="3" toLane="1" via=":b2_12_0" tl="b2" linkIndex="12" dir="l" state="o"/>
    <connection from="a3_a2" to="a2_a1" fromLane="1" toLane="1" via=":a2_0_0" tl="a2" linkIndex="0" dir="s" state="o"/>
    <connection from="a3_a2" to="a2_b2" fromLane="1" toLane="3" via=":a2_1_0" tl="a2" linkIndex="1" dir="l" state="o"/>
    <connection from="a3_a4" to="a4_b4" fromLane="1" toLane="1" via=":a4_1_0" dir="r" state="m"/>
    <connection from="a4_a3" to="a3_a2" fromLane="1" toLane="1" via=":a3_0_0" dir="s" state="M"/>
    <connection from="a4_b4" to="b4_c4" fromLane="1" toLane="1" via=":b4_3_0" dir="s" state="M"/>
    <connection from="b0_a0" to="a0_a1" fromLane="1" toLane="1" via=":a0_1_0" dir="r" state="m"/>
    <connection from="b0_b1" to="b1_c1" fromLane="1" toLane="1" via=":b1_0_0" tl="b1" linkIndex="0" dir="r" state="o"/>
    <connection from="b0_b1" to="b1_b2" fromLane="1" toLane="1" via=":b1_1_0" tl="b1" linkIndex="1" dir="s" state="o"/>
    <connection from="b0_c0" to="c0_d0" fromLane="1" toLane="1" via=":c0_4_0" tl="c0" linkIndex="4" dir="s" state="o"/>
    <connection from="b0_c0" to="c0_c1" fromLane="1" toLane="2" via=":c0_5_0" tl="c0" linkIndex="5" dir="l" state="o"/>
    <connection from="b1_b2" to="b2_c2" fromLane="1" toLane="1" via=":b2_5_0" tl="b2" linkIndex="5" dir="r" state="o"/>
    <connection from="b1_b2" to="b2_c2" fromLane="1" toLane="2" via=":b2_5_1" tl="b2" linkIndex="6" dir="r" state="o"/>
    <connection from="b1_b2" to="b2_b3" fromLane="1" toLane="1" via=":b2_7_0" tl="b2" linkIndex="7" dir="s" state="o"/>
    <connection from="b1_b2" to="b2_a2" fromLane="1" toLane="3" via=":b2_8_0" tl="b2" linkIndex="8" dir="l" state="o"/>
    <connection from="b1_c1" to="c1_c0" fromLane="1" toLane="1" via=":c1_6_0" tl="c1" linkIndex="6" dir="r" state="o"/>
    <connection from="b1_c1" to="c1_d1" fromLane="1" toLane="1" via=":c1_7_0" tl="c1" linkIndex="7" dir="s" state="o"/>
    <connection from="b1_c1" to="c1_c2" fromLane="1" toLane="2" via=":c1_8_0" tl="c1" linkIndex="8" dir="l" state="o"/>
    <connection from="b2_a2" to="a2_a3" fromLane="1" toLane="1" via=":a2_2_0" tl="a2" linkIndex="2" dir="r" state="o"/>
    <connection from="b2_a2" to="a2_a3" fromLane="2" toLane="1" via=":a2_2_1" tl="a2" linkIndex="3" dir="r" state="o"/>
    <connection from="b2_a2" to="a2_a1" fromLane="3" toLane="1" via=":a2_4_0" tl="a2" linkIndex="4" dir="l" state="o"/>
    <connection from="b2_b3" to="b3_b4" fromLane="1" toLane="1" via=":b3_2_0" dir="s" state="m"/>
    <connection from="b2_b3" to="b3_a3" fromLane="1" toLane="1" via=":b3_3_0" dir="l" state="m"/>
    <connection from="b2_c2" to="c2_c1" fromLane="1" toLane="1" via=":c2_16_0" tl="c2" linkIndex="16" dir="r" state="o"/>
    <connection from="b2_c2" to="c2_d2" fromLane="1" toLane="1" via=":c2_17_0" tl="c2" linkIndex="17" dir="s" state="o"/>
    <connection from="b2_c2" to="c2_c1" fromLane="2" toLane="1" via=":c2_18_0" tl="c2" linkIndex="18" dir="r" state="o"/>
    <connection from="b2_c2" to="c2_d2" fromLane="2" toLane="2" via=":c2_19_0" tl="c2" linkIndex="19" dir="s" state="o"/>
    <connection from="b2_c2" to="c2_d2" fromLane="3" toLane="3" via=":c2_19_1" tl="c2" linkIndex="20" dir="s" state="o"/>
    <connection from="b2_c2" to="c2_c3" fromLane="3" toLane="2" via=":c2_21_0" tl="c2" linkIndex="21" dir="l" state="o"/>
    <connection from="b3_a3" to="a3_a4" fromLane="1" toLane="1" via=":a3_1_0" dir="r" state="m"/>
    <connection from="b3_a3" to="a3_a2" fromLane="1" toLane="1" via=":a3_2_0" dir="l" state="m"/>
    <connection from="b3_b4" to="b4_c4" fromLane="1" toLane="1" via=":b4_1_0" dir="r" state="m"/>
    <connection from="b3_b4" to="b4_a4" fromLane="1" toLane="1" via=":b4_2_0" dir="l" state="m"/>
    <connection from="b4_a4" to="a4_a3" fromLane="1" toLane="1" via=":a4_0_0" dir="l" state="M"/>
    <connection from="b4_c4" to="c4_c3" fromLane="1" toLane="1" via=":c4_4_0" tl="c4" linkIndex="4" dir="r" state="o"/>
    <connection from="b4_c4" to="c4_d4" fromLane="1" toLane="1" via=":c4_5_0" tl="c4" linkIndex="5" dir="s" state="o"/>
    <connection from="c0_b0" to="b0_b1" fromLane="1" toLane="1" via=":b0_0_0" dir="r" state="m"/>
    <connection from="c0_b0" to="b0_a0" fromLane="1" toLane="1" via=":b0_1_0" dir="s" state="M"/>
    <connection from="c0_c1" to="c1_d1" fromLane="1" toLane="1" via=":c1_3_0" tl="c1" linkIndex="3" dir="r" state="o"/>
    <connection from="c0_c1" to="c1_c2" fromLane="1" toLane="1" via=":c1_4_0" tl="c1" linkIndex="4" dir="s" state="o"/>
    <connection from="c0_c1" to="c1_c2" fromLane="2" toLane="2" via=":c1_4_1" tl="c1" linkIndex="5" dir="s" state="o"/>
    <connection from="c0_d0" to="d0_e0" fromLane="1" toLane="1" via=":d0_3_0" dir="s" state="M"/>
    <connection from="c1_c0" to="c0_b0" fromLane="1" toLane="1" via=":c0_0_0" tl="c0" linkIndex="0" dir="r" state="o"/>
    <connection from="c1_c0" to="c0_d0" fromLane="2" toLane="1" via=":c0_1_0" tl="c0" linkIndex="1" dir="l" state="o"/>
    <connection from="c1_c2" to="c2_d2" fromLane="1" toLane="1" via=":c2_11_0" tl="c2" linkIndex="11" dir="r" state="o"/>
    <connection from="c1_c2" to="c2_d2" fromLane="1" toLane="2" via=":c2_11_1" tl="c2" linkIndex="12" dir="r" state="o"/>
    <connection from="c1_c2" to="c2_c3" fromLane="1" toLane="1" via=":c2_13_0" tl="c2" linkIndex="13" dir="s" state="o"/>
    <connection from="c1_c2" to="c2_c3" fromLane="2" toLane="2" via=":c2_13_1" tl="c2" linkIndex="14" dir="s" state="o"/>
    <connection from="c1_c2" to="c2_b2" fromLane="2" toLane="3" via=":c2_15_0" tl="c2" linkIndex="15" dir="l" state="o"/>
    <connection from="c1_d1" to="d1_d0" fromLane="1" toLane="1" via=":d1_2_0" dir="r" state="m"/>
    <connection from="c1_d1" to="d1_e1" fromLane="1" toLane="1" via=":d1_3_0" dir="s" state="M"/>
    <connection from="c2_b2" to="b2_b3" fromLane="1" toLane="1" via=":b2_0_0" tl="b2" linkIndex="0" dir="r" state="o"/>
    <connection from="c2_b2" to="b2_a2" fromLane="1" toLane="1" via=":b2_1_0" tl="b2" linkIndex="1" dir="s" state="o"/>
    <connection from="c2_b2" to="b2_b3" fromLane="2" toLane="1" via=":b2_2_0" tl="b2" linkIndex="2" dir="r" state="o"/>
    <connection from="c2_b2" to="b2_a2" fromLane="2" toLane="2" via=":b2_3_0" tl="b2" linkIndex="3" dir="s" state="o"/>
    <connection from="c2_b2" to="b2_a2" fromLane="3" toLane="3" via=":b2_3_1" tl="b2" linkIndex="4" dir="s" state="o"/>
    <connection from="c2_c1" to="c1_c0" fromLane="1" toLane="1" via=":c1_0_0" tl="c1" linkIndex="0" dir="s" state="o"/>
    <connection from="c2_c1" to="c1_c0" fromLane="2" toLane="2" via=":c1_0_1" tl="c1" linkIndex="1" dir="s" state="o"/>
    <connection from="c2_c1" to="c1_d1" fromLane="2" toLane="1" via=":c1_2_0" tl="c1" linkIndex="2" dir="l" state="o"/>
    <connection from="c2_c3" to="c3_c4" fromLane="1" toLane="1" via=":c3_6_0" tl="c3" linkIndex="6" dir="s" state="o"/>
    <connection from="c2_c3" to="c3_c4" fromLane="2" toLane="2" via=":c3_6_1" tl="c3" linkIndex="7" dir="s" state="o"/>
    <connection from="c2_c3" to="c3_b3" fromLane="2" toLane="1" via=":c3_8_0" tl="c3" linkIndex="8" dir="l" state="o"/>
    <connection from="c2_d2" to="d2_d1" fromLane="1" toLane="1" via=":d2_8_0" tl="d2" linkIndex="8" dir="r" state="o"/>
    <connection from="c2_d2" to="d2_e2" fromLane="1" toLane="1" via=":d2_9_0" tl="d2" linkIndex="9" dir="s" state="o"/>
    <connection from="c2_d2" to="d2_d1" fromLane="2" toLane="1" via=":d2_10_0" tl="d2" linkIndex="10" dir="r" state="o"/>
    <connection from="c2_d2" to="d2_e2" fromLane="2" toLane="2" via=":d2_11_0" tl="d2" linkIndex="11" dir="s" state="o"/>
    <connection from="c2_d2" to="d2_e2" fromLane="3" toLane="3" via=":d2_11_1" tl="d2" linkIndex="12" dir="s" state="o"/>
    <connection from="c3_b3" to="b3_b4" fromLane="1" toLane="1" via=":b3_0_0" dir="r" state="m"/>
    <connection from="c3_b3" to="b3_a3" fromLane="1" toLane="1" via=":b3_1_0" dir="s" state="M"/>
    <connection from="c3_c2" to="c2_b2" fromLane="1" toLane="1" via=":c2_0_0" tl="c2" linkIndex="0" dir="r" state="o"/>
    <connection from="c3_c2" to="c2_b2" fromLane="1" toLane="2" via=":c2_0_1" tl="c2" linkIndex="1" dir="r" state="o"/>
    <connection from="c3_c2" to="c2_c1" fromLane="1" toLane="1" via=":c2_2_0" tl="c2" linkIndex="2" dir="s" state="o"/>
    <connection from="c3_c2" to="c2_c1" fromLane="2" toLane="2" via=":c2_2_1" tl="c2" linkIndex="3" dir="s" state="o"/>
    <connection from="c3_c2" to="c2_d2" fromLane="2" toLane="3" via=":c2_4_0" tl="c2" linkIndex="4" dir="l" state="o"/>
    <connection from="c3_c4" to="c4_d4" fromLane="1" toLane="1" via=":c4_2_0" tl="c4" linkIndex="2" dir="r" state="o"/>
    <connection from="c3_c4" to="c4_b4" fromLane="2" toLane="1" via=":c4_3_0" tl="c4" linkIndex="3" dir="l" state="o"/>
    <connection from="c4_b4" to="b4_a4" fromLane="1" toLane="1" via=":b4_0_0" dir="s" state="M"/>
    <connection from="c4_c3" to="c3_b3" fromLane="1" toLane="1" via=":c3_0_0" tl="c3" linkIndex="0" dir="r" state="o"/>
    <connection from="c4_c3" to="c3_c2" fromLane="1" toLane="1" via=":c3_1_0" tl="c3" linkIndex="1" dir="s" state="o"/>
    <connection from="c4_c3" to="c3_c2" fromLane="2" toLane="2" via=":c3_1_1" tl="c3" linkIndex="2" dir="s" state="o"/>
    <connection from="c4_d4" to="d4_d3" fromLane="1" toLane="1" via=":d4_2_0" dir="r" state="m"/>
    <connection from="c4_d4" to="d4_e4" fromLane="1" toLane="1" via=":d4_3_0" dir="s" state="M"/>
    <connection from="d0_c0" to="c0_c1" fromLane="1" toLane="1" via=":c0_2_0" tl="c0" linkIndex="2" dir="r" state="o"/>
    <connection from="d0_c0" to="c0_b0" fromLane="1" toLane="1" via=":c0_3_0" tl="c0" linkIndex="3" dir="s" state="o"/>
    <connection from="d0_e0" to="e0_e1" fromLane="1" toLane="1" via=":e0_1_0" dir="l" state="m"/>
    <connection from="d1_d0" to="d0_c0" fromLane="1" toLane="1" via=":d0_0_0" dir="r" state="m"/>
    <connection from="d1_d0" to="d0_e0" fromLane="1" toLane="1" via=":d0_1_0" dir="l" state="m"/>
    <connection from="d1_e1" to="e1_e0" fromLane="1" toLane="1" via=":e1_2_0" dir="r" state="m"/>
    <connection from="d1_e1" to="e1_e2" fromLane="1" toLane="1" via=":e1_3_0" dir="l" state="m"/>
    <connection from="d2_c2" to="c2_c3" fromLane="1" toLane="1" via=":c2_5_0" tl="c2" linkIndex="5" dir="r" state="o"/>
    <connection from="d2_c2" to="c2_b2" fromLane="1" toLane="1" via=":c2_6_0" tl="c2" linkIndex="6" dir="s" state="o"/>
    <connection from="d2_c2" to="c2_c3" fromLane="2" toLane="1" via=":c2_7_0" tl="c2" linkIndex="7" dir="r" state="o"/>
    <connection from="d2_c2" to="c2_b2" fromLane="2" toLane="2" via=":c2_8_0" tl="c2" linkIndex="8" dir="s" state="o"/>
    <connection from="d2_c2" to="c2_b2" fromLane="3" toLane="3" via=":c2_8_1" tl="c2" linkIndex="9" dir="s" state="o"/>
    <connection from="d2_c2" to="c2_c1" fromLane="3" toLane="2" via=":c2_10_0" tl="c2" linkIndex="10" dir="l" state="o"/>
    <connection from="d2_d1" to="d1_d0" fromLane="1" toLane="1" via=":d1_0_0" dir="s" state="m"/>
    <connection from="d2_d1" to="d1_e1" fromLane="1" toLane="1" via=":d1_1_0" dir="l" state="m"/>
    <connection from="d2_e2" to="e2_e1" fromLane="1" toLane="1" via=":e2_5_0" tl="e2" linkIndex="5" dir="r" state="o"/>
    <connection from="d2_e2" to="e2_e1" fromLane="2" toLane="1" via=":e2_5_1" tl="e2" linkIndex="6" dir="r" state="o"/>
    <connection from="d2_e2" to="e2_e3" fromLane="3" toLane="1" via=":e2_7_0" tl="e2" linkIndex="7" dir="l" state="o"/>
    <connection from="d3_c3" to="c3_c4" fromLane="1" toLane="1" via=":c3_3_0" tl="c3" linkIndex="3" dir="r" state="o"/>
    <connection from="d3_c3" to="c3_b3" fromLane="1" toLane="1" via=":c3_4_0" tl="c3" linkIndex="4" dir="s" state="o"/>
    <connection from="d3_c3" to="c3_c2" fromLane="1" toLane="2" via=":c3_5_0" tl="c3" linkIndex="5" dir="l" state="o"/>
    <connection from="d3_d2" to="d2_c2" fromLane="1" toLane="1" via=":d2_0_0" tl="d2" linkIndex="0" dir="r" state="o"/>
    <connection from="d3_d2" to="d2_c2" fromLane="1" toLane="2" via=":d2_0_1" tl="d2" linkIndex="1" dir="r" state="o"/>
    <connection from="d3_d2" to="d2_d1" fromLane="1" toLane="1" via=":d2_2_0" tl="d2" linkIndex="2" dir="s" state="o"/>
    <connection from="d3_d2" to="d2_e2" fromLane="1" toLane="3" via=":d2_3_0" tl="d2" linkIndex="3" dir="l" state="o"/>
    <connection from="d4_c4" to="c4_b4" fromLane="1" toLane="1" via=":c4_0_0" tl="c4" linkIndex="0" dir="s" state="o"/>
    <connection from="d4_c4" to="c4_c3" fromLane="1" toLane="2" via=":c4_1_0" tl="c4" linkIndex="1" dir="l" state="o"/>
    <connection from="d4_d3" to="d3_c3" fromLane="1" toLane="1" via=":d3_0_0" tl="d3" linkIndex="0" dir="r" state="o"/>
    <connection from="d4_d3" to="d3_d2" fromLane="1" toLane="1" via=":d3_1_0" tl="d3" linkIndex="1" dir="s" state="o"/>
    <connection from="d4_e4" to="e4_e3" fromLane="1" toLane="1" via=":e4_1_0" dir="r" state="m"/>
    <connection from="e0_d0" to="d0_c0" fromLane="1" toLane="1" via=":d0_2_0" dir="s" state="M"/>
    <connection from="e0_e1" to="e1_e2" fromLane="1" toLane="1" via=":e1_1_0" dir="s" state="M"/>
    <connection from="e1_e0" to="e0_d0" fromLane="1" toLane="1" via=":e0_0_0" dir="r" state="M"/>
    <connection from="e1_e2" to="e2_e3" fromLane="1" toLane="1" via=":e2_3_0" tl="e2" linkIndex="3" dir="s" state="o"/>
    <connection from="e1_e2" to="e2_d2" fromLane="1" toLane="3" via=":e2_4_0" tl="e2" linkIndex="4" dir="l" state="o"/>
    <connection from="e2_d2" to="d2_c2" fromLane="1" toLane="1" via=":d2_4_0" tl="d2" linkIndex="4" dir="s" state="o"/>
    <connection from="e2_d2" to="d2_c2" fromLane="2" toLane="2" via=":d2_4_1" tl="d2" linkIndex="5" dir="s" state="o"/>
    <connection from="e2_d2" to="d2_c2" fromLane="3" toLane="3" via=":d2_4_2" tl="d2" linkIndex="6" dir="s" state="o"/>
    <connection from="e2_d2" to="d2_d1" fromLane="3" toLane="1" via=":d2_7_0" tl="d2" linkIndex="7" dir="l" state="o"/>
    <connection from="e2_e1" to="e1_e0" fromLane="1" toLane="1" via=":e1_0_0" dir="s" state="M"/>
    <connection from="e2_e3" to="e3_e4" fromLane="1" toLane="1" via=":e3_2_0" dir="s" state="M"/>
    <connection from="e2_e3" to="e3_d3" fromLane="1" toLane="1" via=":e3_3_0" dir="l" state="m"/>
    <connection from="e3_d3" to="d3_c3" fromLane="1" toLane="1" via=":d3_2_0" tl="d3" linkIndex="2" dir="s" state="o"/>
    <connection from="e3_d3" to="d3_d2" fromLane="1" toLane="1" via=":d3_3_0" tl="d3" linkIndex="3" dir="l" state="O"/>
    <connection from="e3_e2" to="e2_d2" fromLane="1" toLane="1" via=":e2_0_0" tl="e2" linkIndex="0" dir="r" state="o"/>
    <connection from="e3_e2" to="e2_d2" fromLane="1" toLane="2" via=":e2_0_1" tl="e2" linkIndex="1" dir="r" state="o"/>
    <connection from="e3_e2" to="e2_e1" fromLane="1" toLane="1" via=":e2_2_0" tl="e2" linkIndex="2" dir="s" state="o"/>
    <connection from="e3_e4" to="e4_d4" fromLane="1" toLane="1" via=":e4_0_0" dir="l" state="M"/>
    <connection from="e4_d4" to="d4_c4" fromLane="1" toLane="1" via=":d4_0_0" dir="s" state="M"/>
    <connection from="e4_d4" to="d4_d3" fromLane="1" toLane="1" via=":d4_1_0" dir="l" state="m"/>
    <connection from="e4_e3" to="e3_d3" fromLane="1" toLane="1" via=":e3_0_0" dir="r" state="m"/>
    <connection from="e4_e3" to="e3_e2" fromLane="1" toLane="1" via=":e3_1_0" dir="s" state="M"/>

    <connection from=":a0_0" to="a0_b0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a0_1" to="a0_a1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":a1_0" to="a1_a0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":a1_1" to="a1_b1" fromLane="0" toLane="1" via=":a1_4_0" dir="l" state="m"/>
    <connection from=":a1_4" to="a1_b1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":a1_2" to="a1_b1" fromLane="0" toLane="1" via=":a1_5_0" dir="r" state="m"/>
    <connection from=":a1_5" to="a1_b1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":a1_3" to="a1_a2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":a2_0" to="a2_a1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":a2_1" to="a2_b2" fromLane="0" toLane="3" via=":a2_8_0" dir="l" state="m"/>
    <connection from=":a2_8" to="a2_b2" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":a2_2" to="a2_a3" fromLane="0" toLane="1" via=":a2_9_0" dir="r" state="m"/>
    <connection from=":a2_9" to="a2_a3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":a2_2" to="a2_a3" fromLane="1" toLane="1" via=":a2_9_1" dir="r" state="m"/>
    <connection from=":a2_9" to="a2_a3" fromLane="1" toLane="1" dir="r" state="m"/>
    <connection from=":a2_4" to="a2_a1" fromLane="0" toLane="1" via=":a2_10_0" dir="l" state="m"/>
    <connection from=":a2_10" to="a2_a1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":a2_5" to="a2_b2" fromLane="0" toLane="1" via=":a2_11_0" dir="r" state="m"/>
    <connection from=":a2_11" to="a2_b2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":a2_5" to="a2_b2" fromLane="1" toLane="2" via=":a2_11_1" dir="r" state="m"/>
    <connection from=":a2_11" to="a2_b2" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":a2_7" to="a2_a3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":a3_0" to="a3_a2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":a3_1" to="a3_a4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":a3_2" to="a3_a2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a3_3" to="a3_a4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":a4_0" to="a4_a3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":a4_1" to="a4_b4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":b0_0" to="b0_b1" fromLane="0" toLane="1" via=":b0_4_0" dir="r" state="m"/>
    <connection from=":b0_4" to="b0_b1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":b0_1" to="b0_a0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b0_2" to="b0_c0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b0_3" to="b0_b1" fromLane="0" toLane="1" via=":b0_5_0" dir="l" state="m"/>
    <connection from=":b0_5" to="b0_b1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":b1_0" to="b1_c1" fromLane="0" toLane="1" via=":b1_4_0" dir="r" state="m"/>
    <connection from=":b1_4" to="b1_c1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":b1_1" to="b1_b2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b1_2" to="b1_c1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b1_3" to="b1_b2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":b2_0" to="b2_b3" fromLane="0" toLane="1" via=":b2_13_0" dir="r" state="m"/>
    <connection from=":b2_13" to="b2_b3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":b2_1" to="b2_a2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b2_2" to="b2_b3" fromLane="0" toLane="1" via=":b2_14_0" dir="r" state="m"/>
    <connection from=":b2_14" to="b2_b3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":b2_3" to="b2_a2" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":b2_3" to="b2_a2" fromLane="1" toLane="3" dir="s" state="M"/>
    <connection from=":b2_5" to="b2_c2" fromLane="0" toLane="1" via=":b2_15_0" dir="r" state="m"/>
    <connection from=":b2_15" to="b2_c2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":b2_5" to="b2_c2" fromLane="1" toLane="2" via=":b2_15_1" dir="r" state="m"/>
    <connection from=":b2_15" to="b2_c2" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":b2_7" to="b2_b3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b2_8" to="b2_a2" fromLane="0" toLane="3" via=":b2_16_0" dir="l" state="m"/>
    <connection from=":b2_16" to="b2_a2" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":b2_9" to="b2_c2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b2_9" to="b2_c2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":b2_9" to="b2_c2" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":b2_12" to="b2_b3" fromLane="0" toLane="1" via=":b2_17_0" dir="l" state="m"/>
    <connection from=":b2_17" to="b2_b3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":b3_0" to="b3_b4" fromLane="0" toLane="1" via=":b3_4_0" dir="r" state="m"/>
    <connection from=":b3_4" to="b3_b4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":b3_1" to="b3_a3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b3_2" to="b3_b4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b3_3" to="b3_a3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":b4_0" to="b4_a4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b4_1" to="b4_c4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":b4_2" to="b4_a4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":b4_3" to="b4_c4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c0_0" to="c0_b0" fromLane="0" toLane="1" via=":c0_6_0" dir="r" state="m"/>
    <connection from=":c0_6" to="c0_b0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c0_1" to="c0_d0" fromLane="0" toLane="1" via=":c0_7_0" dir="l" state="m"/>
    <connection from=":c0_7" to="c0_d0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c0_2" to="c0_c1" fromLane="0" toLane="1" via=":c0_8_0" dir="r" state="m"/>
    <connection from=":c0_8" to="c0_c1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c0_3" to="c0_b0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c0_4" to="c0_d0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c0_5" to="c0_c1" fromLane="0" toLane="2" via=":c0_9_0" dir="l" state="m"/>
    <connection from=":c0_9" to="c0_c1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c1_0" to="c1_c0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c1_0" to="c1_c0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":c1_2" to="c1_d1" fromLane="0" toLane="1" via=":c1_9_0" dir="l" state="m"/>
    <connection from=":c1_9" to="c1_d1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c1_3" to="c1_d1" fromLane="0" toLane="1" via=":c1_10_0" dir="r" state="m"/>
    <connection from=":c1_10" to="c1_d1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c1_4" to="c1_c2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c1_4" to="c1_c2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":c1_6" to="c1_c0" fromLane="0" toLane="1" via=":c1_11_0" dir="r" state="m"/>
    <connection from=":c1_11" to="c1_c0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c1_7" to="c1_d1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c1_8" to="c1_c2" fromLane="0" toLane="2" via=":c1_12_0" dir="l" state="m"/>
    <connection from=":c1_12" to="c1_c2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c2_0" to="c2_b2" fromLane="0" toLane="1" via=":c2_22_0" dir="r" state="m"/>
    <connection from=":c2_22" to="c2_b2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c2_0" to="c2_b2" fromLane="1" toLane="2" via=":c2_22_1" dir="r" state="m"/>
    <connection from=":c2_22" to="c2_b2" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":c2_2" to="c2_c1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c2_2" to="c2_c1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":c2_4" to="c2_d2" fromLane="0" toLane="3" via=":c2_23_0" dir="l" state="m"/>
    <connection from=":c2_23" to="c2_d2" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":c2_5" to="c2_c3" fromLane="0" toLane="1" via=":c2_24_0" dir="r" state="m"/>
    <connection from=":c2_24" to="c2_c3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c2_6" to="c2_b2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c2_7" to="c2_c3" fromLane="0" toLane="1" via=":c2_25_0" dir="r" state="m"/>
    <connection from=":c2_25" to="c2_c3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c2_8" to="c2_b2" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":c2_8" to="c2_b2" fromLane="1" toLane="3" dir="s" state="M"/>
    <connection from=":c2_10" to="c2_c1" fromLane="0" toLane="2" via=":c2_26_0" dir="l" state="m"/>
    <connection from=":c2_26" to="c2_c1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c2_11" to="c2_d2" fromLane="0" toLane="1" via=":c2_27_0" dir="r" state="m"/>
    <connection from=":c2_27" to="c2_d2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c2_11" to="c2_d2" fromLane="1" toLane="2" via=":c2_27_1" dir="r" state="m"/>
    <connection from=":c2_27" to="c2_d2" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":c2_13" to="c2_c3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c2_13" to="c2_c3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":c2_15" to="c2_b2" fromLane="0" toLane="3" via=":c2_28_0" dir="l" state="m"/>
    <connection from=":c2_28" to="c2_b2" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":c2_16" to="c2_c1" fromLane="0" toLane="1" via=":c2_29_0" dir="r" state="m"/>
    <connection from=":c2_29" to="c2_c1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c2_17" to="c2_d2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c2_18" to="c2_c1" fromLane="0" toLane="1" via=":c2_30_0" dir="r" state="m"/>
    <connection from=":c2_30" to="c2_c1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c2_19" to="c2_d2" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":c2_19" to="c2_d2" fromLane="1" toLane="3" dir="s" state="M"/>
    <connection from=":c2_21" to="c2_c3" fromLane="0" toLane="2" via=":c2_31_0" dir="l" state="m"/>
    <connection from=":c2_31" to="c2_c3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c3_0" to="c3_b3" fromLane="0" toLane="1" via=":c3_9_0" dir="r" state="m"/>
    <connection from=":c3_9" to="c3_b3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c3_1" to="c3_c2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c3_1" to="c3_c2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":c3_3" to="c3_c4" fromLane="0" toLane="1" via=":c3_10_0" dir="r" state="m"/>
    <connection from=":c3_10" to="c3_c4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c3_4" to="c3_b3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c3_5" to="c3_c2" fromLane="0" toLane="2" via=":c3_11_0" dir="l" state="m"/>
    <connection from=":c3_11" to="c3_c2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c3_6" to="c3_c4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c3_6" to="c3_c4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":c3_8" to="c3_b3" fromLane="0" toLane="1" via=":c3_12_0" dir="l" state="m"/>
    <connection from=":c3_12" to="c3_b3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c4_0" to="c4_b4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c4_1" to="c4_c3" fromLane="0" toLane="2" via=":c4_6_0" dir="l" state="m"/>
    <connection from=":c4_6" to="c4_c3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c4_2" to="c4_d4" fromLane="0" toLane="1" via=":c4_7_0" dir="r" state="m"/>
    <connection from=":c4_7" to="c4_d4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c4_3" to="c4_b4" fromLane="0" toLane="1" via=":c4_8_0" dir="l" state="m"/>
    <connection from=":c4_8" to="c4_b4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c4_4" to="c4_c3" fromLane="0" toLane="1" via=":c4_9_0" dir="r" state="m"/>
    <connection from=":c4_9" to="c4_c3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c4_5" to="c4_d4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":d0_0" to="d0_c0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":d0_1" to="d0_e0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":d0_2" to="d0_c0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":d0_3" to="d0_e0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":d1_0" to="d1_d0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":d1_1" to="d1_e1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":d1_2" to="d1_d0" fromLane="0" toLane="1" via=":d1_4_0" dir="r" state="m"/>
    <connection from=":d1_4" to="d1_d0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":d1_3" to="d1_e1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":d2_0" to="d2_c2" fromLane="0" toLane="1" via=":d2_13_0" dir="r" state="m"/>
    <connection from=":d2_13" to="d2_c2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":d2_0" to="d2_c2" fromLane="1" toLane="2" via=":d2_13_1" dir="r" state="m"/>
    <connection from=":d2_13" to="d2_c2" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":d2_2" to="d2_d1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":d2_3" to="d2_e2" fromLane="0" toLane="3" via=":d2_14_0" dir="l" state="m"/>
    <connection from=":d2_14" to="d2_e2" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":d2_4" to="d2_c2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":d2_4" to="d2_c2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":d2_4" to="d2_c2" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":d2_7" to="d2_d1" fromLane="0" toLane="1" via=":d2_15_0" dir="l" state="m"/>
    <connection from=":d2_15" to="d2_d1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":d2_8" to="d2_d1" fromLane="0" toLane="1" via=":d2_16_0" dir="r" state="m"/>
    <connection from=":d2_16" to="d2_d1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":d2_9" to="d2_e2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":d2_10" to="d2_d1" fromLane="0" toLane="1" via=":d2_17_0" dir="r" state="m"/>
    <connection from=":d2_17" to="d2_d1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":d2_11" to="d2_e2" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":d2_11" to="d2_e2" fromLane="1" toLane="3" dir="s" state="M"/>
    <connection from=":d3_0" to="d3_c3" fromLane="0" toLane="1" via=":d3_4_0" dir="r" state="m"/>
    <connection from=":d3_4" to="d3_c3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":d3_1" to="d3_d2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":d3_2" to="d3_c3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":d3_3" to="d3_d2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":d4_0" to="d4_c4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":d4_1" to="d4_d3" fromLane="0" toLane="1" via=":d4_4_0" dir="l" state="m"/>
    <connection from=":d4_4" to="d4_d3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":d4_2" to="d4_d3" fromLane="0" toLane="1" via=":d4_5_0" dir="r" state="m"/>
    <connection from=":d4_5" to="d4_d3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":d4_3" to="d4_e4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":e0_0" to="e0_d0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":e0_1" to="e0_e1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":e1_0" to="e1_e0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":e1_1" to="e1_e2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":e1_2" to="e1_e0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":e1_3" to="e1_e2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":e2_0" to="e2_d2" fromLane="0" toLane="1" via=":e2_8_0" dir="r" state="m"/>
    <connection from=":e2_8" to="e2_d2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":e2_0" to="e2_d2" fromLane="1" toLane="2" via=":e2_8_1" dir="r" state="m"/>
    <connection from=":e2_8" to="e2_d2" fromLane="1" toLane="2" dir="r" state="m"/>
    <connection from=":e2_2" to="e2_e1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":e2_3" to="e2_e3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":e2_4" to="e2_d2" fromLane="0" toLane="3" via=":e2_9_0" dir="l" state="m"/>
    <connection from=":e2_9" to="e2_d2" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":e2_5" to="e2_e1" fromLane="0" toLane="1" via=":e2_10_0" dir="r" state="m"/>
    <connection from=":e2_10" to="e2_e1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":e2_5" to="e2_e1" fromLane="1" toLane="1" via=":e2_10_1" dir="r" state="m"/>
    <connection from=":e2_10" to="e2_e1" fromLane="1" toLane="1" dir="r" state="m"/>
    <connection from=":e2_7" to="e2_e3" fromLane="0" toLane="1" via=":e2_11_0" dir="l" state="m"/>
    <connection from=":e2_11" to="e2_e3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":e3_0" to="e3_d3" fromLane="0" toLane="1" via=":e3_4_0" dir="r" state="m"/>
    <connection from=":e3_4" to="e3_d3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":e3_1" to="e3_e2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":e3_2" to="e3_e4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":e3_3" to="e3_d3" fromLane="0" toLane="1" via=":e3_5_0" dir="l" state="m"/>
    <connection from=":e3_5" to="e3_d3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":e4_0" to="e4_d4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":e4_1" to="e4_e3" fromLane="0" toLane="1" dir="r" state="M"/>

    <connection from=":a0_c0" to=":a0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a0_w0" to="a0_b0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a1_a0" to=":a0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a0_w1" to=":a0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":a0_w1" to="a0_a1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b0_a0" to=":a0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a1_c0" to=":a1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a1_c1" to=":a1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a1_c2" to=":a1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a1_w0" to=":a1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":a1_w0" to="a1_a0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a2_a1" to=":a1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a1_w1" to=":a1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":a1_w1" to="a1_a2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a1_w2" to=":a1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":a1_w2" to="a1_b1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a0_a1" to=":a1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a2_c0" to=":a2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a2_c1" to=":a2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a2_c2" to=":a2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a2_w0" to=":a2_c2" fromLane="0" toLane="0" tl="a2" linkIndex="10" dir="s" state="M"/>
    <connection from=":a2_w0" to="a2_a1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a3_a2" to=":a2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a2_w1" to=":a2_c0" fromLane="0" toLane="0" tl="a2" linkIndex="8" dir="s" state="M"/>
    <connection from=":a2_w1" to="a2_a3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b2_a2" to=":a2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a2_w2" to=":a2_c1" fromLane="0" toLane="0" tl="a2" linkIndex="9" dir="s" state="M"/>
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
    <connection from="a2_a3" to=":a3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a4_c0" to=":a4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a4_w0" to="a4_a3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b4_a4" to=":a4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a4_w1" to=":a4_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":a4_w1" to="a4_b4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a3_a4" to=":a4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b0_c0" to=":b0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b0_c1" to=":b0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b0_c2" to=":b0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b0_w0" to=":b0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":b0_w0" to="b0_b1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c0_b0" to=":b0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b0_w1" to=":b0_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":b0_w1" to="b0_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a0_b0" to=":b0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b0_w2" to=":b0_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":b0_w2" to="b0_a0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b1_c0" to=":b1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b1_c1" to=":b1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b1_w0" to="b1_b2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b1_w1" to=":b1_c0" fromLane="0" toLane="0" tl="b1" linkIndex="4" dir="s" state="M"/>
    <connection from=":b1_w1" to="b1_c1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b0_b1" to=":b1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b1_w2" to=":b1_c1" fromLane="0" toLane="0" tl="b1" linkIndex="5" dir="s" state="M"/>
    <connection from="a1_b1" to=":b1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b2_c0" to=":b2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b2_c1" to=":b2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b2_c2" to=":b2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b2_c3" to=":b2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b2_w0" to=":b2_c0" fromLane="0" toLane="0" tl="b2" linkIndex="13" dir="s" state="M"/>
    <connection from=":b2_w0" to="b2_b3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c2_b2" to=":b2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b2_w1" to=":b2_c1" fromLane="0" toLane="0" tl="b2" linkIndex="14" dir="s" state="M"/>
    <connection from=":b2_w1" to="b2_c2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b1_b2" to=":b2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b2_w2" to=":b2_c2" fromLane="0" toLane="0" tl="b2" linkIndex="15" dir="s" state="M"/>
    <connection from="a2_b2" to=":b2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b2_w3" to=":b2_c3" fromLane="0" toLane="0" tl="b2" linkIndex="16" dir="s" state="M"/>
    <connection from=":b2_w3" to="b2_a2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b3_c0" to=":b3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b3_c1" to=":b3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b3_w0" to=":b3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":b3_w0" to="b3_b4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c3_b3" to=":b3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b3_w1" to=":b3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="b2_b3" to=":b3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b3_w2" to="b3_a3" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from="a4_b4" to=":b4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c0_c0" to=":c0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c0_c1" to=":c0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c0_c2" to=":c0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c0_w0" to=":c0_c2" fromLane="0" toLane="0" tl="c0" linkIndex="8" dir="s" state="M"/>
    <connection from=":c0_w0" to="c0_b0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c1_c0" to=":c0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c0_w1" to=":c0_c0" fromLane="0" toLane="0" tl="c0" linkIndex="6" dir="s" state="M"/>
    <connection from=":c0_w1" to="c0_c1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="d0_c0" to=":c0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c0_w2" to=":c0_c1" fromLane="0" toLane="0" tl="c0" linkIndex="7" dir="s" state="M"/>
    <connection from=":c0_w2" to="c0_d0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b0_c0" to=":c0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1_c0" to=":c1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1_c1" to=":c1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1_c2" to=":c1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1_c3" to=":c1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1_w0" to=":c1_c3" fromLane="0" toLane="0" tl="c1" linkIndex="12" dir="s" state="M"/>
    <connection from="c2_c1" to=":c1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1_w1" to=":c1_c0" fromLane="0" toLane="0" tl="c1" linkIndex="9" dir="s" state="M"/>
    <connection from=":c1_w1" to="c1_c2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1_w2" to=":c1_c1" fromLane="0" toLane="0" tl="c1" linkIndex="10" dir="s" state="M"/>
    <connection from=":c1_w2" to="c1_d1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c0_c1" to=":c1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1_w3" to=":c1_c2" fromLane="0" toLane="0" tl="c1" linkIndex="11" dir="s" state="M"/>
    <connection from=":c1_w3" to="c1_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b1_c1" to=":c1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2_c0" to=":c2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2_c1" to=":c2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2_c2" to=":c2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2_c3" to=":c2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2_w0" to=":c2_c3" fromLane="0" toLane="0" tl="c2" linkIndex="25" dir="s" state="M"/>
    <connection from=":c2_w0" to="c2_b2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c3_c2" to=":c2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2_w1" to=":c2_c0" fromLane="0" toLane="0" tl="c2" linkIndex="22" dir="s" state="M"/>
    <connection from=":c2_w1" to="c2_c3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="d2_c2" to=":c2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2_w2" to=":c2_c1" fromLane="0" toLane="0" tl="c2" linkIndex="23" dir="s" state="M"/>
    <connection from=":c2_w2" to="c2_d2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c1_c2" to=":c2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2_w3" to=":c2_c2" fromLane="0" toLane="0" tl="c2" linkIndex="24" dir="s" state="M"/>
    <connection from=":c2_w3" to="c2_c1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b2_c2" to=":c2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3_c0" to=":c3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3_c1" to=":c3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3_c2" to=":c3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3_c3" to=":c3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3_w0" to=":c3_c3" fromLane="0" toLane="0" tl="c3" linkIndex="12" dir="s" state="M"/>
    <connection from=":c3_w0" to="c3_b3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c4_c3" to=":c3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3_w1" to=":c3_c0" fromLane="0" toLane="0" tl="c3" linkIndex="9" dir="s" state="M"/>
    <connection from=":c3_w1" to="c3_c4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="d3_c3" to=":c3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3_w2" to=":c3_c1" fromLane="0" toLane="0" tl="c3" linkIndex="10" dir="s" state="M"/>
    <connection from="c2_c3" to=":c3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3_w3" to=":c3_c2" fromLane="0" toLane="0" tl="c3" linkIndex="11" dir="s" state="M"/>
    <connection from=":c3_w3" to="c3_c2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4_c0" to=":c4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4_c1" to=":c4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4_c2" to=":c4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4_w0" to=":c4_c2" fromLane="0" toLane="0" tl="c4" linkIndex="8" dir="s" state="M"/>
    <connection from=":c4_w0" to="c4_b4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="d4_c4" to=":c4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4_w1" to=":c4_c0" fromLane="0" toLane="0" tl="c4" linkIndex="6" dir="s" state="M"/>
    <connection from=":c4_w1" to="c4_d4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c3_c4" to=":c4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4_w2" to=":c4_c1" fromLane="0" toLane="0" tl="c4" linkIndex="7" dir="s" state="M"/>
    <connection from=":c4_w2" to="c4_c3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="b4_c4" to=":c4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d0_c0" to=":d0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d0_c1" to=":d0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d0_c2" to=":d0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d0_w0" to=":d0_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":d0_w0" to="d0_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="d1_d0" to=":d0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d0_w1" to=":d0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="e0_d0" to=":d0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d0_w2" to=":d0_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":d0_w2" to="d0_e0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c0_d0" to=":d0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d1_c0" to=":d1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d1_c1" to=":d1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d1_w0" to=":d1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="d2_d1" to=":d1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d1_w1" to="d1_e1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d1_w2" to=":d1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":d1_w2" to="d1_d0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c1_d1" to=":d1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d2_c0" to=":d2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d2_c1" to=":d2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d2_c2" to=":d2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d2_c3" to=":d2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d2_w0" to=":d2_c3" fromLane="0" toLane="0" tl="d2" linkIndex="16" dir="s" state="M"/>
    <connection from=":d2_w0" to="d2_c2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="d3_d2" to=":d2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d2_w1" to=":d2_c0" fromLane="0" toLane="0" tl="d2" linkIndex="13" dir="s" state="M"/>
    <connection from="e2_d2" to=":d2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d2_w2" to=":d2_c1" fromLane="0" toLane="0" tl="d2" linkIndex="14" dir="s" state="M"/>
    <connection from=":d2_w2" to="d2_e2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d2_w3" to=":d2_c2" fromLane="0" toLane="0" tl="d2" linkIndex="15" dir="s" state="M"/>
    <connection from=":d2_w3" to="d2_d1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c2_d2" to=":d2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d3_c0" to=":d3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d3_c1" to=":d3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d3_w0" to=":d3_c1" fromLane="0" toLane="0" tl="d3" linkIndex="5" dir="s" state="M"/>
    <connection from=":d3_w0" to="d3_c3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="d4_d3" to=":d3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d3_w1" to=":d3_c0" fromLane="0" toLane="0" tl="d3" linkIndex="4" dir="s" state="M"/>
    <connection from="e3_d3" to=":d3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d3_w2" to="d3_d2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d4_c0" to=":d4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d4_c1" to=":d4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d4_c2" to=":d4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d4_w0" to=":d4_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":d4_w0" to="d4_c4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e4_d4" to=":d4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d4_w1" to=":d4_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":d4_w1" to="d4_e4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d4_w2" to=":d4_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":d4_w2" to="d4_d3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c4_d4" to=":d4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e0_c0" to=":e0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e0_w0" to="e0_d0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e1_e0" to=":e0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e0_w1" to=":e0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":e0_w1" to="e0_e1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="d0_e0" to=":e0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e1_c0" to=":e1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e1_c1" to=":e1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e1_c2" to=":e1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e1_w0" to=":e1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="e2_e1" to=":e1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e1_w1" to=":e1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":e1_w1" to="e1_e2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e0_e1" to=":e1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e1_w2" to=":e1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":e1_w2" to="e1_e0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="d1_e1" to=":e1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e2_c0" to=":e2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e2_c1" to=":e2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e2_c2" to=":e2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e2_w0" to=":e2_c2" fromLane="0" toLane="0" tl="e2" linkIndex="10" dir="s" state="M"/>
    <connection from=":e2_w0" to="e2_d2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e3_e2" to=":e2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e2_w1" to=":e2_c0" fromLane="0" toLane="0" tl="e2" linkIndex="8" dir="s" state="M"/>
    <connection from=":e2_w1" to="e2_e3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e1_e2" to=":e2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e2_w2" to=":e2_c1" fromLane="0" toLane="0" tl="e2" linkIndex="9" dir="s" state="M"/>
    <connection from=":e2_w2" to="e2_e1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="d2_e2" to=":e2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e3_c0" to=":e3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e3_c1" to=":e3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e3_c2" to=":e3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e3_w0" to=":e3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":e3_w0" to="e3_d3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e4_e3" to=":e3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e3_w1" to=":e3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":e3_w1" to="e3_e4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e2_e3" to=":e3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e3_w2" to=":e3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":e3_w2" to="e3_e2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e4_c0" to=":e4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e4_w0" to="e4_d4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e3_e4" to=":e4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e4_w1" to=":e4_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":e4_w1" to="e4_e3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="d4_e4" to=":e4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
