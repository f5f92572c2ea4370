// `mdesc init [DIR]`: writes the starter domain, world and trace (recognize/starter.hpp) to
// DIR, never over a file that is there.

#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "mdesc/recognize/starter.hpp"
#include "output_file.hpp"
#include "subcommand.hpp"

namespace mdesc::cli {
namespace {

namespace fs = std::filesystem;

struct InitOptions {
  std::string dir = ".";
};

int run_init(const InitOptions& o, Io& io) {
  const fs::path dir(o.dir);
  std::vector<std::pair<fs::path, std::string>> files;
  for (recognize::StarterFile& f : recognize::starter_files())
    files.emplace_back(dir / f.name, std::move(f.text));
  std::error_code ec;
  std::vector<std::string> present;
  for (const auto& [path, text] : files)
    if (fs::exists(fs::symlink_status(path, ec))) present.push_back(path.string());
  if (!present.empty()) {
    io.err << "mdesc: error: init does not overwrite files; these exist already:\n";
    for (const std::string& p : present) io.err << "  " << p << '\n';
    io.err << "mdesc: note: remove them, or give another directory: mdesc init DIR\n";
    return kExitInput;
  }
  if (!fs::exists(dir, ec) && !fs::create_directories(dir, ec) && ec)
    return input_error(io, fmt::format("cannot create '{}': {}", o.dir, ec.message()));
  for (const auto& [path, text] : files) {
    if (!write_file(io, path.string(), text)) return kExitInput;
    io.err << "mdesc: wrote " << path.string() << '\n';
  }
  io.err << fmt::format("mdesc: next: mdesc lint {0} {1} && mdesc score {0} {1} {2}\n",
                        files[0].first.string(), files[1].first.string(), files[2].first.string());
  return kExitOk;
}

}  // namespace

void setup_init(CLI::App& app, RunState& state) {
  auto [o, sub] = add_subcommand<InitOptions>(app, "init");
  sub->add_option("DIR", o->dir, "Directory to write them to (created if missing; default: .)")
      ->type_name("DIR");
  finish_subcommand(sub, state, [o](Io& io) { return run_init(*o, io); });
}

}  // namespace mdesc::cli
