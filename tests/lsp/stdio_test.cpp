// `mdesc lsp` as a process on pipes: every method answered over stdio, and a client that
// misbehaves (bad headers, bad JSON, unknown methods, requests out of order, positions out of
// range, a message too large, input that ends) never crashes the server, which exits 0 or 1
// as LSP 3.17 says.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "lsp/lsp_client.hpp"
#include "mdesc/lsp/framing.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace mdesc::testing {
namespace {

const std::string kUri = "file:///tmp/stdio-demo.pddl";

std::string msg(const json& j) { return lsp::frame_message(j.dump()); }
std::string req(int id, const std::string& method, json params = json::object()) {
  return msg({{"jsonrpc", "2.0"}, {"id", id}, {"method", method}, {"params", params}});
}
std::string note(const std::string& method, json params = json::object()) {
  return msg({{"jsonrpc", "2.0"}, {"method", method}, {"params", params}});
}
std::string init() {
  return req(1, "initialize",
             {{"processId", nullptr}, {"rootUri", nullptr}, {"capabilities", json::object()}}) +
         note("initialized");
}
std::string open_demo() {
  return note("textDocument/didOpen",
              {{"textDocument",
                {{"uri", kUri}, {"languageId", "pddl"}, {"version", 1}, {"text", kLspDomain}}}});
}
std::string end() { return req(999, "shutdown") + note("exit"); }

struct Session {
  ProcessResult process;
  std::vector<json> messages;
  /// The response to request `id`.
  json response(int id) const {
    for (const json& m : messages)
      if (m.contains("id") && m["id"] == id && !m.contains("method")) return m;
    return json{{"missing", id}};
  }
};

Session run(const std::string& input, std::vector<std::string> extra = {},
            bool close_stdin = false) {
  std::vector<std::string> argv{mdesc_binary().string(), "lsp"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  ProcessOptions o;
  o.stdin_text = input;
  o.close_stdin = close_stdin;
  o.timeout = std::chrono::milliseconds(20000);
  Session s;
  s.process = run_process(argv, o);
  lsp::Framer f;
  f.feed(s.process.out);
  while (auto frame = f.next()) {
    EXPECT_TRUE(frame->body) << "the server wrote a bad header: " << frame->body.error().message;
    if (frame->body) s.messages.push_back(json::parse(*frame->body));
  }
  EXPECT_EQ(f.pending(), 0u) << "a partial message at the end of the output";
  EXPECT_EQ(s.process.signal, 0) << s.process.err;
  EXPECT_FALSE(s.process.timed_out);
  return s;
}

json pos(int line, int character) {
  return {{"textDocument", {{"uri", kUri}}},
          {"position", {{"line", line}, {"character", character}}}};
}

TEST(LspStdio, EveryMethodIsAnswered) {
  json rename = pos(10, 23);  // ?b in pick's precondition
  rename["newName"] = "?x";
  json refs = pos(10, 23);
  refs["context"] = {{"includeDeclaration", true}};
  json action = {
      {"textDocument", {{"uri", kUri}}},
      {"range",
       {{"start", {{"line", 12}, {"character", 0}}}, {"end", {{"line", 12}, {"character", 80}}}}},
      {"context", {{"diagnostics", json::array()}}}};
  json doc = {{"textDocument", {{"uri", kUri}}}};
  Session s =
      run(init() + open_demo() + req(2, "textDocument/hover", pos(12, 20)) +
          req(3, "textDocument/completion", pos(12, 18)) +
          req(4, "textDocument/definition", pos(10, 20)) + req(5, "textDocument/references", refs) +
          req(6, "textDocument/prepareRename", pos(10, 23)) +
          req(7, "textDocument/rename", rename) + req(8, "textDocument/documentSymbol", doc) +
          req(9, "textDocument/formatting", doc) + req(10, "textDocument/codeAction", action) +
          req(11, "textDocument/semanticTokens/full", doc) + end());
  EXPECT_EQ(s.process.exit_code, 0) << s.process.err;
  const json caps = s.response(1)["result"]["capabilities"];
  EXPECT_EQ(caps["textDocumentSync"]["change"], 2);
  EXPECT_EQ(caps["positionEncoding"], "utf-16");
  EXPECT_NE(
      s.response(2)["result"]["contents"]["value"].get<std::string>().find("perpendicular-to"),
      std::string::npos);
  EXPECT_GE(s.response(3)["result"].size(), 8u);
  EXPECT_EQ(s.response(4)["result"]["range"]["start"]["line"], 4);
  EXPECT_EQ(s.response(5)["result"].size(), 6u);
  EXPECT_EQ(s.response(6)["result"]["placeholder"], "?b");
  EXPECT_EQ(s.response(7)["result"]["changes"][kUri].size(), 6u);
  EXPECT_EQ(s.response(8)["result"][0]["name"], "domain demo");
  EXPECT_TRUE(s.response(9)["result"].is_array());
  EXPECT_EQ(s.response(10)["result"][0]["kind"], "quickfix");
  EXPECT_GT(s.response(11)["result"]["data"].size(), 0u);
  EXPECT_TRUE(s.response(999).contains("result"));
}

TEST(LspStdio, BadInputGetsErrorsAndTheServerGoesOn) {
  const std::string bad_length = "Content-Length: twelve\r\n\r\n{}";
  const std::string not_json = lsp::frame_message("{\"jsonrpc\": \"2.0\", \"id\": 5, ");
  const std::string no_header = "Content-Type: application/json\r\n\r\n";
  const std::string binary = lsp::frame_message(std::string("\x00\xff\xfe{", 4));
  Session s =
      run(req(2, "textDocument/hover", pos(0, 0)) + init() + bad_length + not_json + no_header +
          binary + req(3, "mdesc/unknown") + req(4, "textDocument/hover", pos(0, 0)) + open_demo() +
          req(5, "textDocument/hover", pos(123456, 99999)) +
          req(6, "textDocument/completion", pos(-1, 0)) +
          note("textDocument/didChange", {{"textDocument", {{"uri", kUri}, {"version", 2}}},
                                          {"contentChanges",
                                           {{{"range",
                                              {{"start", {{"line", 900}, {"character", 0}}},
                                               {"end", {{"line", 901}, {"character", 5}}}}},
                                             {"text", "; appended"}}}}}) +
          req(7, "textDocument/definition", pos(12, 200)) + end());
  EXPECT_EQ(s.process.exit_code, 0) << s.process.err;
  EXPECT_EQ(s.response(2)["error"]["code"], -32002);  // before initialize
  int parse_errors = 0;
  for (const json& m : s.messages)
    if (m.contains("error") && m["id"].is_null() && m["error"]["code"] == -32700) ++parse_errors;
  EXPECT_EQ(parse_errors, 4);  // the bad length, the JSON, the header without length, the bytes
  EXPECT_EQ(s.response(3)["error"]["code"], -32601);
  EXPECT_EQ(s.response(4)["error"]["code"], -32602);  // not open
  EXPECT_TRUE(s.response(5).contains("result"));
  EXPECT_EQ(s.response(6)["error"]["code"], -32602);
  EXPECT_TRUE(s.response(7).contains("result"));
}

TEST(LspStdio, ExitCodesFollowTheSpec) {
  EXPECT_EQ(run(init() + end()).process.exit_code, 0);
  EXPECT_EQ(run(init() + note("exit")).process.exit_code, 1);        // exit without shutdown
  EXPECT_EQ(run(init() + open_demo()).process.exit_code, 1);         // input ends
  EXPECT_EQ(run(init() + req(2, "shutdown")).process.exit_code, 0);  // ends after shutdown
  Session after =
      run(init() + req(2, "shutdown") + req(3, "textDocument/hover", pos(0, 0)) + note("exit"));
  EXPECT_EQ(after.process.exit_code, 0);
  EXPECT_EQ(after.response(3)["error"]["code"], -32600);
  // Nothing after exit is read.
  Session gone = run(init() + end() + req(4, "shutdown"));
  EXPECT_EQ(gone.response(4)["missing"], 4);
}

TEST(LspStdio, AClosedInputEndsTheServerCleanly) {
  Session s = run("", {}, /*close_stdin=*/true);
  EXPECT_EQ(s.process.exit_code, 1);
  EXPECT_TRUE(s.messages.empty());
  Session half = run(init() + "Content-Length: 100\r\n\r\n{\"jsonrpc\"");  // ends mid-message
  EXPECT_EQ(half.process.exit_code, 1);
}

TEST(LspStdio, AReaderThatGoesAwayEndsTheServerWithoutASignal) {
  // The client reads 10 bytes of the answers and closes its end: the server's next writes
  // fail (EPIPE, not SIGPIPE) and it exits 1, as the session did not shut down.
  std::string many;
  for (int id = 2; id < 200; ++id) many += req(id, "textDocument/hover", pos(12, 20));
  std::vector<std::string> argv{"/bin/bash", "-c",
                                "{ printf '%s' \"$A\"; sleep 1; printf '%s' \"$B\"; sleep 1; } | "
                                "\"$M\" lsp | head -c 10 >/dev/null;"
                                " echo \"status ${PIPESTATUS[1]}\""};
  ProcessOptions o;
  o.env = {{"A", init() + open_demo()}, {"B", many}, {"M", mdesc_binary().string()}};
  ProcessResult p = run_process(argv, o);
  EXPECT_EQ(p.out, "status 1\n") << p.err;
}

TEST(LspStdio, AMessageAboveTheLimitStopsTheServer) {
  Session s = run(init() + "Content-Length: 2097152\r\n\r\n", {"--max-message-mib", "1"});
  EXPECT_EQ(s.process.exit_code, 1);
  EXPECT_NE(s.process.err.find("above the limit"), std::string::npos) << s.process.err;
}

TEST(LspStdio, DiagnosticsArePublishedOnceTheInputIsIdle) {
  // Without `exit` the server waits for input; the test's input ends only after the pipe is
  // drained, so diagnostics come when the debounce runs out before EOF is seen... which a
  // pipe closed at once does not allow. Keep the process alive with a slow writer instead:
  // the shell sleeps, then ends the session.
  const std::string input = init() + open_demo();
  const std::string finish = end();
  std::vector<std::string> argv{
      "/bin/sh", "-c", "{ printf '%s' \"$A\"; sleep 1; printf '%s' \"$B\"; } | \"$M\" lsp"};
  ProcessOptions o;
  o.env = {{"A", input}, {"B", finish}, {"M", mdesc_binary().string()}};
  ProcessResult p = run_process(argv, o);
  EXPECT_EQ(p.exit_code, 0) << p.err;
  lsp::Framer f;
  f.feed(p.out);
  bool published = false;
  while (auto frame = f.next()) {
    json m = json::parse(frame->body.value());
    if (m.value("method", "") == "textDocument/publishDiagnostics") {
      published = true;
      ASSERT_EQ(m["params"]["diagnostics"].size(), 1u) << m.dump();
      EXPECT_EQ(m["params"]["diagnostics"][0]["code"], "MD0304");
    }
  }
  EXPECT_TRUE(published) << p.out;
}

}  // namespace
}  // namespace mdesc::testing
