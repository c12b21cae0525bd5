<?xml version="1.0" encoding="UTF-8"?>
<!-- Lane connections on the motorway of Town04 (netconvert would otherwise
     add the auxiliary lanes on the left). Lane 0 is the rightmost lane.
     - deceleration lane start: lane 0 splits into lanes 0 and 1
     - exit: the auxiliary lane 0 leads onto the ramp only
     - entry: the ramp becomes the acceleration lane 0
     - acceleration lane end: lane 0 ends; cars merge left before it -->
<connections xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/connections_file.xsd">

    <!-- it: inner carriageway, north interchange -->
    <connection from="iba_itd" to="itd_itx" fromLane="0" toLane="0"/>
    <connection from="iba_itd" to="itd_itx" fromLane="0" toLane="1"/>
    <connection from="iba_itd" to="itd_itx" fromLane="1" toLane="2"/>
    <connection from="iba_itd" to="itd_itx" fromLane="2" toLane="3"/>
    <connection from="itd_itx" to="itx_it" fromLane="0" toLane="0"/>
    <connection from="itd_itx" to="itx_itm" fromLane="1" toLane="0"/>
    <connection from="itd_itx" to="itx_itm" fromLane="2" toLane="1"/>
    <connection from="itd_itx" to="itx_itm" fromLane="3" toLane="2"/>
    <connection from="itx_itm" to="itm_ita" fromLane="0" toLane="1"/>
    <connection from="itx_itm" to="itm_ita" fromLane="1" toLane="2"/>
    <connection from="itx_itm" to="itm_ita" fromLane="2" toLane="3"/>
    <connection from="it_itm" to="itm_ita" fromLane="0" toLane="0"/>
    <connection from="itm_ita" to="ita_ibd" fromLane="1" toLane="0"/>
    <connection from="itm_ita" to="ita_ibd" fromLane="2" toLane="1"/>
    <connection from="itm_ita" to="ita_ibd" fromLane="3" toLane="2"/>

    <!-- ib: inner carriageway, south interchange -->
    <connection from="ita_ibd" to="ibd_ibx" fromLane="0" toLane="0"/>
    <connection from="ita_ibd" to="ibd_ibx" fromLane="0" toLane="1"/>
    <connection from="ita_ibd" to="ibd_ibx" fromLane="1" toLane="2"/>
    <connection from="ita_ibd" to="ibd_ibx" fromLane="2" toLane="3"/>
    <connection from="ibd_ibx" to="ibx_ib" fromLane="0" toLane="0"/>
    <connection from="ibd_ibx" to="ibx_ibm" fromLane="1" toLane="0"/>
    <connection from="ibd_ibx" to="ibx_ibm" fromLane="2" toLane="1"/>
    <connection from="ibd_ibx" to="ibx_ibm" fromLane="3" toLane="2"/>
    <connection from="ibx_ibm" to="ibm_iba" fromLane="0" toLane="1"/>
    <connection from="ibx_ibm" to="ibm_iba" fromLane="1" toLane="2"/>
    <connection from="ibx_ibm" to="ibm_iba" fromLane="2" toLane="3"/>
    <connection from="ib_ibm" to="ibm_iba" fromLane="0" toLane="0"/>
    <connection from="ibm_iba" to="iba_itd" fromLane="1" toLane="0"/>
    <connection from="ibm_iba" to="iba_itd" fromLane="2" toLane="1"/>
    <connection from="ibm_iba" to="iba_itd" fromLane="3" toLane="2"/>

    <!-- ot: outer carriageway, north interchange -->
    <connection from="oba_otd" to="otd_otx" fromLane="0" toLane="0"/>
    <connection from="oba_otd" to="otd_otx" fromLane="0" toLane="1"/>
    <connection from="oba_otd" to="otd_otx" fromLane="1" toLane="2"/>
    <connection from="oba_otd" to="otd_otx" fromLane="2" toLane="3"/>
    <connection from="otd_otx" to="otx_ot" fromLane="0" toLane="0"/>
    <connection from="otd_otx" to="otx_otm" fromLane="1" toLane="0"/>
    <connection from="otd_otx" to="otx_otm" fromLane="2" toLane="1"/>
    <connection from="otd_otx" to="otx_otm" fromLane="3" toLane="2"/>
    <connection from="otx_otm" to="otm_ota" fromLane="0" toLane="1"/>
    <connection from="otx_otm" to="otm_ota" fromLane="1" toLane="2"/>
    <connection from="otx_otm" to="otm_ota" fromLane="2" toLane="3"/>
    <connection from="ot_otm" to="otm_ota" fromLane="0" toLane="0"/>
    <connection from="otm_ota" to="ota_obd" fromLane="1" toLane="0"/>
    <connection from="otm_ota" to="ota_obd" fromLane="2" toLane="1"/>
    <connection from="otm_ota" to="ota_obd" fromLane="3" toLane="2"/>

    <!-- ob: outer carriageway, south interchange -->
    <connection from="ota_obd" to="obd_obx" fromLane="0" toLane="0"/>
    <connection from="ota_obd" to="obd_obx" fromLane="0" toLane="1"/>
    <connection from="ota_obd" to="obd_obx" fromLane="1" toLane="2"/>
    <connection from="ota_obd" to="obd_obx" fromLane="2" toLane="3"/>
    <connection from="obd_obx" to="obx_ob" fromLane="0" toLane="0"/>
    <connection from="obd_obx" to="obx_obm" fromLane="1" toLane="0"/>
    <connection from="obd_obx" to="obx_obm" fromLane="2" toLane="1"/>
    <connection from="obd_obx" to="obx_obm" fromLane="3" toLane="2"/>
    <connection from="obx_obm" to="obm_oba" fromLane="0" toLane="1"/>
    <connection from="obx_obm" to="obm_oba" fromLane="1" toLane="2"/>
    <connection from="obx_obm" to="obm_oba" fromLane="2" toLane="3"/>
    <connection from="ob_obm" to="obm_oba" fromLane="0" toLane="0"/>
    <connection from="obm_oba" to="oba_otd" fromLane="1" toLane="0"/>
    <connection from="obm_oba" to="oba_otd" fromLane="2" toLane="1"/>
    <connection from="obm_oba" to="oba_otd" fromLane="3" toLane="2"/>
</connections>
