<!-- Main demo: the VRT tiller behind the tractor drives a straight 10 m pass and a 90 degree
     turn at the study's optimum (1.09 m/s, 281.5 r/min), recorded to a bag.
     roslaunch agri_machine_stack demo_vrt.launch bag:=/abs/path/demo.bag -->
<launch>
  <arg name="bag" default="$(env HOME)/agri_demo.bag"/>
  <arg name="rviz" default="false"/>
  <arg name="speed" default="1.09"/>
  <arg name="rotor_rpm" default="281.5"/>
  <arg name="turn_radius" default="8.0"/>
  <include file="$(find agri_machine_stack)/launch/machine.launch">
    <arg name="machine" value="vrt"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="rate" value="200"/>
    <arg name="rotor_rpm" value="$(arg rotor_rpm)"/>
  </include>
  <node pkg="agri_machine_stack" type="pass_driver.py" name="pass_driver" required="true" output="screen">
    <param name="speed" value="$(arg speed)" type="double"/>
    <param name="straight_length" value="10.0"/>
    <param name="turn_radius" value="$(arg turn_radius)" type="double"/>
    <param name="turn_angle" value="1.5708"/>
  </node>
  <node pkg="rosbag" type="record" name="recorder"
        args="-O $(arg bag) /tractor/odom /implement/odom /implement/hitch_angle /implement/joint_states /blade_states /tf /tf_static /diagnostics"/>
</launch>
