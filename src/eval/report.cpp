#include "mdesc/eval/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <istream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

namespace mdesc::eval {

using nlohmann::ordered_json;

// ---------------------------------------------------------------- runs and parameter sweeps

namespace {

diag::Diagnostic bad_option(std::string message) {
  return diag::failure(diag::DiagId::BadOptionValue, std::move(message));
}

diag::Diagnostic bad_report(std::string message) {
  return diag::failure(diag::DiagId::BadDataFile, std::move(message));
}

}  // namespace

diag::Expected<ParamAxis> parse_axis(const std::string& text) {
  const auto eq = text.find('=');
  const std::string name = text.substr(0, eq);
  const recognize::ParamSpec* def = recognize::find_param(name);
  if (eq == std::string::npos || !def) {
    std::string names;
    for (const auto& p : recognize::param_specs())
      names += fmt::format("{}{}", names.empty() ? "" : ", ", p.name);
    return bad_option(
        fmt::format("--param '{}': expected NAME=V1,V2,... with NAME one of {}", text, names));
  }
  ParamAxis axis{def, {}};
  std::stringstream list(text.substr(eq + 1));
  for (std::string item; std::getline(list, item, ',');) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !def->accepts(v)) {
      return bad_option(fmt::format("--param {}: '{}' is not a valid value", name, item));
    }
    axis.values.push_back(v);
  }
  if (axis.values.empty()) return bad_option(fmt::format("--param {}: no values", name));
  return axis;
}

diag::Expected<std::vector<ParamAxis>> parse_axes(const std::vector<std::string>& texts) {
  std::vector<ParamAxis> axes;
  for (const auto& text : texts) {
    auto axis = parse_axis(text);
    if (!axis) return std::move(axis).error();
    for (const auto& a : axes)
      if (a.def == axis->def)
        return bad_option(fmt::format("--param {} is given twice", a.def->name));
    axes.push_back(std::move(*axis));
  }
  return axes;
}

std::string RunConfig::label() const {
  std::string s = recognizer;
  for (const auto& [n, v] : swept) s += fmt::format(" {}={}", n, v);
  return s;
}

std::vector<std::pair<std::string, double>> RunConfig::params() const {
  recognize::EngineOptions copy = options;
  std::vector<std::pair<std::string, double>> out;
  for (const auto& p : recognize::param_specs()) out.emplace_back(p.name, p.ref(copy));
  return out;
}

