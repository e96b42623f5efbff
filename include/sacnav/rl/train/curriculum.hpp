#pragma once
// A curriculum over the training worlds (env nav, several worlds): the worlds sorted from easy
// to hard by a difficulty measured on each world (WorldStats of its fixed pair); episodes draw
// only from the easiest fraction, which widens by a step whenever the training success over the
// last `window` episodes at the current stage reaches a threshold. Off by default. Torch-free.
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "sacnav/core/config.hpp"
#include "sacnav/core/rng.hpp"
#include "sacnav/worlds/generator.hpp"

namespace sacnav {

/// The difficulty measures a curriculum can sort by (CurriculumConfig::difficulty).
const std::vector<std::string>& curriculum_difficulties();

struct CurriculumConfig {
  bool enabled{false};
  /// combined (mean of the percentile ranks of ratio, density and 1 / narrowest), ratio
  /// (shortest path / straight line), density, narrowest (narrowest passage: narrower is harder)
  /// or path_length (shortest path, metres).
  std::string difficulty{"combined"};
  double start_fraction{0.25};    ///< easiest fraction of the worlds drawn at first, (0, 1]
  double step_fraction{0.25};     ///< added to the fraction at each widening, (0, 1]
  double success_threshold{0.7};  ///< training success over the window that widens, [0, 1]
  int window{100};                ///< episodes at a stage (and in the mean) before a widening

  void visit(FieldVisitor& v) {
    v.field("enabled", enabled);
    v.choice("difficulty", difficulty, curriculum_difficulties());
    v.field("start_fraction", start_fraction, "fraction of the worlds");
    v.field("step_fraction", step_fraction, "fraction of the worlds");
    v.field("success_threshold", success_threshold, "training success rate");
    v.field("window", window, "episodes");
  }
};

/// Throws InputError naming `source`, the key (curriculum.*) and the value.
void validate_curriculum_config(const CurriculumConfig& config, const std::string& source);

/// Difficulty scores of worlds (higher = harder) from their statistics, per `difficulty`.
std::vector<double> world_difficulties(const std::vector<WorldStats>& stats,
                                       const std::string& difficulty);

class WorldCurriculum {
 public:
  /// `difficulty[i]` of world i (higher = harder); ties keep the world order.
  WorldCurriculum(const std::vector<double>& difficulty, const CurriculumConfig& config);

  int world_count() const { return static_cast<int>(order_.size()); }
  /// Worlds drawable now: the first active() of order().
  int active() const;
  /// World indices from easiest to hardest.
  const std::vector<int>& order() const { return order_; }
  double fraction() const { return fraction_; }
  /// One draw (one rng.below) among the easiest `limit` worlds: a world index.
  int draw(Rng& rng, int limit) const;

  /// A finished training episode; true if it widened the stage.
  bool record(bool success);

  /// The state (fraction, the episodes of the current stage) as bytes for the checkpoint.
  void save(std::vector<char>& out) const;
  /// Restores save()'s bytes; throws InputError naming `source` for malformed data.
  void load(const char* data, std::size_t size, const std::string& source);

 private:
  CurriculumConfig config_;
  std::vector<int> order_;
  double fraction_;
  std::deque<std::uint8_t> outcomes_;  ///< successes at the current stage, newest last
  int successes_{0};                   ///< sum of outcomes_
};

}  // namespace sacnav
