// Tangent visibility graph for a disc robot: bitangent segments between circles (inflated
// obstacle circles and discs around polygon vertices), arcs along the circles between consecutive
// tangent points, and the tangents from the query's start and goal. Dijkstra gives the exact
// shortest path up to the collision tolerance and the arc sampling (docs/METRICS.md).
#include "sacnav/eval/shortest_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>

#include "sacnav/core/error.hpp"

namespace sacnav {
namespace {

constexpr double kTolerance = 1e-7;          // metres of allowed overlap in collision checks
constexpr double kArcSampleSpacing = 0.005;  // metres between arc samples checked for collision
constexpr double kTwoPi = 2.0 * kPi;

double orientation(Vec2 a, Vec2 b, Vec2 c) {
  return cross(b - a, c - a);
}

bool on_segment(Vec2 a, Vec2 b, Vec2 p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

bool segments_intersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double o1 = orientation(a, b, c);
  const double o2 = orientation(a, b, d);
  const double o3 = orientation(c, d, a);
  const double o4 = orientation(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) {
    return true;
  }
  if (o1 == 0 && on_segment(a, b, c)) return true;
  if (o2 == 0 && on_segment(a, b, d)) return true;
  if (o3 == 0 && on_segment(c, d, a)) return true;
  if (o4 == 0 && on_segment(c, d, b)) return true;
  return false;
}

double segment_segment_distance(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  if (segments_intersect(a, b, c, d)) return 0.0;
  return std::min(std::min(point_segment_distance(a, c, d), point_segment_distance(b, c, d)),
                  std::min(point_segment_distance(c, a, b), point_segment_distance(d, a, b)));
}

Vec2 on_circle(Vec2 center, double radius, double angle) {
  return {center.x + radius * std::cos(angle), center.y + radius * std::sin(angle)};
}

double angle_of(Vec2 center, Vec2 p) {
  return std::atan2(p.y - center.y, p.x - center.x);
}

}  // namespace

ShortestPathGraph::ShortestPathGraph(const Scenario& scenario, double radius, double time)
    : radius_(radius),
      half_width_(scenario.half_width() - radius),
      half_height_(scenario.half_height() - radius) {
  SACNAV_DEMAND(radius > 0.0);

  // The obstacles present at `time`, and the circles a shortest path may wrap around.
  // Moving obstacles are left out: the reference path is the static scene's.
  for (const Obstacle& obstacle : scenario.obstacles) {
    if (!obstacle.active_at(time) || obstacle.moving()) continue;
    if (obstacle.kind == Obstacle::Kind::kCircle) {
      obstacle_circles_.push_back(obstacle.circle);
      circles_.push_back({obstacle.circle.center, obstacle.circle.radius + radius});
    } else {
      obstacle_polygons_.push_back(obstacle.polygon);
      for (const Vec2& vertex : obstacle.polygon.points) circles_.push_back({vertex, radius});
    }
  }

  build_grid(scenario);

  // Bitangents between every pair of circles that keep the robot free become graph edges.
  const int n = static_cast<int>(circles_.size());
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const ArcCircle& ci = circles_[i];
      const ArcCircle& cj = circles_[j];
      const Vec2 delta = cj.center - ci.center;
      const double d = norm(delta);
      if (d <= kTolerance) continue;
      const Vec2 u = (1.0 / d) * delta;
      for (int sign : {1, -1}) {  // +1: outer tangents, -1: inner tangents
        const double rj = sign * cj.radius;
        const double c = (ci.radius - rj) / d;
        if (c * c >= 1.0) continue;
        const double h = std::sqrt(1.0 - c * c);
        for (int side : {1, -1}) {
          const Vec2 normal{u.x * c - side * h * u.y, u.y * c + side * h * u.x};
          const Vec2 pi = ci.center + ci.radius * normal;
          const Vec2 pj = cj.center + rj * normal;
          if (!segment_free(pi, pj)) continue;
          const int a = static_cast<int>(nodes_.size());
          nodes_.push_back({pi, i, angle_of(ci.center, pi)});
          nodes_.push_back({pj, j, angle_of(cj.center, pj)});
          adjacency_.resize(nodes_.size());
          add_edge(a, a + 1, norm(pj - pi), adjacency_);
        }
      }
    }
  }
}

