# Evaluation: per-episode metrics, statistics, exact shortest paths, the evaluator and eval.json.
target_sources(sacnav_core PRIVATE
  metrics.cpp
  shortest_path.cpp
  statistics.cpp
  evaluator.cpp
  world_eval.cpp
)
target_link_libraries(sacnav_core PRIVATE nlohmann_json::nlohmann_json)
