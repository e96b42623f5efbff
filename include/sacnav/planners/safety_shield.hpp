#pragma once
// Safety shield: a collision monitor between any policy and the robot, as deployed stacks put one
// after the local planner (Nav2's collision_monitor, "approach" model; shielded RL, Alshiekh et
// al. 2018). Each control step it forward-simulates the proposed (omega, v) as an arc against the
// current scan's hit points, plus the convex corners the scan implies between neighbouring beams
// (add_corner_points). A command whose arc keeps the robot disc `margin` clear of every point for
// `horizon` seconds (braking at the robot's acceleration limit where it has one; the distance
// along the arc computed exactly) passes unchanged. Otherwise the shield sends the safe command
// nearest to it: with steer_samples = 0 the same omega at the largest safe v (a pure speed
// limit); with steer_samples > 0 also other turn rates, minimising ((v - v') / v_max)^2 +
// steer_weight ((omega - omega') / omega range)^2, so the robot slides past a corner instead of
// stopping at it. v = 0 (turning in place) is always safe for a disc robot, so a safe command
// always exists and v is never raised. It sees what the scan sees: obstacles behind the scan or
// moving are not modelled, and between beams only the corners the neighbouring hits imply.
// Recovery (recovery_after > 0): a policy that keeps pushing into what the shield stops, or that
// stands still, can hold the robot in place for the rest of an episode. After `recovery_after`
// consecutive steps at which the sent v was below a tenth of v_max, the shield drives a recovery
// for `recovery_steps` steps instead of the policy's command: it turns in place to the beam
// direction nearest the observation's goal (or sub-goal) along which the robot disc can drive
// `recovery_free` metres keeping the margin, then drives that way at `recovery_speed`, every
// command still shielded (as Nav2's recovery behaviours take over from a stuck controller).
// Where that direction lies more than 90 degrees from the goal (at the mouth of a passage barely
// wider than the robot the only long clear runs may lead back), it takes instead the direction
// within 90 degrees of the goal whose straight clear run (at least `recovery_min_free`, capped at
// recovery_free) gains the most toward the goal.
// Moving obstacles (mover_horizon > 0): a MoverTracker on the same scan
// (planners/mover_tracker.hpp) gives the obstacles that move, with their velocities. A command also
// has to keep the robot disc `mover_margin` clear of every tracked obstacle extrapolated at
// constant velocity for `mover_horizon` seconds, the command held that long, and clear of every
// rotating segment the tracker reports (a revolving door) turned at its rate about its pivot.
// Standing still is then not always safe: when the command is not, every candidate (speeds from 0
// to v_max, the command's turn rate and the steering samples) is checked, and the one that stays
// clear longest wins (ties: the cheapest, as above), so the robot waits for a crossing obstacle,
// drives on ahead of it or turns away. Known limit: turning is cheaper than stopping, so against a
// mover faster than the robot it may flee along the mover's path, clear for the horizon and caught
// later (tests/planners/safety_shield_test.cpp).
//
// Off by default; `sacnav eval --shield`, the evaluator's `shield:` section and the ROS node's
// `shield` parameters turn it on. Parameters in docs/PLANNERS.md.
#include <string>
#include <utility>
#include <vector>

#include "sacnav/env/policy.hpp"
#include "sacnav/planners/mover_tracker.hpp"

