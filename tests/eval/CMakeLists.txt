sacnav_add_test(eval_test
  SOURCES metrics_test.cpp statistics_test.cpp shortest_path_test.cpp evaluator_test.cpp
          world_eval_test.cpp
  LIBS nlohmann_json::nlohmann_json)
