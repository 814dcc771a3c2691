# Loaded by find_package(catkin COMPONENTS gcp_core): the dependencies every gcp package links with,
# and helpers so that each node package states only its node.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(mujoco REQUIRED)
find_package(ompl REQUIRED)

# gcp_link(target): C++17, the catkin components found by the caller (gcp_core among them), Eigen,
# OpenMP, yaml-cpp, MuJoCo and OMPL, built after the caller's message targets.
function(gcp_link target)
  target_include_directories(${target} PRIVATE ${catkin_INCLUDE_DIRS})
  target_include_directories(${target} SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(${target} ${catkin_LIBRARIES} Eigen3::Eigen OpenMP::OpenMP_CXX yaml-cpp mujoco::mujoco ${OMPL_LIBRARIES})
  target_compile_features(${target} PRIVATE cxx_std_17)
  if(catkin_EXPORTED_TARGETS)
    add_dependencies(${target} ${catkin_EXPORTED_TARGETS})
  endif()
endfunction()

# gcp_add_node(target source...): a thin ROS node over gcp_core, linked by gcp_link and installed.
function(gcp_add_node target)
  add_executable(${target} ${ARGN})
  gcp_link(${target})
  install(TARGETS ${target} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endfunction()
