#include "real_data.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "evaluate/segment_index.hpp"
#include "evaluate_real_case.hpp"
#include "geoskel/error.hpp"
#include "geoskel/read.hpp"

namespace geoskel::bench {
namespace {

namespace fs = std::filesystem;

/// Median distance of the points to the reference's edges (brute force: a few thousand of
/// each): the typical radius of a tube scan around a radius-less reference.
double median_distance(const PointCloud& cloud, const Skeleton& reference) {
  std::vector<double> distances;
  distances.reserve(cloud.size());
  for (const Vec3 p : cloud.points) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& node : reference.nodes) {
      if (node.parent < 0) continue;
      best = std::min(best, evaluate::distance_to_segment(
                                reference.nodes[static_cast<std::size_t>(node.parent)].position,
                                node.position, p));
    }
    distances.push_back(best);
  }
  const auto middle = distances.begin() + static_cast<std::ptrdiff_t>(distances.size() / 2);
  std::nth_element(distances.begin(), middle, distances.end());
  return *middle;
}

std::optional<PointCloud> read_cloud(const std::string& path) {
  if (!fs::exists(path)) return std::nullopt;
  try {
    return read_point_cloud(path);
  } catch (const Error&) {
    return std::nullopt;
  }
}

std::optional<Skeleton> read_reference(const std::string& path) {
  if (!fs::exists(path)) return std::nullopt;
  try {
    return read_skeleton(path);
  } catch (const Error&) {
    return std::nullopt;
  }
}

void add_tree_point_cloud(const std::string& folder, bool quick, std::vector<RealCase>& cases,
                          std::vector<std::string>& notes) {
  const std::vector<std::string> sizes = quick
                                             ? std::vector<std::string>{"small"}
                                             : std::vector<std::string>{"small", "medium", "large"};
  const std::vector<std::string> variants = quick ? std::vector<std::string>{"res_100"}
                                                  : std::vector<std::string>{"res_50",
                                                                             "res_100",
                                                                             "res_150",
                                                                             "res_100_missing_2_50",
                                                                             "res_100_missing_3_90",
                                                                             "res_100_noise_30_20",
                                                                             "res_100_noise_30_30",
                                                                             "res_100_noise_30_50",
                                                                             "res_100_uneven"};
  for (const auto& size : sizes) {
    const std::string stem = folder + "/trees/tree_" + size + "_0";
    const auto reference = read_reference(stem + ".skel.obj");
    const auto clean = read_cloud(stem + "_res_150.ply");
    if (!reference || !clean) {
      notes.push_back("tree_" + size + "_0: skipped (reference or res_150 scan missing)");
      continue;
    }
    const double scale = median_distance(*clean, *reference);
    notes.push_back("tree_" + size + "_0: r = " + format_cell("%.4g", scale) +
                    " (median distance of the res_150 scan's points to the ground truth; the "
                    "ground truth has no radii), source lowest-y (Y is up)");
    for (const auto& variant : variants) {
      auto cloud = read_cloud(stem + "_" + variant + ".ply");
      if (!cloud) {
        notes.push_back("tree_" + size + "_0 " + variant + ": skipped (missing)");
        continue;
      }
      cases.push_back({"tree_" + size + "_0", variant, std::move(*cloud), *reference, scale,
                       parse_source("lowest-y")});
    }
  }
}

void add_archi_tree(const std::string& folder, std::vector<RealCase>& cases,
                    std::vector<std::string>& notes) {
  auto cloud = read_cloud(folder + "/trees/Tree_1_point_cloud.xyz");
  const auto reference = read_reference(folder + "/trees/Tree_1.skel.obj");
  if (!cloud || !reference) {
    notes.push_back("Tree_1 (aRchi): skipped (cloud or Tree_1.skel.obj missing)");
    return;
  }
  const double scale = median_distance(*cloud, *reference);
  notes.push_back("Tree_1 (aRchi): r = " + format_cell("%.4g", scale) +
                  " (median distance of the points to the TreeQSM skeleton, a reference and "
                  "not truth), source lowest-z");
  cases.push_back(
      {"Tree_1 (aRchi)", "TLS", std::move(*cloud), *reference, scale, parse_source("lowest-z")});
}

/// The vmtk radii ("x y z radius", the OBJ's vertex order) put on the reference's nodes by
/// position: read_skeleton merges and reorders the polylines' vertices.
bool attach_radii(const std::string& path, Skeleton& reference) {
  std::ifstream in(path);
  std::vector<std::pair<Vec3, double>> table;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    Vec3 p;
    double r = 0.0;
    if (fields >> p.x >> p.y >> p.z >> r) table.push_back({p, r});
  }
  if (table.empty()) return false;
  for (auto& node : reference.nodes) {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& [p, r] : table) {
      const double d = distance(p, node.position);
      if (d < best) {
        best = d;
        node.radius = r;
      }
    }
  }
  return true;
}

void add_aorta(const std::string& folder, std::vector<RealCase>& cases,
               std::vector<std::string>& notes) {
  auto cloud = read_cloud(folder + "/vessels/aorta-surface.off");
  auto reference = read_reference(folder + "/vessels/aorta-centerline.obj");
  if (!cloud || !reference ||
      !attach_radii(folder + "/vessels/aorta-centerline_points_radius.txt", *reference)) {
    notes.push_back("aorta: skipped (surface, centerline or radii missing)");
    return;
  }
  notes.push_back(
      "aorta: the OFF surface's vertices (read_point_cloud); r = vmtk's maximum inscribed "
      "sphere radius; source auto. "
      "The vmtk centerline is a reference, not truth.");
  cases.push_back({"aorta (vmtk)", "surface vertices", std::move(*cloud), std::move(*reference),
                   0.0, SourceSpec{}});
}

}  // namespace

std::vector<TextTable> real_data_tables(const std::string& folder,
                                        const std::vector<Configuration>& configurations,
                                        bool quick) {
  if (!fs::is_directory(folder)) {
    TextTable absent;
    absent.title = "Real data";
    absent.notes.push_back("skipped: " + folder +
                           " is absent (pass the data folder as an argument)");
    return {absent};
  }
  std::vector<RealCase> cases;
  std::vector<std::string> notes;
  add_tree_point_cloud(folder, quick, cases, notes);
  if (!quick) add_archi_tree(folder, cases, notes);
  add_aorta(folder, cases, notes);
  std::vector<TextTable> tables;
  for (const auto& config : configurations) {
    TextTable table;
    table.title = "Real data, " + config.name;
    table.header = case_header();
    for (const auto& c : cases) table.rows.push_back(case_cells(evaluate_real_case(c, config)));
    table.notes = notes;
    tables.push_back(std::move(table));
  }
  return tables;
}

}  // namespace geoskel::bench
