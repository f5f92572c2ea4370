// `mdesc ground` and `mdesc schema` as a user runs them: outputs, formats, exit codes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/files.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace mdesc::testing {
namespace {

ProcessResult mdesc(std::vector<std::string> args, const std::string& stdin_text = {}) {
  args.insert(args.begin(), mdesc_binary().string());
  ProcessOptions options;
  options.cwd = source_dir();
  options.env = {{"NO_COLOR", "1"}, {"TERM", "dumb"}};
  options.stdin_text = stdin_text;
  return run_process(args, options);
}

const std::string kDomain = "domains/kitchen.pddl";
const std::string kWorld = "examples/kitchen/kitchen.world.json";
const std::string kProblem = "examples/kitchen/kitchen.problem.pddl";
const std::string kGeometry = "examples/kitchen/kitchen.geometry.json";

// The bundled problem with its geometry file is the same scene as the bundled world: the same
// actions, and the same geometry (every cost of every feasible action of a recorded trace
// comes out the same).
TEST(GroundCli, KitchenProblemAndItsGeometryAreTheSameSceneAsTheWorld) {
  const std::string trace = "examples/kitchen/pick-sponge.trace.ndjson";
  auto from_world = mdesc({"score", kDomain, kWorld, trace, "--format", "ndjson", "--top", "0"});
  auto from_problem = mdesc({"score", kDomain, kProblem, trace, "--geometry", kGeometry, "--format",
                             "ndjson", "--top", "0"});
  ASSERT_EQ(from_world.exit_code, 0) << from_world.err;
  ASSERT_EQ(from_problem.exit_code, 0) << from_problem.err;
  ASSERT_GT(from_world.out.size(), 1000u);
  EXPECT_EQ(from_problem.out, from_world.out);
  // The problem's own '; geometry:' block, without a second file, is the same scene again.
  auto self_contained =
      mdesc({"score", kDomain, kProblem, trace, "--format", "ndjson", "--top", "0"});
  ASSERT_EQ(self_contained.exit_code, 0) << self_contained.err;
  EXPECT_EQ(self_contained.out, from_world.out);
}

TEST(GroundCli, KitchenExamplesInEveryFormat) {
  auto r = mdesc({"ground", kDomain, kWorld});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
            "(pick bottle1 table1 jaco)\n(pick cup1 table1 jaco)\n(pick sponge1 table1 jaco)\n");
  EXPECT_EQ(r.err, "");

  r = mdesc({"ground", kDomain, kProblem, "--geometry", kGeometry, "--reachable"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out,
            "(pick bottle1 table1 jaco)\n(pick cup1 table1 jaco)\n(pick sponge1 table1 jaco)\n"
            "(place bottle1 table1 jaco)\n(place cup1 table1 jaco)\n(place sponge1 table1 jaco)\n"
            "(pour bottle1 cup1 water1 jaco)\n(wipe sponge1 table1 jaco)\n");

  r = mdesc({"ground", kDomain, kWorld, "--reachable", "--count"});
  EXPECT_EQ(r.out, "8\n");
  r = mdesc({"ground", kDomain, kWorld, "--reachable", "--schema", "place", "--format", "csv"});
  EXPECT_EQ(r.out,
            "action,arguments\nplace,bottle1 table1 jaco\nplace,cup1 table1 jaco\n"
            "place,sponge1 table1 jaco\n");
  r = mdesc({"ground", kDomain, kWorld, "--format", "ndjson", "--schema", "PICK"});
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')),
            R"({"action":"pick","arguments":["bottle1","table1","jaco"]})");
  r = mdesc({"ground", kDomain, kWorld, "--format", "json"});
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["mode"], "applicable");
  EXPECT_EQ(doc["count"], 3);
  EXPECT_EQ(doc["actions"][2]["arguments"][0], "sponge1");
  r = mdesc({"ground", kDomain, kWorld, "--format", "json", "--count", "--reachable"});
  EXPECT_EQ(nlohmann::json::parse(r.out), (nlohmann::json{{"mode", "reachable"}, {"count", 8}}));
  r = mdesc({"ground", kDomain, "-"}, *read_text(source_dir() / kWorld));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.size(), 78u);
}

