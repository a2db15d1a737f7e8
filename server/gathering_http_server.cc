#include "server/gathering_http_server.h"

#include <algorithm>
#include <arpa/inet.h>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <netinet/in.h>
#include <optional>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

namespace reachgraph::server {

namespace {

using Clock = std::chrono::steady_clock;

// httplib asks its task queue to run each accepted connection; here that
// only hands the socket to the reactor, so it runs on the accept thread.
class HandOverAtOnce : public httplib::TaskQueue {
 public:
  void enqueue(std::function<void()> task) override { task(); }
  void shutdown() override {}
};

std::string addressText(const sockaddr_storage& address, int* port) {
  char text[INET6_ADDRSTRLEN] = "";
  if (address.ss_family == AF_INET) {
    const auto& v4 = reinterpret_cast<const sockaddr_in&>(address);
    inet_ntop(AF_INET, &v4.sin_addr, text, sizeof text);
    *port = ntohs(v4.sin_port);
  } else if (address.ss_family == AF_INET6) {
    const auto& v6 = reinterpret_cast<const sockaddr_in6&>(address);
    inet_ntop(AF_INET6, &v6.sin6_addr, text, sizeof text);
    *port = ntohs(v6.sin6_port);
  }
  return text;
}

int remainingMs(Clock::time_point deadline, std::chrono::milliseconds step) {
  const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - Clock::now());
  return static_cast<int>(std::max<long long>(0, std::min(left, step).count()));
}

// A request the reactor gathered, read from memory; whatever httplib reads
// past it (a body the reactor could not size) and every write go to the
// socket, each wait bounded by the per-call timeout and by the deadline.
class GatheredStream : public httplib::Stream {
 public:
  GatheredStream(int fd, std::string bytes, std::chrono::milliseconds read_step,
                 std::chrono::milliseconds write_step, std::chrono::milliseconds whole)
      : fd_(fd),
        bytes_(std::move(bytes)),
        read_step_(read_step),
        write_step_(write_step),
        whole_(whole),
        read_deadline_(Clock::now() + whole) {}

  bool is_readable() const override {
    return offset_ < bytes_.size() || waitFor(POLLIN, read_deadline_, read_step_);
  }
  bool is_writable() const override { return waitFor(POLLOUT, writeDeadline(), write_step_); }

  ssize_t read(char* ptr, size_t size) override {
    if (offset_ < bytes_.size()) {
      const std::size_t n = std::min(size, bytes_.size() - offset_);
      std::memcpy(ptr, bytes_.data() + offset_, n);
      offset_ += n;
      return static_cast<ssize_t>(n);
    }
    if (!waitFor(POLLIN, read_deadline_, read_step_)) return -1;
    return recv(fd_, ptr, size, 0);
  }

  ssize_t write(const char* ptr, size_t size) override {
    if (!waitFor(POLLOUT, writeDeadline(), write_step_)) return -1;
    return send(fd_, ptr, size, MSG_NOSIGNAL);
  }

  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    sockaddr_storage address{};
    socklen_t length = sizeof address;
    port = 0;
    if (getpeername(fd_, reinterpret_cast<sockaddr*>(&address), &length) == 0)
      ip = addressText(address, &port);
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    sockaddr_storage address{};
    socklen_t length = sizeof address;
    port = 0;
    if (getsockname(fd_, reinterpret_cast<sockaddr*>(&address), &length) == 0)
      ip = addressText(address, &port);
  }
  socket_t socket() const override { return fd_; }

  /// What the client sent past this request: the start of its next one.
  std::string unread() && { return bytes_.substr(offset_); }

 private:
  // A slow reader of the answer is cut off too: the whole answer has the
  // same bound as the whole request, from its first byte.
  Clock::time_point writeDeadline() const {
    if (!write_deadline_) write_deadline_ = Clock::now() + whole_;
    return *write_deadline_;
  }
  bool waitFor(short events, Clock::time_point deadline, std::chrono::milliseconds step) const {
    while (true) {
      pollfd polled{fd_, events, 0};
      const int ready = poll(&polled, 1, remainingMs(deadline, step));
      if (ready > 0) return true;
      if (ready == 0 || errno != EINTR) return false;
    }
  }

