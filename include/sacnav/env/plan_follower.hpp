#pragma once
// Following a global plan, as deployed robots do: a global planner gives a path to the goal, the
// local planner drives toward a sub-goal that moves along it, `lookahead` metres ahead of the
// robot's projection onto the path (the goal itself once it is that close). Used by NavEnv (the
// evaluator's --global-plan) and by the ROS control core (the `plan` topic).
#include <cstddef>
#include <vector>

#include "sacnav/geom/vec2.hpp"

namespace sacnav {

/// Metres beyond the robot radius that a sub-goal in the scan's line of sight keeps
/// (PlanFollower::subgoal_in_sight).
struct PlanSight {
  double margin{-1.0};  ///< < 0: the sub-goal need not be in sight
  double narrow{-1.0};  ///< where no point keeps `margin`; < 0 or >= margin: no second try
};

class PlanFollower {
 public:
  /// Takes a path (metres, start first, goal last; >= 1 point, finite). Allocates beyond the
  /// reserve()d room; the queries below do not. Progress along the path restarts at its first
  /// point.
  void set_plan(const std::vector<Vec2>& points);
  void clear();
  /// Room for plans of up to `points` points without allocating.
  void reserve(std::size_t points);
  bool active() const { return !points_.empty(); }

  /// The sub-goal for a robot at `p`: `p` is projected onto the path between the last projection
  /// and `window` metres of path beyond it (progress never goes back, and a path that passes
  /// near itself, as around a U, is not short-cut), then the point `lookahead` metres further
  /// along is returned (the path's end if the path is shorter).
  Vec2 subgoal(Vec2 p, double lookahead, double window = 2.0);

  /// subgoal(), pulled back along the path where the straight line to it is blocked: the
  /// farthest point within `lookahead` of the projection, tried every `step` metres from the
  /// lookahead point back, for which `visible(point)` holds (the lookahead point if none does).
  /// A robot that has drifted off the path or reached a corner then aims at path it can drive
  /// straight to, not at a point behind the corner.
  template <class Visible>
  Vec2 visible_subgoal(Vec2 p, double lookahead, Visible&& visible, double step = 0.05,
                       double window = 2.0) {
    const Vec2 far = subgoal(p, lookahead, window);
    Vec2 q = far;
    return farthest_visible(lookahead, far, visible, step, q) ? q : far;
  }

  /// visible_subgoal() judged on points (world frame, e.g. scan_hit_points()) for a robot of
  /// `radius` metres: a point is visible when the robot disc, driven straight to it, keeps
  /// radius + sight.margin (centre to point) from every one of them (line_clear_of_points).
  /// Where no point keeps that much (a passage narrower than twice that, which a plan may take
  /// when nothing wider leads to the goal), the farthest that keeps radius + sight.narrow rather
  /// than the lookahead point past the passage's walls. sight.margin < 0: subgoal().
  Vec2 subgoal_in_sight(Vec2 p, double lookahead, const double* x, const double* y, int n,
                        double radius, PlanSight sight);

  /// Metres of path from its start to the last projection.
  double progress() const { return progress_; }
  double length() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }
  const std::vector<Vec2>& points() const { return points_; }

 private:
  /// The farthest point within `lookahead` of the projection, tried every `step` metres from the
  /// lookahead point (`far`) back, for which `visible(point)` holds, in `out`; false if none.
  template <class Visible>
  bool farthest_visible(double lookahead, Vec2 far, Visible&& visible, double step,
                        Vec2& out) const {
    for (double s = lookahead; s > 0.0; s -= step) {
      const Vec2 q = s == lookahead ? far : point_at(progress_ + s);
      if (visible(q)) {
        out = q;
        return true;
      }
    }
    return false;
  }
  Vec2 point_at(double s) const;
  std::vector<Vec2> points_;
  std::vector<double> cumulative_;  ///< metres from the start to each point
  double progress_{0.0};
  int segment_{0};
};

/// Progress along a plan, for a planner that plans again when the robot stops gaining on it (a
/// passage the plan uses can be one the robot cannot drive through: barely wider than it, or held
/// by its shield). Used by ExploredPlanner::watch and by NavEnv's known-map replanning.
class ProgressWatch {
 public:
  static constexpr double kProgress = 0.05;  ///< metres the remaining length must drop by
  static constexpr double kAhead = 0.3;      ///< metres along the plan to the passage taken closed

  /// A new plan (metres, start first, goal last): the count restarts. The watch measures from
  /// the nearest plan point; `spacing` > 0 (metres) adds points so that none is farther apart
  /// (a plan of long straight segments), 0 keeps the points as given (a grid path).
  void set_plan(const std::vector<Vec2>& points, double spacing = 0.0);
  void clear();

  /// Once per control step with the robot's position: true when the plan's remaining length from
  /// it (the distance to the nearest plan point plus the path from there) has not dropped by
  /// kProgress below its best for `stuck_steps` calls (the count then restarts); `ahead` is then
  /// the plan point kAhead along the path from the nearest point. False without a plan of two
  /// points or more, or with stuck_steps <= 0.
  bool stalled(Vec2 robot, int stuck_steps, Vec2& ahead);

 private:
  std::vector<Vec2> points_;
  std::vector<double> remaining_;  ///< metres of path from each point to the goal
  double best_{0.0};
  int count_{0};
};

/// The hit points of a scan read at `pose`: reading i along beam (beam_cos[i], beam_sin[i]) in
/// the robot frame; readings at or beyond `range_max` (nothing hit) and non-finite ones are left
/// out. Writes the world-frame points to x and y (room for n each); returns their count.
int scan_hit_points(Pose2 pose, const double* ranges, const double* beam_cos,
                    const double* beam_sin, int n, double range_max, double* x, double* y);

/// True if the robot disc, moved straight from `p` to `q`, keeps `clearance` metres (centre to
/// point) from every one of the `n` points (x[i], y[i]) — e.g. a scan's hit points, world frame.
/// A point already closer to `p` than `clearance` only requires the line not to get closer to it,
/// so a robot beside an obstacle may still aim away from it.
bool line_clear_of_points(Vec2 p, Vec2 q, const double* x, const double* y, int n,
                          double clearance);

}  // namespace sacnav
