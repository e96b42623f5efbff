// The training loop, built from small steps (RLtools' rl/loop/steps): collect one environment
// step, an update round, the end of an episode (log), evaluate, checkpoint. The agent and the
// replay come from the algorithm registry (algorithms.hpp); the loop knows neither type.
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
#include "rl/train/evaluation.hpp"
#include "rl/train/n_step.hpp"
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
    const std::uint64_t env_seed = root.next_u64();
    const std::uint64_t eval_seed = root.next_u64();
    if (config_.env == "pendulum") {
      env_ = std::make_unique<PendulumEnv>(env_seed);
    } else {
      worlds_ = load_training_worlds(config_);
      env_ = std::make_unique<NavTrainingEnv>(worlds_, config_.nav, env_seed);
    }
    evaluate_ = std::make_unique<training::EvaluateStep>(config_, eval_seed, worlds_);
    obs_dim_ = env_->obs_dim();
    action_dim_ = env_->action_dim();
    replay_ = make_replay(config_, obs_dim_, action_dim_, options_.config_source);
    agent_ = make_agent(config_, obs_dim_, action_dim_, replay_->needs_target_q_on_batch(), init);
    n_step_ = std::make_unique<training::NStepQueue>(config_.n_step, config_.sac.gamma, obs_dim_,
                                                     action_dim_);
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
  using Clock = std::chrono::steady_clock;
  static double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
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
    write_file_atomic(dir_ + "/episodes.csv", training::episodes_header(replay_->columns()));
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

  // ---- Checkpoint: one file, written atomically (format in checkpoint.hpp).
  void checkpoint() {
    std::vector<char> out;
    training::begin_checkpoint(out, config_);
    rl::ByteWriter w(out);
    w.pod(p_.episodes_done);
    w.pod(p_.total_steps);
    w.pod(p_.evals_done);
    w.pod(p_.wall_time + seconds_since(part_start_));
    w.pod<std::uint8_t>(p_.in_episode ? 1 : 0);
    write_rng_state(w, p_.episode_env_rng);
    w.array(p_.episode_actions);
    w.pod(p_.ep_return);
    w.pod<std::int32_t>(p_.ep_steps);
    for (const RunningMean* m :
         {&p_.alpha, &p_.entropy, &p_.critic_loss, &p_.actor_loss, &p_.q_mean}) {
      write_mean(w, *m);
    }
    std::vector<int> recent(p_.recent_success.begin(), p_.recent_success.end());
    w.array(recent);
    for (const Rng* rng : {&action_rng_, &update_rng_, &sample_rng_})
      write_rng_state(w, rng->state());
    write_rng_state(w, env_->rng().state());
    p_.best.save(w);
    std::vector<char> blob;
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
    p_.in_episode = r.pod<std::uint8_t>() != 0;
    p_.episode_env_rng = read_rng_state(r);
    r.array(p_.episode_actions);
    p_.ep_return = r.pod<double>();
    p_.ep_steps = r.pod<std::int32_t>();
    for (RunningMean* m : {&p_.alpha, &p_.entropy, &p_.critic_loss, &p_.actor_loss, &p_.q_mean}) {
      read_mean(r, *m);
    }
    std::vector<int> recent;
    r.array(recent);
    p_.recent_success.assign(recent.begin(), recent.end());
    for (Rng* rng : {&action_rng_, &update_rng_, &sample_rng_}) rng->set_state(read_rng_state(r));
    const Rng::State env_state = read_rng_state(r);
    // Version 1 kept no best evaluation: the next evaluation starts the choice afresh.
    if (opened.version >= 2) p_.best.load(r);
    std::vector<char> blob;
    r.array(blob);
    agent_->load(blob.data(), blob.size(), path + " (agent)");
    r.array(blob);
    replay_->load(blob.data(), blob.size(), path + " (replay)");
    if (r.remaining() != 0) throw InputError(path + ": unexpected data after the checkpoint");

    // Rows written after the checkpoint (a run killed between checkpoints) are dropped.
    training::truncate_csv(dir_ + "/episodes.csv", p_.episodes_done);
    training::truncate_csv(dir_ + "/evals.csv", p_.evals_done);
    // Rebuild the episode in flight: same start, same actions (the simulator is deterministic),
    // and with them its n-step queue (its transitions are in the replay already).
    if (p_.in_episode) {
      env_->rng().set_state(p_.episode_env_rng);
      env_->reset();
      n_step_->clear();
      for (std::size_t i = 0; i < p_.episode_actions.size(); i += action_dim_) {
        env_->observe(obs_.data());
        const TrainingEnv::Step s = env_->step(p_.episode_actions.data() + i);
        env_->observe(next_obs_.data());
        n_step_->push(obs_.data(), p_.episode_actions.data() + i, s.reward, next_obs_.data(),
                      s.terminated, s.truncated, nullptr);
      }
    }
    env_->rng().set_state(env_state);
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
    env_->describe(file);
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

  // ---- Collect: one environment step with the exploration policy into the replay (through the
  // n-step queue: with n_step 1 every step is added as it is).
  TrainingEnv::Step collect_step() {
    env_->observe(obs_.data());
    if (p_.total_steps < config_.warmup_steps) {
      for (auto& a : action_) a = static_cast<float>(action_rng_.uniform(-1.0, 1.0));
    } else {
      agent_->act(obs_.data(), action_.data(), false, action_rng_);
    }
    const TrainingEnv::Step s = env_->step(action_.data());
    env_->observe(next_obs_.data());
    n_step_->push(obs_.data(), action_.data(), s.reward, next_obs_.data(), s.terminated,
                  s.truncated, replay_.get());
    p_.episode_actions.insert(p_.episode_actions.end(), action_.begin(), action_.end());
    p_.ep_return += s.reward;
    ++p_.ep_steps;
    ++p_.total_steps;
    return s;
  }

  // ---- Update: updates_per_step gradient steps every update_every environment steps.
  void update_step() {
    if (p_.total_steps < config_.warmup_steps || replay_->size() < config_.sac.batch_size ||
        p_.total_steps % config_.update_every != 0) {
      return;
    }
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
      p_.alpha.add(u.alpha);
      p_.entropy.add(u.entropy);
      p_.critic_loss.add(u.critic_loss);
      p_.actor_loss.add(u.actor_loss);
      p_.q_mean.add(u.q_mean);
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

  // ---- Log: the finished episode's row.
  TrainingEpisode log_episode(const TrainingEnv::Step& s) {
    p_.in_episode = false;
    ++p_.episodes_done;
    TrainingEpisode rec;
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
    replay_->end_episode(rec.episode);
    rec.buffer_size = replay_->size();
    rec.extra = replay_->columns();
    append("episodes.csv", training::episode_row(rec));
    p_.recent_success.push_back(rec.success ? 1 : 0);
    if (p_.recent_success.size() > 20) p_.recent_success.pop_front();
    return rec;
  }

  void begin_episode() {
    p_.in_episode = true;
    p_.episode_env_rng = env_->rng().state();
    p_.episode_actions.clear();
    p_.ep_return = 0.0;
    p_.ep_steps = 0;
    p_.alpha = p_.entropy = p_.critic_loss = p_.actor_loss = p_.q_mean = RunningMean{};
    n_step_->clear();
    env_->reset();
  }

  void report_progress(const TrainingEpisode& rec) {
    if (!options_.on_episode) return;
    TrainProgress tp;
    tp.record = &rec;
    tp.episodes_done = static_cast<int>(p_.episodes_done);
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

  // The loop: episodes of (collect, update) steps, then log, evaluate, checkpoint.
  TrainStatus loop() {
    part_start_ = Clock::now();
    rate_start_ = Clock::now();
    rate_updates_ = agent_->updates();
    bool final_done = false;
    while (!budget_reached()) {
      if (!p_.in_episode) begin_episode();
      TrainingEnv::Step s;
      for (;;) {
        s = collect_step();
        update_step();
        if (options_.stop_at_step > 0 && p_.total_steps == options_.stop_at_step) {
          g_stop_signal.store(SIGINT);  // TrainOptions hook: as if SIGINT arrived now
        }
        if (s.terminated || s.truncated) break;
        if (g_stop_signal.load() != 0) {
          checkpoint();
          return TrainStatus::kInterrupted;
        }
      }
      const TrainingEpisode rec = log_episode(s);
      const bool last = budget_reached();
      final_done = last;
      if (last || (config_.eval_every > 0 && p_.episodes_done % config_.eval_every == 0)) {
        evaluate_step(last);
      }
      const bool checkpointed = last || (config_.checkpoint_every > 0 &&
                                         p_.episodes_done % config_.checkpoint_every == 0);
      if (checkpointed) checkpoint();
      report_progress(rec);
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
  std::unique_ptr<TrainingEnv> env_;
  std::unique_ptr<training::EvaluateStep> evaluate_;
  int obs_dim_{0}, action_dim_{0};
  std::unique_ptr<ExperienceReplay> replay_;
  std::unique_ptr<Agent> agent_;
  std::unique_ptr<training::NStepQueue> n_step_;
  Batch batch_, actor_batch_;
  std::vector<float> obs_, next_obs_, action_;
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
