#pragma once
// Sum tree (and optional min tree) over a fixed number of non-negative leaf priorities, for
// proportional prioritized replay. The tree is 16-ary, so a 1M-leaf tree has 5 levels above the
// leaves (an 8-ary one has 7). Storage is allocated once in the constructor.
//
// Layout, chosen so that a search is one group of 16 comparisons per level:
//   - leaves: single-precision floats (a priority is a float: PrioritizedReplay computes it with
//     powf), 16 to a 64-byte line;
//   - each internal level: the node values and, beside them, the inclusive prefix sums of each
//     group of 16 siblings; level 1 (one node per 16 leaves) in float, the levels above in
//     double. A search only compares the remaining mass with a group's 16 stored prefix sums (no
//     additions); at the leaves it forms the 16 prefix sums of one line of floats.
// A node is always recomputed from its children (never adjusted by a delta), so the tree is a
// pure function of its leaves: no drift however many updates are made.
//
// Rounding: the leaf-group sums and the level-1 prefix sums are single precision, and the mass
// inside a level-2 node is rounded to float for the comparisons below it. A leaf boundary is
// therefore exact up to about 2^-24 of the 256-leaf sum around it; everything above is double,
// as in the earlier 8-ary tree. docs/ALGORITHMS.md ("Sum tree") and tests/rl/sum_tree_test.cpp
// compare the distribution with that tree.
#include <cstdint>
#include <vector>

namespace sacnav {

class SumTree {
 public:
  static constexpr int kBranching = 16;

  /// `leaves` >= 1 priorities, all 0. With `track_min`, also maintains the smallest positive leaf
  /// (zero leaves count as absent).
  explicit SumTree(std::int64_t leaves, bool track_min = false);

  std::int64_t leaves() const { return leaves_; }
  bool tracks_min() const { return track_min_; }

  /// Sets one leaf (priority finite and >= 0, stored rounded to float, which must stay finite;
  /// 0 means "never sampled"). O(log N).
  void set(std::int64_t leaf, double priority);
  /// set() for `count` leaves: the leaves are written first, then each ancestor is recomputed
  /// once per run of consecutive leaves sharing it (sorted leaves, as stratified sampling gives,
  /// share most of the upper levels). Same tree as calling set() in order. No allocation.
  void set_many(const std::int64_t* leaves, const double* priorities, int count);
  /// The stored (float) priority of a leaf.
  double get(std::int64_t leaf) const { return leaf_[static_cast<std::size_t>(leaf)]; }
  /// Sum of all leaves.
  double total() const { return total_; }
  /// Smallest positive leaf, +infinity if every leaf is 0. Needs track_min.
  double min_positive() const;

  /// The leaf whose cumulative range [prefix(i), prefix(i) + p_i) contains `mass`, for `mass` in
  /// [0, total()). The result always has a positive priority: a mass at or past the end (from
  /// rounding) maps to the last positive leaf of the range. Requires total() > 0. O(log N).
  std::int64_t find(double mass) const;

  /// find() for `count` masses at once, writing the leaves to `out`. The descents run level by
  /// level over groups of samples with the next level's nodes prefetched, so the cache misses of
  /// independent descents overlap. Same results as find(). No allocation.
  void find_many(const double* masses, std::int64_t* out, int count) const;

  /// Sum of the leaves before `leaf`, in the tree's own rounding (for tests and checks).
  double prefix_sum(std::int64_t leaf) const;
  /// Sets every leaf to 0.
  void clear();
  /// Recomputes every internal node from the leaves (after writing many leaves with set_leaf_only).
  void rebuild();
  /// Writes a leaf without updating its ancestors; call rebuild() before using the tree.
  void set_leaf_only(std::int64_t leaf, double priority);

  /// Levels including the leaves (level 0) and the root.
  int levels() const { return static_cast<int>(sizes_.size()) + 2; }
  /// Nodes of `level` (0 = leaves, padded to a multiple of 16; the root level has 1).
  std::int64_t level_size(int level) const;
  /// Value of node `index` of `level` (leaves as stored, internal nodes as sums), for tests.
  double node(int level, std::int64_t index) const;

 private:
  // The one recompute path (set_many and rebuild): the n nodes `index` of `level` (>= 1,
  // no two adjacent equal) from their 16 children (value, min), then the prefix sums of their
  // sibling groups; `index` is replaced by those groups (the touched nodes of the level above)
  // and their count returned.
  int update_nodes(int level, std::int64_t* index, int n);
  void recompute_root();

  // Internal levels 1 .. kSingleLevels hold floats (their groups sum at most 16^2 leaves, so
  // float rounding stays near the leaves' own), the levels above doubles.
  static constexpr int kSingleLevels = 1;
  static bool single(int level) { return level <= kSingleLevels; }
  double prefix_at(int level, std::int64_t index) const;

  std::int64_t leaves_;
  bool track_min_;
  // Internal level l (1 .. L, index l - 1 here) has sizes_[l - 1] nodes (a multiple of 16): its
  // values and, beside them, the prefix sums of its groups of 16 (value_single_/prefix_single_
  // for float levels, value_/prefix_ for double ones), all 64-byte aligned. The top level L has
  // one group, whose sum is the root (total_).
  std::vector<std::int64_t> sizes_;
  std::vector<double*> value_;
  std::vector<double*> prefix_;
  std::vector<float*> value_single_;
  std::vector<float*> prefix_single_;
  std::vector<float*> min_;  // min of each internal node's positive leaves (+inf if none)
  float* leaf_{nullptr};
  double total_{0.0};
  float min_root_;
  std::vector<double> nodes_;  // the double levels
  std::vector<float> floats_;  // leaves, the float levels, then (with track_min) the min levels
};

}  // namespace sacnav
