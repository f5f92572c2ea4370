# Diagnostics latency of the language server after an edit (bench/lsp.sh generates the
# 50 KB domain and runs it).
add_executable(mdesc_lsp_bench ${CMAKE_CURRENT_LIST_DIR}/lsp_bench.cpp)
target_link_libraries(mdesc_lsp_bench PRIVATE mdesc::lsp nlohmann_json::nlohmann_json
                      benchmark::benchmark mdesc_warnings)
target_compile_definitions(mdesc_lsp_bench PRIVATE MDESC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
