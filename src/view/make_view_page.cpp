// Assembles the viewer page: the template, the inlined three.js, the data payloads and the
// metadata the panel shows.
#include <algorithm>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "geoskel/error.hpp"
#include "geoskel/view.hpp"
#include "geoskel/write.hpp"
#include "view/page_assets.hpp"
#include "view/page_payload.hpp"

namespace geoskel {
namespace {

// Libraries compress once per page at the best ratio; data at a fast level, since float bits
// gain little from harder work.
constexpr int kLibraryLevel = 9;
constexpr int kDataLevel = 1;

void check_inputs(const PointCloud& cloud, const Skeleton& skeleton, const PointValues& values,
                  const ViewOptions& options) {
  if (values.distance.size() != cloud.size() || values.level.size() != cloud.size())
    throw Error(ErrorKind::kBadParams,
                "point values have " + std::to_string(values.distance.size()) + " distances and " +
                    std::to_string(values.level.size()) + " levels for " +
                    std::to_string(cloud.size()) + " points");
  if (options.max_points < 1) throw Error(ErrorKind::kBadParams, "max_points must be >= 1");
  for (std::size_t i = 0; i < skeleton.size(); ++i) {
    const std::int32_t parent = skeleton.nodes[i].parent;
    if (parent >= 0 && static_cast<std::size_t>(parent) >= i)
      throw Error(ErrorKind::kBadParams,
                  "skeleton node " + std::to_string(i) + " comes before its parent");
  }
}

/// Centre of the bounding box of the points and nodes: the origin of the float coordinates.
Vec3 scene_centre(const PointCloud& cloud, const Skeleton& skeleton) {
  bool any = false;
  Vec3 low;
  Vec3 high;
  auto add = [&](const Vec3& p) {
    if (!any) low = high = p;
    any = true;
    low = {std::min(low.x, p.x), std::min(low.y, p.y), std::min(low.z, p.z)};
    high = {std::max(high.x, p.x), std::max(high.y, p.y), std::max(high.z, p.z)};
  };
  for (const Vec3& p : cloud.points) add(p);
  for (const SkeletonNode& n : skeleton.nodes) add(n.position);
  return (low + high) * 0.5;
}

/// Input index of the j-th shown point: an even stride, the same every run.
std::size_t shown_index(std::size_t j, std::size_t total, std::size_t shown) {
  return shown == total ? j
                        : static_cast<std::size_t>(static_cast<std::uint64_t>(j) * total / shown);
}

struct Payload {
  std::string name;
  std::string base64;
};

Payload pack(std::string name, std::string_view bytes, int level) {
  return {std::move(name), detail::base64_encode(detail::zlib_compress(bytes, level))};
}

std::vector<Payload> data_payloads(const PointCloud& cloud, const Skeleton& skeleton,
                                   const PointValues& values, std::size_t shown, Vec3 centre) {
  std::string positions;
  std::string distance;
  std::string level;
  positions.reserve(12 * shown);
  distance.reserve(4 * shown);
  level.reserve(4 * shown);
  for (std::size_t j = 0; j < shown; ++j) {
    const std::size_t i = shown_index(j, cloud.size(), shown);
    const Vec3 p = cloud.points[i] - centre;
    detail::append_float32(positions, static_cast<float>(p.x));
    detail::append_float32(positions, static_cast<float>(p.y));
    detail::append_float32(positions, static_cast<float>(p.z));
    detail::append_float32(distance, static_cast<float>(values.distance[i]));
    detail::append_int32(level, values.level[i]);
  }
  std::string nodes;
  std::string parents;
  for (const SkeletonNode& n : skeleton.nodes) {
    const Vec3 p = n.position - centre;
    detail::append_float32(nodes, static_cast<float>(p.x));
    detail::append_float32(nodes, static_cast<float>(p.y));
    detail::append_float32(nodes, static_cast<float>(p.z));
    detail::append_float32(nodes, static_cast<float>(n.radius));
    detail::append_int32(parents, n.parent);
  }
  std::vector<Payload> out;
  out.push_back(pack("positions", positions, kDataLevel));
  out.push_back(pack("distance", distance, kDataLevel));
  out.push_back(pack("level", level, kDataLevel));
  out.push_back(pack("nodes", nodes, kDataLevel));
  out.push_back(pack("parents", parents, kDataLevel));
  return out;
}

std::string meta_json(const PointCloud& cloud, const Skeleton& skeleton, const PointValues& values,
                      const ViewOptions& options, std::size_t shown, Vec3 centre) {
  using detail::json_number;
  using detail::json_string;
  std::string out = "{\"title\": ";
  out += json_string(options.title);
  out += ", \"info\": [";
  for (std::size_t i = 0; i < options.info.size(); ++i) {
    out += i == 0 ? "[" : ", [";
    out += json_string(options.info[i].first);
    out += ", ";
    out += json_string(options.info[i].second);
    out += "]";
  }
  out += "], \"pointCount\": ";
  out += std::to_string(cloud.size());
  out += ", \"shownCount\": ";
  out += std::to_string(shown);
  out += ", \"nodeCount\": ";
  out += std::to_string(skeleton.size());
  out += ", \"branchCount\": ";
  out += std::to_string(count_branch_nodes(skeleton));
  out += ", \"tipCount\": ";
  out += std::to_string(count_endpoints(skeleton));
  out += ", \"centre\": [";
  out += json_number(centre.x);
  out += ", ";
  out += json_number(centre.y);
  out += ", ";
  out += json_number(centre.z);
  out += "], \"distanceName\": ";
  out += json_string(values.distance_name);
  out += ", \"levelName\": ";
  out += json_string(values.level_name);
  out += ", \"three\": ";
  out += json_string(detail::kThreeJsVersion);
  out += "}";
  return out;
}

std::string payload_elements(const std::vector<Payload>& payloads) {
  std::string out;
  for (const Payload& p : payloads) {
    out += "<script type=\"application/x-geoskel-zlib-base64\" id=\"d-";
    out += p.name;
    out += "\">";
    out += p.base64;
    out += "</script>\n";
  }
  return out;
}

/// The template with each @NAME@ replaced once, in order of appearance.
std::string fill_template(
    std::string_view page,
    const std::vector<std::pair<std::string_view, std::string_view>>& fields) {
  std::string out;
  out.reserve(page.size());
  std::size_t at = 0;
  while (at < page.size()) {
    const std::size_t open = page.find('@', at);
    if (open == std::string_view::npos) break;
    const std::size_t close = page.find('@', open + 1);
    if (close == std::string_view::npos) break;
    const std::string_view name = page.substr(open + 1, close - open - 1);
    const auto field =
        std::find_if(fields.begin(), fields.end(), [&](const auto& f) { return f.first == name; });
    if (field == fields.end()) {  // an '@' of the page itself
      out.append(page.substr(at, close - at));
      at = close;
      continue;
    }
    out.append(page.substr(at, open - at));
    out.append(field->second);
    at = close + 1;
  }
  out.append(page.substr(std::min(at, page.size())));
  return out;
}

}  // namespace

bool view_page_available() { return detail::kThreeJsEmbedded; }

std::string make_view_page(const PointCloud& cloud, const Skeleton& skeleton,
                           const PointValues& values, const ViewOptions& options) {
  if (!view_page_available())
    throw Error(ErrorKind::kLimit,
                "this geoskel was built without three.js (node_modules/three was missing): run "
                "scripts/install_dependencies.sh, then rebuild");
  check_inputs(cloud, skeleton, values, options);
  const std::size_t shown = std::min(cloud.size(), options.max_points);
  const Vec3 centre = scene_centre(cloud, skeleton);
  std::vector<Payload> payloads;
  payloads.push_back(pack("three-core", detail::kThreeCoreJs, kLibraryLevel));
  payloads.push_back(pack("three-module", detail::kThreeModuleJs, kLibraryLevel));
  payloads.push_back(pack("orbit-controls", detail::kOrbitControlsJs, kLibraryLevel));
  for (Payload& p : data_payloads(cloud, skeleton, values, shown, centre))
    payloads.push_back(std::move(p));
  const std::string title = detail::html_escape(options.title);
  const std::string meta = meta_json(cloud, skeleton, values, options, shown, centre);
  const std::string elements = payload_elements(payloads);
  return fill_template(
      detail::kViewPageTemplate,
      {{"TITLE", title}, {"META", meta}, {"PAYLOADS", elements}, {"APP", detail::kViewAppJs}});
}

void write_view_page(const PointCloud& cloud, const Skeleton& skeleton, const PointValues& values,
                     const ViewOptions& options, const std::string& path) {
  write_file_atomically(path, make_view_page(cloud, skeleton, values, options));
}

}  // namespace geoskel
