#include "mdesc/descriptor/registry.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <stdexcept>

#include "mdesc/source/enum_names.hpp"

namespace mdesc::descriptor {
namespace {

constexpr std::uint8_t P = kind_bit(AttributeKind::kPoint);
constexpr std::uint8_t L = kind_bit(AttributeKind::kLine);
constexpr std::uint8_t S = kind_bit(AttributeKind::kPlane);  // S for surface
constexpr std::uint8_t F = kind_bit(AttributeKind::kFrame);

constexpr DescriptorInfo kDescriptors[] = {
    {DescriptorId::kParallelTo, "parallel-to", L | S | F, false, "", false, false,
     "move along a line or axis, or within a plane"},
    {DescriptorId::kPerpendicularTo, "perpendicular-to", L | S | F, false, "", false, false,
     "move at right angles to a line or axis, or straight toward/away from a plane"},
    {DescriptorId::kDirectionOf, "direction-of", P | L | S | F, false, "", false, false,
     "move toward the attribute (its nearest point)"},
    {DescriptorId::kOppositeTo, "opposite-to", P | L | S | F, false, "", false, false,
     "move away from the attribute (opening a drawer)"},
    {DescriptorId::kAngleBetween, "angle-between", L | S | F, true, "DEG", false, false,
     "move at a given angle (degrees) to a line or plane"},
    {DescriptorId::kRotateAround, "rotate-around", L | F, false, "", true, false,
     "rotate about an axis, or circle around it (stirring)"},
    {DescriptorId::kTilt, "tilt", L | F, false, "", true, false,
     "rotate about an axis across the attribute (pouring)"},
    {DescriptorId::kReachable, "reachable", P | F, false, "", false, true,
     "gate: the attribute is within the arm's reach"},
};

constexpr AttributeKind kKinds[] = {AttributeKind::kPoint, AttributeKind::kLine,
                                    AttributeKind::kPlane, AttributeKind::kFrame};
// In the order of AttributeKind.
constexpr auto kKindNames =
    source::enum_names<AttributeKind>({"point", "line", "plane", "frame"}, "?");

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

}  // namespace

std::string_view kind_name(AttributeKind k) { return kKindNames.name_of(k); }

bool parse_kind(std::string_view s, AttributeKind& out) {
  const auto k = kKindNames.parse_folded(s);
  if (k) out = *k;
  return k.has_value();
}

std::span<const AttributeKind> all_kinds() { return kKinds; }
std::span<const DescriptorInfo> all_descriptors() { return kDescriptors; }

const DescriptorInfo* find_descriptor(std::string_view name) {
  for (const auto& d : kDescriptors)
    if (iequals(d.name, name)) return &d;
  return nullptr;
}

const DescriptorInfo& info(DescriptorId id) {
  for (const auto& d : kDescriptors)
    if (d.id == id) return d;
  throw std::logic_error("mdesc: descriptor id missing from registry");
}

}  // namespace mdesc::descriptor
