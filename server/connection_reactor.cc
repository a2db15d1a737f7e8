#include "server/connection_reactor.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <fcntl.h>
#include <optional>
#include <poll.h>
#include <string_view>
#include <sys/socket.h>
#include <unistd.h>

#include "api/json_text.h"
#include "api/problem.h"

namespace reachgraph::server {

namespace {

using Clock = std::chrono::steady_clock;

// Every body being gathered at once, together: a thousand clients each
// sending a body of the largest size cannot take the server's memory.
constexpr std::size_t kMaxBufferedBytes = 256u * 1024 * 1024;

// Where the head ends: past its blank line, CRLF CRLF; npos while it is
// still coming.
std::size_t headEnd(const std::string& bytes) {
  const std::size_t crlf = bytes.find("\r\n\r\n");
  return crlf == std::string::npos ? crlf : crlf + 4;
}

// A line of the head ended by a bare LF: httplib would skip it and read on
// for a CRLF, past anything the reactor could bound.
bool bareLineFeed(const std::string& bytes, std::size_t head_end) {
  const std::size_t end = std::min(head_end, bytes.size());
  for (std::size_t i = bytes.find('\n'); i < end; i = bytes.find('\n', i + 1))
    if (i == 0 || bytes[i - 1] != '\r') return true;
  return false;
}

bool sameName(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

std::string_view trimmed(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r'))
    text.remove_suffix(1);
  return text;
}

struct HeadFacts {
  std::optional<std::size_t> body_length;  // nullopt: nothing to wait for
  bool too_large = false;                  // a plain length over the limit
  bool doubtful = false;                   // framing the HTTP layer refuses
  bool expects_continue = false;
};

// What the head says about its body. Only a length that is plain digits,
// the same each time it is given, and within the limit is waited for; any
// other framing is the HTTP layer's to refuse, at once.
HeadFacts readHead(std::string_view head, std::size_t max_body) {
  HeadFacts facts;
  std::optional<std::string_view> length;
  bool doubtful = false;
  std::size_t line_start = head.find('\n');
  while (line_start != std::string_view::npos && line_start + 1 < head.size()) {
    const std::size_t line_end = head.find('\n', line_start + 1);
    const std::string_view line = head.substr(line_start + 1, line_end - line_start - 1);
    line_start = line_end;
    const std::size_t colon = line.find(':');
    if (colon == std::string_view::npos) continue;
    const std::string_view name = line.substr(0, colon), value = trimmed(line.substr(colon + 1));
    if (sameName(name, "content-length")) {
      if (length && *length != value) doubtful = true;
      length = value;
    } else if (sameName(name, "transfer-encoding")) {
      doubtful = true;
    } else if (sameName(name, "expect")) {
      facts.expects_continue = sameName(value, "100-continue");
    }
  }
  facts.doubtful = doubtful;
  if (doubtful || !length) return facts;
  if (length->empty() || length->size() > 18) {
    facts.doubtful = true;
    return facts;
  }
  std::size_t value = 0;
  for (char c : *length) {
    if (c < '0' || c > '9') {
      facts.doubtful = true;
      return facts;
    }
    value = value * 10 + static_cast<std::size_t>(c - '0');
  }
  if (value <= max_body)
    facts.body_length = value;
  else
    facts.too_large = true;
  return facts;
}

// The reactor's own answers: a connection it gives up on is told why.
std::string problemResponse(int status, const char* phrase, const char* type,
                            const std::string& detail) {
  const std::string body = api::jsonText(api::problemDocument(type, phrase, status, detail));
  return "HTTP/1.1 " + std::to_string(status) + " " + phrase +
         "\r\nContent-Type: application/problem+json\r\nContent-Length: " +
         std::to_string(body.size()) + "\r\nConnection: close\r\n\r\n" + body;
}

void closeConnection(int fd) {
  shutdown(fd, SHUT_RDWR);
  close(fd);
}

// Closes after an answer: the write side first, then what the client had
// sent is read away, so that the close does not reset the connection and
// lose the answer on its way.
void closeAfterAnswer(int fd) {
  shutdown(fd, SHUT_WR);
  char sink[16384];
  for (int i = 0; i < 16 && recv(fd, sink, sizeof sink, MSG_DONTWAIT) > 0; ++i) {
  }
  close(fd);
}

}  // namespace

struct ConnectionReactor::Connection {
  int fd = -1;
  std::string bytes;
  int served = 0;
  Clock::time_point held_at;
  std::optional<Clock::time_point> first_byte_at;
  bool continue_sent = false;
  bool peer_closed = false;
};

ConnectionReactor::ConnectionReactor(ConnectionLimits limits, Ready ready, Refused refused)
    : limits_(limits), ready_(std::move(ready)), refused_(std::move(refused)) {
  if (pipe2(wake_fds_, O_NONBLOCK | O_CLOEXEC) != 0)
    throw std::runtime_error("cannot create the reactor's pipe");
  thread_ = std::thread([this] { run(); });
}

ConnectionReactor::~ConnectionReactor() {
  stop();
  close(wake_fds_[0]);
  close(wake_fds_[1]);
}

void ConnectionReactor::hold(int fd, std::string leftover, int served) {
  fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!stopped_) {
      incoming_.push_back({fd, std::move(leftover), served});
      ++held_;
      wake();
      return;
    }
  }
  closeConnection(fd);
}

