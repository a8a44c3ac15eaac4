# The one program, camstick, with its subcommands (each a thin layer over a library call):
# `camstick-main`, started by the launcher `camstick`, which sets its malloc tunables in
# one exec (cli/heap_tunables.h, cli/launcher/main.cpp).
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(camstick_program ${CLI_SOURCES})
set_target_properties(camstick_program PROPERTIES OUTPUT_NAME camstick-main)
target_link_libraries(camstick_program PRIVATE camstick_experiments CLI11::CLI11 spdlog::spdlog)
if(TARGET camstick_drivers)
  target_link_libraries(camstick_program PRIVATE camstick_drivers)
endif()

add_executable(camstick launcher/main.cpp heap_tunables.cpp)
target_include_directories(camstick PRIVATE ${CMAKE_SOURCE_DIR})
add_dependencies(camstick camstick_program)
