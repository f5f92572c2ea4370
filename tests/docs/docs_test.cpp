// Docs that cannot drift: the man pages and completion scripts are checked against the CLI
// definition (make_app) and the diagnostics table, so adding a subcommand, an option, an
// enum value or a diagnostic code without documenting it fails here.
//
//   completions/mdesc.bash, _mdesc, mdesc.fish   generated (`mdesc __complete SHELL`),
//                                                compared exactly
//   man/mdesc.1                                  lists every subcommand and root option
//   man/mdesc-NAME.1                             one per subcommand (except help): every
//                                                option, positional and value appears
//   man/mdesc-lint.1 DIAGNOSTICS                 generated from diagnostics.def
//
// MDESC_UPDATE_GOLDEN=1 rewrites the generated parts (completions, the diagnostics table);
// prose has to be written by hand.

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "commands.hpp"
#include "completion.hpp"
#include "mdesc/diag/diagnostic.hpp"
#include "support/diff.hpp"
#include "support/files.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace mdesc::testing {
namespace {

namespace fs = std::filesystem;
using shell::CliCommand;
using shell::CliModel;
using shell::CliOption;

/// The model of the real command line.
const CliModel& model() {
  static const CliModel m = [] {
    static std::ostringstream out, err;
    static cli::RunState state{cli::Io{out, err}};
    auto app = cli::make_app(state);
    return cli::describe_cli(*app);
  }();
  return m;
}

/// Footers (examples) are not in the model; read them from the app itself.
std::string footer_of(const std::string& command) {
  std::ostringstream out, err;
  cli::RunState state{cli::Io{out, err}};
  auto app = cli::make_app(state);
  return app->get_subcommand(command)->get_footer();
}

/// Man page text with roff font escapes removed and "\-" as "-", for searching.
std::string plain_roff(std::string text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\\' && i + 1 < text.size()) {
      char next = text[i + 1];
      if (next == '-' || next == 'e') {
        out += next == '-' ? '-' : '\\';
        ++i;
        continue;
      }
      if (next == 'f' && i + 2 < text.size()) {  // \fB \fI \fR \fP
        i += 2;
        continue;
      }
      if (next == '&') {
        ++i;
        continue;
      }
    }
    out += text[i];
  }
  return out;
}

/// Whether `word` occurs in `text` delimited by characters that cannot be part of it.
bool has_word(const std::string& text, const std::string& word) {
  auto is_part = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_';
  };
  for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) {
    bool left = at == 0 || !is_part(text[at - 1]);
    bool right = at + word.size() >= text.size() || !is_part(text[at + word.size()]);
    if (left && right) return true;
  }
  return false;
}

/// Everything a page or script must mention for one command.
std::vector<std::string> must_mention(const CliCommand& c) {
  std::vector<std::string> words;
  for (const CliOption& o : c.options) {
    if (o.positional.empty()) {
      words.insert(words.end(), o.names.begin(), o.names.end());
    } else {
      words.push_back(o.positional);
    }
    words.insert(words.end(), o.choices.begin(), o.choices.end());
  }
  return words;
}

// ---- completions ----------------------------------------------------------------------

struct ShellFile {
  shell::Shell shell;
  const char* path;
  const char* name;
};
constexpr ShellFile kShells[] = {{shell::Shell::kBash, "completions/mdesc.bash", "bash"},
                                 {shell::Shell::kZsh, "completions/_mdesc", "zsh"},
                                 {shell::Shell::kFish, "completions/mdesc.fish", "fish"}};

TEST(DocsCompletions, AreGeneratedFromTheCliDefinition) {
  for (const ShellFile& s : kShells) {
    std::string generated = shell::completion_script(model(), s.shell);
    fs::path path = source_dir() / s.path;
    if (update_golden()) {
      write_text(path, generated);
      continue;
    }
    std::string diff = line_diff(read_text(path).value_or(""), generated);
    EXPECT_TRUE(diff.empty())
        << s.path << " is out of date with the CLI definition; run\n"
        << "  MDESC_UPDATE_GOLDEN=1 build/bin/mdesc_tests --gtest_filter='Docs*'\n"
        << diff;
  }
}

TEST(DocsCompletions, MentionEverySubcommandOptionAndValue) {
  for (const ShellFile& s : kShells) {
    std::string script = read_text(source_dir() / s.path).value_or("");
    for (const CliCommand& c : model().commands) {
      EXPECT_TRUE(has_word(script, c.name)) << s.path << " lacks the subcommand " << c.name;
      for (const CliOption& o : c.options) {
        for (const std::string& n : o.names) {
          // fish spells options as "-l name" / "-s X".
          std::string spelled = s.shell == shell::Shell::kFish
                                    ? (n.size() == 2 ? "-s " + n.substr(1) : "-l " + n.substr(2))
                                    : n;
          EXPECT_TRUE(has_word(script, spelled)) << s.path << " lacks " << c.name << " " << n;
        }
        for (const std::string& v : o.choices)
          EXPECT_TRUE(has_word(script, v))
              << s.path << " lacks the value " << v << " of " << c.name;
        for (const std::string& e : o.extensions) {
          if (e == "*") continue;
          EXPECT_NE(script.find(e), std::string::npos) << s.path << " lacks ." << e;
        }
      }
    }
  }
}

