// Geodesic distance field: obstacle rasterization on a node grid, fast marching from the goal
// (second order where two upwind nodes are known, first order otherwise) and an extension of the
// values into blocked nodes so that bilinear lookups are finite everywhere.
#include "sacnav/env/distance_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sacnav/core/error.hpp"

namespace sacnav {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr std::uint8_t kFar = 0;
constexpr std::uint8_t kTrial = 1;
constexpr std::uint8_t kKnown = 2;

/// Nodes within this many cells of the goal start with their exact straight distance; it removes
/// the point-source error of fast marching (which otherwise grows like log(1/cell)). The seed
/// radius is also kept below the inflation diameter: a segment that short between two free points
/// cannot pass through an inflated obstacle, so the straight distance is the geodesic one.
constexpr double kSeedRadiusCells = 2.0;
constexpr double kSeedRadiusDiameters = 0.95;

bool heap_greater(double a_value, int a_node, double b_value, int b_node) {
  // Ties broken by node index: the order of equal values, hence the result, is deterministic.
  return a_value > b_value || (a_value == b_value && a_node > b_node);
}

}  // namespace

GeodesicField::GeodesicField(const Scenario& scenario, double inflation_radius, double cell,
                             double time)
    : inflation_radius_(inflation_radius), cell_(cell) {
  SACNAV_DEMAND(inflation_radius > 0.0 && std::isfinite(inflation_radius));
  SACNAV_DEMAND(cell > 0.0 && std::isfinite(cell));
  set_scenario(scenario, scenario.goal, time);
}

void GeodesicField::set_scenario(const Scenario& scenario, Vec2 goal, double time) {
  rasterize(scenario, time);
  set_goal(goal);
}

void GeodesicField::rasterize(const Scenario& scenario, double time) {
  // A node lattice centred on the arena that covers it (one node beyond where the width is not
  // a multiple of the cell).
  columns_ = static_cast<int>(std::ceil(scenario.arena_width / cell_ - 1e-9)) + 1;
  rows_ = static_cast<int>(std::ceil(scenario.arena_height / cell_ - 1e-9)) + 1;
  SACNAV_DEMAND(columns_ >= 2 && rows_ >= 2);
  origin_ = {-0.5 * (columns_ - 1) * cell_, -0.5 * (rows_ - 1) * cell_};
  const auto count = static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_);
  occupied_.assign(count, 0);
  state_.resize(count);
  arrival_.resize(count);
  field_.resize(count);
  source_.resize(count);
  queue_.resize(count);
  queued_.resize(count);

  // Walls: the disc must stay strictly inside (as disc_in_collision).
  const double r = inflation_radius_;
  const double wall_x = scenario.half_width() - r;
  const double wall_y = scenario.half_height() - r;
  for (int row = 0; row < rows_; ++row) {
    for (int column = 0; column < columns_; ++column) {
      const Vec2 p = node_position(column, row);
      if (std::abs(p.x) >= wall_x || std::abs(p.y) >= wall_y) occupied_[index(column, row)] = 1;
    }
  }

  // Obstacles: only the nodes inside each inflated bounding box are tested.
  auto for_nodes_in_box = [&](double min_x, double min_y, double max_x, double max_y, auto&& test) {
    const int c0 = std::max(0, static_cast<int>(std::ceil((min_x - origin_.x) / cell_)));
    const int c1 =
        std::min(columns_ - 1, static_cast<int>(std::floor((max_x - origin_.x) / cell_)));
    const int r0 = std::max(0, static_cast<int>(std::ceil((min_y - origin_.y) / cell_)));
    const int r1 = std::min(rows_ - 1, static_cast<int>(std::floor((max_y - origin_.y) / cell_)));
    for (int row = r0; row <= r1; ++row) {
      for (int column = c0; column <= c1; ++column) {
        std::uint8_t& cell = occupied_[index(column, row)];
        if (cell == 0 && test(node_position(column, row))) cell = 1;
      }
    }
  };
  for (const Obstacle& obstacle : scenario.obstacles) {
    if (!obstacle.active_at(time) || obstacle.moving()) continue;  // static scene only
    if (obstacle.kind == Obstacle::Kind::kCircle) {
      const Circle& c = obstacle.circle;
      const double reach = c.radius + r;
      for_nodes_in_box(c.center.x - reach, c.center.y - reach, c.center.x + reach,
                       c.center.y + reach, [&](Vec2 p) {
                         const Vec2 d = p - c.center;
                         return dot(d, d) <= reach * reach;
                       });
    } else {
      const Polygon& polygon = obstacle.polygon;
      double min_x = kInfinity, min_y = kInfinity, max_x = -kInfinity, max_y = -kInfinity;
      for (const Vec2& q : polygon.points) {
        min_x = std::min(min_x, q.x);
        min_y = std::min(min_y, q.y);
        max_x = std::max(max_x, q.x);
        max_y = std::max(max_y, q.y);
      }
      for_nodes_in_box(min_x - r, min_y - r, max_x + r, max_y + r, [&](Vec2 p) {
        return point_polygon_boundary_distance(p, polygon) <= r || point_in_polygon(p, polygon);
      });
    }
  }
  free_nodes_ = static_cast<int>(std::count(occupied_.begin(), occupied_.end(), 0));
}