namespace sacnav {

struct SafetyShieldConfig {
  bool enabled{false};
  double horizon{0.3};  ///< seconds the command must stay clear (>= one control period)
  /// Metres kept between the robot disc and every hit point. The default keeps the centre
  /// 0.145 m from every point, beyond the paper's collision reading c_o = 0.13 m.
  double margin{0.04};
  int speed_samples{8};        ///< v candidates from the command down to 0 (>= 1)
  int steer_samples{0};        ///< other omega candidates over the robot's range (0: keep omega)
  double steer_weight{1.0};    ///< cost of a full-range omega change relative to stopping
  int recovery_after{0};       ///< steps barely moving before a recovery (0: never)
  int recovery_steps{15};      ///< steps a recovery lasts
  double recovery_speed{0.1};  ///< m/s once facing the recovery direction
  double recovery_free{0.6};   ///< metres of clear straight travel a recovery direction needs
  /// Metres: where the nearest direction with recovery_free lies over 90 degrees from the goal
  /// (or none has it), the goal-ward direction of the most straight progress among those clear
  /// for at least this (0: off, the nearest direction with recovery_free whatever its angle).
  double recovery_min_free{0.15};
  double mover_horizon{0.0};   ///< seconds ahead checked against tracked movers (0: movers off)
  double mover_margin{0.05};   ///< metres kept between the robot disc and a tracked mover
  MoverTrackerConfig tracker;  ///< the scan tracker behind mover_horizon

  void visit(FieldVisitor& v) {
    v.field("enabled", enabled);
    v.field("horizon", horizon, "s");
    v.field("margin", margin, "m");
    v.field("speed_samples", speed_samples, "count");
    v.field("steer_samples", steer_samples, "count");
    v.field("steer_weight", steer_weight, "cost weight");
    v.field("recovery_after", recovery_after, "steps (0 = never)");
    v.field("recovery_steps", recovery_steps, "steps");
    v.field("recovery_speed", recovery_speed, "m/s");
    v.field("recovery_free", recovery_free, "m");
    v.field("recovery_min_free", recovery_min_free, "m (0 = off)");
    v.field("mover_horizon", mover_horizon, "s (0 = movers off)");
    v.field("mover_margin", mover_margin, "m");
    v.section("tracker", tracker);
  }
};
/// Throws InputError naming `source` and the key (shield.<key>) for out-of-range values.
void validate_safety_shield_config(const SafetyShieldConfig& config, const std::string& source);
/// Throws InputError naming `source` and shield.margin when an enabled shield would let the robot
/// centre (radius `robot_radius`) closer to a point than the collision reading
/// `obstacle_threshold` (m): the shielded robot would then end episodes by a close reading.
void check_shield_margin(const SafetyShieldConfig& config, double robot_radius,
                         double obstacle_threshold, const std::string& source);

class SafetyShield {
 public:
  /// `lidar` is the sensor whose readings filter() gets; `dt` the control period (s).
  SafetyShield(const RobotConfig& robot, const LidarConfig& lidar, double dt,
               SafetyShieldConfig config);
  /// The command to send: `command`, or the nearest safe command (above) where it is not safe.
  /// `current_v` is the robot's velocity now (m/s; it matters only with an acceleration limit).
  /// Throws InputError when the reading count differs from the lidar's. No allocation.
  /// With recovery_after > 0 it also keeps the count of held steps and may send a recovery.
  Action filter(const Observation& obs, Action command, double current_v = 0.0);
  /// For deployments with odometry and timed scans (the ROS node), before filter(): the robot's
  /// pose at this scan in the frame of the previous scan and the seconds between the two
  /// (`fresh`), or that the scan is the one the tracker already has (not fresh: no update). Without
  /// it filter() takes every observation as a new scan one period after the last, the robot having
  /// driven the command sent then (exact in the simulator).
  void set_scan_motion(bool fresh, const Pose2& motion = {}, double elapsed = 0.0);
  /// Forgets held steps and any recovery under way (a new episode or goal).
  void reset();
  /// Steps since construction at which filter() changed the command (recovery steps included).
  long interventions() const { return interventions_; }
  /// Recoveries started since construction.
  long recoveries() const { return recoveries_; }
  /// True if (omega, v) keeps the clearance over the horizon against the last filter()'s scan.
  bool safe(double omega, double v) const;
  /// The tracked movers of the last filter() (robot frame; empty with mover_horizon = 0).
  const std::vector<MovingTrack>& movers() const { return tracker_.moving(); }
  /// The rotating segments of the last filter() (robot frame).
  const std::vector<RotatingTrack>& rotating() const { return tracker_.rotating(); }
  /// Seconds (omega, v) held keeps the mover margin against the last filter()'s tracks, up to
  /// mover_horizon (returned when it never comes closer).
  double mover_time(double omega, double v) const;

