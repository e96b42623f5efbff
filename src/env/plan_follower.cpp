#include "sacnav/env/plan_follower.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sacnav/core/error.hpp"

namespace sacnav {

void PlanFollower::set_plan(const std::vector<Vec2>& points) {
  SACNAV_DEMAND(!points.empty());
  points_.clear();
  cumulative_.clear();
  // Repeated points would make zero-length segments: drop them.
  for (const Vec2& q : points) {
    SACNAV_DEMAND(std::isfinite(q.x) && std::isfinite(q.y));
    if (!points_.empty() && norm(q - points_.back()) < 1e-9) continue;
    cumulative_.push_back(points_.empty() ? 0.0 : cumulative_.back() + norm(q - points_.back()));
    points_.push_back(q);
  }
  progress_ = 0.0;
  segment_ = 0;
}

void ProgressWatch::set_plan(const std::vector<Vec2>& points, double spacing) {
  if (spacing > 0.0) {
    points_.clear();
    for (std::size_t k = 0; k < points.size(); ++k) {
      if (k > 0) {
        const Vec2 a = points[k - 1], b = points[k];
        const int pieces = static_cast<int>(std::ceil(norm(b - a) / spacing));
        for (int q = 1; q < pieces; ++q) points_.push_back(a + (b - a) * (double(q) / pieces));
      }
      points_.push_back(points[k]);
    }
  } else {
    points_ = points;
  }
  remaining_.assign(points_.size(), 0.0);
  for (std::size_t k = points_.size() - 1; k-- > 0;) {
    remaining_[k] = remaining_[k + 1] + norm(points_[k + 1] - points_[k]);
  }
  best_ = std::numeric_limits<double>::infinity();
  count_ = 0;
}

void ProgressWatch::clear() {
  points_.clear();
  remaining_.clear();
  count_ = 0;
}

bool ProgressWatch::stalled(Vec2 robot, int stuck_steps, Vec2& ahead) {
  if (stuck_steps <= 0 || points_.size() < 2) return false;
  std::size_t nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < points_.size(); ++k) {
    const double d = norm(points_[k] - robot);
    if (d < best) {
      best = d;
      nearest = k;
    }
  }
  const double remaining = best + remaining_[nearest];
  if (remaining < best_ - kProgress) {
    best_ = remaining;
    count_ = 0;
    return false;
  }
  if (++count_ < stuck_steps) return false;
  count_ = 0;
  std::size_t k = nearest;
  while (k + 1 < points_.size() && remaining_[nearest] - remaining_[k] < kAhead) ++k;
  ahead = points_[k];
  return true;
}

void PlanFollower::reserve(std::size_t points) {
  points_.reserve(points);
  cumulative_.reserve(points);
}

void PlanFollower::clear() {
  points_.clear();
  cumulative_.clear();
  progress_ = 0.0;
  segment_ = 0;
}

Vec2 PlanFollower::point_at(double s) const {
  if (s <= 0.0) return points_.front();
  if (s >= cumulative_.back()) return points_.back();
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  const std::size_t b = static_cast<std::size_t>(it - cumulative_.begin());
  const std::size_t a = b - 1;
  const double t = (s - cumulative_[a]) / (cumulative_[b] - cumulative_[a]);
  return points_[a] + (points_[b] - points_[a]) * t;
}

Vec2 PlanFollower::subgoal(Vec2 p, double lookahead, double window) {
  SACNAV_DEMAND(active());
  if (points_.size() == 1) return points_.front();
  // Nearest point on the segments from the last projection to `window` metres beyond it.
  const int last_segment = static_cast<int>(points_.size()) - 2;
  double best_distance = INFINITY, best_s = progress_;
  int best_segment = segment_;
  for (int k = segment_; k <= last_segment; ++k) {
    if (cumulative_[static_cast<std::size_t>(k)] > progress_ + window) break;
    const Vec2 a = points_[static_cast<std::size_t>(k)];
    const Vec2 b = points_[static_cast<std::size_t>(k) + 1];
    const Vec2 ab = b - a;
    const double len2 = dot(ab, ab);
    const double len = std::sqrt(len2);
    // On the segment of the last projection, only the part ahead of it.
    const double t_low =
        k == segment_
            ? std::clamp((progress_ - cumulative_[static_cast<std::size_t>(k)]) / len, 0.0, 1.0)
            : 0.0;
    // Never beyond `window` metres of path ahead of the last projection.
    const double t_high = std::clamp(
        (progress_ + window - cumulative_[static_cast<std::size_t>(k)]) / len, t_low, 1.0);
    const double t = std::clamp(dot(p - a, ab) / len2, t_low, t_high);
    const double s = cumulative_[static_cast<std::size_t>(k)] + t * len;
    const double d = norm(p - (a + ab * t));
    if (d < best_distance) best_distance = d, best_s = s, best_segment = k;
  }
  progress_ = best_s;
  segment_ = best_segment;
  return point_at(progress_ + lookahead);
}

Vec2 PlanFollower::subgoal_in_sight(Vec2 p, double lookahead, const double* x, const double* y,
                                    int n, double radius, PlanSight sight) {
  const Vec2 far = subgoal(p, lookahead);
  if (sight.margin < 0.0) return far;
  Vec2 q = far;
  const auto farthest_keeping = [&](double margin) {
    const double clearance = radius + margin;
    return farthest_visible(
        lookahead, far, [&](Vec2 v) { return line_clear_of_points(p, v, x, y, n, clearance); },
        0.05, q);
  };
  if (!farthest_keeping(sight.margin) && sight.narrow >= 0.0 && sight.narrow < sight.margin) {
    farthest_keeping(sight.narrow);
  }
  return q;
}

int scan_hit_points(Pose2 pose, const double* ranges, const double* beam_cos,
                    const double* beam_sin, int n, double range_max, double* x, double* y) {
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  int hits = 0;
  for (int i = 0; i < n; ++i) {
    const double r = ranges[i];
    if (!(r >= 0.0 && r < range_max)) continue;
    x[hits] = pose.x + r * (c * beam_cos[i] - s * beam_sin[i]);
    y[hits] = pose.y + r * (s * beam_cos[i] + c * beam_sin[i]);
    ++hits;
  }
  return hits;
}

bool line_clear_of_points(Vec2 p, Vec2 q, const double* x, const double* y, int n,
                          double clearance) {
  const Vec2 pq = q - p;
  const double len2 = dot(pq, pq);
  for (int i = 0; i < n; ++i) {
    const Vec2 h{x[i], y[i]};
    const Vec2 ph = h - p;
    const double t = len2 > 0.0 ? std::clamp(dot(ph, pq) / len2, 0.0, 1.0) : 0.0;
    const double d2 = dot(h - (p + pq * t), h - (p + pq * t));
    const double limit = std::min(clearance * clearance, dot(ph, ph));
    if (d2 < limit - 1e-12) return false;
  }
  return true;
}

}  // namespace sacnav
