#pragma once
// Geodesic distance to a goal for a disc robot: the length of the shortest collision-free path
// from a point to the goal, on a grid, by fast marching (the Eikonal equation |grad T| = 1 with
// T = 0 at the goal). Used by the `geodesic` reward preset and by anything that needs "how far is
// the goal around the obstacles" at every step. Definitions, accuracy and cost: docs/METRICS.md
// ("Geodesic distance field") and docs/BENCHMARKS.md.
//
// The grid's nodes are spaced `cell` metres apart and cover the whole arena. A node is free when
// the robot disc (the inflation radius) centred on it touches no obstacle active at the build
// time and stays inside the walls: the same test as disc_in_collision. The constructor (or
// set_scenario) rasterizes the obstacles once; set_goal reruns only the propagation, reusing
// every buffer (no allocation after the first goal).
#include <cstdint>
#include <vector>

#include "sacnav/geom/vec2.hpp"
#include "sacnav/sim/scenario.hpp"

namespace sacnav {

class GeodesicField {
 public:
  /// Rasterizes `scenario`'s obstacles active at `time` (seconds) for a disc of
  /// `inflation_radius` metres (> 0, usually the robot radius) on a grid of `cell` metres
  /// (> 0), then sets the goal to the scenario's goal.
  GeodesicField(const Scenario& scenario, double inflation_radius, double cell = 0.05,
                double time = 0.0);

  /// Rasterizes another scenario (same inflation radius and cell size, buffers reused when the
  /// arena has the same size) and propagates from `goal`.
  void set_scenario(const Scenario& scenario, Vec2 goal, double time = 0.0);

  /// Recomputes the distances from a new goal (metres), keeping the rasterized obstacles. The
  /// per-episode cost when only the goal changes. A goal whose own grid neighbourhood is blocked
  /// is attached to the nearest free node (found by growing squares around it).
  void set_goal(Vec2 goal);

  /// Geodesic distance from `p` to the goal, metres: bilinear interpolation of the node values.
  /// Always finite for finite p. Nodes that are occupied or cut off from the goal carry the
  /// value of a nearby reachable node plus the straight distance to it (the nearest one up to
  /// the 8-neighbour propagation that finds it), so the field continues into obstacles with
  /// slope about 1; points outside the grid add their distance to the grid's border. If no node
  /// at all is reachable the field is the straight distance to the goal. No allocation.
  double distance(Vec2 p) const;

  /// True if at least one of the four grid nodes around `p` is free and connected to the goal,
  /// i.e. distance(p) is a geodesic value there, not the fallback.
  bool reachable(Vec2 p) const;

  Vec2 goal() const { return goal_; }
  double cell() const { return cell_; }
  double inflation_radius() const { return inflation_radius_; }
  int columns() const { return columns_; }
  int rows() const { return rows_; }
  /// Position of node (column, row), metres.
  Vec2 node_position(int column, int row) const {
    return {origin_.x + column * cell_, origin_.y + row * cell_};
  }
  /// True if the inflated disc at node (column, row) is free of obstacles and walls.
  bool node_free(int column, int row) const { return occupied_[index(column, row)] == 0; }
  /// Count of free nodes and of those reached from the current goal.
  int free_node_count() const { return free_nodes_; }
  int reached_node_count() const { return reached_nodes_; }

 private:
  int index(int column, int row) const { return row * columns_ + column; }
  void rasterize(const Scenario& scenario, double time);
  void seed_goal();
  void march();
  void extend_into_blocked_nodes();
  double solve_eikonal(int node) const;

  double inflation_radius_{0.0};  ///< metres
  double cell_{0.05};             ///< metres between nodes
  int columns_{0};
  int rows_{0};
  Vec2 origin_;  ///< metres, node (0, 0)
  Vec2 goal_;    ///< metres
  int free_nodes_{0};
  int reached_nodes_{0};

  std::vector<std::uint8_t> occupied_;  ///< 1 where the inflated disc collides
  std::vector<std::uint8_t> state_;     ///< fast marching: 0 far, 1 trial, 2 known
  std::vector<double> arrival_;         ///< metres, fast-marching value (+inf if unreached)
  std::vector<double> field_;           ///< metres, arrival_ extended to every node
  std::vector<int> source_;             ///< reachable node whose value a blocked node extends
  struct HeapItem {
    double value;
    int node;
  };
  std::vector<HeapItem> heap_;  ///< trial nodes (lazy deletion), min-heap on value
  std::vector<int> queue_;      ///< ring buffer of the extension pass
  std::vector<std::uint8_t> queued_;
};

}  // namespace sacnav
