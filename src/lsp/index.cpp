#include "index.hpp"

#include <algorithm>
#include <unordered_set>

#include "mdesc/descriptor/registry.hpp"

namespace mdesc::lsp {
namespace {

using syntax::Formula;
using syntax::FormulaKind;
using syntax::Name;
using syntax::Term;
using syntax::TypedName;

/// Walks the AST once, collecting occurrences. Variables resolve to the innermost list that
/// declares them (an action's parameters, a quantifier's variables).
class Builder {
 public:
  Builder(const syntax::Domain& d, std::vector<Occurrence>& out) : d_(d), out_(out) {
    for (const auto& a : d.attributes) attributes_.insert(std::string(a.name.key()));
    for (const auto& c : d.constants) constants_.insert(std::string(c.name.key()));
    for (const auto& p : d.predicates) predicates_.insert(std::string(p.name.key()));
  }

  void run() {
    for (const TypedName& t : d_.types) {
      declare(SymbolKind::kType, t.name, join_typed(t));
      types(t);
    }
    for (const TypedName& c : d_.constants) {
      declare(SymbolKind::kConstant, c.name, join_typed(c));
      types(c);
    }
    for (const auto& p : d_.predicates) {
      declare(SymbolKind::kPredicate, p.name, p.range);
      variables(p.params);
    }
    for (const auto& f : d_.functions) {
      declare(SymbolKind::kFunction, f.name, f.range);
      variables(f.params);
    }
    for (const auto& a : d_.attributes) {
      declare(SymbolKind::kAttribute, a.name, a.range);
      variables(a.params);
    }
    for (const auto& r : d_.derived) {
      use(SymbolKind::kPredicate, r.head.name);
      const std::size_t mark = scopes_.size();
      variables(r.head.params);
      formula(r.body);
      scopes_.resize(mark);
    }
    for (std::uint32_t i = 0; i < d_.actions.size(); ++i) {
      const syntax::Action& a = d_.actions[i];
      action_ = i;
      declare(SymbolKind::kAction, a.name, a.range);
      const std::size_t mark = scopes_.size();
      variables(a.params);
      formula(a.precondition);
      formula(a.effect);
      if (a.motion)
        for (const auto& call : a.motion->calls) motion_call(call);
      scopes_.resize(mark);
      action_ = Occurrence::kNoAction;
    }
  }

 private:
  struct Scope {
    std::uint32_t id;
    std::vector<std::string> keys;
  };

  static source::SourceRange join_typed(const TypedName& t) {
    return t.type_range.valid() ? source::join(t.name.range, t.type_range) : t.name.range;
  }

