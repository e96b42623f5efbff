#pragma once
// Internal helper of the replay layer: large preallocated arrays (a 1M-transition buffer, its
// sum tree) are accessed at random, so with 4 KiB pages nearly every access also misses the TLB.
// Asking Linux for transparent huge pages on them (before their pages are first touched) removes
// most of those misses. Elsewhere it does nothing.
#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace sacnav::detail {

/// Asks the CPU to start loading the cache line at `address` (no effect on program state).
/// Written as inline assembly on x86-64 because GCC 12 drops __builtin_prefetch calls in some
/// loops as dead code (observed in ReplayBuffer::gather: no prefetch instruction was emitted).
inline void prefetch(const void* address) {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  asm volatile("prefetcht0 %0" : : "m"(*static_cast<const char*>(address)));
#else
  __builtin_prefetch(address);
#endif
}

/// Sizes `v` to `count` copies of `value`, requesting huge pages for its storage first.
template <class T>
void assign_huge(std::vector<T>& v, std::size_t count, const T& value) {
  v.clear();
  v.shrink_to_fit();
  v.reserve(count);
#if defined(__linux__) && defined(MADV_HUGEPAGE) && !defined(SACNAV_NO_HUGE_PAGES)
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const std::size_t bytes = count * sizeof(T);
  if (bytes >= 2 * kHuge) {
    const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
    const std::uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1);
    const std::uintptr_t last = (begin + bytes) & ~(kHuge - 1);
    if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
  }
#endif
  v.assign(count, value);
}

/// assign_huge() for `count` values starting on a 64-byte boundary inside `v`: returns the index
/// of the first one (the vector holds that many extra leading values).
template <class T>
std::size_t assign_huge_aligned(std::vector<T>& v, std::size_t count, const T& value) {
  static_assert(64 % sizeof(T) == 0, "element size must divide a cache line");
  constexpr std::size_t kLine = 64 / sizeof(T);
  assign_huge(v, count + kLine, value);
  const auto address = reinterpret_cast<std::uintptr_t>(v.data());
  const std::size_t base = ((address + 63) / 64 * 64 - address) / sizeof(T);
  v.resize(base + count);  // shrinking: no reallocation, the data stays where it is
  return base;
}

}  // namespace sacnav::detail
