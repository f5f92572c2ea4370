// Reading JSON worlds and geometry files (docs/formats.md). Shape only; validate.cpp checks the
// world against its domain.
#include <cctype>
#include <cmath>
#include <nlohmann/json.hpp>

#include "mdesc/diag/expected.hpp"
#include "mdesc/world/world.hpp"

namespace mdesc::world {
namespace {

using descriptor::json_type_word;
using diag::DiagId;
using diag::Severity;
using nlohmann::json;

/// Reads one file's JSON into a world, collecting issues with their paths.
class JsonWorldReader {
 public:
  JsonWorldReader(source::FileId file, std::vector<WorldIssue>& issues)
      : file_(file), issues_(issues) {}

  void issue(DiagId id, Severity sev, const std::string& path, std::string message,
             std::vector<std::string> notes = {}) {
    issues_.push_back({id, sev, Origin{file_, path, {}}, std::move(message), std::move(notes)});
  }
  void error(DiagId id, const std::string& path, std::string message) {
    issue(id, Severity::kError, path, std::move(message));
  }

  /// Warns about keys outside `known`.
  void check_keys(const json& j, const std::string& path,
                  std::initializer_list<std::string_view> known, std::string_view where) {
    for (const auto& [key, value] : j.items()) {
      bool ok = false;
      for (auto k : known) ok = ok || key == k;
      if (ok) continue;
      std::string list;
      for (auto k : known) {
        if (k.front() == '$') continue;
        list += list.empty() ? "" : ", ";
        list += k;
      }
      std::vector<std::string> candidates(known.begin(), known.end());
      std::vector<std::string> notes;
      const std::string near = closest_name(key, candidates);
      if (!near.empty()) notes.push_back("did you mean \"" + near + "\"?");
      issue(DiagId::WorldUnknownKey, Severity::kWarning, descriptor::json_pointer_append(path, key),
            "unknown key \"" + key + "\" in " + std::string(where) + " (known: " + list +
                "); it is ignored",
            std::move(notes));
    }
  }

  bool string_value(const json& j, const std::string& path, std::string& out) {
    if (!j.is_string()) {
      error(DiagId::WorldBadValue, path, "expected a string, got " + json_type_word(j));
      return false;
    }
    out = j.get<std::string>();
    return true;
  }

  bool number(const json& j, const std::string& path, double& out) {
    if (!j.is_number()) {
      error(DiagId::WorldBadValue, path, "expected a number, got " + json_type_word(j));
      return false;
    }
    out = j.get<double>();
    if (!std::isfinite(out)) {
      error(DiagId::WorldBadGeometry, path, "the number is not finite");
      return false;
    }
    return true;
  }

  bool vec3(const json& j, const std::string& path, Eigen::Vector3d& out) {
    if (!j.is_array() || j.size() != 3) {
      error(DiagId::WorldBadValue, path,
            "expected a point [x, y, z] (m), got " +
                (j.is_array() ? "an array of " + std::to_string(j.size()) : json_type_word(j)));
      return false;
    }
    bool good = true;
    for (std::size_t k = 0; k < 3; ++k)
      good =
          number(j[k], path + "/" + std::to_string(k), out[static_cast<Eigen::Index>(k)]) && good;
    return good;
  }

  /// Moves attribute-reader issues into ours, with 06xx codes.
  void take(std::vector<descriptor::JsonIssue>& found) {
    for (auto& i : found) {
      const bool warning = i.severity == descriptor::JsonIssue::Severity::kWarning;
      issue(warning ? DiagId::WorldQuaternionNormalised : DiagId::WorldBadGeometry,
            warning ? Severity::kWarning : Severity::kError, i.path, std::move(i.message));
    }
    found.clear();
  }

  void attributes(const json& j, const std::string& path, WorldObject& object) {
    if (!j.is_object()) {
      error(DiagId::WorldBadValue, path,
            "attributes must be an object {\"NAME\": {\"point\": [...]}, ...}, got " +
                json_type_word(j));
      return;
    }
    for (const auto& [name, value] : j.items()) {
      const std::string at = descriptor::json_pointer_append(path, name);
      std::vector<descriptor::JsonIssue> found;
      descriptor::AttributeValue v;
      const bool ok = descriptor::parse_attribute_json(value, at, v, found);
      take(found);
      if (ok)
        object.attributes.push_back({name, v, Origin{file_, at, {}}});
      else
        object.invalid_attributes.push_back(name);
    }
  }

