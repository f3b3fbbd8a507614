#pragma once
#include "terms/water/WaterPair.h"

namespace tfsph::term {

/// Monaghan's artificial viscosity (1992), the Pi_ij of Eq. 18 where v_ij . x_ij < 0:
/// dv_i/dt -= m_j Pi_ij grad_i W, Pi_ij = (-alpha c_bar mu_ij + beta mu_ij^2) / rho_bar,
/// mu_ij = h v_ij . x_ij / (r^2 + eta^2). Also the signal mu of the CFL limit (Eq. 31).
struct MonaghanViscosity {
    static constexpr const char* name = "artificial viscosity (Monaghan)";
    static constexpr unsigned reads = column::mass | column::density | column::soundSpeed;
    static constexpr unsigned writes = sum::acceleration | sum::timeStep;
    template <int D>
    static void add(const PairParticle<D>& i, const PairFields<D>& n, std::uint32_t j,
                    const WaterPairGeometry& p, const PairConstants<D>& k,
                    WaterAccumulator<D>& acc) {
        // One division for both 1/(r^2 + eta^2) and 1/rho_bar.
        const float rhoSum = i.rho + n.rho[j], inv = 1.0f / (p.rs * rhoSum);
        const float mu = k.h * p.vr * rhoSum * inv;
        acc.mu = std::max(acc.mu, p.in * std::fabs(mu));
        const float pi =
            (-k.alpha * 0.5f * (i.c + n.c[j]) * mu + k.beta * mu * mu) * 2.0f * p.rs * inv;
        acc.push(n.m[j] * (p.vr < 0 ? pi : 0.0f) * p.F, p);
    }
};

/// The signal mu_ij = h v_ij . x_ij / (r^2 + eta^2) of the CFL limit (Eq. 31) where no
/// artificial viscosity computes it.
struct SignalSpeed {
    static constexpr const char* name = nullptr;
    static constexpr unsigned reads = 0;
    static constexpr unsigned writes = sum::timeStep;
    template <int D>
    static void add(const PairParticle<D>&, const PairFields<D>&, std::uint32_t,
                    const WaterPairGeometry& p, const PairConstants<D>& k,
                    WaterAccumulator<D>& acc) {
        acc.mu = std::max(acc.mu, p.in * std::fabs(k.h * p.vr / p.rs));
    }
};

} // namespace tfsph::term
