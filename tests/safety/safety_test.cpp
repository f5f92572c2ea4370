// Issue 13, "nothing lost, nothing replaced, every failure a message", against the real binary
// (docs/hardening.md): what a failed start leaves of a recording, what a write does to device
// nodes, FIFOs, modes, owners and hard links, exhaustion (memory, grounding), every terminating
// signal during `live`, a lost input, output errors, and inputs that would hang.

#include <fcntl.h>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <future>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "live/live_cli_support.hpp"
#include "support/files.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace mdesc::testing {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using live::testing::TempDir;

const std::string kDomain = (source_dir() / "domains/kitchen.pddl").string();
const std::string kWorld = (source_dir() / "examples/kitchen/kitchen.world.json").string();
const std::string kTrace = (source_dir() / "examples/kitchen/pick-sponge.trace.ndjson").string();
const std::string kPick = "pick sponge1 table1 jaco";

ProcessResult mdesc(std::vector<std::string> args, ProcessOptions options = {}) {
  args.insert(args.begin(), mdesc_binary().string());
  if (options.env.empty()) options.env = {{"NO_COLOR", "1"}, {"TERM", "dumb"}};
  return run_process(args, options);
}

// ---- 2. writes never replace what is not a regular file ------------------------------------

/// Every subcommand option that writes a result file, as the arguments that write to `target`.
/// Each goes through the same atomic writer; live --record streams through its own.
struct Writer {
  std::string name;
  std::vector<std::string> (*argv)(const std::string& target);
  /// It writes further files beside the target (eval --plot: FILE-reliability.svg), so it is
  /// not aimed at /dev/null, where those would land in /dev.
  bool writes_siblings = false;
};

/// The first three seconds of the kitchen trace: labelled, short enough for every writer.
std::string short_trace() {
  static const std::string path = [] {
    const fs::path p =
        fs::temp_directory_path() / fmt::format("mdesc-safety-short-{}.trace.ndjson", ::getpid());
    std::istringstream in(read_text(kTrace).value_or(""));
    std::string line, text;
    for (int k = 0; std::getline(in, line) && k < 300; ++k) {
      if (k == 0) line = "{\"mdesc_trace\":1,\"period\":0.01}";
      text += line + "\n";
    }
    write_text(p, text);
    return p.string();
  }();
  return path;
}

const std::vector<Writer>& writers() {
  static const std::vector<Writer> all = {
      {"simulate -o",
       [](const std::string& t) {
         return std::vector<std::string>{"simulate", kDomain, kWorld, "--action", kPick, "-o", t};
       }},
      {"fit -o",
       [](const std::string& t) {
         return std::vector<std::string>{"fit",          kDomain,  kWorld, short_trace(),
                                         "--recognizer", "argmax", "-o",   t};
       }},
      {"score --plot",
       [](const std::string& t) {
         return std::vector<std::string>{"score", kDomain, kWorld, short_trace(), "--plot", t};
       }},
      {"eval --plot",
       [](const std::string& t) {
         return std::vector<std::string>{"eval", kDomain, kWorld, short_trace(), "--plot", t};
       },
       true},
      {"live --record",
       [](const std::string& t) {
         return std::vector<std::string>{
             "live",   kDomain, kWorld,     "--input", "replay:" + short_trace(),
             "--rate", "1000",  "--record", t};
       }},
  };
  return all;
}

/// What each writer puts in its file, to check the bytes arrived.
bool looks_written(const std::string& text) {
  return text.find("\"t\"") != std::string::npos || text.find("<svg") != std::string::npos ||
         text.find("\"recognizer\"") != std::string::npos;
}

TEST(SafetyWrite, DevNullStaysACharacterDevice) {
  for (const Writer& w : writers()) {
    if (w.writes_siblings) continue;
    const ProcessResult r = mdesc(w.argv("/dev/null"));
    EXPECT_EQ(r.exit_code, 0) << w.name << ": " << r.err;
    struct stat st {};
    ASSERT_EQ(::stat("/dev/null", &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode)) << w.name;
    EXPECT_EQ(st.st_rdev, makedev(1, 3)) << w.name;
    EXPECT_EQ(st.st_mode & 0777, 0666u) << w.name;
  }
}

