#include "mdesc/trace/reader.hpp"

#include <gtest/gtest.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace mdesc::trace {
namespace {

// Reads a whole trace; stops at the first error, which it returns.
struct ReadAll {
  std::vector<TraceRecord> records;
  std::optional<TraceProblem> error;
  std::optional<TraceHeader> header;
};

ReadAll read_all(const std::string& text, TraceFormat f, TraceReaderOptions opt = {}) {
  std::istringstream in(text);
  auto reader = make_reader(in, f, std::move(opt));
  ReadAll out;
  TraceRecord r;
  for (;;) {
    const ReadStatus s = reader->next(r);
    if (s == ReadStatus::kEnd) break;
    if (s == ReadStatus::kError) {
      out.error = reader->error();
      break;
    }
    out.records.push_back(r);
  }
  out.header = reader->header();
  return out;
}

const char* kExample =
    R"({"mdesc_trace": 1, "world": "kitchen.world.json", "period": 0.01}
{"t": 0.00, "position": [0.20, 0.00, 0.40], "linear": [0.00, 0.05, -0.08], "angular": [0, 0, 0], "label": "pick sponge1 table1 jaco"}
{"t": 0.01, "position": [0.20, 0.0005, 0.3992], "linear": [0.00, 0.05, -0.08]}
{"t": 1.52, "event": "grasp"}
{"t": 1.52, "commit": "pick sponge1 table1 jaco"}
)";

TEST(NdjsonReader, ReadsTheFormatsExample) {
  const ReadAll all = read_all(kExample, TraceFormat::kNdjson);
  ASSERT_FALSE(all.error) << all.error->message;
  ASSERT_TRUE(all.header);
  EXPECT_EQ(all.header->world, "kitchen.world.json");
  EXPECT_EQ(all.header->period, 0.01);
  ASSERT_EQ(all.records.size(), 4u);
  const TraceRecord& a = all.records[0];
  EXPECT_EQ(a.line, 2u);
  EXPECT_TRUE(a.has_sample);
  EXPECT_EQ(a.position_W, Eigen::Vector3d(0.20, 0.00, 0.40));
  EXPECT_EQ(a.linear_W, Eigen::Vector3d(0.00, 0.05, -0.08));
  ASSERT_TRUE(a.angular_W);
  EXPECT_EQ(*a.angular_W, Eigen::Vector3d::Zero());
  EXPECT_FALSE(a.orientation_W);
  EXPECT_EQ(a.label_change, LabelChange::kAction);
  EXPECT_EQ(a.label, "pick sponge1 table1 jaco");
  EXPECT_EQ(a.dt, 0.01);  // the header's period for the first sample
  const TraceRecord& b = all.records[1];
  EXPECT_EQ(b.label_change, LabelChange::kNone);  // the label holds: no change on this line
  EXPECT_FALSE(b.angular_W);
  EXPECT_NEAR(b.dt, 0.01, 1e-15);
  EXPECT_FALSE(b.gap);
  EXPECT_EQ(all.records[2].event, EventKind::kGrasp);
  EXPECT_FALSE(all.records[2].has_sample);
  EXPECT_EQ(all.records[3].commit, "pick sponge1 table1 jaco");
  EXPECT_EQ(all.records[3].line, 5u);
}

TEST(NdjsonReader, HeaderIsOptionalAndLabelNullIsAState) {
  const ReadAll all = read_all(
      "\n{\"t\": 0, \"position\": [0,0,0], \"linear\": [0,0,0], \"label\": null}\n\n"
      "{\"t\": 0.5, \"label\": \"place sponge1 table1 jaco\"}\r\n",
      TraceFormat::kNdjson);
  ASSERT_FALSE(all.error) << all.error->message;
  EXPECT_FALSE(all.header);
  ASSERT_EQ(all.records.size(), 2u);
  EXPECT_EQ(all.records[0].line, 2u);  // blank lines are skipped but counted
  EXPECT_EQ(all.records[0].label_change, LabelChange::kNull);
  EXPECT_EQ(all.records[0].dt, 0.0);  // no header period
  EXPECT_EQ(all.records[1].line, 4u);
  EXPECT_EQ(all.records[1].label_change, LabelChange::kAction);  // a label-only line
  EXPECT_EQ(all.records[1].label, "place sponge1 table1 jaco");  // CRLF stripped
}

