# camstick_render: off-screen images of the tank and the target (OSMesa, OpenGL 4.5 core on
# llvmpipe; no display and no libGL needed). Depends on core (camera, target model) and sim
# (the scenario it renders).
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
file(GLOB_RECURSE RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(camstick_render STATIC ${RENDER_SOURCES})
target_link_libraries(camstick_render PUBLIC camstick_sim camstick_core PRIVATE PkgConfig::OSMESA)
