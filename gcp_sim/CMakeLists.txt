cmake_minimum_required(VERSION 3.16)
project(gcp_sim CXX)

find_package(catkin REQUIRED COMPONENTS gcp_core gcp_msgs roscpp rosgraph_msgs geometry_msgs tf2_ros visualization_msgs)
catkin_package()

gcp_add_node(sim_node src/sim_node.cpp)
