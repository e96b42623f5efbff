#pragma once
// Procedural worlds: deterministic, solvable scenarios drawn from a family (cellular, clutter,
// traps, rooms, mixed) and a seed. A generated world is an ordinary Scenario; every one has an
// exact collision-free path for the robot's radius (checked with ShortestPathGraph).
// See docs/SCENARIOS.md ("Generated worlds") for the families, parameters and the seed rules.
#include <cstdint>
#include <string>
#include <vector>

#include "sacnav/core/config.hpp"
#include "sacnav/sim/scenario.hpp"

namespace sacnav {

/// BARN-style cellular-automaton grid (Perille et al. 2020) between a free lead-in on the left
/// (start) and a free lead-out on the right (goal). The arena is columns * cell_size + 2 * margin
/// wide and rows * cell_size high; the side walls of the grid are the arena walls.
struct CellularConfig {
  double cell_size{0.15};  ///< metres per grid cell (BARN: 0.15)
  int columns{60};         ///< cells along the start-goal direction (x)
  int rows{30};            ///< cells across (y) (BARN: 30)
  double fill_min{0.15};   ///< initial fill probability, drawn per world in [fill_min, fill_max]
  double fill_max{0.30};   ///< (BARN: 0.15-0.30)
  int smooth_min{2};       ///< smoothing passes, drawn per world in [smooth_min, smooth_max]
  int smooth_max{4};       ///< (BARN: 2-4)
  double margin{1.25};     ///< metres of free floor before and after the grid
  std::string shape{"circle"};  ///< occupied cell drawn as "circle" (radius cell/2) or "box"

  void visit(FieldVisitor& v) {
    v.field("cell_size", cell_size, "m");
    v.field("columns", columns, "cells");
    v.field("rows", rows, "cells");
    v.field("fill_min", fill_min, "probability");
    v.field("fill_max", fill_max, "probability");
    v.field("smooth_min", smooth_min, "passes");
    v.field("smooth_max", smooth_max, "passes");
    v.field("margin", margin, "m");
    v.choice("shape", shape, {"circle", "box"});
  }
};

/// Random circles, rotated boxes, convex and non-convex simple polygons, placed uniformly until
/// the summed obstacle area reaches density * arena area (overlaps allowed).
struct ClutterConfig {
  double width{8.0};            ///< metres, arena
  double height{5.0};           ///< metres, arena
  double density{0.10};         ///< summed obstacle area / arena area, in (0, 0.6]
  double size_min{0.10};        ///< metres, smallest obstacle size (circle radius, box half side)
  double size_max{0.35};        ///< metres, largest obstacle size
  double circle_weight{0.4};    ///< relative frequency of circles
  double box_weight{0.3};       ///< relative frequency of rotated boxes
  double convex_weight{0.15};   ///< relative frequency of convex polygons (3-6 vertices)
  double concave_weight{0.15};  ///< relative frequency of non-convex polygons (star-shaped)

  void visit(FieldVisitor& v) {
    v.field("width", width, "m");
    v.field("height", height, "m");
    v.field("density", density, "area fraction");
    v.field("size_min", size_min, "m");
    v.field("size_max", size_max, "m");
    v.field("circle_weight", circle_weight, "weight");
    v.field("box_weight", box_weight, "weight");
    v.field("convex_weight", convex_weight, "weight");
    v.field("concave_weight", concave_weight, "weight");
  }
};

/// U, L and dead-end shapes made of thin boxes between start and goal, plus light clutter.
struct TrapsConfig {
  double width{8.0};   ///< metres, arena
  double height{5.0};  ///< metres, arena
  int count_min{1};    ///< traps per world, drawn in [count_min, count_max]
  int count_max{3};
  double size_min{0.8};          ///< metres, trap arm length
  double size_max{1.8};          ///< metres
  double wall_thickness{0.10};   ///< metres
  double opening_min{0.5};       ///< metres, inner width of a U or dead end
  double opening_max{1.2};       ///< metres
  double clutter_density{0.03};  ///< extra random clutter, area fraction (0 = none)

