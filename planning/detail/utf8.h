#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

namespace reachgraph::detail {

/// The length of the well-formed UTF-8 sequence starting at text[i] (RFC
/// 3629: no overlong forms, no surrogates, nothing above U+10FFFF), or 0
/// when the bytes there do not form one.
inline std::size_t utf8SequenceLength(std::string_view text, std::size_t i) {
  const auto c = static_cast<unsigned char>(text[i]);
  if (c < 0x80) return 1;
  std::size_t length = 0;
  unsigned char low = 0x80;
  unsigned char high = 0xBF;
  if (c >= 0xC2 && c <= 0xDF) {
    length = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    length = 3;
    if (c == 0xE0) low = 0xA0;
    if (c == 0xED) high = 0x9F;
  } else if (c >= 0xF0 && c <= 0xF4) {
    length = 4;
    if (c == 0xF0) low = 0x90;
    if (c == 0xF4) high = 0x8F;
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  for (std::size_t k = 1; k < length; ++k) {
    const auto ck = static_cast<unsigned char>(text[i + k]);
    if (k == 1 ? (ck < low || ck > high) : (ck < 0x80 || ck > 0xBF)) return 0;
  }
  return length;
}

/// The first byte that does not start a well-formed UTF-8 sequence, or nullopt.
inline std::optional<std::size_t> firstInvalidUtf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t length = utf8SequenceLength(text, i);
    if (length == 0) return i;
    i += length;
  }
  return std::nullopt;
}

}  // namespace reachgraph::detail