TEST(NdjsonReader, OrientationIsNormalised) {
  const ReadAll all = read_all(
      R"({"t": 0, "position": [0,0,0], "linear": [0,0,0], "orientation": [0, 0, 0.7071, 0.7071]})",
      TraceFormat::kNdjson);
  ASSERT_FALSE(all.error) << all.error->message;
  ASSERT_TRUE(all.records[0].orientation_W);
  EXPECT_NEAR(all.records[0].orientation_W->norm(), 1.0, 1e-15);
  EXPECT_NEAR(all.records[0].orientation_W->z(), std::sqrt(0.5), 1e-12);
}

TEST(NdjsonReader, GapsAreFlaggedOnTheSample) {
  const ReadAll all = read_all(
      R"({"t": 0.0, "position": [0,0,0], "linear": [0,0,0]}
{"t": 0.1, "position": [0,0,0], "linear": [0,0,0]}
{"t": 0.4, "event": "grasp"}
{"t": 0.7, "position": [0,0,0], "linear": [0,0,0]}
{"t": 1.2, "position": [0,0,0], "linear": [0,0,0]}
)",
      TraceFormat::kNdjson);
  ASSERT_FALSE(all.error) << all.error->message;
  ASSERT_EQ(all.records.size(), 5u);
  EXPECT_FALSE(all.records[1].gap);
  EXPECT_FALSE(all.records[2].gap);  // events carry no gap
  // 0.6 s since the previous sample, though only 0.3 s since the event.
  EXPECT_TRUE(all.records[3].gap);
  EXPECT_NEAR(all.records[3].dt, 0.6, 1e-12);
  EXPECT_FALSE(all.records[4].gap);  // exactly 0.5 s is not longer than max_gap
  TraceReaderOptions opt;
  opt.max_gap = 0.4;
  const ReadAll tight = read_all(
      "{\"t\": 0.0, \"position\": [0,0,0], \"linear\": [0,0,0]}\n"
      "{\"t\": 0.45, \"position\": [0,0,0], \"linear\": [0,0,0]}\n",
      TraceFormat::kNdjson, opt);
  EXPECT_TRUE(tight.records.at(1).gap);
}

