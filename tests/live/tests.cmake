target_sources(mdesc_tests PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/loop_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/inputs_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/spacenav_test.cpp)
