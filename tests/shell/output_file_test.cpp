// Result files written whole (mdesc/shell/output_file.hpp): a new file, a replaced one that
// keeps its mode, a symbolic link that stays a link, hard links that keep sharing the text,
// and what is never replaced (a directory, /dev/null).

#include "mdesc/shell/output_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <string>

#include "support/files.hpp"
#include "support/scratch.hpp"

namespace mdesc::shell {
namespace {

namespace fs = std::filesystem;
using testing::read_text;

class ShellOutputFile : public ::testing::Test {
 protected:
  /// The names in the folder: a temporary left behind would show here.
  std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), {}));
  }
  testing::ScratchFolder scratch_{"mdesc-shell-out"};
  const fs::path& dir_ = scratch_.path;
};

TEST_F(ShellOutputFile, ANewFileGetsTheTextAndNoTemporaryStays) {
  const fs::path f = dir_ / "out.txt";
  EXPECT_TRUE(write_file_atomically(f.string(), "hello\n"));
  EXPECT_EQ(read_text(f), "hello\n");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(ShellOutputFile, AReplacedFileKeepsItsMode) {
  const fs::path f = dir_ / "out.txt";
  ASSERT_TRUE(write_file_atomically(f.string(), "old text, longer than the new\n"));
  ASSERT_EQ(::chmod(f.c_str(), 0640), 0);
  EXPECT_TRUE(write_file_atomically(f.string(), "new\n"));
  EXPECT_EQ(read_text(f), "new\n");
  struct stat st {};
  ASSERT_EQ(::stat(f.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0640u);
}

TEST_F(ShellOutputFile, ASymbolicLinkStaysALinkToTheNewText) {
  const fs::path target = dir_ / "target.txt", link = dir_ / "link.txt";
  ASSERT_TRUE(write_file_atomically(target.string(), "old\n"));
  fs::create_symlink(target, link);
  EXPECT_TRUE(write_file_atomically(link.string(), "new\n"));
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(read_text(target), "new\n");
}

TEST_F(ShellOutputFile, HardLinksAreRewrittenInPlaceAndKeepSharingTheText) {
  const fs::path a = dir_ / "a.txt", b = dir_ / "b.txt";
  ASSERT_TRUE(write_file_atomically(a.string(), "old text\n"));
  fs::create_hard_link(a, b);
  EXPECT_TRUE(write_file_atomically(b.string(), "new\n"));
  EXPECT_EQ(read_text(a), "new\n");
  EXPECT_EQ(fs::hard_link_count(a), 2u);
}

TEST_F(ShellOutputFile, ADirectoryIsRefusedAndADeviceIsWrittenThrough) {
  const diag::Status e = write_file_atomically(dir_.string(), "text");
  ASSERT_FALSE(e);
  EXPECT_EQ(e.error().id, diag::DiagId::FileUnavailable);
  EXPECT_EQ(e.error().message, "cannot write '" + dir_.string() + "': it is a directory");
  EXPECT_TRUE(write_file_atomically("/dev/null", "text"));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST_F(ShellOutputFile, AMissingFolderIsAnErrorMessageNotAFile) {
  const diag::Status e = write_file_atomically((dir_ / "no" / "out.txt").string(), "text");
  ASSERT_FALSE(e);
  EXPECT_EQ(e.error().id, diag::DiagId::FileUnavailable);
  EXPECT_NE(e.error().message.find("cannot create a temporary file beside"), std::string::npos)
      << e.error().message;
  EXPECT_FALSE(fs::exists(dir_ / "no"));
}

}  // namespace
}  // namespace mdesc::shell
