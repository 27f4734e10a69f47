// The geoskel Python module: a thin layer over the library, numpy arrays in and out.
//
//   import geoskel
//   result = geoskel.extract(points, source="lowest-z")    # points: (N, 3) array-like
//   result.nodes, result.radii, result.parents, result.edges, result.labels["node"]
//   geoskel.write_skeleton(result, "tree.swc")
//
// geoskel::Error becomes geoskel.Error (a ValueError) with the same message and its kind,
// path and line as attributes. Extraction, reading and writing release the GIL.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <string>
#include <vector>

#include "geoskel/geoskel.hpp"
#include "keyword_params.hpp"
#include "numpy_arrays.hpp"

namespace py = pybind11;

namespace geoskel::python {
namespace {

/// A skeleton with its arrays made once, read through attributes or like a dict.
struct SkeletonObject {
  Skeleton skeleton;
  py::dict arrays;
};

/// A Result: the skeleton's arrays plus labels, parameters as used, component reports and
/// timings. Keeps the C++ Result so that write_skeleton writes the same bytes as the CLI.
struct ResultObject {
  Result result;
  py::dict arrays;
};

const char* kind_name(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::kIo:
      return "io";
    case ErrorKind::kFormat:
      return "format";
    case ErrorKind::kBadGeometry:
      return "bad_geometry";
    case ErrorKind::kBadParams:
      return "bad_params";
    case ErrorKind::kLimit:
      return "limit";
  }
  return "unknown";
}

void register_error(py::module_& m) {
  // Never freed: a static py::object would be released after the interpreter is gone.
  static auto* error_type = new py::exception<Error>(m, "Error", PyExc_ValueError);
  error_type->doc() =
      "A geoskel error: what went wrong, as the command line prints it. Attributes: kind "
      "('io', 'format', 'bad_geometry', 'bad_params', 'limit'), path ('' where none) and line "
      "(0 where none). A subclass of ValueError.";
  py::register_exception_translator([](std::exception_ptr pointer) {
    try {
      if (pointer) std::rethrow_exception(pointer);
    } catch (const Error& e) {
      py::object error = py::handle(error_type->ptr())(e.what());
      error.attr("kind") = kind_name(e.kind());
      error.attr("path") = e.path();
      error.attr("line") = e.line();
      PyErr_SetObject(error_type->ptr(), error.ptr());
    }
  });
}

py::list component_reports(const std::vector<ComponentReport>& components) {
  py::list out;
  for (const ComponentReport& c : components) {
    py::dict report;
    report["point_count"] = c.point_count;
    report["source"] = c.source;
    report["max_distance"] = c.max_distance;
    report["level_count"] = c.level_count;
    report["node_count"] = c.node_count;
    out.append(report);
  }
  return out;
}

ResultObject make_result_object(Result result) {
  ResultObject object{std::move(result), {}};
  const Result& r = object.result;
  object.arrays = skeleton_to_arrays(r.skeleton);
  object.arrays["labels"] = labels_to_arrays(r.labels);
  object.arrays["params"] = params_to_dict(r.params);
  object.arrays["components"] = component_reports(r.components);
  object.arrays["point_count"] = r.labels.node.size();
  object.arrays["mean_edge_length"] = r.mean_edge_length;
  object.arrays["outlier_count"] = r.outlier_count;
  object.arrays["dropped_component_points"] = r.dropped_component_points;
  object.arrays["dropped_component_count"] = r.dropped_component_count;
  object.arrays["plane_count"] = r.plane_count;
  object.arrays["join_count"] = r.join_count;
  object.arrays["fit"] = py::none();
  if (r.has_fit) {
    py::dict fit;
    fit["median_r"] = r.fit.median_r;
    fit["p95_r"] = r.fit.p95_r;
    fit["far_share"] = r.fit.far_share;
    fit["far_threshold_r"] = r.fit.far_threshold_r;
    fit["point_count"] = r.fit.point_count;
    object.arrays["fit"] = fit;
  }
  py::dict timings;
  for (const StageTiming& t : r.timings) timings[py::str(t.stage)] = t.seconds;
  object.arrays["timings"] = timings;
  return object;
}

SkeletonObject make_skeleton_object(Skeleton skeleton) {
  SkeletonObject object{std::move(skeleton), {}};
  object.arrays = skeleton_to_arrays(object.skeleton);
  return object;
}

/// A Skeleton, a Result or any mapping or object of arrays (see skeleton_from_arrays).
Skeleton skeleton_of(py::handle value) {
  if (py::isinstance<SkeletonObject>(value)) return value.cast<const SkeletonObject&>().skeleton;
  if (py::isinstance<ResultObject>(value)) return value.cast<const ResultObject&>().result.skeleton;
  return skeleton_from_arrays(value);
}

ResultObject extract(py::handle points, const py::kwargs& keywords) {
  const Params params = params_from_keywords(keywords);
  const PointCloud cloud = cloud_from_array(points);
  Result result;
  {
    py::gil_scoped_release release;
    result = extract_skeleton(cloud, params);
  }
  return make_result_object(std::move(result));
}

py::array_t<double> read_cloud(const std::filesystem::path& path) {
  PointCloud cloud;
  {
    py::gil_scoped_release release;
    cloud = read_point_cloud(path.string());
  }
  return cloud_to_array(cloud);
}

SkeletonObject read_skeleton_file(const std::filesystem::path& path) {
  Skeleton skeleton;
  {
    py::gil_scoped_release release;
    skeleton = read_skeleton(path.string());
  }
  return make_skeleton_object(std::move(skeleton));
}

void write_skeleton_file(py::handle value, const std::filesystem::path& path) {
  if (py::isinstance<ResultObject>(value)) {
    const Result& result = value.cast<const ResultObject&>().result;
    py::gil_scoped_release release;
    write_skeleton(result, path.string());
    return;
  }
  const Skeleton skeleton = skeleton_of(value);
  py::gil_scoped_release release;
  write_skeleton(skeleton, path.string());
}

py::dict score(py::handle skeleton_value, py::handle reference_value, double reference_radius) {
  const Skeleton skeleton = skeleton_of(skeleton_value);
  const Skeleton reference = skeleton_of(reference_value);
  ScoreOptions options;
  options.reference_radius = reference_radius;
  SkeletonScore s;
  {
    py::gil_scoped_release release;
    s = score_skeleton(skeleton, reference, options);
  }
  py::dict out;
  out["mean_distance_r"] = s.mean_distance_r;
  out["p95_distance_r"] = s.p95_distance_r;
  out["max_distance_r"] = s.max_distance_r;
  out["coverage"] = s.coverage;
  out["spurious_share"] = s.spurious_share;
  out["branch_nodes"] = s.branch_nodes;
  out["endpoints"] = s.endpoints;
  out["truth_branch_nodes"] = s.truth_branch_nodes;
  out["truth_endpoints"] = s.truth_endpoints;
  out["branch_position_error_r"] = s.branch_position_error_r;
  out["radius_error"] = s.radius_error;
  out["in_reference_radii"] = s.in_reference_radii;
  out["summary"] = format_score(s);
  return out;
}

/// Attribute and item access to the `arrays` dict of a bound object, plus keys() and
/// to_dict(), so that a result reads like the dict it could have been.
template <typename Object>
void bind_array_access(py::class_<Object>& cls, const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    cls.def_property_readonly(name.c_str(),
                              [name](const Object& o) { return o.arrays[py::str(name)]; });
  }
  cls.def("__getitem__", [](const Object& o, const std::string& key) {
    if (!o.arrays.contains(key)) throw py::key_error(key);
    return o.arrays[py::str(key)];
  });
  cls.def("__contains__",
          [](const Object& o, const std::string& key) { return o.arrays.contains(key); });
  cls.def("keys", [](const Object& o) { return o.arrays.attr("keys")(); });
  cls.def(
      "to_dict", [](const Object& o) { return o.arrays.attr("copy")(); },
      "The arrays and values as a plain dict (the arrays are shared, not copied).");
  cls.def("__len__", [](const Object& o) { return py::len(o.arrays["radii"]); });
}

