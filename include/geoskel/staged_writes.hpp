#pragma once

// All-or-nothing writing of a run's several outputs (a skeleton, its labels, tubes, a page...).
//
// While a StagedWrites is open on a thread, every write_file_atomically on that thread (and so
// every writer of write.hpp, tubes.hpp, render.hpp and view.hpp) writes its temporary file
// beside the target and stops there: the target is not touched. commit() renames all of them
// into place once every output has been made; a StagedWrites destroyed without a commit (an
// output failed, an exception) removes the temporaries and leaves every file that was already
// at a target name as it was. An interrupting signal removes the temporaries too
// (interrupt_cleanup.hpp), and one that comes during commit() waits until the last rename, so
// that a run never leaves some outputs new and others old.
//
// Staging is per thread (batch mode runs one per worker); a write made on another thread
// while one is open is not staged. Opening one while another is open on the same thread stacks:
// the inner one collects the writes until it is committed or dropped.

#include <cstddef>
#include <string>
#include <vector>

namespace geoskel {

class StagedWrites {
 public:
  StagedWrites();
  ~StagedWrites();
  StagedWrites(const StagedWrites&) = delete;
  StagedWrites& operator=(const StagedWrites&) = delete;

  /// Renames every staged file into place, in the order written, and closes the staging (later
  /// writes on this thread go straight to their files again). First checks every target: one
  /// that is now a directory fails the commit before anything is renamed. Throws Error(kIo)
  /// naming the path; the temporaries not renamed are removed then. A rename of a file in its
  /// own directory fails only on an I/O error; should one fail after others succeeded, the
  /// message says how many outputs were already replaced.
  void commit();

  /// The target paths staged so far, in order.
  std::vector<std::string> targets() const;

  /// Used by write_file_atomically: takes over `temporary` (written and closed, registered for
  /// cleanup in `cleanup_slot`) as the new contents of `path`.
  void stage(const std::string& temporary, const std::string& path, int cleanup_slot);

  /// The innermost StagedWrites open on this thread, or null.
  static StagedWrites* open_on_this_thread() noexcept;

 private:
  struct Staged {
    std::string temporary;
    std::string path;
    int cleanup_slot = -1;
  };
  void discard() noexcept;
  void close() noexcept;

  std::vector<Staged> staged_;
  StagedWrites* enclosing_ = nullptr;
  bool open_ = true;
};

}  // namespace geoskel
