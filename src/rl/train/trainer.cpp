#include "sacnav/rl/trainer.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <deque>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "rl/binary_io.hpp"
#include "sacnav/env/scenario_paths.hpp"
#include "sacnav/rl/mlp_policy.hpp"
#include "sacnav/sim/scenario.hpp"

namespace sacnav {

// ---------------------------------------------------------------------------------------------
// Environments.

namespace {
constexpr double kPendulumPi = 3.14159265358979323846;
// Python's ((x + pi) % (2 pi)) - pi: the remainder takes the divisor's sign.
double angle_normalize(double x) {
  double r = std::fmod(x + kPendulumPi, 2.0 * kPendulumPi);
  if (r < 0.0) r += 2.0 * kPendulumPi;
  return r - kPendulumPi;
}
}  // namespace

void PendulumEnv::reset() {
  theta_ = rng_.uniform(-kPendulumPi, kPendulumPi);
  theta_dot_ = rng_.uniform(-1.0, 1.0);
  steps_ = 0;
}

void PendulumEnv::observe(float* out) const {
  out[0] = static_cast<float>(std::cos(theta_));
  out[1] = static_cast<float>(std::sin(theta_));
  out[2] = static_cast<float>(theta_dot_);
}

TrainingEnv::Step PendulumEnv::step(const float* action) {
  // Gymnasium's Pendulum-v1 (classic_control/pendulum.py), cost from the state before the step.
  constexpr double g = 10.0, m = 1.0, l = 1.0, dt = 0.05, max_speed = 8.0, max_torque = 2.0;
  const double u = std::clamp(static_cast<double>(action[0]) * max_torque, -max_torque, max_torque);
  const double th = angle_normalize(theta_);
  const double cost = th * th + 0.1 * theta_dot_ * theta_dot_ + 0.001 * u * u;
  double new_dot =
      theta_dot_ + (3.0 * g / (2.0 * l) * std::sin(theta_) + 3.0 / (m * l * l) * u) * dt;
  new_dot = std::clamp(new_dot, -max_speed, max_speed);
  theta_ = theta_ + new_dot * dt;
  theta_dot_ = new_dot;
  ++steps_;
  Step s;
  s.reward = -cost;
  s.truncated = steps_ >= 200;
  s.outcome = s.truncated ? "timeout" : "running";
  return s;
}

NavTrainingEnv::NavTrainingEnv(std::shared_ptr<const Scenario> scenario, const EnvConfig& config,
                               std::uint64_t seed)
    : env_(std::move(scenario), config) {
  env_.rng().reseed(seed);
}

NavTrainingEnv::NavTrainingEnv(std::vector<std::shared_ptr<const Scenario>> worlds,
                               const EnvConfig& config, std::uint64_t seed)
    : worlds_(std::move(worlds)), env_(worlds_.at(0), config) {
  env_.rng().reseed(seed);
}

void NavTrainingEnv::reset() {
  // One world: the env's stream is exactly the single-scene trainer's.
  if (worlds_.size() > 1) env_.set_scenario(worlds_[env_.rng().below(worlds_.size())]);
  env_.reset();
}

std::vector<std::shared_ptr<const Scenario>> load_training_worlds(const TrainConfig& config) {
  std::vector<std::shared_ptr<const Scenario>> worlds;
  auto add = [&](Scenario scenario) {
    apply_observation_sensor(config.nav.observation, scenario);
    worlds.push_back(std::make_shared<const Scenario>(std::move(scenario)));
  };
  std::string list = config.scenario;
  if (!config.worlds.paths.empty()) list += (list.empty() ? "" : ",") + config.worlds.paths;
  if (!list.empty()) {
    for (const std::string& path : expand_scenario_paths(list, "scenario")) {
      add(load_scenario(path));
    }
  }
  for (int i = 0; i < config.worlds.count; ++i) {
    add(generate_world(config.worlds.generator,
                       static_cast<std::uint64_t>(config.worlds.seed_begin + i)));
  }
  if (worlds.empty()) throw InputError("scenario: env nav needs a scenario or worlds.count > 0");
  return worlds;
}

TrainingEnv::Step NavTrainingEnv::step(const float* action) {
  const RobotConfig& robot = env_.scenario().robot;
  auto scale = [](float a, double lo, double hi) {
    return lo + 0.5 * (static_cast<double>(a) + 1.0) * (hi - lo);
  };
  Action command;
  command.omega = scale(action[0], robot.omega_min, robot.omega_max);
  command.v = scale(action[1], robot.v_min, robot.v_max);
  const StepResult r = env_.step(command);
  Step s;
  s.reward = r.reward;
  s.terminated = r.terminated;
  s.truncated = r.truncated;
  s.outcome = outcome_name(r.outcome);
  s.success = r.outcome == Outcome::kGoal;
  return s;
}

// ---------------------------------------------------------------------------------------------
// Uniform replay.

namespace {

class UniformReplay : public ExperienceReplay {
 public:
  UniformReplay(int obs_dim, int action_dim, std::int64_t capacity)
      : buffer_(obs_dim, action_dim, capacity) {}
  void add(const float* obs, const float* action, float reward, const float* next_obs,
           bool terminal) override {
    buffer_.add(obs, action, reward, next_obs, terminal);
  }
  std::int64_t size() const override { return buffer_.size(); }
  void sample(Batch& batch, Rng& rng, double) override {
    buffer_.sample_uniform(batch, rng);
    std::fill(batch.weight.begin(), batch.weight.end(), 1.0f);
  }
  void save(std::vector<char>& out) const override { buffer_.save(out); }
  void load(const char* data, std::size_t length, const std::string& source) override {
    buffer_.load(data, length, source);
  }

