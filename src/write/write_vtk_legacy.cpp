// Formats a skeleton as VTK legacy POLYDATA, ascii: the nodes as POINTS, one LINES cell (a
// polyline) per branch, the radius and component per point and the branch's id, parent and
// order per cell. The radius and branch id are the active SCALARS; the others are FIELD
// arrays, which a plain vtkPolyDataReader reads too (it reads only the first SCALARS). Ascii rather
// than binary: the legacy binary form is big-endian raw data with no compression, skeletons are
// small, and ascii keeps the bytes readable and diffable. Version 3.0 of the legacy format, the one
// every VTK (5 to 9) and VMTK reads. Each loop edge is one more two-point line after the
// branches, with branch id, parent and order -1.
#include "geoskel/branches.hpp"
#include "geoskel/version.hpp"
#include "write/format_number.hpp"
#include "write/skeleton_formats.hpp"

namespace geoskel::detail {
namespace {

template <typename Value, typename Get>
void append_scalars(std::string& out, const char* name, const char* type, std::size_t count,
                    Get get) {
  out += "SCALARS ";
  out += name;
  out += ' ';
  out += type;
  out += " 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < count; ++i) {
    append_number(out, static_cast<Value>(get(i)));
    out += '\n';
  }
}

// An array of a FIELD block: "NAME 1 COUNT TYPE" and the values.
template <typename Value, typename Get>
void append_field_array(std::string& out, const char* name, const char* type, std::size_t count,
                        Get get) {
  out += name;
  out += " 1 ";
  append_number(out, count);
  out += ' ';
  out += type;
  out += '\n';
  for (std::size_t i = 0; i < count; ++i) {
    append_number(out, static_cast<Value>(get(i)));
    out += '\n';
  }
}

}  // namespace

std::string format_vtk_legacy(const Skeleton& skeleton, const Result* /*report*/) {
  const std::vector<Branch> branches = split_into_branches(skeleton);
  std::string out = "# vtk DataFile Version 3.0\ngeoskel ";
  out += kVersion;
  out += " skeletal curves\nASCII\nDATASET POLYDATA\nPOINTS ";
  append_number(out, skeleton.size());
  out += " double\n";
  out.reserve(out.size() + skeleton.size() * 96);
  for (const SkeletonNode& node : skeleton.nodes) {
    append_point(out, node.position);
    out += '\n';
  }
  const std::size_t loop_count = skeleton.loop_edges.size();
  const std::size_t cell_count = branches.size() + loop_count;
  std::size_t line_size = 3 * loop_count;
  for (const Branch& branch : branches) line_size += branch.nodes.size() + 1;
  out += "LINES ";
  append_number(out, cell_count);
  out += ' ';
  append_number(out, line_size);
  out += '\n';
  for (const Branch& branch : branches) {
    append_number(out, branch.nodes.size());
    for (const std::uint32_t node : branch.nodes) {
      out += ' ';
      append_number(out, node);
    }
    out += '\n';
  }
  for (const auto& [a, b] : skeleton.loop_edges) {
    out += "2 ";
    append_number(out, a);
    out += ' ';
    append_number(out, b);
    out += '\n';
  }
  out += "POINT_DATA ";
  append_number(out, skeleton.size());
  out += '\n';
  append_scalars<double>(out, "radius", "double", skeleton.size(),
                         [&](std::size_t i) { return skeleton.nodes[i].radius; });
  out += "FIELD FieldData 1\n";
  append_field_array<std::int64_t>(out, "component", "int", skeleton.size(),
                                   [&](std::size_t i) { return skeleton.nodes[i].component; });
  if (cell_count == 0) return out;
  out += "CELL_DATA ";
  append_number(out, cell_count);
  out += '\n';
  const std::size_t branch_count = branches.size();
  append_scalars<std::int64_t>(out, "branch_id", "int", cell_count, [&](std::size_t b) {
    return b < branch_count ? static_cast<std::int64_t>(b) : -1;
  });
  out += "FIELD FieldData 2\n";
  append_field_array<std::int64_t>(out, "parent_branch", "int", cell_count, [&](std::size_t b) {
    return b < branch_count ? static_cast<std::int64_t>(branches[b].parent) : -1;
  });
  append_field_array<std::int64_t>(out, "branch_order", "int", cell_count, [&](std::size_t b) {
    return b < branch_count ? static_cast<std::int64_t>(branches[b].order) : -1;
  });
  return out;
}

}  // namespace geoskel::detail
