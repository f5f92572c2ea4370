target_sources(mdesc_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/source_test.cpp
                                   ${CMAKE_CURRENT_LIST_DIR}/enum_names_test.cpp)
