# Learner benchmarks, added to sacnav_bench by bench/CMakeLists.txt. (`sacnav bench learner` is the
# JSON benchmark with the sgemm reference; these are the Google Benchmark counterparts.)
if(TARGET sacnav_policy)
  target_sources(sacnav_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/policy_bench.cpp)
  target_link_libraries(sacnav_bench PRIVATE sacnav::policy)
endif()
if(TARGET sacnav_rl)
  target_sources(sacnav_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/sac_bench.cpp)
  target_link_libraries(sacnav_bench PRIVATE sacnav::rl)
  # sac_bench.cpp times the update's phases through the internal SacAgentTesting hooks.
  target_include_directories(sacnav_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
endif()
