# The applicable-in-state query of the grounder on the kitchen world (from scratch, and cached
# after a commit).
add_executable(mdesc_ground_bench ${CMAKE_CURRENT_LIST_DIR}/ground_bench.cpp)
target_link_libraries(mdesc_ground_bench PRIVATE mdesc::recognize mdesc::ground mdesc::world mdesc::syntax
                      benchmark::benchmark mdesc_warnings)
target_compile_definitions(mdesc_ground_bench PRIVATE MDESC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
