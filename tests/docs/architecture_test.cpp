// The layering that README's "The code" describes, checked on the sources themselves:
// - the library modules (src/<module>, include/mdesc/<module>) never print or exit: only
//   src/cli does (a library that printed could not be embedded, and one that exited could
//   not report a bad input as exit status 2 with a message naming the place);
// - each module includes only the modules listed before it in MDESC_MODULE_ORDER
//   (src/CMakeLists.txt), so no arrow of the pipeline points back;
// - src/cli stays thin: the pipeline lives in the libraries, the CLI parses options, calls
//   them and prints;
// - the libraries report a failure one way (diag/expected.hpp): problems at a place in an
//   input go into a diag::DiagnosticEngine, and a failure that ends a call is the
//   diag::Diagnostic of its diag::Expected / diag::Status result, never an error string passed
//   by reference, an error member of a result, or a string whose emptiness means success.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "support/files.hpp"
#include "support/paths.hpp"

namespace mdesc::testing {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> module_order() {
  const std::string cmake = read_text(source_dir() / "src" / "CMakeLists.txt").value_or("");
  std::smatch m;
  static const std::regex order_re(R"(set\(MDESC_MODULE_ORDER([^)]*)\))");
  if (!std::regex_search(cmake, m, order_re)) return {};
  std::istringstream words(m[1].str());
  std::vector<std::string> order;
  for (std::string w; words >> w;) order.push_back(w);
  return order;
}

std::vector<fs::path> cpp_files_under(const fs::path& dir) {
  std::vector<fs::path> files;
  if (!fs::is_directory(dir)) return files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string ext = e.path().extension().string();
    if (e.is_regular_file() && (ext == ".cpp" || ext == ".hpp" || ext == ".h")) {
      files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// `text` with its comments and string literals blanked (lines kept), so that an example in a
/// comment or a message that says "exit" does not count as code.
std::string code_only(const std::string& text) {
  std::string out = text;
  enum class In { kCode, kLine, kBlock, kString, kChar } in = In::kCode;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const char c = out[i];
    const char next = i + 1 < out.size() ? out[i + 1] : '\0';
    switch (in) {
      case In::kCode:
        if (c == '/' && (next == '/' || next == '*')) {
          in = next == '/' ? In::kLine : In::kBlock;
          out[i] = out[i + 1] = ' ';
          ++i;
        } else if (c == 'R' && next == '"') {
          // A raw string: blank up to its closing )delimiter".
          const std::size_t open = out.find('(', i + 2);
          if (open == std::string::npos) break;
          const std::string close = ")" + out.substr(i + 2, open - i - 2) + "\"";
          const std::size_t end = out.find(close, open);
          const std::size_t stop = end == std::string::npos ? out.size() : end + close.size();
          for (std::size_t k = i; k < stop; ++k)
            if (out[k] != '\n') out[k] = ' ';
          i = stop - 1;
          continue;
        } else if (c == '"' || c == '\'') {
          in = c == '"' ? In::kString : In::kChar;
          out[i] = ' ';
        }
        continue;
      case In::kLine:
        if (c == '\n') {
          in = In::kCode;
          continue;
        }
        break;
      case In::kBlock:
        if (c == '*' && next == '/') {
          out[i] = out[i + 1] = ' ';
          ++i;
          in = In::kCode;
          continue;
        }
        break;
      case In::kString:
      case In::kChar:
        if (c == '\\') {
          out[i] = ' ';
          if (i + 1 < out.size() && out[i + 1] != '\n') out[++i] = ' ';
          continue;
        }
        if ((in == In::kString && c == '"') || (in == In::kChar && c == '\'')) {
          out[i] = ' ';
          in = In::kCode;
          continue;
        }
        break;
    }
    if (out[i] != '\n') out[i] = ' ';
  }
  return out;
}

std::size_t line_of(const std::string& text, std::size_t offset) {
  return 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + offset, '\n'));
}

TEST(Architecture, CodeOnlyBlanksCommentsAndStrings) {
  // Lengths and line breaks kept; what is not code becomes spaces.
  EXPECT_EQ(code_only("a // std::cout\nb"), "a" + std::string(13, ' ') + "\nb");
  EXPECT_EQ(code_only("f(\"exit(1)\");"), "f(" + std::string(9, ' ') + ");");
  EXPECT_EQ(code_only("f(\"a\\\"exit\");"), "f(" + std::string(9, ' ') + ");");
  EXPECT_EQ(code_only("x /* abort() */ y"), "x" + std::string(15, ' ') + "y");
  EXPECT_EQ(code_only("s = R\"(exit(0))\"; t"), "s = " + std::string(12, ' ') + "; t");
  EXPECT_EQ(code_only("c = '\"'; exit(2);"), "c =" + std::string(4, ' ') + "; exit(2);");
}

/// A match of a pattern in a library's code: "src/eval/report.cpp:19" and the matched text.
struct Match {
  std::string where;
  std::string text;
};

