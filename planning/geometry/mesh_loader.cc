#include "planning/geometry/mesh_loader.h"

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <memory>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "planning/geometry/detail/assimp_import.h"
#include "planning/geometry/detail/mesh_import_gate.h"

#if defined(__SANITIZE_ADDRESS__)
#define REACHGRAPH_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define REACHGRAPH_ASAN 1
#endif
#endif

#ifdef REACHGRAPH_ASAN
extern "C" void __sanitizer_set_death_callback(void (*callback)(void));
#endif

namespace reachgraph {

namespace {

// What the child writes on its pipe: a header, then either the vertices and
// triangles or an error message.
struct ReplyHeader {
  std::uint32_t ok = 0;
  std::uint32_t message_bytes = 0;
  std::uint64_t vertices = 0;
  std::uint64_t triangles = 0;
};
constexpr std::size_t kMaxMessageBytes = 512;

bool writeAll(int fd, const void* data, std::size_t size) {
  const auto* bytes = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = write(fd, bytes, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    bytes += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

// The process's mapped size now: the child's address-space limit is this
// plus its budget, since the child starts as a copy of a large server.
std::size_t mappedBytes() {
  std::FILE* statm = std::fopen("/proc/self/statm", "r");
  if (statm == nullptr) return 0;
  unsigned long pages = 0;
  const int read = std::fscanf(statm, "%lu", &pages);
  std::fclose(statm);
  return read == 1 ? pages * static_cast<std::size_t>(sysconf(_SC_PAGESIZE)) : 0;
}

[[noreturn]] void runChild(int fd, std::string_view bytes, MeshFormat format,
                           const MeshLimits& limits, std::size_t address_space) {
  const rlimit no_core{0, 0};
  setrlimit(RLIMIT_CORE, &no_core);
  const auto cpu = static_cast<rlim_t>(std::ceil(limits.cpu_seconds));
  const rlimit cpu_limit{cpu, cpu + 1};  // SIGXCPU, then SIGKILL
  setrlimit(RLIMIT_CPU, &cpu_limit);
#ifndef REACHGRAPH_ASAN  // ASan reserves terabytes of shadow: no address-space limit can hold it
  if (address_space > 0) {
    const rlimit memory{address_space, address_space};
    setrlimit(RLIMIT_AS, &memory);
  }
#else
  (void)address_space;
  // The importer crashing is an outcome the parent reports, as it is
  // without ASan: the child dies by its signal, and a report from ASan's
  // interceptors ends the child alone (not a fuzzer's run, through the
  // death callback it inherited).
  for (const int fatal : {SIGSEGV, SIGBUS, SIGFPE, SIGILL}) signal(fatal, SIG_DFL);
  __sanitizer_set_death_callback(+[] { _exit(70); });
#endif
  ReplyHeader header;
  std::string message;
  TriangleMesh mesh;
  try {
    mesh = detail::importMeshBytes(bytes, format, limits);
    header.ok = 1;
    header.vertices = mesh.vertices.size();
    header.triangles = mesh.triangles.size();
  } catch (const std::bad_alloc&) {
    message = "mesh needs more memory than the limit of " +
              std::to_string(limits.memory_bytes >> 20) + " MiB";
  } catch (const std::exception& error) {
    message = error.what();
  }
  message.resize(std::min(message.size(), kMaxMessageBytes));
  header.message_bytes = static_cast<std::uint32_t>(message.size());
  bool sent = writeAll(fd, &header, sizeof header) && writeAll(fd, message.data(), message.size());
  if (sent && header.ok) {
    static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double), "vertices are packed");
    sent = writeAll(fd, mesh.vertices.data(), mesh.vertices.size() * sizeof(Eigen::Vector3d)) &&
           writeAll(fd, mesh.triangles.data(), mesh.triangles.size() * sizeof(std::array<int, 3>));
  }
  _exit(sent ? 0 : 1);  // never the parent's atexit handlers or stdio buffers
}

// Reads the child's whole reply, or stops at the deadline or the size bound.
// Returns false on a timeout.
bool readReply(int fd, std::chrono::steady_clock::time_point deadline, std::size_t max_bytes,
               std::string* reply) {
  char buffer[65536];
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                          deadline - std::chrono::steady_clock::now())
                          .count();
    if (left <= 0) return false;
    pollfd ready{fd, POLLIN, 0};
    const int polled = poll(&ready, 1, static_cast<int>(left));
    if (polled < 0 && errno == EINTR) continue;
    if (polled == 0) return false;  // the deadline
    if (polled < 0) return true;    // nothing more can be read: what came is judged
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return true;
    reply->append(buffer, static_cast<std::size_t>(n));
    if (reply->size() > max_bytes) return true;  // more than any valid reply: rejected below
  }
}

std::string secondsText(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%g s", seconds);
  return text;
}

std::string describeEnd(int status, const MeshLimits& limits) {
  if (WIFSIGNALED(status)) {
    const int signal = WTERMSIG(status);
    if (signal == SIGXCPU || signal == SIGKILL) {
      return "the mesh importer used more than " + secondsText(limits.cpu_seconds) + " of CPU time";
    }
    return std::string("the mesh importer crashed on these bytes (") + strsignal(signal) + ")";
  }
  return "the mesh importer stopped without an answer (exit status " +
         std::to_string(WEXITSTATUS(status)) + ")";
}

