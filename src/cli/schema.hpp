#pragma once
// `mdesc schema world|trace`: prints the JSON Schema of a file format (schemas/*.json).

#include <CLI/CLI.hpp>
#include <string>
#include <string_view>

#include "common.hpp"

namespace mdesc::cli {

struct SchemaOptions {
  std::string which;   ///< "world", "trace" or "params"
  std::string output;  ///< -o
};

/// The shipped schema text (schemas/NAME.schema.json, embedded at build time); empty if unknown.
std::string_view embedded_schema(std::string_view which);

void setup_schema(CLI::App& app, RunState& state);
int run_schema(const SchemaOptions& options, Io& io);

}  // namespace mdesc::cli
