#include "neighborhood/nearest_neighbor_lists.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "support/deterministic_random.hpp"

namespace geoskel::detail {
namespace {

/// Every point's k nearest others by brute force, ordered by (distance, index).
std::vector<std::vector<std::pair<double, std::uint32_t>>> brute_force(const PointCloud& cloud,
                                                                       std::size_t k) {
  std::vector<std::vector<std::pair<double, std::uint32_t>>> out(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    std::vector<std::pair<double, std::uint32_t>> all;
    for (std::size_t j = 0; j < cloud.size(); ++j) {
      if (j != i) all.emplace_back(distance(cloud.points[i], cloud.points[j]), j);
    }
    std::sort(all.begin(), all.end());
    all.resize(std::min(k, all.size()));
    out[i] = std::move(all);
  }
  return out;
}

/// The lists hold, rank by rank, the brute-force distances (within float rounding of the
/// cloud's extent); where the points are exactly representable, the very same indices.
void expect_matches_brute_force(const PointCloud& cloud, std::size_t k, bool exact_indices,
                                double tolerance) {
  const NearestNeighborLists lists = find_nearest_neighbors(cloud, k);
  ASSERT_EQ(lists.row_length, k);
  ASSERT_EQ(lists.indices.size(), cloud.size() * k);
  const auto expected = brute_force(cloud, k);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    for (std::size_t r = 0; r < k; ++r) {
      const std::uint32_t j = lists.indices[i * k + r];
      ASSERT_NE(j, i) << "point " << i << " is its own neighbour";
      EXPECT_NEAR(distance(cloud.points[i], cloud.points[j]), expected[i][r].first, tolerance)
          << "point " << i << " rank " << r;
      if (exact_indices) {
        EXPECT_EQ(j, expected[i][r].second) << "point " << i << " rank " << r;
      }
    }
  }
}

PointCloud uniform_cube(std::size_t count, std::uint64_t seed) {
  test::DeterministicRandom random(seed);
  PointCloud cloud;
  for (std::size_t i = 0; i < count; ++i)
    cloud.points.push_back({random.uniform(), random.uniform(), random.uniform()});
  return cloud;
}

TEST(FindNearestNeighbors, UniformCubeMatchesBruteForce) {
  for (std::size_t k : {1u, 5u, 12u, 30u})
    expect_matches_brute_force(uniform_cube(1500, 3 + k), k, false, 1e-6);
}

TEST(FindNearestNeighbors, SurfaceWithHundredfoldDensityChangeMatchesBruteForce) {
  // A sphere sampled 100 times more densely near one pole, plus a few far strays: leaves of
  // very different sizes, and strays whose neighbours are far outside their own leaf.
  test::DeterministicRandom random(17);
  PointCloud cloud;
  for (int i = 0; i < 3000; ++i) {
    const double z = std::pow(random.uniform(), 3.0) * 2.0 - 1.0;
    const double phi = 2.0 * std::numbers::pi * random.uniform();
    const double s = std::sqrt(1.0 - z * z);
    cloud.points.push_back({s * std::cos(phi), s * std::sin(phi), z});
  }
  for (int i = 0; i < 5; ++i) cloud.points.push_back({10.0 + i, -7.0 * i, 3.0});
  expect_matches_brute_force(cloud, 12, false, 1e-5);
}

TEST(FindNearestNeighbors, TiesGoToTheSmallerIndexExactly) {
  // Integer coordinates: every squared distance is exact in float, so ties are real ties and
  // the lists must be brute force's, index for index. Each grid point appears three times.
  test::DeterministicRandom random(5);
  PointCloud cloud;
  for (int copy = 0; copy < 3; ++copy) {
    for (int x = -6; x <= 6; ++x) {
      for (int y = -6; y <= 6; y += 2) cloud.points.push_back({double(x), double(y), 0.0});
    }
  }
  std::vector<Vec3> shuffled = cloud.points;
  for (std::size_t i = shuffled.size(); i > 1; --i)
    std::swap(shuffled[i - 1], shuffled[random.index(i)]);
  cloud.points = shuffled;
  for (std::size_t k : {2u, 7u, 16u}) expect_matches_brute_force(cloud, k, true, 0.0);
}

TEST(FindNearestNeighbors, AllPointsEqualTakeTheSmallestOtherIndices) {
  PointCloud cloud;
  cloud.points.assign(300, Vec3{1.5, -2.0, 7.0});
  expect_matches_brute_force(cloud, 10, true, 0.0);
}

TEST(FindNearestNeighbors, CollinearAndGeoreferencedPointsMatchBruteForce) {
  test::DeterministicRandom random(9);
  PointCloud line;
  PointCloud utm;
  for (int i = 0; i < 2000; ++i) {
    const double t = random.uniform(0.0, 40.0);
    line.points.push_back({t, 2.0 * t, -t});
    utm.points.push_back({500000.0 + random.uniform(0.0, 50.0),
                          5400000.0 + random.uniform(0.0, 50.0),
                          300.0 + random.uniform(0.0, 20.0)});
  }
  expect_matches_brute_force(line, 8, false, 1e-4);
  expect_matches_brute_force(utm, 8, false, 1e-3);  // float's step over a 50 m extent
}

TEST(FindNearestNeighbors, TooFewPointsPadWithSelf) {
  PointCloud cloud;
  cloud.points = {{0, 0, 0}, {1, 0, 0}, {3, 0, 0}};
  const NearestNeighborLists lists = find_nearest_neighbors(cloud, 4);
  EXPECT_EQ(std::vector<std::uint32_t>(lists.indices.begin(), lists.indices.end()),
            (std::vector<std::uint32_t>{1, 2, 0, 0, 0, 2, 1, 1, 1, 0, 2, 2}));
  EXPECT_TRUE(find_nearest_neighbors(PointCloud{}, 5).indices.empty());
}

TEST(FindNearestNeighbors, SomePointsOnlyGiveTheirRowsOfTheWholeQuery) {
  const PointCloud cloud = uniform_cube(3000, 31);
  const NearestNeighborLists all = find_nearest_neighbors(cloud, 40);
  ASSERT_TRUE(all.index);
  const std::vector<std::uint32_t> queries{2999, 5, 17, 5, 1200, 0};  // unsorted, one repeated
  const NearestNeighborLists some = find_nearest_neighbors_of(*all.index, queries, 40);
  ASSERT_EQ(some.indices.size(), queries.size() * 40);
  for (std::size_t r = 0; r < queries.size(); ++r) {
    for (std::size_t j = 0; j < 40; ++j)
      EXPECT_EQ(some.indices[r * 40 + j], all.indices[queries[r] * 40 + j]) << r << " " << j;
  }
  EXPECT_TRUE(find_nearest_neighbors_of(*all.index, {}, 40).indices.empty());
}

TEST(FindNearestNeighbors, ResultDoesNotDependOnThreadCount) {
  const PointCloud cloud = uniform_cube(20000, 23);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const NearestNeighborLists one = find_nearest_neighbors(cloud, 12);
  omp_set_num_threads(std::max(2, threads));
  const NearestNeighborLists many = find_nearest_neighbors(cloud, 12);
  omp_set_num_threads(threads);
  EXPECT_EQ(one.indices, many.indices);
}

}  // namespace
}  // namespace geoskel::detail
