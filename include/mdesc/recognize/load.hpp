#pragma once
// The pipeline from a domain and a world to what the recognizer runs on: parse and check the
// domain, read and validate the world, compile the grounding task, resolve the motion model.
// What score, explain, eval, fit, simulate, live, ground and the benchmarks share; the
// library reports through diagnostics and a stage, the caller prints.
//
// Example:
// ```
// diag::DiagnosticEngine diags;
// recognize::LoadResult r = recognize::load_task({.domain_path = "kitchen.pddl",
//                                                 .world_path = "kitchen.world.json"}, diags);
// if (!r.ok()) { /* r.stage says where it stopped; diags holds the findings */ }
// recognize::Engine engine(*r.task->task, *r.task->model, {});
// ```

#include <memory>
#include <optional>
#include <string>

#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/ground/task.hpp"
#include "mdesc/recognize/engine.hpp"
#include "mdesc/sema/domain_model.hpp"
#include "mdesc/source/source.hpp"
#include "mdesc/syntax/ast.hpp"
#include "mdesc/world/symbols.hpp"
#include "mdesc/world/world.hpp"

namespace mdesc::recognize {

/// A domain and a world, checked and compiled. Immutable once loaded; engines borrow it.
/// Held behind a pointer: the task and the model point into the other members.
struct LoadedTask {
  source::SourceManager sm;
  syntax::ParsedFile parsed;
  /// The domain's declarations as the check resolved them, once; `symbols` (what world
  /// validation and grounding read) is a view of it.
  std::unique_ptr<const sema::DomainModel> domain_model;
  std::unique_ptr<world::DomainSymbols> symbols;
  std::optional<world::World> world;
  std::optional<ground::Task> task;
  std::optional<MotionModel> model;  ///< unset when LoadOptions::build_model is false
  const syntax::Domain& domain() const { return *parsed.domain; }
};

/// Where each input comes from: a path, or text given in memory (then the path is the name
/// diagnostics show). An empty geometry path means none.
struct TaskInputs {
  std::string domain_path;
  std::string world_path;
  std::string geometry_path;
  std::optional<std::string> domain_text;
  std::optional<std::string> world_text;
};

struct LoadOptions {
  /// Keep the domain check's warnings in the diagnostics (score -W); its errors are always
  /// kept. The check runs without the hygiene group either way unless `hygiene` is set.
  bool domain_warnings = true;
  bool hygiene = false;
  /// The motion model costs a pass over every schema's :motion; `ground --reachable` needs
  /// only the task.
  bool build_model = true;
};

/// How far loading got. Everything but kLoaded left its findings in the diagnostics, except
/// kDomainUnreadable and kNotADomain, which have no place in a file to point at (`message`).
enum class LoadStage : std::uint8_t {
  kLoaded,
  kDomainUnreadable,  ///< the domain file cannot be read (`message` says why)
  kDomainSyntax,      ///< the domain file does not parse
  kNotADomain,        ///< it parses, but defines no domain (a problem, say)
  kDomainInvalid,     ///< the domain check found errors
  kWorldInvalid,      ///< the world cannot be read or does not fit the domain
  kTaskInvalid,       ///< the grounding task cannot be compiled
};

struct LoadResult {
  /// Always set: complete when `ok()`, else as far as loading got (its source manager is what
  /// the diagnostics point into, for rendering them).
  std::unique_ptr<LoadedTask> task;
  LoadStage stage = LoadStage::kLoaded;
  std::string message;  ///< for kDomainUnreadable: the system's reason
  bool ok() const { return stage == LoadStage::kLoaded; }
};

/// Runs the pipeline, stopping at the first stage with an error.
LoadResult load_task(const TaskInputs& inputs, diag::DiagnosticEngine& diags,
                     const LoadOptions& options = {});

}  // namespace mdesc::recognize
