#include "sacnav/rl/replay/sum_tree.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rl/replay/replay_memory.hpp"
#include "sacnav/core/error.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sacnav {

namespace {

constexpr int kB = SumTree::kBranching;
constexpr float kInfinity = std::numeric_limits<float>::infinity();

// Inclusive prefix sums of 16 leaves in single precision, in a fixed order: each block of 4 as
// (x0, x0 + x1, s + x2, s + (x2 + x3)) with s = x0 + x1, plus the previous blocks' total. This
// order is monotone (a prefix never decreases) and exact on zeros (a zero leaf repeats the
// previous prefix bit for bit, so its range is empty), which the search relies on.
#if defined(__SSE2__)
struct LeafPrefix {
  __m128 block[4];
};
inline LeafPrefix leaf_prefix(const float* x) {
  LeafPrefix out;
  __m128 carry = _mm_setzero_ps();
  for (int b = 0; b < 4; ++b) {
    const __m128 v = _mm_load_ps(x + 4 * b);
    // (0, x0, 0, x2): each 64-bit half shifted up by one float.
    const __m128 y = _mm_add_ps(v, _mm_castsi128_ps(_mm_slli_epi64(_mm_castps_si128(v), 32)));
    const __m128 s = _mm_shuffle_ps(y, y, _MM_SHUFFLE(1, 1, 1, 1));
    const __m128 z = _mm_add_ps(y, _mm_movelh_ps(_mm_setzero_ps(), s));
    out.block[b] = _mm_add_ps(z, carry);
    carry = _mm_shuffle_ps(out.block[b], out.block[b], _MM_SHUFFLE(3, 3, 3, 3));
  }
  return out;
}
// The last of the 16 prefix sums (the group's total). Scalar loads on purpose: the leaves were
// just written one at a time, and a vector load of a line with a pending narrower store waits
// for that store.
inline float leaf_total(const float* x) {
  float carry = 0.0f;
  for (int b = 0; b < 4; ++b) {
    const float* v = x + 4 * b;
    carry = ((v[0] + v[1]) + (v[2] + v[3])) + carry;
  }
  return carry;
}
// Number of the 16 prefix sums <= mass.
inline int count_at_most(const LeafPrefix& q, float mass) {
  const __m128 m = _mm_set1_ps(mass);
  const __m128i a = _mm_add_epi32(_mm_castps_si128(_mm_cmple_ps(q.block[0], m)),
                                  _mm_castps_si128(_mm_cmple_ps(q.block[1], m)));
  const __m128i b = _mm_add_epi32(_mm_castps_si128(_mm_cmple_ps(q.block[2], m)),
                                  _mm_castps_si128(_mm_cmple_ps(q.block[3], m)));
  __m128i c = _mm_add_epi32(a, b);
  c = _mm_add_epi32(c, _mm_shuffle_epi32(c, _MM_SHUFFLE(1, 0, 3, 2)));
  c = _mm_add_epi32(c, _mm_shuffle_epi32(c, _MM_SHUFFLE(2, 3, 0, 1)));
  return -_mm_cvtsi128_si32(c);
}
inline float leaf_prefix_at(const LeafPrefix& q, int k) {
  alignas(16) float values[kB];
  for (int b = 0; b < 4; ++b) _mm_store_ps(values + 4 * b, q.block[b]);
  return values[k];
}
#else
struct LeafPrefix {
  float value[kB];
};
inline LeafPrefix leaf_prefix(const float* x) {
  LeafPrefix out;
  float carry = 0.0f;
  for (int b = 0; b < 4; ++b) {
    const float* v = x + 4 * b;
    const float s = v[0] + v[1];
    out.value[4 * b] = v[0] + carry;
    out.value[4 * b + 1] = s + carry;
    out.value[4 * b + 2] = (s + v[2]) + carry;
    out.value[4 * b + 3] = (s + (v[2] + v[3])) + carry;
    carry = out.value[4 * b + 3];
  }
  return out;
}
inline float leaf_total(const float* x) {
  return leaf_prefix(x).value[kB - 1];
}
inline int count_at_most(const LeafPrefix& q, float mass) {
  int count = 0;
  for (float p : q.value) count += p <= mass ? 1 : 0;
  return count;
}
inline float leaf_prefix_at(const LeafPrefix& q, int k) {
  return q.value[k];
}
#endif

// The same prefix sums stored (for the single-precision internal levels).
inline void node_prefix(const float* x, float* p) {
#if defined(__SSE2__)
  const LeafPrefix q = leaf_prefix(x);
  for (int b = 0; b < 4; ++b) _mm_store_ps(p + 4 * b, q.block[b]);
#else
  const LeafPrefix q = leaf_prefix(x);
  for (int k = 0; k < kB; ++k) p[k] = q.value[k];
#endif
}

// Number of the 16 stored prefix sums `p` (non-decreasing) that are <= mass.
inline int count_at_most(const float* p, float mass) {
#if defined(__SSE2__)
  LeafPrefix q;
  for (int b = 0; b < 4; ++b) q.block[b] = _mm_load_ps(p + 4 * b);
  return count_at_most(q, mass);
#else
  int count = 0;
  for (int k = 0; k < kB; ++k) count += p[k] <= mass ? 1 : 0;
  return count;
#endif
}

// Inclusive prefix sums of 16 node values in double, in the same order as leaf_prefix(): blocks
// of 4 as (x0, x0 + x1, s + x2, s + (x2 + x3)), plus the previous blocks' total. The blocks are
// independent, so only the 3 carries are a chain.
inline void node_prefix(const double* x, double* p) {
#if defined(__SSE2__)
  __m128d low[4], high[4];
  for (int b = 0; b < 4; ++b) {
    const __m128d v01 = _mm_load_pd(x + 4 * b);
    const __m128d v23 = _mm_load_pd(x + 4 * b + 2);
    low[b] = _mm_add_pd(v01, _mm_unpacklo_pd(_mm_setzero_pd(), v01));  // (x0, x0 + x1)
    const __m128d y = _mm_add_pd(v23, _mm_unpacklo_pd(_mm_setzero_pd(), v23));
    high[b] = _mm_add_pd(y, _mm_unpackhi_pd(low[b], low[b]));  // (s + x2, s + (x2 + x3))
  }
  __m128d carry = _mm_setzero_pd();
  for (int b = 0; b < 4; ++b) {
    const __m128d h = _mm_add_pd(high[b], carry);
    _mm_store_pd(p + 4 * b, _mm_add_pd(low[b], carry));
    _mm_store_pd(p + 4 * b + 2, h);
    carry = _mm_unpackhi_pd(h, h);
  }
#else
  double carry = 0.0;
  for (int b = 0; b < 4; ++b) {
    const double* v = x + 4 * b;
    const double s = v[0] + v[1];
    p[4 * b] = v[0] + carry;
    p[4 * b + 1] = s + carry;
    p[4 * b + 2] = (s + v[2]) + carry;
    p[4 * b + 3] = (s + (v[2] + v[3])) + carry;
    carry = p[4 * b + 3];
  }
#endif
}

// Number of the 16 prefix sums `p` (non-decreasing) that are <= mass.
inline int count_at_most(const double* p, double mass) {
#if defined(__SSE2__)
  const __m128d m = _mm_set1_pd(mass);
  __m128i c = _mm_setzero_si128();
  for (int q = 0; q < kB / 2; ++q) {
    c = _mm_add_epi64(c, _mm_castpd_si128(_mm_cmple_pd(_mm_load_pd(p + 2 * q), m)));
  }
  c = _mm_add_epi64(c, _mm_unpackhi_epi64(c, c));
  return -static_cast<int>(_mm_cvtsi128_si64(c));
#else
  int count = 0;
  for (int k = 0; k < kB; ++k) count += p[k] <= mass ? 1 : 0;
  return count;
#endif
}

inline float min_positive16(const float* x) {
  float m = kInfinity;
  for (int k = 0; k < kB; ++k) m = std::min(m, x[k] > 0.0f ? x[k] : kInfinity);
  return m;
}

inline float min16(const float* x) {
  float m = x[0];
  for (int k = 1; k < kB; ++k) m = std::min(m, x[k]);
  return m;
}

// One step of the descent through a group of internal nodes: the child whose cumulative range
// [p[j - 1], p[j]) holds `mass` (rounded to T), and `mass` made relative to it. The prefix sums are
// monotone and exact on zeros, so a chosen j < 16 always has a non-empty range (a positive child)
// and the values are not read. Only a mass at or past the end (rounding) gives j = 16; then the
// last positive child is taken with a mass just below its value.
template <class T>
inline int descend(const T* p, const T* values, double& mass) {
  int j = count_at_most(p, static_cast<T>(mass));
  if (j < kB) {
    if (j > 0) mass = std::max(0.0, mass - static_cast<double>(p[j - 1]));
    return j;
  }
  j = kB - 1;
  while (j > 0 && !(values[j] > 0)) --j;
  mass = std::nextafter(static_cast<double>(values[j]), 0.0);
  return j;
}

// The same step over a group of 16 leaves: the mass is rounded to float and compared with the
// leaves' float prefix sums.
inline int descend_leaves(const float* leaves, double mass) {
  const LeafPrefix q = leaf_prefix(leaves);
  int j = count_at_most(q, static_cast<float>(mass));
  if (j < kB) return j;
  j = kB - 1;
  while (j > 0 && !(leaves[j] > 0.0f)) --j;
  return j;
}

std::int64_t round_up(std::int64_t n, std::int64_t multiple) {
  return (n + multiple - 1) / multiple * multiple;
}

}  // namespace

