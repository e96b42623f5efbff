#include "sacnav/rl/replay/experience_replay.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "rl/binary_io.hpp"
#include "sacnav/core/error.hpp"
#include "sacnav/rl/replay/experience_pool.hpp"
#include "sacnav/rl/replay/prioritized_replay.hpp"
#include "sacnav/rl/replay/replay_settings.hpp"

namespace sacnav {

namespace {

constexpr char kMagic[8] = {'S', 'A', 'C', 'N', 'V', 'E', 'P', 'R'};
constexpr std::uint32_t kFormatVersion = 1;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Running sums over a window of updates.
struct Window {
  double delta{0.0}, entropy{0.0}, alpha{0.0};
  std::int64_t updates{0};
  double mean_delta() const { return updates ? delta / double(updates) : kNaN; }
  double mean_entropy() const { return updates ? entropy / double(updates) : kNaN; }
  double mean_alpha() const { return updates ? alpha / double(updates) : kNaN; }
};

class PoolReplay final : public ExperienceReplay {
 public:
  PoolReplay(const ReplaySpec& spec, const std::string& source)
      : settings_(spec.settings),
        prioritized_(spec.prioritized),
        buffer_(
            spec.obs_dim, spec.action_dim,
            settings_.pool.rule == "fixed" ? spec.buffer_capacity : settings_.pool.max_capacity),
        target_entropy_(spec.target_entropy) {
    if (prioritized_) per_ = std::make_unique<PrioritizedReplay>(buffer_, settings_.per);
    PoolConfig pool = settings_.pool;
    if (pool.rule == "fixed") {
      // The baseline keeps the run's buffer_capacity whatever the pool bounds say.
      pool.min_capacity = pool.max_capacity = pool.initial_capacity = buffer_.max_capacity();
    }
    pool_ = make_pool_controller(pool, source);
    set_capacity(pool_->initial_capacity());
    episode_of_slot_.assign(static_cast<std::size_t>(buffer_.max_capacity()), 0);
    delta_.assign(static_cast<std::size_t>(spec.batch_size), 0.0f);
    td_needs_target_ = sacnav::needs_target_q_on_batch(settings_.td_priority);
  }

  void add(const float* obs, const float* action, float reward, const float* next_obs,
           bool terminal) override {
    const std::int64_t slot = prioritized_ ? per_->add(obs, action, reward, next_obs, terminal)
                                           : buffer_.add(obs, action, reward, next_obs, terminal);
    episode_of_slot_[static_cast<std::size_t>(slot)] = episodes_ended_ + 1;
    ++env_steps_;
    if (env_steps_ % pool_->interval() == 0) adjust_pool();
  }

  std::int64_t size() const override { return buffer_.size(); }

  void sample(Batch& batch, Rng& rng, double progress) override {
    if (prioritized_) {
      beta_ = per_->beta(progress);
      per_->sample(batch, beta_, rng);
    } else {
      buffer_.sample_uniform(batch, rng);
    }
  }

  void after_update(const Batch& batch, const ReplayFeedback& feedback) override {
    const int n = batch.size;
    SACNAV_DEMAND(static_cast<std::size_t>(n) <= delta_.size());
    SACNAV_DEMAND(feedback.count >= n);
    td_priority(feedback.terms, n, settings_.td_priority, delta_.data());
    if (prioritized_) stale_in_episode_ += per_->update_priorities(batch, delta_.data());
    double sum = 0.0;
    for (int i = 0; i < n; ++i) sum += delta_[static_cast<std::size_t>(i)];
    const double mean = n > 0 ? sum / n : 0.0;
    for (Window* w : {&pool_window_, &episode_window_}) {
      w->delta += mean;
      w->entropy += feedback.entropy;
      w->alpha += feedback.alpha;
      ++w->updates;
    }
  }

  void end_episode(int episode) override {
    episodes_ended_ = episode;
    const std::int64_t oldest = buffer_.oldest_slot();
    columns_.capacity = double(buffer_.capacity());
    columns_.fill = double(buffer_.size()) / double(buffer_.capacity());
    if (buffer_.size() > 0) {
      columns_.oldest_age_episodes =
          double(episode - episode_of_slot_[static_cast<std::size_t>(oldest)]);
      columns_.oldest_age_steps = double(buffer_.total_added() - 1 - buffer_.stamp(oldest));
    } else {
      columns_.oldest_age_episodes = columns_.oldest_age_steps = 0.0;
    }
    columns_.per_beta = prioritized_ ? beta_ : 0.0;
    columns_.mean_priority_delta = episode_window_.mean_delta();
    columns_.stale_updates = double(stale_in_episode_);
    episode_window_ = Window{};
    stale_in_episode_ = 0;
  }

  std::vector<std::pair<std::string, double>> columns() const override {
    return {{"capacity", columns_.capacity},
            {"fill", columns_.fill},
            {"oldest_age_episodes", columns_.oldest_age_episodes},
            {"oldest_age_steps", columns_.oldest_age_steps},
            {"per_beta", columns_.per_beta},
            {"mean_priority_delta", columns_.mean_priority_delta},
            {"stale_updates", columns_.stale_updates}};
  }