/// Every match of `pattern` in the code of the library modules (src/<module> and
/// include/mdesc/<module>, every module of MDESC_MODULE_ORDER), comments and strings blanked.
/// `files` counts the files read.
std::vector<Match> library_matches(const std::regex& pattern, std::size_t& files) {
  std::vector<Match> matches;
  for (const std::string& module : module_order()) {
    for (const fs::path& root :
         {source_dir() / "src" / module, source_dir() / "include" / "mdesc" / module}) {
      for (const fs::path& file : cpp_files_under(root)) {
        ++files;
        const std::string code = code_only(read_text(file).value_or(""));
        for (std::sregex_iterator it(code.begin(), code.end(), pattern), end; it != end; ++it)
          matches.push_back(
              {fs::relative(file, source_dir()).string() + ":" +
                   std::to_string(line_of(code, static_cast<std::size_t>(it->position()))),
               it->str()});
      }
    }
  }
  return matches;
}

TEST(Architecture, OnlyTheCliPrintsOrExits) {
  ASSERT_GT(module_order().size(), 5u) << "MDESC_MODULE_ORDER not found in src/CMakeLists.txt";
  // Writing to the process's standard streams, and ending the process.
  static const std::regex forbidden(
      R"((std::(cout|cerr|clog|printf|puts|exit|quick_exit|abort)\b)|(\bfmt::print\s*\()|)"
      R"((\b(printf|puts|perror|exit|_Exit|abort)\s*\()|(\bstd(out|err)\b))");
  std::size_t files = 0;
  for (const Match& m : library_matches(forbidden, files))
    ADD_FAILURE() << m.where << ": the library writes to a standard stream or ends the process ('"
                  << m.text << "'): return the result and let src/cli print it";
  EXPECT_GT(files, 100u);
}

/// The error styles other than diag::Expected / diag::Status and the diagnostic engine: an
/// error string filled in through a reference or pointer, an error text kept in a struct or
/// class, and an error text handed back as the result.
const std::vector<std::pair<std::regex, std::string>>& other_error_styles() {
  static const std::vector<std::pair<std::regex, std::string>> styles = {
      {std::regex(R"(std::string\s*[&*]\s*(error|err|errors|failure|why|problem)\b)"),
       "an error string passed by reference"},
      {std::regex(R"(std::string\s+(error|error_|errors|errors_|failure|failure_)\s*[;={])"),
       "an error string kept as a member or variable"},
      {std::regex(
           R"((std::optional<std::string>|std::string)\s+(check|validate|update|verify|open|write|close(?!st)|connect|apply)\w*\s*\()"),
       "an error string returned (empty or nullopt for success)"},
  };
  return styles;
}

TEST(Architecture, TheOtherErrorStylesAreRecognised) {
  auto style_of = [](const std::string& code) -> std::string {
    for (const auto& [style, what] : other_error_styles())
      if (std::regex_search(code, style)) return what;
    return "none";
  };
  EXPECT_EQ(style_of("bool parse_axis(const std::string& text, std::string& error);"),
            "an error string passed by reference");
  EXPECT_EQ(style_of("struct Simulation { std::string error; };"),
            "an error string kept as a member or variable");
  EXPECT_EQ(style_of("std::optional<std::string> update_attribute(std::string_view o);"),
            "an error string returned (empty or nullopt for success)");
  EXPECT_EQ(style_of("std::string open();"),
            "an error string returned (empty or nullopt for success)");
  EXPECT_EQ(style_of("diag::Status open(); diag::Expected<Report> read_report(std::istream& in);"),
            "none");
  EXPECT_EQ(style_of("std::optional<std::string> closest_match(std::string_view word);"), "none");
}

TEST(Architecture, TheLibrariesReportFailuresOneWay) {
  ASSERT_GT(module_order().size(), 5u) << "MDESC_MODULE_ORDER not found in src/CMakeLists.txt";
  std::size_t files = 0;
  for (const auto& [style, what] : other_error_styles()) {
    files = 0;
    for (const Match& m : library_matches(style, files))
      ADD_FAILURE() << m.where << ": " << what << " ('" << m.text
                    << "'): return diag::Expected or diag::Status (diag/expected.hpp)";
  }
  EXPECT_GT(files, 100u);
}

/// The lines of `code` that carry logic, trimmed: without blank lines, lone braces and
/// preprocessor lines, each with the number of the line it stands on.
std::vector<std::pair<std::string, std::size_t>> logic_lines(const std::string& code) {
  std::vector<std::pair<std::string, std::size_t>> lines;
  std::istringstream in(code);
  std::size_t number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    const auto b = line.find_first_not_of(" \t"), e = line.find_last_not_of(" \t");
    if (b == std::string::npos) continue;
    line = line.substr(b, e - b + 1);
    if (line[0] == '#' || line.find_first_not_of("{}();,") == std::string::npos) continue;
    lines.emplace_back(line, number);
  }
  return lines;
}

