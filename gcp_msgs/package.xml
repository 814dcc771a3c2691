<?xml version="1.0"?>
<package format="2">
  <name>gcp_msgs</name>
  <version>0.1.0</version>
  <description>Messages and services of the gcp node suite: simulator state, action, goal switch, training status; reset, plan and batched next-goal services.</description>
  <maintainer email="gcp@example.com">gcp developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <depend>std_msgs</depend>
</package>
