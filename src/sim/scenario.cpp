#include "sacnav/sim/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "core/yaml_archive.hpp"
#include "sim/movers.hpp"

namespace sacnav {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Input limits (docs/SCENARIOS.md, docs/RELIABILITY.md): the polygon check is quadratic in its
// points; the largest generated world has about 550 obstacles.
constexpr std::size_t kMaxObstacles = 100000;
constexpr std::size_t kMaxPolygonPoints = 10000;
constexpr std::size_t kMaxWaypoints = 1000;
constexpr double kMaxObstacleSpeed = 10.0;  ///< m/s, the fastest any point of an obstacle moves
constexpr double kMaxRobotSpeed = 10.0;     ///< m/s, |v_min| and |v_max|
/// The simulator checks contact every half radius of travel; a step may take at most this many.
constexpr double kMaxSubsteps = 10000.0;

std::string number(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

[[noreturn]] void invalid(const Scenario& s, const std::string& key, const std::string& what,
                          double value) {
  throw InputError(s.source + ": key '" + key + "': " + what + ", got " + number(value));
}

Vec2 read_point(const YAML::Node& node, const std::string& source, const std::string& path) {
  if (!node.IsSequence() || node.size() != 2) {
    throw InputError(source + ": key '" + path + "': expected a point [x, y], got " +
                     detail::describe(node));
  }
  Vec2 p;
  std::vector<double> xy(2);
  for (std::size_t i = 0; i < 2; ++i) {
    const std::string element = path + "[" + std::to_string(i) + "]";
    double value = 0;
    try {
      value = node[i].as<double>();
    } catch (const YAML::Exception&) {
      throw InputError(source + ": key '" + element + "': expected a number, got " +
                       detail::describe(node[i]));
    }
    if (!std::isfinite(value)) {
      throw InputError(source + ": key '" + element + "': expected a finite number, got " +
                       detail::describe(node[i]));
    }
    xy[i] = value;
  }
  p.x = xy[0];
  p.y = xy[1];
  return p;
}

/// Reads `region: {x_min, y_min, x_max, y_max}` of a motion.
void read_region(const YAML::Node& node, const std::string& source, const std::string& path,
                 Motion& m) {
  if (!node.IsMap()) {
    throw InputError(source + ": key '" + path +
                     "': expected a mapping {x_min, y_min, x_max, y_max}, got " +
                     detail::describe(node));
  }
  detail::YamlReader reader(node, source, path);
  for (const char* k : {"x_min", "y_min", "x_max", "y_max"}) {
    if (!node[k]) throw InputError(source + ": key '" + path + "." + k + "': missing");
  }
  reader.field("x_min", m.region_min.x, "m");
  reader.field("y_min", m.region_min.y, "m");
  reader.field("x_max", m.region_max.x, "m");
  reader.field("y_max", m.region_max.y, "m");
  reader.finish();
  m.has_region = true;
}

/// Reads an obstacle's `motion:` mapping (docs/SCENARIOS.md, "Moving obstacles"); the keys of
/// other motion types are unknown keys.
Motion read_motion(const YAML::Node& node, const std::string& source, const std::string& path) {
  if (!node.IsMap()) {
    throw InputError(source + ": key '" + path + "': expected a mapping {type: ...}, got " +
                     detail::describe(node));
  }
  if (!node["type"]) throw InputError(source + ": key '" + path + ".type': missing");
  detail::YamlReader reader(node, source, path);
  std::string type;
  reader.choice("type", type, {"linear", "waypoints", "random_walk", "rotate"});
  auto require = [&](const char* key) {
    if (!node[key]) throw InputError(source + ": key '" + path + "." + key + "': missing");
  };
  Motion m;
  auto read_optional_region = [&] {
    reader.accept_key("region");
    if (node["region"]) read_region(node["region"], source, path + ".region", m);
  };
  if (type == "linear") {
    m.type = Motion::Type::kLinear;
    require("velocity");
    reader.accept_key("velocity");
    m.velocity = read_point(node["velocity"], source, path + ".velocity");
    read_optional_region();
  } else if (type == "waypoints") {
    m.type = Motion::Type::kWaypoints;
    require("points");
    require("speed");
    reader.accept_key("points");
    const YAML::Node points = node["points"];
    if (!points.IsSequence() || points.size() == 0) {
      throw InputError(source + ": key '" + path +
                       ".points': expected a non-empty list of [x, y], got " +
                       detail::describe(points));
    }
    if (points.size() > kMaxWaypoints) {
      throw InputError(source + ": key '" + path + ".points': " + std::to_string(points.size()) +
                       " points, more than the limit of " + std::to_string(kMaxWaypoints));
    }
    for (std::size_t i = 0; i < points.size(); ++i) {
      m.points.push_back(
          read_point(points[i], source, path + ".points[" + std::to_string(i) + "]"));
    }
    reader.field("speed", m.speed, "m/s");
    reader.field("pause", m.pause, "s");
    std::string mode = "loop";
    reader.choice("mode", mode, {"loop", "ping_pong"});
    m.ping_pong = mode == "ping_pong";
  } else if (type == "random_walk") {
    m.type = Motion::Type::kRandomWalk;
    require("speed_max");
    reader.field("speed_min", m.speed_min, "m/s");
    reader.field("speed_max", m.speed_max, "m/s");
    reader.field("turn_rate_min", m.turn_rate_min, "rad/s");
    reader.field("turn_rate_max", m.turn_rate_max, "rad/s");
    reader.field("change_interval", m.change_interval, "s");
    read_optional_region();
  } else {
    m.type = Motion::Type::kRotate;
    require("yaw_rate");
    reader.field("yaw_rate", m.yaw_rate, "rad/s");
  }
  reader.finish();
  return m;
}

Obstacle read_obstacle(const YAML::Node& item, const std::string& source, const std::string& path) {
  // One shape key (circle, box or polygon), optionally followed by `motion`.
  const bool with_motion = item.IsMap() && item.size() == 2 && item["motion"];
  if (!item.IsMap() || !(item.size() == 1 || with_motion)) {
    throw InputError(source + ": key '" + path +
                     "': expected a mapping with one shape key (circle, box or polygon) and "
                     "optionally 'motion', got " +
                     detail::describe(item));
  }
  auto shape_entry = item.begin();
  if (with_motion && shape_entry->first.Scalar() == "motion") ++shape_entry;
  const std::string kind = shape_entry->first.Scalar();
  const YAML::Node body = shape_entry->second;
  const std::string body_path = path + "." + kind;
  Obstacle o;
  detail::YamlReader reader(body, source, body_path);
  if (!body.IsMap()) {
    throw InputError(source + ": key '" + body_path + "': expected a mapping, got " +
                     detail::describe(body));
  }
  auto require = [&](const char* key) {
    if (!body[key]) {
      throw InputError(source + ": key '" + body_path + "." + key + "': missing");
    }
  };
  if (kind == "circle") {
    o.kind = Obstacle::Kind::kCircle;
    require("x");
    require("y");
    require("radius");
    reader.field("x", o.circle.center.x, "m");
    reader.field("y", o.circle.center.y, "m");
    reader.field("radius", o.circle.radius, "m");
  } else if (kind == "box") {
    o.kind = Obstacle::Kind::kBox;
    require("x");
    require("y");
    require("width");
    require("height");
    reader.field("x", o.box_center.x, "m");
    reader.field("y", o.box_center.y, "m");
    reader.field("width", o.box_width, "m");
    reader.field("height", o.box_height, "m");
    reader.field("yaw", o.box_yaw, "rad");
  } else if (kind == "polygon") {
    o.kind = Obstacle::Kind::kPolygon;
    require("points");
    reader.accept_key("points");
    const YAML::Node points = body["points"];
    if (!points.IsSequence()) {
      throw InputError(source + ": key '" + body_path +
                       ".points': expected a list of [x, y], got " + detail::describe(points));
    }
    if (points.size() > kMaxPolygonPoints) {
      throw InputError(source + ": key '" + body_path +
                       ".points': " + std::to_string(points.size()) +
                       " points, more than the limit of " + std::to_string(kMaxPolygonPoints));
    }
    for (std::size_t i = 0; i < points.size(); ++i) {
      o.polygon.points.push_back(
          read_point(points[i], source, body_path + ".points[" + std::to_string(i) + "]"));
    }
  } else {
    throw InputError(source + ": key '" + path + "': unknown obstacle kind '" + kind +
                     "' (expected circle, box or polygon)");
  }
  reader.field("appear_at", o.appear_at, "s");
  if (body["vanish_at"]) reader.field("vanish_at", o.vanish_at, "s");
  reader.accept_key("vanish_at");
  reader.finish();
  if (o.kind == Obstacle::Kind::kBox) {
    o.polygon = box_polygon(o.box_center, o.box_width, o.box_height, o.box_yaw);
  }
  if (with_motion) {
    if (o.kind == Obstacle::Kind::kPolygon) {
      throw InputError(source + ": key '" + path +
                       ".motion': only circles and boxes move (this obstacle is a polygon)");
    }
    o.motion = read_motion(item["motion"], source, path + ".motion");
  }
  return o;
}

void read_pose(const YAML::Node& node, const std::string& source, const char* key, Pose2& pose,
               bool with_yaw) {
  detail::YamlReader reader(node, source, key);
  if (!node.IsMap()) {
    throw InputError(source + ": key '" + std::string(key) + "': expected a mapping {x, y" +
                     (with_yaw ? ", yaw" : "") + "}, got " + detail::describe(node));
  }
  for (const char* k : {"x", "y"}) {
    if (!node[k]) throw InputError(source + ": key '" + std::string(key) + "." + k + "': missing");
  }
  reader.field("x", pose.x, "m");
  reader.field("y", pose.y, "m");
  if (with_yaw) reader.field("yaw", pose.yaw, "rad");
  reader.finish();
}

}  // namespace

namespace {

/// Scenes with fewer shapes (circles + polygon edges) are searched by brute force.
constexpr std::size_t kGridMinItems = 24;

/// Fills g.grid for an arena of half sizes (hw, hh): about one shape per cell, cells between
/// 0.2 m and 2 m, at most 256 x 256 cells. Items are listed per cell in increasing index order.
void build_grid(SceneGeometry& g, double hw, double hh) {
  SceneGeometry::Grid grid;
  const std::size_t items = g.circle_x.size() + g.edge_ax.size();
  if (items < kGridMinItems || !(hw > 0.0) || !(hh > 0.0)) {
    g.grid = grid;
    return;
  }
  const double area = 4.0 * hw * hh;
  double h = std::clamp(std::sqrt(area / static_cast<double>(items)), 0.2, 2.0);
  h = std::max(h, 2.0 * std::max(hw, hh) / 256.0);
  grid.cell_size = h;
  grid.inverse_cell_size = 1.0 / h;
  grid.origin_x = -hw;
  grid.origin_y = -hh;
  grid.cells_x = std::max(1, static_cast<int>(std::ceil(2.0 * hw / h)));
  grid.cells_y = std::max(1, static_cast<int>(std::ceil(2.0 * hh / h)));
  const std::size_t cells = static_cast<std::size_t>(grid.cells_x) * grid.cells_y;
  constexpr double pad = SceneGeometry::Grid::kPadding;

  // Counting sort of (cell, item) pairs into the per-cell lists.
  struct Box {
    double min_x, min_y, max_x, max_y;
  };
  auto fill = [&](const std::vector<Box>& boxes, std::vector<int>& start, std::vector<int>& list,
                  std::vector<int>* first_i, std::vector<int>* first_j) {
    start.assign(cells + 1, 0);
    for (int pass = 0; pass < 2; ++pass) {
      std::vector<int> cursor;
      if (pass == 1) {
        for (std::size_t c = 0; c < cells; ++c) start[c + 1] += start[c];
        list.assign(static_cast<std::size_t>(start[cells]), 0);
        cursor.assign(start.begin(), start.end() - 1);
      }
      for (std::size_t k = 0; k < boxes.size(); ++k) {
        const Box& b = boxes[k];
        const int i0 = grid.cell_i(b.min_x - pad), i1 = grid.cell_i(b.max_x + pad);
        const int j0 = grid.cell_j(b.min_y - pad), j1 = grid.cell_j(b.max_y + pad);
        if (pass == 1 && first_i != nullptr) {
          first_i->push_back(i0);
          first_j->push_back(j0);
        }
        for (int j = j0; j <= j1; ++j) {
          for (int i = i0; i <= i1; ++i) {
            const std::size_t c = static_cast<std::size_t>(j) * grid.cells_x + i;
            if (pass == 0) {
              ++start[c + 1];
            } else {
              list[static_cast<std::size_t>(cursor[c]++)] = static_cast<int>(k);
            }
          }
        }
      }
    }
  };
  std::vector<Box> boxes;
  for (std::size_t k = 0; k < g.circle_x.size(); ++k) {
    const double r = g.circle_r[k];
    boxes.push_back({g.circle_x[k] - r, g.circle_y[k] - r, g.circle_x[k] + r, g.circle_y[k] + r});
  }
  fill(boxes, grid.circle_start, grid.circle_items, &grid.circle_first_i, &grid.circle_first_j);
  boxes.clear();
  for (std::size_t k = 0; k < g.edge_ax.size(); ++k) {
    boxes.push_back({std::min(g.edge_ax[k], g.edge_bx[k]), std::min(g.edge_ay[k], g.edge_by[k]),
                     std::max(g.edge_ax[k], g.edge_bx[k]), std::max(g.edge_ay[k], g.edge_by[k])});
  }
  fill(boxes, grid.edge_start, grid.edge_items, nullptr, nullptr);
  boxes.clear();
  for (const auto& p : g.polygons) boxes.push_back({p.min_x, p.min_y, p.max_x, p.max_y});
  fill(boxes, grid.polygon_start, grid.polygon_items, &grid.polygon_first_i, &grid.polygon_first_j);
  g.grid = std::move(grid);
}

}  // namespace

namespace {

/// Half sizes of the axis-aligned box around a box of half sizes (hx, hy) rotated by yaw.
Vec2 rotated_extent(double hx, double hy, double yaw) {
  const double c = std::abs(std::cos(yaw)), s = std::abs(std::sin(yaw));
  return {hx * c + hy * s, hx * s + hy * c};
}

/// The moving obstacle's simulator description (compile()); `hw`, `hh` the arena half sizes.
MoverGeometry make_mover(const Obstacle& o, int index, double hw, double hh, SceneGeometry& g) {
  const Motion& motion = o.motion;
  MoverGeometry m;
  m.obstacle = index;
  m.type = motion.type;
  m.box = o.kind == Obstacle::Kind::kBox;
  m.appear = o.appear_at;
  m.vanish = o.vanish_at;
  Vec2 extent;  // half sizes of the axis-aligned box around the shape while it translates
  if (m.box) {
    m.half_x = 0.5 * o.box_width;
    m.half_y = 0.5 * o.box_height;
    m.bound = std::hypot(m.half_x, m.half_y);
    m.start = {o.box_center.x, o.box_center.y, o.box_yaw};
    extent = rotated_extent(m.half_x, m.half_y, o.box_yaw);
  } else {
    m.radius = o.circle.radius;
    m.bound = o.circle.radius;
    m.start = {o.circle.center.x, o.circle.center.y, 0.0};
    extent = {m.radius, m.radius};
  }
  m.start_cos = std::cos(m.start.yaw);
  m.start_sin = std::sin(m.start.yaw);
  const Vec2 lo = motion.has_region ? motion.region_min : Vec2{-hw, -hh};
  const Vec2 hi = motion.has_region ? motion.region_max : Vec2{hw, hh};
  m.centre_min = {lo.x + extent.x, lo.y + extent.y};
  m.centre_max = {hi.x - extent.x, hi.y - extent.y};
  switch (motion.type) {
    case Motion::Type::kLinear:
      m.speed_bound = norm(motion.velocity);
      break;
    case Motion::Type::kRandomWalk:
      m.speed_bound = motion.speed_max;
      g.has_random_walk = true;
      break;
    case Motion::Type::kRotate:
      m.speed_bound = std::abs(motion.yaw_rate) * m.bound;
      break;
    case Motion::Type::kWaypoints: {
      m.speed_bound = motion.speed;
      // The closed path: start, points, and for ping-pong the points back (ends not repeated).
      std::vector<Vec2> path{{m.start.x, m.start.y}};
      path.insert(path.end(), motion.points.begin(), motion.points.end());
      if (motion.ping_pong) {
        for (std::size_t k = motion.points.size() - 1; k >= 1; --k) path.push_back(path[k]);
      }
      m.path_first = static_cast<int>(g.path_x.size());
      m.path_count = static_cast<int>(path.size());
      double time = 0.0;
      for (std::size_t k = 0; k < path.size(); ++k) {
        const Vec2 next = path[(k + 1) % path.size()];
        const double length = norm(next - path[k]);
        g.path_x.push_back(path[k].x);
        g.path_y.push_back(path[k].y);
        g.path_time.push_back(time);
        g.path_length.push_back(length);
        time += length / motion.speed + motion.pause;
      }
      m.period = time;
      break;
    }
    case Motion::Type::kNone:
      break;
  }
  return m;
}

}  // namespace

const char* motion_type_name(Motion::Type type) {
  switch (type) {
    case Motion::Type::kNone:
      return "none";
    case Motion::Type::kLinear:
      return "linear";
    case Motion::Type::kWaypoints:
      return "waypoints";
    case Motion::Type::kRandomWalk:
      return "random_walk";
    case Motion::Type::kRotate:
      return "rotate";
  }
  return "unknown";
}

double bounce_into(double x, double lo, double hi, bool& reversed) {
  reversed = false;
  const double length = hi - lo;
  if (!(length > 0.0)) return lo;
  double y = std::fmod(x - lo, 2.0 * length);
  if (y < 0.0) y += 2.0 * length;
  if (y > length) {
    reversed = true;
    return lo + 2.0 * length - y;
  }
  return lo + y;
}

Pose2 mover_pose_at(const Scenario& scenario, std::size_t index, double time) {
  const SceneGeometry& g = scenario.geometry;
  const MoverGeometry& m = g.movers[index];
  const Motion& motion = scenario.obstacles[static_cast<std::size_t>(m.obstacle)].motion;
  Pose2 pose = m.start;
  switch (m.type) {
    case Motion::Type::kLinear: {
      bool reversed = false;
      pose.x = bounce_into(m.start.x + motion.velocity.x * time, m.centre_min.x, m.centre_max.x,
                           reversed);
      pose.y = bounce_into(m.start.y + motion.velocity.y * time, m.centre_min.y, m.centre_max.y,
                           reversed);
      break;
    }
    case Motion::Type::kRotate:
      pose.yaw = wrap_angle(m.start.yaw + motion.yaw_rate * time);
      break;
    case Motion::Type::kWaypoints: {
      if (!(m.period > 0.0) || !(time > 0.0)) break;
      const double t = std::fmod(time, m.period);
      // The leg under way: the last one that left at or before t.
      int k = m.path_first;
      const int end = m.path_first + m.path_count;
      while (k + 1 < end && g.path_time[static_cast<std::size_t>(k + 1)] <= t) ++k;
      const auto leg = static_cast<std::size_t>(k);
      const auto next = static_cast<std::size_t>(k + 1 < end ? k + 1 : m.path_first);
      const double travelled = (t - g.path_time[leg]) * motion.speed;
      const double length = g.path_length[leg];
      const double f = length > 0.0 ? std::min(travelled / length, 1.0) : 1.0;
      pose.x = g.path_x[leg] + f * (g.path_x[next] - g.path_x[leg]);
      pose.y = g.path_y[leg] + f * (g.path_y[next] - g.path_y[leg]);
      break;
    }
    case Motion::Type::kRandomWalk:
    case Motion::Type::kNone:
      break;
  }
  return pose;
}

Obstacle mover_shape_at(const Scenario& scenario, std::size_t index, Pose2 pose) {
  const MoverGeometry& m = scenario.geometry.movers[index];
  Obstacle o = scenario.obstacles[static_cast<std::size_t>(m.obstacle)];
  if (o.kind == Obstacle::Kind::kCircle) {
    o.circle.center = {pose.x, pose.y};
  } else {
    o.box_center = {pose.x, pose.y};
    o.box_yaw = pose.yaw;
    o.polygon = box_polygon(o.box_center, o.box_width, o.box_height, o.box_yaw);
  }
  return o;
}

void Scenario::compile() {
  SceneGeometry g;
  for (std::size_t index = 0; index < obstacles.size(); ++index) {
    const Obstacle& o = obstacles[index];
    if (o.moving()) {
      g.movers.push_back(make_mover(o, static_cast<int>(index), half_width(), half_height(), g));
      continue;
    }
    if (o.temporary()) g.has_temporary = true;
    if (o.kind == Obstacle::Kind::kCircle) {
      g.circle_obstacle.push_back(static_cast<int>(index));
      g.circle_x.push_back(o.circle.center.x);
      g.circle_y.push_back(o.circle.center.y);
      g.circle_r.push_back(o.circle.radius);
      g.circle_appear.push_back(o.appear_at);
      g.circle_vanish.push_back(o.vanish_at);
      continue;
    }
    SceneGeometry::PolygonRef ref;
    ref.first_edge = static_cast<int>(g.edge_ax.size());
    ref.edge_count = static_cast<int>(o.polygon.points.size());
    ref.min_x = ref.min_y = kInfinity;
    ref.max_x = ref.max_y = -kInfinity;
    ref.appear = o.appear_at;
    ref.vanish = o.vanish_at;
    ref.obstacle = static_cast<int>(index);
    // Edges are stored counter-clockwise (interior on the left) so that the scan can skip edges
    // that face away from the sensor.
    std::vector<Vec2> pts = o.polygon.points;
    if (signed_area(o.polygon) < 0.0) std::reverse(pts.begin(), pts.end());
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Vec2 a = pts[i];
      const Vec2 b = pts[(i + 1) % pts.size()];
      g.edge_ax.push_back(a.x);
      g.edge_ay.push_back(a.y);
      g.edge_bx.push_back(b.x);
      g.edge_by.push_back(b.y);
      g.edge_appear.push_back(o.appear_at);
      g.edge_vanish.push_back(o.vanish_at);
      ref.min_x = std::min(ref.min_x, a.x);
      ref.min_y = std::min(ref.min_y, a.y);
      ref.max_x = std::max(ref.max_x, a.x);
      ref.max_y = std::max(ref.max_y, a.y);
    }
    g.polygons.push_back(ref);
  }
  const int n = std::max(lidar.beams, 1);
  const double lo = lidar.angle_min_deg * kPi / 180.0;
  const double hi = lidar.angle_max_deg * kPi / 180.0;
  for (int i = 0; i < n; ++i) {
    const double angle = n == 1 ? lo : lo + (hi - lo) * i / (n - 1);
    g.beam_angle.push_back(angle);
    g.beam_cos.push_back(std::cos(angle));
    g.beam_sin.push_back(std::sin(angle));
  }
  build_grid(g, half_width(), half_height());
  geometry = std::move(g);
}