 private:
  ReplayBuffer buffer_;
};

}  // namespace

std::unique_ptr<ExperienceReplay> make_uniform_replay(int obs_dim, int action_dim,
                                                      std::int64_t capacity) {
  return std::make_unique<UniformReplay>(obs_dim, action_dim, capacity);
}

// ---------------------------------------------------------------------------------------------
// Configuration.

const std::vector<std::string>& algorithm_names() {
  static const std::vector<std::string> names{"sac", "per-sac", "ep-per-sac"};
  return names;
}

void validate_train_config(const TrainConfig& c, const std::string& source) {
  auto bad = [&](const std::string& key, const std::string& value, const std::string& why) {
    throw InputError(source + ": " + key + " = " + value + ": " + why);
  };
  const auto& algos = algorithm_names();
  if (std::find(algos.begin(), algos.end(), c.algo) == algos.end()) {
    std::string allowed;
    for (const std::string& a : algos) allowed += (allowed.empty() ? "" : ", ") + a;
    bad("algo", "'" + c.algo + "'", "unknown algorithm (allowed: " + allowed + ")");
  }
  if (c.env != "nav" && c.env != "pendulum") bad("env", "'" + c.env + "'", "allowed: nav, pendulum");
  if (c.env == "nav" && c.scenario.empty() && c.worlds.paths.empty() && c.worlds.count == 0) {
    bad("scenario", "''", "env nav needs a scenario file, folder or list, or worlds.count > 0");
  }
  if (c.worlds.count < 0 || c.worlds.count > 100000) {
    bad("worlds.count", std::to_string(c.worlds.count), "must be in [0, 100000]");
  }
  if (c.worlds.count > 0) {
    if (c.worlds.seed_begin < 0 || c.worlds.seed_begin + c.worlds.count > kFirstHeldOutWorldSeed) {
      bad("worlds.seed_begin", std::to_string(c.worlds.seed_begin),
          "training worlds must use seeds [0, " + std::to_string(kFirstHeldOutWorldSeed) +
              "): larger seeds are held out for validation and test sets");
    }
    validate_generator_config(c.worlds.generator, source + " (worlds.generator)");
  }
  if (c.episodes < 0) bad("episodes", std::to_string(c.episodes), "must be >= 0");
  if (c.steps < 0) bad("steps", std::to_string(c.steps), "must be >= 0");
  if (c.episodes == 0 && c.steps == 0) bad("episodes", "0", "give a budget: episodes or steps");
  if (c.warmup_steps < 0) bad("warmup_steps", std::to_string(c.warmup_steps), "must be >= 0");
  if (c.updates_per_step < 0)
    bad("updates_per_step", std::to_string(c.updates_per_step), "must be >= 0");
  if (c.update_every < 1 || c.update_every > 1000) {
    bad("update_every", std::to_string(c.update_every), "must be in [1, 1000]");
  }
  if (c.buffer_capacity < 1)
    bad("buffer_capacity", std::to_string(c.buffer_capacity), "must be >= 1");
  if (c.eval_every < 0) bad("eval_every", std::to_string(c.eval_every), "must be >= 0");
  if (c.eval_episodes < 1) bad("eval_episodes", std::to_string(c.eval_episodes), "must be >= 1");
  if (c.checkpoint_every < 0)
    bad("checkpoint_every", std::to_string(c.checkpoint_every), "must be >= 0");
  if (c.threads < 1) bad("threads", std::to_string(c.threads), "must be >= 1");
  validate_sac_config(c.sac, source);
  if (c.env == "nav") validate_env_config(c.nav, source);
}

TrainConfig load_run_config(const std::string& out_dir) {
  const std::string path = out_dir + "/config.yaml";
  TrainConfig c = config_from_yaml_file<TrainConfig>(path);
  validate_train_config(c, path);
  return c;
}

namespace {

std::uint64_t fnv1a(const char* data, std::size_t size) {
  std::uint64_t h = 1469598103934665603ULL;
  for (std::size_t i = 0; i < size; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ULL;
  }
  return h;
}

// The fields that define the run (everything but the budget, threads and checkpoint cadence),
// hashed into the checkpoint so a foreign checkpoint is refused.
std::uint64_t run_fingerprint(TrainConfig c) {
  c.episodes = 0;
  c.steps = 0;
  c.threads = 1;
  c.checkpoint_every = 0;
  const std::string text = config_to_yaml(c);
  return fnv1a(text.data(), text.size());
}

std::string now_iso8601() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(colon + 2);
    }
  }
  return "unknown";
}

