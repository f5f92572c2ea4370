// PDDL parser: s-expressions (sexpr.hpp) -> AST (ast.hpp).
//
// Recovery: every element that cannot be understood is reported and skipped, and parsing
// goes on with the next element, so one pass finds every syntax problem of a file. The
// paper's dialect is recognised where it appears and repaired in the AST, with a fix-it.

#include "mdesc/syntax/parser.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <string>

#include "mdesc/diag/suggest.hpp"
#include "mdesc/source/ascii.hpp"
#include "mdesc/syntax/requirements.hpp"
#include "mdesc/syntax/sexpr.hpp"

namespace mdesc::syntax {
namespace {

using source::lower;

using diag::closest_match;
using diag::DiagId;
using source::SourceRange;

// The names of kRequirementFlags, as the lookups and the "did you mean" candidates take them.
constexpr auto kRequirements = [] {
  std::array<std::string_view, std::size(kRequirementFlags)> names{};
  for (std::size_t i = 0; i < names.size(); ++i) names[i] = kRequirementFlags[i].name;
  return names;
}();

constexpr std::array kDomainSections = std::to_array<std::string_view>(
    {":requirements", ":types", ":constants", ":predicates", ":functions", ":attributes",
     ":derived", ":action", ":durative-action", ":constraints", ":axiom"});
constexpr std::array kProblemSections = std::to_array<std::string_view>(
    {":domain", ":requirements", ":objects", ":init", ":goal", ":metric", ":constraints"});
/// How the arguments after a formula's operator are read.
enum class FormArguments : std::uint8_t {
  kFormulas,    ///< each a formula (all of them, or the first `arity`)
  kNegated,     ///< one formula, where `not (...)` written inside is the prefix-not mistake
  kQuantified,  ///< a variable list, then a formula
  kLast,        ///< only the last argument is a formula (preference NAME FORMULA)
  kNumbers,     ///< numeric expressions
};

/// A formula operator: the kind it makes, how many arguments it takes (-1: any) with the
/// shape a wrong count is told, and how they are read.
struct FormulaForm {
  std::string_view head;
  FormulaKind kind;
  int arity;
  std::string_view shape;
  FormArguments arguments;
};

constexpr FormulaForm kFormulaForms[] = {
    {"and", FormulaKind::kAnd, -1, "", FormArguments::kFormulas},
    {"or", FormulaKind::kOr, -1, "", FormArguments::kFormulas},
    {"not", FormulaKind::kNot, 1, "(not FORMULA)", FormArguments::kNegated},
    {"imply", FormulaKind::kImply, 2, "(imply CONDITION CONSEQUENCE)", FormArguments::kFormulas},
    {"exists", FormulaKind::kExists, 2, "(exists (?x - type) FORMULA)", FormArguments::kQuantified},
    {"forall", FormulaKind::kForall, 2, "(forall (?x - type) FORMULA)", FormArguments::kQuantified},
    {"when", FormulaKind::kWhen, 2, "(when CONDITION EFFECT)", FormArguments::kFormulas},
    {"preference", FormulaKind::kPreference, -1, "", FormArguments::kLast},
    {"<", FormulaKind::kCompare, 2, "(< EXPRESSION EXPRESSION)", FormArguments::kNumbers},
    {"<=", FormulaKind::kCompare, 2, "(<= EXPRESSION EXPRESSION)", FormArguments::kNumbers},
    {">", FormulaKind::kCompare, 2, "(> EXPRESSION EXPRESSION)", FormArguments::kNumbers},
    {">=", FormulaKind::kCompare, 2, "(>= EXPRESSION EXPRESSION)", FormArguments::kNumbers},
    {"increase", FormulaKind::kAssign, 2, "(increase (FUNCTION ...) EXPRESSION)",
     FormArguments::kNumbers},
    {"decrease", FormulaKind::kAssign, 2, "(decrease (FUNCTION ...) EXPRESSION)",
     FormArguments::kNumbers},
    {"assign", FormulaKind::kAssign, 2, "(assign (FUNCTION ...) EXPRESSION)",
     FormArguments::kNumbers},
    {"scale-up", FormulaKind::kAssign, 2, "(scale-up (FUNCTION ...) EXPRESSION)",
     FormArguments::kNumbers},
    {"scale-down", FormulaKind::kAssign, 2, "(scale-down (FUNCTION ...) EXPRESSION)",
     FormArguments::kNumbers},
};

/// The operator `head` (lower case), or null when it is none.
const FormulaForm* find_formula_form(std::string_view head) {
  for (const FormulaForm& f : kFormulaForms)
    if (f.head == head) return &f;
  return nullptr;
}

constexpr std::array kActionKeys = std::to_array<std::string_view>(
    {":parameters", ":precondition", ":effect", ":motion", ":vars", ":duration", ":condition"});

template <std::size_t N>
bool contains(const std::array<std::string_view, N>& a, std::string_view s) {
  return std::find(a.begin(), a.end(), s) != a.end();
}

/// What a typed list is, for its diagnostics: "PREFIX", "PREFIX NAME" or "PREFIX 'NAME'".
/// Formatted only when a diagnostic needs it, not for every list read.
struct ListWhat {
  std::string_view prefix;
  std::string_view name = {};
  bool quoted = false;
  ListWhat(const char* fixed) : prefix(fixed) {}  // NOLINT: a literal is the common case
  ListWhat(std::string_view p, std::string_view n, bool q = false)
      : prefix(p), name(n), quoted(q) {}
  std::string str() const {
    if (name.empty() && !quoted) return std::string(prefix);
    return quoted ? fmt::format("{} '{}'", prefix, name) : fmt::format("{} {}", prefix, name);
  }
};

class Parser final : public ElementSink {
 public:
  /// `source` is the text the s-expressions are read from: names point into it, and the
  /// Domain or Problem keeps it alive.
  Parser(std::shared_ptr<const std::string> source, diag::DiagnosticEngine& diags,
         DomainObserver* observer)
      : diags_(diags), observer_(observer) {
    arena_.keep_source(std::move(source));
  }

  Parser(const Parser&) = delete;
  Parser& operator=(const Parser&) = delete;
  // Also when parsing ends by an exception: an observer may be working on the domain.
  ~Parser() override {
    if (observer_ && out_.domain) observer_->parsing_ends(nullptr);
  }

  /// The reader hands over `(define`, its `(domain NAME)` head and then each section as
  /// soon as it is read; each is parsed into the AST at once and its tree forgotten.
  void element(const SExprFile& sx, std::uint32_t node, std::uint32_t root,
               std::uint32_t position) override {
    sx_ = &sx;
    if (root > 0 || bad_define_ != BadDefine::kNo)
      return;  // trailing input and a bad head: see finish()
    // Elements read again after a missing or extra ')': what is wrong in them follows from
    // that one ')' (the layout could not place it exactly).
    const Recovery& r = sx.recovery;
    const bool recovered = r.diagnostic != Recovery::kNone && sx.node(node).begin >= r.begin &&
                           sx.node(node).begin < r.end;
    if (recovered && settled_ != r.diagnostic) {
      settled_ = r.diagnostic;
      recovery_mark_ = diags_.diagnostics().size();
    }
    if (position == 0) {
      if (!is_atom(node) || !word_is(node, "define")) bad_define_ = BadDefine::kAtRoot;
    } else if (position == 1) {
      start_definition(node);
    } else {
      if (out_.domain) parse_domain_section(*out_.domain, node);
      if (out_.problem) parse_problem_section(*out_.problem, node);
    }
    if (recovered) settle_recovery(r, std::max(r.end, sx.node(node).end));
  }

