#pragma once
#include "terms/mixture/MixturePair.h"

#include <Eigen/Eigenvalues>

namespace tfsph::term {

/// The other phase's velocity at a particle, the value at it of the linear fit (weighted least
/// squares) to the other phase's velocities with the drag's weights (w_ia = V_a C_d,a W_ia at soil
/// particle i, w_aj = V_j W_aj at water particle a, whose C_d,a is one factor), over the other
/// phase and its images alone: each particle's slip for the drag's interpolated form (DarcyDrag),
/// s_i = v~_l(x_i) - v_i at soil particle i and s_a = v_a - v~_s(x_a) at water particle a.
struct DragSlipInterpolation {
    static constexpr const char* name = "the drag's slip (Eq. 4 interpolated)";
    static constexpr unsigned reads =
        column::mass | column::density | column::velocity | column::dragCoefficient;
    static constexpr unsigned writes = sum::kernelSum;
    template <int D, bool PER>
    static void add(const MixtureSoil<D>&, const MixtureWaterSource<D>& n, std::uint32_t a,
                    const MixturePairGeometry<D>& g, const MixtureConstants<D, PER>&,
                    MixtureSums<D>& acc) {
        accumulate<D>(n.m[a] / n.rho[a] * n.cd[a] * g.w, n.v[a], g.e, -1.0, acc);
    }
    template <int D, bool PER>
    static void add(const MixtureWater<D>&, const MixtureSoilSource<D>& n, std::uint32_t j,
                    const MixturePairGeometry<D>& g, const MixtureConstants<D, PER>&,
                    MixtureSums<D>& acc) {
        accumulate<D>(n.m[j] / n.rho[j] * g.w, n.v[j], g.e, 1.0, acc);
    }
    /// r = sign e: e runs from the water to the soil.
    template <int D>
    static void accumulate(double weight, const Vec<D>& v, const std::array<double, D>& e,
                           double sign, MixtureSums<D>& acc) {
        acc.slipWeight += weight;
        for (int d = 0; d < D; ++d) {
            const double wr = weight * (sign * e[d]);
            acc.slipVelocity[d] += weight * v[d];
            acc.slipOffset[d] += wr;
            for (int k = 0; k < D; ++k) {
                acc.slipOffset2[d][k] += wr * (sign * e[k]);
                acc.slipVelocityOffset[k][d] += wr * v[k];
            }
        }
    }
    /// The fit's value at the particle: the weighted mean less the fitted gradient times the
    /// neighbours' mean offset (exact for a linear field however the neighbours lie); the mean
    /// alone where they lie nearly on a line or a point (a kernel's edge, a lone neighbour):
    /// the offsets' covariance has a smallest eigenvalue below 1/20 of its largest or of their
    /// mean square distance per direction.
    template <int D> static Vec<D> atParticle(const MixtureSums<D>& acc) {
        using M = Eigen::Matrix<double, D, D>;
        const double w = acc.slipWeight;
        Vec<D> mean, offset;
        M cov, vr;
        for (int d = 0; d < D; ++d) {
            mean[d] = acc.slipVelocity[d] / w;
            offset[d] = acc.slipOffset[d] / w;
        }
        for (int d = 0; d < D; ++d)
            for (int k = 0; k < D; ++k) {
                cov(d, k) = acc.slipOffset2[d][k] / w - offset[d] * offset[k];
                vr(d, k) = acc.slipVelocityOffset[d][k] / w - mean[d] * offset[k];
            }
        Eigen::SelfAdjointEigenSolver<M> eig;
        eig.computeDirect(cov, Eigen::EigenvaluesOnly); // closed form for 2 x 2 and 3 x 3
        const auto& l = eig.eigenvalues();
        double spread = 0.0; // the neighbours' mean square distance per direction
        for (int d = 0; d < D; ++d) spread += acc.slipOffset2[d][d] / (w * D);
        if (!(l[0] > 0.05 * l[D - 1]) || !(l[0] > 0.05 * spread)) return mean;
        return mean - vr * cov.inverse() * offset;
    }
};

} // namespace tfsph::term