namespace {

/// The disc (p, radius) touches polygon `poly` (its edges or its inside), active at `time`.
bool disc_hits_polygon(const SceneGeometry& g, const SceneGeometry::PolygonRef& poly, Vec2 p,
                       double radius, double time) {
  if (p.x < poly.min_x - radius || p.x > poly.max_x + radius || p.y < poly.min_y - radius ||
      p.y > poly.max_y + radius) {
    return false;
  }
  if (g.has_temporary && !(poly.appear <= time && time < poly.vanish)) return false;
  const double r2 = radius * radius;
  bool inside = false;
  for (int e = poly.first_edge; e < poly.first_edge + poly.edge_count; ++e) {
    const double ax = g.edge_ax[e], ay = g.edge_ay[e];
    const double ex = g.edge_bx[e] - ax, ey = g.edge_by[e] - ay;
    const double length_sq = ex * ex + ey * ey;
    double t = ((p.x - ax) * ex + (p.y - ay) * ey) / length_sq;
    t = std::clamp(t, 0.0, 1.0);
    const double qx = p.x - (ax + t * ex), qy = p.y - (ay + t * ey);
    if (qx * qx + qy * qy <= r2) return true;
    const double by = g.edge_by[e];
    if ((ay > p.y) != (by > p.y)) {
      const double x_cross = ax + (p.y - ay) * ex / ey;
      if (p.x < x_cross) inside = !inside;
    }
  }
  return inside;
}

bool disc_hits_circle(const SceneGeometry& g, std::size_t k, Vec2 p, double radius, double time) {
  if (g.has_temporary && !(g.circle_appear[k] <= time && time < g.circle_vanish[k])) return false;
  const double dx = p.x - g.circle_x[k];
  const double dy = p.y - g.circle_y[k];
  const double reach = radius + g.circle_r[k];
  return dx * dx + dy * dy <= reach * reach;
}

/// Distance from p to obstacle `o` (0 inside), as clearance() defines it.
double obstacle_distance(const Obstacle& o, Vec2 p) {
  if (o.kind == Obstacle::Kind::kCircle) return norm(p - o.circle.center) - o.circle.radius;
  if (point_in_polygon(p, o.polygon)) return 0.0;
  return point_polygon_boundary_distance(p, o.polygon);
}

}  // namespace

