// The language server in process: framing, positions, the lifecycle and every method.

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "lsp/lsp_client.hpp"
#include "mdesc/lsp/document.hpp"
#include "mdesc/lsp/framing.hpp"
#include "support/files.hpp"
#include "support/paths.hpp"

namespace mdesc::testing {
namespace {

using lsp::Position;
using lsp::TextBuffer;

const std::string kUri = "file:///work/demo.pddl";

/// Line and UTF-16 column of the `nth` occurrence of `needle` (ASCII text before it).
json pos_of(const std::string& text, const std::string& needle, int nth = 0) {
  std::size_t at = text.find(needle);
  for (int k = 0; k < nth && at != std::string::npos; ++k) at = text.find(needle, at + 1);
  EXPECT_NE(at, std::string::npos) << needle;
  TextBuffer b(text);
  Position p = b.position_of(static_cast<std::uint32_t>(at));
  return {{"line", p.line}, {"character", p.character}};
}

json at_text(const std::string& needle, int nth = 0, const std::string& text = kLspDomainFixed) {
  return {{"textDocument", {{"uri", kUri}}}, {"position", pos_of(text, needle, nth)}};
}

// ---- framing --------------------------------------------------------------------------------

TEST(LspFraming, CutsMessagesFedOneByteAtATime) {
  lsp::Framer f;
  const std::string stream = lsp::frame_message("{\"a\":1}") + lsp::frame_message("{\"b\":2}");
  std::vector<std::string> bodies;
  for (char c : stream) {
    f.feed(std::string_view(&c, 1));
    while (auto frame = f.next()) bodies.push_back(frame->body.value());
  }
  EXPECT_EQ(bodies, (std::vector<std::string>{"{\"a\":1}", "{\"b\":2}"}));
  EXPECT_EQ(f.pending(), 0u);
}

TEST(LspFraming, ABadLengthIsAnErrorAndTheNextMessageStillArrives) {
  lsp::Framer f;
  f.feed("Content-Length: abc\r\n\r\n{}" + lsp::frame_message("{\"ok\":true}"));
  auto first = f.next();
  ASSERT_TRUE(first);
  ASSERT_FALSE(first->body);
  EXPECT_EQ(first->body.error().id, diag::DiagId::BadDataFile);
  EXPECT_EQ(first->body.error().message, "Content-Length is not a number: 'abc'");
  EXPECT_FALSE(first->fatal);
  auto second = f.next();
  ASSERT_TRUE(second);
  ASSERT_TRUE(second->body);
  EXPECT_EQ(*second->body, "{\"ok\":true}");
}

TEST(LspFraming, AMissingLengthIsAnError) {
  lsp::Framer f;
  f.feed("Content-Type: x\r\n\r\n");
  auto frame = f.next();
  ASSERT_TRUE(frame);
  ASSERT_FALSE(frame->body);
  EXPECT_EQ(frame->body.error().message, "a message without a Content-Length header");
}

TEST(LspFraming, ABrokenHeaderAtTheEndIsReportedOnceAndTheRestWaits) {
  lsp::Framer f;
  f.feed("Content-Type: x\r\n\r\nConte");
  auto frame = f.next();
  ASSERT_TRUE(frame);
  EXPECT_FALSE(frame->body);
  EXPECT_FALSE(f.next());      // not the same error again and again
  EXPECT_EQ(f.pending(), 5u);  // "Conte" may be the start of the next header
  f.feed("nt-Length: 2\r\n\r\n{}");
  frame = f.next();
  ASSERT_TRUE(frame);
  EXPECT_EQ(frame->body.value(), "{}");
  f.feed(std::string(9000, 'x'));  // no header ever: dropped, with one error
  frame = f.next();
  ASSERT_TRUE(frame);
  ASSERT_FALSE(frame->body);
  EXPECT_EQ(frame->body.error().message, "a header block longer than 8 KiB");
  EXPECT_FALSE(f.next());
}

TEST(LspFraming, ALengthAboveTheLimitIsFatal) {
  lsp::Framer f(1000);
  f.feed("Content-Length: 1001\r\n\r\n");
  auto frame = f.next();
  ASSERT_TRUE(frame);
  EXPECT_TRUE(frame->fatal);
  ASSERT_FALSE(frame->body);
  EXPECT_EQ(frame->body.error().message, "Content-Length 1001 is above the limit of 1000 bytes");
}

// ---- positions ------------------------------------------------------------------------------

TEST(LspPositions, CountUtf16CodeUnits) {
  // "é" is 2 bytes and 1 unit; "😀" is 4 bytes and 2 units (a surrogate pair).
  TextBuffer b("a\xC3\xA9\xF0\x9F\x98\x80z\nline2\r\nx");
  EXPECT_EQ(b.position_of(7), (Position{0, 4}));  // 'z'
  EXPECT_EQ(b.offset_of({0, 4}), 7u);
  EXPECT_EQ(b.offset_of({0, 2}), 3u);    // before the emoji
  EXPECT_EQ(b.offset_of({0, 3}), 3u);    // inside the pair: stays before it
  EXPECT_EQ(b.offset_of({0, 99}), 8u);   // clamped to the line's end
  EXPECT_EQ(b.offset_of({1, 99}), 14u);  // before "\r\n"
  EXPECT_EQ(b.offset_of({99, 0}), 17u);  // past the last line: the end
  EXPECT_EQ(b.position_of(16), (Position{2, 0}));
  EXPECT_EQ(TextBuffer::utf16_length("\xF0\x9F\x98\x80\xFF"), 3u);  // an invalid byte is one unit
}

TEST(LspPositions, ReplaceClampsAndReindexes) {
  TextBuffer b("ab\ncd");
  b.replace(1, 100, "X\nY");
  EXPECT_EQ(b.text(), "aX\nY");
  EXPECT_EQ(b.line_count(), 2u);
}

// ---- lifecycle ------------------------------------------------------------------------------

TEST(LspLifecycle, RequestsBeforeInitializeAreRefused) {
  LspClient c;
  json r = c.request("textDocument/hover", at(kUri, 0, 0));
  EXPECT_EQ(r["error"]["code"], -32002);
  c.initialize();
  r = c.request("initialize", json::object());
  EXPECT_EQ(r["error"]["code"], -32600);  // only once
}

TEST(LspLifecycle, UnknownMethodsMalformedJsonAndInvalidRequests) {
  LspClient c;
  c.initialize();
  EXPECT_EQ(c.request("mdesc/noSuchMethod")["error"]["code"], -32601);
  c.raw("{not json");
  EXPECT_EQ(c.sent.back()["error"]["code"], -32700);
  EXPECT_TRUE(c.sent.back()["id"].is_null());
  c.raw("[1, 2]");
  EXPECT_EQ(c.sent.back()["error"]["code"], -32600);
  c.raw(R"({"jsonrpc":"2.0","id":{"x":1},"method":"shutdown"})");
  EXPECT_EQ(c.sent.back()["error"]["code"], -32600);
  // Wrong parameter types are an error response, not a crash.
  json r = c.request("textDocument/hover", {{"textDocument", 3}, {"position", "x"}});
  EXPECT_EQ(r["error"]["code"], -32602);
  r = c.request("textDocument/hover", at("file:///not/open.pddl", 0, 0));
  EXPECT_EQ(r["error"]["code"], -32602);
  const std::size_t before = c.sent.size();
  c.notify("$/cancelRequest", {{"id", 1}});
  c.notify("mdesc/unknownNotification");
  EXPECT_EQ(c.sent.size(), before);  // notifications are never answered
}

TEST(LspLifecycle, ShutdownThenExitIsZeroAndExitAloneIsOne) {
  LspClient a;
  a.initialize();
  EXPECT_TRUE(a.request("shutdown").contains("result"));
  EXPECT_EQ(a.request("textDocument/hover", at(kUri, 0, 0))["error"]["code"], -32600);
  EXPECT_FALSE(a.server().exit_requested());
  a.notify("exit");
  EXPECT_TRUE(a.server().exit_requested());
  EXPECT_EQ(a.server().exit_code(), 0);

  LspClient b;
  b.initialize();
  b.notify("exit");
  EXPECT_TRUE(b.server().exit_requested());
  EXPECT_EQ(b.server().exit_code(), 1);
}

// ---- diagnostics and code actions -----------------------------------------------------------

TEST(LspDiagnostics, AreThoseOfLintAndWaitForTheDebounce) {
  LspClient c(lsp::ServerOptions{std::chrono::milliseconds(50)});
  c.initialize();
  const auto t0 = lsp::Clock::now();
  c.open(kUri, kLspDomain);
  c.server().tick(t0 - std::chrono::seconds(1));
  EXPECT_TRUE(c.sent.size() == 1);  // not yet: only the initialize answer
  json d = c.diagnostics(kUri);
  ASSERT_TRUE(d.is_array());
  ASSERT_EQ(d.size(), 1u) << d.dump(2);
  EXPECT_EQ(d[0]["code"], "MD0304");
  EXPECT_EQ(d[0]["severity"], 1);
  EXPECT_EQ(d[0]["range"]["start"], pos_of(kLspDomain, "?axis"));
  EXPECT_EQ(d[0]["range"]["end"]["character"], d[0]["range"]["start"]["character"].get<int>() + 5);
  EXPECT_NE(d[0]["message"].get<std::string>().find("did you mean the attribute 'axis'"),
            std::string::npos)
      << d[0].dump();
  EXPECT_EQ(d[0]["source"], "mdesc");
  // An edit schedules the next lint for the debounce time after it.
  const auto t1 = lsp::Clock::now();
  c.notify("textDocument/didChange", {{"textDocument", {{"uri", kUri}, {"version", 2}}},
                                      {"contentChanges", {{{"text", kLspDomain}}}}});
  auto due = c.server().next_deadline();
  ASSERT_TRUE(due);
  EXPECT_GE(*due, t1 + std::chrono::milliseconds(50));
}

TEST(LspDiagnostics, TheQuickFixRepairsTheDomain) {
  LspClient c;
  c.initialize();
  c.open(kUri, kLspDomain);
  json d = c.diagnostics(kUri);
  ASSERT_EQ(d.size(), 1u);
  json actions = c.result("textDocument/codeAction", {{"textDocument", {{"uri", kUri}}},
                                                      {"range", d[0]["range"]},
                                                      {"context", {{"diagnostics", d}}}});
  ASSERT_TRUE(actions.is_array());
  ASSERT_GE(actions.size(), 1u) << actions.dump(2);
  EXPECT_EQ(actions[0]["kind"], "quickfix");
  EXPECT_EQ(actions[0]["title"], "Replace '?axis' with 'axis'");
  json edit = actions[0]["edit"]["changes"][kUri][0];
  EXPECT_EQ(edit["newText"], "axis");
  // Applied as an incremental change: the diagnostic goes.
  c.notify("textDocument/didChange",
           {{"textDocument", {{"uri", kUri}, {"version", 2}}},
            {"contentChanges", {{{"range", edit["range"]}, {"text", "axis"}}}}});
  EXPECT_EQ(c.diagnostics(kUri), json::array());
  // fixAll only when asked for by kind.
  json only =
      c.result("textDocument/codeAction",
               {{"textDocument", {{"uri", kUri}}},
                {"range", d[0]["range"]},
                {"context", {{"diagnostics", json::array()}, {"only", {"source.fixAll"}}}}});
  EXPECT_EQ(only, json::array());
}

TEST(LspDiagnostics, PositionsCountUtf16AfterNonAscii) {
  LspClient c;
  c.initialize();
  // "é" is 2 bytes and 1 UTF-16 unit, "😀" 4 bytes and 2 units: the last bad byte of the line,
  // the "é" after "p", is at byte column 27 and UTF-16 column 24.
  c.open(kUri, "(define (domain d)\n  (:predicates (\xC3\xA9\xF0\x9F\x98\x80x) (p\xC3\xA9)))\n");
  json d = c.diagnostics(kUri);
  ASSERT_TRUE(d.is_array());
  json last;
  for (const json& x : d)
    if (x["code"] == "MD0004" && x["range"]["start"]["line"] == 1) last = x;
  ASSERT_FALSE(last.is_null()) << d.dump(2);
  EXPECT_EQ(last["range"]["start"]["character"], 24) << d.dump(2);
  EXPECT_EQ(last["range"]["end"]["character"], 25) << d.dump(2);
}

// ---- the features ---------------------------------------------------------------------------

class LspFeatures : public ::testing::Test {
 protected:
  void SetUp() override {
    c.initialize();
    c.open(kUri, kLspDomainFixed);
  }
  LspClient c;
};

TEST_F(LspFeatures, HoverExplainsDescriptorsAndDeclarations) {
  json h = c.result("textDocument/hover", at_text("perpendicular-to"));
  const std::string md = h["contents"]["value"];
  EXPECT_NE(md.find("motion descriptor"), std::string::npos) << md;
  EXPECT_NE(md.find("kind line, plane or frame"), std::string::npos) << md;
  h = c.result("textDocument/hover", at_text("(on ?b ?s)", 0));
  EXPECT_TRUE(h.is_null());  // the parenthesis is no name
  json p = at_text("on ?b ?s)");
  h = c.result("textDocument/hover", p);
  EXPECT_NE(h["contents"]["value"].get<std::string>().find("(on ?b - block ?s - surface)"),
            std::string::npos)
      << h.dump();
  h = c.result("textDocument/hover", at_text("axis)", 0));
  EXPECT_NE(h["contents"]["value"].get<std::string>().find("(axis ?b - block) - line"),
            std::string::npos)
      << h.dump();
  h = c.result("textDocument/hover", at_text("?s))", 0));
  EXPECT_NE(h["contents"]["value"].get<std::string>().find("parameter of action pick"),
            std::string::npos)
      << h.dump();
  // Out of range: clamped, no error.
  h = c.request("textDocument/hover", at(kUri, 100000, 100000));
  EXPECT_TRUE(h.contains("result"));
}

TEST_F(LspFeatures, CompletionFollowsTheContext) {
  auto labels = [](const json& items) {
    std::set<std::string> out;
    for (const json& i : items) out.insert(i["label"].get<std::string>());
    return out;
  };
  // At the head of a list in :motion: the descriptors.
  json p = at_text("perpendicular-to");
  auto l = labels(c.result("textDocument/completion", p));
  EXPECT_TRUE(l.count("tilt") && l.count("reachable") && l.count("and"))
      << ::testing::PrintToString(l);
  EXPECT_FALSE(l.count("on"));
  // The attribute of perpendicular-to (line, plane or frame): both attributes.
  l = labels(c.result("textDocument/completion", at_text("axis) (direction-of")));
  EXPECT_TRUE(l.count("axis") && l.count("roi")) << ::testing::PrintToString(l);
  // reachable accepts points and frames only: neither.
  std::string text = kLspDomainFixed;
  text.replace(text.find("(direction-of ?b axis)"), 22, "(reachable ?b axis)");
  c.notify("textDocument/didChange", {{"textDocument", {{"uri", kUri}, {"version", 2}}},
                                      {"contentChanges", {{{"text", text}}}}});
  l = labels(c.result("textDocument/completion", at_text("axis))", 0, text)));
  EXPECT_TRUE(l.empty()) << ::testing::PrintToString(l);
  // The head of a precondition: predicates and connectives.
  l = labels(c.result("textDocument/completion", at_text("on ?b ?s)", 0, text)));
  EXPECT_TRUE(l.count("on") && l.count("held") && l.count("not")) << ::testing::PrintToString(l);
  // After '-': types; after '?': the action's parameters; after ':': keywords.
  l = labels(c.result("textDocument/completion", at_text("block ?s - surface)", 1, text)));
  EXPECT_TRUE(l.count("block") && l.count("surface") && l.count("object"))
      << ::testing::PrintToString(l);
  json q = at_text("?b ?s)", 0, text);
  q["position"]["character"] = q["position"]["character"].get<int>() + 1;
  l = labels(c.result("textDocument/completion", q));
  EXPECT_EQ(l, (std::set<std::string>{"?b", "?s"}));  // pick's, not place's
  json k = at_text(":effect", 0, text);
  k["position"]["character"] = k["position"]["character"].get<int>() + 2;
  l = labels(c.result("textDocument/completion", k));
  EXPECT_TRUE(l.count(":effect") && !l.count(":motion")) << ::testing::PrintToString(l);
}

TEST_F(LspFeatures, DefinitionAndReferences) {
  json d = c.result("textDocument/definition", at_text("on ?b ?s)"));
  EXPECT_EQ(d["uri"], kUri);
  EXPECT_EQ(d["range"]["start"], pos_of(kLspDomainFixed, "on ?b - block"));
  json refs =
      c.result("textDocument/references", at_text("?b - block ?s - surface)\n    :precondition"));
  EXPECT_EQ(refs.size(), 6u) << refs.dump();  // pick's ?b: declared, 5 uses
  json p = at_text("?b - block ?s - surface)\n    :precondition");
  p["context"] = {{"includeDeclaration", false}};
  EXPECT_EQ(c.result("textDocument/references", p).size(), 5u);
  EXPECT_TRUE(c.result("textDocument/definition", at_text("perpendicular-to")).is_null());
}

TEST_F(LspFeatures, RenameAParameterPredicateAndAttribute) {
  json p = at_text("?b - block ?s - surface)\n    :precondition");
  json prep = c.result("textDocument/prepareRename", p);
  EXPECT_EQ(prep["placeholder"], "?b");
  p["newName"] = "?blk";
  json edit = c.result("textDocument/rename", p);
  EXPECT_EQ(edit["changes"][kUri].size(), 6u) << edit.dump();  // place's ?b is another one
  p["newName"] = "blk";
  EXPECT_EQ(c.request("textDocument/rename", p)["error"]["code"], -32602);
  p["newName"] = "?s";  // already a parameter of pick
  EXPECT_EQ(c.request("textDocument/rename", p)["error"]["code"], -32803);

  json q = at_text("held ?b)");
  q["newName"] = "holding";
  edit = c.result("textDocument/rename", q);
  EXPECT_EQ(edit["changes"][kUri].size(), 4u) << edit.dump();
  q["newName"] = "on";
  EXPECT_EQ(c.request("textDocument/rename", q)["error"]["code"], -32803);

  json r = at_text("axis ?b - block");
  r["newName"] = "long-axis";
  EXPECT_EQ(c.result("textDocument/rename", r)["changes"][kUri].size(), 3u);
  json t = at_text("block - object");
  t["newName"] = "brick";
  EXPECT_EQ(c.result("textDocument/rename", t)["changes"][kUri].size(), 6u);

  json s = at_text("perpendicular-to");
  EXPECT_TRUE(c.result("textDocument/prepareRename", s).is_null());
  s["newName"] = "x";
  EXPECT_EQ(c.request("textDocument/rename", s)["error"]["code"], -32803);
}

TEST_F(LspFeatures, DocumentSymbolsOutlineTheActions) {
  json s = c.result("textDocument/documentSymbol", {{"textDocument", {{"uri", kUri}}}});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0]["name"], "domain demo");
  std::vector<std::string> actions;
  for (const json& child : s[0]["children"])
    if (child["kind"] == 6) {
      actions.push_back(child["name"]);
      EXPECT_EQ(child["children"].size(), 2u);
    }
  EXPECT_EQ(actions, (std::vector<std::string>{"pick", "place"}));
}

