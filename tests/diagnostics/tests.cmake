# Inline-expectation tests: every tests/diagnostics/**/*.pddl is linted and its
# `; expect:` comments checked (support/verify.hpp).
target_sources(mdesc_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/diagnostics_test.cpp)
