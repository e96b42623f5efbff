#pragma once
// Moving-obstacle tracker on the range scan: what a deployed stack's obstacle tracker gives its
// collision monitor (Nav2's dynamic obstacles, leg and people trackers), from the same scan the
// policy sees and the robot's own motion, with nothing from the simulator.
//
// Each scan is cut into segments of consecutive hits whose neighbouring points lie within
// `join_distance` plus the beam spacing at their range. A segment is a detection when it is a small
// object on its own: at least `min_points` points, at most `max_extent` wide, in front of what its
// two neighbouring beams see (nothing, or something `foreground_gap` farther; a stretch of wall
// seen at a grazing angle is not). A mover touching a wall or a post is not on its own; for it, a
// free-space test: a point that lies `free_gap` short of what the scan of `free_lag` scans ago saw
// along that direction (both beams around it) is in space that was free then; the run of such
// points in a segment, if at most `max_extent` wide, is a detection too. A detection's centre is
// the points' mean pushed away from the sensor by 2/pi of its half width (the mean of a circle's
// visible half). Detections are matched to the tracks' predicted centres (nearest pairs first,
// within `gate`) in a frame integrated from the robot's motion between scans; a track's velocity is
// the least-squares slope of its last `history` centres. A track counts as moving when it has been
// seen `min_age` scans in a row, its speed is in [min_speed, max_speed] and (with free_lag > 0 and
// evidence_scans > 0) one of its last `evidence_scans` detections had points in formerly free
// space: the visible part of a static box or post changes as the robot moves and its centre
// seems to move, but nothing of it ever stands where the scan saw through. Allocation-free after
// construction; at
// most kMaxTracks tracks. Defaults chosen on the dynamic validation worlds (docs/SCENARIOS.md).
//
// Rotating segments (a revolving door; line_max_extent > 0): a segment of at least
// `line_min_points` points, `line_min_extent` to `line_max_extent` long, whose points lie within
// `line_fit_rms` (root mean square) of their fitted line is a line detection. Line tracks follow
// the line's angle (mod pi) with a constant-rate Kalman filter, matched nearest angle first within
// kLineGate of the prediction and near the track's line; the pivot is the point nearest all the
// track's lines so far (least squares, older lines fading), defined once they span enough angle;
// the half length is the farthest a point has been seen from the pivot along the line. A wall
// seen from a moving robot keeps its angle in the odometry frame, so only a turning line gets a
// rate. A line track counts as rotating once, in 3 detections in a row, it had a pivot,
// a rate of at least `line_min_rate` and a half length within line_max_extent, and (as for
// movers) it had free-space evidence within `evidence_scans` scans; it is still reported while
// it coasts (up to 1.5 s without a detection: a door seen edge on).
#include <array>
#include <string>
#include <vector>

#include "sacnav/core/config.hpp"
#include "sacnav/geom/vec2.hpp"
#include "sacnav/sim/scenario.hpp"

namespace sacnav {

struct MoverTrackerConfig {
  double join_distance{0.12};   ///< m, neighbouring points of one segment
  double max_extent{0.7};       ///< m, widest segment that can be a mover (end to end)
  int min_points{2};            ///< hits a detection needs
  double foreground_gap{0.1};   ///< m, the neighbouring beams must read this much farther
  double gate{0.3};             ///< m, detection to predicted track centre
  double position_noise{0.03};  ///< m, standard deviation of a detection's centre (Kalman R)
  double accel_noise{1.0};      ///< m/s^2, standard deviation of a mover's acceleration (Kalman Q)
  int min_age{2};               ///< consecutive scans before a track can count as moving
  double min_speed{0.12};       ///< m/s, slower tracks are taken as static
  double max_speed{1.5};        ///< m/s, faster fits are association errors (track restarts)
  int max_missed{2};            ///< scans a track survives without a detection
  int free_lag{2};              ///< scans back for the free-space test (0: off)
  int evidence_scans{10};       ///< a track counts as moving this long after free-space evidence
  double free_gap{0.05};        ///< m, a point this much short of then-free space is moving
  double free_range{2.5};       ///< m, farthest point the free-space test judges (beams spread)
  double line_min_extent{0.3};  ///< m, shortest segment that can be a rotating line
  double line_max_extent{2.0};  ///< m, longest (0: rotating lines off)
  int line_min_points{6};       ///< hits a line detection needs
  double line_fit_rms{0.02};    ///< m, root mean square distance of the points to their line
  double line_min_rate{0.1};    ///< rad/s, slower line tracks are taken as static

  void visit(FieldVisitor& v) {
    v.field("join_distance", join_distance, "m");
    v.field("max_extent", max_extent, "m");
    v.field("min_points", min_points, "count");
    v.field("foreground_gap", foreground_gap, "m");
    v.field("gate", gate, "m");
    v.field("position_noise", position_noise, "m");
    v.field("accel_noise", accel_noise, "m/s^2");
    v.field("min_age", min_age, "scans");
    v.field("min_speed", min_speed, "m/s");
    v.field("max_speed", max_speed, "m/s");
    v.field("max_missed", max_missed, "scans");
    v.field("free_lag", free_lag, "scans (0 = off)");
    v.field("evidence_scans", evidence_scans, "scans (0 = no evidence needed)");
    v.field("free_gap", free_gap, "m");
    v.field("free_range", free_range, "m");
    v.field("line_min_extent", line_min_extent, "m");
    v.field("line_max_extent", line_max_extent, "m (0 = rotating lines off)");
    v.field("line_min_points", line_min_points, "count");
    v.field("line_fit_rms", line_fit_rms, "m");
    v.field("line_min_rate", line_min_rate, "rad/s");
  }
};
/// Throws InputError naming `source` and the key (`<prefix><key>`) for out-of-range values.
void validate_mover_tracker_config(const MoverTrackerConfig& config, const std::string& source,
                                   const std::string& prefix);

/// A moving obstacle in the robot frame of the last scan: centre (m), velocity (m/s), radius (m).
struct MovingTrack {
  double x{0.0}, y{0.0};
  double vx{0.0}, vy{0.0};
  double radius{0.0};
};

/// A rotating segment in the robot frame of the last scan: pivot (m), the segment's angle (rad,
/// mod pi) and rate (rad/s), and how far it reaches from the pivot each way (m).
struct RotatingTrack {
  double x{0.0}, y{0.0};
  double angle{0.0}, rate{0.0};
  double half_length{0.0};
};

class MoverTracker {
 public:
  static constexpr int kMaxTracks = 48;
  static constexpr int kMaxLag = 16;

