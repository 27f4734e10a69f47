#pragma once

// The paper's claim that the skeleton does not depend on the source point, measured: three
// runs from the tips of different branches, compared with each other.

#include <vector>

#include "configurations.hpp"
#include "synthetic_suite.hpp"
#include "text_table.hpp"

namespace geoskel::bench {

/// For each shape (clean, 20k points; 10k when quick) and configuration: the largest mean
/// distance between two of the three skeletons (each scored against the other, in the truth's
/// local radius) and whether their branch and endpoint counts agree. Target: <= 0.25 r, same
/// topology.
TextTable source_invariance_table(const std::vector<SuiteShape>& shapes,
                                  const std::vector<Configuration>& configurations, bool quick);

}  // namespace geoskel::bench