bool disc_in_static_collision(const Scenario& s, Vec2 p, double radius, double time) {
  if (std::abs(p.x) >= s.half_width() - radius || std::abs(p.y) >= s.half_height() - radius) {
    return true;
  }
  const SceneGeometry& g = s.geometry;
  const SceneGeometry::Grid& grid = g.grid;
  if (grid.empty()) {
    for (std::size_t k = 0; k < g.circle_x.size(); ++k) {
      if (disc_hits_circle(g, k, p, radius, time)) return true;
    }
    for (const auto& poly : g.polygons) {
      if (disc_hits_polygon(g, poly, p, radius, time)) return true;
    }
    return false;
  }
  // Broad phase: the cells under the disc's box; each shape tested once (in the first cell of
  // its box that the query covers).
  const int i0 = grid.cell_i(p.x - radius), i1 = grid.cell_i(p.x + radius);
  const int j0 = grid.cell_j(p.y - radius), j1 = grid.cell_j(p.y + radius);
  for (int j = j0; j <= j1; ++j) {
    for (int i = i0; i <= i1; ++i) {
      const std::size_t c = static_cast<std::size_t>(j) * grid.cells_x + i;
      for (int n = grid.circle_start[c]; n < grid.circle_start[c + 1]; ++n) {
        const int k = grid.circle_items[n];
        if (std::max(grid.circle_first_i[k], i0) != i || std::max(grid.circle_first_j[k], j0) != j)
          continue;
        if (disc_hits_circle(g, static_cast<std::size_t>(k), p, radius, time)) return true;
      }
      for (int n = grid.polygon_start[c]; n < grid.polygon_start[c + 1]; ++n) {
        const int k = grid.polygon_items[n];
        if (std::max(grid.polygon_first_i[k], i0) != i ||
            std::max(grid.polygon_first_j[k], j0) != j)
          continue;
        if (disc_hits_polygon(g, g.polygons[k], p, radius, time)) return true;
      }
    }
  }
  return false;
}

