// Standard output's stream buffer (mdesc/shell/fd_stream.hpp): everything written arrives in
// order, small and large writes alike, and a failed write is remembered with its errno.

#include "mdesc/shell/fd_stream.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <ostream>
#include <string>

namespace mdesc::shell {
namespace {

/// Everything readable from `fd` until its write end is closed.
std::string drain(int fd) {
  std::string out;
  char buf[4096];
  for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;)
    out.append(buf, static_cast<std::size_t>(n));
  return out;
}

TEST(ShellFdStream, SmallAndLargeWritesArriveInOrder) {
  int p[2];
  ASSERT_EQ(::pipe(p), 0);
  const std::string big(100, 'x');
  {
    FdOutBuf buf(p[1], 16);  // smaller than `big`: that goes out unbuffered
    std::ostream out(&buf);
    out << "a" << big << "b" << 'c';
    out.flush();
    EXPECT_TRUE(out.good());
    EXPECT_EQ(buf.error(), 0);
  }
  ::close(p[1]);
  EXPECT_EQ(drain(p[0]), "a" + big + "bc");
  ::close(p[0]);
}

TEST(ShellFdStream, AClosedPipeIsRememberedAsEpipeAndLaterWritesFail) {
  // The process would die of SIGPIPE otherwise (main ignores it, as here).
  auto old = std::signal(SIGPIPE, SIG_IGN);
  int p[2];
  ASSERT_EQ(::pipe(p), 0);
  ::close(p[0]);
  {
    FdOutBuf buf(p[1], 16);
    std::ostream out(&buf);
    out << "text" << std::flush;
    EXPECT_FALSE(out.good());
    EXPECT_EQ(buf.error(), EPIPE);
    out.clear();
    out << "more" << std::flush;
    EXPECT_FALSE(out.good());
    EXPECT_EQ(buf.error(), EPIPE);
  }
  ::close(p[1]);
  std::signal(SIGPIPE, old);
}

TEST(ShellFdStream, WriteFixedWritesTheWholeMessage) {
  int p[2];
  ASSERT_EQ(::pipe(p), 0);
  write_fixed(p[1], "mdesc: error: out of memory\n");
  ::close(p[1]);
  EXPECT_EQ(drain(p[0]), "mdesc: error: out of memory\n");
  ::close(p[0]);
}

TEST(ShellFdStream, AFullDiskIsRememberedAsEnospc) {
  const int fd = ::open("/dev/full", O_WRONLY | O_CLOEXEC);
  if (fd < 0) GTEST_SKIP() << "no /dev/full";
  {
    FdOutBuf buf(fd);
    std::ostream out(&buf);
    out << "text" << std::flush;
    EXPECT_EQ(buf.error(), ENOSPC);
  }
  ::close(fd);
}

}  // namespace
}  // namespace mdesc::shell
