// One closed tube per branch: rings in parallel-transported frames, hemispherical end caps.

#include <cmath>
#include <numbers>

#include "geoskel/branches.hpp"
#include "geoskel/error.hpp"
#include "geoskel/tubes.hpp"
#include "measure/usable_radii.hpp"

namespace geoskel {
namespace {

/// A point of a branch's axis with its radius and cross-section frame (tangent, normal,
/// binormal: right-handed and orthonormal).
struct AxisFrame {
  Vec3 position;
  double radius = 0.0;
  Vec3 tangent;
  Vec3 normal;
  Vec3 binormal;
};

Vec3 normalized(Vec3 v) {
  const double length = norm(v);
  return length > 0.0 ? v / length : Vec3{};
}

/// Any unit vector perpendicular to the unit vector t.
Vec3 perpendicular_to(Vec3 t) {
  const Vec3 axis = std::abs(t.x) <= std::abs(t.y) && std::abs(t.x) <= std::abs(t.z)
                        ? Vec3{1, 0, 0}
                        : (std::abs(t.y) <= std::abs(t.z) ? Vec3{0, 1, 0} : Vec3{0, 0, 1});
  return normalized(cross(t, axis));
}

/// The branch's nodes with consecutive duplicates merged: a zero-length edge has no direction.
std::vector<AxisFrame> axis_points(const Skeleton& skeleton, const std::vector<double>& radii,
                                   const Branch& branch) {
  std::vector<AxisFrame> points;
  for (const std::uint32_t node : branch.nodes) {
    const Vec3 p = skeleton.nodes[node].position;
    if (!points.empty()) {
      const double scale = std::max(radii[node], points.back().radius);
      if (distance(p, points.back().position) <= 1e-9 * scale) continue;
    }
    points.push_back({p, radii[node], {}, {}, {}});
  }
  return points;
}

/// Tangents: the mean of the directions of the edges on either side (the edge's own at ends).
void set_tangents(std::vector<AxisFrame>& axis) {
  if (axis.size() == 1) {
    axis[0].tangent = {0, 0, 1};
    return;
  }
  for (std::size_t i = 0; i < axis.size(); ++i) {
    const Vec3 in = i > 0 ? normalized(axis[i].position - axis[i - 1].position) : Vec3{};
    const Vec3 out =
        i + 1 < axis.size() ? normalized(axis[i + 1].position - axis[i].position) : Vec3{};
    Vec3 t = normalized(in + out);
    if (norm(t) == 0.0) t = i > 0 ? in : out;  // a full reversal: keep the incoming edge's
    axis[i].tangent = t;
  }
}

/// Reflects v in the plane normal to n (n not zero).
Vec3 reflect(Vec3 v, Vec3 n) { return v - n * (2.0 * dot(v, n) / dot(n, n)); }

/// Normals by parallel transport (the double-reflection rotation-minimizing frame of Wang et
/// al. 2008): the normal turns with the tangent only, so the rings do not twist.
void set_frames(std::vector<AxisFrame>& axis) {
  axis[0].normal = perpendicular_to(axis[0].tangent);
  for (std::size_t i = 0; i + 1 < axis.size(); ++i) {
    const Vec3 edge = axis[i + 1].position - axis[i].position;
    const Vec3 reflected_normal = reflect(axis[i].normal, edge);
    const Vec3 reflected_tangent = reflect(axis[i].tangent, edge);
    const Vec3 second = axis[i + 1].tangent - reflected_tangent;
    Vec3 n = dot(second, second) > 1e-24 ? reflect(reflected_normal, second) : reflected_normal;
    // Re-orthogonalize against rounding.
    n = normalized(n - axis[i + 1].tangent * dot(n, axis[i + 1].tangent));
    axis[i + 1].normal = norm(n) > 0.0 ? n : perpendicular_to(axis[i + 1].tangent);
  }
  for (AxisFrame& frame : axis) frame.binormal = cross(frame.tangent, frame.normal);
}

class PieceBuilder {
 public:
  PieceBuilder(TriangleMesh& mesh, const TubeOptions& options) : mesh_(mesh), options_(options) {}

