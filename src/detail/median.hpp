#pragma once

#include <algorithm>
#include <vector>

namespace geoskel::detail {

/// The element of rank `rank` of the values (0 for none). Reorders them.
template <class T>
double element_of_rank(std::vector<T>& values, std::size_t rank) {
  if (values.empty()) return 0.0;
  const auto at = values.begin() + static_cast<std::ptrdiff_t>(rank);
  std::nth_element(values.begin(), at, values.end());
  return static_cast<double>(*at);
}

/// Median of the values (the lower middle one for an even count); 0 for none. Reorders them.
template <class T>
double median_in_place(std::vector<T>& values) {
  return values.empty() ? 0.0 : element_of_rank(values, (values.size() - 1) / 2);
}

/// Median of the values (the upper middle one for an even count); 0 for none. Reorders them.
template <class T>
double upper_median_in_place(std::vector<T>& values) {
  return element_of_rank(values, values.size() / 2);
}

}  // namespace geoskel::detail
