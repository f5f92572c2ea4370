# Warnings and sanitizers live in an INTERFACE target that is linked PRIVATE, so
# they never leak into consumers of the installed package.
add_library(mdesc_warnings INTERFACE)
target_compile_options(mdesc_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(MDESC_WERROR)
  target_compile_options(mdesc_warnings INTERFACE -Werror)
endif()
if(MDESC_SANITIZE)
  string(REPLACE ";" "," _mdesc_san "${MDESC_SANITIZE}")
  add_compile_options(-fsanitize=${_mdesc_san} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${_mdesc_san})
endif()
