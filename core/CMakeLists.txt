# camstick_core: what runs in production. Depends on Eigen, Ceres, OpenCV, yaml-cpp and
# fmt (privately nlohmann-json and OpenSSL's SHA-256 for the output-set manifests); never on sim/, render/, drivers/ or experiments/.
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(camstick_core STATIC ${CORE_SOURCES})
target_include_directories(camstick_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(camstick_core PUBLIC Eigen3::Eigen Ceres::ceres ${OpenCV_LIBS} yaml-cpp fmt::fmt
  PRIVATE Threads::Threads nlohmann_json::nlohmann_json OpenSSL::Crypto)
target_compile_definitions(camstick_core PUBLIC CAMSTICK_VERSION="${PROJECT_VERSION}")
# Only core/version.cpp includes the generated commit header, so a new commit rebuilds one file.
add_dependencies(camstick_core camstick_version)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/version.cpp PROPERTIES
  INCLUDE_DIRECTORIES ${CMAKE_BINARY_DIR}/generated)