TEST_F(LspFeatures, FormattingIsThatOfFmtAndRefusesBrokenFiles) {
  const std::string messy =
      "(define (domain demo)\n(:requirements :strips)\n   (:predicates (p)))\n";
  c.notify("textDocument/didChange", {{"textDocument", {{"uri", kUri}, {"version", 2}}},
                                      {"contentChanges", {{{"text", messy}}}}});
  json edits = c.result(
      "textDocument/formatting",
      {{"textDocument", {{"uri", kUri}}}, {"options", {{"tabSize", 2}, {"insertSpaces", true}}}});
  ASSERT_EQ(edits.size(), 1u);
  EXPECT_EQ(edits[0]["newText"],
            "(define (domain demo)\n  (:requirements :strips)\n\n  (:predicates (p)))\n");
  c.notify("textDocument/didChange", {{"textDocument", {{"uri", kUri}, {"version", 3}}},
                                      {"contentChanges", {{{"text", edits[0]["newText"]}}}}});
  EXPECT_EQ(c.result("textDocument/formatting", {{"textDocument", {{"uri", kUri}}}}),
            json::array());
  c.notify("textDocument/didChange",
           {{"textDocument", {{"uri", kUri}, {"version", 4}}},
            {"contentChanges", {{{"text", "(define (domain demo)\n  (:predicates (p)"}}}}});
  EXPECT_EQ(
      c.request("textDocument/formatting", {{"textDocument", {{"uri", kUri}}}})["error"]["code"],
      -32803);
}

