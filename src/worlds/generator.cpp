// World generator: one function per family draws the obstacles, start and goal of a candidate
// world from an Rng; generate_world() redraws until a candidate is solvable for the robot radius
// (a cheap grid flood fill rejects most unsolvable candidates, the exact tangent visibility graph
// decides), then sets max_steps from the exact shortest path.
#include "sacnav/worlds/generator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <deque>
#include <limits>
#include <numeric>
#include <sstream>

#include "sacnav/core/rng.hpp"
#include "sacnav/eval/shortest_path.hpp"
#include "sacnav/sim/sim.hpp"

namespace sacnav {

namespace {

std::string number(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

[[noreturn]] void bad(const std::string& source, const std::string& key, double value,
                      const std::string& what) {
  throw InputError(source + ": key '" + key + "' = " + number(value) + ": " + what);
}

void require_range(const std::string& source, const std::string& key, double value, double lo,
                   double hi) {
  if (!(value >= lo && value <= hi)) {
    bad(source, key, value, "must be in [" + number(lo) + ", " + number(hi) + "]");
  }
}

void require_positive(const std::string& source, const std::string& key, double value,
                      double hi = 1000.0) {
  if (!(value > 0.0 && value <= hi)) bad(source, key, value, "must be in (0, " + number(hi) + "]");
}

// ---------------------------------------------------------------------------------------------
// A candidate world under construction: the scenario plus the free zones around start and goal.
struct Draft {
  Scenario scenario;
  double free_radius{0.5};

  Vec2 start() const { return {scenario.start.x, scenario.start.y}; }

  /// True if a shape keeps off both free zones.
  bool clear_of_zones(const Obstacle& o) const {
    for (const Vec2 p : {start(), scenario.goal}) {
      const bool touches = o.kind == Obstacle::Kind::kCircle
                               ? disc_touches_circle(p, free_radius, o.circle)
                               : disc_touches_polygon(p, free_radius, o.polygon);
      if (touches) return false;
    }
    return true;
  }

  /// Adds the obstacle if it keeps off the free zones; returns whether it was added.
  bool add(const Obstacle& o) {
    if (!clear_of_zones(o)) return false;
    scenario.obstacles.push_back(o);
    return true;
  }
};

Obstacle make_circle(Vec2 center, double radius) {
  Obstacle o;
  o.kind = Obstacle::Kind::kCircle;
  o.circle = {center, radius};
  return o;
}

Obstacle make_box(Vec2 center, double width, double height, double yaw) {
  Obstacle o;
  o.kind = Obstacle::Kind::kBox;
  o.box_center = center;
  o.box_width = width;
  o.box_height = height;
  o.box_yaw = yaw;
  o.polygon = box_polygon(center, width, height, yaw);
  return o;
}

Obstacle make_polygon(std::vector<Vec2> points) {
  Obstacle o;
  o.kind = Obstacle::Kind::kPolygon;
  o.polygon.points = std::move(points);
  return o;
}

double obstacle_area(const Obstacle& o) {
  if (o.kind == Obstacle::Kind::kCircle) return kPi * o.circle.radius * o.circle.radius;
  return std::abs(signed_area(o.polygon));
}

/// Rounds to 1e-6 m so that the YAML text (10 significant digits) reproduces the world exactly.
double round_micro(double value) {
  return std::round(value * 1e6) / 1e6;
}

Vec2 round_micro(Vec2 p) {
  return {round_micro(p.x), round_micro(p.y)};
}

/// Start in the left part of the arena, goal in the right part, both at free_radius (at least)
/// from the walls; the robot faces the goal.
void place_start_goal_left_right(Draft& d, Rng& rng, double band) {
  Scenario& s = d.scenario;
  const double inset = d.free_radius + 0.05;
  const double hw = s.half_width(), hh = s.half_height();
  const double x_band = std::max(0.0, std::min(band, hw - inset) - 0.0);
  const double y_range = std::max(0.0, hh - inset);
  const Vec2 start{round_micro(-hw + inset + rng.uniform(0.0, x_band * 0.5)),
                   round_micro(rng.uniform(-y_range, y_range))};
  const Vec2 goal{round_micro(hw - inset - rng.uniform(0.0, x_band * 0.5)),
                  round_micro(rng.uniform(-y_range, y_range))};
  s.start = {start.x, start.y, round_micro(std::atan2(goal.y - start.y, goal.x - start.x))};
  s.goal = goal;
}

// ---------------------------------------------------------------------------------------------
// Random shapes (clutter, furniture). `size` is the circle radius, the box half side, the polygon
// circumradius.

Obstacle random_shape(const ClutterConfig& c, Vec2 center, Rng& rng) {
  const double weights[4] = {c.circle_weight, c.box_weight, c.convex_weight, c.concave_weight};
  const double total = weights[0] + weights[1] + weights[2] + weights[3];
  double pick = rng.uniform(0.0, total);
  int kind = 0;
  while (kind < 3 && pick >= weights[kind]) pick -= weights[kind++];
  while (weights[kind] <= 0.0) kind = (kind + 3) % 4;  // guard rounding at the top end
  const double size = rng.uniform(c.size_min, c.size_max);
  const double yaw = round_micro(rng.uniform(-kPi, kPi));
  center = round_micro(center);
  switch (kind) {
    case 0:
      return make_circle(center, round_micro(size));
    case 1: {
      const double aspect = rng.uniform(0.3, 1.0);
      return make_box(center, round_micro(2.0 * size), round_micro(2.0 * size * aspect), yaw);
    }
    case 2: {
      // Convex: 3-6 points on a circle at sorted angles with a minimum gap of 0.5 rad.
      const int n = 3 + static_cast<int>(rng.below(4));
      std::vector<double> gaps(n);
      for (double& g : gaps) g = 0.5 + rng.uniform();
      const double sum = std::accumulate(gaps.begin(), gaps.end(), 0.0);
      std::vector<Vec2> points;
      double angle = yaw;
      for (int i = 0; i < n; ++i) {
        points.push_back(
            round_micro(center + Vec2{size * std::cos(angle), size * std::sin(angle)}));
        angle += 2.0 * kPi * gaps[i] / sum;
      }
      return make_polygon(points);
    }
    default: {
      // Non-convex, star-shaped around the centre: 5-8 points, every other one pulled inward.
      const int n = 5 + static_cast<int>(rng.below(4));
      std::vector<Vec2> points;
      for (int i = 0; i < n; ++i) {
        const double angle = yaw + 2.0 * kPi * (i + rng.uniform(-0.2, 0.2)) / n;
        const double radius = i % 2 == 0 ? size : size * rng.uniform(0.3, 0.6);
        points.push_back(
            round_micro(center + Vec2{radius * std::cos(angle), radius * std::sin(angle)}));
      }
      return make_polygon(points);
    }
  }
}

/// Scatters random shapes over the arena until their summed area reaches density * arena area
/// (shapes that would touch a free zone are redrawn; at most 200 redraws in a row).
void scatter(Draft& d, const ClutterConfig& c, double density, Rng& rng) {
  Scenario& s = d.scenario;
  const double target = density * s.arena_width * s.arena_height;
  double area = 0.0;
  int misses = 0;
  while (area < target && misses < 200) {
    const Vec2 center{rng.uniform(-s.half_width(), s.half_width()),
                      rng.uniform(-s.half_height(), s.half_height())};
    const Obstacle o = random_shape(c, center, rng);
    if (!is_simple(o.polygon) && o.kind == Obstacle::Kind::kPolygon) {
      ++misses;
      continue;
    }
    if (d.add(o)) {
      area += obstacle_area(o);
      misses = 0;
    } else {
      ++misses;
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Families.

void draw_cellular(Draft& d, const CellularConfig& c, Rng& rng) {
  Scenario& s = d.scenario;
  s.arena_width = round_micro(c.columns * c.cell_size + 2.0 * c.margin);
  s.arena_height = round_micro(c.rows * c.cell_size);
  // Start in the middle of the lead-in, goal in the middle of the lead-out.
  const double y_range = std::max(0.0, s.half_height() - d.free_radius - 0.05);
  const Vec2 start{round_micro(-s.half_width() + 0.5 * c.margin),
                   round_micro(rng.uniform(-y_range, y_range))};
  const Vec2 goal{round_micro(s.half_width() - 0.5 * c.margin),
                  round_micro(rng.uniform(-y_range, y_range))};
  s.start = {start.x, start.y, round_micro(std::atan2(goal.y - start.y, goal.x - start.x))};
  s.goal = goal;

  // Random fill, then smoothing passes: an empty cell becomes a wall with >= 4 wall neighbours
  // (of 8), a wall survives with >= 2 (cells beyond the grid count as empty).
  const double fill = rng.uniform(c.fill_min, c.fill_max);
  const int passes =
      c.smooth_min +
      static_cast<int>(rng.below(static_cast<std::uint64_t>(c.smooth_max - c.smooth_min + 1)));
  const int rows = c.rows, cols = c.columns;
  std::vector<char> grid(static_cast<std::size_t>(rows) * cols), next(grid.size());
  auto at = [&](const std::vector<char>& g, int r, int k) -> int {
    if (r < 0 || r >= rows || k < 0 || k >= cols) return 0;
    return g[static_cast<std::size_t>(r) * cols + k];
  };
  for (char& cell : grid) cell = rng.uniform() < fill ? 1 : 0;
  for (int pass = 0; pass < passes; ++pass) {
    for (int r = 0; r < rows; ++r) {
      for (int k = 0; k < cols; ++k) {
        int walls = 0;
        for (int dr = -1; dr <= 1; ++dr)
          for (int dk = -1; dk <= 1; ++dk)
            if (dr != 0 || dk != 0) walls += at(grid, r + dr, k + dk);
        const bool wall = at(grid, r, k) ? walls >= 2 : walls >= 4;
        next[static_cast<std::size_t>(r) * cols + k] = wall ? 1 : 0;
      }
    }
    grid.swap(next);
  }

  const double x0 = -s.half_width() + c.margin;
  const double y0 = -s.half_height();
  auto center_of = [&](int r, int k) {
    return Vec2{round_micro(x0 + (k + 0.5) * c.cell_size),
                round_micro(y0 + (r + 0.5) * c.cell_size)};
  };
  if (c.shape == "circle") {
    // One circle per wall cell; cells whose 8 neighbours are all walls are left out (the ring of
    // touching circles around them closes them off: no robot and no ray from outside reaches
    // them). Beyond the grid, rows count as walls (the arena wall), columns as free.
    auto wall_or_border = [&](int r, int k) {
      if (r < 0 || r >= rows) return 1;
      return at(grid, r, k);
    };
    for (int r = 0; r < rows; ++r) {
      for (int k = 0; k < cols; ++k) {
        if (!at(grid, r, k)) continue;
        bool enclosed = true;
        for (int dr = -1; dr <= 1 && enclosed; ++dr)
          for (int dk = -1; dk <= 1 && enclosed; ++dk)
            if ((dr != 0 || dk != 0) && !wall_or_border(r + dr, k + dk)) enclosed = false;
        if (enclosed) continue;
        d.add(make_circle(center_of(r, k), round_micro(0.5 * c.cell_size)));
      }
    }
  } else {
    // Boxes: each horizontal run of wall cells is one box.
    for (int r = 0; r < rows; ++r) {
      int k = 0;
      while (k < cols) {
        if (!at(grid, r, k)) {
          ++k;
          continue;
        }
        const int first = k;
        while (k < cols && at(grid, r, k)) ++k;
        const Vec2 a = center_of(r, first), b = center_of(r, k - 1);
        d.add(make_box(round_micro(0.5 * (a + b)), round_micro((k - first) * c.cell_size),
                       round_micro(c.cell_size), 0.0));
      }
    }
  }
}

void draw_clutter(Draft& d, const ClutterConfig& c, Rng& rng) {
  d.scenario.arena_width = c.width;
  d.scenario.arena_height = c.height;
  place_start_goal_left_right(d, rng, 0.2 * c.width);
  scatter(d, c, c.density, rng);
}

/// A U (three walls) in its local frame, opening toward local -x, rotated and moved.
void add_u(Draft& d, Vec2 center, double yaw, double depth, double inner, double thickness) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  auto place = [&](Vec2 local, double w, double h) {
    d.add(make_box(round_micro(center + rotate(local, c, s)), round_micro(w), round_micro(h),
                   round_micro(wrap_angle(yaw))));
  };
  const double arm_y = 0.5 * (inner + thickness);
  place({0.0, arm_y}, depth, thickness);
  place({0.0, -arm_y}, depth, thickness);
  place({0.5 * (depth + thickness), 0.0}, thickness, inner + 2.0 * thickness);
}

void draw_traps(Draft& d, const TrapsConfig& t, Rng& rng) {
  Scenario& s = d.scenario;
  s.arena_width = t.width;
  s.arena_height = t.height;
  place_start_goal_left_right(d, rng, 0.15 * t.width);
  const Vec2 start = d.start();
  const Vec2 goal = s.goal;
  const int count =
      t.count_min +
      static_cast<int>(rng.below(static_cast<std::uint64_t>(t.count_max - t.count_min + 1)));
  for (int i = 0; i < count; ++i) {
    // Centre on the start-goal line (30-70 %), shifted sideways by up to a quarter of the height.
    const double f = rng.uniform(0.3, 0.7);
    const Vec2 on_line = start + f * (goal - start);
    const Vec2 center{on_line.x, std::clamp(on_line.y + rng.uniform(-0.25, 0.25) * t.height,
                                            -s.half_height(), s.half_height())};
    const double toward_start = std::atan2(start.y - center.y, start.x - center.x);
    const double size = rng.uniform(t.size_min, t.size_max);
    const int shape = static_cast<int>(rng.below(3));
    if (shape == 0) {
      // U open toward the start (within 60 degrees): the classic local-minimum trap.
      const double yaw = toward_start + kPi + rng.uniform(-kPi / 3.0, kPi / 3.0);
      add_u(d, center, yaw, size, rng.uniform(t.opening_min, t.opening_max), t.wall_thickness);
    } else if (shape == 1) {
      // L: two arms meeting at a corner, any orientation.
      const double yaw = rng.uniform(-kPi, kPi);
      const double c = std::cos(yaw), sn = std::sin(yaw);
      const double other = rng.uniform(t.size_min, t.size_max);
      d.add(make_box(round_micro(center + rotate({0.5 * size, 0.0}, c, sn)), round_micro(size),
                     round_micro(t.wall_thickness), round_micro(yaw)));
      d.add(make_box(round_micro(center + rotate({0.0, 0.5 * other}, c, sn)),
                     round_micro(t.wall_thickness), round_micro(other), round_micro(yaw)));
    } else {
      // Dead end: a long narrow corridor closed at the far end, open toward the start.
      const double yaw = toward_start + kPi + rng.uniform(-kPi / 4.0, kPi / 4.0);
      const double inner = rng.uniform(std::max(t.opening_min * 0.6, 2.0 * s.robot.radius + 0.15),
                                       std::max(t.opening_min, 2.0 * s.robot.radius + 0.2));
      add_u(d, center, yaw, 1.4 * size, inner, t.wall_thickness);
    }
  }
  if (t.clutter_density > 0.0) scatter(d, ClutterConfig{}, t.clutter_density, rng);
}

void draw_rooms(Draft& d, const RoomsConfig& c, Rng& rng) {
  Scenario& s = d.scenario;
  s.arena_width = c.width;
  s.arena_height = c.height;
  int columns = 1, rows = 1;
  while (columns * rows < 2) {
    columns =
        c.columns_min +
        static_cast<int>(rng.below(static_cast<std::uint64_t>(c.columns_max - c.columns_min + 1)));
    rows = c.rows_min +
           static_cast<int>(rng.below(static_cast<std::uint64_t>(c.rows_max - c.rows_min + 1)));
  }
  // Room boundaries with interior walls jittered by up to 15 % of a room.
  std::vector<double> xs(columns + 1), ys(rows + 1);
  for (int i = 0; i <= columns; ++i) {
    const double cell = c.width / columns;
    xs[i] = -s.half_width() + i * cell;
    if (i > 0 && i < columns) xs[i] = round_micro(xs[i] + rng.uniform(-0.15, 0.15) * cell);
  }
  for (int j = 0; j <= rows; ++j) {
    const double cell = c.height / rows;
    ys[j] = -s.half_height() + j * cell;
    if (j > 0 && j < rows) ys[j] = round_micro(ys[j] + rng.uniform(-0.15, 0.15) * cell);
  }
  auto room = [&](int i, int j) { return j * columns + i; };
  const int room_count = columns * rows;

  // Walls between neighbouring rooms; a random spanning tree of them gets doors (union-find over
  // the walls in a shuffled order), the others a door with extra_door_probability.
  struct Wall {
    int a, b;
    bool vertical;  // at x = xs[i], between y = ys[j] and ys[j + 1]
    int i, j;
  };
  std::vector<Wall> walls;
  for (int j = 0; j < rows; ++j)
    for (int i = 1; i < columns; ++i) walls.push_back({room(i - 1, j), room(i, j), true, i, j});
  for (int j = 1; j < rows; ++j)
    for (int i = 0; i < columns; ++i) walls.push_back({room(i, j - 1), room(i, j), false, i, j});
  for (std::size_t k = walls.size(); k > 1; --k) std::swap(walls[k - 1], walls[rng.below(k)]);
  std::vector<int> parent(room_count);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };

  // Start and goal in two different rooms, away from the room's walls.
  const int start_room = static_cast<int>(rng.below(static_cast<std::uint64_t>(room_count)));
  int goal_room = static_cast<int>(rng.below(static_cast<std::uint64_t>(room_count - 1)));
  if (goal_room >= start_room) ++goal_room;
  auto point_in_room = [&](int r) {
    const int i = r % columns, j = r / columns;
    const double inset = d.free_radius + 0.5 * c.wall_thickness + 0.05;
    const double lo_x = xs[i] + inset, hi_x = xs[i + 1] - inset;
    const double lo_y = ys[j] + inset, hi_y = ys[j + 1] - inset;
    return round_micro(Vec2{lo_x < hi_x ? rng.uniform(lo_x, hi_x) : 0.5 * (xs[i] + xs[i + 1]),
                            lo_y < hi_y ? rng.uniform(lo_y, hi_y) : 0.5 * (ys[j] + ys[j + 1])});
  };
  const Vec2 start = point_in_room(start_room);
  const Vec2 goal = point_in_room(goal_room);
  s.start = {start.x, start.y, round_micro(std::atan2(goal.y - start.y, goal.x - start.x))};
  s.goal = goal;

  const double t = c.wall_thickness;
  for (const Wall& w : walls) {
    const bool joins = find(w.a) != find(w.b);
    if (joins) parent[find(w.a)] = find(w.b);
    const bool door = joins || rng.uniform() < c.extra_door_probability;
    // The wall runs from lo to hi along its axis (extended by half a thickness to close corners).
    const double lo = (w.vertical ? ys[w.j] : xs[w.i]) - 0.5 * t;
    const double hi = (w.vertical ? ys[w.j + 1] : xs[w.i + 1]) + 0.5 * t;
    const double at_coord = w.vertical ? xs[w.i] : ys[w.j];
    auto piece = [&](double a, double b) {
      if (b - a < 0.02) return;
      const double mid = round_micro(0.5 * (a + b));
      const double length = round_micro(b - a);
      if (w.vertical) {
        d.add(make_box({at_coord, mid}, round_micro(t), length, 0.0));
      } else {
        d.add(make_box({mid, at_coord}, length, round_micro(t), 0.0));
      }
    };
    if (!door) {
      piece(lo, hi);
      continue;
    }
    const double width = std::min(rng.uniform(c.door_min, c.door_max), hi - lo - 0.3);
    const double door_lo = rng.uniform(lo + 0.15, std::max(lo + 0.15, hi - 0.15 - width));
    piece(lo, door_lo);
    piece(door_lo + width, hi);
  }
  if (c.clutter_density > 0.0) {
    ClutterConfig furniture;
    furniture.size_min = 0.1;
    furniture.size_max = 0.3;
    furniture.concave_weight = 0.0;
    scatter(d, furniture, c.clutter_density, rng);
  }
}

// ---------------------------------------------------------------------------------------------
// Moving obstacles.

/// Distance from p to the rectangle [lo, hi], 0 inside.
double distance_to_rectangle(Vec2 p, Vec2 lo, Vec2 hi) {
  const double dx = std::max({lo.x - p.x, 0.0, p.x - hi.x});
  const double dy = std::max({lo.y - p.y, 0.0, p.y - hi.y});
  return std::hypot(dx, dy);
}

/// Adds config.count moving obstacles to `s` (static part already solvable). Each motion stays in
/// a rectangle (a revolving door in its disc) farther than free_radius from start and goal.
void add_moving_obstacles(Scenario& s, const GeneratorConfig& config, Rng& rng) {
  const MovingConfig& c = config.moving;
  const double hw = s.half_width(), hh = s.half_height();
  const Vec2 start{s.start.x, s.start.y};
  auto clear_of_zones = [&](Vec2 lo, Vec2 hi) {
    return distance_to_rectangle(start, lo, hi) > config.free_radius &&
           distance_to_rectangle(s.goal, lo, hi) > config.free_radius;
  };
  const double weights[4] = {c.linear_weight, c.waypoints_weight, c.random_walk_weight,
                             c.rotate_weight};
  const double total = weights[0] + weights[1] + weights[2] + weights[3];
  constexpr int kTries = 500;
  for (int added = 0; added < c.count; ++added) {
    bool placed = false;
    for (int attempt = 0; attempt < kTries && !placed; ++attempt) {
      double pick = rng.uniform(0.0, total);
      int type = 0;
      while (type < 3 && pick >= weights[type]) pick -= weights[type++];
      while (weights[type] <= 0.0) type = (type + 3) % 4;
      Obstacle o;
      if (type == 3) {
        // Revolving door: a thin box turning about its centre; its disc keeps off the zones.
        const double length = round_micro(rng.uniform(c.door_min, c.door_max));
        const double thickness = 0.08;
        const double reach = std::hypot(0.5 * length, 0.5 * thickness);
        if (hw - reach <= -(hw - reach) || hh - reach <= -(hh - reach)) continue;
        const Vec2 centre = round_micro(
            Vec2{rng.uniform(-hw + reach, hw - reach), rng.uniform(-hh + reach, hh - reach)});
        const Vec2 lo{centre.x - reach, centre.y - reach}, hi{centre.x + reach, centre.y + reach};
        if (!clear_of_zones(lo, hi)) continue;
        o = make_box(centre, length, thickness, round_micro(rng.uniform(-kPi, kPi)));
        o.motion.type = Motion::Type::kRotate;
        const double rate = rng.uniform(c.yaw_rate_min, c.yaw_rate_max);
        o.motion.yaw_rate = round_micro(rng.uniform(0.0, 1.0) < 0.5 ? -rate : rate);
      } else {
        // A circle moving inside a rectangular region of the arena.
        const double width = std::min(rng.uniform(c.region_min, c.region_max), 2.0 * hw);
        const double height = std::min(rng.uniform(c.region_min, c.region_max), 2.0 * hh);
        const Vec2 lo =
            round_micro(Vec2{rng.uniform(-hw, hw - width), rng.uniform(-hh, hh - height)});
        const Vec2 hi = round_micro(Vec2{lo.x + width, lo.y + height});
        const double radius = round_micro(rng.uniform(c.radius_min, c.radius_max));
        if (!(hi.x - lo.x > 2.0 * radius + 0.01 && hi.y - lo.y > 2.0 * radius + 0.01)) continue;
        if (hi.x > hw || hi.y > hh || !clear_of_zones(lo, hi)) continue;
        auto inside = [&] {
          return round_micro(Vec2{rng.uniform(lo.x + radius, hi.x - radius),
                                  rng.uniform(lo.y + radius, hi.y - radius)});
        };
        o = make_circle(inside(), radius);
        const double speed = rng.uniform(c.speed_min, c.speed_max);
        if (type == 0) {
          const double heading = rng.uniform(-kPi, kPi);
          o.motion.type = Motion::Type::kLinear;
          o.motion.velocity =
              round_micro(Vec2{speed * std::cos(heading), speed * std::sin(heading)});
          o.motion.has_region = true;
          o.motion.region_min = lo;
          o.motion.region_max = hi;
        } else if (type == 1) {
          o.motion.type = Motion::Type::kWaypoints;
          const int points = 1 + static_cast<int>(rng.below(3));
          for (int k = 0; k < points; ++k) o.motion.points.push_back(inside());
          o.motion.speed = round_micro(speed);
          o.motion.ping_pong = rng.uniform(0.0, 1.0) < 0.5;
          o.motion.pause = round_micro(rng.uniform(0.0, 1.0));
        } else {
          o.motion.type = Motion::Type::kRandomWalk;
          o.motion.speed_min = round_micro(c.speed_min);
          o.motion.speed_max = round_micro(speed);
          const double turn = rng.uniform(0.3, 1.5);
          o.motion.turn_rate_min = round_micro(-turn);
          o.motion.turn_rate_max = round_micro(turn);
          o.motion.change_interval = 1.0;
          o.motion.has_region = true;
          o.motion.region_min = lo;
          o.motion.region_max = hi;
        }
      }
      s.obstacles.push_back(o);
      try {
        validate_scenario(s);
        placed = true;
      } catch (const InputError&) {
        s.obstacles.pop_back();  // e.g. a zero-length waypoint path: draw again
      }
    }
    if (!placed) {
      throw InputError("generator: moving.count = " + std::to_string(c.count) + ": no room for " +
                       "moving obstacle " + std::to_string(added + 1) + " off the start and goal " +
                       "zones in " + std::to_string(kTries) + " tries (" + s.name + ")");
    }
  }
}

const char* difficulty_key(const std::string& family) {
  if (family == "cellular") return "cellular.fill_max";
  if (family == "clutter") return "clutter.density";
  if (family == "traps") return "traps.size_max";
  return "rooms.clutter_density";
}

double difficulty_value(const GeneratorConfig& c, const std::string& family) {
  if (family == "cellular") return c.cellular.fill_max;
  if (family == "clutter") return c.clutter.density;
  if (family == "traps") return c.traps.size_max;
  return c.rooms.clutter_density;
}

/// Sound rejection test: a flood fill over 5 cm cells whose centres keep a disc of
/// radius - cell half-diagonal free. Every free path of the full radius runs through such cells
/// (8-connected), so "not connected" proves the world unsolvable; "connected" is decided exactly.
bool may_be_solvable(const Scenario& s) {
  const double h = 0.05;
  const double radius = s.robot.radius - 0.5 * std::sqrt(2.0) * h;
  if (radius <= 0.0) return true;
  const int nx = static_cast<int>(std::ceil(s.arena_width / h));
  const int ny = static_cast<int>(std::ceil(s.arena_height / h));
  auto cell_of = [&](Vec2 p) {
    const int i = std::clamp(static_cast<int>((p.x + s.half_width()) / h), 0, nx - 1);
    const int j = std::clamp(static_cast<int>((p.y + s.half_height()) / h), 0, ny - 1);
    return j * nx + i;
  };
  std::vector<signed char> state(static_cast<std::size_t>(nx) * ny, -1);  // -1 unknown
  auto free_cell = [&](int index) {
    if (state[index] < 0) {
      const Vec2 p{-s.half_width() + (index % nx + 0.5) * h,
                   -s.half_height() + (index / nx + 0.5) * h};
      state[index] = disc_in_collision(s, p, radius, 0.0) ? 0 : 1;
    }
    return state[index] == 1;
  };
  const int from = cell_of({s.start.x, s.start.y});
  const int to = cell_of(s.goal);
  if (!free_cell(from) || !free_cell(to)) return true;  // let the exact test decide
  std::vector<char> seen(state.size(), 0);
  std::deque<int> queue{from};
  seen[from] = 1;
  while (!queue.empty()) {
    const int c = queue.front();
    queue.pop_front();
    if (c == to) return true;
    const int i = c % nx, j = c / nx;
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        const int a = i + di, b = j + dj;
        if (a < 0 || a >= nx || b < 0 || b >= ny) continue;
        const int n = b * nx + a;
        if (seen[n] || !free_cell(n)) continue;
        seen[n] = 1;
        queue.push_back(n);
      }
    }
  }
  return false;
}

std::string world_name(const std::string& family, std::uint64_t seed) {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%06llu", static_cast<unsigned long long>(seed));
  return family + "-" + digits;
}

WorldStats stats_with_path(const Scenario& s, const ShortestPath& path) {
  WorldStats w;
  w.obstacles = static_cast<int>(s.obstacles.size());
  w.solvable = path.found;
  w.straight_line = std::hypot(s.goal.x - s.start.x, s.goal.y - s.start.y);
  w.shortest_path = path.found ? path.length : std::numeric_limits<double>::infinity();
  w.ratio = w.straight_line > 0.0 ? w.shortest_path / w.straight_line : 1.0;

  // Narrowest free chord across the path, every 5 cm.
  double narrowest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 1; k < path.points.size(); ++k) {
    const Vec2 a = path.points[k - 1], b = path.points[k];
    const double length = norm(b - a);
    if (length <= 0.0) continue;
    const Vec2 dir = (1.0 / length) * (b - a);
    const Vec2 normal{-dir.y, dir.x};
    const int samples = std::max(1, static_cast<int>(std::ceil(length / 0.05)));
    for (int i = 0; i < samples; ++i) {
      const Vec2 p = a + (length * i / samples) * dir;
      const double chord =
          cast_ray(s, p, normal, 0.0, 10.0) + cast_ray(s, p, Vec2{-normal.x, -normal.y}, 0.0, 10.0);
      narrowest = std::min(narrowest, chord);
    }
  }
  w.narrowest = path.found ? narrowest : 0.0;

