# sacnav::core — geometry, simulator, environment, evaluation, classical planners. No LibTorch, no ROS.
add_library(sacnav_core
  core/config.cpp
  geom/shapes.cpp
  sim/scenario.cpp
  sim/sim.cpp
  env/nav_env.cpp
  env/observation.cpp
  env/scenario_paths.cpp
  env/plan_follower.cpp
  env/explored_plan.cpp
  env/distance_field.cpp
)
add_library(sacnav::core ALIAS sacnav_core)
target_include_directories(sacnav_core
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sacnav_core PRIVATE yaml-cpp $<BUILD_INTERFACE:sacnav_warnings>)
set_target_properties(sacnav_core PROPERTIES EXPORT_NAME core OUTPUT_NAME sacnav_core)
install(TARGETS sacnav_core EXPORT sacnavTargets)

# Layers that add their own sources to sacnav_core (each folder's CMakeLists.txt, if present).
foreach(layer render eval worlds planners ros_bridge)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()

# sacnav::rl — the LibTorch learner (only where LibTorch is found).
if(SACNAV_HAVE_TORCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/rl/CMakeLists.txt)
  add_subdirectory(rl)
elseif(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/rl/torch_free.cmake)
  # Without LibTorch: still the policy loader (sacnav::policy, for eval and the ROS node) and the
  # replay storage (sacnav::replay).
  include(rl/torch_free.cmake)
endif()

# sacnav::experiment — the experiment runner (needs the learner's TrainConfig).
if(TARGET sacnav_rl AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/experiment/CMakeLists.txt)
  add_subdirectory(experiment)
endif()
