#pragma once
// The constant description of a world: arena, obstacles, robot, sensor, start and goal.
// A Scenario is loaded and validated once, then shared (const) by any number of SimStates.
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "sacnav/core/config.hpp"
#include "sacnav/geom/shapes.hpp"

namespace sacnav {

/// Differential-drive robot with a circular footprint (defaults close to a TurtleBot3 Burger and
/// the paper's action limits).
struct RobotConfig {
  double radius{0.105};           ///< metres
  double omega_min{-2.0};         ///< rad/s
  double omega_max{2.0};          ///< rad/s
  double v_min{0.0};              ///< m/s
  double v_max{0.34};             ///< m/s
  double max_linear_accel{0.0};   ///< m/s^2, 0 = unlimited
  double max_angular_accel{0.0};  ///< rad/s^2, 0 = unlimited

  void visit(FieldVisitor& v) {
    v.field("radius", radius, "m");
    v.field("omega_min", omega_min, "rad/s");
    v.field("omega_max", omega_max, "rad/s");
    v.field("v_min", v_min, "m/s");
    v.field("v_max", v_max, "m/s");
    v.field("max_linear_accel", max_linear_accel, "m/s^2 (0 = unlimited)");
    v.field("max_angular_accel", max_angular_accel, "rad/s^2 (0 = unlimited)");
  }
};

/// Range sensor at the robot centre: `beams` rays evenly spread from angle_min to angle_max
/// (relative to the heading, both included), readings capped at range_max.
struct LidarConfig {
  int beams{10};                ///< count
  double angle_min_deg{-90.0};  ///< degrees, first beam
  double angle_max_deg{90.0};   ///< degrees, last beam
  double range_max{3.5};        ///< metres
  double noise_stddev{0.0};     ///< metres, Gaussian range noise (0 = exact)

  void visit(FieldVisitor& v) {
    v.field("beams", beams, "count");
    v.field("angle_min_deg", angle_min_deg, "deg");
    v.field("angle_max_deg", angle_max_deg, "deg");
    v.field("range_max", range_max, "m");
    v.field("noise_stddev", noise_stddev, "m");
  }
};

/// Integration settings.
struct SimConfig {
  double dt{0.1};  ///< seconds, control period; (v, omega) held constant over it

  void visit(FieldVisitor& v) { v.field("dt", dt, "s"); }
};

/// How an obstacle moves (docs/SCENARIOS.md, "Moving obstacles"). A moving obstacle's pose is a
/// function of the time since the episode start (and, for random walks, of the episode's random
/// generator). Moving obstacles pass through each other and through static obstacles.
struct Motion {
  enum class Type { kNone, kLinear, kWaypoints, kRandomWalk, kRotate };
  Type type{Type::kNone};
  /// Linear and random walk: the whole shape stays inside [region_min, region_max] (metres),
  /// bouncing off its border; without a region, the arena.
  bool has_region{false};
  Vec2 region_min;
  Vec2 region_max;
  Vec2 velocity;              ///< linear, m/s
  std::vector<Vec2> points;   ///< waypoints, metres, visited after the obstacle's own position
  double speed{0.0};          ///< waypoints, m/s along the path
  bool ping_pong{false};      ///< waypoints: back along the points (true) or straight to the start
  double pause{0.0};          ///< waypoints, seconds of rest at every point (the start included)
  double speed_min{0.0};      ///< random walk, m/s
  double speed_max{0.0};      ///< random walk, m/s
  double turn_rate_min{0.0};  ///< random walk, rad/s
  double turn_rate_max{0.0};  ///< random walk, rad/s
  double change_interval{1.0};  ///< random walk, seconds between draws of speed and turn rate
  double yaw_rate{0.0};         ///< rotate (boxes), rad/s about the box centre
};
const char* motion_type_name(Motion::Type type);

/// One obstacle as written in the scenario file. Boxes are stored as their corner polygon too
/// (for a moving obstacle: the shape at t = 0).
struct Obstacle {
  enum class Kind { kCircle, kBox, kPolygon };
  Kind kind{Kind::kCircle};
  Circle circle;           ///< kCircle
  Vec2 box_center;         ///< kBox
  double box_width{0.0};   ///< kBox, metres along the box's local x
  double box_height{0.0};  ///< kBox, metres
  double box_yaw{0.0};     ///< kBox, radians
  Polygon polygon;         ///< kBox (corners) and kPolygon
  double appear_at{0.0};   ///< seconds of simulated time; present from this time on
  double vanish_at{std::numeric_limits<double>::infinity()};  ///< seconds; gone from this time on

