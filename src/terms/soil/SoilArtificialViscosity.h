#pragma once
#include "terms/soil/SoilPair.h"

#include <algorithm>
#include <cmath>

namespace tfsph::term {

/// Monaghan's artificial viscosity with the soil's sound speed, a pressure-like term of Eq. 22
/// (Bui et al. 2008): dv_i/dt -= m_j Pi_ij grad_i W where v_ij . x_ij < 0, Pi_ij = (-alpha c
/// mu_ij + beta mu_ij^2) / rho_bar, mu_ij = h v_ij . x_ij / (r^2 + eta^2). Also the signal mu of
/// the CFL limit; `in` keeps skin entries out of its maximum.
struct SoilArtificialViscosity {
    static constexpr const char* name = "artificial viscosity (Monaghan)";
    static constexpr unsigned reads = column::mass | column::density;
    static constexpr unsigned writes = sum::acceleration | sum::timeStep;
    template <int D, bool PER, class N>
    static void add(const SoilParticle<D>& i, const N& n, std::uint32_t j,
                    const SoilPairGeometry<D>& p, const SoilConstants<D, PER>& k,
                    SoilAccumulator<D>& acc) {
        const double mu = k.h * p.vr / (p.r2 + k.eta2);
        acc.mu = std::max(acc.mu, p.in * std::abs(mu));
        const double rhoBar = 0.5 * (i.rho + n.density(j));
        const double pi = p.vr < 0 ? (-k.alpha * k.c * mu + k.beta * mu * mu) / rhoBar : 0.0;
        const double mj = n.mass(j);
        for (int a = 0; a < D; ++a) acc.a[a] -= mj * (pi * p.gw[a]);
    }
};

} // namespace tfsph::term