void ShortestPathGraph::build_grid(const Scenario& scenario) {
  constexpr double kCell = 0.5;  // metres; coarser for arenas over 128 cells wide
  constexpr int kMaxCells = 128;
  const double pad = radius_ + 1e-6;  // beyond it no obstacle can block
  grid_cell_ =
      std::max({kCell, scenario.arena_width / kMaxCells, scenario.arena_height / kMaxCells});
  grid_x0_ = -scenario.half_width() - pad;
  grid_y0_ = -scenario.half_height() - pad;
  grid_nx_ =
      std::max(1, static_cast<int>(std::ceil((scenario.arena_width + 2.0 * pad) / grid_cell_)));
  grid_ny_ =
      std::max(1, static_cast<int>(std::ceil((scenario.arena_height + 2.0 * pad) / grid_cell_)));
  // Each item's padded bounding box in cells, then a counting sort into the cells.
  struct Box {
    int item, i0, i1, j0, j1;
  };
  std::vector<Box> boxes;
  auto add = [&](int item, double x0, double y0, double x1, double y1) {
    boxes.push_back({item, cell_x(x0 - pad), cell_x(x1 + pad), cell_y(y0 - pad), cell_y(y1 + pad)});
  };
  for (std::size_t k = 0; k < obstacle_circles_.size(); ++k) {
    const Circle& c = obstacle_circles_[k];
    add(static_cast<int>(k), c.center.x - c.radius, c.center.y - c.radius, c.center.x + c.radius,
        c.center.y + c.radius);
  }
  for (std::size_t k = 0; k < obstacle_polygons_.size(); ++k) {
    double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
    for (const Vec2& p : obstacle_polygons_[k].points) {
      x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x),
      y1 = std::max(y1, p.y);
    }
    add(-1 - static_cast<int>(k), x0, y0, x1, y1);
  }
  grid_start_.assign(static_cast<std::size_t>(grid_nx_ * grid_ny_) + 1, 0);
  for (const Box& b : boxes) {
    for (int j = b.j0; j <= b.j1; ++j) {
      for (int i = b.i0; i <= b.i1; ++i)
        ++grid_start_[static_cast<std::size_t>(j * grid_nx_ + i) + 1];
    }
  }
  for (std::size_t c = 1; c < grid_start_.size(); ++c) grid_start_[c] += grid_start_[c - 1];
  grid_items_.resize(static_cast<std::size_t>(grid_start_.back()));
  std::vector<int> fill(grid_start_.begin(), grid_start_.end() - 1);
  for (const Box& b : boxes) {
    for (int j = b.j0; j <= b.j1; ++j) {
      for (int i = b.i0; i <= b.i1; ++i)
        grid_items_[static_cast<std::size_t>(fill[static_cast<std::size_t>(j * grid_nx_ + i)]++)] =
            b.item;
    }
  }
}

int ShortestPathGraph::cell_x(double x) const {
  const double scaled = (x - grid_x0_) / grid_cell_;
  if (!(scaled >= 0.0)) return 0;
  return std::min(grid_nx_ - 1, static_cast<int>(scaled));
}

int ShortestPathGraph::cell_y(double y) const {
  const double scaled = (y - grid_y0_) / grid_cell_;
  if (!(scaled >= 0.0)) return 0;
  return std::min(grid_ny_ - 1, static_cast<int>(scaled));
}

bool ShortestPathGraph::circle_blocks(int k, Vec2 a, Vec2 b, bool depart) const {
  const Circle& c = obstacle_circles_[static_cast<std::size_t>(k)];
  double keep = radius_ - kTolerance;
  if (depart) keep = std::min(keep, norm(a - c.center) - c.radius - kTolerance);
  return point_segment_distance(c.center, a, b) - c.radius < keep;
}

