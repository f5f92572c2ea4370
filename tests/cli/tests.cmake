target_sources(mdesc_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/golden_test.cpp ${CMAKE_CURRENT_LIST_DIR}/lint_test.cpp
                                   ${CMAKE_CURRENT_LIST_DIR}/init_test.cpp
                                   ${CMAKE_CURRENT_LIST_DIR}/options_test.cpp)
