<?xml version="1.0" encoding="UTF-8"?>
<!-- Car park of Town05: perpendicular bays along the one-way aisle
     pk_w_pk_e (south side, i.e. right of the driving direction). -->
<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">
    <parkingArea id="pa_quay" name="Quay car park" lane="pk_w_pk_e_0" startPos="8.00" endPos="74.00" roadsideCapacity="20" angle="90"/>
</additional>
