// k nearest neighbours of every point, a leaf of the Morton octree at a time.
//
// Written here rather than asked of nanoflann point by point: when every point is a query,
// the points of one leaf share their search. The leaf walks the tree once, nearest nodes
// first, and stops where no node can hold a nearer neighbour for any of its points; each point
// then scans only the leaves that can improve its own list. The tree is built from the Morton
// order in parallel, where nanoflann's build is serial, and the leaves are queried in
// parallel.

#include <algorithm>
#include <limits>
#include <memory>
#include <numeric>
#include <queue>
#include <span>
#include <utility>

#include "neighborhood/morton_octree.hpp"
#include "neighborhood/nearest_neighbor_lists.hpp"

namespace geoskel::detail {
namespace {

// Fails every comparison: a point's distance to itself is set to it, so it is never offered.
constexpr float kNever = std::numeric_limits<float>::quiet_NaN();

/// The k best (squared distance, input index) so far of one point, nearest first; ties in
/// distance go to the smaller index, so the list does not depend on the order of the scan.
class BestList {
 public:
  BestList(float* d2, std::uint32_t* id, std::size_t k) : d2_(d2), id_(id), k_(k) {
    std::fill(d2_, d2_ + k_, std::numeric_limits<float>::infinity());
    std::fill(id_, id_ + k_, std::numeric_limits<std::uint32_t>::max());
  }
  float worst() const { return d2_[k_ - 1]; }
  void offer(float d2, std::uint32_t id) {
    if (d2 > d2_[k_ - 1] || (d2 == d2_[k_ - 1] && id >= id_[k_ - 1])) return;
    std::size_t j = k_ - 1;
    while (j > 0 && (d2_[j - 1] > d2 || (d2_[j - 1] == d2 && id_[j - 1] > id))) {
      d2_[j] = d2_[j - 1];
      id_[j] = id_[j - 1];
      --j;
    }
    d2_[j] = d2;
    id_[j] = id;
  }

