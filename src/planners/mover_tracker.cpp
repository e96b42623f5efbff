#include "sacnav/planners/mover_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "planners/beams.hpp"
#include "sacnav/core/error.hpp"

namespace sacnav {
namespace {

// Line tracks (rotating segments). Their angle filter: detection noise (rad, a 1 m line) and rate
// change (rad/s^2); association: angle gate (rad) and the largest distance (m) of a detection's
// centroid from the track's line; the pivot's sums fade by kLineFade per scan and give a pivot once
// their smaller eigenvalue reaches kLinePivotSpread (about the squared angle spread times the
// scans).
constexpr double kLineAngleNoise = 0.03;
constexpr double kLineAccelNoise = 2.0;
constexpr double kLineGate = 0.35;
constexpr double kLineGap = 0.15;
constexpr double kLineFade = 0.9;
constexpr double kLinePivotSpread = 0.03;
/// Farthest (m) a pivot may lie beyond the visible ends of its line.
constexpr double kLinePivotSlack = 0.2;
/// Scans a line track coasts on its rate without a detection (a door seen edge on shows too few
/// points for a line for a few tenths of a radian); it is still reported meanwhile.
constexpr int kLineMaxMissed = 15;
/// Turning detections in a row before a line track counts as rotating (with 2, false rotating
/// tracks among movers near walls were twice as frequent; docs/BENCHMARKS.md).
constexpr int kLineConfirm = 3;
/// Largest pivot change (m) between scans that keeps the half length seen so far.
constexpr double kLinePivotSteady = 0.03;

/// The covariance of a constant-rate Kalman filter's (value, rate) after `dt` seconds of white
/// acceleration noise of variance q.
void predict_covariance(double& p00, double& p01, double& p11, double dt, double q) {
  const double n00 = p00 + 2.0 * dt * p01 + dt * dt * p11 + q * dt * dt * dt * dt / 4.0;
  const double n01 = p01 + dt * p11 + q * dt * dt * dt / 2.0;
  p11 += q * dt * dt;
  p00 = n00;
  p01 = n01;
}

/// A measurement of the value with noise variance r: the gains of value and rate, and the
/// covariance updated.
std::pair<double, double> correct_covariance(double& p00, double& p01, double& p11, double r) {
  const double s = p00 + r;
  const double k0 = p00 / s, k1 = p01 / s;
  const double n00 = (1.0 - k0) * p00, n01 = (1.0 - k0) * p01;
  p11 -= k1 * p01;
  p00 = n00;
  p01 = n01;
  return {k0, k1};
}

/// Nearest pairs first: repeatedly the pair (track i, detection j), neither matched yet, with the
/// smallest cost(i, j) below `gate`; then match[i] = j and claimed[j] = 1 (match -1: none).
template <typename Cost>
void match_nearest_first(int tracks, int found, double gate, const Cost& cost, int* match,
                         char* claimed) {
  std::fill(match, match + tracks, -1);
  std::fill(claimed, claimed + found, 0);
  for (;;) {
    double best = gate;
    int bt = -1, bd = -1;
    for (int i = 0; i < tracks; ++i) {
      if (match[i] >= 0) continue;
      for (int j = 0; j < found; ++j) {
        if (claimed[j]) continue;
        const double c = cost(i, j);
        if (c < best) {
          best = c;
          bt = i;
          bd = j;
        }
      }
    }
    if (bt < 0) break;
    match[bt] = bd;
    claimed[bd] = 1;
  }
}

/// Mean of the points first .. first + len - 1 (indices mod n) of x, y.
void segment_mean(const double* x, const double* y, int n, int first, int len, double& mx,
                  double& my) {
  mx = my = 0.0;
  for (int j = 0; j < len; ++j) {
    mx += x[(first + j) % n];
    my += y[(first + j) % n];
  }
  mx /= len;
  my /= len;
}

/// Angle difference of two lines (mod pi), in [-pi/2, pi/2).
double line_difference(double a, double b) {
  double d = std::fmod(a - b + 0.5 * kPi, kPi);
  if (d < 0.0) d += kPi;
  return d - 0.5 * kPi;
}

}  // namespace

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
  metres("line_min_extent", c.line_min_extent, 0.01, 100.0);
  if (!(c.line_max_extent == 0.0 ||
        (c.line_max_extent >= c.line_min_extent && c.line_max_extent <= 100.0))) {
    bad("line_max_extent", "must be 0 (off) or in [line_min_extent, 100] m", c.line_max_extent);
  }
  if (c.line_min_points < 3 || c.line_min_points > 1000) {
    bad("line_min_points", "must be in [3, 1000]", c.line_min_points);
  }
  metres("line_fit_rms", c.line_fit_rms, 0.0, 1.0);
  if (!(c.line_min_rate > 0.0 && c.line_min_rate <= 100.0)) {
    bad("line_min_rate", "must be in (0, 100] rad/s", c.line_min_rate);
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
  line_detections_.reserve(angles.size());
  line_claimed_.resize(angles.size());
  rotating_.reserve(kMaxLines);
}

void MoverTracker::reset() {
  tracks_used_ = 0;
  past_size_ = 0;
  pose_ = Pose2{};
  first_ = true;
  moving_.clear();
  lines_used_ = 0;
  rotating_.clear();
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
  t.x += t.vx * dt;
  t.y += t.vy * dt;
  predict_covariance(t.p00, t.p01, t.p11, dt, config_.accel_noise * config_.accel_noise);
}

void MoverTracker::correct(Track& t, const Detection& d) const {
  const auto [k0, k1] =
      correct_covariance(t.p00, t.p01, t.p11, config_.position_noise * config_.position_noise);
  const double ex = d.x - t.x, ey = d.y - t.y;
  t.x += k0 * ex;
  t.y += k0 * ey;
  t.vx += k1 * ex;
  t.vy += k1 * ey;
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
  segment_mean(px_.data(), py_.data(), n, first, len, mx, my);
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

void MoverTracker::add_line_detection(int first, int len, bool moved) {
  const int n = static_cast<int>(cos_.size());
  double mx = 0.0, my = 0.0;
  segment_mean(px_.data(), py_.data(), n, first, len, mx, my);
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (int j = 0; j < len; ++j) {
    const double dx = px_[(first + j) % n] - mx, dy = py_[(first + j) % n] - my;
    sxx += dx * dx;
    sxy += dx * dy;
    syy += dy * dy;
  }
  sxx /= len;
  sxy /= len;
  syy /= len;
  // The smaller eigenvalue of the covariance: the mean squared distance to the fitted line.
  const double half_sum = 0.5 * (sxx + syy);
  const double spread = std::sqrt(0.25 * (sxx - syy) * (sxx - syy) + sxy * sxy);
  const double across = std::max(0.0, half_sum - spread);
  if (std::sqrt(across) > config_.line_fit_rms) return;
  const double phi = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  const double ux = std::cos(phi), uy = std::sin(phi);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int j = 0; j < len; ++j) {
    const double t = (px_[(first + j) % n] - mx) * ux + (py_[(first + j) % n] - my) * uy;
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  if (hi - lo < config_.line_min_extent || hi - lo > config_.line_max_extent) return;
  const double c = std::cos(pose_.yaw), s = std::sin(pose_.yaw);
  double angle = std::fmod(phi + pose_.yaw, kPi);
  if (angle < 0.0) angle += kPi;
  // lo and hi are along phi; along the direction of `angle` they may have turned round.
  if (std::cos(angle - phi - pose_.yaw) < 0.0) {
    const double t = lo;
    lo = -hi;
    hi = -t;
  }
  line_detections_.push_back(
      {pose_.x + c * mx - s * my, pose_.y + s * mx + c * my, angle, lo, hi, moved});
}

void MoverTracker::detect(const double* ranges) {
  detections_.clear();
  line_detections_.clear();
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
    // The run [a, b] of the segment's points that lie where the older scan saw through.
    int a = -1, b = -1;
    for (int j = 0; j < len; ++j) {
      if (!moved_[(first + j) % n]) continue;
      if (a < 0) a = j;
      b = j;
    }
    const bool moved = a >= 0;
    if (config_.line_max_extent > 0.0 && len >= config_.line_min_points) {
      add_line_detection(first, len, moved);
    }
    if (len >= config_.min_points && extent <= config_.max_extent && behind(before, first) &&
        behind(after, end)) {
      add_detection(first, len, moved);
      continue;
    }
    // Not a small object on its own (touching a wall or another obstacle): the run of points in
    // formerly free space, if small enough.
    if (!moved || b - a + 1 < config_.min_points) continue;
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
  // Nearest pairs first: the closest (track prediction, detection) within the gate.
  const int tracks = tracks_used_;
  const int found = static_cast<int>(detections_.size());
  std::array<int, kMaxTracks> match;
  match_nearest_first(
      tracks, found, config_.gate,
      [&](int t, int d) {
        return std::hypot(detections_[d].x - tracks_[t].x, detections_[d].y - tracks_[t].y);
      },
      match.data(), claimed_.data());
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

  if (config_.line_max_extent > 0.0) update_lines(dt);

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

void MoverTracker::start_line(LineTrack& t, const LineDetection& d) const {
  t = LineTrack{};
  t.angle = d.angle;
  t.p00 = kLineAngleNoise * kLineAngleNoise;
  t.p11 = 1.0;  // any rate up to about 2 rad/s
  t.evidence = d.moved ? config_.evidence_scans : 0;
  correct_line(t, d, d.angle);  // no innovation: only the covariance and the pivot's sums
}

void MoverTracker::correct_line(LineTrack& t, const LineDetection& d, double measured) const {
  // The angle filter (as correct() for positions); a shorter line's angle is less certain (its
  // noise taken as kLineAngleNoise for a line of 1 m, inversely proportional to its length).
  const double noise = kLineAngleNoise / std::max(d.last - d.first, 0.1);
  const auto [gain0, gain1] = correct_covariance(t.p00, t.p01, t.p11, noise * noise);
  const double e = measured - t.angle;
  t.angle += gain0 * e;
  t.rate += gain1 * e;
  // The pivot: the point nearest every line so far (I - u u^T projects across a line).
  const double ux = std::cos(measured), uy = std::sin(measured);
  const double m00 = 1.0 - ux * ux, m01 = -ux * uy, m11 = 1.0 - uy * uy;
  t.a00 = kLineFade * t.a00 + m00;
  t.a01 = kLineFade * t.a01 + m01;
  t.a11 = kLineFade * t.a11 + m11;
  t.b0 = kLineFade * t.b0 + m00 * d.cx + m01 * d.cy;
  t.b1 = kLineFade * t.b1 + m01 * d.cx + m11 * d.cy;
  t.cx = d.cx;
  t.cy = d.cy;
  const double half_trace = 0.5 * (t.a00 + t.a11);
  const double smaller =
      half_trace - std::sqrt(0.25 * (t.a00 - t.a11) * (t.a00 - t.a11) + t.a01 * t.a01);
  const bool had_pivot = t.pivot_ok;
  t.pivot_ok = false;
  if (smaller < kLinePivotSpread) return;
  const double det = t.a00 * t.a11 - t.a01 * t.a01;
  const double px = (t.a11 * t.b0 - t.a01 * t.b1) / det;
  const double py = (t.a00 * t.b1 - t.a01 * t.b0) / det;
  // Along the detection's direction from its centroid; a pivot beyond the visible ends (plus
  // slack) is not one.
  const double along = (px - d.cx) * std::cos(d.angle) + (py - d.cy) * std::sin(d.angle);
  if (along < d.first - kLinePivotSlack || along > d.last + kLinePivotSlack) return;
  // The half length: the farthest point seen from the pivot, kept while the pivot stays put
  // (within kLinePivotSteady of the last scan's; early pivots wander).
  const double reach = std::max(std::abs(d.first - along), std::abs(d.last - along));
  const bool steady = had_pivot && std::hypot(px - t.px, py - t.py) <= kLinePivotSteady;
  t.pivot_ok = true;
  t.px = px;
  t.py = py;
  t.half = steady ? std::max(0.98 * t.half, reach) : reach;
}

void MoverTracker::update_lines(double dt) {
  for (int i = 0; i < lines_used_; ++i) {
    LineTrack& t = lines_[i];
    t.angle += t.rate * dt;
    predict_covariance(t.p00, t.p01, t.p11, dt, kLineAccelNoise * kLineAccelNoise);
  }
  // Nearest angle first, near the track's line: through its pivot once it has one, else its
  // last centroid.
  const int tracks = lines_used_;
  const int found = static_cast<int>(line_detections_.size());
  std::array<int, kMaxLines> match;
  auto cost = [&](int i, int j) {
    const LineTrack& t = lines_[i];
    const LineDetection& d = line_detections_[j];
    const double ox = t.pivot_ok ? t.px : t.cx, oy = t.pivot_ok ? t.py : t.cy;
    const double gap = std::abs((ox - d.cx) * -std::sin(d.angle) + (oy - d.cy) * std::cos(d.angle));
    if (gap > kLineGap || std::hypot(d.cx - ox, d.cy - oy) > config_.line_max_extent) {
      return std::numeric_limits<double>::infinity();
    }
    return std::abs(line_difference(d.angle, t.angle));
  };
  match_nearest_first(tracks, found, kLineGate, cost, match.data(), line_claimed_.data());
  int kept = 0;
  for (int i = 0; i < tracks; ++i) {
    LineTrack t = lines_[i];
    if (match[i] >= 0) {
      const LineDetection& d = line_detections_[match[i]];
      correct_line(t, d, t.angle + line_difference(d.angle, t.angle));
      t.missed = 0;
      t.evidence = d.moved ? config_.evidence_scans : std::max(0, t.evidence - 1);
      const bool turning = t.pivot_ok && std::abs(t.rate) >= config_.line_min_rate &&
                           t.half <= config_.line_max_extent;
      t.confirmed = turning ? t.confirmed + 1 : 0;
    } else if (++t.missed > kLineMaxMissed) {
      continue;
    }
    lines_[kept++] = t;
  }
  lines_used_ = kept;
  for (int j = 0; j < found && lines_used_ < kMaxLines; ++j) {
    if (!line_claimed_[j]) start_line(lines_[lines_used_++], line_detections_[j]);
  }
  rotating_.clear();
  const double c = std::cos(pose_.yaw), s = std::sin(pose_.yaw);
  for (int i = 0; i < lines_used_; ++i) {
    const LineTrack& t = lines_[i];
    // Turning (pivot, rate, a half length a door can have) in kLineConfirm detections in a row; a
    // track coasting since then is still reported.
    if (t.confirmed < kLineConfirm) continue;
    if (config_.free_lag > 0 && config_.evidence_scans > 0 && t.evidence == 0) continue;
    const double dx = t.px - pose_.x, dy = t.py - pose_.y;
    rotating_.push_back({c * dx + s * dy, -s * dx + c * dy, t.angle - pose_.yaw, t.rate, t.half});
  }
}

}  // namespace sacnav
