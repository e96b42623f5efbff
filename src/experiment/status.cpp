// `sacnav experiment status ROOT`: the state of every run of a results folder, from its files only
// (grid.json, done markers, claims, failure records, logs), so it works from any machine that
// mounts the folder, while the grid runs.
#include <nlohmann/json.hpp>

#include <cmath>
#include <map>

#include "experiment/files.hpp"
#include "sacnav/core/error.hpp"
#include "sacnav/experiment/claim.hpp"
#include "sacnav/experiment/runner.hpp"

namespace sacnav {

using experiment_detail::path_exists;

const char* run_state_name(RunState state) {
  switch (state) {
    case RunState::kDone:
      return "done";
    case RunState::kRunning:
      return "running";
    case RunState::kStale:
      return "stale";
    case RunState::kFailed:
      return "failed";
    case RunState::kPending:
      return "pending";
  }
  return "?";
}

int print_status(const std::string& root, double stale_after, std::FILE* out) {
  const std::string manifest_path = root + "/grid.json";
  const std::string text = experiment_detail::read_file_or_empty(manifest_path);
  if (text.empty()) {
    throw InputError(root +
                     ": not an experiment results folder (no grid.json; run sacnav "
                     "experiment CONFIG first)");
  }
  const nlohmann::json manifest = nlohmann::json::parse(text, nullptr, false);
  if (manifest.is_discarded() || !manifest.contains("runs")) {
    throw InputError(manifest_path + ": not a valid grid manifest");
  }
  if (!(stale_after > 0)) stale_after = manifest.value("stale_after", 600.0);
  const double now = unix_time_now();
  std::map<RunState, int> totals;
  std::fprintf(out, "experiment '%s' in %s (%zu runs; a claim is stale after %.0f s)\n",
               manifest.value("name", "").c_str(), root.c_str(), manifest["runs"].size(),
               stale_after);
  for (const auto& r : manifest["runs"]) {
    const std::string id = r.value("id", ""), tag = r.value("tag", "");
    const std::string dir = root + "/" + r.value("dir", "");
    const bool train = r.value("kind", "") == "train";
    const bool done =
        train ? path_exists(dir + "/eval.json") && path_exists(dir + "/evaluation/eval.json")
              : path_exists(dir + "/eval.json");
    const std::string claim_file = root + "/claims/" + tag + ".claim";
    const std::string failed_file = root + "/claims/" + tag + ".failed";
    const std::optional<ClaimInfo> claim = done ? std::nullopt : read_claim(claim_file);
    RunState state = RunState::kPending;
    if (done) {
      state = RunState::kDone;
    } else if (claim) {
      state = now - claim->heartbeat <= stale_after ? RunState::kRunning : RunState::kStale;
    } else if (path_exists(failed_file)) {
      state = RunState::kFailed;
    }
    ++totals[state];
    std::string detail;
    char buffer[512];
    const auto progress = [&]() {
      if (!train) return std::string();
      const auto p = experiment_detail::read_run_progress(dir);
      const long long episodes = r.value("episodes", 0LL), steps = r.value("steps", 0LL);
      std::snprintf(buffer, sizeof buffer, ", %lld/%lld %s", episodes > 0 ? p.episodes : p.steps,
                    episodes > 0 ? episodes : steps, episodes > 0 ? "episodes" : "steps");
      return std::string(buffer);
    };
    if (state == RunState::kRunning || state == RunState::kStale) {
      std::snprintf(buffer, sizeof buffer, " on %s pid %lld, heartbeat %.0f s ago",
                    claim->host.c_str(), static_cast<long long>(claim->pid),
                    std::max(0.0, now - claim->heartbeat));
      detail = buffer + progress();
    } else if (state == RunState::kPending && train && path_exists(dir + "/checkpoint/state.bin")) {
      detail = " (resumable" + progress() + ")";
    }
    std::fprintf(out, "%-8s %s%s\n", run_state_name(state), id.c_str(), detail.c_str());
    if (state == RunState::kFailed) {
      const nlohmann::json f =
          nlohmann::json::parse(experiment_detail::read_file_or_empty(failed_file), nullptr, false);
      const std::string log = f.is_object() ? f.value("log", "") : root + "/" + r.value("log", "");
      if (f.is_object()) {
        std::fprintf(out, "         %s exited with %d on %s; log %s\n", f.value("step", "").c_str(),
                     f.value("exit_code", 0), f.value("host", "").c_str(), log.c_str());
      }
      for (const auto& line : experiment_detail::last_lines(log, 5)) {
        std::fprintf(out, "         | %s\n", line.c_str());
      }
    }
  }
  std::fprintf(out, "total %zu: %d done, %d running, %d stale, %d failed, %d pending\n",
               manifest["runs"].size(), totals[RunState::kDone], totals[RunState::kRunning],
               totals[RunState::kStale], totals[RunState::kFailed], totals[RunState::kPending]);
  return totals[RunState::kDone] == static_cast<int>(manifest["runs"].size()) ? 0 : 1;
}

}  // namespace sacnav
