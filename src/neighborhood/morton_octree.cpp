// The octree of a cloud from its Morton order: a cell at depth d is the run of sorted points
// that share the code's top 3d bits, so its children are found by binary search in the run.

#include "neighborhood/morton_octree.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <utility>

#include "detail/bounding_box.hpp"
#include "detail/spatial_order.hpp"

namespace geoskel::detail {
namespace {

void centre_coordinates(std::span<const Vec3> points, const Bounds& box, MortonOctree& tree) {
  const Vec3 centre = (box.low + box.high) * 0.5;
  const std::size_t count = points.size();
  tree.x.resize(count);
  tree.y.resize(count);
  tree.z.resize(count);
  const auto signed_count = static_cast<std::int64_t>(count);
#pragma omp parallel for schedule(static)
  for (std::int64_t s = 0; s < signed_count; ++s) {
    const auto k = static_cast<std::size_t>(s);
    const Vec3& p = points[tree.order[k]];
    tree.x[k] = static_cast<float>(p.x - centre.x);
    tree.y[k] = static_cast<float>(p.y - centre.y);
    tree.z[k] = static_cast<float>(p.z - centre.z);
  }
}

/// Splits node `index` (at `depth`) into its non-empty children, depth first, so that the
/// leaves come out in Morton order.
void split(MortonOctree& tree, const std::vector<std::uint64_t>& sorted_codes, std::uint32_t index,
           int depth, std::size_t leaf_size) {
  const std::uint32_t begin = tree.nodes[index].begin;
  const std::uint32_t end = tree.nodes[index].end;
  if (end - begin <= leaf_size || depth == kMortonBits) {
    tree.leaves.push_back(index);
    return;
  }
  const int shift = 3 * (kMortonBits - depth - 1);
  auto digit = [&](std::uint32_t slot) { return (sorted_codes[slot] >> shift) & 7u; };
  const auto first_child = static_cast<std::uint32_t>(tree.nodes.size());
  std::uint32_t child_begin = begin;
  while (child_begin < end) {
    const std::uint64_t d = digit(child_begin);
    std::uint32_t low = child_begin;
    std::uint32_t high = end;
    while (low < high) {  // first slot with a larger digit
      const std::uint32_t mid = low + (high - low) / 2;
      if (digit(mid) <= d) {
        low = mid + 1;
      } else {
        high = mid;
      }
    }
    MortonOctree::Node child;
    child.begin = child_begin;
    child.end = low;
    tree.nodes.push_back(child);
    child_begin = low;
  }
  const auto child_count = static_cast<std::uint32_t>(tree.nodes.size()) - first_child;
  tree.nodes[index].first_child = first_child;
  tree.nodes[index].child_count = child_count;
  for (std::uint32_t c = 0; c < child_count; ++c)
    split(tree, sorted_codes, first_child + c, depth + 1, leaf_size);
}

FloatBox box_of_points(const MortonOctree& tree, std::uint32_t begin, std::uint32_t end) {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  FloatBox box{{kInf, kInf, kInf}, {-kInf, -kInf, -kInf}};
  for (std::uint32_t k = begin; k < end; ++k) {
    const float p[3] = {tree.x[k], tree.y[k], tree.z[k]};
    for (int axis = 0; axis < 3; ++axis) {
      box.low[axis] = std::min(box.low[axis], p[axis]);
      box.high[axis] = std::max(box.high[axis], p[axis]);
    }
  }
  return box;
}

void compute_boxes(MortonOctree& tree) {
  const auto leaf_count = static_cast<std::int64_t>(tree.leaves.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t s = 0; s < leaf_count; ++s) {
    MortonOctree::Node& leaf = tree.nodes[tree.leaves[static_cast<std::size_t>(s)]];
    leaf.box = box_of_points(tree, leaf.begin, leaf.end);
  }
  // Children come after their parent, so one backward sweep sees every child first.
  for (std::size_t i = tree.nodes.size(); i-- > 0;) {
    MortonOctree::Node& node = tree.nodes[i];
    if (node.child_count == 0) continue;
    node.box = tree.nodes[node.first_child].box;
    for (std::uint32_t c = 1; c < node.child_count; ++c) {
      const FloatBox& child = tree.nodes[node.first_child + c].box;
      for (int axis = 0; axis < 3; ++axis) {
        node.box.low[axis] = std::min(node.box.low[axis], child.low[axis]);
        node.box.high[axis] = std::max(node.box.high[axis], child.high[axis]);
      }
    }
  }
}

}  // namespace

MortonOctree build_morton_octree(std::span<const Vec3> points, std::size_t leaf_size) {
  MortonOctree tree;
  const Bounds box = bounding_box(points);
  std::vector<std::uint64_t> sorted_codes = morton_codes(points, box);
  if (std::is_sorted(sorted_codes.begin(), sorted_codes.end())) {
    // The pipeline's points are along the curve already: nothing to sort, no code moves.
    tree.order.resize(sorted_codes.size());
    std::iota(tree.order.begin(), tree.order.end(), std::uint32_t{0});
  } else {
    tree.order = order_by_code(sorted_codes);
    std::vector<std::uint64_t> moved(sorted_codes.size());
    for (std::size_t k = 0; k < moved.size(); ++k) moved[k] = sorted_codes[tree.order[k]];
    sorted_codes = std::move(moved);
  }
  centre_coordinates(points, box, tree);
  MortonOctree::Node root;
  root.end = static_cast<std::uint32_t>(points.size());
  tree.nodes.push_back(root);
  if (!points.empty()) split(tree, sorted_codes, 0, 0, std::max<std::size_t>(leaf_size, 1));
  compute_boxes(tree);
  return tree;
}

}  // namespace geoskel::detail
