#pragma once
// Child processes for the end-to-end tests (spacenavd, roscore, stand-in drivers): started in
// their own process group with an explicit environment, output to a log file, and always
// killed (the whole group) when the handle goes away. Waiting is bounded.

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace mdesc::live::testing {

/// Finds an executable on PATH (or returns the argument if it contains a slash and exists).
inline std::optional<std::string> find_program(const std::string& name) {
  if (name.find('/') != std::string::npos) {
    if (::access(name.c_str(), X_OK) == 0) return name;
    return std::nullopt;
  }
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = dirs.find(':', start);
    const std::string dir = dirs.substr(start, end == std::string::npos ? end : end - start);
    const std::string full = (dir.empty() ? "." : dir) + "/" + name;
    if (::access(full.c_str(), X_OK) == 0) return full;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return std::nullopt;
}

class Child {
 public:
  Child() = default;
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  Child(Child&& o) noexcept : pid_(o.pid_), status_(o.status_) { o.pid_ = -1; }
  Child& operator=(Child&& o) noexcept {
    if (this != &o) {
      kill_group(SIGKILL);
      reap(std::chrono::milliseconds(2000));
      pid_ = o.pid_;
      status_ = o.status_;
      o.pid_ = -1;
    }
    return *this;
  }
  ~Child() {
    kill_group(SIGKILL);
    reap(std::chrono::milliseconds(2000));
  }

  /// Starts argv[0] (a full path) with the current environment plus `env` ("K=V"; a "K=" entry
  /// removes K), in `cwd`, stdout and stderr appended to `log`.
  static Child spawn(const std::vector<std::string>& argv, const std::vector<std::string>& env,
                     const std::filesystem::path& cwd, const std::filesystem::path& log,
                     int stdin_fd = -1) {
    // Everything the child needs is built before fork(): after it, only async-signal-safe calls.
    std::vector<std::string> envs;
    for (char** e = environ; *e; ++e) {
      const std::string kv = *e;
      const std::string key = kv.substr(0, kv.find('='));
      bool overridden = false;
      for (const auto& o : env) overridden |= o.substr(0, o.find('=')) == key;
      if (!overridden) envs.push_back(kv);
    }
    for (const auto& o : env) {
      if (o.back() != '=') envs.push_back(o);
    }
    std::vector<char*> cargv, cenv;
    for (const auto& a : argv) cargv.push_back(const_cast<char*>(a.c_str()));
    cargv.push_back(nullptr);
    for (const auto& e : envs) cenv.push_back(const_cast<char*>(e.c_str()));
    cenv.push_back(nullptr);
    const std::string cwd_s = cwd.string(), log_s = log.string();

    Child c;
    c.pid_ = ::fork();
    if (c.pid_ == 0) {
      ::setpgid(0, 0);
      const int fd = ::open(log_s.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      if (fd >= 0) {
        ::dup2(fd, 1);
        ::dup2(fd, 2);
      }
      if (stdin_fd >= 0) {
        ::dup2(stdin_fd, 0);
      } else {
        const int null_fd = ::open("/dev/null", O_RDONLY);
        if (null_fd >= 0) ::dup2(null_fd, 0);
      }
      if (::chdir(cwd_s.c_str()) != 0) ::_exit(126);
      ::execve(cargv[0], cargv.data(), cenv.data());
      ::_exit(127);
    }
    if (c.pid_ > 0) ::setpgid(c.pid_, c.pid_);  // also here: no race with kill_group()
    return c;
  }

  pid_t pid() const { return pid_; }
  bool started() const { return pid_ > 0; }

  /// Signals the child's whole process group (roscore's rosmaster and rosout included), also
  /// after the leader itself has exited.
  void kill_group(int sig) const {
    if (pid_ > 0) ::kill(-pid_, sig);
  }
  void signal(int sig) const {
    if (pid_ > 0 && !status_) ::kill(pid_, sig);
  }

  /// Waits at most `timeout` for the child to exit; its wait status, or nullopt.
  std::optional<int> reap(std::chrono::milliseconds timeout) {
    if (pid_ <= 0) return std::nullopt;
    if (status_) return status_;
    const auto end = std::chrono::steady_clock::now() + timeout;
    for (;;) {
      int st = 0;
      const pid_t r = ::waitpid(pid_, &st, WNOHANG);
      if (r == pid_) {
        status_ = st;
        return status_;
      }
      if (r < 0 || std::chrono::steady_clock::now() >= end) return std::nullopt;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  }

  /// True while the child runs.
  bool running() {
    if (pid_ <= 0 || status_) return false;
    return !reap(std::chrono::milliseconds(0));
  }

 private:
  pid_t pid_ = -1;
  std::optional<int> status_;
};

/// Contents of a (log) file, for failure messages.
inline std::string slurp(const std::filesystem::path& p) {
  std::string s;
  if (std::FILE* f = std::fopen(p.c_str(), "r")) {
    char buf[4096];
    std::size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
    std::fclose(f);
  }
  return s;
}

}  // namespace mdesc::live::testing
