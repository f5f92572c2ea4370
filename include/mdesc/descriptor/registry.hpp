#pragma once
// The one registry of motion descriptors (man/mdesc-descriptors.7): names, argument shapes and the
// attribute kinds each accepts. lint, scoring, docs and completions all read this table.

#include <cstdint>
#include <span>
#include <string_view>

namespace mdesc::descriptor {

/// Geometric kinds an attribute can have (`(:attributes (roi ?s - surface) - plane)`).
enum class AttributeKind : std::uint8_t { kPoint, kLine, kPlane, kFrame };

inline constexpr std::uint8_t kind_bit(AttributeKind k) {
  return static_cast<std::uint8_t>(1u << static_cast<unsigned>(k));
}

/// "point", "line", "plane", "frame".
std::string_view kind_name(AttributeKind k);
/// Parses a kind name (case-insensitive); false if unknown.
bool parse_kind(std::string_view s, AttributeKind& out);
/// All four kinds, in declaration order.
std::span<const AttributeKind> all_kinds();

enum class DescriptorId : std::uint8_t {
  kParallelTo,
  kPerpendicularTo,
  kDirectionOf,
  kOppositeTo,
  kAngleBetween,
  kRotateAround,
  kTilt,
  kReachable,
};

/// What a descriptor call looks like: `(NAME ?object attribute [number])`.
struct DescriptorInfo {
  DescriptorId id;
  std::string_view name;         ///< e.g. "perpendicular-to"
  std::uint8_t accepted_kinds;   ///< bit set of kind_bit(AttributeKind)
  bool takes_number;             ///< a trailing number argument (angle-between's degrees)
  std::string_view number_name;  ///< e.g. "DEG"
  bool uses_angular;             ///< reads the angular command first (rotate-around, tilt)
  bool is_gate;                  ///< true/false rather than a cost (reachable)
  std::string_view summary;      ///< one line for --help, man page and completions
};

/// The whole registry, in a stable order.
std::span<const DescriptorInfo> all_descriptors();
/// Lookup by name (case-insensitive); nullptr if unknown.
const DescriptorInfo* find_descriptor(std::string_view name);
const DescriptorInfo& info(DescriptorId id);
inline bool accepts(const DescriptorInfo& d, AttributeKind k) {
  return (d.accepted_kinds & kind_bit(k)) != 0;
}
/// Number of arguments a call takes: object, attribute, and the number if any.
inline int arity(const DescriptorInfo& d) { return d.takes_number ? 3 : 2; }

}  // namespace mdesc::descriptor
