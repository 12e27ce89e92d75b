#pragma once
// A value per undirected edge, keyed by edgeKey (edge_queue.h): an
// open-addressing table with linear probing and backward-shift deletion.
// The edge queue looks edges up several times per attempt on the serial
// commit path; std::unordered_map's node per entry and its prime modulo made
// those lookups 5 % of a dense run's CPU (perf record of the dense cubicles
// job at d = 0.16). Keys sit apart from the
// values, so a probe reads one cache line of keys.
#include <algorithm>
#include <cstdint>
#include <vector>

namespace rsec::detail {

template <class Value>
class EdgeTable {
 public:
  // The key's value; nullptr when absent. Valid until the next insert or erase.
  Value* find(std::uint64_t key) {
    const std::size_t i = slotOf(key);
    return keys_.empty() || keys_[i] == kEmpty ? nullptr : &values_[i];
  }
  const Value* find(std::uint64_t key) const { return const_cast<EdgeTable*>(this)->find(key); }

  // The key's value, inserted as `init` when absent (as try_emplace).
  Value& insert(std::uint64_t key, const Value& init = {}) {
    if (!fits(size_ + 1)) rehash(keys_.empty() ? 16 : 2 * keys_.size());
    const std::size_t i = slotOf(key);
    if (keys_[i] == kEmpty) keys_[i] = key, values_[i] = init, ++size_;
    return values_[i];
  }

  void erase(std::uint64_t key) {
    if (keys_.empty()) return;
    std::size_t hole = slotOf(key);
    if (keys_[hole] == kEmpty) return;
    // Move up each later key of the run whose home is not between the hole and it.
    for (std::size_t j = next(hole); keys_[j] != kEmpty; j = next(j)) {
      if (((j - homeOf(keys_[j])) & mask()) < ((j - hole) & mask())) continue;
      keys_[hole] = keys_[j], values_[hole] = values_[j];
      hole = j;
    }
    keys_[hole] = kEmpty;
    --size_;
  }

  std::size_t size() const { return size_; }

  // Room for n keys without a rehash (whose old and new slots would be held at once).
  void reserve(std::size_t n) {
    std::size_t slots = std::max<std::size_t>(16, keys_.size());
    while (4 * n > 3 * slots) slots *= 2;
    if (slots > keys_.size()) rehash(slots);
  }

 private:
  static constexpr std::uint64_t kEmpty = ~0ULL;  // no edge's key: its ends would be equal

  bool fits(std::size_t n) const { return 4 * n <= 3 * keys_.size(); }  // at most 3/4 full: short probes
  std::size_t mask() const { return keys_.size() - 1; }
  std::size_t next(std::size_t i) const { return (i + 1) & mask(); }
  // Fibonacci hashing: the key's high bits, well mixed, pick the home slot.
  std::size_t homeOf(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ULL) >> shift_);
  }
  // The key's slot, or the empty slot that ends its run.
  std::size_t slotOf(std::uint64_t key) const {
    if (keys_.empty()) return 0;
    std::size_t i = homeOf(key);
    while (keys_[i] != key && keys_[i] != kEmpty) i = next(i);
    return i;
  }

  void rehash(std::size_t slots) {
    std::vector<std::uint64_t> keys(slots, kEmpty);
    std::vector<Value> values(slots);
    keys.swap(keys_), values.swap(values_);
    shift_ = 64;
    for (std::size_t n = slots; n > 1; n /= 2) --shift_;
    size_ = 0;
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (keys[i] != kEmpty) insert(keys[i], values[i]);
  }

  std::vector<std::uint64_t> keys_;  // kEmpty or a key; a power-of-two count
  std::vector<Value> values_;
  std::size_t size_ = 0;
  int shift_ = 64;
};

}  // namespace rsec::detail
