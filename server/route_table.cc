#include "server/route_table.h"

#include <memory>
#include <regex>
#include <utility>
#include <vector>

#include "server/http_exchange.h"

namespace reachgraph::server {

namespace {

constexpr Method kMethods[] = {Method::kDelete, Method::kGet, Method::kPatch, Method::kPost,
                               Method::kPut};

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

}  // namespace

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

std::optional<Method> methodNamed(const std::string& name) {
  for (const Method method : kMethods)
    if (name == methodName(method)) return method;
  return std::nullopt;
}

void RouteTable::add(Method method, const std::string& pattern, httplib::Server::Handler handler) {
  handle(http_, method, pattern, std::move(handler));
  methods_of_[pattern].insert(method);
}

void RouteTable::finish(ServiceMetrics& metrics) {
  // Requests are counted by route template ({id}, {name}), never by job id.
  auto templates = std::make_shared<std::vector<std::pair<std::regex, std::string>>>();
  for (const auto& [pattern, methods] : methods_of_) {
    std::string name = std::regex_replace(pattern, std::regex(R"(\(\[0-9a-f\]\{32\}\))"), "{id}");
    name = std::regex_replace(name, std::regex(R"(\(\[A-Za-z0-9_\.-\]\{1,64\}\))"), "{name}");
    templates->emplace_back(std::regex(pattern), name);
  }
  http_.set_logger(
      [&metrics, templates](const httplib::Request& request, const httplib::Response& response) {
        std::string route = "other";
        for (const auto& [regex, name] : *templates)
          if (std::regex_match(request.path, regex)) route = name;
        metrics.countRequest(route, response.status);
      });
  // A known route with the wrong method: 405 and what is allowed.
  for (const auto& [pattern, allowed] : methods_of_) {
    std::string allow;
    for (const Method method : allowed)
      allow += (allow.empty() ? "" : ", ") + std::string(methodName(method));
    const auto refuse = [allow](const httplib::Request& request, httplib::Response& response) {
      response.set_header("Allow", allow);
      sendProblem(response, 405, "method-not-allowed", "Method not allowed",
                  request.method + " is not one of " + allow);
    };
    for (const Method method : kMethods)
      if (!allowed.count(method)) handle(http_, method, pattern, refuse);
  }
}

}  // namespace reachgraph::server
