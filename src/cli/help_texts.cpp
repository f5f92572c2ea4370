// The help texts of the subcommands: the one-line description, and the footer that `mdesc CMD
// --help` ends with (an example and the exit status). One table, so that every setup_<cmd>
// starts and ends with the same calls and the texts are read and reviewed side by side.

#include <string_view>

#include "subcommand.hpp"

namespace mdesc::cli {
namespace {

/// A subcommand's help: its one-line description (in `mdesc --help`'s list, and at the top of
/// its own) and its footer.
struct Help {
  std::string_view command;
  const char* description;
  const char* footer;
};

constexpr Help kHelp[] = {
    {"lint", "Check a domain, and problems or worlds against it",
     "Examples:\n"
     "  mdesc lint domains/kitchen.pddl\n"
     "  mdesc lint domains/kitchen.pddl problem.pddl --format sarif > lint.sarif\n"
     "  mdesc lint domains/kitchen.pddl world.json run1.trace.ndjson\n"
     "  mdesc lint --fix -W no-hygiene domains/paper-listings.pddl\n"
     "  cat domain.pddl | mdesc lint -\n"
     "  mdesc lint --fix - < domain.pddl > fixed.pddl\n"
     "\n"
     "Exit status: 0 clean (warnings allowed), 1 errors found, 2 usage error or unreadable\n"
     "input. The diagnostic codes are listed in mdesc-lint(1)."},
    {"ground", "List the grounded actions applicable in a world (or ever reachable)",
     "Example:\n"
     "  mdesc ground domains/kitchen.pddl examples/kitchen/kitchen.world.json\n"
     "  (pick bottle1 table1 jaco)\n"
     "  (pick cup1 table1 jaco)\n"
     "  (pick sponge1 table1 jaco)\n"
     "  mdesc ground --reachable --count domains/kitchen.pddl \\\n"
     "      examples/kitchen/kitchen.problem.pddl --geometry "
     "examples/kitchen/kitchen.geometry.json\n"
     "  8\n"
     "\n"
     "Exit status: 0 success, 2 usage or input error (unreadable file, parse error, invalid\n"
     "world, numeric fluents or durative actions, which grounding cannot evaluate)."},
    {"score", "Rank the feasible actions for every sample of recorded traces",
     "Example:\n"
     "  mdesc score domains/kitchen.pddl examples/kitchen/kitchen.world.json \\\n"
     "      examples/kitchen/pick-sponge.trace.ndjson --summary\n"
     "\n"
     "Each sample's line echoes its t. A trace's 'commit' lines, and 'grasp'/'release' events\n"
     "(which commit the last action recognized from motion that they can end), apply the\n"
     "action's effects and restart the belief\n"
     "over the new feasible set. --plot draws what eval --plot draws for one trace: every\n"
     "feasible action's probability, commits as dashed lines, labelled segments shaded.\n"
     "Exit status: 0 success, 2 usage or input error."},
    {"explain", "Say in plain words why an action is (not) recognized",
     "Examples:\n"
     "  mdesc explain domains/kitchen.pddl examples/kitchen/kitchen.world.json \\\n"
     "      \"pick sponge1 table1 jaco\" --linear 0.05 0.05 -0.1\n"
     "  mdesc explain domains/kitchen.pddl examples/kitchen/kitchen.world.json \\\n"
     "      \"place sponge1 table1 jaco\" --trace examples/kitchen/pick-sponge.trace.ndjson --at "
     "2.5\n"
     "\n"
     "Exit status: 0 success (whether or not the action is feasible), 2 usage or input error."},
    {"schema", "Print the JSON Schema of the world, trace or params format",
     "Example:\n"
     "  mdesc schema world > world.schema.json\n"
     "  (then point an editor or a JSON Schema validator at it)\n"},
    {"eval", "Measure how well the recognizers find the labelled actions of traces",
     "Example:\n"
     "  mdesc eval domains/kitchen.pddl examples/kitchen/kitchen.world.json \\\n"
     "      examples/kitchen/study/*.trace.ndjson --recognizer all\n"
     "\n"
     "Traces carry the truth as 'label' lines (docs/formats.md): a label holds until the\n"
     "next one; null means no action intended. Shard a corpus with --format json and combine\n"
     "with 'mdesc eval --merge a.json b.json'. top-1 credits a sample only when the label\n"
     "strictly leads on evidence: a tie at the top is a miss. Exit status: 0 success, 1 below\n"
     "--min-accuracy, 2 usage or input error."},
    {"simulate", "Write a labelled trace of a synthetic SpaceMouse operator",
     "Example:\n"
     "  mdesc simulate domains/kitchen.pddl examples/kitchen/kitchen.world.json \\\n"
     "      --action 'pick cup1 table1 jaco' --style above \\\n"
     "      --action 'place cup1 table1 jaco' --seed 7 -o cup.trace.ndjson\n"
     "\n"
     "Each action is labelled from its first sample and followed by a 'commit' line, so the\n"
     "state follows the truth; a placed object's new position follows as an 'objects' line.\n"
     "A realistic operator (a resting hand on a joystick, hesitating, with events):\n"
     "  ... --rest-fraction 0.87 --saturate --hesitation 0.5 --hesitate-switches 1 --events\n"
     "The same seed and options give the same bytes. Exit status: 0 success, 2 usage or\n"
     "input error."},
    {"fit", "Fit a recognizer's parameters to labelled traces (cross-validated)",
     "Example:\n"
     "  mdesc fit domains/kitchen.pddl examples/kitchen/kitchen.world.json \\\n"
     "      examples/kitchen/study/*.trace.ndjson --recognizer all -o fitted.json\n"
     "  mdesc score domains/kitchen.pddl examples/kitchen/kitchen.world.json run.trace.ndjson \\\n"
     "      --params fitted.json\n"
     "\n"
     "The fit maximises the likelihood of the labels (or top-1 with --objective top1) by a\n"
     "pattern search from the current values (--params and the recognizer options set the "
     "start).\n"
     "Each fold's fit is scored on that fold's traces only; the report compares those held-out\n"
     "figures with the defaults'. --recognizer all fits every recognizer and keeps the best by\n"
     "the cross-validated objective. Exit status: 0 success, 2 usage or input error."},
    {"live", "Recognize intentions live: operator input in, arm velocity out, on a fixed-rate loop",
     "Example (no hardware: the simulated arm follows a recorded trace):\n"
     "  mdesc live domains/kitchen.pddl examples/kitchen/kitchen.world.json \\\n"
     "      --input replay:examples/kitchen/pick-sponge.trace.ndjson\n"
     "\n"
     "The default input is ndjson:-, lines such as {\"linear\":[0.05,0,0]} or "
     "{\"event\":\"grasp\"}\n"
     "on standard input.\n"
     "\n"
     "--input keyboard reads keys from the terminal (raw mode, restored at the end): w/s +x/-x,\n"
     "a/d +y/-y, r/f +z/-z (arrows: up/down x, left/right y), i/k j/l u/o turn +/- about x y z,\n"
     "space stops, g grasp, h release, q ends the run (exit 0), ^C stops (130). A key moves its\n"
     "axis at --linear-scale or --angular-scale for 0.6 s, each auto-repeat of a held key until\n"
     "0.15 s after it: the arm stops soon after the key is let go. An idle keyboard is not a\n"
     "fault.\n"
     "\n"
     "A grasp or release commits what you were doing (the last action\n"
     "recognized from motion that it can end). The sim arm starts\n"
     "at the world's manipulator pose; the world frame is the arm's base frame. Cycle timing\n"
     "statistics go to stderr at the end. Exit status: 0 when the input or --duration ends,\n"
     "2 on usage or input errors (input or arm cannot be opened, the input lost mid-run), 128+N\n"
     "after signal N (130 after SIGINT; SIGTERM, SIGHUP, SIGQUIT, SIGUSR1, SIGALRM ... alike), "
     "the\n"
     "arm stopped first."},
    {"fmt", "Lay PDDL domains and problems out canonically",
     "Examples:\n"
     "  mdesc fmt domains/kitchen.pddl          (the canonical layout on stdout)\n"
     "  mdesc fmt -i domain.pddl problem.pddl\n"
     "  mdesc fmt --check domains/*.pddl\n"
     "\n"
     "Only whitespace changes: the tokens, and so the meaning, stay as they are; comments stay\n"
     "where they stand. A file with syntax errors is left alone (exit 2, with the errors).\n"
     "Exit status: 0 done, 1 --check found files to change, 2 usage error, unreadable input\n"
     "or syntax errors."},
    {"init", "Write a starter domain, world and trace to change",
     "Example:\n"
     "  mdesc init my-task && cd my-task && mdesc lint starter.pddl starter.world.json\n"
     "\n"
     "Writes starter.pddl, starter.world.json and starter.trace.ndjson; the comment at the top\n"
     "of starter.pddl says what to change in each. Existing files are never overwritten\n"
     "(exit 2, naming them)."},
    {"lsp", "Run the language server for editors (LSP on stdio)",
     "Examples:\n"
     "  mdesc lsp                    (started by the editor; see docs/editors.md)\n"
     "  nvim: vim.lsp.start({name = 'mdesc', cmd = {'mdesc', 'lsp'}})\n"
     "\n"
     "Serves .pddl domains and problems and *.world.json worlds: diagnostics as in mdesc lint,\n"
     "quick fixes, hover, completion, definition, references, rename, symbols, formatting\n"
     "as in mdesc fmt, and semantic tokens. Exit status (LSP 3.17): 0 after shutdown and\n"
     "exit, 1 when the input ends or exit comes without shutdown, or on a message above\n"
     "--max-message-mib."},
};

const Help* help_of(std::string_view name) {
  for (const Help& h : kHelp)
    if (h.command == name) return &h;
  return nullptr;
}

}  // namespace

std::string help_description(std::string_view name) {
  const Help* h = help_of(name);
  return h ? h->description : "";
}

std::string help_footer(std::string_view name) {
  const Help* h = help_of(name);
  return h ? h->footer : "";
}

}  // namespace mdesc::cli