void GeodesicField::set_goal(Vec2 goal) {
  SACNAV_DEMAND(std::isfinite(goal.x) && std::isfinite(goal.y));
  goal_ = goal;
  std::fill(state_.begin(), state_.end(), kFar);
  std::fill(arrival_.begin(), arrival_.end(), kInfinity);
  heap_.clear();
  seed_goal();
  march();
  extend_into_blocked_nodes();
}

void GeodesicField::seed_goal() {
  // The goal's nearest node, clamped to the grid.
  const int gc =
      std::clamp(static_cast<int>(std::lround((goal_.x - origin_.x) / cell_)), 0, columns_ - 1);
  const int gr =
      std::clamp(static_cast<int>(std::lround((goal_.y - origin_.y) / cell_)), 0, rows_ - 1);
  const double seed_radius =
      std::min(kSeedRadiusCells * cell_, kSeedRadiusDiameters * 2.0 * inflation_radius_);
  const int reach = static_cast<int>(std::ceil(seed_radius / cell_)) + 1;
  auto seed = [&](int column, int row) {
    const int n = index(column, row);
    arrival_[n] = norm(node_position(column, row) - goal_);
    state_[n] = kKnown;
  };

  // Every free node within the seed radius gets its exact straight distance.
  int seeded = 0;
  for (int row = std::max(0, gr - reach); row <= std::min(rows_ - 1, gr + reach); ++row) {
    for (int column = std::max(0, gc - reach); column <= std::min(columns_ - 1, gc + reach);
         ++column) {
      if (occupied_[index(column, row)] != 0) continue;
      if (norm(node_position(column, row) - goal_) > seed_radius) continue;
      seed(column, row);
      ++seeded;
    }
  }
  if (seeded > 0 || free_nodes_ == 0) return;

  // Blocked around the goal (a goal closer to an obstacle than the grid resolves): the nearest
  // free node on the first square ring that has one, with its straight distance (which may cut
  // through an obstacle: a documented approximation for goals the grid cannot resolve).
  for (int ring = reach + 1; ring < std::max(columns_, rows_); ++ring) {
    int best = -1;
    double best_distance = kInfinity;
    for (int row = gr - ring; row <= gr + ring; ++row) {
      if (row < 0 || row >= rows_) continue;
      const bool edge_row = row == gr - ring || row == gr + ring;
      for (int column = gc - ring; column <= gc + ring; column += edge_row ? 1 : 2 * ring) {
        if (column < 0 || column >= columns_ || occupied_[index(column, row)] != 0) continue;
        const double d = norm(node_position(column, row) - goal_);
        if (d < best_distance) {
          best_distance = d;
          best = index(column, row);
        }
      }
    }
    if (best >= 0) {
      seed(best % columns_, best / columns_);
      return;
    }
  }
}