TEST(SafetyWrite, AFifoGetsTheBytesWhenAReaderIsThere) {
  for (const Writer& w : writers()) {
    TempDir dir;
    const fs::path fifo = dir.path / "out.fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    std::string got;
    std::thread reader([&] {
      std::ifstream in(fifo, std::ios::binary);
      got.assign(std::istreambuf_iterator<char>(in), {});
    });
    const ProcessResult r = mdesc(w.argv(fifo.string()));
    if (r.exit_code != 0) {  // never leave the reader blocked on a FIFO nobody opens
      const int fd = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
      if (fd >= 0) ::close(fd);
    }
    reader.join();
    EXPECT_EQ(r.exit_code, 0) << w.name << ": " << r.err;
    EXPECT_TRUE(looks_written(got)) << w.name << ": the result went through the FIFO";
    struct stat st {};
    ASSERT_EQ(::stat(fifo.c_str(), &st), 0);
    EXPECT_TRUE(S_ISFIFO(st.st_mode)) << w.name;
  }
}

TEST(SafetyWrite, AFifoWithoutReaderIsAnErrorInBoundedTime) {
  // Each writer waits a while for a reader before it gives up: all of them at once.
  TempDir dir;
  std::vector<std::future<ProcessResult>> runs;
  for (std::size_t k = 0; k < writers().size(); ++k) {
    const fs::path fifo = dir.path / fmt::format("out{}.fifo", k);
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    ProcessOptions o;
    o.timeout = 30s;
    o.env = {{"NO_COLOR", "1"}};
    runs.push_back(std::async(std::launch::async, [argv = writers()[k].argv(fifo.string()), o] {
      return mdesc(argv, o);
    }));
  }
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const ProcessResult r = runs[k].get();
    const std::string& name = writers()[k].name;
    EXPECT_FALSE(r.timed_out) << name;
    EXPECT_EQ(r.exit_code, 2) << name;
    EXPECT_NE(r.err.find("no process reads"), std::string::npos) << name << ": " << r.err;
  }
}

