#include "eval.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "mdesc/eval/metrics.hpp"
#include "mdesc/eval/plot.hpp"
#include "output_file.hpp"
#include "timeline_recorder.hpp"
#include "trace_runner.hpp"

namespace mdesc::cli {
namespace {

// ---------------------------------------------------------------- runs and parameter sweeps

using recognize::find_param;
using recognize::param_specs;
using recognize::ParamSpec;

/// One column of the comparison: a recognizer with one set of parameters.
struct RunConfig {
  std::string recognizer;  ///< "bayes", "argmax", "maxent"
  RecognizerCli cli;
  std::vector<std::pair<std::string, double>> swept;  ///< the --param values of this run
  /// "bayes" or "bayes beta=4 tau=0.5": the run's name in tables.
  std::string label() const {
    std::string s = recognizer;
    for (const auto& [n, v] : swept) s += fmt::format(" {}={}", n, v);
    return s;
  }
  /// Every parameter's value, as JSON object text (identifies the run when merging).
  std::string params_json() const {
    recognize::EngineOptions copy = cli.engine;
    std::string s = "{";
    for (const auto& p : param_specs())
      s += fmt::format("{}\"{}\":{}", s.size() > 1 ? "," : "", p.name, json_number(p.ref(copy)));
    return s + "}";
  }
};

struct ParamAxis {
  const ParamSpec* def;
  std::vector<double> values;
};

/// Parses "beta=4,8,16"; an empty optional and `error` set when it is not well formed.
std::optional<ParamAxis> parse_axis(const std::string& text, std::string& error) {
  const auto eq = text.find('=');
  const std::string name = text.substr(0, eq);
  const ParamSpec* def = find_param(name);
  if (eq == std::string::npos || !def) {
    std::string names;
    for (const auto& p : param_specs())
      names += fmt::format("{}{}", names.empty() ? "" : ", ", p.name);
    error = fmt::format("--param '{}': expected NAME=V1,V2,... with NAME one of {}", text, names);
    return std::nullopt;
  }
  ParamAxis axis{def, {}};
  std::stringstream list(text.substr(eq + 1));
  for (std::string item; std::getline(list, item, ',');) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !def->accepts(v)) {
      error = fmt::format("--param {}: '{}' is not a valid value", name, item);
      return std::nullopt;
    }
    axis.values.push_back(v);
  }
  if (axis.values.empty()) {
    error = fmt::format("--param {}: no values", name);
    return std::nullopt;
  }
  return axis;
}

/// The recognizers (all: bayes, argmax, maxent) times every combination of the axes, the
/// first axis varying slowest.
std::vector<RunConfig> make_runs(const EvalOptions& o, const std::vector<ParamAxis>& axes) {
  std::vector<std::string> recognizers;
  if (o.recognizer.recognizer == "all") {
    for (auto k : recognize::kAllRecognizers)
      recognizers.emplace_back(recognize::recognizer_name(k));
  } else {
    recognizers = {o.recognizer.recognizer};
  }
  std::vector<RunConfig> runs;
  for (const auto& rec : recognizers) {
    std::vector<std::size_t> at(axes.size(), 0);
    for (;;) {
      RunConfig c{rec, o.recognizer, {}};
      for (std::size_t k = 0; k < axes.size(); ++k) {
        axes[k].def->ref(c.cli.engine) = axes[k].values[at[k]];
        c.swept.emplace_back(axes[k].def->name, axes[k].values[at[k]]);
      }
      runs.push_back(std::move(c));
      std::size_t k = axes.size();
      while (k > 0 && ++at[k - 1] == axes[k - 1].values.size()) at[--k] = 0;
      if (k == 0) break;
    }
  }
  return runs;
}

// ---------------------------------------------------------------- scoring one trace

/// Turns every labelled sample of one trace into an eval::ScoredSample for one recognizer,
/// and every commit into a recognized-at-commit outcome.
class EvalListener final : public TraceListener {
 public:
  EvalListener(eval::Metrics& m, eval::Timeline* timeline, std::string shown, std::string& err)
      : acc_(m), shown_(std::move(shown)), err_(err) {
    if (timeline) plot_.emplace(*timeline);
  }

  void on_record(const recognize::Engine& e, const trace::TraceRecord& r) override { label(e, r); }

  void on_sample(const recognize::Engine& e, const trace::TraceRecord& r) override {
    label(e, r);
    if (plot_) plot_->sample(e, r.t);
    // What a commit is judged against: the intention of the last sample that carried motion
    // evidence (or had one action feasible, recognized symbolically). Samples without
    // evidence (a still hand before a grasp) do not overwrite it: the belief may drift or
    // tie while the hand rests, but what was recognized is what the operator was doing.
    if (e.sample_had_evidence() || e.feasible().size() == 1)
      if (auto i = e.intention()) recognized_ = e.name(*i);
    if (!labelled_ || failed_) return;
    const auto scores = e.scores();
    constexpr std::size_t kNone = static_cast<std::size_t>(-1);
    std::size_t truth = kNone;  // index of the label in feasible(), if feasible
    if (truth_)
      if (auto f = e.feasible_index(*truth_)) truth = *f;
    eval::ScoredSample s;
    s.t = r.t;
    if (truth_) s.label = truth_name_;
    if (auto top = e.top()) {
      s.top = e.name(*top);
      s.confidence = scores[*top].p;
    }
    s.top_strict = e.top_is_strict();
    s.evidence_backed = e.evidence_backed();
    if (auto i = e.intention()) s.intention = e.name(*i);
    s.p_truth = truth != kNone ? scores[truth].p : 0.0;
    double brier = truth != kNone ? 0.0 : 1.0;  // an infeasible truth: its term is (0 - 1)^2
    for (std::size_t k = 0; k < scores.size(); ++k) {
      const double d = scores[k].p - (k == truth ? 1.0 : 0.0);
      brier += d * d;
    }
    s.brier = truth_ ? brier : 0.0;
    acc_.add(s);
  }

