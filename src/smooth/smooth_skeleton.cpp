// Each branch replaced by a smoothing spline, resampled at a fixed spacing.

#include "geoskel/smooth_skeleton.hpp"

#include <algorithm>
#include <cmath>

#include "geoskel/branches.hpp"
#include "geoskel/error.hpp"
#include "smooth/fit_branch_spline.hpp"

namespace geoskel {
namespace {

/// Samples of one branch: positions, radii, levels and arc-length parameters.
struct BranchSamples {
  std::vector<double> t;
  std::vector<double> x, y, z, radius;
};

BranchSamples samples_of(const Skeleton& skeleton, const Branch& branch) {
  BranchSamples s;
  for (std::size_t i = 0; i < branch.nodes.size(); ++i) {
    const SkeletonNode& node = skeleton.nodes[branch.nodes[i]];
    const double step =
        i == 0 ? 0.0 : distance(node.position, skeleton.nodes[branch.nodes[i - 1]].position);
    s.t.push_back(i == 0 ? 0.0 : s.t.back() + step);
    s.x.push_back(node.position.x);
    s.y.push_back(node.position.y);
    s.z.push_back(node.position.z);
    s.radius.push_back(node.radius);
  }
  return s;
}

/// y(t) by straight interpolation between samples, for branches too short to fit.
std::vector<double> interpolate(const std::vector<double>& t, const std::vector<double>& y,
                                const std::vector<double>& at) {
  std::vector<double> out(at.size());
  for (std::size_t i = 0; i < at.size(); ++i) {
    const auto upper = std::upper_bound(t.begin(), t.end(), at[i]);
    const std::size_t hi = std::min<std::size_t>(upper - t.begin(), t.size() - 1);
    const std::size_t lo = hi == 0 ? 0 : hi - 1;
    const double span = t[hi] - t[lo];
    const double w = span > 0.0 ? std::clamp((at[i] - t[lo]) / span, 0.0, 1.0) : 0.0;
    out[i] = (1 - w) * y[lo] + w * y[hi];
  }
  return out;
}

/// Fits or interpolates one coordinate of a branch at the resampling parameters.
class BranchCurve {
 public:
  BranchCurve(const BranchSamples& samples, const std::vector<double>& at)
      : samples_(samples), at_(at) {
    const std::size_t n = samples.t.size();
    const double length = samples.t.back();
    fit_ = n >= 4 && length > 0.0;
    if (!fit_) return;
    double mean_radius = 0.0;
    for (const double r : samples.radius) mean_radius += r / static_cast<double>(n);
    const double node_spacing = length / static_cast<double>(n - 1);
    // Knots about a diameter apart, never closer than the nodes themselves.
    knot_spacing_ = std::max(2.0 * mean_radius, node_spacing);
    // The knots alone set the smoothing; a light penalty only keeps a span without samples (a
    // gap between centroids) defined. A penalty strong enough to smooth flattens bends: it
    // pulled a half torus's axis 0.2 r inward.
    penalty_ = 1e-3;
  }

  std::vector<double> operator()(const std::vector<double>& y) const {
    if (fit_) {
      std::vector<double> fitted =
          detail::fit_and_evaluate_spline(samples_.t, y, knot_spacing_, penalty_, at_);
      if (!fitted.empty()) return fitted;
    }
    return interpolate(samples_.t, y, at_);
  }

 private:
  const BranchSamples& samples_;
  const std::vector<double>& at_;
  bool fit_ = false;
  double knot_spacing_ = 0.0;
  double penalty_ = 0.0;
};

/// Evenly spaced parameters over [0, length], `count` intervals, ends included.
std::vector<double> even_parameters(double length, std::size_t count) {
  std::vector<double> at(count + 1);
  for (std::size_t k = 0; k <= count; ++k)
    at[k] = length * static_cast<double>(k) / static_cast<double>(count);
  return at;
}

/// The fitted branch as a dense polyline: positions, radii and the arc length along it.
struct DenseCurve {
  std::vector<double> x, y, z, radius, arc;
};

/// Fits the branch and evaluates it finely enough that its polyline length is its length.
DenseCurve fit_dense_curve(const BranchSamples& samples, double spacing) {
  const double length = samples.t.back();
  const std::size_t count = std::max<std::size_t>(
      4 * samples.t.size(), static_cast<std::size_t>(std::ceil(4.0 * length / spacing)));
  const std::vector<double> at = even_parameters(length, count);
  const BranchCurve curve(samples, at);
  DenseCurve dense{curve(samples.x), curve(samples.y), curve(samples.z), curve(samples.radius),
                   std::vector<double>(at.size(), 0.0)};
  for (std::size_t k = 1; k < at.size(); ++k) {
    const Vec3 step{dense.x[k] - dense.x[k - 1], dense.y[k] - dense.y[k - 1],
                    dense.z[k] - dense.z[k - 1]};
    dense.arc[k] = dense.arc[k - 1] + norm(step);
  }
  return dense;
}

class SkeletonSmoother {
 public:
  SkeletonSmoother(const Skeleton& skeleton, double spacing)
      : old_(skeleton), spacing_(spacing), new_of_old_(skeleton.size(), -1) {}

