// Writes a file through a temporary file beside it and a rename, so that readers of `path` see
// either the old contents or the new ones, never a partial file. Under StagedWrites the rename
// is left to its commit.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "geoskel/error.hpp"
#include "geoskel/interrupt_cleanup.hpp"
#include "geoskel/staged_writes.hpp"
#include "geoskel/write.hpp"

namespace geoskel {
namespace {

[[noreturn]] void fail_write(int error, const std::string& path) {
  throw Error(ErrorKind::kIo, std::string("cannot write: ") + std::strerror(error), path);
}

// Unique within the process (the counter) and across processes (the pid); the temporary file
// sits in the target's directory, so that the rename stays on one file system.
std::string temporary_path(const std::string& path) {
  static std::atomic<unsigned long> counter{0};
  return path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
}

// Writes everything, resuming after partial writes and signals; returns 0 or an errno value.
int write_all(int fd, const std::string& contents) {
  const char* data = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t written = ::write(fd, data, left);
    if (written < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    data += written;
    left -= static_cast<std::size_t>(written);
  }
  return 0;
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& contents) {
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode))
    throw Error(ErrorKind::kIo, "is a directory", path);

  const std::string temporary = temporary_path(path);
  // Registered before it exists, so that an interrupting signal's handler removes it
  // (interrupt_cleanup.hpp); unlinking a name not yet created is harmless.
  const int cleanup_slot = register_cleanup_file(temporary);
  // O_EXCL: never write through a file (or a planted link) that already has this name.
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) {
    unregister_cleanup_file(cleanup_slot);
    fail_write(errno, path);
  }
  int error = write_all(fd, contents);
  // close() reports deferred write errors (NFS, quotas), so its result counts too.
  if (::close(fd) != 0 && error == 0) error = errno;
  // Staged (staged_writes.hpp): the rename waits for the commit of the run's every output.
  if (StagedWrites* staging = StagedWrites::open_on_this_thread(); staging && error == 0) {
    try {
      staging->stage(temporary, path, cleanup_slot);
    } catch (...) {
      ::unlink(temporary.c_str());
      unregister_cleanup_file(cleanup_slot);
      throw;
    }
    return;
  }
  if (error == 0 && std::rename(temporary.c_str(), path.c_str()) != 0) error = errno;
  if (error != 0) ::unlink(temporary.c_str());
  unregister_cleanup_file(cleanup_slot);
  if (error != 0) fail_write(error, path);
}

}  // namespace geoskel
