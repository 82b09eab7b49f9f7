drum_catch_test(unit_scene "[scene]" unit 1)
