#include "mdesc/recognize/load_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "mdesc/diag/render.hpp"
#include "mdesc/trace/header_world.hpp"

namespace mdesc::recognize {

ReportedLoad load_reported(const TaskInputs& inputs, const LoadOptions& options,
                           const LoadReportOptions& report) {
  diag::DiagnosticEngine diags;
  LoadResult r = load_task(inputs, diags, options);
  ReportedLoad out;
  const std::string& domain = inputs.domain_path;
  // These two have nothing in a file to point at: the message is all there is.
  if (r.stage == LoadStage::kDomainUnreadable) {
    out.message = fmt::format("mdesc: error: cannot read '{}': {}\n", domain, r.message);
    return out;
  }
  if (r.stage == LoadStage::kNotADomain) {
    out.message =
        fmt::format("mdesc: error: '{}' is not a PDDL domain (define (domain ...))\n", domain);
    return out;
  }
  std::vector<diag::Diagnostic> shown = diags.diagnostics();
  if (r.stage == LoadStage::kDomainInvalid && report.point_at_lint)
    out.message =
        fmt::format("mdesc: error: '{}' has errors; 'mdesc lint {}' lists them\n", domain, domain);
  else if (r.stage == LoadStage::kDomainInvalid)
    std::erase_if(shown, [](const auto& d) { return d.severity != diag::Severity::kError; });
  diag::TextOptions text;
  text.color = report.color;
  if (!r.ok() || report.warnings) out.diagnostics = diag::render_text(r.task->sm, shown, text);
  if (r.ok()) out.task = std::move(r.task);
  return out;
}

const LoadedTask* TaskSet::load(const std::string& world, std::string& message,
                                std::string& diagnostics) {
  for (auto& [w, t] : loaded_)
    if (w == world) return t.get();
  if (std::find(failed_.begin(), failed_.end(), world) != failed_.end()) return nullptr;
  TaskInputs inputs = base_;
  inputs.world_path = world;
  ReportedLoad r = load_reported(inputs, {}, report_);
  message += r.message;
  diagnostics += r.diagnostics;
  if (!r.task) {
    failed_.push_back(world);
    return nullptr;
  }
  loaded_.emplace_back(world, std::move(r.task));
  return loaded_.back().second.get();
}

const LoadedTask* TaskSet::for_trace(const std::string& trace, std::string& message,
                                     std::string& diagnostics) {
  if (!base_.world_path.empty()) return load(base_.world_path, message, diagnostics);
  if (trace == "-") {
    message += "mdesc: error: give WORLD to read a trace from standard input\n";
    return nullptr;
  }
  const std::optional<std::string> world = trace::header_world(trace);
  if (!world) {
    message += fmt::format(
        "mdesc: error: {}: the trace names no world (a header line with \"world\"); give WORLD "
        "(a *.world.json or *.pddl file) before the traces\n",
        trace);
    return nullptr;
  }
  return load(*world, message, diagnostics);
}

}  // namespace mdesc::recognize
