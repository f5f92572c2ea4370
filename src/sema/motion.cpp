// :motion clauses and geometric preconditions: descriptor calls against the registry and the
// declared attributes.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "checker.hpp"
#include "suggest.hpp"
#include "typed_list.hpp"

namespace mdesc::sema {

using descriptor::DescriptorInfo;
using diag::DiagId;
using syntax::Formula;
using syntax::FormulaKind;
using syntax::MotionArg;

namespace {

std::string accepted_kinds(const DescriptorInfo& d) {
  std::vector<std::string_view> names;
  for (auto k : descriptor::all_kinds())
    if (descriptor::accepts(d, k)) names.push_back(descriptor::kind_name(k));
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i) s += i + 1 == names.size() ? " or " : ", ";
    s += names[i];
  }
  return s;
}

std::string shape(const DescriptorInfo& d) {
  return d.takes_number ? fmt::format("({} ?object attribute {})", d.name, d.number_name)
                        : fmt::format("({} ?object attribute)", d.name);
}

std::string takes(const DescriptorInfo& d) {
  return d.takes_number
             ? fmt::format("'{}' takes 3 arguments: an object, one of its attributes and {}",
                           d.name, d.number_name)
             : fmt::format("'{}' takes 2 arguments: an object and one of its attributes", d.name);
}

std::string kind_of(const AttributeInfo& a) {
  return a.kind ? std::string(descriptor::kind_name(*a.kind)) : std::string("?");
}

