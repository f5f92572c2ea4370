// Reading and validating worlds: every issue names its JSON path (or PDDL range) and says
// what is wrong.
#include <gtest/gtest.h>

#include <limits>
#include <nlohmann/json.hpp>

#include "ground/fixture.hpp"
#include "mdesc/world/json_pointer.hpp"
#include "support/files.hpp"
#include "support/paths.hpp"

namespace mdesc::testing {
namespace {

using diag::DiagId;

const char* kKitchen = R"(
(define (domain kitchen)
  (:requirements :strips :typing :negative-preconditions :motion-descriptors)
  (:types graspable surface manipulator liquid - object
          sponge bottle cup - graspable  table - surface)
  (:predicates (free ?m - manipulator) (bound ?o - graspable ?m - manipulator)
               (on ?o - graspable ?s - surface) (clean ?t - table) (empty ?c - cup)
               (contains ?c - graspable ?l - liquid))
  (:attributes (axis ?o - graspable) - line (roi ?s - surface) - plane
               (pouring-frame ?c - cup) - frame (top ?c - cup) - point)
  (:action pick
    :parameters (?o - graspable ?s - surface ?m - manipulator)
    :precondition (and (free ?m) (on ?o ?s))
    :effect (and (bound ?o ?m) (not (on ?o ?s)) (not (free ?m)))
    :motion (and (perpendicular-to ?o axis) (direction-of ?o axis)))
  (:action pour
    :parameters (?b - bottle ?c - cup ?l - liquid ?m - manipulator)
    :precondition (and (bound ?b ?m) (contains ?b ?l) (empty ?c) (reachable ?c top))
    :effect (and (contains ?c ?l) (not (empty ?c)))
    :motion (direction-of ?c pouring-frame)))
)";

/// A valid world; tests replace parts of it.
nlohmann::json good_world() {
  return nlohmann::json::parse(R"J({
    "domain": "kitchen", "frame": "base_link",
    "objects": [
      {"name": "sponge1", "type": "sponge",
       "attributes": {"axis": {"line": [[0.5, 0.2, 0.0], [0.5, 0.2, 0.04]]}}},
      {"name": "table1", "type": "table",
       "attributes": {"roi": {"plane": [[0.3, -0.3, 0], [0.3, 0.3, 0], [0.8, 0.3, 0]]}}},
      {"name": "cup1", "type": "cup",
       "attributes": {"axis": {"line": [[0.45, -0.1, 0], [0.45, -0.1, 0.1]]},
                      "top": {"point": [0.45, -0.1, 0.1]},
                      "pouring-frame": {"frame": {"position": [0.45, -0.1, 0.15],
                                                  "orientation": [0, 0, 0, 1]}}}},
      {"name": "water", "type": "liquid"},
      {"name": "jaco", "type": "manipulator"}
    ],
    "init": ["(free jaco)", "(on sponge1 table1)", "(empty cup1)"],
    "manipulator": {"name": "jaco", "position": [0.2, 0, 0.4], "orientation": [0, 0, 0, 1]},
    "reachability": {"sphere": {"center": [0, 0, 0.27], "min_radius": 0.15, "max_radius": 0.9}}
  })J");
}

struct Found {
  std::vector<world::WorldIssue> issues;
  std::string rendered;
};

Found check(const std::string& world_text) {
  auto f = load(kKitchen, world_text, false);
  Found out{f->issues, f->rendered()};
  return out;
}

/// The issue of kind `id` (there must be exactly one).
const world::WorldIssue& only(const Found& found, DiagId id) {
  const world::WorldIssue* hit = nullptr;
  std::size_t n = 0;
  for (const auto& i : found.issues)
    if (i.id == id) {
      hit = &i;
      ++n;
    }
  EXPECT_EQ(n, 1u) << found.rendered;
  static const world::WorldIssue none{};
  return hit ? *hit : none;
}

TEST(WorldJson, GoodWorldHasNoIssues) {
  const Found f = check(good_world().dump());
  EXPECT_TRUE(f.issues.empty()) << f.rendered;
}

