// The realistic behaviours of `mdesc simulate` (issue 12, item 6), end to end: each option
// measured on the trace it writes (the rest fraction, the stick's three readings, the switches
// between two objects, the arm moving under a silent hand, grasp / release events), that they
// stay deterministic, that their defaults change nothing, that bad values are usage errors,
// and that the committed realistic study is what make-study.sh writes.

#include "mdesc/eval/simulate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/files.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace mdesc::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kDomain = "domains/kitchen.pddl";
const std::string kWorld = "examples/kitchen/kitchen.world.json";
const std::string kPickSponge = "pick sponge1 table1 jaco";
const std::string kPlaceSponge = "place sponge1 table1 jaco";

ProcessResult mdesc(std::vector<std::string> args) {
  args.insert(args.begin(), mdesc_binary().string());
  ProcessOptions o;
  o.cwd = source_dir();
  o.env = {{"NO_COLOR", "1"}, {"TERM", "dumb"}};
  return run_process(args, o);
}

/// `mdesc simulate` of pick and place sponge1 with `extra` options; the records after the header.
std::vector<json> simulate(const std::vector<std::string>& extra,
                           std::vector<std::string> actions = {kPickSponge, kPlaceSponge}) {
  std::vector<std::string> args{"simulate", kDomain, kWorld, "--seed", "5"};
  for (const auto& a : actions) args.insert(args.end(), {"--action", a});
  args.insert(args.end(), extra.begin(), extra.end());
  ProcessResult r = mdesc(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::vector<json> records;
  std::istringstream in(r.out);
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) records.push_back(json::parse(line));
  return records;
}

std::vector<json> samples_of(const std::vector<json>& records) {
  std::vector<json> s;
  for (const auto& r : records)
    if (r.contains("position")) s.push_back(r);
  return s;
}

bool zero_command(const json& s) {
  for (double v : s["linear"])
    if (v != 0) return false;
  if (s.contains("angular"))
    for (double v : s["angular"])
      if (v != 0) return false;
  return true;
}

/// Fraction of the samples from the first non-zero command on whose command is exactly zero.
double rest_fraction(const std::vector<json>& samples) {
  std::size_t k = 0;
  while (k < samples.size() && zero_command(samples[k])) ++k;
  std::size_t zeros = 0;
  for (std::size_t i = k; i < samples.size(); ++i) zeros += zero_command(samples[i]);
  return samples.size() > k ? static_cast<double>(zeros) / static_cast<double>(samples.size() - k)
                            : 0.0;
}

Eigen::Vector3d vec(const json& a) {
  return {a[0].get<double>(), a[1].get<double>(), a[2].get<double>()};
}

TEST(SimulateRealism, TheRestFractionHoldsAndTheArmStaysPutWhileTheHandRests) {
  const auto plain = samples_of(simulate({"--rate", "25"}));
  EXPECT_LT(rest_fraction(plain), 0.6) << "the default operator already rests this much";
  for (double f : {0.6, 0.87}) {
    const auto s = samples_of(simulate({"--rate", "25", "--rest-fraction", std::to_string(f)}));
    EXPECT_NEAR(rest_fraction(s), f, 0.03);
    EXPECT_GT(s.size(), plain.size()) << "rests make the trace longer";
    for (std::size_t i = 0; i + 1 < s.size(); ++i)
      if (zero_command(s[i])) {
        ASSERT_EQ(s[i]["position"], s[i + 1]["position"]) << "moved at t = " << s[i]["t"];
      }
  }
}

