// mdesc fit (eval/fit.hpp): the cross-validation splits never train on their test trace, and
// the fit recovers a parameter from labels drawn with it: argmax's beta from labels drawn
// from softmax(-beta C) of each sample's descriptor costs, end to end through the CLI.

#include "mdesc/eval/fit.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>

#include "recognize/kitchen.hpp"
#include "support/files.hpp"
#include "support/paths.hpp"
#include "support/process.hpp"

namespace mdesc::testing {
namespace {

using nlohmann::json;

/// A fresh folder under the system temp dir, removed at the end.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "mdesc-fit-XXXXXX").string();
    if (::mkdtemp(tmpl.data())) path = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    if (!path.empty()) std::filesystem::remove_all(path, ec);
  }
};

std::string slurp(const std::filesystem::path& p) { return read_text(p).value_or(""); }

const std::string kDomain = "domains/kitchen.pddl";
const std::string kWorld = "examples/kitchen/kitchen.world.json";

ProcessResult mdesc(std::vector<std::string> args) {
  args.insert(args.begin(), mdesc_binary().string());
  ProcessOptions o;
  // A fit replays its traces many times: minutes, not seconds, under the sanitizers.
  o.timeout = std::chrono::milliseconds(240000);
  o.cwd = source_dir();
  o.env = {{"NO_COLOR", "1"}, {"TERM", "dumb"}};
  return run_process(args, o);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

void write_lines(const std::filesystem::path& p, const std::vector<std::string>& lines) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  for (const auto& l : lines) out << l << '\n';
}

TEST(FitCv, NoFoldTrainsOnItsTestTraces) {
  for (std::size_t count : {2u, 3u, 7u, 18u, 40u}) {
    for (unsigned folds : {2u, 5u, 10u}) {
      const auto splits = eval::cv_splits(count, folds);
      ASSERT_EQ(splits.size(), std::min<std::size_t>(folds, count));
      std::multiset<std::size_t> tested;
      for (const auto& s : splits) {
        ASSERT_FALSE(s.test.empty());
        EXPECT_EQ(s.train.size() + s.test.size(), count);
        for (auto t : s.test) {
          EXPECT_EQ(std::count(s.train.begin(), s.train.end(), t), 0)
              << "fold trains on its test trace " << t;
          tested.insert(t);
        }
      }
      EXPECT_EQ(tested.size(), count);
      for (std::size_t k = 0; k < count; ++k) EXPECT_EQ(tested.count(k), 1u) << "trace " << k;
    }
  }
  EXPECT_TRUE(eval::cv_splits(1, 5).empty());  // one trace: nothing to hold out
}

// --- the library's report: errors located, the table, the PARAMS.json document -------------

TEST(FitErrors, AnUnknownLabelIsMd0703AtItsLineWithTheLineText) {
  const recognize::Kitchen k;
  TempDir dir;
  const auto path = dir.path / "bad.trace.ndjson";
  const std::string bad =
      R"({"t":0.01,"position":[0.5,0.25,0.299],"linear":[0,0,-0.1],"label":"scrub sponge1"})";
  write_lines(path, {R"({"t":0,"position":[0.5,0.25,0.3],"linear":[0,0,-0.1],)"
                     R"("label":"pick sponge1 table1 jaco"})",
                     bad});
  std::vector<eval::FitTrace> traces{{&*k.task, &*k.model, path.string(), nullptr}};
  ASSERT_FALSE(eval::load_fit_traces(traces, 0.5).has_value());
  ASSERT_TRUE(traces[0].recorded);  // replayed from memory: the line text is read back
  eval::FitOptions o;
  o.folds = 2;
  const eval::FitReport r = eval::fit(traces, o, {});
  ASSERT_TRUE(r.error.has_value());
  EXPECT_EQ(r.error->id, diag::DiagId::TraceUnknownAction);
  EXPECT_EQ(r.error->file, path.string());
  EXPECT_EQ(r.error->line, 2u);
  EXPECT_EQ(r.error->text, bad);
  EXPECT_NE(r.error->message.find("unknown action 'scrub'"), std::string::npos) << r.error->message;
}