SumTree::SumTree(std::int64_t leaves, bool track_min)
    : leaves_(leaves), track_min_(track_min), min_root_(kInfinity) {
  SACNAV_DEMAND(leaves >= 1);
  // Level sizes: leaves padded to a multiple of 16; each internal level has one node per group
  // of 16 below, padded again, up to a level of a single group (at least one internal level).
  const std::int64_t padded_leaves = round_up(leaves, kB);
  std::int64_t n = padded_leaves;
  do {
    n = round_up(n / kB, kB);
    sizes_.push_back(n);
  } while (n > kB);
  const std::size_t top = sizes_.size();
  std::size_t doubles = 0;
  std::size_t floats = static_cast<std::size_t>(padded_leaves);
  for (std::size_t l = 0; l < top; ++l) {
    const auto size = static_cast<std::size_t>(sizes_[l]);
    (single(int(l + 1)) ? floats : doubles) += 2 * size;
    if (track_min_) floats += size;
  }
  // Every block is a multiple of 16 values, so each starts on a cache-line boundary.
  std::size_t at = detail::assign_huge_aligned(nodes_, std::max<std::size_t>(doubles, 1), 0.0);
  std::size_t float_at = detail::assign_huge_aligned(floats_, floats, 0.0f);
  leaf_ = floats_.data() + float_at;
  float_at += static_cast<std::size_t>(padded_leaves);
  value_.assign(top, nullptr);
  prefix_.assign(top, nullptr);
  value_single_.assign(top, nullptr);
  prefix_single_.assign(top, nullptr);
  for (std::size_t l = 0; l < top; ++l) {
    const auto size = static_cast<std::size_t>(sizes_[l]);
    if (single(int(l + 1))) {
      value_single_[l] = floats_.data() + float_at;
      prefix_single_[l] = floats_.data() + float_at + size;
      float_at += 2 * size;
    } else {
      value_[l] = nodes_.data() + at;
      prefix_[l] = nodes_.data() + at + size;
      at += 2 * size;
    }
  }
  if (track_min_) {
    std::fill(floats_.begin() + std::ptrdiff_t(float_at), floats_.end(), kInfinity);
    for (std::size_t l = 0; l < top; ++l) {
      min_.push_back(floats_.data() + float_at);
      float_at += static_cast<std::size_t>(sizes_[l]);
    }
  }
}