TEST(WorldJson, SyntaxErrorIsReportedAtLineAndColumn) {
  const Found f = check("{\n  \"objects\": [\n    {\"name\": \"a\",}\n  ]\n}\n");
  const auto& i = only(f, DiagId::WorldSyntax);
  EXPECT_NE(i.message.find("invalid JSON"), std::string::npos);
  EXPECT_NE(f.rendered.find("world.json:3:18: error: invalid JSON"), std::string::npos)
      << f.rendered;
}

TEST(WorldJson, TopLevelMustBeAnObject) {
  source::SourceManager sm;
  Found f;
  EXPECT_FALSE(world::read_world_json(sm, sm.add_buffer("w.json", "[1, 2]"), f.issues));
  EXPECT_EQ(only(f, DiagId::WorldSyntax).message,
            "the top level must be a JSON object {...}, got an array");
}

TEST(WorldJson, UnknownTypeSuggestsTheNearest) {
  auto w = good_world();
  w["objects"][0]["type"] = "sponje";
  const Found f = check(w.dump());
  const auto& i = only(f, DiagId::WorldUnknownType);
  EXPECT_EQ(i.where.path, "/objects/0/type");
  EXPECT_EQ(i.message, "object 'sponge1' has the unknown type 'sponje'");
  ASSERT_FALSE(i.notes.empty());
  EXPECT_EQ(i.notes[0], "did you mean 'sponge'?");
}

// One typo, one issue: the object's attributes, the facts that name it and what the
// descriptors need of it are not checked against a type it does not have.
TEST(WorldJson, UnknownTypeIsTheOnlyIssueOfItsObject) {
  auto w = good_world();
  w["objects"][2]["type"] = "cpu";  // cup1, with attributes, in (empty cup1)
  w["init"].push_back("(on cup1 table1)");
  const Found f = check(w.dump());
  ASSERT_EQ(f.issues.size(), 1u) << f.rendered;
  EXPECT_EQ(f.issues[0].id, DiagId::WorldUnknownType);
  EXPECT_EQ(f.issues[0].where.path, "/objects/2/type");
}

// Names with control characters (a JSON string can carry any, escaped): one error per name,
// shown escaped and never raw, and nothing more about the same name.
TEST(WorldJson, ControlCharactersInNamesAreOneErrorEach) {
  auto w = good_world();
  w["domain"] =
      "kit\x1b"
      "chen";
  w["objects"][0]["name"] = "sponge\x01";
  w["objects"][3]["type"] = "liq\u0085uid";
  w["objects"][1]["attributes"]["r\x7foi"] = w["objects"][1]["attributes"]["roi"];
  w["init"] = {"(free jaco)", "(on sponge\x01 table1)", "(empty cup1)"};
  const Found f = check(w.dump());
  std::vector<std::string> seen;
  for (const auto& i : f.issues) {
    EXPECT_EQ(i.id, DiagId::ControlCharacterInName) << f.rendered;
    EXPECT_EQ(i.severity, diag::Severity::kError);
    EXPECT_FALSE(diag::has_control_character(i.message)) << i.message;
    seen.push_back(i.where.path + ": " + i.message);
  }
  EXPECT_EQ(seen, (std::vector<std::string>{
                      "/domain: the domain name 'kit\\x1bchen' holds a control character",
                      "/objects/0/name: the object name 'sponge\\x01' holds a control character",
                      "/objects/1/attributes/r\x7foi: the attribute name 'r\\x7foi' holds a "
                      "control character",
                      "/objects/3/type: the type name 'liq\\u0085uid' holds a control character",
                      "/init/1: the init fact '(on sponge\\x01 table1)' holds a control "
                      "character in a name"}))
      << f.rendered;
  EXPECT_EQ(diag::escape_name("a\x1b\x7f\xc2\x9f\xc3\xa9\xff"), "a\\x1b\\x7f\\u009f\xc3\xa9\\xff");
}

