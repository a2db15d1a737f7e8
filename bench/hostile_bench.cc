// /healthz latency of reachgraph-server (default limits: 8 HTTP threads)
// while hostile clients work on it: connections that send nothing,
// headers and bodies trickled a byte a second, idle kept-alive
// connections, bursts of bad framing and non-UTF-8 bytes, and meshes that
// hang the importer. Each attack runs alone for a few seconds while a
// prober asks /healthz every 20 ms on a fresh connection.
//   build/bench/hostile_bench [examples_dir] [seconds_per_attack]
#include <algorithm>
#include <arpa/inet.h>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <netinet/in.h>
#include <string>
#include <sys/socket.h>
#include <thread>
#include <unistd.h>
#include <vector>

#include "api/base64.h"
#include "server/http_service.h"
#include "server/plan_runner.h"
#include "server/service_metrics.h"
#include "server/sqlite_job_store.h"
#include "server/worker_pool.h"

#include "bench/bench_scenes.h"
#include <nlohmann/json.hpp>

using namespace reachgraph;
using Clock = std::chrono::steady_clock;

namespace {

int connectTo(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  timeval timeout{10, 0};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &timeout, sizeof timeout);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    close(fd);
    return -1;
  }
  return fd;
}

// Sends a whole request and reads until the server closes; the status, or 0.
int exchange(int port, const std::string& bytes) {
  const int fd = connectTo(port);
  if (fd < 0) return 0;
  send(fd, bytes.data(), bytes.size(), MSG_NOSIGNAL);
  std::string raw;
  char buffer[16384];
  ssize_t n;
  while ((n = recv(fd, buffer, sizeof buffer, 0)) > 0)
    raw.append(buffer, static_cast<std::size_t>(n));
  close(fd);
  return raw.compare(0, 9, "HTTP/1.1 ") == 0 ? std::atoi(raw.c_str() + 9) : 0;
}

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  return values[std::min(values.size() - 1, static_cast<std::size_t>(p * values.size()))];
}

struct Attack {
  const char* name;
  int clients;
  std::function<void(int port, const std::atomic<bool>& stop)> client;
};

