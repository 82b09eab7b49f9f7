drum_catch_test(unit_io "[io][unit]" unit 1)
drum_catch_test(mpi_io_np1 "[io][mpi]" mpi 1)
drum_catch_test(mpi_io_np2 "[io][mpi]" mpi 2)
drum_catch_test(mpi_io_np4 "[io][mpi]" mpi 4)