TEST(GroundCli, AClosedReachableGateInMotionExcludesTheAction) {
  // `touch far` is applicable symbolically, but its :motion gate (reachable ?c top) is closed:
  // the cup stands 2 m away, outside the 0.9 m sphere. score, explain and eval exclude it;
  // ground must agree. --reachable keeps it: the cup may be moved within reach later.
  const std::string domain = "tests/ground/data/motion-gate/gate.pddl";
  const std::string world = "tests/ground/data/motion-gate/gate.world.json";
  auto r = mdesc({"ground", domain, world});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "(touch near jaco)\n");
  r = mdesc({"ground", domain, world, "--count"});
  EXPECT_EQ(r.out, "1\n");
  r = mdesc({"ground", domain, world, "--reachable"});
  EXPECT_EQ(r.out, "(touch far jaco)\n(touch near jaco)\n");
  // What the engine chooses among: explain says the same of `far`.
  r = mdesc({"explain", domain, world, "touch far jaco"});
  EXPECT_NE(r.out.find("out of the arm's reach"), std::string::npos) << r.out << r.err;
}

TEST(GroundCli, InputErrorsExitTwoWithALocation) {
  auto r = mdesc({"ground", kDomain, kWorld, "--schema", "pik"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "mdesc: error: the domain has no action 'pik'; did you mean 'pick'? [MD0900]\n");

  r = mdesc({"ground", kDomain, "-"}, R"J({"objects": [{"name": "s", "type": "spnge"}],
 "init": ["(free s)"]})J");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("<stdin>:1:36: error: /objects/0/type: object 's' has the unknown type "
                       "'spnge' [MD0604]"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("note: did you mean 'sponge'?"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");

  r = mdesc({"ground", kDomain, "-"}, "{\"objects\": [}");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("<stdin>:1:14: error: invalid JSON"), std::string::npos) << r.err;

  r = mdesc({"ground", kDomain, "no/such/world.json"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cannot read 'no/such/world.json'"), std::string::npos) << r.err;

  r = mdesc({"ground", kDomain, kWorld, "--format", "yaml"});
  EXPECT_EQ(r.exit_code, 2);
}

TEST(GroundCli, NumericFluentsAreOneClearError) {
  const std::string domain = R"((define (domain fuel) (:requirements :strips :numeric-fluents)
  (:predicates (at ?x)) (:functions (fuel))
  (:action go :parameters (?x) :precondition (> (fuel) 0) :effect (at ?x))))";
  const auto path = std::filesystem::temp_directory_path() / "mdesc-ground-fuel.pddl";
  { std::ofstream(path) << domain; }
  const auto r = mdesc({"ground", path.string(), "-"},
                       "(define (problem p) (:domain fuel) (:objects a) (:init (= (fuel) 1)))");
  std::filesystem::remove(path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(":3:46: error: numeric fluents: the comparison (> ...) cannot be grounded"),
            std::string::npos)
      << r.err;
}

TEST(SchemaCli, PrintsTheShippedSchemas) {
  for (const char* which : {"world", "trace"}) {
    const auto r = mdesc({"schema", which});
    EXPECT_EQ(r.exit_code, 0);
    const auto file = read_text(source_dir() / "schemas" / (std::string(which) + ".schema.json"));
    ASSERT_TRUE(file);
    EXPECT_EQ(r.out, *file);
    EXPECT_TRUE(nlohmann::json::accept(r.out));
  }
  EXPECT_EQ(mdesc({"schema", "plan"}).exit_code, 2);
}

TEST(SchemaCli, ExamplesValidateAgainstTheSchema) {
  // Uses Python's jsonschema where installed (a full draft 2020-12 validator).
  const auto probe = run_process({"/usr/bin/env", "python3", "-c", "import jsonschema"}, {});
  if (probe.exit_code != 0) GTEST_SKIP() << "python3 jsonschema not installed";
  const std::string script =
      "import json, sys, jsonschema\n"
      "schema = json.load(open(sys.argv[1]))\n"
      "for f in sys.argv[2:]:\n"
      "    jsonschema.validate(json.load(open(f)), schema)\n"
      "bad = {'objects': [{'name': 'x', 'attributes': {'a': {'line': [[0, 0, 0]]}}}]}\n"
      "try:\n"
      "    jsonschema.validate(bad, schema)\n"
      "    sys.exit('a one-point line passed')\n"
      "except jsonschema.ValidationError:\n"
      "    pass\n";
  const auto root = source_dir();
  ProcessOptions options;
  const auto r = run_process(
      {"/usr/bin/env", "python3", "-c", script, (root / "schemas/world.schema.json").string(),
       (root / kWorld).string(), (root / kGeometry).string()},
      options);
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

}  // namespace
}  // namespace mdesc::testing
