cmake_minimum_required(VERSION 3.22)
project(camstick VERSION 0.1.0 LANGUAGES CXX)

# Release unless asked otherwise: the simulator and the benchmarks are meaningless in Debug.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Several build directories share one compiler cache when ccache is installed.
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Debian's python3, not a pyenv shim without Debian's modules (catkin_pkg, matplotlib).
set(CAMSTICK_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with matplotlib for the figures")

option(CAMSTICK_BUILD_TESTS "Build the test suite" ON)
option(CAMSTICK_BUILD_BENCH "Build the benchmarks" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs calib3d aruco)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(Threads REQUIRED)

# The commit is part of every result; a run is a function of scenario, seed and code.
add_custom_target(camstick_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
          -DOUT=${CMAKE_BINARY_DIR}/generated/camstick_commit.h -P ${CMAKE_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/camstick_commit.h
  COMMENT "Recording the git commit")

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

add_subdirectory(core)
add_subdirectory(sim)
if(EXISTS ${CMAKE_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
# ROS 1 (Debian's noetic packages, in the quick start) is required: the live node, the
# rosbag import/export and the hardware-in-the-loop check are part of camstick.
add_subdirectory(drivers)
add_subdirectory(experiments)
add_subdirectory(cli)

if(CAMSTICK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CAMSTICK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