  void add_piece(const std::vector<AxisFrame>& axis) {
    mesh_.piece_first_triangle.push_back(static_cast<std::uint32_t>(mesh_.triangles.size()));
    // Rings in order along the axis: the start cap's pole end first, the end cap's last.
    const AxisFrame& first = axis.front();
    const AxisFrame& last = axis.back();
    std::uint32_t previous = add_vertex(first.position - first.tangent * first.radius);
    bool previous_is_pole = true;
    const auto advance = [&](std::uint32_t ring) {
      connect(previous, previous_is_pole, ring, false);
      previous = ring;
      previous_is_pole = false;
    };
    for (int band = options_.cap_bands - 1; band >= 1; --band) {
      advance(add_ring(first, -latitude(band)));
    }
    for (const AxisFrame& frame : axis) advance(add_ring(frame, 0.0));
    for (int band = 1; band < options_.cap_bands; ++band) advance(add_ring(last, latitude(band)));
    const std::uint32_t pole = add_vertex(last.position + last.tangent * last.radius);
    connect(previous, false, pole, true);
  }

 private:
  double latitude(int band) const { return 0.5 * std::numbers::pi * band / options_.cap_bands; }

  std::uint32_t add_vertex(Vec3 p) {
    mesh_.vertices.push_back(p);
    return static_cast<std::uint32_t>(mesh_.vertices.size() - 1);
  }

  /// A ring of `sides` vertices around the frame at the given latitude (0: the section itself,
  /// +-pi/2: the poles of the caps ahead and behind), counter-clockwise about the tangent.
  std::uint32_t add_ring(const AxisFrame& frame, double latitude_angle) {
    const std::uint32_t first = static_cast<std::uint32_t>(mesh_.vertices.size());
    const double along = frame.radius * std::sin(latitude_angle);
    const double across = frame.radius * std::cos(latitude_angle);
    for (int k = 0; k < options_.sides; ++k) {
      const double angle = 2.0 * std::numbers::pi * k / options_.sides;
      add_vertex(frame.position + frame.tangent * along +
                 (frame.normal * std::cos(angle) + frame.binormal * std::sin(angle)) * across);
    }
    return first;
  }

  /// Triangles between two consecutive rings (or a ring and a pole), `from` behind `to` along
  /// the axis; counter-clockwise seen from outside.
  void connect(std::uint32_t from, bool from_pole, std::uint32_t to, bool to_pole) {
    const auto sides = static_cast<std::uint32_t>(options_.sides);
    for (std::uint32_t k = 0; k < sides; ++k) {
      const std::uint32_t next = (k + 1) % sides;
      const std::uint32_t a = from_pole ? from : from + k;
      const std::uint32_t b = from_pole ? from : from + next;
      const std::uint32_t c = to_pole ? to : to + next;
      const std::uint32_t d = to_pole ? to : to + k;
      if (!from_pole) mesh_.triangles.push_back({a, b, c});
      if (!to_pole) mesh_.triangles.push_back({a, c, d});
    }
  }

  TriangleMesh& mesh_;
  const TubeOptions& options_;
};

void validate(const TubeOptions& options) {
  if (options.sides < 3 || options.sides > 4096) {
    throw Error(ErrorKind::kBadParams, "tube_mesh: sides must be in [3, 4096]");
  }
  if (options.cap_bands < 1 || options.cap_bands > 1024) {
    throw Error(ErrorKind::kBadParams, "tube_mesh: cap_bands must be in [1, 1024]");
  }
}

}  // namespace

TriangleMesh tube_mesh(const Skeleton& skeleton, const TubeOptions& options) {
  validate(options);
  TriangleMesh mesh;
  const std::vector<double> radii = detail::usable_radii(skeleton, "tube_mesh");
  PieceBuilder builder(mesh, options);
  for (const Branch& branch : split_into_branches(skeleton)) {
    std::vector<AxisFrame> axis = axis_points(skeleton, radii, branch);
    set_tangents(axis);
    set_frames(axis);
    builder.add_piece(axis);
  }
  return mesh;
}

}  // namespace geoskel
