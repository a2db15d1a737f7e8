#pragma once

#include <chrono>
#include <cstddef>
#include <memory>
#include <string>

#include "server/server_caches.h"

namespace reachgraph::server {

class JobStore;
class WorkerPool;
class ServiceMetrics;

/// The HTTP limits and switches of the service (../docs/api-v1.md).
struct HttpOptions {
  std::string bind = "127.0.0.1";  ///< loopback unless told otherwise
  int port = 8080;                 ///< 0 picks a free port
  std::size_t max_body_bytes = 8 * 1024 * 1024;
  int http_threads = 8;
  int read_timeout_s = 5;
  int write_timeout_s = 5;
  int keep_alive_max = 100;
  int keep_alive_timeout_s = 5;
  /// From a connection (or a next request's first byte) to the end of the
  /// header, and to the end of the body; a client slower is answered 408.
  int header_timeout_s = 10;
  int request_timeout_s = 60;
  /// Connections held at once while their requests arrive; more get 503.
  int max_connections = 512;
  std::string api_key;  ///< empty: no authentication
  int retry_after_s = 2;
  /// How long Graphviz's dot may take over one SVG before it is killed (503).
  std::chrono::milliseconds svg_time_limit{10000};
};

/// cpp-httplib behind our routes, with the hardening Debian's 0.11.4 needs.
/// httplib stays inside this one translation unit (its resolv.h breaks Eigen).
class HttpService {
 public:
  /// `caches`: the caches whose sizes and hits /metrics reports
  /// (the ones the workers plan with).
  HttpService(JobStore& store, WorkerPool& pool, ServiceMetrics& metrics, HttpOptions options,
              const ServerCaches& caches = ServerCaches::process());
  ~HttpService();

  /// Binds; returns the port (the free one for port 0). Throws std::runtime_error.
  int bind();
  /// Serves until stop(); call after bind().
  void serve();
  /// Starts answering 503 to new work (graceful shutdown), then stops listening.
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace reachgraph::server
