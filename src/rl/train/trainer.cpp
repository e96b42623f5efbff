// The training loop, built from small steps (RLtools' rl/loop/steps): collect one lockstep of
// the training environments (collect.hpp), the update rounds it is due, the ends of episodes
// (log), evaluate, checkpoint. The agent and the replay come from the algorithm registry
// (algorithms.hpp); the loop knows neither type.
#include "sacnav/rl/train/trainer.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <deque>
#include <fstream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>

#include "rl/binary_io.hpp"
#include "rl/train/checkpoint.hpp"
#include "rl/train/collect.hpp"
#include "rl/train/evaluation.hpp"
#include "rl/train/run_log.hpp"
#include "sacnav/rl/mlp_policy.hpp"
#include "sacnav/rl/nn/learner_threads.hpp"
#include "sacnav/rl/train/algorithms.hpp"
#include "sacnav/sim/scenario.hpp"

namespace sacnav {

namespace {

using training::csv_number;
using training::file_exists;
using training::make_dir;
using training::now_iso8601;

std::atomic<int> g_stop_signal{0};
extern "C" void on_stop_signal(int signal) {
  g_stop_signal.store(signal);
}

struct RunningMean {
  double sum{0.0};
  int n{0};
  void add(double x) { sum += x, ++n; }
  double mean() const { return n ? sum / n : 0.0; }
};

void write_mean(rl::ByteWriter& w, const RunningMean& m) {
  w.pod(m.sum);
  w.pod<std::int32_t>(m.n);
}
void read_mean(rl::ByteReader& r, RunningMean& m) {
  m.sum = r.pod<double>();
  m.n = r.pod<std::int32_t>();
}

// Rng::State field by field with its padding zeroed (the same 48-byte layout as the struct), so
// equal states give equal checkpoint bytes.
void write_rng_state(rl::ByteWriter& w, const Rng::State& state) {
  static_assert(sizeof(Rng::State) == 48, "checkpoint layout of Rng::State");
  for (std::uint64_t x : state.s) w.pod(x);
  w.pod(state.spare_normal);
  const char tail[8] = {static_cast<char>(state.has_spare ? 1 : 0), 0, 0, 0, 0, 0, 0, 0};
  w.bytes(tail, sizeof tail);
}
Rng::State read_rng_state(rl::ByteReader& r) {
  Rng::State state;
  for (std::uint64_t& x : state.s) x = r.pod<std::uint64_t>();
  state.spare_normal = r.pod<double>();
  char tail[8];
  r.bytes(tail, sizeof tail);
  state.has_spare = tail[0] != 0;
  return state;
}

/// The episode in flight of one training environment (mid-episode checkpoints): its start
/// state and actions (resume replays them), its return and the means of the updates during it.
struct EpisodeInFlight {
  bool in_episode{false};
  Rng::State start_rng;
  std::vector<float> actions;
  double ret{0.0};
  int steps{0};
  RunningMean alpha, entropy, critic_loss, actor_loss, q_mean;
};

void write_episode(rl::ByteWriter& w, const EpisodeInFlight& e) {
  w.pod<std::uint8_t>(e.in_episode ? 1 : 0);
  write_rng_state(w, e.start_rng);
  w.array(e.actions);
  w.pod(e.ret);
  w.pod<std::int32_t>(e.steps);
  for (const RunningMean* m : {&e.alpha, &e.entropy, &e.critic_loss, &e.actor_loss, &e.q_mean}) {
    write_mean(w, *m);
  }
}
void read_episode(rl::ByteReader& r, EpisodeInFlight& e) {
  e.in_episode = r.pod<std::uint8_t>() != 0;
  e.start_rng = read_rng_state(r);
  r.array(e.actions);
  e.ret = r.pod<double>();
  e.steps = r.pod<std::int32_t>();
  for (RunningMean* m : {&e.alpha, &e.entropy, &e.critic_loss, &e.actor_loss, &e.q_mean}) {
    read_mean(r, *m);
  }
}

/// Everything of a run that is not in the agent or the replay.
struct Progress {
  std::int64_t episodes_done{0};
  std::int64_t total_steps{0};  // transitions: N per lockstep of N environments
  std::int64_t evals_done{0};
  double wall_time{0.0};                  // seconds, summed over resumed parts
  std::vector<EpisodeInFlight> episodes;  // one per training environment
  std::deque<int> recent_success;
  training::BestEvaluation best;
};

class Run {
 public:
  Run(const TrainConfig& config, const TrainOptions& options)
      : config_(config), options_(options), dir_(options.out_dir) {
    validate_train_config(config_, options_.config_source);
    set_learner_threads(config_.threads);
    // Independent streams, all from the seed.
    Rng root(static_cast<std::uint64_t>(config_.seed));
    Rng init = root.split();
    action_rng_ = root.split();
    update_rng_ = root.split();
    sample_rng_ = root.split();
    // Environment 0 has the single-environment trainer's seed; environments 1.. draw theirs
    // after the evaluation seed, so a one-environment run keeps every stream.
    std::vector<std::uint64_t> env_seeds{root.next_u64()};
    const std::uint64_t eval_seed = root.next_u64();
    for (int i = 1; i < config_.envs; ++i) env_seeds.push_back(root.next_u64());
    if (config_.env == "nav") worlds_ = load_training_worlds(config_);
    if (config_.curriculum.enabled) curriculum_ = make_curriculum();
    std::vector<std::unique_ptr<TrainingEnv>> envs;
    for (const std::uint64_t seed : env_seeds) {
      if (config_.env == "pendulum") {
        envs.push_back(std::make_unique<PendulumEnv>(seed));
      } else {
        auto env = std::make_unique<NavTrainingEnv>(worlds_, config_.nav, seed, config_.shield);
        if (curriculum_) env->set_curriculum(curriculum_);
        nav_envs_.push_back(env.get());
        envs.push_back(std::move(env));
      }
    }
    evaluate_ = std::make_unique<training::EvaluateStep>(config_, eval_seed, worlds_);
    obs_dim_ = envs[0]->obs_dim();
    action_dim_ = envs[0]->action_dim();
    collect_ =
        std::make_unique<training::CollectStep>(std::move(envs), config_.n_step, config_.sac.gamma);
    p_.episodes.resize(config_.envs);
    replay_ = make_replay(config_, obs_dim_, action_dim_, options_.config_source);
    agent_ = make_agent(config_, obs_dim_, action_dim_, replay_->needs_target_q_on_batch(), init);
    batch_ = Batch(config_.sac.batch_size, obs_dim_, action_dim_);
    actor_batch_ = Batch(config_.sac.batch_size, obs_dim_, action_dim_);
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
  using Clock = std::chrono::steady_clock;
  static double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
  }

