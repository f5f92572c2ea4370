target_sources(mdesc_tests PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/diagnose_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/header_world_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/reader_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/writer_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/lint_test.cpp)
