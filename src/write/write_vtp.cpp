// Formats a skeleton as VTK XML PolyData (.vtp) with ascii DataArrays: the same content as the
// legacy .vtk file (points, one polyline per branch, radius and component per point, branch id,
// parent and order per cell; loop edges as two-point lines after the branches, with branch id,
// parent and order -1). Ascii keeps the bytes deterministic and readable; skeletons are
// small enough that base64 would save little.
#include "geoskel/branches.hpp"
#include "geoskel/version.hpp"
#include "write/format_number.hpp"
#include "write/skeleton_formats.hpp"

namespace geoskel::detail {
namespace {

template <typename Value, typename Get>
void append_array(std::string& out, const char* type, const char* name, std::size_t components,
                  std::size_t count, Get get) {
  out += "<DataArray type=\"";
  out += type;
  out += '"';
  if (name != nullptr) {
    out += " Name=\"";
    out += name;
    out += '"';
  }
  if (components > 1) {
    out += " NumberOfComponents=\"";
    append_number(out, components);
    out += '"';
  }
  out += " format=\"ascii\">\n";
  for (std::size_t i = 0; i < count; ++i) {
    append_number(out, static_cast<Value>(get(i)));
    out += (i + 1) % (components > 1 ? components : 1) == 0 ? '\n' : ' ';
  }
  out += "</DataArray>\n";
}

}  // namespace

std::string format_vtp(const Skeleton& skeleton, const Result* /*report*/) {
  const std::vector<Branch> branches = split_into_branches(skeleton);
  std::vector<std::int64_t> connectivity, offsets;
  for (const Branch& branch : branches) {
    connectivity.insert(connectivity.end(), branch.nodes.begin(), branch.nodes.end());
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
  }
  for (const auto& [a, b] : skeleton.loop_edges) {
    connectivity.push_back(a);
    connectivity.push_back(b);
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
  }
  const std::size_t branch_count = branches.size();
  const std::size_t cell_count = offsets.size();
  // Per cell, a branch's value, or -1 on a loop edge's cell.
  const auto per_cell = [branch_count](auto value) {
    return [branch_count, value](std::size_t b) {
      return b < branch_count ? static_cast<std::int64_t>(value(b)) : std::int64_t{-1};
    };
  };
  std::string out = "<?xml version=\"1.0\"?>\n<!-- geoskel ";
  out += kVersion;
  out += " skeletal curves -->\n";
  out += "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n<PolyData>\n";
  out += "<Piece NumberOfPoints=\"";
  append_number(out, skeleton.size());
  out += "\" NumberOfVerts=\"0\" NumberOfLines=\"";
  append_number(out, cell_count);
  out += "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n";
  out.reserve(out.size() + skeleton.size() * 120);

  out += "<PointData Scalars=\"radius\">\n";
  append_array<double>(out, "Float64", "radius", 1, skeleton.size(),
                       [&](std::size_t i) { return skeleton.nodes[i].radius; });
  append_array<std::int64_t>(out, "Int32", "component", 1, skeleton.size(),
                             [&](std::size_t i) { return skeleton.nodes[i].component; });
  out += "</PointData>\n<CellData Scalars=\"branch_id\">\n";
  append_array<std::int64_t>(out, "Int32", "branch_id", 1, cell_count,
                             per_cell([](std::size_t b) { return b; }));
  append_array<std::int64_t>(out, "Int32", "parent_branch", 1, cell_count,
                             per_cell([&](std::size_t b) { return branches[b].parent; }));
  append_array<std::int64_t>(out, "Int32", "branch_order", 1, cell_count,
                             per_cell([&](std::size_t b) { return branches[b].order; }));
  out += "</CellData>\n<Points>\n";
  append_array<double>(out, "Float64", "Points", 3, 3 * skeleton.size(), [&](std::size_t i) {
    const Vec3& p = skeleton.nodes[i / 3].position;
    return i % 3 == 0 ? p.x : i % 3 == 1 ? p.y : p.z;
  });
  out += "</Points>\n<Lines>\n";
  append_array<std::int64_t>(out, "Int64", "connectivity", 1, connectivity.size(),
                             [&](std::size_t i) { return connectivity[i]; });
  append_array<std::int64_t>(out, "Int64", "offsets", 1, offsets.size(),
                             [&](std::size_t i) { return offsets[i]; });
  out += "</Lines>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  return out;
}

}  // namespace geoskel::detail
