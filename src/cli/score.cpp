#include "score.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <sstream>

#include "mdesc/eval/jobs.hpp"
#include "mdesc/eval/plot.hpp"
#include "mdesc/ground/grounder.hpp"
#include "mdesc/ground/limits.hpp"
#include "mdesc/trace/reader.hpp"
#include "output_file.hpp"
#include "timeline_recorder.hpp"
#include "trace_runner.hpp"

namespace mdesc::cli {
namespace {

std::string opt_number(const std::optional<double>& v) { return v ? json_value(*v) : "null"; }

/// The one header line of `score --format csv` (all traces share it; a `trace` column first
/// when there are several). Per sample: `csv_columns` ranked (action, cost, p) triples, empty
/// where fewer are feasible. Commits and events are rows of their own, by `kind`.
std::string csv_header(bool summary, bool many, std::size_t csv_columns) {
  std::string s = many ? "trace," : "";
  if (summary) return s + "kind,start,end,intention,p_max,samples,feasible\n";
  s += "kind,t,intention,p,feasible";
  for (std::size_t j = 1; j <= csv_columns; ++j) s += fmt::format(",action{0},cost{0},p{0}", j);
  return s + "\n";
}

/// Writes the per-sample lines (or the summary) of one trace.
class ScoreWriter final : public TraceListener {
 public:
  ScoreWriter(const ScoreOptions& o, std::string trace, bool many, std::size_t csv_columns,
              fmt::memory_buffer& out)
      : o_(o), trace_(std::move(trace)), many_(many), csv_columns_(csv_columns), out_(out) {}

  void on_sample(const recognize::Engine& e, const trace::TraceRecord& r) override {
    const auto scores = e.scores();
    const auto intention = e.intention();
    // A gap is reported, never a reset: the pause carried no evidence and the belief is kept.
    if (e.after_gap() && o_.format == ScoreFormat::kText) {
      if (o_.summary) close_segment();
      fmt::format_to(std::back_inserter(out_),
                     "{:>8.3f}  gap: {:.3f} s without samples (no evidence; the belief is kept)\n",
                     r.t, e.last_dt());
    }
    if (o_.summary) {
      summarize(e, r.t, intention);
      return;
    }
    rank(scores);
    const std::string name = intention ? e.name(*intention) : std::string();
    const double p =
        intention ? scores[*intention].p : (order_.empty() ? 0.0 : scores[order_[0]].p);
    switch (o_.format) {
      case ScoreFormat::kNdjson: {
        auto it = std::back_inserter(out_);
        fmt::format_to(it, "{{");
        if (many_) fmt::format_to(it, "\"trace\":{},", json_string(trace_));
        fmt::format_to(it, "\"t\":{},", json_number(r.t));
        if (e.after_gap()) fmt::format_to(it, "\"gap\":{},", json_number(e.last_dt()));
        fmt::format_to(it, "\"intention\":{},\"p\":{},\"ranking\":[",
                       intention ? json_string(name) : "null", json_value(p));
        for (std::size_t k = 0; k < order_.size(); ++k) {
          const auto& s = scores[order_[k]];
          fmt::format_to(it, "{}{{\"action\":{},\"cost\":{},\"p\":{}}}", k ? "," : "",
                         json_string(e.name(order_[k])), opt_number(s.cost), json_value(s.p));
        }
        fmt::format_to(it, "]}}\n");
        break;
      }
      case ScoreFormat::kCsv: {
        auto it = std::back_inserter(out_);
        if (many_) fmt::format_to(it, "{},", csv_field(trace_));
        fmt::format_to(it, "sample,{},{},{},{}", json_number(r.t),
                       intention ? csv_field(name) : "uncertain", json_value(p),
                       e.feasible().size());
        for (std::size_t k = 0; k < csv_columns_; ++k) {
          if (k < order_.size()) {
            const auto& s = scores[order_[k]];
            fmt::format_to(it, ",{},{},{}", csv_field(e.name(order_[k])),
                           s.cost ? json_value(*s.cost) : "", json_value(s.p));
          } else {
            fmt::format_to(it, ",,,");
          }
        }
        fmt::format_to(it, "\n");
        break;
      }
      case ScoreFormat::kText: {
        auto it = std::back_inserter(out_);
        if (!text_header_) {
          text_header_ = true;
          if (many_) fmt::format_to(it, "# {}\n", trace_);
          fmt::format_to(it, "{:>8}  {:<{}}  {:>5}  {}\n", "t", "intention", width(e), "p",
                         "runner-up");
        }
        std::string runner;
        for (std::size_t k = 0; k < order_.size(); ++k) {
          if (intention && order_[k] == *intention) continue;
          runner = fmt::format("{} {:.2f}", e.name(order_[k]), scores[order_[k]].p);
          break;
        }
        fmt::format_to(it, "{:>8.3f}  {:<{}}  {:>5.2f}  {}\n", r.t,
                       intention ? name : std::string("uncertain"), width(e), p, runner);
        break;
      }
    }
  }

