#include "support/synthetic_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "support/deterministic_random.hpp"
#include "support/tube_union.hpp"

namespace geoskel::test {
namespace {

constexpr double pi = std::numbers::pi;

/// Vertex spacing of the builders, as a fraction of the smallest radius along a curve: below
/// the 0.1 the metrics rely on, with room for the arc-length table's own error.
constexpr double spacing_in_radii = 0.09;

using CurveFunction = std::function<Vec3(double)>;     // u in [0, 1] -> point
using RadiusFunction = std::function<double(double)>;  // u in [0, 1] -> radius

Vec3 normalized(Vec3 v) { return v / norm(v); }

int add_node(Centerline& centerline, Vec3 position, double radius, int parent) {
  centerline.nodes.push_back({position, radius, parent});
  return static_cast<int>(centerline.nodes.size()) - 1;
}

/// Appends the curve as a chain of vertices evenly spaced by arc length, spacing <=
/// spacing_in_radii x the smallest radius on it. The chain hangs from `parent` (whose position
/// must be curve(0)), or starts a new root at curve(0) when parent < 0. Returns the last vertex.
int append_curve(Centerline& centerline, int parent, const CurveFunction& curve,
                 const RadiusFunction& radius) {
  constexpr int table_size = 2048;
  std::vector<double> arc(table_size + 1, 0.0);
  double smallest_radius = radius(0.0);
  Vec3 previous = curve(0.0);
  for (int i = 1; i <= table_size; ++i) {
    const double u = static_cast<double>(i) / table_size;
    const Vec3 point = curve(u);
    arc[static_cast<std::size_t>(i)] =
        arc[static_cast<std::size_t>(i - 1)] + distance(previous, point);
    smallest_radius = std::min(smallest_radius, radius(u));
    previous = point;
  }
  const double length = arc.back();
  const auto steps = static_cast<int>(std::ceil(length / (spacing_in_radii * smallest_radius)));
  if (parent < 0) parent = add_node(centerline, curve(0.0), radius(0.0), -1);
  std::size_t cell = 0;
  for (int k = 1; k <= steps; ++k) {
    const double s = length * static_cast<double>(k) / static_cast<double>(steps);
    while (cell + 1 < table_size && arc[cell + 1] < s) ++cell;
    const double span = arc[cell + 1] - arc[cell];
    const double fraction = span > 0.0 ? std::clamp((s - arc[cell]) / span, 0.0, 1.0) : 0.0;
    const double u = k == steps ? 1.0 : (static_cast<double>(cell) + fraction) / table_size;
    parent = add_node(centerline, curve(u), radius(u), parent);
  }
  return parent;
}

CurveFunction straight(Vec3 from, Vec3 to) {
  return [from, to](double u) { return lerp(from, to, u); };
}

RadiusFunction constant(double radius) {
  return [radius](double) { return radius; };
}

void require_positive(double value, const char* what) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("synthetic shape: ") + what + " must be positive");
  }
}

