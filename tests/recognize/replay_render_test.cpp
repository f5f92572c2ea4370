// A replay error as the commands print it (render_replay_error, mdesc/recognize/replay.hpp):
// at its line in the renderer's style, or as one escaped line when it is about no line.

#include <gtest/gtest.h>

#include <string>

#include "mdesc/recognize/replay.hpp"

namespace mdesc::recognize {
namespace {

TEST(RecognizeReplayRender, AnErrorAtALineShowsTheLineAndItsCode) {
  ReplayError e;
  e.file = "run.trace.ndjson";
  e.line = 2;
  e.column = 1;
  e.message = "the sample goes back in time";
  e.text = R"({"t":-1,"position":[0,0,0],"linear":[0,0,0]})";
  const std::string text = render_replay_error(e, /*color=*/false);
  EXPECT_NE(text.find("run.trace.ndjson:2:1: error: the sample goes back in time"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("[MD07"), std::string::npos) << text;
  EXPECT_NE(text.find(e.text), std::string::npos) << text;
}

TEST(RecognizeReplayRender, AnErrorAboutNoLineIsOneEscapedLine) {
  ReplayError e;
  e.file = "run\x1b[2J.ndjson";
  e.message = "cannot open it";
  const std::string text = render_replay_error(e, /*color=*/false);
  EXPECT_EQ(text.find('\x1b'), std::string::npos) << text;
  EXPECT_NE(text.find("run\\u001b[2J.ndjson"), std::string::npos) << text;
  EXPECT_NE(text.find("cannot open it"), std::string::npos) << text;
}

}  // namespace
}  // namespace mdesc::recognize