bool ShortestPathGraph::polygon_blocks(int k, Vec2 a, Vec2 b, bool depart) const {
  const Polygon& polygon = obstacle_polygons_[static_cast<std::size_t>(k)];
  if (point_in_polygon(a, polygon)) return true;
  double keep = radius_ - kTolerance;
  if (depart) keep = std::min(keep, point_polygon_boundary_distance(a, polygon) - kTolerance);
  const auto& pts = polygon.points;
  for (std::size_t e = 0; e < pts.size(); ++e) {
    if (segment_segment_distance(a, b, pts[e], pts[(e + 1) % pts.size()]) < keep) return true;
  }
  return false;
}

bool ShortestPathGraph::point_blocked(Vec2 p) const {
  const int cell = cell_y(p.y) * grid_nx_ + cell_x(p.x);
  for (int k = grid_start_[cell]; k < grid_start_[cell + 1]; ++k) {
    const int item = grid_items_[static_cast<std::size_t>(k)];
    if (item >= 0 ? circle_blocks(item, p, p, false) : polygon_blocks(-1 - item, p, p, false))
      return true;
  }
  return false;
}

bool ShortestPathGraph::segment_blocked(Vec2 a, Vec2 b, bool depart) const {
  // The cells the segment passes through (every cell of its bounding box whose centre is within
  // half a diagonal of it); an obstacle is tested once per such cell that lists it.
  const int i0 = cell_x(std::min(a.x, b.x)), i1 = cell_x(std::max(a.x, b.x));
  const int j0 = cell_y(std::min(a.y, b.y)), j1 = cell_y(std::max(a.y, b.y));
  const double reach = std::sqrt(0.5) * grid_cell_ + 1e-9;
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      const int cell = j * grid_nx_ + i;
      if (grid_start_[cell] == grid_start_[cell + 1]) continue;
      const Vec2 centre{grid_x0_ + (i + 0.5) * grid_cell_, grid_y0_ + (j + 0.5) * grid_cell_};
      if ((i0 != i1 || j0 != j1) && point_segment_distance(centre, a, b) > reach) continue;
      for (int k = grid_start_[cell]; k < grid_start_[cell + 1]; ++k) {
        const int item = grid_items_[static_cast<std::size_t>(k)];
        if (item >= 0 ? circle_blocks(item, a, b, depart) : polygon_blocks(-1 - item, a, b, depart))
          return true;
      }
    }
  }
  return false;
}

bool ShortestPathGraph::point_free(Vec2 p) const {
  if (std::abs(p.x) > half_width_ + kTolerance || std::abs(p.y) > half_height_ + kTolerance) {
    return false;
  }
  return !point_blocked(p);
}

bool ShortestPathGraph::segment_free(Vec2 a, Vec2 b, bool depart) const {
  // The inner arena rectangle is convex: both ends inside keeps the whole segment inside.
  auto outside = [&](Vec2 p) {
    return std::abs(p.x) > half_width_ + kTolerance || std::abs(p.y) > half_height_ + kTolerance;
  };
  if ((!depart && outside(a)) || outside(b)) return false;
  return !segment_blocked(a, b, depart);
}

bool ShortestPathGraph::arc_free(const ArcCircle& circle, double from_angle, double sweep) const {
  const int samples =
      std::max(2, static_cast<int>(std::ceil(std::abs(sweep) * circle.radius / kArcSampleSpacing)));
  for (int k = 1; k < samples; ++k) {
    const double angle = from_angle + sweep * k / samples;
    if (!point_free(on_circle(circle.center, circle.radius, angle))) return false;
  }
  return true;
}

void ShortestPathGraph::add_edge(int a, int b, double length,
                                 std::vector<std::vector<Edge>>& adjacency, double sweep) const {
  adjacency[a].push_back({b, length, sweep});
  adjacency[b].push_back({a, length, -sweep});
}

