# Classical baselines: artificial potential field and dynamic window approach; the safety shield.
target_sources(sacnav_core PRIVATE potential_field.cpp dynamic_window.cpp planner_factory.cpp
                                   safety_shield.cpp)