  void visit(FieldVisitor& v) {
    v.field("width", width, "m");
    v.field("height", height, "m");
    v.field("count_min", count_min, "traps");
    v.field("count_max", count_max, "traps");
    v.field("size_min", size_min, "m");
    v.field("size_max", size_max, "m");
    v.field("wall_thickness", wall_thickness, "m");
    v.field("opening_min", opening_min, "m");
    v.field("opening_max", opening_max, "m");
    v.field("clutter_density", clutter_density, "area fraction");
  }
};

/// An indoor floor: a grid of rooms separated by thin walls with doors (a random spanning tree of
/// doors keeps every room reachable, extra doors are added with extra_door_probability); start
/// and goal lie in different rooms; light furniture clutter.
struct RoomsConfig {
  double width{8.0};   ///< metres, arena
  double height{6.0};  ///< metres, arena
  int columns_min{2};  ///< rooms across x, drawn in [columns_min, columns_max]
  int columns_max{3};
  int rows_min{1};  ///< rooms across y, drawn in [rows_min, rows_max]
  int rows_max{2};
  double wall_thickness{0.10};         ///< metres
  double door_min{0.55};               ///< metres, door width
  double door_max{0.90};               ///< metres
  double extra_door_probability{0.3};  ///< probability of a door in a wall off the spanning tree
  double clutter_density{0.03};        ///< furniture, area fraction (0 = none)

  void visit(FieldVisitor& v) {
    v.field("width", width, "m");
    v.field("height", height, "m");
    v.field("columns_min", columns_min, "rooms");
    v.field("columns_max", columns_max, "rooms");
    v.field("rows_min", rows_min, "rooms");
    v.field("rows_max", rows_max, "rooms");
    v.field("wall_thickness", wall_thickness, "m");
    v.field("door_min", door_min, "m");
    v.field("door_max", door_max, "m");
    v.field("extra_door_probability", extra_door_probability, "probability");
    v.field("clutter_density", clutter_density, "area fraction");
  }
};

/// Moving obstacles added to a world (`sacnav scenario generate --moving K`), after the static
/// world is drawn and found solvable: each gets a random motion (linear with bounce, waypoints,
/// random walk, or a revolving door) inside a rectangular region that keeps off the free zones
/// around start and goal, so they are free at t = 0 and never swept. Drawn from a stream of their
/// own: the static part of the world is the one the same seed gives without movers.
struct MovingConfig {
  int count{0};                     ///< moving obstacles per world (0 = a static world)
  double speed_min{0.1};            ///< m/s
  double speed_max{0.5};            ///< m/s
  double radius_min{0.10};          ///< metres, moving circles
  double radius_max{0.25};          ///< metres
  double region_min{1.0};           ///< metres, side of a motion's region, drawn per obstacle
  double region_max{3.0};           ///< metres
  double door_min{0.6};             ///< metres, revolving door length
  double door_max{1.2};             ///< metres
  double yaw_rate_min{0.3};         ///< rad/s, revolving door (either sense)
  double yaw_rate_max{1.0};         ///< rad/s
  double linear_weight{0.3};        ///< relative frequency of linear bouncing motion
  double waypoints_weight{0.3};     ///< relative frequency of waypoint paths
  double random_walk_weight{0.25};  ///< relative frequency of random walks
  double rotate_weight{0.15};       ///< relative frequency of revolving doors

