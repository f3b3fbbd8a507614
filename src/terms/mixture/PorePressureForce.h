#pragma once
#include "terms/mixture/MixturePair.h"

namespace tfsph::term {

/// The buoyancy of the soil (Eqs. 19-22): the pore-pressure force of water particle a on soil
/// particle i, -phi_i V_i V_a (p_a - p'_i) grad_i W_ia [N], with p'_i the pore pressure
/// interpolated at the soil particle (Eq. 20, the antisymmetric relative form of Eq. 21), or
/// p'_i = 0 (Eq. 19's naive absolute form).
struct PorePressureForce {
    static constexpr const char* name = "buoyancy, p' form (Eqs. 19-21)";
    static constexpr unsigned reads =
        column::mass | column::density | column::pressure | column::porePressure;
    static constexpr unsigned writes = sum::acceleration;
    template <int D, bool PER>
    static void add(const MixtureSoil<D>& i, const MixtureWaterSource<D>& n, std::uint32_t a,
                    const MixturePairGeometry<D>& g, const MixtureConstants<D, PER>&,
                    MixtureSums<D>& acc) {
        const double waterVolume = n.m[a] / n.rho[a];
        const double b = -(i.phi * i.volume * waterVolume) * (n.p[a] - i.porePressure) * g.f;
        for (int d = 0; d < D; ++d) acc.force[d] += b * g.e[d];
    }
};

/// Eq. 20: p'_i = sum_a V_a p_a W_ia over the water and the walls standing for it.
struct PorePressureInterpolation {
    static constexpr const char* name = "pore pressure p' (Eq. 20)";
    static constexpr unsigned reads = column::mass | column::density | column::pressure;
    static constexpr unsigned writes = sum::kernelSum;
    template <int D, bool PER>
    static void add(const MixtureSoil<D>&, const MixtureWaterSource<D>& n, std::uint32_t a,
                    const MixturePairGeometry<D>& g, const MixtureConstants<D, PER>&,
                    MixtureSums<D>& acc) {
        acc.interpolated += n.m[a] / n.rho[a] * n.p[a] * g.w;
    }
};

} // namespace tfsph::term
