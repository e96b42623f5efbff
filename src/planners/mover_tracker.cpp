#include "sacnav/planners/mover_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planners/beams.hpp"
#include "sacnav/core/error.hpp"

namespace sacnav {

void validate_mover_tracker_config(const MoverTrackerConfig& c, const std::string& source,
                                   const std::string& prefix) {
  auto bad = [&](const char* key, const char* rule, double value) {
    throw InputError(source + ": " + prefix + key + " " + rule + ", got " + std::to_string(value));
  };
  auto metres = [&](const char* key, double value, double lo, double hi) {
    if (!(value >= lo && value <= hi)) {
      bad(key, ("must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "] m").c_str(),
          value);
    }
  };
  metres("join_distance", c.join_distance, 0.01, 5.0);
  metres("max_extent", c.max_extent, 0.01, 10.0);
  metres("foreground_gap", c.foreground_gap, 0.0, 5.0);
  metres("gate", c.gate, 0.01, 5.0);
  if (c.min_points < 1 || c.min_points > 1000)
    bad("min_points", "must be in [1, 1000]", c.min_points);
  metres("position_noise", c.position_noise, 0.001, 1.0);
  if (!(c.accel_noise > 0.0 && c.accel_noise <= 100.0)) {
    bad("accel_noise", "must be in (0, 100] m/s^2", c.accel_noise);
  }
  if (c.min_age < 2 || c.min_age > 1000) bad("min_age", "must be in [2, 1000] scans", c.min_age);
  if (!(c.min_speed >= 0.0 && c.min_speed <= 10.0)) {
    bad("min_speed", "must be in [0, 10] m/s", c.min_speed);
  }
  if (!(c.max_speed > c.min_speed && c.max_speed <= 20.0)) {
    bad("max_speed", "must be above min_speed and at most 20 m/s", c.max_speed);
  }
  if (c.max_missed < 0 || c.max_missed > 100)
    bad("max_missed", "must be in [0, 100] scans", c.max_missed);
  if (c.free_lag < 0 || c.free_lag > MoverTracker::kMaxLag) {
    bad("free_lag", "must be in [0, 16] scans", c.free_lag);
  }
  metres("free_gap", c.free_gap, 0.0, 5.0);
  metres("free_range", c.free_range, 0.0, 100.0);
  if (c.evidence_scans < 0 || c.evidence_scans > 1000) {
    bad("evidence_scans", "must be in [0, 1000] scans", c.evidence_scans);
  }
}

MoverTracker::MoverTracker(const LidarConfig& lidar, double dt, MoverTrackerConfig config)
    : config_(config), dt_(dt), range_cutoff_(planners_detail::kNoHitFraction * lidar.range_max) {
  validate_mover_tracker_config(config_, "mover tracker", "tracker.");
  SACNAV_DEMAND(dt > 0.0 && lidar.beams > 1);
  const std::vector<double> angles = planners_detail::beam_angles(lidar);
  for (double a : angles) {
    cos_.push_back(std::cos(a));
    sin_.push_back(std::sin(a));
  }
  const double spacing = angles[1] - angles[0];
  wraps_ = angles.back() - angles.front() + 1.5 * spacing >= 2.0 * kPi;
  angle_min_ = angles.front();
  spacing_ = spacing;
  moved_.resize(angles.size());
  past_.resize(angles.size() * config_.free_lag);
  px_.resize(angles.size());
  py_.resize(angles.size());
  detections_.reserve(angles.size());
  claimed_.resize(lidar.beams);
  moving_.reserve(kMaxTracks);
}

void MoverTracker::reset() {
  tracks_used_ = 0;
  past_size_ = 0;
  pose_ = Pose2{};
  first_ = true;
  moving_.clear();
}

void MoverTracker::start(Track& t, const Detection& d) const {
  t = Track{};
  t.x = d.x;
  t.y = d.y;
  t.radius = d.radius;
  t.p00 = config_.position_noise * config_.position_noise;
  t.p11 = config_.max_speed * config_.max_speed / 4.0;  // any speed up to about max_speed
  t.evidence = d.moved ? config_.evidence_scans : 0;
  t.age = 1;
}

void MoverTracker::predict(Track& t, double dt) const {
  const double q = config_.accel_noise * config_.accel_noise;
  t.x += t.vx * dt;
  t.y += t.vy * dt;
  const double p00 = t.p00 + 2.0 * dt * t.p01 + dt * dt * t.p11 + q * dt * dt * dt * dt / 4.0;
  const double p01 = t.p01 + dt * t.p11 + q * dt * dt * dt / 2.0;
  t.p11 += q * dt * dt;
  t.p00 = p00;
  t.p01 = p01;
}

void MoverTracker::correct(Track& t, const Detection& d) const {
  const double r = config_.position_noise * config_.position_noise;
  const double s = t.p00 + r;
  const double k0 = t.p00 / s, k1 = t.p01 / s;
  const double ex = d.x - t.x, ey = d.y - t.y;
  t.x += k0 * ex;
  t.y += k0 * ey;
  t.vx += k1 * ex;
  t.vy += k1 * ey;
  const double p00 = (1.0 - k0) * t.p00, p01 = (1.0 - k0) * t.p01;
  t.p11 -= k1 * t.p01;
  t.p00 = p00;
  t.p01 = p01;
}

void MoverTracker::mark_moved() {
  const int n = static_cast<int>(cos_.size());
  std::fill(moved_.begin(), moved_.end(), 0);
  if (config_.free_lag == 0 || past_size_ < config_.free_lag) return;
  const int then = (past_head_ + 1) % config_.free_lag;  // the oldest kept: free_lag scans ago
  const double* old = past_.data() + static_cast<std::size_t>(then) * n;
  const Pose2& a = past_pose_[then];
  // Now's robot frame -> odometry frame -> the older scan's frame.
  const double cb = std::cos(pose_.yaw), sb = std::sin(pose_.yaw);
  const double ca = std::cos(a.yaw), sa = std::sin(a.yaw);
  for (int k = 0; k < n; ++k) {
    // Farther out the older scan's beams are too far apart: a corner between two of them
    // passes for free space.
    if (std::isnan(px_[k]) || std::hypot(px_[k], py_[k]) > config_.free_range) continue;
    const double ox = pose_.x + cb * px_[k] - sb * py_[k] - a.x;
    const double oy = pose_.y + sb * px_[k] + cb * py_[k] - a.y;
    const double qx = ca * ox + sa * oy, qy = -sa * ox + ca * oy;
    const double d = std::hypot(qx, qy);
    double f = (std::atan2(qy, qx) - angle_min_) / spacing_;
    if (wraps_) f = std::fmod(f + n, static_cast<double>(n));
    const int i0 = static_cast<int>(std::floor(f));
    int i1 = i0 + 1;
    if (wraps_) i1 %= n;
    if (i0 < 0 || i1 >= n || i0 >= n) continue;  // outside the older scan's field of view
    // Both beams around the direction saw farther than the point (no hit: free to range_max).
    // A beam that hit nothing saw free space to its range, but near that limit an object a
    // little farther than the point is just out of reach: only up to 90 % of it.
    auto free_beyond = [&](int i) {
      const double r = old[i];
      return !(r < range_cutoff_) ? d + config_.free_gap < 0.9 * range_cutoff_
                                  : r >= d + config_.free_gap;
    };
    moved_[k] = free_beyond(i0) && free_beyond(i1);
  }
}

void MoverTracker::add_detection(int first, int len, bool moved) {
  const int n = static_cast<int>(cos_.size());
  const int end = (first + len - 1) % n;
  const double extent = std::hypot(px_[first] - px_[end], py_[first] - py_[end]);
  double mx = 0.0, my = 0.0;
  for (int j = 0; j < len; ++j) {
    mx += px_[(first + j) % n];
    my += py_[(first + j) % n];
  }
  mx /= len;
  my /= len;
  const double radius = 0.5 * extent;
  const double d = std::hypot(mx, my);
  if (d > 0.0) {
    const double push = (2.0 / kPi) * radius / d;
    mx += push * mx;
    my += push * my;
  }
  // To the odometry frame.
  const double c = std::cos(pose_.yaw), s = std::sin(pose_.yaw);
  detections_.push_back({pose_.x + c * mx - s * my, pose_.y + s * mx + c * my, radius, moved});
}

void MoverTracker::detect(const double* ranges) {
  detections_.clear();
  const int n = static_cast<int>(cos_.size());
  for (int k = 0; k < n; ++k) {
    const double r = ranges[k];
    if (r >= 0.0 && r < range_cutoff_) {
      px_[k] = r * cos_[k];
      py_[k] = r * sin_[k];
    } else {
      px_[k] = py_[k] = std::numeric_limits<double>::quiet_NaN();
    }
  }
  mark_moved();
  auto hit = [&](int k) { return !std::isnan(px_[k]); };
  auto joined = [&](int a, int b) {  // neighbouring beams a, b on one segment
    if (!hit(a) || !hit(b)) return false;
    // join_distance plus the beam spacing at that range (the sensor's own gap between points).
    const double reach = config_.join_distance + std::min(ranges[a], ranges[b]) * spacing_;
    return std::hypot(px_[a] - px_[b], py_[a] - py_[b]) <= reach;
  };
  // Start at a break so that no segment is split by the wrap-around.
  int start = 0;
  if (wraps_) {
    start = -1;
    for (int k = 0; k < n && start < 0; ++k) {
      if (!joined((k + n - 1) % n, k)) start = k;
    }
    if (start < 0) return;  // one closed segment all around: a wall
  }
  int k = 0;
  while (k < n) {
    const int first = (start + k) % n;
    if (!hit(first)) {
      ++k;
      continue;
    }
    int len = 1;
    while (k + len < n && joined((start + k + len - 1) % n, (start + k + len) % n)) ++len;
    const int end = (start + k + len - 1) % n;
    k += len;
    const double extent = std::hypot(px_[first] - px_[end], py_[first] - py_[end]);
    // In front of both neighbouring beams' readings (or of nothing).
    auto behind = [&](int neighbour, int own) {
      if (neighbour < 0 || neighbour >= n) return true;  // the scan's edge
      if (!hit(neighbour)) return true;
      return ranges[neighbour] >= ranges[own] + config_.foreground_gap;
    };
    const int before = wraps_ ? (first + n - 1) % n : first - 1;
    const int after = wraps_ ? (end + 1) % n : end + 1;
    if (len >= config_.min_points && extent <= config_.max_extent && behind(before, first) &&
        behind(after, end)) {
      bool moved = false;
      for (int j = 0; j < len && !moved; ++j) moved = moved_[(first + j) % n] != 0;
      add_detection(first, len, moved);
      continue;
    }
    // Not a small object on its own (touching a wall or another obstacle): the run of points
    // that lie where the older scan saw through, if small enough.
    int a = -1, b = -1;
    for (int j = 0; j < len; ++j) {
      if (!moved_[(first + j) % n]) continue;
      if (a < 0) a = j;
      b = j;
    }
    if (a < 0 || b - a + 1 < config_.min_points) continue;
    const int fa = (first + a) % n, fb = (first + b) % n;
    if (std::hypot(px_[fa] - px_[fb], py_[fa] - py_[fb]) > config_.max_extent) continue;
    add_detection(fa, b - a + 1, true);
  }
}

void MoverTracker::update(const double* ranges, int count, const Pose2& motion, double elapsed) {
  const double dt = elapsed > 0.0 ? elapsed : dt_;
  SACNAV_DEMAND(count == static_cast<int>(cos_.size()));
  if (first_) {
    first_ = false;
  } else {
    const double c = std::cos(pose_.yaw), s = std::sin(pose_.yaw);
    pose_ = {pose_.x + c * motion.x - s * motion.y, pose_.y + s * motion.x + c * motion.y,
             std::remainder(pose_.yaw + motion.yaw, 2.0 * kPi)};
  }
  for (int i = 0; i < tracks_used_; ++i) predict(tracks_[i], dt);
  detect(ranges);
  // Nearest pairs first: repeatedly the closest (track prediction, detection) within the gate.
  const int tracks = tracks_used_;
  const int found = static_cast<int>(detections_.size());
  std::array<int, kMaxTracks> match;
  match.fill(-1);
  std::fill(claimed_.begin(), claimed_.end(), 0);  // detections already matched
  for (;;) {
    double best = config_.gate;
    int bt = -1, bd = -1;
    for (int i = 0; i < tracks; ++i) {
      if (match[i] >= 0) continue;
      const Track& t = tracks_[i];
      const double qx = t.x, qy = t.y;  // predicted to this scan
      for (int j = 0; j < found; ++j) {
        if (claimed_[j]) continue;
        const double d = std::hypot(detections_[j].x - qx, detections_[j].y - qy);
        if (d < best) {
          best = d;
          bt = i;
          bd = j;
        }
      }
    }
    if (bt < 0) break;
    match[bt] = bd;
    claimed_[bd] = 1;
  }
  // Correct matched tracks, age the rest, drop the lost ones (compacting in place).
  int kept = 0;
  for (int i = 0; i < tracks; ++i) {
    Track t = tracks_[i];
    if (match[i] >= 0) {
      const Detection& d = detections_[match[i]];
      correct(t, d);
      t.radius = d.radius;
      t.missed = 0;
      ++t.age;
      t.evidence = d.moved ? config_.evidence_scans : std::max(0, t.evidence - 1);
      if (std::hypot(t.vx, t.vy) > config_.max_speed) start(t, d);  // an association error
    } else if (++t.missed > config_.max_missed) {
      continue;
    }
    tracks_[kept++] = t;
  }
  tracks_used_ = kept;
  // New tracks for the detections nobody claimed.
  for (int j = 0; j < found && tracks_used_ < kMaxTracks; ++j) {
    if (!claimed_[j]) start(tracks_[tracks_used_++], detections_[j]);
  }

  // This scan for later free-space tests.
  if (config_.free_lag > 0) {
    past_head_ = (past_head_ + 1) % config_.free_lag;
    std::copy(ranges, ranges + count, past_.begin() + static_cast<std::size_t>(past_head_) * count);
    past_pose_[past_head_] = pose_;
    past_size_ = std::min(past_size_ + 1, config_.free_lag);
  }
  // The moving ones, in the robot frame.
  moving_.clear();
  const double c = std::cos(pose_.yaw), s = std::sin(pose_.yaw);
  for (int i = 0; i < tracks_used_; ++i) {
    const Track& t = tracks_[i];
    if (t.missed > 0 || t.age < config_.min_age) continue;
    if (config_.free_lag > 0 && config_.evidence_scans > 0 && t.evidence == 0) continue;
    const double speed = std::hypot(t.vx, t.vy);
    if (speed < config_.min_speed) continue;
    const double dx = t.x - pose_.x, dy = t.y - pose_.y;
    moving_.push_back(
        {c * dx + s * dy, -s * dx + c * dy, c * t.vx + s * t.vy, -s * t.vx + c * t.vy, t.radius});
  }
}

}  // namespace sacnav