TEST(WorldJson, UnknownPredicateObjectArityAndTypeInFacts) {
  auto w = good_world();
  w["init"] = {"(fre jaco)", "(on sponge2 table1)", "(free jaco table1)", "(on table1 sponge1)"};
  const Found f = check(w.dump());
  const auto& pred = only(f, DiagId::WorldUnknownPredicate);
  EXPECT_EQ(pred.where.path, "/init/0");
  EXPECT_EQ(pred.message, "the domain declares no predicate 'fre'");
  EXPECT_EQ(pred.notes.at(0), "did you mean 'free'?");
  const auto& obj = only(f, DiagId::WorldUnknownObject);
  EXPECT_EQ(obj.where.path, "/init/1");
  EXPECT_EQ(obj.message, "argument 1 of 'on' names the unknown object 'sponge2'");
  const auto& arity = only(f, DiagId::WorldFactArity);
  EXPECT_EQ(arity.where.path, "/init/2");
  EXPECT_EQ(arity.message, "'free' takes 1 argument, got 2");
  bool mismatch = false;
  for (const auto& i : f.issues)
    mismatch = mismatch || (i.id == DiagId::WorldFactTypeMismatch && i.where.path == "/init/3" &&
                            i.message ==
                                "argument 1 of 'on' must be of type graspable, but "
                                "'table1' is of type table");
  EXPECT_TRUE(mismatch) << f.rendered;
}

TEST(WorldJson, MalformedFacts) {
  auto w = good_world();
  w["init"] = {"free jaco", "(on (sponge1) table1)", "(free ?m)", "(not (empty cup1))"};
  const Found f = check(w.dump());
  std::vector<std::string> paths, messages;
  for (const auto& i : f.issues)
    if (i.id == DiagId::WorldBadFact) {
      paths.push_back(i.where.path);
      messages.push_back(i.message);
    }
  EXPECT_EQ(paths, (std::vector<std::string>{"/init/0", "/init/1", "/init/2"})) << f.rendered;
  EXPECT_EQ(messages,
            (std::vector<std::string>{
                "\"free jaco\" is not an atom; write it as \"(PREDICATE OBJECT...)\", "
                "e.g. \"(on sponge1 table1)\"",
                "\"(on (sponge1) table1)\" has nested parentheses; arguments must be "
                "object names",
                "\"(free ?m)\" has the variable ?m; init facts are ground: name objects"}));
  EXPECT_EQ(only(f, DiagId::WorldIgnoredFact).where.path, "/init/3");
}

TEST(WorldJson, DuplicateObjects) {
  auto w = good_world();
  w["objects"].push_back({{"name", "Cup1"}, {"type", "cup"}});
  const Found f = check(w.dump());
  const auto& i = only(f, DiagId::WorldDuplicateObject);
  EXPECT_EQ(i.where.path, "/objects/5");
  EXPECT_EQ(i.notes.at(0), "first declared at /objects/2");
}

TEST(WorldJson, DegenerateGeometry) {
  auto w = good_world();
  w["objects"][0]["attributes"]["axis"] = {{"line", {{0.5, 0.2, 0.0}, {0.5, 0.2, 0.0}}}};
  w["objects"][1]["attributes"]["roi"] = {{"plane", {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}}};
  w["objects"][2]["attributes"]["top"] = {{"point", {0.4, 0.1}}};
  const Found f = check(w.dump());
  std::vector<std::string> paths;
  for (const auto& i : f.issues)
    if (i.id == DiagId::WorldBadGeometry) paths.push_back(i.where.path);
  EXPECT_EQ(paths,
            (std::vector<std::string>{"/objects/0/attributes/axis", "/objects/1/attributes/roi",
                                      "/objects/2/attributes/top"}))
      << f.rendered;
  EXPECT_NE(f.rendered.find("the line's two points coincide"), std::string::npos);
  EXPECT_NE(f.rendered.find("collinear"), std::string::npos);
}

TEST(WorldJson, NonUnitQuaternionIsNormalisedWithAWarning) {
  auto w = good_world();
  w["objects"][2]["attributes"]["pouring-frame"]["frame"]["orientation"] = {0, 0, 0, 2};
  w["manipulator"]["orientation"] = {0, 0, 2, 0};
  const Found f = check(w.dump());
  std::vector<std::string> paths;
  for (const auto& i : f.issues) {
    EXPECT_EQ(i.severity, diag::Severity::kWarning) << f.rendered;
    if (i.id == DiagId::WorldQuaternionNormalised) paths.push_back(i.where.path);
  }
  ASSERT_EQ(paths.size(), 2u) << f.rendered;
  EXPECT_EQ(paths[0].rfind("/objects/2/attributes/pouring-frame/frame", 0), 0u);
  EXPECT_EQ(paths[1].rfind("/manipulator/orientation", 0), 0u) << paths[1];
  // The world is still usable, with unit quaternions.
  auto loaded = load(kKitchen, w.dump());
  ASSERT_TRUE(loaded->world);
  EXPECT_NEAR(loaded->world->manipulator->q_WE.norm(), 1.0, 1e-12);
}

