#pragma once

// Children lists of a skeleton in compressed rows, for walks down the tree.

#include <cstdint>
#include <span>
#include <vector>

#include "detail/grouped_indices.hpp"
#include "geoskel/skeleton.hpp"

namespace geoskel::detail {

class SkeletonChildren {
 public:
  explicit SkeletonChildren(const Skeleton& skeleton)
      : children_(skeleton.size(), skeleton.size(),
                  [&skeleton](std::size_t i) { return std::int64_t{skeleton.nodes[i].parent}; }) {}

  std::span<const std::uint32_t> of(std::size_t node) const { return children_.of(node); }
  std::size_t count(std::size_t node) const { return children_.count(node); }

 private:
  GroupedIndices children_;
};

}  // namespace geoskel::detail
