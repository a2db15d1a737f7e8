#include "server/http_service.h"

#include <atomic>
#include <cctype>
#include <chrono>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <regex>
#include <set>
#include <thread>

#include "api/cell_writer.h"
#include "api/json_text.h"
#include "api/problem.h"
#include "api/request_error.h"
#include "api/request_reader.h"
#include "api/result_writer.h"
#include "api/urscript_writer.h"
#include "planning/kinematics/kinematics_memory.h"
#include "planning/motion/object_contacts.h"
#include "planning/robot/builtin_cells.h"
#include "server/job_store.h"
#include "server/openapi_document.h"
#include "server/plan_result_cache.h"
#include "server/plan_runner.h"
#include "server/service_metrics.h"
#include "server/svg_renderer.h"
#include "server/worker_pool.h"

#include <nlohmann/json.hpp>

// Last: httplib.h includes <resolv.h>, whose macros break Eigen headers.
#include "server/gathering_http_server.h"

namespace reachgraph::server {

namespace {

using nlohmann::json;

constexpr std::size_t kMaxHeaderFields = 100;
constexpr std::size_t kMaxHeaderBytes = 64 * 1024;
constexpr std::size_t kMaxSvgBytes = 64 * 1024 * 1024;

void sendProblem(httplib::Response& response, int status, const std::string& type,
                 const std::string& title, const std::string& detail) {
  response.status = status;
  response.set_content(api::jsonText(api::problemDocument(type, title, status, detail)),
                       "application/problem+json");
}

// The methods a route may answer, in the order Allow lists them.
enum class Method { kDelete, kGet, kPatch, kPost, kPut };
constexpr Method kMethods[] = {Method::kDelete, Method::kGet, Method::kPatch, Method::kPost,
                               Method::kPut};

const char* methodName(Method method) {
  switch (method) {
    case Method::kDelete:
      return "DELETE";
    case Method::kGet:
      return "GET";
    case Method::kPatch:
      return "PATCH";
    case Method::kPost:
      return "POST";
    case Method::kPut:
      return "PUT";
  }
  return "";
}

void handle(httplib::Server& http, Method method, const std::string& pattern,
            httplib::Server::Handler handler) {
  switch (method) {
    case Method::kDelete:
      http.Delete(pattern, std::move(handler));
      break;
    case Method::kGet:
      http.Get(pattern, std::move(handler));
      break;
    case Method::kPatch:
      http.Patch(pattern, std::move(handler));
      break;
    case Method::kPost:
      http.Post(pattern, std::move(handler));
      break;
    case Method::kPut:
      http.Put(pattern, std::move(handler));
      break;
  }
}

// A thread that reads requests for every client never waits for the mesh
// importer: when its children are all busy the request is answered 503.
api::ReadOptions readOptionsForHttp() {
  api::ReadOptions options;
  options.mesh.slot_wait_seconds = 0.0;
  return options;
}

void sendRequestError(httplib::Response& response, const api::RequestError& error,
                      int retry_after_s) {
  const int status = api::problemStatus(error);
  if (status == 503) response.set_header("Retry-After", std::to_string(retry_after_s));
  response.status = status;
  response.set_content(api::jsonText(api::problemDocument(error)), "application/problem+json");
}

// Constant-time comparison: the time taken says nothing about the key.
bool sameKey(const std::string& given, const std::string& expected) {
  unsigned char difference = given.size() == expected.size() ? 0 : 1;
  for (std::size_t i = 0; i < given.size(); ++i)
    difference |= given[i] ^ expected[i % std::max<std::size_t>(1, expected.size())];
  return difference == 0;
}

json jobJson(const JobRecord& job) {
  json out = {
      {"id", job.id}, {"status", jobStatusName(job.status)}, {"submitted_at", job.submitted_at}};
  out["started_at"] = job.started_at.empty() ? json(nullptr) : json(job.started_at);
  out["finished_at"] = job.finished_at.empty() ? json(nullptr) : json(job.finished_at);
  out["attempts"] = job.attempts;
  if (!job.result_json.empty()) out["result"] = json::parse(job.result_json);
  if (!job.error_json.empty()) out["error"] = json::parse(job.error_json);
  return out;
}

// One value of a query parameter, or none; `repeated` is set when it is given
// more than once (which value a client meant would be a guess).
std::optional<std::string> queryParameter(const httplib::Request& request, const char* name,
                                          bool* repeated) {
  const std::size_t count = request.get_param_value_count(name);
  *repeated = count > 1;
  if (count != 1) return std::nullopt;
  return request.get_param_value(name);
}

// A whole number written as plain digits within [low, high]; nullopt otherwise
// ("5abc", "+5", "1e3", "" and values past int64 alike).
std::optional<std::int64_t> plainInteger(const std::string& text, std::int64_t low,
                                         std::int64_t high) {
  if (text.empty() || text.size() > 18) return std::nullopt;
  std::int64_t value = 0;
  for (const char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
    value = value * 10 + (c - '0');
  }
  if (value < low || value > high) return std::nullopt;
  return value;
}

// `?wait=S` or `Prefer: wait=S`: seconds to hold the answer (0-60), or -1
// for none; `bad` is set when the value is not a number in range.
double waitSeconds(const httplib::Request& request, bool* bad, bool* from_prefer) {
  *bad = false;
  *from_prefer = false;
  std::string text;
  bool repeated = false;
  if (const auto given = queryParameter(request, "wait", &repeated)) {
    text = *given;
  } else if (repeated) {
    *bad = true;
    return -1;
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
  static const std::regex number(R"([0-9]{1,3}(?:\.[0-9]{1,9})?)");
  if (!std::regex_match(text, number)) {
    *bad = true;
    return -1;
  }
  const double value = std::strtod(text.c_str(), nullptr);
  if (value > 60.0) {
    *bad = true;
    return -1;
  }
  return value;
}

// RFC 9112 §6.3: a Content-Length that is not plain digits, a list, or
// repeated with another value leaves the end of the message in doubt; a
// server that guesses is how request smuggling starts.
bool contentLengthIsPlain(const httplib::Request& request) {
  const auto [first, last] = request.headers.equal_range("Content-Length");
  for (auto it = first; it != last; ++it) {
    if (!plainInteger(it->second, 0, std::numeric_limits<std::int64_t>::max())) return false;
    if (it->second != first->second) return false;
  }
  return true;
}

// httplib files the peer's and its own address among the request's headers.
bool addedByHttplib(const std::string& name) {
  return name == "REMOTE_ADDR" || name == "REMOTE_PORT" || name == "LOCAL_ADDR" ||
         name == "LOCAL_PORT";
}

// application/json or any structured +json type (RFC 6839), parameters aside.
bool isJsonMediaType(std::string type) {
  type = type.substr(0, type.find(';'));
  while (!type.empty() && (type.back() == ' ' || type.back() == '\t')) type.pop_back();
  for (char& c : type) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (type == "application/json") return true;
  static const std::regex suffixed(R"(application/[a-z0-9][a-z0-9!#$&^_.+-]*\+json)");
  return std::regex_match(type, suffixed);
}

}  // namespace

struct HttpService::Impl {
  JobStore& store;
  WorkerPool& pool;
  ServiceMetrics& metrics;
  HttpOptions options;
  GatheringHttpServer http;
  std::atomic<bool> draining{false};
  std::mutex submit_mutex;  // one submission at a time decides idempotency
  // HTTP threads in a ?wait= now: at most half of them, so that long polls
  // can never take every thread; a wait past that answers at once.
  std::atomic<int> waiting{0};
  void waitFor(const std::string& id, double wait) {
    if (wait <= 0) return;
    if (waiting.fetch_add(1) < std::max(1, options.http_threads / 2)) pool.waitFor(id, wait);
    --waiting;
  }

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
  ConnectionLimits limits;
  limits.max_connections = static_cast<std::size_t>(options.max_connections);
  limits.max_head_bytes = kMaxHeaderBytes + 8 * 1024;  // the request line besides the fields
  limits.max_body_bytes = options.max_body_bytes;
  limits.head_time = std::chrono::seconds(options.header_timeout_s);
  limits.request_time = std::chrono::seconds(options.request_timeout_s);
  limits.idle_time = std::chrono::seconds(options.keep_alive_timeout_s);
  http.start(options.http_threads, limits,
             [this](const char* reason) { metrics.countRefusal(reason); });