std::string host_name() {
  char name[256] = {0};
  if (gethostname(name, sizeof name - 1) != 0) return "unknown";
  return name;
}

void make_dir(const std::string& path) {
  if (mkdir(path.c_str(), 0755) != 0 && errno != EEXIST) {
    throw InputError(path + ": cannot create folder: " + std::strerror(errno));
  }
}

bool file_exists(const std::string& path) {
  struct stat st {};
  return stat(path.c_str(), &st) == 0;
}

std::atomic<int> g_stop_signal{0};
extern "C" void on_stop_signal(int signal) {
  g_stop_signal.store(signal);
}

// Keeps the first `rows` data rows (after the header) of a CSV file, rewriting it atomically.
void truncate_csv(const std::string& path, std::int64_t rows) {
  if (!file_exists(path)) return;
  std::ifstream in(path);
  std::string line, kept;
  std::int64_t n = -1;
  while (n < rows && std::getline(in, line)) {
    kept += line + "\n";
    ++n;
  }
  write_file_atomic(path, kept);
}

std::string csv_number(double x) {
  char text[40];
  std::snprintf(text, sizeof text, "%.9g", x);
  return text;
}

struct RunningMean {
  double sum{0.0};
  int n{0};
  void add(double x) { sum += x, ++n; }
  double mean() const { return n ? sum / n : 0.0; }
};

constexpr char kCheckpointMagic[8] = {'S', 'A', 'C', 'N', 'C', 'K', 'P', '1'};

/// Everything of a run that is not in the agent or the replay.
struct Progress {
  std::int64_t episodes_done{0};
  std::int64_t total_steps{0};
  std::int64_t evals_done{0};
  double wall_time{0.0};  // seconds, summed over resumed parts
  // The episode in flight (mid-episode checkpoints on signals).
  bool in_episode{false};
  Rng::State episode_env_rng;
  std::vector<float> episode_actions;
  double ep_return{0.0};
  int ep_steps{0};
  RunningMean alpha, entropy, critic_loss, actor_loss, q_mean;
  std::deque<int> recent_success;
};

void write_mean(rl::ByteWriter& w, const RunningMean& m) {
  w.pod(m.sum);
  w.pod<std::int32_t>(m.n);
}
void read_mean(rl::ByteReader& r, RunningMean& m) {
  m.sum = r.pod<double>();
  m.n = r.pod<std::int32_t>();
}

