#pragma once
// Threads and BLAS of the learner's networks (LibTorch + OpenBLAS). Torch-free header.
#include <array>
#include <string>
#include <vector>

namespace sacnav {

/// Sets the learner's threads. 2: the CPU update runs its independent halves (the twin critics'
/// passes, the critics' and the actor's Adam) on two threads of its own with single-threaded
/// products (the same bits as 1 thread). Otherwise OpenBLAS's pool gets
/// `threads`. LibTorch's intra-op pool gets the BLAS thread count if OpenBLAS shares it (OpenMP
/// build) or 1 if OpenBLAS has its own (pthreads build), so the two pools never oversubscribe
/// the cores; inter-op threads 1.
void set_learner_threads(int threads);
/// `threads` in OpenBLAS's pool for the products and the update on one thread, whatever the
/// count: what set_learner_threads(2) did before the two-thread update (benchmarks compare).
void set_learner_threads_blas_only(int threads);
/// The BLAS in use, its kernel and the thread pools, e.g. "openblas-pthreads core Haswell, blas
/// threads 1, aten threads 1, interop threads 1 (OpenBLAS 0.3.21 DYNAMIC_ARCH ...)" (for logs and
/// benchmarks; the kernel is OpenBLAS's own choice for this CPU unless OPENBLAS_CORETYPE forces
/// one).
std::string learner_threading();
/// The OpenBLAS kernel in use ("Zen", "Haswell", ...), or "" if the BLAS is not OpenBLAS.
std::string learner_blas_core();
/// True if LibTorch was built with CUDA and a device is present.
bool cuda_available();
/// Seconds for one pass over the given matrix products ({m, k, n, transpose_a, transpose_b}:
/// C[m,n] = A B with A m x k, B k x n) through the same BLAS the updates use, on `device`, each
/// product timed over `repeats` back-to-back runs on its own matrices (hot cache, the best case):
/// the sgemm reference of `sacnav bench learner`. `cpu_seconds`, if given, receives the process
/// CPU time of one pass. `blas_threads` > 0 runs the products with that many OpenBLAS threads
/// and restores the pool after (the two-thread update keeps it at 1).
double time_gemm_shapes(const std::vector<std::array<int, 5>>& shapes, int repeats,
                        const std::string& device, double* cpu_seconds = nullptr,
                        int blas_threads = 0);

}  // namespace sacnav
