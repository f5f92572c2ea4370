// `mdesc schema world|trace|params`: prints the JSON Schema of a file format (schemas/*.json).

#include <fmt/format.h>

#include <ostream>
#include <string_view>

#include "commands.hpp"
#include "mdesc/recognize/params.hpp"
#include "subcommand.hpp"

namespace mdesc::cli {

extern const char kWorldSchemaText[];
extern const char kTraceSchemaText[];

namespace {

struct SchemaOptions {
  std::string which;   ///< "world", "trace" or "params"
  std::string output;  ///< -o
};

/// The shipped schema text (schemas/NAME.schema.json, embedded at build time); empty if unknown.
std::string_view embedded_schema(std::string_view which) {
  if (which == "world") return kWorldSchemaText;
  if (which == "trace") return kTraceSchemaText;
  if (which == "params") return recognize::params_schema();
  return {};
}

int run_schema(const SchemaOptions& options, Io& io) {
  const std::string_view text = embedded_schema(options.which);
  if (text.empty())
    return input_error(io,
                       fmt::format("unknown format '{}' (world, trace, params)", options.which));
  io.out << text;
  if (text.back() != '\n') io.out << '\n';
  return kExitOk;
}

}  // namespace

void setup_schema(CLI::App& app, RunState& state) {
  auto [opts, sub] = add_subcommand<SchemaOptions>(app, "schema");
  sub->add_option(
         "FORMAT", opts->which,
         "world (*.world.json), trace (*.trace.ndjson lines) or params (PARAMS.json of mdesc fit)")
      ->required()
      ->check(CLI::IsMember({"world", "trace", "params"}));
  finish_subcommand(sub, state, opts->output, "the schema",
                    [opts](Io& io) { return run_schema(*opts, io); });
}

}  // namespace mdesc::cli
