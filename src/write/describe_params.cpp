// Describes the parameters a skeleton was extracted with, on one line, for file headers.
#include "geoskel/params.hpp"
#include "write/format_number.hpp"
#include "write/skeleton_formats.hpp"

namespace geoskel::detail {

std::string describe_params(const Params& params) {
  std::string out;
  auto field = [&out](const char* name, auto value) {
    if (!out.empty()) out += ' ';
    out += name;
    out += '=';
    append_number(out, value);
  };
  field("neighbor_count", params.neighbor_count);
  field("min_neighbor_count", params.min_neighbor_count);
  field("max_neighbor_count", params.max_neighbor_count);
  field("level_count", params.level_count);
  field("alpha", params.alpha);
  field("beta", params.beta);
  out += " source=" + to_string(params.source);
  out += " sections=" + to_string(params.section_rule);
  field("cut_factor", params.cut_factor);
  field("spur_length", params.spur_length);
  field("cap_radius_ratio", params.cap_radius_ratio);
  out += params.place_branch_nodes ? " place_branch_nodes=true" : " place_branch_nodes=false";
  out += params.drop_hole_tips ? " drop_hole_tips=true" : " drop_hole_tips=false";
  out += params.extend_tips ? " extend_tips=true" : " extend_tips=false";
  out += params.fit_circles ? " fit_circles=true" : " fit_circles=false";
  field("smooth_spacing", params.smooth_spacing);
  field("max_edge_ratio", params.max_edge_ratio);
  out += params.bridge_contours ? " bridge_contours=true" : " bridge_contours=false";
  field("outlier_ratio", params.outliers.local_ratio);
  field("outlier_global_ratio", params.outliers.global_ratio);
  field("min_component_points", params.min_component_points);
  // Only when on: files written with the default keep the bytes they always had.
  if (params.keep_loops) out += " keep_loops=true";
  if (params.twig_neighbor_count > 0) field("twig_neighbor_count", params.twig_neighbor_count);
  // No thread count: the output bytes must not depend on it.
  return out;
}

}  // namespace geoskel::detail
