// Formats a skeleton as a cylinder table, the form tree (QSM) tools such as TreeQSM report: a
// header row, then one row per skeleton edge, branch by branch, with its start and end point,
// radius (branch_cylinders.hpp), length, branch id, parent branch and branch order. Plain
// comma-separated values without quoting: every field is a number.
#include "geoskel/branches.hpp"
#include "write/branch_cylinders.hpp"
#include "write/format_number.hpp"
#include "write/skeleton_formats.hpp"

namespace geoskel::detail {

std::string format_cylinder_csv(const Skeleton& skeleton, const Result* /*report*/) {
  const std::vector<Branch> branches = split_into_branches(skeleton);
  std::string out =
      "start_x,start_y,start_z,end_x,end_y,end_z,radius,length,branch_id,parent_branch,"
      "branch_order\n";
  out.reserve(out.size() + skeleton.size() * 160);
  for (std::size_t b = 0; b < branches.size(); ++b) {
    const Branch& branch = branches[b];
    for (std::size_t e = 0; e + 1 < branch.nodes.size(); ++e) {
      const Vec3 start = skeleton.nodes[branch.nodes[e]].position;
      const Vec3 end = skeleton.nodes[branch.nodes[e + 1]].position;
      for (const double value : {start.x, start.y, start.z, end.x, end.y, end.z,
                                 cylinder_radius(skeleton, branch, e), distance(start, end)}) {
        append_number(out, value);
        out += ',';
      }
      append_number(out, b);
      out += ',';
      append_number(out, branch.parent);
      out += ',';
      append_number(out, branch.order);
      out += '\n';
    }
  }
  return out;
}

}  // namespace geoskel::detail