TEST(NdjsonReader, ObjectUpdates) {
  descriptor::GeometryStore geo;
  geo.add("cup1", "axis", descriptor::LineAttr{{0, 0, 0}, {0, 0, 1}});
  geo.add("cup1", "top", descriptor::PointAttr{{0, 0, 1}});
  TraceReaderOptions opt;
  opt.resolve = resolver_for(geo);
  const ReadAll all = read_all(
      R"({"t": 2.0, "objects": {"cup1": {"axis": {"line": [[1,0,0],[1,0,1]]}, "top": {"point": [1,0,1]}}}})",
      TraceFormat::kNdjson, opt);
  ASSERT_FALSE(all.error) << all.error->message;
  ASSERT_EQ(all.records[0].objects.size(), 2u);
  EXPECT_EQ(all.records[0].objects[0].object, "cup1");
  EXPECT_EQ(all.records[0].objects[0].attribute, "axis");
  EXPECT_EQ(std::get<descriptor::LineAttr>(all.records[0].objects[0].value).a_W,
            Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(all.records[0].objects[1].attribute, "top");

  auto error_of = [&](const char* line) {
    const ReadAll r = read_all(line, TraceFormat::kNdjson, opt);
    EXPECT_TRUE(r.error) << line;
    return r.error.value_or(TraceProblem{});
  };
  TraceProblem e =
      error_of(R"({"t": 2, "objects": {"cup9": {"axis": {"line": [[1,0,0],[1,0,1]]}}}})");
  EXPECT_EQ(e.kind, TraceErrorKind::kUnknownObject);
  EXPECT_EQ(e.field, "/objects/cup9/axis");
  EXPECT_EQ(e.message,
            "/objects/cup9/axis: unknown object \"cup9\" (no object of the world has attributes "
            "by that name)");
  e = error_of(R"({"t": 2, "objects": {"cup1": {"rim": {"point": [1,0,1]}}}})");
  EXPECT_EQ(e.kind, TraceErrorKind::kUnknownObject);
  EXPECT_EQ(e.message, "/objects/cup1/rim: cup1 has no attribute \"rim\"");
  e = error_of(R"({"t": 2, "objects": {"cup1": {"top": {"line": [[1,0,1],[1,0,2]]}}}})");
  EXPECT_EQ(e.message, "/objects/cup1/top: cup1 top is a point in the world, not a line");
  e = error_of(R"({"t": 2, "objects": {"cup1": {"axis": {"line": [[1,0,0]]}}}})");
  EXPECT_EQ(e.kind, TraceErrorKind::kBadAttribute);
  EXPECT_EQ(e.message, "/objects/cup1/axis: a line needs 2 points, got 1");
  EXPECT_EQ(e.column, 31u);  // the "axis" key
  e = error_of(R"({"t": 2, "objects": {"cup1": 5}})");
  EXPECT_EQ(e.kind, TraceErrorKind::kBadValue);
  e = error_of(R"({"t": 2, "objects": []})");
  EXPECT_EQ(e.kind, TraceErrorKind::kBadValue);
  // Without a resolver any name is accepted.
  EXPECT_FALSE(
      read_all(R"({"t": 2, "objects": {"x": {"y": {"point": [1,0,1]}}}})", TraceFormat::kNdjson)
          .error);
}

struct Case {
  const char* name;
  std::string text;
  std::size_t line;
  std::size_t column;  // 0: not checked
  TraceErrorKind kind;
  std::string message;
};

void expect_error(const Case& c, TraceFormat f) {
  const ReadAll all = read_all(c.text, f);
  ASSERT_TRUE(all.error) << c.name;
  EXPECT_EQ(all.error->line, c.line) << c.name;
  if (c.column) {
    EXPECT_EQ(all.error->column, c.column) << c.name;
  }
  EXPECT_EQ(all.error->kind, c.kind) << c.name;
  EXPECT_EQ(all.error->message, c.message) << c.name;
}

const std::string kGood = R"({"t": 0, "position": [0,0,0], "linear": [0,0,0]})"
                          "\n";

TEST(NdjsonReader, EveryValidationErrorWithItsLine) {
  using K = TraceErrorKind;
  const Case cases[] = {
      {"bad json", kGood + "{\"t\": 1, \"position\": [0,0,0}\n", 2, 0, K::kBadJson, ""},
      {"not an object", kGood + "[1, 2]\n", 2, 1, K::kBadJson,
       "a trace line must be a JSON object {...}, got array"},
      {"missing t", kGood + R"({"position": [0,0,0], "linear": [0,0,0]})", 2, 0, K::kMissingField,
       "missing \"t\" (the time in seconds)"},
      {"t not a number", kGood + R"({"t": "1", "event": "grasp"})", 2, 2, K::kBadValue,
       "\"t\" must be a number (seconds), got string"},
      {"decreasing time",
       kGood + R"({"t": 2, "event": "grasp"})"
               "\n"
               R"({"t": 1.5, "event": "release"})",
       3, 0, K::kDecreasingTime, "time goes backwards: t = 1.5 after t = 2"},
      {"short vector", kGood + R"({"t": 1, "position": [0,0], "linear": [0,0,0]})", 2, 10,
       K::kBadValue, "\"position\" needs 3 numbers, got 2"},
      {"vector not an array", R"({"t": 1, "position": 3, "linear": [0,0,0]})", 1, 10, K::kBadValue,
       "\"position\" must be an array of 3 numbers (m), got number"},
      {"non-numeric element", kGood + R"({"t": 1, "position": [0,0,0], "linear": [0,"x",0]})", 2,
       31, K::kBadValue, "\"linear\"[1] must be a number, got string"},
      {"number overflow", R"({"t": 1e999, "event": "grasp"})", 1, 0, K::kBadJson,
       "invalid JSON: number overflow parsing '1e999'"},
      {"missing linear", kGood + R"({"t": 1, "position": [0,0,0]})", 2, 10, K::kMissingField,
       "a sample needs \"linear\" as well as \"position\""},
      {"missing position", R"({"t": 1, "linear": [0,0,0]})", 1, 10, K::kMissingField,
       "a sample needs \"position\" as well as \"linear\""},
      {"angular alone", R"({"t": 1, "angular": [0,0,1]})", 1, 10, K::kMissingField,
       "\"angular\" belongs to a sample: the line needs \"position\" and \"linear\" too"},
      {"zero quaternion",
       R"({"t": 1, "position": [0,0,0], "linear": [0,0,0], "orientation": [0,0,0,0]})", 1, 0,
       K::kBadValue, "the orientation quaternion is zero"},
      {"non-unit quaternion",
       R"({"t": 1, "position": [0,0,0], "linear": [0,0,0], "orientation": [0,0,0,2]})", 1, 0,
       K::kBadValue,
       "the orientation quaternion has norm 2; it must be a unit quaternion [x, y, z, w]"},
      {"quaternion length",
       R"({"t": 1, "position": [0,0,0], "linear": [0,0,0], "orientation": [0,0,1]})", 1, 0,
       K::kBadValue, "\"orientation\" needs 4 numbers, got 3"},
      {"label type", R"({"t": 1, "label": 3})", 1, 10, K::kBadValue,
       "\"label\" must be a grounded action (a string) or null"},
      {"label empty", R"({"t": 1, "label": ""})", 1, 10, K::kBadValue,
       "\"label\" must be a grounded action (a string) or null"},
      {"unknown event", R"({"t": 1, "event": "grab"})", 1, 10, K::kBadValue,
       "unknown event \"grab\" (expected \"grasp\" or \"release\")"},
      {"empty commit", R"({"t": 1, "commit": ""})", 1, 10, K::kBadValue,
       "\"commit\" must be a grounded action (a non-empty string)"},
      {"unknown key", kGood + R"({"t": 1, "lable": "pick a b c"})", 2, 10, K::kUnknownKey,
       "unknown key \"lable\" (did you mean \"label\"?)"},
      {"unknown key, no suggestion", R"({"t": 1, "zzzzzz": 1})", 1, 10, K::kUnknownKey,
       "unknown key \"zzzzzz\""},
      {"duplicate key", R"({"t": 1, "event": "grasp", "t": 2})", 1, 2, K::kBadJson,
       "the key \"t\" appears twice"},
      {"header not first", kGood + R"({"mdesc_trace": 1})", 2, 2, K::kBadHeader,
       "a header line (\"mdesc_trace\") may only be the first line"},
      {"header version", R"({"mdesc_trace": 2})", 1, 2, K::kBadHeader,
       "unsupported trace version 2 (this mdesc reads version 1)"},
      {"header period", R"({"mdesc_trace": 1, "period": 0})", 1, 20, K::kBadHeader,
       "\"period\" must be > 0 (s)"},
      {"header world", R"({"mdesc_trace": 1, "world": 7})", 1, 20, K::kBadHeader,
       "\"world\" must be a file name (a string)"},
      {"header unknown key", R"({"mdesc_trace": 1, "rate": 100})", 1, 20, K::kUnknownKey,
       "unknown key \"rate\""},
      {"only a time", kGood + R"({"t": 1})", 2, 2, K::kEmptyRecord,
       "the line has only a time: expected a sample (position, linear), a label, an event, a "
       "commit or objects"},
  };
  for (const Case& c : cases) {
    if (c.message.empty()) {  // parser wording: check kind and line only
      const ReadAll all = read_all(c.text, TraceFormat::kNdjson);
      ASSERT_TRUE(all.error) << c.name;
      EXPECT_EQ(all.error->kind, c.kind) << c.name;
      EXPECT_EQ(all.error->line, c.line) << c.name;
      EXPECT_GT(all.error->column, 0u) << c.name;
      EXPECT_TRUE(all.error->message.starts_with("invalid JSON: syntax error")) << c.name;
      continue;
    }
    expect_error(c, TraceFormat::kNdjson);
  }
}

TEST(NdjsonReader, LongLinesAreErrorsNotMemory) {
  TraceReaderOptions opt;
  opt.max_line_bytes = 64;
  const std::string text = kGood + "{\"t\": 1, \"commit\": \"" + std::string(200, 'a') + "\"}\n" +
                           R"({"t": 2, "event": "grasp"})" + "\n";
  std::istringstream in(text);
  auto reader = make_reader(in, TraceFormat::kNdjson, opt);
  TraceRecord r;
  ASSERT_EQ(reader->next(r), ReadStatus::kRecord);
  ASSERT_EQ(reader->next(r), ReadStatus::kError);
  EXPECT_EQ(reader->error().kind, TraceErrorKind::kLineTooLong);
  EXPECT_EQ(reader->error().line, 2u);
  EXPECT_EQ(reader->error().message, "the line is longer than 64 bytes");
  EXPECT_EQ(reader->error().id, diag::DiagId::TraceBadRecord);  // a problem at its line
  // The reader goes on after an error: the next line is read normally.
  ASSERT_EQ(reader->next(r), ReadStatus::kRecord);
  EXPECT_EQ(r.line, 3u);
  EXPECT_EQ(r.event, EventKind::kGrasp);
  EXPECT_EQ(reader->next(r), ReadStatus::kEnd);
}

TEST(NdjsonReader, ContinuesAfterErrorsKeepingTimeOrder) {
  std::istringstream in(R"({"t": 1, "event": "grasp"}
{"t": "x"}
{"t": 0.5, "event": "release"}
{"t": 3, "event": "release"}
)");
  auto reader = make_reader(in, TraceFormat::kNdjson);
  TraceRecord r;
  std::vector<std::size_t> error_lines;
  std::vector<std::size_t> good_lines;
  for (ReadStatus s; (s = reader->next(r)) != ReadStatus::kEnd;)
    (s == ReadStatus::kError ? error_lines : good_lines)
        .push_back(s == ReadStatus::kError ? reader->error().line : r.line);
  EXPECT_EQ(error_lines, (std::vector<std::size_t>{2, 3}));  // 0.5 < 1: still decreasing
  EXPECT_EQ(good_lines, (std::vector<std::size_t>{1, 4}));
}

TEST(NdjsonReader, UnknownKeysCanBeIgnored) {
  TraceReaderOptions opt;
  opt.unknown_keys = UnknownKeys::kIgnore;
  const ReadAll all = read_all(R"({"mdesc_trace": 1, "robot": "jaco"}
{"t": 0, "position": [0,0,0], "linear": [0,0,0], "force": [1,2,3]})",
                               TraceFormat::kNdjson, opt);
  ASSERT_FALSE(all.error) << all.error->message;
  EXPECT_EQ(all.records.size(), 1u);
}

