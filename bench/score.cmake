# The recognizer's per-cycle latency for 1,000 feasible actions (engine step: motion costs of
# every feasible action plus the belief update), with p50/p99 as counters.
add_executable(mdesc_score_bench ${CMAKE_CURRENT_LIST_DIR}/score_bench.cpp)
target_link_libraries(mdesc_score_bench PRIVATE mdesc::recognize mdesc::world mdesc::ground
                      mdesc::syntax benchmark::benchmark mdesc_warnings)
