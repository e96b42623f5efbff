#pragma once
// Adjustable experience pool (EP): controllers that choose the replay buffer's logical capacity
// C_t in [min_capacity, max_capacity] from training signals, every `interval` environment steps.
// Torch-free. The rules and their formulas: docs/ALGORITHMS.md.
//
//   fixed        C_t = initial capacity (the baseline; SAC and PER-SAC)
//   td           Liu & Zou 2018 adaptive memory: grow by `td_step` when the mean |TD| of the old
//                transitions fell since the last adjustment, shrink by `td_step` otherwise
//   exploration  paper-style (default of EP-PER-SAC): C_t follows the exploration ratio of the
//                policy (entropy between its start and the target entropy, or alpha) and the
//                learning progress (mean |TD| relative to its peak), rate-limited
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "sacnav/core/config.hpp"

namespace sacnav {

/// Settings of the experience-pool controller.
struct PoolConfig {
  /// fixed | td | exploration | auto (the algorithm's preset: exploration for ep-per-sac, fixed
  /// otherwise; resolved by resolve_replay_settings() before use)
  std::string rule{"auto"};
  std::int64_t min_capacity{10000};   ///< transitions, C_min
  std::int64_t max_capacity{100000};  ///< transitions, C_max (the buffer's preallocated size)
  std::int64_t initial_capacity{0};   ///< transitions; 0 = C_max for fixed, C_min otherwise
  std::int64_t interval{1000};        ///< environment steps between adjustments (K)

  // td rule (Liu & Zou 2018)
  std::int64_t td_step{5000};       ///< transitions added or removed per adjustment (Delta n)
  std::int64_t td_old_count{1000};  ///< how many of the oldest transitions form the "old" TD error

  // exploration rule (paper-style)
  std::string exploration_signal{"entropy"};  ///< entropy | alpha
  double exploration_weight{0.6};  ///< share of the exploration ratio in the target fraction
  double td_smoothing{0.2};        ///< EMA factor of the mean |TD| per adjustment, (0, 1]
  double max_growth{0.25};         ///< largest relative growth per adjustment
  double max_shrink{0.10};         ///< largest relative shrink per adjustment

  void visit(FieldVisitor& v) {
    v.choice("rule", rule, {"auto", "fixed", "td", "exploration"});
    v.field("min_capacity", min_capacity, "transitions");
    v.field("max_capacity", max_capacity, "transitions");
    v.field("initial_capacity", initial_capacity, "transitions (0 = rule default)");
    v.field("interval", interval, "environment steps between adjustments");
    v.field("td_step", td_step, "transitions per adjustment (td rule)");
    v.field("td_old_count", td_old_count, "oldest transitions averaged (td rule)");
    v.choice("exploration_signal", exploration_signal, {"entropy", "alpha"});
    v.field("exploration_weight", exploration_weight, "share of exploration in [0, 1]");
    v.field("td_smoothing", td_smoothing, "EMA factor in (0, 1]");
    v.field("max_growth", max_growth, "fraction per adjustment");
    v.field("max_shrink", max_shrink, "fraction per adjustment");
  }
};
/// Throws InputError naming `source` and the field for inconsistent values.
void validate_pool_config(const PoolConfig& config, const std::string& source);

/// What the trainer measured since the last adjustment. NaN marks an unknown value.
struct PoolSignals {
  static constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();
  std::int64_t env_steps{0};  ///< environment steps so far
  std::int64_t size{0};       ///< live transitions now
  double entropy{kUnknown};   ///< policy entropy estimate, nats (-mean log pi, recent updates)
  double target_entropy{kUnknown};  ///< SAC target entropy, nats
  double alpha{kUnknown};           ///< entropy temperature now
  double mean_abs_td{kUnknown};     ///< mean |delta| of the samples trained on since last time
  double old_abs_td{kUnknown};      ///< mean last-known |delta| of the oldest transitions
};

class PoolController {
 public:
  virtual ~PoolController() = default;
  virtual const char* rule() const = 0;
  /// Capacity before the first adjustment.
  virtual std::int64_t initial_capacity() const = 0;
  /// The capacity to use from now on, always within [min_capacity, max_capacity].
  virtual std::int64_t adjust(const PoolSignals& signals) = 0;
  /// Environment steps between adjust() calls.
  std::int64_t interval() const { return config_.interval; }
  const PoolConfig& config() const { return config_; }
  /// Internal state for checkpoints (a few numbers); set_state throws InputError naming `source`.
  virtual std::vector<double> state() const = 0;
  virtual void set_state(const std::vector<double>& state, const std::string& source) = 0;

 protected:
  explicit PoolController(const PoolConfig& config) : config_(config) {}
  std::int64_t clamp_capacity(double capacity) const;
  PoolConfig config_;
};

/// Builds the controller named by config.rule (validates the config, InputError naming `source`).
std::unique_ptr<PoolController> make_pool_controller(const PoolConfig& config,
                                                     const std::string& source = "pool");

}  // namespace sacnav
