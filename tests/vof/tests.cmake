drum_catch_test(vof_unit "[vof][unit]" unit 1)
drum_catch_test(vof_mpi2 "[vof][mpi]" mpi 2)
drum_catch_test(vof_mpi4 "[vof][mpi]" mpi 4)
