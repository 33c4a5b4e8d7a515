#include "cli/stop_signals.h"

#include <signal.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace adsbtrack {

int BlockStopSignals(std::initializer_list<int> signals, bool block_xfsz) {
  sigset_t stop;
  sigemptyset(&stop);
  for (const int signal_number : signals) sigaddset(&stop, signal_number);
  sigset_t blocked = stop;
  if (block_xfsz) sigaddset(&blocked, SIGXFSZ);
  if (pthread_sigmask(SIG_BLOCK, &blocked, nullptr) != 0) {
    throw std::runtime_error("cannot block the stop signals");
  }
  const int fd = signalfd(-1, &stop, SFD_CLOEXEC | SFD_NONBLOCK);
  if (fd < 0) throw std::runtime_error(std::string("signalfd: ") + std::strerror(errno));
  return fd;
}

int StopSignal(int stop_fd) {
  signalfd_siginfo info{};
  if (read(stop_fd, &info, sizeof(info)) != static_cast<ssize_t>(sizeof(info))) return 0;
  return static_cast<int>(info.ssi_signo);
}

void UnblockSignals(std::initializer_list<int> signals) {
  sigset_t set;
  sigemptyset(&set);
  for (const int signal_number : signals) sigaddset(&set, signal_number);
  pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
}

}  // namespace adsbtrack