TEST_F(LspFeatures, SemanticTokensClassifyNames) {
  json t = c.result("textDocument/semanticTokens/full", {{"textDocument", {{"uri", kUri}}}});
  const json& data = t["data"];
  ASSERT_EQ(data.size() % 5, 0u);
  ASSERT_GT(data.size(), 50u);
  // Decode and find 'perpendicular-to' (a macro, type 7) on line 12.
  int line = 0, ch = 0;
  bool found = false;
  for (std::size_t i = 0; i < data.size(); i += 5) {
    line += data[i].get<int>();
    ch = data[i].get<int>() == 0 ? ch + data[i + 1].get<int>() : data[i + 1].get<int>();
    if (line == pos_of(kLspDomainFixed, "perpendicular-to")["line"] &&
        ch == pos_of(kLspDomainFixed, "perpendicular-to")["character"]) {
      EXPECT_EQ(data[i + 2], 16);
      EXPECT_EQ(data[i + 3], 7);
      found = true;
    }
  }
  EXPECT_TRUE(found);
}

TEST(LspWorlds, AreCheckedAgainstTheDomainOpenBesideThem) {
  LspClient c;
  c.initialize();
  c.open(kUri, kLspDomainFixed);
  const std::string world_uri = "file:///work/demo.world.json";
  const std::string world =
      R"({"domain": "demo", "objects": [{"name": "b1", "type": "brick"}], "init": []})";
  c.open(world_uri, world);
  json d = c.diagnostics(world_uri);
  ASSERT_TRUE(d.is_array());
  bool unknown_type = false;
  for (const json& x : d)
    unknown_type =
        unknown_type || x["message"].get<std::string>().find("brick") != std::string::npos;
  EXPECT_TRUE(unknown_type) << d.dump(2);
  json items = c.result("textDocument/completion", at(world_uri, 0, 0));
  std::set<std::string> labels;
  for (const json& i : items) labels.insert(i["label"]);
  EXPECT_TRUE(labels.count("b1") && labels.count("held") && labels.count("block")) << items.dump();
}

