#include <gtest/gtest.h>
#include <zlib.h>

#include <cstring>
#include <string>
#include <vector>

#include "geoskel/error.hpp"
#include "geoskel/view.hpp"

namespace geoskel {
namespace {

std::string base64_decode(const std::string& text) {
  std::string out;
  std::uint32_t bits = 0;
  int count = 0;
  for (const char c : text) {
    const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const char* at = std::strchr(digits, c);
    if (c == '=' || !at || c == '\0') continue;
    bits = (bits << 6) | static_cast<std::uint32_t>(at - digits);
    count += 6;
    if (count >= 8) {
      count -= 8;
      out += static_cast<char>((bits >> count) & 0xff);
    }
  }
  return out;
}

/// The decoded bytes of the page's payload `name`.
std::string payload(const std::string& page, const std::string& name, std::size_t size) {
  const std::string open = "id=\"d-" + name + "\">";
  const std::size_t start = page.find(open);
  EXPECT_NE(start, std::string::npos) << name;
  if (start == std::string::npos) return {};
  const std::size_t end = page.find("</script>", start);
  const std::string compressed =
      base64_decode(page.substr(start + open.size(), end - start - open.size()));
  std::string out(size, '\0');
  uLongf length = static_cast<uLongf>(size);
  EXPECT_EQ(uncompress(reinterpret_cast<Bytef*>(out.data()), &length,
                       reinterpret_cast<const Bytef*>(compressed.data()),
                       static_cast<uLong>(compressed.size())),
            Z_OK)
      << name;
  out.resize(length);
  return out;
}

std::vector<float> floats(const std::string& bytes) {
  std::vector<float> out(bytes.size() / 4);
  std::memcpy(out.data(), bytes.data(), 4 * out.size());  // the test machine is little-endian
  return out;
}

struct Scene {
  PointCloud cloud;
  Skeleton skeleton;
  PointValues values;
};

/// Points on a line far from the origin (georeferenced-like), a two-node skeleton.
Scene line_scene(std::size_t n) {
  Scene s;
  for (std::size_t i = 0; i < n; ++i)
    s.cloud.points.push_back({500000.0 + static_cast<double>(i), 4000000.0, 10.0});
  s.skeleton.nodes = {{{500000.0, 4000000.0, 10.0}, 0.5, -1, -1, 0},
                      {{500000.0 + static_cast<double>(n - 1), 4000000.0, 10.0}, 0.25, 0, -1, 0}};
  s.values = point_values_from_skeleton(s.cloud, s.skeleton);
  return s;
}

TEST(MakeViewPage, WithoutThreeJsItSaysHowToGetIt) {
  if (view_page_available()) GTEST_SKIP() << "this build has three.js";
  const Scene s = line_scene(10);
  try {
    make_view_page(s.cloud, s.skeleton, s.values, ViewOptions{});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kLimit);
    EXPECT_NE(std::string(e.what()).find("install_dependencies.sh"), std::string::npos);
  }
}

TEST(MakeViewPage, CarriesThreeJsTheDataAndThePanel) {
  if (!view_page_available()) GTEST_SKIP() << "built without three.js (node_modules missing)";
  const Scene s = line_scene(101);
  ViewOptions options;
  options.title = "tree <1>.swc";
  options.info = {{"cloud file", "a&b.xyz"}};
  const std::string page = make_view_page(s.cloud, s.skeleton, s.values, options);
  EXPECT_EQ(page.rfind("<!doctype html>", 0), 0u);
  EXPECT_NE(page.find("<title>tree &lt;1&gt;.swc</title>"), std::string::npos);
  EXPECT_NE(page.find("\"a\\u0026b.xyz\""), std::string::npos);
  EXPECT_NE(page.find("\"pointCount\": 101, \"shownCount\": 101, \"nodeCount\": 2"),
            std::string::npos);
  EXPECT_EQ(page.find("@APP@"), std::string::npos);
  EXPECT_EQ(page.find("src=\"http"), std::string::npos);  // nothing fetched
  EXPECT_NE(page.find("import("), std::string::npos);

  // Positions are re-centred on the bounding box, so floats keep the metre scale.
  const std::vector<float> xyz = floats(payload(page, "positions", 12 * 101));
  ASSERT_EQ(xyz.size(), 3u * 101);
  EXPECT_FLOAT_EQ(xyz[0], -50.0f);
  EXPECT_FLOAT_EQ(xyz[3 * 100], 50.0f);
  EXPECT_FLOAT_EQ(xyz[1], 0.0f);
  const std::vector<float> distance = floats(payload(page, "distance", 4 * 101));
  EXPECT_FLOAT_EQ(distance[100], 100.0f);
  const std::vector<float> nodes = floats(payload(page, "nodes", 32));
  EXPECT_FLOAT_EQ(nodes[3], 0.5f);
  EXPECT_FLOAT_EQ(nodes[7], 0.25f);
  EXPECT_GT(payload(page, "three-core", 4'000'000).size(), 100'000u);
}

TEST(MakeViewPage, SubsamplesEvenlyAndSaysSo) {
  if (!view_page_available()) GTEST_SKIP() << "built without three.js (node_modules missing)";
  const Scene s = line_scene(1000);
  ViewOptions options;
  options.max_points = 100;
  const std::string page = make_view_page(s.cloud, s.skeleton, s.values, options);
  EXPECT_NE(page.find("\"pointCount\": 1000, \"shownCount\": 100"), std::string::npos);
  const std::vector<float> xyz = floats(payload(page, "positions", 12 * 100));
  ASSERT_EQ(xyz.size(), 300u);
  for (std::size_t j = 1; j < 100; ++j) EXPECT_FLOAT_EQ(xyz[3 * j] - xyz[3 * (j - 1)], 10.0f);
  EXPECT_EQ(page, make_view_page(s.cloud, s.skeleton, s.values, options));  // deterministic
}

TEST(MakeViewPage, RejectsValuesThatDoNotMatchTheCloud) {
  if (!view_page_available()) GTEST_SKIP() << "built without three.js (node_modules missing)";
  Scene s = line_scene(10);
  s.values.distance.pop_back();
  EXPECT_THROW(make_view_page(s.cloud, s.skeleton, s.values, ViewOptions{}), Error);
  s = line_scene(10);
  s.skeleton.nodes[0].parent = 1;
  EXPECT_THROW(make_view_page(s.cloud, s.skeleton, s.values, ViewOptions{}), Error);
}

}  // namespace
}  // namespace geoskel
