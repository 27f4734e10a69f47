// Tests for write_file_atomically: contents, replacement, and no file left behind on failure.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>

#include "geoskel/write.hpp"
#include "read/io_test_util.hpp"

namespace geoskel {
namespace {

using test::catch_error;

TEST(WriteFileAtomically, WritesAndReplaces) {
  const test::TempDir dir;
  const std::string path = dir.file("out.txt");
  std::string binary("a\0b\r\n", 5);
  write_file_atomically(path, binary);
  EXPECT_EQ(test::read_bytes(path), binary);
  write_file_atomically(path, "second");
  EXPECT_EQ(test::read_bytes(path), "second");
  write_file_atomically(path, "");
  EXPECT_EQ(test::read_bytes(path), "");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.txt"});
}

TEST(WriteFileAtomically, MissingDirectory) {
  const auto error = catch_error([] { write_file_atomically("/nonexistent/dir/x.swc", "data"); });
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kIo);
  EXPECT_EQ(error->path(), "/nonexistent/dir/x.swc");
  EXPECT_EQ(error->message(), "cannot write: No such file or directory");
}

TEST(WriteFileAtomically, RefusesADirectory) {
  const test::TempDir dir;
  const auto error = catch_error([&] { write_file_atomically(dir.path().string(), "data"); });
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kIo);
  EXPECT_EQ(error->message(), "is a directory");
}

TEST(WriteFileAtomically, UnwritableDirectoryLeavesNothing) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores directory permissions";
  const test::TempDir dir;
  const std::string sub = dir.file("locked");
  std::filesystem::create_directory(sub);
  ::chmod(sub.c_str(), 0500);
  const auto error = catch_error([&] { write_file_atomically(sub + "/x.swc", "data"); });
  ::chmod(sub.c_str(), 0700);
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kIo);
  EXPECT_TRUE(std::filesystem::is_empty(sub));
}

// The parent of the target is a file: the temporary file cannot be created, nothing appears.
TEST(WriteFileAtomically, ParentIsAFile) {
  const test::TempDir dir;
  test::write_bytes(dir.file("file"), "x");
  const auto error = catch_error([&] { write_file_atomically(dir.file("file") + "/x", "data"); });
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kIo);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"file"});
}

// A write that fails halfway (here: the file size limit, EFBIG) must remove the temporary file
// and leave the previous target untouched.
TEST(WriteFileAtomically, FailedWriteLeavesOldFileAndNoTemporary) {
  const test::TempDir dir;
  const std::string path = dir.file("out.swc");
  test::write_bytes(path, "old");
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &saved), 0);
  rlimit small = saved;
  small.rlim_cur = 4096;
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const auto error = catch_error([&] { write_file_atomically(path, std::string(100000, 'y')); });
  ::setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, old_handler);
  ASSERT_TRUE(error);
  EXPECT_EQ(error->kind(), ErrorKind::kIo);
  EXPECT_EQ(error->message(), "cannot write: File too large");
  EXPECT_EQ(test::read_bytes(path), "old");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.swc"});
}

}  // namespace
}  // namespace geoskel
