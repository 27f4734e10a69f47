// numpy <-> PointCloud, Skeleton and PointLabels.

#include "numpy_arrays.hpp"

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace py = pybind11;

namespace geoskel::python {
namespace {

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using IntArray = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

std::string shape_text(const py::array& array) {
  std::string out = "(";
  for (py::ssize_t i = 0; i < array.ndim(); ++i) {
    if (i > 0) out += ", ";
    out += std::to_string(array.shape(i));
  }
  return out + (array.ndim() == 1 ? ",)" : ")");
}

std::string type_name(py::handle value) { return py::str(py::type::of(value).attr("__name__")); }

/// `value` as a C-ordered float64 array of `columns` columns (0: one dimension), or ValueError.
DoubleArray as_double_array(py::handle value, const std::string& name, py::ssize_t columns) {
  DoubleArray array = DoubleArray::ensure(value);
  if (!array) {
    throw py::value_error(name + " must be an array of numbers, got " + type_name(value));
  }
  const bool ok = columns == 0 ? array.ndim() == 1 : array.ndim() == 2 && array.shape(1) == columns;
  if (!ok) {
    throw py::value_error(name + " must have shape " + (columns == 0 ? "(N,)" : "(N, 3)") +
                          ", got " + shape_text(array));
  }
  return array;
}

template <typename T>
py::array_t<T> vector_to_array(const std::vector<T>& values) {
  py::array_t<T> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

/// The field `name` of a mapping or an object; none when absent.
py::object field_of(py::handle arrays, const char* name) {
  if (py::isinstance<py::dict>(arrays) || py::hasattr(arrays, "keys")) {
    return arrays.contains(name) ? py::reinterpret_borrow<py::object>(arrays[name]) : py::none();
  }
  return py::getattr(arrays, name, py::none());
}

/// An optional per-node column, checked to have one value per node.
template <typename T, typename Array>
std::vector<T> optional_column(py::handle arrays, const char* name, std::size_t count, T fallback) {
  std::vector<T> out(count, fallback);
  py::object value = field_of(arrays, name);
  if (value.is_none()) return out;
  Array array = Array::ensure(value);
  if (!array || array.ndim() != 1 || static_cast<std::size_t>(array.shape(0)) != count) {
    throw py::value_error(std::string(name) + " must be an array of shape (" +
                          std::to_string(count) + ",) like the nodes");
  }
  for (std::size_t i = 0; i < count; ++i) out[i] = static_cast<T>(array.data()[i]);
  return out;
}

}  // namespace

PointCloud cloud_from_array(py::handle points) {
  py::object source = py::reinterpret_borrow<py::object>(points);
  if (!py::isinstance<py::array>(points) && py::hasattr(points, "points")) {
    source = points.attr("points");  // an Open3D point cloud, or anything shaped like one
  }
  const DoubleArray array = as_double_array(source, "points", 3);
  PointCloud cloud;
  cloud.points.resize(static_cast<std::size_t>(array.shape(0)));
  const double* xyz = array.data();
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    cloud.points[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
    if (!is_finite(cloud.points[i])) {
      throw py::value_error("points[" + std::to_string(i) + "] is not finite");
    }
  }
  return cloud;
}

py::array_t<double> cloud_to_array(const PointCloud& cloud) {
  py::array_t<double> out({static_cast<py::ssize_t>(cloud.size()), py::ssize_t{3}});
  double* xyz = out.mutable_data();
  for (const Vec3& p : cloud.points) {
    *xyz++ = p.x;
    *xyz++ = p.y;
    *xyz++ = p.z;
  }
  return out;
}

py::dict skeleton_to_arrays(const Skeleton& skeleton) {
  const std::size_t count = skeleton.size();
  py::array_t<double> nodes({static_cast<py::ssize_t>(count), py::ssize_t{3}});
  std::vector<double> radii(count);
  std::vector<std::int32_t> parents(count), levels(count), components(count);
  std::vector<std::int32_t> edges;
  double* xyz = nodes.mutable_data();
  for (std::size_t i = 0; i < count; ++i) {
    const SkeletonNode& node = skeleton.nodes[i];
    *xyz++ = node.position.x;
    *xyz++ = node.position.y;
    *xyz++ = node.position.z;
    radii[i] = node.radius;
    parents[i] = node.parent;
    levels[i] = node.level;
    components[i] = static_cast<std::int32_t>(node.component);
    if (node.parent >= 0) {
      edges.push_back(node.parent);
      edges.push_back(static_cast<std::int32_t>(i));
    }
  }
  py::array_t<std::int32_t> edge_array(
      {static_cast<py::ssize_t>(edges.size() / 2), py::ssize_t{2}});
  std::copy(edges.begin(), edges.end(), edge_array.mutable_data());
  py::dict out;
  out["nodes"] = nodes;
  out["radii"] = vector_to_array(radii);
  out["parents"] = vector_to_array(parents);
  out["levels"] = vector_to_array(levels);
  out["node_components"] = vector_to_array(components);
  out["edges"] = edge_array;
  // Extra, non-tree edges (Params::keep_loops), (L, 2) node indices; empty without loops.
  py::array_t<std::int32_t> loop_array(
      {static_cast<py::ssize_t>(skeleton.loop_edges.size()), py::ssize_t{2}});
  std::int32_t* loop_ends = loop_array.mutable_data();
  for (const auto& [a, b] : skeleton.loop_edges) {
    *loop_ends++ = a;
    *loop_ends++ = b;
  }
  out["loop_edges"] = loop_array;
  out["branch_nodes"] = count_branch_nodes(skeleton);
  return out;
}

Skeleton skeleton_from_arrays(py::handle arrays) {
  const py::object nodes_value = field_of(arrays, "nodes");
  const py::object parents_value = field_of(arrays, "parents");
  if (nodes_value.is_none() || parents_value.is_none()) {
    throw py::value_error("a skeleton needs 'nodes' (M, 3) and 'parents' (M,), got " +
                          type_name(arrays));
  }
  const DoubleArray nodes = as_double_array(nodes_value, "nodes", 3);
  const std::size_t count = static_cast<std::size_t>(nodes.shape(0));
  const std::vector<std::int64_t> parents =
      optional_column<std::int64_t, IntArray>(arrays, "parents", count, -1);
  const std::vector<double> radii =
      optional_column<double, DoubleArray>(arrays, "radii", count, 0.0);
  const std::vector<std::int64_t> levels =
      optional_column<std::int64_t, IntArray>(arrays, "levels", count, -1);
  const std::vector<std::int64_t> components =
      optional_column<std::int64_t, IntArray>(arrays, "node_components", count, 0);
  Skeleton skeleton;
  skeleton.nodes.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    SkeletonNode& node = skeleton.nodes[i];
    node.position = {nodes.data()[3 * i], nodes.data()[3 * i + 1], nodes.data()[3 * i + 2]};
    if (!is_finite(node.position) || !std::isfinite(radii[i])) {
      throw py::value_error("node " + std::to_string(i) + " is not finite");
    }
    if (parents[i] < -1 || parents[i] >= static_cast<std::int64_t>(i)) {
      throw py::value_error("parents[" + std::to_string(i) + "] = " + std::to_string(parents[i]) +
                            ": a parent must be -1 or an earlier node");
    }
    node.parent = static_cast<std::int32_t>(parents[i]);
    node.radius = radii[i];
    node.level = static_cast<std::int32_t>(levels[i]);
    node.component = static_cast<std::uint32_t>(components[i] < 0 ? 0 : components[i]);
  }
  return skeleton;
}

py::dict labels_to_arrays(const PointLabels& labels) {
  py::dict out;
  out["node"] = vector_to_array(labels.node);
  out["distance"] = vector_to_array(labels.distance);
  out["level"] = vector_to_array(labels.level);
  std::vector<std::int32_t> components(labels.component.begin(), labels.component.end());
  out["component"] = vector_to_array(components);
  if (!labels.fit_distance.empty()) out["fit_distance"] = vector_to_array(labels.fit_distance);
  return out;
}

}  // namespace geoskel::python