  // Occupied fraction on a 5 cm grid of sample points.
  const double h = 0.05;
  const int nx = std::max(1, static_cast<int>(std::round(s.arena_width / h)));
  const int ny = std::max(1, static_cast<int>(std::round(s.arena_height / h)));
  long occupied = 0;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const Vec2 p{-s.half_width() + (i + 0.5) * s.arena_width / nx,
                   -s.half_height() + (j + 0.5) * s.arena_height / ny};
      occupied += disc_in_collision(s, p, 0.0, 0.0) ? 1 : 0;
    }
  }
  w.density = static_cast<double>(occupied) / (static_cast<double>(nx) * ny);
  return w;
}

}  // namespace

const std::vector<std::string>& world_families() {
  static const std::vector<std::string> families{"cellular", "clutter", "traps", "rooms"};
  return families;
}

void validate_generator_config(const GeneratorConfig& g, const std::string& source) {
  const auto& families = world_families();
  if (g.family != "mixed" &&
      std::find(families.begin(), families.end(), g.family) == families.end()) {
    throw InputError(source + ": key 'family' = '" + g.family +
                     "': unknown family (expected cellular, clutter, traps, rooms or mixed)");
  }
  require_range(source, "max_tries", g.max_tries, 1, 100000);
  const double r = g.robot.radius;
  require_positive(source, "robot.radius", r, 10.0);
  if (!(g.free_radius >= r && g.free_radius <= 10.0)) {
    bad(source, "free_radius", g.free_radius, "must be in [robot.radius, 10]");
  }
  require_positive(source, "time_factor", g.time_factor, 1000.0);
  require_range(source, "min_steps", g.min_steps, 1, 1e9);
  if (!(g.robot.v_max > 0.0)) bad(source, "robot.v_max", g.robot.v_max, "must be > 0");

  const CellularConfig& c = g.cellular;
  require_positive(source, "cellular.cell_size", c.cell_size, 5.0);
  require_range(source, "cellular.columns", c.columns, 1, 1000);
  require_range(source, "cellular.rows", c.rows, 1, 1000);
  require_range(source, "cellular.fill_min", c.fill_min, 0.0, 1.0);
  require_range(source, "cellular.fill_max", c.fill_max, c.fill_min, 1.0);
  require_range(source, "cellular.smooth_min", c.smooth_min, 0, 20);
  require_range(source, "cellular.smooth_max", c.smooth_max, c.smooth_min, 20);
  require_range(source, "cellular.margin", c.margin, 2.0 * (g.free_radius + 0.05), 100.0);
  if (c.rows * c.cell_size < 2.0 * (g.free_radius + 0.05)) {
    bad(source, "cellular.rows", c.rows, "the grid is too narrow for the free zones");
  }

  const ClutterConfig& k = g.clutter;
  require_range(source, "clutter.width", k.width, 4.0 * (g.free_radius + 0.05), 1000.0);
  require_range(source, "clutter.height", k.height, 2.0 * (g.free_radius + 0.05), 1000.0);
  require_range(source, "clutter.density", k.density, 0.0, 0.6);
  require_positive(source, "clutter.size_min", k.size_min, 100.0);
  require_range(source, "clutter.size_max", k.size_max, k.size_min, 100.0);
  for (const auto& [key, value] : {std::pair{"clutter.circle_weight", k.circle_weight},
                                   {"clutter.box_weight", k.box_weight},
                                   {"clutter.convex_weight", k.convex_weight},
                                   {"clutter.concave_weight", k.concave_weight}}) {
    require_range(source, key, value, 0.0, 1e6);
  }
  if (!(k.circle_weight + k.box_weight + k.convex_weight + k.concave_weight > 0.0)) {
    bad(source, "clutter.circle_weight", k.circle_weight, "the shape weights must not all be 0");
  }

  const TrapsConfig& t = g.traps;
  require_range(source, "traps.width", t.width, 4.0 * (g.free_radius + 0.05), 1000.0);
  require_range(source, "traps.height", t.height, 2.0 * (g.free_radius + 0.05), 1000.0);
  require_range(source, "traps.count_min", t.count_min, 0, 50);
  require_range(source, "traps.count_max", t.count_max, t.count_min, 50);
  require_positive(source, "traps.size_min", t.size_min, 100.0);
  require_range(source, "traps.size_max", t.size_max, t.size_min, 100.0);
  require_positive(source, "traps.wall_thickness", t.wall_thickness, 10.0);
  require_range(source, "traps.opening_min", t.opening_min, 2.0 * r, 100.0);
  require_range(source, "traps.opening_max", t.opening_max, t.opening_min, 100.0);
  require_range(source, "traps.clutter_density", t.clutter_density, 0.0, 0.6);

  const RoomsConfig& m = g.rooms;
  require_range(source, "rooms.width", m.width, 2.0 * (g.free_radius + 0.05), 1000.0);
  require_range(source, "rooms.height", m.height, 2.0 * (g.free_radius + 0.05), 1000.0);
  require_range(source, "rooms.columns_min", m.columns_min, 1, 20);
  require_range(source, "rooms.columns_max", m.columns_max, m.columns_min, 20);
  require_range(source, "rooms.rows_min", m.rows_min, 1, 20);
  require_range(source, "rooms.rows_max", m.rows_max, m.rows_min, 20);
  if (m.columns_max * m.rows_max < 2) {
    bad(source, "rooms.columns_max", m.columns_max, "needs at least two rooms (columns x rows)");
  }
  require_positive(source, "rooms.wall_thickness", m.wall_thickness, 10.0);
  require_range(source, "rooms.door_min", m.door_min, 2.0 * r, 100.0);
  require_range(source, "rooms.door_max", m.door_max, m.door_min, 100.0);
  require_range(source, "rooms.extra_door_probability", m.extra_door_probability, 0.0, 1.0);
  require_range(source, "rooms.clutter_density", m.clutter_density, 0.0, 0.6);

  const MovingConfig& v = g.moving;
  require_range(source, "moving.count", v.count, 0, 1000);
  require_range(source, "moving.speed_min", v.speed_min, 0.0, 10.0);
  require_range(source, "moving.speed_max", v.speed_max, v.speed_min, 10.0);
  require_positive(source, "moving.radius_min", v.radius_min, 10.0);
  require_range(source, "moving.radius_max", v.radius_max, v.radius_min, 10.0);
  require_positive(source, "moving.region_min", v.region_min, 1000.0);
  require_range(source, "moving.region_max", v.region_max, v.region_min, 1000.0);
  if (!(v.region_min > 2.0 * v.radius_max)) {
    bad(source, "moving.region_min", v.region_min, "must be larger than 2 * moving.radius_max");
  }
  require_positive(source, "moving.door_min", v.door_min, 100.0);
  require_range(source, "moving.door_max", v.door_max, v.door_min, 100.0);
  require_range(source, "moving.yaw_rate_min", v.yaw_rate_min, 0.0, 20.0);
  require_range(source, "moving.yaw_rate_max", v.yaw_rate_max, v.yaw_rate_min, 20.0);
  if (v.yaw_rate_max * 0.5 * std::hypot(v.door_max, 0.08) > 10.0) {
    bad(source, "moving.yaw_rate_max", v.yaw_rate_max, "the door's tips would exceed 10 m/s");
  }
  for (const auto& [key, value] : {std::pair{"moving.linear_weight", v.linear_weight},
                                   {"moving.waypoints_weight", v.waypoints_weight},
                                   {"moving.random_walk_weight", v.random_walk_weight},
                                   {"moving.rotate_weight", v.rotate_weight}}) {
    require_range(source, key, value, 0.0, 1e6);
  }
  if (!(v.linear_weight + v.waypoints_weight + v.random_walk_weight + v.rotate_weight > 0.0)) {
    bad(source, "moving.linear_weight", v.linear_weight, "the motion weights must not all be 0");
  }
  // Every room must hold a free zone and a door.
  const double room_w = m.width / m.columns_max * 0.7, room_h = m.height / m.rows_max * 0.7;
  if (room_w < 2.0 * (g.free_radius + m.wall_thickness) || room_w < m.door_max + 0.3) {
    bad(source, "rooms.columns_max", m.columns_max, "rooms would be too narrow for the free zone");
  }
  if (room_h < 2.0 * (g.free_radius + m.wall_thickness) || room_h < m.door_max + 0.3) {
    bad(source, "rooms.rows_max", m.rows_max, "rooms would be too short for the free zone");
  }
}

