#include "sacnav/env/explored_plan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "sacnav/core/error.hpp"

namespace sacnav {
namespace {

constexpr double kSqrt2 = 1.4142135623730951;
/// Observations after a failed plan before the next try (a failed search visits every node it
/// can reach; marks only add obstacles, so only the robot's own motion can open a path).
constexpr int kRetryAfter = 10;

}  // namespace

void validate_explored_plan_config(const ExploredPlanConfig& c, const std::string& source,
                                   const std::string& prefix) {
  auto bad = [&](const char* key, const char* rule, double value) {
    throw InputError(source + ": " + prefix + key + " " + rule + ", got " + std::to_string(value));
  };
  if (!(c.cell > 0.0 && c.cell <= 1.0)) bad("cell", "must be in (0, 1] m", c.cell);
  if (!(c.clearance >= 0.0 && c.clearance <= 10.0)) {
    bad("clearance", "must be in [0, 10] m", c.clearance);
  }
  if (!(c.narrow >= 0.0 && c.narrow <= c.clearance)) {
    bad("narrow", "must be in [0, clearance] m", c.narrow);
  }
  if (!(c.free_near >= 0.0 && c.free_near <= 10.0)) {
    bad("free_near", "must be in [0, 10] m", c.free_near);
  }
  if (c.stuck_steps < 0 || c.stuck_steps > 100000) {
    bad("stuck_steps", "must be in [0, 100000] steps (0: off)", c.stuck_steps);
  }
}

ExploredPlanner::ExploredPlanner(double arena_width, double arena_height, double robot_radius,
                                 ExploredPlanConfig config)
    : width_(arena_width),
      height_(arena_height),
      radius_(robot_radius),
      half_w_(0.5 * arena_width),
      half_h_(0.5 * arena_height),
      cell_(config.cell),
      config_(config) {
  if (!(arena_width > 0.0 && arena_height > 0.0 && std::isfinite(arena_width) &&
        std::isfinite(arena_height))) {
    throw InputError("explored plan: the arena must have a positive finite size, got " +
                     std::to_string(arena_width) + " x " + std::to_string(arena_height));
  }
  validate_explored_plan_config(config, "explored plan", "");
  if (!(robot_radius > 0.0 && std::isfinite(robot_radius))) {
    throw InputError("explored plan: the robot radius must be positive, got " +
                     std::to_string(robot_radius));
  }
  columns_ = static_cast<int>(std::floor(arena_width / cell_)) + 1;
  rows_ = static_cast<int>(std::floor(arena_height / cell_)) + 1;
  const double nodes = static_cast<double>(columns_) * rows_;
  if (nodes > 4e7) {
    throw InputError("explored plan: a grid of " + std::to_string(columns_) + " x " +
                     std::to_string(rows_) + " nodes is over the limit of 4e7; use a larger cell");
  }
  inflation_[0] = robot_radius + config.clearance;
  inflation_[1] = robot_radius + config.narrow;
  for (double inflation : inflation_) {
    // Offsets of the nodes whose centre lies within `inflation` of a marked cell's centre.
    const int reach = static_cast<int>(std::ceil(inflation / cell_));
    std::vector<int> offsets;
    for (int dy = -reach; dy <= reach; ++dy) {
      for (int dx = -reach; dx <= reach; ++dx) {
        if (std::hypot(dx * cell_, dy * cell_) <= inflation) {
          offsets.push_back(dx);
          offsets.push_back(dy);
        }
      }
    }
    stencil_.push_back(std::move(offsets));
  }
  const auto n = static_cast<std::size_t>(nodes);
  occupied_.assign(n, 0);
  for (auto& b : blocked_) b.assign(n, 0);
  path_stamp_.assign(n, 0);
  cost_.assign(n, 0.0);
  parent_.assign(n, -1);
  visit_.assign(n, 0);
  reset(Vec2{0.0, 0.0});
}

bool ExploredPlanner::made_for(double arena_width, double arena_height, double robot_radius,
                               const ExploredPlanConfig& c) const {
  return width_ == arena_width && height_ == arena_height && radius_ == robot_radius &&
         config_.cell == c.cell && config_.clearance == c.clearance && config_.narrow == c.narrow &&
         config_.free_near == c.free_near && config_.stuck_steps == c.stuck_steps;
}

void ExploredPlanner::reset(Vec2 goal) {
  goal_ = goal;
  std::fill(occupied_.begin(), occupied_.end(), 0);
  // The walls: nodes whose disc would leave the arena are blocked at every tier.
  for (int t = 0; t < 2; ++t) {
    for (int r = 0; r < rows_; ++r) {
      for (int c = 0; c < columns_; ++c) {
        const Vec2 p = position(r * columns_ + c);
        const bool outside =
            std::abs(p.x) >= half_w_ - inflation_[t] || std::abs(p.y) >= half_h_ - inflation_[t];
        blocked_[t][static_cast<std::size_t>(r * columns_ + c)] = outside ? 1 : 0;
      }
    }
  }
  ++epoch_;
  path_tier_ = -1;
  progress_.clear();
  marked_ = 0;
  plans_ = 0;
  since_failure_ = kRetryAfter;
  replan_ = true;
}

int ExploredPlanner::node_of(Vec2 p) const {
  const int c = std::clamp(static_cast<int>(std::lround((p.x + half_w_) / cell_)), 0, columns_ - 1);
  const int r = std::clamp(static_cast<int>(std::lround((p.y + half_h_) / cell_)), 0, rows_ - 1);
  return r * columns_ + c;
}

Vec2 ExploredPlanner::position(int node) const {
  return {-half_w_ + (node % columns_) * cell_, -half_h_ + (node / columns_) * cell_};
}

void ExploredPlanner::mark(int cell) {
  if (occupied_[static_cast<std::size_t>(cell)] != 0) return;
  occupied_[static_cast<std::size_t>(cell)] = 1;
  ++marked_;
  const int c0 = cell % columns_, r0 = cell / columns_;
  for (int t = 0; t < 2; ++t) {
    const std::vector<int>& s = stencil_[static_cast<std::size_t>(t)];
    for (std::size_t k = 0; k < s.size(); k += 2) {
      const int c = c0 + s[k], r = r0 + s[k + 1];
      if (c < 0 || c >= columns_ || r < 0 || r >= rows_) continue;
      const auto n = static_cast<std::size_t>(r * columns_ + c);
      std::uint16_t& b = blocked_[t][n];
      if (b == 0 && t == path_tier_ && path_stamp_[n] == epoch_) replan_ = true;
      if (b < std::numeric_limits<std::uint16_t>::max()) ++b;
    }
  }
}

bool ExploredPlanner::observe(const double* x, const double* y, int n) {
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) continue;
    if (std::abs(x[i]) > half_w_ + cell_ || std::abs(y[i]) > half_h_ + cell_) continue;
    mark(node_of({x[i], y[i]}));
  }
  if (path_tier_ < 0) return ++since_failure_ >= kRetryAfter;
  return replan_;
}

