#pragma once
// Untrusted text never reaches a terminal raw. Names and labels come from domains, worlds and
// traces that anyone may have written; an escape sequence in an action name or a trace label
// could recolour, retitle or rewrite the user's terminal when `score` or `explain` prints it,
// or later when its output file is shown with `cat`. So every byte a subcommand writes to
// standard output or standard error passes through SafeTextBuf, which spells out each unsafe
// character as an escape instead:
//
//   - C0 controls except newline and tab, DEL, and the C1 controls U+0080 to U+009F;
//   - zero-width and bidirectional controls, line and paragraph separators, the BOM;
//   - bytes that are not UTF-8 (a lone 0x9B is CSI to an 8-bit terminal).
//
// The escapes are those of JSON strings (\r, \b, \f, \u001b, \u202e) so that NDJSON and JSON
// output stays valid JSON with the same values; a byte that is not UTF-8 becomes \xNN.
//
// What mdesc itself means as terminal control (the colours of diagnostics, live's status
// line) is written around this filter, to the unfiltered streams the CLI keeps (src/cli,
// Io::raw_out, Io::raw_err), and so is text that must stay byte-exact (`fmt` and `lint --fix -`
// print the user's own source). Whatever goes there must have been made safe by its renderer
// (diag quotes source text through printable()).

#include <cstddef>
#include <streambuf>
#include <string>
#include <string_view>

#include "mdesc/diag/diagnostic.hpp"

namespace mdesc::shell {

/// `text` with every unsafe character escaped as described above.
std::string escape_unsafe(std::string_view text);
/// `failure` with its message and notes escaped so: a failure printed as a plain message is
/// (\u001b), where the diagnostic renderer would show <U+001B>.
diag::Diagnostic escape_unsafe(diag::Diagnostic failure);

/// A write-through filter in front of `target`: it keeps no text of its own (a UTF-8 sequence
/// split between two writes waits for its end), so writes through it and writes straight to
/// `target` keep their order.
class SafeTextBuf : public std::streambuf {
 public:
  explicit SafeTextBuf(std::streambuf* target) : target_(target) {}
  ~SafeTextBuf() override;
  SafeTextBuf(const SafeTextBuf&) = delete;
  SafeTextBuf& operator=(const SafeTextBuf&) = delete;

 protected:
  int_type overflow(int_type c) override;
  std::streamsize xsputn(const char* s, std::streamsize n) override;
  int sync() override;

 private:
  bool forward(std::string_view text);
  /// Writes the pending bytes of an unfinished UTF-8 sequence as \xNN escapes.
  bool flush_pending();

  std::streambuf* target_;
  std::string pending_;  ///< the start of a UTF-8 sequence whose end has not come yet
  std::string scratch_;  ///< reused for escaped text
};

}  // namespace mdesc::shell