TEST(FitErrors, AnUnreadableRecordIsMd0700WithItsColumn) {
  const recognize::Kitchen k;
  TempDir dir;
  const auto path = dir.path / "bad.trace.ndjson";
  write_lines(path, {R"({"t":0,"position":[0.5,0.25,0.3],"linear":[0,0,-0.1]})",
                     R"({"t":"soon","position":[0.5,0.25,0.3],"linear":[0,0,-0.1]})"});
  std::vector<eval::FitTrace> traces{{&*k.task, &*k.model, path.string(), nullptr}};
  const auto e = eval::load_fit_traces(traces, 0.5);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->id, diag::DiagId::TraceBadRecord);
  EXPECT_EQ(e->line, 2u);
  EXPECT_GT(e->column, 0u);
  EXPECT_FALSE(e->text.empty());
}

eval::FitReport report_with(recognize::RecognizerKind kind, double cv_loss, unsigned folds) {
  eval::FitReport r;
  r.recognizer = kind;
  r.folds = folds;
  r.cv.samples = r.train.samples = r.defaults.samples = 10;
  r.cv.sum_log_loss = 10 * cv_loss;
  r.train.sum_log_loss = 10 * (cv_loss + 1);  // judged only without folds
  r.defaults.sum_log_loss = 20;
  return r;
}

TEST(FitReportTable, TheBestIsJudgedOnTheHeldOutScoreAndMarked) {
  using recognize::RecognizerKind;
  const std::vector<eval::FitReport> reports{report_with(RecognizerKind::kArgmax, 0.9, 2),
                                             report_with(RecognizerKind::kFused, 0.4, 2),
                                             report_with(RecognizerKind::kBayes, 0.4, 2)};
  // 0.4 twice: the first of them wins the tie.
  EXPECT_EQ(eval::best_report(reports, eval::FitObjective::kLogLoss), 1u);
  const std::string table = eval::render_fit_table(reports, eval::FitObjective::kLogLoss, 3);
  const auto lines = lines_of(table);
  ASSERT_GE(lines.size(), 5u) << table;
  EXPECT_EQ(lines[0],
            "3 traces, 10 labelled samples; objective log-loss; 2-fold "
            "cross-validation by trace");
  EXPECT_EQ(lines[3].find("argmax"), 0u);
  EXPECT_EQ(lines[3].find("(best)"), std::string::npos);
  EXPECT_EQ(lines[4].find("fused"), 0u);
  EXPECT_NE(lines[4].find("(best)"), std::string::npos) << table;
  EXPECT_EQ(lines[5].find("(best)"), std::string::npos) << table;
  // One report: nothing to compare, nothing marked.
  const std::string one = eval::render_fit_table({reports[0]}, eval::FitObjective::kLogLoss, 1);
  EXPECT_EQ(one.find("(best)"), std::string::npos);
  EXPECT_NE(one.find("1 trace, "), std::string::npos);
}

TEST(FitReportTable, WithoutFoldsTheTrainingScoreIsJudged) {
  using recognize::RecognizerKind;
  std::vector<eval::FitReport> reports{report_with(RecognizerKind::kArgmax, 0.2, 0),
                                       report_with(RecognizerKind::kFused, 0.9, 0)};
  reports[1].train.sum_log_loss = 1;  // fused trains best, argmax cross-validates best
  EXPECT_EQ(eval::best_report(reports, eval::FitObjective::kLogLoss), 1u);
}

