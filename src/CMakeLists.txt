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
  LIBRARIES ${PROJECT_NAME}
  DEPENDS EIGEN3 YAML_CPP
  CFG_EXTRAS ${PROJECT_NAME}-extras.cmake
)

# every source under src/ (one folder per subsystem, mirroring include/gcp_core/): a new environment or planner
# is its .h/.cpp pair and a row of env/registry.cpp's tables, with no list here to edit
file(GLOB_RECURSE GCP_CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
add_library(${PROJECT_NAME} ${GCP_CORE_SOURCES})
target_include_directories(${PROJECT_NAME} PUBLIC include)
target_include_directories(${PROJECT_NAME} SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})  # no public header includes OMPL
target_compile_features(${PROJECT_NAME} PUBLIC cxx_std_17)
target_compile_definitions(${PROJECT_NAME} PRIVATE GCP_CORE_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config")
# what a run's meta.yaml says it was built from: read at configure time (scripts/setup configures on every call) and
# written to a header that run_meta.cpp alone includes. configure_file rewrites it only when its text changes, so a
# new commit recompiles that one file (a per-source COMPILE_DEFINITIONS lands in the target's flags.make, which every
# object depends on: it rebuilt the whole core on each commit)
execute_process(COMMAND git describe --always --dirty WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                OUTPUT_VARIABLE GCP_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT GCP_GIT_DESCRIBE)
  set(GCP_GIT_DESCRIBE "unknown (not a git checkout)")
endif()
string(TOUPPER "${CMAKE_BUILD_TYPE}" GCP_BUILD_TYPE_UPPER)
get_directory_property(GCP_COMPILE_OPTIONS COMPILE_OPTIONS)
string(REPLACE ";" " " GCP_COMPILE_OPTIONS "${GCP_COMPILE_OPTIONS}")
set(GCP_CXX_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${GCP_BUILD_TYPE_UPPER}} ${GCP_COMPILE_OPTIONS}")
configure_file(cmake/gcp_build_info.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/gcp_build_info.h @ONLY)
if(IS_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/generated")  # made by configure_file; catkin_lint, reading statically, needs the check
  target_include_directories(${PROJECT_NAME} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
endif()
target_link_libraries(${PROJECT_NAME} PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX yaml-cpp mujoco::mujoco ${OMPL_LIBRARIES})

if(CATKIN_ENABLE_TESTING)
  catkin_add_gtest(${PROJECT_NAME}_tests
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
    test/test_state_file.cpp
    test/test_fuzz_regressions.cpp
    fuzz/entries.cpp
  )
  target_link_libraries(${PROJECT_NAME}_tests ${PROJECT_NAME} gtest_main)
  target_compile_definitions(${PROJECT_NAME}_tests PRIVATE GCP_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/test"
                             GCP_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz")
endif()

install(TARGETS ${PROJECT_NAME} ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION} LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
