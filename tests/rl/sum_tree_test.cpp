#include "sacnav/rl/replay/sum_tree.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "rl/reference_sum_tree.hpp"
#include "sacnav/core/rng.hpp"

namespace sacnav {
namespace {

long double naive_sum(const std::vector<double>& values) {
  long double sum = 0.0L;
  for (double v : values) sum += v;
  return sum;
}

// The value a priority is stored as (leaves are floats).
double as_stored(double p) {
  return double(float(p));
}

// Every node of `tree` equals what a rebuild from the same leaves gives, bit for bit.
void expect_same_as_rebuilt(const SumTree& tree, const std::vector<double>& leaves) {
  SumTree fresh(tree.leaves(), tree.tracks_min());
  for (std::int64_t i = 0; i < tree.leaves(); ++i) fresh.set_leaf_only(i, leaves[std::size_t(i)]);
  fresh.rebuild();
  ASSERT_EQ(fresh.levels(), tree.levels());
  for (int level = 0; level < tree.levels(); ++level) {
    for (std::int64_t k = 0; k < tree.level_size(level); ++k) {
      ASSERT_EQ(tree.node(level, k), fresh.node(level, k)) << "level " << level << " node " << k;
    }
  }
  EXPECT_EQ(tree.total(), fresh.total());
  if (tree.tracks_min()) {
    EXPECT_EQ(tree.min_positive(), fresh.min_positive());
  }
}

// How far (in mass) the tree's leaf boundaries may sit from the exact cumulative sums: the
// single-precision parts (leaf groups and level 1) round the mass inside a level-2 node to float,
// so 4 float ulps of the largest level-2 node bound it (sums of up to 256 leaves).
double float_tolerance(const SumTree& tree) {
  double largest = 0.0;
  for (std::int64_t k = 0; k < tree.level_size(2); ++k)
    largest = std::max(largest, tree.node(2, k));
  return 4.0 * std::ldexp(largest, -24);
}

TEST(SumTree, LevelsShrinkBySixteenUpToOneRoot) {
  SumTree one(1);
  EXPECT_EQ(one.levels(), 3);  // leaves, one internal level, the root
  EXPECT_EQ(one.level_size(0), 16);
  EXPECT_EQ(one.level_size(2), 1);
  SumTree big(1000000);
  EXPECT_EQ(big.levels(), 6);  // 1M leaves: 5 levels above the leaves (8-ary: 7)
  EXPECT_EQ(big.level_size(0), 1000000);
  EXPECT_EQ(big.level_size(1), 62512);
  EXPECT_EQ(big.level_size(big.levels() - 1), 1);
  EXPECT_EQ(big.total(), 0.0);
}

TEST(SumTree, StoresPrioritiesAsFloats) {
  SumTree tree(20);
  tree.set(0, 0.1);
  EXPECT_EQ(tree.get(0), double(0.1f));
  EXPECT_EQ(tree.total(), double(0.1f));
  // A positive priority below the smallest float stays positive (sampleable).
  tree.set(1, 1e-60);
  EXPECT_EQ(tree.get(1), double(std::numeric_limits<float>::denorm_min()));
  tree.set(0, 0.0);
  EXPECT_EQ(tree.find(0.0), 1);
}

TEST(SumTree, InvariantsHoldUnderRandomUpdates) {
  // Sizes around the powers of 16 and some that are not near one.
  for (std::int64_t n : {1, 15, 16, 17, 255, 256, 257, 1000, 4097, 70001}) {
    SumTree tree(n, true);
    std::vector<double> leaves(std::size_t(n), 0.0);
    Rng rng{static_cast<std::uint64_t>(n)};
    for (int step = 0; step < 3000; ++step) {
      const auto leaf = std::int64_t(rng.below(std::uint64_t(n)));
      // A mix of zeros (evicted), tiny and large priorities.
      const double u = rng.uniform();
      const double p = u < 0.2 ? 0.0 : (u < 0.3 ? 1e-9 * rng.uniform() : 100.0 * rng.uniform());
      tree.set(leaf, p);
      leaves[std::size_t(leaf)] = as_stored(p);
      ASSERT_EQ(tree.get(leaf), leaves[std::size_t(leaf)]);
    }
    expect_same_as_rebuilt(tree, leaves);
    // Leaf groups and level 1 sum in single precision: the total is the exact sum up to float
    // rounding of those partial sums.
    const long double exact = naive_sum(leaves);
    EXPECT_NEAR(double(tree.total()), double(exact), 1e-6 * double(exact) + 1e-300) << "n " << n;
    double smallest = std::numeric_limits<double>::infinity();
    for (double p : leaves) {
      if (p > 0.0) smallest = std::min(smallest, p);
    }
    EXPECT_EQ(tree.min_positive(), smallest);
    // Prefix sums are monotone (up to the float rounding of the partial sums) and end at the
    // total.
    double previous = 0.0;
    const double tolerance = float_tolerance(tree);
    for (std::int64_t i = 0; i < n; ++i) {
      const double prefix = tree.prefix_sum(i);
      ASSERT_GE(prefix, previous - tolerance) << "n " << n << " leaf " << i;
      previous = prefix;
    }
    EXPECT_NEAR(previous + leaves.back(), tree.total(), 1e-6 * tree.total());
    EXPECT_EQ(tree.prefix_sum(n), tree.total());
  }
}

TEST(SumTree, TotalDoesNotDriftOverManyUpdates) {
  // Accumulating deltas would drift; recomputing from children keeps the total exact.
  SumTree tree(1000);
  std::vector<double> leaves(1000, 0.0);
  Rng rng(9);
  for (int step = 0; step < 200000; ++step) {
    const auto leaf = std::int64_t(rng.below(1000));
    const double p = std::pow(rng.uniform() * 1e3, 0.6);
    tree.set(leaf, p);
    leaves[std::size_t(leaf)] = p;
  }
  for (std::int64_t leaf = 0; leaf < 1000; ++leaf) tree.set(leaf, 0.0);
  EXPECT_EQ(tree.total(), 0.0);  // exactly zero, no residue
}

TEST(SumTree, FindReturnsTheLeafOwningTheMass) {
  SumTree tree(20);  // two leaf groups
  const std::vector<double> p = {0, 1, 0, 0, 2, 0.5, 0, 0, 0, 3, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1.5};
  for (std::int64_t i = 0; i < 20; ++i) tree.set(i, p[std::size_t(i)]);
  EXPECT_EQ(tree.total(), 8.0);
  EXPECT_EQ(tree.find(0.0), 1);
  EXPECT_EQ(tree.find(0.999), 1);
  EXPECT_EQ(tree.find(1.0), 4);
  EXPECT_EQ(tree.find(3.2), 5);
  EXPECT_EQ(tree.find(3.5), 9);
  EXPECT_EQ(tree.find(6.49), 9);
  EXPECT_EQ(tree.find(6.5), 19);
  EXPECT_EQ(tree.find(7.9999), 19);
  // At or past the end (rounding), the last positive leaf; never a zero leaf.
  EXPECT_EQ(tree.find(8.0), 19);
  EXPECT_EQ(tree.find(1e9), 19);
  EXPECT_EQ(tree.find(-1.0), 1);
}

TEST(SumTree, FindNeverReturnsAZeroLeaf) {
  SumTree tree(5000);
  Rng rng(4);
  std::vector<double> leaves(5000, 0.0);
  for (std::int64_t i = 0; i < 5000; ++i) {
    leaves[std::size_t(i)] = rng.uniform() < 0.7 ? 0.0 : rng.uniform();
    tree.set(i, leaves[std::size_t(i)]);
  }
  for (int k = 0; k < 100000; ++k) {
    const std::int64_t leaf = tree.find(rng.uniform() * tree.total());
    ASSERT_GT(leaves[std::size_t(leaf)], 0.0);
  }
  // The extreme masses as well.
  EXPECT_GT(leaves[std::size_t(tree.find(0.0))], 0.0);
  EXPECT_GT(leaves[std::size_t(tree.find(std::nextafter(tree.total(), 0.0)))], 0.0);
  EXPECT_GT(leaves[std::size_t(tree.find(tree.total()))], 0.0);
}

// The leaf a brute-force prefix scan gives for `mass`: the first leaf whose cumulative range
// [prefix[i], prefix[i + 1]) holds it (zero leaves have empty ranges); a mass at or past the end
// gives the last positive leaf. `prefix` has leaves + 1 entries, prefix[0] = 0.
std::int64_t scan_leaf(const std::vector<double>& prefix, double mass) {
  const auto n = std::int64_t(prefix.size()) - 1;
  for (std::int64_t i = 0; i < n; ++i) {
    if (mass < prefix[std::size_t(i + 1)]) return i;
  }
  std::int64_t last = n - 1;
  while (last > 0 && prefix[std::size_t(last + 1)] == prefix[std::size_t(last)]) --last;
  return last;
}

// The same answer by binary search over the scanned prefix sums (for trees too large to scan
// once per query).
std::int64_t bisect_leaf(const std::vector<double>& prefix, double mass) {
  const auto end = std::upper_bound(prefix.begin() + 1, prefix.end(), mass);
  if (end == prefix.end()) return scan_leaf(prefix, prefix.back());
  return std::int64_t(end - prefix.begin()) - 1;
}

// Integer priorities (many zeros) keep every sum exact, in the tree (floats included: no sum
// reaches 2^24) and in the scan, so find() must agree with the brute force exactly, on 1e5
// random half-integer masses (exact in float as well) and on every range boundary.
TEST(SumTree, FindAgreesWithABruteForcePrefixScan) {
  for (const std::int64_t n : {std::int64_t(1), std::int64_t(9), std::int64_t(17),
                               std::int64_t(4097), std::int64_t(100003)}) {
    SumTree tree(n);
    Rng rng(std::uint64_t(77 + n));
    std::vector<double> prefix(std::size_t(n) + 1, 0.0);
    for (std::int64_t i = 0; i < n; ++i) {
      // Leaf 1 always positive (a non-empty tree), 40 % zeros elsewhere.
      const bool zero = i != 1 % n && rng.uniform() < 0.4;
      const double p = zero ? 0.0 : double(1 + rng.below(1000));
      tree.set(i, p);
      prefix[std::size_t(i + 1)] = prefix[std::size_t(i)] + p;
    }
    ASSERT_EQ(tree.total(), prefix.back()) << "n " << n;
    const bool small = n <= 5000;  // scan per query; larger trees bisect the scanned sums
    std::vector<double> masses;
    for (int k = 0; k < 100000; ++k) {
      masses.push_back(std::floor(rng.uniform() * tree.total()) + 0.5);
    }
    for (std::int64_t i = 0; i <= std::min<std::int64_t>(n, 20000); ++i) {
      masses.push_back(prefix[std::size_t(i)]);  // every boundary (up to 2e4 of them)
    }
    masses.push_back(std::nextafter(tree.total(), 0.0));
    masses.push_back(tree.total());
    std::vector<std::int64_t> many(masses.size());
    tree.find_many(masses.data(), many.data(), int(masses.size()));
    for (std::size_t k = 0; k < masses.size(); ++k) {
      const std::int64_t expected =
          small ? scan_leaf(prefix, masses[k]) : bisect_leaf(prefix, masses[k]);
      ASSERT_EQ(tree.find(masses[k]), expected) << "n " << n << " mass " << masses[k];
      ASSERT_EQ(many[k], expected) << "n " << n << " mass " << masses[k];
    }
  }
}

// Real-valued priorities: sums round differently in the tree and in a left-to-right scan, so
// the leaf found must own the mass up to that rounding (float rounding of sums of up to 256
// leaves, see float_tolerance), and never be a zero leaf.
TEST(SumTree, FindOwnsTheMassUpToRoundingForRealPriorities) {
  const std::int64_t n = 100000;
  SumTree tree(n);
  Rng rng(5);
  std::vector<double> leaves(static_cast<std::size_t>(n), 0.0);
  std::vector<double> prefix(static_cast<std::size_t>(n) + 1, 0.0);
  for (std::int64_t i = 0; i < n; ++i) {
    const double u = rng.uniform();
    leaves[std::size_t(i)] =
        as_stored(u < 0.3 ? 0.0 : (u < 0.4 ? 1e-6 * rng.uniform() : rng.uniform()));
    tree.set(i, leaves[std::size_t(i)]);
    prefix[std::size_t(i + 1)] = prefix[std::size_t(i)] + leaves[std::size_t(i)];
  }
  // The float sums round (float_tolerance) and their rounding accumulates along the cumulative
  // sums (at most ~1e-7 of the mass before): both stay a small part of a leaf (~0.45 here).
  const double tolerance = float_tolerance(tree) + 1e-7 * tree.total();
  EXPECT_LT(tolerance, 0.01);
  int exact = 0;
  for (int k = 0; k < 100000; ++k) {
    const double mass = rng.uniform() * tree.total();
    const std::int64_t leaf = tree.find(mass);
    ASSERT_GT(leaves[std::size_t(leaf)], 0.0) << mass;
    ASSERT_LE(prefix[std::size_t(leaf)], mass + tolerance) << "leaf " << leaf;
    ASSERT_GT(prefix[std::size_t(leaf + 1)], mass - tolerance) << "leaf " << leaf;
    const std::int64_t expected = bisect_leaf(prefix, mass);
    // Away from a boundary (farther than the rounding), the leaf is the brute force's exactly.
    if (std::min(mass - prefix[std::size_t(expected)], prefix[std::size_t(expected + 1)] - mass) >
        tolerance) {
      ASSERT_EQ(leaf, expected) << mass;
      ++exact;
    }
  }
  EXPECT_GT(exact, 95000);  // almost every mass is farther than that from a boundary
}

TEST(SumTree, FindManyMatchesFind) {
  SumTree tree(70000);
  Rng rng(21);
  for (std::int64_t i = 0; i < 70000; ++i) tree.set(i, rng.uniform() < 0.5 ? 0.0 : rng.uniform());
  std::vector<double> masses(300);
  for (double& m : masses) m = rng.uniform() * tree.total();
  masses[0] = 0.0;
  masses[1] = tree.total();
  masses[2] = -5.0;
  std::vector<std::int64_t> leaves(masses.size());
  tree.find_many(masses.data(), leaves.data(), int(masses.size()));
  for (std::size_t k = 0; k < masses.size(); ++k) ASSERT_EQ(leaves[k], tree.find(masses[k])) << k;
}

TEST(SumTree, SetManyGivesTheSameTreeAsSequentialSets) {
  SumTree batched(5000, true), sequential(5000, true);
  Rng rng(31);
  std::vector<double> leaves(5000, 0.0);
  for (int round = 0; round < 50; ++round) {
    // Sorted runs (as stratified sampling gives), duplicates and unsorted rows mixed in.
    // Batches shorter and longer than set_many's chunk of 256 rows.
    const std::size_t rows = round % 2 == 0 ? 150 : 600;
    std::vector<std::int64_t> slots(rows);
    std::vector<double> priorities(rows);
    std::int64_t slot = std::int64_t(rng.below(100));
    for (std::size_t k = 0; k < slots.size(); ++k) {
      slot = rng.uniform() < 0.1 ? std::int64_t(rng.below(5000))
                                 : (slot + std::int64_t(rng.below(60))) % 5000;
      slots[k] = slot;
      priorities[k] = as_stored(rng.uniform() < 0.2 ? 0.0 : rng.uniform() * 4.0);
    }
    batched.set_many(slots.data(), priorities.data(), int(slots.size()));
    for (std::size_t k = 0; k < slots.size(); ++k) {
      sequential.set(slots[k], priorities[k]);
      leaves[std::size_t(slots[k])] = priorities[k];
    }
  }
  for (int level = 0; level < batched.levels(); ++level) {
    for (std::int64_t k = 0; k < batched.level_size(level); ++k) {
      ASSERT_EQ(batched.node(level, k), sequential.node(level, k));
    }
  }
  EXPECT_EQ(batched.min_positive(), sequential.min_positive());
  expect_same_as_rebuilt(batched, leaves);
}

TEST(SumTree, ClearResetsTotalAndMin) {
  SumTree tree(100, true);
  tree.set(3, 2.0);
  tree.set(50, 0.5);
  EXPECT_EQ(tree.min_positive(), 0.5);
  tree.set(50, 0.0);
  EXPECT_EQ(tree.min_positive(), 2.0);
  tree.clear();
  EXPECT_EQ(tree.total(), 0.0);
  EXPECT_EQ(tree.min_positive(), std::numeric_limits<double>::infinity());
}

// Fills `tree` and `reference` with the same priorities: (|delta| + 1e-6)^0.6 in float, as
// PrioritizedReplay computes them, with |delta| exponential (like TD errors) and 5 % zeros.
std::vector<double> fill_like_td_errors(SumTree& tree, test::ReferenceSumTree& reference,
                                        Rng& rng) {
  std::vector<double> leaves(std::size_t(tree.leaves()), 0.0);
  for (std::int64_t i = 0; i < tree.leaves(); ++i) {
    const float delta = float(-std::log(1.0 - rng.uniform()));
    const double p = rng.uniform() < 0.05 ? 0.0 : double(std::pow(delta + 1e-6f, 0.6f));
    leaves[std::size_t(i)] = p;
    tree.set_leaf_only(i, p);
    reference.set_leaf_only(i, p);
  }
  tree.rebuild();
  reference.rebuild();
  return leaves;
}

// The distribution against the earlier tree (8-ary, all double), on the same masses: a 1M tree
// of TD-like priorities. The two trees differ only in rounding: the float sums of the leaf groups
// and of level 1 shift the cumulative boundaries by at most float_tolerance() plus the drift
// their rounding accumulates along the tree (measured: ~1e-9 of the total). So (1) every leaf found
// is positive, (2) wherever the trees disagree, the new leaf is the reference's positive
// neighbour, the mass lying within that shift of their common boundary, and (3) disagreements
// are rare. A chi-square test over 1000 bins of leaves then checks the frequencies themselves.
TEST(SumTree, SamplesTheSameDistributionAsThe8aryDoubleTree) {
  const std::int64_t n = 1000000;
  SumTree tree(n);
  test::ReferenceSumTree reference(n);
  Rng rng(1234);
  const std::vector<double> leaves = fill_like_td_errors(tree, reference, rng);
  std::vector<double> prefix(std::size_t(n) + 1, 0.0);
  for (std::int64_t i = 0; i < n; ++i)
    prefix[std::size_t(i + 1)] = prefix[std::size_t(i)] + leaves[std::size_t(i)];
  EXPECT_NEAR(tree.total(), reference.total(), 1e-7 * reference.total());
  const double shift = float_tolerance(tree) + 1e-8 * tree.total();
  constexpr int kBins = 1000;
  std::vector<double> counts(kBins, 0.0);
  const int draws = 2000000;
  std::vector<double> masses(1024);
  std::vector<std::int64_t> found(masses.size());
  int disagreements = 0;
  double farthest = 0.0;  // largest distance of a disagreeing mass from the boundary
  for (int first = 0; first < draws; first += int(masses.size())) {
    for (double& m : masses) m = rng.uniform() * tree.total();
    tree.find_many(masses.data(), found.data(), int(masses.size()));
    for (std::size_t k = 0; k < masses.size(); ++k) {
      const std::int64_t leaf = found[k];
      ASSERT_GT(leaves[std::size_t(leaf)], 0.0) << "zero leaf " << leaf;
      counts[std::size_t(leaf * kBins / n)] += 1.0;
      const std::int64_t expected = reference.find(masses[k]);
      if (leaf == expected) continue;
      ++disagreements;
      // Neighbours: only zero leaves between them, the mass near the boundary between them.
      const std::int64_t low = std::min(leaf, expected), high = std::max(leaf, expected);
      ASSERT_EQ(prefix[std::size_t(low + 1)], prefix[std::size_t(high)]) << low << " " << high;
      ASSERT_NEAR(masses[k], prefix[std::size_t(high)], shift) << low << " " << high;
      farthest = std::max(farthest, std::fabs(masses[k] - prefix[std::size_t(high)]));
    }
  }
  RecordProperty("disagreements", disagreements);
  RecordProperty("farthest_from_boundary", std::to_string(farthest));
  RecordProperty("shift_bound", std::to_string(shift));

  EXPECT_LT(disagreements, draws / 1000) << disagreements;
  double chi2 = 0.0;
  for (int b = 0; b < kBins; ++b) {
    const std::int64_t first_leaf = (b * n + kBins - 1) / kBins;
    const std::int64_t end_leaf = ((b + 1) * n + kBins - 1) / kBins;
    const double expected =
        draws * (prefix[std::size_t(end_leaf)] - prefix[std::size_t(first_leaf)]) / prefix.back();
    chi2 += (counts[std::size_t(b)] - expected) * (counts[std::size_t(b)] - expected) / expected;
  }
  // 999 degrees of freedom: P(chi2 > 1143) = 0.001.
  RecordProperty("chi2", std::to_string(chi2));
  EXPECT_LT(chi2, 1143.0);
}

// A small tree, exact expected frequencies: 37 leaves (not a multiple of 16) with real
// priorities and zeros; 1e6 uniform masses; every leaf's count against p_i / sum p, and the
// leaves found against the reference tree's on the same masses.
TEST(SumTree, SmallTreeFrequenciesMatchThePriorities) {
  const std::int64_t n = 37;
  SumTree tree(n);
  test::ReferenceSumTree reference(n);
  Rng rng(99);
  std::vector<double> leaves(std::size_t(n), 0.0);
  for (std::int64_t i = 0; i < n; ++i) {
    leaves[std::size_t(i)] = i % 5 == 3 ? 0.0 : as_stored(0.1 + rng.uniform() * 3.0);
    tree.set(i, leaves[std::size_t(i)]);
    reference.set_leaf_only(i, leaves[std::size_t(i)]);
  }
  reference.rebuild();
  const double total = double(naive_sum(leaves));
  std::vector<double> counts(std::size_t(n), 0.0);
  const int draws = 1000000;
  int disagreements = 0;
  for (int k = 0; k < draws; ++k) {
    const double u = rng.uniform();
    const std::int64_t leaf = tree.find(u * tree.total());
    counts[std::size_t(leaf)] += 1.0;
    disagreements += leaf != reference.find(u * reference.total()) ? 1 : 0;
  }
  double chi2 = 0.0;
  int cells = 0;
  for (std::int64_t i = 0; i < n; ++i) {
    if (leaves[std::size_t(i)] == 0.0) {
      EXPECT_EQ(counts[std::size_t(i)], 0.0) << "zero leaf " << i;
      continue;
    }
    const double expected = draws * leaves[std::size_t(i)] / total;
    chi2 += (counts[std::size_t(i)] - expected) * (counts[std::size_t(i)] - expected) / expected;
    ++cells;
  }
  EXPECT_EQ(cells, 30);
  // 29 degrees of freedom: P(chi2 > 58.3) = 0.001.
  EXPECT_LT(chi2, 58.3);
  // Boundaries differ by float rounding only (~1e-7 of a leaf): a handful of masses at most.
  EXPECT_LE(disagreements, 5);
}

// Edge case: one positive leaf among zeros, at the start, the middle or the end of trees whose
// sizes are not powers of 16: every mass, including 0, the total and past it, finds that leaf.
TEST(SumTree, OnePositiveLeafAmongZerosIsAlwaysFound) {
  for (const std::int64_t n : {std::int64_t(1), std::int64_t(17), std::int64_t(1000000)}) {
    SumTree tree(n, true);
    for (const std::int64_t leaf : {std::int64_t(0), n / 2, n - 1}) {
      tree.clear();
      tree.set(leaf, 0.3);
      EXPECT_EQ(tree.min_positive(), double(0.3f));
      for (const double mass : {0.0, tree.total() / 3.0, std::nextafter(tree.total(), 0.0),
                                tree.total(), 2.0 * tree.total(), -1.0}) {
        ASSERT_EQ(tree.find(mass), leaf) << "n " << n << " mass " << mass;
      }
      std::vector<double> masses(300);
      for (std::size_t k = 0; k < masses.size(); ++k) masses[k] = tree.total() * double(k) / 299.0;
      std::vector<std::int64_t> found(masses.size());
      tree.find_many(masses.data(), found.data(), int(masses.size()));
      for (std::int64_t f : found) ASSERT_EQ(f, leaf);
    }
  }
}

// Edge case: tiny priorities beside huge ones. (1) Inside every leaf group (1e3 and 1e-3
// alternating, ratio 1e6): no zero leaf is ever found and the tiny leaves are found about as
// rarely as their mass says. (2) A group of only tiny leaves in front of huge ones is
// addressable leaf by leaf (the mass inside a group is relative to the group, so its rounding
// scales with the group, not with the total).
TEST(SumTree, TinyPrioritiesBesideHugeOnes) {
  const std::int64_t n = 4096 + 7;
  SumTree tree(n);
  std::vector<double> leaves(static_cast<std::size_t>(n), 0.0);
  double tiny_mass = 0.0;
  for (std::int64_t i = 0; i < n; ++i) {
    leaves[std::size_t(i)] = i < 16 ? 1e-3 : (i % 2 == 0 ? 1e3 : (i % 7 == 0 ? 0.0 : 1e-3));
    tree.set(i, leaves[std::size_t(i)]);
    if (leaves[std::size_t(i)] == 1e-3) tiny_mass += as_stored(1e-3);
  }
  Rng rng(5);
  int tiny = 0;
  const int draws = 1000000;
  for (int k = 0; k < draws; ++k) {
    const std::int64_t leaf = tree.find(rng.uniform() * tree.total());
    ASSERT_GT(leaves[std::size_t(leaf)], 0.0);
    tiny += leaves[std::size_t(leaf)] < 1.0 ? 1 : 0;
  }
  // Expected draws * tiny_mass / total ~ 0.9.
  EXPECT_LE(tiny, 10) << "expected " << draws * tiny_mass / tree.total();
  for (std::int64_t i = 0; i < 16; ++i) {
    EXPECT_EQ(tree.find((double(i) + 0.5) * as_stored(1e-3)), i);
  }
  EXPECT_EQ(tree.find(16.0 * as_stored(1e-3) + 1.0), 16);
}

TEST(SumTreeDeathTest, RejectsNegativeAndNonFinitePriorities) {
  SumTree tree(10);
  EXPECT_DEATH(tree.set(0, -1.0), "invariant");
  EXPECT_DEATH(tree.set(0, std::numeric_limits<double>::quiet_NaN()), "invariant");
  EXPECT_DEATH(tree.set(10, 1.0), "invariant");
  EXPECT_DEATH(tree.set(0, 1e39), "invariant");  // not finite as a float
  EXPECT_DEATH(tree.find(0.0), "invariant");     // empty tree
}

}  // namespace
}  // namespace sacnav
