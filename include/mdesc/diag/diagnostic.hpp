#pragma once
// Diagnostics, clang style: a fixed table of kinds (diagnostics.def), a diagnostic value
// carrying ranges, labels, notes and fix-its, and an engine that collects them and applies
// the user's options (-W, --werror, --error-limit). Rendering lives in render.hpp.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mdesc/source/source.hpp"

namespace mdesc::diag {

enum class Severity : std::uint8_t { kNote, kWarning, kError };
/// "note", "warning", "error".
std::string_view severity_name(Severity severity);

/// Every diagnostic kind, numbered as in diagnostics.def (MD0001 ...).
enum class DiagId : std::uint16_t {
#define MDESC_DIAG(num, name, sev, group, summary) name = num,
#include "mdesc/diag/diagnostics.def"
#undef MDESC_DIAG
};

/// Static facts about a kind.
struct DiagInfo {
  DiagId id;
  std::string_view name;  ///< e.g. "UnbalancedOpen"
  Severity default_severity;
  std::string_view group;    ///< e.g. "syntax", "hygiene"; what -W no-GROUP switches off
  std::string_view summary;  ///< one line for the man page table
};

/// The whole table, sorted by code.
std::span<const DiagInfo> all_diagnostics();
const DiagInfo& info(DiagId id);
/// "MD0001".
std::string code_string(DiagId id);
/// "unbalanced-open": the name as written after -W and in the man page.
std::string flag_name(DiagId id);
/// Looks a kind up by "MD0001", "UnbalancedOpen" or "unbalanced-open"; nullopt if unknown.
std::optional<DiagId> find_diagnostic(std::string_view code_or_name);

/// True when `name` holds a control character: a byte below 0x20, DEL (0x7f), or a C1 control
/// (U+0080-U+009F) encoded in UTF-8. Names in PDDL and in worlds may hold none.
bool has_control_character(std::string_view name);
/// `name` for a message: each control character escaped (`\x1b`, `\u0085`) and each byte that
/// is not valid UTF-8 written `\xff`, so that no message ever carries them raw.
std::string escape_name(std::string_view name);

/// A secondary range with its own short message ("declared here").
struct Label {
  source::SourceRange range;
  std::string message;
};

/// A note printed after the diagnostic; the range may be invalid (a note without location).
struct Note {
  source::SourceRange range;
  std::string message;
};

/// Replace `range` with `replacement` (an insertion when the range is empty).
/// Only attached when the edit is certainly right, so that --fix can apply it blindly.
struct FixIt {
  source::SourceRange range;
  std::string replacement;
};

struct Diagnostic {
  DiagId id{};
  Severity severity = Severity::kError;
  source::SourceRange range;  ///< primary range (the caret)
  std::string message;
  std::vector<Label> labels;
  std::vector<Note> notes;
  std::vector<FixIt> fixits;

  Diagnostic& label(source::SourceRange r, std::string msg) {
    labels.push_back({r, std::move(msg)});
    return *this;
  }
  Diagnostic& note(std::string msg, source::SourceRange r = {}) {
    notes.push_back({r, std::move(msg)});
    return *this;
  }
  Diagnostic& fixit(source::SourceRange r, std::string replacement) {
    fixits.push_back({r, std::move(replacement)});
    return *this;
  }
};

/// User options that shape what is reported.
struct DiagOptions {
  std::vector<std::string> disabled;  ///< groups, names or codes switched off (-W no-X)
  std::vector<std::string> errors;    ///< groups, names or codes promoted to error (-W error=X)
  bool warnings_as_errors = false;    ///< --werror
  std::size_t error_limit = 0;        ///< 0 = no limit
};

/// Collects diagnostics from every stage; never prints.
class DiagnosticEngine {
 public:
  explicit DiagnosticEngine(DiagOptions options = {});

  /// Records a diagnostic of kind `id` at its default severity (adjusted by the options).
  /// Returns it for adding labels, notes and fix-its. A suppressed diagnostic is still
  /// returned (into a scratch slot) so callers need no special case.
  Diagnostic& report(DiagId id, source::SourceRange range, std::string message);

  /// Appends what `other` kept, as if reported here after everything reported so far.
  /// `other` must have been made with the same options (its severities are final); this
  /// engine's error limit applies.
  void absorb(DiagnosticEngine&& other);

  /// True once the error limit is reached: producers may stop early.
  bool should_stop() const;
  std::size_t error_count() const { return errors_; }
  std::size_t warning_count() const { return warnings_; }
  bool has_errors() const { return errors_ > 0; }

  /// Diagnostics in the order reported, suppressed ones excluded.
  const std::vector<Diagnostic>& diagnostics() const { return kept_; }
  /// The kept diagnostic at `index`, to change it (e.g. withdraw a fix-it that turned out
  /// not to be certain).
  Diagnostic& at(std::size_t index) { return kept_.at(index); }
  /// Removes the diagnostics kept from `index` on (an earlier diagnostics().size()); returns
  /// how many. For a stage that finds they all follow from one already reported.
  std::size_t discard_from(std::size_t index);
  /// From now on, drops every diagnostic (reported or absorbed) whose primary range starts
  /// inside `range`: the text there is known to be broken and was reported once.
  void quiet(source::SourceRange range);
  /// From now on, drops every diagnostic of `group` (e.g. "unused").
  void quiet_group(std::string_view group);
  /// Sorts by file, then offset, keeping report order for ties (stable output).
  void sort_by_location();
  /// Number of diagnostics dropped because of the error limit.
  std::size_t dropped() const { return dropped_; }
  const DiagOptions& options() const { return options_; }

 private:
  bool matches(const std::vector<std::string>& list, DiagId id) const;
  /// Stores `d` (severity final) unless the error limit drops it (then into scratch_).
  Diagnostic* keep(Diagnostic&& d);
  DiagOptions options_;
  std::vector<Diagnostic> kept_;
  std::vector<source::SourceRange> quiet_;
  std::vector<std::string> quiet_groups_;
  Diagnostic scratch_;
  std::size_t errors_ = 0, warnings_ = 0, dropped_ = 0;
};

}  // namespace mdesc::diag
