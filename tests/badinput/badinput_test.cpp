// Bad input against the built binary, for every subcommand (docs/hardening.md).
//
// Two tables: kCommands, one row per way of calling a subcommand with its file arguments as
// slots ({domain}, {world}, ...), and the bad inputs of each kind of file (bad_inputs()). Every
// bad input is put in every slot of its kind, the other slots holding good files, and the run
// must end as the input deserves:
//   - rejected: exit 2 (or the row's findings code, 1 for lint, when the file was read but is
//     wrong), a message on stderr that names the file and, for a file that was read, a line
//     ("FILE:LINE"), and nothing on stdout that claims success;
//   - accepted (CRLF line ends, a UTF-8 byte-order mark): the exit code and stdout of the run
//     with the good file;
// and always: no signal, no hang (a timeout), no "nan" or "inf" in any output unless the input
// itself holds that word, no sanitizer report.
// A new subcommand is one more row; a new kind of file is one more Kind with its good file and
// its own bad inputs.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "support/files.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace mdesc::testing {
namespace {

namespace fs = std::filesystem;

enum class Kind { kDomain, kProblem, kWorld, kGeometry, kTraceNdjson, kTraceCsv };

struct KindInfo {
  const char* slot;  ///< how rows name it: "{domain}"
  const char* good;  ///< a good file of this kind, relative to the repository
  bool json;         ///< a JSON text (nesting is '[' instead of '(')
};

const std::map<Kind, KindInfo>& kinds() {
  static const std::map<Kind, KindInfo> k = {
      {Kind::kDomain, {"{domain}", "domains/kitchen.pddl", false}},
      {Kind::kProblem, {"{problem}", "examples/kitchen/kitchen.problem.pddl", false}},
      {Kind::kWorld, {"{world}", "examples/kitchen/kitchen.world.json", true}},
      {Kind::kGeometry, {"{geometry}", "examples/kitchen/kitchen.geometry.json", true}},
      // The first 0.5 s of examples/kitchen/pick-sponge.trace.ndjson: live replays in real time.
      {Kind::kTraceNdjson, {"{trace}", "tests/badinput/short.trace.ndjson", true}},
      {Kind::kTraceCsv, {"{csv-trace}", "fuzz/seeds/basic.trace.csv", false}},
  };
  return k;
}

/// Arguments that are wrong in themselves (not a file): exit 2, and stderr names `named`.
struct BadArgs {
  const char* name;
  std::vector<std::string> args;  ///< the whole command line after "mdesc", slots allowed
  const char* named;              ///< what the message must mention (the option, the value)
};

/// One way of calling a subcommand. `args` hold slots that the test fills with files.
struct Command {
  const char* name;
  std::vector<std::string> args;
  int findings_exit;  ///< exit code when a file was read but is wrong: 1 for lint, else 2
  std::vector<BadArgs> bad_args = {};
  bool same_stdout = true;  ///< an accepted input gives the good file's stdout (not live: timing)
  /// Bad inputs this row rightly accepts (exit 0): fmt lays out a problem given for a domain,
  /// and a long name is still a name.
  std::vector<std::string> accepts = {};
};

const std::string kPick = "pick sponge1 table1 jaco";

// Every subcommand that reads files, with each kind of file it reads. `schema` reads none:
// its row checks a closed standard input and a bad argument only.
const std::vector<Command> kCommands = {
    {"lint",
     {"lint", "{domain}"},
     1,
     {{"error_limit_negative", {"lint", "{domain}", "--error-limit", "-1"}, "--error-limit"},
      {"unknown_warning", {"lint", "{domain}", "-W", "no-nosuch"}, "nosuch"}}},
    {"lint_problem", {"lint", "{domain}", "{problem}"}, 1},
    // lint --world: add {"lint_world", {"lint", "{domain}", "--world", "{world}"}, 1} once
    // lint reads worlds (it answers "world files are not supported yet" today).
    {"ground",
     {"ground", "{domain}", "{world}"},
     2,
     {{"unknown_action", {"ground", "{domain}", "{world}", "--schema", "pik"}, "pik"},
      {"bad_format", {"ground", "{domain}", "{world}", "--format", "yaml"}, "--format"}}},
    {"ground_problem", {"ground", "{domain}", "{problem}", "--geometry", "{geometry}"}, 2},
    {"ground_count", {"ground", "--count", "--reachable", "{domain}", "{world}"}, 2},
    {"schema", {"schema", "world"}, 2, {{"unknown_format", {"schema", "wrld"}, "wrld"}}},
    {"fmt",
     {"fmt", "{domain}"},
     2,
     {{"in_place_and_check", {"fmt", "-i", "--check", "{domain}"}, "--check"},
      {"in_place_stdin", {"fmt", "-i", "-"}, "standard input"}},
     true,
     {"huge_token", "problem_instead"}},
    {"fmt_problem", {"fmt", "{problem}"}, 2, {}, true, {"huge_token", "domain_instead"}},
    // lsp reads no file: standard input is the client (empty: the session ends, exit 1).
    {"lsp",
     {"lsp"},
     2,
     {{"debounce_negative", {"lsp", "--debounce-ms", "-1"}, "--debounce-ms"},
      {"max_message_zero", {"lsp", "--max-message-mib", "0"}, "--max-message-mib"}}},
    // init writes files: its good run is its help; the bad argument is a file as DIR.
    {"init", {"init", "--help"}, 2, {{"file_as_dir", {"init", "{domain}"}, "kitchen.pddl"}}},
    {"score",
     {"score", "{domain}", "{world}", "{trace}"},
     2,
     {{"beta_nan", {"score", "{domain}", "{world}", "{trace}", "--beta", "nan"}, "--beta"},
      {"tau_inf", {"score", "{domain}", "{world}", "{trace}", "--tau", "inf"}, "--tau"},
      {"threshold_nan",
       {"score", "{domain}", "{world}", "{trace}", "--threshold", "nan"},
       "--threshold"},
      {"lambda_nan", {"score", "{domain}", "{world}", "{trace}", "--lambda", "NaN"}, "--lambda"},
      {"max_gap_negative",
       {"score", "{domain}", "{world}", "{trace}", "--max-gap", "-1"},
       "--max-gap"},
      {"jobs_zero", {"score", "{domain}", "{world}", "{trace}", "-j", "0"}, "--jobs"},
      {"two_stdin", {"score", "{domain}", "{world}", "-", "-"}, "-"}}},
    {"score_csv", {"score", "{domain}", "{world}", "{csv-trace}", "--summary"}, 2},
    {"explain",
     {"explain", "{domain}", "{world}", kPick, "--linear", "0.05", "0.05", "-0.1"},
     2,
     {{"linear_nan",
       {"explain", "{domain}", "{world}", kPick, "--linear", "nan", "0", "0"},
       "--linear"},
      {"position_inf",
       {"explain", "{domain}", "{world}", kPick, "--position", "inf", "0", "0"},
       "--position"},
      {"at_nan",
       {"explain", "{domain}", "{world}", kPick, "--trace", "{trace}", "--at", "nan"},
       "--at"},
      {"at_inf",
       {"explain", "{domain}", "{world}", kPick, "--trace", "{trace}", "--at", "inf"},
       "--at"},
      {"unknown_action", {"explain", "{domain}", "{world}", "pik sponge1 table1 jaco"}, "pik"},
      {"wrong_arity", {"explain", "{domain}", "{world}", "pick sponge1"}, "pick"},
      {"unknown_object", {"explain", "{domain}", "{world}", "pick spnge1 table1 jaco"}, "spnge1"}}},
    {"explain_trace",
     {"explain", "{domain}", "{world}", "place sponge1 table1 jaco", "--trace", "{trace}", "--at",
      "0.4"},
     2},
    {"live",
     {"live", "{domain}", "{world}", "--input", "replay:{trace}", "--format", "ndjson"},
     2,
     {{"rate_nan",
       {"live", "{domain}", "{world}", "--input", "replay:{trace}", "--rate", "nan"},
       "--rate"},
      {"duration_inf",
       {"live", "{domain}", "{world}", "--input", "replay:{trace}", "--duration", "inf"},
       "--duration"},
      {"dead_zone_nan",
       {"live", "{domain}", "{world}", "--input", "replay:{trace}", "--dead-zone", "nan"},
       "--dead-zone"},
      {"max_linear_nan",
       {"live", "{domain}", "{world}", "--input", "replay:{trace}", "--max-linear", "nan"},
       "--max-linear"},
      {"unknown_input", {"live", "{domain}", "{world}", "--input", "joystick"}, "joystick"},
      {"unknown_arm",
       {"live", "{domain}", "{world}", "--input", "replay:{trace}", "--arm", "robot"},
       "robot"}},
     /*same_stdout=*/false},
    {"eval",
     {"eval", "{domain}", "{world}", "{trace}"},
     2,
     {{"min_accuracy_nan",
       {"eval", "{domain}", "{world}", "{trace}", "--min-accuracy", "nan"},
       "--min-accuracy"},
      {"param_inf", {"eval", "{domain}", "{world}", "{trace}", "--param", "beta=1,inf"}, "beta"},
      {"param_unknown", {"eval", "{domain}", "{world}", "{trace}", "--param", "bta=1"}, "bta"},
      {"merge_not_eval_json", {"eval", "--merge", "{world}"}, "kitchen.world.json"}}},
    {"eval_csv", {"eval", "{domain}", "{world}", "{csv-trace}"}, 2},
    {"fit",
     {"fit", "{domain}", "{world}", "{trace}", "--folds", "2"},
     2,
     {{"folds_one", {"fit", "{domain}", "{world}", "{trace}", "--folds", "1"}, "--folds"},
      {"objective_unknown",
       {"fit", "{domain}", "{world}", "{trace}", "--objective", "loss"},
       "--objective"},
      {"params_missing",
       {"fit", "{domain}", "{world}", "{trace}", "--params", "/nonexistent/p.json"},
       "p.json"}}},
    {"simulate",
     {"simulate", "{domain}", "{world}", "--action", kPick},
     2,
     {{"rate_nan",
       {"simulate", "{domain}", "{world}", "--action", kPick, "--rate", "nan"},
       "--rate"},
      {"max_speed_inf",
       {"simulate", "{domain}", "{world}", "--action", kPick, "--max-speed", "inf"},
       "--max-speed"},
      {"noise_nan",
       {"simulate", "{domain}", "{world}", "--action", kPick, "--noise", "nan"},
       "--noise"},
      {"unknown_action",
       {"simulate", "{domain}", "{world}", "--action", "pik sponge1 table1 jaco"},
       "pik"},
      {"output_directory",
       {"simulate", "{domain}", "{world}", "--action", kPick, "-o", "/tmp"},
       "/tmp"}}},
};

enum class Expect {
  kRejectUnread,  ///< cannot be read: exit 2, the message names the path
  kRejectWhole,   ///< wrong as a whole (empty, a problem for a domain): the message names it
  kRejectRead,    ///< read but wrong: the message names FILE:LINE
  kAccept,        ///< as good as the good file
};

/// A bad input: how to make the file's bytes, or a path that is not a readable file. The bytes
/// are made when the test runs: the cases are registered at start-up of every test process
/// (ctest runs each case in its own), so megabytes made there would be made a thousand times.
struct BadInput {
  std::string name;
  Expect expect = Expect::kRejectRead;
  std::function<std::string()> make_bytes = [] { return std::string(); };
  enum class Special { kNone, kMissing, kDirectory, kClosedStdin } special = Special::kNone;
};

std::string good_text(Kind kind) {
  std::optional<std::string> t = read_text(source_dir() / kinds().at(kind).good);
  return t.value_or("");
}

std::string garbage(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::string s(n, '\0');
  for (char& c : s) c = static_cast<char>(rng() & 0xFF);
  return s;
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = 0; (at = s.find(from, at)) != std::string::npos; at += to.size())
    s.replace(at, from.size(), to);
  return s;
}

