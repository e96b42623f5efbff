// libFuzzer harness: the checkpoint sections of the replay — ReplayBuffer::load, then
// PrioritizedReplay::load on the rest, then PoolController::set_state — through their public
// headers. A section that loads must save back to the same bytes and sample consistent rows.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "sacnav/core/error.hpp"
#include "sacnav/core/rng.hpp"
#if __has_include("sacnav/rl/replay/replay_buffer.hpp")
#include "sacnav/rl/replay/experience_pool.hpp"
#include "sacnav/rl/replay/prioritized_replay.hpp"
#include "sacnav/rl/replay/replay_buffer.hpp"
#else
#include "sacnav/rl/experience_pool.hpp"
#include "sacnav/rl/prioritized_replay.hpp"
#include "sacnav/rl/replay_buffer.hpp"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Layout: u32 length of the buffer section, the buffer section, the PER section, then doubles
  // of a pool controller state.
  if (size < 4) return 0;
  std::uint32_t first = 0;
  std::memcpy(&first, data, 4);
  const char* rest = reinterpret_cast<const char*>(data) + 4;
  const std::size_t left = size - 4;
  const std::size_t buffer_bytes = first % (left + 1);
  constexpr int kObs = 3, kAct = 2;
  constexpr std::int64_t kCapacity = 8;
  sacnav::ReplayBuffer buffer(kObs, kAct, kCapacity);
  try {
    buffer.load(rest, buffer_bytes, "fuzz buffer");
  } catch (const sacnav::InputError&) {
    return 0;
  }
  std::vector<char> saved;
  buffer.save(saved);
  if (saved.size() != buffer_bytes || std::memcmp(saved.data(), rest, buffer_bytes) != 0) {
    std::abort();
  }
  sacnav::Rng rng(3);
  sacnav::Batch batch(4, kObs, kAct);
  if (buffer.size() > 0) buffer.sample_uniform(batch, rng);
  sacnav::PrioritizedReplay per(buffer, sacnav::PerConfig{});
  const char* per_data = rest + buffer_bytes;
  const std::size_t per_bytes = left - buffer_bytes;
  try {
    per.load(per_data, per_bytes, "fuzz per");
  } catch (const sacnav::InputError&) {
    return 0;
  }
  if (buffer.size() > 0) {
    per.sample(batch, 0.5, rng);
    for (int i = 0; i < batch.size; ++i) {
      if (!buffer.is_live(batch.slot[i])) std::abort();
    }
  }
  std::vector<char> per_saved;
  per.save(per_saved);
  sacnav::PoolConfig pool;
  pool.rule = "exploration";
  pool.min_capacity = 2;
  pool.max_capacity = kCapacity;
  auto controller = sacnav::make_pool_controller(pool, "fuzz pool");
  std::vector<double> state(per_saved.size() % 7);
  for (std::size_t i = 0; i < state.size() && i < per_bytes / 8; ++i) {
    std::memcpy(&state[i], per_data + 8 * i, 8);
  }
  try {
    controller->set_state(state, "fuzz pool state");
  } catch (const sacnav::InputError&) {
  }
  return 0;
}
