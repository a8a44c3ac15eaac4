# Google Benchmark suite: speed is measured here, never in tests.
find_package(benchmark REQUIRED)
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
add_executable(camstick_bench ${BENCH_SOURCES})
target_link_libraries(camstick_bench PRIVATE camstick_experiments benchmark::benchmark_main)
target_compile_definitions(camstick_bench PRIVATE CAMSTICK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# bench/ros_live_bench.cpp drives the ROS node through the hardware-in-the-loop harness.
target_link_libraries(camstick_bench PRIVATE camstick_drivers)
target_compile_definitions(camstick_bench PRIVATE CAMSTICK_BINARY="$<TARGET_FILE:camstick>")
add_dependencies(camstick_bench camstick)
