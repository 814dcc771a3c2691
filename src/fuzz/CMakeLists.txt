# The libFuzzer targets (issue 12, item 5), a separate build with Debian's clang: gcp_core's sources compiled with
# the fuzzer's coverage, AddressSanitizer and UndefinedBehaviorSanitizer, one binary per input format.
# scripts/fuzz configures this folder into build_fuzz/ and runs each target; nothing here is part of catkin's build.
cmake_minimum_required(VERSION 3.16)
project(gcp_fuzz CXX)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(mujoco REQUIRED)
find_package(ompl REQUIRED)

set(sanitize -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
file(GLOB_RECURSE core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/../src/*.cpp)
add_library(gcp_core_fuzz STATIC ${core_sources} entries.cpp)
target_include_directories(gcp_core_fuzz PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../include)
target_include_directories(gcp_core_fuzz SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
target_compile_features(gcp_core_fuzz PUBLIC cxx_std_17)
target_compile_definitions(gcp_core_fuzz PRIVATE GCP_CORE_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../config")
target_compile_options(gcp_core_fuzz PUBLIC -g -O1 -fsanitize=fuzzer-no-link ${sanitize})
target_link_libraries(gcp_core_fuzz PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX yaml-cpp mujoco::mujoco ${OMPL_LIBRARIES})

foreach(target env_yaml case_file checkpoint)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} gcp_core_fuzz)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer ${sanitize})
endforeach()
