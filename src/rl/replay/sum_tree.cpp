#include "sacnav/rl/replay/sum_tree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rl/replay/replay_memory.hpp"
#include "sacnav/core/error.hpp"

namespace sacnav {

namespace {

constexpr int kB = SumTree::kBranching;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Sum of 8 contiguous children in a fixed pairwise order (the same order everywhere, so a node
// is a pure function of its children).
inline double sum8(const double* c) {
  return ((c[0] + c[1]) + (c[2] + c[3])) + ((c[4] + c[5]) + (c[6] + c[7]));
}

inline double min8(const double* c) {
  const double a = std::min(std::min(c[0], c[1]), std::min(c[2], c[3]));
  const double b = std::min(std::min(c[4], c[5]), std::min(c[6], c[7]));
  return std::min(a, b);
}

// One step of the descent: the child of the 8 children `c` whose cumulative range holds `mass`,
// and `mass` made relative to that child. Branch-free count of the prefix sums <= mass (the
// prefix sums are non-decreasing, so the count is the first child whose range ends past mass).
// A zero child is never chosen (its range is empty), except when mass runs past the end
// (rounding), where the last positive child is taken instead.
inline int descend(const double* c, double& mass) {
  // Prefix sums in a shallow tree of additions (depth 3 instead of a chain of 7).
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

std::int64_t round_up(std::int64_t n, std::int64_t multiple) {
  return (n + multiple - 1) / multiple * multiple;
}

}  // namespace

SumTree::SumTree(std::int64_t leaves, bool track_min) : leaves_(leaves), track_min_(track_min) {
  SACNAV_DEMAND(leaves >= 1);
  // Level sizes: leaves padded to a multiple of 8; each level above has one node per group of 8,
  // padded again, until a single root.
  std::int64_t n = round_up(leaves, kB);
  std::size_t offset = 0;
  std::vector<std::size_t> relative;
  while (true) {
    relative.push_back(offset);
    sizes_.push_back(n);
    offset += static_cast<std::size_t>(n);
    if (n == 1) break;
    const std::int64_t parents = n / kB;
    n = parents == 1 ? 1 : round_up(parents, kB);
  }
  // One allocation for both trees, its first node on a cache-line boundary.
  const std::size_t nodes = static_cast<std::size_t>(round_up(std::int64_t(offset), kB));
  const std::size_t base = detail::assign_huge_aligned(sums_, track_min_ ? 2 * nodes : nodes, 0.0);
  for (std::size_t o : relative) offsets_.push_back(base + o);
  root_ = base + offset - 1;
  min_shift_ = nodes;
  if (track_min_) {
    std::fill(sums_.begin() + std::ptrdiff_t(base + nodes), sums_.end(), kInfinity);
  }
}

void SumTree::set_leaf_only(std::int64_t leaf, double priority) {
  SACNAV_DEMAND(leaf >= 0 && leaf < leaves_);
  SACNAV_DEMAND(priority >= 0.0 && std::isfinite(priority));
  const std::size_t index = offsets_[0] + static_cast<std::size_t>(leaf);
  sums_[index] = priority;
  if (track_min_) sums_[index + min_shift_] = priority > 0.0 ? priority : kInfinity;
}

void SumTree::set(std::int64_t leaf, double priority) {
  set_leaf_only(leaf, priority);
  recompute_path(leaf);
}

void SumTree::set_many(const std::int64_t* leaves, const double* priorities, int count) {
  constexpr int kGroup = 64;
  std::int64_t index[kGroup];
  const int top = levels() - 1;
  for (int first = 0; first < count; first += kGroup) {
    const int n = std::min(kGroup, count - first);
    for (int r = 0; r < n; ++r) {
      set_leaf_only(leaves[first + r], priorities[first + r]);
      index[r] = leaves[first + r];
    }
    for (int level = 1; level <= top; ++level) {
      const double* below = sums_.data() + offsets_[std::size_t(level - 1)];
      double* here = sums_.data() + offsets_[std::size_t(level)];
      const double* below_min = track_min_ ? below + min_shift_ : nullptr;
      double* here_min = track_min_ ? here + min_shift_ : nullptr;
      std::int64_t previous = -1;
      for (int r = 0; r < n; ++r) {
        const std::int64_t node = index[r] / kB;
        index[r] = node;
        if (node == previous) continue;
        previous = node;
        here[node] = sum8(below + node * kB);
        if (track_min_) here_min[node] = min8(below_min + node * kB);
      }
    }
  }
}

void SumTree::recompute_path(std::int64_t leaf) {
  std::int64_t index = leaf;
  const int top = levels() - 1;
  for (int level = 1; level <= top; ++level) {
    index /= kB;
    const std::size_t child = offsets_[std::size_t(level - 1)] + std::size_t(index) * kB;
    const std::size_t node = offsets_[std::size_t(level)] + std::size_t(index);
    sums_[node] = sum8(&sums_[child]);
    if (track_min_) sums_[node + min_shift_] = min8(&sums_[child + min_shift_]);
  }
}

void SumTree::rebuild() {
  const int top = levels() - 1;
  for (int level = 1; level <= top; ++level) {
    const std::int64_t parents = sizes_[std::size_t(level - 1)] / kB;
    for (std::int64_t index = 0; index < parents; ++index) {
      const std::size_t child = offsets_[std::size_t(level - 1)] + std::size_t(index) * kB;
      const std::size_t node = offsets_[std::size_t(level)] + std::size_t(index);
      sums_[node] = sum8(&sums_[child]);
      if (track_min_) sums_[node + min_shift_] = min8(&sums_[child + min_shift_]);
    }
  }
}

void SumTree::clear() {
  const auto first = sums_.begin() + std::ptrdiff_t(offsets_[0]);
  std::fill(first, first + std::ptrdiff_t(min_shift_), 0.0);
  if (track_min_) std::fill(first + std::ptrdiff_t(min_shift_), sums_.end(), kInfinity);
}

double SumTree::min_positive() const {
  SACNAV_DEMAND(track_min_);
  return sums_[root_ + min_shift_];
}

std::int64_t SumTree::find(double mass) const {
  SACNAV_DEMAND(total() > 0.0);
  if (!(mass >= 0.0)) mass = 0.0;
  std::int64_t index = 0;
  // Descend from the root: at each level pick the child whose range holds the remaining mass.
  for (int level = levels() - 2; level >= 0; --level) {
    const double* c = sums_.data() + offsets_[std::size_t(level)] + index * kB;
    index = index * kB + descend(c, mass);
  }
  return index;
}

void SumTree::find_many(const double* masses, std::int64_t* out, int count) const {
  SACNAV_DEMAND(total() > 0.0);
  constexpr int kGroup = 64;
  double mass[kGroup];
  for (int first = 0; first < count; first += kGroup) {
    const int n = std::min(kGroup, count - first);
    for (int r = 0; r < n; ++r) {
      const double m = masses[first + r];
      mass[r] = m >= 0.0 ? m : 0.0;
      out[first + r] = 0;
    }
    // Same descent as find(), one level at a time for all n samples.
    for (int level = levels() - 2; level >= 0; --level) {
      const double* base = sums_.data() + offsets_[std::size_t(level)];
      const double* below = level > 0 ? sums_.data() + offsets_[std::size_t(level - 1)] : nullptr;
      for (int r = 0; r < n; ++r) {
        const std::int64_t index = out[first + r];
        const int j = descend(base + index * kB, mass[r]);
        const std::int64_t child = index * kB + j;
        out[first + r] = child;
        if (below != nullptr) detail::prefetch(below + child * kB);
      }
    }
  }
}

double SumTree::prefix_sum(std::int64_t leaf) const {
  SACNAV_DEMAND(leaf >= 0 && leaf <= leaves_);
  if (leaf == leaves_) return total();
  // Walk up from the leaf, adding the left siblings at each level.
  double sum = 0.0;
  std::int64_t index = leaf;
  for (int level = 0; level < levels() - 1; ++level) {
    const std::int64_t group = index / kB * kB;
    const double* base = sums_.data() + offsets_[std::size_t(level)];
    for (std::int64_t k = group; k < index; ++k) sum += base[k];
    index /= kB;
  }
  return sum;
}

}  // namespace sacnav
