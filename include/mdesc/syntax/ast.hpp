#pragma once
// The PDDL + motion-extension AST. Every node keeps its exact source range so that every
// later stage (sema, ground, explain) can point back into the file.
//
// Shape decisions:
//  - Names keep their spelling as written; PDDL is case-insensitive, so `key()` is the
//    lower-cased form used for lookups. Both point into the file's text or the AstArena.
//  - Nodes and their arrays live in the AstArena of the Domain or Problem (Seq, raw
//    pointers): parsed once, never changed, freed all at once.
//  - Formulas and effects share one node type (`Formula`) with a kind tag: the parser
//    accepts the same constructs in both places and sema says which are allowed where.
//  - Nesting depth is bounded by the parser (kMaxNesting), so recursive walks are safe.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "mdesc/source/ascii.hpp"
#include "mdesc/source/source.hpp"

namespace mdesc::syntax {

using source::SourceRange;

/// Formulas nested deeper than this are rejected by the parser (MD0006).
inline constexpr int kMaxNesting = 512;

/// An identifier as written, e.g. `Pick`, `?o`, `:typing`. Its spelling points into the
/// file's text or the AstArena of the Domain or Problem that holds the name (or at a string
/// literal), so a Name is cheap to copy and valid as long as its Domain or Problem.
///
/// 24 bytes, as a 3 MB domain has about 400k names: one pointer and a length serve both the
/// spelling and the lower-case key. A spelling with upper-case letters is copied into the
/// arena right after its folded key, so the key is then the bytes just before the spelling.
class Name {
 public:
  Name() = default;
  /// A name whose key is its spelling: `text` has no upper-case letter (e.g. a literal).
  Name(std::string_view text, SourceRange where)
      : text_(text.data()),
        size_(static_cast<std::uint32_t>(text.size()) & 0x7FFFFFFFu),
        range(where) {}

  std::string_view text() const { return {text_, size_}; }  ///< spelling as written
  /// Lower-cased, for lookups: the spelling itself unless it has upper-case letters.
  std::string_view key() const { return folded_ ? std::string_view(text_ - size_, size_) : text(); }
  bool is_variable() const { return size_ > 0 && text_[0] == '?'; }

 private:
  friend class AstArena;
  const char* text_ = "";
  std::uint32_t size_ : 31 = 0;
  std::uint32_t folded_ : 1 = 0;  ///< the key is the size_ bytes before text_

 public:
  SourceRange range;
};

/// A read-only sequence of AST nodes. The nodes live in the AstArena of their Domain or
/// Problem: the AST is built once by the parser and never changed afterwards.
template <class T>
using Seq = std::span<const T>;

/// Owns everything one parsed file's AST points at: the spellings of its names and every
/// node and node array. Bump-allocated chunks that never move (so moving the arena keeps
/// every view and pointer valid) and are freed at once with it. A 3 MB domain has about
/// half a million nodes: one malloc each would cost more than parsing them.
class AstArena {
 public:
  AstArena() = default;
  AstArena(AstArena&&) noexcept = default;
  AstArena& operator=(AstArena&&) noexcept = default;
  AstArena(const AstArena&) = delete;
  AstArena& operator=(const AstArena&) = delete;

  /// A Name spelled `text`, copied into the arena (next to its folded key when the spelling
  /// has upper-case letters).
  Name make(std::string_view text, SourceRange range);
  /// Keeps a file's text alive as long as the arena, for make_in_source.
  void keep_source(std::shared_ptr<const std::string> text);
  /// A Name whose spelling `text` lies inside a kept source: not copied, unless it has
  /// upper-case letters (then it is copied next to its folded key).
  Name make_in_source(std::string_view text, SourceRange range);
  /// A copy of `text` that lives as long as the arena.
  std::string_view copy(std::string_view text);

  /// Room for `count` default-constructed T. Nodes are never destroyed one by one, so T
  /// must not need a destructor.
  template <class T>
  T* new_array(std::size_t count) {
    static_assert(std::is_trivially_destructible_v<T>, "arena nodes are never destroyed");
    if (count == 0) return nullptr;
    T* first = static_cast<T*>(allocate(sizeof(T) * count, alignof(T)));
    std::uninitialized_value_construct_n(first, count);
    return first;
  }
  template <class T>
  T* create() {
    return new_array<T>(1);
  }
  /// An arena copy of `items`.
  template <class T>
  Seq<T> copy_of(std::span<const T> items) {
    static_assert(std::is_trivially_destructible_v<T>, "arena nodes are never destroyed");
    if (items.empty()) return {};
    T* first = static_cast<T*>(allocate(sizeof(T) * items.size(), alignof(T)));
    std::uninitialized_copy(items.begin(), items.end(), first);
    return {first, items.size()};
  }

  /// Bytes handed out so far (for tests and statistics).
  std::size_t bytes_used() const { return used_; }

