target_sources(mdesc_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/safety_test.cpp)
