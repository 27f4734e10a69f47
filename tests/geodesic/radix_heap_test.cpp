#include "geodesic/radix_heap.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <queue>

#include "support/deterministic_random.hpp"

namespace geoskel::detail {
namespace {

using Entry = std::pair<double, std::uint32_t>;

/// Pops a heap and std::priority_queue side by side from one first entry: after each of the
/// first `rounds` pops, pushes(popped key) gives the entries to push into both. Returns the
/// number of pops, all of which must agree.
std::size_t pops_against_priority_queue(std::size_t rounds,
                                        const std::function<std::vector<Entry>(double)>& pushes) {
  RadixHeap heap;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> reference;
  heap.push(0.0, 7);
  reference.emplace(0.0, 7);
  std::size_t pops = 0;
  while (!reference.empty()) {
    EXPECT_FALSE(heap.empty());
    if (heap.empty()) break;
    const Entry expected = reference.top();
    reference.pop();
    const Entry got = heap.pop();
    EXPECT_EQ(got, expected) << "pop " << pops;
    if (got != expected) break;
    if (++pops > rounds) continue;  // then drain
    for (const auto& [key, value] : pushes(got.first)) {
      heap.push(key, value);
      reference.emplace(key, value);
    }
  }
  EXPECT_TRUE(heap.empty());
  return pops;
}

TEST(RadixHeap, PopsInTheOrderOfAPriorityQueueOnPairs) {
  // Dijkstra-like use: each push is the last pop plus a non-negative step, often 0 or a
  // repeated step, so that equal keys (ties on the value) are common.
  test::DeterministicRandom random(12);
  const double steps[] = {0.0, 0.5, 0.5, 1.0, 0.1, 1e-300, 3.0, 1e6};
  const std::size_t pops = pops_against_priority_queue(20000, [&](double last) {
    std::vector<Entry> entries(1 + random.index(3));
    for (Entry& entry : entries) {
      entry = {last + steps[random.index(8)], static_cast<std::uint32_t>(random.index(50))};
    }
    return entries;
  });
  EXPECT_GT(pops, 20000u);
}

TEST(RadixHeap, KeysAlikeInTheirHighBitsPopInFullOrder) {
  // Steps far below the 20 mantissa bits that pick a bucket: these keys share bucket 0 and
  // must still pop by their whole value, with pushes landing between keys already waiting.
  test::DeterministicRandom random(5);
  const std::size_t pops = pops_against_priority_queue(5000, [&](double last) {
    const double base = std::max(last, 1000.0);
    std::vector<Entry> entries(2);
    for (Entry& entry : entries) {
      const double step = base * 1e-12 * static_cast<double>(random.index(1000));
      entry = {base + (random.index(10) == 0 ? 1.0 : step),
               static_cast<std::uint32_t>(random.index(20))};
    }
    return entries;
  });
  EXPECT_GT(pops, 5000u);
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
