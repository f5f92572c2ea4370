// ground::print_actions, the output of `mdesc ground`, and the --schema filter.
#include "mdesc/ground/print.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>

#include "recognize/kitchen.hpp"

namespace mdesc::ground {
namespace {

using recognize::Kitchen;

std::string printed(const Task& task, const GroundActionList& list, const PrintOptions& o) {
  std::ostringstream out;
  print_actions(task, list, o, out);
  return out.str();
}

/// The kitchen's applicable actions: the three picks.
GroundActionList picks(const Task& task) { return Grounder(task).applicable(); }

TEST(GroundPrint, TextIsOneSpelledActionALine) {
  Kitchen k;
  const std::string s = printed(*k.task, picks(*k.task), {});
  EXPECT_NE(s.find("(pick sponge1 table1 jaco)\n"), std::string::npos);
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), 3);
}

TEST(GroundPrint, BoldTextEscapesEveryName) {
  Kitchen k;
  PrintOptions o;
  o.bold_escaping = [](std::string_view s) {
    std::string marked(1, '<');
    marked.append(s).push_back('>');
    return marked;
  };
  const std::string s = printed(*k.task, picks(*k.task), o);
  EXPECT_NE(s.find("(\033[1m<pick>\033[0m <sponge1> <table1> <jaco>)\n"), std::string::npos);
}

TEST(GroundPrint, JsonSaysTheModeAndTheCount) {
  Kitchen k;
  PrintOptions o;
  o.format = PrintFormat::kJson;
  o.reachable = true;
  const auto doc = nlohmann::json::parse(printed(*k.task, picks(*k.task), o));
  EXPECT_EQ(doc["mode"], "reachable");
  EXPECT_EQ(doc["count"], 3);
  ASSERT_EQ(doc["actions"].size(), 3u);
  EXPECT_EQ(doc["actions"][0]["action"], "pick");
  EXPECT_EQ(doc["actions"][0]["arguments"].size(), 3u);
  o.count = true;
  EXPECT_FALSE(nlohmann::json::parse(printed(*k.task, picks(*k.task), o)).contains("actions"));
}

TEST(GroundPrint, NdjsonIsAnObjectALineOrTheCount) {
  Kitchen k;
  PrintOptions o;
  o.format = PrintFormat::kNdjson;
  const std::string s = printed(*k.task, picks(*k.task), o);
  EXPECT_EQ(std::count(s.begin(), s.end(), '\n'), 3);
  EXPECT_EQ(nlohmann::json::parse(s.substr(0, s.find('\n')))["action"], "pick");
  o.count = true;
  EXPECT_EQ(printed(*k.task, picks(*k.task), o), "{\"count\":3,\"mode\":\"applicable\"}\n");
}

TEST(GroundPrint, CsvHasAHeaderAndTheArgumentsInOneField) {
  Kitchen k;
  PrintOptions o;
  o.format = PrintFormat::kCsv;
  const std::string s = printed(*k.task, picks(*k.task), o);
  EXPECT_EQ(s.rfind("action,arguments\n", 0), 0u);
  EXPECT_NE(s.find("pick,sponge1 table1 jaco\n"), std::string::npos);
  o.count = true;
  EXPECT_EQ(printed(*k.task, picks(*k.task), o), "count\n3\n");
  EXPECT_EQ(printed(*k.task, {}, {}), "");
}

TEST(GroundPrint, OnlySchemaKeepsThatSchemasActions) {
  Kitchen k;
  const GroundActionList all = Grounder(*k.task).reachable();
  const auto place = find_schema_or_explain(*k.task, "place");
  ASSERT_TRUE(place) << place.error().message;
  const GroundActionList places = only_schema(all, *place);
  EXPECT_GT(places.size(), 0u);
  EXPECT_LT(places.size(), all.size());
  for (auto a : places) EXPECT_EQ(a.schema, *place);
}

TEST(GroundPrint, AnUnknownSchemaSuggestsTheClosestName) {
  Kitchen k;
  const auto near = find_schema_or_explain(*k.task, "plase");
  ASSERT_FALSE(near);
  EXPECT_EQ(near.error().id, diag::DiagId::BadOptionValue);
  EXPECT_EQ(near.error().message, "the domain has no action 'plase'; did you mean 'place'?");
  const auto far = find_schema_or_explain(*k.task, "zzzzzzzz");
  ASSERT_FALSE(far);
  EXPECT_EQ(far.error().message, "the domain has no action 'zzzzzzzz'");
}

}  // namespace
}  // namespace mdesc::ground
