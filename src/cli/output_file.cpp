#include "output_file.hpp"

#include <fmt/format.h>

#include <sstream>

#include "mdesc/shell/safe_text.hpp"
#include "subcommand.hpp"

namespace mdesc::cli {

CLI::Option* add_output_option(CLI::App* sub, std::string& path, const std::string& what) {
  return sub
      ->add_option("-o,--output", path,
                   fmt::format("Write {} to FILE, whole (not at all after an error)", what))
      ->type_name(kAnyFile);
}

int run_with_output(const std::string& path, Io& io, const std::function<int(Io&)>& run) {
  if (path.empty() || path == "-") return run(io);
  std::ostringstream collected;
  int code = kExitOk;
  {
    shell::SafeTextBuf filter(collected.rdbuf());
    std::ostream out(&filter);
    Io to_file{out,        io.err,           /*out_is_tty=*/false, io.err_is_tty, io.no_color_env,
               &collected, io.raw_err_stream};
    code = run(to_file);
    out.flush();
  }
  if (code != kExitOk && code != kExitFindings) return code;
  return write_file(io, path, collected.str()) ? code : kExitInput;
}

bool write_file(Io& io, const std::string& path, const std::string& text) {
  auto written = shell::write_file_atomically(path, text);
  if (!written) input_error(io, written.error());
  return written.has_value();
}

}  // namespace mdesc::cli
