# Property, fault-injection and input-limit tests (docs/RELIABILITY.md). Each runs in well under
# 30 s in Release.
sacnav_add_test(property_test
  SOURCES env_property_test.cpp control_core_property_test.cpp write_fault_test.cpp
          input_limits_test.cpp fuzz_regression_test.cpp)
if(TARGET sacnav_policy)
  target_link_libraries(property_test PRIVATE sacnav_policy nlohmann_json::nlohmann_json)
endif()
if(TARGET sacnav_replay)
  sacnav_add_test(replay_property_test SOURCES replay_property_test.cpp LIBS sacnav::replay)
endif()
# `sacnav train` on a full disk (needs the learner and the program).
if(TARGET sacnav_rl AND TARGET sacnav)
  sacnav_add_test(write_fault_cli_test SOURCES write_fault_cli_test.cpp)
  add_dependencies(write_fault_cli_test sacnav)
  target_compile_definitions(write_fault_cli_test PRIVATE SACNAV_EXE="$<TARGET_FILE:sacnav>")
endif()