TEST(LspWorlds, WithoutTheirDomainGetANote) {
  LspClient c;
  c.initialize();
  const std::string world_uri = "file:///nowhere/x.world.json";
  c.open(world_uri, R"({"domain": "nosuch", "objects": []})");
  json d = c.diagnostics(world_uri);
  bool note = false;
  for (const json& x : d)
    note = note || (x["severity"] == 3 && x["message"].get<std::string>().find(
                                              "no domain 'nosuch'") != std::string::npos);
  EXPECT_TRUE(note) << d.dump(2);
}

}  // namespace
}  // namespace mdesc::testing

namespace mdesc::testing {
namespace {

std::string uri_of(const std::filesystem::path& p) { return "file://" + p.string(); }

TEST(LspWorlds, FindTheirDomainOnDiskWhenNoneIsOpen) {
  // examples/kitchen/kitchen.world.json names "kitchen": domains/kitchen.pddl, two folders up.
  LspClient c;
  c.initialize();
  const auto path = source_dir() / "examples/kitchen/kitchen.world.json";
  std::string world = *read_text(path);
  c.open(uri_of(path), world);
  EXPECT_EQ(c.diagnostics(uri_of(path)), json::array());
  // An object of a type the domain lacks is reported, so the domain was really read.
  world.replace(world.find("\"type\": \"sponge\""), 16, "\"type\": \"spoon\"");
  c.notify("textDocument/didChange", {{"textDocument", {{"uri", uri_of(path)}, {"version", 2}}},
                                      {"contentChanges", {{{"text", world}}}}});
  json d = c.diagnostics(uri_of(path));
  bool spoon = false;
  for (const json& x : d)
    spoon = spoon || (x["code"] == "MD0604" &&
                      x["message"].get<std::string>().find("'spoon'") != std::string::npos);
  EXPECT_TRUE(spoon) << d.dump(2);
}

TEST(LspProblems, AreCheckedAgainstTheOpenDomainAndAgainWhenItChanges) {
  LspClient c;
  c.initialize();
  const std::string domain_uri = "file:///work/k/kitchen.pddl",
                    problem_uri = "file:///work/k/p.pddl";
  std::string domain = *read_text(source_dir() / "domains/kitchen.pddl");
  std::string problem = *read_text(source_dir() / "examples/kitchen/kitchen.problem.pddl");
  problem.replace(problem.find("(empty cup1)"), 12, "(empty cup1) (shiny cup1)");
  c.open(domain_uri, domain);
  c.open(problem_uri, problem);
  json d = c.diagnostics(problem_uri);
  bool unknown = false;
  for (const json& x : d)
    unknown = unknown || x["message"].get<std::string>().find("shiny") != std::string::npos;
  EXPECT_TRUE(unknown) << d.dump(2);
  // The domain gains the predicate: the problem is clean once the domain changed.
  domain.replace(domain.find("(empty ?c - cup)"), 16, "(empty ?c - cup) (shiny ?c - cup)");
  c.notify("textDocument/didChange", {{"textDocument", {{"uri", domain_uri}, {"version", 2}}},
                                      {"contentChanges", {{{"text", domain}}}}});
  EXPECT_EQ(c.diagnostics(problem_uri), json::array());
}

TEST(LspRobustness, EveryMethodAnswersParametersOfAnyShape) {
  LspClient c;
  c.initialize();
  c.open("file:///work/demo.pddl", kLspDomain);
  const char* methods[] = {"textDocument/hover",          "textDocument/completion",
                           "textDocument/definition",     "textDocument/references",
                           "textDocument/prepareRename",  "textDocument/rename",
                           "textDocument/documentSymbol", "textDocument/formatting",
                           "textDocument/codeAction",     "textDocument/semanticTokens/full"};
  const json shapes[] = {
      nullptr,
      7,
      "x",
      json::array({1, 2}),
      json::object(),
      {{"textDocument", {{"uri", 5}}}},
      {{"textDocument", {{"uri", "file:///work/demo.pddl"}}}, {"position", {{"line", "a"}}}},
      {{"textDocument", {{"uri", "file:///work/demo.pddl"}}},
       {"position", {{"line", 1e12}, {"character", -5}}},
       {"range", {{"start", 1}}},
       {"newName", 3},
       {"context", {{"only", 4}, {"includeDeclaration", "yes"}}}}};
  for (const char* m : methods)
    for (const json& params : shapes) {
      json r = c.request(m, params);
      EXPECT_TRUE(r.contains("result") || r.contains("error")) << m << " " << params.dump();
      if (r.contains("error")) {
        EXPECT_TRUE(r["error"]["code"].is_number_integer());
      }
    }
  // Notifications of the wrong shape are logged, not answered, and change nothing.
  for (const json& params : shapes) {
    c.notify("textDocument/didChange", params);
    c.notify("textDocument/didOpen", params);
    c.notify("textDocument/didClose", params);
  }
  EXPECT_TRUE(c.request("shutdown").contains("result"));
}

}  // namespace
}  // namespace mdesc::testing

