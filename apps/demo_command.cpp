// sacnav demo: the README's main job, on embedded defaults.
//  1. draws the seven paper scenes;
//  2. drives each scene with the trained EP-PER-SAC policy committed under models/ (or, where no
//     policy is committed for a scene, says so and drives the DWA baseline instead);
//  3. drives the generalist planner (models/generalist.sacnav, trained on generated worlds only)
//     on every paper scene and on a few worlds of the held-out test set (scenarios/test);
//  4. trains a fresh EP-PER-SAC policy on the obstacle-free scene (a one-run experiment, with a
//     progress bar), evaluates it and writes the report figures from its result files.
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <climits>
#include <cstdio>
#include <iterator>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "apps/cli_util.hpp"
#include "apps/commands.hpp"
#include "sacnav/experiment/paper_scenes.hpp"
#include "sacnav/render/map_image.hpp"
#include "sacnav/sim/scenario.hpp"

namespace sacnav::apps {

namespace {

/// A few held-out test worlds (scenarios/test), one per family, driven by the generalist.
const char* const kDemoTestWorlds[] = {"cellular-900000", "clutter-901000", "traps-902000",
                                       "rooms-903000", "mixed-904000"};

/// The one-run experiment trained by the demo (embedded defaults): the settings of
/// configs/reduced.yaml on obstacle_free (2 x 64 nets, progress reward, 500-step episodes), whose
/// nine runs all reached the goal from the fixed start after 300 episodes (docs/REPRODUCTION.md).
std::string demo_experiment(int episodes, int threads) {
  return "# Written by `sacnav demo`: one EP-PER-SAC run on the obstacle-free scene.\n"
         "name: demo\n"
         "algorithms: [ep-per-sac]\n"
         "scenes: [obstacle_free]\n"
         "seeds: [1]\n"
         "episodes: " +
         std::to_string(episodes) +
         "\n"
         "threads: " +
         std::to_string(threads) +
         "\n"
         "jobs: 1\n"
         "eval_sampled: 20\n"
         "train:\n"
         "  sac: {hidden: [64, 64]}\n"
         "  warmup_steps: 1000\n"
         "  eval_every: 10\n"
         "  checkpoint_every: 10\n"
         "  nav: {max_steps: 500, reward: {preset: progress}}\n";
}

}  // namespace

void add_demo_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "demo", "Draw the paper scenes, drive them with the committed policies, train a fresh one");
  struct Args {
    std::string scenes = std::string(SACNAV_SOURCE_DIR) + "/scenarios/paper";
    std::string models = std::string(SACNAV_SOURCE_DIR) + "/models";
    std::string test_worlds = std::string(SACNAV_SOURCE_DIR) + "/scenarios/test";
    std::string out = "out/demo";
    int train_episodes = 300;
    int threads = 1;
    bool no_train = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--scenes", a->scenes, "Folder with the scenario files");
  cmd->add_option("--models", a->models, "Folder with trained policies <scene>.sacnav");
  cmd->add_option("--test-worlds", a->test_worlds,
                  "Folder of the held-out test worlds the generalist drives a few of");
  cmd->add_option("--out", a->out, "Output folder");
  cmd->add_option("--train-episodes", a->train_episodes, "Episodes of the fresh training run");
  cmd->add_option("--threads", a->threads, "LibTorch threads of the fresh training run");
  cmd->add_flag("--no-train", a->no_train, "Skip the fresh training run");
  cmd->callback([a] {
    if (a->train_episodes < 1) throw InputError("option --train-episodes: must be >= 1");
    if (a->threads < 1) throw InputError("option --threads: must be >= 1");
    make_folders(a->out + "/scenes");
    // The paper's scenes: the registry file of the scene folder (scenarios/paper/SCENES).
    const std::vector<std::string> scenes = paper_scene_names(a->scenes);

    // 1. The scenes.
    std::printf("== 1/4  the paper's scenes (pictures in %s/scenes)\n", a->out.c_str());
    for (const std::string& name : scenes) {
      const Scenario s = load_scenario(a->scenes + "/" + name + ".yaml");
      MapImage image(s);
      image.draw_scene(s);
      image.write_png(a->out + "/scenes/" + name + ".png");
      std::printf(
          "  %-14s %.0f x %.0f m, %2zu obstacles, start (%.1f, %.1f) -> goal (%.1f, %.1f)\n",
          name.c_str(), s.arena_width, s.arena_height, s.obstacles.size(), s.start.x, s.start.y,
          s.goal.x, s.goal.y);
    }

    // 2. The committed policies, evaluated from the fixed start of each scene.
    std::printf("\n== 2/4  trained EP-PER-SAC policies from %s driving each scene\n",
                a->models.c_str());
    int failures = 0;
    for (const std::string& name : scenes) {
      const std::string model = a->models + "/" + name + ".sacnav";
      const std::string out = a->out + "/models/" + name;
      std::vector<std::string> args = {
          "eval", "--scenario", a->scenes + "/" + name + ".yaml", "--sampled", "0", "--out", out};
      const bool learned = path_exists(model);
      if (learned) {
        args.insert(args.begin() + 1, {"--policy", model});
      } else {
        args.insert(args.begin() + 1, {"--planner", "dwa"});
      }
      make_folders(out);
      if (run_self(args, out + "/eval.log") != 0) {
        std::printf("  %-14s evaluation failed (see %s/eval.log)\n", name.c_str(), out.c_str());
        ++failures;
        continue;
      }
      const auto result = nlohmann::json::parse(read_text_file(out + "/eval.json"));
      const auto& m = result["episodes"][0]["metrics"];
      std::printf(
          "  %-14s %-28s %-9s %4d steps, %5.2f m path, min clearance %.3f m -> %s/paths.png\n",
          name.c_str(),
          learned ? ("policy " + name + ".sacnav").c_str() : "no policy committed: DWA",
          m["outcome"].get<std::string>().c_str(), m["steps"].get<int>(),
          m["path_length"].get<double>(), m["min_clearance"].get<double>(), out.c_str());
    }

    // 3. The generalist: one policy for every scene, none of them seen in training.
    const std::string generalist = a->models + "/generalist.sacnav";
    std::printf("\n== 3/4  the generalist planner %s on every paper scene and %zu test worlds\n",
                generalist.c_str(), std::size(kDemoTestWorlds));
    if (!path_exists(generalist)) {
      std::printf("  no generalist committed\n");
      ++failures;
    } else {
      std::vector<std::string> worlds;
      for (const std::string& name : scenes) worlds.push_back(a->scenes + "/" + name + ".yaml");
      for (const char* name : kDemoTestWorlds)
        worlds.push_back(a->test_worlds + "/" + name + ".yaml");
      for (const std::string& world : worlds) {
        const std::string name = world.substr(world.find_last_of('/') + 1, std::string::npos);
        const std::string stem = name.substr(0, name.size() - 5);
        const std::string out = a->out + "/generalist/" + stem;
        make_folders(out);
        if (run_self({"eval", "--policy", generalist, "--scenario", world, "--sampled", "0",
                      "--out", out},
                     out + "/eval.log") != 0) {
          std::printf("  %-16s evaluation failed (see %s/eval.log)\n", stem.c_str(), out.c_str());
          ++failures;
          continue;
        }
        const auto result = nlohmann::json::parse(read_text_file(out + "/eval.json"));
        const auto& m = result["episodes"][0]["metrics"];
        std::printf(
            "  %-16s %-9s %4d steps, %5.2f m path (shortest %5.2f m), SPL %.2f -> %s/paths.png\n",
            stem.c_str(), m["outcome"].get<std::string>().c_str(), m["steps"].get<int>(),
            m["path_length"].get<double>(), m["shortest_path_length"].get<double>(),
            m["spl"].get<double>(), out.c_str());
      }
    }

#ifdef SACNAV_HAVE_TORCH
    // 4. A fresh EP-PER-SAC run on the obstacle-free scene, then its report.
    if (!a->no_train) {
      std::printf(
          "\n== 4/4  training a fresh EP-PER-SAC policy on obstacle_free (%d episodes, %d "
          "thread%s)\n",
          a->train_episodes, a->threads, a->threads == 1 ? "" : "s");
      const std::string config = a->out + "/demo_experiment.yaml";
      write_file_atomic(config, demo_experiment(a->train_episodes, a->threads));
      const std::string root = a->out + "/runs";
      if (run_self({"experiment", config, "--out", root}) != 0) {
        std::fprintf(stderr, "sacnav demo: the training run failed (logs in %s/demo/logs)\n",
                     root.c_str());
        std::exit(1);
      }
      const std::string run = root + "/demo/ep-per-sac/obstacle_free/seed-1";
      if (path_exists(run + "/evaluation/eval.json")) {
        const auto result = nlohmann::json::parse(read_text_file(run + "/evaluation/eval.json"));
        const auto& m = result["episodes"][0]["metrics"];
        const auto& sampled = result["summary"]["sampled"]["success"];
        std::printf(
            "  the fresh policy: %s in %d steps from the fixed start, %.2f m path; goal on %d of "
            "%d sampled start/goal pairs (%s/policy.sacnav)\n",
            m["outcome"].get<std::string>().c_str(), m["steps"].get<int>(),
            m["path_length"].get<double>(), sampled["k"].get<int>(), sampled["n"].get<int>(),
            run.c_str());
      }
      run_self({"report", root + "/demo", "-o", a->out + "/report"});
      std::printf("figures: %s/report (curves_obstacle_free.png, paths_obstacle_free.png, ...)\n",
                  a->out.c_str());
    }
#else
    std::printf("\n== 4/4  skipped: this build has no LibTorch learner\n");
#endif
    std::printf("\nsacnav demo: done; outputs in %s\n", a->out.c_str());
    if (failures > 0) std::exit(1);
  });
}

}  // namespace sacnav::apps
