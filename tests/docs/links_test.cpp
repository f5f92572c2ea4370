// Docs that stand alone: every file that README.md, docs/, the man pages and the editor READMEs
// name by a path in the repository exists in the checkout, and every `*.md` they mention is one
// of the project's own pages. A page that points at a file that only existed elsewhere (a
// contract document, a renamed source file) fails here.
//
// A path is a word that starts with one of the top-level folders (`docs/`, `src/`, `tests/`,
// ...). Placeholders in capitals (`man/mdesc-NAME.1`, `fuzz/corpus/HARNESS/`) are skipped;
// a path with `*` must match at least one file.
//
// The code's comments are held to the same rule: every `NAME.md`, `docs/...` and `man/...` named
// in src/, include/, tests/, bench/, fuzz/, scripts/ and cmake/ exists. And docs/language.md
// has a row for every code of the diagnostics table, with its severity.

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "mdesc/diag/diagnostic.hpp"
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
  // Any page name, alone or at the end of a path: a bare `NAME.md` and `docs/NAME.md` alike.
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

/// Every text file of the project's code, scripts and pages: what a reader of the checkout
/// meets. Left out: fuzz/corpus (inputs, not prose), node_modules, binary files.
std::vector<fs::path> code_and_pages() {
  const fs::path root = source_dir();
  std::vector<fs::path> out{root / "README.md", root / "CMakeLists.txt"};
  for (const char* dir :
       {"src", "include", "tests", "bench", "fuzz", "scripts", "cmake", "man", "docs"}) {
    for (auto it = fs::recursive_directory_iterator(root / dir);
         it != fs::recursive_directory_iterator(); ++it) {
      const std::string rel = fs::relative(it->path(), root).generic_string();
      if (it->is_directory() && (rel == "fuzz/corpus" || it->path().filename() == "node_modules")) {
        it.disable_recursion_pending();
        continue;
      }
      if (it->is_regular_file()) out.push_back(it->path());
    }
  }
  return out;
}

/// Names that are meant not to exist (a test's bogus input), each with its reason. None at
/// present: placeholders in capitals (`NAME.md`) and fuzz/corpus are skipped already.
const std::map<std::string, std::string>& deliberately_missing() {
  static const std::map<std::string, std::string> names{};
  return names;
}

TEST(DocsLinks, EveryPageNamedInTheCodeExists) {
  const fs::path root = source_dir();
  // A page by name alone, by a path from the root or from the file's folder; `man/...` and
  // `docs/...` paths. `PREFIX-` ending in '-' is code building a name (`"man/mdesc-" + cmd`).
  const std::regex md_re(R"(([A-Za-z0-9_./-]*[A-Za-z0-9_-]\.md)\b)");
  const std::regex path_re(R"((?:^|[^\w/.~-])((?:docs|man)/[A-Za-z0-9_.<>{}$*-]*))");
  std::size_t checked = 0;
  std::vector<std::string> missing;
  auto check = [&](const fs::path& file, std::string name, bool bare_ok_in_dir) {
    while (!name.empty() && name.back() == '.') name.pop_back();
    if (name.empty() || deliberately_missing().count(name)) return;
    // Placeholders: `man/mdesc-<cmd>.1`, `docs/{a,b}.md`, `man/mdesc-NAME.1`, `docs/*.md`.
    if (name.find_first_of("<>{}$*") != std::string::npos || name.back() == '-') return;
    std::string no_readme = name;
    for (std::size_t at; (at = no_readme.find("README")) != std::string::npos;)
      no_readme.erase(at, 6);
    static const std::regex caps("[A-Z]{3,}");
    if (std::regex_search(no_readme, caps)) return;
    ++checked;
    const bool ok =
        fs::exists(root / name) || (bare_ok_in_dir && fs::exists(file.parent_path() / name));
    if (!ok) missing.push_back(fs::relative(file, root).generic_string() + ": " + name);
  };
  for (const fs::path& file : code_and_pages()) {
    const std::optional<std::string> raw = read_text(file);
    if (!raw || raw->find('\0') != std::string::npos) continue;
    const std::string text = readable(*raw);
    for (auto it = std::sregex_iterator(text.begin(), text.end(), md_re);
         it != std::sregex_iterator(); ++it) {
      // A page may name its neighbours by name alone (in docs/); code names them from the root.
      check(file, (*it)[1], true);
    }
    for (auto it = std::sregex_iterator(text.begin(), text.end(), path_re);
         it != std::sregex_iterator(); ++it)
      check(file, (*it)[1], false);
  }
  EXPECT_GT(checked, 100u) << "the patterns find the pages the code names";
  for (const auto& m : missing) ADD_FAILURE() << m << " does not exist in the checkout";
}

TEST(DocsLinks, LanguagePageListsEveryDiagnosticCode) {
  const std::string page = read_text(source_dir() / "docs/language.md").value_or("");
  ASSERT_FALSE(page.empty());
  // Table rows `| MD0001 | error | syntax | ... |`, by code.
  std::map<std::string, std::string> rows;
  std::istringstream lines(page);
  for (std::string line; std::getline(lines, line);) {
    static const std::regex row(R"(^\| (MD[0-9]{4}) \|.*)");
    std::smatch m;
    if (std::regex_match(line, m, row)) rows[m[1]] = line;
  }
  std::set<std::string> codes;
  for (const diag::DiagInfo& d : diag::all_diagnostics()) {
    const std::string code = diag::code_string(d.id);
    codes.insert(code);
    const auto it = rows.find(code);
    if (it == rows.end()) {
      ADD_FAILURE() << "docs/language.md has no row for " << code << " (" << d.name << ")";
      continue;
    }
    const std::string severity = "| " + std::string(diag::severity_name(d.default_severity)) + " |";
    EXPECT_NE(it->second.find(severity), std::string::npos)
        << "docs/language.md: the row of " << code << " does not say " << severity;
  }
  for (const auto& [code, line] : rows)
    EXPECT_TRUE(codes.count(code))
        << "docs/language.md lists " << code << ", which is not in the diagnostics table";
}

}  // namespace
}  // namespace mdesc::testing
