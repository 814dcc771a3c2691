<?xml version="1.0"?>
<package format="2">
  <name>gcp_core</name>
  <version>0.1.0</version>
  <description>ROS-free core of gcp: environments, planners, the xGC-MDP goal tracker, two-goal HER replay, MLPs, SAC, training and evaluation.</description>
  <maintainer email="gcp@example.com">gcp developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>ompl</depend>
  <!-- MuJoCo 2.2 (Debian libmujoco-dev); its sample models (libmujoco-samples) hold the humanoid of gc_humanoid_walk -->
  <depend>mujoco</depend>
  <exec_depend>libmujoco-samples</exec_depend>
  <test_depend>gtest</test_depend>
</package>
