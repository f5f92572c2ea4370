// ndjson:- (commands on a descriptor, applied on arrival) and replay:FILE (a recorded trace,
// NDJSON or CSV, read by the trace module and played on the loop's clock).
#include <fmt/format.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstring>

#include "backends.hpp"
#include "command_line.hpp"
#include "line_reader.hpp"
#include "mdesc/trace/reader.hpp"

namespace mdesc::live::detail {
namespace {

using std::chrono::duration;

/// The trace reader's error, its message naming the file and the line: MD0901 when the file
/// cannot be read, else MD0700 as `score` reports it.
diag::Diagnostic trace_failure(const trace::TraceProblem& e, const std::string& path) {
  return diag::failure(e.kind == trace::TraceErrorKind::kIo ? diag::DiagId::FileUnavailable
                                                            : diag::DiagId::TraceBadRecord,
                       trace::to_string(e, path));
}

Twist twist_of(const CommandLine& c) {
  Twist v;
  if (c.linear) v.v_B = *c.linear;
  if (c.angular) v.w_B = *c.angular;
  return v;
}

class NdjsonInput final : public Input {
 public:
  NdjsonInput(int fd, std::string name) : reader_(fd), name_(std::move(name)) {
    opened_ = Clock::now();
  }

  std::string describe() const override { return fmt::format("ndjson ({})", name_); }

  void poll(Clock::time_point now, InputPoll& out) override {
    if (out.last_heard == Clock::time_point{}) out.last_heard = opened_;
    if (out.state != InputState::kActive) return;
    // Bounded drain: a few reads per cycle keep the cycle short even under a flood.
    for (int i = 0; i < 4; ++i) {
      const auto status = reader_.pump();
      consume_lines(now, out);
      if (status == FdLineReader::Status::kEof) {
        out.state = InputState::kEnded;
        out.detail = fmt::format("end of {}", name_);
        out.has_command = false;
        out.command = Twist::zero();
        return;
      }
      if (status == FdLineReader::Status::kError) {
        out.state = InputState::kLost;
        out.detail =
            fmt::format("cannot read {}: {}", name_, std::strerror(reader_.error_number()));
        out.has_command = false;
        out.command = Twist::zero();
        return;
      }
      if (status == FdLineReader::Status::kIdle) return;
    }
  }

 private:
  void consume_lines(Clock::time_point now, InputPoll& out) {
    while (auto line = reader_.next_line()) {
      out.last_heard = now;
      if (is_blank(*line)) continue;
      if (reader_.truncated()) {
        reject(out, "line too long");
      } else if (const auto cmd = parse_command_line(*line); !cmd) {
        reject(out, cmd.error().message);
      } else if (cmd->kind == CommandLine::Kind::kCommand) {
        if (cmd->linear || cmd->angular) {
          out.command = twist_of(*cmd);
          out.has_command = true;
        }
        if (cmd->event) out.events.push_back(*cmd->event);
      }
    }
  }

  /// A bad line stops the arm until the next good one.
  void reject(InputPoll& out, std::string_view why) {
    out.notices.push_back(fmt::format("{}:{}: {}", name_, reader_.line_number(), why));
    out.invalid = true;
    out.command = Twist::zero();
    out.has_command = true;
  }

  FdLineReader reader_;
  std::string name_;
  Clock::time_point opened_;
};

class ReplayInput final : public Input {
 public:
  ReplayInput(std::string path, trace::OpenedTrace trace)
      : path_(std::move(path)), trace_(std::move(trace)) {}

  /// Reads up to the first record; fails when the trace is unusable.
  diag::Status prime() {
    if (auto read = read_next(); !read) return read;
    if (!have_next_)
      return diag::failure(diag::DiagId::TraceBadRecord,
                           fmt::format("{}: the trace has no timed line", path_));
    t0_ = next_.t;
    if (const auto& h = trace_.reader->header(); h && h->period) period_ = *h->period;
    return {};
  }

  std::string describe() const override { return fmt::format("replay ({})", path_); }

