# Included right after project() by the `fuzz` preset (CMAKE_PROJECT_INCLUDE), so the top-level
# CMakeLists.txt needs no fuzz option: the harness targets (targets.cmake) are defined once the
# whole source tree is configured and sacnav::core, ::policy and ::replay exist.
set(SACNAV_FUZZ_DIR ${CMAKE_CURRENT_LIST_DIR})
cmake_language(DEFER DIRECTORY ${CMAKE_SOURCE_DIR} CALL include ${SACNAV_FUZZ_DIR}/targets.cmake)
enable_testing()  # the smoke tests, also when the GoogleTest suite is off
