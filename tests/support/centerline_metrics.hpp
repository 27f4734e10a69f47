#pragma once

// The library's skeleton metrics (geoskel/evaluate.hpp) applied to a synthetic shape's known
// centerline: the ground truth of the correctness tests and of the quality benchmark.

#include "geoskel/evaluate.hpp"
#include "geoskel/skeleton.hpp"
#include "support/centerline.hpp"

namespace geoskel::test {

using geoskel::format_score;
using geoskel::SkeletonScore;

/// The centerline as a Skeleton: same nodes, radii and parents, in the same order.
Skeleton to_skeleton(const Centerline& centerline);

/// geoskel::score_skeleton against the centerline, whose radii are the local radius r.
/// Throws std::invalid_argument when the truth is empty or has a non-positive radius (a
/// builder bug, unlike a user's reference, which the library accepts without radii).
SkeletonScore score_skeleton(const Skeleton& skeleton, const Centerline& truth);

}  // namespace geoskel::test