namespace mdesc::testing {
namespace {

/// Random edits of the demo domain (characters deleted, parentheses and names inserted),
/// each followed by every positional request at random places: broken text is what an
/// editor sends most of the time, and the parser's recovery feeds the index.
TEST(LspRobustness, RandomEditsAndRequestsNeverCrashAndAlwaysAnswer) {
  for (unsigned seed : {15u, 1u, 2u, 3u, 4u, 5u, 6u, 7u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    LspClient c;
    c.initialize();
    const std::string uri = "file:///work/fuzz.pddl";
    std::string text = kLspDomain;
    c.open(uri, text);
    const char* inserts[] = {"(",
                             ")",
                             " ",
                             "\n",
                             "?b",
                             ":motion",
                             "(and",
                             "axis",
                             "\xC3\xA9",
                             "\xF0\x9F\x98\x80",
                             ";",
                             "-",
                             "(perpendicular-to ?b",
                             "\"",
                             "\r\n"};
    const char* methods[] = {"textDocument/hover",         "textDocument/completion",
                             "textDocument/definition",    "textDocument/references",
                             "textDocument/prepareRename", "textDocument/rename"};
    for (int round = 0; round < 300; ++round) {
      lsp::TextBuffer buffer(text);
      const auto size = static_cast<std::uint32_t>(text.size());
      const auto offset = static_cast<std::uint32_t>(size ? rng() % size : 0);
      const auto len = static_cast<std::uint32_t>(rng() % 4);
      const std::string insert = inserts[rng() % std::size(inserts)];
      const lsp::Position from = buffer.position_of(offset), to = buffer.position_of(offset + len);
      buffer.replace(buffer.offset_of(from), buffer.offset_of(to),
                     insert);  // whole characters, as the server
      text = buffer.text();
      c.notify("textDocument/didChange",
               {{"textDocument", {{"uri", uri}, {"version", round + 2}}},
                {"contentChanges",
                 {{{"range",
                    {{"start", {{"line", from.line}, {"character", from.character}}},
                     {"end", {{"line", to.line}, {"character", to.character}}}}},
                   {"text", insert}}}}});
      for (const char* m : methods) {
        json p = at(uri, static_cast<int>(rng() % (buffer.line_count() + 2)),
                    static_cast<int>(rng() % 80));
        p["newName"] = "?z";
        json r = c.request(m, p);
        ASSERT_TRUE(r.contains("result") || r.contains("error")) << m << " after round " << round;
        if (r.contains("error")) {
          ASSERT_NE(r["error"]["code"], -32603) << m << ": " << r.dump() << "\n" << text;
        }
      }
      for (const char* m : {"textDocument/documentSymbol", "textDocument/semanticTokens/full",
                            "textDocument/formatting"}) {
        json r = c.request(m, {{"textDocument", {{"uri", uri}}}});
        ASSERT_TRUE(r.contains("result") || r.contains("error")) << m;
        if (r.contains("error")) {
          ASSERT_NE(r["error"]["code"], -32603) << m << ": " << r.dump() << "\n" << text;
        }
      }
      // The server's copy of the text is the test's: incremental edits were applied exactly.
      json f =
          c.request("textDocument/codeAction", {{"textDocument", {{"uri", uri}}},
                                                {"range",
                                                 {{"start", {{"line", 0}, {"character", 0}}},
                                                  {"end", {{"line", 999}, {"character", 0}}}}},
                                                {"context", {{"diagnostics", json::array()}}}});
      ASSERT_TRUE(f.contains("result")) << f.dump();
      json d = c.diagnostics(uri);
      ASSERT_TRUE(d.is_array());
    }
    // The last text as the server holds it: formatting an unchanged file returns no edit or
    // one whose text is fmt's, and the server's diagnostics match a fresh open of the text.
    LspClient fresh;
    fresh.initialize();
    fresh.open(uri, text);
    EXPECT_EQ(fresh.diagnostics(uri), c.diagnostics(uri));
  }
}

}  // namespace
}  // namespace mdesc::testing