  /// `lidar`: the sensor whose readings update() gets; `dt`: seconds between scans.
  MoverTracker(const LidarConfig& lidar, double dt, MoverTrackerConfig config);
  /// Forgets every track (a new episode).
  void reset();
  /// One scan. `motion`: the robot's pose now in the frame of the previous scan (from odometry or
  /// the executed command); ignored on the first scan after reset(). `ranges` has the lidar's
  /// beam count (NaN or >= range_max: no hit). The moving tracks are then in moving().
  /// `elapsed`: seconds since the previous scan (0: the construction's dt).
  void update(const double* ranges, int count, const Pose2& motion, double elapsed = 0.0);
  /// Tracks that count as moving, robot frame of the last scan.
  const std::vector<MovingTrack>& moving() const { return moving_; }
  /// Every live track (moving or not), for tests and diagnostics.
  int track_count() const { return tracks_used_; }
  /// Line tracks that count as rotating, robot frame of the last scan.
  const std::vector<RotatingTrack>& rotating() const { return rotating_; }
  /// Every live line track (rotating or not), for tests and diagnostics.
  int line_track_count() const { return lines_used_; }
  static constexpr int kMaxLines = 16;

 private:
  struct Detection {
    double x, y, radius;  ///< odometry frame
    bool moved;           ///< has points where the older scan saw through
  };
  /// A constant-velocity Kalman filter per track; x and y share one covariance (same noise).
  struct Track {
    double x{0.0}, y{0.0};                ///< centre, odometry frame
    double p00{0.0}, p01{0.0}, p11{0.0};  ///< covariance of (position, velocity) per axis
    int age{0}, missed{0};
    int evidence{0};  ///< scans left since a detection with points in formerly free space
    double vx{0.0}, vy{0.0}, radius{0.0};
  };
  struct LineDetection {
    double cx, cy;       ///< centroid, odometry frame
    double angle;        ///< direction, odometry frame, [0, pi)
    double first, last;  ///< the points' extreme positions along the direction from the centroid
    bool moved;
  };
  /// The angle and its rate: a constant-rate Kalman filter; the pivot: the point nearest all
  /// lines so far, from the sums a = sum (I - u u^T) and b = sum (I - u u^T) c (older fading).
  struct LineTrack {
    double angle{0.0}, rate{0.0};         ///< odometry frame, angle unwrapped
    double p00{0.0}, p01{0.0}, p11{0.0};  ///< covariance of (angle, rate)
    double a00{0.0}, a01{0.0}, a11{0.0}, b0{0.0}, b1{0.0};
    double cx{0.0}, cy{0.0};  ///< the last detection's centroid
    double px{0.0}, py{0.0};  ///< pivot (valid: pivot_ok)
    double half{0.0};
    bool pivot_ok{false};
    int missed{0}, evidence{0};
    int confirmed{0};  ///< detections in a row with a pivot, a rate and a door's half length
  };
  void start(Track& t, const Detection& d) const;
  void add_line_detection(int first, int len, bool moved);
  void update_lines(double dt);
  void start_line(LineTrack& t, const LineDetection& d) const;
  void correct_line(LineTrack& t, const LineDetection& d, double measured) const;
  void predict(Track& t, double dt) const;
  void correct(Track& t, const Detection& d) const;
  void detect(const double* ranges);
  /// Marks the hit points that lie in space the scan of free_lag scans ago saw through.
  void mark_moved();
  void add_detection(int first, int len, bool moved);

  MoverTrackerConfig config_;
  double dt_;
  double range_cutoff_;
  bool wraps_{false};  ///< the last beam neighbours the first (a full circle)
  std::vector<double> cos_, sin_;
  std::vector<double> px_, py_;  ///< robot-frame hit points of the scan (NaN: no hit)
  std::vector<char> moved_;      ///< per beam: its point lies where the older scan saw through
  std::vector<double> past_;     ///< the last free_lag scans of ranges, ring buffer
  std::array<Pose2, kMaxLag> past_pose_{};  ///< their poses, odometry frame
  int past_head_{0}, past_size_{0};
  double angle_min_{0.0}, spacing_{0.0};
  std::vector<Detection> detections_;
  std::vector<char> claimed_;  ///< per detection: matched to a track
  std::array<Track, kMaxTracks> tracks_{};
  int tracks_used_{0};
  Pose2 pose_{};  ///< the robot in the odometry frame (integrated motions)
  bool first_{true};
  std::vector<MovingTrack> moving_;
  std::vector<LineDetection> line_detections_;
  std::vector<char> line_claimed_;
  std::array<LineTrack, kMaxLines> lines_{};
  int lines_used_{0};
  std::vector<RotatingTrack> rotating_;
};

}  // namespace sacnav
