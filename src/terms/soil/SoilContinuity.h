#pragma once
#include "terms/soil/SoilPair.h"

namespace tfsph::term {

/// The soil's continuity (Eq. 1; Bui et al. 2008):
/// d rho_i / dt += m_j v_ij . grad_i W.
struct SoilContinuity {
    static constexpr const char* name = "continuity (Eq. 1)";
    static constexpr unsigned reads = column::mass | column::velocity;
    static constexpr unsigned writes = sum::densityRate;
    template <int D, bool PER, class N>
    static void add(const SoilParticle<D>&, const N& n, std::uint32_t j,
                    const SoilPairGeometry<D>& p, const SoilConstants<D, PER>&,
                    SoilAccumulator<D>& acc) {
        acc.drho += n.mass(j) * p.vg;
    }
};

} // namespace tfsph::term
