#include "core/io/temporary_files.h"

#include <limits.h>
#include <signal.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstring>
#include <mutex>

namespace adsbtrack {
namespace {

constexpr size_t kMaxPath = PATH_MAX;

// A slot is free (0), being written (1) or holding a path the handler may unlink (2).
struct Slot {
  std::atomic<int> state{0};
  char path[kMaxPath];
};

std::array<Slot, kTemporarySlots>& Slots() {
  static std::array<Slot, kTemporarySlots> slots;
  return slots;
}

constexpr std::array<int, 4> kSignals = {SIGINT, SIGTERM, SIGHUP, SIGPIPE};

extern "C" void RemoveTemporariesAndReraise(int signal_number) {
  for (Slot& slot : Slots()) {
    if (slot.state.load(std::memory_order_acquire) == 2) ::unlink(slot.path);
  }
  ::signal(signal_number, SIG_DFL);
  ::raise(signal_number);
}

void InstallHandlersOnce() {
  static std::once_flag once;
  std::call_once(once, [] {
    (void)Slots();  // constructed before any handler can run
    for (int signal_number : kSignals) {
      struct sigaction action {};
      struct sigaction previous {};
      ::sigaction(signal_number, nullptr, &previous);
      // A signal the caller ignores (nohup, SIGPIPE ignored by a parent) stays ignored.
      if (previous.sa_handler == SIG_IGN) continue;
      action.sa_handler = RemoveTemporariesAndReraise;
      sigemptyset(&action.sa_mask);
      action.sa_flags = 0;
      ::sigaction(signal_number, &action, nullptr);
    }
  });
}

}  // namespace

int RegisterTemporaryFile(const std::string& path) {
  if (path.size() + 1 > kMaxPath) return -1;
  InstallHandlersOnce();
  for (int i = 0; i < kTemporarySlots; ++i) {
    Slot& slot = Slots()[static_cast<size_t>(i)];
    int expected = 0;
    if (slot.state.compare_exchange_strong(expected, 1, std::memory_order_acq_rel)) {
      std::memcpy(slot.path, path.c_str(), path.size() + 1);
      slot.state.store(2, std::memory_order_release);
      return i;
    }
  }
  return -1;
}

void UnregisterTemporaryFile(int slot) {
  if (slot < 0 || slot >= kTemporarySlots) return;
  Slots()[static_cast<size_t>(slot)].state.store(0, std::memory_order_release);
}

}  // namespace adsbtrack
