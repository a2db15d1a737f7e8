#include "api/request_error.h"

#include <utility>

#include "planning/detail/utf8.h"

namespace reachgraph::api {

namespace {

// Messages quote request content (member names, ids); nlohmann's dump() throws on invalid
// UTF-8, so a problem body must never carry any. Invalid bytes become U+FFFD.
std::string validUtf8(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t length = reachgraph::detail::utf8SequenceLength(text, i);
    if (length > 0) {
      out.append(text.substr(i, length));
      i += length;
    } else {
      out += "\xEF\xBF\xBD";
      ++i;
    }
  }
  return out;
}

}  // namespace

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
  const bool syntax = error.kind() == RequestError::Kind::kSyntax;
  if (error.kind() == RequestError::Kind::kBusy) {
    return {{"type", "urn:reachgraph:problem:busy"},
            {"title", "The request cannot be judged now"},
            {"detail", validUtf8(error.what())},
            {"errors", nlohmann::json::array()}};
  }
  nlohmann::json errors = nlohmann::json::array();
  for (const FieldError& field : error.errors()) {
    errors.push_back(
        {{"pointer", validUtf8(field.pointer)}, {"message", validUtf8(field.message)}});
  }
  return {
      {"type",
       syntax ? "urn:reachgraph:problem:invalid-json" : "urn:reachgraph:problem:invalid-request"},
      {"title", syntax ? "The body is not valid JSON" : "The request breaks the API contract"},
      {"detail", validUtf8(error.what())},
      {"errors", std::move(errors)},
  };
}

}  // namespace reachgraph::api
