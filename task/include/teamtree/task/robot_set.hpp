#pragma once
// A set of robots of one team, by robot index: a bit each, so that counting the members of
// two sets below an index (a robot's place among its idle, able teammates) costs a popcount a
// 64 robots instead of a test a robot.

#include <bitset>
#include <cstdint>
#include <initializer_list>
#include <vector>

namespace teamtree::task {

class robot_set {
 public:
  robot_set() = default;
  robot_set(std::initializer_list<bool> members) {
    assign(members.size(), false);
    std::size_t i = 0;
    for (bool m : members) set(i++, m);
  }
  /// `n` robots, all in the set or none.
  void assign(std::size_t n, bool member) {
    size_ = n;
    words_.assign((n + 63) / 64, member ? ~std::uint64_t{0} : 0);
    trim();
  }
  std::size_t size() const { return size_; }
  bool operator[](std::size_t i) const { return i < size_ && (words_[i / 64] >> (i % 64)) & 1; }
  void set(std::size_t i, bool member) {
    if (i >= size_) return;
    auto bit = std::uint64_t{1} << (i % 64);
    if (member)
      words_[i / 64] |= bit;
    else
      words_[i / 64] &= ~bit;
  }
  /// How many robots below index `end` are in this set and in `other` (null: in this set).
  std::size_t count_below(std::size_t end, const robot_set* other = nullptr) const {
    if (end > size_) end = size_;
    std::size_t n = 0;
    for (std::size_t w = 0; w * 64 < end; ++w) {
      std::uint64_t x = words_[w];
      if (other) x &= w < other->words_.size() ? other->words_[w] : 0;
      if (end - w * 64 < 64) x &= (std::uint64_t{1} << (end - w * 64)) - 1;
      n += std::bitset<64>(x).count();
    }
    return n;
  }
  /// Calls f(r) for each robot r in this set and in `other` (null: in this set), in order.
  template <class F>
  void for_each(const robot_set* other, F f) const {
    for (std::size_t w = 0; w < words_.size(); ++w) {
      std::uint64_t x = words_[w];
      if (other) x &= w < other->words_.size() ? other->words_[w] : 0;
      while (x) {
        int b = __builtin_ctzll(x);
        f(w * 64 + static_cast<std::size_t>(b));
        x &= x - 1;
      }
    }
  }

 private:
  void trim() {
    if (size_ % 64 && !words_.empty()) words_.back() &= (std::uint64_t{1} << (size_ % 64)) - 1;
  }
  std::size_t size_ = 0;
  std::vector<std::uint64_t> words_;
};

}  // namespace teamtree::task
