#include "sacnav/env/nav_env.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "sacnav/env/distance_field.hpp"

namespace sacnav {

const char* outcome_name(Outcome outcome) {
  switch (outcome) {
    case Outcome::kRunning:
      return "running";
    case Outcome::kGoal:
      return "goal";
    case Outcome::kCollision:
      return "collision";
    case Outcome::kTimeout:
      return "timeout";
  }
  return "unknown";
}

void validate_env_config(const EnvConfig& c, const std::string& source) {
  auto bad = [&](const std::string& key, const std::string& what, double value) {
    throw InputError(source + ": key '" + key + "': " + what + ", got " + std::to_string(value));
  };
  const RewardConfig& r = c.reward;
  if (!(r.goal_tolerance > 0.0)) bad("env.reward.goal_tolerance", "must be > 0", r.goal_tolerance);
  if (!(r.obstacle_threshold >= 0.0)) {
    bad("env.reward.obstacle_threshold", "must be >= 0", r.obstacle_threshold);
  }
  if (!(r.heading_window_deg >= 0.0 && r.heading_window_deg <= 180.0)) {
    bad("env.reward.heading_window_deg", "must be in [0, 180]", r.heading_window_deg);
  }
  if (!(c.min_separation >= 0.0)) bad("env.min_separation", "must be >= 0", c.min_separation);
  if (!(c.sample_clearance >= 0.0)) bad("env.sample_clearance", "must be >= 0", c.sample_clearance);
  if (c.max_steps < 0) bad("env.max_steps", "must be >= 0 (0 = the scenario's)", c.max_steps);
  if (!(c.fixed_pair_probability >= 0.0 && c.fixed_pair_probability <= 1.0)) {
    bad("env.fixed_pair_probability", "must be in [0, 1]", c.fixed_pair_probability);
  }
  if (!(r.geodesic_cell >= 0.01 && r.geodesic_cell <= 1.0)) {
    bad("env.reward.geodesic_cell", "must be in [0.01, 1] m", r.geodesic_cell);
  }
  if (!(c.plan_probability >= 0.0 && c.plan_probability <= 1.0)) {
    bad("env.plan_probability", "must be in [0, 1]", c.plan_probability);
  }
  if (!(c.plan_lookahead > 0.0 && c.plan_lookahead <= 20.0)) {
    bad("env.plan_lookahead", "must be in (0, 20] m", c.plan_lookahead);
  }
  if (!(c.plan_clearance >= 0.0 && c.plan_clearance <= 1.0)) {
    bad("env.plan_clearance", "must be in [0, 1] m", c.plan_clearance);
  }
  validate_observation_config(c.observation, source);
}

void normalize_observation(const Observation& obs, double range_max, double distance_scale,
                           float* out) {
  const std::size_t n = obs.ranges.size();
  const double inv_range = 1.0 / range_max;
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = static_cast<float>(std::clamp(obs.ranges[i] * inv_range, 0.0, 1.0));
  }
  out[n] = static_cast<float>(obs.goal_angle / kPi);
  out[n + 1] = static_cast<float>(std::clamp(obs.goal_distance / distance_scale, 0.0, 1.0));
}

NavEnv::NavEnv(std::shared_ptr<const Scenario> scenario, EnvConfig config) : config_(config) {
  SACNAV_DEMAND(scenario != nullptr);
  validate_env_config(config_, "env config");
  adopt_scenario(std::move(scenario));
  reset(0);
}

NavEnv::~NavEnv() = default;
NavEnv::NavEnv(NavEnv&&) noexcept = default;
NavEnv& NavEnv::operator=(NavEnv&&) noexcept = default;

void NavEnv::set_scenario(std::shared_ptr<const Scenario> scenario) {
  SACNAV_DEMAND(scenario != nullptr);
  adopt_scenario(std::move(scenario));
}

