add_executable(sacnav
  main.cpp
  cli_util.cpp
  drive.cpp
  scenario_commands.cpp
  demo_command.cpp
  eval_commands.cpp
  report_command.cpp
)
# The commit the program was built from (results record it), regenerated at every build.
set(_build_info ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)
add_custom_target(sacnav_build_info
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${_build_info}
          -P ${PROJECT_SOURCE_DIR}/cmake/write_build_info.cmake
  BYPRODUCTS ${_build_info} VERBATIM)
target_sources(sacnav PRIVATE ${_build_info})
add_dependencies(sacnav sacnav_build_info)
target_include_directories(sacnav PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(sacnav PRIVATE sacnav::core CLI11::CLI11 nlohmann_json::nlohmann_json
                      sacnav_warnings)
target_compile_definitions(sacnav PRIVATE SACNAV_VERSION="${PROJECT_VERSION}"
                           SACNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TARGET sacnav_rl AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/learner_commands.cpp)
  target_sources(sacnav PRIVATE learner_commands.cpp experiment_command.cpp)
  target_link_libraries(sacnav PRIVATE yaml-cpp)
  target_link_libraries(sacnav PRIVATE sacnav::rl sacnav::experiment)
  target_compile_definitions(sacnav PRIVATE SACNAV_HAVE_TORCH=1)
endif()
# `sacnav eval --policy` needs the torch-free policy loader (src/rl/torch_free.cmake).
if(TARGET sacnav_policy)
  target_link_libraries(sacnav PRIVATE sacnav::policy)
  target_compile_definitions(sacnav PRIVATE SACNAV_HAVE_POLICY_LOADER=1)
endif()
install(TARGETS sacnav)
