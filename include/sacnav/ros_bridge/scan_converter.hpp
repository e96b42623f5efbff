#pragma once
// Converts a dense laser scan (sensor_msgs/LaserScan fields, REP 117) into the sector readings a
// policy was trained on. ROS-free: the node passes the message's fields through LaserScanView.
#include <cstddef>
#include <vector>

#include "sacnav/sim/scenario.hpp"

namespace sacnav {

/// The fields of a sensor_msgs/LaserScan the conversion needs. `ranges` is not owned.
struct LaserScanView {
  double angle_min{0.0};        ///< radians, angle of the first beam in the laser frame
  double angle_increment{0.0};  ///< radians between beams (negative for clockwise scanners)
  double range_min{0.0};        ///< metres
  double range_max{0.0};        ///< metres
  const float* ranges{nullptr};
  std::size_t count{0};
};

/// Why a scan was rejected (kOk: converted).
enum class ScanCheck { kOk, kEmpty, kBadAngles, kBadRangeLimits, kNoUsableBeams };
const char* scan_check_name(ScanCheck check);

/// Sector layout: sector k is centred on training beam k, angle
/// a_k = angle_min + k * (angle_max - angle_min) / (beams - 1) in the robot frame, and takes every
/// laser beam whose robot-frame angle lies within half_width of a_k.
struct SectorLayout {
  int sectors{10};
  double first_angle{0.0};  ///< radians, a_0
  double spacing{0.0};      ///< radians between sector centres (0 for one sector)
  double half_width{0.0};   ///< radians
  double range_cap{3.5};    ///< metres, the training sensor's range_max

  /// The layout of a training sensor; `half_width_deg` <= 0 means half the spacing (sectors tile
  /// the field of view without gaps). Throws InputError for an unusable lidar description.
  static SectorLayout from_lidar(const LidarConfig& lidar, double half_width_deg = 0.0);
};

/// Scan to sectors, per REP 117:
///  - beam i has robot-frame angle mounting_yaw + angle_min + i * angle_increment;
///  - +Inf and readings above range_max become the range cap (nothing seen);
///  - -Inf and readings below range_min mean an obstacle closer than range_min: the reading
///    becomes range_min (the largest distance the obstacle can be at);
///  - NaN beams are skipped;
///  - each sector takes the minimum of its beams; a sector without usable beams is the cap;
///  - results are clipped to [0, cap].
/// Never allocates; works for any beam count.
class ScanConverter {
 public:
  explicit ScanConverter(SectorLayout layout);

  /// Writes layout().sectors readings to `sectors` and returns kOk. A scan with bad metadata, or
  /// without a single non-NaN beam inside a sector, is rejected (the reason is returned and the
  /// contents of `sectors` are then unspecified): an all-NaN scan must not look like free space.
  /// `nearest`, if given, receives the smallest reading (same mapping) over every non-NaN beam in
  /// the field of view the sectors would tile at their widest (within half a spacing of a sector
  /// centre), whatever half_width is: with narrow sectors (one beam each, to match training) an
  /// obstacle between two sector centres is not in `sectors` but is in `nearest`.
  ScanCheck convert(const LaserScanView& scan, double mounting_yaw, double* sectors,
                    double* nearest = nullptr) const;

  const SectorLayout& layout() const { return layout_; }
  /// Robot-frame centre angle of sector k, radians.
  double sector_angle(int k) const { return layout_.first_angle + k * layout_.spacing; }

 private:
  // Nearest sector centre k of a robot-frame angle and the angular distance to it; -1 outside
  // the widest field of view.
  int nearest_sector(double robot_angle, double& distance) const;
  SectorLayout layout_;
};

/// The other direction, for the simulator node: simulated ranges (metres, clipped to
/// [0, range_max]) as LaserScan.ranges per REP 117 — a reading at range_max (no return) becomes
/// +Inf, one below range_min becomes -Inf. Writes `count` floats, never allocates.
void ranges_to_rep117(const double* ranges, std::size_t count, double range_min, double range_max,
                      float* out);

}  // namespace sacnav
