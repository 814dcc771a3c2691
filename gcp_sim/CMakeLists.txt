cmake_minimum_required(VERSION 3.16)
project(gcp_sim CXX)

find_package(catkin REQUIRED COMPONENTS gcp_core gcp_msgs geometry_msgs nav_msgs roscpp rosgraph_msgs tf2_ros visualization_msgs)
catkin_package(CATKIN_DEPENDS gcp_core gcp_msgs geometry_msgs nav_msgs roscpp rosgraph_msgs tf2_ros visualization_msgs)
include_directories(${catkin_INCLUDE_DIRS})

gcp_add_node(sim_node src/sim_node.cpp)
