target_sources(mdesc_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/diagnostic_test.cpp ${CMAKE_CURRENT_LIST_DIR}/expected_test.cpp ${CMAKE_CURRENT_LIST_DIR}/render_test.cpp
                   ${CMAKE_CURRENT_LIST_DIR}/suggest_test.cpp ${CMAKE_CURRENT_LIST_DIR}/warning_flags_test.cpp)