TEST(Architecture, NoSixLinesOfLogicAreWrittenTwice) {
  // Runs of six logic lines that read the same (comments and strings blanked) in two places
  // of src/ or include/: one of them should call the other.
  constexpr std::size_t kRun = 6;
  struct Seen {
    std::string file;
    std::size_t first = 0, last = 0;  // the lines the run spans
  };
  std::map<std::string, Seen> first_seen;  // the run's text -> where it stood first
  std::size_t files = 0, repeats = 0;
  for (const fs::path& root : {source_dir() / "src", source_dir() / "include"}) {
    for (const fs::path& file : cpp_files_under(root)) {
      ++files;
      const auto lines = logic_lines(code_only(read_text(file).value_or("")));
      const std::string name = fs::relative(file, source_dir()).string();
      std::size_t skip_until = 0;  // a repeat longer than a run is reported once
      for (std::size_t i = 0; i + kRun <= lines.size(); ++i) {
        std::string run;
        for (std::size_t k = i; k < i + kRun; ++k) run += lines[k].first + "\n";
        const Seen seen{name, lines[i].second, lines[i + kRun - 1].second};
        auto [it, fresh] = first_seen.emplace(run, seen);
        // A pattern that repeats right after itself (the cases of a switch whose strings are
        // blanked) is one table, not two places.
        const Seen& was = it->second;
        const bool overlaps = was.file == name && seen.first <= 2 * was.last - was.first + 1;
        if (fresh || overlaps || i < skip_until) continue;
        ++repeats;
        skip_until = i + kRun;
        ADD_FAILURE() << name << ":" << seen.first << " repeats the " << kRun << " lines at "
                      << it->second.file << ":" << it->second.first << ":\n"
                      << run;
      }
    }
  }
  EXPECT_GT(files, 200u);
  EXPECT_EQ(repeats, 0u);
}

TEST(Architecture, EachModuleIncludesOnlyTheModulesBeforeIt) {
  const std::vector<std::string> order = module_order();
  ASSERT_GT(order.size(), 5u);
  std::map<std::string, std::size_t> rank;
  for (std::size_t k = 0; k < order.size(); ++k) rank[order[k]] = k;
  static const std::regex include_re(R"re(#include\s+"mdesc/([a-z_]+)/)re");
  for (const std::string& module : order) {
    for (const fs::path& root :
         {source_dir() / "src" / module, source_dir() / "include" / "mdesc" / module}) {
      for (const fs::path& file : cpp_files_under(root)) {
        const std::string text = read_text(file).value_or("");
        for (std::sregex_iterator it(text.begin(), text.end(), include_re), end; it != end; ++it) {
          const std::string used = (*it)[1].str();
          const auto r = rank.find(used);
          if (r == rank.end()) {
            ADD_FAILURE() << fs::relative(file, source_dir()).string() << " includes mdesc/" << used
                          << "/, which is not a module of MDESC_MODULE_ORDER";
          } else if (r->second > rank[module]) {
            ADD_FAILURE() << fs::relative(file, source_dir()).string() << ":"
                          << line_of(text, static_cast<std::size_t>(it->position())) << ": "
                          << module << " includes " << used
                          << ", a later stage of the pipeline (the arrow points back)";
          }
        }
      }
    }
  }
}

/// The most lines src/cli may hold (its .cpp and .hpp files): the option parsing, the calls
/// and the printing of the subcommands.
constexpr std::size_t kMaxCliLines = 2400;

TEST(Architecture, TheCliIsThin) {
  std::size_t lines = 0;
  std::ostringstream per_file;
  for (const fs::path& file : cpp_files_under(source_dir() / "src" / "cli")) {
    const std::string text = read_text(file).value_or("");
    const auto n = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
    lines += n;
    per_file << "  " << n << " " << file.filename().string() << "\n";
  }
  EXPECT_LE(lines, kMaxCliLines) << "src/cli holds " << lines
                                 << " lines: move the logic into the libraries\n"
                                 << per_file.str();
}

/// The most lines a run_<cmd> may span: a recipe of calls into the libraries.
constexpr std::size_t kMaxRunLines = 60;

TEST(Architecture, EachRunFunctionIsARecipe) {
  std::size_t seen = 0;
  for (const fs::path& file : cpp_files_under(source_dir() / "src" / "cli")) {
    if (file.extension() != ".cpp") continue;
    std::istringstream in(read_text(file).value_or(""));
    std::string line, name;
    std::size_t number = 0, start = 0;
    while (std::getline(in, line)) {
      ++number;
      if (line.rfind("int run_", 0) == 0) {
        start = number;
        name = line.substr(4, line.find('(') - 4);
      } else if (start != 0 && line == "}") {
        ++seen;
        EXPECT_LE(number - start + 1, kMaxRunLines)
            << fs::relative(file, source_dir()).string() << ":" << start << ": " << name
            << " spans " << number - start + 1 << " lines: move its steps into the libraries";
        start = 0;
      }
    }
  }
  EXPECT_GT(seen, 5u) << "no run_<cmd> found in src/cli";
}

}  // namespace
}  // namespace mdesc::testing