  void objects(const json& j, World& world) {
    if (!j.is_array()) {
      error(DiagId::WorldBadValue, "/objects",
            "objects must be an array, got " + json_type_word(j));
      return;
    }
    for (std::size_t i = 0; i < j.size(); ++i) {
      const std::string path = "/objects/" + std::to_string(i);
      const json& o = j[i];
      if (!o.is_object()) {
        error(DiagId::WorldBadValue, path,
              "an object entry must be {\"name\": ..., \"type\": ...}, got " + json_type_word(o));
        continue;
      }
      check_keys(o, path, {"name", "type", "attributes"}, "an object");
      auto object = located<WorldObject>(path);
      if (!o.contains("name")) {
        error(DiagId::WorldMissingKey, path, "the object has no \"name\"");
        continue;
      }
      if (!string_value(o["name"], path + "/name", object.name)) continue;
      if (object.name.empty() || object.name.find_first_of(" \t\n()?;") != std::string::npos) {
        error(DiagId::WorldBadValue, path + "/name",
              "\"" + diag::escape_name(object.name) +
                  "\" is not a PDDL name (no spaces, parentheses, '?' or ';')");
        continue;
      }
      if (o.contains("type")) {
        std::string type;
        if (string_value(o["type"], path + "/type", type)) object.types.push_back(type);
        object.type_origin = {file_, path + "/type", {}};
      }
      if (o.contains("attributes")) attributes(o["attributes"], path + "/attributes", object);
      world.objects.push_back(std::move(object));
    }
  }

  void init(const json& j, World& world) {
    if (!j.is_array()) {
      error(DiagId::WorldBadValue, "/init",
            "init must be an array of atoms such as \"(on sponge1 table1)\", got " +
                json_type_word(j));
      return;
    }
    for (std::size_t i = 0; i < j.size(); ++i) {
      const std::string path = "/init/" + std::to_string(i);
      std::string text;
      if (!string_value(j[i], path, text)) continue;
      auto fact = located<WorldFact>(path);
      bool negated = false;
      if (auto parsed = parse_fact(text, fact, negated); !parsed) {
        error(parsed.error().id, path, parsed.error().message);
        continue;
      }
      if (negated) {
        issue(DiagId::WorldIgnoredFact, Severity::kWarning, path,
              "\"" + text +
                  "\" is negated; init lists the true atoms only (closed world), so it "
                  "is skipped");
        continue;
      }
      world.init.push_back(std::move(fact));
    }
  }

  /// Whether `j` is a JSON object (else reported as "`what` must be `shape`, got ..."); its keys
  /// are then checked against `known` (unknown ones are named as in `where`). The manipulator
  /// and the reachability model start so.
  /// A world entry that remembers where in the file it was written (its JSON pointer).
  template <class T>
  T located(const std::string& path) const {
    T entry;
    entry.origin = {file_, path, {}};
    return entry;
  }

  bool expect_object(const json& j, const std::string& path, std::string_view what,
                     std::string_view shape, std::initializer_list<std::string_view> known,
                     std::string_view where) {
    if (!j.is_object()) {
      error(DiagId::WorldBadValue, path,
            std::string(what) + " must be " + std::string(shape) + ", got " + json_type_word(j));
      return false;
    }
    check_keys(j, path, known, where);
    return true;
  }

  void manipulator(const json& j, World& world) {
    const std::string path = "/manipulator";
    if (!expect_object(j, path, "the manipulator",
                       "{\"name\": ..., \"position\": [x, y, z], \"orientation\": [x, y, z, w]}",
                       {"name", "position", "orientation"}, "the manipulator"))
      return;
    auto m = located<Manipulator>(path);
    bool good = !j.contains("name") || string_value(j["name"], path + "/name", m.name);
    if (!j.contains("position")) {
      error(DiagId::WorldMissingKey, path, "the manipulator needs a \"position\" [x, y, z] (m)");
      return;
    }
    // The pose is a frame: let the attribute reader check finiteness and the quaternion, then
    // move its paths from /manipulator/frame/... to /manipulator/...
    json frame = {
        {"position", j["position"]},
        {"orientation", j.contains("orientation") ? j["orientation"] : json::array({0, 0, 0, 1})}};
    std::vector<descriptor::JsonIssue> found;
    descriptor::AttributeValue v;
    good = descriptor::parse_attribute_json(json{{"frame", frame}}, path, v, found) && good;
    const std::string inner = path + "/frame";
    for (auto& i : found)
      if (i.path.rfind(inner, 0) == 0) i.path = path + i.path.substr(inner.size());
    take(found);
    if (!good) return;
    const auto& f = std::get<descriptor::FrameAttr>(v);
    m.p_WE = f.o_W;
    m.q_WE = f.q_W;
    world.manipulator = m;
  }

