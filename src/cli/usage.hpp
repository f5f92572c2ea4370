#pragma once
#include <CLI/CLI.hpp>
#include <string>

namespace mdesc::cli {

/// The message for a command line CLI11 rejected: "mdesc: error: ..." with a did-you-mean
/// for an unknown subcommand or option, and where to find help.
std::string usage_error_message(const CLI::App& app, int argc, const char* const* argv,
                                const std::string& what);

}  // namespace mdesc::cli
