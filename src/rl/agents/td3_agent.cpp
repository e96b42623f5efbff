// TD3 (Fujimoto, van Hoof & Meger 2018) on the building blocks of src/rl/nn: a deterministic actor
// a = tanh(pi(s)), twin critics, target policy smoothing, delayed actor and target updates.
// Hand-written backward as in SacAgent (no autograd graph).
#include <ATen/ATen.h>
#include <c10/core/InferenceMode.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>

#include "rl/binary_io.hpp"
#include "rl/nn/network.hpp"
#include "rl/nn/pair_runner.hpp"
#include "sacnav/core/error.hpp"
#include "sacnav/rl/agents/agents.hpp"

namespace sacnav {

namespace {

using nn::Activations;
using nn::NetStack;

constexpr char kTd3Magic[8] = {'S', 'A', 'C', 'N', 'T', 'D', '3', '1'};
// The same layout with sac.critic_layer_norm (critic tensors hold the LayerNorm gains and biases).
constexpr char kTd3MagicNorm[8] = {'S', 'A', 'C', 'N', 'T', 'D', 'L', '1'};

class Td3Agent final : public Agent {
 public:
  Td3Agent(int od, int ad, const SacConfig& c, const Td3Config& t, Rng& rng, const std::string& dev)
      : obs_dim_(od),
        action_dim_(ad),
        batch_(c.batch_size),
        config_(c),
        td3_(t),
        device_(nn::parse_device(dev)),
        actor_(nn::layer_sizes(od, c.hidden, ad), 1, device_),
        actor_target_(nn::layer_sizes(od, c.hidden, ad), 1, device_),
        critic_(nn::layer_sizes(od + ad, c.hidden, 1), 2, device_, c.critic_layer_norm),
        critic_target_(nn::layer_sizes(od + ad, c.hidden, 1), 2, device_, c.critic_layer_norm) {
    validate_sac_config(c, "sac config");
    validate_td3_config(t, "td3 config");
    const std::int64_t b = batch_;
    target_rows_ = c.target_q_on_batch ? 2 * b : b;
    actor_act_ = Activations(actor_.sizes, b, device_);
    target_actor_act_ = Activations(actor_.sizes, b, device_);
    act1_ = Activations(actor_.sizes, 1, device_);
    for (int k = 0; k < 2; ++k) {
      critic_act_[k] = Activations(critic_.sizes, 2 * b, device_, c.critic_layer_norm);
      target_act_[k] = Activations(critic_.sizes, target_rows_, device_, c.critic_layer_norm);
    }
    const auto host = at::TensorOptions().dtype(at::kFloat);
    host_obs_ = at::zeros({b, od}, host);
    host_next_ = at::zeros({b, od}, host);
    host_critic_in_ = at::zeros({2 * b, od + ad}, host);
    host_target_in_ = at::zeros({target_rows_, od + ad}, host);
    host_reward_ = at::zeros({b}, host);
    host_terminal_ = at::zeros({b}, host);
    host_weight_ = at::zeros({b}, host);
    host_actor_weight_ = at::zeros({b}, host);
    host_noise_ = at::zeros({b, ad}, host);
    action_grad_ = at::zeros({b, ad}, at::TensorOptions().dtype(at::kFloat).device(device_));
    actor_.initialize(rng);
    critic_.initialize(rng);
    actor_target_.param.copy_(actor_.param);
    critic_target_.param.copy_(critic_.param);
    for (auto* v : {&terms_.td_q1, &terms_.td_q2, &terms_.target, &terms_.td_target,
                    &terms_.actor_term, &terms_.log_prob}) {
      v->assign(static_cast<std::size_t>(b), 0.0f);
    }
  }

  void act(const float* obs, float* action, bool deterministic, Rng& rng) override {
    c10::InferenceMode guard;
    act1_.h[0].copy_(at::from_blob(const_cast<float*>(obs), {1, obs_dim_}, at::kFloat));
    nn::forward(actor_.nets[0], act1_, 1);
    const at::Tensor a = act1_.h.back().tanh().to(at::kCPU).contiguous();
    std::memcpy(action, a.data_ptr<float>(), sizeof(float) * action_dim_);
    for (int j = 0; j < action_dim_; ++j) {
      if (!deterministic) {
        // Gaussian exploration noise N(0, exploration_noise^2), clipped to the action box.
        action[j] = static_cast<float>(
            std::clamp(action[j] + td3_.exploration_noise * rng.normal(), -1.0, 1.0));
      }
      if (!std::isfinite(action[j])) {
        throw NumericalError("policy produced a non-finite action after " +
                             std::to_string(updates_) + " updates");
      }
    }
  }

