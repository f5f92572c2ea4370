// The grounder's large arrays: blocks from LargeAllocator (huge-page backed, 2 MiB aligned)
// hold their values through growth, and GroundActionList::sort, which radix-sorts packed keys
// for large lists, gives the order of names it promises: schema name, then argument names.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "mdesc/ground/grounder.hpp"
#include "mdesc/ground/large_allocator.hpp"
#include "mdesc/ground/task.hpp"

namespace mdesc::testing {
namespace {

TEST(GroundLargeAllocator, LargeBlocksAreAlignedForHugePagesAndKeepTheirValuesThroughGrowth) {
  std::vector<std::uint32_t, ground::LargeAllocator<std::uint32_t>> v;
  for (std::uint32_t i = 0; i < (3u << 20); ++i) v.push_back(i * 7u);  // grows past 1 MiB
  ASSERT_GE(v.capacity() * sizeof(std::uint32_t), ground::LargeAllocator<int>::kLargeBytes);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(v.data()) % (std::uintptr_t{2} << 20), 0u);
  for (std::uint32_t i = 0; i < v.size(); i += 4099) ASSERT_EQ(v[i], i * 7u);
  // Copies and shrinking reallocate through the allocator too.
  auto copy = v;
  EXPECT_EQ(copy, v);
  copy.resize(10);
  copy.shrink_to_fit();
  EXPECT_EQ(copy.back(), 63u);
  // Rebinding (as containers of another element type do) is the same allocator.
  ground::LargeAllocator<double> other(v.get_allocator());
  EXPECT_TRUE(other == v.get_allocator());
}

TEST(GroundLargeAllocator, ABlockOfExactlyTheThresholdIsMappedAndFreed) {
  ground::LargeAllocator<char> a;
  for (int round = 0; round < 64; ++round) {  // mapped and unmapped again: no leak, no crash
    char* p = a.allocate(ground::LargeAllocator<char>::kLargeBytes);
    p[0] = 'x';
    p[ground::LargeAllocator<char>::kLargeBytes - 1] = 'y';
    a.deallocate(p, ground::LargeAllocator<char>::kLargeBytes);
  }
  char* small = a.allocate(100);
  small[99] = 'z';
  a.deallocate(small, 100);
}

/// A task with only what sorting reads: schema and object names, in a scrambled order.
ground::Task named_task(std::size_t schemas, std::size_t objects, std::mt19937& rng) {
  ground::Task t;
  for (std::size_t k = 0; k < objects; ++k)
    t.object_names.push_back(std::string(1, 'o').append(std::to_string(k)));
  std::shuffle(t.object_names.begin(), t.object_names.end(), rng);
  std::vector<std::uint32_t> by_name(objects);
  std::iota(by_name.begin(), by_name.end(), 0u);
  std::sort(by_name.begin(), by_name.end(),
            [&](auto x, auto y) { return t.object_names[x] < t.object_names[y]; });
  t.object_rank.resize(objects);
  for (std::uint32_t r = 0; r < objects; ++r) t.object_rank[by_name[r]] = r;
  t.schemas.resize(schemas);
  for (std::size_t s = 0; s < schemas; ++s)
    t.schemas[s].name = std::string("act").append(std::to_string(s * 37 % 11));
  t.schema_order.resize(schemas);
  std::iota(t.schema_order.begin(), t.schema_order.end(), ground::SchemaId{0});
  std::stable_sort(t.schema_order.begin(), t.schema_order.end(),
                   [&](auto x, auto y) { return t.schemas[x].name < t.schemas[y].name; });
  return t;
}

TEST(GroundActionSort, LargeListsComeOutInNameOrderAsSmallOnesDo) {
  std::mt19937 rng(17);
  for (const std::size_t count : {5u, 300u, 70000u}) {
    const ground::Task task = named_task(6, 90, rng);
    ground::GroundActionList list;
    std::vector<ground::GroundAction> expected;
    std::uniform_int_distribution<std::uint32_t> object(0, 89), schema(0, 5);
    for (std::size_t i = 0; i < count; ++i) {
      const ground::SchemaId s = schema(rng);
      std::vector<ground::ObjectId> args(s % 4);  // 0 to 3 arguments, fixed by the schema
      for (auto& a : args) a = object(rng);
      list.push(s, args);
      expected.push_back({s, args});
    }
    std::stable_sort(expected.begin(), expected.end(), [&](const auto& x, const auto& y) {
      if (x.schema != y.schema)
        return task.schemas[x.schema].name < task.schemas[y.schema].name ||
               (task.schemas[x.schema].name == task.schemas[y.schema].name && x.schema < y.schema);
      return std::lexicographical_compare(
          x.args.begin(), x.args.end(), y.args.begin(), y.args.end(),
          [&](auto a, auto b) { return task.object_names[a] < task.object_names[b]; });
    });
    list.sort(task);
    ASSERT_EQ(list.size(), expected.size());
    for (std::size_t i = 0; i < count; ++i) {
      const ground::GroundAction got = list.value(i);
      ASSERT_EQ(got.schema, expected[i].schema) << "at " << i << " of " << count;
      ASSERT_EQ(got.args, expected[i].args) << "at " << i << " of " << count;
    }
  }
}

}  // namespace
}  // namespace mdesc::testing
