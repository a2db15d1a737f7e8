#include "server/http_service.h"

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <regex>
#include <set>
#include <thread>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "api/cell_writer.h"
#include "api/request_error.h"
#include "api/request_reader.h"
#include "api/result_writer.h"
#include "api/urscript_writer.h"
#include "planning/robot/builtin_cells.h"
#include "server/job_store.h"
#include "server/openapi_document.h"
#include "server/plan_runner.h"
#include "server/service_metrics.h"
#include "server/worker_pool.h"

// Last: httplib.h includes <resolv.h>, whose macros break Eigen headers.
#include <httplib.h>

namespace reachgraph::server {

namespace {

using nlohmann::json;

// A fixed number of HTTP threads; a full backlog makes the accept loop
// wait (the kernel queues connections) instead of growing without bound.
class BoundedTaskQueue : public httplib::TaskQueue {
 public:
  BoundedTaskQueue(int threads, std::size_t capacity) : capacity_(capacity) {
    for (int i = 0; i < threads; ++i) threads_.emplace_back([this] { run(); });
  }
  void enqueue(std::function<void()> task) override {
    std::unique_lock<std::mutex> lock(mutex_);
    space_.wait(lock, [this] { return tasks_.size() < capacity_ || stop_; });
    tasks_.push_back(std::move(task));
    ready_.notify_one();
  }
  void shutdown() override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    ready_.notify_all();
    space_.notify_all();
    for (auto& thread : threads_) thread.join();
  }

 private:
  void run() {
    while (true) {
      std::function<void()> task;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        ready_.wait(lock, [this] { return stop_ || !tasks_.empty(); });
        if (tasks_.empty()) return;
        task = std::move(tasks_.front());
        tasks_.pop_front();
        space_.notify_one();
      }
      task();
    }
  }
  std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable ready_, space_;
  std::deque<std::function<void()>> tasks_;
  std::vector<std::thread> threads_;
  bool stop_ = false;
};

void sendProblem(httplib::Response& response, int status, const std::string& type, const std::string& title,
                 const std::string& detail, json errors = json::array()) {
  const json problem = {{"type", "urn:reachgraph:problem:" + type}, {"title", title}, {"status", status},
                        {"detail", detail}, {"errors", std::move(errors)}};
  response.status = status;
  response.set_content(problem.dump(), "application/problem+json");
}

void sendRequestError(httplib::Response& response, const api::RequestError& error) {
  json problem = api::problemJson(error);
  const int status = error.kind() == api::RequestError::Kind::kSyntax ? 400 : 422;
  problem["status"] = status;
  response.status = status;
  response.set_content(problem.dump(), "application/problem+json");
}

// Constant-time comparison: the time taken says nothing about the key.
bool sameKey(const std::string& given, const std::string& expected) {
  unsigned char difference = given.size() == expected.size() ? 0 : 1;
  for (std::size_t i = 0; i < given.size(); ++i) difference |= given[i] ^ expected[i % std::max<std::size_t>(1, expected.size())];
  return difference == 0;
}

json jobJson(const JobRecord& job) {
  json out = {{"id", job.id}, {"status", job.status}, {"submitted_at", job.submitted_at}};
  out["started_at"] = job.started_at.empty() ? json(nullptr) : json(job.started_at);
  out["finished_at"] = job.finished_at.empty() ? json(nullptr) : json(job.finished_at);
  out["attempts"] = job.attempts;
  if (!job.result_json.empty()) out["result"] = json::parse(job.result_json);
  if (!job.error_json.empty()) out["error"] = json::parse(job.error_json);
  return out;
}

bool finished(const std::string& status) { return status != "queued" && status != "running"; }

