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
  <depend>nav_msgs</depend>
  <depend>rosbag</depend>
  <depend>rosgraph_msgs</depend>
  <depend>roscpp</depend>
  <!-- run by the launch files, not linked; execute_test calls gcp_agent's gcp_eval -->
  <exec_depend>gcp_agent</exec_depend>
  <exec_depend>gcp_launch</exec_depend>
  <exec_depend>gcp_planner</exec_depend>
  <exec_depend>gcp_sim</exec_depend>
  <test_depend>rostest</test_depend>
  <!-- echo_topics.py: the standard Python tools read every published topic -->
  <test_depend>rosgraph</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>rostopic</test_depend>
</package>
