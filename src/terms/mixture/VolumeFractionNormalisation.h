#pragma once
// Eq. 23 normalised by the soil's own kernel sum inside the mixture. The paper's sum
// A_a = sum_j V_j phi_j W_aj carries the lattice error of the kernel: on a lattice of spacing dx
// the kernel sum S(delta) at a point offset by delta from the lattice points is not constant
// (Wendland C2 at h = 1.5 dx: S(0) - S(dx/2) = 5.8e-3), so phi_l = 1 - A changes as the water
// flows through the soil's lattice, and the EOS turns that into pressure. Over the soil's volume
// sum B_a = sum_j V_j W_aj, which has the same lattice error, A / B is the Shepard interpolation
// of phi_s: flat for any kernel. At the mixture's edge B falls (half a kernel of soil: B ~ 1/2),
// and there the sum is taken over the reference S_ref, the smallest kernel sum of the full
// lattice, so that a half-covered water particle gets about half the soil and phi_l -> 1 away
// from it: phi_s,a = A_a / max(B_a, S_ref), continuous where B_a = S_ref. Its time derivative
// (Eq. 24 normalised) is (A' - phi_s B') / B inside and A' / S_ref at the edge.

#include "models/kernels/KernelTable.h"
#include "terms/mixture/MixturePair.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace tfsph {

struct VolumeFractionNormalisation {
    double reference; ///< S_ref

    /// phi_s at water particle a from its sums (SolidVolumeSummation, SoilVolumeSummation).
    template <int D> double solidFraction(const MixtureSums<D>& s) const {
        return s.solidVolume / std::max(s.soilVolume, reference);
    }
    /// d phi_l / dt at water particle a from its rate sums (VolumeFractionRate: -A', and
    /// SolidVolumeSummation, SoilVolumeSummation, SoilVolumeRate).
    template <int D> double liquidFractionRate(const MixtureSums<D>& s) const {
        if (s.soilVolume > reference)
            return (s.liquidFractionRate + s.solidVolume / s.soilVolume * s.soilVolumeRate) /
                   s.soilVolume;
        return s.liquidFractionRate / reference;
    }

    /// S_ref: the smallest kernel sum dx^dim sum_n W(|delta - n dx|) of the square (cubic)
    /// lattice of spacing dx over offsets delta in [0, dx/2]^dim, in steps of dx/16 (the
    /// lattice's symmetry gives the rest).
    static double latticeMinimum(const KernelTable& kernel, double dx, int dim) {
        constexpr int steps = 8;
        const int n = static_cast<int>(std::ceil(kernel.supportRadius() / dx)) + 1;
        const int side = 2 * n + 1;
        int offsets = 1, points = 1;
        for (int d = 0; d < dim; ++d) offsets *= steps + 1, points *= side;
        double out = std::numeric_limits<double>::infinity();
        for (int o = 0; o < offsets; ++o) {
            std::array<double, 3> delta{};
            for (int d = 0, r = o; d < dim; ++d, r /= steps + 1)
                delta[d] = 0.5 * dx * (r % (steps + 1)) / steps;
            double sum = 0.0;
            for (int p = 0; p < points; ++p) {
                double r2 = 0.0;
                for (int d = 0, r = p; d < dim; ++d, r /= side) {
                    const double c = (r % side - n) * dx - delta[d];
                    r2 += c * c;
                }
                double w = 0.0, f = 0.0;
                if (r2 < kernel.radius2()) kernel.eval(r2, w, f);
                sum += w;
            }
            out = std::min(out, sum * std::pow(dx, dim));
        }
        return out;
    }
};

} // namespace tfsph
