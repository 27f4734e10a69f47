#include "support/tube_union.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace geoskel::test {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double infinity = std::numeric_limits<double>::infinity();

Vec3 normalized(Vec3 v) { return v / norm(v); }

/// Two unit vectors that complete the unit vector w to an orthonormal frame. Which ones does
/// not matter (the angle around the axis is uniform), only that they are stable.
std::pair<Vec3, Vec3> perpendicular_frame(Vec3 w) {
  const Vec3 helper = std::abs(w.x) <= std::abs(w.y) && std::abs(w.x) <= std::abs(w.z)
                          ? Vec3{1, 0, 0}
                          : (std::abs(w.y) <= std::abs(w.z) ? Vec3{0, 1, 0} : Vec3{0, 0, 1});
  const Vec3 e1 = normalized(cross(w, helper));
  return {e1, cross(w, e1)};
}

Vec3 uniform_direction(DeterministicRandom& random) {
  const double z = random.uniform(-1.0, 1.0);
  const double phi = random.uniform(0.0, 2.0 * pi);
  const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {s * std::cos(phi), s * std::sin(phi), z};
}

/// Parameter t in [0, 1] along a frustum with density proportional to r(t), so that points are
/// uniform by area (the lateral area element is r(t) dphi ds). Written in the rationalised form
/// that stays exact when r0 == r1.
double area_uniform_parameter(double r0, double r1, double u) {
  return u * (r0 + r1) / (r0 + std::sqrt(r0 * r0 + (r1 * r1 - r0 * r0) * u));
}

Box grown(Box box, double margin) {
  const Vec3 m{margin, margin, margin};
  return {box.lo - m, box.hi + m};
}

Box box_of(Vec3 a, Vec3 b) {
  return {{std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)},
          {std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)}};
}

Box merged(Box a, Box b) {
  return {{std::min(a.lo.x, b.lo.x), std::min(a.lo.y, b.lo.y), std::min(a.lo.z, b.lo.z)},
          {std::max(a.hi.x, b.hi.x), std::max(a.hi.y, b.hi.y), std::max(a.hi.z, b.hi.z)}};
}

}  // namespace

TubeUnion::TubeUnion(const Centerline& centerline, bool cap_tips) {
  const auto& nodes = centerline.nodes;
  std::vector<std::vector<std::size_t>> neighbors(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (!(nodes[i].radius > 0.0) || !is_finite(nodes[i].position)) {
      throw std::invalid_argument(
          "TubeUnion: every centerline vertex needs a finite position "
          "and a positive radius");
    }
    const int parent = nodes[i].parent;
    if (parent < 0) continue;
    if (static_cast<std::size_t>(parent) >= i) {
      throw std::invalid_argument("TubeUnion: a parent must come before its child");
    }
    const auto& p = nodes[static_cast<std::size_t>(parent)];
    if (p.position == nodes[i].position) continue;  // a zero-length edge has no surface
    neighbors[i].push_back(static_cast<std::size_t>(parent));
    neighbors[static_cast<std::size_t>(parent)].push_back(i);
    cones_.push_back({p.position, nodes[i].position, p.radius, nodes[i].radius});
  }
  for (std::size_t v = 0; v < nodes.size(); ++v) {
    if (neighbors[v].size() >= 2 || cap_tips) add_wedge(centerline, v, neighbors);
  }

  std::vector<Box> boxes;
  std::vector<std::uint32_t> owners;
  double area = 0.0;
  double radius_sum = 0.0;
  for (const Cone& cone : cones_) {
    const double slant = std::hypot(distance(cone.a, cone.b), cone.radius_b - cone.radius_a);
    area += pi * (cone.radius_a + cone.radius_b) * slant;
    cumulative_area_.push_back(area);
    boxes.push_back(grown(box_of(cone.a, cone.b), std::max(cone.radius_a, cone.radius_b)));
    radius_sum += 0.5 * (cone.radius_a + cone.radius_b);
  }
  for (const Wedge& wedge : wedges_) {
    const double r2 = wedge.radius * wedge.radius;
    area += wedge.shape == WedgeShape::hemisphere ? 2.0 * pi * r2
            : wedge.shape == WedgeShape::lune     ? 2.0 * wedge.lune_angle * r2
                                                  : 4.0 * pi * r2;
    cumulative_area_.push_back(area);
    boxes.push_back(grown(box_of(wedge.center, wedge.center), wedge.radius));
    radius_sum += wedge.radius;
  }
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    owners.push_back(static_cast<std::uint32_t>(i));
    bounds_ = i == 0 ? boxes[i] : merged(bounds_, boxes[i]);
  }
  if (!boxes.empty()) {
    // A cell about one radius wide holds a few dozen short parts: cheap to scan.
    grid_ = BoxGrid(boxes, owners, radius_sum / static_cast<double>(boxes.size()));
  }
}

