// Shared network building blocks of the agents: see network.hpp.
#include "rl/nn/network.hpp"

#include <dlfcn.h>
#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>

#include "sacnav/core/error.hpp"

namespace sacnav::nn {

at::Device parse_device(const std::string& device) {
  if (device == "cpu") return at::Device(at::kCPU);
  if (device == "cuda") {
    if (!at::hasCUDA()) {
      throw InputError("--device cuda: this LibTorch has no CUDA support or no GPU is visible");
    }
    return at::Device(at::kCUDA);
  }
  throw InputError("--device '" + device + "': expected cpu or cuda");
}

namespace {

// Adam step (PyTorch's formulas: m = lerp(m, g, 1 - b1), v = b2 v + (1 - b2) g^2,
// p -= lr / bc1 * m / (sqrt(v) / sqrt(bc2) + eps)) and optional Polyak averaging into `target`
// (target += tau (p - target)) in the same pass over memory. The scalar loop is the definition;
// the AVX2 version does the same IEEE operations in the same order 8 lanes at a time (no FMA:
// the build contracts none either), so both give the same bits. (The compiler does not vectorize
// the scalar loop itself: std::sqrt may set errno, and no -f flags are exported.)
struct AdamStep {
  float w1, b2, w2, step, inv_sqrt_bc2, eps, tau;
};

inline void adam_scalar(float* __restrict p, const float* __restrict g, float* __restrict m,
                        float* __restrict v, std::int64_t begin, std::int64_t end,
                        const AdamStep& k, float* __restrict target) {
  for (std::int64_t i = begin; i < end; ++i) {
    const float gi = g[i];
    const float mi = m[i] + k.w1 * (gi - m[i]);
    const float vi = k.b2 * v[i] + k.w2 * gi * gi;
    m[i] = mi;
    v[i] = vi;
    const float pi = p[i] - k.step * mi / (std::sqrt(vi) * k.inv_sqrt_bc2 + k.eps);
    p[i] = pi;
    if (target != nullptr) target[i] += k.tau * (pi - target[i]);
  }
}

#if defined(__x86_64__)
__attribute__((target("avx2"))) void adam_avx2(float* __restrict p, const float* __restrict g,
                                               float* __restrict m, float* __restrict v,
                                               std::int64_t n, const AdamStep& k,
                                               float* __restrict target) {
  const __m256 w1 = _mm256_set1_ps(k.w1), b2 = _mm256_set1_ps(k.b2), w2 = _mm256_set1_ps(k.w2);
  const __m256 step = _mm256_set1_ps(k.step), inv = _mm256_set1_ps(k.inv_sqrt_bc2);
  const __m256 eps = _mm256_set1_ps(k.eps), tau = _mm256_set1_ps(k.tau);
  std::int64_t i = 0;
  for (; i + 8 <= n; i += 8) {
    const __m256 gi = _mm256_loadu_ps(g + i), m0 = _mm256_loadu_ps(m + i);
    const __m256 mi = _mm256_add_ps(m0, _mm256_mul_ps(w1, _mm256_sub_ps(gi, m0)));
    const __m256 vi = _mm256_add_ps(_mm256_mul_ps(b2, _mm256_loadu_ps(v + i)),
                                    _mm256_mul_ps(_mm256_mul_ps(w2, gi), gi));
    _mm256_storeu_ps(m + i, mi);
    _mm256_storeu_ps(v + i, vi);
    const __m256 den = _mm256_add_ps(_mm256_mul_ps(_mm256_sqrt_ps(vi), inv), eps);
    const __m256 pi =
        _mm256_sub_ps(_mm256_loadu_ps(p + i), _mm256_div_ps(_mm256_mul_ps(step, mi), den));
    _mm256_storeu_ps(p + i, pi);
    if (target != nullptr) {
      const __m256 t = _mm256_loadu_ps(target + i);
      _mm256_storeu_ps(target + i, _mm256_add_ps(t, _mm256_mul_ps(tau, _mm256_sub_ps(pi, t))));
    }
  }
  adam_scalar(p, g, m, v, i, n, k, target);
}

#endif

void fused_adam_cpu(float* __restrict p, const float* __restrict g, float* __restrict m,
                    float* __restrict v, std::int64_t n, float b1, float b2, float step,
                    float inv_sqrt_bc2, float eps, float* __restrict target, float tau) {
  const AdamStep k{1.0f - b1, b2, 1.0f - b2, step, inv_sqrt_bc2, eps, tau};
#if defined(__x86_64__)
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx2) {
    adam_avx2(p, g, m, v, n, k, target);
    return;
  }
#endif
  adam_scalar(p, g, m, v, 0, n, k, target);
}

}  // namespace

