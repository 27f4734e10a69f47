// StagedWrites: a run's outputs replace the files of the same names together at commit, or not
// at all; the temporaries never outlive a failure or an interrupting signal.
#include "geoskel/staged_writes.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "geoskel/error.hpp"
#include "geoskel/interrupt_cleanup.hpp"
#include "geoskel/write.hpp"
#include "read/io_test_util.hpp"

namespace geoskel {
namespace {

using test::read_bytes;
using test::TempDir;
using test::write_bytes;

/// Two old files, a and b, and no c.
void write_old_files(const TempDir& dir) {
  write_bytes(dir.file("a.txt"), "old a");
  write_bytes(dir.file("b.txt"), "old b");
}

void stage_new_files(const TempDir& dir) {
  write_file_atomically(dir.file("a.txt"), "new a");
  write_file_atomically(dir.file("b.txt"), "new b");
  write_file_atomically(dir.file("c.txt"), "new c");
}

std::size_t temporaries(const TempDir& dir) {
  std::size_t count = 0;
  for (const std::string& name : dir.entries())
    count += name.find(".tmp.") != std::string::npos ? 1 : 0;
  return count;
}

TEST(StagedWrites, NothingIsReplacedBeforeTheCommitAndEverythingAfter) {
  TempDir dir;
  write_old_files(dir);
  StagedWrites staged;
  stage_new_files(dir);
  EXPECT_EQ(read_bytes(dir.file("a.txt")), "old a");
  EXPECT_EQ(read_bytes(dir.file("b.txt")), "old b");
  EXPECT_FALSE(std::filesystem::exists(dir.file("c.txt")));
  EXPECT_EQ(temporaries(dir), 3u);
  EXPECT_EQ(staged.targets().size(), 3u);
  staged.commit();
  EXPECT_EQ(read_bytes(dir.file("a.txt")), "new a");
  EXPECT_EQ(read_bytes(dir.file("b.txt")), "new b");
  EXPECT_EQ(read_bytes(dir.file("c.txt")), "new c");
  EXPECT_EQ(temporaries(dir), 0u);
  // Closed by the commit: a later write goes straight to its file.
  EXPECT_EQ(StagedWrites::open_on_this_thread(), nullptr);
  write_file_atomically(dir.file("a.txt"), "later a");
  EXPECT_EQ(read_bytes(dir.file("a.txt")), "later a");
}

TEST(StagedWrites, DroppedStagingKeepsTheOldFilesAndRemovesTheTemporaries) {
  TempDir dir;
  write_old_files(dir);
  {
    StagedWrites staged;
    stage_new_files(dir);
  }  // a failed run: no commit
  EXPECT_EQ(read_bytes(dir.file("a.txt")), "old a");
  EXPECT_EQ(read_bytes(dir.file("b.txt")), "old b");
  EXPECT_FALSE(std::filesystem::exists(dir.file("c.txt")));
  EXPECT_EQ(temporaries(dir), 0u);
}

TEST(StagedWrites, ATargetThatBecameADirectoryFailsTheCommitBeforeAnyRename) {
  TempDir dir;
  write_old_files(dir);
  StagedWrites staged;
  stage_new_files(dir);
  std::filesystem::create_directory(dir.file("c.txt"));
  try {
    staged.commit();
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kIo);
    EXPECT_EQ(e.path(), dir.file("c.txt"));
  }
  EXPECT_EQ(read_bytes(dir.file("a.txt")), "old a");
  EXPECT_EQ(read_bytes(dir.file("b.txt")), "old b");
  EXPECT_EQ(temporaries(dir), 0u);
}

TEST(StagedWrites, TheSameTargetTwiceKeepsTheLaterContents) {
  TempDir dir;
  StagedWrites staged;
  write_file_atomically(dir.file("a.txt"), "first");
  write_file_atomically(dir.file("a.txt"), "second");
  EXPECT_EQ(temporaries(dir), 1u);
  staged.commit();
  EXPECT_EQ(read_bytes(dir.file("a.txt")), "second");
  EXPECT_EQ(temporaries(dir), 0u);
}

TEST(StagedWrites, AnInnerStagingCollectsItsOwnWrites) {
  TempDir dir;
  StagedWrites outer;
  write_file_atomically(dir.file("a.txt"), "outer");
  {
    StagedWrites inner;
    EXPECT_EQ(StagedWrites::open_on_this_thread(), &inner);
    write_file_atomically(dir.file("b.txt"), "inner");
    inner.commit();
  }
  EXPECT_EQ(StagedWrites::open_on_this_thread(), &outer);
  EXPECT_EQ(read_bytes(dir.file("b.txt")), "inner");
  EXPECT_FALSE(std::filesystem::exists(dir.file("a.txt")));
  outer.commit();
  EXPECT_EQ(read_bytes(dir.file("a.txt")), "outer");
}

TEST(StagedWrites, OtherThreadsAreNotStaged) {
  TempDir dir;
  StagedWrites staged;
  std::thread([&] { write_file_atomically(dir.file("a.txt"), "direct"); }).join();
  EXPECT_EQ(read_bytes(dir.file("a.txt")), "direct");
  EXPECT_TRUE(staged.targets().empty());
}

// The signal tests run in a child process: a taken signal stops every later commit of the
// process, which must not leak into the other tests.

/// The command line's handler (cli/signal_cleanup.cpp), ending with a status to check instead
/// of dying of the signal.
void handler_that_exits(int signal_number) {
  if (defer_signal_while_committing(signal_number)) return;
  remove_registered_files();
  ::_exit(40 + signal_number % 20);
}

template <typename Child>
int status_of_child(Child child) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    struct sigaction action {};
    action.sa_handler = handler_that_exits;
    sigemptyset(&action.sa_mask);
    ::sigaction(SIGUSR1, &action, nullptr);
    child();
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(StagedWrites, ASignalWhileStagedRemovesTheTemporariesAndKeepsTheOldFiles) {
  TempDir dir;
  write_old_files(dir);
  const int status = status_of_child([&] {
    StagedWrites staged;
    stage_new_files(dir);
    ::raise(SIGUSR1);
    ::_exit(1);  // not reached: the handler ends the process
  });
  EXPECT_EQ(status, 40 + SIGUSR1 % 20);
  EXPECT_EQ(read_bytes(dir.file("a.txt")), "old a");
  EXPECT_EQ(read_bytes(dir.file("b.txt")), "old b");
  EXPECT_FALSE(std::filesystem::exists(dir.file("c.txt")));
  EXPECT_EQ(temporaries(dir), 0u);
}

TEST(StagedWrites, ASignalDuringTheRenamesWaitsForTheLastOne) {
  const int status = status_of_child([] {
    if (!begin_uninterruptible_commit()) ::_exit(2);
    ::raise(SIGUSR1);              // kept: the handler returns
    end_uninterruptible_commit();  // raises it again: the handler ends the process
    ::_exit(3);
  });
  EXPECT_EQ(status, 40 + SIGUSR1 % 20);
  // Once a signal is taken, no commit starts (the process is on its way out).
  const int refused = status_of_child([] {
    if (!begin_uninterruptible_commit()) ::_exit(2);
    ::raise(SIGUSR1);
    // Nested commit under way still: the signal stays kept.
    if (begin_uninterruptible_commit()) ::_exit(4);
    ::_exit(5);
  });
  EXPECT_EQ(refused, 5);
}

}  // namespace
}  // namespace geoskel
