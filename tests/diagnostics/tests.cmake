# Inline-expectation tests: every tests/diagnostics/**/*.pddl is linted and its
# `; expect:` comments checked (support/verify.hpp).
target_sources(mdesc_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/diagnostics_test.cpp)
# The semantic checks join the run as soon as the sema module is built.
if(TARGET mdesc_sema)
  target_compile_definitions(mdesc_tests PRIVATE MDESC_HAVE_SEMA=1)
endif()
