// sacnav eval: runs a classical planner (--planner) or a trained policy (--policy) through the
// evaluator on one scenario or many (files, folders), prints the metrics and writes eval.json
// (and paths.png, or paths/<world>.png with --pictures) to --out.
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "apps/cli_util.hpp"
#include "apps/commands.hpp"
#include "sacnav/core/config.hpp"
#include "sacnav/env/scenario_paths.hpp"
#include "sacnav/eval/evaluator.hpp"
#include "sacnav/eval/shortest_path.hpp"
#include "sacnav/eval/world_eval.hpp"
#include "sacnav/planners/planner_factory.hpp"
#include "sacnav/render/map_image.hpp"
#include "sacnav/sim/scenario.hpp"
#ifdef SACNAV_HAVE_POLICY_LOADER
#include "sacnav/rl/mlp_policy.hpp"
#endif

namespace sacnav::apps {
namespace {

/// Command-line values; the numeric defaults shown in --help are EvalConfig's and EnvConfig's.
struct EvalArgs {
  std::string planner;
  std::string policy;
  std::string sensor_of;  ///< --sensor-of: a policy file whose sensor a classical planner runs
  std::vector<std::string> scenarios;
  std::string planner_config;
  std::string eval_config;
  std::string env_config;
  std::string out;
  EvalConfig eval;  ///< flags given on the command line override --eval-config
  int max_steps{EnvConfig{}.max_steps};
  bool no_trajectories{false};
  bool shield{false};
  bool pictures{false};
  bool animate{false};     ///< --animate: animated GIFs through tools/animate.py
  int animate_episode{0};  ///< --animate-episode
  CLI::Option* episodes_option{nullptr};
  CLI::Option* sampled_option{nullptr};
  CLI::Option* seed_option{nullptr};
  CLI::Option* plan_option{nullptr};
  CLI::Option* lookahead_option{nullptr};
  CLI::Option* sight_option{nullptr};
  CLI::Option* max_steps_option{nullptr};
};

std::unique_ptr<Policy> load_learned_policy(const std::string& path) {
#ifdef SACNAV_HAVE_POLICY_LOADER
  return load_policy(path);
#else
  throw InputError("option --policy " + path +
                   ": this sacnav was built without the policy loader (sacnav_policy, "
                   "include/sacnav/rl/mlp_policy.hpp); use --planner apf|dwa");
#endif
}

std::string interval(const SampleSummary& s, int precision) {
  if (s.n == 0) return "-";
  char text[96];
  std::snprintf(text, sizeof text, "%.*f [%.*f, %.*f]", precision, s.mean, precision, s.ci_low,
                precision, s.ci_high);
  return text;
}

std::string rate(const ProportionSummary& p) {
  if (p.n == 0) return "-";
  char text[96];
  std::snprintf(text, sizeof text, "%.2f [%.2f, %.2f] (%d/%d)", p.rate, p.ci_low, p.ci_high,
                p.successes, p.n);
  return text;
}

void print_summary(const EvalResult& r) {
  std::printf("%s on %s (%s), seed %lld, %.0f%% intervals\n", r.policy.c_str(), r.scenario.c_str(),
              r.scenario_source.c_str(), static_cast<long long>(r.config.seed),
              100.0 * r.config.confidence);
  std::printf("%-26s %-34s %-34s\n", "metric", "fixed start/goal", "sampled start/goal");
  auto row = [](const char* name, const std::string& a, const std::string& b) {
    std::printf("%-26s %-34s %-34s\n", name, a.c_str(), b.c_str());
  };
  const EvalSummary& f = r.fixed;
  const EvalSummary& s = r.sampled;
  row("episodes", std::to_string(f.episodes), std::to_string(s.episodes));
  row("success rate", rate(f.success), rate(s.success));
  row("collision rate", rate(f.collision), rate(s.collision));
  row("  with a moving obstacle", rate(f.collision_moving), rate(s.collision_moving));
  row("timeout rate", rate(f.timeout), rate(s.timeout));
  row("path steps", interval(f.path_steps, 1), interval(s.path_steps, 1));
  row("path length (m)", interval(f.path_length, 3), interval(s.path_length, 3));
  row("time to goal (s)", interval(f.time_to_goal, 2), interval(s.time_to_goal, 2));
  row("length / shortest", interval(f.path_length_ratio, 3), interval(s.path_length_ratio, 3));
  row("mean |d omega| (rad/s)", interval(f.mean_abs_delta_omega, 3),
      interval(s.mean_abs_delta_omega, 3));
  row("mean |d v| (m/s)", interval(f.mean_abs_delta_v, 4), interval(s.mean_abs_delta_v, 4));
  row("linear jerk (m/s^3)", interval(f.mean_abs_linear_jerk, 2),
      interval(s.mean_abs_linear_jerk, 2));
  row("angular jerk (rad/s^3)", interval(f.mean_abs_angular_jerk, 1),
      interval(s.mean_abs_angular_jerk, 1));
  row("min clearance (m)", interval(f.min_clearance, 3), interval(s.min_clearance, 3));
  row("BARN score", interval(f.barn_score, 3), interval(s.barn_score, 3));
  row("SPL", interval(f.spl, 3), interval(s.spl, 3));
  if (f.not_drivable + s.not_drivable > 0) {
    std::printf("not drivable (no path keeps the collision reading): %d fixed, %d sampled\n",
                f.not_drivable, s.not_drivable);
  }
}

/// Every evaluated path on the map: fixed episodes in red, sampled ones in blue, and the shortest
/// path of the fixed pair in grey.
void render_paths(const Scenario& scenario, const EvalResult& r, const std::string& path) {
  MapImage image(scenario);
  image.draw_scene(scenario);
  const ShortestPathGraph graph(scenario, scenario.robot.radius);
  const ShortestPath best = graph.find({scenario.start.x, scenario.start.y}, scenario.goal);
  if (best.found) image.draw_path(best.points, Rgb{150, 150, 150}, 0.015);
  for (const EpisodeRecord& e : r.episodes) {
    std::vector<Vec2> points;
    for (const Pose2& p : e.trajectory.poses) points.push_back({p.x, p.y});
    if (points.size() < 2) continue;
    const bool fixed = e.set == "fixed";
    image.draw_path(points, fixed ? Rgb{220, 40, 40} : Rgb{60, 110, 220}, fixed ? 0.025 : 0.015);
  }
  image.write_png(path);
}

/// A compact table per family and over all worlds (every episode of both sets).
void print_worlds_summary(const WorldsResult& r) {
  std::printf("%s on %zu worlds, seed %lld, %.0f%% intervals, sensor: %s\n", r.policy.c_str(),
              r.worlds.size(), static_cast<long long>(r.config.seed), 100.0 * r.config.confidence,
              r.policy_sensor ? "the policy's" : "each world's own");
  if (r.policy_sensor) {
    std::printf("sensor: %d beams, %.1f to %.1f deg, range %.2f m (from the policy)\n",
                r.sensor.beams, r.sensor.angle_min_deg, r.sensor.angle_max_deg, r.sensor.range_max);
  }
  auto short_rate = [](const ProportionSummary& p) {
    if (p.n == 0) return std::string("-");
    char text[64];
    std::snprintf(text, sizeof text, "%.2f [%.2f,%.2f]", p.rate, p.ci_low, p.ci_high);
    return std::string(text);
  };
  auto short_mean = [](const SampleSummary& m) {
    if (m.n == 0) return std::string("-");
    char text[64];
    std::snprintf(text, sizeof text, "%.3f [%.3f,%.3f]", m.mean, m.ci_low, m.ci_high);
    return std::string(text);
  };
  std::printf("%-16s %6s %8s  %-17s %-17s %-17s %-17s %-20s %-20s\n", "family", "worlds",
              "episodes", "success", "collision", "coll. moving", "timeout", "SPL", "BARN score");
  auto row = [&](const WorldGroupSummary& g) {
    std::printf("%-16s %6d %8d  %-17s %-17s %-17s %-17s %-20s %-20s\n", g.name.c_str(), g.worlds,
                g.all.episodes, short_rate(g.all.success).c_str(),
                short_rate(g.all.collision).c_str(), short_rate(g.all.collision_moving).c_str(),
                short_rate(g.all.timeout).c_str(), short_mean(g.all.spl).c_str(),
                short_mean(g.all.barn_score).c_str());
  };
  for (const WorldGroupSummary& g : r.families) row(g);
  row(r.aggregate);
  if (r.aggregate.all.not_drivable > 0) {
    std::printf(
        "%d of %d episodes are not drivable: no path keeps the collision reading from "
        "every obstacle (drivable_path_length, docs/METRICS.md); they count as failures\n",
        r.aggregate.all.not_drivable, r.aggregate.all.episodes);
  }
}

/// The command-line values resolved into the evaluator's configs.
struct ResolvedConfigs {
  EvalConfig eval;
  EnvConfig env;
  PlannerConfig planner;
};

ResolvedConfigs resolve_configs(const EvalArgs& args) {
  ResolvedConfigs c;
  // Config files first, then the flags that were given explicitly.
  if (!args.eval_config.empty()) c.eval = config_from_yaml_file<EvalConfig>(args.eval_config);
  if (args.episodes_option->count() > 0) c.eval.fixed_episodes = args.eval.fixed_episodes;
  if (args.sampled_option->count() > 0) c.eval.sampled_episodes = args.eval.sampled_episodes;
  if (args.seed_option->count() > 0) c.eval.seed = args.eval.seed;
  if (args.no_trajectories) c.eval.record_trajectories = false;
  if (args.shield) c.eval.shield.enabled = true;
  if (args.plan_option->count() > 0) c.eval.global_plan = args.eval.global_plan;
  if (args.lookahead_option->count() > 0) c.eval.plan_lookahead = args.eval.plan_lookahead;
  if (args.sight_option->count() > 0) c.eval.plan_sight_margin = args.eval.plan_sight_margin;
  validate_eval_config(c.eval, args.eval_config.empty() ? "command line" : args.eval_config);
  if (!args.env_config.empty()) {
    c.env = config_from_yaml_file<EnvConfig>(args.env_config);
    validate_env_config(c.env, args.env_config);
  }
  if (args.max_steps_option->count() > 0) {
    if (args.max_steps < 0) {
      throw InputError("option --max-steps: must be >= 0 (0 = the scenario's), got " +
                       std::to_string(args.max_steps));
    }
    c.env.max_steps = args.max_steps;
  }
  validate_env_config(c.env, "command line");
  if (!args.planner_config.empty()) {
    c.planner = config_from_yaml_file<PlannerConfig>(args.planner_config);
    validate_planner_config(c.planner, args.planner_config);
  }
  return c;
}

/// A policy trained behind the safety shield (its file's metadata says so) evaluated without one
/// meets dynamics it never trained in: say so on stderr, with the settings to use.
void note_shield_mismatch(const Policy& policy, const EvalConfig& eval, const std::string& path) {
#ifdef SACNAV_HAVE_POLICY_LOADER
  const auto* mlp = dynamic_cast<const MlpPolicy*>(&policy);
  if (mlp == nullptr || eval.shield.enabled) return;
  const auto meta = nlohmann::json::parse(mlp->file().metadata_json, nullptr, false);
  if (!meta.is_object() || !meta.contains("shield")) return;
  std::fprintf(stderr,
               "note: %s was trained behind the safety shield %s; evaluating it without one "
               "(use --shield or an --eval-config with that shield: section)\n",
               path.c_str(), meta["shield"].dump().c_str());
#else
  (void)policy, (void)eval, (void)path;
#endif
}

/// A classical planner with a policy file's sensor (--sensor-of): it requires that lidar, so the
/// library fits every world to it and makes the planner again for the fitted world.
class WithSensor final : public Policy {
 public:
  WithSensor(std::unique_ptr<Policy> inner, const LidarConfig& lidar)
      : inner_(std::move(inner)), lidar_(lidar) {}
  void reset() override { inner_->reset(); }
  Action act(const Observation& obs) override { return inner_->act(obs); }
  std::string name() const override { return inner_->name(); }
  void executed(const Action& command) override { inner_->executed(command); }
  bool required_lidar(LidarConfig& lidar) const override {
    lidar = lidar_;
    return true;
  }

