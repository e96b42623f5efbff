// sacnav scenario check|render|generate, sacnav sense, sacnav drive.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "apps/cli_util.hpp"
#include "apps/commands.hpp"
#include "apps/drive.hpp"
#include "sacnav/env/nav_env.hpp"
#include "sacnav/render/map_image.hpp"
#include "sacnav/sim/scenario.hpp"
#include "sacnav/sim/sim.hpp"
#include "sacnav/worlds/generator.hpp"

namespace sacnav::apps {

namespace {

void run_check(const std::vector<std::string>& files) {
  for (const std::string& file : files) {
    const Scenario s = load_scenario(file);
    int temporary = 0;
    for (const Obstacle& o : s.obstacles) temporary += o.temporary() ? 1 : 0;
    std::printf(
        "ok %s: '%s', %.2f x %.2f m, %zu obstacles (%d temporary, %zu moving), start (%.2f, "
        "%.2f), goal (%.2f, %.2f)\n",
        file.c_str(), s.name.c_str(), s.arena_width, s.arena_height, s.obstacles.size(), temporary,
        s.geometry.movers.size(), s.start.x, s.start.y, s.goal.x, s.goal.y);
  }
}

void run_render(const std::string& file, const std::string& out, double time, double resolution) {
  if (!(resolution > 0.0 && resolution <= 1000.0)) {
    throw InputError("option --resolution: must be in (0, 1000] pixels per metre, got " +
                     std::to_string(resolution));
  }
  const Scenario s = load_scenario(file);
  MapImage image(s, resolution);
  image.draw_scene(s, time);
  image.write_png(out);
  std::printf("wrote %s (%d x %d px, scene '%s' at t = %.1f s)\n", out.c_str(), image.width(),
              image.height(), s.name.c_str(), time);
}

/// The scene at `time` seconds from the episode start, as an episode seeded with `seed` sees it:
/// temporary obstacles present then, moving ones where they are then (random walks stepped from
/// t = 0 with the episode's generator). Prints ranges, collision, goal distance and angle, and
/// for scenes with moving obstacles their poses ("obstacles": [[x, y, yaw], ...]).
void run_sense(const std::string& file, const std::string& pose_text, double time,
               std::uint64_t seed) {
  if (!(time >= 0.0 && time <= 1e6)) {
    throw InputError("option --time: must be in [0, 1e6] s, got " + std::to_string(time));
  }
  const Scenario s = load_scenario(file);
  const std::vector<double> p = parse_number_list(pose_text, "--pose", 3);
  const Pose2 pose{p[0], p[1], p[2]};
  std::vector<double> ranges(s.geometry.beam_cos.size());
  Rng rng(seed);
  std::vector<Pose2> movers(s.geometry.movers.size());
  if (!movers.empty()) {
    // The obstacles' motion from t = 0 to `time` (the robot's pose plays no part in it).
    SimState state;
    reset_state(s, state, s.start, rng);
    const double dt = s.sim.dt;
    while (state.time + dt <= time + 1e-9 * dt) advance_obstacles(s, state);
    obstacle_poses_at(s, state, time, movers.data());
  }
  const Pose2* poses = movers.empty() ? nullptr : movers.data();
  scan(s, pose, time, ranges.data(), rng, poses);
  const double dx = s.goal.x - pose.x;
  const double dy = s.goal.y - pose.y;
  nlohmann::json out;
  out["ranges"] = ranges;
  out["collision"] = disc_in_collision(s, {pose.x, pose.y}, s.robot.radius, time, poses);
  out["goal_distance"] = std::hypot(dx, dy);
  out["goal_angle"] = wrap_angle(std::atan2(dy, dx) - pose.yaw);
  if (!movers.empty()) {
    nlohmann::json list = nlohmann::json::array();
    for (const Pose2& m : movers) list.push_back({m.x, m.y, m.yaw});
    out["obstacles"] = list;
  }
  std::printf("%s\n", out.dump().c_str());
}

struct GenerateArgs {
  std::string family, config_file, out;
  long long count = 1;
  long long seed = 0;
  int moving = -1;  ///< --moving K; -1: the config's moving.count
  std::vector<std::string> assignments;
};

std::string csv_number(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.6f", value);
  return text;
}

/// Writes DIR/<name>.yaml per world (seeds N, N+1, ...) and DIR/worlds.csv with their stats.
void run_generate(const GenerateArgs& a) {
  // The config: defaults, then --config FILE, then --family, then each --set in order.
  GeneratorConfig config;
  if (!a.config_file.empty()) config = config_from_yaml_file<GeneratorConfig>(a.config_file);
  if (!a.family.empty()) set_generator_parameter(config, "family=" + a.family);
  if (a.moving >= 0) set_generator_parameter(config, "moving.count=" + std::to_string(a.moving));
  if (a.moving < -1)
    throw InputError("option --moving: must be >= 0, got " + std::to_string(a.moving));
  for (const std::string& assignment : a.assignments) set_generator_parameter(config, assignment);
  validate_generator_config(config, a.config_file.empty() ? "generator" : a.config_file);
  if (a.count < 1 || a.count > 1000000) {
    throw InputError("option --count: must be in [1, 1000000], got " + std::to_string(a.count));
  }
  if (a.seed < 0) throw InputError("option --seed: must be >= 0, got " + std::to_string(a.seed));
  make_folders(a.out);

  std::string csv =
      "name,family,seed,shortest_path_m,ratio,narrowest_m,density,drawn_family,obstacles,"
      "max_steps\n";
  ProgressBar progress("generate", a.count);
  for (long long i = 0; i < a.count; ++i) {
    const auto seed = static_cast<std::uint64_t>(a.seed + i);
    WorldStats stats;
    const Scenario world = generate_world(config, seed, stats);
    write_file_atomic(a.out + "/" + world.name + ".yaml", scenario_to_yaml(world));
    csv += world.name + "," + config.family + "," + std::to_string(seed) + "," +
           csv_number(stats.shortest_path) + "," + csv_number(stats.ratio) + "," +
           csv_number(stats.narrowest) + "," + csv_number(stats.density) + "," +
           drawn_family(config, seed) + "," + std::to_string(stats.obstacles) + "," +
           std::to_string(world.max_steps) + "\n";
    progress.update(i + 1, world.name);
  }
  progress.finish();
  write_file_atomic(a.out + "/worlds.csv", csv);
  write_file_atomic(a.out + "/generator.yaml", config_to_yaml(config));
  std::printf("wrote %lld worlds (%s, seeds %lld..%lld) to %s\n", a.count, config.family.c_str(),
              a.seed, a.seed + a.count - 1, a.out.c_str());
}

}  // namespace

void add_scenario_commands(CLI::App& app) {
  auto* scenario = app.add_subcommand("scenario", "Validate and draw scenario files");
  scenario->require_subcommand(1);

  auto* check =
      scenario->add_subcommand("check", "Validate scenario files (exit 2 on the first error)");
  auto files = std::make_shared<std::vector<std::string>>();
  check->add_option("files", *files, "Scenario YAML files")->required();
  check->callback([files] { run_check(*files); });

  auto* render = scenario->add_subcommand("render", "Draw a scenario as a PNG picture");
  struct RenderArgs {
    std::string file, out;
    double time = 0.0, resolution = 100.0;
  };
  auto r = std::make_shared<RenderArgs>();
  render->add_option("file", r->file, "Scenario YAML file")->required();
  render->add_option("-o,--out", r->out, "Output PNG path")->required();
  render->add_option("--time", r->time,
                     "Simulated time in seconds (which temporary obstacles are shown)");
  render->add_option("--resolution", r->resolution, "Pixels per metre");
  render->callback([r] { run_render(r->file, r->out, r->time, r->resolution); });

  auto* generate = scenario->add_subcommand(
      "generate",
      "Write procedurally generated, solvable worlds (DIR/<name>.yaml, DIR/worlds.csv, "
      "DIR/generator.yaml); world i uses seed N+i");
  auto g = std::make_shared<GenerateArgs>();
  generate->add_option(
      "--family", g->family,
      "cellular, clutter, traps, rooms or mixed (default: the config's, cellular)");
  generate->add_option("--count", g->count, "Number of worlds")->required();
  generate->add_option("--seed", g->seed, "Seed of the first world")->required();
  generate->add_option("--out", g->out, "Output folder")->required();
  generate->add_option("--moving", g->moving,
                       "Moving obstacles per world (random linear, waypoint, random-walk and "
                       "revolving-door motions off the start and goal; default: the config's "
                       "moving.count, 0)");
  generate->add_option("--config", g->config_file,
                       "GeneratorConfig YAML (family, robot, lidar, sim and family sections)");
  generate->add_option("--set", g->assignments,
                       "Override one parameter, KEY=VALUE with a dotted key, e.g. "
                       "clutter.density=0.2 (repeatable, applied after --config and --family)");
  generate->callback([g] { run_generate(*g); });

  auto* sense =
      app.add_subcommand("sense", "Print the range readings at a pose as one JSON object");
  struct SenseArgs {
    std::string file, pose;
    double time = 0.0;
    long long seed = 0;
  };
  auto s = std::make_shared<SenseArgs>();
  sense->add_option("--scenario", s->file, "Scenario YAML file")->required();
  sense->add_option("--pose", s->pose, "Robot pose X,Y,YAW (metres, radians)")
      ->required()
      ->allow_extra_args(false);
  sense->add_option("--time", s->time,
                    "Seconds from the episode start: temporary obstacles present then, moving "
                    "ones where they are then (0 = the scene as written)");
  sense->add_option("--seed", s->seed,
                    "Episode seed: the random walks' draws and the lidar noise (default 0)");
  sense->callback([s] {
    if (s->seed < 0)
      throw InputError("option --seed: must be >= 0, got " + std::to_string(s->seed));
    run_sense(s->file, s->pose, s->time, static_cast<std::uint64_t>(s->seed));
  });

  add_drive_command(app);
}

}  // namespace sacnav::apps
