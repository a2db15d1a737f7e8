#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace reachgraph::api {

/// The text of a JSON value (compact, or indented by `indent` spaces) on its way out of the
/// service. Any string in it that is not valid UTF-8 (a request's path, query or header echoed in a
/// problem) has its bad bytes replaced by U+FFFD instead of throwing: nlohmann's plain dump()
/// throws type_error.316, and a throw on the way out happens outside every handler.
inline std::string jsonText(const nlohmann::json& value, int indent = -1) {
  return value.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace reachgraph::api
