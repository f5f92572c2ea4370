target_sources(mdesc_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/check_test.cpp ${CMAKE_CURRENT_LIST_DIR}/files_test.cpp
                   ${CMAKE_CURRENT_LIST_DIR}/domain_model_test.cpp ${CMAKE_CURRENT_LIST_DIR}/parallel_check_test.cpp)
