<?xml version="1.0"?>
<!-- Transcription of MAV_CMD entries of mavlink/mavlink's development dialect (message_definitions/v1.0/development.xml,
     <version>0</version>, dialect 0: "prototyping definitions for common.xml", work in progress), read through code
     search; no copy of the XML is on the build machine.

     1. The MAV_CMD enum of development.xml at commit 0028d7713fd5e8c806e718d23861b3d0d923ec0d, entry by entry:
        every one of them says hasLocation="false" (actuator tests, ids, cameras, control requests), so none carries
        a position and the generator's locations-only option leaves them out of the table. Kept here so a reader of
        this file sees what was looked at. (The stored version at 77920c96a4e516ea4082636dbb7d54f71cbe1422 has no
        MAV_CMD enum at all.)
     2. MAV_CMD_NAV_ARC_WAYPOINT (36), the development dialect's arc waypoint: neither stored development.xml above
        holds its entry (77920c9 predates it; 0028d77 is from after it left development.xml: a C++ header generated
        from a later common.xml lists NAV_ARC_WAYPOINT=36 among common's commands),
        so its XML attributes could not be read. Its definition was read from MAVLink headers generated from the
        definitions (MAV_CMD_NAV_ARC_WAYPOINT=36, "Circular arc path waypoint. This defines the end/exit point and
        angle (param1) of an arc path from the previous waypoint"; params 1 Arc Angle (deg), 2-4 reserved, 5 Latitude,
        6 Longitude, 7 Altitude). hasLocation and isDestination below are taken from those params and that sentence
        (x, y, z are the point the vehicle flies to), not from an attribute seen in the XML. -->
<mavlink>
  <include>common.xml</include>
  <version>0</version>
  <dialect>0</dialect>
  <enums>
    <enum name="MAV_CMD">
      <entry value="36" name="MAV_CMD_NAV_ARC_WAYPOINT" hasLocation="true" isDestination="true"/>
      <entry value="309" name="MAV_CMD_ACTUATOR_GROUP_TEST" hasLocation="false" isDestination="false"/>
      <entry value="610" name="MAV_CMD_DO_SET_SYS_CMP_ID" hasLocation="false" isDestination="false"/>
      <entry value="620" name="MAV_CMD_EXTERNAL_ATTITUDE_ESTIMATE" hasLocation="false" isDestination="false"/>
      <entry value="2020" name="MAV_CMD_CAMERA_START_MTI" hasLocation="false" isDestination="false"/>
      <entry value="2021" name="MAV_CMD_CAMERA_STOP_MTI" hasLocation="false" isDestination="false"/>
      <entry value="12900" name="MAV_CMD_ODID_SET_EMERGENCY" hasLocation="false" isDestination="false"/>
      <entry value="32100" name="MAV_CMD_REQUEST_OPERATOR_CONTROL" hasLocation="false" isDestination="false"/>
      <entry value="43006" name="MAV_CMD_ESTIMATOR_SENSOR_ENABLE" hasLocation="false" isDestination="false"/>
    </enum>
  </enums>
</mavlink>
