#include "mdesc/trace/lint.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <optional>
#include <sstream>
#include <vector>

#include "mdesc/trace/diagnose.hpp"

namespace mdesc::trace {
namespace {

/// The diagnostic for positions far outside the arm's reach, with a guess at why.
void report_out_of_reach(const source::SourceManager& sm, source::FileId file,
                         const TraceRecord& first_far, const world::ReachModel& reach,
                         std::size_t far, std::size_t samples, diag::DiagnosticEngine& engine) {
  const double d = (first_far.position_W - reach.base_W).norm();
  auto& diag = engine.report(
      diag::DiagId::TraceOutOfReach, source::line_range(sm, file, first_far.line),
      fmt::format("the hand is {:g} m from the arm's base, far outside its reach ({:g} m), "
                  "at {} of the trace's {} samples, first here",
                  d, reach.reach, far, samples));
  switch (world::judge_scale(reach, first_far.position_W)) {
    case world::ScaleVerdict::kCentimetres:
      diag.note(fmt::format("it looks like centimetres ({:g}/100 = {:g} m would be within reach)",
                            d, d / 100));
      break;
    case world::ScaleVerdict::kMillimetres:
      diag.note(fmt::format("it looks like millimetres ({:g}/1000 = {:g} m would be within reach)",
                            d, d / 1000));
      break;
    default:
      diag.note("is the trace recorded in another frame than the world's?");
  }
}

/// The diagnostic for a median period outside [kMinPlausiblePeriod, kMaxPlausiblePeriod].
void check_period(const source::SourceManager& sm, source::FileId file, std::vector<double> dts,
                  std::size_t first_sample_line, diag::DiagnosticEngine& engine) {
  auto mid = dts.begin() + static_cast<std::ptrdiff_t>(dts.size() / 2);
  std::nth_element(dts.begin(), mid, dts.end());
  const double median = *mid;
  if (median >= kMinPlausiblePeriod && median <= kMaxPlausiblePeriod) return;
  auto& diag = engine.report(
      diag::DiagId::TraceImplausiblePeriod, source::line_range(sm, file, first_sample_line),
      fmt::format("the median time between samples is {:g} s; a teleoperation trace is "
                  "sampled every {:g} s to {:g} s",
                  median, kMinPlausiblePeriod, kMaxPlausiblePeriod));
  diag.note(median > kMaxPlausiblePeriod
                ? "trace times are seconds: are these milliseconds?"
                : "trace times are seconds: are samples repeated, or the times scaled?");
}

}  // namespace

bool has_extension(std::string_view path, std::string_view suffix) {
  if (path.size() < suffix.size()) return false;
  std::string ext(path.substr(path.size() - suffix.size()));
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext == suffix;
}

bool is_trace(std::string_view path, std::string_view text) {
  for (std::string_view ext : {".ndjson", ".jsonl", ".csv"})
    if (has_extension(path, ext)) return true;
  const std::string_view first = text.substr(0, text.find('\n'));
  return first.find("\"mdesc_trace\"") != std::string_view::npos;
}

AttributeResolver resolver_for_world(const world::World& w) {
  return [&w](std::string_view object, std::string_view attribute,
              descriptor::AttributeKind kind) -> diag::Status {
    auto unknown = [](std::string message) {
      return diag::failure(diag::DiagId::TraceBadRecord, std::move(message));
    };
    const world::WorldObject* o = w.find_object(object);
    if (!o) return unknown(fmt::format("the world has no object \"{}\"", object));
    const world::WorldAttribute* a = o->find_attribute(attribute);
    if (!a)
      return unknown(fmt::format("{} has no attribute \"{}\" in the world", o->name, attribute));
    if (descriptor::kind_of(a->value) != kind)
      return unknown(fmt::format("{}.{} is a {} in the world, not a {}", o->name, a->name,
                                 descriptor::kind_name(descriptor::kind_of(a->value)),
                                 descriptor::kind_name(kind)));
    return {};
  };
}

void lint_trace(const source::SourceManager& sm, source::FileId file, std::string_view path,
                const world::World* w, diag::DiagnosticEngine& engine) {
  std::istringstream in{std::string(sm.text(file))};
  TraceReaderOptions options;
  if (w) options.resolve = resolver_for_world(*w);
  const TraceFormat format =
      format_from_extension(path).value_or(format_from_content(sm.text(file)));
  auto reader = make_reader(in, format, std::move(options));
  const world::ReachModel reach = w ? world::reach_model(*w) : world::ReachModel{};
  TraceRecord r;
  std::size_t samples = 0, far = 0, first_sample_line = 0;
  std::optional<TraceRecord> first_far;
  std::vector<double> dts;  // s, between consecutive samples
  while (!engine.should_stop()) {
    const ReadStatus status = reader->next(r);
    if (status == ReadStatus::kEnd) break;
    if (status == ReadStatus::kError) {
      const TraceProblem& e = reader->error();
      report(engine, sm, file, e);
      if (e.kind == TraceErrorKind::kIo) break;
      continue;
    }
    if (!r.has_sample) continue;
    if (samples++ == 0)
      first_sample_line = r.line;
    else
      dts.push_back(r.dt);
    if (world::judge_scale(reach, r.position_W) == world::ScaleVerdict::kPlausible) continue;
    if (far++ == 0) first_far = r;
  }
  if (first_far) report_out_of_reach(sm, file, *first_far, reach, far, samples, engine);
  if (!dts.empty() && !engine.should_stop())
    check_period(sm, file, std::move(dts), first_sample_line, engine);
}

}  // namespace mdesc::trace
