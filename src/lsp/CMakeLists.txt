mdesc_add_module(lsp
  SOURCES document.cpp features.cpp framing.cpp index.cpp server.cpp stdio.cpp
  DEPS mdesc::world mdesc::sema mdesc::syntax mdesc::descriptor mdesc::diag mdesc::source
       nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(mdesc_lsp PRIVATE MDESC_LSP_VERSION="${PROJECT_VERSION}")