  /// Drops what the parser found in the elements read again, withdraws the fix-it as not
  /// certain, and tells later stages to say nothing there (nor about unused declarations:
  /// the broken text may have used them).
  void settle_recovery(const Recovery& r, std::uint32_t end) {
    if (r.diagnostic >= recovery_mark_) return;
    // A bad head is reported at the end (finish), but it is as much a complaint.
    if (diags_.discard_from(recovery_mark_) == 0 && bad_define_ == BadDefine::kNo) return;
    recovery_unsure_ = true;
    diag::Diagnostic& d = diags_.at(r.diagnostic);
    if (!d.fixits.empty()) {
      d.fixits.clear();
      d.note("the section has other mistakes if the ')' goes there: check where it belongs");
    }
    diags_.quiet({sx_->file, r.begin, end});
    diags_.quiet_group("unused");
    if (!out_.domain || out_.domain->actions.empty() || out_.problem) {
      // Declarations (or the requirements) that could not be read for certain: what the
      // actions, the init or the goal say about names, arities, types, attributes and
      // flags would follow from them, so only their own kinds of mistakes are reported.
      for (const char* group : {"references", "motion", "requirements", "declarations"})
        diags_.quiet_group(group);
    }
  }

  /// After the whole file was read: what only the whole file shows.
  ParsedFile finish(const SExprFile& sx) {
    sx_ = &sx;
    if (sx.roots.empty()) {
      if (!diags_.has_errors())
        diags_.report(DiagId::EmptyInput, {sx.file, 0, 0},
                      "the file is empty: expected (define (domain NAME) ...) or "
                      "(define (problem NAME) ...)");
      return {};
    }
    const SNode& root = sx.node(sx.roots[0]);
    if (sx.roots.size() > 1 && !recovery_unsure_)
      diags_
          .report(DiagId::TrailingInput, range(sx.roots[1]), "text after the end of the definition")
          .note("a file holds one (define ...); check for an extra ')' earlier", range(root));
    // A root with fewer than two elements never got as far as its head.
    if (root.kind != SNode::Kind::kList ||
        (bad_define_ == BadDefine::kNo && !out_.domain && !out_.problem))
      bad_define_ = BadDefine::kAtRoot;
    if (bad_define_ != BadDefine::kNo) {
      // (~Parser tells the observer before the domain announced so far is dropped.)
      // An unclosed file already has its diagnostic; its shape is a consequence.
      if (root.closed && !recovery_unsure_)
        diags_.report(DiagId::ExpectedDefine,
                      bad_define_ == BadDefine::kAtRoot ? range(root) : bad_head_,
                      "expected (define (domain NAME) ...) or (define (problem NAME) ...)");
      return {};
    }
    if (out_.domain) {
      if (observer_) observer_->parsing_ends(out_.domain.get());
      out_.domain->range = range(root);
      out_.domain->arena = std::move(arena_);
    } else {
      out_.problem->range = range(root);
      out_.problem->arena = std::move(arena_);
    }
    return std::move(out_);
  }

 private:
  // `(domain NAME)` or `(problem NAME)`: starts the Domain or Problem the sections go into.
  void start_definition(std::uint32_t header) {
    auto head = is_list(header) ? kids(header) : std::span<const std::uint32_t>();
    if (head.empty() || !is_atom(head[0]) ||
        (!word_is(head[0], "domain") && !word_is(head[0], "problem"))) {
      bad_define_ = BadDefine::kAtHead;
      bad_head_ = range(header);
      return;
    }
    Name name;
    if (head.size() >= 2 && is_atom(head[1])) {
      name = make_name(head[1]);
    } else {
      diags_.report(DiagId::MalformedSection, range(header),
                    fmt::format("the {} needs a name: ({} NAME)", text(head[0]), text(head[0])));
    }
    for (std::size_t k = 2; k < head.size(); ++k)
      diags_.report(DiagId::UnexpectedToken, range(head[k]),
                    fmt::format("unexpected '{}' after the {} name", text(head[k]), text(head[0])));
    if (word_is(head[0], "domain")) {
      out_.domain = std::make_unique<Domain>();
      out_.domain->name = name;
      out_.domain->file = sx_->file;
    } else {
      out_.problem = std::make_unique<Problem>();
      out_.problem->name = name;
      out_.problem->file = sx_->file;
    }
  }

  // ---- small helpers ------------------------------------------------------
  const SNode& node(std::uint32_t i) const { return sx_->node(i); }
  bool is_atom(std::uint32_t i) const { return node(i).kind == SNode::Kind::kAtom; }
  bool is_list(std::uint32_t i) const { return node(i).kind == SNode::Kind::kList; }
  std::string_view text(std::uint32_t i) const { return sx_->text_of(node(i)); }
  std::string key(std::uint32_t i) const { return lower(text(i)); }
  /// text(i) equals `word` (lower-case) ignoring case, without building a string.
  bool word_is(std::uint32_t i, std::string_view word) const {
    std::string_view t = text(i);
    if (t.size() != word.size()) return false;
    for (std::size_t k = 0; k < t.size(); ++k)
      if (fold_case(t[k]) != word[k]) return false;
    return true;
  }
  SourceRange range(std::uint32_t i) const { return sx_->range_of(node(i)); }
  SourceRange range(const SNode& n) const { return sx_->range_of(n); }
  std::span<const std::uint32_t> kids(std::uint32_t i) const { return sx_->children(node(i)); }
  Name make_name(std::uint32_t i) { return arena_.make_in_source(text(i), range(i)); }
  /// The name of atom `i` with a missing '?' or ':' put in front (the paper's dialect).
  Name make_prefixed_name(char prefix, std::uint32_t i) {
    std::string spelled(1, prefix);
    spelled.append(text(i));
    return arena_.make(spelled, range(i));
  }
  bool is_keyword(std::uint32_t i) const { return is_atom(i) && text(i).front() == ':'; }
  /// An atom with bytes the reader reported as invalid: its diagnostic is given, so what it
  /// was meant to name is not reported again (as undeclared, unknown, ...).
  bool tainted(std::uint32_t i) const { return node(i).tainted; }
  bool any_tainted(std::span<const std::uint32_t> items) const {
    return std::any_of(items.begin(), items.end(),
                       [&](std::uint32_t k) { return is_atom(k) && tainted(k); });
  }
  bool is_variable(std::uint32_t i) const { return is_atom(i) && text(i).front() == '?'; }

