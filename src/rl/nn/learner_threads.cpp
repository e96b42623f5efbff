// Learner threads and the sgemm reference timing (see learner_threads.hpp).
#include "sacnav/rl/nn/learner_threads.hpp"

#include <ATen/ATen.h>
#include <ATen/Parallel.h>
#include <c10/core/InferenceMode.h>

#include <chrono>
#include <ctime>

#include "rl/nn/network.hpp"
#include "rl/nn/pair_runner.hpp"
#include "sacnav/core/error.hpp"

extern "C" void openblas_set_num_threads(int threads) __attribute__((weak));
extern "C" int openblas_get_parallel() __attribute__((weak));
extern "C" int openblas_get_num_threads() __attribute__((weak));
extern "C" char* openblas_get_corename() __attribute__((weak));
extern "C" char* openblas_get_config() __attribute__((weak));

namespace sacnav {

void set_learner_threads(int threads) {
  SACNAV_DEMAND(threads >= 1);
  static bool interop_set = false;
  if (!interop_set) {
    try {
      at::set_num_interop_threads(1);
    } catch (const std::exception&) {
      // Already started by an earlier parallel call: keep it.
    }
    interop_set = true;
  }
  // OpenBLAS built with pthreads keeps its own pool beside LibTorch's OpenMP pool; both spin
  // between calls, so with N threads each they fight over the cores. Then the matrix products
  // (nearly all the work) get the N threads and ATen's element-wise ops run on one. OpenBLAS
  // built with OpenMP shares LibTorch's pool, so both get N.
  // With exactly 2 threads the CPU update runs its independent halves (the twin critics' passes,
  // the critics' and the actor's Adam) on two threads of its own
  // (nn::PairRunner), each product single-threaded: measured faster than OpenBLAS's own 2-thread
  // products at every net size (docs/BENCHMARKS.md), and the same bits as 1 thread. More
  // threads: the products get them (OpenBLAS's pool).
  const bool pair = threads == 2;
  set_learner_threads_blas_only(pair ? 1 : threads);
  nn::set_pair_threads(pair);
}

void set_learner_threads_blas_only(int threads) {
  SACNAV_DEMAND(threads >= 1);
  nn::set_pair_threads(false);
  const int blas_parallel = openblas_get_parallel != nullptr ? openblas_get_parallel() : -1;
  at::set_num_threads(blas_parallel == 1 ? 1 : threads);
  if (openblas_set_num_threads != nullptr) openblas_set_num_threads(threads);
}

std::string learner_threading() {
  const int blas_parallel = openblas_get_parallel != nullptr ? openblas_get_parallel() : -1;
  const char* blas = blas_parallel == 0   ? "openblas-serial"
                     : blas_parallel == 1 ? "openblas-pthreads"
                     : blas_parallel == 2 ? "openblas-openmp"
                                          : "not openblas";
  std::string out = std::string(blas);
  // The kernel OpenBLAS picked for this CPU (or the one OPENBLAS_CORETYPE forces) and its build.
  if (openblas_get_corename != nullptr) out += " core " + std::string(openblas_get_corename());
  if (openblas_get_num_threads != nullptr) {
    out += ", blas threads " + std::to_string(openblas_get_num_threads());
  }
  out += ", aten threads " + std::to_string(at::get_num_threads()) + ", interop threads " +
         std::to_string(at::get_num_interop_threads());
  if (nn::pair_threads()) out += ", update on 2 threads (twin halves)";
  if (openblas_get_config != nullptr) out += " (" + std::string(openblas_get_config()) + ")";
  return out;
}

std::string learner_blas_core() {
  return openblas_get_corename != nullptr ? std::string(openblas_get_corename()) : std::string();
}

bool cuda_available() {
  return at::hasCUDA();
}

double time_gemm_shapes(const std::vector<std::array<int, 5>>& shapes, int repeats,
                        const std::string& device, double* cpu_seconds, int blas_threads) {
  c10::InferenceMode guard;
  const int pool_before = openblas_get_num_threads != nullptr ? openblas_get_num_threads() : 0;
  const bool set_pool = blas_threads > 0 && openblas_set_num_threads != nullptr;
  if (set_pool) openblas_set_num_threads(blas_threads);
  const at::Device dev = nn::parse_device(device);
  const auto opts = at::TensorOptions().dtype(at::kFloat).device(dev);
  struct Product {
    at::Tensor a, b, c;
  };
  std::vector<Product> products;
  for (const auto& s : shapes) {
    Product p;
    p.a = s[3] ? at::randn({s[1], s[0]}, opts).t() : at::randn({s[0], s[1]}, opts);
    p.b = s[4] ? at::randn({s[2], s[1]}, opts).t() : at::randn({s[1], s[2]}, opts);
    p.c = at::zeros({s[0], s[2]}, opts);
    products.push_back(p);
  }
  // Each product is repeated on its own matrices (hot in cache): the best case for that shape.
  auto cpu_now = [] {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  };
  double total = 0.0, cpu_total = 0.0;
  for (auto& p : products) {
    at::mm_out(p.c, p.a, p.b);
    if (!dev.is_cpu()) p.c.sum().item<float>();
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_now();
    for (int r = 0; r < repeats; ++r) at::mm_out(p.c, p.a, p.b);
    if (!dev.is_cpu()) p.c.sum().item<float>();
    total += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu_total += cpu_now() - c0;
  }
  if (set_pool && pool_before > 0) openblas_set_num_threads(pool_before);
  if (cpu_seconds != nullptr) *cpu_seconds = cpu_total / repeats;
  return total / repeats;
}

}  // namespace sacnav