  UpdateStats update(const Batch& batch, Rng& rng) override { return update(batch, batch, rng); }

  // One TD3 step. With a' = clip(tanh(pi'(s')) + clip(eps, -c, c), -1, 1), eps ~ N(0, sigma^2):
  //   y        = r + gamma (1 - d) min_i Q'_i(s', a')
  //   L_critic = mean_b w_b 0.5 sum_i (Q_i(s, a) - y)^2                  (every step)
  //   L_actor  = -mean_b w'_b Q_1(s~, tanh(pi(s~)))                       (every policy_delay)
  //   then Polyak theta' <- theta' + tau (theta - theta') for both targets (same steps).
  UpdateStats update(const Batch& bt, const Batch& ab, Rng& rng) override {
    c10::InferenceMode guard;
    SACNAV_DEMAND(bt.size == batch_ && ab.size == batch_);
    const std::int64_t B = batch_, A = action_dim_, O = obs_dim_;
    const bool actor_step = (updates_ + 1) % td3_.policy_delay == 0;
    stage(bt, ab, rng);

    // Target actions with clipped smoothing noise; targets y.
    nn::forward(actor_target_.nets[0], target_actor_act_, B);
    const at::Tensor a_next = (target_actor_act_.h.back().tanh() + noise_).clamp(-1.0, 1.0);
    target_act_[0].h[0].narrow(0, 0, B).narrow(1, O, A).copy_(a_next);
    target_act_[1].h[0].copy_(target_act_[0].h[0]);
    // With the two-thread update (nn::pair_threads()) the twin passes and the two Adam steps run
    // on two threads; the same operations on the same data, so the same bits.
    nn::PairRunner* const pair = device_.is_cpu() ? nn::update_pair(pair_runner_) : nullptr;
    nn::run_both(
        pair, [&] { nn::forward(critic_target_.nets[0], target_act_[0], target_rows_); },
        [&] { nn::forward(critic_target_.nets[1], target_act_[1], target_rows_); });
    const at::Tensor qt0 = target_act_[0].h.back().view({target_rows_});
    const at::Tensor qt1 = target_act_[1].h.back().view({target_rows_});
    const at::Tensor y = reward_ + config_.gamma * (1.0 - terminal_) *
                                       at::minimum(qt0.narrow(0, 0, B), qt1.narrow(0, 0, B));

    // Policy actions on the actor batch; critics over [(s, a); (s~, a_pi)].
    nn::forward(actor_.nets[0], actor_act_, B);
    const at::Tensor a_pi = actor_act_.h.back().tanh();
    critic_act_[0].h[0].narrow(0, B, B).narrow(1, O, A).copy_(a_pi);
    critic_act_[1].h[0].copy_(critic_act_[0].h[0]);
    nn::run_both(
        pair, [&] { nn::forward(critic_.nets[0], critic_act_[0], 2 * B); },
        [&] { nn::forward(critic_.nets[1], critic_act_[1], 2 * B); });
    const at::Tensor q0 = critic_act_[0].h.back().view({2 * B});
    const at::Tensor q1 = critic_act_[1].h.back().view({2 * B});
    const at::Tensor td0 = q0.narrow(0, 0, B) - y;
    const at::Tensor td1 = q1.narrow(0, 0, B) - y;
    const at::Tensor critic_loss = (weight_ * (td0.square() + td1.square())).mean().mul_(0.5);
    const at::Tensor actor_w = config_.actor_uses_weights ? actor_weight_ : at::ones_like(weight_);
    const at::Tensor actor_loss = -(actor_w * q0.narrow(0, B, B)).mean();
    const at::Tensor actor_term = -at::minimum(q0.narrow(0, B, B), q1.narrow(0, B, B));

    // Upstream gradients: critic rows [0, B); the actor rows [B, 2B) through Q_1 only.
    const double inv_b = 1.0 / static_cast<double>(B);
    auto critic_backward = [&](int k) {
      at::Tensor d = critic_act_[k].d.back().view({2 * B});
      d.narrow(0, 0, B).copy_(weight_ * (k == 0 ? td0 : td1) * inv_b);
      if (k == 0 && actor_step) {
        d.narrow(0, B, B).copy_(actor_w * (-inv_b));
      } else {
        d.narrow(0, B, B).zero_();
      }
      nn::backward(critic_.nets[k], critic_act_[k], 0, B, 0, 2 * B);
    };
    nn::run_both(
        pair, [&] { critic_backward(0); }, [&] { critic_backward(1); });
    if (actor_step) {
      const at::Tensor w_action = critic_.nets[0][0].w.narrow(0, O, A);
      at::mm_out(action_grad_, critic_act_[0].d[1].narrow(0, B, B), w_action.t());
      actor_act_.d.back().copy_(action_grad_ * (1.0 - a_pi.square()));
      nn::backward(actor_.nets[0], actor_act_, 0, B, 0, B);
    }

    // Scalars; refuse to step on non-finite losses or gradients.
    const at::Tensor scalars =
        at::stack({critic_loss, actor_loss,
                   at::minimum(q0.narrow(0, 0, B), q1.narrow(0, 0, B)).mean(),
                   critic_.grad.sum() + (actor_step ? actor_.grad.sum() : at::zeros({}))})
            .to(at::kCPU, at::kDouble);
    const double* s = scalars.data_ptr<double>();
    for (int i = 0; i < 4; ++i) {
      if (!std::isfinite(s[i])) {
        throw NumericalError("TD3 update " + std::to_string(updates_ + 1) +
                             ": non-finite loss or gradient (critic loss " + std::to_string(s[0]) +
                             ", actor loss " + std::to_string(s[1]) + ")");
      }
    }
    UpdateStats stats;
    stats.critic_loss = s[0];
    stats.actor_loss = s[1];
    stats.q_mean = s[2];

    // Steps: critics every time; actor and both Polyak targets every policy_delay steps.
    nn::run_both(
        actor_step ? pair : nullptr,
        [&] {
          critic_.adam(config_.critic_lr, config_.adam_eps, actor_step ? &critic_target_ : nullptr,
                       config_.tau);
        },
        [&] {
          if (actor_step)
            actor_.adam(config_.actor_lr, config_.adam_eps, &actor_target_, config_.tau);
        });
    ++updates_;

    // Per-sample terms for prioritized replay.
    const at::Tensor td_target = target_rows_ > B
                                     ? at::minimum(qt0.narrow(0, B, B), qt1.narrow(0, B, B)) - y
                                     : at::zeros_like(y);
    const at::Tensor per = at::stack({td0, td1, y, td_target, actor_term}).to(at::kCPU);
    const float* p = per.data_ptr<float>();
    std::vector<float>* dst[] = {&terms_.td_q1, &terms_.td_q2, &terms_.target, &terms_.td_target,
                                 &terms_.actor_term};
    for (int i = 0; i < 5; ++i) {
      std::memcpy(dst[i]->data(), p + static_cast<std::size_t>(i) * B, sizeof(float) * B);
    }
    return stats;
  }

