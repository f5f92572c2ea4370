target_sources(mdesc_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/docs_test.cpp ${CMAKE_CURRENT_LIST_DIR}/links_test.cpp
                   ${CMAKE_CURRENT_LIST_DIR}/style_test.cpp ${CMAKE_CURRENT_LIST_DIR}/architecture_test.cpp)
