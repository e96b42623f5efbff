// sacnav experiment CONFIG.yaml: a grid of algorithms x scenes x seeds (src/experiment), locally
// (--jobs), as a shard (--shard I/N), one run (--task K, or SLURM_ARRAY_TASK_ID), or as a Slurm
// job array (--slurm); sacnav experiment status ROOT. This file only parses flags.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "apps/cli_util.hpp"
#include "apps/commands.hpp"
#include "sacnav/experiment/experiment_config.hpp"
#include "sacnav/experiment/grid.hpp"
#include "sacnav/experiment/runner.hpp"
#include "sacnav/experiment/slurm.hpp"

namespace sacnav::apps {

namespace {

struct ExperimentArgs {
  std::string config, out, shard;
  int jobs = 0;
  int task = -1;
  double stale_after = 0.0;
  bool dry_run = false, list = false, slurm = false;
  SlurmOptions slurm_options;
};

std::string make_absolute(const std::string& path) {
  if (!path.empty() && path[0] == '/') return path;
  char buffer[4096];
  if (::getcwd(buffer, sizeof buffer) == nullptr) return path;
  return std::string(buffer) + "/" + path;
}

std::string paper_scenes_dir() {
  return std::string(SACNAV_SOURCE_DIR) + "/scenarios/paper";
}

/// "--task 3", or the array index of a Slurm array task when no flag says otherwise.
int task_index(const ExperimentArgs& a, const CLI::App& cmd) {
  if (cmd.count("--task")) {
    if (a.task < 0) throw InputError("option --task: must be >= 0, got " + std::to_string(a.task));
    return a.task;
  }
  if (cmd.count("--shard") || a.slurm || a.list) return -1;
  const char* array_index = std::getenv("SLURM_ARRAY_TASK_ID");
  if (array_index == nullptr || *array_index == '\0') return -1;
  char* end = nullptr;
  const long value = std::strtol(array_index, &end, 10);
  if (*end != '\0' || value < 0) {
    throw InputError(std::string("SLURM_ARRAY_TASK_ID: expected a task index, got '") +
                     array_index + "'");
  }
  return static_cast<int>(value);
}

void run(ExperimentArgs& a, const CLI::App& cmd) {
  if (a.config.empty()) throw InputError("sacnav experiment: give an experiment file (CONFIG)");
  const int task = task_index(a, cmd);
  if (a.slurm && (cmd.count("--shard") || cmd.count("--task"))) {
    throw InputError("option --slurm: cannot be combined with --shard or --task");
  }
  for (const char* option : {"--partition", "--time", "--cpus-per-task", "--mem", "--max-parallel",
                             "--account", "--qos", "--sbatch"}) {
    if (cmd.count(option) && !a.slurm) {
      throw InputError(std::string("option ") + option + ": only with --slurm");
    }
  }
  if (a.slurm_options.cpus_per_task < 0 || a.slurm_options.max_parallel < 0) {
    throw InputError("options --cpus-per-task and --max-parallel: must be >= 0");
  }
  if (cmd.count("--shard") && cmd.count("--task")) {
    throw InputError("options --shard and --task: give one of them");
  }
  if (cmd.count("--stale-after") && !(a.stale_after > 0)) {
    throw InputError("option --stale-after: must be > 0 seconds");
  }
  const ExperimentConfig config = load_experiment_config(a.config, paper_scenes_dir());
  const Grid grid = expand_grid(config, a.config, paper_scenes_dir(), a.out);
  if (a.list) {
    list_grid(grid, stdout);
    return;
  }
  if (a.slurm) {
    a.slurm_options.program = self_executable();
    a.slurm_options.config_path = make_absolute(a.config);
    a.slurm_options.out_root = a.out.empty() ? "" : make_absolute(a.out);
    a.slurm_options.stale_after = a.stale_after;
    a.slurm_options.dry_run = a.dry_run;
    const int code = submit_slurm(grid, a.slurm_options, stdout);
    if (code != 0) std::exit(code);
    return;
  }
  RunnerOptions options;
  options.program = self_executable();
  options.jobs = a.jobs;
  if (cmd.count("--shard")) options.shard = parse_shard(a.shard);
  options.task = task;
  options.dry_run = a.dry_run;
  options.stale_after = a.stale_after;
  auto bar = std::make_shared<ProgressBar>("experiment " + config.name, 1000);
  options.on_progress = [bar](const GridProgress& p) {
    const double fraction = p.tasks_total > 0 ? p.tasks_done / double(p.tasks_total) : 1.0;
    bar->update(static_cast<long long>(fraction * 1000), p.detail);
  };
  const int code = run_grid(grid, options);
  if (!a.dry_run && code == 0) bar->finish("");
  if (code != 0) std::exit(code);
}

}  // namespace

void add_experiment_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "experiment",
      "Run a grid of training runs (algorithms x scenes x seeds): locally, as a shard, one task, "
      "or as a Slurm job array");
  auto a = std::make_shared<ExperimentArgs>();
  cmd->add_option("config", a->config, "Experiment YAML file (see configs/)");
  cmd->add_option("--jobs", a->jobs, "Worker processes (default: the file's, else the core count)");
  cmd->add_option("--out", a->out, "Results root (default: the file's 'out', else runs)");
  cmd->add_flag("--dry-run", a->dry_run,
                "List what would run (with --slurm: write the job scripts, submit nothing)");
  cmd->add_flag("--list", a->list, "Print the grid's runs with their index and id, run nothing");
  cmd->add_option("--shard", a->shard,
                  "Run only shard I of N (I/N): the runs whose id hashes to it");
  cmd->add_option("--task", a->task,
                  "Run exactly run K of the grid (see --list); default under Slurm: "
                  "SLURM_ARRAY_TASK_ID");
  cmd->add_option("--stale-after", a->stale_after,
                  "Seconds without a heartbeat after which another process's claim on a run is "
                  "taken over (default: the file's stale_after, 600)");
  cmd->add_flag("--slurm", a->slurm,
                "Write OUT/<name>/slurm/grid.sbatch (an array, one task per run) and a report "
                "job, and submit both with sbatch");
  auto& s = a->slurm_options;
  cmd->add_option("--partition", s.partition, "Slurm partition");
  cmd->add_option("--time", s.time, "Slurm time limit per task (default: estimated)");
  cmd->add_option("--cpus-per-task", s.cpus_per_task, "Slurm CPUs per task (default: threads)");
  cmd->add_option("--mem", s.mem, "Slurm memory per task, e.g. 4G");
  cmd->add_option("--max-parallel", s.max_parallel, "Array tasks running at once (the % limit)");
  cmd->add_option("--account", s.account, "Slurm account");
  cmd->add_option("--qos", s.qos, "Slurm quality of service");
  cmd->add_option("--sbatch", s.sbatch_lines,
                  "Extra #SBATCH line for the array, e.g. --sbatch=--constraint=avx512 "
                  "(repeatable)");

  auto* status = cmd->add_subcommand(
      "status",
      "Per run done / running / stale / failed / pending, and totals; exit 0 only "
      "when every run is done");
  struct StatusArgs {
    std::string root;
    double stale_after = 0.0;
  };
  auto st = std::make_shared<StatusArgs>();
  status->add_option("root", st->root, "Experiment results folder (OUT/<name>)")->required();
  status->add_option("--stale-after", st->stale_after,
                     "Seconds after which a heartbeat is stale (default: the grid's)");
  status->callback([st] {
    const int code = print_status(st->root, st->stale_after, stdout);
    if (code != 0) std::exit(code);
  });
  cmd->callback([a, cmd, status] {
    if (status->parsed()) return;
    run(*a, *cmd);
  });
}

}  // namespace sacnav::apps