  void on_commit(const recognize::Engine& e, const trace::TraceRecord& r,
                 const std::optional<trace::EventKind>& event,
                 const std::optional<recognize::CommitResult>& commit) override {
    if (o_.summary) close_segment();
    const std::string what = commit ? e.name(commit->action) : std::string();
    auto it = std::back_inserter(out_);
    switch (o_.format) {
      case ScoreFormat::kNdjson:
        fmt::format_to(it, "{{");
        if (many_) fmt::format_to(it, "\"trace\":{},", json_string(trace_));
        fmt::format_to(it, "\"t\":{}", json_number(r.t));
        if (event) fmt::format_to(it, ",\"event\":\"{}\"", trace::event_name(*event));
        if (commit)
          fmt::format_to(it, ",\"commit\":{},\"feasible\":{}}}\n", json_string(what),
                         commit->feasible_after);
        else
          fmt::format_to(it, ",\"unresolved\":true}}\n");
        break;
      case ScoreFormat::kCsv: {
        // A row of its own: the event (or "commit" for a trace's commit line), the action
        // committed ("unresolved" when none), and the number of actions feasible after it.
        if (many_) fmt::format_to(it, "{},", csv_field(trace_));
        const std::string_view kind = event ? trace::event_name(*event) : "commit";
        const std::string action = commit ? csv_field(what) : std::string("unresolved");
        const std::string feasible =
            commit ? fmt::format("{}", commit->feasible_after) : std::string();
        if (o_.summary)
          fmt::format_to(it, "{},{},{},{},,,{}\n", kind, json_number(r.t), json_number(r.t), action,
                         feasible);
        else
          fmt::format_to(it, "{},{},{},,{}{}\n", kind, json_number(r.t), action, feasible,
                         std::string(3 * csv_columns_, ','));
        break;
      }
      case ScoreFormat::kText:
        fmt::format_to(
            it, "{:>8.3f}  {}{}\n", r.t,
            event ? fmt::format("{}: ", trace::event_name(*event)) : std::string(),
            commit
                ? fmt::format("commit {} ({} feasible now)", what, commit->feasible_after)
                : std::string("unresolved (nothing recognized that it ends), nothing committed"));
        break;
    }
  }

  void on_end(const recognize::Engine&) override {
    if (o_.summary) close_segment();
  }

 private:
  std::size_t width(const recognize::Engine& e) {
    if (width_ == 0 || feasible_seen_ != &e.feasible()) {
      std::size_t w = 9;
      for (std::size_t k = 0; k < e.feasible().size(); ++k) w = std::max(w, e.name(k).size());
      width_ = std::min<std::size_t>(w, 60);
      feasible_seen_ = &e.feasible();
    }
    return width_;
  }

  void rank(std::span<const recognize::ActionScore> scores) {
    order_.resize(scores.size());
    std::iota(order_.begin(), order_.end(), std::size_t{0});
    const std::size_t k = o_.top ? std::min(o_.top, order_.size()) : order_.size();
    auto better = [&](std::size_t a, std::size_t b) {
      return scores[a].p != scores[b].p ? scores[a].p > scores[b].p : a < b;
    };
    std::partial_sort(order_.begin(), order_.begin() + static_cast<std::ptrdiff_t>(k), order_.end(),
                      better);
    order_.resize(k);
  }

  // ---- summary: segments of stable intention
  void summarize(const recognize::Engine& e, double t, std::optional<std::size_t> intention) {
    std::string name = intention ? e.name(*intention) : std::string("uncertain");
    const double p = intention ? e.scores()[*intention].p : 0.0;
    if (seg_open_ && name == seg_name_) {
      seg_end_ = t;
      seg_pmax_ = std::max(seg_pmax_, p);
      ++seg_samples_;
      return;
    }
    close_segment();
    seg_open_ = true;
    seg_name_ = std::move(name);
    seg_start_ = seg_end_ = t;
    seg_pmax_ = p;
    seg_samples_ = 1;
  }