diag::Expected<std::vector<RunConfig>> make_runs(const std::string& recognizer,
                                                 const recognize::EngineOptions& base,
                                                 const std::vector<ParamAxis>& axes) {
  const bool all = recognizer == "all";
  // A sweep is a product: three --param of 200 values are 8 million runs per trace. Counted
  // before anything is built, and refused past the budget with the count it would reach.
  std::uint64_t combinations = all ? std::size(recognize::kAllRecognizers) : 1;
  for (const auto& a : axes)
    combinations = std::min<std::uint64_t>(combinations * a.values.size(), kMaxRuns + 1);
  if (combinations > kMaxRuns)
    return bad_option(fmt::format(
        "--param: the sweep has more than {} combinations (the product of the values of each "
        "--param{}); sweep fewer values",
        kMaxRuns, all ? ", times 4 recognizers" : ""));
  std::vector<std::string> recognizers;
  if (all) {
    for (auto k : recognize::kAllRecognizers)
      recognizers.emplace_back(recognize::recognizer_name(k));
  } else {
    recognizers = {recognizer};
  }
  std::vector<RunConfig> runs;
  for (const auto& rec : recognizers) {
    std::vector<std::size_t> at(axes.size(), 0);
    for (;;) {
      RunConfig c{rec, base, {}};
      c.options.recognizer =
          recognize::parse_recognizer(rec).value_or(recognize::kDefaultRecognizer);
      for (std::size_t k = 0; k < axes.size(); ++k) {
        axes[k].def->ref(c.options) = axes[k].values[at[k]];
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

// ---------------------------------------------------------------- the report

diag::Status Report::recompute_totals() {
  totals.assign(runs.size(), Metrics{});
  for (std::size_t k = 0; k < runs.size(); ++k) {
    std::uint64_t counted = 0;
    for (const auto& t : traces) {
      const auto& m = t.metrics[k];
      counted += m.samples + m.null_samples + m.commits;  // each <= kMaxCount: cannot wrap
      if (counted > kMaxCount)
        return bad_report(fmt::format("more than {} samples and commits in all", kMaxCount));
      totals[k].merge(m);
    }
  }
  return {};
}

Report make_report(const std::vector<RunConfig>& runs) {
  Report r;
  for (const auto& [name, value] : runs.front().swept) r.swept.push_back(name);
  for (const auto& c : runs) r.runs.push_back({c.recognizer, c.label(), c.params()});
  return r;
}

// ---------------------------------------------------------------- writing the file format

namespace {

/// JSON text of a value; invalid UTF-8 (a trace's file name may hold any bytes) becomes U+FFFD.
std::string text(const ordered_json& j) {
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

/// A double as JSON: integral values below 2^53 as integers, so that they read "1" (not
/// nlohmann's "1.0") as they always have; non-finite ones as null.
ordered_json number(double v) {
  constexpr double kExact = static_cast<double>(kMaxCount);
  if (!std::isfinite(v)) return nullptr;
  if (v == std::trunc(v) && std::fabs(v) < kExact && !(v == 0 && std::signbit(v)))
    return static_cast<std::int64_t>(v);
  return v;
}

ordered_json numbers(const std::vector<double>& v) {
  ordered_json a = ordered_json::array();
  for (double x : v) a.push_back(number(x));
  return a;
}

ordered_json params_json(const std::vector<std::pair<std::string, double>>& params) {
  ordered_json o = ordered_json::object();
  for (const auto& [name, v] : params) o[name] = number(v);
  return o;
}

ordered_json metrics_json(const Metrics& m) {
  ordered_json cal_count = ordered_json::array(), cal_sum = ordered_json::array(),
               cal_correct = ordered_json::array(), confusion = ordered_json::object();
  for (const auto& bin : m.calibration) {
    cal_count.push_back(bin.count);
    cal_sum.push_back(number(bin.sum_confidence));
    cal_correct.push_back(bin.correct);
  }
  for (const auto& [truth, row] : m.confusion)
    for (const auto& [pred, n] : row) confusion[truth][pred] = n;
  return {{"samples", m.samples},
          {"top1_correct", m.top1_correct},
          {"intention_correct", m.intention_correct},
          {"uncertain", m.uncertain},
          {"sum_p_truth", number(m.sum_p_truth)},
          {"sum_log_loss", number(m.sum_log_loss)},
          {"sum_brier", number(m.sum_brier)},
          {"segments", m.segments},
          {"checkpoint_correct", m.checkpoint_correct},
          {"time_to_first", numbers(m.time_to_first)},
          {"time_to_stable", numbers(m.time_to_stable)},
          {"confusion", confusion},
          {"null_samples", m.null_samples},
          {"null_uncertain", m.null_uncertain},
          {"top_tied", m.top_tied},
          {"top_unbacked", m.top_unbacked},
          {"commits", m.commits},
          {"commits_recognized", m.commits_recognized},
          {"calibration",
           {{"count", cal_count}, {"sum_confidence", cal_sum}, {"correct", cal_correct}}}};
}

ordered_json summary_json(const Summary& s) {
  auto opt = [](const std::optional<double>& v) { return v ? number(*v) : ordered_json(); };
  ordered_json at = ordered_json::object(), per_action = ordered_json::array();
  for (std::size_t k = 0; k < kCheckpointCount; ++k)
    at[fmt::format("{}%", std::lround(kCheckpoints[k] * 100))] = number(s.checkpoint_accuracy[k]);
  for (const auto& a : s.per_action)
    per_action.push_back({{"action", a.action},
                          {"support", a.support},
                          {"precision", number(a.precision)},
                          {"recall", number(a.recall)}});
  return {{"top1_accuracy", number(s.top1_accuracy)},
          {"intention_accuracy", number(s.intention_accuracy)},
          {"uncertain_rate", number(s.uncertain_rate)},
          {"accuracy_at", at},
          {"median_time_to_first", opt(s.median_time_to_first)},
          {"median_time_to_stable", opt(s.median_time_to_stable)},
          {"reached_first_rate", number(s.reached_first_rate)},
          {"reached_stable_rate", number(s.reached_stable_rate)},
          {"mean_p_truth", number(s.mean_p_truth)},
          {"log_loss", number(s.log_loss)},
          {"brier", number(s.brier)},
          {"ece", number(s.ece)},
          {"recognized_at_commit", number(s.recognized_at_commit)},
          {"per_action", per_action}};
}

ordered_json report_json(const Report& r) {
  ordered_json runs = ordered_json::array(), traces = ordered_json::array();
  for (std::size_t k = 0; k < r.runs.size(); ++k)
    runs.push_back({{"recognizer", r.runs[k].recognizer},
                    {"label", r.runs[k].label},
                    {"params", params_json(r.runs[k].params)},
                    {"summary", summary_json(summarize(r.totals[k]))},
                    {"metrics", metrics_json(r.totals[k])}});
  for (const auto& t : r.traces) {
    ordered_json metrics = ordered_json::array();
    for (const auto& m : t.metrics) metrics.push_back(metrics_json(m));
    traces.push_back({{"trace", t.trace}, {"metrics", metrics}});
  }
  return {{"mdesc_eval", 1}, {"swept", r.swept}, {"runs", runs}, {"traces", traces}};
}

// The layout of the file: dump()'s text, with line breaks that keep one run or one trace to a
// few lines of its own.

/// An object as dump() writes it, except that the members named in `breaks` start a new line
/// (`indent` first) and `value` writes each member's value.
template <class Value>
std::string object_text(const ordered_json& o, std::initializer_list<std::string_view> breaks,
                        std::string_view indent, Value value) {
  std::string s = "{";
  for (const auto& [key, v] : o.items()) {
    if (s.size() > 1) s += ',';
    if (std::find(breaks.begin(), breaks.end(), key) != breaks.end())
      s += fmt::format("\n{}", indent);
    s += fmt::format("{}:{}", text(key), value(key, v));
  }
  return s + "}";
}

/// An array with `before` ahead of each element and `after` ahead of the closing bracket.
template <class Element>
std::string array_text(const ordered_json& a, std::string_view before, std::string_view after,
                       Element element) {
  std::string s = "[";
  for (std::size_t k = 0; k < a.size(); ++k)
    s += fmt::format("{}{}{}", k ? "," : "", before, element(a[k]));
  return fmt::format("{}{}]", s, after);
}

}  // namespace

std::string render_json(const Report& report) {
  auto dumped = [](const auto&, const ordered_json& v) { return text(v); };
  auto run = [&](const ordered_json& v) {
    return object_text(v, {"summary", "metrics"}, " ", dumped);
  };
  auto trace = [](const ordered_json& v) {
    return object_text(v, {}, "", [](const std::string& key, const ordered_json& x) {
      return key == "metrics" ? array_text(x, "\n  ", "", text) : text(x);
    });
  };
  const ordered_json doc = report_json(report);
  return object_text(doc, {"runs", "traces"}, "",
                     [&](const std::string& key, const ordered_json& v) {
                       if (key == "runs") return array_text(v, "\n", "\n", run);
                       if (key == "traces") return array_text(v, "\n", "\n", trace);
                       return text(v);
                     }) +
         "\n";
}

// ---------------------------------------------------------------- reading it back

namespace {

/// One metrics object, with every check that it can be the statistics of some samples.
Metrics read_metrics(const ordered_json& x) {
  // A shard of an older mdesc lacks the newer fields: say so, rather than a JSON error.
  auto field = [&](const ordered_json& o, const char* key) -> const ordered_json& {
    if (!o.is_object() || !o.contains(key))
      throw std::runtime_error(
          fmt::format("no \"{}\"; written by an older mdesc eval? re-run eval on its traces", key));
    return o.at(key);
  };
  // Counts are non-negative integers; the JSON parser keeps -1 apart from 1, so check.
  auto count = [&](const ordered_json& v, const std::string& what) {
    if (!v.is_number_unsigned())
      throw std::runtime_error(fmt::format("{}: a non-negative integer expected", what));
    return v.get<std::uint64_t>();
  };
  auto counts = [&](const ordered_json& v, const char* what, std::size_t n) {
    if (!v.is_array() || v.size() != n)
      throw std::runtime_error(fmt::format("{}: {} numbers expected", what, n));
  };
  Metrics m;
  m.samples = count(field(x, "samples"), "samples");
  m.top1_correct = count(field(x, "top1_correct"), "top1_correct");
  m.intention_correct = count(field(x, "intention_correct"), "intention_correct");
  m.uncertain = count(field(x, "uncertain"), "uncertain");
  m.sum_p_truth = field(x, "sum_p_truth").get<double>();
  m.sum_log_loss = field(x, "sum_log_loss").get<double>();
  m.sum_brier = field(x, "sum_brier").get<double>();
  m.segments = count(field(x, "segments"), "segments");
  const auto& cp = field(x, "checkpoint_correct");
  counts(cp, "checkpoint_correct", kCheckpointCount);
  for (std::size_t k = 0; k < kCheckpointCount; ++k) {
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
  counts(bin_count, "calibration.count", kCalibrationBins);
  counts(bin_sum, "calibration.sum_confidence", kCalibrationBins);
  counts(bin_correct, "calibration.correct", kCalibrationBins);
  std::uint64_t binned = 0, binned_correct = 0;
  for (std::size_t b = 0; b < kCalibrationBins; ++b) {
    auto& bin = m.calibration[b];
    bin.count = count(bin_count[b], "calibration.count");
    bin.correct = count(bin_correct[b], "calibration.correct");
    bin.sum_confidence = bin_sum[b].get<double>();
    // Each confidence lies in its bin's interval, so their sum lies in count times it.
    constexpr double kBins = static_cast<double>(kCalibrationBins);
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
      !within(m.sum_log_loss, -std::log(kMinProbability)))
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
  if (m.top1_correct > m.samples || m.intention_correct > m.samples || m.uncertain > m.samples ||
      m.top_tied > m.samples || m.top_unbacked > m.samples || m.null_uncertain > m.null_samples ||
      m.commits_recognized > m.commits || binned > m.samples || binned_correct != m.top1_correct ||
      m.time_to_first.size() != m.segments || m.time_to_stable.size() != m.segments ||
      !std::isfinite(m.sum_p_truth) || !std::isfinite(m.sum_log_loss) ||
      !std::isfinite(m.sum_brier))
    throw std::runtime_error("inconsistent counts");
  return m;
}

}  // namespace

diag::Expected<Report> read_report(std::istream& in) {
  ordered_json j;
  try {
    j = ordered_json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    return bad_report(fmt::format("not JSON: {}", e.what()));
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
      // The parameters in file order (ordered_json), so that a merged output repeats them.
      std::vector<std::pair<std::string, double>> params;
      for (const auto& [name, v] : runs[k].at("params").items())
        params.emplace_back(name, v.get<double>());
      r.runs.push_back({runs[k].at("recognizer").get<std::string>(),
                        runs[k].at("label").get<std::string>(), std::move(params)});
    }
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
        t.metrics.push_back(read_metrics(ms[k]));
      }
      r.traces.push_back(std::move(t));
    }
    if (r.runs.empty()) throw std::runtime_error("no runs");
    // The totals a shard states must be what its traces add up to: a hand-edited total
    // would otherwise vanish silently in the merge, which recomputes them.
    if (auto totals = r.recompute_totals(); !totals)
      throw std::runtime_error(totals.error().message);
    for (std::size_t k = 0; k < runs.size(); ++k) {
      where = fmt::format("/runs/{}/metrics", k);
      if (text(metrics_json(read_metrics(runs[k].at("metrics")))) !=
          text(metrics_json(r.totals[k])))
        throw std::runtime_error("the totals are not the sum of the traces");
    }
    return r;
  } catch (const std::exception& e) {
    return bad_report(fmt::format("{}: not an eval --format json output ({})", where, e.what()));
  }
}

// ---------------------------------------------------------------- merging

diag::Status ReportMerge::add(Report report, const std::string& name) {
  if (!merged_) {
    for (const auto& t : report.traces) from_.emplace(t.trace, name);
    merged_ = std::move(report);
    first_ = name;
    return {};
  }
  bool same = report.runs.size() == merged_->runs.size() && report.swept == merged_->swept;
  for (std::size_t k = 0; same && k < report.runs.size(); ++k)
    same = report.runs[k].label == merged_->runs[k].label &&
           text(params_json(report.runs[k].params)) == text(params_json(merged_->runs[k].params));
  if (!same)
    return bad_report(fmt::format(
        "'{}' has other runs (recognizers or parameters) than '{}'; only outputs of the same "
        "eval command line merge",
        name, first_));
  for (const auto& t : report.traces)
    if (auto it = from_.find(t.trace); it != from_.end())
      return bad_report(fmt::format(
          "trace '{}' is in both '{}' and '{}'; merging it twice would count its samples twice",
          t.trace, it->second, name));
  for (auto& t : report.traces) {
    from_.emplace(t.trace, name);
    merged_->traces.push_back(std::move(t));
  }
  return {};
}

diag::Expected<Report> ReportMerge::finish() && {
  if (!merged_) return bad_report("no report to merge");
  if (auto totals = merged_->recompute_totals(); !totals) return std::move(totals).error();
  return std::move(*merged_);
}

// ---------------------------------------------------------------- tables

namespace {

std::string secs(const std::optional<double>& v) { return v ? fmt::format("{:.2f}s", *v) : "-"; }

/// The shortest text that reads back to the same double; "null" when it is not finite.
std::string num(double v) { return std::isfinite(v) ? fmt::format("{}", v) : "null"; }

/// A CSV field, quoted when it holds a comma, quote or line break (RFC 4180).
std::string csv(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::string render_csv(const Report& r) {
  std::string s = "recognizer,";
  for (const auto& n : r.swept) s += n + ",";
  s += "trace,samples,segments,top1,intention,uncertain,acc10,acc30,acc50,acc70,acc100,"
       "median_time_to_first,median_time_to_stable,mean_p_truth,log_loss,brier,ece,commits,"
       "commits_recognized\n";
  auto row = [&](std::size_t k, const std::string& trace, const Metrics& m) {
    const Summary x = summarize(m);
    s += csv(r.runs[k].recognizer) + ",";
    // The swept values are the run's label after the recognizer: "bayes beta=4 tau=0.5".
    std::stringstream label(r.runs[k].label);
    std::string word;
    label >> word;
    while (label >> word) s += word.substr(word.find('=') + 1) + ",";
    auto opt = [](const std::optional<double>& v) { return v ? num(*v) : std::string(); };
    s += fmt::format("{},{},{},{},{},{}", csv(trace), m.samples, m.segments, num(x.top1_accuracy),
                     num(x.intention_accuracy), num(x.uncertain_rate));
    for (double a : x.checkpoint_accuracy) s += "," + num(a);
    s += fmt::format(",{},{},{},{},{},{},{},{}\n", opt(x.median_time_to_first),
                     opt(x.median_time_to_stable), num(x.mean_p_truth), num(x.log_loss),
                     num(x.brier), num(x.ece), m.commits, m.commits_recognized);
  };
  for (std::size_t k = 0; k < r.runs.size(); ++k) {
    row(k, "*", r.totals[k]);
    for (const auto& t : r.traces) row(k, t.trace, t.metrics[k]);
  }
  return s;
}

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
  const Metrics& m0 = r.totals.front();
  std::string s = fmt::format("{} trace{}, {} labelled samples in {} segments", r.traces.size(),
                              r.traces.size() == 1 ? "" : "s", m0.samples, m0.segments);
  if (m0.null_samples) s += fmt::format(", {} samples labelled null", m0.null_samples);
  s += "\n\n";
  std::vector<std::vector<std::string>> rows{
      {"recognizer", "top-1", "intention", "uncertain", "@10%", "@30%", "@50%", "@70%", "@100%",
       "t-first", "t-stable", "p(truth)", "log-loss", "Brier", "ECE", "at commit"}};
  for (std::size_t k = 0; k < r.runs.size(); ++k) {
    const Summary x = summarize(r.totals[k]);
    std::vector<std::string> row{r.runs[k].label, percent(x.top1_accuracy),
                                 percent(x.intention_accuracy), percent(x.uncertain_rate)};
    for (double a : x.checkpoint_accuracy) row.push_back(percent(a));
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
    const Metrics& m = r.totals[k];
    const Summary x = summarize(m);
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
    for (const auto& m : tr.metrics) row.push_back(percent(summarize(m).top1_accuracy));
    t.push_back(std::move(row));
  }
  return s + table(t);
}

}  // namespace mdesc::eval
