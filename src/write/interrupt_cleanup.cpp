// A fixed table of paths, so that a signal handler can walk it without allocating or locking:
// a slot is claimed (kFree -> kFilling), its path copied, then published (kReady); the handler
// only touches kReady slots.
//
// A signal during a commit's renames is kept and raised again when the last commit ends. The
// handler marks the signal taken and then looks for commits; a commit counts itself and then
// looks for a taken signal: with sequentially consistent atomics at least one of the two sees
// the other, so a commit either renames everything before the handler removes files, or none.
#include "geoskel/interrupt_cleanup.hpp"

#include <signal.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstring>

namespace geoskel {
namespace {

constexpr std::size_t kSlots = 256;
constexpr std::size_t kMaxPath = 4096;

enum SlotState : int { kFree, kFilling, kReady };

struct Slot {
  std::atomic<int> state{kFree};
  char path[kMaxPath];
};

std::array<Slot, kSlots> slots;

std::atomic<int> commits_under_way{0};
std::atomic<int> kept_signal{0};
std::atomic<bool> signal_taken{false};

static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free atomics");
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs lock-free atomics");

}  // namespace

int register_cleanup_file(const std::string& path) noexcept {
  if (path.empty() || path.size() >= kMaxPath) return -1;
  for (std::size_t i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (!slots[i].state.compare_exchange_strong(expected, kFilling)) continue;
    std::memcpy(slots[i].path, path.c_str(), path.size() + 1);
    slots[i].state.store(kReady, std::memory_order_release);
    return static_cast<int>(i);
  }
  return -1;
}

void unregister_cleanup_file(int slot) noexcept {
  if (slot < 0 || static_cast<std::size_t>(slot) >= kSlots) return;
  slots[static_cast<std::size_t>(slot)].state.store(kFree, std::memory_order_release);
}

void remove_registered_files() noexcept {
  for (Slot& slot : slots) {
    if (slot.state.load(std::memory_order_acquire) == kReady) ::unlink(slot.path);
  }
}

bool defer_signal_while_committing(int signal_number) noexcept {
  signal_taken.store(true);
  if (commits_under_way.load() == 0) return false;
  int none = 0;
  kept_signal.compare_exchange_strong(none, signal_number);
  // The last commit may have ended between the look and the keeping, without seeing the signal:
  // then it is this handler's to act on now.
  return commits_under_way.load() != 0;
}

bool begin_uninterruptible_commit() noexcept {
  commits_under_way.fetch_add(1);
  if (!signal_taken.load()) return true;
  end_uninterruptible_commit();
  return false;
}

void end_uninterruptible_commit() noexcept {
  if (commits_under_way.fetch_sub(1) != 1) return;
  const int kept = kept_signal.exchange(0);
  if (kept != 0) ::raise(kept);
}

}  // namespace geoskel
