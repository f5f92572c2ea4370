#pragma once
#include <CLI/CLI.hpp>
#include <memory>

#include "common.hpp"

namespace mdesc::cli {

/// Builds the whole command line: the root app and every subcommand.
std::unique_ptr<CLI::App> make_app(RunState& state);

// One per subcommand (src/cli/<cmd>.cpp).
void setup_help(CLI::App& app, RunState& state);
void setup_lint(CLI::App& app, RunState& state);      // lint.cpp
void setup_complete(CLI::App& app, RunState& state);  // completion.cpp (hidden)
void setup_ground(CLI::App& app, RunState& state);    // ground.cpp
void setup_score(CLI::App& app, RunState& state);     // score.cpp
void setup_explain(CLI::App& app, RunState& state);   // explain.cpp
void setup_schema(CLI::App& app, RunState& state);    // schema.cpp
void setup_eval(CLI::App& app, RunState& state);      // eval.cpp
void setup_simulate(CLI::App& app, RunState& state);  // simulate.cpp
void setup_fit(CLI::App& app, RunState& state);       // fit.cpp
void setup_live(CLI::App& app, RunState& state);      // live.cpp
void setup_fmt(CLI::App& app, RunState& state);       // fmt.cpp
void setup_init(CLI::App& app, RunState& state);      // init.cpp
void setup_lsp(CLI::App& app, RunState& state);       // lsp.cpp

}  // namespace mdesc::cli
