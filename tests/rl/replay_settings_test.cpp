#include "sacnav/rl/replay/replay_settings.hpp"

#include <gtest/gtest.h>

#include "sacnav/core/config.hpp"
#include "sacnav/core/error.hpp"

namespace sacnav {
namespace {

TEST(ReplaySettings, AutoResolvesToTheAlgorithmPreset) {
  ReplaySettings sac, per, ep;
  resolve_replay_settings(sac, "sac");
  resolve_replay_settings(per, "per-sac");
  resolve_replay_settings(ep, "ep-per-sac");
  EXPECT_EQ(sac.pool.rule, "fixed");
  EXPECT_EQ(per.pool.rule, "fixed");
  EXPECT_EQ(per.td_priority.mode, "critic");
  EXPECT_EQ(ep.pool.rule, "exploration");
  EXPECT_EQ(ep.td_priority.mode, "composite");
  validate_replay_settings(sac, "sac", 256, "test");
  validate_replay_settings(per, "per-sac", 256, "test");
  validate_replay_settings(ep, "ep-per-sac", 256, "test");
}

TEST(ReplaySettings, ExplicitValuesOverrideThePreset) {
  ReplaySettings s;
  s.pool.rule = "fixed";
  s.td_priority.mode = "critic";
  resolve_replay_settings(s, "ep-per-sac");
  EXPECT_EQ(s.pool.rule, "fixed");
  EXPECT_EQ(s.td_priority.mode, "critic");
}

TEST(ReplaySettings, YamlRoundTripKeepsEveryField) {
  ReplaySettings s;
  s.per.alpha = 0.7;
  s.per.weight_normalization = "global_min";
  s.td_priority.mode = "composite";
  s.td_priority.phi = 0.125;
  s.pool.rule = "td";
  s.pool.min_capacity = 5000;
  s.pool.interval = 250;
  const std::string text = config_to_yaml(s);
  const ReplaySettings back = config_from_yaml_text<ReplaySettings>(text, "round trip");
  EXPECT_EQ(config_to_yaml(back), text);
  EXPECT_EQ(back.per.alpha, 0.7);
  EXPECT_EQ(back.per.weight_normalization, "global_min");
  EXPECT_EQ(back.td_priority.phi, 0.125);
  EXPECT_EQ(back.pool.rule, "td");
  EXPECT_EQ(back.pool.interval, 250);
}

TEST(ReplaySettings, RejectsUnknownKeysAndBadValuesNamingTheFile) {
  EXPECT_THROW(config_from_yaml_text<ReplaySettings>("per: {alpah: 0.5}\n", "run.yaml"),
               InputError);
  EXPECT_THROW(config_from_yaml_text<ReplaySettings>("pool: {rule: grow}\n", "run.yaml"),
               InputError);
  ReplaySettings s;
  resolve_replay_settings(s, "ep-per-sac");
  s.pool.min_capacity = 100;  // below the batch
  try {
    validate_replay_settings(s, "ep-per-sac", 256, "run.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("run.yaml"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("pool.min_capacity"), std::string::npos);
  }
  ReplaySettings unresolved;
  EXPECT_THROW(validate_replay_settings(unresolved, "ep-per-sac", 256, "run.yaml"), InputError);
}

TEST(ReplaySettings, DefaultsAreThePresetsDocumented) {
  const ReplaySettings s;
  EXPECT_EQ(s.per.alpha, 0.6);
  EXPECT_EQ(s.per.beta_start, 0.4);
  EXPECT_EQ(s.per.beta_end, 1.0);
  EXPECT_EQ(s.per.weight_normalization, "batch_max");
  EXPECT_EQ(s.td_priority.eta, 1.0);
  EXPECT_EQ(s.td_priority.sigma, 0.5);
  EXPECT_EQ(s.td_priority.phi, 0.25);
  EXPECT_EQ(s.pool.min_capacity, 10000);
  EXPECT_EQ(s.pool.max_capacity, 100000);
  EXPECT_EQ(s.pool.interval, 1000);
}

}  // namespace
}  // namespace sacnav
