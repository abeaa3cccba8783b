<!-- Planter simulation (optional) and the seeding and seedbed monitors. Included by
     sim_plant.launch (live) and replay_field_trial.launch (bags). -->
<launch>
  <arg name="simulate" default="true"/>
  <arg name="seed_drop_queue" default="10000"/>
  <arg name="pkg" value="$(find agri_machine_stack)"/>
  <node if="$(arg simulate)" pkg="agri_machine_stack" type="planter_sim_node" name="planter_sim" output="screen">
    <rosparam command="load" file="$(arg pkg)/config/planter_sim_node.yaml"/>
    <rosparam command="load" file="$(arg pkg)/config/planter_settings.yaml"/>
  </node>
  <node pkg="agri_machine_stack" type="seeding_monitor_node" name="seeding_monitor" required="true" output="screen">
    <rosparam command="load" file="$(arg pkg)/config/seeding_monitor_node.yaml"/>
    <rosparam command="load" file="$(arg pkg)/config/planter_settings.yaml"/>
    <param name="seed_drop_queue" value="$(arg seed_drop_queue)"/>
  </node>
  <node pkg="agri_machine_stack" type="seedbed_quality_node" name="seedbed_quality" output="screen">
    <rosparam command="load" file="$(arg pkg)/config/seedbed_quality_node.yaml"/>
  </node>
</launch>
