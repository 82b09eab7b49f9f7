# Cut-cell drum geometry and the initial flat bed.
drum_catch_test(unit_geometry "[geometry][unit]" unit 1)
drum_catch_test(mpi_geometry "[geometry][mpi]" mpi 4)
