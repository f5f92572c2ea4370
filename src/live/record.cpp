#include "mdesc/live/record.hpp"

namespace mdesc::live {
namespace {

trace::TraceRecord sample_record(const CycleInput& s) {
  trace::TraceRecord r;
  r.t = s.t;
  r.has_sample = true;
  r.position_W = s.pose.p_BE;  // the trace's world frame is the robot base frame B
  r.linear_W = s.velocity.v_B;
  r.angular_W = s.velocity.w_B;
  r.orientation_W = s.pose.q_BE;
  return r;
}

}  // namespace

std::string format_trace_sample(const CycleInput& sample) {
  return trace::format_record(sample_record(sample));
}

TraceRecorder::TraceRecorder(std::FILE* file, const TraceHeader& header) : writer_(file) {
  writer_.write_header({.version = 1, .world = header.world, .period = header.period});
}

bool TraceRecorder::on_cycle(const CycleRecord& cycle) {
  if (!writer_.error().empty()) return false;
  if (!cycle.pose_valid) return true;  // no position yet: a sample would be invalid
  // Objects, the sample, its events, then commits, one line each (docs/formats.md), each flushed.
  bool ok = true;
  if (!cycle.input.objects.empty()) {
    trace::TraceRecord r;
    r.t = cycle.input.t;
    r.objects.assign(cycle.input.objects.begin(), cycle.input.objects.end());
    ok = writer_.write(r);
  }
  ok = ok && writer_.write(sample_record(cycle.input));
  for (const OperatorEvent e : cycle.input.events) {
    trace::TraceRecord r;
    r.t = cycle.input.t;
    r.event = e == OperatorEvent::kGrasp ? trace::EventKind::kGrasp : trace::EventKind::kRelease;
    ok = ok && writer_.write(r);
  }
  if (cycle.intention.commit) {
    trace::TraceRecord r;
    r.t = cycle.input.t;
    r.commit = cycle.intention.commit;
    ok = ok && writer_.write(r);
  }
  for (const std::string& c : cycle.input.commits) {
    trace::TraceRecord r;
    r.t = cycle.input.t;
    r.commit = c;
    ok = ok && writer_.write(r);
  }
  if (ok) ++samples_;
  return ok;
}

}  // namespace mdesc::live
