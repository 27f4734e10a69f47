#pragma once

// Files to remove if the process is interrupted: the temporary files of write_file_atomically
// while they are written, and whatever else a caller names (the outputs of a run that is not
// finished). A signal handler calls remove_registered_files(), which is async-signal-safe, so
// that SIGINT or SIGTERM leaves neither a temporary file nor a partial set of outputs.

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

}  // namespace geoskel