void NavEnv::adopt_scenario(std::shared_ptr<const Scenario> scenario) {
  // The preset's sensor: a private copy of the scene where it differs from the scene's lidar.
  const LidarConfig lidar = observation_lidar(config_.observation, scenario->lidar);
  if (lidar.beams != scenario->lidar.beams ||
      lidar.angle_min_deg != scenario->lidar.angle_min_deg ||
      lidar.angle_max_deg != scenario->lidar.angle_max_deg ||
      lidar.range_max != scenario->lidar.range_max) {
    auto copy = std::make_shared<Scenario>(*scenario);
    apply_observation_sensor(config_.observation, *copy);
    scenario = std::move(copy);
  }
  const int rays = static_cast<int>(scenario->geometry.beam_cos.size());
  const bool same_encoder = encoder_.size() > 0 && scenario_ &&
                            static_cast<int>(scenario_->geometry.beam_cos.size()) == rays &&
                            scenario_->lidar.range_max == scenario->lidar.range_max &&
                            (config_.observation.distance_scale > 0.0 ||
                             (scenario_->arena_width == scenario->arena_width &&
                              scenario_->arena_height == scenario->arena_height));
  scenario_ = std::move(scenario);
  max_steps_ = config_.max_steps > 0 ? config_.max_steps : scenario_->max_steps;
  obs_.ranges.assign(static_cast<std::size_t>(rays), 0.0);
  start_ = scenario_->start;
  goal_ = scenario_->goal;
  if (!same_encoder) {
    encoder_ = ObservationEncoder(config_.observation, rays, scenario_->lidar.range_max,
                                  std::hypot(scenario_->arena_width, scenario_->arena_height),
                                  scenario_->robot);
  }
}

bool NavEnv::uses_field() const {
  return config_.reward.preset == RewardPreset::kGeodesic ||
         (config_.require_reachable && config_.start_goal == StartGoalMode::kSampled);
}

double NavEnv::goal_potential(Vec2 p) const {
  if (field_ && field_scenario_ == scenario_.get()) return field_->distance(p);
  return norm(goal_ - p);
}

const Observation& NavEnv::reset(std::uint64_t seed) {
  rng_.reseed(seed);
  return reset();
}

void NavEnv::sample_start_goal() {
  const Scenario& s = *scenario_;
  const double margin = s.robot.radius + config_.sample_clearance;
  const double hw = s.half_width() - margin;
  const double hh = s.half_height() - margin;
  // Rejection sampling: uniform over the arena, kept if free (with the clearance) of every
  // obstacle present at time 0 (start) or ever (goal), and at least min_separation apart.
  constexpr int kAttempts = 10000;
  if (config_.fixed_pair_probability > 0.0 &&
      rng_.uniform(0.0, 1.0) < config_.fixed_pair_probability) {
    start_ = s.start;
    goal_ = s.goal;
    return;
  }
  auto free_at = [&](Vec2 p, bool ever) {
    if (ever) {
      for (const Obstacle& o : s.obstacles) {
        const bool touch = o.kind == Obstacle::Kind::kCircle
                               ? disc_touches_circle(p, margin, o.circle)
                               : disc_touches_polygon(p, margin, o.polygon);
        if (touch) return false;
      }
      return true;
    }
    return !disc_in_collision(s, p, margin, 0.0);
  };
  if (config_.require_reachable) {
    // Goal first (one field propagation per goal), then starts that reach it.
    constexpr int kGoals = 50, kStartsPerGoal = 200;
    for (int g = 0; g < kGoals; ++g) {
      const Vec2 goal{rng_.uniform(-hw, hw), rng_.uniform(-hh, hh)};
      if (!free_at(goal, true)) continue;
      field_->set_goal(goal);
      for (int attempt = 0; attempt < kStartsPerGoal; ++attempt) {
        const Vec2 start{rng_.uniform(-hw, hw), rng_.uniform(-hh, hh)};
        if (norm(goal - start) < config_.min_separation) continue;
        if (!free_at(start, false) || !field_->reachable(start)) continue;
        start_ = {start.x, start.y, rng_.uniform(-kPi, kPi)};
        goal_ = goal;
        return;
      }
    }
    throw InputError(s.source + ": cannot sample a reachable start/goal pair with min_separation " +
                     std::to_string(config_.min_separation) + " m in " +
                     std::to_string(kGoals * kStartsPerGoal) + " attempts");
  }
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    const Vec2 start{rng_.uniform(-hw, hw), rng_.uniform(-hh, hh)};
    const Vec2 goal{rng_.uniform(-hw, hw), rng_.uniform(-hh, hh)};
    const double yaw = rng_.uniform(-kPi, kPi);
    if (norm(goal - start) < config_.min_separation) continue;
    if (!free_at(start, false) || !free_at(goal, true)) continue;
    start_ = {start.x, start.y, yaw};
    goal_ = goal;
    return;
  }
  throw InputError(s.source + ": cannot sample a free start/goal pair with min_separation " +
                   std::to_string(config_.min_separation) + " m and clearance " +
                   std::to_string(config_.sample_clearance) + " m in " + std::to_string(kAttempts) +
                   " attempts (impossible scenario for start_goal: sampled)");
}

