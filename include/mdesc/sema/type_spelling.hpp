#pragma once
// How a set of types is written in messages: "cup", or "(either cup bottle)". One spelling
// for sema's model (lower-case names) and the world's view of it (names as first written),
// which differ only in the name each type is given.

#include <span>
#include <string>
#include <string_view>

#include "mdesc/sema/domain_model.hpp"

namespace mdesc::sema {

/// `name(t)` for one type, else "(either a b ...)".
template <class NameOf>
std::string spell_types(std::span<const TypeId> types, NameOf&& name) {
  if (types.size() == 1) return std::string(name(types[0]));
  std::string s = "(either";
  for (TypeId t : types) {
    s += ' ';
    s += name(t);
  }
  return s + ")";
}

}  // namespace mdesc::sema
