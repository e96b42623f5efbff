#pragma once
// Building blocks shared by the agents (internal to sacnav::rl, not installed): fully connected
// ReLU layers as views into one flat parameter buffer per network stack, a forward pass and a
// hand-written backward over preallocated activations, fused Adam with optional Polyak averaging,
// tensor (de)serialization and the matrix-product shapes of a pass (for the benchmark's FLOPs).
#include <ATen/ATen.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "rl/binary_io.hpp"
#include "sacnav/core/rng.hpp"

namespace sacnav::nn {

/// "cpu" or "cuda"; throws InputError for anything else or a missing GPU.
at::Device parse_device(const std::string& device);

/// Layer sizes {in, hidden..., out}.
std::vector<int> layer_sizes(int in, const std::vector<int>& hidden, int out);

/// One fully connected layer as views into a network's flat parameter and gradient buffers.
/// Weights are stored [in][out] so the forward pass is addmm(bias, x, W). A hidden layer of a
/// layer-norm stack also has a LayerNorm gain and bias over its `out` units (Linear -> LayerNorm
/// -> ReLU), stored after its bias; the other layers leave them undefined.
struct Layer {
  int in{0}, out{0};
  at::Tensor w, b, gw, gb;
  at::Tensor norm_gain, norm_bias, g_norm_gain, g_norm_bias;
  bool normalized() const { return norm_gain.defined(); }
};

/// LayerNorm epsilon (PyTorch's default).
constexpr double kLayerNormEps = 1e-5;

/// A stack of K networks of equal shape whose parameters share one flat buffer (one Adam call,
/// one Polyak call). K = 1 for an actor, 2 for twin critics. With `layer_norm`, every hidden layer
/// is followed by a LayerNorm with learnable gain and bias (DroQ / SimBa critics).
struct NetStack {
  std::vector<int> sizes;
  int count{1};
  bool layer_norm{false};
  std::int64_t per_net{0};
  at::Tensor param, grad, adam_m, adam_v, scratch;
  std::int64_t adam_step{0};
  std::vector<std::vector<Layer>> nets;

  NetStack(std::vector<int> layer_sizes, int stack, at::Device device, bool layer_norm = false);
  int layers() const { return static_cast<int>(sizes.size()) - 1; }

  /// PyTorch's default nn.Linear init, U(-1/sqrt(in), 1/sqrt(in)) for weights and biases, from rng;
  /// LayerNorm gains 1 and biases 0 (no draws, so the Linear weights are those of a plain stack).
  void initialize(Rng& rng);

  /// Adam (Kingma & Ba; PyTorch's formulation) on the flat buffer; if `target` is given, the
  /// Polyak update target += tau (param - target) follows in the same pass.
  void adam(double lr, double eps, NetStack* target = nullptr, double tau = 0.0, double beta1 = 0.9,
            double beta2 = 0.999);

  /// Parameters, Adam moments and step counter (a target stack: save only `param`).
  void save(rl::ByteWriter& w) const;
  /// Reads what save() wrote into this stack (same shape); throws InputError on short data.
  void load(rl::ByteReader& r);
  /// Copies parameters, moments and step counter from a stack of the same shape.
  void assign(const NetStack& other);
};

/// Activations of one network for a fixed number of rows: h[0] input, h[l+1] output of layer l
/// (after ReLU for hidden layers); d[l] the gradient with respect to h[l] (l >= 1). With
/// `layer_norm`, normalized[l+1] holds the LayerNorm's normalized input (x - mean) * rstd of
/// hidden layer l and rstd[l+1] its per-row 1 / sqrt(var + eps) ([rows, 1]).
struct Activations {
  std::vector<at::Tensor> h, d, normalized, rstd;
  Activations() = default;
  Activations(const std::vector<int>& sizes, std::int64_t rows, at::Device device,
              bool layer_norm = false);
};

/// h[L] = net(h[0]) over the first `rows` rows (ReLU between layers, linear output; LayerNorm
/// before the ReLU of normalized layers).
void forward(const std::vector<Layer>& net, Activations& act, std::int64_t rows);

/// CPU (BLAS path) only, layers without LayerNorm: layer l of forward() for its output units
/// [u0, u1) alone (ReLU if `hidden`), so that two threads can share one layer's product, each
/// streaming half of its weights. A unit's value may differ from forward()'s in the last bit (the
/// product's kernel depends on its width), never between calls.
void forward_layer_units(const Layer& layer, bool hidden, Activations& act, int l,
                         std::int64_t rows, int u0, int u1);

/// Backward from the gradient already in act.d[L] (rows [in0, in1)): weight gradients from rows
/// [w0, w1) only (a subset of [in0, in1)); input gradients of hidden layers over [in0, in1). The
/// first layer's input gradient is not computed here.
void backward(const std::vector<Layer>& net, Activations& act, std::int64_t w0, std::int64_t w1,
              std::int64_t in0, std::int64_t in1);

/// The two implementations forward() and backward() choose between. On the CPU the BLAS path
/// calls LibTorch's own sgemm on the buffers directly (the same calls at::addmm_out / at::mm_out
/// make, so the same products) with the bias rows, ReLU masks and bias-gradient sums as plain
/// loops: no operator dispatch, tensor views or allocation per layer (the bias-gradient sums add
/// the rows in order, so they can differ from at::sum's in the last bit). The ATen path runs
/// anywhere (CUDA).
bool blas_path_available(const at::Tensor& t);
/// Tests only: false makes every CPU pass take the ATen path (default true).
void set_blas_path(bool enabled);
/// BLAS path: c[rows][n] = d[rows][k] w[n][k]^T + beta c (row-major float buffers).
void gemm_rows_times_transposed(const float* d, const float* w, int rows, int k, int n, float beta,
                                float* c);
/// True if every element of a float CPU tensor is finite.
bool all_finite(const at::Tensor& t);
void forward_blas(const std::vector<Layer>& net, Activations& act, std::int64_t rows);
void forward_aten(const std::vector<Layer>& net, Activations& act, std::int64_t rows);
void backward_blas(const std::vector<Layer>& net, Activations& act, std::int64_t w0,
                   std::int64_t w1, std::int64_t in0, std::int64_t in1);
void backward_aten(const std::vector<Layer>& net, Activations& act, std::int64_t w0,
                   std::int64_t w1, std::int64_t in0, std::int64_t in1);

/// Matrix products {m, k, n, transpose_a, transpose_b} of a forward over `rows` rows.
void append_forward_shapes(std::vector<std::array<int, 5>>& shapes, const std::vector<int>& sizes,
                           int rows);
/// Matrix products of backward(): weight gradients over `weight_rows`, input gradients over
/// `input_rows`.
void append_backward_shapes(std::vector<std::array<int, 5>>& shapes, const std::vector<int>& sizes,
                            int weight_rows, int input_rows);

void copy_to_host(const at::Tensor& t, std::vector<float>& out);
void write_tensor(rl::ByteWriter& w, const at::Tensor& t);
void read_tensor(rl::ByteReader& r, at::Tensor& t, const char* what);

}  // namespace sacnav::nn
