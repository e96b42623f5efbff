#pragma once
// Scenario lists as users give them: files, folders (every *.yaml inside but generator.yaml, the
// generator's settings record, sorted by name) and
// comma-separated lists of both. One function, used by training, evaluation and experiments.
#include <string>
#include <vector>

namespace sacnav {

/// Expands `list` ("a.yaml", "worlds/", "a.yaml,b.yaml,worlds/") into scenario file paths, in the
/// order given, each folder's files sorted by name. Throws InputError naming `key` and the path
/// for a missing path or a folder without a *.yaml file, and for an empty list.
std::vector<std::string> expand_scenario_paths(const std::string& list, const std::string& key);

}  // namespace sacnav