void set_generator_parameter(GeneratorConfig& config, const std::string& assignment) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("option --set: expected KEY=VALUE (e.g. clutter.density=0.2), got '" +
                     assignment + "'");
  }
  const std::string key = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  if (value.empty() || value.find_first_of("\n{}[]:#,&*!|>'\"%@`") != std::string::npos) {
    throw InputError("option --set " + key + ": bad value '" + value + "'");
  }
  // Dotted key -> nested YAML mapping; the config reader rejects unknown keys and bad values.
  std::string yaml, indent;
  std::size_t begin = 0;
  while (true) {
    const std::size_t dot = key.find('.', begin);
    const std::string part =
        key.substr(begin, dot == std::string::npos ? std::string::npos : dot - begin);
    if (part.empty()) throw InputError("option --set: bad key '" + key + "'");
    if (dot == std::string::npos) {
      yaml += indent + part + ": " + value + "\n";
      break;
    }
    yaml += indent + part + ":\n";
    indent += "  ";
    begin = dot + 1;
  }
  config = config_from_yaml_text(yaml, "option --set " + assignment, config);
}

std::string drawn_family(const GeneratorConfig& config, std::uint64_t seed) {
  if (config.family != "mixed") return config.family;
  Rng pick(seed ^ 0x6d69786564ULL);  // "mixed": a stream of its own, apart from the world draws
  return world_families()[pick.below(world_families().size())];
}

