#pragma once
#include "terms/mixture/MixturePair.h"

namespace tfsph::term {

/// Eq. 24: d phi_l,a / dt -= V_j phi_j v_aj . grad_a W_aj over the soil (and the walls standing
/// for it), grad_a W_aj = -F e with e = x_j - x_a: the exact rate of Eq. 23's sum (the solid
/// volume V_j phi_j = m_j / rho~_s of a soil particle is constant); normalised, the rate of the
/// numerator (VolumeFractionNormalisation.h).
struct VolumeFractionRate {
    static constexpr const char* name = "volume-fraction rate (Eq. 24)";
    static constexpr unsigned reads =
        column::mass | column::density | column::velocity | column::solidFraction;
    static constexpr unsigned writes = sum::liquidFractionRate;
    template <int D, bool PER>
    static void add(const MixtureWater<D>& a, const MixtureSoilSource<D>& n, std::uint32_t j,
                    const MixturePairGeometry<D>& g, const MixtureConstants<D, PER>&,
                    MixtureSums<D>& acc) {
        acc.liquidFractionRate -= n.m[j] / n.rho[j] * n.phi[j] * approachRate(a, n, j, g);
    }
};

/// Eq. 23's solid volume at water particle a: sum_j V_j phi_j W_aj over the soil and the walls.
struct SolidVolumeSummation {
    static constexpr const char* name = "solid volume sum (Eq. 23)";
    static constexpr unsigned reads = column::mass | column::density | column::solidFraction;
    static constexpr unsigned writes = sum::volumeSum;
    template <int D, bool PER>
    static void add(const MixtureWater<D>&, const MixtureSoilSource<D>& n, std::uint32_t j,
                    const MixturePairGeometry<D>& g, const MixtureConstants<D, PER>&,
                    MixtureSums<D>& acc) {
        acc.solidVolume += n.m[j] / n.rho[j] * n.phi[j] * g.w;
    }
};

} // namespace tfsph::term