const Observation& NavEnv::reset() {
  plan_.clear();
  explored_active_ = false;
  replan_ = nullptr;
  replans_ = 0;
  // The distance field of this world (robot radius inflated), rebuilt only when the world changes.
  if (uses_field() && field_scenario_ != scenario_.get()) {
    field_ = std::make_unique<GeodesicField>(*scenario_, scenario_->robot.radius,
                                             config_.reward.geodesic_cell);
    field_scenario_ = scenario_.get();
  }
  if (config_.start_goal == StartGoalMode::kSampled) {
    sample_start_goal();
  } else {
    start_ = scenario_->start;
    goal_ = scenario_->goal;
  }
  if (field_ && field_scenario_ == scenario_.get()) field_->set_goal(goal_);
  reset_state(*scenario_, state_, start_, rng_);
  update_observation();
  encoder_.reset();
  encoder_.push(obs_, Action{});
  previous_distance_ = config_.reward.preset == RewardPreset::kGeodesic
                           ? goal_potential({state_.pose.x, state_.pose.y})
                           : goal_distance_;
  return obs_;
}

void NavEnv::set_global_plan(const std::vector<Vec2>& points, double lookahead,
                             double min_lookahead, PlanSight sight) {
  explored_active_ = false;
  replan_ = nullptr;
  plan_.set_plan(points);
  follow_plan(lookahead, min_lookahead, sight);
}

namespace {
// Metres between the points the known-map progress watch measures from (its plans have long
// straight segments; the nearest point is then within 2.5 cm of the nearest point of the path).
constexpr double kWatchSpacing = 0.05;
}  // namespace

void NavEnv::watch_global_plan(int stuck_steps, Replanner replan) {
  SACNAV_DEMAND(plan_.active() && !explored_active_);
  plan_stuck_steps_ = stuck_steps;
  replan_ = stuck_steps > 0 ? std::move(replan) : nullptr;
  plan_progress_.set_plan(plan_.points(), kWatchSpacing);
}

void NavEnv::follow_plan(double lookahead, double min_lookahead, PlanSight sight) {
  SACNAV_DEMAND(lookahead > 0.0 && min_lookahead >= 0.0);
  plan_lookahead_ = lookahead;
  plan_min_lookahead_ = std::min(min_lookahead, lookahead);
  plan_sight_ = sight;
  hit_x_.resize(state_.ranges.size());
  hit_y_.resize(state_.ranges.size());
  // The episode's first observation now shows the sub-goal.
  update_observation(explored_active_ ? update_explored_plan() : -1);
  encoder_.reset();
  encoder_.push(obs_, Action{});
}

void NavEnv::set_explored_plan(const ExploredPlanConfig& planner, double lookahead,
                               double min_lookahead, PlanSight sight, bool known_static_map) {
  const Scenario& s = *scenario_;
  if (!explored_ || !explored_->made_for(s.arena_width, s.arena_height, s.robot.radius, planner)) {
    explored_ =
        std::make_unique<ExploredPlanner>(s.arena_width, s.arena_height, s.robot.radius, planner);
  }
  explored_->reset(goal_);
  if (known_static_map) explored_->mark_static(s);
  explored_active_ = true;
  replan_ = nullptr;
  follow_plan(lookahead, min_lookahead, sight);
}

int NavEnv::scan_hits() {
  const SceneGeometry& g = scenario_->geometry;
  return scan_hit_points(state_.pose, state_.ranges.data(), g.beam_cos.data(), g.beam_sin.data(),
                         static_cast<int>(state_.ranges.size()), scenario_->lidar.range_max,
                         hit_x_.data(), hit_y_.data());
}

