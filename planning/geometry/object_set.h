#pragma once

#include <cstdint>
#include <vector>

namespace reachgraph {

/// A set of scene object indices as a bitset: the obstacle sets SO that the
/// planners compute, union and compare in their inner loops.
class ObjectSet {
 public:
  ObjectSet() = default;
  explicit ObjectSet(int capacity) : words_((capacity + 63) / 64, 0) {}

  int capacity() const { return static_cast<int>(words_.size()) * 64; }
  void insert(int index) {
    grow(index);
    words_[index / 64] |= std::uint64_t{1} << (index % 64);
  }
  void erase(int index) {
    if (index / 64 < static_cast<int>(words_.size())) words_[index / 64] &= ~(std::uint64_t{1} << (index % 64));
  }
  bool contains(int index) const {
    return index >= 0 && index / 64 < static_cast<int>(words_.size()) &&
           ((words_[index / 64] >> (index % 64)) & 1u);
  }
  bool empty() const {
    for (auto word : words_)
      if (word) return false;
    return true;
  }
  int size() const {
    int count = 0;
    for (auto word : words_) count += __builtin_popcountll(word);
    return count;
  }
  ObjectSet& operator|=(const ObjectSet& other) {
    if (other.words_.size() > words_.size()) words_.resize(other.words_.size(), 0);
    for (std::size_t i = 0; i < other.words_.size(); ++i) words_[i] |= other.words_[i];
    return *this;
  }
  /// True when every element of this set is in `other`.
  bool isSubsetOf(const ObjectSet& other) const {
    for (std::size_t i = 0; i < words_.size(); ++i) {
      std::uint64_t theirs = i < other.words_.size() ? other.words_[i] : 0;
      if (words_[i] & ~theirs) return false;
    }
    return true;
  }
  bool operator==(const ObjectSet& other) const { return isSubsetOf(other) && other.isSubsetOf(*this); }
  bool operator!=(const ObjectSet& other) const { return !(*this == other); }
  /// The members in increasing order.
  std::vector<int> elements() const {
    std::vector<int> out;
    for (std::size_t i = 0; i < words_.size(); ++i) {
      for (std::uint64_t word = words_[i]; word; word &= word - 1)
        out.push_back(static_cast<int>(i * 64) + __builtin_ctzll(word));
    }
    return out;
  }

 private:
  void grow(int index) {
    if (index / 64 >= static_cast<int>(words_.size())) words_.resize(index / 64 + 1, 0);
  }
  std::vector<std::uint64_t> words_;
};

}  // namespace reachgraph
