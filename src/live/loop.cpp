#include "mdesc/live/loop.hpp"

#include <fmt/format.h>
#include <sched.h>
#include <sys/mman.h>
#include <time.h>

#include <cerrno>
#include <cmath>
#include <exception>
#include <nlohmann/json.hpp>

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

}  // namespace

std::string_view to_string(Fault f) {
  switch (f) {
    case Fault::kStopRequested:
      return "stop-requested";
    case Fault::kInputSilent:
      return "input-silent";
    case Fault::kInputLost:
      return "input-lost";
    case Fault::kInputInvalid:
      return "input-invalid";
    case Fault::kArmWaiting:
      return "arm-waiting";
    case Fault::kArmLost:
      return "arm-lost";
    case Fault::kOverrun:
      return "overrun";
  }
  return "unknown";
}

std::string_view to_string(StopReason r) {
  switch (r) {
    case StopReason::kDuration:
      return "duration";
    case StopReason::kInputEnded:
      return "input-ended";
    case StopReason::kInputLost:
      return "input-lost";
    case StopReason::kStopFlag:
      return "interrupted";
    case StopReason::kSinkFailed:
      return "sink-failed";
    case StopReason::kException:
      return "exception";
  }
  return "unknown";
}

namespace {
nlohmann::json stats_json(const TimingStats& s) {
  return {{"count", s.count}, {"p50", s.p50}, {"p99", s.p99}, {"max", s.max}, {"mean", s.mean}};
}
}  // namespace

