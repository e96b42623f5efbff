#pragma once
// A global plan on what the robot has seen, as a robot without a prior map gets one (a SLAM map
// and a global planner, e.g. Nav2's planner server on a rolling map): every scan's hit points are
// marked on an occupancy grid over the arena, and the plan is the shortest 8-connected grid path
// from the robot to the goal that keeps `clearance` beyond the robot radius from every marked
// cell, treating cells never seen as free (optimistic planning in unknown terrain, as D* Lite
// navigation does). When a newly seen obstacle blocks the current plan, the planner says so and
// the caller plans again from where the robot is. `sacnav eval --global-plan explored`
// (docs/METRICS.md). It knows only the arena's outer bounds, which the simulator's walls are.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "sacnav/core/config.hpp"
#include "sacnav/env/plan_follower.hpp"
#include "sacnav/geom/vec2.hpp"
#include "sacnav/sim/scenario.hpp"

namespace sacnav {

struct ExploredPlanConfig {
  double cell{0.05};       ///< metres between grid nodes
  double clearance{0.1};   ///< metres beyond the robot radius the plan keeps where it can
  double narrow{0.02};     ///< metres kept where `clearance` finds no path (narrow passages)
  double free_near{0.25};  ///< metres around the robot and the goal passable whatever is marked
  /// Steps without progress along the plan after which watch() closes the passage ahead (0: off).
  int stuck_steps{0};

  void visit(FieldVisitor& v) {
    v.field("cell", cell, "m");
    v.field("clearance", clearance, "m");
    v.field("narrow", narrow, "m");
    v.field("free_near", free_near, "m");
    v.field("stuck_steps", stuck_steps, "steps (0 = off)");
  }
};

/// Throws InputError naming `source`, `prefix` + the key and the value for an unusable setting:
/// cell in (0, 1] m, 0 <= narrow <= clearance <= 10 m, free_near in [0, 10] m, stuck_steps in
/// [0, 100000].
void validate_explored_plan_config(const ExploredPlanConfig& config, const std::string& source,
                                   const std::string& prefix);

class ExploredPlanner {
 public:
  /// A grid over the arena [-width/2, width/2] x [-height/2, height/2] (metres) for a robot of
  /// `robot_radius` metres. Throws InputError for a non-positive size, an unusable config
  /// (validate_explored_plan_config) or a grid of more than 4e7 nodes.
  ExploredPlanner(double arena_width, double arena_height, double robot_radius,
                  ExploredPlanConfig config = {});

  /// Forgets the map and the plan: a new episode toward `goal`.
  void reset(Vec2 goal);

  /// Marks the hit points (world frame, metres) on the map. Returns true if a newly marked cell
  /// blocks the current plan's path (replan), or if there is no plan yet.
  bool observe(const double* x, const double* y, int n);
  /// observe(), then, where that asks for no new plan, watch() at the robot's position: true when
  /// the caller should plan again. What NavEnv and the ROS control core call on every scan.
  bool observe(const double* x, const double* y, int n, Vec2 robot) {
    return observe(x, y, n) || watch(robot);
  }

  /// Marks the outlines of the scenario's static obstacles present at time 0 (points every
  /// 2.5 cm along circles and polygon edges) as if seen: the map of a robot that knows the static
  /// world and still marks what its scans show (moving obstacles, changes). After reset().
  void mark_static(const Scenario& scenario);

  /// The shortest path on the map from `from` to the goal (metres, `from` first, the goal last),
  /// with `clearance` where a path has it, else `narrow`. False (and `path` empty) if neither
  /// finds one. Becomes the current plan that observe() checks.
  bool plan(Vec2 from, std::vector<Vec2>& path);

  /// Progress watch, once per control step with the robot's position (stuck_steps > 0): a
  /// passage the map shows open can still be one the robot cannot drive through (barely wider
  /// than the robot, or held by its shield), and no new mark then ever asks for another plan.
  /// When the plan's remaining length from the robot has not dropped by 5 cm for stuck_steps
  /// calls (ProgressWatch), the plan is taken as blocked 0.3 m ahead of the robot: a disc of 0.1 m
  /// there is marked like a seen obstacle (outside free_near of the robot and the goal) and true is
  /// returned (plan again). False otherwise, and always without a plan.
  bool watch(Vec2 robot);

  /// True if this planner was made with these arguments (so a new episode can reuse it).
  bool made_for(double arena_width, double arena_height, double robot_radius,
                const ExploredPlanConfig& config) const;

  /// Cells marked so far and plans made since reset() (tests, metrics).
  int marked_cells() const { return marked_; }
  int plans() const { return plans_; }

 private:
  int node_of(Vec2 p) const;
  Vec2 position(int node) const;
  /// A* over the nodes whose blocked count at `tier` is 0 (or within free_near of the ends).
  bool search(int start, int goal, int tier, std::vector<int>& nodes);
  void mark(int cell);

  double width_, height_, radius_;
  double half_w_, half_h_, cell_;
  ExploredPlanConfig config_;
  int columns_{0}, rows_{0};
  double inflation_[2]{0.0, 0.0};          ///< metres: radius + clearance, radius + narrow
  std::vector<std::vector<int>> stencil_;  ///< per tier: node offsets (dx, dy) within inflation
  std::vector<std::uint8_t> occupied_;
  std::vector<std::uint16_t> blocked_[2];  ///< per tier: marked cells within its inflation
  std::vector<std::uint32_t> path_stamp_;  ///< == epoch_: the node is on the current path
  std::uint32_t epoch_{1};
  int path_tier_{-1};  ///< tier of the current plan; -1: none
  Vec2 goal_;
  int marked_{0};
  int plans_{0};
  int since_failure_{0};    ///< observations since the last failed plan
  bool replan_{true};       ///< a mark blocked the current path since the last plan
  ProgressWatch progress_;  ///< along the current plan (watch())
  // A* buffers (reused).
  std::vector<double> cost_;
  std::vector<int> parent_;
  std::vector<std::uint32_t> visit_;
  std::uint32_t search_id_{0};
  std::vector<std::pair<double, int>> heap_;
  std::vector<int> nodes_;
};

}  // namespace sacnav
