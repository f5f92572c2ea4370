#include "mdesc/trace/writer.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <streambuf>

#include "mdesc/trace/reader.hpp"
#include "support/alloc_counter.hpp"

namespace mdesc::trace {
namespace {

TEST(TraceWriter, InvalidUtf8BecomesAReplacementCharacterNotAnException) {
  TraceRecord r;
  r.t = 1;
  r.label_change = LabelChange::kAction;
  r.label = "pick \xf8";
  r.commit = "\xc3";
  std::string line;
  ASSERT_NO_THROW(line = format_record(r));
  const nlohmann::json j = nlohmann::json::parse(line);
  EXPECT_EQ(j["label"], "pick \xef\xbf\xbd");
  EXPECT_EQ(j["commit"], "\xef\xbf\xbd");
}

TEST(TraceWriter, FormatsSamplesExactly) {
  TraceRecord r;
  r.t = 0.01;
  r.has_sample = true;
  r.position_W = {0.2, -0.0, 0.4};
  r.linear_W = {0, 0.05, -0.08};
  r.angular_W = Eigen::Vector3d(0, 0, 1e-7);
  r.orientation_W = Eigen::Quaterniond(1, 0, 0, 0);
  r.label_change = LabelChange::kAction;
  r.label = "pick \"x\" y";
  EXPECT_EQ(format_record(r),
            R"({"t":0.01,"position":[0.2,0,0.4],"linear":[0,0.05,-0.08],"angular":[0,0,1e-07],)"
            R"("orientation":[0,0,0,1],"label":"pick \"x\" y"})");
  TraceRecord e;
  e.t = 1.52;
  e.event = EventKind::kRelease;
  e.commit = "place sponge1 table1 jaco";
  e.label_change = LabelChange::kNull;
  EXPECT_EQ(format_record(e),
            R"({"t":1.52,"label":null,"event":"release","commit":"place sponge1 table1 jaco"})");
  EXPECT_EQ(format_header({1, "kitchen.world.json", 0.01}),
            R"({"mdesc_trace":1,"world":"kitchen.world.json","period":0.01})");
  EXPECT_EQ(format_header({}), R"({"mdesc_trace":1})");
}

// Random records through the writer and back through the reader: every field equal, doubles
// bit for bit.
TEST(TraceWriter, RoundTripsThroughTheReader) {
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  std::uniform_int_distribution<int> coin(0, 3);
  auto rv = [&] { return Eigen::Vector3d(u(rng), u(rng), u(rng)); };
  std::vector<TraceRecord> written;
  std::ostringstream out;
  TraceWriter w(out);
  ASSERT_TRUE(w.write_header({1, "w.json", 0.02}));
  double t = 0.0;
  for (int n = 0; n < 500; ++n) {
    TraceRecord r;
    t += coin(rng) == 0 ? 0.0 : 0.013 * (1 + coin(rng));
    r.t = t;
    r.has_sample = coin(rng) != 0;
    if (r.has_sample) {
      r.position_W = rv();
      r.linear_W = rv() * 1e-3;
      if (coin(rng)) r.angular_W = rv();
      if (coin(rng)) r.orientation_W = Eigen::Quaterniond(u(rng), u(rng), u(rng), 2.5).normalized();
    }
    switch (coin(rng)) {
      case 0:
        r.label_change = LabelChange::kNull;
        break;
      case 1:
        r.label_change = LabelChange::kAction;
        r.label = "pour b" + std::to_string(n) + " cup1";
        break;
      default:
        break;
    }
    if (coin(rng) == 0) r.event = coin(rng) % 2 ? EventKind::kGrasp : EventKind::kRelease;
    if (coin(rng) == 0) r.commit = "stir l" + std::to_string(n);
    if (coin(rng) == 0) {
      r.objects.push_back({"cup1", "axis", descriptor::LineAttr{rv(), rv()}});
      r.objects.push_back(
          {"cup1", "frame", descriptor::FrameAttr{rv(), Eigen::Quaterniond(0.5, 0.5, 0.5, 0.5)}});
    }
    if (!r.has_sample && r.label_change == LabelChange::kNone && !r.event && !r.commit &&
        r.objects.empty())
      r.event = EventKind::kGrasp;
    ASSERT_TRUE(w.write(r));
    written.push_back(r);
  }
  EXPECT_EQ(w.lines(), 501u);

  std::istringstream in(out.str());
  auto reader = make_reader(in, TraceFormat::kNdjson);
  TraceRecord r;
  for (const TraceRecord& e : written) {
    ASSERT_EQ(reader->next(r), ReadStatus::kRecord) << reader->error().message;
    EXPECT_EQ(r.t, e.t);
    EXPECT_EQ(r.has_sample, e.has_sample);
    EXPECT_EQ(r.position_W, e.position_W);
    EXPECT_EQ(r.linear_W, e.linear_W);
    ASSERT_EQ(r.angular_W.has_value(), e.angular_W.has_value());
    if (e.angular_W) {
      EXPECT_EQ(*r.angular_W, *e.angular_W);
    }
    ASSERT_EQ(r.orientation_W.has_value(), e.orientation_W.has_value());
    if (e.orientation_W) {
      EXPECT_TRUE(r.orientation_W->coeffs().isApprox(e.orientation_W->coeffs(), 1e-15));
    }
    EXPECT_EQ(r.label_change, e.label_change);
    EXPECT_EQ(r.label, e.label);
    EXPECT_EQ(r.event, e.event);
    EXPECT_EQ(r.commit, e.commit);
    ASSERT_EQ(r.objects.size(), e.objects.size());
    for (std::size_t k = 0; k < e.objects.size(); ++k) {
      EXPECT_EQ(r.objects[k].attribute, e.objects[k].attribute);
      EXPECT_EQ(descriptor::attribute_to_json(r.objects[k].value),
                descriptor::attribute_to_json(e.objects[k].value));
    }
  }
  EXPECT_EQ(reader->next(r), ReadStatus::kEnd);
  ASSERT_TRUE(reader->header());
  EXPECT_EQ(reader->header()->period, 0.02);
}

TEST(TraceWriter, FlushesEachLineAndReportsFailure) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  TraceWriter w(f);
  TraceRecord r;
  r.t = 1;
  r.event = EventKind::kGrasp;
  ASSERT_TRUE(w.write(r));
  // Flushed: the bytes are in the file without closing or flushing it ourselves.
  const int fd = fileno(f);
  char buf[64] = {};
  ASSERT_EQ(pread(fd, buf, sizeof buf - 1, 0), 24);
  EXPECT_STREQ(buf, "{\"t\":1,\"event\":\"grasp\"}\n");
  std::fclose(f);

