// Learner subcommands: `sacnav train` (SAC on a scenario or on Pendulum) and `sacnav bench
// learner`.
// (`sacnav eval --policy` lives in eval_commands.cpp and loads the policy files written here.)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "apps/cli_util.hpp"
#include "apps/commands.hpp"
#include "rl/agents/sac_agent_testing.hpp"
#include "sacnav/core/config.hpp"
#include "sacnav/core/rng.hpp"
#include "sacnav/rl/agents/sac_agent.hpp"
#include "sacnav/rl/mlp_policy.hpp"
#include "sacnav/rl/nn/learner_threads.hpp"
#include "sacnav/rl/train/algorithms.hpp"
#include "sacnav/rl/train/trainer.hpp"

// The commit this program was built from, "-dirty" if its tree had uncommitted changes: defined
// in build_info.cpp, which apps/CMakeLists.txt regenerates at every build.
const char* sacnav_build_commit();

namespace sacnav::apps {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  if (v.empty()) return 0.0;
  const auto i = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

struct BenchArgs {
  std::string hidden{"512,512,512"};
  int threads{1};
  int batch{256};
  int updates{20};
  int rounds{3};
  int obs_dim{12};
  int action_dim{2};
  std::string device{"cpu"};
  int inference_calls{20000};
};

void run_bench_learner(const BenchArgs& args) {
  if (args.threads < 1)
    throw InputError("--threads " + std::to_string(args.threads) + ": must be >= 1");
  if (args.updates < 1 || args.rounds < 1) throw InputError("--updates and --rounds must be >= 1");
  SacConfig config;
  config.hidden = parse_hidden_sizes(args.hidden, "--hidden");
  config.batch_size = args.batch;
  validate_sac_config(config, "--batch/--hidden");
  set_learner_threads(args.threads);
  Rng rng(1);
  SacAgent agent(args.obs_dim, args.action_dim, config, rng, args.device);

  // A fixed random batch (the update's cost does not depend on the values).
  Batch batch(args.batch, args.obs_dim, args.action_dim);
  for (auto& x : batch.obs) x = static_cast<float>(rng.uniform(0, 1));
  for (auto& x : batch.next_obs) x = static_cast<float>(rng.uniform(0, 1));
  for (auto& x : batch.action) x = static_cast<float>(rng.uniform(-1, 1));
  for (auto& x : batch.reward) x = static_cast<float>(rng.normal());
  std::fill(batch.terminal.begin(), batch.terminal.end(), 0.0f);
  std::fill(batch.weight.begin(), batch.weight.end(), 1.0f);

  const double flops = agent.update_flops();
  const auto shapes = agent.update_gemm_shapes();
  for (int i = 0; i < 3; ++i) agent.update(batch, rng);  // warm-up
  time_gemm_shapes(shapes, 1, args.device);

  // Rounds of (updates, the same matrix products alone), interleaved so both see the same load.
  // Process CPU time is recorded too: on a loaded machine it is the steadier measure. The
  // products alone run with `threads` OpenBLAS threads (the hardware's product rate), also where
  // the two-thread update keeps the pool at 1. With 2 threads each round also times the updates
  // with the products on OpenBLAS's 2 threads and the rest on one (the 2-thread mode before the
  // two-thread update), so the two are compared in one run.
  const bool compare_blas_threads = args.threads == 2 && args.device == "cpu";
  std::vector<double> update_rates, gemm_rates, ratios, update_times, cpu_update, cpu_ratios;
  std::vector<double> blas_only_rates;
  auto let_blas_pool_sleep = [] {
    // OpenBLAS's pool threads spin for a while after a parallel product; let them go to sleep
    // before timing the two-thread update, which needs both cores.
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
  };
  for (int r = 0; r < args.rounds; ++r) {
    const auto t0 = Clock::now();
    const double c0 = process_cpu_seconds();
    for (int i = 0; i < args.updates; ++i) {
      const auto t1 = Clock::now();
      agent.update(batch, rng);
      update_times.push_back(seconds_since(t1));
    }
    const double per_update = seconds_since(t0) / args.updates;
    const double cpu_per_update = (process_cpu_seconds() - c0) / args.updates;
    double cpu_per_gemm = 0.0;
    const double per_gemm =
        time_gemm_shapes(shapes, args.updates, args.device, &cpu_per_gemm, args.threads);
    update_rates.push_back(flops / per_update / 1e9);
    gemm_rates.push_back(flops / per_gemm / 1e9);
    ratios.push_back(per_gemm / per_update);
    cpu_update.push_back(cpu_per_update);
    cpu_ratios.push_back(cpu_per_gemm / cpu_per_update);
    if (compare_blas_threads) {
      set_learner_threads_blas_only(2);
      agent.update(batch, rng);
      const auto t2 = Clock::now();
      for (int i = 0; i < args.updates; ++i) agent.update(batch, rng);
      blas_only_rates.push_back(args.updates / seconds_since(t2));
      set_learner_threads(args.threads);
    }
    if (args.threads > 1 && args.device == "cpu") let_blas_pool_sleep();
  }

  // Where one update's time goes: the same updates again with the phases timed.
  SacAgentTesting::time_phases(agent, true);
  for (int i = 0; i < args.updates; ++i) agent.update(batch, rng);
  const auto phase_seconds = SacAgentTesting::phase_seconds(agent);
  SacAgentTesting::time_phases(agent, false);

  // Actor inference for one observation: the torch-free float forward (what eval and ROS use)
  // and LibTorch's path in the agent.
  PolicyFile file;
  file.actor = agent.actor_weights();
  file.beams = args.obs_dim - 2;
  MlpPolicy policy(file);
  std::vector<float> obs(args.obs_dim, 0.5f);
  float action[8];
  std::vector<double> mlp_us, torch_us;
  mlp_us.reserve(args.inference_calls);
  for (int i = 0; i < 200; ++i) policy.act_normalized(obs.data(), action);
  for (int i = 0; i < args.inference_calls; ++i) {
    obs[i % args.obs_dim] = static_cast<float>((i % 97) / 97.0);
    const auto t0 = Clock::now();
    policy.act_normalized(obs.data(), action);
    mlp_us.push_back(seconds_since(t0) * 1e6);
  }
  const int torch_calls = std::min(args.inference_calls, 5000);
  for (int i = 0; i < torch_calls; ++i) {
    const auto t0 = Clock::now();
    agent.act(obs.data(), action, true, rng);
    torch_us.push_back(seconds_since(t0) * 1e6);
  }

  // Batched acting: one act_batch forward for 1 and for 16 observations (median of 200 each).
  nlohmann::json act_batch_us;
  for (int rows : {1, 16}) {
    std::vector<float> many(static_cast<std::size_t>(rows) * args.obs_dim, 0.5f);
    std::vector<float> actions(static_cast<std::size_t>(rows) * args.action_dim);
    std::vector<double> us;
    for (int i = 0; i < 220; ++i) {
      const auto t0 = Clock::now();
      agent.act_batch(many.data(), rows, actions.data(), false, rng);
      if (i >= 20) us.push_back(seconds_since(t0) * 1e6);
    }
    act_batch_us[std::to_string(rows)] = median(us);
  }

  nlohmann::json out;
  out["hidden"] = config.hidden;
  out["batch"] = args.batch;
  out["threads"] = args.threads;
  out["device"] = args.device;
  out["threading"] = learner_threading();
  out["blas_core"] = learner_blas_core();
  nlohmann::json phases;
  for (int p = 0; p < SacAgentTesting::kPhases; ++p) {
    phases[SacAgentTesting::kPhaseNames[p]] =
        phase_seconds[static_cast<std::size_t>(p)] * 1e6 / args.updates;
  }
  out["update_phases_us"] = phases;
  out["act_batch_us"] = act_batch_us;
  out["updates_timed"] = args.updates * args.rounds;
  out["update_gflop"] = flops / 1e9;
  out["update_ms_median"] = median(update_times) * 1e3;
  out["updates_per_second"] = median(update_rates) * 1e9 / flops;
  out["update_gflops"] = median(update_rates);
  out["sgemm_gflops"] = median(gemm_rates);
  out["ratio"] = median(ratios);
  out["cpu_ms_per_update"] = median(cpu_update) * 1e3;
  out["ratio_cpu_time"] = median(cpu_ratios);
  if (compare_blas_threads) {
    // The same updates with OpenBLAS's 2 threads for the products, one for the rest.
    out["blas_threads_updates_per_second"] = median(blas_only_rates);
    out["blas_threads_ratio"] = median(blas_only_rates) * flops / 1e9 / median(gemm_rates);
  }
  out["actor_inference_us"] = {{"p50", percentile(mlp_us, 0.5)},
                               {"p99", percentile(mlp_us, 0.99)},
                               {"calls", args.inference_calls},
                               {"path", "MlpPolicy (float, torch-free)"}};
  out["actor_inference_torch_us"] = {{"p50", percentile(torch_us, 0.5)},
                                     {"p99", percentile(torch_us, 0.99)},
                                     {"calls", torch_calls}};
  std::printf("%s\n", out.dump().c_str());
}

// ---------------------------------------------------------------------------------------------
// sacnav train

struct TrainArgs {
  sacnav::TrainConfig config;
  std::string config_file, out, resume, hidden;
  bool quiet{false};
};

void run_train(TrainArgs& args, CLI::App& cmd) {
  TrainConfig config;
  std::string source = "command line";
  if (!args.resume.empty()) {
    config = load_run_config(args.resume);
    source = args.resume + "/config.yaml";
    // Only the budget, threads and checkpoint cadence may change on resume.
    if (cmd.count("--episodes")) config.episodes = args.config.episodes;
    if (cmd.count("--steps")) config.steps = args.config.steps;
    if (cmd.count("--threads")) config.threads = args.config.threads;
    if (cmd.count("--checkpoint-every")) config.checkpoint_every = args.config.checkpoint_every;
    args.out = args.resume;
  } else {
    if (!args.config_file.empty()) {
      config = config_from_yaml_file<TrainConfig>(args.config_file);
      source = args.config_file;
    }
    // Command-line flags override the file.
    if (cmd.count("--algo")) config.algo = args.config.algo;
    if (cmd.count("--env")) config.env = args.config.env;
    if (cmd.count("--scenario")) config.scenario = args.config.scenario;
    if (cmd.count("--seed")) config.seed = args.config.seed;
    if (cmd.count("--episodes")) config.episodes = args.config.episodes;
    if (cmd.count("--steps")) config.steps = args.config.steps;
    if (cmd.count("--threads")) config.threads = args.config.threads;
    if (cmd.count("--device")) config.device = args.config.device;
    if (cmd.count("--checkpoint-every")) config.checkpoint_every = args.config.checkpoint_every;
    if (cmd.count("--warmup")) config.warmup_steps = args.config.warmup_steps;
    if (cmd.count("--eval-every")) config.eval_every = args.config.eval_every;
    if (cmd.count("--eval-episodes")) config.eval_episodes = args.config.eval_episodes;
    if (cmd.count("--updates-per-step")) config.updates_per_step = args.config.updates_per_step;
    if (cmd.count("--update-every")) config.update_every = args.config.update_every;
    if (cmd.count("--n-step")) config.n_step = args.config.n_step;
    if (cmd.count("--envs")) config.envs = args.config.envs;
    if (cmd.count("--hidden")) config.sac.hidden = parse_hidden_sizes(args.hidden, "--hidden");
    if (args.out.empty()) throw InputError("option --out: required (the run folder)");
  }
  validate_train_config(config, source);  // every field, before any work starts
  // "auto" -> the algorithm's preset (written resolved into config.yaml)
  resolve_replay_settings(config.replay, config.algo, algorithm_has_entropy(config.algo));

  TrainOptions options;
  options.out_dir = args.out;
  options.config_source = source;
  options.commit = sacnav_build_commit();
  options.version = SACNAV_VERSION;
  options.resume = !args.resume.empty();
  // Testing hook (tests/apps/learner_cli_test.cpp): a NaN in one update's batch.
  if (const char* nan_at = std::getenv("SACNAV_TESTING_NAN_AT_UPDATE")) {
    char* end = nullptr;
    options.nan_at_update = std::strtoll(nan_at, &end, 10);
    if (end == nan_at || *end != '\0' || options.nan_at_update < 1) {
      throw InputError(std::string("environment variable SACNAV_TESTING_NAN_AT_UPDATE = '") +
                       nan_at + "': expected an update number >= 1");
    }
  }
  const long long total = config.episodes > 0 ? config.episodes : config.steps;
  auto bar = std::make_shared<ProgressBar>(config.algo + " " + config.env, total);
  if (!args.quiet) {
    options.on_episode = [bar, &config](const TrainProgress& p) {
      char extra[160];
      std::snprintf(extra, sizeof extra, "ep %d  success(20) %.2f  return %.1f  %s  upd/s %.1f",
                    p.episodes_done, p.recent_success, p.record->episode_return,
                    p.record->outcome.c_str(), p.updates_per_second);
      bar->update(config.episodes > 0 ? p.episodes_done : p.steps_done, extra);
    };
  }
  const TrainStatus status = train(config, options);
  if (!args.quiet) bar->finish();
  if (status == TrainStatus::kInterrupted) {
    std::fprintf(stderr,
                 "sacnav train: interrupted; checkpoint written to %s/checkpoint. Continue with: "
                 "sacnav train --resume %s\n",
                 args.out.c_str(), args.out.c_str());
    std::fflush(nullptr);
    std::exit(130);
  }
  std::printf("%s\n", read_text_file(args.out + "/eval.json").c_str());
}

void add_train_command(CLI::App& app) {
  auto args = std::make_shared<TrainArgs>();
  CLI::App* cmd =
      app.add_subcommand("train", "Train SAC or TD3 on a scenario (or Pendulum) into a run folder");
  TrainConfig& c = args->config;
  std::string algos;
  for (const std::string& a : algorithm_names()) algos += (algos.empty() ? "" : " | ") + a;
  cmd->add_option("--algo", c.algo, algos + " (unknown values: exit 2)")->capture_default_str();
  cmd->add_option("--env", c.env, "nav (needs --scenario) | pendulum")->capture_default_str();
  cmd->add_option("--scenario", c.scenario,
                  "scenario file, folder or comma-separated list (env nav)");
  cmd->add_option("--config", args->config_file, "YAML file with training settings (TrainConfig)");
  cmd->add_option("--seed", c.seed, "seed of every random stream")->capture_default_str();
  cmd->add_option("--episodes", c.episodes, "budget in episodes");
  cmd->add_option("--steps", c.steps, "budget in environment steps (checked at episode ends)");
  cmd->add_option("--out", args->out, "run folder (config.yaml, meta.json, episodes.csv, ...)");
  cmd->add_option("--hidden", args->hidden,
                  "hidden layer sizes, e.g. 256,256 (default 512,512,512)");
  cmd->add_option("--threads", c.threads,
                  "learner threads (2: the two-thread update, docs/BENCHMARKS.md)")
      ->capture_default_str();
  cmd->add_option("--device", c.device, "cpu | cuda")->capture_default_str();
  cmd->add_option("--checkpoint-every", c.checkpoint_every, "episodes between checkpoints")
      ->capture_default_str();
  cmd->add_option("--warmup", c.warmup_steps, "random-action steps before learning")
      ->capture_default_str();
  cmd->add_option("--updates-per-step", c.updates_per_step, "gradient steps per env step")
      ->capture_default_str();
  cmd->add_option("--update-every", c.update_every,
                  "environment steps per update round (update-to-data ratio = "
                  "updates-per-step / update-every)")
      ->capture_default_str();
  cmd->add_option("--n-step", c.n_step,
                  "environment steps per stored transition (n-step returns, bootstrapped with "
                  "gamma^n; 1 to 100)")
      ->capture_default_str();
  cmd->add_option("--envs", c.envs,
                  "training environments stepped in lockstep (1 to 256); steps and "
                  "--update-every count transitions, N per lockstep")
      ->capture_default_str();
  cmd->add_option("--eval-every", c.eval_every, "episodes between deterministic evaluations")
      ->capture_default_str();
  cmd->add_option("--eval-episodes", c.eval_episodes, "episodes per evaluation")
      ->capture_default_str();
  cmd->add_option("--resume", args->resume, "continue the run in this folder");
  cmd->add_flag("--quiet", args->quiet, "no progress bar");
  cmd->callback([args, cmd] { run_train(*args, *cmd); });
}

CLI::App* subcommand(CLI::App& app, const std::string& name, const std::string& help) {
  try {
    return app.get_subcommand(name);
  } catch (const CLI::OptionNotFound&) {
    return app.add_subcommand(name, help);
  }
}

}  // namespace

void add_learner_commands(CLI::App& app) {
  add_train_command(app);

  CLI::App* bench = subcommand(app, "bench", "Benchmarks");
  bench->require_subcommand(1);
  auto args = std::make_shared<BenchArgs>();
  CLI::App* learner = bench->add_subcommand(
      "learner", "Time SAC updates and actor inference; print one JSON object");
  learner->add_option("--hidden", args->hidden, "hidden layer sizes, e.g. 256,256")
      ->capture_default_str();
  learner
      ->add_option("--threads", args->threads,
                   "learner threads (2: the two-thread update, docs/BENCHMARKS.md)")
      ->capture_default_str();
  learner->add_option("--batch", args->batch, "batch size")->capture_default_str();
  learner->add_option("--updates", args->updates, "updates per timing round")
      ->capture_default_str();
  learner->add_option("--rounds", args->rounds, "timing rounds (median reported)")
      ->capture_default_str();
  learner->add_option("--device", args->device, "cpu or cuda")->capture_default_str();
  learner->add_option("--inference-calls", args->inference_calls, "single-observation forwards")
      ->capture_default_str();
  learner->callback([args] { run_bench_learner(*args); });
}

}  // namespace sacnav::apps