TriangleMesh decodeReply(const std::string& reply, const MeshLimits& limits) {
  ReplyHeader header;
  if (reply.size() < sizeof header) throw MeshError("the mesh importer sent no answer");
  std::memcpy(&header, reply.data(), sizeof header);
  if (header.message_bytes > kMaxMessageBytes)
    throw MeshError("the mesh importer sent a malformed answer");
  std::size_t at = sizeof header;
  if (!header.ok) {
    if (reply.size() < at + header.message_bytes)
      throw MeshError("the mesh importer sent a malformed answer");
    throw MeshError(reply.substr(at, header.message_bytes));
  }
  if (header.vertices > limits.max_vertices || header.triangles > limits.max_triangles ||
      header.triangles == 0 ||
      reply.size() != at + header.message_bytes + header.vertices * sizeof(Eigen::Vector3d) +
                          header.triangles * sizeof(std::array<int, 3>)) {
    throw MeshError("the mesh importer sent a malformed answer");
  }
  at += header.message_bytes;
  TriangleMesh mesh;
  mesh.vertices.resize(header.vertices);
  mesh.triangles.resize(header.triangles);
  std::memcpy(static_cast<void*>(mesh.vertices.data()), reply.data() + at,
              header.vertices * sizeof(Eigen::Vector3d));
  at += header.vertices * sizeof(Eigen::Vector3d);
  std::memcpy(mesh.triangles.data(), reply.data() + at,
              header.triangles * sizeof(std::array<int, 3>));
  // The child is not trusted either: what it sends is checked as if a client sent it.
  for (const Eigen::Vector3d& vertex : mesh.vertices) {
    if (!vertex.allFinite()) throw MeshError("mesh has a vertex that is not a finite number");
  }
  for (const auto& triangle : mesh.triangles) {
    for (const int index : triangle) {
      if (index < 0 || static_cast<std::uint64_t>(index) >= header.vertices) {
        throw MeshError("the mesh importer sent a malformed answer");
      }
    }
  }
  return mesh;
}

// Ends in an outcome that depends on the machine, not on the bytes.
class MachineFailure : public MeshError {
 public:
  using MeshError::MeshError;
};

// The importer in a child held to the limits; throws MeshError.
TriangleMesh importInChild(std::string_view bytes, MeshFormat format, const MeshLimits& limits) {
  int pipe_fds[2];
  if (pipe2(pipe_fds, O_CLOEXEC) != 0) {
    throw MachineFailure(std::string("cannot start the mesh importer: ") + std::strerror(errno));
  }
  const std::size_t address_space = mappedBytes() + limits.memory_bytes;
  const pid_t child = fork();
  if (child < 0) {
    close(pipe_fds[0]);
    close(pipe_fds[1]);
    throw MachineFailure(std::string("cannot start the mesh importer: ") + std::strerror(errno));
  }
  if (child == 0) {
    close(pipe_fds[0]);
    runChild(pipe_fds[1], bytes, format, limits, address_space);
  }
  close(pipe_fds[1]);
  const auto deadline =
      std::chrono::steady_clock::now() +
      std::chrono::milliseconds(static_cast<long long>(limits.wall_seconds * 1000.0));
  const std::size_t max_reply = sizeof(ReplyHeader) + kMaxMessageBytes +
                                limits.max_vertices * sizeof(Eigen::Vector3d) +
                                limits.max_triangles * sizeof(std::array<int, 3>);
  std::string reply;
  const bool in_time = readReply(pipe_fds[0], deadline, max_reply, &reply);
  close(pipe_fds[0]);
  if (!in_time) kill(child, SIGKILL);
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (!in_time) {
    throw MachineFailure("the mesh importer took longer than " + secondsText(limits.wall_seconds));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw MeshError(describeEnd(status, limits));
  return decodeReply(reply, limits);
}

}  // namespace

bool parseMeshFormat(std::string_view name, MeshFormat* format) {
  if (name == "stl")
    *format = MeshFormat::kStl;
  else if (name == "obj")
    *format = MeshFormat::kObj;
  else if (name == "ply")
    *format = MeshFormat::kPly;
  else if (name == "dae")
    *format = MeshFormat::kCollada;
  else
    return false;
  return true;
}

MeshCacheStats meshCacheStats() {
  return detail::MeshImportGate::shared().stats();
}

Mesh loadMesh(std::string_view bytes, MeshFormat format, double scale, const MeshLimits& limits) {
  if (!(scale > 0.0) || !std::isfinite(scale))
    throw MeshError("mesh scale must be a positive number");
  if (bytes.empty()) throw MeshError("mesh data is empty");
  if (bytes.size() > limits.max_bytes) {
    throw MeshError("mesh data is " + std::to_string(bytes.size()) + " bytes, over the limit of " +
                    std::to_string(limits.max_bytes));
  }
  using Gate = detail::MeshImportGate;
  const auto wait = std::chrono::milliseconds(
      static_cast<long long>(std::max(0.0, limits.slot_wait_seconds) * 1000.0));
  const Gate::Outcome outcome =
      Gate::shared().outcome(bytes, format, limits, wait, [&]() -> Gate::Imported {
        try {
          return {std::make_shared<const TriangleMesh>(importInChild(bytes, format, limits)), true};
        } catch (const MachineFailure& failure) {
          return {std::string(failure.what()), false};
        } catch (const MeshError& error) {
          return {std::string(error.what()), true};
        }
      });
  if (const auto* why_not = std::get_if<std::string>(&outcome)) throw MeshError(*why_not);
  const auto& triangles = std::get<std::shared_ptr<const TriangleMesh>>(outcome);
  if (scale == 1.0) return Mesh{triangles};
  auto scaled = std::make_shared<TriangleMesh>(*triangles);
  for (auto& vertex : scaled->vertices) vertex *= scale;
  return Mesh{std::move(scaled)};
}

}  // namespace reachgraph