/// Runs the bash completion function on `words` (the last one is being completed) in `cwd`.
std::vector<std::string> bash_complete(const std::vector<std::string>& words, const fs::path& cwd) {
  std::vector<std::string> argv{
      "/bin/bash", "--norc", "-c",
      "source \"$0\"; COMP_WORDS=(\"$@\"); COMP_CWORD=$(($# - 1)); _mdesc; "
      "printf '%s\\n' \"${COMPREPLY[@]}\" | sort",
      (source_dir() / "completions/mdesc.bash").string()};
  argv.insert(argv.end(), words.begin(), words.end());
  ProcessOptions o;
  o.cwd = cwd;
  ProcessResult r = run_process(argv, o);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> lines;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  return lines;
}

class DocsCompletionRuns : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mdesc-complete-" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "sub");
    for (const char* f : {"a.pddl", "b.json", "c.txt", "d.ndjson"}) write_text(dir_ / f, "");
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

using Words = std::vector<std::string>;

TEST_F(DocsCompletionRuns, BashCompletesSubcommandsValuesAndFileKinds) {
  Words top = bash_complete({"mdesc", ""}, dir_);
  for (const CliCommand& c : model().commands)
    EXPECT_NE(std::find(top.begin(), top.end(), c.name), top.end()) << c.name;
  EXPECT_EQ(bash_complete({"mdesc", "lint", "--format", ""}, dir_),
            (Words{"json", "sarif", "text"}));
  EXPECT_EQ(bash_complete({"mdesc", "lint", "--col"}, dir_), (Words{"--color"}));
  // The domain is a .pddl file; after it, problems (.pddl), worlds (.json) and traces.
  EXPECT_EQ(bash_complete({"mdesc", "lint", ""}, dir_), (Words{"a.pddl", "sub"}));
  EXPECT_EQ(bash_complete({"mdesc", "lint", "-W", "no-x", "a.pddl", ""}, dir_),
            (Words{"a.pddl", "b.json", "d.ndjson", "sub"}));
  EXPECT_EQ(bash_complete({"mdesc", "lint", "--world", ""}, dir_),
            (Words{"a.pddl", "b.json", "sub"}));
  Words help = bash_complete({"mdesc", "help", "l"}, dir_);
  EXPECT_EQ(help, (Words{"lint", "live", "lsp"}));
  EXPECT_EQ(bash_complete({"mdesc", "help", "lin"}, dir_), (Words{"lint"}));
}

TEST_F(DocsCompletionRuns, FishCompletesValuesAndFileKinds) {
  if (!fs::exists("/usr/bin/fish")) GTEST_SKIP() << "fish is not installed";
  auto complete = [&](const std::string& line) {
    ProcessOptions o;
    o.cwd = dir_;
    ProcessResult r = run_process({"/usr/bin/fish", "--no-config", "-c",
                                   "source " + (source_dir() / "completions/mdesc.fish").string() +
                                       "; complete -C'" + line + "'"},
                                  o);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    Words names;
    std::istringstream in(r.out);
    for (std::string l; std::getline(in, l);) names.push_back(l.substr(0, l.find('\t')));
    std::sort(names.begin(), names.end());
    return names;
  };
  EXPECT_EQ(complete("mdesc lint --format "), (Words{"json", "sarif", "text"}));
  EXPECT_EQ(complete("mdesc lint "), (Words{"a.pddl", "b.json", "d.ndjson", "sub/"}));
  Words top = complete("mdesc ");
  for (const CliCommand& c : model().commands)
    EXPECT_NE(std::find(top.begin(), top.end(), c.name), top.end()) << c.name;
}

