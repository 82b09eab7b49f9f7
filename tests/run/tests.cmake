drum_script_test(run_initial_outputs unit ${CMAKE_CURRENT_LIST_DIR}/check_initial_run.py)