  void poll(Clock::time_point now, InputPoll& out) override {
    if (out.state != InputState::kActive) return;
    if (!started_) {
      started_ = true;
      start_ = now;
      out.last_heard = now;
    }
    // Heard from only when a record falls due: a gap in the recording longer than the input
    // timeout then zeroes the arm while it lasts, as silence from a live input would.
    const double rel = duration<double>(now - start_).count();
    // Every record due by now, in order; the last sample's command wins, every event is kept.
    while (have_next_ && next_.t - t0_ <= rel + 1e-9) {
      if (next_.has_sample) {
        out.command.v_B = next_.linear_W;
        out.command.w_B = next_.angular_W.value_or(Eigen::Vector3d::Zero());
        out.has_command = true;
      }
      // The trace's parts in its order: objects, sample, event, commit (the engine applies
      // them the same way as the trace replay of `score`).
      for (auto& u : next_.objects) out.objects.push_back(std::move(u));
      if (next_.event) {
        out.events.push_back(*next_.event == trace::EventKind::kGrasp ? OperatorEvent::kGrasp
                                                                      : OperatorEvent::kRelease);
      }
      if (next_.commit) out.commits.push_back(*next_.commit);
      last_t_ = next_.t;
      out.last_heard = now;
      if (auto read = read_next(); !read) {
        out.finish(InputState::kLost, std::move(read).error().message);
        return;
      }
    }
    // The last command holds for one period, then the replay is over.
    if (!have_next_ && rel >= last_t_ - t0_ + period_) {
      out.state = InputState::kEnded;
      out.detail = fmt::format("end of {}", path_);
      out.has_command = false;
      out.command = Twist::zero();
    }
  }

 private:
  // The trace module's reader: the same validation as `score` (docs/formats.md).
  diag::Status read_next() {
    const trace::ReadStatus status = trace_.reader->next(next_);
    have_next_ = status == trace::ReadStatus::kRecord;
    if (status == trace::ReadStatus::kError) return trace_failure(trace_.reader->error(), path_);
    return {};
  }

  std::string path_;
  trace::OpenedTrace trace_;
  trace::TraceRecord next_;
  bool have_next_ = false;
  double t0_ = 0, last_t_ = 0;
  double period_ = 0.01;
  bool started_ = false;
  Clock::time_point start_{};
};

}  // namespace

std::unique_ptr<Input> make_ndjson_input(int fd, std::string name) {
  return std::make_unique<NdjsonInput>(fd, std::move(name));
}

diag::Expected<std::unique_ptr<Input>> make_replay_input(const std::string& path) {
  // A recorded file is read to its end once before the arm moves: a bad line halfway would
  // otherwise leave the loop commanding zero (input lost) until ^C, the replay neither going
  // on nor ending (found by tests/badinput). Standard input can be read only once.
  if (path != "-") {
    // Checked to its end, then opened again to play: a FIFO or a device would be read twice
    // (the second time empty, or different). Only a regular file can be.
    struct stat file {};
    if (::stat(path.c_str(), &file) == 0 && !S_ISREG(file.st_mode) && !S_ISDIR(file.st_mode))
      return diag::failure(diag::DiagId::FileUnavailable,
                           fmt::format("{}: a replay must be a regular file (it is read twice: "
                                       "checked, then played); use replay:- to play a pipe",
                                       path));
    trace::OpenedTrace check = trace::open_trace(path);
    trace::TraceRecord r;
    for (trace::ReadStatus st;
         check.reader && (st = check.reader->next(r)) != trace::ReadStatus::kEnd;) {
      if (st == trace::ReadStatus::kError) return trace_failure(check.reader->error(), path);
    }
  }
  trace::OpenedTrace trace = trace::open_trace(path);
  if (!trace.reader) return trace_failure(trace.error, path);
  auto in = std::make_unique<ReplayInput>(path, std::move(trace));
  if (auto primed = in->prime(); !primed) return std::move(primed).error();
  return std::unique_ptr<Input>(std::move(in));
}

}  // namespace mdesc::live::detail
