#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

namespace reachgraph {

/// A set of scene object indices as a bitset: the obstacle sets SO that the
/// planners compute, union and compare in their inner loops. Up to 256
/// objects live inline, so copying a search label allocates nothing.
class ObjectSet {
 public:
  ObjectSet() = default;
  explicit ObjectSet(int capacity) { reserveWords((capacity + 63) / 64); }

  int capacity() const { return words_ * 64; }
  void insert(int index) {
    reserveWords(index / 64 + 1);
    data()[index / 64] |= std::uint64_t{1} << (index % 64);
  }
  void erase(int index) {
    if (index >= 0 && index / 64 < words_)
      data()[index / 64] &= ~(std::uint64_t{1} << (index % 64));
  }
  bool contains(int index) const {
    return index >= 0 && index / 64 < words_ && ((data()[index / 64] >> (index % 64)) & 1u);
  }
  bool empty() const {
    for (int i = 0; i < words_; ++i)
      if (data()[i]) return false;
    return true;
  }
  int size() const {
    int count = 0;
    for (int i = 0; i < words_; ++i) count += popcount(data()[i]);
    return count;
  }
  /// The size of the union with `other`, without making it.
  int unionSize(const ObjectSet& other) const {
    const int common = std::min(words_, other.words_);
    int count = 0;
    for (int i = 0; i < common; ++i) count += popcount(data()[i] | other.data()[i]);
    for (int i = common; i < words_; ++i) count += popcount(data()[i]);
    for (int i = common; i < other.words_; ++i) count += popcount(other.data()[i]);
    return count;
  }
  ObjectSet& operator|=(const ObjectSet& other) {
    reserveWords(other.words_);
    for (int i = 0; i < other.words_; ++i) data()[i] |= other.data()[i];
    return *this;
  }
  ObjectSet& operator&=(const ObjectSet& other) {
    for (int i = 0; i < words_; ++i) data()[i] &= i < other.words_ ? other.data()[i] : 0;
    return *this;
  }
  /// True when every element of this set is in `other`.
  bool isSubsetOf(const ObjectSet& other) const {
    for (int i = 0; i < words_; ++i) {
      const std::uint64_t theirs = i < other.words_ ? other.data()[i] : 0;
      if (data()[i] & ~theirs) return false;
    }
    return true;
  }
  /// True when the two sets share an element.
  bool intersects(const ObjectSet& other) const {
    const int common = std::min(words_, other.words_);
    for (int i = 0; i < common; ++i)
      if (data()[i] & other.data()[i]) return true;
    return false;
  }
  bool operator==(const ObjectSet& other) const {
    return isSubsetOf(other) && other.isSubsetOf(*this);
  }
  bool operator!=(const ObjectSet& other) const { return !(*this == other); }
  /// The members in increasing order.
  std::vector<int> elements() const {
    std::vector<int> out;
    for (int i = 0; i < words_; ++i) {
      for (std::uint64_t word = data()[i]; word; word &= word - 1)
        out.push_back(i * 64 + __builtin_ctzll(word));
    }
    return out;
  }

 private:
  // Inline where the target has no popcnt instruction: the search counts
  // label sizes in its inner loop, and libgcc's routine is a call each time.
  static int popcount(std::uint64_t x) {
#if defined(__POPCNT__)
    return __builtin_popcountll(x);
#else
    x -= (x >> 1) & 0x5555555555555555ULL;
    x = (x & 0x3333333333333333ULL) + ((x >> 2) & 0x3333333333333333ULL);
    x = (x + (x >> 4)) & 0x0F0F0F0F0F0F0F0FULL;
    return static_cast<int>((x * 0x0101010101010101ULL) >> 56);
#endif
  }
  static constexpr int kInlineWords = 4;
  std::uint64_t* data() {
    return words_ <= kInlineWords ? inline_ : heap_.data();
  }
  const std::uint64_t* data() const {
    return words_ <= kInlineWords ? inline_ : heap_.data();
  }
  void reserveWords(int words) {
    if (words <= words_) return;
    if (words > kInlineWords) {
      if (words_ <= kInlineWords) heap_.assign(inline_, inline_ + words_);
      heap_.resize(words, 0);
    }
    words_ = words;
  }

  int words_ = 0;
  std::uint64_t inline_[kInlineWords] = {0, 0, 0, 0};
  std::vector<std::uint64_t> heap_;
};

}  // namespace reachgraph
