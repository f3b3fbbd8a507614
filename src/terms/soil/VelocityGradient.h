#pragma once
#include "terms/soil/SoilPair.h"

namespace tfsph::term {

/// The velocity gradient of the strain and spin rates (Eqs. 11, 14):
/// (grad v)_i -= V_j (v_i - v_j) (x) grad_i W, with V_j = m_j / rho_j and, against a wall, its
/// mirrored velocity.
struct VelocityGradient {
    static constexpr const char* name = "velocity gradient (Eq. 14)";
    static constexpr unsigned reads = column::mass | column::density | column::mirrorVelocity;
    static constexpr unsigned writes = sum::velocityGradient;
    template <int D, bool PER, class N>
    static void add(const SoilParticle<D>& i, const N& n, std::uint32_t j,
                    const SoilPairGeometry<D>& p, const SoilConstants<D, PER>&,
                    SoilAccumulator<D>& acc) {
        const double volj = n.mass(j) / n.density(j);
        const Vec<D>& vj = n.gradientVelocity(j);
        for (int a = 0; a < D; ++a)
            for (int b = 0; b < D; ++b) acc.gradV[a][b] -= (volj * (i.v[a] - vj[a])) * p.gw[b];
    }
};

} // namespace tfsph::term
