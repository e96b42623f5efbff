#include "rl/nn/pair_runner.hpp"

#include <c10/core/InferenceMode.h>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

extern "C" void openblas_set_num_threads(int threads) __attribute__((weak));
extern "C" int openblas_get_parallel() __attribute__((weak));

namespace sacnav::nn {
namespace {

// Spins before an atomic wait: long enough to bridge the gap between the tasks of one update
// (a few microseconds of serial work), short enough not to hold a core between updates.
constexpr int kSpins = 20000;

inline void pause() {
#if defined(__x86_64__)
  _mm_pause();
#else
  std::this_thread::yield();
#endif
}

std::atomic<bool> g_pair{false};

}  // namespace

bool pair_threads() {
  return g_pair.load(std::memory_order_relaxed);
}

void set_pair_threads(bool on) {
  g_pair.store(on, std::memory_order_relaxed);
}

PairRunner* update_pair(std::unique_ptr<PairRunner>& slot) {
  if (!pair_threads()) return nullptr;
  if (!slot) slot = std::make_unique<PairRunner>();
  return slot.get();
}

PairRunner::PairRunner() : worker_([this] { loop(); }) {}

PairRunner::~PairRunner() {
  post(nullptr, nullptr);  // the stop task
  worker_.join();
}

void PairRunner::post(void (*fn)(void*), void* arg) {
  fn_ = fn;
  arg_ = arg;
  posted_.fetch_add(1);
  if (worker_sleeping_.load()) {
    std::lock_guard<std::mutex> lock(mutex_);
    worker_wake_.notify_one();
  }
}

void PairRunner::join() {
  const std::int64_t want = posted_.load(std::memory_order_relaxed);
  for (int i = 0; i < kSpins; ++i) {
    if (done_.load(std::memory_order_acquire) == want) return;
    pause();
  }
  std::unique_lock<std::mutex> lock(mutex_);
  caller_sleeping_.store(true);
  caller_wake_.wait(lock, [&] { return done_.load() == want; });
  caller_sleeping_.store(false);
}

void PairRunner::loop() {
  // The learner's updates run in inference mode (no autograd); LibTorch keeps it per thread.
  c10::InferenceMode inference;
  // Single-threaded products on this thread too. OpenBLAS built with OpenMP takes its thread
  // count from the calling thread's OpenMP setting, which a new thread does not inherit: without
  // this its products ran on 2 threads here and the update lost its bit-identity with 1 thread
  // (measured with Debian's libopenblas0-openmp, docs/BENCHMARKS.md). With pthreads OpenBLAS the
  // count is global and already 1 in pair mode.
  if (openblas_get_parallel != nullptr && openblas_get_parallel() == 2 &&
      openblas_set_num_threads != nullptr) {
    openblas_set_num_threads(1);
  }
  std::int64_t seen = 0;
  for (;;) {
    bool ready = false;
    for (int i = 0; i < kSpins && !ready; ++i) {
      ready = posted_.load(std::memory_order_acquire) != seen;
      if (!ready) pause();
    }
    if (!ready) {
      std::unique_lock<std::mutex> lock(mutex_);
      worker_sleeping_.store(true);
      worker_wake_.wait(lock, [&] { return posted_.load() != seen; });
      worker_sleeping_.store(false);
    }
    ++seen;  // one task per post; run() never posts again before its join
    if (fn_ == nullptr) return;
    try {
      fn_(arg_);
    } catch (...) {
      failed_ = std::current_exception();
    }
    done_.fetch_add(1);
    if (caller_sleeping_.load()) {
      std::lock_guard<std::mutex> lock(mutex_);
      caller_wake_.notify_one();
    }
  }
}

}  // namespace sacnav::nn