// Holds a connection, sends `at_once`, then `slowly` a byte a second,
// reconnecting when cut off.
void trickle(int port, const std::atomic<bool>& stop, const std::string& at_once,
             const std::string& slowly) {
  while (!stop) {
    const int fd = connectTo(port);
    if (fd < 0) return;
    send(fd, at_once.data(), at_once.size(), MSG_NOSIGNAL);
    for (std::size_t i = 0; i < slowly.size() && !stop; ++i) {
      if (send(fd, &slowly[i], 1, MSG_NOSIGNAL) <= 0) break;
      for (int tick = 0; tick < 10 && !stop; ++tick)
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    close(fd);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string examples = argc > 1 ? argv[1] : "examples";
  const double seconds = argc > 2 ? std::atof(argv[2]) : 4.0;

  char db_template[] = "/tmp/reachgraph-hostile-XXXXXX";
  close(mkstemp(db_template));
  server::SqliteJobStore store(db_template);
  server::ServiceMetrics metrics;
  server::WorkerPool pool(store, server::runPlanJob, 2, 256);
  server::HttpOptions options;
  options.port = 0;
  server::HttpService service(store, pool, metrics, options);
  const int port = service.bind();
  std::thread listener([&] { service.serve(); });

  nlohmann::json hanging = nlohmann::json::parse(bench::readFile(examples + "/experiment1.json"));
  hanging["objects"][0]["shape"] = {
      {"type", "mesh"},
      {"format", "ply"},
      {"data_base64", api::encodeBase64("ply\nformat ascii 1.0\nelement vertex 3\n")}};
  const std::string hanging_body = hanging.dump();
  const std::string json_type = "Content-Type: application/json\r\n";

  const std::vector<Attack> attacks = {
      {"none", 0, nullptr},
      {"silent connections", 400,
       [](int port, const std::atomic<bool>& stop) {
         while (!stop) {
           const int fd = connectTo(port);
           if (fd < 0) return;
           char byte;
           recv(fd, &byte, 1, 0);  // until the server gives up on it (408) or 10 s
           close(fd);
         }
       }},
      {"header a byte a second", 200,
       [](int port, const std::atomic<bool>& stop) {
         trickle(
             port, stop, "",
             "GET /healthz HTTP/1.1\r\nHost: x\r\nX-Slow: " + std::string(100, 'a') + "\r\n\r\n");
       }},
      {"body a byte a second", 200,
       [&](int port, const std::atomic<bool>& stop) {
         const std::string head = "POST /v1/plans HTTP/1.1\r\nHost: x\r\n" + json_type +
                                  "Content-Length: 100000\r\n\r\n";
         trickle(port, stop, head, std::string(1000, ' '));
       }},
      {"idle kept-alive", 200,
       [](int port, const std::atomic<bool>& stop) {
         while (!stop) {
           const int fd = connectTo(port);
           if (fd < 0) return;
           const std::string get = "GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n";
           send(fd, get.data(), get.size(), MSG_NOSIGNAL);
           char buffer[4096];
           recv(fd, buffer, sizeof buffer, 0);
           for (int tick = 0; tick < 60 && !stop; ++tick)
             std::this_thread::sleep_for(std::chrono::milliseconds(100));
           close(fd);
         }
       }},
      {"bad framing and bytes", 8,
       [&](int port, const std::atomic<bool>& stop) {
         const std::vector<std::string> bad = {
             "GET /%FF HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n",
             "POST /v1/plans HTTP/1.1\r\nHost: x\r\n" + json_type +
                 "Content-Length: +5\r\n\r\n{}   ",
             "POST /v1/plans HTTP/1.1\r\nHost: x\r\n" + json_type +
                 "Transfer-Encoding: chunked\r\n\r\n0\r\n\r\n",
             "GET /v1/plans?limit=99999999999 HTTP/1.1\r\nHost: x\r\nX: \xFF\xFE\r\nConnection: "
             "close\r\n\r\n",
             "\x16\x03\x01\x02\x00\x01\x00\x01\xfc\x03\x03 not http at all\r\n\r\n"};
         for (std::size_t i = 0; !stop; ++i) exchange(port, bad[i % bad.size()]);
       }},
      {"meshes that hang the importer", 16,
       [&](int port, const std::atomic<bool>& stop) {
         const std::string request =
             "POST /v1/validate HTTP/1.1\r\nHost: x\r\n" + json_type +
             "Connection: close\r\nContent-Length: " + std::to_string(hanging_body.size()) +
             "\r\n\r\n" + hanging_body;
         while (!stop) exchange(port, request);
       }},
  };

  std::printf(
      "/healthz under attack: reachgraph-server, %d HTTP threads, %d s header / %d s request "
      "limits, %.0f s "
      "per attack\n",
      options.http_threads, options.header_timeout_s, options.request_timeout_s, seconds);
  std::printf("%-32s %8s %8s %10s %10s %10s %10s %8s\n", "attack", "clients", "probes", "median ms",
              "p95 ms", "p99 ms", "max ms", "failed");
  for (const Attack& attack : attacks) {
    std::atomic<bool> stop{false};
    std::vector<std::thread> clients;
    for (int i = 0; i < attack.clients; ++i)
      clients.emplace_back([&] { attack.client(port, stop); });
    std::this_thread::sleep_for(std::chrono::milliseconds(500));  // let the attack take hold
    std::vector<double> latencies;
    int failed = 0;
    const auto until = Clock::now() + std::chrono::duration<double>(seconds);
    while (Clock::now() < until) {
      const auto sent = Clock::now();
      if (exchange(port, "GET /healthz HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n") != 200)
        ++failed;
      latencies.push_back(1e3 * std::chrono::duration<double>(Clock::now() - sent).count());
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    stop = true;
    for (auto& client : clients) client.join();
    std::printf("%-32s %8d %8zu %10.2f %10.2f %10.2f %10.2f %8d\n", attack.name, attack.clients,
                latencies.size(), percentile(latencies, 0.5), percentile(latencies, 0.95),
                percentile(latencies, 0.99), *std::max_element(latencies.begin(), latencies.end()),
                failed);
    std::fflush(stdout);
  }
  service.stop();
  listener.join();
  pool.shutdown(1.0);
  for (const char* suffix : {"", "-wal", "-shm"})
    std::remove((std::string(db_template) + suffix).c_str());
  return 0;
}
