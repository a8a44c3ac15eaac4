# The one program, camstick, with its subcommands (each a thin layer over a library call):
# `camstick-main`, started by the launcher `camstick`, which sets its malloc tunables in
# one exec (cli/heap_tunables.h, cli/launcher/main.cpp).
# camstick_commands: the subcommands, an OBJECT library (each registers itself, so every
# object must be linked), for the program and for tests that run a command in-process.
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${CMAKE_CURRENT_SOURCE_DIR}/heap_tunables.cpp)
add_library(camstick_commands OBJECT ${CLI_SOURCES})
target_include_directories(camstick_commands PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(camstick_commands PUBLIC camstick_experiments CLI11::CLI11 spdlog::spdlog)
if(TARGET camstick_drivers)
  target_link_libraries(camstick_commands PUBLIC camstick_drivers)
endif()

add_executable(camstick_program main.cpp heap_tunables.cpp)
set_target_properties(camstick_program PROPERTIES OUTPUT_NAME camstick-main)
# Object libraries hand their objects only to the targets that link them directly.
target_link_libraries(camstick_program PRIVATE camstick_commands camstick_experiments)

add_executable(camstick launcher/main.cpp heap_tunables.cpp)
target_include_directories(camstick PRIVATE ${CMAKE_SOURCE_DIR})
add_dependencies(camstick camstick_program)