TEST(SafetyWrite, AReplacedFileKeepsModeOwnerAndGroup) {
  for (const Writer& w : writers()) {
    TempDir dir;
    const fs::path out = dir.path / "result.out";
    ASSERT_TRUE(write_text(out, "old\n"));
    ASSERT_EQ(::chmod(out.c_str(), 0640), 0);
    const bool root = ::geteuid() == 0;
    if (root) {
      ASSERT_EQ(::chown(out.c_str(), 4321, 4322), 0);
    }
    const ProcessResult r = mdesc(w.argv(out.string()));
    EXPECT_EQ(r.exit_code, 0) << w.name << ": " << r.err;
    struct stat st {};
    ASSERT_EQ(::stat(out.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, 0640u) << w.name;
    if (root) {
      EXPECT_EQ(st.st_uid, 4321u) << w.name;
      EXPECT_EQ(st.st_gid, 4322u) << w.name;
    }
    EXPECT_TRUE(looks_written(read_text(out).value_or(""))) << w.name;
  }
}

TEST(SafetyWrite, AHardLinkedFileKeepsItsLinksAndBothNamesSeeTheNewText) {
  for (const Writer& w : writers()) {
    TempDir dir;
    const fs::path a = dir.path / "a.out", b = dir.path / "b.out";
    ASSERT_TRUE(write_text(a, "old\n"));
    ASSERT_EQ(::link(a.c_str(), b.c_str()), 0);
    const ProcessResult r = mdesc(w.argv(a.string()));
    EXPECT_EQ(r.exit_code, 0) << w.name << ": " << r.err;
    struct stat sa {
    }, sb{};
    ASSERT_EQ(::stat(a.c_str(), &sa), 0);
    ASSERT_EQ(::stat(b.c_str(), &sb), 0);
    EXPECT_EQ(sa.st_nlink, 2u) << w.name;
    EXPECT_EQ(sa.st_ino, sb.st_ino) << w.name;
    const std::string text = read_text(a).value_or("");
    EXPECT_TRUE(looks_written(text)) << w.name;
    EXPECT_EQ(read_text(b).value_or(""), text) << w.name;
  }
}

/// The rewriters in place (lint --fix, fmt -i) replace the user's own file: its mode, owner,
/// group and hard links stay, and both names see the new text.
TEST(SafetyWrite, RewritingInPlaceKeepsModeOwnerAndLinks) {
  const std::string fixable =
      "(define (domain d)\n  (:requirements :strips)\n  (:predicates (p))\n"
      "  (:action a :parameters () :precondition (p) :effect (not (p)))\n  (:action a2 :paramters "
      "() :effect (p)))\n";
  const std::string unformatted =
      "(define (domain d) (:requirements :strips) (:predicates (p))\n"
      "(:action a :parameters () :precondition (p) :effect (not (p))))\n";
  struct Rewriter {
    std::string name;
    std::vector<std::string> args;
    std::string before;
  };
  const std::vector<Rewriter> rewriters = {{"lint --fix", {"lint", "--fix"}, fixable},
                                           {"fmt -i", {"fmt", "-i"}, unformatted}};
  for (const auto& [name, args, before] : rewriters) {
    TempDir dir;
    const fs::path a = dir.path / "d.pddl", b = dir.path / "link.pddl";
    ASSERT_TRUE(write_text(a, before));
    ASSERT_EQ(::chmod(a.c_str(), 0604), 0);
    ASSERT_EQ(::link(a.c_str(), b.c_str()), 0);
    const bool root = ::geteuid() == 0;
    if (root) {
      ASSERT_EQ(::chown(a.c_str(), 4321, 4322), 0);
    }
    std::vector<std::string> argv = args;
    argv.push_back(a.string());
    const ProcessResult r = mdesc(argv);
    const std::string text = read_text(a).value_or("");
    EXPECT_NE(text, before) << name << " changed nothing: " << r.err;
    struct stat sa {
    }, sb{};
    ASSERT_EQ(::stat(a.c_str(), &sa), 0);
    ASSERT_EQ(::stat(b.c_str(), &sb), 0);
    EXPECT_EQ(sa.st_mode & 07777, 0604u) << name;
    EXPECT_EQ(sa.st_nlink, 2u) << name;
    EXPECT_EQ(sa.st_ino, sb.st_ino) << name;
    if (root) {
      EXPECT_EQ(sa.st_uid, 4321u) << name;
      EXPECT_EQ(sa.st_gid, 4322u) << name;
    }
    EXPECT_EQ(read_text(b).value_or(""), text) << name;
  }
}

// ---- 5. output errors --------------------------------------------------------------------

TEST(SafetyOutput, AFullDiskOnStandardOutputIsExit2WithAMessage) {
  const std::vector<std::vector<std::string>> commands = {
      {"ground", kDomain, kWorld},
      {"score", kDomain, kWorld, kTrace},
      {"lint", kDomain, "--format", "json"},
      {"schema", "world"},
      {"explain", kDomain, kWorld, kPick},
      {"eval", kDomain, kWorld, kTrace},
      {"fit", kDomain, kWorld, short_trace(), "--recognizer", "argmax"},
      {"simulate", kDomain, kWorld, "--action", kPick},
      {"fmt", kDomain},
      {"live", kDomain, kWorld, "--input", "replay:" + short_trace(), "--rate", "1000", "--format",
       "ndjson"},
  };
  for (const auto& args : commands) {
    // stdout is /dev/full: a shell redirect, as a user would write it.
    std::vector<std::string> argv{"/bin/sh", "-c", "exec \"$0\" \"$@\" >/dev/full",
                                  mdesc_binary().string()};
    argv.insert(argv.end(), args.begin(), args.end());
    ProcessOptions o;
    o.env = {{"NO_COLOR", "1"}};
    const ProcessResult r = run_process(argv, o);
    EXPECT_EQ(r.exit_code, 2) << args[0] << ": " << r.err;
    EXPECT_NE(r.err.find("mdesc: error: cannot write standard output: No space left on device"),
              std::string::npos)
        << args[0] << ": " << r.err;
  }
}

TEST(SafetyOutput, AClosedPipeStaysQuiet) {
  std::vector<std::string> argv{"/bin/sh",
                                "-c",
                                "\"$0\" \"$@\" | head -c 1 >/dev/null",
                                mdesc_binary().string(),
                                "score",
                                kDomain,
                                kWorld,
                                kTrace};
  const ProcessResult r = run_process(argv, {});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.err.find("mdesc: error"), std::string::npos) << r.err;
}

// ---- 3. exhaustion ------------------------------------------------------------------------

