// The server on descriptors (mdesc/lsp/stdio.hpp), in process: input written to a pipe
// beforehand, answers collected in a file. The process-level tests (stdio_test.cpp) run the
// same loop through `mdesc lsp`.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "mdesc/lsp/framing.hpp"
#include "mdesc/lsp/stdio.hpp"

namespace mdesc::lsp {
namespace {

using nlohmann::json;

std::string message(const json& j) { return frame_message(j.dump()); }
std::string request(int id, const std::string& method, json params = json::object()) {
  return message({{"jsonrpc", "2.0"}, {"id", id}, {"method", method}, {"params", params}});
}
std::string notification(const std::string& method) {
  return message({{"jsonrpc", "2.0"}, {"method", method}, {"params", json::object()}});
}
std::string initialize() {
  return request(1, "initialize",
                 {{"processId", nullptr}, {"rootUri", nullptr}, {"capabilities", json::object()}}) +
         notification("initialized");
}

struct Served {
  diag::Expected<int> outcome = 0;
  std::string out;
};

/// Serves `input` (then the end of input) with the answers going to a temporary file.
Served serve(const std::string& input, StdioOptions options = {}) {
  int in[2];
  EXPECT_EQ(::pipe(in), 0);
  EXPECT_EQ(::write(in[1], input.data(), input.size()), static_cast<ssize_t>(input.size()));
  ::close(in[1]);
  std::FILE* out = std::tmpfile();
  Served s;
  s.outcome = serve_stdio(in[0], ::fileno(out), options);
  ::close(in[0]);
  std::rewind(out);
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, out)) > 0;) s.out.append(buf, n);
  std::fclose(out);
  return s;
}

TEST(LspServe, ShutdownAndExitEndWithZeroAndEveryAnswerFramed) {
  const Served s =
      serve(initialize() + request(2, "shutdown") + notification("exit") + request(3, "shutdown"));
  ASSERT_TRUE(s.outcome) << s.outcome.error().message;
  EXPECT_EQ(*s.outcome, 0);
  EXPECT_EQ(s.out.rfind("Content-Length: ", 0), 0u) << s.out;
  EXPECT_NE(s.out.find("\"capabilities\""), std::string::npos) << s.out;
  // Nothing is read after `exit`: request 3 gets no answer.
  EXPECT_EQ(s.out.find("\"id\":3"), std::string::npos) << s.out;
}

TEST(LspServe, InputThatEndsWithoutExitEndsWithOne) {
  const Served s = serve(initialize());
  ASSERT_TRUE(s.outcome) << s.outcome.error().message;
  EXPECT_EQ(*s.outcome, 1);
}

TEST(LspServe, AMessageAboveTheLimitStopsTheServerWithTheReason) {
  StdioOptions options;
  options.max_message_bytes = 1024;
  const Served s = serve(initialize() + "Content-Length: 4096\r\n\r\n", options);
  ASSERT_FALSE(s.outcome);
  EXPECT_EQ(s.outcome.error().id, diag::DiagId::BadDataFile);
  EXPECT_EQ(s.outcome.error().message,
            "Content-Length 4096 is above the limit of 1024 bytes; the server stops");
}

TEST(LspServe, AReaderThatGoesAwayEndsTheServer) {
  auto old = std::signal(SIGPIPE, SIG_IGN);
  int in[2], out[2];
  ASSERT_EQ(::pipe(in), 0);
  ASSERT_EQ(::pipe(out), 0);
  ::close(out[0]);
  const std::string input = initialize();  // the answer cannot be written: the server ends
  ASSERT_EQ(::write(in[1], input.data(), input.size()), static_cast<ssize_t>(input.size()));
  const diag::Expected<int> o = serve_stdio(in[0], out[1], {});
  ASSERT_TRUE(o) << o.error().message;
  EXPECT_EQ(*o, 1);
  for (int fd : {in[0], in[1], out[1]}) ::close(fd);
  std::signal(SIGPIPE, old);
}

}  // namespace
}  // namespace mdesc::lsp
