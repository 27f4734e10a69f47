#pragma once

// The scatter matrix of points about a centre, for the principal directions and spreads that
// several stages read off it (section planes, chain directions, lines of points).

#include <Eigen/Dense>
#include <span>

#include "geoskel/vec3.hpp"

namespace geoskel::detail {

/// The sum over the points of (p - centre)(p - centre)^T.
inline Eigen::Matrix3d scatter_matrix(std::span<const Vec3> points, Vec3 centre) {
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Vec3& p : points) {
    const Eigen::Vector3d d(p.x - centre.x, p.y - centre.y, p.z - centre.z);
    scatter += d * d.transpose();
  }
  return scatter;
}

}  // namespace geoskel::detail