  /// Reports `word`, written at `where` and none of `known`, as `message` with a did-you-mean
  /// and the fix-it that writes the suggestion. Returns the diagnostic (for notes) and the
  /// keyword most likely meant, if any.
  struct Unknown {
    diag::Diagnostic& diagnostic;
    std::optional<std::string_view> meant;
  };
  template <std::size_t N>
  Unknown report_unknown(DiagId id, SourceRange where, std::string message, std::string_view word,
                         const std::array<std::string_view, N>& known) {
    auto& d = diags_.report(id, where, std::move(message));
    const auto meant = closest_match(word, std::span<const std::string_view>(known));
    if (meant) {
      d.message += fmt::format("; did you mean '{}'?", *meant);
      d.fixit(where, std::string(*meant));
    }
    return {d, meant};
  }

  static bool parse_number(std::string_view s, double& out) {
    if (s.empty()) return false;
    const char* b = s.data();
    const char* e = s.data() + s.size();
    if (*b == '+') ++b;
    auto [p, ec] = std::from_chars(b, e, out);
    return ec == std::errc() && p == e;
  }
  static bool looks_numeric(std::string_view s) {
    if (s.empty()) return false;
    std::size_t k = (s[0] == '-' || s[0] == '+') ? 1 : 0;
    return k < s.size() && (std::isdigit(static_cast<unsigned char>(s[k])) || s[k] == '.');
  }

  // Depth guard: formulas nested deeper than kMaxNesting are reported once and skipped.
  struct DepthGuard {
    int& depth;
    explicit DepthGuard(int& d) : depth(d) { ++depth; }
    ~DepthGuard() { --depth; }
  };
  bool too_deep(std::uint32_t at) {
    if (depth_ <= kMaxNesting) return false;
    if (!reported_depth_) {
      reported_depth_ = true;
      diags_
          .report(DiagId::NestingTooDeep, {sx_->file, node(at).begin, node(at).begin + 1},
                  fmt::format("formulas nested more than {} levels deep", kMaxNesting))
          .note("mdesc skips what is inside; no real domain nests this deep");
    }
    return true;
  }

  // ---- typed lists --------------------------------------------------------
  // `a b - t c - (either u v) d` ; `want_variables` for parameter lists.
  Seq<TypedName> parse_typed_list(std::span<const std::uint32_t> items, std::size_t from,
                                  bool want_variables, const ListWhat& what) {
    // Entries are gathered in a scratch vector kept across lists and then copied to the
    // arena (typed lists do not nest, so one scratch vector is enough).
    std::vector<TypedName>& out = typed_scratch_;
    out.clear();
    std::size_t pending = 0;  // entries of `out` still waiting for a type
    for (std::size_t k = from; k < items.size(); ++k) {
      std::uint32_t it = items[k];
      if (is_atom(it) && text(it) == "-") {
        if (k + 1 >= items.size()) {
          diags_.report(DiagId::MissingTypeAfterDash, range(it),
                        fmt::format("'-' must be followed by a type in {}", what.str()));
          break;
        }
        std::uint32_t ty = items[++k];
        std::vector<Name>& types = type_scratch_;
        types.clear();
        if (is_atom(ty) && !is_variable(ty) && !is_keyword(ty) && text(ty) != "-") {
          types.push_back(make_name(ty));
        } else if (is_list(ty)) {
          auto e = kids(ty);
          if (!e.empty() && is_atom(e[0]) && word_is(e[0], "either")) {
            for (std::size_t j = 1; j < e.size(); ++j) {
              if (is_atom(e[j]) && !is_variable(e[j]))
                types.push_back(make_name(e[j]));
              else
                diags_.report(DiagId::ExpectedName, range(e[j]),
                              "expected a type name in (either ...)");
            }
            if (e.size() == 1)
              diags_.report(DiagId::MalformedSection, range(ty),
                            "(either) needs at least one type");
          } else {
            diags_.report(DiagId::ExpectedName, range(ty),
                          "expected a type name or (either TYPE...) after '-'");
          }
        } else {
          diags_.report(DiagId::MissingTypeAfterDash, range(ty),
                        fmt::format("'-' must be followed by a type, not '{}'", text(ty)));
          continue;
        }
        if (pending == 0)
          diags_.report(DiagId::UnexpectedToken, range(it),
                        fmt::format("'- {}' has no names before it in {}", text(ty), what.str()));
        // The entries of one `- TYPE` share its (read-only) arena copy.
        const Seq<Name> shared = arena_.copy_of(std::span<const Name>(types));
        for (std::size_t j = out.size() - pending; j < out.size(); ++j) {
          out[j].types = shared;
          out[j].type_range = range(ty);
        }
        pending = 0;
        continue;
      }
      if (is_list(it)) {
        diags_.report(DiagId::UnexpectedToken, range(it),
                      fmt::format("unexpected list in {}; expected {}", what.str(),
                                  want_variables ? "?variables" : "names"));
        continue;
      }
      if (want_variables && !is_variable(it)) {
        diags_
            .report(DiagId::ExpectedName, range(it),
                    fmt::format("expected a ?variable in {}, got '{}'", what.str(), text(it)))
            .fixit({sx_->file, node(it).begin, node(it).begin}, "?");
        // Keep it as a variable so references to ?name resolve; the fix-it adds the '?'.
        TypedName tn;
        tn.name = make_prefixed_name('?', it);
        out.push_back(std::move(tn));
        ++pending;
        continue;
      }
      if (!want_variables && (is_variable(it) || is_keyword(it))) {
        diags_.report(DiagId::ExpectedName, range(it),
                      fmt::format("expected a name in {}, got '{}'", what.str(), text(it)));
        continue;
      }
      TypedName tn;
      tn.name = make_name(it);
      out.push_back(std::move(tn));
      ++pending;
    }
    return arena_.copy_of(std::span<const TypedName>(out));
  }

  // ---- sections -----------------------------------------------------------
  // Reports a duplicate of a once-only section; returns true when `sec` is a duplicate.
  bool check_duplicate(std::vector<Section>& seen, const Name& kw, std::uint32_t sec) {
    for (const auto& s : seen) {
      if (s.keyword.key() == kw.key()) {
        diags_
            .report(DiagId::DuplicateSection, kw.range,
                    fmt::format("duplicate '{}' section", kw.text()))
            .label(s.keyword.range, "first defined here")
            .note("merge the two into one section");
        return true;
      }
    }
    seen.push_back(Section{kw, range(sec)});
    return false;
  }

  Seq<Name> parse_requirements(std::span<const std::uint32_t> items) {
    std::vector<Name> out;
    for (std::size_t k = 1; k < items.size(); ++k) {
      std::uint32_t it = items[k];
      if (!is_atom(it)) {
        diags_.report(DiagId::UnexpectedToken, range(it),
                      "expected a requirement flag like :typing");
        continue;
      }
      std::string kk = key(it);
      if (!kk.empty() && kk[0] != ':' && contains(kRequirements, ":" + kk)) {
        diags_
            .report(DiagId::UnknownRequirement, range(it),
                    fmt::format("requirement '{}' must start with ':'", text(it)))
            .fixit({sx_->file, node(it).begin, node(it).begin}, ":");
        out.push_back(make_prefixed_name(':', it));
        continue;
      }
      if (!contains(kRequirements, kk)) {
        report_unknown(DiagId::UnknownRequirement, range(it),
                       fmt::format("unknown requirement '{}'", text(it)), kk, kRequirements);
        continue;
      }
      out.push_back(make_name(it));
    }
    return arena_.copy_of(std::span<const Name>(out));
  }

