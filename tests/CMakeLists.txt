# One Catch2 executable (tests/main.cpp brackets MPI and Kokkos) holding every
# test; ctest entries select tags and rank counts. Each area registers its
# entries in a tests.cmake of its own folder with drum_catch_test().
# Labels: unit, mpi, verification, validation (long; not in the default set).
find_package(Catch2 REQUIRED)

file(GLOB_RECURSE DRUM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(drum_tests ${DRUM_TEST_SOURCES})
target_link_libraries(drum_tests PRIVATE drum_core Catch2::Catch2 drum_warnings)
target_compile_definitions(drum_tests PRIVATE
  DRUM_SCENE_DIR="${PROJECT_SOURCE_DIR}/drivers/scenes"
  DRUM_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

set(DRUM_MPIRUN ${MPIEXEC_EXECUTABLE} --oversubscribe --allow-run-as-root)

# drum_catch_test(NAME FILTER LABEL NP): run the Catch2 tests matching FILTER
# on NP ranks (NP = 1 runs without mpirun).
function(drum_catch_test NAME FILTER LABEL NP)
  if(NP GREATER 1)
    add_test(NAME ${NAME} COMMAND ${DRUM_MPIRUN} -np ${NP} $<TARGET_FILE:drum_tests> ${FILTER})
  else()
    add_test(NAME ${NAME} COMMAND drum_tests ${FILTER})
  endif()
  set_tests_properties(${NAME} PROPERTIES LABELS "${LABEL}" PROCESSORS ${NP})
endfunction()

# drum_script_test(NAME LABEL SCRIPT ARGS...): a test driven through the real
# executables by a shell or Python script.
function(drum_script_test NAME LABEL SCRIPT)
  add_test(NAME ${NAME} COMMAND ${SCRIPT} ${ARGN})
  set_tests_properties(${NAME} PROPERTIES LABELS "${LABEL}"
    ENVIRONMENT "DRUM_KOKKOS=$<TARGET_FILE:drum_kokkos>;DRUM_PERF=$<TARGET_FILE:drum_perf>;DRUM_MPIRUN=${MPIEXEC_EXECUTABLE} --oversubscribe --allow-run-as-root")
endfunction()

file(GLOB_RECURSE DRUM_TEST_LISTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/tests.cmake)
list(SORT DRUM_TEST_LISTS)
foreach(f ${DRUM_TEST_LISTS})
  include(${f})
endforeach()
