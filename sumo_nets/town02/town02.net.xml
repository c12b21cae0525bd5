<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T04:44:59.396189+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="town02.nod.xml"/>
        <edge-files value="town02.edg.xml"/>
        <type-files value="town02.typ.xml"/>
    </input>

    <output>
        <output-file value="town02.net.xml"/>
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
        <lane id=":a0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="3.25,3.25 -3.25,3.25" outlineShape="3.25,5.25 -3.25,5.25 -4.69,1.25 -4.96,2.04 -5.25,5.25 -3.25,5.25 -3.25,1.25 3.25,1.25 5.25,3.25 4.64,3.31 4.14,3.47 3.75,3.75 3.47,4.14 3.31,4.64"/>
    </edge>
    <edge id=":a0_w0" function="walkingarea">
        <lane id=":a0_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.00" width="4.00" shape="5.25,-3.25 5.25,-5.25 2.04,-4.96 -0.58,-4.08 -2.62,-2.62 -4.08,-0.58 -4.96,2.04 -5.25,5.25 -3.25,5.25 -3.01,2.65 -2.31,0.53 -1.12,-1.12 0.53,-2.31 2.65,-3.01"/>
    </edge>
    <edge id=":a0_w1" function="walkingarea">
        <lane id=":a0_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="3.25,5.25 5.25,5.25 5.25,3.25 4.64,3.31 4.14,3.47 3.75,3.75 3.47,4.14 3.31,4.64"/>
    </edge>
    <edge id=":a1_0" function="internal">
        <lane id=":a1_0_0" index="0" disallow="pedestrian" speed="13.89" length="9.50" width="3.25" shape="-1.62,128.75 -1.62,119.25"/>
    </edge>
    <edge id=":a1_1" function="internal">
        <lane id=":a1_1_0" index="0" disallow="pedestrian" speed="6.98" length="1.73" width="3.50" shape="-1.62,128.75 -1.07,127.11"/>
    </edge>
    <edge id=":a1_4" function="internal">
        <lane id=":a1_4_0" index="0" disallow="pedestrian" speed="6.98" length="8.79" width="3.50" shape="-1.07,127.11 0.59,125.94 3.37,125.23 7.25,125.00"/>
    </edge>
    <edge id=":a1_2" function="internal">
        <lane id=":a1_2_0" index="0" disallow="pedestrian" speed="6.56" length="4.88" width="3.50" shape="1.62,119.25 1.98,121.77 3.03,123.56 3.25,123.70"/>
    </edge>
    <edge id=":a1_3" function="internal">
        <lane id=":a1_3_0" index="0" disallow="pedestrian" speed="13.89" length="9.50" width="3.25" shape="1.62,119.25 1.62,128.75"/>
    </edge>
    <edge id=":a1_5" function="internal">
        <lane id=":a1_5_0" index="0" disallow="pedestrian" speed="6.56" length="4.29" width="3.50" shape="3.25,123.70 4.79,124.64 7.25,125.00"/>
    </edge>
    <edge id=":a1_c0" function="crossing" crossingEdges="a1_a2 a2_a1">
        <lane id=":a1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="3.25,126.75 -3.25,126.75" outlineShape="3.25,128.75 -3.25,128.75 -5.25,124.75 -5.25,128.75 -3.25,128.75 -3.25,124.75 3.25,124.75 5.60,126.88 5.03,126.97 4.25,127.25 3.69,127.64 3.36,128.14"/>
    </edge>
    <edge id=":a1_c1" function="crossing" crossingEdges="a1_b1">
        <lane id=":a1_c1_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="5.25,123.25 5.25,126.75" outlineShape="7.25,123.15 7.25,126.85 3.25,128.75 5.25,128.75 7.25,126.75 3.25,128.75 3.25,119.25 3.36,120.47 3.69,121.47 4.25,122.25 5.03,122.81 6.03,123.14"/>
    </edge>
    <edge id=":a1_c2" function="crossing" crossingEdges="a1_a0 a0_a1">
        <lane id=":a1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="-3.25,121.25 3.25,121.25" outlineShape="-3.25,119.25 3.25,119.25 3.36,120.47 3.69,121.47 4.25,122.25 5.03,122.81 5.36,122.92 3.25,123.25 -3.25,123.25"/>
    </edge>
    <edge id=":a1_w0" function="walkingarea">
        <lane id=":a1_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="-3.25,123.25 -3.25,119.25 -5.25,119.25 -5.25,128.75 -3.25,128.75 -3.25,124.75"/>
    </edge>
    <edge id=":a1_w1" function="walkingarea">
        <lane id=":a1_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="3.25,128.75 5.25,128.75 7.25,126.75 6.03,126.81 5.03,126.97 4.25,127.25 3.69,127.64 3.36,128.14"/>
    </edge>
    <edge id=":a1_w2" function="walkingarea">
        <lane id=":a1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="7.25,123.25 7.25,121.25 5.25,119.25 3.25,119.25 3.36,120.47 3.69,121.47 4.25,122.25 5.03,122.81 6.03,123.14"/>
    </edge>
    <edge id=":a2_0" function="internal">
        <lane id=":a2_0_0" index="0" disallow="pedestrian" speed="13.89" length="23.60" width="3.25" shape="-1.62,261.80 -1.62,238.20"/>
    </edge>
    <edge id=":a2_1" function="internal">
        <lane id=":a2_1_0" index="0" disallow="pedestrian" speed="8.89" length="6.39" width="3.25" shape="-1.62,261.80 -1.10,255.93 -0.93,255.46"/>
    </edge>
    <edge id=":a2_8" function="internal">
        <lane id=":a2_8_0" index="0" disallow="pedestrian" speed="8.89" length="11.38" width="3.25" shape="-0.93,255.46 0.47,251.73 3.09,249.21 6.75,248.38"/>
    </edge>
    <edge id=":a2_2" function="internal">
        <lane id=":a2_2_0" index="0" allow="bicycle" speed="5.68" length="2.19" width="1.80" shape="6.75,257.40 4.83,257.68 4.62,257.80"/>
        <lane id=":a2_2_1" index="1" disallow="pedestrian" speed="6.74" length="5.65" width="3.25" shape="6.75,254.88 4.51,255.31 2.91,256.61 2.38,257.80"/>
    </edge>
    <edge id=":a2_4" function="internal">
        <lane id=":a2_4_0" index="0" disallow="pedestrian" speed="8.89" length="13.75" width="3.25" shape="6.75,251.62 3.09,250.79 0.47,248.27 -1.10,244.07 -1.27,242.20"/>
    </edge>
    <edge id=":a2_9" function="internal">
        <lane id=":a2_9_0" index="0" allow="bicycle" speed="5.68" length="4.91" width="1.80" shape="4.62,257.80 3.45,258.50 2.62,259.88 2.35,261.80"/>
        <lane id=":a2_9_1" index="1" disallow="pedestrian" speed="6.74" length="4.11" width="3.25" shape="2.38,257.80 1.95,258.77 1.62,261.80"/>
    </edge>
    <edge id=":a2_10" function="internal">
        <lane id=":a2_10_0" index="0" disallow="pedestrian" speed="8.89" length="4.02" width="3.25" shape="-1.27,242.20 -1.62,238.20"/>
    </edge>
    <edge id=":a2_5" function="internal">
        <lane id=":a2_5_0" index="0" allow="bicycle" speed="5.86" length="2.19" width="1.80" shape="2.35,238.20 2.63,240.12 2.75,240.33"/>
        <lane id=":a2_5_1" index="1" disallow="pedestrian" speed="6.74" length="5.03" width="3.25" shape="1.62,238.20 1.95,241.23 2.75,243.04"/>
    </edge>
    <edge id=":a2_7" function="internal">
        <lane id=":a2_7_0" index="0" disallow="pedestrian" speed="13.89" length="23.60" width="3.25" shape="1.62,238.20 1.62,261.80"/>
    </edge>
    <edge id=":a2_11" function="internal">
        <lane id=":a2_11_0" index="0" allow="bicycle" speed="5.86" length="4.91" width="1.80" shape="2.75,240.33 3.45,241.50 4.83,242.32 6.75,242.60"/>
        <lane id=":a2_11_1" index="1" disallow="pedestrian" speed="6.74" length="4.73" width="3.25" shape="2.75,243.04 2.91,243.39 4.51,244.69 6.75,245.12"/>
    </edge>
    <edge id=":a2_c0" function="crossing" crossingEdges="a2_a3 a3_a2">
        <lane id=":a2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="3.25,259.80 -3.25,259.80" outlineShape="3.25,261.80 -3.25,261.80 -5.25,257.80 -5.25,261.80 -3.25,261.80 -3.25,257.80 3.25,257.80 5.47,258.47 4.81,258.69 4.12,259.17 3.64,259.86 3.35,260.73"/>
    </edge>
    <edge id=":a2_c1" function="crossing" crossingEdges="a2_b2 b2_a2">
        <lane id=":a2_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.60" width="4.00" shape="4.75,241.70 4.75,258.30" outlineShape="6.75,241.60 6.75,258.40 5.68,258.40 4.81,258.69 4.12,259.17 3.64,259.86 3.42,260.52 2.75,258.30 2.75,241.70 3.42,239.48 3.64,240.14 4.13,240.82 4.81,241.31 5.68,241.60"/>
    </edge>
    <edge id=":a2_c2" function="crossing" crossingEdges="a2_a1 a1_a2">
        <lane id=":a2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="-3.25,240.20 3.25,240.20" outlineShape="-3.25,238.20 3.25,238.20 3.35,239.27 3.64,240.14 4.13,240.82 4.81,241.31 5.47,241.53 3.25,242.20 -3.25,242.20"/>
    </edge>
    <edge id=":a2_w0" function="walkingarea">
        <lane id=":a2_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.15" width="4.00" shape="-3.25,242.20 -3.25,238.20 -5.25,238.20 -5.25,261.80 -3.25,261.80 -3.25,257.80"/>
    </edge>
    <edge id=":a2_w1" function="walkingarea">
        <lane id=":a2_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.87" width="4.00" shape="3.25,261.80 5.25,261.80 6.75,260.30 6.75,258.30 5.68,258.40 4.81,258.69 4.12,259.17 3.64,259.86 3.35,260.73"/>
    </edge>
    <edge id=":a2_w2" function="walkingarea">
        <lane id=":a2_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.87" width="4.00" shape="6.75,241.70 6.75,239.70 5.25,238.20 3.25,238.20 3.35,239.27 3.64,240.14 4.13,240.82 4.81,241.31 5.68,241.60"/>
    </edge>
    <edge id=":a3_0" function="internal">
        <lane id=":a3_0_0" index="0" disallow="pedestrian" speed="13.89" length="9.50" width="3.25" shape="-1.62,380.75 -1.62,371.25"/>
    </edge>
    <edge id=":a3_1" function="internal">
        <lane id=":a3_1_0" index="0" disallow="pedestrian" speed="6.58" length="9.17" width="3.25" shape="7.25,375.00 4.79,375.36 3.03,376.44 1.98,378.23 1.62,380.75"/>
    </edge>
    <edge id=":a3_2" function="internal">
        <lane id=":a3_2_0" index="0" disallow="pedestrian" speed="7.00" length="10.52" width="3.25" shape="7.25,375.00 3.37,374.77 0.59,374.06 -1.07,372.89 -1.62,371.25"/>
    </edge>
    <edge id=":a3_3" function="internal">
        <lane id=":a3_3_0" index="0" disallow="pedestrian" speed="13.89" length="9.50" width="3.25" shape="1.62,371.25 1.62,380.75"/>
    </edge>
    <edge id=":a3_c0" function="crossing" crossingEdges="a3_a4 a4_a3">
        <lane id=":a3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="3.25,378.75 -3.25,378.75" outlineShape="3.25,380.75 -3.25,380.75 -5.25,376.75 -5.25,380.75 -3.25,380.75 -3.25,376.75 3.25,376.75 5.36,377.08 5.03,377.19 4.25,377.75 3.69,378.53 3.36,379.53"/>
    </edge>
    <edge id=":a3_c1" function="crossing" crossingEdges="b3_a3">
        <lane id=":a3_c1_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="5.25,373.25 5.25,376.75" outlineShape="7.25,373.25 7.25,376.75 3.25,380.75 5.25,380.75 7.25,378.75 7.25,376.75 3.25,380.75 3.25,371.25 3.36,371.86 3.69,372.36 4.25,372.75 5.03,373.03 6.03,373.19"/>
    </edge>
    <edge id=":a3_c2" function="crossing" crossingEdges="a3_a2 a2_a3">
        <lane id=":a3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="-3.25,373.25 3.25,373.25" outlineShape="-3.25,371.25 3.25,371.25 3.36,371.86 3.69,372.36 4.25,372.75 5.03,373.03 5.60,373.12 3.25,375.25 -3.25,375.25"/>
    </edge>
    <edge id=":a3_w0" function="walkingarea">
        <lane id=":a3_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="-3.25,375.25 -3.25,371.25 -5.25,371.25 -5.25,380.75 -3.25,380.75 -3.25,376.75"/>
    </edge>
    <edge id=":a3_w1" function="walkingarea">
        <lane id=":a3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="3.25,380.75 5.25,380.75 7.25,378.75 7.25,376.75 6.03,376.86 5.03,377.19 4.25,377.75 3.69,378.53 3.36,379.53"/>
    </edge>
    <edge id=":a3_w2" function="walkingarea">
        <lane id=":a3_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="7.25,373.25 5.25,371.25 3.25,371.25 3.36,371.86 3.69,372.36 4.25,372.75 5.03,373.03 6.03,373.19"/>
    </edge>
    <edge id=":a4_0" function="internal">
        <lane id=":a4_0_0" index="0" disallow="pedestrian" speed="7.15" length="11.09" width="3.25" shape="5.25,501.62 2.24,501.20 0.09,499.91 -1.20,497.76 -1.62,494.75"/>
    </edge>
    <edge id=":a4_1" function="internal">
        <lane id=":a4_1_0" index="0" disallow="pedestrian" speed="5.39" length="5.85" width="3.25" shape="1.62,494.75 1.85,496.34 2.53,497.47 3.66,498.15 5.25,498.38"/>
    </edge>
    <edge id=":a4_c0" function="crossing" crossingEdges="a4_b4 b4_a4">
        <lane id=":a4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="3.25,496.75 3.25,503.25" outlineShape="5.25,496.75 5.25,503.25 1.25,504.69 2.04,504.96 5.25,505.25 5.25,503.25 1.25,503.25 1.25,496.75 3.25,494.75 3.31,495.36 3.47,495.86 3.75,496.25 4.14,496.53 4.64,496.69"/>
    </edge>
    <edge id=":a4_w0" function="walkingarea">
        <lane id=":a4_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.00" width="4.00" shape="-3.25,494.75 -5.25,494.75 -4.96,497.96 -4.08,500.58 -2.62,502.62 -0.58,504.08 2.04,504.96 5.25,505.25 5.25,503.25 2.65,503.01 0.53,502.31 -1.12,501.12 -2.31,499.47 -3.01,497.35"/>
    </edge>
    <edge id=":a4_w1" function="walkingarea">
        <lane id=":a4_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="5.25,496.75 5.25,494.75 3.25,494.75 3.31,495.36 3.47,495.86 3.75,496.25 4.14,496.53 4.64,496.69"/>
    </edge>
    <edge id=":b0_0" function="internal">
        <lane id=":b0_0_0" index="0" disallow="pedestrian" speed="6.56" length="4.88" width="3.50" shape="155.75,1.62 153.23,1.98 151.44,3.03 151.30,3.25"/>
    </edge>
    <edge id=":b0_1" function="internal">
        <lane id=":b0_1_0" index="0" disallow="pedestrian" speed="13.89" length="9.50" width="3.25" shape="155.75,1.62 146.25,1.62"/>
    </edge>
    <edge id=":b0_4" function="internal">
        <lane id=":b0_4_0" index="0" disallow="pedestrian" speed="6.56" length="4.29" width="3.50" shape="151.30,3.25 150.36,4.79 150.00,7.25"/>
    </edge>
    <edge id=":b0_2" function="internal">
        <lane id=":b0_2_0" index="0" disallow="pedestrian" speed="13.89" length="9.50" width="3.25" shape="146.25,-1.62 155.75,-1.62"/>
    </edge>
    <edge id=":b0_3" function="internal">
        <lane id=":b0_3_0" index="0" disallow="pedestrian" speed="6.98" length="1.73" width="3.50" shape="146.25,-1.62 147.89,-1.07"/>
    </edge>
    <edge id=":b0_5" function="internal">
        <lane id=":b0_5_0" index="0" disallow="pedestrian" speed="6.98" length="8.79" width="3.50" shape="147.89,-1.07 149.06,0.59 149.77,3.37 150.00,7.25"/>
    </edge>
    <edge id=":b0_c0" function="crossing" crossingEdges="b0_b1">
        <lane id=":b0_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="151.75,5.25 148.25,5.25" outlineShape="151.85,7.25 148.15,7.25 146.25,3.25 146.25,5.25 148.25,7.25 146.25,3.25 155.75,3.25 154.53,3.36 153.53,3.69 152.75,4.25 152.19,5.03 151.86,6.03"/>
    </edge>
    <edge id=":b0_c1" function="crossing" crossingEdges="b0_c0 c0_b0">
        <lane id=":b0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="153.75,-3.25 153.75,3.25" outlineShape="155.75,-3.25 155.75,3.25 154.53,3.36 153.53,3.69 152.75,4.25 152.19,5.03 152.08,5.36 151.75,3.25 151.75,-3.25"/>
    </edge>
    <edge id=":b0_c2" function="crossing" crossingEdges="b0_a0 a0_b0">
        <lane id=":b0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="148.25,3.25 148.25,-3.25" outlineShape="146.25,3.25 146.25,-3.25 150.25,-5.25 146.25,-5.25 146.25,-3.25 150.25,-3.25 150.25,3.25 148.12,5.60 148.03,5.03 147.75,4.25 147.36,3.69 146.86,3.36"/>
    </edge>
    <edge id=":b0_w0" function="walkingarea">
        <lane id=":b0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="151.75,7.25 153.75,7.25 155.75,5.25 155.75,3.25 154.53,3.36 153.53,3.69 152.75,4.25 152.19,5.03 151.86,6.03"/>
    </edge>
    <edge id=":b0_w1" function="walkingarea">
        <lane id=":b0_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="151.75,-3.25 155.75,-3.25 155.75,-5.25 146.25,-5.25 146.25,-3.25 150.25,-3.25"/>
    </edge>
    <edge id=":b0_w2" function="walkingarea">
        <lane id=":b0_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="146.25,3.25 146.25,5.25 148.25,7.25 148.19,6.03 148.03,5.03 147.75,4.25 147.36,3.69 146.86,3.36"/>
    </edge>
    <edge id=":b1_0" function="internal">
        <lane id=":b1_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="150.00,119.25 150.36,121.77 151.44,123.56 151.75,123.75"/>
    </edge>
    <edge id=":b1_1" function="internal">
        <lane id=":b1_1_0" index="0" disallow="pedestrian" speed="11.11" length="9.50" width="3.50" shape="150.00,119.25 150.00,128.75"/>
    </edge>
    <edge id=":b1_4" function="internal">
        <lane id=":b1_4_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="151.75,123.75 153.23,124.64 155.75,125.00"/>
    </edge>
    <edge id=":b1_2" function="internal">
        <lane id=":b1_2_0" index="0" disallow="pedestrian" speed="11.11" length="9.50" width="3.50" shape="146.25,125.00 155.75,125.00"/>
    </edge>
    <edge id=":b1_3" function="internal">
        <lane id=":b1_3_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="146.25,125.00 147.89,125.23 149.06,125.94 149.77,127.11 150.00,128.75"/>
    </edge>
    <edge id=":b1_c0" function="crossing" crossingEdges="b1_c1">
        <lane id=":b1_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="153.75,123.25 153.75,126.75" outlineShape="155.75,123.15 155.75,126.85 151.75,128.75 153.75,128.75 155.75,126.75 151.75,128.75 151.75,119.25 151.86,120.47 152.19,121.47 152.75,122.25 153.53,122.81 154.53,123.14"/>
    </edge>
    <edge id=":b1_c1" function="crossing" crossingEdges="b0_b1">
        <lane id=":b1_c1_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="148.25,121.25 151.75,121.25" outlineShape="148.15,119.25 151.85,119.25 155.75,123.25 155.75,121.25 153.75,119.25 151.75,119.25 155.75,123.25 146.25,123.25 146.86,123.14 147.36,122.81 147.75,122.25 148.03,121.47 148.19,120.47"/>
    </edge>
    <edge id=":b1_w0" function="walkingarea">
        <lane id=":b1_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="151.75,128.75 153.75,128.75 155.75,126.75 154.53,126.81 153.53,126.97 152.75,127.25 152.19,127.64 151.86,128.14"/>
    </edge>
    <edge id=":b1_w1" function="walkingarea">
        <lane id=":b1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="155.75,123.25 155.75,121.25 153.75,119.25 151.75,119.25 151.86,120.47 152.19,121.47 152.75,122.25 153.53,122.81 154.53,123.14"/>
    </edge>
    <edge id=":b1_w2" function="walkingarea">
        <lane id=":b1_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="148.25,119.25 146.25,121.25 146.25,123.25 146.86,123.14 147.36,122.81 147.75,122.25 148.03,121.47 148.19,120.47"/>
    </edge>
    <edge id=":b2_0" function="internal">
        <lane id=":b2_0_0" index="0" allow="bicycle" speed="5.68" length="2.19" width="1.80" shape="155.25,257.40 153.32,257.68 153.12,257.80"/>
    </edge>
    <edge id=":b2_1" function="internal">
        <lane id=":b2_1_0" index="0" allow="bicycle" speed="13.89" length="8.50" width="1.80" shape="155.25,257.40 146.75,257.40"/>
    </edge>
    <edge id=":b2_2" function="internal">
        <lane id=":b2_2_0" index="0" disallow="pedestrian" speed="6.77" length="4.43" width="3.50" shape="155.25,254.88 152.95,255.31 151.31,256.61"/>
    </edge>
    <edge id=":b2_3" function="internal">
        <lane id=":b2_3_0" index="0" disallow="pedestrian" speed="13.89" length="8.50" width="3.25" shape="155.25,254.88 146.75,254.88"/>
        <lane id=":b2_3_1" index="1" disallow="pedestrian" speed="13.89" length="8.50" width="3.25" shape="155.25,251.62 146.75,251.62"/>
    </edge>
    <edge id=":b2_13" function="internal">
        <lane id=":b2_13_0" index="0" allow="bicycle" speed="5.68" length="4.91" width="1.80" shape="153.12,257.80 151.95,258.50 151.12,259.88 150.85,261.80"/>
    </edge>
    <edge id=":b2_14" function="internal">
        <lane id=":b2_14_0" index="0" disallow="pedestrian" speed="6.77" length="5.42" width="3.50" shape="151.31,256.61 150.33,258.77 150.00,261.80"/>
    </edge>
    <edge id=":b2_5" function="internal">
        <lane id=":b2_5_0" index="0" allow="bicycle" speed="5.88" length="2.19" width="1.80" shape="150.85,238.20 151.12,240.12 151.25,240.33"/>
        <lane id=":b2_5_1" index="1" disallow="pedestrian" speed="6.80" length="5.27" width="3.25" shape="150.00,238.20 150.33,241.23 151.25,243.26"/>
    </edge>
    <edge id=":b2_7" function="internal">
        <lane id=":b2_7_0" index="0" disallow="pedestrian" speed="11.11" length="23.60" width="3.50" shape="150.00,238.20 150.00,261.80"/>
    </edge>
    <edge id=":b2_8" function="internal">
        <lane id=":b2_8_0" index="0" disallow="pedestrian" speed="8.10" length="14.48" width="3.25" shape="150.00,238.20 149.80,244.07 149.19,248.27 148.17,250.79 146.75,251.62"/>
    </edge>
    <edge id=":b2_15" function="internal">
        <lane id=":b2_15_0" index="0" allow="bicycle" speed="5.88" length="4.91" width="1.80" shape="151.25,240.33 151.95,241.50 153.32,242.32 155.25,242.60"/>
        <lane id=":b2_15_1" index="1" disallow="pedestrian" speed="6.80" length="4.58" width="3.25" shape="151.25,243.26 151.31,243.39 152.95,244.69 155.25,245.12"/>
    </edge>
    <edge id=":b2_9" function="internal">
        <lane id=":b2_9_0" index="0" allow="bicycle" speed="13.89" length="8.50" width="1.80" shape="146.75,242.60 155.25,242.60"/>
        <lane id=":b2_9_1" index="1" disallow="pedestrian" speed="13.89" length="8.50" width="3.25" shape="146.75,245.12 155.25,245.12"/>
        <lane id=":b2_9_2" index="2" disallow="pedestrian" speed="13.89" length="8.50" width="3.25" shape="146.75,248.38 155.25,248.38"/>
    </edge>
    <edge id=":b2_12" function="internal">
        <lane id=":b2_12_0" index="0" disallow="pedestrian" speed="8.08" length="1.52" width="3.50" shape="146.75,248.38 148.06,249.15"/>
    </edge>
    <edge id=":b2_16" function="internal">
        <lane id=":b2_16_0" index="0" disallow="pedestrian" speed="8.08" length="12.96" width="3.50" shape="148.06,249.15 148.17,249.21 149.19,251.73 149.80,255.93 150.00,261.80"/>
    </edge>
    <edge id=":b2_c0" function="crossing" crossingEdges="b2_b3">
        <lane id=":b2_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="151.75,259.80 148.25,259.80" outlineShape="151.85,261.80 148.15,261.80 146.75,258.30 146.75,260.30 148.25,261.80 148.25,257.80 151.75,257.80 153.97,258.47 153.31,258.69 152.62,259.17 152.14,259.86 151.85,260.73"/>
    </edge>
    <edge id=":b2_c1" function="crossing" crossingEdges="b2_c2 c2_b2">
        <lane id=":b2_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.60" width="4.00" shape="153.25,241.70 153.25,258.30" outlineShape="155.25,241.60 155.25,258.40 154.18,258.40 153.31,258.69 152.62,259.17 152.14,259.86 151.92,260.52 151.25,258.30 151.25,241.70 151.92,239.48 152.14,240.14 152.62,240.82 153.31,241.31 154.18,241.60"/>
    </edge>
    <edge id=":b2_c2" function="crossing" crossingEdges="b1_b2">
        <lane id=":b2_c2_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="148.25,240.20 151.75,240.20" outlineShape="148.15,238.20 151.85,238.20 151.85,239.27 152.14,240.14 152.62,240.82 153.31,241.31 153.97,241.53 151.75,242.20 148.25,242.20 146.75,241.70 147.21,241.60 147.58,241.31 147.88,240.82 148.08,240.14 148.21,239.27"/>
    </edge>
    <edge id=":b2_c3" function="crossing" crossingEdges="b2_a2 a2_b2">
        <lane id=":b2_c3_0" index="0" allow="pedestrian" speed="2.78" length="16.60" width="4.00" shape="148.75,258.30 148.75,241.70" outlineShape="146.75,258.40 146.75,241.60 147.21,241.60 147.58,241.31 147.88,240.82 148.08,240.14 148.20,239.34 150.75,241.70 150.75,258.30 148.20,260.66 148.08,259.86 147.88,259.17 147.58,258.69 147.21,258.40"/>
    </edge>
    <edge id=":b2_w0" function="walkingarea">
        <lane id=":b2_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.87" width="4.00" shape="151.75,261.80 153.75,261.80 155.25,260.30 155.25,258.30 154.18,258.40 153.31,258.69 152.62,259.17 152.14,259.86 151.85,260.73"/>
    </edge>
    <edge id=":b2_w1" function="walkingarea">
        <lane id=":b2_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.87" width="4.00" shape="155.25,241.70 155.25,239.70 153.75,238.20 151.75,238.20 151.85,239.27 152.14,240.14 152.62,240.82 153.31,241.31 154.18,241.60"/>
    </edge>
    <edge id=":b2_w2" function="walkingarea">
        <lane id=":b2_w2_0" index="0" allow="pedestrian" speed="2.78" length="1.80" width="4.00" shape="148.25,238.20 146.75,239.70 146.75,241.70 147.21,241.60 147.58,241.31 147.88,240.82 148.08,240.14 148.21,239.27"/>
    </edge>
    <edge id=":b2_w3" function="walkingarea">
        <lane id=":b2_w3_0" index="0" allow="pedestrian" speed="2.78" length="1.80" width="4.00" shape="146.75,258.30 146.75,260.30 148.25,261.80 148.21,260.73 148.08,259.86 147.88,259.17 147.58,258.69 147.21,258.40"/>
    </edge>
    <edge id=":b3_0" function="internal">
        <lane id=":b3_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="155.75,375.00 153.23,375.36 151.44,376.44 151.25,376.75"/>
    </edge>
    <edge id=":b3_1" function="internal">
        <lane id=":b3_1_0" index="0" disallow="pedestrian" speed="11.11" length="9.50" width="3.50" shape="155.75,375.00 146.25,375.00"/>
    </edge>
    <edge id=":b3_4" function="internal">
        <lane id=":b3_4_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="151.25,376.75 150.36,378.23 150.00,380.75"/>
    </edge>
    <edge id=":b3_2" function="internal">
        <lane id=":b3_2_0" index="0" disallow="pedestrian" speed="11.11" length="9.50" width="3.50" shape="150.00,371.25 150.00,380.75"/>
    </edge>
    <edge id=":b3_3" function="internal">
        <lane id=":b3_3_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="150.00,371.25 149.77,372.89 149.06,374.06 147.89,374.77 146.25,375.00"/>
    </edge>
    <edge id=":b3_c0" function="crossing" crossingEdges="b3_b4">
        <lane id=":b3_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="151.75,378.75 148.25,378.75" outlineShape="151.85,380.75 148.15,380.75 146.25,376.75 146.25,378.75 148.25,380.75 146.25,376.75 155.75,376.75 154.53,376.86 153.53,377.19 152.75,377.75 152.19,378.53 151.86,379.53"/>
    </edge>
    <edge id=":b3_c1" function="crossing" crossingEdges="c3_b3">
        <lane id=":b3_c1_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="153.75,373.25 153.75,376.75" outlineShape="155.75,373.25 155.75,376.75 151.75,380.75 153.75,380.75 155.75,378.75 155.75,376.75 151.75,380.75 151.75,371.25 151.86,371.86 152.19,372.36 152.75,372.75 153.53,373.03 154.53,373.19"/>
    </edge>
    <edge id=":b3_w0" function="walkingarea">
        <lane id=":b3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="151.75,380.75 153.75,380.75 155.75,378.75 155.75,376.75 154.53,376.86 153.53,377.19 152.75,377.75 152.19,378.53 151.86,379.53"/>
    </edge>
    <edge id=":b3_w1" function="walkingarea">
        <lane id=":b3_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="155.75,373.25 153.75,371.25 151.75,371.25 151.86,371.86 152.19,372.36 152.75,372.75 153.53,373.03 154.53,373.19"/>
    </edge>
    <edge id=":b3_w2" function="walkingarea">
        <lane id=":b3_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="146.25,376.75 146.25,378.75 148.25,380.75 148.19,379.53 148.03,378.53 147.75,377.75 147.36,377.19 146.86,376.86"/>
    </edge>
    <edge id=":b4_0" function="internal">
        <lane id=":b4_0_0" index="0" disallow="pedestrian" speed="13.89" length="9.50" width="3.25" shape="155.75,501.62 146.25,501.62"/>
    </edge>
    <edge id=":b4_1" function="internal">
        <lane id=":b4_1_0" index="0" disallow="pedestrian" speed="6.58" length="9.17" width="3.25" shape="150.00,492.75 150.36,495.21 151.44,496.97 153.23,498.02 155.75,498.38"/>
    </edge>
    <edge id=":b4_2" function="internal">
        <lane id=":b4_2_0" index="0" disallow="pedestrian" speed="7.00" length="10.52" width="3.25" shape="150.00,492.75 149.77,496.63 149.06,499.41 147.89,501.07 146.25,501.62"/>
    </edge>
    <edge id=":b4_3" function="internal">
        <lane id=":b4_3_0" index="0" disallow="pedestrian" speed="13.89" length="9.50" width="3.25" shape="146.25,498.38 155.75,498.38"/>
    </edge>
    <edge id=":b4_c0" function="crossing" crossingEdges="b4_c4 c4_b4">
        <lane id=":b4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="153.75,496.75 153.75,503.25" outlineShape="155.75,496.75 155.75,503.25 151.75,503.25 151.75,492.75 151.86,493.97 152.19,494.97 152.75,495.75 153.53,496.31 154.53,496.64"/>
    </edge>
    <edge id=":b4_c1" function="crossing" crossingEdges="b3_b4">
        <lane id=":b4_c1_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="148.25,494.75 151.75,494.75" outlineShape="148.15,492.75 151.85,492.75 155.75,496.75 155.75,494.75 153.75,492.75 151.75,492.75 155.75,496.75 146.25,496.75 146.86,496.64 147.36,496.31 147.75,495.75 148.03,494.97 148.19,493.97"/>
    </edge>
    <edge id=":b4_c2" function="crossing" crossingEdges="b4_a4 a4_b4">
        <lane id=":b4_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="148.25,503.25 148.25,496.75" outlineShape="146.25,503.25 146.25,496.75 146.86,496.64 147.36,496.31 147.75,495.75 148.03,494.97 148.12,494.40 150.25,496.75 150.25,503.25"/>
    </edge>
    <edge id=":b4_w0" function="walkingarea">
        <lane id=":b4_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="150.25,503.25 146.25,503.25 146.25,505.25 155.75,505.25 155.75,503.25 151.75,503.25"/>
    </edge>
    <edge id=":b4_w1" function="walkingarea">
        <lane id=":b4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="155.75,496.75 155.75,494.75 153.75,492.75 151.75,492.75 151.86,493.97 152.19,494.97 152.75,495.75 153.53,496.31 154.53,496.64"/>
    </edge>
    <edge id=":b4_w2" function="walkingarea">
        <lane id=":b4_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="148.25,492.75 146.25,494.75 146.25,496.75 146.86,496.64 147.36,496.31 147.75,495.75 148.03,494.97 148.19,493.97"/>
    </edge>
    <edge id=":c0_0" function="internal">
        <lane id=":c0_0_0" index="0" disallow="pedestrian" speed="6.53" length="4.79" width="3.25" shape="295.12,7.25 294.77,4.79 293.72,3.03 293.50,2.90"/>
    </edge>
    <edge id=":c0_1" function="internal">
        <lane id=":c0_1_0" index="0" disallow="pedestrian" speed="8.72" length="12.99" width="3.25" shape="298.38,7.25 299.13,3.37 301.41,0.59 305.20,-1.07 306.50,-1.21"/>
    </edge>
    <edge id=":c0_6" function="internal">
        <lane id=":c0_6_0" index="0" disallow="pedestrian" speed="6.53" length="4.28" width="3.25" shape="293.50,2.90 291.96,1.98 289.50,1.62"/>
    </edge>
    <edge id=":c0_7" function="internal">
        <lane id=":c0_7_0" index="0" disallow="pedestrian" speed="8.72" length="4.02" width="3.25" shape="306.50,-1.21 310.50,-1.62"/>
    </edge>
    <edge id=":c0_2" function="internal">
        <lane id=":c0_2_0" index="0" disallow="pedestrian" speed="6.53" length="4.79" width="3.25" shape="310.50,1.62 308.04,1.98 306.28,3.03 306.15,3.25"/>
    </edge>
    <edge id=":c0_3" function="internal">
        <lane id=":c0_3_0" index="0" disallow="pedestrian" speed="13.89" length="21.00" width="3.25" shape="310.50,1.62 289.50,1.62"/>
    </edge>
    <edge id=":c0_8" function="internal">
        <lane id=":c0_8_0" index="0" disallow="pedestrian" speed="6.53" length="4.28" width="3.25" shape="306.15,3.25 305.23,4.79 304.88,7.25"/>
    </edge>
    <edge id=":c0_4" function="internal">
        <lane id=":c0_4_0" index="0" disallow="pedestrian" speed="13.89" length="21.00" width="3.25" shape="289.50,-1.62 310.50,-1.62"/>
    </edge>
    <edge id=":c0_5" function="internal">
        <lane id=":c0_5_0" index="0" disallow="pedestrian" speed="8.72" length="5.67" width="3.25" shape="289.50,-1.62 294.80,-1.07 295.11,-0.94"/>
    </edge>
    <edge id=":c0_9" function="internal">
        <lane id=":c0_9_0" index="0" disallow="pedestrian" speed="8.72" length="11.35" width="3.25" shape="295.11,-0.94 298.59,0.59 300.87,3.37 301.62,7.25"/>
    </edge>
    <edge id=":c0_c0" function="crossing" crossingEdges="c0_c1 c1_c0">
        <lane id=":c0_c0_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="306.50,5.25 293.50,5.25" outlineShape="306.50,7.25 293.50,7.25 289.50,3.25 289.50,5.25 291.50,7.25 293.50,7.25 289.50,3.25 310.50,3.25 309.28,3.36 308.28,3.69 307.50,4.25 306.94,5.03 306.61,6.03"/>
    </edge>
    <edge id=":c0_c1" function="crossing" crossingEdges="c0_d0 d0_c0">
        <lane id=":c0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="308.50,-3.25 308.50,3.25" outlineShape="310.50,-3.25 310.50,3.25 309.28,3.36 308.28,3.69 307.50,4.25 306.94,5.03 306.83,5.36 306.50,3.25 306.50,-3.25"/>
    </edge>
    <edge id=":c0_c2" function="crossing" crossingEdges="c0_b0 b0_c0">
        <lane id=":c0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="291.50,3.25 291.50,-3.25" outlineShape="289.50,3.25 289.50,-3.25 293.50,-5.25 289.50,-5.25 289.50,-3.25 293.50,-3.25 293.50,3.25 293.17,5.36 293.06,5.03 292.50,4.25 291.72,3.69 290.72,3.36"/>
    </edge>
    <edge id=":c0_w0" function="walkingarea">
        <lane id=":c0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="289.50,3.25 289.50,5.25 291.50,7.25 293.50,7.25 293.39,6.03 293.06,5.03 292.50,4.25 291.72,3.69 290.72,3.36"/>
    </edge>
    <edge id=":c0_w1" function="walkingarea">
        <lane id=":c0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="306.50,7.25 308.50,7.25 310.50,5.25 310.50,3.25 309.28,3.36 308.28,3.69 307.50,4.25 306.94,5.03 306.61,6.03"/>
    </edge>
    <edge id=":c0_w2" function="walkingarea">
        <lane id=":c0_w2_0" index="0" allow="pedestrian" speed="2.78" length="13.42" width="4.00" shape="306.50,-3.25 310.50,-3.25 310.50,-5.25 289.50,-5.25 289.50,-3.25 293.50,-3.25"/>
    </edge>
    <edge id=":c1_0" function="internal">
        <lane id=":c1_0_0" index="0" disallow="pedestrian" speed="13.89" length="9.50" width="3.25" shape="295.12,128.75 295.12,119.25"/>
        <lane id=":c1_0_1" index="1" disallow="pedestrian" speed="13.89" length="9.50" width="3.25" shape="298.38,128.75 298.38,119.25"/>
    </edge>
    <edge id=":c1_2" function="internal">
        <lane id=":c1_2_0" index="0" disallow="pedestrian" speed="7.83" length="1.70" width="3.50" shape="298.38,128.75 299.09,127.21"/>
    </edge>
    <edge id=":c1_9" function="internal">
        <lane id=":c1_9_0" index="0" disallow="pedestrian" speed="7.83" length="11.83" width="3.50" shape="299.09,127.21 299.13,127.11 301.41,125.94 305.20,125.23 310.50,125.00"/>
    </edge>
    <edge id=":c1_3" function="internal">
        <lane id=":c1_3_0" index="0" disallow="pedestrian" speed="6.56" length="4.88" width="3.50" shape="304.88,119.25 305.23,121.77 306.28,123.56 306.50,123.70"/>
    </edge>
    <edge id=":c1_4" function="internal">
        <lane id=":c1_4_0" index="0" disallow="pedestrian" speed="13.89" length="9.50" width="3.25" shape="304.88,119.25 304.88,128.75"/>
        <lane id=":c1_4_1" index="1" disallow="pedestrian" speed="13.89" length="9.50" width="3.25" shape="301.62,119.25 301.62,128.75"/>
    </edge>
    <edge id=":c1_10" function="internal">
        <lane id=":c1_10_0" index="0" disallow="pedestrian" speed="6.56" length="4.29" width="3.50" shape="306.50,123.70 308.04,124.64 310.50,125.00"/>
    </edge>
    <edge id=":c1_6" function="internal">
        <lane id=":c1_6_0" index="0" disallow="pedestrian" speed="6.58" length="4.91" width="3.25" shape="289.50,125.00 291.96,124.64 293.72,123.56 293.90,123.25"/>
    </edge>
    <edge id=":c1_7" function="internal">
        <lane id=":c1_7_0" index="0" disallow="pedestrian" speed="11.11" length="21.00" width="3.50" shape="289.50,125.00 310.50,125.00"/>
    </edge>
    <edge id=":c1_8" function="internal">
        <lane id=":c1_8_0" index="0" disallow="pedestrian" speed="7.85" length="13.53" width="3.25" shape="289.50,125.00 294.80,125.23 298.59,125.94 300.87,127.11 301.62,128.75"/>
    </edge>
    <edge id=":c1_11" function="internal">
        <lane id=":c1_11_0" index="0" disallow="pedestrian" speed="6.58" length="4.26" width="3.25" shape="293.90,123.25 294.77,121.77 295.12,119.25"/>
    </edge>
    <edge id=":c1_c0" function="crossing" crossingEdges="c1_c2 c2_c1">
        <lane id=":c1_c0_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="306.50,126.75 293.50,126.75" outlineShape="306.50,128.75 293.50,128.75 293.39,128.14 293.06,127.64 292.50,127.25 291.72,126.97 291.15,126.88 293.50,124.75 306.50,124.75 308.85,126.88 308.28,126.97 307.50,127.25 306.94,127.64 306.61,128.14"/>
    </edge>
    <edge id=":c1_c1" function="crossing" crossingEdges="c1_d1">
        <lane id=":c1_c1_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="308.50,123.25 308.50,126.75" outlineShape="310.50,123.15 310.50,126.85 306.50,128.75 308.50,128.75 310.50,126.75 306.50,128.75 306.50,119.25 306.61,120.47 306.94,121.47 307.50,122.25 308.28,122.81 309.28,123.14"/>
    </edge>
    <edge id=":c1_c2" function="crossing" crossingEdges="c1_c0 c0_c1">
        <lane id=":c1_c2_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="293.50,121.25 306.50,121.25" outlineShape="293.50,119.25 306.50,119.25 310.50,123.25 310.50,121.25 308.50,119.25 306.50,119.25 310.50,123.25 289.50,123.25 290.72,123.14 291.72,122.81 292.50,122.25 293.06,121.47 293.39,120.47"/>
    </edge>
    <edge id=":c1_c3" function="crossing" crossingEdges="b1_c1">
        <lane id=":c1_c3_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="291.50,126.75 291.50,123.25" outlineShape="289.50,126.85 289.50,123.15 293.50,119.25 291.50,119.25 289.50,121.25 289.50,123.25 293.50,119.25 293.50,128.75 293.39,128.14 293.06,127.64 292.50,127.25 291.72,126.97 290.72,126.81"/>
    </edge>
    <edge id=":c1_w0" function="walkingarea">
        <lane id=":c1_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="289.50,126.75 291.50,128.75 293.50,128.75 293.39,128.14 293.06,127.64 292.50,127.25 291.72,126.97 290.72,126.81"/>
    </edge>
    <edge id=":c1_w1" function="walkingarea">
        <lane id=":c1_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="306.50,128.75 308.50,128.75 310.50,126.75 309.28,126.81 308.28,126.97 307.50,127.25 306.94,127.64 306.61,128.14"/>
    </edge>
    <edge id=":c1_w2" function="walkingarea">
        <lane id=":c1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="310.50,123.25 310.50,121.25 308.50,119.25 306.50,119.25 306.61,120.47 306.94,121.47 307.50,122.25 308.28,122.81 309.28,123.14"/>
    </edge>
    <edge id=":c1_w3" function="walkingarea">
        <lane id=":c1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="293.50,119.25 291.50,119.25 289.50,121.25 289.50,123.25 290.72,123.14 291.72,122.81 292.50,122.25 293.06,121.47 293.39,120.47"/>
    </edge>
    <edge id=":c2_0" function="internal">
        <lane id=":c2_0_0" index="0" allow="bicycle" speed="5.86" length="2.19" width="1.80" shape="294.40,261.80 294.12,259.88 294.00,259.67"/>
        <lane id=":c2_0_1" index="1" disallow="pedestrian" speed="6.74" length="5.03" width="3.25" shape="295.12,261.80 294.80,258.77 294.00,256.96"/>
    </edge>
    <edge id=":c2_2" function="internal">
        <lane id=":c2_2_0" index="0" disallow="pedestrian" speed="13.89" length="23.60" width="3.25" shape="295.12,261.80 295.12,238.20"/>
        <lane id=":c2_2_1" index="1" disallow="pedestrian" speed="13.89" length="23.60" width="3.25" shape="298.38,261.80 298.38,238.20"/>
    </edge>
    <edge id=":c2_4" function="internal">
        <lane id=":c2_4_0" index="0" disallow="pedestrian" speed="9.46" length="5.81" width="3.25" shape="298.38,261.80 299.09,256.03"/>
    </edge>
    <edge id=":c2_22" function="internal">
        <lane id=":c2_22_0" index="0" allow="bicycle" speed="5.86" length="4.91" width="1.80" shape="294.00,259.67 293.30,258.50 291.92,257.67 290.00,257.40"/>
        <lane id=":c2_22_1" index="1" disallow="pedestrian" speed="6.74" length="4.73" width="3.25" shape="294.00,256.96 293.84,256.61 292.24,255.31 290.00,254.88"/>
    </edge>
    <edge id=":c2_23" function="internal">
        <lane id=":c2_23_0" index="0" disallow="pedestrian" speed="9.46" length="14.41" width="3.25" shape="299.09,256.03 299.10,255.93 301.28,251.73 304.91,249.21 310.00,248.38"/>
    </edge>
    <edge id=":c2_5" function="internal">
        <lane id=":c2_5_0" index="0" allow="bicycle" speed="5.68" length="2.19" width="1.80" shape="310.00,257.40 308.08,257.68 307.87,257.80"/>
    </edge>
    <edge id=":c2_6" function="internal">
        <lane id=":c2_6_0" index="0" allow="bicycle" speed="13.89" length="20.00" width="1.80" shape="310.00,257.40 290.00,257.40"/>
    </edge>
    <edge id=":c2_7" function="internal">
        <lane id=":c2_7_0" index="0" disallow="pedestrian" speed="6.74" length="4.35" width="3.25" shape="310.00,254.88 307.76,255.31 306.16,256.61"/>
    </edge>
    <edge id=":c2_8" function="internal">
        <lane id=":c2_8_0" index="0" disallow="pedestrian" speed="13.89" length="20.00" width="3.25" shape="310.00,254.88 290.00,254.88"/>
        <lane id=":c2_8_1" index="1" disallow="pedestrian" speed="13.89" length="20.00" width="3.25" shape="310.00,251.62 290.00,251.62"/>
    </edge>
    <edge id=":c2_10" function="internal">
        <lane id=":c2_10_0" index="0" disallow="pedestrian" speed="9.46" length="4.53" width="3.25" shape="310.00,251.62 305.53,250.89"/>
    </edge>
    <edge id=":c2_24" function="internal">
        <lane id=":c2_24_0" index="0" allow="bicycle" speed="5.68" length="4.91" width="1.80" shape="307.87,257.80 306.70,258.50 305.88,259.88 305.60,261.80"/>
    </edge>
    <edge id=":c2_25" function="internal">
        <lane id=":c2_25_0" index="0" disallow="pedestrian" speed="6.74" length="5.41" width="3.25" shape="306.16,256.61 305.20,258.77 304.88,261.80"/>
    </edge>
    <edge id=":c2_26" function="internal">
        <lane id=":c2_26_0" index="0" disallow="pedestrian" speed="9.46" length="15.69" width="3.25" shape="305.53,250.89 304.91,250.79 301.28,248.27 299.10,244.07 298.38,238.20"/>
    </edge>
    <edge id=":c2_11" function="internal">
        <lane id=":c2_11_0" index="0" allow="bicycle" speed="5.86" length="2.19" width="1.80" shape="305.60,238.20 305.88,240.12 306.00,240.33"/>
        <lane id=":c2_11_1" index="1" disallow="pedestrian" speed="6.74" length="5.03" width="3.25" shape="304.88,238.20 305.20,241.23 306.00,243.04"/>
    </edge>
    <edge id=":c2_13" function="internal">
        <lane id=":c2_13_0" index="0" disallow="pedestrian" speed="13.89" length="23.60" width="3.25" shape="304.88,238.20 304.88,261.80"/>
        <lane id=":c2_13_1" index="1" disallow="pedestrian" speed="13.89" length="23.60" width="3.25" shape="301.62,238.20 301.62,261.80"/>
    </edge>
    <edge id=":c2_15" function="internal">
        <lane id=":c2_15_0" index="0" disallow="pedestrian" speed="9.46" length="5.81" width="3.25" shape="301.62,238.20 300.91,243.97"/>
    </edge>
    <edge id=":c2_27" function="internal">
        <lane id=":c2_27_0" index="0" allow="bicycle" speed="5.86" length="4.91" width="1.80" shape="306.00,240.33 306.70,241.50 308.08,242.32 310.00,242.60"/>
        <lane id=":c2_27_1" index="1" disallow="pedestrian" speed="6.74" length="4.73" width="3.25" shape="306.00,243.04 306.16,243.39 307.76,244.69 310.00,245.12"/>
    </edge>
    <edge id=":c2_28" function="internal">
        <lane id=":c2_28_0" index="0" disallow="pedestrian" speed="9.46" length="14.41" width="3.25" shape="300.91,243.97 300.90,244.07 298.72,248.27 295.09,250.79 290.00,251.62"/>
    </edge>
    <edge id=":c2_16" function="internal">
        <lane id=":c2_16_0" index="0" allow="bicycle" speed="5.68" length="2.19" width="1.80" shape="290.00,242.60 291.92,242.32 292.13,242.20"/>
    </edge>
    <edge id=":c2_17" function="internal">
        <lane id=":c2_17_0" index="0" allow="bicycle" speed="13.89" length="20.00" width="1.80" shape="290.00,242.60 310.00,242.60"/>
    </edge>
    <edge id=":c2_18" function="internal">
        <lane id=":c2_18_0" index="0" disallow="pedestrian" speed="6.74" length="4.35" width="3.25" shape="290.00,245.12 292.24,244.69 293.84,243.39"/>
    </edge>
    <edge id=":c2_19" function="internal">
        <lane id=":c2_19_0" index="0" disallow="pedestrian" speed="13.89" length="20.00" width="3.25" shape="290.00,245.12 310.00,245.12"/>
        <lane id=":c2_19_1" index="1" disallow="pedestrian" speed="13.89" length="20.00" width="3.25" shape="290.00,248.38 310.00,248.38"/>
    </edge>
    <edge id=":c2_21" function="internal">
        <lane id=":c2_21_0" index="0" disallow="pedestrian" speed="9.46" length="4.53" width="3.25" shape="290.00,248.38 294.47,249.11"/>
    </edge>
    <edge id=":c2_29" function="internal">
        <lane id=":c2_29_0" index="0" allow="bicycle" speed="5.68" length="4.91" width="1.80" shape="292.13,242.20 293.30,241.50 294.12,240.12 294.40,238.20"/>
    </edge>
    <edge id=":c2_30" function="internal">
        <lane id=":c2_30_0" index="0" disallow="pedestrian" speed="6.74" length="5.41" width="3.25" shape="293.84,243.39 294.80,241.23 295.12,238.20"/>
    </edge>
    <edge id=":c2_31" function="internal">
        <lane id=":c2_31_0" index="0" disallow="pedestrian" speed="9.46" length="15.69" width="3.25" shape="294.47,249.11 295.09,249.21 298.72,251.73 300.90,255.93 301.62,261.80"/>
    </edge>
    <edge id=":c2_c0" function="crossing" crossingEdges="c2_c3 c3_c2">
        <lane id=":c2_c0_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="306.50,259.80 293.50,259.80" outlineShape="306.50,261.80 293.50,261.80 293.40,260.73 293.11,259.86 292.62,259.17 291.94,258.69 291.28,258.47 293.50,257.80 306.50,257.80 308.72,258.47 308.06,258.69 307.38,259.17 306.89,259.86 306.60,260.73"/>
    </edge>
    <edge id=":c2_c1" function="crossing" crossingEdges="c2_d2 d2_c2">
        <lane id=":c2_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.60" width="4.00" shape="308.00,241.70 308.00,258.30" outlineShape="310.00,241.60 310.00,258.40 308.93,258.40 308.06,258.69 307.38,259.17 306.89,259.86 306.67,260.52 306.00,258.30 306.00,241.70 306.67,239.48 306.89,240.14 307.38,240.82 308.06,241.31 308.93,241.60"/>
    </edge>
    <edge id=":c2_c2" function="crossing" crossingEdges="c2_c1 c1_c2">
        <lane id=":c2_c2_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="293.50,240.20 306.50,240.20" outlineShape="293.50,238.20 306.50,238.20 306.60,239.27 306.89,240.14 307.38,240.82 308.06,241.31 308.72,241.53 306.50,242.20 293.50,242.20 291.28,241.53 291.94,241.31 292.62,240.82 293.11,240.14 293.40,239.27"/>
    </edge>
    <edge id=":c2_c3" function="crossing" crossingEdges="c2_b2 b2_c2">
        <lane id=":c2_c3_0" index="0" allow="pedestrian" speed="2.78" length="16.60" width="4.00" shape="292.00,258.30 292.00,241.70" outlineShape="290.00,258.40 290.00,241.60 291.07,241.60 291.94,241.31 292.62,240.82 293.11,240.14 293.33,239.48 294.00,241.70 294.00,258.30 293.33,260.52 293.11,259.86 292.62,259.17 291.94,258.69 291.07,258.40"/>
    </edge>
    <edge id=":c2_w0" function="walkingarea">
        <lane id=":c2_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.87" width="4.00" shape="290.00,258.30 290.00,260.30 291.50,261.80 293.50,261.80 293.40,260.73 293.11,259.86 292.62,259.17 291.94,258.69 291.07,258.40"/>
    </edge>
    <edge id=":c2_w1" function="walkingarea">
        <lane id=":c2_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.87" width="4.00" shape="306.50,261.80 308.50,261.80 310.00,260.30 310.00,258.30 308.93,258.40 308.06,258.69 307.38,259.17 306.89,259.86 306.60,260.73"/>
    </edge>
    <edge id=":c2_w2" function="walkingarea">
        <lane id=":c2_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.87" width="4.00" shape="310.00,241.70 310.00,239.70 308.50,238.20 306.50,238.20 306.60,239.27 306.89,240.14 307.38,240.82 308.06,241.31 308.93,241.60"/>
    </edge>
    <edge id=":c2_w3" function="walkingarea">
        <lane id=":c2_w3_0" index="0" allow="pedestrian" speed="2.78" length="2.87" width="4.00" shape="293.50,238.20 291.50,238.20 290.00,239.70 290.00,241.70 291.07,241.60 291.94,241.31 292.62,240.82 293.11,240.14 293.40,239.27"/>
    </edge>
    <edge id=":c3_0" function="internal">
        <lane id=":c3_0_0" index="0" disallow="pedestrian" speed="6.56" length="4.88" width="3.50" shape="295.12,380.75 294.77,378.23 293.72,376.44 293.50,376.30"/>
    </edge>
    <edge id=":c3_1" function="internal">
        <lane id=":c3_1_0" index="0" disallow="pedestrian" speed="13.89" length="9.50" width="3.25" shape="295.12,380.75 295.12,371.25"/>
        <lane id=":c3_1_1" index="1" disallow="pedestrian" speed="13.89" length="9.50" width="3.25" shape="298.38,380.75 298.38,371.25"/>
    </edge>
    <edge id=":c3_9" function="internal">
        <lane id=":c3_9_0" index="0" disallow="pedestrian" speed="6.56" length="4.29" width="3.50" shape="293.50,376.30 291.96,375.36 289.50,375.00"/>
    </edge>
    <edge id=":c3_3" function="internal">
        <lane id=":c3_3_0" index="0" disallow="pedestrian" speed="6.58" length="4.91" width="3.25" shape="310.50,375.00 308.04,375.36 306.28,376.44 306.10,376.75"/>
    </edge>
    <edge id=":c3_4" function="internal">
        <lane id=":c3_4_0" index="0" disallow="pedestrian" speed="11.11" length="21.00" width="3.50" shape="310.50,375.00 289.50,375.00"/>
    </edge>
    <edge id=":c3_5" function="internal">
        <lane id=":c3_5_0" index="0" disallow="pedestrian" speed="7.85" length="13.53" width="3.25" shape="310.50,375.00 305.20,374.77 301.41,374.06 299.13,372.89 298.38,371.25"/>
    </edge>
    <edge id=":c3_10" function="internal">
        <lane id=":c3_10_0" index="0" disallow="pedestrian" speed="6.58" length="4.26" width="3.25" shape="306.10,376.75 305.23,378.23 304.88,380.75"/>
    </edge>
    <edge id=":c3_6" function="internal">
        <lane id=":c3_6_0" index="0" disallow="pedestrian" speed="13.89" length="9.50" width="3.25" shape="304.88,371.25 304.88,380.75"/>
        <lane id=":c3_6_1" index="1" disallow="pedestrian" speed="13.89" length="9.50" width="3.25" shape="301.62,371.25 301.62,380.75"/>
    </edge>
    <edge id=":c3_8" function="internal">
        <lane id=":c3_8_0" index="0" disallow="pedestrian" speed="7.83" length="1.70" width="3.50" shape="301.62,371.25 300.91,372.79"/>
    </edge>
    <edge id=":c3_11" function="internal">
        <lane id=":c3_11_0" index="0" disallow="pedestrian" speed="7.83" length="11.83" width="3.50" shape="300.91,372.79 300.87,372.89 298.59,374.06 294.80,374.77 289.50,375.00"/>
    </edge>
    <edge id=":c3_c0" function="crossing" crossingEdges="c3_c4 c4_c3">
        <lane id=":c3_c0_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="306.50,378.75 293.50,378.75" outlineShape="306.50,380.75 293.50,380.75 289.50,376.75 289.50,378.75 291.50,380.75 293.50,380.75 289.50,376.75 310.50,376.75 309.28,376.86 308.28,377.19 307.50,377.75 306.94,378.53 306.61,379.53"/>
    </edge>
    <edge id=":c3_c1" function="crossing" crossingEdges="d3_c3">
        <lane id=":c3_c1_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="308.50,373.25 308.50,376.75" outlineShape="310.50,373.25 310.50,376.75 306.50,380.75 308.50,380.75 310.50,378.75 310.50,376.75 306.50,380.75 306.50,371.25 306.61,371.86 306.94,372.36 307.50,372.75 308.28,373.03 309.28,373.19"/>
    </edge>
    <edge id=":c3_c2" function="crossing" crossingEdges="c3_c2 c2_c3">
        <lane id=":c3_c2_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="293.50,373.25 306.50,373.25" outlineShape="293.50,371.25 306.50,371.25 306.61,371.86 306.94,372.36 307.50,372.75 308.28,373.03 308.85,373.12 306.50,375.25 293.50,375.25 291.15,373.12 291.72,373.03 292.50,372.75 293.06,372.36 293.39,371.86"/>
    </edge>
    <edge id=":c3_c3" function="crossing" crossingEdges="c3_b3">
        <lane id=":c3_c3_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="291.50,376.75 291.50,373.25" outlineShape="289.50,376.75 289.50,373.25 293.50,371.25 291.50,371.25 289.50,373.25 293.50,371.25 293.50,380.75 293.39,379.53 293.06,378.53 292.50,377.75 291.72,377.19 290.72,376.86"/>
    </edge>
    <edge id=":c3_w0" function="walkingarea">
        <lane id=":c3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="289.50,376.75 289.50,378.75 291.50,380.75 293.50,380.75 293.39,379.53 293.06,378.53 292.50,377.75 291.72,377.19 290.72,376.86"/>
    </edge>
    <edge id=":c3_w1" function="walkingarea">
        <lane id=":c3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="306.50,380.75 308.50,380.75 310.50,378.75 310.50,376.75 309.28,376.86 308.28,377.19 307.50,377.75 306.94,378.53 306.61,379.53"/>
    </edge>
    <edge id=":c3_w2" function="walkingarea">
        <lane id=":c3_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="310.50,373.25 308.50,371.25 306.50,371.25 306.61,371.86 306.94,372.36 307.50,372.75 308.28,373.03 309.28,373.19"/>
    </edge>
    <edge id=":c3_w3" function="walkingarea">
        <lane id=":c3_w3_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="293.50,371.25 291.50,371.25 289.50,373.25 290.72,373.19 291.72,373.03 292.50,372.75 293.06,372.36 293.39,371.86"/>
    </edge>
    <edge id=":c4_0" function="internal">
        <lane id=":c4_0_0" index="0" disallow="pedestrian" speed="13.89" length="21.00" width="3.25" shape="310.50,501.62 289.50,501.62"/>
    </edge>
    <edge id=":c4_1" function="internal">
        <lane id=":c4_1_0" index="0" disallow="pedestrian" speed="8.72" length="5.67" width="3.25" shape="310.50,501.62 305.20,501.07 304.89,500.94"/>
    </edge>
    <edge id=":c4_6" function="internal">
        <lane id=":c4_6_0" index="0" disallow="pedestrian" speed="8.72" length="11.35" width="3.25" shape="304.89,500.94 301.41,499.41 299.13,496.63 298.38,492.75"/>
    </edge>
    <edge id=":c4_2" function="internal">
        <lane id=":c4_2_0" index="0" disallow="pedestrian" speed="6.53" length="4.79" width="3.25" shape="304.88,492.75 305.23,495.21 306.28,496.97 306.50,497.10"/>
    </edge>
    <edge id=":c4_3" function="internal">
        <lane id=":c4_3_0" index="0" disallow="pedestrian" speed="8.72" length="12.99" width="3.25" shape="301.62,492.75 300.87,496.63 298.59,499.41 294.80,501.07 293.50,501.21"/>
    </edge>
    <edge id=":c4_7" function="internal">
        <lane id=":c4_7_0" index="0" disallow="pedestrian" speed="6.53" length="4.28" width="3.25" shape="306.50,497.10 308.04,498.02 310.50,498.38"/>
    </edge>
    <edge id=":c4_8" function="internal">
        <lane id=":c4_8_0" index="0" disallow="pedestrian" speed="8.72" length="4.02" width="3.25" shape="293.50,501.21 289.50,501.62"/>
    </edge>
    <edge id=":c4_4" function="internal">
        <lane id=":c4_4_0" index="0" disallow="pedestrian" speed="6.53" length="4.79" width="3.25" shape="289.50,498.38 291.96,498.02 293.72,496.97 293.85,496.75"/>
    </edge>
    <edge id=":c4_5" function="internal">
        <lane id=":c4_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.00" width="3.25" shape="289.50,498.38 310.50,498.38"/>
    </edge>
    <edge id=":c4_9" function="internal">
        <lane id=":c4_9_0" index="0" disallow="pedestrian" speed="6.53" length="4.28" width="3.25" shape="293.85,496.75 294.77,495.21 295.12,492.75"/>
    </edge>
    <edge id=":c4_c0" function="crossing" crossingEdges="c4_d4 d4_c4">
        <lane id=":c4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="308.50,496.75 308.50,503.25" outlineShape="310.50,496.75 310.50,503.25 306.50,503.25 306.50,492.75 306.61,493.97 306.94,494.97 307.50,495.75 308.28,496.31 309.28,496.64"/>
    </edge>
    <edge id=":c4_c1" function="crossing" crossingEdges="c4_c3 c3_c4">
        <lane id=":c4_c1_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="293.50,494.75 306.50,494.75" outlineShape="293.50,492.75 306.50,492.75 310.50,496.75 310.50,494.75 308.50,492.75 306.50,492.75 310.50,496.75 289.50,496.75 290.72,496.64 291.72,496.31 292.50,495.75 293.06,494.97 293.39,493.97"/>
    </edge>
    <edge id=":c4_c2" function="crossing" crossingEdges="c4_b4 b4_c4">
        <lane id=":c4_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="291.50,503.25 291.50,496.75" outlineShape="289.50,503.25 289.50,496.75 293.50,492.75 291.50,492.75 289.50,494.75 289.50,496.75 293.50,492.75 293.50,503.25"/>
    </edge>
    <edge id=":c4_w0" function="walkingarea">
        <lane id=":c4_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.42" width="4.00" shape="293.50,503.25 289.50,503.25 289.50,505.25 310.50,505.25 310.50,503.25 306.50,503.25"/>
    </edge>
    <edge id=":c4_w1" function="walkingarea">
        <lane id=":c4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="310.50,496.75 310.50,494.75 308.50,492.75 306.50,492.75 306.61,493.97 306.94,494.97 307.50,495.75 308.28,496.31 309.28,496.64"/>
    </edge>
    <edge id=":c4_w2" function="walkingarea">
        <lane id=":c4_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="293.50,492.75 291.50,492.75 289.50,494.75 289.50,496.75 290.72,496.64 291.72,496.31 292.50,495.75 293.06,494.97 293.39,493.97"/>
    </edge>
    <edge id=":d0_0" function="internal">
        <lane id=":d0_0_0" index="0" disallow="pedestrian" speed="6.58" length="9.17" width="3.25" shape="450.00,7.25 449.64,4.79 448.56,3.03 446.77,1.98 444.25,1.62"/>
    </edge>
    <edge id=":d0_1" function="internal">
        <lane id=":d0_1_0" index="0" disallow="pedestrian" speed="7.00" length="10.52" width="3.25" shape="450.00,7.25 450.23,3.37 450.94,0.59 452.11,-1.07 453.75,-1.62"/>
    </edge>
    <edge id=":d0_2" function="internal">
        <lane id=":d0_2_0" index="0" disallow="pedestrian" speed="13.89" length="9.50" width="3.25" shape="453.75,1.62 444.25,1.62"/>
    </edge>
    <edge id=":d0_3" function="internal">
        <lane id=":d0_3_0" index="0" disallow="pedestrian" speed="13.89" length="9.50" width="3.25" shape="444.25,-1.62 453.75,-1.62"/>
    </edge>
    <edge id=":d0_c0" function="crossing" crossingEdges="d1_d0">
        <lane id=":d0_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="451.75,5.25 448.25,5.25" outlineShape="451.75,7.25 448.25,7.25 444.25,3.25 444.25,5.25 446.25,7.25 448.25,7.25 444.25,3.25 453.75,3.25 453.14,3.36 452.64,3.69 452.25,4.25 451.97,5.03 451.81,6.03"/>
    </edge>
    <edge id=":d0_c1" function="crossing" crossingEdges="d0_e0 e0_d0">
        <lane id=":d0_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="451.75,-3.25 451.75,3.25" outlineShape="453.75,-3.25 453.75,3.25 453.14,3.36 452.64,3.69 452.25,4.25 451.97,5.03 451.88,5.60 449.75,3.25 449.75,-3.25"/>
    </edge>
    <edge id=":d0_c2" function="crossing" crossingEdges="d0_c0 c0_d0">
        <lane id=":d0_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="446.25,3.25 446.25,-3.25" outlineShape="444.25,3.25 444.25,-3.25 448.25,-5.25 444.25,-5.25 444.25,-3.25 448.25,-3.25 448.25,3.25 447.92,5.36 447.81,5.03 447.25,4.25 446.47,3.69 445.47,3.36"/>
    </edge>
    <edge id=":d0_w0" function="walkingarea">
        <lane id=":d0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="444.25,3.25 444.25,5.25 446.25,7.25 448.25,7.25 448.14,6.03 447.81,5.03 447.25,4.25 446.47,3.69 445.47,3.36"/>
    </edge>
    <edge id=":d0_w1" function="walkingarea">
        <lane id=":d0_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="451.75,7.25 453.75,5.25 453.75,3.25 453.14,3.36 452.64,3.69 452.25,4.25 451.97,5.03 451.81,6.03"/>
    </edge>
    <edge id=":d0_w2" function="walkingarea">
        <lane id=":d0_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="449.75,-3.25 453.75,-3.25 453.75,-5.25 444.25,-5.25 444.25,-3.25 448.25,-3.25"/>
    </edge>
    <edge id=":d1_0" function="internal">
        <lane id=":d1_0_0" index="0" disallow="pedestrian" speed="11.11" length="9.50" width="3.50" shape="450.00,128.75 450.00,119.25"/>
    </edge>
    <edge id=":d1_1" function="internal">
        <lane id=":d1_1_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="450.00,128.75 450.23,127.11 450.94,125.94 452.11,125.23 453.75,125.00"/>
    </edge>
    <edge id=":d1_2" function="internal">
        <lane id=":d1_2_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="444.25,125.00 446.77,124.64 448.56,123.56 448.75,123.25"/>
    </edge>
    <edge id=":d1_3" function="internal">
        <lane id=":d1_3_0" index="0" disallow="pedestrian" speed="11.11" length="9.50" width="3.50" shape="444.25,125.00 453.75,125.00"/>
    </edge>
    <edge id=":d1_4" function="internal">
        <lane id=":d1_4_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="448.75,123.25 449.64,121.77 450.00,119.25"/>
    </edge>
    <edge id=":d1_c0" function="crossing" crossingEdges="d1_d0">
        <lane id=":d1_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="448.25,121.25 451.75,121.25" outlineShape="448.25,119.25 451.75,119.25 453.75,123.25 453.75,121.25 451.75,119.25 453.75,123.25 444.25,123.25 445.47,123.14 446.47,122.81 447.25,122.25 447.81,121.47 448.14,120.47"/>
    </edge>
    <edge id=":d1_c1" function="crossing" crossingEdges="c1_d1">
        <lane id=":d1_c1_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="446.25,126.75 446.25,123.25" outlineShape="444.25,126.85 444.25,123.15 448.25,119.25 446.25,119.25 444.25,121.25 444.25,123.25 448.25,119.25 448.25,128.75 448.14,128.14 447.81,127.64 447.25,127.25 446.47,126.97 445.47,126.81"/>
    </edge>
    <edge id=":d1_w0" function="walkingarea">
        <lane id=":d1_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="444.25,126.75 446.25,128.75 448.25,128.75 448.14,128.14 447.81,127.64 447.25,127.25 446.47,126.97 445.47,126.81"/>
    </edge>
    <edge id=":d1_w1" function="walkingarea">
        <lane id=":d1_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="453.75,123.25 453.75,121.25 451.75,119.25 451.81,120.47 451.97,121.47 452.25,122.25 452.64,122.81 453.14,123.14"/>
    </edge>
    <edge id=":d1_w2" function="walkingarea">
        <lane id=":d1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="448.25,119.25 446.25,119.25 444.25,121.25 444.25,123.25 445.47,123.14 446.47,122.81 447.25,122.25 447.81,121.47 448.14,120.47"/>
    </edge>
    <edge id=":d2_0" function="internal">
        <lane id=":d2_0_0" index="0" allow="bicycle" speed="5.88" length="2.19" width="1.80" shape="449.15,261.80 448.88,259.88 448.75,259.67"/>
        <lane id=":d2_0_1" index="1" disallow="pedestrian" speed="6.80" length="5.27" width="3.25" shape="450.00,261.80 449.67,258.77 448.75,256.74"/>
    </edge>
    <edge id=":d2_2" function="internal">
        <lane id=":d2_2_0" index="0" disallow="pedestrian" speed="11.11" length="23.60" width="3.50" shape="450.00,261.80 450.00,238.20"/>
    </edge>
    <edge id=":d2_3" function="internal">
        <lane id=":d2_3_0" index="0" disallow="pedestrian" speed="8.10" length="14.48" width="3.25" shape="450.00,261.80 450.20,255.93 450.81,251.73 451.83,249.21 453.25,248.38"/>
    </edge>
    <edge id=":d2_13" function="internal">
        <lane id=":d2_13_0" index="0" allow="bicycle" speed="5.88" length="4.91" width="1.80" shape="448.75,259.67 448.05,258.50 446.67,257.67 444.75,257.40"/>
        <lane id=":d2_13_1" index="1" disallow="pedestrian" speed="6.80" length="4.58" width="3.25" shape="448.75,256.74 448.69,256.61 447.05,255.31 444.75,254.88"/>
    </edge>
    <edge id=":d2_4" function="internal">
        <lane id=":d2_4_0" index="0" allow="bicycle" speed="13.89" length="8.50" width="1.80" shape="453.25,257.40 444.75,257.40"/>
        <lane id=":d2_4_1" index="1" disallow="pedestrian" speed="13.89" length="8.50" width="3.25" shape="453.25,254.88 444.75,254.88"/>
        <lane id=":d2_4_2" index="2" disallow="pedestrian" speed="13.89" length="8.50" width="3.25" shape="453.25,251.62 444.75,251.62"/>
    </edge>
    <edge id=":d2_7" function="internal">
        <lane id=":d2_7_0" index="0" disallow="pedestrian" speed="8.08" length="1.52" width="3.50" shape="453.25,251.62 451.94,250.85"/>
    </edge>
    <edge id=":d2_14" function="internal">
        <lane id=":d2_14_0" index="0" disallow="pedestrian" speed="8.08" length="12.96" width="3.50" shape="451.94,250.85 451.83,250.79 450.81,248.27 450.20,244.07 450.00,238.20"/>
    </edge>
    <edge id=":d2_8" function="internal">
        <lane id=":d2_8_0" index="0" allow="bicycle" speed="5.68" length="2.19" width="1.80" shape="444.75,242.60 446.67,242.32 446.88,242.20"/>
    </edge>
    <edge id=":d2_9" function="internal">
        <lane id=":d2_9_0" index="0" allow="bicycle" speed="13.89" length="8.50" width="1.80" shape="444.75,242.60 453.25,242.60"/>
    </edge>
    <edge id=":d2_10" function="internal">
        <lane id=":d2_10_0" index="0" disallow="pedestrian" speed="6.77" length="4.43" width="3.50" shape="444.75,245.12 447.05,244.69 448.69,243.39"/>
    </edge>
    <edge id=":d2_11" function="internal">
        <lane id=":d2_11_0" index="0" disallow="pedestrian" speed="13.89" length="8.50" width="3.25" shape="444.75,245.12 453.25,245.12"/>
        <lane id=":d2_11_1" index="1" disallow="pedestrian" speed="13.89" length="8.50" width="3.25" shape="444.75,248.38 453.25,248.38"/>
    </edge>
    <edge id=":d2_15" function="internal">
        <lane id=":d2_15_0" index="0" allow="bicycle" speed="5.68" length="4.91" width="1.80" shape="446.88,242.20 448.05,241.50 448.88,240.12 449.15,238.20"/>
    </edge>
    <edge id=":d2_16" function="internal">
        <lane id=":d2_16_0" index="0" disallow="pedestrian" speed="6.77" length="5.42" width="3.50" shape="448.69,243.39 449.67,241.23 450.00,238.20"/>
    </edge>
    <edge id=":d2_c0" function="crossing" crossingEdges="d3_d2">
        <lane id=":d2_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="451.75,259.80 448.25,259.80" outlineShape="451.75,261.80 448.25,261.80 448.15,260.73 447.86,259.86 447.38,259.17 446.69,258.69 446.03,258.47 448.25,257.80 451.75,257.80 453.25,258.30 452.79,258.40 452.42,258.69 452.12,259.17 451.92,259.86 451.79,260.73"/>
    </edge>
    <edge id=":d2_c1" function="crossing" crossingEdges="d2_e2 e2_d2">
        <lane id=":d2_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.60" width="4.00" shape="451.25,241.70 451.25,258.30" outlineShape="453.25,241.60 453.25,258.40 452.79,258.40 452.42,258.69 452.12,259.17 451.92,259.86 451.80,260.66 449.25,258.30 449.25,241.70 451.80,239.34 451.92,240.14 452.12,240.82 452.42,241.31 452.79,241.60"/>
    </edge>
    <edge id=":d2_c2" function="crossing" crossingEdges="d2_d1">
        <lane id=":d2_c2_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="448.25,240.20 451.75,240.20" outlineShape="448.25,238.20 451.75,238.20 453.25,241.70 453.25,239.70 451.75,238.20 451.75,242.20 448.25,242.20 446.03,241.53 446.69,241.31 447.38,240.82 447.86,240.14 448.15,239.27"/>
    </edge>
    <edge id=":d2_c3" function="crossing" crossingEdges="d2_c2 c2_d2">
        <lane id=":d2_c3_0" index="0" allow="pedestrian" speed="2.78" length="16.60" width="4.00" shape="446.75,258.30 446.75,241.70" outlineShape="444.75,258.40 444.75,241.60 445.82,241.60 446.69,241.31 447.38,240.82 447.86,240.14 448.08,239.48 448.75,241.70 448.75,258.30 448.08,260.52 447.86,259.86 447.38,259.17 446.69,258.69 445.82,258.40"/>
    </edge>
    <edge id=":d2_w0" function="walkingarea">
        <lane id=":d2_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.87" width="4.00" shape="444.75,258.30 444.75,260.30 446.25,261.80 448.25,261.80 448.15,260.73 447.86,259.86 447.38,259.17 446.69,258.69 445.82,258.40"/>
    </edge>
    <edge id=":d2_w1" function="walkingarea">
        <lane id=":d2_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.80" width="4.00" shape="451.75,261.80 453.25,260.30 453.25,258.30 452.79,258.40 452.42,258.69 452.12,259.17 451.92,259.86 451.79,260.73"/>
    </edge>
    <edge id=":d2_w2" function="walkingarea">
        <lane id=":d2_w2_0" index="0" allow="pedestrian" speed="2.78" length="1.80" width="4.00" shape="453.25,241.70 453.25,239.70 451.75,238.20 451.79,239.27 451.92,240.14 452.12,240.82 452.42,241.31 452.79,241.60"/>
    </edge>
    <edge id=":d2_w3" function="walkingarea">
        <lane id=":d2_w3_0" index="0" allow="pedestrian" speed="2.78" length="2.87" width="4.00" shape="448.25,238.20 446.25,238.20 444.75,239.70 444.75,241.70 445.82,241.60 446.69,241.31 447.38,240.82 447.86,240.14 448.15,239.27"/>
    </edge>
    <edge id=":d3_0" function="internal">
        <lane id=":d3_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="450.00,380.75 449.64,378.23 448.56,376.44 448.25,376.25"/>
    </edge>
    <edge id=":d3_1" function="internal">
        <lane id=":d3_1_0" index="0" disallow="pedestrian" speed="11.11" length="9.50" width="3.50" shape="450.00,380.75 450.00,371.25"/>
    </edge>
    <edge id=":d3_4" function="internal">
        <lane id=":d3_4_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="448.25,376.25 446.77,375.36 444.25,375.00"/>
    </edge>
    <edge id=":d3_2" function="internal">
        <lane id=":d3_2_0" index="0" disallow="pedestrian" speed="11.11" length="9.50" width="3.50" shape="453.75,375.00 444.25,375.00"/>
    </edge>
    <edge id=":d3_3" function="internal">
        <lane id=":d3_3_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="453.75,375.00 452.11,374.77 450.94,374.06 450.23,372.89 450.00,371.25"/>
    </edge>
    <edge id=":d3_c0" function="crossing" crossingEdges="d4_d3">
        <lane id=":d3_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="451.75,378.75 448.25,378.75" outlineShape="451.75,380.75 448.25,380.75 444.25,376.75 444.25,378.75 446.25,380.75 448.25,380.75 444.25,376.75 453.75,376.75 453.14,376.86 452.64,377.19 452.25,377.75 451.97,378.53 451.81,379.53"/>
    </edge>
    <edge id=":d3_c1" function="crossing" crossingEdges="d3_c3">
        <lane id=":d3_c1_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="446.25,376.75 446.25,373.25" outlineShape="444.25,376.75 444.25,373.25 448.25,371.25 446.25,371.25 444.25,373.25 448.25,371.25 448.25,380.75 448.14,379.53 447.81,378.53 447.25,377.75 446.47,377.19 445.47,376.86"/>
    </edge>
    <edge id=":d3_w0" function="walkingarea">
        <lane id=":d3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="444.25,376.75 444.25,378.75 446.25,380.75 448.25,380.75 448.14,379.53 447.81,378.53 447.25,377.75 446.47,377.19 445.47,376.86"/>
    </edge>
    <edge id=":d3_w1" function="walkingarea">
        <lane id=":d3_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="451.75,380.75 453.75,378.75 453.75,376.75 453.14,376.86 452.64,377.19 452.25,377.75 451.97,378.53 451.81,379.53"/>
    </edge>
    <edge id=":d3_w2" function="walkingarea">
        <lane id=":d3_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="448.25,371.25 446.25,371.25 444.25,373.25 445.47,373.19 446.47,373.03 447.25,372.75 447.81,372.36 448.14,371.86"/>
    </edge>
    <edge id=":d4_0" function="internal">
        <lane id=":d4_0_0" index="0" disallow="pedestrian" speed="13.89" length="9.50" width="3.25" shape="453.75,501.62 444.25,501.62"/>
    </edge>
    <edge id=":d4_1" function="internal">
        <lane id=":d4_1_0" index="0" disallow="pedestrian" speed="6.98" length="1.73" width="3.50" shape="453.75,501.62 452.11,501.07"/>
    </edge>
    <edge id=":d4_4" function="internal">
        <lane id=":d4_4_0" index="0" disallow="pedestrian" speed="6.98" length="8.79" width="3.50" shape="452.11,501.07 450.94,499.41 450.23,496.63 450.00,492.75"/>
    </edge>
    <edge id=":d4_2" function="internal">
        <lane id=":d4_2_0" index="0" disallow="pedestrian" speed="6.56" length="4.88" width="3.50" shape="444.25,498.38 446.77,498.02 448.56,496.97 448.70,496.75"/>
    </edge>
    <edge id=":d4_3" function="internal">
        <lane id=":d4_3_0" index="0" disallow="pedestrian" speed="13.89" length="9.50" width="3.25" shape="444.25,498.38 453.75,498.38"/>
    </edge>
    <edge id=":d4_5" function="internal">
        <lane id=":d4_5_0" index="0" disallow="pedestrian" speed="6.56" length="4.29" width="3.50" shape="448.70,496.75 449.64,495.21 450.00,492.75"/>
    </edge>
    <edge id=":d4_c0" function="crossing" crossingEdges="d4_e4 e4_d4">
        <lane id=":d4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="451.75,496.75 451.75,503.25" outlineShape="453.75,496.75 453.75,503.25 449.75,505.25 453.75,505.25 453.75,503.25 449.75,503.25 449.75,496.75 451.88,494.40 451.97,494.97 452.25,495.75 452.64,496.31 453.14,496.64"/>
    </edge>
    <edge id=":d4_c1" function="crossing" crossingEdges="d4_d3">
        <lane id=":d4_c1_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="448.25,494.75 451.75,494.75" outlineShape="448.25,492.75 451.75,492.75 453.75,496.75 453.75,494.75 451.75,492.75 453.75,496.75 444.25,496.75 445.47,496.64 446.47,496.31 447.25,495.75 447.81,494.97 448.14,493.97"/>
    </edge>
    <edge id=":d4_c2" function="crossing" crossingEdges="d4_c4 c4_d4">
        <lane id=":d4_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="446.25,503.25 446.25,496.75" outlineShape="444.25,503.25 444.25,496.75 448.25,492.75 446.25,492.75 444.25,494.75 444.25,496.75 448.25,492.75 448.25,503.25"/>
    </edge>
    <edge id=":d4_w0" function="walkingarea">
        <lane id=":d4_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="448.25,503.25 444.25,503.25 444.25,505.25 453.75,505.25 453.75,503.25 449.75,503.25"/>
    </edge>
    <edge id=":d4_w1" function="walkingarea">
        <lane id=":d4_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="453.75,496.75 453.75,494.75 451.75,492.75 451.81,493.97 451.97,494.97 452.25,495.75 452.64,496.31 453.14,496.64"/>
    </edge>
    <edge id=":d4_w2" function="walkingarea">
        <lane id=":d4_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="448.25,492.75 446.25,492.75 444.25,494.75 444.25,496.75 445.47,496.64 446.47,496.31 447.25,495.75 447.81,494.97 448.14,493.97"/>
    </edge>
    <edge id=":e0_0" function="internal">
        <lane id=":e0_0_0" index="0" disallow="pedestrian" speed="5.39" length="5.85" width="3.25" shape="598.38,5.25 598.15,3.66 597.47,2.53 596.34,1.85 594.75,1.62"/>
    </edge>
    <edge id=":e0_1" function="internal">
        <lane id=":e0_1_0" index="0" disallow="pedestrian" speed="7.15" length="11.09" width="3.25" shape="594.75,-1.62 597.76,-1.20 599.91,0.09 601.20,2.24 601.62,5.25"/>
    </edge>
    <edge id=":e0_c0" function="crossing" crossingEdges="e0_e1 e1_e0">
        <lane id=":e0_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="603.25,3.25 596.75,3.25" outlineShape="603.25,5.25 596.75,5.25 594.75,3.25 594.75,5.25 596.70,5.25 596.75,1.25 603.25,1.25 604.69,1.25 604.08,-0.58 602.62,-2.62 600.58,-4.08 597.96,-4.96 594.75,-5.25 594.75,-3.25 597.35,-3.01 599.47,-2.31 601.12,-1.12 602.31,0.53 603.01,2.65"/>
    </edge>
    <edge id=":e0_w0" function="walkingarea">
        <lane id=":e0_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="594.75,3.25 594.75,5.25 596.75,5.25 596.69,4.64 596.53,4.14 596.25,3.75 595.86,3.47 595.36,3.31"/>
    </edge>
    <edge id=":e0_w1" function="walkingarea">
        <lane id=":e0_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.00" width="4.00" shape="603.25,5.25 605.25,5.25 604.96,2.04 604.08,-0.58 602.62,-2.62 600.58,-4.08 597.96,-4.96 594.75,-5.25 594.75,-3.25 597.35,-3.01 599.47,-2.31 601.12,-1.12 602.31,0.53 603.01,2.65"/>
    </edge>
    <edge id=":e1_0" function="internal">
        <lane id=":e1_0_0" index="0" disallow="pedestrian" speed="13.89" length="9.50" width="3.25" shape="598.38,128.75 598.38,119.25"/>
    </edge>
    <edge id=":e1_1" function="internal">
        <lane id=":e1_1_0" index="0" disallow="pedestrian" speed="13.89" length="9.50" width="3.25" shape="601.62,119.25 601.62,128.75"/>
    </edge>
    <edge id=":e1_2" function="internal">
        <lane id=":e1_2_0" index="0" disallow="pedestrian" speed="6.58" length="9.17" width="3.25" shape="592.75,125.00 595.21,124.64 596.97,123.56 598.02,121.77 598.38,119.25"/>
    </edge>
    <edge id=":e1_3" function="internal">
        <lane id=":e1_3_0" index="0" disallow="pedestrian" speed="7.00" length="10.52" width="3.25" shape="592.75,125.00 596.63,125.23 599.41,125.94 601.07,127.11 601.62,128.75"/>
    </edge>
    <edge id=":e1_c0" function="crossing" crossingEdges="e1_e2 e2_e1">
        <lane id=":e1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="603.25,126.75 596.75,126.75" outlineShape="603.25,128.75 596.75,128.75 596.64,128.14 596.31,127.64 595.75,127.25 594.97,126.97 594.40,126.88 596.75,124.75 603.25,124.75"/>
    </edge>
    <edge id=":e1_c1" function="crossing" crossingEdges="e1_e0 e0_e1">
        <lane id=":e1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="596.75,121.25 603.25,121.25" outlineShape="596.75,119.25 603.25,119.25 603.25,123.25 592.75,123.25 593.97,123.14 594.97,122.81 595.75,122.25 596.31,121.47 596.64,120.47"/>
    </edge>
    <edge id=":e1_c2" function="crossing" crossingEdges="d1_e1">
        <lane id=":e1_c2_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="594.75,126.75 594.75,123.25" outlineShape="592.75,126.85 592.75,123.15 596.75,119.25 594.75,119.25 592.75,121.25 592.75,123.25 596.75,119.25 596.75,128.75 596.64,128.14 596.31,127.64 595.75,127.25 594.97,126.97 593.97,126.81"/>
    </edge>
    <edge id=":e1_w0" function="walkingarea">
        <lane id=":e1_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="592.75,126.75 594.75,128.75 596.75,128.75 596.64,128.14 596.31,127.64 595.75,127.25 594.97,126.97 593.97,126.81"/>
    </edge>
    <edge id=":e1_w1" function="walkingarea">
        <lane id=":e1_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="603.25,124.75 603.25,128.75 605.25,128.75 605.25,119.25 603.25,119.25 603.25,123.25"/>
    </edge>
    <edge id=":e1_w2" function="walkingarea">
        <lane id=":e1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="596.75,119.25 594.75,119.25 592.75,121.25 592.75,123.25 593.97,123.14 594.97,122.81 595.75,122.25 596.31,121.47 596.64,120.47"/>
    </edge>
    <edge id=":e2_0" function="internal">
        <lane id=":e2_0_0" index="0" allow="bicycle" speed="5.86" length="2.19" width="1.80" shape="597.65,261.80 597.38,259.88 597.25,259.67"/>
        <lane id=":e2_0_1" index="1" disallow="pedestrian" speed="6.74" length="5.03" width="3.25" shape="598.38,261.80 598.05,258.77 597.25,256.96"/>
    </edge>
    <edge id=":e2_2" function="internal">
        <lane id=":e2_2_0" index="0" disallow="pedestrian" speed="13.89" length="23.60" width="3.25" shape="598.38,261.80 598.38,238.20"/>
    </edge>
    <edge id=":e2_8" function="internal">
        <lane id=":e2_8_0" index="0" allow="bicycle" speed="5.86" length="4.91" width="1.80" shape="597.25,259.67 596.55,258.50 595.17,257.67 593.25,257.40"/>
        <lane id=":e2_8_1" index="1" disallow="pedestrian" speed="6.74" length="4.73" width="3.25" shape="597.25,256.96 597.09,256.61 595.49,255.31 593.25,254.88"/>
    </edge>
    <edge id=":e2_3" function="internal">
        <lane id=":e2_3_0" index="0" disallow="pedestrian" speed="13.89" length="23.60" width="3.25" shape="601.62,238.20 601.62,261.80"/>
    </edge>
    <edge id=":e2_4" function="internal">
        <lane id=":e2_4_0" index="0" disallow="pedestrian" speed="8.89" length="6.39" width="3.25" shape="601.62,238.20 601.10,244.07 600.93,244.54"/>
    </edge>
    <edge id=":e2_9" function="internal">
        <lane id=":e2_9_0" index="0" disallow="pedestrian" speed="8.89" length="11.38" width="3.25" shape="600.93,244.54 599.53,248.27 596.91,250.79 593.25,251.62"/>
    </edge>
    <edge id=":e2_5" function="internal">
        <lane id=":e2_5_0" index="0" allow="bicycle" speed="5.68" length="2.19" width="1.80" shape="593.25,242.60 595.17,242.32 595.38,242.20"/>
        <lane id=":e2_5_1" index="1" disallow="pedestrian" speed="6.74" length="5.65" width="3.25" shape="593.25,245.12 595.49,244.69 597.09,243.39 597.62,242.20"/>
    </edge>
    <edge id=":e2_7" function="internal">
        <lane id=":e2_7_0" index="0" disallow="pedestrian" speed="8.89" length="13.75" width="3.25" shape="593.25,248.38 596.91,249.21 599.53,251.73 601.10,255.93 601.27,257.80"/>
    </edge>
    <edge id=":e2_10" function="internal">
        <lane id=":e2_10_0" index="0" allow="bicycle" speed="5.68" length="4.91" width="1.80" shape="595.38,242.20 596.55,241.50 597.38,240.12 597.65,238.20"/>
        <lane id=":e2_10_1" index="1" disallow="pedestrian" speed="6.74" length="4.11" width="3.25" shape="597.62,242.20 598.05,241.23 598.38,238.20"/>
    </edge>
    <edge id=":e2_11" function="internal">
        <lane id=":e2_11_0" index="0" disallow="pedestrian" speed="8.89" length="4.02" width="3.25" shape="601.27,257.80 601.62,261.80"/>
    </edge>
    <edge id=":e2_c0" function="crossing" crossingEdges="e2_e3 e3_e2">
        <lane id=":e2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="603.25,259.80 596.75,259.80" outlineShape="603.25,261.80 596.75,261.80 596.65,260.73 596.36,259.86 595.88,259.17 595.19,258.69 594.53,258.47 596.75,257.80 603.25,257.80"/>
    </edge>
    <edge id=":e2_c1" function="crossing" crossingEdges="e2_e1 e1_e2">
        <lane id=":e2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="596.75,240.20 603.25,240.20" outlineShape="596.75,238.20 603.25,238.20 605.25,242.20 605.25,238.20 603.25,238.20 603.25,242.20 596.75,242.20 594.53,241.53 595.19,241.31 595.88,240.82 596.36,240.14 596.65,239.27"/>
    </edge>
    <edge id=":e2_c2" function="crossing" crossingEdges="e2_d2 d2_e2">
        <lane id=":e2_c2_0" index="0" allow="pedestrian" speed="2.78" length="16.60" width="4.00" shape="595.25,258.30 595.25,241.70" outlineShape="593.25,258.40 593.25,241.60 594.32,241.60 595.19,241.31 595.88,240.82 596.36,240.14 596.58,239.48 597.25,241.70 597.25,258.30 596.58,260.52 596.36,259.86 595.88,259.17 595.19,258.69 594.32,258.40"/>
    </edge>
    <edge id=":e2_w0" function="walkingarea">
        <lane id=":e2_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.87" width="4.00" shape="593.25,258.30 593.25,260.30 594.75,261.80 596.75,261.80 596.65,260.73 596.36,259.86 595.88,259.17 595.19,258.69 594.32,258.40"/>
    </edge>
    <edge id=":e2_w1" function="walkingarea">
        <lane id=":e2_w1_0" index="0" allow="pedestrian" speed="2.78" length="15.15" width="4.00" shape="603.25,257.80 603.25,261.80 605.25,261.80 605.25,238.20 603.25,238.20 603.25,242.20"/>
    </edge>
    <edge id=":e2_w2" function="walkingarea">
        <lane id=":e2_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.87" width="4.00" shape="596.75,238.20 594.75,238.20 593.25,239.70 593.25,241.70 594.32,241.60 595.19,241.31 595.88,240.82 596.36,240.14 596.65,239.27"/>
    </edge>
    <edge id=":e3_0" function="internal">
        <lane id=":e3_0_0" index="0" disallow="pedestrian" speed="6.56" length="4.88" width="3.50" shape="598.38,380.75 598.02,378.23 596.97,376.44 596.75,376.30"/>
    </edge>
    <edge id=":e3_1" function="internal">
        <lane id=":e3_1_0" index="0" disallow="pedestrian" speed="13.89" length="9.50" width="3.25" shape="598.38,380.75 598.38,371.25"/>
    </edge>
    <edge id=":e3_4" function="internal">
        <lane id=":e3_4_0" index="0" disallow="pedestrian" speed="6.56" length="4.29" width="3.50" shape="596.75,376.30 595.21,375.36 592.75,375.00"/>
    </edge>
    <edge id=":e3_2" function="internal">
        <lane id=":e3_2_0" index="0" disallow="pedestrian" speed="13.89" length="9.50" width="3.25" shape="601.62,371.25 601.62,380.75"/>
    </edge>
    <edge id=":e3_3" function="internal">
        <lane id=":e3_3_0" index="0" disallow="pedestrian" speed="6.98" length="1.73" width="3.50" shape="601.62,371.25 601.07,372.89"/>
    </edge>
    <edge id=":e3_5" function="internal">
        <lane id=":e3_5_0" index="0" disallow="pedestrian" speed="6.98" length="8.79" width="3.50" shape="601.07,372.89 599.41,374.06 596.63,374.77 592.75,375.00"/>
    </edge>
    <edge id=":e3_c0" function="crossing" crossingEdges="e3_e4 e4_e3">
        <lane id=":e3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="603.25,378.75 596.75,378.75" outlineShape="603.25,380.75 596.75,380.75 592.75,376.75 592.75,378.75 594.75,380.75 596.75,380.75 592.75,376.75 603.25,376.75"/>
    </edge>
    <edge id=":e3_c1" function="crossing" crossingEdges="e3_e2 e2_e3">
        <lane id=":e3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="596.75,373.25 603.25,373.25" outlineShape="596.75,371.25 603.25,371.25 605.25,375.25 605.25,371.25 603.25,371.25 603.25,375.25 596.75,375.25 594.40,373.12 594.97,373.03 595.75,372.75 596.31,372.36 596.64,371.86"/>
    </edge>
    <edge id=":e3_c2" function="crossing" crossingEdges="e3_d3">
        <lane id=":e3_c2_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="594.75,376.75 594.75,373.25" outlineShape="592.75,376.75 592.75,373.25 596.75,371.25 594.75,371.25 592.75,373.25 596.75,371.25 596.75,380.75 596.64,379.53 596.31,378.53 595.75,377.75 594.97,377.19 593.97,376.86"/>
    </edge>
    <edge id=":e3_w0" function="walkingarea">
        <lane id=":e3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="592.75,376.75 592.75,378.75 594.75,380.75 596.75,380.75 596.64,379.53 596.31,378.53 595.75,377.75 594.97,377.19 593.97,376.86"/>
    </edge>
    <edge id=":e3_w1" function="walkingarea">
        <lane id=":e3_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.77" width="4.00" shape="603.25,376.75 603.25,380.75 605.25,380.75 605.25,371.25 603.25,371.25 603.25,375.25"/>
    </edge>
    <edge id=":e3_w2" function="walkingarea">
        <lane id=":e3_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="596.75,371.25 594.75,371.25 592.75,373.25 593.97,373.19 594.97,373.03 595.75,372.75 596.31,372.36 596.64,371.86"/>
    </edge>
    <edge id=":e4_0" function="internal">
        <lane id=":e4_0_0" index="0" disallow="pedestrian" speed="7.15" length="11.09" width="3.25" shape="601.62,494.75 601.20,497.76 599.91,499.91 597.76,501.20 594.75,501.62"/>
    </edge>
    <edge id=":e4_1" function="internal">
        <lane id=":e4_1_0" index="0" disallow="pedestrian" speed="5.39" length="5.85" width="3.25" shape="594.75,498.38 596.34,498.15 597.47,497.47 598.15,496.34 598.38,494.75"/>
    </edge>
    <edge id=":e4_c0" function="crossing" crossingEdges="e4_e3 e3_e4">
        <lane id=":e4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="596.75,496.75 603.25,496.75" outlineShape="596.75,494.75 603.25,494.75 604.69,498.75 604.96,497.96 605.25,494.75 603.25,494.75 603.25,498.75 596.75,498.75 594.75,496.75 595.36,496.69 595.86,496.53 596.25,496.25 596.53,495.86 596.69,495.36"/>
    </edge>
    <edge id=":e4_w0" function="walkingarea">
        <lane id=":e4_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.00" width="4.00" shape="594.75,503.25 594.75,505.25 597.96,504.96 600.58,504.08 602.62,502.62 604.08,500.58 604.96,497.96 605.25,494.75 603.25,494.75 603.01,497.35 602.31,499.47 601.12,501.12 599.47,502.31 597.35,503.01"/>
    </edge>
    <edge id=":e4_w1" function="walkingarea">
        <lane id=":e4_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="596.75,494.75 594.75,494.75 594.75,496.75 595.36,496.69 595.86,496.53 596.25,496.25 596.53,495.86 596.69,495.36"/>
    </edge>

    <edge id="a0_a1" from="a0" to="a1" priority="3" type="street">
        <lane id="a0_a1_0" index="0" allow="pedestrian" speed="13.89" length="114.00" width="2.00" shape="4.25,5.25 4.25,119.25"/>
        <lane id="a0_a1_1" index="1" disallow="pedestrian" speed="13.89" length="114.00" width="3.25" shape="1.62,5.25 1.62,119.25"/>
    </edge>
    <edge id="a0_b0" from="a0" to="b0" priority="3" type="street">
        <lane id="a0_b0_0" index="0" allow="pedestrian" speed="13.89" length="141.00" width="2.00" shape="5.25,-4.25 146.25,-4.25"/>
        <lane id="a0_b0_1" index="1" disallow="pedestrian" speed="13.89" length="141.00" width="3.25" shape="5.25,-1.62 146.25,-1.62"/>
    </edge>
    <edge id="a1_a0" from="a1" to="a0" priority="3" type="street">
        <lane id="a1_a0_0" index="0" allow="pedestrian" speed="13.89" length="114.00" width="2.00" shape="-4.25,119.25 -4.25,5.25"/>
        <lane id="a1_a0_1" index="1" disallow="pedestrian" speed="13.89" length="114.00" width="3.25" shape="-1.62,119.25 -1.62,5.25"/>
    </edge>
    <edge id="a1_a2" from="a1" to="a2" priority="3" type="street">
        <lane id="a1_a2_0" index="0" allow="pedestrian" speed="13.89" length="109.45" width="2.00" shape="4.25,128.75 4.25,238.20"/>
        <lane id="a1_a2_1" index="1" disallow="pedestrian" speed="13.89" length="109.45" width="3.25" shape="1.62,128.75 1.62,238.20"/>
    </edge>
    <edge id="a1_b1" from="a1" to="b1" priority="2" type="oneway" spreadType="center" shape="0.00,124.00 150.00,124.00">
        <lane id="a1_b1_0" index="0" allow="pedestrian" speed="11.11" length="139.00" width="2.00" shape="7.25,122.25 146.25,122.25"/>
        <lane id="a1_b1_1" index="1" disallow="pedestrian" speed="11.11" length="139.00" width="3.50" shape="7.25,125.00 146.25,125.00"/>
    </edge>
    <edge id="a2_a1" from="a2" to="a1" priority="3" type="street">
        <lane id="a2_a1_0" index="0" allow="pedestrian" speed="13.89" length="109.45" width="2.00" shape="-4.25,238.20 -4.25,128.75"/>
        <lane id="a2_a1_1" index="1" disallow="pedestrian" speed="13.89" length="109.45" width="3.25" shape="-1.62,238.20 -1.62,128.75"/>
    </edge>
    <edge id="a2_a3" from="a2" to="a3" priority="3" type="street">
        <lane id="a2_a3_0" index="0" allow="pedestrian" speed="13.89" length="109.45" width="2.00" shape="4.25,261.80 4.25,371.25"/>
        <lane id="a2_a3_1" index="1" disallow="pedestrian" speed="13.89" length="109.45" width="3.25" shape="1.62,261.80 1.62,371.25"/>
    </edge>
    <edge id="a2_b2" from="a2" to="b2" priority="4" type="avenue">
        <lane id="a2_b2_0" index="0" allow="pedestrian" speed="13.89" length="140.00" width="2.00" shape="6.75,240.70 146.75,240.70"/>
        <lane id="a2_b2_1" index="1" allow="bicycle" speed="13.89" length="140.00" width="1.80" shape="6.75,242.60 146.75,242.60"/>
        <lane id="a2_b2_2" index="2" disallow="pedestrian" speed="13.89" length="140.00" width="3.25" shape="6.75,245.12 146.75,245.12"/>
        <lane id="a2_b2_3" index="3" disallow="pedestrian" speed="13.89" length="140.00" width="3.25" shape="6.75,248.38 146.75,248.38"/>
    </edge>
    <edge id="a3_a2" from="a3" to="a2" priority="3" type="street">
        <lane id="a3_a2_0" index="0" allow="pedestrian" speed="13.89" length="109.45" width="2.00" shape="-4.25,371.25 -4.25,261.80"/>
        <lane id="a3_a2_1" index="1" disallow="pedestrian" speed="13.89" length="109.45" width="3.25" shape="-1.62,371.25 -1.62,261.80"/>
    </edge>
    <edge id="a3_a4" from="a3" to="a4" priority="3" type="street">
        <lane id="a3_a4_0" index="0" allow="pedestrian" speed="13.89" length="114.00" width="2.00" shape="4.25,380.75 4.25,494.75"/>
        <lane id="a3_a4_1" index="1" disallow="pedestrian" speed="13.89" length="114.00" width="3.25" shape="1.62,380.75 1.62,494.75"/>
    </edge>
    <edge id="a4_a3" from="a4" to="a3" priority="3" type="street">
        <lane id="a4_a3_0" index="0" allow="pedestrian" speed="13.89" length="114.00" width="2.00" shape="-4.25,494.75 -4.25,380.75"/>
        <lane id="a4_a3_1" index="1" disallow="pedestrian" speed="13.89" length="114.00" width="3.25" shape="-1.62,494.75 -1.62,380.75"/>
    </edge>
    <edge id="a4_b4" from="a4" to="b4" priority="3" type="street">
        <lane id="a4_b4_0" index="0" allow="pedestrian" speed="13.89" length="141.00" width="2.00" shape="5.25,495.75 146.25,495.75"/>
        <lane id="a4_b4_1" index="1" disallow="pedestrian" speed="13.89" length="141.00" width="3.25" shape="5.25,498.38 146.25,498.38"/>
    </edge>
    <edge id="b0_a0" from="b0" to="a0" priority="3" type="street">
        <lane id="b0_a0_0" index="0" allow="pedestrian" speed="13.89" length="141.00" width="2.00" shape="146.25,4.25 5.25,4.25"/>
        <lane id="b0_a0_1" index="1" disallow="pedestrian" speed="13.89" length="141.00" width="3.25" shape="146.25,1.62 5.25,1.62"/>
    </edge>
    <edge id="b0_b1" from="b0" to="b1" priority="1" type="oneway_minor" spreadType="center" shape="151.00,0.00 151.00,125.00">
        <lane id="b0_b1_0" index="0" allow="pedestrian" speed="11.11" length="112.00" width="2.00" shape="152.75,7.25 152.75,119.25"/>
        <lane id="b0_b1_1" index="1" disallow="pedestrian" speed="11.11" length="112.00" width="3.50" shape="150.00,7.25 150.00,119.25"/>
    </edge>
    <edge id="b0_c0" from="b0" to="c0" priority="3" type="street">
        <lane id="b0_c0_0" index="0" allow="pedestrian" speed="13.89" length="133.75" width="2.00" shape="155.75,-4.25 289.50,-4.25"/>
        <lane id="b0_c0_1" index="1" disallow="pedestrian" speed="13.89" length="133.75" width="3.25" shape="155.75,-1.62 289.50,-1.62"/>
    </edge>
    <edge id="b1_b2" from="b1" to="b2" priority="1" type="oneway_minor" spreadType="center" shape="151.00,125.00 151.00,250.00">
        <lane id="b1_b2_0" index="0" allow="pedestrian" speed="11.11" length="109.45" width="2.00" shape="152.75,128.75 152.75,238.20"/>
        <lane id="b1_b2_1" index="1" disallow="pedestrian" speed="11.11" length="109.45" width="3.50" shape="150.00,128.75 150.00,238.20"/>
    </edge>
    <edge id="b1_c1" from="b1" to="c1" priority="2" type="oneway" spreadType="center" shape="150.00,124.00 300.00,124.00">
        <lane id="b1_c1_0" index="0" allow="pedestrian" speed="11.11" length="133.75" width="2.00" shape="155.75,122.25 289.50,122.25"/>
        <lane id="b1_c1_1" index="1" disallow="pedestrian" speed="11.11" length="133.75" width="3.50" shape="155.75,125.00 289.50,125.00"/>
    </edge>
    <edge id="b2_a2" from="b2" to="a2" priority="4" type="avenue">
        <lane id="b2_a2_0" index="0" allow="pedestrian" speed="13.89" length="140.00" width="2.00" shape="146.75,259.30 6.75,259.30"/>
        <lane id="b2_a2_1" index="1" allow="bicycle" speed="13.89" length="140.00" width="1.80" shape="146.75,257.40 6.75,257.40"/>
        <lane id="b2_a2_2" index="2" disallow="pedestrian" speed="13.89" length="140.00" width="3.25" shape="146.75,254.88 6.75,254.88"/>
        <lane id="b2_a2_3" index="3" disallow="pedestrian" speed="13.89" length="140.00" width="3.25" shape="146.75,251.62 6.75,251.62"/>
    </edge>
    <edge id="b2_b3" from="b2" to="b3" priority="1" type="oneway_minor" spreadType="center" shape="151.00,250.00 151.00,375.00">
        <lane id="b2_b3_0" index="0" allow="pedestrian" speed="11.11" length="109.45" width="2.00" shape="152.75,261.80 152.75,371.25"/>
        <lane id="b2_b3_1" index="1" disallow="pedestrian" speed="11.11" length="109.45" width="3.50" shape="150.00,261.80 150.00,371.25"/>
    </edge>
    <edge id="b2_c2" from="b2" to="c2" priority="4" type="avenue">
        <lane id="b2_c2_0" index="0" allow="pedestrian" speed="13.89" length="134.75" width="2.00" shape="155.25,240.70 290.00,240.70"/>
        <lane id="b2_c2_1" index="1" allow="bicycle" speed="13.89" length="134.75" width="1.80" shape="155.25,242.60 290.00,242.60"/>
        <lane id="b2_c2_2" index="2" disallow="pedestrian" speed="13.89" length="134.75" width="3.25" shape="155.25,245.12 290.00,245.12"/>
        <lane id="b2_c2_3" index="3" disallow="pedestrian" speed="13.89" length="134.75" width="3.25" shape="155.25,248.38 290.00,248.38"/>
    </edge>
    <edge id="b3_a3" from="b3" to="a3" priority="2" type="oneway" spreadType="center" shape="150.00,376.00 0.00,376.00">
        <lane id="b3_a3_0" index="0" allow="pedestrian" speed="11.11" length="139.00" width="2.00" shape="146.25,377.75 7.25,377.75"/>
        <lane id="b3_a3_1" index="1" disallow="pedestrian" speed="11.11" length="139.00" width="3.50" shape="146.25,375.00 7.25,375.00"/>
    </edge>
    <edge id="b3_b4" from="b3" to="b4" priority="1" type="oneway_minor" spreadType="center" shape="151.00,375.00 151.00,500.00">
        <lane id="b3_b4_0" index="0" allow="pedestrian" speed="11.11" length="112.00" width="2.00" shape="152.75,380.75 152.75,492.75"/>
        <lane id="b3_b4_1" index="1" disallow="pedestrian" speed="11.11" length="112.00" width="3.50" shape="150.00,380.75 150.00,492.75"/>
    </edge>
    <edge id="b4_a4" from="b4" to="a4" priority="3" type="street">
        <lane id="b4_a4_0" index="0" allow="pedestrian" speed="13.89" length="141.00" width="2.00" shape="146.25,504.25 5.25,504.25"/>
        <lane id="b4_a4_1" index="1" disallow="pedestrian" speed="13.89" length="141.00" width="3.25" shape="146.25,501.62 5.25,501.62"/>
    </edge>
    <edge id="b4_c4" from="b4" to="c4" priority="3" type="street">
        <lane id="b4_c4_0" index="0" allow="pedestrian" speed="13.89" length="133.75" width="2.00" shape="155.75,495.75 289.50,495.75"/>
        <lane id="b4_c4_1" index="1" disallow="pedestrian" speed="13.89" length="133.75" width="3.25" shape="155.75,498.38 289.50,498.38"/>
    </edge>
    <edge id="c0_b0" from="c0" to="b0" priority="3" type="street">
        <lane id="c0_b0_0" index="0" allow="pedestrian" speed="13.89" length="133.75" width="2.00" shape="289.50,4.25 155.75,4.25"/>
        <lane id="c0_b0_1" index="1" disallow="pedestrian" speed="13.89" length="133.75" width="3.25" shape="289.50,1.62 155.75,1.62"/>
    </edge>
    <edge id="c0_c1" from="c0" to="c1" priority="4" type="avenue">
        <lane id="c0_c1_0" index="0" allow="pedestrian" speed="13.89" length="112.00" width="2.00" shape="307.50,7.25 307.50,119.25"/>
        <lane id="c0_c1_1" index="1" disallow="pedestrian" speed="13.89" length="112.00" width="3.25" shape="304.88,7.25 304.88,119.25"/>
        <lane id="c0_c1_2" index="2" disallow="pedestrian" speed="13.89" length="112.00" width="3.25" shape="301.62,7.25 301.62,119.25"/>
    </edge>
    <edge id="c0_d0" from="c0" to="d0" priority="3" type="street">
        <lane id="c0_d0_0" index="0" allow="pedestrian" speed="13.89" length="133.75" width="2.00" shape="310.50,-4.25 444.25,-4.25"/>
        <lane id="c0_d0_1" index="1" disallow="pedestrian" speed="13.89" length="133.75" width="3.25" shape="310.50,-1.62 444.25,-1.62"/>
    </edge>
    <edge id="c1_c0" from="c1" to="c0" priority="4" type="avenue">
        <lane id="c1_c0_0" index="0" allow="pedestrian" speed="13.89" length="112.00" width="2.00" shape="292.50,119.25 292.50,7.25"/>
        <lane id="c1_c0_1" index="1" disallow="pedestrian" speed="13.89" length="112.00" width="3.25" shape="295.12,119.25 295.12,7.25"/>
        <lane id="c1_c0_2" index="2" disallow="pedestrian" speed="13.89" length="112.00" width="3.25" shape="298.38,119.25 298.38,7.25"/>
    </edge>
    <edge id="c1_c2" from="c1" to="c2" priority="4" type="avenue">
        <lane id="c1_c2_0" index="0" allow="pedestrian" speed="13.89" length="109.45" width="2.00" shape="307.50,128.75 307.50,238.20"/>
        <lane id="c1_c2_1" index="1" disallow="pedestrian" speed="13.89" length="109.45" width="3.25" shape="304.88,128.75 304.88,238.20"/>
        <lane id="c1_c2_2" index="2" disallow="pedestrian" speed="13.89" length="109.45" width="3.25" shape="301.62,128.75 301.62,238.20"/>
    </edge>
    <edge id="c1_d1" from="c1" to="d1" priority="2" type="oneway" spreadType="center" shape="300.00,124.00 450.00,124.00">
        <lane id="c1_d1_0" index="0" allow="pedestrian" speed="11.11" length="133.75" width="2.00" shape="310.50,122.25 444.25,122.25"/>
        <lane id="c1_d1_1" index="1" disallow="pedestrian" speed="11.11" length="133.75" width="3.50" shape="310.50,125.00 444.25,125.00"/>
    </edge>
    <edge id="c2_b2" from="c2" to="b2" priority="4" type="avenue">
        <lane id="c2_b2_0" index="0" allow="pedestrian" speed="13.89" length="134.75" width="2.00" shape="290.00,259.30 155.25,259.30"/>
        <lane id="c2_b2_1" index="1" allow="bicycle" speed="13.89" length="134.75" width="1.80" shape="290.00,257.40 155.25,257.40"/>
        <lane id="c2_b2_2" index="2" disallow="pedestrian" speed="13.89" length="134.75" width="3.25" shape="290.00,254.88 155.25,254.88"/>
        <lane id="c2_b2_3" index="3" disallow="pedestrian" speed="13.89" length="134.75" width="3.25" shape="290.00,251.62 155.25,251.62"/>
    </edge>
    <edge id="c2_c1" from="c2" to="c1" priority="4" type="avenue">
        <lane id="c2_c1_0" index="0" allow="pedestrian" speed="13.89" length="109.45" width="2.00" shape="292.50,238.20 292.50,128.75"/>
        <lane id="c2_c1_1" index="1" disallow="pedestrian" speed="13.89" length="109.45" width="3.25" shape="295.12,238.20 295.12,128.75"/>
        <lane id="c2_c1_2" index="2" disallow="pedestrian" speed="13.89" length="109.45" width="3.25" shape="298.38,238.20 298.38,128.75"/>
    </edge>
    <edge id="c2_c3" from="c2" to="c3" priority="4" type="avenue">
        <lane id="c2_c3_0" index="0" allow="pedestrian" speed="13.89" length="109.45" width="2.00" shape="307.50,261.80 307.50,371.25"/>
        <lane id="c2_c3_1" index="1" disallow="pedestrian" speed="13.89" length="109.45" width="3.25" shape="304.88,261.80 304.88,371.25"/>
        <lane id="c2_c3_2" index="2" disallow="pedestrian" speed="13.89" length="109.45" width="3.25" shape="301.62,261.80 301.62,371.25"/>
    </edge>
    <edge id="c2_d2" from="c2" to="d2" priority="4" type="avenue">
        <lane id="c2_d2_0" index="0" allow="pedestrian" speed="13.89" length="134.75" width="2.00" shape="310.00,240.70 444.75,240.70"/>
        <lane id="c2_d2_1" index="1" allow="bicycle" speed="13.89" length="134.75" width="1.80" shape="310.00,242.60 444.75,242.60"/>
        <lane id="c2_d2_2" index="2" disallow="pedestrian" speed="13.89" length="134.75" width="3.25" shape="310.00,245.12 444.75,245.12"/>
        <lane id="c2_d2_3" index="3" disallow="pedestrian" speed="13.89" length="134.75" width="3.25" shape="310.00,248.38 444.75,248.38"/>
    </edge>
    <edge id="c3_b3" from="c3" to="b3" priority="2" type="oneway" spreadType="center" shape="300.00,376.00 150.00,376.00">
        <lane id="c3_b3_0" index="0" allow="pedestrian" speed="11.11" length="133.75" width="2.00" shape="289.50,377.75 155.75,377.75"/>
        <lane id="c3_b3_1" index="1" disallow="pedestrian" speed="11.11" length="133.75" width="3.50" shape="289.50,375.00 155.75,375.00"/>
    </edge>
    <edge id="c3_c2" from="c3" to="c2" priority="4" type="avenue">
        <lane id="c3_c2_0" index="0" allow="pedestrian" speed="13.89" length="109.45" width="2.00" shape="292.50,371.25 292.50,261.80"/>
        <lane id="c3_c2_1" index="1" disallow="pedestrian" speed="13.89" length="109.45" width="3.25" shape="295.12,371.25 295.12,261.80"/>
        <lane id="c3_c2_2" index="2" disallow="pedestrian" speed="13.89" length="109.45" width="3.25" shape="298.38,371.25 298.38,261.80"/>
    </edge>
    <edge id="c3_c4" from="c3" to="c4" priority="4" type="avenue">
        <lane id="c3_c4_0" index="0" allow="pedestrian" speed="13.89" length="112.00" width="2.00" shape="307.50,380.75 307.50,492.75"/>
        <lane id="c3_c4_1" index="1" disallow="pedestrian" speed="13.89" length="112.00" width="3.25" shape="304.88,380.75 304.88,492.75"/>
        <lane id="c3_c4_2" index="2" disallow="pedestrian" speed="13.89" length="112.00" width="3.25" shape="301.62,380.75 301.62,492.75"/>
    </edge>
    <edge id="c4_b4" from="c4" to="b4" priority="3" type="street">
        <lane id="c4_b4_0" index="0" allow="pedestrian" speed="13.89" length="133.75" width="2.00" shape="289.50,504.25 155.75,504.25"/>
        <lane id="c4_b4_1" index="1" disallow="pedestrian" speed="13.89" length="133.75" width="3.25" shape="289.50,501.62 155.75,501.62"/>
    </edge>
    <edge id="c4_c3" from="c4" to="c3" priority="4" type="avenue">
        <lane id="c4_c3_0" index="0" allow="pedestrian" speed="13.89" length="112.00" width="2.00" shape="292.50,492.75 292.50,380.75"/>
        <lane id="c4_c3_1" index="1" disallow="pedestrian" speed="13.89" length="112.00" width="3.25" shape="295.12,492.75 295.12,380.75"/>
        <lane id="c4_c3_2" index="2" disallow="pedestrian" speed="13.89" length="112.00" width="3.25" shape="298.38,492.75 298.38,380.75"/>
    </edge>
    <edge id="c4_d4" from="c4" to="d4" priority="3" type="street">
        <lane id="c4_d4_0" index="0" allow="pedestrian" speed="13.89" length="133.75" width="2.00" shape="310.50,495.75 444.25,495.75"/>
        <lane id="c4_d4_1" index="1" disallow="pedestrian" speed="13.89" length="133.75" width="3.25" shape="310.50,498.38 444.25,498.38"/>
    </edge>
    <edge id="d0_c0" from="d0" to="c0" priority="3" type="street">
        <lane id="d0_c0_0" index="0" allow="pedestrian" speed="13.89" length="133.75" width="2.00" shape="444.25,4.25 310.50,4.25"/>
        <lane id="d0_c0_1" index="1" disallow="pedestrian" speed="13.89" length="133.75" width="3.25" shape="444.25,1.62 310.50,1.62"/>
    </edge>
    <edge id="d0_e0" from="d0" to="e0" priority="3" type="street">
        <lane id="d0_e0_0" index="0" allow="pedestrian" speed="13.89" length="141.00" width="2.00" shape="453.75,-4.25 594.75,-4.25"/>
        <lane id="d0_e0_1" index="1" disallow="pedestrian" speed="13.89" length="141.00" width="3.25" shape="453.75,-1.62 594.75,-1.62"/>
    </edge>
    <edge id="d1_d0" from="d1" to="d0" priority="1" type="oneway_minor" spreadType="center" shape="449.00,125.00 449.00,0.00">
        <lane id="d1_d0_0" index="0" allow="pedestrian" speed="11.11" length="112.00" width="2.00" shape="447.25,119.25 447.25,7.25"/>
        <lane id="d1_d0_1" index="1" disallow="pedestrian" speed="11.11" length="112.00" width="3.50" shape="450.00,119.25 450.00,7.25"/>
    </edge>
    <edge id="d1_e1" from="d1" to="e1" priority="2" type="oneway" spreadType="center" shape="450.00,124.00 600.00,124.00">
        <lane id="d1_e1_0" index="0" allow="pedestrian" speed="11.11" length="139.00" width="2.00" shape="453.75,122.25 592.75,122.25"/>
        <lane id="d1_e1_1" index="1" disallow="pedestrian" speed="11.11" length="139.00" width="3.50" shape="453.75,125.00 592.75,125.00"/>
    </edge>
    <edge id="d2_c2" from="d2" to="c2" priority="4" type="avenue">
        <lane id="d2_c2_0" index="0" allow="pedestrian" speed="13.89" length="134.75" width="2.00" shape="444.75,259.30 310.00,259.30"/>
        <lane id="d2_c2_1" index="1" allow="bicycle" speed="13.89" length="134.75" width="1.80" shape="444.75,257.40 310.00,257.40"/>
        <lane id="d2_c2_2" index="2" disallow="pedestrian" speed="13.89" length="134.75" width="3.25" shape="444.75,254.88 310.00,254.88"/>
        <lane id="d2_c2_3" index="3" disallow="pedestrian" speed="13.89" length="134.75" width="3.25" shape="444.75,251.62 310.00,251.62"/>
    </edge>
    <edge id="d2_d1" from="d2" to="d1" priority="1" type="oneway_minor" spreadType="center" shape="449.00,250.00 449.00,125.00">
        <lane id="d2_d1_0" index="0" allow="pedestrian" speed="11.11" length="109.45" width="2.00" shape="447.25,238.20 447.25,128.75"/>
        <lane id="d2_d1_1" index="1" disallow="pedestrian" speed="11.11" length="109.45" width="3.50" shape="450.00,238.20 450.00,128.75"/>
    </edge>
    <edge id="d2_e2" from="d2" to="e2" priority="4" type="avenue">
        <lane id="d2_e2_0" index="0" allow="pedestrian" speed="13.89" length="140.00" width="2.00" shape="453.25,240.70 593.25,240.70"/>
        <lane id="d2_e2_1" index="1" allow="bicycle" speed="13.89" length="140.00" width="1.80" shape="453.25,242.60 593.25,242.60"/>
        <lane id="d2_e2_2" index="2" disallow="pedestrian" speed="13.89" length="140.00" width="3.25" shape="453.25,245.12 593.25,245.12"/>
        <lane id="d2_e2_3" index="3" disallow="pedestrian" speed="13.89" length="140.00" width="3.25" shape="453.25,248.38 593.25,248.38"/>
    </edge>
    <edge id="d3_c3" from="d3" to="c3" priority="2" type="oneway" spreadType="center" shape="450.00,376.00 300.00,376.00">
        <lane id="d3_c3_0" index="0" allow="pedestrian" speed="11.11" length="133.75" width="2.00" shape="444.25,377.75 310.50,377.75"/>
        <lane id="d3_c3_1" index="1" disallow="pedestrian" speed="11.11" length="133.75" width="3.50" shape="444.25,375.00 310.50,375.00"/>
    </edge>
    <edge id="d3_d2" from="d3" to="d2" priority="1" type="oneway_minor" spreadType="center" shape="449.00,375.00 449.00,250.00">
        <lane id="d3_d2_0" index="0" allow="pedestrian" speed="11.11" length="109.45" width="2.00" shape="447.25,371.25 447.25,261.80"/>
        <lane id="d3_d2_1" index="1" disallow="pedestrian" speed="11.11" length="109.45" width="3.50" shape="450.00,371.25 450.00,261.80"/>
    </edge>
    <edge id="d4_c4" from="d4" to="c4" priority="3" type="street">
        <lane id="d4_c4_0" index="0" allow="pedestrian" speed="13.89" length="133.75" width="2.00" shape="444.25,504.25 310.50,504.25"/>
        <lane id="d4_c4_1" index="1" disallow="pedestrian" speed="13.89" length="133.75" width="3.25" shape="444.25,501.62 310.50,501.62"/>
    </edge>
    <edge id="d4_d3" from="d4" to="d3" priority="1" type="oneway_minor" spreadType="center" shape="449.00,500.00 449.00,375.00">
        <lane id="d4_d3_0" index="0" allow="pedestrian" speed="11.11" length="112.00" width="2.00" shape="447.25,492.75 447.25,380.75"/>
        <lane id="d4_d3_1" index="1" disallow="pedestrian" speed="11.11" length="112.00" width="3.50" shape="450.00,492.75 450.00,380.75"/>
    </edge>
    <edge id="d4_e4" from="d4" to="e4" priority="3" type="street">
        <lane id="d4_e4_0" index="0" allow="pedestrian" speed="13.89" length="141.00" width="2.00" shape="453.75,495.75 594.75,495.75"/>
        <lane id="d4_e4_1" index="1" disallow="pedestrian" speed="13.89" length="141.00" width="3.25" shape="453.75,498.38 594.75,498.38"/>
    </edge>
    <edge id="e0_d0" from="e0" to="d0" priority="3" type="street">
        <lane id="e0_d0_0" index="0" allow="pedestrian" speed="13.89" length="141.00" width="2.00" shape="594.75,4.25 453.75,4.25"/>
        <lane id="e0_d0_1" index="1" disallow="pedestrian" speed="13.89" length="141.00" width="3.25" shape="594.75,1.62 453.75,1.62"/>
    </edge>
    <edge id="e0_e1" from="e0" to="e1" priority="3" type="street">
        <lane id="e0_e1_0" index="0" allow="pedestrian" speed="13.89" length="114.00" width="2.00" shape="604.25,5.25 604.25,119.25"/>
        <lane id="e0_e1_1" index="1" disallow="pedestrian" speed="13.89" length="114.00" width="3.25" shape="601.62,5.25 601.62,119.25"/>
    </edge>
    <edge id="e1_e0" from="e1" to="e0" priority="3" type="street">
        <lane id="e1_e0_0" index="0" allow="pedestrian" speed="13.89" length="114.00" width="2.00" shape="595.75,119.25 595.75,5.25"/>
        <lane id="e1_e0_1" index="1" disallow="pedestrian" speed="13.89" length="114.00" width="3.25" shape="598.38,119.25 598.38,5.25"/>
    </edge>
    <edge id="e1_e2" from="e1" to="e2" priority="3" type="street">
        <lane id="e1_e2_0" index="0" allow="pedestrian" speed="13.89" length="109.45" width="2.00" shape="604.25,128.75 604.25,238.20"/>
        <lane id="e1_e2_1" index="1" disallow="pedestrian" speed="13.89" length="109.45" width="3.25" shape="601.62,128.75 601.62,238.20"/>
    </edge>
    <edge id="e2_d2" from="e2" to="d2" priority="4" type="avenue">
        <lane id="e2_d2_0" index="0" allow="pedestrian" speed="13.89" length="140.00" width="2.00" shape="593.25,259.30 453.25,259.30"/>
        <lane id="e2_d2_1" index="1" allow="bicycle" speed="13.89" length="140.00" width="1.80" shape="593.25,257.40 453.25,257.40"/>
        <lane id="e2_d2_2" index="2" disallow="pedestrian" speed="13.89" length="140.00" width="3.25" shape="593.25,254.88 453.25,254.88"/>
        <lane id="e2_d2_3" index="3" disallow="pedestrian" speed="13.89" length="140.00" width="3.25" shape="593.25,251.62 453.25,251.62"/>
    </edge>
    <edge id="e2_e1" from="e2" to="e1" priority="3" type="street">
        <lane id="e2_e1_0" index="0" allow="pedestrian" speed="13.89" length="109.45" width="2.00" shape="595.75,238.20 595.75,128.75"/>
        <lane id="e2_e1_1" index="1" disallow="pedestrian" speed="13.89" length="109.45" width="3.25" shape="598.38,238.20 598.38,128.75"/>
    </edge>
    <edge id="e2_e3" from="e2" to="e3" priority="3" type="street">
        <lane id="e2_e3_0" index="0" allow="pedestrian" speed="13.89" length="109.45" width="2.00" shape="604.25,261.80 604.25,371.25"/>
        <lane id="e2_e3_1" index="1" disallow="pedestrian" speed="13.89" length="109.45" width="3.25" shape="601.62,261.80 601.62,371.25"/>
    </edge>
    <edge id="e3_d3" from="e3" to="d3" priority="2" type="oneway" spreadType="center" shape="600.00,376.00 450.00,376.00">
        <lane id="e3_d3_0" index="0" allow="pedestrian" speed="11.11" length="139.00" width="2.00" shape="592.75,377.75 453.75,377.75"/>
        <lane id="e3_d3_1" index="1" disallow="pedestrian" speed="11.11" length="139.00" width="3.50" shape="592.75,375.00 453.75,375.00"/>
    </edge>
    <edge id="e3_e2" from="e3" to="e2" priority="3" type="street">
        <lane id="e3_e2_0" index="0" allow="pedestrian" speed="13.89" length="109.45" width="2.00" shape="595.75,371.25 595.75,261.80"/>
        <lane id="e3_e2_1" index="1" disallow="pedestrian" speed="13.89" length="109.45" width="3.25" shape="598.38,371.25 598.38,261.80"/>
    </edge>
    <edge id="e3_e4" from="e3" to="e4" priority="3" type="street">
        <lane id="e3_e4_0" index="0" allow="pedestrian" speed="13.89" length="114.00" width="2.00" shape="604.25,380.75 604.25,494.75"/>
        <lane id="e3_e4_1" index="1" disallow="pedestrian" speed="13.89" length="114.00" width="3.25" shape="601.62,380.75 601.62,494.75"/>
    </edge>
    <edge id="e4_d4" from="e4" to="d4" priority="3" type="street">
        <lane id="e4_d4_0" index="0" allow="pedestrian" speed="13.89" length="141.00" width="2.00" shape="594.75,504.25 453.75,504.25"/>
        <lane id="e4_d4_1" index="1" disallow="pedestrian" speed="13.89" length="141.00" width="3.25" shape="594.75,501.62 453.75,501.62"/>
    </edge>
    <edge id="e4_e3" from="e4" to="e3" priority="3" type="street">
        <lane id="e4_e3_0" index="0" allow="pedestrian" speed="13.89" length="114.00" width="2.00" shape="595.75,494.75 595.75,380.75"/>
        <lane id="e4_e3_1" index="1" disallow="pedestrian" speed="13.89" length="114.00" width="3.25" shape="598.38,494.75 598.38,380.75"/>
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

    <junction id="a0" type="priority" x="0.00" y="0.00" incLanes="a1_a0_0 a1_a0_1 b0_a0_0 b0_a0_1 :a0_w1_0" intLanes=":a0_0_0 :a0_1_0 :a0_c0_0" shape="-5.25,5.25 5.25,5.25 5.25,-5.25 2.04,-4.96 -0.58,-4.08 -2.62,-2.62 -4.08,-0.58 -4.96,2.04">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="a1" type="priority" x="0.00" y="125.00" incLanes="a2_a1_0 a2_a1_1 a0_a1_0 a0_a1_1 :a1_w1_0 :a1_w2_0 :a1_w0_0" intLanes=":a1_0_0 :a1_4_0 :a1_5_0 :a1_3_0 :a1_c0_0 :a1_c1_0 :a1_c2_0" shape="-5.25,128.75 5.25,128.75 5.47,127.64 5.75,127.25 6.14,126.97 6.64,126.81 7.25,126.75 7.25,121.25 6.14,121.03 5.75,120.75 5.47,120.36 5.31,119.86 5.25,119.25 -5.25,119.25">
        <request index="0" response="0000000" foes="1010000" cont="0"/>
        <request index="1" response="0101100" foes="0111100" cont="1"/>
        <request index="2" response="0100000" foes="1100010" cont="1"/>
        <request index="3" response="0000000" foes="1010010" cont="0"/>
        <request index="4" response="0001011" foes="0001011" cont="0"/>
        <request index="5" response="0000000" foes="0000110" cont="0"/>
        <request index="6" response="0001101" foes="0001101" cont="0"/>
    </junction>
    <junction id="a2" type="traffic_light" x="0.00" y="250.00" incLanes="a3_a2_0 a3_a2_1 b2_a2_0 b2_a2_1 b2_a2_2 b2_a2_3 a1_a2_0 a1_a2_1 :a2_w1_0 :a2_w2_0 :a2_w0_0" intLanes=":a2_0_0 :a2_8_0 :a2_9_0 :a2_9_1 :a2_10_0 :a2_11_0 :a2_11_1 :a2_7_0 :a2_c0_0 :a2_c1_0 :a2_c2_0" shape="-5.25,261.80 5.25,261.80 5.42,260.97 5.63,260.68 5.92,260.47 6.29,260.34 6.75,260.30 6.75,239.70 5.92,239.53 5.63,239.32 5.42,239.03 5.29,238.66 5.25,238.20 -5.25,238.20">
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
    <junction id="a3" type="priority" x="0.00" y="375.00" incLanes="a4_a3_0 a4_a3_1 b3_a3_0 b3_a3_1 a2_a3_0 a2_a3_1 :a3_w1_0 :a3_w2_0 :a3_w0_0" intLanes=":a3_0_0 :a3_1_0 :a3_2_0 :a3_3_0 :a3_c0_0 :a3_c1_0 :a3_c2_0" shape="-5.25,380.75 5.25,380.75 5.47,379.64 5.75,379.25 6.14,378.97 6.64,378.81 7.25,378.75 7.25,373.25 6.14,373.03 5.75,372.75 5.47,372.36 5.31,371.86 5.25,371.25 -5.25,371.25">
        <request index="0" response="0000000" foes="1010100" cont="0"/>
        <request index="1" response="0011000" foes="0111000" cont="0"/>
        <request index="2" response="1001001" foes="1101001" cont="0"/>
        <request index="3" response="0000000" foes="1010110" cont="0"/>
        <request index="4" response="0001001" foes="0001011" cont="0"/>
        <request index="5" response="0000110" foes="0000110" cont="0"/>
        <request index="6" response="0001001" foes="0001101" cont="0"/>
    </junction>
    <junction id="a4" type="priority" x="0.00" y="500.00" incLanes="b4_a4_0 b4_a4_1 a3_a4_0 a3_a4_1 :a4_w1_0" intLanes=":a4_0_0 :a4_1_0 :a4_c0_0" shape="5.25,505.25 5.25,494.75 -5.25,494.75 -4.96,497.96 -4.08,500.58 -2.62,502.62 -0.58,504.08 2.04,504.96">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="b0" type="priority" x="150.00" y="0.00" incLanes="c0_b0_0 c0_b0_1 a0_b0_0 a0_b0_1 :b0_w0_0 :b0_w1_0 :b0_w2_0" intLanes=":b0_4_0 :b0_1_0 :b0_2_0 :b0_5_0 :b0_c0_0 :b0_c1_0 :b0_c2_0" shape="148.25,7.25 153.75,7.25 153.97,6.14 154.25,5.75 154.64,5.47 155.14,5.31 155.75,5.25 155.75,-5.25 146.25,-5.25 146.25,5.25 147.36,5.47 147.75,5.75 148.03,6.14 148.19,6.64">
        <request index="0" response="0010000" foes="0111000" cont="1"/>
        <request index="1" response="0000000" foes="1101000" cont="0"/>
        <request index="2" response="0000000" foes="1100000" cont="0"/>
        <request index="3" response="0010011" foes="1010011" cont="1"/>
        <request index="4" response="0000000" foes="0001001" cont="0"/>
        <request index="5" response="0000111" foes="0000111" cont="0"/>
        <request index="6" response="0001110" foes="0001110" cont="0"/>
    </junction>
    <junction id="b1" type="traffic_light" x="150.00" y="125.00" incLanes="b0_b1_0 b0_b1_1 a1_b1_0 a1_b1_1 :b1_w1_0 :b1_w2_0" intLanes=":b1_4_0 :b1_1_0 :b1_2_0 :b1_3_0 :b1_c0_0 :b1_c1_0" shape="148.25,128.75 153.75,128.75 153.97,127.64 154.25,127.25 154.64,126.97 155.14,126.81 155.75,126.75 155.75,121.25 154.64,121.03 154.25,120.75 153.97,120.36 153.81,119.86 153.75,119.25 148.25,119.25 148.03,120.36 147.75,120.75 147.36,121.03 146.86,121.19 146.25,121.25 146.25,126.75 147.36,126.97 147.75,127.25 148.03,127.64 148.19,128.14">
        <request index="0" response="110100" foes="110100" cont="1"/>
        <request index="1" response="101100" foes="101100" cont="0"/>
        <request index="2" response="010001" foes="010011" cont="0"/>
        <request index="3" response="000000" foes="000010" cont="0"/>
        <request index="4" response="000000" foes="000101" cont="0"/>
        <request index="5" response="000000" foes="000011" cont="0"/>
    </junction>
    <junction id="b2" type="traffic_light" x="150.00" y="250.00" incLanes="c2_b2_0 c2_b2_1 c2_b2_2 c2_b2_3 b1_b2_0 b1_b2_1 a2_b2_0 a2_b2_1 a2_b2_2 a2_b2_3 :b2_w0_0 :b2_w1_0 :b2_w2_0 :b2_w3_0" intLanes=":b2_13_0 :b2_1_0 :b2_14_0 :b2_3_0 :b2_3_1 :b2_15_0 :b2_15_1 :b2_7_0 :b2_8_0 :b2_9_0 :b2_9_1 :b2_9_2 :b2_16_0 :b2_c0_0 :b2_c1_0 :b2_c2_0 :b2_c3_0" shape="148.25,261.80 153.75,261.80 153.92,260.97 154.12,260.68 154.42,260.47 154.79,260.34 155.25,260.30 155.25,239.70 154.42,239.53 154.12,239.32 153.92,239.03 153.79,238.66 153.75,238.20 148.25,238.20 148.08,239.03 147.88,239.32 147.58,239.53 147.21,239.66 146.75,239.70 146.75,260.30 147.58,260.47 147.88,260.68 148.08,260.97 148.21,261.34">
        <request index="0"  response="00110000000000000" foes="00111000010000100" cont="1"/>
        <request index="1"  response="10100000000000000" foes="10101000010000100" cont="0"/>
        <request index="2"  response="00110000000000011" foes="00111000010000011" cont="1"/>
        <request index="3"  response="10100000000000000" foes="10101000110000000" cont="0"/>
        <request index="4"  response="10100000000000000" foes="10101000110000000" cont="0"/>
        <request index="5"  response="01100001000000000" foes="01100001000000000" cont="1"/>
        <request index="6"  response="01100111000000000" foes="01100111000000000" cont="1"/>
        <request index="7"  response="01011111000011111" foes="01011111000011111" cont="0"/>
        <request index="8"  response="11001111000011000" foes="11001111000011000" cont="0"/>
        <request index="9"  response="10100000001100000" foes="10100000111100000" cont="0"/>
        <request index="10" response="10100000001000000" foes="10100000111000000" cont="0"/>
        <request index="11" response="10100000000000000" foes="10100000111000000" cont="0"/>
        <request index="12" response="10010000000011111" foes="10010000110011111" cont="1"/>
        <request index="13" response="00000000000000000" foes="00001000010000101" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000111001111111" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000000111100000" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111100011010" cont="0"/>
    </junction>
    <junction id="b3" type="priority" x="150.00" y="375.00" incLanes="c3_b3_0 c3_b3_1 b2_b3_0 b2_b3_1 :b3_w0_0 :b3_w1_0" intLanes=":b3_4_0 :b3_1_0 :b3_2_0 :b3_3_0 :b3_c0_0 :b3_c1_0" shape="148.25,380.75 153.75,380.75 153.97,379.64 154.25,379.25 154.64,378.97 155.14,378.81 155.75,378.75 155.75,373.25 154.64,373.03 154.25,372.75 153.97,372.36 153.81,371.86 153.75,371.25 148.25,371.25 148.03,372.36 147.75,372.75 147.36,373.03 146.86,373.19 146.25,373.25 146.25,378.75 147.36,378.97 147.75,379.25 148.03,379.64 148.19,380.14">
        <request index="0" response="010000" foes="110100" cont="1"/>
        <request index="1" response="000000" foes="101100" cont="0"/>
        <request index="2" response="000011" foes="010011" cont="0"/>
        <request index="3" response="000010" foes="000010" cont="0"/>
        <request index="4" response="000100" foes="000101" cont="0"/>
        <request index="5" response="000011" foes="000011" cont="0"/>
    </junction>
    <junction id="b4" type="priority" x="150.00" y="500.00" incLanes="c4_b4_0 c4_b4_1 b3_b4_0 b3_b4_1 a4_b4_0 a4_b4_1 :b4_w1_0 :b4_w2_0 :b4_w0_0" intLanes=":b4_0_0 :b4_1_0 :b4_2_0 :b4_3_0 :b4_c0_0 :b4_c1_0 :b4_c2_0" shape="155.75,505.25 155.75,494.75 154.64,494.53 154.25,494.25 153.97,493.86 153.81,493.36 153.75,492.75 148.25,492.75 148.03,493.86 147.75,494.25 147.36,494.53 146.86,494.69 146.25,494.75 146.25,505.25">
        <request index="0" response="0000000" foes="1010100" cont="0"/>
        <request index="1" response="0011000" foes="0111000" cont="0"/>
        <request index="2" response="1001001" foes="1101001" cont="0"/>
        <request index="3" response="0000000" foes="1010110" cont="0"/>
        <request index="4" response="0001001" foes="0001011" cont="0"/>
        <request index="5" response="0000110" foes="0000110" cont="0"/>
        <request index="6" response="0001001" foes="0001101" cont="0"/>
    </junction>
    <junction id="c0" type="traffic_light" x="300.00" y="0.00" incLanes="c1_c0_0 c1_c0_1 c1_c0_2 d0_c0_0 d0_c0_1 b0_c0_0 b0_c0_1 :c0_w1_0 :c0_w2_0 :c0_w0_0" intLanes=":c0_6_0 :c0_7_0 :c0_8_0 :c0_3_0 :c0_4_0 :c0_9_0 :c0_c0_0 :c0_c1_0 :c0_c2_0" shape="291.50,7.25 308.50,7.25 308.72,6.14 309.00,5.75 309.39,5.47 309.89,5.31 310.50,5.25 310.50,-5.25 289.50,-5.25 289.50,5.25 290.61,5.47 291.00,5.75 291.28,6.14 291.44,6.64">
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
    <junction id="c1" type="traffic_light" x="300.00" y="125.00" incLanes="c2_c1_0 c2_c1_1 c2_c1_2 c0_c1_0 c0_c1_1 c0_c1_2 b1_c1_0 b1_c1_1 :c1_w1_0 :c1_w2_0 :c1_w3_0 :c1_w0_0" intLanes=":c1_0_0 :c1_0_1 :c1_9_0 :c1_10_0 :c1_4_0 :c1_4_1 :c1_11_0 :c1_7_0 :c1_8_0 :c1_c0_0 :c1_c1_0 :c1_c2_0 :c1_c3_0" shape="291.50,128.75 308.50,128.75 308.72,127.64 309.00,127.25 309.39,126.97 309.89,126.81 310.50,126.75 310.50,121.25 309.39,121.03 309.00,120.75 308.72,120.36 308.56,119.86 308.50,119.25 291.50,119.25 291.28,120.36 291.00,120.75 290.61,121.03 290.11,121.19 289.50,121.25 289.50,126.75 290.61,126.97 291.00,127.25 291.28,127.64 291.44,128.14">
        <request index="0"  response="0101001000000" foes="0101111000000" cont="0"/>
        <request index="1"  response="0101000000000" foes="0101111000000" cont="0"/>
        <request index="2"  response="0011000111000" foes="0011110111000" cont="1"/>
        <request index="3"  response="0110000000000" foes="0110010000100" cont="1"/>
        <request index="4"  response="0101000000000" foes="0101110000100" cont="0"/>
        <request index="5"  response="0101000000000" foes="0101110000100" cont="0"/>
        <request index="6"  response="1100000000011" foes="1100000000011" cont="1"/>
        <request index="7"  response="1010000111111" foes="1010000111111" cont="0"/>
        <request index="8"  response="1001000110111" foes="1001000110111" cont="0"/>
        <request index="9"  response="0000000000000" foes="0000100110111" cont="0"/>
        <request index="10" response="0000000000000" foes="0000010001100" cont="0"/>
        <request index="11" response="0000000000000" foes="0000001111011" cont="0"/>
        <request index="12" response="0000000000000" foes="0000111000000" cont="0"/>
    </junction>
    <junction id="c2" type="traffic_light" x="300.00" y="250.00" incLanes="c3_c2_0 c3_c2_1 c3_c2_2 d2_c2_0 d2_c2_1 d2_c2_2 d2_c2_3 c1_c2_0 c1_c2_1 c1_c2_2 b2_c2_0 b2_c2_1 b2_c2_2 b2_c2_3 :c2_w1_0 :c2_w2_0 :c2_w3_0 :c2_w0_0" intLanes=":c2_22_0 :c2_22_1 :c2_2_0 :c2_2_1 :c2_23_0 :c2_24_0 :c2_6_0 :c2_25_0 :c2_8_0 :c2_8_1 :c2_26_0 :c2_27_0 :c2_27_1 :c2_13_0 :c2_13_1 :c2_28_0 :c2_29_0 :c2_17_0 :c2_30_0 :c2_19_0 :c2_19_1 :c2_31_0 :c2_c0_0 :c2_c1_0 :c2_c2_0 :c2_c3_0" shape="291.50,261.80 308.50,261.80 308.67,260.97 308.88,260.68 309.17,260.47 309.54,260.34 310.00,260.30 310.00,239.70 309.17,239.53 308.88,239.32 308.67,239.03 308.54,238.66 308.50,238.20 291.50,238.20 291.33,239.03 291.12,239.32 290.83,239.53 290.46,239.66 290.00,239.70 290.00,260.30 290.83,260.47 291.12,260.68 291.33,260.97 291.46,261.34">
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
    <junction id="c3" type="traffic_light" x="300.00" y="375.00" incLanes="c4_c3_0 c4_c3_1 c4_c3_2 d3_c3_0 d3_c3_1 c2_c3_0 c2_c3_1 c2_c3_2 :c3_w1_0 :c3_w2_0 :c3_w3_0 :c3_w0_0" intLanes=":c3_9_0 :c3_1_0 :c3_1_1 :c3_10_0 :c3_4_0 :c3_5_0 :c3_6_0 :c3_6_1 :c3_11_0 :c3_c0_0 :c3_c1_0 :c3_c2_0 :c3_c3_0" shape="291.50,380.75 308.50,380.75 308.72,379.64 309.00,379.25 309.39,378.97 309.89,378.81 310.50,378.75 310.50,373.25 309.39,373.03 309.00,372.75 308.72,372.36 308.56,371.86 308.50,371.25 291.50,371.25 291.28,372.36 291.00,372.75 290.61,373.03 290.11,373.19 289.50,373.25 289.50,378.75 290.61,378.97 291.00,379.25 291.28,379.64 291.44,380.14">
        <request index="0"  response="1001000000000" foes="1001100010000" cont="1"/>
        <request index="1"  response="0101000000000" foes="0101100110000" cont="0"/>
        <request index="2"  response="0101000000000" foes="0101100110000" cont="0"/>
        <request index="3"  response="0011011000000" foes="0011011000000" cont="1"/>
        <request index="4"  response="1010111000111" foes="1010111000111" cont="0"/>
        <request index="5"  response="0110111000110" foes="0110111000110" cont="0"/>
        <request index="6"  response="0101000001000" foes="0101000111000" cont="0"/>
        <request index="7"  response="0101000000000" foes="0101000111000" cont="0"/>
        <request index="8"  response="1100000000111" foes="1100000110111" cont="1"/>
        <request index="9"  response="0000000000000" foes="0000011001111" cont="0"/>
        <request index="10" response="0000000000000" foes="0000000111000" cont="0"/>
        <request index="11" response="0000000000000" foes="0000111100110" cont="0"/>
        <request index="12" response="0000000000000" foes="0000100010001" cont="0"/>
    </junction>
    <junction id="c4" type="traffic_light" x="300.00" y="500.00" incLanes="d4_c4_0 d4_c4_1 c3_c4_0 c3_c4_1 c3_c4_2 b4_c4_0 b4_c4_1 :c4_w1_0 :c4_w2_0 :c4_w0_0" intLanes=":c4_0_0 :c4_6_0 :c4_7_0 :c4_8_0 :c4_9_0 :c4_5_0 :c4_c0_0 :c4_c1_0 :c4_c2_0" shape="310.50,505.25 310.50,494.75 309.39,494.53 309.00,494.25 308.72,493.86 308.56,493.36 308.50,492.75 291.50,492.75 291.28,493.86 291.00,494.25 290.61,494.53 290.11,494.69 289.50,494.75 289.50,505.25">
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
    <junction id="d0" type="priority" x="450.00" y="0.00" incLanes="d1_d0_0 d1_d0_1 e0_d0_0 e0_d0_1 c0_d0_0 c0_d0_1 :d0_w1_0 :d0_w2_0 :d0_w0_0" intLanes=":d0_0_0 :d0_1_0 :d0_2_0 :d0_3_0 :d0_c0_0 :d0_c1_0 :d0_c2_0" shape="446.25,7.25 451.75,7.25 451.97,6.14 452.25,5.75 452.64,5.47 453.14,5.31 453.75,5.25 453.75,-5.25 444.25,-5.25 444.25,5.25 445.36,5.47 445.75,5.75 446.03,6.14 446.19,6.64">
        <request index="0" response="1000100" foes="1010100" cont="0"/>
        <request index="1" response="0101100" foes="0111100" cont="0"/>
        <request index="2" response="0000000" foes="1100011" cont="0"/>
        <request index="3" response="0000000" foes="1100010" cont="0"/>
        <request index="4" response="0000011" foes="0000011" cont="0"/>
        <request index="5" response="0001100" foes="0001110" cont="0"/>
        <request index="6" response="0001100" foes="0001101" cont="0"/>
    </junction>
    <junction id="d1" type="priority" x="450.00" y="125.00" incLanes="d2_d1_0 d2_d1_1 c1_d1_0 c1_d1_1 :d1_w2_0 :d1_w0_0" intLanes=":d1_0_0 :d1_1_0 :d1_4_0 :d1_3_0 :d1_c0_0 :d1_c1_0" shape="446.25,128.75 451.75,128.75 451.97,127.64 452.25,127.25 452.64,126.97 453.14,126.81 453.75,126.75 453.75,121.25 452.64,121.03 452.25,120.75 451.97,120.36 451.81,119.86 451.75,119.25 446.25,119.25 446.03,120.36 445.75,120.75 445.36,121.03 444.86,121.19 444.25,121.25 444.25,126.75 445.36,126.97 445.75,127.25 446.03,127.64 446.19,128.14">
        <request index="0" response="001100" foes="011100" cont="0"/>
        <request index="1" response="001000" foes="001000" cont="0"/>
        <request index="2" response="010000" foes="110001" cont="1"/>
        <request index="3" response="000000" foes="100011" cont="0"/>
        <request index="4" response="000001" foes="000101" cont="0"/>
        <request index="5" response="001100" foes="001100" cont="0"/>
    </junction>
    <junction id="d2" type="traffic_light" x="450.00" y="250.00" incLanes="d3_d2_0 d3_d2_1 e2_d2_0 e2_d2_1 e2_d2_2 e2_d2_3 c2_d2_0 c2_d2_1 c2_d2_2 c2_d2_3 :d2_w1_0 :d2_w2_0 :d2_w3_0 :d2_w0_0" intLanes=":d2_13_0 :d2_13_1 :d2_2_0 :d2_3_0 :d2_4_0 :d2_4_1 :d2_4_2 :d2_14_0 :d2_15_0 :d2_9_0 :d2_16_0 :d2_11_0 :d2_11_1 :d2_c0_0 :d2_c1_0 :d2_c2_0 :d2_c3_0" shape="446.25,261.80 451.75,261.80 451.92,260.97 452.12,260.68 452.42,260.47 452.79,260.34 453.25,260.30 453.25,239.70 452.42,239.53 452.12,239.32 451.92,239.03 451.79,238.66 451.75,238.20 446.25,238.20 446.08,239.03 445.88,239.32 445.58,239.53 445.21,239.66 444.75,239.70 444.75,260.30 445.58,260.47 445.88,260.68 446.08,260.97 446.21,261.34">
        <request index="0"  response="10010000000010000" foes="10010000000010000" cont="1"/>
        <request index="1"  response="10010000001110000" foes="10010000001110000" cont="1"/>
        <request index="2"  response="01011111111110000" foes="01011111111110000" cont="0"/>
        <request index="3"  response="00111100011110000" foes="00111100011110000" cont="0"/>
        <request index="4"  response="10100000000000011" foes="10100000000001111" cont="0"/>
        <request index="5"  response="10100000000000010" foes="10100000000001110" cont="0"/>
        <request index="6"  response="10100000000000000" foes="10100000000001110" cont="0"/>
        <request index="7"  response="01101111100000000" foes="01101111100001100" cont="1"/>
        <request index="8"  response="11000000000000000" foes="11000010010000100" cont="1"/>
        <request index="9"  response="10100000000000000" foes="10100010010000100" cont="0"/>
        <request index="10" response="11000001100000000" foes="11000001110000100" cont="1"/>
        <request index="11" response="10100000000000000" foes="10100000010001100" cont="0"/>
        <request index="12" response="10100000000000000" foes="10100000010001100" cont="0"/>
        <request index="13" response="00000000000000000" foes="00000000000001111" cont="0"/>
        <request index="14" response="00000000000000000" foes="00001101011111000" cont="0"/>
        <request index="15" response="00000000000000000" foes="00000010110000100" cont="0"/>
        <request index="16" response="00000000000000000" foes="00001111101110011" cont="0"/>
    </junction>
    <junction id="d3" type="traffic_light" x="450.00" y="375.00" incLanes="d4_d3_0 d4_d3_1 e3_d3_0 e3_d3_1 :d3_w1_0 :d3_w0_0" intLanes=":d3_4_0 :d3_1_0 :d3_2_0 :d3_3_0 :d3_c0_0 :d3_c1_0" shape="446.25,380.75 451.75,380.75 451.97,379.64 452.25,379.25 452.64,378.97 453.14,378.81 453.75,378.75 453.75,373.25 452.64,373.03 452.25,372.75 451.97,372.36 451.81,371.86 451.75,371.25 446.25,371.25 446.03,372.36 445.75,372.75 445.36,373.03 444.86,373.19 444.25,373.25 444.25,378.75 445.36,378.97 445.75,379.25 446.03,379.64 446.19,380.14">
        <request index="0" response="110100" foes="110100" cont="1"/>
        <request index="1" response="011100" foes="011100" cont="0"/>
        <request index="2" response="100001" foes="100011" cont="0"/>
        <request index="3" response="000000" foes="000010" cont="0"/>
        <request index="4" response="000000" foes="000011" cont="0"/>
        <request index="5" response="000000" foes="000101" cont="0"/>
    </junction>
    <junction id="d4" type="priority" x="450.00" y="500.00" incLanes="e4_d4_0 e4_d4_1 c4_d4_0 c4_d4_1 :d4_w1_0 :d4_w2_0 :d4_w0_0" intLanes=":d4_0_0 :d4_4_0 :d4_5_0 :d4_3_0 :d4_c0_0 :d4_c1_0 :d4_c2_0" shape="453.75,505.25 453.75,494.75 452.64,494.53 452.25,494.25 451.97,493.86 451.81,493.36 451.75,492.75 446.25,492.75 446.03,493.86 445.75,494.25 445.36,494.53 444.86,494.69 444.25,494.75 444.25,505.25">
        <request index="0" response="0000000" foes="1010000" cont="0"/>
        <request index="1" response="0101100" foes="0111100" cont="1"/>
        <request index="2" response="0100000" foes="1100010" cont="1"/>
        <request index="3" response="0000000" foes="1010010" cont="0"/>
        <request index="4" response="0001011" foes="0001011" cont="0"/>
        <request index="5" response="0000000" foes="0000110" cont="0"/>
        <request index="6" response="0001101" foes="0001101" cont="0"/>
    </junction>
    <junction id="e0" type="priority" x="600.00" y="0.00" incLanes="e1_e0_0 e1_e0_1 d0_e0_0 d0_e0_1 :e0_w1_0" intLanes=":e0_0_0 :e0_1_0 :e0_c0_0" shape="594.75,5.25 605.25,5.25 604.96,2.04 604.08,-0.58 602.62,-2.62 600.58,-4.08 597.96,-4.96 594.75,-5.25">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="e1" type="priority" x="600.00" y="125.00" incLanes="e2_e1_0 e2_e1_1 e0_e1_0 e0_e1_1 d1_e1_0 d1_e1_1 :e1_w1_0 :e1_w2_0 :e1_w0_0" intLanes=":e1_0_0 :e1_1_0 :e1_2_0 :e1_3_0 :e1_c0_0 :e1_c1_0 :e1_c2_0" shape="594.75,128.75 605.25,128.75 605.25,119.25 594.75,119.25 594.53,120.36 594.25,120.75 593.86,121.03 593.36,121.19 592.75,121.25 592.75,126.75 593.86,126.97 594.25,127.25 594.53,127.64 594.69,128.14">
        <request index="0" response="0000000" foes="0111100" cont="0"/>
        <request index="1" response="0000000" foes="0111000" cont="0"/>
        <request index="2" response="0100001" foes="1100001" cont="0"/>
        <request index="3" response="0010011" foes="1010011" cont="0"/>
        <request index="4" response="0000011" foes="0001011" cont="0"/>
        <request index="5" response="0000011" foes="0000111" cont="0"/>
        <request index="6" response="0001100" foes="0001100" cont="0"/>
    </junction>
    <junction id="e2" type="traffic_light" x="600.00" y="250.00" incLanes="e3_e2_0 e3_e2_1 e1_e2_0 e1_e2_1 d2_e2_0 d2_e2_1 d2_e2_2 d2_e2_3 :e2_w1_0 :e2_w2_0 :e2_w0_0" intLanes=":e2_8_0 :e2_8_1 :e2_2_0 :e2_3_0 :e2_9_0 :e2_10_0 :e2_10_1 :e2_11_0 :e2_c0_0 :e2_c1_0 :e2_c2_0" shape="594.75,261.80 605.25,261.80 605.25,238.20 594.75,238.20 594.58,239.03 594.38,239.32 594.08,239.53 593.71,239.66 593.25,239.70 593.25,260.30 594.08,260.47 594.38,260.68 594.58,260.97 594.71,261.34">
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
    <junction id="e3" type="priority" x="600.00" y="375.00" incLanes="e4_e3_0 e4_e3_1 e2_e3_0 e2_e3_1 :e3_w1_0 :e3_w2_0 :e3_w0_0" intLanes=":e3_4_0 :e3_1_0 :e3_2_0 :e3_5_0 :e3_c0_0 :e3_c1_0 :e3_c2_0" shape="594.75,380.75 605.25,380.75 605.25,371.25 594.75,371.25 594.53,372.36 594.25,372.75 593.86,373.03 593.36,373.19 592.75,373.25 592.75,378.75 593.86,378.97 594.25,379.25 594.53,379.64 594.69,380.14">
        <request index="0" response="1000000" foes="1011000" cont="1"/>
        <request index="1" response="0000000" foes="0111000" cont="0"/>
        <request index="2" response="0000000" foes="0110000" cont="0"/>
        <request index="3" response="1000011" foes="1100011" cont="1"/>
        <request index="4" response="0000111" foes="0000111" cont="0"/>
        <request index="5" response="0001110" foes="0001110" cont="0"/>
        <request index="6" response="0000000" foes="0001001" cont="0"/>
    </junction>
    <junction id="e4" type="priority" x="600.00" y="500.00" incLanes="e3_e4_0 e3_e4_1 d4_e4_0 d4_e4_1 :e4_w1_0" intLanes=":e4_0_0 :e4_1_0 :e4_c0_0" shape="605.25,494.75 594.75,494.75 594.75,505.25 597.96,504.96 600.58,504.08 602.62,502.62 604.08,500.58 604.96,497.96">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>

    <junction id=":a1_4_0" type="internal" x="-1.07" y="127.11" incLanes=":a1_1_0 a0_a1_1" intLanes=":a1_2_0 :a1_3_0 :a1_c0_0 :a1_c1_0"/>
    <junction id=":a1_5_0" type="internal" x="3.25" y="123.70" incLanes=":a1_2_0" intLanes=":a1_1_0 :a1_c1_0 :a1_c2_0"/>
    <junction id=":a2_8_0" type="internal" x="-0.93" y="255.46" incLanes=":a2_1_0 a1_a2_1" intLanes=":a2_4_0 :a2_7_0 :a2_c0_0 :a2_c1_0"/>
    <junction id=":a2_9_0" type="internal" x="4.62" y="257.80" incLanes=":a2_2_0" intLanes=":a2_2_1 :a2_7_0 :a2_c0_0 :a2_c1_0"/>
    <junction id=":a2_9_1" type="internal" x="2.38" y="257.80" incLanes=":a2_2_1" intLanes=":a2_2_0 :a2_7_0 :a2_c0_0 :a2_c1_0"/>
    <junction id=":a2_10_0" type="internal" x="-1.27" y="242.20" incLanes=":a2_4_0" intLanes=":a2_0_0 :a2_1_0 :a2_7_0 :a2_c1_0 :a2_c2_0"/>
    <junction id=":a2_11_0" type="internal" x="2.75" y="240.33" incLanes=":a2_5_0" intLanes=":a2_c1_0 :a2_c2_0"/>
    <junction id=":a2_11_1" type="internal" x="2.75" y="243.04" incLanes=":a2_5_1" intLanes=":a2_c1_0 :a2_c2_0"/>
    <junction id=":b0_4_0" type="internal" x="151.30" y="3.25" incLanes=":b0_0_0" intLanes=":b0_3_0 :b0_c0_0 :b0_c1_0"/>
    <junction id=":b0_5_0" type="internal" x="147.89" y="-1.07" incLanes=":b0_3_0 c0_b0_1" intLanes=":b0_0_0 :b0_1_0 :b0_c0_0 :b0_c2_0"/>
    <junction id=":b1_4_0" type="internal" x="151.75" y="123.75" incLanes=":b1_0_0" intLanes=":b1_2_0 :b1_c0_0 :b1_c1_0"/>
    <junction id=":b2_13_0" type="internal" x="153.12" y="257.80" incLanes=":b2_0_0" intLanes=":b2_2_0 :b2_7_0 :b2_12_0 :b2_c0_0 :b2_c1_0"/>
    <junction id=":b2_14_0" type="internal" x="151.31" y="256.61" incLanes=":b2_2_0 c2_b2_1" intLanes=":b2_0_0 :b2_1_0 :b2_7_0 :b2_12_0 :b2_c0_0 :b2_c1_0"/>
    <junction id=":b2_15_0" type="internal" x="151.25" y="240.33" incLanes=":b2_5_0" intLanes=":b2_9_0 :b2_9_1 :b2_9_2 :b2_c1_0 :b2_c2_0"/>
    <junction id=":b2_15_1" type="internal" x="151.25" y="243.26" incLanes=":b2_5_1" intLanes=":b2_9_0 :b2_9_1 :b2_9_2 :b2_c1_0 :b2_c2_0"/>
    <junction id=":b2_16_0" type="internal" x="148.06" y="249.15" incLanes=":b2_12_0 c2_b2_1 c2_b2_2 c2_b2_3" intLanes=":b2_0_0 :b2_1_0 :b2_2_0 :b2_3_0 :b2_3_1 :b2_7_0 :b2_8_0 :b2_c0_0 :b2_c3_0"/>
    <junction id=":b3_4_0" type="internal" x="151.25" y="376.75" incLanes=":b3_0_0" intLanes=":b3_2_0 :b3_c0_0 :b3_c1_0"/>
    <junction id=":c0_6_0" type="internal" x="293.50" y="2.90" incLanes=":c0_0_0" intLanes=":c0_3_0 :c0_c0_0 :c0_c2_0"/>
    <junction id=":c0_7_0" type="internal" x="306.50" y="-1.21" incLanes=":c0_1_0" intLanes=":c0_3_0 :c0_4_0 :c0_5_0 :c0_c0_0 :c0_c1_0"/>
    <junction id=":c0_8_0" type="internal" x="306.15" y="3.25" incLanes=":c0_2_0" intLanes=":c0_c0_0 :c0_c1_0"/>
    <junction id=":c0_9_0" type="internal" x="295.11" y="-0.94" incLanes=":c0_5_0 d0_c0_1" intLanes=":c0_1_0 :c0_3_0 :c0_c0_0 :c0_c2_0"/>
    <junction id=":c1_9_0" type="internal" x="299.09" y="127.21" incLanes=":c1_2_0 c0_c1_1 c0_c1_2" intLanes=":c1_3_0 :c1_4_0 :c1_4_1 :c1_7_0 :c1_8_0 :c1_c0_0 :c1_c1_0"/>
    <junction id=":c1_10_0" type="internal" x="306.50" y="123.70" incLanes=":c1_3_0" intLanes=":c1_2_0 :c1_7_0 :c1_c1_0 :c1_c2_0"/>
    <junction id=":c1_11_0" type="internal" x="293.90" y="123.25" incLanes=":c1_6_0" intLanes=":c1_0_0 :c1_0_1 :c1_c2_0 :c1_c3_0"/>
    <junction id=":c2_22_0" type="internal" x="294.00" y="259.67" incLanes=":c2_0_0" intLanes=":c2_6_0 :c2_8_0 :c2_8_1 :c2_15_0 :c2_c0_0 :c2_c3_0"/>
    <junction id=":c2_22_1" type="internal" x="294.00" y="256.96" incLanes=":c2_0_1" intLanes=":c2_6_0 :c2_8_0 :c2_8_1 :c2_15_0 :c2_c0_0 :c2_c3_0"/>
    <junction id=":c2_23_0" type="internal" x="299.09" y="256.03" incLanes=":c2_4_0 c1_c2_1 c1_c2_2" intLanes=":c2_6_0 :c2_8_0 :c2_8_1 :c2_10_0 :c2_11_0 :c2_11_1 :c2_13_0 :c2_13_1 :c2_17_0 :c2_19_0 :c2_19_1 :c2_21_0 :c2_c0_0 :c2_c1_0"/>
    <junction id=":c2_24_0" type="internal" x="307.87" y="257.80" incLanes=":c2_5_0" intLanes=":c2_7_0 :c2_13_0 :c2_13_1 :c2_21_0 :c2_c0_0 :c2_c1_0"/>
    <junction id=":c2_25_0" type="internal" x="306.16" y="256.61" incLanes=":c2_7_0 d2_c2_1" intLanes=":c2_5_0 :c2_6_0 :c2_13_0 :c2_13_1 :c2_21_0 :c2_c0_0 :c2_c1_0"/>
    <junction id=":c2_26_0" type="internal" x="305.53" y="250.89" incLanes=":c2_10_0 b2_c2_1 b2_c2_2 b2_c2_3" intLanes=":c2_2_0 :c2_2_1 :c2_4_0 :c2_13_0 :c2_13_1 :c2_15_0 :c2_16_0 :c2_17_0 :c2_18_0 :c2_19_0 :c2_19_1 :c2_c1_0 :c2_c2_0"/>
    <junction id=":c2_27_0" type="internal" x="306.00" y="240.33" incLanes=":c2_11_0" intLanes=":c2_4_0 :c2_17_0 :c2_19_0 :c2_19_1 :c2_c1_0 :c2_c2_0"/>
    <junction id=":c2_27_1" type="internal" x="306.00" y="243.04" incLanes=":c2_11_1" intLanes=":c2_4_0 :c2_17_0 :c2_19_0 :c2_19_1 :c2_c1_0 :c2_c2_0"/>
    <junction id=":c2_28_0" type="internal" x="300.91" y="243.97" incLanes=":c2_15_0 c3_c2_1 c3_c2_2" intLanes=":c2_0_0 :c2_0_1 :c2_2_0 :c2_2_1 :c2_6_0 :c2_8_0 :c2_8_1 :c2_10_0 :c2_17_0 :c2_19_0 :c2_19_1 :c2_21_0 :c2_c2_0 :c2_c3_0"/>
    <junction id=":c2_29_0" type="internal" x="292.13" y="242.20" incLanes=":c2_16_0" intLanes=":c2_2_0 :c2_2_1 :c2_10_0 :c2_18_0 :c2_c2_0 :c2_c3_0"/>
    <junction id=":c2_30_0" type="internal" x="293.84" y="243.39" incLanes=":c2_18_0 b2_c2_1" intLanes=":c2_2_0 :c2_2_1 :c2_10_0 :c2_16_0 :c2_17_0 :c2_c2_0 :c2_c3_0"/>
    <junction id=":c2_31_0" type="internal" x="294.47" y="249.11" incLanes=":c2_21_0 d2_c2_1 d2_c2_2 d2_c2_3" intLanes=":c2_2_0 :c2_2_1 :c2_4_0 :c2_5_0 :c2_6_0 :c2_7_0 :c2_8_0 :c2_8_1 :c2_13_0 :c2_13_1 :c2_15_0 :c2_c0_0 :c2_c3_0"/>
    <junction id=":c3_9_0" type="internal" x="293.50" y="376.30" incLanes=":c3_0_0" intLanes=":c3_4_0 :c3_8_0 :c3_c0_0 :c3_c3_0"/>
    <junction id=":c3_10_0" type="internal" x="306.10" y="376.75" incLanes=":c3_3_0" intLanes=":c3_6_0 :c3_6_1 :c3_c0_0 :c3_c1_0"/>
    <junction id=":c3_11_0" type="internal" x="300.91" y="372.79" incLanes=":c3_8_0 c4_c3_1 c4_c3_2" intLanes=":c3_0_0 :c3_1_0 :c3_1_1 :c3_4_0 :c3_5_0 :c3_c2_0 :c3_c3_0"/>
    <junction id=":c4_6_0" type="internal" x="304.89" y="500.94" incLanes=":c4_1_0 b4_c4_1" intLanes=":c4_3_0 :c4_5_0 :c4_c0_0 :c4_c1_0"/>
    <junction id=":c4_7_0" type="internal" x="306.50" y="497.10" incLanes=":c4_2_0" intLanes=":c4_5_0 :c4_c0_0 :c4_c1_0"/>
    <junction id=":c4_8_0" type="internal" x="293.50" y="501.21" incLanes=":c4_3_0" intLanes=":c4_0_0 :c4_1_0 :c4_5_0 :c4_c1_0 :c4_c2_0"/>
    <junction id=":c4_9_0" type="internal" x="293.85" y="496.75" incLanes=":c4_4_0" intLanes=":c4_c1_0 :c4_c2_0"/>
    <junction id=":d1_4_0" type="internal" x="448.75" y="123.25" incLanes=":d1_2_0" intLanes=":d1_0_0 :d1_c0_0 :d1_c1_0"/>
    <junction id=":d2_13_0" type="internal" x="448.75" y="259.67" incLanes=":d2_0_0" intLanes=":d2_4_0 :d2_4_1 :d2_4_2 :d2_c0_0 :d2_c3_0"/>
    <junction id=":d2_13_1" type="internal" x="448.75" y="256.74" incLanes=":d2_0_1" intLanes=":d2_4_0 :d2_4_1 :d2_4_2 :d2_c0_0 :d2_c3_0"/>
    <junction id=":d2_14_0" type="internal" x="451.94" y="250.85" incLanes=":d2_7_0 c2_d2_1 c2_d2_2 c2_d2_3" intLanes=":d2_2_0 :d2_3_0 :d2_8_0 :d2_9_0 :d2_10_0 :d2_11_0 :d2_11_1 :d2_c1_0 :d2_c2_0"/>
    <junction id=":d2_15_0" type="internal" x="446.88" y="242.20" incLanes=":d2_8_0" intLanes=":d2_2_0 :d2_7_0 :d2_10_0 :d2_c2_0 :d2_c3_0"/>
    <junction id=":d2_16_0" type="internal" x="448.69" y="243.39" incLanes=":d2_10_0 c2_d2_1" intLanes=":d2_2_0 :d2_7_0 :d2_8_0 :d2_9_0 :d2_c2_0 :d2_c3_0"/>
    <junction id=":d3_4_0" type="internal" x="448.25" y="376.25" incLanes=":d3_0_0" intLanes=":d3_2_0 :d3_c0_0 :d3_c1_0"/>
    <junction id=":d4_4_0" type="internal" x="452.11" y="501.07" incLanes=":d4_1_0 c4_d4_1" intLanes=":d4_2_0 :d4_3_0 :d4_c0_0 :d4_c1_0"/>
    <junction id=":d4_5_0" type="internal" x="448.70" y="496.75" incLanes=":d4_2_0" intLanes=":d4_1_0 :d4_c1_0 :d4_c2_0"/>
    <junction id=":e2_8_0" type="internal" x="597.25" y="259.67" incLanes=":e2_0_0" intLanes=":e2_c0_0 :e2_c2_0"/>
    <junction id=":e2_8_1" type="internal" x="597.25" y="256.96" incLanes=":e2_0_1" intLanes=":e2_c0_0 :e2_c2_0"/>
    <junction id=":e2_9_0" type="internal" x="600.93" y="244.54" incLanes=":e2_4_0 e3_e2_1" intLanes=":e2_2_0 :e2_7_0 :e2_c1_0 :e2_c2_0"/>
    <junction id=":e2_10_0" type="internal" x="595.38" y="242.20" incLanes=":e2_5_0" intLanes=":e2_2_0 :e2_5_1 :e2_c1_0 :e2_c2_0"/>
    <junction id=":e2_10_1" type="internal" x="597.62" y="242.20" incLanes=":e2_5_1" intLanes=":e2_2_0 :e2_5_0 :e2_c1_0 :e2_c2_0"/>
    <junction id=":e2_11_0" type="internal" x="601.27" y="257.80" incLanes=":e2_7_0" intLanes=":e2_2_0 :e2_3_0 :e2_4_0 :e2_c0_0 :e2_c2_0"/>
    <junction id=":e3_4_0" type="internal" x="596.75" y="376.30" incLanes=":e3_0_0" intLanes=":e3_3_0 :e3_c0_0 :e3_c2_0"/>
    <junction id=":e3_5_0" type="internal" x="601.07" y="372.89" incLanes=":e3_3_0 e4_e3_1" intLanes=":e3_0_0 :e3_1_0 :e3_c1_0 :e3_c2_0"/>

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
    <connection from=":b2_8" to="b2_a2" fromLane="0" toLane="3" dir="l" state="M"/>
    <connection from=":b2_9" to="b2_c2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b2_9" to="b2_c2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":b2_9" to="b2_c2" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":b2_12" to="b2_b3" fromLane="0" toLane="1" via=":b2_16_0" dir="l" state="m"/>
    <connection from=":b2_16" to="b2_b3" fromLane="0" toLane="1" dir="l" state="m"/>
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
    <connection from=":c1_8" to="c1_c2" fromLane="0" toLane="2" dir="l" state="M"/>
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
    <connection from=":c3_5" to="c3_c2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":c3_6" to="c3_c4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c3_6" to="c3_c4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":c3_8" to="c3_b3" fromLane="0" toLane="1" via=":c3_11_0" dir="l" state="m"/>
    <connection from=":c3_11" to="c3_b3" fromLane="0" toLane="1" dir="l" state="m"/>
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
    <connection from=":d2_3" to="d2_e2" fromLane="0" toLane="3" dir="l" state="M"/>
    <connection from=":d2_4" to="d2_c2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":d2_4" to="d2_c2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":d2_4" to="d2_c2" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":d2_7" to="d2_d1" fromLane="0" toLane="1" via=":d2_14_0" dir="l" state="m"/>
    <connection from=":d2_14" to="d2_d1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":d2_8" to="d2_d1" fromLane="0" toLane="1" via=":d2_15_0" dir="r" state="m"/>
    <connection from=":d2_15" to="d2_d1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":d2_9" to="d2_e2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":d2_10" to="d2_d1" fromLane="0" toLane="1" via=":d2_16_0" dir="r" state="m"/>
    <connection from=":d2_16" to="d2_d1" fromLane="0" toLane="1" dir="r" state="m"/>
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
