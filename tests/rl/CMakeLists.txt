include(${CMAKE_CURRENT_LIST_DIR}/replay.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/learner.cmake)
include(${CMAKE_CURRENT_LIST_DIR}/train/train.cmake)
