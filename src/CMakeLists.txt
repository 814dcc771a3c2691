cmake_minimum_required(VERSION 3.16)
project(gcp_core CXX)

find_package(catkin REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(mujoco REQUIRED)
find_package(ompl REQUIRED)  # /usr/share/ompl/cmake/omplConfig.cmake: OMPL_INCLUDE_DIRS, OMPL_LIBRARIES

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES gcp_core
  DEPENDS EIGEN3 YAML_CPP
  CFG_EXTRAS gcp_core-extras.cmake
)

add_library(gcp_core
  src/agent/agent_spec.cpp
  src/agent/goal_tracker.cpp
  src/agent/policy.cpp
  src/agent/xgc.cpp
  src/env/dubins_hallway.cpp
  src/env/gc_cartpole.cpp
  src/env/gc_humanoid.cpp
  src/env/grid_map.cpp
  src/env/mujoco_sim.cpp
  src/env/registry.cpp
  src/env/snake_maze.cpp
  src/nn/mlp.cpp
  src/planner/graph_planner.cpp
  src/planner/line_planner.cpp
  src/planner/ompl_planner.cpp
  src/replay/episode_buffer.cpp
  src/sac/sac.cpp
  src/tabular/directed_grid.cpp
  src/train/episode_driver.cpp
  src/train/evaluator.cpp
  src/train/run_folder.cpp
  src/train/run_logs.cpp
  src/train/train_config.cpp
  src/train/trainer.cpp
  src/util/yaml_util.cpp
)
target_include_directories(gcp_core PUBLIC include)
target_include_directories(gcp_core SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
target_compile_features(gcp_core PUBLIC cxx_std_17)
target_compile_definitions(gcp_core PRIVATE GCP_CORE_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config")
target_link_libraries(gcp_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX yaml-cpp mujoco::mujoco ${OMPL_LIBRARIES})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(gcp_core_tests
    test/test_mlp.cpp
    test/test_sac.cpp
    test/test_dubins.cpp
    test/test_snake_maze.cpp
    test/test_cartpole.cpp
    test/test_humanoid.cpp
    test/test_planner.cpp
    test/test_ompl.cpp
    test/test_xgc.cpp
    test/test_replay.cpp
    test/test_tabular.cpp
    test/test_config.cpp
    test/test_training.cpp
    test/test_golden.cpp
  )
  target_link_libraries(gcp_core_tests gcp_core gtest_main)
  target_compile_definitions(gcp_core_tests PRIVATE GCP_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test")
endif()

install(TARGETS gcp_core ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION} LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
