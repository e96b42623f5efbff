# ROS-free tests of the ROS adapter's logic (always built; the end-to-end test with a real ROS
# master is registered by ros/CMakeLists.txt when ROS is found).
sacnav_add_test(ros_bridge_test SOURCES scan_converter_test.cpp control_core_test.cpp
                params_test.cpp)

# Own program: it replaces the global operator new to count allocations.
sacnav_add_test(ros_no_allocation_test SOURCES no_allocation_test.cpp)
if(NOT TARGET sacnav_policy AND EXISTS ${PROJECT_SOURCE_DIR}/src/rl/torch_free.cmake)
  include(${PROJECT_SOURCE_DIR}/src/rl/torch_free.cmake)  # the policy loader without LibTorch
endif()
if(TARGET sacnav_policy)
  target_link_libraries(ros_no_allocation_test PRIVATE sacnav_policy)
  target_compile_definitions(ros_no_allocation_test PRIVATE SACNAV_TEST_MLP_POLICY=1)
endif()
if(EXISTS ${PROJECT_SOURCE_DIR}/include/sacnav/planners/planner_factory.hpp)
  target_compile_definitions(ros_no_allocation_test PRIVATE SACNAV_TEST_PLANNERS=1)
endif()

# The global plan of a scenario as a nav_msgs/Path in YAML (the exact shortest path of
# `sacnav eval --global-plan shortest`), published on the planner's plan topic by
# tests/ros/e2e_generalist_test.py. ROS-free.
add_executable(ros_global_plan global_plan_tool.cpp)
target_link_libraries(ros_global_plan PRIVATE sacnav::core sacnav_warnings)