class Run {
 public:
  Run(const TrainConfig& config, const TrainOptions& options)
      : config_(config), options_(options), dir_(options.out_dir) {
    validate_train_config(config_, options_.config_source);
    if (config_.algo != "sac" && !options_.replay_factory) {
      throw InputError(options_.config_source + ": algo " + config_.algo +
                       " is not available in this build (prioritized replay not linked)");
    }
    set_learner_threads(config_.threads);
    // Independent streams, all from the seed.
    Rng root(static_cast<std::uint64_t>(config_.seed));
    Rng init = root.split();
    action_rng_ = root.split();
    update_rng_ = root.split();
    sample_rng_ = root.split();
    const std::uint64_t env_seed = root.next_u64();
    eval_seed_ = root.next_u64();
    env_ = make_env(env_seed);
    obs_dim_ = env_->obs_dim();
    action_dim_ = env_->action_dim();
    replay_ = options_.replay_factory
                  ? options_.replay_factory(config_, options_.config_source, obs_dim_, action_dim_)
                  : make_uniform_replay(obs_dim_, action_dim_, config_.buffer_capacity);
    SacConfig sac = config_.sac;
    sac.target_q_on_batch = sac.target_q_on_batch || replay_->needs_target_q_on_batch();
    agent_ = std::make_unique<SacAgent>(obs_dim_, action_dim_, sac, init, config_.device);
    batch_ = Batch(config_.sac.batch_size, obs_dim_, action_dim_);
    actor_batch_ = Batch(config_.sac.batch_size, obs_dim_, action_dim_);
    obs_.assign(obs_dim_, 0.0f);
    next_obs_.assign(obs_dim_, 0.0f);
    action_.assign(action_dim_, 0.0f);
  }

  TrainStatus run() {
    make_dir(dir_);
    make_dir(dir_ + "/checkpoint");
    if (options_.resume) {
      restore();
    } else {
      start_files();
    }
    struct sigaction old_int {
    }, old_term{};
    if (options_.handle_signals) {
      g_stop_signal.store(0);
      struct sigaction sa {};
      sa.sa_handler = on_stop_signal;
      sigemptyset(&sa.sa_mask);
      sigaction(SIGINT, &sa, &old_int);
      sigaction(SIGTERM, &sa, &old_term);
    }
    TrainStatus status = TrainStatus::kFinished;
    try {
      status = loop();
    } catch (...) {
      if (options_.handle_signals) {
        sigaction(SIGINT, &old_int, nullptr);
        sigaction(SIGTERM, &old_term, nullptr);
      }
      throw;
    }
    if (options_.handle_signals) {
      sigaction(SIGINT, &old_int, nullptr);
      sigaction(SIGTERM, &old_term, nullptr);
    }
    return status;
  }

 private:
  std::unique_ptr<TrainingEnv> make_env(std::uint64_t seed) const {
    if (config_.env == "pendulum") return std::make_unique<PendulumEnv>(seed);
    if (worlds_.empty()) worlds_ = load_training_worlds(config_);
    return std::make_unique<NavTrainingEnv>(worlds_, config_.nav, seed);
  }

  bool budget_reached() const {
    if (config_.episodes > 0 && p_.episodes_done >= config_.episodes) return true;
    if (config_.episodes == 0 && config_.steps > 0 && p_.total_steps >= config_.steps) return true;
    return false;
  }
  double budget_fraction() const {
    if (config_.episodes > 0) return std::min(1.0, double(p_.episodes_done) / config_.episodes);
    return std::min(1.0, double(p_.total_steps) / double(config_.steps));
  }

  void start_files() {
    write_file_atomic(dir_ + "/config.yaml", config_to_yaml(config_));
    if (worlds_.size() == 1) write_file_atomic(dir_ + "/scenario.yaml", scenario_to_yaml(*worlds_[0]));
    std::string header =
        "episode,steps,return,outcome,success,alpha,entropy,critic_loss,actor_loss,q_mean,"
        "updates,buffer_size,total_steps,total_updates";
    for (const auto& [name, value] : replay_->columns()) header += "," + name;
    header += ",wall_time_s\n";
    write_file_atomic(dir_ + "/episodes.csv", header);
    write_file_atomic(dir_ + "/evals.csv",
                      "episode,total_steps,total_updates,mean_return,success_rate,mean_steps\n");
    meta_["seed"] = config_.seed;
    meta_["commit"] = options_.commit;
    meta_["sacnav_version"] = options_.version;
    meta_["host"] = host_name();
    meta_["cpu"] = cpu_model();
    meta_["threads"] = config_.threads;
    meta_["device"] = config_.device;
    meta_["algo"] = config_.algo;
    meta_["env"] = config_.env;
    meta_["scenario"] = config_.scenario;
    meta_["start_time"] = now_iso8601();
    meta_["resumed_at"] = nlohmann::json::array();
    write_meta();
  }

  void write_meta() { write_file_atomic(dir_ + "/meta.json", meta_.dump(2) + "\n"); }

