// PDDL problems as worlds, validation against the domain, loading and reporting.
#include "mdesc/world/world.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>

#include "mdesc/syntax/parser.hpp"
#include "mdesc/world/embedded_geometry.hpp"
#include "mdesc/world/json_pointer.hpp"

namespace mdesc::world {
namespace {

using diag::DiagId;
using diag::Severity;

WorldIssue make_issue(DiagId id, Severity sev, const Origin& where, std::string message,
                      std::vector<std::string> notes = {}) {
  return {id, sev, where, std::move(message), std::move(notes)};
}

std::string did_you_mean(std::string_view word, const std::vector<std::string>& candidates) {
  const std::string near = closest_name(word, candidates);
  return near.empty() ? std::string() : "did you mean '" + near + "'?";
}

void add_note(std::vector<std::string>& notes, std::string note) {
  if (!note.empty()) notes.push_back(std::move(note));
}

/// The origin of a part of a JSON world entry (its path extended by `token`); a PDDL origin
/// (a source range) stays as it is.
Origin child(const Origin& o, const std::string& token) {
  Origin c = o;
  if (!o.range.valid()) c.path += "/" + token;
  return c;
}

}  // namespace

bool ReachabilitySphere::contains(const Eigen::Vector3d& p_W) const {
  const double d = (p_W - center_W).norm();  // m
  return d >= min_radius && d <= max_radius;
}

const WorldAttribute* WorldObject::find_attribute(std::string_view attribute) const {
  const std::string key = lower(attribute);
  for (const auto& a : attributes)
    if (lower(a.name) == key) return &a;
  return nullptr;
}

const WorldObject* World::find_object(std::string_view object) const {
  const std::string key = lower(object);
  for (const auto& o : objects)
    if (lower(o.name) == key) return &o;
  return nullptr;
}

ReachModel reach_model(const World& world) {
  ReachModel m;
  if (world.reachability) {
    m.base_W = world.reachability->sphere.center_W;
    m.reach = world.reachability->sphere.max_radius;
  }
  return m;
}

ScaleVerdict judge_scale(const ReachModel& model, const Eigen::Vector3d& p_W) {
  const double d = (p_W - model.base_W).norm();  // m
  if (d <= kFarReachFactor * model.reach) return ScaleVerdict::kPlausible;
  if (d <= kUnitHintDistance) return ScaleVerdict::kFar;
  if (d / 100 <= model.reach) return ScaleVerdict::kCentimetres;
  if (d / 1000 <= model.reach) return ScaleVerdict::kMillimetres;
  return ScaleVerdict::kFar;
}

namespace {

/// The points of an attribute, each with the JSON pointer of its value below the attribute.
std::vector<std::pair<Eigen::Vector3d, std::string>> points_of(
    const descriptor::AttributeValue& v) {
  using descriptor::FrameAttr;
  using descriptor::LineAttr;
  using descriptor::PlaneAttr;
  using descriptor::PointAttr;
  if (const auto* p = std::get_if<PointAttr>(&v)) return {{p->p_W, "point"}};
  if (const auto* l = std::get_if<LineAttr>(&v)) return {{l->a_W, "line/0"}, {l->b_W, "line/1"}};
  if (const auto* s = std::get_if<PlaneAttr>(&v))
    return {{s->a_W, "plane/0"}, {s->b_W, "plane/1"}, {s->c_W, "plane/2"}};
  return {{std::get<FrameAttr>(v).o_W, "frame/position"}};
}

/// One scale finding: `what` names the position ("'sponge1' (its attribute 'axis')").
void report_scale(const ReachModel& model, const Eigen::Vector3d& p_W, ScaleVerdict verdict,
                  const Origin& where, const std::string& what, std::vector<WorldIssue>& issues) {
  const double d = (p_W - model.base_W).norm();
  const std::string far = fmt::format(
      "{} is {:g} m from the arm's base, far outside its reach ({:g} m)", what, d, model.reach);
  if (verdict == ScaleVerdict::kFar) {
    issues.push_back(make_issue(DiagId::WorldOutOfReach, Severity::kWarning, where,
                                far + "; is the object in another frame or unit?"));
    return;
  }
  const bool mm = verdict == ScaleVerdict::kMillimetres;
  const double factor = mm ? 1000 : 100;
  issues.push_back(
      make_issue(DiagId::WorldLikelyUnit, Severity::kWarning, where,
                 fmt::format("{}; it looks like {} ({:g}/{:g} = {:g} m would be within reach)", far,
                             mm ? "millimetres" : "centimetres", d, factor, d / factor),
                 {"world positions are metres in the arm's base frame (docs/formats.md)"}));
}

}  // namespace

void check_scale(const World& world, std::vector<WorldIssue>& issues) {
  const ReachModel model = reach_model(world);
  if (world.manipulator) {
    const Manipulator& m = *world.manipulator;
    const ScaleVerdict v = judge_scale(model, m.p_WE);
    if (v != ScaleVerdict::kPlausible)
      report_scale(model, m.p_WE, v, child(m.origin, "position"),
                   m.name.empty() ? std::string("the manipulator")
                                  : fmt::format("the manipulator '{}'", m.name),
                   issues);
  }
  for (const WorldObject& o : world.objects) {
    bool reported = false;
    for (const WorldAttribute& a : o.attributes) {
      for (const auto& [p_W, token] : points_of(a.value)) {
        const ScaleVerdict v = judge_scale(model, p_W);
        if (v == ScaleVerdict::kPlausible) continue;
        report_scale(model, p_W, v, child(a.origin, token),
                     fmt::format("'{}' (its attribute '{}')", o.name, a.name), issues);
        reported = true;
        break;
      }
      if (reported) break;
    }
  }
}

bool has_errors(const std::vector<WorldIssue>& issues) {
  return std::any_of(issues.begin(), issues.end(),
                     [](const WorldIssue& i) { return i.severity == Severity::kError; });
}

World world_from_problem(std::shared_ptr<const syntax::Problem> problem,
                         std::vector<WorldIssue>& issues) {
  World world;
  world.file = problem->file;
  world.domain = problem->domain_name.text();
  for (const auto& o : problem->objects) {
    WorldObject object;
    object.name = o.name.text();
    for (const auto& t : o.types) object.types.emplace_back(t.text());
    object.origin = {problem->file, "", o.name.range};
    object.type_origin = {problem->file, "", o.type_range.valid() ? o.type_range : o.name.range};
    world.objects.push_back(std::move(object));
  }
  for (const auto& init : problem->init) {
    if (!init.fact) continue;
    const syntax::Formula& f = *init.fact;
    const Origin where{problem->file, "", init.range};
    if (f.kind == syntax::FormulaKind::kNot) {
      issues.push_back(make_issue(DiagId::WorldIgnoredFact, Severity::kWarning, where,
                                  "a negated init atom is redundant under the closed world "
                                  "assumption; it is skipped"));
      continue;
    }
    if (f.kind != syntax::FormulaKind::kAtom) continue;  // numeric (= (f) n): not evaluated
    WorldFact fact;
    fact.predicate = f.head.text();
    fact.origin = where;
    bool ground = true;
    for (const auto& t : f.args) {
      if (t.kind != syntax::Term::Kind::kName) {
        issues.push_back(make_issue(DiagId::WorldBadFact, Severity::kError,
                                    {problem->file, "", t.range},
                                    "init facts are ground: arguments must be object names"));
        ground = false;
        break;
      }
      fact.args.emplace_back(t.name.text());
    }
    if (ground) world.init.push_back(std::move(fact));
  }
  world.problem = std::move(problem);
  return world;
}

namespace {

class Validator {
 public:
  Validator(const DomainSymbols& symbols, const World& world, std::vector<WorldIssue>& issues)
      : symbols_(symbols), world_(world), issues_(issues) {}

