#pragma once
#include "terms/soil/SoilPair.h"

namespace tfsph::term {

/// delta-SPH diffusion of the stress (the Molteni & Colagrossi 2009 form): d sigma_i / dt -=
/// 2 delta h c F V_j (sigma_j - sigma_i). It damps the particle-scale stress noise that
/// otherwise weakens the soil locally.
struct StressDiffusion {
    static constexpr const char* name = "stress diffusion (delta-SPH)";
    static constexpr unsigned reads = column::mass | column::density | column::stressComponents;
    static constexpr unsigned writes = sum::stressRate;
    template <int D, bool PER>
    static void add(const SoilParticle<D>& i, const SoilNeighbours<D>& n, std::uint32_t j,
                    const SoilPairGeometry<D>& p, const SoilConstants<D, PER>& k,
                    SoilAccumulator<D>& acc) {
        const double c = k.diffusion * p.F * n.m[j] / n.rho[j];
        for (int q = 0; q < n.components; ++q) acc.dsigma[q] -= c * (n.sigma[q][j] - i.sigma[q]);
    }
};

} // namespace tfsph::term
