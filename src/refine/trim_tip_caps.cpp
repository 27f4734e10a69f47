// The level sets near a closed tip are the shrinking rings of its end cap, whose centroids run
// on past the centre of the cap (where the medial axis ends) to the surface itself. Those nodes
// are recognised by their radius, well below the radius of the branch just before them.

#include <algorithm>

#include "detail/median.hpp"
#include "geoskel/refine_skeleton.hpp"
#include "refine/skeleton_children.hpp"
#include "refine/skeleton_runs.hpp"

namespace geoskel {
namespace {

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
    if (!detail::is_curve_end(skeleton, i, kids.count(i))) continue;
    // Look about four radii in: far enough to see the branch's own radius past the cap.
    const double branch_radius =
        detail::median_radius(skeleton, detail::end_run(skeleton, kids, i, 1e300));
    mark_cap(skeleton, detail::end_run(skeleton, kids, i, 4.0 * branch_radius), ratio, keep);
  }
  return keep_nodes(skeleton, keep);
}

}  // namespace geoskel
