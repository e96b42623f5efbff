#include "sacnav/rl/replay/replay_buffer.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <type_traits>

#include "rl/replay/replay_memory.hpp"
#include "sacnav/core/error.hpp"

namespace sacnav {

namespace {

// Stamp of a slot that has never been written (no live transition can carry it).
constexpr std::uint64_t kNeverWritten = std::numeric_limits<std::uint64_t>::max();

// Checkpoint format: magic, version, shape, ring state, then the live rows oldest first.
constexpr char kMagic[8] = {'S', 'A', 'C', 'N', 'V', 'R', 'B', '1'};
constexpr std::uint32_t kFormatVersion = 1;

template <class T>
void put(std::vector<char>& out, const T& value) {
  static_assert(std::is_trivially_copyable<T>::value, "binary field");
  const char* bytes = reinterpret_cast<const char*>(&value);
  out.insert(out.end(), bytes, bytes + sizeof(T));
}

void put_bytes(std::vector<char>& out, const void* data, std::size_t length) {
  const char* bytes = static_cast<const char*>(data);
  out.insert(out.end(), bytes, bytes + length);
}

// Bounds-checked reader over a byte range; every failure names the source.
class Reader {
 public:
  Reader(const char* data, std::size_t length, const std::string& source)
      : data_(data), length_(length), source_(source) {}

  void bytes(void* destination, std::size_t count, const char* what) {
    if (count > length_ - position_) {
      throw InputError(source_ + ": replay buffer data truncated while reading " + what +
                       " (need " + std::to_string(count) + " bytes at offset " +
                       std::to_string(position_) + ", " + std::to_string(length_ - position_) +
                       " left)");
    }
    std::memcpy(destination, data_ + position_, count);
    position_ += count;
  }
  template <class T>
  T get(const char* what) {
    T value{};
    bytes(&value, sizeof(T), what);
    return value;
  }
  std::size_t remaining() const { return length_ - position_; }