namespace {

/// clearance() to the walls and the static obstacles.
double static_clearance(const Scenario& s, Vec2 p, double time) {
  double best = std::min(s.half_width() - std::abs(p.x), s.half_height() - std::abs(p.y));
  const SceneGeometry& g = s.geometry;
  const SceneGeometry::Grid& grid = g.grid;
  if (grid.empty() || !(best > 0.0)) {
    for (const Obstacle& o : s.obstacles) {
      if (!o.active_at(time) || o.moving()) continue;
      best = std::min(best, obstacle_distance(o, p));
    }
    return std::max(best, 0.0);
  }
  // Broad phase: rings of cells around p's cell until the ring's inner border is farther than the
  // best distance found (shapes outside the rings lie entirely beyond it).
  const int ci = grid.cell_i(p.x), cj = grid.cell_j(p.y);
  const double h = grid.cell_size;
  for (int ring = 0;; ++ring) {
    const int i0 = ci - ring, i1 = ci + ring, j0 = cj - ring, j1 = cj + ring;
    for (int j = std::max(j0, 0); j <= std::min(j1, grid.cells_y - 1); ++j) {
      const bool edge_row = j == j0 || j == j1;
      for (int i = std::max(i0, 0); i <= std::min(i1, grid.cells_x - 1); ++i) {
        if (!edge_row && i != i0 && i != i1) continue;  // inner cells were done by earlier rings
        const std::size_t c = static_cast<std::size_t>(j) * grid.cells_x + i;
        for (int n = grid.circle_start[c]; n < grid.circle_start[c + 1]; ++n) {
          const Obstacle& o = s.obstacles[g.circle_obstacle[grid.circle_items[n]]];
          if (o.active_at(time)) best = std::min(best, obstacle_distance(o, p));
        }
        for (int n = grid.polygon_start[c]; n < grid.polygon_start[c + 1]; ++n) {
          const Obstacle& o = s.obstacles[g.polygons[grid.polygon_items[n]].obstacle];
          if (o.active_at(time)) best = std::min(best, obstacle_distance(o, p));
        }
      }
    }
    // Distance from p to the ring's outer border on the sides that still have cells beyond.
    double beyond = std::numeric_limits<double>::infinity();
    if (i0 > 0) beyond = std::min(beyond, p.x - (grid.origin_x + i0 * h));
    if (i1 < grid.cells_x - 1) beyond = std::min(beyond, grid.origin_x + (i1 + 1) * h - p.x);
    if (j0 > 0) beyond = std::min(beyond, p.y - (grid.origin_y + j0 * h));
    if (j1 < grid.cells_y - 1) beyond = std::min(beyond, grid.origin_y + (j1 + 1) * h - p.y);
    if (beyond > best + 1e-9) break;  // also when no cells are left (beyond = infinity)
  }
  return std::max(best, 0.0);
}

}  // namespace

