# sacnav::experiment — grids of training runs: the experiment file, grid expansion with stable run
# ids, sharding, claim files, the runner that starts `sacnav train` / `sacnav eval` workers,
# `status`, and Slurm job arrays. Needs the learner's TrainConfig (and its validation).
add_library(sacnav_experiment
  experiment_config.cpp
  grid.cpp
  claim.cpp
  files.cpp
  runner.cpp
  status.cpp
  slurm.cpp
)
add_library(sacnav::experiment ALIAS sacnav_experiment)
target_include_directories(sacnav_experiment PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(sacnav_experiment PUBLIC sacnav::core sacnav::rl
                      PRIVATE yaml-cpp nlohmann_json::nlohmann_json $<BUILD_INTERFACE:sacnav_warnings>)
set_target_properties(sacnav_experiment PROPERTIES EXPORT_NAME experiment
                      OUTPUT_NAME sacnav_experiment)
install(TARGETS sacnav_experiment EXPORT sacnavTargets)
