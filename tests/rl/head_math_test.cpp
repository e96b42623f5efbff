#include "rl/nn/head_math.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sacnav/core/rng.hpp"

namespace sacnav::nn {
namespace {

// e^x against the double-precision value, over the whole clamped range (every 1e-3) and near 0.
TEST(HeadMath, ExpPolyIsWithinTwoTenthsOfAMillionthRelative) {
  double worst = 0.0;
  for (double x = -87.0; x <= 88.0; x += 1e-3) {
    const float xf = static_cast<float>(x);
    const double exact = std::exp(static_cast<double>(xf));
    worst = std::max(worst, std::abs(exp_poly(xf) - exact) / exact);
  }
  for (float x : {0.0f, 1e-30f, -1e-30f, 1e-7f, -1e-7f}) {
    EXPECT_NEAR(exp_poly(x), std::exp(static_cast<double>(x)), 2e-7) << x;
  }
  EXPECT_LT(worst, 2e-7);
  // Beyond the range: clamped, finite, normal.
  EXPECT_TRUE(std::isnormal(exp_poly(-200.0f)));
  EXPECT_TRUE(std::isfinite(exp_poly(200.0f)));
  EXPECT_FLOAT_EQ(exp_poly(-200.0f), exp_poly(-87.0f));
}

// log(1 + z) on [0, 1], relative, tiny z included (where 1 + z would round away).
TEST(HeadMath, Log1pUnitIsWithinThreeTenthsOfAMillionthRelative) {
  double worst = 0.0;
  for (double z = 1e-6; z <= 1.0; z += 1e-6) {
    const float zf = static_cast<float>(z);
    const double exact = std::log1p(static_cast<double>(zf));
    worst = std::max(worst, std::abs(log1p_unit(zf) - exact) / exact);
  }
  for (float z : {1e-30f, 1e-20f, 1e-10f, 3e-8f}) {
    const double exact = std::log1p(static_cast<double>(z));
    worst = std::max(worst, std::abs(log1p_unit(z) - exact) / exact);
  }
  EXPECT_LT(worst, 3e-7);
  EXPECT_EQ(log1p_unit(0.0f), 0.0f);
}

// The whole head against the same equations in double (std:: functions): actions, standard
// deviations and log-density terms, with means and log-stds over and beyond the clamp range.
TEST(HeadMath, SquashedGaussianHeadMatchesTheEquationsInDouble) {
  constexpr int kRows = 517, kA = 3;  // an odd count: the vector loop's remainder too
  constexpr float kLo = -5.0f, kHi = 2.0f;
  Rng rng(7);
  std::vector<float> out(kRows * 2 * kA), eps(kRows * kA);
  for (float& v : out) v = static_cast<float>(rng.uniform(-12.0, 12.0));
  for (float& v : eps) v = static_cast<float>(rng.normal());
  out[0] = 0.0f;  // u = 0 exactly (eps 0, mean 0)
  eps[0] = 0.0f;
  std::vector<float> action(kRows * kA), sd(kRows * kA), term(kRows * kA);
  squashed_gaussian_head(kRows, kA, out.data(), eps.data(), kLo, kHi, action.data(), sd.data(),
                         term.data());
  for (int r = 0; r < kRows; ++r) {
    for (int j = 0; j < kA; ++j) {
      const int k = r * kA + j;
      const double mean = out[r * 2 * kA + j];
      const double log_std = std::clamp<double>(out[r * 2 * kA + kA + j], kLo, kHi);
      const double s = std::exp(log_std);
      const double u = mean + s * static_cast<double>(eps[k]);
      const double a = std::tanh(u);
      // log(1 - tanh^2) = 2 (log 2 - u - softplus(-2u)), stable for large |u|.
      const double softplus = std::max(-2.0 * u, 0.0) + std::log1p(std::exp(-std::abs(2.0 * u)));
      const double t = -0.5 * eps[k] * eps[k] - log_std - 2.0 * (std::log(2.0) - u - softplus);
      // Float rounding of sd carries into u: |du| <= 4e-7 sd |eps| + ulp(u).
      const double du = 4e-7 * s * std::abs(eps[k]) + 1.2e-7 * std::abs(u);
      EXPECT_NEAR(sd[k], s, 4e-7 * s) << k;
      EXPECT_NEAR(action[k], a, 3e-7 + du * (1.0 - a * a)) << k << " u " << u;
      EXPECT_NEAR(term[k], t, 2e-6 * (1.0 + std::abs(t)) + 4.0 * du) << k << " u " << u;
    }
  }
  EXPECT_EQ(action[0], 0.0f);
}

}  // namespace
}  // namespace sacnav::nn
