// The wording of usage errors (mdesc/shell/usage.hpp) from a command line given as data:
// a did-you-mean for a mistyped subcommand or option, and the help to run.

#include "mdesc/shell/usage.hpp"

#include <gtest/gtest.h>

#include <string>

namespace mdesc::shell {
namespace {

CommandWords words() {
  CommandWords w;
  w.subcommands = {"lint", "score", "__complete"};
  w.visible = {"lint", "score"};
  w.root_options = {"--help", "--version"};
  w.options["lint"] = {"--help", "--format", "--color"};
  w.options["score"] = {"--help", "--top"};
  return w;
}

TEST(ShellUsage, AMistypedSubcommandGetsTheClosestVisibleOne) {
  EXPECT_EQ(usage_error_message(words(), {"lnit", "x.pddl"}, "ignored"),
            "mdesc: error: unknown subcommand 'lnit'; did you mean 'lint'?\n"
            "Run 'mdesc --help' for the list of subcommands.\n");
  // Hidden subcommands are never suggested.
  EXPECT_EQ(usage_error_message(words(), {"__complet"}, "ignored"),
            "mdesc: error: unknown subcommand '__complet'\n"
            "Run 'mdesc --help' for the list of subcommands.\n");
}

TEST(ShellUsage, AMistypedOptionGetsTheClosestOfItsSubcommand) {
  EXPECT_EQ(usage_error_message(words(), {"lint", "--formt=json", "x.pddl"}, "parser says"),
            "mdesc: error: unknown option '--formt'; did you mean '--format'?\n"
            "Run 'mdesc lint --help' for usage and an example.\n");
  // --top is score's, not lint's: the parser's own message stays.
  EXPECT_EQ(usage_error_message(words(), {"lint", "--top", "3"},
                                "The following argument was not "
                                "expected: --top"),
            "mdesc: error: The following argument was not expected: --top\n"
            "Run 'mdesc lint --help' for usage and an example.\n");
}

TEST(ShellUsage, WithoutASubcommandTheRootHelpIsNamed) {
  EXPECT_EQ(usage_error_message(words(), {"--versoin"}, "parser says"),
            "mdesc: error: unknown option '--versoin'; did you mean '--version'?\n"
            "Run 'mdesc --help' for usage and an example.\n");
  EXPECT_EQ(usage_error_message(words(), {}, "A subcommand is required"),
            "mdesc: error: A subcommand is required\n"
            "Run 'mdesc --help' for usage and an example.\n");
}

}  // namespace
}  // namespace mdesc::shell