std::vector<int> layer_sizes(int in, const std::vector<int>& hidden, int out) {
  std::vector<int> s{in};
  s.insert(s.end(), hidden.begin(), hidden.end());
  s.push_back(out);
  return s;
}

NetStack::NetStack(std::vector<int> layer_sizes, int stack, at::Device device, bool norm)
    : sizes(std::move(layer_sizes)), count(stack), layer_norm(norm) {
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) {
    per_net += static_cast<std::int64_t>(sizes[l]) * sizes[l + 1] + sizes[l + 1];
    if (layer_norm && l + 2 < sizes.size()) per_net += 2 * sizes[l + 1];
  }
  const auto opts = at::TensorOptions().dtype(at::kFloat).device(device);
  param = at::zeros({per_net * count}, opts);
  grad = at::zeros({per_net * count}, opts);
  adam_m = at::zeros({per_net * count}, opts);
  adam_v = at::zeros({per_net * count}, opts);
  scratch = at::zeros({per_net * count}, opts);
  nets.resize(count);
  for (int k = 0; k < count; ++k) {
    std::int64_t offset = per_net * k;
    for (std::size_t l = 0; l + 1 < sizes.size(); ++l) {
      Layer layer;
      layer.in = sizes[l];
      layer.out = sizes[l + 1];
      const std::int64_t nw = static_cast<std::int64_t>(layer.in) * layer.out;
      layer.w = param.narrow(0, offset, nw).view({layer.in, layer.out});
      layer.gw = grad.narrow(0, offset, nw).view({layer.in, layer.out});
      offset += nw;
      layer.b = param.narrow(0, offset, layer.out);
      layer.gb = grad.narrow(0, offset, layer.out);
      offset += layer.out;
      if (layer_norm && l + 2 < sizes.size()) {
        layer.norm_gain = param.narrow(0, offset, layer.out);
        layer.g_norm_gain = grad.narrow(0, offset, layer.out);
        offset += layer.out;
        layer.norm_bias = param.narrow(0, offset, layer.out);
        layer.g_norm_bias = grad.narrow(0, offset, layer.out);
        offset += layer.out;
      }
      nets[k].push_back(layer);
    }
  }
}

void NetStack::initialize(Rng& rng) {
  std::vector<float> host(static_cast<std::size_t>(per_net * count));
  std::size_t i = 0;
  for (int k = 0; k < count; ++k) {
    for (std::size_t l = 0; l + 1 < sizes.size(); ++l) {
      const double bound = 1.0 / std::sqrt(static_cast<double>(sizes[l]));
      const std::size_t n = static_cast<std::size_t>(sizes[l]) * sizes[l + 1] + sizes[l + 1];
      for (std::size_t j = 0; j < n; ++j)
        host[i++] = static_cast<float>(rng.uniform(-bound, bound));
      if (layer_norm && l + 2 < sizes.size()) {
        for (int j = 0; j < sizes[l + 1]; ++j) host[i++] = 1.0f;  // gain
        for (int j = 0; j < sizes[l + 1]; ++j) host[i++] = 0.0f;  // bias
      }
    }
  }
  param.copy_(at::from_blob(host.data(), {per_net * count}, at::kFloat));
}

