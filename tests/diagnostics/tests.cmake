# Drum diagnostics, tracker and regime classifier.
drum_catch_test(unit_diagnostics "[diagnostics][unit]" unit 1)
drum_catch_test(mpi_diagnostics "[diagnostics][mpi]" mpi 2)
# On a short stepper run (needs the stepper; seconds at 32 cells).
drum_catch_test(verification_diagnostics_run "[diagnostics][verification]" verification 1)
