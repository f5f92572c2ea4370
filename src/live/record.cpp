#include "mdesc/live/record.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "mdesc/live/frames.hpp"

namespace mdesc::live {

std::string format_trace_sample(const CycleInput& sample) {
  return trace::format_record(sample_record(sample));
}

TraceRecorder::TraceRecorder(std::FILE* file, const TraceHeader& header) : writer_(file) {
  writer_.write_header({.version = 1, .world = header.world, .period = header.period});
}

bool TraceRecorder::on_cycle(const CycleRecord& cycle) {
  if (!writer_.status()) return false;
  if (!cycle.pose_valid) return true;  // no position yet: a sample would be invalid
  // Objects, the sample, its events, then commits, one line each (docs/formats.md), each flushed.
  bool ok = true;
  if (!cycle.input.objects.empty()) {
    trace::TraceRecord r;
    r.t = cycle.input.t;
    r.objects.assign(cycle.input.objects.begin(), cycle.input.objects.end());
    ok = writer_.write(r);
  }
  ok = ok && writer_.write(sample_record(cycle.input));
  for (const OperatorEvent e : cycle.input.events) {
    trace::TraceRecord r;
    r.t = cycle.input.t;
    r.event = e == OperatorEvent::kGrasp ? trace::EventKind::kGrasp : trace::EventKind::kRelease;
    ok = ok && writer_.write(r);
  }
  if (cycle.intention.commit) {
    trace::TraceRecord r;
    r.t = cycle.input.t;
    r.commit = cycle.intention.commit;
    ok = ok && writer_.write(r);
  }
  for (const std::string& c : cycle.input.commits) {
    trace::TraceRecord r;
    r.t = cycle.input.t;
    r.commit = c;
    ok = ok && writer_.write(r);
  }
  if (ok) ++samples_;
  return ok;
}

bool RecognizerRecorder::on_cycle(const CycleRecord& c) {
  if (!c.intention.commit || c.input.events.empty()) return rec_.on_cycle(c);
  CycleRecord copy = c;
  copy.intention.commit.reset();
  return rec_.on_cycle(copy);
}

std::string RecognizerRecorder::error() const {
  return fmt::format("writing '{}': {}", path_, rec_.error());
}

diag::Expected<std::FILE*> open_recording(const std::string& path) {
  const auto cannot = [&path](std::string_view why) {
    return diag::failure(diag::DiagId::FileUnavailable,
                         fmt::format("cannot write '{}': {}", path, why));
  };
  const int fd =
      ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NONBLOCK | O_CLOEXEC | O_NOCTTY, 0666);
  if (fd < 0)
    return cannot(errno == ENXIO ? "it is a FIFO that no process reads" : std::strerror(errno));
  std::FILE* f = ::fdopen(fd, "w");
  if (!f) {
    const int fdopen_errno = errno;
    ::close(fd);
    return cannot(std::strerror(fdopen_errno));
  }
  return f;
}

std::optional<std::string> same_file_as(const std::string& path,
                                        const std::vector<std::string>& paths) {
  struct stat target {};
  if (::stat(path.c_str(), &target) != 0) return std::nullopt;  // not there yet: nothing to lose
  for (const std::string& p : paths) {
    struct stat st {};
    if (!p.empty() && p != "-" && ::stat(p.c_str(), &st) == 0 && st.st_dev == target.st_dev &&
        st.st_ino == target.st_ino)
      return p;
  }
  return std::nullopt;
}

}  // namespace mdesc::live
