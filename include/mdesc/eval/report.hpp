#pragma once
// The report of `mdesc eval` (docs/evaluation.md): recognition metrics per trace and in total
// for each run (one recognizer with one combination of swept parameters); the parameter sweeps
// that make the runs; the report's JSON file format, written and read back so that the shards
// of a corpus merge exactly; and its text and CSV tables. Nothing here prints: a failure is
// returned as a diag::Expected or diag::Status (MD0900 for an option, MD0902 for a report file).
//
// Example:
// ```
// auto axes = eval::parse_axes({"beta=4,8"});                   // or axes.error() says why
// auto runs = eval::make_runs("all", recognize::EngineOptions{}, *axes);
// eval::Report report = eval::make_report(*runs);
// report.traces.push_back({"a.ndjson", metrics_of_each_run});   // eval::Metrics per run
// if (auto totals = report.recompute_totals(); !totals) fail(totals.error());
// std::string json = eval::render_json(report);                 // read_report() reads it back
// ```

#include <cstdint>
#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mdesc/diag/expected.hpp"
#include "mdesc/eval/metrics.hpp"
#include "mdesc/recognize/engine.hpp"
#include "mdesc/recognize/params.hpp"

namespace mdesc::eval {

// ---------------------------------------------------------------- runs and parameter sweeps

/// The most runs (recognizer x parameter combinations) one eval makes per trace.
inline constexpr std::uint64_t kMaxRuns = 10'000;

/// One swept parameter: `--param beta=4,8,16`.
struct ParamAxis {
  const recognize::ParamSpec* def = nullptr;
  std::vector<double> values;
};

/// Parses "beta=4,8,16"; MD0900 (BadOptionValue) when it is not well formed.
diag::Expected<ParamAxis> parse_axis(const std::string& text);

/// Parses every `--param` text in order; a parameter swept twice is an MD0900 too.
diag::Expected<std::vector<ParamAxis>> parse_axes(const std::vector<std::string>& texts);

/// One column of the comparison: a recognizer with one set of parameters.
struct RunConfig {
  std::string recognizer;            ///< "fused", "bayes", "argmax", "maxent"
  recognize::EngineOptions options;  ///< the engine's: the recognizer and the swept values set
  std::vector<std::pair<std::string, double>> swept;  ///< the --param values of this run
  /// "bayes" or "bayes beta=4 tau=0.5": the run's name in tables.
  std::string label() const;
  /// Every parameter's value (recognize::param_specs() order): identifies the run in a merge.
  std::vector<std::pair<std::string, double>> params() const;
};

/// The runs of `recognizer` ("all": every one of recognize::kAllRecognizers) times every
/// combination of the axes, the first axis varying slowest, each from `base`. MD0900 when
/// there would be more than kMaxRuns of them.
diag::Expected<std::vector<RunConfig>> make_runs(const std::string& recognizer,
                                                 const recognize::EngineOptions& base,
                                                 const std::vector<ParamAxis>& axes);

// ---------------------------------------------------------------- the report

/// The largest count a report may hold: 2^53, where doubles stop counting exactly.
inline constexpr std::uint64_t kMaxCount = std::uint64_t{1} << 53;

struct TraceResult {
  std::string trace;
  std::vector<Metrics> metrics;  ///< one per run
};

struct Report {
  std::vector<std::string> swept;  ///< names of the swept parameters, in --param order
  struct Run {
    std::string recognizer, label;
    std::vector<std::pair<std::string, double>> params;  ///< RunConfig::params(), in file order
  };
  std::vector<Run> runs;
  std::vector<TraceResult> traces;
  std::vector<Metrics> totals;  ///< one per run: the traces merged in order

  /// Totals are always the per-trace metrics folded in trace order, so that a merge of
  /// several reports gives exactly the same numbers as one run over all their traces.
  /// MD0902 (BadDataFile: the counts come from report files) when a count would pass
  /// kMaxCount.
  diag::Status recompute_totals();
};

/// A report of `runs` (not empty) without traces yet.
Report make_report(const std::vector<RunConfig>& runs);

// ---------------------------------------------------------------- the file format

/// The report as an eval --format json document: one line group per run and per trace, so
/// that outputs stay diffable. Counts are integers; other numbers are the shortest text that
/// reads back to the same double (integral ones without a fraction: "1").
std::string render_json(const Report& report);

/// Reads a render_json() output back with every check that it is one: counts that fit what
/// they count, sums that many samples can give, no trace twice, no count above kMaxCount, and
/// totals that are what the traces add up to (a hand-edited total would otherwise vanish in a
/// merge). Numbers may be written "1" or "1.0". MD0902 (BadDataFile: "not JSON: ..." or
/// "/runs/0: not an eval --format json output (...)") when it is not.
diag::Expected<Report> read_report(std::istream& in);

/// Merges reports of the same runs (the outputs of one eval command line on separate traces)
/// into one, equal to the report of one eval over all their traces.
class ReportMerge {
 public:
  /// Adds the traces of `report`, which came from `name` (named in messages). MD0902, and
  /// nothing added, when it has other runs than the first report or a trace that one before
  /// it had.
  diag::Status add(Report report, const std::string& name);
  /// The reports added (at least one), totals recomputed; MD0902 when a count of the totals
  /// would pass kMaxCount.
  diag::Expected<Report> finish() &&;

 private:
  std::optional<Report> merged_;
  std::string first_;                        ///< the name of the first report
  std::map<std::string, std::string> from_;  ///< trace -> the name of the report it came from
};

// ---------------------------------------------------------------- tables

/// The comparison table with its legend; without sweeps also each run's confusion matrix and
/// the top-1 accuracy of every trace.
std::string render_text(const Report& report);
/// One row per run and trace (and per run in total: trace "*"), a header line first.
std::string render_csv(const Report& report);
/// Left-aligned first column, right-aligned others, two spaces apart; no trailing blanks.
std::string table(const std::vector<std::vector<std::string>>& rows);

}  // namespace mdesc::eval
