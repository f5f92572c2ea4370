# Shared test machinery: inline expectations, process runner, diffs; and their own tests.
target_sources(mdesc_tests PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/alloc_counter.cpp
  ${CMAKE_CURRENT_LIST_DIR}/diff.cpp
  ${CMAKE_CURRENT_LIST_DIR}/process.cpp
  ${CMAKE_CURRENT_LIST_DIR}/verify.cpp
  ${CMAKE_CURRENT_LIST_DIR}/support_test.cpp)