void TubeUnion::add_wedge(const Centerline& centerline, std::size_t vertex,
                          const std::vector<std::vector<std::size_t>>& neighbors) {
  const auto& node = centerline.nodes[vertex];
  Wedge wedge{node.position,
              node.radius,
              directions_.size(),
              neighbors[vertex].size(),
              WedgeShape::sphere,
              {},
              {},
              0.0};
  for (const std::size_t n : neighbors[vertex]) {
    directions_.push_back(normalized(centerline.nodes[n].position - node.position));
  }
  if (wedge.direction_count == 1) wedge.shape = WedgeShape::hemisphere;
  if (wedge.direction_count == 2) {
    const Vec3 u1 = directions_[wedge.first_direction];
    const Vec3 u2 = directions_[wedge.first_direction + 1];
    const Vec3 sum = u1 + u2;
    if (norm(sum) < 1e-9) return;  // straight through: the two cones meet without a gap
    const Vec3 axis = cross(u1, u2);
    if (norm(axis) > 1e-9) {
      wedge.shape = WedgeShape::lune;
      wedge.lune_axis = normalized(axis);
      wedge.lune_middle = normalized(sum) * -1.0;
      wedge.lune_angle = pi - std::acos(std::clamp(dot(u1, u2), -1.0, 1.0));
    }  // else a hairpin: propose the whole sphere and let the planes reject
  }
  wedges_.push_back(wedge);
}

double TubeUnion::cone_clearance(const Cone& cone, Vec3 p) const {
  const Vec3 axis = cone.b - cone.a;
  const double t = dot(p - cone.a, axis) / dot(axis, axis);
  if (t < 0.0 || t > 1.0) return infinity;
  const double radius = cone.radius_a + (cone.radius_b - cone.radius_a) * t;
  return distance(p, cone.a + axis * t) / radius - 1.0;
}

double TubeUnion::wedge_clearance(const Wedge& wedge, Vec3 p) const {
  const Vec3 offset = p - wedge.center;
  const double squared = dot(offset, offset);
  // Far outside the ball the planes cannot matter: answer without them (the common case).
  if (squared > 4.0 * wedge.radius * wedge.radius) return infinity;
  for (std::size_t i = 0; i < wedge.direction_count; ++i) {
    if (dot(offset, directions_[wedge.first_direction + i]) > 0.0) return infinity;
  }
  return std::sqrt(squared) / wedge.radius - 1.0;
}

double TubeUnion::part_clearance(std::size_t part, Vec3 p) const {
  return part < cones_.size() ? cone_clearance(cones_[part], p)
                              : wedge_clearance(wedges_[part - cones_.size()], p);
}

bool TubeUnion::strictly_inside(Vec3 p, double tolerance) const {
  for (const std::uint32_t part : grid_.owners_near(p)) {
    if (part_clearance(part, p) < -tolerance) return true;
  }
  return false;
}

double TubeUnion::relative_clearance(Vec3 p) const {
  double clearance = infinity;
  for (const std::uint32_t part : grid_.owners_near(p)) {
    clearance = std::min(clearance, part_clearance(part, p));
  }
  return clearance;
}

SurfaceCandidate TubeUnion::sample_candidate(DeterministicRandom& random) const {
  if (cumulative_area_.empty()) throw std::logic_error("TubeUnion: no surface to sample");
  const double target = random.uniform() * cumulative_area_.back();
  const auto part = static_cast<std::size_t>(
      std::upper_bound(cumulative_area_.begin(), cumulative_area_.end(), target) -
      cumulative_area_.begin());
  const std::size_t clamped = std::min(part, cumulative_area_.size() - 1);
  return clamped < cones_.size() ? sample_cone(cones_[clamped], random)
                                 : sample_wedge(wedges_[clamped - cones_.size()], random);
}

SurfaceCandidate TubeUnion::sample_cone(const Cone& cone, DeterministicRandom& random) const {
  const Vec3 axis = cone.b - cone.a;
  const double length = norm(axis);
  const Vec3 w = axis / length;
  const auto [e1, e2] = perpendicular_frame(w);
  const double t = area_uniform_parameter(cone.radius_a, cone.radius_b, random.uniform());
  const double phi = random.uniform(0.0, 2.0 * pi);
  const Vec3 radial = e1 * std::cos(phi) + e2 * std::sin(phi);
  const double radius = cone.radius_a + (cone.radius_b - cone.radius_a) * t;
  const double slope = (cone.radius_b - cone.radius_a) / length;
  return {cone.a + axis * t + radial * radius, normalized(radial - w * slope), radius, true};
}

SurfaceCandidate TubeUnion::sample_wedge(const Wedge& wedge, DeterministicRandom& random) const {
  Vec3 direction;
  bool in_part = true;
  switch (wedge.shape) {
    case WedgeShape::hemisphere: {
      const Vec3 u = directions_[wedge.first_direction];
      direction = uniform_direction(random);
      const double along = dot(direction, u);
      if (along > 0.0) direction = direction - u * (2.0 * along);  // mirror into the cap
      break;
    }
    case WedgeShape::lune: {
      // Uniform on the sphere = uniform height along the lune's axis and uniform azimuth;
      // the lune is the azimuth range of width lune_angle centred on lune_middle.
      const double z = random.uniform(-1.0, 1.0);
      const double alpha = random.uniform(-0.5, 0.5) * wedge.lune_angle;
      const Vec3 side = cross(wedge.lune_axis, wedge.lune_middle);
      const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
      direction =
          (wedge.lune_middle * std::cos(alpha) + side * std::sin(alpha)) * s + wedge.lune_axis * z;
      break;
    }
    case WedgeShape::sphere:
      direction = uniform_direction(random);
      for (std::size_t i = 0; i < wedge.direction_count; ++i) {
        if (dot(direction, directions_[wedge.first_direction + i]) > 0.0) in_part = false;
      }
      break;
  }
  return {wedge.center + direction * wedge.radius, direction, wedge.radius, in_part};
}

}  // namespace geoskel::test
