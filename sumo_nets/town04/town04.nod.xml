<?xml version="1.0" encoding="UTF-8"?>
<!-- Town04 "Ringway": a motorway loop with two diamond interchanges.
     The loop is a stadium: straights along y = 60 and y = 660 from x = 300 to
     1100, half circles of 300 m radius around (300, 360) and (1100, 360).
     Both carriageways follow the same centre line (each edge puts its lanes
     to the right of it), three lanes each way, with a deceleration lane
     before each exit and an acceleration lane after each entry.
     A local street (x = 700) passes under the motorway at both interchanges;
     all four ramp terminals are signalised. Inside the loop is a small grid
     of local streets. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="itd" x="370.0" y="660.0" type="priority"/>   <!-- inner, top: deceleration lane starts -->
    <node id="itx" x="450.0" y="660.0" type="priority"/>   <!-- inner, top: exit ramp leaves -->
    <node id="itm" x="900.0" y="660.0" type="priority"/>   <!-- inner, top: entry ramp joins (acceleration lane) -->
    <node id="ita" x="1100.0" y="660.0" type="priority"/>   <!-- inner, top: acceleration lane ends -->
    <node id="ibd" x="1030.0" y="60.0" type="priority"/>   <!-- inner, bottom: deceleration lane starts -->
    <node id="ibx" x="950.0" y="60.0" type="priority"/>   <!-- inner, bottom: exit ramp leaves -->
    <node id="ibm" x="500.0" y="60.0" type="priority"/>   <!-- inner, bottom: entry ramp joins -->
    <node id="iba" x="300.0" y="60.0" type="priority"/>   <!-- inner, bottom: acceleration lane ends -->
    <node id="otd" x="1030.0" y="660.0" type="priority"/>   <!-- outer, top: deceleration lane starts -->
    <node id="otx" x="950.0" y="660.0" type="priority"/>   <!-- outer, top: exit ramp leaves -->
    <node id="otm" x="500.0" y="660.0" type="priority"/>   <!-- outer, top: entry ramp joins -->
    <node id="ota" x="300.0" y="660.0" type="priority"/>   <!-- outer, top: acceleration lane ends -->
    <node id="obd" x="370.0" y="60.0" type="priority"/>   <!-- outer, bottom: deceleration lane starts -->
    <node id="obx" x="450.0" y="60.0" type="priority"/>   <!-- outer, bottom: exit ramp leaves -->
    <node id="obm" x="900.0" y="60.0" type="priority"/>   <!-- outer, bottom: entry ramp joins -->
    <node id="oba" x="1100.0" y="60.0" type="priority"/>   <!-- outer, bottom: acceleration lane ends -->

    <node id="ot" x="700.0" y="720.0" type="traffic_light"/>  <!-- north ramp terminal (outer carriageway ramps), T -->
    <node id="it" x="700.0" y="600.0" type="traffic_light"/>  <!-- inner top ramp terminal (inner carriageway ramps), 4-way -->
    <node id="ib" x="700.0" y="120.0" type="traffic_light"/>  <!-- inner bottom ramp terminal, 4-way -->
    <node id="ob" x="700.0" y="0.0" type="traffic_light"/>  <!-- south ramp terminal, T -->
    <node id="cn" x="700.0" y="510.0" type="priority"/>
    <node id="cc" x="700.0" y="360.0" type="traffic_light"/>  <!-- central crossroads -->
    <node id="cs" x="700.0" y="210.0" type="priority"/>
    <node id="wn" x="450.0" y="510.0" type="priority"/>
    <node id="wc" x="450.0" y="360.0" type="priority"/>
    <node id="ws" x="450.0" y="210.0" type="priority"/>
    <node id="en" x="950.0" y="510.0" type="priority"/>
    <node id="ec" x="950.0" y="360.0" type="priority"/>
    <node id="es" x="950.0" y="210.0" type="priority"/>
</nodes>
