#pragma once
// The PDDL + motion-extension AST. Every node keeps its exact source range so that every
// later stage (sema, ground, explain) can point back into the file.
//
// Shape decisions:
//  - Names keep their spelling as written; PDDL is case-insensitive, so `key` holds the
//    lower-cased form used for lookups. Both are views into the file's NameStore.
//  - Formulas and effects share one node type (`Formula`) with a kind tag: the parser
//    accepts the same constructs in both places and sema says which are allowed where.
//  - Nesting depth is bounded by the parser (kMaxNesting), so recursive walks are safe.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mdesc/source/source.hpp"

namespace mdesc::syntax {

using source::SourceRange;

/// Formulas nested deeper than this are rejected by the parser (MD0006).
inline constexpr int kMaxNesting = 512;

/// An identifier as written, e.g. `Pick`, `?o`, `:typing`. Both views point into the
/// NameStore of the Domain or Problem that holds the name (or at string literals), so a
/// Name is cheap to copy and valid as long as its Domain or Problem.
struct Name {
  std::string_view text;  ///< spelling as written
  std::string_view key;   ///< lower-cased, for lookups (the same bytes as `text` when equal)
  SourceRange range;
  bool is_variable() const { return !text.empty() && text[0] == '?'; }
};

/// Owns the spellings of one file's names: bump-allocated chunks that never move (so moving
/// the store keeps every view valid) and are freed at once with it.
class NameStore {
 public:
  NameStore() = default;
  NameStore(NameStore&&) noexcept = default;
  NameStore& operator=(NameStore&&) noexcept = default;
  NameStore(const NameStore&) = delete;
  NameStore& operator=(const NameStore&) = delete;

  /// A Name spelled `text`: the spelling is copied, and the key is a lower-cased copy only
  /// when the spelling has upper-case letters.
  Name make(std::string_view text, SourceRange range);
  /// Keeps a file's text alive as long as the store, for make_in_source.
  void keep_source(std::shared_ptr<const std::string> text);
  /// A Name whose spelling `text` lies inside a kept source: not copied (only a key with
  /// upper-case letters folded is).
  Name make_in_source(std::string_view text, SourceRange range);
  /// A copy of `text` that lives as long as the store.
  std::string_view copy(std::string_view text);
  /// Bytes handed out so far (for tests and statistics).
  std::size_t bytes_used() const { return used_; }

