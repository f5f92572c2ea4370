#pragma once
// Runs a program the way the golden CLI tests need: given arguments, stdin text, working
// directory and environment overrides; captures stdout, stderr and the exit status.

#include <chrono>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace mdesc::testing {

struct ProcessResult {
  int exit_code = -1;  ///< exit status, or -1 when killed by a signal
  int signal = 0;      ///< the signal that ended it, 0 if it exited
  bool timed_out = false;
  std::string out;
  std::string err;
};

struct ProcessOptions {
  std::filesystem::path cwd;                 ///< empty: the current directory
  std::string stdin_text;                    ///< fed on standard input (then EOF)
  std::map<std::string, std::string> env;    ///< set on top of the inherited environment
  std::chrono::milliseconds timeout{20000};  ///< killed (SIGKILL) after this
  bool close_stdin = false;                  ///< start with fd 0 closed (stdin_text unused)
  /// Standard error is the slave side of a pseudo-terminal (isatty(2) holds in the child), read
  /// from the master side into `err`; the terminal turns "\n" into "\r\n".
  bool stderr_is_tty = false;
};

/// Runs `argv[0]` (a path, not searched in PATH) with `argv`. Never throws for the child's
/// failures; a failure to start it gives exit_code 127 and the reason in `err`.
ProcessResult run_process(const std::vector<std::string>& argv, const ProcessOptions& options);

/// Splits a command line into words: whitespace separates, '...' and "..." quote, a
/// backslash escapes the next character (outside single quotes).
std::vector<std::string> split_words(std::string_view line);

}  // namespace mdesc::testing
