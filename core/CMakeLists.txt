# Grid, fields, geometry, MPI decomposition and halos, scenes, I/O, stepper.
# Only core/ talks to MPI, files and options.
file(GLOB_RECURSE DRUM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(drum_core STATIC ${DRUM_CORE_SOURCES})
target_include_directories(drum_core PUBLIC ${PROJECT_SOURCE_DIR} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(drum_core PUBLIC ${HDF5_DEFINITIONS} PRIVATE DRUM_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
target_link_libraries(drum_core
  PUBLIC drum_kernels ${DRUM_KOKKOS_TARGET} MPI::MPI_CXX MPI::MPI_C ${HDF5_C_LIBRARIES}
         fmt::fmt tomlplusplus::tomlplusplus CLI11::CLI11 PNG::PNG
  PRIVATE drum_warnings)
