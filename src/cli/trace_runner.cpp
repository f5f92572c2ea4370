#include "trace_runner.hpp"

#include <fmt/format.h>

namespace mdesc::cli {
namespace {

// GCC style: "FILE:LINE:COL: error: MESSAGE" (line and column when known). Errors of
// open_trace name the file in their message; the reader's do not, even without a line ("a CSV
// trace needs a header row").
std::string located(const std::string& file, const trace::TraceError& e, bool names_file = false) {
  if (e.line == 0 && names_file) return fmt::format("mdesc: error: {}\n", e.message);
  if (e.line == 0) return fmt::format("{}: error: {}\n", file, e.message);
  std::string where = file;
  if (e.line) where += fmt::format(":{}", e.line);
  if (e.line && e.column) where += fmt::format(":{}", e.column);
  return fmt::format("{}: error: {}\n", where, e.message);
}

}  // namespace

int run_trace(recognize::Engine& engine, const std::string& path, const TraceRunOptions& run,
              TraceListener& listener, std::string& err) {
  trace::TraceReaderOptions ro;
  ro.max_gap = run.max_gap;
  ro.resolve = trace::resolver_for(engine.geometry());
  trace::OpenedTrace opened = trace::open_trace(path, ro);
  const std::string shown = path == "-" ? "<stdin>" : path;
  if (!opened.reader) {
    err += located(shown, opened.error, /*names_file=*/true);
    return kExitInput;
  }
  auto fail = [&](std::size_t line, const std::string& msg) {
    err += fmt::format("{}:{}: error: {}\n", shown, line, msg);
    return kExitInput;
  };
  trace::TraceRecord r;
  std::size_t count = 0, records = 0;
  for (;;) {
    const trace::ReadStatus st = opened.reader->next(r);
    if (st == trace::ReadStatus::kEnd) break;
    ++records;
    if (st == trace::ReadStatus::kError) {
      err += located(shown, opened.reader->error());
      listener.on_end(engine);
      return kExitInput;
    }
    for (const auto& u : r.objects)
      if (auto e = engine.update_attribute(u.object, u.attribute, u.value))
        return fail(r.line, *e);
    if (r.has_sample) {
      recognize::Sample s;
      s.t = r.t;
      s.p_WE = r.position_W;
      s.v_WE = r.linear_W;
      if (r.angular_W) s.w_WE = *r.angular_W;
      s.dt = r.dt;
      s.gap = r.gap;
      engine.step(s);
      listener.on_sample(engine, r);
    } else {
      listener.on_record(engine, r);
    }
    if (r.event) listener.on_commit(engine, r, r.event, engine.commit_intention());
    if (r.commit) {
      auto parsed = engine.parse_action(*r.commit);
      if (!parsed.action) return fail(r.line, fmt::format("commit: {}", parsed.error));
      listener.on_commit(engine, r, std::nullopt, engine.commit(*parsed.action));
    }
    if (listener.done()) break;
    if (run.flush && ++count % 256 == 0 && !run.flush()) return kExitOk;
  }
  // An empty file (a recorder that died, a wrong path in a script) is an input error, not
  // a run with nothing to say (found by tests/badinput).
  if (records == 0) {
    err += fmt::format("{}: error: the trace holds no records (is the file empty?)\n", shown);
    return kExitInput;
  }
  listener.on_end(engine);
  return kExitOk;
}

}  // namespace mdesc::cli
