drum_catch_test(verification_poisson_mms "[poisson][verification]" verification 1)
drum_catch_test(unit_poisson "[poisson][unit]" unit 1)