std::pair<Vec3, Vec3> perpendicular_frame(Vec3 w) {
  const Vec3 helper = std::abs(w.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 e1 = normalized(cross(w, helper));
  return {e1, cross(w, e1)};
}

/// The unit vector at polar angle `tilt` from `axis`, azimuth `azimuth` around it.
Vec3 tilted(Vec3 axis, double tilt, double azimuth) {
  const auto [e1, e2] = perpendicular_frame(axis);
  return axis * std::cos(tilt) + (e1 * std::cos(azimuth) + e2 * std::sin(azimuth)) * std::sin(tilt);
}

std::uint64_t mixed_seed(std::uint64_t seed, std::uint64_t salt) {
  // splitmix64 finaliser: nearby seeds and salts give unrelated streams.
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (salt + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

void validate(const SampleOptions& options) {
  if (!(options.noise >= 0.0) || !std::isfinite(options.noise)) {
    throw std::invalid_argument("SampleOptions: noise must be finite and >= 0");
  }
  if (!(options.outlier_fraction >= 0.0 && options.outlier_fraction <= 1.0)) {
    throw std::invalid_argument("SampleOptions: outlier_fraction must lie in [0, 1]");
  }
  if (!(options.density_ratio >= 1.0) || !std::isfinite(options.density_ratio)) {
    throw std::invalid_argument("SampleOptions: density_ratio must be finite and >= 1");
  }
  if (!(options.slice_spacing >= 0.0) || !std::isfinite(options.slice_spacing)) {
    throw std::invalid_argument("SampleOptions: slice_spacing must be finite and >= 0");
  }
  if (!(options.hole_radius >= 0.0) || !std::isfinite(options.hole_radius)) {
    throw std::invalid_argument("SampleOptions: hole_radius must be finite and >= 0");
  }
}

void shuffle(std::vector<Vec3>& points, DeterministicRandom& random) {
  for (std::size_t i = points.size(); i > 1; --i) {
    std::swap(points[i - 1], points[static_cast<std::size_t>(random.index(i))]);
  }
}

}  // namespace

namespace {

/// Salts of the independent random streams derived from SampleOptions::seed.
constexpr std::uint64_t kHoleSalt = 0x401E;
constexpr std::uint64_t kSpacingSalt = 0x511CE;

/// Draws a candidate until one lies on the union's surface (not inside another part).
SurfaceCandidate surface_candidate(const TubeUnion& solid, DeterministicRandom& random) {
  for (int attempt = 0; attempt < 1000000; ++attempt) {
    const SurfaceCandidate candidate = solid.sample_candidate(random);
    if (candidate.in_part && !solid.strictly_inside(candidate.position)) return candidate;
  }
  throw std::runtime_error("sample_tube_surface: almost every candidate was rejected");
}

/// The conditions of SampleOptions beyond uniform sampling, as one accept/move step.
class ScanConditions {
 public:
  ScanConditions(const Centerline& centerline, const SampleOptions& options)
      : options_(options), holes_(surface_holes(centerline, options)) {
    low_ = std::numeric_limits<double>::infinity();
    high_ = -low_;
    for (const auto& node : centerline.nodes) {
      low_ = std::min(low_, dot(node.position, options.density_axis));
      high_ = std::max(high_, dot(node.position, options.density_axis));
    }
  }

  /// The kept point for this candidate, or nothing when a condition drops it.
  std::optional<Vec3> apply(const SurfaceCandidate& candidate, DeterministicRandom& random) const {
    if (in_hole(candidate.position) || !facing(candidate.normal)) return std::nullopt;
    if (options_.density_ratio > 1.0 && random.uniform() >= density_weight(candidate.position)) {
      return std::nullopt;
    }
    Vec3 point = candidate.position;
    if (options_.noise > 0.0) {
      point += candidate.normal * (options_.noise * candidate.radius * random.normal());
    }
    return options_.slice_spacing > 0.0 ? on_slice(point) : point;
  }

 private:
  bool in_hole(Vec3 p) const {
    return std::any_of(holes_.begin(), holes_.end(),
                       [p](const SurfaceHole& h) { return distance(p, h.center) < h.radius; });
  }

  bool facing(Vec3 normal) const {
    const Vec3 view = options_.view_direction;
    return dot(view, view) == 0.0 || dot(normal, view) > 0.0;
  }

  /// 1 at the high end, 1 / density_ratio at the low end, exponential in between.
  double density_weight(Vec3 p) const {
    const double span = high_ - low_;
    const double t =
        span > 0.0 ? std::clamp((dot(p, options_.density_axis) - low_) / span, 0.0, 1.0) : 1.0;
    return std::pow(options_.density_ratio, t - 1.0);
  }

  /// Points within a thin band around a slice plane, moved onto it along the axis (by at most
  /// kSliceBand x the spacing, far below the in-slice spacing); the others are dropped. The band
  /// keeps the points uniform by contour length, as a scanner's contour would be.
  std::optional<Vec3> on_slice(Vec3 p) const {
    constexpr double kSliceBand = 0.02;
    const Vec3 axis = options_.slice_axis;
    const double height = dot(p, axis) / options_.slice_spacing;
    const double plane = std::round(height);
    if (std::abs(height - plane) > kSliceBand) return std::nullopt;
    return p + axis * ((plane - height) * options_.slice_spacing);
  }

  const SampleOptions& options_;
  std::vector<SurfaceHole> holes_;
  double low_ = 0.0;
  double high_ = 0.0;
};

void append_outliers(const TubeUnion& solid, std::size_t count, DeterministicRandom& random,
                     PointCloud& cloud) {
  const Box& box = solid.bounds();
  for (std::size_t i = 0; i < count; ++i) {
    const double x = random.uniform(box.lo.x, box.hi.x);
    const double y = random.uniform(box.lo.y, box.hi.y);
    const double z = random.uniform(box.lo.z, box.hi.z);
    cloud.points.push_back({x, y, z});
  }
}

}  // namespace

std::vector<SurfaceHole> surface_holes(const Centerline& centerline, const SampleOptions& options) {
  std::vector<SurfaceHole> holes;
  if (options.hole_count == 0) return holes;
  const TubeUnion solid(centerline, options.cap_tips);
  DeterministicRandom random(mixed_seed(options.seed, kHoleSalt));
  for (std::size_t i = 0; i < options.hole_count; ++i) {
    const SurfaceCandidate c = surface_candidate(solid, random);
    holes.push_back({c.position, options.hole_radius * c.radius});
  }
  return holes;
}

double planar_scan_spacing(const Centerline& centerline, const SampleOptions& options,
                           double ratio) {
  constexpr int kCandidates = 20000;
  const TubeUnion solid(centerline, options.cap_tips);
  DeterministicRandom random(mixed_seed(options.seed, kSpacingSalt));
  int accepted = 0;
  double sine_sum = 0.0;
  for (int i = 0; i < kCandidates; ++i) {
    const SurfaceCandidate c = solid.sample_candidate(random);
    if (!c.in_part || solid.strictly_inside(c.position)) continue;
    ++accepted;
    const double along = dot(c.normal, options.slice_axis);
    sine_sum += std::sqrt(std::max(0.0, 1.0 - along * along));
  }
  const double area = solid.proposal_area() * accepted / kCandidates;
  const double weighted_area = accepted > 0 ? area * sine_sum / accepted : 0.0;
  return std::sqrt(ratio * weighted_area / static_cast<double>(options.point_count));
}

PointCloud sample_tube_surface(const Centerline& centerline, const SampleOptions& options) {
  validate(options);
  PointCloud cloud;
  if (options.point_count == 0) return cloud;
  const TubeUnion solid(centerline, options.cap_tips);
  if (!(solid.proposal_area() > 0.0)) {
    throw std::invalid_argument("sample_tube_surface: the centerline has no surface");
  }
  const ScanConditions conditions(centerline, options);
  DeterministicRandom random(options.seed);
  const auto outliers = static_cast<std::size_t>(
      std::llround(options.outlier_fraction * static_cast<double>(options.point_count)));
  const std::size_t on_surface = options.point_count - std::min(outliers, options.point_count);
  cloud.points.reserve(options.point_count);

  const std::size_t attempt_limit = 1000 * on_surface + 1000000;
  for (std::size_t attempts = 0; cloud.points.size() < on_surface; ++attempts) {
    if (attempts > attempt_limit) {
      throw std::runtime_error("sample_tube_surface: almost every candidate was rejected");
    }
    const SurfaceCandidate candidate = solid.sample_candidate(random);
    if (!candidate.in_part || solid.strictly_inside(candidate.position)) continue;
    if (const auto point = conditions.apply(candidate, random)) cloud.points.push_back(*point);
  }

  if (cloud.points.size() < options.point_count) {
    append_outliers(solid, options.point_count - cloud.points.size(), random, cloud);
    shuffle(cloud.points, random);  // outliers anywhere in the order, not just at the end
  }
  return cloud;
}

SyntheticShape make_synthetic_shape(std::string name, Centerline truth,
                                    const SampleOptions& options) {
  PointCloud cloud = sample_tube_surface(truth, options);
  return {std::move(name), std::move(truth), std::move(cloud)};
}

Centerline cylinder(double length, double radius) {
  require_positive(length, "length");
  require_positive(radius, "radius");
  Centerline c;
  append_curve(c, -1, straight({0, 0, 0}, {0, 0, length}), constant(radius));
  return c;
}

Centerline bent_tube(double major_radius, double tube_radius, double angle) {
  require_positive(major_radius, "major_radius");
  require_positive(tube_radius, "tube_radius");
  require_positive(angle, "angle");
  Centerline c;
  append_curve(
      c, -1,
      [=](double u) {
        return Vec3{major_radius * std::cos(angle * u), major_radius * std::sin(angle * u), 0};
      },
      constant(tube_radius));
  return c;
}

Centerline half_torus(double major_radius, double tube_radius) {
  return bent_tube(major_radius, tube_radius, pi);
}

Centerline torus(double major_radius, double tube_radius) {
  return bent_tube(major_radius, tube_radius, 2.0 * pi);
}

Centerline eye(double stem_length, double loop_width, double loop_length, double radius) {
  require_positive(stem_length, "stem_length");
  require_positive(loop_width, "loop_width");
  require_positive(loop_length, "loop_length");
  require_positive(radius, "radius");
  Centerline c;
  const Vec3 fork{0, 0, stem_length};
  const Vec3 meeting{0, 0, stem_length + loop_length};
  const auto arm = [=](double side) -> CurveFunction {
    return [=](double u) {
      return Vec3{side * 0.5 * loop_width * std::sin(pi * u), 0, stem_length + loop_length * u};
    };
  };
  const int split = append_curve(c, -1, straight({0, 0, 0}, fork), constant(radius));
  const int join = append_curve(c, split, arm(1.0), constant(radius));
  append_curve(c, join, straight(meeting, meeting + Vec3{0, 0, stem_length}), constant(radius));
  append_curve(c, split, arm(-1.0), constant(radius));
  return c;
}

Centerline helix(double helix_radius, double pitch, double turns, double tube_radius) {
  require_positive(helix_radius, "helix_radius");
  require_positive(pitch, "pitch");
  require_positive(turns, "turns");
  require_positive(tube_radius, "tube_radius");
  Centerline c;
  append_curve(
      c, -1,
      [=](double u) {
        const double a = 2.0 * pi * turns * u;
        return Vec3{helix_radius * std::cos(a), helix_radius * std::sin(a), pitch * turns * u};
      },
      constant(tube_radius));
  return c;
}

Centerline y_junction(double stem_length, double arm_length, double half_angle, double radius) {
  require_positive(stem_length, "stem_length");
  require_positive(arm_length, "arm_length");
  require_positive(half_angle, "half_angle");
  require_positive(radius, "radius");
  Centerline c;
  const Vec3 junction{0, 0, stem_length};
  const int fork = append_curve(c, -1, straight({0, 0, 0}, junction), constant(radius));
  for (const double side : {1.0, -1.0}) {
    const Vec3 direction{side * std::sin(half_angle), 0, std::cos(half_angle)};
    append_curve(c, fork, straight(junction, junction + direction * arm_length), constant(radius));
  }
  return c;
}

Centerline trunk_with_twig(double trunk_length, double trunk_radius, double twig_length,
                           double twig_radius) {
  require_positive(trunk_length, "trunk_length");
  require_positive(trunk_radius, "trunk_radius");
  require_positive(twig_length, "twig_length");
  require_positive(twig_radius, "twig_radius");
  Centerline c;
  const Vec3 junction{0, 0, 0.5 * trunk_length};
  const int fork = append_curve(c, -1, straight({0, 0, 0}, junction), constant(trunk_radius));
  append_curve(c, fork, straight(junction, {0, 0, trunk_length}), constant(trunk_radius));
  const double tilt = 50.0 * pi / 180.0;
  const Vec3 direction{std::sin(tilt), 0, std::cos(tilt)};
  append_curve(c, fork, straight(junction, junction + direction * twig_length),
               constant(twig_radius));
  return c;
}

Centerline t_junction(double bar_length, double stem_length, double radius) {
  require_positive(bar_length, "bar_length");
  require_positive(stem_length, "stem_length");
  require_positive(radius, "radius");
  Centerline c;
  const Vec3 middle{0, 0, 0};
  const int junction =
      append_curve(c, -1, straight({-0.5 * bar_length, 0, 0}, middle), constant(radius));
  append_curve(c, junction, straight(middle, {0.5 * bar_length, 0, 0}), constant(radius));
  append_curve(c, junction, straight(middle, {0, 0, -stem_length}), constant(radius));
  return c;
}

Centerline star(std::size_t limb_count, double limb_length, double radius) {
  require_positive(limb_length, "limb_length");
  require_positive(radius, "radius");
  if (limb_count == 0) throw std::invalid_argument("star: limb_count must be positive");
  Centerline c;
  const int centre = add_node(c, {0, 0, 0}, radius, -1);
  const double golden_angle = pi * (3.0 - std::sqrt(5.0));
  for (std::size_t i = 0; i < limb_count; ++i) {
    const double z = 1.0 - 2.0 * (static_cast<double>(i) + 0.5) / static_cast<double>(limb_count);
    const double s = std::sqrt(1.0 - z * z);
    const double a = golden_angle * static_cast<double>(i);
    const Vec3 direction{s * std::cos(a), s * std::sin(a), z};
    append_curve(c, centre, straight({0, 0, 0}, direction * limb_length), constant(radius));
  }
  return c;
}

Centerline u_shape(double gap, double radius, double arm_length) {
  require_positive(gap, "gap");
  require_positive(radius, "radius");
  require_positive(arm_length, "arm_length");
  const double bend = 0.5 * (2.0 + gap) * radius;  // centreline radius of the half circle
  Centerline c;
  const int bottom =
      append_curve(c, -1, straight({bend, 0, arm_length}, {bend, 0, 0}), constant(radius));
  const int other = append_curve(
      c, bottom,
      [=](double u) {
        return Vec3{bend * std::cos(pi * u), 0, -bend * std::sin(pi * u)};
      },
      constant(radius));
  append_curve(c, other, straight({-bend, 0, 0}, {-bend, 0, arm_length}), constant(radius));
  return c;
}

namespace {

/// One branch of random_tree before it is written into the centerline.
struct BranchPlan {
  Vec3 start;
  Vec3 start_direction;
  Vec3 control1;
  Vec3 control2;
  Vec3 end;
  Vec3 end_direction;
  double generation = 0.0;  // the radius runs from generation to generation + 1
};

Vec3 bezier(const BranchPlan& b, double u) {
  const double v = 1.0 - u;
  return b.start * (v * v * v) + b.control1 * (3.0 * v * v * u) + b.control2 * (3.0 * v * u * u) +
         b.end * (u * u * u);
}

/// A coarse sample of the tree already built, for the overlap test.
struct TubeSample {
  Vec3 position;
  double radius;
};

class RandomTreeBuilder {
 public:
  explicit RandomTreeBuilder(const RandomTreeOptions& options)
      : options_(options), random_(mixed_seed(options.seed, 0x7EE)) {}

  Centerline build() {
    struct Pending {
      int tip_vertex;
      BranchPlan plan;
    };
    std::deque<Pending> queue;
    const BranchPlan trunk = plan_branch({0, 0, 0}, {0, 0, 1}, 0.0);
    remember(trunk);
    queue.push_back({write(trunk, -1), trunk});
    while (!queue.empty()) {
      const Pending pending = queue.front();
      queue.pop_front();
      if (pending.plan.generation + 1.0 >= options_.depth) continue;
      for (const BranchPlan& child : plan_children(pending.plan)) {
        remember(child);
        queue.push_back({write(child, pending.tip_vertex), child});
      }
    }
    return std::move(centerline_);
  }

 private:
  double radius_at(double generation) const {
    return options_.root_radius *
           std::pow(options_.tip_radius_ratio, generation / static_cast<double>(options_.depth));
  }

  BranchPlan plan_branch(Vec3 start, Vec3 direction, double generation) {
    const double length = radius_at(generation) * random_.uniform(options_.min_length_in_radii,
                                                                  options_.max_length_in_radii);
    const double turn = random_.uniform(0.0, 20.0) * pi / 180.0;
    const Vec3 end_direction = tilted(direction, turn, random_.uniform(0.0, 2.0 * pi));
    const Vec3 chord = normalized(direction + end_direction);
    const Vec3 end = start + chord * length;
    return {start,
            direction,
            start + direction * (length / 3.0),
            end - end_direction * (length / 3.0),
            end,
            end_direction,
            generation};
  }

  /// 2 or 3 children spread evenly around the parent's end direction, each tilted 30 to 50
  /// degrees away from it; redrawn up to 10 times until at least two fit.
  std::vector<BranchPlan> plan_children(const BranchPlan& parent) {
    for (int attempt = 0; attempt < 10; ++attempt) {
      const std::size_t count = 2 + static_cast<std::size_t>(random_.index(2));
      const double first_azimuth = random_.uniform(0.0, 2.0 * pi);
      std::vector<BranchPlan> children;
      for (std::size_t j = 0; j < count; ++j) {
        const double azimuth = first_azimuth +
                               2.0 * pi * static_cast<double>(j) / static_cast<double>(count) +
                               random_.uniform(-15.0, 15.0) * pi / 180.0;
        const double tilt = random_.uniform(30.0, 50.0) * pi / 180.0;
        const BranchPlan child = plan_branch(
            parent.end, tilted(parent.end_direction, tilt, azimuth), parent.generation + 1.0);
        if (fits(child, children)) children.push_back(child);
      }
      if (children.size() >= 2) return children;
    }
    return {};
  }

  std::vector<TubeSample> coarse_samples(const BranchPlan& branch) const {
    // Spacing 0.25 r: with the 1.15 margin, two tubes that pass the test cannot touch between
    // samples (1.15 - 0.125 > 1).
    const double length = distance(branch.start, branch.end);
    const double r_end = radius_at(branch.generation + 1.0);
    const auto count = static_cast<std::size_t>(std::ceil(length / (0.25 * r_end))) + 1;
    std::vector<TubeSample> samples;
    for (std::size_t k = 0; k <= count; ++k) {
      const double u = static_cast<double>(k) / static_cast<double>(count);
      samples.push_back({bezier(branch, u), radius_at(branch.generation + u)});
    }
    return samples;
  }

  /// Clear of every branch built so far and of the siblings accepted already. Samples within 4
  /// starting radii of the junction are exempt: there the branch is meant to touch its family.
  bool fits(const BranchPlan& child, const std::vector<BranchPlan>& siblings) const {
    std::vector<TubeSample> others = built_;
    for (const BranchPlan& sibling : siblings) {
      const auto s = coarse_samples(sibling);
      others.insert(others.end(), s.begin(), s.end());
    }
    const double exempt = 4.0 * radius_at(child.generation);
    for (const TubeSample& sample : coarse_samples(child)) {
      if (distance(sample.position, child.start) < exempt) continue;
      for (const TubeSample& other : others) {
        if (distance(sample.position, other.position) < 1.15 * (sample.radius + other.radius)) {
          return false;
        }
      }
    }
    return true;
  }

  void remember(const BranchPlan& branch) {
    const auto s = coarse_samples(branch);
    built_.insert(built_.end(), s.begin(), s.end());
  }

  int write(const BranchPlan& branch, int parent_vertex) {
    return append_curve(
        centerline_, parent_vertex, [&branch](double u) { return bezier(branch, u); },
        [this, &branch](double u) { return radius_at(branch.generation + u); });
  }

  RandomTreeOptions options_;
  DeterministicRandom random_;
  Centerline centerline_;
  std::vector<TubeSample> built_;
};

}  // namespace

Centerline random_tree(const RandomTreeOptions& options) {
  if (options.depth < 1 || options.depth > 8) {
    throw std::invalid_argument("random_tree: depth must lie in [1, 8]");
  }
  require_positive(options.root_radius, "root_radius");
  require_positive(options.tip_radius_ratio, "tip_radius_ratio");
  require_positive(options.min_length_in_radii, "min_length_in_radii");
  if (!(options.max_length_in_radii >= options.min_length_in_radii)) {
    throw std::invalid_argument("random_tree: max_length_in_radii < min_length_in_radii");
  }
  return RandomTreeBuilder(options).build();
}

std::vector<SyntheticShape> standard_shapes(std::size_t points, std::uint64_t seed) {
  std::vector<std::pair<std::string, Centerline>> truths;
  truths.emplace_back("cylinder", cylinder(10.0, 1.0));
  truths.emplace_back("half_torus", half_torus(4.0, 1.0));
  truths.emplace_back("helix", helix(3.0, 4.0, 2.0, 0.6));
  truths.emplace_back("y_junction", y_junction(6.0, 6.0, 35.0 * pi / 180.0, 1.0));
  truths.emplace_back("t_junction", t_junction(12.0, 6.0, 1.0));
  truths.emplace_back("star", star(5, 6.0, 1.0));
  truths.emplace_back("u_shape", u_shape(1.0, 1.0, 8.0));
  truths.emplace_back("random_tree", random_tree({}));  // one fixed tree: comparable numbers

  std::vector<SyntheticShape> shapes;
  for (std::size_t i = 0; i < truths.size(); ++i) {
    SampleOptions options;
    options.point_count = points;
    options.seed = mixed_seed(seed, i);
    shapes.push_back(make_synthetic_shape(truths[i].first, std::move(truths[i].second), options));
  }
  return shapes;
}

}  // namespace geoskel::test