  Skeleton run() {
    for (const Branch& branch : split_into_branches(old_)) add_branch(branch);
    return std::move(smoothed_);
  }

  std::vector<std::int32_t> node_map() const { return new_of_old_; }

 private:
  void add_branch(const Branch& branch) {
    const std::uint32_t first = branch.nodes.front();
    const std::uint32_t last = branch.nodes.back();
    if (new_of_old_[first] < 0) new_of_old_[first] = add_node(old_.nodes[first], -1);
    if (branch.nodes.size() == 1) return;

    // Resampled by the length of the fitted curve, not of the centroid polyline: scatter
    // lengthens the polyline, the fit does not.
    const BranchSamples samples = samples_of(old_, branch);
    const DenseCurve dense = fit_dense_curve(samples, spacing_);
    const double fitted_length = dense.arc.back();
    const auto segments =
        static_cast<std::size_t>(std::max(1.0, std::round(fitted_length / spacing_)));
    const std::vector<double> at = even_parameters(fitted_length, segments);
    const std::vector<double> x = interpolate(dense.arc, dense.x, at),
                              y = interpolate(dense.arc, dense.y, at),
                              z = interpolate(dense.arc, dense.z, at),
                              r = interpolate(dense.arc, dense.radius, at);
    // Arc length of the fit at each resampled node, mapped back to the centroids' parameter,
    // so that levels and point labels go to the nearest node along the branch.
    const std::vector<double> dense_t = even_parameters(samples.t.back(), dense.arc.size() - 1);
    const std::vector<double> node_t = interpolate(dense.arc, dense_t, at);

    std::vector<std::int32_t> resampled{new_of_old_[first]};
    for (std::size_t k = 1; k + 1 < at.size(); ++k) {
      SkeletonNode node;
      node.position = {x[k], y[k], z[k]};
      node.radius = std::max(0.0, r[k]);
      node.component = branch.component;
      node.level = old_.nodes[branch.nodes[nearest_sample(samples.t, node_t[k])]].level;
      resampled.push_back(add_node(node, resampled.back()));
    }
    // The far end keeps its own position exactly, so that the branches leaving it meet there.
    resampled.push_back(add_node(old_.nodes[last], resampled.back()));
    new_of_old_[last] = resampled.back();

    for (std::size_t i = 1; i + 1 < branch.nodes.size(); ++i)
      new_of_old_[branch.nodes[i]] = resampled[nearest_sample(node_t, samples.t[i])];
  }

  static std::size_t nearest_sample(const std::vector<double>& t, double at) {
    const auto upper = std::lower_bound(t.begin(), t.end(), at);
    const std::size_t hi = std::min<std::size_t>(upper - t.begin(), t.size() - 1);
    return (hi > 0 && at - t[hi - 1] < t[hi] - at) ? hi - 1 : hi;
  }

  std::int32_t add_node(SkeletonNode node, std::int32_t parent) {
    node.parent = parent;
    smoothed_.nodes.push_back(node);
    return static_cast<std::int32_t>(smoothed_.size() - 1);
  }

  const Skeleton& old_;
  double spacing_;
  Skeleton smoothed_;
  std::vector<std::int32_t> new_of_old_;
};

/// Resampling a long skeleton at a tiny spacing asks for more nodes than any use needs; the
/// limit turns that into a message instead of an allocation failure.
constexpr double kMaxSmoothedNodes = 1e7;

void check_node_budget(const Skeleton& skeleton, double spacing) {
  double length = 0.0;
  for (const SkeletonNode& node : skeleton.nodes) {
    if (node.parent >= 0)
      length +=
          distance(node.position, skeleton.nodes[static_cast<std::size_t>(node.parent)].position);
  }
  const double nodes = length / spacing + static_cast<double>(skeleton.size());
  if (nodes > kMaxSmoothedNodes) {
    throw Error(ErrorKind::kLimit, "--smooth " + std::to_string(spacing) + " would give about " +
                                       std::to_string(static_cast<long long>(nodes)) +
                                       " nodes (more than 10,000,000); use a larger spacing");
  }
}

}  // namespace

std::vector<std::int32_t> smooth_skeleton(Skeleton& skeleton, double spacing) {
  if (!(spacing > 0.0 && std::isfinite(spacing)))
    throw Error(ErrorKind::kBadParams, "--smooth spacing must be a positive number");
  check_node_budget(skeleton, spacing);
  SkeletonSmoother smoother(skeleton, spacing);
  Skeleton smoothed = smoother.run();
  std::vector<std::int32_t> map = smoother.node_map();
  skeleton = std::move(smoothed);
  return map;
}

}  // namespace geoskel
