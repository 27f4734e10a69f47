#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

#include "detail/sorting_network.hpp"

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

/// The lower median of count <= N values (count > 0) through a padded network of N, on a copy
/// made by a loop of constant length, so that it stays in registers. The padding sorts after
/// every value, infinities included.
template <std::size_t N, class T>
double median_by_network(const T* values, std::size_t count) {
  constexpr T kPad = std::numeric_limits<T>::has_infinity ? std::numeric_limits<T>::infinity()
                                                          : std::numeric_limits<T>::max();
  T v[N];
  for (std::size_t i = 0; i < N; ++i) v[i] = i < count ? values[i] : kPad;
  sort_by_network<N>(v);
  return static_cast<double>(v[(count - 1) / 2]);
}

/// median_in_place, the same value, fast for up to 32 values (no NaN): by a sorting network
/// on a copy, leaving the values in their order; more are reordered.
template <class T>
double small_median_in_place(std::vector<T>& values) {
  const std::size_t count = values.size();
  if (count == 0) return 0.0;
  if (count <= 8) return median_by_network<8>(values.data(), count);
  if (count <= 16) return median_by_network<16>(values.data(), count);
  if (count <= 32) return median_by_network<32>(values.data(), count);
  return median_in_place(values);
}

}  // namespace geoskel::detail
