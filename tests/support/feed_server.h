// A receiver's TCP feed for the tests of `--connect` and the live loop: serves payloads[i] to
// the i-th connection on 127.0.0.1 (an ephemeral port), in chunks of chunk_bytes with
// pause_ms between them, then closes it; with hold_last, the last connection stays open
// (after its payload) until Release() or the server's destruction; with refuse_when_served,
// the receiver goes once the last one is closed: further connections are refused.
#pragma once

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace adsbtrack::testing {

class FeedServer {
 public:
  struct Options {
    bool hold_last = false;
    std::size_t chunk_bytes = 65536;
    int pause_ms = 0;
    bool refuse_when_served = false;
  };

  FeedServer(std::vector<std::string> payloads, Options options)
      : payloads_(std::move(payloads)), options_(options) {
    listen_fd_ = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    address.sin_port = 0;
    EXPECT_EQ(bind(listen_fd_, reinterpret_cast<sockaddr*>(&address), sizeof(address)), 0);
    EXPECT_EQ(listen(listen_fd_, 4), 0);
    socklen_t length = sizeof(address);
    getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&address), &length);
    port_ = ntohs(address.sin_port);
    thread_ = std::thread([this] { Serve(); });
  }
  explicit FeedServer(std::vector<std::string> payloads)
      : FeedServer(std::move(payloads), Options()) {}
  ~FeedServer() {
    Release();
    shutdown(listen_fd_, SHUT_RDWR);  // an accept still waiting returns
    thread_.join();
    close(listen_fd_);
  }
  FeedServer(const FeedServer&) = delete;
  FeedServer& operator=(const FeedServer&) = delete;

  std::string address() const { return "127.0.0.1:" + std::to_string(port_); }
  void Release() { released_ = true; }
  // Every payload has been sent (the last one held open, with hold_last).
  bool sent_all() const { return sent_all_; }

 private:
  void Serve() {
    for (std::size_t i = 0; i < payloads_.size(); ++i) {
      const int fd = accept(listen_fd_, nullptr, nullptr);
      if (fd < 0) return;
      const std::string& data = payloads_[i];
      std::size_t sent = 0;
      while (sent < data.size() && !released_) {
        const ssize_t n = send(fd, data.data() + sent,
                               std::min(options_.chunk_bytes, data.size() - sent), MSG_NOSIGNAL);
        if (n <= 0) break;
        sent += static_cast<std::size_t>(n);
        if (options_.pause_ms > 0) {
          std::this_thread::sleep_for(std::chrono::milliseconds(options_.pause_ms));
        }
      }
      if (i + 1 == payloads_.size()) sent_all_ = true;
      if (options_.hold_last && i + 1 == payloads_.size()) {
        while (!released_) std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
      close(fd);
    }
    // Out of the listening state (the destructor closes the descriptor): a SYN gets a reset.
    if (options_.refuse_when_served) shutdown(listen_fd_, SHUT_RDWR);
  }

  std::vector<std::string> payloads_;
  Options options_;
  int listen_fd_ = -1;
  int port_ = 0;
  std::atomic<bool> released_{false};
  std::atomic<bool> sent_all_{false};
  std::thread thread_;
};

}  // namespace adsbtrack::testing
