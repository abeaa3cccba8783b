<!-- Replays a field-trial bag with clock, runs the seeding and seedbed monitors on it and
     writes the test report into report_dir when the monitors have taken the whole bag: the
     report node reads the bag's index, counts what the monitors received (a `messages` table,
     lost messages on /diagnostics while it happens) and ends the launch. The player keeps the
     clock running past the bag's end (-k) so that the monitors process their last messages.
     roslaunch agri_machine_stack replay_field_trial.launch bag:=/abs/trial.bag report_dir:=/abs/out -->
<launch>
  <arg name="bag"/>
  <arg name="report_dir" default="$(env HOME)/agri_trial_report"/>
  <arg name="implement" default="plant"/>
  <arg name="rate" default="1.0"/>
  <!-- The seeding monitor's seed_drops queue (default: deep enough for rate:=100). A tiny one
       makes a fast replay lose drops, as the tests do to see the loss reported. -->
  <arg name="seed_drop_queue" default="10000"/>
  <!-- A soil-bin bag (sim_vrt_soil_bin.launch record:=...): its DEM profiles and straw counts
       feed the seedbed monitor; the quality it recorded live is kept apart. -->
  <arg name="soil_topics" value="/soil/profile:=/seedbed/profile_cloud /soil/straw:=/seedbed/straw /seedbed/quality:=/recorded/seedbed/quality"/>
  <param name="use_sim_time" value="true"/>
  <param name="implement/robot_description" textfile="$(find agri_machine_stack)/urdf/$(arg implement).urdf"/>
  <include file="$(find agri_machine_stack)/launch/planter_monitors.launch">
    <arg name="simulate" value="false"/>
    <arg name="seed_drop_queue" value="$(arg seed_drop_queue)"/>
  </include>
  <node pkg="agri_machine_stack" type="field_trial_report_node" name="field_trial_report"
        required="true" output="screen">
    <param name="output_dir" value="$(arg report_dir)"/>
    <param name="bag" value="$(arg bag)"/>
    <param name="bag_remaps" value="$(arg soil_topics)"/>
  </node>
  <!-- required: a bag that cannot be played (or has no message) ends the launch too -->
  <node pkg="rosbag" type="play" name="player" required="true" output="screen"
        args="--clock -k -q -d 2 --queue=10000 -r $(arg rate) $(arg bag) $(arg soil_topics)"/>
</launch>
