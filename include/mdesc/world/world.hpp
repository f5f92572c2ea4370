#pragma once
// Worlds (docs/formats.md): the objects, their geometry, the initial facts, the manipulator and an
// optional reachability model. Read from a JSON world file, or from a PDDL problem plus an
// optional geometry JSON file; validated against a domain. Never prints: every problem becomes
// a WorldIssue that names its JSON path (or PDDL source range) and says what is wrong.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mdesc/descriptor/geometry.hpp"
#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/source/source.hpp"
#include "mdesc/syntax/ast.hpp"
#include "mdesc/world/symbols.hpp"

namespace mdesc::world {

/// Where a part of a world was written: a JSON pointer into `file` (JSON worlds and geometry
/// files) and/or a source range (PDDL problems). Either may be empty.
struct Origin {
  source::FileId file = source::kNoFile;
  std::string path;           ///< JSON pointer, e.g. "/objects/2/attributes/roi"
  source::SourceRange range;  ///< PDDL source range
};

/// One problem with a world: a 06xx diagnostic kind, the place and a plain message.
struct WorldIssue {
  diag::DiagId id{};
  diag::Severity severity = diag::Severity::kError;
  Origin where;
  std::string message;             ///< without the path; the renderer prefixes it
  std::vector<std::string> notes;  ///< e.g. "did you mean 'sponge'?"
};

struct WorldAttribute {
  std::string name;  ///< as written
  descriptor::AttributeValue value;
  Origin origin;
};

struct WorldObject {
  std::string name;                ///< as written
  std::vector<std::string> types;  ///< as written; empty = object; >1 = (either ...)
  std::vector<WorldAttribute> attributes;
  /// Attributes given but unusable (bad geometry, already reported): not reported missing too.
  std::vector<std::string> invalid_attributes;
  Origin origin;       ///< the object entry
  Origin type_origin;  ///< its "type" (or the PDDL type name)
  const WorldAttribute* find_attribute(std::string_view name) const;
};

/// A ground atom of `init`: "(on sponge1 table1)".
struct WorldFact {
  std::string predicate;
  std::vector<std::string> args;
  Origin origin;
};

/// End-effector pose in the world frame W: p_WE (m), q_WE (unit, JSON order [x, y, z, w]).
struct Manipulator {
  std::string name;
  Eigen::Vector3d p_WE = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WE = Eigen::Quaterniond::Identity();
  Origin origin;
};

/// Reachability model: a spherical shell about the arm's base,
/// reachable(x) <=> min_radius <= |x - center_W| <= max_radius (m).
struct ReachabilitySphere {
  Eigen::Vector3d center_W = Eigen::Vector3d::Zero();
  double min_radius = 0;
  double max_radius = 0;
  bool contains(const Eigen::Vector3d& p_W) const;
};

struct Reachability {
  ReachabilitySphere sphere;
  Origin origin;
};

struct World {
  std::string domain;  ///< the domain it is for (may be empty)
  std::string frame;   ///< name of W, e.g. "base_link"
  std::vector<WorldObject> objects;
  std::vector<WorldFact> init;
  std::optional<Manipulator> manipulator;
  std::optional<Reachability> reachability;
  source::FileId file = source::kNoFile;           ///< the world (JSON or PDDL problem)
  source::FileId geometry_file = source::kNoFile;  ///< the geometry JSON of a PDDL world
  /// For a PDDL world: the parsed problem (its goal, metric); null for JSON worlds.
  std::shared_ptr<const syntax::Problem> problem;

