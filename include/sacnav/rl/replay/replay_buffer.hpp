#pragma once
// Torch-free experience storage shared by uniform replay (SAC), prioritized replay (PER-SAC) and
// the adjustable experience pool (EP-PER-SAC).
//
// Storage is preallocated once for `max_capacity` transitions in contiguous arrays. A logical
// capacity C_t <= max_capacity may be changed at any time (the experience-pool controller does):
// the live transitions are the ring range [oldest, oldest + size) modulo max_capacity. Adding when
// size == capacity evicts the oldest transition; shrinking evicts the oldest ones; growing never
// drops data. Nothing allocates after construction.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "sacnav/core/rng.hpp"

namespace sacnav {

/// A sampled minibatch, row-major, preallocated for `batch_size` rows.
struct Batch {
  int size{0};
  int obs_dim{0};
  int action_dim{0};
  std::vector<float> obs;            ///< size x obs_dim
  std::vector<float> action;         ///< size x action_dim, in [-1, 1] (network units)
  std::vector<float> reward;         ///< size
  std::vector<float> next_obs;       ///< size x obs_dim
  std::vector<float> terminal;       ///< size, 1 if the episode terminated (no bootstrap)
  std::vector<float> weight;         ///< size, importance-sampling weights (1 for uniform)
  std::vector<std::int64_t> slot;    ///< size, storage slot of each row
  std::vector<std::uint64_t> stamp;  ///< size, insertion stamp of each row (detects overwrites)

  Batch() = default;
  Batch(int batch_size, int obs_dim, int action_dim);
};

class ReplayBuffer {
 public:
  ReplayBuffer(int obs_dim, int action_dim, std::int64_t max_capacity);

  /// Stores one transition; returns its slot. Evicts the oldest if full at the current capacity.
  std::int64_t add(const float* obs, const float* action, float reward, const float* next_obs,
                   bool terminal);
  /// Uniformly samples batch.size rows (with replacement) from the live transitions.
  void sample_uniform(Batch& batch, Rng& rng) const;
  /// Copies the given slots into the batch rows (weights untouched).
  void gather(const std::int64_t* slots, int count, Batch& batch) const;

  /// Sets the logical capacity (1 <= capacity <= max_capacity); shrinking evicts the oldest.
  /// Returns the number of transitions evicted.
  std::int64_t set_capacity(std::int64_t capacity);

  std::int64_t size() const { return size_; }
  std::int64_t capacity() const { return capacity_; }
  std::int64_t max_capacity() const { return max_capacity_; }
  /// Slot of the oldest live transition (valid when size() > 0).
  std::int64_t oldest_slot() const { return oldest_; }
  /// Slot the next add() writes.
  std::int64_t next_slot() const { return (oldest_ + size_) % max_capacity_; }
  /// True if `slot` holds a live transition.
  bool is_live(std::int64_t slot) const;
  /// Monotonic insertion counter of the transition in `slot` (how many were added before it).
  std::uint64_t stamp(std::int64_t slot) const {
    std::uint64_t value;
    std::memcpy(&value, row(slot) + stamp_offset_, sizeof(value));
    return value;
  }
  /// Hints the cache that stamp() of these slots will be read soon (no effect on the state).
  void prefetch_stamps(const std::int64_t* slots, int count) const;
  /// Total transitions ever added.
  std::uint64_t total_added() const { return total_added_; }
  int obs_dim() const { return obs_dim_; }
  int action_dim() const { return action_dim_; }

  /// Row `slot` of the contiguous storage: obs, action, reward, next_obs, terminal (floats, in
  /// that order, obs_dim + action_dim + 1 + obs_dim + 1 of them). One transition is one row
  /// aligned to 64 bytes, so sampling a transition touches as few cache lines as possible.
  const float* row(std::int64_t slot) const {
    return rows_.data() + row_base_ + static_cast<std::size_t>(slot) * row_stride_;
  }
  /// Restores the complete state (checkpoint resume). Sizes must match.
  struct State {
    std::int64_t capacity{0}, oldest{0}, size{0};
    std::uint64_t total_added{0};
  };
  State state() const { return {capacity_, oldest_, size_, total_added_}; }
  /// Binary serialization of storage and state (for checkpoints).
  void save(std::vector<char>& out) const;
  /// Throws InputError (naming `source`) if the data is truncated or does not match the shape.
  void load(const char* data, std::size_t length, const std::string& source);

 private:
  float* mutable_row(std::int64_t slot) {
    return rows_.data() + row_base_ + static_cast<std::size_t>(slot) * row_stride_;
  }
  void set_stamp(std::int64_t slot, std::uint64_t value) {
    std::memcpy(mutable_row(slot) + stamp_offset_, &value, sizeof(value));
  }

  int obs_dim_;
  int action_dim_;
  std::int64_t max_capacity_;
  std::int64_t capacity_;
  std::int64_t oldest_{0};
  std::int64_t size_{0};
  std::uint64_t total_added_{0};
  // max_capacity rows of row_stride_ floats from rows_[row_base_] (64-byte aligned, a multiple
  // of 16 floats each): the transition's floats, then its stamp (8 bytes at stamp_offset_).
  std::vector<float> rows_;
  std::size_t row_base_{0};
  std::size_t row_stride_{0};
  std::size_t stamp_offset_{0};
};

}  // namespace sacnav
