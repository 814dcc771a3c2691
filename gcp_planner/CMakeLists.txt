cmake_minimum_required(VERSION 3.16)
project(gcp_planner CXX)

find_package(catkin REQUIRED COMPONENTS gcp_core gcp_msgs roscpp nav_msgs visualization_msgs)
catkin_package()

gcp_add_node(planner_node src/planner_node.cpp)