double GeodesicField::solve_eikonal(int node) const {
  const int column = node % columns_;
  const int row = node / columns_;
  // Per axis: the smaller known upwind neighbour gives a one-sided difference, second order
  // (3T - 4T1 + T2) / 2h when the node beyond it is known and not larger, else (T - T1) / h.
  // Each is written alpha * (T - tau): alpha = 1.5 / h, tau = (4 T1 - T2) / 3, or 1 / h, T1.
  double alpha[2] = {0.0, 0.0};
  double tau[2] = {kInfinity, kInfinity};
  for (int axis = 0; axis < 2; ++axis) {
    const int position = axis == 0 ? column : row;
    const int size = axis == 0 ? columns_ : rows_;
    const int stride = axis == 0 ? 1 : columns_;
    double best = kInfinity;
    int direction = 0;
    for (int d : {-1, 1}) {
      const int p = position + d;
      if (p < 0 || p >= size) continue;
      const int neighbour = node + d * stride;
      if (state_[neighbour] == kKnown && arrival_[neighbour] < best) {
        best = arrival_[neighbour];
        direction = d;
      }
    }
    if (direction == 0) continue;
    alpha[axis] = 1.0 / cell_;
    tau[axis] = best;
    const int p2 = position + 2 * direction;
    if (p2 >= 0 && p2 < size) {
      const int second = node + 2 * direction * stride;
      if (state_[second] == kKnown && arrival_[second] <= best) {
        alpha[axis] = 1.5 / cell_;
        tau[axis] = (4.0 * best - arrival_[second]) / 3.0;
      }
    }
  }

  // One axis: T = tau + 1 / alpha. Both: the larger root of
  // sum_k alpha_k^2 (T - tau_k)^2 = 1, valid when it is upwind of both (T >= every tau).
  double single = kInfinity;
  for (int axis = 0; axis < 2; ++axis) {
    if (alpha[axis] > 0.0) single = std::min(single, tau[axis] + 1.0 / alpha[axis]);
  }
  if (alpha[0] == 0.0 || alpha[1] == 0.0) return single;
  const double a0 = alpha[0] * alpha[0];
  const double a1 = alpha[1] * alpha[1];
  const double a = a0 + a1;
  const double b = a0 * tau[0] + a1 * tau[1];
  const double c = a0 * tau[0] * tau[0] + a1 * tau[1] * tau[1] - 1.0;
  const double discriminant = b * b - a * c;
  if (discriminant < 0.0) return single;
  const double both = (b + std::sqrt(discriminant)) / a;
  if (both < std::max(tau[0], tau[1])) return single;
  return std::min(both, single);
}

void GeodesicField::march() {
  auto push = [&](double value, int node) {
    heap_.push_back({value, node});
    std::push_heap(heap_.begin(), heap_.end(), [](const HeapItem& x, const HeapItem& y) {
      return heap_greater(x.value, x.node, y.value, y.node);
    });
  };
  auto pop = [&] {
    std::pop_heap(heap_.begin(), heap_.end(), [](const HeapItem& x, const HeapItem& y) {
      return heap_greater(x.value, x.node, y.value, y.node);
    });
    const HeapItem top = heap_.back();
    heap_.pop_back();
    return top;
  };
  // Neighbours of a node that just became known get a new tentative value.
  auto update_neighbours = [&](int node) {
    const int column = node % columns_;
    const int row = node / columns_;
    const int neighbours[4] = {column > 0 ? node - 1 : -1, column + 1 < columns_ ? node + 1 : -1,
                               row > 0 ? node - columns_ : -1,
                               row + 1 < rows_ ? node + columns_ : -1};
    for (int m : neighbours) {
      if (m < 0 || occupied_[m] != 0 || state_[m] == kKnown) continue;
      const double value = solve_eikonal(m);
      if (value < arrival_[m]) {
        arrival_[m] = value;
        state_[m] = kTrial;
        push(value, m);
      }
    }
  };

  const int count = columns_ * rows_;
  for (int n = 0; n < count; ++n) {
    if (state_[n] == kKnown) update_neighbours(n);
  }
  // Accept the smallest trial value, one node at a time (stale heap entries are skipped).
  while (!heap_.empty()) {
    const HeapItem top = pop();
    if (state_[top.node] == kKnown || top.value != arrival_[top.node]) continue;
    state_[top.node] = kKnown;
    update_neighbours(top.node);
  }
  reached_nodes_ = static_cast<int>(std::count(state_.begin(), state_.end(), kKnown));
}

