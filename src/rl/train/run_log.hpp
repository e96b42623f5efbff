#pragma once
// The run folder's log files (internal to the train room): meta.json's host facts, episodes.csv
// and evals.csv rows, folder and CSV helpers.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "sacnav/rl/train/trainer.hpp"

namespace sacnav::training {

std::string now_iso8601();
std::string cpu_model();
std::string host_name();
/// Creates `path` (one level); InputError if it cannot.
void make_dir(const std::string& path);
bool file_exists(const std::string& path);
/// Keeps the first `rows` data rows (after the header) of a CSV file, rewriting it atomically.
void truncate_csv(const std::string& path, std::int64_t rows);
/// "%.9g".
std::string csv_number(double x);

/// episodes.csv header with the replay's extra columns.
std::string episodes_header(const std::vector<std::pair<std::string, double>>& extra);
std::string episode_row(const TrainingEpisode& record);
/// evals.csv header and rows.
std::string evals_header();
std::string evals_row(const PeriodicEvaluation& e);

}  // namespace sacnav::training