bool ExploredPlanner::search(int start, int goal, int tier, std::vector<int>& nodes) {
  ++search_id_;
  if (search_id_ == 0) {
    std::fill(visit_.begin(), visit_.end(), 0);
    search_id_ = 1;
  }
  const Vec2 ps = position(start), pg = position(goal);
  const double near2 = config_.free_near * config_.free_near;
  auto passable = [&](int node) {
    if (node == start || node == goal) return true;
    const auto k = static_cast<std::size_t>(node);
    if (occupied_[k] != 0) return false;
    if (blocked_[tier][k] == 0) return true;
    const Vec2 p = position(node);
    const double ds = (p.x - ps.x) * (p.x - ps.x) + (p.y - ps.y) * (p.y - ps.y);
    const double dg = (p.x - pg.x) * (p.x - pg.x) + (p.y - pg.y) * (p.y - pg.y);
    return ds <= near2 || dg <= near2;
  };
  const int gc = goal % columns_, gr = goal / columns_;
  auto heuristic = [&](int node) {
    const int dx = std::abs(node % columns_ - gc), dy = std::abs(node / columns_ - gr);
    return cell_ * (std::max(dx, dy) + (kSqrt2 - 1.0) * std::min(dx, dy));
  };
  heap_.clear();
  cost_[static_cast<std::size_t>(start)] = 0.0;
  parent_[static_cast<std::size_t>(start)] = -1;
  visit_[static_cast<std::size_t>(start)] = search_id_;
  heap_.push_back({heuristic(start), start});
  const auto later = [](const std::pair<double, int>& a, const std::pair<double, int>& b) {
    return a.first > b.first;
  };
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), later);
    const auto [f, node] = heap_.back();
    heap_.pop_back();
    const double g = cost_[static_cast<std::size_t>(node)];
    if (f > g + heuristic(node) + 1e-12) continue;  // a stale entry
    if (node == goal) {
      nodes.clear();
      for (int k = goal; k >= 0; k = parent_[static_cast<std::size_t>(k)]) nodes.push_back(k);
      std::reverse(nodes.begin(), nodes.end());
      return true;
    }
    const int c = node % columns_, r = node / columns_;
    for (int d = 0; d < 8; ++d) {
      const int nc = c + kDx[d], nr = r + kDy[d];
      if (nc < 0 || nc >= columns_ || nr < 0 || nr >= rows_) continue;
      const int next = nr * columns_ + nc;
      if (!passable(next)) continue;
      // A diagonal step must not cut the corner between two blocked nodes.
      if (d >= 4 && (!passable(r * columns_ + nc) || !passable(nr * columns_ + c))) continue;
      const double step = d < 4 ? cell_ : kSqrt2 * cell_;
      const auto k = static_cast<std::size_t>(next);
      const double candidate = g + step;
      if (visit_[k] == search_id_ && cost_[k] <= candidate) continue;
      visit_[k] = search_id_;
      cost_[k] = candidate;
      parent_[k] = node;
      heap_.push_back({candidate + heuristic(next), next});
      std::push_heap(heap_.begin(), heap_.end(), later);
    }
  }
  return false;
}