bool disc_hits_moving(const Scenario& s, Vec2 p, double radius, double time,
                      const Pose2* mover_poses) {
  const auto& movers = s.geometry.movers;
  for (std::size_t k = 0; k < movers.size(); ++k) {
    if (!movers::active(movers[k], time)) continue;
    const Pose2 pose = mover_poses != nullptr ? mover_poses[k] : mover_pose_at(s, k, time);
    if (movers::disc_touches(movers[k], pose, p, radius)) return true;
  }
  return false;
}

bool disc_in_collision(const Scenario& s, Vec2 p, double radius, double time,
                       const Pose2* mover_poses) {
  if (disc_in_static_collision(s, p, radius, time)) return true;
  return !s.geometry.movers.empty() && disc_hits_moving(s, p, radius, time, mover_poses);
}

double clearance(const Scenario& s, Vec2 p, double time, const Pose2* mover_poses) {
  double best = static_clearance(s, p, time);
  const auto& movers = s.geometry.movers;
  for (std::size_t k = 0; k < movers.size(); ++k) {
    if (!movers::active(movers[k], time)) continue;
    const Pose2 pose = mover_poses != nullptr ? mover_poses[k] : mover_pose_at(s, k, time);
    best = std::min(best, movers::distance(movers[k], pose, p));
  }
  return best;
}