  // One element after the domain head: a section such as (:predicates ...) or (:action ...).
  void parse_domain_section(Domain& dom, std::uint32_t sec) {
    if (!is_list(sec) || node(sec).child_count == 0 || !is_keyword(kids(sec)[0])) {
      diags_.report(DiagId::MalformedSection, range(sec),
                    is_list(sec) ? "expected a section like (:predicates ...)"
                                 : fmt::format("unexpected '{}' in the domain; sections are "
                                               "lists like (:action ...)",
                                               text(sec)));
      return;
    }
    auto items = kids(sec);
    if (tainted(items[0])) return;
    Name kw = make_name(items[0]);
    if (!contains(kDomainSections, kw.key())) {
      const Unknown u = report_unknown(DiagId::UnknownSection, kw.range,
                                       fmt::format("unknown domain section '{}'", kw.text()),
                                       kw.key(), kDomainSections);
      if (contains(kProblemSections, kw.key())) {
        u.diagnostic.note(fmt::format("'{}' belongs in a problem file", kw.text()));
        return;
      }
      if (!u.meant) return;
      // Read on as the section it was meant to be, as clang does after a typo it corrects:
      // its declarations then exist, and their every use is not reported again.
      kw = Name(*u.meant, kw.range);
    }
    const bool repeatable = kw.key() == ":action" || kw.key() == ":durative-action" ||
                            kw.key() == ":derived" || kw.key() == ":axiom";
    if (observer_) observer_->section_starts(dom, kw.key());
    if (!repeatable && check_duplicate(dom.sections, kw, sec)) return;
    if (repeatable) dom.sections.push_back(Section{kw, range(sec)});

    if (kw.key() == ":requirements") {
      dom.requirements = parse_requirements(items);
      dom.requirements_range = range(sec);
    } else if (kw.key() == ":types") {
      dom.types = parse_typed_list(items, 1, false, "(:types ...)");
    } else if (kw.key() == ":constants") {
      dom.constants = parse_typed_list(items, 1, false, "(:constants ...)");
    } else if (kw.key() == ":predicates") {
      dom.predicates.reserve(dom.predicates.size() + items.size() - 1);
      for (std::size_t k = 1; k < items.size(); ++k)
        if (auto p = parse_predicate_decl(items[k], "(:predicates ...)"))
          dom.predicates.push_back(std::move(*p));
    } else if (kw.key() == ":functions") {
      parse_functions(dom, items);
    } else if (kw.key() == ":attributes") {
      parse_attributes(dom, items);
    } else if (kw.key() == ":derived" || kw.key() == ":axiom") {
      parse_derived(dom, sec, items);
    } else if (kw.key() == ":action" || kw.key() == ":durative-action") {
      parse_action(dom, sec, items, kw.key() == ":durative-action");
    }
    // :constraints is accepted and ignored (PDDL3 trajectory constraints).
  }

  std::optional<PredicateDecl> parse_predicate_decl(std::uint32_t it, std::string_view what) {
    if (!is_list(it) || node(it).child_count == 0 || !is_atom(kids(it)[0]) ||
        is_variable(kids(it)[0])) {
      diags_.report(DiagId::MalformedSection, range(it),
                    fmt::format("expected (NAME ?param - type ...) in {}", what));
      return std::nullopt;
    }
    auto e = kids(it);
    if (any_tainted(e)) return std::nullopt;  // reported by the reader; declares nothing
    PredicateDecl p;
    p.name = make_name(e[0]);
    p.params = parse_typed_list(e, 1, true, ListWhat{"the parameters of", p.name.text(), true});
    p.range = range(it);
    return p;
  }

  // The items of a (:functions ...) or (:attributes ...) section after its keyword: each
  // "- NAME" goes to on_type (the '-', then NAME), every other item to on_item. NAME is an
  // atom, not a variable unless `variable_ok`; a '-' without one is reported as `missing`.
  template <class OnType, class OnItem>
  void walk_typed_items(std::span<const std::uint32_t> items, bool variable_ok, const char* missing,
                        OnType on_type, OnItem on_item) {
    for (std::size_t k = 1; k < items.size(); ++k) {
      const std::uint32_t it = items[k];
      if (!is_atom(it) || text(it) != "-") {
        on_item(it);
      } else if (k + 1 < items.size() && is_atom(items[k + 1]) &&
                 (variable_ok || !is_variable(items[k + 1]))) {
        on_type(it, make_name(items[++k]));
      } else {
        diags_.report(DiagId::MissingTypeAfterDash, range(it), missing);
      }
    }
  }

  // An item "(NAME ?x - T ...)" of `section` as a FunctionDecl or AttributeDecl, whose type
  // or kind the "- NAME" after it sets.
  template <class Decl>
  void add_decl(std::uint32_t it, std::string_view section, std::vector<Decl>& out) {
    auto p = parse_predicate_decl(it, section);
    if (!p) return;
    Decl d;
    d.name = std::move(p->name);
    d.params = std::move(p->params);
    d.range = p->range;
    out.push_back(std::move(d));
  }

  void parse_functions(Domain& dom, std::span<const std::uint32_t> items) {
    auto on_type = [&](std::uint32_t, const Name& ty) {
      for (auto f = dom.functions.rbegin(); f != dom.functions.rend() && !f->type; ++f)
        f->type = ty;
    };
    auto on_item = [&](std::uint32_t it) { add_decl(it, "(:functions ...)", dom.functions); };
    walk_typed_items(items, true, "'-' must be followed by a type", on_type, on_item);
  }

  void parse_attributes(Domain& dom, std::span<const std::uint32_t> items) {
    std::size_t first_untyped = dom.attributes.size();
    auto on_kind = [&](std::uint32_t dash, const Name& kind) {
      if (first_untyped == dom.attributes.size())
        diags_.report(DiagId::UnexpectedToken, range(dash), "'- KIND' with no attribute before it");
      for (std::size_t j = first_untyped; j < dom.attributes.size(); ++j) {
        dom.attributes[j].kind = kind;
        dom.attributes[j].range = source::join(dom.attributes[j].range, kind.range);
      }
      first_untyped = dom.attributes.size();
    };
    auto on_item = [&](std::uint32_t it) { add_decl(it, "(:attributes ...)", dom.attributes); };
    walk_typed_items(items, false,
                     "'-' must be followed by an attribute kind: point, line, plane or frame",
                     on_kind, on_item);
    // Attributes left without "- KIND" keep an empty kind; sema reports them.
  }

