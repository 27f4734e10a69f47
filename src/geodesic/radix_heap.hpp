#pragma once

// A monotone priority queue for Dijkstra on non-negative double keys (a radix heap).
//
// Written here because no packaged library has one and std::priority_queue pays a log n sift
// with unpredictable branches on every push and pop. A radix heap exploits what Dijkstra
// guarantees: no key pushed is smaller than the last key popped. Keys go into buckets by the
// highest bit in which they differ from that last key, so a push is a bit scan and an append,
// and an entry moves down a bucket only a few times in its life.
//
// Non-negative doubles order like their bit patterns read as unsigned integers, which is
// what the buckets use. Among equal keys the smallest value pops first, so the pops come in
// the order of (key, value) pairs, as from std::priority_queue on pairs, whatever the pushes.

#include <algorithm>
#include <bit>
#include <cstdint>
#include <utility>
#include <vector>

namespace geoskel::detail {

class RadixHeap {
 public:
  bool empty() const { return size_ == 0; }

  /// key >= the last key popped (and >= 0).
  void push(double key, std::uint32_t value) {
    const std::uint64_t bits = std::bit_cast<std::uint64_t>(key);
    const std::size_t bucket = bucket_of(bits);
    if (bucket == 0) {
      insert_into_first_bucket({bits, value});
    } else {
      buckets_[bucket].push_back({bits, value});
    }
    ++size_;
  }

  /// Removes and returns the entry of the smallest key, and of the smallest value among those.
  std::pair<double, std::uint32_t> pop() {
    if (buckets_[0].empty()) refill_first_bucket();
    const Entry entry = buckets_[0].back();
    buckets_[0].pop_back();
    --size_;
    return {std::bit_cast<double>(entry.bits), entry.value};
  }

 private:
  struct Entry {
    std::uint64_t bits;
    std::uint32_t value;
  };

  // Bucket 0 holds the entries of key last_, sorted by decreasing value: the back pops next.
  static bool later(const Entry& a, const Entry& b) { return a.value > b.value; }

  void insert_into_first_bucket(const Entry& entry) {
    std::vector<Entry>& first = buckets_[0];
    first.insert(std::upper_bound(first.begin(), first.end(), entry, later), entry);
  }

  std::size_t bucket_of(std::uint64_t bits) const {
    return bits == last_ ? 0 : static_cast<std::size_t>(64 - std::countl_zero(bits ^ last_));
  }

  /// Moves the smallest key of the first non-empty bucket into `last_` and spreads that
  /// bucket over the lower ones; its minimum lands in bucket 0.
  void refill_first_bucket() {
    std::size_t i = 1;
    while (buckets_[i].empty()) ++i;
    std::uint64_t smallest = buckets_[i][0].bits;
    for (const Entry& entry : buckets_[i]) smallest = std::min(smallest, entry.bits);
    last_ = smallest;
    for (const Entry& entry : buckets_[i]) buckets_[bucket_of(entry.bits)].push_back(entry);
    buckets_[i].clear();
    std::sort(buckets_[0].begin(), buckets_[0].end(), later);
  }

  std::vector<Entry> buckets_[65];
  std::uint64_t last_ = 0;
  std::size_t size_ = 0;
};

}  // namespace geoskel::detail
