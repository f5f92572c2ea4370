#include "mdesc/recognize/load.hpp"

#include "mdesc/ground/grounder.hpp"
#include "mdesc/sema/check.hpp"
#include "mdesc/syntax/parser.hpp"

namespace mdesc::recognize {

LoadResult load_task(const TaskInputs& inputs, diag::DiagnosticEngine& diags,
                     const LoadOptions& options) {
  LoadResult out;
  auto stop = [&](LoadStage stage) {
    out.stage = stage;
    return std::move(out);
  };
  out.task = std::make_unique<LoadedTask>();
  LoadedTask& t = *out.task;

  source::FileId domain_file = source::kNoFile;
  if (inputs.domain_text) {
    domain_file = t.sm.add_buffer(inputs.domain_path, *inputs.domain_text);
  } else {
    const source::ReadResult r = t.sm.read_file(inputs.domain_path);
    if (!r.ok()) {
      out.message = r.message;
      return stop(LoadStage::kDomainUnreadable);
    }
    domain_file = r.file;
  }
  t.parsed = syntax::parse_file(t.sm, domain_file, diags);
  if (diags.has_errors()) return stop(LoadStage::kDomainSyntax);
  if (!t.parsed.domain) return stop(LoadStage::kNotADomain);

  // The check runs into its own engine so that its warnings can be left out: they are lint's
  // business, and a command that is not lint shows them only when asked.
  diag::DiagnosticEngine checked(diags.options());
  sema::CheckOptions check;
  check.hygiene = options.hygiene;
  // The model the check resolves is the one world validation and grounding read.
  t.domain_model = std::make_unique<const sema::DomainModel>(
      sema::check_domain_model(t.sm, *t.parsed.domain, checked, check));
  const bool domain_ok = !checked.has_errors();
  if (domain_ok && !options.domain_warnings) checked = diag::DiagnosticEngine(diags.options());
  diags.absorb(std::move(checked));
  if (!domain_ok) return stop(LoadStage::kDomainInvalid);

  world::LoadedWorld loaded =
      inputs.world_text
          ? world::load_world(t.sm, t.sm.add_buffer(inputs.world_path, *inputs.world_text),
                              inputs.geometry_path, diags)
          : world::load_world(t.sm, inputs.world_path, inputs.geometry_path, diags);
  t.symbols = std::make_unique<world::DomainSymbols>(*t.domain_model);
  if (loaded.world && !diags.has_errors() && !world::has_errors(loaded.issues))
    world::validate_world(*t.symbols, *loaded.world, loaded.issues);
  world::report_issues(t.sm, loaded.issues, diags);
  if (!loaded.world || diags.has_errors()) return stop(LoadStage::kWorldInvalid);
  t.world = std::move(loaded.world);

  t.task = ground::compile_task(*t.symbols, *t.world, diags);
  if (!t.task) return stop(LoadStage::kTaskInvalid);
  if (options.build_model) t.model = MotionModel::build(*t.task);
  return out;
}

}  // namespace mdesc::recognize
