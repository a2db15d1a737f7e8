#include "api/request_error.h"

#include <utility>

#include "api/problem.h"

namespace reachgraph::api {

std::string escapePointerToken(std::string_view token) {
  std::string out;
  out.reserve(token.size());
  for (char c : token) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

RequestError::RequestError(Kind kind, const std::string& detail, std::vector<FieldError> errors)
    : std::runtime_error(detail), kind_(kind), errors_(std::move(errors)) {}

nlohmann::json problemJson(const RequestError& error) {
  nlohmann::json problem;
  if (error.kind() == RequestError::Kind::kBusy) {
    problem = problemDocument("busy", "The request cannot be judged now", 0, error.what());
  } else if (error.kind() == RequestError::Kind::kSyntax) {
    problem = problemDocument("invalid-json", "The body is not valid JSON", 0, error.what());
  } else {
    problem = problemDocument("invalid-request", "The request breaks the API contract", 0,
                              error.what(), error.errors());
  }
  problem.erase("status");  // the caller's: an HTTP answer, a stored job's, none for the CLI
  return problem;
}

}  // namespace reachgraph::api