  void run() {
    check_names();
    check_domain_name();
    check_objects();
    check_facts();
    check_attributes();
    check_needs();
    check_manipulator();
    check_scale(world_, issues_);
  }

 private:
  void report(DiagId id, const Origin& where, std::string message,
              std::vector<std::string> notes = {}) {
    const Severity sev = diag::info(id).default_severity;
    issues_.push_back(make_issue(id, sev, where, std::move(message), std::move(notes)));
  }

  /// Names with a control character (a JSON string can carry any): one error per name, shown
  /// escaped. The later checks pass over them, so the same name is not reported again as an
  /// unknown type, predicate or object. A problem's names were checked by the PDDL reader.
  void check_names() {
    if (world_.problem) return;
    auto check = [&](const std::string& name, const Origin& where, std::string_view what) {
      if (!diag::has_control_character(name)) return;
      report(
          DiagId::ControlCharacterInName, where,
          fmt::format("the {} name '{}' holds a control character", what, diag::escape_name(name)));
    };
    check(world_.domain, {world_.file, "/domain", {}}, "domain");
    for (const auto& o : world_.objects) {
      check(o.name, child(o.origin, "name"), "object");
      for (const auto& t : o.types) check(t, o.type_origin, "type");
      for (const auto& a : o.attributes) check(a.name, a.origin, "attribute");
    }
    for (const auto& f : world_.init) {
      if (!fact_has_control(f)) continue;
      report(DiagId::ControlCharacterInName, f.origin,
             fmt::format("the init fact '({}{})' holds a control character in a name",
                         diag::escape_name(f.predicate), escaped_args(f)));
    }
    if (world_.manipulator)
      check(world_.manipulator->name, child(world_.manipulator->origin, "name"), "manipulator");
  }

