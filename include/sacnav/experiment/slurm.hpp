#pragma once
// A grid as a Slurm job array: one array task per run (`sacnav experiment CONFIG --task
// $SLURM_ARRAY_TASK_ID`), and a report job that runs after the array (afterany).
#include <cstdio>
#include <string>
#include <vector>

#include "sacnav/experiment/grid.hpp"

namespace sacnav {

/// Options of `sacnav experiment CONFIG --slurm`.
struct SlurmOptions {
  std::string partition;  ///< --partition (empty: the cluster's default)
  std::string time;       ///< --time per array task (empty: the estimate, see estimate_run_seconds)
  int cpus_per_task{0};   ///< --cpus-per-task (0: the config's threads)
  std::string mem;        ///< --mem (empty: the cluster's default)
  int max_parallel{0};    ///< the array's % limit (0: none)
  std::string account, qos;
  std::vector<std::string> sbatch_lines;  ///< extra lines, "--gres=gpu:1" or "#SBATCH --gres=..."
  bool dry_run{false};                    ///< write the scripts, submit nothing
  std::string program;                    ///< the sacnav program the tasks run (absolute path)
  std::string config_path;                ///< the experiment file (absolute path)
  std::string out_root;     ///< --out given to sacnav experiment (empty: the config's)
  double stale_after{0.0};  ///< > 0: passed on as --stale-after
};

/// CPU milliseconds of one SAC update (1 thread) for the given hidden layers, from a table of
/// measured figures (batch 256, 2-core AMD EPYC VM, 2026-12-13): 3x512 49.4 ms and 2x256 6.9 ms
/// (docs/BENCHMARKS.md), 2x64 0.73 ms (1366 updates/s, docs/REPRODUCTION.md); interpolated in the
/// number of weights of the actor and a critic, scaled by batch size; at least 0.3 ms.
double update_cost_ms(const std::vector<int>& hidden, int batch_size);

/// Upper bound of a run's wall time in seconds: every episode at its step limit, one update per
/// step after warm-up at update_cost_ms, plus evaluations and start-up. Baselines: a few minutes.
double estimate_run_seconds(const GridRun& run);

/// "D-HH:MM:SS" (Slurm's time format), rounded up to whole minutes.
std::string slurm_time(double seconds);

/// Writes <root>/slurm/grid.sbatch and report.sbatch; unless dry_run, submits both with sbatch
/// (the report with --dependency=afterany on the array) and prints the job ids. Returns 0; throws
/// InputError for sbatch not on PATH or a folder that cannot be written, std::runtime_error when
/// sbatch refuses a job.
int submit_slurm(const Grid& grid, const SlurmOptions& options, std::FILE* out);

}  // namespace sacnav