const std::vector<std::string> kSkeletonNames = {"nodes",      "radii",           "parents",
                                                 "levels",     "node_components", "edges",
                                                 "loop_edges", "branch_nodes"};

std::string extract_doc() {
  return "extract(points, **params) -> Result\n\n"
         "Extracts the skeletal curves of a point cloud (Verroust & Lazarus 1999).\n\n"
         "points: an (N, 3) array-like of numbers (any dtype, C or Fortran order), or an\n"
         "    object with such a `points` attribute (open3d.geometry.PointCloud).\n"
         "params: keywords over geoskel::Params' defaults (unknown ones raise TypeError):\n" +
         describe_keywords() +
         "\nReturns a Result: nodes (M, 3), radii (M,), parents (M,) int32 (-1 at a root),\n"
         "levels, node_components, edges (E, 2) as (parent, child), loop_edges (L, 2)\n"
         "(extra, non-tree edges; empty unless keep_loops), branch_nodes; labels\n"
         "(dict of (N,) arrays: node, distance, level, component); params (as used, after\n"
         "the automatic choices), components (one dict per connected component), counts of\n"
         "points left out, fit (the tubes' fit to the points, or None), timings. Units are the "
         "cloud's. The GIL is released while it\n"
         "runs; the result does not depend on `threads`.\n\n"
         "Raises ValueError for a bad array, geoskel.Error for bad parameters or a cloud\n"
         "that cannot be skeletonized.";
}

}  // namespace
}  // namespace geoskel::python