namespace {

/// A moving obstacle's motion: parameters in range, and every place the shape can reach inside
/// the arena.
void validate_motion(const Scenario& s, const Obstacle& o, const std::string& key) {
  const Motion& m = o.motion;
  if (o.kind == Obstacle::Kind::kPolygon) {
    throw InputError(s.source + ": key '" + key + "': only circles and boxes move");
  }
  const bool box = o.kind == Obstacle::Kind::kBox;
  const Vec2 centre = box ? o.box_center : o.circle.center;
  const Vec2 extent = box ? rotated_extent(0.5 * o.box_width, 0.5 * o.box_height, o.box_yaw)
                          : Vec2{o.circle.radius, o.circle.radius};
  const double hw = s.half_width(), hh = s.half_height();
  auto point_text = [](Vec2 p) { return "(" + number(p.x) + ", " + number(p.y) + ")"; };
  auto leaves_arena = [&](Vec2 c, Vec2 e) {
    return c.x - e.x < -hw || c.x + e.x > hw || c.y - e.y < -hh || c.y + e.y > hh;
  };
  auto check_speed = [&](const std::string& k, double value) {
    if (!(value <= kMaxObstacleSpeed)) {
      invalid(s, k, "must be at most " + number(kMaxObstacleSpeed) + " m/s", value);
    }
  };
  auto check_region = [&] {
    if (!m.has_region) {
      if (leaves_arena(centre, extent)) {
        throw InputError(s.source + ": key '" + key + "': the obstacle at " + point_text(centre) +
                         " does not fit inside the arena");
      }
      return;
    }
    const std::string r = key + ".region";
    if (!(m.region_min.x < m.region_max.x))
      invalid(s, r + ".x_max", "must be > x_min", m.region_max.x);
    if (!(m.region_min.y < m.region_max.y))
      invalid(s, r + ".y_max", "must be > y_min", m.region_max.y);
    if (m.region_min.x < -hw) invalid(s, r + ".x_min", "leaves the arena", m.region_min.x);
    if (m.region_max.x > hw) invalid(s, r + ".x_max", "leaves the arena", m.region_max.x);
    if (m.region_min.y < -hh) invalid(s, r + ".y_min", "leaves the arena", m.region_min.y);
    if (m.region_max.y > hh) invalid(s, r + ".y_max", "leaves the arena", m.region_max.y);
    if (centre.x - extent.x < m.region_min.x || centre.x + extent.x > m.region_max.x ||
        centre.y - extent.y < m.region_min.y || centre.y + extent.y > m.region_max.y) {
      throw InputError(s.source + ": key '" + r + "': the obstacle at " + point_text(centre) +
                       " does not start inside its region");
    }
  };
  switch (m.type) {
    case Motion::Type::kLinear:
      check_speed(key + ".velocity", norm(m.velocity));
      check_region();
      break;
    case Motion::Type::kWaypoints: {
      if (!(m.speed > 0.0)) invalid(s, key + ".speed", "must be > 0", m.speed);
      check_speed(key + ".speed", m.speed);
      if (!(m.pause >= 0.0 && m.pause <= 1e6))
        invalid(s, key + ".pause", "must be in [0, 1e6] s", m.pause);
      if (m.points.empty() || m.points.size() > kMaxWaypoints) {
        invalid(s, key + ".points", "needs 1 to " + std::to_string(kMaxWaypoints) + " points",
                static_cast<double>(m.points.size()));
      }
      if (leaves_arena(centre, extent)) {
        throw InputError(s.source + ": key '" + key + "': the obstacle at " + point_text(centre) +
                         " does not fit inside the arena");
      }
      double length = 0.0;
      Vec2 previous = centre;
      for (std::size_t k = 0; k < m.points.size(); ++k) {
        if (leaves_arena(m.points[k], extent)) {
          throw InputError(s.source + ": key '" + key + ".points[" + std::to_string(k) +
                           "]': the path leaves the arena (the obstacle at " +
                           point_text(m.points[k]) + " crosses a wall)");
        }
        length += norm(m.points[k] - previous);
        previous = m.points[k];
      }
      if (!(length > 0.0)) {
        throw InputError(s.source + ": key '" + key +
                         ".points': the path has zero length (every point is the start)");
      }
      break;
    }
    case Motion::Type::kRandomWalk:
      if (!(m.speed_min >= 0.0)) invalid(s, key + ".speed_min", "must be >= 0", m.speed_min);
      if (!(m.speed_max >= m.speed_min))
        invalid(s, key + ".speed_max", "must be >= speed_min", m.speed_max);
      check_speed(key + ".speed_max", m.speed_max);
      if (!(m.turn_rate_max >= m.turn_rate_min)) {
        invalid(s, key + ".turn_rate_max", "must be >= turn_rate_min", m.turn_rate_max);
      }
      if (!(std::abs(m.turn_rate_min) <= 100.0 && std::abs(m.turn_rate_max) <= 100.0)) {
        invalid(s, key + ".turn_rate_max", "turn rates must be within [-100, 100] rad/s",
                m.turn_rate_max);
      }
      if (!(m.change_interval > 0.0 && m.change_interval <= 1e6)) {
        invalid(s, key + ".change_interval", "must be in (0, 1e6] s", m.change_interval);
      }
      check_region();
      break;
    case Motion::Type::kRotate: {
      if (!box) throw InputError(s.source + ": key '" + key + ".type': rotate is for boxes");
      const double bound = std::hypot(0.5 * o.box_width, 0.5 * o.box_height);
      check_speed(key + ".yaw_rate", std::abs(m.yaw_rate) * bound);
      if (leaves_arena(centre, {bound, bound})) {
        throw InputError(s.source + ": key '" + key + "': the revolving box at " +
                         point_text(centre) + " sweeps a disc of radius " + number(bound) +
                         " m that leaves the arena");
      }
      break;
    }
    case Motion::Type::kNone:
      break;
  }
}

/// Fastest any point of a moving obstacle moves, m/s.
double motion_speed_bound(const Obstacle& o) {
  const Motion& m = o.motion;
  switch (m.type) {
    case Motion::Type::kLinear:
      return norm(m.velocity);
    case Motion::Type::kWaypoints:
      return m.speed;
    case Motion::Type::kRandomWalk:
      return m.speed_max;
    case Motion::Type::kRotate:
      return std::abs(m.yaw_rate) * std::hypot(0.5 * o.box_width, 0.5 * o.box_height);
    case Motion::Type::kNone:
      break;
  }
  return 0.0;
}

}  // namespace

