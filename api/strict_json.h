#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace reachgraph::api {

/// The deepest nesting of arrays and objects a body may have.
inline constexpr int kMaxJsonDepth = 64;

/// Thrown when text is not strict JSON; the message says what is wrong and at which byte.
class JsonSyntaxError : public std::runtime_error {
 public:
  JsonSyntaxError(std::size_t offset, const std::string& problem);

  /// The 0-based byte offset in the text where the problem was found.
  std::size_t offset() const { return offset_; }

 private:
  std::size_t offset_;
};

/// Parses one JSON value per RFC 8259 in UTF-8, refusing what nlohmann-json accepts by default
/// or lets through: a byte-order mark, duplicate member names, numbers that overflow a double,
/// invalid UTF-8, bytes after the value, comments and nesting deeper than kMaxJsonDepth.
/// Throws JsonSyntaxError.
nlohmann::json parseStrictJson(std::string_view text);

}  // namespace reachgraph::api