  void parse_derived(Domain& dom, std::uint32_t sec, std::span<const std::uint32_t> items) {
    if (items.size() < 3) {
      diags_.report(DiagId::MalformedSection, range(sec),
                    "expected (:derived (PRED ?x ...) FORMULA)");
      return;
    }
    auto head = parse_predicate_decl(items[1], "(:derived ...)");
    if (!head) return;
    DerivedDecl d;
    d.head = std::move(*head);
    std::size_t next = 2;
    d.body = parse_formula_value(items, next);
    for (; next < items.size(); ++next)
      diags_.report(DiagId::UnexpectedToken, range(items[next]),
                    "unexpected extra formula in (:derived ...); combine them with (and ...)");
    d.range = range(sec);
    dom.derived.push_back(std::move(d));
  }

  // The value after an action keyword: normally one element, but the paper writes
  // `not(p)` as two (the symbol `not` and a list): take both and repair.
  const Formula* parse_formula_value(std::span<const std::uint32_t> items, std::size_t& k) {
    std::uint32_t it = items[k];
    if (is_atom(it) && word_is(it, "not") && k + 1 < items.size() && is_list(items[k + 1])) {
      k += 2;
      return prefix_not(it, items[k - 1]);
    }
    ++k;
    return parse_formula(it);
  }

  void parse_action(Domain& dom, std::uint32_t sec, std::span<const std::uint32_t> items,
                    bool durative) {
    Action act;
    act.durative = durative;
    act.range = range(sec);
    action_ = &act;  // for meant_parameter, while its effect is read
    struct Reset {
      const Action*& ptr;
      ~Reset() { ptr = nullptr; }
    } reset{action_};
    std::size_t k = 1;
    if (k < items.size() && is_atom(items[k]) && !is_keyword(items[k]) && !is_variable(items[k])) {
      act.name = make_name(items[k]);
      act.name_range = range(items[k]);
      ++k;
    } else {
      diags_.report(DiagId::MalformedSection, range(items[0]),
                    fmt::format("'{}' needs a name: ({} NAME :parameters ...)", text(items[0]),
                                text(items[0])));
    }
    std::vector<Name>& seen = keyword_scratch_;  // the keywords given so far
    seen.clear();
    while (k < items.size()) {
      std::uint32_t it = items[k];
      if (!is_keyword(it)) {
        diags_
            .report(DiagId::UnexpectedToken, range(it),
                    fmt::format("expected an action keyword (:parameters, :precondition, "
                                ":effect, :motion), got '{}'",
                                is_list(it) ? "(...)" : text(it)))
            .note("a missing ')' earlier can also cause this");
        ++k;
        continue;
      }
      Name kw = make_name(it);
      ++k;
      if (tainted(it)) {
        if (k < items.size() && !is_keyword(items[k])) ++k;
        continue;
      }
      if (!contains(kActionKeys, kw.key())) {
        const Unknown u = report_unknown(DiagId::UnknownSection, kw.range,
                                         fmt::format("unknown action keyword '{}'", kw.text()),
                                         kw.key(), kActionKeys);
        const bool section = contains(kDomainSections, kw.key());
        if (section)
          u.diagnostic.note(
              fmt::format("'{}' is a domain section: is a ')' missing before it?", kw.text()));
        if (section || !u.meant) {
          if (k < items.size() && !is_keyword(items[k])) ++k;
          continue;
        }
        kw = Name(*u.meant, kw.range);  // read its value as meant (see parse_domain_section)
      }
      bool dup = false;
      for (const auto& s : seen)
        if (s.key() == kw.key()) {
          diags_
              .report(DiagId::DuplicateSection, kw.range,
                      fmt::format("'{}' given twice in action '{}'", kw.text(), act.name.text()))
              .label(s.range, "first given here");
          dup = true;
        }
      seen.push_back(kw);
      if (k >= items.size() || is_keyword(items[k])) {
        diags_.report(DiagId::MissingValue, kw.range, fmt::format("'{}' has no value", kw.text()));
        continue;
      }
      if (kw.key() == ":parameters" || kw.key() == ":vars") {
        std::uint32_t v = items[k++];
        if (!is_list(v)) {
          diags_.report(DiagId::ExpectedList, range(v),
                        "expected (?param - type ...) after :parameters");
          continue;
        }
        if (!dup) {
          act.params = parse_typed_list(kids(v), 0, true, "the parameters");
          act.params_range = range(v);
        }
      } else if (kw.key() == ":precondition" || kw.key() == ":condition") {
        auto f = parse_formula_value(items, k);
        if (!dup) act.precondition = f;
      } else if (kw.key() == ":effect") {
        auto f = parse_formula_value(items, k);
        if (!dup) act.effect = f;
      } else if (kw.key() == ":duration") {
        ++k;  // (= ?duration X): parsed as a value, not evaluated
      } else if (kw.key() == ":motion") {
        Motion m = parse_motion(items, k);
        m.keyword = kw.range;
        if (!dup) act.motion = std::move(m);
      }
    }
    dom.actions.push_back(std::move(act));
    if (observer_) observer_->action_parsed(dom);
  }

  // ---- formulas -----------------------------------------------------------
  Formula* make(FormulaKind kind, std::uint32_t at) {
    Formula* f = arena_.create<Formula>();
    f->kind = kind;
    f->range = range(at);
    return f;
  }
  // What stands for a formula that could not be read (and was reported).
  const Formula* unreadable(std::uint32_t at) {
    Formula* f = make(FormulaKind::kEmpty, at);
    f->recovered = true;
    return f;
  }

  // `not(p ...)` / `not (p ...)`: two elements that mean (not (p ...)).
  const Formula* prefix_not(std::uint32_t not_atom, std::uint32_t list) {
    const SNode& a = node(not_atom);
    const SNode& l = node(list);
    auto& d = diags_.report(DiagId::PrefixNot, {sx_->file, a.begin, l.end},
                            fmt::format("write '(not {})' instead of 'not{}'", text(list),
                                        std::string_view(sx_->text).substr(a.end, l.end - a.end)));
    d.note("in PDDL every operator goes inside the parentheses: (not (p ?x))");
    // Two insertions, so that fix-its inside the list (nested terms) stay independent.
    d.fixit({sx_->file, a.begin, a.begin}, "(");
    if (l.begin == a.end) d.fixit({sx_->file, a.end, a.end}, " ");
    d.fixit({sx_->file, l.end, l.end}, ")");
    Formula* f = arena_.create<Formula>();
    f->kind = FormulaKind::kNot;
    f->head = make_name(not_atom);
    f->range = {sx_->file, a.begin, l.end};
    f->recovered = true;
    const std::size_t mark = open_children();
    child_stack_.push_back(parse_formula(list));
    close_children(*f, mark);
    return f;
  }

  // A formula's children are pushed on child_stack_ above a mark while they are parsed
  // (each child pushes and pops its own above that), then copied to the arena at once.
  std::size_t open_children() const { return child_stack_.size(); }
  void close_children(Formula& f, std::size_t mark) {
    f.children = arena_.copy_of(std::span<const Formula* const>(child_stack_).subspan(mark));
    child_stack_.resize(mark);
  }
  // The same for a list of terms.
  std::size_t open_terms() const { return term_stack_.size(); }
  Seq<Term> close_terms(std::size_t mark) {
    const Seq<Term> out = arena_.copy_of(std::span<const Term>(term_stack_).subspan(mark));
    term_stack_.resize(mark);
    return out;
  }

