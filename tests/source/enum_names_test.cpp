#include "mdesc/source/enum_names.hpp"

#include <gtest/gtest.h>

namespace mdesc::source {
namespace {

enum class Colour { kRed, kGreen, kBlue };

constexpr auto kColours = enum_names<Colour>(
    {{Colour::kRed, "red"}, {Colour::kGreen, "green"}, {Colour::kGreen, "verde"}}, "?");

TEST(SourceEnumNames, NameOfGivesTheFirstNameOfAValue) {
  EXPECT_EQ(kColours.name_of(Colour::kRed), "red");
  EXPECT_EQ(kColours.name_of(Colour::kGreen), "green");  // not the alias after it
}

TEST(SourceEnumNames, NameOfAValueTheTableLacksIsTheFallback) {
  EXPECT_EQ(kColours.name_of(Colour::kBlue), "?");
  EXPECT_EQ(kColours.name_of(static_cast<Colour>(42)), "?");
}

TEST(SourceEnumNames, ParseTakesEveryNameExactly) {
  EXPECT_EQ(kColours.parse("red"), Colour::kRed);
  EXPECT_EQ(kColours.parse("green"), Colour::kGreen);
  EXPECT_EQ(kColours.parse("verde"), Colour::kGreen);
  EXPECT_EQ(kColours.parse("Red"), std::nullopt);
  EXPECT_EQ(kColours.parse(""), std::nullopt);
  EXPECT_EQ(kColours.parse("re"), std::nullopt);
  EXPECT_EQ(kColours.parse("?"), std::nullopt);  // the fallback is not a name
}

TEST(SourceEnumNames, ParseFoldedIgnoresTheCaseOfAsciiLettersOnly) {
  EXPECT_EQ(kColours.parse_folded("RED"), Colour::kRed);
  EXPECT_EQ(kColours.parse_folded("gReEn"), Colour::kGreen);
  EXPECT_EQ(kColours.parse_folded("reds"), std::nullopt);
  EXPECT_EQ(kColours.parse_folded("r\xC3\xA9"), std::nullopt);
}

// Names in the order the enum declares its values.
constexpr auto kDense = enum_names<Colour>({"red", "green", "blue"}, "unknown");

TEST(SourceEnumNames, ADenseTableNamesTheValuesInDeclarationOrder) {
  EXPECT_EQ(kDense.name_of(Colour::kRed), "red");
  EXPECT_EQ(kDense.name_of(Colour::kGreen), "green");
  EXPECT_EQ(kDense.name_of(Colour::kBlue), "blue");
  EXPECT_EQ(kDense.name_of(static_cast<Colour>(3)), "unknown");
  EXPECT_EQ(kDense.parse("blue"), Colour::kBlue);
  EXPECT_EQ(kDense.parse_folded("Green"), Colour::kGreen);
  ASSERT_EQ(kDense.entries.size(), 3u);
  EXPECT_EQ(kDense.entries[2].value, Colour::kBlue);
}

TEST(SourceEnumNames, ValuesNeedNotBeAnEnum) {
  constexpr auto escapes = enum_names<char>({{'<', "&lt;"}, {'&', "&amp;"}}, "");
  EXPECT_EQ(escapes.name_of('&'), "&amp;");
  EXPECT_EQ(escapes.name_of('a'), "");
}

TEST(SourceEnumNames, WorksAtCompileTime) {
  static_assert(kColours.name_of(Colour::kGreen) == "green");
  static_assert(kColours.parse("verde") == Colour::kGreen);
  static_assert(!kColours.parse_folded("blue"));
  static_assert(kColours.entries.size() == 3);
  static_assert(kDense.name_of(Colour::kBlue) == "blue");
}

}  // namespace
}  // namespace mdesc::source