/// `text` with `line` inserted after its first `n` lines.
std::string insert_after_line(std::string text, std::size_t n, const std::string& line) {
  std::size_t at = 0;
  for (std::size_t i = 0; i < n && at != std::string::npos; ++i) at = text.find('\n', at) + 1;
  return text.insert(at == std::string::npos ? text.size() : at, line);
}

/// Three NUL bytes after the first token of `text` (outside any comment, where PDDL allows
/// anything): "(define", a JSON '{', a CSV header row.
std::string with_nul_bytes(std::string text) {
  std::size_t at = text.find("(define");
  if (at != std::string::npos) at += 7;
  if (at == std::string::npos && (at = text.find('{')) != std::string::npos) at += 1;
  if (at == std::string::npos && (at = text.find('\n')) != std::string::npos) at += 1;
  if (at == std::string::npos) at = 0;
  return text.insert(at, std::string(3, '\0'));
}

std::string utf16le(const std::string& ascii) {
  std::string out = "\xFF\xFE";
  for (char c : ascii) out += std::string{c, '\0'};
  return out;
}

/// A 4 MiB name, for the huge-token inputs.
std::string huge_token() { return std::string(4u << 20, 'a'); }

std::vector<BadInput> bad_inputs(Kind kind) {
  using S = BadInput::Special;
  const char open = kinds().at(kind).json ? '[' : '(';
  const char close = kinds().at(kind).json ? ']' : ')';
  auto good = [kind] { return good_text(kind); };
  auto edited = [kind](std::string from, std::string to) {
    return [kind, from = std::move(from), to = std::move(to)] {
      return replace_all(good_text(kind), from, to);
    };
  };
  auto text = [](std::string t) { return [t = std::move(t)] { return t; }; };
  std::vector<BadInput> v = {
      {"missing", Expect::kRejectUnread, text(""), S::kMissing},
      {"directory", Expect::kRejectUnread, text(""), S::kDirectory},
      {"empty", Expect::kRejectWhole, text("")},
      {"truncated", Expect::kRejectRead,
       [good, close] {
         // Cut halfway through the definition (a PDDL problem may end in a comment block,
         // its '; geometry:', that a cut there would leave the definition whole).
         const std::string g = good();
         const std::size_t end = g.find_last_of(close);
         return g.substr(0, (end == std::string::npos ? g.size() : end) / 2);
       }},
      {"garbage", Expect::kRejectRead, [] { return garbage(4096, 7); }},
      {"nul_bytes", Expect::kRejectRead, [good] { return with_nul_bytes(good()); }},
      {"nested_open", Expect::kRejectRead, [open] { return std::string(200000, open); }},
      {"nested_balanced", Expect::kRejectRead,
       [open, close] { return std::string(200000, open) + std::string(200000, close); }},
      {"utf16", Expect::kRejectRead, [good] { return utf16le(good()); }},
      {"crlf", Expect::kAccept, edited("\n", "\r\n")},
  };
  if (kind != Kind::kTraceCsv)
    v.push_back({"bom", Expect::kAccept, [good] { return "\xEF\xBB\xBF" + good(); }});
  // Huge tokens: a 4 MiB name where the format has one, in a place that makes it an error.
  switch (kind) {
    case Kind::kDomain:
      v.push_back({"huge_token", Expect::kRejectRead, [kind] {
                     return replace_all(good_text(kind), "(free ?m)", "(" + huge_token() + " ?m)");
                   }});
      v.push_back(
          {"problem_instead", Expect::kRejectWhole, [] { return good_text(Kind::kProblem); }});
      v.push_back({"only_comment", Expect::kRejectRead, text("; nothing here\n")});
      break;
    case Kind::kProblem:
      v.push_back({"huge_token", Expect::kRejectRead, [kind] {
                     return replace_all(good_text(kind), "(free jaco)",
                                        "(" + huge_token() + " jaco)");
                   }});
      v.push_back(
          {"domain_instead", Expect::kRejectWhole, [] { return good_text(Kind::kDomain); }});
      break;
    case Kind::kWorld:
    case Kind::kGeometry:
      v.push_back({"huge_token", Expect::kRejectRead, [kind] {
                     return replace_all(good_text(kind), "\"table1\"", "\"" + huge_token() + "\"");
                   }});
      v.push_back({"array_instead", Expect::kRejectRead, text("[]")});
      v.push_back({"wrong_types", Expect::kRejectRead, text("{\"objects\": 5, \"init\": {}}")});
      v.push_back({"number_overflow", Expect::kRejectRead, edited("0.20", "1e999")});
      v.push_back({"nan_literal", Expect::kRejectRead, edited("0.20", "NaN")});
      v.push_back({"domain_instead", Expect::kRejectRead, [] { return good_text(Kind::kDomain); }});
      break;
    case Kind::kTraceNdjson:
      v.push_back({"huge_token", Expect::kRejectRead,
                   [] { return "{\"t\": 0, \"label\": \"" + huge_token() + "\"}\n"; }});
      v.push_back({"number_overflow", Expect::kRejectRead, edited("[0.3,", "[1e999,")});
      v.push_back({"time_backwards", Expect::kRejectRead, [good] {
                     return insert_after_line(good(), 20, "{\"t\": 0.001, \"label\": null}\n");
                   }});
      break;
    case Kind::kTraceCsv:
      v.push_back({"huge_token", Expect::kRejectRead,
                   [] { return "t,x,y,z,vx,vy,vz,label\n0,,,,,,," + huge_token() + "\n"; }});
      v.push_back({"number_overflow", Expect::kRejectRead, edited("0.2,", "1e999,")});
      break;
  }
  v.push_back({"stdin_closed", Expect::kRejectUnread, text(""), S::kClosedStdin});
  return v;
}

