#pragma once
#include "terms/mixture/MixturePair.h"

namespace tfsph::term {

/// The time derivative of SoilVolumeSummation at water particle a (Eq. 24 normalised):
/// sum_j V_j (v_aj . grad_a W_aj - W_aj rho'_j / rho_j), V_j = m_j / rho_j changing by the
/// soil's continuity (a wall particle's by the water's; its phi_s,w is held, as its solid
/// volume in VolumeFractionRate).
struct SoilVolumeRate {
    static constexpr const char* name = "soil volume rate (Eq. 24 normalised)";
    static constexpr unsigned reads =
        column::mass | column::density | column::velocity | column::densityRate;
    static constexpr unsigned writes = sum::volumeSum;
    template <int D, bool PER>
    static void add(const MixtureWater<D>& a, const MixtureSoilSource<D>& n, std::uint32_t j,
                    const MixturePairGeometry<D>& g, const MixtureConstants<D, PER>&,
                    MixtureSums<D>& acc) {
        acc.soilVolumeRate +=
            n.m[j] / n.rho[j] * (approachRate(a, n, j, g) - g.w * n.rhoRate[j] / n.rho[j]);
    }
};

} // namespace tfsph::term
