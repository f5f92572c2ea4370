#pragma once
// What score, explain, eval, simulate and live share: load a domain and a world, check them,
// compile the grounding task and the motion model; and the recognizer options.

#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common.hpp"
#include "mdesc/diag/diagnostic.hpp"
#include "mdesc/eval/trace_runs.hpp"
#include "mdesc/ground/task.hpp"
#include "mdesc/recognize/engine.hpp"
#include "mdesc/recognize/load.hpp"
#include "mdesc/recognize/load_report.hpp"
#include "mdesc/recognize/params.hpp"
#include "mdesc/source/source.hpp"
#include "mdesc/syntax/ast.hpp"
#include "mdesc/trace/text_fields.hpp"
#include "mdesc/world/symbols.hpp"
#include "mdesc/world/world.hpp"

namespace mdesc::cli {

/// A domain and a world, checked and compiled (recognize::load_task). Engines borrow it.
using Session = recognize::LoadedTask;

struct SessionPaths {
  std::string domain, world, geometry;
};

/// Loads and checks; on any error prints the diagnostics to io.err and returns null (the
/// caller exits 2). Warnings are printed only when `show_warnings`.
std::unique_ptr<Session> load_session(const SessionPaths& paths, Io& io, ColorMode color,
                                      bool show_warnings = false);

/// Prints what loading had to say (its message, then its diagnostics, coloured when `color`);
/// returns the task, null after an error.
std::unique_ptr<Session> print_load(recognize::ReportedLoad loaded, Io& io, bool color);

/// For score, eval and fit (DOMAIN WORLD TRACE...): a WORLD argument that names a trace (*.ndjson,
/// *.jsonl, *.csv) is the first trace, and the traces' headers name their worlds.
void world_may_be_a_trace(SessionPaths& paths, std::vector<std::string>& traces);

/// The sessions that a set of traces is scored in (recognize::TaskSet): WORLD for every
/// trace when given, else the world each trace's header names.
using SessionSet = recognize::TaskSet;
SessionSet session_set(const SessionPaths& paths, Io& io, ColorMode color);

/// Each trace with its session, all of them loaded before any trace runs (threads only read
/// them); false when one cannot be had (the reason is printed).
bool trace_jobs(SessionSet& sessions, const std::vector<std::string>& traces,
                std::vector<eval::TraceJob>& jobs, Io& io);

/// Recognizer options as the command line gives them (score, explain, eval, live, fit).
struct RecognizerCli {
  std::string recognizer{recognize::recognizer_name(recognize::kDefaultRecognizer)};
  /// Every parameter (recognize::param_specs() names them); `engine.recognizer` is set from
  /// `recognizer` by resolve_recognizer().
  recognize::EngineOptions engine;
  std::string params_file;  ///< --params PARAMS.json
  CLI::Option* recognizer_option = nullptr;
  std::vector<std::pair<std::string, CLI::Option*>> param_options;
};

/// Adds --recognizer, one option per recognize::param_specs() entry and --params.
/// `allow_all` accepts `all` (eval, fit).
void add_recognizer_options(CLI::App* sub, RecognizerCli& r, bool allow_all = false);

/// Applies --params (a fitted PARAMS.json) under the options given explicitly, and sets the
/// recognizer. False with the message printed to io.err when the file is unusable.
bool resolve_recognizer(RecognizerCli& r, Io& io);

/// Where a subcommand's world comes from: its WORLD argument, or (score, eval, fit) the
/// traces' headers when WORLD is left out.
enum class WorldFrom { kArgument, kArgumentOrTraceHeaders };

/// The DOMAIN and WORLD arguments, the same in every subcommand that loads a task.
void add_task_arguments(CLI::App* sub, SessionPaths& paths, WorldFrom world, bool required = true);

/// Adds --geometry (a PDDL problem world's geometry JSON) and --color.
void add_world_options(CLI::App* sub, SessionPaths& paths, ColorMode& color);

// The JSON and CSV fields of the outputs (trace/text_fields.hpp).
using trace::csv_field;
using trace::json_number;
using trace::json_string;
using trace::json_value;

}  // namespace mdesc::cli
