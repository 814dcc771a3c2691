cmake_minimum_required(VERSION 3.16)
project(gcp_test CXX)

find_package(catkin REQUIRED COMPONENTS gcp_core gcp_msgs roscpp nav_msgs rosbag rosgraph_msgs)
# gcp_planner and gcp_sim are run by the launch files, not linked
catkin_package()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # one gtest client per launch file
  foreach(t planner_service:planner sim_lockstep:sim_lockstep sim_envs:sim_envs execute:execute train:train faults:faults
          bad_ros_inputs:bad_inputs resume_ros:resume)
    string(REPLACE ":" ";" parts ${t})
    list(GET parts 0 client)
    list(GET parts 1 launch)
    add_rostest_gtest(${client}_test test/${launch}.test test/test_${client}.cpp test/rostest_main.cpp)
    gcp_link(${client}_test)
  endforeach()
  # execute_test compares agent_node's results.csv with gcp_eval's
  target_compile_definitions(execute_test PRIVATE GCP_EVAL="$<TARGET_FILE:gcp_eval>")
  add_dependencies(execute_test gcp_eval)
  target_compile_definitions(resume_ros_test PRIVATE GCP_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test")
endif()
