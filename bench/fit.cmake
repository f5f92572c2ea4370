# mdesc fit's unit of work: one replay of a labelled study trace, traces/s per recognizer.
add_executable(mdesc_fit_bench ${CMAKE_CURRENT_LIST_DIR}/fit_bench.cpp)
target_compile_definitions(mdesc_fit_bench PRIVATE MDESC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(mdesc_fit_bench PRIVATE mdesc::eval mdesc::recognize mdesc::world mdesc::ground
                      mdesc::syntax benchmark::benchmark mdesc_warnings)
