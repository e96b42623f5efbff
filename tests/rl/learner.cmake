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
# The two-thread update must keep its bits on OpenBLAS built with OpenMP too (its thread count is
# per calling thread there; docs/BENCHMARKS.md): the bit-identity tests again on Debian's
# libopenblas0-openmp (tools/install-deps.sh installs it; the pthreads build stays the system's).
set(SACNAV_OPENMP_BLAS_DIR /usr/lib/x86_64-linux-gnu/openblas-openmp)
if(TARGET sacnav_rl)
  if(NOT EXISTS ${SACNAV_OPENMP_BLAS_DIR}/libopenblas.so.0)
    message(FATAL_ERROR "sacnav: ${SACNAV_OPENMP_BLAS_DIR}/libopenblas.so.0 missing (the OpenMP "
                        "OpenBLAS the test sac_agent_openmp_blas needs): run tools/install-deps.sh")
  endif()
  add_test(NAME sac_agent_openmp_blas
           COMMAND $<TARGET_FILE:sac_agent_test>
                   --gtest_filter=*TwoThread*:LearnerThreads.RunsOnTheBlasTheEnvironmentNames)
  set_tests_properties(sac_agent_openmp_blas PROPERTIES ENVIRONMENT
                       "LD_LIBRARY_PATH=${SACNAV_OPENMP_BLAS_DIR};SACNAV_EXPECT_BLAS=openblas-openmp")
endif()
if(TARGET sacnav_rl)
  sacnav_add_test(head_math_test
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/head_math_test.cpp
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
