#pragma once

#include <cstddef>
#include <istream>
#include <string>
#include <string_view>

#include "geoskel/point_cloud.hpp"
#include "geoskel/skeleton.hpp"

namespace geoskel {

/// Reads a point cloud, choosing the format from the file extension (case-insensitive):
///   .ply        PLY ascii, binary_little_endian or binary_big_endian; the vertex element's
///               x, y, z in any numeric type; other properties and elements skipped. A body
///               holding more than the header's counts is refused (kFormat), not cut short.
///   .xyz .txt .csv .pts  text, x y z per line separated by spaces, tabs, commas or
///               semicolons; blank lines and lines starting with '#' or '//' skipped; an
///               optional header row of column names (see ReadOptions::columns).
///   .pcd        PCL point cloud: DATA ascii, binary or binary_compressed (LZF); fields x, y, z
///               of any type (F 4/8, I and U 1/2/4/8); other fields, COUNT > 1 included,
///               skipped. Points with a NaN coordinate ("no return" in an organised cloud) are
///               dropped and counted in ReadInfo.
///   .las .laz   ASPRS LAS 1.0-1.4, point formats 0-10, X Y Z scaled and offset. Compressed
///               (LAZ) data is refused with a message to decompress it first (laszip, pdal).
///   .obj .off   mesh vertices ("v" lines; OFF, COFF, NOFF, 4OFF...); faces ignored.
///   .stl        ascii or binary STL: the triangles' corners, each distinct position once (a
///               corner shared by several triangles is one point, compared exactly).
/// NaN or infinite coordinates are bad input (kBadGeometry) except in PCD as said. Headers are
/// checked against the bytes present before anything they claim is allocated.
/// Throws Error (kIo, kFormat, kBadGeometry, kBadParams) naming the path.
PointCloud read_point_cloud(const std::string& path);

/// The point-cloud formats, one reader each.
enum class CloudFormat { kAuto, kPly, kText, kPcd, kLas, kObj, kOff, kStl };

/// How to read a point cloud where the defaults do not fit.
struct ReadOptions {
  /// The format; kAuto takes it from the extension (a stream has none: kAuto is refused).
  CloudFormat format = CloudFormat::kAuto;
  /// Text only: the columns holding x, y, z, as three header names ("x,y,z", matched
  /// case-insensitively) or three 0-based indices ("0,1,2"). Empty: the header row's x, y and
  /// z columns if it has them (also "X", "//X" as CloudCompare writes), else the first three.
  std::string columns;
};

/// What a read found beyond the points.
struct ReadInfo {
  CloudFormat format = CloudFormat::kAuto;  ///< the format actually read
  std::size_t dropped_invalid_points = 0;   ///< PCD points with a NaN coordinate, left out
};

/// The format named `name` ("ply", "xyz", "txt", "csv", "pts", "pcd", "las", "laz", "obj",
/// "off", "stl", any case); throws Error(kBadParams) listing the names otherwise.
CloudFormat parse_cloud_format(const std::string& name);

/// The format of a path's extension, kAuto when it is not a point-cloud extension.
CloudFormat cloud_format_of_path(const std::string& path);

/// "ply, xyz, csv, ..." (the names parse_cloud_format accepts), for help texts and messages.
std::string cloud_format_names();

/// read_point_cloud with options; `info`, when given, receives what the read found.
PointCloud read_point_cloud(const std::string& path, const ReadOptions& options,
                            ReadInfo* info = nullptr);

/// Reads a point cloud from a stream (standard input) or from bytes in memory; options.format
/// must be set. `name` only names the source in errors ("-" for standard input).
PointCloud read_point_cloud(std::istream& in, const ReadOptions& options,
                            const std::string& name = "-", ReadInfo* info = nullptr);
PointCloud parse_point_cloud(std::string_view data, const ReadOptions& options,
                             const std::string& name, ReadInfo* info = nullptr);

/// The same readers on an open binary stream; `path` only names the source in errors.
PointCloud read_ply(std::istream& in, const std::string& path);
PointCloud read_xyz(std::istream& in, const std::string& path);

/// Reads a skeleton or a reference centerline: .swc, .json (geoskel's own), .obj (v and l
/// lines; polylines that share a vertex position are merged into one tree), .ply (vertex and
/// edge elements). Edges are turned into parent links by a traversal from the first vertex of
/// each connected piece. Throws Error like read_point_cloud.
Skeleton read_skeleton(const std::string& path);

}  // namespace geoskel