  // Checkpoint: one file, written atomically; hash at the end detects truncation/corruption.
  void checkpoint() {
    std::vector<char> out;
    rl::ByteWriter w(out);
    w.bytes(kCheckpointMagic, sizeof(kCheckpointMagic));
    w.pod<std::uint64_t>(run_fingerprint(config_));
    w.pod(p_.episodes_done);
    w.pod(p_.total_steps);
    w.pod(p_.evals_done);
    w.pod(p_.wall_time + seconds_since(part_start_));
    w.pod<std::uint8_t>(p_.in_episode ? 1 : 0);
    w.pod(p_.episode_env_rng);
    w.array(p_.episode_actions);
    w.pod(p_.ep_return);
    w.pod<std::int32_t>(p_.ep_steps);
    for (const RunningMean* m :
         {&p_.alpha, &p_.entropy, &p_.critic_loss, &p_.actor_loss, &p_.q_mean}) {
      write_mean(w, *m);
    }
    std::vector<int> recent(p_.recent_success.begin(), p_.recent_success.end());
    w.array(recent);
    for (const Rng* rng : {&action_rng_, &update_rng_, &sample_rng_}) w.pod(rng->state());
    w.pod(env_->rng().state());
    std::vector<char> blob;
    agent_->save(blob);
    w.array(blob);
    blob.clear();
    replay_->save(blob);
    w.array(blob);
    w.pod<std::uint64_t>(fnv1a(out.data(), out.size()));
    write_file_atomic(dir_ + "/checkpoint/state.bin", std::string(out.begin(), out.end()));
    write_policy();
  }

  void restore() {
    const std::string path = dir_ + "/checkpoint/state.bin";
    if (!file_exists(path)) throw InputError("--resume " + dir_ + ": no checkpoint at " + path);
    meta_ = nlohmann::json::parse(read_text_file(dir_ + "/meta.json"), nullptr, false);
    if (meta_.is_discarded()) throw InputError(dir_ + "/meta.json: not valid JSON");
    const std::string bytes = read_text_file(path);
    if (bytes.size() < sizeof(kCheckpointMagic) + 16 ||
        std::memcmp(bytes.data(), kCheckpointMagic, sizeof(kCheckpointMagic)) != 0) {
      throw InputError(path + ": not a sacnav checkpoint (bad magic or too short)");
    }
    std::uint64_t stored = 0;
    std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
    if (fnv1a(bytes.data(), bytes.size() - 8) != stored) {
      throw InputError(path + ": checkpoint is truncated or corrupted (checksum mismatch)");
    }
    rl::ByteReader r(bytes.data(), bytes.size() - 8, path);
    r.skip(sizeof(kCheckpointMagic));
    if (r.pod<std::uint64_t>() != run_fingerprint(config_)) {
      throw InputError(path + ": checkpoint belongs to a different run configuration than " + dir_ +
                       "/config.yaml");
    }
    p_.episodes_done = r.pod<std::int64_t>();
    p_.total_steps = r.pod<std::int64_t>();
    p_.evals_done = r.pod<std::int64_t>();
    p_.wall_time = r.pod<double>();
    p_.in_episode = r.pod<std::uint8_t>() != 0;
    p_.episode_env_rng = r.pod<Rng::State>();
    r.array(p_.episode_actions);
    p_.ep_return = r.pod<double>();
    p_.ep_steps = r.pod<std::int32_t>();
    for (RunningMean* m : {&p_.alpha, &p_.entropy, &p_.critic_loss, &p_.actor_loss, &p_.q_mean}) {
      read_mean(r, *m);
    }
    std::vector<int> recent;
    r.array(recent);
    p_.recent_success.assign(recent.begin(), recent.end());
    for (Rng* rng : {&action_rng_, &update_rng_, &sample_rng_}) rng->set_state(r.pod<Rng::State>());
    const Rng::State env_state = r.pod<Rng::State>();
    std::vector<char> blob;
    r.array(blob);
    agent_->load(blob.data(), blob.size(), path + " (agent)");
    r.array(blob);
    replay_->load(blob.data(), blob.size(), path + " (replay)");
    if (r.remaining() != 0) throw InputError(path + ": unexpected data after the checkpoint");

    // Rows written after the checkpoint (a run killed between checkpoints) are dropped.
    truncate_csv(dir_ + "/episodes.csv", p_.episodes_done);
    truncate_csv(dir_ + "/evals.csv", p_.evals_done);
    // Rebuild the episode in flight: same start, same actions (the simulator is deterministic).
    if (p_.in_episode) {
      env_->rng().set_state(p_.episode_env_rng);
      env_->reset();
      for (std::size_t i = 0; i < p_.episode_actions.size(); i += action_dim_) {
        env_->step(p_.episode_actions.data() + i);
      }
    }
    env_->rng().set_state(env_state);
    meta_["resumed_at"].push_back(now_iso8601());
    write_meta();
  }

