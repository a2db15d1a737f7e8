#include "server/svg_renderer.h"

#include <cerrno>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace reachgraph::server {

// dot's stdin is a socket so that a dot that exits early gives EPIPE
// (MSG_NOSIGNAL), never a SIGPIPE that would end the server.
SvgOutcome renderSvg(const std::string& dot_text, std::string* svg, std::chrono::milliseconds limit,
                     std::size_t max_bytes) {
  int input[2], output[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, input) != 0)
    return SvgOutcome::kUnavailable;
  if (pipe2(output, O_CLOEXEC) != 0) {
    close(input[0]);
    close(input[1]);
    return SvgOutcome::kUnavailable;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, input[0], 0);
  posix_spawn_file_actions_adddup2(&actions, output[1], 1);
  char dot[] = "dot", format[] = "-Tsvg";
  char* argv[] = {dot, format, nullptr};
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "dot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  close(input[0]);
  close(output[1]);
  if (spawned != 0) {
    close(input[1]);
    close(output[0]);
    return SvgOutcome::kUnavailable;
  }
  fcntl(input[1], F_SETFL, fcntl(input[1], F_GETFL) | O_NONBLOCK);
  const auto deadline = std::chrono::steady_clock::now() + limit;
  std::size_t written = 0;
  bool writing = true, timed_out = false;
  while (true) {
    if (writing && written == dot_text.size()) {
      close(input[1]);
      writing = false;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0 || svg->size() > max_bytes) {
      timed_out = true;
      break;
    }
    pollfd fds[2] = {{output[0], POLLIN, 0}, {writing ? input[1] : -1, POLLOUT, 0}};
    if (poll(fds, 2, static_cast<int>(left.count())) < 0 && errno != EINTR) break;
    if (writing && (fds[1].revents & (POLLOUT | POLLERR | POLLHUP))) {
      const ssize_t n =
          send(input[1], dot_text.data() + written, dot_text.size() - written, MSG_NOSIGNAL);
      if (n > 0)
        written += static_cast<std::size_t>(n);
      else if (errno != EAGAIN && errno != EINTR)
        written = dot_text.size();  // dot stopped reading
    }
    if (fds[0].revents & (POLLIN | POLLHUP | POLLERR)) {
      char buffer[65536];
      const ssize_t n = read(output[0], buffer, sizeof buffer);
      if (n == 0) break;
      if (n > 0)
        svg->append(buffer, static_cast<std::size_t>(n));
      else if (errno != EINTR)
        break;
    }
  }
  if (writing) close(input[1]);
  close(output[0]);
  if (timed_out) kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  if (timed_out) return SvgOutcome::kTimedOut;
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 && !svg->empty() ? SvgOutcome::kRendered
                                                                        : SvgOutcome::kUnavailable;
}

}  // namespace reachgraph::server
