// libFuzzer harness: the ROS scan converter with arbitrary LaserScan metadata and ranges, for a
// training sensor also drawn from the input. An accepted scan gives every sector in [0, cap].
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "sacnav/core/error.hpp"
#include "sacnav/ros_bridge/scan_converter.hpp"

namespace {
template <class T>
T take(const std::uint8_t*& data, std::size_t& size) {
  T value{};
  if (size >= sizeof(T)) {
    std::memcpy(&value, data, sizeof(T));
    data += sizeof(T);
    size -= sizeof(T);
  }
  return value;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sacnav::LidarConfig lidar;
  lidar.beams = 1 + take<std::uint8_t>(data, size) % 64;
  lidar.angle_min_deg = take<float>(data, size);
  lidar.angle_max_deg = take<float>(data, size);
  lidar.range_max = take<float>(data, size);
  const double half_width_deg = take<float>(data, size);
  sacnav::LaserScanView scan;
  scan.angle_min = take<double>(data, size);
  scan.angle_increment = take<double>(data, size);
  scan.range_min = take<double>(data, size);
  scan.range_max = take<double>(data, size);
  const double mounting_yaw = take<double>(data, size);
  std::vector<float> ranges(size / sizeof(float));
  if (!ranges.empty()) std::memcpy(ranges.data(), data, ranges.size() * sizeof(float));
  scan.ranges = ranges.data();
  scan.count = ranges.size();
  sacnav::SectorLayout layout;
  try {
    layout = sacnav::SectorLayout::from_lidar(lidar, half_width_deg);
  } catch (const sacnav::InputError&) {
    return 0;
  }
  const sacnav::ScanConverter converter(layout);
  std::vector<double> sectors(static_cast<std::size_t>(layout.sectors), -1.0);
  double nearest = -1.0;
  const sacnav::ScanCheck check = converter.convert(scan, mounting_yaw, sectors.data(), &nearest);
  if (check == sacnav::ScanCheck::kOk) {
    for (double s : sectors) {
      if (!(s >= 0.0 && s <= layout.range_cap)) std::abort();
    }
    if (!(nearest >= 0.0 && nearest <= layout.range_cap)) std::abort();
  }
  std::vector<float> rep117(ranges.size());
  std::vector<double> simulated(ranges.begin(), ranges.end());
  for (double& r : simulated) r = std::isfinite(r) ? std::fabs(r) : 0.0;
  if (std::isfinite(scan.range_min) && std::isfinite(scan.range_max)) {
    sacnav::ranges_to_rep117(simulated.data(), simulated.size(), scan.range_min, scan.range_max,
                             rep117.data());
  }
  return 0;
}
