drum_catch_test(unit_grid "[grid]" unit 1)
