#include "sacnav/rl/agents/sac_agent.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>
#include <tuple>

#include "rl/agents/sac_agent_testing.hpp"
#include "rl/nn/pair_runner.hpp"
#include "sacnav/rl/mlp_policy.hpp"
#include "sacnav/rl/nn/learner_threads.hpp"
#include "sacnav/rl/replay/prioritized_replay.hpp"

// Heap allocations of this test program, counted while g_count_allocations is set: malloc and
// its relatives are replaced for the whole process (LibTorch's CPU allocator and operator new
// included) and forward to glibc. Not with sanitizers, which replace them themselves.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define SACNAV_COUNT_ALLOCATIONS 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define SACNAV_COUNT_ALLOCATIONS 0
#endif
#endif
#if !defined(SACNAV_COUNT_ALLOCATIONS) && defined(__GLIBC__)
#define SACNAV_COUNT_ALLOCATIONS 1
#endif
#if !defined(SACNAV_COUNT_ALLOCATIONS)
#define SACNAV_COUNT_ALLOCATIONS 0
#endif

namespace {
std::atomic<bool> g_count_allocations{false};
std::atomic<long> g_allocations{0};
void count_allocation() {
  if (g_count_allocations.load(std::memory_order_relaxed)) ++g_allocations;
}
}  // namespace

#if SACNAV_COUNT_ALLOCATIONS
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* pointer);

void* malloc(std::size_t size) {
  count_allocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  count_allocation();
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) {
  count_allocation();
  return __libc_realloc(pointer, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  count_allocation();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  count_allocation();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  count_allocation();
  *out = __libc_memalign(alignment, size);
  return *out != nullptr || size == 0 ? 0 : ENOMEM;
}
void free(void* pointer) {
  __libc_free(pointer);
}
}
#endif