  void write_policy(const std::string& name = "policy.sacnav") {
    PolicyFile file;
    file.actor = agent_->actor_weights();
    file.action_dim = action_dim_;
    nlohmann::json meta = {{"algo", config_.algo},         {"env", config_.env},
                           {"scenario", config_.scenario}, {"seed", config_.seed},
                           {"episodes", p_.episodes_done}, {"updates", agent_->updates()},
                           {"total_steps", p_.total_steps},
                           {"commit", options_.commit}};
    if (config_.env == "nav") {
      auto* nav = static_cast<NavTrainingEnv*>(env_.get());
      const Scenario& s = nav->env().scenario();
      file.beams = s.lidar.beams;
      file.range_max = s.lidar.range_max;
      file.distance_scale = nav->env().distance_scale();
      file.observation = config_.nav.observation;
      file.sensor_known = true;
      file.angle_min_deg = s.lidar.angle_min_deg;
      file.angle_max_deg = s.lidar.angle_max_deg;
      file.action_low = {s.robot.omega_min, s.robot.v_min};
      file.action_high = {s.robot.omega_max, s.robot.v_max};
    } else {
      // Pendulum: 3 inputs (not a range scan; "beams" = inputs - 2 keeps the file consistent).
      file.beams = obs_dim_ - 2;
      file.action_low = {-2.0};
      file.action_high = {2.0};
    }
    file.metadata_json = meta.dump();
    save_policy_file(dir_ + "/" + name, file);
  }

  /// Best periodic evaluation so far (highest success rate, then highest mean return), read from
  /// evals.csv, which a resume truncates to the checkpoint: resume-safe without extra state.
  bool beats_previous_evals(double success_rate, double mean_return) const {
    std::ifstream csv(dir_ + "/evals.csv");
    std::string line;
    std::getline(csv, line);  // header
    while (std::getline(csv, line)) {
      double fields[6] = {0, 0, 0, 0, 0, 0};
      std::size_t begin = 0;
      for (double& field : fields) {
        const std::size_t end = std::min(line.find(',', begin), line.size());
        field = std::atof(line.substr(begin, end - begin).c_str());
        begin = end + 1;
      }
      const double sr = fields[4], ret = fields[3];
      if (sr > success_rate || (sr == success_rate && ret >= mean_return)) return false;
    }
    return true;
  }

  // Deterministic evaluation on a separate env with fixed seeds (same episodes every time).
  struct EvalResult {
    double mean_return{0.0}, success_rate{0.0}, mean_steps{0.0};
  };
  EvalResult evaluate() {
    EvalResult result;
    auto env = make_env(eval_seed_);
    std::vector<float> obs(obs_dim_), action(action_dim_);
    Rng unused(0);
    for (int e = 0; e < config_.eval_episodes; ++e) {
      env->rng().reseed(eval_seed_ + static_cast<std::uint64_t>(e));
      env->reset();
      double ret = 0.0;
      int steps = 0;
      bool success = false;
      for (;;) {
        env->observe(obs.data());
        agent_->act(obs.data(), action.data(), true, unused);
        const TrainingEnv::Step s = env->step(action.data());
        ret += s.reward;
        ++steps;
        if (s.terminated || s.truncated) {
          success = s.success;
          break;
        }
      }
      result.mean_return += ret / config_.eval_episodes;
      result.success_rate += (success ? 1.0 : 0.0) / config_.eval_episodes;
      result.mean_steps += double(steps) / config_.eval_episodes;
    }
    return result;
  }

