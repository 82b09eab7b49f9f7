drum_catch_test(unit_sweep "[sweep]" unit 1)
drum_script_test(sweep_end_to_end mpi ${CMAKE_CURRENT_LIST_DIR}/check_sweep.py)