void ShortestPathGraph::add_arc_edges(std::vector<Node>& nodes,
                                      std::vector<std::vector<Edge>>& adjacency) const {
  // Group the nodes by circle, sort each group by angle, join neighbours by free arcs.
  std::vector<std::vector<int>> by_circle(circles_.size());
  for (int k = 0; k < static_cast<int>(nodes.size()); ++k) {
    if (nodes[k].circle >= 0) by_circle[nodes[k].circle].push_back(k);
  }
  for (std::size_t c = 0; c < circles_.size(); ++c) {
    auto& group = by_circle[c];
    if (group.size() < 2) continue;
    std::sort(group.begin(), group.end(),
              [&](int a, int b) { return nodes[a].angle < nodes[b].angle; });
    for (std::size_t k = 0; k < group.size(); ++k) {
      const int a = group[k];
      const int b = group[(k + 1) % group.size()];
      double sweep = nodes[b].angle - nodes[a].angle;
      if (sweep < 0.0) sweep += kTwoPi;
      if (!arc_free(circles_[c], nodes[a].angle, sweep)) continue;
      add_edge(a, b, sweep * circles_[c].radius, adjacency, sweep);
    }
  }
}

bool ShortestPathGraph::edge_open(const std::vector<Node>& nodes, int from, const Edge& edge,
                                  const std::vector<Circle>& closed, bool departing) const {
  const Node& a = nodes[static_cast<std::size_t>(from)];
  const Node& b = nodes[static_cast<std::size_t>(edge.to)];
  for (const Circle& disc : closed) {
    double keep = disc.radius + radius_ - kTolerance;
    if (departing) keep = std::min(keep, norm(a.point - disc.center) - kTolerance);
    if (edge.sweep == 0.0) {
      if (point_segment_distance(disc.center, a.point, b.point) < keep) return false;
      continue;
    }
    // The arc: the nearest point is the one in the disc's direction if the arc passes it, else
    // an end.
    const ArcCircle& circle = circles_[static_cast<std::size_t>(a.circle)];
    double along = wrap_angle(angle_of(circle.center, disc.center) - a.angle);
    if (edge.sweep < 0.0) along = -along;
    if (along < 0.0) along += kTwoPi;
    const double nearest = along <= std::abs(edge.sweep)
                               ? std::abs(norm(disc.center - circle.center) - circle.radius)
                               : std::min(norm(disc.center - a.point), norm(disc.center - b.point));
    if (nearest < keep) return false;
  }
  return true;
}

