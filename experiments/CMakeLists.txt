# camstick_experiments: the named experiments (paper tables, ablations). An OBJECT
# library, so that every experiment's self-registration is linked into the program.
file(GLOB_RECURSE EXPERIMENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(camstick_experiments OBJECT ${EXPERIMENT_SOURCES})
target_link_libraries(camstick_experiments PUBLIC camstick_sim camstick_core nlohmann_json::nlohmann_json
  fmt::fmt)
if(TARGET camstick_render)
  target_link_libraries(camstick_experiments PUBLIC camstick_render)
endif()
target_compile_definitions(camstick_experiments PUBLIC CAMSTICK_PYTHON="${CAMSTICK_PYTHON}"
  CAMSTICK_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# Open MPI behind the sweep runner (experiments/sweep/mpi_ranks.cpp): used only when the
# program was started by mpirun, so ordinary runs need no MPI environment.
find_package(MPI REQUIRED COMPONENTS CXX)
target_link_libraries(camstick_experiments PUBLIC MPI::MPI_CXX)
