// The completion scripts from a command line given as plain data (mdesc/shell/completion.hpp),
// without the CLI: values, subcommand names and file kinds are completed where they belong,
// and descriptions are quoted for each shell. (tests/docs compares the scripts of the real
// command line with completions/.)

#include "mdesc/shell/completion.hpp"

#include <gtest/gtest.h>

#include <string>

namespace mdesc::shell {
namespace {

/// mdesc --version; lint [--format text|json] [-W X] FILES...; help [SUBCOMMAND].
CliModel small_model() {
  CliModel m;
  CliOption version;
  version.names = {"--version"};
  version.description = "Show the version";
  m.root_options.push_back(version);

  CliOption format;
  format.names = {"--format"};
  format.description = "Output format: [text] or 'json'";
  format.takes_value = true;
  format.choices = {"text", "json"};
  CliOption warning;
  warning.names = {"-W"};
  warning.description = "Warnings";
  warning.takes_value = true;
  warning.repeatable = true;
  CliOption files;
  files.positional = "FILES";
  files.description = "Files";
  files.takes_value = true;
  files.repeatable = true;
  files.extensions = {"pddl", "json"};
  m.commands.push_back({"lint", "Check files", {format, warning, files}});

  CliOption sub;
  sub.positional = "SUBCOMMAND";
  sub.takes_value = true;
  sub.subcommand_names = true;
  m.commands.push_back({"help", "Show help", {sub}});
  return m;
}

bool has(const std::string& script, const std::string& part) {
  return script.find(part) != std::string::npos;
}

TEST(ShellCompletion, BashCompletesValuesSubcommandsAndFileKinds) {
  const std::string s = completion_script(small_model(), Shell::kBash);
  EXPECT_TRUE(has(s, "      lint|help) cmd=\"${COMP_WORDS[i]}\"")) << s;
  EXPECT_TRUE(has(s, "COMPREPLY=($(compgen -W 'lint help --version' -- \"$cur\"))")) << s;
  EXPECT_TRUE(
      has(s, "        --format) COMPREPLY=($(compgen -W 'text json' -- \"$cur\")); return ;;"))
      << s;
  EXPECT_TRUE(has(s, "          --format|-W) skip=1 ;;")) << s;
  EXPECT_TRUE(has(s, "        *) _mdesc_files pddl json ;;")) << s;
  EXPECT_TRUE(has(s, "        0) COMPREPLY=($(compgen -W 'lint help' -- \"$cur\")) ;;")) << s;
  EXPECT_TRUE(s.ends_with("complete -F _mdesc mdesc\n"));
}

TEST(ShellCompletion, ZshQuotesDescriptionsAndGlobsTheExtensions) {
  const std::string s = completion_script(small_model(), Shell::kZsh);
  EXPECT_TRUE(s.starts_with("#compdef mdesc\n")) << s;
  // ':' '[' ']' escaped inside the description, the single quote closed and reopened.
  EXPECT_TRUE(has(s, R"('--format=[Output format\: \[text\] or '\''json'\'']:format:(text json)')"))
      << s;
  EXPECT_TRUE(has(s, R"('*-W+[Warnings]:w: ')")) << s;
  EXPECT_TRUE(has(s, R"x('*:files:_files -g "*.(pddl|json)(-.)"')x")) << s;
  EXPECT_TRUE(has(s, "'1:subcommand:(lint help)'")) << s;
  EXPECT_TRUE(has(s, "        lint) _mdesc_lint && ret=0 ;;")) << s;
}

TEST(ShellCompletion, FishOffersWhatAnyPositionalTakesOnce) {
  const std::string s = completion_script(small_model(), Shell::kFish);
  EXPECT_TRUE(has(s, "complete -c mdesc -n '__fish_use_subcommand' -a lint -d 'Check files'\n"))
      << s;
  EXPECT_TRUE(has(s,
                  "complete -c mdesc -n '__fish_seen_subcommand_from lint' -l format -x -a "
                  "'text json' -d 'Output format: [text] or \\'json\\''\n"))
      << s;
  EXPECT_TRUE(has(s,
                  "complete -c mdesc -n '__fish_seen_subcommand_from lint' -x -a "
                  "'(__mdesc_files pddl json)'\n"))
      << s;
  EXPECT_TRUE(has(s, "complete -c mdesc -n '__fish_seen_subcommand_from help' -x -a 'lint help'\n"))
      << s;
}

TEST(ShellCompletion, TypeNamesGiveChoicesFileKindsAndSubcommands) {
  CliOption format;
  read_type_name("TEXT:{text,json,sarif}", format);
  EXPECT_EQ(format.choices, (std::vector<std::string>{"text", "json", "sarif"}));
  EXPECT_TRUE(format.extensions.empty());
  CliOption world;
  read_type_name("JSON|PDDL", world);
  EXPECT_EQ(world.extensions, (std::vector<std::string>{"json", "pddl"}));
  CliOption any;
  read_type_name(kAnyFileType, any);
  EXPECT_EQ(any.extensions, std::vector<std::string>{"*"});
  CliOption sub;
  read_type_name("SUBCOMMAND", sub);
  EXPECT_TRUE(sub.subcommand_names);
  CliOption dir;  // not a file format: completes nothing
  read_type_name("DIR", dir);
  EXPECT_TRUE(dir.extensions.empty() && dir.choices.empty() && !dir.subcommand_names);
}

TEST(ShellCompletion, TheSameModelGivesTheSameScript) {
  for (Shell shell : {Shell::kBash, Shell::kZsh, Shell::kFish})
    EXPECT_EQ(completion_script(small_model(), shell), completion_script(small_model(), shell));
}

}  // namespace
}  // namespace mdesc::shell
