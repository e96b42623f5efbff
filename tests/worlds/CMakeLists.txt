sacnav_add_test(worlds_test SOURCES generator_test.cpp broad_phase_test.cpp)

# sacnav scenario generate, run as a user would.
sacnav_add_test(worlds_cli_test SOURCES generate_cli_test.cpp)
add_dependencies(worlds_cli_test sacnav)
target_compile_definitions(worlds_cli_test PRIVATE SACNAV_EXE="$<TARGET_FILE:sacnav>")
