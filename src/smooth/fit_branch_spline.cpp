// P-spline fit: least squares on a cubic B-spline basis plus a difference penalty.
//
// Written here rather than taken from a library: Eigen (used for the solve) has no smoothing
// spline; GSL's B-splines (gsl_bspline + gsl_multifit) would do, but GSL is GPL and would bind
// every user of the library to it; and the fit is a banded normal-equation system a few dozen
// unknowns wide, a few lines on top of Eigen's sparse Cholesky.

#include "smooth/fit_branch_spline.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <array>
#include <cmath>

namespace geoskel::detail {
namespace {

/// The four uniform cubic B-spline weights at local coordinate x in [0, 1] of a knot span.
std::array<double, 4> cubic_weights(double x) {
  const double x2 = x * x;
  const double x3 = x2 * x;
  return {(1 - x) * (1 - x) * (1 - x) / 6.0, (3 * x3 - 6 * x2 + 4) / 6.0,
          (-3 * x3 + 3 * x2 + 3 * x + 1) / 6.0, x3 / 6.0};
}

/// Knot span and local coordinate of parameter t on `spans` spans of width h.
std::pair<int, double> locate(double t, double h, int spans) {
  const double u = std::clamp(t / h, 0.0, static_cast<double>(spans));
  const int span = std::min(static_cast<int>(u), spans - 1);
  return {span, u - span};
}

/// The weight that holds the ends: large against the unit weight of the other samples, small
/// enough that the normal equations stay well conditioned in double precision.
constexpr double kEndWeight = 1e4;

}  // namespace

std::vector<double> fit_and_evaluate_spline(const std::vector<double>& t,
                                            const std::vector<double>& y, double knot_spacing,
                                            double penalty, const std::vector<double>& at) {
  const double length = t.back();
  const int spans = std::max(1, static_cast<int>(std::ceil(length / knot_spacing)));
  const double h = length / spans;
  const int unknowns = spans + 3;

  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(unknowns);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double weight = (i == 0 || i + 1 == t.size()) ? kEndWeight : 1.0;
    const auto [span, x] = locate(t[i], h, spans);
    const std::array<double, 4> b = cubic_weights(x);
    for (int r = 0; r < 4; ++r) {
      rhs[span + r] += weight * b[r] * y[i];
      for (int c = 0; c < 4; ++c) entries.emplace_back(span + r, span + c, weight * b[r] * b[c]);
    }
  }
  // Second differences of neighbouring coefficients: (1, -2, 1) rows, as D^T D.
  constexpr std::array<double, 3> kDifference = {1.0, -2.0, 1.0};
  for (int row = 0; row + 2 < unknowns; ++row) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c)
        entries.emplace_back(row + r, row + c, penalty * kDifference[r] * kDifference[c]);
    }
  }
  Eigen::SparseMatrix<double> normal(unknowns, unknowns);
  normal.setFromTriplets(entries.begin(), entries.end());
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(normal);
  if (solver.info() != Eigen::Success) return {};
  const Eigen::VectorXd coefficients = solver.solve(rhs);
  if (solver.info() != Eigen::Success) return {};

  std::vector<double> fitted(at.size());
  for (std::size_t i = 0; i < at.size(); ++i) {
    const auto [span, x] = locate(at[i], h, spans);
    const std::array<double, 4> b = cubic_weights(x);
    double value = 0.0;
    for (int r = 0; r < 4; ++r) value += b[r] * coefficients[span + r];
    fitted[i] = value;
  }
  return fitted;
}

}  // namespace geoskel::detail
