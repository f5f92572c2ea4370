# MDESC_FUZZ=ON: every target is built with libFuzzer's coverage instrumentation and, unless
# MDESC_SANITIZE says otherwise, with AddressSanitizer + UndefinedBehaviorSanitizer; fuzz/
# then adds one harness executable per reader (fuzz/CMakeLists.txt, fuzz/run.sh).
option(MDESC_FUZZ "Build the libFuzzer harnesses in fuzz/ (needs clang)" OFF)
if(MDESC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MDESC_FUZZ=ON needs clang (libFuzzer): configure with "
                        "-DCMAKE_CXX_COMPILER=clang++ (fuzz/run.sh does)")
  endif()
  if(NOT MDESC_SANITIZE)
    set(MDESC_SANITIZE "address;undefined;float-divide-by-zero")
  endif()
  # Coverage feedback from mdesc's own code only, not from the library templates it
  # instantiates (fuzz/coverage-ignorelist.txt says why).
  add_compile_options(-fsanitize=fuzzer-no-link
                      -fsanitize-coverage-ignorelist=${PROJECT_SOURCE_DIR}/fuzz/coverage-ignorelist.txt)
endif()
