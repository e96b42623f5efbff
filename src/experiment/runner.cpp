#include "sacnav/experiment/runner.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <map>
#include <optional>
#include <thread>

#include "experiment/files.hpp"
#include "sacnav/experiment/claim.hpp"

namespace sacnav {

using experiment_detail::make_folders;
using experiment_detail::path_exists;

namespace {

// ---------------------------------------------------------------------------------------------
// Where a run's state lives.

std::string claim_path(const std::string& root, const std::string& tag) {
  return root + "/claims/" + tag + ".claim";
}
std::string failed_path(const std::string& root, const std::string& tag) {
  return root + "/claims/" + tag + ".failed";
}
std::string train_marker(const std::string& dir) {
  return dir + "/eval.json";
}
std::string evaluation_marker(const std::string& dir) {
  return dir + "/evaluation/eval.json";
}
bool run_done(const GridRun& run) {
  if (run.kind == GridRunKind::kBaseline) return path_exists(run.dir + "/eval.json");
  return path_exists(train_marker(run.dir)) && path_exists(evaluation_marker(run.dir));
}
int tasks_of(const GridRun& run) {
  return run.kind == GridRunKind::kTrain ? 2 : 1;
}
int tasks_done(const GridRun& run) {
  if (run.kind == GridRunKind::kBaseline) return path_exists(run.dir + "/eval.json") ? 1 : 0;
  return (path_exists(train_marker(run.dir)) ? 1 : 0) +
         (path_exists(train_marker(run.dir)) && path_exists(evaluation_marker(run.dir)) ? 1 : 0);
}

/// A failed run's record: exit code, host, time, log.
struct FailureRecord {
  int exit_code{0};
  std::string host, log, step;
  double time{0.0};
};

void write_failure(const std::string& path, const FailureRecord& f) {
  nlohmann::json j = {{"exit_code", f.exit_code},
                      {"host", f.host},
                      {"time", f.time},
                      {"log", f.log},
                      {"step", f.step}};
  write_file_atomic(path, j.dump(2) + "\n");
}

std::optional<FailureRecord> read_failure(const std::string& path) {
  const std::string text = experiment_detail::read_file_or_empty(path);
  if (text.empty()) return std::nullopt;
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  FailureRecord f;
  f.exit_code = j.value("exit_code", 0);
  f.host = j.value("host", "");
  f.time = j.value("time", 0.0);
  f.log = j.value("log", "");
  f.step = j.value("step", "");
  return f;
}

std::string host_name() {
  char buffer[256] = {0};
  if (::gethostname(buffer, sizeof buffer - 1) != 0) return "unknown";
  return buffer;
}

// ---------------------------------------------------------------------------------------------
// Worker processes.

/// One worker process: a command line and its log.
struct Task {
  std::vector<std::string> args;
  std::string log;
  std::string marker;  ///< the file whose existence means the task succeeded
  std::string step;    ///< train, resume, eval or baseline
  bool training{false};
};

/// The next task of a run that is not done.
Task next_task(const Grid& grid, const GridRun& run, const std::string& program) {
  const std::string sampled = std::to_string(grid.eval_sampled);
  const std::string seed = std::to_string(grid.eval_seed);
  Task t;
  if (run.kind == GridRunKind::kBaseline) {
    t.args = {program,     "eval",  "--planner", run.planner, "--scenario", run.scene_file,
              "--sampled", sampled, "--seed",    seed,        "--out",      run.dir};
    t.log = run.log;
    t.marker = run.dir + "/eval.json";
    t.step = "baseline";
    return t;
  }
  if (!path_exists(train_marker(run.dir))) {
    t.args = {program, "train", "--quiet"};
    const bool resume = path_exists(run.dir + "/checkpoint/state.bin");
    if (resume) {
      t.args.insert(t.args.end(), {"--resume", run.dir});
    } else {
      t.args.insert(t.args.end(), {"--config", run.request, "--out", run.dir});
    }
    t.log = run.log;
    t.marker = train_marker(run.dir);
    t.step = resume ? "resume" : "train";
    t.training = true;
    return t;
  }
  // The trained policy is evaluated on the scene its run folder holds (written by the trainer).
  t.args = {program,      "eval",
            "--policy",   run.dir + "/policy.sacnav",
            "--scenario", run.dir + "/scenario.yaml",
            "--sampled",  sampled,
            "--seed",     seed,
            "--out",      run.dir + "/evaluation"};
  t.log = run.eval_log;
  t.marker = evaluation_marker(run.dir);
  t.step = "eval";
  return t;
}

pid_t launch(const Task& task) {
  make_folders(experiment_detail::folder_of(task.marker));
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) {
    const int fd = ::open(task.log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
    }
    ::setpgid(0, 0);  // the worker gets a terminal's signals only through us
    std::vector<std::string> args = task.args;
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    std::_Exit(127);
  }
  return pid;
}

/// One line per worker start in <root>/claims/<tag>.history: host, PID, time, step (appended with
/// O_APPEND: lines of concurrent writers do not interleave).
void append_history(const std::string& root, const GridRun& run, const Task& task) {
  char line[512];
  std::snprintf(line, sizeof line, "%s %lld %.3f %s\n", host_name().c_str(),
                static_cast<long long>(::getpid()), unix_time_now(), task.step.c_str());
  const std::string path = root + "/claims/" + run.tag + ".history";
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) return;
  const std::size_t length = std::strlen(line);
  if (::write(fd, line, length) != static_cast<ssize_t>(length)) {
    std::fprintf(stderr, "warning: %s: could not append\n", path.c_str());
  }
  ::close(fd);
}

