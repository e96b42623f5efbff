sacnav_add_test(planners_test
  SOURCES potential_field_test.cpp dynamic_window_test.cpp planner_factory_test.cpp
          safety_shield_test.cpp mover_tracker_test.cpp)
