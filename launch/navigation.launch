<!-- The navigation layer of thesis chapter 6, shared by sim.launch and robot.launch:
     global planner (make_plan) -> spatial_horizon -> vfh (on local_costmap) -> setpoint.
     The pid_controller comes from controller.launch. -->
<launch>
  <arg name="robot" default="omni" doc="omni | mecanum"/>
  <arg name="planner" default="embedded" doc="embedded (global_planner) | move_base (a real move_base must be installed)"/>
  <arg name="vfh" default="improved" doc="the stack preset (core.navigation.PRESETS): improved | thesis | off (thesis without VFH)"/>
  <arg name="footprint_padding" default="" doc="footprint padding of planner, line of sight and VFH [m]; empty = the preset's (improved 0.05, thesis 0)"/>
  <arg name="lookahead" default="1.0" doc="spatial horizon look-ahead L [m]"/>
  <arg name="horizon_mode" default="continuous" doc="continuous | stepwise"/>
  <arg name="pose_topic" default="pose" doc="PoseStamped pose source"/>
  <arg name="scan_topic" default="scan" doc="LaserScan for the local costmap"/>

  <group if="$(eval planner == 'embedded')">
    <node pkg="omni_nav" type="global_planner" name="global_planner" output="screen">
      <param name="robot" value="$(arg robot)"/>
      <param name="preset" value="$(arg vfh)"/>
      <param if="$(eval footprint_padding != '')" name="footprint_padding" value="$(arg footprint_padding)"/>
      <remap from="pose" to="$(arg pose_topic)"/>
    </node>
    <node pkg="omni_nav" type="local_costmap" name="local_costmap" output="screen">
      <param name="robot" value="$(arg robot)"/>
      <param name="preset" value="$(arg vfh)"/>
      <remap from="scan" to="$(arg scan_topic)"/>
    </node>
  </group>

  <!-- A real move_base in its own namespace (so its move_base_simple/goal does not
       fight ours): it serves planner/move_base/make_plan and its local costmap. -->
  <group if="$(eval planner == 'move_base')" ns="planner">
    <node pkg="move_base" type="move_base" name="move_base" output="screen">
      <rosparam file="$(find omni_nav)/cfg/move_base/move_base.yaml" command="load"/>
      <rosparam file="$(find omni_nav)/cfg/move_base/costmap_common.yaml" command="load" ns="global_costmap"/>
      <rosparam file="$(find omni_nav)/cfg/move_base/costmap_common.yaml" command="load" ns="local_costmap"/>
      <rosparam file="$(find omni_nav)/cfg/move_base/global_costmap.yaml" command="load"/>
      <rosparam file="$(find omni_nav)/cfg/move_base/local_costmap.yaml" command="load"/>
      <rosparam file="$(find omni_nav)/cfg/robots/move_base_footprint_$(arg robot).yaml" command="load"/>
      <remap from="map" to="/map"/>
      <remap from="scan" to="/$(arg scan_topic)"/>
      <remap from="odom" to="/odom"/>
      <remap from="cmd_vel" to="move_base_cmd_vel_unused"/>
    </node>
  </group>

  <node pkg="omni_nav" type="spatial_horizon" name="spatial_horizon" output="screen">
    <param name="lookahead_m" value="$(arg lookahead)"/>
    <param name="mode" value="$(arg horizon_mode)"/>
    <param name="robot" value="$(arg robot)"/>
    <param name="preset" value="$(arg vfh)"/>
    <param if="$(eval footprint_padding != '')" name="footprint_padding" value="$(arg footprint_padding)"/>
    <param if="$(eval planner == 'move_base')" name="make_plan_service" value="planner/move_base/make_plan"/>
    <remap if="$(eval planner == 'move_base')" from="local_costmap" to="planner/move_base/local_costmap/costmap"/>
    <remap from="pose" to="$(arg pose_topic)"/>
  </node>

  <node pkg="omni_nav" type="vfh" name="vfh" output="screen">
    <param name="robot" value="$(arg robot)"/>
    <param name="preset" value="$(arg vfh)"/>
    <param if="$(eval footprint_padding != '')" name="footprint_padding" value="$(arg footprint_padding)"/>
    <param if="$(eval planner == 'move_base')" name="costmap_topic" value="planner/move_base/local_costmap/costmap"/>
    <remap from="pose" to="$(arg pose_topic)"/>
  </node>
</launch>
