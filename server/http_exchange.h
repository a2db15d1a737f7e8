#pragma once

// What the routes share of one HTTP exchange: reading a request's query
// parameters, wait, Content-Length and media type strictly, and answering
// with a problem document or a job. Include it last among headers: it
// brings in httplib.h, whose <resolv.h> macros break Eigen headers.

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>

#include "api/request_error.h"
#include "server/job_store.h"

#include <httplib.h>
#include <nlohmann/json.hpp>

namespace reachgraph::server {

/// Answers with an RFC 9457 problem document.
void sendProblem(httplib::Response& response, int status, const std::string& type,
                 const std::string& title, const std::string& detail);
/// Answers a refused request: its status, Retry-After on a 503.
void sendRequestError(httplib::Response& response, const api::RequestError& error,
                      int retry_after_s);

/// Whether the given key is the expected one, in time that does not depend
/// on where they differ.
bool sameKey(const std::string& given, const std::string& expected);

/// A job as the API shows it.
nlohmann::json jobJson(const JobRecord& job);

/// One value of a query parameter, or none; `repeated` is set when it is
/// given more than once (which value a client meant would be a guess).
std::optional<std::string> queryParameter(const httplib::Request& request, const char* name,
                                          bool* repeated);

/// Which of `choices` the query parameter `name` is (its index), the first
/// when it is absent; nullopt when it is given twice or is none of them.
/// The routes decide by the index, as an enum of their own, not by the text.
std::optional<std::size_t> queryChoice(const httplib::Request& request, const char* name,
                                       std::initializer_list<const char*> choices);

/// A whole number written as plain digits within [low, high]; nullopt
/// otherwise ("5abc", "+5", "1e3", "" and values past int64 alike).
std::optional<std::int64_t> plainInteger(const std::string& text, std::int64_t low,
                                         std::int64_t high);

/// `?wait=S` or `Prefer: wait=S`: seconds to hold the answer (0-60), or -1
/// for none; `bad` is set when the value is not a number in range.
double waitSeconds(const httplib::Request& request, bool* bad, bool* from_prefer);

/// Whether every Content-Length is plain digits and all agree (RFC 9112 §6.3).
bool contentLengthIsPlain(const httplib::Request& request);

/// Whether httplib filed this "header" itself (the peer's and its own address).
bool addedByHttplib(const std::string& name);

/// application/json or any structured +json type (RFC 6839), parameters aside.
bool isJsonMediaType(std::string type);

}  // namespace reachgraph::server