  void on_commit(const recognize::Engine& e, const trace::TraceRecord& r,
                 const std::optional<trace::EventKind>&,
                 const std::optional<recognize::CommitResult>& commit) override {
    std::optional<std::string> committed;
    if (commit) committed = e.name(commit->action);
    if (plot_) plot_->commit(r.t, committed);
    // Commits before the first label are not scored, like the samples there.
    if (labelled_ && !failed_)
      acc_.add_commit(committed, recognized_);
    else
      acc_.finish();
    recognized_.reset();  // the next action starts unrecognized
  }

  void on_end(const recognize::Engine&) override {
    acc_.finish();
    if (plot_) plot_->finish();
  }

  bool done() const override { return failed_; }
  bool failed() const { return failed_; }

 private:
  void label(const recognize::Engine& e, const trace::TraceRecord& r) {
    if (r.label_change == trace::LabelChange::kNone || failed_) return;
    if (plot_) plot_->label(e, r);
    labelled_ = true;
    if (r.label_change == trace::LabelChange::kNull) {
      truth_.reset();
      return;
    }
    auto parsed = e.parse_action(r.label);
    if (!parsed.action) {
      err_ += fmt::format("{}:{}: error: label: {}\n", shown_, r.line, parsed.error);
      failed_ = true;
      return;
    }
    truth_ = std::move(*parsed.action);
    truth_name_ = e.name(*truth_);
  }

  eval::TraceAccumulator acc_;
  std::optional<TimelineRecorder> plot_;
  std::string shown_;
  std::string& err_;
  bool labelled_ = false;  ///< a label was seen (samples before the first are not scored)
  bool failed_ = false;
  std::optional<ground::GroundAction> truth_;
  std::string truth_name_;
  std::optional<std::string> recognized_;  ///< see on_sample
};

// ---------------------------------------------------------------- the report

struct TraceResult {
  std::string trace;
  std::vector<eval::Metrics> metrics;  ///< one per run
};

/// The most runs (recognizer x parameter combinations) one eval makes per trace.
constexpr std::uint64_t kMaxRuns = 10'000;

/// The largest count an eval output may hold: 2^53, where doubles stop counting exactly.
constexpr std::uint64_t kMaxCount = std::uint64_t{1} << 53;

struct Report {
  std::vector<std::string> swept;  ///< names of the swept parameters, in --param order
  struct Run {
    std::string recognizer, label, params_json;
  };
  std::vector<Run> runs;
  std::vector<TraceResult> traces;
  std::vector<eval::Metrics> totals;  ///< one per run: the traces merged in order

  /// Totals are always the per-trace metrics folded in trace order, so that a merge of
  /// several reports gives exactly the same numbers as one run over all their traces.
  /// False, with `error` set, when a count would pass kMaxCount.
  bool recompute_totals(std::string& error) {
    totals.assign(runs.size(), eval::Metrics{});
    for (std::size_t k = 0; k < runs.size(); ++k) {
      std::uint64_t counted = 0;
      for (const auto& t : traces) {
        const auto& m = t.metrics[k];
        counted += m.samples + m.null_samples + m.commits;  // each <= kMaxCount: cannot wrap
        if (counted > kMaxCount) {
          error = fmt::format("more than {} samples and commits in all", kMaxCount);
          return false;
        }
        totals[k].merge(m);
      }
    }
    return true;
  }
};

std::string pct(double v) { return fmt::format("{:.1f}%", 100.0 * v); }
std::string secs(const std::optional<double>& v) { return v ? fmt::format("{:.2f}s", *v) : "-"; }

std::string metrics_json(const eval::Metrics& m) {
  std::string s = fmt::format(
      "{{\"samples\":{},\"top1_correct\":{},\"intention_correct\":{},\"uncertain\":{},"
      "\"sum_p_truth\":{},\"sum_log_loss\":{},\"sum_brier\":{},\"segments\":{},"
      "\"checkpoint_correct\":[",
      m.samples, m.top1_correct, m.intention_correct, m.uncertain, json_number(m.sum_p_truth),
      json_number(m.sum_log_loss), json_number(m.sum_brier), m.segments);
  for (std::size_t k = 0; k < eval::kCheckpointCount; ++k)
    s += fmt::format("{}{}", k ? "," : "", m.checkpoint_correct[k]);
  auto list = [&](const char* key, const std::vector<double>& v) {
    s += fmt::format("],\"{}\":[", key);
    for (std::size_t k = 0; k < v.size(); ++k)
      s += fmt::format("{}{}", k ? "," : "", json_number(v[k]));
  };
  list("time_to_first", m.time_to_first);
  list("time_to_stable", m.time_to_stable);
  s += "],\"confusion\":{";
  bool first_row = true;
  for (const auto& [truth, row] : m.confusion) {
    s += fmt::format("{}{}:{{", first_row ? "" : ",", json_string(truth));
    first_row = false;
    bool first = true;
    for (const auto& [pred, n] : row) {
      s += fmt::format("{}{}:{}", first ? "" : ",", json_string(pred), n);
      first = false;
    }
    s += "}";
  }
  s += fmt::format(
      "}},\"null_samples\":{},\"null_uncertain\":{},\"top_tied\":{},\"top_unbacked\":{},"
      "\"commits\":{},\"commits_recognized\":{},\"calibration\":{{\"count\":[",
      m.null_samples, m.null_uncertain, m.top_tied, m.top_unbacked, m.commits,
      m.commits_recognized);
  for (std::size_t b = 0; b < eval::kCalibrationBins; ++b)
    s += fmt::format("{}{}", b ? "," : "", m.calibration[b].count);
  s += "],\"sum_confidence\":[";
  for (std::size_t b = 0; b < eval::kCalibrationBins; ++b)
    s += fmt::format("{}{}", b ? "," : "", json_number(m.calibration[b].sum_confidence));
  s += "],\"correct\":[";
  for (std::size_t b = 0; b < eval::kCalibrationBins; ++b)
    s += fmt::format("{}{}", b ? "," : "", m.calibration[b].correct);
  return s + "]}}";
}

