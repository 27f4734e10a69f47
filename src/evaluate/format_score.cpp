#include <cmath>
#include <cstdio>

#include "geoskel/evaluate.hpp"

namespace geoskel {

std::string format_score(const SkeletonScore& s) {
  const char* unit = s.in_reference_radii ? "r" : "u";
  char radius[32] = "n/a";
  if (!std::isnan(s.radius_error)) {
    std::snprintf(radius, sizeof radius, "%.1f%%", 100.0 * s.radius_error);
  }
  char line[360];
  std::snprintf(line, sizeof line,
                "mean %.3g%s p95 %.3g%s max %.3g%s coverage %.1f%% spurious %.1f%% branches "
                "%zu/%zu ends %zu/%zu branch-err %.3g%s radius-err %s",
                s.mean_distance_r, unit, s.p95_distance_r, unit, s.max_distance_r, unit,
                100.0 * s.coverage, 100.0 * s.spurious_share, s.branch_nodes, s.truth_branch_nodes,
                s.endpoints, s.truth_endpoints, s.branch_position_error_r, unit, radius);
  return line;
}

}  // namespace geoskel
