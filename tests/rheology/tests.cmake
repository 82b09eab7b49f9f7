drum_catch_test(unit_rheology "[rheology]" unit 1)
