<?xml version="1.0"?>
<package format="2">
  <name>gcp_launch</name>
  <version>0.1.0</version>
  <description>Bringup of the gcp node suite: launch files that start the simulator, the planner and the agent.</description>
  <maintainer email="gcp@example.com">gcp developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>gcp_agent</exec_depend>
  <exec_depend>gcp_planner</exec_depend>
  <exec_depend>gcp_sim</exec_depend>
  <exec_depend>gcp_msgs</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>rviz</exec_depend>
</package>
