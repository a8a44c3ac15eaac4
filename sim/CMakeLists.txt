# camstick_sim: the world generator (motions, tracker noise, scene); depends on core.
# Bullet (module mode) is the collision world of sim/world; it stays behind sim/world's pimpl.
find_package(Bullet REQUIRED)
file(GLOB_RECURSE SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(camstick_sim STATIC ${SIM_SOURCES})
target_link_libraries(camstick_sim PUBLIC camstick_core PRIVATE ${BULLET_LIBRARIES})
target_include_directories(camstick_sim PRIVATE ${BULLET_INCLUDE_DIRS})
