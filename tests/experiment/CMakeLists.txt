# The experiment runner: config, grid, shards and claims (library), and the runner as processes
# (needs the learner, like the runner itself).
if(NOT TARGET sacnav_experiment)
  return()
endif()
sacnav_add_test(experiment_grid_test SOURCES grid_test.cpp claim_test.cpp LIBS sacnav::experiment)
sacnav_add_test(experiment_cli_test SOURCES grid_cli_test.cpp)
add_dependencies(experiment_cli_test sacnav)
target_compile_definitions(experiment_cli_test PRIVATE SACNAV_EXE="$<TARGET_FILE:sacnav>")
