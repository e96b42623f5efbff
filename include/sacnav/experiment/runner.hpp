#pragma once
// Running a grid: worker processes (`sacnav train`, `sacnav eval`) started by this process, each
// run claimed in <root>/claims/ so that shards, array tasks and repeated calls on several machines
// share one results folder without training a run twice. Finished runs (their done markers
// present) are skipped; interrupted ones (a checkpoint present) resume.
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "sacnav/experiment/grid.hpp"

namespace sacnav {

/// Progress of a grid, reported about twice a second while it runs.
struct GridProgress {
  long long tasks_total{0};  ///< tasks (trainings, evaluations) this process has to do
  double tasks_done{0.0};    ///< finished ones plus the fraction of the running trainings
  std::string detail;        ///< one line: counts, or the single running run's episode
};

/// What part of the grid to run and how.
struct RunnerOptions {
  std::string program;      ///< the sacnav program that workers run (absolute path)
  int jobs{0};              ///< parallel workers (0: the config's, else the core count)
  Shard shard;              ///< this process's share (1/1: everything)
  int task{-1};             ///< >= 0: exactly this run (Grid::runs[task]) and nothing else
  bool dry_run{false};      ///< print what would run, run nothing
  double stale_after{0.0};  ///< > 0: overrides the config's claim timeout, seconds
  std::FILE* out{stdout};   ///< the summary lines
  std::function<void(const GridProgress&)> on_progress;
};

/// The runs a process with these options is responsible for (indices into grid.runs). Throws
/// InputError if options.task is outside the grid.
std::vector<int> select_runs(const Grid& grid, const RunnerOptions& options);

/// Writes <root>/grid.json (the expanded grid: ids, kinds, folders, logs; read by `status`),
/// <root>/logs, <root>/claims and every selected training run's request file. Throws InputError
/// if the results folder cannot be created or written.
void prepare_results_folder(const Grid& grid, const std::vector<int>& selected);

/// Runs the selected part of the grid. Returns the exit code: 0 all done, 1 some failed,
/// 130 interrupted (SIGINT/SIGTERM: workers checkpoint, claims are released).
int run_grid(const Grid& grid, const RunnerOptions& options);

/// Prints the grid (index, id, state) to `out`.
void list_grid(const Grid& grid, std::FILE* out);

/// State of one run of a results folder.
enum class RunState { kDone, kRunning, kStale, kFailed, kPending };
const char* run_state_name(RunState state);

/// `sacnav experiment status ROOT`: per run done / running (host, heartbeat age) / stale / failed
/// (exit code, last log lines) / pending, then totals. Reads ROOT/grid.json. Returns 0 only when
/// every run is done, 1 otherwise; InputError if ROOT holds no grid.json.
int print_status(const std::string& root, double stale_after, std::FILE* out);

}  // namespace sacnav
