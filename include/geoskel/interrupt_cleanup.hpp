#pragma once

// Files to remove if the process is interrupted: the temporary files of write_file_atomically
// while they are written or staged (staged_writes.hpp), and whatever else a caller names. A
// signal handler calls remove_registered_files(), which is async-signal-safe, so that SIGINT
// or SIGTERM leaves no temporary file; with the staged outputs of a run renamed into place
// only at its commit, during which signals wait (defer_signal_while_committing), it leaves no
// partial set of outputs either.

#include <string>

namespace geoskel {

/// Registers `path` for removal; returns a slot for unregister_cleanup_file, or -1 when the
/// path is too long (4 KiB) or every slot (256) is taken: the file is then not covered.
/// Thread-safe.
int register_cleanup_file(const std::string& path) noexcept;

/// Forgets a slot of register_cleanup_file (the file stays); -1 is ignored. Thread-safe.
void unregister_cleanup_file(int slot) noexcept;

/// unlink()s every registered file. Async-signal-safe (no allocation, no locks): meant for a
/// signal handler, which then re-raises the signal with its default action.
void remove_registered_files() noexcept;

/// For a signal handler, before anything else: true when a commit of StagedWrites
/// (staged_writes.hpp) is renaming files on some thread. The signal is then kept, the handler
/// must return at once, and the last commit to end raises it again, so that the handler runs
/// once the outputs are all in place. False otherwise: the handler goes on (and from then on
/// no commit starts). Async-signal-safe.
bool defer_signal_while_committing(int signal_number) noexcept;

/// Bracket the renames of a commit. begin returns false, having done nothing, when an
/// interrupting signal has already been taken: the commit must not start. end raises a kept
/// signal when it ends the last commit under way.
bool begin_uninterruptible_commit() noexcept;
void end_uninterruptible_commit() noexcept;

}  // namespace geoskel
