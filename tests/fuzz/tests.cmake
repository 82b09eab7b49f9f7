# Mutation fuzz of the scene and checkpoint readers (issue 10); DRUM_FUZZ_ITERATIONS
# raises the count, DRUM_FUZZ_SEED changes the sequence (docs/robustness.md).
drum_catch_test(fuzz_readers "[fuzz]" "unit;fuzz" 1)

# The sanitizer build (tests/sanitize.sh, -DDRUM_SANITIZE=ON) runs only the
# readers' and writers' tests: one executable of just those sources (the
# same files as in drum_tests) keeps the ASan build's CI cost to the
# library plus a dozen test files instead of every test of the project.
if(DRUM_SANITIZE)
  file(GLOB DRUM_ROBUST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/*.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
  add_executable(drum_robust_tests ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp ${DRUM_ROBUST_SOURCES})
  target_link_libraries(drum_robust_tests PRIVATE drum_core Catch2::Catch2 drum_warnings)
  target_compile_definitions(drum_robust_tests PRIVATE DRUM_SCENE_DIR="${PROJECT_SOURCE_DIR}/drivers/scenes"
                                                       DRUM_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  add_test(NAME asan_readers COMMAND drum_robust_tests "[fuzz],[scene],[cli],[io]")
  add_test(NAME asan_io_np2 COMMAND ${DRUM_MPIRUN} -np 2 $<TARGET_FILE:drum_robust_tests> "[io][mpi]")
  set_tests_properties(asan_readers asan_io_np2 PROPERTIES LABELS "sanitize")
  set_tests_properties(asan_io_np2 PROPERTIES PROCESSORS 2)
endif()
