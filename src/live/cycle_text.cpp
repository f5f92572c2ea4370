#include "mdesc/live/cycle_text.hpp"

#include <iterator>
#include <ostream>

#include "mdesc/live/cycle_json.hpp"

namespace mdesc::live {

CycleText::CycleText(CycleFormat format, const RecognizerEngine& engine, CycleTextOptions options)
    : format_(format), engine_(engine), o_(std::move(options)) {}

std::string CycleText::warnings(const CycleRecord& c) const {
  std::string s;
  for (const auto& n : c.notices) s += "mdesc: warning: " + n + '\n';
  if (c.pose_valid)
    for (const auto& n : engine_.errors()) s += "mdesc: warning: " + n + '\n';
  return s;
}

std::string_view CycleText::finish() const {
  return format_ == CycleFormat::kText && o_.tty && printed_ ? "\n" : "";
}

void CycleText::format(const CycleRecord& c, fmt::memory_buffer& out) {
  if (format_ == CycleFormat::kNdjson) {
    format_cycle_json(c, engine_, out);
    out.push_back('\n');
    return;
  }
  text(c, out);
}

void CycleText::event_lines(const CycleRecord& c, fmt::memory_buffer& out) {
  auto it = std::back_inserter(out);
  const auto& outcomes = engine_.outcomes(c);
  for (std::size_t i = 0; i < c.input.events.size(); ++i) {
    const std::string what =
        i >= outcomes.size() ? std::string("ignored (no arm pose yet)")
        : outcomes[i].commit
            ? fmt::format("commit {} ({} feasible now)", escaped(*outcomes[i].commit),
                          outcomes[i].feasible_after)
            : std::string("unresolved (nothing recognized that it ends), nothing committed");
    fmt::format_to(it, "{}{:>8.3f}  {}: {}\n", o_.tty && printed_ ? "\r\x1b[K" : "", c.input.t,
                   to_string(c.input.events[i]), what);
    printed_ = false;
  }
  if (c.pose_valid)
    for (const auto& [action, feasible] : engine_.commits()) {
      fmt::format_to(it, "{}{:>8.3f}  commit {} ({} feasible now)\n",
                     o_.tty && printed_ ? "\r\x1b[K" : "", c.input.t, escaped(action), feasible);
      printed_ = false;
    }
}

void CycleText::text(const CycleRecord& c, fmt::memory_buffer& out) {
  const std::string name = escaped(c.intention.action.value_or("uncertain"));
  const std::string faults = fault_names(c.faults, ",");
  event_lines(c, out);
  auto it = std::back_inserter(out);
  if (o_.tty) {
    // At most ~20 redraws a second: a terminal cannot show more and each write costs.
    if (c.input.events.empty() && printed_ && c.input.t - last_draw_ < 0.05) return;
    last_draw_ = c.input.t;
    const bool paint = o_.color;
    fmt::format_to(it, "\r{:>8.3f}  {}{}{}  p {:.2f}  |v| {:.3f} m/s{}{}{}{}\x1b[K", c.input.t,
                   paint ? "\x1b[1m" : "", name, paint ? "\x1b[0m" : "", c.intention.p,
                   c.input.velocity.v_B.norm(), faults.empty() ? "" : "  ",
                   paint && !faults.empty() ? "\x1b[31m" : "", faults,
                   paint && !faults.empty() ? "\x1b[0m" : "");
    printed_ = true;
    return;
  }
  if (printed_ && name == last_name_ && faults == last_faults_) return;
  fmt::format_to(it, "{:>8.3f}  {}  p {:.2f}{}{}\n", c.input.t, name, c.intention.p,
                 faults.empty() ? "" : "  ", faults);
  last_name_ = name;
  last_faults_ = faults;
  printed_ = true;
}

bool CyclePrinter::on_cycle(const CycleRecord& c) {
  err_ << text_.warnings(c);
  buf_.clear();
  text_.format(c, buf_);
  if (buf_.size() == 0) return true;
  std::ostream& shown = text_.raw() && raw_out_ ? *raw_out_ : out_;
  shown.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
  out_.flush();
  if (!out_) broken_ = true;
  return !broken_;
}

void CyclePrinter::finish() {
  if (text_.finish().empty()) return;
  out_ << text_.finish();
  out_.flush();
}

}  // namespace mdesc::live
