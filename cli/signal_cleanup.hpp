#pragma once

// SIGINT, SIGTERM (and SIGHUP) during a run: every temporary file and every output of the
// unfinished run is removed (geoskel/interrupt_cleanup.hpp), then the process dies of the
// signal as it would have without the handler, so callers see the usual 128 + N status.

namespace geoskel::cli {

/// Installs the handlers; call once, early in main.
void install_signal_cleanup();

}  // namespace geoskel::cli