/// A word "nan", "inf" or "infinity" (any case, optionally signed) standing alone.
bool has_non_finite(const std::string& text) {
  static const std::regex re(R"((^|[^A-Za-z0-9_])[-+]?(nan|inf|infinity)([^A-Za-z0-9_]|$))",
                             std::regex::icase);
  return std::regex_search(text, re);
}

struct Case {
  const Command* command;
  std::size_t slot;  ///< index into command->args
  Kind kind;
  BadInput input;
  std::string label;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.label; }

std::vector<Case> all_cases() {
  std::vector<Case> cases;
  for (const Command& c : kCommands) {
    bool any_slot = false;
    for (std::size_t i = 0; i < c.args.size(); ++i)
      for (const auto& [kind, info] : kinds()) {
        if (c.args[i].find(info.slot) == std::string::npos) continue;
        any_slot = true;
        for (BadInput& b : bad_inputs(kind)) {
          std::string label = std::string(c.name) + "_" +
                              std::string(info.slot + 1, std::strlen(info.slot) - 2) + "_" + b.name;
          std::replace(label.begin(), label.end(), '-', '_');
          cases.push_back({&c, i, kind, std::move(b), std::move(label)});
        }
      }
    if (!any_slot) {  // no file argument: a closed stdin must not matter
      BadInput b{"stdin_closed", Expect::kAccept, [] { return std::string(); },
                 BadInput::Special::kClosedStdin};
      cases.push_back({&c, c.args.size(), Kind::kDomain, b, std::string(c.name) + "_stdin_closed"});
    }
  }
  return cases;
}