std::string summary_json(const eval::Summary& s) {
  auto opt = [](const std::optional<double>& v) {
    return v ? json_number(*v) : std::string("null");
  };
  std::string out = fmt::format(
      "{{\"top1_accuracy\":{},\"intention_accuracy\":{},\"uncertain_rate\":{},"
      "\"accuracy_at\":{{",
      json_number(s.top1_accuracy), json_number(s.intention_accuracy),
      json_number(s.uncertain_rate));
  for (std::size_t k = 0; k < eval::kCheckpointCount; ++k)
    out += fmt::format("{}\"{}%\":{}", k ? "," : "", std::lround(eval::kCheckpoints[k] * 100),
                       json_number(s.checkpoint_accuracy[k]));
  out += fmt::format(
      "}},\"median_time_to_first\":{},\"median_time_to_stable\":{},\"reached_first_rate\":{},"
      "\"reached_stable_rate\":{},\"mean_p_truth\":{},\"log_loss\":{},\"brier\":{},\"ece\":{},"
      "\"recognized_at_commit\":{},\"per_action\":[",
      opt(s.median_time_to_first), opt(s.median_time_to_stable), json_number(s.reached_first_rate),
      json_number(s.reached_stable_rate), json_number(s.mean_p_truth), json_number(s.log_loss),
      json_number(s.brier), json_number(s.ece), json_number(s.recognized_at_commit));
  for (std::size_t k = 0; k < s.per_action.size(); ++k) {
    const auto& a = s.per_action[k];
    out += fmt::format("{}{{\"action\":{},\"support\":{},\"precision\":{},\"recall\":{}}}",
                       k ? "," : "", json_string(a.action), a.support, json_number(a.precision),
                       json_number(a.recall));
  }
  return out + "]}";
}

std::string render_json(const Report& r) {
  std::string s = "{\"mdesc_eval\":1,\"swept\":[";
  for (std::size_t k = 0; k < r.swept.size(); ++k)
    s += fmt::format("{}{}", k ? "," : "", json_string(r.swept[k]));
  s += "],\n\"runs\":[\n";
  for (std::size_t k = 0; k < r.runs.size(); ++k)
    s += fmt::format(
        "{{\"recognizer\":{},\"label\":{},\"params\":{},\n \"summary\":{},\n \"metrics\":{}}}{}\n",
        json_string(r.runs[k].recognizer), json_string(r.runs[k].label), r.runs[k].params_json,
        summary_json(eval::summarize(r.totals[k])), metrics_json(r.totals[k]),
        k + 1 < r.runs.size() ? "," : "");
  s += "],\n\"traces\":[\n";
  for (std::size_t i = 0; i < r.traces.size(); ++i) {
    s += fmt::format("{{\"trace\":{},\"metrics\":[", json_string(r.traces[i].trace));
    for (std::size_t k = 0; k < r.runs.size(); ++k)
      s += fmt::format("{}{}", k ? ",\n  " : "\n  ", metrics_json(r.traces[i].metrics[k]));
    s += fmt::format("]}}{}\n", i + 1 < r.traces.size() ? "," : "");
  }
  return s + "]}\n";
}

std::string render_csv(const Report& r) {
  std::string s = "recognizer,";
  for (const auto& n : r.swept) s += n + ",";
  s += "trace,samples,segments,top1,intention,uncertain,acc10,acc30,acc50,acc70,acc100,"
       "median_time_to_first,median_time_to_stable,mean_p_truth,log_loss,brier,ece,commits,"
       "commits_recognized\n";
  auto row = [&](std::size_t k, const std::string& trace, const eval::Metrics& m) {
    const eval::Summary x = eval::summarize(m);
    s += csv_field(r.runs[k].recognizer) + ",";
    // The swept values are the run's label after the recognizer: "bayes beta=4 tau=0.5".
    std::stringstream label(r.runs[k].label);
    std::string word;
    label >> word;
    while (label >> word) s += word.substr(word.find('=') + 1) + ",";
    auto opt = [](const std::optional<double>& v) { return v ? json_number(*v) : std::string(); };
    s += fmt::format("{},{},{},{},{},{}", csv_field(trace), m.samples, m.segments,
                     json_number(x.top1_accuracy), json_number(x.intention_accuracy),
                     json_number(x.uncertain_rate));
    for (double a : x.checkpoint_accuracy) s += "," + json_number(a);
    s += fmt::format(",{},{},{},{},{},{},{},{}\n", opt(x.median_time_to_first),
                     opt(x.median_time_to_stable), json_number(x.mean_p_truth),
                     json_number(x.log_loss), json_number(x.brier), json_number(x.ece), m.commits,
                     m.commits_recognized);
  };
  for (std::size_t k = 0; k < r.runs.size(); ++k) {
    row(k, "*", r.totals[k]);
    for (const auto& t : r.traces) row(k, t.trace, t.metrics[k]);
  }
  return s;
}

