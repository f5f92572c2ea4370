target_sources(mdesc_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/metrics_test.cpp)
target_sources(mdesc_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/plot_test.cpp)
target_sources(mdesc_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/eval_cli_test.cpp)
target_sources(mdesc_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/simulate_test.cpp)