int exit_code_of(int status) {
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

volatile sig_atomic_t g_stop = 0;
extern "C" void on_stop(int) {
  g_stop = 1;
}

/// Fraction of a training run's budget done, from its episodes.csv.
double run_fraction(const GridRun& run) {
  if (path_exists(train_marker(run.dir))) return 1.0;
  const auto p = experiment_detail::read_run_progress(run.dir);
  const bool by_steps = run.train.episodes == 0;
  const double done = by_steps ? static_cast<double>(p.steps) : static_cast<double>(p.episodes);
  const double budget =
      by_steps ? static_cast<double>(run.train.steps) : static_cast<double>(run.train.episodes);
  return budget > 0 ? std::min(1.0, done / budget) : 0.0;
}

}  // namespace

std::vector<int> select_runs(const Grid& grid, const RunnerOptions& options) {
  std::vector<int> selected;
  if (options.task >= 0) {
    if (options.task >= static_cast<int>(grid.runs.size())) {
      throw InputError("option --task: " + std::to_string(options.task) + " is outside the grid: " +
                       grid.source + " expands to " + std::to_string(grid.runs.size()) +
                       " runs (0 to " + std::to_string(grid.runs.size() - 1) + ", see --list)");
    }
    selected.push_back(options.task);
    return selected;
  }
  for (const GridRun& run : grid.runs) {
    if (in_shard(run, options.shard)) selected.push_back(run.index);
  }
  return selected;
}

void prepare_results_folder(const Grid& grid, const std::vector<int>& selected) {
  try {
    for (const char* sub : {"/logs", "/claims", "/requests"}) make_folders(grid.root + sub);
    nlohmann::json runs = nlohmann::json::array();
    for (const GridRun& run : grid.runs) {
      const std::string prefix = grid.root + "/";
      const auto relative = [&prefix](const std::string& p) {
        return p.rfind(prefix, 0) == 0 ? p.substr(prefix.size()) : p;
      };
      nlohmann::json r = {{"index", run.index},
                          {"id", run.id},
                          {"tag", run.tag},
                          {"kind", run.kind == GridRunKind::kTrain ? "train" : "baseline"},
                          {"dir", relative(run.dir)},
                          {"log", relative(run.log)}};
      if (run.kind == GridRunKind::kTrain) {
        r["eval_log"] = relative(run.eval_log);
        r["episodes"] = run.train.episodes;
        r["steps"] = run.train.steps;
      }
      runs.push_back(r);
    }
    const nlohmann::json manifest = {{"name", grid.config.name},
                                     {"source", grid.source},
                                     {"stale_after", grid.config.stale_after},
                                     {"runs", runs}};
    write_file_atomic(grid.root + "/grid.json", manifest.dump(1) + "\n");
    for (const int i : selected) {
      const GridRun& run = grid.runs[static_cast<std::size_t>(i)];
      if (run.kind == GridRunKind::kTrain)
        write_file_atomic(run.request, config_to_yaml(run.train));
    }
  } catch (const InputError& error) {
    throw InputError("results folder " + grid.root + " is not writable: " + error.what());
  } catch (const std::runtime_error& error) {
    throw InputError("results folder " + grid.root + " is not writable: " + error.what());
  }
}

void list_grid(const Grid& grid, std::FILE* out) {
  std::fprintf(out, "# %zu runs of experiment '%s' (%s); index id state\n", grid.runs.size(),
               grid.config.name.c_str(), grid.root.c_str());
  for (const GridRun& run : grid.runs) {
    const char* state = run_done(run)                                    ? "done"
                        : path_exists(claim_path(grid.root, run.tag))    ? "claimed"
                        : path_exists(failed_path(grid.root, run.tag))   ? "failed"
                        : path_exists(run.dir + "/checkpoint/state.bin") ? "resumable"
                                                                         : "pending";
    std::fprintf(out, "%d %s %s\n", run.index, run.id.c_str(), state);
  }
}

