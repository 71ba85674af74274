<!-- omni_nav on the embedded simulator: no hardware needed.
     roslaunch omni_nav sim.launch robot:=mecanum rviz:=true -->
<launch>
  <arg name="robot" default="omni" doc="omni | mecanum (cfg/robots/NAME.yaml)"/>
  <arg name="model_set" default="" doc="black-box parameter set of the robot YAML; empty = its default"/>
  <arg name="x" default="0.0" doc="initial pose x [m]"/>
  <arg name="y" default="0.0" doc="initial pose y [m]"/>
  <arg name="yaw" default="0.0" doc="initial heading [rad]"/>
  <arg name="use_sim_time" default="true" doc="the simulator publishes /clock"/>
  <arg name="rate_factor" default="1.0" doc="real-time factor with use_sim_time"/>
  <arg name="pose_noise" default="0.0" doc="mocap noise std on x and y [m] (theta: the same in rad)"/>
  <arg name="rviz" default="false" doc="open RViz with rviz/omni_nav.rviz"/>
  <arg name="kp" default="" doc="override Kp on x, y and theta; empty = the robot YAML's"/>

  <param name="/use_sim_time" value="$(arg use_sim_time)"/>

  <node pkg="omni_nav" type="simulator" name="simulator" output="screen" required="true">
    <param name="robot" value="$(arg robot)"/>
    <param name="model_set" value="$(arg model_set)" if="$(eval model_set != '')"/>
    <rosparam param="initial_pose" subst_value="true">[$(arg x), $(arg y), $(arg yaw)]</rosparam>
    <param name="rate_factor" value="$(arg rate_factor)"/>
    <rosparam param="pose_noise_std" subst_value="true">[$(arg pose_noise), $(arg pose_noise), $(arg pose_noise)]</rosparam>
  </node>

  <include file="$(find omni_nav)/launch/controller.launch">
    <arg name="robot" value="$(arg robot)"/>
    <arg name="kp" value="$(arg kp)"/>
  </include>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find omni_nav)/rviz/omni_nav.rviz"/>
</launch>
