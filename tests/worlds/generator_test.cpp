// The world generator: deterministic per seed, every world solvable and valid, YAML round trip,
// statistics, bad parameters.
#include "sacnav/worlds/generator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "sacnav/eval/shortest_path.hpp"
#include "sacnav/sim/sim.hpp"

namespace sacnav {
namespace {

/// Smaller worlds than the defaults so that many seeds stay fast; same code paths.
GeneratorConfig small_config(const std::string& family) {
  GeneratorConfig c;
  c.family = family;
  c.cellular.columns = 30;
  c.cellular.rows = 20;
  c.clutter.width = 6.0;
  c.clutter.height = 4.0;
  c.traps.width = 6.0;
  c.traps.height = 4.0;
  c.rooms.width = 6.0;
  c.rooms.height = 5.0;
  c.rooms.columns_max = 2;
  return c;
}

std::string canonical(const Scenario& s) {
  return scenario_to_yaml(s);
}

TEST(Generator, SameSeedSameWorldOtherSeedOtherWorld) {
  for (const std::string family : {"cellular", "clutter", "traps", "rooms", "mixed"}) {
    const GeneratorConfig c = small_config(family);
    const std::string a = canonical(generate_world(c, 7));
    EXPECT_EQ(a, canonical(generate_world(c, 7))) << family;
    EXPECT_NE(a, canonical(generate_world(c, 8))) << family;
  }
}

TEST(Generator, NamesCarryFamilyAndSeed) {
  EXPECT_EQ(generate_world(small_config("clutter"), 123).name, "clutter-000123");
  EXPECT_EQ(generate_world(small_config("mixed"), 900001).name, "mixed-900001");
}

TEST(Generator, EveryFamilySolvableOverManySeeds) {
  for (const std::string family : {"cellular", "clutter", "traps", "rooms"}) {
    const GeneratorConfig c = small_config(family);
    for (std::uint64_t seed = 0; seed < 12; ++seed) {
      const Scenario s = generate_world(c, seed);
      SCOPED_TRACE(s.name);
      EXPECT_NO_THROW(validate_scenario(s));
      EXPECT_FALSE(s.obstacles.empty());
      const ShortestPathGraph graph(s, s.robot.radius);
      const ShortestPath path = graph.find({s.start.x, s.start.y}, s.goal);
      ASSERT_TRUE(path.found);
      // max_steps: time_factor x the shortest path at v_max, at least min_steps.
      const int expected = std::max(
          c.min_steps,
          static_cast<int>(std::ceil(c.time_factor * path.length / (c.robot.v_max * c.sim.dt))));
      EXPECT_EQ(s.max_steps, expected);
      // The start is free and faces the goal.
      EXPECT_FALSE(disc_in_collision(s, {s.start.x, s.start.y}, s.robot.radius, 0.0));
      EXPECT_NEAR(s.start.yaw, std::atan2(s.goal.y - s.start.y, s.goal.x - s.start.x), 1e-5);
    }
  }
}

TEST(Generator, MixedDrawsEveryFamily) {
  const GeneratorConfig c = small_config("mixed");
  std::set<std::string> seen;
  for (std::uint64_t seed = 0; seed < 40; ++seed) seen.insert(drawn_family(c, seed));
  EXPECT_EQ(seen.size(), 4u);
  EXPECT_EQ(drawn_family(small_config("traps"), 5), "traps");
}

TEST(Generator, FamiliesLookDifferent) {
  // cellular: equal circles of half a cell; rooms: axis-aligned boxes; clutter: several kinds.
  const Scenario cellular = generate_world(small_config("cellular"), 3);
  for (const Obstacle& o : cellular.obstacles) {
    ASSERT_EQ(o.kind, Obstacle::Kind::kCircle);
    EXPECT_DOUBLE_EQ(o.circle.radius, 0.075);
  }
  const Scenario rooms = generate_world(small_config("rooms"), 3);
  int boxes = 0;
  for (const Obstacle& o : rooms.obstacles) boxes += o.kind == Obstacle::Kind::kBox ? 1 : 0;
  EXPECT_GE(boxes, 3);
  GeneratorConfig dense = small_config("clutter");
  dense.clutter.density = 0.2;
  const Scenario clutter = generate_world(dense, 3);
  int kinds[3] = {0, 0, 0};
  for (const Obstacle& o : clutter.obstacles) kinds[static_cast<int>(o.kind)]++;
  EXPECT_GT(kinds[0], 0);
  EXPECT_GT(kinds[1], 0);
  EXPECT_GT(kinds[2], 0);
}

TEST(Generator, YamlRoundTripIsExact) {
  for (const std::string family : {"cellular", "clutter", "traps", "rooms"}) {
    GeneratorConfig c = small_config(family);
    c.cellular.shape = "box";
    const Scenario s = generate_world(c, 11);
    const std::string text = scenario_to_yaml(s);
    const Scenario back = parse_scenario(text, s.name + ".yaml");
    EXPECT_EQ(scenario_to_yaml(back), text) << family;
    ASSERT_EQ(back.obstacles.size(), s.obstacles.size());
    for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
      ASSERT_EQ(back.obstacles[i].polygon.points.size(), s.obstacles[i].polygon.points.size());
      for (std::size_t k = 0; k < s.obstacles[i].polygon.points.size(); ++k) {
        EXPECT_EQ(back.obstacles[i].polygon.points[k].x, s.obstacles[i].polygon.points[k].x);
        EXPECT_EQ(back.obstacles[i].polygon.points[k].y, s.obstacles[i].polygon.points[k].y);
      }
      EXPECT_EQ(back.obstacles[i].circle.radius, s.obstacles[i].circle.radius);
    }
    EXPECT_EQ(back.max_steps, s.max_steps);
    EXPECT_EQ(back.start.yaw, s.start.yaw);
  }
}

TEST(Generator, StatsAreConsistent) {
  for (const std::string family : {"cellular", "clutter", "traps", "rooms"}) {
    WorldStats from_generator;
    const Scenario s = generate_world(small_config(family), 21, from_generator);
    const WorldStats w = world_stats(s);
    SCOPED_TRACE(family);
    EXPECT_TRUE(w.solvable);
    EXPECT_DOUBLE_EQ(w.shortest_path, from_generator.shortest_path);
    EXPECT_DOUBLE_EQ(w.density, from_generator.density);
    EXPECT_GE(w.ratio, 1.0 - 1e-9);
    EXPECT_NEAR(w.straight_line, std::hypot(s.goal.x - s.start.x, s.goal.y - s.start.y), 1e-12);
    EXPECT_GE(w.shortest_path, w.straight_line - 1e-9);
    // The robot passed through every passage on the path, so each is at least its diameter wide.
    EXPECT_GE(w.narrowest, 2.0 * s.robot.radius - 1e-6);
    EXPECT_GT(w.density, 0.0);
    EXPECT_LT(w.density, 0.7);
    EXPECT_EQ(w.obstacles, static_cast<int>(s.obstacles.size()));
  }
}

TEST(Generator, StatsOfAKnownScene) {
  // A 4 x 4 arena with one box across the line: density is the box's area fraction, the path
  // bends, the narrowest passage is between the box end and the wall.
  Scenario s = parse_scenario(
      "name: t\narena: {width: 4, height: 4}\nstart: {x: -1, y: 0}\ngoal: {x: 1, y: 0}\n"
      "obstacles:\n  - box: {x: 0, y: -0.5, width: 0.2, height: 3.0}\n",
      "known.yaml");
  const WorldStats w = world_stats(s);
  EXPECT_TRUE(w.solvable);
  EXPECT_NEAR(w.density, 0.2 * 3.0 / 16.0, 0.005);
  EXPECT_GT(w.ratio, 1.2);
  EXPECT_NEAR(w.narrowest, 1.0, 0.06);  // gap between y = 1 and the wall at y = 2
}

TEST(Generator, UnsolvableStatsSayNotSolvable) {
  Scenario s = parse_scenario(
      "name: t\narena: {width: 4, height: 4}\nstart: {x: -1, y: 0}\ngoal: {x: 1, y: 0}\n"
      "obstacles:\n  - box: {x: 0, y: 0, width: 0.2, height: 4.0}\n",
      "wall.yaml");
  const WorldStats w = world_stats(s);
  EXPECT_FALSE(w.solvable);
  EXPECT_TRUE(std::isinf(w.shortest_path));
}

TEST(Generator, UnknownFamilyNamesTheValue) {
  GeneratorConfig c;
  c.family = "forest";
  try {
    generate_world(c, 1);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("forest"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("family"), std::string::npos) << e.what();
  }
}

TEST(Generator, ImpossibleDensityThrowsNamingKey) {
  GeneratorConfig c = small_config("clutter");
  c.clutter.density = 0.6;
  c.clutter.size_min = 0.1;
  c.clutter.size_max = 0.2;
  c.max_tries = 5;
  try {
    generate_world(c, 1);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("clutter.density = 0.6"), std::string::npos) << m;
    EXPECT_NE(m.find("no solvable world in 5 tries"), std::string::npos) << m;
  }
}