  void run_eval(bool final_eval) {
    const EvalResult e = evaluate();
    ++p_.evals_done;
    // policy_best.sacnav: the policy of the best periodic evaluation (deterministic, eval seeds).
    if (beats_previous_evals(e.success_rate, e.mean_return)) write_policy("policy_best.sacnav");
    // policies/: the policy of every periodic evaluation, for held-out learning curves.
    if (config_.keep_policies) {
      make_dir(dir_ + "/policies");
      char name[64];
      std::snprintf(name, sizeof name, "policies/step-%010lld.sacnav",
                    static_cast<long long>(p_.total_steps));
      write_policy(name);
    }
    std::ofstream csv(dir_ + "/evals.csv", std::ios::app);
    csv << p_.episodes_done << "," << p_.total_steps << "," << agent_->updates() << ","
        << csv_number(e.mean_return) << "," << csv_number(e.success_rate) << ","
        << csv_number(e.mean_steps) << "\n";
    csv.close();
    if (final_eval) {
      nlohmann::json j = {
          {"episodes_trained", p_.episodes_done}, {"total_steps", p_.total_steps},
          {"updates", agent_->updates()},         {"eval_episodes", config_.eval_episodes},
          {"mean_return", e.mean_return},         {"success_rate", e.success_rate},
          {"mean_steps", e.mean_steps},           {"deterministic", true}};
      write_file_atomic(dir_ + "/eval.json", j.dump(2) + "\n");
    }
  }

  void write_episode_row(const EpisodeRecord& rec) {
    std::string row =
        std::to_string(rec.episode) + "," + std::to_string(rec.steps) + "," +
        csv_number(rec.episode_return) + "," + rec.outcome + "," + (rec.success ? "1" : "0") + "," +
        csv_number(rec.alpha) + "," + csv_number(rec.entropy) + "," + csv_number(rec.critic_loss) +
        "," + csv_number(rec.actor_loss) + "," + csv_number(rec.q_mean) + "," +
        std::to_string(rec.updates_in_episode) + "," + std::to_string(rec.buffer_size) + "," +
        std::to_string(rec.total_steps) + "," + std::to_string(rec.total_updates);
    for (const auto& [name, value] : rec.extra) row += "," + csv_number(value);
    row += "," + csv_number(rec.wall_time) + "\n";
    std::ofstream csv(dir_ + "/episodes.csv", std::ios::app);
    csv << row;
  }