int NavEnv::update_explored_plan() {
  const int hits = scan_hits();
  if (!explored_->observe(hit_x_.data(), hit_y_.data(), hits, {state_.pose.x, state_.pose.y})) {
    return hits;
  }
  if (explored_->plan({state_.pose.x, state_.pose.y}, explored_path_)) {
    plan_.set_plan(explored_path_);
  } else {
    plan_.clear();
  }
  return hits;
}

void NavEnv::update_observation(int hits) {
  std::copy(state_.ranges.begin(), state_.ranges.end(), obs_.ranges.begin());
  const Vec2 to_goal{goal_.x - state_.pose.x, goal_.y - state_.pose.y};
  goal_distance_ = norm(to_goal);
  if (plan_.active()) {
    // The policy sees the sub-goal on the global plan.
    const double lookahead =
        plan_min_lookahead_ > 0.0
            ? std::max(plan_min_lookahead_,
                       plan_lookahead_ * std::abs(state_.v) / scenario_->robot.v_max)
            : plan_lookahead_;
    const Vec2 p{state_.pose.x, state_.pose.y};
    Vec2 target;
    if (plan_sight_.margin >= 0.0) {
      if (hits < 0) hits = scan_hits();
      target = plan_.subgoal_in_sight(p, lookahead, hit_x_.data(), hit_y_.data(), hits,
                                      scenario_->robot.radius, plan_sight_);
    } else {
      target = plan_.subgoal(p, lookahead);
    }
    const Vec2 to_target{target.x - state_.pose.x, target.y - state_.pose.y};
    obs_.goal_distance = norm(to_target);
    obs_.goal_angle = wrap_angle(std::atan2(to_target.y, to_target.x) - state_.pose.yaw);
    return;
  }
  obs_.goal_distance = goal_distance_;
  obs_.goal_angle = wrap_angle(std::atan2(to_goal.y, to_goal.x) - state_.pose.yaw);
}

StepResult NavEnv::step(Action action) {
  sacnav::step(*scenario_, state_, action, rng_);
  if (replan_) {
    const Vec2 robot{state_.pose.x, state_.pose.y};
    Vec2 ahead;
    if (plan_progress_.stalled(robot, plan_stuck_steps_, ahead) &&
        replan_(robot, ahead, replan_path_) && !replan_path_.empty()) {
      plan_.set_plan(replan_path_);
      plan_progress_.set_plan(plan_.points(), kWatchSpacing);
      ++replans_;
    }
  }
  update_observation(explored_active_ ? update_explored_plan() : -1);
  encoder_.push(obs_, Action{state_.omega, state_.v});
  const RewardConfig& r = config_.reward;
  StepResult result;

  // Termination: goal (within c_d), collision (contact, or a reading below c_o), timeout.
  double min_range = scenario_->lidar.range_max;
  for (double d : obs_.ranges) min_range = std::min(min_range, d);
  if (goal_distance_ < r.goal_tolerance && !state_.collided) {
    result.outcome = Outcome::kGoal;
  } else if (state_.collided || min_range < r.obstacle_threshold) {
    result.outcome = Outcome::kCollision;
  } else if (state_.steps >= max_steps_) {
    result.outcome = Outcome::kTimeout;
  }
  result.terminated = result.outcome == Outcome::kGoal || result.outcome == Outcome::kCollision;
  result.truncated = result.outcome == Outcome::kTimeout;

  // Reward.
  double terminal = 0.0;
  if (result.outcome == Outcome::kGoal) terminal = r.goal_reward;
  if (result.outcome == Outcome::kCollision) terminal = r.collision_reward;
  if (r.preset == RewardPreset::kPaper) {
    const double window = r.heading_window_deg * kPi / 180.0;
    const double heading =
        std::abs(obs_.goal_angle) <= window ? r.heading_reward : -r.heading_reward;
    result.reward = terminal + heading;
  } else {
    // Potential-based shaping on the Euclidean (progress) or geodesic distance to the goal.
    const double distance = r.preset == RewardPreset::kGeodesic
                                ? goal_potential({state_.pose.x, state_.pose.y})
                                : goal_distance_;
    result.reward = terminal + r.progress_gain * (previous_distance_ - distance) - r.step_cost;
    previous_distance_ = distance;
    return result;
  }
  previous_distance_ = goal_distance_;
  return result;
}

}  // namespace sacnav
