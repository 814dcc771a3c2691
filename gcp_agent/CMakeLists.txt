cmake_minimum_required(VERSION 3.16)
project(gcp_agent CXX)

find_package(catkin REQUIRED COMPONENTS gcp_core)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(yaml-cpp REQUIRED)
catkin_package()

add_library(gcp_cli src/cli.cpp)
target_include_directories(gcp_cli PUBLIC src ${catkin_INCLUDE_DIRS})
target_link_libraries(gcp_cli PUBLIC ${catkin_LIBRARIES} Eigen3::Eigen OpenMP::OpenMP_CXX yaml-cpp)
target_compile_features(gcp_cli PUBLIC cxx_std_17)

foreach(tool gcp_train gcp_eval gcp_bench)
  add_executable(${tool} src/${tool}.cpp)
  target_link_libraries(${tool} gcp_cli)
  install(TARGETS ${tool} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
endforeach()
