# Modules in pipeline order, the order the data flows through them; each links only to modules
# listed before it. A module folder joins the build once it has a CMakeLists.txt that calls
# mdesc_add_module().
set(MDESC_MODULE_ORDER source diag shell descriptor syntax sema world ground trace recognize eval live lsp)
foreach(m IN LISTS MDESC_MODULE_ORDER)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${m}/CMakeLists.txt)
    add_subdirectory(${m})
  endif()
endforeach()
add_subdirectory(cli)
