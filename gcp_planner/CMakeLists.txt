cmake_minimum_required(VERSION 3.16)
project(gcp_planner CXX)

find_package(catkin REQUIRED COMPONENTS gcp_core gcp_msgs nav_msgs roscpp visualization_msgs)
catkin_package(CATKIN_DEPENDS gcp_core gcp_msgs nav_msgs roscpp visualization_msgs)
include_directories(${catkin_INCLUDE_DIRS})

gcp_add_node(planner_node src/planner_node.cpp)
