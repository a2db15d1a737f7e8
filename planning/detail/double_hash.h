#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace reachgraph::detail {

/// A hash of doubles a word at a time, for caches keyed by full values:
/// entries are compared in full, the hash only spreads them. Byte-wise FNV
/// over a key of 13 doubles was a fifth of a clutter plan.
class DoubleHash {
 public:
  void add(double value) {
    if (value == 0.0) value = 0.0;  // -0.0 equals 0.0: it must hash the same
    std::uint64_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    hash_ = (hash_ ^ bits) * 0xbf58476d1ce4e5b9ull;
    hash_ ^= hash_ >> 31;
  }
  void add(const double* values, std::size_t count) {
    for (std::size_t i = 0; i < count; ++i) add(values[i]);
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 0x9e3779b97f4a7c15ull;
};

/// DoubleHash as the hash of a container's key.
struct DoubleVectorHash {
  std::size_t operator()(const std::vector<double>& values) const {
    DoubleHash h;
    h.add(values.data(), values.size());
    return static_cast<std::size_t>(h.value());
  }
};

}  // namespace reachgraph::detail
