# Torch-free parts of the learner layer: the exported-policy loader used by `sacnav eval` and the
# ROS node (sacnav::policy), the replay storage (sacnav::replay, src/rl/replay.cmake) and the run
# settings (sacnav::train_config, src/rl/train_config.cmake).
# Included from src/rl/CMakeLists.txt; can also be included on its own where LibTorch is absent.
add_library(sacnav_policy ${CMAKE_CURRENT_LIST_DIR}/mlp_policy.cpp)
add_library(sacnav::policy ALIAS sacnav_policy)
target_include_directories(sacnav_policy PRIVATE ${CMAKE_CURRENT_LIST_DIR}/..)
target_link_libraries(sacnav_policy PUBLIC sacnav::core
                      PRIVATE nlohmann_json::nlohmann_json $<BUILD_INTERFACE:sacnav_warnings>)
set_target_properties(sacnav_policy PROPERTIES EXPORT_NAME policy OUTPUT_NAME sacnav_policy)
install(TARGETS sacnav_policy EXPORT sacnavTargets)

if(NOT TARGET sacnav_replay AND EXISTS ${CMAKE_CURRENT_LIST_DIR}/replay.cmake)
  include(${CMAKE_CURRENT_LIST_DIR}/replay.cmake)
endif()
if(NOT TARGET sacnav_train_config AND EXISTS ${CMAKE_CURRENT_LIST_DIR}/train_config.cmake)
  include(${CMAKE_CURRENT_LIST_DIR}/train_config.cmake)
endif()