bool ExploredPlanner::plan(Vec2 from, std::vector<Vec2>& path) {
  ++plans_;
  ++epoch_;
  replan_ = false;
  path.clear();
  const int start = node_of(from), goal = node_of(goal_);
  for (int tier = 0; tier < 2; ++tier) {
    if (!search(start, goal, tier, nodes_)) continue;
    path_tier_ = tier;
    since_failure_ = 0;
    path.push_back(from);
    for (std::size_t k = 1; k + 1 < nodes_.size(); ++k) {
      path_stamp_[static_cast<std::size_t>(nodes_[k])] = epoch_;
      path.push_back(position(nodes_[k]));
    }
    path.push_back(goal_);
    progress_.set_plan(path);
    return true;
  }
  path_tier_ = -1;
  progress_.clear();
  since_failure_ = 0;
  return false;
}

void ExploredPlanner::mark_static(const Scenario& scenario) {
  constexpr double kSpacing = 0.025;  // metres between outline points, half a cell
  std::vector<double> x, y;
  auto add_segment = [&](Vec2 a, Vec2 b) {
    const int n = std::max(1, static_cast<int>(std::ceil(norm(b - a) / kSpacing)));
    for (int k = 0; k < n; ++k) {
      x.push_back(a.x + (b.x - a.x) * k / n);
      y.push_back(a.y + (b.y - a.y) * k / n);
    }
  };
  for (const Obstacle& o : scenario.obstacles) {
    if (o.moving() || !o.active_at(0.0)) continue;
    if (o.kind == Obstacle::Kind::kCircle) {
      const Circle& c = o.circle;
      const int n = std::max(8, static_cast<int>(std::ceil(2.0 * kPi * c.radius / kSpacing)));
      for (int k = 0; k < n; ++k) {
        const double angle = 2.0 * kPi * k / n;
        x.push_back(c.center.x + c.radius * std::cos(angle));
        y.push_back(c.center.y + c.radius * std::sin(angle));
      }
    } else {
      const auto& p = o.polygon.points;
      for (std::size_t e = 0; e < p.size(); ++e) add_segment(p[e], p[(e + 1) % p.size()]);
    }
  }
  observe(x.data(), y.data(), static_cast<int>(x.size()));
}

bool ExploredPlanner::watch(Vec2 robot) {
  constexpr double kBlock = 0.1;  // radius of the disc marked on the passage ahead
  if (config_.stuck_steps == 0 || path_tier_ < 0) return false;
  Vec2 centre;
  if (!progress_.stalled(robot, config_.stuck_steps, centre)) return false;
  const int reach = static_cast<int>(std::ceil(kBlock / cell_));
  const int middle = node_of(centre);
  const int c0 = middle % columns_, r0 = middle / columns_;
  for (int dr = -reach; dr <= reach; ++dr) {
    for (int dc = -reach; dc <= reach; ++dc) {
      const int c = c0 + dc, r = r0 + dr;
      if (c < 0 || c >= columns_ || r < 0 || r >= rows_) continue;
      const Vec2 p = position(r * columns_ + c);
      if (norm(p - centre) > kBlock || norm(p - robot) <= config_.free_near ||
          norm(p - goal_) <= config_.free_near) {
        continue;
      }
      mark(r * columns_ + c);
    }
  }
  return true;
}

}  // namespace sacnav
