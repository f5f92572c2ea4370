#include "support/process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

extern char** environ;

namespace mdesc::testing {
namespace {

/// A temporary file removed when it goes out of scope.
class TempFile {
 public:
  TempFile() {
    std::string pattern = (std::filesystem::temp_directory_path() / "mdesc-test-XXXXXX").string();
    fd_ = ::mkstemp(pattern.data());
    path_ = pattern;
  }
  ~TempFile() {
    if (fd_ >= 0) ::close(fd_);
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  int fd() const { return fd_; }
  bool ok() const { return fd_ >= 0; }
  std::string read() const {
    std::ifstream in(path_, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

 private:
  int fd_ = -1;
  std::filesystem::path path_;
};

}  // namespace

ProcessResult run_process(const std::vector<std::string>& argv, const ProcessOptions& options) {
  ProcessResult r;
  TempFile in, out, err;
  if (argv.empty() || !in.ok() || !out.ok() || !err.ok()) {
    r.exit_code = 127;
    r.err = "run_process: no program or no temporary files";
    return r;
  }
  if (::write(in.fd(), options.stdin_text.data(), options.stdin_text.size()) !=
      static_cast<ssize_t>(options.stdin_text.size())) {
    r.exit_code = 127;
    r.err = "run_process: cannot write stdin";
    return r;
  }
  ::lseek(in.fd(), 0, SEEK_SET);

  // Everything the child needs is built before fork: after it only async-signal-safe calls.
  std::vector<std::string> env_strings;
  for (char** e = environ; *e; ++e) {
    std::string_view kv(*e);
    std::string key(kv.substr(0, kv.find('=')));
    if (!options.env.count(key)) env_strings.emplace_back(kv);
  }
  for (const auto& [k, v] : options.env) env_strings.push_back(k + "=" + v);
  std::vector<char*> envp, args;
  for (auto& s : env_strings) envp.push_back(s.data());
  envp.push_back(nullptr);
  std::vector<std::string> argv_copy = argv;
  for (auto& s : argv_copy) args.push_back(s.data());
  args.push_back(nullptr);
  std::string cwd = options.cwd.string();

  // A pseudo-terminal for stderr: the master stays here and is drained while the child runs
  // (a full terminal buffer would block the child).
  int pty_master = -1;
  std::string pty_slave;
  if (options.stderr_is_tty) {
    pty_master = ::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
    const char* name = pty_master >= 0 && ::grantpt(pty_master) == 0 && ::unlockpt(pty_master) == 0
                           ? ::ptsname(pty_master)
                           : nullptr;
    if (name == nullptr) {
      if (pty_master >= 0) ::close(pty_master);
      r.exit_code = 127;
      r.err = "run_process: no pseudo-terminal";
      return r;
    }
    pty_slave = name;
  }
  auto drain_pty = [&](int wait_ms) {
    if (pty_master < 0) return;
    char buf[4096];
    for (pollfd p{pty_master, POLLIN, 0}; ::poll(&p, 1, wait_ms) > 0; p.revents = 0) {
      const ssize_t n = ::read(pty_master, buf, sizeof buf);
      if (n <= 0) break;  // EIO once the child's side is closed
      r.err.append(buf, static_cast<std::size_t>(n));
    }
  };

  pid_t pid = ::fork();
  if (pid < 0) {
    if (pty_master >= 0) ::close(pty_master);
    r.exit_code = 127;
    r.err = std::string("run_process: fork: ") + std::strerror(errno);
    return r;
  }
  if (pid == 0) {
    if (!cwd.empty() && ::chdir(cwd.c_str()) != 0) ::_exit(127);
    if (options.close_stdin)
      ::close(0);
    else
      ::dup2(in.fd(), 0);
    ::dup2(out.fd(), 1);
    if (pty_master >= 0) {
      const int slave = ::open(pty_slave.c_str(), O_RDWR | O_NOCTTY);
      if (slave < 0) ::_exit(127);
      ::dup2(slave, 2);
    } else {
      ::dup2(err.fd(), 2);
    }
    ::execve(args[0], args.data(), envp.data());
    ::_exit(127);
  }
  int status = 0;
  auto deadline = std::chrono::steady_clock::now() + options.timeout;
  while (true) {
    pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) break;
    drain_pty(0);
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      r.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.out = out.read();
  if (pty_master >= 0) {
    drain_pty(50);
    ::close(pty_master);
  } else {
    r.err = err.read();
  }
  return r;
}

std::vector<std::string> split_words(std::string_view line) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    char c = line[i];
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      if (in_word) words.push_back(std::move(word));
      word.clear();
      in_word = false;
    } else if (c == '\'') {
      std::size_t close = line.find('\'', i + 1);
      if (close == std::string_view::npos) close = line.size();
      word.append(line.substr(i + 1, close - i - 1));
      i = close;
      in_word = true;
    } else if (c == '"') {
      for (++i; i < line.size() && line[i] != '"'; ++i) {
        if (line[i] == '\\' && i + 1 < line.size()) ++i;
        word += line[i];
      }
      in_word = true;
    } else if (c == '\\' && i + 1 < line.size()) {
      word += line[++i];
      in_word = true;
    } else {
      word += c;
      in_word = true;
    }
  }
  if (in_word) words.push_back(std::move(word));
  return words;
}

}  // namespace mdesc::testing
