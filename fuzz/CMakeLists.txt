# libFuzzer harnesses (MDESC_FUZZ=ON, clang). Run them with fuzz/run.sh, which also builds the
# seed corpora. A new harness: fuzz_NAME.cpp, one mdesc_add_fuzzer() line, one entry in run.sh.
# Each harness links only the modules it runs (the build then compiles only those, instrumented).
function(mdesc_add_fuzzer name source)
  cmake_parse_arguments(F "" "" "MODULES;DEFINES" ${ARGN})
  add_executable(${name} ${source} json_check.cpp)
  target_link_libraries(${name} PRIVATE ${F_MODULES} nlohmann_json::nlohmann_json mdesc_warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE ${F_DEFINES})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endfunction()

# The harnesses' own JSON check is not code under test: no coverage feedback from it and no
# sanitizer in it (it only reads the text mdesc wrote; under ASan it was a tenth of fuzz_pddl's
# time). The ignorelist option then has nothing to apply to, hence the warning switched off.
set_source_files_properties(json_check.cpp PROPERTIES COMPILE_OPTIONS
                            "-fno-sanitize=all;-Wno-unused-command-line-argument")

mdesc_add_fuzzer(fuzz_pddl fuzz_pddl.cpp MODULES mdesc::sema mdesc::trace)
mdesc_add_fuzzer(fuzz_world fuzz_world.cpp MODULES mdesc::world mdesc::sema mdesc::trace)
mdesc_add_fuzzer(fuzz_trace_ndjson fuzz_trace.cpp MODULES mdesc::trace)
mdesc_add_fuzzer(fuzz_trace_csv fuzz_trace.cpp MODULES mdesc::trace DEFINES MDESC_FUZZ_TRACE_CSV)
