#pragma once
#include "terms/water/WaterPair.h"

namespace tfsph::term {

/// Continuity (Eq. 1; Monaghan 1992): d rho_i / dt += m_j v_ij . grad_i W. Also the wall
/// particles' continuity against the water (Adami et al. 2012).
struct Continuity {
    static constexpr const char* name = "continuity (Eq. 1)";
    static constexpr unsigned reads = column::mass;
    static constexpr unsigned writes = sum::densityRate;
    template <int D>
    static void add(const PairParticle<D>&, const PairFields<D>& n, std::uint32_t j,
                    const WaterPairGeometry& p, const PairConstants<D>&, WaterAccumulator<D>& acc) {
        acc.drho += n.m[j] * p.vr * p.F;
    }
};

} // namespace tfsph::term
