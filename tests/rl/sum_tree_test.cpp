#include "sacnav/rl/replay/sum_tree.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "sacnav/core/rng.hpp"

namespace sacnav {
namespace {

long double naive_sum(const std::vector<double>& values) {
  long double sum = 0.0L;
  for (double v : values) sum += v;
  return sum;
}

// Every internal node of `tree` equals what a rebuild from the same leaves gives, bit for bit.
void expect_same_as_rebuilt(const SumTree& tree, const std::vector<double>& leaves) {
  SumTree fresh(tree.leaves(), tree.tracks_min());
  for (std::int64_t i = 0; i < tree.leaves(); ++i) fresh.set_leaf_only(i, leaves[std::size_t(i)]);
  fresh.rebuild();
  ASSERT_EQ(fresh.levels(), tree.levels());
  for (int level = 0; level < tree.levels(); ++level) {
    for (std::int64_t k = 0; k < tree.level_size(level); ++k) {
      ASSERT_EQ(tree.level_data(level)[k], fresh.level_data(level)[k])
          << "level " << level << " node " << k;
    }
  }
}

TEST(SumTree, LevelsShrinkByEightUpToOneRoot) {
  SumTree one(1);
  EXPECT_EQ(one.levels(), 2);
  EXPECT_EQ(one.level_size(0), 8);
  SumTree big(1000000);
  EXPECT_EQ(big.levels(), 8);  // 1M leaves: 7 levels above the leaves
  EXPECT_EQ(big.level_size(big.levels() - 1), 1);
  EXPECT_EQ(big.total(), 0.0);
}

TEST(SumTree, InvariantsHoldUnderRandomUpdates) {
  for (std::int64_t n : {1, 7, 8, 9, 63, 64, 65, 1000, 4097}) {
    SumTree tree(n, true);
    std::vector<double> leaves(std::size_t(n), 0.0);
    Rng rng{static_cast<std::uint64_t>(n)};
    for (int step = 0; step < 3000; ++step) {
      const auto leaf = std::int64_t(rng.below(std::uint64_t(n)));
      // A mix of zeros (evicted), tiny and large priorities.
      const double u = rng.uniform();
      const double p = u < 0.2 ? 0.0 : (u < 0.3 ? 1e-9 * rng.uniform() : 100.0 * rng.uniform());
      tree.set(leaf, p);
      leaves[std::size_t(leaf)] = p;
    }
    expect_same_as_rebuilt(tree, leaves);
    const long double exact = naive_sum(leaves);
    EXPECT_NEAR(double(tree.total()), double(exact), 1e-12 * double(exact) + 1e-300) << "n " << n;
    double smallest = std::numeric_limits<double>::infinity();
    for (double p : leaves) {
      if (p > 0.0) smallest = std::min(smallest, p);
    }
    EXPECT_EQ(tree.min_positive(), smallest);
    // Prefix sums are monotone and end at the total (up to rounding: summation orders differ).
    double previous = 0.0;
    for (std::int64_t i = 0; i < n; ++i) {
      const double prefix = tree.prefix_sum(i);
      ASSERT_GE(prefix, previous - 1e-12 * tree.total());
      previous = prefix;
    }
    EXPECT_NEAR(previous + leaves.back(), tree.total(), 1e-9 * tree.total());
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
  SumTree tree(20);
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

// Integer priorities (many zeros) keep every sum exact, in the tree and in the scan, so find()
// must agree with the brute force exactly, on 1e5 random masses and on every range boundary.
TEST(SumTree, FindAgreesWithABruteForcePrefixScan) {
  for (const std::int64_t n :
       {std::int64_t(1), std::int64_t(9), std::int64_t(4097), std::int64_t(100003)}) {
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
    for (int k = 0; k < 100000; ++k) masses.push_back(rng.uniform() * tree.total());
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
// the leaf found must own the mass up to that rounding, and never be a zero leaf.
TEST(SumTree, FindOwnsTheMassUpToRoundingForRealPriorities) {
  const std::int64_t n = 100000;
  SumTree tree(n);
  Rng rng(5);
  std::vector<double> leaves(static_cast<std::size_t>(n), 0.0);
  std::vector<double> prefix(static_cast<std::size_t>(n) + 1, 0.0);
  for (std::int64_t i = 0; i < n; ++i) {
    const double u = rng.uniform();
    leaves[std::size_t(i)] = u < 0.3 ? 0.0 : (u < 0.4 ? 1e-6 * rng.uniform() : rng.uniform());
    tree.set(i, leaves[std::size_t(i)]);
    prefix[std::size_t(i + 1)] = prefix[std::size_t(i)] + leaves[std::size_t(i)];
  }
  const double tolerance = 1e-9 * tree.total();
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
    }
  }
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
    std::vector<std::int64_t> slots(150);
    std::vector<double> priorities(150);
    std::int64_t slot = std::int64_t(rng.below(100));
    for (std::size_t k = 0; k < slots.size(); ++k) {
      slot = rng.uniform() < 0.1 ? std::int64_t(rng.below(5000))
                                 : (slot + std::int64_t(rng.below(60))) % 5000;
      slots[k] = slot;
      priorities[k] = rng.uniform() < 0.2 ? 0.0 : rng.uniform() * 4.0;
    }
    batched.set_many(slots.data(), priorities.data(), int(slots.size()));
    for (std::size_t k = 0; k < slots.size(); ++k) {
      sequential.set(slots[k], priorities[k]);
      leaves[std::size_t(slots[k])] = priorities[k];
    }
  }
  for (int level = 0; level < batched.levels(); ++level) {
    for (std::int64_t k = 0; k < batched.level_size(level); ++k) {
      ASSERT_EQ(batched.level_data(level)[k], sequential.level_data(level)[k]);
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

TEST(SumTreeDeathTest, RejectsNegativeAndNonFinitePriorities) {
  SumTree tree(10);
  EXPECT_DEATH(tree.set(0, -1.0), "invariant");
  EXPECT_DEATH(tree.set(0, std::numeric_limits<double>::quiet_NaN()), "invariant");
  EXPECT_DEATH(tree.set(10, 1.0), "invariant");
  EXPECT_DEATH(tree.find(0.0), "invariant");  // empty tree
}

}  // namespace
}  // namespace sacnav
