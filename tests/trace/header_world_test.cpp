// The world a trace's header names (mdesc/trace/header_world.hpp): relative to the trace's
// folder, absolute as given, and none for a header without one, a CSV trace or no file.

#include "mdesc/trace/header_world.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/files.hpp"
#include "support/scratch.hpp"

namespace mdesc::trace {
namespace {

namespace fs = std::filesystem;

class TraceHeaderWorld : public ::testing::Test {
 protected:
  void SetUp() override { fs::create_directories(dir_ / "runs"); }
  std::string trace(const std::string& name, const std::string& text) {
    EXPECT_TRUE(testing::write_text(dir_ / name, text));
    return (dir_ / name).string();
  }
  testing::ScratchFolder scratch_{"mdesc-header-world"};
  const fs::path& dir_ = scratch_.path;
};

constexpr const char* kSample = R"({"t":0,"position":[0.3,0,0.4],"linear":[0,0,0]})"
                                "\n";

TEST_F(TraceHeaderWorld, ARelativeWorldIsTakenFromTheTracesFolder) {
  const std::string t =
      trace("runs/a.trace.ndjson", std::string(R"({"mdesc_trace":1,"world":"../k.world.json"})"
                                               "\n") +
                                       kSample);
  EXPECT_EQ(header_world(t), (dir_ / "k.world.json").lexically_normal().string());
}

TEST_F(TraceHeaderWorld, AnAbsoluteWorldIsKept) {
  const std::string t =
      trace("b.trace.ndjson", std::string(R"({"mdesc_trace":1,"world":"/worlds/k.world.json"})"
                                          "\n") +
                                  kSample);
  EXPECT_EQ(header_world(t), "/worlds/k.world.json");
}

TEST_F(TraceHeaderWorld, NoWorldWithoutAHeaderThatNamesOne) {
  EXPECT_EQ(header_world(trace("c.trace.ndjson", std::string(R"({"mdesc_trace":1})"
                                                             "\n") +
                                                     kSample)),
            std::nullopt);
  EXPECT_EQ(header_world(trace("d.csv", "t,x,y,z,vx,vy,vz\n0,0.3,0,0.4,0,0,0\n")), std::nullopt);
  EXPECT_EQ(header_world((dir_ / "missing.ndjson").string()), std::nullopt);
}

TEST(TraceNamedLikeTrace, TraceExtensionsButNotWorlds) {
  EXPECT_TRUE(named_like_trace("run.trace.ndjson"));
  EXPECT_TRUE(named_like_trace("run.jsonl"));
  EXPECT_TRUE(named_like_trace("run.csv"));
  EXPECT_FALSE(named_like_trace("kitchen.world.json"));
  EXPECT_FALSE(named_like_trace("problem.pddl"));
  EXPECT_FALSE(named_like_trace(""));
}

}  // namespace
}  // namespace mdesc::trace
