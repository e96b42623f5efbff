#pragma once
// Following a global plan, as deployed robots do: a global planner gives a path to the goal, the
// local planner drives toward a sub-goal that moves along it, `lookahead` metres ahead of the
// robot's projection onto the path (the goal itself once it is that close). Used by NavEnv (the
// evaluator's --global-plan) and by the ROS control core (the `plan` topic).
#include <vector>

#include "sacnav/geom/vec2.hpp"

namespace sacnav {

class PlanFollower {
 public:
  /// Takes a path (metres, start first, goal last; >= 1 point, finite). Allocates; the queries
  /// below do not. Progress along the path restarts at its first point.
  void set_plan(const std::vector<Vec2>& points);
  void clear();
  bool active() const { return !points_.empty(); }

  /// The sub-goal for a robot at `p`: `p` is projected onto the path between the last projection
  /// and `window` metres of path beyond it (progress never goes back, and a path that passes
  /// near itself, as around a U, is not short-cut), then the point `lookahead` metres further
  /// along is returned (the path's end if the path is shorter).
  Vec2 subgoal(Vec2 p, double lookahead, double window = 2.0);

  /// Metres of path from its start to the last projection.
  double progress() const { return progress_; }
  double length() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }
  const std::vector<Vec2>& points() const { return points_; }

 private:
  Vec2 point_at(double s) const;
  std::vector<Vec2> points_;
  std::vector<double> cumulative_;  ///< metres from the start to each point
  double progress_{0.0};
  int segment_{0};
};

}  // namespace sacnav
