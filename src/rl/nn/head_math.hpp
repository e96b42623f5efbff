#pragma once
// Float exp and log1p for the SAC actor head (2 x batch x action values per update), written as
// branch-free polynomials over plain float and int arithmetic so the compiler vectorizes the
// head's loop: std::exp, std::tanh and std::log1p are scalar library calls (about 55 us of a
// 2x64 update's ~450 us went to them; docs/BENCHMARKS.md "The actor head's transcendentals").
// Results differ from the std:: functions in the last bits only (tests/rl/head_math_test.cpp
// bounds the error); the same inputs give the same bits on every machine of the same ISA.
#include <cstdint>
#include <cstring>

namespace sacnav::nn {

/// The bits of `from` as a `To` (std::bit_cast, which this C++17 library does not have).
template <class To, class From>
inline To bits_as(From from) {
  static_assert(sizeof(To) == sizeof(From));
  To to;
  std::memcpy(&to, &from, sizeof(To));
  return to;
}

/// e^x, x clamped to [-87, 88] (finite, normal results). Cephes' expf: x = n ln 2 + r with
/// |r| <= ln 2 / 2, a degree-5 polynomial for e^r, 2^n from the exponent bits. Relative error
/// below 2e-7 against the correctly rounded value.
inline float exp_poly(float x) {
  x = x < -87.0f ? -87.0f : x;
  x = x > 88.0f ? 88.0f : x;
  constexpr float kShift = 12582912.0f;  // 1.5 * 2^23: adding it rounds to the nearest integer
  const float t = x * 1.44269504088896341f + kShift;
  const float n = t - kShift;
  const std::int32_t k = bits_as<std::int32_t>(t) - bits_as<std::int32_t>(kShift);
  float r = x - n * 0.693359375f;  // ln 2 in two parts (Cody and Waite)
  r = r - n * -2.12194440e-4f;
  float p = 1.9875691500e-4f;
  p = p * r + 1.3981999507e-3f;
  p = p * r + 8.3334519073e-3f;
  p = p * r + 4.1665795894e-2f;
  p = p * r + 1.6666665459e-1f;
  p = p * r + 5.0000001201e-1f;
  const float y = p * r * r + r + 1.0f;
  return y * bits_as<float>((k + 127) << 23);
}

/// log(1 + z) for z in [0, 1]: 2 atanh(s) with s = z / (2 + z) in [0, 1/3] (no rounding of 1 + z,
/// so small z keep their precision), the series to s^15. Relative error below 3e-7.
inline float log1p_unit(float z) {
  const float s = z / (2.0f + z);
  const float s2 = s * s;
  float q = 1.0f / 15.0f;
  q = q * s2 + 1.0f / 13.0f;
  q = q * s2 + 1.0f / 11.0f;
  q = q * s2 + 1.0f / 9.0f;
  q = q * s2 + 1.0f / 7.0f;
  q = q * s2 + 1.0f / 5.0f;
  q = q * s2 + 1.0f / 3.0f;
  const float two_s = 2.0f * s;
  return two_s + two_s * s2 * q;
}

/// The squashed-Gaussian head of the SAC update over `rows` rows of A actions: row r of `out`
/// holds A means then A log-stds. Per value k = r A + j: log_std clamped to [lo, hi],
/// sd = e^log_std, u = mean + sd eps[k], a = tanh(u) and the log-density term
/// -eps^2 / 2 - log_std - log(1 - a^2), with z = e^(-2|u|) giving both tanh(u) = sign(u) (1 - z) /
/// (1 + z) and log(1 - a^2) = 2 (log 2 - u - softplus(-2u)), softplus(-2u) = max(-2u, 0) +
/// log1p(z). Writes action[k], sd[k] and term[k] (rows x A each; `term` also holds the
/// log-stds on the way). One loop over the values that the compiler vectorizes (head_math.cpp is
/// built with -fno-trapping-math, which lets it turn the selects into masks; results are those
/// of the same loop without it).
void squashed_gaussian_head(int rows, int A, const float* out, const float* eps, float lo, float hi,
                            float* action, float* sd, float* term);

}  // namespace sacnav::nn
