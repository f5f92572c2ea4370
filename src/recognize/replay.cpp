#include "mdesc/recognize/replay.hpp"

#include <fmt/format.h>

#include <fstream>

#include "mdesc/trace/diagnose.hpp"

namespace mdesc::recognize {

std::string ReplayError::to_string() const {
  std::string where = file;
  if (line) where += fmt::format(":{}", line);
  if (line && column) where += fmt::format(":{}", column);
  return fmt::format("{}: error: {} [{}]\n", where, message, diag::code_string(id));
}

bool ReplayError::report(diag::DiagnosticEngine& engine, source::SourceManager& sm) const {
  if (line == 0) return false;
  trace::report_streamed(engine, sm, file, {id, line, column, message}, text);
  return true;
}

std::optional<RecordError> Replay::apply(const trace::TraceRecord& r) {
  for (const auto& u : r.objects)
    if (auto updated = engine_.update_attribute(u.object, u.attribute, u.value); !updated)
      return RecordError{diag::DiagId::TraceBadRecord, std::move(updated).error().message};
  if (r.has_sample) {
    Sample s;
    s.t = r.t;
    s.p_WE = r.position_W;
    s.v_WE = r.linear_W;
    if (r.angular_W) s.w_WE = *r.angular_W;
    s.dt = r.dt;
    s.gap = r.gap;
    engine_.step(s);
    listener_.on_sample(engine_, r);
  } else {
    listener_.on_record(engine_, r);
  }
  if (r.event) listener_.on_commit(engine_, r, r.event, engine_.commit_event(*r.event));
  if (r.commit) {
    auto parsed = engine_.parse_action(*r.commit);
    if (!parsed)
      return RecordError{diag::DiagId::TraceUnknownAction,
                         fmt::format("commit: {}", parsed.error().message)};
    if (!engine_.applicable(*parsed))
      return RecordError{
          diag::DiagId::TraceCommitNotApplicable,
          fmt::format("commit: '{}' is not applicable now (its precondition is false in the "
                      "state the trace has reached); nothing was applied",
                      engine_.name(*parsed))};
    listener_.on_commit(engine_, r, std::nullopt, engine_.commit(*parsed));
  }
  return std::nullopt;
}

ReplayOutcome replay_trace(Engine& engine, const std::string& path, const ReplayOptions& options,
                           TraceListener& listener) {
  ReplayOutcome out;
  trace::TraceReaderOptions ro;
  ro.max_gap = options.max_gap;
  ro.resolve = trace::resolver_for(engine.geometry());
  trace::OpenedTrace opened = trace::open_trace(path, ro);
  const std::string shown = path == "-" ? "<stdin>" : path;
  auto error = [&](std::size_t line, std::size_t column, std::string message,
                   diag::DiagId id = diag::DiagId::TraceBadRecord) {
    out.error = ReplayError{shown,  line,
                            column, std::move(message),
                            id,     line ? std::string(opened.reader->line_text()) : std::string()};
    return out;
  };
  if (!opened.reader) {
    // open_trace's messages name the file already.
    out.error = ReplayError{"mdesc", 0, 0, opened.error.message, opened.error.id};
    return out;
  }
  Replay replay(engine, listener);
  trace::TraceRecord r;
  std::size_t records = 0;
  for (;;) {
    const trace::ReadStatus st = opened.reader->next(r);
    if (st == trace::ReadStatus::kEnd) break;
    if (records == 0) out.header = opened.reader->header();
    ++records;
    if (st == trace::ReadStatus::kError) {
      const trace::TraceProblem& e = opened.reader->error();
      listener.on_end(engine);
      return error(e.line, e.column, e.message);
    }
    if (auto e = replay.apply(r)) return error(r.line, 0, std::move(e->message), e->id);
    if (listener.done()) {
      if (auto f = listener.failure()) return error(r.line, 0, std::move(f->message), f->id);
      break;
    }
    if (options.flush && records % 256 == 0 && !options.flush()) {
      out.stopped = true;
      return out;
    }
  }
  // An empty file (a recorder that died, a wrong path in a script) is an input error, not
  // a run with nothing to say.
  if (records == 0) return error(0, 0, "the trace holds no records (is the file empty?)");
  out.header = opened.reader->header();
  listener.on_end(engine);
  return out;
}

std::optional<ReplayError> read_trace(const std::string& path,
                                      const descriptor::GeometryStore& geometry, double max_gap,
                                      RecordedTrace& out) {
  trace::TraceReaderOptions ro;
  ro.max_gap = max_gap;
  ro.resolve = trace::resolver_for(geometry);
  trace::OpenedTrace opened = trace::open_trace(path, ro);
  out.path = path;
  out.shown = path == "-" ? "<stdin>" : path;
  out.records.clear();
  if (!opened.reader) return ReplayError{"mdesc", 0, 0, opened.error.message, opened.error.id};
  trace::TraceRecord r;
  for (;;) {
    const trace::ReadStatus st = opened.reader->next(r);
    if (st == trace::ReadStatus::kEnd) break;
    if (st == trace::ReadStatus::kError) {
      const trace::TraceProblem& e = opened.reader->error();
      return ReplayError{out.shown, e.line, e.column, e.message, diag::DiagId::TraceBadRecord,
                         e.text};
    }
    out.records.push_back(r);
  }
  if (out.records.empty())
    return ReplayError{out.shown, 0, 0, "the trace holds no records (is the file empty?)"};
  out.header = opened.reader->header();
  return std::nullopt;
}

namespace {

/// The text of line `number` (1-based) of the file at `path`, without its line break; empty
/// when it cannot be read. The records were read into memory without their text, so an error
/// found on replaying them reads its one line again, to show it under a caret.
std::string line_of_file(const std::string& path, std::size_t number) {
  if (path == "-" || number == 0) return {};
  std::ifstream in(path, std::ios::binary);
  std::string line;
  for (std::size_t k = 0; k < number; ++k)
    if (!std::getline(in, line)) return {};
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return line;
}

}  // namespace

ReplayOutcome replay_records(Engine& engine, const RecordedTrace& trace, TraceListener& listener) {
  ReplayOutcome out;
  out.header = trace.header;
  Replay replay(engine, listener);
  auto located = [&](std::size_t line, RecordError e) {
    return ReplayError{trace.shown,          line, 0,
                       std::move(e.message), e.id, line_of_file(trace.path, line)};
  };
  for (const auto& r : trace.records) {
    if (auto e = replay.apply(r)) {
      out.error = located(r.line, std::move(*e));
      return out;
    }
    if (listener.done()) {
      if (auto f = listener.failure()) {
        out.error = located(r.line, std::move(*f));
        return out;
      }
      break;
    }
  }
  listener.on_end(engine);
  return out;
}

}  // namespace mdesc::recognize
