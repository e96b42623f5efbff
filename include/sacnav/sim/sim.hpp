#pragma once
// Mutable simulation state and the step: step(const Scenario&, SimState&, Action, Rng&).
// The step never allocates: the scan buffer is sized once by reset_state().
#include <cstdint>
#include <vector>

#include "sacnav/core/rng.hpp"
#include "sacnav/sim/scenario.hpp"

namespace sacnav {

/// Velocity command held for one control period.
struct Action {
  double omega{0.0};  ///< rad/s, counter-clockwise positive
  double v{0.0};      ///< m/s, forward
};

/// Per-episode state of a random walk (SimState::walks).
struct RandomWalkState {
  double heading_x{1.0};    ///< unit direction of travel, x
  double heading_y{0.0};    ///< unit direction of travel, y
  double speed{0.0};        ///< m/s
  double turn_cos{1.0};     ///< cosine of the turn per control period (turn rate x dt)
  double turn_sin{0.0};     ///< sine of the turn per control period
  double next_change{0.0};  ///< seconds until speed and turn rate are drawn again
};

struct SimState {
  Pose2 pose;                   ///< metres, radians
  double v{0.0};                ///< m/s, applied in the last step
  double omega{0.0};            ///< rad/s, applied in the last step
  double time{0.0};             ///< seconds since reset
  std::int64_t steps{0};        ///< steps since reset
  bool collided{false};         ///< disc touched an obstacle or wall at the end of the last step
  std::vector<double> ranges;   ///< metres, one per beam, -90 deg first (paper defaults)
  bool collided_moving{false};  ///< the contact of the last step was with a moving obstacle
  bool nearest_moving{false};   ///< the last scan's smallest reading is on a moving obstacle
  std::vector<Pose2> obstacle_poses;   ///< moving obstacles at `time` (geometry.movers order)
  std::vector<RandomWalkState> walks;  ///< one per moving obstacle (used by random walks)
  Rng walk_rng;  ///< random walks' draws, seeded from the episode's generator by reset_state
};

/// True if the episode's collision (contact, or else the nearest reading) involves a moving
/// obstacle.
inline bool collision_with_moving(const SimState& state) {
  return state.collided ? state.collided_moving : state.nearest_moving;
}

/// Puts the robot at `pose` at rest, time 0, sizes the scan and obstacle buffers, puts the moving
/// obstacles at their t = 0 poses (a scene with random walks draws one seed from `rng` for them),
/// computes the first scan.
void reset_state(const Scenario& scenario, SimState& state, Pose2 pose, Rng& rng);

/// Advances one control period: clamps `action` to the robot limits (and acceleration limits),
/// integrates the exact arc, moves the obstacles, checks collision over the period (the robot's
/// and the obstacles' motion: sub-stepped, see kMovingSubstepTravel), updates the scan (noise
/// from `rng`).
void step(const Scenario& scenario, SimState& state, Action action, Rng& rng);

/// Sub-step length of the moving-obstacle collision check: between two checks the robot and a
/// moving obstacle approach each other by at most this much, so an overlap deeper than half of
/// it (5 mm) is never missed. Metres.
inline constexpr double kMovingSubstepTravel = 0.01;

/// Moves the obstacles one control period with the robot standing (no collision check, no
/// scan); advances time. For looking at a scene later in an episode (sacnav sense --time).
void advance_obstacles(const Scenario& scenario, SimState& state);

/// Poses of the moving obstacles at `time` in [state.time, state.time + dt] into `out`
/// (geometry.movers.size() entries): scripted motions exactly, random walks along their current
/// straight leg.
void obstacle_poses_at(const Scenario& scenario, const SimState& state, double time, Pose2* out);

/// Exact arc of constant (v, omega) over dt from `pose`.
Pose2 integrate_arc(Pose2 pose, double v, double omega, double dt);

/// Clamps an action to the robot's velocity limits and, if set, its acceleration limits relative
/// to the previous velocities (v_prev, omega_prev) over dt.
Action clamp_action(const RobotConfig& robot, Action action, double v_prev, double omega_prev,
                    double dt);

/// Range scan from `pose` at `time` into `out` (size = beams). Noise from `rng` if the lidar has
/// noise_stddev > 0; readings are clipped to [0, range_max].
/// Moving obstacles at `mover_poses` (see disc_in_collision). Returns whether the smallest
/// noiseless reading is on a moving obstacle.
bool scan(const Scenario& scenario, Pose2 pose, double time, double* out, Rng& rng,
          const Pose2* mover_poses = nullptr);
/// One exact ray (world-frame unit direction) against every active shape and the walls, capped
/// at max_range.
double cast_ray(const Scenario& scenario, Vec2 origin, Vec2 dir, double time, double max_range,
                const Pose2* mover_poses = nullptr);

/// Reduces a dense scan to `sectors` readings by the minimum over equal consecutive blocks of
/// beams (beam count need not divide evenly: sector k takes beams [k*n/K, (k+1)*n/K)).
void reduce_to_sectors(const double* ranges, int beam_count, double* sectors, int sector_count);

}  // namespace sacnav
