// ndjson:- (commands on a descriptor, applied on arrival) and replay:FILE (a recorded trace,
// played on the loop's clock).
#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "command_line.hpp"
#include "line_reader.hpp"
#include "backends.hpp"

namespace mdesc::live::detail {
namespace {

using std::chrono::duration;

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
        out.detail = fmt::format("cannot read {}: {}", name_, std::strerror(reader_.error_number()));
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
      std::string error;
      if (reader_.truncated()) {
        error = "line too long";
      } else if (parse_command_line(*line, cmd_, error)) {
        if (cmd_.kind == CommandLine::Kind::kCommand) {
          if (cmd_.linear || cmd_.angular) {
            out.command = twist_of(cmd_);
            out.has_command = true;
          }
          if (cmd_.event) out.events.push_back(*cmd_.event);
        }
        continue;
      }
      // A bad line stops the arm until the next good one.
      out.notices.push_back(fmt::format("{}:{}: {}", name_, reader_.line_number(), error));
      out.invalid = true;
      out.command = Twist::zero();
      out.has_command = true;
    }
  }

  FdLineReader reader_;
  std::string name_;
  Clock::time_point opened_;
  CommandLine cmd_;
};

class ReplayInput final : public Input {
 public:
  ReplayInput(std::string path, std::ifstream file) : path_(std::move(path)), file_(std::move(file)) {}

  /// Reads the header (if any) and the first timed line; false with `error` when unusable.
  bool prime(std::string& error) {
    if (!read_next(error)) return false;
    if (!next_) {
      error = fmt::format("{}: the trace has no timed line", path_);
      return false;
    }
    t0_ = *next_->t;
    return true;
  }

  std::string describe() const override { return fmt::format("replay ({})", path_); }

  void poll(Clock::time_point now, InputPoll& out) override {
    if (out.state != InputState::kActive) return;
    if (!started_) {
      started_ = true;
      start_ = now;
    }
    out.last_heard = now;
    const double rel = duration<double>(now - start_).count();
    std::string error;
    // Every line due by now, in order; the last command wins, every event is kept.
    while (next_ && *next_->t - t0_ <= rel + 1e-9) {
      if (next_->kind == CommandLine::Kind::kCommand) {
        if (next_->linear || next_->angular) {
          out.command = twist_of(*next_);
          out.has_command = true;
        }
        if (next_->event) out.events.push_back(*next_->event);
      }
      last_t_ = *next_->t;
      if (!read_next(error)) {
        out.state = InputState::kLost;
        out.detail = error;
        out.has_command = false;
        out.command = Twist::zero();
        return;
      }
    }
    // The last command holds for one period, then the replay is over.
    if (!next_ && rel >= last_t_ - t0_ + period_) {
      out.state = InputState::kEnded;
      out.detail = fmt::format("end of {}", path_);
      out.has_command = false;
      out.command = Twist::zero();
    }
  }

 private:
  // Advances next_ to the next timed line (nullopt at the end of the file).
  bool read_next(std::string& error) {
    next_.reset();
    std::string line;
    while (std::getline(file_, line)) {
      ++line_no_;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (is_blank(line)) continue;
      CommandLine c;
      if (!parse_command_line(line, c, error)) {
        error = fmt::format("{}:{}: {}", path_, line_no_, error);
        return false;
      }
      if (c.kind == CommandLine::Kind::kHeader) {
        if (line_no_ != 1 || seen_timed_) {
          error = fmt::format("{}:{}: a header is only allowed on the first line", path_, line_no_);
          return false;
        }
        if (c.period && *c.period > 0) period_ = *c.period;
        continue;
      }
      if (!c.t) {
        error = fmt::format("{}:{}: missing \"t\"", path_, line_no_);
        return false;
      }
      if (seen_timed_ && *c.t < prev_t_) {
        error = fmt::format("{}:{}: timestamps must not decrease (t={} after t={})", path_,
                            line_no_, *c.t, prev_t_);
        return false;
      }
      seen_timed_ = true;
      prev_t_ = *c.t;
      next_ = c;
      return true;
    }
    if (file_.bad()) {
      error = fmt::format("{}: read error: {}", path_, std::strerror(errno));
      return false;
    }
    return true;
  }

  std::string path_;
  std::ifstream file_;
  std::optional<CommandLine> next_;
  std::uint64_t line_no_ = 0;
  bool seen_timed_ = false;
  double prev_t_ = 0, t0_ = 0, last_t_ = 0;
  double period_ = 0.01;
  bool started_ = false;
  Clock::time_point start_{};
};

}  // namespace

std::unique_ptr<Input> make_ndjson_input(int fd, std::string name) {
  return std::make_unique<NdjsonInput>(fd, std::move(name));
}

std::unique_ptr<Input> make_replay_input(const std::string& path, std::string& error) {
  std::ifstream file(path);
  if (!file) {
    error = fmt::format("cannot open '{}': {}", path, std::strerror(errno));
    return nullptr;
  }
  auto in = std::make_unique<ReplayInput>(path, std::move(file));
  if (!in->prime(error)) return nullptr;
  return in;
}

}  // namespace mdesc::live::detail
