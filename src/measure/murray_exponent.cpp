// Murray's law exponent of a junction: parent^x = sum of children^x.

#include <cmath>
#include <limits>

#include "geoskel/stats.hpp"

namespace geoskel {

double murray_exponent(double parent_radius, const std::vector<double>& child_radii) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const auto usable = [](double r) { return r > 0.0 && std::isfinite(r); };
  if (child_radii.size() < 2 || !usable(parent_radius)) return nan;
  for (const double r : child_radii) {
    if (!usable(r) || r >= parent_radius) return nan;
  }
  // f(x) = sum (r_c / r_p)^x - 1 falls strictly from (children - 1) > 0 at x = 0 towards -1:
  // one root, bracketed once f turns negative.
  const auto f = [&](double x) {
    double sum = -1.0;
    for (const double r : child_radii) sum += std::pow(r / parent_radius, x);
    return sum;
  };
  double low = 0.0;
  double high = 1.0;
  while (f(high) > 0.0) {
    low = high;
    high *= 2.0;
    if (high > 1e6) return nan;  // children within rounding of the parent's radius
  }
  while (high - low > 1e-10 * high) {
    const double middle = 0.5 * (low + high);
    (f(middle) > 0.0 ? low : high) = middle;
  }
  return 0.5 * (low + high);
}

}  // namespace geoskel
