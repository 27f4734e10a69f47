// Tests for the JSON writer: structure, ids, parameters and the per-component report.
#include <gtest/gtest.h>

#include "geoskel/write.hpp"
#include "write/write_test_util.hpp"

namespace geoskel {
namespace {

TEST(WriteJson, BareSkeletonHasEmptyParams) {
  const test::TempDir dir;
  write_skeleton(test::chain_skeleton(), dir.file("s.json"));
  EXPECT_EQ(test::read_bytes(dir.file("s.json")),
            "{\"nodes\":[\n"
            "{\"id\":1,\"x\":0,\"y\":0,\"z\":0,\"radius\":1,\"level\":0},\n"
            "{\"id\":2,\"x\":1,\"y\":0.5,\"z\":-2,\"radius\":0.25,\"level\":1},\n"
            "{\"id\":3,\"x\":1.5,\"y\":1e-07,\"z\":3,\"radius\":0.1,\"level\":2}],\n"
            "\"edges\":[\n[1,2],\n[2,3]],\n"
            "\"params\":{}}\n");
}

TEST(WriteJson, ParamsHoldEveryParameterAndTheReport) {
  const test::TempDir dir;
  write_skeleton(test::sample_result(), dir.file("s.json"));
  const std::string text = test::read_bytes(dir.file("s.json"));
  for (const std::string key :
       {"\"neighbor_count\":8", "\"min_neighbor_count\":6", "\"max_neighbor_count\":20",
        "\"level_count\":40", "\"alpha\":0.05", "\"beta\":0.9", "\"source\":\"lowest-z\"",
        "\"sections\":\"paper\"", "\"cut_factor\":1.25", "\"spur_length\":3",
        "\"cap_radius_ratio\":0.85", "\"place_branch_nodes\":true", "\"fit_circles\":true",
        "\"max_edge_ratio\":3", "\"outlier_ratio\":3", "\"outlier_global_ratio\":20",
        "\"min_component_points\":0",
        "\"components\":[\n{\"points\":1000,\"source\":17,\"max_distance\":12.5,"
        "\"level_count\":40,\"nodes\":3}]",
        "\"mean_edge_length\":0.3125"})
    EXPECT_NE(text.find(key), std::string::npos) << key << "\n" << text;
  // The thread count would make the bytes depend on the machine.
  EXPECT_EQ(text.find("threads"), std::string::npos) << text;
  // The reader ignores params, so the file still reads back.
  EXPECT_EQ(read_skeleton(dir.file("s.json")).size(), 3u);
}

TEST(WriteJson, GapsJoinedAppearOnlyWhereThereWereAny) {
  const test::TempDir dir;
  Result result = test::sample_result();
  write_skeleton(result, dir.file("connected.json"));
  EXPECT_EQ(test::read_bytes(dir.file("connected.json")).find("gaps_joined"), std::string::npos);
  result.join_count = 3;
  write_skeleton(result, dir.file("joined.json"));
  const std::string text = test::read_bytes(dir.file("joined.json"));
  EXPECT_NE(text.find("\"gaps_joined\":3"), std::string::npos) << text;
}

TEST(WriteJson, ResultCarriesFitAndStats) {
  const test::TempDir dir;
  Result result = test::sample_result();
  write_skeleton(result, dir.file("nofit.json"));
  const std::string without_fit = test::read_bytes(dir.file("nofit.json"));
  EXPECT_EQ(without_fit.find("\"fit\""), std::string::npos);
  EXPECT_NE(without_fit.find(",\n\"stats\":{\"total_length\":"), std::string::npos) << without_fit;
  result.has_fit = true;
  result.fit.median_r = 0.125;
  result.fit.p95_r = 0.5;
  result.fit.far_share = 0.25;
  result.fit.point_count = 1000;
  write_skeleton(result, dir.file("s.json"));
  const std::string text = test::read_bytes(dir.file("s.json"));
  EXPECT_NE(text.find(",\n\"fit\":{\"unit\":\"r\",\"median\":0.125,\"p95\":0.5,"
                      "\"far_share\":0.25,\"far_threshold\":0.5,\"points\":1000}"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\"branch_count\":1"), std::string::npos) << text;
  EXPECT_EQ(read_skeleton(dir.file("s.json")).size(), 3u);
}

}  // namespace
}  // namespace geoskel
