// The level sets near a closed tip are the shrinking rings of its end cap, whose centroids run
// on past the centre of the cap (where the medial axis ends) to the surface itself. Those nodes
// are recognised by their radius, well below the radius of the branch just before them.

#include <algorithm>

#include "detail/median.hpp"
#include "geoskel/refine_skeleton.hpp"
#include "refine/skeleton_children.hpp"

namespace geoskel {
namespace {

/// The nodes of the end run starting at `tip` and moving along the curve (up through parents
/// from a leaf, down through the only child from a root) until a branch node or `max_length`.
std::vector<std::size_t> end_run(const Skeleton& skeleton, const detail::SkeletonChildren& kids,
                                 std::size_t tip, double max_length) {
  const bool upward = kids.count(tip) == 0;
  std::vector<std::size_t> run{tip};
  double length = 0.0;
  for (std::size_t at = tip;;) {
    std::size_t next = 0;
    if (upward) {
      if (skeleton.nodes[at].parent < 0) break;
      next = static_cast<std::size_t>(skeleton.nodes[at].parent);
    } else {
      if (kids.count(at) != 1) break;
      next = kids.of(at)[0];
    }
    if (kids.count(next) != 1) break;  // a branch node (or, downward, a tip) ends the run
    length += distance(skeleton.nodes[at].position, skeleton.nodes[next].position);
    if (length > max_length) break;
    run.push_back(next);
    at = next;
  }
  return run;
}

/// Marks the cap nodes at one end: from the end inward, while the radius stays below `ratio`
/// times the median radius of the run's inner half.
void mark_cap(const Skeleton& skeleton, const std::vector<std::size_t>& run, double ratio,
              std::vector<bool>& keep) {
  if (run.size() < 6) return;
  std::vector<double> inner;
  for (std::size_t k = run.size() / 2; k < run.size(); ++k)
    inner.push_back(skeleton.nodes[run[k]].radius);
  const double reference = detail::upper_median_in_place(inner);
  for (std::size_t k = 0; k < run.size() / 2; ++k) {
    if (skeleton.nodes[run[k]].radius >= ratio * reference) break;
    keep[run[k]] = false;
  }
}

}  // namespace

std::vector<std::int32_t> trim_tip_caps(Skeleton& skeleton, double ratio) {
  std::vector<bool> keep(skeleton.size(), true);
  const detail::SkeletonChildren kids(skeleton);
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    const bool leaf = kids.count(i) == 0 && skeleton.nodes[i].parent >= 0;
    const bool root_end = kids.count(i) == 1 && skeleton.nodes[i].parent < 0;
    if (!leaf && !root_end) continue;
    // Look about four radii in: far enough to see the branch's own radius past the cap.
    std::vector<double> radii;
    for (std::size_t k : end_run(skeleton, kids, i, 1e300))
      radii.push_back(skeleton.nodes[k].radius);
    mark_cap(skeleton, end_run(skeleton, kids, i, 4.0 * detail::upper_median_in_place(radii)),
             ratio, keep);
  }
  return keep_nodes(skeleton, keep);
}

}  // namespace geoskel
