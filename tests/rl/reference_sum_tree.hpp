#pragma once
// The sum tree PrioritizedReplay used before the 16-ary tree (8-ary, every level in double, one
// search per call), kept only as the reference the new tree's sampling distribution is tested
// against (tests/rl/sum_tree_test.cpp). Same arithmetic as the old implementation: fixed pairwise
// sums of 8 children, branch-free prefix count, last positive child past the end.
#include <cmath>
#include <cstdint>
#include <vector>

namespace sacnav::test {

class ReferenceSumTree {
 public:
  static constexpr int kB = 8;

  explicit ReferenceSumTree(std::int64_t leaves) : leaves_(leaves) {
    std::int64_t n = round_up(leaves, kB);
    while (true) {
      levels_.emplace_back(std::size_t(n), 0.0);
      if (n == 1) break;
      const std::int64_t parents = n / kB;
      n = parents == 1 ? 1 : round_up(parents, kB);
    }
  }

  void set_leaf_only(std::int64_t leaf, double priority) {
    levels_[0][std::size_t(leaf)] = priority;
  }
  void rebuild() {
    for (std::size_t level = 1; level < levels_.size(); ++level) {
      for (std::size_t i = 0; i < levels_[level - 1].size() / kB; ++i) {
        levels_[level][i] = sum8(&levels_[level - 1][i * kB]);
      }
    }
  }
  double total() const { return levels_.back()[0]; }

  std::int64_t find(double mass) const {
    if (!(mass >= 0.0)) mass = 0.0;
    std::int64_t index = 0;
    for (int level = int(levels_.size()) - 2; level >= 0; --level) {
      index = index * kB + descend(&levels_[std::size_t(level)][std::size_t(index) * kB], mass);
    }
    return index;
  }

 private:
  static std::int64_t round_up(std::int64_t n, std::int64_t m) { return (n + m - 1) / m * m; }
  static double sum8(const double* c) {
    return ((c[0] + c[1]) + (c[2] + c[3])) + ((c[4] + c[5]) + (c[6] + c[7]));
  }
  static int descend(const double* c, double& mass) {
    const double s01 = c[0] + c[1], s23 = c[2] + c[3], s45 = c[4] + c[5];
    const double s03 = s01 + s23;
    const double s05 = s03 + s45;
    const double prefix[kB - 1] = {c[0], s01, s01 + c[2], s03, s03 + c[4], s05, s05 + c[6]};
    int j = 0;
    for (int k = 0; k < kB - 1; ++k) j += mass >= prefix[k] ? 1 : 0;
    double m = j > 0 ? mass - prefix[j - 1] : mass;
    if (c[j] <= 0.0) {
      while (c[j] <= 0.0 && j > 0) --j;
      m = c[j];
    }
    if (m >= c[j]) m = std::nextafter(c[j], 0.0);
    mass = m;
    return j;
  }

  std::int64_t leaves_;
  std::vector<std::vector<double>> levels_;  // leaves first, root last
};

}  // namespace sacnav::test
