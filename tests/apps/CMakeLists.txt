sacnav_add_test(apps_test SOURCES cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(apps_test sacnav)
target_compile_definitions(apps_test PRIVATE SACNAV_EXE="$<TARGET_FILE:sacnav>")

# sacnav eval over many worlds (files, folders, pictures, bad input).
sacnav_add_test(eval_worlds_cli_test SOURCES eval_worlds_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(eval_worlds_cli_test sacnav)
target_compile_definitions(eval_worlds_cli_test PRIVATE SACNAV_EXE="$<TARGET_FILE:sacnav>")

# A consumer project builds against the installed package (find_package(sacnav)), with this
# build's compiler and linker flags (a consumer of the asan build links the sanitizers too).
add_test(NAME package.consumer_builds
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
          "-DLINKER_FLAGS=${CMAKE_EXE_LINKER_FLAGS}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
set_tests_properties(package.consumer_builds PROPERTIES TIMEOUT 300)

# The experiment runner and the report (needs the learner).
if(TARGET sacnav_rl)
  sacnav_add_test(experiment_test SOURCES experiment_test.cpp)
  add_dependencies(experiment_test sacnav)
  target_compile_definitions(experiment_test PRIVATE SACNAV_EXE="$<TARGET_FILE:sacnav>")
endif()

# sacnav train / bench learner (needs the learner).
if(TARGET sacnav_rl)
  sacnav_add_test(learner_cli_test SOURCES learner_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
  add_dependencies(learner_cli_test sacnav)
  target_compile_definitions(learner_cli_test PRIVATE SACNAV_EXE="$<TARGET_FILE:sacnav>")
endif()

# The out-of-distribution stress set (scenarios/stress) is a recipe, not committed worlds: the
# script must still make the worlds whose rows worlds.csv records, byte for byte.
add_test(NAME scenarios.stress_set_regenerates
  COMMAND sh -c "rm -rf \"$1\" && SACNAV=\"$2\" OUT=\"$1\" sh \"$3/generate.sh\" && cmp \"$1/worlds.csv\" \"$3/worlds.csv\""
          stress ${CMAKE_CURRENT_BINARY_DIR}/stress $<TARGET_FILE:sacnav> ${PROJECT_SOURCE_DIR}/scenarios/stress)
set_tests_properties(scenarios.stress_set_regenerates PROPERTIES TIMEOUT 600)
