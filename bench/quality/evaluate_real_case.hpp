#pragma once

// One real scan against its reference skeleton.

#include <string>

#include "configurations.hpp"
#include "score_rows.hpp"

namespace geoskel::bench {

struct RealCase {
  std::string dataset;
  std::string variant;
  PointCloud cloud;
  Skeleton reference;
  double scale = 0.0;  ///< r for a reference without radii; 0 uses the reference's radii
  SourceSpec source;   ///< where the extraction starts (a tree's base)
};

/// Extracts with the configuration (its source replaced by the case's) and scores.
CaseScore evaluate_real_case(const RealCase& c, const Configuration& config);

}  // namespace geoskel::bench
