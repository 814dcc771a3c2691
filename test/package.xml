<?xml version="1.0"?>
<package format="2">
  <name>gcp_test</name>
  <version>0.1.0</version>
  <description>Integration tests of the gcp node suite: rostest launch files and their gtest clients.</description>
  <maintainer email="gcp@example.com">gcp developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>gcp_core</depend>
  <depend>gcp_msgs</depend>
  <depend>gcp_planner</depend>
  <depend>gcp_sim</depend>
  <depend>gcp_agent</depend>
  <exec_depend>gcp_launch</exec_depend>
  <depend>roscpp</depend>
  <depend>nav_msgs</depend>
  <depend>rosbag</depend>
  <depend>rosgraph_msgs</depend>
  <test_depend>rostest</test_depend>
</package>
