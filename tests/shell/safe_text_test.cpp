// The control-character filter in front of standard output and standard error
// (mdesc/shell/safe_text.hpp): what it escapes, what it keeps, and sequences split between writes.

#include "mdesc/shell/safe_text.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <string>

#include "mdesc/diag/expected.hpp"

namespace mdesc::shell {
namespace {

/// `parts` written one after another through the filter, then a flush.
std::string through_filter(std::initializer_list<std::string> parts) {
  std::ostringstream sink;
  {
    SafeTextBuf buf(sink.rdbuf());
    std::ostream out(&buf);
    for (const auto& p : parts) out << p;
    out.flush();
  }
  return sink.str();
}

TEST(ShellSafeText, PlainTextNewlinesTabsAndUnicodePassUnchanged) {
  const std::string text =
      "pick sponge1 table1 jaco\tp 0.93\nsp\xc3\xa9"
      "cial \xe2\x9c\x93 \xf0\x9f\x98\x80\n";
  EXPECT_EQ(through_filter({text}), text);
  EXPECT_EQ(escape_unsafe(text), text);
}

TEST(ShellSafeText, ControlsBecomeJsonEscapes) {
  EXPECT_EQ(escape_unsafe("a\x1b[31mb"), "a\\u001b[31mb");
  EXPECT_EQ(escape_unsafe("\r\b\f\x07\x7f"), "\\r\\b\\f\\u0007\\u007f");
  EXPECT_EQ(escape_unsafe("x\xc2\x9b"
                          "2J"),
            "x\\u009b2J");  // C1 CSI in UTF-8
  EXPECT_EQ(escape_unsafe("\xe2\x80\xae"
                          "abc"),
            "\\u202eabc");                              // right-to-left override
  EXPECT_EQ(escape_unsafe("\xef\xbb\xbf"), "\\ufeff");  // byte-order mark
  EXPECT_EQ(escape_unsafe("a\x9b"
                          "b\xff"),
            "a\\x9bb\\xff");                           // not UTF-8
  EXPECT_EQ(escape_unsafe("\xe2\x82"), "\\xe2\\x82");  // cut off at the end
}

TEST(ShellSafeText, AFailureHasItsMessageAndNotesEscapedAndKeepsItsCode) {
  diag::Diagnostic d = diag::failure(diag::DiagId::BadOptionValue, "--action 'pick a\x1b[2J'");
  d.note("b\x9b c");
  const diag::Diagnostic shown = escape_unsafe(d);
  EXPECT_EQ(shown.id, diag::DiagId::BadOptionValue);
  EXPECT_EQ(shown.message, "--action 'pick a\\u001b[2J'");
  ASSERT_EQ(shown.notes.size(), 1u);
  EXPECT_EQ(shown.notes[0].message, "b\\x9b c");  // a byte that is not UTF-8
}

TEST(ShellSafeText, EscapedJsonStaysTheSameJsonValue) {
  // NDJSON lines keep their meaning: the escapes are JSON's own.
  const std::string value = std::string("obj\x1b\r\xc2\x85") + "\xe2\x80\xae" + "end";
  const std::string line = nlohmann::json{{"action", value}}.dump() + "\n";
  const std::string filtered = through_filter({line});
  EXPECT_EQ(filtered.find('\x1b'), std::string::npos);
  EXPECT_EQ(filtered.find("\xc2\x85"), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(filtered).at("action").get<std::string>(), value);
}

TEST(ShellSafeText, ASequenceSplitBetweenWritesIsJudgedWhole) {
  EXPECT_EQ(through_filter({"a\xc2",
                            "\x9b"
                            "b"}),
            "a\\u009bb");
  EXPECT_EQ(through_filter({"\xe2", "\x80",
                            "\xae"
                            "z"}),
            "\\u202ez");
  EXPECT_EQ(through_filter({"caf\xc3", "\xa9"}), "caf\xc3\xa9");
  // One character at a time, as operator<<(char) writes.
  std::ostringstream sink;
  {
    SafeTextBuf buf(sink.rdbuf());
    std::ostream out(&buf);
    for (char c : std::string("x\x1b"
                              "y\xc2\x9c"))
      out << c;
  }
  EXPECT_EQ(sink.str(), "x\\u001by\\u009c");
  // A start that is never finished is written as bytes when the stream is flushed.
  EXPECT_EQ(through_filter({"end\xe2\x80"}), "end\\xe2\\x80");
  EXPECT_EQ(through_filter({"\xe2\x80", "x"}), "\\xe2\\x80x");
}

}  // namespace
}  // namespace mdesc::shell
