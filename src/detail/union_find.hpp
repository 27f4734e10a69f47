#pragma once

// Disjoint sets with path halving and union by index: the smaller root wins, so the
// representative of a set is its smallest member and labels never depend on union order.

#include <cstdint>
#include <numeric>
#include <vector>

namespace geoskel::detail {

class UnionFind {
 public:
  explicit UnionFind(std::size_t size) : parent_(size) {
    std::iota(parent_.begin(), parent_.end(), std::uint32_t{0});
  }

  std::uint32_t find(std::uint32_t x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }

  /// Returns true when a and b were in different sets.
  bool unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    if (a < b) {
      parent_[b] = a;
    } else {
      parent_[a] = b;
    }
    return true;
  }

  /// Dense labels 0.. numbered in order of each set's smallest member.
  std::vector<std::uint32_t> labels(std::uint32_t& count) {
    std::vector<std::uint32_t> label(parent_.size());
    count = 0;
    for (std::size_t i = 0; i < parent_.size(); ++i) {
      const std::uint32_t root = find(static_cast<std::uint32_t>(i));
      label[i] = root == i ? count++ : label[root];
    }
    return label;
  }

 private:
  std::vector<std::uint32_t> parent_;
};

}  // namespace geoskel::detail
