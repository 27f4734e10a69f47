// Formats and writes a skeleton as per-branch polylines (JSON): one object per branch of
// split_into_branches, one line each, with its topology, length, mean radius, node ids and
// points. Node ids are 1-based like the .swc and .json skeleton files, so the two line up.
#include "geoskel/branches.hpp"
#include "geoskel/version.hpp"
#include "geoskel/write.hpp"
#include "write/branch_cylinders.hpp"
#include "write/format_number.hpp"
#include "write/skeleton_formats.hpp"

namespace geoskel {
namespace {

template <typename Value>
void append_member(std::string& out, const char* key, Value value) {
  out += ",\"";
  out += key;
  out += "\":";
  detail::append_number(out, value);
}

}  // namespace

std::string format_branches_json(const Skeleton& skeleton) {
  const std::vector<Branch> branches = split_into_branches(skeleton);
  std::string out = "{\"generator\":\"geoskel ";
  out += kVersion;
  out += "\",\"branches\":[";
  out.reserve(out.size() + skeleton.size() * 80 + branches.size() * 120);
  for (std::size_t b = 0; b < branches.size(); ++b) {
    const Branch& branch = branches[b];
    out += b == 0 ? "\n{\"id\":" : ",\n{\"id\":";
    detail::append_number(out, b);
    append_member(out, "parent", branch.parent);
    append_member(out, "order", branch.order);
    append_member(out, "component", branch.component);
    append_member(out, "length", branch_length(skeleton, branch));
    append_member(out, "mean_radius", detail::branch_mean_radius(skeleton, branch));
    out += ",\"nodes\":[";
    for (std::size_t i = 0; i < branch.nodes.size(); ++i) {
      if (i > 0) out += ',';
      detail::append_number(out, std::uint64_t{branch.nodes[i]} + 1);
    }
    out += "],\"points\":[";
    for (std::size_t i = 0; i < branch.nodes.size(); ++i) {
      const Vec3& p = skeleton.nodes[branch.nodes[i]].position;
      out += i > 0 ? ",[" : "[";
      detail::append_number(out, p.x);
      out += ',';
      detail::append_number(out, p.y);
      out += ',';
      detail::append_number(out, p.z);
      out += ']';
    }
    out += "]}";
  }
  out += "\n]}\n";
  return out;
}

void write_branches_json(const Skeleton& skeleton, const std::string& path) {
  detail::check_skeleton(skeleton, path);
  write_file_atomically(path, format_branches_json(skeleton));
}

}  // namespace geoskel
