target_sources(mdesc_tests PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/completion_test.cpp ${CMAKE_CURRENT_LIST_DIR}/fd_stream_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/output_file_test.cpp ${CMAKE_CURRENT_LIST_DIR}/safe_text_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/usage_test.cpp)