void NetStack::adam(double lr, double eps, NetStack* target, double tau, double beta1,
                    double beta2) {
  ++adam_step;
  const double bc1 = 1.0 - std::pow(beta1, static_cast<double>(adam_step));
  const double bc2 = 1.0 - std::pow(beta2, static_cast<double>(adam_step));
  if (param.is_cpu()) {
    // One fused pass over memory instead of ~18 (the optimizer is memory-bound).
    fused_adam_cpu(param.data_ptr<float>(), grad.data_ptr<float>(), adam_m.data_ptr<float>(),
                   adam_v.data_ptr<float>(), param.numel(), static_cast<float>(beta1),
                   static_cast<float>(beta2), static_cast<float>(lr / bc1),
                   static_cast<float>(1.0 / std::sqrt(bc2)), static_cast<float>(eps),
                   target != nullptr ? target->param.data_ptr<float>() : nullptr,
                   static_cast<float>(tau));
    return;
  }
  adam_m.lerp_(grad, 1.0 - beta1);
  adam_v.mul_(beta2).addcmul_(grad, grad, 1.0 - beta2);
  at::sqrt_out(scratch, adam_v);
  scratch.div_(std::sqrt(bc2)).add_(eps);
  param.addcdiv_(adam_m, scratch, -lr / bc1);
  if (target != nullptr) target->param.lerp_(param, tau);
}

void NetStack::save(rl::ByteWriter& w) const {
  w.pod<std::int64_t>(adam_step);
  write_tensor(w, param);
  write_tensor(w, adam_m);
  write_tensor(w, adam_v);
}

void NetStack::load(rl::ByteReader& r) {
  adam_step = r.pod<std::int64_t>();
  read_tensor(r, param, "network parameters");
  read_tensor(r, adam_m, "Adam first moments");
  read_tensor(r, adam_v, "Adam second moments");
}

void NetStack::assign(const NetStack& other) {
  param.copy_(other.param);
  adam_m.copy_(other.adam_m);
  adam_v.copy_(other.adam_v);
  adam_step = other.adam_step;
}

Activations::Activations(const std::vector<int>& sizes, std::int64_t rows, at::Device device,
                         bool layer_norm) {
  const auto opts = at::TensorOptions().dtype(at::kFloat).device(device);
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    h.push_back(at::zeros({rows, sizes[i]}, opts));
    d.push_back(at::zeros({rows, sizes[i]}, opts));
    const bool hidden = i > 0 && i + 1 < sizes.size();
    normalized.push_back(layer_norm && hidden ? at::zeros({rows, sizes[i]}, opts) : at::Tensor());
    rstd.push_back(layer_norm && hidden ? at::zeros({rows, 1}, opts) : at::Tensor());
  }
}

