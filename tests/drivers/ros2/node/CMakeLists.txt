# The ROS 2 node's tests: `camstick node --ros2` (Cyclone DDS) against Fast DDS peers and the
# HIL over ROS 2, on the loopback, each test in a DDS domain of its own. C++20, no ROS 1.
file(GLOB ROS2_NODE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(camstick_ros2_node_tests ${ROS2_NODE_TEST_SOURCES})
target_include_directories(camstick_ros2_node_tests PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(camstick_ros2_node_tests PRIVATE camstick_hil_ros2 camstick_ros2_fastdds camstick_live
  GTest::gtest_main)
target_compile_definitions(camstick_ros2_node_tests PRIVATE CAMSTICK_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  CAMSTICK_BINARY="$<TARGET_FILE:camstick>")
add_dependencies(camstick_ros2_node_tests camstick)
gtest_discover_tests(camstick_ros2_node_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 180)
