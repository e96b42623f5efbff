#include "sacnav/planners/mover_tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "sacnav/core/error.hpp"
#include "sacnav/core/rng.hpp"
#include "sacnav/planners/safety_shield.hpp"
#include "sacnav/sim/sim.hpp"

namespace sacnav {
namespace {

/// An 8 x 8 m scene with the generalist's sensor (108 beams all around, 3.5 m).
std::shared_ptr<const Scenario> scene(const std::string& obstacles) {
  return std::make_shared<const Scenario>(parse_scenario(
      "name: t\narena: {width: 8.0, height: 8.0}\nstart: {x: 0.0, y: 0.0, yaw: 0.0}\n"
      "goal: {x: 3.0, y: 3.0}\n"
      "lidar: {beams: 108, angle_min_deg: -180.0, angle_max_deg: 176.6666667, range_max: 3.5}\n"
      "obstacles: " +
          obstacles + "\n",
      "mover_tracker_test"));
}

/// Scans of `s` from the poses of an arc (omega, v) from `start`, one per 0.1 s, fed to the tracker
/// with the exact motion between them. Returns take(tracker) after each scan.
template <typename Take>
auto drive_taking(const Scenario& s, MoverTracker& tracker, Pose2 start, double omega, double v,
                  int scans, Take take) {
  std::vector<std::decay_t<decltype(take(tracker))>> out;
  std::vector<double> ranges(static_cast<std::size_t>(s.lidar.beams));
  Rng rng(1);
  Pose2 pose = start;
  const double dt = 0.1;
  const Pose2 motion = integrate_arc(Pose2{}, v, omega, dt);  // in the frame of the last scan
  for (int k = 0; k < scans; ++k) {
    scan(s, pose, k * dt, ranges.data(), rng);
    tracker.update(ranges.data(), s.lidar.beams, motion);
    out.push_back(take(tracker));
    pose = integrate_arc(pose, v, omega, dt);
  }
  return out;
}

/// The moving tracks after each scan of drive_taking().
std::vector<std::vector<MovingTrack>> drive(const Scenario& s, MoverTracker& tracker, Pose2 start,
                                            double omega, double v, int scans) {
  return drive_taking(s, tracker, start, omega, v, scans,
                      [](const MoverTracker& t) { return t.moving(); });
}

/// The rotating tracks after each scan of drive_taking().
std::vector<std::vector<RotatingTrack>> drive_lines(const Scenario& s, MoverTracker& tracker,
                                                    Pose2 start, double omega, double v,
                                                    int scans) {
  return drive_taking(s, tracker, start, omega, v, scans,
                      [](const MoverTracker& t) { return t.rotating(); });
}

/// Mean of the moving tracks' values from scan `from` on, and the fraction of scans with one.
struct Seen {
  double x{0}, y{0}, vx{0}, vy{0}, radius{0}, fraction{0};
};
Seen seen(const std::vector<std::vector<MovingTrack>>& tracks, std::size_t from) {
  Seen s;
  int n = 0;
  for (std::size_t k = from; k < tracks.size(); ++k) {
    if (tracks[k].size() != 1) continue;
    const MovingTrack& m = tracks[k][0];
    s.vx += m.vx;
    s.vy += m.vy;
    s.radius += m.radius;
    ++n;
  }
  if (n > 0) {
    s.vx /= n;
    s.vy /= n;
    s.radius /= n;
  }
  s.fraction = static_cast<double>(n) / static_cast<double>(tracks.size() - from);
  return s;
}

TEST(MoverTracker, TracksACrossingCircleFromAStandingRobot) {
  const auto s = scene(
      "[{circle: {x: 1.5, y: 1.0, radius: 0.15}, motion: {type: linear, velocity: [0.0, -0.4]}}]");
  MoverTracker tracker(s->lidar, 0.1, MoverTrackerConfig{});
  const auto tracks = drive(*s, tracker, {0.0, 0.0, 0.0}, 0.0, 0.0, 15);
  // Not before min_age scans.
  EXPECT_TRUE(tracks[0].empty());
  EXPECT_TRUE(tracks[1].empty());
  // Then nearly always, with the velocity right on average (a few beams per scan: each centre
  // is off by up to a few centimetres, so single velocities are off by up to ~0.2 m/s).
  const Seen m = seen(tracks, 3);
  EXPECT_GE(m.fraction, 0.7);
  EXPECT_NEAR(m.vx, 0.0, 0.1);
  EXPECT_NEAR(m.vy, -0.4, 0.1);
  EXPECT_NEAR(m.radius, 0.15, 0.06);
  ASSERT_EQ(tracks.back().size(), 1u);
  EXPECT_NEAR(tracks.back()[0].x, 1.5, 0.08);
  EXPECT_NEAR(tracks.back()[0].y, 1.0 - 0.4 * 1.4, 0.08);
}

TEST(MoverTracker, GivesTracksInTheRobotFrameOfAMovingRobot) {
  // The robot turns while driving; the mover's velocity in its frame turns the other way.
  const auto s = scene(
      "[{circle: {x: 2.0, y: -1.0, radius: 0.15}, motion: {type: linear, velocity: [-0.3, 0.0]}}]");
  MoverTracker tracker(s->lidar, 0.1, MoverTrackerConfig{});
  const int scans = 12;
  const auto tracks = drive(*s, tracker, {0.0, 0.0, 0.3}, 0.5, 0.2, scans);
  ASSERT_EQ(tracks.back().size(), 1u);
  // The robot's pose at the last scan (exact arc) and the mover's there.
  const double t = (scans - 1) * 0.1, yaw = 0.3 + 0.5 * t;
  const double rx = 0.2 / 0.5 * (std::sin(yaw) - std::sin(0.3));
  const double ry = 0.2 / 0.5 * (std::cos(0.3) - std::cos(yaw));
  const double dx = 2.0 - 0.3 * t - rx, dy = -1.0 - ry;
  const MovingTrack& m = tracks.back()[0];
  EXPECT_NEAR(m.x, std::cos(yaw) * dx + std::sin(yaw) * dy, 0.08);
  EXPECT_NEAR(m.y, -std::sin(yaw) * dx + std::cos(yaw) * dy, 0.08);
  // Velocity in the frame of the last scan, averaged over the last scans (the frame turns
  // 0.05 rad per scan: compare with the middle one's).
  const Seen v = seen(tracks, scans - 5);
  const double mid = yaw - 0.5 * 0.2;
  EXPECT_NEAR(v.vx, std::cos(mid) * -0.3, 0.1);
  EXPECT_NEAR(v.vy, -std::sin(mid) * -0.3, 0.1);
}

TEST(MoverTracker, WallsAndCornersFromAMovingRobotAreNotMovers) {
  // A wall the robot drives along (its points slide with the beams), box corners coming into
  // view and going out of it: none of it moves.
  const auto s = scene(
      "[{box: {x: 1.5, y: 1.0, width: 4.0, height: 0.1, yaw: 0.0}},"
      " {box: {x: 3.0, y: -1.2, width: 0.6, height: 0.6, yaw: 0.4}},"
      " {box: {x: 0.5, y: -0.9, width: 0.5, height: 0.5, yaw: 0.0}},"
      " {polygon: {points: [[-2.0, 2.0], [-1.0, 1.5], [-0.5, 2.5]]}}]");
  for (double omega : {0.0, 0.4, -0.6}) {
    MoverTracker tracker(s->lidar, 0.1, MoverTrackerConfig{});
    int moving = 0;
    for (const auto& step : drive(*s, tracker, {-1.0, 0.0, 0.0}, omega, 0.34, 40)) {
      moving += static_cast<int>(step.size());
    }
    // Straight and turning right: nothing. Turning left, the 0.5 m box's visible faces change
    // while its nearest points stand in space a scan two back saw free past its corner: up to
    // 16 of 40 scans report it moving (a known false positive, docs/SCENARIOS.md).
    EXPECT_EQ(moving, 0) << "omega " << omega;
  }
}

TEST(MoverTracker, StaticPostsFromAMovingRobotAreTrackedButSlow) {
  // Small posts give a few beams each: their centres jitter by centimetres, so an occasional
  // track passes min_speed (docs/SCENARIOS.md); on average they stand still.
  const auto s = scene(
      "[{circle: {x: 1.0, y: 0.6, radius: 0.1}}, {circle: {x: 2.0, y: -0.5, radius: 0.15}},"
      " {circle: {x: 0.5, y: -0.45, radius: 0.075}}]");
  MoverTracker tracker(s->lidar, 0.1, MoverTrackerConfig{});
  const auto tracks = drive(*s, tracker, {-1.0, 0.0, 0.0}, 0.0, 0.34, 40);
  EXPECT_EQ(tracker.track_count(), 3);
  int reports = 0;
  double vx = 0.0;
  for (const auto& step : tracks) {
    for (const MovingTrack& m : step) {
      ++reports;
      vx += m.vx;
    }
  }
  // Never as fast as the robot (a static post seen without ego-motion would move at -0.34).
  EXPECT_LT(reports, 3 * 40 / 2);
  if (reports > 0) EXPECT_LT(std::abs(vx / reports), 0.15);
}

TEST(MoverTracker, FindsAMoverTouchingAWallByTheFreeSpaceTest) {
  // A circle sliding along a wall 2 cm from it at 0.4 m/s: one segment with the wall in every
  // scan. (At 0.3 m/s its leading edge moves 6 cm in the two scans of free_lag and the wall
  // behind is too close for free_gap: missed, a known limit.)
  const auto s = scene(
      "[{box: {x: 0.0, y: 1.1, width: 6.0, height: 0.2, yaw: 0.0}},"
      " {circle: {x: 1.5, y: 0.83, radius: 0.15}, motion: {type: linear, velocity: [-0.4, 0.0],"
      " region: {x_min: -3.0, y_min: 0.6, x_max: 3.0, y_max: 0.99}}}]");
  MoverTrackerConfig with;
  MoverTrackerConfig without;
  without.free_lag = 0;
  MoverTracker a(s->lidar, 0.1, with), b(s->lidar, 0.1, without);
  const auto found = drive(*s, a, {0.0, 0.0, 0.0}, 0.0, 0.0, 10);
  const auto missed = drive(*s, b, {0.0, 0.0, 0.0}, 0.0, 0.0, 10);
  ASSERT_EQ(found.back().size(), 1u);
  EXPECT_LT(found.back()[0].vx, -0.15);        // the centre of the points in formerly free space
  EXPECT_NEAR(found.back()[0].y, 0.83, 0.12);  // lags behind the circle's: slower, lower
  EXPECT_TRUE(missed.back().empty());
}

TEST(MoverTracker, ResetForgetsTheTracks) {
  const auto s = scene(
      "[{circle: {x: 1.5, y: 1.0, radius: 0.15}, motion: {type: linear, velocity: [0.0, -0.4]}}]");
  MoverTracker tracker(s->lidar, 0.1, MoverTrackerConfig{});
  drive(*s, tracker, {0.0, 0.0, 0.0}, 0.0, 0.0, 6);
  ASSERT_FALSE(tracker.moving().empty());
  tracker.reset();
  EXPECT_TRUE(tracker.moving().empty());
  EXPECT_EQ(tracker.track_count(), 0);
}

TEST(MoverTracker, TracksARevolvingDoorsPivotRateAndLength) {
  // A 1.0 x 0.08 m door turning about its centre (1.2, 0.5) at 0.7 rad/s, seen by a robot standing
  // and by one driving past; and turning the other way. From its first second on (its pivot
  // needs the lines of a few tenths of a radian) it is reported in most scans: not while it is
  // seen edge on (too few points for a line).
  for (double rate : {0.7, -0.7}) {
    for (double v : {0.0, 0.2}) {
      const auto s = scene(
          "[{box: {x: 1.2, y: 0.5, width: 1.0, height: 0.08, yaw: 1.6}, motion: "
          "{type: rotate, yaw_rate: " +
          std::to_string(rate) + "}}]");
      MoverTracker tracker(s->lidar, 0.1, MoverTrackerConfig{});
      const auto tracks = drive_lines(*s, tracker, {0.0, 0.0, 0.0}, 0.0, v, 30);
      int seen = 0;
      for (int k = 10; k < 30; ++k) {
        if (tracks[k].size() != 1) continue;
        ++seen;
        // Robot frame: the robot drives along x from the origin at v.
        const RotatingTrack& r = tracks[k][0];
        const double robot_x = v * 0.1 * k;
        EXPECT_NEAR(r.x + robot_x, 1.2, 0.08) << "scan " << k;
        EXPECT_NEAR(r.y, 0.5, 0.08) << "scan " << k;
        EXPECT_NEAR(r.rate, rate, 0.2) << "scan " << k;
        EXPECT_NEAR(r.half_length, 0.5, 0.1) << "scan " << k;
        // The door's angle at the scan (mod pi).
        const double door = 1.6 + rate * 0.1 * k;
        const double e = std::remainder(r.angle - door, kPi);
        EXPECT_LT(std::abs(e), 0.25) << "scan " << k;  // coasting edge on: up to 0.2
      }
      EXPECT_GE(seen, 17) << "rate " << rate << " v " << v;
    }
  }
}

TEST(MoverTracker, StaticWallsAndBoxesAreNotRotating) {
  // Long straight faces seen while driving and turning: their angle stays put in the odometry
  // frame, so no line track gets a rate (the scene of WallsAndCorners... plus a 1 m slab).
  const auto s = scene(
      "[{box: {x: 1.5, y: 1.0, width: 4.0, height: 0.1, yaw: 0.0}},"
      " {box: {x: 3.0, y: -1.2, width: 0.6, height: 0.6, yaw: 0.4}},"
      " {box: {x: 1.0, y: -1.0, width: 1.0, height: 0.08, yaw: 0.7}},"
      " {box: {x: 0.5, y: -0.9, width: 0.5, height: 0.5, yaw: 0.0}}]");
  for (double omega : {0.0, 0.4, -0.6, 2.0}) {
    MoverTracker tracker(s->lidar, 0.1, MoverTrackerConfig{});
    int rotating = 0;
    for (const auto& step : drive_lines(*s, tracker, {-1.0, 0.0, 0.0}, omega, 0.34, 40)) {
      rotating += static_cast<int>(step.size());
    }
    EXPECT_EQ(rotating, 0) << "omega " << omega;
    EXPECT_GT(tracker.line_track_count(), 0) << "omega " << omega;
  }
  // Circles crossing in front of a wall and sliding along it (segments of wall and mover that
  // change shape from scan to scan, with free-space evidence): not rotating either.
  const auto movers = scene(
      "[{box: {x: 0.0, y: 1.1, width: 6.0, height: 0.2, yaw: 0.0}},"
      " {circle: {x: 1.5, y: 0.83, radius: 0.15}, motion: {type: linear, velocity: [-0.4, 0.0],"
      " region: {x_min: -3.0, y_min: 0.6, x_max: 3.0, y_max: 0.99}}},"
      " {circle: {x: -1.0, y: -0.5, radius: 0.2}, motion: {type: linear, velocity: [0.1, 0.45]}}]");
  for (double v : {0.0, 0.3}) {
    MoverTracker tracker(movers->lidar, 0.1, MoverTrackerConfig{});
    int rotating = 0;
    for (const auto& step : drive_lines(*movers, tracker, {-2.0, 0.0, 0.0}, 0.0, v, 40)) {
      rotating += static_cast<int>(step.size());
    }
    EXPECT_EQ(rotating, 0) << "v " << v;
  }
  // Off: no line tracks at all.
  MoverTrackerConfig off;
  off.line_max_extent = 0.0;
  const auto door = scene(
      "[{box: {x: 1.2, y: 0.5, width: 1.0, height: 0.08, yaw: 0.3}, motion: {type: rotate, "
      "yaw_rate: 0.7}}]");
  MoverTracker tracker(door->lidar, 0.1, off);
  drive_lines(*door, tracker, {0.0, 0.0, 0.0}, 0.0, 0.0, 20);
  EXPECT_EQ(tracker.line_track_count(), 0);
  EXPECT_TRUE(tracker.rotating().empty());
}

TEST(MoverTracker, ConfigErrorsNameTheKey) {
  auto message = [](auto change) {
    SafetyShieldConfig c;
    change(c);
    try {
      validate_safety_shield_config(c, "deploy.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message([](SafetyShieldConfig& c) {
              c.tracker.accel_noise = 0.0;
            }).find("deploy.yaml: shield.tracker.accel_noise"),
            std::string::npos);
  EXPECT_NE(message([](SafetyShieldConfig& c) {
              c.tracker.max_speed = c.tracker.min_speed;
            }).find("shield.tracker.max_speed"),
            std::string::npos);
  EXPECT_NE(message([](SafetyShieldConfig& c) {
              c.tracker.join_distance = std::nan("");
            }).find("shield.tracker.join_distance"),
            std::string::npos);
  EXPECT_NE(
      message([](SafetyShieldConfig& c) { c.mover_horizon = -1.0; }).find("shield.mover_horizon"),
      std::string::npos);
  EXPECT_NE(message([](SafetyShieldConfig& c) {
              c.tracker.free_lag = 17;
            }).find("shield.tracker.free_lag"),
            std::string::npos);
  EXPECT_NE(message([](SafetyShieldConfig& c) {
              c.tracker.line_max_extent = 0.1;
            }).find("shield.tracker.line_max_extent"),
            std::string::npos);
  EXPECT_NE(message([](SafetyShieldConfig& c) {
              c.tracker.line_min_rate = 0.0;
            }).find("shield.tracker.line_min_rate"),
            std::string::npos);
  EXPECT_EQ(message([](SafetyShieldConfig&) {}), "accepted");
}

}  // namespace
}  // namespace sacnav