  void close_segment() {
    if (!seg_open_) return;
    seg_open_ = false;
    auto it = std::back_inserter(out_);
    const bool uncertain = seg_name_ == "uncertain";
    switch (o_.format) {
      case ScoreFormat::kNdjson:
        fmt::format_to(it, "{{");
        if (many_) fmt::format_to(it, "\"trace\":{},", json_string(trace_));
        fmt::format_to(
            it, "\"start\":{},\"end\":{},\"intention\":{},\"p_max\":{},\"samples\":{}}}\n",
            json_number(seg_start_), json_number(seg_end_),
            uncertain ? "null" : json_string(seg_name_), json_value(seg_pmax_), seg_samples_);
        break;
      case ScoreFormat::kCsv:
        if (many_) fmt::format_to(it, "{},", csv_field(trace_));
        fmt::format_to(it, "segment,{},{},{},{},{},\n", json_number(seg_start_),
                       json_number(seg_end_), csv_field(seg_name_), json_value(seg_pmax_),
                       seg_samples_);
        break;
      case ScoreFormat::kText:
        if (!text_header_) {
          text_header_ = true;
          if (many_) fmt::format_to(it, "# {}\n", trace_);
          fmt::format_to(it, "{:>8}  {:>8}  {:<32}  {:>5}\n", "start", "end", "intention", "p_max");
        }
        fmt::format_to(it, "{:>8.3f}  {:>8.3f}  {:<32}  {}\n", seg_start_, seg_end_, seg_name_,
                       uncertain ? std::string("    -") : fmt::format("{:>5.2f}", seg_pmax_));
        break;
    }
  }

