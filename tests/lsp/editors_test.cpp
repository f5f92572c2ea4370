// The VS Code extension's files (editors/vscode) are read by VS Code only, not by the build:
// check here that they parse and agree with each other, and that the grammar knows :motion
// and every descriptor of the registry.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "mdesc/descriptor/registry.hpp"
#include "support/files.hpp"
#include "support/paths.hpp"

namespace mdesc::testing {
namespace {

nlohmann::json read_json(const std::string& relative) {
  auto text = read_text(source_dir() / "editors/vscode" / relative);
  EXPECT_TRUE(text) << relative;
  return text ? nlohmann::json::parse(*text, nullptr, false) : nlohmann::json();
}

TEST(EditorsVscode, PackageNamesTheGrammarsAndTheyParse) {
  const nlohmann::json pkg = read_json("package.json");
  ASSERT_FALSE(pkg.is_discarded());
  EXPECT_EQ(pkg["main"], "./out/extension.js");
  EXPECT_TRUE(pkg["dependencies"].contains("vscode-languageclient"));
  ASSERT_TRUE(pkg["contributes"]["grammars"].is_array());
  for (const auto& g : pkg["contributes"]["grammars"]) {
    std::string path = g["path"];
    const nlohmann::json grammar = read_json(path.substr(2));
    ASSERT_FALSE(grammar.is_discarded()) << path;
    EXPECT_EQ(grammar["scopeName"], g["scopeName"]) << path;
  }
  for (const auto& l : pkg["contributes"]["languages"])
    if (l.contains("configuration")) {
      std::string path = l["configuration"];
      EXPECT_FALSE(read_json(path.substr(2)).is_discarded()) << path;
    }
  EXPECT_TRUE(read_text(source_dir() / "editors/vscode/src/extension.ts"));
}

TEST(EditorsVscode, TheGrammarsRegexesCompileAndKnowEveryDescriptor) {
  const nlohmann::json grammar = read_json("syntaxes/pddl.tmLanguage.json");
  std::vector<std::string> regexes;
  auto walk = [&](const nlohmann::json& j, auto& self) -> void {
    if (j.is_object()) {
      for (auto it = j.begin(); it != j.end(); ++it) {
        if ((it.key() == "match" || it.key() == "begin" || it.key() == "end") && it->is_string())
          regexes.push_back(*it);
        self(*it, self);
      }
    } else if (j.is_array()) {
      for (const auto& e : j) self(e, self);
    }
  };
  walk(grammar, walk);
  ASSERT_GT(regexes.size(), 5u);
  std::string all;
  for (std::string r : regexes) {
    all += r + "\n";
    // Oniguruma's (?i) and look-behinds are not ECMAScript: compile what std::regex can read.
    const bool oniguruma_only =
        r.find("(?<") != std::string::npos || r.find("(?i)") != std::string::npos;
    if (!oniguruma_only) {
      EXPECT_NO_THROW(std::regex{r}) << r;
    }
  }
  EXPECT_NE(all.find(":motion"), std::string::npos);
  for (const auto& d : descriptor::all_descriptors())
    EXPECT_NE(all.find(std::string(d.name)), std::string::npos) << d.name;
}

}  // namespace
}  // namespace mdesc::testing
