#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace reachgraph::api {

/// Decodes strict base64 (RFC 4648 section 4: the standard alphabet, "=" padding to a multiple of
/// four characters, no whitespace, zero bits after the last byte); nullopt if the text is not that.
std::optional<std::string> decodeBase64(std::string_view text);

/// Encodes bytes as padded standard base64.
std::string encodeBase64(std::string_view bytes);

}  // namespace reachgraph::api