  Motion motion;  ///< Type::kNone: static

  bool active_at(double time) const { return appear_at <= time && time < vanish_at; }
  bool moving() const { return motion.type != Motion::Type::kNone; }
  bool temporary() const {
    return appear_at > 0.0 || vanish_at != std::numeric_limits<double>::infinity();
  }
};

/// A moving obstacle as the simulator uses it, built by compile() (SceneGeometry::movers).
struct MoverGeometry {
  int obstacle{-1};  ///< index into Scenario::obstacles
  Motion::Type type{Motion::Type::kLinear};
  bool box{false};          ///< box, else circle
  double radius{0.0};       ///< circle, metres
  double half_x{0.0};       ///< box, metres, half size along its local x
  double half_y{0.0};       ///< box, metres
  double bound{0.0};        ///< metres: the shape lies within this distance of its centre
  double speed_bound{0.0};  ///< m/s: no point of the shape moves faster
  Pose2 start;              ///< centre and yaw at t = 0
  double start_cos{1.0}, start_sin{0.0};  ///< of start.yaw (boxes that do not rotate keep it)
  Vec2 centre_min, centre_max;            ///< linear, random walk: where the centre may go (metres)
  int path_first{0};  ///< waypoints: the closed path's points in SceneGeometry::path_*
  int path_count{0};
  double period{0.0};               ///< waypoints, seconds for one round (pauses included)
  double appear{0.0}, vanish{0.0};  ///< seconds, as Obstacle::appear_at / vanish_at
};

/// Flattened geometry for fast sensing and collision, built from the obstacles by compile().
/// Moving obstacles are kept out of the static lists and the grid (SceneGeometry::movers).
struct SceneGeometry {
  // Circles, structure of arrays.
  std::vector<double> circle_x, circle_y, circle_r, circle_appear, circle_vanish;
  // Polygon edges (boxes and polygons), structure of arrays; edge k goes from a to b.
  std::vector<double> edge_ax, edge_ay, edge_bx, edge_by, edge_appear, edge_vanish;
  // Polygons for inside tests: edges [first, first + count) and a bounding box.
  struct PolygonRef {
    int first_edge{0};
    int edge_count{0};
    double min_x{0}, min_y{0}, max_x{0}, max_y{0};
    double appear{0}, vanish{0};
    int obstacle{-1};  ///< index into Scenario::obstacles
  };
  std::vector<PolygonRef> polygons;
  std::vector<int> circle_obstacle;  ///< circle k is Scenario::obstacles[circle_obstacle[k]]
  /// Uniform-grid broad phase over the arena (empty for small scenes, which are searched by brute
  /// force). Cell (i, j) covers x in [origin_x + i h, origin_x + (i + 1) h), likewise y; every
  /// shape is listed in each cell its bounding box (padded by kPadding) overlaps, so a query only
  /// visits nearby shapes and gets bit-for-bit the results of the brute-force search.
  struct Grid {
    static constexpr double kPadding = 1e-6;    ///< metres
    int cells_x{0}, cells_y{0};                 ///< 0: no grid
    double origin_x{0}, origin_y{0};            ///< metres, corner of cell (0, 0)
    double cell_size{1}, inverse_cell_size{1};  ///< metres, 1/metres
    // Per cell c (= j * cells_x + i) the items [start[c], start[c + 1]) of each list.
    std::vector<int> circle_start, circle_items;
    std::vector<int> edge_start, edge_items;
    std::vector<int> polygon_start, polygon_items;
    // First cell (i, j) of each circle's and polygon's box: a query visits an item only in the
    // first cell of its box that the query covers (no duplicates, no mutable marks).
    std::vector<int> circle_first_i, circle_first_j, polygon_first_i, polygon_first_j;