 private:
  char* allocate(std::size_t size);
  std::string_view folded_key(std::string_view text);
  std::vector<std::shared_ptr<const std::string>> sources_;
  std::vector<std::unique_ptr<char[]>> chunks_;
  char* next_ = nullptr;
  std::size_t left_ = 0;
  std::size_t used_ = 0;
};

/// Lower-cases ASCII letters (PDDL names are ASCII; other bytes are kept).
inline char fold_case(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

/// `a b - t` or `?x - (either t u)`: one entry per name.
struct TypedName {
  Name name;
  std::vector<Name> types;   ///< empty: untyped (implicitly `object`); >1: (either ...)
  SourceRange type_range;    ///< the type or the whole (either ...) expression; invalid if untyped
};

/// An argument of an atom or a function term.
struct Term {
  enum class Kind : std::uint8_t { kVariable, kName, kNumber, kFunction, kNested };
  Kind kind = Kind::kName;
  Name name;                  ///< variable or object name; function name for kFunction
  double number = 0;          ///< for kNumber
  std::vector<Term> args;     ///< for kFunction (numeric expressions) and kNested (paper style)
  SourceRange range;
};

enum class FormulaKind : std::uint8_t {
  kAtom,        ///< (pred t1 .. tn); `head` is the predicate
  kEquals,      ///< (= t1 t2) on objects
  kNot, kAnd, kOr, kImply,
  kExists, kForall,   ///< `vars` holds the quantified variables, children[0] the body
  kWhen,              ///< effect: children[0] condition, children[1] effect
  kCompare,           ///< numeric (< <= > >= = on numeric expressions); `head` is the operator
  kAssign,            ///< effect: increase/decrease/assign/scale-up/scale-down; `head` is the op
  kEmpty,             ///< `()` where an empty formula or effect is allowed
  kTimed,             ///< durative: (at start F) (at end F) (over all F); `head` says which
  kPreference,        ///< PDDL3 (preference NAME F); children[0] is F
};

/// A precondition, goal, effect or derived-predicate body.
struct Formula {
  FormulaKind kind = FormulaKind::kAtom;
  Name head;                            ///< predicate / comparison / assignment operator / keyword
  std::vector<Term> args;               ///< atom/equals arguments; numeric operands for compare/assign
  std::vector<TypedName> vars;          ///< quantified variables
  std::vector<std::unique_ptr<Formula>> children;
  SourceRange range;
  /// Written in the paper's dialect and repaired by the parser (e.g. `not(p)`, bare lists).
  /// Sema has already got a diagnostic for it; later stages treat the node normally.
  bool recovered = false;
};

/// One argument of a descriptor call: `?o`, `axis`, or a number (angle-between).
struct MotionArg {
  enum class Kind : std::uint8_t { kVariable, kName, kNumber };
  Kind kind = Kind::kName;
  Name name;
  double number = 0;
  SourceRange range;
};

/// `(DESCRIPTOR ARG...)` possibly wrapped in `(* WEIGHT ...)`.
struct MotionCall {
  Name descriptor;
  std::vector<MotionArg> args;
  double weight = 1.0;
  bool has_weight = false;
  SourceRange weight_range;  ///< the `(* W ...)` form if present
  SourceRange range;         ///< the call itself
};

/// `:motion EXPR`.
struct Motion {
  std::vector<MotionCall> calls;
  SourceRange range;        ///< the whole expression after `:motion`
  SourceRange keyword;      ///< the `:motion` keyword
};

/// `(pred ?a - t ...)` in :predicates, :functions, :attributes or :derived heads.
struct PredicateDecl {
  Name name;
  std::vector<TypedName> params;
  SourceRange range;
};

/// `(NAME ?x - T) - KIND` in :attributes.
struct AttributeDecl {
  Name name;
  std::vector<TypedName> params;  ///< exactly one in well-formed files
  Name kind;                      ///< point | line | plane | frame (checked by sema)
  SourceRange range;
};

/// `(NAME ?x ...) - number` in :functions (the type is optional in PDDL 2.1).
struct FunctionDecl {
  Name name;
  std::vector<TypedName> params;
  std::optional<Name> type;
  SourceRange range;
};

struct DerivedDecl {
  PredicateDecl head;
  std::unique_ptr<Formula> body;
  SourceRange range;
};

struct Action {
  Name name;
  bool durative = false;          ///< :durative-action (parsed, not evaluated)
  std::vector<TypedName> params;
  SourceRange params_range;       ///< the parameter list, for "parameters are ..." notes
  std::unique_ptr<Formula> precondition;  ///< null when absent; :condition for durative
  std::unique_ptr<Formula> effect;        ///< null when absent
  std::optional<Motion> motion;
  SourceRange range;
  SourceRange name_range;
};

/// Where a section started and its keyword, for duplicate/requirement diagnostics.
struct Section {
  Name keyword;          ///< e.g. `:types`
  SourceRange range;     ///< the whole `(:types ...)` list
};

struct Domain {
  Name name;
  std::vector<Name> requirements;
  std::vector<TypedName> types;
  std::vector<TypedName> constants;
  std::vector<PredicateDecl> predicates;
  std::vector<FunctionDecl> functions;
  std::vector<AttributeDecl> attributes;
  std::vector<DerivedDecl> derived;
  std::vector<Action> actions;
  std::vector<Section> sections;   ///< in file order
  SourceRange range;               ///< the whole (define ...)
  SourceRange requirements_range;  ///< the (:requirements ...) list; invalid if absent
  source::FileId file = source::kNoFile;
  NameStore names;                 ///< the spellings every Name above points at
};

/// An :init element: a ground atom, a negated atom (tolerated), or (= (f ..) NUMBER).
struct InitFact {
  std::unique_ptr<Formula> fact;
  SourceRange range;
};

struct Problem {
  Name name;
  Name domain_name;
  std::vector<Name> requirements;
  std::vector<TypedName> objects;
  std::vector<InitFact> init;
  std::unique_ptr<Formula> goal;   ///< optional for mdesc worlds
  std::optional<SourceRange> metric;
  std::vector<Section> sections;
  SourceRange range;
  source::FileId file = source::kNoFile;
  NameStore names;                 ///< the spellings every Name above points at
};

/// What a file held: a domain, a problem, or (after fatal errors) nothing.
struct ParsedFile {
  std::unique_ptr<Domain> domain;
  std::unique_ptr<Problem> problem;
};

}  // namespace mdesc::syntax
