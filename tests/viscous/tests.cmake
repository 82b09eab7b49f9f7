drum_catch_test(unit_viscous "[viscous][unit]" unit 1)
drum_catch_test(mpi_viscous_np1 "[viscous][mpi]" mpi 1)
drum_catch_test(mpi_viscous_np2 "[viscous][mpi]" mpi 2)
drum_catch_test(verification_viscous_cycles "[viscous][verification]" verification 1)
