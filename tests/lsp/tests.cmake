# The language server: in process (framing, positions, every method), over stdio against the
# real binary (protocol errors, exit codes), end to end with Neovim as the client, and the
# VS Code extension's files.
target_sources(mdesc_tests PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/server_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/stdio_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/serve_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/neovim_test.cpp
  ${CMAKE_CURRENT_LIST_DIR}/editors_test.cpp)
