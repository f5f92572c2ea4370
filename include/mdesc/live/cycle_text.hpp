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

}  // namespace mdesc::live
