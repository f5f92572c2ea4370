#include "mdesc/live/cycle_json.hpp"

#include <fmt/format.h>

#include <iterator>

#include "mdesc/trace/text_fields.hpp"

namespace mdesc::live {

using trace::json_number;
using trace::json_string;

namespace {

std::string json_vec(const Eigen::Vector3d& v) {
  return fmt::format("[{},{},{}]", json_number(v.x()), json_number(v.y()), json_number(v.z()));
}

}  // namespace

/// One cycle as the JSON object of `--format ndjson` (no newline), appended to `buf`; the bag
/// recording carries the same text.
void format_cycle_json(const CycleRecord& c, const RecognizerEngine& engine,
                       fmt::memory_buffer& buf) {
  auto it = std::back_inserter(buf);
  const auto& out = engine.outcomes(c);
  const auto& v = c.input.velocity;
  fmt::format_to(
      it, "{{\"t\":{},\"intention\":{},\"p\":{},\"linear\":{},\"angular\":{},\"faults\":[",
      json_number(c.input.t), c.intention.action ? json_string(*c.intention.action) : "null",
      json_number(c.intention.p), json_vec(v.v_B), json_vec(v.w_B));
  bool first = true;
  for (std::size_t f = 0; f < kFaultCount; ++f) {
    if (!c.faults.has(static_cast<Fault>(f))) continue;
    fmt::format_to(it, "{}\"{}\"", first ? "" : ",", to_string(static_cast<Fault>(f)));
    first = false;
  }
  fmt::format_to(it, "]");
  if (!c.input.events.empty()) {
    fmt::format_to(it, ",\"events\":[");
    for (std::size_t i = 0; i < c.input.events.size(); ++i) {
      fmt::format_to(it, "{}{{\"event\":\"{}\"", i ? "," : "", to_string(c.input.events[i]));
      if (i < out.size() && out[i].commit) {
        fmt::format_to(it, ",\"commit\":{},\"feasible\":{}}}", json_string(*out[i].commit),
                       out[i].feasible_after);
      } else if (i < out.size()) {
        fmt::format_to(it, ",\"unresolved\":true}}");
      } else {
        fmt::format_to(it, ",\"ignored\":\"no arm pose yet\"}}");
      }
    }
    fmt::format_to(it, "]");
  }
  // Explicit commits of the cycle (a replayed trace's commit lines), after its events.
  if (c.pose_valid && !engine.commits().empty()) {
    fmt::format_to(it, ",\"commits\":[");
    for (std::size_t i = 0; i < engine.commits().size(); ++i)
      fmt::format_to(it, "{}{{\"commit\":{},\"feasible\":{}}}", i ? "," : "",
                     json_string(engine.commits()[i].first), engine.commits()[i].second);
    fmt::format_to(it, "]");
  }
  fmt::format_to(it, "}}");
}

BagCycleSink::BagCycleSink(BagRecorder& bag, const RecognizerEngine& engine, std::string path)
    : bag_(bag), engine_(engine), path_(std::move(path)) {}

bool BagCycleSink::on_cycle(const CycleRecord& c) {
  buf_.clear();
  format_cycle_json(c, engine_, buf_);
  written_ = bag_.record(c, std::string_view(buf_.data(), buf_.size()));
  return written_.has_value();
}

std::string BagCycleSink::error() const {
  return fmt::format("writing '{}': {}", path_, written_ ? "" : written_.error().message);
}

}  // namespace mdesc::live