 private:
  /// Smallest distance (m) from the robot centre to a hit point along the arc of (omega, v)
  /// started now, held for the horizon, then braking at the acceleration limit (if any).
  double arc_clearance(double omega, double v) const;
  /// Appends to the hit points the convex corners that lie between two beams (see the .cpp) and
  /// within `reach` metres; returns the nearest one's distance (infinity: none).
  double add_corner_points(const double* ranges, double reach);
  /// Candidate `j` of a search over `samples` evenly spaced turn rates (j = -1: the command's
  /// own) and its cost term steer_weight * (change / omega range)^2.
  std::pair<double, double> steer_candidate(int j, int samples, double command_omega) const;
  /// filter() after the tracker's update: recovery, then limit().
  Action filter_command(const Observation& obs, Action command, double current_v);
  /// The shield proper: `command` or the nearest safe command.
  Action limit(const Observation& obs, Action command, double current_v);
  /// The recovery's command for this step (before limit()).
  Action recovery_command(const Observation& obs);
  /// Metres the robot disc can drive straight along (ux, uy) keeping `clearance` from the first
  /// `points` of all_x_, all_y_ (robot frame), at most recovery_free.
  double straight_run(double ux, double uy, int points, double clearance) const;
  /// mover_time(), and in `clear` the smallest gap (m, negative inside the margin) to any tracked
  /// mover over the horizon.
  double mover_check(double omega, double v, double& clear) const;
  /// limit() with tracked movers: the candidate that keeps clear of them longest.
  Action dodge(Action command, double floor_v, double ceiling_v);
  RobotConfig robot_;
  double range_cutoff_;
  double dt_;
  SafetyShieldConfig config_;
  std::vector<double> beam_angle_, beam_cos_, beam_sin_;
  std::vector<double> hit_x_, hit_y_;  ///< hit and corner points of the current scan, robot frame
  double beam_spacing_{0.0};           ///< radians between neighbouring beams
  bool beams_round_{false};            ///< the beams go all the way round (last meets first)
  std::vector<double> all_x_, all_y_;  ///< every hit point, out of reach too (recovery)
  int hits_{0};
  double required_{0.0};  ///< metres, centre to every hit point, for the last filter()
  long interventions_{0};
  long recoveries_{0};
  int held_{0};        ///< consecutive steps at which the sent v was below v_max / 10
  int recovering_{0};  ///< steps of the recovery under way still to send
  MoverTracker tracker_;
  Action sent_{};                ///< the last command sent (the robot's motion until the next scan)
  bool scan_motion_set_{false};  ///< set_scan_motion() before this filter()
  bool scan_fresh_{true};
  Pose2 scan_motion_{};
  double scan_elapsed_{0.0};
};

/// A policy with the shield after it: act() returns the shielded command and tells the inner
/// policy (Policy::executed) what was sent, so an observation that includes the previous command
/// sees the robot's real one. `inner` must outlive it.
class ShieldedPolicy : public Policy {
 public:
  ShieldedPolicy(Policy& inner, const RobotConfig& robot, const LidarConfig& lidar, double dt,
                 SafetyShieldConfig config);
  void reset() override;
  Action act(const Observation& obs) override;
  std::string name() const override { return inner_.name(); }
  bool required_lidar(LidarConfig& lidar) const override { return inner_.required_lidar(lidar); }
  /// Steps since the last reset() at which the shield changed the command.
  int episode_interventions() const { return episode_interventions_; }
  /// Recoveries since the last reset().
  int episode_recoveries() const { return episode_recoveries_; }

 private:
  Policy& inner_;
  SafetyShield shield_;
  Action last_{};
  int episode_interventions_{0};
  int episode_recoveries_{0};
};

}  // namespace sacnav
