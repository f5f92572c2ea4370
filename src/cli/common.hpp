#pragma once
// What every subcommand shares: output streams, colour, and the exit-code contract.

#include <CLI/CLI.hpp>
#include <iosfwd>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace mdesc::cli {

/// Exit codes (man/mdesc.1, EXIT STATUS). Stable: scripts depend on them.
enum ExitCode : int {
  kExitOk = 0,
  kExitFindings = 1,  ///< lint errors, eval below --min-accuracy
  kExitInput = 2,     ///< usage or input error
  kExitInterrupted = 130,
};

enum class ColorMode { kAuto, kAlways, kNever };

/// Streams and environment for one run; tests pass string streams.
struct Io {
  std::ostream& out;
  std::ostream& err;
  bool out_is_tty = false;
  bool err_is_tty = false;
  bool no_color_env = false;  ///< NO_COLOR set or TERM=dumb
  /// `out` and `err` escape every control character (safe_text.hpp); these are the same
  /// descriptors without that filter, for mdesc's own colours and for text that must stay
  /// byte-exact. Null (tests with string streams): out and err themselves.
  std::ostream* raw_out_stream = nullptr;
  std::ostream* raw_err_stream = nullptr;

  /// Standard output unfiltered when `raw` (the text written must be safe already).
  std::ostream& out_raw(bool raw = true) const {
    return raw && raw_out_stream ? *raw_out_stream : out;
  }
  std::ostream& err_raw(bool raw = true) const {
    return raw && raw_err_stream ? *raw_err_stream : err;
  }
};

/// Colour decision (man/mdesc.1, CONVENTIONS): only on a TTY, never with NO_COLOR / TERM=dumb,
/// forced by always.
bool use_color(ColorMode mode, bool is_tty, const Io& io);

/// File arguments say their formats in CLI11's type_name, as upper-case extensions joined
/// by '|': "PDDL", "JSON|PDDL", "NDJSON|CSV", "SVG"; "FILE" for any file. The help shows
/// them and the completion scripts (completions/) complete files with those extensions.
inline constexpr const char* kAnyFile = "FILE";

/// Checks for floating-point options that also reject "nan" and "inf". CLI11's
/// PositiveNumber, NonNegativeNumber and Range only compare, and every comparison with NaN is
/// false, so they let "nan" through (found by tests/badinput). Each has the help text of the
/// CLI11 check it replaces ("POSITIVE", "NONNEGATIVE", "FLOAT in [1 - 1000]").
CLI::Validator finite_positive();
CLI::Validator finite_nonnegative();
CLI::Validator finite_range(double lo, double hi);
/// For unsigned options (counts, limits): CLI11 converts "-1" to the largest value of the
/// type, so a negative count would pass as "no limit". Refused here; no help text of its own,
/// so that the help keeps the option's type name.
CLI::Validator count_check();

/// An option whose value is one of a few words (--format, --color, --objective). The words
/// are checked as strings, so that the help, the man pages and the completion scripts show
/// them (CLI11's CheckedTransformer shows "{csv->2,...}" and also takes the enum's number:
/// "--format 2"); any case is accepted; the word sets `target`, whose value on entry is the
/// default shown.
template <typename Enum>
CLI::Option* add_choice(CLI::App* sub, const std::string& name, Enum& target,
                        const std::vector<std::pair<std::string, Enum>>& choices,
                        const std::string& help) {
  std::vector<std::string> words;
  std::string shown_default;
  for (const auto& [word, value] : choices) {
    words.push_back(word);
    if (value == target && shown_default.empty()) shown_default = word;
  }
  return sub
      ->add_option_function<std::string>(
          name,
          [&target, choices](const std::string& given) {
            for (const auto& [word, value] : choices)
              if (CLI::detail::to_lower(given) == word) target = value;
          },
          help)
      ->check(CLI::IsMember(words, CLI::ignore_case))
      ->default_str(shown_default);
}

/// --color, the same in every subcommand that has it.
CLI::Option* add_color_option(CLI::App* sub, ColorMode& color);

/// --geometry GEOMETRY.json, for a world given as a PDDL problem.
CLI::Option* add_geometry_option(CLI::App* sub, std::string& path);

/// A progress bar on standard error, "[####......] TEXT" with `done` of `total` filled, for
/// people watching: drawn on a TTY only; done == total clears it.
void draw_progress(const Io& io, std::size_t done, std::size_t total, std::string_view text);

/// Result slot a subcommand's callback writes its exit code into.
struct RunState {
  Io io;
  int exit_code = kExitOk;
};

}  // namespace mdesc::cli
