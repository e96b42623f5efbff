#include "sacnav/rl/replay/experience_pool.hpp"

#include <algorithm>
#include <cmath>

#include "sacnav/core/error.hpp"

namespace sacnav {

namespace {

[[noreturn]] void bad(const std::string& source, const char* key, const std::string& value,
                      const char* expected) {
  throw InputError(source + ": key 'replay.pool." + key + "': " + expected + ", got " + value);
}

bool unknown(double value) {
  return !std::isfinite(value);
}

// Fixed capacity: the baseline.
class FixedPool final : public PoolController {
 public:
  explicit FixedPool(const PoolConfig& config) : PoolController(config) {}
  const char* rule() const override { return "fixed"; }
  std::int64_t initial_capacity() const override {
    return config_.initial_capacity > 0 ? config_.initial_capacity : config_.max_capacity;
  }
  std::int64_t adjust(const PoolSignals&) override { return initial_capacity(); }
  std::vector<double> state() const override { return {}; }
  void set_state(const std::vector<double>& state, const std::string& source) override {
    if (!state.empty()) throw InputError(source + ": fixed pool controller has no state");
  }
};

// Liu & Zou 2018: every K steps compare the mean |TD| of the oldest transitions with its value at
// the previous adjustment; grow by td_step when it fell, shrink by td_step when it did not.
class TdPool final : public PoolController {
 public:
  explicit TdPool(const PoolConfig& config) : PoolController(config), capacity_(initial()) {}
  const char* rule() const override { return "td"; }
  std::int64_t initial_capacity() const override { return initial(); }

  std::int64_t adjust(const PoolSignals& s) override {
    const double current = !unknown(s.old_abs_td) ? s.old_abs_td : s.mean_abs_td;
    if (unknown(current)) return capacity_;  // nothing measured yet
    if (!unknown(previous_)) {
      const double step = static_cast<double>(config_.td_step);
      capacity_ =
          clamp_capacity(static_cast<double>(capacity_) + (current < previous_ ? step : -step));
    }
    previous_ = current;
    return capacity_;
  }
  std::vector<double> state() const override { return {static_cast<double>(capacity_), previous_}; }
  void set_state(const std::vector<double>& state, const std::string& source) override {
    if (state.size() != 2) throw InputError(source + ": td pool controller state needs 2 values");
    capacity_ = clamp_capacity(state[0]);
    previous_ = state[1];
  }

 private:
  std::int64_t initial() const {
    return config_.initial_capacity > 0 ? config_.initial_capacity : config_.min_capacity;
  }
  std::int64_t capacity_;
  double previous_{PoolSignals::kUnknown};
};

// Paper-style rule. Exploration ratio x in [0, 1] (1 at the start, 0 at the target entropy),
// learning-progress ratio q in [0, 1] (smoothed mean |TD| over its peak), target fraction
// f = w x + (1 - w) q, target capacity C* = C_min + f (C_max - C_min), approached at most
// max_growth / max_shrink of the current capacity per adjustment.
class ExplorationPool final : public PoolController {
 public:
  explicit ExplorationPool(const PoolConfig& config)
      : PoolController(config), capacity_(initial()) {}
  const char* rule() const override { return "exploration"; }
  std::int64_t initial_capacity() const override { return initial(); }

  std::int64_t adjust(const PoolSignals& s) override {
    const double x = exploration_ratio(s);
    const double q = progress_ratio(s);
    if (unknown(x) && unknown(q)) return capacity_;  // learning has not started
    const double w = config_.exploration_weight;
    double fraction;
    if (unknown(x)) {
      fraction = q;
    } else if (unknown(q)) {
      fraction = x;
    } else {
      fraction = w * x + (1.0 - w) * q;
    }
    fraction = std::clamp(fraction, 0.0, 1.0);
    last_fraction_ = fraction;
    const double span = static_cast<double>(config_.max_capacity - config_.min_capacity);
    const double target = static_cast<double>(config_.min_capacity) + fraction * span;
    const double current = static_cast<double>(capacity_);
    const double next = std::clamp(target, current * (1.0 - config_.max_shrink),
                                   current * (1.0 + config_.max_growth));
    capacity_ = clamp_capacity(next);
    return capacity_;
  }
  std::vector<double> state() const override {
    return {static_cast<double>(capacity_), start_signal_, td_ema_, td_peak_, last_fraction_};
  }
  void set_state(const std::vector<double>& state, const std::string& source) override {
    if (state.size() != 5) {
      throw InputError(source + ": exploration pool controller state needs 5 values");
    }
    capacity_ = clamp_capacity(state[0]);
    start_signal_ = state[1];
    td_ema_ = state[2];
    td_peak_ = state[3];
    last_fraction_ = state[4];
  }

 private:
  std::int64_t initial() const {
    return config_.initial_capacity > 0 ? config_.initial_capacity : config_.min_capacity;
  }

