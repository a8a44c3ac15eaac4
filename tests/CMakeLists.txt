# One test binary over every tests/**/*_test.cpp (names mirror the code they test).
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB_RECURSE TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
# tests/drivers includes ROS headers (C++17): a binary of its own (tests/drivers/CMakeLists.txt).
list(FILTER TEST_SOURCES EXCLUDE REGEX "/tests/drivers/")
# cli/heap_tunables.cpp is the launcher's and the program's; its test calls it directly.
add_executable(camstick_tests ${TEST_SOURCES} ${CMAKE_SOURCE_DIR}/cli/heap_tunables.cpp)
target_include_directories(camstick_tests PRIVATE ${CMAKE_SOURCE_DIR})
find_package(ZLIB REQUIRED)  # a .rec.gz fixture of the import test
target_link_libraries(camstick_tests PRIVATE camstick_experiments GTest::gtest_main GTest::gmock ZLIB::ZLIB)
target_compile_definitions(camstick_tests PRIVATE CAMSTICK_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  CAMSTICK_BINARY="$<TARGET_FILE:camstick>")
add_dependencies(camstick_tests camstick)
gtest_discover_tests(camstick_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
add_subdirectory(drivers)

# The short libFuzzer run of every reader (tools/fuzz/run.sh: its own clang++-14 build,
# a few seconds per target). Registered only when clang++-14 is installed; run.sh exits
# 77 (skipped) when the compiler cannot build a fuzzer.
find_program(CAMSTICK_FUZZ_CXX clang++-14)
if(CAMSTICK_FUZZ_CXX)
  add_test(NAME fuzz_readers_short COMMAND ${CMAKE_SOURCE_DIR}/tools/fuzz/run.sh 5)
  set_tests_properties(fuzz_readers_short PROPERTIES TIMEOUT 1800 SKIP_RETURN_CODE 77
    ENVIRONMENT "CAMSTICK_FUZZ_BUILD_DIR=${CMAKE_BINARY_DIR}/fuzz;CAMSTICK_FUZZ_CXX=${CAMSTICK_FUZZ_CXX}")
endif()
