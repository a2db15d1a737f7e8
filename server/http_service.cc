#include "server/http_service.h"

#include <chrono>
#include <stdexcept>
#include <string>

#include "api/cell_writer.h"
#include "api/json_text.h"
#include "api/request_error.h"
#include "api/request_reader.h"
#include "planning/kinematics/kinematics_memory.h"
#include "planning/motion/object_contacts.h"
#include "planning/robot/builtin_cells.h"
#include "server/job_status.h"
#include "server/openapi_document.h"
#include "server/web_assets.h"

#include <nlohmann/json.hpp>

// Last: httplib.h includes <resolv.h>, whose macros break Eigen headers.
#include "server/http_exchange.h"
#include "server/http_service_impl.h"

namespace reachgraph::server {

using nlohmann::json;

namespace {

bool isWebAsset(const std::string& path) {
  for (const WebAsset& asset : webAssets())
    if (path == asset.path) return true;
  return false;
}

}  // namespace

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
                                    const std::exception_ptr& thrown) {
    // A request refused as it was read, from whichever route read it.
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const api::RequestError& error) {
      return sendRequestError(response, error, options.retry_after_s);
    } catch (const StoreError&) {
      // The database is away (restarting, unreachable): nothing was
      // accepted, and the replica reconnects on its own.
      response.set_header("Retry-After", std::to_string(options.retry_after_s));
      return sendProblem(response, 503, "store-unavailable", "Job store unavailable",
                         "the job database cannot be reached; retry later");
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
  guardRequests();
  RouteTable table(http);
  addPlanRoutes(table);
  addServiceRoutes(table);
  table.finish(metrics);
}

void HttpService::Impl::guardRequests() {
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
    const bool post = methodNamed(request.method) == Method::kPost;
    if (post && !request.has_header("Content-Length")) {
      sendProblem(response, 411, "length-required", "Content-Length required",
                  "a POST needs Content-Length");
      return httplib::Server::HandlerResponse::Handled;
    }
    const bool open = request.path == "/healthz" || request.path == "/readyz" ||
                      request.path == "/metrics" || isWebAsset(request.path);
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
    if (post && takes_json && !isJsonMediaType(request.get_header_value("Content-Type"))) {
      sendProblem(response, 415, "not-json", "Not JSON",
                  "Content-Type must be application/json (or a +json type); the body was sent as " +
                      (request.has_header("Content-Type")
                           ? "'" + request.get_header_value("Content-Type") + "'"
                           : std::string("no type")));
      return httplib::Server::HandlerResponse::Handled;
    }
    return httplib::Server::HandlerResponse::Unhandled;
  });
}

void HttpService::Impl::addServiceRoutes(RouteTable& table) {
  // The web page, open as the health routes are: it asks for the API key
  // itself when the API answers 401. Revalidated each time (no-cache): a
  // newer server serves a newer page.
  for (const WebAsset& asset : webAssets()) {
    std::string pattern;
    for (const char c : asset.path) pattern += c == '.' ? std::string("\\.") : std::string(1, c);
    table.add(Method::kGet, pattern,
              [&asset](const httplib::Request&, httplib::Response& response) {
                response.set_header("Cache-Control", "no-cache");
                response.set_content(asset.bytes.data(), asset.bytes.size(),
                                     std::string(asset.content_type).c_str());
              });
  }
  table.add(Method::kPost, "/v1/validate",
            [this](const httplib::Request& request, httplib::Response& response) {
              // A refused request is thrown to the exception handler.
              const api::ReadRequest read =
                  api::parsePlanRequest(request.body, readOptionsForHttp());
              json warnings = json::array();
              for (const auto& warning : read.warnings)
                warnings.push_back({{"pointer", warning.pointer}, {"message", warning.message}});
              response.set_content(
                  api::jsonText(json{{"valid", true}, {"warnings", std::move(warnings)}}),
                  "application/json");
            });
  table.add(Method::kGet, "/v1/cells", [](const httplib::Request&, httplib::Response& response) {
    response.set_content(api::jsonText(api::cellsJson()), "application/json");
  });
  table.add(Method::kGet, R"(/v1/cells/([A-Za-z0-9_.-]{1,64}))",
            [](const httplib::Request& request, httplib::Response& response) {
              const auto cell = builtinCell(request.matches[1]);
              if (!cell)
                return sendProblem(response, 404, "not-found", "Unknown cell",
                                   "no built-in cell " + std::string(request.matches[1]));
              response.set_content(api::jsonText(api::cellJson(*cell, true)), "application/json");
            });
  table.add(Method::kGet, "/v1/openapi.json",
            [](const httplib::Request&, httplib::Response& response) {
              response.set_content(openApiDocument(), "application/json");
            });
  table.add(Method::kGet, "/healthz", [](const httplib::Request&, httplib::Response& response) {
    response.set_content(R"({"status":"ok"})", "application/json");
  });
  table.add(Method::kGet, "/readyz", [this](const httplib::Request&, httplib::Response& response) {
    // Not ready while the database is away: a load balancer sends the
    // clients to another replica meanwhile.
    const bool reachable = store.reachable();
    std::size_t depth = 0;
    try {
      if (reachable) depth = pool.depth();
    } catch (const StoreError&) {
    }
    const bool ready = !draining && !pool.stopping() && reachable && depth < pool.capacity();
    response.status = ready ? 200 : 503;
    if (!ready) response.set_header("Retry-After", std::to_string(options.retry_after_s));
    json body = {{"ready", ready}, {"queue_depth", depth}, {"workers", pool.workers()}};
    if (!reachable) body["store"] = "unreachable";
    response.set_content(api::jsonText(body), "application/json");
  });
  table.add(Method::kGet, "/metrics", [this](const httplib::Request&, httplib::Response& response) {
    response.set_content(metricsText(), "text/plain; version=0.0.4");
  });
}

std::string HttpService::Impl::metricsText() const {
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
  const PlanResultCache::Stats plans = caches.results.stats();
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
  gauge("reachgraph_roadmap_cache_entries", "Roadmaps kept in memory, by cell and fixed geometry.",
        caches.planning.roadmaps.size());
  gauge("reachgraph_roadmap_cache_capacity", "The most roadmaps kept in memory.",
        caches.planning.roadmaps.capacity());
  gauge("reachgraph_self_collision_cache_robots",
        "Robots whose body pairs proven never to touch are kept.",
        caches.planning.self_collision.size());
  gauge("reachgraph_self_collision_cache_capacity", "The most robots whose pairs are kept.",
        caches.planning.self_collision.capacity());
  const KinematicsMemory::Stats kinematics = caches.planning.kinematics.stats();
  gauge("reachgraph_kinematics_cache_answers",
        "IK solutions and straight tip lines kept, by arm and question.", kinematics.answers);
  gauge("reachgraph_kinematics_cache_bytes", "Bytes of kept kinematics answers.", kinematics.bytes);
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
  return out;
}

HttpService::HttpService(JobStore& store, WorkerPool& pool, ServiceMetrics& metrics,
                         HttpOptions options, const ServerCaches& caches)
    : impl_(std::make_unique<Impl>(store, pool, metrics, std::move(options), caches)) {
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