TEST(WorldJson, NonFiniteNumbers) {
  auto w = good_world();
  w["manipulator"]["position"] = {0.2, std::numeric_limits<double>::infinity(), 0.4};
  Found f = check(w.dump());  // nlohmann writes inf as null: not a number
  ASSERT_FALSE(f.issues.empty());
  EXPECT_EQ(f.issues[0].where.path.rfind("/manipulator/position/1", 0), 0u) << f.rendered;
  // A literal too large for a double is a syntax error at its position.
  f = check(
      R"({"objects": [], "reachability": {"sphere": {"center": [0, 0, 0], "max_radius": 1e999}}})");
  EXPECT_FALSE(f.issues.empty()) << f.rendered;
}

TEST(WorldScale, MillimetresAreNamedWithTheObjectAndTheUnit) {
  auto w = good_world();
  // sponge1's axis written in millimetres: 500 mm is 0.5 m, within reach.
  w["objects"][0]["attributes"]["axis"] = {{"line", {{500, 200, 0}, {500, 200, 40}}}};
  const Found f = check(w.dump());
  const auto& i = only(f, DiagId::WorldLikelyUnit);
  EXPECT_EQ(i.severity, diag::Severity::kWarning);
  EXPECT_EQ(i.where.path, "/objects/0/attributes/axis/line/0");
  EXPECT_NE(i.message.find("'sponge1' (its attribute 'axis')"), std::string::npos) << i.message;
  EXPECT_NE(i.message.find("looks like millimetres"), std::string::npos) << i.message;
  EXPECT_NE(i.message.find("m would be within reach"), std::string::npos) << i.message;
  EXPECT_EQ(f.issues.size(), 1u) << f.rendered;  // one warning per object, not per point
}

TEST(WorldScale, CentimetresAndTheManipulator) {
  auto w = good_world();
  w["objects"][2]["attributes"]["top"] = {{"point", {45, -10, 10}}};  // cm
  w["manipulator"]["position"] = {200, 0, 400};                       // mm
  const Found f = check(w.dump());
  std::vector<std::string> found;
  for (const auto& i : f.issues) {
    ASSERT_EQ(i.id, DiagId::WorldLikelyUnit) << f.rendered;
    found.push_back(i.where.path + " " +
                    (i.message.find("centimetres") != std::string::npos ? "cm" : "mm"));
  }
  EXPECT_EQ(found, (std::vector<std::string>{"/manipulator/position mm",
                                             "/objects/2/attributes/top/point cm"}))
      << f.rendered;
  EXPECT_NE(f.rendered.find("the manipulator 'jaco'"), std::string::npos) << f.rendered;
}

TEST(WorldScale, FarObjectIsNamedWithoutAUnit) {
  auto w = good_world();
  // 4 m away: too far for metres, too near for centimetres or millimetres.
  w["objects"][1]["attributes"]["roi"] = {{"plane", {{4, -0.3, 0}, {4, 0.3, 0}, {4.5, 0.3, 0}}}};
  const Found f = check(w.dump());
  const auto& i = only(f, DiagId::WorldOutOfReach);
  EXPECT_EQ(i.severity, diag::Severity::kWarning);
  EXPECT_EQ(i.where.path, "/objects/1/attributes/roi/plane/0");
  EXPECT_NE(i.message.find("'table1'"), std::string::npos) << i.message;
  EXPECT_EQ(i.message.find("looks like"), std::string::npos) << i.message;
}