  const WorldObject* find_object(std::string_view name) const;
};

/// The arm's reach (m) about its base, when the world has no reachability model: JACO2's is
/// about 0.9 m (the simulated arm's workspace, live::ArmOptions::workspace, uses the same).
inline constexpr double kArmReach = 0.9;
/// A position farther than this many reaches from the base is far outside reach: a unit or
/// frame mistake rather than a scene the arm works in (lint warns, MD0621/MD0622/MD0701).
inline constexpr double kFarReachFactor = 2.0;

/// Where the arm's base is and how far it reaches (m): the world's reachability sphere
/// (center, max_radius) when it has one, else the origin of W and kArmReach.
struct ReachModel {
  Eigen::Vector3d base_W = Eigen::Vector3d::Zero();
  double reach = kArmReach;
};
ReachModel reach_model(const World& world);

/// Below this distance from the base (m) a far position gets no unit hint: 10 m read as
/// centimetres is 10 cm, and scenes are rarely that close to the base.
inline constexpr double kUnitHintDistance = 10.0;

/// How a position in W reads against the reach: within kFarReachFactor reaches it is
/// plausible; otherwise, with its distance d from the base, when d > kUnitHintDistance it is
/// taken for centimetres when d/100 is within reach, else for millimetres when d/1000 is (the
/// smallest factor that brings it within reach: a centimetre scene divided by 1000 would fit
/// too); else it is just far.
enum class ScaleVerdict : std::uint8_t { kPlausible, kCentimetres, kMillimetres, kFar };
ScaleVerdict judge_scale(const ReachModel& model, const Eigen::Vector3d& p_W);

/// Positions of `world` (the manipulator's, every point of every attribute) that are far
/// outside the arm's reach: a warning per object (its first such position) naming the object,
/// the attribute and the likely unit (MD0621), or only that it is far (MD0622).
void check_scale(const World& world, std::vector<WorldIssue>& issues);

/// True when an issue list holds an error.
bool has_errors(const std::vector<WorldIssue>& issues);

/// Reads a JSON world (docs/formats.md). Syntax errors are reported at line:col; shape problems
/// (wrong types of values, bad geometry, unknown keys) by JSON path. Returns nullopt when the
/// text is not JSON or not an object; otherwise the world as far as it could be read.
std::optional<World> read_world_json(const source::SourceManager& sm, source::FileId file,
                                     std::vector<WorldIssue>& issues);

/// Builds a world from a parsed PDDL problem (objects and init; the goal is kept, optional).
/// Negated init atoms and numeric init facts are skipped (numeric ones without a word, as
/// action costs are not evaluated; negated ones with a warning).
World world_from_problem(std::shared_ptr<const syntax::Problem> problem,
                         std::vector<WorldIssue>& issues);

/// Adds geometry from a JSON file holding only `objects[].attributes` (objects matched by
/// name) and optionally `manipulator` and `reachability`.
void read_geometry_json(const source::SourceManager& sm, source::FileId file, World& world,
                        std::vector<WorldIssue>& issues);

/// Checks a world against its domain: object types, duplicates, facts (predicates, objects,
/// arity, argument types), attributes (declared, of the declared kind, present where the
/// domain's descriptors need them) and the manipulator.
void validate_world(const DomainSymbols& symbols, const World& world,
                    std::vector<WorldIssue>& issues);

/// Reads the `; geometry:` block of a PDDL problem (embedded_geometry.hpp), when it has one,
/// into `world`, as read_geometry_json reads a geometry file.
void read_embedded_geometry(source::SourceManager& sm, source::FileId problem, World& world,
                            std::vector<WorldIssue>& issues);

/// Loads WORLD (a JSON world or a PDDL problem, by content) and, for PDDL, the geometry: the
/// file `geometry_path`, or else the problem's own `; geometry:` block. Reading and parse errors
/// become issues / diagnostics; the world is returned when it could be read at all. Does not
/// validate.
struct LoadedWorld {
  std::optional<World> world;
  std::vector<WorldIssue> issues;
};
LoadedWorld load_world(source::SourceManager& sm, const std::string& world_path,
                       const std::string& geometry_path, diag::DiagnosticEngine& diags);
/// The same for a file already read (standard input, or a file lint has read in its turn).
LoadedWorld load_world(source::SourceManager& sm, source::FileId file,
                       const std::string& geometry_path, diag::DiagnosticEngine& diags);

/// True when `text` is a JSON world rather than PDDL: its first byte after white space (and a
/// UTF-8 byte-order mark) opens a JSON object or array. How load_world tells the two apart.
bool is_json_world(std::string_view text);

/// Converts issues to diagnostics, with a source range found from the JSON pointer so that
/// the renderer can show file:line:col and a caret. The message keeps the path in front.
void report_issues(const source::SourceManager& sm, const std::vector<WorldIssue>& issues,
                   diag::DiagnosticEngine& diags);

/// `mdesc lint --world W`: loads, validates and reports a world against a checked domain.
/// Returns true when no error was reported.
bool check_world(source::SourceManager& sm, const syntax::Domain& domain,
                 const std::string& world_path, diag::DiagnosticEngine& diags,
                 const std::string& geometry_path = {});
/// The same for a world (JSON or PDDL problem) already read as `file`, against the symbols of
/// the model the domain's check resolved (lint's one model of the domain).
/// The world read is moved to `loaded` when given (lint checks traces against it).
bool check_world(source::SourceManager& sm, const DomainSymbols& symbols, source::FileId file,
                 diag::DiagnosticEngine& diags, std::optional<World>* loaded = nullptr);

}  // namespace mdesc::world
