#pragma once

// The one place that includes nanoflann: a k-d tree over a span of Vec3, so the stages ask for
// nearest neighbours without knowing the library. The tree holds its own float copy of the
// points, centred on their bounding box: half the memory traffic of doubles, and centring keeps
// float precision relative to the cloud's extent even for georeferenced coordinates
// (UTM eastings near 500,000 m would otherwise be rounded to centimetres).

#include <algorithm>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include <nanoflann.hpp>

#include "detail/bounding_box.hpp"
#include "geoskel/vec3.hpp"

namespace geoskel::detail {

class PointKdTree {
 public:
  explicit PointKdTree(std::span<const Vec3> points)
      : adaptor_{centred_copy(points, centre_)},
        index_(3, adaptor_, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {
    index_.buildIndex();
  }

  /// The `count` nearest points of `query` (itself included when it is in the tree), sorted by
  /// distance; ties in distance are ordered by index so the result is reproducible.
  /// Returns how many were found (fewer only when the tree holds fewer points).
  std::size_t nearest(const Vec3& query, std::size_t count, std::uint32_t* indices,
                      float* squared_distances) const {
    const float q[3] = {static_cast<float>(query.x - centre_.x),
                        static_cast<float>(query.y - centre_.y),
                        static_cast<float>(query.z - centre_.z)};
    const std::size_t found = index_.knnSearch(q, count, indices, squared_distances);
    sort_ties_by_index(found, indices, squared_distances);
    return found;
  }

  /// Every point within `radius` of `query` (itself included), in no particular order.
  void within(const Vec3& query, double radius,
              std::vector<std::pair<std::uint32_t, float>>& found) const {
    const float q[3] = {static_cast<float>(query.x - centre_.x),
                        static_cast<float>(query.y - centre_.y),
                        static_cast<float>(query.z - centre_.z)};
    nanoflann::SearchParams params;
    params.sorted = false;
    index_.radiusSearch(q, static_cast<float>(radius * radius), found, params);
  }

 private:
  struct Adaptor {
    std::vector<float> coordinates;  // x, y, z per point
    std::size_t kdtree_get_point_count() const { return coordinates.size() / 3; }
    float kdtree_get_pt(std::size_t i, std::size_t dim) const { return coordinates[3 * i + dim]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using Index = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Adaptor>,
                                                    Adaptor, 3, std::uint32_t>;

  static Adaptor centred_copy(std::span<const Vec3> points, Vec3& centre) {
    const Bounds box = bounding_box(points);
    centre = (box.low + box.high) * 0.5;
    Adaptor adaptor;
    adaptor.coordinates.resize(3 * points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      adaptor.coordinates[3 * i] = static_cast<float>(points[i].x - centre.x);
      adaptor.coordinates[3 * i + 1] = static_cast<float>(points[i].y - centre.y);
      adaptor.coordinates[3 * i + 2] = static_cast<float>(points[i].z - centre.z);
    }
    return adaptor;
  }

  static void sort_ties_by_index(std::size_t n, std::uint32_t* idx, float* d2) {
    // Insertion sort on (distance, index): the lists are short and almost sorted already.
    for (std::size_t i = 1; i < n; ++i) {
      const std::uint32_t ki = idx[i];
      const float kd = d2[i];
      std::size_t j = i;
      while (j > 0 && (d2[j - 1] > kd || (d2[j - 1] == kd && idx[j - 1] > ki))) {
        idx[j] = idx[j - 1];
        d2[j] = d2[j - 1];
        --j;
      }
      idx[j] = ki;
      d2[j] = kd;
    }
  }

  Vec3 centre_;  // declared before adaptor_, which is built from it
  Adaptor adaptor_;
  Index index_;
};

}  // namespace geoskel::detail
