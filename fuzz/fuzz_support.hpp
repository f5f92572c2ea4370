#pragma once
// What the fuzz harnesses share: splitting one input into two files, and the checks that turn
// a broken property into a crash that libFuzzer reports and saves.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "mdesc/trace/reader.hpp"

namespace mdesc::fuzz {

/// Separates the two files of a two-file input (domain + problem, domain + world). It starts
/// with ';' so that, seen from the first file, it is a PDDL comment; run.sh writes seeds with
/// the same text.
inline constexpr std::string_view kPairSeparator = "\n;;@mdesc-fuzz-next-file\n";

struct InputPair {
  std::string_view first;
  std::string_view second;
  bool has_second = false;
};

/// The input up to the first separator, and what follows it (if any).
inline InputPair split_pair(std::string_view input) {
  std::size_t at = input.find(kPairSeparator);
  if (at == std::string_view::npos) return {input, {}, false};
  return {input.substr(0, at), input.substr(at + kPairSeparator.size()), true};
}

/// A broken property: aborts under libFuzzer (a finding it saves); throws when the harness is
/// replayed inside the test suite (MDESC_FUZZ_REPLAY, tests/fuzz/), so that a test fails.
inline void require(bool ok, const char* what) {
  if (ok) return;
#ifdef MDESC_FUZZ_REPLAY
  throw std::runtime_error(std::string("property violated: ") + what);
#else
  std::fprintf(stderr, "mdesc fuzz: property violated: %s\n", what);
  std::abort();
#endif
}

/// The harnesses' costly cross-checks (a second thread, a second lint, SARIF) run on one input
/// in `one_in`, chosen by a hash of the input so that a finding reproduces; the replay in the
/// test suite runs them on every input. See docs/hardening.md for the rates this buys.
inline bool sampled(std::string_view input, std::size_t one_in, std::uint64_t salt = 0) {
#ifdef MDESC_FUZZ_REPLAY
  (void)input;
  (void)one_in;
  (void)salt;
  return true;
#else
  // Mixed with the salt (Fibonacci hashing), so that samples with other salts are independent.
  const std::uint64_t h = (std::hash<std::string_view>{}(input) ^ salt) * 0x9E3779B97F4A7C15ull;
  return (h >> 32) % one_in == 0;
#endif
}

/// Keeps the optimiser from dropping work whose result is otherwise unused.
inline void consume(const std::string& s) {
  static volatile std::size_t sink = 0;
  sink = sink + s.size();
}

/// Whether `text` is one valid JSON document (fuzz/json_check.cpp, built uninstrumented).
bool is_valid_json(std::string_view text);

// One input through each harness (fuzz/fuzz_*.cpp). libFuzzer's entry points call these; so
// does the regression replay in tests/fuzz/.
void one_pddl_input(std::string_view input);
void one_world_input(std::string_view input);
void one_trace_input(std::string_view input, trace::TraceFormat format);

}  // namespace mdesc::fuzz
