# The live loop at 100 Hz: cycle work time and wake-up jitter with 1,000 feasible actions.
add_executable(mdesc_live_loop_bench ${CMAKE_CURRENT_LIST_DIR}/live_loop_bench.cpp)
target_link_libraries(mdesc_live_loop_bench PRIVATE mdesc::live mdesc::descriptor mdesc::recognize
                      benchmark::benchmark mdesc_warnings)
