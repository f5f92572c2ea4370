#include "mdesc/live/record.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <iterator>
#include <nlohmann/json.hpp>

namespace mdesc::live {
namespace {

// Shortest text that reads back to the same double; a non-finite value (which the loop never
// lets through) becomes null rather than invalid JSON.
void put_number(std::string& out, double x) {
  if (!std::isfinite(x)) {
    out += "null";
    return;
  }
  if (x == 0) x = 0;  // no "-0" in the file
  fmt::format_to(std::back_inserter(out), "{}", x);
}

void put_vec(std::string& out, const double* v, int n) {
  out += '[';
  for (int i = 0; i < n; ++i) {
    if (i) out += ',';
    put_number(out, v[i]);
  }
  out += ']';
}

void put_sample(std::string& out, const CycleInput& s) {
  out += "{\"t\":";
  put_number(out, s.t);
  out += ",\"position\":";
  put_vec(out, s.pose.p_BE.data(), 3);
  out += ",\"linear\":";
  put_vec(out, s.velocity.v_B.data(), 3);
  out += ",\"angular\":";
  put_vec(out, s.velocity.w_B.data(), 3);
  out += ",\"orientation\":";
  const Eigen::Vector4d q = s.pose.q_BE.coeffs();  // Eigen's order is x, y, z, w: the trace's
  put_vec(out, q.data(), 4);
  out += '}';
}

}  // namespace

std::string format_trace_sample(const CycleInput& sample) {
  std::string out;
  put_sample(out, sample);
  return out;
}

TraceRecorder::TraceRecorder(std::FILE* file, const TraceHeader& header) : file_(file) {
  line_ = "{\"mdesc_trace\":1";
  if (header.world) line_ += ",\"world\":" + nlohmann::json(*header.world).dump();
  line_ += ",\"period\":";
  put_number(line_, header.period);
  line_ += "}\n";
  write_and_flush();
}

bool TraceRecorder::on_cycle(const CycleRecord& cycle) {
  if (!error_.empty()) return false;
  if (!cycle.pose_valid) return true;  // no position yet: a sample would be invalid
  line_.clear();
  put_sample(line_, cycle.input);
  line_ += '\n';
  for (const OperatorEvent e : cycle.input.events) {
    line_ += "{\"t\":";
    put_number(line_, cycle.input.t);
    fmt::format_to(std::back_inserter(line_), ",\"event\":\"{}\"}}\n", to_string(e));
  }
  if (cycle.intention.commit) {
    line_ += "{\"t\":";
    put_number(line_, cycle.input.t);
    line_ += ",\"commit\":" + nlohmann::json(*cycle.intention.commit).dump() + "}\n";
  }
  ++samples_;
  return write_and_flush();
}

bool TraceRecorder::write_and_flush() {
  // One write per cycle, pushed to the kernel at once: a kill loses at most this cycle.
  if (std::fwrite(line_.data(), 1, line_.size(), file_) != line_.size() ||
      std::fflush(file_) != 0) {
    error_ = fmt::format("cannot write the recording: {}", std::strerror(errno));
    return false;
  }
  return true;
}

}  // namespace mdesc::live