  const PerSampleTerms& per_sample() const override { return terms_; }

  void save(std::vector<char>& out) const override {
    c10::InferenceMode guard;
    rl::ByteWriter w(out);
    w.bytes(config_.critic_layer_norm ? kTd3MagicNorm : kTd3Magic, sizeof(kTd3Magic));
    w.pod<std::int32_t>(obs_dim_);
    w.pod<std::int32_t>(action_dim_);
    w.array(config_.hidden);
    w.pod<std::int64_t>(updates_);
    actor_.save(w);
    critic_.save(w);
    nn::write_tensor(w, actor_target_.param);
    nn::write_tensor(w, critic_target_.param);
  }

  void load(const char* data, std::size_t length, const std::string& source) override {
    c10::InferenceMode guard;
    rl::ByteReader r(data, length, source);
    char magic[sizeof(kTd3Magic)];
    r.bytes(magic, sizeof(magic));
    const bool plain = std::memcmp(magic, kTd3Magic, sizeof(magic)) == 0;
    const bool normalized = std::memcmp(magic, kTd3MagicNorm, sizeof(magic)) == 0;
    if (!plain && !normalized) {
      throw InputError(source + ": not a sacnav TD3 agent state (bad magic)");
    }
    if (normalized != config_.critic_layer_norm) {
      throw InputError(source + ": the agent state was saved with sac.critic_layer_norm: " +
                       (normalized ? "true" : "false") +
                       ", the config has sac.critic_layer_norm: " +
                       (config_.critic_layer_norm ? "true" : "false"));
    }
    const auto od = r.pod<std::int32_t>();
    const auto ad = r.pod<std::int32_t>();
    std::vector<int> hidden;
    r.array(hidden);
    if (od != obs_dim_ || ad != action_dim_ || hidden != config_.hidden) {
      throw InputError(source + ": agent state is for a different network");
    }
    const auto updates = r.pod<std::int64_t>();
    // Temporaries first: a truncated state leaves the agent unchanged.
    NetStack actor(actor_.sizes, 1, device_),
        critic(critic_.sizes, 2, device_, config_.critic_layer_norm);
    actor.load(r);
    critic.load(r);
    at::Tensor actor_target = at::empty_like(actor_target_.param);
    at::Tensor critic_target = at::empty_like(critic_target_.param);
    nn::read_tensor(r, actor_target, "actor target parameters");
    nn::read_tensor(r, critic_target, "critic target parameters");
    actor_.assign(actor);
    critic_.assign(critic);
    actor_target_.param.copy_(actor_target);
    critic_target_.param.copy_(critic_target);
    updates_ = updates;
  }

