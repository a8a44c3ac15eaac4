# One test binary over every tests/**/*_test.cpp (names mirror the code they test).
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB_RECURSE TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
# tests/drivers includes ROS headers (C++17): a binary of its own (tests/drivers/CMakeLists.txt).
list(FILTER TEST_SOURCES EXCLUDE REGEX "/tests/drivers/")
add_executable(camstick_tests ${TEST_SOURCES})
target_include_directories(camstick_tests PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(camstick_tests PRIVATE camstick_experiments GTest::gtest_main GTest::gmock)
target_compile_definitions(camstick_tests PRIVATE CAMSTICK_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  CAMSTICK_BINARY="$<TARGET_FILE:camstick>")
add_dependencies(camstick_tests camstick)
gtest_discover_tests(camstick_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
add_subdirectory(drivers)