// Graphviz's dot turns our own DOT text into SVG; false when it is not
// installed or fails. Only our generated text reaches it, never a request.
bool renderSvg(const std::string& dot_text, std::string* svg) {
  int input[2], output[2];
  if (pipe(input) != 0) return false;
  if (pipe(output) != 0) {
    close(input[0]);
    close(input[1]);
    return false;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, input[0], 0);
  posix_spawn_file_actions_adddup2(&actions, output[1], 1);
  posix_spawn_file_actions_addclose(&actions, input[1]);
  posix_spawn_file_actions_addclose(&actions, output[0]);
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
    return false;
  }
  std::thread writer([&] {
    std::size_t written = 0;
    while (written < dot_text.size()) {
      const ssize_t n = write(input[1], dot_text.data() + written, dot_text.size() - written);
      if (n <= 0) break;
      written += static_cast<std::size_t>(n);
    }
    close(input[1]);
  });
  char buffer[65536];
  ssize_t n;
  while ((n = read(output[0], buffer, sizeof buffer)) > 0) svg->append(buffer, static_cast<std::size_t>(n));
  close(output[0]);
  writer.join();
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 && !svg->empty();
}

// `?wait=S` or `Prefer: wait=S`: seconds to hold the answer (0-60), or -1
// for none; `bad` is set when the value is not a number in range.
double waitSeconds(const httplib::Request& request, bool* bad, bool* from_prefer) {
  *bad = false;
  *from_prefer = false;
  std::string text;
  if (request.has_param("wait")) {
    text = request.get_param_value("wait");
  } else if (request.has_header("Prefer")) {
    static const std::regex prefer(R"((?:^|[;,\s])wait\s*=\s*([0-9]+(?:\.[0-9]+)?))");
    std::smatch match;
    const std::string header = request.get_header_value("Prefer");
    if (!std::regex_search(header, match, prefer)) return -1;
    text = match[1];
    *from_prefer = true;
  } else {
    return -1;
  }
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(value >= 0.0) || value > 60.0) {
    *bad = true;
    return -1;
  }
  return value;
}

}  // namespace

struct HttpService::Impl {
  JobStore& store;
  WorkerPool& pool;
  ServiceMetrics& metrics;
  HttpOptions options;
  httplib::Server http;
  std::atomic<bool> draining{false};
  std::mutex submit_mutex;  // one submission at a time decides idempotency

  Impl(JobStore& s, WorkerPool& p, ServiceMetrics& m, HttpOptions o)
      : store(s), pool(p), metrics(m), options(std::move(o)) {}

  void routes();
  void submit(const httplib::Request& request, httplib::Response& response);
  void getJob(const httplib::Request& request, httplib::Response& response);
};

