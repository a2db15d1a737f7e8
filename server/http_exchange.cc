#include "server/http_exchange.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <limits>
#include <regex>

#include "api/json_text.h"
#include "api/problem.h"

namespace reachgraph::server {

using nlohmann::json;

void sendProblem(httplib::Response& response, int status, const std::string& type,
                 const std::string& title, const std::string& detail) {
  response.status = status;
  response.set_content(api::jsonText(api::problemDocument(type, title, status, detail)),
                       "application/problem+json");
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

std::optional<std::size_t> queryChoice(const httplib::Request& request, const char* name,
                                       std::initializer_list<const char*> choices) {
  bool repeated = false;
  const std::optional<std::string> given = queryParameter(request, name, &repeated);
  if (repeated) return std::nullopt;
  if (!given) return 0;
  std::size_t index = 0;
  for (const char* choice : choices) {
    if (*given == choice) return index;
    ++index;
  }
  return std::nullopt;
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

}  // namespace reachgraph::server
