#pragma once
#include "terms/water/WaterPair.h"

namespace tfsph::term {

/// The pressure term of a mixture's water, Eq. 18's -phi_i grad p / rho_i, in the volume form
/// of the authors' code: dv_i/dt -= (1 / rho~_i) V_j (p_i + p_j) grad_i W. The p/rho^2 form
/// weighs p_i by rho_j / rho_i, off by the jump of the partial density at the mixture's edge,
/// where V = dx^D is uniform. Also sums the pressure gradient V_j (p_i + p_j) grad_i W, which
/// the exchange form of the mixture shares with the soil.
struct MixturePressureGradient {
    static constexpr const char* name = "pressure gradient, volume form (Eq. 18)";
    static constexpr unsigned reads = column::volume | column::pressure;
    static constexpr unsigned writes = sum::acceleration | sum::pressureGradient;
    template <int D>
    static void add(const PairParticle<D>& i, const PairFields<D>& n, std::uint32_t j,
                    const WaterPairGeometry& p, const PairConstants<D>&, WaterAccumulator<D>& acc) {
        const float gp = n.vol[j] * (i.pr + n.pr[j]) * p.F;
        acc.g[0] += gp * p.dx;
        acc.g[1] += gp * p.dy;
        if constexpr (D == 3) acc.g[D - 1] += gp * p.dz;
        acc.push(gp * i.invRhoTilde, p);
    }
};

} // namespace tfsph::term