TEST(DocsCompletions, ZshScriptParses) {
  if (!fs::exists("/usr/bin/zsh")) GTEST_SKIP() << "zsh is not installed";
  ProcessResult r =
      run_process({"/usr/bin/zsh", "-n", (source_dir() / "completions/_mdesc").string()}, {});
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

// ---- man pages ------------------------------------------------------------------------

TEST(DocsManPages, OverviewListsEverySubcommandAndRootOption) {
  auto page = read_text(source_dir() / "man/mdesc.1");
  ASSERT_TRUE(page) << "man/mdesc.1 is missing";
  std::string text = plain_roff(*page);
  for (const CliCommand& c : model().commands) {
    EXPECT_NE(text.find(".B " + c.name + "\n"), std::string::npos)
        << "man/mdesc.1 does not list the subcommand " << c.name << " (as '.B " << c.name
        << "' under SUBCOMMANDS)";
  }
  for (const CliOption& o : model().root_options)
    for (const std::string& n : o.names)
      EXPECT_TRUE(has_word(text, n)) << "man/mdesc.1 lacks " << n;
}

TEST(DocsManPages, EverySubcommandHasAPageNamingEachOptionAndValue) {
  for (const CliCommand& c : model().commands) {
    if (c.name == "help") continue;  // documented in mdesc(1)
    fs::path path = source_dir() / "man" / ("mdesc-" + c.name + ".1");
    auto page = read_text(path);
    if (!page) {
      ADD_FAILURE() << "the subcommand " << c.name << " has no man page man/mdesc-" << c.name
                    << ".1";
      continue;
    }
    std::string text = plain_roff(*page);
    for (const std::string& w : must_mention(c))
      EXPECT_TRUE(has_word(text, w)) << "man/mdesc-" << c.name << ".1 does not mention " << w;
    EXPECT_TRUE(has_word(text, "mdesc(1)") || text.find(".BR mdesc (1)") != std::string::npos)
        << "man/mdesc-" << c.name << ".1 lacks SEE ALSO mdesc(1)";
    std::string overview = plain_roff(read_text(source_dir() / "man/mdesc.1").value_or(""));
    EXPECT_NE(overview.find("mdesc-" + c.name + " (1)"), std::string::npos)
        << "man/mdesc.1 does not refer to mdesc-" << c.name << "(1)";
  }
}

TEST(DocsManPages, EverySubcommandHelpHasAnExample) {
  for (const CliCommand& c : model().commands) {
    if (c.name == "help") continue;
    EXPECT_NE(footer_of(c.name).find("mdesc " + c.name), std::string::npos)
        << "'mdesc " << c.name << " --help' has no example in its footer";
  }
}

TEST(DocsManPages, RenderWithoutGroffWarnings) {
  if (!fs::exists("/usr/bin/groff")) GTEST_SKIP() << "groff is not installed";
  for (const auto& e : fs::directory_iterator(source_dir() / "man")) {
    const std::string ext = e.path().extension().string();
    if (ext.size() != 2 || !std::isdigit(static_cast<unsigned char>(ext[1]))) continue;  // .1 .7
    ProcessResult r =
        run_process({"/usr/bin/groff", "-man", "-Tutf8", "-ww", "-z", e.path().string()}, {});
    EXPECT_EQ(r.exit_code, 0) << e.path();
    EXPECT_EQ(r.err, "") << e.path() << " has roff warnings";
  }
}

/// roff for one line of text: escapes, and a leading '.' or '\'' made literal.
std::string roff_text(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == '\\') {
      out += "\\e";
    } else if (c == '-') {
      out += "\\-";
    } else {
      out += c;
    }
  }
  if (!out.empty() && (out[0] == '.' || out[0] == '\'')) out.insert(0, "\\&");
  return out;
}

/// The DIAGNOSTICS table: one .TP entry per kind, grouped as diagnostics.def orders them.
std::string diagnostics_table() {
  std::string out;
  std::string_view group;
  for (const diag::DiagInfo& d : diag::all_diagnostics()) {
    if (d.group != group) {
      group = d.group;
      out += ".SS " + roff_text(group) + "\n";
    }
    out += ".TP\n.BR " + diag::code_string(d.id) + " \" " + roff_text(diag::flag_name(d.id)) +
           " (" + std::string(diag::severity_name(d.default_severity)) + ")\"\n" +
           roff_text(d.summary) + "\n";
  }
  return out;
}

constexpr std::string_view kBeginTable = ".\\\" BEGIN GENERATED DIAGNOSTICS";
constexpr std::string_view kEndTable = ".\\\" END GENERATED DIAGNOSTICS";

TEST(DocsManPages, LintPageListsEveryDiagnosticCode) {
  fs::path path = source_dir() / "man/mdesc-lint.1";
  std::string page = read_text(path).value_or("");
  std::size_t begin = page.find(kBeginTable), end = page.find(kEndTable);
  ASSERT_TRUE(begin != std::string::npos && end != std::string::npos && begin < end)
      << "man/mdesc-lint.1 lacks the generated DIAGNOSTICS markers";
  begin = page.find('\n', begin) + 1;
  std::string table = diagnostics_table();
  if (update_golden()) {
    page.replace(begin, end - begin, table);
    write_text(path, page);
    return;
  }
  std::string current = page.substr(begin, end - begin);
  std::string text = plain_roff(current);
  for (const diag::DiagInfo& d : diag::all_diagnostics()) {
    EXPECT_TRUE(has_word(text, diag::code_string(d.id)))
        << "man/mdesc-lint.1 does not document " << diag::code_string(d.id) << " (" << d.name
        << ")";
  }
  std::string diff = line_diff(current, table);
  EXPECT_TRUE(diff.empty())
      << "the DIAGNOSTICS table of man/mdesc-lint.1 is out of date; run\n"
      << "  MDESC_UPDATE_GOLDEN=1 build/bin/mdesc_tests --gtest_filter='Docs*'\n"
      << diff;
}

}  // namespace
}  // namespace mdesc::testing
