#include "geodesic/radix_heap.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <queue>

#include "support/deterministic_random.hpp"

namespace geoskel::detail {
namespace {

TEST(RadixHeap, PopsInTheOrderOfAPriorityQueueOnPairs) {
  // Dijkstra-like use: each push is the last pop plus a non-negative step, often 0 or a
  // repeated step, so that equal keys (ties on the value) are common.
  test::DeterministicRandom random(12);
  RadixHeap heap;
  std::priority_queue<std::pair<double, std::uint32_t>,
                      std::vector<std::pair<double, std::uint32_t>>, std::greater<>>
      reference;
  const double steps[] = {0.0, 0.5, 0.5, 1.0, 0.1, 1e-300, 3.0, 1e6};
  heap.push(0.0, 7);
  reference.emplace(0.0, 7);
  std::size_t pops = 0;
  while (!reference.empty()) {
    ASSERT_FALSE(heap.empty());
    const auto expected = reference.top();
    reference.pop();
    const auto got = heap.pop();
    ASSERT_EQ(got, expected) << "pop " << pops;
    ++pops;
    if (pops > 20000) continue;  // then drain
    const auto pushes = 1 + random.index(3);
    for (std::uint64_t p = 0; p < pushes; ++p) {
      const double key = got.first + steps[random.index(8)];
      const auto value = static_cast<std::uint32_t>(random.index(50));
      heap.push(key, value);
      reference.emplace(key, value);
    }
  }
  EXPECT_TRUE(heap.empty());
  EXPECT_GT(pops, 20000u);
}

TEST(RadixHeap, KeysAlikeInTheirHighBitsPopInFullOrder) {
  // Steps far below the 20 mantissa bits that pick a bucket: these keys share bucket 0 and
  // must still pop by their whole value, with pushes landing between keys already waiting.
  test::DeterministicRandom random(5);
  RadixHeap heap;
  std::priority_queue<std::pair<double, std::uint32_t>,
                      std::vector<std::pair<double, std::uint32_t>>, std::greater<>>
      reference;
  heap.push(1000.0, 0);
  reference.emplace(1000.0, 0);
  std::size_t pops = 0;
  while (!reference.empty()) {
    const auto expected = reference.top();
    reference.pop();
    ASSERT_EQ(heap.pop(), expected) << "pop " << pops;
    if (++pops > 5000) continue;
    for (std::uint64_t p = 0; p < 2; ++p) {
      const double step = expected.first * 1e-12 * static_cast<double>(random.index(1000));
      const double key = expected.first + (random.index(10) == 0 ? 1.0 : step);
      const auto value = static_cast<std::uint32_t>(random.index(20));
      heap.push(key, value);
      reference.emplace(key, value);
    }
  }
  EXPECT_TRUE(heap.empty());
}

TEST(RadixHeap, EqualKeysPopSmallestValueFirst) {
  RadixHeap heap;
  for (std::uint32_t v : {5u, 2u, 9u, 2u, 0u}) heap.push(1.5, v);
  heap.push(0.25, 100);
  EXPECT_EQ(heap.pop(), (std::pair<double, std::uint32_t>{0.25, 100}));
  heap.push(1.5, 1);  // equal to keys already waiting, after a pop moved last key
  for (std::uint32_t v : {0u, 1u, 2u, 2u, 5u, 9u}) EXPECT_EQ(heap.pop().second, v);
  EXPECT_TRUE(heap.empty());
}

}  // namespace
}  // namespace geoskel::detail
