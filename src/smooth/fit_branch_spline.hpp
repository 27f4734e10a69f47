#pragma once

// A penalised cubic B-spline (Eilers & Marx's P-spline) fitted to samples along one branch.

#include <vector>

namespace geoskel::detail {

/// Samples y(t) at increasing parameters t (t.front() = 0, t.back() = length > 0), fitted with
/// cubic B-splines on uniform knots about `knot_spacing` apart and a second-difference penalty
/// of weight `penalty`. The first and last samples are held (weighted so the curve passes
/// through them within round-off). Returns the fitted curve at `at`, or an empty vector when the
/// normal equations cannot be solved (they are positive definite by construction; the caller
/// then interpolates).
std::vector<double> fit_and_evaluate_spline(const std::vector<double>& t,
                                            const std::vector<double>& y, double knot_spacing,
                                            double penalty, const std::vector<double>& at);

}  // namespace geoskel::detail
