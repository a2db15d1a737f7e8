#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace reachgraph::server {

/// How long and how much a client may take to send one request.
struct ConnectionLimits {
  std::size_t max_connections = 512;       ///< held at once; more are answered 503 and closed
  std::size_t max_head_bytes = 72 * 1024;  ///< request line and header fields
  std::size_t max_body_bytes = 8 * 1024 * 1024;
  std::chrono::milliseconds head_time{10000};     ///< first byte to the end of the header
  std::chrono::milliseconds request_time{60000};  ///< first byte to the end of the body
  std::chrono::milliseconds idle_time{5000};      ///< keep-alive wait for a next request
};

/// A connection whose next request has arrived whole: its head and, by its
/// Content-Length, its body are in `bytes` (with whatever the client sent
/// after it). A head the reactor cannot size (no or a doubtful length, a
/// body over the limit) is handed on as it is, for the HTTP layer to refuse.
struct GatheredRequest {
  int fd = -1;
  std::string bytes;
  int served = 0;  ///< requests already answered on this connection
  /// The head leaves the end of the request in doubt (a Transfer-Encoding,
  /// a Content-Length repeated or not plain digits): answered, then closed,
  /// never read on as if the next request began where this one seemed to end.
  bool last = false;
};

/// One thread that holds every connection while its client is sending, so
/// that an HTTP thread only ever serves a request that is all there. A client
/// that trickles its header or body, or opens connections and sends nothing,
/// costs a slot here and is cut off at its deadline, not a thread.
class ConnectionReactor {
 public:
  /// Takes a gathered request; false when no thread can take it (the
  /// reactor then answers 503 and closes).
  using Ready = std::function<bool(GatheredRequest)>;
  /// Called with a short reason each time the reactor refuses a connection.
  using Refused = std::function<void(const char* reason)>;

  ConnectionReactor(ConnectionLimits limits, Ready ready, Refused refused);
  ~ConnectionReactor();
  ConnectionReactor(const ConnectionReactor&) = delete;
  ConnectionReactor& operator=(const ConnectionReactor&) = delete;

  /// Holds `fd` until its next request is whole. `leftover` is what the
  /// client already sent past its last request (pipelining). Thread-safe;
  /// after stop() the connection is closed at once.
  void hold(int fd, std::string leftover = {}, int served = 0);
  /// Closes every held connection and ends the thread.
  void stop();
  /// Connections held now.
  std::size_t held() const { return held_.load(); }

 private:
  struct Connection;
  void run();
  void wake();

  ConnectionLimits limits_;
  Ready ready_;
  Refused refused_;
  int wake_fds_[2] = {-1, -1};
  std::mutex mutex_;  // guards incoming_ and stopped_
  std::vector<GatheredRequest> incoming_;
  bool stopped_ = false;
  std::atomic<std::size_t> held_{0};
  std::thread thread_;
};

}  // namespace reachgraph::server
