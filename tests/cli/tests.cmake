drum_catch_test(unit_cli "[cli]" unit 1)
drum_script_test(cli_bad_input unit ${CMAKE_CURRENT_LIST_DIR}/bad_input.sh)
drum_script_test(cli_full_disk unit ${CMAKE_CURRENT_LIST_DIR}/full_disk.sh)
