#pragma once
// A structural check of SARIF 2.1.0 logs for tests: the properties the OASIS schema
// (sarif-schema-2.1.0.json) marks required on every object mdesc emits, and the enumerations
// it restricts. The schema itself is not available offline, so its rules are restated here.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

namespace mdesc::testing {

// The properties SARIF 2.1.0 requires (sarif-schema-2.1.0.json "required" lists) and the
// enumerations it restricts, checked on every object mdesc emits.
inline void expect_valid_sarif(const nlohmann::json& log) {
  ASSERT_TRUE(log.is_object());
  EXPECT_EQ(log.value("version", ""), "2.1.0");
  ASSERT_TRUE(log.contains("runs") && log["runs"].is_array());
  auto expect_message = [](const nlohmann::json& m) {
    ASSERT_TRUE(m.is_object());
    EXPECT_TRUE(m.contains("text") || m.contains("id")) << m;
  };
  auto expect_region = [](const nlohmann::json& r) {
    EXPECT_GE(r.at("startLine").get<int>(), 1);
    EXPECT_GE(r.at("startColumn").get<int>(), 1);
    EXPECT_GE(r.at("endLine").get<int>(), r.at("startLine").get<int>());
    EXPECT_GE(r.at("endColumn").get<int>(), 1);
    EXPECT_GE(r.value("byteOffset", 0), 0);
    EXPECT_GE(r.value("byteLength", 0), 0);
  };
  auto expect_physical = [&](const nlohmann::json& p) {
    ASSERT_TRUE(p.contains("artifactLocation"));
    if (p["artifactLocation"].contains("uri")) {
      EXPECT_TRUE(p["artifactLocation"]["uri"].is_string());
    }
    if (p.contains("region")) expect_region(p["region"]);
  };
  for (const auto& run : log["runs"]) {
    ASSERT_TRUE(run.contains("tool"));
    ASSERT_TRUE(run["tool"].contains("driver"));
    const auto& driver = run["tool"]["driver"];
    ASSERT_TRUE(driver.contains("name") && driver["name"].is_string());
    std::size_t rule_count = driver.value("rules", nlohmann::json::array()).size();
    for (const auto& rule : driver.value("rules", nlohmann::json::array())) {
      ASSERT_TRUE(rule.contains("id") && rule["id"].is_string());
      if (rule.contains("shortDescription")) expect_message(rule["shortDescription"]);
      if (rule.contains("defaultConfiguration")) {
        std::string level = rule["defaultConfiguration"].value("level", "warning");
        EXPECT_TRUE(level == "none" || level == "note" || level == "warning" || level == "error");
      }
    }
    if (run.contains("columnKind")) {
      std::string kind = run["columnKind"];
      EXPECT_TRUE(kind == "utf16CodeUnits" || kind == "unicodeCodePoints");
    }
    for (const auto& result : run.value("results", nlohmann::json::array())) {
      ASSERT_TRUE(result.contains("message"));
      expect_message(result["message"]);
      std::string level = result.value("level", "warning");
      EXPECT_TRUE(level == "none" || level == "note" || level == "warning" || level == "error");
      if (result.contains("ruleIndex")) {
        EXPECT_LT(result["ruleIndex"].get<std::size_t>(), rule_count);
      }
      for (const auto& loc : result.value("locations", nlohmann::json::array()))
        expect_physical(loc.at("physicalLocation"));
      for (const auto& loc : result.value("relatedLocations", nlohmann::json::array())) {
        expect_physical(loc.at("physicalLocation"));
        if (loc.contains("message")) expect_message(loc["message"]);
      }
      for (const auto& fix : result.value("fixes", nlohmann::json::array())) {
        ASSERT_TRUE(fix.contains("artifactChanges"));
        EXPECT_GE(fix["artifactChanges"].size(), 1u);
        for (const auto& change : fix["artifactChanges"]) {
          ASSERT_TRUE(change.contains("artifactLocation"));
          ASSERT_TRUE(change.contains("replacements"));
          EXPECT_GE(change["replacements"].size(), 1u);
          for (const auto& rep : change["replacements"]) {
            ASSERT_TRUE(rep.contains("deletedRegion"));
            expect_region(rep["deletedRegion"]);
            if (rep.contains("insertedContent")) {
              EXPECT_TRUE(rep["insertedContent"].contains("text") ||
                          rep["insertedContent"].contains("binary"));
            }
          }
        }
      }
    }
  }
}

}  // namespace mdesc::testing
