#pragma once
#include "terms/water/WaterPair.h"

namespace tfsph::term {

/// delta-SPH density diffusion (Molteni & Colagrossi 2009), with the hydrostatic part of
/// Fourtakas et al. (2019) where k.hydro is set: d rho_i / dt -= 2 delta h c0 ((rho_j - rho_i)
/// - rho_ij^H) F V_j. In a mixture rho is the intrinsic density.
struct DensityDiffusion {
    static constexpr const char* name = "density diffusion (delta-SPH)";
    static constexpr unsigned reads = column::densityDeviation | column::volume;
    static constexpr unsigned writes = sum::densityRate;
    template <int D>
    static void add(const PairParticle<D>& i, const PairFields<D>& n, std::uint32_t j,
                    const WaterPairGeometry& p, const PairConstants<D>& k,
                    WaterAccumulator<D>& acc) {
        float rhoH = k.hydro[0] * p.dx + k.hydro[1] * p.dy;
        if constexpr (D == 3) rhoH += k.hydro[D - 1] * p.dz;
        acc.drho -= k.diffusion * ((n.drho[j] - i.drho) - rhoH) * p.F * n.vol[j];
    }
};

} // namespace tfsph::term
