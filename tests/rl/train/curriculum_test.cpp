// The world curriculum: difficulty scores, the easy-to-hard order, the widening rule, its
// checkpoint state, the env drawing among the easiest worlds, and a resumed run with it.
#include "sacnav/rl/train/curriculum.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "sacnav/core/config.hpp"
#include "sacnav/core/error.hpp"
#include "sacnav/rl/train/trainer.hpp"
#include "sacnav/rl/train/training_env.hpp"
#include "sacnav/sim/scenario.hpp"

namespace sacnav {
namespace {

WorldStats stats(double ratio, double density, double narrowest, double length) {
  WorldStats s;
  s.solvable = true;
  s.ratio = ratio;
  s.density = density;
  s.narrowest = narrowest;
  s.shortest_path = length;
  return s;
}

CurriculumConfig config(double start, double step, double threshold, int window) {
  CurriculumConfig c;
  c.enabled = true;
  c.start_fraction = start;
  c.step_fraction = step;
  c.success_threshold = threshold;
  c.window = window;
  return c;
}

TEST(Curriculum, DifficultiesFollowTheChosenMeasure) {
  const std::vector<WorldStats> s{stats(1.0, 0.3, 0.5, 9.0), stats(2.0, 0.1, 2.0, 4.0),
                                  stats(1.5, 0.2, 1.0, 6.0)};
  EXPECT_EQ(world_difficulties(s, "ratio"), (std::vector<double>{1.0, 2.0, 1.5}));
  EXPECT_EQ(world_difficulties(s, "density"), (std::vector<double>{0.3, 0.1, 0.2}));
  EXPECT_EQ(world_difficulties(s, "narrowest"), (std::vector<double>{2.0, 0.5, 1.0}));
  EXPECT_EQ(world_difficulties(s, "path_length"), (std::vector<double>{9.0, 4.0, 6.0}));
  // combined: mean percentile rank of ratio (0, 1, .5), density (1, 0, .5), 1/narrowest
  // (1, 0, .5).
  const std::vector<double> combined = world_difficulties(s, "combined");
  EXPECT_NEAR(combined[0], 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(combined[1], 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(combined[2], 0.5, 1e-12);
  // Ties share their rank; a world without obstacles on its path (narrowest 0) is the easiest.
  const std::vector<double> tied =
      world_difficulties({stats(1.0, 0.0, 0.0, 5.0), stats(1.0, 0.0, 0.0, 5.0)}, "combined");
  EXPECT_EQ(tied[0], tied[1]);
  EXPECT_THROW(world_difficulties(s, "hardness"), InputError);
}

TEST(Curriculum, OrdersEasyToHardAndWidensOnlyAtTheThresholdAfterAWindow) {
  // Eight worlds, difficulty 7, 6, ..., 0: the easiest is world 7.
  WorldCurriculum c({7, 6, 5, 4, 3, 2, 1, 0}, config(0.25, 0.25, 0.5, 4));
  EXPECT_EQ(c.order(), (std::vector<int>{7, 6, 5, 4, 3, 2, 1, 0}));
  EXPECT_EQ(c.active(), 2);
  // Below the threshold nothing widens, however many episodes.
  for (int i = 0; i < 40; ++i) EXPECT_FALSE(c.record(i % 4 == 0));  // 1 of 4 < 0.5
  EXPECT_EQ(c.active(), 2);
  // The window slides: two successes among the last four widen at once.
  // The window slides: the last four were (1, 0, 0, 0); one success gives (0, 0, 0, 1), a
  // second (0, 0, 1, 1): half, the threshold.
  EXPECT_FALSE(c.record(true));
  EXPECT_TRUE(c.record(true));
  EXPECT_EQ(c.active(), 4);
  // A widening starts a new window: 3 more episodes never widen, the 4th can.
  EXPECT_FALSE(c.record(true));
  EXPECT_FALSE(c.record(true));
  EXPECT_FALSE(c.record(true));
  EXPECT_TRUE(c.record(true));
  EXPECT_EQ(c.active(), 6);
  for (int i = 0; i < 4; ++i) c.record(true);
  EXPECT_EQ(c.active(), 8);
  EXPECT_DOUBLE_EQ(c.fraction(), 1.0);
  // At the widest stage record() has nothing left to do.
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(c.record(true));
  EXPECT_EQ(c.active(), 8);
}

TEST(Curriculum, DrawsOnlyAmongTheEasiestWorlds) {
  WorldCurriculum c({3, 0, 2, 1, 5, 4}, config(0.5, 0.5, 1.0, 1));
  Rng rng(3);
  std::set<int> drawn;
  for (int i = 0; i < 200; ++i) drawn.insert(c.draw(rng, c.active()));
  EXPECT_EQ(drawn, (std::set<int>{1, 3, 2}));  // the three easiest
  // A limit outside [1, n] is clamped.
  EXPECT_EQ(c.draw(rng, 0), 1);
  std::set<int> all;
  for (int i = 0; i < 400; ++i) all.insert(c.draw(rng, 99));
  EXPECT_EQ(all.size(), 6u);
  // The start fraction rounds up and never gives zero worlds.
  EXPECT_EQ(WorldCurriculum({0, 1, 2}, config(0.01, 0.5, 1.0, 1)).active(), 1);
  EXPECT_EQ(WorldCurriculum(std::vector<double>(400, 0.0), config(0.25, 0.5, 1.0, 1)).active(),
            100);
  EXPECT_THROW(WorldCurriculum({}, config(0.25, 0.5, 1.0, 1)), InputError);
}

TEST(Curriculum, StateRoundTripsAndBadBytesAreRefusedNamingTheSource) {
  WorldCurriculum a({0, 1, 2, 3, 4, 5, 6, 7}, config(0.25, 0.25, 0.75, 4));
  for (bool s : {true, true, true, true, false, true}) a.record(s);  // widened once, then 2
  std::vector<char> bytes;
  a.save(bytes);
  WorldCurriculum b({0, 1, 2, 3, 4, 5, 6, 7}, config(0.25, 0.25, 0.75, 4));
  b.load(bytes.data(), bytes.size(), "state.bin (curriculum)");
  EXPECT_EQ(b.active(), a.active());
  for (bool s : {true, true, false, true, true}) EXPECT_EQ(a.record(s), b.record(s));
  EXPECT_EQ(b.active(), a.active());

  auto refused = [](const std::vector<char>& data, const std::string& what) {
    WorldCurriculum c({0, 1, 2, 3}, config(0.25, 0.25, 0.75, 4));
    try {
      c.load(data.data(), data.size(), "ckpt.bin (curriculum)");
      ADD_FAILURE() << "accepted: " << what;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("ckpt.bin (curriculum)"), std::string::npos) << e.what();
    }
    EXPECT_EQ(c.active(), 1) << what;  // unchanged
  };
  refused(std::vector<char>(bytes.begin(), bytes.begin() + 5), "truncated");
  std::vector<char> extra = bytes;
  extra.push_back(0);
  refused(extra, "trailing byte");
  std::vector<char> bad_fraction = bytes;
  const double two = 2.0;
  std::memcpy(bad_fraction.data(), &two, sizeof two);
  refused(bad_fraction, "fraction 2");
  std::vector<char> bad_outcome = bytes;
  bad_outcome.back() = 7;
  refused(bad_outcome, "outcome 7");
  // A window longer than the config's: a different run.
  WorldCurriculum wide({0, 1, 2, 3}, config(0.25, 0.25, 1.0, 9));
  for (int i = 0; i < 6; ++i) wide.record(false);
  std::vector<char> long_window;
  wide.save(long_window);
  refused(long_window, "window 6 > 4");
}

TEST(Curriculum, ConfigErrorsNameTheFileTheKeyAndTheValue) {
  struct Case {
    const char* yaml;
    const char* expect;
  };
  const Case cases[] = {
      {"curriculum: {start_fraction: 0}", "run.yaml: curriculum.start_fraction = 0"},
      {"curriculum: {step_fraction: 1.5}", "run.yaml: curriculum.step_fraction = 1.5"},
      {"curriculum: {success_threshold: -0.1}", "run.yaml: curriculum.success_threshold = -0.1"},
      {"curriculum: {window: 0}", "run.yaml: curriculum.window = 0"},
      {"env: pendulum\ncurriculum: {enabled: true}", "run.yaml: curriculum.enabled = true"},
  };
  for (const Case& c : cases) {
    TrainConfig config = config_from_yaml_text<TrainConfig>(
        std::string("episodes: 1\nscenario: x.yaml\n") + c.yaml, "run.yaml");
    try {
      validate_train_config(config, "run.yaml");
      ADD_FAILURE() << "accepted: " << c.yaml;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expect), std::string::npos) << e.what();
    }
  }
  try {
    config_from_yaml_text<TrainConfig>("curriculum: {difficulty: hardness}", "run.yaml");
    ADD_FAILURE() << "unknown difficulty accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("difficulty"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("hardness"), std::string::npos) << e.what();
  }
}

std::vector<std::shared_ptr<const Scenario>> paper_worlds() {
  const std::string dir = std::string(SACNAV_SOURCE_DIR) + "/scenarios/paper/";
  std::vector<std::shared_ptr<const Scenario>> worlds;
  for (const char* name : {"u_shape", "obstacle_free", "mixed_1", "one_shape"}) {
    worlds.push_back(std::make_shared<const Scenario>(load_scenario(dir + name + ".yaml")));
  }
  return worlds;
}

TEST(Curriculum, TheTrainingEnvDrawsAmongTheEasiestWorldsAndRedrawsAPinnedEpisode) {
  const auto worlds = paper_worlds();
  std::vector<WorldStats> s;
  for (const auto& w : worlds) s.push_back(world_stats(*w));
  auto curriculum =
      std::make_shared<WorldCurriculum>(world_difficulties(s, "ratio"), config(0.25, 0.25, 1.0, 1));
  EnvConfig env_config;
  env_config.start_goal = StartGoalMode::kSampled;
  NavTrainingEnv env(worlds, env_config, 11);
  env.set_curriculum(curriculum);
  // obstacle_free is the only world with a straight shortest path (ratio 1).
  const std::string easiest = worlds[curriculum->order()[0]]->name;
  EXPECT_EQ(easiest, "obstacle_free");
  for (int i = 0; i < 20; ++i) {
    env.reset();
    EXPECT_EQ(env.env().scenario().name, easiest);
    EXPECT_EQ(env.drawn_among(), 1);
  }
  // Widened to every world: all four appear.
  for (int i = 0; i < 3; ++i) curriculum->record(true);
  ASSERT_EQ(curriculum->active(), 4);
  std::set<std::string> seen;
  for (int i = 0; i < 60; ++i) {
    env.reset();
    seen.insert(env.env().scenario().name);
  }
  EXPECT_EQ(seen.size(), 4u);
  // A pinned draw uses the pinned count once, with the same stream as the first draw.
  const Rng::State state = env.rng().state();
  env.pin_next_draw(1);
  env.reset();
  EXPECT_EQ(env.env().scenario().name, easiest);
  EXPECT_EQ(env.drawn_among(), 1);
  env.rng().set_state(state);
  env.reset();
  EXPECT_EQ(env.drawn_among(), 4);
}

std::string run_dir(const std::string& name) {
  const std::string dir = std::string(SACNAV_BINARY_DIR) + "/curriculum_test_" + name;
  std::system(("rm -rf '" + dir + "'").c_str());
  return dir;
}

std::vector<std::string> lines_of(const std::string& path, bool drop_last_column) {
  std::ifstream in(path);
  std::vector<std::string> rows;
  std::string line;
  while (std::getline(in, line)) {
    rows.push_back(drop_last_column ? line.substr(0, line.rfind(',')) : line);
  }
  return rows;
}

// Four paper worlds, four environments, a curriculum that widens after every two episodes
// (threshold 0): the column records the stage each episode drew from; stopped mid-run with
// episodes in flight and resumed, the run equals the uninterrupted one.
TEST(Curriculum, ARunWithACurriculumLogsItsStagesAndResumesExactly) {
  TrainConfig c;
  c.env = "nav";
  const std::string paper = std::string(SACNAV_SOURCE_DIR) + "/scenarios/paper/";
  c.scenario = paper + "u_shape.yaml," + paper + "obstacle_free.yaml," + paper + "mixed_1.yaml," +
               paper + "one_shape.yaml";
  c.nav.start_goal = StartGoalMode::kSampled;
  c.nav.max_steps = 120;
  c.episodes = 14;
  c.seed = 5;
  c.warmup_steps = 200;
  c.buffer_capacity = 5000;
  c.eval_every = 5;
  c.checkpoint_every = 5;
  c.update_every = 2;
  c.sac.hidden = {16, 16};
  c.sac.batch_size = 32;
  c.envs = 4;
  c.curriculum = config(0.25, 0.25, 0.0, 2);
  validate_train_config(c, "test");

  TrainOptions o;
  o.out_dir = run_dir("reference");
  ASSERT_EQ(train(c, o), TrainStatus::kFinished);
  const std::vector<std::string> ref = lines_of(o.out_dir + "/episodes.csv", true);
  ASSERT_EQ(ref.size(), 15u);
  ASSERT_EQ(ref[0].substr(ref[0].rfind(',') + 1), "curriculum_worlds");
  std::vector<int> stages;
  for (std::size_t i = 1; i < ref.size(); ++i) {
    stages.push_back(std::stoi(ref[i].substr(ref[i].rfind(',') + 1)));
  }
  // The first two episodes drew from the easiest world alone (the stage widens after two);
  // later ones from wider stages.
  EXPECT_EQ(stages[0], 1);
  EXPECT_EQ(stages[1], 1);
  EXPECT_EQ(stages.back(), 4);
  EXPECT_EQ(std::set<int>(stages.begin(), stages.end()).size(), 4u);

  TrainOptions stop;
  stop.out_dir = run_dir("stopped");
  stop.stop_at_step = 602;
  ASSERT_EQ(train(c, stop), TrainStatus::kInterrupted);
  ASSERT_LT(lines_of(stop.out_dir + "/episodes.csv", true).size(), ref.size());
  TrainOptions resume;
  resume.out_dir = stop.out_dir;
  resume.resume = true;
  ASSERT_EQ(train(load_run_config(stop.out_dir), resume), TrainStatus::kFinished);
  EXPECT_EQ(lines_of(stop.out_dir + "/episodes.csv", true), ref);
  EXPECT_EQ(lines_of(stop.out_dir + "/evals.csv", false),
            lines_of(o.out_dir + "/evals.csv", false));

  // One world: nothing to order.
  TrainConfig one = c;
  one.scenario = paper + "obstacle_free.yaml";
  TrainOptions o1;
  o1.out_dir = run_dir("one_world");
  o1.config_source = "one.yaml";
  try {
    train(one, o1);
    ADD_FAILURE() << "a curriculum over one world accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("one.yaml: curriculum.enabled = true"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace sacnav
