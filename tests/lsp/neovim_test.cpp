// End to end with a real editor: Neovim's built-in LSP client (headless, tests/lsp/
// nvim_e2e.lua) drives the real `mdesc lsp`, and each of its answers is checked here.
// Skipped when nvim is not installed (scripts/deps.sh test installs it).

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "lsp/lsp_client.hpp"
#include "mdesc/syntax/format.hpp"
#include "support/files.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace mdesc::testing {
namespace {

namespace fs = std::filesystem;

std::optional<fs::path> find_nvim() {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "";
  for (std::size_t start = 0; start <= dirs.size();) {
    std::size_t colon = dirs.find(':', start);
    if (colon == std::string::npos) colon = dirs.size();
    fs::path candidate = fs::path(dirs.substr(start, colon - start)) / "nvim";
    if (!candidate.parent_path().empty() && ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
    start = colon + 1;
  }
  return std::nullopt;
}

TEST(LspNeovim, DiagnosticFixHoverCompletionDefinitionRenameFormatting) {
  const auto nvim = find_nvim();
  if (!nvim) GTEST_SKIP() << "nvim is not installed (apt-get install neovim)";
  const fs::path dir = fs::temp_directory_path() / ("mdesc-nvim-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  // The demo domain, with a layout that `fmt` changes (the place action flush left).
  std::string domain = kLspDomain;
  domain.replace(domain.find("  (:action place"), 16, "(:action   place");
  std::ofstream(dir / "demo.pddl", std::ios::binary) << domain;

  ProcessOptions o;
  o.timeout = std::chrono::milliseconds(90000);
  o.env = {
      {"MDESC_BIN", mdesc_binary().string()},        {"MDESC_DOMAIN", (dir / "demo.pddl").string()},
      {"MDESC_OUT", (dir / "out.json").string()},    {"XDG_CACHE_HOME", (dir / "cache").string()},
      {"XDG_STATE_HOME", (dir / "state").string()},  {"XDG_DATA_HOME", (dir / "data").string()},
      {"XDG_CONFIG_HOME", (dir / "config").string()}};
  const std::string script = (source_dir() / "tests/lsp/nvim_e2e.lua").string();
  ProcessResult p = run_process({nvim->string(), "--headless", "--clean", "-n", "-i", "NONE", "-u",
                                 "NONE", "-c", "luafile " + script},
                                o);
  ASSERT_FALSE(p.timed_out) << p.err;
  auto text = read_text(dir / "out.json");
  ASSERT_TRUE(text) << "no results; nvim said: " << p.out << p.err;
  const nlohmann::json r = nlohmann::json::parse(*text);
  ASSERT_FALSE(r.contains("error")) << r.dump(2);
  EXPECT_EQ(p.exit_code, 0) << p.err;

  // The diagnostic of the mistake, where it is.
  ASSERT_EQ(r["diagnostics"].size(), 1u) << r.dump(2);
  EXPECT_EQ(r["diagnostics"][0]["code"], "MD0304");
  EXPECT_EQ(r["diagnostics"][0]["lnum"], 12);
  EXPECT_EQ(r["diagnostics"][0]["col"], 38);
  // The quick fix repairs it, and the next lint (after an incremental change) is clean.
  EXPECT_EQ(r["action_title"], "Replace '?axis' with 'axis'");
  EXPECT_TRUE(r["fixed"].get<bool>()) << r.dump(2);
  EXPECT_EQ(r["fixed_line"],
            "    :motion (and (perpendicular-to ?b axis) (direction-of ?b axis)))");
  // Hover, completion, definition.
  const std::string hover = r["hover"];
  EXPECT_NE(hover.find("kind line, plane or frame"), std::string::npos) << hover;
  std::set<std::string> labels(r["completion"].begin(), r["completion"].end());
  EXPECT_EQ(labels, (std::set<std::string>{"axis", "roi"}));
  EXPECT_EQ(r["definition_line"], 4);
  // Rename and formatting, seen in the final text: ?blk in pick only, and the fmt layout.
  const std::string final_text = r["text"];
  EXPECT_GE(r["formatting_edits"].get<int>(), 1);
  EXPECT_EQ(syntax::format_pddl(final_text), final_text);
  std::size_t renamed = 0;
  for (std::size_t at = final_text.find("?blk"); at != std::string::npos;
       at = final_text.find("?blk", at + 1))
    ++renamed;
  EXPECT_EQ(renamed, 6u) << final_text;
  EXPECT_NE(final_text.find("(:action place\n    :parameters (?b - block"), std::string::npos)
      << final_text;
  // The server ended on shutdown and exit, with 0.
  EXPECT_TRUE(r["stopped"].get<bool>());
  EXPECT_EQ(r["exit_code"], 0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mdesc::testing
