# Thin programs: parse, build, run, write.
file(GLOB DRUM_DRIVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/drum_kokkos*.cpp)
add_executable(drum_kokkos ${DRUM_DRIVER_SOURCES})
target_link_libraries(drum_kokkos PRIVATE drum_core drum_warnings)
target_compile_definitions(drum_kokkos PRIVATE DRUM_SCENE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenes")
