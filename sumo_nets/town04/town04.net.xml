<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T04:57:35.743802+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="town04.nod.xml"/>
        <edge-files value="town04.edg.xml"/>
        <connection-files value="town04.con.xml"/>
        <type-files value="town04.typ.xml"/>
    </input>

    <output>
        <output-file value="town04.net.xml"/>
    </output>

    <processing>
        <roundabouts.guess value="false"/>
    </processing>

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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,1400.00,720.00" origBoundary="0.00,0.00,1400.00,720.00" projParameter="!"/>

    <type id="main" priority="4" numLanes="2" speed="13.89" width="3.25"/>
    <type id="motorway" priority="10" numLanes="3" speed="30.56" disallow="pedestrian moped bicycle" oneway="1" width="3.50"/>
    <type id="motorway_curve" priority="10" numLanes="3" speed="27.78" disallow="pedestrian moped bicycle" oneway="1" width="3.50"/>
    <type id="ramp" priority="6" numLanes="1" speed="16.67" disallow="pedestrian moped bicycle" oneway="1" width="3.50"/>
    <type id="street" priority="3" numLanes="1" speed="13.89" width="3.25"/>

    <edge id=":cc_0" function="internal">
        <lane id=":cc_0_0" index="0" disallow="pedestrian" speed="8.74" length="13.09" width="3.25" shape="695.12,372.25 694.46,367.60 692.47,364.28 689.15,362.29 688.50,362.20"/>
    </edge>
    <edge id=":cc_1" function="internal">
        <lane id=":cc_1_0" index="0" disallow="pedestrian" speed="13.89" length="24.50" width="3.25" shape="695.12,372.25 695.12,347.75"/>
        <lane id=":cc_1_1" index="1" disallow="pedestrian" speed="13.89" length="24.50" width="3.25" shape="698.38,372.25 698.38,347.75"/>
    </edge>
    <edge id=":cc_3" function="internal">
        <lane id=":cc_3_0" index="0" disallow="pedestrian" speed="10.48" length="4.25" width="3.25" shape="698.38,372.25 699.11,368.06"/>
    </edge>
    <edge id=":cc_14" function="internal">
        <lane id=":cc_14_0" index="0" disallow="pedestrian" speed="8.74" length="4.04" width="3.25" shape="688.50,362.20 684.50,361.62"/>
    </edge>
    <edge id=":cc_15" function="internal">
        <lane id=":cc_15_0" index="0" disallow="pedestrian" speed="10.48" length="20.80" width="3.25" shape="699.11,368.06 699.45,366.18 702.66,361.84 708.01,359.24 715.50,358.38"/>
    </edge>
    <edge id=":cc_4" function="internal">
        <lane id=":cc_4_0" index="0" disallow="pedestrian" speed="8.74" length="13.09" width="3.25" shape="715.50,361.62 710.85,362.29 707.53,364.28 705.54,367.60 705.45,368.25"/>
    </edge>
    <edge id=":cc_5" function="internal">
        <lane id=":cc_5_0" index="0" disallow="pedestrian" speed="13.89" length="31.00" width="3.25" shape="715.50,361.62 684.50,361.62"/>
    </edge>
    <edge id=":cc_6" function="internal">
        <lane id=":cc_6_0" index="0" disallow="pedestrian" speed="10.48" length="6.36" width="3.25" shape="715.50,361.62 709.18,360.89"/>
    </edge>
    <edge id=":cc_16" function="internal">
        <lane id=":cc_16_0" index="0" disallow="pedestrian" speed="8.74" length="4.04" width="3.25" shape="705.45,368.25 704.88,372.25"/>
    </edge>
    <edge id=":cc_17" function="internal">
        <lane id=":cc_17_0" index="0" disallow="pedestrian" speed="10.48" length="18.69" width="3.25" shape="709.18,360.89 708.01,360.76 702.66,358.16 699.45,353.82 698.38,347.75"/>
    </edge>
    <edge id=":cc_7" function="internal">
        <lane id=":cc_7_0" index="0" disallow="pedestrian" speed="8.74" length="13.09" width="3.25" shape="704.88,347.75 705.54,352.40 707.53,355.72 710.85,357.71 711.50,357.80"/>
    </edge>
    <edge id=":cc_8" function="internal">
        <lane id=":cc_8_0" index="0" disallow="pedestrian" speed="13.89" length="24.50" width="3.25" shape="704.88,347.75 704.88,372.25"/>
        <lane id=":cc_8_1" index="1" disallow="pedestrian" speed="13.89" length="24.50" width="3.25" shape="701.62,347.75 701.62,372.25"/>
    </edge>
    <edge id=":cc_10" function="internal">
        <lane id=":cc_10_0" index="0" disallow="pedestrian" speed="10.48" length="4.25" width="3.25" shape="701.62,347.75 700.89,351.94"/>
    </edge>
    <edge id=":cc_18" function="internal">
        <lane id=":cc_18_0" index="0" disallow="pedestrian" speed="8.74" length="4.04" width="3.25" shape="711.50,357.80 715.50,358.38"/>
    </edge>
    <edge id=":cc_19" function="internal">
        <lane id=":cc_19_0" index="0" disallow="pedestrian" speed="10.48" length="20.80" width="3.25" shape="700.89,351.94 700.55,353.82 697.34,358.16 691.99,360.76 684.50,361.62"/>
    </edge>
    <edge id=":cc_11" function="internal">
        <lane id=":cc_11_0" index="0" disallow="pedestrian" speed="8.74" length="13.09" width="3.25" shape="684.50,358.38 689.15,357.71 692.47,355.72 694.46,352.40 694.55,351.75"/>
    </edge>
    <edge id=":cc_12" function="internal">
        <lane id=":cc_12_0" index="0" disallow="pedestrian" speed="13.89" length="31.00" width="3.25" shape="684.50,358.38 715.50,358.38"/>
    </edge>
    <edge id=":cc_13" function="internal">
        <lane id=":cc_13_0" index="0" disallow="pedestrian" speed="10.48" length="6.36" width="3.25" shape="684.50,358.38 690.82,359.11"/>
    </edge>
    <edge id=":cc_20" function="internal">
        <lane id=":cc_20_0" index="0" disallow="pedestrian" speed="8.74" length="4.04" width="3.25" shape="694.55,351.75 695.12,347.75"/>
    </edge>
    <edge id=":cc_21" function="internal">
        <lane id=":cc_21_0" index="0" disallow="pedestrian" speed="10.48" length="18.69" width="3.25" shape="690.82,359.11 691.99,359.24 697.34,361.84 700.55,366.18 701.62,372.25"/>
    </edge>
    <edge id=":cc_c0" function="crossing" crossingEdges="cc_cn cn_cc">
        <lane id=":cc_c0_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="706.50,370.25 693.50,370.25" outlineShape="706.50,372.25 693.50,372.25 693.39,370.36 693.06,368.69 692.88,368.25 707.12,368.25 706.94,368.69 706.61,370.36"/>
    </edge>
    <edge id=":cc_c1" function="crossing" crossingEdges="cc_ec ec_cc">
        <lane id=":cc_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="713.50,356.75 713.50,363.25" outlineShape="715.50,356.75 715.50,363.25 713.61,363.36 711.94,363.69 711.50,363.87 711.50,356.13 711.94,356.31 713.61,356.64"/>
    </edge>
    <edge id=":cc_c2" function="crossing" crossingEdges="cc_cs cs_cc">
        <lane id=":cc_c2_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="693.50,349.75 706.50,349.75" outlineShape="693.50,347.75 706.50,347.75 706.61,349.64 706.94,351.31 707.12,351.75 692.88,351.75 693.06,351.31 693.39,349.64"/>
    </edge>
    <edge id=":cc_c3" function="crossing" crossingEdges="cc_wc wc_cc">
        <lane id=":cc_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="686.50,363.25 686.50,356.75" outlineShape="684.50,363.25 684.50,356.75 686.39,356.64 688.06,356.31 688.50,356.13 688.50,363.87 688.06,363.69 686.39,363.36"/>
    </edge>
    <edge id=":cc_w0" function="walkingarea">
        <lane id=":cc_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="684.50,363.25 684.50,365.25 691.50,372.25 693.50,372.25 693.39,370.36 693.06,368.69 692.50,367.25 691.72,366.03 690.72,365.03 689.50,364.25 688.06,363.69 686.39,363.36"/>
    </edge>
    <edge id=":cc_w1" function="walkingarea">
        <lane id=":cc_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="706.50,372.25 708.50,372.25 715.50,365.25 715.50,363.25 713.61,363.36 711.94,363.69 710.50,364.25 709.28,365.03 708.28,366.03 707.50,367.25 706.94,368.69 706.61,370.36"/>
    </edge>
    <edge id=":cc_w2" function="walkingarea">
        <lane id=":cc_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="715.50,356.75 715.50,354.75 708.50,347.75 706.50,347.75 706.61,349.64 706.94,351.31 707.50,352.75 708.28,353.97 709.28,354.97 710.50,355.75 711.94,356.31 713.61,356.64"/>
    </edge>
    <edge id=":cc_w3" function="walkingarea">
        <lane id=":cc_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="693.50,347.75 691.50,347.75 684.50,354.75 684.50,356.75 686.39,356.64 688.06,356.31 689.50,355.75 690.72,354.97 691.72,353.97 692.50,352.75 693.06,351.31 693.39,349.64"/>
    </edge>
    <edge id=":cn_0" function="internal">
        <lane id=":cn_0_0" index="0" disallow="pedestrian" speed="8.74" length="13.09" width="3.25" shape="695.12,522.25 694.46,517.60 692.47,514.28 689.15,512.29 688.50,512.20"/>
    </edge>
    <edge id=":cn_1" function="internal">
        <lane id=":cn_1_0" index="0" disallow="pedestrian" speed="13.89" length="24.50" width="3.25" shape="695.12,522.25 695.12,497.75"/>
        <lane id=":cn_1_1" index="1" disallow="pedestrian" speed="13.89" length="24.50" width="3.25" shape="698.38,522.25 698.38,497.75"/>
    </edge>
    <edge id=":cn_3" function="internal">
        <lane id=":cn_3_0" index="0" disallow="pedestrian" speed="10.48" length="4.25" width="3.25" shape="698.38,522.25 699.11,518.06"/>
    </edge>
    <edge id=":cn_14" function="internal">
        <lane id=":cn_14_0" index="0" disallow="pedestrian" speed="8.74" length="4.04" width="3.25" shape="688.50,512.20 684.50,511.62"/>
    </edge>
    <edge id=":cn_15" function="internal">
        <lane id=":cn_15_0" index="0" disallow="pedestrian" speed="10.48" length="20.80" width="3.25" shape="699.11,518.06 699.45,516.18 702.66,511.84 708.01,509.24 715.50,508.38"/>
    </edge>
    <edge id=":cn_4" function="internal">
        <lane id=":cn_4_0" index="0" disallow="pedestrian" speed="8.74" length="17.14" width="3.25" shape="715.50,511.62 710.85,512.29 707.53,514.28 705.54,517.60 704.88,522.25"/>
    </edge>
    <edge id=":cn_5" function="internal">
        <lane id=":cn_5_0" index="0" disallow="pedestrian" speed="13.89" length="31.00" width="3.25" shape="715.50,511.62 684.50,511.62"/>
    </edge>
    <edge id=":cn_6" function="internal">
        <lane id=":cn_6_0" index="0" disallow="pedestrian" speed="10.48" length="25.05" width="3.25" shape="715.50,511.62 708.01,510.76 702.66,508.16 699.45,503.82 698.38,497.75"/>
    </edge>
    <edge id=":cn_7" function="internal">
        <lane id=":cn_7_0" index="0" disallow="pedestrian" speed="8.74" length="13.09" width="3.25" shape="704.88,497.75 705.54,502.40 707.53,505.72 710.85,507.71 711.50,507.80"/>
    </edge>
    <edge id=":cn_8" function="internal">
        <lane id=":cn_8_0" index="0" disallow="pedestrian" speed="13.89" length="24.50" width="3.25" shape="704.88,497.75 704.88,522.25"/>
        <lane id=":cn_8_1" index="1" disallow="pedestrian" speed="13.89" length="24.50" width="3.25" shape="701.62,497.75 701.62,522.25"/>
    </edge>
    <edge id=":cn_10" function="internal">
        <lane id=":cn_10_0" index="0" disallow="pedestrian" speed="10.48" length="4.25" width="3.25" shape="701.62,497.75 700.89,501.94"/>
    </edge>
    <edge id=":cn_16" function="internal">
        <lane id=":cn_16_0" index="0" disallow="pedestrian" speed="8.74" length="4.04" width="3.25" shape="711.50,507.80 715.50,508.38"/>
    </edge>
    <edge id=":cn_17" function="internal">
        <lane id=":cn_17_0" index="0" disallow="pedestrian" speed="10.48" length="20.80" width="3.25" shape="700.89,501.94 700.55,503.82 697.34,508.16 691.99,510.76 684.50,511.62"/>
    </edge>
    <edge id=":cn_11" function="internal">
        <lane id=":cn_11_0" index="0" disallow="pedestrian" speed="8.74" length="17.14" width="3.25" shape="684.50,508.38 689.15,507.71 692.47,505.72 694.46,502.40 695.12,497.75"/>
    </edge>
    <edge id=":cn_12" function="internal">
        <lane id=":cn_12_0" index="0" disallow="pedestrian" speed="13.89" length="31.00" width="3.25" shape="684.50,508.38 715.50,508.38"/>
    </edge>
    <edge id=":cn_13" function="internal">
        <lane id=":cn_13_0" index="0" disallow="pedestrian" speed="10.48" length="25.05" width="3.25" shape="684.50,508.38 691.99,509.24 697.34,511.84 700.55,516.18 701.62,522.25"/>
    </edge>
    <edge id=":cn_c0" function="crossing" crossingEdges="cn_it it_cn">
        <lane id=":cn_c0_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="706.50,520.25 693.50,520.25" outlineShape="706.50,522.25 693.50,522.25 693.39,520.36 693.06,518.69 692.88,518.25 707.12,518.25 706.94,518.69 706.61,520.36"/>
    </edge>
    <edge id=":cn_c1" function="crossing" crossingEdges="cn_en en_cn">
        <lane id=":cn_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="713.50,506.75 713.50,513.25" outlineShape="715.50,506.75 715.50,513.25 713.61,513.36 711.94,513.69 711.50,513.87 711.50,506.13 711.94,506.31 713.61,506.64"/>
    </edge>
    <edge id=":cn_c2" function="crossing" crossingEdges="cn_cc cc_cn">
        <lane id=":cn_c2_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="693.50,499.75 706.50,499.75" outlineShape="693.50,497.75 706.50,497.75 706.61,499.64 706.94,501.31 707.12,501.75 692.88,501.75 693.06,501.31 693.39,499.64"/>
    </edge>
    <edge id=":cn_c3" function="crossing" crossingEdges="cn_wn wn_cn">
        <lane id=":cn_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="686.50,513.25 686.50,506.75" outlineShape="684.50,513.25 684.50,506.75 686.39,506.64 688.06,506.31 688.50,506.13 688.50,513.87 688.06,513.69 686.39,513.36"/>
    </edge>
    <edge id=":cn_w0" function="walkingarea">
        <lane id=":cn_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="684.50,513.25 684.50,515.25 691.50,522.25 693.50,522.25 693.39,520.36 693.06,518.69 692.50,517.25 691.72,516.03 690.72,515.03 689.50,514.25 688.06,513.69 686.39,513.36"/>
    </edge>
    <edge id=":cn_w1" function="walkingarea">
        <lane id=":cn_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="706.50,522.25 708.50,522.25 715.50,515.25 715.50,513.25 713.61,513.36 711.94,513.69 710.50,514.25 709.28,515.03 708.28,516.03 707.50,517.25 706.94,518.69 706.61,520.36"/>
    </edge>
    <edge id=":cn_w2" function="walkingarea">
        <lane id=":cn_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="715.50,506.75 715.50,504.75 708.50,497.75 706.50,497.75 706.61,499.64 706.94,501.31 707.50,502.75 708.28,503.97 709.28,504.97 710.50,505.75 711.94,506.31 713.61,506.64"/>
    </edge>
    <edge id=":cn_w3" function="walkingarea">
        <lane id=":cn_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="693.50,497.75 691.50,497.75 684.50,504.75 684.50,506.75 686.39,506.64 688.06,506.31 689.50,505.75 690.72,504.97 691.72,503.97 692.50,502.75 693.06,501.31 693.39,499.64"/>
    </edge>
    <edge id=":cs_0" function="internal">
        <lane id=":cs_0_0" index="0" disallow="pedestrian" speed="8.74" length="13.09" width="3.25" shape="695.12,222.25 694.46,217.60 692.47,214.28 689.15,212.29 688.50,212.20"/>
    </edge>
    <edge id=":cs_1" function="internal">
        <lane id=":cs_1_0" index="0" disallow="pedestrian" speed="13.89" length="24.50" width="3.25" shape="695.12,222.25 695.12,197.75"/>
        <lane id=":cs_1_1" index="1" disallow="pedestrian" speed="13.89" length="24.50" width="3.25" shape="698.38,222.25 698.38,197.75"/>
    </edge>
    <edge id=":cs_3" function="internal">
        <lane id=":cs_3_0" index="0" disallow="pedestrian" speed="10.48" length="4.25" width="3.25" shape="698.38,222.25 699.11,218.06"/>
    </edge>
    <edge id=":cs_14" function="internal">
        <lane id=":cs_14_0" index="0" disallow="pedestrian" speed="8.74" length="4.04" width="3.25" shape="688.50,212.20 684.50,211.62"/>
    </edge>
    <edge id=":cs_15" function="internal">
        <lane id=":cs_15_0" index="0" disallow="pedestrian" speed="10.48" length="20.80" width="3.25" shape="699.11,218.06 699.45,216.18 702.66,211.84 708.01,209.24 715.50,208.38"/>
    </edge>
    <edge id=":cs_4" function="internal">
        <lane id=":cs_4_0" index="0" disallow="pedestrian" speed="8.74" length="17.14" width="3.25" shape="715.50,211.62 710.85,212.29 707.53,214.28 705.54,217.60 704.88,222.25"/>
    </edge>
    <edge id=":cs_5" function="internal">
        <lane id=":cs_5_0" index="0" disallow="pedestrian" speed="13.89" length="31.00" width="3.25" shape="715.50,211.62 684.50,211.62"/>
    </edge>
    <edge id=":cs_6" function="internal">
        <lane id=":cs_6_0" index="0" disallow="pedestrian" speed="10.48" length="25.05" width="3.25" shape="715.50,211.62 708.01,210.76 702.66,208.16 699.45,203.82 698.38,197.75"/>
    </edge>
    <edge id=":cs_7" function="internal">
        <lane id=":cs_7_0" index="0" disallow="pedestrian" speed="8.74" length="13.09" width="3.25" shape="704.88,197.75 705.54,202.40 707.53,205.72 710.85,207.71 711.50,207.80"/>
    </edge>
    <edge id=":cs_8" function="internal">
        <lane id=":cs_8_0" index="0" disallow="pedestrian" speed="13.89" length="24.50" width="3.25" shape="704.88,197.75 704.88,222.25"/>
        <lane id=":cs_8_1" index="1" disallow="pedestrian" speed="13.89" length="24.50" width="3.25" shape="701.62,197.75 701.62,222.25"/>
    </edge>
    <edge id=":cs_10" function="internal">
        <lane id=":cs_10_0" index="0" disallow="pedestrian" speed="10.48" length="4.25" width="3.25" shape="701.62,197.75 700.89,201.94"/>
    </edge>
    <edge id=":cs_16" function="internal">
        <lane id=":cs_16_0" index="0" disallow="pedestrian" speed="8.74" length="4.04" width="3.25" shape="711.50,207.80 715.50,208.38"/>
    </edge>
    <edge id=":cs_17" function="internal">
        <lane id=":cs_17_0" index="0" disallow="pedestrian" speed="10.48" length="20.80" width="3.25" shape="700.89,201.94 700.55,203.82 697.34,208.16 691.99,210.76 684.50,211.62"/>
    </edge>
    <edge id=":cs_11" function="internal">
        <lane id=":cs_11_0" index="0" disallow="pedestrian" speed="8.74" length="17.14" width="3.25" shape="684.50,208.38 689.15,207.71 692.47,205.72 694.46,202.40 695.12,197.75"/>
    </edge>
    <edge id=":cs_12" function="internal">
        <lane id=":cs_12_0" index="0" disallow="pedestrian" speed="13.89" length="31.00" width="3.25" shape="684.50,208.38 715.50,208.38"/>
    </edge>
    <edge id=":cs_13" function="internal">
        <lane id=":cs_13_0" index="0" disallow="pedestrian" speed="10.48" length="25.05" width="3.25" shape="684.50,208.38 691.99,209.24 697.34,211.84 700.55,216.18 701.62,222.25"/>
    </edge>
    <edge id=":cs_c0" function="crossing" crossingEdges="cs_cc cc_cs">
        <lane id=":cs_c0_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="706.50,220.25 693.50,220.25" outlineShape="706.50,222.25 693.50,222.25 693.39,220.36 693.06,218.69 692.88,218.25 707.12,218.25 706.94,218.69 706.61,220.36"/>
    </edge>
    <edge id=":cs_c1" function="crossing" crossingEdges="cs_es es_cs">
        <lane id=":cs_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="713.50,206.75 713.50,213.25" outlineShape="715.50,206.65 715.50,213.35 713.61,213.36 711.94,213.69 711.50,213.87 711.50,206.13 711.94,206.31 713.61,206.64"/>
    </edge>
    <edge id=":cs_c2" function="crossing" crossingEdges="cs_ib ib_cs">
        <lane id=":cs_c2_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="693.50,199.75 706.50,199.75" outlineShape="693.50,197.75 706.50,197.75 706.61,199.64 706.94,201.31 707.12,201.75 692.88,201.75 693.06,201.31 693.39,199.64"/>
    </edge>
    <edge id=":cs_c3" function="crossing" crossingEdges="cs_ws ws_cs">
        <lane id=":cs_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="686.50,213.25 686.50,206.75" outlineShape="684.50,213.35 684.50,206.65 686.39,206.64 688.06,206.31 688.50,206.13 688.50,213.87 688.06,213.69 686.39,213.36"/>
    </edge>
    <edge id=":cs_w0" function="walkingarea">
        <lane id=":cs_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="684.50,213.25 684.50,215.25 691.50,222.25 693.50,222.25 693.39,220.36 693.06,218.69 692.50,217.25 691.72,216.03 690.72,215.03 689.50,214.25 688.06,213.69 686.39,213.36"/>
    </edge>
    <edge id=":cs_w1" function="walkingarea">
        <lane id=":cs_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="706.50,222.25 708.50,222.25 715.50,215.25 715.50,213.25 713.61,213.36 711.94,213.69 710.50,214.25 709.28,215.03 708.28,216.03 707.50,217.25 706.94,218.69 706.61,220.36"/>
    </edge>
    <edge id=":cs_w2" function="walkingarea">
        <lane id=":cs_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="715.50,206.75 715.50,204.75 708.50,197.75 706.50,197.75 706.61,199.64 706.94,201.31 707.50,202.75 708.28,203.97 709.28,204.97 710.50,205.75 711.94,206.31 713.61,206.64"/>
    </edge>
    <edge id=":cs_w3" function="walkingarea">
        <lane id=":cs_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="693.50,197.75 691.50,197.75 684.50,204.75 684.50,206.75 686.39,206.64 688.06,206.31 689.50,205.75 690.72,204.97 691.72,203.97 692.50,202.75 693.06,201.31 693.39,199.64"/>
    </edge>
    <edge id=":ec_0" function="internal">
        <lane id=":ec_0_0" index="0" disallow="pedestrian" speed="8.74" length="13.09" width="3.25" shape="948.38,372.25 947.71,367.60 945.72,364.28 942.40,362.29 941.75,362.20"/>
    </edge>
    <edge id=":ec_1" function="internal">
        <lane id=":ec_1_0" index="0" disallow="pedestrian" speed="13.89" length="24.50" width="3.25" shape="948.38,372.25 948.38,347.75"/>
    </edge>
    <edge id=":ec_6" function="internal">
        <lane id=":ec_6_0" index="0" disallow="pedestrian" speed="8.74" length="4.04" width="3.25" shape="941.75,362.20 937.75,361.62"/>
    </edge>
    <edge id=":ec_2" function="internal">
        <lane id=":ec_2_0" index="0" disallow="pedestrian" speed="13.89" length="24.50" width="3.25" shape="951.62,347.75 951.62,372.25"/>
    </edge>
    <edge id=":ec_3" function="internal">
        <lane id=":ec_3_0" index="0" disallow="pedestrian" speed="9.92" length="5.19" width="3.25" shape="951.62,347.75 950.89,352.89"/>
    </edge>
    <edge id=":ec_7" function="internal">
        <lane id=":ec_7_0" index="0" disallow="pedestrian" speed="9.92" length="17.19" width="3.25" shape="950.89,352.89 950.76,353.82 948.16,358.16 943.82,360.76 937.75,361.62"/>
    </edge>
    <edge id=":ec_4" function="internal">
        <lane id=":ec_4_0" index="0" disallow="pedestrian" speed="8.74" length="17.14" width="3.25" shape="937.75,358.38 942.40,357.71 945.72,355.72 947.71,352.40 948.38,347.75"/>
    </edge>
    <edge id=":ec_5" function="internal">
        <lane id=":ec_5_0" index="0" disallow="pedestrian" speed="9.92" length="22.38" width="3.25" shape="937.75,358.38 943.82,359.24 948.16,361.84 950.76,366.18 951.62,372.25"/>
    </edge>
    <edge id=":ec_c0" function="crossing" crossingEdges="ec_en en_ec">
        <lane id=":ec_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="953.25,370.25 946.75,370.25" outlineShape="953.25,372.25 946.75,372.25 946.64,370.36 946.31,368.69 946.13,368.25 953.25,368.25"/>
    </edge>
    <edge id=":ec_c1" function="crossing" crossingEdges="ec_es es_ec">
        <lane id=":ec_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="946.75,349.75 953.25,349.75" outlineShape="946.75,347.75 953.25,347.75 953.25,351.75 946.13,351.75 946.31,351.31 946.64,349.64"/>
    </edge>
    <edge id=":ec_c2" function="crossing" crossingEdges="ec_cc cc_ec">
        <lane id=":ec_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="939.75,363.25 939.75,356.75" outlineShape="937.75,363.25 937.75,356.75 939.64,356.64 941.31,356.31 941.75,356.13 941.75,363.87 941.31,363.69 939.64,363.36"/>
    </edge>
    <edge id=":ec_w0" function="walkingarea">
        <lane id=":ec_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="937.75,363.25 937.75,365.25 944.75,372.25 946.75,372.25 946.64,370.36 946.31,368.69 945.75,367.25 944.97,366.03 943.97,365.03 942.75,364.25 941.31,363.69 939.64,363.36"/>
    </edge>
    <edge id=":ec_w1" function="walkingarea">
        <lane id=":ec_w1_0" index="0" allow="pedestrian" speed="2.78" length="15.75" width="4.00" shape="953.25,368.25 953.25,372.25 955.25,372.25 955.25,347.75 953.25,347.75 953.25,351.75"/>
    </edge>
    <edge id=":ec_w2" function="walkingarea">
        <lane id=":ec_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="946.75,347.75 944.75,347.75 937.75,354.75 937.75,356.75 939.64,356.64 941.31,356.31 942.75,355.75 943.97,354.97 944.97,353.97 945.75,352.75 946.31,351.31 946.64,349.64"/>
    </edge>
    <edge id=":en_0" function="internal">
        <lane id=":en_0_0" index="0" disallow="pedestrian" speed="7.15" length="11.09" width="3.25" shape="951.62,504.75 951.20,507.76 949.91,509.91 947.76,511.20 944.75,511.62"/>
    </edge>
    <edge id=":en_1" function="internal">
        <lane id=":en_1_0" index="0" disallow="pedestrian" speed="5.39" length="5.85" width="3.25" shape="944.75,508.38 946.34,508.15 947.47,507.47 948.15,506.34 948.38,504.75"/>
    </edge>
    <edge id=":en_c0" function="crossing" crossingEdges="en_ec ec_en">
        <lane id=":en_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="946.75,506.75 953.25,506.75" outlineShape="946.75,504.75 953.25,504.75 954.76,508.75 955.12,506.95 955.25,504.75 953.25,504.75 953.25,508.75 946.75,508.75 944.75,506.75 945.17,506.73 945.54,506.65 945.86,506.53 946.13,506.35 946.35,506.13 946.53,505.86 946.65,505.54 946.73,505.17"/>
    </edge>
    <edge id=":en_w0" function="walkingarea">
        <lane id=":en_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.00" width="4.00" shape="944.75,513.25 944.75,515.25 946.95,515.12 948.90,514.73 950.58,514.08 952.01,513.18 953.18,512.01 954.08,510.58 954.73,508.90 955.12,506.95 955.25,504.75 953.25,504.75 953.15,506.53 952.83,508.11 952.31,509.47 951.57,510.63 950.63,511.57 949.47,512.31 948.11,512.83 946.53,513.15"/>
    </edge>
    <edge id=":en_w1" function="walkingarea">
        <lane id=":en_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="946.75,504.75 944.75,504.75 944.75,506.75 945.17,506.73 945.54,506.65 945.86,506.53 946.13,506.35 946.35,506.13 946.53,505.86 946.65,505.54 946.73,505.17"/>
    </edge>
    <edge id=":es_0" function="internal">
        <lane id=":es_0_0" index="0" disallow="pedestrian" speed="5.39" length="5.85" width="3.25" shape="948.38,215.25 948.15,213.66 947.47,212.53 946.34,211.85 944.75,211.62"/>
    </edge>
    <edge id=":es_1" function="internal">
        <lane id=":es_1_0" index="0" disallow="pedestrian" speed="7.15" length="11.09" width="3.25" shape="944.75,208.38 947.76,208.80 949.91,210.09 951.20,212.24 951.62,215.25"/>
    </edge>
    <edge id=":es_c0" function="crossing" crossingEdges="es_ec ec_es">
        <lane id=":es_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="953.25,213.25 946.75,213.25" outlineShape="953.25,215.25 946.75,215.25 944.75,213.25 944.75,215.25 946.70,215.25 946.75,211.25 953.25,211.25 954.76,211.25 954.73,211.10 954.08,209.42 953.18,207.99 952.01,206.82 950.58,205.92 948.90,205.27 946.95,204.88 944.75,204.75 944.75,206.75 946.53,206.85 948.11,207.17 949.47,207.69 950.63,208.43 951.57,209.37 952.31,210.53 952.83,211.89 953.15,213.47"/>
    </edge>
    <edge id=":es_w0" function="walkingarea">
        <lane id=":es_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="944.75,213.25 944.75,215.25 946.75,215.25 946.73,214.83 946.65,214.46 946.53,214.14 946.35,213.87 946.13,213.65 945.86,213.47 945.54,213.35 945.17,213.27"/>
    </edge>
    <edge id=":es_w1" function="walkingarea">
        <lane id=":es_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.00" width="4.00" shape="953.25,215.25 955.25,215.25 955.12,213.05 954.73,211.10 954.08,209.42 953.18,207.99 952.01,206.82 950.58,205.92 948.90,205.27 946.95,204.88 944.75,204.75 944.75,206.75 946.53,206.85 948.11,207.17 949.47,207.69 950.63,208.43 951.57,209.37 952.31,210.53 952.83,211.89 953.15,213.47"/>
    </edge>
    <edge id=":ib_0" function="internal">
        <lane id=":ib_0_0" index="0" disallow="pedestrian moped bicycle" speed="8.38" length="11.62" width="3.50" shape="695.12,130.50 694.46,126.67 692.47,123.94 689.15,122.30 688.50,122.22"/>
    </edge>
    <edge id=":ib_1" function="internal">
        <lane id=":ib_1_0" index="0" disallow="pedestrian" speed="13.89" length="17.50" width="3.25" shape="695.12,130.50 695.12,113.00"/>
        <lane id=":ib_1_1" index="1" disallow="pedestrian" speed="13.89" length="17.50" width="3.25" shape="698.38,130.50 698.38,113.00"/>
    </edge>
    <edge id=":ib_9" function="internal">
        <lane id=":ib_9_0" index="0" disallow="pedestrian moped bicycle" speed="8.38" length="4.03" width="3.50" shape="688.50,122.22 684.50,121.75"/>
    </edge>
    <edge id=":ib_3" function="internal">
        <lane id=":ib_3_0" index="0" disallow="pedestrian moped bicycle" speed="8.40" length="11.55" width="3.25" shape="715.50,121.75 710.85,122.30 707.53,123.94 705.66,126.50"/>
    </edge>
    <edge id=":ib_4" function="internal">
        <lane id=":ib_4_0" index="0" disallow="pedestrian moped bicycle" speed="16.67" length="31.00" width="3.50" shape="715.50,121.75 684.50,121.75"/>
    </edge>
    <edge id=":ib_5" function="internal">
        <lane id=":ib_5_0" index="0" disallow="pedestrian moped bicycle" speed="9.71" length="17.06" width="3.25" shape="715.50,121.75 708.01,121.20 702.66,119.56 699.65,117.00"/>
    </edge>
    <edge id=":ib_10" function="internal">
        <lane id=":ib_10_0" index="0" disallow="pedestrian moped bicycle" speed="8.40" length="4.10" width="3.25" shape="705.66,126.50 705.54,126.67 704.88,130.50"/>
    </edge>
    <edge id=":ib_11" function="internal">
        <lane id=":ib_11_0" index="0" disallow="pedestrian moped bicycle" speed="9.71" length="4.24" width="3.25" shape="699.65,117.00 699.45,116.83 698.38,113.00"/>
    </edge>
    <edge id=":ib_6" function="internal">
        <lane id=":ib_6_0" index="0" disallow="pedestrian" speed="13.89" length="17.50" width="3.25" shape="704.88,113.00 704.88,130.50"/>
        <lane id=":ib_6_1" index="1" disallow="pedestrian" speed="13.89" length="17.50" width="3.25" shape="701.62,113.00 701.62,130.50"/>
    </edge>
    <edge id=":ib_8" function="internal">
        <lane id=":ib_8_0" index="0" disallow="pedestrian moped bicycle" speed="9.69" length="2.82" width="3.50" shape="701.62,113.00 700.87,115.71"/>
    </edge>
    <edge id=":ib_12" function="internal">
        <lane id=":ib_12_0" index="0" disallow="pedestrian moped bicycle" speed="9.69" length="18.49" width="3.50" shape="700.87,115.71 700.55,116.83 697.34,119.56 691.99,121.20 684.50,121.75"/>
    </edge>
    <edge id=":ib_c0" function="crossing" crossingEdges="ib_cs cs_ib">
        <lane id=":ib_c0_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="706.50,128.50 693.50,128.50" outlineShape="706.50,130.50 693.50,130.50 693.39,129.03 693.06,127.73 692.50,126.61 692.41,126.50 707.59,126.50 707.50,126.61 706.94,127.73 706.61,129.03"/>
    </edge>
    <edge id=":ib_c1" function="crossing" crossingEdges="ibx_ib">
        <lane id=":ib_c1_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="713.50,120.00 713.50,123.50" outlineShape="715.50,119.90 715.50,123.60 713.61,123.59 711.94,123.85 711.50,123.98 711.50,119.52 711.94,119.65 713.61,119.91"/>
    </edge>
    <edge id=":ib_c2" function="crossing" crossingEdges="ib_ob ob_ib">
        <lane id=":ib_c2_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="693.50,115.00 706.50,115.00" outlineShape="693.50,113.00 706.50,113.00 706.61,114.47 706.94,115.77 707.50,116.89 707.59,117.00 692.41,117.00 692.50,116.89 693.06,115.77 693.39,114.47"/>
    </edge>
    <edge id=":ib_c3" function="crossing" crossingEdges="ib_ibm">
        <lane id=":ib_c3_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="686.50,123.50 686.50,120.00" outlineShape="684.50,123.50 684.50,120.00 686.39,119.91 688.06,119.65 688.50,119.52 688.50,123.98 688.06,123.85 686.39,123.59"/>
    </edge>
    <edge id=":ib_w0" function="walkingarea">
        <lane id=":ib_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.69" width="4.00" shape="684.50,123.50 691.50,130.50 693.50,130.50 693.39,129.03 693.06,127.73 692.50,126.61 691.72,125.66 690.72,124.88 689.50,124.28 688.06,123.85 686.39,123.59"/>
    </edge>
    <edge id=":ib_w1" function="walkingarea">
        <lane id=":ib_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.69" width="4.00" shape="706.50,130.50 708.50,130.50 715.50,123.50 713.61,123.59 711.94,123.85 710.50,124.28 709.28,124.88 708.28,125.66 707.50,126.61 706.94,127.73 706.61,129.03"/>
    </edge>
    <edge id=":ib_w2" function="walkingarea">
        <lane id=":ib_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.69" width="4.00" shape="715.50,120.00 708.50,113.00 706.50,113.00 706.61,114.47 706.94,115.77 707.50,116.89 708.28,117.84 709.28,118.62 710.50,119.22 711.94,119.65 713.61,119.91"/>
    </edge>
    <edge id=":ib_w3" function="walkingarea">
        <lane id=":ib_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.69" width="4.00" shape="693.50,113.00 691.50,113.00 684.50,120.00 686.39,119.91 688.06,119.65 689.50,119.22 690.72,118.62 691.72,117.84 692.50,116.89 693.06,115.77 693.39,114.47"/>
    </edge>
    <edge id=":iba_0" function="internal">
        <lane id=":iba_0_0" index="0" disallow="pedestrian moped bicycle" speed="29.17" length="18.00" width="3.50" shape="309.02,68.75 291.06,68.90"/>
        <lane id=":iba_0_1" index="1" disallow="pedestrian moped bicycle" speed="29.17" length="18.00" width="3.50" shape="309.02,65.25 291.02,65.40"/>
        <lane id=":iba_0_2" index="2" disallow="pedestrian moped bicycle" speed="29.17" length="18.00" width="3.50" shape="309.02,61.75 290.99,61.90"/>
    </edge>
    <edge id=":ibd_0" function="internal">
        <lane id=":ibd_0_0" index="0" disallow="pedestrian moped bicycle" speed="29.17" length="18.11" width="3.50" shape="1039.00,68.75 1033.61,69.30 1030.00,70.50 1026.39,71.70 1021.00,72.25"/>
        <lane id=":ibd_0_1" index="1" disallow="pedestrian moped bicycle" speed="29.17" length="18.11" width="3.50" shape="1039.00,68.75 1021.00,68.75"/>
        <lane id=":ibd_0_2" index="2" disallow="pedestrian moped bicycle" speed="29.17" length="18.11" width="3.50" shape="1039.00,65.25 1021.00,65.25"/>
        <lane id=":ibd_0_3" index="3" disallow="pedestrian moped bicycle" speed="29.17" length="18.11" width="3.50" shape="1039.00,61.75 1021.00,61.75"/>
    </edge>
    <edge id=":ibm_0" function="internal">
        <lane id=":ibm_0_0" index="0" disallow="pedestrian moped bicycle" speed="30.56" length="3.00" width="3.50" shape="501.50,68.75 498.50,68.75"/>
        <lane id=":ibm_0_1" index="1" disallow="pedestrian moped bicycle" speed="30.56" length="3.00" width="3.50" shape="501.50,65.25 498.50,65.25"/>
        <lane id=":ibm_0_2" index="2" disallow="pedestrian moped bicycle" speed="30.56" length="3.00" width="3.50" shape="501.50,61.75 498.50,61.75"/>
    </edge>
    <edge id=":ibm_3" function="internal">
        <lane id=":ibm_3_0" index="0" disallow="pedestrian moped bicycle" speed="23.62" length="3.00" width="3.50" shape="501.50,72.25 498.50,72.25"/>
    </edge>
    <edge id=":ibx_0" function="internal">
        <lane id=":ibx_0_0" index="0" disallow="pedestrian moped bicycle" speed="23.62" length="3.00" width="3.50" shape="951.50,72.25 948.50,72.25"/>
    </edge>
    <edge id=":ibx_1" function="internal">
        <lane id=":ibx_1_0" index="0" disallow="pedestrian moped bicycle" speed="30.56" length="3.00" width="3.50" shape="951.50,68.75 948.50,68.75"/>
        <lane id=":ibx_1_1" index="1" disallow="pedestrian moped bicycle" speed="30.56" length="3.00" width="3.50" shape="951.50,65.25 948.50,65.25"/>
        <lane id=":ibx_1_2" index="2" disallow="pedestrian moped bicycle" speed="30.56" length="3.00" width="3.50" shape="951.50,61.75 948.50,61.75"/>
    </edge>
    <edge id=":it_0" function="internal">
        <lane id=":it_0_0" index="0" disallow="pedestrian" speed="13.89" length="17.50" width="3.25" shape="695.12,607.00 695.12,589.50"/>
        <lane id=":it_0_1" index="1" disallow="pedestrian" speed="13.89" length="17.50" width="3.25" shape="698.38,607.00 698.38,589.50"/>
    </edge>
    <edge id=":it_2" function="internal">
        <lane id=":it_2_0" index="0" disallow="pedestrian moped bicycle" speed="9.69" length="2.82" width="3.50" shape="698.38,607.00 699.13,604.29"/>
    </edge>
    <edge id=":it_9" function="internal">
        <lane id=":it_9_0" index="0" disallow="pedestrian moped bicycle" speed="9.69" length="18.49" width="3.50" shape="699.13,604.29 699.45,603.17 702.66,600.44 708.01,598.80 715.50,598.25"/>
    </edge>
    <edge id=":it_3" function="internal">
        <lane id=":it_3_0" index="0" disallow="pedestrian moped bicycle" speed="8.38" length="11.62" width="3.50" shape="704.88,589.50 705.54,593.33 707.53,596.06 710.85,597.70 711.50,597.78"/>
    </edge>
    <edge id=":it_4" function="internal">
        <lane id=":it_4_0" index="0" disallow="pedestrian" speed="13.89" length="17.50" width="3.25" shape="704.88,589.50 704.88,607.00"/>
        <lane id=":it_4_1" index="1" disallow="pedestrian" speed="13.89" length="17.50" width="3.25" shape="701.62,589.50 701.62,607.00"/>
    </edge>
    <edge id=":it_10" function="internal">
        <lane id=":it_10_0" index="0" disallow="pedestrian moped bicycle" speed="8.38" length="4.03" width="3.50" shape="711.50,597.78 715.50,598.25"/>
    </edge>
    <edge id=":it_6" function="internal">
        <lane id=":it_6_0" index="0" disallow="pedestrian moped bicycle" speed="8.40" length="11.55" width="3.25" shape="684.50,598.25 689.15,597.70 692.47,596.06 694.34,593.50"/>
    </edge>
    <edge id=":it_7" function="internal">
        <lane id=":it_7_0" index="0" disallow="pedestrian moped bicycle" speed="16.67" length="31.00" width="3.50" shape="684.50,598.25 715.50,598.25"/>
    </edge>
    <edge id=":it_8" function="internal">
        <lane id=":it_8_0" index="0" disallow="pedestrian moped bicycle" speed="9.71" length="17.06" width="3.25" shape="684.50,598.25 691.99,598.80 697.34,600.44 700.35,603.00"/>
    </edge>
    <edge id=":it_11" function="internal">
        <lane id=":it_11_0" index="0" disallow="pedestrian moped bicycle" speed="8.40" length="4.10" width="3.25" shape="694.34,593.50 694.46,593.33 695.12,589.50"/>
    </edge>
    <edge id=":it_12" function="internal">
        <lane id=":it_12_0" index="0" disallow="pedestrian moped bicycle" speed="9.71" length="4.24" width="3.25" shape="700.35,603.00 700.55,603.17 701.62,607.00"/>
    </edge>
    <edge id=":it_c0" function="crossing" crossingEdges="it_ot ot_it">
        <lane id=":it_c0_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="706.50,605.00 693.50,605.00" outlineShape="706.50,607.00 693.50,607.00 693.39,605.53 693.06,604.23 692.50,603.11 692.41,603.00 707.59,603.00 707.50,603.11 706.94,604.23 706.61,605.53"/>
    </edge>
    <edge id=":it_c1" function="crossing" crossingEdges="it_itm">
        <lane id=":it_c1_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="713.50,596.50 713.50,600.00" outlineShape="715.50,596.50 715.50,600.00 713.61,600.09 711.94,600.35 711.50,600.48 711.50,596.02 711.94,596.15 713.61,596.41"/>
    </edge>
    <edge id=":it_c2" function="crossing" crossingEdges="it_cn cn_it">
        <lane id=":it_c2_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="693.50,591.50 706.50,591.50" outlineShape="693.50,589.50 706.50,589.50 706.61,590.97 706.94,592.27 707.50,593.39 707.59,593.50 692.41,593.50 692.50,593.39 693.06,592.27 693.39,590.97"/>
    </edge>
    <edge id=":it_c3" function="crossing" crossingEdges="itx_it">
        <lane id=":it_c3_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="686.50,600.00 686.50,596.50" outlineShape="684.50,600.00 684.50,596.50 686.39,596.41 688.06,596.15 688.50,596.02 688.50,600.48 688.06,600.35 686.39,600.09"/>
    </edge>
    <edge id=":it_w0" function="walkingarea">
        <lane id=":it_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.69" width="4.00" shape="684.50,600.00 691.50,607.00 693.50,607.00 693.39,605.53 693.06,604.23 692.50,603.11 691.72,602.16 690.72,601.38 689.50,600.78 688.06,600.35 686.39,600.09"/>
    </edge>
    <edge id=":it_w1" function="walkingarea">
        <lane id=":it_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.69" width="4.00" shape="706.50,607.00 708.50,607.00 715.50,600.00 713.61,600.09 711.94,600.35 710.50,600.78 709.28,601.38 708.28,602.16 707.50,603.11 706.94,604.23 706.61,605.53"/>
    </edge>
    <edge id=":it_w2" function="walkingarea">
        <lane id=":it_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.69" width="4.00" shape="715.50,596.50 708.50,589.50 706.50,589.50 706.61,590.97 706.94,592.27 707.50,593.39 708.28,594.34 709.28,595.12 710.50,595.72 711.94,596.15 713.61,596.41"/>
    </edge>
    <edge id=":it_w3" function="walkingarea">
        <lane id=":it_w3_0" index="0" allow="pedestrian" speed="2.78" length="6.69" width="4.00" shape="693.50,589.50 691.50,589.50 684.50,596.50 686.39,596.41 688.06,596.15 689.50,595.72 690.72,595.12 691.72,594.34 692.50,593.39 693.06,592.27 693.39,590.97"/>
    </edge>
    <edge id=":ita_0" function="internal">
        <lane id=":ita_0_0" index="0" disallow="pedestrian moped bicycle" speed="29.17" length="18.00" width="3.50" shape="1090.98,651.25 1108.94,651.10"/>
        <lane id=":ita_0_1" index="1" disallow="pedestrian moped bicycle" speed="29.17" length="18.00" width="3.50" shape="1090.98,654.75 1108.98,654.60"/>
        <lane id=":ita_0_2" index="2" disallow="pedestrian moped bicycle" speed="29.17" length="18.00" width="3.50" shape="1090.98,658.25 1109.01,658.10"/>
    </edge>
    <edge id=":itd_0" function="internal">
        <lane id=":itd_0_0" index="0" disallow="pedestrian moped bicycle" speed="29.17" length="18.11" width="3.50" shape="361.00,651.25 366.39,650.70 370.00,649.50 373.61,648.30 379.00,647.75"/>
        <lane id=":itd_0_1" index="1" disallow="pedestrian moped bicycle" speed="29.17" length="18.11" width="3.50" shape="361.00,651.25 379.00,651.25"/>
        <lane id=":itd_0_2" index="2" disallow="pedestrian moped bicycle" speed="29.17" length="18.11" width="3.50" shape="361.00,654.75 379.00,654.75"/>
        <lane id=":itd_0_3" index="3" disallow="pedestrian moped bicycle" speed="29.17" length="18.11" width="3.50" shape="361.00,658.25 379.00,658.25"/>
    </edge>
    <edge id=":itm_0" function="internal">
        <lane id=":itm_0_0" index="0" disallow="pedestrian moped bicycle" speed="30.56" length="3.00" width="3.50" shape="898.50,651.25 901.50,651.25"/>
        <lane id=":itm_0_1" index="1" disallow="pedestrian moped bicycle" speed="30.56" length="3.00" width="3.50" shape="898.50,654.75 901.50,654.75"/>
        <lane id=":itm_0_2" index="2" disallow="pedestrian moped bicycle" speed="30.56" length="3.00" width="3.50" shape="898.50,658.25 901.50,658.25"/>
    </edge>
    <edge id=":itm_3" function="internal">
        <lane id=":itm_3_0" index="0" disallow="pedestrian moped bicycle" speed="23.62" length="3.00" width="3.50" shape="898.50,647.75 901.50,647.75"/>
    </edge>
    <edge id=":itx_0" function="internal">
        <lane id=":itx_0_0" index="0" disallow="pedestrian moped bicycle" speed="23.62" length="3.00" width="3.50" shape="448.50,647.75 451.50,647.75"/>
    </edge>
    <edge id=":itx_1" function="internal">
        <lane id=":itx_1_0" index="0" disallow="pedestrian moped bicycle" speed="30.56" length="3.00" width="3.50" shape="448.50,651.25 451.50,651.25"/>
        <lane id=":itx_1_1" index="1" disallow="pedestrian moped bicycle" speed="30.56" length="3.00" width="3.50" shape="448.50,654.75 451.50,654.75"/>
        <lane id=":itx_1_2" index="2" disallow="pedestrian moped bicycle" speed="30.56" length="3.00" width="3.50" shape="448.50,658.25 451.50,658.25"/>
    </edge>
    <edge id=":ob_0" function="internal">
        <lane id=":ob_0_0" index="0" disallow="pedestrian moped bicycle" speed="8.43" length="15.87" width="3.50" shape="695.12,1.50 696.05,0.08 698.84,-0.94 703.49,-1.55 710.00,-1.75"/>
    </edge>
    <edge id=":ob_1" function="internal">
        <lane id=":ob_1_0" index="0" disallow="pedestrian moped bicycle" speed="16.67" length="20.00" width="3.50" shape="690.00,-1.75 710.00,-1.75"/>
    </edge>
    <edge id=":ob_2" function="internal">
        <lane id=":ob_2_0" index="0" disallow="pedestrian moped bicycle" speed="8.45" length="15.87" width="3.25" shape="690.00,-1.75 696.51,-1.55 701.16,-0.94 703.95,0.08 704.88,1.50"/>
        <lane id=":ob_2_1" index="1" disallow="pedestrian moped bicycle" speed="7.65" length="12.78" width="3.25" shape="690.00,-1.75 695.09,-1.55 698.72,-0.94 700.90,0.08 701.62,1.50"/>
    </edge>
    <edge id=":ob_c0" function="crossing" crossingEdges="ob_ib ib_ob">
        <lane id=":ob_c0_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="706.50,-0.50 693.50,-0.50" outlineShape="706.50,1.50 693.50,1.50 693.46,1.19 693.33,0.91 693.11,0.67 692.81,0.46 692.42,0.30 691.94,0.17 691.38,0.07 691.28,0.07 693.50,-2.50 706.50,-2.50 708.72,0.07 708.62,0.07 708.06,0.17 707.58,0.30 707.19,0.46 706.89,0.67 706.67,0.91 706.54,1.19"/>
    </edge>
    <edge id=":ob_w0" function="walkingarea">
        <lane id=":ob_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="691.50,1.50 693.50,1.50 693.46,1.19 693.33,0.91 693.11,0.67 692.81,0.46 692.42,0.30 691.94,0.17 691.38,0.07 690.73,0.02"/>
    </edge>
    <edge id=":ob_w1" function="walkingarea">
        <lane id=":ob_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="706.50,1.50 708.50,1.50 709.27,0.02 708.62,0.07 708.06,0.17 707.58,0.30 707.19,0.46 706.89,0.67 706.67,0.91 706.54,1.19"/>
    </edge>
    <edge id=":oba_0" function="internal">
        <lane id=":oba_0_0" index="0" disallow="pedestrian moped bicycle" speed="29.17" length="17.99" width="3.50" shape="1091.03,51.25 1109.05,51.40"/>
        <lane id=":oba_0_1" index="1" disallow="pedestrian moped bicycle" speed="29.17" length="17.99" width="3.50" shape="1091.03,54.75 1109.01,54.90"/>
        <lane id=":oba_0_2" index="2" disallow="pedestrian moped bicycle" speed="29.17" length="17.99" width="3.50" shape="1091.03,58.25 1108.98,58.40"/>
    </edge>
    <edge id=":obd_0" function="internal">
        <lane id=":obd_0_0" index="0" disallow="pedestrian moped bicycle" speed="29.17" length="18.11" width="3.50" shape="361.00,51.25 366.39,50.70 370.00,49.50 373.61,48.30 379.00,47.75"/>
        <lane id=":obd_0_1" index="1" disallow="pedestrian moped bicycle" speed="29.17" length="18.11" width="3.50" shape="361.00,51.25 379.00,51.25"/>
        <lane id=":obd_0_2" index="2" disallow="pedestrian moped bicycle" speed="29.17" length="18.11" width="3.50" shape="361.00,54.75 379.00,54.75"/>
        <lane id=":obd_0_3" index="3" disallow="pedestrian moped bicycle" speed="29.17" length="18.11" width="3.50" shape="361.00,58.25 379.00,58.25"/>
    </edge>
    <edge id=":obm_0" function="internal">
        <lane id=":obm_0_0" index="0" disallow="pedestrian moped bicycle" speed="30.56" length="3.00" width="3.50" shape="898.50,51.25 901.50,51.25"/>
        <lane id=":obm_0_1" index="1" disallow="pedestrian moped bicycle" speed="30.56" length="3.00" width="3.50" shape="898.50,54.75 901.50,54.75"/>
        <lane id=":obm_0_2" index="2" disallow="pedestrian moped bicycle" speed="30.56" length="3.00" width="3.50" shape="898.50,58.25 901.50,58.25"/>
    </edge>
    <edge id=":obm_3" function="internal">
        <lane id=":obm_3_0" index="0" disallow="pedestrian moped bicycle" speed="23.62" length="3.00" width="3.50" shape="898.50,47.75 901.50,47.75"/>
    </edge>
    <edge id=":obx_0" function="internal">
        <lane id=":obx_0_0" index="0" disallow="pedestrian moped bicycle" speed="23.62" length="3.00" width="3.50" shape="448.50,47.75 451.50,47.75"/>
    </edge>
    <edge id=":obx_1" function="internal">
        <lane id=":obx_1_0" index="0" disallow="pedestrian moped bicycle" speed="30.56" length="3.00" width="3.50" shape="448.50,51.25 451.50,51.25"/>
        <lane id=":obx_1_1" index="1" disallow="pedestrian moped bicycle" speed="30.56" length="3.00" width="3.50" shape="448.50,54.75 451.50,54.75"/>
        <lane id=":obx_1_2" index="2" disallow="pedestrian moped bicycle" speed="30.56" length="3.00" width="3.50" shape="448.50,58.25 451.50,58.25"/>
    </edge>
    <edge id=":ot_0" function="internal">
        <lane id=":ot_0_0" index="0" disallow="pedestrian moped bicycle" speed="16.67" length="20.00" width="3.50" shape="710.00,721.75 690.00,721.75"/>
    </edge>
    <edge id=":ot_1" function="internal">
        <lane id=":ot_1_0" index="0" disallow="pedestrian moped bicycle" speed="8.45" length="15.87" width="3.25" shape="710.00,721.75 703.49,721.55 698.84,720.94 696.05,719.92 695.12,718.50"/>
        <lane id=":ot_1_1" index="1" disallow="pedestrian moped bicycle" speed="7.65" length="12.78" width="3.25" shape="710.00,721.75 704.91,721.55 701.28,720.94 699.10,719.92 698.38,718.50"/>
    </edge>
    <edge id=":ot_3" function="internal">
        <lane id=":ot_3_0" index="0" disallow="pedestrian moped bicycle" speed="8.43" length="15.87" width="3.50" shape="704.88,718.50 703.95,719.92 701.16,720.94 696.51,721.55 690.00,721.75"/>
    </edge>
    <edge id=":ot_c0" function="crossing" crossingEdges="ot_it it_ot">
        <lane id=":ot_c0_0" index="0" allow="pedestrian" speed="2.78" length="13.00" width="4.00" shape="693.50,720.50 706.50,720.50" outlineShape="693.50,718.50 706.50,718.50 706.54,718.81 706.67,719.09 706.89,719.33 707.19,719.54 707.58,719.70 708.06,719.83 708.62,719.93 708.72,719.93 706.50,722.50 693.50,722.50 691.28,719.93 691.38,719.93 691.94,719.83 692.42,719.70 692.81,719.54 693.11,719.33 693.33,719.09 693.46,718.81"/>
    </edge>
    <edge id=":ot_w0" function="walkingarea">
        <lane id=":ot_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="708.50,718.50 706.50,718.50 706.54,718.81 706.67,719.09 706.89,719.33 707.19,719.54 707.58,719.70 708.06,719.83 708.62,719.93 709.27,719.98"/>
    </edge>
    <edge id=":ot_w1" function="walkingarea">
        <lane id=":ot_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="693.50,718.50 691.50,718.50 690.73,719.98 691.38,719.93 691.94,719.83 692.42,719.70 692.81,719.54 693.11,719.33 693.33,719.09 693.46,718.81"/>
    </edge>
    <edge id=":ota_0" function="internal">
        <lane id=":ota_0_0" index="0" disallow="pedestrian moped bicycle" speed="29.17" length="17.99" width="3.50" shape="308.97,668.75 290.95,668.60"/>
        <lane id=":ota_0_1" index="1" disallow="pedestrian moped bicycle" speed="29.17" length="17.99" width="3.50" shape="308.97,665.25 290.99,665.10"/>
        <lane id=":ota_0_2" index="2" disallow="pedestrian moped bicycle" speed="29.17" length="17.99" width="3.50" shape="308.97,661.75 291.02,661.60"/>
    </edge>
    <edge id=":otd_0" function="internal">
        <lane id=":otd_0_0" index="0" disallow="pedestrian moped bicycle" speed="29.17" length="18.11" width="3.50" shape="1039.00,668.75 1033.61,669.30 1030.00,670.50 1026.39,671.70 1021.00,672.25"/>
        <lane id=":otd_0_1" index="1" disallow="pedestrian moped bicycle" speed="29.17" length="18.11" width="3.50" shape="1039.00,668.75 1021.00,668.75"/>
        <lane id=":otd_0_2" index="2" disallow="pedestrian moped bicycle" speed="29.17" length="18.11" width="3.50" shape="1039.00,665.25 1021.00,665.25"/>
        <lane id=":otd_0_3" index="3" disallow="pedestrian moped bicycle" speed="29.17" length="18.11" width="3.50" shape="1039.00,661.75 1021.00,661.75"/>
    </edge>
    <edge id=":otm_0" function="internal">
        <lane id=":otm_0_0" index="0" disallow="pedestrian moped bicycle" speed="30.56" length="3.00" width="3.50" shape="501.50,668.75 498.50,668.75"/>
        <lane id=":otm_0_1" index="1" disallow="pedestrian moped bicycle" speed="30.56" length="3.00" width="3.50" shape="501.50,665.25 498.50,665.25"/>
        <lane id=":otm_0_2" index="2" disallow="pedestrian moped bicycle" speed="30.56" length="3.00" width="3.50" shape="501.50,661.75 498.50,661.75"/>
    </edge>
    <edge id=":otm_3" function="internal">
        <lane id=":otm_3_0" index="0" disallow="pedestrian moped bicycle" speed="23.62" length="3.00" width="3.50" shape="501.50,672.25 498.50,672.25"/>
    </edge>
    <edge id=":otx_0" function="internal">
        <lane id=":otx_0_0" index="0" disallow="pedestrian moped bicycle" speed="23.62" length="3.00" width="3.50" shape="951.50,672.25 948.50,672.25"/>
    </edge>
    <edge id=":otx_1" function="internal">
        <lane id=":otx_1_0" index="0" disallow="pedestrian moped bicycle" speed="30.56" length="3.00" width="3.50" shape="951.50,668.75 948.50,668.75"/>
        <lane id=":otx_1_1" index="1" disallow="pedestrian moped bicycle" speed="30.56" length="3.00" width="3.50" shape="951.50,665.25 948.50,665.25"/>
        <lane id=":otx_1_2" index="2" disallow="pedestrian moped bicycle" speed="30.56" length="3.00" width="3.50" shape="951.50,661.75 948.50,661.75"/>
    </edge>
    <edge id=":wc_0" function="internal">
        <lane id=":wc_0_0" index="0" disallow="pedestrian" speed="13.89" length="24.50" width="3.25" shape="448.38,372.25 448.38,347.75"/>
    </edge>
    <edge id=":wc_1" function="internal">
        <lane id=":wc_1_0" index="0" disallow="pedestrian" speed="9.92" length="5.19" width="3.25" shape="448.38,372.25 449.11,367.11"/>
    </edge>
    <edge id=":wc_6" function="internal">
        <lane id=":wc_6_0" index="0" disallow="pedestrian" speed="9.92" length="17.19" width="3.25" shape="449.11,367.11 449.24,366.18 451.84,361.84 456.18,359.24 462.25,358.38"/>
    </edge>
    <edge id=":wc_2" function="internal">
        <lane id=":wc_2_0" index="0" disallow="pedestrian" speed="8.74" length="17.14" width="3.25" shape="462.25,361.62 457.60,362.29 454.28,364.28 452.29,367.60 451.62,372.25"/>
    </edge>
    <edge id=":wc_3" function="internal">
        <lane id=":wc_3_0" index="0" disallow="pedestrian" speed="9.92" length="22.38" width="3.25" shape="462.25,361.62 456.18,360.76 451.84,358.16 449.24,353.82 448.38,347.75"/>
    </edge>
    <edge id=":wc_4" function="internal">
        <lane id=":wc_4_0" index="0" disallow="pedestrian" speed="8.74" length="13.09" width="3.25" shape="451.62,347.75 452.29,352.40 454.28,355.72 457.60,357.71 458.25,357.80"/>
    </edge>
    <edge id=":wc_5" function="internal">
        <lane id=":wc_5_0" index="0" disallow="pedestrian" speed="13.89" length="24.50" width="3.25" shape="451.62,347.75 451.62,372.25"/>
    </edge>
    <edge id=":wc_7" function="internal">
        <lane id=":wc_7_0" index="0" disallow="pedestrian" speed="8.74" length="4.04" width="3.25" shape="458.25,357.80 462.25,358.38"/>
    </edge>
    <edge id=":wc_c0" function="crossing" crossingEdges="wc_wn wn_wc">
        <lane id=":wc_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="453.25,370.25 446.75,370.25" outlineShape="453.25,372.25 446.75,372.25 446.75,368.25 453.87,368.25 453.69,368.69 453.36,370.36"/>
    </edge>
    <edge id=":wc_c1" function="crossing" crossingEdges="wc_cc cc_wc">
        <lane id=":wc_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="460.25,356.75 460.25,363.25" outlineShape="462.25,356.75 462.25,363.25 460.36,363.36 458.69,363.69 458.25,363.87 458.25,356.13 458.69,356.31 460.36,356.64"/>
    </edge>
    <edge id=":wc_c2" function="crossing" crossingEdges="wc_ws ws_wc">
        <lane id=":wc_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="446.75,349.75 453.25,349.75" outlineShape="446.75,347.75 453.25,347.75 453.36,349.64 453.69,351.31 453.87,351.75 446.75,351.75"/>
    </edge>
    <edge id=":wc_w0" function="walkingarea">
        <lane id=":wc_w0_0" index="0" allow="pedestrian" speed="2.78" length="15.75" width="4.00" shape="446.75,351.75 446.75,347.75 444.75,347.75 444.75,372.25 446.75,372.25 446.75,368.25"/>
    </edge>
    <edge id=":wc_w1" function="walkingarea">
        <lane id=":wc_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="453.25,372.25 455.25,372.25 462.25,365.25 462.25,363.25 460.36,363.36 458.69,363.69 457.25,364.25 456.03,365.03 455.03,366.03 454.25,367.25 453.69,368.69 453.36,370.36"/>
    </edge>
    <edge id=":wc_w2" function="walkingarea">
        <lane id=":wc_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="462.25,356.75 462.25,354.75 455.25,347.75 453.25,347.75 453.36,349.64 453.69,351.31 454.25,352.75 455.03,353.97 456.03,354.97 457.25,355.75 458.69,356.31 460.36,356.64"/>
    </edge>
    <edge id=":wn_0" function="internal">
        <lane id=":wn_0_0" index="0" disallow="pedestrian" speed="7.15" length="11.09" width="3.25" shape="455.25,511.62 452.24,511.20 450.09,509.91 448.80,507.76 448.38,504.75"/>
    </edge>
    <edge id=":wn_1" function="internal">
        <lane id=":wn_1_0" index="0" disallow="pedestrian" speed="5.39" length="5.85" width="3.25" shape="451.62,504.75 451.85,506.34 452.53,507.47 453.66,508.15 455.25,508.38"/>
    </edge>
    <edge id=":wn_c0" function="crossing" crossingEdges="wn_cn cn_wn">
        <lane id=":wn_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="453.25,506.75 453.25,513.25" outlineShape="455.25,506.75 455.25,513.25 451.25,514.76 453.05,515.12 455.25,515.25 455.25,513.25 451.25,513.25 451.25,506.75 453.25,504.75 453.27,505.17 453.35,505.54 453.47,505.86 453.65,506.13 453.87,506.35 454.14,506.53 454.46,506.65 454.83,506.73"/>
    </edge>
    <edge id=":wn_w0" function="walkingarea">
        <lane id=":wn_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.00" width="4.00" shape="446.75,504.75 444.75,504.75 444.88,506.95 445.27,508.90 445.92,510.58 446.82,512.01 447.99,513.18 449.42,514.08 451.10,514.73 453.05,515.12 455.25,515.25 455.25,513.25 453.47,513.15 451.89,512.83 450.53,512.31 449.37,511.57 448.43,510.63 447.69,509.47 447.17,508.11 446.85,506.53"/>
    </edge>
    <edge id=":wn_w1" function="walkingarea">
        <lane id=":wn_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="455.25,506.75 455.25,504.75 453.25,504.75 453.27,505.17 453.35,505.54 453.47,505.86 453.65,506.13 453.87,506.35 454.14,506.53 454.46,506.65 454.83,506.73"/>
    </edge>
    <edge id=":ws_0" function="internal">
        <lane id=":ws_0_0" index="0" disallow="pedestrian" speed="7.15" length="11.09" width="3.25" shape="448.38,215.25 448.80,212.24 450.09,210.09 452.24,208.80 455.25,208.38"/>
    </edge>
    <edge id=":ws_1" function="internal">
        <lane id=":ws_1_0" index="0" disallow="pedestrian" speed="5.39" length="5.85" width="3.25" shape="455.25,211.62 453.66,211.85 452.53,212.53 451.85,213.66 451.62,215.25"/>
    </edge>
    <edge id=":ws_c0" function="crossing" crossingEdges="ws_wc wc_ws">
        <lane id=":ws_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.50" width="4.00" shape="453.25,213.25 446.75,213.25" outlineShape="453.25,215.25 446.75,215.25 445.24,211.25 444.88,213.05 444.75,215.25 446.75,215.25 446.75,211.25 453.25,211.25 455.25,213.25 454.83,213.27 454.46,213.35 454.14,213.47 453.87,213.65 453.65,213.87 453.47,214.14 453.35,214.46 453.27,214.83"/>
    </edge>
    <edge id=":ws_w0" function="walkingarea">
        <lane id=":ws_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.00" width="4.00" shape="455.25,206.75 455.25,204.75 453.05,204.88 451.10,205.27 449.42,205.92 447.99,206.82 446.82,207.99 445.92,209.42 445.27,211.10 444.88,213.05 444.75,215.25 446.75,215.25 446.85,213.47 447.17,211.89 447.69,210.53 448.43,209.37 449.37,208.43 450.53,207.69 451.89,207.17 453.47,206.85"/>
    </edge>
    <edge id=":ws_w1" function="walkingarea">
        <lane id=":ws_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="453.25,215.25 455.25,215.25 455.25,213.25 454.83,213.27 454.46,213.35 454.14,213.47 453.87,213.65 453.65,213.87 453.47,214.14 453.35,214.46 453.27,214.83"/>
    </edge>

    <edge id="cc_cn" from="cc" to="cn" priority="4" type="main">
        <lane id="cc_cn_0" index="0" allow="pedestrian" speed="13.89" length="125.50" width="2.00" shape="707.50,372.25 707.50,497.75"/>
        <lane id="cc_cn_1" index="1" disallow="pedestrian" speed="13.89" length="125.50" width="3.25" shape="704.88,372.25 704.88,497.75"/>
        <lane id="cc_cn_2" index="2" disallow="pedestrian" speed="13.89" length="125.50" width="3.25" shape="701.62,372.25 701.62,497.75"/>
    </edge>
    <edge id="cc_cs" from="cc" to="cs" priority="4" type="main">
        <lane id="cc_cs_0" index="0" allow="pedestrian" speed="13.89" length="125.50" width="2.00" shape="692.50,347.75 692.50,222.25"/>
        <lane id="cc_cs_1" index="1" disallow="pedestrian" speed="13.89" length="125.50" width="3.25" shape="695.12,347.75 695.12,222.25"/>
        <lane id="cc_cs_2" index="2" disallow="pedestrian" speed="13.89" length="125.50" width="3.25" shape="698.38,347.75 698.38,222.25"/>
    </edge>
    <edge id="cc_ec" from="cc" to="ec" priority="3" type="street">
        <lane id="cc_ec_0" index="0" allow="pedestrian" speed="13.89" length="222.25" width="2.00" shape="715.50,355.75 937.75,355.75"/>
        <lane id="cc_ec_1" index="1" disallow="pedestrian" speed="13.89" length="222.25" width="3.25" shape="715.50,358.38 937.75,358.38"/>
    </edge>
    <edge id="cc_wc" from="cc" to="wc" priority="3" type="street">
        <lane id="cc_wc_0" index="0" allow="pedestrian" speed="13.89" length="222.25" width="2.00" shape="684.50,364.25 462.25,364.25"/>
        <lane id="cc_wc_1" index="1" disallow="pedestrian" speed="13.89" length="222.25" width="3.25" shape="684.50,361.62 462.25,361.62"/>
    </edge>
    <edge id="cn_cc" from="cn" to="cc" priority="4" type="main">
        <lane id="cn_cc_0" index="0" allow="pedestrian" speed="13.89" length="125.50" width="2.00" shape="692.50,497.75 692.50,372.25"/>
        <lane id="cn_cc_1" index="1" disallow="pedestrian" speed="13.89" length="125.50" width="3.25" shape="695.12,497.75 695.12,372.25"/>
        <lane id="cn_cc_2" index="2" disallow="pedestrian" speed="13.89" length="125.50" width="3.25" shape="698.38,497.75 698.38,372.25"/>
    </edge>
    <edge id="cn_en" from="cn" to="en" priority="3" type="street">
        <lane id="cn_en_0" index="0" allow="pedestrian" speed="13.89" length="229.25" width="2.00" shape="715.50,505.75 944.75,505.75"/>
        <lane id="cn_en_1" index="1" disallow="pedestrian" speed="13.89" length="229.25" width="3.25" shape="715.50,508.38 944.75,508.38"/>
    </edge>
    <edge id="cn_it" from="cn" to="it" priority="4" type="main">
        <lane id="cn_it_0" index="0" allow="pedestrian" speed="13.89" length="67.25" width="2.00" shape="707.50,522.25 707.50,589.50"/>
        <lane id="cn_it_1" index="1" disallow="pedestrian" speed="13.89" length="67.25" width="3.25" shape="704.88,522.25 704.88,589.50"/>
        <lane id="cn_it_2" index="2" disallow="pedestrian" speed="13.89" length="67.25" width="3.25" shape="701.62,522.25 701.62,589.50"/>
    </edge>
    <edge id="cn_wn" from="cn" to="wn" priority="3" type="street">
        <lane id="cn_wn_0" index="0" allow="pedestrian" speed="13.89" length="229.25" width="2.00" shape="684.50,514.25 455.25,514.25"/>
        <lane id="cn_wn_1" index="1" disallow="pedestrian" speed="13.89" length="229.25" width="3.25" shape="684.50,511.62 455.25,511.62"/>
    </edge>
    <edge id="cs_cc" from="cs" to="cc" priority="4" type="main">
        <lane id="cs_cc_0" index="0" allow="pedestrian" speed="13.89" length="125.50" width="2.00" shape="707.50,222.25 707.50,347.75"/>
        <lane id="cs_cc_1" index="1" disallow="pedestrian" speed="13.89" length="125.50" width="3.25" shape="704.88,222.25 704.88,347.75"/>
        <lane id="cs_cc_2" index="2" disallow="pedestrian" speed="13.89" length="125.50" width="3.25" shape="701.62,222.25 701.62,347.75"/>
    </edge>
    <edge id="cs_es" from="cs" to="es" priority="3" type="street">
        <lane id="cs_es_0" index="0" allow="pedestrian" speed="13.89" length="229.25" width="2.00" shape="715.50,205.75 944.75,205.75"/>
        <lane id="cs_es_1" index="1" disallow="pedestrian" speed="13.89" length="229.25" width="3.25" shape="715.50,208.38 944.75,208.38"/>
    </edge>
    <edge id="cs_ib" from="cs" to="ib" priority="4" type="main">
        <lane id="cs_ib_0" index="0" allow="pedestrian" speed="13.89" length="67.25" width="2.00" shape="692.50,197.75 692.50,130.50"/>
        <lane id="cs_ib_1" index="1" disallow="pedestrian" speed="13.89" length="67.25" width="3.25" shape="695.12,197.75 695.12,130.50"/>
        <lane id="cs_ib_2" index="2" disallow="pedestrian" speed="13.89" length="67.25" width="3.25" shape="698.38,197.75 698.38,130.50"/>
    </edge>
    <edge id="cs_ws" from="cs" to="ws" priority="3" type="street">
        <lane id="cs_ws_0" index="0" allow="pedestrian" speed="13.89" length="229.25" width="2.00" shape="684.50,214.25 455.25,214.25"/>
        <lane id="cs_ws_1" index="1" disallow="pedestrian" speed="13.89" length="229.25" width="3.25" shape="684.50,211.62 455.25,211.62"/>
    </edge>
    <edge id="ec_cc" from="ec" to="cc" priority="3" type="street">
        <lane id="ec_cc_0" index="0" allow="pedestrian" speed="13.89" length="222.25" width="2.00" shape="937.75,364.25 715.50,364.25"/>
        <lane id="ec_cc_1" index="1" disallow="pedestrian" speed="13.89" length="222.25" width="3.25" shape="937.75,361.62 715.50,361.62"/>
    </edge>
    <edge id="ec_en" from="ec" to="en" priority="3" type="street">
        <lane id="ec_en_0" index="0" allow="pedestrian" speed="13.89" length="132.50" width="2.00" shape="954.25,372.25 954.25,504.75"/>
        <lane id="ec_en_1" index="1" disallow="pedestrian" speed="13.89" length="132.50" width="3.25" shape="951.62,372.25 951.62,504.75"/>
    </edge>
    <edge id="ec_es" from="ec" to="es" priority="3" type="street">
        <lane id="ec_es_0" index="0" allow="pedestrian" speed="13.89" length="132.50" width="2.00" shape="945.75,347.75 945.75,215.25"/>
        <lane id="ec_es_1" index="1" disallow="pedestrian" speed="13.89" length="132.50" width="3.25" shape="948.38,347.75 948.38,215.25"/>
    </edge>
    <edge id="en_cn" from="en" to="cn" priority="3" type="street">
        <lane id="en_cn_0" index="0" allow="pedestrian" speed="13.89" length="229.25" width="2.00" shape="944.75,514.25 715.50,514.25"/>
        <lane id="en_cn_1" index="1" disallow="pedestrian" speed="13.89" length="229.25" width="3.25" shape="944.75,511.62 715.50,511.62"/>
    </edge>
    <edge id="en_ec" from="en" to="ec" priority="3" type="street">
        <lane id="en_ec_0" index="0" allow="pedestrian" speed="13.89" length="132.50" width="2.00" shape="945.75,504.75 945.75,372.25"/>
        <lane id="en_ec_1" index="1" disallow="pedestrian" speed="13.89" length="132.50" width="3.25" shape="948.38,504.75 948.38,372.25"/>
    </edge>
    <edge id="es_cs" from="es" to="cs" priority="3" type="street">
        <lane id="es_cs_0" index="0" allow="pedestrian" speed="13.89" length="229.25" width="2.00" shape="944.75,214.25 715.50,214.25"/>
        <lane id="es_cs_1" index="1" disallow="pedestrian" speed="13.89" length="229.25" width="3.25" shape="944.75,211.62 715.50,211.62"/>
    </edge>
    <edge id="es_ec" from="es" to="ec" priority="3" type="street">
        <lane id="es_ec_0" index="0" allow="pedestrian" speed="13.89" length="132.50" width="2.00" shape="954.25,215.25 954.25,347.75"/>
        <lane id="es_ec_1" index="1" disallow="pedestrian" speed="13.89" length="132.50" width="3.25" shape="951.62,215.25 951.62,347.75"/>
    </edge>
    <edge id="ib_cs" from="ib" to="cs" priority="4" type="main">
        <lane id="ib_cs_0" index="0" allow="pedestrian" speed="13.89" length="67.25" width="2.00" shape="707.50,130.50 707.50,197.75"/>
        <lane id="ib_cs_1" index="1" disallow="pedestrian" speed="13.89" length="67.25" width="3.25" shape="704.88,130.50 704.88,197.75"/>
        <lane id="ib_cs_2" index="2" disallow="pedestrian" speed="13.89" length="67.25" width="3.25" shape="701.62,130.50 701.62,197.75"/>
    </edge>
    <edge id="ib_ibm" from="ib" to="ibm" priority="6" type="ramp" shape="700.00,120.00 667.92,120.00 665.29,119.96 662.66,119.83 660.04,119.61 657.42,119.31 654.82,118.92 652.23,118.45 620.31,112.06 617.39,111.42 614.50,110.67 611.64,109.82 608.81,108.86 606.02,107.79 603.28,106.62 600.58,105.35 546.74,78.77 544.19,77.56 541.60,76.45 538.97,75.43 536.30,74.50 533.61,73.67 530.88,72.93 528.13,72.29 525.36,71.74 522.58,71.30 519.78,70.95 516.97,70.70 514.15,70.55 511.33,70.50 500.00,70.50">
        <lane id="ib_ibm_0" index="0" disallow="pedestrian moped bicycle" speed="16.67" length="192.38" width="3.50" shape="684.50,121.75 667.92,121.75 665.23,121.71 662.54,121.58 659.87,121.35 657.19,121.04 654.53,120.65 651.90,120.17 619.96,113.78 616.98,113.12 614.03,112.36 611.11,111.49 608.22,110.51 605.36,109.41 602.56,108.22 599.82,106.93 545.97,80.34 543.47,79.16 540.94,78.07 538.37,77.07 535.75,76.16 533.12,75.35 530.45,74.63 527.76,74.00 525.05,73.46 522.33,73.03 519.59,72.69 516.85,72.45 514.09,72.30 511.31,72.25 501.50,72.25"/>
    </edge>
    <edge id="ib_ob" from="ib" to="ob" priority="4" type="main">
        <lane id="ib_ob_0" index="0" allow="pedestrian" speed="13.89" length="111.50" width="2.00" shape="692.50,113.00 692.50,1.50"/>
        <lane id="ib_ob_1" index="1" disallow="pedestrian" speed="13.89" length="111.50" width="3.25" shape="695.12,113.00 695.12,1.50"/>
        <lane id="ib_ob_2" index="2" disallow="pedestrian" speed="13.89" length="111.50" width="3.25" shape="698.38,113.00 698.38,1.50"/>
    </edge>
    <edge id="iba_itd" from="iba" to="itd" priority="10" type="motorway_curve" shape="300.00,60.00 294.04,60.06 288.07,60.24 282.12,60.53 276.16,60.95 270.22,61.48 264.29,62.13 258.38,62.90 252.48,63.79 246.60,64.79 240.74,65.91 234.91,67.15 229.10,68.50 223.32,69.97 217.56,71.55 211.84,73.24 206.16,75.05 200.51,76.98 194.91,79.01 189.34,81.15 183.82,83.41 178.34,85.77 172.91,88.25 167.54,90.83 162.21,93.52 156.94,96.31 151.73,99.20 146.57,102.20 141.47,105.30 136.44,108.51 131.47,111.81 126.57,115.21 121.74,118.71 116.98,122.30 112.29,125.98 107.67,129.76 103.13,133.63 98.67,137.59 94.29,141.64 89.99,145.77 85.77,149.99 81.64,154.29 77.59,158.67 73.63,163.13 69.76,167.67 65.98,172.29 62.30,176.98 58.71,181.74 55.21,186.57 51.81,191.47 48.51,196.44 45.30,201.47 42.20,206.57 39.20,211.73 36.31,216.94 33.52,222.21 30.83,227.54 28.25,232.91 25.77,238.34 23.41,243.82 21.15,249.34 19.01,254.91 16.98,260.51 15.05,266.16 13.24,271.84 11.55,277.56 9.97,283.32 8.50,289.10 7.15,294.91 5.91,300.74 4.79,306.60 3.79,312.48 2.90,318.38 2.13,324.29 1.48,330.22 0.95,336.16 0.53,342.12 0.24,348.07 0.06,354.04 0.00,360.00 0.06,365.96 0.24,371.93 0.53,377.88 0.95,383.84 1.48,389.78 2.13,395.71 2.90,401.62 3.79,407.52 4.79,413.40 5.91,419.26 7.15,425.09 8.50,430.90 9.97,436.68 11.55,442.44 13.24,448.16 15.05,453.84 16.98,459.49 19.01,465.09 21.15,470.66 23.41,476.18 25.77,481.66 28.25,487.09 30.83,492.46 33.52,497.79 36.31,503.06 39.20,508.27 42.20,513.43 45.30,518.53 48.51,523.56 51.81,528.53 55.21,533.43 58.71,538.26 62.30,543.02 65.98,547.71 69.76,552.33 73.63,556.87 77.59,561.33 81.64,565.71 85.77,570.01 89.99,574.23 94.29,578.36 98.67,582.41 103.13,586.37 107.67,590.24 112.29,594.02 116.98,597.70 121.74,601.29 126.57,604.79 131.47,608.19 136.44,611.49 141.47,614.70 146.57,617.80 151.73,620.80 156.94,623.69 162.21,626.48 167.54,629.17 172.91,631.75 178.34,634.23 183.82,636.59 189.34,638.85 194.91,640.99 200.51,643.02 206.16,644.95 211.84,646.76 217.56,648.45 223.32,650.03 229.10,651.50 234.91,652.85 240.74,654.09 246.60,655.21 252.48,656.21 258.38,657.10 264.29,657.87 270.22,658.52 276.16,659.05 282.12,659.47 288.07,659.76 294.04,659.94 300.00,660.00 370.00,660.00">
        <lane id="iba_itd_0" index="0" disallow="pedestrian moped bicycle" speed="27.78" length="977.99" width="3.50" shape="291.06,68.90 288.41,68.98 282.64,69.27 276.86,69.67 271.09,70.19 265.33,70.82 259.60,71.57 253.87,72.43 248.15,73.40 242.47,74.49 236.81,75.69 231.17,77.00 225.56,78.43 219.96,79.97 214.41,81.61 208.90,83.36 203.42,85.23 197.97,87.21 192.57,89.28 187.21,91.48 181.89,93.77 176.62,96.17 171.41,98.68 166.23,101.29 161.11,104.00 156.05,106.81 151.04,109.72 146.10,112.73 141.21,115.84 136.38,119.05 131.63,122.35 126.94,125.75 122.32,129.24 117.76,132.81 113.28,136.48 108.87,140.23 104.55,144.07 100.29,148.01 96.11,152.02 92.02,156.11 88.01,160.29 84.07,164.55 80.23,168.87 76.48,173.28 72.81,177.76 69.24,182.32 65.75,186.94 62.35,191.63 59.05,196.38 55.84,201.21 52.73,206.10 49.72,211.04 46.81,216.05 44.00,221.11 41.29,226.23 38.68,231.41 36.17,236.62 33.77,241.89 31.48,247.21 29.28,252.57 27.21,257.97 25.23,263.42 23.36,268.90 21.61,274.41 19.97,279.96 18.43,285.56 17.00,291.17 15.69,296.81 14.49,302.47 13.40,308.15 12.43,313.87 11.57,319.60 10.82,325.33 10.19,331.09 9.67,336.86 9.27,342.64 8.98,348.41 8.81,354.22 8.75,360.00 8.81,365.78 8.98,371.59 9.27,377.36 9.67,383.14 10.19,388.91 10.82,394.67 11.57,400.40 12.43,406.13 13.40,411.85 14.49,417.53 15.69,423.19 17.00,428.83 18.43,434.44 19.97,440.04 21.61,445.59 23.36,451.10 25.23,456.58 27.21,462.03 29.28,467.43 31.48,472.79 33.77,478.11 36.17,483.38 38.68,488.59 41.29,493.77 44.00,498.89 46.81,503.95 49.72,508.96 52.73,513.90 55.84,518.79 59.05,523.62 62.35,528.37 65.75,533.06 69.24,537.68 72.81,542.24 76.48,546.72 80.23,551.13 84.07,555.45 88.01,559.71 92.02,563.89 96.11,567.98 100.29,571.99 104.55,575.93 108.87,579.77 113.28,583.52 117.76,587.19 122.32,590.76 126.94,594.25 131.63,597.65 136.38,600.95 141.21,604.16 146.10,607.27 151.04,610.28 156.05,613.19 161.11,616.00 166.23,618.71 171.41,621.32 176.62,623.83 181.89,626.23 187.21,628.52 192.57,630.72 197.97,632.79 203.42,634.77 208.90,636.64 214.41,638.39 219.96,640.03 225.56,641.57 231.17,643.00 236.81,644.31 242.47,645.51 248.15,646.60 253.87,647.57 259.60,648.43 265.33,649.18 271.09,649.81 276.86,650.33 282.64,650.73 288.41,651.02 294.22,651.19 300.04,651.25 361.00,651.25"/>
        <lane id="iba_itd_1" index="1" disallow="pedestrian moped bicycle" speed="27.78" length="977.99" width="3.50" shape="291.02,65.40 288.28,65.49 282.43,65.77 276.58,66.18 270.74,66.70 264.92,67.34 259.11,68.10 253.31,68.97 247.53,69.96 241.78,71.06 236.05,72.27 230.34,73.60 224.66,75.05 219.00,76.60 213.38,78.26 207.81,80.04 202.25,81.93 196.75,83.93 191.28,86.03 185.85,88.25 180.47,90.57 175.14,93.00 169.86,95.54 164.62,98.18 159.44,100.93 154.32,103.77 149.25,106.71 144.25,109.76 139.30,112.91 134.42,116.15 129.61,119.49 124.86,122.93 120.18,126.46 115.57,130.08 111.04,133.79 106.58,137.59 102.20,141.48 97.89,145.46 93.66,149.52 89.52,153.66 85.46,157.89 81.48,162.20 77.59,166.58 73.79,171.04 70.08,175.57 66.46,180.18 62.93,184.86 59.49,189.61 56.15,194.42 52.91,199.30 49.76,204.25 46.71,209.25 43.77,214.32 40.93,219.44 38.18,224.62 35.54,229.86 33.00,235.14 30.57,240.47 28.25,245.85 26.03,251.28 23.93,256.75 21.93,262.25 20.04,267.81 18.26,273.38 16.60,279.00 15.05,284.66 13.60,290.34 12.27,296.05 11.06,301.78 9.96,307.53 8.97,313.31 8.10,319.11 7.34,324.92 6.70,330.74 6.18,336.58 5.77,342.43 5.49,348.28 5.31,354.15 5.25,360.00 5.31,365.85 5.49,371.72 5.77,377.57 6.18,383.42 6.70,389.26 7.34,395.08 8.10,400.89 8.97,406.69 9.96,412.47 11.06,418.22 12.27,423.95 13.60,429.66 15.05,435.34 16.60,441.00 18.26,446.62 20.04,452.19 21.93,457.75 23.93,463.25 26.03,468.72 28.25,474.15 30.57,479.53 33.00,484.86 35.54,490.14 38.18,495.38 40.93,500.56 43.77,505.68 46.71,510.75 49.76,515.75 52.91,520.70 56.15,525.58 59.49,530.39 62.93,535.14 66.46,539.82 70.08,544.43 73.79,548.96 77.59,553.42 81.48,557.80 85.46,562.11 89.52,566.34 93.66,570.48 97.89,574.54 102.20,578.52 106.58,582.41 111.04,586.21 115.57,589.92 120.18,593.54 124.86,597.07 129.61,600.51 134.42,603.85 139.30,607.09 144.25,610.24 149.25,613.29 154.32,616.23 159.44,619.07 164.62,621.82 169.86,624.46 175.14,627.00 180.47,629.43 185.85,631.75 191.28,633.97 196.75,636.07 202.25,638.07 207.81,639.96 213.38,641.74 219.00,643.40 224.66,644.95 230.34,646.40 236.05,647.73 241.78,648.94 247.53,650.04 253.31,651.03 259.11,651.90 264.92,652.66 270.74,653.30 276.58,653.82 282.43,654.23 288.28,654.51 294.15,654.69 300.03,654.75 361.00,654.75"/>
        <lane id="iba_itd_2" index="2" disallow="pedestrian moped bicycle" speed="27.78" length="977.99" width="3.50" shape="290.99,61.90 288.14,61.99 282.22,62.28 276.30,62.69 270.39,63.22 264.50,63.87 258.62,64.63 252.76,65.52 246.91,66.51 241.09,67.63 235.29,68.86 229.51,70.20 223.77,71.66 218.04,73.23 212.35,74.91 206.71,76.71 201.09,78.63 195.52,80.65 189.99,82.78 184.50,85.02 179.05,87.37 173.65,89.83 168.31,92.40 163.01,95.07 157.77,97.85 152.59,100.72 147.46,103.70 142.40,106.79 137.39,109.98 132.45,113.26 127.58,116.64 122.78,120.12 118.05,123.69 113.38,127.35 108.79,131.10 104.28,134.95 99.85,138.89 95.49,142.91 91.21,147.02 87.02,151.21 82.91,155.49 78.89,159.85 74.95,164.28 71.10,168.79 67.35,173.38 63.69,178.05 60.12,182.78 56.64,187.58 53.26,192.45 49.98,197.39 46.79,202.40 43.70,207.46 40.72,212.59 37.85,217.77 35.07,223.01 32.40,228.31 29.83,233.65 27.37,239.05 25.02,244.50 22.78,249.99 20.65,255.52 18.63,261.09 16.71,266.71 14.91,272.35 13.23,278.04 11.66,283.77 10.20,289.51 8.86,295.29 7.63,301.09 6.51,306.91 5.52,312.76 4.63,318.62 3.87,324.50 3.22,330.39 2.69,336.30 2.28,342.22 1.99,348.14 1.81,354.08 1.75,360.00 1.81,365.92 1.99,371.86 2.28,377.78 2.69,383.70 3.22,389.61 3.87,395.50 4.63,401.38 5.52,407.24 6.51,413.09 7.63,418.91 8.86,424.71 10.20,430.49 11.66,436.23 13.23,441.96 14.91,447.65 16.71,453.29 18.63,458.91 20.65,464.48 22.78,470.01 25.02,475.50 27.37,480.95 29.83,486.35 32.40,491.69 35.07,496.99 37.85,502.23 40.72,507.41 43.70,512.54 46.79,517.60 49.98,522.61 53.26,527.55 56.64,532.42 60.12,537.22 63.69,541.95 67.35,546.62 71.10,551.21 74.95,555.72 78.89,560.15 82.91,564.51 87.02,568.79 91.21,572.98 95.49,577.09 99.85,581.11 104.28,585.05 108.79,588.90 113.38,592.65 118.05,596.31 122.78,599.88 127.58,603.36 132.45,606.74 137.39,610.02 142.40,613.21 147.46,616.30 152.59,619.28 157.77,622.15 163.01,624.93 168.31,627.60 173.65,630.17 179.05,632.63 184.50,634.98 189.99,637.22 195.52,639.35 201.09,641.37 206.71,643.29 212.35,645.09 218.04,646.77 223.77,648.34 229.51,649.80 235.29,651.14 241.09,652.37 246.91,653.49 252.76,654.48 258.62,655.37 264.50,656.13 270.39,656.78 276.30,657.31 282.22,657.72 288.14,658.01 294.08,658.19 300.01,658.25 361.00,658.25"/>
    </edge>
    <edge id="ibd_ibx" from="ibd" to="ibx" priority="10" type="motorway">
        <lane id="ibd_ibx_0" index="0" disallow="pedestrian moped bicycle" speed="30.56" length="69.50" width="3.50" shape="1021.00,72.25 951.50,72.25"/>
        <lane id="ibd_ibx_1" index="1" disallow="pedestrian moped bicycle" speed="30.56" length="69.50" width="3.50" shape="1021.00,68.75 951.50,68.75"/>
        <lane id="ibd_ibx_2" index="2" disallow="pedestrian moped bicycle" speed="30.56" length="69.50" width="3.50" shape="1021.00,65.25 951.50,65.25"/>
        <lane id="ibd_ibx_3" index="3" disallow="pedestrian moped bicycle" speed="30.56" length="69.50" width="3.50" shape="1021.00,61.75 951.50,61.75"/>
    </edge>
    <edge id="ibm_iba" from="ibm" to="iba" priority="10" type="motorway">
        <lane id="ibm_iba_0" index="0" disallow="pedestrian moped bicycle" speed="30.56" length="189.48" width="3.50" acceleration="1" shape="498.50,72.25 309.02,72.25"/>
        <lane id="ibm_iba_1" index="1" disallow="pedestrian moped bicycle" speed="30.56" length="189.48" width="3.50" shape="498.50,68.75 309.02,68.75"/>
        <lane id="ibm_iba_2" index="2" disallow="pedestrian moped bicycle" speed="30.56" length="189.48" width="3.50" shape="498.50,65.25 309.02,65.25"/>
        <lane id="ibm_iba_3" index="3" disallow="pedestrian moped bicycle" speed="30.56" length="189.48" width="3.50" shape="498.50,61.75 309.02,61.75"/>
    </edge>
    <edge id="ibx_ib" from="ibx" to="ib" priority="6" type="ramp" shape="950.00,70.50 888.67,70.50 885.85,70.55 883.03,70.70 880.22,70.95 877.42,71.30 874.64,71.74 871.87,72.29 869.12,72.93 866.39,73.67 863.70,74.50 861.03,75.43 858.40,76.45 855.81,77.56 853.26,78.77 799.42,105.35 796.72,106.62 793.98,107.79 791.19,108.86 788.36,109.82 785.50,110.67 782.61,111.42 779.69,112.06 747.77,118.45 745.18,118.92 742.58,119.31 739.96,119.61 737.34,119.83 734.71,119.96 732.08,120.00 700.00,120.00">
        <lane id="ibx_ib_0" index="0" disallow="pedestrian moped bicycle" speed="16.67" length="242.38" width="3.50" shape="948.50,72.25 888.67,72.25 885.91,72.30 883.15,72.45 880.41,72.69 877.67,73.03 874.95,73.46 872.24,74.00 869.55,74.63 866.88,75.35 864.25,76.16 861.63,77.07 859.06,78.07 856.53,79.16 854.02,80.35 800.19,106.92 797.44,108.22 794.64,109.41 791.78,110.51 788.89,111.49 785.97,112.36 783.02,113.12 780.05,113.77 748.11,120.17 745.47,120.65 742.81,121.04 740.13,121.35 737.46,121.58 734.77,121.71 732.09,121.75 715.50,121.75"/>
    </edge>
    <edge id="ibx_ibm" from="ibx" to="ibm" priority="10" type="motorway">
        <lane id="ibx_ibm_0" index="0" disallow="pedestrian moped bicycle" speed="30.56" length="447.00" width="3.50" shape="948.50,68.75 501.50,68.75"/>
        <lane id="ibx_ibm_1" index="1" disallow="pedestrian moped bicycle" speed="30.56" length="447.00" width="3.50" shape="948.50,65.25 501.50,65.25"/>
        <lane id="ibx_ibm_2" index="2" disallow="pedestrian moped bicycle" speed="30.56" length="447.00" width="3.50" shape="948.50,61.75 501.50,61.75"/>
    </edge>
    <edge id="it_cn" from="it" to="cn" priority="4" type="main">
        <lane id="it_cn_0" index="0" allow="pedestrian" speed="13.89" length="67.25" width="2.00" shape="692.50,589.50 692.50,522.25"/>
        <lane id="it_cn_1" index="1" disallow="pedestrian" speed="13.89" length="67.25" width="3.25" shape="695.12,589.50 695.12,522.25"/>
        <lane id="it_cn_2" index="2" disallow="pedestrian" speed="13.89" length="67.25" width="3.25" shape="698.38,589.50 698.38,522.25"/>
    </edge>
    <edge id="it_itm" from="it" to="itm" priority="6" type="ramp" shape="700.00,600.00 732.08,600.00 734.71,600.04 737.34,600.17 739.96,600.39 742.58,600.69 745.18,601.08 747.77,601.55 779.69,607.94 782.61,608.58 785.50,609.33 788.36,610.18 791.19,611.14 793.98,612.21 796.72,613.38 799.42,614.65 853.26,641.23 855.81,642.44 858.40,643.55 861.03,644.57 863.70,645.50 866.39,646.33 869.12,647.07 871.87,647.71 874.64,648.26 877.42,648.70 880.22,649.05 883.03,649.30 885.85,649.45 888.67,649.50 900.00,649.50">
        <lane id="it_itm_0" index="0" disallow="pedestrian moped bicycle" speed="16.67" length="192.38" width="3.50" shape="715.50,598.25 732.08,598.25 734.77,598.29 737.46,598.42 740.13,598.65 742.81,598.96 745.47,599.35 748.10,599.83 780.04,606.22 783.02,606.88 785.97,607.64 788.89,608.51 791.78,609.49 794.64,610.59 797.44,611.78 800.18,613.07 854.03,639.66 856.53,640.84 859.06,641.93 861.63,642.93 864.25,643.84 866.88,644.65 869.55,645.37 872.24,646.00 874.95,646.54 877.67,646.97 880.41,647.31 883.15,647.55 885.91,647.70 888.69,647.75 898.50,647.75"/>
    </edge>
    <edge id="it_ot" from="it" to="ot" priority="4" type="main">
        <lane id="it_ot_0" index="0" allow="pedestrian" speed="13.89" length="111.50" width="2.00" shape="707.50,607.00 707.50,718.50"/>
        <lane id="it_ot_1" index="1" disallow="pedestrian" speed="13.89" length="111.50" width="3.25" shape="704.88,607.00 704.88,718.50"/>
        <lane id="it_ot_2" index="2" disallow="pedestrian" speed="13.89" length="111.50" width="3.25" shape="701.62,607.00 701.62,718.50"/>
    </edge>
    <edge id="ita_ibd" from="ita" to="ibd" priority="10" type="motorway_curve" shape="1100.00,660.00 1105.96,659.94 1111.93,659.76 1117.88,659.47 1123.84,659.05 1129.78,658.52 1135.71,657.87 1141.62,657.10 1147.52,656.21 1153.40,655.21 1159.26,654.09 1165.09,652.85 1170.90,651.50 1176.68,650.03 1182.44,648.45 1188.16,646.76 1193.84,644.95 1199.49,643.02 1205.09,640.99 1210.66,638.85 1216.18,636.59 1221.66,634.23 1227.09,631.75 1232.46,629.17 1237.79,626.48 1243.06,623.69 1248.27,620.80 1253.43,617.80 1258.53,614.70 1263.56,611.49 1268.53,608.19 1273.43,604.79 1278.26,601.29 1283.02,597.70 1287.71,594.02 1292.33,590.24 1296.87,586.37 1301.33,582.41 1305.71,578.36 1310.01,574.23 1314.23,570.01 1318.36,565.71 1322.41,561.33 1326.37,556.87 1330.24,552.33 1334.02,547.71 1337.70,543.02 1341.29,538.26 1344.79,533.43 1348.19,528.53 1351.49,523.56 1354.70,518.53 1357.80,513.43 1360.80,508.27 1363.69,503.06 1366.48,497.79 1369.17,492.46 1371.75,487.09 1374.23,481.66 1376.59,476.18 1378.85,470.66 1380.99,465.09 1383.02,459.49 1384.95,453.84 1386.76,448.16 1388.45,442.44 1390.03,436.68 1391.50,430.90 1392.85,425.09 1394.09,419.26 1395.21,413.40 1396.21,407.52 1397.10,401.62 1397.87,395.71 1398.52,389.78 1399.05,383.84 1399.47,377.88 1399.76,371.93 1399.94,365.96 1400.00,360.00 1399.94,354.04 1399.76,348.07 1399.47,342.12 1399.05,336.16 1398.52,330.22 1397.87,324.29 1397.10,318.38 1396.21,312.48 1395.21,306.60 1394.09,300.74 1392.85,294.91 1391.50,289.10 1390.03,283.32 1388.45,277.56 1386.76,271.84 1384.95,266.16 1383.02,260.51 1380.99,254.91 1378.85,249.34 1376.59,243.82 1374.23,238.34 1371.75,232.91 1369.17,227.54 1366.48,222.21 1363.69,216.94 1360.80,211.73 1357.80,206.57 1354.70,201.47 1351.49,196.44 1348.19,191.47 1344.79,186.57 1341.29,181.74 1337.70,176.98 1334.02,172.29 1330.24,167.67 1326.37,163.13 1322.41,158.67 1318.36,154.29 1314.23,149.99 1310.01,145.77 1305.71,141.64 1301.33,137.59 1296.87,133.63 1292.33,129.76 1287.71,125.98 1283.02,122.30 1278.26,118.71 1273.43,115.21 1268.53,111.81 1263.56,108.51 1258.53,105.30 1253.43,102.20 1248.27,99.20 1243.06,96.31 1237.79,93.52 1232.46,90.83 1227.09,88.25 1221.66,85.77 1216.18,83.41 1210.66,81.15 1205.09,79.01 1199.49,76.98 1193.84,75.05 1188.16,73.24 1182.44,71.55 1176.68,69.97 1170.90,68.50 1165.09,67.15 1159.26,65.91 1153.40,64.79 1147.52,63.79 1141.62,62.90 1135.71,62.13 1129.78,61.48 1123.84,60.95 1117.88,60.53 1111.93,60.24 1105.96,60.06 1100.00,60.00 1030.00,60.00">
        <lane id="ita_ibd_0" index="0" disallow="pedestrian moped bicycle" speed="27.78" length="977.99" width="3.50" shape="1108.94,651.10 1111.59,651.02 1117.36,650.73 1123.14,650.33 1128.91,649.81 1134.67,649.18 1140.40,648.43 1146.13,647.57 1151.85,646.60 1157.53,645.51 1163.19,644.31 1168.83,643.00 1174.44,641.57 1180.04,640.03 1185.59,638.39 1191.10,636.64 1196.58,634.77 1202.03,632.79 1207.43,630.72 1212.79,628.52 1218.11,626.23 1223.38,623.83 1228.59,621.32 1233.77,618.71 1238.89,616.00 1243.95,613.19 1248.96,610.28 1253.90,607.27 1258.79,604.16 1263.62,600.95 1268.37,597.65 1273.06,594.25 1277.68,590.76 1282.24,587.19 1286.72,583.52 1291.13,579.77 1295.45,575.93 1299.71,571.99 1303.89,567.98 1307.98,563.89 1311.99,559.71 1315.93,555.45 1319.77,551.13 1323.52,546.72 1327.19,542.24 1330.76,537.68 1334.25,533.06 1337.65,528.37 1340.95,523.62 1344.16,518.79 1347.27,513.90 1350.28,508.96 1353.19,503.95 1356.00,498.89 1358.71,493.77 1361.32,488.59 1363.83,483.38 1366.23,478.11 1368.52,472.79 1370.72,467.43 1372.79,462.03 1374.77,456.58 1376.64,451.10 1378.39,445.59 1380.03,440.04 1381.57,434.44 1383.00,428.83 1384.31,423.19 1385.51,417.53 1386.60,411.85 1387.57,406.13 1388.43,400.40 1389.18,394.67 1389.81,388.91 1390.33,383.14 1390.73,377.36 1391.02,371.59 1391.19,365.78 1391.25,360.00 1391.19,354.22 1391.02,348.41 1390.73,342.64 1390.33,336.86 1389.81,331.09 1389.18,325.33 1388.43,319.60 1387.57,313.87 1386.60,308.15 1385.51,302.47 1384.31,296.81 1383.00,291.17 1381.57,285.56 1380.03,279.96 1378.39,274.41 1376.64,268.90 1374.77,263.42 1372.79,257.97 1370.72,252.57 1368.52,247.21 1366.23,241.89 1363.83,236.62 1361.32,231.41 1358.71,226.23 1356.00,221.11 1353.19,216.05 1350.28,211.04 1347.27,206.10 1344.16,201.21 1340.95,196.38 1337.65,191.63 1334.25,186.94 1330.76,182.32 1327.19,177.76 1323.52,173.28 1319.77,168.87 1315.93,164.55 1311.99,160.29 1307.98,156.11 1303.89,152.02 1299.71,148.01 1295.45,144.07 1291.13,140.23 1286.72,136.48 1282.24,132.81 1277.68,129.24 1273.06,125.75 1268.37,122.35 1263.62,119.05 1258.79,115.84 1253.90,112.73 1248.96,109.72 1243.95,106.81 1238.89,104.00 1233.77,101.29 1228.59,98.68 1223.38,96.17 1218.11,93.77 1212.79,91.48 1207.43,89.28 1202.03,87.21 1196.58,85.23 1191.10,83.36 1185.59,81.61 1180.04,79.97 1174.44,78.43 1168.83,77.00 1163.19,75.69 1157.53,74.49 1151.85,73.40 1146.13,72.43 1140.40,71.57 1134.67,70.82 1128.91,70.19 1123.14,69.67 1117.36,69.27 1111.59,68.98 1105.78,68.81 1099.96,68.75 1039.00,68.75"/>
        <lane id="ita_ibd_1" index="1" disallow="pedestrian moped bicycle" speed="27.78" length="977.99" width="3.50" shape="1108.98,654.60 1111.72,654.51 1117.57,654.23 1123.42,653.82 1129.26,653.30 1135.08,652.66 1140.89,651.90 1146.69,651.03 1152.47,650.04 1158.22,648.94 1163.95,647.73 1169.66,646.40 1175.34,644.95 1181.00,643.40 1186.62,641.74 1192.19,639.96 1197.75,638.07 1203.25,636.07 1208.72,633.97 1214.15,631.75 1219.53,629.43 1224.86,627.00 1230.14,624.46 1235.38,621.82 1240.56,619.07 1245.68,616.23 1250.75,613.29 1255.75,610.24 1260.70,607.09 1265.58,603.85 1270.39,600.51 1275.14,597.07 1279.82,593.54 1284.43,589.92 1288.96,586.21 1293.42,582.41 1297.80,578.52 1302.11,574.54 1306.34,570.48 1310.48,566.34 1314.54,562.11 1318.52,557.80 1322.41,553.42 1326.21,548.96 1329.92,544.43 1333.54,539.82 1337.07,535.14 1340.51,530.39 1343.85,525.58 1347.09,520.70 1350.24,515.75 1353.29,510.75 1356.23,505.68 1359.07,500.56 1361.82,495.38 1364.46,490.14 1367.00,484.86 1369.43,479.53 1371.75,474.15 1373.97,468.72 1376.07,463.25 1378.07,457.75 1379.96,452.19 1381.74,446.62 1383.40,441.00 1384.95,435.34 1386.40,429.66 1387.73,423.95 1388.94,418.22 1390.04,412.47 1391.03,406.69 1391.90,400.89 1392.66,395.08 1393.30,389.26 1393.82,383.42 1394.23,377.57 1394.51,371.72 1394.69,365.85 1394.75,360.00 1394.69,354.15 1394.51,348.28 1394.23,342.43 1393.82,336.58 1393.30,330.74 1392.66,324.92 1391.90,319.11 1391.03,313.31 1390.04,307.53 1388.94,301.78 1387.73,296.05 1386.40,290.34 1384.95,284.66 1383.40,279.00 1381.74,273.38 1379.96,267.81 1378.07,262.25 1376.07,256.75 1373.97,251.28 1371.75,245.85 1369.43,240.47 1367.00,235.14 1364.46,229.86 1361.82,224.62 1359.07,219.44 1356.23,214.32 1353.29,209.25 1350.24,204.25 1347.09,199.30 1343.85,194.42 1340.51,189.61 1337.07,184.86 1333.54,180.18 1329.92,175.57 1326.21,171.04 1322.41,166.58 1318.52,162.20 1314.54,157.89 1310.48,153.66 1306.34,149.52 1302.11,145.46 1297.80,141.48 1293.42,137.59 1288.96,133.79 1284.43,130.08 1279.82,126.46 1275.14,122.93 1270.39,119.49 1265.58,116.15 1260.70,112.91 1255.75,109.76 1250.75,106.71 1245.68,103.77 1240.56,100.93 1235.38,98.18 1230.14,95.54 1224.86,93.00 1219.53,90.57 1214.15,88.25 1208.72,86.03 1203.25,83.93 1197.75,81.93 1192.19,80.04 1186.62,78.26 1181.00,76.60 1175.34,75.05 1169.66,73.60 1163.95,72.27 1158.22,71.06 1152.47,69.96 1146.69,68.97 1140.89,68.10 1135.08,67.34 1129.26,66.70 1123.42,66.18 1117.57,65.77 1111.72,65.49 1105.85,65.31 1099.97,65.25 1039.00,65.25"/>
        <lane id="ita_ibd_2" index="2" disallow="pedestrian moped bicycle" speed="27.78" length="977.99" width="3.50" shape="1109.01,658.10 1111.86,658.01 1117.78,657.72 1123.70,657.31 1129.61,656.78 1135.50,656.13 1141.38,655.37 1147.24,654.48 1153.09,653.49 1158.91,652.37 1164.71,651.14 1170.49,649.80 1176.23,648.34 1181.96,646.77 1187.65,645.09 1193.29,643.29 1198.91,641.37 1204.48,639.35 1210.01,637.22 1215.50,634.98 1220.95,632.63 1226.35,630.17 1231.69,627.60 1236.99,624.93 1242.23,622.15 1247.41,619.28 1252.54,616.30 1257.60,613.21 1262.61,610.02 1267.55,606.74 1272.42,603.36 1277.22,599.88 1281.95,596.31 1286.62,592.65 1291.21,588.90 1295.72,585.05 1300.15,581.11 1304.51,577.09 1308.79,572.98 1312.98,568.79 1317.09,564.51 1321.11,560.15 1325.05,555.72 1328.90,551.21 1332.65,546.62 1336.31,541.95 1339.88,537.22 1343.36,532.42 1346.74,527.55 1350.02,522.61 1353.21,517.60 1356.30,512.54 1359.28,507.41 1362.15,502.23 1364.93,496.99 1367.60,491.69 1370.17,486.35 1372.63,480.95 1374.98,475.50 1377.22,470.01 1379.35,464.48 1381.37,458.91 1383.29,453.29 1385.09,447.65 1386.77,441.96 1388.34,436.23 1389.80,430.49 1391.14,424.71 1392.37,418.91 1393.49,413.09 1394.48,407.24 1395.37,401.38 1396.13,395.50 1396.78,389.61 1397.31,383.70 1397.72,377.78 1398.01,371.86 1398.19,365.92 1398.25,360.00 1398.19,354.08 1398.01,348.14 1397.72,342.22 1397.31,336.30 1396.78,330.39 1396.13,324.50 1395.37,318.62 1394.48,312.76 1393.49,306.91 1392.37,301.09 1391.14,295.29 1389.80,289.51 1388.34,283.77 1386.77,278.04 1385.09,272.35 1383.29,266.71 1381.37,261.09 1379.35,255.52 1377.22,249.99 1374.98,244.50 1372.63,239.05 1370.17,233.65 1367.60,228.31 1364.93,223.01 1362.15,217.77 1359.28,212.59 1356.30,207.46 1353.21,202.40 1350.02,197.39 1346.74,192.45 1343.36,187.58 1339.88,182.78 1336.31,178.05 1332.65,173.38 1328.90,168.79 1325.05,164.28 1321.11,159.85 1317.09,155.49 1312.98,151.21 1308.79,147.02 1304.51,142.91 1300.15,138.89 1295.72,134.95 1291.21,131.10 1286.62,127.35 1281.95,123.69 1277.22,120.12 1272.42,116.64 1267.55,113.26 1262.61,109.98 1257.60,106.79 1252.54,103.70 1247.41,100.72 1242.23,97.85 1236.99,95.07 1231.69,92.40 1226.35,89.83 1220.95,87.37 1215.50,85.02 1210.01,82.78 1204.48,80.65 1198.91,78.63 1193.29,76.71 1187.65,74.91 1181.96,73.23 1176.23,71.66 1170.49,70.20 1164.71,68.86 1158.91,67.63 1153.09,66.51 1147.24,65.52 1141.38,64.63 1135.50,63.87 1129.61,63.22 1123.70,62.69 1117.78,62.28 1111.86,61.99 1105.92,61.81 1099.99,61.75 1039.00,61.75"/>
    </edge>
    <edge id="itd_itx" from="itd" to="itx" priority="10" type="motorway">
        <lane id="itd_itx_0" index="0" disallow="pedestrian moped bicycle" speed="30.56" length="69.50" width="3.50" shape="379.00,647.75 448.50,647.75"/>
        <lane id="itd_itx_1" index="1" disallow="pedestrian moped bicycle" speed="30.56" length="69.50" width="3.50" shape="379.00,651.25 448.50,651.25"/>
        <lane id="itd_itx_2" index="2" disallow="pedestrian moped bicycle" speed="30.56" length="69.50" width="3.50" shape="379.00,654.75 448.50,654.75"/>
        <lane id="itd_itx_3" index="3" disallow="pedestrian moped bicycle" speed="30.56" length="69.50" width="3.50" shape="379.00,658.25 448.50,658.25"/>
    </edge>
    <edge id="itm_ita" from="itm" to="ita" priority="10" type="motorway">
        <lane id="itm_ita_0" index="0" disallow="pedestrian moped bicycle" speed="30.56" length="189.48" width="3.50" acceleration="1" shape="901.50,647.75 1090.98,647.75"/>
        <lane id="itm_ita_1" index="1" disallow="pedestrian moped bicycle" speed="30.56" length="189.48" width="3.50" shape="901.50,651.25 1090.98,651.25"/>
        <lane id="itm_ita_2" index="2" disallow="pedestrian moped bicycle" speed="30.56" length="189.48" width="3.50" shape="901.50,654.75 1090.98,654.75"/>
        <lane id="itm_ita_3" index="3" disallow="pedestrian moped bicycle" speed="30.56" length="189.48" width="3.50" shape="901.50,658.25 1090.98,658.25"/>
    </edge>
    <edge id="itx_it" from="itx" to="it" priority="6" type="ramp" shape="450.00,649.50 511.33,649.50 514.15,649.45 516.97,649.30 519.78,649.05 522.58,648.70 525.36,648.26 528.13,647.71 530.88,647.07 533.61,646.33 536.30,645.50 538.97,644.57 541.60,643.55 544.19,642.44 546.74,641.23 600.58,614.65 603.28,613.38 606.02,612.21 608.81,611.14 611.64,610.18 614.50,609.33 617.39,608.58 620.31,607.94 652.23,601.55 654.82,601.08 657.42,600.69 660.04,600.39 662.66,600.17 665.29,600.04 667.92,600.00 700.00,600.00">
        <lane id="itx_it_0" index="0" disallow="pedestrian moped bicycle" speed="16.67" length="242.38" width="3.50" shape="451.50,647.75 511.33,647.75 514.09,647.70 516.85,647.55 519.59,647.31 522.33,646.97 525.05,646.54 527.76,646.00 530.45,645.37 533.12,644.65 535.75,643.84 538.37,642.93 540.94,641.93 543.47,640.84 545.98,639.65 599.81,613.08 602.56,611.78 605.36,610.59 608.22,609.49 611.11,608.51 614.03,607.64 616.98,606.88 619.95,606.23 651.89,599.83 654.53,599.35 657.19,598.96 659.87,598.65 662.54,598.42 665.23,598.29 667.91,598.25 684.50,598.25"/>
    </edge>
    <edge id="itx_itm" from="itx" to="itm" priority="10" type="motorway">
        <lane id="itx_itm_0" index="0" disallow="pedestrian moped bicycle" speed="30.56" length="447.00" width="3.50" shape="451.50,651.25 898.50,651.25"/>
        <lane id="itx_itm_1" index="1" disallow="pedestrian moped bicycle" speed="30.56" length="447.00" width="3.50" shape="451.50,654.75 898.50,654.75"/>
        <lane id="itx_itm_2" index="2" disallow="pedestrian moped bicycle" speed="30.56" length="447.00" width="3.50" shape="451.50,658.25 898.50,658.25"/>
    </edge>
    <edge id="ob_ib" from="ob" to="ib" priority="4" type="main">
        <lane id="ob_ib_0" index="0" allow="pedestrian" speed="13.89" length="111.50" width="2.00" shape="707.50,1.50 707.50,113.00"/>
        <lane id="ob_ib_1" index="1" disallow="pedestrian" speed="13.89" length="111.50" width="3.25" shape="704.88,1.50 704.88,113.00"/>
        <lane id="ob_ib_2" index="2" disallow="pedestrian" speed="13.89" length="111.50" width="3.25" shape="701.62,1.50 701.62,113.00"/>
    </edge>
    <edge id="ob_obm" from="ob" to="obm" priority="6" type="ramp" shape="700.00,0.00 732.08,0.00 734.71,0.04 737.34,0.17 739.96,0.39 742.58,0.69 745.18,1.08 747.77,1.55 779.69,7.94 782.61,8.58 785.50,9.33 788.36,10.18 791.19,11.14 793.98,12.21 796.72,13.38 799.42,14.65 853.26,41.23 855.81,42.44 858.40,43.55 861.03,44.57 863.70,45.50 866.39,46.33 869.12,47.07 871.87,47.71 874.64,48.26 877.42,48.70 880.22,49.05 883.03,49.30 885.85,49.45 888.67,49.50 900.00,49.50">
        <lane id="ob_obm_0" index="0" disallow="pedestrian moped bicycle" speed="16.67" length="197.88" width="3.50" shape="710.00,-1.75 732.08,-1.75 734.77,-1.71 737.46,-1.58 740.13,-1.35 742.81,-1.04 745.47,-0.65 748.10,-0.17 780.04,6.22 783.02,6.88 785.97,7.64 788.89,8.51 791.78,9.49 794.64,10.59 797.44,11.78 800.18,13.07 854.03,39.66 856.53,40.84 859.06,41.93 861.63,42.93 864.25,43.84 866.88,44.65 869.55,45.37 872.24,46.00 874.95,46.54 877.67,46.97 880.41,47.31 883.15,47.55 885.91,47.70 888.69,47.75 898.50,47.75"/>
    </edge>
    <edge id="oba_otd" from="oba" to="otd" priority="10" type="motorway_curve" shape="1100.00,60.00 1105.96,60.06 1111.93,60.24 1117.88,60.53 1123.84,60.95 1129.78,61.48 1135.71,62.13 1141.62,62.90 1147.52,63.79 1153.40,64.79 1159.26,65.91 1165.09,67.15 1170.90,68.50 1176.68,69.97 1182.44,71.55 1188.16,73.24 1193.84,75.05 1199.49,76.98 1205.09,79.01 1210.66,81.15 1216.18,83.41 1221.66,85.77 1227.09,88.25 1232.46,90.83 1237.79,93.52 1243.06,96.31 1248.27,99.20 1253.43,102.20 1258.53,105.30 1263.56,108.51 1268.53,111.81 1273.43,115.21 1278.26,118.71 1283.02,122.30 1287.71,125.98 1292.33,129.76 1296.87,133.63 1301.33,137.59 1305.71,141.64 1310.01,145.77 1314.23,149.99 1318.36,154.29 1322.41,158.67 1326.37,163.13 1330.24,167.67 1334.02,172.29 1337.70,176.98 1341.29,181.74 1344.79,186.57 1348.19,191.47 1351.49,196.44 1354.70,201.47 1357.80,206.57 1360.80,211.73 1363.69,216.94 1366.48,222.21 1369.17,227.54 1371.75,232.91 1374.23,238.34 1376.59,243.82 1378.85,249.34 1380.99,254.91 1383.02,260.51 1384.95,266.16 1386.76,271.84 1388.45,277.56 1390.03,283.32 1391.50,289.10 1392.85,294.91 1394.09,300.74 1395.21,306.60 1396.21,312.48 1397.10,318.38 1397.87,324.29 1398.52,330.22 1399.05,336.16 1399.47,342.12 1399.76,348.07 1399.94,354.04 1400.00,360.00 1399.94,365.96 1399.76,371.93 1399.47,377.88 1399.05,383.84 1398.52,389.78 1397.87,395.71 1397.10,401.62 1396.21,407.52 1395.21,413.40 1394.09,419.26 1392.85,425.09 1391.50,430.90 1390.03,436.68 1388.45,442.44 1386.76,448.16 1384.95,453.84 1383.02,459.49 1380.99,465.09 1378.85,470.66 1376.59,476.18 1374.23,481.66 1371.75,487.09 1369.17,492.46 1366.48,497.79 1363.69,503.06 1360.80,508.27 1357.80,513.43 1354.70,518.53 1351.49,523.56 1348.19,528.53 1344.79,533.43 1341.29,538.26 1337.70,543.02 1334.02,547.71 1330.24,552.33 1326.37,556.87 1322.41,561.33 1318.36,565.71 1314.23,570.01 1310.01,574.23 1305.71,578.36 1301.33,582.41 1296.87,586.37 1292.33,590.24 1287.71,594.02 1283.02,597.70 1278.26,601.29 1273.43,604.79 1268.53,608.19 1263.56,611.49 1258.53,614.70 1253.43,617.80 1248.27,620.80 1243.06,623.69 1237.79,626.48 1232.46,629.17 1227.09,631.75 1221.66,634.23 1216.18,636.59 1210.66,638.85 1205.09,640.99 1199.49,643.02 1193.84,644.95 1188.16,646.76 1182.44,648.45 1176.68,650.03 1170.90,651.50 1165.09,652.85 1159.26,654.09 1153.40,655.21 1147.52,656.21 1141.62,657.10 1135.71,657.87 1129.78,658.52 1123.84,659.05 1117.88,659.47 1111.93,659.76 1105.96,659.94 1100.00,660.00 1030.00,660.00">
        <lane id="oba_otd_0" index="0" disallow="pedestrian moped bicycle" speed="27.78" length="1010.94" width="3.50" shape="1109.05,51.40 1112.27,51.50 1118.40,51.79 1124.54,52.23 1130.65,52.77 1136.75,53.44 1142.84,54.23 1148.91,55.15 1154.95,56.18 1160.99,57.33 1166.99,58.61 1172.97,60.00 1178.92,61.51 1184.84,63.13 1190.73,64.87 1196.58,66.74 1202.40,68.73 1208.15,70.81 1213.89,73.02 1219.57,75.34 1225.21,77.77 1230.80,80.33 1236.33,82.98 1241.81,85.75 1247.23,88.62 1252.59,91.59 1257.90,94.68 1263.16,97.87 1268.33,101.18 1273.44,104.57 1278.49,108.07 1283.46,111.67 1288.36,115.36 1293.18,119.15 1297.94,123.04 1302.61,127.03 1307.21,131.11 1311.71,135.27 1316.13,139.52 1320.48,143.87 1324.73,148.29 1328.89,152.79 1332.97,157.39 1336.96,162.06 1340.85,166.82 1344.64,171.64 1348.33,176.54 1351.93,181.51 1355.43,186.56 1358.82,191.67 1362.13,196.84 1365.32,202.10 1368.41,207.41 1371.38,212.77 1374.25,218.19 1377.02,223.67 1379.67,229.20 1382.23,234.79 1384.66,240.43 1386.98,246.11 1389.19,251.85 1391.27,257.60 1393.26,263.42 1395.13,269.27 1396.87,275.16 1398.49,281.08 1400.00,287.03 1401.39,293.01 1402.67,299.01 1403.82,305.05 1404.85,311.09 1405.77,317.16 1406.56,323.25 1407.23,329.35 1407.77,335.46 1408.21,341.60 1408.50,347.73 1408.69,353.86 1408.75,360.00 1408.69,366.14 1408.50,372.27 1408.21,378.40 1407.77,384.54 1407.23,390.65 1406.56,396.75 1405.77,402.84 1404.85,408.91 1403.82,414.95 1402.67,420.99 1401.39,426.99 1400.00,432.97 1398.49,438.92 1396.87,444.84 1395.13,450.73 1393.26,456.58 1391.27,462.40 1389.19,468.15 1386.98,473.89 1384.66,479.57 1382.23,485.21 1379.67,490.80 1377.02,496.33 1374.25,501.81 1371.38,507.23 1368.41,512.59 1365.32,517.90 1362.13,523.16 1358.82,528.33 1355.43,533.44 1351.93,538.49 1348.33,543.46 1344.64,548.36 1340.85,553.18 1336.96,557.94 1332.97,562.61 1328.89,567.21 1324.73,571.71 1320.48,576.13 1316.13,580.48 1311.71,584.73 1307.21,588.89 1302.61,592.97 1297.94,596.96 1293.18,600.85 1288.36,604.64 1283.46,608.33 1278.49,611.93 1273.44,615.43 1268.33,618.82 1263.16,622.13 1257.90,625.32 1252.59,628.41 1247.23,631.38 1241.81,634.25 1236.33,637.02 1230.80,639.67 1225.21,642.23 1219.57,644.66 1213.89,646.98 1208.15,649.19 1202.40,651.27 1196.58,653.26 1190.73,655.13 1184.84,656.87 1178.92,658.49 1172.97,660.00 1166.99,661.39 1160.99,662.67 1154.95,663.82 1148.91,664.85 1142.84,665.77 1136.75,666.56 1130.65,667.23 1124.54,667.77 1118.40,668.21 1112.27,668.50 1106.14,668.69 1100.04,668.75 1039.00,668.75"/>
        <lane id="oba_otd_1" index="1" disallow="pedestrian moped bicycle" speed="27.78" length="1010.94" width="3.50" shape="1109.01,54.90 1112.14,54.99 1118.19,55.29 1124.26,55.72 1130.30,56.26 1136.34,56.92 1142.35,57.70 1148.35,58.61 1154.33,59.62 1160.30,60.76 1166.23,62.03 1172.14,63.40 1178.02,64.89 1183.88,66.50 1189.70,68.22 1195.49,70.06 1201.23,72.03 1206.93,74.09 1212.60,76.27 1218.21,78.57 1223.79,80.97 1229.32,83.50 1234.78,86.12 1240.20,88.86 1245.56,91.69 1250.86,94.63 1256.11,97.69 1261.31,100.84 1266.42,104.11 1271.48,107.47 1276.47,110.93 1281.38,114.49 1286.22,118.14 1290.99,121.88 1295.70,125.73 1300.32,129.67 1304.86,133.70 1309.31,137.82 1313.68,142.02 1317.98,146.32 1322.18,150.69 1326.30,155.14 1330.33,159.68 1334.27,164.30 1338.12,169.01 1341.86,173.78 1345.51,178.62 1349.07,183.53 1352.53,188.52 1355.89,193.58 1359.16,198.69 1362.31,203.89 1365.37,209.14 1368.31,214.44 1371.14,219.80 1373.88,225.22 1376.50,230.68 1379.03,236.21 1381.43,241.79 1383.73,247.40 1385.91,253.07 1387.97,258.77 1389.94,264.51 1391.78,270.30 1393.50,276.12 1395.11,281.98 1396.60,287.86 1397.97,293.77 1399.24,299.70 1400.38,305.67 1401.39,311.65 1402.30,317.65 1403.08,323.66 1403.74,329.70 1404.28,335.74 1404.71,341.81 1405.01,347.86 1405.19,353.93 1405.25,360.00 1405.19,366.07 1405.01,372.14 1404.71,378.19 1404.28,384.26 1403.74,390.30 1403.08,396.34 1402.30,402.35 1401.39,408.35 1400.38,414.33 1399.24,420.30 1397.97,426.23 1396.60,432.14 1395.11,438.02 1393.50,443.88 1391.78,449.70 1389.94,455.49 1387.97,461.23 1385.91,466.93 1383.73,472.60 1381.43,478.21 1379.03,483.79 1376.50,489.32 1373.88,494.78 1371.14,500.20 1368.31,505.56 1365.37,510.86 1362.31,516.11 1359.16,521.31 1355.89,526.42 1352.53,531.48 1349.07,536.47 1345.51,541.38 1341.86,546.22 1338.12,550.99 1334.27,555.70 1330.33,560.32 1326.30,564.86 1322.18,569.31 1317.98,573.68 1313.68,577.98 1309.31,582.18 1304.86,586.30 1300.32,590.33 1295.70,594.27 1290.99,598.12 1286.22,601.86 1281.38,605.51 1276.47,609.07 1271.48,612.53 1266.42,615.89 1261.31,619.16 1256.11,622.31 1250.86,625.37 1245.56,628.31 1240.20,631.14 1234.78,633.88 1229.32,636.50 1223.79,639.03 1218.21,641.43 1212.60,643.73 1206.93,645.91 1201.23,647.97 1195.49,649.94 1189.70,651.78 1183.88,653.50 1178.02,655.11 1172.14,656.60 1166.23,657.97 1160.30,659.24 1154.33,660.38 1148.35,661.39 1142.35,662.30 1136.34,663.08 1130.30,663.74 1124.26,664.28 1118.19,664.71 1112.14,665.01 1106.07,665.19 1100.03,665.25 1039.00,665.25"/>
        <lane id="oba_otd_2" index="2" disallow="pedestrian moped bicycle" speed="27.78" length="1010.94" width="3.50" shape="1108.98,58.40 1112.00,58.49 1117.98,58.78 1123.98,59.21 1129.95,59.74 1135.92,60.39 1141.86,61.17 1147.80,62.06 1153.71,63.07 1159.61,64.19 1165.47,65.44 1171.31,66.80 1177.13,68.28 1182.92,69.87 1188.67,71.57 1194.39,73.39 1200.07,75.33 1205.70,77.37 1211.31,79.52 1216.86,81.80 1222.37,84.17 1227.83,86.67 1233.23,89.26 1238.59,91.97 1243.89,94.77 1249.13,97.68 1254.32,100.70 1259.46,103.81 1264.51,107.04 1269.51,110.36 1274.44,113.78 1279.30,117.30 1284.09,120.91 1288.80,124.61 1293.45,128.42 1298.02,132.31 1302.51,136.29 1306.91,140.37 1311.23,144.52 1315.48,148.77 1319.63,153.09 1323.71,157.49 1327.69,161.98 1331.58,166.55 1335.39,171.20 1339.09,175.91 1342.70,180.70 1346.22,185.56 1349.64,190.49 1352.96,195.49 1356.19,200.54 1359.30,205.68 1362.32,210.87 1365.23,216.11 1368.03,221.41 1370.74,226.77 1373.33,232.17 1375.83,237.63 1378.20,243.14 1380.48,248.69 1382.63,254.30 1384.67,259.93 1386.61,265.61 1388.43,271.33 1390.13,277.08 1391.72,282.87 1393.20,288.69 1394.56,294.53 1395.81,300.39 1396.93,306.29 1397.94,312.20 1398.83,318.14 1399.61,324.08 1400.26,330.05 1400.79,336.02 1401.22,342.02 1401.51,348.00 1401.69,354.00 1401.75,360.00 1401.69,366.00 1401.51,372.00 1401.22,377.98 1400.79,383.98 1400.26,389.95 1399.61,395.92 1398.83,401.86 1397.94,407.80 1396.93,413.71 1395.81,419.61 1394.56,425.47 1393.20,431.31 1391.72,437.13 1390.13,442.92 1388.43,448.67 1386.61,454.39 1384.67,460.07 1382.63,465.70 1380.48,471.31 1378.20,476.86 1375.83,482.37 1373.33,487.83 1370.74,493.23 1368.03,498.59 1365.23,503.89 1362.32,509.13 1359.30,514.32 1356.19,519.46 1352.96,524.51 1349.64,529.51 1346.22,534.44 1342.70,539.30 1339.09,544.09 1335.39,548.80 1331.58,553.45 1327.69,558.02 1323.71,562.51 1319.63,566.91 1315.48,571.23 1311.23,575.48 1306.91,579.63 1302.51,583.71 1298.02,587.69 1293.45,591.58 1288.80,595.39 1284.09,599.09 1279.30,602.70 1274.44,606.22 1269.51,609.64 1264.51,612.96 1259.46,616.19 1254.32,619.30 1249.13,622.32 1243.89,625.23 1238.59,628.03 1233.23,630.74 1227.83,633.33 1222.37,635.83 1216.86,638.20 1211.31,640.48 1205.70,642.63 1200.07,644.67 1194.39,646.61 1188.67,648.43 1182.92,650.13 1177.13,651.72 1171.31,653.20 1165.47,654.56 1159.61,655.81 1153.71,656.93 1147.80,657.94 1141.86,658.83 1135.92,659.61 1129.95,660.26 1123.98,660.79 1117.98,661.22 1112.00,661.51 1106.00,661.69 1100.01,661.75 1039.00,661.75"/>
    </edge>
    <edge id="obd_obx" from="obd" to="obx" priority="10" type="motorway">
        <lane id="obd_obx_0" index="0" disallow="pedestrian moped bicycle" speed="30.56" length="69.50" width="3.50" shape="379.00,47.75 448.50,47.75"/>
        <lane id="obd_obx_1" index="1" disallow="pedestrian moped bicycle" speed="30.56" length="69.50" width="3.50" shape="379.00,51.25 448.50,51.25"/>
        <lane id="obd_obx_2" index="2" disallow="pedestrian moped bicycle" speed="30.56" length="69.50" width="3.50" shape="379.00,54.75 448.50,54.75"/>
        <lane id="obd_obx_3" index="3" disallow="pedestrian moped bicycle" speed="30.56" length="69.50" width="3.50" shape="379.00,58.25 448.50,58.25"/>
    </edge>
    <edge id="obm_oba" from="obm" to="oba" priority="10" type="motorway">
        <lane id="obm_oba_0" index="0" disallow="pedestrian moped bicycle" speed="30.56" length="189.53" width="3.50" acceleration="1" shape="901.50,47.75 1091.03,47.75"/>
        <lane id="obm_oba_1" index="1" disallow="pedestrian moped bicycle" speed="30.56" length="189.53" width="3.50" shape="901.50,51.25 1091.03,51.25"/>
        <lane id="obm_oba_2" index="2" disallow="pedestrian moped bicycle" speed="30.56" length="189.53" width="3.50" shape="901.50,54.75 1091.03,54.75"/>
        <lane id="obm_oba_3" index="3" disallow="pedestrian moped bicycle" speed="30.56" length="189.53" width="3.50" shape="901.50,58.25 1091.03,58.25"/>
    </edge>
    <edge id="obx_ob" from="obx" to="ob" priority="6" type="ramp" shape="450.00,49.50 511.33,49.50 514.15,49.45 516.97,49.30 519.78,49.05 522.58,48.70 525.36,48.26 528.13,47.71 530.88,47.07 533.61,46.33 536.30,45.50 538.97,44.57 541.60,43.55 544.19,42.44 546.74,41.23 600.58,14.65 603.28,13.38 606.02,12.21 608.81,11.14 611.64,10.18 614.50,9.33 617.39,8.58 620.31,7.94 652.23,1.55 654.82,1.08 657.42,0.69 660.04,0.39 662.66,0.17 665.29,0.04 667.92,0.00 700.00,0.00">
        <lane id="obx_ob_0" index="0" disallow="pedestrian moped bicycle" speed="16.67" length="247.88" width="3.50" shape="451.50,47.75 511.33,47.75 514.09,47.70 516.85,47.55 519.59,47.31 522.33,46.97 525.05,46.54 527.76,46.00 530.45,45.37 533.12,44.65 535.75,43.84 538.37,42.93 540.94,41.93 543.47,40.84 545.98,39.65 599.81,13.08 602.56,11.78 605.36,10.59 608.22,9.49 611.11,8.51 614.03,7.64 616.98,6.88 619.95,6.23 651.89,-0.17 654.53,-0.65 657.19,-1.04 659.87,-1.35 662.54,-1.58 665.23,-1.71 667.91,-1.75 690.00,-1.75"/>
    </edge>
    <edge id="obx_obm" from="obx" to="obm" priority="10" type="motorway">
        <lane id="obx_obm_0" index="0" disallow="pedestrian moped bicycle" speed="30.56" length="447.00" width="3.50" shape="451.50,51.25 898.50,51.25"/>
        <lane id="obx_obm_1" index="1" disallow="pedestrian moped bicycle" speed="30.56" length="447.00" width="3.50" shape="451.50,54.75 898.50,54.75"/>
        <lane id="obx_obm_2" index="2" disallow="pedestrian moped bicycle" speed="30.56" length="447.00" width="3.50" shape="451.50,58.25 898.50,58.25"/>
    </edge>
    <edge id="ot_it" from="ot" to="it" priority="4" type="main">
        <lane id="ot_it_0" index="0" allow="pedestrian" speed="13.89" length="111.50" width="2.00" shape="692.50,718.50 692.50,607.00"/>
        <lane id="ot_it_1" index="1" disallow="pedestrian" speed="13.89" length="111.50" width="3.25" shape="695.12,718.50 695.12,607.00"/>
        <lane id="ot_it_2" index="2" disallow="pedestrian" speed="13.89" length="111.50" width="3.25" shape="698.38,718.50 698.38,607.00"/>
    </edge>
    <edge id="ot_otm" from="ot" to="otm" priority="6" type="ramp" shape="700.00,720.00 667.92,720.00 665.29,719.96 662.66,719.83 660.04,719.61 657.42,719.31 654.82,718.92 652.23,718.45 620.31,712.06 617.39,711.42 614.50,710.67 611.64,709.82 608.81,708.86 606.02,707.79 603.28,706.62 600.58,705.35 546.74,678.77 544.19,677.56 541.60,676.45 538.97,675.43 536.30,674.50 533.61,673.67 530.88,672.93 528.13,672.29 525.36,671.74 522.58,671.30 519.78,670.95 516.97,670.70 514.15,670.55 511.33,670.50 500.00,670.50">
        <lane id="ot_otm_0" index="0" disallow="pedestrian moped bicycle" speed="16.67" length="197.88" width="3.50" shape="690.00,721.75 667.92,721.75 665.23,721.71 662.54,721.58 659.87,721.35 657.19,721.04 654.53,720.65 651.90,720.17 619.96,713.78 616.98,713.12 614.03,712.36 611.11,711.49 608.22,710.51 605.36,709.41 602.56,708.22 599.82,706.93 545.97,680.34 543.47,679.16 540.94,678.07 538.37,677.07 535.75,676.16 533.12,675.35 530.45,674.63 527.76,674.00 525.05,673.46 522.33,673.03 519.59,672.69 516.85,672.45 514.09,672.30 511.31,672.25 501.50,672.25"/>
    </edge>
    <edge id="ota_obd" from="ota" to="obd" priority="10" type="motorway_curve" shape="300.00,660.00 294.04,659.94 288.07,659.76 282.12,659.47 276.16,659.05 270.22,658.52 264.29,657.87 258.38,657.10 252.48,656.21 246.60,655.21 240.74,654.09 234.91,652.85 229.10,651.50 223.32,650.03 217.56,648.45 211.84,646.76 206.16,644.95 200.51,643.02 194.91,640.99 189.34,638.85 183.82,636.59 178.34,634.23 172.91,631.75 167.54,629.17 162.21,626.48 156.94,623.69 151.73,620.80 146.57,617.80 141.47,614.70 136.44,611.49 131.47,608.19 126.57,604.79 121.74,601.29 116.98,597.70 112.29,594.02 107.67,590.24 103.13,586.37 98.67,582.41 94.29,578.36 89.99,574.23 85.77,570.01 81.64,565.71 77.59,561.33 73.63,556.87 69.76,552.33 65.98,547.71 62.30,543.02 58.71,538.26 55.21,533.43 51.81,528.53 48.51,523.56 45.30,518.53 42.20,513.43 39.20,508.27 36.31,503.06 33.52,497.79 30.83,492.46 28.25,487.09 25.77,481.66 23.41,476.18 21.15,470.66 19.01,465.09 16.98,459.49 15.05,453.84 13.24,448.16 11.55,442.44 9.97,436.68 8.50,430.90 7.15,425.09 5.91,419.26 4.79,413.40 3.79,407.52 2.90,401.62 2.13,395.71 1.48,389.78 0.95,383.84 0.53,377.88 0.24,371.93 0.06,365.96 0.00,360.00 0.06,354.04 0.24,348.07 0.53,342.12 0.95,336.16 1.48,330.22 2.13,324.29 2.90,318.38 3.79,312.48 4.79,306.60 5.91,300.74 7.15,294.91 8.50,289.10 9.97,283.32 11.55,277.56 13.24,271.84 15.05,266.16 16.98,260.51 19.01,254.91 21.15,249.34 23.41,243.82 25.77,238.34 28.25,232.91 30.83,227.54 33.52,222.21 36.31,216.94 39.20,211.73 42.20,206.57 45.30,201.47 48.51,196.44 51.81,191.47 55.21,186.57 58.71,181.74 62.30,176.98 65.98,172.29 69.76,167.67 73.63,163.13 77.59,158.67 81.64,154.29 85.77,149.99 89.99,145.77 94.29,141.64 98.67,137.59 103.13,133.63 107.67,129.76 112.29,125.98 116.98,122.30 121.74,118.71 126.57,115.21 131.47,111.81 136.44,108.51 141.47,105.30 146.57,102.20 151.73,99.20 156.94,96.31 162.21,93.52 167.54,90.83 172.91,88.25 178.34,85.77 183.82,83.41 189.34,81.15 194.91,79.01 200.51,76.98 206.16,75.05 211.84,73.24 217.56,71.55 223.32,69.97 229.10,68.50 234.91,67.15 240.74,65.91 246.60,64.79 252.48,63.79 258.38,62.90 264.29,62.13 270.22,61.48 276.16,60.95 282.12,60.53 288.07,60.24 294.04,60.06 300.00,60.00 370.00,60.00">
        <lane id="ota_obd_0" index="0" disallow="pedestrian moped bicycle" speed="27.78" length="1010.94" width="3.50" shape="290.95,668.60 287.73,668.50 281.60,668.21 275.46,667.77 269.35,667.23 263.25,666.56 257.16,665.77 251.09,664.85 245.05,663.82 239.01,662.67 233.01,661.39 227.03,660.00 221.08,658.49 215.16,656.87 209.27,655.13 203.42,653.26 197.60,651.27 191.85,649.19 186.11,646.98 180.43,644.66 174.79,642.23 169.20,639.67 163.67,637.02 158.19,634.25 152.77,631.38 147.41,628.41 142.10,625.32 136.84,622.13 131.67,618.82 126.56,615.43 121.51,611.93 116.54,608.33 111.64,604.64 106.82,600.85 102.06,596.96 97.39,592.97 92.79,588.89 88.29,584.73 83.87,580.48 79.52,576.13 75.27,571.71 71.11,567.21 67.03,562.61 63.04,557.94 59.15,553.18 55.36,548.36 51.67,543.46 48.07,538.49 44.57,533.44 41.18,528.33 37.87,523.16 34.68,517.90 31.59,512.59 28.62,507.23 25.75,501.81 22.98,496.33 20.33,490.80 17.77,485.21 15.34,479.57 13.02,473.89 10.81,468.15 8.73,462.40 6.74,456.58 4.87,450.73 3.13,444.84 1.51,438.92 -0.00,432.97 -1.39,426.99 -2.67,420.99 -3.82,414.95 -4.85,408.91 -5.77,402.84 -6.56,396.75 -7.23,390.65 -7.77,384.54 -8.21,378.40 -8.50,372.27 -8.69,366.14 -8.75,360.00 -8.69,353.86 -8.50,347.73 -8.21,341.60 -7.77,335.46 -7.23,329.35 -6.56,323.25 -5.77,317.16 -4.85,311.09 -3.82,305.05 -2.67,299.01 -1.39,293.01 -0.00,287.03 1.51,281.08 3.13,275.16 4.87,269.27 6.74,263.42 8.73,257.60 10.81,251.85 13.02,246.11 15.34,240.43 17.77,234.79 20.33,229.20 22.98,223.67 25.75,218.19 28.62,212.77 31.59,207.41 34.68,202.10 37.87,196.84 41.18,191.67 44.57,186.56 48.07,181.51 51.67,176.54 55.36,171.64 59.15,166.82 63.04,162.06 67.03,157.39 71.11,152.79 75.27,148.29 79.52,143.87 83.87,139.52 88.29,135.27 92.79,131.11 97.39,127.03 102.06,123.04 106.82,119.15 111.64,115.36 116.54,111.67 121.51,108.07 126.56,104.57 131.67,101.18 136.84,97.87 142.10,94.68 147.41,91.59 152.77,88.62 158.19,85.75 163.67,82.98 169.20,80.33 174.79,77.77 180.43,75.34 186.11,73.02 191.85,70.81 197.60,68.73 203.42,66.74 209.27,64.87 215.16,63.13 221.08,61.51 227.03,60.00 233.01,58.61 239.01,57.33 245.05,56.18 251.09,55.15 257.16,54.23 263.25,53.44 269.35,52.77 275.46,52.23 281.60,51.79 287.73,51.50 293.86,51.31 299.96,51.25 361.00,51.25"/>
        <lane id="ota_obd_1" index="1" disallow="pedestrian moped bicycle" speed="27.78" length="1010.94" width="3.50" shape="290.99,665.10 287.86,665.01 281.81,664.71 275.74,664.28 269.70,663.74 263.66,663.08 257.65,662.30 251.65,661.39 245.67,660.38 239.70,659.24 233.77,657.97 227.86,656.60 221.98,655.11 216.12,653.50 210.30,651.78 204.51,649.94 198.77,647.97 193.07,645.91 187.40,643.73 181.79,641.43 176.21,639.03 170.68,636.50 165.22,633.88 159.80,631.14 154.44,628.31 149.14,625.37 143.89,622.31 138.69,619.16 133.58,615.89 128.52,612.53 123.53,609.07 118.62,605.51 113.78,601.86 109.01,598.12 104.30,594.27 99.68,590.33 95.14,586.30 90.69,582.18 86.32,577.98 82.02,573.68 77.82,569.31 73.70,564.86 69.67,560.32 65.73,555.70 61.88,550.99 58.14,546.22 54.49,541.38 50.93,536.47 47.47,531.48 44.11,526.42 40.84,521.31 37.69,516.11 34.63,510.86 31.69,505.56 28.86,500.20 26.12,494.78 23.50,489.32 20.97,483.79 18.57,478.21 16.27,472.60 14.09,466.93 12.03,461.23 10.06,455.49 8.22,449.70 6.50,443.88 4.89,438.02 3.40,432.14 2.03,426.23 0.76,420.30 -0.38,414.33 -1.39,408.35 -2.30,402.35 -3.08,396.34 -3.74,390.30 -4.28,384.26 -4.71,378.19 -5.01,372.14 -5.19,366.07 -5.25,360.00 -5.19,353.93 -5.01,347.86 -4.71,341.81 -4.28,335.74 -3.74,329.70 -3.08,323.66 -2.30,317.65 -1.39,311.65 -0.38,305.67 0.76,299.70 2.03,293.77 3.40,287.86 4.89,281.98 6.50,276.12 8.22,270.30 10.06,264.51 12.03,258.77 14.09,253.07 16.27,247.40 18.57,241.79 20.97,236.21 23.50,230.68 26.12,225.22 28.86,219.80 31.69,214.44 34.63,209.14 37.69,203.89 40.84,198.69 44.11,193.58 47.47,188.52 50.93,183.53 54.49,178.62 58.14,173.78 61.88,169.01 65.73,164.30 69.67,159.68 73.70,155.14 77.82,150.69 82.02,146.32 86.32,142.02 90.69,137.82 95.14,133.70 99.68,129.67 104.30,125.73 109.01,121.88 113.78,118.14 118.62,114.49 123.53,110.93 128.52,107.47 133.58,104.11 138.69,100.84 143.89,97.69 149.14,94.63 154.44,91.69 159.80,88.86 165.22,86.12 170.68,83.50 176.21,80.97 181.79,78.57 187.40,76.27 193.07,74.09 198.77,72.03 204.51,70.06 210.30,68.22 216.12,66.50 221.98,64.89 227.86,63.40 233.77,62.03 239.70,60.76 245.67,59.62 251.65,58.61 257.65,57.70 263.66,56.92 269.70,56.26 275.74,55.72 281.81,55.29 287.86,54.99 293.93,54.81 299.97,54.75 361.00,54.75"/>
        <lane id="ota_obd_2" index="2" disallow="pedestrian moped bicycle" speed="27.78" length="1010.94" width="3.50" shape="291.02,661.60 288.00,661.51 282.02,661.22 276.02,660.79 270.05,660.26 264.08,659.61 258.14,658.83 252.20,657.94 246.29,656.93 240.39,655.81 234.53,654.56 228.69,653.20 222.87,651.72 217.08,650.13 211.33,648.43 205.61,646.61 199.93,644.67 194.30,642.63 188.69,640.48 183.14,638.20 177.63,635.83 172.17,633.33 166.77,630.74 161.41,628.03 156.11,625.23 150.87,622.32 145.68,619.30 140.54,616.19 135.49,612.96 130.49,609.64 125.56,606.22 120.70,602.70 115.91,599.09 111.20,595.39 106.55,591.58 101.98,587.69 97.49,583.71 93.09,579.63 88.77,575.48 84.52,571.23 80.37,566.91 76.29,562.51 72.31,558.02 68.42,553.45 64.61,548.80 60.91,544.09 57.30,539.30 53.78,534.44 50.36,529.51 47.04,524.51 43.81,519.46 40.70,514.32 37.68,509.13 34.77,503.89 31.97,498.59 29.26,493.23 26.67,487.83 24.17,482.37 21.80,476.86 19.52,471.31 17.37,465.70 15.33,460.07 13.39,454.39 11.57,448.67 9.87,442.92 8.28,437.13 6.80,431.31 5.44,425.47 4.19,419.61 3.07,413.71 2.06,407.80 1.17,401.86 0.39,395.92 -0.26,389.95 -0.79,383.98 -1.22,377.98 -1.51,372.00 -1.69,366.00 -1.75,360.00 -1.69,354.00 -1.51,348.00 -1.22,342.02 -0.79,336.02 -0.26,330.05 0.39,324.08 1.17,318.14 2.06,312.20 3.07,306.29 4.19,300.39 5.44,294.53 6.80,288.69 8.28,282.87 9.87,277.08 11.57,271.33 13.39,265.61 15.33,259.93 17.37,254.30 19.52,248.69 21.80,243.14 24.17,237.63 26.67,232.17 29.26,226.77 31.97,221.41 34.77,216.11 37.68,210.87 40.70,205.68 43.81,200.54 47.04,195.49 50.36,190.49 53.78,185.56 57.30,180.70 60.91,175.91 64.61,171.20 68.42,166.55 72.31,161.98 76.29,157.49 80.37,153.09 84.52,148.77 88.77,144.52 93.09,140.37 97.49,136.29 101.98,132.31 106.55,128.42 111.20,124.61 115.91,120.91 120.70,117.30 125.56,113.78 130.49,110.36 135.49,107.04 140.54,103.81 145.68,100.70 150.87,97.68 156.11,94.77 161.41,91.97 166.77,89.26 172.17,86.67 177.63,84.17 183.14,81.80 188.69,79.52 194.30,77.37 199.93,75.33 205.61,73.39 211.33,71.57 217.08,69.87 222.87,68.28 228.69,66.80 234.53,65.44 240.39,64.19 246.29,63.07 252.20,62.06 258.14,61.17 264.08,60.39 270.05,59.74 276.02,59.21 282.02,58.78 288.00,58.49 294.00,58.31 299.99,58.25 361.00,58.25"/>
    </edge>
    <edge id="otd_otx" from="otd" to="otx" priority="10" type="motorway">
        <lane id="otd_otx_0" index="0" disallow="pedestrian moped bicycle" speed="30.56" length="69.50" width="3.50" shape="1021.00,672.25 951.50,672.25"/>
        <lane id="otd_otx_1" index="1" disallow="pedestrian moped bicycle" speed="30.56" length="69.50" width="3.50" shape="1021.00,668.75 951.50,668.75"/>
        <lane id="otd_otx_2" index="2" disallow="pedestrian moped bicycle" speed="30.56" length="69.50" width="3.50" shape="1021.00,665.25 951.50,665.25"/>
        <lane id="otd_otx_3" index="3" disallow="pedestrian moped bicycle" speed="30.56" length="69.50" width="3.50" shape="1021.00,661.75 951.50,661.75"/>
    </edge>
    <edge id="otm_ota" from="otm" to="ota" priority="10" type="motorway">
        <lane id="otm_ota_0" index="0" disallow="pedestrian moped bicycle" speed="30.56" length="189.53" width="3.50" acceleration="1" shape="498.50,672.25 308.97,672.25"/>
        <lane id="otm_ota_1" index="1" disallow="pedestrian moped bicycle" speed="30.56" length="189.53" width="3.50" shape="498.50,668.75 308.97,668.75"/>
        <lane id="otm_ota_2" index="2" disallow="pedestrian moped bicycle" speed="30.56" length="189.53" width="3.50" shape="498.50,665.25 308.97,665.25"/>
        <lane id="otm_ota_3" index="3" disallow="pedestrian moped bicycle" speed="30.56" length="189.53" width="3.50" shape="498.50,661.75 308.97,661.75"/>
    </edge>
    <edge id="otx_ot" from="otx" to="ot" priority="6" type="ramp" shape="950.00,670.50 888.67,670.50 885.85,670.55 883.03,670.70 880.22,670.95 877.42,671.30 874.64,671.74 871.87,672.29 869.12,672.93 866.39,673.67 863.70,674.50 861.03,675.43 858.40,676.45 855.81,677.56 853.26,678.77 799.42,705.35 796.72,706.62 793.98,707.79 791.19,708.86 788.36,709.82 785.50,710.67 782.61,711.42 779.69,712.06 747.77,718.45 745.18,718.92 742.58,719.31 739.96,719.61 737.34,719.83 734.71,719.96 732.08,720.00 700.00,720.00">
        <lane id="otx_ot_0" index="0" disallow="pedestrian moped bicycle" speed="16.67" length="247.88" width="3.50" shape="948.50,672.25 888.67,672.25 885.91,672.30 883.15,672.45 880.41,672.69 877.67,673.03 874.95,673.46 872.24,674.00 869.55,674.63 866.88,675.35 864.25,676.16 861.63,677.07 859.06,678.07 856.53,679.16 854.02,680.35 800.19,706.92 797.44,708.22 794.64,709.41 791.78,710.51 788.89,711.49 785.97,712.36 783.02,713.12 780.05,713.77 748.11,720.17 745.47,720.65 742.81,721.04 740.13,721.35 737.46,721.58 734.77,721.71 732.09,721.75 710.00,721.75"/>
    </edge>
    <edge id="otx_otm" from="otx" to="otm" priority="10" type="motorway">
        <lane id="otx_otm_0" index="0" disallow="pedestrian moped bicycle" speed="30.56" length="447.00" width="3.50" shape="948.50,668.75 501.50,668.75"/>
        <lane id="otx_otm_1" index="1" disallow="pedestrian moped bicycle" speed="30.56" length="447.00" width="3.50" shape="948.50,665.25 501.50,665.25"/>
        <lane id="otx_otm_2" index="2" disallow="pedestrian moped bicycle" speed="30.56" length="447.00" width="3.50" shape="948.50,661.75 501.50,661.75"/>
    </edge>
    <edge id="wc_cc" from="wc" to="cc" priority="3" type="street">
        <lane id="wc_cc_0" index="0" allow="pedestrian" speed="13.89" length="222.25" width="2.00" shape="462.25,355.75 684.50,355.75"/>
        <lane id="wc_cc_1" index="1" disallow="pedestrian" speed="13.89" length="222.25" width="3.25" shape="462.25,358.38 684.50,358.38"/>
    </edge>
    <edge id="wc_wn" from="wc" to="wn" priority="3" type="street">
        <lane id="wc_wn_0" index="0" allow="pedestrian" speed="13.89" length="132.50" width="2.00" shape="454.25,372.25 454.25,504.75"/>
        <lane id="wc_wn_1" index="1" disallow="pedestrian" speed="13.89" length="132.50" width="3.25" shape="451.62,372.25 451.62,504.75"/>
    </edge>
    <edge id="wc_ws" from="wc" to="ws" priority="3" type="street">
        <lane id="wc_ws_0" index="0" allow="pedestrian" speed="13.89" length="132.50" width="2.00" shape="445.75,347.75 445.75,215.25"/>
        <lane id="wc_ws_1" index="1" disallow="pedestrian" speed="13.89" length="132.50" width="3.25" shape="448.38,347.75 448.38,215.25"/>
    </edge>
    <edge id="wn_cn" from="wn" to="cn" priority="3" type="street">
        <lane id="wn_cn_0" index="0" allow="pedestrian" speed="13.89" length="229.25" width="2.00" shape="455.25,505.75 684.50,505.75"/>
        <lane id="wn_cn_1" index="1" disallow="pedestrian" speed="13.89" length="229.25" width="3.25" shape="455.25,508.38 684.50,508.38"/>
    </edge>
    <edge id="wn_wc" from="wn" to="wc" priority="3" type="street">
        <lane id="wn_wc_0" index="0" allow="pedestrian" speed="13.89" length="132.50" width="2.00" shape="445.75,504.75 445.75,372.25"/>
        <lane id="wn_wc_1" index="1" disallow="pedestrian" speed="13.89" length="132.50" width="3.25" shape="448.38,504.75 448.38,372.25"/>
    </edge>
    <edge id="ws_cs" from="ws" to="cs" priority="3" type="street">
        <lane id="ws_cs_0" index="0" allow="pedestrian" speed="13.89" length="229.25" width="2.00" shape="455.25,205.75 684.50,205.75"/>
        <lane id="ws_cs_1" index="1" disallow="pedestrian" speed="13.89" length="229.25" width="3.25" shape="455.25,208.38 684.50,208.38"/>
    </edge>
    <edge id="ws_wc" from="ws" to="wc" priority="3" type="street">
        <lane id="ws_wc_0" index="0" allow="pedestrian" speed="13.89" length="132.50" width="2.00" shape="454.25,215.25 454.25,347.75"/>
        <lane id="ws_wc_1" index="1" disallow="pedestrian" speed="13.89" length="132.50" width="3.25" shape="451.62,215.25 451.62,347.75"/>
    </edge>

    <tlLogic id="cc" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrrrrr"/>
        <phase duration="37" state="rrrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="ib" type="static" programID="0" offset="0">
        <phase duration="36" state="gGGrrrGGgrGrG"/>
        <phase duration="5"  state="gGGrrrGGgrrrr"/>
        <phase duration="4"  state="yyyrrryyyrrrr"/>
        <phase duration="36" state="rrrgGgrrrGrGr"/>
        <phase duration="5"  state="rrrgGgrrrrrrr"/>
        <phase duration="4"  state="rrryyyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="it" type="static" programID="0" offset="0">
        <phase duration="36" state="GGggGGrrrrGrG"/>
        <phase duration="5"  state="GGggGGrrrrrrr"/>
        <phase duration="4"  state="yyyyyyrrrrrrr"/>
        <phase duration="36" state="rrrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrrrgGgrrrr"/>
        <phase duration="4"  state="rrrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="ob" type="static" programID="0" offset="0">
        <phase duration="41" state="Grrrr"/>
        <phase duration="4"  state="yrrrr"/>
        <phase duration="36" state="rGggG"/>
        <phase duration="5"  state="rGggr"/>
        <phase duration="4"  state="ryyyr"/>
    </tlLogic>
    <tlLogic id="ot" type="static" programID="0" offset="0">
        <phase duration="36" state="GggrG"/>
        <phase duration="5"  state="Gggrr"/>
        <phase duration="4"  state="yyyrr"/>
        <phase duration="41" state="rrrGr"/>
        <phase duration="4"  state="rrryr"/>
    </tlLogic>

    <junction id="cc" type="traffic_light" x="700.00" y="360.00" incLanes="cn_cc_0 cn_cc_1 cn_cc_2 ec_cc_0 ec_cc_1 cs_cc_0 cs_cc_1 cs_cc_2 wc_cc_0 wc_cc_1 :cc_w1_0 :cc_w2_0 :cc_w3_0 :cc_w0_0" intLanes=":cc_14_0 :cc_1_0 :cc_1_1 :cc_15_0 :cc_16_0 :cc_5_0 :cc_17_0 :cc_18_0 :cc_8_0 :cc_8_1 :cc_19_0 :cc_20_0 :cc_12_0 :cc_21_0 :cc_c0_0 :cc_c1_0 :cc_c2_0 :cc_c3_0" shape="691.50,372.25 708.50,372.25 708.85,369.48 709.28,368.36 709.88,367.41 710.66,366.63 711.61,366.03 712.73,365.60 714.03,365.34 715.50,365.25 715.50,354.75 712.73,354.40 711.61,353.97 710.66,353.37 709.88,352.59 709.28,351.64 708.85,350.52 708.59,349.22 708.50,347.75 691.50,347.75 691.15,350.52 690.72,351.64 690.12,352.59 689.34,353.37 688.39,353.97 687.27,354.40 685.97,354.66 684.50,354.75 684.50,365.25 687.27,365.60 688.39,366.03 689.34,366.63 690.12,367.41 690.72,368.36 691.15,369.48 691.41,370.78" radius="7.00">
        <request index="0"  response="100100000000000000" foes="100100010000100000" cont="1"/>
        <request index="1"  response="010110100000000000" foes="010111110001100000" cont="0"/>
        <request index="2"  response="010110000001000000" foes="010111110001100000" cont="0"/>
        <request index="3"  response="001110001111000000" foes="001111001111100000" cont="1"/>
        <request index="4"  response="001100001100000000" foes="001100001100000000" cont="1"/>
        <request index="5"  response="101000011100001111" foes="101010011100001111" cont="0"/>
        <request index="6"  response="011001011100001110" foes="011001011100001110" cont="1"/>
        <request index="7"  response="011000000000000000" foes="011001000000001000" cont="1"/>
        <request index="8"  response="010100000001010000" foes="010111000001111000" cont="0"/>
        <request index="9"  response="010110000001000000" foes="010111000001111000" cont="0"/>
        <request index="10" response="110010000001000111" foes="110011000001100111" cont="1"/>
        <request index="11" response="110000000000000110" foes="110000000000000110" cont="1"/>
        <request index="12" response="101000011110001110" foes="101000011111001110" cont="0"/>
        <request index="13" response="100100011100101110" foes="100100011100101110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010001100011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001000011111000" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000111111000110" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011110000100001" cont="0"/>
    </junction>
    <junction id="cn" type="priority" x="700.00" y="510.00" incLanes="it_cn_0 it_cn_1 it_cn_2 en_cn_0 en_cn_1 cc_cn_0 cc_cn_1 cc_cn_2 wn_cn_0 wn_cn_1 :cn_w1_0 :cn_w2_0 :cn_w3_0 :cn_w0_0" intLanes=":cn_14_0 :cn_1_0 :cn_1_1 :cn_15_0 :cn_4_0 :cn_5_0 :cn_6_0 :cn_16_0 :cn_8_0 :cn_8_1 :cn_17_0 :cn_11_0 :cn_12_0 :cn_13_0 :cn_c0_0 :cn_c1_0 :cn_c2_0 :cn_c3_0" shape="691.50,522.25 708.50,522.25 708.85,519.48 709.28,518.36 709.88,517.41 710.66,516.63 711.61,516.03 712.73,515.60 714.03,515.34 715.50,515.25 715.50,504.75 712.73,504.40 711.61,503.97 710.66,503.37 709.88,502.59 709.28,501.64 708.85,500.52 708.59,499.22 708.50,497.75 691.50,497.75 691.15,500.52 690.72,501.64 690.12,502.59 689.34,503.37 688.39,503.97 687.27,504.40 685.97,504.66 684.50,504.75 684.50,515.25 687.27,515.60 688.39,516.03 689.34,516.63 690.12,517.41 690.72,518.36 691.15,519.48 691.41,520.78" radius="7.00">
        <request index="0"  response="100000000000000000" foes="100100010000100000" cont="1"/>
        <request index="1"  response="000000000000000000" foes="010111110001100000" cont="0"/>
        <request index="2"  response="000000000000000000" foes="010111110001100000" cont="0"/>
        <request index="3"  response="001000001110000000" foes="001111001111100000" cont="1"/>
        <request index="4"  response="000100001100000000" foes="001100001100000000" cont="0"/>
        <request index="5"  response="000000011100001111" foes="101010011100001111" cont="0"/>
        <request index="6"  response="010001011100001110" foes="011001011100001110" cont="0"/>
        <request index="7"  response="001000000000000000" foes="011001000000001000" cont="1"/>
        <request index="8"  response="000000000000000000" foes="010111000001111000" cont="0"/>
        <request index="9"  response="000000000000000000" foes="010111000001111000" cont="0"/>
        <request index="10" response="100000000000000111" foes="110011000001100111" cont="1"/>
        <request index="11" response="010000000000000110" foes="110000000000000110" cont="0"/>
        <request index="12" response="000000011110001110" foes="101000011111001110" cont="0"/>
        <request index="13" response="000100011100101110" foes="100100011100101110" cont="0"/>
        <request index="14" response="000000001100001111" foes="000010001100011111" cont="0"/>
        <request index="15" response="000001000001110000" foes="000001000011111000" cont="0"/>
        <request index="16" response="000000011110000110" foes="000000111111000110" cont="0"/>
        <request index="17" response="000011100000100000" foes="000011110000100001" cont="0"/>
    </junction>
    <junction id="cs" type="priority" x="700.00" y="210.00" incLanes="cc_cs_0 cc_cs_1 cc_cs_2 es_cs_0 es_cs_1 ib_cs_0 ib_cs_1 ib_cs_2 ws_cs_0 ws_cs_1 :cs_w1_0 :cs_w2_0 :cs_w3_0 :cs_w0_0" intLanes=":cs_14_0 :cs_1_0 :cs_1_1 :cs_15_0 :cs_4_0 :cs_5_0 :cs_6_0 :cs_16_0 :cs_8_0 :cs_8_1 :cs_17_0 :cs_11_0 :cs_12_0 :cs_13_0 :cs_c0_0 :cs_c1_0 :cs_c2_0 :cs_c3_0" shape="691.50,222.25 708.50,222.25 708.85,219.48 709.28,218.36 709.88,217.41 710.66,216.63 711.61,216.03 712.73,215.60 714.03,215.34 715.50,215.25 715.50,204.75 712.73,204.40 711.61,203.97 710.66,203.37 709.88,202.59 709.28,201.64 708.85,200.52 708.59,199.22 708.50,197.75 691.50,197.75 691.15,200.52 690.72,201.64 690.12,202.59 689.34,203.37 688.39,203.97 687.27,204.40 685.97,204.66 684.50,204.75 684.50,215.25 687.27,215.60 688.39,216.03 689.34,216.63 690.12,217.41 690.72,218.36 691.15,219.48 691.41,220.78" radius="7.00">
        <request index="0"  response="100000000000000000" foes="100100010000100000" cont="1"/>
        <request index="1"  response="000000000000000000" foes="010111110001100000" cont="0"/>
        <request index="2"  response="000000000000000000" foes="010111110001100000" cont="0"/>
        <request index="3"  response="001000001110000000" foes="001111001111100000" cont="1"/>
        <request index="4"  response="000100001100000000" foes="001100001100000000" cont="0"/>
        <request index="5"  response="000000011100001111" foes="101010011100001111" cont="0"/>
        <request index="6"  response="010001011100001110" foes="011001011100001110" cont="0"/>
        <request index="7"  response="001000000000000000" foes="011001000000001000" cont="1"/>
        <request index="8"  response="000000000000000000" foes="010111000001111000" cont="0"/>
        <request index="9"  response="000000000000000000" foes="010111000001111000" cont="0"/>
        <request index="10" response="100000000000000111" foes="110011000001100111" cont="1"/>
        <request index="11" response="010000000000000110" foes="110000000000000110" cont="0"/>
        <request index="12" response="000000011110001110" foes="101000011111001110" cont="0"/>
        <request index="13" response="000100011100101110" foes="100100011100101110" cont="0"/>
        <request index="14" response="000000001100001111" foes="000010001100011111" cont="0"/>
        <request index="15" response="000001000001110000" foes="000001000011111000" cont="0"/>
        <request index="16" response="000000011110000110" foes="000000111111000110" cont="0"/>
        <request index="17" response="000011100000100000" foes="000011110000100001" cont="0"/>
    </junction>
    <junction id="ec" type="priority" x="950.00" y="360.00" incLanes="en_ec_0 en_ec_1 es_ec_0 es_ec_1 cc_ec_0 cc_ec_1 :ec_w1_0 :ec_w2_0 :ec_w0_0" intLanes=":ec_6_0 :ec_1_0 :ec_2_0 :ec_7_0 :ec_4_0 :ec_5_0 :ec_c0_0 :ec_c1_0 :ec_c2_0" shape="944.75,372.25 955.25,372.25 955.25,347.75 944.75,347.75 944.40,350.52 943.97,351.64 943.37,352.59 942.59,353.37 941.64,353.97 940.52,354.40 939.22,354.66 937.75,354.75 937.75,365.25 940.52,365.60 941.64,366.03 942.59,366.63 943.37,367.41 943.97,368.36 944.40,369.48 944.66,370.78" radius="7.00">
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
    <junction id="en" type="priority" x="950.00" y="510.00" incLanes="ec_en_0 ec_en_1 cn_en_0 cn_en_1 :en_w1_0" intLanes=":en_0_0 :en_1_0 :en_c0_0" shape="955.25,504.75 944.75,504.75 944.75,515.25 946.95,515.12 948.90,514.73 950.58,514.08 952.01,513.18 953.18,512.01 954.08,510.58 954.73,508.90 955.12,506.95" radius="7.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="es" type="priority" x="950.00" y="210.00" incLanes="ec_es_0 ec_es_1 cs_es_0 cs_es_1 :es_w1_0" intLanes=":es_0_0 :es_1_0 :es_c0_0" shape="944.75,215.25 955.25,215.25 955.12,213.05 954.73,211.10 954.08,209.42 953.18,207.99 952.01,206.82 950.58,205.92 948.90,205.27 946.95,204.88 944.75,204.75" radius="7.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="ib" type="traffic_light" x="700.00" y="120.00" incLanes="cs_ib_0 cs_ib_1 cs_ib_2 ibx_ib_0 ob_ib_0 ob_ib_1 ob_ib_2 :ib_w1_0 :ib_w2_0 :ib_w3_0 :ib_w0_0" intLanes=":ib_9_0 :ib_1_0 :ib_1_1 :ib_10_0 :ib_4_0 :ib_11_0 :ib_6_0 :ib_6_1 :ib_12_0 :ib_c0_0 :ib_c1_0 :ib_c2_0 :ib_c3_0" shape="691.50,130.50 708.50,130.50 708.85,127.73 709.28,126.61 709.88,125.66 710.66,124.88 711.61,124.28 712.73,123.85 714.03,123.59 715.50,123.50 715.50,120.00 712.73,119.65 711.61,119.22 710.66,118.62 709.88,117.84 709.28,116.89 708.85,115.77 708.59,114.47 708.50,113.00 691.50,113.00 691.15,115.77 690.72,116.89 690.12,117.84 689.34,118.62 688.39,119.22 687.27,119.65 685.97,119.91 684.50,120.00 684.50,123.50 687.27,123.85 688.39,124.28 689.34,124.88 690.12,125.66 690.72,126.61 691.15,127.73 691.41,129.03" radius="7.00">
        <request index="0"  response="1001000010000" foes="1001100010000" cont="1"/>
        <request index="1"  response="0101000110000" foes="0101100110000" cont="0"/>
        <request index="2"  response="0101000110000" foes="0101100110000" cont="0"/>
        <request index="3"  response="0011000000000" foes="0011011000000" cont="1"/>
        <request index="4"  response="1010100000001" foes="1010111000111" cont="0"/>
        <request index="5"  response="0110100000000" foes="0110111000110" cont="1"/>
        <request index="6"  response="0101000111000" foes="0101000111000" cont="0"/>
        <request index="7"  response="0101000111000" foes="0101000111000" cont="0"/>
        <request index="8"  response="1100000110111" foes="1100000110111" cont="1"/>
        <request index="9"  response="0000000000000" foes="0000011001111" cont="0"/>
        <request index="10" response="0000000000000" foes="0000000111000" cont="0"/>
        <request index="11" response="0000000000000" foes="0000111100110" cont="0"/>
        <request index="12" response="0000000000000" foes="0000100010001" cont="0"/>
    </junction>
    <junction id="iba" type="priority" x="300.00" y="60.00" incLanes="ibm_iba_0 ibm_iba_1 ibm_iba_2 ibm_iba_3" intLanes=":iba_0_0 :iba_0_1 :iba_0_2" shape="309.02,74.00 309.02,60.00 290.97,60.15 291.07,70.65 293.79,70.70 295.97,70.97 297.76,71.40 299.31,71.94 300.79,72.51 302.34,73.07 304.13,73.55 306.30,73.88" radius="9.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="ibd" type="priority" x="1030.00" y="60.00" incLanes="ita_ibd_0 ita_ibd_1 ita_ibd_2" intLanes=":ibd_0_0 :ibd_0_1 :ibd_0_2 :ibd_0_3" shape="1039.00,70.50 1039.00,60.00 1021.00,60.00 1021.00,74.00 1023.73,73.88 1025.91,73.56 1027.70,73.09 1029.26,72.54 1030.74,71.96 1032.30,71.41 1034.09,70.94 1036.27,70.62" radius="9.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="ibm" type="priority" x="500.00" y="60.00" incLanes="ibx_ibm_0 ibx_ibm_1 ibx_ibm_2 ib_ibm_0" intLanes=":ibm_0_0 :ibm_0_1 :ibm_0_2 :ibm_3_0" shape="501.50,74.00 501.50,60.00 498.50,60.00 498.50,74.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="ibx" type="priority" x="950.00" y="60.00" incLanes="ibd_ibx_0 ibd_ibx_1 ibd_ibx_2 ibd_ibx_3" intLanes=":ibx_0_0 :ibx_1_0 :ibx_1_1 :ibx_1_2" shape="951.50,74.00 951.50,60.00 948.50,60.00 948.50,74.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="it" type="traffic_light" x="700.00" y="600.00" incLanes="ot_it_0 ot_it_1 ot_it_2 cn_it_0 cn_it_1 cn_it_2 itx_it_0 :it_w1_0 :it_w2_0 :it_w3_0 :it_w0_0" intLanes=":it_0_0 :it_0_1 :it_9_0 :it_10_0 :it_4_0 :it_4_1 :it_11_0 :it_7_0 :it_12_0 :it_c0_0 :it_c1_0 :it_c2_0 :it_c3_0" shape="691.50,607.00 708.50,607.00 708.85,604.23 709.28,603.11 709.88,602.16 710.66,601.38 711.61,600.78 712.73,600.35 714.03,600.09 715.50,600.00 715.50,596.50 712.73,596.15 711.61,595.72 710.66,595.12 709.88,594.34 709.28,593.39 708.85,592.27 708.59,590.97 708.50,589.50 691.50,589.50 691.15,592.27 690.72,593.39 690.12,594.34 689.34,595.12 688.39,595.72 687.27,596.15 685.97,596.41 684.50,596.50 684.50,600.00 687.27,600.35 688.39,600.78 689.34,601.38 690.12,602.16 690.72,603.11 691.15,604.23 691.41,605.53" radius="7.00">
        <request index="0"  response="0101111000000" foes="0101111000000" cont="0"/>
        <request index="1"  response="0101111000000" foes="0101111000000" cont="0"/>
        <request index="2"  response="0011110111000" foes="0011110111000" cont="1"/>
        <request index="3"  response="0110010000000" foes="0110010000100" cont="1"/>
        <request index="4"  response="0101110000000" foes="0101110000100" cont="0"/>
        <request index="5"  response="0101110000000" foes="0101110000100" cont="0"/>
        <request index="6"  response="1100000000000" foes="1100000000011" cont="1"/>
        <request index="7"  response="1010000001100" foes="1010000111111" cont="0"/>
        <request index="8"  response="1001000000100" foes="1001000110111" cont="1"/>
        <request index="9"  response="0000000000000" foes="0000100110111" cont="0"/>
        <request index="10" response="0000000000000" foes="0000010001100" cont="0"/>
        <request index="11" response="0000000000000" foes="0000001111011" cont="0"/>
        <request index="12" response="0000000000000" foes="0000111000000" cont="0"/>
    </junction>
    <junction id="ita" type="priority" x="1100.00" y="660.00" incLanes="itm_ita_0 itm_ita_1 itm_ita_2 itm_ita_3" intLanes=":ita_0_0 :ita_0_1 :ita_0_2" shape="1109.03,659.85 1108.93,649.35 1106.21,649.30 1104.03,649.03 1102.24,648.60 1100.69,648.06 1099.21,647.49 1097.66,646.93 1095.87,646.45 1093.70,646.12 1090.98,646.00 1090.98,660.00" radius="9.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="itd" type="priority" x="370.00" y="660.00" incLanes="iba_itd_0 iba_itd_1 iba_itd_2" intLanes=":itd_0_0 :itd_0_1 :itd_0_2 :itd_0_3" shape="379.00,660.00 379.00,646.00 376.27,646.12 374.09,646.44 372.30,646.91 370.74,647.46 369.26,648.04 367.70,648.59 365.91,649.06 363.73,649.38 361.00,649.50 361.00,660.00" radius="9.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="itm" type="priority" x="900.00" y="660.00" incLanes="itx_itm_0 itx_itm_1 itx_itm_2 it_itm_0" intLanes=":itm_0_0 :itm_0_1 :itm_0_2 :itm_3_0" shape="901.50,660.00 901.50,646.00 898.50,646.00 898.50,660.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="itx" type="priority" x="450.00" y="660.00" incLanes="itd_itx_0 itd_itx_1 itd_itx_2 itd_itx_3" intLanes=":itx_0_0 :itx_1_0 :itx_1_1 :itx_1_2" shape="451.50,660.00 451.50,646.00 448.50,646.00 448.50,660.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="ob" type="traffic_light" x="700.00" y="0.00" incLanes="ib_ob_0 ib_ob_1 ib_ob_2 obx_ob_0 :ob_w1_0" intLanes=":ob_0_0 :ob_1_0 :ob_2_0 :ob_2_1 :ob_c0_0" shape="691.50,1.50 708.50,1.50 708.57,0.91 708.67,0.67 708.80,0.46 708.96,0.30 709.17,0.17 709.41,0.07 709.69,0.02 710.00,-0.00 710.00,-3.50 690.00,-3.50 690.00,-0.00 690.59,0.07 690.83,0.17 691.04,0.30 691.20,0.46 691.33,0.67 691.43,0.91 691.48,1.19" radius="1.50">
        <request index="0" response="11110" foes="11110" cont="0"/>
        <request index="1" response="00000" foes="00001" cont="0"/>
        <request index="2" response="10000" foes="10001" cont="0"/>
        <request index="3" response="10000" foes="10001" cont="0"/>
        <request index="4" response="00000" foes="01101" cont="0"/>
    </junction>
    <junction id="oba" type="priority" x="1100.00" y="60.00" incLanes="obm_oba_0 obm_oba_1 obm_oba_2 obm_oba_3" intLanes=":oba_0_0 :oba_0_1 :oba_0_2" shape="1108.96,60.15 1109.07,49.65 1106.33,49.45 1104.14,49.08 1102.35,48.58 1100.79,48.01 1099.31,47.43 1097.75,46.88 1095.96,46.43 1093.77,46.12 1091.03,46.00 1091.03,60.00" radius="9.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="obd" type="priority" x="370.00" y="60.00" incLanes="ota_obd_0 ota_obd_1 ota_obd_2" intLanes=":obd_0_0 :obd_0_1 :obd_0_2 :obd_0_3" shape="379.00,60.00 379.00,46.00 376.27,46.12 374.09,46.44 372.30,46.91 370.74,47.46 369.26,48.04 367.70,48.59 365.91,49.06 363.73,49.38 361.00,49.50 361.00,60.00" radius="9.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="obm" type="priority" x="900.00" y="60.00" incLanes="obx_obm_0 obx_obm_1 obx_obm_2 ob_obm_0" intLanes=":obm_0_0 :obm_0_1 :obm_0_2 :obm_3_0" shape="901.50,60.00 901.50,46.00 898.50,46.00 898.50,60.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="obx" type="priority" x="450.00" y="60.00" incLanes="obd_obx_0 obd_obx_1 obd_obx_2 obd_obx_3" intLanes=":obx_0_0 :obx_1_0 :obx_1_1 :obx_1_2" shape="451.50,60.00 451.50,46.00 448.50,46.00 448.50,60.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="ot" type="traffic_light" x="700.00" y="720.00" incLanes="otx_ot_0 it_ot_0 it_ot_1 it_ot_2 :ot_w1_0" intLanes=":ot_0_0 :ot_1_0 :ot_1_1 :ot_3_0 :ot_c0_0" shape="710.00,723.50 710.00,720.00 709.41,719.93 709.17,719.83 708.96,719.70 708.80,719.54 708.67,719.33 708.57,719.09 708.52,718.81 708.50,718.50 691.50,718.50 691.43,719.09 691.33,719.33 691.20,719.54 691.04,719.70 690.83,719.83 690.59,719.93 690.31,719.98 690.00,720.00 690.00,723.50" radius="1.50">
        <request index="0" response="00000" foes="01000" cont="0"/>
        <request index="1" response="10000" foes="11000" cont="0"/>
        <request index="2" response="10000" foes="11000" cont="0"/>
        <request index="3" response="10111" foes="10111" cont="0"/>
        <request index="4" response="00000" foes="01110" cont="0"/>
    </junction>
    <junction id="ota" type="priority" x="300.00" y="660.00" incLanes="otm_ota_0 otm_ota_1 otm_ota_2 otm_ota_3" intLanes=":ota_0_0 :ota_0_1 :ota_0_2" shape="308.97,674.00 308.97,660.00 291.04,659.85 290.93,670.35 293.67,670.55 295.86,670.92 297.65,671.42 299.21,671.99 300.69,672.57 302.25,673.12 304.04,673.57 306.23,673.88" radius="9.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="otd" type="priority" x="1030.00" y="660.00" incLanes="oba_otd_0 oba_otd_1 oba_otd_2" intLanes=":otd_0_0 :otd_0_1 :otd_0_2 :otd_0_3" shape="1039.00,670.50 1039.00,660.00 1021.00,660.00 1021.00,674.00 1023.73,673.88 1025.91,673.56 1027.70,673.09 1029.26,672.54 1030.74,671.96 1032.30,671.41 1034.09,670.94 1036.27,670.62" radius="9.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="otm" type="priority" x="500.00" y="660.00" incLanes="otx_otm_0 otx_otm_1 otx_otm_2 ot_otm_0" intLanes=":otm_0_0 :otm_0_1 :otm_0_2 :otm_3_0" shape="501.50,674.00 501.50,660.00 498.50,660.00 498.50,674.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="otx" type="priority" x="950.00" y="660.00" incLanes="otd_otx_0 otd_otx_1 otd_otx_2 otd_otx_3" intLanes=":otx_0_0 :otx_1_0 :otx_1_1 :otx_1_2" shape="951.50,674.00 951.50,660.00 948.50,660.00 948.50,674.00" radius="1.50">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wc" type="priority" x="450.00" y="360.00" incLanes="wn_wc_0 wn_wc_1 cc_wc_0 cc_wc_1 ws_wc_0 ws_wc_1 :wc_w1_0 :wc_w2_0 :wc_w0_0" intLanes=":wc_0_0 :wc_6_0 :wc_2_0 :wc_3_0 :wc_7_0 :wc_5_0 :wc_c0_0 :wc_c1_0 :wc_c2_0" shape="444.75,372.25 455.25,372.25 455.60,369.48 456.03,368.36 456.63,367.41 457.41,366.63 458.36,366.03 459.48,365.60 460.78,365.34 462.25,365.25 462.25,354.75 459.48,354.40 458.36,353.97 457.41,353.37 456.63,352.59 456.03,351.64 455.60,350.52 455.34,349.22 455.25,347.75 444.75,347.75" radius="7.00">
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
    <junction id="wn" type="priority" x="450.00" y="510.00" incLanes="cn_wn_0 cn_wn_1 wc_wn_0 wc_wn_1 :wn_w1_0" intLanes=":wn_0_0 :wn_1_0 :wn_c0_0" shape="455.25,515.25 455.25,504.75 444.75,504.75 444.88,506.95 445.27,508.90 445.92,510.58 446.82,512.01 447.99,513.18 449.42,514.08 451.10,514.73 453.05,515.12" radius="7.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="ws" type="priority" x="450.00" y="210.00" incLanes="wc_ws_0 wc_ws_1 cs_ws_0 cs_ws_1 :ws_w1_0" intLanes=":ws_0_0 :ws_1_0 :ws_c0_0" shape="444.75,215.25 455.25,215.25 455.25,204.75 453.05,204.88 451.10,205.27 449.42,205.92 447.99,206.82 446.82,207.99 445.92,209.42 445.27,211.10 444.88,213.05" radius="7.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>

    <junction id=":cc_14_0" type="internal" x="688.50" y="362.20" incLanes=":cc_0_0" intLanes=":cc_5_0 :cc_10_0 :cc_c0_0 :cc_c3_0"/>
    <junction id=":cc_15_0" type="internal" x="699.11" y="368.06" incLanes=":cc_3_0 cs_cc_1 cs_cc_2" intLanes=":cc_5_0 :cc_6_0 :cc_7_0 :cc_8_0 :cc_8_1 :cc_12_0 :cc_13_0 :cc_c0_0 :cc_c1_0"/>
    <junction id=":cc_16_0" type="internal" x="705.45" y="368.25" incLanes=":cc_4_0" intLanes=":cc_8_0 :cc_8_1 :cc_13_0 :cc_c0_0 :cc_c1_0"/>
    <junction id=":cc_17_0" type="internal" x="709.18" y="360.89" incLanes=":cc_6_0 wc_cc_1" intLanes=":cc_1_0 :cc_1_1 :cc_3_0 :cc_8_0 :cc_8_1 :cc_10_0 :cc_11_0 :cc_12_0 :cc_c1_0 :cc_c2_0"/>
    <junction id=":cc_18_0" type="internal" x="711.50" y="357.80" incLanes=":cc_7_0" intLanes=":cc_3_0 :cc_12_0 :cc_c1_0 :cc_c2_0"/>
    <junction id=":cc_19_0" type="internal" x="700.89" y="351.94" incLanes=":cc_10_0 cn_cc_1 cn_cc_2" intLanes=":cc_0_0 :cc_1_0 :cc_1_1 :cc_5_0 :cc_6_0 :cc_12_0 :cc_13_0 :cc_c2_0 :cc_c3_0"/>
    <junction id=":cc_20_0" type="internal" x="694.55" y="351.75" incLanes=":cc_11_0" intLanes=":cc_1_0 :cc_1_1 :cc_6_0 :cc_c2_0 :cc_c3_0"/>
    <junction id=":cc_21_0" type="internal" x="690.82" y="359.11" incLanes=":cc_13_0 ec_cc_1" intLanes=":cc_1_0 :cc_1_1 :cc_3_0 :cc_4_0 :cc_5_0 :cc_8_0 :cc_8_1 :cc_10_0 :cc_c0_0 :cc_c3_0"/>
    <junction id=":cn_14_0" type="internal" x="688.50" y="512.20" incLanes=":cn_0_0" intLanes=":cn_5_0 :cn_10_0 :cn_c0_0 :cn_c3_0"/>
    <junction id=":cn_15_0" type="internal" x="699.11" y="518.06" incLanes=":cn_3_0 cc_cn_1 cc_cn_2" intLanes=":cn_5_0 :cn_6_0 :cn_7_0 :cn_8_0 :cn_8_1 :cn_12_0 :cn_13_0 :cn_c0_0 :cn_c1_0"/>
    <junction id=":cn_16_0" type="internal" x="711.50" y="507.80" incLanes=":cn_7_0" intLanes=":cn_3_0 :cn_12_0 :cn_c1_0 :cn_c2_0"/>
    <junction id=":cn_17_0" type="internal" x="700.89" y="501.94" incLanes=":cn_10_0 it_cn_1 it_cn_2" intLanes=":cn_0_0 :cn_1_0 :cn_1_1 :cn_5_0 :cn_6_0 :cn_12_0 :cn_13_0 :cn_c2_0 :cn_c3_0"/>
    <junction id=":cs_14_0" type="internal" x="688.50" y="212.20" incLanes=":cs_0_0" intLanes=":cs_5_0 :cs_10_0 :cs_c0_0 :cs_c3_0"/>
    <junction id=":cs_15_0" type="internal" x="699.11" y="218.06" incLanes=":cs_3_0 ib_cs_1 ib_cs_2" intLanes=":cs_5_0 :cs_6_0 :cs_7_0 :cs_8_0 :cs_8_1 :cs_12_0 :cs_13_0 :cs_c0_0 :cs_c1_0"/>
    <junction id=":cs_16_0" type="internal" x="711.50" y="207.80" incLanes=":cs_7_0" intLanes=":cs_3_0 :cs_12_0 :cs_c1_0 :cs_c2_0"/>
    <junction id=":cs_17_0" type="internal" x="700.89" y="201.94" incLanes=":cs_10_0 cc_cs_1 cc_cs_2" intLanes=":cs_0_0 :cs_1_0 :cs_1_1 :cs_5_0 :cs_6_0 :cs_12_0 :cs_13_0 :cs_c2_0 :cs_c3_0"/>
    <junction id=":ec_6_0" type="internal" x="941.75" y="362.20" incLanes=":ec_0_0" intLanes=":ec_3_0 :ec_c0_0 :ec_c2_0"/>
    <junction id=":ec_7_0" type="internal" x="950.89" y="352.89" incLanes=":ec_3_0 en_ec_1" intLanes=":ec_0_0 :ec_1_0 :ec_5_0 :ec_c1_0 :ec_c2_0"/>
    <junction id=":ib_9_0" type="internal" x="688.50" y="122.22" incLanes=":ib_0_0" intLanes=":ib_4_0 :ib_8_0 :ib_c0_0 :ib_c3_0"/>
    <junction id=":ib_10_0" type="internal" x="705.66" y="126.50" incLanes=":ib_3_0" intLanes=":ib_6_0 :ib_6_1 :ib_c0_0 :ib_c1_0"/>
    <junction id=":ib_11_0" type="internal" x="699.65" y="117.00" incLanes=":ib_5_0" intLanes=":ib_1_0 :ib_1_1 :ib_6_0 :ib_6_1 :ib_8_0 :ib_c1_0 :ib_c2_0"/>
    <junction id=":ib_12_0" type="internal" x="700.87" y="115.71" incLanes=":ib_8_0 cs_ib_1 cs_ib_2" intLanes=":ib_0_0 :ib_1_0 :ib_1_1 :ib_4_0 :ib_5_0 :ib_c2_0 :ib_c3_0"/>
    <junction id=":it_9_0" type="internal" x="699.13" y="604.29" incLanes=":it_2_0 cn_it_1 cn_it_2" intLanes=":it_3_0 :it_4_0 :it_4_1 :it_7_0 :it_8_0 :it_c0_0 :it_c1_0"/>
    <junction id=":it_10_0" type="internal" x="711.50" y="597.78" incLanes=":it_3_0" intLanes=":it_2_0 :it_7_0 :it_c1_0 :it_c2_0"/>
    <junction id=":it_11_0" type="internal" x="694.34" y="593.50" incLanes=":it_6_0" intLanes=":it_0_0 :it_0_1 :it_c2_0 :it_c3_0"/>
    <junction id=":it_12_0" type="internal" x="700.35" y="603.00" incLanes=":it_8_0" intLanes=":it_0_0 :it_0_1 :it_2_0 :it_4_0 :it_4_1 :it_c0_0 :it_c3_0"/>
    <junction id=":wc_6_0" type="internal" x="449.11" y="367.11" incLanes=":wc_1_0 ws_wc_1" intLanes=":wc_3_0 :wc_4_0 :wc_5_0 :wc_c0_0 :wc_c1_0"/>
    <junction id=":wc_7_0" type="internal" x="458.25" y="357.80" incLanes=":wc_4_0" intLanes=":wc_1_0 :wc_c1_0 :wc_c2_0"/>

    <connection from="cc_cn" to="cn_en" fromLane="1" toLane="1" via=":cn_7_0" dir="r" state="m"/>
    <connection from="cc_cn" to="cn_it" fromLane="1" toLane="1" via=":cn_8_0" dir="s" state="M"/>
    <connection from="cc_cn" to="cn_it" fromLane="2" toLane="2" via=":cn_8_1" dir="s" state="M"/>
    <connection from="cc_cn" to="cn_wn" fromLane="2" toLane="1" via=":cn_10_0" dir="l" state="m"/>
    <connection from="cc_cs" to="cs_ws" fromLane="1" toLane="1" via=":cs_0_0" dir="r" state="m"/>
    <connection from="cc_cs" to="cs_ib" fromLane="1" toLane="1" via=":cs_1_0" dir="s" state="M"/>
    <connection from="cc_cs" to="cs_ib" fromLane="2" toLane="2" via=":cs_1_1" dir="s" state="M"/>
    <connection from="cc_cs" to="cs_es" fromLane="2" toLane="1" via=":cs_3_0" dir="l" state="m"/>
    <connection from="cc_ec" to="ec_es" fromLane="1" toLane="1" via=":ec_4_0" dir="r" state="m"/>
    <connection from="cc_ec" to="ec_en" fromLane="1" toLane="1" via=":ec_5_0" dir="l" state="m"/>
    <connection from="cc_wc" to="wc_wn" fromLane="1" toLane="1" via=":wc_2_0" dir="r" state="m"/>
    <connection from="cc_wc" to="wc_ws" fromLane="1" toLane="1" via=":wc_3_0" dir="l" state="m"/>
    <connection from="cn_cc" to="cc_wc" fromLane="1" toLane="1" via=":cc_0_0" tl="cc" linkIndex="0" dir="r" state="o"/>
    <connection from="cn_cc" to="cc_cs" fromLane="1" toLane="1" via=":cc_1_0" tl="cc" linkIndex="1" dir="s" state="o"/>
    <connection from="cn_cc" to="cc_cs" fromLane="2" toLane="2" via=":cc_1_1" tl="cc" linkIndex="2" dir="s" state="o"/>
    <connection from="cn_cc" to="cc_ec" fromLane="2" toLane="1" via=":cc_3_0" tl="cc" linkIndex="3" dir="l" state="o"/>
    <connection from="cn_en" to="en_ec" fromLane="1" toLane="1" via=":en_1_0" dir="r" state="m"/>
    <connection from="cn_it" to="it_itm" fromLane="1" toLane="0" via=":it_3_0" tl="it" linkIndex="3" dir="r" state="o"/>
    <connection from="cn_it" to="it_ot" fromLane="1" toLane="1" via=":it_4_0" tl="it" linkIndex="4" dir="s" state="o"/>
    <connection from="cn_it" to="it_ot" fromLane="2" toLane="2" via=":it_4_1" tl="it" linkIndex="5" dir="s" state="o"/>
    <connection from="cn_wn" to="wn_wc" fromLane="1" toLane="1" via=":wn_0_0" dir="l" state="M"/>
    <connection from="cs_cc" to="cc_ec" fromLane="1" toLane="1" via=":cc_7_0" tl="cc" linkIndex="7" dir="r" state="o"/>
    <connection from="cs_cc" to="cc_cn" fromLane="1" toLane="1" via=":cc_8_0" tl="cc" linkIndex="8" dir="s" state="o"/>
    <connection from="cs_cc" to="cc_cn" fromLane="2" toLane="2" via=":cc_8_1" tl="cc" linkIndex="9" dir="s" state="o"/>
    <connection from="cs_cc" to="cc_wc" fromLane="2" toLane="1" via=":cc_10_0" tl="cc" linkIndex="10" dir="l" state="o"/>
    <connection from="cs_es" to="es_ec" fromLane="1" toLane="1" via=":es_1_0" dir="l" state="m"/>
    <connection from="cs_ib" to="ib_ibm" fromLane="1" toLane="0" via=":ib_0_0" tl="ib" linkIndex="0" dir="r" state="o"/>
    <connection from="cs_ib" to="ib_ob" fromLane="1" toLane="1" via=":ib_1_0" tl="ib" linkIndex="1" dir="s" state="o"/>
    <connection from="cs_ib" to="ib_ob" fromLane="2" toLane="2" via=":ib_1_1" tl="ib" linkIndex="2" dir="s" state="o"/>
    <connection from="cs_ws" to="ws_wc" fromLane="1" toLane="1" via=":ws_1_0" dir="r" state="m"/>
    <connection from="ec_cc" to="cc_cn" fromLane="1" toLane="1" via=":cc_4_0" tl="cc" linkIndex="4" dir="r" state="o"/>
    <connection from="ec_cc" to="cc_wc" fromLane="1" toLane="1" via=":cc_5_0" tl="cc" linkIndex="5" dir="s" state="o"/>
    <connection from="ec_cc" to="cc_cs" fromLane="1" toLane="2" via=":cc_6_0" tl="cc" linkIndex="6" dir="l" state="o"/>
    <connection from="ec_en" to="en_cn" fromLane="1" toLane="1" via=":en_0_0" dir="l" state="M"/>
    <connection from="ec_es" to="es_cs" fromLane="1" toLane="1" via=":es_0_0" dir="r" state="M"/>
    <connection from="en_cn" to="cn_it" fromLane="1" toLane="1" via=":cn_4_0" dir="r" state="m"/>
    <connection from="en_cn" to="cn_wn" fromLane="1" toLane="1" via=":cn_5_0" dir="s" state="m"/>
    <connection from="en_cn" to="cn_cc" fromLane="1" toLane="2" via=":cn_6_0" dir="l" state="m"/>
    <connection from="en_ec" to="ec_cc" fromLane="1" toLane="1" via=":ec_0_0" dir="r" state="m"/>
    <connection from="en_ec" to="ec_es" fromLane="1" toLane="1" via=":ec_1_0" dir="s" state="M"/>
    <connection from="es_cs" to="cs_cc" fromLane="1" toLane="1" via=":cs_4_0" dir="r" state="m"/>
    <connection from="es_cs" to="cs_ws" fromLane="1" toLane="1" via=":cs_5_0" dir="s" state="m"/>
    <connection from="es_cs" to="cs_ib" fromLane="1" toLane="2" via=":cs_6_0" dir="l" state="m"/>
    <connection from="es_ec" to="ec_en" fromLane="1" toLane="1" via=":ec_2_0" dir="s" state="M"/>
    <connection from="es_ec" to="ec_cc" fromLane="1" toLane="1" via=":ec_3_0" dir="l" state="m"/>
    <connection from="ib_cs" to="cs_es" fromLane="1" toLane="1" via=":cs_7_0" dir="r" state="m"/>
    <connection from="ib_cs" to="cs_cc" fromLane="1" toLane="1" via=":cs_8_0" dir="s" state="M"/>
    <connection from="ib_cs" to="cs_cc" fromLane="2" toLane="2" via=":cs_8_1" dir="s" state="M"/>
    <connection from="ib_cs" to="cs_ws" fromLane="2" toLane="1" via=":cs_10_0" dir="l" state="m"/>
    <connection from="ib_ibm" to="ibm_iba" fromLane="0" toLane="0" via=":ibm_3_0" dir="s" state="M"/>
    <connection from="ib_ob" to="ob_obm" fromLane="1" toLane="0" via=":ob_0_0" tl="ob" linkIndex="0" dir="l" state="o"/>
    <connection from="iba_itd" to="itd_itx" fromLane="0" toLane="0" via=":itd_0_0" dir="s" state="M"/>
    <connection from="iba_itd" to="itd_itx" fromLane="0" toLane="1" via=":itd_0_1" dir="s" state="M"/>
    <connection from="iba_itd" to="itd_itx" fromLane="1" toLane="2" via=":itd_0_2" dir="s" state="M"/>
    <connection from="iba_itd" to="itd_itx" fromLane="2" toLane="3" via=":itd_0_3" dir="s" state="M"/>
    <connection from="ibd_ibx" to="ibx_ib" fromLane="0" toLane="0" via=":ibx_0_0" dir="s" state="M"/>
    <connection from="ibd_ibx" to="ibx_ibm" fromLane="1" toLane="0" via=":ibx_1_0" dir="s" state="M"/>
    <connection from="ibd_ibx" to="ibx_ibm" fromLane="2" toLane="1" via=":ibx_1_1" dir="s" state="M"/>
    <connection from="ibd_ibx" to="ibx_ibm" fromLane="3" toLane="2" via=":ibx_1_2" dir="s" state="M"/>
    <connection from="ibm_iba" to="iba_itd" fromLane="1" toLane="0" via=":iba_0_0" dir="s" state="M"/>
    <connection from="ibm_iba" to="iba_itd" fromLane="2" toLane="1" via=":iba_0_1" dir="s" state="M"/>
    <connection from="ibm_iba" to="iba_itd" fromLane="3" toLane="2" via=":iba_0_2" dir="s" state="M"/>
    <connection from="ibx_ib" to="ib_cs" fromLane="0" toLane="1" via=":ib_3_0" tl="ib" linkIndex="3" dir="r" state="o"/>
    <connection from="ibx_ib" to="ib_ibm" fromLane="0" toLane="0" via=":ib_4_0" tl="ib" linkIndex="4" dir="s" state="o"/>
    <connection from="ibx_ib" to="ib_ob" fromLane="0" toLane="2" via=":ib_5_0" tl="ib" linkIndex="5" dir="l" state="o"/>
    <connection from="ibx_ibm" to="ibm_iba" fromLane="0" toLane="1" via=":ibm_0_0" dir="s" state="M"/>
    <connection from="ibx_ibm" to="ibm_iba" fromLane="1" toLane="2" via=":ibm_0_1" dir="s" state="M"/>
    <connection from="ibx_ibm" to="ibm_iba" fromLane="2" toLane="3" via=":ibm_0_2" dir="s" state="M"/>
    <connection from="it_cn" to="cn_wn" fromLane="1" toLane="1" via=":cn_0_0" dir="r" state="m"/>
    <connection from="it_cn" to="cn_cc" fromLane="1" toLane="1" via=":cn_1_0" dir="s" state="M"/>
    <connection from="it_cn" to="cn_cc" fromLane="2" toLane="2" via=":cn_1_1" dir="s" state="M"/>
    <connection from="it_cn" to="cn_en" fromLane="2" toLane="1" via=":cn_3_0" dir="l" state="m"/>
    <connection from="it_itm" to="itm_ita" fromLane="0" toLane="0" via=":itm_3_0" dir="s" state="M"/>
    <connection from="it_ot" to="ot_otm" fromLane="1" toLane="0" via=":ot_3_0" tl="ot" linkIndex="3" dir="l" state="o"/>
    <connection from="ita_ibd" to="ibd_ibx" fromLane="0" toLane="0" via=":ibd_0_0" dir="s" state="M"/>
    <connection from="ita_ibd" to="ibd_ibx" fromLane="0" toLane="1" via=":ibd_0_1" dir="s" state="M"/>
    <connection from="ita_ibd" to="ibd_ibx" fromLane="1" toLane="2" via=":ibd_0_2" dir="s" state="M"/>
    <connection from="ita_ibd" to="ibd_ibx" fromLane="2" toLane="3" via=":ibd_0_3" dir="s" state="M"/>
    <connection from="itd_itx" to="itx_it" fromLane="0" toLane="0" via=":itx_0_0" dir="s" state="M"/>
    <connection from="itd_itx" to="itx_itm" fromLane="1" toLane="0" via=":itx_1_0" dir="s" state="M"/>
    <connection from="itd_itx" to="itx_itm" fromLane="2" toLane="1" via=":itx_1_1" dir="s" state="M"/>
    <connection from="itd_itx" to="itx_itm" fromLane="3" toLane="2" via=":itx_1_2" dir="s" state="M"/>
    <connection from="itm_ita" to="ita_ibd" fromLane="1" toLane="0" via=":ita_0_0" dir="s" state="M"/>
    <connection from="itm_ita" to="ita_ibd" fromLane="2" toLane="1" via=":ita_0_1" dir="s" state="M"/>
    <connection from="itm_ita" to="ita_ibd" fromLane="3" toLane="2" via=":ita_0_2" dir="s" state="M"/>
    <connection from="itx_it" to="it_cn" fromLane="0" toLane="1" via=":it_6_0" tl="it" linkIndex="6" dir="r" state="o"/>
    <connection from="itx_it" to="it_itm" fromLane="0" toLane="0" via=":it_7_0" tl="it" linkIndex="7" dir="s" state="o"/>
    <connection from="itx_it" to="it_ot" fromLane="0" toLane="2" via=":it_8_0" tl="it" linkIndex="8" dir="l" state="o"/>
    <connection from="itx_itm" to="itm_ita" fromLane="0" toLane="1" via=":itm_0_0" dir="s" state="M"/>
    <connection from="itx_itm" to="itm_ita" fromLane="1" toLane="2" via=":itm_0_1" dir="s" state="M"/>
    <connection from="itx_itm" to="itm_ita" fromLane="2" toLane="3" via=":itm_0_2" dir="s" state="M"/>
    <connection from="ob_ib" to="ib_cs" fromLane="1" toLane="1" via=":ib_6_0" tl="ib" linkIndex="6" dir="s" state="o"/>
    <connection from="ob_ib" to="ib_cs" fromLane="2" toLane="2" via=":ib_6_1" tl="ib" linkIndex="7" dir="s" state="o"/>
    <connection from="ob_ib" to="ib_ibm" fromLane="2" toLane="0" via=":ib_8_0" tl="ib" linkIndex="8" dir="l" state="o"/>
    <connection from="ob_obm" to="obm_oba" fromLane="0" toLane="0" via=":obm_3_0" dir="s" state="M"/>
    <connection from="oba_otd" to="otd_otx" fromLane="0" toLane="0" via=":otd_0_0" dir="s" state="M"/>
    <connection from="oba_otd" to="otd_otx" fromLane="0" toLane="1" via=":otd_0_1" dir="s" state="M"/>
    <connection from="oba_otd" to="otd_otx" fromLane="1" toLane="2" via=":otd_0_2" dir="s" state="M"/>
    <connection from="oba_otd" to="otd_otx" fromLane="2" toLane="3" via=":otd_0_3" dir="s" state="M"/>
    <connection from="obd_obx" to="obx_ob" fromLane="0" toLane="0" via=":obx_0_0" dir="s" state="M"/>
    <connection from="obd_obx" to="obx_obm" fromLane="1" toLane="0" via=":obx_1_0" dir="s" state="M"/>
    <connection from="obd_obx" to="obx_obm" fromLane="2" toLane="1" via=":obx_1_1" dir="s" state="M"/>
    <connection from="obd_obx" to="obx_obm" fromLane="3" toLane="2" via=":obx_1_2" dir="s" state="M"/>
    <connection from="obm_oba" to="oba_otd" fromLane="1" toLane="0" via=":oba_0_0" dir="s" state="M"/>
    <connection from="obm_oba" to="oba_otd" fromLane="2" toLane="1" via=":oba_0_1" dir="s" state="M"/>
    <connection from="obm_oba" to="oba_otd" fromLane="3" toLane="2" via=":oba_0_2" dir="s" state="M"/>
    <connection from="obx_ob" to="ob_obm" fromLane="0" toLane="0" via=":ob_1_0" tl="ob" linkIndex="1" dir="s" state="O"/>
    <connection from="obx_ob" to="ob_ib" fromLane="0" toLane="1" via=":ob_2_0" tl="ob" linkIndex="2" dir="l" state="o"/>
    <connection from="obx_ob" to="ob_ib" fromLane="0" toLane="2" via=":ob_2_1" tl="ob" linkIndex="3" dir="l" state="o"/>
    <connection from="obx_obm" to="obm_oba" fromLane="0" toLane="1" via=":obm_0_0" dir="s" state="M"/>
    <connection from="obx_obm" to="obm_oba" fromLane="1" toLane="2" via=":obm_0_1" dir="s" state="M"/>
    <connection from="obx_obm" to="obm_oba" fromLane="2" toLane="3" via=":obm_0_2" dir="s" state="M"/>
    <connection from="ot_it" to="it_cn" fromLane="1" toLane="1" via=":it_0_0" tl="it" linkIndex="0" dir="s" state="o"/>
    <connection from="ot_it" to="it_cn" fromLane="2" toLane="2" via=":it_0_1" tl="it" linkIndex="1" dir="s" state="o"/>
    <connection from="ot_it" to="it_itm" fromLane="2" toLane="0" via=":it_2_0" tl="it" linkIndex="2" dir="l" state="o"/>
    <connection from="ot_otm" to="otm_ota" fromLane="0" toLane="0" via=":otm_3_0" dir="s" state="M"/>
    <connection from="ota_obd" to="obd_obx" fromLane="0" toLane="0" via=":obd_0_0" dir="s" state="M"/>
    <connection from="ota_obd" to="obd_obx" fromLane="0" toLane="1" via=":obd_0_1" dir="s" state="M"/>
    <connection from="ota_obd" to="obd_obx" fromLane="1" toLane="2" via=":obd_0_2" dir="s" state="M"/>
    <connection from="ota_obd" to="obd_obx" fromLane="2" toLane="3" via=":obd_0_3" dir="s" state="M"/>
    <connection from="otd_otx" to="otx_ot" fromLane="0" toLane="0" via=":otx_0_0" dir="s" state="M"/>
    <connection from="otd_otx" to="otx_otm" fromLane="1" toLane="0" via=":otx_1_0" dir="s" state="M"/>
    <connection from="otd_otx" to="otx_otm" fromLane="2" toLane="1" via=":otx_1_1" dir="s" state="M"/>
    <connection from="otd_otx" to="otx_otm" fromLane="3" toLane="2" via=":otx_1_2" dir="s" state="M"/>
    <connection from="otm_ota" to="ota_obd" fromLane="1" toLane="0" via=":ota_0_0" dir="s" state="M"/>
    <connection from="otm_ota" to="ota_obd" fromLane="2" toLane="1" via=":ota_0_1" dir="s" state="M"/>
    <connection from="otm_ota" to="ota_obd" fromLane="3" toLane="2" via=":ota_0_2" dir="s" state="M"/>
    <connection from="otx_ot" to="ot_otm" fromLane="0" toLane="0" via=":ot_0_0" tl="ot" linkIndex="0" dir="s" state="O"/>
    <connection from="otx_ot" to="ot_it" fromLane="0" toLane="1" via=":ot_1_0" tl="ot" linkIndex="1" dir="l" state="o"/>
    <connection from="otx_ot" to="ot_it" fromLane="0" toLane="2" via=":ot_1_1" tl="ot" linkIndex="2" dir="l" state="o"/>
    <connection from="otx_otm" to="otm_ota" fromLane="0" toLane="1" via=":otm_0_0" dir="s" state="M"/>
    <connection from="otx_otm" to="otm_ota" fromLane="1" toLane="2" via=":otm_0_1" dir="s" state="M"/>
    <connection from="otx_otm" to="otm_ota" fromLane="2" toLane="3" via=":otm_0_2" dir="s" state="M"/>
    <connection from="wc_cc" to="cc_cs" fromLane="1" toLane="1" via=":cc_11_0" tl="cc" linkIndex="11" dir="r" state="o"/>
    <connection from="wc_cc" to="cc_ec" fromLane="1" toLane="1" via=":cc_12_0" tl="cc" linkIndex="12" dir="s" state="o"/>
    <connection from="wc_cc" to="cc_cn" fromLane="1" toLane="2" via=":cc_13_0" tl="cc" linkIndex="13" dir="l" state="o"/>
    <connection from="wc_wn" to="wn_cn" fromLane="1" toLane="1" via=":wn_1_0" dir="r" state="m"/>
    <connection from="wc_ws" to="ws_cs" fromLane="1" toLane="1" via=":ws_0_0" dir="l" state="M"/>
    <connection from="wn_cn" to="cn_cc" fromLane="1" toLane="1" via=":cn_11_0" dir="r" state="m"/>
    <connection from="wn_cn" to="cn_en" fromLane="1" toLane="1" via=":cn_12_0" dir="s" state="m"/>
    <connection from="wn_cn" to="cn_it" fromLane="1" toLane="2" via=":cn_13_0" dir="l" state="m"/>
    <connection from="wn_wc" to="wc_ws" fromLane="1" toLane="1" via=":wc_0_0" dir="s" state="M"/>
    <connection from="wn_wc" to="wc_cc" fromLane="1" toLane="1" via=":wc_1_0" dir="l" state="m"/>
    <connection from="ws_cs" to="cs_ib" fromLane="1" toLane="1" via=":cs_11_0" dir="r" state="m"/>
    <connection from="ws_cs" to="cs_es" fromLane="1" toLane="1" via=":cs_12_0" dir="s" state="m"/>
    <connection from="ws_cs" to="cs_cc" fromLane="1" toLane="2" via=":cs_13_0" dir="l" state="m"/>
    <connection from="ws_wc" to="wc_cc" fromLane="1" toLane="1" via=":wc_4_0" dir="r" state="m"/>
    <connection from="ws_wc" to="wc_wn" fromLane="1" toLane="1" via=":wc_5_0" dir="s" state="M"/>

    <connection from=":cc_0" to="cc_wc" fromLane="0" toLane="1" via=":cc_14_0" dir="r" state="m"/>
    <connection from=":cc_14" to="cc_wc" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cc_1" to="cc_cs" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cc_1" to="cc_cs" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cc_3" to="cc_ec" fromLane="0" toLane="1" via=":cc_15_0" dir="l" state="m"/>
    <connection from=":cc_15" to="cc_ec" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cc_4" to="cc_cn" fromLane="0" toLane="1" via=":cc_16_0" dir="r" state="m"/>
    <connection from=":cc_16" to="cc_cn" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cc_5" to="cc_wc" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cc_6" to="cc_cs" fromLane="0" toLane="2" via=":cc_17_0" dir="l" state="m"/>
    <connection from=":cc_17" to="cc_cs" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":cc_7" to="cc_ec" fromLane="0" toLane="1" via=":cc_18_0" dir="r" state="m"/>
    <connection from=":cc_18" to="cc_ec" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cc_8" to="cc_cn" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cc_8" to="cc_cn" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cc_10" to="cc_wc" fromLane="0" toLane="1" via=":cc_19_0" dir="l" state="m"/>
    <connection from=":cc_19" to="cc_wc" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cc_11" to="cc_cs" fromLane="0" toLane="1" via=":cc_20_0" dir="r" state="m"/>
    <connection from=":cc_20" to="cc_cs" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cc_12" to="cc_ec" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cc_13" to="cc_cn" fromLane="0" toLane="2" via=":cc_21_0" dir="l" state="m"/>
    <connection from=":cc_21" to="cc_cn" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":cn_0" to="cn_wn" fromLane="0" toLane="1" via=":cn_14_0" dir="r" state="m"/>
    <connection from=":cn_14" to="cn_wn" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cn_1" to="cn_cc" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cn_1" to="cn_cc" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cn_3" to="cn_en" fromLane="0" toLane="1" via=":cn_15_0" dir="l" state="m"/>
    <connection from=":cn_15" to="cn_en" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cn_4" to="cn_it" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cn_5" to="cn_wn" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cn_6" to="cn_cc" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":cn_7" to="cn_en" fromLane="0" toLane="1" via=":cn_16_0" dir="r" state="m"/>
    <connection from=":cn_16" to="cn_en" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cn_8" to="cn_it" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cn_8" to="cn_it" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cn_10" to="cn_wn" fromLane="0" toLane="1" via=":cn_17_0" dir="l" state="m"/>
    <connection from=":cn_17" to="cn_wn" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cn_11" to="cn_cc" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cn_12" to="cn_en" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cn_13" to="cn_it" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":cs_0" to="cs_ws" fromLane="0" toLane="1" via=":cs_14_0" dir="r" state="m"/>
    <connection from=":cs_14" to="cs_ws" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cs_1" to="cs_ib" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cs_1" to="cs_ib" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cs_3" to="cs_es" fromLane="0" toLane="1" via=":cs_15_0" dir="l" state="m"/>
    <connection from=":cs_15" to="cs_es" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cs_4" to="cs_cc" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cs_5" to="cs_ws" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cs_6" to="cs_ib" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":cs_7" to="cs_es" fromLane="0" toLane="1" via=":cs_16_0" dir="r" state="m"/>
    <connection from=":cs_16" to="cs_es" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cs_8" to="cs_cc" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cs_8" to="cs_cc" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cs_10" to="cs_ws" fromLane="0" toLane="1" via=":cs_17_0" dir="l" state="m"/>
    <connection from=":cs_17" to="cs_ws" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cs_11" to="cs_ib" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cs_12" to="cs_es" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cs_13" to="cs_cc" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":ec_0" to="ec_cc" fromLane="0" toLane="1" via=":ec_6_0" dir="r" state="m"/>
    <connection from=":ec_6" to="ec_cc" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":ec_1" to="ec_es" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":ec_2" to="ec_en" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":ec_3" to="ec_cc" fromLane="0" toLane="1" via=":ec_7_0" dir="l" state="m"/>
    <connection from=":ec_7" to="ec_cc" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":ec_4" to="ec_es" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":ec_5" to="ec_en" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":en_0" to="en_cn" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":en_1" to="en_ec" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":es_0" to="es_cs" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":es_1" to="es_ec" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":ib_0" to="ib_ibm" fromLane="0" toLane="0" via=":ib_9_0" dir="r" state="m"/>
    <connection from=":ib_9" to="ib_ibm" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":ib_1" to="ib_ob" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":ib_1" to="ib_ob" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":ib_3" to="ib_cs" fromLane="0" toLane="1" via=":ib_10_0" dir="r" state="m"/>
    <connection from=":ib_10" to="ib_cs" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":ib_4" to="ib_ibm" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ib_5" to="ib_ob" fromLane="0" toLane="2" via=":ib_11_0" dir="l" state="m"/>
    <connection from=":ib_11" to="ib_ob" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":ib_6" to="ib_cs" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":ib_6" to="ib_cs" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":ib_8" to="ib_ibm" fromLane="0" toLane="0" via=":ib_12_0" dir="l" state="m"/>
    <connection from=":ib_12" to="ib_ibm" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":iba_0" to="iba_itd" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":iba_0" to="iba_itd" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":iba_0" to="iba_itd" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":ibd_0" to="ibd_ibx" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ibd_0" to="ibd_ibx" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":ibd_0" to="ibd_ibx" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":ibd_0" to="ibd_ibx" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":ibm_0" to="ibm_iba" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":ibm_0" to="ibm_iba" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":ibm_0" to="ibm_iba" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":ibm_3" to="ibm_iba" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ibx_0" to="ibx_ib" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ibx_1" to="ibx_ibm" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ibx_1" to="ibx_ibm" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":ibx_1" to="ibx_ibm" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":it_0" to="it_cn" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":it_0" to="it_cn" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":it_2" to="it_itm" fromLane="0" toLane="0" via=":it_9_0" dir="l" state="m"/>
    <connection from=":it_9" to="it_itm" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":it_3" to="it_itm" fromLane="0" toLane="0" via=":it_10_0" dir="r" state="m"/>
    <connection from=":it_10" to="it_itm" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":it_4" to="it_ot" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":it_4" to="it_ot" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":it_6" to="it_cn" fromLane="0" toLane="1" via=":it_11_0" dir="r" state="m"/>
    <connection from=":it_11" to="it_cn" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":it_7" to="it_itm" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":it_8" to="it_ot" fromLane="0" toLane="2" via=":it_12_0" dir="l" state="m"/>
    <connection from=":it_12" to="it_ot" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":ita_0" to="ita_ibd" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ita_0" to="ita_ibd" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":ita_0" to="ita_ibd" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":itd_0" to="itd_itx" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":itd_0" to="itd_itx" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":itd_0" to="itd_itx" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":itd_0" to="itd_itx" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":itm_0" to="itm_ita" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":itm_0" to="itm_ita" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":itm_0" to="itm_ita" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":itm_3" to="itm_ita" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":itx_0" to="itx_it" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":itx_1" to="itx_itm" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":itx_1" to="itx_itm" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":itx_1" to="itx_itm" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":ob_0" to="ob_obm" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":ob_1" to="ob_obm" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ob_2" to="ob_ib" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":ob_2" to="ob_ib" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":oba_0" to="oba_otd" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":oba_0" to="oba_otd" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":oba_0" to="oba_otd" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":obd_0" to="obd_obx" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":obd_0" to="obd_obx" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":obd_0" to="obd_obx" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":obd_0" to="obd_obx" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":obm_0" to="obm_oba" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":obm_0" to="obm_oba" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":obm_0" to="obm_oba" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":obm_3" to="obm_oba" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":obx_0" to="obx_ob" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":obx_1" to="obx_obm" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":obx_1" to="obx_obm" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":obx_1" to="obx_obm" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":ot_0" to="ot_otm" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ot_1" to="ot_it" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":ot_1" to="ot_it" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":ot_3" to="ot_otm" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":ota_0" to="ota_obd" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ota_0" to="ota_obd" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":ota_0" to="ota_obd" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":otd_0" to="otd_otx" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":otd_0" to="otd_otx" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":otd_0" to="otd_otx" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":otd_0" to="otd_otx" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":otm_0" to="otm_ota" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":otm_0" to="otm_ota" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":otm_0" to="otm_ota" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":otm_3" to="otm_ota" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":otx_0" to="otx_ot" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":otx_1" to="otx_otm" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":otx_1" to="otx_otm" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":otx_1" to="otx_otm" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wc_0" to="wc_ws" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":wc_1" to="wc_cc" fromLane="0" toLane="1" via=":wc_6_0" dir="l" state="m"/>
    <connection from=":wc_6" to="wc_cc" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":wc_2" to="wc_wn" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":wc_3" to="wc_ws" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":wc_4" to="wc_cc" fromLane="0" toLane="1" via=":wc_7_0" dir="r" state="m"/>
    <connection from=":wc_7" to="wc_cc" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":wc_5" to="wc_wn" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":wn_0" to="wn_wc" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":wn_1" to="wn_cn" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":ws_0" to="ws_cs" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":ws_1" to="ws_wc" fromLane="0" toLane="1" dir="r" state="M"/>

    <connection from=":cc_c0" to=":cc_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cc_c1" to=":cc_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cc_c2" to=":cc_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cc_c3" to=":cc_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cc_w0" to=":cc_c3" fromLane="0" toLane="0" tl="cc" linkIndex="17" dir="s" state="M"/>
    <connection from=":cc_w0" to="cc_wc" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="cn_cc" to=":cc_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cc_w1" to=":cc_c0" fromLane="0" toLane="0" tl="cc" linkIndex="14" dir="s" state="M"/>
    <connection from=":cc_w1" to="cc_cn" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ec_cc" to=":cc_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cc_w2" to=":cc_c1" fromLane="0" toLane="0" tl="cc" linkIndex="15" dir="s" state="M"/>
    <connection from=":cc_w2" to="cc_ec" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="cs_cc" to=":cc_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cc_w3" to=":cc_c2" fromLane="0" toLane="0" tl="cc" linkIndex="16" dir="s" state="M"/>
    <connection from=":cc_w3" to="cc_cs" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="wc_cc" to=":cc_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cn_c0" to=":cn_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cn_c1" to=":cn_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cn_c2" to=":cn_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cn_c3" to=":cn_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cn_w0" to=":cn_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cn_w0" to="cn_wn" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="it_cn" to=":cn_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cn_w1" to=":cn_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cn_w1" to="cn_it" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="en_cn" to=":cn_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cn_w2" to=":cn_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cn_w2" to="cn_en" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="cc_cn" to=":cn_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cn_w3" to=":cn_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cn_w3" to="cn_cc" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="wn_cn" to=":cn_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cs_c0" to=":cs_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cs_c1" to=":cs_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cs_c2" to=":cs_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cs_c3" to=":cs_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cs_w0" to=":cs_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cs_w0" to="cs_ws" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="cc_cs" to=":cs_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cs_w1" to=":cs_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cs_w1" to="cs_cc" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="es_cs" to=":cs_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cs_w2" to=":cs_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cs_w2" to="cs_es" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ib_cs" to=":cs_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cs_w3" to=":cs_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cs_w3" to="cs_ib" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ws_cs" to=":cs_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ec_c0" to=":ec_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ec_c1" to=":ec_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ec_c2" to=":ec_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ec_w0" to=":ec_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":ec_w0" to="ec_cc" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="en_ec" to=":ec_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ec_w1" to=":ec_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":ec_w1" to="ec_en" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="es_ec" to=":ec_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ec_w2" to=":ec_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":ec_w2" to="ec_es" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="cc_ec" to=":ec_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":en_c0" to=":en_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":en_w0" to="en_cn" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ec_en" to=":en_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":en_w1" to=":en_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":en_w1" to="en_ec" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="cn_en" to=":en_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":es_c0" to=":es_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":es_w0" to="es_cs" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ec_es" to=":es_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":es_w1" to=":es_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":es_w1" to="es_ec" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="cs_es" to=":es_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ib_c0" to=":ib_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ib_c1" to=":ib_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ib_c2" to=":ib_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ib_c3" to=":ib_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ib_w0" to=":ib_c3" fromLane="0" toLane="0" tl="ib" linkIndex="12" dir="s" state="M"/>
    <connection from="cs_ib" to=":ib_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ib_w1" to=":ib_c0" fromLane="0" toLane="0" tl="ib" linkIndex="9" dir="s" state="M"/>
    <connection from=":ib_w1" to="ib_cs" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ib_w2" to=":ib_c1" fromLane="0" toLane="0" tl="ib" linkIndex="10" dir="s" state="M"/>
    <connection from="ob_ib" to=":ib_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ib_w3" to=":ib_c2" fromLane="0" toLane="0" tl="ib" linkIndex="11" dir="s" state="M"/>
    <connection from=":ib_w3" to="ib_ob" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":it_c0" to=":it_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":it_c1" to=":it_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":it_c2" to=":it_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":it_c3" to=":it_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":it_w0" to=":it_c3" fromLane="0" toLane="0" tl="it" linkIndex="12" dir="s" state="M"/>
    <connection from="ot_it" to=":it_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":it_w1" to=":it_c0" fromLane="0" toLane="0" tl="it" linkIndex="9" dir="s" state="M"/>
    <connection from=":it_w1" to="it_ot" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":it_w2" to=":it_c1" fromLane="0" toLane="0" tl="it" linkIndex="10" dir="s" state="M"/>
    <connection from="cn_it" to=":it_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":it_w3" to=":it_c2" fromLane="0" toLane="0" tl="it" linkIndex="11" dir="s" state="M"/>
    <connection from=":it_w3" to="it_cn" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ob_c0" to=":ob_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ib_ob" to=":ob_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ob_w1" to=":ob_c0" fromLane="0" toLane="0" tl="ob" linkIndex="4" dir="s" state="M"/>
    <connection from=":ob_w1" to="ob_ib" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ot_c0" to=":ot_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="it_ot" to=":ot_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ot_w1" to=":ot_c0" fromLane="0" toLane="0" tl="ot" linkIndex="4" dir="s" state="M"/>
    <connection from=":ot_w1" to="ot_it" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wc_c0" to=":wc_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wc_c1" to=":wc_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wc_c2" to=":wc_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wc_w0" to=":wc_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":wc_w0" to="wc_ws" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="wn_wc" to=":wc_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wc_w1" to=":wc_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":wc_w1" to="wc_wn" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="cc_wc" to=":wc_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wc_w2" to=":wc_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":wc_w2" to="wc_cc" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ws_wc" to=":wc_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wn_c0" to=":wn_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wn_w0" to="wn_wc" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="cn_wn" to=":wn_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wn_w1" to=":wn_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":wn_w1" to="wn_cn" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="wc_wn" to=":wn_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ws_c0" to=":ws_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ws_w0" to="ws_cs" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="wc_ws" to=":ws_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ws_w1" to=":ws_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":ws_w1" to="ws_wc" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="cs_ws" to=":ws_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
