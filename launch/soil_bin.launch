<!-- A machine's rotor through the DEM soil bin on simulated time owned by dem_soil_node:
     tractor kinematics -> rotor tf -> DEM -> soil/* topics -> seedbed quality. Included by
     sim_vrt_soil_bin.launch and sim_plant_soil_bin.launch; not meant to be launched alone. -->
<launch>
  <arg name="machine"/>                           <!-- vrt | plant (its urdf/ and config/machines/) -->
  <arg name="rotor_link"/>                        <!-- the URDF rotor that works the bin -->
  <arg name="speed"/>                             <!-- m/s forward (cmd_vel) -->
  <arg name="rotor_rpm"/>                         <!-- r/min -->
  <arg name="working_depth"/>                     <!-- m below the bin's mean surface -->
  <arg name="scenario"/>                          <!-- config/dem/*_node.yaml -->
  <arg name="output_dir"/>
  <arg name="resume" default="false"/>            <!-- continue from output_dir/node.ckpt -->
  <arg name="stop_after" default="0"/>            <!-- s of pass time: checkpoint and stop (0: run to the end) -->
  <arg name="record" default=""/>                 <!-- bag path; empty: no bag -->
  <arg name="tf_timeout" default="30"/>           <!-- s of wall time -->
  <arg name="seed_row" default="0"/>              <!-- planter row seeded into the bin after the pass (0: none) -->
  <arg name="drive_settle" default="0"/>          <!-- s of simulated time the tractor stands before it sets off -->
  <arg name="rviz" default="false"/>
  <arg name="pkg" value="$(find agri_machine_stack)"/>
  <param name="use_sim_time" value="true"/>

  <include file="$(arg pkg)/launch/machine.launch">
    <arg name="machine" value="$(arg machine)"/>
    <arg name="rotor_rpm" value="$(arg rotor_rpm)"/>
    <arg name="working_depth" value="$(arg working_depth)"/>
    <arg name="rviz" value="$(arg rviz)"/>
  </include>
  <!-- Constant forward speed on the simulated clock, longer than any bin. -->
  <node pkg="agri_machine_stack" type="pass_driver.py" name="drive">
    <param name="speed" value="$(arg speed)" type="double"/>
    <param name="straight_length" value="1000.0"/>
    <param name="turn_angle" value="0.0"/>
    <param name="settle" value="$(arg drive_settle)" type="double"/>
  </node>
  <node pkg="agri_machine_stack" type="dem_soil_node" name="dem_soil" required="true" output="screen">
    <rosparam command="load" file="$(arg pkg)/config/dem_soil_node.yaml"/>
    <rosparam command="load" file="$(arg pkg)/config/planter_settings.yaml"/>
    <param name="scenario" value="$(arg scenario)"/>
    <param name="rotor_link" value="$(arg rotor_link)"/>
    <param name="output_dir" value="$(arg output_dir)"/>
    <param name="resume" value="$(arg resume)"/>
    <param name="stop_after" value="$(arg stop_after)" type="double"/>
    <param name="tf_timeout" value="$(arg tf_timeout)" type="double"/>
    <param name="seed_row" value="$(arg seed_row)" type="int"/>
  </node>
  <!-- Seedbed quality on the DEM's profiles and straw counts, over every profile line. -->
  <node pkg="agri_machine_stack" type="seedbed_quality_node" name="seedbed_quality" output="screen">
    <rosparam command="load" file="$(arg pkg)/config/seedbed_quality_node.yaml"/>
    <param name="profile_lines" value="100000"/>
    <param name="rate" value="10.0"/>
    <remap from="seedbed/profile_cloud" to="soil/profile"/>
    <remap from="seedbed/straw" to="soil/straw"/>
  </node>
  <node if="$(eval record != '')" pkg="rosbag" type="record" name="recorder"
        args="-a -x '/soil/markers|/clock' -O $(arg record)"/>
</launch>