/// Runs mdesc with `args`, every slot filled with its good file, except `override_slot`.
ProcessResult run(const std::vector<std::string>& args, std::size_t override_slot,
                  const std::string& override_arg, bool close_stdin) {
  std::vector<std::string> argv{mdesc_binary().string()};
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string a = args[i];  // a slot may be part of an argument: "replay:{trace}"
    for (const auto& [kind, info] : kinds())
      a = replace_all(a, info.slot,
                      i == override_slot ? override_arg : (source_dir() / info.good).string());
    argv.push_back(a);
  }
  ProcessOptions o;
  o.cwd = source_dir();
  o.env = {{"NO_COLOR", "1"}, {"TERM", "dumb"}};
  o.close_stdin = close_stdin;
  o.timeout = std::chrono::seconds(60);
  return run_process(argv, o);
}

ProcessResult run(const Command& c, std::size_t override_slot, const std::string& override_arg,
                  bool close_stdin) {
  return run(c.args, override_slot, override_arg, close_stdin);
}

/// What holds for every run, good or bad: no signal, no hang, no sanitizer report, no
/// non-finite number that the input did not hold itself.
void expect_sound(const ProcessResult& r, const std::string& input) {
  const std::string both = r.out + r.err;
  EXPECT_FALSE(r.timed_out) << "hung (killed after 60 s)";
  EXPECT_EQ(r.signal, 0) << "killed by signal " << r.signal;
  EXPECT_EQ(both.find("Sanitizer"), std::string::npos) << "sanitizer report";
  EXPECT_EQ(both.find("terminate called"), std::string::npos) << "uncaught exception";
  if (!has_non_finite(input)) {
    EXPECT_FALSE(has_non_finite(both)) << "non-finite number in the output";
  }
}

