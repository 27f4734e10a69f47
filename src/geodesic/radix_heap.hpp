#pragma once

// A monotone priority queue for Dijkstra on non-negative double keys (a radix heap).
//
// Written here because no packaged library has one and std::priority_queue pays a log n sift
// with unpredictable branches on every push and pop. A radix heap exploits what Dijkstra
// guarantees: no key pushed is smaller than the last key popped. Keys go into buckets by the
// highest bit in which they differ from that last key, so a push is a bit scan and an append,
// and an entry moves down a bucket only a few times in its life.
//
// Non-negative doubles order like their bit patterns read as unsigned integers. The buckets
// use only the high 32 bits of the pattern (sign, exponent and 20 bits of mantissa): keys that
// agree there share bucket 0, which is kept sorted by the whole key. On the 1M-point benchmark
// tree an entry then moves 6 times in its life instead of more, and a Dijkstra run took 0.85x
// the time of buckets over all 64 bits, with the same pops. Among equal keys the smallest value
// pops first, so the pops come in the order of (key, value) pairs, as from std::priority_queue
// on pairs, whatever the pushes.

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
    const Entry entry{key, value};
    const std::size_t bucket = bucket_of(key);
    if (bucket == 0) {
      insert_into_first_bucket(entry);
    } else {
      buckets_[bucket].push_back(entry);
    }
    ++size_;
  }

  /// Removes and returns the entry of the smallest key, and of the smallest value among those.
  std::pair<double, std::uint32_t> pop() {
    if (buckets_[0].empty()) refill_first_bucket();
    const Entry entry = buckets_[0].back();
    buckets_[0].pop_back();
    --size_;
    return {entry.key, entry.value};
  }

 private:
  struct Entry {
    double key;
    std::uint32_t value;
  };

  // Bucket 0 holds the entries whose high bits are last_, sorted by decreasing (key, value):
  // the back pops next.
  static bool later(const Entry& a, const Entry& b) {
    return a.key > b.key || (a.key == b.key && a.value > b.value);
  }

  static std::uint32_t high_bits(double key) {
    return static_cast<std::uint32_t>(std::bit_cast<std::uint64_t>(key) >> 32);
  }

  void insert_into_first_bucket(const Entry& entry) {
    std::vector<Entry>& first = buckets_[0];
    first.insert(std::upper_bound(first.begin(), first.end(), entry, later), entry);
  }

  std::size_t bucket_of(double key) const {
    const std::uint32_t bits = high_bits(key);
    return bits == last_ ? 0 : static_cast<std::size_t>(32 - std::countl_zero(bits ^ last_));
  }

  /// Moves the high bits of the smallest key of the first non-empty bucket into `last_` and
  /// spreads that bucket over the lower ones; its minimum lands in bucket 0.
  void refill_first_bucket() {
    std::size_t i = 1;
    while (buckets_[i].empty()) ++i;
    double smallest = buckets_[i][0].key;
    for (const Entry& entry : buckets_[i]) smallest = std::min(smallest, entry.key);
    last_ = high_bits(smallest);
    for (const Entry& entry : buckets_[i]) buckets_[bucket_of(entry.key)].push_back(entry);
    buckets_[i].clear();
    std::sort(buckets_[0].begin(), buckets_[0].end(), later);
  }

  std::vector<Entry> buckets_[33];
  std::uint32_t last_ = 0;
  std::size_t size_ = 0;
};

}  // namespace geoskel::detail