namespace {

Scenario generate(const GeneratorConfig& config, std::uint64_t seed, WorldStats* stats) {
  validate_generator_config(config, "generator");
  const std::string family = drawn_family(config, seed);
  Rng master(seed);
  for (int attempt = 0; attempt < config.max_tries; ++attempt) {
    // Each try draws from its own stream, split from the seed's.
    Rng rng = master.split();
    Draft d;
    d.free_radius = config.free_radius;
    Scenario& s = d.scenario;
    s.name = world_name(config.family, seed);
    s.source = "generator " + s.name;
    s.robot = config.robot;
    s.lidar = config.lidar;
    s.sim = config.sim;
    if (family == "cellular") {
      draw_cellular(d, config.cellular, rng);
    } else if (family == "clutter") {
      draw_clutter(d, config.clutter, rng);
    } else if (family == "traps") {
      draw_traps(d, config.traps, rng);
    } else {
      draw_rooms(d, config.rooms, rng);
    }
    validate_scenario(s);
    s.compile();
    if (!may_be_solvable(s)) continue;
    const ShortestPathGraph graph(s, s.robot.radius, 0.0);
    const ShortestPath path = graph.find({s.start.x, s.start.y}, s.goal);
    if (!path.found) continue;
    // Enough steps for time_factor times the shortest path at full speed.
    const double steps = config.time_factor * path.length / (s.robot.v_max * s.sim.dt);
    s.max_steps = std::max(config.min_steps, static_cast<int>(std::ceil(steps)));
    if (stats != nullptr) *stats = stats_with_path(s, path);
    if (config.moving.count > 0) {
      // Moving obstacles from a stream of their own ("moving"), after the static world.
      Rng moving(seed ^ 0x6d6f76696e67ULL);
      add_moving_obstacles(s, config, moving);
      s.compile();
      if (stats != nullptr) stats->obstacles = static_cast<int>(s.obstacles.size());
    }
    return s;
  }
  const std::string key = difficulty_key(family);
  throw InputError("generator: " + key + " = " + number(difficulty_value(config, family)) +
                   ": no solvable world in " + std::to_string(config.max_tries) +
                   " tries (family " + family + ", seed " + std::to_string(seed) + ")");
}

}  // namespace

Scenario generate_world(const GeneratorConfig& config, std::uint64_t seed) {
  return generate(config, seed, nullptr);
}

Scenario generate_world(const GeneratorConfig& config, std::uint64_t seed, WorldStats& stats) {
  return generate(config, seed, &stats);
}

WorldStats world_stats(const Scenario& scenario) {
  const ShortestPathGraph graph(scenario, scenario.robot.radius, 0.0);
  return stats_with_path(scenario, graph.find({scenario.start.x, scenario.start.y}, scenario.goal));
}

}  // namespace sacnav
