#pragma once
// The one table of recognizer parameters: their names (the command line's `--NAME`, eval's
// `--param NAME=...`, the keys of a PARAMS.json file), ranges, and which recognizers read them;
// and the PARAMS.json file that `mdesc fit` writes and `--params` reads (`mdesc schema params`).
//
// Example:
// ```
// recognize::EngineOptions o;
// if (auto* p = recognize::find_param("horizon")) p->ref(o) = 1.5;
// auto file = recognize::read_params_file("fitted.json");   // or file.error()
// ```

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mdesc/diag/expected.hpp"
#include "mdesc/recognize/engine.hpp"

namespace mdesc::recognize {

/// Bit of a recognizer in ParamSpec::used_by.
constexpr std::uint8_t recognizer_bit(RecognizerKind k) {
  return static_cast<std::uint8_t>(1u << static_cast<unsigned>(k));
}

/// Every recognizer's bit: a parameter all of them read.
inline constexpr std::uint8_t kAllRecognizerBits = [] {
  std::uint8_t bits = 0;
  for (const RecognizerKind k : kAllRecognizers) bits |= recognizer_bit(k);
  return bits;
}();

struct ParamSpec {
  std::string_view name;  ///< "beta", "maxent-beta", "eps-v"
  std::string_view help;
  double& (*ref)(EngineOptions&);
  double min = 0;                             ///< values below are refused
  bool strictly_positive = false;             ///< 0 is refused too
  std::optional<double> max = std::nullopt;   ///< values above are refused (threshold <= 1)
  std::uint8_t used_by = kAllRecognizerBits;  ///< recognizer_bit()s of those that read it
  /// Set when `mdesc fit` tunes it for the recognizers in used_by: the search moves
  /// log(v + fit_offset), so that a value whose natural value is 0 (one sample of look-ahead)
  /// can be reached and left.
  std::optional<double> fit_offset = std::nullopt;
  /// The value is valid: finite and within the range.
  bool accepts(double v) const;
};

/// Every parameter, in the order help and files list them.
std::span<const ParamSpec> param_specs();
const ParamSpec* find_param(std::string_view name);
/// The parameters `mdesc fit` tunes for `kind`.
std::vector<const ParamSpec*> fitted_params(RecognizerKind kind);

/// A PARAMS.json file: {"mdesc_params": 1, "recognizer": "fused", "params": {"beta": 8, ...}}
/// (extra keys such as "fit" with the cross-validated figures are kept by writers and ignored
/// by readers).
struct ParamsFile {
  RecognizerKind recognizer = kDefaultRecognizer;
  std::vector<std::pair<std::string, double>> params;  ///< name -> value, file order
};

/// Reads and validates a PARAMS.json: a file that cannot be read is MD0901 FileUnavailable;
/// one that is not JSON, or has unknown parameter names, out-of-range values or a wrong
/// version, is MD0902 BadDataFile, the message naming the JSON path.
diag::Expected<ParamsFile> read_params_file(const std::string& path);
/// Applies the file's values to `o` (the recognizer too), except the names in `keep`.
void apply_params(const ParamsFile& f, EngineOptions& o, std::span<const std::string> keep = {});
/// The JSON Schema of PARAMS.json.
std::string_view params_schema();

}  // namespace mdesc::recognize
