#pragma once

#include <string>

namespace reachgraph::server {

/// The OpenAPI 3.1 document of schemas/openapi.json with the JSON Schemas
/// of schemas/ as its components, compiled in so the server reads no file.
const std::string& openApiDocument();

}  // namespace reachgraph::server
