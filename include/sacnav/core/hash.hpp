#pragma once
// FNV-1a 64 (Fowler, Noll, Vo), the one hash of sacnav's file checksums (policy files,
// checkpoints) and of the experiment runner's shard assignment.
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace sacnav {

/// The standard offset basis. Files written before 2026-12-15 used kFnvOffsetLegacy, a digit short.
inline constexpr std::uint64_t kFnvOffset = 14695981039346656037ULL;
inline constexpr std::uint64_t kFnvOffsetLegacy = 1469598103934665603ULL;
inline constexpr std::uint64_t kFnvPrime = 1099511628211ULL;

/// FNV-1a 64 of `size` bytes from `offset` (the standard basis unless another is given).
inline std::uint64_t fnv1a64(const char* data, std::size_t size,
                             std::uint64_t offset = kFnvOffset) {
  std::uint64_t h = offset;
  for (std::size_t i = 0; i < size; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= kFnvPrime;
  }
  return h;
}
inline std::uint64_t fnv1a64(std::string_view text) {
  return fnv1a64(text.data(), text.size());
}

}  // namespace sacnav
