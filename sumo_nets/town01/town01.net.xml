<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T04:39:59.920970+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="town01.nod.xml"/>
        <edge-files value="town01.edg.xml"/>
    </input>

    <output>
        <output-file value="town01.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,400.00,400.00" origBoundary="0.00,0.00,400.00,400.00" projParameter="!"/>

    <edge id=":c_0" function="internal">
        <lane id=":c_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="198.40,207.20 198.05,204.75 197.00,203.00 196.80,202.88"/>
    </edge>
    <edge id=":c_1" function="internal">
        <lane id=":c_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="198.40,207.20 198.40,192.80"/>
    </edge>
    <edge id=":c_2" function="internal">
        <lane id=":c_2_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="198.40,207.20 198.95,203.35 199.04,203.20"/>
    </edge>
    <edge id=":c_12" function="internal">
        <lane id=":c_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="196.80,202.88 195.25,201.95 192.80,201.60"/>
    </edge>
    <edge id=":c_13" function="internal">
        <lane id=":c_13_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="199.04,203.20 200.60,200.60 203.35,198.95 207.20,198.40"/>
    </edge>
    <edge id=":c_3" function="internal">
        <lane id=":c_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="207.20,201.60 204.75,201.95 203.00,203.00 202.88,203.20"/>
    </edge>
    <edge id=":c_4" function="internal">
        <lane id=":c_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="207.20,201.60 192.80,201.60"/>
    </edge>
    <edge id=":c_5" function="internal">
        <lane id=":c_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="207.20,201.60 203.35,201.05 203.20,200.96"/>
    </edge>
    <edge id=":c_14" function="internal">
        <lane id=":c_14_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="202.88,203.20 201.95,204.75 201.60,207.20"/>
    </edge>
    <edge id=":c_15" function="internal">
        <lane id=":c_15_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="203.20,200.96 200.60,199.40 198.95,196.65 198.40,192.80"/>
    </edge>
    <edge id=":c_6" function="internal">
        <lane id=":c_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="201.60,192.80 201.95,195.25 203.00,197.00 203.20,197.12"/>
    </edge>
    <edge id=":c_7" function="internal">
        <lane id=":c_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="201.60,192.80 201.60,207.20"/>
    </edge>
    <edge id=":c_8" function="internal">
        <lane id=":c_8_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="201.60,192.80 201.05,196.65 200.96,196.80"/>
    </edge>
    <edge id=":c_16" function="internal">
        <lane id=":c_16_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="203.20,197.12 204.75,198.05 207.20,198.40"/>
    </edge>
    <edge id=":c_17" function="internal">
        <lane id=":c_17_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="200.96,196.80 199.40,199.40 196.65,201.05 192.80,201.60"/>
    </edge>
    <edge id=":c_9" function="internal">
        <lane id=":c_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="192.80,198.40 195.25,198.05 197.00,197.00 197.12,196.80"/>
    </edge>
    <edge id=":c_10" function="internal">
        <lane id=":c_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="192.80,198.40 207.20,198.40"/>
    </edge>
    <edge id=":c_11" function="internal">
        <lane id=":c_11_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="192.80,198.40 196.65,198.95 196.80,199.04"/>
    </edge>
    <edge id=":c_18" function="internal">
        <lane id=":c_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="197.12,196.80 198.05,195.25 198.40,192.80"/>
    </edge>
    <edge id=":c_19" function="internal">
        <lane id=":c_19_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="196.80,199.04 199.40,200.60 201.05,203.35 201.60,207.20"/>
    </edge>
    <edge id=":c_c0" function="crossing" crossingEdges="c_n n_c">
        <lane id=":c_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="203.20,205.20 196.80,205.20" outlineShape="203.30,207.20 196.70,207.20 192.80,203.20 192.80,205.20 194.80,207.20 196.80,207.20 192.80,203.20 207.20,203.20 205.98,203.31 204.98,203.64 204.20,204.20 203.64,204.98 203.31,205.98"/>
    </edge>
    <edge id=":c_c1" function="crossing" crossingEdges="c_e e_c">
        <lane id=":c_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="205.20,196.80 205.20,203.20" outlineShape="207.20,196.70 207.20,203.30 203.20,207.20 205.20,207.20 207.20,205.20 207.20,203.20 203.20,207.20 203.20,192.80 203.31,194.02 203.64,195.02 204.20,195.80 204.98,196.36 205.98,196.69"/>
    </edge>
    <edge id=":c_c2" function="crossing" crossingEdges="c_s s_c">
        <lane id=":c_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="196.80,194.80 203.20,194.80" outlineShape="196.70,192.80 203.30,192.80 207.20,196.80 207.20,194.80 205.20,192.80 203.20,192.80 207.20,196.80 192.80,196.80 194.02,196.69 195.02,196.36 195.80,195.80 196.36,195.02 196.69,194.02"/>
    </edge>
    <edge id=":c_c3" function="crossing" crossingEdges="c_w w_c">
        <lane id=":c_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="194.80,203.20 194.80,196.80" outlineShape="192.80,203.30 192.80,196.70 196.80,192.80 194.80,192.80 192.80,194.80 192.80,196.80 196.80,192.80 196.80,207.20 196.69,205.98 196.36,204.98 195.80,204.20 195.02,203.64 194.02,203.31"/>
    </edge>
    <edge id=":c_w0" function="walkingarea">
        <lane id=":c_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="192.80,203.20 192.80,205.20 194.80,207.20 196.80,207.20 196.69,205.98 196.36,204.98 195.80,204.20 195.02,203.64 194.02,203.31"/>
    </edge>
    <edge id=":c_w1" function="walkingarea">
        <lane id=":c_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="203.20,207.20 205.20,207.20 207.20,205.20 207.20,203.20 205.98,203.31 204.98,203.64 204.20,204.20 203.64,204.98 203.31,205.98"/>
    </edge>
    <edge id=":c_w2" function="walkingarea">
        <lane id=":c_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="207.20,196.80 207.20,194.80 205.20,192.80 203.20,192.80 203.31,194.02 203.64,195.02 204.20,195.80 204.98,196.36 205.98,196.69"/>
    </edge>
    <edge id=":c_w3" function="walkingarea">
        <lane id=":c_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="196.80,192.80 194.80,192.80 192.80,194.80 192.80,196.80 194.02,196.69 195.02,196.36 195.80,195.80 196.36,195.02 196.69,194.02"/>
    </edge>
    <edge id=":e_0" function="internal">
        <lane id=":e_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="398.40,207.20 398.05,204.75 397.00,203.00 396.80,202.88"/>
    </edge>
    <edge id=":e_1" function="internal">
        <lane id=":e_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="398.40,207.20 398.40,192.80"/>
    </edge>
    <edge id=":e_6" function="internal">
        <lane id=":e_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="396.80,202.88 395.25,201.95 392.80,201.60"/>
    </edge>
    <edge id=":e_2" function="internal">
        <lane id=":e_2_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="401.60,192.80 401.60,207.20"/>
    </edge>
    <edge id=":e_3" function="internal">
        <lane id=":e_3_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="401.60,192.80 401.05,196.65 400.96,196.80"/>
    </edge>
    <edge id=":e_7" function="internal">
        <lane id=":e_7_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="400.96,196.80 399.40,199.40 396.65,201.05 392.80,201.60"/>
    </edge>
    <edge id=":e_4" function="internal">
        <lane id=":e_4_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="392.80,198.40 395.25,198.05 397.00,197.00 398.05,195.25 398.40,192.80"/>
    </edge>
    <edge id=":e_5" function="internal">
        <lane id=":e_5_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="392.80,198.40 396.65,198.95 399.40,200.60 401.05,203.35 401.60,207.20"/>
    </edge>
    <edge id=":e_c0" function="crossing" crossingEdges="e_ne ne_e">
        <lane id=":e_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="403.20,205.20 396.80,205.20" outlineShape="403.20,207.20 396.80,207.20 392.80,203.20 392.80,205.20 394.80,207.20 396.80,207.20 392.80,203.20 403.20,203.20"/>
    </edge>
    <edge id=":e_c1" function="crossing" crossingEdges="e_se se_e">
        <lane id=":e_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="396.80,194.80 403.20,194.80" outlineShape="396.80,192.80 403.20,192.80 403.20,196.80 392.80,196.80 394.02,196.69 395.02,196.36 395.80,195.80 396.36,195.02 396.69,194.02"/>
    </edge>
    <edge id=":e_c2" function="crossing" crossingEdges="e_c c_e">
        <lane id=":e_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="394.80,203.20 394.80,196.80" outlineShape="392.80,203.30 392.80,196.70 396.80,192.80 394.80,192.80 392.80,194.80 392.80,196.80 396.80,192.80 396.80,207.20 396.69,205.98 396.36,204.98 395.80,204.20 395.02,203.64 394.02,203.31"/>
    </edge>
    <edge id=":e_w0" function="walkingarea">
        <lane id=":e_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="392.80,203.20 392.80,205.20 394.80,207.20 396.80,207.20 396.69,205.98 396.36,204.98 395.80,204.20 395.02,203.64 394.02,203.31"/>
    </edge>
    <edge id=":e_w1" function="walkingarea">
        <lane id=":e_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="403.20,203.20 403.20,207.20 405.20,207.20 405.20,192.80 403.20,192.80 403.20,196.80"/>
    </edge>
    <edge id=":e_w2" function="walkingarea">
        <lane id=":e_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="396.80,192.80 394.80,192.80 392.80,194.80 392.80,196.80 394.02,196.69 395.02,196.36 395.80,195.80 396.36,195.02 396.69,194.02"/>
    </edge>
    <edge id=":n_0" function="internal">
        <lane id=":n_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="207.20,401.60 192.80,401.60"/>
    </edge>
    <edge id=":n_1" function="internal">
        <lane id=":n_1_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="207.20,401.60 203.35,401.05 200.60,399.40 198.95,396.65 198.40,392.80"/>
    </edge>
    <edge id=":n_2" function="internal">
        <lane id=":n_2_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="201.60,392.80 201.95,395.25 203.00,397.00 204.75,398.05 207.20,398.40"/>
    </edge>
    <edge id=":n_3" function="internal">
        <lane id=":n_3_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="201.60,392.80 201.05,396.65 199.40,399.40 196.65,401.05 192.80,401.60"/>
    </edge>
    <edge id=":n_4" function="internal">
        <lane id=":n_4_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="192.80,398.40 195.25,398.05 197.00,397.00 198.05,395.25 198.40,392.80"/>
    </edge>
    <edge id=":n_5" function="internal">
        <lane id=":n_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="192.80,398.40 207.20,398.40"/>
    </edge>
    <edge id=":n_c0" function="crossing" crossingEdges="n_ne ne_n">
        <lane id=":n_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="205.20,396.80 205.20,403.20" outlineShape="207.20,396.80 207.20,403.20 203.20,403.20 203.20,392.80 203.31,394.02 203.64,395.02 204.20,395.80 204.98,396.36 205.98,396.69"/>
    </edge>
    <edge id=":n_c1" function="crossing" crossingEdges="n_c c_n">
        <lane id=":n_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="196.80,394.80 203.20,394.80" outlineShape="196.70,392.80 203.30,392.80 207.20,396.80 207.20,394.80 205.20,392.80 203.20,392.80 207.20,396.80 192.80,396.80 194.02,396.69 195.02,396.36 195.80,395.80 196.36,395.02 196.69,394.02"/>
    </edge>
    <edge id=":n_c2" function="crossing" crossingEdges="n_nw nw_n">
        <lane id=":n_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="194.80,403.20 194.80,396.80" outlineShape="192.80,403.20 192.80,396.80 196.80,392.80 194.80,392.80 192.80,394.80 192.80,396.80 196.80,392.80 196.80,403.20"/>
    </edge>
    <edge id=":n_w0" function="walkingarea">
        <lane id=":n_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="196.80,403.20 192.80,403.20 192.80,405.20 207.20,405.20 207.20,403.20 203.20,403.20"/>
    </edge>
    <edge id=":n_w1" function="walkingarea">
        <lane id=":n_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="207.20,396.80 207.20,394.80 205.20,392.80 203.20,392.80 203.31,394.02 203.64,395.02 204.20,395.80 204.98,396.36 205.98,396.69"/>
    </edge>
    <edge id=":n_w2" function="walkingarea">
        <lane id=":n_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="196.80,392.80 194.80,392.80 192.80,394.80 192.80,396.80 194.02,396.69 195.02,396.36 195.80,395.80 196.36,395.02 196.69,394.02"/>
    </edge>
    <edge id=":ne_0" function="internal">
        <lane id=":ne_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" shape="401.60,394.80 401.18,397.78 399.90,399.90 397.78,401.18 394.80,401.60"/>
    </edge>
    <edge id=":ne_1" function="internal">
        <lane id=":ne_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" shape="394.80,398.40 396.38,398.18 397.50,397.50 398.17,396.38 398.40,394.80"/>
    </edge>
    <edge id=":ne_c0" function="crossing" crossingEdges="ne_e e_ne">
        <lane id=":ne_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="396.80,396.80 403.20,396.80" outlineShape="396.80,394.80 403.20,394.80 404.64,398.80 404.91,397.98 405.20,394.80 403.20,394.80 403.20,398.80 396.80,398.80 394.80,396.80 395.41,396.74 395.91,396.58 396.30,396.30 396.58,395.91 396.74,395.41"/>
    </edge>
    <edge id=":ne_w0" function="walkingarea">
        <lane id=":ne_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="394.80,403.20 394.80,405.20 397.98,404.91 400.58,404.04 402.60,402.60 404.04,400.58 404.91,397.98 405.20,394.80 403.20,394.80 402.97,397.37 402.27,399.47 401.10,401.10 399.47,402.27 397.37,402.97"/>
    </edge>
    <edge id=":ne_w1" function="walkingarea">
        <lane id=":ne_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="396.80,394.80 394.80,394.80 394.80,396.80 395.41,396.74 395.91,396.58 396.30,396.30 396.58,395.91 396.74,395.41"/>
    </edge>
    <edge id=":nw_0" function="internal">
        <lane id=":nw_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" shape="5.20,401.60 2.23,401.18 0.10,399.90 -1.17,397.78 -1.60,394.80"/>
    </edge>
    <edge id=":nw_1" function="internal">
        <lane id=":nw_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" shape="1.60,394.80 1.82,396.38 2.50,397.50 3.62,398.17 5.20,398.40"/>
    </edge>
    <edge id=":nw_c0" function="crossing" crossingEdges="nw_n n_nw">
        <lane id=":nw_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,396.80 3.20,403.20" outlineShape="5.20,396.80 5.20,403.20 1.20,404.64 2.02,404.91 5.20,405.20 5.20,403.20 1.20,403.20 1.20,396.80 3.20,394.80 3.26,395.41 3.42,395.91 3.70,396.30 4.09,396.58 4.59,396.74"/>
    </edge>
    <edge id=":nw_w0" function="walkingarea">
        <lane id=":nw_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="-3.20,394.80 -5.20,394.80 -4.91,397.98 -4.04,400.58 -2.60,402.60 -0.58,404.04 2.02,404.91 5.20,405.20 5.20,403.20 2.63,402.97 0.53,402.27 -1.10,401.10 -2.27,399.47 -2.97,397.37"/>
    </edge>
    <edge id=":nw_w1" function="walkingarea">
        <lane id=":nw_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="5.20,396.80 5.20,394.80 3.20,394.80 3.26,395.41 3.42,395.91 3.70,396.30 4.09,396.58 4.59,396.74"/>
    </edge>
    <edge id=":s_0" function="internal">
        <lane id=":s_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="198.40,7.20 198.05,4.75 197.00,3.00 196.80,2.88"/>
    </edge>
    <edge id=":s_1" function="internal">
        <lane id=":s_1_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="198.40,7.20 198.95,3.35 200.60,0.60 203.20,-0.96"/>
    </edge>
    <edge id=":s_6" function="internal">
        <lane id=":s_6_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="196.80,2.88 195.25,1.95 192.80,1.60"/>
    </edge>
    <edge id=":s_7" function="internal">
        <lane id=":s_7_0" index="0" disallow="pedestrian" speed="8.00" length="4.06" shape="203.20,-0.96 203.35,-1.05 207.20,-1.60"/>
    </edge>
    <edge id=":s_2" function="internal">
        <lane id=":s_2_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="207.20,1.60 204.75,1.95 203.00,3.00 202.88,3.20"/>
    </edge>
    <edge id=":s_3" function="internal">
        <lane id=":s_3_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="207.20,1.60 192.80,1.60"/>
    </edge>
    <edge id=":s_8" function="internal">
        <lane id=":s_8_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="202.88,3.20 201.95,4.75 201.60,7.20"/>
    </edge>
    <edge id=":s_4" function="internal">
        <lane id=":s_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="192.80,-1.60 207.20,-1.60"/>
    </edge>
    <edge id=":s_5" function="internal">
        <lane id=":s_5_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="192.80,-1.60 196.65,-1.05 196.80,-0.96"/>
    </edge>
    <edge id=":s_9" function="internal">
        <lane id=":s_9_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="196.80,-0.96 199.40,0.60 201.05,3.35 201.60,7.20"/>
    </edge>
    <edge id=":s_c0" function="crossing" crossingEdges="s_c c_s">
        <lane id=":s_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="203.20,5.20 196.80,5.20" outlineShape="203.30,7.20 196.70,7.20 192.80,3.20 192.80,5.20 194.80,7.20 196.60,7.20 192.80,3.20 207.20,3.20 205.98,3.31 204.98,3.64 204.20,4.20 203.64,4.98 203.31,5.98"/>
    </edge>
    <edge id=":s_c1" function="crossing" crossingEdges="s_se se_s">
        <lane id=":s_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="205.20,-3.20 205.20,3.20" outlineShape="207.20,-3.20 207.20,3.20 205.98,3.31 204.98,3.64 204.20,4.20 203.64,4.98 203.53,5.31 203.20,3.20 203.20,-3.20"/>
    </edge>
    <edge id=":s_c2" function="crossing" crossingEdges="s_sw sw_s">
        <lane id=":s_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="194.80,3.20 194.80,-3.20" outlineShape="192.80,3.20 192.80,-3.20 196.80,-5.20 192.80,-5.20 192.80,-3.20 196.80,-3.20 196.80,3.20 196.47,5.31 196.36,4.98 195.80,4.20 195.02,3.64 194.02,3.31"/>
    </edge>
    <edge id=":s_w0" function="walkingarea">
        <lane id=":s_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="192.80,3.20 192.80,5.20 194.80,7.20 196.80,7.20 196.69,5.98 196.36,4.98 195.80,4.20 195.02,3.64 194.02,3.31"/>
    </edge>
    <edge id=":s_w1" function="walkingarea">
        <lane id=":s_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="203.20,7.20 205.20,7.20 207.20,5.20 207.20,3.20 205.98,3.31 204.98,3.64 204.20,4.20 203.64,4.98 203.31,5.98"/>
    </edge>
    <edge id=":s_w2" function="walkingarea">
        <lane id=":s_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="203.20,-3.20 207.20,-3.20 207.20,-5.20 192.80,-5.20 192.80,-3.20 196.80,-3.20"/>
    </edge>
    <edge id=":se_0" function="internal">
        <lane id=":se_0_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" shape="398.40,5.20 398.18,3.62 397.50,2.50 396.38,1.82 394.80,1.60"/>
    </edge>
    <edge id=":se_1" function="internal">
        <lane id=":se_1_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" shape="394.80,-1.60 397.78,-1.18 399.90,0.10 401.18,2.22 401.60,5.20"/>
    </edge>
    <edge id=":se_c0" function="crossing" crossingEdges="se_e e_se">
        <lane id=":se_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="403.20,3.20 396.80,3.20" outlineShape="403.20,5.20 396.80,5.20 394.80,3.20 394.80,5.20 396.80,5.20 396.80,1.20 403.20,1.20 404.64,1.20 404.04,-0.58 402.60,-2.60 400.58,-4.04 397.98,-4.91 394.80,-5.20 394.80,-3.20 397.37,-2.97 399.47,-2.27 401.10,-1.10 402.27,0.53 402.97,2.63"/>
    </edge>
    <edge id=":se_w0" function="walkingarea">
        <lane id=":se_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="394.80,3.20 394.80,5.20 396.80,5.20 396.74,4.59 396.58,4.09 396.30,3.70 395.91,3.42 395.41,3.26"/>
    </edge>
    <edge id=":se_w1" function="walkingarea">
        <lane id=":se_w1_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="403.20,5.20 405.20,5.20 404.91,2.02 404.04,-0.58 402.60,-2.60 400.58,-4.04 397.98,-4.91 394.80,-5.20 394.80,-3.20 397.37,-2.97 399.47,-2.27 401.10,-1.10 402.27,0.53 402.97,2.63"/>
    </edge>
    <edge id=":sw_0" function="internal">
        <lane id=":sw_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" shape="-1.60,5.20 -1.18,2.23 0.10,0.10 2.22,-1.17 5.20,-1.60"/>
    </edge>
    <edge id=":sw_1" function="internal">
        <lane id=":sw_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" shape="5.20,1.60 3.62,1.82 2.50,2.50 1.82,3.62 1.60,5.20"/>
    </edge>
    <edge id=":sw_c0" function="crossing" crossingEdges="sw_w w_sw">
        <lane id=":sw_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,3.20 -3.20,3.20" outlineShape="3.20,5.20 -3.20,5.20 -4.64,1.20 -4.91,2.02 -5.20,5.20 -3.20,5.20 -3.20,1.20 3.20,1.20 5.20,3.20 4.59,3.26 4.09,3.42 3.70,3.70 3.42,4.09 3.26,4.59"/>
    </edge>
    <edge id=":sw_w0" function="walkingarea">
        <lane id=":sw_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="5.20,-3.20 5.20,-5.20 2.02,-4.91 -0.58,-4.04 -2.60,-2.60 -4.04,-0.58 -4.91,2.02 -5.20,5.20 -3.20,5.20 -2.97,2.63 -2.27,0.53 -1.10,-1.10 0.53,-2.27 2.63,-2.97"/>
    </edge>
    <edge id=":sw_w1" function="walkingarea">
        <lane id=":sw_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="3.20,5.20 5.20,5.20 5.20,3.20 4.59,3.26 4.09,3.42 3.70,3.70 3.42,4.09 3.26,4.59"/>
    </edge>
    <edge id=":w_0" function="internal">
        <lane id=":w_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="-1.60,207.20 -1.60,192.80"/>
    </edge>
    <edge id=":w_1" function="internal">
        <lane id=":w_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="-1.60,207.20 -1.05,203.35 -0.96,203.20"/>
    </edge>
    <edge id=":w_6" function="internal">
        <lane id=":w_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="-0.96,203.20 0.60,200.60 3.35,198.95 7.20,198.40"/>
    </edge>
    <edge id=":w_2" function="internal">
        <lane id=":w_2_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="7.20,201.60 4.75,201.95 3.00,203.00 1.95,204.75 1.60,207.20"/>
    </edge>
    <edge id=":w_3" function="internal">
        <lane id=":w_3_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="7.20,201.60 3.35,201.05 0.60,199.40 -1.05,196.65 -1.60,192.80"/>
    </edge>
    <edge id=":w_4" function="internal">
        <lane id=":w_4_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="1.60,192.80 1.95,195.25 3.00,197.00 3.20,197.12"/>
    </edge>
    <edge id=":w_5" function="internal">
        <lane id=":w_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.40" shape="1.60,192.80 1.60,207.20"/>
    </edge>
    <edge id=":w_7" function="internal">
        <lane id=":w_7_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="3.20,197.12 4.75,198.05 7.20,198.40"/>
    </edge>
    <edge id=":w_c0" function="crossing" crossingEdges="w_nw nw_w">
        <lane id=":w_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3.20,205.20 -3.20,205.20" outlineShape="3.20,207.20 -3.20,207.20 -3.20,203.20 7.20,203.20 5.98,203.31 4.98,203.64 4.20,204.20 3.64,204.98 3.31,205.98"/>
    </edge>
    <edge id=":w_c1" function="crossing" crossingEdges="w_c c_w">
        <lane id=":w_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="5.20,196.80 5.20,203.20" outlineShape="7.20,196.70 7.20,203.30 3.20,207.20 5.20,207.20 7.20,205.20 7.20,203.40 3.20,207.20 3.20,192.80 3.31,194.02 3.64,195.02 4.20,195.80 4.98,196.36 5.98,196.69"/>
    </edge>
    <edge id=":w_c2" function="crossing" crossingEdges="w_sw sw_w">
        <lane id=":w_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="-3.20,194.80 3.20,194.80" outlineShape="-3.20,192.80 3.20,192.80 3.31,194.02 3.64,195.02 4.20,195.80 4.98,196.36 5.31,196.47 3.20,196.80 -3.20,196.80"/>
    </edge>
    <edge id=":w_w0" function="walkingarea">
        <lane id=":w_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="-3.20,196.80 -3.20,192.80 -5.20,192.80 -5.20,207.20 -3.20,207.20 -3.20,203.20"/>
    </edge>
    <edge id=":w_w1" function="walkingarea">
        <lane id=":w_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="3.20,207.20 5.20,207.20 7.20,205.20 7.20,203.20 5.98,203.31 4.98,203.64 4.20,204.20 3.64,204.98 3.31,205.98"/>
    </edge>
    <edge id=":w_w2" function="walkingarea">
        <lane id=":w_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="7.20,196.80 7.20,194.80 5.20,192.80 3.20,192.80 3.31,194.02 3.64,195.02 4.20,195.80 4.98,196.36 5.98,196.69"/>
    </edge>

    <edge id="c_e" from="c" to="e" priority="-1" type="street">
        <lane id="c_e_0" index="0" allow="pedestrian" speed="13.89" length="185.60" width="2.00" shape="207.20,195.80 392.80,195.80"/>
        <lane id="c_e_1" index="1" disallow="pedestrian" speed="13.89" length="185.60" shape="207.20,198.40 392.80,198.40"/>
    </edge>
    <edge id="c_n" from="c" to="n" priority="-1" type="street">
        <lane id="c_n_0" index="0" allow="pedestrian" speed="13.89" length="185.60" width="2.00" shape="204.20,207.20 204.20,392.80"/>
        <lane id="c_n_1" index="1" disallow="pedestrian" speed="13.89" length="185.60" shape="201.60,207.20 201.60,392.80"/>
    </edge>
    <edge id="c_s" from="c" to="s" priority="-1" type="street">
        <lane id="c_s_0" index="0" allow="pedestrian" speed="13.89" length="185.60" width="2.00" shape="195.80,192.80 195.80,7.20"/>
        <lane id="c_s_1" index="1" disallow="pedestrian" speed="13.89" length="185.60" shape="198.40,192.80 198.40,7.20"/>
    </edge>
    <edge id="c_w" from="c" to="w" priority="-1" type="street">
        <lane id="c_w_0" index="0" allow="pedestrian" speed="13.89" length="185.60" width="2.00" shape="192.80,204.20 7.20,204.20"/>
        <lane id="c_w_1" index="1" disallow="pedestrian" speed="13.89" length="185.60" shape="192.80,201.60 7.20,201.60"/>
    </edge>
    <edge id="e_c" from="e" to="c" priority="-1" type="street">
        <lane id="e_c_0" index="0" allow="pedestrian" speed="13.89" length="185.60" width="2.00" shape="392.80,204.20 207.20,204.20"/>
        <lane id="e_c_1" index="1" disallow="pedestrian" speed="13.89" length="185.60" shape="392.80,201.60 207.20,201.60"/>
    </edge>
    <edge id="e_ne" from="e" to="ne" priority="-1" type="main">
        <lane id="e_ne_0" index="0" allow="pedestrian" speed="13.89" length="187.60" width="2.00" shape="404.20,207.20 404.20,394.80"/>
        <lane id="e_ne_1" index="1" disallow="pedestrian" speed="13.89" length="187.60" shape="401.60,207.20 401.60,394.80"/>
    </edge>
    <edge id="e_se" from="e" to="se" priority="-1" type="main">
        <lane id="e_se_0" index="0" allow="pedestrian" speed="13.89" length="187.60" width="2.00" shape="395.80,192.80 395.80,5.20"/>
        <lane id="e_se_1" index="1" disallow="pedestrian" speed="13.89" length="187.60" shape="398.40,192.80 398.40,5.20"/>
    </edge>
    <edge id="n_c" from="n" to="c" priority="-1" type="street">
        <lane id="n_c_0" index="0" allow="pedestrian" speed="13.89" length="185.60" width="2.00" shape="195.80,392.80 195.80,207.20"/>
        <lane id="n_c_1" index="1" disallow="pedestrian" speed="13.89" length="185.60" shape="198.40,392.80 198.40,207.20"/>
    </edge>
    <edge id="n_ne" from="n" to="ne" priority="-1" type="street">
        <lane id="n_ne_0" index="0" allow="pedestrian" speed="13.89" length="187.60" width="2.00" shape="207.20,395.80 394.80,395.80"/>
        <lane id="n_ne_1" index="1" disallow="pedestrian" speed="13.89" length="187.60" shape="207.20,398.40 394.80,398.40"/>
    </edge>
    <edge id="n_nw" from="n" to="nw" priority="-1" type="street">
        <lane id="n_nw_0" index="0" allow="pedestrian" speed="13.89" length="187.60" width="2.00" shape="192.80,404.20 5.20,404.20"/>
        <lane id="n_nw_1" index="1" disallow="pedestrian" speed="13.89" length="187.60" shape="192.80,401.60 5.20,401.60"/>
    </edge>
    <edge id="ne_e" from="ne" to="e" priority="-1" type="main">
        <lane id="ne_e_0" index="0" allow="pedestrian" speed="13.89" length="187.60" width="2.00" shape="395.80,394.80 395.80,207.20"/>
        <lane id="ne_e_1" index="1" disallow="pedestrian" speed="13.89" length="187.60" shape="398.40,394.80 398.40,207.20"/>
    </edge>
    <edge id="ne_n" from="ne" to="n" priority="-1" type="street">
        <lane id="ne_n_0" index="0" allow="pedestrian" speed="13.89" length="187.60" width="2.00" shape="394.80,404.20 207.20,404.20"/>
        <lane id="ne_n_1" index="1" disallow="pedestrian" speed="13.89" length="187.60" shape="394.80,401.60 207.20,401.60"/>
    </edge>
    <edge id="nw_n" from="nw" to="n" priority="-1" type="street">
        <lane id="nw_n_0" index="0" allow="pedestrian" speed="13.89" length="187.60" width="2.00" shape="5.20,395.80 192.80,395.80"/>
        <lane id="nw_n_1" index="1" disallow="pedestrian" speed="13.89" length="187.60" shape="5.20,398.40 192.80,398.40"/>
    </edge>
    <edge id="nw_w" from="nw" to="w" priority="-1" type="main">
        <lane id="nw_w_0" index="0" allow="pedestrian" speed="13.89" length="187.60" width="2.00" shape="-4.20,394.80 -4.20,207.20"/>
        <lane id="nw_w_1" index="1" disallow="pedestrian" speed="13.89" length="187.60" shape="-1.60,394.80 -1.60,207.20"/>
    </edge>
    <edge id="s_c" from="s" to="c" priority="-1" type="street">
        <lane id="s_c_0" index="0" allow="pedestrian" speed="13.89" length="185.60" width="2.00" shape="204.20,7.20 204.20,192.80"/>
        <lane id="s_c_1" index="1" disallow="pedestrian" speed="13.89" length="185.60" shape="201.60,7.20 201.60,192.80"/>
    </edge>
    <edge id="s_se" from="s" to="se" priority="-1" type="street">
        <lane id="s_se_0" index="0" allow="pedestrian" speed="13.89" length="187.60" width="2.00" shape="207.20,-4.20 394.80,-4.20"/>
        <lane id="s_se_1" index="1" disallow="pedestrian" speed="13.89" length="187.60" shape="207.20,-1.60 394.80,-1.60"/>
    </edge>
    <edge id="s_sw" from="s" to="sw" priority="-1" type="street">
        <lane id="s_sw_0" index="0" allow="pedestrian" speed="13.89" length="187.60" width="2.00" shape="192.80,4.20 5.20,4.20"/>
        <lane id="s_sw_1" index="1" disallow="pedestrian" speed="13.89" length="187.60" shape="192.80,1.60 5.20,1.60"/>
    </edge>
    <edge id="se_e" from="se" to="e" priority="-1" type="main">
        <lane id="se_e_0" index="0" allow="pedestrian" speed="13.89" length="187.60" width="2.00" shape="404.20,5.20 404.20,192.80"/>
        <lane id="se_e_1" index="1" disallow="pedestrian" speed="13.89" length="187.60" shape="401.60,5.20 401.60,192.80"/>
    </edge>
    <edge id="se_s" from="se" to="s" priority="-1" type="street">
        <lane id="se_s_0" index="0" allow="pedestrian" speed="13.89" length="187.60" width="2.00" shape="394.80,4.20 207.20,4.20"/>
        <lane id="se_s_1" index="1" disallow="pedestrian" speed="13.89" length="187.60" shape="394.80,1.60 207.20,1.60"/>
    </edge>
    <edge id="sw_s" from="sw" to="s" priority="-1" type="street">
        <lane id="sw_s_0" index="0" allow="pedestrian" speed="13.89" length="187.60" width="2.00" shape="5.20,-4.20 192.80,-4.20"/>
        <lane id="sw_s_1" index="1" disallow="pedestrian" speed="13.89" length="187.60" shape="5.20,-1.60 192.80,-1.60"/>
    </edge>
    <edge id="sw_w" from="sw" to="w" priority="-1" type="main">
        <lane id="sw_w_0" index="0" allow="pedestrian" speed="13.89" length="187.60" width="2.00" shape="4.20,5.20 4.20,192.80"/>
        <lane id="sw_w_1" index="1" disallow="pedestrian" speed="13.89" length="187.60" shape="1.60,5.20 1.60,192.80"/>
    </edge>
    <edge id="w_c" from="w" to="c" priority="-1" type="street">
        <lane id="w_c_0" index="0" allow="pedestrian" speed="13.89" length="185.60" width="2.00" shape="7.20,195.80 192.80,195.80"/>
        <lane id="w_c_1" index="1" disallow="pedestrian" speed="13.89" length="185.60" shape="7.20,198.40 192.80,198.40"/>
    </edge>
    <edge id="w_nw" from="w" to="nw" priority="-1" type="main">
        <lane id="w_nw_0" index="0" allow="pedestrian" speed="13.89" length="187.60" width="2.00" shape="4.20,207.20 4.20,394.80"/>
        <lane id="w_nw_1" index="1" disallow="pedestrian" speed="13.89" length="187.60" shape="1.60,207.20 1.60,394.80"/>
    </edge>
    <edge id="w_sw" from="w" to="sw" priority="-1" type="main">
        <lane id="w_sw_0" index="0" allow="pedestrian" speed="13.89" length="187.60" width="2.00" shape="-4.20,192.80 -4.20,5.20"/>
        <lane id="w_sw_1" index="1" disallow="pedestrian" speed="13.89" length="187.60" shape="-1.60,192.80 -1.60,5.20"/>
    </edge>

    <tlLogic id="c" type="static" programID="0" offset="0">
        <phase duration="37" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="37" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="s" type="static" programID="0" offset="0">
        <phase duration="37" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="37" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>

    <junction id="c" type="traffic_light" x="200.00" y="200.00" incLanes="n_c_0 n_c_1 e_c_0 e_c_1 s_c_0 s_c_1 w_c_0 w_c_1 :c_w1_0 :c_w2_0 :c_w3_0 :c_w0_0" intLanes=":c_12_0 :c_1_0 :c_13_0 :c_14_0 :c_4_0 :c_15_0 :c_16_0 :c_7_0 :c_17_0 :c_18_0 :c_10_0 :c_19_0 :c_c0_0 :c_c1_0 :c_c2_0 :c_c3_0" shape="194.80,207.20 205.20,207.20 205.42,206.09 205.70,205.70 206.09,205.42 206.59,205.26 207.20,205.20 207.20,194.80 206.09,194.58 205.70,194.30 205.42,193.91 205.26,193.41 205.20,192.80 194.80,192.80 194.58,193.91 194.30,194.30 193.91,194.58 193.41,194.74 192.80,194.80 192.80,205.20 193.91,205.42 194.30,205.70 194.58,206.09 194.74,206.59">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100111100000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110111110000110" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="e" type="priority" x="400.00" y="200.00" incLanes="ne_e_0 ne_e_1 se_e_0 se_e_1 c_e_0 c_e_1 :e_w1_0 :e_w2_0 :e_w0_0" intLanes=":e_6_0 :e_1_0 :e_2_0 :e_7_0 :e_4_0 :e_5_0 :e_c0_0 :e_c1_0 :e_c2_0" shape="394.80,207.20 405.20,207.20 405.20,192.80 394.80,192.80 394.58,193.91 394.30,194.30 393.91,194.58 393.41,194.74 392.80,194.80 392.80,205.20 393.91,205.42 394.30,205.70 394.58,206.09 394.74,206.59">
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
    <junction id="n" type="allway_stop" x="200.00" y="400.00" incLanes="ne_n_0 ne_n_1 c_n_0 c_n_1 nw_n_0 nw_n_1 :n_w1_0 :n_w2_0 :n_w0_0" intLanes=":n_0_0 :n_1_0 :n_2_0 :n_3_0 :n_4_0 :n_5_0 :n_c0_0 :n_c1_0 :n_c2_0" shape="207.20,405.20 207.20,394.80 206.09,394.58 205.70,394.30 205.42,393.91 205.26,393.41 205.20,392.80 194.80,392.80 194.58,393.91 194.30,394.30 193.91,394.58 193.41,394.74 192.80,394.80 192.80,405.20">
        <request index="0" response="000001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000010" foes="110000010" cont="0"/>
        <request index="5" response="000001110" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="ne" type="priority" x="400.00" y="400.00" incLanes="e_ne_0 e_ne_1 n_ne_0 n_ne_1 :ne_w1_0" intLanes=":ne_0_0 :ne_1_0 :ne_c0_0" shape="405.20,394.80 394.80,394.80 394.80,405.20 397.98,404.91 400.58,404.04 402.60,402.60 404.04,400.58 404.91,397.98">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="nw" type="priority" x="0.00" y="400.00" incLanes="n_nw_0 n_nw_1 w_nw_0 w_nw_1 :nw_w1_0" intLanes=":nw_0_0 :nw_1_0 :nw_c0_0" shape="5.20,405.20 5.20,394.80 -5.20,394.80 -4.91,397.98 -4.04,400.58 -2.60,402.60 -0.58,404.04 2.02,404.91">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="s" type="traffic_light" x="200.00" y="0.00" incLanes="c_s_0 c_s_1 se_s_0 se_s_1 sw_s_0 sw_s_1 :s_w1_0 :s_w2_0 :s_w0_0" intLanes=":s_6_0 :s_7_0 :s_8_0 :s_3_0 :s_4_0 :s_9_0 :s_c0_0 :s_c1_0 :s_c2_0" shape="194.80,7.20 205.20,7.20 205.42,6.09 205.70,5.70 206.09,5.42 206.59,5.26 207.20,5.20 207.20,-5.20 192.80,-5.20 192.80,5.20 193.91,5.42 194.30,5.70 194.58,6.09 194.74,6.59">
        <request index="0" response="101001000" foes="101001000" cont="1"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011000000" foes="011100000" cont="1"/>
        <request index="3" response="110000011" foes="110100011" cont="0"/>
        <request index="4" response="110000010" foes="110000010" cont="0"/>
        <request index="5" response="101001110" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="se" type="priority" x="400.00" y="0.00" incLanes="e_se_0 e_se_1 s_se_0 s_se_1 :se_w1_0" intLanes=":se_0_0 :se_1_0 :se_c0_0" shape="394.80,5.20 405.20,5.20 404.91,2.02 404.04,-0.58 402.60,-2.60 400.58,-4.04 397.98,-4.91 394.80,-5.20">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="sw" type="priority" x="0.00" y="0.00" incLanes="w_sw_0 w_sw_1 s_sw_0 s_sw_1 :sw_w1_0" intLanes=":sw_0_0 :sw_1_0 :sw_c0_0" shape="-5.20,5.20 5.20,5.20 5.20,-5.20 2.02,-4.91 -0.58,-4.04 -2.60,-2.60 -4.04,-0.58 -4.91,2.02">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="w" type="priority_stop" x="0.00" y="200.00" incLanes="nw_w_0 nw_w_1 c_w_0 c_w_1 sw_w_0 sw_w_1 :w_w1_0 :w_w2_0 :w_w0_0" intLanes=":w_0_0 :w_6_0 :w_2_0 :w_3_0 :w_7_0 :w_5_0 :w_c0_0 :w_c1_0 :w_c2_0" shape="-5.20,207.20 5.20,207.20 5.42,206.09 5.70,205.70 6.09,205.42 6.59,205.26 7.20,205.20 7.20,194.80 6.09,194.58 5.70,194.30 5.42,193.91 5.26,193.41 5.20,192.80 -5.20,192.80">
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

    <junction id=":c_12_0" type="internal" x="196.80" y="202.88" incLanes=":c_0_0" intLanes=":c_4_0 :c_8_0 :c_c0_0 :c_c3_0"/>
    <junction id=":c_13_0" type="internal" x="199.04" y="203.20" incLanes=":c_2_0 s_c_1" intLanes=":c_4_0 :c_5_0 :c_6_0 :c_7_0 :c_10_0 :c_11_0 :c_c0_0 :c_c1_0"/>
    <junction id=":c_14_0" type="internal" x="202.88" y="203.20" incLanes=":c_3_0" intLanes=":c_7_0 :c_11_0 :c_c0_0 :c_c1_0"/>
    <junction id=":c_15_0" type="internal" x="203.20" y="200.96" incLanes=":c_5_0 w_c_1" intLanes=":c_1_0 :c_2_0 :c_7_0 :c_8_0 :c_9_0 :c_10_0 :c_c1_0 :c_c2_0"/>
    <junction id=":c_16_0" type="internal" x="203.20" y="197.12" incLanes=":c_6_0" intLanes=":c_2_0 :c_10_0 :c_c1_0 :c_c2_0"/>
    <junction id=":c_17_0" type="internal" x="200.96" y="196.80" incLanes=":c_8_0 n_c_1" intLanes=":c_0_0 :c_1_0 :c_4_0 :c_5_0 :c_10_0 :c_11_0 :c_c2_0 :c_c3_0"/>
    <junction id=":c_18_0" type="internal" x="197.12" y="196.80" incLanes=":c_9_0" intLanes=":c_1_0 :c_5_0 :c_c2_0 :c_c3_0"/>
    <junction id=":c_19_0" type="internal" x="196.80" y="199.04" incLanes=":c_11_0 e_c_1" intLanes=":c_1_0 :c_2_0 :c_3_0 :c_4_0 :c_7_0 :c_8_0 :c_c0_0 :c_c3_0"/>
    <junction id=":e_6_0" type="internal" x="396.80" y="202.88" incLanes=":e_0_0" intLanes=":e_3_0 :e_c0_0 :e_c2_0"/>
    <junction id=":e_7_0" type="internal" x="400.96" y="196.80" incLanes=":e_3_0 ne_e_1" intLanes=":e_0_0 :e_1_0 :e_5_0 :e_c1_0 :e_c2_0"/>
    <junction id=":s_6_0" type="internal" x="196.80" y="2.88" incLanes=":s_0_0" intLanes=":s_3_0 :s_c0_0 :s_c2_0"/>
    <junction id=":s_7_0" type="internal" x="203.20" y="-0.96" incLanes=":s_1_0" intLanes=":s_3_0 :s_4_0 :s_5_0 :s_c0_0 :s_c1_0"/>
    <junction id=":s_8_0" type="internal" x="202.88" y="3.20" incLanes=":s_2_0" intLanes=":s_5_0 :s_c0_0 :s_c1_0"/>
    <junction id=":s_9_0" type="internal" x="196.80" y="-0.96" incLanes=":s_5_0 se_s_1" intLanes=":s_1_0 :s_2_0 :s_3_0 :s_c0_0 :s_c2_0"/>
    <junction id=":w_6_0" type="internal" x="-0.96" y="203.20" incLanes=":w_1_0 sw_w_1" intLanes=":w_3_0 :w_4_0 :w_5_0 :w_c0_0 :w_c1_0"/>
    <junction id=":w_7_0" type="internal" x="3.20" y="197.12" incLanes=":w_4_0" intLanes=":w_1_0 :w_c1_0 :w_c2_0"/>

    <connection from="c_e" to="e_se" fromLane="1" toLane="1" via=":e_4_0" dir="r" state="m"/>
    <connection from="c_e" to="e_ne" fromLane="1" toLane="1" via=":e_5_0" dir="l" state="m"/>
    <connection from="c_n" to="n_ne" fromLane="1" toLane="1" via=":n_2_0" dir="r" state="w"/>
    <connection from="c_n" to="n_nw" fromLane="1" toLane="1" via=":n_3_0" dir="l" state="w"/>
    <connection from="c_s" to="s_sw" fromLane="1" toLane="1" via=":s_0_0" tl="s" linkIndex="0" dir="r" state="o"/>
    <connection from="c_s" to="s_se" fromLane="1" toLane="1" via=":s_1_0" tl="s" linkIndex="1" dir="l" state="o"/>
    <connection from="c_w" to="w_nw" fromLane="1" toLane="1" via=":w_2_0" dir="r" state="s"/>
    <connection from="c_w" to="w_sw" fromLane="1" toLane="1" via=":w_3_0" dir="l" state="s"/>
    <connection from="e_c" to="c_n" fromLane="1" toLane="1" via=":c_3_0" tl="c" linkIndex="3" dir="r" state="o"/>
    <connection from="e_c" to="c_w" fromLane="1" toLane="1" via=":c_4_0" tl="c" linkIndex="4" dir="s" state="o"/>
    <connection from="e_c" to="c_s" fromLane="1" toLane="1" via=":c_5_0" tl="c" linkIndex="5" dir="l" state="o"/>
    <connection from="e_ne" to="ne_n" fromLane="1" toLane="1" via=":ne_0_0" dir="l" state="M"/>
    <connection from="e_se" to="se_s" fromLane="1" toLane="1" via=":se_0_0" dir="r" state="M"/>
    <connection from="n_c" to="c_w" fromLane="1" toLane="1" via=":c_0_0" tl="c" linkIndex="0" dir="r" state="o"/>
    <connection from="n_c" to="c_s" fromLane="1" toLane="1" via=":c_1_0" tl="c" linkIndex="1" dir="s" state="o"/>
    <connection from="n_c" to="c_e" fromLane="1" toLane="1" via=":c_2_0" tl="c" linkIndex="2" dir="l" state="o"/>
    <connection from="n_ne" to="ne_e" fromLane="1" toLane="1" via=":ne_1_0" dir="r" state="m"/>
    <connection from="n_nw" to="nw_w" fromLane="1" toLane="1" via=":nw_0_0" dir="l" state="M"/>
    <connection from="ne_e" to="e_c" fromLane="1" toLane="1" via=":e_0_0" dir="r" state="m"/>
    <connection from="ne_e" to="e_se" fromLane="1" toLane="1" via=":e_1_0" dir="s" state="M"/>
    <connection from="ne_n" to="n_nw" fromLane="1" toLane="1" via=":n_0_0" dir="s" state="w"/>
    <connection from="ne_n" to="n_c" fromLane="1" toLane="1" via=":n_1_0" dir="l" state="w"/>
    <connection from="nw_n" to="n_c" fromLane="1" toLane="1" via=":n_4_0" dir="r" state="w"/>
    <connection from="nw_n" to="n_ne" fromLane="1" toLane="1" via=":n_5_0" dir="s" state="w"/>
    <connection from="nw_w" to="w_sw" fromLane="1" toLane="1" via=":w_0_0" dir="s" state="M"/>
    <connection from="nw_w" to="w_c" fromLane="1" toLane="1" via=":w_1_0" dir="l" state="m"/>
    <connection from="s_c" to="c_e" fromLane="1" toLane="1" via=":c_6_0" tl="c" linkIndex="6" dir="r" state="o"/>
    <connection from="s_c" to="c_n" fromLane="1" toLane="1" via=":c_7_0" tl="c" linkIndex="7" dir="s" state="o"/>
    <connection from="s_c" to="c_w" fromLane="1" toLane="1" via=":c_8_0" tl="c" linkIndex="8" dir="l" state="o"/>
    <connection from="s_se" to="se_e" fromLane="1" toLane="1" via=":se_1_0" dir="l" state="m"/>
    <connection from="s_sw" to="sw_w" fromLane="1" toLane="1" via=":sw_1_0" dir="r" state="m"/>
    <connection from="se_e" to="e_ne" fromLane="1" toLane="1" via=":e_2_0" dir="s" state="M"/>
    <connection from="se_e" to="e_c" fromLane="1" toLane="1" via=":e_3_0" dir="l" state="m"/>
    <connection from="se_s" to="s_c" fromLane="1" toLane="1" via=":s_2_0" tl="s" linkIndex="2" dir="r" state="o"/>
    <connection from="se_s" to="s_sw" fromLane="1" toLane="1" via=":s_3_0" tl="s" linkIndex="3" dir="s" state="o"/>
    <connection from="sw_s" to="s_se" fromLane="1" toLane="1" via=":s_4_0" tl="s" linkIndex="4" dir="s" state="o"/>
    <connection from="sw_s" to="s_c" fromLane="1" toLane="1" via=":s_5_0" tl="s" linkIndex="5" dir="l" state="o"/>
    <connection from="sw_w" to="w_c" fromLane="1" toLane="1" via=":w_4_0" dir="r" state="m"/>
    <connection from="sw_w" to="w_nw" fromLane="1" toLane="1" via=":w_5_0" dir="s" state="M"/>
    <connection from="w_c" to="c_s" fromLane="1" toLane="1" via=":c_9_0" tl="c" linkIndex="9" dir="r" state="o"/>
    <connection from="w_c" to="c_e" fromLane="1" toLane="1" via=":c_10_0" tl="c" linkIndex="10" dir="s" state="o"/>
    <connection from="w_c" to="c_n" fromLane="1" toLane="1" via=":c_11_0" tl="c" linkIndex="11" dir="l" state="o"/>
    <connection from="w_nw" to="nw_n" fromLane="1" toLane="1" via=":nw_1_0" dir="r" state="m"/>
    <connection from="w_sw" to="sw_s" fromLane="1" toLane="1" via=":sw_0_0" dir="l" state="M"/>

    <connection from=":c_0" to="c_w" fromLane="0" toLane="1" via=":c_12_0" dir="r" state="m"/>
    <connection from=":c_12" to="c_w" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c_1" to="c_s" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c_2" to="c_e" fromLane="0" toLane="1" via=":c_13_0" dir="l" state="m"/>
    <connection from=":c_13" to="c_e" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c_3" to="c_n" fromLane="0" toLane="1" via=":c_14_0" dir="r" state="m"/>
    <connection from=":c_14" to="c_n" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c_4" to="c_w" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c_5" to="c_s" fromLane="0" toLane="1" via=":c_15_0" dir="l" state="m"/>
    <connection from=":c_15" to="c_s" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c_6" to="c_e" fromLane="0" toLane="1" via=":c_16_0" dir="r" state="m"/>
    <connection from=":c_16" to="c_e" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c_7" to="c_n" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c_8" to="c_w" fromLane="0" toLane="1" via=":c_17_0" dir="l" state="m"/>
    <connection from=":c_17" to="c_w" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c_9" to="c_s" fromLane="0" toLane="1" via=":c_18_0" dir="r" state="m"/>
    <connection from=":c_18" to="c_s" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c_10" to="c_e" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c_11" to="c_n" fromLane="0" toLane="1" via=":c_19_0" dir="l" state="m"/>
    <connection from=":c_19" to="c_n" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":e_0" to="e_c" fromLane="0" toLane="1" via=":e_6_0" dir="r" state="m"/>
    <connection from=":e_6" to="e_c" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":e_1" to="e_se" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":e_2" to="e_ne" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":e_3" to="e_c" fromLane="0" toLane="1" via=":e_7_0" dir="l" state="m"/>
    <connection from=":e_7" to="e_c" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":e_4" to="e_se" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":e_5" to="e_ne" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n_0" to="n_nw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n_1" to="n_c" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n_2" to="n_ne" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n_3" to="n_nw" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":n_4" to="n_c" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":n_5" to="n_ne" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":ne_0" to="ne_n" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":ne_1" to="ne_e" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":nw_0" to="nw_w" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":nw_1" to="nw_n" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":s_0" to="s_sw" fromLane="0" toLane="1" via=":s_6_0" dir="r" state="m"/>
    <connection from=":s_6" to="s_sw" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":s_1" to="s_se" fromLane="0" toLane="1" via=":s_7_0" dir="l" state="m"/>
    <connection from=":s_7" to="s_se" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":s_2" to="s_c" fromLane="0" toLane="1" via=":s_8_0" dir="r" state="m"/>
    <connection from=":s_8" to="s_c" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":s_3" to="s_sw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":s_4" to="s_se" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":s_5" to="s_c" fromLane="0" toLane="1" via=":s_9_0" dir="l" state="m"/>
    <connection from=":s_9" to="s_c" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":se_0" to="se_s" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":se_1" to="se_e" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":sw_0" to="sw_s" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":sw_1" to="sw_w" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":w_0" to="w_sw" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":w_1" to="w_c" fromLane="0" toLane="1" via=":w_6_0" dir="l" state="m"/>
    <connection from=":w_6" to="w_c" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":w_2" to="w_nw" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":w_3" to="w_sw" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":w_4" to="w_c" fromLane="0" toLane="1" via=":w_7_0" dir="r" state="m"/>
    <connection from=":w_7" to="w_c" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":w_5" to="w_nw" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":c_c0" to=":c_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_c1" to=":c_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_c2" to=":c_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_c3" to=":c_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_w0" to=":c_c3" fromLane="0" toLane="0" tl="c" linkIndex="15" dir="s" state="M"/>
    <connection from=":c_w0" to="c_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n_c" to=":c_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_w1" to=":c_c0" fromLane="0" toLane="0" tl="c" linkIndex="12" dir="s" state="M"/>
    <connection from=":c_w1" to="c_n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_c" to=":c_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_w2" to=":c_c1" fromLane="0" toLane="0" tl="c" linkIndex="13" dir="s" state="M"/>
    <connection from=":c_w2" to="c_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s_c" to=":c_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_w3" to=":c_c2" fromLane="0" toLane="0" tl="c" linkIndex="14" dir="s" state="M"/>
    <connection from=":c_w3" to="c_s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="w_c" to=":c_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e_c0" to=":e_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e_c1" to=":e_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e_c2" to=":e_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e_w0" to=":e_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":e_w0" to="e_c" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ne_e" to=":e_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e_w1" to=":e_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":e_w1" to="e_ne" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="se_e" to=":e_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":e_w2" to=":e_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":e_w2" to="e_se" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c_e" to=":e_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_c0" to=":n_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_c1" to=":n_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_c2" to=":n_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_w0" to=":n_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n_w0" to="n_nw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ne_n" to=":n_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_w1" to=":n_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n_w1" to="n_ne" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c_n" to=":n_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n_w2" to=":n_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":n_w2" to="n_c" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nw_n" to=":n_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ne_c0" to=":ne_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ne_w0" to="ne_n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_ne" to=":ne_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ne_w1" to=":ne_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":ne_w1" to="ne_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n_ne" to=":ne_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nw_c0" to=":nw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nw_w0" to="nw_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n_nw" to=":nw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":nw_w1" to=":nw_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":nw_w1" to="nw_n" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="w_nw" to=":nw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s_c0" to=":s_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s_c1" to=":s_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s_c2" to=":s_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s_w0" to=":s_c2" fromLane="0" toLane="0" tl="s" linkIndex="8" dir="s" state="M"/>
    <connection from=":s_w0" to="s_sw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c_s" to=":s_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s_w1" to=":s_c0" fromLane="0" toLane="0" tl="s" linkIndex="6" dir="s" state="M"/>
    <connection from=":s_w1" to="s_c" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="se_s" to=":s_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s_w2" to=":s_c1" fromLane="0" toLane="0" tl="s" linkIndex="7" dir="s" state="M"/>
    <connection from=":s_w2" to="s_se" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sw_s" to=":s_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":se_c0" to=":se_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":se_w0" to="se_s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_se" to=":se_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":se_w1" to=":se_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":se_w1" to="se_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s_se" to=":se_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sw_c0" to=":sw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sw_w0" to="sw_s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="w_sw" to=":sw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sw_w1" to=":sw_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":sw_w1" to="sw_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s_sw" to=":sw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w_c0" to=":w_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w_c1" to=":w_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w_c2" to=":w_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w_w0" to=":w_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":w_w0" to="w_sw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="nw_w" to=":w_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w_w1" to=":w_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":w_w1" to="w_nw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c_w" to=":w_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":w_w2" to=":w_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":w_w2" to="w_c" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="sw_w" to=":w_w2" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