void validate_scenario(const Scenario& s) {
  if (s.name.empty()) throw InputError(s.source + ": key 'name': must be a non-empty string");
  if (!(s.arena_width > 0.0)) invalid(s, "arena.width", "must be > 0", s.arena_width);
  if (!(s.arena_height > 0.0)) invalid(s, "arena.height", "must be > 0", s.arena_height);
  const RobotConfig& r = s.robot;
  if (!(r.radius > 0.0)) invalid(s, "robot.radius", "must be > 0", r.radius);
  if (!(r.omega_min < r.omega_max))
    invalid(s, "robot.omega_max", "must be > omega_min", r.omega_max);
  if (!(r.v_min <= r.v_max)) invalid(s, "robot.v_max", "must be >= v_min", r.v_max);
  for (const auto& [key, speed] : {std::pair{"robot.v_max", r.v_max}, {"robot.v_min", r.v_min}}) {
    if (!(std::abs(speed) <= kMaxRobotSpeed)) {
      invalid(s, key,
              "must be in [-" + number(kMaxRobotSpeed) + ", " + number(kMaxRobotSpeed) + "] m/s",
              speed);
    }
  }
  if (!(r.max_linear_accel >= 0.0)) {
    invalid(s, "robot.max_linear_accel", "must be >= 0", r.max_linear_accel);
  }
  if (!(r.max_angular_accel >= 0.0)) {
    invalid(s, "robot.max_angular_accel", "must be >= 0", r.max_angular_accel);
  }
  const LidarConfig& l = s.lidar;
  if (l.beams < 1 || l.beams > 100000) {
    invalid(s, "lidar.beams", "must be in [1, 100000]", l.beams);
  }
  if (!(l.range_max > 0.0)) invalid(s, "lidar.range_max", "must be > 0", l.range_max);
  if (!(l.angle_min_deg <= l.angle_max_deg)) {
    invalid(s, "lidar.angle_max_deg", "must be >= angle_min_deg", l.angle_max_deg);
  }
  if (l.angle_max_deg - l.angle_min_deg > 360.0) {
    invalid(s, "lidar.angle_max_deg", "field of view must be at most 360 deg", l.angle_max_deg);
  }
  if (!(l.noise_stddev >= 0.0)) invalid(s, "lidar.noise_stddev", "must be >= 0", l.noise_stddev);
  if (!(s.sim.dt > 0.0 && s.sim.dt <= 10.0)) invalid(s, "sim.dt", "must be in (0, 10] s", s.sim.dt);
  const double fastest = std::max(std::abs(r.v_min), std::abs(r.v_max));
  if (!(fastest * s.sim.dt <= kMaxSubsteps * 0.5 * r.radius)) {
    invalid(s, "robot.radius",
            "is too small for the speed: a step of sim.dt at " + number(fastest) +
                " m/s would need more than " + number(kMaxSubsteps) +
                " contact checks (one per half radius of travel)",
            r.radius);
  }
  if (s.max_steps < 1) invalid(s, "max_steps", "must be >= 1", s.max_steps);

  if (s.obstacles.size() > kMaxObstacles) {
    invalid(s, "obstacles", "more obstacles than the limit of " + std::to_string(kMaxObstacles),
            static_cast<double>(s.obstacles.size()));
  }
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const Obstacle& o = s.obstacles[i];
    const std::string base = "obstacles[" + std::to_string(i) + "]";
    if (o.kind == Obstacle::Kind::kCircle) {
      if (!(o.circle.radius > 0.0))
        invalid(s, base + ".circle.radius", "must be > 0", o.circle.radius);
    } else if (o.kind == Obstacle::Kind::kBox) {
      if (!(o.box_width > 0.0)) invalid(s, base + ".box.width", "must be > 0", o.box_width);
      if (!(o.box_height > 0.0)) invalid(s, base + ".box.height", "must be > 0", o.box_height);
    } else {
      if (o.polygon.points.size() < 3) {
        invalid(s, base + ".polygon.points", "needs at least 3 points",
                static_cast<double>(o.polygon.points.size()));
      }
      if (o.polygon.points.size() > kMaxPolygonPoints) {
        invalid(s, base + ".polygon.points",
                "more points than the limit of " + std::to_string(kMaxPolygonPoints),
                static_cast<double>(o.polygon.points.size()));
      }
      if (!is_simple(o.polygon)) {
        throw InputError(s.source + ": key '" + base +
                         ".polygon.points': not a simple polygon (edges cross, a point repeats or "
                         "the area is zero)");
      }
    }
    const std::string kind = o.kind == Obstacle::Kind::kCircle ? ".circle"
                             : o.kind == Obstacle::Kind::kBox  ? ".box"
                                                               : ".polygon";
    if (!(o.appear_at >= 0.0)) invalid(s, base + kind + ".appear_at", "must be >= 0", o.appear_at);
    if (!(o.vanish_at > o.appear_at)) {
      invalid(s, base + kind + ".vanish_at", "must be > appear_at", o.vanish_at);
    }
    if (o.moving()) validate_motion(s, o, base + ".motion");
  }

  // Start and goal: inside the arena and free (with the robot radius). The start is checked
  // against the obstacles present at time 0, the goal against every obstacle ever present.
  const double R = r.radius;
  auto inside = [&](Vec2 p) {
    return std::abs(p.x) < s.half_width() - R && std::abs(p.y) < s.half_height() - R;
  };
  const Vec2 start{s.start.x, s.start.y};
  if (!inside(start)) {
    throw InputError(s.source + ": key 'start': (" + number(start.x) + ", " + number(start.y) +
                     ") is not inside the arena with the robot radius " + number(R));
  }
  if (!inside(s.goal)) {
    throw InputError(s.source + ": key 'goal': (" + number(s.goal.x) + ", " + number(s.goal.y) +
                     ") is not inside the arena with the robot radius " + number(R));
  }
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const Obstacle& o = s.obstacles[i];
    const bool touches_start = o.kind == Obstacle::Kind::kCircle
                                   ? disc_touches_circle(start, R, o.circle)
                                   : disc_touches_polygon(start, R, o.polygon);
    const bool touches_goal = o.kind == Obstacle::Kind::kCircle
                                  ? disc_touches_circle(s.goal, R, o.circle)
                                  : disc_touches_polygon(s.goal, R, o.polygon);
    if (touches_start && o.active_at(0.0)) {
      throw InputError(s.source + ": key 'start': the robot at (" + number(start.x) + ", " +
                       number(start.y) + ") overlaps obstacles[" + std::to_string(i) + "]");
    }
    if (touches_goal) {
      throw InputError(s.source + ": key 'goal': (" + number(s.goal.x) + ", " + number(s.goal.y) +
                       ") overlaps obstacles[" + std::to_string(i) + "] with the robot radius");
    }
    // A moving obstacle's swept region at t = 0 (where it can be during the first control
    // period) must keep off the robot at the start and at the goal.
    if (!o.moving() || !o.active_at(0.0)) continue;
    const double reach = R + motion_speed_bound(o) * s.sim.dt;
    for (const auto& [name, p] : {std::pair<const char*, Vec2>{"start", start}, {"goal", s.goal}}) {
      const bool swept = o.kind == Obstacle::Kind::kCircle
                             ? disc_touches_circle(p, reach, o.circle)
                             : disc_touches_polygon(p, reach, o.polygon);
      if (swept) {
        throw InputError(s.source + ": key '" + std::string(name) + "': the robot at (" +
                         number(p.x) + ", " + number(p.y) +
                         ") lies in the region moving obstacles[" + std::to_string(i) +
                         "] sweeps during the first step (t = 0 to " + number(s.sim.dt) + " s)");
      }
    }
  }
}