TEST(WorldScale, TheRuleUsesTheReachabilitySphereOrTheArmReach) {
  world::ReachModel arm;  // no reachability model: the origin and kArmReach
  EXPECT_EQ(world::judge_scale(arm, {0.5, 0.5, 0.5}), world::ScaleVerdict::kPlausible);
  EXPECT_EQ(world::judge_scale(arm, {1.7, 0, 0}), world::ScaleVerdict::kPlausible);
  EXPECT_EQ(world::judge_scale(arm, {3, 0, 0}), world::ScaleVerdict::kFar);
  EXPECT_EQ(world::judge_scale(arm, {8, 0, 0}), world::ScaleVerdict::kFar);  // no unit hint yet
  EXPECT_EQ(world::judge_scale(arm, {50, 0, 0}), world::ScaleVerdict::kCentimetres);
  EXPECT_EQ(world::judge_scale(arm, {500, 0, 0}), world::ScaleVerdict::kMillimetres);
  EXPECT_EQ(world::judge_scale(arm, {5000, 0, 0}), world::ScaleVerdict::kFar);
  world::World w;
  w.reachability = world::Reachability{{Eigen::Vector3d(10, 0, 0), 0, 2}, {}};
  const world::ReachModel sphere = world::reach_model(w);
  EXPECT_EQ(world::judge_scale(sphere, {13, 0, 0}), world::ScaleVerdict::kPlausible);
  EXPECT_EQ(world::judge_scale(sphere, {15, 0, 0}), world::ScaleVerdict::kFar);
}

TEST(WorldScale, ZeroAxisAndAstronomicalValuesAreErrors) {
  auto w = good_world();
  w["objects"][0]["attributes"]["axis"] = {{"line", {{0.5, 0.2, 0.0}, {0.5, 0.2, 1e-12}}}};
  w["objects"][2]["attributes"]["top"] = {{"point", {0.45, 3e9, 0.1}}};
  w["manipulator"]["position"] = {0.2, 0, -2e7};
  const Found f = check(w.dump());
  std::vector<std::string> paths;
  for (const auto& i : f.issues) {
    EXPECT_EQ(i.severity, diag::Severity::kError) << f.rendered;
    if (i.id == DiagId::WorldBadGeometry) paths.push_back(i.where.path);
  }
  EXPECT_EQ(paths, (std::vector<std::string>{"/objects/0/attributes/axis",
                                             "/objects/2/attributes/top/point/1",
                                             "/manipulator/position/2"}))
      << f.rendered;
  EXPECT_NE(f.rendered.find("astronomically large"), std::string::npos) << f.rendered;
  // Not reported once more as far or in another unit.
  EXPECT_EQ(f.rendered.find("MD0621"), std::string::npos) << f.rendered;
  EXPECT_EQ(f.rendered.find("MD0622"), std::string::npos) << f.rendered;
}

TEST(WorldJson, AttributesMustBeDeclaredAndOfTheDeclaredKind) {
  auto w = good_world();
  w["objects"][0]["attributes"]["roi"] = {{"plane", {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}}};
  w["objects"][0]["attributes"]["axs"] = {{"point", {0, 0, 0}}};
  w["objects"][1]["attributes"]["roi"] = {{"point", {0, 0, 0}}};
  const Found f = check(w.dump());
  std::vector<std::string> unknown;
  for (const auto& i : f.issues)
    if (i.id == DiagId::WorldUnknownAttribute) unknown.push_back(i.where.path + ": " + i.message);
  EXPECT_EQ(unknown, (std::vector<std::string>{
                         "/objects/0/attributes/axs: the domain declares no attribute 'axs'",
                         "/objects/0/attributes/roi: 'roi' is declared for surface, not for "
                         "'sponge1' of type sponge"}))
      << f.rendered;
  const auto& kind = only(f, DiagId::WorldAttributeKind);
  EXPECT_EQ(kind.where.path, "/objects/1/attributes/roi");
  EXPECT_EQ(kind.message, "'roi' is declared as a plane, but a point is given");
}