  static bool fact_has_control(const WorldFact& f) {
    return diag::has_control_character(f.predicate) ||
           std::any_of(f.args.begin(), f.args.end(),
                       [](const std::string& a) { return diag::has_control_character(a); });
  }

  static std::string escaped_args(const WorldFact& f) {
    std::string s;
    for (const auto& a : f.args) s += " " + diag::escape_name(a);
    return s;
  }

  static bool object_has_control(const WorldObject& o) {
    return diag::has_control_character(o.name) ||
           std::any_of(o.attributes.begin(), o.attributes.end(),
                       [](const WorldAttribute& a) { return diag::has_control_character(a.name); });
  }

  void check_domain_name() {
    if (world_.domain.empty() || lower(world_.domain) == symbols_.domain().name.key() ||
        diag::has_control_character(world_.domain))
      return;
    Origin where{world_.file, "/domain", {}};
    if (world_.problem) where = {world_.file, "", world_.problem->domain_name.range};
    report(DiagId::WorldDomainMismatch, where,
           fmt::format("the world is for domain '{}', but the domain file defines '{}'",
                       world_.domain, symbols_.domain().name.text()));
  }

  void check_objects() {
    std::map<std::string, const Origin*> seen;
    for (const auto& c : symbols_.constants()) seen.emplace(lower(c.name), nullptr);
    for (const auto& o : world_.objects) {
      TypeUnion types;
      for (const auto& t : o.types) {
        if (auto id = symbols_.find_type(t)) {
          types.push_back(*id);
          continue;
        }
        if (diag::has_control_character(t)) continue;  // check_names reported it
        std::vector<std::string> notes;
        add_note(notes, did_you_mean(t, symbols_.type_names()));
        notes.push_back("the domain declares the types " + join(symbols_.type_names()));
        report(DiagId::WorldUnknownType, o.type_origin,
               fmt::format("object '{}' has the unknown type '{}'", o.name, t), std::move(notes));
      }
      // An object whose type is unknown (reported above) is not checked any further against
      // types: every fact, attribute and need of it would report the same typo again.
      if (types.size() < o.types.size()) unknown_type_.insert(lower(o.name));
      if (types.empty()) types.push_back(kObjectType);
      object_types_[lower(o.name)] = types;
      auto [it, fresh] = seen.emplace(lower(o.name), &o.origin);
      if (!fresh) {
        std::vector<std::string> notes;
        if (it->second == nullptr)
          notes.push_back(
              "the domain declares it as a constant; a constant is an object of "
              "every problem already");
        else
          notes.push_back("first declared at " + describe(*it->second));
        report(DiagId::WorldDuplicateObject, o.origin,
               fmt::format("the object '{}' is declared twice", o.name), std::move(notes));
      }
    }
    for (const auto& c : symbols_.constants()) object_types_.emplace(lower(c.name), c.types);
  }