/// Left-aligned first column, right-aligned others, two spaces apart.
std::string table(const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> w;
  for (const auto& r : rows)
    for (std::size_t c = 0; c < r.size(); ++c) {
      if (w.size() <= c) w.push_back(0);
      w[c] = std::max(w[c], r[c].size());
    }
  std::string s;
  for (const auto& r : rows) {
    std::string line;
    for (std::size_t c = 0; c < r.size(); ++c)
      line += c == 0 ? fmt::format("{:<{}}", r[c], w[c]) : fmt::format("  {:>{}}", r[c], w[c]);
    while (!line.empty() && line.back() == ' ') line.pop_back();
    s += line + "\n";
  }
  return s;
}

std::string render_text(const Report& r) {
  const eval::Metrics& m0 = r.totals.front();
  std::string s = fmt::format("{} trace{}, {} labelled samples in {} segments", r.traces.size(),
                              r.traces.size() == 1 ? "" : "s", m0.samples, m0.segments);
  if (m0.null_samples) s += fmt::format(", {} samples labelled null", m0.null_samples);
  s += "\n\n";
  std::vector<std::vector<std::string>> rows{
      {"recognizer", "top-1", "intention", "uncertain", "@10%", "@30%", "@50%", "@70%", "@100%",
       "t-first", "t-stable", "p(truth)", "log-loss", "Brier", "ECE", "at commit"}};
  for (std::size_t k = 0; k < r.runs.size(); ++k) {
    const eval::Summary x = eval::summarize(r.totals[k]);
    std::vector<std::string> row{r.runs[k].label, pct(x.top1_accuracy), pct(x.intention_accuracy),
                                 pct(x.uncertain_rate)};
    for (double a : x.checkpoint_accuracy) row.push_back(pct(a));
    row.push_back(secs(x.median_time_to_first));
    row.push_back(secs(x.median_time_to_stable));
    row.push_back(fmt::format("{:.3f}", x.mean_p_truth));
    row.push_back(fmt::format("{:.3f}", x.log_loss));
    row.push_back(fmt::format("{:.3f}", x.brier));
    row.push_back(fmt::format("{:.3f}", x.ece));
    row.push_back(fmt::format("{} of {}", r.totals[k].commits_recognized, r.totals[k].commits));
    rows.push_back(std::move(row));
  }
  s += table(rows);
  s += "\ntop-1: the label strictly leads on evidence (a tie at the top, or a belief no evidence\n"
       "has moved, is a miss); @N%: top-1 at N% of each labelled segment; t-first / t-stable:\n"
       "median time from a segment's start until the truth is top-1 / top-1 for good; ECE:\n"
       "expected calibration error of the top probability (10 bins); at commit: commits of the\n"
       "action last recognized on evidence before them, of all commits.\n";
  if (!r.swept.empty()) return s;  // a sweep compares rows; details: --format csv or json

  for (std::size_t k = 0; k < r.runs.size(); ++k) {
    const eval::Metrics& m = r.totals[k];
    const eval::Summary x = eval::summarize(m);
    std::vector<std::string> actions;
    for (const auto& a : x.per_action) actions.push_back(a.action);
    s += fmt::format("\nConfusion ({}): rows = labelled action, columns = intention\n",
                     r.runs[k].label);
    std::vector<std::vector<std::string>> c{{"labelled \\ intention"}};
    for (std::size_t j = 0; j < actions.size(); ++j) c[0].push_back(fmt::format("[{}]", j + 1));
    for (const char* h : {"uncertain", "support", "precision", "recall"}) c[0].push_back(h);
    for (std::size_t i = 0; i < actions.size(); ++i) {
      std::vector<std::string> row{fmt::format("[{}] {}", i + 1, actions[i])};
      const auto it = m.confusion.find(actions[i]);
      auto count = [&](const std::string& pred) -> std::string {
        if (it == m.confusion.end()) return ".";
        const auto jt = it->second.find(pred);
        return jt == it->second.end() ? "." : fmt::format("{}", jt->second);
      };
      for (const auto& a : actions) row.push_back(count(a));
      row.push_back(count("uncertain"));
      row.push_back(fmt::format("{}", x.per_action[i].support));
      row.push_back(fmt::format("{:.2f}", x.per_action[i].precision));
      row.push_back(fmt::format("{:.2f}", x.per_action[i].recall));
      c.push_back(std::move(row));
    }
    s += table(c);
  }

  s += "\nPer trace (top-1 accuracy)\n";
  std::vector<std::vector<std::string>> t{{"trace", "samples"}};
  for (const auto& run : r.runs) t[0].push_back(run.label);
  for (const auto& tr : r.traces) {
    std::vector<std::string> row{tr.trace, fmt::format("{}", tr.metrics.front().samples)};
    for (const auto& m : tr.metrics) row.push_back(pct(eval::summarize(m).top1_accuracy));
    t.push_back(std::move(row));
  }
  return s + table(t);
}

// ---------------------------------------------------------------- merging JSON outputs

