<!-- The VRT strip tiller through the DEM soil bin, headless, on simulated time owned by
     dem_soil_node: tractor kinematics -> rotor tf -> DEM -> soil/* topics -> seedbed quality.
     Ends by itself when the pass is measured; the report is output_dir/summary.json.
     roslaunch agri_machine_stack sim_vrt_soil_bin.launch [speed:=1.09] [rotor_rpm:=281.5]
               [output_dir:=/abs/dir] [record:=/abs/pass.bag] [resume:=true] [rviz:=true] -->
<launch>
  <arg name="speed" default="1.09"/>              <!-- m/s forward (cmd_vel) -->
  <arg name="rotor_rpm" default="281.5"/>         <!-- r/min -->
  <arg name="working_depth" default="0.05"/>      <!-- m below the bin's mean surface (the reduced bin's 60 mm tilled layer) -->
  <arg name="scenario" default="$(find agri_machine_stack)/config/dem/vrt_soil_bin_node.yaml"/>
  <arg name="output_dir" default="$(env HOME)/agri_soil_bin"/>
  <arg name="resume" default="false"/>            <!-- continue from output_dir/node.ckpt -->
  <arg name="stop_after" default="0"/>            <!-- s of pass time: checkpoint and stop (0: run to the end) -->
  <arg name="record" default=""/>                 <!-- bag path; empty: no bag -->
  <arg name="tf_timeout" default="30"/>           <!-- s of wall time -->
  <arg name="drive_settle" default="0"/>          <!-- s of simulated time the tractor stands before it sets off (the pass starts when it moves) -->
  <arg name="rviz" default="false"/>
  <include file="$(find agri_machine_stack)/launch/soil_bin.launch">
    <arg name="machine" value="vrt"/>
    <arg name="rotor_link" value="rotor_1"/>
    <arg name="speed" value="$(arg speed)"/>
    <arg name="rotor_rpm" value="$(arg rotor_rpm)"/>
    <arg name="working_depth" value="$(arg working_depth)"/>
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="output_dir" value="$(arg output_dir)"/>
    <arg name="resume" value="$(arg resume)"/>
    <arg name="stop_after" value="$(arg stop_after)"/>
    <arg name="record" value="$(arg record)"/>
    <arg name="tf_timeout" value="$(arg tf_timeout)"/>
    <arg name="drive_settle" value="$(arg drive_settle)"/>
    <arg name="rviz" value="$(arg rviz)"/>
  </include>
</launch>
