#include "mdesc/eval/labels.hpp"

#include <fmt/format.h>

namespace mdesc::eval {

bool LabelTracker::update(const recognize::Engine& e, const trace::TraceRecord& r) {
  if (r.label_change == trace::LabelChange::kNone || failure_) return false;
  seen_ = true;
  truth_.reset();
  if (r.label_change == trace::LabelChange::kNull) return true;
  auto parsed = e.parse_action(r.label);
  if (!parsed) {
    failure_ = recognize::RecordError{diag::DiagId::TraceUnknownAction,
                                      fmt::format("label: {}", parsed.error().message)};
    return false;
  }
  truth_ = std::move(*parsed);
  return true;
}

}  // namespace mdesc::eval
