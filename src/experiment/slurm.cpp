#include "sacnav/experiment/slurm.hpp"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <sstream>

#include "experiment/files.hpp"
#include "sacnav/core/error.hpp"
#include "sacnav/experiment/runner.hpp"
#include "sacnav/sim/scenario.hpp"

namespace sacnav {

namespace {

/// Weights in the matrix products of an actor (12 inputs -> hidden -> 2 x 2 outputs) and one
/// critic (14 inputs -> hidden -> 1): what an update's cost grows with.
double weights_of(const std::vector<int>& hidden) {
  const auto chain = [&hidden](double in, double out) {
    double total = 0.0, previous = in;
    for (const int h : hidden) {
      total += previous * h;
      previous = h;
    }
    return total + previous * out;
  };
  return chain(12, 4) + chain(14, 1);
}

std::string quote(const std::string& text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

std::string find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream folders(path ? path : "");
  std::string folder;
  while (std::getline(folders, folder, ':')) {
    if (folder.empty()) continue;
    const std::string candidate = folder + "/" + name;
    struct stat st {};
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
        ::access(candidate.c_str(), X_OK) == 0) {
      return candidate;
    }
  }
  return "";
}

/// Runs a program and returns its exit code and standard output (standard error passes through).
int run_capture(const std::vector<std::string>& args, std::string& output) {
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) throw std::runtime_error("pipe failed");
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    ::dup2(pipe_fds[1], 1);
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
    std::vector<std::string> copy = args;
    std::vector<char*> argv;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    std::_Exit(127);
  }
  ::close(pipe_fds[1]);
  char buffer[4096];
  ssize_t n = 0;
  while ((n = ::read(pipe_fds[0], buffer, sizeof buffer)) > 0 || (n < 0 && errno == EINTR)) {
    if (n > 0) output.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(pipe_fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

std::string job_id_of(const std::string& parsable) {
  std::string id = parsable.substr(0, parsable.find_first_of(";\n"));
  while (!id.empty() && std::isspace(static_cast<unsigned char>(id.back()))) id.pop_back();
  return id;
}

}  // namespace

double update_cost_ms(const std::vector<int>& hidden, int batch_size) {
  // Measured CPU ms per update, 1 thread, batch 256: 3x512 and 2x256 from docs/BENCHMARKS.md
  // ("Quiet-window re-measurement"), 2x64 from its 1366 updates/s per core (docs/REPRODUCTION.md).
  struct Point {
    double weights, ms;
  };
  const Point points[] = {{weights_of({64, 64}), 0.73},
                          {weights_of({256, 256}), 6.9},
                          {weights_of({512, 512, 512}), 49.4}};
  const double w = weights_of(hidden);
  double ms = 0.0;
  if (w <= points[0].weights) {
    ms = points[0].ms * w / points[0].weights;
  } else {
    // Linear between neighbouring points; beyond the largest, along its last segment.
    std::size_t k = 1;
    while (k + 1 < std::size(points) && w > points[k].weights) ++k;
    const Point& a = points[k - 1];
    const Point& b = points[k];
    ms = a.ms + (b.ms - a.ms) * (w - a.weights) / (b.weights - a.weights);
  }
  return std::max(0.3, ms * static_cast<double>(batch_size) / 256.0);
}

double estimate_run_seconds(const GridRun& run) {
  if (run.kind == GridRunKind::kBaseline) return 300.0;
  const TrainConfig& c = run.train;
  int max_steps = c.nav.max_steps;
  if (max_steps <= 0) {
    try {
      max_steps = load_scenario(run.scene_file).max_steps;
    } catch (const InputError&) {
      max_steps = 1000;
    }
  }
  const double steps =
      c.episodes > 0 ? static_cast<double>(c.episodes) * max_steps : static_cast<double>(c.steps);
  // Update rounds every update_every steps after warm-up, updates_per_step updates each.
  const double updates = std::max(0.0, steps - static_cast<double>(c.warmup_steps)) *
                         c.updates_per_step / std::max(1, c.update_every);
  // EP-PER-SAC's composite priority evaluates the target critics once more: ~10 % (BENCHMARKS.md).
  const double per_update = update_cost_ms(c.sac.hidden, c.sac.batch_size) / 1000.0 *
                            (c.algo == "ep-per-sac" ? 1.1 : 1.0);
  // Evaluations: periodic ones plus the final one, at most max_steps steps each, ~0.1 ms a step
  // (policy forward and simulator step); start-up and the policy evaluation: a minute.
  const double evaluations =
      (c.eval_every > 0 && c.episodes > 0 ? c.episodes / c.eval_every : 1) * c.eval_episodes + 60;
  return updates * per_update + evaluations * max_steps * 1e-4 + 60.0;
}

std::string slurm_time(double seconds) {
  const long long minutes = static_cast<long long>(std::ceil(std::max(60.0, seconds) / 60.0));
  char text[64];
  std::snprintf(text, sizeof text, "%lld-%02lld:%02lld:00", minutes / 1440, (minutes / 60) % 24,
                minutes % 60);
  return text;
}

int submit_slurm(const Grid& grid, const SlurmOptions& options, std::FILE* out) {
  const std::string sbatch = find_on_path("sbatch");
  if (sbatch.empty() && !options.dry_run) {
    throw InputError(
        "--slurm: sbatch not found on PATH (install Slurm's client commands or run "
        "on a login node; --dry-run only writes the job scripts)");
  }
  if (grid.runs.empty()) throw InputError(grid.source + ": the grid has no runs");
  std::vector<int> all;
  for (const GridRun& run : grid.runs) all.push_back(run.index);
  prepare_results_folder(grid, all);
  const std::string folder = grid.root + "/slurm";
  experiment_detail::make_folders(folder + "/logs");

  // Time limit per task: the longest run's upper bound plus a quarter and five minutes.
  double longest = 0.0;
  const GridRun* longest_run = nullptr;
  for (const GridRun& run : grid.runs) {
    const double seconds = estimate_run_seconds(run);
    if (seconds > longest) longest = seconds, longest_run = &run;
  }
  const std::string estimated = slurm_time(longest * 1.25 + 300.0);
  const std::string time = options.time.empty() ? estimated : options.time;
  const int cpus = options.cpus_per_task > 0 ? options.cpus_per_task : grid.config.threads;
  std::string cost;
  if (longest_run != nullptr && longest_run->kind == GridRunKind::kTrain) {
    char text[160];
    std::snprintf(text, sizeof text,
                  " (every episode at its step limit, %.1f CPU ms per update from the measured "
                  "costs in docs/BENCHMARKS.md)",
                  update_cost_ms(longest_run->train.sac.hidden, longest_run->train.sac.batch_size));
    cost = text;
  }
  std::fprintf(
      out, "slurm: %zu array tasks; longest run %s: at most %.2f h%s; time limit per task %s%s\n",
      grid.runs.size(), longest_run ? longest_run->id.c_str() : "-", longest / 3600.0, cost.c_str(),
      time.c_str(), options.time.empty() ? " (estimated)" : " (--time)");

  const std::string cwd = experiment_detail::absolute_path(".");
  const auto common = [&](std::string& s) {
    if (!options.partition.empty()) s += "#SBATCH --partition=" + options.partition + "\n";
    if (!options.account.empty()) s += "#SBATCH --account=" + options.account + "\n";
    if (!options.qos.empty()) s += "#SBATCH --qos=" + options.qos + "\n";
    s += "#SBATCH --chdir=" + cwd + "\n";
  };
  std::string experiment_args = quote(options.config_path);
  if (!options.out_root.empty()) experiment_args += " --out " + quote(options.out_root);
  if (options.stale_after > 0) {
    experiment_args += " --stale-after " + std::to_string(options.stale_after);
  }

  // The array: one task per run of the grid, in the grid's order (`--list`).
  std::string g = "#!/bin/bash\n";
  g += "# Written by sacnav experiment --slurm: one array task per run of " + grid.source + " (" +
       std::to_string(grid.runs.size()) + " runs, see sacnav experiment CONFIG --list).\n";
  g += "#SBATCH --job-name=sacnav-" + grid.config.name + "\n";
  g += "#SBATCH --array=0-" + std::to_string(grid.runs.size() - 1) +
       (options.max_parallel > 0 ? "%" + std::to_string(options.max_parallel) : "") + "\n";
  g += "#SBATCH --ntasks=1\n";
  g += "#SBATCH --cpus-per-task=" + std::to_string(cpus) + "\n";
  g += "#SBATCH --time=" + time + "\n";
  if (!options.mem.empty()) g += "#SBATCH --mem=" + options.mem + "\n";
  common(g);
  g += "#SBATCH --output=" + folder + "/logs/%A_%a.out\n";
  g += "#SBATCH --open-mode=append\n";
  // 120 s before the time limit the run's processes (not this shell) get SIGTERM: sacnav
  // checkpoints and exits 130, and this script puts the task back in the queue.
  g += "#SBATCH --signal=TERM@120\n";
  g += "#SBATCH --requeue\n";
  for (std::string line : options.sbatch_lines) {
    if (line.rfind("#SBATCH", 0) != 0) line = "#SBATCH " + line;
    g += line + "\n";
  }
  g += "set -u\n";
  g += "srun --ntasks=1 " + quote(options.program) + " experiment " + experiment_args +
       " --task \"$SLURM_ARRAY_TASK_ID\" --jobs 1\n";
  g += "code=$?\n";
  g += "# 130: interrupted by the time-limit warning (a scancel also stops this shell, so it does\n"
       "# not get here): requeue, the run resumes from its checkpoint.\n";
  g += "if [ \"$code\" -eq 130 ]; then\n"
       "  scontrol requeue \"${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}\" && exit 0\n"
       "fi\n";
  g += "exit \"$code\"\n";

  // The report: after every array task has ended (afterany), whatever their results.
  std::string r = "#!/bin/bash\n";
  r += "# Written by sacnav experiment --slurm: status and report of " + grid.root + ".\n";
  r += "#SBATCH --job-name=sacnav-" + grid.config.name + "-report\n";
  r += "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n#SBATCH --time=0-01:00:00\n";
  common(r);
  r += "#SBATCH --output=" + folder + "/logs/report_%j.out\n";
  r += quote(options.program) + " experiment status " + quote(grid.root) + "\n";
  r += "status=$?\n";
  r += quote(options.program) + " report " + quote(grid.root) + " -o " +
       quote(grid.root + "/report") + " || exit $?\n";
  r += "exit $status\n";

  const std::string grid_script = folder + "/grid.sbatch",
                    report_script = folder + "/report.sbatch";
  try {
    write_file_atomic(grid_script, g);
    write_file_atomic(report_script, r);
  } catch (const std::runtime_error& error) {
    throw InputError("results folder " + grid.root + " is not writable: " + error.what());
  }
  ::chmod(grid_script.c_str(), 0755);
  ::chmod(report_script.c_str(), 0755);
  std::fprintf(out, "slurm: wrote %s and %s\n", grid_script.c_str(), report_script.c_str());
  if (options.dry_run) {
    std::fprintf(out, "slurm: --dry-run: nothing submitted (sbatch %s)\n", grid_script.c_str());
    return 0;
  }

  std::string output;
  if (run_capture({sbatch, "--parsable", grid_script}, output) != 0) {
    throw std::runtime_error("sbatch refused " + grid_script + " (its message is above)");
  }
  const std::string array_job = job_id_of(output);
  output.clear();
  if (run_capture({sbatch, "--parsable", "--dependency=afterany:" + array_job, report_script},
                  output) != 0) {
    throw std::runtime_error("sbatch refused " + report_script +
                             " (its message is above; the array " + array_job + " was submitted)");
  }
  const std::string report_job = job_id_of(output);
  std::fprintf(out, "slurm: submitted array job %s (%zu tasks) and report job %s\n",
               array_job.c_str(), grid.runs.size(), report_job.c_str());
  std::fprintf(out, "array_job=%s\nreport_job=%s\n", array_job.c_str(), report_job.c_str());
  std::fprintf(out, "slurm: follow with: sacnav experiment status %s\n", grid.root.c_str());
  return 0;
}

}  // namespace sacnav