  // The policy file's layout: mean = the actor's output, a zero log-std column per action.
  MlpWeights actor_weights() const override {
    c10::InferenceMode guard;
    MlpWeights out;
    out.sizes = actor_.sizes;
    out.sizes.back() = 2 * action_dim_;
    const auto& layers = actor_.nets[0];
    for (std::size_t l = 0; l < layers.size(); ++l) {
      out.weight.emplace_back();
      out.bias.emplace_back();
      nn::copy_to_host(layers[l].w, out.weight.back());
      nn::copy_to_host(layers[l].b, out.bias.back());
      if (l + 1 == layers.size()) {
        const int in = layers[l].in, a = action_dim_;
        std::vector<float> w(static_cast<std::size_t>(in) * 2 * a, 0.0f);
        for (int i = 0; i < in; ++i) {
          for (int j = 0; j < a; ++j) {
            w[static_cast<std::size_t>(i) * 2 * a + j] =
                out.weight.back()[static_cast<std::size_t>(i) * a + j];
          }
        }
        out.weight.back() = std::move(w);
        out.bias.back().resize(static_cast<std::size_t>(2 * a), 0.0f);
      }
    }
    return out;
  }

  double alpha() const override { return 0.0; }
  bool has_entropy() const override { return false; }
  std::int64_t updates() const override { return updates_; }
  int obs_dim() const override { return obs_dim_; }
  int action_dim() const override { return action_dim_; }
  int batch_size() const override { return batch_; }
  std::vector<std::array<int, 5>> update_gemm_shapes() const override {
    const int B = batch_;
    std::vector<std::array<int, 5>> shapes;
    nn::append_forward_shapes(shapes, actor_.sizes, B);  // target actor
    for (int k = 0; k < 2; ++k) {
      nn::append_forward_shapes(shapes, critic_.sizes, static_cast<int>(target_rows_));
    }
    nn::append_forward_shapes(shapes, actor_.sizes, B);
    for (int k = 0; k < 2; ++k) nn::append_forward_shapes(shapes, critic_.sizes, 2 * B);
    for (int k = 0; k < 2; ++k) nn::append_backward_shapes(shapes, critic_.sizes, B, 2 * B);
    shapes.push_back({B, critic_.sizes[1], action_dim_, 0, 1});
    nn::append_backward_shapes(shapes, actor_.sizes, B, B);
    return shapes;
  }

