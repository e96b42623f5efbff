# The experiment runner: config, grid, shards and claims (library), and the runner as processes
# (needs the learner, like the runner itself).
if(NOT TARGET sacnav_experiment)
  return()
endif()
sacnav_add_test(experiment_grid_test SOURCES grid_test.cpp claim_test.cpp LIBS sacnav::experiment)
sacnav_add_test(experiment_cli_test SOURCES grid_cli_test.cpp)
add_dependencies(experiment_cli_test sacnav)
target_compile_definitions(experiment_cli_test PRIVATE SACNAV_EXE="$<TARGET_FILE:sacnav>")

# Against a real Slurm: the test starts its own single-node cluster (munged, slurmctld, slurmd)
# in a temporary folder, runs a grid with --slurm, cancels and resumes a task, and cleans up.
# Slurm and munge are required (tools/install-deps.sh installs slurm-wlm and munge): configuration
# fails without them rather than dropping the test.
foreach(program munged mungekey slurmctld slurmd sbatch srun squeue scancel scontrol sinfo)
  string(TOUPPER "SACNAV_${program}" variable)
  find_program(${variable} ${program} PATHS /usr/sbin /usr/bin REQUIRED)
endforeach()
add_test(NAME experiment.slurm_cluster
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/slurm_cluster_test.py $<TARGET_FILE:sacnav>)
set_tests_properties(experiment.slurm_cluster PROPERTIES TIMEOUT 400 LABELS slurm)