  static std::string describe(const Origin& o) {
    return o.path.empty() ? std::string("an earlier entry") : o.path;
  }

  static std::string join(const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
  }

  std::vector<std::string> object_names() const {
    std::vector<std::string> names;
    for (const auto& o : world_.objects) names.push_back(o.name);
    for (const auto& c : symbols_.constants()) names.push_back(c.name);
    return names;
  }

  void check_facts() {
    std::vector<std::string> predicate_names;
    for (const auto& p : symbols_.predicates()) predicate_names.push_back(p.name);
    for (std::size_t i = 0; i < world_.init.size(); ++i) {
      const WorldFact& f = world_.init[i];
      if (fact_has_control(f)) continue;  // check_names reported it
      const PredicateInfo* p = symbols_.find_predicate(f.predicate);
      if (!p) {
        std::vector<std::string> notes;
        add_note(notes, did_you_mean(f.predicate, predicate_names));
        report(DiagId::WorldUnknownPredicate, f.origin,
               fmt::format("the domain declares no predicate '{}'", f.predicate), std::move(notes));
        continue;
      }
      if (p->derived) {
        report(DiagId::WorldUnknownPredicate, f.origin,
               fmt::format("'{}' is a derived predicate: its rules compute it, init cannot set "
                           "it",
                           p->name));
        continue;
      }
      if (f.args.size() != p->params.size()) {
        report(DiagId::WorldFactArity, f.origin,
               fmt::format("'{}' takes {} argument{}, got {}", p->name, p->params.size(),
                           p->params.size() == 1 ? "" : "s", f.args.size()),
               {signature(*p)});
        continue;
      }
      for (std::size_t k = 0; k < f.args.size(); ++k) {
        auto it = object_types_.find(lower(f.args[k]));
        if (it == object_types_.end()) {
          std::vector<std::string> notes;
          add_note(notes, did_you_mean(f.args[k], object_names()));
          report(DiagId::WorldUnknownObject, f.origin,
                 fmt::format("argument {} of '{}' names the unknown object '{}'", k + 1, p->name,
                             f.args[k]),
                 std::move(notes));
          continue;
        }
        if (!symbols_.fits(it->second, p->params[k]) && !type_unknown(f.args[k]))
          report(DiagId::WorldFactTypeMismatch, f.origin,
                 fmt::format("argument {} of '{}' must be of type {}, but '{}' is of type {}",
                             k + 1, p->name, symbols_.spell(p->params[k]), f.args[k],
                             symbols_.spell(it->second)),
                 {signature(*p)});
      }
    }
  }

  std::string signature(const PredicateInfo& p) const {
    std::string s = "declared as (" + p.name;
    for (std::size_t k = 0; k < p.params.size(); ++k)
      s += fmt::format(" ?{} - {}", k + 1, symbols_.spell(p.params[k]));
    return s + ")";
  }

  bool type_unknown(const std::string& object) const {
    return unknown_type_.count(lower(object)) > 0;
  }

  const TypeUnion& types_of(const WorldObject& o) const { return object_types_.at(lower(o.name)); }