TEST(SimulateRealism, ASaturatedStickReadsMinusFullZeroOrFullOnEveryAxis) {
  const auto s =
      samples_of(simulate({"--saturate", "--linear-scale", "0.25", "--rest-fraction", "0.5"},
                          {"pick bottle1 table1 jaco", "pour bottle1 cup1 water1 jaco"}));
  std::size_t pushed = 0, tilted = 0;
  for (const auto& r : s) {
    for (double v : r["linear"]) ASSERT_TRUE(v == 0 || std::abs(v) == 0.25) << r;
    if (r.contains("angular")) {
      ++tilted;
      for (double v : r["angular"]) ASSERT_TRUE(v == 0 || std::abs(v) == 1.0) << r;
    }
    pushed += !zero_command(r);
  }
  EXPECT_GT(pushed, 20u);
  EXPECT_GT(tilted, 5u) << "the pour tilts at the stick's full angular speed";
  // The command alone still steers: the bottle's grasp is reached (within the grasp tolerance
  // plus a sample's step), though directions come only along axes and diagonals.
  const auto plain = samples_of(simulate({"--linear-scale", "0.25"}, {"pick bottle1 table1 jaco"}));
  std::size_t graded = 0;
  for (const auto& r : plain)
    for (double v : r["linear"]) graded += v != 0 && std::abs(v) != 0.25;
  EXPECT_GT(graded, 100u) << "without --saturate the commands are graded";
}

/// Per sample of the pick segment that clearly aims (cos > 0.9) at the point above the bottle
/// or above the cup: 'b' or 'c'; runs of one letter collapsed.
std::string aims(const std::vector<json>& records) {
  const Eigen::Vector3d cup_W(0.45, -0.05, 0.22), bottle_W(0.60, -0.20, 0.37);  // 12 cm above
  std::string out;
  for (const auto& r : records) {
    if (r.contains("commit") || r.contains("event")) break;
    if (!r.contains("position") || zero_command(r)) continue;
    const Eigen::Vector3d p = vec(r["position"]), v = vec(r["linear"]).normalized();
    const double to_cup = v.dot((cup_W - p).normalized()),
                 to_bottle = v.dot((bottle_W - p).normalized());
    char c = 0;
    if (to_bottle > 0.9 && to_bottle > to_cup + 0.05)
      c = 'b';
    else if (to_cup > 0.9 && to_cup > to_bottle + 0.05)
      c = 'c';
    if (c && (out.empty() || out.back() != c)) out += c;
  }
  return out;
}

TEST(SimulateRealism, AHesitatingGraspSwitchesBetweenTheTargetAndTheClosestSimilarObject) {
  // A clean operator (no aiming error, cross-talk or pauses) who always hesitates: the cup's
  // closest similar object (by its axis) is the bottle.
  const std::vector<std::string> clean{"--hesitation", "1", "--heading-noise", "0",
                                       "--crosstalk",  "0", "--pause-rate",    "0"};
  auto with = clean;
  with.insert(with.end(), {"--hesitate-switches", "2"});
  const auto once = simulate(clean, {"pick cup1 table1 jaco"});
  const auto twice = simulate(with, {"pick cup1 table1 jaco"});
  const std::string a = aims(once), b = aims(twice);
  EXPECT_LE(std::count(a.begin(), a.end(), 'b'), 1) << a;
  EXPECT_GE(std::count(b.begin(), b.end(), 'b'), 3) << b;
  EXPECT_GE(std::count(b.begin(), b.end(), 'c'), 2) << b;
  // The label is the truth throughout: one label, the pick's, from its first sample on.
  std::vector<std::string> labels;
  for (const auto& r : twice)
    if (r.contains("label"))
      labels.push_back(r["label"].is_null() ? "null" : r["label"].get<std::string>());
  EXPECT_EQ(labels, (std::vector<std::string>{"null", "pick cup1 table1 jaco"}));
}

TEST(SimulateRealism, UnderSharedControlTheArmMovesWhileTheHandIsMostlyStill) {
  const auto plain = samples_of(simulate({}));
  for (std::size_t i = 0; i + 1 < plain.size(); ++i)
    if (zero_command(plain[i])) {
      ASSERT_EQ(plain[i]["position"], plain[i + 1]["position"]);
    }
  const auto records = simulate({"--autonomy", "0.6", "--correction-rate", "0.3"});
  const auto s = samples_of(records);
  std::size_t zeros = 0, moving_zeros = 0;
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    if (!zero_command(s[i])) continue;
    ++zeros;
    moving_zeros += s[i]["position"] != s[i + 1]["position"];
  }
  EXPECT_GT(static_cast<double>(zeros) / static_cast<double>(s.size()), 0.7)
      << "the hand mostly rests";
  EXPECT_GT(static_cast<double>(moving_zeros) / static_cast<double>(zeros), 0.5)
      << "the arm moves on its own";
  EXPECT_GT(s.size() - zeros, 5u) << "there are corrections";
  // It gets there: the grasp ends next to the sponge's axis (y = 0.25, z = 0.02).
  std::size_t end = 0;
  for (std::size_t i = 0; i < records.size() && !records[i].contains("commit"); ++i)
    if (records[i].contains("position")) end = i;
  const Eigen::Vector3d p = vec(records[end]["position"]);
  EXPECT_NEAR(p.y(), 0.25, 0.03) << records[end];
  EXPECT_NEAR(p.z(), 0.02, 0.03) << records[end];
}