/// Reads one eval --format json output back; `error` says where it is wrong.
std::optional<Report> read_report(const std::string& path, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = fmt::format("mdesc: error: cannot read '{}'\n", path);
    return std::nullopt;
  }
  nlohmann::ordered_json j;
  try {
    j = nlohmann::ordered_json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    error = fmt::format("{}: error: not JSON: {}\n", path, e.what());
    return std::nullopt;
  }
  std::string where;
  try {
    Report r;
    where = "/mdesc_eval";
    if (j.at("mdesc_eval").get<int>() != 1) throw std::runtime_error("unsupported version");
    where = "/swept";
    for (const auto& n : j.at("swept")) r.swept.push_back(n.get<std::string>());
    const auto& runs = j.at("runs");
    for (std::size_t k = 0; k < runs.size(); ++k) {
      where = fmt::format("/runs/{}", k);
      // The parameters as this program writes them (key order kept: ordered_json), so that
      // a merged output repeats them byte for byte.
      std::string params = "{";
      for (const auto& [name, v] : runs[k].at("params").items())
        params += fmt::format("{}{}:{}", params.size() > 1 ? "," : "", json_string(name),
                              json_number(v.get<double>()));
      r.runs.push_back({runs[k].at("recognizer").get<std::string>(),
                        runs[k].at("label").get<std::string>(), params + "}"});
    }
    auto metrics = [&](const nlohmann::ordered_json& x) {
      // A shard of an older mdesc lacks the newer fields: say so, rather than a JSON error.
      auto field = [&](const nlohmann::ordered_json& o,
                       const char* key) -> const nlohmann::ordered_json& {
        if (!o.is_object() || !o.contains(key))
          throw std::runtime_error(fmt::format(
              "no \"{}\"; written by an older mdesc eval? re-run eval on its traces", key));
        return o.at(key);
      };
      // Counts are non-negative integers; the JSON parser keeps -1 apart from 1, so check.
      auto count = [&](const nlohmann::ordered_json& v, const std::string& what) {
        if (!v.is_number_unsigned())
          throw std::runtime_error(fmt::format("{}: a non-negative integer expected", what));
        return v.get<std::uint64_t>();
      };
      auto counts = [&](const nlohmann::ordered_json& v, const char* what, std::size_t n) {
        if (!v.is_array() || v.size() != n)
          throw std::runtime_error(fmt::format("{}: {} numbers expected", what, n));
      };
      eval::Metrics m;
      m.samples = count(field(x, "samples"), "samples");
      m.top1_correct = count(field(x, "top1_correct"), "top1_correct");
      m.intention_correct = count(field(x, "intention_correct"), "intention_correct");
      m.uncertain = count(field(x, "uncertain"), "uncertain");
      m.sum_p_truth = field(x, "sum_p_truth").get<double>();
      m.sum_log_loss = field(x, "sum_log_loss").get<double>();
      m.sum_brier = field(x, "sum_brier").get<double>();
      m.segments = count(field(x, "segments"), "segments");
      const auto& cp = field(x, "checkpoint_correct");
      counts(cp, "checkpoint_correct", eval::kCheckpointCount);
      for (std::size_t k = 0; k < eval::kCheckpointCount; ++k) {
        m.checkpoint_correct[k] = count(cp[k], "checkpoint_correct");
        if (m.checkpoint_correct[k] > m.segments)
          throw std::runtime_error("checkpoint_correct > segments");
      }
      m.time_to_first = field(x, "time_to_first").get<std::vector<double>>();
      m.time_to_stable = field(x, "time_to_stable").get<std::vector<double>>();
      for (const auto& [truth, row] : field(x, "confusion").items())
        for (const auto& [pred, n] : row.items()) m.confusion[truth][pred] = count(n, "confusion");
      m.null_samples = count(field(x, "null_samples"), "null_samples");
      m.null_uncertain = count(field(x, "null_uncertain"), "null_uncertain");
      m.top_tied = count(field(x, "top_tied"), "top_tied");
      m.top_unbacked = count(field(x, "top_unbacked"), "top_unbacked");
      m.commits = count(field(x, "commits"), "commits");
      m.commits_recognized = count(field(x, "commits_recognized"), "commits_recognized");
      const auto& cal = field(x, "calibration");
      const auto& bin_count = field(cal, "count");
      const auto& bin_sum = field(cal, "sum_confidence");
      const auto& bin_correct = field(cal, "correct");
      counts(bin_count, "calibration.count", eval::kCalibrationBins);
      counts(bin_sum, "calibration.sum_confidence", eval::kCalibrationBins);
      counts(bin_correct, "calibration.correct", eval::kCalibrationBins);
      std::uint64_t binned = 0, binned_correct = 0;
      for (std::size_t b = 0; b < eval::kCalibrationBins; ++b) {
        auto& bin = m.calibration[b];
        bin.count = count(bin_count[b], "calibration.count");
        bin.correct = count(bin_correct[b], "calibration.correct");
        bin.sum_confidence = bin_sum[b].get<double>();
        // Each confidence lies in its bin's interval, so their sum lies in count times it.
        constexpr double kBins = static_cast<double>(eval::kCalibrationBins);
        const double lo = static_cast<double>(b) / kBins;
        const double hi = static_cast<double>(b + 1) / kBins;
        const double n = static_cast<double>(bin.count);
        const double slack = 1e-9 * (n + 1);
        if (bin.correct > bin.count || !std::isfinite(bin.sum_confidence) ||
            bin.sum_confidence < lo * n - slack || bin.sum_confidence > hi * n + slack)
          throw std::runtime_error(fmt::format("calibration bin {}: inconsistent", b));
        binned += bin.count;
        binned_correct += bin.correct;
      }
      // The sums are of per-sample values in known ranges: p in [0, 1], Brier in [0, 2], the
      // log-loss in [0, -ln(kMinProbability)]; times are -1 (never) or a non-negative time.
      const double n = static_cast<double>(m.samples);
      const double slack = 1e-9 * (n + 1);
      auto within = [&](double v, double hi) {
        return std::isfinite(v) && v >= -slack && v <= hi * n + slack;
      };
      if (!within(m.sum_p_truth, 1.0) || !within(m.sum_brier, 2.0) ||
          !within(m.sum_log_loss, -std::log(eval::kMinProbability)))
        throw std::runtime_error("a sum outside what that many samples can give");
      for (const auto* times : {&m.time_to_first, &m.time_to_stable})
        for (double v : *times)
          if (!std::isfinite(v) || (v < 0 && v != -1.0))
            throw std::runtime_error("a time that is neither -1 nor >= 0");
      std::uint64_t confused = 0;
      for (const auto& [truth, row] : m.confusion)
        for (const auto& [pred, c] : row) confused += std::min(c, m.samples + 1);
      if (confused != m.samples)
        throw std::runtime_error("the confusion matrix does not count every sample once");
      // Beyond 2^53 the sums of doubles beside these counts lose exactness; no real run is
      // near it, and a merge adds shards within it (add_checked).
      if (m.samples > kMaxCount || m.null_samples > kMaxCount || m.commits > kMaxCount)
        throw std::runtime_error(fmt::format("a count above {}", kMaxCount));
      if (m.top1_correct > m.samples || m.intention_correct > m.samples ||
          m.uncertain > m.samples || m.top_tied > m.samples || m.top_unbacked > m.samples ||
          m.null_uncertain > m.null_samples || m.commits_recognized > m.commits ||
          binned > m.samples || binned_correct != m.top1_correct ||
          m.time_to_first.size() != m.segments || m.time_to_stable.size() != m.segments ||
          !std::isfinite(m.sum_p_truth) || !std::isfinite(m.sum_log_loss) ||
          !std::isfinite(m.sum_brier))
        throw std::runtime_error("inconsistent counts");
      return m;
    };
    const auto& traces = j.at("traces");
    std::set<std::string> seen;
    for (std::size_t i = 0; i < traces.size(); ++i) {
      where = fmt::format("/traces/{}", i);
      TraceResult t{traces[i].at("trace").get<std::string>(), {}};
      if (!seen.insert(t.trace).second)
        throw std::runtime_error(fmt::format("trace '{}' is listed twice", t.trace));
      const auto& ms = traces[i].at("metrics");
      if (ms.size() != r.runs.size())
        throw std::runtime_error("one metrics object per run expected");
      for (std::size_t k = 0; k < ms.size(); ++k) {
        where = fmt::format("/traces/{}/metrics/{}", i, k);
        t.metrics.push_back(metrics(ms[k]));
      }
      r.traces.push_back(std::move(t));
    }
    if (r.runs.empty()) throw std::runtime_error("no runs");
    // The totals a shard states must be what its traces add up to: a hand-edited total
    // would otherwise vanish silently in the merge, which recomputes them.
    std::string overflow;
    if (!r.recompute_totals(overflow)) throw std::runtime_error(overflow);
    for (std::size_t k = 0; k < runs.size(); ++k) {
      where = fmt::format("/runs/{}/metrics", k);
      if (metrics_json(metrics(runs[k].at("metrics"))) != metrics_json(r.totals[k]))
        throw std::runtime_error("the totals are not the sum of the traces");
    }
    return r;
  } catch (const std::exception& e) {
    error = fmt::format("{}: error: {}: not an eval --format json output ({})\n", path, where,
                        e.what());
    return std::nullopt;
  }
}

