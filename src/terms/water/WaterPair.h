#pragma once
// What the water's terms (src/terms/water) read and add to. Each particle runs over its Verlet
// neighbour list (solvers/NeighbourList.h) against structure-of-arrays copies of the neighbour
// columns its terms read. Positions, x_ij and the r^2 < R^2 test stay in double (coordinates of
// metres against spacings of millimetres); every other per-pair quantity is single precision, as
// in DualSPHysics, and each particle's sums are added in double. The density enters as
// rho - rho0, so that the small neighbour differences of the diffusion term keep their digits.
// (Wide SIMD over the list was tried: with the gathers it needs, GCC 12's code was no faster on
// AVX-512 and slower on SSE2.)

#include "core/Types.h"
#include "models/kernels/KernelTable.h"
#include "terms/GatherLoop.h"
#include "terms/Term.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace tfsph {

/// Single-precision copies of the columns a water loop's terms read from a neighbour j, in the
/// order of its cell list. Columns no term reads stay empty.
template <int D> struct PairFields {
    unsigned columns = 0; ///< the column:: flags held
    std::array<std::vector<double>, D> x;
    std::array<std::vector<float>, D> v;    ///< velocity
    std::array<std::vector<float>, D> vLam; ///< velocity seen by the laminar term (walls: no-slip)
    std::vector<float> rho, drho, pr, c, m, vol; ///< rho, rho - rho0, p/rho^2 (VOL: p), c, m, m/rho
    std::vector<float> invRhoTilde; ///< volume form: phi_l / rho = 1 / rho~ (the particle's own)

    bool has(unsigned c) const { return (columns & c) != 0; }
    /// Sizes the columns in `cols` (column:: flags) for n particles; the laminar velocity is a
    /// separate column only where `lam` (otherwise the laminar term reads v).
    void resize(std::size_t n, unsigned cols, bool lam) {
        columns = cols | column::position | column::velocity;
        if (!lam) columns &= ~column::laminarVelocity;
        auto size = [&](std::vector<float>& f, unsigned c) { f.resize(has(c) ? n : 0); };
        for (int d = 0; d < D; ++d) {
            x[d].resize(n), v[d].resize(n);
            size(vLam[d], column::laminarVelocity);
        }
        size(rho, column::density), size(drho, column::densityDeviation);
        size(pr, column::pressure), size(c, column::soundSpeed), size(m, column::mass);
        size(vol, column::volume);
    }
    const std::array<std::vector<float>, D>& laminarVelocity() const {
        return has(column::laminarVelocity) ? vLam : v;
    }
    /// Copies particle k's held columns (lam: the separate laminar velocity, if held);
    /// `volumeForm`: pr holds p itself (the pressure term of a mixture's water).
    void set(std::size_t k, const Vec<D>& xk, const Vec<D>& vk, const Vec<D>* lam, double rhok,
             double rho0, double pk, double ck, double mk, bool volumeForm) {
        for (int d = 0; d < D; ++d) {
            x[d][k] = xk[d];
            v[d][k] = static_cast<float>(vk[d]);
        }
        if (lam && has(column::laminarVelocity))
            for (int d = 0; d < D; ++d) vLam[d][k] = static_cast<float>((*lam)[d]);
        if (has(column::density)) rho[k] = static_cast<float>(rhok);
        if (has(column::densityDeviation)) drho[k] = static_cast<float>(rhok - rho0);
        if (has(column::pressure)) pr[k] = static_cast<float>(volumeForm ? pk : pk / (rhok * rhok));
        if (has(column::soundSpeed)) c[k] = static_cast<float>(ck);
        if (has(column::mass)) m[k] = static_cast<float>(mk);
        if (has(column::volume)) vol[k] = static_cast<float>(mk / rhok);
    }
};

/// Coefficients of the water's terms, in single precision.
template <int D> struct PairConstants {
    KernelTable::FloatSamples kernel;
    double R2;
    float h, eta2, alpha, beta, nu, diffusion; ///< diffusion = 2 delta h c0
    std::array<float, D> hydro;                ///< -rho0 g / c0^2 (Fourtakas), else 0
    std::array<double, D> period, half;        ///< periodic axes: L and L/2; others 0, inf
    bool periodic;                             ///< any periodic axis
};

/// x_i - x_j of the nearest periodic image along periodic axes (pairs are closer than L/2);
/// compiled out (PER = false) in a domain without periodic axes.
template <int D, bool PER> inline double minimumImage(double e, const PairConstants<D>& k, int d) {
    if constexpr (PER) {
        e = e > k.half[d] ? e - k.period[d] : e;
        e = e < -k.half[d] ? e + k.period[d] : e;
    }
    return e;
}

