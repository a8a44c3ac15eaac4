# The libFuzzer harnesses of the file readers (tests/fuzz/*_fuzz.cpp), a build of its own:
# clang++-14 with -fsanitize=fuzzer,address over the reader sources only (core/io,
# core/geometry, core/camera, the scenario loader of sim/, the recording formats of
# drivers/formats, the rosbag importer of drivers/ros1 and the ROS 2 storage of
# drivers/ros2), as static libraries so that a harness pulls in just the objects it needs. Driven by tools/fuzz/run.sh.
cmake_minimum_required(VERSION 3.22)
project(camstick_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../..)
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(nlohmann_json REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
# The scenario reader validates the `world:` section and the `lighthouse` noise profile
# (sim/world, sim/lighthouse, sim/imu): those need Ceres and Bullet too.
find_package(Ceres 2.1 REQUIRED)
find_package(Bullet REQUIRED)
find_package(ZLIB REQUIRED)
# catkin runs Python with catkin_pkg: Debian's python3, not a pyenv shim; no catkin tests.
set(PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Debian's python3 for catkin")
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Debian's python3 for ament (rosbag_storage)")
set(CATKIN_ENABLE_TESTING OFF CACHE BOOL "catkin's own test targets are not wanted here" FORCE)
find_package(catkin REQUIRED COMPONENTS roscpp rosbag geometry_msgs sensor_msgs std_msgs tf2_msgs)

set(SANITIZE -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -g -O1)
file(GLOB READER_SOURCES CONFIGURE_DEPENDS ${SOURCE_ROOT}/core/io/*.cpp ${SOURCE_ROOT}/core/geometry/*.cpp
  ${SOURCE_ROOT}/core/camera/*.cpp ${SOURCE_ROOT}/sim/world/*.cpp ${SOURCE_ROOT}/sim/lighthouse/*.cpp
  ${SOURCE_ROOT}/sim/imu/*.cpp ${SOURCE_ROOT}/core/fusion/*.cpp ${SOURCE_ROOT}/core/stream/*.cpp
  ${SOURCE_ROOT}/core/system/*.cpp ${SOURCE_ROOT}/drivers/formats/*.cpp ${SOURCE_ROOT}/drivers/tf/*.cpp
  # the scenario reader reads its calibration: section with core/handeye's reader
  ${SOURCE_ROOT}/core/handeye/*.cpp ${SOURCE_ROOT}/core/eval/*.cpp)
# version.cpp needs the generated commit header of the main build: a fixed one here.
file(WRITE ${CMAKE_BINARY_DIR}/generated/camstick_commit.h "#pragma once\n#define CAMSTICK_GIT_COMMIT \"fuzz\"\n")
add_library(fuzz_readers STATIC ${READER_SOURCES} ${SOURCE_ROOT}/core/version.cpp
  ${SOURCE_ROOT}/sim/scenario.cpp ${SOURCE_ROOT}/sim/motion.cpp ${SOURCE_ROOT}/sim/noise.cpp
  ${SOURCE_ROOT}/sim/noise_registry.cpp ${SOURCE_ROOT}/sim/random_streams.cpp
  ${SOURCE_ROOT}/tests/fuzz/fuzz_support.cpp)
target_include_directories(fuzz_readers PUBLIC ${SOURCE_ROOT} ${CMAKE_BINARY_DIR}/generated)
target_include_directories(fuzz_readers SYSTEM PUBLIC ${BULLET_INCLUDE_DIRS})
target_compile_definitions(fuzz_readers PUBLIC CAMSTICK_VERSION="fuzz")
target_compile_options(fuzz_readers PUBLIC ${SANITIZE})
target_link_libraries(fuzz_readers PUBLIC Eigen3::Eigen yaml-cpp fmt::fmt ${OpenCV_LIBS}
  nlohmann_json::nlohmann_json OpenSSL::Crypto Ceres::ceres ${BULLET_LIBRARIES} ZLIB::ZLIB)

# The rosbag importer: C++17, as in the main build (ROS 1 headers are not C++20).
add_library(fuzz_rosbag STATIC ${SOURCE_ROOT}/drivers/ros1/bag_import.cpp ${SOURCE_ROOT}/drivers/ros1/conversions.cpp
  ${SOURCE_ROOT}/drivers/ros1/image_conversion.cpp ${SOURCE_ROOT}/drivers/ros1/covariance_convention.cpp
  ${SOURCE_ROOT}/drivers/ros1/bag_structure.cpp ${SOURCE_ROOT}/drivers/ros1/message_bounds.cpp
  ${SOURCE_ROOT}/drivers/ros1/decoded_values.cpp ${SOURCE_ROOT}/drivers/ros1/carried_dataset.cpp
  ${SOURCE_ROOT}/drivers/ros1/image_layout.cpp)
set_target_properties(fuzz_rosbag PROPERTIES CXX_STANDARD 17)
target_include_directories(fuzz_rosbag SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(fuzz_rosbag PUBLIC fuzz_readers ${catkin_LIBRARIES})

# The ROS 2 storage and serialisation (drivers/ros2: MCAP, CDR, rosbag2 sqlite3), C++20.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
find_package(SQLite3 REQUIRED)
file(GLOB ROS2_SOURCES CONFIGURE_DEPENDS ${SOURCE_ROOT}/drivers/ros2/*.cpp)
add_library(fuzz_ros2 STATIC ${ROS2_SOURCES} ${SOURCE_ROOT}/drivers/ros1/covariance_convention.cpp
  ${SOURCE_ROOT}/drivers/ros1/carried_dataset.cpp ${SOURCE_ROOT}/drivers/ros1/image_layout.cpp)
target_link_libraries(fuzz_ros2 PUBLIC fuzz_readers PkgConfig::ZSTD PkgConfig::LZ4 SQLite::SQLite3 ZLIB::ZLIB)
set(ROS2_HARNESSES mcap_fuzz cdr_fuzz rosbag2_sqlite_fuzz rosbag2_metadata_fuzz)

file(GLOB HARNESSES CONFIGURE_DEPENDS ${SOURCE_ROOT}/tests/fuzz/*_fuzz.cpp)
foreach(harness ${HARNESSES})
  get_filename_component(name ${harness} NAME_WE)
  add_executable(${name} ${harness})
  if(name STREQUAL "rosbag_fuzz")
    target_link_libraries(${name} PRIVATE fuzz_rosbag)
  elseif(name IN_LIST ROS2_HARNESSES)
    target_link_libraries(${name} PRIVATE fuzz_ros2)
  else()
    target_link_libraries(${name} PRIVATE fuzz_readers)
  endif()
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
