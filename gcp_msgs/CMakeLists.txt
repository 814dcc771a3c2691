cmake_minimum_required(VERSION 3.16)
project(gcp_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs)
add_message_files(FILES Action.msg GoalSwitch.msg State.msg TrainingStatus.msg)
add_service_files(FILES NextGoals.srv PlanPath.srv Reset.srv)
generate_messages(DEPENDENCIES std_msgs)
catkin_package(CATKIN_DEPENDS message_runtime std_msgs)
