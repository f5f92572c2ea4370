target_sources(mdesc_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/metrics_test.cpp)
target_sources(mdesc_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/plot_test.cpp)
target_sources(mdesc_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/eval_cli_test.cpp)
target_sources(mdesc_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/simulate_test.cpp)
target_sources(mdesc_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/fit_test.cpp)
target_sources(mdesc_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/report_test.cpp)
target_sources(mdesc_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/jobs_test.cpp)
target_sources(mdesc_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/timeline_recorder_test.cpp)
target_sources(mdesc_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/score_output_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/report_output_test.cpp ${CMAKE_CURRENT_LIST_DIR}/simulate_spec_test.cpp)
# The default recognizer against the baselines on the bundled study and on every
# realistic-operator setting of the simulator (docs/recognition.md): at least as accurate
# (evidence-backed top-1) and as well calibrated (log-loss) as argmax and maxent on each.
add_test(NAME Recognition.DefaultAtLeastAsGoodAsTheBaselinesOnEverySetting
         COMMAND sh ${PROJECT_SOURCE_DIR}/examples/kitchen/compare-settings.sh --check)
set_tests_properties(Recognition.DefaultAtLeastAsGoodAsTheBaselinesOnEverySetting
                     PROPERTIES ENVIRONMENT "MDESC=$<TARGET_FILE:mdesc>" TIMEOUT 300)
target_sources(mdesc_tests PRIVATE ${CMAKE_CURRENT_LIST_DIR}/trace_runs_test.cpp)