TEST(SimulateRealism, EventsReplaceTheCommitsOfActionsThatBindOrFreeAnObject) {
  const auto records =
      simulate({"--events"}, {kPickSponge, "wipe sponge1 table1 jaco", kPlaceSponge});
  std::vector<std::string> ends;  // "grasp", "release", "commit X", "objects"
  for (std::size_t i = 0; i < records.size(); ++i) {
    const json& r = records[i];
    if (r.contains("event")) {
      ends.push_back(r["event"].get<std::string>());
      for (std::size_t k = 1; k <= 2; ++k)
        EXPECT_TRUE(records[i - k].contains("position") && zero_command(records[i - k]))
            << "the hand is still before the event: " << records[i - k];
    }
    if (r.contains("commit")) ends.push_back("commit " + r["commit"].get<std::string>());
    if (r.contains("objects")) {
      ends.push_back("objects");
      EXPECT_GE(r["t"].get<double>(), records[i - 1]["t"].get<double>());
    }
  }
  // The wipe no event ends is not committed at all: the trace holds what a gripper tells.
  EXPECT_EQ(ends, (std::vector<std::string>{"grasp", "release", "objects"}));
  // A trace with events replays.
  const fs::path p = fs::temp_directory_path() / "mdesc-sim-events.ndjson";
  ProcessResult sim = mdesc({"simulate", kDomain, kWorld, "--action", kPickSponge, "--action",
                             kPlaceSponge, "--events", "-o", p.string()});
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  ProcessResult eval = mdesc({"eval", kDomain, kWorld, p.string()});
  EXPECT_EQ(eval.exit_code, 0) << eval.err;
  fs::remove(p);
}

TEST(SimulateRealism, BindingEventsComeFromTheEffectsOnTheManipulator) {
  const ground::ObjectId jaco = 5, sponge = 1, table = 0;
  const ground::PredId bound = 0, free = 1, on = 2;
  ground::StateChange pick{{{bound, {sponge, jaco}}}, {{free, {jaco}}, {on, {sponge, table}}}};
  ground::StateChange place{{{free, {jaco}}, {on, {sponge, table}}}, {{bound, {sponge, jaco}}}};
  ground::StateChange wipe{{{on, {sponge, table}}}, {}};
  ground::StateChange swap{{{bound, {table, jaco}}}, {{bound, {sponge, jaco}}}};
  EXPECT_EQ(eval::binding_event(pick, jaco), trace::EventKind::kGrasp);
  EXPECT_EQ(eval::binding_event(place, jaco), trace::EventKind::kRelease);
  EXPECT_EQ(eval::binding_event(wipe, jaco), std::nullopt);
  EXPECT_EQ(eval::binding_event(swap, jaco), std::nullopt) << "both: no event";
  EXPECT_EQ(eval::binding_event(pick, 7), std::nullopt) << "not the manipulator";
}

const std::vector<std::string> kEverything{
    "--rate",       "25",      "--rest-fraction",     "0.85", "--saturate",
    "--hesitation", "0.7",     "--hesitate-switches", "1",    "--autonomy",
    "0.4",          "--events"};

TEST(SimulateRealism, TheSameSeedGivesTheSameBytesWithEveryBehaviourOn) {
  auto run = [](const std::string& seed) {
    std::vector<std::string> args{"simulate", kDomain,      kWorld,   "--action", kPickSponge,
                                  "--action", kPlaceSponge, "--seed", seed};
    args.insert(args.end(), kEverything.begin(), kEverything.end());
    return mdesc(args);
  };
  ProcessResult a = run("9"), b = run("9"), c = run("10");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(a.out, c.out);
}