  void reachability(const json& j, World& world) {
    const std::string path = "/reachability";
    if (!expect_object(j, path, "reachability", "{\"sphere\": {...}}", {"sphere"},
                       "the reachability model (known models: sphere)"))
      return;
    if (!j.contains("sphere")) {
      error(DiagId::WorldMissingKey, path, "the reachability model needs \"sphere\"");
      return;
    }
    const std::string sp = path + "/sphere";
    const json& s = j["sphere"];
    if (!expect_object(s, sp, "a sphere",
                       "{\"center\": [x, y, z], \"min_radius\": r, \"max_radius\": R}",
                       {"center", "min_radius", "max_radius"}, "a reachability sphere"))
      return;
    auto r = located<Reachability>(path);
    bool good = true;
    for (const char* key : {"center", "max_radius"})
      if (!s.contains(key)) {
        error(DiagId::WorldMissingKey, sp,
              std::string("a reachability sphere needs \"") + key + "\"");
        good = false;
      }
    if (!good) return;
    good = vec3(s["center"], sp + "/center", r.sphere.center_W) && good;
    good = number(s["max_radius"], sp + "/max_radius", r.sphere.max_radius) && good;
    if (s.contains("min_radius"))
      good = number(s["min_radius"], sp + "/min_radius", r.sphere.min_radius) && good;
    if (!good) return;
    if (r.sphere.min_radius < 0) {
      error(DiagId::WorldBadGeometry, sp + "/min_radius", "the radius must not be negative");
      return;
    }
    if (r.sphere.max_radius <= r.sphere.min_radius) {
      error(DiagId::WorldBadGeometry, sp + "/max_radius",
            "max_radius must be larger than min_radius (" + fmt_number(r.sphere.min_radius) +
                " m), got " + fmt_number(r.sphere.max_radius) + " m");
      return;
    }
    world.reachability = r;
  }

