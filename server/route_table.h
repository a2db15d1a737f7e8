#pragma once

// Include it last among headers: it brings in httplib.h, whose <resolv.h>
// macros break Eigen headers.

#include <map>
#include <optional>
#include <set>
#include <string>

#include "server/service_metrics.h"

#include <httplib.h>

namespace reachgraph::server {

// The methods a route may answer, in the order Allow lists them.
enum class Method { kDelete, kGet, kPatch, kPost, kPut };
const char* methodName(Method method);
/// The method an HTTP request names, or nullopt for one no route answers.
std::optional<Method> methodNamed(const std::string& name);

/// Every route once: registered with httplib as it is added, and what
/// finish() makes of the whole table: the 405 (with Allow) that a known
/// route answers to another method, and the route templates ({id},
/// {name}) the request metrics count by, never a job id.
class RouteTable {
 public:
  explicit RouteTable(httplib::Server& http) : http_(http) {}
  void add(Method method, const std::string& pattern, httplib::Server::Handler handler);
  /// After the last add().
  void finish(ServiceMetrics& metrics);

 private:
  httplib::Server& http_;
  std::map<std::string, std::set<Method>> methods_of_;  // pattern -> its methods
};

}  // namespace reachgraph::server
