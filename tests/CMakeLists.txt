find_package(GTest REQUIRED)
include(GoogleTest)

# sacnav_add_test(NAME SOURCES... [LIBS libs...]): one GoogleTest program, its tests registered in CTest.
function(sacnav_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE sacnav::core GTest::gtest GTest::gtest_main sacnav_warnings
                        ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE SACNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             SACNAV_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

sacnav_add_test(core_test SOURCES core/config_test.cpp core/rng_test.cpp)
sacnav_add_test(geom_test SOURCES geom/shapes_test.cpp)
sacnav_add_test(sim_test SOURCES sim/scenario_test.cpp sim/sim_test.cpp sim/determinism_test.cpp
                sim/allocation_test.cpp sim/moving_test.cpp)
sacnav_add_test(env_test SOURCES env/nav_env_test.cpp env/observation_test.cpp
                env/plan_follower_test.cpp env/explored_plan_test.cpp)
sacnav_add_test(distance_field_test SOURCES env/distance_field_test.cpp)

# Layers with their own test lists.
foreach(layer render eval worlds planners rl apps experiment ros property package tools)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