// LayerNorm of hidden layer l (Ba et al. 2016), with x the Linear output of one row (n units):
//   x^ = (x - mean(x)) * rstd,  rstd = 1 / sqrt(var(x) + eps)   (biased variance)
//   h  = relu(gain * x^ + bias)
// x^ and rstd are kept for the backward pass.
namespace {

// The layer-norm part of forward() for layer l (both paths).
void layer_norm_forward(const Layer& layer, Activations& act, int l, std::int64_t rows) {
  at::Tensor out = act.h[l + 1].narrow(0, 0, rows);
  at::Tensor x_hat = act.normalized[l + 1].narrow(0, 0, rows);
  at::addmm_out(x_hat, layer.b, act.h[l].narrow(0, 0, rows), layer.w);
  const auto [normalized, mean, rstd] =
      at::native_layer_norm(x_hat, {layer.out}, {}, {}, kLayerNormEps);
  x_hat.copy_(normalized);
  act.rstd[l + 1].narrow(0, 0, rows).copy_(rstd.view({rows, 1}));
  at::addcmul_out(out, layer.norm_bias, x_hat, layer.norm_gain);
}

using SgemmFn = void (*)(const char*, const char*, const int*, const int*, const int*, const float*,
                         const float*, const int*, const float*, const int*, const float*, float*,
                         const int*);

// The BLAS sgemm LibTorch itself calls (its libblas is loaded with it), or null.
SgemmFn blas_sgemm() {
  static const SgemmFn fn = reinterpret_cast<SgemmFn>(dlsym(RTLD_DEFAULT, "sgemm_"));
  return fn;
}

// Column-major C[m,n] = op(A) op(B) + beta C through sgemm, with the leading dimensions of
// degenerate sizes normalized as ATen's cpublas::gemm does: the very call at::addmm_out and
// at::mm_out make for these row-major operands, so the results are bit-identical to theirs.
void gemm(char ta, char tb, int m, int n, int k, const float* a, int lda, const float* b, int ldb,
          float beta, float* c, int ldc) {
  if (n == 1) ldc = m;
  if (ta != 'n') {
    if (m == 1) lda = k;
  } else if (k == 1) {
    lda = m;
  }
  if (tb != 'n') {
    if (k == 1) ldb = n;
  } else if (n == 1) {
    ldb = k;
  }
  const float alpha = 1.0f;
  blas_sgemm()(&ta, &tb, &m, &n, &k, &alpha, a, &lda, b, &ldb, &beta, c, &ldc);
}

float* rows_of(const at::Tensor& t, std::int64_t row) {
  return t.data_ptr<float>() + row * t.size(1);
}

}  // namespace

namespace {
std::atomic<bool> g_blas_path{true};
}  // namespace

void set_blas_path(bool enabled) {
  g_blas_path = enabled;
}

bool blas_path_available(const at::Tensor& t) {
  return g_blas_path && t.is_cpu() && blas_sgemm() != nullptr;
}

void gemm_rows_times_transposed(const float* d, const float* w, int rows, int k, int n, float beta,
                                float* c) {
  // Column-major: c^T[n, rows] = w[n, k] d^T[k, rows]; w row-major [n][k] is column-major w^T.
  gemm('t', 'n', n, rows, k, w, k, d, k, beta, c, n);
}

bool all_finite(const at::Tensor& t) {
  const float* x = t.data_ptr<float>();
  const std::int64_t n = t.numel();
  std::uint32_t bad = 0;
  for (std::int64_t i = 0; i < n; ++i) {
    std::uint32_t bits;
    std::memcpy(&bits, x + i, sizeof(bits));
    bad |= static_cast<std::uint32_t>((bits & 0x7f800000u) == 0x7f800000u);  // inf or NaN
  }
  return bad == 0;
}