PYBIND11_MODULE(geoskel, m) {
  using namespace geoskel::python;
  m.doc() = "geoskel: skeletal curves (a tree of 3D curves with radii) from 3D scattered data.";
  m.attr("__version__") = geoskel::kVersion;
  register_error(m);

  py::class_<SkeletonObject> skeleton(m, "Skeleton",
                                      "A skeleton: nodes (M, 3), radii, parents (-1 at a root), "
                                      "levels, node_components, edges (E, 2), branch_nodes.");
  bind_array_access(skeleton, kSkeletonNames);
  skeleton.def("__repr__", [](const SkeletonObject& s) {
    return "<geoskel.Skeleton " + std::to_string(s.skeleton.size()) + " nodes, " +
           std::to_string(geoskel::count_branch_nodes(s.skeleton)) + " branch nodes>";
  });

  py::class_<ResultObject> result(m, "Result", "What geoskel.extract returns (see its doc).");
  std::vector<std::string> result_names = kSkeletonNames;
  for (const char* name : {"labels", "params", "components", "point_count", "mean_edge_length",
                           "outlier_count", "dropped_component_points", "dropped_component_count",
                           "plane_count", "join_count", "fit", "timings"}) {
    result_names.emplace_back(name);
  }
  bind_array_access(result, result_names);
  result.def_property_readonly(
      "skeleton", [](const ResultObject& r) { return make_skeleton_object(r.result.skeleton); },
      "The skeleton alone, as a geoskel.Skeleton.");
  result.def("__repr__", [](const ResultObject& r) {
    return "<geoskel.Result " + std::to_string(r.result.skeleton.size()) + " nodes, " +
           std::to_string(geoskel::count_branch_nodes(r.result.skeleton)) + " branch nodes, " +
           std::to_string(r.result.labels.node.size()) + " points>";
  });

  m.def("extract", &extract, py::arg("points"), extract_doc().c_str());
  m.def(
      "default_params", [] { return params_to_dict(geoskel::Params{}); },
      "The default value of every keyword of extract(), as a dict.");
  m.def("read_point_cloud", &read_cloud, py::arg("path"),
        "Reads a point cloud (.ply, .xyz/.txt/.csv/.pts and the other formats of the command "
        "line) as an (N, 3) float64 array. Raises geoskel.Error naming the file.");
  m.def("read_skeleton", &read_skeleton_file, py::arg("path"),
        "Reads a skeleton or reference centerline (.swc, .json, .obj, .ply) as a "
        "geoskel.Skeleton. Raises geoskel.Error naming the file.");
  m.def("write_skeleton", &write_skeleton_file, py::arg("skeleton"), py::arg("path"),
        "Writes a Result, a Skeleton, or a dict/object with 'nodes' (M, 3) and 'parents' (M,) "
        "(optionally 'radii', 'levels', 'node_components') as .swc, .json, .ply or .obj, by "
        "extension, atomically. A Result writes the same bytes as the command line, its "
        "parameters included in JSON.");
  m.def("score", &score, py::arg("skeleton"), py::arg("reference"),
        py::arg("reference_radius") = 0.0,
        "Scores a skeleton against a reference (both a Result, a Skeleton or arrays, see "
        "write_skeleton): distances in the reference's local radius, coverage, spurious "
        "share, branch and endpoint counts, radius error, as a dict (see "
        "geoskel/evaluate.hpp). reference_radius > 0 replaces the reference's radii.");
}