  http.set_exception_handler([this](const httplib::Request&, httplib::Response& response,
                                    std::exception_ptr thrown) {
    // A request refused as it was read, from whichever route read it.
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const api::RequestError& error) {
      return sendRequestError(response, error, options.retry_after_s);
    } catch (...) {
    }
    // Never the exception's text: clients get a generic problem.
    sendProblem(response, 500, "internal", "Internal error", "the server failed on this request");
  });
  http.set_error_handler([](const httplib::Request& request, httplib::Response& response) {
    if (!response.body.empty()) return;
    if (response.status == 413) {
      sendProblem(response, 413, "too-large", "Request body too large",
                  "the body is over the server's limit");
    } else if (response.status == 404) {
      sendProblem(response, 404, "not-found", "Not found", "no route " + request.path);
    } else if (response.status >= 400) {
      sendProblem(response, response.status, "http", "HTTP error",
                  "the request could not be served");
    }
  });
  http.set_pre_routing_handler([this](const httplib::Request& request,
                                      httplib::Response& response) {
    // Debian's 0.11.4 reads chunked and compressed bodies past the payload
    // limit: refuse them before any handler runs.
    // Framing first: until it is sure where this request ends, nothing else
    // about it can be trusted, and the connection is closed after the answer.
    std::size_t header_fields = 0, header_bytes = 0;
    for (const auto& [name, value] : request.headers) {
      if (addedByHttplib(name)) continue;
      ++header_fields;
      header_bytes += name.size() + value.size() + 4;
    }
    if (header_fields > kMaxHeaderFields || header_bytes > kMaxHeaderBytes) {
      response.set_header("Connection", "close");
      sendProblem(response, 431, "headers-too-large", "Request header fields too large",
                  "at most " + std::to_string(kMaxHeaderFields) + " header fields and " +
                      std::to_string(kMaxHeaderBytes / 1024) + " KiB of headers");
      return httplib::Server::HandlerResponse::Handled;
    }
    if (!contentLengthIsPlain(request)) {
      response.set_header("Connection", "close");
      sendProblem(response, 400, "bad-content-length", "Bad Content-Length",
                  "Content-Length must be one plain decimal number, given once");
      return httplib::Server::HandlerResponse::Handled;
    }
    if (request.has_header("Transfer-Encoding")) {
      response.set_header("Connection", "close");
      sendProblem(response, 400, "transfer-encoding", "Transfer-Encoding refused",
                  "send the body with Content-Length");
      return httplib::Server::HandlerResponse::Handled;
    }
    if (request.has_header("Content-Encoding")) {
      sendProblem(response, 415, "content-encoding", "Content-Encoding refused",
                  "send the body uncompressed");
      return httplib::Server::HandlerResponse::Handled;
    }
    if (request.method == "POST" && !request.has_header("Content-Length")) {
      sendProblem(response, 411, "length-required", "Content-Length required",
                  "a POST needs Content-Length");
      return httplib::Server::HandlerResponse::Handled;
    }
    const bool open =
        request.path == "/healthz" || request.path == "/readyz" || request.path == "/metrics";
    if (!open && !options.api_key.empty()) {
      const std::string header = request.get_header_value("Authorization");
      const std::string prefix = "Bearer ";
      if (header.compare(0, prefix.size(), prefix) != 0 ||
          !sameKey(header.substr(prefix.size()), options.api_key)) {
        response.set_header("WWW-Authenticate", "Bearer");
        sendProblem(response, 401, "unauthorized", "Unauthorized",
                    "a valid Authorization: Bearer key is required");
        return httplib::Server::HandlerResponse::Handled;
      }
    }
    const bool takes_json = request.path == "/v1/plans" || request.path == "/v1/validate";
    if (request.method == "POST" && takes_json &&
        !isJsonMediaType(request.get_header_value("Content-Type"))) {
      sendProblem(response, 415, "not-json", "Not JSON",
                  "Content-Type must be application/json (or a +json type); the body was sent as " +
                      (request.has_header("Content-Type")
                           ? "'" + request.get_header_value("Content-Type") + "'"
                           : std::string("no type")));
      return httplib::Server::HandlerResponse::Handled;
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });

  // Every route once, in this table: registered with httplib, and what the
  // 405 answers (with Allow) and the request metrics' labels are made from.
  std::map<std::string, std::set<Method>> methods_of;  // pattern -> its methods
  auto route = [&](Method method, const std::string& pattern, httplib::Server::Handler handler) {
    handle(http, method, pattern, std::move(handler));
    methods_of[pattern].insert(method);
  };

  route(Method::kPost, "/v1/plans",
        [this](const httplib::Request& q, httplib::Response& r) { submit(q, r); });
  route(Method::kGet, "/v1/plans",
        [this](const httplib::Request& request, httplib::Response& response) {
          bool repeated = false;
          const std::string status_word = queryParameter(request, "status", &repeated).value_or("");
          const std::optional<JobStatus> status =
              jobStatusFromName(status_word);  // "": every status
          if (repeated || (!status_word.empty() && !status)) {
            return sendProblem(
                response, 400, "bad-query", "Bad status",
                "status must be given once and be queued, running, succeeded, failed or cancelled");
          }
          const auto limit_text = queryParameter(request, "limit", &repeated);
          const auto limit =
              limit_text ? plainInteger(*limit_text, 1, 100) : std::optional<std::int64_t>(20);
          if (repeated || !limit) {
            return sendProblem(response, 400, "bad-query", "Bad limit",
                               "limit must be given once, a whole number 1-100");
          }
          const auto cursor_text = queryParameter(request, "cursor", &repeated);
          const auto cursor =
              cursor_text ? plainInteger(*cursor_text, 0, std::numeric_limits<std::int64_t>::max())
                          : std::optional<std::int64_t>(0);
          if (repeated || !cursor) {
            return sendProblem(response, 400, "bad-query", "Bad cursor",
                               "cursor must be given once, the next_cursor of a previous page");
          }
          json jobs = json::array();
          const auto page = store.list(status, static_cast<int>(*limit), *cursor);
          for (const JobRecord& job : page) {
            json summary = jobJson(job);
            summary.erase("result");
            jobs.push_back(std::move(summary));
          }
          json out = {{"jobs", std::move(jobs)}};
          if (static_cast<std::int64_t>(page.size()) == *limit)
            out["next_cursor"] = std::to_string(page.back().sequence);
          response.set_content(api::jsonText(out), "application/json");
        });
  route(Method::kGet, R"(/v1/plans/([0-9a-f]{32}))",
        [this](const httplib::Request& q, httplib::Response& r) { getJob(q, r); });
  route(Method::kDelete, R"(/v1/plans/([0-9a-f]{32}))",
        [this](const httplib::Request& request, httplib::Response& response) {
          const std::string id = request.matches[1];
          const auto job = store.get(id);
          if (!job) return sendProblem(response, 404, "not-found", "Unknown job", "no job " + id);
          if (!pool.cancel(id)) {
            return sendProblem(response, 409, "finished", "Job already finished",
                               "job " + id + " is " + jobStatusName(job->status));
          }
          response.set_content(api::jsonText(jobJson(*store.get(id))), "application/json");
        });
  // The graph and the sequence of a succeeded job, in several forms.
  auto resultOf = [this](const httplib::Request& request,
                         httplib::Response& response) -> std::optional<json> {
    const std::string id = request.matches[1];
    const auto job = store.get(id);
    if (!job) {
      sendProblem(response, 404, "not-found", "Unknown job", "no job " + id);
      return std::nullopt;
    }
    if (job->status != JobStatus::kSucceeded) {
      sendProblem(response, 409, "no-result", "No result",
                  "job " + id + " is " + jobStatusName(job->status));
      return std::nullopt;
    }
    return json::parse(job->result_json);
  };
  route(Method::kGet, R"(/v1/plans/([0-9a-f]{32})/graph)",
        [this, resultOf](const httplib::Request& request, httplib::Response& response) {
          bool repeated = false;
          const std::string format = queryParameter(request, "format", &repeated).value_or("json");
          if (repeated || (format != "json" && format != "dot" && format != "svg")) {
            return sendProblem(response, 400, "bad-query", "Bad format",
                               "format must be given once: json, dot or svg");
          }
          const auto result = resultOf(request, response);
          if (!result) return;
          if (format == "json")
            return response.set_content(api::jsonText((*result)["graph"]), "application/json");
          const std::string dot = api::graphDot((*result)["graph"]);
          if (format == "dot") return response.set_content(dot, "text/vnd.graphviz");
          std::string svg;
          const SvgOutcome rendered = renderSvg(dot, &svg, options.svg_time_limit, kMaxSvgBytes);
          if (rendered == SvgOutcome::kTimedOut) {
            response.set_header("Retry-After", std::to_string(options.retry_after_s));
            return sendProblem(
                response, 503, "svg-timeout", "SVG took too long",
                "Graphviz's dot did not finish within the server's limit; ask for format=dot");
          }
          if (rendered != SvgOutcome::kRendered) {
            return sendProblem(response, 501, "no-graphviz", "SVG unavailable",
                               "Graphviz's dot is not installed on the server; ask for format=dot");
          }
          response.set_content(svg, "image/svg+xml");
        });
  route(Method::kGet, R"(/v1/plans/([0-9a-f]{32})/sequence)",
        [this, resultOf](const httplib::Request& request, httplib::Response& response) {
          bool repeated = false;
          const std::string format = queryParameter(request, "format", &repeated).value_or("json");
          if (repeated || (format != "json" && format != "csv")) {
            return sendProblem(response, 400, "bad-query", "Bad format",
                               "format must be given once: json or csv");
          }
          const auto result = resultOf(request, response);
          if (!result) return;
          if (format == "csv") return response.set_content(api::sequenceCsv(*result), "text/csv");
          response.set_content(api::jsonText(json{{"rows", api::sequenceRows(*result)}}),
                               "application/json");
        });
  route(Method::kGet, R"(/v1/plans/([0-9a-f]{32})/urscript)",
        [this, resultOf](const httplib::Request& request, httplib::Response& response) {
          bool repeated = false;
          const std::string robot = queryParameter(request, "robot", &repeated).value_or("");
          if (repeated || robot.empty()) {
            return sendProblem(response, 400, "bad-query", "Bad robot",
                               "robot is required, once: the arm whose program to send");
          }
          const auto result = resultOf(request, response);
          if (!result) return;
          // A partial plan runs for the targets it reached; no sequence, no program.
          const auto sequence = result->find("sequence");
          if (sequence == result->end() || !sequence->is_array() || sequence->empty()) {
            return sendProblem(response, 409, "unsolved", "Plan not solved",
                               "the plan is not solved: there is no program to run");
          }
          const auto program = api::urscriptProgram(*result, robot);
          if (!program)
            return sendProblem(response, 400, "bad-query", "Bad robot",
                               "the plan has no robot named " + robot);
          response.set_content(*program, "text/plain; charset=utf-8");
        });
  route(Method::kPost, "/v1/validate",
        [this](const httplib::Request& request, httplib::Response& response) {
          // A refused request is thrown to the exception handler.
          const api::ReadRequest read = api::parsePlanRequest(request.body, readOptionsForHttp());
          json warnings = json::array();
          for (const auto& warning : read.warnings)
            warnings.push_back({{"pointer", warning.pointer}, {"message", warning.message}});
          response.set_content(
              api::jsonText(json{{"valid", true}, {"warnings", std::move(warnings)}}),
              "application/json");
        });
  route(Method::kGet, "/v1/cells", [](const httplib::Request&, httplib::Response& response) {
    response.set_content(api::jsonText(api::cellsJson()), "application/json");
  });
  route(Method::kGet, R"(/v1/cells/([A-Za-z0-9_.-]{1,64}))",
        [](const httplib::Request& request, httplib::Response& response) {
          const auto cell = builtinCell(request.matches[1]);
          if (!cell)
            return sendProblem(response, 404, "not-found", "Unknown cell",
                               "no built-in cell " + std::string(request.matches[1]));
          response.set_content(api::jsonText(api::cellJson(*cell, true)), "application/json");
        });
  route(Method::kGet, "/v1/openapi.json", [](const httplib::Request&, httplib::Response& response) {
    response.set_content(openApiDocument(), "application/json");
  });
  route(Method::kGet, "/healthz", [](const httplib::Request&, httplib::Response& response) {
    response.set_content(R"({"status":"ok"})", "application/json");
  });
  route(Method::kGet, "/readyz", [this](const httplib::Request&, httplib::Response& response) {
    const bool ready = !draining && !pool.stopping() && pool.depth() < pool.capacity();
    response.status = ready ? 200 : 503;
    if (!ready) response.set_header("Retry-After", std::to_string(options.retry_after_s));
    response.set_content(
        api::jsonText(
            json{{"ready", ready}, {"queue_depth", pool.depth()}, {"workers", pool.workers()}}),
        "application/json");
  });
  route(Method::kGet, "/metrics", [this](const httplib::Request&, httplib::Response& response) {
    std::string out =
        "# HELP reachgraph_jobs Jobs in the store by status.\n# TYPE reachgraph_jobs gauge\n";
    for (const auto& [status, count] : store.countByStatus())
      out += std::string("reachgraph_jobs{status=\"") + jobStatusName(status) + "\"} " +
             std::to_string(count) + "\n";
    auto gauge = [&out](const std::string& name, const char* help, std::size_t value) {
      out += "# HELP " + name + " " + help + "\n# TYPE " + name + " gauge\n" + name + " " +
             std::to_string(value) + "\n";
    };
    // A cache's outcomes (hit, miss, ...) as one counter.
    auto outcomes = [&out](const std::string& name, const char* help,
                           std::initializer_list<std::pair<const char*, std::uint64_t>> counts) {
      out += "# HELP " + name + " " + help + "\n# TYPE " + name + " counter\n";
      for (const auto& [outcome, count] : counts)
        out += name + "{outcome=\"" + outcome + "\"} " + std::to_string(count) + "\n";
    };
    gauge("reachgraph_queue_depth", "Jobs waiting for a worker.", pool.depth());
    gauge("reachgraph_jobs_running", "Jobs a worker is planning.",
          static_cast<std::size_t>(pool.running()));
    const PlanResultCache::Stats plans = PlanResultCache::shared().stats();
    gauge("reachgraph_plan_cache_entries",
          "Plan results kept, by the canonical text of their request.", plans.entries);
    gauge("reachgraph_plan_cache_bytes", "Bytes of requests and results kept.", plans.bytes);
    outcomes("reachgraph_plan_cache_requests_total",
             "Jobs whose request was planned before (hit) or not (miss).",
             {{"hit", plans.hits}, {"miss", plans.misses}});
    const ObjectContactStats contacts = objectContactStats();
    gauge("reachgraph_contact_cache_objects",
          "Objects whose contacts along roadmap segments are kept.", contacts.objects);
    gauge("reachgraph_contact_cache_bytes", "Bytes of kept contacts.", contacts.bytes);
    gauge("reachgraph_contact_cache_segments",
          "Segments named besides the roadmaps' edges and vertices.", contacts.segments);
    outcomes("reachgraph_contact_cache_sweeps_total",
             "Sweeps answered from kept contacts (hit) or made (miss).",
             {{"hit", contacts.from_cache}, {"miss", contacts.swept}});
    const KinematicsMemory::Stats kinematics = KinematicsMemory::shared().stats();
    gauge("reachgraph_kinematics_cache_answers",
          "IK solutions and straight tip lines kept, by arm and question.", kinematics.answers);
    gauge("reachgraph_kinematics_cache_bytes", "Bytes of kept kinematics answers.",
          kinematics.bytes);
    gauge("reachgraph_kinematics_cache_max_bytes", "The most bytes of kinematics answers kept.",
          kinematics.max_bytes);
    outcomes("reachgraph_kinematics_cache_questions_total",
             "Kinematics questions answered from the cache (hit) or solved (miss).",
             {{"hit", kinematics.hits}, {"miss", kinematics.misses}});
    const MeshCacheStats meshes = meshCacheStats();
    gauge("reachgraph_mesh_cache_entries",
          "Meshes whose import outcome is kept, by SHA-256 of their bytes.", meshes.entries);
    gauge("reachgraph_mesh_cache_bytes", "Bytes of triangles kept.", meshes.bytes);
    outcomes("reachgraph_mesh_imports_total",
             "Meshes asked for: kept outcome (hit), imported (miss), refused busy.",
             {{"hit", meshes.hits}, {"miss", meshes.misses}, {"busy", meshes.busy}});
    gauge("reachgraph_http_connections_waiting",
          "Connections whose next request has not all arrived.", http.heldConnections());
    out += metrics.text();
    response.set_content(out, "text/plain; version=0.0.4");
  });

  // Requests are counted by route template ({id}, {name}), never by job id.
  auto templates = std::make_shared<std::vector<std::pair<std::regex, std::string>>>();
  for (const auto& [pattern, methods] : methods_of) {
    std::string name = std::regex_replace(pattern, std::regex(R"(\(\[0-9a-f\]\{32\}\))"), "{id}");
    name = std::regex_replace(name, std::regex(R"(\(\[A-Za-z0-9_\.-\]\{1,64\}\))"), "{name}");
    templates->emplace_back(std::regex(pattern), name);
  }
  http.set_logger(
      [this, templates](const httplib::Request& request, const httplib::Response& response) {
        std::string route = "other";
        for (const auto& [regex, name] : *templates)
          if (std::regex_match(request.path, regex)) route = name;
        metrics.countRequest(route, response.status);
      });
  // A known route with the wrong method: 405 and what is allowed.
  for (const auto& [pattern, allowed] : methods_of) {
    std::string allow;
    for (const Method method : allowed)
      allow += (allow.empty() ? "" : ", ") + std::string(methodName(method));
    const auto refuse = [allow](const httplib::Request& request, httplib::Response& response) {
      response.set_header("Allow", allow);
      sendProblem(response, 405, "method-not-allowed", "Method not allowed",
                  request.method + " is not one of " + allow);
    };
    for (const Method method : kMethods)
      if (!allowed.count(method)) handle(http, method, pattern, refuse);
  }
}

void HttpService::Impl::submit(const httplib::Request& request, httplib::Response& response) {
  if (draining || pool.stopping()) {
    response.set_header("Retry-After", std::to_string(options.retry_after_s));
    return sendProblem(response, 503, "shutting-down", "Shutting down",
                       "the server is not accepting jobs");
  }
  bool bad_wait = false, prefer = false;
  const double wait = waitSeconds(request, &bad_wait, &prefer);
  if (bad_wait)
    return sendProblem(response, 400, "bad-query", "Bad wait",
                       "wait must be a number of seconds, 0-60");
  // A refused request is thrown to the exception handler.
  const api::ReadRequest read = api::parsePlanRequest(request.body, readOptionsForHttp());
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
        return sendProblem(response, 429, "queue-full", "Queue full",
                           "too many jobs are waiting; retry later");
      }
      id = store.insert(request.body, digest, read.request.options.seed,
                        key);  // durable before the 202
      if (!pool.enqueue(id)) {
        store.cancel(id);
        response.set_header("Retry-After", std::to_string(options.retry_after_s));
        return sendProblem(response, 429, "queue-full", "Queue full",
                           "too many jobs are waiting; retry later");
      }
    }
  }
  waitFor(id, wait);
  if (prefer)
    response.set_header("Preference-Applied", "wait=" + std::to_string(static_cast<int>(wait)));
  const auto job = store.get(id);
  response.set_header("Location", "/v1/plans/" + id);
  response.status =
      isFinal(job->status) && wait >= 0 ? (created ? 201 : 200) : (created ? 202 : 200);
  response.set_content(api::jsonText(jobJson(*job)), "application/json");
}

