#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace reachgraph::detail {

/// 64-bit FNV-1a: a fast, stable digest of bytes for cache keys and request
/// digests (not for security).
class Fnv1a {
 public:
  void add(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) hash_ = (hash_ ^ bytes[i]) * 1099511628211ull;
  }
  void add(std::string_view text) { add(text.data(), text.size()); }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 1469598103934665603ull;
};

}  // namespace reachgraph::detail
