// SAC on ATen tensors with a hand-written backward (no autograd graph), on the building blocks of
// src/rl/nn. See sac_agent.hpp for the update's structure; docs/BENCHMARKS.md for why it is built
// this way.
#include "sacnav/rl/agents/sac_agent.hpp"

#include <ATen/ATen.h>
#include <ATen/Parallel.h>
#include <c10/core/InferenceMode.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <ctime>
#include <memory>
#include <sstream>

#include "rl/agents/sac_agent_testing.hpp"
#include "rl/binary_io.hpp"
#include "rl/nn/head_math.hpp"
#include "rl/nn/network.hpp"
#include "rl/nn/pair_runner.hpp"

namespace sacnav {

namespace {

using nn::Activations;
using nn::append_backward_shapes;
using nn::append_forward_shapes;
using nn::backward;
using nn::copy_to_host;
using nn::forward;
using nn::Layer;
using nn::layer_sizes;
using nn::NetStack;
using nn::parse_device;
using nn::read_tensor;
using nn::write_tensor;

constexpr double kTwoPiConst = 2.0 * 3.14159265358979323846;
// act_batch shares its forward between the two-thread update's threads from kActSplitRows rows
// on (fewer: the fork/join costs more than half a small forward saves). Small layers: the rows
// split, while half the rows times the largest layer stays within kActSplitWork multiply-adds.
// Nets with a layer of kActUnitSplitLayer multiply-adds or more (and larger products): each hidden
// layer's output units split, one fork/join per layer, so that each thread streams half of the
// weights; with the rows split each thread streamed all of them (OpenBLAS packs products of this
// size), and 16 rows at 3x512 were slower split than on one thread. Measured (docs/BENCHMARKS.md):
// 16 rows at 2x256 2.1x faster with the rows split (the units split 1.1x slower than that), at
// 3x512 1.6-1.9x faster with the units split.
constexpr int kActSplitRows = 4;
constexpr std::int64_t kActSplitWork = std::int64_t{1} << 20;
constexpr std::int64_t kActUnitSplitLayer = std::int64_t{1} << 18;
constexpr char kAgentMagic[8] = {'S', 'A', 'C', 'N', 'A', 'G', 'T', '1'};
// The same layout with sac.critic_layer_norm (critic tensors hold the LayerNorm gains and biases).
constexpr char kAgentMagicNorm[8] = {'S', 'A', 'C', 'N', 'A', 'G', 'L', '1'};

}  // namespace

struct SacAgent::Impl {
  int obs_dim, action_dim, batch;
  SacConfig config;
  at::Device device;
  bool on_cpu;
  NetStack actor, critic, target;
  // Rows: actor [next_obs; obs] (2B), critics [(obs, a); (obs, a_pi)] (2B), targets B or 2B.
  // With a separate actor batch, the obs of rows [B, 2B) (actor and a_pi critic rows) come from it.
  Activations actor_act, critic_act[2], target_act[2], act1;
  // act_batch: activations for act_rows observations (grown on demand) and its policy noise;
  // with the two-thread update the second half of the rows goes through act_many_second.
  Activations act_many, act_many_second;
  std::int64_t act_rows{0};
  // act_batch splits `rows` over the two threads while rows / 2 <= act_split_half: the most rows
  // whose product with the actor's largest layer stays within kActSplitWork multiply-adds (0 for
  // a net with a layer of kActUnitSplitLayer multiply-adds: its units split instead).
  std::int64_t act_split_half{0};
  std::vector<float> act_noise;
  std::int64_t target_rows;
  at::Tensor host_actor_in, host_critic_in, host_target_in, host_reward, host_terminal, host_weight,
      host_actor_weight, host_eps, host_act_eps;
  at::Tensor reward, terminal, weight, actor_weight, eps, act_eps;
  at::Tensor action_grad;  // dL/da for the actor rows, [B, A]
  // The fused CPU update's per-row values: actions, standard deviations, log-probabilities of
  // the 2B actor rows, and the targets y.
  std::vector<float> head_action, head_std, head_term, head_log_prob, head_target;
  // Two-thread update (nn::pair_threads()): the worker, made at the first such update, and the
  // second critic's dL_pi/da (summed after the join, so the two critics never write one buffer).
  std::unique_ptr<nn::PairRunner> pair_runner;
  std::vector<float> action_grad_second;
  double log_alpha;
  double alpha_m{0.0}, alpha_v{0.0};
  std::int64_t alpha_step{0};
  double target_entropy;
  std::int64_t updates{0};
  PerSampleTerms terms;
  // Per-phase wall time of the updates (SacAgentTesting::phase_seconds), when switched on.
  bool time_phases{false};
  std::array<double, SacAgentTesting::kPhases> phase_seconds{};
  std::chrono::steady_clock::time_point phase_start;
  void phase_begin() {
    if (time_phases) phase_start = std::chrono::steady_clock::now();
  }
  void phase_end(int phase) {
    if (!time_phases) return;
    const auto now = std::chrono::steady_clock::now();
    phase_seconds[static_cast<std::size_t>(phase)] +=
        std::chrono::duration<double>(now - phase_start).count();
    phase_start = now;
  }

