#pragma once
// Internal: small file helpers of the experiment runner.
#include <string>
#include <vector>

namespace sacnav::experiment_detail {

/// Creates a folder and its parents; InputError naming it on failure.
void make_folders(const std::string& path);
bool path_exists(const std::string& path);
/// The whole file ("" if it cannot be read).
std::string read_file_or_empty(const std::string& path);
/// The last `count` lines of a text file.
std::vector<std::string> last_lines(const std::string& path, int count);
/// The folder part of a path ("." if none).
std::string folder_of(const std::string& path);
/// An absolute version of `path` (relative to the current folder; not resolving links).
std::string absolute_path(const std::string& path);

/// Progress of a training run from its episodes.csv: rows written, the last row's step total and
/// the success rate over the last 10 episodes.
struct RunProgress {
  long long episodes{0};
  long long steps{0};
  double recent_success{0.0};
};
RunProgress read_run_progress(const std::string& run_dir);

}  // namespace sacnav::experiment_detail
