#pragma once

#include <string>

#include "geoskel/point_cloud.hpp"
#include "geoskel/result.hpp"
#include "geoskel/skeleton.hpp"

namespace geoskel {

/// Writes a skeleton, choosing the format from the extension of `path`:
///   .swc   seven columns "id type x y z radius parent", ids from 1, parent -1 at a root
///   .json  {"nodes":[{id,x,y,z,radius,level}], "edges":[[parent_id, child_id]], "params":{}}
///   .ply   ascii PLY, vertex (x, y, z, radius) and edge (vertex1, vertex2) elements
///   .obj   "v x y z" lines then "l parent child" lines (1-based)
/// The file is written to a temporary file beside `path` and renamed over it, so a failure
/// never leaves a partial file. Numbers are printed with enough digits to round-trip and in
/// the C locale, so the bytes depend only on the skeleton. Throws Error (kIo, kBadParams for
/// an unknown extension).
void write_skeleton(const Result& result, const std::string& path);

/// The same for a bare skeleton; the JSON "params" object is then empty.
void write_skeleton(const Skeleton& skeleton, const std::string& path);

/// Further skeleton formats, chosen by extension like the four above:
///   .vtk   VTK legacy POLYDATA (ascii): POINTS (the nodes), LINES (one polyline per branch of
///          split_into_branches, a branch node shared by the branches that meet there), point
///          data "radius" (double) and "component" (int), cell data "branch_id", "parent_branch"
///          (-1 for a stem) and "branch_order" (0 for a stem). Opens in ParaView and VMTK.
///   .vtp   the same as VTK XML PolyData (ascii DataArrays).
///   .csv   the cylinder table of tree (QSM) tools: a header row, then one row per skeleton edge,
///          branch by branch, each branch's edges from its start: start_x, start_y, start_z,
///          end_x, end_y, end_z, radius, length, branch_id, parent_branch, branch_order. The
///          radius is the mean of the two nodes' radii, except on a branch's first edge out of a
///          branch node, which takes its end node's radius (the branch node's section measures
///          the parent branch). Branch ids are 0-based, as in the .vtk and branches files.
/// The skeleton formats' names (the extensions without the dot), for help texts and messages.
std::string skeleton_format_names();

/// True when `name` ("swc", "VTP", ...) is one of them.
bool is_skeleton_format(const std::string& name);

/// The bytes write_skeleton would write in format `name` (an extension without the dot), for
/// writing to standard output. Throws Error(kBadParams) for an unknown format.
std::string format_skeleton(const Result& result, const std::string& name);
std::string format_skeleton(const Skeleton& skeleton, const std::string& name);

/// The skeleton as per-branch polylines, JSON: {"generator": "geoskel VERSION", "branches": [
/// {"id", "parent" (-1 for a stem), "order" (0 for a stem), "component", "length" (cloud units),
/// "mean_radius" (length-weighted mean of the branch's cylinder radii, as in the .csv table; a
/// one-node branch: its node's radius), "nodes" (1-based node ids of the .swc/.json skeleton),
/// "points" ([[x, y, z], ...], one per node)}]}. Branches as split_into_branches numbers them.
std::string format_branches_json(const Skeleton& skeleton);

/// Writes format_branches_json atomically to `path` (any name; the CLI's --branches option).
void write_branches_json(const Skeleton& skeleton, const std::string& path);

/// Writes the input points with their labels as a binary little-endian PLY: x, y, z (float64),
/// distance (float64, geodesic distance to the source, -1 where unreachable), level (int32,
/// -1 below the first level), node (int32, skeleton node index, 0-based), component (int32)
/// and fit_distance (float32, signed distance to the tube surface in local radii, see
/// fit_score.hpp; NaN when labels.fit_distance is empty). Atomic like write_skeleton.
void write_labels_ply(const PointCloud& cloud, const PointLabels& labels, const std::string& path);

/// Writes `contents` to `path` through a temporary file beside it and a rename.
/// Refuses (Error kIo) when `path` names an existing directory. While a StagedWrites is open
/// on this thread (staged_writes.hpp), only the temporary file is written; the rename waits
/// for its commit.
void write_file_atomically(const std::string& path, const std::string& contents);

}  // namespace geoskel
