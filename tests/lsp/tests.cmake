# The language server: in process (framing, positions, every method).
target_sources(mdesc_tests PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/server_test.cpp)
