# Reproducible sums (core/repro_sum.hpp): bitwise equal on 1, 2, 4 ranks.
drum_catch_test(unit_repro "[repro]" unit 1)
drum_catch_test(mpi_repro_np2 "[repro][mpi]" mpi 2)
drum_catch_test(mpi_repro_np4 "[repro][mpi]" mpi 4)
set_tests_properties(unit_repro mpi_repro_np2 mpi_repro_np4 PROPERTIES TIMEOUT 120)