/// Particle i, as the water's terms read it (a wall particle: position and velocity only).
template <int D> struct PairParticle {
    std::array<double, D> x{};
    std::array<float, D> v{};
    float invRhoTilde = 0; ///< volume form: 1 / rho~
    float rho = 0, drho = 0, pr = 0, c = 0;
};

struct KernelValue {
    float w, f;
};

/// W and F = (dW/dr)/r at r^2 from the samples; lanes beyond the table read its last interval.
inline KernelValue kernelSample(const KernelTable::FloatSamples& t, float r2) {
    const float u = std::sqrt(r2) * t.scale;
    const int k = std::min(static_cast<int>(u), t.last);
    const float s = u - static_cast<float>(k);
    return {t.w[k] + s * (t.w[k + 1] - t.w[k]), t.f[k] + s * (t.f[k + 1] - t.f[k])};
}

/// One pair (i, j): x_ij (dx, dy, dz; dz = 0 in 2D), r^2, W and F (both 0 beyond the support,
/// where `in` is 0), v_ij and v_ij . x_ij, and r^2 + eta^2.
struct WaterPairGeometry {
    float dx, dy, dz, r2, rs, in, w, F, vx, vy, vz, vr;
};

/// The geometry of the water's loops (GatherLoop.h), periodic axes by minimum image (PER).
template <int D, bool PER> struct WaterGeometry {
    static WaterPairGeometry of(const PairParticle<D>& i, const PairFields<D>& n, std::uint32_t j,
                                const PairConstants<D>& k) {
        const double ex = minimumImage<D, PER>(i.x[0] - n.x[0][j], k, 0);
        const double ey = minimumImage<D, PER>(i.x[1] - n.x[1][j], k, 1);
        const double ez = D == 3 ? minimumImage<D, PER>(i.x[D - 1] - n.x[D - 1][j], k, D - 1) : 0.0;
        const double r2d = ex * ex + ey * ey + ez * ez;
        WaterPairGeometry p;
        p.dx = static_cast<float>(ex), p.dy = static_cast<float>(ey);
        p.dz = static_cast<float>(ez), p.r2 = static_cast<float>(r2d);
        p.rs = p.r2 + k.eta2;
        p.in = r2d < k.R2 ? 1.0f : 0.0f;
        const KernelValue kv = kernelSample(k.kernel, p.r2);
        p.w = p.in * kv.w, p.F = p.in * kv.f;
        p.vx = i.v[0] - n.v[0][j], p.vy = i.v[1] - n.v[1][j];
        p.vz = D == 3 ? i.v[D - 1] - n.v[D - 1][j] : 0.0f;
        p.vr = p.vx * p.dx + p.vy * p.dy + p.vz * p.dz;
        return p;
    }
};

/// Single-precision sums of one particle over one source set (registers in the loop).
template <int D> struct WaterAccumulator {
    std::array<float, D> a{};  ///< acceleration
    std::array<float, D> g{};  ///< volume form: sum V_j (p_i + p_j) grad W [Pa/m]
    float drho = 0, mu = 0;    ///< density rate; mu: max |h v.x / (r^2 + eta^2)| (time step)
    float w = 0;               ///< walls: sum W
    std::array<float, D> vw{}; ///< walls: sum W v_j

    /// Subtracts f x_ij from the acceleration (a pressure-like term of coefficient f).
    void push(float f, const WaterPairGeometry& p) {
        a[0] -= f * p.dx;
        a[1] -= f * p.dy;
        if constexpr (D == 3) a[D - 1] -= f * p.dz;
    }
};

/// Sums of one water particle over all its neighbours, in double.
template <int D> struct FluidSums {
    std::array<double, D> a{};
    std::array<double, D> g{}; ///< volume form: the pressure gradient [Pa/m]
    double drho = 0, mu = 0;
    std::array<double, D> vw{}; ///< walls: sum W v_j
    double w = 0;               ///< walls: sum W

    void add(const WaterAccumulator<D>& s) {
        for (int d = 0; d < D; ++d) a[d] += s.a[d], g[d] += s.g[d], vw[d] += s.vw[d];
        drho += s.drho, w += s.w;
        mu = std::max(mu, static_cast<double>(s.mu));
    }
};

/// The fused loop of Terms over the `m` neighbours js (of the set `n`) of particle i, added to
/// `out`.
template <int D, bool PER, class Terms>
void waterNeighbours(const PairParticle<D>& i, const PairFields<D>& n, const std::uint32_t* js,
                     std::size_t m, const PairConstants<D>& k, FluidSums<D>& out) {
    WaterAccumulator<D> acc;
    gather<Terms, WaterGeometry<D, PER>>(i, n, js, m, k, acc);
    out.add(acc);
}

} // namespace tfsph
