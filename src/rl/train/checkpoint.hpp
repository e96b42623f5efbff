#pragma once
// The checkpoint file format (internal to the train room). One file, checkpoint/state.bin,
// written atomically:
//   8 bytes  magic "SACNCKP3" (version 2: "SACNCKP2", version 1: "SACNCKP1")
//   u64      run fingerprint (FNV-1a 64 of the config's YAML without budget, threads, cadence)
//   ...      the loop's progress, RNG states, the best evaluation (version 2), the agent's and
//            the replay's blobs (see Run::checkpoint in trainer.cpp). Version 3 (envs > 1):
//            the episodes in flight and streams of every training environment; a run with one
//            environment writes version 2, as single-environment builds did.
//   u64      FNV-1a 64 of every byte before it (version 1: the legacy offset basis)
#include <cstdint>
#include <string>
#include <vector>

#include "rl/binary_io.hpp"
#include "sacnav/rl/train/train_config.hpp"

namespace sacnav::training {

inline constexpr int kCheckpointVersion = 3;

/// The fields that define the run (everything but the budget, threads and checkpoint cadence).
/// Sections added after version 1 are left out while they hold their defaults, so runs started
/// by an older build keep resuming.
std::uint64_t run_fingerprint(const TrainConfig& config);

/// Starts a checkpoint of `version` (2 or 3) in `out`: magic and fingerprint.
void begin_checkpoint(std::vector<char>& out, const TrainConfig& config, int version);
/// Appends the checksum.
void seal_checkpoint(std::vector<char>& out);

/// A checked checkpoint's body (after magic and fingerprint, before the checksum).
struct OpenedCheckpoint {
  int version{kCheckpointVersion};
  std::size_t body_begin{0}, body_end{0};
};
/// Checks magic, checksum and fingerprint of `bytes` (read from `path`, run folder `dir`);
/// throws InputError naming the file.
OpenedCheckpoint open_checkpoint(const std::string& bytes, const std::string& path,
                                 const std::string& dir, const TrainConfig& config);

}  // namespace sacnav::training
