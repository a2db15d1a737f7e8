#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>

namespace reachgraph {

/// A SHA-256 digest. Caches shared by every client's requests key on it:
/// a 64-bit hash could be made to collide by a crafted cell (its URDF is
/// free text) and hand other clients its roadmap or self-collision pairs.
using Digest256 = std::array<std::uint8_t, 32>;

namespace detail {

/// SHA-256 of the bytes (OpenSSL's implementation).
Digest256 sha256(std::string_view bytes);

/// A hash-table bucket for a digest: its first bytes, already uniform.
/// Only the bucket: keys are still compared whole.
struct Digest256Hash {
  std::size_t operator()(const Digest256& digest) const {
    std::size_t value;
    std::memcpy(&value, digest.data(), sizeof value);
    return value;
  }
};

}  // namespace detail
}  // namespace reachgraph