  void check_attributes() {
    for (const auto& o : world_.objects) {
      const TypeUnion& types = types_of(o);
      std::set<std::string> seen;
      for (const auto& a : o.attributes) {
        if (diag::has_control_character(a.name)) continue;  // check_names reported it
        if (!seen.insert(lower(a.name)).second) {
          report(DiagId::WorldBadValue, a.origin,
                 fmt::format("the attribute '{}' of '{}' is given twice", a.name, o.name));
          continue;
        }
        const AttributeInfo* info = symbols_.find_attribute(a.name);
        std::vector<std::string> available;
        for (TypeId t : types)
          for (const auto* x : symbols_.attributes_of(t)) available.push_back(x->name);
        if (!info || !symbols_.fits(types, info->owner)) {
          if (info && type_unknown(o.name)) continue;
          std::vector<std::string> notes;
          add_note(notes, did_you_mean(a.name, available));
          notes.push_back(
              available.empty()
                  ? fmt::format("the domain declares no attributes for {}", symbols_.spell(types))
                  : fmt::format("attributes of {}: {}", symbols_.spell(types), join(available)));
          report(DiagId::WorldUnknownAttribute, a.origin,
                 info ? fmt::format("'{}' is declared for {}, not for '{}' of type {}", a.name,
                                    symbols_.spell(info->owner), o.name, symbols_.spell(types))
                      : fmt::format("the domain declares no attribute '{}'", a.name),
                 std::move(notes));
          continue;
        }
        const auto given = descriptor::kind_of(a.value);
        if (given != info->kind)
          report(DiagId::WorldAttributeKind, a.origin,
                 fmt::format("'{}' is declared as a {}, but a {} is given", a.name,
                             descriptor::kind_name(info->kind), descriptor::kind_name(given)));
      }
    }
  }

  /// Objects that may bind parameter `p` of `action`: of its type and satisfying the static
  /// unary atoms on it in the precondition's top-level conjunction (the paper's `(sponge ?s)`).
  bool may_bind(const syntax::Action& action, std::uint32_t p, const WorldObject& o) const {
    if (!symbols_.fits(types_of(o), symbols_.resolve(action.params[p]))) return false;
    if (!action.precondition) return true;
    std::vector<const syntax::Formula*> stack{action.precondition};
    while (!stack.empty()) {
      const syntax::Formula* f = stack.back();
      stack.pop_back();
      if (f->kind == syntax::FormulaKind::kAnd) {
        for (const auto& c : f->children) stack.push_back(c);
        continue;
      }
      if (f->kind != syntax::FormulaKind::kAtom || f->args.size() != 1 ||
          f->args[0].kind != syntax::Term::Kind::kVariable ||
          f->args[0].name.key() != action.params[p].name.key())
        continue;
      const PredicateInfo* info = symbols_.find_predicate(f->head.key());
      if (!info || info->fluent) continue;
      const bool holds = std::any_of(world_.init.begin(), world_.init.end(), [&](const auto& x) {
        return x.args.size() == 1 && lower(x.predicate) == f->head.key() &&
               lower(x.args[0]) == lower(o.name);
      });
      if (!holds) return false;
    }
    return true;
  }

  void check_needs() {
    const auto& actions = symbols_.domain().actions;
    // (object, attribute) -> the actions that need it, each with the first call that does.
    std::map<std::pair<std::size_t, std::string>, std::vector<std::pair<std::string, std::string>>>
        missing;
    for (const auto& need : symbols_.attribute_needs()) {
      const syntax::Action& action = actions[need.action];
      for (std::size_t i = 0; i < world_.objects.size(); ++i) {
        const WorldObject& o = world_.objects[i];
        if (o.find_attribute(need.attribute) || type_unknown(o.name) || object_has_control(o) ||
            !may_bind(action, need.parameter, o))
          continue;
        // One root cause, one diagnostic: a value that was given but is unusable is
        // already reported where it stands.
        if (std::any_of(o.invalid_attributes.begin(), o.invalid_attributes.end(),
                        [&](const std::string& a) { return lower(a) == need.attribute; }))
          continue;
        const AttributeInfo* info = symbols_.find_attribute(need.attribute);
        if (!info || !symbols_.fits(types_of(o), info->owner)) continue;  // a domain error
        auto& uses = missing[{i, info->name}];
        const bool known = std::any_of(
            uses.begin(), uses.end(), [&](const auto& u) { return u.first == action.name.text(); });
        if (!known)
          uses.emplace_back(action.name.text(),
                            fmt::format("({} {} {})", need.descriptor,
                                        action.params[need.parameter].name.text(), info->name));
      }
    }
    for (const auto& [key, uses] : missing) {
      const WorldObject& o = world_.objects[key.first];
      const AttributeInfo* info = symbols_.find_attribute(key.second);
      std::string who;
      for (std::size_t k = 0; k < uses.size(); ++k)
        who += (k == 0                 ? ""
                : k + 1 == uses.size() ? " and "
                                       : ", ") +
               fmt::format("'{}' {}", uses[k].first, uses[k].second);
      report(
          DiagId::WorldMissingAttribute, child(o.origin, "attributes"),
          fmt::format("'{}' has no attribute '{}' ({}), which {} {}", o.name, key.second,
                      descriptor::kind_name(info->kind), who, uses.size() == 1 ? "needs" : "need"),
          {fmt::format("add \"{}\": {{\"{}\": ...}} to its attributes", key.second,
                       descriptor::kind_name(info->kind))});
    }
  }

