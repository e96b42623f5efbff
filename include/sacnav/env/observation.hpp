#pragma once
// Observation presets: what the network sees, from the raw observation (ranges, goal angle, goal
// distance) and the robot's last command. One encoder for training (NavEnv), deployment
// (MlpPolicy, the ROS node) and evaluation, so the three can never disagree.
//
// paper       (default, the paper's Eq. 6): the scene's lidar (10 beams over the front 180 deg),
//             ranges / range_max, goal angle / pi, goal distance / arena diagonal clipped to 1.
// generalist  no dependence on the arena: 108 rays over 360 deg reduced to 36 sectors (minimum
//             per sector), ranges / range_max, the goal angle as (sin, cos), the goal distance
//             through D / (D + 2 m), the previous command (omega, v) in [-1, 1], and the last 3
//             scans stacked (current first). docs/ENVIRONMENT.md gives the ablation.
// Network input layout: [scan_t, scan_t-1, ..., goal angle (1 or 2), goal distance, action (0|2)].
#include <vector>

#include "sacnav/core/config.hpp"
#include "sacnav/sim/scenario.hpp"
#include "sacnav/sim/sim.hpp"

namespace sacnav {

struct Observation;

enum class ObservationPreset { kPaper, kGeneralist };

struct ObservationConfig {
  /// Reading `preset` from YAML resets every other field to that preset's values; keys after it
  /// override single fields.
  ObservationPreset preset{ObservationPreset::kPaper};
  int lidar_beams{0};               ///< rays simulated; 0 = the scene's lidar
  double fov_deg{0.0};              ///< degrees, centred on the heading; 0 = the scene's lidar
  double range_max{0.0};            ///< metres; 0 = the scene's lidar
  int sectors{0};                   ///< range inputs per scan (min over rays); 0 = one per ray
  double distance_scale{0.0};       ///< metres; 0 = the arena diagonal (paper)
  bool saturating_distance{false};  ///< D / (D + scale) instead of min(D / scale, 1)
  bool goal_sincos{false};          ///< (sin, cos) of the goal angle instead of angle / pi
  bool previous_action{false};      ///< append the last command in [-1, 1]^2
  int stacked_scans{1};             ///< scans in the input, current first (memory)

  void visit(FieldVisitor& v);
};

/// The preset's values for every field.
ObservationConfig observation_preset(ObservationPreset preset);
const char* observation_preset_name(ObservationPreset preset);
/// Throws InputError naming `source` and the key (`observation.<field>`).
void validate_observation_config(const ObservationConfig& config, const std::string& source);

/// Replaces the scene's lidar by the preset's sensor where the preset sets one (beams, field of
/// view, range), then recompiles the scene. The paper preset keeps the scene's sensor.
void apply_observation_sensor(const ObservationConfig& config, Scenario& scenario);
/// The lidar the preset simulates on `scenario` (the scene's where the preset leaves it).
LidarConfig observation_lidar(const ObservationConfig& config, const LidarConfig& scene_lidar);

/// Turns raw observations into network inputs, keeping the scan memory. Allocation-free after
/// construction.
class ObservationEncoder {
 public:
  ObservationEncoder() = default;
  /// `rays`: range readings per raw observation; `range_max` (m) and `distance_scale` (m, used
  /// when the config's is 0) resolved by the caller; `robot` gives the command limits.
  ObservationEncoder(const ObservationConfig& config, int rays, double range_max,
                     double distance_scale, const RobotConfig& robot);

  /// Network inputs per observation.
  int size() const { return size_; }
  /// Range inputs per scan (sectors).
  int scan_size() const { return sectors_; }
  /// Forgets the memory: the next push() fills every stacked scan with its scan.
  void reset();
  /// Adds the observation after a step (or the first one after reset) and the command that was
  /// applied (SI units, rad/s and m/s; zero at reset).
  void push(const Observation& obs, Action previous);
  /// Writes size() floats for the last pushed observation.
  void write(float* out) const;

  const ObservationConfig& config() const { return config_; }
  double range_max() const { return range_max_; }
  double distance_scale() const { return distance_scale_; }

 private:
  ObservationConfig config_;
  int rays_{0}, sectors_{0}, size_{0};
  double range_max_{1.0}, distance_scale_{1.0};
  RobotConfig robot_;
  std::vector<float> history_;  ///< stacked_scans * sectors, ring buffer by scan
  int newest_{0};
  bool empty_{true};
  float goal_[3]{0, 0, 0};  ///< angle terms and distance
  float action_[2]{0, 0};
};

}  // namespace sacnav