void GeodesicField::extend_into_blocked_nodes() {
  const int count = columns_ * rows_;
  if (reached_nodes_ == 0) {
    for (int n = 0; n < count; ++n) {
      field_[n] = norm(node_position(n % columns_, n / columns_) - goal_);
    }
    return;
  }

  // Breadth-first growth from the reached region over 8 neighbours: every other node adopts the
  // reached node ("source") that is nearest among those its neighbours carry, and is revisited
  // when a neighbour later offers a nearer one.
  std::fill(queued_.begin(), queued_.end(), 0);
  int head = 0;
  int size = 0;
  auto enqueue = [&](int n) {
    if (queued_[n] != 0) return;
    queued_[n] = 1;
    queue_[(head + size) % count] = n;
    ++size;
  };
  auto squared_cells = [&](int a, int b) {
    const int dc = a % columns_ - b % columns_;
    const int dr = a / columns_ - b / columns_;
    return dc * dc + dr * dr;
  };
  for (int n = 0; n < count; ++n) {
    const bool reached = state_[n] == kKnown;
    source_[n] = reached ? n : -1;
    field_[n] = arrival_[n];
  }
  for (int n = 0; n < count; ++n) {
    if (state_[n] == kKnown) enqueue(n);
  }
  while (size > 0) {
    const int n = queue_[head];
    head = (head + 1) % count;
    --size;
    queued_[n] = 0;
    const int source = source_[n];
    const int column = n % columns_;
    const int row = n / columns_;
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        const int c = column + dc;
        const int r = row + dr;
        if ((dc == 0 && dr == 0) || c < 0 || c >= columns_ || r < 0 || r >= rows_) continue;
        const int m = index(c, r);
        if (state_[m] == kKnown) continue;
        if (source_[m] < 0 || squared_cells(m, source) < squared_cells(m, source_[m])) {
          source_[m] = source;
          enqueue(m);
        }
      }
    }
  }
  for (int n = 0; n < count; ++n) {
    if (state_[n] == kKnown) continue;
    field_[n] =
        arrival_[source_[n]] + cell_ * std::sqrt(static_cast<double>(squared_cells(n, source_[n])));
  }
}

double GeodesicField::distance(Vec2 p) const {
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) return std::numeric_limits<double>::quiet_NaN();
  // Grid coordinates, clamped; a point off the grid adds its distance to the border.
  const double u = std::clamp((p.x - origin_.x) / cell_, 0.0, static_cast<double>(columns_ - 1));
  const double v = std::clamp((p.y - origin_.y) / cell_, 0.0, static_cast<double>(rows_ - 1));
  const Vec2 clamped{origin_.x + u * cell_, origin_.y + v * cell_};
  const double outside = norm(p - clamped);
  const int column = std::min(static_cast<int>(u), columns_ - 2);
  const int row = std::min(static_cast<int>(v), rows_ - 2);
  const double fu = u - column;
  const double fv = v - row;
  const int n = index(column, row);
  const double bottom = field_[n] + fu * (field_[n + 1] - field_[n]);
  const double top = field_[n + columns_] + fu * (field_[n + columns_ + 1] - field_[n + columns_]);
  return bottom + fv * (top - bottom) + outside;
}

bool GeodesicField::reachable(Vec2 p) const {
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
  const double u = std::clamp((p.x - origin_.x) / cell_, 0.0, static_cast<double>(columns_ - 1));
  const double v = std::clamp((p.y - origin_.y) / cell_, 0.0, static_cast<double>(rows_ - 1));
  const int n =
      index(std::min(static_cast<int>(u), columns_ - 2), std::min(static_cast<int>(v), rows_ - 2));
  for (int m : {n, n + 1, n + columns_, n + columns_ + 1}) {
    if (state_[m] == kKnown) return true;
  }
  return false;
}

}  // namespace sacnav
