// TD3 behind the Agent interface, the algorithm registry's routing, and a TD3 policy file that
// drives through the evaluator like a SAC one.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rl/nn/pair_runner.hpp"
#include "sacnav/eval/evaluator.hpp"
#include "sacnav/rl/mlp_policy.hpp"
#include "sacnav/rl/train/algorithms.hpp"
#include "sacnav/rl/train/trainer.hpp"
#include "sacnav/sim/scenario.hpp"

namespace sacnav {
namespace {

TrainConfig small(const std::string& algo) {
  TrainConfig c;
  c.algo = algo;
  c.env = "pendulum";
  c.episodes = 1;
  c.sac.hidden = {16, 16};
  c.sac.batch_size = 8;
  return c;
}

Batch random_batch(int obs, int act, Rng& rng) {
  Batch b(8, obs, act);
  for (auto& x : b.obs) x = static_cast<float>(rng.uniform(-1, 1));
  for (auto& x : b.next_obs) x = static_cast<float>(rng.uniform(-1, 1));
  for (auto& x : b.action) x = static_cast<float>(rng.uniform(-1, 1));
  for (auto& x : b.reward) x = static_cast<float>(rng.normal());
  std::fill(b.terminal.begin(), b.terminal.end(), 0.0f);
  std::fill(b.weight.begin(), b.weight.end(), 1.0f);
  return b;
}

TEST(AlgorithmRegistry, EveryAgentComesWithTheThreeReplayPresets) {
  const auto& names = algorithm_names();
  for (const char* n : {"sac", "per-sac", "ep-per-sac", "td3", "per-td3", "ep-per-td3"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  }
  EXPECT_EQ(agent_name("ep-per-td3"), "td3");
  EXPECT_EQ(agent_name("per-sac"), "sac");
  EXPECT_EQ(agent_name("per-nothing"), "");
  EXPECT_TRUE(algorithm_has_entropy("ep-per-sac"));
  EXPECT_FALSE(algorithm_has_entropy("td3"));
}

TEST(AlgorithmRegistry, RoutesToTheAgentAndReplayOfTheName) {
  Rng rng(3);
  auto sac = make_agent(small("sac"), 3, 1, false, rng);
  auto td3 = make_agent(small("per-td3"), 3, 1, false, rng);
  EXPECT_TRUE(sac->has_entropy());
  EXPECT_FALSE(td3->has_entropy());
  EXPECT_EQ(td3->alpha(), 0.0);
  // ep-per-td3: the exploration pool rule needs an entropy, so the preset picks td; asking for
  // exploration explicitly is refused before any work starts.
  TrainConfig c = small("ep-per-td3");
  EXPECT_NO_THROW(validate_train_config(c, "x"));
  c.replay.pool.rule = "exploration";
  EXPECT_THROW(validate_train_config(c, "x"), InputError);
  // Composite priority for ep-per-*: the replay asks for the target critics at (s, a).
  auto replay = make_replay(small("ep-per-td3"), 3, 1, "x");
  EXPECT_TRUE(replay->needs_target_q_on_batch());
  EXPECT_FALSE(make_replay(small("per-td3"), 3, 1, "x")->needs_target_q_on_batch());
}

// The registry's replay forms delta from the per-sample terms as its name says: the critic TD
// error for the uniform and per- presets and for td_priority.mode critic, the composite of Eq. 10
// for ep-per- (both agents). Checked through the mean delta the replay logs, against the formulas
// of docs/ALGORITHMS.md evaluated here.
TEST(AlgorithmRegistry, ReplayRoutesToTheCompositeOrTheCriticPriority) {
  struct Case {
    std::string algo;
    std::string mode;  // td_priority.mode ("" = the preset)
    bool composite;
  };
  const Case cases[] = {{"sac", "", false},
                        {"per-sac", "", false},
                        {"ep-per-sac", "", true},
                        {"ep-per-sac", "critic", false},
                        {"per-td3", "", false},
                        {"ep-per-td3", "", true},
                        {"per-sac", "composite", true}};
  for (const Case& k : cases) {
    TrainConfig c = small(k.algo);
    if (!k.mode.empty()) c.replay.td_priority.mode = k.mode;
    auto replay = make_replay(c, 3, 1, "x");
    Rng rng(8);
    float obs[3] = {0.1f, 0.2f, 0.3f}, action[1] = {0.0f};
    for (int i = 0; i < 40; ++i)
      replay->add(obs, action, float(rng.uniform(-2.0, 2.0)), obs, false);
    Batch batch(8, 3, 1);
    replay->sample(batch, rng, 0.0);
    // Known terms per row: Q1 - y = r, Q2 - y = -2r, y = 1, min Q'(s, a) - y = 0.5 + r, actor term
    // -3.
    std::vector<float> q1(8), q2(8), y(8, 1.0f), q_target(8), actor(8, -3.0f);
    double critic_sum = 0.0, composite_sum = 0.0;
    for (int i = 0; i < 8; ++i) {
      const float r = batch.reward[std::size_t(i)];
      q1[std::size_t(i)] = r;
      q2[std::size_t(i)] = -2.0f * r;
      q_target[std::size_t(i)] = 0.5f + r;
      const double td_q = 0.5 * (std::abs(r) + std::abs(2.0 * r));
      const double td_q_target = 0.5 + r;
      const double td_pi = 3.0 - (std::min(r, -2.0f * r) + 1.0);  // soft advantage
      critic_sum += td_q;
      composite_sum += 1.0 * td_q + 0.5 * std::abs(td_q_target) + 0.25 * std::abs(td_pi);
    }
    ReplayFeedback feedback;
    feedback.terms = {q1.data(), q2.data(), y.data(), q_target.data(), actor.data()};
    feedback.count = 8;
    feedback.entropy = 1.0;
    feedback.alpha = 0.2;
    replay->after_update(batch, feedback);
    replay->end_episode(1);
    double logged = -1.0;
    for (const auto& [name, value] : replay->columns()) {
      if (name == "mean_priority_delta") logged = value;
    }
    const double expected = (k.composite ? composite_sum : critic_sum) / 8.0;
    EXPECT_NEAR(logged, expected, 1e-5 * (1.0 + expected)) << k.algo << " " << k.mode;
    EXPECT_EQ(replay->needs_target_q_on_batch(), k.composite) << k.algo << " " << k.mode;
  }
}

TEST(Td3Agent, ExportedPolicyActsLikeTheAgent) {
  Rng rng(5);
  auto agent = make_agent(small("td3"), 4, 2, false, rng);
  for (int i = 0; i < 6; ++i) agent->update(random_batch(4, 2, rng), rng);
  PolicyFile file;
  file.actor = agent->actor_weights();
  file.action_dim = 2;
  file.beams = 2;
  ASSERT_EQ(file.actor.sizes.back(), 4);  // mean and log std per action
  MlpPolicy policy(file);
  for (int k = 0; k < 10; ++k) {
    float obs[4], a[2], b[2];
    for (float& x : obs) x = static_cast<float>(rng.uniform(-1, 1));
    agent->act(obs, a, true, rng);
    policy.act_normalized(obs, b);
    for (int j = 0; j < 2; ++j) EXPECT_NEAR(a[j], b[j], 1e-5);
  }
}

// Six TD3 updates without critic layer norm on fixed batches and noise: losses, mean Q and the
// exported actor recorded from the code before sac.critic_layer_norm existed (the tolerance only
// absorbs another sgemm kernel's summation order).
TEST(Td3Agent, UpdatesWithoutCriticLayerNormMatchRecordedValues) {
  Rng rng(23);
  auto agent = make_agent(small("td3"), 3, 1, false, rng);
  std::vector<double> seen;
  for (int u = 0; u < 6; ++u) {
    const Batch b = random_batch(3, 1, rng);
    const UpdateStats s = agent->update(b, rng);
    seen.insert(seen.end(), {s.critic_loss, s.actor_loss, s.q_mean});
  }
  double sum = 0.0, abs_sum = 0.0;
  for (const auto& layer : agent->actor_weights().weight) {
    for (float w : layer) {
      sum += w;
      abs_sum += std::abs(w);
    }
  }
  seen.push_back(sum);
  seen.push_back(abs_sum);
  const std::vector<double> recorded = {
      0.5874673128,  0.04206911847, -0.177810654,  1.468222022,     0.02701541223,
      -0.1950234622, 1.52665329,    0.01703041233, -0.1927638352,   1.046378732,
      0.02068495192, -0.1910198927, 0.5468968749,  -0.002294168808, -0.1992605776,
      1.207431674,   0.01791820675, -0.2056057304, 2.331048395,     48.8879259};
  ASSERT_EQ(seen.size(), recorded.size());
  for (std::size_t i = 0; i < seen.size(); ++i) {
    EXPECT_NEAR(seen[i], recorded[i], 2e-5 * (1.0 + std::abs(recorded[i]))) << "value " << i;
  }
}

// The two-thread update (twin critics and the two Adam steps on two threads) gives the bits of
// the one-thread update, over critic-only and actor steps.
TEST(Td3Agent, TwoThreadUpdateGivesTheBitsOfOneThread) {
  std::vector<double> seen[2];
  std::vector<std::vector<float>> weights[2];
  for (int threads = 1; threads <= 2; ++threads) {
    nn::set_pair_threads(threads == 2);
    Rng rng(31);
    TrainConfig c = small("td3");
    c.sac.hidden = {64, 64};
    auto agent = make_agent(c, 5, 2, false, rng);
    for (int u = 0; u < 5; ++u) {
      const Batch b = random_batch(5, 2, rng);
      const UpdateStats s = agent->update(b, rng);
      seen[threads - 1].insert(seen[threads - 1].end(), {s.critic_loss, s.actor_loss, s.q_mean});
    }
    weights[threads - 1] = agent->actor_weights().weight;
  }
  nn::set_pair_threads(false);
  EXPECT_EQ(seen[0], seen[1]);
  EXPECT_EQ(weights[0], weights[1]);
}

TEST(Td3Agent, DelaysTheActorAndRestoresItsState) {
  Rng rng(7);
  auto agent = make_agent(small("td3"), 3, 1, false, rng);
  const Batch batch = random_batch(3, 1, rng);
  const MlpWeights before = agent->actor_weights();
  agent->update(batch, rng);  // update 1: critics only (policy_delay 2)
  EXPECT_EQ(agent->actor_weights().weight, before.weight);
  agent->update(batch, rng);  // update 2: the actor steps too
  EXPECT_NE(agent->actor_weights().weight, before.weight);
  std::vector<char> state;
  agent->save(state);
  Rng other(8);
  auto copy = make_agent(small("td3"), 3, 1, false, other);
  copy->load(state.data(), state.size(), "test");
  EXPECT_EQ(copy->actor_weights().weight, agent->actor_weights().weight);
  EXPECT_EQ(copy->updates(), 2);
  Rng r1(9), r2(9);
  const UpdateStats s1 = agent->update(batch, r1), s2 = copy->update(batch, r2);
  EXPECT_EQ(s1.critic_loss, s2.critic_loss);
  // Exploration noise stays in the action box; the deterministic action has none.
  float obs[3] = {0.1f, 0.2f, 0.3f}, a[1], d1[1], d2[1];
  agent->act(obs, d1, true, r1);
  agent->act(obs, d2, true, r1);
  EXPECT_EQ(d1[0], d2[0]);
  for (int i = 0; i < 50; ++i) {
    agent->act(obs, a, false, r1);
    EXPECT_LE(std::fabs(a[0]), 1.0f);
  }
  std::vector<char> truncated(state.begin(), state.begin() + static_cast<long>(state.size() / 2));
  EXPECT_THROW(copy->load(truncated.data(), truncated.size(), "test"), InputError);
  auto sac = make_agent(small("sac"), 3, 1, false, other);
  EXPECT_THROW(sac->load(state.data(), state.size(), "test"), InputError);
}

// TD3 shares the critic building blocks: with sac.critic_layer_norm its critics learn (the critic
// loss on a fixed batch falls), the actor and its exported file are those of a plain agent, and
// the state is refused by a plain config naming the key.
TEST(Td3Agent, CriticLayerNormLearnsAndIsRefusedByAPlainConfig) {
  TrainConfig normed = small("td3");
  normed.sac.critic_layer_norm = true;
  Rng r1(40), r2(40);
  auto agent = make_agent(normed, 3, 1, false, r1);
  auto plain = make_agent(small("td3"), 3, 1, false, r2);
  EXPECT_EQ(agent->actor_weights().weight, plain->actor_weights().weight);
  const Batch batch = random_batch(3, 1, r1);
  double first = 0.0, last = 0.0;
  for (int u = 0; u < 300; ++u) {
    const UpdateStats s = agent->update(batch, r1);
    if (u == 0) first = s.critic_loss;
    last = s.critic_loss;
  }
  EXPECT_LT(last, 0.5 * first);
  std::vector<char> state;
  agent->save(state);
  auto copy = make_agent(normed, 3, 1, false, r2);
  copy->load(state.data(), state.size(), "normed.bin");
  EXPECT_EQ(copy->actor_weights().weight, agent->actor_weights().weight);
  try {
    plain->load(state.data(), state.size(), "normed.bin");
    FAIL() << "a plain TD3 config loaded a layer-norm state";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sac.critic_layer_norm"), std::string::npos) << e.what();
  }
}

TEST(Td3Agent, TrainedNavPolicyFileDrivesThroughTheEvaluator) {
  TrainConfig c = small("td3");
  c.env = "nav";
  c.scenario = std::string(SACNAV_SOURCE_DIR) + "/scenarios/paper/obstacle_free.yaml";
  c.episodes = 3;
  c.warmup_steps = 100;
  c.sac.batch_size = 32;
  const std::string dir = std::string(SACNAV_BINARY_DIR) + "/td3_agent_test_nav";
  std::system(("rm -rf '" + dir + "'").c_str());
  TrainOptions o;
  o.out_dir = dir;
  ASSERT_EQ(train(c, o), TrainStatus::kFinished);
  auto policy = load_policy(dir + "/policy.sacnav");
  const PolicyFile file = load_policy_file(dir + "/policy.sacnav");
  EXPECT_EQ(nlohmann::json::parse(file.metadata_json).at("algo"), "td3");
  EvalConfig eval;
  eval.sampled_episodes = 2;
  eval.record_trajectories = false;
  const auto scenario = std::make_shared<const Scenario>(load_scenario(c.scenario));
  const EvalResult result = evaluate(scenario, *policy, c.nav, eval);
  ASSERT_EQ(result.episodes.size(), 3u);
  for (const EpisodeRecord& e : result.episodes) {
    EXPECT_GT(e.metrics.steps, 0);
    EXPECT_NE(e.metrics.outcome, Outcome::kRunning);
  }
}

}  // namespace
}  // namespace sacnav
