// Machine probe for the roofline of docs/performance.md: memory bandwidth (STREAM-like triad on
// arrays far larger than the caches) and peak single-precision FMA rate, scalar and SIMD, with
// 1 and all threads. Build and run (benchmarks/probe/run.sh does both):
//   c++ -O2 -march=native -fopenmp roofline.cpp -o roofline && ./roofline
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

namespace {

double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

/// Best triad bandwidth [GB/s] over `repeats` passes: a = b + s c, 24 bytes per element.
double triad(int threads, std::size_t n, int repeats) {
    std::vector<double> a(n), b(n, 1.0), c(n, 2.0);
    double best = 0.0;
    for (int r = 0; r < repeats; ++r) {
        const double t0 = now();
#pragma omp parallel for num_threads(threads) schedule(static)
        for (std::size_t i = 0; i < n; ++i) a[i] = b[i] + 3.0 * c[i];
        best = std::max(best, 24.0 * n / (now() - t0) / 1e9);
    }
    if (a[n / 2] != 7.0) std::printf("triad check failed\n");
    return best;
}

/// Scalar FMA chains: 8 independent accumulators, one FMA (2 flops) each per iteration.
__attribute__((optimize("no-tree-vectorize", "no-tree-slp-vectorize"))) float
scalarChains(long iters, float m) {
    float x0 = 1, x1 = 2, x2 = 3, x3 = 4, x4 = 5, x5 = 6, x6 = 7, x7 = 8;
    for (long k = 0; k < iters; ++k) {
        x0 = x0 * m + 1e-7f;
        x1 = x1 * m + 1e-7f;
        x2 = x2 * m + 1e-7f;
        x3 = x3 * m + 1e-7f;
        x4 = x4 * m + 1e-7f;
        x5 = x5 * m + 1e-7f;
        x6 = x6 * m + 1e-7f;
        x7 = x7 * m + 1e-7f;
    }
    return x0 + x1 + x2 + x3 + x4 + x5 + x6 + x7;
}

/// SIMD FMA chains: 128 independent lanes (8 vectors of 16 floats with AVX-512).
float simdChains(long iters, float m) {
    constexpr int L = 128;
    float x[L];
    for (int l = 0; l < L; ++l) x[l] = static_cast<float>(l);
    for (long k = 0; k < iters; ++k)
#pragma omp simd
        for (int l = 0; l < L; ++l) x[l] = x[l] * m + 1e-7f;
    float s = 0;
    for (int l = 0; l < L; ++l) s += x[l];
    return s;
}

/// Best single-precision rate [Gflop/s] of `f` (flops per iteration `perIter`), all threads.
template <class F> double flops(int threads, long iters, double perIter, F f) {
    double best = 0;
    for (int r = 0; r < 3; ++r) {
        const double t0 = now();
        float sink = 0;
#pragma omp parallel num_threads(threads) reduction(+ : sink)
        sink += f(iters, 0.999999f);
        const double t = now() - t0;
        best = std::max(best, threads * perIter * iters / t / 1e9);
        if (sink == 12345.f) std::printf(" ");
    }
    return best;
}

} // namespace

int main() {
    const int all = omp_get_max_threads();
    const std::size_t n = 40'000'000; // 3 x 320 MB
    std::printf("threads,triad_GBps,scalar_fma_Gflops,simd_fma_Gflops\n");
    for (int t : {1, all}) {
        const double bw = triad(t, n, 5);
        const double sc = flops(t, 200'000'000, 16.0, scalarChains);
        const double vc = flops(t, 5'000'000, 256.0, simdChains);
        std::printf("%d,%.2f,%.2f,%.2f\n", t, bw, sc, vc);
        if (all == 1) break;
    }
}
