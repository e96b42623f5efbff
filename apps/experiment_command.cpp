// sacnav experiment CONFIG.yaml: a grid of algorithms x scenes x seeds run as parallel worker
// processes (`sacnav train`), in the results layout runs/<experiment>/<algo>/<scene>/seed-<n>/.
// Finished runs (eval.json present) are skipped; interrupted ones (checkpoint present) resume.
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <yaml-cpp/yaml.h>
#include <algorithm>
#include <chrono>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <thread>

#include "apps/cli_util.hpp"
#include "apps/commands.hpp"
#include "core/yaml_archive.hpp"
#include "sacnav/rl/trainer.hpp"

namespace sacnav::apps {

namespace {

struct RunSpec {
  std::string algo, scene, scene_file, dir, request;
  std::int64_t seed{0};
  long long budget{0};  // episodes (or steps when the grid uses steps)
  bool by_steps{false};
};

struct Experiment {
  std::string name;
  std::string out_root{"runs"};
  std::vector<RunSpec> runs;
  std::vector<std::string> baselines;  // classical planners evaluated on every scene
  std::vector<std::string> scene_files;
  int jobs{0};
  int eval_sampled{20};  // sampled start/goal pairs per evaluation (plus the fixed pair)
  std::int64_t eval_seed{1000};
};

/// One worker process: a command line, the file whose existence means it is done, its log.
struct Task {
  std::string label;
  std::vector<std::string> args;
  std::string done_marker;
  std::string log;
  int follow_up{-1};  // index of a task that may start once this one succeeded
};

std::vector<std::string> read_string_list(const YAML::Node& node, const std::string& source,
                                          const std::string& key) {
  if (!node.IsSequence() || node.size() == 0) {
    throw InputError(source + ": key '" + key + "': expected a non-empty list, got " +
                     detail::describe(node));
  }
  std::vector<std::string> out;
  for (std::size_t i = 0; i < node.size(); ++i) {
    if (!node[i].IsScalar()) {
      throw InputError(source + ": key '" + key + "[" + std::to_string(i) +
                       "]': expected a string, got " + detail::describe(node[i]));
    }
    out.push_back(node[i].Scalar());
  }
  return out;
}

std::string scene_file(const std::string& scene, const std::string& config_dir) {
  if (scene.find('/') == std::string::npos && scene.find(".yaml") == std::string::npos) {
    return std::string(SACNAV_SOURCE_DIR) + "/scenarios/paper/" + scene + ".yaml";
  }
  if (!scene.empty() && scene[0] == '/') return scene;
  const std::string relative = config_dir + "/" + scene;
  return path_exists(relative) ? relative : scene;
}

std::string scene_name(const std::string& file) {
  std::string base = file.substr(file.find_last_of('/') + 1);
  const auto dot = base.rfind(".yaml");
  return dot == std::string::npos ? base : base.substr(0, dot);
}

Experiment load_experiment(const std::string& path, const std::string& out_override) {
  const YAML::Node root = detail::parse_yaml(read_text_file(path), path);
  if (!root.IsMap()) throw InputError(path + ": expected a mapping at the top level");
  const std::string dir =
      path.find('/') == std::string::npos ? "." : path.substr(0, path.find_last_of('/'));
  detail::YamlReader reader(root, path);
  Experiment e;
  reader.field("name", e.name);
  if (e.name.empty()) throw InputError(path + ": key 'name': missing or empty");
  reader.field("out", e.out_root);
  if (!out_override.empty()) e.out_root = out_override;
  reader.field("jobs", e.jobs, "processes (0 = core count)");
  int threads = 1;
  reader.field("threads", threads, "LibTorch threads per run");
  long long episodes = 0, steps = 0;
  std::int64_t episodes64 = 0, steps64 = 0;
  reader.field("episodes", episodes64, "episodes per run");
  reader.field("steps", steps64, "steps per run");
  episodes = episodes64;
  steps = steps64;
  reader.field("eval_sampled", e.eval_sampled, "sampled start/goal pairs per evaluation");
  reader.field("eval_seed", e.eval_seed, "seed of the evaluation episodes");
  for (const char* key : {"algorithms", "scenes", "seeds", "train", "algorithm_overrides",
                          "episodes_per_scene", "baselines"}) {
    reader.accept_key(key);
  }
  reader.finish();
  if (e.jobs < 0)
    throw InputError(path + ": key 'jobs': must be >= 0, got " + std::to_string(e.jobs));
  if (threads < 1)
    throw InputError(path + ": key 'threads': must be >= 1, got " + std::to_string(threads));
  if ((episodes > 0) == (steps > 0)) {
    throw InputError(path + ": give exactly one of 'episodes' and 'steps' (> 0)");
  }
  for (const char* key : {"algorithms", "scenes", "seeds"}) {
    if (!root[key]) throw InputError(path + ": key '" + std::string(key) + "': missing");
  }
  const auto algorithms = read_string_list(root["algorithms"], path, "algorithms");
  for (const auto& a : algorithms) {
    if (a != "sac" && a != "per-sac" && a != "ep-per-sac") {
      throw InputError(path + ": key 'algorithms': unknown algorithm '" + a +
                       "' (expected sac, per-sac or ep-per-sac)");
    }
  }
  const auto scenes = read_string_list(root["scenes"], path, "scenes");
  if (const YAML::Node b = root["baselines"]) {
    e.baselines = read_string_list(b, path, "baselines");
    for (const auto& planner : e.baselines) {
      if (planner != "apf" && planner != "dwa") {
        throw InputError(path + ": key 'baselines': unknown planner '" + planner +
                         "' (expected apf or dwa)");
      }
    }
  }
  if (e.eval_sampled < 0) throw InputError(path + ": key 'eval_sampled': must be >= 0");
  for (const auto& scene : scenes) e.scene_files.push_back(scene_file(scene, dir));
  std::vector<std::int64_t> seeds;
  {
    const YAML::Node list = root["seeds"];
    if (!list.IsSequence() || list.size() == 0) {
      throw InputError(path + ": key 'seeds': expected a non-empty list of integers, got " +
                       detail::describe(list));
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
      try {
        seeds.push_back(list[i].as<std::int64_t>());
      } catch (const YAML::Exception&) {
        throw InputError(path + ": key 'seeds[" + std::to_string(i) +
                         "]': expected an integer, got " + detail::describe(list[i]));
      }
    }
  }
  std::map<std::string, long long> per_scene;
  if (const YAML::Node m = root["episodes_per_scene"]) {
    if (!m.IsMap()) throw InputError(path + ": key 'episodes_per_scene': expected a mapping");
    for (const auto& kv : m) {
      const std::string key = kv.first.Scalar();
      long long value = 0;
      try {
        value = kv.second.as<long long>();
      } catch (const YAML::Exception&) {
        value = -1;
      }
      if (value <= 0) {
        throw InputError(path + ": key 'episodes_per_scene." + key +
                         "': expected a positive integer, got " + detail::describe(kv.second));
      }
      if (std::find(scenes.begin(), scenes.end(), key) == scenes.end()) {
        throw InputError(path + ": key 'episodes_per_scene." + key + "': not one of the scenes");
      }
      per_scene[key] = value;
    }
  }

  // Base training settings: defaults, then `train:`, then per-algorithm overrides.
  TrainConfig base;
  if (const YAML::Node train = root["train"]) {
    detail::YamlReader r(train, path, "train");
    base.visit(r);
    r.finish();
  }
  base.threads = threads;
  make_folders(e.out_root + "/" + e.name + "/requests");
  // Configurations per algorithm first, then the runs scene by scene and seed by seed with the
  // algorithms innermost: a grid stopped part-way has complete comparisons for the scenes it did.
  std::vector<TrainConfig> algo_configs;
  for (const auto& algo : algorithms) {
    TrainConfig algo_config = base;
    if (const YAML::Node overrides = root["algorithm_overrides"]) {
      if (const YAML::Node o = overrides[algo]) {
        detail::YamlReader r(o, path, "algorithm_overrides." + algo);
        algo_config.visit(r);
        r.finish();
      }
    }
    algo_configs.push_back(algo_config);
  }
  for (const auto& scene : scenes) {
    const std::string file = scene_file(scene, dir);
    try {
      load_scenario(file);  // validate now: an impossible scene stops the grid before it starts
    } catch (const InputError& error) {
      throw InputError(path + ": key 'scenes': scene '" + scene + "': " + error.what());
    }
    for (const std::int64_t seed : seeds) {
      for (std::size_t a = 0; a < algorithms.size(); ++a) {
        const std::string& algo = algorithms[a];
        RunSpec run;
        run.algo = algo;
        run.scene = scene_name(file);
        run.scene_file = file;
        run.seed = seed;
        run.by_steps = steps > 0;
        run.budget = steps > 0 ? steps : (per_scene.count(scene) ? per_scene[scene] : episodes);
        run.dir = e.out_root + "/" + e.name + "/" + algo + "/" + run.scene + "/seed-" +
                  std::to_string(seed);
        run.request = e.out_root + "/" + e.name + "/requests/" + algo + "__" + run.scene +
                      "__seed-" + std::to_string(seed) + ".yaml";
        TrainConfig c = algo_configs[a];
        c.algo = algo;
        c.env = "nav";
        c.scenario = file;
        c.seed = seed;
        c.episodes = run.by_steps ? 0 : static_cast<int>(run.budget);
        c.steps = run.by_steps ? run.budget : 0;
        validate_train_config(c, path);
        write_file_atomic(run.request, config_to_yaml(c));
        e.runs.push_back(run);
      }
    }
  }
  return e;
}

/// Progress of a run from its episodes.csv: rows written, the last row's step total and the
/// success rate over the last 10 episodes.
struct RunProgress {
  long long episodes{0};
  long long steps{0};
  double recent_success{0.0};
};

RunProgress run_progress(const RunSpec& run) {
  RunProgress p;
  std::ifstream in(run.dir + "/episodes.csv");
  std::string line;
  std::vector<std::string> cells;
  const auto split = [&cells](const std::string& text) {
    cells.clear();
    std::stringstream fields(text);
    std::string cell;
    while (std::getline(fields, cell, ',')) cells.push_back(cell);
  };
  if (!std::getline(in, line)) return p;
  // Column positions from the header, so that added columns do not break this.
  split(line);
  const auto column = [&cells](const char* name) {
    return std::find(cells.begin(), cells.end(), name) - cells.begin();
  };
  const std::ptrdiff_t success_column = column("success"), steps_column = column("total_steps");
  std::vector<int> recent;
  while (std::getline(in, line)) {
    ++p.episodes;
    split(line);
    const auto at = [&cells](std::ptrdiff_t k) {
      return k < static_cast<std::ptrdiff_t>(cells.size()) ? cells[static_cast<std::size_t>(k)]
                                                           : std::string();
    };
    recent.push_back(at(success_column) == "1" ? 1 : 0);
    p.steps = std::atoll(at(steps_column).c_str());
  }
  const std::size_t n = std::min<std::size_t>(10, recent.size());
  int sum = 0;
  for (std::size_t i = recent.size() - n; i < recent.size(); ++i) sum += recent[i];
  p.recent_success = n > 0 ? static_cast<double>(sum) / static_cast<double>(n) : 0.0;
  return p;
}

/// Fraction of the run's budget done, from episodes.csv.
double run_fraction(const RunSpec& run) {
  if (path_exists(run.dir + "/eval.json")) return 1.0;
  const RunProgress p = run_progress(run);
  const double done = run.by_steps ? static_cast<double>(p.steps) : static_cast<double>(p.episodes);
  return std::min(1.0, done / static_cast<double>(run.budget));
}

volatile sig_atomic_t g_stop = 0;
void on_signal(int) {
  g_stop = 1;
}

pid_t launch(const Task& task) {
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) {
    const int fd = ::open(task.log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
    }
    ::setpgid(0, 0);  // the worker gets our signals only through us
    std::vector<std::string> args = task.args;
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    std::_Exit(127);
  }
  return pid;
}

/// Train tasks (each followed by the evaluation of its policy) and baseline evaluations.
std::vector<Task> make_tasks(const Experiment& e, const std::string& exe) {
  const std::string root = e.out_root + "/" + e.name;
  std::vector<Task> tasks;
  const std::string sampled = std::to_string(e.eval_sampled);
  const std::string seed = std::to_string(e.eval_seed);
  for (const RunSpec& r : e.runs) {
    const std::string tag = r.algo + "__" + r.scene + "__seed-" + std::to_string(r.seed);
    Task train;
    train.label = r.algo + " " + r.scene + " seed " + std::to_string(r.seed);
    train.args = {exe, "train", "--quiet"};
    if (path_exists(r.dir + "/checkpoint/state.bin")) {
      train.args.insert(train.args.end(), {"--resume", r.dir});
    } else {
      train.args.insert(train.args.end(), {"--config", r.request, "--out", r.dir});
    }
    train.done_marker = r.dir + "/eval.json";
    train.log = root + "/logs/" + tag + ".log";
    Task evaluation;
    evaluation.label = "eval " + train.label;
    evaluation.args = {exe,          "eval",       "--policy",  r.dir + "/policy.sacnav",
                       "--scenario", r.scene_file, "--sampled", sampled,
                       "--seed",     seed,         "--out",     r.dir + "/evaluation"};
    evaluation.done_marker = r.dir + "/evaluation/eval.json";
    evaluation.log = root + "/logs/" + tag + ".eval.log";
    train.follow_up = static_cast<int>(tasks.size()) + 1;
    tasks.push_back(train);
    tasks.push_back(evaluation);
  }
  for (const std::string& planner : e.baselines) {
    for (const std::string& file : e.scene_files) {
      const std::string scene = scene_name(file);
      const std::string dir = root + "/baselines/" + planner + "/" + scene;
      Task t;
      t.label = planner + " " + scene;
      t.args = {exe,         "eval",  "--planner", planner, "--scenario", file,
                "--sampled", sampled, "--seed",    seed,    "--out",      dir};
      t.done_marker = dir + "/eval.json";
      t.log = root + "/logs/" + planner + "__" + scene + ".eval.log";
      tasks.push_back(t);
    }
  }
  return tasks;
}

int run_experiment(const std::string& path, int jobs_override, const std::string& out_override,
                   bool dry_run) {
  Experiment e = load_experiment(path, out_override);
  int jobs = jobs_override > 0 ? jobs_override : e.jobs;
  if (jobs <= 0) jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const std::string root = e.out_root + "/" + e.name;
  make_folders(root + "/logs");
  const std::string exe = self_executable();
  std::vector<Task> tasks = make_tasks(e, exe);

  // Ready: tasks not done whose predecessor (if any) is done. Train tasks enqueue their
  // evaluation when they finish.
  std::vector<bool> is_follow_up(tasks.size(), false);
  for (const Task& t : tasks) {
    if (t.follow_up >= 0) is_follow_up[static_cast<std::size_t>(t.follow_up)] = true;
  }
  std::vector<std::size_t> queue;
  int finished = 0;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    if (path_exists(tasks[i].done_marker)) {
      ++finished;
      const int f = tasks[i].follow_up;
      if (f >= 0 && !path_exists(tasks[static_cast<std::size_t>(f)].done_marker)) {
        queue.push_back(static_cast<std::size_t>(f));
      }
    } else if (!is_follow_up[i]) {
      queue.push_back(i);
    }
  }
  int runs_done = 0;
  for (const RunSpec& r : e.runs) runs_done += path_exists(r.dir + "/eval.json") ? 1 : 0;
  std::printf(
      "experiment '%s': %zu training runs (%d finished), %zu evaluations of trained policies, "
      "%zu baseline evaluations; %zu of %zu tasks to do; %d worker processes; results in %s\n",
      e.name.c_str(), e.runs.size(), runs_done, e.runs.size(),
      e.baselines.size() * e.scene_files.size(), tasks.size() - finished, tasks.size(), jobs,
      root.c_str());
  if (dry_run) {
    for (const std::size_t i : queue) {
      const bool resume =
          std::find(tasks[i].args.begin(), tasks[i].args.end(), "--resume") != tasks[i].args.end();
      std::printf("  %s%s\n", tasks[i].label.c_str(), resume ? " (resume)" : "");
    }
    return 0;
  }
  std::fflush(stdout);
  struct sigaction action {};
  action.sa_handler = on_signal;
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);

  std::map<pid_t, std::size_t> running;
  std::vector<std::string> failures;
  std::size_t next = 0;
  int done = 0;
  bool forwarded = false;
  const long long total = static_cast<long long>(tasks.size() - finished);
  ProgressBar bar("experiment " + e.name, std::max(1LL, total) * 1000);
  while ((next < queue.size() && !g_stop) || !running.empty()) {
    while (!g_stop && next < queue.size() && static_cast<int>(running.size()) < jobs) {
      const std::size_t i = queue[next++];
      make_folders(tasks[i].done_marker.substr(0, tasks[i].done_marker.find_last_of('/')));
      running[launch(tasks[i])] = i;
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid > 0) {
      const std::size_t i = running[pid];
      const Task& t = tasks[i];
      running.erase(pid);
      ++done;
      const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && path_exists(t.done_marker);
      if (ok && t.follow_up >= 0) queue.push_back(static_cast<std::size_t>(t.follow_up));
      if (!ok && !g_stop) {
        failures.push_back(
            t.label + " (exit " +
            std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status)) +
            ", log " + t.log + ")");
      }
      continue;
    }
    if (g_stop && !forwarded) {
      forwarded = true;
      // Forward the interruption: each worker checkpoints and exits; a later call resumes.
      for (const auto& [child, index] : running) ::kill(child, SIGINT);
    }
    // Progress: finished tasks plus the fraction of running training runs (from episodes.csv).
    double fraction = done;
    for (const auto& [child, index] : running) {
      for (const RunSpec& r : e.runs) {
        if (tasks[index].done_marker == r.dir + "/eval.json") fraction += run_fraction(r);
      }
    }
    char extra[192];
    std::snprintf(extra, sizeof extra, "tasks done %d, running %zu, queued %zu", done,
                  running.size(), queue.size() - next);
    if (running.size() == 1) {
      // One training run: show its own episode, steps and recent success.
      for (const RunSpec& r : e.runs) {
        if (tasks[running.begin()->second].done_marker != r.dir + "/eval.json") continue;
        const RunProgress p = run_progress(r);
        std::snprintf(extra, sizeof extra, "%s: episode %lld, %lld steps, success(10) %.1f",
                      tasks[running.begin()->second].label.c_str(), p.episodes, p.steps,
                      p.recent_success);
      }
    }
    bar.update(static_cast<long long>(fraction * 1000), extra);
    std::this_thread::sleep_for(std::chrono::milliseconds(g_stop ? 200 : 500));
  }
  bar.finish("");
  if (g_stop) {
    std::fprintf(
        stderr, "experiment interrupted: workers checkpointed; run the same command to continue\n");
    return 130;
  }
  if (!failures.empty()) {
    std::fprintf(stderr, "%zu tasks failed:\n", failures.size());
    for (const auto& f : failures) std::fprintf(stderr, "  %s\n", f.c_str());
    return 1;
  }
  std::printf("experiment '%s': all %zu tasks finished; results in %s (sacnav report %s -o DIR)\n",
              e.name.c_str(), tasks.size(), root.c_str(), root.c_str());
  return 0;
}

}  // namespace

void add_experiment_command(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("experiment", "Run a grid of training runs (algorithms x scenes x seeds)");
  struct Args {
    std::string config, out;
    int jobs = 0;
    bool dry_run = false;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("config", a->config, "Experiment YAML file (see configs/)")->required();
  cmd->add_option("--jobs", a->jobs, "Worker processes (default: the file's, else the core count)");
  cmd->add_option("--out", a->out, "Results root (default: the file's 'out', else runs)");
  cmd->add_flag("--dry-run", a->dry_run, "List the runs and what would happen, run nothing");
  cmd->callback([a] {
    const int code = run_experiment(a->config, a->jobs, a->out, a->dry_run);
    if (code != 0) std::exit(code);
  });
}

}  // namespace sacnav::apps
