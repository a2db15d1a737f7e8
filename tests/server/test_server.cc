#include "tests/server/test_server.h"

#include <arpa/inet.h>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <netinet/in.h>
#include <stdexcept>
#include <sys/socket.h>
#include <unistd.h>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

namespace reachgraph::server {

namespace {

// A TCP connection to the loopback port; the test fails when there is none.
int connectTo(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  REQUIRE(fd >= 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool connected = connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0;
  if (!connected) close(fd);
  REQUIRE(connected);
  return fd;
}

}  // namespace

TemporaryDirectory::TemporaryDirectory() {
  std::string pattern =
      (std::filesystem::temp_directory_path() / "reachgraph-test-XXXXXX").string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  if (!mkdtemp(name.data())) throw std::runtime_error("cannot make a directory like " + pattern);
  path_ = name.data();
}

TemporaryDirectory::~TemporaryDirectory() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

TestServer::TestServer(HttpOptions options, JobRunner runner, int workers, std::size_t capacity,
                       const std::string& db, WorkerOptions worker_options)
    : store_(openJobStore(db.empty() ? directory_.path() + "/jobs.db" : db)),
      pool_(*store_, std::move(runner), workers, capacity, std::move(worker_options)),
      service_(*store_, pool_, metrics_, [&] {
        options.port = 0;
        return options;
      }()) {
  port_ = service_.bind();
  thread_ = std::thread([this] { service_.serve(); });
}

TestServer::~TestServer() {
  service_.stop();
  thread_.join();
  pool_.shutdown(0.0);
}

Reply TestServer::exchange(const std::string& bytes, double seconds) const {
  Reply reply;
  const int fd = connectTo(port_);
  timeval timeout{static_cast<long>(seconds),
                  static_cast<long>((seconds - static_cast<long>(seconds)) * 1e6)};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &timeout, sizeof timeout);
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = ::send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) break;  // the server may refuse before reading it all
    sent += static_cast<std::size_t>(n);
  }
  std::string raw;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  char buffer[65536];
  while (std::chrono::steady_clock::now() < deadline) {
    const ssize_t n = recv(fd, buffer, sizeof buffer, 0);
    if (n <= 0) break;
    raw.append(buffer, static_cast<std::size_t>(n));
    const auto end_of_head = raw.find("\r\n\r\n");
    if (end_of_head == std::string::npos) continue;
    const auto length_at = raw.find("Content-Length: ");
    if (length_at != std::string::npos && length_at < end_of_head &&
        raw.size() >= end_of_head + 4 + std::stoul(raw.substr(length_at + 16))) {
      break;
    }
  }
  close(fd);
  if (raw.compare(0, 9, "HTTP/1.1 ") == 0) reply.status = std::stoi(raw.substr(9, 3));
  const auto end_of_head = raw.find("\r\n\r\n");
  reply.head = raw.substr(0, end_of_head);
  if (end_of_head != std::string::npos) reply.body = raw.substr(end_of_head + 4);
  return reply;
}

Reply TestServer::request(const std::string& method, const std::string& target,
                          const std::string& headers, const std::string& body,
                          double seconds) const {
  std::string bytes =
      method + " " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n" + headers;
  if (method == "POST" || !body.empty())
    bytes += "Content-Length: " + std::to_string(body.size()) + "\r\n";
  return exchange(bytes + "\r\n" + body, seconds);
}

OpenConnection::OpenConnection(int port) : fd_(connectTo(port)) {}

OpenConnection::~OpenConnection() {
  close(fd_);
}

void OpenConnection::send(const std::string& bytes) const {
  ::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL);
}

std::string OpenConnection::receive(double seconds, const std::string& until) const {
  std::string raw;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  char buffer[65536];
  while (std::chrono::steady_clock::now() < deadline &&
         (until.empty() || raw.find(until) == std::string::npos)) {
    timeval step{0, 100000};
    setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &step, sizeof step);
    const ssize_t n = recv(fd_, buffer, sizeof buffer, 0);
    if (n == 0) break;
    if (n > 0) raw.append(buffer, static_cast<std::size_t>(n));
  }
  return raw;
}

}  // namespace reachgraph::server
