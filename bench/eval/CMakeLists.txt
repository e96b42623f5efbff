# Evaluation and classical planners: planner decision time, shortest-path queries; the safety
# shield's time per step with and without its moving-obstacle check; one explored-map plan.
target_sources(sacnav_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/eval_bench.cpp
                                    ${CMAKE_CURRENT_SOURCE_DIR}/distance_field_bench.cpp
                                    ${CMAKE_CURRENT_SOURCE_DIR}/shield_bench.cpp
                                    ${CMAKE_CURRENT_SOURCE_DIR}/explored_plan_bench.cpp)