// ---------------------------------------------------------------- output

int emit(const EvalOptions& o, const Report& r, const eval::Timeline* timeline, Io& io) {
  switch (o.format) {
    case EvalFormat::kText:
      io.out << render_text(r);
      break;
    case EvalFormat::kJson:
      io.out << render_json(r);
      break;
    case EvalFormat::kCsv:
      io.out << render_csv(r);
      break;
  }
  io.out.flush();
  if (!o.plot.empty()) {
    // FILE.svg: the confusion matrix; FILE-reliability.svg beside it; FILE-timeline.svg for
    // one trace. Each is written whole or not at all.
    std::string stem = o.plot;
    if (stem.size() > 4 && stem.compare(stem.size() - 4, 4, ".svg") == 0)
      stem.resize(stem.size() - 4);
    std::vector<std::pair<std::string, std::string>> files{
        {o.plot, eval::confusion_svg(r.totals.front(), "Confusion: " + r.runs.front().label)},
        {stem + "-reliability.svg",
         eval::reliability_svg(r.totals.front(), "Reliability: " + r.runs.front().label)}};
    if (timeline) files.emplace_back(stem + "-timeline.svg", eval::timeline_svg(*timeline));
    for (const auto& [path, svg] : files)
      if (auto e = write_file_atomically(path, svg); !e.empty()) {
        io.err << "mdesc: error: " << e << "\n";
        return kExitInput;
      }
  }
  if (o.min_accuracy) {
    const double a = eval::summarize(r.totals.front()).top1_accuracy;
    if (a < *o.min_accuracy) {
      io.err << fmt::format(
          "mdesc: eval: evidence-backed top-1 accuracy {:.4f} of {} is below --min-accuracy {}\n",
          a, r.runs.front().label, *o.min_accuracy);
      return kExitFindings;
    }
  }
  return kExitOk;
}

