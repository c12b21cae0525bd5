<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T07:18:49.135637+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="cases.nod.xml"/>
        <edge-files value="cases.edg.xml"/>
        <type-files value="cases.typ.xml"/>
    </input>

    <output>
        <output-file value="/work/main/sumo_nets/cases/cases.net.xml"/>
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

    <location netOffset="0.00,600.00" convBoundary="0.00,0.00,300.00,600.00" origBoundary="0.00,-600.00,300.00,0.00" projParameter="!"/>

    <type id="main" priority="3" numLanes="1" speed="13.89" width="3.50"/>
    <type id="street" priority="2" numLanes="1" speed="13.89" width="3.50"/>

    <edge id=":a0_w0" function="walkingarea">
        <lane id=":a0_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.00" width="2.00" shape="0.00,596.50 0.00,594.50 0.00,605.50 0.00,603.50"/>
    </edge>
    <edge id=":a1_w0" function="walkingarea">
        <lane id=":a1_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.00" width="2.00" shape="300.00,603.50 300.00,605.50 300.00,594.50 300.00,596.50"/>
    </edge>
    <edge id=":be_w0" function="walkingarea">
        <lane id=":be_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.00" width="2.00" shape="280.00,303.50 280.00,305.50 280.00,294.50 280.00,296.50"/>
    </edge>
    <edge id=":bj_0" function="internal">
        <lane id=":bj_0_0" index="0" disallow="pedestrian" speed="8.81" length="17.34" width="3.50" shape="78.25,312.50 77.58,307.80 75.56,304.44 72.20,302.42 67.50,301.75"/>
    </edge>
    <edge id=":bj_1" function="internal">
        <lane id=":bj_1_0" index="0" disallow="pedestrian" speed="10.07" length="22.98" width="3.50" shape="78.25,312.50 79.14,306.27 81.81,301.81 86.27,299.14 92.50,298.25"/>
    </edge>
    <edge id=":bj_2" function="internal">
        <lane id=":bj_2_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="92.50,301.75 87.80,302.42 84.44,304.44 82.42,307.80 82.32,308.50"/>
    </edge>
    <edge id=":bj_3" function="internal">
        <lane id=":bj_3_0" index="0" disallow="pedestrian" speed="13.89" length="25.00" width="3.50" shape="92.50,301.75 67.50,301.75"/>
    </edge>
    <edge id=":bj_6" function="internal">
        <lane id=":bj_6_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="82.32,308.50 81.75,312.50"/>
    </edge>
    <edge id=":bj_4" function="internal">
        <lane id=":bj_4_0" index="0" disallow="pedestrian" speed="13.89" length="25.00" width="3.50" shape="67.50,298.25 92.50,298.25"/>
    </edge>
    <edge id=":bj_5" function="internal">
        <lane id=":bj_5_0" index="0" disallow="pedestrian" speed="10.07" length="6.07" width="3.50" shape="67.50,298.25 73.51,299.11"/>
    </edge>
    <edge id=":bj_7" function="internal">
        <lane id=":bj_7_0" index="0" disallow="pedestrian" speed="10.07" length="16.91" width="3.50" shape="73.51,299.11 73.73,299.14 78.19,301.81 80.86,306.27 81.75,312.50"/>
    </edge>
    <edge id=":bj_c0" function="crossing" crossingEdges="bj_bn bn_bj">
        <lane id=":bj_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="83.50,310.50 76.50,310.50" outlineShape="83.60,312.50 76.40,312.50 76.39,310.61 76.06,308.94 75.88,308.50 84.12,308.50 83.94,308.94 83.61,310.61"/>
    </edge>
    <edge id=":bj_c1" function="crossing" crossingEdges="bj_be be_bj">
        <lane id=":bj_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="90.50,296.50 90.50,303.50" outlineShape="92.50,296.50 92.50,303.50 90.61,303.61 88.94,303.94 88.50,304.12 88.50,296.50"/>
    </edge>
    <edge id=":bj_c2" function="crossing" crossingEdges="bj_bw bw_bj">
        <lane id=":bj_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="69.50,303.50 69.50,296.50" outlineShape="67.50,303.50 67.50,296.50 71.50,296.50 71.50,304.12 71.06,303.94 69.39,303.61"/>
    </edge>
    <edge id=":bj_w0" function="walkingarea">
        <lane id=":bj_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="67.50,303.50 67.50,305.50 74.50,312.50 76.50,312.50 76.39,310.61 76.06,308.94 75.50,307.50 74.72,306.28 73.72,305.28 72.50,304.50 71.06,303.94 69.39,303.61"/>
    </edge>
    <edge id=":bj_w1" function="walkingarea">
        <lane id=":bj_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="83.50,312.50 85.50,312.50 92.50,305.50 92.50,303.50 90.61,303.61 88.94,303.94 87.50,304.50 86.28,305.28 85.28,306.28 84.50,307.50 83.94,308.94 83.61,310.61"/>
    </edge>
    <edge id=":bj_w2" function="walkingarea">
        <lane id=":bj_w2_0" index="0" allow="pedestrian" speed="2.78" length="16.09" width="4.00" shape="88.50,296.50 92.50,296.50 92.50,294.50 67.50,294.50 67.50,296.50 71.50,296.50"/>
    </edge>
    <edge id=":bn_w0" function="walkingarea">
        <lane id=":bn_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.00" width="2.00" shape="76.50,500.00 74.50,500.00 85.50,500.00 83.50,500.00"/>
    </edge>
    <edge id=":bw_w0" function="walkingarea">
        <lane id=":bw_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.00" width="2.00" shape="0.00,296.50 0.00,294.50 0.00,305.50 0.00,303.50"/>
    </edge>
    <edge id=":c0_w0" function="walkingarea">
        <lane id=":c0_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.00" width="2.00" shape="0.00,-3.50 0.00,-5.50 -0.00,5.50 -0.00,3.50"/>
    </edge>
    <edge id=":c1_w0" function="walkingarea">
        <lane id=":c1_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.00" width="2.00" shape="111.50,165.00 109.50,165.00 120.50,165.00 118.50,165.00"/>
    </edge>

    <edge id="a_e" from="a0" to="a1" priority="2" type="street">
        <lane id="a_e_0" index="0" allow="pedestrian" speed="13.89" length="300.00" width="2.00" shape="0.00,595.50 300.00,595.50"/>
        <lane id="a_e_1" index="1" disallow="pedestrian" speed="13.89" length="300.00" width="3.50" shape="0.00,598.25 300.00,598.25"/>
    </edge>
    <edge id="a_w" from="a1" to="a0" priority="2" type="street">
        <lane id="a_w_0" index="0" allow="pedestrian" speed="13.89" length="300.00" width="2.00" shape="300.00,604.50 0.00,604.50"/>
        <lane id="a_w_1" index="1" disallow="pedestrian" speed="13.89" length="300.00" width="3.50" shape="300.00,601.75 0.00,601.75"/>
    </edge>
    <edge id="be_bj" from="be" to="bj" priority="3" type="main">
        <lane id="be_bj_0" index="0" allow="pedestrian" speed="13.89" length="187.50" width="2.00" shape="280.00,304.50 92.50,304.50"/>
        <lane id="be_bj_1" index="1" disallow="pedestrian" speed="13.89" length="187.50" width="3.50" shape="280.00,301.75 92.50,301.75"/>
    </edge>
    <edge id="bj_be" from="bj" to="be" priority="3" type="main">
        <lane id="bj_be_0" index="0" allow="pedestrian" speed="13.89" length="187.50" width="2.00" shape="92.50,295.50 280.00,295.50"/>
        <lane id="bj_be_1" index="1" disallow="pedestrian" speed="13.89" length="187.50" width="3.50" shape="92.50,298.25 280.00,298.25"/>
    </edge>
    <edge id="bj_bn" from="bj" to="bn" priority="2" type="street">
        <lane id="bj_bn_0" index="0" allow="pedestrian" speed="13.89" length="187.50" width="2.00" shape="84.50,312.50 84.50,500.00"/>
        <lane id="bj_bn_1" index="1" disallow="pedestrian" speed="13.89" length="187.50" width="3.50" shape="81.75,312.50 81.75,500.00"/>
    </edge>
    <edge id="bj_bw" from="bj" to="bw" priority="3" type="main">
        <lane id="bj_bw_0" index="0" allow="pedestrian" speed="13.89" length="67.50" width="2.00" shape="67.50,304.50 0.00,304.50"/>
        <lane id="bj_bw_1" index="1" disallow="pedestrian" speed="13.89" length="67.50" width="3.50" shape="67.50,301.75 0.00,301.75"/>
    </edge>
    <edge id="bn_bj" from="bn" to="bj" priority="2" type="street">
        <lane id="bn_bj_0" index="0" allow="pedestrian" speed="13.89" length="187.50" width="2.00" shape="75.50,500.00 75.50,312.50"/>
        <lane id="bn_bj_1" index="1" disallow="pedestrian" speed="13.89" length="187.50" width="3.50" shape="78.25,500.00 78.25,312.50"/>
    </edge>
    <edge id="bw_bj" from="bw" to="bj" priority="3" type="main">
        <lane id="bw_bj_0" index="0" allow="pedestrian" speed="13.89" length="67.50" width="2.00" shape="0.00,295.50 67.50,295.50"/>
        <lane id="bw_bj_1" index="1" disallow="pedestrian" speed="13.89" length="67.50" width="3.50" shape="0.00,298.25 67.50,298.25"/>
    </edge>
    <edge id="c_in" from="c0" to="c1" priority="2" type="street" shape="0.00,0.00 100.00,0.00 101.96,0.13 103.88,0.51 105.74,1.14 107.50,2.01 109.13,3.10 110.61,4.39 111.90,5.87 112.99,7.50 113.86,9.26 114.49,11.12 114.87,13.04 115.00,15.00 115.00,165.00">
        <lane id="c_in_0" index="0" allow="pedestrian" speed="13.89" length="278.46" width="2.00" shape="0.00,-4.50 100.15,-4.50 102.55,-4.34 105.04,-3.85 107.47,-3.03 109.76,-1.89 111.87,-0.48 113.80,1.20 115.48,3.13 116.89,5.24 118.03,7.53 118.85,9.96 119.34,12.45 119.50,14.85 119.50,165.00"/>
        <lane id="c_in_1" index="1" disallow="pedestrian" speed="13.89" length="278.46" width="3.50" shape="0.00,-1.75 100.06,-1.75 102.19,-1.61 104.33,-1.18 106.41,-0.48 108.38,0.49 110.20,1.71 111.85,3.15 113.29,4.80 114.51,6.62 115.48,8.59 116.18,10.67 116.61,12.81 116.75,14.94 116.75,165.00"/>
    </edge>
    <edge id="c_out" from="c1" to="c0" priority="2" type="street" shape="115.00,165.00 115.00,15.00 114.87,13.04 114.49,11.12 113.86,9.26 112.99,7.50 111.90,5.87 110.61,4.39 109.13,3.10 107.50,2.01 105.74,1.14 103.88,0.51 101.96,0.13 100.00,0.00 0.00,0.00">
        <lane id="c_out_0" index="0" allow="pedestrian" speed="13.89" length="268.63" width="2.00" shape="110.50,165.00 110.50,15.15 110.40,13.63 110.13,12.28 109.69,10.99 109.09,9.76 108.32,8.61 107.42,7.58 106.39,6.68 105.24,5.91 104.01,5.31 102.72,4.87 101.37,4.60 99.85,4.50 -0.00,4.50"/>
        <lane id="c_out_1" index="1" disallow="pedestrian" speed="13.89" length="268.63" width="3.50" shape="113.25,165.00 113.25,15.06 113.13,13.27 112.80,11.57 112.24,9.93 111.47,8.38 110.51,6.94 109.37,5.63 108.06,4.49 106.62,3.53 105.07,2.76 103.43,2.20 101.73,1.87 99.94,1.75 -0.00,1.75"/>
    </edge>

    <junction id="a0" type="dead_end" x="0.00" y="600.00" incLanes="a_w_0 a_w_1" intLanes="" shape="0.00,600.00 0.00,605.50 0.00,600.00"/>
    <junction id="a1" type="dead_end" x="300.00" y="600.00" incLanes="a_e_0 a_e_1" intLanes="" shape="300.00,600.00 300.00,594.50 300.00,600.00"/>
    <junction id="be" type="dead_end" x="280.00" y="300.00" incLanes="bj_be_0 bj_be_1" intLanes="" shape="280.00,300.00 280.00,294.50 280.00,300.00"/>
    <junction id="bj" type="priority" x="80.00" y="300.00" incLanes="bn_bj_0 bn_bj_1 be_bj_0 be_bj_1 bw_bj_0 bw_bj_1 :bj_w1_0 :bj_w2_0 :bj_w0_0" intLanes=":bj_0_0 :bj_1_0 :bj_6_0 :bj_3_0 :bj_4_0 :bj_7_0 :bj_c0_0 :bj_c1_0 :bj_c2_0" shape="74.50,312.50 85.50,312.50 85.85,309.73 86.28,308.61 86.88,307.66 87.66,306.88 88.61,306.28 89.73,305.85 91.03,305.59 92.50,305.50 92.50,294.50 67.50,294.50 67.50,305.50 70.27,305.85 71.39,306.28 72.34,306.88 73.12,307.66 73.72,308.61 74.15,309.73 74.41,311.03" radius="7.00">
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
    <junction id="bn" type="dead_end" x="80.00" y="500.00" incLanes="bj_bn_0 bj_bn_1" intLanes="" shape="80.00,500.00 85.50,500.00 80.00,500.00"/>
    <junction id="bw" type="dead_end" x="0.00" y="300.00" incLanes="bj_bw_0 bj_bw_1" intLanes="" shape="0.00,300.00 0.00,305.50 0.00,300.00"/>
    <junction id="c0" type="dead_end" x="0.00" y="0.00" incLanes="c_out_0 c_out_1" intLanes="" shape="0.00,-0.00 -0.00,5.50 0.00,0.00"/>
    <junction id="c1" type="dead_end" x="115.00" y="165.00" incLanes="c_in_0 c_in_1" intLanes="" shape="115.00,165.00 120.50,165.00 115.00,165.00"/>

    <junction id=":bj_6_0" type="internal" x="82.32" y="308.50" incLanes=":bj_2_0" intLanes=":bj_5_0 :bj_c0_0 :bj_c1_0"/>
    <junction id=":bj_7_0" type="internal" x="73.51" y="299.11" incLanes=":bj_5_0 be_bj_1" intLanes=":bj_1_0 :bj_2_0 :bj_3_0 :bj_c0_0 :bj_c2_0"/>

    <connection from="be_bj" to="bj_bn" fromLane="1" toLane="1" via=":bj_2_0" dir="r" state="m"/>
    <connection from="be_bj" to="bj_bw" fromLane="1" toLane="1" via=":bj_3_0" dir="s" state="M"/>
    <connection from="bn_bj" to="bj_bw" fromLane="1" toLane="1" via=":bj_0_0" dir="r" state="m"/>
    <connection from="bn_bj" to="bj_be" fromLane="1" toLane="1" via=":bj_1_0" dir="l" state="m"/>
    <connection from="bw_bj" to="bj_be" fromLane="1" toLane="1" via=":bj_4_0" dir="s" state="M"/>
    <connection from="bw_bj" to="bj_bn" fromLane="1" toLane="1" via=":bj_5_0" dir="l" state="m"/>

    <connection from=":bj_0" to="bj_bw" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":bj_1" to="bj_be" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":bj_2" to="bj_bn" fromLane="0" toLane="1" via=":bj_6_0" dir="r" state="m"/>
    <connection from=":bj_6" to="bj_bn" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":bj_3" to="bj_bw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":bj_4" to="bj_be" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":bj_5" to="bj_bn" fromLane="0" toLane="1" via=":bj_7_0" dir="l" state="m"/>
    <connection from=":bj_7" to="bj_bn" fromLane="0" toLane="1" dir="l" state="m"/>

    <connection from=":a0_w0" to="a_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a_w" to=":a0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a1_w0" to="a_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="a_e" to=":a1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":be_w0" to="be_bj" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="bj_be" to=":be_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bj_c0" to=":bj_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bj_c1" to=":bj_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bj_c2" to=":bj_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bj_w0" to=":bj_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":bj_w0" to="bj_bw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="bn_bj" to=":bj_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bj_w1" to=":bj_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":bj_w1" to="bj_bn" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="be_bj" to=":bj_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bj_w2" to=":bj_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":bj_w2" to="bj_be" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="bw_bj" to=":bj_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bn_w0" to="bn_bj" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="bj_bn" to=":bn_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bw_w0" to="bw_bj" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="bj_bw" to=":bw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c0_w0" to="c_in" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c_out" to=":c0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1_w0" to="c_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c_in" to=":c1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
