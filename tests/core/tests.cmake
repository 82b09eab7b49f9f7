drum_catch_test(unit_grid "[grid]" unit 1)
drum_catch_test(unit_decomposition "[decomposition]" unit 1)
drum_catch_test(mpi_decomposition_np2 "[decomposition]" mpi 2)
drum_catch_test(mpi_decomposition_np3 "[decomposition]" mpi 3)
drum_catch_test(mpi_decomposition_np4 "[decomposition]" mpi 4)
# A rank that fails a check must not leave the others waiting in MPI forever.
set_tests_properties(unit_decomposition mpi_decomposition_np2 mpi_decomposition_np3 mpi_decomposition_np4 PROPERTIES TIMEOUT 300)
