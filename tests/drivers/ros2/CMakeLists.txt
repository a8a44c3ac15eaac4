# The ROS 2 storage and serialisation tests (drivers/ros2): C++20, no ROS 1, no DDS.
file(GLOB ROS2_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/*_support.cpp)
add_executable(camstick_ros2_tests ${ROS2_TEST_SOURCES})
target_include_directories(camstick_ros2_tests PRIVATE ${CMAKE_SOURCE_DIR})
find_package(SQLite3 REQUIRED)  # fixtures of older rosbag2 schema versions
find_package(PkgConfig REQUIRED)
pkg_check_modules(ROS2_TEST_LZ4 REQUIRED IMPORTED_TARGET liblz4)  # an lz4 frame fixture
target_link_libraries(camstick_ros2_tests PRIVATE camstick_ros2 SQLite::SQLite3 PkgConfig::ROS2_TEST_LZ4
  nlohmann_json::nlohmann_json GTest::gtest_main GTest::gmock)
# The import and export as users run them (recording_cli_test.cpp).
target_compile_definitions(camstick_ros2_tests PRIVATE CAMSTICK_BINARY="$<TARGET_FILE:camstick>")
add_dependencies(camstick_ros2_tests camstick)

# The independent clients (MCAP's and Foxglove's own TypeScript libraries, pinned in
# js/package-lock.json at versions that run on Debian 12's Node 18: rosmsg2-serialization
# 2.x, as 3.x asks for Node 20) are installed into the build tree by `npm ci`; without
# node and npm the tests that need them skip, saying so.
find_program(CAMSTICK_NODE node)
find_program(CAMSTICK_NPM npm)
set(ROS2_JS_SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/js)
set(ROS2_JS_BUILD ${CMAKE_CURRENT_BINARY_DIR}/js)
if(CAMSTICK_NODE AND CAMSTICK_NPM)
  add_custom_command(OUTPUT ${ROS2_JS_BUILD}/node_modules/.package-lock.json
    COMMAND ${CMAKE_COMMAND} -E make_directory ${ROS2_JS_BUILD}
    COMMAND ${CMAKE_COMMAND} -E copy ${ROS2_JS_SOURCE}/package.json ${ROS2_JS_SOURCE}/package-lock.json ${ROS2_JS_BUILD}
    COMMAND ${CAMSTICK_NPM} ci --no-audit --no-fund --loglevel=error --prefix ${ROS2_JS_BUILD}
    DEPENDS ${ROS2_JS_SOURCE}/package.json ${ROS2_JS_SOURCE}/package-lock.json
    COMMENT "npm ci: the pinned independent MCAP/CDR clients of the ROS 2 tests")
  add_custom_target(camstick_ros2_js ALL DEPENDS ${ROS2_JS_BUILD}/node_modules/.package-lock.json)
  add_dependencies(camstick_ros2_tests camstick_ros2_js)
  target_compile_definitions(camstick_ros2_tests PRIVATE CAMSTICK_NODE="${CAMSTICK_NODE}")
else()
  target_compile_definitions(camstick_ros2_tests PRIVATE CAMSTICK_NODE="")
endif()
target_compile_definitions(camstick_ros2_tests PRIVATE CAMSTICK_JS_SCRIPTS="${ROS2_JS_SOURCE}"
  CAMSTICK_JS_MODULES="${ROS2_JS_BUILD}/node_modules")
gtest_discover_tests(camstick_ros2_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
