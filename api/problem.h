#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "api/request_error.h"

#include <nlohmann/json.hpp>

namespace reachgraph::api {

/// The one writer of the contract's problem documents (RFC 9457): `type`
/// becomes urn:reachgraph:problem:<type>; `errors` names bad fields by JSON
/// pointer (an empty array when there are none). Text that is not valid
/// UTF-8 (messages quote request content) becomes U+FFFD, so the document
/// always serialises.
nlohmann::json problemDocument(std::string_view type, const std::string& title, int status,
                               const std::string& detail,
                               const std::vector<FieldError>& errors = {});

/// The status a refused request is answered with over HTTP: 400 when it is
/// not JSON, 422 when it breaks the contract, 503 when it cannot be judged now.
int problemStatus(const RequestError& error);

/// The problem document of a refused request, with problemStatus.
nlohmann::json problemDocument(const RequestError& error);

/// `text` with every byte that is not part of valid UTF-8 replaced by U+FFFD.
std::string validUtf8(std::string_view text);

}  // namespace reachgraph::api
