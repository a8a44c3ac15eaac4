# camstick_sim: the world generator (motions, tracker noise, scene); depends on core.
file(GLOB_RECURSE SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(camstick_sim STATIC ${SIM_SOURCES})
target_link_libraries(camstick_sim PUBLIC camstick_core)
