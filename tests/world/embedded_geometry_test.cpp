// A PDDL problem's own geometry: the `; geometry:` comment block is found wherever it stands,
// ends at the first line that is not a comment, keeps the file's columns, and its problems
// are reported at their lines in the problem file.

#include "mdesc/world/embedded_geometry.hpp"

#include <gtest/gtest.h>

#include <string>

#include "mdesc/diag/render.hpp"
#include "mdesc/syntax/parser.hpp"
#include "mdesc/world/world.hpp"

namespace mdesc::world {
namespace {

TEST(WorldEmbeddedGeometry, TheBlockRunsToTheFirstLineThatIsNotAComment) {
  const std::string text =
      "(define (problem p) (:domain d))\n"
      "; geometry:\n"
      "; {\"objects\": [],\n"
      ";;  \"frame\": \"base\"}\n"
      "\n"
      "; an ordinary comment after a blank line\n";
  const auto blocks = find_geometry_blocks(text);
  ASSERT_EQ(blocks.size(), 1u);
  EXPECT_EQ(blocks[0].opening_line, 2u);
  EXPECT_EQ(blocks[0].first_line, 3u);
  EXPECT_EQ(blocks[0].line_count, 2u);
  // The semicolons became spaces: every character keeps its column.
  EXPECT_EQ(blocks[0].json, "  {\"objects\": [],\n    \"frame\": \"base\"}\n");
  EXPECT_EQ(text.substr(blocks[0].opening_offset, blocks[0].opening_end - blocks[0].opening_offset),
            "; geometry:");
}

TEST(WorldEmbeddedGeometry, TheOpeningLineIsRecognisedInItsVariantsOnly) {
  EXPECT_EQ(find_geometry_blocks(";;  Geometry:  \r\n; {}\r\n").size(), 1u);
  EXPECT_EQ(find_geometry_blocks("  ;GEOMETRY:\n; {}").size(), 1u);
  EXPECT_EQ(find_geometry_blocks(find_geometry_blocks("  ;GEOMETRY:\n; {}")[0].json).size(), 0u);
  for (const char* not_one : {"; geometry: {}\n", "; the geometry:\n", "geometry:\n",
                              "; geometry\n", "(:objects a) ; geometry:\n"})
    EXPECT_TRUE(find_geometry_blocks(not_one).empty()) << not_one;
  // CRLF lines: the '\r' is not part of the JSON.
  EXPECT_EQ(find_geometry_blocks("; geometry:\r\n; {}\r\n")[0].json, "  {}\n");
  const auto two = find_geometry_blocks("; geometry:\n; {}\n; geometry:\n; {}\n");
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[1].opening_line, 3u);
}

struct Loaded {
  source::SourceManager sm;
  diag::DiagnosticEngine diags;
  LoadedWorld world;
  std::string rendered() {
    report_issues(sm, world.issues, diags);
    world.issues.clear();
    return diag::render_text(sm, diags.diagnostics());
  }
};

void load(Loaded& l, const std::string& problem) {
  const auto file = l.sm.add_buffer("p.pddl", problem);
  l.world = load_world(l.sm, file, "", l.diags);
}

const std::string kProblem =
    "(define (problem p) (:domain d) (:objects rod - thing) (:init (at rod)))\n";

TEST(WorldEmbeddedGeometry, TheProblemCarriesItsAttributes) {
  Loaded l;
  load(l, kProblem +
              "; geometry:\n"
              "; {\"objects\": [{\"name\": \"rod\",\n"
              ";   \"attributes\": {\"axis\": {\"line\": [[0, 0, 0], [0, 0, 1]]}}}]}\n");
  ASSERT_TRUE(l.world.world);
  EXPECT_EQ(l.rendered(), "");
  bool found = false;
  for (const auto& o : l.world.world->objects)
    if (o.name == "rod") found = o.find_attribute("axis") != nullptr;
  EXPECT_TRUE(found);
}

TEST(WorldEmbeddedGeometry, AProblemInTheBlockIsShownAtItsLineAndColumnInTheProblemFile) {
  Loaded l;
  load(l, kProblem +
              "; geometry:\n"
              "; {\"objects\": [{\"name\": \"rod\",\n"
              ";   \"attributes\": {\"axis\": {\"line\": [[0, 0, \"x\"], [0, 0, 1]]}}}]}\n");
  const std::string text = l.rendered();
  // Line 4 of p.pddl, the column of the "x" in the file (the ';' counts).
  EXPECT_NE(text.find("p.pddl:4:45: error: "), std::string::npos) << text;
  EXPECT_NE(text.find("[MD0611]"), std::string::npos) << text;
}

TEST(WorldEmbeddedGeometry, AnEmptyOrASecondBlockIsAnError) {
  Loaded empty;
  load(empty, kProblem + "; geometry:\n(define)\n");
  const std::string e = empty.rendered();
  EXPECT_NE(e.find("p.pddl:2:1: error: the '; geometry:' block is empty"), std::string::npos) << e;
  Loaded twice;
  load(twice, kProblem + "; geometry:\n; {}\n\n; geometry:\n; {}\n");
  const std::string t = twice.rendered();
  EXPECT_NE(t.find("p.pddl:5:1: error: a second '; geometry:' block (the first opens on line 2)"),
            std::string::npos)
      << t;
}

TEST(WorldEmbeddedGeometry, AGeometryFileGivenIsReadInsteadOfTheBlock) {
  source::SourceManager sm;
  diag::DiagnosticEngine diags;
  const std::string dir = ::testing::TempDir();
  const std::string problem_path = dir + "/mdesc-embedded.pddl";
  const std::string geometry_path = dir + "/mdesc-embedded.geometry.json";
  {
    std::FILE* f = std::fopen(problem_path.c_str(), "wb");
    ASSERT_TRUE(f);
    const std::string text = kProblem + "; geometry:\n; {\"objects\": [{\"name\": \"nobody\"}]}\n";
    std::fwrite(text.data(), 1, text.size(), f);
    std::fclose(f);
    f = std::fopen(geometry_path.c_str(), "wb");
    ASSERT_TRUE(f);
    const std::string g = "{\"objects\": [{\"name\": \"rod\"}]}\n";
    std::fwrite(g.data(), 1, g.size(), f);
    std::fclose(f);
  }
  LoadedWorld w = load_world(sm, problem_path, geometry_path, diags);
  report_issues(sm, w.issues, diags);
  // The block names an unknown object; read instead of it, the file names a known one.
  EXPECT_EQ(diag::render_text(sm, diags.diagnostics()), "");
  std::remove(problem_path.c_str());
  std::remove(geometry_path.c_str());
}

}  // namespace
}  // namespace mdesc::world