  // Parses the children of an n-ary connective (and/or or a bare list) from index `from`
  // onto child_stack_ (the caller closes them).
  void parse_children(std::span<const std::uint32_t> e, std::size_t from) {
    for (std::size_t k = from; k < e.size();) {
      if (is_atom(e[k]) && word_is(e[k], "not") && k + 1 < e.size() && is_list(e[k + 1])) {
        child_stack_.push_back(prefix_not(e[k], e[k + 1]));
        k += 2;
        continue;
      }
      if (is_atom(e[k])) {
        diags_
            .report(DiagId::UnexpectedToken, range(e[k]),
                    fmt::format("expected a formula in parentheses, got '{}'", text(e[k])))
            .note(is_keyword(e[k]) ? "a missing ')' before this keyword can also cause this"
                                   : "atoms are written (predicate arg ...)");
        ++k;
        continue;
      }
      child_stack_.push_back(parse_formula(e[k]));
      ++k;
    }
  }

  Seq<TypedName> parse_quantified_vars(std::uint32_t it, std::string_view what) {
    if (!is_list(it)) {
      diags_.report(DiagId::ExpectedList, range(it),
                    fmt::format("expected (?x - type ...) after {}", what));
      return {};
    }
    return parse_typed_list(kids(it), 0, true, ListWhat{"the variables of", what});
  }

  Term parse_term(std::uint32_t it, bool numeric) {
    Term t;
    t.range = range(it);
    if (is_atom(it)) {
      std::string_view s = text(it);
      if (numeric && looks_numeric(s)) {
        t.kind = Term::Kind::kNumber;
        if (!parse_number(s, t.number) || !std::isfinite(t.number))
          diags_.report(DiagId::BadNumber, range(it), fmt::format("'{}' is not a valid number", s));
        t.name = make_name(it);
        return t;
      }
      t.kind = is_variable(it) ? Term::Kind::kVariable : Term::Kind::kName;
      t.name = make_name(it);
      return t;
    }
    auto e = kids(it);
    if (numeric) {
      // (f args) or an arithmetic expression (+ a b).
      t.kind = Term::Kind::kFunction;
      if (e.empty() || !is_atom(e[0])) {
        diags_.report(DiagId::ExpectedName, range(it),
                      "expected (FUNCTION ARG...) or an arithmetic expression");
        return t;
      }
      DepthGuard g(depth_);
      if (too_deep(it)) return t;
      t.name = make_name(e[0]);
      const std::string_view op = text(e[0]);
      bool arith = op == "+" || op == "-" || op == "*" || op == "/";
      const std::size_t mark = open_terms();
      for (std::size_t k = 1; k < e.size(); ++k) term_stack_.push_back(parse_term(e[k], arith));
      t.args = close_terms(mark);
      return t;
    }
    // A list where an object belongs: the paper writes (free (manip)), (on (?s ?t)).
    t.kind = Term::Kind::kNested;
    bool all_atoms = !e.empty();
    for (auto c : e) all_atoms = all_atoms && is_atom(c);
    auto& d = diags_.report(
        DiagId::NestedTerm, range(it),
        fmt::format("'{}' is a list, but arguments are ?variables or object names", text(it)));
    if (all_atoms) {
      // Dropping the parentheses is right for ?variables and declared constants. A bare name
      // in a domain that is no constant is the paper's way to name a parameter by its type,
      // (free (manip)) for ?m, a (manipulator ?m): then the fix-it writes that parameter,
      // when exactly one fits; otherwise no fix-it, since it would write an undeclared name.
      std::string inner;
      bool certain = true;
      for (auto c : e) {
        if (!inner.empty()) inner += ' ';
        if (is_variable(c) || !out_.domain || is_constant(*out_.domain, c)) {
          inner += text(c);
          continue;
        }
        const TypedName* meant = meant_parameter(c);
        if (!meant) {
          d.note(
              fmt::format("'{}' is neither a constant of the domain nor a parameter: write a "
                          "?parameter of the action or declare it in (:constants ...)",
                          text(c)));
          certain = false;
          break;
        }
        inner += meant->name.text();
        d.note(fmt::format("'{}' is no constant of the domain; it names the parameter {}", text(c),
                           meant->name.text()),
               meant->name.range);
      }
      if (certain) {
        d.message += fmt::format("; write '{}'", inner);
        d.fixit(range(it), inner);
      }
      const std::size_t mark = open_terms();
      for (auto c : e) term_stack_.push_back(parse_term(c, false));
      t.args = close_terms(mark);
    } else {
      d.note("remove the inner parentheses");
    }
    return t;
  }

  bool is_constant(const Domain& dom, std::uint32_t atom) const {
    const std::string key = lower_copy(text(atom));
    return std::any_of(dom.constants.begin(), dom.constants.end(),
                       [&](const TypedName& c) { return c.name.key() == key; });
  }

  /// The one parameter of the action being parsed that the bare name `atom` stands for: the
  /// name is (the start of) the parameter's declared type or of a unary predicate on it in the
  /// precondition's top-level conjunction (`manip` for `(manipulator ?m)`), or the
  /// parameter's own name without '?'. Null when no parameter, or more than one, fits.
  const TypedName* meant_parameter(std::uint32_t atom) const {
    if (!action_) return nullptr;
    const std::string key = lower_copy(text(atom));
    auto names_it = [&](std::string_view word) { return key.size() >= 3 && word.starts_with(key); };
    const TypedName* found = nullptr;
    for (const TypedName& p : action_->params) {
      const std::string_view name = p.name.key();
      bool fits = name.size() > 1 && name.substr(1) == key;
      for (const Name& t : p.types) fits = fits || names_it(t.key());
      for (const Formula* f : top_level_conjuncts(action_->precondition))
        fits = fits || (f->kind == FormulaKind::kAtom && f->args.size() == 1 &&
                        f->args[0].kind == Term::Kind::kVariable &&
                        f->args[0].name.key() == p.name.key() && names_it(f->head.key()));
      if (!fits) continue;
      if (found) return nullptr;
      found = &p;
    }
    return found;
  }

  static std::vector<const Formula*> top_level_conjuncts(const Formula* f) {
    if (!f) return {};
    if (f->kind != FormulaKind::kAnd) return {f};
    return std::vector<const Formula*>(f->children.begin(), f->children.end());
  }

  static std::string lower_copy(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
  }

  /// The arguments `e[1..]` of a formula whose operator is `form`, onto the child and term
  /// stacks (parse_formula closes them into `f`).
  void parse_form_arguments(const FormulaForm& form, std::span<const std::uint32_t> e, Formula& f) {
    switch (form.arguments) {
      case FormArguments::kFormulas:
        if (form.arity < 0) {
          parse_children(e, 1);
        } else {
          for (std::size_t k = 1; k < e.size() && k <= static_cast<std::size_t>(form.arity); ++k)
            child_stack_.push_back(parse_formula(e[k]));
        }
        break;
      case FormArguments::kNegated:
        if (e.size() >= 2) {
          if (is_atom(e[1]) && word_is(e[1], "not") && e.size() >= 3 && is_list(e[2]))
            child_stack_.push_back(prefix_not(e[1], e[2]));
          else
            child_stack_.push_back(parse_formula(e[1]));
        }
        break;
      case FormArguments::kQuantified:
        if (e.size() >= 2) f.vars = parse_quantified_vars(e[1], form.head);
        if (e.size() >= 3) child_stack_.push_back(parse_formula(e[2]));
        break;
      case FormArguments::kLast:
        if (e.size() >= 2) child_stack_.push_back(parse_formula(e.back()));
        break;
      case FormArguments::kNumbers:
        for (std::size_t k = 1; k < e.size(); ++k) term_stack_.push_back(parse_term(e[k], true));
        break;
    }
  }