nlohmann::json to_json(const LoopReport& r) {
  nlohmann::json faults = nlohmann::json::object();
  for (std::size_t f = 0; f < kFaultCount; ++f) {
    faults[std::string(to_string(static_cast<Fault>(f)))] = r.fault_cycles[f];
  }
  return {{"reason", to_string(r.reason)},
          {"signal", r.signal},
          {"detail", r.detail},
          {"cycles", r.cycles},
          {"missed_deadlines", r.missed_deadlines},
          {"overruns", r.overruns},
          {"zeroed_cycles", r.zeroed_cycles},
          {"clamped_cycles", r.clamped_cycles},
          {"faults", faults},
          {"work", stats_json(r.work)},
          {"jitter", stats_json(r.jitter)},
          {"elapsed", r.elapsed},
          {"realtime", r.realtime_granted}};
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

LoopReport run_loop(Input& input, Arm& arm, IntentionEngine& engine,
                    std::span<CycleSink* const> sinks, const LoopOptions& options,
                    const std::atomic<int>& stop) {
  LoopReport report;
  if (!(options.rate_hz > 0) || !std::isfinite(options.rate_hz) || options.rate_hz > 10000) {
    stop_quietly(arm);
    report.reason = StopReason::kException;
    report.detail = "the loop rate must be in (0, 10000] Hz";
    return report;
  }
  const SafetyOptions& safety = options.safety;
  const auto period = nanoseconds(std::llround(1e9 / options.rate_hz));
  const double period_s = seconds(period);
  if (options.realtime) report.realtime_granted = try_realtime();

  // Everything the cycles touch is allocated here, before the first deadline.
  LatencyHistogram work_hist, jitter_hist;
  InputPoll poll;
  poll.events.reserve(64);
  ArmState arm_state;
  std::vector<bool> sink_ok(sinks.size(), true);
  CycleRecord rec;

  int stop_left = -1;  // -1 while running; then the zero cycles still to send
  auto begin_stop = [&](StopReason reason, std::string detail) {
    if (stop_left >= 0) return;
    stop_left = std::max(options.stop_cycles, 0);
    report.reason = reason;
    if (report.detail.empty()) report.detail = std::move(detail);
  };

  const Clock::time_point start = Clock::now();
  std::uint64_t k = 0;
  try {
    for (;;) {
      Clock::time_point deadline = start + static_cast<std::int64_t>(k) * period;
      sleep_until(deadline, stop);
      const Clock::time_point now = Clock::now();
      // A signal may wake the loop before its deadline: that cycle simply runs early.
      const double lateness = std::max(0.0, seconds(now - deadline));
      jitter_hist.add(lateness);
      if (now - deadline >= period) {
        // Too late for one or more deadlines: skip them rather than burst, since the driver
        // would queue the extra commands and keep the arm moving.
        const auto skipped = static_cast<std::uint64_t>((now - deadline) / period);
        k += skipped;
        report.missed_deadlines += skipped;
        deadline = start + static_cast<std::int64_t>(k) * period;
      }
      const double t = static_cast<double>(k) / options.rate_hz;

      if (options.duration > 0 && t >= options.duration) begin_stop(StopReason::kDuration, {});
      if (const int s = stop.load(); s != 0) {
        if (stop_left < 0) report.signal = s;
        begin_stop(StopReason::kStopFlag, {});
      }

      poll.begin_poll();
      input.poll(now, poll);
      arm.read(t, now, arm_state);

      if (poll.state == InputState::kEnded && options.stop_when_input_ends) {
        begin_stop(StopReason::kInputEnded, poll.detail);
      }
      if (poll.state == InputState::kLost && options.stop_when_input_lost) {
        begin_stop(StopReason::kInputLost, poll.detail);
      }
      const Twist requested = poll.has_command ? poll.command : Twist::zero();
      const bool finite_pose = pose_finite(arm_state.pose);
      const bool pose_known = arm_state.link != ArmLink::kWaiting && finite_pose;
      // The stop is checked again just before commanding: a signal during this cycle's work
      // counts now.
      const FaultSet faults =
          assess_faults({.input = poll.state,
                         .input_silence = seconds(now - poll.last_heard),
                         .input_invalid = poll.invalid || !requested.all_finite(),
                         .arm = arm_state.link,
                         .pose_finite = finite_pose,
                         .pose_age = seconds(now - arm_state.stamp),
                         .lateness = lateness,
                         .stopping = stop_left >= 0 || stop.load() != 0},
                        safety);

      Twist commanded = faults.any() ? Twist::zero() : requested;
      const bool clamped = clamp_twist(commanded, safety.max_linear, safety.max_angular);
      arm.command(commanded, t);

      const bool arm_usable = arm_state.link == ArmLink::kOk && !faults.has(Fault::kStopRequested);
      for (const OperatorEvent e : poll.events) {
        if (arm_usable) {
          arm.gripper(e == OperatorEvent::kGrasp ? GripperCommand::kClose : GripperCommand::kOpen);
        }
      }

      rec.index = k;
      rec.input = CycleInput{
          t, arm_state.pose, commanded, poll.events, faults.any(), poll.objects, poll.commits};
      rec.pose_valid = pose_known;
      rec.requested = requested;
      rec.intention = pose_known ? engine.step(rec.input) : Intention{};
      rec.faults = faults;
      rec.clamped = clamped;
      rec.lateness = lateness;
      rec.notices = poll.notices;
      for (std::size_t i = 0; i < sinks.size(); ++i) {
        if (sink_ok[i] && !sinks[i]->on_cycle(rec)) {
          sink_ok[i] = false;
          begin_stop(StopReason::kSinkFailed, sinks[i]->error());
        }
      }

      ++report.cycles;
      if (faults.any()) ++report.zeroed_cycles;
      if (clamped) ++report.clamped_cycles;
      for (std::size_t f = 0; f < kFaultCount; ++f) {
        if (faults.has(static_cast<Fault>(f))) ++report.fault_cycles[f];
      }
      const double work = seconds(Clock::now() - now);
      work_hist.add(work);
      if (work > period_s) ++report.overruns;

      if (stop_left == 0) break;
      if (stop_left > 0) --stop_left;
      ++k;
    }
  } catch (const std::exception& e) {
    stop_quietly(arm);
    report.reason = StopReason::kException;
    report.detail = e.what();
  } catch (...) {
    stop_quietly(arm);
    report.reason = StopReason::kException;
    report.detail = "unknown exception";
  }
  stop_quietly(arm);
  report.elapsed = seconds(Clock::now() - start);
  report.work = work_hist.summary();
  report.jitter = jitter_hist.summary();
  return report;
}

}  // namespace mdesc::live
