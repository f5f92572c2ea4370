// The harnesses' JSON validity check, in a file of its own so that it is built without
// libFuzzer's coverage instrumentation (fuzz/CMakeLists.txt): it checks what mdesc wrote, it
// is not code under test, and instrumented it was a quarter of fuzz_pddl's time and filled the
// corpus with inputs whose only merit was a new path through the checker's own parser.
#include <nlohmann/json.hpp>

#include "fuzz_support.hpp"

bool mdesc::fuzz::is_valid_json(std::string_view text) { return nlohmann::json::accept(text); }