  Impl(int od, int ad, const SacConfig& c, Rng& rng, const std::string& dev)
      : obs_dim(od),
        action_dim(ad),
        batch(c.batch_size),
        config(c),
        device(parse_device(dev)),
        on_cpu(device.is_cpu()),
        actor(layer_sizes(od, c.hidden, 2 * ad), 1, device),
        critic(layer_sizes(od + ad, c.hidden, 1), 2, device, c.critic_layer_norm),
        target(layer_sizes(od + ad, c.hidden, 1), 2, device, c.critic_layer_norm) {
    const std::int64_t b = batch;
    target_rows = c.target_q_on_batch ? 2 * b : b;
    actor_act = Activations(actor.sizes, 2 * b, device);
    act1 = Activations(actor.sizes, 1, device);
    std::int64_t largest = 0;
    for (std::size_t l = 0; l + 1 < actor.sizes.size(); ++l) {
      largest = std::max<std::int64_t>(largest, std::int64_t{actor.sizes[l]} * actor.sizes[l + 1]);
    }
    act_split_half = largest >= kActUnitSplitLayer ? 0 : kActSplitWork / largest;
    for (int k = 0; k < 2; ++k) {
      critic_act[k] = Activations(critic.sizes, 2 * b, device, c.critic_layer_norm);
      target_act[k] = Activations(target.sizes, target_rows, device, c.critic_layer_norm);
    }
    const auto host = at::TensorOptions().dtype(at::kFloat);
    // On the CPU the batch is staged straight into the networks' inputs; the twin critics (and
    // the twin targets) read one shared input tensor.
    host_actor_in = on_cpu ? actor_act.h[0] : at::zeros({2 * b, od}, host);
    host_critic_in = on_cpu ? critic_act[0].h[0] : at::zeros({2 * b, od + ad}, host);
    host_target_in = on_cpu ? target_act[0].h[0] : at::zeros({target_rows, od + ad}, host);
    critic_act[1].h[0] = critic_act[0].h[0];
    target_act[1].h[0] = target_act[0].h[0];
    host_reward = at::zeros({b}, host);
    host_terminal = at::zeros({b}, host);
    host_weight = at::zeros({b}, host);
    host_actor_weight = at::zeros({b}, host);
    host_eps = at::zeros({2 * b, ad}, host);
    host_act_eps = at::zeros({1, ad}, host);
    auto on_device = [&](const at::Tensor& t) { return on_cpu ? t : t.to(device); };
    reward = on_device(host_reward);
    terminal = on_device(host_terminal);
    weight = on_device(host_weight);
    actor_weight = on_device(host_actor_weight);
    eps = on_device(host_eps);
    act_eps = on_device(host_act_eps);
    action_grad = at::zeros({b, ad}, at::TensorOptions().dtype(at::kFloat).device(device));
    actor.initialize(rng);
    critic.initialize(rng);
    target.param.copy_(critic.param);
    log_alpha = std::log(c.initial_alpha);
    target_entropy = c.target_entropy_per_action * ad;
    for (auto* v : {&terms.td_q1, &terms.td_q2, &terms.target, &terms.td_target, &terms.actor_term,
                    &terms.log_prob}) {
      v->assign(static_cast<std::size_t>(b), 0.0f);
    }
    head_action.assign(static_cast<std::size_t>(2 * b * ad), 0.0f);
    head_std.assign(head_action.size(), 0.0f);
    head_term.assign(head_action.size(), 0.0f);
    head_log_prob.assign(static_cast<std::size_t>(2 * b), 0.0f);
    head_target.assign(static_cast<std::size_t>(b), 0.0f);
    action_grad_second.assign(static_cast<std::size_t>(b * ad), 0.0f);
  }

  nn::PairRunner* pair() { return nn::update_pair(pair_runner); }

  // Copies the host staging tensor into the device input (no-op on CPU, where they are the same).
  void upload(const at::Tensor& host, at::Tensor& dev) {
    if (!on_cpu) dev.copy_(host, /*non_blocking=*/false);
  }

  // `ab`: the batch of the actor and temperature losses (rows [B, 2B)); `bt` itself if none.
  void stage_batch(const Batch& bt, const Batch& ab) {
    const int B = batch, O = obs_dim, A = action_dim;
    float* actor_in = host_actor_in.data_ptr<float>();
    float* critic_in = host_critic_in.data_ptr<float>();
    float* target_in = host_target_in.data_ptr<float>();
    const std::size_t obs_bytes = sizeof(float) * O;
    for (int i = 0; i < B; ++i) {
      const float* o = bt.obs.data() + static_cast<std::size_t>(i) * O;
      const float* no = bt.next_obs.data() + static_cast<std::size_t>(i) * O;
      const float* a = bt.action.data() + static_cast<std::size_t>(i) * A;
      const float* o_pi = ab.obs.data() + static_cast<std::size_t>(i) * O;
      std::memcpy(actor_in + static_cast<std::size_t>(i) * O, no, obs_bytes);
      std::memcpy(actor_in + static_cast<std::size_t>(B + i) * O, o_pi, obs_bytes);
      std::memcpy(critic_in + static_cast<std::size_t>(i) * (O + A), o, obs_bytes);
      std::memcpy(critic_in + static_cast<std::size_t>(i) * (O + A) + O, a, sizeof(float) * A);
      std::memcpy(critic_in + static_cast<std::size_t>(B + i) * (O + A), o_pi, obs_bytes);
      std::memcpy(target_in + static_cast<std::size_t>(i) * (O + A), no, obs_bytes);
      if (target_rows > B) {
        std::memcpy(target_in + static_cast<std::size_t>(B + i) * (O + A), o, obs_bytes);
        std::memcpy(target_in + static_cast<std::size_t>(B + i) * (O + A) + O, a,
                    sizeof(float) * A);
      }
    }
    std::memcpy(host_reward.data_ptr<float>(), bt.reward.data(), sizeof(float) * B);
    std::memcpy(host_terminal.data_ptr<float>(), bt.terminal.data(), sizeof(float) * B);
    std::memcpy(host_weight.data_ptr<float>(), bt.weight.data(), sizeof(float) * B);
    std::memcpy(host_actor_weight.data_ptr<float>(), ab.weight.data(), sizeof(float) * B);
    if (!on_cpu) {
      actor_act.h[0].copy_(host_actor_in);
      critic_act[0].h[0].copy_(host_critic_in);
      target_act[0].h[0].copy_(host_target_in);
      upload(host_reward, reward);
      upload(host_terminal, terminal);
      upload(host_weight, weight);
      upload(host_actor_weight, actor_weight);
    }
  }