TEST(Generator, BadParametersAreRejected) {
  GeneratorConfig c;
  c.clutter.density = 0.9;
  EXPECT_THROW(validate_generator_config(c, "t"), InputError);
  c = GeneratorConfig{};
  c.cellular.fill_min = 0.4;  // above fill_max
  EXPECT_THROW(validate_generator_config(c, "t"), InputError);
  c = GeneratorConfig{};
  c.rooms.door_min = 0.1;  // narrower than the robot
  EXPECT_THROW(validate_generator_config(c, "t"), InputError);
  EXPECT_NO_THROW(validate_generator_config(GeneratorConfig{}, "t"));
}

TEST(Generator, SetParameterByDottedKey) {
  GeneratorConfig c;
  set_generator_parameter(c, "clutter.density=0.25");
  set_generator_parameter(c, "family=rooms");
  set_generator_parameter(c, "robot.radius=0.2");
  EXPECT_DOUBLE_EQ(c.clutter.density, 0.25);
  EXPECT_EQ(c.family, "rooms");
  EXPECT_DOUBLE_EQ(c.robot.radius, 0.2);
  EXPECT_DOUBLE_EQ(c.clutter.width, GeneratorConfig{}.clutter.width);  // others untouched
  try {
    set_generator_parameter(c, "clutter.densty=0.2");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("clutter.densty"), std::string::npos) << e.what();
  }
  EXPECT_THROW(set_generator_parameter(c, "clutter.density=lots"), InputError);
  EXPECT_THROW(set_generator_parameter(c, "family=forest"), InputError);
  EXPECT_THROW(set_generator_parameter(c, "density"), InputError);
}