TEST(WorldJson, MissingAttributesThatDescriptorsNeed) {
  auto w = good_world();
  w["objects"][0].erase("attributes");                   // pick needs sponge1's axis
  w["objects"][2]["attributes"].erase("top");            // pour's (reachable ?c top)
  w["objects"][2]["attributes"].erase("pouring-frame");  // pour's direction-of
  const Found f = check(w.dump());
  std::vector<std::string> missing;
  for (const auto& i : f.issues)
    if (i.id == DiagId::WorldMissingAttribute) missing.push_back(i.where.path + ": " + i.message);
  EXPECT_EQ(missing,
            (std::vector<std::string>{
                "/objects/0/attributes: 'sponge1' has no attribute 'axis' (line), which 'pick' "
                "(perpendicular-to ?o axis) needs",
                "/objects/2/attributes: 'cup1' has no attribute 'pouring-frame' (frame), which "
                "'pour' (direction-of ?c pouring-frame) needs",
                "/objects/2/attributes: 'cup1' has no attribute 'top' (point), which 'pour' "
                "(reachable ?c top) needs"}))
      << f.rendered;
}

TEST(WorldJson, UnknownKeysWarnWithSuggestions) {
  auto w = good_world();
  w["reachabilty"] = w["reachability"];
  w["objects"][0]["colour"] = "red";
  const Found f = check(w.dump());
  std::vector<std::string> keys;
  for (const auto& i : f.issues) {
    EXPECT_EQ(i.severity, diag::Severity::kWarning);
    if (i.id == DiagId::WorldUnknownKey) keys.push_back(i.where.path);
  }
  std::sort(keys.begin(), keys.end());
  EXPECT_EQ(keys, (std::vector<std::string>{"/objects/0/colour", "/reachabilty"})) << f.rendered;
  EXPECT_NE(f.rendered.find("did you mean \"reachability\"?"), std::string::npos) << f.rendered;
}

TEST(WorldJson, ManipulatorAndReachabilityChecks) {
  auto w = good_world();
  w["manipulator"]["name"] = "jacoo";
  w["reachability"]["sphere"]["max_radius"] = 0.1;
  w["domain"] = "garage";
  const Found f = check(w.dump());
  EXPECT_EQ(only(f, DiagId::WorldManipulator).message,
            "the manipulator 'jacoo' is not an object of the world");
  const auto& radius = only(f, DiagId::WorldBadGeometry);
  EXPECT_EQ(radius.where.path, "/reachability/sphere/max_radius");
  EXPECT_EQ(radius.message, "max_radius must be larger than min_radius (0.15 m), got 0.1 m");
  EXPECT_EQ(only(f, DiagId::WorldDomainMismatch).message,
            "the world is for domain 'garage', but the domain file defines 'kitchen'");
  w = good_world();
  w["manipulator"]["name"] = "cup1";
  EXPECT_EQ(only(check(w.dump()), DiagId::WorldManipulator).message,
            "the manipulator 'cup1' is of type cup, not manipulator");
}

TEST(WorldJson, WrongShapesAndMissingKeys) {
  auto w = good_world();
  w["objects"][3] = {{"type", "liquid"}};
  w["objects"][4]["name"] = 7;
  w["init"] = "(free jaco)";
  const Found f = check(w.dump());
  EXPECT_EQ(only(f, DiagId::WorldMissingKey).where.path, "/objects/3");
  std::vector<std::string> paths;
  for (const auto& i : f.issues)
    if (i.id == DiagId::WorldBadValue) paths.push_back(i.where.path + ": " + i.message);
  EXPECT_EQ(paths, (std::vector<std::string>{
                       "/objects/4/name: expected a string, got a number",
                       "/init: init must be an array of atoms such as \"(on sponge1 table1)\", "
                       "got a string"}))
      << f.rendered;
}

TEST(WorldJson, RenderedIssuesPointIntoTheFile) {
  const std::string text =
      "{\"domain\": \"kitchen\",\n \"objects\": [\n  {\"name\": \"s\", \"type\": \"spnge\"}\n ]}\n";
  const Found f = check(text);
  EXPECT_NE(f.rendered.find("world.json:3:25: error: /objects/0/type: object 's' has the "
                            "unknown type 'spnge' [MD0604]"),
            std::string::npos)
      << f.rendered;
}