int run_merge(const EvalOptions& o, Io& io) {
  std::optional<Report> merged;
  std::map<std::string, std::string> from;  ///< trace -> the shard it came from
  for (const auto& path : o.merge) {
    std::string error;
    auto r = read_report(path, error);
    if (!r) {
      io.err << error;
      return kExitInput;
    }
    if (!merged) {
      for (const auto& t : r->traces) from.emplace(t.trace, path);
      merged = std::move(r);
      continue;
    }
    bool same = r->runs.size() == merged->runs.size() && r->swept == merged->swept;
    for (std::size_t k = 0; same && k < r->runs.size(); ++k)
      same = r->runs[k].label == merged->runs[k].label &&
             r->runs[k].params_json == merged->runs[k].params_json;
    if (!same) {
      io.err << fmt::format(
          "mdesc: error: '{}' has other runs (recognizers or parameters) than '{}'; only outputs "
          "of "
          "the same eval command line merge\n",
          path, o.merge.front());
      return kExitInput;
    }
    for (auto& t : r->traces) {
      if (auto it = from.find(t.trace); it != from.end()) {
        io.err << fmt::format(
            "mdesc: error: trace '{}' is in both '{}' and '{}'; merging it twice would count its "
            "samples "
            "twice\n",
            t.trace, it->second, path);
        return kExitInput;
      }
      from.emplace(t.trace, path);
      merged->traces.push_back(std::move(t));
    }
  }
  if (std::string error; !merged->recompute_totals(error)) {
    io.err << "mdesc: error: --merge: " << error << '\n';
    return kExitInput;
  }
  return emit(o, *merged, nullptr, io);
}

}  // namespace

void setup_eval(CLI::App& app, RunState& state) {
  auto o = std::make_shared<EvalOptions>();
  auto* sub = app.add_subcommand(
      "eval", "Measure how well the recognizers find the labelled actions of traces");
  sub->add_option("DOMAIN", o->paths.domain, "PDDL domain file")->type_name("PDDL");
  sub->add_option("WORLD", o->paths.world,
                  "World: a *.world.json file or a PDDL problem (optional when every trace's "
                  "header names one)")
      ->type_name("JSON|PDDL");
  sub->add_option("TRACE", o->traces, "Labelled traces (*.ndjson, *.csv; '-' reads standard input)")
      ->type_name("NDJSON|CSV");
  add_recognizer_options(sub, o->recognizer, /*allow_all=*/true);
  sub->add_option("--param", o->params,
                  "Sweep a parameter: NAME=V1,V2,... (repeatable; one row per combination)")
      ->type_name("NAME=VALUES")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  sub->add_option(
         "--min-accuracy", o->min_accuracy,
         "Exit 1 when the (first) recognizer's evidence-backed top-1 accuracy is below this")
      ->check(finite_range(0.0, 1.0));
  const std::map<std::string, EvalFormat> formats{
      {"text", EvalFormat::kText}, {"json", EvalFormat::kJson}, {"csv", EvalFormat::kCsv}};
  sub->add_option("--format", o->format, "Output format: text, json or csv")
      ->transform(CLI::CheckedTransformer(formats, CLI::ignore_case))
      ->default_str("text");
  sub->add_option("--plot", o->plot,
                  "Write the confusion matrix to FILE.svg, the reliability diagram to "
                  "FILE-reliability.svg (one trace: also FILE-timeline.svg)")
      ->type_name("SVG");
  sub->add_option("--merge", o->merge, "Merge eval --format json outputs instead of reading traces")
      ->type_name("JSON")
      ->take_all();
  sub->add_option("-j,--jobs", o->jobs,
                  "Evaluate this many traces at once (results do not depend on it)")
      ->check(CLI::Range(1u, 256u))
      ->default_val(1);
  add_world_options(sub, o->paths, o->color);
  sub->footer(
      "Example:\n"
      "  mdesc eval domains/kitchen.pddl examples/kitchen/kitchen.world.json \\\n"
      "      examples/kitchen/study/*.trace.ndjson --recognizer all\n"
      "\n"
      "Traces carry the truth as 'label' lines (docs/formats.md): a label holds until the\n"
      "next one; null means no action intended. Shard a corpus with --format json and combine\n"
      "with 'mdesc eval --merge a.json b.json'. top-1 credits a sample only when the label\n"
      "strictly leads on evidence: a tie at the top is a miss. Exit status: 0 success, 1 below\n"
      "--min-accuracy, 2 usage or input error.");
  sub->final_callback([o, &state] { state.exit_code = run_eval(*o, state.io); });
}