std::int64_t SumTree::level_size(int level) const {
  SACNAV_DEMAND(level >= 0 && level < levels());
  if (level == 0) return round_up(leaves_, kB);
  if (level == levels() - 1) return 1;
  return sizes_[std::size_t(level - 1)];
}

double SumTree::node(int level, std::int64_t index) const {
  SACNAV_DEMAND(index >= 0 && index < level_size(level));
  if (level == 0) return leaf_[index];
  if (level == levels() - 1) return total_;
  const std::size_t l = std::size_t(level - 1);
  return single(level) ? value_single_[l][index] : value_[l][index];
}

double SumTree::prefix_at(int level, std::int64_t index) const {
  const std::size_t l = std::size_t(level - 1);
  return single(level) ? prefix_single_[l][index] : prefix_[l][index];
}

namespace {

// The float a priority is stored as. A positive priority stays positive (sampleable) even
// below the smallest float.
inline float stored_priority(double priority) {
  SACNAV_DEMAND(priority >= 0.0 && std::isfinite(priority));
  float stored = static_cast<float>(priority);
  SACNAV_DEMAND(std::isfinite(stored));
  if (priority > 0.0 && stored == 0.0f) stored = std::numeric_limits<float>::denorm_min();
  return stored;
}

// Replaces the n node indices by their sibling groups (adjacent duplicates dropped) and
// recomputes each group's prefix sums from `value`; returns the number of groups.
template <class T>
int update_groups(const T* value, T* prefix, std::int64_t* index, int n) {
  int groups = 0;
  for (int r = 0; r < n; ++r) {
    const std::int64_t group = index[r] / kB;
    if (groups > 0 && index[groups - 1] == group) continue;
    index[groups++] = group;
    node_prefix(value + group * kB, prefix + group * kB);
  }
  return groups;
}

// Recomputes, for the n node indices `index` of one internal level (no two adjacent equal), each
// node's value from its child group (the group's last prefix sum) and its min; then replaces the
// indices by their sibling groups (= the parents, adjacent duplicates dropped), recomputes each
// group's prefix sums and returns how many remain.
template <class T, class BelowT>
int update_level(const BelowT* below_prefix, const float* below_min, T* value, T* prefix,
                 float* min, std::int64_t* index, int n) {
  for (int r = 0; r < n; ++r) {
    const std::int64_t node = index[r];
    value[node] = static_cast<T>(below_prefix[node * kB + kB - 1]);
    if (min != nullptr) min[node] = min16(below_min + node * kB);
  }
  // A second pass: reading a group right after one of its values was written stalls on the
  // store.
  return update_groups(value, prefix, index, n);
}

// update_level() for level 1, whose children are the leaves.
template <class T>
int update_leaf_parents(const float* leaves, float* min, T* value, T* prefix, std::int64_t* index,
                        int n) {
  for (int r = 0; r < n; ++r) {
    const float* children = leaves + index[r] * kB;
    value[index[r]] = leaf_total(children);
    if (min != nullptr) min[index[r]] = min_positive16(children);
  }
  return update_groups(value, prefix, index, n);
}

}  // namespace