void HttpService::Impl::getJob(const httplib::Request& request, httplib::Response& response) {
  const std::string id = request.matches[1];
  bool bad_wait = false, prefer = false;
  const double wait = waitSeconds(request, &bad_wait, &prefer);
  if (bad_wait)
    return sendProblem(response, 400, "bad-query", "Bad wait",
                       "wait must be a number of seconds, 0-60");
  if (!store.get(id)) return sendProblem(response, 404, "not-found", "Unknown job", "no job " + id);
  waitFor(id, wait);
  if (prefer)
    response.set_header("Preference-Applied", "wait=" + std::to_string(static_cast<int>(wait)));
  response.set_content(api::jsonText(jobJson(*store.get(id))), "application/json");
}

HttpService::HttpService(JobStore& store, WorkerPool& pool, ServiceMetrics& metrics,
                         HttpOptions options)
    : impl_(std::make_unique<Impl>(store, pool, metrics, std::move(options))) {
  impl_->routes();
}

HttpService::~HttpService() = default;

int HttpService::bind() {
  const int port = impl_->options.port == 0
                       ? impl_->http.bind_to_any_port(impl_->options.bind)
                       : (impl_->http.bind_to_port(impl_->options.bind, impl_->options.port)
                              ? impl_->options.port
                              : -1);
  if (port < 0)
    throw std::runtime_error("cannot bind " + impl_->options.bind + ":" +
                             std::to_string(impl_->options.port));
  impl_->http.deepenBacklog(impl_->options.max_connections);
  return port;
}

void HttpService::serve() {
  impl_->http.listen_after_bind();
  impl_->http.finish();
}

void HttpService::stop() {
  impl_->draining = true;
  impl_->http.stop();
}

}  // namespace reachgraph::server
