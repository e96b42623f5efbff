# Learner layer, in rooms with one-way dependencies (docs/ARCHITECTURE.md):
#   replay/  experience storage and sampling (torch-free, sacnav::replay, replay.cmake)
#   nn/      layers, forward/backward, Adam on LibTorch (shared by the agents)
#   agents/  the Agent interface and the algorithms behind it (SAC)
#   train/   the training loop's steps, training envs, checkpoint format, run log, registry
# The policy loader (mlp_policy.cpp, sacnav::policy) is torch-free (torch_free.cmake). LibTorch
# stays PRIVATE: the public headers in include/sacnav/rl are torch-free (pimpl).
if(NOT TARGET sacnav_policy)
  include(${CMAKE_CURRENT_LIST_DIR}/torch_free.cmake)
endif()

add_library(sacnav_rl
  nn/network.cpp
  nn/head_math.cpp
  nn/learner_threads.cpp
  nn/pair_runner.cpp
  agents/agent.cpp
  agents/sac_agent.cpp
  agents/td3_agent.cpp
  train/algorithms.cpp
  train/training_env.cpp
  train/checkpoint.cpp
  train/n_step.cpp
  train/collect.cpp
  train/run_log.cpp
  train/evaluation.cpp
  train/trainer.cpp
)
add_library(sacnav::rl ALIAS sacnav_rl)
# The SAC head's loop vectorizes only where float selects may become masks; no value changes
# (no reassociation or contraction; nothing here reads the floating-point exception flags).
set_source_files_properties(nn/head_math.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
target_include_directories(sacnav_rl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(sacnav_rl PUBLIC sacnav::core sacnav::policy sacnav::replay sacnav::train_config
                      PRIVATE torch nlohmann_json::nlohmann_json $<BUILD_INTERFACE:sacnav_warnings>)
set_target_properties(sacnav_rl PROPERTIES EXPORT_NAME rl OUTPUT_NAME sacnav_rl)
install(TARGETS sacnav_rl EXPORT sacnavTargets)
