#include "support/diff.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

namespace mdesc::testing {
namespace {

std::vector<std::string_view> split_lines(std::string_view s) {
  std::vector<std::string_view> lines;
  while (!s.empty()) {
    std::size_t nl = s.find('\n');
    if (nl == std::string_view::npos) nl = s.size() - 1;
    lines.push_back(s.substr(0, nl + 1));
    s.remove_prefix(nl + 1);
  }
  return lines;
}

/// A line as printed in the diff: invisible endings made visible.
std::string show(std::string_view line) {
  std::string out;
  bool newline = !line.empty() && line.back() == '\n';
  if (newline) line.remove_suffix(1);
  for (char c : line) out += c == '\r' ? std::string("\\r") : std::string(1, c);
  if (!out.empty() && (out.back() == ' ' || out.back() == '\t')) out += "<trailing space>";
  if (!newline) out += "<no newline at end>";
  return out;
}

}  // namespace

std::string line_diff(std::string_view expected, std::string_view actual) {
  if (expected == actual) return {};
  auto a = split_lines(expected), b = split_lines(actual);
  // Inputs are test outputs (hundreds of lines); past that, a plain dump is clearer anyway.
  if (a.size() * b.size() > 4'000'000) {
    return fmt::format("--- expected ({} lines)\n+++ actual ({} lines)\n(too large to diff)\n",
                       a.size(), b.size());
  }
  // lcs[i][j]: length of the longest common subsequence of a[i..] and b[j..].
  std::vector<std::vector<std::uint32_t>> lcs(a.size() + 1,
                                              std::vector<std::uint32_t>(b.size() + 1, 0));
  for (std::size_t i = a.size(); i-- > 0;)
    for (std::size_t j = b.size(); j-- > 0;)
      lcs[i][j] = a[i] == b[j] ? lcs[i + 1][j + 1] + 1 : std::max(lcs[i + 1][j], lcs[i][j + 1]);
  struct Op {
    char tag;  // ' ', '-', '+'
    std::string_view line;
    std::size_t a_line;
  };
  std::vector<Op> ops;
  std::size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    if (i < a.size() && j < b.size() && a[i] == b[j]) {
      ops.push_back({' ', a[i], i}), ++i, ++j;
    } else if (i < a.size() && (j == b.size() || lcs[i + 1][j] >= lcs[i][j + 1])) {
      ops.push_back({'-', a[i], i}), ++i;  // deletions first, as diff -u prints them
    } else {
      ops.push_back({'+', b[j], i}), ++j;
    }
  }
  constexpr std::size_t kContext = 3;
  std::string out = "--- expected\n+++ actual\n";
  std::size_t last_printed = 0;
  bool printed_any = false;
  for (std::size_t k = 0; k < ops.size(); ++k) {
    bool near_change = false;
    for (std::size_t m = k >= kContext ? k - kContext : 0;
         m < std::min(ops.size(), k + kContext + 1); ++m)
      near_change = near_change || ops[m].tag != ' ';
    if (!near_change) continue;
    if (!printed_any || k > last_printed + 1)
      out += fmt::format("@@ expected line {} @@\n", ops[k].a_line + 1);
    out += fmt::format("{}{}\n", ops[k].tag, show(ops[k].line));
    last_printed = k;
    printed_any = true;
  }
  return out;
}

}  // namespace mdesc::testing