 private:
  float* d2_;
  std::uint32_t* id_;
  std::size_t k_;
};

/// Per-thread buffers of one leaf's search.
struct LeafSearch {
  std::vector<float> d2;
  std::vector<std::uint32_t> id;
  std::vector<BestList> lists;
  std::vector<float> scratch;                     // distances from one point to one leaf
  using Entry = std::pair<float, std::uint32_t>;  // (squared box distance, node)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
};

/// Offers the points of leaf `other` to the queried points that it can improve. The
/// distances to a whole leaf are computed first, in a loop the compiler vectorizes; the
/// branchy part then only sees the few that beat a list's worst.
void scan_leaf(const MortonOctree& tree, std::span<const std::uint32_t> slots,
               const MortonOctree::Node& other, LeafSearch& search) {
  const std::uint32_t other_size = other.end - other.begin;
  search.scratch.resize(other_size);
  float* d2 = search.scratch.data();
  const float* ox = tree.x.data() + other.begin;
  const float* oy = tree.y.data() + other.begin;
  const float* oz = tree.z.data() + other.begin;
  for (std::size_t query = 0; query < slots.size(); ++query) {
    const std::uint32_t p = slots[query];
    BestList& best = search.lists[query];
    const float px = tree.x[p];
    const float py = tree.y[p];
    const float pz = tree.z[p];
    if (squared_distance(other.box, px, py, pz) > best.worst()) continue;
#pragma omp simd
    for (std::uint32_t j = 0; j < other_size; ++j) {
      const float dx = ox[j] - px;
      const float dy = oy[j] - py;
      const float dz = oz[j] - pz;
      d2[j] = dx * dx + dy * dy + dz * dz;
    }
    if (p >= other.begin && p < other.end) d2[p - other.begin] = kNever;  // itself
    for (std::uint32_t j = 0; j < other_size; ++j) {
      if (d2[j] <= best.worst()) best.offer(d2[j], tree.order[other.begin + j]);
    }
  }
}

float worst_of(const std::vector<BestList>& lists) {
  float worst = 0.0F;
  for (const BestList& list : lists) worst = std::max(worst, list.worst());
  return worst;
}

/// The k nearest of the points `slots` of leaf `leaf_index` (all of them or some), written
/// to rows row_of(q) of `out`, q the query's position in `slots`.
template <class RowOf>
void search_leaf(const MortonOctree& tree, std::uint32_t leaf_index,
                 std::span<const std::uint32_t> slots, std::size_t k, const RowOf& row_of,
                 LeafSearch& search, std::uint32_t* out) {
  const MortonOctree::Node& leaf = tree.nodes[leaf_index];
  const std::size_t size = slots.size();
  search.d2.resize(size * k);
  search.id.resize(size * k);
  search.lists.clear();
  for (std::size_t p = 0; p < size; ++p)
    search.lists.emplace_back(search.d2.data() + p * k, search.id.data() + p * k, k);
  // The leaf's own points first: most neighbours are there, and the bound they give prunes
  // the walk from its start. Then nodes nearest the leaf first; once the nearest left is
  // farther than every list's k-th neighbour so far, no node left can change any list.
  scan_leaf(tree, slots, leaf, search);
  float bound = worst_of(search.lists);
  search.queue = {};
  search.queue.emplace(0.0F, 0u);
  while (!search.queue.empty()) {
    const auto [key, index] = search.queue.top();
    search.queue.pop();
    if (key > bound) break;
    const MortonOctree::Node& node = tree.nodes[index];
    if (index == leaf_index) continue;
    if (node.child_count == 0) {
      scan_leaf(tree, slots, node, search);
      bound = worst_of(search.lists);
      continue;
    }
    for (std::uint32_t c = 0; c < node.child_count; ++c) {
      const std::uint32_t child = node.first_child + c;
      const float gap = squared_distance(leaf.box, tree.nodes[child].box);
      if (gap <= bound) search.queue.emplace(gap, child);
    }
  }
  for (std::size_t p = 0; p < size; ++p) {
    std::uint32_t* row = out + static_cast<std::size_t>(row_of(p)) * k;
    const std::uint32_t self = tree.order[slots[p]];
    for (std::size_t j = 0; j < k; ++j) {
      const std::uint32_t id = search.id[p * k + j];
      // Only when k >= the cloud's size, which the callers never ask for: pad with self.
      row[j] = id == std::numeric_limits<std::uint32_t>::max() ? self : id;
    }
  }
}

}  // namespace

NearestNeighborLists find_nearest_neighbors(const PointCloud& cloud, std::size_t k) {
  NearestNeighborLists lists;
  lists.row_length = k;
  const std::size_t n = cloud.size();
  lists.indices.resize(n * k);  // every row is written below
  if (n == 0 || k == 0) return lists;
  auto tree =
      std::make_shared<const MortonOctree>(build_morton_octree(cloud.points, kNeighborLeafSize));
  const auto leaf_count = static_cast<std::int64_t>(tree->leaves.size());
#pragma omp parallel
  {
    LeafSearch search;
    std::vector<std::uint32_t> slots;
    // Leaves differ in cost (dense spots, duplicates); each writes only its own rows, so the
    // result does not depend on which thread takes which.
#pragma omp for schedule(dynamic, 64)
    for (std::int64_t s = 0; s < leaf_count; ++s) {
      const std::uint32_t leaf = tree->leaves[static_cast<std::size_t>(s)];
      slots.resize(tree->nodes[leaf].end - tree->nodes[leaf].begin);
      std::iota(slots.begin(), slots.end(), tree->nodes[leaf].begin);
      search_leaf(
          *tree, leaf, slots, k, [&](std::size_t q) { return tree->order[slots[q]]; }, search,
          lists.indices.data());
    }
  }
  lists.index = std::move(tree);
  return lists;
}

NearestNeighborLists find_nearest_neighbors_of(const MortonOctree& tree,
                                               std::span<const std::uint32_t> queries,
                                               std::size_t k) {
  NearestNeighborLists lists;
  lists.row_length = k;
  lists.indices.resize(queries.size() * k);  // every query's row is written below
  if (queries.empty() || k == 0) return lists;
  // The queries by sorted slot, each with its row, then cut at the leaves' boundaries.
  std::vector<std::uint32_t> slot_of_input(tree.size());
  for (std::size_t slot = 0; slot < tree.size(); ++slot)
    slot_of_input[tree.order[slot]] = static_cast<std::uint32_t>(slot);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> by_slot(queries.size());  // (slot, row)
  for (std::size_t row = 0; row < queries.size(); ++row)
    by_slot[row] = {slot_of_input[queries[row]], static_cast<std::uint32_t>(row)};
  std::sort(by_slot.begin(), by_slot.end());
  std::vector<std::uint32_t> group_leaf;
  std::vector<std::size_t> group_start;
  std::size_t next = 0;
  for (std::uint32_t leaf : tree.leaves) {
    const std::size_t start = next;
    while (next < by_slot.size() && by_slot[next].first < tree.nodes[leaf].end) ++next;
    if (next > start) {
      group_leaf.push_back(leaf);
      group_start.push_back(start);
    }
  }
  group_start.push_back(by_slot.size());
  const auto group_count = static_cast<std::int64_t>(group_leaf.size());
#pragma omp parallel
  {
    LeafSearch search;
    std::vector<std::uint32_t> slots;
#pragma omp for schedule(dynamic, 16)
    for (std::int64_t g = 0; g < group_count; ++g) {
      const auto group = static_cast<std::size_t>(g);
      slots.clear();
      for (std::size_t q = group_start[group]; q < group_start[group + 1]; ++q)
        slots.push_back(by_slot[q].first);
      const std::size_t first = group_start[group];
      search_leaf(
          tree, group_leaf[group], slots, k,
          [&](std::size_t q) { return by_slot[first + q].second; }, search, lists.indices.data());
    }
  }
  return lists;
}

}  // namespace geoskel::detail