  UpdateStats update(const Batch& bt, const Batch& ab, Rng& rng, bool step = true) {
    SACNAV_DEMAND(bt.size == batch && bt.obs_dim == obs_dim && bt.action_dim == action_dim);
    SACNAV_DEMAND(ab.size == batch && ab.obs_dim == obs_dim && ab.action_dim == action_dim);
    if (nn::blas_path_available(actor.param)) return update_fused(bt, ab, rng, step);
    return update_aten(bt, ab, rng, step);
  }

  // Checks, steps (critics, actor, temperature, Polyak targets) and the update counter: shared by
  // both updates. s = {critic loss, actor loss, alpha signal, mean log pi, mean Q, gradient check}.
  UpdateStats finish(const double* s, double alpha, bool step) {
    for (int i = 0; i < 6; ++i) {
      if (!std::isfinite(s[i])) {
        throw NumericalError("SAC update " + std::to_string(updates + 1) +
                             ": non-finite loss or gradient (critic loss " + std::to_string(s[0]) +
                             ", actor loss " + std::to_string(s[1]) + ")");
      }
    }
    UpdateStats stats;
    stats.critic_loss = s[0];
    stats.actor_loss = s[1];
    stats.alpha_loss = -log_alpha * s[2];
    stats.alpha = alpha;
    stats.entropy = -s[3];
    stats.q_mean = s[4];
    phase_end(6);
    if (!step) return stats;
    nn::run_both(
        on_cpu ? pair() : nullptr,
        [&] { critic.adam(config.critic_lr, config.adam_eps, &target, config.tau); },
        [&] { actor.adam(config.actor_lr, config.adam_eps); });
    if (config.auto_alpha) {
      const double g = -s[2];
      ++alpha_step;
      alpha_m = 0.9 * alpha_m + 0.1 * g;
      alpha_v = 0.999 * alpha_v + 0.001 * g * g;
      const double bc1 = 1.0 - std::pow(0.9, static_cast<double>(alpha_step));
      const double bc2 = 1.0 - std::pow(0.999, static_cast<double>(alpha_step));
      log_alpha -= config.alpha_lr / bc1 * alpha_m / (std::sqrt(alpha_v / bc2) + config.adam_eps);
    }
    ++updates;
    phase_end(7);
    return stats;
  }

