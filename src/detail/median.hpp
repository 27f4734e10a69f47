#pragma once

#include <algorithm>
#include <vector>

namespace geoskel::detail {

/// Median of the values (the lower middle one for an even count); 0 for none. Reorders them.
inline double median_in_place(std::vector<double>& values) {
  if (values.empty()) return 0.0;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>((values.size() - 1) / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

}  // namespace geoskel::detail