 private:
  std::unique_ptr<Policy> inner_;
  LidarConfig lidar_;
};

/// The lidar the policy file of --sensor-of requires; InputError naming the file if none.
LidarConfig sensor_of(const std::string& path) {
  LidarConfig lidar;
  std::unique_ptr<Policy> policy;
  try {
    policy = load_learned_policy(path);
  } catch (const InputError& e) {
    throw InputError(std::string("option --sensor-of: ") + e.what());
  }
  if (!policy->required_lidar(lidar)) {
    throw InputError("option --sensor-of " + path +
                     ": this policy names no sensor of its own (it runs each world's lidar)");
  }
  return lidar;
}

/// Runs the policy of the arguments on every world (the library applies a policy's own sensor).
WorldsResult evaluate_policy(const EvalArgs& args, const ResolvedConfigs& c,
                             const std::vector<std::shared_ptr<const Scenario>>& worlds,
                             const WorldProgress& progress) {
  if (args.planner.empty()) {
    const std::unique_ptr<Policy> policy = load_learned_policy(args.policy);
    note_shield_mismatch(*policy, c.eval, args.policy);
    return evaluate_worlds(worlds, *policy, c.env, c.eval, progress);
  }
  std::optional<LidarConfig> lidar;  // --sensor-of: the policy file's sensor
  if (!args.sensor_of.empty()) lidar = sensor_of(args.sensor_of);
  const PolicyFactory make = [&](const Scenario& world) -> std::unique_ptr<Policy> {
    std::unique_ptr<Policy> planner = make_planner(args.planner, world, c.planner);
    if (!lidar) return planner;
    return std::make_unique<WithSensor>(std::move(planner), *lidar);
  };
  return evaluate_worlds(worlds, make, c.env, c.eval, progress);
}

/// --animate: runs tools/animate.py on eval.json for one world (empty: a one-world file),
/// writing `out`. Debian's python3 first (python3-matplotlib, python3-pil), then the PATH's.
void animate_episode(const std::string& eval_json, const std::string& world, int episode,
                     const std::string& out) {
  const std::string script = std::string(SACNAV_SOURCE_DIR) + "/tools/animate.py";
  std::vector<std::string> interpreters;
  if (const char* chosen = std::getenv("SACNAV_PYTHON")) interpreters.push_back(chosen);
  if (::access("/usr/bin/python3", X_OK) == 0) interpreters.push_back("/usr/bin/python3");
  interpreters.push_back("python3");
  int code = 1;
  for (const std::string& python : interpreters) {
    std::vector<std::string> args = {
        python, script, eval_json, "-o", out, "--episode", std::to_string(episode)};
    if (!world.empty()) {
      args.push_back("--world");
      args.push_back(world);
    }
    std::fflush(nullptr);
    const pid_t pid = ::fork();
    if (pid == 0) {
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execvp(argv[0], argv.data());
      std::_Exit(127);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    code = WIFEXITED(status) ? WEXITSTATUS(status) : 1;
    if (code != 3 && code != 127) break;  // 3: no matplotlib here, 127: no such interpreter
  }
  if (code == 2) throw InputError("option --animate: tools/animate.py rejected " + eval_json);
  if (code != 0) {
    throw InputError("option --animate: tools/animate.py failed (exit " + std::to_string(code) +
                     "); it needs python3 with matplotlib, numpy, Pillow and PyYAML (Debian: "
                     "python3-matplotlib python3-pil python3-yaml)");
  }
}

/// One scenario file: the one-world table, eval.json "sacnav-eval-1" and paths.png.
void run_one_world(const EvalArgs& args, const std::string& path) {
  const auto scenario = std::make_shared<const Scenario>(load_scenario(path));
  const ResolvedConfigs c = resolve_configs(args);
  const WorldsResult worlds = evaluate_policy(args, c, {scenario}, {});
  const EvalResult& result = worlds.worlds.front();
  if (worlds.policy_sensor) {
    std::printf("sensor: %d beams, %.1f to %.1f deg, range %.2f m (from the policy)\n",
                worlds.sensor.beams, worlds.sensor.angle_min_deg, worlds.sensor.angle_max_deg,
                worlds.sensor.range_max);
  }
  print_summary(result);

  if (!args.out.empty()) {
    make_folders(args.out);
    const std::string json_path = args.out + "/eval.json";
    write_file_atomic(json_path, eval_result_to_json(result));
    std::printf("wrote %s\n", json_path.c_str());
    if (c.eval.record_trajectories) {
      const std::string png_path = args.out + "/paths.png";
      render_paths(*scenario, result, png_path);
      std::printf("wrote %s\n", png_path.c_str());
    }
    if (args.animate)
      animate_episode(json_path, "", args.animate_episode, args.out + "/animation.gif");
  }
}

/// Several scenarios or folders: every world, the per-family table, eval.json
/// "sacnav-eval-worlds-1" and, with --pictures, paths/<world>.png.
void run_many_worlds(const EvalArgs& args, const std::vector<std::string>& files) {
  std::vector<std::shared_ptr<const Scenario>> worlds;
  for (const std::string& file : files) {
    worlds.push_back(std::make_shared<const Scenario>(load_scenario(file)));
  }
  ResolvedConfigs c = resolve_configs(args);
  // Trajectories are kept only to draw them: eval.json of many worlds stays small.
  c.eval.record_trajectories = (args.pictures || args.animate) && !args.no_trajectories;
  if (args.pictures && args.out.empty()) {
    throw InputError("option --pictures: needs --out DIR (pictures go to DIR/paths/)");
  }

  ProgressBar bar("eval", static_cast<long long>(worlds.size()));
  const WorldProgress progress = [&](int done, int total, const EvalResult& world) {
    if (done < total) bar.update(done, world.scenario);
  };
  const WorldsResult result = evaluate_policy(args, c, worlds, progress);
  bar.finish();
  print_worlds_summary(result);

  if (!args.out.empty()) {
    make_folders(args.out);
    const std::string json_path = args.out + "/eval.json";
    write_file_atomic(json_path, worlds_result_to_json(result));
    std::printf("wrote %s\n", json_path.c_str());
    if (args.animate) {
      make_folders(args.out + "/animations");
      for (const EvalResult& world : result.worlds) {
        animate_episode(json_path, world.scenario, args.animate_episode,
                        args.out + "/animations/" + world.scenario + ".gif");
      }
    }
    if (c.eval.record_trajectories && args.pictures) {
      make_folders(args.out + "/paths");
      for (std::size_t w = 0; w < worlds.size(); ++w) {
        render_paths(*worlds[w], result.worlds[w],
                     args.out + "/paths/" + result.worlds[w].scenario + ".png");
      }
      std::printf("wrote %zu pictures to %s/paths/\n", worlds.size(), args.out.c_str());
    }
  }
}

void run_eval(const EvalArgs& args) {
  // Inputs, validated at the boundary.
  if (args.planner.empty() == args.policy.empty()) {
    throw InputError("sacnav eval: give exactly one of --planner apf|dwa or --policy FILE");
  }
  if (!args.sensor_of.empty() && args.planner.empty()) {
    throw InputError("option --sensor-of " + args.sensor_of +
                     ": only with --planner (a policy always runs its own sensor)");
  }
  if (args.animate && (args.out.empty() || args.no_trajectories)) {
    throw InputError(
        "option --animate: needs --out DIR and the trajectories (no --no-trajectories)");
  }
  if (args.animate_episode < 0) {
    throw InputError("option --animate-episode: must be >= 0, got " +
                     std::to_string(args.animate_episode));
  }
  // One file keeps the one-world output; several, or any folder, evaluate many worlds.
  if (args.scenarios.size() == 1 && !std::filesystem::is_directory(args.scenarios[0])) {
    run_one_world(args, args.scenarios[0]);
    return;
  }
  std::vector<std::string> files;
  for (const std::string& item : args.scenarios) {
    for (std::string& file : expand_scenario_paths(item, "option --scenario")) {
      files.push_back(std::move(file));
    }
  }
  run_many_worlds(args, files);
}

}  // namespace

void add_eval_commands(CLI::App& app) {
  auto args = std::make_shared<EvalArgs>();
  auto* eval = app.add_subcommand(
      "eval", "Evaluate a classical planner or a trained policy on a scenario (docs/METRICS.md)");
  auto* planner = eval->add_option("--planner", args->planner, "Classical planner: apf or dwa")
                      ->check(CLI::IsMember(planner_names()));
  auto* policy =
      eval->add_option("--policy", args->policy, "Trained policy file (policy.* of a run)");
  planner->excludes(policy);
  eval->add_option("--sensor-of", args->sensor_of,
                   "With --planner: simulate the lidar this policy file requires in every world "
                   "(a classical planner compared on the policy's sensor)");
  eval->add_option("--scenario", args->scenarios,
                   "Scenario YAML files and/or folders (every *.yaml inside, sorted); more than "
                   "one world gives per-world rows, per-family and overall aggregates")
      ->required();
  args->episodes_option = eval->add_option("--episodes", args->eval.fixed_episodes,
                                           "Episodes from the scene's fixed start/goal")
                              ->capture_default_str();
  args->sampled_option = eval->add_option("--sampled", args->eval.sampled_episodes,
                                          "Episodes from sampled start/goal pairs")
                             ->capture_default_str();
  args->seed_option =
      eval->add_option("--seed", args->eval.seed, "Seed of the episodes and the bootstrap")
          ->capture_default_str();
  args->max_steps_option =
      eval->add_option("--max-steps", args->max_steps, "Episode step limit (0 = the scenario's)")
          ->capture_default_str();
  args->plan_option =
      eval->add_option("--global-plan", args->eval.global_plan,
                       "none; shortest: drive toward a sub-goal on the world's exact shortest "
                       "path (a global planner on a known map); explored: on a plan over what "
                       "the scans have shown so far, replanned when blocked (no prior map); "
                       "mapped: the same on a map that starts with the world's static "
                       "obstacles")
          ->check(CLI::IsMember(global_plan_modes()))
          ->capture_default_str();
  args->lookahead_option =
      eval->add_option("--plan-lookahead", args->eval.plan_lookahead,
                       "metres along the plan from the robot's projection to the sub-goal")
          ->capture_default_str();
  args->sight_option = eval->add_option(
      "--plan-sight-margin", args->eval.plan_sight_margin,
      "metres beyond the robot radius: keep the sub-goal where the scan shows a straight, clear "
      "line to it (negative: off)");
  eval->add_option("--eval-config", args->eval_config,
                   "YAML with evaluator settings (fixed_episodes, sampled_episodes, seed, "
                   "confidence, bootstrap_resamples, ...; docs/METRICS.md)");
  eval->add_option("--env-config", args->env_config,
                   "YAML with environment settings (reward, goal_tolerance, start_goal sampling, "
                   "max_steps; docs/ENVIRONMENT.md)");
  eval->add_option("--planner-config", args->planner_config,
                   "YAML with apf: and dwa: sections (docs/PLANNERS.md)");
  eval->add_option("--out", args->out, "Folder for eval.json and paths.png");
  eval->add_flag("--shield", args->shield,
                 "safety shield after the policy: lower v where the arc would come within "
                 "shield.margin of a scan point within shield.horizon (docs/PLANNERS.md; "
                 "settings in --eval-config's shield: section)");
  eval->add_flag("--no-trajectories", args->no_trajectories,
                 "Leave poses/actions out of eval.json (and draw no paths)");
  eval->add_flag("--pictures", args->pictures,
                 "With several worlds: draw each world's paths to OUT/paths/<world>.png "
                 "(one world always draws OUT/paths.png)");
  eval->add_flag("--animate", args->animate,
                 "Write an animated GIF of an episode (robot, scan, moving obstacles, path so "
                 "far): DIR/animation.gif, or DIR/animations/<world>.gif per world "
                 "(tools/animate.py, python3-matplotlib + python3-pil)");
  eval->add_option("--animate-episode", args->animate_episode,
                   "Episode index (per world) that --animate draws (default 0)");
  eval->callback([args] { run_eval(*args); });
}

}  // namespace sacnav::apps