  // The update on the CPU with the element-wise work as loops over the rows (no operator
  // dispatch, no temporaries); the matrix products through nn's BLAS path. Same equations as
  // update_aten(), in float as there; sums of the reported losses in double.
  //   actor head, rows r of [s'; s~]:  sigma = exp(clamp(l, lo, hi)), u = mu + sigma eps,
  //     a = tanh(u), log pi = sum_j (-eps_j^2 / 2 - log sigma_j - log(1 - a_j^2)) - A log(2 pi) / 2
  //     with log(1 - tanh(u)^2) = 2 (log 2 - u - softplus(-2u))
  //   y = r + gamma (1 - d) (min_k Q'_k(s', a') - alpha log pi(a' | s'))
  //   L_Q = mean_b w_b (delta_1^2 + delta_2^2) / 2,  delta_k = Q_k(s, a) - y
  //   L_pi = mean_b w~_b (alpha log pi(a_pi | s~) - min_k Q_k(s~, a_pi))
  //   dL_Q / dQ_k = w_b delta_k / B;  dL_pi / dQ_k = -w~_b / B on the smaller critic, 0 on the
  //   other dL_pi / du = g_a (1 - a^2) + 2 c a,  dL_pi / dl = (dL_pi / du sigma eps - c) [lo <= l
  //   <= hi]
  //     with g_a = dL_pi / da through the critics and c = w~_b alpha / B
  UpdateStats update_fused(const Batch& bt, const Batch& ab, Rng& rng, bool step) {
    const int B = batch, A = action_dim, O = obs_dim, T = static_cast<int>(target_rows);
    const int in = O + A;
    const double alpha_used = std::exp(log_alpha);
    const float alpha = static_cast<float>(alpha_used);
    const float lo = static_cast<float>(config.log_std_min);
    const float hi = static_cast<float>(config.log_std_max);
    const float gamma = static_cast<float>(config.gamma);
    const float log_norm = static_cast<float>(0.5 * std::log(kTwoPiConst) * A);
    const float inv_b = static_cast<float>(1.0 / B);

    // Inputs and policy noise.
    phase_begin();
    stage_batch(bt, ab);
    float* e = host_eps.data_ptr<float>();
    for (std::int64_t i = 0; i < 2 * static_cast<std::int64_t>(B) * A; ++i) {
      e[i] = static_cast<float>(rng.normal());
    }
    phase_end(0);

    // Actor forward over [s'; s~] and the head; a' goes into the target input, a_pi into the
    // critic input (rows [B, 2B)). On one thread also with the two-thread update: sgemm over half
    // the rows does not give the bits of the same rows in one call.
    forward(actor.nets[0], actor_act, 2 * B);
    const float* out = actor_act.h.back().data_ptr<float>();
    float* target_in = target_act[0].h[0].data_ptr<float>();
    float* critic_in = critic_act[0].h[0].data_ptr<float>();
    // The head over all 2B x A values (nn::squashed_gaussian_head, vectorized), then the
    // per-row sums in the order of j.
    float* action = head_action.data();
    float* terms_out = head_term.data();
    nn::squashed_gaussian_head(2 * B, A, out, e, lo, hi, action, head_std.data(), terms_out);
    for (int r = 0; r < 2 * B; ++r) {
      float* dst = r < B ? target_in + static_cast<std::size_t>(r) * in + O
                         : critic_in + static_cast<std::size_t>(r) * in + O;
      float log_prob = 0.0f;
      for (int j = 0; j < A; ++j) {
        const std::size_t k = static_cast<std::size_t>(r) * A + j;
        log_prob += terms_out[k];
        dst[j] = action[k];
      }
      head_log_prob[static_cast<std::size_t>(r)] = log_prob - log_norm;
    }
    phase_end(1);

    // Targets y from both target critics at (s', a'); the twin passes on two threads with the
    // two-thread update (as the critics' below).
    nn::PairRunner* const p = pair();
    nn::run_both(
        p, [&] { forward(target.nets[0], target_act[0], T); },
        [&] { forward(target.nets[1], target_act[1], T); });
    const float* qt0 = target_act[0].h.back().data_ptr<float>();
    const float* qt1 = target_act[1].h.back().data_ptr<float>();
    const float* reward_in = host_reward.data_ptr<float>();
    const float* terminal_in = host_terminal.data_ptr<float>();
    for (int i = 0; i < B; ++i) {
      head_target[i] = reward_in[i] + gamma * (1.0f - terminal_in[i]) *
                                          (std::min(qt0[i], qt1[i]) - alpha * head_log_prob[i]);
    }
    phase_end(2);

    // Critics over [(s, a); (s~, a_pi)]; losses, per-sample terms and the upstream gradients.
    nn::run_both(
        p, [&] { forward(critic.nets[0], critic_act[0], 2 * B); },
        [&] { forward(critic.nets[1], critic_act[1], 2 * B); });
    const float* q0 = critic_act[0].h.back().data_ptr<float>();
    const float* q1 = critic_act[1].h.back().data_ptr<float>();
    float* d0 = critic_act[0].d.back().data_ptr<float>();
    float* d1 = critic_act[1].d.back().data_ptr<float>();
    const float* w = host_weight.data_ptr<float>();
    const float* w_actor = host_actor_weight.data_ptr<float>();
    double critic_loss = 0.0, actor_loss = 0.0, alpha_signal = 0.0, log_prob_sum = 0.0, q_sum = 0.0;
    for (int i = 0; i < B; ++i) {
      const float y = head_target[i];
      const float td0 = q0[i] - y, td1 = q1[i] - y;
      critic_loss += static_cast<double>(w[i]) * (td0 * td0 + td1 * td1);
      q_sum += std::min(q0[i], q1[i]);
      d0[i] = w[i] * td0 * inv_b;
      d1[i] = w[i] * td1 * inv_b;
      const float qp0 = q0[B + i], qp1 = q1[B + i];
      const float log_prob = head_log_prob[static_cast<std::size_t>(B + i)];
      const float aw = config.actor_uses_weights ? w_actor[i] : 1.0f;
      const float actor_term = alpha * log_prob - std::min(qp0, qp1);
      actor_loss += static_cast<double>(aw) * actor_term;
      alpha_signal += static_cast<double>(aw) * (log_prob + target_entropy);
      log_prob_sum += log_prob;
      d0[B + i] = qp0 <= qp1 ? -aw * inv_b : 0.0f;
      d1[B + i] = qp0 <= qp1 ? 0.0f : -aw * inv_b;
      terms.td_q1[i] = td0;
      terms.td_q2[i] = td1;
      terms.target[i] = y;
      terms.td_target[i] = T > B ? std::min(qt0[B + i], qt1[B + i]) - y : 0.0f;
      terms.actor_term[i] = actor_term;
      terms.log_prob[i] = log_prob;
    }
    phase_end(3);

    // Critic backward (weight gradients from the critic rows), dL_pi/da = sum_k dz_k W_k,a^T.
    const int hidden = critic.sizes[1];
    float* action_grad_out = action_grad.data_ptr<float>();
    auto critic_backward = [&](int k, float beta, float* grad_out) {
      backward(critic.nets[k], critic_act[k], 0, B, 0, 2 * B);
      nn::gemm_rows_times_transposed(
          critic_act[k].d[1].data_ptr<float>() + static_cast<std::size_t>(B) * hidden,
          critic.nets[k][0].w.data_ptr<float>() + static_cast<std::size_t>(O) * hidden, B, hidden,
          A, beta, grad_out);
    };
    if (p != nullptr) {
      // The second critic's product into its own buffer, added after the join: sgemm with
      // beta = 1 forms c + (sum of products) with the sum in registers, the same float addition.
      float* second = action_grad_second.data();
      p->run([&] { critic_backward(0, 0.0f, action_grad_out); },
             [&] { critic_backward(1, 0.0f, second); });
      for (int i = 0; i < B * A; ++i) action_grad_out[i] += second[i];
    } else {
      critic_backward(0, 0.0f, action_grad_out);
      critic_backward(1, 1.0f, action_grad_out);
    }
    phase_end(4);

    // Actor head gradients (rows [B, 2B)) and actor backward.
    float* d_out = actor_act.d.back().data_ptr<float>();
    for (int i = 0; i < B; ++i) {
      const int r = B + i;
      const float coef = (config.actor_uses_weights ? w_actor[i] : 1.0f) * alpha * inv_b;
      const float* o = out + static_cast<std::size_t>(r) * 2 * A;
      float* d = d_out + static_cast<std::size_t>(r) * 2 * A;
      for (int j = 0; j < A; ++j) {
        const std::size_t k = static_cast<std::size_t>(r) * A + j;
        const float a = head_action[k];
        const float grad_u =
            action_grad_out[static_cast<std::size_t>(i) * A + j] * (1.0f - a * a) + coef * 2.0f * a;
        const bool inside = o[A + j] >= lo && o[A + j] <= hi;
        d[j] = grad_u;
        d[A + j] = inside ? grad_u * head_std[k] * e[k] - coef : 0.0f;
      }
    }
    backward(actor.nets[0], actor_act, B, 2 * B, B, 2 * B);
    phase_end(5);

    // Scalars; refuse to step on non-finite losses or gradients.
    const bool finite_gradients = nn::all_finite(critic.grad) && nn::all_finite(actor.grad);
    const double s[6] = {
        0.5 * critic_loss / B, actor_loss / B, alpha_signal / B,
        log_prob_sum / B,      q_sum / B,      finite_gradients ? 0.0 : std::nan("")};
    const UpdateStats stats = finish(s, alpha_used, step);
    phase_end(8);
    return stats;
  }

