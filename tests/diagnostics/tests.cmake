# Inline-expectation tests: every tests/diagnostics/**/*.pddl is linted and its
# `; expect:` comments checked (support/verify.hpp). coverage_test.cpp: every code of the
# diagnostics table is emitted by one of these inputs or a golden CLI case.
target_sources(mdesc_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/diagnostics_test.cpp
                                   ${CMAKE_CURRENT_LIST_DIR}/coverage_test.cpp)
