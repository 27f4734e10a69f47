#pragma once

// SIGINT, SIGTERM (and SIGHUP) during a run: every temporary file is removed
// (geoskel/interrupt_cleanup.hpp); the outputs of the unfinished run were never put in place
// (geoskel/staged_writes.hpp), and a signal during their renames waits for the last one. Then
// the process dies of the signal as it would have without the handler, so callers see the
// usual 128 + N status.

namespace geoskel::cli {

/// Installs the handlers; call once, early in main.
void install_signal_cleanup();

}  // namespace geoskel::cli
