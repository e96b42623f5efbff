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

/// One obstacle as written in the scenario file. Boxes are stored as their corner polygon too.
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

  bool active_at(double time) const { return appear_at <= time && time < vanish_at; }
  bool temporary() const {
    return appear_at > 0.0 || vanish_at != std::numeric_limits<double>::infinity();
  }
};

/// Flattened geometry for fast sensing and collision, built from the obstacles by compile().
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
    static constexpr double kPadding = 1e-6;  ///< metres
    int cells_x{0}, cells_y{0};               ///< 0: no grid
    double origin_x{0}, origin_y{0};          ///< metres, corner of cell (0, 0)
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

/// True if a robot disc at `p` overlaps any obstacle active at `time` or leaves the arena.
bool disc_in_collision(const Scenario& scenario, Vec2 p, double radius, double time);
/// Smallest distance from p to any active obstacle surface or wall (negative inside is clipped
/// to 0), metres.
double clearance(const Scenario& scenario, Vec2 p, double time);

}  // namespace sacnav
