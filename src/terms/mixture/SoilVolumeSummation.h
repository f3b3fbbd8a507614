#pragma once
#include "terms/mixture/MixturePair.h"

namespace tfsph::term {

/// The soil's volume kernel sum at water particle a, sum_j V_j W_aj over the soil and the walls
/// standing for it: Eq. 23's normalisation (VolumeFractionNormalisation.h).
struct SoilVolumeSummation {
    static constexpr const char* name = "soil volume sum (Eq. 23 normalised)";
    static constexpr unsigned reads = column::mass | column::density;
    static constexpr unsigned writes = sum::volumeSum;
    template <int D, bool PER>
    static void add(const MixtureWater<D>&, const MixtureSoilSource<D>& n, std::uint32_t j,
                    const MixturePairGeometry<D>& g, const MixtureConstants<D, PER>&,
                    MixtureSums<D>& acc) {
        acc.soilVolume += n.m[j] / n.rho[j] * g.w;
    }
};

} // namespace tfsph::term
