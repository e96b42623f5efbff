# Targets of fuzz/ (included by fuzz.cmake): the libFuzzer harnesses (docs/RELIABILITY.md).
# Built by the `fuzz` preset only: clang-14, ASan + UBSan, the libraries instrumented with
# -fsanitize=fuzzer-no-link, each harness linked with -fsanitize=fuzzer. LibTorch-free: the
# harnesses use sacnav::core, sacnav::policy, sacnav::replay and sacnav::train_config.
set(SACNAV_FUZZ_HARNESSES scenario config policy replay scan)
foreach(name ${SACNAV_FUZZ_HARNESSES})
  add_executable(fuzz_${name} ${CMAKE_CURRENT_LIST_DIR}/fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE sacnav::core)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_policy PRIVATE sacnav::policy)
target_link_libraries(fuzz_replay PRIVATE sacnav::replay)
target_link_libraries(fuzz_config PRIVATE sacnav::train_config)
add_custom_target(fuzz_all)
foreach(name ${SACNAV_FUZZ_HARNESSES})
  add_dependencies(fuzz_all fuzz_${name})
endforeach()

# Smoke runs (CTest, label "fuzz"): each harness over its committed corpus for
# SACNAV_FUZZ_SMOKE_SECONDS, new inputs into a scratch folder (the committed corpus is read-only).
set(SACNAV_FUZZ_SMOKE_SECONDS 20 CACHE STRING "Seconds of each fuzz smoke run")
foreach(name ${SACNAV_FUZZ_HARNESSES})
  set(dict ${CMAKE_CURRENT_LIST_DIR}/dict/${name}.dict)
  set(dict_flag "")
  if(EXISTS ${dict})
    set(dict_flag -dict=${dict})
  endif()
  add_test(NAME fuzz.${name}_smoke
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1
            ${CMAKE_CURRENT_LIST_DIR}/run_smoke.sh $<TARGET_FILE:fuzz_${name}>
            ${CMAKE_CURRENT_LIST_DIR}/corpus/${name} ${CMAKE_BINARY_DIR}/fuzz_smoke/${name}
            ${SACNAV_FUZZ_SMOKE_SECONDS} ${dict_flag})
  set_tests_properties(fuzz.${name}_smoke PROPERTIES LABELS fuzz TIMEOUT 300)
endforeach()

# The generated part of the seed corpora (fuzz/corpus/README.md).
add_executable(fuzz_make_corpus ${CMAKE_CURRENT_LIST_DIR}/make_corpus.cpp)
target_link_libraries(fuzz_make_corpus PRIVATE sacnav::core sacnav::replay)