 private:
  void stage(const Batch& bt, const Batch& ab, Rng& rng) {
    const int B = batch_, O = obs_dim_, A = action_dim_;
    float* critic_in = host_critic_in_.data_ptr<float>();
    float* target_in = host_target_in_.data_ptr<float>();
    const std::size_t obs_bytes = sizeof(float) * O;
    for (int i = 0; i < B; ++i) {
      const float* o = bt.obs.data() + static_cast<std::size_t>(i) * O;
      const float* a = bt.action.data() + static_cast<std::size_t>(i) * A;
      const float* o_pi = ab.obs.data() + static_cast<std::size_t>(i) * O;
      std::memcpy(critic_in + static_cast<std::size_t>(i) * (O + A), o, obs_bytes);
      std::memcpy(critic_in + static_cast<std::size_t>(i) * (O + A) + O, a, sizeof(float) * A);
      std::memcpy(critic_in + static_cast<std::size_t>(B + i) * (O + A), o_pi, obs_bytes);
      std::memcpy(target_in + static_cast<std::size_t>(i) * (O + A),
                  bt.next_obs.data() + static_cast<std::size_t>(i) * O, obs_bytes);
      if (target_rows_ > B) {
        std::memcpy(target_in + static_cast<std::size_t>(B + i) * (O + A), o, obs_bytes);
        std::memcpy(target_in + static_cast<std::size_t>(B + i) * (O + A) + O, a,
                    sizeof(float) * A);
      }
    }
    std::memcpy(host_obs_.data_ptr<float>(), ab.obs.data(), sizeof(float) * B * O);
    std::memcpy(host_next_.data_ptr<float>(), bt.next_obs.data(), sizeof(float) * B * O);
    std::memcpy(host_reward_.data_ptr<float>(), bt.reward.data(), sizeof(float) * B);
    std::memcpy(host_terminal_.data_ptr<float>(), bt.terminal.data(), sizeof(float) * B);
    std::memcpy(host_weight_.data_ptr<float>(), bt.weight.data(), sizeof(float) * B);
    std::memcpy(host_actor_weight_.data_ptr<float>(), ab.weight.data(), sizeof(float) * B);
    // Target policy smoothing noise clip(N(0, sigma^2), -c, c).
    float* e = host_noise_.data_ptr<float>();
    for (std::int64_t i = 0; i < static_cast<std::int64_t>(B) * A; ++i) {
      e[i] = static_cast<float>(
          std::clamp(td3_.policy_noise * rng.normal(), -td3_.noise_clip, td3_.noise_clip));
    }
    actor_act_.h[0].copy_(host_obs_);
    target_actor_act_.h[0].copy_(host_next_);
    critic_act_[0].h[0].copy_(host_critic_in_);
    target_act_[0].h[0].copy_(host_target_in_);
    auto to_device = [&](const at::Tensor& t) { return device_.is_cpu() ? t : t.to(device_); };
    reward_ = to_device(host_reward_);
    terminal_ = to_device(host_terminal_);
    weight_ = to_device(host_weight_);
    actor_weight_ = to_device(host_actor_weight_);
    noise_ = to_device(host_noise_);
  }

  int obs_dim_, action_dim_, batch_;
  SacConfig config_;
  Td3Config td3_;
  at::Device device_;
  NetStack actor_, actor_target_, critic_, critic_target_;
  Activations actor_act_, target_actor_act_, act1_, critic_act_[2], target_act_[2];
  std::int64_t target_rows_{0};
  at::Tensor host_obs_, host_next_, host_critic_in_, host_target_in_, host_reward_, host_terminal_,
      host_weight_, host_actor_weight_, host_noise_;
  at::Tensor reward_, terminal_, weight_, actor_weight_, noise_, action_grad_;
  std::int64_t updates_{0};
  std::unique_ptr<nn::PairRunner> pair_runner_;  ///< the two-thread update's worker (on demand)
  PerSampleTerms terms_;
};

}  // namespace

std::unique_ptr<Agent> make_td3_agent(int obs_dim, int action_dim, const SacConfig& config,
                                      const Td3Config& td3, Rng& rng, const std::string& device) {
  SACNAV_DEMAND(obs_dim > 0 && action_dim > 0);
  c10::InferenceMode guard;
  return std::make_unique<Td3Agent>(obs_dim, action_dim, config, td3, rng, device);
}

}  // namespace sacnav
