#include "sacnav/env/scenario_paths.hpp"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "sacnav/core/error.hpp"

namespace sacnav {

std::vector<std::string> expand_scenario_paths(const std::string& list, const std::string& key) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  std::size_t begin = 0;
  while (begin <= list.size()) {
    const std::size_t end = std::min(list.find(',', begin), list.size());
    const std::string item = list.substr(begin, end - begin);
    begin = end + 1;
    if (item.empty()) continue;
    std::error_code error;
    if (fs::is_directory(item, error)) {
      std::vector<std::string> found;
      for (const fs::directory_entry& entry : fs::directory_iterator(item, error)) {
        // generator.yaml is the settings record `scenario generate` writes beside its worlds.
        if (entry.is_regular_file() && entry.path().extension() == ".yaml" &&
            entry.path().filename() != "generator.yaml") {
          found.push_back(entry.path().string());
        }
      }
      if (error) throw InputError(key + " = " + item + ": cannot read folder: " + error.message());
      if (found.empty()) throw InputError(key + " = " + item + ": folder holds no *.yaml scenario");
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (fs::exists(item, error)) {
      files.push_back(item);
    } else {
      throw InputError(key + " = " + item + ": no such file or folder");
    }
  }
  if (files.empty()) throw InputError(key + " = '" + list + "': no scenario given");
  return files;
}

}  // namespace sacnav