void HttpService::Impl::routes() {
  http.set_payload_max_length(options.max_body_bytes);
  http.set_tcp_nodelay(true);
  http.set_read_timeout(options.read_timeout_s, 0);
  http.set_write_timeout(options.write_timeout_s, 0);
  http.set_keep_alive_max_count(static_cast<std::size_t>(options.keep_alive_max));
  http.set_keep_alive_timeout(options.keep_alive_timeout_s);
  const int threads = options.http_threads;
  http.new_task_queue = [threads] { return new BoundedTaskQueue(threads, static_cast<std::size_t>(threads) * 8); };

  http.set_exception_handler([](const httplib::Request&, httplib::Response& response, std::exception_ptr) {
    // Never the exception's text: clients get a generic problem.
    sendProblem(response, 500, "internal", "Internal error", "the server failed on this request");
  });
  http.set_error_handler([](const httplib::Request& request, httplib::Response& response) {
    if (!response.body.empty()) return;
    if (response.status == 413) {
      sendProblem(response, 413, "too-large", "Request body too large", "the body is over the server's limit");
    } else if (response.status == 404) {
      sendProblem(response, 404, "not-found", "Not found", "no route " + request.path);
    } else if (response.status >= 400) {
      sendProblem(response, response.status, "http", "HTTP error", "the request could not be served");
    }
  });
  http.set_pre_routing_handler([this](const httplib::Request& request, httplib::Response& response) {
    // Debian's 0.11.4 reads chunked and compressed bodies past the payload
    // limit: refuse them before any handler runs.
    if (request.has_header("Transfer-Encoding")) {
      sendProblem(response, 400, "transfer-encoding", "Transfer-Encoding refused",
                  "send the body with Content-Length");
      return httplib::Server::HandlerResponse::Handled;
    }
    if (request.has_header("Content-Encoding")) {
      sendProblem(response, 415, "content-encoding", "Content-Encoding refused", "send the body uncompressed");
      return httplib::Server::HandlerResponse::Handled;
    }
    if (request.method == "POST" && !request.has_header("Content-Length")) {
      sendProblem(response, 411, "length-required", "Content-Length required", "a POST needs Content-Length");
      return httplib::Server::HandlerResponse::Handled;
    }
    const bool open = request.path == "/healthz" || request.path == "/readyz" || request.path == "/metrics";
    if (!open && !options.api_key.empty()) {
      const std::string header = request.get_header_value("Authorization");
      const std::string prefix = "Bearer ";
      if (header.compare(0, prefix.size(), prefix) != 0 || !sameKey(header.substr(prefix.size()), options.api_key)) {
        response.set_header("WWW-Authenticate", "Bearer");
        sendProblem(response, 401, "unauthorized", "Unauthorized", "a valid Authorization: Bearer key is required");
        return httplib::Server::HandlerResponse::Handled;
      }
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });

  http.Post("/v1/plans", [this](const httplib::Request& q, httplib::Response& r) { submit(q, r); });
  http.Get("/v1/plans", [this](const httplib::Request& request, httplib::Response& response) {
    int limit = 20;
    std::int64_t cursor = 0;
    const std::string status = request.has_param("status") ? request.get_param_value("status") : "";
    try {
      if (request.has_param("limit")) limit = std::stoi(request.get_param_value("limit"));
      if (request.has_param("cursor")) cursor = std::stoll(request.get_param_value("cursor"));
    } catch (const std::exception&) {
      limit = -1;
    }
    static const std::set<std::string> statuses = {"", "queued", "running", "succeeded", "failed", "cancelled"};
    if (limit < 1 || limit > 100 || cursor < 0 || !statuses.count(status)) {
      sendProblem(response, 400, "bad-query", "Bad query parameter",
                  "status must be a job status, limit 1-100, cursor from a previous page");
      return;
    }
    json jobs = json::array();
    const auto page = store.list(status, limit, cursor);
    for (const JobRecord& job : page) {
      json summary = jobJson(job);
      summary.erase("result");
      jobs.push_back(std::move(summary));
    }
    json out = {{"jobs", std::move(jobs)}};
    if (static_cast<int>(page.size()) == limit) out["next_cursor"] = std::to_string(page.back().sequence);
    response.set_content(out.dump(), "application/json");
  });
  http.Get(R"(/v1/plans/([0-9a-f]{32}))", [this](const httplib::Request& q, httplib::Response& r) { getJob(q, r); });
  http.Delete(R"(/v1/plans/([0-9a-f]{32}))", [this](const httplib::Request& request, httplib::Response& response) {
    const std::string id = request.matches[1];
    const auto job = store.get(id);
    if (!job) return sendProblem(response, 404, "not-found", "Unknown job", "no job " + id);
    if (!pool.cancel(id)) {
      return sendProblem(response, 409, "finished", "Job already finished", "job " + id + " is " + job->status);
    }
    response.set_content(jobJson(*store.get(id)).dump(), "application/json");
  });
  // The graph and the sequence of a succeeded job, in several forms.
  auto resultOf = [this](const httplib::Request& request, httplib::Response& response) -> std::optional<json> {
    const std::string id = request.matches[1];
    const auto job = store.get(id);
    if (!job) {
      sendProblem(response, 404, "not-found", "Unknown job", "no job " + id);
      return std::nullopt;
    }
    if (job->status != "succeeded") {
      sendProblem(response, 409, "no-result", "No result", "job " + id + " is " + job->status);
      return std::nullopt;
    }
    return json::parse(job->result_json);
  };
  http.Get(R"(/v1/plans/([0-9a-f]{32})/graph)", [this, resultOf](const httplib::Request& request, httplib::Response& response) {
    const std::string format = request.has_param("format") ? request.get_param_value("format") : "json";
    if (format != "json" && format != "dot" && format != "svg") {
      return sendProblem(response, 400, "bad-query", "Bad format", "format must be json, dot or svg");
    }
    const auto result = resultOf(request, response);
    if (!result) return;
    if (format == "json") return response.set_content((*result)["graph"].dump(), "application/json");
    const std::string dot = api::graphDot((*result)["graph"]);
    if (format == "dot") return response.set_content(dot, "text/vnd.graphviz");
    std::string svg;
    if (!renderSvg(dot, &svg)) {
      return sendProblem(response, 501, "no-graphviz", "SVG unavailable",
                         "Graphviz's dot is not installed on the server; ask for format=dot");
    }
    response.set_content(svg, "image/svg+xml");
  });
  http.Get(R"(/v1/plans/([0-9a-f]{32})/sequence)", [this, resultOf](const httplib::Request& request, httplib::Response& response) {
    const std::string format = request.has_param("format") ? request.get_param_value("format") : "json";
    if (format != "json" && format != "csv") {
      return sendProblem(response, 400, "bad-query", "Bad format", "format must be json or csv");
    }
    const auto result = resultOf(request, response);
    if (!result) return;
    if (format == "csv") return response.set_content(api::sequenceCsv(*result), "text/csv");
    response.set_content(json{{"rows", api::sequenceRows(*result)}}.dump(), "application/json");
  });
  http.Get(R"(/v1/plans/([0-9a-f]{32})/urscript)", [this, resultOf](const httplib::Request& request, httplib::Response& response) {
    if (!request.has_param("robot") || request.get_param_value("robot").empty()) {
      return sendProblem(response, 400, "bad-query", "Bad robot", "robot is required: the arm whose program to send");
    }
    const std::string robot = request.get_param_value("robot");
    const auto result = resultOf(request, response);
    if (!result) return;
    if (!result->value("solved", false)) {
      return sendProblem(response, 409, "unsolved", "Plan not solved", "the plan is not solved: there is no program to run");
    }
    const auto program = api::urscriptProgram(*result, robot);
    if (!program) return sendProblem(response, 400, "bad-query", "Bad robot", "the plan has no robot named " + robot);
    response.set_content(*program, "text/plain; charset=utf-8");
  });
  // A known route with the wrong method: 405 and what is allowed.
  const std::vector<std::pair<std::string, std::set<std::string>>> known = {
      {"/v1/plans", {"GET", "POST"}},
      {R"(/v1/plans/[0-9a-f]{32})", {"GET", "DELETE"}},
      {R"(/v1/plans/[0-9a-f]{32}/graph)", {"GET"}},
      {R"(/v1/plans/[0-9a-f]{32}/sequence)", {"GET"}},
      {R"(/v1/plans/[0-9a-f]{32}/urscript)", {"GET"}},
      {"/v1/validate", {"POST"}},
      {"/v1/cells", {"GET"}},
      {R"(/v1/cells/[A-Za-z0-9_.-]{1,64})", {"GET"}},
      {"/v1/openapi.json", {"GET"}}, {"/healthz", {"GET"}}, {"/readyz", {"GET"}}, {"/metrics", {"GET"}}};
  // Requests are counted by route template, never by job id.
  auto templates = std::make_shared<std::vector<std::pair<std::regex, std::string>>>();
  for (const auto& [pattern, allowed] : known) {
    std::string name = std::regex_replace(pattern, std::regex(R"(\[0-9a-f\]\{32\})"), "{id}");
    name = std::regex_replace(name, std::regex(R"(\[A-Za-z0-9_\.-\]\{1,64\})"), "{name}");
    templates->emplace_back(std::regex(pattern), name);
  }
  http.set_logger([this, templates](const httplib::Request& request, const httplib::Response& response) {
    std::string route = "other";
    for (const auto& [regex, name] : *templates)
      if (std::regex_match(request.path, regex)) route = name;
    metrics.countRequest(route, response.status);
  });
  for (const auto& [pattern, allowed] : known) {
    std::string allow;
    for (const auto& method : allowed) allow += (allow.empty() ? "" : ", ") + method;
    const auto refuse = [allow](const httplib::Request& request, httplib::Response& response) {
      response.set_header("Allow", allow);
      sendProblem(response, 405, "method-not-allowed", "Method not allowed", request.method + " is not one of " + allow);
    };
    if (!allowed.count("GET")) http.Get(pattern, refuse);
    if (!allowed.count("POST")) http.Post(pattern, refuse);
    if (!allowed.count("DELETE")) http.Delete(pattern, refuse);
    http.Put(pattern, refuse);
    http.Patch(pattern, refuse);
  }
  http.Post("/v1/validate", [](const httplib::Request& request, httplib::Response& response) {
    try {
      const api::ReadRequest read = api::parsePlanRequest(request.body);
      json warnings = json::array();
      for (const auto& warning : read.warnings) warnings.push_back({{"pointer", warning.pointer}, {"message", warning.message}});
      response.set_content(json{{"valid", true}, {"warnings", std::move(warnings)}}.dump(), "application/json");
    } catch (const api::RequestError& error) {
      sendRequestError(response, error);
    }
  });
  http.Get("/v1/cells", [](const httplib::Request&, httplib::Response& response) {
    response.set_content(api::cellsJson().dump(), "application/json");
  });
  http.Get(R"(/v1/cells/([A-Za-z0-9_.-]{1,64}))", [](const httplib::Request& request, httplib::Response& response) {
    const auto cell = builtinCell(request.matches[1]);
    if (!cell) return sendProblem(response, 404, "not-found", "Unknown cell", "no built-in cell " + std::string(request.matches[1]));
    response.set_content(api::cellJson(*cell, true).dump(), "application/json");
  });
  http.Get("/v1/openapi.json", [](const httplib::Request&, httplib::Response& response) {
    response.set_content(openApiDocument(), "application/json");
  });
  http.Get("/healthz", [](const httplib::Request&, httplib::Response& response) {
    response.set_content(R"({"status":"ok"})", "application/json");
  });
  http.Get("/readyz", [this](const httplib::Request&, httplib::Response& response) {
    const bool ready = !draining && !pool.stopping() && pool.depth() < pool.capacity();
    response.status = ready ? 200 : 503;
    if (!ready) response.set_header("Retry-After", std::to_string(options.retry_after_s));
    response.set_content(json{{"ready", ready}, {"queue_depth", pool.depth()}, {"workers", pool.workers()}}.dump(),
                         "application/json");
  });
  http.Get("/metrics", [this](const httplib::Request&, httplib::Response& response) {
    std::string out = "# HELP reachgraph_jobs Jobs in the store by status.\n# TYPE reachgraph_jobs gauge\n";
    for (const auto& [status, count] : store.countByStatus())
      out += "reachgraph_jobs{status=\"" + status + "\"} " + std::to_string(count) + "\n";
    out += "# HELP reachgraph_queue_depth Jobs waiting for a worker.\n# TYPE reachgraph_queue_depth gauge\n";
    out += "reachgraph_queue_depth " + std::to_string(pool.depth()) + "\n";
    out += "# HELP reachgraph_jobs_running Jobs a worker is planning.\n# TYPE reachgraph_jobs_running gauge\n";
    out += "reachgraph_jobs_running " + std::to_string(pool.running()) + "\n";
    out += metrics.text();
    response.set_content(out, "text/plain; version=0.0.4");
  });
}

void HttpService::Impl::submit(const httplib::Request& request, httplib::Response& response) {
  if (draining || pool.stopping()) {
    response.set_header("Retry-After", std::to_string(options.retry_after_s));
    return sendProblem(response, 503, "shutting-down", "Shutting down", "the server is not accepting jobs");
  }
  const std::string type = request.get_header_value("Content-Type");
  if (type.compare(0, 16, "application/json") != 0) {
    return sendProblem(response, 415, "not-json", "Not JSON", "Content-Type must be application/json");
  }
  bool bad_wait = false, prefer = false;
  const double wait = waitSeconds(request, &bad_wait, &prefer);
  if (bad_wait) return sendProblem(response, 400, "bad-query", "Bad wait", "wait must be a number of seconds, 0-60");
  api::ReadRequest read;
  try {
    read = api::parsePlanRequest(request.body);
  } catch (const api::RequestError& error) {
    return sendRequestError(response, error);
  }
  const std::string digest = requestDigest(request.body);
  const std::string key = request.get_header_value("Idempotency-Key");
  std::string id;
  bool created = true;
  {
    std::lock_guard<std::mutex> lock(submit_mutex);
    if (const auto existing = store.findByIdempotencyKey(key)) {
      if (existing->request_digest != digest || existing->request_json != request.body) {
        return sendProblem(response, 422, "idempotency-key-reused", "Idempotency-Key reused",
                           "this key was used with a different body");
      }
      id = existing->id;
      created = false;
    } else {
      if (pool.depth() >= pool.capacity()) {
        response.set_header("Retry-After", std::to_string(options.retry_after_s));
        return sendProblem(response, 429, "queue-full", "Queue full", "too many jobs are waiting; retry later");
      }
      id = store.insert(request.body, digest, read.request.options.seed, key);  // durable before the 202
      if (!pool.enqueue(id)) {
        store.cancel(id);
        response.set_header("Retry-After", std::to_string(options.retry_after_s));
        return sendProblem(response, 429, "queue-full", "Queue full", "too many jobs are waiting; retry later");
      }
    }
  }
  if (wait > 0) pool.waitFor(id, wait);
  if (prefer) response.set_header("Preference-Applied", "wait=" + std::to_string(static_cast<int>(wait)));
  const auto job = store.get(id);
  response.set_header("Location", "/v1/plans/" + id);
  response.status = finished(job->status) && wait >= 0 ? (created ? 201 : 200) : (created ? 202 : 200);
  response.set_content(jobJson(*job).dump(), "application/json");
}

void HttpService::Impl::getJob(const httplib::Request& request, httplib::Response& response) {
  const std::string id = request.matches[1];
  bool bad_wait = false, prefer = false;
  const double wait = waitSeconds(request, &bad_wait, &prefer);
  if (bad_wait) return sendProblem(response, 400, "bad-query", "Bad wait", "wait must be a number of seconds, 0-60");
  if (!store.get(id)) return sendProblem(response, 404, "not-found", "Unknown job", "no job " + id);
  if (wait > 0) pool.waitFor(id, wait);
  if (prefer) response.set_header("Preference-Applied", "wait=" + std::to_string(static_cast<int>(wait)));
  response.set_content(jobJson(*store.get(id)).dump(), "application/json");
}

HttpService::HttpService(JobStore& store, WorkerPool& pool, ServiceMetrics& metrics, HttpOptions options)
    : impl_(std::make_unique<Impl>(store, pool, metrics, std::move(options))) {
  impl_->routes();
}

HttpService::~HttpService() = default;

int HttpService::bind() {
  const int port = impl_->options.port == 0 ? impl_->http.bind_to_any_port(impl_->options.bind)
                                            : (impl_->http.bind_to_port(impl_->options.bind, impl_->options.port)
                                                   ? impl_->options.port
                                                   : -1);
  if (port < 0) throw std::runtime_error("cannot bind " + impl_->options.bind + ":" + std::to_string(impl_->options.port));
  return port;
}

void HttpService::serve() { impl_->http.listen_after_bind(); }

void HttpService::stop() {
  impl_->draining = true;
  impl_->http.stop();
}

}  // namespace reachgraph::server