  const Formula* parse_formula(std::uint32_t it) {
    DepthGuard g(depth_);
    if (too_deep(it)) return make(FormulaKind::kEmpty, it);
    if (is_atom(it)) {
      if (!tainted(it))
        diags_.report(DiagId::UnexpectedToken, range(it),
                      fmt::format("expected a formula in parentheses, got '{}'", text(it)));
      return unreadable(it);
    }
    auto e = kids(it);
    if (tainted(it) || any_tainted(e)) return unreadable(it);
    if (e.empty()) return make(FormulaKind::kEmpty, it);
    if (is_list(e[0]) && (node(e[0]).child_count == 0 || is_list(kids(e[0])[0]))) {
      // `((( ...` is not the paper's dialect but stray parentheses: one diagnostic for the
      // whole thing, without descending (that would repeat it at every level).
      diags_
          .report(DiagId::UnexpectedToken, {sx_->file, node(it).begin, node(e[0]).begin + 1},
                  "too many parentheses: a formula starts with a predicate or an operator")
          .note("remove the extra '('");
      return unreadable(it);
    }
    if (is_list(e[0])) {
      // Bare list ((a) (b)): the paper's conjunction without `and`.
      diags_
          .report(DiagId::BareList, {sx_->file, node(it).begin, node(it).begin + 1},
                  "a list of formulas needs 'and': write (and (...) (...))")
          .fixit({sx_->file, node(it).begin + 1, node(it).begin + 1}, "and ");
      Formula* f = make(FormulaKind::kAnd, it);
      f->recovered = true;
      const std::size_t mark = open_children();
      parse_children(e, 0);
      close_children(*f, mark);
      return f;
    }
    // The head in lower case, for the keyword comparisons below (short: no allocation).
    char head_buf[24];
    std::string head_long;
    std::string_view head;
    if (text(e[0]).size() < sizeof head_buf) {
      std::string_view t = text(e[0]);
      for (std::size_t k = 0; k < t.size(); ++k) head_buf[k] = fold_case(t[k]);
      head = std::string_view(head_buf, t.size());
    } else {
      head_long = key(e[0]);
      head = head_long;
    }
    Name head_name = make_name(e[0]);
    if (is_variable(e[0])) {
      diags_.report(DiagId::ExpectedName, range(e[0]),
                    fmt::format("'{}' is a variable; a formula starts with a predicate or an "
                                "operator like and/not",
                                text(e[0])));
      return make(FormulaKind::kEmpty, it);
    }
    Formula* f = make(FormulaKind::kAtom, it);
    f->head = head_name;
    // Children and terms of whichever kind this is; copied to the arena at the end.
    const std::size_t child_mark = open_children();
    const std::size_t term_mark = open_terms();
    auto expect_count = [&](std::size_t n, std::string_view shape) {
      if (e.size() - 1 != n)
        diags_.report(
            DiagId::MalformedSection, range(it),
            fmt::format("'{}' takes {} argument{}: {}", text(e[0]), n, n == 1 ? "" : "s", shape));
    };
    // The timed forms and `=` depend on their arguments; every other operator is a row of
    // kFormulaForms.
    const FormulaForm* form = nullptr;
    if (head == "at" && e.size() >= 2 && is_atom(e[1]) &&
        (word_is(e[1], "start") || word_is(e[1], "end")) && e.size() == 3 && is_list(e[2])) {
      f->kind = FormulaKind::kTimed;
      f->head = arena_.make(fmt::format("at {}", text(e[1])), f->head.range);
      child_stack_.push_back(parse_formula(e[2]));
    } else if (head == "over" && e.size() == 3 && is_atom(e[1]) && word_is(e[1], "all")) {
      f->kind = FormulaKind::kTimed;
      f->head = Name("over all", f->head.range);
      child_stack_.push_back(parse_formula(e[2]));
    } else if (head == "=") {
      // A comparison of numbers when either side is an expression or a number, else the
      // equality of two objects.
      const bool numeric =
          e.size() == 3 && (is_list(e[1]) || is_list(e[2]) || looks_numeric(text(e[1])) ||
                            looks_numeric(text(e[2])));
      f->kind = numeric ? FormulaKind::kCompare : FormulaKind::kEquals;
      expect_count(2, numeric ? "(= EXPRESSION EXPRESSION)" : "(= TERM TERM)");
      for (std::size_t k = 1; k < e.size(); ++k) term_stack_.push_back(parse_term(e[k], numeric));
    } else if ((form = find_formula_form(head))) {
      f->kind = form->kind;
      if (form->arity >= 0) expect_count(static_cast<std::size_t>(form->arity), form->shape);
      parse_form_arguments(*form, e, *f);
    } else if (is_keyword(e[0])) {
      diags_.report(
          DiagId::UnknownFormula, range(e[0]),
          fmt::format("'{}' cannot start a formula; is a ')' missing before it?", text(e[0])));
      f->kind = FormulaKind::kEmpty;
    } else {
      f->kind = FormulaKind::kAtom;
      for (std::size_t k = 1; k < e.size(); ++k) {
        if (is_keyword(e[k])) {
          diags_.report(DiagId::UnexpectedToken, range(e[k]),
                        fmt::format("unexpected '{}' inside ({} ...); is a ')' missing before it?",
                                    text(e[k]), text(e[0])));
          break;
        }
        term_stack_.push_back(parse_term(e[k], false));
      }
    }
    close_children(*f, child_mark);
    f->args = close_terms(term_mark);
    return f;
  }

  // ---- motion -------------------------------------------------------------
  Motion parse_motion(std::span<const std::uint32_t> items, std::size_t& k) {
    Motion m;
    std::uint32_t it = items[k++];
    m.range = range(it);
    if (!is_list(it)) {
      diags_.report(DiagId::ExpectedList, range(it),
                    "expected a descriptor call like (direction-of ?o axis) after :motion");
      return m;
    }
    auto e = kids(it);
    if (e.empty()) return m;  // empty :motion: sema reports it
    call_scratch_.clear();
    if (is_list(e[0])) {
      diags_
          .report(DiagId::BareList, {sx_->file, node(it).begin, node(it).begin + 1},
                  "several descriptor calls need 'and': write (and (...) (...))")
          .fixit({sx_->file, node(it).begin + 1, node(it).begin + 1}, "and ");
      for (auto c : e) parse_motion_call(c);
    } else if (is_atom(e[0]) && word_is(e[0], "and")) {
      for (std::size_t j = 1; j < e.size(); ++j) parse_motion_call(e[j]);
    } else {
      parse_motion_call(it);
    }
    m.calls = arena_.copy_of(std::span<const MotionCall>(call_scratch_));
    return m;
  }

