// The checkpoint file format: see checkpoint.hpp.
#include "rl/train/checkpoint.hpp"

#include <algorithm>
#include <cstring>
#include <utility>

#include "sacnav/core/config.hpp"
#include "sacnav/core/error.hpp"

namespace sacnav::training {

namespace {

constexpr char kMagicV1[8] = {'S', 'A', 'C', 'N', 'C', 'K', 'P', '1'};
constexpr char kMagicV2[8] = {'S', 'A', 'C', 'N', 'C', 'K', 'P', '2'};
constexpr char kMagicV3[8] = {'S', 'A', 'C', 'N', 'C', 'K', 'P', '3'};

// Keys added after checkpoint version 1: top-level keys and keys one level down ("sac.x").
const char* const kNewKeys[] = {"eval_sampled",
                                "eval_worlds",
                                "td3",
                                "n_step",
                                "envs",
                                "sac.critic_layer_norm",
                                "nav.plan_probability",
                                "nav.plan_lookahead",
                                "nav.plan_clearance",
                                "curriculum"};

// The lines of `key` (a line "key:" at `indent` and the deeper-indented lines after it) in a
// block-style YAML text, as [begin, end) offsets; begin == npos if absent.
std::pair<std::size_t, std::size_t> find_block(const std::string& text, const std::string& key,
                                               std::size_t indent, std::size_t from,
                                               std::size_t to) {
  const std::string head = std::string(indent, ' ') + key + ":";
  std::size_t pos = from;
  while (pos < to) {
    const std::size_t eol = std::min(text.find('\n', pos), to);
    if (text.compare(pos, head.size(), head) == 0) {
      std::size_t end = eol == to ? to : eol + 1;
      while (end < to) {
        const std::size_t next = std::min(text.find('\n', end), to);
        const std::size_t spaces = text.find_first_not_of(' ', end) - end;
        if (spaces <= indent) break;
        end = next == to ? to : next + 1;
      }
      return {pos, end};
    }
    pos = eol == to ? to : eol + 1;
  }
  return {std::string::npos, std::string::npos};
}

std::string without_new_default_keys(std::string text, const std::string& defaults) {
  for (const std::string key : kNewKeys) {
    const std::size_t dot = key.find('.');
    std::size_t from = 0, to = text.size(), dfrom = 0, dto = defaults.size(), indent = 0;
    std::string leaf = key;
    if (dot != std::string::npos) {
      const auto parent = find_block(text, key.substr(0, dot), 0, 0, text.size());
      const auto dparent = find_block(defaults, key.substr(0, dot), 0, 0, defaults.size());
      if (parent.first == std::string::npos || dparent.first == std::string::npos) continue;
      from = parent.first, to = parent.second, dfrom = dparent.first, dto = dparent.second;
      indent = 2;
      leaf = key.substr(dot + 1);
    }
    const auto block = find_block(text, leaf, indent, from, to);
    const auto dblock = find_block(defaults, leaf, indent, dfrom, dto);
    if (block.first == std::string::npos || dblock.first == std::string::npos) continue;
    if (text.compare(block.first, block.second - block.first, defaults, dblock.first,
                     dblock.second - dblock.first) == 0) {
      text.erase(block.first, block.second - block.first);
    }
  }
  return text;
}

}  // namespace

std::uint64_t run_fingerprint(const TrainConfig& config) {
  TrainConfig c = config;
  c.episodes = 0;
  c.steps = 0;
  c.threads = 1;
  c.checkpoint_every = 0;
  // Keys added after checkpoint version 1 are dropped from the (block-style) YAML text while
  // they hold their defaults, so the fingerprint of an older run is unchanged.
  const std::string text =
      without_new_default_keys(config_to_yaml(c), config_to_yaml(TrainConfig{}));
  return rl::fnv1a64(text.data(), text.size(), rl::kFnvOffsetLegacy);
}

void begin_checkpoint(std::vector<char>& out, const TrainConfig& config, int version) {
  rl::ByteWriter w(out);
  w.bytes(version >= 3 ? kMagicV3 : kMagicV2, sizeof(kMagicV2));
  w.pod<std::uint64_t>(run_fingerprint(config));
}

void seal_checkpoint(std::vector<char>& out) {
  const std::uint64_t hash = rl::fnv1a64(out.data(), out.size());
  rl::ByteWriter w(out);
  w.pod<std::uint64_t>(hash);
}

OpenedCheckpoint open_checkpoint(const std::string& bytes, const std::string& path,
                                 const std::string& dir, const TrainConfig& config) {
  OpenedCheckpoint opened;
  const std::size_t magic = sizeof(kMagicV2);
  if (bytes.size() >= magic + 16 && std::memcmp(bytes.data(), kMagicV3, magic) == 0) {
    opened.version = 3;
  } else if (bytes.size() >= magic + 16 && std::memcmp(bytes.data(), kMagicV2, magic) == 0) {
    opened.version = 2;
  } else if (bytes.size() >= magic + 16 && std::memcmp(bytes.data(), kMagicV1, magic) == 0) {
    opened.version = 1;
  } else {
    throw InputError(path + ": not a sacnav checkpoint (bad magic or too short)");
  }
  std::uint64_t stored = 0;
  std::memcpy(&stored, bytes.data() + bytes.size() - 8, 8);
  const std::uint64_t offset = opened.version >= 2 ? rl::kFnvOffset : rl::kFnvOffsetLegacy;
  if (rl::fnv1a64(bytes.data(), bytes.size() - 8, offset) != stored) {
    throw InputError(path + ": checkpoint is truncated or corrupted (checksum mismatch)");
  }
  std::uint64_t fingerprint = 0;
  std::memcpy(&fingerprint, bytes.data() + magic, 8);
  if (fingerprint != run_fingerprint(config)) {
    throw InputError(path + ": checkpoint belongs to a different run configuration than " + dir +
                     "/config.yaml");
  }
  opened.body_begin = magic + 8;
  opened.body_end = bytes.size() - 8;
  return opened;
}

}  // namespace sacnav::training
