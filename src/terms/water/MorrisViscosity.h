#pragma once
#include "terms/water/WaterPair.h"

namespace tfsph::term {

/// The laminar viscous stress of Eq. 18 in the form of Morris, Fox & Zhu (1997):
/// dv_i/dt += m_j nu (rho_i + rho_j) / (rho_i rho_j) F v_ij, with x.grad W / r^2 = F finite at
/// r = 0 (no regulariser). Against walls v_j is their no-slip velocity (Adami et al. 2012).
struct MorrisViscosity {
    static constexpr const char* name = "laminar viscosity (Morris)";
    static constexpr unsigned reads = column::mass | column::density | column::laminarVelocity;
    static constexpr unsigned writes = sum::acceleration;
    template <int D>
    static void add(const PairParticle<D>& i, const PairFields<D>& n, std::uint32_t j,
                    const WaterPairGeometry& p, const PairConstants<D>& k,
                    WaterAccumulator<D>& acc) {
        const auto& l = n.laminarVelocity();
        const float fl = n.m[j] * k.nu * (i.rho + n.rho[j]) / (i.rho * n.rho[j]) * p.F;
        for (int d = 0; d < D; ++d) acc.a[d] += fl * (i.v[d] - l[d][j]);
    }
};

} // namespace tfsph::term
