<!-- Train a goal-conditioned policy through the ROS graph: sim_node in lock-step, planner_node, and
     agent_node in train mode, which writes the run folder gcp_train writes (config.yaml, train.csv,
     eval.csv, checkpoint.bin, best.bin, resume.bin) and publishes goal_switch and status; resume:=true continues
     a run that was stopped.
     roslaunch gcp_launch train.launch out:=runs/ros_gcp2_s0 [seed:=0 steps:=100000 record:=true rviz:=true ns:=s0]
     Relative paths (out, config, params, bag) are taken from the folder roslaunch was started in. -->
<launch>
  <!-- ROS 1 has no authentication: the nodes bind to loopback unless ROS_IP or ROS_HOSTNAME says otherwise (export
       ROS_IP=127.0.0.1 before roslaunch for the master too; see README, "Network") -->
  <env if="$(eval optenv('ROS_HOSTNAME', '') == '')" name="ROS_IP" value="$(optenv ROS_IP 127.0.0.1)"/>
  <arg name="out" doc="run folder to write (relative: to the folder roslaunch was started in)"/>
  <arg name="env" default="dubins_hallway" doc="environment name (a YAML in gcp_core's config/envs)"/>
  <arg name="agent" default="gcp2" doc="sac_her | sac_her_seq | gcp_final | gcp2 | gcp3 | ..."/>
  <arg name="seed" default="0" doc="seed of the run; its stream of training episodes is the agent's, handed to sim_node with each reset (draw_state), so a resumed agent draws on where it stopped"/>
  <arg name="steps" default="yaml" doc="environment steps (yaml: the environment YAML's train.steps, 100k for Dubins)"/>
  <arg name="random_steps" default="yaml" doc="uniform random actions before updates start (yaml: the environment YAML's)"/>
  <arg name="eval_every" default="yaml" doc="evaluation period in steps (yaml: the environment YAML's)"/>
  <arg name="config" default="none" doc="YAML file of overrides, keys as in config.yaml (what gcp_train reads with its config option)"/>
  <arg name="params" default="none" doc="YAML file of hyper-parameters loaded as the agent's private rosparams (rosparam load: sac: {gamma: 0.99} gives ~sac/gamma), keys as in config.yaml"/>
  <arg name="planner" default="local" doc="local: the planner of the same YAML inside agent_node (fastest: HER asks one batch per update); service: plans from planner_node"/>
  <arg name="overlap_her" default="auto" doc="auto, on or off: complete each next HER batch (its planner calls) on a second thread during the update; the run is the same either way (auto: on with planner:=service, whose round trips it hides)"/>
  <arg name="transitions" default="false" doc="also write transitions.csv (every stored step) into the run folder"/>
  <arg name="planner_type" default="yaml" doc="yaml: the environment YAML's planner; or the name of another planner (the list: rosrun gcp_agent gcp_train --help, flag --planner; OMPL settings: the YAML's ompl section)"/>
  <arg name="record" default="false" doc="write a rosbag of record_topics into the run folder (rosbag play --clock BAG shows the run again in rviz)"/>
  <arg name="record_topics" default="/clock /tf map markers plan plan_markers goal_markers status goal_switch state action" doc="topics the bag records"/>
  <arg name="bag" default="auto" doc="rosbag path when record is true (auto: train.bag in the run folder)"/>
  <arg name="listeners" default="$(eval 1 if arg('record') else 0)" doc="nodes the agent waits for on goal_switch before it starts (the recorder, a test)"/>
  <arg name="rviz" default="false" doc="open rviz with the map, agent frame, plan and goal (Debian package rviz)"/>
  <arg name="resume" default="false" doc="continue the run in out from its resume.bin, as its config.yaml says (after a crash or Ctrl-C); auto: when out has one"/>
  <arg name="respawn" default="false" doc="restart agent_node when it dies (use with resume:=auto and required:=false: it continues from its resume.bin)"/>
  <arg name="force" default="false" doc="replace the run already in out (without it, or resume, such a folder is refused)"/>
  <arg name="required" default="true" doc="end the launch when the agent finishes (false keeps the graph up, as tests need)"/>

  <arg name="sim_time" default="true" doc="sim_node publishes the simulated time on /clock and every node stamps with it (/use_sim_time); false: wall time, no /clock"/>
  <arg name="frame_id" default="map" doc="fixed frame of the map, plans and goals (REP 105)"/>
  <arg name="child_frame_id" default="base_link" doc="the agent's frame (tf frame_id -> child_frame_id)"/>
  <arg name="ns" default="" doc="namespace of the whole graph: its topics, services, /clock and /tf (two graphs, say two seeds, share a master side by side)"/>
  <param name="/use_sim_time" value="$(arg sim_time)"/>
  <!-- relative paths from where roslaunch was started (its nodes run in ~/.ros) -->
  <arg name="here" value="$(optenv PWD .)/"/>
  <arg name="out_path" value="$(eval arg('out') if arg('out').startswith('/') else arg('here') + arg('out'))"/>
  <arg name="config_path" value="$(eval arg('config') if arg('config') in ('none', '') or arg('config').startswith('/') else arg('here') + arg('config'))"/>
  <arg name="params_path" value="$(eval arg('params') if arg('params') == 'none' or arg('params').startswith('/') else arg('here') + arg('params'))"/>
  <arg name="bag_path" value="$(eval arg('out_path') + '/train.bag' if arg('bag') == 'auto' else arg('bag') if arg('bag').startswith('/') else arg('here') + arg('bag'))"/>

  <group ns="$(eval arg('ns') or '/')">
  <!-- a namespaced graph keeps its clock and transforms to itself -->
  <remap if="$(eval arg('ns') != '')" from="/clock" to="clock"/>
  <remap if="$(eval arg('ns') != '')" from="/tf" to="tf"/>
  <!-- resume:=true: sim and planner build the environment the run's config.yaml holds -->
  <arg name="from_run" value="$(eval str(arg('resume')).lower() == 'true')"/>
  <node pkg="gcp_planner" type="planner_node" name="planner" output="screen" required="$(arg required)">
    <param if="$(arg from_run)" name="run" value="$(arg out_path)"/>
    <param unless="$(arg from_run)" name="env" value="$(arg env)"/>
    <param if="$(eval arg('config_path') != 'none' and not arg('from_run'))" name="config" value="$(arg config_path)"/>
    <param if="$(eval arg('planner_type') != 'yaml')" name="planner_type" value="$(arg planner_type)"/>
    <param name="frame_id" value="$(arg frame_id)"/>
  </node>
  <node pkg="gcp_sim" type="sim_node" name="sim" output="screen" required="$(arg required)">
    <param if="$(arg from_run)" name="run" value="$(arg out_path)"/>
    <param unless="$(arg from_run)" name="env" value="$(arg env)"/>
    <param if="$(eval arg('config_path') != 'none' and not arg('from_run'))" name="config" value="$(arg config_path)"/>
    <param name="mode" value="lockstep"/>
    <param name="frame_id" value="$(arg frame_id)"/>
    <param name="child_frame_id" value="$(arg child_frame_id)"/>
    <param name="publish_clock" value="$(arg sim_time)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
  <node pkg="gcp_agent" type="agent_node" name="agent" output="screen" required="$(arg required)" respawn="$(arg respawn)" respawn_delay="1">
    <param name="mode" value="train"/>
    <param name="out" value="$(arg out_path)"/>
    <param name="env" value="$(arg env)"/>
    <param name="agent" value="$(arg agent)"/>
    <param name="seed" value="$(arg seed)"/>
    <param if="$(eval arg('steps') != 'yaml')" name="steps" value="$(arg steps)"/>
    <param if="$(eval arg('random_steps') != 'yaml')" name="random_steps" value="$(arg random_steps)"/>
    <param if="$(eval arg('eval_every') != 'yaml')" name="eval_every" value="$(arg eval_every)"/>
    <param if="$(eval arg('config_path') != 'none')" name="config" value="$(arg config_path)"/>
    <rosparam if="$(eval arg('params_path') != 'none')" command="load" file="$(arg params_path)"/>
    <param name="planner" value="$(arg planner)"/>
    <param if="$(eval arg('planner_type') != 'yaml')" name="planner_type" value="$(arg planner_type)"/>
    <param name="transitions" value="$(arg transitions)"/>
    <param name="overlap_her" value="$(arg overlap_her)"/>
    <param name="resume" value="$(arg resume)"/>
    <param name="force" value="$(arg force)"/>
    <param name="listeners" value="$(arg listeners)"/>
    <param name="linger" value="$(eval not arg('required'))"/>
  </node>
  <node if="$(arg record)" pkg="gcp_launch" type="record_bag" name="record" args="$(arg bag_path) $(arg record_topics)"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find gcp_launch)/rviz/gcp.rviz"/>
  </group>
</launch>
