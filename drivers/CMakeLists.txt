# camstick_drivers: the real backends on the same core the simulator feeds.
#   camstick_live  drivers/live/*.cpp  the middleware-free part of every live node and HIL:
#                  the live fusion core (LiveFusion, the causal ordering rule's live side),
#                  the connection merge, the node's configuration and summary files, the
#                  output writer, latency histograms, child processes. The ROS 1 and the
#                  ROS 2 node link it; no ROS type. C++17, as the ROS units that include it.
#   camstick_tf    drivers/tf/*.cpp    the tf tree (/tf, /tf_static, interpolation) and the
#                  composition of tracker poses along it: plain C++ on core types, no ROS,
#                  so that the ROS 1 and ROS 2 imports and nodes share it. C++17, as the
#                  ROS translation units that include it.
#   camstick_ros1  drivers/ros1/*.cpp  ROS 1 (roscpp, rosbag, tf2): messages <-> core types,
#                  the live node, bag import/export. Compiled as C++17: ROS 1 headers do not
#                  compile as C++20 (std::allocator<void>::rebind in std_msgs/Header.h).
#                  Its public headers are plain C++ (no ROS type), except
#                  drivers/ros1/conversions.h, which only ROS translation units include.
#   camstick_hil   drivers/hil/*.cpp   the hardware-in-the-loop steps no middleware is part of
#                  (drivers/hil/hil_steps.h) and its report; the only driver code that links
#                  the simulator (the node itself never needs sim).
#   camstick_hil_ros1  drivers/hil/ros1/*.cpp  the HIL's ROS 1 player, recorder and client.
#   camstick_hil_ros2  drivers/hil/ros2/*.cpp  the HIL over ROS 2: the Fast DDS player and
#                  recorder around `camstick node --ros2`.
#   camstick_ros2  drivers/ros2/*.cpp  ROS 2 without ROS: CDR, message definitions, MCAP and
#                  rosbag2 sqlite3 storage (libzstd, liblz4, libsqlite3, zlib's CRC32). C++20,
#                  no ROS 1 and no DDS.
#   camstick_ros2_node  drivers/ros2/dds/*.cpp drivers/ros2/node/*.cpp  the live ROS 2 node on
#                  Cyclone DDS's C API (ROS 2's wire names, QoS and CDR; the codec's bytes
#                  through a sertype of its own), on camstick_live and camstick_tf. C++20.
#   camstick_ros2_fastdds  drivers/ros2/fastdds/*.cpp  Fast DDS participants on the loopback
#                  with the types fastddsgen generates at build time from the IDL that
#                  camstick_ros2_idl writes from the message definitions (message_idl.h):
#                  the HIL's player and recorder and the interoperability tests. Never linked
#                  by the node.
#   camstick_ros_conventions  drivers/ros1/covariance_convention.cpp, image_layout.cpp,
#                  carried_dataset.cpp: plain C++ shared by the ROS 1 and ROS 2 code (ROS's
#                  pose covariance convention, Image pixel layouts, the dataset an export
#                  carries).
#   camstick_drivers  the non-ROS recording formats (drivers/formats/*.cpp, C++20) and the
#                  link target the CLI uses for all of the above.
set(CATKIN_ENABLE_TESTING OFF CACHE BOOL "catkin's own test targets are not wanted here" FORCE)
find_package(catkin REQUIRED COMPONENTS roscpp rosbag tf2 tf2_ros tf2_msgs geometry_msgs sensor_msgs
  diagnostic_msgs std_msgs)