  // x = (H - H_target) / (H_0 - H_target) or alpha / alpha_0, clipped to [0, 1]; H_0, alpha_0
  // are the first measured values.
  double exploration_ratio(const PoolSignals& s) {
    if (config_.exploration_signal == "alpha") {
      if (unknown(s.alpha)) return PoolSignals::kUnknown;
      if (unknown(start_signal_)) start_signal_ = s.alpha;
      if (start_signal_ <= 0.0) return 0.0;
      return std::clamp(s.alpha / start_signal_, 0.0, 1.0);
    }
    if (unknown(s.entropy) || unknown(s.target_entropy)) return PoolSignals::kUnknown;
    if (unknown(start_signal_)) start_signal_ = s.entropy;
    const double span = start_signal_ - s.target_entropy;
    if (span <= 1e-9) return 0.0;  // started at or below the target: no exploration surplus
    return std::clamp((s.entropy - s.target_entropy) / span, 0.0, 1.0);
  }

  // q = EMA(mean |TD|) / max over time of that EMA.
  double progress_ratio(const PoolSignals& s) {
    if (unknown(s.mean_abs_td)) return PoolSignals::kUnknown;
    td_ema_ = unknown(td_ema_) ? s.mean_abs_td
                               : td_ema_ + config_.td_smoothing * (s.mean_abs_td - td_ema_);
    td_peak_ = unknown(td_peak_) ? td_ema_ : std::max(td_peak_, td_ema_);
    if (td_peak_ <= 0.0) return 0.0;
    return std::clamp(td_ema_ / td_peak_, 0.0, 1.0);
  }

  std::int64_t capacity_;
  double start_signal_{PoolSignals::kUnknown};
  double td_ema_{PoolSignals::kUnknown};
  double td_peak_{PoolSignals::kUnknown};
  double last_fraction_{PoolSignals::kUnknown};
};

}  // namespace

void validate_pool_config(const PoolConfig& c, const std::string& source) {
  if (c.rule != "fixed" && c.rule != "td" && c.rule != "exploration") {
    bad(source, "rule", "'" + c.rule + "'",
        c.rule == "auto" ? "expected fixed, td or exploration (auto is resolved from the algorithm)"
                         : "expected fixed, td or exploration");
  }
  if (c.min_capacity < 1)
    bad(source, "min_capacity", std::to_string(c.min_capacity), "expected >= 1");
  if (c.max_capacity < c.min_capacity) {
    bad(source, "max_capacity", std::to_string(c.max_capacity), "expected >= min_capacity");
  }
  if (c.initial_capacity != 0 &&
      (c.initial_capacity < c.min_capacity || c.initial_capacity > c.max_capacity)) {
    bad(source, "initial_capacity", std::to_string(c.initial_capacity),
        "expected 0 or within [min_capacity, max_capacity]");
  }
  if (c.interval < 1) bad(source, "interval", std::to_string(c.interval), "expected >= 1");
  if (c.td_step < 1) bad(source, "td_step", std::to_string(c.td_step), "expected >= 1");
  if (c.td_old_count < 1) {
    bad(source, "td_old_count", std::to_string(c.td_old_count), "expected >= 1");
  }
  if (c.exploration_signal != "entropy" && c.exploration_signal != "alpha") {
    bad(source, "exploration_signal", "'" + c.exploration_signal + "'",
        "expected entropy or alpha");
  }
  if (!(c.exploration_weight >= 0.0 && c.exploration_weight <= 1.0)) {
    bad(source, "exploration_weight", std::to_string(c.exploration_weight), "expected [0, 1]");
  }
  if (!(c.td_smoothing > 0.0 && c.td_smoothing <= 1.0)) {
    bad(source, "td_smoothing", std::to_string(c.td_smoothing), "expected (0, 1]");
  }
  if (!(c.max_growth >= 0.0 && std::isfinite(c.max_growth))) {
    bad(source, "max_growth", std::to_string(c.max_growth), "expected >= 0");
  }
  if (!(c.max_shrink >= 0.0 && c.max_shrink < 1.0)) {
    bad(source, "max_shrink", std::to_string(c.max_shrink), "expected [0, 1)");
  }
}

std::int64_t PoolController::clamp_capacity(double capacity) const {
  if (!std::isfinite(capacity)) return config_.min_capacity;
  const double clamped = std::clamp(std::round(capacity), static_cast<double>(config_.min_capacity),
                                    static_cast<double>(config_.max_capacity));
  return static_cast<std::int64_t>(clamped);
}

std::unique_ptr<PoolController> make_pool_controller(const PoolConfig& config,
                                                     const std::string& source) {
  validate_pool_config(config, source);
  if (config.rule == "td") return std::make_unique<TdPool>(config);
  if (config.rule == "exploration") return std::make_unique<ExplorationPool>(config);
  return std::make_unique<FixedPool>(config);
}

}  // namespace sacnav