TEST(Generator, ConfigYamlRoundTripAndDefaults) {
  GeneratorConfig c;
  c.family = "traps";
  c.traps.count_max = 4;
  const GeneratorConfig back = config_from_yaml_text<GeneratorConfig>(config_to_yaml(c), "t");
  EXPECT_EQ(config_to_yaml(back), config_to_yaml(c));
  // The defaults are the use case's robot.
  EXPECT_DOUBLE_EQ(GeneratorConfig{}.robot.radius, 0.105);
  EXPECT_DOUBLE_EQ(GeneratorConfig{}.robot.v_max, 0.34);
}

TEST(Generator, RobotRadiusIsHonoured) {
  // A bigger robot still gets a solvable world (for its own radius).
  GeneratorConfig c = small_config("rooms");
  c.robot.radius = 0.2;
  c.free_radius = 0.5;
  const Scenario s = generate_world(c, 4);
  EXPECT_DOUBLE_EQ(s.robot.radius, 0.2);
  EXPECT_TRUE(ShortestPathGraph(s, 0.2).find({s.start.x, s.start.y}, s.goal).found);
}

}  // namespace
}  // namespace sacnav

namespace sacnav {
namespace {

// Moving obstacles (--moving K).

TEST(GeneratorMoving, AddsKMoversAndKeepsTheStaticWorld) {
  for (const std::string family : {"cellular", "clutter", "traps", "rooms", "mixed"}) {
    for (std::uint64_t seed : {950000u, 950001u, 950002u}) {
      GeneratorConfig c = small_config(family);
      const Scenario plain = generate_world(c, seed);
      c.moving.count = 5;
      const Scenario moving = generate_world(c, seed);
      EXPECT_EQ(moving.name, plain.name);
      ASSERT_EQ(moving.geometry.movers.size(), 5u) << family << " " << seed;
      ASSERT_EQ(moving.obstacles.size(), plain.obstacles.size() + 5);
      // The static part is the world the seed gives without movers.
      Scenario static_part = moving;
      static_part.obstacles.resize(plain.obstacles.size());
      static_part.compile();
      EXPECT_EQ(scenario_to_yaml(static_part), scenario_to_yaml(plain)) << family << " " << seed;
      EXPECT_EQ(moving.max_steps, plain.max_steps);
      // Same seed, same movers; the file reproduces them.
      EXPECT_EQ(scenario_to_yaml(moving), scenario_to_yaml(generate_world(c, seed)));
      const Scenario back = parse_scenario(scenario_to_yaml(moving), "roundtrip");
      EXPECT_EQ(scenario_to_yaml(back), scenario_to_yaml(moving));
    }
  }
}

TEST(GeneratorMoving, StartAndGoalStayFreeOfEverySweptRegion) {
  std::set<Motion::Type> types;
  for (const std::string family : {"cellular", "clutter", "traps", "rooms"}) {
    for (std::uint64_t seed = 950100; seed < 950106; ++seed) {
      GeneratorConfig c = small_config(family);
      c.moving.count = 6;
      const Scenario s = generate_world(c, seed);
      const Vec2 start{s.start.x, s.start.y};
      // Run the movers for 60 s (random walks seeded as an episode would): never within the
      // free radius of start or goal.
      SimState st;
      Rng rng(seed);
      reset_state(s, st, s.start, rng);
      EXPECT_FALSE(st.collided) << s.name;
      for (int i = 0; i < 600; ++i) {
        for (std::size_t k = 0; k < s.geometry.movers.size(); ++k) {
          const Obstacle shape = mover_shape_at(s, k, st.obstacle_poses[k]);
          const bool near_start = shape.kind == Obstacle::Kind::kCircle
                                      ? disc_touches_circle(start, c.free_radius, shape.circle)
                                      : disc_touches_polygon(start, c.free_radius, shape.polygon);
          const bool near_goal = shape.kind == Obstacle::Kind::kCircle
                                     ? disc_touches_circle(s.goal, c.free_radius, shape.circle)
                                     : disc_touches_polygon(s.goal, c.free_radius, shape.polygon);
          ASSERT_FALSE(near_start || near_goal) << s.name << " mover " << k << " at step " << i;
        }
        advance_obstacles(s, st);
      }
      for (const MoverGeometry& m : s.geometry.movers) types.insert(m.type);
      // Solvable on the static part.
      const ShortestPathGraph graph(s, s.robot.radius, 0.0);
      EXPECT_TRUE(graph.find(start, s.goal).found) << s.name;
    }
  }
  EXPECT_EQ(types.size(), 4u);  // every motion type occurs
}

TEST(GeneratorMoving, BadMovingParametersAreRejected) {
  for (const std::string assignment :
       {"moving.count=-1", "moving.speed_max=0.05", "moving.radius_min=0", "moving.region_min=0.3",
        "moving.yaw_rate_max=30"}) {
    GeneratorConfig c;
    try {
      set_generator_parameter(c, assignment);
      validate_generator_config(c, "generator");
      ADD_FAILURE() << assignment << " accepted";
    } catch (const InputError& e) {
      const std::string key = assignment.substr(0, assignment.find('='));
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace sacnav