int run_grid(const Grid& grid, const RunnerOptions& options) {
  const std::vector<int> selected = select_runs(grid, options);
  prepare_results_folder(grid, selected);
  int jobs = options.jobs > 0 ? options.jobs : grid.config.jobs;
  if (jobs <= 0) jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const double stale_after =
      options.stale_after > 0 ? options.stale_after : grid.config.stale_after;
  const double heartbeat_every = std::clamp(stale_after / 5.0, 0.5, 60.0);
  const double started = unix_time_now();

  // Summary: runs and tasks of this process's share.
  std::size_t train_runs = 0, baseline_runs = 0;
  int train_done = 0;
  long long task_total = 0, task_finished = 0;
  for (const int i : selected) {
    const GridRun& run = grid.runs[static_cast<std::size_t>(i)];
    (run.kind == GridRunKind::kTrain ? train_runs : baseline_runs) += 1;
    if (run.kind == GridRunKind::kTrain && path_exists(train_marker(run.dir))) ++train_done;
    task_total += tasks_of(run);
    task_finished += tasks_done(run);
  }
  std::string share;
  if (options.task >= 0) {
    share = " (task " + std::to_string(options.task) + ": " +
            grid.runs[static_cast<std::size_t>(options.task)].id + ")";
  } else if (options.shard.count > 1) {
    share = " (shard " + std::to_string(options.shard.index) + "/" +
            std::to_string(options.shard.count) + " of " + std::to_string(grid.runs.size()) +
            " runs)";
  }
  std::fprintf(options.out,
               "experiment '%s'%s: %zu training runs (%d finished), %zu evaluations of trained "
               "policies, %zu baseline evaluations; %lld of %lld tasks to do; %d worker "
               "processes; results in %s\n",
               grid.config.name.c_str(), share.c_str(), train_runs, train_done, train_runs,
               baseline_runs, task_total - task_finished, task_total, jobs, grid.root.c_str());
  if (options.dry_run) {
    for (const int i : selected) {
      const GridRun& run = grid.runs[static_cast<std::size_t>(i)];
      if (run_done(run)) continue;
      const Task t = next_task(grid, run, options.program);
      const bool resume = std::find(t.args.begin(), t.args.end(), "--resume") != t.args.end();
      const bool claimed = path_exists(claim_path(grid.root, run.tag));
      std::fprintf(options.out, "  %s %s%s%s\n", t.step.c_str(), run.id.c_str(),
                   resume ? " (resume)" : "", claimed ? " (claimed by another process)" : "");
    }
    return 0;
  }
  std::fflush(options.out);

  struct sigaction action {
  }, old_int{}, old_term{};
  g_stop = 0;
  action.sa_handler = on_stop;
  sigemptyset(&action.sa_mask);
  ::sigaction(SIGINT, &action, &old_int);
  ::sigaction(SIGTERM, &action, &old_term);

  // Runs not done, in grid order; a run claimed by another process stays here until it is done
  // there, released (then we take it) or stale (then we take it over and it resumes).
  std::vector<int> waiting;
  for (const int i : selected) {
    if (!run_done(grid.runs[static_cast<std::size_t>(i)])) waiting.push_back(i);
  }
  struct Active {
    int run{0};
    Claim claim;
    Task task;
  };
  std::map<pid_t, Active> running;
  std::vector<std::string> failures;
  int finished_here = 0;
  auto last_heartbeat = std::chrono::steady_clock::now();

  const auto fail = [&](const GridRun& run, const Task& task, int code, const std::string& why) {
    FailureRecord f{code, host_name(), task.log, task.step, unix_time_now()};
    write_failure(failed_path(grid.root, run.tag), f);
    failures.push_back(run.id + ": " + task.step + " " + why + " (exit " + std::to_string(code) +
                       ", log " + task.log + ")");
  };

  while (!g_stop) {
    // Start runs while slots are free.
    for (auto it = waiting.begin();
         it != waiting.end() && static_cast<int>(running.size()) < jobs && !g_stop;) {
      const GridRun& run = grid.runs[static_cast<std::size_t>(*it)];
      if (run_done(run)) {
        it = waiting.erase(it);
        continue;
      }
      // Failed in another process since we started: reported, not retried by us.
      if (const auto f = read_failure(failed_path(grid.root, run.tag));
          f && f->time >= started && !path_exists(claim_path(grid.root, run.tag))) {
        failures.push_back(run.id + ": failed on " + f->host + " (exit " +
                           std::to_string(f->exit_code) + ", log " + f->log + ")");
        it = waiting.erase(it);
        continue;
      }
      std::optional<Claim> claim = Claim::try_acquire(claim_path(grid.root, run.tag), stale_after);
      if (!claim) {
        ++it;
        continue;
      }
      if (run_done(run)) {  // finished elsewhere between our check and the claim
        claim->release();
        it = waiting.erase(it);
        continue;
      }
      ::unlink(failed_path(grid.root, run.tag).c_str());
      Task task = next_task(grid, run, options.program);
      append_history(grid.root, run, task);
      const pid_t pid = launch(task);
      running.emplace(pid, Active{*it, std::move(*claim), std::move(task)});
      it = waiting.erase(it);
    }
    if (running.empty() && waiting.empty()) break;

    // Reap finished workers; a finished training is followed by its evaluation, same claim.
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid > 0 && running.count(pid)) {
      Active active = std::move(running.at(pid));
      running.erase(pid);
      const GridRun& run = grid.runs[static_cast<std::size_t>(active.run)];
      const int code = exit_code_of(status);
      const bool ok = code == 0 && path_exists(active.task.marker);
      if (g_stop) {
        active.claim.release();
        break;
      }
      if (ok && !run_done(run)) {
        Task task = next_task(grid, run, options.program);
        append_history(grid.root, run, task);
        const pid_t next = launch(task);
        active.task = std::move(task);
        running.emplace(next, std::move(active));
      } else if (ok) {
        active.claim.release();
        ++finished_here;
      } else {
        fail(run, active.task, code, "failed");
        active.claim.release();
      }
      continue;
    }

    // Heartbeats of our claims. A claim taken over as stale (we were suspended past the timeout)
    // is no longer ours: its worker is killed before it writes into a folder another process owns.
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - last_heartbeat).count() >= heartbeat_every) {
      last_heartbeat = now;
      for (auto it = running.begin(); it != running.end();) {
        if (it->second.claim.refresh()) {
          ++it;
          continue;
        }
        ::kill(it->first, SIGKILL);
        ::waitpid(it->first, nullptr, 0);
        failures.push_back(grid.runs[static_cast<std::size_t>(it->second.run)].id +
                           ": claim taken over by another process (stale heartbeat); worker "
                           "stopped");
        it = running.erase(it);
      }
    }

    // Progress: finished tasks plus the fraction of the running trainings.
    if (options.on_progress) {
      GridProgress p;
      p.tasks_total = task_total - task_finished;
      long long done_now = 0;
      for (const int i : selected) done_now += tasks_done(grid.runs[static_cast<std::size_t>(i)]);
      p.tasks_done = static_cast<double>(done_now - task_finished);
      for (const auto& [child, active] : running) {
        if (active.task.training) {
          p.tasks_done += run_fraction(grid.runs[static_cast<std::size_t>(active.run)]);
        }
      }
      char extra[256];
      std::snprintf(extra, sizeof extra, "running %zu, waiting %zu, done here %d", running.size(),
                    waiting.size(), finished_here);
      if (running.size() == 1 && running.begin()->second.task.training) {
        const GridRun& run = grid.runs[static_cast<std::size_t>(running.begin()->second.run)];
        const auto progress = experiment_detail::read_run_progress(run.dir);
        std::snprintf(extra, sizeof extra, "%s: episode %lld, %lld steps, success(10) %.1f",
                      run.id.c_str(), progress.episodes, progress.steps, progress.recent_success);
      } else if (running.empty() && !waiting.empty()) {
        std::snprintf(extra, sizeof extra, "waiting for %zu runs claimed by other processes",
                      waiting.size());
      }
      p.detail = extra;
      options.on_progress(p);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(running.empty() ? 1000 : 300));
  }

  // Interrupted: each worker checkpoints and exits; claims are released so a later call (or
  // another process) resumes at once.
  if (g_stop) {
    for (const auto& [child, active] : running) ::kill(child, SIGINT);
    for (auto& [child, active] : running) {
      ::waitpid(child, nullptr, 0);
      active.claim.release();
    }
    ::sigaction(SIGINT, &old_int, nullptr);
    ::sigaction(SIGTERM, &old_term, nullptr);
    std::fprintf(stderr,
                 "experiment interrupted: workers checkpointed; run the same command to "
                 "continue\n");
    return 130;
  }
  ::sigaction(SIGINT, &old_int, nullptr);
  ::sigaction(SIGTERM, &old_term, nullptr);
  if (!failures.empty()) {
    std::fprintf(stderr, "%zu runs failed:\n", failures.size());
    for (const auto& f : failures) std::fprintf(stderr, "  %s\n", f.c_str());
    return 1;
  }
  std::fprintf(options.out,
               "experiment '%s': all %lld tasks finished; results in %s (sacnav report %s -o "
               "DIR)\n",
               grid.config.name.c_str(), task_total, grid.root.c_str(), grid.root.c_str());
  return 0;
}

}  // namespace sacnav
