# Tests of the learner: the torch-free policy loader always, the SAC agent where LibTorch is built.
# Included from tests/rl/CMakeLists.txt.
if(TARGET sacnav_policy)
  sacnav_add_test(mlp_policy_test
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/mlp_policy_test.cpp
    LIBS sacnav::policy)
endif()
if(TARGET sacnav_rl)
  sacnav_add_test(sac_agent_test
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/sac_agent_test.cpp
    LIBS sacnav::rl)
endif()
if(TARGET sacnav_rl)
  sacnav_add_test(pair_runner_test
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/pair_runner_test.cpp
    LIBS sacnav::rl)
endif()
if(TARGET sacnav_rl)
  sacnav_add_test(trainer_test
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/trainer_test.cpp
    LIBS sacnav::rl)
endif()
if(TARGET sacnav_rl)
  sacnav_add_test(td3_agent_test
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/td3_agent_test.cpp
    LIBS sacnav::rl)
endif()
if(TARGET sacnav_rl)
  sacnav_add_test(training_env_test
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/training_env_test.cpp
    LIBS sacnav::rl)
endif()
