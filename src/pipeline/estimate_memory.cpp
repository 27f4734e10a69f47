// The peak-memory model of extract_skeleton: a fixed baseline plus, per point, a part that does
// not depend on n (the cloud, its Morton copy, distances, levels, labels) and a part for each
// neighbour (the kNN lists and the CSR graph: an index and a length per edge, both ways).
#include "geoskel/estimate_memory.hpp"

#include <algorithm>

namespace geoskel {
namespace {

// From peak RSS at 100k and 1M points for n = 10 and 24 (see the header), rounded up.
constexpr std::uint64_t kBaselineBytes = std::uint64_t{32} << 20;
constexpr std::uint64_t kBytesPerPoint = 140;
constexpr std::uint64_t kBytesPerPointAndNeighbor = 25;

}  // namespace

std::uint64_t estimate_peak_bytes(std::size_t point_count, const Params& params) {
  const int n =
      params.neighbor_count > 0 ? params.neighbor_count : std::max(params.max_neighbor_count, 1);
  const std::uint64_t per_point =
      kBytesPerPoint + kBytesPerPointAndNeighbor * static_cast<std::uint64_t>(n);
  return kBaselineBytes + per_point * static_cast<std::uint64_t>(point_count);
}

}  // namespace geoskel
