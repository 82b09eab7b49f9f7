# Performance-portable kernels: pointwise math (<area>_point.hpp) and launch
# functions, one file per verb. No MPI, I/O or option parsing here.
file(GLOB_RECURSE DRUM_KERNEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(drum_kernels STATIC ${DRUM_KERNEL_SOURCES} ${PROJECT_SOURCE_DIR}/core/kokkos_compat.hpp)
set_target_properties(drum_kernels PROPERTIES LINKER_LANGUAGE CXX)
target_include_directories(drum_kernels PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(drum_kernels PUBLIC ${DRUM_KOKKOS_TARGET} PRIVATE drum_warnings)
