#pragma once

// The vertices of an OFF mesh as a point cloud. geoskel's readers (src/read/) have no OFF
// reader yet, so the benchmark reads the aorta's vertices itself; this is not a library reader
// (no face checks, no error positions).

#include <optional>
#include <string>

#include "geoskel/point_cloud.hpp"

namespace geoskel::bench {

/// "OFF" (or NOFF, COFF...) header, counts line, then one vertex per line (x y z first);
/// '#' comments skipped. Nothing when the file is missing or malformed.
std::optional<PointCloud> read_off_vertices(const std::string& path);

}  // namespace geoskel::bench