int run_eval(const EvalOptions& o, Io& io) {
  if (!o.merge.empty()) {
    if (!o.paths.domain.empty()) {
      io.err << "mdesc: error: --merge reads eval JSON outputs; give no DOMAIN, WORLD or TRACE\n";
      return kExitInput;
    }
    return run_merge(o, io);
  }
  SessionPaths paths = o.paths;
  std::vector<std::string> traces = o.traces;
  world_may_be_a_trace(paths, traces);
  if (paths.domain.empty() || traces.empty()) {
    io.err << "mdesc: error: eval needs DOMAIN WORLD TRACE... (or --merge FILE.json...)\n"
              "Run 'mdesc eval --help' for more information.\n";
    return kExitInput;
  }
  if (std::count(traces.begin(), traces.end(), "-") > 1) {
    io.err << "mdesc: error: standard input ('-') can be read only once\n";
    return kExitInput;
  }
  std::vector<ParamAxis> axes;
  for (const auto& text : o.params) {
    std::string error;
    auto axis = parse_axis(text, error);
    if (!axis) {
      io.err << "mdesc: error: " << error << "\n";
      return kExitInput;
    }
    for (const auto& a : axes)
      if (a.def == axis->def) {
        io.err << fmt::format("mdesc: error: --param {} is given twice\n", a.def->name);
        return kExitInput;
      }
    axes.push_back(std::move(*axis));
  }
  // A trace given twice would count its samples twice, and its output could not be merged.
  for (std::set<std::string> seen; const auto& t : traces)
    if (!seen.insert(t).second) {
      io.err << fmt::format("mdesc: error: trace '{}' is given twice\n", t);
      return kExitInput;
    }
  SessionSet sessions(paths, io, o.color);
  std::vector<Session*> session_of;  // per trace, resolved before any thread starts
  for (const auto& t : traces) {
    session_of.push_back(sessions.for_trace(t));
    if (!session_of.back()) return kExitInput;
  }

  Report report;
  for (const auto& a : axes) report.swept.emplace_back(a.def->name);
  EvalOptions resolved = o;
  if (!resolve_recognizer(resolved.recognizer, io)) return kExitInput;
  // A sweep is a product: three --param of 200 values are 8 million runs per trace. Counted
  // before anything is built, and refused past the budget with the count it would reach.
  std::uint64_t combinations =
      resolved.recognizer.recognizer == "all" ? std::size(recognize::kAllRecognizers) : 1;
  for (const auto& a : axes)
    combinations = std::min<std::uint64_t>(combinations * a.values.size(), kMaxRuns + 1);
  if (combinations > kMaxRuns) {
    io.err << fmt::format(
        "mdesc: error: --param: the sweep has more than {} combinations (the product of the "
        "values of each --param{}); sweep fewer values\n",
        kMaxRuns, resolved.recognizer.recognizer == "all" ? ", times 4 recognizers" : "");
    return kExitInput;
  }
  const std::vector<RunConfig> runs = make_runs(resolved, axes);
  for (const auto& c : runs) report.runs.push_back({c.recognizer, c.label(), c.params_json()});

  const bool want_timeline = !o.plot.empty() && traces.size() == 1;
  eval::Timeline timeline;
  struct Slot {
    TraceResult result;
    std::string err;
    int code = kExitOk;
    bool done = false;
  };
  std::vector<Slot> slots(traces.size());
  auto evaluate = [&](std::size_t i) {
    Slot& slot = slots[i];
    const std::string& path = traces[i];
    slot.result.trace = path;
    slot.result.metrics.resize(runs.size());
    const std::string shown = path == "-" ? "<stdin>" : path;
    for (std::size_t k = 0; k < runs.size() && slot.code == kExitOk; ++k) {
      const auto kind =
          recognize::parse_recognizer(runs[k].recognizer).value_or(recognize::kDefaultRecognizer);
      recognize::Engine engine(*session_of[i]->task, *session_of[i]->model,
                               engine_options(runs[k].cli, kind));
      EvalListener listener(slot.result.metrics[k], want_timeline && k == 0 ? &timeline : nullptr,
                            shown, slot.err);
      TraceRunOptions ro;
      ro.max_gap = runs[k].cli.engine.max_gap;
      slot.code = run_trace(engine, path, ro, listener, slot.err);
      if (listener.failed()) slot.code = kExitInput;
      if (path == "-" && k + 1 < runs.size()) {
        slot.err +=
            "mdesc: error: standard input can be evaluated with one run only (not with all or "
            "--param)\n";
        slot.code = kExitInput;
      }
    }
  };

  // Progress only for people watching: a TTY on stderr and enough files to wait for.
  const bool progress = io.err_is_tty && traces.size() >= 8;
  auto show_progress = [&](std::size_t done) {
    if (!progress) return;
    constexpr std::size_t kWidth = 30;
    const std::size_t filled = done * kWidth / traces.size();
    // A progress bar is mdesc's own terminal control: unfiltered (numbers and fixed words only).
    io.err_raw() << fmt::format("\r[{}{}] {}/{} traces", std::string(filled, '#'),
                                std::string(kWidth - filled, '.'), done, traces.size())
                 << (done == traces.size() ? "\r\033[K" : "") << std::flush;
  };
  const unsigned jobs = std::min<unsigned>(o.jobs, static_cast<unsigned>(traces.size()));
  if (jobs <= 1) {
    for (std::size_t i = 0; i < slots.size(); ++i) {
      evaluate(i);
      show_progress(i + 1);
    }
  } else {
    std::atomic<std::size_t> next{0};
    std::mutex m;
    std::condition_variable cv;
    std::size_t finished = 0;
    std::vector<std::thread> pool;
    for (unsigned j = 0; j < jobs; ++j)
      pool.emplace_back([&] {
        for (std::size_t i; (i = next.fetch_add(1)) < slots.size();) {
          evaluate(i);
          std::lock_guard lock(m);
          ++finished;
          cv.notify_all();
        }
      });
    for (std::size_t seen = 0; seen < slots.size();) {
      std::unique_lock lock(m);
      cv.wait(lock, [&] { return finished > seen; });
      seen = finished;
      lock.unlock();
      show_progress(seen);
    }
    for (auto& t : pool) t.join();
  }
  int code = kExitOk;
  for (auto& slot : slots) {  // in file order, whatever order they finished in
    io.err << slot.err;
    code = std::max(code, slot.code);
    report.traces.push_back(std::move(slot.result));
  }
  if (code != kExitOk) return code;
  if (std::string error; !report.recompute_totals(error)) {
    io.err << "mdesc: error: " << error << '\n';
    return kExitInput;
  }
  if (want_timeline) timeline.title = fmt::format("{} ({})", traces.front(), runs.front().label());
  return emit(o, report, want_timeline ? &timeline : nullptr, io);
}

}  // namespace mdesc::cli