const char* kCsv =
    "t,x,y,z,vx,vy,vz,wx,wy,wz,label,event,commit\n"
    "0.00,0.20,0.00,0.40,0.00,0.05,-0.08,0,0,0,pick sponge1 table1 jaco,,\n"
    "0.01,0.20,0.0005,0.3992,0.00,0.05,-0.08,,,,,,\n"
    "1.52,,,,,,,,,,,grasp,\n"
    "1.52,,,,,,,,,,,,pick sponge1 table1 jaco\n";

TEST(CsvReader, ReadsTheSameTraceAsNdjson) {
  const ReadAll csv = read_all(kCsv, TraceFormat::kCsv);
  ASSERT_FALSE(csv.error) << csv.error->message;
  // The same trace without its header (CSV has none), so dt of the first sample is 0 in both.
  std::string ndjson = kExample;
  ndjson = ndjson.substr(ndjson.find('\n') + 1);
  const ReadAll nd = read_all(ndjson, TraceFormat::kNdjson);
  ASSERT_FALSE(nd.error) << nd.error->message;
  ASSERT_EQ(csv.records.size(), nd.records.size());
  for (std::size_t k = 0; k < nd.records.size(); ++k) {
    const TraceRecord &a = csv.records[k], &b = nd.records[k];
    EXPECT_EQ(a.line, b.line + 1);  // the CSV header row vs no NDJSON header
    EXPECT_EQ(a.t, b.t);
    EXPECT_EQ(a.has_sample, b.has_sample);
    EXPECT_EQ(a.position_W, b.position_W);
    EXPECT_EQ(a.linear_W, b.linear_W);
    EXPECT_EQ(a.angular_W.has_value(), b.angular_W.has_value());
    if (a.angular_W && b.angular_W) {
      EXPECT_EQ(*a.angular_W, *b.angular_W);
    }
    EXPECT_EQ(a.dt, b.dt);
    EXPECT_EQ(a.gap, b.gap);
    EXPECT_EQ(a.label_change, b.label_change);
    EXPECT_EQ(a.label, b.label);
    EXPECT_EQ(a.event, b.event);
    EXPECT_EQ(a.commit, b.commit);
  }
}

