#include "core/live/tcp_connect.h"

#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/util/errors.h"

namespace adsbtrack {
namespace {

// The port of HOST:PORT as a number in [1, 65535], or -1.
int ParsePort(const std::string& port) {
  if (port.empty() || port.size() > 5) return -1;
  int value = 0;
  for (const char c : port) {
    if (c < '0' || c > '9') return -1;
    value = value * 10 + (c - '0');
  }
  return value >= 1 && value <= 65535 ? value : -1;
}

}  // namespace

int ConnectTcp(const std::string& host, const std::string& port, int stop_fd, std::string* why,
               bool* stopped) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const int status = getaddrinfo(host.c_str(), port.c_str(), &hints, &found);
  if (status != 0) {
    *why = gai_strerror(status);
    return -1;
  }
  int fd = -1;
  for (addrinfo* a = found; a != nullptr && fd < 0; a = a->ai_next) {
    fd = socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC | SOCK_NONBLOCK, a->ai_protocol);
    if (fd < 0) {
      *why = std::strerror(errno);
      continue;
    }
    if (connect(fd, a->ai_addr, a->ai_addrlen) == 0) break;
    if (errno == EINPROGRESS) {
      pollfd p[2] = {{fd, POLLOUT, 0}, {stop_fd, POLLIN, 0}};
      const int ready = poll(p, stop_fd >= 0 ? 2 : 1, 10000);
      if (ready > 0 && (p[1].revents & POLLIN)) {
        *stopped = true;
        close(fd);
        fd = -1;
        break;
      }
      int error = ETIMEDOUT;
      socklen_t length = sizeof(error);
      if (ready > 0) getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &length);
      if (error == 0) break;
      *why = std::strerror(error);
    } else {
      *why = std::strerror(errno);
    }
    close(fd);
    fd = -1;
  }
  freeaddrinfo(found);
  return fd;
}

void SplitHostPort(const std::string& address, std::string* host, std::string* port) {
  const std::size_t colon = address.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == address.size()) {
    throw UsageError("--connect must be HOST:PORT (got '" + address + "')");
  }
  *host = address.substr(0, colon);
  *port = address.substr(colon + 1);
  if (host->size() >= 2 && host->front() == '[' && host->back() == ']') {
    *host = host->substr(1, host->size() - 2);
  }
  if (ParsePort(*port) < 0) {
    throw UsageError("--connect: the port must be a number from 1 to 65535 (got '" + *port +
                     "')");
  }
}

}  // namespace adsbtrack
