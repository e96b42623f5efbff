#include "sacnav/ros_bridge/scan_converter.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <limits>
#include <vector>

#include "sacnav/core/error.hpp"
#include "sacnav/core/rng.hpp"
#include "sacnav/ros_bridge/node_config.hpp"
#include "sacnav/sim/sim.hpp"

namespace sacnav {
namespace {

constexpr double kDeg = kPi / 180.0;
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// A 360-beam scan (1 degree apart, first beam at -180 degrees) filled with `fill`.
struct DenseScan {
  explicit DenseScan(float fill = 2.0f, int beams = 360, double first_deg = -180.0,
                     double increment_deg = 1.0)
      : ranges(static_cast<std::size_t>(beams), fill) {
    view.angle_min = first_deg * kDeg;
    view.angle_increment = increment_deg * kDeg;
    view.range_min = 0.12;
    view.range_max = 3.5;
  }
  // Beam index whose laser-frame angle is `deg`.
  std::size_t at(double deg) const {
    return static_cast<std::size_t>(
        std::lround((deg * kDeg - view.angle_min) / view.angle_increment));
  }
  const LaserScanView& get() {
    view.ranges = ranges.data();
    view.count = ranges.size();
    return view;
  }
  std::vector<float> ranges;
  LaserScanView view;
};

// The paper's sensor: 10 sectors centred at -90, -70, ..., +90 degrees, cap 3.5 m.
ScanConverter paper_converter(double half_width_deg = 0.0) {
  return ScanConverter(SectorLayout::from_lidar(LidarConfig{}, half_width_deg));
}

TEST(SectorLayout, PaperSensorTilesTheFieldOfView) {
  const SectorLayout layout = SectorLayout::from_lidar(LidarConfig{});
  EXPECT_EQ(layout.sectors, 10);
  EXPECT_NEAR(layout.first_angle, -90.0 * kDeg, 1e-12);
  EXPECT_NEAR(layout.spacing, 20.0 * kDeg, 1e-12);
  EXPECT_NEAR(layout.half_width, 10.0 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(layout.range_cap, 3.5);
  EXPECT_NEAR(SectorLayout::from_lidar(LidarConfig{}, 3.0).half_width, 3.0 * kDeg, 1e-12);
  // Wider than half the spacing would overlap: clipped.
  EXPECT_NEAR(SectorLayout::from_lidar(LidarConfig{}, 30.0).half_width, 10.0 * kDeg, 1e-12);
}

TEST(SectorLayout, RejectsUnusableLidar) {
  LidarConfig lidar;
  lidar.beams = 0;
  EXPECT_THROW(SectorLayout::from_lidar(lidar), InputError);
  lidar = LidarConfig{};
  lidar.angle_max_deg = -100.0;
  EXPECT_THROW(SectorLayout::from_lidar(lidar), InputError);
  lidar = LidarConfig{};
  lidar.range_max = 0.0;
  EXPECT_THROW(SectorLayout::from_lidar(lidar), InputError);
  lidar = LidarConfig{};
  lidar.angle_min_deg = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(SectorLayout::from_lidar(lidar), InputError);
}

TEST(ScanConverter, MinimumPerSectorByBeamAngle) {
  DenseScan scan(3.0f);
  scan.ranges[scan.at(30.0)] = 1.0f;   // sector 6 (centre +30)
  scan.ranges[scan.at(33.0)] = 0.8f;   // sector 6 as well: the minimum wins
  scan.ranges[scan.at(-88.0)] = 0.5f;  // sector 0 (centre -90)
  scan.ranges[scan.at(179.0)] = 0.1f;  // behind the robot: in no sector
  std::vector<double> sectors(10, -1.0);
  ASSERT_EQ(paper_converter().convert(scan.get(), 0.0, sectors.data()), ScanCheck::kOk);
  for (int k = 0; k < 10; ++k) {
    const double expected = k == 6 ? 0.8 : k == 0 ? 0.5 : 3.0;
    EXPECT_NEAR(sectors[k], expected, 1e-6) << "sector " << k;
  }
}

TEST(ScanConverter, SectorBoundariesFollowTheHalfWidth) {
  DenseScan scan(3.0f);
  scan.ranges[scan.at(35.0)] = 1.0f;  // 5 degrees from sector 6's centre
  std::vector<double> sectors(10);
  ASSERT_EQ(paper_converter().convert(scan.get(), 0.0, sectors.data()), ScanCheck::kOk);
  EXPECT_NEAR(sectors[6], 1.0, 1e-6);
  ASSERT_EQ(paper_converter(2.0).convert(scan.get(), 0.0, sectors.data()), ScanCheck::kOk);
  EXPECT_NEAR(sectors[6], 3.0, 1e-6);  // outside a 2-degree half width
}

TEST(ScanConverter, NearestCoversTheFieldOfViewWhateverTheSectorWidth) {
  DenseScan scan(3.0f);
  scan.ranges[scan.at(0.0)] = -kInf;   // straight ahead, between the centres at -10 and +10
  scan.ranges[scan.at(120.0)] = 0.3f;  // outside the front 180 degrees (+-90 plus half a spacing)
  std::vector<double> sectors(10);
  double nearest = -1.0;
  // One beam per sector (as in training): the obstacle ahead is in no sector, but in `nearest`.
  ASSERT_EQ(paper_converter(0.5).convert(scan.get(), 0.0, sectors.data(), &nearest),
            ScanCheck::kOk);
  for (double r : sectors) EXPECT_NEAR(r, 3.0, 1e-6);
  EXPECT_NEAR(nearest, 0.12, 1e-6);  // -Inf: closer than range_min
  // Default sectors tile the field of view: the same reading lands in a sector too.
  ASSERT_EQ(paper_converter().convert(scan.get(), 0.0, sectors.data(), &nearest), ScanCheck::kOk);
  EXPECT_NEAR(nearest, 0.12, 1e-6);
  EXPECT_NEAR(*std::min_element(sectors.begin(), sectors.end()), 0.12, 1e-6);
  // Nothing in the field of view: the cap.
  DenseScan clear(kInf);
  clear.ranges[clear.at(120.0)] = 0.3f;
  ASSERT_EQ(paper_converter(0.5).convert(clear.get(), 0.0, sectors.data(), &nearest),
            ScanCheck::kOk);
  EXPECT_NEAR(nearest, 3.5, 1e-6);
}

TEST(ScanConverter, MountingYawRotatesBeamsIntoTheRobotFrame) {
  // Laser turned +90 degrees on the robot: its -60 degree beam looks along robot +30 degrees.
  DenseScan scan(3.0f);
  scan.ranges[scan.at(-60.0)] = 1.0f;
  std::vector<double> sectors(10);
  ASSERT_EQ(paper_converter().convert(scan.get(), 90.0 * kDeg, sectors.data()), ScanCheck::kOk);
  EXPECT_NEAR(sectors[6], 1.0, 1e-6);
  // Upside-down yaw of 180 degrees: the laser's 0 degree beam looks backwards (no sector), its
  // +/-180 degree beam looks forward (sector at 0 does not exist for 10 beams; use +/-10).
  DenseScan behind(3.0f);
  behind.ranges[behind.at(0.0)] = 1.0f;
  behind.ranges[behind.at(-170.0)] = 0.7f;  // robot angle +10 -> sector 5 (centre +10)
  ASSERT_EQ(paper_converter().convert(behind.get(), kPi, sectors.data()), ScanCheck::kOk);
  for (int k = 0; k < 10; ++k) EXPECT_NEAR(sectors[k], k == 5 ? 0.7 : 3.0, 1e-6) << k;
}

TEST(ScanConverter, InfinitiesAndOutOfRangeReadingsPerRep117) {
  DenseScan scan(3.0f);
  for (int d = -100; d <= -81; ++d) scan.ranges[scan.at(d)] = kInf;  // sector 0: no return
  for (int d = -80; d <= -60; ++d) scan.ranges[scan.at(d)] = 9.0f;   // sector 1: > range_max
  scan.ranges[scan.at(-50.0)] = -kInf;                               // sector 2: too close
  scan.ranges[scan.at(-30.0)] = 0.05f;                               // sector 3: < range_min
  scan.ranges[scan.at(-10.0)] = 0.0f;                                // sector 4: < range_min
  std::vector<double> sectors(10);
  ASSERT_EQ(paper_converter().convert(scan.get(), 0.0, sectors.data()), ScanCheck::kOk);
  EXPECT_DOUBLE_EQ(sectors[0], 3.5);
  EXPECT_DOUBLE_EQ(sectors[1], 3.5);
  EXPECT_NEAR(sectors[2], 0.12, 1e-9);
  EXPECT_NEAR(sectors[3], 0.12, 1e-9);
  EXPECT_NEAR(sectors[4], 0.12, 1e-9);
  EXPECT_NEAR(sectors[5], 3.0, 1e-6);
}

TEST(ScanConverter, ReadingsAreCappedAtTheTrainingRange) {
  // A long-range laser (30 m) in front of a policy trained with a 3.5 m cap.
  DenseScan scan(20.0f);
  scan.view.range_max = 30.0;
  std::vector<double> sectors(10);
  ASSERT_EQ(paper_converter().convert(scan.get(), 0.0, sectors.data()), ScanCheck::kOk);
  for (double s : sectors) EXPECT_DOUBLE_EQ(s, 3.5);
}

TEST(ScanConverter, NaNBeamsAreSkippedAndEmptySectorsAreTheCap) {
  DenseScan scan(kNaN);
  scan.ranges[scan.at(30.0)] = 1.5f;  // sector 6 has one real beam among NaNs
  std::vector<double> sectors(10);
  ASSERT_EQ(paper_converter().convert(scan.get(), 0.0, sectors.data()), ScanCheck::kOk);
  for (int k = 0; k < 10; ++k) EXPECT_NEAR(sectors[k], k == 6 ? 1.5 : 3.5, 1e-6) << k;
}

TEST(ScanConverter, AllNaNScanIsRejectedNotFreeSpace) {
  DenseScan scan(kNaN);
  std::vector<double> sectors(10);
  EXPECT_EQ(paper_converter().convert(scan.get(), 0.0, sectors.data()), ScanCheck::kNoUsableBeams);
  // Usable beams only behind the robot (outside every sector) count as none.
  DenseScan behind(kNaN);
  behind.ranges[behind.at(180.0 - 1.0)] = 1.0f;
  EXPECT_EQ(paper_converter().convert(behind.get(), 0.0, sectors.data()),
            ScanCheck::kNoUsableBeams);
}

TEST(ScanConverter, AnyBeamCountAndDirection) {
  // 720 beams (half a degree), 7 beams clockwise, and a single beam.
  DenseScan fine(3.0f, 720, -180.0, 0.5);
  fine.ranges[fine.at(-70.0)] = 0.9f;
  std::vector<double> sectors(10);
  ASSERT_EQ(paper_converter().convert(fine.get(), 0.0, sectors.data()), ScanCheck::kOk);
  EXPECT_NEAR(sectors[1], 0.9, 1e-6);

  DenseScan clockwise(3.0f, 7, 90.0, -30.0);  // +90, +60, ..., -90
  clockwise.ranges[0] = 0.4f;                 // +90 -> sector 9
  clockwise.ranges[6] = 0.6f;                 // -90 -> sector 0
  ASSERT_EQ(paper_converter().convert(clockwise.get(), 0.0, sectors.data()), ScanCheck::kOk);
  EXPECT_NEAR(sectors[9], 0.4, 1e-6);
  EXPECT_NEAR(sectors[0], 0.6, 1e-6);
  EXPECT_NEAR(sectors[6], 3.0, 1e-6);  // the +30 beam
  EXPECT_NEAR(sectors[3], 3.0, 1e-6);  // the -30 beam

  DenseScan single(1.0f, 1, 10.0, 0.0);  // one beam, zero increment allowed
  ASSERT_EQ(paper_converter().convert(single.get(), 0.0, sectors.data()), ScanCheck::kOk);
  EXPECT_NEAR(sectors[5], 1.0, 1e-6);
}

TEST(ScanConverter, AnglesBeyondPiWrap) {
  // A scanner reporting 0..2pi: its beam at 330 degrees is robot -30 degrees (sector 3).
  DenseScan scan(3.0f, 360, 0.0, 1.0);
  scan.ranges[scan.at(330.0)] = 0.7f;
  std::vector<double> sectors(10);
  ASSERT_EQ(paper_converter().convert(scan.get(), 0.0, sectors.data()), ScanCheck::kOk);
  EXPECT_NEAR(sectors[3], 0.7, 1e-6);
}

TEST(ScanConverter, FullCircleTrainingSensorWrapsAroundBehind) {
  LidarConfig lidar;
  lidar.beams = 4;
  lidar.angle_min_deg = -180.0;
  lidar.angle_max_deg = 90.0;  // centres -180, -90, 0, 90
  const ScanConverter converter(SectorLayout::from_lidar(lidar));
  DenseScan scan(3.0f);
  scan.ranges[scan.at(179.0)] = 0.5f;  // +179 is 1 degree from -180
  std::vector<double> sectors(4);
  ASSERT_EQ(converter.convert(scan.get(), 0.0, sectors.data()), ScanCheck::kOk);
  EXPECT_NEAR(sectors[0], 0.5, 1e-6);
  EXPECT_NEAR(sectors[1], 3.0, 1e-6);
}

// The simulator's dense scan, published per REP 117 from a laser mounted at any yaw and converted
// back, gives the training sensor's readings: exactly with narrow sectors, never more with wide.
TEST(ScanConverter, DenseSimulatedScanReducesToTheTrainingBeams) {
  const Scenario scene =
      load_scenario(std::string(SACNAV_SOURCE_DIR) + "/scenarios/paper/lab.yaml");
  Rng rng(1);
  const double time = 10.0;  // the lab's temporary obstacles are present
  for (const Pose2 pose : {Pose2{-1.5, -1.2, 0.7}, Pose2{1.8, 0.2, 2.5}, Pose2{-2.5, -1.8, 0.0}}) {
    std::vector<double> training(static_cast<std::size_t>(scene.lidar.beams));
    scan(scene, pose, time, training.data(), rng);
    for (const double mounting_deg : {0.0, 90.0, -135.0}) {
      // The sim node's laser: 360 beams from -180 degrees in the laser frame, mounted at a yaw.
      SimLaserConfig laser_config;
      laser_config.mounting_yaw_deg = mounting_deg;
      laser_config.range_max = scene.lidar.range_max;
      Scenario dense = scene;
      dense.lidar = robot_frame_lidar(laser_config);
      dense.compile();
      std::vector<double> ranges(360);
      scan(dense, pose, time, ranges.data(), rng);
      DenseScan laser(0.0f);  // laser frame: -180 degrees first, 1 degree apart
      laser.view.range_min = laser_config.range_min;
      laser.view.range_max = laser_config.range_max;
      ranges_to_rep117(ranges.data(), ranges.size(), laser_config.range_min, laser_config.range_max,
                       laser.ranges.data());
      const ScanConverter narrow(SectorLayout::from_lidar(scene.lidar, 0.25));
      const ScanConverter wide(SectorLayout::from_lidar(scene.lidar));
      std::vector<double> exact(training.size()), minimum(training.size());
      ASSERT_EQ(narrow.convert(laser.get(), mounting_deg * kDeg, exact.data()), ScanCheck::kOk);
      ASSERT_EQ(wide.convert(laser.get(), mounting_deg * kDeg, minimum.data()), ScanCheck::kOk);
      for (std::size_t k = 0; k < training.size(); ++k) {
        EXPECT_NEAR(exact[k], training[k], 1e-5) << "sector " << k << " mount " << mounting_deg;
        EXPECT_LE(minimum[k], training[k] + 1e-5) << "sector " << k << " mount " << mounting_deg;
      }
    }
  }
}

TEST(Rep117, SimulatedRangesBecomeInfinities) {
  const std::vector<double> ranges{0.05, 0.12, 1.0, 3.4999, 3.5};
  std::vector<float> out(ranges.size());
  ranges_to_rep117(ranges.data(), ranges.size(), 0.12, 3.5, out.data());
  EXPECT_EQ(out[0], -kInf);  // closer than range_min
  EXPECT_FLOAT_EQ(out[1], 0.12f);
  EXPECT_FLOAT_EQ(out[2], 1.0f);
  EXPECT_FLOAT_EQ(out[3], 3.4999f);
  EXPECT_EQ(out[4], kInf);  // no return within range_max
}

TEST(SimLaser, MountingYawTurnsBeamsIntoTheRobotFrame) {
  SimLaserConfig laser;
  laser.mounting_yaw_deg = 90.0;
  const LidarConfig lidar = robot_frame_lidar(laser);
  EXPECT_EQ(lidar.beams, 360);
  EXPECT_DOUBLE_EQ(lidar.angle_min_deg, -90.0);
  EXPECT_DOUBLE_EQ(lidar.angle_max_deg, 269.0);
  EXPECT_DOUBLE_EQ(lidar.range_max, laser.range_max);
}

TEST(ScanConverter, RejectsBadMetadata) {
  std::vector<double> sectors(10);
  const ScanConverter converter = paper_converter();
  DenseScan empty(1.0f, 0);
  EXPECT_EQ(converter.convert(empty.get(), 0.0, sectors.data()), ScanCheck::kEmpty);
  DenseScan zero_increment(1.0f, 360, -180.0, 0.0);
  EXPECT_EQ(converter.convert(zero_increment.get(), 0.0, sectors.data()), ScanCheck::kBadAngles);
  DenseScan nan_angle(1.0f);
  nan_angle.view.angle_min = std::nan("");
  EXPECT_EQ(converter.convert(nan_angle.get(), 0.0, sectors.data()), ScanCheck::kBadAngles);
  DenseScan ok(1.0f);
  EXPECT_EQ(converter.convert(ok.get(), std::nan(""), sectors.data()), ScanCheck::kBadAngles);
  DenseScan inverted(1.0f);
  inverted.view.range_max = 0.1;
  EXPECT_EQ(converter.convert(inverted.get(), 0.0, sectors.data()), ScanCheck::kBadRangeLimits);
  DenseScan infinite_max(1.0f);
  infinite_max.view.range_max = std::numeric_limits<double>::infinity();
  EXPECT_EQ(converter.convert(infinite_max.get(), 0.0, sectors.data()), ScanCheck::kBadRangeLimits);
  EXPECT_STREQ(scan_check_name(ScanCheck::kBadRangeLimits), "bad scan range limits");
}

}  // namespace
}  // namespace sacnav
