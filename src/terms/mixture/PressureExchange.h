#pragma once
#include "terms/mixture/MixturePair.h"

namespace tfsph::term {

/// The exchange form of the buoyancy: soil particle i takes the share -phi_i V_i V_a W_ia
/// grad p_a / N_a of water particle a's own pressure force [N], and the water loses it, from one
/// expression (momentum conserved to round-off). Summed over the soil, the shares are the
/// water's phi_s grad p by Eq. 23 (N_a its normalisation, VolumeFractionNormalisation.h; 1 for
/// the paper's sum).
struct PressureExchange {
    static constexpr const char* name = "buoyancy, exchange form";
    static constexpr unsigned reads =
        column::mass | column::density | column::solidFraction | column::normaliser;
    static constexpr unsigned writes = sum::acceleration;
    template <int D, bool PER>
    static void add(const MixtureWater<D>& a, const MixtureSoilSource<D>& n, std::uint32_t j,
                    const MixturePairGeometry<D>& g, const MixtureConstants<D, PER>&,
                    MixtureSums<D>& acc) {
        const auto f = force(g, n.m[j] / n.rho[j], n.phi[j], a.volume, a.normaliser, a.gradP);
        for (int d = 0; d < D; ++d) acc.force[d] -= f[d];
    }
    template <int D, bool PER>
    static void add(const MixtureSoil<D>& i, const MixtureWaterSource<D>& n, std::uint32_t a,
                    const MixturePairGeometry<D>& g, const MixtureConstants<D, PER>&,
                    MixtureSums<D>& acc) {
        const auto f = force(g, i.volume, i.phi, n.m[a] / n.rho[a], n.normaliser[a], n.gradP[a]);
        for (int d = 0; d < D; ++d) acc.force[d] += f[d];
    }
    /// The share on the soil [N].
    template <int D>
    static std::array<double, D> force(const MixturePairGeometry<D>& g, double soilVolume,
                                       double phi, double waterVolume, double normaliser,
                                       const Vec<D>& gradP) {
        const double share = -(phi * soilVolume * waterVolume * normaliser) * g.w;
        std::array<double, D> out;
        for (int d = 0; d < D; ++d) out[d] = share * gradP[d];
        return out;
    }
};

} // namespace tfsph::term
