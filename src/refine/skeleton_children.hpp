#pragma once

// Children lists of a skeleton in compressed rows, for walks down the tree.

#include <cstdint>
#include <span>
#include <vector>

#include "geoskel/skeleton.hpp"

namespace geoskel::detail {

class SkeletonChildren {
 public:
  explicit SkeletonChildren(const Skeleton& skeleton) : start_(skeleton.size() + 1, 0) {
    for (const SkeletonNode& node : skeleton.nodes) {
      if (node.parent >= 0) ++start_[static_cast<std::size_t>(node.parent) + 1];
    }
    for (std::size_t i = 0; i < skeleton.size(); ++i) start_[i + 1] += start_[i];
    list_.resize(start_.back());
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < skeleton.size(); ++i) {
      const std::int32_t parent = skeleton.nodes[i].parent;
      if (parent >= 0)
        list_[fill[static_cast<std::size_t>(parent)]++] = static_cast<std::uint32_t>(i);
    }
  }

  std::span<const std::uint32_t> of(std::size_t node) const {
    return {list_.data() + start_[node], start_[node + 1] - start_[node]};
  }
  std::size_t count(std::size_t node) const { return start_[node + 1] - start_[node]; }

 private:
  std::vector<std::uint32_t> start_;
  std::vector<std::uint32_t> list_;
};

}  // namespace geoskel::detail
