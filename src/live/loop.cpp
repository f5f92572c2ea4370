#include "mdesc/live/loop.hpp"

#include <fmt/format.h>
#include <sched.h>
#include <sys/mman.h>
#include <time.h>

#include <cerrno>
#include <cmath>
#include <exception>
#include <nlohmann/json.hpp>
#include <utility>

#include "loop_steps.hpp"
#include "mdesc/source/enum_names.hpp"

namespace mdesc::live {
namespace {

using std::chrono::duration;
using std::chrono::nanoseconds;

double seconds(Clock::duration d) { return duration<double>(d).count(); }

// libstdc++'s steady_clock reads CLOCK_MONOTONIC, so its epoch is the one clock_nanosleep needs.
timespec to_timespec(Clock::time_point tp) {
  const auto ns = std::chrono::duration_cast<nanoseconds>(tp.time_since_epoch()).count();
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(ns / 1'000'000'000);
  ts.tv_nsec = static_cast<long>(ns % 1'000'000'000);
  return ts;
}

// Sleeps until the absolute deadline; returns early only when `stop` is raised (the signal
// handler interrupts clock_nanosleep with EINTR).
void sleep_until(Clock::time_point deadline, const std::atomic<int>& stop) {
  const timespec ts = to_timespec(deadline);
  while (stop.load(std::memory_order_relaxed) == 0) {
    const int rc = clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
    if (rc != EINTR) return;
  }
}

bool try_realtime() {
  // Best effort: both need CAP_SYS_NICE / CAP_IPC_LOCK or a suitable rlimit.
  mlockall(MCL_CURRENT | MCL_FUTURE);
  sched_param sp{};
  sp.sched_priority = 50;
  return sched_setscheduler(0, SCHED_FIFO, &sp) == 0;
}

// Stopping must not throw out of the loop: it is the last thing done on every path.
void stop_quietly(Arm& arm) noexcept {
  try {
    arm.stop();
  } catch (...) {
  }
}

bool pose_finite(const Pose& p) { return p.p_BE.allFinite() && p.q_BE.coeffs().allFinite(); }

// In the order of Fault, and of StopReason.
constexpr auto kFaultNames =
    source::enum_names<Fault>({"stop-requested", "input-silent", "input-lost", "input-invalid",
                               "arm-waiting", "arm-lost", "overrun"},
                              "unknown");
static_assert(kFaultNames.entries.size() == kFaultCount);

constexpr auto kStopReasonNames = source::enum_names<StopReason>(
    {"duration", "input-ended", "input-lost", "interrupted", "sink-failed", "exception"},
    "unknown");

}  // namespace

std::string_view to_string(Fault f) { return kFaultNames.name_of(f); }

std::string_view to_string(StopReason r) { return kStopReasonNames.name_of(r); }

namespace {

nlohmann::json stats_json(const TimingStats& s) {
  return {{"count", s.count}, {"p50", s.p50}, {"p99", s.p99}, {"max", s.max}, {"mean", s.mean}};
}

// The report's cycle counters under their JSON keys (the field names: the keys are stable).
constexpr std::pair<std::string_view, std::uint64_t LoopReport::*> kCounters[] = {
    {"cycles", &LoopReport::cycles},
    {"missed_deadlines", &LoopReport::missed_deadlines},
    {"overruns", &LoopReport::overruns},
    {"zeroed_cycles", &LoopReport::zeroed_cycles},
    {"clamped_cycles", &LoopReport::clamped_cycles}};

}  // namespace

nlohmann::json to_json(const LoopReport& r) {
  nlohmann::json faults = nlohmann::json::object();
  for (std::size_t f = 0; f < kFaultCount; ++f) {
    faults[std::string(to_string(static_cast<Fault>(f)))] = r.fault_cycles[f];
  }
  nlohmann::json j = {{"reason", to_string(r.reason)},
                      {"signal", r.signal},
                      {"detail", r.detail},
                      {"faults", faults},
                      {"work", stats_json(r.work)},
                      {"jitter", stats_json(r.jitter)},
                      {"elapsed", r.elapsed},
                      {"realtime", r.realtime_granted}};
  for (const auto& [key, counter] : kCounters) j[std::string(key)] = r.*counter;
  return j;
}

std::string fault_names(FaultSet faults, std::string_view sep) {
  std::string s;
  for (std::size_t f = 0; f < kFaultCount; ++f) {
    if (!faults.has(static_cast<Fault>(f))) continue;
    if (!s.empty()) s += sep;
    s += to_string(static_cast<Fault>(f));
  }
  return s;
}

namespace {
std::string micros(double s) { return fmt::format("{:.0f} us", s * 1e6); }
}  // namespace

std::string report_text(const LoopReport& r, double rate_hz) {
  std::string out = fmt::format(
      "mdesc live: {} cycles at {:g} Hz in {:.2f} s ({}); missed deadlines {}, overruns {}, "
      "zero-velocity cycles {}, clamped {}\n",
      r.cycles, rate_hz, r.elapsed, to_string(r.reason), r.missed_deadlines, r.overruns,
      r.zeroed_cycles, r.clamped_cycles);
  out += fmt::format("mdesc live: work p50 {} p99 {} max {}; jitter p50 {} p99 {} max {}\n",
                     micros(r.work.p50), micros(r.work.p99), micros(r.work.max),
                     micros(r.jitter.p50), micros(r.jitter.p99), micros(r.jitter.max));
  std::string faults;
  for (std::size_t f = 0; f < kFaultCount; ++f) {
    if (r.fault_cycles[f] == 0) continue;
    faults += fmt::format("{}{} {}", faults.empty() ? "" : ", ", to_string(static_cast<Fault>(f)),
                          r.fault_cycles[f]);
  }
  if (!faults.empty()) out += "mdesc live: cycles per fault: " + faults + '\n';
  return out;
}

bool clamp_twist(Twist& v, double max_linear, double max_angular) {
  bool changed = false;
  // Scaling the whole vector keeps the direction the operator asked for.
  const double nv = v.v_B.norm();
  if (max_linear >= 0 && nv > max_linear) {
    v.v_B *= max_linear / nv;
    changed = true;
  }
  const double nw = v.w_B.norm();
  if (max_angular >= 0 && nw > max_angular) {
    v.w_B *= max_angular / nw;
    changed = true;
  }
  return changed;
}

FaultSet assess_faults(const CycleHealth& h, const SafetyOptions& safety) {
  FaultSet faults;
  if (h.input != InputState::kActive) {
    faults.set(Fault::kInputLost);
  } else if (safety.input_timeout > 0 && h.input_silence > safety.input_timeout) {
    faults.set(Fault::kInputSilent);
  }
  if (h.input_invalid) faults.set(Fault::kInputInvalid);
  if (h.arm == ArmLink::kWaiting) {
    faults.set(Fault::kArmWaiting);
  } else if (h.arm == ArmLink::kLost || !h.pose_finite ||
             (safety.arm_timeout > 0 && h.pose_age > safety.arm_timeout)) {
    faults.set(Fault::kArmLost);
  }
  if (h.lateness > safety.max_lateness) faults.set(Fault::kOverrun);
  if (h.stopping) faults.set(Fault::kStopRequested);
  return faults;
}

namespace detail {

Wake wake_at(Clock::time_point start, std::chrono::nanoseconds period, double rate_hz,
             std::uint64_t index, Clock::time_point now) {
  Wake w;
  w.now = now;
  const Clock::time_point deadline = start + static_cast<std::int64_t>(index) * period;
  w.lateness = std::max(0.0, seconds(now - deadline));
  if (now - deadline >= period) w.skipped = static_cast<std::uint64_t>((now - deadline) / period);
  w.index = index + w.skipped;
  w.t = static_cast<double>(w.index) / rate_hz;
  return w;
}

Twist requested_twist(const InputPoll& poll) {
  return poll.has_command ? poll.command : Twist::zero();
}

CycleHealth cycle_health(const InputPoll& poll, const ArmState& arm, const Twist& requested,
                         Clock::time_point now, double lateness, bool stopping) {
  return {.input = poll.state,
          .input_silence = seconds(now - poll.last_heard),
          .input_invalid = poll.invalid || !requested.all_finite(),
          .arm = arm.link,
          .pose_finite = pose_finite(arm.pose),
          .pose_age = seconds(now - arm.stamp),
          .lateness = lateness,
          .stopping = stopping};
}

bool pose_known(const CycleHealth& health) {
  return health.arm != ArmLink::kWaiting && health.pose_finite;
}

SafeCommand safe_command(const Twist& requested, FaultSet faults, const SafetyOptions& safety) {
  SafeCommand c;
  c.twist = faults.any() ? Twist::zero() : requested;
  c.clamped = clamp_twist(c.twist, safety.max_linear, safety.max_angular);
  return c;
}

bool gripper_usable(ArmLink link, FaultSet faults) {
  return link == ArmLink::kOk && !faults.has(Fault::kStopRequested);
}

void count_cycle(LoopReport& report, FaultSet faults, bool clamped) {
  ++report.cycles;
  if (faults.any()) ++report.zeroed_cycles;
  if (clamped) ++report.clamped_cycles;
  for (std::size_t f = 0; f < kFaultCount; ++f) {
    if (faults.has(static_cast<Fault>(f))) ++report.fault_cycles[f];
  }
}

void StopSequence::begin(StopReason reason, std::string detail, LoopReport& report) {
  if (stopping()) return;
  left_ = std::max(stop_cycles_, 0);
  report.reason = reason;
  if (report.detail.empty()) report.detail = std::move(detail);
}

bool StopSequence::end_cycle() {
  if (left_ == 0) return true;
  if (left_ > 0) --left_;
  return false;
}

}  // namespace detail

namespace {

// One run of the loop: its parts and everything the cycles touch, allocated before the first
// deadline so that no cycle allocates. Each public member is one step of a cycle, in order.
class LoopRun {
 public:
  LoopRun(Input& input, Arm& arm, IntentionEngine& engine, std::span<CycleSink* const> sinks,
          const LoopOptions& options, const std::atomic<int>& stop, LoopReport& report)
      : input_(input),
        arm_(arm),
        engine_(engine),
        sinks_(sinks),
        options_(options),
        stop_(stop),
        report_(report),
        period_(std::llround(1e9 / options.rate_hz)),
        sink_ok_(sinks.size(), true),
        stopping_(options.stop_cycles) {
    poll_.events.reserve(64);
    start_ = Clock::now();
  }

  // Sleeps until the cycle's deadline; a wake-up late by a period or more skips deadlines.
  detail::Wake wait_for_deadline() {
    sleep_until(start_ + static_cast<std::int64_t>(k_) * period_, stop_);
    const detail::Wake w = detail::wake_at(start_, period_, options_.rate_hz, k_, Clock::now());
    jitter_hist_.add(w.lateness);
    k_ = w.index;
    report_.missed_deadlines += w.skipped;
    return w;
  }

  // The reasons to stop known before the parts are read: the duration, the stop flag.
  void take_stop_requests(const detail::Wake& w) {
    if (options_.duration > 0 && w.t >= options_.duration) stop(StopReason::kDuration);
    if (const int s = stop_.load(); s != 0) {
      if (!stopping_.stopping()) report_.signal = s;
      stop(StopReason::kStopFlag);
    }
  }

  // Reads the input (its latest command stays latched) and the arm's pose; an input that
  // ended or was lost stops the loop when the options say so.
  void read_parts(const detail::Wake& w) {
    poll_.begin_poll();
    input_.poll(w.now, poll_);
    arm_.read(w.t, w.now, arm_state_);
    if (poll_.state == InputState::kEnded && options_.stop_when_input_ends) {
      stop(StopReason::kInputEnded, poll_.detail);
    }
    if (poll_.state == InputState::kLost && options_.stop_when_input_lost) {
      stop(StopReason::kInputLost, poll_.detail);
    }
    requested_ = detail::requested_twist(poll_);
  }

  // The faults under the safety rules. The stop flag is read again just before commanding:
  // a signal during this cycle's work counts now.
  FaultSet assess(const detail::Wake& w) {
    health_ = detail::cycle_health(poll_, arm_state_, requested_, w.now, w.lateness,
                                   stopping_.stopping() || stop_.load() != 0);
    return assess_faults(health_, options_.safety);
  }

  // Sends the arm its velocity (zero under a fault, clamped), then the operator's gripper
  // events when the arm can take them.
  detail::SafeCommand command_arm(const detail::Wake& w, FaultSet faults) {
    const detail::SafeCommand c = detail::safe_command(requested_, faults, options_.safety);
    arm_.command(c.twist, w.t);
    const bool usable = detail::gripper_usable(arm_state_.link, faults);
    for (const OperatorEvent e : poll_.events) {
      if (usable)
        arm_.gripper(e == OperatorEvent::kGrasp ? GripperCommand::kClose : GripperCommand::kOpen);
    }
    return c;
  }

  // Runs the intention engine on the cycle (once the arm has a usable pose) and hands the
  // cycle to the sinks; a sink that fails is not called again and stops the loop.
  void record(const detail::Wake& w, FaultSet faults, const detail::SafeCommand& c) {
    const bool pose_valid = detail::pose_known(health_);
    rec_.index = w.index;
    rec_.input = CycleInput{w.t,          arm_state_.pose, c.twist,      poll_.events,
                            faults.any(), poll_.objects,   poll_.commits};
    rec_.pose_valid = pose_valid;
    rec_.requested = requested_;
    rec_.intention = pose_valid ? engine_.step(rec_.input) : Intention{};
    rec_.faults = faults;
    rec_.clamped = c.clamped;
    rec_.lateness = w.lateness;
    rec_.notices = poll_.notices;
    for (std::size_t i = 0; i < sinks_.size(); ++i) {
      if (sink_ok_[i] && !sinks_[i]->on_cycle(rec_)) {
        sink_ok_[i] = false;
        stop(StopReason::kSinkFailed, sinks_[i]->error());
      }
    }
  }

  // Counts the cycle and the time its work took since the wake-up.
  void account(const detail::Wake& w, FaultSet faults, bool clamped) {
    detail::count_cycle(report_, faults, clamped);
    const double work = seconds(Clock::now() - w.now);
    work_hist_.add(work);
    if (work > seconds(period_)) ++report_.overruns;
  }

  // True after the last cycle: the stop cycles after a stop have been sent.
  bool last_cycle() {
    if (stopping_.end_cycle()) return true;
    ++k_;
    return false;
  }

  // The figures of the whole run, once the arm has been stopped.
  void finish_report() {
    report_.elapsed = seconds(Clock::now() - start_);
    report_.work = work_hist_.summary();
    report_.jitter = jitter_hist_.summary();
  }

 private:
  void stop(StopReason reason, std::string detail = {}) {
    stopping_.begin(reason, std::move(detail), report_);
  }

  Input& input_;
  Arm& arm_;
  IntentionEngine& engine_;
  std::span<CycleSink* const> sinks_;
  const LoopOptions& options_;
  const std::atomic<int>& stop_;
  LoopReport& report_;
  const nanoseconds period_;
  LatencyHistogram work_hist_, jitter_hist_;
  InputPoll poll_;
  ArmState arm_state_;
  std::vector<bool> sink_ok_;
  CycleRecord rec_;
  Twist requested_;
  CycleHealth health_;
  detail::StopSequence stopping_;
  Clock::time_point start_;
  std::uint64_t k_ = 0;  // the deadline of the cycle under way
};

// The loop ended on an exception from a part: the arm is stopped first.
void fail(Arm& arm, LoopReport& report, std::string what) {
  stop_quietly(arm);
  report.reason = StopReason::kException;
  report.detail = std::move(what);
}

}  // namespace

LoopReport run_loop(Input& input, Arm& arm, IntentionEngine& engine,
                    std::span<CycleSink* const> sinks, const LoopOptions& options,
                    const std::atomic<int>& stop) {
  LoopReport report;
  if (!(options.rate_hz > 0) || !std::isfinite(options.rate_hz) || options.rate_hz > 10000) {
    fail(arm, report, "the loop rate must be in (0, 10000] Hz");
    return report;
  }
  if (options.realtime) report.realtime_granted = try_realtime();
  LoopRun run(input, arm, engine, sinks, options, stop, report);
  try {
    for (;;) {
      const detail::Wake wake = run.wait_for_deadline();
      run.take_stop_requests(wake);
      run.read_parts(wake);
      const FaultSet faults = run.assess(wake);
      const detail::SafeCommand command = run.command_arm(wake, faults);
      run.record(wake, faults, command);
      run.account(wake, faults, command.clamped);
      if (run.last_cycle()) break;
    }
  } catch (const std::exception& e) {
    fail(arm, report, e.what());
  } catch (...) {
    fail(arm, report, "unknown exception");
  }
  stop_quietly(arm);
  run.finish_report();
  return report;
}

}  // namespace mdesc::live
