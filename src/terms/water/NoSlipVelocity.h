#pragma once
#include "terms/water/WaterPair.h"

namespace tfsph::term {

/// The Shepard sums of a wall particle's no-slip velocity (Adami, Hu & Adams 2012):
/// sum_j W and sum_j W v_j over the water.
struct NoSlipVelocity {
    static constexpr const char* name = "no-slip velocity (Adami)";
    static constexpr unsigned reads = 0;
    static constexpr unsigned writes = sum::kernelSum;
    template <int D>
    static void add(const PairParticle<D>&, const PairFields<D>& n, std::uint32_t j,
                    const WaterPairGeometry& p, const PairConstants<D>&, WaterAccumulator<D>& acc) {
        acc.w += p.w;
        for (int d = 0; d < D; ++d) acc.vw[d] += p.w * n.v[d][j];
    }
};

} // namespace tfsph::term
