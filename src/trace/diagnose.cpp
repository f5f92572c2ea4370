#include "mdesc/trace/diagnose.hpp"

namespace mdesc::trace {

diag::Diagnostic& report(diag::DiagnosticEngine& engine, const source::SourceManager& sm,
                         source::FileId file, const TraceProblem& problem) {
  const source::SourceRange range = problem.line > 0
                                        ? source::line_range(sm, file, problem.line, problem.column)
                                        : source::SourceRange{file, 0, 0};
  return engine.report(problem.id, range, problem.message);
}

diag::Diagnostic& report_streamed(diag::DiagnosticEngine& engine, source::SourceManager& sm,
                                  const std::string& shown, const TraceProblem& problem,
                                  std::string line_text) {
  const source::FileId file =
      sm.add_excerpt(shown, std::move(line_text), static_cast<std::uint32_t>(problem.line));
  return report(engine, sm, file, problem);
}

diag::Diagnostic& report_streamed(diag::DiagnosticEngine& engine, source::SourceManager& sm,
                                  const std::string& shown, const TraceProblem& problem) {
  return report_streamed(engine, sm, shown, problem, problem.text);
}

}  // namespace mdesc::trace
