// A fixed table of paths, so that a signal handler can walk it without allocating or locking:
// a slot is claimed (kFree -> kFilling), its path copied, then published (kReady); the handler
// only touches kReady slots.
#include "geoskel/interrupt_cleanup.hpp"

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

static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free atomics");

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

}  // namespace geoskel