namespace sacnav {
namespace {

SacConfig small_config() {
  SacConfig c;
  c.hidden = {16, 16};
  c.batch_size = 8;
  return c;
}

Batch random_batch(int size, int obs_dim, int action_dim, Rng& rng) {
  Batch b(size, obs_dim, action_dim);
  for (auto& x : b.obs) x = static_cast<float>(rng.uniform(-1, 1));
  for (auto& x : b.next_obs) x = static_cast<float>(rng.uniform(-1, 1));
  for (auto& x : b.action) x = static_cast<float>(rng.uniform(-0.9, 0.9));
  for (auto& x : b.reward) x = static_cast<float>(rng.normal());
  for (int i = 0; i < size; ++i) {
    b.terminal[i] = (i % 3 == 0) ? 1.0f : 0.0f;
    b.weight[i] = static_cast<float>(rng.uniform(0.2, 1.0));
  }
  return b;
}

// Reference forward of the exported actor in double precision.
std::vector<double> actor_reference(const MlpWeights& w, const float* obs) {
  std::vector<double> x(obs, obs + w.sizes[0]);
  for (std::size_t l = 0; l + 1 < w.sizes.size(); ++l) {
    std::vector<double> y(w.sizes[l + 1]);
    for (int j = 0; j < w.sizes[l + 1]; ++j) {
      double s = w.bias[l][j];
      for (int i = 0; i < w.sizes[l]; ++i) s += x[i] * w.weight[l][i * w.sizes[l + 1] + j];
      y[j] = (l + 2 < w.sizes.size()) ? std::max(0.0, s) : s;
    }
    x = y;
  }
  return x;
}

TEST(SacAgent, UpdateReportsFiniteStatsAndPerSampleTerms) {
  Rng rng(1);
  SacAgent agent(5, 2, small_config(), rng);
  Batch b = random_batch(8, 5, 2, rng);
  const UpdateStats s = agent.update(b, rng);
  EXPECT_TRUE(std::isfinite(s.critic_loss));
  EXPECT_TRUE(std::isfinite(s.actor_loss));
  EXPECT_DOUBLE_EQ(s.alpha, 1.0);
  EXPECT_EQ(agent.updates(), 1);
  EXPECT_NE(agent.alpha(), 1.0);
  ASSERT_EQ(agent.per_sample().td_q1.size(), 8u);
  // TD errors agree with the reported critic loss: mean_b w_b 0.5 (d1^2 + d2^2).
  double loss = 0.0;
  for (int i = 0; i < 8; ++i) {
    const double d1 = agent.per_sample().td_q1[i], d2 = agent.per_sample().td_q2[i];
    loss += b.weight[i] * 0.5 * (d1 * d1 + d2 * d2);
  }
  EXPECT_NEAR(loss / 8.0, s.critic_loss, 1e-4 * (1.0 + s.critic_loss));
  // Terminal rows do not bootstrap: y = r.
  EXPECT_NEAR(agent.per_sample().target[0], b.reward[0], 1e-5);
  EXPECT_GT(agent.update_flops(), 0.0);
}

// Double-precision forward of one MLP stored as SacAgentTesting::parameters lays it out (per
// layer: weights [in][out], then bias; ReLU between layers), reading from `at` and advancing it.
std::vector<double> mlp_forward(const std::vector<float>& flat, std::size_t& at,
                                const std::vector<int>& sizes, const std::vector<double>& input) {
  std::vector<double> x = input;
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) {
    const int in = sizes[l], out = sizes[l + 1];
    const std::size_t bias = at + std::size_t(in) * std::size_t(out);
    std::vector<double> y(std::size_t(out), 0.0);
    for (int j = 0; j < out; ++j) {
      double sum = flat[bias + std::size_t(j)];
      for (int i = 0; i < in; ++i) sum += x[std::size_t(i)] * flat[at + std::size_t(i * out + j)];
      y[std::size_t(j)] = l + 2 < sizes.size() ? std::max(0.0, sum) : sum;
    }
    at = bias + std::size_t(out);
    x = y;
  }
  return x;
}

// min over the twin networks stored back to back in `flat` of Q(obs, action).
double min_twin_q(const std::vector<float>& flat, const std::vector<int>& sizes, const float* obs,
                  int obs_dim, const std::vector<double>& action) {
  std::vector<double> input(obs, obs + obs_dim);
  input.insert(input.end(), action.begin(), action.end());
  std::size_t at = 0;
  const double q1 = mlp_forward(flat, at, sizes, input)[0];
  const double q2 = mlp_forward(flat, at, sizes, input)[0];
  EXPECT_EQ(at, flat.size());
  return std::min(q1, q2);
}

// The per-sample terms the composite priority is built from (docs/ALGORITHMS.md), recomputed
// from the networks' parameters before the step in double precision: the tanh-Gaussian actions
// from the same standard-normal draws (rows [next_obs; obs]), y from the target critics, TD(Q) from
// the critics at the stored pair, TD(Q') = min_j Q'_j(s, a) - y, the actor term
// alpha log pi(a~|s) - min_j Q_j(s, a~), and from them TD(pi) as td_priority forms it.
TEST(SacAgent, PerSampleTermsMatchAnIndependentForward) {
  constexpr int kObs = 5, kAct = 2, kB = 8;
  Rng rng(31);
  SacConfig c = small_config();
  c.target_q_on_batch = true;
  SacAgent agent(kObs, kAct, c, rng);
  // Move the critics away from their targets first, so TD(Q') differs from TD(Q).
  for (int k = 0; k < 3; ++k) {
    Batch warm = random_batch(kB, kObs, kAct, rng);
    agent.update(warm, rng);
  }
  const Batch b = random_batch(kB, kObs, kAct, rng);
  const auto actor = SacAgentTesting::parameters(agent, SacAgentTesting::Net::kActor);
  const auto critic = SacAgentTesting::parameters(agent, SacAgentTesting::Net::kCritic);
  const auto target = SacAgentTesting::parameters(agent, SacAgentTesting::Net::kTarget);
  const double alpha = agent.alpha();
  Rng noise(17);
  Rng draws = noise;
  const UpdateStats stats = agent.update(b, noise);
  EXPECT_DOUBLE_EQ(stats.alpha, alpha);
  const PerSampleTerms& t = agent.per_sample();

  std::vector<double> eps(2 * kB * kAct);
  for (double& e : eps) e = draws.normal();
  const std::vector<int> actor_sizes = {kObs, 16, 16, 2 * kAct};
  const std::vector<int> critic_sizes = {kObs + kAct, 16, 16, 1};
  // Row r of [next_obs; obs]: the squashed action and its log-probability.
  auto policy = [&](const float* obs, int row, std::vector<double>& action) {
    std::size_t at = 0;
    const std::vector<double> out =
        mlp_forward(actor, at, actor_sizes, std::vector<double>(obs, obs + kObs));
    double log_prob = -0.5 * std::log(2.0 * M_PI) * kAct;
    action.assign(kAct, 0.0);
    for (int j = 0; j < kAct; ++j) {
      const double log_std = std::clamp(out[std::size_t(kAct + j)], c.log_std_min, c.log_std_max);
      const double e = eps[std::size_t(row * kAct + j)];
      const double u = out[std::size_t(j)] + std::exp(log_std) * e;
      action[std::size_t(j)] = std::tanh(u);
      log_prob += -0.5 * e * e - log_std - std::log(1.0 - std::tanh(u) * std::tanh(u));
    }
    return log_prob;
  };
  TdPriorityConfig composite;
  composite.mode = "composite";
  for (int i = 0; i < kB; ++i) {
    const float* obs = b.obs.data() + i * kObs;
    const float* next = b.next_obs.data() + i * kObs;
    std::vector<double> a_next, a_pi;
    const double log_prob_next = policy(next, i, a_next);
    const double log_prob_pi = policy(obs, kB + i, a_pi);
    const std::vector<double> stored(b.action.begin() + i * kAct,
                                     b.action.begin() + (i + 1) * kAct);
    const double y = b.reward[i] + c.gamma * (1.0 - b.terminal[i]) *
                                       (min_twin_q(target, critic_sizes, next, kObs, a_next) -
                                        alpha * log_prob_next);
    std::vector<double> input(obs, obs + kObs);
    input.insert(input.end(), stored.begin(), stored.end());
    std::size_t at = 0;
    const double q1 = mlp_forward(critic, at, critic_sizes, input)[0];
    const double q2 = mlp_forward(critic, at, critic_sizes, input)[0];
    const double td_target = min_twin_q(target, critic_sizes, obs, kObs, stored) - y;
    const double actor_term =
        alpha * log_prob_pi - min_twin_q(critic, critic_sizes, obs, kObs, a_pi);
    const double tolerance = 1e-4 * (1.0 + std::abs(y));
    EXPECT_NEAR(t.target[i], y, tolerance) << i;
    EXPECT_NEAR(t.td_q1[i], q1 - y, tolerance) << i;
    EXPECT_NEAR(t.td_q2[i], q2 - y, tolerance) << i;
    EXPECT_NEAR(t.td_target[i], td_target, tolerance) << "TD(Q') row " << i;
    EXPECT_NEAR(t.log_prob[i], log_prob_pi, 1e-3 * (1.0 + std::abs(log_prob_pi))) << i;
    EXPECT_NEAR(t.actor_term[i], actor_term, 1e-3 * (1.0 + std::abs(actor_term))) << i;
    // The composite priority of this row from the reference terms.
    const double td_pi = -actor_term - std::min(q1, q2);
    const double expected = composite.eta * 0.5 * (std::abs(q1 - y) + std::abs(q2 - y)) +
                            composite.sigma * std::abs(td_target) + composite.phi * std::abs(td_pi);
    const TdTerms row{&t.td_q1[i], &t.td_q2[i], &t.target[i], &t.td_target[i], &t.actor_term[i]};
    float delta = 0.0f;
    td_priority(row, 1, composite, &delta);
    EXPECT_NEAR(delta, expected, 2e-3 * (1.0 + expected)) << i;
  }
  // TD(Q') is a term of its own: the critics moved, their targets lag.
  double differs = 0.0;
  for (int i = 0; i < kB; ++i) {
    differs =
        std::max(differs, double(std::abs(t.td_target[i] - std::min(t.td_q1[i], t.td_q2[i]))));
  }
  EXPECT_GT(differs, 1e-4);
}

TEST(SacAgent, LogProbMatchesNumericDensityOfSquashedGaussian) {
  Rng rng(2);
  SacConfig c = small_config();
  SacAgent agent(4, 2, c, rng);
  Batch b = random_batch(8, 4, 2, rng);
  const MlpWeights w = agent.actor_weights();
  Rng noise(77);
  Rng noise_copy = noise;
  agent.update(b, noise);
  // The update draws 2B x A normals: rows [0, B) for next_obs, [B, 2B) for obs.
  std::vector<double> eps(2 * 8 * 2);
  for (auto& e : eps) e = noise_copy.normal();
  for (int i = 0; i < 8; ++i) {
    const auto out = actor_reference(w, b.obs.data() + i * 4);
    double log_prob = 0.0;
    for (int j = 0; j < 2; ++j) {
      const double mean = out[j];
      const double log_std = std::clamp(out[2 + j], c.log_std_min, c.log_std_max);
      const double sd = std::exp(log_std);
      const double u = mean + sd * eps[(8 + i) * 2 + j];
      const double a = std::tanh(u);
      // Density of a = tanh(u): N(atanh(a); mean, sd) / |da/du|, da/du by central differences.
      const double h = 1e-6;
      const double dadu = (std::tanh(u + h) - std::tanh(u - h)) / (2 * h);
      const double z = (std::atanh(a) - mean) / sd;
      log_prob += -0.5 * z * z - std::log(sd) - 0.5 * std::log(2 * M_PI) - std::log(dadu);
    }
    EXPECT_NEAR(agent.per_sample().log_prob[i], log_prob, 2e-3 * (1.0 + std::abs(log_prob))) << i;
  }
}

TEST(SacAgent, LogProbStaysFiniteForSaturatedActions) {
  Rng rng(3);
  SacAgent agent(3, 1, small_config(), rng);
  // Scale the last actor layer so |mean| is huge: tanh saturates to exactly +-1 in float.
  auto p = SacAgentTesting::parameters(agent, SacAgentTesting::Net::kActor);
  const std::size_t last = p.size() - (16 * 2 + 2);
  for (std::size_t i = last; i < p.size(); ++i) p[i] *= 1000.0f;
  SacAgentTesting::set_parameters(agent, SacAgentTesting::Net::kActor, p);
  Batch b = random_batch(8, 3, 1, rng);
  const UpdateStats s = agent.update(b, rng);
  EXPECT_TRUE(std::isfinite(s.entropy));
  for (float lp : agent.per_sample().log_prob) EXPECT_TRUE(std::isfinite(lp));
}

// Central finite differences of the losses against the hand-written backward; with
// `critic_layer_norm` the critics' LayerNorm gains and biases are moved off 1 and 0 first.
void check_gradients_by_finite_differences(bool critic_layer_norm) {
  Rng rng(4);
  SacConfig c = small_config();
  c.hidden = {12, 10};
  c.critic_layer_norm = critic_layer_norm;
  SacAgent agent(4, 2, c, rng);
  if (critic_layer_norm) {
    auto critic = SacAgentTesting::parameters(agent, SacAgentTesting::Net::kCritic);
    Rng jitter(3);
    for (auto& x : critic) x += static_cast<float>(jitter.uniform(-0.3, 0.3));
    SacAgentTesting::set_parameters(agent, SacAgentTesting::Net::kCritic, critic);
    SacAgentTesting::set_parameters(agent, SacAgentTesting::Net::kTarget, critic);
  }
  // Targets differ from the critics so the critic loss has a real target term.
  auto target = SacAgentTesting::parameters(agent, SacAgentTesting::Net::kTarget);
  for (auto& x : target) x *= 0.7f;
  SacAgentTesting::set_parameters(agent, SacAgentTesting::Net::kTarget, target);
  Batch b = random_batch(8, 4, 2, rng);
  const Rng noise(11);
  Rng n0 = noise;
  const auto g = SacAgentTesting::gradients(agent, b, n0);

  auto check = [&](SacAgentTesting::Net net, const std::vector<float>& grad, bool actor_loss) {
    auto p = SacAgentTesting::parameters(agent, net);
    ASSERT_EQ(p.size(), grad.size());
    Rng pick(5);
    int checked = 0;
    double worst = 0.0;
    for (int trial = 0; trial < 40; ++trial) {
      const std::size_t i = pick.below(p.size());
      const float saved = p[i];
      const float h = 1e-3f;  // small enough to stay clear of ReLU and min() kinks
      double loss[2];
      for (int side = 0; side < 2; ++side) {
        p[i] = saved + (side == 0 ? h : -h);
        SacAgentTesting::set_parameters(agent, net, p);
        Rng n = noise;
        const auto gi = SacAgentTesting::gradients(agent, b, n);
        loss[side] = actor_loss ? gi.actor_loss : gi.critic_loss;
      }
      p[i] = saved;
      SacAgentTesting::set_parameters(agent, net, p);
      const double numeric = (loss[0] - loss[1]) / (2.0 * h);
      const double err =
          std::abs(numeric - grad[i]) / (1e-2 + std::abs(numeric) + std::abs(grad[i]));
      if (err > 0.02) {
        ADD_FAILURE() << (actor_loss ? "actor" : "critic") << " param " << i << ": numeric "
                      << numeric << " analytic " << grad[i];
      }
      worst = std::max(worst, err);
      ++checked;
    }
    EXPECT_LT(worst, 0.05) << "checked " << checked;
  };
  check(SacAgentTesting::Net::kCritic, g.critic, false);
  check(SacAgentTesting::Net::kActor, g.actor, true);
}

TEST(SacAgent, GradientsMatchFiniteDifferences) {
  check_gradients_by_finite_differences(false);
}

// Linear -> LayerNorm -> ReLU critics: the critic gradients (gains and biases included) and the
// actor's gradient through the critics' LayerNorms.
TEST(SacAgent, GradientsMatchFiniteDifferencesWithCriticLayerNorm) {
  check_gradients_by_finite_differences(true);
}

TEST(SacAgent, CriticLayerNormAddsGainAndBiasPerHiddenUnitAndLeavesTheActorAlone) {
  SacConfig c = small_config();
  c.hidden = {12, 10};
  Rng r1(30), r2(30);
  SacAgent plain(4, 2, c, r1);
  c.critic_layer_norm = true;
  SacAgent normed(4, 2, c, r2);
  const auto p = SacAgentTesting::parameters(plain, SacAgentTesting::Net::kCritic);
  const auto n = SacAgentTesting::parameters(normed, SacAgentTesting::Net::kCritic);
  // Per critic: (6*12 + 12) + (12*10 + 10) + (10 + 1) Linear parameters, 2 * (12 + 10) norm ones.
  ASSERT_EQ(p.size(), 2u * (84 + 130 + 11));
  ASSERT_EQ(n.size(), p.size() + 2u * 2 * (12 + 10));
  // Layout per layer: weights, bias, then gain (1) and bias (0); Linear weights as the plain ones.
  std::size_t at_p = 0, at_n = 0;
  for (int k = 0; k < 2; ++k) {
    for (auto [in, out, hidden] : {std::tuple{6, 12, true}, {12, 10, true}, {10, 1, false}}) {
      for (int i = 0; i < in * out + out; ++i) EXPECT_EQ(n[at_n++], p[at_p++]);
      if (hidden) {
        for (int i = 0; i < out; ++i) EXPECT_EQ(n[at_n++], 1.0f);
        for (int i = 0; i < out; ++i) EXPECT_EQ(n[at_n++], 0.0f);
      }
    }
  }
  EXPECT_EQ(SacAgentTesting::parameters(normed, SacAgentTesting::Net::kTarget), n);
  // The actor (and so the exported policy) is the plain one.
  EXPECT_EQ(plain.actor_weights().weight, normed.actor_weights().weight);
  EXPECT_EQ(plain.actor_weights().sizes, normed.actor_weights().sizes);
}

TEST(SacAgent, CriticLayerNormStateRoundTripsAndIsRefusedByAPlainConfig) {
  SacConfig c = small_config();
  c.critic_layer_norm = true;
  Rng rng(31);
  SacAgent a(3, 2, c, rng);
  const Batch b = random_batch(8, 3, 2, rng);
  a.update(b, rng);
  std::vector<char> state;
  a.save(state);
  Rng other(32);
  SacAgent copy(3, 2, c, other);
  copy.load(state.data(), state.size(), "normed.bin");
  Rng n1(33), n2(33);
  const UpdateStats s1 = a.update(b, n1), s2 = copy.update(b, n2);
  EXPECT_EQ(s1.critic_loss, s2.critic_loss);
  EXPECT_EQ(SacAgentTesting::parameters(a, SacAgentTesting::Net::kCritic),
            SacAgentTesting::parameters(copy, SacAgentTesting::Net::kCritic));
  EXPECT_EQ(SacAgentTesting::parameters(a, SacAgentTesting::Net::kTarget),
            SacAgentTesting::parameters(copy, SacAgentTesting::Net::kTarget));
  // Either direction between a layer-norm and a plain config fails naming the key and the file.
  SacAgent plain(3, 2, small_config(), other);
  std::vector<char> plain_state;
  plain.save(plain_state);
  for (auto [agent, data, name] :
       {std::tuple{&plain, &state, "normed.bin"}, std::tuple{&copy, &plain_state, "plain.bin"}}) {
    try {
      agent->load(data->data(), data->size(), name);
      ADD_FAILURE() << "loaded " << name << " into an agent of the other critic_layer_norm";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("sac.critic_layer_norm"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
}

TEST(SacAgent, SeparateActorBatchSplitsTheLosses) {
  Rng rng(21);
  SacConfig c = small_config();
  c.actor_uses_weights = true;
  SacAgent agent(5, 2, c, rng);
  const Batch critic_batch = random_batch(8, 5, 2, rng);
  const Batch actor_batch = random_batch(8, 5, 2, rng);
  const Rng noise(9);
  Rng n0 = noise, n1 = noise, n2 = noise;
  const auto split = SacAgentTesting::gradients(agent, critic_batch, actor_batch, n0);
  const auto critic_only = SacAgentTesting::gradients(agent, critic_batch, n1);
  const auto actor_only = SacAgentTesting::gradients(agent, actor_batch, n2);
  // The critic loss and its gradients come from the critic batch alone, the actor loss and its
  // gradients (IS weights included) from the actor batch alone.
  EXPECT_DOUBLE_EQ(split.critic_loss, critic_only.critic_loss);
  EXPECT_NEAR(split.actor_loss, actor_only.actor_loss, 1e-6 * (1.0 + std::abs(split.actor_loss)));
  EXPECT_NE(split.actor_loss, critic_only.actor_loss);
  ASSERT_EQ(split.critic.size(), critic_only.critic.size());
  for (std::size_t i = 0; i < split.critic.size(); ++i) {
    ASSERT_NEAR(split.critic[i], critic_only.critic[i], 1e-6) << i;
  }
  ASSERT_EQ(split.actor.size(), actor_only.actor.size());
  double differs = 0.0;
  for (std::size_t i = 0; i < split.actor.size(); ++i) {
    ASSERT_NEAR(split.actor[i], actor_only.actor[i], 1e-5 * (1.0 + std::abs(actor_only.actor[i])))
        << i;
    differs = std::max(differs, double(std::abs(split.actor[i] - critic_only.actor[i])));
  }
  EXPECT_GT(differs, 1e-4);  // the actor batch really changed the actor gradient
  // A full step on the two batches reports the actor terms of the actor batch.
  Rng n3 = noise;
  agent.update(critic_batch, actor_batch, n3);
  EXPECT_EQ(agent.updates(), 1);
  EXPECT_TRUE(std::isfinite(agent.per_sample().actor_term[0]));
}

// Six updates of the default network options (no critic layer norm) on fixed batches and noise:
// losses, mean Q and parameter sums recorded from the code before sac.critic_layer_norm existed.
// The tolerance only absorbs another sgemm kernel's summation order; the same build was checked
// bit for bit (episodes.csv of a Pendulum run, docs/BENCHMARKS.md).
TEST(SacAgent, UpdatesWithoutCriticLayerNormMatchRecordedValues) {
  Rng rng(21);
  SacAgent agent(5, 2, small_config(), rng);
  std::vector<double> seen;
  for (int u = 0; u < 6; ++u) {
    const Batch b = random_batch(8, 5, 2, rng);
    const UpdateStats s = agent.update(b, rng);
    seen.insert(seen.end(), {s.critic_loss, s.actor_loss, s.q_mean, s.alpha});
  }
  for (auto net : {SacAgentTesting::Net::kActor, SacAgentTesting::Net::kCritic,
                   SacAgentTesting::Net::kTarget}) {
    double sum = 0.0, abs_sum = 0.0;
    for (float p : SacAgentTesting::parameters(agent, net)) {
      sum += p;
      abs_sum += std::abs(p);
    }
    seen.push_back(sum);
    seen.push_back(abs_sum);
  }
  const std::vector<double> recorded = {1.030838609,  -1.157788396,  -0.28246665,   1,
                                        1.350266218,  -0.6441729069, -0.2864608765, 0.999700045,
                                        0.5385060906, -0.8575355411, -0.2823279202, 0.999402225,
                                        0.7499887943, -0.9679614305, -0.266633898,  0.9991039774,
                                        0.5772659779, -0.9923806787, -0.2940466106, 0.9988052328,
                                        0.8520198464, -0.9805348516, -0.2856746614, 0.9985059578,
                                        -2.179287656, 59.83743133,   -1.415478547,  122.4053542,
                                        -1.342316236, 122.4950037};
  ASSERT_EQ(seen.size(), recorded.size());
  for (std::size_t i = 0; i < seen.size(); ++i) {
    EXPECT_NEAR(seen[i], recorded[i], 2e-5 * (1.0 + std::abs(recorded[i]))) << "value " << i;
  }
}

// The fused CPU update (element-wise work as loops, products through nn's BLAS path) against the
// update written with ATen operators (the CUDA path): losses, per-sample terms and gradients to
// float rounding; the parameters after five steps to a few Adam steps of 3e-4 (Adam's normalized
// step turns the rounding of a near-zero gradient into up to one learning rate). With and without
// critic layer norm, with a separate actor batch and target Q on the batch.
TEST(SacAgent, FusedCpuUpdateMatchesTheAtenUpdate) {
  for (bool layer_norm : {false, true}) {
    SacConfig c = small_config();
    c.hidden = {24, 16};
    c.critic_layer_norm = layer_norm;
    c.target_q_on_batch = true;
    c.actor_uses_weights = true;
    std::vector<double> scalars[2];
    std::vector<std::vector<float>> terms[2], params[2];
    SacAgentTesting::Gradients grads[2];
    for (int path = 0; path < 2; ++path) {
      SacAgentTesting::use_blas_path(path == 1);
      Rng rng(50);
      SacAgent agent(7, 3, c, rng);
      const Batch first = random_batch(8, 7, 3, rng), first_actor = random_batch(8, 7, 3, rng);
      Rng noise(51);
      grads[path] = SacAgentTesting::gradients(agent, first, first_actor, noise);
      for (int u = 0; u < 5; ++u) {
        const Batch b = random_batch(8, 7, 3, rng);
        const Batch actor_batch = random_batch(8, 7, 3, rng);
        const UpdateStats s = u % 2 == 0 ? agent.update(b, rng) : agent.update(b, actor_batch, rng);
        scalars[path].insert(scalars[path].end(), {s.critic_loss, s.actor_loss, s.alpha_loss,
                                                   s.alpha, s.entropy, s.q_mean});
        const PerSampleTerms& t = agent.per_sample();
        for (const auto* v :
             {&t.td_q1, &t.td_q2, &t.target, &t.td_target, &t.actor_term, &t.log_prob}) {
          terms[path].push_back(*v);
        }
      }
      for (auto net : {SacAgentTesting::Net::kActor, SacAgentTesting::Net::kCritic,
                       SacAgentTesting::Net::kTarget}) {
        params[path].push_back(SacAgentTesting::parameters(agent, net));
      }
    }
    SacAgentTesting::use_blas_path(true);
    const std::string where = layer_norm ? "with layer norm" : "plain";
    EXPECT_NEAR(grads[0].critic_loss, grads[1].critic_loss, 1e-5 * (1 + grads[0].critic_loss));
    EXPECT_NEAR(grads[0].actor_loss, grads[1].actor_loss,
                1e-5 * (1 + std::abs(grads[0].actor_loss)));
    for (auto member : {&SacAgentTesting::Gradients::critic, &SacAgentTesting::Gradients::actor}) {
      const auto& g0 = grads[0].*member;
      const auto& g1 = grads[1].*member;
      ASSERT_EQ(g0.size(), g1.size());
      float scale = 0.0f;
      for (float g : g0) scale = std::max(scale, std::abs(g));
      for (std::size_t i = 0; i < g0.size(); ++i) {
        EXPECT_NEAR(g0[i], g1[i], 1e-5f * scale + 1e-7f) << where << ", gradient " << i;
      }
    }
    ASSERT_EQ(scalars[0].size(), scalars[1].size());
    for (std::size_t i = 0; i < scalars[0].size(); ++i) {
      EXPECT_NEAR(scalars[0][i], scalars[1][i], 1e-4 * (1 + std::abs(scalars[0][i])))
          << where << ", scalar " << i;
    }
    for (std::size_t a = 0; a < terms[0].size(); ++a) {
      for (std::size_t i = 0; i < terms[0][a].size(); ++i) {
        EXPECT_NEAR(terms[0][a][i], terms[1][a][i], 1e-4 * (1 + std::abs(terms[0][a][i])))
            << where << ", term array " << a << " row " << i;
      }
    }
    for (std::size_t a = 0; a < params[0].size(); ++a) {
      for (std::size_t i = 0; i < params[0][a].size(); ++i) {
        EXPECT_NEAR(params[0][a][i], params[1][a][i], 2e-3) << where << ", net " << a << " " << i;
      }
    }
  }
}

// Heap allocations in 6 updates (plain and with a separate actor batch) of a 2 x 64 agent, after
// two warm-up updates.
long allocations_in_six_updates(bool target_q_on_batch, bool critic_layer_norm) {
  SacConfig c = small_config();
  c.hidden = {64, 64};
  c.batch_size = 32;
  c.target_q_on_batch = target_q_on_batch;
  c.critic_layer_norm = critic_layer_norm;
  Rng rng(80);
  SacAgent agent(12, 2, c, rng);
  const Batch b = random_batch(32, 12, 2, rng), actor_batch = random_batch(32, 12, 2, rng);
  agent.update(b, rng);
  agent.update(b, actor_batch, rng);
  g_allocations = 0;
  g_count_allocations = true;
  for (int u = 0; u < 3; ++u) {
    agent.update(b, rng);
    agent.update(b, actor_batch, rng);
  }
  g_count_allocations = false;
  return g_allocations.load();
}

// The CPU update allocates nothing once the agent exists (small nets, where an allocation per
// operator was a visible share of the update): every buffer is made in the constructor. Plain
// critics, target Q on the batch, and critic layer norm.
TEST(SacAgent, CpuUpdateAllocatesNothing) {
  if (!SACNAV_COUNT_ALLOCATIONS) GTEST_SKIP() << "allocation counting needs glibc, no sanitizer";
  for (auto [target_q, layer_norm] : {std::pair{false, false}, {true, false}, {false, true}}) {
    EXPECT_EQ(allocations_in_six_updates(target_q, layer_norm), 0)
        << "allocations in 6 updates, target_q_on_batch " << target_q << ", critic_layer_norm "
        << layer_norm;
  }
  // The counter counts: the ATen update allocates its temporaries.
  SacAgentTesting::use_blas_path(false);
  Rng rng(81);
  SacAgent agent(12, 2, small_config(), rng);
  const Batch b = random_batch(8, 12, 2, rng);
  agent.update(b, rng);
  g_allocations = 0;
  g_count_allocations = true;
  agent.update(b, rng);
  g_count_allocations = false;
  SacAgentTesting::use_blas_path(true);
  EXPECT_GT(g_allocations.load(), 50);
}

// The two-thread update (set_learner_threads(2): the twin critics, the actor's row halves and
// the two Adam steps on two threads) gives the bits of the one-thread update: the same products
// on the same rows, element-wise work unchanged, the second critic's dL_pi/da added after the
// join as sgemm's beta = 1 adds it. Plain and layer-norm critics, target Q on the batch, a
// separate actor batch, and the generalist's sizes (113 inputs, 2 x 256, batch 128).
// sac_agent_openmp_blas (tests/rl/learner.cmake) runs the two-thread tests again on Debian's OpenMP
// build of OpenBLAS and sets SACNAV_EXPECT_BLAS=openblas-openmp: this test then checks that the
// library really is the one loaded (the run would otherwise prove nothing).
TEST(LearnerThreads, RunsOnTheBlasTheEnvironmentNames) {
  const char* expected = std::getenv("SACNAV_EXPECT_BLAS");
  if (expected == nullptr) return;
  EXPECT_EQ(learner_threading().rfind(expected, 0), 0u) << learner_threading();
}

TEST(SacAgent, TwoThreadUpdateGivesTheBitsOfOneThread) {
  struct Case {
    int obs, batch;
    std::vector<int> hidden;
    bool layer_norm, target_q;
  };
  for (const Case& k : {Case{7, 16, {24, 16}, false, false}, Case{12, 32, {64, 64}, true, true},
                        Case{113, 128, {256, 256}, false, false}}) {
    SacConfig c = small_config();
    c.hidden = k.hidden;
    c.batch_size = k.batch;
    c.critic_layer_norm = k.layer_norm;
    c.target_q_on_batch = k.target_q;
    c.actor_uses_weights = true;
    std::vector<double> scalars[2];
    std::vector<std::vector<float>> terms[2], params[2];
    for (int threads = 1; threads <= 2; ++threads) {
      nn::set_pair_threads(threads == 2);
      Rng rng(60);
      SacAgent agent(k.obs, 2, c, rng);
      for (int u = 0; u < 4; ++u) {
        const Batch b = random_batch(k.batch, k.obs, 2, rng);
        const Batch actor_batch = random_batch(k.batch, k.obs, 2, rng);
        const UpdateStats s = u % 2 == 0 ? agent.update(b, rng) : agent.update(b, actor_batch, rng);
        scalars[threads - 1].insert(scalars[threads - 1].end(),
                                    {s.critic_loss, s.actor_loss, s.alpha_loss, s.q_mean});
        const PerSampleTerms& t = agent.per_sample();
        for (const auto* v : {&t.td_q1, &t.td_q2, &t.target, &t.actor_term, &t.log_prob}) {
          terms[threads - 1].push_back(*v);
        }
      }
      for (auto net : {SacAgentTesting::Net::kActor, SacAgentTesting::Net::kCritic,
                       SacAgentTesting::Net::kTarget}) {
        params[threads - 1].push_back(SacAgentTesting::parameters(agent, net));
      }
    }
    nn::set_pair_threads(false);
    const std::string where = "obs " + std::to_string(k.obs) + ", hidden " +
                              std::to_string(k.hidden[0]) + ", batch " + std::to_string(k.batch);
    EXPECT_EQ(scalars[0], scalars[1]) << where;
    EXPECT_EQ(terms[0], terms[1]) << where;
    ASSERT_EQ(params[0].size(), params[1].size());
    for (std::size_t a = 0; a < params[0].size(); ++a) {
      EXPECT_EQ(params[0][a], params[1][a]) << where << ", net " << a;
    }
  }
}

// The two-thread update allocates nothing per update either (the worker and its buffer are made
// by the first update).
TEST(SacAgent, TwoThreadUpdateAllocatesNothing) {
  if (!SACNAV_COUNT_ALLOCATIONS) GTEST_SKIP() << "allocation counting needs glibc, no sanitizer";
  nn::set_pair_threads(true);
  const long allocations = allocations_in_six_updates(false, false);
  nn::set_pair_threads(false);
  EXPECT_EQ(allocations, 0) << "allocations in 6 two-thread updates";
}

// set_learner_threads(2) turns the two-thread update on (and says so); 1 turns it off.
TEST(SacAgent, TwoLearnerThreadsSelectTheTwoThreadUpdate) {
  set_learner_threads(2);
  EXPECT_TRUE(nn::pair_threads());
  EXPECT_NE(learner_threading().find("update on 2 threads"), std::string::npos)
      << learner_threading();
  set_learner_threads(1);
  EXPECT_FALSE(nn::pair_threads());
  EXPECT_EQ(learner_threading().find("update on 2 threads"), std::string::npos);
  set_learner_threads(2);
  set_learner_threads_blas_only(2);  // the benchmark's comparison: products on OpenBLAS's pool
  EXPECT_FALSE(nn::pair_threads());
  set_learner_threads(1);
}

TEST(SacAgent, TargetsMoveByPolyakAverage) {
  Rng rng(6);
  SacConfig c = small_config();
  c.tau = 0.1;
  SacAgent agent(3, 2, c, rng);
  const auto target_before = SacAgentTesting::parameters(agent, SacAgentTesting::Net::kTarget);
  EXPECT_EQ(target_before, SacAgentTesting::parameters(agent, SacAgentTesting::Net::kCritic));
  Batch b = random_batch(8, 3, 2, rng);
  agent.update(b, rng);
  const auto critic_after = SacAgentTesting::parameters(agent, SacAgentTesting::Net::kCritic);
  const auto target_after = SacAgentTesting::parameters(agent, SacAgentTesting::Net::kTarget);
  double moved = 0.0;
  for (std::size_t i = 0; i < target_after.size(); ++i) {
    EXPECT_NEAR(target_after[i], 0.9 * target_before[i] + 0.1 * critic_after[i], 1e-6);
    moved += std::abs(critic_after[i] - target_before[i]);
  }
  EXPECT_GT(moved, 0.0);
}

TEST(SacAgent, SaveLoadResumesBitIdentically) {
  Rng rng(7);
  SacAgent a(3, 2, small_config(), rng);
  Batch b = random_batch(8, 3, 2, rng);
  Rng noise(9);
  a.update(b, noise);
  std::vector<char> state;
  a.save(state);
  Rng other(99);
  SacAgent c(3, 2, small_config(), other);
  c.load(state.data(), state.size(), "state");
  Rng n1 = noise, n2 = noise;
  const UpdateStats s1 = a.update(b, n1);
  const UpdateStats s2 = c.update(b, n2);
  EXPECT_EQ(s1.critic_loss, s2.critic_loss);
  EXPECT_EQ(s1.actor_loss, s2.actor_loss);
  EXPECT_EQ(s1.alpha, s2.alpha);
  EXPECT_EQ(SacAgentTesting::parameters(a, SacAgentTesting::Net::kActor),
            SacAgentTesting::parameters(c, SacAgentTesting::Net::kActor));
}

TEST(SacAgent, LoadRejectsTruncatedAndForeignState) {
  Rng rng(8);
  SacAgent a(3, 2, small_config(), rng);
  std::vector<char> state;
  a.save(state);
  EXPECT_THROW(a.load(state.data(), state.size() / 2, "half"), InputError);
  std::vector<char> junk(state.size(), 'x');
  EXPECT_THROW(a.load(junk.data(), junk.size(), "junk"), InputError);
  SacConfig bigger = small_config();
  bigger.hidden = {32, 16};
  SacAgent d(3, 2, bigger, rng);
  try {
    d.load(state.data(), state.size(), "other.bin");
    FAIL() << "loaded a state of another shape";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("other.bin"), std::string::npos);
  }
}

TEST(SacAgent, ExportedPolicyMatchesDeterministicAct) {
  Rng rng(10);
  SacAgent agent(12, 2, small_config(), rng);
  PolicyFile file;
  file.actor = agent.actor_weights();
  MlpPolicy policy(file);
  float obs[12];
  for (float& o : obs) o = static_cast<float>(rng.uniform(0, 1));
  float from_agent[2], from_policy[2];
  agent.act(obs, from_agent, true, rng);
  policy.act_normalized(obs, from_policy);
  EXPECT_NEAR(from_agent[0], from_policy[0], 1e-5);
  EXPECT_NEAR(from_agent[1], from_policy[1], 1e-5);
  float sampled[2];
  agent.act(obs, sampled, false, rng);
  EXPECT_LE(std::abs(sampled[0]), 1.0f);
}

// One forward for N observations: the actions of N act() calls (to rounding), the same noise
// stream (the generators end in the same state), and N = 1 and a larger N after a smaller one.
TEST(SacAgent, ActBatchMatchesOneActPerObservation) {
  Rng rng(60);
  SacAgent agent(9, 2, small_config(), rng);
  const Batch b = random_batch(8, 9, 2, rng);
  agent.update(b, rng);
  for (int rows : {5, 1, 16}) {
    std::vector<float> obs(static_cast<std::size_t>(rows) * 9);
    for (float& x : obs) x = static_cast<float>(rng.uniform(-1, 1));
    for (bool deterministic : {true, false}) {
      Rng r1(70 + rows), r2(70 + rows);
      std::vector<float> batched(static_cast<std::size_t>(rows) * 2), single(batched.size());
      agent.act_batch(obs.data(), rows, batched.data(), deterministic, r1);
      for (int i = 0; i < rows; ++i) {
        agent.act(obs.data() + static_cast<std::size_t>(i) * 9, single.data() + 2 * i,
                  deterministic, r2);
      }
      for (std::size_t i = 0; i < batched.size(); ++i) {
        EXPECT_NEAR(batched[i], single[i], 2e-6) << "rows " << rows << " entry " << i;
        EXPECT_LE(std::abs(batched[i]), 1.0f);
      }
      EXPECT_EQ(r1.uniform(0, 1), r2.uniform(0, 1)) << "noise streams diverged";
    }
  }
}

// On two threads act_batch splits the rows: the actions of act() per observation to rounding, the
// same noise stream, and the same bits on every call (odd row counts give the worker the extra
// row).
TEST(SacAgent, ActBatchOnTwoThreadsMatchesOneActPerObservation) {
  Rng rng(61);
  SacAgent agent(9, 2, small_config(), rng);
  const Batch b = random_batch(8, 9, 2, rng);
  agent.update(b, rng);
  nn::set_pair_threads(true);
  for (int rows : {3, 4, 17, 16}) {
    const long tasks_before = SacAgentTesting::worker_tasks(agent);
    std::vector<float> obs(static_cast<std::size_t>(rows) * 9);
    for (float& x : obs) x = static_cast<float>(rng.uniform(-1, 1));
    for (bool deterministic : {true, false}) {
      Rng r1(80 + rows), r2(80 + rows), r3(80 + rows);
      std::vector<float> batched(static_cast<std::size_t>(rows) * 2), again(batched.size()),
          single(batched.size());
      agent.act_batch(obs.data(), rows, batched.data(), deterministic, r1);
      agent.act_batch(obs.data(), rows, again.data(), deterministic, r3);
      for (int i = 0; i < rows; ++i) {
        agent.act(obs.data() + static_cast<std::size_t>(i) * 9, single.data() + 2 * i,
                  deterministic, r2);
      }
      for (std::size_t i = 0; i < batched.size(); ++i) {
        EXPECT_NEAR(batched[i], single[i], 2e-6) << "rows " << rows << " entry " << i;
        EXPECT_EQ(batched[i], again[i]) << "rows " << rows << " entry " << i;
      }
      EXPECT_EQ(r1.uniform(0, 1), r2.uniform(0, 1)) << "noise streams diverged";
    }
    // Two calls per setting split from 4 rows on; 3 rows stay on one thread.
    EXPECT_EQ(SacAgentTesting::worker_tasks(agent) - tasks_before, rows >= 4 ? 4 : 0) << rows;
  }
  // A net whose half batch passes 2^20 multiply-adds per layer splits each hidden layer's units
  // instead (one worker task per hidden layer), with the same actions and noise stream.
  SacConfig wide = small_config();
  wide.hidden = {512, 512};
  SacAgent big(9, 2, wide, rng);
  big.update(random_batch(8, 9, 2, rng), rng);
  for (int rows : {16, 11}) {
    std::vector<float> obs(static_cast<std::size_t>(rows) * 9);
    for (float& x : obs) x = static_cast<float>(rng.uniform(-1, 1));
    for (bool deterministic : {true, false}) {
      const long tasks_before = SacAgentTesting::worker_tasks(big);
      Rng r1(90 + rows), r2(90 + rows), r3(90 + rows);
      std::vector<float> batched(static_cast<std::size_t>(rows) * 2), again(batched.size()),
          single(batched.size());
      big.act_batch(obs.data(), rows, batched.data(), deterministic, r1);
      EXPECT_EQ(SacAgentTesting::worker_tasks(big) - tasks_before, 2) << rows;
      big.act_batch(obs.data(), rows, again.data(), deterministic, r3);
      for (int i = 0; i < rows; ++i) {
        big.act(obs.data() + static_cast<std::size_t>(i) * 9, single.data() + 2 * i, deterministic,
                r2);
      }
      for (std::size_t i = 0; i < batched.size(); ++i) {
        EXPECT_NEAR(batched[i], single[i], 2e-6) << "rows " << rows << " entry " << i;
        EXPECT_EQ(batched[i], again[i]) << "rows " << rows << " entry " << i;
      }
      EXPECT_EQ(r1.uniform(0, 1), r2.uniform(0, 1)) << "noise streams diverged";
    }
  }
  nn::set_pair_threads(false);
  // One thread: no worker, the same actions as the two-thread unit split.
  std::vector<float> obs(16 * 9, 0.25f), one(32), two(32);
  Rng ra(5), rb(5);
  const long tasks_before = SacAgentTesting::worker_tasks(big);
  big.act_batch(obs.data(), 16, one.data(), true, ra);
  EXPECT_EQ(SacAgentTesting::worker_tasks(big), tasks_before);
  nn::set_pair_threads(true);
  big.act_batch(obs.data(), 16, two.data(), true, rb);
  nn::set_pair_threads(false);
  for (int i = 0; i < 32; ++i) EXPECT_NEAR(one[i], two[i], 2e-6) << i;
}

TEST(SacConfig, RejectsBadValuesAndParsesHidden) {
  SacConfig c;
  c.gamma = 1.5;
  EXPECT_THROW(validate_sac_config(c, "x.yaml"), InputError);
  c = SacConfig{};
  c.hidden = {};
  EXPECT_THROW(validate_sac_config(c, "x.yaml"), InputError);
  EXPECT_EQ(parse_hidden_sizes("256,256", "--hidden"), (std::vector<int>{256, 256}));
  EXPECT_THROW(parse_hidden_sizes("256,,3", "--hidden"), InputError);
  EXPECT_THROW(parse_hidden_sizes("256x", "--hidden"), InputError);
  EXPECT_THROW(parse_hidden_sizes("0", "--hidden"), InputError);
  const SacConfig paper;
  EXPECT_EQ(paper.hidden, (std::vector<int>{512, 512, 512}));
  EXPECT_EQ(paper.batch_size, 256);
  EXPECT_DOUBLE_EQ(paper.gamma, 0.99);
  EXPECT_DOUBLE_EQ(paper.actor_lr, 3e-4);
  EXPECT_DOUBLE_EQ(paper.critic_lr, 3e-4);
  const SacConfig round = config_from_yaml_text<SacConfig>(config_to_yaml(paper), "round");
  EXPECT_EQ(round.hidden, paper.hidden);
  EXPECT_EQ(round.tau, paper.tau);
}

TEST(SacAgent, NanLossThrowsAndLeavesParametersUntouched) {
  Rng rng(14);
  SacAgent agent(3, 2, small_config(), rng);
  Batch b = random_batch(8, 3, 2, rng);
  b.reward[2] = std::nanf("");
  const auto before = SacAgentTesting::parameters(agent, SacAgentTesting::Net::kCritic);
  EXPECT_THROW(agent.update(b, rng), NumericalError);
  EXPECT_EQ(before, SacAgentTesting::parameters(agent, SacAgentTesting::Net::kCritic));
  EXPECT_EQ(agent.updates(), 0);
}

TEST(SacAgent, RejectsUnknownDevice) {
  Rng rng(1);
  EXPECT_THROW(SacAgent(3, 2, small_config(), rng, "tpu"), InputError);
}

// Learning must work: a contextual bandit (optimal action 0.8 s) and a 1-D reach task that needs
// bootstrapping. Both fail if any gradient sign, target or squashing step is wrong.
TEST(SacLearning, ContextualBanditFindsOptimalAction) {
  set_learner_threads(1);
  Rng rng(12);
  SacConfig c;
  c.hidden = {32, 32};
  c.batch_size = 64;
  c.actor_lr = c.critic_lr = c.alpha_lr = 3e-3;
  c.initial_alpha = 0.1;
  SacAgent agent(1, 1, c, rng);
  Batch b(64, 1, 1);
  for (int it = 0; it < 1500; ++it) {
    for (int i = 0; i < 64; ++i) {
      const float s = static_cast<float>(rng.uniform(-1, 1));
      const float a = static_cast<float>(rng.uniform(-1, 1));
      b.obs[i] = s;
      b.next_obs[i] = s;
      b.action[i] = a;
      b.reward[i] = -4.0f * (a - 0.8f * s) * (a - 0.8f * s);
      b.terminal[i] = 1.0f;
      b.weight[i] = 1.0f;
    }
    agent.update(b, rng);
  }
  for (float s : {-0.75f, 0.0f, 0.6f}) {
    float a;
    agent.act(&s, &a, true, rng);
    EXPECT_NEAR(a, 0.8f * s, 0.12f) << "s = " << s;
  }
}

void learn_reach_task(bool critic_layer_norm) {
  set_learner_threads(1);
  Rng rng(13);
  SacConfig c;
  c.critic_layer_norm = critic_layer_norm;
  c.hidden = {32, 32};
  c.batch_size = 64;
  c.gamma = 0.9;
  c.actor_lr = c.critic_lr = c.alpha_lr = 2e-3;
  c.initial_alpha = 0.05;
  SacAgent agent(1, 1, c, rng);
  // Transitions x' = clip(x + 0.25 a), reward 1 only when x' lands within 0.1 of the goal 0.7:
  // from far away the reward is several steps off, so the critic must bootstrap.
  Batch b(64, 1, 1);
  for (int it = 0; it < 2500; ++it) {
    for (int i = 0; i < 64; ++i) {
      const float x = static_cast<float>(rng.uniform(-1, 1));
      const float a = static_cast<float>(rng.uniform(-1, 1));
      const float nx = std::clamp(x + 0.25f * a, -1.0f, 1.0f);
      const bool hit = std::abs(nx - 0.7f) < 0.1f;
      b.obs[i] = x;
      b.action[i] = a;
      b.next_obs[i] = nx;
      b.reward[i] = hit ? 1.0f : 0.0f;
      b.terminal[i] = hit ? 1.0f : 0.0f;
      b.weight[i] = 1.0f;
    }
    agent.update(b, rng);
  }
  // From x = -0.8 the goal is >= 6 steps away: the policy must move right; from 0.95, left.
  for (auto [x, sign] : {std::pair<float, float>{-0.8f, 1.0f}, {-0.3f, 1.0f}, {0.95f, -1.0f}}) {
    float a;
    agent.act(&x, &a, true, rng);
    EXPECT_GT(a * sign, 0.3f) << "x = " << x;
  }
}

TEST(SacLearning, ReachTaskNeedsBootstrapping) {
  learn_reach_task(false);
}

TEST(SacLearning, ReachTaskNeedsBootstrappingWithCriticLayerNorm) {
  learn_reach_task(true);
}

}  // namespace
}  // namespace sacnav
