// The keyword table between Python and geoskel::Params.

#include "keyword_params.hpp"

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "geoskel/params.hpp"
#include "geoskel/presets.hpp"

namespace py = pybind11;

namespace geoskel::python {
namespace {

struct Keyword {
  const char* name;
  const char* type;
  const char* doc;
  std::function<void(Params&, py::handle)> set;
  std::function<py::object(const Params&)> get;
};

std::string type_of(py::handle value) { return py::str(py::type::of(value).attr("__name__")); }

[[noreturn]] void wrong_type(const char* name, const char* expected, py::handle value) {
  throw py::type_error(std::string(name) + " must be " + expected + ", got " + type_of(value));
}

bool is_bool(py::handle value) {
  if (py::isinstance<py::bool_>(value)) return true;
  // numpy.bool_ is not a Python bool but is one to its users.
  return py::hasattr(value, "dtype") &&
         py::str(value.attr("dtype").attr("kind")).cast<std::string>() == "b";
}

template <typename T>
T cast_value(py::handle value, const char* name);

template <>
int cast_value<int>(py::handle value, const char* name) {
  if (is_bool(value)) wrong_type(name, "an int", value);
  try {
    return value.cast<int>();
  } catch (const py::cast_error&) {
    wrong_type(name, "an int", value);
  }
}

template <>
double cast_value<double>(py::handle value, const char* name) {
  if (is_bool(value) || py::isinstance<py::str>(value)) wrong_type(name, "a number", value);
  try {
    return value.cast<double>();
  } catch (const py::cast_error&) {
    wrong_type(name, "a number", value);
  }
}

template <>
bool cast_value<bool>(py::handle value, const char* name) {
  if (!is_bool(value)) wrong_type(name, "a bool", value);
  return value.cast<bool>();
}

template <typename T>
constexpr const char* type_name() {
  if constexpr (std::is_same_v<T, int>) return "int";
  if constexpr (std::is_same_v<T, double>) return "float";
  return "bool";
}

template <typename T>
Keyword member(const char* name, const char* doc, T Params::*field) {
  return {name, type_name<T>(), doc,
          [name, field](Params& p, py::handle value) { p.*field = cast_value<T>(value, name); },
          [field](const Params& p) { return py::cast(p.*field); }};
}

template <typename T>
Keyword outlier_member(const char* name, const char* doc, T OutlierOptions::*field) {
  return {name, type_name<T>(), doc,
          [name, field](Params& p, py::handle value) {
            p.outliers.*field = cast_value<T>(value, name);
          },
          [field](const Params& p) { return py::cast(p.outliers.*field); }};
}

/// "lowest-z" and the other strings of the command line, an index, or an (x, y, z) coordinate.
SourceSpec source_from(py::handle value) {
  if (py::isinstance<py::str>(value)) return parse_source(value.cast<std::string>());
  if (!is_bool(value) && py::isinstance<py::int_>(value)) {
    return parse_source(py::str(value).cast<std::string>());
  }
  if (py::isinstance<py::sequence>(value) || py::hasattr(value, "__array__")) {
    std::vector<double> xyz;
    try {
      for (const py::handle item : py::module_::import("numpy").attr("ravel")(value)) {
        xyz.push_back(item.cast<double>());
      }
    } catch (const py::error_already_set&) {
      xyz.clear();  // numpy could not read it as numbers
    } catch (const py::cast_error&) {
      xyz.clear();
    }
    if (xyz.size() != 3 || !std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) ||
        !std::isfinite(xyz[2])) {
      throw py::value_error("source as a coordinate must be three finite numbers (x, y, z)");
    }
    SourceSpec spec;
    spec.kind = SourceSpec::Kind::kCoordinate;
    spec.coordinate = {xyz[0], xyz[1], xyz[2]};
    return spec;
  }
  wrong_type("source", "a str, an int index or an (x, y, z) coordinate", value);
}

const std::vector<Keyword>& keywords() {
  static const std::vector<Keyword> table = {
      member("neighbor_count",
             "n: order of the neighborhood graph; 0: min_neighbor_count, its parts joined",
             &Params::neighbor_count),
      member("min_neighbor_count", "the automatic n", &Params::min_neighbor_count),
      member("twig_neighbor_count",
             "the automatic n where twigs are lines of points (over 2 % linear); 0 = off",
             &Params::twig_neighbor_count),
      member("max_neighbor_count",
             "nearest neighbours searched to join the automatic graph's parts",
             &Params::max_neighbor_count),
      member("level_count", "k: number of level sets; 0 = d_max / mean edge length",
             &Params::level_count),
      member("alpha", "first level at alpha * d_max", &Params::alpha),
      member("beta", "last level at beta * d_max", &Params::beta),
      {"source", "str",
       "source point: 'auto', 'lowest-z' (and -x, -y, highest-*), an int index, or (x, y, z)",
       [](Params& p, py::handle value) { p.source = source_from(value); },
       [](const Params& p) { return py::cast(to_string(p.source)); }},
      {"sections", "str", "split of a level set: 'band', 'radius', 'shared-vertex' or 'paper'",
       [](Params& p, py::handle value) {
         if (!py::isinstance<py::str>(value)) wrong_type("sections", "a str", value);
         p.section_rule = parse_section_rule(value.cast<std::string>());
       },
       [](const Params& p) { return py::cast(to_string(p.section_rule)); }},
      member("cut_factor", "threshold of the split, times its scale", &Params::cut_factor),
      member("fit_circles", "axis points by circle fits instead of barycenters",
             &Params::fit_circles),
      member("spur_length", "prune leaf branches shorter than this many radii; 0 keeps all",
             &Params::spur_length),
      member("cap_radius_ratio", "drop end-cap nodes below this share of the branch radius",
             &Params::cap_radius_ratio),
      member("place_branch_nodes", "move branch nodes to where the branches meet",
             &Params::place_branch_nodes),
      member("drop_hole_tips", "remove hole fronts, merge arcs of rings cut by holes",
             &Params::drop_hole_tips),
      member("extend_tips", "extend each closed tip to one radius inside its cap's pole",
             &Params::extend_tips),
      member("smooth_spacing", "resample each branch as a spline at this spacing; 0 = off",
             &Params::smooth_spacing),
      member("max_edge_ratio", "cut graph edges longer than this many n-th-neighbour distances",
             &Params::max_edge_ratio),
      member("bridge_contours", "link the contours of planar scans across their gaps",
             &Params::bridge_contours),
      outlier_member("outlier_ratio", "stray-point ratio to the neighbours' spacing; 0 = off",
                     &OutlierOptions::local_ratio),
      outlier_member("outlier_global_ratio", "stray-point ratio to the cloud's median spacing",
                     &OutlierOptions::global_ratio),
      outlier_member("outlier_neighbor_count", "k of the stray-point test",
                     &OutlierOptions::neighbor_count),
      member("min_component_points", "leave out smaller components (0 = 2 (n + 1), 1 keeps all)",
             &Params::min_component_points),
      member("keep_loops", "add loop edges where branches merge again (Skeleton.loop_edges)",
             &Params::keep_loops),
      member("compute_fit", "score the tubes' fit to the points (Result.fit, labels)",
             &Params::compute_fit),
      member("fit_point_limit", "score the fit on at most this many points (strided); 0 = all",
             &Params::fit_point_limit),
      member("threads", "worker threads, 0 = all cores; results do not depend on it",
             &Params::threads),
  };
  return table;
}

const Keyword* find_keyword(const std::string& name) {
  for (const Keyword& keyword : keywords()) {
    if (name == keyword.name) return &keyword;
  }
  return nullptr;
}

}  // namespace