  const ScoreOptions& o_;
  std::string trace_;
  bool many_;
  std::size_t csv_columns_;  ///< ranked triples per CSV row (the header's)
  fmt::memory_buffer& out_;
  std::vector<std::size_t> order_;
  bool text_header_ = false;
  std::size_t width_ = 0;
  const void* feasible_seen_ = nullptr;
  bool seg_open_ = false;
  std::string seg_name_;
  double seg_start_ = 0, seg_end_ = 0, seg_pmax_ = 0;
  std::size_t seg_samples_ = 0;
};

}  // namespace

void setup_score(CLI::App& app, RunState& state) {
  auto o = std::make_shared<ScoreOptions>();
  auto* sub =
      app.add_subcommand("score", "Rank the feasible actions for every sample of recorded traces");
  add_task_arguments(sub, o->paths, WorldFrom::kArgumentOrTraceHeaders);
  sub->add_option("TRACE", o->traces, "Traces (*.ndjson, *.csv; '-' reads standard input)")
      ->type_name("NDJSON|CSV");
  add_recognizer_options(sub, o->recognizer);
  sub->add_option("--top", o->top, "Ranked actions shown per sample (0 = all feasible)")
      ->check(count_check())
      ->default_val(3);
  add_choice<ScoreFormat>(
      sub, "--format", o->format,
      {{"text", ScoreFormat::kText}, {"ndjson", ScoreFormat::kNdjson}, {"csv", ScoreFormat::kCsv}},
      "Output format: text, ndjson or csv");
  sub->add_flag(
      "--summary", o->summary,
      "Print segments of stable intention (start, end, intention) instead of every sample");
  sub->add_option("--plot", o->plot,
                  "Draw the trace's action probabilities over time to FILE.svg (one trace only)")
      ->type_name("SVG");
  sub->add_option("-j,--jobs", o->jobs, "Score this many traces at once")
      ->check(CLI::Range(1u, 256u))
      ->default_val(1);
  add_world_options(sub, o->paths, o->color);
  sub->footer(
      "Example:\n"
      "  mdesc score domains/kitchen.pddl examples/kitchen/kitchen.world.json \\\n"
      "      examples/kitchen/pick-sponge.trace.ndjson --summary\n"
      "\n"
      "Each sample's line echoes its t. A trace's 'commit' lines, and 'grasp'/'release' events\n"
      "(which commit the last action recognized from motion that they can end), apply the\n"
      "action's effects and restart the belief\n"
      "over the new feasible set. --plot draws what eval --plot draws for one trace: every\n"
      "feasible action's probability, commits as dashed lines, labelled segments shaded.\n"
      "Exit status: 0 success, 2 usage or input error.");
  add_output_option(sub, o->output, "the scores");
  sub->final_callback([o, &state] {
    state.exit_code =
        run_with_output(o->output, state.io, [&](Io& io) { return run_score(*o, io); });
  });
}

int run_score(const ScoreOptions& o, Io& io) {
  SessionPaths paths = o.paths;
  std::vector<std::string> traces = o.traces;
  world_may_be_a_trace(paths, traces);
  if (!o.plot.empty() && traces.size() != 1) {
    io.err << fmt::format("mdesc: error: --plot draws one trace; {} were given\n", traces.size());
    return kExitInput;
  }
  if (traces.empty()) {
    io.err << "mdesc: error: score needs DOMAIN WORLD TRACE... (or DOMAIN TRACE... whose headers "
              "name their world)\n";
    return kExitInput;
  }
  SessionSet sessions(paths, io, o.color);
  std::vector<Session*> session_of;  // per trace, resolved before any thread starts
  for (const auto& t : traces) {
    session_of.push_back(sessions.for_trace(t));
    if (!session_of.back()) return kExitInput;
  }
  RecognizerCli rec = o.recognizer;
  if (!resolve_recognizer(rec, io)) return kExitInput;
  const recognize::EngineOptions eo = rec.engine;
  const bool many = traces.size() > 1;
  if (std::count(traces.begin(), traces.end(), "-") > 1) {
    io.err << "mdesc: error: standard input ('-') can be read only once\n";
    return kExitInput;
  }

  // CSV: one header for every trace. With --top 0 its width is the most actions any trace
  // can have feasible: those reachable in its world (relaxed reachability bounds the feasible
  // set of every state a trace's commits can lead to).
  std::size_t csv_columns = o.top;
  if (o.format == ScoreFormat::kCsv) {
    try {
      if (csv_columns == 0 && !o.summary) {
        // Traces of one world share its session: each world is grounded once.
        std::vector<const Session*> worlds(session_of.begin(), session_of.end());
        std::sort(worlds.begin(), worlds.end());
        worlds.erase(std::unique(worlds.begin(), worlds.end()), worlds.end());
        for (const Session* s : worlds)
          csv_columns = std::max(csv_columns, ground::Grounder(*s->task).reachable().size());
      }
    } catch (const ground::GroundingLimitExceeded& e) {
      io.err << fmt::format("mdesc: error: {}; give --top N for a CSV of N ranked actions\n",
                            e.what());
      return kExitInput;
    }
    io.out << csv_header(o.summary, many, csv_columns);
  }

  struct Result {
    fmt::memory_buffer out;
    std::string err;
    int code = kExitOk;
  };
  eval::Timeline timeline;
  // One at a time, a trace's output streams out as it is made; several at once, each trace's
  // output is kept until the traces before it are printed, so that it is the same as with -j 1.
  const bool color = use_color(o.color, io.err_is_tty, io);
  const bool streaming = std::min<std::size_t>(o.jobs, traces.size()) <= 1;
  std::vector<Result> results(traces.size());
  auto run_one = [&](std::size_t index) {
    Result& res = results[index];
    const std::string& path = traces[index];
    const Session* session = session_of[index];
    ScoreWriter writer(o, path, many, csv_columns, res.out);
    TimelineListener plotter(writer, timeline);
    TraceRunOptions ro;
    ro.max_gap = eo.max_gap;
    ro.color = color;
    if (streaming) {
      ro.flush = [&] {
        io.out.write(res.out.data(), static_cast<std::streamsize>(res.out.size()));
        res.out.clear();
        return static_cast<bool>(io.out);
      };
    }
    recognize::Engine engine(*session->task, *session->model, eo);
    TraceListener& listener = o.plot.empty() ? static_cast<TraceListener&>(writer) : plotter;
    res.code = run_trace(engine, path, ro, listener, res.err);
  };
  int code = kExitOk;
  auto print = [&](std::size_t index) {
    Result& res = results[index];
    io.out.write(res.out.data(), static_cast<std::streamsize>(res.out.size()));
    io.err_raw(color) << res.err;  // rendered diagnostics, safe already
    code = std::max(code, res.code);
    res.out = fmt::memory_buffer();
    return static_cast<bool>(io.out);  // a broken pipe: start no further trace
  };
  eval::run_ordered(traces.size(), o.jobs, run_one, print);
  if (!io.out) return code;  // broken pipe: stop quietly
  io.out.flush();
  if (!o.plot.empty() && code == kExitOk) {
    const std::string& path = traces.front();
    timeline.title =
        fmt::format("{} ({})", path == "-" ? "<stdin>" : path, o.recognizer.recognizer);
    if (auto e = write_file_atomically(o.plot, eval::timeline_svg(timeline)); !e.empty()) {
      io.err << "mdesc: error: " << e << "\n";
      return kExitInput;
    }
  }
  return code;
}

}  // namespace mdesc::cli
