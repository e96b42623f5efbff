#pragma once
// Threads and BLAS of the learner's networks (LibTorch + OpenBLAS). Torch-free header.
#include <array>
#include <string>
#include <vector>

namespace sacnav {

/// Sets the learner's threads: OpenBLAS's pool to `threads`; LibTorch's intra-op pool to `threads`
/// if OpenBLAS shares it (OpenMP build) or to 1 if OpenBLAS has its own (pthreads build), so the
/// two pools never oversubscribe the cores; inter-op threads to 1.
void set_learner_threads(int threads);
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
/// CPU time of one pass.
double time_gemm_shapes(const std::vector<std::array<int, 5>>& shapes, int repeats,
                        const std::string& device, double* cpu_seconds = nullptr);

}  // namespace sacnav