 private:
  const char* data_;
  std::size_t length_;
  std::size_t position_{0};
  const std::string& source_;
};

std::size_t to_size(std::int64_t value) {
  return static_cast<std::size_t>(value);
}

}  // namespace

Batch::Batch(int batch_size, int obs_dim_, int action_dim_)
    : size(batch_size),
      obs_dim(obs_dim_),
      action_dim(action_dim_),
      obs(to_size(std::int64_t{batch_size} * obs_dim_)),
      action(to_size(std::int64_t{batch_size} * action_dim_)),
      reward(to_size(batch_size)),
      next_obs(to_size(std::int64_t{batch_size} * obs_dim_)),
      terminal(to_size(batch_size)),
      weight(to_size(batch_size), 1.0f),
      slot(to_size(batch_size), 0),
      stamp(to_size(batch_size), 0) {
  SACNAV_DEMAND(batch_size >= 1 && obs_dim_ >= 1 && action_dim_ >= 1);
}

ReplayBuffer::ReplayBuffer(int obs_dim, int action_dim, std::int64_t max_capacity)
    : obs_dim_(obs_dim),
      action_dim_(action_dim),
      max_capacity_(max_capacity),
      capacity_(max_capacity) {
  if (obs_dim < 1 || action_dim < 1) {
    throw InputError("replay buffer: obs_dim and action_dim must be >= 1, got " +
                     std::to_string(obs_dim) + " and " + std::to_string(action_dim));
  }
  if (max_capacity < 1) {
    throw InputError("replay buffer: max_capacity must be >= 1, got " +
                     std::to_string(max_capacity));
  }
  // One row per transition, padded to whole 64-byte lines, the first row line-aligned.
  // The stamp sits in the row's padding (8-byte aligned), so it comes with the row's lines.
  const std::size_t floats = 2 * to_size(obs_dim) + to_size(action_dim) + 2;
  stamp_offset_ = (floats + 1) / 2 * 2;
  row_stride_ = (stamp_offset_ + 2 + 15) / 16 * 16;
  row_base_ = detail::assign_huge_aligned(rows_, to_size(max_capacity) * row_stride_, 0.0f);
  for (std::int64_t slot = 0; slot < max_capacity; ++slot) set_stamp(slot, kNeverWritten);
}

std::int64_t ReplayBuffer::add(const float* obs, const float* action, float reward,
                               const float* next_obs, bool terminal) {
  // Full at the logical capacity: the oldest transition makes room.
  if (size_ == capacity_) {
    oldest_ = (oldest_ + 1) % max_capacity_;
    --size_;
  }
  const std::int64_t slot = next_slot();
  float* r = mutable_row(slot);
  const std::size_t od = to_size(obs_dim_);
  const std::size_t ad = to_size(action_dim_);
  std::memcpy(r, obs, sizeof(float) * od);
  std::memcpy(r + od, action, sizeof(float) * ad);
  r[od + ad] = reward;
  std::memcpy(r + od + ad + 1, next_obs, sizeof(float) * od);
  r[2 * od + ad + 1] = terminal ? 1.0f : 0.0f;
  set_stamp(slot, total_added_++);
  ++size_;
  return slot;
}

bool ReplayBuffer::is_live(std::int64_t slot) const {
  if (slot < 0 || slot >= max_capacity_) return false;
  // Distance from the oldest slot around the ring (no division: this runs per sampled row).
  std::int64_t offset = slot - oldest_;
  if (offset < 0) offset += max_capacity_;
  return offset < size_;
}

void ReplayBuffer::sample_uniform(Batch& batch, Rng& rng) const {
  SACNAV_DEMAND(size_ > 0);
  SACNAV_DEMAND(batch.obs_dim == obs_dim_ && batch.action_dim == action_dim_);
  SACNAV_DEMAND(batch.size >= 0 && to_size(batch.size) <= batch.reward.size());
  // Draw the slots first (the slot column doubles as scratch), then copy the rows.
  for (int row = 0; row < batch.size; ++row) {
    std::int64_t slot =
        oldest_ + static_cast<std::int64_t>(rng.below(static_cast<std::uint64_t>(size_)));
    if (slot >= max_capacity_) slot -= max_capacity_;
    batch.slot[to_size(row)] = slot;
    batch.weight[to_size(row)] = 1.0f;
  }
  gather(batch.slot.data(), batch.size, batch);
}

void ReplayBuffer::prefetch_stamps(const std::int64_t* slots, int count) const {
  for (int k = 0; k < count; ++k) detail::prefetch(row(slots[k]) + stamp_offset_);
}

void ReplayBuffer::gather(const std::int64_t* slots, int count, Batch& batch) const {
  SACNAV_DEMAND(batch.obs_dim == obs_dim_ && batch.action_dim == action_dim_);
  SACNAV_DEMAND(count >= 0 && to_size(count) <= batch.reward.size());
  const std::size_t od = to_size(obs_dim_);
  const std::size_t ad = to_size(action_dim_);
  // Rows are scattered over a large buffer: prefetch a few rows ahead so the misses overlap.
  constexpr int kAhead = 16;
  const auto prefetch = [&](std::int64_t slot) {
    const float* r = row(slot);
    detail::prefetch(r);
    if (row_stride_ > 16) detail::prefetch(r + 16);
  };
  for (int k = 0; k < std::min(count, kAhead); ++k) prefetch(slots[k]);
  for (int k = 0; k < count; ++k) {
    const std::int64_t slot = slots[k];
    SACNAV_ASSERT(slot >= 0 && slot < max_capacity_);
    if (k + kAhead < count) prefetch(slots[k + kAhead]);
    const std::size_t r = to_size(k);
    // Plain loops: the rows are short, a memcpy call per field costs more than the copy.
    const float* source = row(slot);
    float* obs = &batch.obs[r * od];
    float* next_obs = &batch.next_obs[r * od];
    float* action = &batch.action[r * ad];
    for (std::size_t i = 0; i < od; ++i) obs[i] = source[i];
    for (std::size_t i = 0; i < ad; ++i) action[i] = source[od + i];
    batch.reward[r] = source[od + ad];
    for (std::size_t i = 0; i < od; ++i) next_obs[i] = source[od + ad + 1 + i];
    batch.terminal[r] = source[2 * od + ad + 1];
    batch.slot[r] = slot;
    std::memcpy(&batch.stamp[r], source + stamp_offset_, sizeof(std::uint64_t));
  }
  batch.size = count;
}

std::int64_t ReplayBuffer::set_capacity(std::int64_t capacity) {
  if (capacity < 1 || capacity > max_capacity_) {
    throw InputError("replay buffer: capacity must be in [1, " + std::to_string(max_capacity_) +
                     "], got " + std::to_string(capacity));
  }
  capacity_ = capacity;
  // Shrinking below the fill evicts the oldest transitions; growing keeps everything.
  std::int64_t evicted = 0;
  if (size_ > capacity_) {
    evicted = size_ - capacity_;
    oldest_ = (oldest_ + evicted) % max_capacity_;
    size_ = capacity_;
  }
  return evicted;
}

void ReplayBuffer::save(std::vector<char>& out) const {
  const std::size_t od = to_size(obs_dim_);
  const std::size_t ad = to_size(action_dim_);
  out.clear();
  out.reserve(64 + to_size(size_) * (sizeof(float) * (2 * od + ad + 2) + sizeof(std::uint64_t)));
  put_bytes(out, kMagic, sizeof(kMagic));
  put(out, kFormatVersion);
  put(out, std::int32_t{obs_dim_});
  put(out, std::int32_t{action_dim_});
  put(out, max_capacity_);
  put(out, capacity_);
  put(out, oldest_);
  put(out, size_);
  put(out, total_added_);
  // Live rows, oldest first; each goes back to the same slot on load (priorities index slots).
  for (std::int64_t k = 0; k < size_; ++k) {
    const std::size_t s = to_size((oldest_ + k) % max_capacity_);
    put_bytes(out, row(std::int64_t(s)), sizeof(float) * (2 * od + ad + 2));
    put(out, stamp(std::int64_t(s)));
  }
}

void ReplayBuffer::load(const char* data, std::size_t length, const std::string& source) {
  Reader in(data, length, source);
  char magic[sizeof(kMagic)];
  in.bytes(magic, sizeof(magic), "the header");
  if (std::memcmp(magic, kMagic, sizeof(kMagic)) != 0) {
    throw InputError(source + ": not a sacnav replay buffer (bad magic)");
  }
  const auto version = in.get<std::uint32_t>("the format version");
  if (version != kFormatVersion) {
    throw InputError(source + ": replay buffer format version " + std::to_string(version) +
                     " is not supported (expected " + std::to_string(kFormatVersion) + ")");
  }
  const auto obs_dim = in.get<std::int32_t>("obs_dim");
  const auto action_dim = in.get<std::int32_t>("action_dim");
  const auto max_capacity = in.get<std::int64_t>("max_capacity");
  if (obs_dim != obs_dim_ || action_dim != action_dim_ || max_capacity != max_capacity_) {
    throw InputError(source + ": replay buffer shape mismatch: file has obs_dim " +
                     std::to_string(obs_dim) + ", action_dim " + std::to_string(action_dim) +
                     ", max_capacity " + std::to_string(max_capacity) + "; expected " +
                     std::to_string(obs_dim_) + ", " + std::to_string(action_dim_) + ", " +
                     std::to_string(max_capacity_));
  }
  State state;
  state.capacity = in.get<std::int64_t>("capacity");
  state.oldest = in.get<std::int64_t>("oldest");
  state.size = in.get<std::int64_t>("size");
  state.total_added = in.get<std::uint64_t>("total_added");
  if (state.capacity < 1 || state.capacity > max_capacity_ || state.oldest < 0 ||
      state.oldest >= max_capacity_ || state.size < 0 || state.size > state.capacity ||
      state.total_added < static_cast<std::uint64_t>(state.size)) {
    throw InputError(source + ": replay buffer state is inconsistent (capacity " +
                     std::to_string(state.capacity) + ", oldest " + std::to_string(state.oldest) +
                     ", size " + std::to_string(state.size) + ", total_added " +
                     std::to_string(state.total_added) + ")");
  }
  const std::size_t od = to_size(obs_dim_);
  const std::size_t ad = to_size(action_dim_);
  const std::size_t row_bytes = sizeof(float) * (2 * od + ad + 2) + sizeof(std::uint64_t);
  if (in.remaining() != to_size(state.size) * row_bytes) {
    throw InputError(source + ": replay buffer data " +
                     std::string(in.remaining() < to_size(state.size) * row_bytes
                                     ? "truncated"
                                     : "has trailing bytes") +
                     ": " + std::to_string(state.size) + " transitions need " +
                     std::to_string(to_size(state.size) * row_bytes) + " bytes, found " +
                     std::to_string(in.remaining()));
  }
  // Stamps must increase strictly from the oldest row to the newest and stay below total_added
  // (prioritized replay relies on them to reject stale priority updates).
  {
    std::uint64_t previous = 0;
    for (std::int64_t k = 0; k < state.size; ++k) {
      std::uint64_t stamp = 0;
      std::memcpy(&stamp,
                  data + (length - in.remaining()) + to_size(k) * row_bytes + row_bytes -
                      sizeof(std::uint64_t),
                  sizeof(stamp));
      if (stamp >= state.total_added || (k > 0 && stamp <= previous)) {
        throw InputError(source + ": replay buffer row " + std::to_string(k) +
                         " has an inconsistent insertion stamp " + std::to_string(stamp));
      }
      previous = stamp;
    }
  }
  // Validation done: nothing below can fail, so a bad file never leaves a half-loaded buffer.
  for (std::int64_t slot = 0; slot < max_capacity_; ++slot) set_stamp(slot, kNeverWritten);
  for (std::int64_t k = 0; k < state.size; ++k) {
    const std::size_t s = to_size((state.oldest + k) % max_capacity_);
    in.bytes(mutable_row(std::int64_t(s)), sizeof(float) * (2 * od + ad + 2), "a transition");
    in.bytes(mutable_row(std::int64_t(s)) + stamp_offset_, sizeof(std::uint64_t), "stamp");
  }
  capacity_ = state.capacity;
  oldest_ = state.oldest;
  size_ = state.size;
  total_added_ = state.total_added;
}

}  // namespace sacnav