void ConnectionReactor::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopped_) return;
    stopped_ = true;
    wake();
  }
  if (thread_.joinable()) thread_.join();
}

void ConnectionReactor::wake() {
  const char byte = 1;
  [[maybe_unused]] const ssize_t n = write(wake_fds_[1], &byte, 1);  // a full pipe is awake already
}

void ConnectionReactor::run() {
  std::vector<Connection> connections;
  std::vector<pollfd> polled;
  std::size_t buffered = 0;

  const auto refuse = [&](Connection& connection, int status, const char* phrase, const char* type,
                          const std::string& detail) {
    const std::string answer = problemResponse(status, phrase, type, detail);
    [[maybe_unused]] const ssize_t n =
        send(connection.fd, answer.data(), answer.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
    refused_(type);
    closeAfterAnswer(connection.fd);
    connection.fd = -1;
  };

  while (true) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (stopped_) break;
      for (GatheredRequest& request : incoming_) {
        Connection connection;
        connection.fd = request.fd;
        connection.served = request.served;
        connection.held_at = Clock::now();
        if (!request.bytes.empty()) connection.first_byte_at = connection.held_at;
        buffered += request.bytes.size();
        connection.bytes = std::move(request.bytes);
        connections.push_back(std::move(connection));
        if (connections.size() > limits_.max_connections) {
          buffered -= connections.back().bytes.size();
          refuse(connections.back(), 503, "Service Unavailable", "too-many-connections",
                 "the server holds " + std::to_string(limits_.max_connections) +
                     " connections; try again later");
        }
      }
      incoming_.clear();
    }

    // Hand on what is whole; cut off what is late, too large or gone.
    const Clock::time_point now = Clock::now();
    std::optional<Clock::time_point> next_deadline;
    for (Connection& connection : connections) {
      if (connection.fd < 0) continue;
      const std::size_t head_end = headEnd(connection.bytes);
      HeadFacts facts;
      if (head_end != std::string::npos)
        facts = readHead(std::string_view(connection.bytes).substr(0, head_end),
                         limits_.max_body_bytes);
      if (bareLineFeed(connection.bytes, head_end)) {
        buffered -= connection.bytes.size();
        refuse(connection, 400, "Bad Request", "bad-line-ending",
               "every line of the header must end in CRLF");
        continue;
      }
      if (head_end != std::string::npos && head_end > limits_.max_head_bytes) {
        buffered -= connection.bytes.size();
        refuse(connection, 431, "Request Header Fields Too Large", "headers-too-large",
               "at most " + std::to_string(limits_.max_head_bytes / 1024) +
                   " KiB of request line and header");
        continue;
      }
      if (facts.too_large) {  // answered before the body is read, not after
        buffered -= connection.bytes.size();
        refuse(connection, 413, "Request body too large", "too-large",
               "the body is over the server's limit of " + std::to_string(limits_.max_body_bytes) +
                   " bytes");
        continue;
      }
      const bool whole =
          head_end != std::string::npos &&
          (!facts.body_length || connection.bytes.size() >= head_end + *facts.body_length);
      if (whole) {
        const std::size_t size = connection.bytes.size();
        const int fd = connection.fd;
        connection.fd = -1;
        buffered -= size;
        if (!ready_({fd, std::move(connection.bytes), connection.served, facts.doubtful})) {
          Connection refused;
          refused.fd = fd;
          refuse(refused, 503, "Service Unavailable", "busy",
                 "every HTTP thread is taken; try again later");
        }
        continue;
      }
      if (connection.peer_closed) {
        closeConnection(connection.fd);
        connection.fd = -1;
        buffered -= connection.bytes.size();
        continue;
      }
      if (head_end == std::string::npos && connection.bytes.size() > limits_.max_head_bytes) {
        buffered -= connection.bytes.size();
        refuse(connection, 431, "Request Header Fields Too Large", "headers-too-large",
               "at most " + std::to_string(limits_.max_head_bytes / 1024) +
                   " KiB of request line and header");
        continue;
      }
      // A first request is timed from the connection; a next one from its
      // first byte, and before that the connection is only idle.
      const bool idle = connection.bytes.empty() && connection.served > 0;
      const Clock::time_point start = connection.first_byte_at.value_or(connection.held_at);
      const Clock::time_point deadline =
          idle ? start + limits_.idle_time
               : start + (head_end == std::string::npos ? limits_.head_time : limits_.request_time);
      if (now >= deadline) {
        buffered -= connection.bytes.size();
        if (idle) {
          closeConnection(connection.fd);
          connection.fd = -1;
        } else {
          refuse(connection, 408, "Request Timeout", "request-timeout",
                 head_end == std::string::npos ? "the request's header did not arrive in time"
                                               : "the request's body did not arrive in time");
        }
        continue;
      }
      if (facts.expects_continue && !connection.continue_sent) {
        static const std::string kContinue = "HTTP/1.1 100 Continue\r\n\r\n";
        [[maybe_unused]] const ssize_t n =
            send(connection.fd, kContinue.data(), kContinue.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
        connection.continue_sent = true;
      }
      if (!next_deadline || deadline < *next_deadline) next_deadline = deadline;
    }
    connections.erase(
        std::remove_if(connections.begin(), connections.end(),
                       [](const Connection& connection) { return connection.fd < 0; }),
        connections.end());
    held_ = connections.size();

    polled.assign(1, pollfd{wake_fds_[0], POLLIN, 0});
    for (const Connection& connection : connections) polled.push_back({connection.fd, POLLIN, 0});
    int timeout_ms = -1;
    if (next_deadline) {
      const auto wait =
          std::chrono::ceil<std::chrono::milliseconds>(*next_deadline - Clock::now()).count();
      timeout_ms = static_cast<int>(std::clamp<long long>(wait, 0, 60000));
    }
    if (poll(polled.data(), polled.size(), timeout_ms) < 0) {
      // EINTR, or the kernel short of memory: look again, never give up the
      // connections (a reactor that stopped would answer no one).
      if (errno != EINTR) std::this_thread::sleep_for(std::chrono::milliseconds(10));
      continue;
    }

    if (polled[0].revents & POLLIN) {
      char drain[256];
      while (read(wake_fds_[0], drain, sizeof drain) > 0) {
      }
    }
    for (std::size_t i = 1; i < polled.size(); ++i) {
      if (!(polled[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Connection& connection = connections[i - 1];
      // Never more than the head limit plus the largest body; the rest
      // waits in the kernel until this request is served.
      const std::size_t cap = limits_.max_head_bytes + limits_.max_body_bytes + 1;
      char chunk[16384];
      bool starved = false;  // readable, but nothing could be taken
      std::size_t taken = 0;
      while (true) {
        if (connection.bytes.size() >= cap ||
            buffered + std::min(sizeof chunk, cap - connection.bytes.size()) > kMaxBufferedBytes) {
          starved = taken == 0;
          break;
        }
        const std::size_t room = std::min(sizeof chunk, cap - connection.bytes.size());
        const ssize_t n = recv(connection.fd, chunk, room, 0);
        if (n > 0) {
          if (!connection.first_byte_at) connection.first_byte_at = Clock::now();
          connection.bytes.append(chunk, static_cast<std::size_t>(n));
          buffered += static_cast<std::size_t>(n);
          taken += static_cast<std::size_t>(n);
          continue;
        }
        if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR))
          connection.peer_closed = true;
        if (n < 0 && errno == EINTR) continue;
        break;
      }
      // A connection poll calls readable that the loop cannot read from
      // would have poll return at once, again and again: it goes now.
      if (starved && !connection.peer_closed) {
        buffered -= connection.bytes.size();
        refuse(connection, 503, "Service Unavailable", "busy",
               "the server is receiving too much at once");
      }
    }
    connections.erase(
        std::remove_if(connections.begin(), connections.end(),
                       [](const Connection& connection) { return connection.fd < 0; }),
        connections.end());
  }

  std::lock_guard<std::mutex> lock(mutex_);
  for (Connection& connection : connections)
    if (connection.fd >= 0) closeConnection(connection.fd);
  for (GatheredRequest& request : incoming_) closeConnection(request.fd);
  incoming_.clear();
  held_ = 0;
}

}  // namespace reachgraph::server
