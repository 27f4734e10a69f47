#pragma once

// Per-case rows and the per-configuration summary against the targets.

#include <string>
#include <vector>

#include "geoskel/evaluate.hpp"
#include "text_table.hpp"

namespace geoskel::bench {

/// One scored run of one configuration on one case.
struct CaseScore {
  std::string shape;
  std::string condition;
  std::size_t points = 0;
  SkeletonScore score;
  double seconds = 0.0;
  bool clean = false;  ///< the radius target applies
  std::string error;   ///< the library's message when extraction failed
};

/// The header of a per-case table (shape, condition, points, metrics, seconds).
std::vector<std::string> case_header();

/// Cells of one row, matching case_header().
std::vector<std::string> case_cells(const CaseScore& c);

/// The summary of every configuration side by side, one line per metric with its target and
/// pass/fail, then the worst cases in the notes. names[i] labels scores[i].
TextTable summary_table(const std::vector<std::string>& names,
                        const std::vector<std::vector<CaseScore>>& scores);

}  // namespace geoskel::bench
