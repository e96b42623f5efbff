// TD3 behind the Agent interface, the algorithm registry's routing, and a TD3 policy file that
// drives through the evaluator like a SAC one.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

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
