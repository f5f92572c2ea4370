# The batch cost function of the descriptor module (MotionTable::cost_actions).
add_executable(mdesc_descriptor_bench ${CMAKE_CURRENT_LIST_DIR}/descriptor_bench.cpp)
target_link_libraries(mdesc_descriptor_bench PRIVATE mdesc::descriptor benchmark::benchmark
                      mdesc_warnings)
