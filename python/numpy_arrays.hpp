#pragma once

// Conversions between numpy arrays and geoskel's plain data types. Every conversion copies:
// the arrays handed out own their data and stay valid after the C++ objects are gone.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "geoskel/point_cloud.hpp"
#include "geoskel/result.hpp"
#include "geoskel/skeleton.hpp"

namespace geoskel::python {

/// A cloud from an (N, 3) array-like of numbers in any dtype and memory order, or from any
/// object with a `points` attribute that is one (an open3d.geometry.PointCloud). Raises
/// ValueError for anything else (wrong shape, not numbers) and for a non-finite coordinate.
PointCloud cloud_from_array(pybind11::handle points);

/// (N, 3) float64.
pybind11::array_t<double> cloud_to_array(const PointCloud& cloud);

/// "nodes" (M, 3) float64, "radii" (M,) float64, "parents" (M,) int32 (-1 at a root),
/// "levels" (M,) int32, "node_components" (M,) int32, "edges" (E, 2) int32 as (parent, child),
/// "branch_nodes" int.
pybind11::dict skeleton_to_arrays(const Skeleton& skeleton);

/// The inverse, from any mapping or object with "nodes" (M, 3) and "parents" (M,) and
/// optionally "radii", "levels" and "node_components" of shape (M,). Raises ValueError for
/// wrong shapes, non-finite values and a parent that is not -1 or an earlier node.
Skeleton skeleton_from_arrays(pybind11::handle arrays);

/// "node", "level", "component" (N,) int32 and "distance" (N,) float64, and "fit_distance"
/// (N,) float64 where the fit was computed (NaN for the points left out of a fit sample, see
/// Params::fit_point_limit).
pybind11::dict labels_to_arrays(const PointLabels& labels);

}  // namespace geoskel::python