  UpdateStats update_aten(const Batch& bt, const Batch& ab, Rng& rng, bool step) {
    const std::int64_t B = batch, A = action_dim, O = obs_dim;
    const double alpha = std::exp(log_alpha);
    const double lo = config.log_std_min, hi = config.log_std_max;

    // Inputs and policy noise.
    phase_begin();
    stage_batch(bt, ab);
    float* e = host_eps.data_ptr<float>();
    for (std::int64_t i = 0; i < 2 * B * A; ++i) e[i] = static_cast<float>(rng.normal());
    upload(host_eps, eps);
    phase_end(0);

    // One actor forward over [next_obs; obs]; tanh-Gaussian sample and log-probability.
    forward(actor.nets[0], actor_act, 2 * B);
    const at::Tensor out = actor_act.h.back();
    const at::Tensor mean = out.narrow(1, 0, A);
    const at::Tensor log_std_raw = out.narrow(1, A, A);
    const at::Tensor log_std = log_std_raw.clamp(lo, hi);
    const at::Tensor std_dev = log_std.exp();
    const at::Tensor u = at::addcmul(mean, std_dev, eps);
    const at::Tensor a = u.tanh();
    // log(1 - tanh(u)^2) = 2 (log 2 - u - softplus(-2u)), stable for large |u|.
    const at::Tensor log1m_a2 = (std::log(2.0) - u - at::softplus(-2.0 * u)).mul_(2.0);
    const at::Tensor log_prob = (eps.square().mul_(-0.5) - log_std - log1m_a2)
                                    .sum(1)
                                    .sub_(0.5 * std::log(kTwoPiConst) * static_cast<double>(A));
    const at::Tensor log_prob_next = log_prob.narrow(0, 0, B);
    const at::Tensor log_prob_pi = log_prob.narrow(0, B, B);
    const at::Tensor a_next = a.narrow(0, 0, B);
    const at::Tensor a_pi = a.narrow(0, B, B);
    phase_end(1);

    // Targets: min of the target critics at (s', a') minus the entropy term.
    target_act[0].h[0].narrow(0, 0, B).narrow(1, O, A).copy_(a_next);
    forward(target.nets[0], target_act[0], target_rows);
    forward(target.nets[1], target_act[1], target_rows);
    const at::Tensor qt0 = target_act[0].h.back().view({target_rows});
    const at::Tensor qt1 = target_act[1].h.back().view({target_rows});
    const at::Tensor min_qt_next = at::minimum(qt0.narrow(0, 0, B), qt1.narrow(0, 0, B));
    const at::Tensor y =
        reward + config.gamma * (1.0 - terminal) * (min_qt_next - alpha * log_prob_next);
    phase_end(2);

    // Critics over [(s, a); (s, a_pi)].
    critic_act[0].h[0].narrow(0, B, B).narrow(1, O, A).copy_(a_pi);
    forward(critic.nets[0], critic_act[0], 2 * B);
    forward(critic.nets[1], critic_act[1], 2 * B);
    const at::Tensor q0 = critic_act[0].h.back().view({2 * B});
    const at::Tensor q1 = critic_act[1].h.back().view({2 * B});
    const at::Tensor td0 = q0.narrow(0, 0, B) - y;
    const at::Tensor td1 = q1.narrow(0, 0, B) - y;
    const at::Tensor critic_loss = (weight * (td0.square() + td1.square())).mean().mul_(0.5);

    const at::Tensor qpi0 = q0.narrow(0, B, B);
    const at::Tensor qpi1 = q1.narrow(0, B, B);
    const at::Tensor first_is_min = (qpi0 <= qpi1).to(at::kFloat);
    const at::Tensor min_qpi = at::minimum(qpi0, qpi1);
    const at::Tensor actor_term = alpha * log_prob_pi - min_qpi;
    const at::Tensor actor_w = config.actor_uses_weights ? actor_weight : at::ones_like(weight);
    const at::Tensor actor_loss = (actor_w * actor_term).mean();

    // Upstream gradients: critic-loss rows [0, B), actor-loss rows [B, 2B).
    const double inv_b = 1.0 / static_cast<double>(B);
    critic_act[0].d.back().view({2 * B}).narrow(0, 0, B).copy_(weight * td0 * inv_b);
    critic_act[1].d.back().view({2 * B}).narrow(0, 0, B).copy_(weight * td1 * inv_b);
    critic_act[0].d.back().view({2 * B}).narrow(0, B, B).copy_(actor_w * first_is_min * (-inv_b));
    critic_act[1].d.back().view({2 * B}).narrow(0, B, B).copy_(actor_w * (1.0 - first_is_min) *
                                                               (-inv_b));
    phase_end(3);

    // Critic backward: weight gradients from the critic loss only; dL_actor/da from rows [B, 2B).
    for (int k = 0; k < 2; ++k) {
      backward(critic.nets[k], critic_act[k], 0, B, 0, 2 * B);
      const at::Tensor w_action = critic.nets[k][0].w.narrow(0, O, A);
      const at::Tensor dz = critic_act[k].d[1].narrow(0, B, B);
      if (k == 0) {
        at::mm_out(action_grad, dz, w_action.t());
      } else {
        action_grad.addmm_(dz, w_action.t());
      }
    }

    phase_end(4);

    // Actor head gradients (rows [B, 2B)) and actor backward.
    const at::Tensor a_b = a_pi;
    const at::Tensor eps_b = eps.narrow(0, B, B);
    const at::Tensor std_b = std_dev.narrow(0, B, B);
    const at::Tensor raw_b = log_std_raw.narrow(0, B, B);
    const at::Tensor coef = (actor_w * (alpha * inv_b)).unsqueeze(1);
    const at::Tensor grad_u = action_grad * (1.0 - a_b.square()) + coef * 2.0 * a_b;
    const at::Tensor inside = ((raw_b >= lo) & (raw_b <= hi)).to(at::kFloat);
    at::Tensor d_out = actor_act.d.back().narrow(0, B, B);
    d_out.narrow(1, 0, A).copy_(grad_u);
    d_out.narrow(1, A, A).copy_((grad_u * std_b * eps_b - coef) * inside);
    backward(actor.nets[0], actor_act, B, 2 * B, B, 2 * B);
    phase_end(5);

    // Scalars; refuse to step on non-finite losses or gradients.
    const at::Tensor alpha_signal = (actor_w * (log_prob_pi + target_entropy)).mean();
    const at::Tensor scalars =
        at::stack({critic_loss, actor_loss, alpha_signal, log_prob_pi.mean(),
                   at::minimum(q0.narrow(0, 0, B), q1.narrow(0, 0, B)).mean(),
                   critic.grad.sum() + actor.grad.sum()})
            .to(at::kCPU, at::kDouble);
    const UpdateStats stats = finish(scalars.data_ptr<double>(), alpha, step);
    if (!step) return stats;

    // Per-sample terms for prioritized replay.
    at::Tensor td_target;
    if (target_rows > B) {
      td_target = at::minimum(qt0.narrow(0, B, B), qt1.narrow(0, B, B)) - y;
    } else {
      td_target = at::zeros_like(y);
    }
    const at::Tensor per =
        at::stack({td0, td1, y, td_target, actor_term, log_prob_pi}).to(at::kCPU);
    const float* p = per.data_ptr<float>();
    std::vector<float>* dst[] = {&terms.td_q1,     &terms.td_q2,      &terms.target,
                                 &terms.td_target, &terms.actor_term, &terms.log_prob};
    for (int i = 0; i < 6; ++i) {
      std::memcpy(dst[i]->data(), p + static_cast<std::size_t>(i) * B, sizeof(float) * B);
    }
    phase_end(8);
    return stats;
  }

