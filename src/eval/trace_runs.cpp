#include "mdesc/eval/trace_runs.hpp"

#include <optional>

#include "mdesc/eval/jobs.hpp"
#include "mdesc/eval/scorer.hpp"
#include "mdesc/eval/timeline_recorder.hpp"

namespace mdesc::eval {

int replay_into(recognize::Engine& engine, const std::string& path,
                const recognize::ReplayOptions& options, bool color,
                recognize::TraceListener& listener, std::string& err) {
  const recognize::ReplayOutcome out = recognize::replay_trace(engine, path, options, listener);
  if (!out.error) return 0;
  err += recognize::render_replay_error(*out.error, color);
  return kTraceInputError;
}

namespace {

/// What one trace left to hand on: its output not yet emitted, its errors and status.
struct Pending {
  fmt::memory_buffer out;
  std::string err;
  int code = 0;
};

std::string_view view(const fmt::memory_buffer& b) { return {b.data(), b.size()}; }

}  // namespace

void score_traces(const std::vector<TraceJob>& traces, const ScoreRunOptions& options,
                  const TraceEmit& emit) {
  const bool many = traces.size() > 1;
  // One at a time, a trace's output streams out as it is made; several at once, each trace's
  // output is kept until the traces before it are handed on, so that it is the same as -j 1.
  const bool streaming = std::min<std::size_t>(options.jobs, traces.size()) <= 1;
  std::vector<Pending> pending(traces.size());
  Timeline unused;
  auto run_one = [&](std::size_t index) {
    Pending& p = pending[index];
    ScoreWriter writer(options.shown, traces[index].path, many, options.csv_columns, p.out);
    TimelineListener plotter(writer, options.timeline ? *options.timeline : unused);
    recognize::ReplayOptions ro;
    ro.max_gap = options.engine.max_gap;
    if (streaming) {
      ro.flush = [&] {
        const bool go_on = emit(view(p.out), {}, 0);
        p.out.clear();
        return go_on;
      };
    }
    const recognize::LoadedTask& t = *traces[index].task;
    recognize::Engine engine(*t.task, *t.model, options.engine);
    recognize::TraceListener& listener =
        options.timeline ? static_cast<recognize::TraceListener&>(plotter) : writer;
    p.code = replay_into(engine, traces[index].path, ro, options.color, listener, p.err);
  };
  auto hand_on = [&](std::size_t index) {
    Pending& p = pending[index];
    const bool go_on = emit(view(p.out), p.err, p.code);
    p.out = fmt::memory_buffer();  // its memory, not only its size: many traces may be kept
    return go_on;
  };
  run_ordered(traces.size(), options.jobs, run_one, hand_on);
}

namespace {

/// Every run over one trace into `result`; the status, with the diagnostics in `errors`.
int evaluate_trace(const TraceJob& trace, const std::vector<RunConfig>& runs, Timeline* timeline,
                   bool color, TraceResult& result, std::string& errors) {
  result = {trace.path, std::vector<Metrics>(runs.size())};
  int code = 0;
  for (std::size_t k = 0; k < runs.size() && code == 0; ++k) {
    recognize::Engine engine(*trace.task->task, *trace.task->model, runs[k].options);
    TraceScorer scorer(result.metrics[k]);
    std::optional<TimelineListener> plotter;
    if (timeline && k == 0) plotter.emplace(scorer, *timeline);
    recognize::ReplayOptions ro;
    ro.max_gap = runs[k].options.max_gap;
    code = replay_into(engine, trace.path, ro, color,
                       plotter ? static_cast<recognize::TraceListener&>(*plotter) : scorer, errors);
    if (scorer.failed()) code = kTraceInputError;
    if (trace.path == "-" && k + 1 < runs.size()) {
      errors +=
          "mdesc: error: standard input can be evaluated with one run only (not with all or "
          "--param)\n";
      code = kTraceInputError;
    }
  }
  return code;
}

}  // namespace

std::vector<TraceResult> evaluate_traces(const std::vector<TraceJob>& traces,
                                         const std::vector<RunConfig>& runs,
                                         const EvalRunOptions& options, const TraceEmit& emit) {
  std::vector<TraceResult> results(traces.size());
  std::vector<std::string> errors(traces.size());
  std::vector<int> codes(traces.size(), 0);
  auto evaluate = [&](std::size_t i) {
    codes[i] =
        evaluate_trace(traces[i], runs, options.timeline, options.color, results[i], errors[i]);
  };
  run_ordered(traces.size(), options.jobs, evaluate, {}, options.progress);
  // Only now, so that the errors do not break into the progress bar.
  for (std::size_t i = 0; i < traces.size(); ++i) emit({}, errors[i], codes[i]);
  return results;
}

}  // namespace mdesc::eval
