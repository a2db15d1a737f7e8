#include "api/base64.h"

#include <array>
#include <cstdint>

namespace reachgraph::api {

namespace {

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

// -1 for bytes outside the alphabet ("=" included: padding is handled apart).
constexpr std::array<int, 256> makeDecodeTable() {
  std::array<int, 256> table{};
  for (int& entry : table) entry = -1;
  for (int i = 0; i < 64; ++i) table[static_cast<unsigned char>(kAlphabet[i])] = i;
  return table;
}
constexpr std::array<int, 256> kDecode = makeDecodeTable();

}  // namespace

std::optional<std::string> decodeBase64(std::string_view text) {
  if (text.size() % 4 != 0) return std::nullopt;
  std::size_t padding = 0;
  if (!text.empty() && text.back() == '=') ++padding;
  if (text.size() >= 2 && text[text.size() - 2] == '=') ++padding;
  if (padding == 1 && text.size() >= 2 && text[text.size() - 2] == '=') return std::nullopt;

  std::string bytes;
  bytes.reserve(text.size() / 4 * 3);
  const std::size_t data_end = text.size() - padding;
  std::uint32_t bits = 0;
  int bit_count = 0;
  for (std::size_t i = 0; i < data_end; ++i) {
    const int value = kDecode[static_cast<unsigned char>(text[i])];
    if (value < 0) return std::nullopt;
    bits = (bits << 6) | static_cast<std::uint32_t>(value);
    bit_count += 6;
    if (bit_count >= 8) {
      bit_count -= 8;
      bytes.push_back(static_cast<char>((bits >> bit_count) & 0xFF));
    }
  }
  // Canonical form only: the bits left over after the last byte must be zero.
  if ((bits & ((1u << bit_count) - 1)) != 0) return std::nullopt;
  return bytes;
}

std::string encodeBase64(std::string_view bytes) {
  std::string text;
  text.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const std::uint32_t block = (static_cast<unsigned char>(bytes[i]) << 16) |
                                (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                                static_cast<unsigned char>(bytes[i + 2]);
    text += kAlphabet[(block >> 18) & 63];
    text += kAlphabet[(block >> 12) & 63];
    text += kAlphabet[(block >> 6) & 63];
    text += kAlphabet[block & 63];
  }
  const std::size_t rest = bytes.size() - i;
  if (rest > 0) {
    std::uint32_t block = static_cast<unsigned char>(bytes[i]) << 16;
    if (rest == 2) block |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    text += kAlphabet[(block >> 18) & 63];
    text += kAlphabet[(block >> 12) & 63];
    text += rest == 2 ? kAlphabet[(block >> 6) & 63] : '=';
    text += '=';
  }
  return text;
}

}  // namespace reachgraph::api
