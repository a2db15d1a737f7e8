#pragma once

// A real HttpService in the test process: a temporary SQLite store (or
// the database given), a worker pool and the routes on a free loopback port, served on a thread
// until the fixture goes. Besides it, raw-socket exchanges with a bounded
// receive time, for tests about the bytes themselves (no httplib here: its
// <resolv.h> breaks Eigen headers; the route tests include it themselves).

#include <cstddef>
#include <memory>
#include <string>
#include <thread>

#include "server/http_service.h"
#include "server/job_store.h"
#include "server/plan_runner.h"
#include "server/service_metrics.h"
#include "server/worker_pool.h"

namespace reachgraph::server {

/// A fresh directory under the system's temporary one, removed with all it
/// holds when this goes.
class TemporaryDirectory {
 public:
  TemporaryDirectory();
  ~TemporaryDirectory();
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// An answer read off a raw connection: status 0 when none came.
struct Reply {
  int status = 0;
  std::string head;
  std::string body;
};

class TestServer {
 public:
  /// `options.port` is ignored: the server always takes a free port. Jobs
  /// are planned by `runner` (the service's own by default) on `workers`
  /// threads over a queue of `capacity`, in a SQLite file of its own or on
  /// `db` (a replica of others on the same database).
  explicit TestServer(HttpOptions options = {}, JobRunner runner = runPlanJob, int workers = 1,
                      std::size_t capacity = 16, const std::string& db = "",
                      WorkerOptions worker_options = {});
  /// Stops the service, then the workers (running jobs are cancelled).
  ~TestServer();
  TestServer(const TestServer&) = delete;
  TestServer& operator=(const TestServer&) = delete;

  int port() const { return port_; }
  JobStore& store() { return *store_; }
  WorkerPool& pool() { return pool_; }

  /// Sends the bytes as they are on a new connection and reads the answer,
  /// for at most `seconds`.
  Reply exchange(const std::string& bytes, double seconds = 10.0) const;
  /// One request with Connection: close (and Content-Length for a POST or
  /// a body); `headers` are whole lines, each ended by CRLF.
  Reply request(const std::string& method, const std::string& target,
                const std::string& headers = "", const std::string& body = "",
                double seconds = 10.0) const;
  bool healthy() const { return request("GET", "/healthz").status == 200; }

 private:
  TemporaryDirectory directory_;  // first in, last out: after the store closes
  std::unique_ptr<JobStore> store_;
  ServiceMetrics metrics_;
  WorkerPool pool_;
  HttpService service_;
  int port_ = 0;
  std::thread thread_;
};

/// One client connection kept open between sends; every receive is bounded.
class OpenConnection {
 public:
  explicit OpenConnection(int port);
  ~OpenConnection();
  OpenConnection(const OpenConnection&) = delete;
  OpenConnection& operator=(const OpenConnection&) = delete;

  void send(const std::string& bytes) const;
  /// What arrives within `seconds`, until the server closes or `until` is seen.
  std::string receive(double seconds, const std::string& until = "") const;

 private:
  int fd_;
};

}  // namespace reachgraph::server
