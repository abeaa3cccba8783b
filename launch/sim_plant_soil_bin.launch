<!-- The PLANT planter through the DEM soil bin, headless: its straw-clearing rotor
     rotor_clear_1 clears the band (straw cleaning rate, eq-14 power), then row 1 (seed_1,
     behind that rotor) seeds the cleared band: planter_sim_node drops the seeds, the seeding
     monitor reports on them live (seeding/uniformity) and dem_soil_node lets them fall into
     the bin, where they come to rest on what the rotor left (summary.json "seeding",
     seeds.csv, soil/seeds). Ends by itself; the report is output_dir/summary.json.
     roslaunch agri_machine_stack sim_plant_soil_bin.launch [speed:=2.75] [rotor_rpm:=625]
               [output_dir:=/abs/dir] [record:=/abs/pass.bag] [resume:=true] [rviz:=true] -->
<launch>
  <arg name="speed" default="2.75"/>              <!-- m/s forward: the clearing optimum, 9.9 km/h -->
  <arg name="rotor_rpm" default="625"/>           <!-- r/min: the clearing optimum -->
  <arg name="working_depth" default="0.02"/>      <!-- m: tooth depth (CHOSEN, the study gives none) -->
  <arg name="scenario" default="$(find agri_machine_stack)/config/dem/plant_clearing_bin_node.yaml"/>
  <arg name="output_dir" default="$(env HOME)/agri_plant_soil_bin"/>
  <arg name="resume" default="false"/>
  <arg name="stop_after" default="0"/>
  <arg name="record" default=""/>
  <arg name="tf_timeout" default="30"/>
  <arg name="seed_row" default="1"/>              <!-- the row behind rotor_clear_1 -->
  <arg name="drive_settle" default="0"/>          <!-- s of simulated time the tractor stands before it sets off -->
  <arg name="rviz" default="false"/>
  <arg name="pkg" value="$(find agri_machine_stack)"/>
  <include file="$(arg pkg)/launch/soil_bin.launch">
    <arg name="machine" value="plant"/>
    <arg name="rotor_link" value="rotor_clear_1"/>
    <arg name="speed" value="$(arg speed)"/>
    <arg name="rotor_rpm" value="$(arg rotor_rpm)"/>
    <arg name="working_depth" value="$(arg working_depth)"/>
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="output_dir" value="$(arg output_dir)"/>
    <arg name="resume" value="$(arg resume)"/>
    <arg name="stop_after" value="$(arg stop_after)"/>
    <arg name="record" value="$(arg record)"/>
    <arg name="tf_timeout" value="$(arg tf_timeout)"/>
    <arg name="seed_row" value="$(arg seed_row)"/>
    <arg name="drive_settle" value="$(arg drive_settle)"/>
    <arg name="rviz" value="$(arg rviz)"/>
  </include>
  <!-- The planter seeds every row; the monitor reports on the same run. -->
  <node pkg="agri_machine_stack" type="planter_sim_node" name="planter_sim" output="screen">
    <rosparam command="load" file="$(arg pkg)/config/planter_sim_node.yaml"/>
    <rosparam command="load" file="$(arg pkg)/config/planter_settings.yaml"/>
  </node>
  <node pkg="agri_machine_stack" type="seeding_monitor_node" name="seeding_monitor" output="screen">
    <rosparam command="load" file="$(arg pkg)/config/seeding_monitor_node.yaml"/>
    <rosparam command="load" file="$(arg pkg)/config/planter_settings.yaml"/>
  </node>
</launch>