/// A lint-clean domain whose action `wide` has `params` parameters of type thing, and a problem
/// with `objects` things. With `nested` > 0, `deep` has one parameter and a precondition of
/// `nested` forall over things.
std::pair<fs::path, fs::path> wide_domain(const TempDir& dir, int params, int objects, int nested) {
  std::string d =
      "(define (domain wide)\n  (:requirements :strips :typing :universal-preconditions)\n"
      "  (:types thing)\n  (:predicates (mark ?x - thing) (link ?x ?y - thing))\n";
  if (params > 0) {
    d += "  (:action wide\n    :parameters (";
    for (int i = 0; i < params; ++i) d += fmt::format("?p{} ", i);
    d += "- thing)\n    :precondition (and)\n    :effect (and";
    for (int i = 0; i < params; ++i) d += fmt::format(" (mark ?p{})", i);
    d += "))\n";
  }
  if (nested > 0) {
    d += "  (:action deep\n    :parameters (?a - thing)\n    :precondition ";
    for (int i = 0; i < nested; ++i) d += fmt::format("(forall (?q{} - thing) ", i);
    d += "(not (link ?a ?q0))";
    for (int i = 0; i < nested; ++i) d += ")";
    d += "\n    :effect (mark ?a))\n";
  }
  d += ")\n";
  std::string p = "(define (problem many) (:domain wide)\n  (:objects";
  for (int i = 0; i < objects; ++i) p += fmt::format(" o{}", i);
  p += " - thing)\n  (:init)\n  (:goal (and)))\n";
  const fs::path dp = dir.path / "wide.pddl", pp = dir.path / "many.problem.pddl";
  write_text(dp, d);
  write_text(pp, p);
  return {dp, pp};
}

TEST(SafetyLimits, GroundingPastMaxActionsNamesTheSchemaAndTheCount) {
  TempDir dir;
  const auto [domain, problem] = wide_domain(dir, 12, 20, 0);
  ProcessOptions o;
  o.timeout = 60s;
  const ProcessResult r = mdesc({"ground", "--count", domain.string(), problem.string()}, o);
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("grounding action 'wide' takes more than 10000000 steps"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("4.096e+15 combinations"), std::string::npos) << r.err;
  // Within the budget the same domain grounds.
  const auto [small, small_problem] = wide_domain(dir, 3, 20, 0);
  const ProcessResult ok = mdesc({"ground", "--count", small.string(), small_problem.string()}, o);
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(ok.out, "8000\n");
}

TEST(SafetyLimits, NestedForallInAPreconditionIsBounded) {
  TempDir dir;
  const auto [domain, problem] = wide_domain(dir, 0, 20, 8);
  ProcessOptions o;
  o.timeout = 60s;
  const ProcessResult r =
      mdesc({"ground", domain.string(), problem.string(), "--max-actions", "100000"}, o);
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("grounding action 'deep' takes more than 100000 steps"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("quantifies"), std::string::npos) << r.err;
}

TEST(SafetyLimits, SimulateWithMotionThatNeverEndsStopsAtItsSampleBudget) {
  ProcessOptions o;
  o.timeout = 60s;
  for (const auto& extreme : std::vector<std::vector<std::string>>{
           {"--max-speed", "1e-300"}, {"--pause-rate", "1e300", "--pause-max", "1e300"}}) {
    std::vector<std::string> args{"simulate", kDomain,         kWorld,  "--action",
                                  kPick,      "--max-samples", "200000"};
    args.insert(args.end(), extreme.begin(), extreme.end());
    const ProcessResult r = mdesc(args, o);
    EXPECT_FALSE(r.timed_out) << extreme[0];
    EXPECT_EQ(r.exit_code, 2) << extreme[0] << ": " << r.err;
    EXPECT_NE(r.err.find("action 1 '" + kPick + "': its motion did not end within 200000 samples"),
              std::string::npos)
        << extreme[0] << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << "nothing half-written";
  }
  // The budget is on by default.
  const ProcessResult help = mdesc({"simulate", "--help"});
  EXPECT_NE(help.out.find("--max-samples UINT:UINT in [1 - 100000000]=1000000"), std::string::npos)
      << help.out;
}

TEST(SafetyLimits, AnEvalSweepPastTheRunBudgetIsRefusedBeforeItStarts) {
  std::string values;
  for (int k = 1; k <= 200; ++k) {
    if (k > 1) values += ',';
    values += std::to_string(k);
  }
  ProcessOptions o;
  o.timeout = 20s;
  const ProcessResult r = mdesc({"eval", kDomain, kWorld, kTrace, "--param", "beta=" + values,
                                 "--param", "tau=" + values, "--param", "lambda=" + values},
                                o);
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("the sweep has more than 10000 combinations"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
TEST(SafetyLimits, OutOfMemoryIsExit2WithAMessage) {
  TempDir dir;
  const auto [domain, problem] = wide_domain(dir, 8, 20, 0);
  // 256 MiB of address space, and no step limit: the grounded actions outgrow the memory.
  std::vector<std::string> argv{"/bin/sh",
                                "-c",
                                "ulimit -v 262144; exec \"$0\" \"$@\"",
                                mdesc_binary().string(),
                                "ground",
                                "--count",
                                "--max-actions",
                                "18446744073709551615",
                                domain.string(),
                                problem.string()};
  ProcessOptions o;
  o.timeout = 120s;
  const ProcessResult r = run_process(argv, o);
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.signal, 0);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("mdesc: error: out of memory"), std::string::npos) << r.err;
}
#endif

