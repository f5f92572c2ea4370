#pragma once
// What `mdesc live` shows of each cycle on standard output: every cycle as an NDJSON line, or
// the intention as text, one line rewritten in place on a terminal (bold name, red faults,
// at most ~20 redraws a second), else a line whenever the intention or the faults change;
// operator events and commits as lines of their own. Formats into a buffer the caller writes.
//
// Example:
// ```
// live::CycleText text(live::CycleFormat::kText, adapter, {.tty = false});
// fmt::memory_buffer buf;
// text.format(cycle, buf);
// std::fwrite(buf.data(), 1, buf.size(), stdout);
// ```

#include <fmt/format.h>

#include <functional>
#include <iosfwd>
#include <string>
#include <string_view>

#include "mdesc/live/loop.hpp"
#include "mdesc/live/recognizer_engine.hpp"

namespace mdesc::live {

enum class CycleFormat { kText, kNdjson };

struct CycleTextOptions {
  bool tty = false;    ///< text: rewrite one status line in place
  bool color = false;  ///< text on a terminal: the name in bold, the faults in red
  /// Applied to every name (actions come from domains anyone may have written) in text: the
  /// status line holds terminal control, so its stream is not filtered. Unset: as they are.
  std::function<std::string(std::string_view)> escape;
};

class CycleText {
 public:
  /// `engine` must outlive this.
  CycleText(CycleFormat format, const RecognizerEngine& engine, CycleTextOptions options);

  /// Appends what cycle `c` shows to `out` (often nothing: text only shows changes).
  void format(const CycleRecord& c, fmt::memory_buffer& out);
  /// The input's notices and the engine's errors of cycle `c`, a "mdesc: warning: " line each.
  std::string warnings(const CycleRecord& c) const;
  /// Whether the text holds terminal control (text on a terminal): it is then written
  /// unfiltered, with the names escaped by `escape`.
  bool raw() const { return format_ == CycleFormat::kText && o_.tty; }
  /// What ends the output: the newline after a rewritten status line, if one is shown.
  std::string_view finish() const;

 private:
  void text(const CycleRecord& c, fmt::memory_buffer& out);
  void event_lines(const CycleRecord& c, fmt::memory_buffer& out);
  std::string escaped(std::string_view s) const {
    return o_.escape ? o_.escape(s) : std::string(s);
  }

  CycleFormat format_;
  const RecognizerEngine& engine_;
  CycleTextOptions o_;
  bool printed_ = false;
  double last_draw_ = 0;
  std::string last_name_, last_faults_;
};

/// Prints what a CycleText makes of every cycle into the streams the caller passes: the text to
/// `out`, or to `raw_out` when it holds terminal control (its names escaped already); the
/// warnings to `err`. A failed `out` (a closed standard output) stops the loop.
class CyclePrinter final : public CycleSink {
 public:
  /// `text` and the streams must outlive the printer; `raw_out` null: `out` for everything.
  CyclePrinter(CycleText& text, std::ostream& out, std::ostream& err,
               std::ostream* raw_out = nullptr)
      : text_(text), out_(out), err_(err), raw_out_(raw_out) {}

  bool on_cycle(const CycleRecord& c) override;
  /// Whether `out` failed, which ends a run quietly (man/mdesc.1, CONVENTIONS).
  bool broken_pipe() const { return broken_; }
  /// Ends the rewritten terminal line so that what follows starts on a line of its own.
  void finish();

 private:
  CycleText& text_;
  std::ostream& out_;
  std::ostream& err_;
  std::ostream* raw_out_;
  fmt::memory_buffer buf_;
  bool broken_ = false;
};

}  // namespace mdesc::live
