<?xml version="1.0"?>
<package format="2">
  <name>gcp_sim</name>
  <version>0.1.0</version>
  <description>sim_node: an environment of gcp_core behind topics and a reset service, in lock-step (training) or fixed-rate real-time (execution) mode, with /clock, tf2 and markers.</description>
  <maintainer email="gcp@example.com">gcp developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>gcp_core</depend>
  <depend>gcp_msgs</depend>
  <depend>roscpp</depend>
  <depend>rosgraph_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>
</package>
