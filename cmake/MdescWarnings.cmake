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
  # GCC 12's sanitizer instrumentation makes -Wmaybe-uninitialized fire inside libstdc++'s
  # std::regex (a known false positive); the plain build keeps the warning.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(mdesc_warnings INTERFACE -Wno-maybe-uninitialized)
  endif()
  add_link_options(-fsanitize=${_mdesc_san})
endif()
