<?xml version="1.0"?>
<package format="2">
  <name>gcp_agent</name>
  <version>0.1.0</version>
  <description>gcp agent: agent_node (executes a trained policy through the ROS graph) and the in-process tools gcp_train, gcp_eval and gcp_bench over gcp_core.</description>
  <maintainer email="gcp@example.com">gcp developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>gcp_core</depend>
  <depend>gcp_msgs</depend>
  <depend>roscpp</depend>
  <depend>visualization_msgs</depend>
  <build_depend>libcli11-dev</build_depend>
</package>