  void check_manipulator() {
    if (!world_.manipulator || world_.manipulator->name.empty() ||
        diag::has_control_character(world_.manipulator->name))
      return;
    const Manipulator& m = *world_.manipulator;
    const WorldObject* o = world_.find_object(m.name);
    const Origin where = child(m.origin, "name");
    if (!o) {
      std::vector<std::string> notes;
      add_note(notes, did_you_mean(m.name, object_names()));
      report(DiagId::WorldManipulator, where,
             fmt::format("the manipulator '{}' is not an object of the world", m.name),
             std::move(notes));
      return;
    }
    if (auto t = symbols_.find_type("manipulator");
        t && !type_unknown(o->name) && !symbols_.fits(types_of(*o), {*t}))
      report(DiagId::WorldManipulator, where,
             fmt::format("the manipulator '{}' is of type {}, not manipulator", m.name,
                         symbols_.spell(types_of(*o))));
  }

  const DomainSymbols& symbols_;
  const World& world_;
  std::vector<WorldIssue>& issues_;
  std::map<std::string, TypeUnion> object_types_;
  std::set<std::string> unknown_type_;  ///< objects (lower case) with a type the domain lacks
};

WorldIssue unreadable(const std::string& path, const source::ReadResult& r) {
  return make_issue(DiagId::WorldUnreadable, Severity::kError, {},
                    fmt::format("cannot read '{}': {}", path, r.message));
}

}  // namespace

bool is_json_world(std::string_view text) {
  // A UTF-8 byte-order mark (editors on Windows write one) is skipped, as the JSON parser does.
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  for (char c : text) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') continue;
    return c == '{' || c == '[';
  }
  return false;
}

void validate_world(const DomainSymbols& symbols, const World& world,
                    std::vector<WorldIssue>& issues) {
  Validator(symbols, world, issues).run();
}

LoadedWorld load_world(source::SourceManager& sm, const std::string& world_path,
                       const std::string& geometry_path, diag::DiagnosticEngine& diags) {
  const source::ReadResult r = sm.read_file(world_path);
  if (!r.ok()) {
    LoadedWorld out;
    out.issues.push_back(unreadable(world_path, r));
    return out;
  }
  return load_world(sm, r.file, geometry_path, diags);
}

LoadedWorld load_world(source::SourceManager& sm, source::FileId file,
                       const std::string& geometry_path, diag::DiagnosticEngine& diags) {
  LoadedWorld out;
  if (is_json_world(sm.text(file))) {
    out.world = read_world_json(sm, file, out.issues);
    if (out.world && !geometry_path.empty())
      out.issues.push_back(make_issue(DiagId::WorldUnknownKey, Severity::kWarning, {file, "", {}},
                                      "a geometry file is only read with a PDDL problem; a JSON "
                                      "world carries its own geometry"));
    return out;
  }
  syntax::ParsedFile parsed = syntax::parse_file(sm, file, diags);
  if (!parsed.problem) {
    if (!diags.has_errors())
      out.issues.push_back(make_issue(
          DiagId::WorldSyntax, Severity::kError, {file, "", {file, 0, 0}},
          parsed.domain ? "this is a domain, not a world (a JSON world or a PDDL problem)"
                        : "not a JSON world or a PDDL problem"));
    return out;
  }
  out.world = world_from_problem(std::shared_ptr<const syntax::Problem>(std::move(parsed.problem)),
                                 out.issues);
  if (!geometry_path.empty()) {
    const source::ReadResult g = sm.read_file(geometry_path);
    if (!g.ok())
      out.issues.push_back(unreadable(geometry_path, g));
    else
      read_geometry_json(sm, g.file, *out.world, out.issues);
  } else {
    read_embedded_geometry(sm, file, *out.world, out.issues);
  }
  return out;
}