void SumTree::set_leaf_only(std::int64_t leaf, double priority) {
  SACNAV_DEMAND(leaf >= 0 && leaf < leaves_);
  leaf_[leaf] = stored_priority(priority);
}

int SumTree::update_nodes(int level, std::int64_t* index, int n) {
  const std::size_t l = std::size_t(level - 1);
  float* min = track_min_ ? min_[l] : nullptr;
  if (level == 1) {
    if (single(1))
      return update_leaf_parents(leaf_, min, value_single_[0], prefix_single_[0], index, n);
    return update_leaf_parents(leaf_, min, value_[0], prefix_[0], index, n);
  }
  const float* below_min = track_min_ ? min_[l - 1] : nullptr;
  if (single(level)) {
    return update_level(prefix_single_[l - 1], below_min, value_single_[l], prefix_single_[l], min,
                        index, n);
  }
  if (single(level - 1)) {
    return update_level(prefix_single_[l - 1], below_min, value_[l], prefix_[l], min, index, n);
  }
  return update_level(prefix_[l - 1], below_min, value_[l], prefix_[l], min, index, n);
}

void SumTree::recompute_root() {
  const int top = static_cast<int>(sizes_.size());
  total_ = prefix_at(top, kB - 1);
  if (track_min_) min_root_ = min16(min_[std::size_t(top - 1)]);
}

void SumTree::set(std::int64_t leaf, double priority) {
  set_many(&leaf, &priority, 1);
}

void SumTree::set_many(const std::int64_t* leaves, const double* priorities, int count) {
  constexpr int kGroup = 256;
  std::int64_t index[kGroup];
  const int top = static_cast<int>(sizes_.size());
  for (int first = 0; first < count; first += kGroup) {
    const int rows = std::min(kGroup, count - first);
    // The leaves, and their level-1 parents (adjacent duplicates dropped).
    int n = 0;
    for (int r = 0; r < rows; ++r) {
      const std::int64_t leaf = leaves[first + r];
      SACNAV_DEMAND(leaf >= 0 && leaf < leaves_);
      leaf_[leaf] = stored_priority(priorities[first + r]);
      if (n == 0 || index[n - 1] != leaf / kB) index[n++] = leaf / kB;
    }
    // Level by level: each touched node from its children, then each touched sibling group's
    // prefix sums; the groups are the next level's touched nodes.
    for (int level = 1; level <= top; ++level) n = update_nodes(level, index, n);
    recompute_root();
  }
}