  std::ostringstream bad;
  bad.setstate(std::ios::badbit);
  TraceWriter wb(bad);
  EXPECT_TRUE(wb.status());
  EXPECT_FALSE(wb.write(r));
  ASSERT_FALSE(wb.status());
  EXPECT_EQ(wb.status().error().id, diag::DiagId::FileUnavailable);
  EXPECT_EQ(wb.status().error().message, "cannot write the trace: the output stream failed");
  EXPECT_FALSE(wb.write(r));  // stays failed
}

// An endless-looking trace produced on the fly, as through a pipe: nothing is stored.
class GeneratedTrace : public std::streambuf {
 public:
  explicit GeneratedTrace(std::size_t lines) : lines_(lines) {}

 protected:
  int_type underflow() override {
    if (n_ >= lines_) return traits_type::eof();
    const double t = 0.01 * static_cast<double>(n_);
    line_.clear();
    line_ += "{\"t\":" + std::to_string(t) +
             ",\"position\":[0.2,0.0005,0.3992],\"linear\":[0.00,0.05,-0.08],"
             "\"angular\":[0,0,0],\"label\":\"pick sponge1 table1 jaco\"}\n";
    ++n_;
    bytes_ += line_.size();
    setg(line_.data(), line_.data(), line_.data() + line_.size());
    return traits_type::to_int_type(line_[0]);
  }

 public:
  std::size_t bytes() const { return bytes_; }

 private:
  std::size_t lines_, n_ = 0, bytes_ = 0;
  std::string line_;
};

// Memory must not grow with the trace: after the first thousand lines, the peak of live heap
// bytes stays where it was for the rest of a ~100 MB trace.
TEST(TraceReader, MemoryDoesNotGrowWithTraceLength) {
  constexpr std::size_t kLines = 700000;  // ~ 100 MB of NDJSON
  GeneratedTrace gen(kLines);
  std::istream in(&gen);
  auto reader = make_reader(in, TraceFormat::kNdjson);
  TraceRecord r;
  std::size_t n = 0;
  for (; n < 1000; ++n) ASSERT_EQ(reader->next(r), ReadStatus::kRecord);
  test::reset_peak_live_bytes();
  const std::int64_t base = test::live_bytes();
  for (ReadStatus s; (s = reader->next(r)) != ReadStatus::kEnd; ++n)
    ASSERT_EQ(s, ReadStatus::kRecord) << reader->error().message;
  EXPECT_EQ(n, kLines);
  EXPECT_GT(gen.bytes(), 85u << 20);
  EXPECT_LT(test::peak_live_bytes() - base, 16 * 1024) << "live heap grew while reading";
  EXPECT_LT(test::live_bytes() - base, 4096);
}

}  // namespace
}  // namespace mdesc::trace
