# Classical baselines: artificial potential field and dynamic window approach; the safety shield
# and its moving-obstacle tracker.
target_sources(sacnav_core PRIVATE potential_field.cpp dynamic_window.cpp planner_factory.cpp
                                   mover_tracker.cpp safety_shield.cpp)
