<!-- PLANT corn-soybean strip planter (trailed) behind the tractor. Drive it with cmd_vel (or input:=odom / fix).
     roslaunch agri_machine_stack sim_plant.launch [rviz:=true] [mount:=trailed] [rotor_rpm:=...] -->
<launch>
  <arg name="rviz" default="false"/>
  <arg name="mount" default=""/>
  <arg name="input" default="cmd_vel"/>
  <arg name="rotor_rpm" default=""/>
  <arg name="working_depth" default=""/>
  <include file="$(find agri_machine_stack)/launch/machine.launch">
    <arg name="machine" value="plant"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="mount" value="$(arg mount)"/>
    <arg name="input" value="$(arg input)"/>
    <arg name="rotor_rpm" value="$(arg rotor_rpm)"/>
    <arg name="working_depth" value="$(arg working_depth)"/>
  </include>
  <!-- The planter seeds and the monitors report live. -->
  <include file="$(find agri_machine_stack)/launch/planter_monitors.launch"/>
</launch>
