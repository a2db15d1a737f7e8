#pragma once

// Include last, and only where httplib is already wanted: httplib.h brings
// <resolv.h>, whose macros break Eigen headers.
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "server/connection_reactor.h"

#include <httplib.h>

namespace reachgraph::server {

/// httplib's server with its reading taken over: a ConnectionReactor holds
/// each connection until its request is whole, and only then does one of a
/// fixed number of threads route and answer it. In httplib 0.11.4 a thread
/// waits on its connection from the first byte to the last (a read timeout
/// per recv, none for the whole), so a client that trickles its header, or
/// keeps idle connections, could take every thread; here it takes a slot in
/// the reactor until its deadline.
class GatheringHttpServer : public httplib::Server {
 public:
  GatheringHttpServer();
  ~GatheringHttpServer() override;

  /// Before listening: the threads and the limits of a client.
  void start(int threads, ConnectionLimits limits, ConnectionReactor::Refused refused);
  /// After listen returns: closes held connections, finishes the requests
  /// being served, ends the threads.
  void finish();
  /// After bind: a listen backlog for bursts of connections. httplib 0.11.4
  /// listens with a backlog of 5; past it the kernel drops SYNs, and each
  /// dropped client waits a second to try again.
  void deepenBacklog(int backlog);
  /// Connections waiting for a request to arrive.
  std::size_t heldConnections() const { return reactor_ ? reactor_->held() : 0; }

 private:
  class Threads;
  bool process_and_close_socket(socket_t sock) override;
  void serve(GatheredRequest request);

  ConnectionLimits limits_;
  std::unique_ptr<Threads> threads_;
  std::unique_ptr<ConnectionReactor> reactor_;
};

}  // namespace reachgraph::server
