# The thin CLI. Subcommand sources are listed here; each is setup_<cmd> + run_<cmd>.
# The JSON Schemas are compiled in, so that `mdesc schema` prints exactly the shipped files.
file(READ ${PROJECT_SOURCE_DIR}/schemas/world.schema.json MDESC_WORLD_SCHEMA)
file(READ ${PROJECT_SOURCE_DIR}/schemas/trace.schema.json MDESC_TRACE_SCHEMA)
configure_file(schemas.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/schemas.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/schemas/world.schema.json ${PROJECT_SOURCE_DIR}/schemas/trace.schema.json)

add_library(mdesc_cli_impl STATIC
  app.cpp
  common.cpp
  completion.cpp
  explain.cpp
  fmt.cpp
  init.cpp
  lint.cpp
  live.cpp
  lsp.cpp
  ground.cpp
  score.cpp
  eval.cpp
  simulate.cpp
  fit.cpp
  help_texts.cpp
  output_file.cpp
  session.cpp
  usage.cpp
  schema.cpp
  subcommand.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/schemas.cpp
)
target_include_directories(mdesc_cli_impl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(mdesc_cli_impl PRIVATE MDESC_VERSION="${PROJECT_VERSION}")
get_property(_mdesc_modules GLOBAL PROPERTY MDESC_MODULES)
target_link_libraries(mdesc_cli_impl PUBLIC ${_mdesc_modules} CLI11::CLI11 fmt::fmt
                      nlohmann_json::nlohmann_json PRIVATE mdesc_warnings)

add_executable(mdesc main.cpp)
target_link_libraries(mdesc PRIVATE mdesc_cli_impl mdesc_warnings)
install(TARGETS mdesc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Man pages by section (man/NAME.N) and the generated shell completions.
file(GLOB _mdesc_man_pages ${PROJECT_SOURCE_DIR}/man/*.[1-9])
foreach(page IN LISTS _mdesc_man_pages)
  string(REGEX REPLACE ".*\\.([1-9])$" "\\1" _section ${page})
  install(FILES ${page} DESTINATION ${CMAKE_INSTALL_MANDIR}/man${_section})
endforeach()
install(FILES ${PROJECT_SOURCE_DIR}/completions/mdesc.bash
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME mdesc)
install(FILES ${PROJECT_SOURCE_DIR}/completions/_mdesc
        DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/vendor-completions)
install(FILES ${PROJECT_SOURCE_DIR}/completions/mdesc.fish
        DESTINATION ${CMAKE_INSTALL_DATADIR}/fish/vendor_completions.d)