TEST(CsvReader, SkipsAByteOrderMark) {
  const ReadAll all =
      read_all("\xEF\xBB\xBFt,x,y,z,vx,vy,vz\r\n0,1,2,3,4,5,6\r\n", TraceFormat::kCsv);
  ASSERT_FALSE(all.error) << all.error->message;
  ASSERT_EQ(all.records.size(), 1u);
  EXPECT_EQ(all.records[0].linear_W, Eigen::Vector3d(4, 5, 6));
}

TEST(CsvReader, AnyColumnOrderQuotingNullLabelAndOrientation) {
  const ReadAll all = read_all(
      "vz , vy,vx,z,y,x,t,qx,qy,qz,qw,label\n"
      "3,2,1,0.3,0.2,0.1,0.5,0,0,0,1,\"place \"\"a\"\", b\"\n"
      "3,2,1,0.3,0.2,0.1,0.6,,,,,null\n",
      TraceFormat::kCsv);
  ASSERT_FALSE(all.error) << all.error->message;
  ASSERT_EQ(all.records.size(), 2u);
  EXPECT_EQ(all.records[0].position_W, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(all.records[0].linear_W, Eigen::Vector3d(1, 2, 3));
  ASSERT_TRUE(all.records[0].orientation_W);
  EXPECT_EQ(all.records[0].orientation_W->w(), 1.0);
  EXPECT_EQ(all.records[0].label, "place \"a\", b");
  EXPECT_EQ(all.records[1].label_change, LabelChange::kNull);
  EXPECT_FALSE(all.records[1].orientation_W);
}

TEST(CsvReader, EveryValidationErrorWithItsLine) {
  using K = TraceErrorKind;
  const std::string h = "t,x,y,z,vx,vy,vz,event\n";
  const Case cases[] = {
      {"no header", "0,0,0,0,0,0,0\n", 1, 1, K::kUnknownKey,
       "a CSV trace needs a header row first (t,x,y,z,vx,vy,vz,...)"},
      {"empty file", "", 0, 0, K::kCsvHeader,
       "a CSV trace needs a header row (t,x,y,z,vx,vy,vz,...)"},
      {"missing columns", "t,x,y,z,vx\n", 1, 1, K::kCsvHeader,
       "the header lacks required column(s) vy, vz (required: t,x,y,z,vx,vy,vz)"},
      {"duplicate column", "t,x,y,z,vx,vy,vz,x\n", 1, 18, K::kCsvHeader,
       "the column \"x\" appears twice"},
      {"unknown column", "t,x,y,z,vx,vy,vz,lable\n", 1, 18, K::kUnknownKey,
       "unknown column \"lable\" (did you mean \"label\"?)"},
      {"cell count", h + "0,0,0,0,0,0,0,\n0,0,0,0,0,0\n", 3, 0, K::kCellCount,
       "the row has 6 cells, the header has 8"},
      {"empty t", h + ",0,0,0,0,0,0,\n", 2, 1, K::kMissingField,
       "t is empty: every row needs the time in seconds"},
      {"non-numeric", h + "0,0,abc,0,0,0,0,\n", 2, 5, K::kBadValue, "y: \"abc\" is not a number"},
      {"trailing junk", h + "0,0,1.5m,0,0,0,0,\n", 2, 5, K::kBadValue,
       "y: \"1.5m\" is not a number"},
      {"non-finite", h + "0,0,0,inf,0,0,0,\n", 2, 7, K::kBadValue, "z: \"inf\" is not finite"},
      {"partial vector", h + "0,0,,0,0,0,0,\n", 2, 5, K::kMissingField,
       "x, y, z must be all given or all empty; y is empty"},
      {"position without velocity", h + "0,0,0,0,,,,grasp\n", 2, 9, K::kMissingField,
       "a sample needs vx, vy, vz as well as x, y, z"},
      {"decreasing time", h + "1,0,0,0,0,0,0,\n0.5,,,,,,,grasp\n", 3, 0, K::kDecreasingTime,
       "time goes backwards: t = 0.5 after t = 1"},
      {"unknown event", h + "1,,,,,,,grab\n", 2, 9, K::kBadValue,
       "unknown event \"grab\" (expected grasp or release)"},
      {"only a time", h + "1,,,,,,,\n", 2, 1, K::kEmptyRecord,
       "the row has only a time: expected a sample (x..vz), a label, an event or a commit"},
      {"unclosed quote", h + "1,,,,,,,\"grasp\n", 2, 9, K::kBadValue,
       "a quoted cell is not closed"},
  };
  for (const Case& c : cases) expect_error(c, TraceFormat::kCsv);
}

TEST(CsvReader, ActionCellsMustBeUtf8) {
  // Found by fuzz/fuzz_trace_csv (tests/fuzz/regressions/fuzz_trace_csv/): a label byte 0xF8
  // was accepted and then made the NDJSON writer throw.
  using K = TraceErrorKind;
  const std::string h = "t,x,y,z,vx,vy,vz,label,commit\n";
  const Case cases[] = {
      {"bad label byte", h + "0,,,,,,,\xf8,\n", 2, 9, K::kBadValue,
       "label: byte 0xF8 is not valid UTF-8 text"},
      {"truncated sequence", h + "0,,,,,,,caf\xc3,\n", 2, 9, K::kBadValue,
       "label: byte 0xC3 is not valid UTF-8 text"},
      {"overlong slash", h + "0,,,,,,,,a\xc0\xaf\n", 2, 10, K::kBadValue,
       "commit: byte 0xC0 is not valid UTF-8 text"},
      {"surrogate", h + "0,,,,,,,,\xed\xa0\x80\n", 2, 10, K::kBadValue,
       "commit: byte 0xED is not valid UTF-8 text"},
  };
  for (const Case& c : cases) expect_error(c, TraceFormat::kCsv);
  const ReadAll ok =
      read_all(h + "0,,,,,,,pour caf\xc3\xa9 \xf0\x9f\x8d\xb5,\n", TraceFormat::kCsv);
  ASSERT_FALSE(ok.error) << ok.error->message;
  ASSERT_EQ(ok.records.size(), 1u);
  EXPECT_EQ(ok.records[0].label, "pour caf\xc3\xa9 \xf0\x9f\x8d\xb5");
}

TEST(FormatDetection, ByExtensionAndContent) {
  EXPECT_EQ(format_from_extension("a/run.trace.ndjson"), TraceFormat::kNdjson);
  EXPECT_EQ(format_from_extension("run.JSONL"), TraceFormat::kNdjson);
  EXPECT_EQ(format_from_extension("run.trace.csv"), TraceFormat::kCsv);
  EXPECT_EQ(format_from_extension("run.txt"), std::nullopt);
  EXPECT_EQ(format_from_extension("-"), std::nullopt);
  EXPECT_EQ(format_from_content("  {\"t\": 0}"), TraceFormat::kNdjson);
  EXPECT_EQ(format_from_content("t,x,y,z"), TraceFormat::kCsv);
}

TEST(OpenTrace, FilesByExtensionOrContentAndMissingFiles) {
  const auto dir = std::filesystem::temp_directory_path() / "mdesc_trace_open_test";
  std::filesystem::create_directories(dir);
  const auto csv_as_txt = dir / "run.txt";
  std::ofstream(csv_as_txt) << kCsv;
  OpenedTrace t = open_trace(csv_as_txt.string());
  ASSERT_TRUE(t.reader);
  EXPECT_EQ(t.reader->format(), TraceFormat::kCsv);  // by content
  TraceRecord r;
  EXPECT_EQ(t.reader->next(r), ReadStatus::kRecord);
  EXPECT_EQ(r.label, "pick sponge1 table1 jaco");

  const auto nd = dir / "run.trace.ndjson";
  std::ofstream(nd) << kExample;
  t = open_trace(nd.string());
  ASSERT_TRUE(t.reader);
  EXPECT_EQ(t.reader->format(), TraceFormat::kNdjson);
  EXPECT_EQ(t.reader->next(r), ReadStatus::kRecord);
  EXPECT_TRUE(t.reader->header());

  t = open_trace((dir / "missing.trace.csv").string());
  EXPECT_FALSE(t.reader);
  EXPECT_EQ(t.error.kind, TraceErrorKind::kIo);
  EXPECT_EQ(t.error.id, diag::DiagId::FileUnavailable);
  EXPECT_TRUE(t.error.message.starts_with("cannot open ")) << t.error.message;
  std::filesystem::remove_all(dir);
}

TEST(OpenTrace, ADirectoryIsAnIoErrorNotAnException) {
  // A directory opens as an ifstream on Linux; its first read throws std::ios_failure.
  const auto dir = std::filesystem::temp_directory_path() / "mdesc_trace_dir.trace.ndjson";
  std::filesystem::create_directories(dir);
  OpenedTrace t = open_trace(dir.string());
  std::filesystem::remove_all(dir);
  EXPECT_FALSE(t.reader);
  EXPECT_EQ(t.error.kind, TraceErrorKind::kIo);
  EXPECT_EQ(t.error.id, diag::DiagId::FileUnavailable);
  EXPECT_NE(t.error.message.find("is a directory"), std::string::npos) << t.error.message;
}

/// A stream buffer that hands out `good` bytes and then fails as a file buffer does on EIO.
class FailingBuf : public std::streambuf {
 public:
  explicit FailingBuf(std::string good) : good_(std::move(good)) {
    setg(good_.data(), good_.data(), good_.data() + good_.size());
  }

 protected:
  int_type underflow() override {
    errno = EIO;
    throw std::ios_base::failure("basic_filebuf::underflow error reading the file");
  }

 private:
  std::string good_;
};

TEST(TraceReader, AFailingStreamIsAnIoErrorThenTheEnd) {
  for (TraceFormat f : {TraceFormat::kNdjson, TraceFormat::kCsv}) {
    FailingBuf buf(f == TraceFormat::kCsv ? "t,x,y,z,vx,vy,vz\n0,0,0,0,0,0,0\n"
                                          : "{\"t\": 0, \"label\": \"a\"}\n");
    std::istream in(&buf);
    auto reader = make_reader(in, f);
    TraceRecord r;
    EXPECT_EQ(reader->next(r), ReadStatus::kRecord) << format_name(f);
    ReadStatus s{};
    EXPECT_NO_THROW(s = reader->next(r)) << format_name(f);
    ASSERT_EQ(s, ReadStatus::kError) << format_name(f);
    EXPECT_EQ(reader->error().kind, TraceErrorKind::kIo);
    EXPECT_EQ(reader->error().message, "cannot read the trace: Input/output error");
    EXPECT_EQ(reader->error().line, f == TraceFormat::kCsv ? 3u : 2u) << "the line being read";
    EXPECT_EQ(reader->next(r), ReadStatus::kEnd) << format_name(f);
  }
}

TEST(TraceProblem, RendersFileLineColumn) {
  TraceProblem e{.line = 12,
                 .column = 7,
                 .message = "y: \"abc\" is not a number",
                 .kind = TraceErrorKind::kBadValue,
                 .field = "y"};
  EXPECT_EQ(to_string(e, "run.csv"), "run.csv:12:7: y: \"abc\" is not a number");
  e.column = 0;
  EXPECT_EQ(to_string(e), "12: y: \"abc\" is not a number");
}

}  // namespace
}  // namespace mdesc::trace