const ProcessResult& good_run(const Command& c) {
  static std::map<const Command*, ProcessResult> cache;
  auto it = cache.find(&c);
  if (it == cache.end()) it = cache.emplace(&c, run(c, c.args.size(), "", false)).first;
  return it->second;
}

class BadInputTest : public ::testing::TestWithParam<Case> {};

TEST_P(BadInputTest, ClearMessageRightExitNoSignalNoHangNoNonFinite) {
  const Case& c = GetParam();
  const fs::path dir =
      fs::temp_directory_path() / ("mdesc-badinput-" + std::to_string(::getpid()) + "-" + c.label);
  fs::remove_all(dir);
  fs::create_directories(dir);
  // Named as the good file, so that outputs that name their input by file name compare equal.
  const fs::path file = dir / fs::path(kinds().at(c.kind).good).filename();
  std::string arg = file.string();
  const std::string bytes = c.input.make_bytes();
  using S = BadInput::Special;
  switch (c.input.special) {
    case S::kNone:
      ASSERT_TRUE(write_text(file, bytes));
      break;
    case S::kMissing:
      break;
    case S::kDirectory:
      fs::create_directories(file);
      break;
    case S::kClosedStdin:
      arg = "-";
      break;
  }
  const bool close_stdin = c.input.special == S::kClosedStdin;
  const ProcessResult r = run(*c.command, c.slot, arg, close_stdin);
  SCOPED_TRACE("stdout:\n" + r.out.substr(0, 2000) + "\nstderr:\n" + r.err.substr(0, 2000));
  expect_sound(r, bytes);

  if (c.input.expect != Expect::kAccept &&
      std::find(c.command->accepts.begin(), c.command->accepts.end(), c.input.name) !=
          c.command->accepts.end()) {
    fs::remove_all(dir);
    EXPECT_EQ(r.exit_code, 0) << "a row that accepts this input";
    return;
  }
  if (c.input.expect == Expect::kAccept) {
    // The good file at the same path: outputs that name their input (explain's
    // "domain.pddl:28", eval's table of traces) then agree too.
    ProcessResult good = r;
    if (!close_stdin) {
      ASSERT_TRUE(write_text(file, good_text(c.kind)));
      good = run(*c.command, c.slot, arg, false);
    } else {
      good = good_run(*c.command);
    }
    fs::remove_all(dir);
    EXPECT_EQ(r.exit_code, good.exit_code) << "treated differently from the good file";
    if (c.command->same_stdout) {
      EXPECT_EQ(r.out, good.out) << "stdout differs from the good file's";
    }
    return;
  }
  fs::remove_all(dir);
  // Where the place is named: the path as given, or standard input.
  if (c.input.expect == Expect::kRejectUnread) {
    EXPECT_EQ(r.exit_code, 2);
  }
  if (c.input.expect == Expect::kRejectUnread || c.input.expect == Expect::kRejectWhole) {
    EXPECT_TRUE(r.exit_code == 2 || r.exit_code == c.command->findings_exit)
        << "exit " << r.exit_code;
    const std::string named = close_stdin ? "standard input" : arg;
    EXPECT_NE(r.err.find(named), std::string::npos) << "the message does not name " << named;
    return;
  }
  const std::string& shown = arg;
  EXPECT_TRUE(r.exit_code == 2 || r.exit_code == c.command->findings_exit)
      << "exit " << r.exit_code;
  const std::regex place(std::regex_replace(shown, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)") +
                         R"(:[0-9]+)");
  EXPECT_TRUE(std::regex_search(r.err, place)) << "the message does not name " << shown << ":LINE";
}

