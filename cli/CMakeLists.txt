# The one program, camstick, with its subcommands (each a thin layer over a library call).
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(camstick ${CLI_SOURCES})
target_link_libraries(camstick PRIVATE camstick_experiments CLI11::CLI11 spdlog::spdlog)
if(TARGET camstick_drivers)
  target_link_libraries(camstick PRIVATE camstick_drivers)
endif()
