# sacnav::train_config — the run settings (TrainConfig, its sections, the curriculum) with their
# validation and the algorithm names, torch-free: `sacnav train` reads them through it, and the
# fuzz preset fuzzes them without LibTorch. Included from torch_free.cmake.
add_library(sacnav_train_config
  ${CMAKE_CURRENT_LIST_DIR}/train/train_config.cpp
  ${CMAKE_CURRENT_LIST_DIR}/train/curriculum.cpp
  ${CMAKE_CURRENT_LIST_DIR}/train/algorithm_names.cpp
  ${CMAKE_CURRENT_LIST_DIR}/agents/agent_settings.cpp
)
add_library(sacnav::train_config ALIAS sacnav_train_config)
target_include_directories(sacnav_train_config PRIVATE ${CMAKE_CURRENT_LIST_DIR}/..)
target_link_libraries(sacnav_train_config PUBLIC sacnav::core sacnav::replay
                      PRIVATE $<BUILD_INTERFACE:sacnav_warnings>)
set_target_properties(sacnav_train_config PROPERTIES EXPORT_NAME train_config
                      OUTPUT_NAME sacnav_train_config)
install(TARGETS sacnav_train_config EXPORT sacnavTargets)
