#include "core/io/temporary_files.h"

#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <string>

namespace adsbtrack {
namespace {

constexpr size_t kMaxPath = PATH_MAX;

// A slot is free (0), being written (1) or holding a path the handler may unlink (2).
// Every member initialised: the constructor is constexpr, so the 1 MB of slots is constant-
// initialised (zero pages of .bss, touched only when a slot is used) instead of being
// cleared at the first registration (~256 page faults at every start of `filter`).
struct Slot {
  std::atomic<int> state{0};
  char path[kMaxPath] = {};
};

std::array<Slot, kTemporarySlots>& Slots() {
  static std::array<Slot, kTemporarySlots> slots;
  return slots;
}

constexpr std::array<int, 10> kSignals = {SIGINT,  SIGTERM, SIGHUP,  SIGPIPE, SIGQUIT,
                                          SIGALRM, SIGUSR1, SIGUSR2, SIGXFSZ, SIGXCPU};

// write(2) of a NUL-terminated string (async-signal-safe).
void WriteStderr(const char* text) {
  size_t length = 0;
  while (text[length] != '\0') ++length;
  while (length > 0) {
    const ssize_t n = ::write(STDERR_FILENO, text, length);
    if (n <= 0) return;
    text += n;
    length -= static_cast<size_t>(n);
  }
}

const char* SignalName(int signal_number) {
  switch (signal_number) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    case SIGPIPE: return "SIGPIPE";
    case SIGQUIT: return "SIGQUIT";
    case SIGALRM: return "SIGALRM";
    case SIGUSR1: return "SIGUSR1";
    case SIGUSR2: return "SIGUSR2";
    case SIGXFSZ: return "SIGXFSZ (file size limit)";
    case SIGXCPU: return "SIGXCPU (CPU time limit)";
    default: return "a signal";
  }
}

extern "C" void RemoveTemporariesAndReraise(int signal_number) {
  for (Slot& slot : Slots()) {
    if (slot.state.load(std::memory_order_acquire) == 2) ::unlink(slot.path);
  }
  // SIGPIPE: standard error may be the closed pipe; the status says it anyway.
  if (signal_number != SIGPIPE) {
    WriteStderr("adsbtrack: terminated by ");
    WriteStderr(SignalName(signal_number));
    WriteStderr("; no partial output left\n");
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
      // A signal the caller ignores (nohup, SIGPIPE ignored by a parent) stays ignored, and
      // one it handles (an embedding program: Python's SIGINT, libFuzzer's SIGALRM
      // timer) keeps its handler: only default dispositions are replaced.
      if ((previous.sa_flags & SA_SIGINFO) != 0 || previous.sa_handler != SIG_DFL) continue;
      action.sa_handler = RemoveTemporariesAndReraise;
      sigemptyset(&action.sa_mask);
      action.sa_flags = 0;
      ::sigaction(signal_number, &action, nullptr);
    }
  });
}

}  // namespace

void InstallTerminationHandlers() { InstallHandlersOnce(); }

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

int OpenAnonymousTemporary(const std::string& stem, const std::string& what) {
  static std::atomic<int> counter{0};
  const char* dir = std::getenv("TMPDIR");
  const std::string base = dir != nullptr && *dir != '\0' ? dir : "/tmp";
  const std::string path = base + "/adsbtrack-" + stem + "." + std::to_string(::getpid()) + "." +
                           std::to_string(counter.fetch_add(1));
  const int slot = RegisterTemporaryFile(path);
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  const int open_errno = errno;
  if (fd >= 0) ::unlink(path.c_str());
  UnregisterTemporaryFile(slot);
  if (fd < 0) {
    throw std::runtime_error(what + ": cannot create " + path + ": " + std::strerror(open_errno));
  }
  return fd;
}

}  // namespace adsbtrack