TEST(JsonPointer, LocatesValuesKeysAndTheDeepestExistingPrefix) {
  const std::string text = R"({"a": [1, {"b~/c": "x\"y", "d": [true, null]}], "e": {}})";
  auto at = [&](const char* pointer) {
    auto s = world::locate_json_pointer(text, pointer);
    EXPECT_TRUE(s);
    return text.substr(s->value_begin, s->value_end - s->value_begin);
  };
  EXPECT_EQ(at(""), text);
  EXPECT_EQ(at("/a/0"), "1");
  EXPECT_EQ(at("/a/1/b~0~1c"), "\"x\\\"y\"");
  EXPECT_EQ(at("/a/1/d/1"), "null");
  EXPECT_EQ(at("/e"), "{}");
  EXPECT_EQ(at("/e/missing"), "{}");  // deepest existing prefix
  EXPECT_EQ(at("/a/9"), text.substr(6, 40));
  auto key = world::locate_json_pointer(text, "/e");
  EXPECT_EQ(text.substr(key->key_begin, key->key_end - key->key_begin), "\"e\"");
  EXPECT_FALSE(world::locate_json_pointer("{\"a\": [", "/a"));
}

TEST(WorldPddl, ProblemWithGeometryFile) {
  const char* problem = R"(
(define (problem p) (:domain kitchen)
  (:objects sponge1 - sponge table1 - table cup1 - cup water - liquid jaco - manipulator)
  (:init (free jaco) (on sponge1 table1) (not (clean table1)) (empty cup1)))
)";
  auto f = load(kKitchen, problem, false);
  ASSERT_TRUE(f->world) << f->rendered();
  // Without geometry every needed attribute is missing, reported at the object's name.
  std::size_t missing = 0;
  for (const auto& i : f->issues) {
    if (i.id != DiagId::WorldMissingAttribute) continue;
    ++missing;
    EXPECT_TRUE(i.where.range.valid());
    EXPECT_TRUE(i.where.path.empty());
  }
  EXPECT_EQ(missing, 4u);  // sponge1 axis; cup1 axis, pouring-frame, top
  EXPECT_EQ(only(Found{f->issues, ""}, DiagId::WorldIgnoredFact).severity,
            diag::Severity::kWarning);

  auto g = good_world();
  nlohmann::json geometry = {{"objects", g["objects"]},
                             {"manipulator", g["manipulator"]},
                             {"reachability", g["reachability"]}};
  geometry["objects"].push_back({{"name", "bottle9"}, {"attributes", nlohmann::json::object()}});
  for (auto& o : geometry["objects"]) o.erase("type");
  geometry["objects"][0]["type"] = "sponge";  // types come from the problem: warned, ignored
  const auto file = f->sm.add_buffer("geometry.json", geometry.dump());
  f->issues.clear();
  world::read_geometry_json(f->sm, file, *f->world, f->issues);
  std::vector<std::string> found;
  for (const auto& i : f->issues) found.push_back(i.where.path + ": " + i.message);
  EXPECT_EQ(found, (std::vector<std::string>{
                       "/objects/0/type: a geometry file does not set types (the problem's "
                       ":objects do); it is ignored",
                       "/objects/5/name: the problem has no object 'bottle9'"}));
  f->issues.clear();
  world::validate_world(*f->symbols, *f->world, f->issues);
  EXPECT_TRUE(f->issues.empty()) << f->rendered();
  EXPECT_TRUE(f->world->reachability);
  EXPECT_NE(f->world->find_object("cup1")->find_attribute("top"), nullptr);
}

TEST(WorldPddl, ValidationOfObjectsAndFacts) {
  const char* problem = R"(
(define (problem p) (:domain kitchen)
  (:objects sponge1 - sponje table1 - table jaco - manipulator jaco - manipulator)
  (:init (free jaco) (on sponge1 tabel1) (clean table1 jaco)))
)";
  auto f = load(kKitchen, problem, false);
  ASSERT_TRUE(f->world);
  const Found found{f->issues, f->rendered()};
  EXPECT_TRUE(only(found, DiagId::WorldUnknownType).where.range.valid());
  EXPECT_EQ(only(found, DiagId::WorldDuplicateObject).message,
            "the object 'jaco' is declared twice");
  EXPECT_EQ(only(found, DiagId::WorldUnknownObject).notes.at(0), "did you mean 'table1'?");
  EXPECT_EQ(only(found, DiagId::WorldFactArity).message, "'clean' takes 1 argument, got 2");
  EXPECT_NE(found.rendered.find("problem.pddl:3:23: error: object 'sponge1' has the unknown "
                                "type 'sponje'"),
            std::string::npos)
      << found.rendered;
}