Scenario parse_scenario(const std::string& yaml_text, const std::string& source) {
  const YAML::Node root = detail::parse_yaml(yaml_text, source);
  if (!root.IsMap()) {
    throw InputError(source + ": expected a mapping at the top level, got " +
                     detail::describe(root));
  }
  Scenario s;
  s.source = source;
  detail::YamlReader reader(root, source);
  if (!root["name"]) throw InputError(source + ": key 'name': missing");
  reader.field("name", s.name);
  std::string description;
  reader.field("description", description);
  reader.field("max_steps", s.max_steps, "steps");

  if (!root["arena"]) throw InputError(source + ": key 'arena': missing");
  reader.accept_key("arena");
  {
    const YAML::Node arena = root["arena"];
    detail::YamlReader arena_reader(arena, source, "arena");
    if (!arena.IsMap()) {
      throw InputError(source + ": key 'arena': expected a mapping {width, height}, got " +
                       detail::describe(arena));
    }
    for (const char* k : {"width", "height"}) {
      if (!arena[k]) throw InputError(source + ": key 'arena." + std::string(k) + "': missing");
    }
    arena_reader.field("width", s.arena_width, "m");
    arena_reader.field("height", s.arena_height, "m");
    arena_reader.finish();
  }
  for (const char* key : {"start", "goal"}) {
    if (!root[key]) throw InputError(source + ": key '" + std::string(key) + "': missing");
    reader.accept_key(key);
  }
  read_pose(root["start"], source, "start", s.start, true);
  Pose2 goal;
  read_pose(root["goal"], source, "goal", goal, false);
  s.goal = {goal.x, goal.y};

  reader.accept_key("obstacles");
  if (const YAML::Node list = root["obstacles"]) {
    if (!list.IsNull()) {
      if (!list.IsSequence()) {
        throw InputError(source + ": key 'obstacles': expected a list, got " +
                         detail::describe(list));
      }
      if (list.size() > kMaxObstacles) {
        throw InputError(source + ": key 'obstacles': " + std::to_string(list.size()) +
                         " obstacles, more than the limit of " + std::to_string(kMaxObstacles));
      }
      for (std::size_t i = 0; i < list.size(); ++i) {
        s.obstacles.push_back(
            read_obstacle(list[i], source, "obstacles[" + std::to_string(i) + "]"));
      }
    }
  }
  reader.section("robot", s.robot);
  reader.section("lidar", s.lidar);
  reader.section("sim", s.sim);
  reader.finish();
  validate_scenario(s);
  s.compile();
  return s;
}

Scenario load_scenario(const std::string& path) {
  return parse_scenario(read_text_file(path, kMaxYamlBytes), path);
}

namespace {

void write_motion(YAML::Emitter& out, const Motion& m) {
  auto point = [&](Vec2 p) { out << YAML::Flow << YAML::BeginSeq << p.x << p.y << YAML::EndSeq; };
  out << YAML::Key << "motion" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "type" << YAML::Value << motion_type_name(m.type);
  switch (m.type) {
    case Motion::Type::kLinear:
      out << YAML::Key << "velocity" << YAML::Value;
      point(m.velocity);
      break;
    case Motion::Type::kWaypoints:
      out << YAML::Key << "points" << YAML::Value << YAML::Flow << YAML::BeginSeq;
      for (const Vec2 p : m.points) point(p);
      out << YAML::EndSeq;
      out << YAML::Key << "speed" << YAML::Value << m.speed;
      out << YAML::Key << "mode" << YAML::Value << (m.ping_pong ? "ping_pong" : "loop");
      out << YAML::Key << "pause" << YAML::Value << m.pause;
      break;
    case Motion::Type::kRandomWalk:
      out << YAML::Key << "speed_min" << YAML::Value << m.speed_min;
      out << YAML::Key << "speed_max" << YAML::Value << m.speed_max;
      out << YAML::Key << "turn_rate_min" << YAML::Value << m.turn_rate_min;
      out << YAML::Key << "turn_rate_max" << YAML::Value << m.turn_rate_max;
      out << YAML::Key << "change_interval" << YAML::Value << m.change_interval;
      break;
    case Motion::Type::kRotate:
      out << YAML::Key << "yaw_rate" << YAML::Value << m.yaw_rate;
      break;
    case Motion::Type::kNone:
      break;
  }
  if (m.has_region && (m.type == Motion::Type::kLinear || m.type == Motion::Type::kRandomWalk)) {
    out << YAML::Key << "region" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "x_min" << YAML::Value << m.region_min.x << YAML::Key << "y_min"
        << YAML::Value << m.region_min.y << YAML::Key << "x_max" << YAML::Value << m.region_max.x
        << YAML::Key << "y_max" << YAML::Value << m.region_max.y << YAML::EndMap;
  }
  out << YAML::EndMap;
}

}  // namespace

std::string scenario_to_yaml(const Scenario& s) {
  YAML::Emitter out;
  out.SetDoublePrecision(10);
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << s.name;
  out << YAML::Key << "arena" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "width"
      << YAML::Value << s.arena_width << YAML::Key << "height" << YAML::Value << s.arena_height
      << YAML::EndMap;
  out << YAML::Key << "start" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "x"
      << YAML::Value << s.start.x << YAML::Key << "y" << YAML::Value << s.start.y << YAML::Key
      << "yaw" << YAML::Value << s.start.yaw << YAML::EndMap;
  out << YAML::Key << "goal" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "x"
      << YAML::Value << s.goal.x << YAML::Key << "y" << YAML::Value << s.goal.y << YAML::EndMap;
  out << YAML::Key << "max_steps" << YAML::Value << s.max_steps;
  out << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
  for (const Obstacle& o : s.obstacles) {
    out << YAML::Flow << YAML::BeginMap;
    if (o.kind == Obstacle::Kind::kCircle) {
      out << YAML::Key << "circle" << YAML::Value << YAML::BeginMap << YAML::Key << "x"
          << YAML::Value << o.circle.center.x << YAML::Key << "y" << YAML::Value
          << o.circle.center.y << YAML::Key << "radius" << YAML::Value << o.circle.radius;
    } else if (o.kind == Obstacle::Kind::kBox) {
      out << YAML::Key << "box" << YAML::Value << YAML::BeginMap << YAML::Key << "x" << YAML::Value
          << o.box_center.x << YAML::Key << "y" << YAML::Value << o.box_center.y << YAML::Key
          << "width" << YAML::Value << o.box_width << YAML::Key << "height" << YAML::Value
          << o.box_height << YAML::Key << "yaw" << YAML::Value << o.box_yaw;
    } else {
      out << YAML::Key << "polygon" << YAML::Value << YAML::BeginMap << YAML::Key << "points"
          << YAML::Value << YAML::BeginSeq;
      for (const Vec2 p : o.polygon.points)
        out << YAML::Flow << YAML::BeginSeq << p.x << p.y << YAML::EndSeq;
      out << YAML::EndSeq;
    }
    if (o.appear_at > 0.0) out << YAML::Key << "appear_at" << YAML::Value << o.appear_at;
    if (std::isfinite(o.vanish_at)) out << YAML::Key << "vanish_at" << YAML::Value << o.vanish_at;
    out << YAML::EndMap;
    if (o.moving()) write_motion(out, o.motion);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::EndMap;
  std::string text = out.c_str();
  // Robot, lidar and sim sections through their visit() descriptions.
  const auto section = [](const char* key, auto config) {
    return write_yaml_text([&](FieldVisitor& v) { v.section(key, config); });
  };
  text += "\n" + section("robot", s.robot) + section("lidar", s.lidar) + section("sim", s.sim);
  return text;
}

}  // namespace sacnav