  void act(const float* obs, float* action, bool deterministic, Rng& rng) {
    const std::int64_t A = action_dim;
    if (on_cpu) {
      std::memcpy(act1.h[0].data_ptr<float>(), obs, sizeof(float) * obs_dim);
    } else {
      act1.h[0].copy_(at::from_blob(const_cast<float*>(obs), {1, obs_dim}, at::kFloat));
    }
    forward(actor.nets[0], act1, 1);
    const at::Tensor out = act1.h.back();
    at::Tensor u = out.narrow(1, 0, A);
    if (!deterministic) {
      float* e = host_act_eps.data_ptr<float>();
      for (std::int64_t j = 0; j < A; ++j) e[j] = static_cast<float>(rng.normal());
      upload(host_act_eps, act_eps);
      const at::Tensor std_dev =
          out.narrow(1, A, A).clamp(config.log_std_min, config.log_std_max).exp();
      u = at::addcmul(u, std_dev, act_eps);
    }
    const at::Tensor a = u.tanh().to(at::kCPU).contiguous();
    std::memcpy(action, a.data_ptr<float>(), sizeof(float) * A);
    for (std::int64_t j = 0; j < A; ++j) {
      if (!std::isfinite(action[j])) {
        throw NumericalError("policy produced a non-finite action after " +
                             std::to_string(updates) + " updates");
      }
    }
  }