namespace sacnav {
namespace {

TEST(SafetyShield, ScanMotionFromOdometryMatchesTheSentCommandsAndSkipsRepeatedScans) {
  // The ROS node tells the shield the odometry motion between scans and when a scan repeats;
  // with exact odometry that must give the tracks of the default (the sent command over dt), and
  // a repeated scan marked not fresh must change nothing.
  const auto s = scene(
      "[{circle: {x: 1.5, y: 1.0, radius: 0.15}, motion: {type: linear, velocity: [0.0, -0.4]}}]");
  SafetyShieldConfig c;
  c.enabled = true;
  c.mover_horizon = 1.5;
  SafetyShield a(s->robot, s->lidar, 0.1, c), b(s->robot, s->lidar, 0.1, c);
  Observation obs;
  obs.ranges.resize(static_cast<std::size_t>(s->lidar.beams));
  obs.goal_distance = 3.0;
  Rng rng(1);
  Pose2 pose{0.0, 0.0, 0.0};
  Action sent{};
  for (int k = 0; k < 10; ++k) {
    scan(*s, pose, k * 0.1, obs.ranges.data(), rng);
    const Action command{0.0, 0.2};  // slow enough that the shield never needs to change it
    const Action sa = a.filter(obs, command);
    b.set_scan_motion(true, {sent.v * 0.1, 0.0, 0.0}, 0.1);
    const Action sb = b.filter(obs, command);
    b.set_scan_motion(false);  // the same scan again, as between two laser messages
    const Action sb2 = b.filter(obs, command);
    EXPECT_EQ(sa.v, sb.v);
    EXPECT_EQ(sb.v, sb2.v);
    sent = sa;
    pose.x += sent.v * 0.1;
  }
  ASSERT_EQ(a.movers().size(), 1u);
  ASSERT_EQ(b.movers().size(), 1u);
  EXPECT_NEAR(a.movers()[0].x, b.movers()[0].x, 1e-9);
  EXPECT_NEAR(a.movers()[0].vy, b.movers()[0].vy, 1e-9);
}

}  // namespace
}  // namespace sacnav
