#pragma once

// The two configurations the benchmark compares, and one timed extraction.

#include <string>
#include <vector>

#include "geoskel/params.hpp"
#include "geoskel/point_cloud.hpp"
#include "geoskel/skeleton.hpp"

namespace geoskel::bench {

struct Configuration {
  std::string name;
  Params params;
};

/// "default" (Params{}) and "paper" (apply_paper_method on Params{}), in that order.
std::vector<Configuration> configurations();
/// "preset tree", "preset vessel", "preset scan": each apply_preset on Params{}.
std::vector<Configuration> preset_configurations();

/// A skeleton with its wall time; error holds the library's message when it threw (the
/// skeleton is then empty and scores as infinitely far).
struct TimedSkeleton {
  Skeleton skeleton;
  double seconds = 0.0;
  std::string error;
};

TimedSkeleton extract_timed(const PointCloud& cloud, const Params& params);

}  // namespace geoskel::bench