file(GLOB LIVE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/live/*.cpp)
add_library(camstick_live STATIC ${LIVE_SOURCES})
set_target_properties(camstick_live PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_link_libraries(camstick_live PUBLIC camstick_core PRIVATE Threads::Threads)
file(GLOB TF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tf/*.cpp)
add_library(camstick_tf STATIC ${TF_SOURCES})
set_target_properties(camstick_tf PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_link_libraries(camstick_tf PUBLIC camstick_core)

file(GLOB ROS1_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ros1/*.cpp)
set(ROS_CONVENTION_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/ros1/covariance_convention.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ros1/image_layout.cpp ${CMAKE_CURRENT_SOURCE_DIR}/ros1/carried_dataset.cpp)
list(REMOVE_ITEM ROS1_SOURCES ${ROS_CONVENTION_SOURCES})
add_library(camstick_ros_conventions STATIC ${ROS_CONVENTION_SOURCES})
target_link_libraries(camstick_ros_conventions PUBLIC camstick_core)
add_library(camstick_ros1 STATIC ${ROS1_SOURCES})
set_target_properties(camstick_ros1 PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_include_directories(camstick_ros1 SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(camstick_ros1 PUBLIC camstick_live camstick_core camstick_ros_conventions camstick_tf
  PRIVATE ${catkin_LIBRARIES} Threads::Threads)

find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
find_package(SQLite3 REQUIRED)
find_package(ZLIB REQUIRED)
file(GLOB ROS2_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ros2/*.cpp)
add_library(camstick_ros2 STATIC ${ROS2_SOURCES})
target_link_libraries(camstick_ros2 PUBLIC camstick_core camstick_ros_conventions camstick_tf
  PRIVATE PkgConfig::ZSTD PkgConfig::LZ4 SQLite::SQLite3 ZLIB::ZLIB)

find_package(CycloneDDS 0.10 REQUIRED)
file(GLOB ROS2_NODE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ros2/dds/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/ros2/node/*.cpp)
add_library(camstick_ros2_node STATIC ${ROS2_NODE_SOURCES})
target_link_libraries(camstick_ros2_node PUBLIC camstick_ros2 camstick_live camstick_tf CycloneDDS::ddsc
  PRIVATE Threads::Threads)

# The IDL of the ROS 2 messages, from their definitions; Fast DDS's C++ types from it.
add_executable(camstick_ros2_idl ros2/idl/write_idl.cpp)
target_link_libraries(camstick_ros2_idl PRIVATE camstick_ros2)
find_package(fastrtps 2.9 REQUIRED)
find_package(fastcdr REQUIRED)
find_program(CAMSTICK_FASTDDSGEN fastddsgen REQUIRED)
set(ROS2_IDL_DIR ${CMAKE_CURRENT_BINARY_DIR}/ros2_idl)
set(ROS2_FASTDDS_GENERATED ${ROS2_IDL_DIR}/ros2_messages.cxx ${ROS2_IDL_DIR}/ros2_messagesPubSubTypes.cxx)
add_custom_command(OUTPUT ${ROS2_IDL_DIR}/ros2_messages.idl ${ROS2_FASTDDS_GENERATED}
  ${ROS2_IDL_DIR}/ros2_messages.h ${ROS2_IDL_DIR}/ros2_messagesPubSubTypes.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ROS2_IDL_DIR}
  COMMAND camstick_ros2_idl ${ROS2_IDL_DIR}/ros2_messages.idl
  COMMAND ${CAMSTICK_FASTDDSGEN} -replace -d ${ROS2_IDL_DIR} ${ROS2_IDL_DIR}/ros2_messages.idl
  DEPENDS camstick_ros2_idl
  COMMENT "ROS 2 message IDL from the message definitions; Fast DDS types from it (fastddsgen)")
# The IDL for others (idlc's Cyclone C types in the tests): a target to depend on.
add_custom_target(camstick_ros2_idl_file DEPENDS ${ROS2_IDL_DIR}/ros2_messages.idl)
set(CAMSTICK_ROS2_IDL ${ROS2_IDL_DIR}/ros2_messages.idl CACHE INTERNAL "the generated ROS 2 message IDL")
file(GLOB ROS2_FASTDDS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ros2/fastdds/*.cpp)
add_library(camstick_ros2_fastdds STATIC ${ROS2_FASTDDS_SOURCES} ${ROS2_FASTDDS_GENERATED})
target_include_directories(camstick_ros2_fastdds SYSTEM PRIVATE ${ROS2_IDL_DIR})
# fastddsgen's code has unused parameters and old-style casts: not ours to fix.
set_source_files_properties(${ROS2_FASTDDS_GENERATED} PROPERTIES COMPILE_OPTIONS "-w")
target_link_libraries(camstick_ros2_fastdds PUBLIC camstick_ros2 PRIVATE fastrtps fastcdr Threads::Threads)

file(GLOB HIL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hil/*.cpp)
add_library(camstick_hil STATIC ${HIL_SOURCES})
set_target_properties(camstick_hil PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_link_libraries(camstick_hil PUBLIC camstick_live camstick_sim PRIVATE Threads::Threads
  nlohmann_json::nlohmann_json)
target_compile_definitions(camstick_hil PRIVATE CAMSTICK_PYTHON="${CAMSTICK_PYTHON}" CAMSTICK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

file(GLOB HIL_ROS1_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hil/ros1/*.cpp)
add_library(camstick_hil_ros1 STATIC ${HIL_ROS1_SOURCES})
set_target_properties(camstick_hil_ros1 PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_include_directories(camstick_hil_ros1 SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
target_link_libraries(camstick_hil_ros1 PUBLIC camstick_hil camstick_ros1 PRIVATE ${catkin_LIBRARIES} Threads::Threads)

file(GLOB HIL_ROS2_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hil/ros2/*.cpp)
add_library(camstick_hil_ros2 STATIC ${HIL_ROS2_SOURCES})
target_link_libraries(camstick_hil_ros2 PUBLIC camstick_hil camstick_ros2_fastdds camstick_ros2 PRIVATE Threads::Threads)

# ROS include directories and libraries for the C++17 test binary of tests/drivers.
set(CAMSTICK_CATKIN_INCLUDE_DIRS ${catkin_INCLUDE_DIRS} PARENT_SCOPE)
set(CAMSTICK_CATKIN_LIBRARIES ${catkin_LIBRARIES} PARENT_SCOPE)

file(GLOB FORMAT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/formats/*.cpp)
if(FORMAT_SOURCES)
  add_library(camstick_drivers STATIC ${FORMAT_SOURCES})
  target_link_libraries(camstick_drivers PUBLIC camstick_ros1 camstick_ros2 camstick_ros2_node camstick_hil_ros1 camstick_hil_ros2 camstick_core
    PRIVATE ZLIB::ZLIB)  # ZLIB: libsurvive's .rec.gz (Debian zlib1g-dev)
else()
  add_library(camstick_drivers INTERFACE)
  target_link_libraries(camstick_drivers INTERFACE camstick_ros1 camstick_ros2 camstick_ros2_node camstick_hil_ros1 camstick_hil_ros2 camstick_core)
endif()
