<!-- Replays a field-trial bag with clock, runs the seeding and seedbed monitors on it and
     writes the test report into report_dir when the bag has ended.
     roslaunch agri_machine_stack replay_field_trial.launch bag:=/abs/trial.bag report_dir:=/abs/out -->
<launch>
  <arg name="bag"/>
  <arg name="report_dir" default="$(env HOME)/agri_trial_report"/>
  <arg name="implement" default="plant"/>
  <arg name="rate" default="1.0"/>
  <!-- A soil-bin bag (sim_vrt_soil_bin.launch record:=...): its DEM profiles and straw counts
       feed the seedbed monitor; the quality it recorded live is kept apart. -->
  <arg name="soil_topics" value="/soil/profile:=/seedbed/profile_cloud /soil/straw:=/seedbed/straw /seedbed/quality:=/recorded/seedbed/quality"/>
  <param name="use_sim_time" value="true"/>
  <param name="implement/robot_description" textfile="$(find agri_machine_stack)/urdf/$(arg implement).urdf"/>
  <include file="$(find agri_machine_stack)/launch/planter_monitors.launch">
    <arg name="simulate" value="false"/>
  </include>
  <node pkg="agri_machine_stack" type="field_trial_report_node" name="field_trial_report" output="screen">
    <param name="output_dir" value="$(arg report_dir)"/>
    <param name="bag" value="$(arg bag)"/>
  </node>
  <node pkg="rosbag" type="play" name="player" required="true" output="screen"
        args="--clock -q -d 2 -r $(arg rate) $(arg bag) $(arg soil_topics)"/>
</launch>