ShortestPath ShortestPathGraph::find(Vec2 start, Vec2 goal, const std::vector<Circle>& closed_discs,
                                     bool depart) const {
  ShortestPath result;
  result.length = std::numeric_limits<double>::infinity();
  if ((!depart && !point_free(start)) || !point_free(goal)) return result;
  // Closed discs holding the goal are ignored; those holding the start too, unless departing
  // (the path then only has to leave them, as it leaves obstacles).
  std::vector<Circle> closed;
  for (const Circle& disc : closed_discs) {
    const double keep = disc.radius + radius_;
    if ((depart || norm(start - disc.center) >= keep) && norm(goal - disc.center) >= keep) {
      closed.push_back(disc);
    }
  }
  const int start_node = static_cast<int>(nodes_.size());
  if (segment_free(start, goal, depart) &&
      (closed.empty() || edge_open({Node{start, -1, 0.0}, Node{goal, -1, 0.0}}, 0,
                                   Edge{1, 0.0, 0.0}, closed, depart))) {
    result.found = true;
    result.length = norm(goal - start);
    result.points = {start, goal};
    return result;
  }

  // The query graph: the stored bitangents plus the tangents from start and goal.
  std::vector<Node> nodes = nodes_;
  std::vector<std::vector<Edge>> adjacency = adjacency_;
  nodes.push_back({start, -1, 0.0});
  const int goal_node = static_cast<int>(nodes.size());
  nodes.push_back({goal, -1, 0.0});
  adjacency.resize(nodes.size());
  for (int endpoint : {start_node, goal_node}) {
    const Vec2 p = nodes[endpoint].point;
    for (int c = 0; c < static_cast<int>(circles_.size()); ++c) {
      const ArcCircle& circle = circles_[c];
      const double d = norm(p - circle.center);
      if (d < circle.radius) {
        // A departing start inside an inflated circle leaves it straight outward (nearer to no
        // point of its obstacle on the way), then may follow it.
        if (!(depart && endpoint == start_node) || d < kTolerance) continue;
        const double angle = angle_of(circle.center, p);
        const Vec2 t = on_circle(circle.center, circle.radius, angle);
        if (!segment_free(p, t, true)) continue;
        const int node = static_cast<int>(nodes.size());
        nodes.push_back({t, c, angle});
        adjacency.emplace_back();
        add_edge(endpoint, node, circle.radius - d, adjacency);
        continue;
      }
      const double alpha = std::acos(std::min(1.0, circle.radius / d));
      const double base = angle_of(circle.center, p);
      for (double angle : {base + alpha, base - alpha}) {
        const Vec2 t = on_circle(circle.center, circle.radius, angle);
        if (!segment_free(p, t, depart && endpoint == start_node)) continue;
        const int node = static_cast<int>(nodes.size());
        nodes.push_back({t, c, wrap_angle(angle)});
        adjacency.emplace_back();
        add_edge(endpoint, node, norm(t - p), adjacency);
      }
    }
  }
  add_arc_edges(nodes, adjacency);

  // Dijkstra from the start.
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> distance(nodes.size(), inf);
  std::vector<int> previous(nodes.size(), -1);
  std::vector<double> previous_sweep(nodes.size(), 0.0);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  distance[start_node] = 0.0;
  queue.push({0.0, start_node});
  while (!queue.empty()) {
    const auto [dist, node] = queue.top();
    queue.pop();
    if (dist > distance[node]) continue;
    if (node == goal_node) break;
    for (const Edge& edge : adjacency[node]) {
      if (!closed.empty() && !edge_open(nodes, node, edge, closed, depart && node == start_node))
        continue;
      const double candidate = dist + edge.length;
      if (candidate < distance[edge.to]) {
        distance[edge.to] = candidate;
        previous[edge.to] = node;
        previous_sweep[edge.to] = edge.sweep;
        queue.push({candidate, edge.to});
      }
    }
  }
  if (!(distance[goal_node] < inf)) return result;

  // Walk back; arcs between consecutive nodes are sampled every 0.1 rad.
  std::vector<int> chain;
  for (int node = goal_node; node >= 0; node = previous[node]) chain.push_back(node);
  std::reverse(chain.begin(), chain.end());
  result.found = true;
  result.length = distance[goal_node];
  result.points.push_back(nodes[chain.front()].point);
  for (std::size_t k = 1; k < chain.size(); ++k) {
    const Node& a = nodes[chain[k - 1]];
    const Node& b = nodes[chain[k]];
    const double sweep = previous_sweep[chain[k]];
    if (sweep != 0.0) {
      const ArcCircle& circle = circles_[a.circle];
      const int samples = std::max(1, static_cast<int>(std::ceil(std::abs(sweep) / 0.1)));
      for (int s = 1; s < samples; ++s) {
        result.points.push_back(
            on_circle(circle.center, circle.radius, a.angle + sweep * s / samples));
      }
    }
    result.points.push_back(b.point);
  }
  return result;
}

GlobalPlanner::GlobalPlanner(const Scenario& scenario, double clearance, double time,
                             const std::vector<double>& narrow)
    : clear_(scenario, scenario.robot.radius + clearance, time),
      exact_(scenario, scenario.robot.radius, time) {
  narrow_.reserve(narrow.size());
  for (double step : narrow) {
    if (step >= 0.0 && step < clearance)
      narrow_.emplace_back(scenario, scenario.robot.radius + step, time);
  }
}

ShortestPath GlobalPlanner::plan(Vec2 start, Vec2 goal, const std::vector<Circle>& closed,
                                 bool depart) const {
  ShortestPath path = clear_.find(start, goal, closed, depart);
  for (std::size_t k = 0; !path.found && k < narrow_.size(); ++k)
    path = narrow_[k].find(start, goal, closed, depart);
  if (!path.found) path = exact_.find(start, goal, closed, depart);
  return path;
}

}  // namespace sacnav