TEST(WorldExamples, KitchenWorldAndProblemAreValidAndAgree) {
  const auto root = source_dir();
  source::SourceManager sm;
  diag::DiagnosticEngine diags;
  const auto d = sm.read_file((root / "domains" / "kitchen.pddl").string());
  ASSERT_TRUE(d.ok());
  auto domain = syntax::parse_file(sm, d.file, diags);
  ASSERT_TRUE(domain.domain);
  const world::DomainSymbols symbols(*domain.domain);
  auto json =
      world::load_world(sm, (root / "examples/kitchen/kitchen.world.json").string(), "", diags);
  auto pddl = world::load_world(sm, (root / "examples/kitchen/kitchen.problem.pddl").string(),
                                (root / "examples/kitchen/kitchen.geometry.json").string(), diags);
  ASSERT_TRUE(json.world && pddl.world);
  world::validate_world(symbols, *json.world, json.issues);
  world::validate_world(symbols, *pddl.world, pddl.issues);
  world::report_issues(sm, json.issues, diags);
  world::report_issues(sm, pddl.issues, diags);
  EXPECT_TRUE(diags.diagnostics().empty()) << diag::render_text(sm, diags.diagnostics());
  auto a = ground::compile_task(symbols, *json.world, diags);
  auto b = ground::compile_task(symbols, *pddl.world, diags);
  ASSERT_TRUE(a && b);
  ground::Grounder ga(*a), gb(*b);
  EXPECT_EQ(spelled(*a, ga.applicable()), spelled(*b, gb.applicable()));
  EXPECT_EQ(spelled(*a, ga.reachable()), spelled(*b, gb.reachable()));
  EXPECT_EQ(spelled(*a, ga.applicable()),
            (std::vector<std::string>{"(pick bottle1 table1 jaco)", "(pick cup1 table1 jaco)",
                                      "(pick sponge1 table1 jaco)"}));
}

TEST(WorldLoad, ByteOrderMarkKeepsAJsonWorldJson) {
  // Found by tests/badinput: with a UTF-8 BOM in front, a JSON world was parsed as PDDL.
  const auto root = source_dir();
  const auto text = read_text(root / "examples/kitchen/kitchen.world.json");
  ASSERT_TRUE(text);
  const auto path = std::filesystem::temp_directory_path() / "mdesc-world-bom.world.json";
  ASSERT_TRUE(write_text(path, "\xEF\xBB\xBF" + *text));
  source::SourceManager sm;
  diag::DiagnosticEngine diags;
  auto loaded = world::load_world(sm, path.string(), "", diags);
  std::filesystem::remove(path);
  ASSERT_TRUE(loaded.world);
  EXPECT_FALSE(loaded.world->problem) << "read as a PDDL problem";
  EXPECT_EQ(loaded.world->objects.size(), 6u);
  EXPECT_TRUE(diags.diagnostics().empty()) << diag::render_text(sm, diags.diagnostics());
  EXPECT_FALSE(world::has_errors(loaded.issues));
}

TEST(WorldSchema, ReaderAndSchemaKnowTheSameKeys) {
  const auto text = read_text(source_dir() / "schemas" / "world.schema.json");
  ASSERT_TRUE(text);
  const auto schema = nlohmann::json::parse(*text);
  // Every key the schema allows is accepted without a warning, and one it does not allow
  // is warned about.
  nlohmann::json w = good_world();
  for (const auto& [key, value] : schema["properties"].items())
    if (!w.contains(key)) w[key] = key == "$schema" ? nlohmann::json("x") : w["frame"];
  for (const auto& [key, value] : schema["$defs"]["object"]["properties"].items())
    EXPECT_TRUE(w["objects"][0].contains(key)) << key;
  const Found f = check(w.dump());
  for (const auto& i : f.issues) EXPECT_NE(i.id, DiagId::WorldUnknownKey) << f.rendered;
  EXPECT_EQ(schema["additionalProperties"], false);
}

}  // namespace
}  // namespace mdesc::testing
