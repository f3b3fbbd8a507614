#pragma once
#include "terms/water/WaterPair.h"

namespace tfsph::term {

/// The pressure gradient of Eq. 18 in the symmetric form of Monaghan (1992):
/// dv_i/dt -= m_j (p_i / rho_i^2 + p_j / rho_j^2) grad_i W.
struct PressureGradient {
    static constexpr const char* name = "pressure gradient (Eq. 18)";
    static constexpr unsigned reads = column::mass | column::pressure;
    static constexpr unsigned writes = sum::acceleration;
    template <int D>
    static void add(const PairParticle<D>& i, const PairFields<D>& n, std::uint32_t j,
                    const WaterPairGeometry& p, const PairConstants<D>&, WaterAccumulator<D>& acc) {
        acc.push(n.m[j] * (i.pr + n.pr[j]) * p.F, p);
    }
};

} // namespace tfsph::term