  // Appends the call(s) of `it` to call_scratch_.
  void parse_motion_call(std::uint32_t it) {
    if (!is_list(it)) {
      diags_.report(DiagId::UnexpectedToken, range(it),
                    fmt::format("expected a descriptor call in parentheses, got '{}'", text(it)));
      return;
    }
    auto e = kids(it);
    if (any_tainted(e)) return;
    if (e.empty() || !is_atom(e[0]) || is_variable(e[0])) {
      diags_.report(DiagId::ExpectedName, range(it),
                    "expected (DESCRIPTOR ?object attribute), e.g. (direction-of ?o axis)");
      return;
    }
    if (text(e[0]) == "*") {
      // (* WEIGHT CALL)
      double w = 0;
      if (e.size() != 3 || !is_atom(e[1]) || !parse_number(text(e[1]), w) || !std::isfinite(w) ||
          w < 0 || !is_list(e[2])) {
        diags_.report(DiagId::MalformedSection, range(it),
                      "a weighted call is written (* WEIGHT (DESCRIPTOR ...)) with a "
                      "non-negative number");
        if (e.size() == 3 && is_list(e[2])) parse_motion_call(e[2]);
        return;
      }
      std::size_t before = call_scratch_.size();
      parse_motion_call(e[2]);
      if (call_scratch_.size() > before) {
        call_scratch_.back().weight = w;
        call_scratch_.back().has_weight = true;
        call_scratch_.back().weight_range = range(it);
      }
      return;
    }
    MotionCall call;
    call.descriptor = make_name(e[0]);
    call.range = range(it);
    std::vector<MotionArg>& args = arg_scratch_;
    args.clear();
    for (std::size_t j = 1; j < e.size(); ++j) {
      MotionArg a;
      a.range = range(e[j]);
      if (is_list(e[j])) {
        diags_.report(DiagId::NestedTerm, range(e[j]),
                      "descriptor arguments are a ?parameter, an attribute name or a number, "
                      "not a list");
        continue;
      }
      a.name = make_name(e[j]);
      if (is_variable(e[j])) {
        a.kind = MotionArg::Kind::kVariable;
      } else if (looks_numeric(text(e[j]))) {
        a.kind = MotionArg::Kind::kNumber;
        if (!parse_number(text(e[j]), a.number) || !std::isfinite(a.number))
          diags_.report(DiagId::BadNumber, range(e[j]),
                        fmt::format("'{}' is not a valid number", text(e[j])));
      } else {
        a.kind = MotionArg::Kind::kName;
      }
      args.push_back(a);
    }
    call.args = arena_.copy_of(std::span<const MotionArg>(args));
    call_scratch_.push_back(call);
  }

  // ---- problems -----------------------------------------------------------
  // One element after the problem head: (:objects ...), (:init ...), (:goal ...), ...
  void parse_problem_section(Problem& prob, std::uint32_t sec) {
    if (!is_list(sec) || node(sec).child_count == 0 || !is_keyword(kids(sec)[0])) {
      diags_.report(DiagId::MalformedSection, range(sec),
                    is_list(sec) ? "expected a section like (:init ...)"
                                 : fmt::format("unexpected '{}' in the problem", text(sec)));
      return;
    }
    auto items = kids(sec);
    Name kw = make_name(items[0]);
    if (!contains(kProblemSections, kw.key())) {
      const Unknown u = report_unknown(DiagId::UnknownSection, kw.range,
                                       fmt::format("unknown problem section '{}'", kw.text()),
                                       kw.key(), kProblemSections);
      if (contains(kDomainSections, kw.key()))
        u.diagnostic.note(fmt::format("'{}' belongs in a domain file", kw.text()));
      return;
    }
    if (check_duplicate(prob.sections, kw, sec)) return;
    if (kw.key() == ":domain") {
      if (items.size() == 2 && is_atom(items[1]))
        prob.domain_name = make_name(items[1]);
      else
        diags_.report(DiagId::MalformedSection, range(sec), "expected (:domain NAME)");
    } else if (kw.key() == ":requirements") {
      prob.requirements = parse_requirements(items);
    } else if (kw.key() == ":objects") {
      prob.objects = parse_typed_list(items, 1, false, "(:objects ...)");
    } else if (kw.key() == ":init") {
      for (std::size_t k = 1; k < items.size(); ++k) {
        if (is_atom(items[k])) {
          diags_.report(
              DiagId::UnexpectedToken, range(items[k]),
              fmt::format("expected a fact like (on a b) in :init, got '{}'", text(items[k])));
          continue;
        }
        InitFact fact;
        fact.range = range(items[k]);
        fact.fact = parse_formula(items[k]);
        prob.init.push_back(std::move(fact));
      }
    } else if (kw.key() == ":goal") {
      if (items.size() >= 2) {
        std::size_t k = 1;
        prob.goal = parse_formula_value(items, k);
        for (; k < items.size(); ++k)
          diags_.report(DiagId::UnexpectedToken, range(items[k]),
                        "unexpected extra goal; combine goals with (and ...)");
      }
    } else if (kw.key() == ":metric") {
      prob.metric = range(sec);
    }
  }

  const SExprFile* sx_ = nullptr;  ///< what the reader has of the file now
  diag::DiagnosticEngine& diags_;
  DomainObserver* observer_;
  ParsedFile out_;
  enum class BadDefine : std::uint8_t { kNo, kAtRoot, kAtHead };
  BadDefine bad_define_ = BadDefine::kNo;  ///< not (define (domain|problem ...) ...)
  SourceRange bad_head_;                   ///< kAtHead: the head that is wrong
  AstArena arena_;                         ///< moved into the Domain or Problem at the end
  // Scratch space reused across the file (see open_children, parse_typed_list, parse_motion).
  std::vector<const Formula*> child_stack_;
  std::vector<Term> term_stack_;
  std::vector<TypedName> typed_scratch_;
  std::vector<Name> type_scratch_;
  std::vector<MotionCall> call_scratch_;
  std::vector<MotionArg> arg_scratch_;
  std::vector<Name> keyword_scratch_;
  const Action* action_ = nullptr;  ///< the action being parsed, if any
  int depth_ = 0;
  bool reported_depth_ = false;
  std::uint32_t settled_ = Recovery::kNone;  ///< the recovery recovery_mark_ belongs to
  std::size_t recovery_mark_ = 0;            ///< diagnostics before its first element was parsed
  bool recovery_unsure_ = false;  ///< a recovery's elements still had mistakes (settle_recovery)
};

}  // namespace

ParsedFile parse_file(const source::SourceManager& sm, source::FileId file,
                      diag::DiagnosticEngine& diags, DomainObserver* observer) {
  Parser p(sm.shared_text(file), diags, observer);
  const SExprFile sx = read_sexprs(sm, file, diags, &p);
  return p.finish(sx);
}

}  // namespace mdesc::syntax