// ---- 8. inputs that would hang ------------------------------------------------------------

/// Every subcommand that reads a file, with `bad` in the place of the file it reads; the
/// kind says which argument it is (domain, world or trace).
std::vector<std::vector<std::string>> readers_of(const std::string& bad) {
  return {{"lint", bad},
          {"fmt", bad},
          {"ground", kDomain, bad},
          {"explain", kDomain, bad, kPick},
          {"simulate", kDomain, bad, "--action", kPick},
          {"score", kDomain, kWorld, bad},
          {"eval", kDomain, kWorld, bad},
          {"fit", kDomain, kWorld, bad},
          {"explain", kDomain, kWorld, kPick, "--trace", bad, "--at", "0"},
          {"live", kDomain, kWorld, "--input", "replay:" + bad}};
}

/// The readers run side by side (each may wait a few seconds before it gives up).
std::vector<ProcessResult> run_all(const std::vector<std::vector<std::string>>& commands,
                                   ProcessOptions o) {
  std::vector<std::future<ProcessResult>> runs;
  for (const auto& args : commands)
    runs.push_back(std::async(std::launch::async, [args, o] { return mdesc(args, o); }));
  std::vector<ProcessResult> results;
  for (auto& r : runs) results.push_back(r.get());
  return results;
}

std::string joined(const std::vector<std::string>& args) {
  std::string s;
  for (const auto& a : args) s += a + " ";
  return s;
}

TEST(SafetyInput, AFifoWithoutWriterIsExit2WithinSeconds) {
  TempDir dir;
  std::vector<std::vector<std::string>> commands;
  std::vector<std::string> fifos;
  for (std::size_t k = 0; k < readers_of("").size(); ++k) {
    const fs::path fifo = dir.path / fmt::format("input{}.fifo", k);
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    fifos.push_back(fifo.string());
    commands.push_back(readers_of(fifo.string())[k]);
  }
  ProcessOptions o;
  o.timeout = 30s;
  const auto start = std::chrono::steady_clock::now();
  const auto results = run_all(commands, o);
  EXPECT_LT(std::chrono::steady_clock::now() - start, 20s);
  for (std::size_t k = 0; k < results.size(); ++k) {
    const ProcessResult& r = results[k];
    EXPECT_FALSE(r.timed_out) << joined(commands[k]);
    EXPECT_EQ(r.exit_code, 2) << joined(commands[k]) << ": " << r.err;
    EXPECT_NE(r.err.find(fs::path(fifos[k]).filename().string()), std::string::npos)
        << joined(commands[k]) << ": " << r.err;
  }
}

TEST(SafetyInput, DevZeroEndsInAnError) {
  ProcessOptions o;
  o.timeout = 60s;
  const auto commands = readers_of("/dev/zero");
  const auto results = run_all(commands, o);
  for (std::size_t k = 0; k < results.size(); ++k) {
    const ProcessResult& r = results[k];
    EXPECT_FALSE(r.timed_out) << joined(commands[k]);
    EXPECT_EQ(r.exit_code, 2) << joined(commands[k]) << ": " << r.err;
    EXPECT_NE(r.err.find("/dev/zero"), std::string::npos) << joined(commands[k]) << ": " << r.err;
  }
}

// ---- 1. a failed start keeps the recording ------------------------------------------------

