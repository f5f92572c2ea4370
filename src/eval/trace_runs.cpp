#include "mdesc/eval/trace_runs.hpp"

#include <optional>

#include "mdesc/diag/expected.hpp"
#include "mdesc/diag/render.hpp"
#include "mdesc/eval/jobs.hpp"
#include "mdesc/eval/scorer.hpp"
#include "mdesc/eval/timeline_recorder.hpp"

namespace mdesc::eval {

namespace {

/// What one trace left to hand on: its output not yet emitted, its diagnostics (rendered for
/// standard error) and its status.
struct Pending {
  fmt::memory_buffer out;
  std::string diagnostics;
  int code = 0;

  /// A failure that ended the trace: its text, and the status kTraceInputError.
  void failed(const std::string& text) {
    diagnostics += text;
    code = kTraceInputError;
  }
  /// Replays `path` into `engine` for `listener`; the trace problem that stopped it, if any,
  /// rendered (coloured when `color`). `engine` is left as the trace ended (or stopped).
  void replay(recognize::Engine& engine, const std::string& path,
              const recognize::ReplayOptions& options, bool color,
              recognize::TraceListener& listener) {
    const recognize::ReplayOutcome r = recognize::replay_trace(engine, path, options, listener);
    if (r.error) failed(recognize::render_replay_error(*r.error, color));
  }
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
    p.replay(engine, traces[index].path, ro, options.color, listener);
  };
  auto hand_on = [&](std::size_t index) {
    Pending& p = pending[index];
    const bool go_on = emit(view(p.out), p.diagnostics, p.code);
    p.out = fmt::memory_buffer();  // its memory, not only its size: many traces may be kept
    return go_on;
  };
  run_ordered(traces.size(), options.jobs, run_one, hand_on);
}

namespace {

/// Every run over one trace into `result`; its diagnostics and status into `p`.
void evaluate_trace(const TraceJob& trace, const std::vector<RunConfig>& runs, Timeline* timeline,
                    bool color, TraceResult& result, Pending& p) {
  result = {trace.path, std::vector<Metrics>(runs.size())};
  for (std::size_t k = 0; k < runs.size() && p.code == 0; ++k) {
    recognize::Engine engine(*trace.task->task, *trace.task->model, runs[k].options);
    TraceScorer scorer(result.metrics[k]);
    std::optional<TimelineListener> plotter;
    if (timeline && k == 0) plotter.emplace(scorer, *timeline);
    recognize::ReplayOptions ro;
    ro.max_gap = runs[k].options.max_gap;
    p.replay(engine, trace.path, ro, color,
             plotter ? static_cast<recognize::TraceListener&>(*plotter) : scorer);
    if (scorer.failed()) p.code = kTraceInputError;
    if (trace.path == "-" && k + 1 < runs.size()) {
      const diag::Diagnostic once = diag::failure(
          diag::DiagId::BadOptionValue,
          "standard input can be evaluated with one run only (not with all or --param)");
      p.failed("mdesc: " + diag::render_text({}, once, {.color = color}));
    }
  }
}

}  // namespace

std::vector<TraceResult> evaluate_traces(const std::vector<TraceJob>& traces,
                                         const std::vector<RunConfig>& runs,
                                         const EvalRunOptions& options, const TraceEmit& emit) {
  std::vector<TraceResult> results(traces.size());
  std::vector<Pending> pending(traces.size());
  auto evaluate = [&](std::size_t i) {
    evaluate_trace(traces[i], runs, options.timeline, options.color, results[i], pending[i]);
  };
  run_ordered(traces.size(), options.jobs, evaluate, {}, options.progress);
  // Only now, so that the errors do not break into the progress bar.
  for (std::size_t i = 0; i < traces.size(); ++i) emit({}, pending[i].diagnostics, pending[i].code);
  return results;
}

}  // namespace mdesc::eval