TEST(FitReportTable, TheParamsDocumentReadsBackAsTheFittedParameters) {
  eval::FitReport r = report_with(recognize::RecognizerKind::kFused, 0.5, 2);
  const auto specs = recognize::fitted_params(r.recognizer);
  ASSERT_FALSE(specs.empty());
  double v = 0.125;
  for (const auto* spec : specs) {
    if (spec->accepts(v)) spec->ref(r.params) = v;
    v *= 2;
  }
  TempDir dir;
  const auto path = dir.path / "fitted.json";
  const std::string doc = eval::fit_params_document(r, eval::FitObjective::kLogLoss, 4);
  ASSERT_FALSE(doc.empty());
  EXPECT_EQ(doc.back(), '\n');
  ASSERT_TRUE(write_text(path, doc));
  const auto read = recognize::read_params_file(path.string());
  ASSERT_TRUE(read) << read.error().message << "\n" << doc;
  const recognize::ParamsFile& back = *read;
  EXPECT_EQ(back.recognizer, recognize::RecognizerKind::kFused);
  ASSERT_EQ(back.params.size(), specs.size());
  for (std::size_t k = 0; k < specs.size(); ++k) {
    EXPECT_EQ(back.params[k].first, specs[k]->name);
    EXPECT_EQ(back.params[k].second, specs[k]->ref(r.params));
  }
  const json j = json::parse(doc);
  EXPECT_EQ(j["fit"]["traces"], 4);
  EXPECT_EQ(j["fit"]["folds"], 2);
  EXPECT_DOUBLE_EQ(j["fit"]["cross_validated"]["log_loss"].get<double>(), 0.5);
}

TEST(FitCli, RecoversArgmaxBetaFromLabelsDrawnWithIt) {
  TempDir dir;
  const auto trace = dir.path / "sim.trace.ndjson";
  ProcessResult sim =
      mdesc({"simulate", kDomain, kWorld, "--action", "pick sponge1 table1 jaco", "--action",
             "place sponge1 table1 jaco", "--seed", "3", "-o", trace.string()});
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  // Every sample's costs, as argmax sees them.
  ProcessResult scored = mdesc({"score", "--recognizer", "argmax", "--top", "0", "--format",
                                "ndjson", kDomain, kWorld, trace.string()});
  ASSERT_EQ(scored.exit_code, 0) << scored.err;
  std::vector<json> rankings;
  for (const auto& l : lines_of(scored.out)) {
    auto j = json::parse(l);
    if (j.contains("ranking")) rankings.push_back(j);
  }
  // Labels drawn from softmax(-beta C), an action without evidence at the mean cost (as argmax
  // does); samples without any evidence are labelled null (not scored).
  const double beta = 6.0;
  std::mt19937 rng(11);
  std::ofstream out(dir.path / "labelled.trace.ndjson");
  std::size_t k = 0, labelled = 0;
  for (const auto& l : lines_of(slurp(trace))) {
    json j = json::parse(l);
    if (!j.contains("position")) {
      out << j.dump() << "\n";
      continue;
    }
    ASSERT_LT(k, rankings.size());
    const auto& ranking = rankings[k++]["ranking"];
    std::vector<double> costs;
    double sum = 0;
    std::size_t defined = 0;
    for (const auto& a : ranking)
      if (!a["cost"].is_null()) {
        sum += a["cost"].get<double>();
        ++defined;
      }
    if (defined == 0) {
      j["label"] = nullptr;
    } else {
      std::vector<double> w;
      for (const auto& a : ranking)
        w.push_back(std::exp(-beta * (a["cost"].is_null() ? sum / static_cast<double>(defined)
                                                          : a["cost"].get<double>())));
      std::discrete_distribution<std::size_t> pick(w.begin(), w.end());
      j["label"] = ranking[pick(rng)]["action"];
      ++labelled;
    }
    out << j.dump() << "\n";
  }
  out.close();
  ASSERT_GT(labelled, 1000u);
  const auto params = dir.path / "params.json";
  ProcessResult fit = mdesc({"fit", kDomain, kWorld, (dir.path / "labelled.trace.ndjson").string(),
                             "--recognizer", "argmax", "-o", params.string()});
  ASSERT_EQ(fit.exit_code, 0) << fit.err;
  const json p = json::parse(slurp(params));
  EXPECT_EQ(p["recognizer"], "argmax");
  const double fitted = p["params"]["beta"].get<double>();
  EXPECT_NEAR(fitted, beta, 0.15 * beta) << fit.out;
  // The fitted file is applied by --params, and an option given explicitly wins over it.
  ProcessResult with = mdesc({"score", "--params", params.string(), "--format", "ndjson", "--top",
                              "1", kDomain, kWorld, trace.string()});
  ASSERT_EQ(with.exit_code, 0) << with.err;
  // explain names the recognizer it ran: the file's, unless --recognizer says otherwise.
  ProcessResult from_file = mdesc({"explain", kDomain, kWorld, "pick sponge1 table1 jaco",
                                   "--linear", "0", "0", "-0.1", "--params", params.string()});
  ASSERT_EQ(from_file.exit_code, 0) << from_file.err;
  EXPECT_NE(from_file.out.find("argmax recognizer"), std::string::npos) << from_file.out;
  ProcessResult overridden =
      mdesc({"explain", kDomain, kWorld, "pick sponge1 table1 jaco", "--linear", "0", "0", "-0.1",
             "--params", params.string(), "--recognizer", "maxent"});
  ASSERT_EQ(overridden.exit_code, 0) << overridden.err;
  EXPECT_NE(overridden.out.find("maxent recognizer"), std::string::npos) << overridden.out;
  ProcessResult bad = mdesc({"score", "--params", trace.string(), kDomain, kWorld, trace.string()});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--params"), std::string::npos) << bad.err;
}

