<!-- Execute a checkpoint trained by gcp_train (or train.launch) on the environment's evaluation set:
     sim_node in lock-step, planner_node, and agent_node without learning.
     roslaunch gcp_launch execute.launch run:=runs/dubins_hallway/gcp2_s0 [realtime:=true speed:=1.0 rviz:=true record:=true]
     The environment is the run's (its config.yaml); relative paths (run, cases, out, bag) are taken from the folder
     roslaunch was started in. -->
<launch>
  <!-- ROS 1 has no authentication: the nodes bind to loopback unless ROS_IP or ROS_HOSTNAME says otherwise (export
       ROS_IP=127.0.0.1 before roslaunch for the master too; see README, "Network") -->
  <env if="$(eval optenv('ROS_HOSTNAME', '') == '')" name="ROS_IP" value="$(optenv ROS_IP 127.0.0.1)"/>
  <arg name="run" doc="run folder with config.yaml and checkpoint.bin (written by gcp_train or train.launch)"/>
  <arg name="env" default="run" doc="run: the environment the run's config.yaml names (with its env_config); a name given here must be that one"/>
  <arg name="episodes" default="1" doc="episodes per case"/>
  <arg name="realtime" default="false" doc="true: sim_node steps on its own clock at the environment's step time (to watch the policy drive in rviz), the agent acting on each state as it comes; false: lock-step, as fast as the agent answers"/>
  <arg name="speed" default="1.0" doc="realtime: simulated seconds per wall second (2.0: twice as fast)"/>
  <arg name="deterministic" default="true" doc="true: the policy's mean action (to watch it); false: sampled actions, as the paper's evaluation"/>
  <arg name="cases" default="eval_set" doc="CSV of cases with columns start and goal (eval_set: the environment's evaluation set)"/>
  <arg name="planner" default="service" doc="service: plans from planner_node; local: the same planner inside agent_node"/>
  <arg name="planner_type" default="yaml" doc="yaml: the environment YAML's planner; or the name of another planner (the list: rosrun gcp_agent gcp_train --help, flag --planner; OMPL settings: the YAML's ompl section)"/>
  <arg name="out" default="" doc="folder for results.csv, as gcp_eval --out writes it for the same run, cases and seed (empty: none)"/>
  <arg name="record" default="false" doc="write a rosbag of record_topics into the run folder (rosbag play --clock BAG shows the run again in rviz)"/>
  <arg name="record_topics" default="/clock /tf map markers plan plan_markers goal_markers status goal_switch state action" doc="topics the bag records"/>
  <arg name="bag" default="auto" doc="rosbag path when record is true (auto: execute.bag in the run folder)"/>
  <arg name="rviz" default="false" doc="open rviz with the map, agent frame, plan and goal (Debian package rviz)"/>
  <arg name="required" default="true" doc="end the launch when the agent finishes (false keeps the graph up, as tests need)"/>
  <arg name="listeners" default="$(eval 1 if arg('record') else 0)" doc="nodes the agent waits for on goal_switch before it starts (the recorder, a test)"/>

  <arg name="sim_time" default="true" doc="sim_node publishes the simulated time on /clock and every node stamps with it (/use_sim_time); false: wall time, no /clock"/>
  <arg name="frame_id" default="map" doc="fixed frame of the map, plans and goals (REP 105)"/>
  <arg name="child_frame_id" default="base_link" doc="the agent's frame (tf frame_id -> child_frame_id)"/>
  <arg name="ns" default="" doc="namespace of the whole graph: its topics, services, /clock and /tf"/>
  <param name="/use_sim_time" value="$(arg sim_time)"/>
  <!-- relative paths from where roslaunch was started (its nodes run in ~/.ros) -->
  <arg name="here" value="$(optenv PWD .)/"/>
  <arg name="run_path" value="$(eval arg('run') if arg('run').startswith('/') else arg('here') + arg('run'))"/>
  <arg name="out_path" value="$(eval arg('out') if arg('out') == '' or arg('out').startswith('/') else arg('here') + arg('out'))"/>
  <arg name="cases_path" value="$(eval arg('cases') if arg('cases') == 'eval_set' or arg('cases').startswith('/') else arg('here') + arg('cases'))"/>
  <arg name="bag_path" value="$(eval arg('run_path') + '/execute.bag' if arg('bag') == 'auto' else arg('bag') if arg('bag').startswith('/') else arg('here') + arg('bag'))"/>

  <group ns="$(eval arg('ns') or '/')">
  <!-- a namespaced graph keeps its clock and transforms to itself -->
  <remap if="$(eval arg('ns') != '')" from="/clock" to="clock"/>
  <remap if="$(eval arg('ns') != '')" from="/tf" to="tf"/>
  <node pkg="gcp_planner" type="planner_node" name="planner" output="screen" required="$(arg required)">
    <param name="run" value="$(arg run_path)"/>
    <param if="$(eval arg('env') != 'run')" name="env" value="$(arg env)"/>
    <param if="$(eval arg('planner_type') != 'yaml')" name="planner_type" value="$(arg planner_type)"/>
    <param name="frame_id" value="$(arg frame_id)"/>
  </node>
  <node pkg="gcp_sim" type="sim_node" name="sim" output="screen" required="$(arg required)">
    <param name="run" value="$(arg run_path)"/>
    <param if="$(eval arg('env') != 'run')" name="env" value="$(arg env)"/>
    <param name="mode" value="$(eval 'realtime' if arg('realtime') else 'lockstep')"/>
    <param name="speed" value="$(arg speed)"/>
    <param name="frame_id" value="$(arg frame_id)"/>
    <param name="child_frame_id" value="$(arg child_frame_id)"/>
    <param name="publish_clock" value="$(arg sim_time)"/>
  </node>
  <node pkg="gcp_agent" type="agent_node" name="agent" output="screen" required="$(arg required)">
    <param name="mode" value="execute"/>
    <param name="run" value="$(arg run_path)"/>
    <param if="$(eval arg('env') != 'run')" name="env" value="$(arg env)"/>
    <param name="episodes" value="$(arg episodes)"/>
    <param name="deterministic" value="$(arg deterministic)"/>
    <param if="$(eval arg('cases') != 'eval_set')" name="cases" value="$(arg cases_path)"/>
    <param if="$(eval arg('out') != '')" name="out" value="$(arg out_path)"/>
    <param name="planner" value="$(arg planner)"/>
    <param if="$(eval arg('planner_type') != 'yaml')" name="planner_type" value="$(arg planner_type)"/>
    <param name="listeners" value="$(arg listeners)"/>
    <param name="linger" value="$(eval not arg('required'))"/>
  </node>
  <node if="$(arg record)" pkg="gcp_launch" type="record_bag" name="record" args="$(arg bag_path) $(arg record_topics)"/>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find gcp_launch)/rviz/gcp.rviz"/>
  </group>
</launch>
