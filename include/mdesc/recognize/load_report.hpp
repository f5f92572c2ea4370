#pragma once
// A task loaded for a subcommand, with what loading has to tell people already rendered:
// the messages that have no place in a file to point at, and the diagnostics. The caller
// prints them; nothing here does.

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "mdesc/recognize/load.hpp"

namespace mdesc::recognize {

struct ReportedLoad {
  std::unique_ptr<LoadedTask> task;  ///< null after an error
  /// "mdesc: error: ..." lines (an unreadable domain, one that is none, one with errors).
  /// Plain text naming files: to be escaped on a terminal.
  std::string message;
  std::string diagnostics;  ///< diag::render_text's, safe for a terminal already
};

struct LoadReportOptions {
  bool color = false;  ///< colour the diagnostics
  /// Render the diagnostics of a task that loaded too (its warnings); else only after an
  /// error.
  bool warnings = false;
  /// A domain with errors: a message pointing at `mdesc lint`, which lists them, and every
  /// diagnostic; false: its errors alone (grounding's report).
  bool point_at_lint = true;
};

/// load_task(inputs) with its outcome rendered as `mdesc` reports it.
ReportedLoad load_reported(const TaskInputs& inputs, const LoadOptions& options,
                           const LoadReportOptions& report);

/// The tasks a set of traces is replayed against: `base.world_path` for every trace when
/// given, else the world each trace's header names ("world": "x.world.json", relative to the
/// trace). Each world is loaded once, and a world that failed is not tried again.
class TaskSet {
 public:
  TaskSet(TaskInputs base, LoadReportOptions report) : base_(std::move(base)), report_(report) {}
  /// The task for `trace`; null when it cannot be had, the reason appended to `message` and
  /// `diagnostics` (as in ReportedLoad).
  const LoadedTask* for_trace(const std::string& trace, std::string& message,
                              std::string& diagnostics);
  const LoadReportOptions& report() const { return report_; }

 private:
  const LoadedTask* load(const std::string& world, std::string& message, std::string& diagnostics);
  TaskInputs base_;
  LoadReportOptions report_;
  std::vector<std::pair<std::string, std::unique_ptr<LoadedTask>>> loaded_;
  std::vector<std::string> failed_;
};

}  // namespace mdesc::recognize
