# Kernel microbenchmarks and whole-step throughput. Benchmarks never assert.
file(GLOB DRUM_PERF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(drum_perf ${DRUM_PERF_SOURCES})
target_link_libraries(drum_perf PRIVATE drum_core drum_warnings)
