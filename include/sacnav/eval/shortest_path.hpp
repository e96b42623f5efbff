#pragma once
// Exact shortest collision-free path for a disc robot among a scenario's obstacles (circles,
// boxes, polygons) inside the arena: a tangent visibility graph. Inflating every obstacle by the
// robot radius turns circles into larger circles and polygons into rounded polygons (the union of
// the polygon and discs of the radius around its vertices), so every shortest path is made of
// straight segments tangent to circles and arcs along them. The graph holds those bitangents and
// arcs; Dijkstra finds the shortest. Obstacles are those active at time 0 (see docs/METRICS.md).
#include <vector>

#include "sacnav/sim/scenario.hpp"

namespace sacnav {

struct ShortestPath {
  bool found{false};   ///< false when the goal cannot be reached (length is +infinity)
  double length{0.0};  ///< metres
  std::vector<Vec2>
      points;  ///< metres: start, the tangent points, goal (arcs between them sampled)
};

class ShortestPathGraph {
 public:
  /// Builds the obstacle-to-obstacle part of the graph for the obstacles active at `time`,
  /// inflated by `radius` (metres, >= 0; usually the robot radius).
  ShortestPathGraph(const Scenario& scenario, double radius, double time = 0.0);

  /// Shortest path between two points (metres). Either point in collision gives found = false.
  /// `closed`: discs (metres) taken as further obstacles for this query only, e.g. passages the
  /// robot failed to drive through; the path keeps the inflated disc off them along the graph's
  /// edges (no tangents are added around them, so the path is the shortest that avoids them
  /// among the graph's own). A disc that already holds the goal is ignored, one that holds the
  /// start too unless `depart` (then the path has to leave it).
  /// `depart`: the start may lie nearer than the radius to obstacles (a robot planning again from
  /// where it stands, beside the gap it could not pass): a segment from it is free if it comes no
  /// nearer to those than the start is and keeps the radius from all others.
  ShortestPath find(Vec2 start, Vec2 goal, const std::vector<Circle>& closed = {},
                    bool depart = false) const;

  /// True if the segment keeps the inflated disc off every obstacle and inside the arena.
  /// `depart`: obstacles nearer than the radius to `a` only need the segment to come no nearer
  /// to them, and `a` itself may lie outside the arena's inner rectangle.
  bool segment_free(Vec2 a, Vec2 b, bool depart = false) const;
  /// True if the inflated disc at p is off every obstacle and inside the arena.
  bool point_free(Vec2 p) const;

  int circle_count() const { return static_cast<int>(circles_.size()); }
  int node_count() const { return static_cast<int>(nodes_.size()); }

 private:
  struct Node {
    Vec2 point;
    int circle{-1};     ///< index into circles_, -1 for start/goal
    double angle{0.0};  ///< radians on its circle
  };
  struct Edge {
    int to{0};
    double length{0.0};  ///< metres
    double sweep{0.0};   ///< radians, signed, along the circle of both ends; 0 for a segment
  };
  struct ArcCircle {
    Vec2 center;
    double radius{0.0};
  };
  bool arc_free(const ArcCircle& circle, double from_angle, double sweep) const;
  /// False if the edge from `from` comes nearer than the radius to a disc of `closed`;
  /// `departing`: no nearer to one than `from` already is, where that is nearer.
  bool edge_open(const std::vector<Node>& nodes, int from, const Edge& edge,
                 const std::vector<Circle>& closed, bool departing) const;
  void add_edge(int a, int b, double length, std::vector<std::vector<Edge>>& adjacency,
                double sweep = 0.0) const;
  void add_arc_edges(std::vector<Node>& nodes, std::vector<std::vector<Edge>>& adjacency) const;
  /// True if an obstacle lies nearer than the radius (less the tolerance) to p, or to a-b.
  void build_grid(const Scenario& scenario);
  bool point_blocked(Vec2 p) const;
  bool segment_blocked(Vec2 a, Vec2 b, bool depart) const;
  bool circle_blocks(int k, Vec2 a, Vec2 b, bool depart) const;
  bool polygon_blocks(int k, Vec2 a, Vec2 b, bool depart) const;
  int cell_x(double x) const;
  int cell_y(double y) const;

  double radius_{0.0};
  double half_width_{0.0};                  ///< metres, arena half width minus radius
  double half_height_{0.0};                 ///< metres, arena half height minus radius
  std::vector<Circle> obstacle_circles_;    ///< circles active at time, not inflated
  std::vector<Polygon> obstacle_polygons_;  ///< boxes and polygons active at time
  std::vector<ArcCircle> circles_;  ///< inflated circles and vertex circles the path may follow
  // Broad phase: a uniform grid over the arena; cell (i, j) lists every obstacle whose bounding
  // box padded by the radius overlaps it (circles k >= 0, polygons as -1 - k), so a collision
  // query visits only nearby obstacles and answers as the test against all of them does.
  double grid_x0_{0.0}, grid_y0_{0.0}, grid_cell_{1.0};  ///< metres
  int grid_nx_{1}, grid_ny_{1};
  std::vector<int> grid_start_, grid_items_;  ///< cell c's items: [start[c], start[c + 1])
  std::vector<Node> nodes_;                   ///< tangent points between circles
  std::vector<std::vector<Edge>> adjacency_;
};

/// The global plan a robot on a known map gets, as a global planner on an inflated costmap gives
/// it: the shortest path keeping `clearance` metres beyond the robot radius where the world
/// allows; else the shortest path keeping each of the `narrow` steps in turn (metres, descending,
/// each in [0, clearance); a
/// passage the robot can drive through is wider than its diameter plus the clearance its
/// collision rule and its shield need; one only wider than the diameter is a trap for it); else
/// the exact-radius shortest path. One place for `sacnav eval --global-plan shortest` and for
/// training with sub-goals (nav.plan_probability).
class GlobalPlanner {
 public:
  /// `narrow` empty (default): no middle step; steps outside [0, clearance) are skipped.
  GlobalPlanner(const Scenario& scenario, double clearance, double time = 0.0,
                const std::vector<double>& narrow = {});
  /// found = false only if the goal is unreachable even at the exact radius. `closed` and
  /// `depart` as in ShortestPathGraph::find, for every step (with `depart` a robot standing
  /// within the clearance of an obstacle still gets the plan that keeps it elsewhere).
  ShortestPath plan(Vec2 start, Vec2 goal, const std::vector<Circle>& closed = {},
                    bool depart = false) const;

 private:
  ShortestPathGraph clear_;
  std::vector<ShortestPathGraph> narrow_;
  ShortestPathGraph exact_;
};

}  // namespace sacnav
