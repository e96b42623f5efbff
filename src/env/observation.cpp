#include "sacnav/env/observation.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sacnav/env/nav_env.hpp"

namespace sacnav {

void ObservationConfig::visit(FieldVisitor& v) {
  const ObservationPreset before = preset;
  v.enumeration(
      "preset", preset,
      {{"paper", ObservationPreset::kPaper}, {"generalist", ObservationPreset::kGeneralist}});
  // A reader that changed the preset starts the remaining fields from the preset's values.
  if (preset != before) *this = observation_preset(preset);
  v.field("lidar_beams", lidar_beams, "rays (0 = the scene's lidar)");
  v.field("fov_deg", fov_deg, "deg (0 = the scene's lidar)");
  v.field("range_max", range_max, "m (0 = the scene's lidar)");
  v.field("sectors", sectors, "range inputs per scan (0 = one per ray)");
  v.field("distance_scale", distance_scale, "m (0 = arena diagonal)");
  v.field("saturating_distance", saturating_distance);
  v.field("goal_sincos", goal_sincos);
  v.field("previous_action", previous_action);
  v.field("stacked_scans", stacked_scans, "scans");
}

ObservationConfig observation_preset(ObservationPreset preset) {
  ObservationConfig c;
  c.preset = preset;
  if (preset == ObservationPreset::kGeneralist) {
    c.lidar_beams = 108;
    c.fov_deg = 360.0;
    c.range_max = 3.5;
    c.sectors = 36;
    c.distance_scale = 2.0;
    c.saturating_distance = true;
    c.goal_sincos = true;
    c.previous_action = true;
    c.stacked_scans = 3;
  }
  return c;
}

const char* observation_preset_name(ObservationPreset preset) {
  return preset == ObservationPreset::kGeneralist ? "generalist" : "paper";
}

void validate_observation_config(const ObservationConfig& c, const std::string& source) {
  auto bad = [&](const std::string& key, const std::string& what, double value) {
    throw InputError(source + ": key 'observation." + key + "': " + what + ", got " +
                     std::to_string(value));
  };
  if (c.lidar_beams < 0 || c.lidar_beams > 4096)
    bad("lidar_beams", "must be in [0, 4096]", c.lidar_beams);
  if (!(c.fov_deg >= 0.0 && c.fov_deg <= 360.0)) bad("fov_deg", "must be in [0, 360]", c.fov_deg);
  if (!(c.range_max >= 0.0)) bad("range_max", "must be >= 0", c.range_max);
  if (c.sectors < 0) bad("sectors", "must be >= 0", c.sectors);
  if (c.sectors > 0 && c.lidar_beams > 0 && c.sectors > c.lidar_beams) {
    bad("sectors", "must not exceed lidar_beams (" + std::to_string(c.lidar_beams) + ")",
        c.sectors);
  }
  if (!(c.distance_scale >= 0.0)) bad("distance_scale", "must be >= 0", c.distance_scale);
  if (c.stacked_scans < 1 || c.stacked_scans > 16) {
    bad("stacked_scans", "must be in [1, 16]", c.stacked_scans);
  }
}

LidarConfig observation_lidar(const ObservationConfig& c, const LidarConfig& scene) {
  LidarConfig lidar = scene;
  if (c.lidar_beams > 0) lidar.beams = c.lidar_beams;
  if (c.fov_deg > 0.0) {
    // A full circle spaces the rays evenly without a duplicate at +180 deg.
    const double span = c.fov_deg >= 360.0 ? 360.0 - 360.0 / lidar.beams : c.fov_deg;
    lidar.angle_min_deg = -0.5 * (c.fov_deg >= 360.0 ? 360.0 : c.fov_deg);
    lidar.angle_max_deg = lidar.angle_min_deg + span;
  }
  if (c.range_max > 0.0) lidar.range_max = c.range_max;
  return lidar;
}

void apply_observation_sensor(const ObservationConfig& c, Scenario& scenario) {
  const LidarConfig lidar = observation_lidar(c, scenario.lidar);
  if (lidar.beams == scenario.lidar.beams && lidar.angle_min_deg == scenario.lidar.angle_min_deg &&
      lidar.angle_max_deg == scenario.lidar.angle_max_deg &&
      lidar.range_max == scenario.lidar.range_max) {
    return;
  }
  scenario.lidar = lidar;
  scenario.compile();
}

ObservationEncoder::ObservationEncoder(const ObservationConfig& config, int rays, double range_max,
                                       double distance_scale, const RobotConfig& robot)
    : config_(config), rays_(rays), range_max_(range_max), robot_(robot) {
  SACNAV_DEMAND(rays > 0 && range_max > 0.0);
  sectors_ = config.sectors > 0 ? std::min(config.sectors, rays) : rays;
  distance_scale_ = config.distance_scale > 0.0 ? config.distance_scale : distance_scale;
  SACNAV_DEMAND(distance_scale_ > 0.0);
  size_ = config.stacked_scans * sectors_ + (config.goal_sincos ? 2 : 1) + 1 +
          (config.previous_action ? 2 : 0);
  history_.assign(static_cast<std::size_t>(config.stacked_scans) * sectors_, 0.0f);
  reset();
}

void ObservationEncoder::reset() {
  empty_ = true;
  newest_ = 0;
}

void ObservationEncoder::push(const Observation& obs, Action previous) {
  SACNAV_DEMAND(static_cast<int>(obs.ranges.size()) == rays_);
  // Scan: ranges / range_max in [0, 1] (the paper's normalisation), the minimum per sector.
  const int stack = config_.stacked_scans;
  newest_ = empty_ ? 0 : (newest_ + 1) % stack;
  float* scan = history_.data() + static_cast<std::size_t>(newest_) * sectors_;
  const double inv_range = 1.0 / range_max_;
  for (int k = 0; k < sectors_; ++k) {
    const int first = static_cast<int>(static_cast<long long>(k) * rays_ / sectors_);
    const int last = static_cast<int>(static_cast<long long>(k + 1) * rays_ / sectors_);
    double lowest = obs.ranges[first];
    for (int i = first + 1; i < last; ++i) lowest = std::min(lowest, obs.ranges[i]);
    scan[k] = static_cast<float>(std::clamp(lowest * inv_range, 0.0, 1.0));
  }
  if (empty_) {
    for (int s = 1; s < stack; ++s) std::copy(scan, scan + sectors_, scan + s * sectors_);
    empty_ = false;
  }
  // Goal: angle / pi or (sin, cos); distance clipped or saturated.
  int g = 0;
  if (config_.goal_sincos) {
    goal_[g++] = static_cast<float>(std::sin(obs.goal_angle));
    goal_[g++] = static_cast<float>(std::cos(obs.goal_angle));
  } else {
    goal_[g++] = static_cast<float>(obs.goal_angle / kPi);
  }
  goal_[g] = config_.saturating_distance
                 ? static_cast<float>(obs.goal_distance / (obs.goal_distance + distance_scale_))
                 : static_cast<float>(std::clamp(obs.goal_distance / distance_scale_, 0.0, 1.0));
  // Command in network units: [lo, hi] -> [-1, 1].
  auto unit = [](double x, double lo, double hi) {
    return hi > lo ? static_cast<float>(std::clamp(2.0 * (x - lo) / (hi - lo) - 1.0, -1.0, 1.0))
                   : 0.0f;
  };
  action_[0] = unit(previous.omega, robot_.omega_min, robot_.omega_max);
  action_[1] = unit(previous.v, robot_.v_min, robot_.v_max);
}

void ObservationEncoder::write(float* out) const {
  const int stack = config_.stacked_scans;
  // Scans newest first.
  for (int s = 0; s < stack; ++s) {
    const int slot = ((newest_ - s) % stack + stack) % stack;
    const float* scan = history_.data() + static_cast<std::size_t>(slot) * sectors_;
    std::copy(scan, scan + sectors_, out);
    out += sectors_;
  }
  const int goal_terms = config_.goal_sincos ? 3 : 2;
  std::copy(goal_, goal_ + goal_terms, out);
  out += goal_terms;
  if (config_.previous_action) std::copy(action_, action_ + 2, out);
}

}  // namespace sacnav
