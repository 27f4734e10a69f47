#pragma once

// The one place that includes nanoflann: a k-d tree over a span of Vec3, so the stages ask for
// nearest neighbours without knowing the library.

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include <nanoflann.hpp>

#include "geoskel/vec3.hpp"

namespace geoskel::detail {

class PointKdTree {
 public:
  explicit PointKdTree(std::span<const Vec3> points)
      : adaptor_{points}, index_(3, adaptor_, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {
    index_.buildIndex();
  }

  /// The `count` nearest points of `query` (itself included when it is in the tree), sorted by
  /// distance; ties in distance are ordered by index so the result is reproducible.
  /// Returns how many were found (fewer only when the tree holds fewer points).
  std::size_t nearest(const Vec3& query, std::size_t count, std::uint32_t* indices,
                      double* squared_distances) const {
    const double q[3] = {query.x, query.y, query.z};
    const std::size_t found = index_.knnSearch(q, count, indices, squared_distances);
    sort_ties_by_index(found, indices, squared_distances);
    return found;
  }

  /// Every point within `radius` of `query` (itself included), in no particular order.
  void within(const Vec3& query, double radius,
              std::vector<std::pair<std::uint32_t, double>>& found) const {
    const double q[3] = {query.x, query.y, query.z};
    nanoflann::SearchParams params;
    params.sorted = false;
    index_.radiusSearch(q, radius * radius, found, params);
  }

 private:
  struct Adaptor {
    std::span<const Vec3> points;
    std::size_t kdtree_get_point_count() const { return points.size(); }
    double kdtree_get_pt(std::size_t i, std::size_t dim) const {
      const Vec3& p = points[i];
      return dim == 0 ? p.x : (dim == 1 ? p.y : p.z);
    }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using Index = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Adaptor>,
                                                    Adaptor, 3, std::uint32_t>;

  static void sort_ties_by_index(std::size_t n, std::uint32_t* idx, double* d2) {
    // Insertion sort on (distance, index): the lists are short and almost sorted already.
    for (std::size_t i = 1; i < n; ++i) {
      const std::uint32_t ki = idx[i];
      const double kd = d2[i];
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

  Adaptor adaptor_;
  Index index_;
};

}  // namespace geoskel::detail
