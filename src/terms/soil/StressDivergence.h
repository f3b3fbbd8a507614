#pragma once
#include "terms/soil/SoilPair.h"

namespace tfsph::term {

/// The stress divergence of Eq. 22 (first sum): dv_i/dt += m_j (sigma_i / rho_i^2 +
/// sigma_j / rho_j^2) . grad_i W; against a wall, sigma_j is its Adami stress.
struct StressDivergence {
    static constexpr const char* name = "stress divergence (Eq. 22)";
    static constexpr unsigned reads = column::mass | column::stress;
    static constexpr unsigned writes = sum::acceleration;
    template <int D, bool PER, class N>
    static void add(const SoilParticle<D>& i, const N& n, std::uint32_t j,
                    const SoilPairGeometry<D>& p, const SoilConstants<D, PER>&,
                    SoilAccumulator<D>& acc) {
        const SoilMatrix<D>& Sj = n.S[j];
        const double mj = n.mass(j);
        for (int a = 0; a < D; ++a) {
            double s = 0.0;
            for (int b = 0; b < D; ++b) s += (i.S(a, b) + Sj(a, b)) * p.gw[b];
            acc.a[a] += mj * s;
        }
    }
};

} // namespace tfsph::term