  int fd_;
  std::string bytes_;
  std::size_t offset_ = 0;
  std::chrono::milliseconds read_step_, write_step_, whole_;
  Clock::time_point read_deadline_;
  mutable std::optional<Clock::time_point> write_deadline_;
};

}  // namespace

// A fixed number of threads with a bounded queue of whole requests: when
// both are full the reactor answers 503 instead of the backlog growing.
class GatheringHttpServer::Threads {
 public:
  Threads(int count, std::size_t capacity) : capacity_(capacity) {
    for (int i = 0; i < count; ++i) threads_.emplace_back([this] { run(); });
  }
  ~Threads() { stop(); }

  bool tryEnqueue(std::function<void()> task) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopped_ || tasks_.size() >= capacity_) return false;
    tasks_.push_back(std::move(task));
    ready_.notify_one();
    return true;
  }
  // Runs what is queued, then ends the threads.
  void stop() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stopped_ = true;
    }
    ready_.notify_all();
    for (auto& thread : threads_)
      if (thread.joinable()) thread.join();
  }

 private:
  void run() {
    while (true) {
      std::function<void()> task;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        ready_.wait(lock, [this] { return stopped_ || !tasks_.empty(); });
        if (tasks_.empty()) return;
        task = std::move(tasks_.front());
        tasks_.pop_front();
      }
      task();
    }
  }

  std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::function<void()>> tasks_;
  std::vector<std::thread> threads_;
  bool stopped_ = false;
};

GatheringHttpServer::GatheringHttpServer() {
  new_task_queue = [] { return new HandOverAtOnce; };
}

GatheringHttpServer::~GatheringHttpServer() {
  finish();
}

void GatheringHttpServer::start(int threads, ConnectionLimits limits,
                                ConnectionReactor::Refused refused) {
  limits_ = limits;
  threads_ = std::make_unique<Threads>(threads, static_cast<std::size_t>(threads) * 8);
  reactor_ = std::make_unique<ConnectionReactor>(
      limits,
      [this](GatheredRequest request) {
        return threads_->tryEnqueue([this, request = std::make_shared<GatheredRequest>(std::move(
                                               request))] { serve(std::move(*request)); });
      },
      std::move(refused));
}

void GatheringHttpServer::finish() {
  // The reactor first: a thread that finishes a request then hands its
  // connection back to a reactor that closes it.
  if (reactor_) reactor_->stop();
  if (threads_) threads_->stop();
}

void GatheringHttpServer::deepenBacklog(int backlog) {
  // Linux takes a second listen() on a listening socket as a new backlog.
  if (svr_sock_ != INVALID_SOCKET) ::listen(svr_sock_, backlog);
}

bool GatheringHttpServer::process_and_close_socket(socket_t sock) {
  if (reactor_) {
    reactor_->hold(sock);
  } else {
    ::shutdown(sock, SHUT_RDWR);
    ::close(sock);
  }
  return true;
}

void GatheringHttpServer::serve(GatheredRequest request) {
  const auto step = [](time_t seconds, time_t microseconds) {
    return std::chrono::milliseconds(seconds * 1000 + microseconds / 1000);
  };
  GatheredStream stream(request.fd, std::move(request.bytes),
                        step(read_timeout_sec_, read_timeout_usec_),
                        step(write_timeout_sec_, write_timeout_usec_), limits_.request_time);
  const bool last =
      request.last || static_cast<std::size_t>(request.served) + 1 >= keep_alive_max_count_;
  bool closed = false;
  const bool answered = process_request(stream, last, closed, nullptr);
  if (answered && !closed && !last) {
    reactor_->hold(request.fd, std::move(stream).unread(), request.served + 1);
  } else {
    ::shutdown(request.fd, SHUT_RDWR);
    ::close(request.fd);
  }
}

}  // namespace reachgraph::server
