cmake_minimum_required(VERSION 3.16)
project(gcp_agent CXX)

find_package(catkin REQUIRED COMPONENTS gcp_core gcp_msgs roscpp visualization_msgs)
catkin_package(CATKIN_DEPENDS gcp_core gcp_msgs roscpp visualization_msgs)
include_directories(${catkin_INCLUDE_DIRS})

find_package(CLI11 REQUIRED)  # Debian libcli11-dev (header-only)

# the tools' shared command-line code on CLI11 (installed: gcp_train and the others link it)
add_library(gcp_cli src/cli.cpp)
target_include_directories(gcp_cli PUBLIC src)
target_link_libraries(gcp_cli PUBLIC ${gcp_core_LIBRARIES} Eigen3::Eigen OpenMP::OpenMP_CXX yaml-cpp PRIVATE CLI11::CLI11)
target_compile_features(gcp_cli PUBLIC cxx_std_17)

foreach(tool gcp_train gcp_eval gcp_bench gcp_probe)
  add_executable(${tool} src/${tool}.cpp)
  target_link_libraries(${tool} gcp_cli)
  install(TARGETS ${tool} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endforeach()

# the ROS adapters of the core interfaces (sim_node as a StepSource, planner_node as a Planner, the reporter),
# compiled once; the node is parameters, build, spin (the tools above need no ROS)
add_library(gcp_ros_adapters src/ros/reporter.cpp src/ros/ros_planner.cpp src/ros/ros_sim.cpp)
gcp_link(gcp_ros_adapters)
target_include_directories(gcp_ros_adapters PUBLIC src)  # "ros/ros_sim.h", ...
gcp_add_node(agent_node nodes/agent_node.cpp)
target_link_libraries(agent_node gcp_ros_adapters)
install(TARGETS gcp_cli gcp_ros_adapters
        ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
        LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(${PROJECT_NAME}_cli_tests test/test_cli.cpp test/test_resume.cpp)
  target_link_libraries(${PROJECT_NAME}_cli_tests gtest_main yaml-cpp)
  target_compile_definitions(${PROJECT_NAME}_cli_tests PRIVATE GCP_TRAIN="$<TARGET_FILE:gcp_train>" GCP_EVAL="$<TARGET_FILE:gcp_eval>"
                             GCP_PROBE="$<TARGET_FILE:gcp_probe>")
  add_dependencies(${PROJECT_NAME}_cli_tests gcp_train gcp_eval gcp_probe)
  # issue 12's table of bad inputs to the tools (test/bad_inputs.yaml)
  catkin_add_gtest(gcp_bad_input_tests test/test_bad_inputs.cpp)
  target_link_libraries(gcp_bad_input_tests gtest_main yaml-cpp)
  target_compile_definitions(gcp_bad_input_tests PRIVATE GCP_TRAIN="$<TARGET_FILE:gcp_train>" GCP_EVAL="$<TARGET_FILE:gcp_eval>"
                             GCP_PROBE="$<TARGET_FILE:gcp_probe>" GCP_BAD_INPUTS="${CMAKE_CURRENT_SOURCE_DIR}/test/bad_inputs.yaml")
  add_dependencies(gcp_bad_input_tests gcp_train gcp_eval gcp_probe)
  # the ROS adapters' message conversions, without a master
  catkin_add_gtest(gcp_ros_adapter_tests test/test_ros_adapters.cpp)
  gcp_link(gcp_ros_adapter_tests)
  target_link_libraries(gcp_ros_adapter_tests gcp_ros_adapters gtest_main)
endif()