/// "axis (line), roi (plane)" or "no attributes". A name declared twice is listed once.
std::string describe_attributes(const std::vector<const AttributeInfo*>& attrs) {
  if (attrs.empty()) return "no attributes";
  std::string s;
  std::vector<std::string_view> listed;
  for (const AttributeInfo* a : attrs) {
    if (std::find(listed.begin(), listed.end(), a->decl->name.key()) != listed.end()) continue;
    listed.push_back(a->decl->name.key());
    if (!s.empty()) s += ", ";
    s += fmt::format("{} ({})", a->decl->name.text(), kind_of(*a));
  }
  return s;
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Type inference for untyped (paper-style) parameters

const DescriptorInfo* Checker::find_descriptor(std::string_view key) const {
  auto it = descriptors_.find(key);
  return it == descriptors_.end() ? nullptr : it->second;
}

void Checker::infer_parameter_types(const Formula* precondition) {
  const std::size_t n = action_.action ? action_.action->params.size() : 0;
  if (inferred_.size() < n) inferred_.resize(n);
  for (auto& v : inferred_) v.clear();
  if (!precondition || !action_.action) return;
  // Only the top-level conjunction says "?s is a sponge" unconditionally.
  auto& stack = formula_stack_;
  stack.assign(1, precondition);
  while (!stack.empty()) {
    const Formula* f = stack.back();
    stack.pop_back();
    if (f->kind == FormulaKind::kAnd) {
      for (const auto& c : f->children) stack.push_back(c);
      continue;
    }
    if (f->kind != FormulaKind::kAtom || f->args.size() != 1 ||
        f->args[0].kind != syntax::Term::Kind::kVariable)
      continue;
    auto type = t_.find_type(f->head.key());
    if (!type) continue;
    const auto& params = action_.action->params;
    for (std::size_t i = 0; i < params.size(); ++i)
      if (params[i].name.key() == f->args[0].name.key()) inferred_[i].push_back(*type);
  }
}

std::optional<TypeSet> Checker::parameter_types_for_attributes(int index) const {
  const auto i = static_cast<std::size_t>(index);
  TypeSet types;
  if (!action_.action->params[i].types.empty()) types = scope_[i].types;
  for (TypeId t : inferred_[i]) types.push_back(t);
  if (types.empty()) return std::nullopt;
  for (TypeId t : types)
    if (t == kUnresolvedType || t_.type(t).unresolved_ancestry) return std::nullopt;
  return types;
}

std::vector<const AttributeInfo*> Checker::attributes_available(const TypeSet& types) const {
  std::vector<const AttributeInfo*> out;
  for (TypeId t : types)
    for (const AttributeInfo* attr : t_.attributes_of(t))
      if (std::find(out.begin(), out.end(), attr) == out.end()) out.push_back(attr);
  return out;
}

// ---------------------------------------------------------------------------------------
// Calls

void Checker::check_motion(const syntax::Motion& motion) {
  if (motion.calls.empty()) {
    diags_
        .report(DiagId::EmptyMotion, motion.range,
                fmt::format(":motion of {} holds no descriptor call", owner()))
        .note(
            "describe the motion, e.g. :motion (and (perpendicular-to ?o axis) "
            "(direction-of ?o axis)), or leave :motion out");
    return;
  }
  for (const auto& call : motion.calls) {
    if (call.has_weight && !(std::isfinite(call.weight) && call.weight > 0))
      diags_.report(
          DiagId::BadWeight, call.weight_range.valid() ? call.weight_range : call.range,
          fmt::format("the weight of a call must be a positive number, not {}", call.weight));
    call_args_.clear();
    for (const auto& a : call.args)
      call_args_.push_back(CallArg{a.kind, &a.name, a.number, a.range});
    check_call(CallView{&call.descriptor, call_args_, call.range});
  }
}

void Checker::check_geometric_precondition(const Formula& f) {
  call_args_.clear();
  for (const auto& t : f.args) {
    using K = syntax::Term::Kind;
    if (t.kind == K::kNested || t.kind == K::kFunction) {
      mark_nested_uses(t);
      return;  // the parser has reported the nested term
    }
    const MotionArg::Kind kind = t.kind == K::kVariable ? MotionArg::Kind::kVariable
                                 : t.kind == K::kNumber ? MotionArg::Kind::kNumber
                                                        : MotionArg::Kind::kName;
    call_args_.push_back(CallArg{kind, &t.name, t.number, t.range});
  }
  need(Feature::kMotionDescriptors, f.head.range);
  check_call(CallView{&f.head, call_args_, f.range});
}

void Checker::check_call(const CallView& call) {
  const DescriptorInfo* d = find_descriptor(call.descriptor->key());
  if (!d) {
    report_unknown_descriptor(call);
    return;
  }
  const std::size_t arity = static_cast<std::size_t>(descriptor::arity(*d));
  const auto& args = call.args;
  const Binding* object = args.empty() ? nullptr : check_call_object(*d, args[0]);

  // A list argument was reported by the parser and dropped from `args`: counting would
  // repeat that diagnostic as a missing argument.
  const std::string_view written = sm_.text(call.range);
  const bool dropped_list = written.find('(', 1) != std::string_view::npos;
  if (args.size() < arity && dropped_list) return;
  if (args.size() < arity) {
    report_missing_arguments(*d, call, object);
    return;
  }
  if (args.size() > arity) {
    diags_
        .report(DiagId::ExtraDescriptorArgument, source::join(args[arity].range, args.back().range),
                fmt::format("{}, but {} are given", takes(*d), args.size()))
        .note(fmt::format("a call is written {}", shape(*d)));
  }
  check_attribute_argument(*d, args[0], object, args[1]);
  if (d->takes_number) check_number_argument(*d, args[2]);
}

void Checker::report_unknown_descriptor(const CallView& call) {
  const syntax::Name& name = *call.descriptor;
  std::vector<std::string_view> names;
  std::string all;
  for (const auto& info : descriptor::all_descriptors()) {
    names.push_back(info.name);
    if (!all.empty()) all += ", ";
    all += info.name;
  }
  // Its arguments still name parameters and attributes: they are not unused.
  for (const CallArg& a : call.args) {
    if (a.kind == MotionArg::Kind::kVariable) {
      if (const Binding* b = lookup(a.name->key()); b && b->param >= 0)
        action_.used[static_cast<std::size_t>(b->param)] = 1;
    } else if (a.kind == MotionArg::Kind::kName) {
      for (const AttributeInfo* attr : t_.attributes_named(a.name->key()))
        attribute_used_[t_.attribute_index(attr)] = 1;
    }
  }
  const auto meant = suggest_.closest(name.key(), names);
  auto& diag = diags_.report(
      DiagId::UnknownDescriptor, name.range,
      meant ? fmt::format("unknown motion descriptor '{}'; did you mean '{}'?", name.text(), *meant)
            : fmt::format("unknown motion descriptor '{}'", name.text()));
  diag.note(fmt::format("the descriptors are {}", all));
  if (meant) diag.fixit(name.range, std::string(*meant));
}

const Binding* Checker::check_call_object(const DescriptorInfo& d, const CallArg& a) {
  if (a.kind != MotionArg::Kind::kVariable) {
    auto& diag = diags_.report(
        DiagId::DescriptorObjectNotParameter, a.range,
        fmt::format(
            "the first argument of '{}' must be a parameter of action '{}', not '{}'", d.name,
            action_.action->name.text(),
            a.kind == MotionArg::Kind::kNumber ? fmt::format("{}", a.number) : a.name->text()));
    note_scope(diag);
    diag.note(fmt::format("a call is written {}", shape(d)));
    return nullptr;
  }
  const Binding* object = lookup(a.name->key());
  if (object && object->param >= 0) {
    action_.used[static_cast<std::size_t>(object->param)] = 1;
    return object;
  }
  std::vector<std::string_view> names;
  for (const auto& p : action_.action->params) names.push_back(p.name.key());
  auto& diag = diags_.report(DiagId::UndeclaredVariable, a.range,
                             fmt::format("'{}' is not a parameter of action '{}'{}", a.name->text(),
                                         action_.action->name.text(),
                                         suggest_.did_you_mean_variable(a.name->key(), names)));
  note_scope(diag);
  return nullptr;
}

void Checker::report_missing_arguments(const DescriptorInfo& d, const CallView& call,
                                       const Binding* object) {
  const auto& args = call.args;
  const SourceRange where = args.empty() ? call.range : args.back().range;
  if (args.size() >= 2) {
    diags_
        .report(DiagId::MissingDescriptorArgument, call.range,
                fmt::format("'{}' needs {} as its third argument", d.name, d.number_name))
        .note(fmt::format("a call is written {}", shape(d)));
    check_attribute_argument(d, args[0], object, args[1]);
    return;
  }
  const std::string who =
      args.empty() ? std::string("an object") : fmt::format("'{}'", args[0].name->text());
  auto& diag = diags_.report(
      DiagId::MissingDescriptorArgument, args.empty() ? call.range : call.descriptor->range,
      args.empty() ? fmt::format("'{}' needs an object and one of its attributes", d.name)
                   : fmt::format("'{}' is missing its attribute: which attribute of {} should "
                                 "the motion follow?",
                                 d.name, who));
  diag.note(takes(d));
  if (!object) return;
  auto types = parameter_types_for_attributes(object->param);
  if (!types) return;
  const auto all = attributes_available(*types);
  std::vector<const AttributeInfo*> fitting;
  for (const AttributeInfo* attr : all)
    if (attr->kind && descriptor::accepts(d, *attr->kind)) fitting.push_back(attr);
  diag.note(fmt::format("{} ({}) has {}", args[0].name->text(), t_.describe(*types),
                        describe_attributes(all)));
  // Exactly one attribute fits: it is the only way to complete the call.
  if (fitting.size() == 1 && !d.takes_number) {
    diag.fixit(SourceRange{where.file, where.end, where.end},
               fmt::format(" {}", fitting[0]->decl->name.text()));
    attribute_used_[t_.attribute_index(fitting[0])] = 1;
  }
}

void Checker::check_number_argument(const DescriptorInfo& d, const CallArg& n) {
  if (n.kind != MotionArg::Kind::kNumber) {
    diags_
        .report(DiagId::BadNumberArgument, n.range,
                fmt::format("the third argument of '{}' is {} (a number), not '{}'", d.name,
                            d.number_name, n.name->text()))
        .note(fmt::format("a call is written {}", shape(d)));
  } else if (!(n.number >= 0 && n.number <= 180)) {
    diags_.report(DiagId::BadNumberArgument, n.range,
                  fmt::format("the angle of '{}' must lie between 0 and 180 degrees, not {}",
                              d.name, n.number));
  }
}

void Checker::check_attribute_argument(const DescriptorInfo& d, const CallArg& object_arg,
                                       const Binding* object, const CallArg& a) {
  std::optional<TypeSet> types;
  if (object) types = parameter_types_for_attributes(object->param);
  // Only diagnostics need these; computing them for every call would make lint quadratic.
  const auto object_text = [&] {
    return object ? fmt::format("{} ({})", object_arg.name->text(),
                                types ? t_.describe(*types) : std::string("untyped"))
                  : std::string();
  };
  const auto available = [&] {
    return types ? attributes_available(*types) : std::vector<const AttributeInfo*>{};
  };

  if (a.kind == MotionArg::Kind::kNumber) {
    diags_
        .report(DiagId::BadNumberArgument, a.range,
                fmt::format("the second argument of '{}' must be an attribute name, not a number",
                            d.name))
        .note(fmt::format("a call is written {}", shape(d)));
    return;
  }
  if (a.kind == MotionArg::Kind::kVariable) {
    const Binding* b = lookup(a.name->key());
    const bool is_param = b && b->param >= 0;
    auto& diag = diags_.report(
        DiagId::VariableAsAttribute, a.range,
        is_param ? fmt::format("'{}' is a parameter, but the second argument of '{}' must be an "
                               "attribute of {}",
                               a.name->text(), d.name,
                               object ? object_arg.name->text() : std::string("the object"))
                 : fmt::format("'{}' is not a parameter of action '{}'", a.name->text(),
                               action_.action->name.text()));
    if (is_param) action_.used[static_cast<std::size_t>(b->param)] = 1;
    diag.note(
        fmt::format("{}; {} takes an object and one of its attributes",
                    action_.action->params.empty()
                        ? std::string("the action has no parameters")
                        : fmt::format("parameters of '{}' are {}", action_.action->name.text(),
                                      list_names(action_.action->params)),
                    d.name));
    // `?frame` where the object has an attribute `frame` of a kind that fits: drop the '?'.
    const std::string_view bare = std::string_view(a.name->key()).substr(1);
    const auto attrs = available();
    for (const AttributeInfo* attr : attrs) {
      if (attr->decl->name.key() != bare) continue;
      if (attr->kind && descriptor::accepts(d, *attr->kind)) {
        diag.note(fmt::format("did you mean the attribute '{}' of {}?", attr->decl->name.text(),
                              object_arg.name->text()));
        diag.fixit(a.range, std::string(attr->decl->name.text()));
        attribute_used_[t_.attribute_index(attr)] = 1;
      }
      return;
    }
    if (types) diag.note(fmt::format("{} has {}", object_text(), describe_attributes(attrs)));
    return;
  }

  // An attribute name.
  const auto named = t_.attributes_named(a.name->key());
  for (const AttributeInfo* attr : named) attribute_used_[t_.attribute_index(attr)] = 1;
  if (named.empty()) {
    const auto attrs = available();
    std::vector<std::string_view> names;
    names.reserve(attrs.size());
    for (const AttributeInfo* attr : attrs) names.push_back(attr->decl->name.key());
    if (names.empty()) names = suggest_.names(NameKind::kAttribute);
    auto& diag = diags_.report(DiagId::UnknownAttribute, a.range,
                               fmt::format("unknown attribute '{}'{}", a.name->text(),
                                           suggest_.did_you_mean(a.name->key(), names)));
    if (types)
      diag.note(fmt::format("{} has {}", object_text(), describe_attributes(attrs)));
    else if (t_.attributes().empty())
      diag.note(
          "the domain declares no attributes; declare them in (:attributes (NAME ?x - TYPE) - "
          "KIND)");
    return;
  }
  const AttributeInfo* found = nullptr;
  if (types) {
    for (TypeId t : *types)
      if ((found = t_.find_attribute(a.name->key(), t))) break;
    // A declaration whose type is unknown (already reported) might be the one meant.
    for (const AttributeInfo* attr : named)
      if (!found &&
          std::find(attr->types.begin(), attr->types.end(), kUnresolvedType) != attr->types.end())
        found = attr;
    if (!found) {
      auto& diag = diags_.report(
          DiagId::AttributeNotForType, a.range,
          fmt::format("'{}' is not an attribute of {}", a.name->text(), object_text()));
      diag.note(fmt::format("{} has {}", object_text(), describe_attributes(available())));
      diag.note(fmt::format("'{}' is declared for {}", named[0]->decl->name.text(),
                            t_.describe(named[0]->types)),
                named[0]->decl->range);
      return;
    }
  } else {
    // The object's type is unknown (untyped, nothing inferred): the kind can still be checked
    // when every declaration of the name agrees.
    found = named[0];
    for (const AttributeInfo* attr : named)
      if (attr->kind != found->kind) return;
  }
  if (found->kind && !descriptor::accepts(d, *found->kind)) {
    diags_
        .report(DiagId::AttributeKindNotAccepted, a.range,
                fmt::format("'{}' does not accept a {}: '{}' is a {}", d.name, kind_of(*found),
                            a.name->text(), kind_of(*found)))
        .note(fmt::format("'{}' accepts a {}", d.name, accepted_kinds(d)))
        .note(fmt::format("'{}' is declared here", found->decl->name.text()), found->decl->range);
  }
}

}  // namespace mdesc::sema
