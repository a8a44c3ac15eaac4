# The ROS driver tests: C++17 (ROS 1 headers), one binary, one ctest entry, so that the
# roscore it needs starts once (about 2-6 s) for all of them.
file(GLOB_RECURSE ROS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/*_support.cpp)
# tests/drivers/ros2 has no ROS 1 (C++20): a binary of its own (tests/drivers/ros2/CMakeLists.txt).
list(FILTER ROS_TEST_SOURCES EXCLUDE REGEX "/tests/drivers/ros2/")
add_subdirectory(ros2)
add_subdirectory(ros2/node)
add_executable(camstick_ros_tests ${ROS_TEST_SOURCES})
set_target_properties(camstick_ros_tests PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_include_directories(camstick_ros_tests PRIVATE ${CMAKE_SOURCE_DIR})
target_include_directories(camstick_ros_tests SYSTEM PRIVATE ${CAMSTICK_CATKIN_INCLUDE_DIRS})
# camstick_commands and camstick_experiments (object libraries, linked directly): the
# program's commands, which filter_registration_test.cpp runs in this process.
target_link_libraries(camstick_ros_tests PRIVATE camstick_commands camstick_experiments camstick_drivers
  ${CAMSTICK_CATKIN_LIBRARIES} GTest::gtest GTest::gmock)
target_compile_definitions(camstick_ros_tests PRIVATE CAMSTICK_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  CAMSTICK_BINARY="$<TARGET_FILE:camstick>")
add_dependencies(camstick_ros_tests camstick)
add_test(NAME camstick_ros_tests COMMAND camstick_ros_tests)
set_tests_properties(camstick_ros_tests PROPERTIES TIMEOUT 600)
