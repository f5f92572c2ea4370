target_sources(mdesc_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/recognizer_test.cpp)
target_sources(mdesc_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/engine_test.cpp)
target_sources(mdesc_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/load_test.cpp)
target_sources(mdesc_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/explanation_test.cpp)
