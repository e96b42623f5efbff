# The ROS 1 adapter: the sacnav_planner and sacnav_sim nodes (C++17, over the ROS-free logic in
# src/ros_bridge). SACNAV_WITH_ROS: AUTO builds it when ROS 1 is found, ON requires it, OFF (handled
# by the top-level CMakeLists.txt) skips it.
#
# ROS is found without catkin: roscpp's catkin-generated CMake config is self-contained, but the
# configs of tf2, tf2_ros and the message packages load catkin itself (through message_generation
# or actionlib), and catkin rewires the whole project (devel space, its own gtest targets, the
# Python it finds first on PATH). So those come from find_path / find_library on the Debian layout.

# Built on its own (a catkin workspace, or `cmake -S ros`): against an installed sacnav
# (find_package(sacnav)), with ROS required.
set(_sacnav_ros_standalone OFF)
if(NOT TARGET sacnav_core)
  cmake_minimum_required(VERSION 3.22)
  project(sacnav_ros VERSION 0.1.0 LANGUAGES CXX)
  set(_sacnav_ros_standalone ON)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  find_package(sacnav REQUIRED)
  add_library(sacnav_warnings INTERFACE)
  target_compile_options(sacnav_warnings INTERFACE -Wall -Wextra)
  set(SACNAV_WITH_ROS ON)
  set(SACNAV_BUILD_TESTS OFF)
  if(DEFINED CATKIN_DEVEL_PREFIX OR DEFINED CATKIN_TOPLEVEL)
    find_package(catkin REQUIRED)  # inside a catkin workspace: register the package
    catkin_package()
  endif()
endif()
set(_sacnav_include_dir ${PROJECT_SOURCE_DIR}/include)
if(_sacnav_ros_standalone)
  # The installed headers: <prefix>/include next to <prefix>/lib/cmake/sacnav.
  get_filename_component(_sacnav_include_dir "${sacnav_DIR}/../../../include" ABSOLUTE)
endif()

find_package(roscpp CONFIG QUIET)
find_library(SACNAV_TF2_LIBRARY tf2)
find_library(SACNAV_TF2_ROS_LIBRARY tf2_ros)
set(_sacnav_ros_headers sensor_msgs/LaserScan.h nav_msgs/Odometry.h nav_msgs/Path.h
    geometry_msgs/Twist.h geometry_msgs/PoseStamped.h visualization_msgs/MarkerArray.h
    std_msgs/String.h std_msgs/Bool.h rosgraph_msgs/Clock.h tf2_ros/transform_listener.h
    tf2_ros/static_transform_broadcaster.h tf2_geometry_msgs/tf2_geometry_msgs.h)
set(_sacnav_ros_missing "")
if(NOT roscpp_FOUND)
  list(APPEND _sacnav_ros_missing "roscpp (libroscpp-dev)")
endif()
if(NOT SACNAV_TF2_LIBRARY OR NOT SACNAV_TF2_ROS_LIBRARY)
  list(APPEND _sacnav_ros_missing "tf2 / tf2_ros libraries (libtf2-ros-dev)")
endif()
set(_sacnav_ros_include_dirs "")
foreach(header ${_sacnav_ros_headers})
  string(MAKE_C_IDENTIFIER "SACNAV_ROS_HEADER_${header}" var)
  find_path(${var} ${header})
  if(${var})
    list(APPEND _sacnav_ros_include_dirs ${${var}})
  else()
    list(APPEND _sacnav_ros_missing ${header})
  endif()
endforeach()

if(_sacnav_ros_missing)
  if(SACNAV_WITH_ROS STREQUAL "ON")
    message(FATAL_ERROR "sacnav: SACNAV_WITH_ROS=ON but ROS 1 parts are missing: "
                        "${_sacnav_ros_missing}. Install them with tools/install-deps.sh.")
  endif()
  message(STATUS "sacnav: ROS 1 adapter OFF (missing: ${_sacnav_ros_missing})")
  return()
endif()
message(STATUS "sacnav: ROS 1 adapter ON (roscpp ${roscpp_VERSION})")

# Everything a node needs from ROS, as one interface target. ROS headers are SYSTEM headers: their
# warnings are not ours.
list(REMOVE_DUPLICATES _sacnav_ros_include_dirs)
list(REMOVE_ITEM _sacnav_ros_include_dirs /usr/include)
add_library(sacnav_ros_deps INTERFACE)
target_include_directories(sacnav_ros_deps SYSTEM INTERFACE ${roscpp_INCLUDE_DIRS}
                           ${_sacnav_ros_include_dirs})
target_link_libraries(sacnav_ros_deps INTERFACE ${roscpp_LIBRARIES} ${SACNAV_TF2_ROS_LIBRARY}
                      ${SACNAV_TF2_LIBRARY})