 private:
  void* allocate(std::size_t size, std::size_t align);
  Name make_folded(std::string_view text, SourceRange range);
  std::vector<std::shared_ptr<const std::string>> sources_;
  std::vector<std::unique_ptr<std::byte[]>> chunks_;
  std::byte* next_ = nullptr;
  std::size_t left_ = 0;
  std::size_t used_ = 0;
};

using source::fold_case;

/// `a b - t` or `?x - (either t u)`: one entry per name.
struct TypedName {
  Name name;
  Seq<Name> types;         ///< empty: untyped (implicitly `object`); >1: (either ...)
  SourceRange type_range;  ///< the type or the whole (either ...) expression; invalid if untyped
};

/// An argument of an atom or a function term.
struct Term {
  enum class Kind : std::uint8_t { kVariable, kName, kNumber, kFunction, kNested };
  Name name;          ///< variable or object name; function name for kFunction
  double number = 0;  ///< for kNumber
  Seq<Term> args;     ///< for kFunction (numeric expressions) and kNested (paper style)
  SourceRange range;
  Kind kind = Kind::kName;  // after `range`, in its padding: terms are many (64 bytes)
};

enum class FormulaKind : std::uint8_t {
  kAtom,    ///< (pred t1 .. tn); `head` is the predicate
  kEquals,  ///< (= t1 t2) on objects
  kNot,
  kAnd,
  kOr,
  kImply,
  kExists,
  kForall,      ///< `vars` holds the quantified variables, children[0] the body
  kWhen,        ///< effect: children[0] condition, children[1] effect
  kCompare,     ///< numeric (< <= > >= = on numeric expressions); `head` is the operator
  kAssign,      ///< effect: increase/decrease/assign/scale-up/scale-down; `head` is the op
  kEmpty,       ///< `()` where an empty formula or effect is allowed
  kTimed,       ///< durative: (at start F) (at end F) (over all F); `head` says which
  kPreference,  ///< PDDL3 (preference NAME F); children[0] is F
};

/// A precondition, goal, effect or derived-predicate body.
struct Formula {
  Name head;            ///< predicate / comparison / assignment operator / keyword
  Seq<Term> args;       ///< atom/equals arguments; numeric operands for compare/assign
  Seq<TypedName> vars;  ///< quantified variables
  Seq<const Formula*> children;
  SourceRange range;
  FormulaKind kind = FormulaKind::kAtom;  // the two small fields share range's padding
  /// Written in the paper's dialect and repaired by the parser (e.g. `not(p)`, bare lists).
  /// Sema has already got a diagnostic for it; later stages treat the node normally.
  bool recovered = false;
};

/// One argument of a descriptor call: `?o`, `axis`, or a number (angle-between).
struct MotionArg {
  enum class Kind : std::uint8_t { kVariable, kName, kNumber };
  Name name;
  double number = 0;
  SourceRange range;
  Kind kind = Kind::kName;
};

/// `(DESCRIPTOR ARG...)` possibly wrapped in `(* WEIGHT ...)`.
struct MotionCall {
  Name descriptor;
  Seq<MotionArg> args;
  double weight = 1.0;
  bool has_weight = false;
  SourceRange weight_range;  ///< the `(* W ...)` form if present
  SourceRange range;         ///< the call itself
};

/// `:motion EXPR`.
struct Motion {
  Seq<MotionCall> calls;
  SourceRange range;    ///< the whole expression after `:motion`
  SourceRange keyword;  ///< the `:motion` keyword
};

/// `(pred ?a - t ...)` in :predicates, :functions, :attributes or :derived heads.
struct PredicateDecl {
  Name name;
  Seq<TypedName> params;
  SourceRange range;
};

/// `(NAME ?x - T) - KIND` in :attributes.
struct AttributeDecl {
  Name name;
  Seq<TypedName> params;  ///< exactly one in well-formed files
  Name kind;              ///< point | line | plane | frame (checked by sema)
  SourceRange range;
};

/// `(NAME ?x ...) - number` in :functions (the type is optional in PDDL 2.1).
struct FunctionDecl {
  Name name;
  Seq<TypedName> params;
  std::optional<Name> type;
  SourceRange range;
};

struct DerivedDecl {
  PredicateDecl head;
  const Formula* body = nullptr;
  SourceRange range;
};

struct Action {
  Name name;
  bool durative = false;  ///< :durative-action (parsed, not evaluated)
  Seq<TypedName> params;
  SourceRange params_range;               ///< the parameter list, for "parameters are ..." notes
  const Formula* precondition = nullptr;  ///< null when absent; :condition for durative
  const Formula* effect = nullptr;        ///< null when absent
  std::optional<Motion> motion;
  SourceRange range;
  SourceRange name_range;
};

/// Where a section started and its keyword, for duplicate/requirement diagnostics.
struct Section {
  Name keyword;       ///< e.g. `:types`
  SourceRange range;  ///< the whole `(:types ...)` list
};

struct Domain {
  Name name;
  Seq<Name> requirements;
  Seq<TypedName> types;
  Seq<TypedName> constants;
  std::vector<PredicateDecl> predicates;
  std::vector<FunctionDecl> functions;
  std::vector<AttributeDecl> attributes;
  std::vector<DerivedDecl> derived;
  std::vector<Action> actions;
  std::vector<Section> sections;   ///< in file order
  SourceRange range;               ///< the whole (define ...)
  SourceRange requirements_range;  ///< the (:requirements ...) list; invalid if absent
  source::FileId file = source::kNoFile;
  AstArena arena;  ///< what every Name, Seq and Formula above points into
};

/// An :init element: a ground atom, a negated atom (tolerated), or (= (f ..) NUMBER).
struct InitFact {
  const Formula* fact = nullptr;
  SourceRange range;
};

struct Problem {
  Name name;
  Name domain_name;
  Seq<Name> requirements;
  Seq<TypedName> objects;
  std::vector<InitFact> init;
  const Formula* goal = nullptr;  ///< optional for mdesc worlds
  std::optional<SourceRange> metric;
  std::vector<Section> sections;
  SourceRange range;
  source::FileId file = source::kNoFile;
  AstArena arena;  ///< what every Name, Seq and Formula above points into
};

/// What a file held: a domain, a problem, or (after fatal errors) nothing.
struct ParsedFile {
  std::unique_ptr<Domain> domain;
  std::unique_ptr<Problem> problem;
};

}  // namespace mdesc::syntax