  // The curriculum over the training worlds, sorted by their statistics (one shortest-path
  // search per world, once per process).
  std::shared_ptr<WorldCurriculum> make_curriculum() const {
    if (worlds_.size() < 2) {
      throw InputError(options_.config_source + ": curriculum.enabled = true: needs at least 2 " +
                       "training worlds, the run has " + std::to_string(worlds_.size()));
    }
    std::vector<WorldStats> stats;
    stats.reserve(worlds_.size());
    for (const auto& world : worlds_) stats.push_back(world_stats(*world));
    return std::make_shared<WorldCurriculum>(
        world_difficulties(stats, config_.curriculum.difficulty), config_.curriculum);
  }

  // episodes.csv's columns after the loop's own: the replay's, then (with a curriculum) the
  // number of easiest worlds environment i's episode was drawn among.
  std::vector<std::pair<std::string, double>> extra_columns(int i) const {
    std::vector<std::pair<std::string, double>> columns = replay_->columns();
    if (curriculum_) columns.emplace_back("curriculum_worlds", nav_envs_[i]->drawn_among());
    return columns;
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

  // ---- Log: the run folder's files.
  void start_files() {
    write_file_atomic(dir_ + "/config.yaml", config_to_yaml(config_));
    if (worlds_.size() == 1)
      write_file_atomic(dir_ + "/scenario.yaml", scenario_to_yaml(*worlds_[0]));
    write_file_atomic(dir_ + "/episodes.csv", training::episodes_header(extra_columns(0)));
    write_file_atomic(dir_ + "/evals.csv", training::evals_header());
    meta_["seed"] = config_.seed;
    meta_["commit"] = options_.commit;
    meta_["sacnav_version"] = options_.version;
    meta_["host"] = training::host_name();
    meta_["cpu"] = training::cpu_model();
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

  void append(const std::string& file, const std::string& row) {
    std::ofstream csv(dir_ + "/" + file, std::ios::app);
    csv << row;
  }

  // ---- Checkpoint: one file, written atomically (format in checkpoint.hpp). One environment:
  // version 2, byte for byte what single-environment builds wrote; N > 1: version 3, every
  // environment's episode in flight and stream.
  void checkpoint() {
    const int n = collect_->size();
    const int version = n == 1 ? 2 : 3;
    std::vector<char> out;
    training::begin_checkpoint(out, config_, version);
    rl::ByteWriter w(out);
    w.pod(p_.episodes_done);
    w.pod(p_.total_steps);
    w.pod(p_.evals_done);
    w.pod(p_.wall_time + seconds_since(part_start_));
    if (version == 3) {
      w.pod<std::uint32_t>(static_cast<std::uint32_t>(n));
      for (int i = 0; i < n; ++i) {
        write_episode(w, p_.episodes[i]);
        write_rng_state(w, collect_->env(i).rng().state());
      }
    } else {
      write_episode(w, p_.episodes[0]);
    }
    std::vector<int> recent(p_.recent_success.begin(), p_.recent_success.end());
    w.array(recent);
    for (const Rng* rng : {&action_rng_, &update_rng_, &sample_rng_})
      write_rng_state(w, rng->state());
    if (version == 2) write_rng_state(w, collect_->env(0).rng().state());
    p_.best.save(w);
    std::vector<char> blob;
    if (curriculum_) {  // only with a curriculum: other runs keep their bytes
      curriculum_->save(blob);
      w.array(blob);
      blob.clear();
      std::vector<std::int32_t> drawn;
      for (const NavTrainingEnv* env : nav_envs_) drawn.push_back(env->drawn_among());
      w.array(drawn);
    }
    agent_->save(blob);
    w.array(blob);
    blob.clear();
    replay_->save(blob);
    w.array(blob);
    training::seal_checkpoint(out);
    write_file_atomic(dir_ + "/checkpoint/state.bin", std::string(out.begin(), out.end()));
    write_policy("policy.sacnav");
  }

  void restore() {
    const std::string path = dir_ + "/checkpoint/state.bin";
    if (!file_exists(path)) throw InputError("--resume " + dir_ + ": no checkpoint at " + path);
    meta_ = nlohmann::json::parse(read_text_file(dir_ + "/meta.json"), nullptr, false);
    if (meta_.is_discarded()) throw InputError(dir_ + "/meta.json: not valid JSON");
    const std::string bytes = read_text_file(path);
    const training::OpenedCheckpoint opened = training::open_checkpoint(bytes, path, dir_, config_);
    rl::ByteReader r(bytes.data() + opened.body_begin, opened.body_end - opened.body_begin, path);
    p_.episodes_done = r.pod<std::int64_t>();
    p_.total_steps = r.pod<std::int64_t>();
    p_.evals_done = r.pod<std::int64_t>();
    p_.wall_time = r.pod<double>();
    const int n = collect_->size();
    std::vector<Rng::State> env_states(n);
    if (opened.version >= 3) {
      const auto stored = r.pod<std::uint32_t>();
      if (stored != static_cast<std::uint32_t>(n)) {
        throw InputError(path + ": checkpoint of " + std::to_string(stored) +
                         " training environments, the run config has envs = " + std::to_string(n));
      }
      for (int i = 0; i < n; ++i) {
        read_episode(r, p_.episodes[i]);
        env_states[i] = read_rng_state(r);
      }
    } else {
      if (n != 1)
        throw InputError(path +
                         ": checkpoint of 1 training environment, envs = " + std::to_string(n));
      read_episode(r, p_.episodes[0]);
    }
    std::vector<int> recent;
    r.array(recent);
    p_.recent_success.assign(recent.begin(), recent.end());
    for (Rng* rng : {&action_rng_, &update_rng_, &sample_rng_}) rng->set_state(read_rng_state(r));
    if (opened.version < 3) env_states[0] = read_rng_state(r);
    // Version 1 kept no best evaluation: the next evaluation starts the choice afresh.
    if (opened.version >= 2) p_.best.load(r);
    std::vector<char> blob;
    std::vector<std::int32_t> drawn;
    if (curriculum_) {
      r.array(blob);
      curriculum_->load(blob.data(), blob.size(), path + " (curriculum)");
      r.array(drawn, n, "curriculum draws");
    }
    r.array(blob);
    agent_->load(blob.data(), blob.size(), path + " (agent)");
    r.array(blob);
    replay_->load(blob.data(), blob.size(), path + " (replay)");
    if (r.remaining() != 0) throw InputError(path + ": unexpected data after the checkpoint");

    // Rows written after the checkpoint (a run killed between checkpoints) are dropped.
    training::truncate_csv(dir_ + "/episodes.csv", p_.episodes_done);
    training::truncate_csv(dir_ + "/evals.csv", p_.evals_done);
    // Rebuild the episodes in flight: same start, same actions (the simulator is deterministic),
    // and with them their n-step queues (their transitions are in the replay already).
    for (int i = 0; i < n; ++i) {
      const EpisodeInFlight& e = p_.episodes[i];
      // An episode in flight draws its world among as many worlds as it first did.
      if (e.in_episode && curriculum_) nav_envs_[i]->pin_next_draw(drawn[i]);
      if (e.in_episode) collect_->rebuild(i, e.start_rng, e.actions);
      collect_->env(i).rng().set_state(env_states[i]);
    }
    meta_["resumed_at"].push_back(now_iso8601());
    write_meta();
  }

  // ---- Export: the deployable policy file of the agent's current actor.
  PolicyFile policy_file() const {
    PolicyFile file;
    file.actor = agent_->actor_weights();
    file.action_dim = action_dim_;
    nlohmann::json meta = {{"algo", config_.algo},          {"env", config_.env},
                           {"scenario", config_.scenario},  {"seed", config_.seed},
                           {"episodes", p_.episodes_done},  {"updates", agent_->updates()},
                           {"total_steps", p_.total_steps}, {"commit", options_.commit}};
    if (config_.shield.enabled) {  // deploy behind the same shield (sacnav eval warns otherwise)
      meta["shield"] = nlohmann::json::parse(config_to_json(config_.shield));
    }
    collect_->env(0).describe(file);
    file.metadata_json = meta.dump();
    return file;
  }
  void write_policy(const std::string& name) const {
    save_policy_file(dir_ + "/" + name, policy_file());
  }

  // ---- Evaluate: the exported policy through the evaluator; best and kept policies.
  void evaluate_step(bool final_eval) {
    const PolicyFile file = policy_file();
    std::string eval_json;
    PeriodicEvaluation e = evaluate_->run(file, final_eval ? &eval_json : nullptr);
    e.episode = p_.episodes_done;
    e.total_steps = p_.total_steps;
    e.total_updates = agent_->updates();
    ++p_.evals_done;
    // policy_best.sacnav: the policy of the best periodic evaluation.
    if (p_.best.offer(e, config_.env == "nav")) {
      save_policy_file(dir_ + "/policy_best.sacnav", file);
    }
    // policies/: the policy of every periodic evaluation, for held-out learning curves.
    if (config_.keep_policies) {
      make_dir(dir_ + "/policies");
      char name[64];
      std::snprintf(name, sizeof name, "policies/step-%010lld.sacnav",
                    static_cast<long long>(p_.total_steps));
      save_policy_file(dir_ + "/" + name, file);
    }
    append("evals.csv", training::evals_row(e));
    if (final_eval) write_file_atomic(dir_ + "/eval.json", eval_json);
  }

  // ---- Collect: one lockstep of every environment with the exploration policy (uniform random
  // actions during warm-up) into the replay, through the n-step queues.
  void collect_step() {
    const bool random = p_.total_steps < config_.warmup_steps;
    collect_->step(*agent_, random, action_rng_, *replay_);
    for (int i = 0; i < collect_->size(); ++i) {
      EpisodeInFlight& e = p_.episodes[i];
      const float* action = collect_->action(i);
      e.actions.insert(e.actions.end(), action, action + action_dim_);
      e.ret += collect_->result(i).reward;
      ++e.steps;
    }
    p_.total_steps += collect_->size();
  }

  // ---- Update: updates_per_step gradient steps every update_every environment steps, counted
  // in transitions: a lockstep of N environments is N environment steps, so the update-to-data
  // ratio updates_per_step / update_every does not depend on N. `steps_before`: total_steps
  // before the lockstep.
  void update_step(std::int64_t steps_before) {
    if (replay_->size() < config_.sac.batch_size) return;
    for (std::int64_t step = steps_before + 1; step <= p_.total_steps; ++step) {
      if (step >= config_.warmup_steps && step % config_.update_every == 0) update_round();
    }
  }

  void update_round() {
    for (int k = 0; k < config_.updates_per_step; ++k) {
      replay_->sample(batch_, sample_rng_, budget_fraction());
      const bool actor_batch = replay_->samples_actor_batch();
      if (actor_batch) replay_->sample_actor(actor_batch_, sample_rng_);
      if (options_.nan_at_update > 0 && agent_->updates() + 1 == options_.nan_at_update) {
        batch_.reward[0] = std::numeric_limits<float>::quiet_NaN();  // TrainOptions hook
      }
      UpdateStats u;
      try {
        u = actor_batch ? agent_->update(batch_, actor_batch_, update_rng_)
                        : agent_->update(batch_, update_rng_);
      } catch (const NumericalError& e) {
        throw NumericalError(
            std::string(e.what()) + " in episode " + std::to_string(p_.episodes_done + 1) +
            "; training stopped, the last good checkpoint is " + dir_ + "/checkpoint/state.bin");
      }
      replay_->after_update(batch_, feedback(u));
      // The update counts in the episode of every environment.
      for (EpisodeInFlight& e : p_.episodes) {
        e.alpha.add(u.alpha);
        e.entropy.add(u.entropy);
        e.critic_loss.add(u.critic_loss);
        e.actor_loss.add(u.actor_loss);
        e.q_mean.add(u.q_mean);
      }
    }
  }

  ReplayFeedback feedback(const UpdateStats& u) const {
    const PerSampleTerms& t = agent_->per_sample();
    ReplayFeedback f;
    f.terms.td_q1 = t.td_q1.data();
    f.terms.td_q2 = t.td_q2.data();
    f.terms.target = t.target.data();
    f.terms.td_target = t.td_target.data();
    f.terms.actor_term = t.actor_term.data();
    f.count = static_cast<int>(t.td_q1.size());
    const bool entropy = agent_->has_entropy();
    f.entropy = entropy ? u.entropy : std::numeric_limits<double>::quiet_NaN();
    f.alpha = entropy ? u.alpha : std::numeric_limits<double>::quiet_NaN();
    return f;
  }

  // ---- Log: the finished episode's row (environment i's episode, ended in the last lockstep).
  TrainingEpisode log_episode(int i) {
    EpisodeInFlight& e = p_.episodes[i];
    const TrainingEnv::Step& s = collect_->result(i);
    e.in_episode = false;
    ++p_.episodes_done;
    TrainingEpisode rec;
    rec.episode = static_cast<int>(p_.episodes_done);
    rec.steps = e.steps;
    rec.episode_return = e.ret;
    rec.outcome = s.outcome;
    rec.success = s.success;
    rec.alpha = e.alpha.n ? e.alpha.mean() : agent_->alpha();
    rec.entropy = e.entropy.mean();
    rec.critic_loss = e.critic_loss.mean();
    rec.actor_loss = e.actor_loss.mean();
    rec.q_mean = e.q_mean.mean();
    rec.updates_in_episode = e.critic_loss.n;
    rec.total_steps = p_.total_steps;
    rec.total_updates = agent_->updates();
    rec.wall_time = p_.wall_time + seconds_since(part_start_);
    replay_->end_episode(rec.episode);
    rec.buffer_size = replay_->size();
    rec.extra = extra_columns(i);
    append("episodes.csv", training::episode_row(rec));
    if (curriculum_) curriculum_->record(rec.success);
    p_.recent_success.push_back(rec.success ? 1 : 0);
    if (p_.recent_success.size() > 20) p_.recent_success.pop_front();
    return rec;
  }

  void begin_episode(int i) {
    EpisodeInFlight& e = p_.episodes[i];
    e.in_episode = true;
    e.start_rng = collect_->env(i).rng().state();
    e.actions.clear();  // keeps its capacity: no allocation in the step loop after the first
    e.ret = 0.0;
    e.steps = 0;
    e.alpha = e.entropy = e.critic_loss = e.actor_loss = e.q_mean = RunningMean{};
    collect_->begin_episode(i);
  }

  void report_progress(const TrainingEpisode& rec) {
    if (!options_.on_episode) return;
    TrainProgress tp;
    tp.record = &rec;
    tp.episodes_done = rec.episode;
    tp.steps_done = p_.total_steps;
    tp.budget_fraction = budget_fraction();
    double sum = 0.0;
    for (int x : p_.recent_success) sum += x;
    tp.recent_success =
        p_.recent_success.empty() ? 0.0 : sum / static_cast<double>(p_.recent_success.size());
    const double dt = seconds_since(rate_start_);
    if (dt > 0.0) tp.updates_per_second = double(agent_->updates() - rate_updates_) / dt;
    if (dt > 10.0) {
      rate_start_ = Clock::now();
      rate_updates_ = agent_->updates();
    }
    options_.on_episode(tp);
  }

  // The loop: lockstep (collect, update) steps; after each, the episodes that ended in it are
  // logged in environment order, then evaluate and checkpoint (once, if any of those episodes
  // reached the cadence), progress, signals. Checkpoints fall only between locksteps, so every
  // environment is in an episode or between two. The budget is checked at episode ends: a
  // step budget ends the run after the lockstep in which an episode ends at or past it (every
  // episode that ended in it logged); an episode budget stops at exactly that many episodes
  // (episodes that ended in the same lockstep after it are dropped; their transitions stay in
  // the replay). Episodes still in flight at the end are checkpointed, not logged: a resume with
  // a larger budget continues them.
  TrainStatus loop() {
    part_start_ = Clock::now();
    rate_start_ = Clock::now();
    rate_updates_ = agent_->updates();
    bool final_done = false;
    const bool spent = budget_reached();  // a resumed run whose budget was already spent
    std::vector<TrainingEpisode> ended;
    while (!spent && !final_done) {
      for (int i = 0; i < collect_->size(); ++i) {
        if (!p_.episodes[i].in_episode) begin_episode(i);
      }
      const std::int64_t steps_before = p_.total_steps;
      collect_step();
      update_step(steps_before);
      if (options_.stop_at_step > steps_before && options_.stop_at_step <= p_.total_steps) {
        g_stop_signal.store(SIGINT);  // TrainOptions hook: as if SIGINT arrived now
      }
      ended.clear();
      bool eval_due = false, checkpoint_due = false;
      for (int i = 0; i < collect_->size(); ++i) {
        const TrainingEnv::Step& s = collect_->result(i);
        if (!s.terminated && !s.truncated) continue;
        if (config_.episodes > 0 && budget_reached()) {
          p_.episodes[i].in_episode = false;  // past the episode budget: ended, not logged
          continue;
        }
        ended.push_back(log_episode(i));
        eval_due |= config_.eval_every > 0 && p_.episodes_done % config_.eval_every == 0;
        checkpoint_due |=
            config_.checkpoint_every > 0 && p_.episodes_done % config_.checkpoint_every == 0;
      }
      if (ended.empty()) {
        if (g_stop_signal.load() != 0) {
          checkpoint();
          return TrainStatus::kInterrupted;
        }
        continue;
      }
      const bool last = budget_reached();
      final_done = last;
      if (last || eval_due) evaluate_step(last);
      const bool checkpointed = last || checkpoint_due;
      if (checkpointed) checkpoint();
      for (const TrainingEpisode& rec : ended) report_progress(rec);
      if (g_stop_signal.load() != 0 && !last) {
        if (!checkpointed) checkpoint();
        return TrainStatus::kInterrupted;
      }
    }
    // A resumed run whose budget was already spent still ends with a final evaluation.
    if (!final_done) {
      evaluate_step(true);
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

  TrainConfig config_;
  TrainOptions options_;
  std::string dir_;
  std::vector<std::shared_ptr<const Scenario>> worlds_;
  Rng action_rng_, update_rng_, sample_rng_;
  std::unique_ptr<training::EvaluateStep> evaluate_;
  int obs_dim_{0}, action_dim_{0};
  std::unique_ptr<ExperienceReplay> replay_;
  std::unique_ptr<Agent> agent_;
  std::unique_ptr<training::CollectStep> collect_;
  std::shared_ptr<WorldCurriculum> curriculum_;  ///< config.curriculum.enabled (env nav)
  std::vector<NavTrainingEnv*> nav_envs_;        ///< the envs of collect_ (env nav)
  Batch batch_, actor_batch_;
  Progress p_;
  nlohmann::json meta_;
  Clock::time_point part_start_{Clock::now()};
  Clock::time_point rate_start_{Clock::now()};
  std::int64_t rate_updates_{0};
};

}  // namespace

TrainStatus train(const TrainConfig& config, const TrainOptions& options) {
  Run run(config, options);
  return run.run();
}

}  // namespace sacnav
