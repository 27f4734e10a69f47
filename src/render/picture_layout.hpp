// Where a 3D point lands in the three side-by-side orthographic views of a picture, and the
// colours the pictures use; shared by the SVG writer and the rasteriser.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "geoskel/point_cloud.hpp"
#include "geoskel/render.hpp"
#include "geoskel/skeleton.hpp"

namespace geoskel::detail {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(Rgb, Rgb) = default;
};

inline constexpr Rgb kPictureBackground{255, 255, 255};
inline constexpr Rgb kLightPoint{200, 200, 200};
inline constexpr Rgb kSkeletonColour{32, 32, 32};
inline constexpr Rgb kBranchColour{208, 28, 28};
inline constexpr Rgb kUnknownValue{176, 176, 176};

/// Three views of `size` pixels side by side: 0 front (x right, z up), 1 side (y right, z up),
/// 2 top (x right, y up). One scale for all: the largest extent of the bounding box of the
/// points and nodes fills 90 % of a view.
class PictureLayout {
 public:
  PictureLayout(const PointCloud& cloud, const Skeleton& skeleton, int size);

  int view_size() const { return size_; }
  int width() const { return 3 * size_; }
  /// Pixel coordinates (x right, y down) of `p` in view `view`.
  std::array<double, 2> project(const Vec3& p, int view) const;
  /// The view's name, as its caption.
  static const char* view_name(int view);

 private:
  int size_;
  Vec3 centre_;
  double scale_ = 1.0;
};

/// The colour of every point for options.colouring; throws Error(kBadParams) when `values`
/// are missing or do not match the cloud.
std::vector<Rgb> colour_points(const PointCloud& cloud, const PointValues* values,
                               PointColouring colouring);

/// Indices of the branch nodes (skeleton.hpp's definition: three or more curve pieces).
std::vector<std::size_t> branch_nodes(const Skeleton& skeleton);

/// Checks the picture options; throws Error(kBadParams).
void check_picture_options(const PictureOptions& options);

}  // namespace geoskel::detail
