#include "sacnav/rl/replay/prioritized_replay.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "sacnav/core/error.hpp"

namespace sacnav {

namespace {

[[noreturn]] void bad_field(const std::string& source, const char* key, double value,
                            const char* expected) {
  throw InputError(source + ": key '" + key + "': " + expected + ", got " + std::to_string(value));
}

constexpr char kMagic[8] = {'S', 'A', 'C', 'N', 'V', 'P', 'E', 'R'};
constexpr std::uint32_t kFormatVersion = 1;

}  // namespace

void validate_per_config(const PerConfig& c, const std::string& source) {
  if (!(c.alpha >= 0.0 && c.alpha <= 1.0))
    bad_field(source, "replay.per.alpha", c.alpha, "expected [0, 1]");
  if (!(c.beta_start >= 0.0 && c.beta_start <= 1.0)) {
    bad_field(source, "replay.per.beta_start", c.beta_start, "expected [0, 1]");
  }
  if (!(c.beta_end >= 0.0 && c.beta_end <= 1.0)) {
    bad_field(source, "replay.per.beta_end", c.beta_end, "expected [0, 1]");
  }
  if (!(c.epsilon > 0.0 && std::isfinite(c.epsilon))) {
    bad_field(source, "replay.per.epsilon", c.epsilon, "expected > 0");
  }
  if (!(c.initial_max_priority > 0.0 &&
        c.initial_max_priority <= std::numeric_limits<float>::max())) {
    bad_field(source, "replay.per.initial_max_priority", c.initial_max_priority,
              "expected > 0 and finite in single precision");
  }
  if (c.weight_normalization != "batch_max" && c.weight_normalization != "global_min") {
    throw InputError(
        source +
        ": key 'replay.per.weight_normalization': expected batch_max or global_min, got '" +
        c.weight_normalization + "'");
  }
}

void validate_td_priority_config(const TdPriorityConfig& c, const std::string& source) {
  if (c.mode != "critic" && c.mode != "composite") {
    throw InputError(source + ": key 'replay.td_priority.mode': expected critic or composite" +
                     std::string(c.mode == "auto" ? " (auto is resolved from the algorithm)" : "") +
                     ", got '" + c.mode + "'");
  }
  const std::pair<const char*, double> weights[] = {{"replay.td_priority.eta", c.eta},
                                                    {"replay.td_priority.sigma", c.sigma},
                                                    {"replay.td_priority.phi", c.phi}};
  for (const auto& [key, value] : weights) {
    if (!(value >= 0.0 && std::isfinite(value))) bad_field(source, key, value, "expected >= 0");
  }
  if (c.mode == "composite" && c.eta + c.sigma + c.phi <= 0.0) {
    throw InputError(source +
                     ": replay.td_priority: eta, sigma and phi are all 0 (no priority signal)");
  }
}

bool needs_target_q_on_batch(const TdPriorityConfig& config) {
  return config.mode == "composite" && config.sigma > 0.0;
}

void td_priority(const TdTerms& t, int count, const TdPriorityConfig& config, float* delta) {
  SACNAV_DEMAND(t.td_q1 != nullptr && t.td_q2 != nullptr);
  SACNAV_DEMAND(config.mode == "critic" || config.mode == "composite");
  if (config.mode == "critic") {
    for (int i = 0; i < count; ++i)
      delta[i] = 0.5f * (std::fabs(t.td_q1[i]) + std::fabs(t.td_q2[i]));
    return;
  }
  const auto eta = static_cast<float>(config.eta);
  const auto sigma = static_cast<float>(config.sigma);
  const auto phi = static_cast<float>(config.phi);
  SACNAV_DEMAND(sigma == 0.0f || t.td_target != nullptr);
  SACNAV_DEMAND(phi == 0.0f || (t.actor_term != nullptr && t.target != nullptr));
  for (int i = 0; i < count; ++i) {
    const float td_q = 0.5f * (std::fabs(t.td_q1[i]) + std::fabs(t.td_q2[i]));
    float value = eta * td_q;
    if (sigma != 0.0f) value += sigma * std::fabs(t.td_target[i]);
    if (phi != 0.0f) {
      // Soft value of the policy's action minus the value of the stored action.
      const float q_data = std::min(t.td_q1[i], t.td_q2[i]) + t.target[i];
      const float td_pi = -t.actor_term[i] - q_data;
      value += phi * std::fabs(td_pi);
    }
    delta[i] = value;
  }
}

PrioritizedReplay::PrioritizedReplay(ReplayBuffer& buffer, const PerConfig& config)
    : buffer_(buffer),
      config_(config),
      tree_((validate_per_config(config, "per"), buffer.max_capacity()),
            config.weight_normalization == "global_min"),
      // Priorities are stored as floats: the maximum is kept as the float the tree holds.
      max_priority_(static_cast<float>(config.initial_max_priority)),
      synced_added_(buffer.total_added()) {
  for (std::int64_t k = 0; k < buffer_.size(); ++k) {
    tree_.set_leaf_only((buffer_.oldest_slot() + k) % buffer_.max_capacity(), max_priority_);
  }
  tree_.rebuild();
}

std::int64_t PrioritizedReplay::add(const float* obs, const float* action, float reward,
                                    const float* next_obs, bool terminal) {
  SACNAV_DEMAND(buffer_.total_added() == synced_added_);
  // The buffer evicts its oldest row when full; that slot must stop being sampled. Both leaves
  // go to the tree in one batched update (one leaf when the new row reuses the evicted slot).
  std::int64_t leaves[2];
  double priorities[2];
  int count = 0;
  if (buffer_.size() == buffer_.capacity()) {
    leaves[count] = buffer_.oldest_slot();
    priorities[count++] = 0.0;
  }
  const std::int64_t slot = buffer_.add(obs, action, reward, next_obs, terminal);
  if (count == 1 && leaves[0] == slot) count = 0;
  leaves[count] = slot;
  priorities[count++] = max_priority_;
  tree_.set_many(leaves, priorities, count);
  synced_added_ = buffer_.total_added();
  return slot;
}

std::int64_t PrioritizedReplay::set_capacity(std::int64_t capacity) {
  const std::int64_t first = buffer_.oldest_slot();
  const std::int64_t evicted = buffer_.set_capacity(capacity);
  for (std::int64_t k = 0; k < evicted; ++k) {
    tree_.set((first + k) % buffer_.max_capacity(), 0.0);
  }
  return evicted;
}

void PrioritizedReplay::sample(Batch& batch, double beta, Rng& rng) const {
  sample_slots(batch, beta, rng, true);
  buffer_.gather(batch.slot.data(), batch.size, batch);  // rows and stamps
}

void PrioritizedReplay::sample_indices(Batch& batch, double beta, Rng& rng) const {
  sample_slots(batch, beta, rng, true);
  for (int row = 0; row < batch.size; ++row) {
    batch.stamp[std::size_t(row)] = buffer_.stamp(batch.slot[std::size_t(row)]);
  }
}

void PrioritizedReplay::sample_slots(Batch& batch, double beta, Rng& rng,
                                     bool prefetch_rows) const {
  SACNAV_DEMAND(buffer_.size() > 0 && buffer_.total_added() == synced_added_);
  SACNAV_DEMAND(batch.size >= 1 && static_cast<std::size_t>(batch.size) <= batch.reward.size());
  const int n = batch.size;
  const double segment = tree_.total() / n;
  // One draw per equal segment of the total mass: slots come out in increasing tree order.
  // Masses are drawn in chunks on the stack (no allocation) and searched together.
  constexpr int kChunk = 64;
  double masses[kChunk];
  for (int first = 0; first < n; first += kChunk) {
    const int count = std::min(kChunk, n - first);
    for (int r = 0; r < count; ++r) masses[r] = (first + r + rng.uniform()) * segment;
    tree_.find_many(masses, &batch.slot[std::size_t(first)], count);
    // The rows (and their stamps) are read next: start loading each chunk's rows while the next
    // chunk is searched and the weights are computed.
    if (prefetch_rows) buffer_.prefetch_stamps(&batch.slot[std::size_t(first)], count);
  }
  double smallest = std::numeric_limits<double>::infinity();
  for (int row = 0; row < n; ++row)
    smallest = std::min(smallest, tree_.get(batch.slot[std::size_t(row)]));
  // w_i / max_j w_j = (p_i / p_ref)^-beta with p_ref the smallest priority the maximum refers to.
  const double reference =
      config_.weight_normalization == "global_min" ? tree_.min_positive() : smallest;
  for (int row = 0; row < n; ++row) {
    const double p = tree_.get(batch.slot[std::size_t(row)]);
    batch.weight[std::size_t(row)] =
        std::pow(static_cast<float>(reference / p), static_cast<float>(beta));
  }
}

int PrioritizedReplay::update_priorities(const std::int64_t* slots, const std::uint64_t* stamps,
                                         const float* delta, int count) {
  // Valid rows are collected in chunks on the stack and written to the tree together.
  constexpr int kChunk = 64;
  std::int64_t chunk_slots[kChunk];
  double chunk_priorities[kChunk];
  int ignored = 0;
  int pending = 0;
  for (int k = 0; k < count; ++k) {
    const std::int64_t slot = slots[k];
    if (!buffer_.is_live(slot) || buffer_.stamp(slot) != stamps[k]) {
      ++ignored;
      continue;
    }
    const double magnitude = std::fabs(static_cast<double>(delta[k]));
    if (!std::isfinite(magnitude)) {
      throw NumericalError("prioritized replay: non-finite TD error " + std::to_string(delta[k]) +
                           " for slot " + std::to_string(slot));
    }
    // Single precision is plenty for a sampling weight and about 3x faster than double pow.
    const double p = std::pow(static_cast<float>(magnitude + config_.epsilon),
                              static_cast<float>(config_.alpha));
    max_priority_ = std::max(max_priority_, p);
    chunk_slots[pending] = slot;
    chunk_priorities[pending] = p;
    if (++pending == kChunk) {
      tree_.set_many(chunk_slots, chunk_priorities, pending);
      pending = 0;
    }
  }
  if (pending > 0) tree_.set_many(chunk_slots, chunk_priorities, pending);
  return ignored;
}

int PrioritizedReplay::update_priorities(const Batch& batch, const float* delta) {
  return update_priorities(batch.slot.data(), batch.stamp.data(), delta, batch.size);
}

double PrioritizedReplay::beta(double progress) const {
  const double t = std::clamp(progress, 0.0, 1.0);
  return config_.beta_start + (config_.beta_end - config_.beta_start) * t;
}

double PrioritizedReplay::abs_delta(std::int64_t slot) const {
  const double p = tree_.get(slot);
  if (p <= 0.0) return 0.0;
  if (config_.alpha == 0.0) return 0.0;  // priorities carry no information at alpha = 0
  return std::max(0.0, std::pow(p, 1.0 / config_.alpha) - config_.epsilon);
}

double PrioritizedReplay::oldest_mean_abs_delta(std::int64_t count) const {
  const std::int64_t n = std::min(count, buffer_.size());
  if (n <= 0) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0.0;
  for (std::int64_t k = 0; k < n; ++k) {
    sum += abs_delta((buffer_.oldest_slot() + k) % buffer_.max_capacity());
  }
  return sum / static_cast<double>(n);
}

void PrioritizedReplay::save(std::vector<char>& out) const {
  out.clear();
  const auto put = [&out](const void* data, std::size_t length) {
    const char* bytes = static_cast<const char*>(data);
    out.insert(out.end(), bytes, bytes + length);
  };
  const std::int64_t max_capacity = buffer_.max_capacity();
  const std::int64_t size = buffer_.size();
  const std::uint64_t total_added = buffer_.total_added();
  put(kMagic, sizeof(kMagic));
  put(&kFormatVersion, sizeof(kFormatVersion));
  put(&max_capacity, sizeof(max_capacity));
  put(&size, sizeof(size));
  put(&total_added, sizeof(total_added));
  put(&max_priority_, sizeof(max_priority_));
  for (std::int64_t k = 0; k < size; ++k) {
    const double p = tree_.get((buffer_.oldest_slot() + k) % max_capacity);
    put(&p, sizeof(p));
  }
}

void PrioritizedReplay::load(const char* data, std::size_t length, const std::string& source) {
  constexpr std::size_t kHeader = sizeof(kMagic) + sizeof(std::uint32_t) + 3 * 8 + sizeof(double);
  if (length < kHeader) {
    throw InputError(source + ": prioritized replay data truncated (" + std::to_string(length) +
                     " bytes, header needs " + std::to_string(kHeader) + ")");
  }
  if (std::memcmp(data, kMagic, sizeof(kMagic)) != 0) {
    throw InputError(source + ": not sacnav prioritized replay data (bad magic)");
  }
  std::uint32_t version = 0;
  std::int64_t max_capacity = 0, size = 0;
  std::uint64_t total_added = 0;
  double max_priority = 0.0;
  const char* p = data + sizeof(kMagic);
  std::memcpy(&version, p, sizeof(version));
  p += sizeof(version);
  std::memcpy(&max_capacity, p, 8);
  std::memcpy(&size, p + 8, 8);
  std::memcpy(&total_added, p + 16, 8);
  std::memcpy(&max_priority, p + 24, 8);
  p += 32;
  if (version != kFormatVersion) {
    throw InputError(source + ": prioritized replay format version " + std::to_string(version) +
                     " is not supported");
  }
  if (max_capacity != buffer_.max_capacity() || size != buffer_.size() ||
      total_added != buffer_.total_added()) {
    throw InputError(source + ": prioritized replay data does not match the replay buffer (" +
                     std::to_string(size) + " of " + std::to_string(max_capacity) + " rows, " +
                     std::to_string(total_added) + " added; buffer has " +
                     std::to_string(buffer_.size()) + " of " +
                     std::to_string(buffer_.max_capacity()) + ", " +
                     std::to_string(buffer_.total_added()) + "): load the buffer first");
  }
  const std::size_t expected = kHeader + static_cast<std::size_t>(size) * sizeof(double);
  if (length != expected) {
    throw InputError(source + ": prioritized replay data " +
                     std::string(length < expected ? "truncated" : "has trailing bytes") + ": " +
                     std::to_string(expected) + " bytes expected, found " + std::to_string(length));
  }
  if (!(max_priority > 0.0 && max_priority <= std::numeric_limits<float>::max())) {
    throw InputError(source + ": prioritized replay max priority is invalid");
  }
  std::vector<double> priorities(static_cast<std::size_t>(size));
  if (size > 0) std::memcpy(priorities.data(), p, priorities.size() * sizeof(double));
  for (double value : priorities) {
    if (!(value > 0.0 && std::isfinite(value) && value <= max_priority)) {
      throw InputError(source + ": prioritized replay holds an invalid priority " +
                       std::to_string(value));
    }
  }
  tree_.clear();
  for (std::int64_t k = 0; k < size; ++k) {
    tree_.set_leaf_only((buffer_.oldest_slot() + k) % max_capacity,
                        priorities[static_cast<std::size_t>(k)]);
  }
  tree_.rebuild();
  // Format 1 stores doubles; the tree keeps floats (older checkpoints' priorities were floats
  // already, except initial_max_priority values that are not; those round to the nearest float,
  // and so does the maximum, which keeps every priority <= the maximum).
  max_priority_ = static_cast<float>(max_priority);
  synced_added_ = buffer_.total_added();
}

}  // namespace sacnav
