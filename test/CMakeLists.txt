cmake_minimum_required(VERSION 3.16)
project(gcp_test CXX)

find_package(catkin REQUIRED COMPONENTS gcp_core gcp_msgs roscpp nav_msgs)
# gcp_planner and gcp_sim are run by the launch files, not linked
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(yaml-cpp REQUIRED)
catkin_package()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  # one gtest client per launch file
  foreach(t planner_service:planner sim_lockstep:sim_lockstep execute:execute)
    string(REPLACE ":" ";" parts ${t})
    list(GET parts 0 client)
    list(GET parts 1 launch)
    add_rostest_gtest(${client}_test test/${launch}.test test/test_${client}.cpp)
    target_include_directories(${client}_test PRIVATE ${catkin_INCLUDE_DIRS})
    target_link_libraries(${client}_test ${catkin_LIBRARIES} Eigen3::Eigen OpenMP::OpenMP_CXX yaml-cpp)
    target_compile_features(${client}_test PRIVATE cxx_std_17)
    add_dependencies(${client}_test ${catkin_EXPORTED_TARGETS})
  endforeach()
endif()
