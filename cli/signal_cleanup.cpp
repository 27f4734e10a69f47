// The handler does only async-signal-safe things: unlink() the registered files, restore the
// default action and re-raise the signal. During the renames of a run's outputs it only keeps
// the signal, which the end of the renames raises again (interrupt_cleanup.hpp).
#include "signal_cleanup.hpp"

#include <signal.h>

#include "geoskel/interrupt_cleanup.hpp"

namespace geoskel::cli {
namespace {

void remove_files_and_die(int signal_number) {
  if (defer_signal_while_committing(signal_number)) return;
  remove_registered_files();
  ::signal(signal_number, SIG_DFL);
  ::raise(signal_number);
}

}  // namespace

void install_signal_cleanup() {
  struct sigaction action {};
  action.sa_handler = remove_files_and_die;
  sigemptyset(&action.sa_mask);
  for (const int signal_number : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction previous {};
    // A signal ignored on entry (nohup, a shell's background job) stays ignored.
    if (::sigaction(signal_number, nullptr, &previous) == 0 && previous.sa_handler == SIG_IGN)
      continue;
    sigaddset(&action.sa_mask, signal_number);
  }
  for (const int signal_number : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction previous {};
    if (::sigaction(signal_number, nullptr, &previous) == 0 && previous.sa_handler == SIG_IGN)
      continue;
    ::sigaction(signal_number, &action, nullptr);
  }
}

}  // namespace geoskel::cli