  static std::string fmt_number(double x) {
    std::string s = std::to_string(x);
    while (s.size() > 1 && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  }

  /// "(on sponge1 table1)" -> predicate + args; "(not (p a))" sets `negated`. Fails with
  /// MD0606 WorldBadFact saying why the text is not a ground atom.
  static diag::Status parse_fact(std::string_view text, WorldFact& fact, bool& negated) {
    std::vector<std::string> tokens;
    std::string current;
    for (char c : text) {
      if (c == '(' || c == ')' || std::isspace(static_cast<unsigned char>(c))) {
        if (!current.empty()) tokens.push_back(std::move(current));
        current.clear();
        if (c == '(' || c == ')') tokens.emplace_back(1, c);
      } else {
        current += c;
      }
    }
    if (!current.empty()) tokens.push_back(current);
    const std::string shown = "\"" + std::string(text) + "\"";
    std::size_t begin = 0, end = tokens.size();
    negated = false;
    if (end >= 4 && tokens[0] == "(" && lower(tokens[1]) == "not" && tokens[2] == "(" &&
        tokens[end - 1] == ")" && tokens[end - 2] == ")") {
      negated = true;
      begin = 2;
      end -= 1;
    }
    if (end - begin < 3 || tokens[begin] != "(" || tokens[end - 1] != ")") {
      return diag::failure(DiagId::WorldBadFact,
                           shown +
                               " is not an atom; write it as \"(PREDICATE OBJECT...)\", e.g. "
                               "\"(on sponge1 table1)\"");
    }
    for (std::size_t k = begin + 1; k + 1 < end; ++k) {
      const std::string& t = tokens[k];
      if (t == "(" || t == ")") {
        return diag::failure(DiagId::WorldBadFact,
                             shown + " has nested parentheses; arguments must be object names");
      }
      if (t[0] == '?') {
        return diag::failure(DiagId::WorldBadFact, shown + " has the variable " + t +
                                                       "; init facts are ground: name objects");
      }
    }
    fact.predicate = tokens[begin + 1];
    fact.args.assign(tokens.begin() + static_cast<std::ptrdiff_t>(begin + 2),
                     tokens.begin() + static_cast<std::ptrdiff_t>(end - 1));
    return {};
  }

 private:
  source::FileId file_;
  std::vector<WorldIssue>& issues_;
};

/// Parses the text of `file` as JSON; syntax errors are reported at their byte offset.
std::optional<json> parse_json(const source::SourceManager& sm, source::FileId file,
                               std::vector<WorldIssue>& issues) {
  const std::string_view text = sm.text(file);
  try {
    json j = json::parse(text.begin(), text.end());
    if (!j.is_object()) {
      issues.push_back({DiagId::WorldSyntax,
                        Severity::kError,
                        Origin{file, "", {file, 0, static_cast<std::uint32_t>(text.size())}},
                        "the top level must be a JSON object {...}, got " + json_type_word(j),
                        {}});
      return std::nullopt;
    }
    return j;
  } catch (const json::parse_error& e) {
    // e.byte is 1-based: the byte at which the parser gave up.
    const auto at = static_cast<std::uint32_t>(
        std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size()));
    std::string what = e.what();
    // "[json.exception.parse_error.101] parse error at line 1, column 5: syntax error while
    // parsing value - invalid literal; last read: 'tru,'": keep what follows "parsing ".
    const auto colon = what.find(": ");
    if (colon != std::string::npos) what = what.substr(colon + 2);
    issues.push_back(
        {DiagId::WorldSyntax,
         Severity::kError,
         Origin{
             file,
             "",
             {file, at, std::min<std::uint32_t>(at + 1, static_cast<std::uint32_t>(text.size()))}},
         "invalid JSON: " + what,
         {}});
  } catch (const json::exception& e) {
    issues.push_back({DiagId::WorldSyntax,
                      Severity::kError,
                      Origin{file, "", {file, 0, 0}},
                      std::string("invalid JSON: ") + e.what(),
                      {}});
  }
  return std::nullopt;
}

}  // namespace

std::optional<World> read_world_json(const source::SourceManager& sm, source::FileId file,
                                     std::vector<WorldIssue>& issues) {
  auto parsed = parse_json(sm, file, issues);
  if (!parsed) return std::nullopt;
  const json& j = *parsed;
  JsonWorldReader r(file, issues);
  r.check_keys(j, "",
               {"$schema", "domain", "frame", "objects", "init", "manipulator", "reachability"},
               "a world");
  World world;
  world.file = file;
  if (j.contains("domain")) r.string_value(j["domain"], "/domain", world.domain);
  if (j.contains("frame")) r.string_value(j["frame"], "/frame", world.frame);
  if (j.contains("objects"))
    r.objects(j["objects"], world);
  else
    r.error(DiagId::WorldMissingKey, "", "a world needs \"objects\" (an array)");
  if (j.contains("init")) r.init(j["init"], world);
  if (j.contains("manipulator")) r.manipulator(j["manipulator"], world);
  if (j.contains("reachability")) r.reachability(j["reachability"], world);
  return world;
}

void read_geometry_json(const source::SourceManager& sm, source::FileId file, World& world,
                        std::vector<WorldIssue>& issues) {
  auto parsed = parse_json(sm, file, issues);
  if (!parsed) return;
  const json& j = *parsed;
  world.geometry_file = file;
  JsonWorldReader r(file, issues);
  r.check_keys(j, "", {"$schema", "frame", "objects", "manipulator", "reachability"},
               "a geometry file");
  if (j.contains("frame")) r.string_value(j["frame"], "/frame", world.frame);
  if (j.contains("objects")) {
    World geometry;
    r.objects(j["objects"], geometry);
    for (auto& g : geometry.objects) {
      WorldObject* target = nullptr;
      for (auto& o : world.objects)
        if (lower(o.name) == lower(g.name)) target = &o;
      if (!target) {
        std::vector<std::string> names;
        for (const auto& o : world.objects) names.push_back(o.name);
        std::vector<std::string> notes;
        const std::string near = closest_name(g.name, names);
        if (!near.empty()) notes.push_back("did you mean '" + near + "'?");
        r.issue(DiagId::WorldUnknownObject, Severity::kError, g.origin.path + "/name",
                "the problem has no object '" + g.name + "'", std::move(notes));
        continue;
      }
      if (!g.types.empty())
        r.issue(DiagId::WorldUnknownKey, Severity::kWarning, g.type_origin.path,
                "a geometry file does not set types (the problem's :objects do); it is ignored");
      for (auto& a : g.attributes) target->attributes.push_back(std::move(a));
      // Reported as bad already: not reported missing as well.
      for (auto& name : g.invalid_attributes) target->invalid_attributes.push_back(std::move(name));
    }
  }
  if (j.contains("manipulator")) r.manipulator(j["manipulator"], world);
  if (j.contains("reachability")) r.reachability(j["reachability"], world);
}

}  // namespace mdesc::world
