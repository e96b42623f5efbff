#pragma once
// Two-thread fork/join for the learner's independent halves of an update (internal to
// sacnav::rl): the twin critics' passes and the critics' and the actor's Adam steps. One
// persistent worker thread; run(f0, f1) runs f1 on the worker and f0 on the caller and returns
// when both are done. No allocation per call (the callables are passed by address), so the update
// stays allocation-free; the worker runs in LibTorch's inference mode, as the updates do. It spins
// briefly between tasks (an update hands it several in a row), then sleeps on a condition
// variable until the next one.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <type_traits>

namespace sacnav::nn {

class PairRunner {
 public:
  PairRunner();
  ~PairRunner();
  PairRunner(const PairRunner&) = delete;
  PairRunner& operator=(const PairRunner&) = delete;

  /// Runs `f0` here and `f1` on the worker, concurrently; returns when both have returned. An
  /// exception from either is rethrown here (f0's first) once both are done.
  template <typename F0, typename F1>
  void run(F0&& f0, F1&& f1) {
    using Second = std::remove_reference_t<F1>;
    post(&call<Second>, const_cast<void*>(static_cast<const void*>(&f1)));
    std::exception_ptr here;
    try {
      f0();
    } catch (...) {
      here = std::current_exception();
    }
    join();
    std::exception_ptr there = failed_;
    failed_ = nullptr;  // a worker's exception belongs to this run only
    if (here) std::rethrow_exception(here);
    if (there) std::rethrow_exception(there);
  }

  /// Tasks the worker has run since construction (tests).
  std::int64_t tasks() const { return done_.load(std::memory_order_acquire); }

 private:
  template <typename F>
  static void call(void* f) {
    (*static_cast<F*>(f))();
  }
  void post(void (*fn)(void*), void* arg);
  void join();
  void loop();

  void (*fn_)(void*){nullptr};
  void* arg_{nullptr};
  std::exception_ptr failed_;
  std::atomic<std::int64_t> posted_{0};  ///< tasks handed to the worker (fn_ null: stop)
  std::atomic<std::int64_t> done_{0};    ///< tasks the worker finished
  // Sleeping after the spins: each side sets its flag under the mutex, re-checks its counter,
  // then waits; the other side bumps the counter, then wakes it if the flag is set (both
  // sequentially consistent, so one of the two always sees the other).
  std::mutex mutex_;
  std::condition_variable worker_wake_, caller_wake_;
  std::atomic<bool> worker_sleeping_{false}, caller_sleeping_{false};
  std::thread worker_;
};

/// f0 and f1 (independent) on the two threads of `pair`, or one after the other when it is null.
template <typename F0, typename F1>
void run_both(PairRunner* pair, F0&& f0, F1&& f1) {
  if (pair != nullptr) {
    pair->run(f0, f1);
  } else {
    f0();
    f1();
  }
}

/// An agent's worker for its update: null while pair_threads() is off, else the runner in `slot`
/// (made on first use, so an agent that never updates on two threads starts no thread).
PairRunner* update_pair(std::unique_ptr<PairRunner>& slot);

/// True when set_learner_threads chose the two-thread update (2 threads, see learner_threads.hpp).
bool pair_threads();
/// Tests and benchmarks: turn the two-thread update on or off independently of
/// set_learner_threads (it does not change the BLAS pool).
void set_pair_threads(bool on);

}  // namespace sacnav::nn
