#pragma once
// Every name of a parsed domain, where it is declared and where it is used: what hover,
// definition, references, rename and semantic tokens read. Built from the AST after each
// lint (so it is as good as the parser's recovery); byte offsets into the linted text.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "mdesc/syntax/ast.hpp"

namespace mdesc::lsp {

enum class SymbolKind : std::uint8_t {
  kType,
  kPredicate,
  kFunction,
  kAttribute,
  kConstant,
  kAction,
  kParameter,   ///< an action's parameter, a quantified or a declaration's variable
  kDescriptor,  ///< a descriptor name in :motion (not declared in the file)
};

struct Occurrence {
  SymbolKind kind{};
  std::string key;  ///< lower-cased name
  std::uint32_t begin = 0, end = 0;
  bool declaration = false;
  std::uint32_t scope = 0;  ///< for parameters: which declaration list; 0 for the rest
  /// For declarations: the whole declaring construct, e.g. "(on ?o - graspable ?s - surface)".
  std::uint32_t decl_begin = 0, decl_end = 0;
  std::uint32_t action = kNoAction;  ///< the action the occurrence is in, if any
  static constexpr std::uint32_t kNoAction = 0xffffffffu;
};

class SymbolIndex {
 public:
  SymbolIndex() = default;
  explicit SymbolIndex(const syntax::Domain& domain);

  /// Sorted by begin; names never overlap.
  const std::vector<Occurrence>& occurrences() const { return all_; }
  /// The occurrence whose name covers `offset` (its end included: the cursor after a word).
  const Occurrence* at(std::uint32_t offset) const;
  /// The declaration of what `o` names, or null (a descriptor, an undeclared name).
  const Occurrence* declaration_of(const Occurrence& o) const;
  /// Every occurrence of the same symbol as `o` (declaration included), in file order.
  std::vector<const Occurrence*> references_of(const Occurrence& o) const;
  /// Declarations of `kind`, in file order.
  std::vector<const Occurrence*> declarations(SymbolKind kind) const;

 private:
  std::vector<Occurrence> all_;
};

/// True when `a` and `b` name the same symbol.
bool same_symbol(const Occurrence& a, const Occurrence& b);

}  // namespace mdesc::lsp
