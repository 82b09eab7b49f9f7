# Drum diagnostics, tracker and regime classifier.
drum_catch_test(unit_diagnostics "[diagnostics][unit]" unit 1)
drum_catch_test(mpi_diagnostics "[diagnostics][mpi]" mpi 2)
