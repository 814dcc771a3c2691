<?xml version="1.0"?>
<package format="2">
  <name>gcp_planner</name>
  <version>0.1.0</version>
  <description>planner_node: a planner of gcp_core behind the plan_path and next_goals services; publishes the last plan as nav_msgs/Path and markers.</description>
  <maintainer email="gcp@example.com">gcp developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>gcp_core</depend>
  <depend>gcp_msgs</depend>
  <depend>roscpp</depend>
  <depend>nav_msgs</depend>
  <depend>visualization_msgs</depend>
</package>