# Shared code of the two nodes: the ROS parameter source and message helpers.
add_library(sacnav_ros_common STATIC src/ros_params.cpp)
target_include_directories(sacnav_ros_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
if(_sacnav_ros_standalone)
  target_include_directories(sacnav_ros_common PUBLIC ${_sacnav_include_dir})
endif()
target_link_libraries(sacnav_ros_common PUBLIC sacnav::core sacnav_ros_deps
                      PRIVATE sacnav_warnings)
target_compile_features(sacnav_ros_common PUBLIC cxx_std_17)

add_executable(sacnav_planner src/planner_node.cpp)
target_link_libraries(sacnav_planner PRIVATE sacnav_ros_common sacnav_warnings)
# Learned policies through the torch-free policy-file loader; classical planners from the core.
set(_sacnav_policy_target "")
if(NOT TARGET sacnav_policy AND NOT _sacnav_ros_standalone
   AND EXISTS ${PROJECT_SOURCE_DIR}/src/rl/torch_free.cmake)
  include(${PROJECT_SOURCE_DIR}/src/rl/torch_free.cmake)  # the loader without LibTorch
endif()
if(TARGET sacnav_policy)
  set(_sacnav_policy_target sacnav_policy)
elseif(TARGET sacnav::policy)
  set(_sacnav_policy_target sacnav::policy)
endif()
if(_sacnav_policy_target)
  target_link_libraries(sacnav_planner PRIVATE ${_sacnav_policy_target})
  target_compile_definitions(sacnav_planner PRIVATE SACNAV_HAVE_POLICY_FILE=1)
endif()
if(EXISTS ${_sacnav_include_dir}/sacnav/planners/planner_factory.hpp)
  target_compile_definitions(sacnav_planner PRIVATE SACNAV_HAVE_PLANNERS=1)
endif()

add_executable(sacnav_sim src/sim_node.cpp)
target_link_libraries(sacnav_sim PRIVATE sacnav_ros_common sacnav_warnings)

# End-to-end test with a real ROS master (tests/ros/e2e_test.py) on the lab scene: with the
# committed policy trained on it (models/lab.sacnav, or SACNAV_ROS_E2E_POLICY), else with DWA
# through hand-placed waypoints. One other committed policy (models/obstacle_free.sacnav, else the
# first models/<scene>.sacnav by name) then also drives its own scene from that scene's fixed
# start, in the same test.
if(SACNAV_BUILD_TESTS)
  set(SACNAV_ROS_E2E_POLICY "" CACHE FILEPATH "Lab policy for the ROS end-to-end test (empty: auto)")
  set(_e2e_policy "${SACNAV_ROS_E2E_POLICY}")
  if(NOT _e2e_policy AND EXISTS ${PROJECT_SOURCE_DIR}/models/lab.sacnav)
    set(_e2e_policy ${PROJECT_SOURCE_DIR}/models/lab.sacnav)
  endif()
  if(_e2e_policy AND _sacnav_policy_target)
    # The policy saw one exact ray per beam in training: give it the beam nearest each sector
    # centre (docs/ROS.md, "Training versus deployment").
    set(_e2e_controller --policy ${_e2e_policy} --planner-param sector_half_width_deg:=0.5)
  else()
    # DWA alone stalls in front of the lab's temporary "person"; a user would click waypoints.
    set(_e2e_controller --planner dwa --waypoint=-0.6,-1.55 --waypoint=0.5,-0.1
        --waypoint=1.1,1.4)
  endif()
  file(GLOB _scene_policies ${PROJECT_SOURCE_DIR}/models/*.sacnav)
  list(SORT _scene_policies)
  # obstacle_free's policy first when there is one (the most tolerant of sensing differences).
  if(EXISTS ${PROJECT_SOURCE_DIR}/models/obstacle_free.sacnav)
    list(PREPEND _scene_policies ${PROJECT_SOURCE_DIR}/models/obstacle_free.sacnav)
  endif()
  foreach(_policy ${_scene_policies})
    get_filename_component(_scene ${_policy} NAME_WE)
    set(_scene_file ${PROJECT_SOURCE_DIR}/scenarios/paper/${_scene}.yaml)
    if(_sacnav_policy_target AND NOT _scene STREQUAL "lab" AND EXISTS ${_scene_file})
      list(APPEND _e2e_controller --scene-policy ${_scene_file}=${_policy})
      break()
    endif()
  endforeach()
  message(STATUS "sacnav: ROS end-to-end test drives with: ${_e2e_controller}")
  add_test(NAME ros_e2e
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/ros/e2e_test.py
                   --sim $<TARGET_FILE:sacnav_sim> --planner-node $<TARGET_FILE:sacnav_planner>
                   --scenario ${PROJECT_SOURCE_DIR}/scenarios/paper/lab.yaml
                   --out ${CMAKE_CURRENT_BINARY_DIR}/e2e ${_e2e_controller})
  set_tests_properties(ros_e2e PROPERTIES TIMEOUT 180 LABELS ros RUN_SERIAL TRUE)
  # A moving obstacle crosses the robot's path (tests/ros/crossing.yaml), DWA drives.
  add_test(NAME ros_e2e_moving
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/ros/e2e_moving_test.py
                   --sim $<TARGET_FILE:sacnav_sim> --planner-node $<TARGET_FILE:sacnav_planner>
                   --out ${CMAKE_CURRENT_BINARY_DIR}/e2e_moving)
  set_tests_properties(ros_e2e_moving PROPERTIES TIMEOUT 150 LABELS ros RUN_SERIAL TRUE)
  # The shield's mover check on ROS: generalist-dynamic behind the committed generalist config plus
  # shield/mover_horizon 1.5, a person crossing at 0.5 m/s (tests/ros/crossing_fast.yaml). The
  # outcome depends on timing (8 of 12 runs reached the goal, 0 of 6 without the check; docs/ROS.md),
  # so like ros_e2e_moving it passes on the goal or a correctly reported collision and fails on a
  # silent overlap, a crash or no outcome. The policy file is required.
  if(_sacnav_policy_target)
    add_test(NAME ros_e2e_moving_generalist
             COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/ros/e2e_moving_test.py
                     --sim $<TARGET_FILE:sacnav_sim> --planner-node $<TARGET_FILE:sacnav_planner>
                     --scenario ${PROJECT_SOURCE_DIR}/tests/ros/crossing_fast.yaml
                     --policy ${PROJECT_SOURCE_DIR}/models/generalist-dynamic.sacnav
                     --config ${CMAKE_CURRENT_SOURCE_DIR}/config/generalist.yaml
                     --param shield/mover_horizon=1.5
                     --out ${CMAKE_CURRENT_BINARY_DIR}/e2e_moving_generalist)
    set_tests_properties(ros_e2e_moving_generalist PROPERTIES TIMEOUT 150 LABELS ros
                         RUN_SERIAL TRUE)
  else()
    message(STATUS "sacnav: ros_e2e_moving_generalist not registered: the planner node has no "
                   "policy loader")
  endif()
  # The generalist policy (models/generalist.sacnav, its lidar block in config/generalist.yaml)
  # on a held-out generated world: to the goal, then along the world's global plan on the plan
  # topic. The policy file is required: a missing one fails the test, it is not skipped.
  if(_sacnav_policy_target)
    add_test(NAME ros_e2e_generalist
             COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/ros/e2e_generalist_test.py
                     --sim $<TARGET_FILE:sacnav_sim> --planner-node $<TARGET_FILE:sacnav_planner>
                     --policy ${PROJECT_SOURCE_DIR}/models/generalist.sacnav
                     --config ${CMAKE_CURRENT_SOURCE_DIR}/config/generalist.yaml
                     --scenario ${PROJECT_SOURCE_DIR}/scenarios/test/clutter-901030.yaml
                     --plan-tool $<TARGET_FILE:ros_global_plan>
                     --out ${CMAKE_CURRENT_BINARY_DIR}/e2e_generalist)
    set_tests_properties(ros_e2e_generalist PROPERTIES TIMEOUT 150 LABELS ros RUN_SERIAL TRUE)
    # The node's own plan on a map of its scans (global_plan explored) from u_shape's fixed start,
    # where the policy alone stays in the U (60 simulated s by hand, docs/ROS.md): goal reached.
    add_test(NAME ros_e2e_explored
             COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/ros/e2e_generalist_test.py
                     --sim $<TARGET_FILE:sacnav_sim> --planner-node $<TARGET_FILE:sacnav_planner>
                     --policy ${PROJECT_SOURCE_DIR}/models/generalist.sacnav
                     --config ${CMAKE_CURRENT_SOURCE_DIR}/config/generalist.yaml
                     --scenario ${PROJECT_SOURCE_DIR}/scenarios/paper/u_shape.yaml
                     --modes explored --goal-time-limit 40
                     --out ${CMAKE_CURRENT_BINARY_DIR}/e2e_explored)
    set_tests_properties(ros_e2e_explored PROPERTIES TIMEOUT 150 LABELS ros RUN_SERIAL TRUE)
  else()
    message(STATUS "sacnav: ros_e2e_generalist not registered: the planner node has no policy "
                   "loader")
  endif()
  add_test(NAME ros_launch_files
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/ros/launch_files_test.py
                   --ros-dir ${CMAKE_CURRENT_SOURCE_DIR} --planner-node $<TARGET_FILE:sacnav_planner>
                   --sim $<TARGET_FILE:sacnav_sim>)
  set_tests_properties(ros_launch_files PROPERTIES TIMEOUT 60 LABELS ros)
endif()

# The ROS package layout (what rospack / roslaunch look for): nodes in lib/sacnav_ros, package.xml,
# launch and config files in share/sacnav_ros.
install(TARGETS sacnav_planner sacnav_sim RUNTIME DESTINATION lib/sacnav_ros)
install(FILES package.xml DESTINATION share/sacnav_ros)
install(DIRECTORY launch config rviz DESTINATION share/sacnav_ros)
# roslaunch finds nodes in lib/<package> of the prefixes in CMAKE_PREFIX_PATH that carry catkin's
# marker file (and always in /usr); mark the prefix as catkin does, unless catkin installs it.
if(NOT DEFINED CATKIN_DEVEL_PREFIX)
  install(CODE "if(NOT CMAKE_INSTALL_PREFIX STREQUAL \"/usr\")
    file(TOUCH \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/.catkin\")
  endif()")
endif()
