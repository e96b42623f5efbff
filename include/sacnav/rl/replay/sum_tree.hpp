#pragma once
// Sum tree (and optional min tree) over a fixed number of non-negative leaf priorities, for
// proportional prioritized replay. The tree is 8-ary: the 8 children of a node are contiguous
// (one 64-byte cache line of doubles), so a 1M-leaf tree is 7 levels deep and a search or update
// touches one cache line per level. Storage is allocated once in the constructor.
//
// Every internal node is recomputed from its children on each update (never adjusted by a
// delta), so the internal nodes, and the total, are always exactly the value a rebuild from the
// leaves gives: no floating-point drift accumulates however many updates are made.
#include <cstdint>
#include <vector>

namespace sacnav {

class SumTree {
 public:
  static constexpr int kBranching = 8;

  /// `leaves` >= 1 priorities, all 0. With `track_min`, also maintains the smallest positive leaf
  /// (zero leaves count as absent).
  explicit SumTree(std::int64_t leaves, bool track_min = false);

  std::int64_t leaves() const { return leaves_; }
  bool tracks_min() const { return track_min_; }

  /// Sets one leaf (priority finite and >= 0; 0 means "never sampled"). O(log N).
  void set(std::int64_t leaf, double priority);
  /// set() for `count` leaves: the leaves are written first, then each ancestor is recomputed
  /// once per run of consecutive leaves sharing it (sorted leaves, as stratified sampling gives,
  /// share most of the upper levels). Same tree as calling set() in order. No allocation.
  void set_many(const std::int64_t* leaves, const double* priorities, int count);
  double get(std::int64_t leaf) const {
    return sums_[offsets_[0] + static_cast<std::size_t>(leaf)];
  }
  /// Sum of all leaves.
  double total() const { return sums_[root_]; }
  /// Smallest positive leaf, +infinity if every leaf is 0. Needs track_min.
  double min_positive() const;

  /// The leaf whose cumulative range [prefix(i), prefix(i) + p_i) contains `mass`, for `mass` in
  /// [0, total()). The result always has a positive priority: a mass at or past the end (from
  /// rounding) maps to the last positive leaf of the range. Requires total() > 0. O(log N).
  std::int64_t find(double mass) const;

  /// find() for `count` masses at once, writing the leaves to `out`. The descents run level by
  /// level over groups of samples with the next level's nodes prefetched, so the cache misses of
  /// independent descents overlap (several times faster than calling find() in a loop on a tree
  /// larger than the cache). Same results as find(). No allocation.
  void find_many(const double* masses, std::int64_t* out, int count) const;

  /// Sum of the leaves before `leaf` (O(N / 8 * log N) worst case; for tests and checks).
  double prefix_sum(std::int64_t leaf) const;
  /// Sets every leaf to 0.
  void clear();
  /// Recomputes every internal node from the leaves (after writing many leaves with set_leaf_only).
  void rebuild();
  /// Writes a leaf without updating its ancestors; call rebuild() before using the tree.
  void set_leaf_only(std::int64_t leaf, double priority);

  /// Internal node values of level `level` (0 = leaves, padded to a multiple of 8), for tests.
  const double* level_data(int level) const {
    return sums_.data() + offsets_[static_cast<std::size_t>(level)];
  }
  std::int64_t level_size(int level) const { return sizes_[static_cast<std::size_t>(level)]; }
  int levels() const { return static_cast<int>(sizes_.size()); }

 private:
  void recompute_path(std::int64_t leaf);

  std::int64_t leaves_;
  bool track_min_;
  std::vector<std::size_t> offsets_;  // start of each level in sums_ (64-byte aligned)
  std::vector<std::int64_t> sizes_;   // nodes per level (level 0: padded leaves)
  std::size_t root_{0};               // index of the root in sums_
  std::size_t min_shift_{0};          // the min tree's node k is sums_[k + min_shift_]
  // All levels, leaves first, root last, from a 64-byte-aligned start so every group of 8
  // children is one cache line; with track_min the min tree follows in the same layout (+inf for
  // zero leaves).
  std::vector<double> sums_;
};

}  // namespace sacnav
