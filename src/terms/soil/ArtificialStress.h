#pragma once
#include "terms/soil/SoilPair.h"

#include <cmath>

namespace tfsph::term {

/// The artificial stress of Gray, Monaghan & Swift (2001) against the tensile instability:
/// dv_i/dt += m_j f_ij^n (R_i + R_j) . grad_i W, f_ij = W_ij / W(dx). (W^n is 0 beyond the
/// support: pow is skipped there, the result is the same.)
struct ArtificialStress {
    static constexpr const char* name = "artificial stress (Gray-Monaghan)";
    static constexpr unsigned reads = column::mass | column::artificialStress;
    static constexpr unsigned writes = sum::acceleration;
    template <int D, bool PER, class N>
    static void add(const SoilParticle<D>& i, const N& n, std::uint32_t j,
                    const SoilPairGeometry<D>& p, const SoilConstants<D, PER>& k,
                    SoilAccumulator<D>& acc) {
        if (p.in == 0.0) return;
        const double f = std::pow(p.wk / k.w0, k.exponent);
        const SoilMatrix<D>& Rj = n.R[j];
        const double mj = n.mass(j);
        for (int a = 0; a < D; ++a) {
            double s = 0.0;
            for (int b = 0; b < D; ++b) s += (f * (i.R(a, b) + Rj(a, b))) * p.gw[b];
            acc.a[a] += mj * s;
        }
    }
};

} // namespace tfsph::term
