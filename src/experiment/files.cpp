#include "experiment/files.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fstream>
#include <sstream>

#include "sacnav/core/error.hpp"

namespace sacnav::experiment_detail {

void make_folders(const std::string& path) {
  std::string partial;
  for (std::size_t i = 0; i <= path.size(); ++i) {
    if (i == path.size() || path[i] == '/') {
      if (!partial.empty() && ::mkdir(partial.c_str(), 0755) != 0 && errno != EEXIST) {
        throw InputError(path + ": cannot create folder: " + std::strerror(errno));
      }
    }
    if (i < path.size()) partial += path[i];
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
    throw InputError(path + ": cannot create folder: not a folder");
  }
}

bool path_exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

std::string read_file_or_empty(const std::string& path) {
  std::ifstream in(path);
  if (!in) return "";
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> last_lines(const std::string& path, int count) {
  std::ifstream in(path);
  std::deque<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    // A progress bar drawn with carriage returns: keep its last state.
    const auto cr = line.find_last_of('\r', line.size() > 1 ? line.size() - 2 : 0);
    if (cr != std::string::npos && cr + 1 < line.size()) line = line.substr(cr + 1);
    lines.push_back(line);
    if (static_cast<int>(lines.size()) > count) lines.pop_front();
  }
  return {lines.begin(), lines.end()};
}

std::string folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string absolute_path(const std::string& path) {
  if (!path.empty() && path[0] == '/') return path;
  char buffer[PATH_MAX];
  if (::getcwd(buffer, sizeof buffer) == nullptr) return path;
  std::string p = path;
  while (p.rfind("./", 0) == 0) p = p.substr(2);
  if (p.empty() || p == ".") return buffer;
  return std::string(buffer) + "/" + p;
}

RunProgress read_run_progress(const std::string& run_dir) {
  RunProgress p;
  std::ifstream in(run_dir + "/episodes.csv");
  std::string line;
  std::vector<std::string> cells;
  const auto split = [&cells](const std::string& text) {
    cells.clear();
    std::stringstream fields(text);
    std::string cell;
    while (std::getline(fields, cell, ',')) cells.push_back(cell);
  };
  if (!std::getline(in, line)) return p;
  // Column positions from the header, so that added columns do not break this.
  split(line);
  const auto column = [&cells](const char* name) {
    return std::find(cells.begin(), cells.end(), name) - cells.begin();
  };
  const std::ptrdiff_t success_column = column("success"), steps_column = column("total_steps");
  std::vector<int> recent;
  while (std::getline(in, line)) {
    ++p.episodes;
    split(line);
    const auto at = [&cells](std::ptrdiff_t k) {
      return k < static_cast<std::ptrdiff_t>(cells.size()) ? cells[static_cast<std::size_t>(k)]
                                                           : std::string();
    };
    recent.push_back(at(success_column) == "1" ? 1 : 0);
    p.steps = std::atoll(at(steps_column).c_str());
  }
  const std::size_t n = std::min<std::size_t>(10, recent.size());
  int sum = 0;
  for (std::size_t i = recent.size() - n; i < recent.size(); ++i) sum += recent[i];
  p.recent_success = n > 0 ? static_cast<double>(sum) / static_cast<double>(n) : 0.0;
  return p;
}

}  // namespace sacnav::experiment_detail