INSTANTIATE_TEST_SUITE_P(EverySubcommand, BadInputTest, ::testing::ValuesIn(all_cases()),
                         [](const ::testing::TestParamInfo<Case>& p) { return p.param.label; });

struct ArgCase {
  const BadArgs* bad;
  std::string label;
};

void PrintTo(const ArgCase& c, std::ostream* os) { *os << c.label; }

std::vector<ArgCase> all_arg_cases() {
  std::vector<ArgCase> cases;
  for (const Command& c : kCommands)
    for (const BadArgs& b : c.bad_args) cases.push_back({&b, std::string(c.name) + "_" + b.name});
  return cases;
}

class BadArgsTest : public ::testing::TestWithParam<ArgCase> {};

TEST_P(BadArgsTest, ExitTwoNamingTheArgument) {
  const BadArgs& b = *GetParam().bad;
  const ProcessResult r = run(b.args, b.args.size(), "", false);
  SCOPED_TRACE("stdout:\n" + r.out.substr(0, 2000) + "\nstderr:\n" + r.err.substr(0, 2000));
  std::string input;
  for (const std::string& a : b.args) input += a + ' ';
  expect_sound(r, input);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(b.named), std::string::npos) << "the message does not name " << b.named;
}

INSTANTIATE_TEST_SUITE_P(EverySubcommand, BadArgsTest, ::testing::ValuesIn(all_arg_cases()),
                         [](const ::testing::TestParamInfo<ArgCase>& p) { return p.param.label; });

TEST(BadInputTable, CoversEverySubcommand) {
  // Every visible subcommand but `help` needs a row: a new subcommand fails here until added.
  std::ostringstream out, err;
  cli::RunState state{cli::Io{out, err}};
  auto app = cli::make_app(state);
  std::size_t seen = 0;
  for (const CLI::App* sub : app->get_subcommands({})) {
    const std::string& name = sub->get_name();
    if (name == "help" || sub->get_group().empty()) continue;  // hidden: __complete
    ++seen;
    EXPECT_TRUE(std::any_of(kCommands.begin(), kCommands.end(),
                            [&](const Command& c) { return c.args[0] == name; }))
        << "no bad-input row for subcommand '" << name << "' (tests/badinput/badinput_test.cpp)";
  }
  EXPECT_GE(seen, 2u);
}

}  // namespace
}  // namespace mdesc::testing