void SumTree::rebuild() {
  // set_many's path over every node, level by level: all nodes of a level (in chunks) before the
  // level above. Nodes past the last group below are padding and stay 0.
  constexpr int kChunk = 256;
  std::int64_t index[kChunk];
  const int top = static_cast<int>(sizes_.size());
  std::int64_t nodes = round_up(leaves_, kB) / kB;  // nodes of this level with children
  for (int level = 1; level <= top; ++level) {
    for (std::int64_t first = 0; first < nodes; first += kChunk) {
      const int n = static_cast<int>(std::min<std::int64_t>(kChunk, nodes - first));
      for (int r = 0; r < n; ++r) index[r] = first + r;
      update_nodes(level, index, n);
    }
    nodes = sizes_[std::size_t(level - 1)] / kB;  // the next level's: one per group of this one
  }
  recompute_root();
}

void SumTree::clear() {
  std::fill(floats_.begin(), floats_.end(), 0.0f);
  std::fill(nodes_.begin(), nodes_.end(), 0.0);
  for (std::size_t l = 0; l < min_.size(); ++l) {
    std::fill(min_[l], min_[l] + sizes_[l], kInfinity);
  }
  total_ = 0.0;
  min_root_ = kInfinity;
}

double SumTree::min_positive() const {
  SACNAV_DEMAND(track_min_);
  return min_root_;
}

std::int64_t SumTree::find(double mass) const {
  std::int64_t leaf = 0;
  find_many(&mass, &leaf, 1);
  return leaf;
}

namespace {

// One level of the batched descent for n samples: group[r] (the parent node) becomes the chosen
// child; the child's group one level down (`next`, 16 values of `NextT`) is prefetched.
template <class T, class NextT>
void descend_level(const T* prefix, const T* values, const NextT* next, double* mass,
                   std::int64_t* group, int n) {
  for (int r = 0; r < n; ++r) {
    const std::int64_t g = group[r];
    const std::int64_t child = g * kB + descend(prefix + g * kB, values + g * kB, mass[r]);
    group[r] = child;
    const NextT* line = next + child * kB;
    detail::prefetch(line);
    if (sizeof(NextT) * kB > 64) detail::prefetch(line + 64 / sizeof(NextT));
  }
}

}  // namespace

void SumTree::find_many(const double* masses, std::int64_t* out, int count) const {
  SACNAV_DEMAND(total() > 0.0);
  constexpr int kGroup = 64;
  double mass[kGroup];
  const int top = static_cast<int>(sizes_.size());
  for (int first = 0; first < count; first += kGroup) {
    const int n = std::min(kGroup, count - first);
    std::int64_t* group = out + first;
    for (int r = 0; r < n; ++r) {
      const double m = masses[first + r];
      mass[r] = m >= 0.0 ? m : 0.0;
      group[r] = 0;
    }
    // From the top group down, one level at a time for all n samples; group[] holds the parent
    // node of the group being searched at the current level.
    for (int level = top; level >= 1; --level) {
      const std::size_t l = std::size_t(level - 1);
      if (single(level)) {
        if (level == 1) {
          descend_level(prefix_single_[l], value_single_[l], leaf_, mass, group, n);
        } else {
          descend_level(prefix_single_[l], value_single_[l], prefix_single_[l - 1], mass, group, n);
        }
      } else if (single(level - 1) || level == 1) {
        const float* next = level == 1 ? leaf_ : prefix_single_[l - 1];
        descend_level(prefix_[l], value_[l], next, mass, group, n);
      } else {
        descend_level(prefix_[l], value_[l], prefix_[l - 1], mass, group, n);
      }
    }
    for (int r = 0; r < n; ++r)
      group[r] = group[r] * kB + descend_leaves(leaf_ + group[r] * kB, mass[r]);
  }
}

double SumTree::prefix_sum(std::int64_t leaf) const {
  SACNAV_DEMAND(leaf >= 0 && leaf <= leaves_);
  if (leaf == leaves_) return total();
  // Walk up from the leaf, adding the prefix of its left siblings at each level.
  double sum = 0.0;
  std::int64_t index = leaf / kB;
  const int within = int(leaf % kB);
  if (within > 0) sum += leaf_prefix_at(leaf_prefix(leaf_ + index * kB), within - 1);
  for (int level = 1; level <= static_cast<int>(sizes_.size()); ++level) {
    if (index % kB > 0) sum += prefix_at(level, index - 1);
    index /= kB;
  }
  return sum;
}

}  // namespace sacnav
