#include "rl/nn/head_math.hpp"

namespace sacnav::nn {

void squashed_gaussian_head(int rows, int A, const float* out, const float* eps, float lo, float hi,
                            float* action, float* sd, float* term) {
  // Means and log-stds side by side first, so the main loop runs over contiguous values.
  for (int r = 0; r < rows; ++r) {
    for (int j = 0; j < A; ++j) {
      action[r * A + j] = out[r * 2 * A + j];
      term[r * A + j] = out[r * 2 * A + A + j];
    }
  }
  const float log2 = 0.693147180559945309f;
  const int values = rows * A;
  for (int k = 0; k < values; ++k) {
    const float mean = action[k];
    float log_std = term[k];
    log_std = log_std < lo ? lo : log_std;
    log_std = log_std > hi ? hi : log_std;
    const float s = exp_poly(log_std);
    const float u = mean + s * eps[k];
    const float x = -2.0f * u;
    const float z = exp_poly(x < 0.0f ? x : -x);  // e^(-|x|)
    const float th = (1.0f - z) / (1.0f + z);
    const float softplus = (x > 0.0f ? x : 0.0f) + log1p_unit(z);
    term[k] = -0.5f * eps[k] * eps[k] - log_std - 2.0f * (log2 - u - softplus);
    action[k] = u < 0.0f ? -th : th;
    sd[k] = s;
  }
}

}  // namespace sacnav::nn
