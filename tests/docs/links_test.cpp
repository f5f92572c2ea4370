// Docs that stand alone: every file that README.md, docs/, the man pages and the editor READMEs
// name by a path in the repository exists in the checkout, and every `*.md` they mention is one
// of the project's own pages. A page that points at a file that only existed elsewhere (a
// contract document, a renamed source file) fails here.
//
// A path is a word that starts with one of the top-level folders (`docs/`, `src/`, `tests/`,
// ...). Placeholders in capitals (`man/mdesc-NAME.1`, `fuzz/corpus/HARNESS/`) are skipped;
// a path with `*` must match at least one file.

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "support/files.hpp"
#include "support/paths.hpp"

namespace mdesc::testing {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> pages() {
  const fs::path root = source_dir();
  std::vector<fs::path> out{root / "README.md"};
  for (const char* dir : {"docs", "man"})
    for (const auto& e : fs::directory_iterator(root / dir))
      if (e.is_regular_file()) out.push_back(e.path());
  for (const auto& e : fs::recursive_directory_iterator(root / "editors"))
    if (e.path().filename() == "README.md" &&
        e.path().string().find("node_modules") == std::string::npos)
      out.push_back(e.path());
  return out;
}

/// The text as a reader sees it: roff escapes for '-' and font changes removed.
std::string readable(std::string text) {
  for (const std::string from : {"\\-", "\\fB", "\\fR", "\\fI", "\\fP", "\\&"}) {
    const std::string to = from == "\\-" ? "-" : "";
    for (std::size_t at = 0; (at = text.find(from, at)) != std::string::npos; at += to.size())
      text.replace(at, from.size(), to);
  }
  return text;
}

/// Whether `pattern` (a path with '*' in its last parts) matches a file under the root.
bool glob_matches(const fs::path& root, const std::string& pattern) {
  std::string re;
  for (char c : pattern)
    re += c == '*' ? std::string("[^/]*") : c == '.' ? std::string("\\.") : std::string(1, c);
  const std::regex r(re + "/?");
  const std::string top = pattern.substr(0, pattern.find('/'));
  for (const auto& e : fs::recursive_directory_iterator(root / top)) {
    if (std::regex_match(fs::relative(e.path(), root).generic_string(), r)) return true;
  }
  return false;
}

TEST(DocsLinks, EveryPathNamedInTheDocsExists) {
  const fs::path root = source_dir();
  const std::regex path_re(
      R"((?:^|[^\w/.~-])((?:docs|src|include|tests|examples|domains|man|bench|scripts|fuzz|completions|editors|schemas|cmake)/[A-Za-z0-9_./*-]*[A-Za-z0-9_*/]))");
  const std::regex caps(R"([A-Z]{3,})");
  std::size_t checked = 0;
  std::vector<std::string> missing;
  for (const fs::path& page : pages()) {
    const std::string text = readable(read_text(page).value_or(""));
    for (auto it = std::sregex_iterator(text.begin(), text.end(), path_re);
         it != std::sregex_iterator(); ++it) {
      std::string p = (*it)[1];
      while (!p.empty() && p.back() == '.') p.pop_back();
      std::string without_readme = p;
      for (std::size_t at; (at = without_readme.find("README")) != std::string::npos;)
        without_readme.erase(at, 6);
      if (std::regex_search(without_readme, caps)) continue;  // a placeholder
      ++checked;
      const bool ok =
          p.find('*') != std::string::npos ? glob_matches(root, p) : fs::exists(root / p);
      if (!ok) missing.push_back(fs::relative(page, root).string() + ": " + p);
    }
  }
  EXPECT_GT(checked, 50u) << "the pattern finds the paths the pages name";
  for (const auto& m : missing) ADD_FAILURE() << m << " does not exist in the checkout";
}

TEST(DocsLinks, EveryMarkdownPageNamedIsOneOfOurs) {
  const fs::path root = source_dir();
  std::set<std::string> ours{"README.md"};
  for (const auto& e : fs::directory_iterator(root / "docs"))
    ours.insert(e.path().filename().string());
  for (const auto& e : fs::recursive_directory_iterator(root / "editors"))
    if (e.path().extension() == ".md" &&
        e.path().string().find("node_modules") == std::string::npos)
      ours.insert(e.path().filename().string());
  // Any page name, alone or at the end of a path: `formats.md` and `docs/formats.md` alike.
  const std::regex md_re(R"(([A-Za-z0-9_-]+\.md)\b)");
  std::size_t checked = 0;
  for (const fs::path& page : pages()) {
    const std::string text = readable(read_text(page).value_or(""));
    for (auto it = std::sregex_iterator(text.begin(), text.end(), md_re);
         it != std::sregex_iterator(); ++it) {
      ++checked;
      EXPECT_TRUE(ours.count((*it)[1])) << fs::relative(page, root).string() << " names "
                                        << (*it)[1] << ", which is not a page of this repository";
    }
  }
  EXPECT_GT(checked, 10u);
}

}  // namespace
}  // namespace mdesc::testing
