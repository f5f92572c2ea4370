// The declaration tables: name index, type sets, the type hierarchy and attribute lookup.
#include "mdesc/sema/domain_model.hpp"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "lint_support.hpp"

namespace mdesc::sema {
namespace {

TEST(SemaNameIndex, InsertsFindsAndGrows) {
  std::vector<std::string> names;
  for (int i = 0; i < 5000; ++i) names.push_back("name-" + std::to_string(i));
  NameIndex index;
  for (std::size_t i = 0; i < names.size(); ++i) {
    auto [value, inserted] = index.emplace(names[i], static_cast<std::uint32_t>(i));
    ASSERT_TRUE(inserted);
    ASSERT_EQ(value, i);
  }
  EXPECT_EQ(index.size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) ASSERT_EQ(index.find(names[i]), i);
  // A repeat keeps the first value.
  auto [value, inserted] = index.emplace(names[42], 7);
  EXPECT_FALSE(inserted);
  EXPECT_EQ(value, 42u);
  EXPECT_FALSE(index.find("name-5000").has_value());
  EXPECT_FALSE(index.find("").has_value());
  EXPECT_FALSE(NameIndex().find("x").has_value());
}

// Keys of up to 8 bytes live in the slots themselves, longer ones are compared through their
// address: keys on both sides of that length, and keys that differ only in their last byte
// or only in their length, are told apart.
TEST(SemaNameIndex, ShortAndLongKeysAreToldApart) {
  const std::vector<std::string> names{
      "", "a", "a-b-c-de", "a-b-c-df", "a-b-c-de-", "a-b-c-dg-", "holding-1", "holding-2", "on"};
  NameIndex index;
  for (std::size_t i = 0; i < names.size(); ++i)
    ASSERT_TRUE(index.emplace(names[i], static_cast<std::uint32_t>(i)).second) << names[i];
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string copy = names[i];  // found by value, not by the address it was stored from
    EXPECT_EQ(index.find(copy), i) << names[i];
  }
  EXPECT_FALSE(index.find("a-b-c-d").has_value());
  EXPECT_FALSE(index.find("holding-3").has_value());
  EXPECT_FALSE(index.find(std::string_view("on\0", 3)).has_value());
}

TEST(SemaNameIndex, ReservedKeepsWhatItHoldsAndNeverShrinks) {
  std::vector<std::string> names;
  for (int i = 0; i < 3000; ++i) names.push_back("pred-" + std::to_string(i));
  NameIndex index;
  index.emplace("first", 7);
  index.reserve(names.size());  // after an insert: the present key is carried over
  for (std::size_t i = 0; i < names.size(); ++i)
    ASSERT_TRUE(index.emplace(names[i], static_cast<std::uint32_t>(i)).second);
  index.reserve(1);
  EXPECT_EQ(index.size(), names.size() + 1);
  EXPECT_EQ(index.find("first"), 7u);
  for (std::size_t i = 0; i < names.size(); ++i) ASSERT_EQ(index.find(names[i]), i);
  EXPECT_FALSE(index.find("pred-3000").has_value());
  NameIndex empty;
  empty.reserve(0);
  EXPECT_FALSE(empty.find("x").has_value());
}

TEST(SemaTypeSet, InlineThenHeap) {
  TypeSet s{3, 4};
  EXPECT_EQ(s.size(), 2u);
  s.push_back(5);
  s.push_back(6);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(std::vector<TypeId>(s.begin(), s.end()), (std::vector<TypeId>{3, 4, 5, 6}));
  EXPECT_TRUE(s.contains(5));
  EXPECT_FALSE(s.contains(7));
  TypeSet copy = s;
  EXPECT_EQ(copy[3], 6u);
  EXPECT_TRUE(TypeSet().empty());
}

// TypeSet keeps two ids inline and moves to the heap past that: copies, moves and
// assignments between the two forms keep the ids (and free the heap copy: ASan's job).
TEST(SemaTypeSet, CopiesAndMovesAcrossInlineAndHeap) {
  EXPECT_EQ(sizeof(TypeSet), 16u);
  TypeSet big{1, 2, 3, 4, 5};
  TypeSet small{7};
  TypeSet a = big;
  a = small;  // heap to inline
  EXPECT_EQ(std::vector<TypeId>(a.begin(), a.end()), (std::vector<TypeId>{7}));
  a = big;  // inline to heap
  EXPECT_EQ(std::vector<TypeId>(a.begin(), a.end()), (std::vector<TypeId>{1, 2, 3, 4, 5}));
  TypeSet moved = std::move(a);
  EXPECT_EQ(moved.size(), 5u);
  EXPECT_TRUE(a.empty());  // NOLINT(bugprone-use-after-move): a moved-from set is empty
  a.push_back(9);
  EXPECT_EQ(a[0], 9u);
  small = std::move(moved);
  EXPECT_EQ(small[4], 5u);
  std::vector<TypeSet> many(100, big);
  many.push_back(small);  // grows the vector: every set is moved
  EXPECT_EQ(many[50][2], 3u);
  EXPECT_EQ(many.back()[4], 5u);
}

// The model looks a descriptor up by a Name's key with an exact compare, which does what the
// registry's case-insensitive find_descriptor does only while the registry's names are
// lower-case.
TEST(SemaDomainModel, DescriptorNamesAreLowerCase) {
  for (const auto& d : descriptor::all_descriptors())
    EXPECT_EQ(std::string(d.name), source::lower(d.name)) << d.name;
}

struct Hierarchy {
  std::unique_ptr<testing::Linted> linted;
  DomainModel tables;
  TypeId id(const char* name) const { return *tables.find_type(name); }
};

Hierarchy hierarchy(const std::string& types, const std::string& attributes = "") {
  Hierarchy h;
  h.linted = testing::lint(
      "(define (domain d) (:requirements :typing :motion-descriptors)\n"
      " (:types " +
      types + ")\n (:attributes " + attributes + "))");
  h.tables = DomainModel::build(*h.linted->domain.domain, nullptr);
  return h;
}

TEST(SemaTypes, SubtypesAlongFirstAndOtherParents) {
  // area has two parents (object and surface, as IPC storage declares it); crate is below it.
  auto h = hierarchy("surface place area - object area - surface crate - area depot - place");
  const DomainModel& t = h.tables;
  EXPECT_TRUE(t.is_subtype(h.id("crate"), h.id("surface")));  // through the second parent
  EXPECT_TRUE(t.is_subtype(h.id("crate"), h.id("area")));
  EXPECT_TRUE(t.is_subtype(h.id("depot"), kObjectType));
  EXPECT_FALSE(t.is_subtype(h.id("depot"), h.id("surface")));
  EXPECT_FALSE(t.is_subtype(h.id("surface"), h.id("crate")));
  EXPECT_TRUE(t.compatible({h.id("surface")}, {h.id("crate")}));  // a surface may be a crate
  EXPECT_FALSE(t.compatible({h.id("depot")}, {h.id("crate")}));
  EXPECT_TRUE(t.compatible({h.id("depot"), h.id("crate")}, {h.id("surface")}));
  EXPECT_TRUE(t.subsumed({h.id("crate")}, {h.id("surface"), h.id("place")}));
  EXPECT_FALSE(t.subsumed({h.id("crate"), h.id("depot")}, {h.id("surface")}));
  EXPECT_EQ(t.describe({h.id("crate"), h.id("depot")}), "(either crate depot)");
}

TEST(SemaTypes, DeepChainsAnswerWithoutWalking) {
  // 3000 types in one chain: the pre/post numbering answers in constant time, and building
  // is iterative (no recursion depth to overflow).
  std::string types = "t0 - object";
  for (int i = 1; i < 3000; ++i) types += " t" + std::to_string(i) + " - t" + std::to_string(i - 1);
  auto h = hierarchy(types);
  EXPECT_TRUE(h.tables.is_subtype(h.id("t2999"), h.id("t0")));
  EXPECT_TRUE(h.tables.is_subtype(h.id("t2999"), h.id("t1500")));
  EXPECT_FALSE(h.tables.is_subtype(h.id("t1500"), h.id("t2999")));
}

TEST(SemaTypes, AttributesAreInherited) {
  auto h =
      hierarchy("graspable surface - object cup - graspable mug - cup",
                "(axis ?o - graspable) - line (top ?c - cup) - point (roi ?s - surface) - plane");
  const DomainModel& t = h.tables;
  ASSERT_NE(t.find_attribute("axis", h.id("mug")), nullptr);
  EXPECT_EQ(t.find_attribute("axis", h.id("mug"))->kind, descriptor::AttributeKind::kLine);
  EXPECT_EQ(t.find_attribute("top", h.id("graspable")), nullptr);
  EXPECT_EQ(t.find_attribute("roi", h.id("cup")), nullptr);
  std::vector<std::string_view> names;
  for (const AttributeInfo* a : t.attributes_of(h.id("mug"))) names.push_back(a->decl->name.key());
  EXPECT_EQ(names, (std::vector<std::string_view>{"axis", "top"}));
}

TEST(SemaDomainModel, UnknownParentIsATypeBelowObject) {
  // `vehicle` is never declared: a type of its own, below object (MD0101 is a warning).
  auto h = hierarchy("truck - vehicle cup - object");
  const DomainModel& m = h.tables;
  ASSERT_TRUE(m.find_type("vehicle").has_value());
  const TypeInfo& vehicle = m.type(h.id("vehicle"));
  EXPECT_TRUE(vehicle.implicit);
  EXPECT_EQ(vehicle.parents, (std::vector<TypeId>{kObjectType}));
  EXPECT_TRUE(m.is_subtype(h.id("truck"), h.id("vehicle")));
  EXPECT_FALSE(m.is_subtype(h.id("truck"), h.id("cup")));
  EXPECT_FALSE(m.type(h.id("truck")).unresolved_ancestry);
}

TEST(SemaDomainModel, TypoParentLeavesAncestryUnresolved) {
  // `graspabel` is close to the declared `graspable`: a typo, so mug's ancestry is not trusted.
  auto h = hierarchy("graspable - object mug - graspabel");
  const DomainModel& m = h.tables;
  EXPECT_TRUE(m.type(h.id("mug")).unresolved_ancestry);
  EXPECT_TRUE(m.is_subtype(h.id("mug"), h.id("graspable")));
}

TEST(SemaDomainModel, UnknownTypeInATypedListResolvesToUnresolved) {
  auto linted = testing::lint(
      "(define (domain d) (:requirements :typing)\n"
      " (:types cup - object)\n (:predicates (held ?b - bottle ?c - cup ?x)))");
  const DomainModel m = DomainModel::build(*linted->domain.domain, nullptr);
  const SignatureInfo* held = m.find_predicate("held");
  ASSERT_NE(held, nullptr);
  ASSERT_EQ(held->param_types.size(), 3u);
  const TypeSet& bottle = held->param_types[0];
  ASSERT_EQ(bottle.size(), 1u);
  EXPECT_EQ(bottle[0], kUnresolvedType);
  EXPECT_TRUE(m.compatible(bottle, held->param_types[1]));  // no cascade of mismatches
  EXPECT_EQ(m.describe(bottle), "?");
  ASSERT_EQ(held->param_types[2].size(), 1u);
  EXPECT_EQ(held->param_types[2][0], kObjectType);  // untyped: object
}

TEST(SemaDomainModel, LooksNamesUpCaseInsensitively) {
  // Declared in mixed case, found by the folded key.
  auto h = hierarchy("Graspable - object Cup - GRASPABLE", "(Axis ?o - Graspable) - line");
  const DomainModel& m = h.tables;
  ASSERT_TRUE(m.find_type("cup").has_value());
  EXPECT_TRUE(m.is_subtype(h.id("cup"), h.id("graspable")));
  EXPECT_EQ(m.type(h.id("cup")).decl->text(), "Cup");
  ASSERT_NE(m.find_attribute("axis", h.id("cup")), nullptr);
  EXPECT_EQ(m.attribute_names(), (std::vector<std::string_view>{"axis"}));
}

}  // namespace
}  // namespace mdesc::sema