  TrainStatus loop() {
    part_start_ = Clock::now();
    auto rate_start = Clock::now();
    std::int64_t rate_updates = agent_->updates();
    const int batch = config_.sac.batch_size;
    bool final_done = false;
    while (!budget_reached()) {
      if (!p_.in_episode) {
        p_.in_episode = true;
        p_.episode_env_rng = env_->rng().state();
        p_.episode_actions.clear();
        p_.ep_return = 0.0;
        p_.ep_steps = 0;
        p_.alpha = p_.entropy = p_.critic_loss = p_.actor_loss = p_.q_mean = RunningMean{};
        env_->reset();
      }
      TrainingEnv::Step s;
      for (;;) {
        // Act: uniform random during warm-up, then the stochastic policy.
        env_->observe(obs_.data());
        if (p_.total_steps < config_.warmup_steps) {
          for (auto& a : action_) a = static_cast<float>(action_rng_.uniform(-1.0, 1.0));
        } else {
          agent_->act(obs_.data(), action_.data(), false, action_rng_);
        }
        s = env_->step(action_.data());
        env_->observe(next_obs_.data());
        replay_->add(obs_.data(), action_.data(), static_cast<float>(s.reward), next_obs_.data(),
                     s.terminated);
        p_.episode_actions.insert(p_.episode_actions.end(), action_.begin(), action_.end());
        p_.ep_return += s.reward;
        ++p_.ep_steps;
        ++p_.total_steps;
        // Learn.
        if (p_.total_steps >= config_.warmup_steps && replay_->size() >= batch &&
            p_.total_steps % config_.update_every == 0) {
          for (int k = 0; k < config_.updates_per_step; ++k) {
            replay_->sample(batch_, sample_rng_, budget_fraction());
            const bool actor_batch = replay_->samples_actor_batch();
            if (actor_batch) replay_->sample_actor(actor_batch_, sample_rng_);
            UpdateStats u;
            try {
              u = actor_batch ? agent_->update(batch_, actor_batch_, update_rng_)
                              : agent_->update(batch_, update_rng_);
            } catch (const NumericalError& e) {
              throw NumericalError(std::string(e.what()) + " in episode " +
                                   std::to_string(p_.episodes_done + 1) +
                                   "; training stopped, the "
                                   "last good checkpoint is " +
                                   dir_ + "/checkpoint/state.bin");
            }
            replay_->after_update(batch_, agent_->per_sample(), u);
            p_.alpha.add(u.alpha);
            p_.entropy.add(u.entropy);
            p_.critic_loss.add(u.critic_loss);
            p_.actor_loss.add(u.actor_loss);
            p_.q_mean.add(u.q_mean);
          }
        }
        if (s.terminated || s.truncated) break;
        if (g_stop_signal.load() != 0) {
          checkpoint();
          return TrainStatus::kInterrupted;
        }
      }

      // Episode done: log, evaluate, checkpoint.
      p_.in_episode = false;
      ++p_.episodes_done;
      EpisodeRecord rec;
      rec.episode = static_cast<int>(p_.episodes_done);
      rec.steps = p_.ep_steps;
      rec.episode_return = p_.ep_return;
      rec.outcome = s.outcome;
      rec.success = s.success;
      rec.alpha = p_.alpha.n ? p_.alpha.mean() : agent_->alpha();
      rec.entropy = p_.entropy.mean();
      rec.critic_loss = p_.critic_loss.mean();
      rec.actor_loss = p_.actor_loss.mean();
      rec.q_mean = p_.q_mean.mean();
      rec.updates_in_episode = p_.critic_loss.n;
      rec.total_steps = p_.total_steps;
      rec.total_updates = agent_->updates();
      rec.wall_time = p_.wall_time + seconds_since(part_start_);
      replay_->end_episode(rec);
      rec.buffer_size = replay_->size();
      rec.extra = replay_->columns();
      write_episode_row(rec);
      p_.recent_success.push_back(rec.success ? 1 : 0);
      if (p_.recent_success.size() > 20) p_.recent_success.pop_front();

      const bool last = budget_reached();
      final_done = last;
      if (last || (config_.eval_every > 0 && p_.episodes_done % config_.eval_every == 0)) {
        run_eval(last);
      }
      const bool checkpointed = last || (config_.checkpoint_every > 0 &&
                                         p_.episodes_done % config_.checkpoint_every == 0);
      if (checkpointed) checkpoint();
      if (options_.on_episode) {
        TrainProgress tp;
        tp.record = &rec;
        tp.episodes_done = static_cast<int>(p_.episodes_done);
        tp.steps_done = p_.total_steps;
        tp.budget_fraction = budget_fraction();
        double sum = 0.0;
        for (int x : p_.recent_success) sum += x;
        tp.recent_success =
            p_.recent_success.empty() ? 0.0 : sum / static_cast<double>(p_.recent_success.size());
        const double dt = seconds_since(rate_start);
        if (dt > 0.0) tp.updates_per_second = double(agent_->updates() - rate_updates) / dt;
        if (dt > 10.0) {
          rate_start = Clock::now();
          rate_updates = agent_->updates();
        }
        options_.on_episode(tp);
      }
      if (g_stop_signal.load() != 0 && !last) {
        if (!checkpointed) checkpoint();
        return TrainStatus::kInterrupted;
      }
    }
    // A resumed run whose budget was already spent still ends with a final evaluation.
    if (!final_done) {
      run_eval(true);
      checkpoint();
    }
    meta_["end_time"] = now_iso8601();
    meta_["episodes"] = p_.episodes_done;
    meta_["total_steps"] = p_.total_steps;
    meta_["updates"] = agent_->updates();
    meta_["wall_time_s"] = p_.wall_time + seconds_since(part_start_);
    write_meta();
    return TrainStatus::kFinished;
  }

  using Clock = std::chrono::steady_clock;
  static double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
  }

  TrainConfig config_;
  TrainOptions options_;
  std::string dir_;
  mutable std::vector<std::shared_ptr<const Scenario>> worlds_;
  Rng action_rng_, update_rng_, sample_rng_;
  std::uint64_t eval_seed_{0};
  std::unique_ptr<TrainingEnv> env_;
  int obs_dim_{0}, action_dim_{0};
  std::unique_ptr<ExperienceReplay> replay_;
  std::unique_ptr<SacAgent> agent_;
  Batch batch_, actor_batch_;
  std::vector<float> obs_, next_obs_, action_;
  Progress p_;
  nlohmann::json meta_;
  Clock::time_point part_start_{Clock::now()};
};

}  // namespace

TrainStatus train(const TrainConfig& config, const TrainOptions& options) {
  Run run(config, options);
  return run.run();
}

}  // namespace sacnav
