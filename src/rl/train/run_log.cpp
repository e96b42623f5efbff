// The run folder's log files: see run_log.hpp.
#include "rl/train/run_log.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>

#include "sacnav/core/config.hpp"
#include "sacnav/core/error.hpp"

namespace sacnav::training {

std::string now_iso8601() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(colon + 2);
    }
  }
  return "unknown";
}

std::string host_name() {
  char name[256] = {0};
  if (gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

void make_dir(const std::string& path) {
  if (mkdir(path.c_str(), 0755) != 0 && errno != EEXIST) {
    throw InputError(path + ": cannot create folder: " + std::strerror(errno));
  }
}

bool file_exists(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0;
}

void truncate_csv(const std::string& path, std::int64_t rows) {
  if (!file_exists(path)) return;
  std::ifstream in(path);
  std::string line, kept;
  std::int64_t n = -1;
  while (n < rows && std::getline(in, line)) {
    kept += line + "\n";
    ++n;
  }
  write_file_atomic(path, kept);
}

std::string csv_number(double x) {
  char text[40];
  std::snprintf(text, sizeof text, "%.9g", x);
  return text;
}

std::string episodes_header(const std::vector<std::pair<std::string, double>>& extra) {
  std::string header =
      "episode,steps,return,outcome,success,alpha,entropy,critic_loss,actor_loss,q_mean,"
      "updates,buffer_size,total_steps,total_updates";
  for (const auto& [name, value] : extra) header += "," + name;
  return header + ",wall_time_s\n";
}

std::string episode_row(const TrainingEpisode& rec) {
  std::string row = std::to_string(rec.episode) + "," + std::to_string(rec.steps) + "," +
                    csv_number(rec.episode_return) + "," + rec.outcome + "," +
                    (rec.success ? "1" : "0") + "," + csv_number(rec.alpha) + "," +
                    csv_number(rec.entropy) + "," + csv_number(rec.critic_loss) + "," +
                    csv_number(rec.actor_loss) + "," + csv_number(rec.q_mean) + "," +
                    std::to_string(rec.updates_in_episode) + "," + std::to_string(rec.buffer_size) +
                    "," + std::to_string(rec.total_steps) + "," + std::to_string(rec.total_updates);
  for (const auto& [name, value] : rec.extra) row += "," + csv_number(value);
  return row + "," + csv_number(rec.wall_time) + "\n";
}

std::string evals_header() {
  return "episode,total_steps,total_updates,episodes,success_rate,collision_rate,timeout_rate,"
         "spl,mean_steps,mean_return\n";
}

std::string evals_row(const PeriodicEvaluation& e) {
  return std::to_string(e.episode) + "," + std::to_string(e.total_steps) + "," +
         std::to_string(e.total_updates) + "," + std::to_string(e.episodes) + "," +
         csv_number(e.success_rate) + "," + csv_number(e.collision_rate) + "," +
         csv_number(e.timeout_rate) + "," + csv_number(e.spl) + "," + csv_number(e.mean_steps) +
         "," + csv_number(e.mean_return) + "\n";
}

}  // namespace sacnav::training
