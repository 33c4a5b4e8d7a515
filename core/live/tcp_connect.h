// A TCP client connection to a receiver's feed (`track --connect`, `filter --connect`):
// the address check and one connection attempt that a stop request can interrupt.
#pragma once

#include <string>

namespace adsbtrack {

// Splits "HOST:PORT" (HOST may be "[v6]", PORT a number in [1, 65535]); throws UsageError
// when malformed.
void SplitHostPort(const std::string& address, std::string* host, std::string* port);

// A connected, non-blocking TCP socket to HOST:PORT (the first address getaddrinfo gives
// that accepts within 10 s), or -1 with the reason in *why. `stop_fd` (< 0: none) readable
// while connecting also gives -1, with *stopped set.
int ConnectTcp(const std::string& host, const std::string& port, int stop_fd, std::string* why,
               bool* stopped);

}  // namespace adsbtrack
