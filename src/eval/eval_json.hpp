#pragma once
// The pieces of eval.json shared by the one-world and the many-world files (internal to
// src/eval; the schema is in docs/METRICS.md).
#include <nlohmann/json.hpp>
#include <vector>

#include "sacnav/eval/evaluator.hpp"

namespace sacnav::eval_json {

nlohmann::json summary(const EvalSummary& summary);
nlohmann::json config(const EvalConfig& config);
/// Episodes with their metrics, and their trajectories where recorded.
nlohmann::json episodes(const std::vector<EpisodeRecord>& records);

}  // namespace sacnav::eval_json
