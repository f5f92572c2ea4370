#include "trace_runner.hpp"

namespace mdesc::cli {

int run_trace(recognize::Engine& engine, const std::string& path, const TraceRunOptions& run,
              TraceListener& listener, std::string& err) {
  recognize::ReplayOptions ro;
  ro.max_gap = run.max_gap;
  ro.flush = run.flush;
  const recognize::ReplayOutcome out = recognize::replay_trace(engine, path, ro, listener);
  if (!out.error) return kExitOk;
  err += render_replay_error(*out.error, run.color);
  return kExitInput;
}

}  // namespace mdesc::cli
