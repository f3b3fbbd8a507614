#pragma once
// The pair loops of the weaklyCompressible material (water). Each particle runs over its Verlet
// neighbour list (NeighbourList.h) against structure-of-arrays copies of the neighbour fields. No
// branch per pair: the support test (about one list entry in five lies in the skin, beyond the
// support, in no predictable pattern) and the artificial-viscosity switch are factors and selects;
// the kernel comes from the single-precision samples of KernelTable. Positions, x_ij and the r^2 <
// R^2 test stay in double (coordinates of metres against spacings of millimetres); every other
// per-pair quantity is single precision, as in DualSPHysics, and each particle's sums are added in
// double. The density enters as rho - rho0, so that the small neighbour differences of the
// diffusion term keep their digits. (Wide SIMD over the list was tried: with the gathers it needs,
// GCC 12's code was no faster on AVX-512 and slower on SSE2.)

#include "core/Types.h"
#include "models/kernels/KernelTable.h"
#include "solvers/NeighbourList.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace tfsph {

/// Single-precision copies of what a neighbour j contributes, in the order of its cell list.
template <int D> struct PairFields {
    std::array<std::vector<double>, D> x;
    std::array<std::vector<float>, D> v;    ///< velocity
    std::array<std::vector<float>, D> vLam; ///< velocity seen by the laminar term (walls: no-slip)
    std::vector<float> rho, drho, pr, c, m, vol; ///< rho, rho - rho0, p/rho^2 (VOL: p), c, m, m/rho
    std::vector<float>
        invRhoTilde; ///< VOL: phi_l / rho = 1 / rho~, the intrinsic density's inverse

    /// `lam`: keep a separate laminar velocity; otherwise the laminar term reads v.
    void resize(std::size_t n, bool lam) {
        for (int d = 0; d < D; ++d) x[d].resize(n), v[d].resize(n), vLam[d].resize(lam ? n : 0);
        for (auto* f : {&rho, &drho, &pr, &c, &m, &vol}) f->resize(n);
    }
    const std::array<std::vector<float>, D>& laminarVelocity() const {
        return vLam[0].size() == v[0].size() ? vLam : v;
    }
    /// Copies particle k (the laminar velocity only where `lam` points to a separate field);
    /// `volumeForm`: pr holds p itself (the pressure term of a mixture, fluidNeighbours VOL).
    void set(std::size_t k, const Vec<D>& xk, const Vec<D>& vk, const Vec<D>* lam, double rhok,
             double rho0, double pk, double ck, double mk, bool volumeForm = false) {
        for (int d = 0; d < D; ++d) {
            x[d][k] = xk[d];
            v[d][k] = static_cast<float>(vk[d]);
            if (lam) vLam[d][k] = static_cast<float>((*lam)[d]);
        }
        rho[k] = static_cast<float>(rhok);
        drho[k] = static_cast<float>(rhok - rho0);
        pr[k] = static_cast<float>(volumeForm ? pk : pk / (rhok * rhok));
        c[k] = static_cast<float>(ck);
        m[k] = static_cast<float>(mk);
        vol[k] = static_cast<float>(mk / rhok);
    }
};

/// Coefficients of the fluid pair loop, in single precision.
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

