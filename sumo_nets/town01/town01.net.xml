<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T05:47:21.715183+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="town01.nod.xml"/>
        <edge-files value="town01.edg.xml"/>
        <type-files value="town01.typ.xml"/>
    </input>

    <output>
        <output-file value="/work/main/sumo_nets/town01/town01.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,400.00,400.00" origBoundary="0.00,0.00,400.00,400.00" projParameter="!"/>

    <type id="main" priority="3" numLanes="1" speed="13.89" width="3.50"/>
    <type id="street" priority="2" numLanes="1" speed="13.89" width="3.50"/>

    <edge id=":c_0" function="internal">
        <lane id=":c_0_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="198.25,212.50 197.58,207.80 195.56,204.44 192.20,202.42 191.50,202.32"/>
    </edge>
    <edge id=":c_1" function="internal">
        <lane id=":c_1_0" index="0" disallow="pedestrian" speed="13.89" length="25.00" width="3.50" shape="198.25,212.50 198.25,187.50"/>
    </edge>
    <edge id=":c_2" function="internal">
        <lane id=":c_2_0" index="0" disallow="pedestrian" speed="10.07" length="6.07" width="3.50" shape="198.25,212.50 199.11,206.49"/>
    </edge>
    <edge id=":c_12" function="internal">
        <lane id=":c_12_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="191.50,202.32 187.50,201.75"/>
    </edge>
    <edge id=":c_13" function="internal">
        <lane id=":c_13_0" index="0" disallow="pedestrian" speed="10.07" length="16.91" width="3.50" shape="199.11,206.49 199.14,206.27 201.81,201.81 206.27,199.14 212.50,198.25"/>
    </edge>
    <edge id=":c_3" function="internal">
        <lane id=":c_3_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="212.50,201.75 207.80,202.42 204.44,204.44 202.42,207.80 202.32,208.50"/>
    </edge>
    <edge id=":c_4" function="internal">
        <lane id=":c_4_0" index="0" disallow="pedestrian" speed="13.89" length="25.00" width="3.50" shape="212.50,201.75 187.50,201.75"/>
    </edge>
    <edge id=":c_5" function="internal">
        <lane id=":c_5_0" index="0" disallow="pedestrian" speed="10.07" length="6.07" width="3.50" shape="212.50,201.75 206.49,200.89"/>
    </edge>
    <edge id=":c_14" function="internal">
        <lane id=":c_14_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="202.32,208.50 201.75,212.50"/>
    </edge>
    <edge id=":c_15" function="internal">
        <lane id=":c_15_0" index="0" disallow="pedestrian" speed="10.07" length="16.91" width="3.50" shape="206.49,200.89 206.27,200.86 201.81,198.19 199.14,193.73 198.25,187.50"/>
    </edge>
    <edge id=":c_6" function="internal">
        <lane id=":c_6_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="201.75,187.50 202.42,192.20 204.44,195.56 207.80,197.58 208.50,197.68"/>
    </edge>
    <edge id=":c_7" function="internal">
        <lane id=":c_7_0" index="0" disallow="pedestrian" speed="13.89" length="25.00" width="3.50" shape="201.75,187.50 201.75,212.50"/>
    </edge>
    <edge id=":c_8" function="internal">
        <lane id=":c_8_0" index="0" disallow="pedestrian" speed="10.07" length="6.07" width="3.50" shape="201.75,187.50 200.89,193.51"/>
    </edge>
    <edge id=":c_16" function="internal">
        <lane id=":c_16_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="208.50,197.68 212.50,198.25"/>
    </edge>
    <edge id=":c_17" function="internal">
        <lane id=":c_17_0" index="0" disallow="pedestrian" speed="10.07" length="16.91" width="3.50" shape="200.89,193.51 200.86,193.73 198.19,198.19 193.73,200.86 187.50,201.75"/>
    </edge>
    <edge id=":c_9" function="internal">
        <lane id=":c_9_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="187.50,198.25 192.20,197.58 195.56,195.56 197.58,192.20 197.68,191.50"/>
    </edge>
    <edge id=":c_10" function="internal">
        <lane id=":c_10_0" index="0" disallow="pedestrian" speed="13.89" length="25.00" width="3.50" shape="187.50,198.25 212.50,198.25"/>
    </edge>
    <edge id=":c_11" function="internal">
        <lane id=":c_11_0" index="0" disallow="pedestrian" speed="10.07" length="6.07" width="3.50" shape="187.50,198.25 193.51,199.11"/>
    </edge>
    <edge id=":c_18" function="internal">
        <lane id=":c_18_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="197.68,191.50 198.25,187.50"/>
    </edge>
    <edge id=":c_19" function="internal">
        <lane id=":c_19_0" index="0" disallow="pedestrian" speed="10.07" length="16.91" width="3.50" shape="193.51,199.11 193.73,199.14 198.19,201.81 200.86,206.27 201.75,212.50"/>
    </edge>
    <edge id=":c_c0" function="crossing" crossingEdges="c_n n_c">
        <lane id=":c_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="203.50,210.50 196.50,210.50" outlineShape="203.60,212.50 196.40,212.50 196.39,210.61 196.06,208.94 195.88,208.50 204.12,208.50 203.94,208.94 203.61,210.61"/>
    </edge>
    <edge id=":c_c1" function="crossing" crossingEdges="c_e e_c">
        <lane id=":c_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="210.50,196.50 210.50,203.50" outlineShape="212.50,196.40 212.50,203.60 210.61,203.61 208.94,203.94 208.50,204.12 208.50,195.88 208.94,196.06 210.61,196.39"/>
    </edge>
    <edge id=":c_c2" function="crossing" crossingEdges="c_s s_c">
        <lane id=":c_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="196.50,189.50 203.50,189.50" outlineShape="196.40,187.50 203.60,187.50 203.61,189.39 203.94,191.06 204.12,191.50 195.88,191.50 196.06,191.06 196.39,189.39"/>
    </edge>
    <edge id=":c_c3" function="crossing" crossingEdges="c_w w_c">
        <lane id=":c_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="189.50,203.50 189.50,196.50" outlineShape="187.50,203.60 187.50,196.40 189.39,196.39 191.06,196.06 191.50,195.88 191.50,204.12 191.06,203.94 189.39,203.61"/>
    </edge>
    <edge id=":c_w0" function="walkingarea">
        <lane id=":c_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="187.50,203.50 187.50,205.50 194.50,212.50 196.50,212.50 196.39,210.61 196.06,208.94 195.50,207.50 194.72,206.28 193.72,205.28 192.50,204.50 191.06,203.94 189.39,203.61"/>
    </edge>
    <edge id=":c_w1" function="walkingarea">
        <lane id=":c_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="203.50,212.50 205.50,212.50 212.50,205.50 212.50,203.50 210.61,203.61 208.94,203.94 207.50,204.50 206.28,205.28 205.28,206.28 204.50,207.50 203.94,208.94 203.61,210.61"/>
    </edge>
    <edge id=":c_w2" function="walkingarea">
        <lane id=":c_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="212.50,196.50 212.50,194.50 205.50,187.50 203.50,187.50 203.61,189.39 203.94,191.06 204.50,192.50 205.28,193.72 206.28,194.72 207.50,195.50 208.94,196.06 210.61,196.39"/>
    </edge>
    <edge id=":c_w3" function="walkingarea">
        <lane id=":c_w3_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="196.50,187.50 194.50,187.50 187.50,194.50 187.50,196.50 189.39,196.39 191.06,196.06 192.50,195.50 193.72,194.72 194.72,193.72 195.50,192.50 196.06,191.06 196.39,189.39"/>
    </edge>
    <edge id=":e_0" function="internal">
        <lane id=":e_0_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="398.25,212.50 397.58,207.80 395.56,204.44 392.20,202.42 391.50,202.32"/>
    </edge>
    <edge id=":e_1" function="internal">
        <lane id=":e_1_0" index="0" disallow="pedestrian" speed="13.89" length="25.00" width="3.50" shape="398.25,212.50 398.25,187.50"/>
    </edge>
    <edge id=":e_6" function="internal">
        <lane id=":e_6_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="391.50,202.32 387.50,201.75"/>
    </edge>
    <edge id=":e_2" function="internal">
        <lane id=":e_2_0" index="0" disallow="pedestrian" speed="13.89" length="25.00" width="3.50" shape="401.75,187.50 401.75,212.50"/>
    </edge>
    <edge id=":e_3" function="internal">
        <lane id=":e_3_0" index="0" disallow="pedestrian" speed="10.07" length="6.07" width="3.50" shape="401.75,187.50 400.89,193.51"/>
    </edge>
    <edge id=":e_7" function="internal">
        <lane id=":e_7_0" index="0" disallow="pedestrian" speed="10.07" length="16.91" width="3.50" shape="400.89,193.51 400.86,193.73 398.19,198.19 393.73,200.86 387.50,201.75"/>
    </edge>
    <edge id=":e_4" function="internal">
        <lane id=":e_4_0" index="0" disallow="pedestrian" speed="8.81" length="17.34" width="3.50" shape="387.50,198.25 392.20,197.58 395.56,195.56 397.58,192.20 398.25,187.50"/>
    </edge>
    <edge id=":e_5" function="internal">
        <lane id=":e_5_0" index="0" disallow="pedestrian" speed="10.07" length="22.98" width="3.50" shape="387.50,198.25 393.73,199.14 398.19,201.81 400.86,206.27 401.75,212.50"/>
    </edge>
    <edge id=":e_c0" function="crossing" crossingEdges="e_ne ne_e">
        <lane id=":e_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="403.50,210.50 396.50,210.50" outlineShape="403.50,212.50 396.50,212.50 396.39,210.61 396.06,208.94 395.88,208.50 403.50,208.50"/>
    </edge>
    <edge id=":e_c1" function="crossing" crossingEdges="e_se se_e">
        <lane id=":e_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="396.50,189.50 403.50,189.50" outlineShape="396.50,187.50 403.50,187.50 403.50,191.50 395.88,191.50 396.06,191.06 396.39,189.39"/>
    </edge>
    <edge id=":e_c2" function="crossing" crossingEdges="e_c c_e">
        <lane id=":e_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="389.50,203.50 389.50,196.50" outlineShape="387.50,203.60 387.50,196.40 389.39,196.39 391.06,196.06 391.50,195.88 391.50,204.12 391.06,203.94 389.39,203.61"/>
    </edge>
    <edge id=":e_w0" function="walkingarea">
        <lane id=":e_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="387.50,203.50 387.50,205.50 394.50,212.50 396.50,212.50 396.39,210.61 396.06,208.94 395.50,207.50 394.72,206.28 393.72,205.28 392.50,204.50 391.06,203.94 389.39,203.61"/>
    </edge>
    <edge id=":e_w1" function="walkingarea">
        <lane id=":e_w1_0" index="0" allow="pedestrian" speed="2.78" length="16.09" width="4.00" shape="403.50,208.50 403.50,212.50 405.50,212.50 405.50,187.50 403.50,187.50 403.50,191.50"/>
    </edge>
    <edge id=":e_w2" function="walkingarea">
        <lane id=":e_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="396.50,187.50 394.50,187.50 387.50,194.50 387.50,196.50 389.39,196.39 391.06,196.06 392.50,195.50 393.72,194.72 394.72,193.72 395.50,192.50 396.06,191.06 396.39,189.39"/>
    </edge>
    <edge id=":n_0" function="internal">
        <lane id=":n_0_0" index="0" disallow="pedestrian" speed="13.89" length="25.00" width="3.50" shape="212.50,401.75 187.50,401.75"/>
    </edge>
    <edge id=":n_1" function="internal">
        <lane id=":n_1_0" index="0" disallow="pedestrian" speed="10.07" length="22.98" width="3.50" shape="212.50,401.75 206.27,400.86 201.81,398.19 199.14,393.73 198.25,387.50"/>
    </edge>
    <edge id=":n_2" function="internal">
        <lane id=":n_2_0" index="0" disallow="pedestrian" speed="8.81" length="17.34" width="3.50" shape="201.75,387.50 202.42,392.20 204.44,395.56 207.80,397.58 212.50,398.25"/>
    </edge>
    <edge id=":n_3" function="internal">
        <lane id=":n_3_0" index="0" disallow="pedestrian" speed="10.07" length="22.98" width="3.50" shape="201.75,387.50 200.86,393.73 198.19,398.19 193.73,400.86 187.50,401.75"/>
    </edge>
    <edge id=":n_4" function="internal">
        <lane id=":n_4_0" index="0" disallow="pedestrian" speed="8.81" length="17.34" width="3.50" shape="187.50,398.25 192.20,397.58 195.56,395.56 197.58,392.20 198.25,387.50"/>
    </edge>
    <edge id=":n_5" function="internal">
        <lane id=":n_5_0" index="0" disallow="pedestrian" speed="13.89" length="25.00" width="3.50" shape="187.50,398.25 212.50,398.25"/>
    </edge>
    <edge id=":n_c0" function="crossing" crossingEdges="n_ne ne_n">
        <lane id=":n_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="210.50,396.50 210.50,403.50" outlineShape="212.50,396.50 212.50,403.50 208.50,403.50 208.50,395.88 208.94,396.06 210.61,396.39"/>
    </edge>
    <edge id=":n_c1" function="crossing" crossingEdges="n_c c_n">
        <lane id=":n_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="196.50,389.50 203.50,389.50" outlineShape="196.40,387.50 203.60,387.50 203.61,389.39 203.94,391.06 204.12,391.50 195.88,391.50 196.06,391.06 196.39,389.39"/>
    </edge>
    <edge id=":n_c2" function="crossing" crossingEdges="n_nw nw_n">
        <lane id=":n_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="189.50,403.50 189.50,396.50" outlineShape="187.50,403.50 187.50,396.50 189.39,396.39 191.06,396.06 191.50,395.88 191.50,403.50"/>
    </edge>
    <edge id=":n_w0" function="walkingarea">
        <lane id=":n_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.09" width="4.00" shape="191.50,403.50 187.50,403.50 187.50,405.50 212.50,405.50 212.50,403.50 208.50,403.50"/>
    </edge>
    <edge id=":n_w1" function="walkingarea">
        <lane id=":n_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="212.50,396.50 212.50,394.50 205.50,387.50 203.50,387.50 203.61,389.39 203.94,391.06 204.50,392.50 205.28,393.72 206.28,394.72 207.50,395.50 208.94,396.06 210.61,396.39"/>
    </edge>
    <edge id=":n_w2" function="walkingarea">
        <lane id=":n_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="196.50,387.50 194.50,387.50 187.50,394.50 187.50,396.50 189.39,396.39 191.06,396.06 192.50,395.50 193.72,394.72 194.72,393.72 195.50,392.50 196.06,391.06 196.39,389.39"/>
    </edge>
    <edge id=":ne_0" function="internal">
        <lane id=":ne_0_0" index="0" disallow="pedestrian" speed="13.89" length="0.94" width="3.50" shape="392.76,392.10 392.58,392.31 392.44,392.44 392.31,392.58 392.10,392.76"/>
    </edge>
    <edge id=":ne_1" function="internal">
        <lane id=":ne_1_0" index="0" disallow="pedestrian" speed="13.89" length="0.49" width="3.50" shape="389.79,390.13 389.90,390.04 389.97,389.97 390.04,389.90 390.13,389.79"/>
    </edge>
    <edge id=":ne_c0" function="crossing" crossingEdges="ne_e e_ne">
        <lane id=":ne_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="387.50,390.14 392.76,394.75" outlineShape="388.82,388.63 394.08,393.25 394.57,395.58 394.73,395.44 394.86,395.32 394.97,395.23 395.06,395.14 395.14,395.06 395.23,394.97 395.32,394.86 395.44,394.73 395.58,394.57 394.15,393.32 391.44,396.26 386.18,391.64 387.65,387.70 388.63,388.82 388.72,388.74"/>
    </edge>
    <edge id=":ne_w0" function="walkingarea">
        <lane id=":ne_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.56" width="4.00" shape="393.25,394.08 394.57,395.58 394.73,395.44 394.86,395.32 394.97,395.23 395.06,395.14 395.14,395.06 395.23,394.97 395.32,394.86 395.44,394.73 395.58,394.57 394.08,393.25 393.96,393.38 393.87,393.49 393.79,393.57 393.72,393.65 393.65,393.72 393.57,393.79 393.49,393.87 393.38,393.96"/>
    </edge>
    <edge id=":ne_w1" function="walkingarea">
        <lane id=":ne_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="388.82,388.63 387.31,387.31 388.63,388.82 388.66,388.79 388.68,388.77 388.70,388.75 388.72,388.74 388.74,388.72 388.75,388.70 388.77,388.68 388.79,388.66"/>
    </edge>
    <edge id=":nw_0" function="internal">
        <lane id=":nw_0_0" index="0" disallow="pedestrian" speed="13.89" length="0.94" width="3.50" shape="7.90,392.76 7.69,392.58 7.56,392.44 7.42,392.31 7.24,392.10"/>
    </edge>
    <edge id=":nw_1" function="internal">
        <lane id=":nw_1_0" index="0" disallow="pedestrian" speed="13.89" length="0.49" width="3.50" shape="9.87,389.79 9.96,389.90 10.03,389.97 10.10,390.04 10.21,390.13"/>
    </edge>
    <edge id=":nw_c0" function="crossing" crossingEdges="nw_n n_nw">
        <lane id=":nw_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="9.86,387.50 5.25,392.76" outlineShape="11.37,388.82 6.75,394.08 4.42,394.57 4.56,394.73 4.68,394.86 4.77,394.97 4.86,395.06 4.94,395.14 5.03,395.23 5.14,395.32 5.27,395.44 5.43,395.58 6.68,394.15 3.74,391.44 8.36,386.18 12.30,387.65 11.18,388.63 11.26,388.72"/>
    </edge>
    <edge id=":nw_w0" function="walkingarea">
        <lane id=":nw_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.56" width="4.00" shape="5.92,393.25 4.42,394.57 4.56,394.73 4.68,394.86 4.77,394.97 4.86,395.06 4.94,395.14 5.03,395.23 5.14,395.32 5.27,395.44 5.43,395.58 6.75,394.08 6.62,393.96 6.51,393.87 6.43,393.79 6.35,393.72 6.28,393.65 6.21,393.57 6.13,393.49 6.04,393.38"/>
    </edge>
    <edge id=":nw_w1" function="walkingarea">
        <lane id=":nw_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="11.37,388.82 12.69,387.31 11.18,388.63 11.21,388.66 11.23,388.68 11.25,388.70 11.26,388.72 11.28,388.74 11.30,388.75 11.32,388.77 11.34,388.79"/>
    </edge>
    <edge id=":s_0" function="internal">
        <lane id=":s_0_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="198.25,12.50 197.58,7.80 195.56,4.44 192.20,2.42 191.50,2.32"/>
    </edge>
    <edge id=":s_1" function="internal">
        <lane id=":s_1_0" index="0" disallow="pedestrian" speed="10.07" length="18.94" width="3.50" shape="198.25,12.50 199.14,6.27 201.81,1.81 206.27,-0.86 208.50,-1.18"/>
    </edge>
    <edge id=":s_6" function="internal">
        <lane id=":s_6_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="191.50,2.32 187.50,1.75"/>
    </edge>
    <edge id=":s_7" function="internal">
        <lane id=":s_7_0" index="0" disallow="pedestrian" speed="10.07" length="4.04" width="3.50" shape="208.50,-1.18 212.50,-1.75"/>
    </edge>
    <edge id=":s_2" function="internal">
        <lane id=":s_2_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="212.50,1.75 207.80,2.42 204.44,4.44 202.42,7.80 202.32,8.50"/>
    </edge>
    <edge id=":s_3" function="internal">
        <lane id=":s_3_0" index="0" disallow="pedestrian" speed="13.89" length="25.00" width="3.50" shape="212.50,1.75 187.50,1.75"/>
    </edge>
    <edge id=":s_8" function="internal">
        <lane id=":s_8_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="202.32,8.50 201.75,12.50"/>
    </edge>
    <edge id=":s_4" function="internal">
        <lane id=":s_4_0" index="0" disallow="pedestrian" speed="13.89" length="25.00" width="3.50" shape="187.50,-1.75 212.50,-1.75"/>
    </edge>
    <edge id=":s_5" function="internal">
        <lane id=":s_5_0" index="0" disallow="pedestrian" speed="10.07" length="6.07" width="3.50" shape="187.50,-1.75 193.51,-0.89"/>
    </edge>
    <edge id=":s_9" function="internal">
        <lane id=":s_9_0" index="0" disallow="pedestrian" speed="10.07" length="16.91" width="3.50" shape="193.51,-0.89 193.73,-0.86 198.19,1.81 200.86,6.27 201.75,12.50"/>
    </edge>
    <edge id=":s_c0" function="crossing" crossingEdges="s_c c_s">
        <lane id=":s_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="203.50,10.50 196.50,10.50" outlineShape="203.60,12.50 196.40,12.50 196.39,10.61 196.06,8.94 195.88,8.50 204.12,8.50 203.94,8.94 203.61,10.61"/>
    </edge>
    <edge id=":s_c1" function="crossing" crossingEdges="s_se se_s">
        <lane id=":s_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="210.50,-3.50 210.50,3.50" outlineShape="212.50,-3.50 212.50,3.50 210.61,3.61 208.94,3.94 208.50,4.12 208.50,-3.50"/>
    </edge>
    <edge id=":s_c2" function="crossing" crossingEdges="s_sw sw_s">
        <lane id=":s_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="189.50,3.50 189.50,-3.50" outlineShape="187.50,3.50 187.50,-3.50 191.50,-3.50 191.50,4.12 191.06,3.94 189.39,3.61"/>
    </edge>
    <edge id=":s_w0" function="walkingarea">
        <lane id=":s_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="187.50,3.50 187.50,5.50 194.50,12.50 196.50,12.50 196.39,10.61 196.06,8.94 195.50,7.50 194.72,6.28 193.72,5.28 192.50,4.50 191.06,3.94 189.39,3.61"/>
    </edge>
    <edge id=":s_w1" function="walkingarea">
        <lane id=":s_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="203.50,12.50 205.50,12.50 212.50,5.50 212.50,3.50 210.61,3.61 208.94,3.94 207.50,4.50 206.28,5.28 205.28,6.28 204.50,7.50 203.94,8.94 203.61,10.61"/>
    </edge>
    <edge id=":s_w2" function="walkingarea">
        <lane id=":s_w2_0" index="0" allow="pedestrian" speed="2.78" length="16.09" width="4.00" shape="208.50,-3.50 212.50,-3.50 212.50,-5.50 187.50,-5.50 187.50,-3.50 191.50,-3.50"/>
    </edge>
    <edge id=":se_0" function="internal">
        <lane id=":se_0_0" index="0" disallow="pedestrian" speed="13.89" length="0.49" width="3.50" shape="390.13,10.21 390.04,10.10 389.97,10.03 389.90,9.96 389.79,9.87"/>
    </edge>
    <edge id=":se_1" function="internal">
        <lane id=":se_1_0" index="0" disallow="pedestrian" speed="13.89" length="0.94" width="3.50" shape="392.10,7.24 392.31,7.42 392.44,7.56 392.58,7.69 392.76,7.90"/>
    </edge>
    <edge id=":se_c0" function="crossing" crossingEdges="se_e e_se">
        <lane id=":se_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="392.76,5.25 387.50,9.86" outlineShape="394.08,6.75 388.82,11.37 387.65,12.30 387.31,12.69 388.74,11.43 386.18,8.36 391.44,3.74 394.57,4.42 393.25,5.92 393.38,6.04 393.49,6.13 393.57,6.21 393.65,6.28 393.79,6.43 393.87,6.51 393.96,6.62"/>
    </edge>
    <edge id=":se_w0" function="walkingarea">
        <lane id=":se_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="388.63,11.18 387.31,12.69 388.82,11.37 388.79,11.34 388.77,11.32 388.75,11.30 388.74,11.28 388.72,11.26 388.70,11.25 388.68,11.23 388.66,11.21"/>
    </edge>
    <edge id=":se_w1" function="walkingarea">
        <lane id=":se_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.56" width="4.00" shape="394.08,6.75 395.58,5.43 395.44,5.27 395.32,5.14 395.23,5.03 395.14,4.94 395.06,4.86 394.97,4.77 394.86,4.68 394.73,4.56 394.57,4.42 393.25,5.92 393.38,6.04 393.49,6.13 393.57,6.21 393.65,6.28 393.72,6.35 393.79,6.43 393.87,6.51 393.96,6.62"/>
    </edge>
    <edge id=":sw_0" function="internal">
        <lane id=":sw_0_0" index="0" disallow="pedestrian" speed="13.89" length="0.49" width="3.50" shape="10.21,9.87 10.10,9.96 10.03,10.03 9.96,10.10 9.87,10.21"/>
    </edge>
    <edge id=":sw_1" function="internal">
        <lane id=":sw_1_0" index="0" disallow="pedestrian" speed="13.89" length="0.94" width="3.50" shape="7.24,7.90 7.42,7.69 7.56,7.56 7.69,7.42 7.90,7.24"/>
    </edge>
    <edge id=":sw_c0" function="crossing" crossingEdges="sw_s s_sw">
        <lane id=":sw_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="5.25,7.24 9.86,12.50" outlineShape="6.75,5.92 11.37,11.18 12.30,12.35 12.69,12.69 11.43,11.26 8.36,13.82 3.74,8.56 4.42,5.43 5.92,6.75 6.04,6.62 6.13,6.51 6.21,6.43 6.28,6.35 6.43,6.21 6.51,6.13 6.62,6.04"/>
    </edge>
    <edge id=":sw_w0" function="walkingarea">
        <lane id=":sw_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.50" width="4.00" shape="11.18,11.37 12.69,12.69 11.37,11.18 11.34,11.21 11.32,11.23 11.30,11.25 11.28,11.26 11.26,11.28 11.25,11.30 11.23,11.32 11.21,11.34"/>
    </edge>
    <edge id=":sw_w1" function="walkingarea">
        <lane id=":sw_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.56" width="4.00" shape="6.75,5.92 5.43,4.42 5.27,4.56 5.14,4.68 5.03,4.77 4.94,4.86 4.86,4.94 4.77,5.03 4.68,5.14 4.56,5.27 4.42,5.43 5.92,6.75 6.04,6.62 6.13,6.51 6.21,6.43 6.28,6.35 6.35,6.28 6.43,6.21 6.51,6.13 6.62,6.04"/>
    </edge>
    <edge id=":w_0" function="internal">
        <lane id=":w_0_0" index="0" disallow="pedestrian" speed="13.89" length="25.00" width="3.50" shape="-1.75,212.50 -1.75,187.50"/>
    </edge>
    <edge id=":w_1" function="internal">
        <lane id=":w_1_0" index="0" disallow="pedestrian" speed="10.07" length="6.07" width="3.50" shape="-1.75,212.50 -0.89,206.49"/>
    </edge>
    <edge id=":w_6" function="internal">
        <lane id=":w_6_0" index="0" disallow="pedestrian" speed="10.07" length="16.91" width="3.50" shape="-0.89,206.49 -0.86,206.27 1.81,201.81 6.27,199.14 12.50,198.25"/>
    </edge>
    <edge id=":w_2" function="internal">
        <lane id=":w_2_0" index="0" disallow="pedestrian" speed="8.81" length="17.34" width="3.50" shape="12.50,201.75 7.80,202.42 4.44,204.44 2.42,207.80 1.75,212.50"/>
    </edge>
    <edge id=":w_3" function="internal">
        <lane id=":w_3_0" index="0" disallow="pedestrian" speed="10.07" length="22.98" width="3.50" shape="12.50,201.75 6.27,200.86 1.81,198.19 -0.86,193.73 -1.75,187.50"/>
    </edge>
    <edge id=":w_4" function="internal">
        <lane id=":w_4_0" index="0" disallow="pedestrian" speed="8.81" length="13.30" width="3.50" shape="1.75,187.50 2.42,192.20 4.44,195.56 7.80,197.58 8.50,197.68"/>
    </edge>
    <edge id=":w_5" function="internal">
        <lane id=":w_5_0" index="0" disallow="pedestrian" speed="13.89" length="25.00" width="3.50" shape="1.75,187.50 1.75,212.50"/>
    </edge>
    <edge id=":w_7" function="internal">
        <lane id=":w_7_0" index="0" disallow="pedestrian" speed="8.81" length="4.04" width="3.50" shape="8.50,197.68 12.50,198.25"/>
    </edge>
    <edge id=":w_c0" function="crossing" crossingEdges="w_nw nw_w">
        <lane id=":w_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.50,210.50 -3.50,210.50" outlineShape="3.50,212.50 -3.50,212.50 -3.50,208.50 4.12,208.50 3.94,208.94 3.61,210.61"/>
    </edge>
    <edge id=":w_c1" function="crossing" crossingEdges="w_c c_w">
        <lane id=":w_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="10.50,196.50 10.50,203.50" outlineShape="12.50,196.40 12.50,203.60 10.61,203.61 8.94,203.94 8.50,204.12 8.50,195.88 8.94,196.06 10.61,196.39"/>
    </edge>
    <edge id=":w_c2" function="crossing" crossingEdges="w_sw sw_w">
        <lane id=":w_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="-3.50,189.50 3.50,189.50" outlineShape="-3.50,187.50 3.50,187.50 3.61,189.39 3.94,191.06 4.12,191.50 -3.50,191.50"/>
    </edge>
    <edge id=":w_w0" function="walkingarea">
        <lane id=":w_w0_0" index="0" allow="pedestrian" speed="2.78" length="16.09" width="4.00" shape="-3.50,191.50 -3.50,187.50 -5.50,187.50 -5.50,212.50 -3.50,212.50 -3.50,208.50"/>
    </edge>
    <edge id=":w_w1" function="walkingarea">
        <lane id=":w_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="3.50,212.50 5.50,212.50 12.50,205.50 12.50,203.50 10.61,203.61 8.94,203.94 7.50,204.50 6.28,205.28 5.28,206.28 4.50,207.50 3.94,208.94 3.61,210.61"/>
    </edge>
    <edge id=":w_w2" function="walkingarea">
        <lane id=":w_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.89" width="4.00" shape="12.50,196.50 12.50,194.50 5.50,187.50 3.50,187.50 3.61,189.39 3.94,191.06 4.50,192.50 5.28,193.72 6.28,194.72 7.50,195.50 8.94,196.06 10.61,196.39"/>
    </edge>

    <edge id="c_e" from="c" to="e" priority="2" type="street">
        <lane id="c_e_0" index="0" allow="pedestrian" speed="13.89" length="175.00" width="2.00" shape="212.50,195.50 387.50,195.50"/>
        <lane id="c_e_1" index="1" disallow="pedestrian" speed="13.89" length="175.00" width="3.50" shape="212.50,198.25 387.50,198.25"/>
    </edge>
    <edge id="c_n" from="c" to="n" priority="2" type="street">
        <lane id="c_n_0" index="0" allow="pedestrian" speed="13.89" length="175.00" width="2.00" shape="204.50,212.50 204.50,387.50"/>
        <lane id="c_n_1" index="1" disallow="pedestrian" speed="13.89" length="175.00" width="3.50" shape="201.75,212.50 201.75,387.50"/>
    </edge>
    <edge id="c_s" from="c" to="s" priority="2" type="street">
        <lane id="c_s_0" index="0" allow="pedestrian" speed="13.89" length="175.00" width="2.00" shape="195.50,187.50 195.50,12.50"/>
        <lane id="c_s_1" index="1" disallow="pedestrian" speed="13.89" length="175.00" width="3.50" shape="198.25,187.50 198.25,12.50"/>
    </edge>
    <edge id="c_w" from="c" to="w" priority="2" type="street">
        <lane id="c_w_0" index="0" allow="pedestrian" speed="13.89" length="175.00" width="2.00" shape="187.50,204.50 12.50,204.50"/>
        <lane id="c_w_1" index="1" disallow="pedestrian" speed="13.89" length="175.00" width="3.50" shape="187.50,201.75 12.50,201.75"/>
    </edge>
    <edge id="e_c" from="e" to="c" priority="2" type="street">
        <lane id="e_c_0" index="0" allow="pedestrian" speed="13.89" length="175.00" width="2.00" shape="387.50,204.50 212.50,204.50"/>
        <lane id="e_c_1" index="1" disallow="pedestrian" speed="13.89" length="175.00" width="3.50" shape="387.50,201.75 212.50,201.75"/>
    </edge>
    <edge id="e_ne" from="e" to="ne" priority="3" type="main" shape="400.00,200.00 400.00,370.00 399.74,373.92 398.98,377.76 397.72,381.48 395.98,385.00 393.80,388.26 391.21,391.21">
        <lane id="e_ne_0" index="0" allow="pedestrian" speed="13.89" length="182.94" width="2.00" shape="404.50,212.50 404.50,370.15 404.21,374.51 403.34,378.92 401.89,383.21 399.88,387.26 397.38,391.01 394.83,393.91"/>
        <lane id="e_ne_1" index="1" disallow="pedestrian" speed="13.89" length="182.94" width="3.50" shape="401.75,212.50 401.75,370.06 401.48,374.15 400.67,378.21 399.34,382.15 397.50,385.88 395.19,389.33 392.76,392.10"/>
    </edge>
    <edge id="e_se" from="e" to="se" priority="3" type="main" shape="400.00,200.00 400.00,30.00 399.74,26.08 398.98,22.24 397.72,18.52 395.98,15.00 393.80,11.74 391.21,8.79">
        <lane id="e_se_0" index="0" allow="pedestrian" speed="13.89" length="178.43" width="2.00" shape="395.50,187.50 395.50,30.15 395.27,26.67 394.62,23.40 393.55,20.25 392.08,17.26 390.22,14.49 388.06,12.03"/>
        <lane id="e_se_1" index="1" disallow="pedestrian" speed="13.89" length="178.43" width="3.50" shape="398.25,187.50 398.25,30.06 398.00,26.31 397.29,22.69 396.10,19.19 394.46,15.88 392.41,12.81 390.13,10.21"/>
    </edge>
    <edge id="n_c" from="n" to="c" priority="2" type="street">
        <lane id="n_c_0" index="0" allow="pedestrian" speed="13.89" length="175.00" width="2.00" shape="195.50,387.50 195.50,212.50"/>
        <lane id="n_c_1" index="1" disallow="pedestrian" speed="13.89" length="175.00" width="3.50" shape="198.25,387.50 198.25,212.50"/>
    </edge>
    <edge id="n_ne" from="n" to="ne" priority="2" type="street" shape="200.00,400.00 370.00,400.00 373.92,399.74 377.76,398.98 381.48,397.72 385.00,395.98 388.26,393.80 391.21,391.21">
        <lane id="n_ne_0" index="0" allow="pedestrian" speed="13.89" length="178.43" width="2.00" shape="212.50,395.50 369.85,395.50 373.33,395.27 376.60,394.62 379.75,393.55 382.74,392.08 385.51,390.22 387.97,388.06"/>
        <lane id="n_ne_1" index="1" disallow="pedestrian" speed="13.89" length="178.43" width="3.50" shape="212.50,398.25 369.94,398.25 373.69,398.00 377.31,397.29 380.81,396.10 384.12,394.46 387.19,392.41 389.79,390.13"/>
    </edge>
    <edge id="n_nw" from="n" to="nw" priority="2" type="street" shape="200.00,400.00 30.00,400.00 26.08,399.74 22.24,398.98 18.52,397.72 15.00,395.98 11.74,393.80 8.79,391.21">
        <lane id="n_nw_0" index="0" allow="pedestrian" speed="13.89" length="182.94" width="2.00" shape="187.50,404.50 29.85,404.50 25.49,404.21 21.08,403.34 16.79,401.89 12.74,399.88 8.99,397.38 6.09,394.83"/>
        <lane id="n_nw_1" index="1" disallow="pedestrian" speed="13.89" length="182.94" width="3.50" shape="187.50,401.75 29.94,401.75 25.85,401.48 21.79,400.67 17.85,399.34 14.12,397.50 10.67,395.19 7.90,392.76"/>
    </edge>
    <edge id="ne_e" from="ne" to="e" priority="3" type="main" shape="391.21,391.21 393.80,388.26 395.98,385.00 397.72,381.48 398.98,377.76 399.74,373.92 400.00,370.00 400.00,200.00">
        <lane id="ne_e_0" index="0" allow="pedestrian" speed="13.89" length="178.43" width="2.00" shape="388.06,387.97 390.22,385.51 392.08,382.74 393.55,379.75 394.62,376.60 395.27,373.33 395.50,369.85 395.50,212.50"/>
        <lane id="ne_e_1" index="1" disallow="pedestrian" speed="13.89" length="178.43" width="3.50" shape="390.13,389.79 392.41,387.19 394.46,384.12 396.10,380.81 397.29,377.31 398.00,373.69 398.25,369.94 398.25,212.50"/>
    </edge>
    <edge id="ne_n" from="ne" to="n" priority="2" type="street" shape="391.21,391.21 388.26,393.80 385.00,395.98 381.48,397.72 377.76,398.98 373.92,399.74 370.00,400.00 200.00,400.00">
        <lane id="ne_n_0" index="0" allow="pedestrian" speed="13.89" length="182.94" width="2.00" shape="393.91,394.83 391.01,397.38 387.26,399.88 383.21,401.89 378.92,403.34 374.51,404.21 370.15,404.50 212.50,404.50"/>
        <lane id="ne_n_1" index="1" disallow="pedestrian" speed="13.89" length="182.94" width="3.50" shape="392.10,392.76 389.33,395.19 385.88,397.50 382.15,399.34 378.21,400.67 374.15,401.48 370.06,401.75 212.50,401.75"/>
    </edge>
    <edge id="nw_n" from="nw" to="n" priority="2" type="street" shape="8.79,391.21 11.74,393.80 15.00,395.98 18.52,397.72 22.24,398.98 26.08,399.74 30.00,400.00 200.00,400.00">
        <lane id="nw_n_0" index="0" allow="pedestrian" speed="13.89" length="178.43" width="2.00" shape="12.03,388.06 14.49,390.22 17.26,392.08 20.25,393.55 23.40,394.62 26.67,395.27 30.15,395.50 187.50,395.50"/>
        <lane id="nw_n_1" index="1" disallow="pedestrian" speed="13.89" length="178.43" width="3.50" shape="10.21,390.13 12.81,392.41 15.88,394.46 19.19,396.10 22.69,397.29 26.31,398.00 30.06,398.25 187.50,398.25"/>
    </edge>
    <edge id="nw_w" from="nw" to="w" priority="3" type="main" shape="8.79,391.21 6.20,388.26 4.02,385.00 2.28,381.48 1.02,377.76 0.26,373.92 0.00,370.00 0.00,200.00">
        <lane id="nw_w_0" index="0" allow="pedestrian" speed="13.89" length="182.94" width="2.00" shape="5.17,393.91 2.62,391.01 0.12,387.26 -1.89,383.21 -3.34,378.92 -4.21,374.51 -4.50,370.15 -4.50,212.50"/>
        <lane id="nw_w_1" index="1" disallow="pedestrian" speed="13.89" length="182.94" width="3.50" shape="7.24,392.10 4.81,389.33 2.50,385.88 0.66,382.15 -0.67,378.21 -1.48,374.15 -1.75,370.06 -1.75,212.50"/>
    </edge>
    <edge id="s_c" from="s" to="c" priority="2" type="street">
        <lane id="s_c_0" index="0" allow="pedestrian" speed="13.89" length="175.00" width="2.00" shape="204.50,12.50 204.50,187.50"/>
        <lane id="s_c_1" index="1" disallow="pedestrian" speed="13.89" length="175.00" width="3.50" shape="201.75,12.50 201.75,187.50"/>
    </edge>
    <edge id="s_se" from="s" to="se" priority="2" type="street" shape="200.00,0.00 370.00,0.00 373.92,0.26 377.76,1.02 381.48,2.28 385.00,4.02 388.26,6.20 391.21,8.79">
        <lane id="s_se_0" index="0" allow="pedestrian" speed="13.89" length="182.94" width="2.00" shape="212.50,-4.50 370.15,-4.50 374.51,-4.21 378.92,-3.34 383.21,-1.89 387.26,0.12 391.01,2.62 393.91,5.17"/>
        <lane id="s_se_1" index="1" disallow="pedestrian" speed="13.89" length="182.94" width="3.50" shape="212.50,-1.75 370.06,-1.75 374.15,-1.48 378.21,-0.67 382.15,0.66 385.88,2.50 389.33,4.81 392.10,7.24"/>
    </edge>
    <edge id="s_sw" from="s" to="sw" priority="2" type="street" shape="200.00,0.00 30.00,0.00 26.08,0.26 22.24,1.02 18.52,2.28 15.00,4.02 11.74,6.20 8.79,8.79">
        <lane id="s_sw_0" index="0" allow="pedestrian" speed="13.89" length="178.43" width="2.00" shape="187.50,4.50 30.15,4.50 26.67,4.73 23.40,5.38 20.25,6.45 17.26,7.92 14.49,9.78 12.03,11.94"/>
        <lane id="s_sw_1" index="1" disallow="pedestrian" speed="13.89" length="178.43" width="3.50" shape="187.50,1.75 30.06,1.75 26.31,2.00 22.69,2.71 19.19,3.90 15.88,5.54 12.81,7.59 10.21,9.87"/>
    </edge>
    <edge id="se_e" from="se" to="e" priority="3" type="main" shape="391.21,8.79 393.80,11.74 395.98,15.00 397.72,18.52 398.98,22.24 399.74,26.08 400.00,30.00 400.00,200.00">
        <lane id="se_e_0" index="0" allow="pedestrian" speed="13.89" length="182.94" width="2.00" shape="394.83,6.09 397.38,8.99 399.88,12.74 401.89,16.79 403.34,21.08 404.21,25.49 404.50,29.85 404.50,187.50"/>
        <lane id="se_e_1" index="1" disallow="pedestrian" speed="13.89" length="182.94" width="3.50" shape="392.76,7.90 395.19,10.67 397.50,14.12 399.34,17.85 400.67,21.79 401.48,25.85 401.75,29.94 401.75,187.50"/>
    </edge>
    <edge id="se_s" from="se" to="s" priority="2" type="street" shape="391.21,8.79 388.26,6.20 385.00,4.02 381.48,2.28 377.76,1.02 373.92,0.26 370.00,0.00 200.00,0.00">
        <lane id="se_s_0" index="0" allow="pedestrian" speed="13.89" length="178.43" width="2.00" shape="387.97,11.94 385.51,9.78 382.74,7.92 379.75,6.45 376.60,5.38 373.33,4.73 369.85,4.50 212.50,4.50"/>
        <lane id="se_s_1" index="1" disallow="pedestrian" speed="13.89" length="178.43" width="3.50" shape="389.79,9.87 387.19,7.59 384.12,5.54 380.81,3.90 377.31,2.71 373.69,2.00 369.94,1.75 212.50,1.75"/>
    </edge>
    <edge id="sw_s" from="sw" to="s" priority="2" type="street" shape="8.79,8.79 11.74,6.20 15.00,4.02 18.52,2.28 22.24,1.02 26.08,0.26 30.00,0.00 200.00,0.00">
        <lane id="sw_s_0" index="0" allow="pedestrian" speed="13.89" length="182.94" width="2.00" shape="6.09,5.17 8.99,2.62 12.74,0.12 16.79,-1.89 21.08,-3.34 25.49,-4.21 29.85,-4.50 187.50,-4.50"/>
        <lane id="sw_s_1" index="1" disallow="pedestrian" speed="13.89" length="182.94" width="3.50" shape="7.90,7.24 10.67,4.81 14.12,2.50 17.85,0.66 21.79,-0.67 25.85,-1.48 29.94,-1.75 187.50,-1.75"/>
    </edge>
    <edge id="sw_w" from="sw" to="w" priority="3" type="main" shape="8.79,8.79 6.20,11.74 4.02,15.00 2.28,18.52 1.02,22.24 0.26,26.08 0.00,30.00 0.00,200.00">
        <lane id="sw_w_0" index="0" allow="pedestrian" speed="13.89" length="178.43" width="2.00" shape="11.94,12.03 9.78,14.49 7.92,17.26 6.45,20.25 5.38,23.40 4.73,26.67 4.50,30.15 4.50,187.50"/>
        <lane id="sw_w_1" index="1" disallow="pedestrian" speed="13.89" length="178.43" width="3.50" shape="9.87,10.21 7.59,12.81 5.54,15.88 3.90,19.19 2.71,22.69 2.00,26.31 1.75,30.06 1.75,187.50"/>
    </edge>
    <edge id="w_c" from="w" to="c" priority="2" type="street">
        <lane id="w_c_0" index="0" allow="pedestrian" speed="13.89" length="175.00" width="2.00" shape="12.50,195.50 187.50,195.50"/>
        <lane id="w_c_1" index="1" disallow="pedestrian" speed="13.89" length="175.00" width="3.50" shape="12.50,198.25 187.50,198.25"/>
    </edge>
    <edge id="w_nw" from="w" to="nw" priority="3" type="main" shape="0.00,200.00 0.00,370.00 0.26,373.92 1.02,377.76 2.28,381.48 4.02,385.00 6.20,388.26 8.79,391.21">
        <lane id="w_nw_0" index="0" allow="pedestrian" speed="13.89" length="178.43" width="2.00" shape="4.50,212.50 4.50,369.85 4.73,373.33 5.38,376.60 6.45,379.75 7.92,382.74 9.78,385.51 11.94,387.97"/>
        <lane id="w_nw_1" index="1" disallow="pedestrian" speed="13.89" length="178.43" width="3.50" shape="1.75,212.50 1.75,369.94 2.00,373.69 2.71,377.31 3.90,380.81 5.54,384.12 7.59,387.19 9.87,389.79"/>
    </edge>
    <edge id="w_sw" from="w" to="sw" priority="3" type="main" shape="0.00,200.00 0.00,30.00 0.26,26.08 1.02,22.24 2.28,18.52 4.02,15.00 6.20,11.74 8.79,8.79">
        <lane id="w_sw_0" index="0" allow="pedestrian" speed="13.89" length="182.94" width="2.00" shape="-4.50,187.50 -4.50,29.85 -4.21,25.49 -3.34,21.08 -1.89,16.79 0.12,12.74 2.62,8.99 5.17,6.09"/>
        <lane id="w_sw_1" index="1" disallow="pedestrian" speed="13.89" length="182.94" width="3.50" shape="-1.75,187.50 -1.75,29.94 -1.48,25.85 -0.67,21.79 0.66,17.85 2.50,14.12 4.81,10.67 7.24,7.90"/>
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

    <junction id="c" type="traffic_light" x="200.00" y="200.00" incLanes="n_c_0 n_c_1 e_c_0 e_c_1 s_c_0 s_c_1 w_c_0 w_c_1 :c_w1_0 :c_w2_0 :c_w3_0 :c_w0_0" intLanes=":c_12_0 :c_1_0 :c_13_0 :c_14_0 :c_4_0 :c_15_0 :c_16_0 :c_7_0 :c_17_0 :c_18_0 :c_10_0 :c_19_0 :c_c0_0 :c_c1_0 :c_c2_0 :c_c3_0" shape="194.50,212.50 205.50,212.50 205.85,209.73 206.28,208.61 206.88,207.66 207.66,206.88 208.61,206.28 209.73,205.85 211.03,205.59 212.50,205.50 212.50,194.50 209.73,194.15 208.61,193.72 207.66,193.12 206.88,192.34 206.28,191.39 205.85,190.27 205.59,188.97 205.50,187.50 194.50,187.50 194.15,190.27 193.72,191.39 193.12,192.34 192.34,193.12 191.39,193.72 190.27,194.15 188.97,194.41 187.50,194.50 187.50,205.50 190.27,205.85 191.39,206.28 192.34,206.88 193.12,207.66 193.72,208.61 194.15,209.73 194.41,211.03" radius="7.00">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="e" type="priority" x="400.00" y="200.00" incLanes="ne_e_0 ne_e_1 se_e_0 se_e_1 c_e_0 c_e_1 :e_w1_0 :e_w2_0 :e_w0_0" intLanes=":e_6_0 :e_1_0 :e_2_0 :e_7_0 :e_4_0 :e_5_0 :e_c0_0 :e_c1_0 :e_c2_0" shape="394.50,212.50 405.50,212.50 405.50,187.50 394.50,187.50 394.15,190.27 393.72,191.39 393.12,192.34 392.34,193.12 391.39,193.72 390.27,194.15 388.97,194.41 387.50,194.50 387.50,205.50 390.27,205.85 391.39,206.28 392.34,206.88 393.12,207.66 393.72,208.61 394.15,209.73 394.41,211.03" radius="7.00">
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
    <junction id="n" type="allway_stop" x="200.00" y="400.00" incLanes="ne_n_0 ne_n_1 c_n_0 c_n_1 nw_n_0 nw_n_1 :n_w1_0 :n_w2_0 :n_w0_0" intLanes=":n_0_0 :n_1_0 :n_2_0 :n_3_0 :n_4_0 :n_5_0 :n_c0_0 :n_c1_0 :n_c2_0" shape="212.50,405.50 212.50,394.50 209.73,394.15 208.61,393.72 207.66,393.12 206.88,392.34 206.28,391.39 205.85,390.27 205.59,388.97 205.50,387.50 194.50,387.50 194.15,390.27 193.72,391.39 193.12,392.34 192.34,393.12 191.39,393.72 190.27,394.15 188.97,394.41 187.50,394.50 187.50,405.50" radius="7.00">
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
    <junction id="ne" type="priority" x="391.21" y="391.21" incLanes="e_ne_0 e_ne_1 n_ne_0 n_ne_1 :ne_w1_0" intLanes=":ne_0_0 :ne_1_0 :ne_c0_0" shape="395.58,394.57 387.31,387.31 394.57,395.58 394.86,395.32 394.97,395.23 395.06,395.14 395.14,395.06 395.23,394.97 395.44,394.73" radius="1.50">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="nw" type="priority" x="8.79" y="391.21" incLanes="n_nw_0 n_nw_1 w_nw_0 w_nw_1 :nw_w1_0" intLanes=":nw_0_0 :nw_1_0 :nw_c0_0" shape="5.43,395.58 12.69,387.31 4.42,394.57 4.68,394.86 4.77,394.97 4.86,395.06 4.94,395.14 5.03,395.23 5.27,395.44" radius="1.50">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="s" type="traffic_light" x="200.00" y="0.00" incLanes="c_s_0 c_s_1 se_s_0 se_s_1 sw_s_0 sw_s_1 :s_w1_0 :s_w2_0 :s_w0_0" intLanes=":s_6_0 :s_7_0 :s_8_0 :s_3_0 :s_4_0 :s_9_0 :s_c0_0 :s_c1_0 :s_c2_0" shape="194.50,12.50 205.50,12.50 205.85,9.73 206.28,8.61 206.88,7.66 207.66,6.88 208.61,6.28 209.73,5.85 211.03,5.59 212.50,5.50 212.50,-5.50 187.50,-5.50 187.50,5.50 190.27,5.85 191.39,6.28 192.34,6.88 193.12,7.66 193.72,8.61 194.15,9.73 194.41,11.03" radius="7.00">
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
    <junction id="se" type="priority" x="391.21" y="8.79" incLanes="e_se_0 e_se_1 s_se_0 s_se_1 :se_w1_0" intLanes=":se_0_0 :se_1_0 :se_c0_0" shape="387.31,12.69 395.58,5.43 395.32,5.14 395.23,5.03 395.14,4.94 395.06,4.86 394.97,4.77 394.73,4.56 394.57,4.42" radius="1.50">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="sw" type="priority" x="8.79" y="8.79" incLanes="s_sw_0 s_sw_1 w_sw_0 w_sw_1 :sw_w1_0" intLanes=":sw_0_0 :sw_1_0 :sw_c0_0" shape="12.69,12.69 5.43,4.42 5.14,4.68 5.03,4.77 4.94,4.86 4.86,4.94 4.77,5.03 4.56,5.27 4.42,5.43" radius="1.50">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="w" type="priority_stop" x="0.00" y="200.00" incLanes="nw_w_0 nw_w_1 c_w_0 c_w_1 sw_w_0 sw_w_1 :w_w1_0 :w_w2_0 :w_w0_0" intLanes=":w_0_0 :w_6_0 :w_2_0 :w_3_0 :w_7_0 :w_5_0 :w_c0_0 :w_c1_0 :w_c2_0" shape="-5.50,212.50 5.50,212.50 5.85,209.73 6.28,208.61 6.88,207.66 7.66,206.88 8.61,206.28 9.73,205.85 11.03,205.59 12.50,205.50 12.50,194.50 9.73,194.15 8.61,193.72 7.66,193.12 6.88,192.34 6.28,191.39 5.85,190.27 5.59,188.97 5.50,187.50 -5.50,187.50" radius="7.00">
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

    <junction id=":c_12_0" type="internal" x="191.50" y="202.32" incLanes=":c_0_0" intLanes=":c_4_0 :c_8_0 :c_c0_0 :c_c3_0"/>
    <junction id=":c_13_0" type="internal" x="199.11" y="206.49" incLanes=":c_2_0 s_c_1" intLanes=":c_4_0 :c_5_0 :c_6_0 :c_7_0 :c_10_0 :c_11_0 :c_c0_0 :c_c1_0"/>
    <junction id=":c_14_0" type="internal" x="202.32" y="208.50" incLanes=":c_3_0" intLanes=":c_7_0 :c_11_0 :c_c0_0 :c_c1_0"/>
    <junction id=":c_15_0" type="internal" x="206.49" y="200.89" incLanes=":c_5_0 w_c_1" intLanes=":c_1_0 :c_2_0 :c_7_0 :c_8_0 :c_9_0 :c_10_0 :c_c1_0 :c_c2_0"/>
    <junction id=":c_16_0" type="internal" x="208.50" y="197.68" incLanes=":c_6_0" intLanes=":c_2_0 :c_10_0 :c_c1_0 :c_c2_0"/>
    <junction id=":c_17_0" type="internal" x="200.89" y="193.51" incLanes=":c_8_0 n_c_1" intLanes=":c_0_0 :c_1_0 :c_4_0 :c_5_0 :c_10_0 :c_11_0 :c_c2_0 :c_c3_0"/>
    <junction id=":c_18_0" type="internal" x="197.68" y="191.50" incLanes=":c_9_0" intLanes=":c_1_0 :c_5_0 :c_c2_0 :c_c3_0"/>
    <junction id=":c_19_0" type="internal" x="193.51" y="199.11" incLanes=":c_11_0 e_c_1" intLanes=":c_1_0 :c_2_0 :c_3_0 :c_4_0 :c_7_0 :c_8_0 :c_c0_0 :c_c3_0"/>
    <junction id=":e_6_0" type="internal" x="391.50" y="202.32" incLanes=":e_0_0" intLanes=":e_3_0 :e_c0_0 :e_c2_0"/>
    <junction id=":e_7_0" type="internal" x="400.89" y="193.51" incLanes=":e_3_0 ne_e_1" intLanes=":e_0_0 :e_1_0 :e_5_0 :e_c1_0 :e_c2_0"/>
    <junction id=":s_6_0" type="internal" x="191.50" y="2.32" incLanes=":s_0_0" intLanes=":s_3_0 :s_c0_0 :s_c2_0"/>
    <junction id=":s_7_0" type="internal" x="208.50" y="-1.18" incLanes=":s_1_0" intLanes=":s_3_0 :s_4_0 :s_5_0 :s_c0_0 :s_c1_0"/>
    <junction id=":s_8_0" type="internal" x="202.32" y="8.50" incLanes=":s_2_0" intLanes=":s_5_0 :s_c0_0 :s_c1_0"/>
    <junction id=":s_9_0" type="internal" x="193.51" y="-0.89" incLanes=":s_5_0 se_s_1" intLanes=":s_1_0 :s_2_0 :s_3_0 :s_c0_0 :s_c2_0"/>
    <junction id=":w_6_0" type="internal" x="-0.89" y="206.49" incLanes=":w_1_0 sw_w_1" intLanes=":w_3_0 :w_4_0 :w_5_0 :w_c0_0 :w_c1_0"/>
    <junction id=":w_7_0" type="internal" x="8.50" y="197.68" incLanes=":w_4_0" intLanes=":w_1_0 :w_c1_0 :w_c2_0"/>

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
    <connection from="e_ne" to="ne_n" fromLane="1" toLane="1" via=":ne_0_0" dir="s" state="M"/>
    <connection from="e_se" to="se_s" fromLane="1" toLane="1" via=":se_0_0" dir="s" state="M"/>
    <connection from="n_c" to="c_w" fromLane="1" toLane="1" via=":c_0_0" tl="c" linkIndex="0" dir="r" state="o"/>
    <connection from="n_c" to="c_s" fromLane="1" toLane="1" via=":c_1_0" tl="c" linkIndex="1" dir="s" state="o"/>
    <connection from="n_c" to="c_e" fromLane="1" toLane="1" via=":c_2_0" tl="c" linkIndex="2" dir="l" state="o"/>
    <connection from="n_ne" to="ne_e" fromLane="1" toLane="1" via=":ne_1_0" dir="s" state="M"/>
    <connection from="n_nw" to="nw_w" fromLane="1" toLane="1" via=":nw_0_0" dir="s" state="M"/>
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
    <connection from="s_se" to="se_e" fromLane="1" toLane="1" via=":se_1_0" dir="s" state="M"/>
    <connection from="s_sw" to="sw_w" fromLane="1" toLane="1" via=":sw_0_0" dir="s" state="M"/>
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
    <connection from="w_nw" to="nw_n" fromLane="1" toLane="1" via=":nw_1_0" dir="s" state="M"/>
    <connection from="w_sw" to="sw_s" fromLane="1" toLane="1" via=":sw_1_0" dir="s" state="M"/>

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
    <connection from=":ne_0" to="ne_n" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":ne_1" to="ne_e" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":nw_0" to="nw_w" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":nw_1" to="nw_n" fromLane="0" toLane="1" dir="s" state="M"/>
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
    <connection from=":se_0" to="se_s" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":se_1" to="se_e" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":sw_0" to="sw_w" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":sw_1" to="sw_s" fromLane="0" toLane="1" dir="s" state="M"/>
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
    <connection from=":sw_w0" to="sw_w" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s_sw" to=":sw_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":sw_w1" to=":sw_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":sw_w1" to="sw_s" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="w_sw" to=":sw_w1" fromLane="0" toLane="0" dir="s" state="M"/>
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