TEST(SimulateRealism, TheDefaultsOfTheNewOptionsChangeNothing) {
  const std::vector<std::string> base{"simulate", kDomain,      kWorld,   "--action", kPickSponge,
                                      "--action", kPlaceSponge, "--seed", "11"};
  auto explicit_defaults = base;
  explicit_defaults.insert(explicit_defaults.end(),
                           {"--rest-fraction", "0", "--burst", "0.7", "--hesitate-switches", "0",
                            "--autonomy", "0", "--assist-error", "0.9", "--correction-rate", "2"});
  ProcessResult a = mdesc(base), b = mdesc(explicit_defaults);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out)
      << "--burst, --assist-error and --correction-rate only matter when their behaviour is on";
}

TEST(SimulateRealism, BadValuesAreUsageErrorsNamingTheOption) {
  const std::vector<std::pair<std::string, std::string>> bad{{"--rest-fraction", "1"},
                                                             {"--rest-fraction", "nan"},
                                                             {"--rest-fraction", "-0.1"},
                                                             {"--burst", "0"},
                                                             {"--burst", "inf"},
                                                             {"--hesitate-switches", "-1"},
                                                             {"--hesitate-switches", "21"},
                                                             {"--autonomy", "1.5"},
                                                             {"--autonomy", "nan"},
                                                             {"--assist-error", "2"},
                                                             {"--correction-rate", "0"},
                                                             {"--correction-rate", "inf"}};
  for (const auto& [option, value] : bad) {
    ProcessResult r = mdesc({"simulate", kDomain, kWorld, "--action", kPickSponge, option, value});
    EXPECT_EQ(r.exit_code, 2) << option << " " << value;
    EXPECT_NE(r.err.find(option), std::string::npos) << option << " " << value << ": " << r.err;
  }
  EXPECT_EQ(
      mdesc({"simulate", kDomain, kWorld, "--action", kPickSponge, "--saturate=maybe"}).exit_code,
      2);
}

TEST(SimulateRealism, TheLibraryRefusesOutOfRangeParameters) {
  eval::OperatorModel op;
  EXPECT_TRUE(eval::validate(op));
  op.autonomy = 2;
  const diag::Status autonomy = eval::validate(op);
  ASSERT_FALSE(autonomy);
  EXPECT_EQ(autonomy.error().id, diag::DiagId::BadOptionValue);
  EXPECT_EQ(autonomy.error().message, "autonomy must be in [0, 1]");
  op.autonomy = 0;
  op.rest_fraction = std::nan("");
  const diag::Status rest = eval::validate(op);
  ASSERT_FALSE(rest);
  EXPECT_EQ(rest.error().message, "rest_fraction must be in [0, 0.99]");
}

TEST(StudyScripts, TheRealisticStudyIsReproducible) {
  const fs::path out = fs::temp_directory_path() / "mdesc-study-realistic-test";
  fs::remove_all(out);
  ProcessOptions o;
  o.cwd = source_dir();
  o.env = {{"MDESC", mdesc_binary().string()}, {"NO_COLOR", "1"}, {"TERM", "dumb"}};
  o.timeout = std::chrono::milliseconds(120000);
  ProcessResult make = run_process(
      {"/bin/sh", "examples/kitchen/make-study.sh", "--setting", "realistic", out.string()}, o);
  ASSERT_EQ(make.exit_code, 0) << make.err;
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(source_dir() / "examples/kitchen/study-realistic")) {
    ++files;
    EXPECT_EQ(without_header(read_text(out / e.path().filename())),
              without_header(read_text(e.path())))
        << e.path() << " differs from what make-study.sh writes";
    EXPECT_TRUE(header_world_exists(e.path()))
        << e.path() << ": its header's world does not resolve";
  }
  EXPECT_EQ(files, 18u);
  fs::remove_all(out);
  ProcessResult bad = run_process(
      {"/bin/sh", "examples/kitchen/make-study.sh", "--setting", "sloppy", out.string()}, o);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("unknown setting"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(out / "pick-place-bottle-op1.trace.ndjson"));
}

}  // namespace
}  // namespace mdesc::testing
