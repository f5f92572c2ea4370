# Parse + semantic checks of a domain, in process (bench/lint.sh also times the whole
# `mdesc lint` process on a generated 3 MB motion domain).
add_executable(mdesc_lint_bench ${CMAKE_CURRENT_LIST_DIR}/lint_bench.cpp)
target_link_libraries(mdesc_lint_bench PRIVATE mdesc::sema mdesc::syntax benchmark::benchmark
                      mdesc_warnings)
target_compile_definitions(mdesc_lint_bench PRIVATE MDESC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
