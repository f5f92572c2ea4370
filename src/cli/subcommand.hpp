#pragma once
// The end every setup_<cmd> shares: the help's footer, -o/--output for a command whose result
// goes to standard output, and the callback that runs the command and keeps its exit code.

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <utility>

#include "common.hpp"
#include "mdesc/diag/diagnostic.hpp"
#include "session.hpp"

namespace mdesc::cli {

/// Says "mdesc: error: MESSAGE" on standard error; returns kExitInput, for `return`.
int input_error(Io& io, const std::string& message);
/// Prints a library failure (diag::Expected's error) as `mdesc: error: MESSAGE [MD09nn]`, with
/// its notes, and returns kExitInput.
int input_error(Io& io, const diag::Diagnostic& failure);

/// The help texts of subcommand `name` (help_texts.cpp): its one-line description, and
/// its footer (an example and the exit status).
std::string help_description(std::string_view name);
std::string help_footer(std::string_view name);

/// A new subcommand `name`, described by help_description(), and the options its parsing
/// fills, shared with the callback that runs it: `auto [o, sub] = add_subcommand<O>(app, "x")`.
template <typename Options>
std::pair<std::shared_ptr<Options>, CLI::App*> add_subcommand(CLI::App& app,
                                                              const std::string& name) {
  return {std::make_shared<Options>(), app.add_subcommand(name, help_description(name))};
}

/// The same for a subcommand that loads a task: its DOMAIN and WORLD arguments
/// (add_task_arguments) fill the options' `paths`.
template <typename Options>
std::pair<std::shared_ptr<Options>, CLI::App*> add_task_subcommand(CLI::App& app,
                                                                   const std::string& name,
                                                                   WorldFrom world,
                                                                   bool required = true) {
  auto made = add_subcommand<Options>(app, name);
  add_task_arguments(made.second, made.first->paths, world, required);
  return made;
}

/// A required PDDL file argument that may be '-' (lint's DOMAIN, fmt's FILES); `what` is the
/// help text, which then says that '-' reads standard input.
template <typename Target>
CLI::Option* add_pddl_argument(CLI::App* sub, const std::string& name, Target& into,
                               const std::string& what) {
  return sub->add_option(name, into, what + "; '-' reads standard input")
      ->required()
      ->type_name("PDDL");
}

/// -j/--jobs N, for the subcommands that run traces at once (1 to 256).
CLI::Option* add_jobs_option(CLI::App* sub, unsigned& jobs, const std::string& help);

/// A run of the subcommand on the given streams; returns the exit code.
using RunFn = std::function<int(Io&)>;

/// Sets the help footer, adds -o/--output into `output` (described as `what`), and runs `run` with
/// its standard output going there (run_with_output). `output` must live as long as `run`
/// (both belong to the subcommand's options, which `run` holds).
void finish_subcommand(CLI::App* sub, RunState& state, std::string& output, const std::string& what,
                       RunFn run);

/// The same for a subcommand that writes its result itself (live, simulate, fit, fmt, init,
/// lsp): no -o.
void finish_subcommand(CLI::App* sub, RunState& state, RunFn run);

}  // namespace mdesc::cli
