# Warnings and sanitizers live in an INTERFACE target that is linked PRIVATE, so
# they never leak into consumers of the installed package.
add_library(mdesc_warnings INTERFACE)
target_compile_options(mdesc_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  # A class with virtual functions and a public non-virtual destructor, a function that hides
  # a virtual one of its base instead of overriding it, and a switch case that falls into the
  # next without [[fallthrough]]: each has been a real bug in codebases like this one.
  -Wnon-virtual-dtor -Woverloaded-virtual -Wimplicit-fallthrough)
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
