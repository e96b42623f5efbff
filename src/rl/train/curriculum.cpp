// The world curriculum: difficulty scores, the easy-to-hard order and the widening rule.
#include "sacnav/rl/train/curriculum.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "rl/binary_io.hpp"
#include "sacnav/core/error.hpp"

namespace sacnav {

const std::vector<std::string>& curriculum_difficulties() {
  static const std::vector<std::string> names{"combined", "ratio", "density", "narrowest",
                                              "path_length"};
  return names;
}

void validate_curriculum_config(const CurriculumConfig& c, const std::string& source) {
  auto bad = [&](const std::string& key, const std::string& value, const std::string& why) {
    throw InputError(source + ": curriculum." + key + " = " + value + ": " + why);
  };
  const auto& names = curriculum_difficulties();
  if (std::find(names.begin(), names.end(), c.difficulty) == names.end()) {
    bad("difficulty", "'" + c.difficulty + "'",
        "allowed: combined, ratio, density, narrowest, path_length");
  }
  if (!(c.start_fraction > 0.0 && c.start_fraction <= 1.0)) {
    bad("start_fraction", std::to_string(c.start_fraction), "must be in (0, 1]");
  }
  if (!(c.step_fraction > 0.0 && c.step_fraction <= 1.0)) {
    bad("step_fraction", std::to_string(c.step_fraction), "must be in (0, 1]");
  }
  if (!(c.success_threshold >= 0.0 && c.success_threshold <= 1.0)) {
    bad("success_threshold", std::to_string(c.success_threshold), "must be in [0, 1]");
  }
  if (c.window < 1 || c.window > 100000) {
    bad("window", std::to_string(c.window), "must be in [1, 100000]");
  }
}

namespace {

// Percentile rank in [0, 1] of each value (ties share their mean rank); one value: 0.5.
std::vector<double> percentile_ranks(const std::vector<double>& values) {
  const std::size_t n = values.size();
  std::vector<std::size_t> idx(n);
  std::iota(idx.begin(), idx.end(), std::size_t{0});
  std::stable_sort(idx.begin(), idx.end(),
                   [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  std::vector<double> rank(n, 0.5);
  if (n < 2) return rank;
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j + 1 < n && values[idx[j + 1]] == values[idx[i]]) ++j;
    const double mean = 0.5 * static_cast<double>(i + j) / static_cast<double>(n - 1);
    for (std::size_t k = i; k <= j; ++k) rank[idx[k]] = mean;
    i = j + 1;
  }
  return rank;
}

}  // namespace

std::vector<double> world_difficulties(const std::vector<WorldStats>& stats,
                                       const std::string& difficulty) {
  std::vector<double> ratio, density, tightness, length;
  for (const WorldStats& s : stats) {
    ratio.push_back(s.ratio);
    density.push_back(s.density);
    // Narrower is harder; a world without a passage measure (no obstacle on the path) is easiest.
    tightness.push_back(s.narrowest > 0.0 ? 1.0 / s.narrowest : 0.0);
    length.push_back(s.shortest_path);
  }
  if (difficulty == "ratio") return ratio;
  if (difficulty == "density") return density;
  if (difficulty == "narrowest") return tightness;
  if (difficulty == "path_length") return length;
  if (difficulty != "combined") {
    throw InputError("curriculum.difficulty = '" + difficulty + "': unknown difficulty");
  }
  const std::vector<double> a = percentile_ranks(ratio), b = percentile_ranks(density),
                            c = percentile_ranks(tightness);
  std::vector<double> combined(stats.size());
  for (std::size_t i = 0; i < stats.size(); ++i) combined[i] = (a[i] + b[i] + c[i]) / 3.0;
  return combined;
}

WorldCurriculum::WorldCurriculum(const std::vector<double>& difficulty,
                                 const CurriculumConfig& config)
    : config_(config), order_(difficulty.size()), fraction_(config.start_fraction) {
  if (difficulty.empty()) throw InputError("curriculum: no training worlds");
  std::iota(order_.begin(), order_.end(), 0);
  std::stable_sort(order_.begin(), order_.end(),
                   [&](int a, int b) { return difficulty[a] < difficulty[b]; });
}

int WorldCurriculum::active() const {
  const int n = world_count();
  // The epsilon keeps 0.25 * 400 at 100 worlds (not 101 from rounding).
  const int k = static_cast<int>(std::ceil(fraction_ * n - 1e-9));
  return std::clamp(k, 1, n);
}

int WorldCurriculum::draw(Rng& rng, int limit) const {
  const int k = std::clamp(limit, 1, world_count());
  return order_[rng.below(static_cast<std::uint64_t>(k))];
}

bool WorldCurriculum::record(bool success) {
  if (active() == world_count()) return false;  // widest stage: nothing left to decide
  outcomes_.push_back(success ? 1 : 0);
  successes_ += success ? 1 : 0;
  if (static_cast<int>(outcomes_.size()) > config_.window) {
    successes_ -= outcomes_.front();
    outcomes_.pop_front();
  }
  if (static_cast<int>(outcomes_.size()) < config_.window) return false;
  if (successes_ < config_.success_threshold * config_.window - 1e-9) return false;
  fraction_ = std::min(1.0, fraction_ + config_.step_fraction);
  outcomes_.clear();
  successes_ = 0;
  return true;
}

void WorldCurriculum::save(std::vector<char>& out) const {
  rl::ByteWriter w(out);
  w.pod(fraction_);
  w.array(std::vector<std::uint8_t>(outcomes_.begin(), outcomes_.end()));
}

void WorldCurriculum::load(const char* data, std::size_t size, const std::string& source) {
  rl::ByteReader r(data, size, source);
  const double fraction = r.pod<double>();
  std::vector<std::uint8_t> outcomes;
  r.array(outcomes);
  if (r.remaining() != 0) throw InputError(source + ": unexpected data after the curriculum");
  if (!(fraction > 0.0 && fraction <= 1.0)) {
    throw InputError(source + ": curriculum fraction " + std::to_string(fraction) +
                     " outside (0, 1]");
  }
  if (static_cast<int>(outcomes.size()) > config_.window) {
    throw InputError(source + ": curriculum window of " + std::to_string(outcomes.size()) +
                     " episodes, the config has window = " + std::to_string(config_.window));
  }
  int successes = 0;
  for (std::uint8_t o : outcomes) {
    if (o > 1) throw InputError(source + ": curriculum outcome " + std::to_string(o) + " not 0/1");
    successes += o;
  }
  fraction_ = fraction;
  outcomes_.assign(outcomes.begin(), outcomes.end());
  successes_ = successes;
}

}  // namespace sacnav
