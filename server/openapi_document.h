#pragma once

#include <string>

namespace reachgraph::server {

/// The OpenAPI 3.1 document of schemas/openapi.json with the JSON Schemas
/// of schemas/ as its components, compiled in so the server reads no file.
/// Self-contained: each schema's `$defs` become components of their own
/// (`pose`: `Pose`), and every `$ref` (`urn:reachgraph:schema:…`,
/// `#/$defs/…`) is rewritten to point inside the document, while the files
/// stay standalone JSON Schemas for the validators. Throws std::logic_error
/// when a schema's `$ref` names nothing in schemas/ or two components would
/// share a name.
const std::string& openApiDocument();

}  // namespace reachgraph::server
