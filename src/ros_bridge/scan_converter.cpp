#include "sacnav/ros_bridge/scan_converter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "sacnav/core/error.hpp"
#include "sacnav/geom/vec2.hpp"

namespace sacnav {

const char* scan_check_name(ScanCheck check) {
  switch (check) {
    case ScanCheck::kOk:
      return "ok";
    case ScanCheck::kEmpty:
      return "empty scan";
    case ScanCheck::kBadAngles:
      return "bad scan angles";
    case ScanCheck::kBadRangeLimits:
      return "bad scan range limits";
    case ScanCheck::kNoUsableBeams:
      return "no usable beam";
  }
  return "unknown";
}

SectorLayout SectorLayout::from_lidar(const LidarConfig& lidar, double half_width_deg) {
  const auto bad = [](const std::string& what) { throw InputError("sector layout: " + what); };
  if (lidar.beams < 1) bad("lidar.beams must be >= 1, got " + std::to_string(lidar.beams));
  if (!std::isfinite(lidar.angle_min_deg) || !std::isfinite(lidar.angle_max_deg) ||
      lidar.angle_max_deg < lidar.angle_min_deg ||
      lidar.angle_max_deg - lidar.angle_min_deg > 360.0) {
    bad("lidar angles must be finite with angle_min_deg <= angle_max_deg <= angle_min_deg + 360, "
        "got " +
        std::to_string(lidar.angle_min_deg) + ", " + std::to_string(lidar.angle_max_deg));
  }
  if (!(lidar.range_max > 0.0) || !std::isfinite(lidar.range_max)) {
    bad("lidar.range_max must be positive and finite, got " + std::to_string(lidar.range_max));
  }
  if (lidar.beams > 1 && !(lidar.angle_max_deg > lidar.angle_min_deg)) {
    bad("lidar.angle_max_deg must be > angle_min_deg with " + std::to_string(lidar.beams) +
        " beams, got " + std::to_string(lidar.angle_min_deg) + " to " +
        std::to_string(lidar.angle_max_deg));
  }
  if (!std::isfinite(half_width_deg)) bad("sector half width must be finite");
  constexpr double kDeg = kPi / 180.0;
  SectorLayout layout;
  layout.sectors = lidar.beams;
  layout.first_angle = lidar.angle_min_deg * kDeg;
  layout.spacing = lidar.beams > 1
                       ? (lidar.angle_max_deg - lidar.angle_min_deg) * kDeg / (lidar.beams - 1)
                       : 0.0;
  // Sectors never overlap: a beam belongs to the nearest sector centre only.
  const double widest = lidar.beams > 1 ? 0.5 * layout.spacing : kPi;
  layout.half_width = half_width_deg > 0.0 ? std::min(half_width_deg * kDeg, widest) : widest;
  layout.range_cap = lidar.range_max;
  if (!(layout.half_width > 0.0)) {  // beams so dense that the spacing underflows
    bad("the beams' spacing " + std::to_string(layout.spacing) + " rad is too small");
  }
  return layout;
}

ScanConverter::ScanConverter(SectorLayout layout) : layout_(layout) {
  SACNAV_DEMAND(layout_.sectors >= 1);
  SACNAV_DEMAND(layout_.half_width > 0.0 && layout_.range_cap > 0.0);
}

namespace {
constexpr double kAngleSlack = 1e-9;  // radians
}  // namespace

int ScanConverter::nearest_sector(double robot_angle, double& distance) const {
  const double widest = layout_.sectors > 1 ? 0.5 * layout_.spacing : kPi;
  // Offset from the first sector centre, in [-widest, 2 pi - widest).
  double offset = wrap_angle(robot_angle - layout_.first_angle);
  if (offset < -widest) offset += 2.0 * kPi;
  const long k = layout_.spacing > 0.0 ? std::lround(offset / layout_.spacing) : 0;
  if (k < 0 || k >= layout_.sectors) return -1;
  distance = std::abs(offset - static_cast<double>(k) * layout_.spacing);
  // A beam exactly on the boundary of two sectors (0 degrees for the paper's sensor) belongs to
  // the one lround picked; without the slack, rounding could leave it in neither.
  if (distance > widest + kAngleSlack) return -1;
  return static_cast<int>(k);
}

ScanCheck ScanConverter::convert(const LaserScanView& scan, double mounting_yaw, double* sectors,
                                 double* nearest) const {
  // Reject unusable metadata before touching the output.
  if (scan.count == 0 || scan.ranges == nullptr) return ScanCheck::kEmpty;
  if (!std::isfinite(scan.angle_min) || !std::isfinite(scan.angle_increment) ||
      !std::isfinite(mounting_yaw) || (scan.count > 1 && scan.angle_increment == 0.0)) {
    return ScanCheck::kBadAngles;
  }
  if (!std::isfinite(scan.range_min) || !std::isfinite(scan.range_max) || scan.range_min < 0.0 ||
      scan.range_max <= scan.range_min) {
    return ScanCheck::kBadRangeLimits;
  }

  const double cap = layout_.range_cap;
  std::fill(sectors, sectors + layout_.sectors, cap);
  const double too_close = std::min(scan.range_min, cap);
  const double start = mounting_yaw + scan.angle_min;
  std::size_t usable = 0;
  double field_min = cap;
  for (std::size_t i = 0; i < scan.count; ++i) {
    const double r = scan.ranges[i];
    if (std::isnan(r)) continue;
    double distance = 0.0;
    const int k = nearest_sector(start + static_cast<double>(i) * scan.angle_increment, distance);
    if (k < 0) continue;
    // Map the reading to a distance per REP 117, then keep the sector minimum.
    double reading;
    if (r > scan.range_max) {
      reading = cap;  // +Inf included: no return within range
    } else if (r < scan.range_min) {
      reading = too_close;  // -Inf included: something closer than the sensor can measure
    } else {
      reading = std::clamp(r, 0.0, cap);
    }
    field_min = std::min(field_min, reading);
    if (distance > layout_.half_width + kAngleSlack) continue;
    ++usable;
    sectors[k] = std::min(sectors[k], reading);
  }
  if (nearest != nullptr) *nearest = field_min;
  return usable > 0 ? ScanCheck::kOk : ScanCheck::kNoUsableBeams;
}

void ranges_to_rep117(const double* ranges, std::size_t count, double range_min, double range_max,
                      float* out) {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < count; ++i) {
    const double r = ranges[i];
    out[i] = r >= range_max ? kInf : r < range_min ? -kInf : static_cast<float>(r);
  }
}

}  // namespace sacnav
