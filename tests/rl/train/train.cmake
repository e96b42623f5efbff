# Tests of the training loop's room (src/rl/train): n-step returns, vectorised environments,
# the world curriculum.
# Included from tests/rl/CMakeLists.txt.
if(TARGET sacnav_rl)
  sacnav_add_test(n_step_test
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/n_step_test.cpp
    LIBS sacnav::rl)
  sacnav_add_test(curriculum_test
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/curriculum_test.cpp
    LIBS sacnav::rl)
  sacnav_add_test(vector_envs_test
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/vector_envs_test.cpp
    LIBS sacnav::rl)
endif()
