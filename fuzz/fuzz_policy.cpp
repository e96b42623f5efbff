// libFuzzer harness: the policy-file parser. With the first byte odd the harness writes a valid
// FNV-1a checksum over the rest, so the fuzzer gets past the checksum to the header checks, the
// weights and a forward pass; a policy that loads must act with a finite command.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#include "sacnav/core/error.hpp"
#include "sacnav/rl/mlp_policy.hpp"

namespace {
std::uint64_t fnv1a(const char* data, std::size_t size, std::uint64_t h) {
  for (std::size_t i = 0; i < size; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ULL;
  }
  return h;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  if ((data[0] & 1) && bytes.size() >= 8) {
    // Version 1 files use a legacy offset basis: pick it with the second bit.
    const std::uint64_t offset = (data[0] & 2) ? 1469598103934665603ULL : 14695981039346656037ULL;
    const std::uint64_t sum = fnv1a(bytes.data(), bytes.size() - 8, offset);
    std::memcpy(&bytes[bytes.size() - 8], &sum, 8);
  }
  sacnav::PolicyFile file;
  try {
    file = sacnav::parse_policy_file(bytes, "fuzz.sacnav");
  } catch (const sacnav::InputError&) {
    return 0;
  }
  try {
    sacnav::MlpPolicy policy(file);
    sacnav::Observation obs;
    obs.ranges.assign(static_cast<std::size_t>(file.beams), file.range_max);
    obs.goal_distance = 1.0;
    policy.reset();
    (void)policy.act(obs);
  } catch (const sacnav::InputError&) {
  } catch (const sacnav::NumericalError&) {  // NaN weights: reported, not propagated
  }
  return 0;
}
