# Golden runs of the built binary: every tests/cli/<case>/ directory with a `cmd` file.
target_sources(mdesc_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/golden_test.cpp)
