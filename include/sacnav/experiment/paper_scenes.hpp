#pragma once
// The registry of the paper's scenes: scenarios/paper/SCENES, one name per line in the paper's
// order (`#` starts a comment), each naming <name>.yaml beside it. The one list used by sacnav
// demo, the benchmarks, the tests and tools/report.py. Header-only on purpose: the torch-free
// layers' tests and benchmarks read it without linking the experiment library.
#include <cstddef>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sacnav/core/config.hpp"
#include "sacnav/core/error.hpp"

namespace sacnav {

/// The file, inside a scene folder, that lists the paper's scenes.
inline constexpr const char* kPaperSceneList = "SCENES";

/// The scene names listed in `<folder>/SCENES`, in order. Throws InputError naming the file and
/// the line for a missing file, an empty list, a repeated name or a name without its
/// `<folder>/<name>.yaml`.
inline std::vector<std::string> paper_scene_names(const std::string& folder) {
  const std::string path = folder + "/" + kPaperSceneList;
  std::istringstream lines(read_text_file(path));
  std::vector<std::string> names;
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    const std::string name = line.substr(first, line.find_last_not_of(" \t\r") + 1 - first);
    const std::string where = path + ":" + std::to_string(number) + ": scene '" + name + "'";
    for (const std::string& seen : names) {
      if (seen == name) throw InputError(where + " is listed twice");
    }
    if (!std::ifstream(folder + "/" + name + ".yaml").good()) {
      throw InputError(where + ": no file " + folder + "/" + name + ".yaml");
    }
    names.push_back(name);
  }
  if (names.empty()) throw InputError(path + ": lists no scene");
  return names;
}

}  // namespace sacnav