TEST(FitCli, AllKeepsTheBestByTheCrossValidatedObjective) {
  TempDir dir;
  std::vector<std::string> args{"fit", kDomain, kWorld};
  for (const char* seed : {"1", "2"}) {
    const auto t = dir.path / fmt::format("t{}.trace.ndjson", seed);
    ProcessResult sim = mdesc({"simulate", kDomain, kWorld, "--action", "pick cup1 table1 jaco",
                               "--seed", seed, "--rate", "25", "-o", t.string()});
    ASSERT_EQ(sim.exit_code, 0) << sim.err;
    args.push_back(t.string());
  }
  const auto params = dir.path / "best.json";
  args.insert(args.end(),
              {"--recognizer", "all", "--folds", "2", "-j", "2", "-o", params.string()});
  ProcessResult fit = mdesc(args);
  ASSERT_EQ(fit.exit_code, 0) << fit.err;
  EXPECT_NE(fit.out.find("2-fold cross-validation by trace"), std::string::npos) << fit.out;
  EXPECT_NE(fit.out.find("(best)"), std::string::npos) << fit.out;
  const json p = json::parse(slurp(params));
  EXPECT_EQ(p["fit"]["folds"], 2);
  const std::string best = p["recognizer"];
  EXPECT_NE(fit.out.find(best), std::string::npos);
  // The schema printed by `mdesc schema params` describes the file.
  ProcessResult schema = mdesc({"schema", "params"});
  ASSERT_EQ(schema.exit_code, 0);
  const json s = json::parse(schema.out);
  for (const auto& [name, v] : p["params"].items())
    EXPECT_TRUE(s["properties"]["params"]["properties"].contains(name)) << name;
}

TEST(FitCli, WorldComesFromTheTraceHeaderWhenNotGiven) {
  TempDir dir;
  const auto t = dir.path / "t.trace.ndjson";
  ProcessResult sim = mdesc({"simulate", kDomain, kWorld, "--action", "pick cup1 table1 jaco",
                             "--rate", "25", "-o", t.string()});
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  // Point the header at the world, relative to the trace.
  auto lines = lines_of(slurp(t));
  json h = json::parse(lines[0]);
  h["world"] = std::filesystem::relative(source_dir() / kWorld, dir.path).string();
  lines[0] = h.dump();
  write_lines(t, lines);
  ProcessResult fit = mdesc({"fit", kDomain, t.string(), "--recognizer", "argmax"});
  EXPECT_EQ(fit.exit_code, 0) << fit.err;
  h["world"] = "nowhere.world.json";
  lines[0] = h.dump();
  write_lines(t, lines);
  ProcessResult missing = mdesc({"fit", kDomain, t.string(), "--recognizer", "argmax"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("nowhere.world.json"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace mdesc::testing
