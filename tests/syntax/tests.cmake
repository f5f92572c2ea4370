target_sources(mdesc_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/parser_test.cpp
                                   ${CMAKE_CURRENT_LIST_DIR}/ast_arena_test.cpp
                                   ${CMAKE_CURRENT_LIST_DIR}/recovery_test.cpp
                                   ${CMAKE_CURRENT_LIST_DIR}/format_test.cpp
                                   ${CMAKE_CURRENT_LIST_DIR}/format_files_test.cpp)