  bool needs_target_q_on_batch() const override { return td_needs_target_; }
  bool samples_actor_batch() const override {
    return prioritized_ && settings_.per.uniform_actor_batch;
  }
  void sample_actor(Batch& batch, Rng& rng) override { buffer_.sample_uniform(batch, rng); }

  void save(std::vector<char>& out) const override {
    out.clear();
    rl::ByteWriter w(out);
    w.bytes(kMagic, sizeof(kMagic));
    w.pod(kFormatVersion);
    w.pod<std::uint8_t>(prioritized_ ? 1 : 0);
    std::vector<char> part;
    buffer_.save(part);
    w.array(part);
    if (prioritized_) {
      per_->save(part);
      w.array(part);
    }
    w.array(pool_->state());
    w.pod(env_steps_);
    w.pod(episodes_ended_);
    w.pod(beta_);
    w.pod(stale_in_episode_);
    for (const Window* win : {&pool_window_, &episode_window_}) {
      w.pod(win->delta);
      w.pod(win->entropy);
      w.pod(win->alpha);
      w.pod(win->updates);
    }
    w.pod(columns_);
    // Episode of each live transition, oldest first.
    for (std::int64_t k = 0; k < buffer_.size(); ++k) {
      w.pod(episode_of_slot_[static_cast<std::size_t>((buffer_.oldest_slot() + k) %
                                                      buffer_.max_capacity())]);
    }
  }

  void load(const char* data, std::size_t length, const std::string& source) override {
    rl::ByteReader r(data, length, source);
    char magic[sizeof(kMagic)];
    r.bytes(magic, sizeof(magic));
    if (std::memcmp(magic, kMagic, sizeof(kMagic)) != 0) {
      throw InputError(source + ": not sacnav experience-pool replay data (bad magic)");
    }
    if (r.pod<std::uint32_t>() != kFormatVersion) {
      throw InputError(source + ": unsupported experience-pool replay format version");
    }
    if ((r.pod<std::uint8_t>() != 0) != prioritized_) {
      throw InputError(source + ": replay data is from a run with " +
                       std::string(prioritized_ ? "uniform" : "prioritized") + " sampling");
    }
    std::vector<char> part;
    r.array(part);
    buffer_.load(part.data(), part.size(), source);
    if (prioritized_) {
      r.array(part);
      per_->load(part.data(), part.size(), source);
    }
    std::vector<double> pool_state;
    r.array(pool_state);
    pool_->set_state(pool_state, source);
    env_steps_ = r.pod<std::int64_t>();
    episodes_ended_ = r.pod<std::int32_t>();
    beta_ = r.pod<double>();
    stale_in_episode_ = r.pod<std::int64_t>();
    for (Window* win : {&pool_window_, &episode_window_}) {
      win->delta = r.pod<double>();
      win->entropy = r.pod<double>();
      win->alpha = r.pod<double>();
      win->updates = r.pod<std::int64_t>();
    }
    columns_ = r.pod<Columns>();
    for (std::int64_t k = 0; k < buffer_.size(); ++k) {
      episode_of_slot_[static_cast<std::size_t>((buffer_.oldest_slot() + k) %
                                                buffer_.max_capacity())] = r.pod<std::int32_t>();
    }
    if (r.remaining() != 0) throw InputError(source + ": replay data has trailing bytes");
  }

 private:
  struct Columns {
    double capacity{0.0}, fill{0.0}, oldest_age_episodes{0.0}, oldest_age_steps{0.0};
    double per_beta{0.0}, mean_priority_delta{kNaN}, stale_updates{0.0};
  };

  void set_capacity(std::int64_t capacity) {
    if (prioritized_) {
      per_->set_capacity(capacity);
    } else {
      buffer_.set_capacity(capacity);
    }
  }

  // Every pool.interval environment steps: feed the controller what was measured since last time.
  void adjust_pool() {
    PoolSignals s;
    s.env_steps = env_steps_;
    s.size = buffer_.size();
    s.entropy = pool_window_.mean_entropy();
    s.target_entropy = target_entropy_;
    s.alpha = pool_window_.mean_alpha();
    s.mean_abs_td = pool_window_.mean_delta();
    if (prioritized_ && settings_.pool.rule == "td" && pool_window_.updates > 0) {
      s.old_abs_td = per_->oldest_mean_abs_delta(settings_.pool.td_old_count);
    }
    set_capacity(pool_->adjust(s));
    pool_window_ = Window{};
  }

  ReplaySettings settings_;
  bool prioritized_;
  ReplayBuffer buffer_;
  std::unique_ptr<PrioritizedReplay> per_;
  std::unique_ptr<PoolController> pool_;
  double target_entropy_;
  bool td_needs_target_{false};
  std::vector<std::int32_t> episode_of_slot_;
  std::vector<float> delta_;
  std::int64_t env_steps_{0};
  std::int32_t episodes_ended_{0};
  double beta_{0.0};
  std::int64_t stale_in_episode_{0};
  Window pool_window_, episode_window_;
  Columns columns_;
};

class UniformReplay final : public ExperienceReplay {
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

std::unique_ptr<ExperienceReplay> make_experience_replay(const ReplaySpec& spec,
                                                         const std::string& source) {
  return std::make_unique<PoolReplay>(spec, source);
}

}  // namespace sacnav