Params params_from_keywords(const py::kwargs& given) {
  Params params;
  if (given.contains("paper") && given.contains("preset")) {
    throw py::value_error("extract(): paper and preset exclude each other");
  }
  if (given.contains("paper")) {
    if (cast_value<bool>(given["paper"], "paper")) apply_paper_method(params);
  }
  if (given.contains("preset")) {
    const py::handle preset = given["preset"];
    if (!py::isinstance<py::str>(preset)) wrong_type("preset", "a str", preset);
    apply_preset(params, parse_preset(preset.cast<std::string>()));
  }
  for (const auto& [key, value] : given) {
    const std::string name = py::str(key);
    if (name == "paper" || name == "preset") continue;
    const Keyword* keyword = find_keyword(name);
    if (keyword == nullptr) {
      throw py::type_error("extract() got an unexpected keyword argument '" + name + "'");
    }
    keyword->set(params, value);
  }
  validate(params);
  return params;
}

py::dict params_to_dict(const Params& params) {
  py::dict out;
  for (const Keyword& keyword : keywords()) out[keyword.name] = keyword.get(params);
  return out;
}

std::string describe_keywords() {
  const Params defaults;
  std::string out;
  for (const Keyword& keyword : keywords()) {
    out += "    ";
    out += keyword.name;
    out += " (";
    out += keyword.type;
    out += ", default ";
    out += py::repr(keyword.get(defaults)).cast<std::string>();
    out += "): ";
    out += keyword.doc;
    out += "\n";
  }
  out += "    paper (bool, default False): the method as published (applied before the others)\n";
  out +=
      "    preset (str, default None): 'tree', 'vessel' or 'scan' (presets.hpp; applied before "
      "the others)\n";
  return out;
}

}  // namespace geoskel::python
