# sacnav::replay — the replay room (src/rl/replay), torch-free: uniform replay, sum tree,
# prioritized replay, experience-pool controllers, the composite TD priority and the
# ExperienceReplay interface with its implementation (knows no training config, no agent type).
# Included from src/rl/CMakeLists.txt.
add_library(sacnav_replay
  ${CMAKE_CURRENT_LIST_DIR}/replay/replay_buffer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/replay/sum_tree.cpp
  ${CMAKE_CURRENT_LIST_DIR}/replay/prioritized_replay.cpp
  ${CMAKE_CURRENT_LIST_DIR}/replay/experience_pool.cpp
  ${CMAKE_CURRENT_LIST_DIR}/replay/replay_settings.cpp
  ${CMAKE_CURRENT_LIST_DIR}/replay/experience_replay.cpp
)
add_library(sacnav::replay ALIAS sacnav_replay)
target_include_directories(sacnav_replay
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_LIST_DIR}/..)
target_link_libraries(sacnav_replay PUBLIC sacnav::core PRIVATE $<BUILD_INTERFACE:sacnav_warnings>)
set_target_properties(sacnav_replay PROPERTIES EXPORT_NAME replay OUTPUT_NAME sacnav_replay)
install(TARGETS sacnav_replay EXPORT sacnavTargets)