  void visit(FieldVisitor& v) {
    v.field("count", count, "obstacles");
    v.field("speed_min", speed_min, "m/s");
    v.field("speed_max", speed_max, "m/s");
    v.field("radius_min", radius_min, "m");
    v.field("radius_max", radius_max, "m");
    v.field("region_min", region_min, "m");
    v.field("region_max", region_max, "m");
    v.field("door_min", door_min, "m");
    v.field("door_max", door_max, "m");
    v.field("yaw_rate_min", yaw_rate_min, "rad/s");
    v.field("yaw_rate_max", yaw_rate_max, "rad/s");
    v.field("linear_weight", linear_weight, "weight");
    v.field("waypoints_weight", waypoints_weight, "weight");
    v.field("random_walk_weight", random_walk_weight, "weight");
    v.field("rotate_weight", rotate_weight, "weight");
  }
};

/// Everything that defines a family of worlds; with a seed it defines one world.
struct GeneratorConfig {
  std::string family{"cellular"};  ///< cellular, clutter, traps, rooms or mixed
  int max_tries{200};              ///< draws per seed before giving up (InputError)
  double free_radius{0.5};         ///< metres around start and goal kept free of obstacles
  double time_factor{3.0};         ///< max_steps covers time_factor * shortest path / v_max
  int min_steps{500};              ///< steps, lower bound of max_steps
  RobotConfig robot;               ///< written into every world (default radius 0.105 m)
  LidarConfig lidar;               ///< written into every world (evaluators may override it)
  SimConfig sim;                   ///< written into every world
  CellularConfig cellular;
  ClutterConfig clutter;
  TrapsConfig traps;
  RoomsConfig rooms;
  MovingConfig moving;

  void visit(FieldVisitor& v) {
    v.choice("family", family, {"cellular", "clutter", "traps", "rooms", "mixed"});
    v.field("max_tries", max_tries, "tries");
    v.field("free_radius", free_radius, "m");
    v.field("time_factor", time_factor, "x shortest path time");
    v.field("min_steps", min_steps, "steps");
    v.section("robot", robot);
    v.section("lidar", lidar);
    v.section("sim", sim);
    v.section("cellular", cellular);
    v.section("clutter", clutter);
    v.section("traps", traps);
    v.section("rooms", rooms);
    v.section("moving", moving);
  }
};

/// The families generate_world knows, in the order mixed draws from (mixed itself excluded).
const std::vector<std::string>& world_families();

/// Checks every parameter; throws InputError naming `source`, the key and the value.
void validate_generator_config(const GeneratorConfig& config, const std::string& source);

/// Overrides one parameter from "key=value" (key as in the YAML, dotted for sections, e.g.
/// "clutter.density=0.2"); throws InputError naming the key and the value when either is bad.
void set_generator_parameter(GeneratorConfig& config, const std::string& assignment);

/// The world for (config, seed), deterministic: the same config and seed give the same world on
/// every machine. Named "<family>-<seed, 6 digits>"; validated, compiled, and solvable for
/// config.robot.radius. Throws InputError for a bad config or when max_tries draws gave no
/// solvable world.
Scenario generate_world(const GeneratorConfig& config, std::uint64_t seed);

struct WorldStats;
/// As above, and fills `stats` (world_stats of the result) without a second shortest-path search.
Scenario generate_world(const GeneratorConfig& config, std::uint64_t seed, WorldStats& stats);

/// The family a world of `config.family` draws for `seed` (itself unless family is "mixed").
std::string drawn_family(const GeneratorConfig& config, std::uint64_t seed);

struct WorldStats {
  bool solvable{false};       ///< an exact path for the robot radius exists
  double shortest_path{0.0};  ///< metres, exact (tangent visibility graph), +inf if none
  double straight_line{0.0};  ///< metres, start to goal
  double ratio{0.0};          ///< shortest_path / straight_line (>= 1)
  double narrowest{0.0};      ///< metres, narrowest free chord across the shortest path
  double density{0.0};        ///< occupied fraction of the arena (5 cm sample grid)
  int obstacles{0};           ///< count
};

/// Statistics of a scenario (obstacles active at time 0). `narrowest` is the smallest width,
/// over points every 5 cm along the shortest path, of the free chord through the point
/// perpendicular to the path (both perpendicular rays, capped at 10 m each): the width of the
/// tightest passage the path goes through. The clearance of the robot centre itself is not used:
/// a shortest path touches the inflated obstacles, so it equals the robot radius on every bend.
WorldStats world_stats(const Scenario& scenario);

}  // namespace sacnav