void read_embedded_geometry(source::SourceManager& sm, source::FileId problem, World& world,
                            std::vector<WorldIssue>& issues) {
  const std::vector<GeometryBlock> blocks = find_geometry_blocks(sm.text(problem));
  if (blocks.empty()) return;
  const std::string name(sm.name(problem));
  for (std::size_t k = 1; k < blocks.size(); ++k)
    issues.push_back(make_issue(
        DiagId::WorldSyntax, Severity::kError,
        {problem, "", {problem, blocks[k].opening_offset, blocks[k].opening_end}},
        fmt::format("a second '; geometry:' block (the first opens on line {}): one problem "
                    "carries one geometry",
                    blocks[0].opening_line)));
  const GeometryBlock& block = blocks[0];
  if (block.line_count == 0) {
    issues.push_back(make_issue(
        DiagId::WorldSyntax, Severity::kError,
        {problem, "", {problem, block.opening_offset, block.opening_end}},
        "the '; geometry:' block is empty: its JSON goes on the comment lines that follow it"));
    return;
  }
  // An excerpt of the problem file: problems in the JSON show the file's name and lines.
  const source::FileId json = sm.add_excerpt(name, block.json, block.first_line);
  read_geometry_json(sm, json, world, issues);
}

void report_issues(const source::SourceManager& sm, const std::vector<WorldIssue>& issues,
                   diag::DiagnosticEngine& diags) {
  for (const auto& issue : issues) {
    source::SourceRange range = issue.where.range;
    std::string message = issue.message;
    if (!issue.where.path.empty() || (!range.valid() && issue.where.file != source::kNoFile)) {
      const std::string shown = issue.where.path.empty() ? "/" : issue.where.path;
      message = diag::escape_name(shown) + ": " + message;  // a key may hold a control character
      if (!range.valid()) {
        if (auto span = locate_json_pointer(sm.text(issue.where.file), issue.where.path)) {
          // Unknown keys point at the key, everything else at the value.
          const bool at_key =
              issue.id == DiagId::WorldUnknownKey && span->key_end > span->key_begin;
          range = {issue.where.file, at_key ? span->key_begin : span->value_begin,
                   at_key ? span->key_end : span->value_end};
        } else {
          range = {issue.where.file, 0, 0};
        }
      }
    }
    auto& d = diags.report(issue.id, range, message);
    for (const auto& n : issue.notes) d.note(n);
  }
}

namespace {

void validate_and_report(const source::SourceManager& sm, const DomainSymbols& symbols,
                         LoadedWorld& loaded, diag::DiagnosticEngine& diags) {
  if (loaded.world) validate_world(symbols, *loaded.world, loaded.issues);
  report_issues(sm, loaded.issues, diags);
}

}  // namespace

bool check_world(source::SourceManager& sm, const syntax::Domain& domain,
                 const std::string& world_path, diag::DiagnosticEngine& diags,
                 const std::string& geometry_path) {
  const std::size_t errors_before = diags.error_count();
  LoadedWorld loaded = load_world(sm, world_path, geometry_path, diags);
  validate_and_report(sm, DomainSymbols(domain), loaded, diags);
  return diags.error_count() == errors_before;
}

bool check_world(source::SourceManager& sm, const DomainSymbols& symbols, source::FileId file,
                 diag::DiagnosticEngine& diags, std::optional<World>* loaded) {
  const std::size_t errors_before = diags.error_count();
  LoadedWorld read = load_world(sm, file, {}, diags);
  validate_and_report(sm, symbols, read, diags);
  if (loaded) *loaded = std::move(read.world);
  return diags.error_count() == errors_before;
}

}  // namespace mdesc::world
