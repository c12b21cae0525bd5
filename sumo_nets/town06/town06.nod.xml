<?xml version="1.0" encoding="UTF-8"?>
<!-- Town06 "Castleford Road": a 1.4 km arterial, two lanes each way, with a
     signalised T at each of a0 and a1, a signalised crossroads with left-turn
     pockets (a2), a stop-controlled side street (a3) and a Y-fork (a4). A
     collector road to the north and a local street to the south close the
     loops so every street can be reached from every other. Pedestrians cross
     the 50 km/h roads at the signals only (crossings.guess.speed-threshold);
     side streets have unsignalised crossings. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">

    <!-- the arterial (y = 300), west to east -->
    <node id="a0" x="0.0" y="300.0" type="traffic_light"/>  <!-- signalised T at the west end -->
    <node id="a1" x="250.0" y="300.0" type="traffic_light"/>  <!-- signalised T (side street north) -->
    <node id="a2w" x="510.0" y="300.0" type="priority"/>  <!-- left-turn pocket opens (eastbound) -->
    <node id="a2" x="600.0" y="300.0" type="traffic_light"/>  <!-- signalised crossroads with left-turn lanes -->
    <node id="a2e" x="690.0" y="300.0" type="priority"/>  <!-- left-turn pocket opens (westbound) -->
    <node id="a3" x="900.0" y="300.0" type="priority_stop"/>  <!-- T: the side street from the south stops -->
    <node id="a4" x="1150.0" y="300.0" type="priority"/>  <!-- Y: a branch forks off north-east at 20 degrees -->
    <node id="a5" x="1400.0" y="300.0" type="priority"/>  <!-- T at the east end -->

    <!-- collector road north (y = 650) -->
    <node id="n0" x="0.0" y="650.0" type="priority"/>
    <node id="n1" x="250.0" y="650.0" type="priority"/>
    <node id="cn" x="600.0" y="650.0" type="priority"/>
    <node id="n4" x="1280.0" y="650.0" type="priority"/>  <!-- the Y branch ends here -->
    <node id="n5" x="1400.0" y="650.0" type="priority"/>

    <!-- local street south (y = 0) -->
    <node id="s0" x="0.0" y="0.0" type="priority"/>
    <node id="cs" x="600.0" y="0.0" type="priority"/>
    <node id="s3" x="900.0" y="0.0" type="priority"/>
    <node id="s5" x="1400.0" y="0.0" type="priority"/>
</nodes>