TEST(SafetyLive, AFailedStartLeavesAnExistingRecordingAsItWas) {
  TempDir dir;
  const fs::path rec = dir.path / "rec.trace.ndjson";
  const std::string before = read_text(kTrace).value_or("");
  ASSERT_TRUE(write_text(rec, before));
  // A typo in --input: the input cannot be opened.
  ProcessResult r = mdesc({"live", kDomain, kWorld, "--input", "replay:/nonexistent/x.trace.ndjson",
                           "--record", rec.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(read_text(rec).value_or(""), before);
  r = mdesc({"live", kDomain, kWorld, "--input", "spacenv", "--record", rec.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(read_text(rec).value_or(""), before);
  // The recording is the replay itself.
  r = mdesc(
      {"live", kDomain, kWorld, "--input", "replay:" + rec.string(), "--record", rec.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("would destroy it"), std::string::npos) << r.err;
  EXPECT_EQ(read_text(rec).value_or(""), before);
  // ... also through another name of the same file.
  const fs::path other = dir.path / "other.trace.ndjson";
  ASSERT_EQ(::link(rec.c_str(), other.c_str()), 0);
  r = mdesc(
      {"live", kDomain, kWorld, "--input", "replay:" + other.string(), "--record", rec.string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(read_text(rec).value_or(""), before);
}

// ---- 4. signals and a lost input during live ---------------------------------------------

using live::testing::Child;

/// `mdesc live` on the sim arm reading commands from a pipe, moving; returns when the output
/// shows the commanded velocity.
struct MovingLive {
  TempDir dir;
  live::testing::Pipe commands;
  Child child;
  bool moving = false;
  MovingLive() {
    child = live::testing::spawn_mdesc(
        dir, {"live", kDomain, kWorld, "--format", "ndjson", "--input-timeout", "0"},
        commands.read_fd);
    commands.write("{\"linear\":[0.05,0,0]}\n");
    moving = live::testing::wait_until(
        [&] {
          std::size_t n = 0;
          for (const auto& j : live::testing::json_lines(dir.path / "out"))
            n += j.is_object() && j.contains("linear") && j["linear"][0] == 0.05 ? 1 : 0;
          return n >= 10;
        },
        20s, 10ms);
  }
  nlohmann::json last_line() const {
    const auto lines = live::testing::json_lines(dir.path / "out");
    return lines.empty() ? nlohmann::json() : lines.back();
  }
};

TEST(SafetyLive, EveryTerminatingSignalStopsTheArmFirst) {
  for (const int sig : {SIGHUP, SIGQUIT, SIGUSR1, SIGALRM, SIGTERM, SIGINT}) {
    MovingLive live;
    ASSERT_TRUE(live.moving) << strsignal(sig) << ": "
                             << live::testing::slurp(live.dir.path / "err");
    live.child.signal(sig);
    EXPECT_EQ(live::testing::exit_code(live.child, 10s), 128 + sig)
        << strsignal(sig) << ": " << live::testing::slurp(live.dir.path / "err");
    const nlohmann::json last = live.last_line();
    EXPECT_EQ(last["linear"], nlohmann::json::parse("[0,0,0]")) << strsignal(sig);
    EXPECT_EQ(last["faults"][0], "stop-requested") << strsignal(sig);
  }
}

TEST(SafetyLive, AnUnreadableStandardInputStopsTheArmAndIsExit2) {
  TempDir dir;
  // Descriptor 0 closed: poll() says POLLNVAL, a read error that never goes away.
  std::vector<std::string> argv{
      "/bin/sh",    "-c",       "exec \"$0\" \"$@\" <&- 2>\"$MDESC_TEST_ERR\"",
      MDESC_BINARY, "live",     kDomain,
      kWorld,       "--format", "ndjson"};
  Child c = Child::spawn(argv, {"MDESC_TEST_ERR=" + (dir.path / "err").string(), "NO_COLOR=1"},
                         MDESC_SOURCE_DIR, dir.path / "out");
  EXPECT_EQ(live::testing::exit_code(c, 20s), 2) << live::testing::slurp(dir.path / "err");
  const std::string err = live::testing::slurp(dir.path / "err");
  EXPECT_NE(err.find("mdesc: error: input lost: cannot read <stdin>"), std::string::npos) << err;
  const auto lines = live::testing::json_lines(dir.path / "out");
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.back()["linear"], nlohmann::json::parse("[0,0,0]"));
}

TEST(SafetyLive, TheEndOfThePipedInputEndsTheRunWithZeroVelocity) {
  MovingLive live;
  ASSERT_TRUE(live.moving) << live::testing::slurp(live.dir.path / "err");
  live.commands.close_write();
  EXPECT_EQ(live::testing::exit_code(live.child, 10s), 0)
      << live::testing::slurp(live.dir.path / "err");
  EXPECT_NE(live::testing::slurp(live.dir.path / "err").find("input ended: end of <stdin>"),
            std::string::npos);
  EXPECT_EQ(live.last_line()["linear"], nlohmann::json::parse("[0,0,0]"));
}

TEST(SafetyLive, AGapInAReplayZeroesTheArmAfterTheInputTimeout) {
  TempDir dir;
  // 0.3 s of motion, a 1 s gap, 0.3 s of motion.
  const auto lines = live::testing::read_lines(kTrace);
  const fs::path trace = dir.path / "gap.trace.ndjson";
  {
    std::ofstream out(trace);
    out << lines.at(0) << '\n';
    for (int i = 0; i < 60; ++i) {
      nlohmann::json j = nlohmann::json::parse(lines.at(251 + static_cast<std::size_t>(i)));
      j["t"] = i < 30 ? i * 0.01 : 1.3 + (i - 30) * 0.01;
      out << j.dump() << '\n';
    }
  }
  ProcessOptions o;
  o.timeout = 30s;
  const ProcessResult r = mdesc({"live", kDomain, kWorld, "--input", "replay:" + trace.string(),
                                 "--format", "ndjson", "--input-timeout", "0.2"},
                                o);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::size_t silent_zero = 0, moving_in_gap = 0;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);) {
    const auto j = nlohmann::json::parse(line, nullptr, false);
    if (!j.is_object()) continue;
    const double t = j["t"].get<double>();
    const bool zero = j["linear"] == nlohmann::json::parse("[0,0,0]");
    const auto& f = j["faults"];
    const bool silent = std::find(f.begin(), f.end(), "input-silent") != f.end();
    if (t > 0.6 && t < 1.2) {
      moving_in_gap += zero ? 0 : 1;
      silent_zero += zero && silent ? 1 : 0;
    }
  }
  EXPECT_EQ(moving_in_gap, 0u) << "the arm kept the last command through the gap";
  EXPECT_GT(silent_zero, 30u);
}

}  // namespace
}  // namespace mdesc::testing

namespace mdesc::testing {
namespace {

// ---- 6. untrusted text never reaches the terminal raw --------------------------------------

/// Where `s` holds a byte sequence a terminal would act on: a C0 control other than newline
/// and tab, DEL, a C1 control (UTF-8 or a lone 8-bit byte), a bidi override; npos when none.
std::size_t raw_control_at(const std::string& s) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto b = static_cast<unsigned char>(s[i]);
    const auto next = i + 1 < s.size() ? static_cast<unsigned char>(s[i + 1]) : 0;
    if ((b < 0x20 && b != '\n' && b != '\t') || b == 0x7f) return i;
    if (b == 0xc2 && next >= 0x80 && next <= 0x9f) return i;
    if (b >= 0x80 && b <= 0x9f && (i == 0 || static_cast<unsigned char>(s[i - 1]) < 0x80)) return i;
    if (b == 0xe2 && next == 0x80 && i + 2 < s.size() &&
        static_cast<unsigned char>(s[i + 2]) == 0xae)
      return i;
  }
  return std::string::npos;
}

std::string shown(const std::string& s) {
  std::string out;
  for (unsigned char c : s)
    out +=
        (c < 0x20 || c >= 0x7f) && c != '\n' ? fmt::format("<{:02x}>", c) : std::string(1, char(c));
  return out;
}

// Text that would take over a terminal: an SGR colour, an OSC window title ended by BEL, a C1
// CSI, a bidi override. Names in domains, problems and worlds cannot carry it (lint's MD0019
// refuses them), so it reaches the renderers through what no check can refuse: file names,
// command-line arguments, and values a trace names that turn out to be wrong.
const std::string kEvil =
    "\x1b[31m\xc2\x9b"
    "2J\xe2\x80\xae";
const std::string kEvilJson = "\\u001b[31m\\u009b2J\\u202e";

struct EvilInputs {
  TempDir dir;
  fs::path domain, world, trace, missing, bad_world;
  EvilInputs() {
    domain = dir.path / ("kit" + kEvil + "chen.pddl");
    world = dir.path / ("w\x1b]0;title\x07.world.json");
    trace = dir.path / ("t\xc2\x9b"
                        "2J.trace.ndjson");
    missing = dir.path / ("no\x1b[2J"
                          "file\x9b.pddl");
    bad_world = dir.path / "bad.world.json";
    EXPECT_TRUE(write_text(domain, read_text(kDomain).value_or("")));
    const std::string w = read_text(kWorld).value_or("");
    EXPECT_TRUE(write_text(world, w));
    std::string bad = w;
    for (std::size_t at; (at = bad.find("sponge1")) != std::string::npos;)
      bad.replace(at, 7, "sp" + kEvilJson);
    EXPECT_TRUE(write_text(bad_world, bad));
    // Three seconds of the kitchen trace: its first label and a commit at 2 s name actions
    // that do not exist, with the escape sequences in their names.
    std::istringstream in(read_text(kTrace).value_or(""));
    std::string line, t = "{\"mdesc_trace\":1,\"period\":0.01}\n";
    std::getline(in, line);
    for (int k = 0; k < 300 && std::getline(in, line); ++k) {
      if (k == 0)
        line = replace_all(line, "\"label\":null",
                           "\"label\":\"pick sp" + kEvilJson + " table1 jaco\"");
      t += line + "\n";
      if (k == 200) t += "{\"t\":2.005,\"commit\":\"pick " + kEvilJson + " table1 jaco\"}\n";
    }
    EXPECT_TRUE(write_text(trace, t));
  }
  static std::string replace_all(std::string s, const std::string& from, const std::string& to) {
    for (std::size_t at = 0; (at = s.find(from, at)) != std::string::npos; at += to.size())
      s.replace(at, from.size(), to);
    return s;
  }
};

void expect_escaped(const ProcessResult& r, const std::string& what,
                    const std::string& shows = "\\u001b") {
  const std::string both = r.out + r.err;
  const auto at = raw_control_at(both);
  EXPECT_EQ(at, std::string::npos) << what << ": raw control at byte " << at << ":\n"
                                   << shown(both);
  EXPECT_NE(both.find(shows), std::string::npos) << what << ": the escape is not shown at all:\n"
                                                 << shown(both);
  EXPECT_EQ(r.signal, 0) << what;
  EXPECT_FALSE(r.timed_out) << what;
}

TEST(SafetyText, NamesLabelsAndPathsAreEscapedInEveryRenderer) {
  EvilInputs in;
  const std::string d = in.domain.string(), w = in.world.string(), t = in.trace.string();
  const std::string evil_pick = "pick sponge1" + kEvil + " table1 jaco";
  const std::vector<std::vector<std::string>> commands = {
      {"ground", d, w, "--schema", "pick" + kEvil},
      {"ground", d, w, "--schema", "pick" + kEvil, "--format", "json"},
      {"score", d, w, t},
      {"score", d, w, t, "--format", "ndjson"},
      {"score", d, w, t, "--format", "csv"},
      {"explain", d, w, evil_pick},
      {"explain", d, w, evil_pick, "--format", "json"},
      {"explain", d, w, kPick, "--trace", t, "--at", "1.0"},
      {"eval", d, w, t},
      {"eval", d, w, t, "--format", "csv"},
      {"eval", d, w, t, "--format", "json"},
      {"fit", d, w, t},
      {"simulate", d, w, "--action", evil_pick},
      {"live", d, w, "--input", "replay:" + t, "--rate", "1000"},
      {"live", d, w, "--input", "replay:" + t, "--rate", "1000", "--format", "ndjson"},
  };
  for (const auto& c : commands) expect_escaped(mdesc(c), joined(c));
  // lint refuses such names in a world, and shows them escaped.
  const ProcessResult lint = mdesc({"lint", kDomain, in.bad_world.string()});
  EXPECT_EQ(lint.exit_code, 1) << lint.err;
  expect_escaped(lint, "lint", "[MD0019]");
  // A file name: every subcommand that reads one names it in its message.
  const std::string missing = in.missing.string();
  for (const std::vector<std::string>& c :
       std::vector<std::vector<std::string>>{{"lint", missing},
                                             {"fmt", missing},
                                             {"ground", missing, kWorld},
                                             {"score", kDomain, kWorld, missing},
                                             {"eval", kDomain, kWorld, missing},
                                             {"explain", missing, kWorld, "x"},
                                             {"simulate", missing, kWorld, "--action", "x"},
                                             {"fit", kDomain, kWorld, missing}}) {
    const ProcessResult r = mdesc(c);
    EXPECT_EQ(r.exit_code, 2) << c.front() << ": " << shown(r.err);
    // Escaped as every message is (a failure's too: cli's input_error).
    expect_escaped(r, joined(c), "\\u001b[2J");
  }
}

TEST(SafetyText, FmtAndFixKeepTheUsersOwnBytes) {
  // Source text printed back (fmt, lint --fix -) is the user's own file: byte-exact, a tab
  // and a form feed in a comment included.
  const std::string domain = "(define (domain d) ; a\tcom\fment\n  (:predicates (p)))\n";
  ProcessOptions options;
  options.stdin_text = domain;
  const ProcessResult f = mdesc({"fmt", "-"}, options);
  ASSERT_EQ(f.exit_code, 0) << f.err;
  EXPECT_NE(f.out.find("a\tcom\fment"), std::string::npos) << shown(f.out);
}

}  // namespace
}  // namespace mdesc::testing