namespace {

// Sums over a row in 8 independent float lanes (vectorizable, no dependent chain), reduced in a
// fixed pairwise order: the same result for the same row everywhere.
template <typename Term>
float lane_sum(int n, Term term) {
  float lane[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  int j = 0;
  for (; j + 8 <= n; j += 8) {
    for (int k = 0; k < 8; ++k) lane[k] += term(j + k);
  }
  for (int k = 0; j < n; ++j, ++k) lane[k] += term(j);
  return ((lane[0] + lane[1]) + (lane[2] + lane[3])) + ((lane[4] + lane[5]) + (lane[6] + lane[7]));
}

// Units [u0, u1) of z = bias (each row), then z += x W (row-major x W is column-major W^T x^T):
// the rows of the column-major W and of z (row stride layer.out) from u0 on.
void affine_units(const Layer& layer, const float* x, float* z, int rows, int u0, int u1) {
  const int units = layer.out, width = u1 - u0;
  const float* bias = layer.b.data_ptr<float>() + u0;
  for (int r = 0; r < rows; ++r) {
    std::memcpy(z + static_cast<std::size_t>(r) * units + u0, bias, sizeof(float) * width);
  }
  gemm('n', 'n', width, rows, layer.in, layer.w.data_ptr<float>() + u0, units, x, layer.in, 1.0f,
       z + u0, units);
}

}  // namespace

void forward_layer_units(const Layer& layer, bool hidden, Activations& act, int l,
                         std::int64_t rows, int u0, int u1) {
  SACNAV_DEMAND(!layer.normalized() && 0 <= u0 && u0 <= u1 && u1 <= layer.out);
  if (u0 == u1) return;
  const int units = layer.out, n = static_cast<int>(rows);
  float* z = rows_of(act.h[l + 1], 0);
  affine_units(layer, rows_of(act.h[l], 0), z, n, u0, u1);
  if (!hidden) return;
  for (int r = 0; r < n; ++r) {
    float* h = z + static_cast<std::size_t>(r) * units;
    for (int j = u0; j < u1; ++j) h[j] = h[j] < 0.0f ? 0.0f : h[j];
  }
}

void forward_blas(const std::vector<Layer>& net, Activations& act, std::int64_t rows) {
  const int layers = static_cast<int>(net.size());
  const int n = static_cast<int>(rows);
  for (int l = 0; l < layers; ++l) {
    const Layer& layer = net[l];
    const int units = layer.out;
    // z = bias + x W into the output, or for a normalized layer into the LayerNorm buffer.
    float* z = rows_of(layer.normalized() ? act.normalized[l + 1] : act.h[l + 1], 0);
    affine_units(layer, rows_of(act.h[l], 0), z, n, 0, units);
    float* out = rows_of(act.h[l + 1], 0);
    if (layer.normalized()) {
      // LayerNorm per row (see forward_aten): x^ = (z - mean) rstd in place, rstd kept, then
      // h = relu(gain x^ + bias); mean and (two-pass) variance in float lanes.
      const float* gain = layer.norm_gain.data_ptr<float>();
      const float* shift = layer.norm_bias.data_ptr<float>();
      float* rstd = act.rstd[l + 1].data_ptr<float>();
      for (int r = 0; r < n; ++r) {
        float* x = z + static_cast<std::size_t>(r) * units;
        float* h = out + static_cast<std::size_t>(r) * units;
        const float mean = lane_sum(units, [x](int j) { return x[j]; }) / static_cast<float>(units);
        const float variance = lane_sum(units,
                                        [x, mean](int j) {
                                          const float c = x[j] - mean;
                                          return c * c;
                                        }) /
                               static_cast<float>(units);
        const float inv = 1.0f / std::sqrt(variance + static_cast<float>(kLayerNormEps));
        rstd[r] = inv;
        for (int j = 0; j < units; ++j) {
          const float x_hat = (x[j] - mean) * inv;
          x[j] = x_hat;
          const float y = gain[j] * x_hat + shift[j];
          h[j] = y < 0.0f ? 0.0f : y;
        }
      }
    } else if (l + 1 < layers) {
      const std::int64_t count = rows * units;
      for (std::int64_t i = 0; i < count; ++i) out[i] = out[i] < 0.0f ? 0.0f : out[i];
    }
  }
}

namespace {

// layer_norm_backward() (the equations there) as loops over the rows: gain and bias gradients
// from the rows [w0, w1), then dx over [in0, in1) in place of dy.
void layer_norm_backward_cpu(const Layer& layer, Activations& act, int index, std::int64_t w0,
                             std::int64_t w1, std::int64_t in0, std::int64_t in1) {
  const int units = layer.out;
  float* dy = rows_of(act.d[index], 0);
  const float* x_hat = rows_of(act.normalized[index], 0);
  const float* rstd = act.rstd[index].data_ptr<float>();
  const float* gain = layer.norm_gain.data_ptr<float>();
  float* g_gain = layer.g_norm_gain.data_ptr<float>();
  float* g_bias = layer.g_norm_bias.data_ptr<float>();
  std::fill(g_gain, g_gain + units, 0.0f);
  std::fill(g_bias, g_bias + units, 0.0f);
  for (std::int64_t r = w0; r < w1; ++r) {
    const float* d = dy + r * units;
    const float* x = x_hat + r * units;
    for (int j = 0; j < units; ++j) {
      g_gain[j] += d[j] * x[j];
      g_bias[j] += d[j];
    }
  }
  for (std::int64_t r = in0; r < in1; ++r) {
    float* d = dy + r * units;
    const float* x = x_hat + r * units;
    const float mean_g =
        lane_sum(units, [d, gain](int j) { return d[j] * gain[j]; }) / static_cast<float>(units);
    const float mean_gx = lane_sum(units, [d, gain, x](int j) { return d[j] * gain[j] * x[j]; }) /
                          static_cast<float>(units);
    for (int j = 0; j < units; ++j) {
      d[j] = rstd[r] * (d[j] * gain[j] - mean_g - x[j] * mean_gx);
    }
  }
}

}  // namespace

void forward(const std::vector<Layer>& net, Activations& act, std::int64_t rows) {
  if (blas_path_available(act.h[0])) {
    forward_blas(net, act, rows);
  } else {
    forward_aten(net, act, rows);
  }
}

void forward_aten(const std::vector<Layer>& net, Activations& act, std::int64_t rows) {
  const int layers = static_cast<int>(net.size());
  for (int l = 0; l < layers; ++l) {
    at::Tensor out = act.h[l + 1].narrow(0, 0, rows);
    if (net[l].normalized()) {
      layer_norm_forward(net[l], act, l, rows);
    } else {
      at::addmm_out(out, net[l].b, act.h[l].narrow(0, 0, rows), net[l].w);
    }
    if (l + 1 < layers) out.relu_();
  }
}

namespace {

// Backward through the LayerNorm of `layer` (see forward) for the rows of `dy` (the gradient at
// its output, after the ReLU mask), in place into the gradient at the Linear output:
//   dx = rstd * (g - mean(g) - x^ mean(g x^)),  g = gain * dy        (per row, over the units)
// The gain and bias gradients sum dy x^ and dy over the rows [w0, w1) only.
void layer_norm_backward(const Layer& layer, Activations& act, int index, std::int64_t w0,
                         std::int64_t w1, std::int64_t in0, std::int64_t in1) {
  const at::Tensor x_hat_w = act.normalized[index].narrow(0, w0, w1 - w0);
  const at::Tensor dy_w = act.d[index].narrow(0, w0, w1 - w0);
  at::Tensor g_gain = layer.g_norm_gain;
  at::Tensor g_bias = layer.g_norm_bias;
  at::sum_out(g_gain, dy_w * x_hat_w, {0});
  at::sum_out(g_bias, dy_w, {0});
  at::Tensor dy = act.d[index].narrow(0, in0, in1 - in0);
  const at::Tensor x_hat = act.normalized[index].narrow(0, in0, in1 - in0);
  const at::Tensor g = dy * layer.norm_gain;
  const at::Tensor mean_g = g.mean(1, /*keepdim=*/true);
  const at::Tensor mean_gx = (g * x_hat).mean(1, /*keepdim=*/true);
  at::mul_out(dy, (g - mean_g).sub_(x_hat * mean_gx), act.rstd[index].narrow(0, in0, in1 - in0));
}

}  // namespace

void backward_blas(const std::vector<Layer>& net, Activations& act, std::int64_t w0,
                   std::int64_t w1, std::int64_t in0, std::int64_t in1) {
  const int layers = static_cast<int>(net.size());
  for (int l = layers - 1; l >= 0; --l) {
    const Layer& layer = net[l];
    const float* dz = rows_of(act.d[l + 1], 0);
    // gW = x^T dz over rows [w0, w1) (column-major: gW^T = dz^T x); gb = column sums of dz.
    gemm('n', 't', layer.out, layer.in, static_cast<int>(w1 - w0), dz + w0 * layer.out, layer.out,
         rows_of(act.h[l], w0), layer.in, 0.0f, layer.gw.data_ptr<float>(), layer.out);
    float* gb = layer.gb.data_ptr<float>();
    std::fill(gb, gb + layer.out, 0.0f);
    for (std::int64_t r = w0; r < w1; ++r) {
      const float* row = dz + r * layer.out;
      for (int j = 0; j < layer.out; ++j) gb[j] += row[j];
    }
    if (l > 0) {
      // dh = dz W^T over rows [in0, in1), then the ReLU mask of h[l].
      float* dh = rows_of(act.d[l], in0);
      gemm('t', 'n', layer.in, static_cast<int>(in1 - in0), layer.out, layer.w.data_ptr<float>(),
           layer.out, dz + in0 * layer.out, layer.out, 0.0f, dh, layer.in);
      const float* h = rows_of(act.h[l], in0);
      const std::int64_t count = (in1 - in0) * layer.in;
      for (std::int64_t i = 0; i < count; ++i) dh[i] = h[i] <= 0.0f ? 0.0f : dh[i];
      if (net[l - 1].normalized()) layer_norm_backward_cpu(net[l - 1], act, l, w0, w1, in0, in1);
    }
  }
}

void backward(const std::vector<Layer>& net, Activations& act, std::int64_t w0, std::int64_t w1,
              std::int64_t in0, std::int64_t in1) {
  if (blas_path_available(act.h[0])) {
    backward_blas(net, act, w0, w1, in0, in1);
  } else {
    backward_aten(net, act, w0, w1, in0, in1);
  }
}

void backward_aten(const std::vector<Layer>& net, Activations& act, std::int64_t w0,
                   std::int64_t w1, std::int64_t in0, std::int64_t in1) {
  const int layers = static_cast<int>(net.size());
  for (int l = layers - 1; l >= 0; --l) {
    const at::Tensor dz = act.d[l + 1];
    const at::Tensor dz_w = dz.narrow(0, w0, w1 - w0);
    at::Tensor gw = net[l].gw;
    at::Tensor gb = net[l].gb;
    at::mm_out(gw, act.h[l].narrow(0, w0, w1 - w0).t(), dz_w);
    at::sum_out(gb, dz_w, {0});
    if (l > 0) {
      at::Tensor dh = act.d[l].narrow(0, in0, in1 - in0);
      at::mm_out(dh, dz.narrow(0, in0, in1 - in0), net[l].w.t());
      at::threshold_backward_out(dh, dh, act.h[l].narrow(0, in0, in1 - in0), 0);
      if (net[l - 1].normalized()) layer_norm_backward(net[l - 1], act, l, w0, w1, in0, in1);
    }
  }
}

void append_forward_shapes(std::vector<std::array<int, 5>>& shapes, const std::vector<int>& sizes,
                           int rows) {
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l)
    shapes.push_back({rows, sizes[l], sizes[l + 1], 0, 0});
}

void append_backward_shapes(std::vector<std::array<int, 5>>& shapes, const std::vector<int>& sizes,
                            int weight_rows, int input_rows) {
  for (std::size_t l = sizes.size() - 1; l-- > 0;) {
    shapes.push_back({sizes[l], weight_rows, sizes[l + 1], 1, 0});
    if (l > 0) shapes.push_back({input_rows, sizes[l + 1], sizes[l], 0, 1});
  }
}

void copy_to_host(const at::Tensor& t, std::vector<float>& out) {
  at::Tensor c = t.to(at::kCPU).contiguous();
  out.resize(static_cast<std::size_t>(c.numel()));
  std::memcpy(out.data(), c.data_ptr<float>(), out.size() * sizeof(float));
}

void write_tensor(rl::ByteWriter& w, const at::Tensor& t) {
  std::vector<float> host;
  copy_to_host(t, host);
  w.array(host);
}

void read_tensor(rl::ByteReader& r, at::Tensor& t, const char* what) {
  std::vector<float> host;
  r.array(host, t.numel(), what);
  t.copy_(at::from_blob(host.data(), {t.numel()}, at::kFloat));
}

}  // namespace sacnav::nn