  Occurrence& add(SymbolKind kind, const Name& n, bool declaration) {
    Occurrence o;
    o.kind = kind;
    o.key = std::string(n.key());
    o.begin = n.range.begin;
    o.end = n.range.end;
    o.declaration = declaration;
    o.action = action_;
    out_.push_back(std::move(o));
    return out_.back();
  }
  void declare(SymbolKind kind, const Name& n, source::SourceRange whole) {
    if (!n.range.valid() || n.text().empty()) return;
    Occurrence& o = add(kind, n, true);
    o.decl_begin = whole.valid() ? whole.begin : n.range.begin;
    o.decl_end = whole.valid() ? whole.end : n.range.end;
  }
  void use(SymbolKind kind, const Name& n) {
    if (n.range.valid() && !n.text().empty()) add(kind, n, false);
  }
  void types(const TypedName& t) {
    for (const Name& type : t.types) use(SymbolKind::kType, type);
  }
  /// A new scope declaring `vars` (left open: the caller closes it).
  void variables(syntax::Seq<TypedName> vars) {
    Scope s{++next_scope_, {}};
    for (const TypedName& v : vars) {
      if (v.name.range.valid() && !v.name.text().empty()) {
        Occurrence& o = add(SymbolKind::kParameter, v.name, true);
        o.scope = s.id;
        const source::SourceRange whole = join_typed(v);
        o.decl_begin = whole.begin;
        o.decl_end = whole.end;
        s.keys.emplace_back(v.name.key());
      }
      types(v);
    }
    scopes_.push_back(std::move(s));
  }
  void variable(const Name& n) {
    if (!n.range.valid()) return;
    Occurrence& o = add(SymbolKind::kParameter, n, false);
    for (auto s = scopes_.rbegin(); s != scopes_.rend(); ++s)
      if (std::find(s->keys.begin(), s->keys.end(), o.key) != s->keys.end()) {
        o.scope = s->id;
        return;
      }
    o.scope = 0xfffffff0u;  // undeclared: its own, so that it renames with nothing else
  }
  void name_argument(const Name& n) {
    if (constants_.count(std::string(n.key())) == 0 && attributes_.count(std::string(n.key())) > 0)
      use(SymbolKind::kAttribute, n);
    else
      use(SymbolKind::kConstant, n);
  }
  void term(const Term& t) {
    switch (t.kind) {
      case Term::Kind::kVariable:
        variable(t.name);
        break;
      case Term::Kind::kName:
        name_argument(t.name);
        break;
      case Term::Kind::kFunction:
        use(SymbolKind::kFunction, t.name);
        [[fallthrough]];
      case Term::Kind::kNested:
        for (const Term& a : t.args) term(a);
        break;
      case Term::Kind::kNumber:
        break;
    }
  }
  void formula(const Formula* f) {
    if (!f) return;
    switch (f->kind) {
      case FormulaKind::kAtom:
        if (descriptor::find_descriptor(f->head.key()) && !declared_predicate(f->head.key()))
          use(SymbolKind::kDescriptor, f->head);
        else
          use(SymbolKind::kPredicate, f->head);
        for (const Term& t : f->args) term(t);
        break;
      case FormulaKind::kEquals:
      case FormulaKind::kCompare:
      case FormulaKind::kAssign:
        for (const Term& t : f->args) term(t);
        break;
      case FormulaKind::kExists:
      case FormulaKind::kForall: {
        const std::size_t mark = scopes_.size();
        variables(f->vars);
        for (const Formula* c : f->children) formula(c);
        scopes_.resize(mark);
        break;
      }
      default:
        for (const Formula* c : f->children) formula(c);
        break;
    }
  }
  bool declared_predicate(std::string_view key) const {
    return predicates_.count(std::string(key)) > 0;
  }
  void motion_call(const syntax::MotionCall& call) {
    use(SymbolKind::kDescriptor, call.descriptor);
    for (const syntax::MotionArg& a : call.args) {
      if (a.kind == syntax::MotionArg::Kind::kVariable) variable(a.name);
      if (a.kind == syntax::MotionArg::Kind::kName) use(SymbolKind::kAttribute, a.name);
    }
  }

  const syntax::Domain& d_;
  std::vector<Occurrence>& out_;
  std::unordered_set<std::string> attributes_, constants_, predicates_;
  std::vector<Scope> scopes_;
  std::uint32_t next_scope_ = 0;
  std::uint32_t action_ = Occurrence::kNoAction;
};

}  // namespace

bool same_symbol(const Occurrence& a, const Occurrence& b) {
  return a.kind == b.kind && a.key == b.key && a.scope == b.scope;
}

SymbolIndex::SymbolIndex(const syntax::Domain& domain) {
  Builder(domain, all_).run();
  std::stable_sort(all_.begin(), all_.end(),
                   [](const Occurrence& a, const Occurrence& b) { return a.begin < b.begin; });
  // A recovered node may repeat a name's range: keep the first of each.
  all_.erase(
      std::unique(all_.begin(), all_.end(),
                  [](const Occurrence& a, const Occurrence& b) { return a.begin == b.begin; }),
      all_.end());
}

const Occurrence* SymbolIndex::at(std::uint32_t offset) const {
  auto it = std::upper_bound(all_.begin(), all_.end(), offset,
                             [](std::uint32_t off, const Occurrence& o) { return off < o.begin; });
  if (it == all_.begin()) return nullptr;
  --it;
  return offset <= it->end ? &*it : nullptr;
}

const Occurrence* SymbolIndex::declaration_of(const Occurrence& o) const {
  if (o.declaration) return &o;
  for (const Occurrence& c : all_)
    if (c.declaration && same_symbol(c, o)) return &c;
  return nullptr;
}

std::vector<const Occurrence*> SymbolIndex::references_of(const Occurrence& o) const {
  std::vector<const Occurrence*> out;
  for (const Occurrence& c : all_)
    if (same_symbol(c, o)) out.push_back(&c);
  return out;
}

std::vector<const Occurrence*> SymbolIndex::declarations(SymbolKind kind) const {
  std::vector<const Occurrence*> out;
  for (const Occurrence& c : all_)
    if (c.declaration && c.kind == kind) out.push_back(&c);
  return out;
}

}  // namespace mdesc::lsp