/// Particle i of the fluid, as the pair loop reads it.
template <int D> struct PairParticle {
    std::array<double, D> x;
    std::array<float, D> v;
    float invRhoTilde = 0; ///< VOL: 1 / rho~
    float rho, drho, pr, c;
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

/// Sums of one fluid particle over its neighbours.
template <int D> struct FluidSums {
    std::array<double, D> a{};
    std::array<double, D> g{}; ///< VOL: sum V_j (p_i + p_j) grad W, the pressure gradient [Pa/m]
    double drho = 0, mu = 0;   ///< mu: max |h v.x / (r^2 + eta^2)| (time step)
};

/// Adds the `m` neighbours js (of the set `n`) to the sums of fluid particle i: continuity
/// (E1), diffusion (E2, DIFF), pressure (E3), artificial (E4, AV) and laminar (E5, LAM)
/// viscosity. List entries beyond the support and the self pair (r = 0) add exactly zero.
/// VOL: the pressure term of a mixture's water, seed paper Eq. 18's -phi_i grad p / rho_i, in
/// the volume form -(1 / rho~_i) sum_j V_j (p_i + p_j) grad W (as the authors' code): the
/// p/rho^2 form weighs p_i by rho_j / rho_i, off by the jump of the partial density at the
/// mixture's edge, where V = dx^D is uniform; pr holds p.
template <int D, bool AV, bool LAM, bool DIFF, bool PER, bool VOL = false>
void fluidNeighbours(const PairParticle<D>& i, const PairFields<D>& n, const std::uint32_t* js,
                     std::size_t m, const PairConstants<D>& k, FluidSums<D>& out) {
    const double* x0 = n.x[0].data();
    const double* x1 = n.x[1].data();
    const double* x2 = n.x[D - 1].data();
    const float* v0 = n.v[0].data();
    const float* v1 = n.v[1].data();
    const float* v2 = n.v[D - 1].data();
    const float* l0 = n.laminarVelocity()[0].data();
    const float* l1 = n.laminarVelocity()[1].data();
    const float* l2 = n.laminarVelocity()[D - 1].data();
    const float *rho = n.rho.data(), *drho = n.drho.data(), *pr = n.pr.data();
    const float *c = n.c.data(), *m_ = n.m.data(), *vol = n.vol.data();
    float a0 = 0, a1 = 0, a2 = 0, di = 0, mui = 0, g0 = 0, g1 = 0, g2 = 0;
    const float invRho = i.invRhoTilde;
    for (std::size_t t = 0; t < m; ++t) {
        const std::uint32_t j = js[t];
        const double ex = minimumImage<D, PER>(i.x[0] - x0[j], k, 0);
        const double ey = minimumImage<D, PER>(i.x[1] - x1[j], k, 1);
        const double ez = D == 3 ? minimumImage<D, PER>(i.x[D - 1] - x2[j], k, D - 1) : 0.0;
        const double r2d = ex * ex + ey * ey + ez * ez;
        const float dx = static_cast<float>(ex), dy = static_cast<float>(ey);
        const float dz = static_cast<float>(ez), r2 = static_cast<float>(r2d);
        const float in = r2d < k.R2 ? 1.0f : 0.0f;
        const float F = in * kernelSample(k.kernel, r2).f;
        const float vx = i.v[0] - v0[j], vy = i.v[1] - v1[j];
        const float vz = D == 3 ? i.v[D - 1] - v2[j] : 0.0f;
        const float vr = vx * dx + vy * dy + vz * dz, mj = m_[j];
        di += mj * vr * F;
        float coef = VOL ? 0.0f : i.pr + pr[j];
        const float rs = r2 + k.eta2;
        if constexpr (AV) {
            // One division for both 1/(r^2 + eta^2) and 1/rho_bar.
            const float rhoSum = i.rho + rho[j], inv = 1.0f / (rs * rhoSum);
            const float mu = k.h * vr * rhoSum * inv;
            mui = std::max(mui, in * std::fabs(mu));
            const float pi =
                (-k.alpha * 0.5f * (i.c + c[j]) * mu + k.beta * mu * mu) * 2.0f * rs * inv;
            coef += vr < 0 ? pi : 0.0f;
        } else {
            mui = std::max(mui, in * std::fabs(k.h * vr / rs));
        }
        float fp = mj * coef * F;
        if constexpr (VOL) {
            const float gp = vol[j] * (i.pr + pr[j]) * F;
            g0 += gp * dx;
            g1 += gp * dy;
            if constexpr (D == 3) g2 += gp * dz;
            fp += gp * invRho;
        }
        a0 -= fp * dx;
        a1 -= fp * dy;
        if constexpr (D == 3) a2 -= fp * dz;
        if constexpr (LAM) {
            // Morris et al. (1997); x.gradW / r^2 = F is finite at r = 0 (no regulariser).
            const float fl = mj * k.nu * (i.rho + rho[j]) / (i.rho * rho[j]) * F;
            a0 += fl * (i.v[0] - l0[j]);
            a1 += fl * (i.v[1] - l1[j]);
            if constexpr (D == 3) a2 += fl * (i.v[D - 1] - l2[j]);
        }
        if constexpr (DIFF) {
            float rhoH = k.hydro[0] * dx + k.hydro[1] * dy;
            if constexpr (D == 3) rhoH += k.hydro[D - 1] * dz;
            di -= k.diffusion * ((drho[j] - i.drho) - rhoH) * F * vol[j];
        }
    }
    out.a[0] += a0;
    out.a[1] += a1;
    if constexpr (D == 3) out.a[D - 1] += a2;
    if constexpr (VOL) {
        out.g[0] += g0;
        out.g[1] += g1;
        if constexpr (D == 3) out.g[D - 1] += g2;
    }
    out.drho += di;
    out.mu = std::max(out.mu, static_cast<double>(mui));
}

/// Sums of one wall particle over its fluid neighbours.
template <int D> struct WallSums {
    std::array<double, D> vw{}; ///< sum W v_j
    double drho = 0, w = 0;
};

/// Adds the `m` fluid neighbours js to the sums of wall particle i: wall continuity (E7) and
/// the Shepard sums of the no-slip velocity (E8).
template <int D, bool PER>
void wallNeighbours(const std::array<double, D>& xi, const std::array<float, D>& vi,
                    const PairFields<D>& n, const std::uint32_t* js, std::size_t m,
                    const PairConstants<D>& k, WallSums<D>& out) {
    const double* x0 = n.x[0].data();
    const double* x1 = n.x[1].data();
    const double* x2 = n.x[D - 1].data();
    const float* v0 = n.v[0].data();
    const float* v1 = n.v[1].data();
    const float* v2 = n.v[D - 1].data();
    const float* mass = n.m.data();
    float di = 0, ws = 0, s0 = 0, s1 = 0, s2 = 0;
    for (std::size_t t = 0; t < m; ++t) {
        const std::uint32_t j = js[t];
        const double ex = minimumImage<D, PER>(xi[0] - x0[j], k, 0);
        const double ey = minimumImage<D, PER>(xi[1] - x1[j], k, 1);
        const double ez = D == 3 ? minimumImage<D, PER>(xi[D - 1] - x2[j], k, D - 1) : 0.0;
        const double r2d = ex * ex + ey * ey + ez * ez;
        const KernelValue kv = kernelSample(k.kernel, static_cast<float>(r2d));
        const float in = r2d < k.R2 ? 1.0f : 0.0f;
        const float w = in * kv.w, F = in * kv.f;
        const float vz = D == 3 ? (vi[D - 1] - v2[j]) * static_cast<float>(ez) : 0.0f;
        di += mass[j] *
              ((vi[0] - v0[j]) * static_cast<float>(ex) + (vi[1] - v1[j]) * static_cast<float>(ey) +
               vz) *
              F;
        ws += w;
        s0 += w * v0[j];
        s1 += w * v1[j];
        if constexpr (D == 3) s2 += w * v2[j];
    }
    out.drho += di;
    out.w += ws;
    out.vw[0] += s0;
    out.vw[1] += s1;
    if constexpr (D == 3) out.vw[D - 1] += s2;
}

} // namespace tfsph
