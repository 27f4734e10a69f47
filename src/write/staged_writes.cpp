// The temporaries of a run's outputs, renamed into place together or removed together.
#include "geoskel/staged_writes.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "geoskel/error.hpp"
#include "geoskel/interrupt_cleanup.hpp"

namespace geoskel {
namespace {

thread_local StagedWrites* innermost = nullptr;

bool is_directory(const std::string& path) {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode);
}

// rename() of a local file is not interrupted, but on a network file system it may be.
int rename_retrying(const std::string& from, const std::string& to) {
  while (std::rename(from.c_str(), to.c_str()) != 0) {
    if (errno != EINTR) return errno;
  }
  return 0;
}

}  // namespace

StagedWrites::StagedWrites() : enclosing_(innermost) { innermost = this; }

StagedWrites::~StagedWrites() {
  discard();
  close();
}

StagedWrites* StagedWrites::open_on_this_thread() noexcept { return innermost; }

std::vector<std::string> StagedWrites::targets() const {
  std::vector<std::string> paths;
  for (const Staged& file : staged_) paths.push_back(file.path);
  return paths;
}

void StagedWrites::stage(const std::string& temporary, const std::string& path, int cleanup_slot) {
  // The same target written twice: the later contents win, as they would without staging.
  for (Staged& file : staged_) {
    if (file.path != path) continue;
    ::unlink(file.temporary.c_str());
    unregister_cleanup_file(file.cleanup_slot);
    file.temporary = temporary;
    file.cleanup_slot = cleanup_slot;
    return;
  }
  staged_.push_back({temporary, path, cleanup_slot});
}

void StagedWrites::discard() noexcept {
  for (const Staged& file : staged_) {
    ::unlink(file.temporary.c_str());
    unregister_cleanup_file(file.cleanup_slot);
  }
  staged_.clear();
}

void StagedWrites::close() noexcept {
  if (!open_) return;
  open_ = false;
  if (innermost == this) innermost = enclosing_;
}

void StagedWrites::commit() {
  close();
  // What can be checked is checked before the first rename, so that a refusal touches nothing.
  for (const Staged& file : staged_) {
    if (is_directory(file.path)) {
      const std::string path = file.path;
      discard();
      throw Error(ErrorKind::kIo, "is a directory", path);
    }
  }
  if (!begin_uninterruptible_commit()) {
    discard();
    throw Error(ErrorKind::kIo, "interrupted before the outputs were put in place");
  }
  for (std::size_t i = 0; i < staged_.size(); ++i) {
    const int error = rename_retrying(staged_[i].temporary, staged_[i].path);
    if (error == 0) {
      unregister_cleanup_file(staged_[i].cleanup_slot);
      continue;
    }
    const std::string path = staged_[i].path;
    const std::size_t replaced = i;
    staged_.erase(staged_.begin(), staged_.begin() + static_cast<std::ptrdiff_t>(i));
    discard();
    end_uninterruptible_commit();
    std::string message = std::string("cannot write: ") + std::strerror(error);
    if (replaced > 0) message += " (" + std::to_string(replaced) + " other outputs were written)";
    throw Error(ErrorKind::kIo, message, path);
  }
  staged_.clear();
  end_uninterruptible_commit();
}

}  // namespace geoskel