    bool empty() const { return cells_x == 0; }
    int cell_i(double x) const { return clamp_index((x - origin_x) * inverse_cell_size, cells_x); }
    int cell_j(double y) const { return clamp_index((y - origin_y) * inverse_cell_size, cells_y); }

   private:
    static int clamp_index(double scaled, int count) {
      if (!(scaled >= 0.0)) return 0;  // also NaN
      if (scaled >= count) return count - 1;
      return static_cast<int>(scaled);
    }
  };
  Grid grid;
  // Beam directions in the robot frame.
  std::vector<double> beam_cos, beam_sin, beam_angle;
  bool has_temporary{false};
  /// Moving obstacles, and the closed paths of waypoint motions: leg k of a path goes from point
  /// k to point k + 1 (the last back to the first), leaving at path_time[k] seconds of the round.
  std::vector<MoverGeometry> movers;
  std::vector<double> path_x, path_y, path_time, path_length;
  bool has_random_walk{false};
};

struct Scenario {
  std::string name;
  std::string source;        ///< file it was read from, for messages
  double arena_width{4.0};   ///< metres, walls on the border, centred at the origin
  double arena_height{4.0};  ///< metres
  Pose2 start;               ///< metres, radians
  Vec2 goal;                 ///< metres
  std::vector<Obstacle> obstacles;
  RobotConfig robot;
  LidarConfig lidar;
  SimConfig sim;
  int max_steps{1000};     ///< episode step limit (paper: 1000); may be overridden per scene
  SceneGeometry geometry;  ///< derived; rebuilt by compile()

  /// Rebuilds `geometry` from obstacles and lidar. Call after any change to them.
  void compile();
  double half_width() const { return 0.5 * arena_width; }
  double half_height() const { return 0.5 * arena_height; }
};

/// Parses a scenario from YAML text; validates it (throws InputError naming source, key, value).
Scenario parse_scenario(const std::string& yaml_text, const std::string& source);
/// Reads and validates a scenario file.
Scenario load_scenario(const std::string& path);
/// Writes a scenario back to YAML (every key, resolved defaults).
std::string scenario_to_yaml(const Scenario& scenario);
/// Checks a scenario that was built in code; throws InputError as parse_scenario does.
void validate_scenario(const Scenario& scenario);

// Queries at one instant. `mover_poses` holds the pose of every moving obstacle
// (geometry.movers order, e.g. SimState::obstacle_poses); nullptr places each at its scripted pose
// at `time` (mover_pose_at), where a random walk stays at its t = 0 pose.

/// True if a robot disc at `p` overlaps any obstacle active at `time` or leaves the arena.
bool disc_in_collision(const Scenario& scenario, Vec2 p, double radius, double time,
                       const Pose2* mover_poses = nullptr);
/// disc_in_collision against the walls and the static obstacles only.
bool disc_in_static_collision(const Scenario& scenario, Vec2 p, double radius, double time);
/// True if the disc overlaps a moving obstacle active at `time` (walls and static ones ignored).
bool disc_hits_moving(const Scenario& scenario, Vec2 p, double radius, double time,
                      const Pose2* mover_poses);
/// Smallest distance from p to any active obstacle surface or wall (negative inside is clipped
/// to 0), metres.
double clearance(const Scenario& scenario, Vec2 p, double time, const Pose2* mover_poses = nullptr);

/// Pose (centre, yaw) of moving obstacle `mover` (geometry.movers index) at `time` seconds for
/// linear, waypoint and rotating motions; a random walk's t = 0 pose (its later poses depend on
/// the episode: SimState).
Pose2 mover_pose_at(const Scenario& scenario, std::size_t mover, double time);
/// Shape of a moving obstacle at `pose`: a circle or the box's corner polygon.
Obstacle mover_shape_at(const Scenario& scenario, std::size_t mover, Pose2 pose);
/// Reflects coordinate x into [lo, hi] as a point moving along x would bounce between the two
/// walls; `reversed` is set when the bounces leave it moving the other way.
double bounce_into(double x, double lo, double hi, bool& reversed);

}  // namespace sacnav
