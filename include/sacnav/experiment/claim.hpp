#pragma once
// Claim files: how many processes on many machines share one results folder. A run is claimed by
// creating <claims>/<tag>.claim atomically (written to a unique temporary file, then link(), which
// fails if the claim exists: the file appears complete or not at all, also on NFS). The claim
// holds host, PID, start time and a heartbeat that its holder refreshes; a claim whose heartbeat
// is older than `stale_after` seconds is stale and may be taken over (the run then resumes from
// its checkpoint). Of the processes that find one claim stale, the one that creates its takeover
// ticket (<tag>.claim.takeover.<token>.<level>, link() again) replaces it, by rename(), so the
// claim path never goes missing in between. Clocks of the machines sharing a folder must agree
// (NTP) to within a small fraction of `stale_after`. Every worker start is also recorded, one line
// each, in <claims>/<tag>.history (host, PID, time, step: train, resume, eval or baseline).
#include <cstdint>
#include <optional>
#include <string>

namespace sacnav {

/// The contents of a claim file.
struct ClaimInfo {
  std::string host;
  std::int64_t pid{0};
  double start_time{0.0};  ///< seconds since the Unix epoch
  double heartbeat{0.0};   ///< seconds since the Unix epoch, refreshed by the holder
  std::string token;       ///< unique per acquisition (host, PID, time, random)
};

/// Reads a claim file; nullopt if it does not exist or cannot be parsed (being replaced).
std::optional<ClaimInfo> read_claim(const std::string& path);
/// Seconds since the Unix epoch (wall clock).
double unix_time_now();

/// A claim held by this process. Movable, not copyable; the destructor does not release (a
/// process that dies leaves its claim to go stale).
class Claim {
 public:
  /// Tries to claim `path`: creates it if absent, or takes it over if its heartbeat is older than
  /// `stale_after` seconds. nullopt if another holder's claim is live (or won a race).
  static std::optional<Claim> try_acquire(const std::string& path, double stale_after);

  /// Rewrites the heartbeat. Returns false if the claim is no longer ours (taken over as stale).
  bool refresh();
  /// Removes the claim file if it is still ours.
  void release();
  const ClaimInfo& info() const { return info_; }
  const std::string& path() const { return path_; }

 private:
  Claim(std::string path, ClaimInfo info) : path_(std::move(path)), info_(std::move(info)) {}
  std::string path_;
  ClaimInfo info_;
};

}  // namespace sacnav
