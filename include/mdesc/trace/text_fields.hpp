#pragma once
// The fields of mdesc's JSON and CSV outputs (score, eval, ground, live --format ndjson): how
// a number, a probability and a string are written, the same in every subcommand.

#include <string>

namespace mdesc::trace {

/// Shortest round-trip text for a finite double; "null" otherwise (JSON). For times, which
/// the output must echo exactly as the trace gave them.
std::string json_number(double v);
/// Six significant digits for a finite double (probabilities, costs); "null" otherwise.
/// Stable across optimisation levels, unlike the last bits of a long computation.
std::string json_value(double v);

/// A JSON string literal (quotes and escapes included).
std::string json_string(const std::string& s);

/// A CSV field, quoted when it holds a comma, quote or line break (RFC 4180).
std::string csv_field(const std::string& s);

}  // namespace mdesc::trace
