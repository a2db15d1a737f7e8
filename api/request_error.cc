#include "api/request_error.h"

#include <utility>

namespace reachgraph::api {

namespace {

// Messages quote request content (member names, ids); nlohmann's dump() throws on invalid
// UTF-8, so a problem body must never carry any. Invalid bytes become U+FFFD.
std::string validUtf8(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::size_t length = 0;
    unsigned char low = 0x80;
    unsigned char high = 0xBF;
    if (c < 0x80) {
      length = 1;
    } else if (c >= 0xC2 && c <= 0xDF) {
      length = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
      length = 3;
      if (c == 0xE0) low = 0xA0;
      if (c == 0xED) high = 0x9F;
    } else if (c >= 0xF0 && c <= 0xF4) {
      length = 4;
      if (c == 0xF0) low = 0x90;
      if (c == 0xF4) high = 0x8F;
    }
    bool valid = length > 0 && i + length <= text.size();
    for (std::size_t k = 1; valid && k < length; ++k) {
      const auto ck = static_cast<unsigned char>(text[i + k]);
      valid = k == 1 ? (ck >= low && ck <= high) : (ck >= 0x80 && ck <= 0xBF);
    }
    if (valid) {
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