  // One actor forward for `rows` observations on the CPU: a = tanh(mean) or
  // tanh(mean + exp(clamp(log_std)) eps), eps drawn row by row (the order of `rows` act() calls).
  // The head is a plain loop (std::exp, std::tanh), so actions may differ from act()'s ATen
  // operators in the last bit; the noise stream is the same.
  void act_batch(const float* obs, int rows, float* actions, bool deterministic, Rng& rng) {
    const int A = action_dim;
    if (rows > act_rows) {
      act_many = Activations(actor.sizes, rows, device);
      act_many_second = Activations(actor.sizes, rows - rows / 2, device);
      act_rows = rows;
    }
    if (!deterministic) {
      act_noise.resize(static_cast<std::size_t>(rows) * A);
      for (float& e : act_noise) e = static_cast<float>(rng.normal());
    }
    // Two threads (the two-thread update's worker): rows [0, first) here, the rest on the worker
    // into its own buffers. A row's bits can then differ from the one-call forward's in the last
    // place (the products' kernels depend on the row count), never between runs.
    // Large layers or larger products (above): each hidden layer's output units split instead,
    // so that each thread streams half of the weights.
    nn::PairRunner* const p = rows >= kActSplitRows ? pair() : nullptr;
    const bool split_rows = p != nullptr && rows / 2 <= act_split_half;
    const bool split_units = p != nullptr && !split_rows && nn::blas_path_available(act_many.h[0]);
    const int first = split_rows ? rows / 2 : rows;
    const std::size_t width = static_cast<std::size_t>(obs_dim);
    std::memcpy(act_many.h[0].data_ptr<float>(), obs, sizeof(float) * first * width);
    if (split_rows) {
      std::memcpy(act_many_second.h[0].data_ptr<float>(), obs + first * width,
                  sizeof(float) * (rows - first) * width);
      p->run([&] { forward(actor.nets[0], act_many, first); },
             [&] { forward(actor.nets[0], act_many_second, rows - first); });
    } else if (split_units) {
      const std::vector<Layer>& net = actor.nets[0];
      const int layers = static_cast<int>(net.size());
      for (int l = 0; l + 1 < layers; ++l) {
        const int units = net[l].out, half = units / 2 / 8 * 8;  // whole 8-float vectors
        p->run([&] { nn::forward_layer_units(net[l], true, act_many, l, rows, 0, half); },
               [&] { nn::forward_layer_units(net[l], true, act_many, l, rows, half, units); });
      }
      nn::forward_layer_units(net[layers - 1], false, act_many, layers - 1, rows, 0,
                              net[layers - 1].out);
    } else {
      forward(actor.nets[0], act_many, rows);
    }
    const float* out = act_many.h.back().data_ptr<float>();
    const float* out_second = act_many_second.h.back().data_ptr<float>();
    const float lo = static_cast<float>(config.log_std_min);
    const float hi = static_cast<float>(config.log_std_max);
    for (int r = 0; r < rows; ++r) {
      const float* o = r < first ? out + static_cast<std::size_t>(r) * 2 * A
                                 : out_second + static_cast<std::size_t>(r - first) * 2 * A;
      float* a = actions + static_cast<std::size_t>(r) * A;
      for (int j = 0; j < A; ++j) {
        float u = o[j];
        if (!deterministic) {
          const float log_std = std::min(std::max(o[A + j], lo), hi);
          u += std::exp(log_std) * act_noise[static_cast<std::size_t>(r) * A + j];
        }
        a[j] = std::tanh(u);
        if (!std::isfinite(a[j])) {
          throw NumericalError("policy produced a non-finite action after " +
                               std::to_string(updates) + " updates");
        }
      }
    }
  }
};

SacAgent::SacAgent(int obs_dim, int action_dim, const SacConfig& config, Rng& rng,
                   const std::string& device) {
  validate_sac_config(config, "sac config");
  SACNAV_DEMAND(obs_dim > 0 && action_dim > 0);
  c10::InferenceMode guard;
  impl_ = std::make_unique<Impl>(obs_dim, action_dim, config, rng, device);
}

SacAgent::~SacAgent() = default;

std::unique_ptr<Agent> make_sac_agent(int obs_dim, int action_dim, const SacConfig& config,
                                      Rng& rng, const std::string& device) {
  return std::make_unique<SacAgent>(obs_dim, action_dim, config, rng, device);
}

UpdateStats SacAgent::update(const Batch& batch, Rng& rng) {
  c10::InferenceMode guard;
  return impl_->update(batch, batch, rng);
}

UpdateStats SacAgent::update(const Batch& critic_batch, const Batch& actor_batch, Rng& rng) {
  c10::InferenceMode guard;
  return impl_->update(critic_batch, actor_batch, rng);
}

const PerSampleTerms& SacAgent::per_sample() const {
  return impl_->terms;
}

void SacAgent::act(const float* obs, float* action, bool deterministic, Rng& rng) {
  c10::InferenceMode guard;
  impl_->act(obs, action, deterministic, rng);
}

void SacAgent::act_batch(const float* obs, int rows, float* actions, bool deterministic, Rng& rng) {
  SACNAV_DEMAND(rows >= 0);
  if (rows == 0) return;
  if (!impl_->on_cpu) {
    Agent::act_batch(obs, rows, actions, deterministic, rng);
    return;
  }
  c10::InferenceMode guard;
  impl_->act_batch(obs, rows, actions, deterministic, rng);
}

void SacAgent::save(std::vector<char>& out) const {
  c10::InferenceMode guard;
  const Impl& m = *impl_;
  rl::ByteWriter w(out);
  w.bytes(m.config.critic_layer_norm ? kAgentMagicNorm : kAgentMagic, sizeof(kAgentMagic));
  w.pod<std::int32_t>(m.obs_dim);
  w.pod<std::int32_t>(m.action_dim);
  w.array(m.config.hidden);
  w.pod<std::int64_t>(m.updates);
  w.pod<double>(m.log_alpha);
  w.pod<double>(m.alpha_m);
  w.pod<double>(m.alpha_v);
  w.pod<std::int64_t>(m.alpha_step);
  for (const NetStack* net : {&m.actor, &m.critic}) {
    w.pod<std::int64_t>(net->adam_step);
    write_tensor(w, net->param);
    write_tensor(w, net->adam_m);
    write_tensor(w, net->adam_v);
  }
  write_tensor(w, m.target.param);
}

void SacAgent::load(const char* data, std::size_t length, const std::string& source) {
  c10::InferenceMode guard;
  Impl& m = *impl_;
  rl::ByteReader r(data, length, source);
  char magic[sizeof(kAgentMagic)];
  r.bytes(magic, sizeof(magic));
  const bool plain = std::memcmp(magic, kAgentMagic, sizeof(magic)) == 0;
  const bool normalized = std::memcmp(magic, kAgentMagicNorm, sizeof(magic)) == 0;
  if (!plain && !normalized) {
    throw InputError(source + ": not a sacnav SAC agent state (bad magic)");
  }
  if (normalized != m.config.critic_layer_norm) {
    throw InputError(source + ": the agent state was saved with sac.critic_layer_norm: " +
                     (normalized ? "true" : "false") + ", the config has sac.critic_layer_norm: " +
                     (m.config.critic_layer_norm ? "true" : "false"));
  }
  const auto od = r.pod<std::int32_t>();
  const auto ad = r.pod<std::int32_t>();
  std::vector<int> hidden;
  r.array(hidden);
  if (od != m.obs_dim || ad != m.action_dim || hidden != m.config.hidden) {
    throw InputError(source + ": agent state is for a different network (observation " +
                     std::to_string(od) + ", action " + std::to_string(ad) + ")");
  }
  const auto updates = r.pod<std::int64_t>();
  const auto log_alpha = r.pod<double>();
  const auto alpha_m = r.pod<double>();
  const auto alpha_v = r.pod<double>();
  const auto alpha_step = r.pod<std::int64_t>();
  // Read into temporaries first so a truncated file leaves the agent unchanged.
  NetStack actor(m.actor.sizes, 1, m.device),
      critic(m.critic.sizes, 2, m.device, m.config.critic_layer_norm);
  for (NetStack* net : {&actor, &critic}) {
    net->adam_step = r.pod<std::int64_t>();
    read_tensor(r, net->param, "network parameters");
    read_tensor(r, net->adam_m, "Adam first moments");
    read_tensor(r, net->adam_v, "Adam second moments");
  }
  at::Tensor target = at::empty_like(m.target.param);
  read_tensor(r, target, "target parameters");
  for (auto [dst, src] :
       {std::pair<NetStack*, NetStack*>{&m.actor, &actor}, {&m.critic, &critic}}) {
    dst->param.copy_(src->param);
    dst->adam_m.copy_(src->adam_m);
    dst->adam_v.copy_(src->adam_v);
    dst->adam_step = src->adam_step;
  }
  m.target.param.copy_(target);
  m.updates = updates;
  m.log_alpha = log_alpha;
  m.alpha_m = alpha_m;
  m.alpha_v = alpha_v;
  m.alpha_step = alpha_step;
}

MlpWeights SacAgent::actor_weights() const {
  c10::InferenceMode guard;
  MlpWeights out;
  out.sizes = impl_->actor.sizes;
  for (const Layer& layer : impl_->actor.nets[0]) {
    out.weight.emplace_back();
    out.bias.emplace_back();
    copy_to_host(layer.w, out.weight.back());
    copy_to_host(layer.b, out.bias.back());
  }
  return out;
}

SacAgentTesting::Gradients SacAgentTesting::gradients(SacAgent& agent, const Batch& batch,
                                                      Rng& rng) {
  return gradients(agent, batch, batch, rng);
}

SacAgentTesting::Gradients SacAgentTesting::gradients(SacAgent& agent, const Batch& batch,
                                                      const Batch& actor_batch, Rng& rng) {
  c10::InferenceMode guard;
  SacAgent::Impl& m = *agent.impl_;
  Gradients g;
  const UpdateStats stats = m.update(batch, actor_batch, rng, /*step=*/false);
  g.critic_loss = stats.critic_loss;
  g.actor_loss = stats.actor_loss;
  copy_to_host(m.critic.grad, g.critic);
  copy_to_host(m.actor.grad, g.actor);
  return g;
}

const char* const SacAgentTesting::kPhaseNames[kPhases] = {
    "stage_and_noise",           "actor_forward_and_head", "target_forward",
    "critic_forward_and_losses", "critic_backward",        "actor_backward",
    "scalars_and_checks",        "adam_and_polyak",        "per_sample_terms"};

void SacAgentTesting::time_phases(SacAgent& agent, bool on) {
  agent.impl_->time_phases = on;
  agent.impl_->phase_seconds.fill(0.0);
}

std::array<double, SacAgentTesting::kPhases> SacAgentTesting::phase_seconds(const SacAgent& agent) {
  return agent.impl_->phase_seconds;
}

long SacAgentTesting::worker_tasks(const SacAgent& agent) {
  const auto& runner = agent.impl_->pair_runner;
  return runner ? static_cast<long>(runner->tasks()) : 0;
}

void SacAgentTesting::use_blas_path(bool on) {
  nn::set_blas_path(on);
}

std::vector<float> SacAgentTesting::parameters(const SacAgent& agent, Net net) {
  c10::InferenceMode guard;
  const SacAgent::Impl& m = *agent.impl_;
  std::vector<float> out;
  copy_to_host(net == Net::kActor    ? m.actor.param
               : net == Net::kCritic ? m.critic.param
                                     : m.target.param,
               out);
  return out;
}

void SacAgentTesting::set_parameters(SacAgent& agent, Net net, const std::vector<float>& values) {
  c10::InferenceMode guard;
  SacAgent::Impl& m = *agent.impl_;
  at::Tensor& t = net == Net::kActor    ? m.actor.param
                  : net == Net::kCritic ? m.critic.param
                                        : m.target.param;
  SACNAV_DEMAND(static_cast<std::int64_t>(values.size()) == t.numel());
  t.copy_(at::from_blob(const_cast<float*>(values.data()), {t.numel()}, at::kFloat));
}

double SacAgent::alpha() const {
  return std::exp(impl_->log_alpha);
}
std::int64_t SacAgent::updates() const {
  return impl_->updates;
}
int SacAgent::obs_dim() const {
  return impl_->obs_dim;
}
int SacAgent::action_dim() const {
  return impl_->action_dim;
}
int SacAgent::batch_size() const {
  return impl_->batch;
}
const SacConfig& SacAgent::config() const {
  return impl_->config;
}

std::vector<std::array<int, 5>> SacAgent::update_gemm_shapes() const {
  const Impl& m = *impl_;
  const int B = m.batch;
  std::vector<std::array<int, 5>> shapes;
  append_forward_shapes(shapes, m.actor.sizes, 2 * B);
  for (int k = 0; k < 2; ++k)
    append_forward_shapes(shapes, m.target.sizes, static_cast<int>(m.target_rows));
  for (int k = 0; k < 2; ++k) append_forward_shapes(shapes, m.critic.sizes, 2 * B);
  for (int k = 0; k < 2; ++k) {
    append_backward_shapes(shapes, m.critic.sizes, B, 2 * B);
    shapes.push_back({B, m.critic.sizes[1], m.action_dim, 0, 1});
  }
  append_backward_shapes(shapes, m.actor.sizes, B, B);
  return shapes;
}

}  // namespace sacnav
