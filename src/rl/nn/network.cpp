// Shared network building blocks of the agents: see network.hpp.
#include "rl/nn/network.hpp"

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
// p -= lr / bc1 * m / (sqrt(v) / sqrt(bc2) + eps)) and optional Polyak averaging into `target`.
// Plain loops vectorized for the running CPU (no -march flags exported).
__attribute__((target_clones("avx512f", "avx2", "default"))) void fused_adam_cpu(
    float* __restrict p, const float* __restrict g, float* __restrict m, float* __restrict v,
    std::int64_t n, float b1, float b2, float step, float inv_sqrt_bc2, float eps,
    float* __restrict target, float tau) {
  const float w1 = 1.0f - b1, w2 = 1.0f - b2;
  for (std::int64_t i = 0; i < n; ++i) {
    const float gi = g[i];
    const float mi = m[i] + w1 * (gi - m[i]);
    const float vi = b2 * v[i] + w2 * gi * gi;
    m[i] = mi;
    v[i] = vi;
    p[i] -= step * mi / (std::sqrt(vi) * inv_sqrt_bc2 + eps);
  }
  if (target != nullptr) {
    for (std::int64_t i = 0; i < n; ++i) target[i] += tau * (p[i] - target[i]);
  }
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
void forward(const std::vector<Layer>& net, Activations& act, std::int64_t rows) {
  const int layers = static_cast<int>(net.size());
  for (int l = 0; l < layers; ++l) {
    at::Tensor out = act.h[l + 1].narrow(0, 0, rows);
    if (net[l].normalized()) {
      at::Tensor x_hat = act.normalized[l + 1].narrow(0, 0, rows);
      at::addmm_out(x_hat, net[l].b, act.h[l].narrow(0, 0, rows), net[l].w);
      const auto [normalized, mean, rstd] =
          at::native_layer_norm(x_hat, {net[l].out}, {}, {}, kLayerNormEps);
      x_hat.copy_(normalized);
      act.rstd[l + 1].narrow(0, 0, rows).copy_(rstd.view({rows, 1}));
      at::addcmul_out(out, net[l].norm_bias, x_hat, net[l].norm_gain);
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

/// Backward from the gradient already in act.d[L] (rows [in0, in1)): weight gradients from rows
/// [w0, w1) only (a subset of [in0, in1)); input gradients of hidden layers over [in0, in1). The
/// first layer's input gradient is not computed here.
void backward(const std::vector<Layer>& net, Activations& act, std::int64_t w0, std::int64_t w1,
              std::int64_t in0, std::int64_t in1) {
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
