# Replays the fuzz harnesses (fuzz/) on the inputs they once failed on (tests/fuzz/regressions/)
# and on their hand-written seeds (fuzz/seeds/), inside the ordinary (and the ASan) test build.
set(_mdesc_fuzz_dir ${PROJECT_SOURCE_DIR}/fuzz)
set(_mdesc_fuzz_sources ${_mdesc_fuzz_dir}/fuzz_pddl.cpp ${_mdesc_fuzz_dir}/fuzz_world.cpp
    ${_mdesc_fuzz_dir}/fuzz_trace.cpp ${_mdesc_fuzz_dir}/json_check.cpp)
target_sources(mdesc_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/replay_test.cpp ${_mdesc_fuzz_sources}
                                   ${CMAKE_CURRENT_LIST_DIR}/recovery_bounds_test.cpp)
set_source_files_properties(${_mdesc_fuzz_sources} ${CMAKE_CURRENT_LIST_DIR}/replay_test.cpp
  PROPERTIES COMPILE_DEFINITIONS MDESC_FUZZ_REPLAY INCLUDE_DIRECTORIES ${_mdesc_fuzz_dir})
