#pragma once
// What the soil's terms (src/terms/soil) read and add to, in double precision (the stresses span
// orders of magnitude). A soil particle's neighbours are soil particles (SoilNeighbours) or the
// particles of a wall set (WallNeighbours: the Adami stress, a mirrored velocity, the mass and
// density rho0 dx^D and rho0); the terms read both through the same accessors.

#include "core/Types.h"
#include "models/kernels/KernelTable.h"
#include "solvers/PeriodicImage.h"
#include "terms/GatherLoop.h"
#include "terms/Term.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>

namespace tfsph {

template <int D> using SoilMatrix = Eigen::Matrix<double, D, D>;

/// Soil particle i as its terms read it.
template <int D> struct SoilParticle {
    Vec<D> x, v;
    double rho;
    SoilMatrix<D> S, R;          ///< sigma / rho^2 and the artificial stress term R
    std::array<double, 6> sigma; ///< the stress components (StressLayout), for the diffusion
};

/// The soil neighbours of a soil particle.
template <int D> struct SoilNeighbours {
    const Vec<D>*x, *v;
    const double *m, *rho;
    const SoilMatrix<D>*S, *R;
    std::array<const double*, 6> sigma;
    int components; ///< StressLayout<D>::count
    double mass(std::uint32_t j) const { return m[j]; }
    double density(std::uint32_t j) const { return rho[j]; }
    /// The velocity the velocity gradient differences against.
    const Vec<D>& gradientVelocity(std::uint32_t j) const { return v[j]; }
};

/// The particles of one wall set, as a soil particle's neighbours.
template <int D> struct WallNeighbours {
    const Vec<D>*x, *v, *vMirror;
    const SoilMatrix<D>* S;
    double wallMass, rho0;
    const Vec<D>* normal; ///< into the soil (a Coulomb wall's shear traction acts on that plane)
    double friction;      ///< a Coulomb wall's mu = tan(delta)
    double normalDamping; ///< a Coulomb wall's zeta (its dashpot, zeta rho c v_n)
    double mass(std::uint32_t) const { return wallMass; }
    double density(std::uint32_t) const { return rho0; }
    /// The wall's mirrored velocity: the soil shears against a no-slip wall and is only
    /// compressed by a free-slip one.
    const Vec<D>& gradientVelocity(std::uint32_t j) const { return vMirror[j]; }
};

/// Coefficients of the soil's terms.
template <int D, bool PER> struct SoilConstants {
    const KernelTable* kernel;
    PeriodicImage<D, PER> image;
    double R2, h, eta2;
    double alpha, beta, c; ///< artificial viscosity, with the soil's sound speed
    double w0;             ///< W(dx), the artificial stress's reference
    int exponent;          ///< of W / W(dx) in the artificial stress
    double diffusion;      ///< 2 delta h c of the stress diffusion
};

/// One pair (i, j): x_ij of the nearest image, r^2, W and F (both 0 beyond the support, where
/// `in` is 0), grad_i W = F x_ij, v_ij, v_ij . grad_i W and v_ij . x_ij.
template <int D> struct SoilPairGeometry {
    std::array<double, D> e, gw, vij;
    double r2, wk, F, in, vg, vr;
};

/// The geometry of the soil's loops (GatherLoop.h), in the same operations and order for soil
/// and wall neighbours. Always inlined: the loop that fuses the soil's terms is large enough for
/// the compiler to outline it otherwise (measured: the soil loop twice as slow).
template <int D, bool PER> struct SoilGeometry {
    template <class N>
    [[gnu::always_inline]] static SoilPairGeometry<D>
    of(const SoilParticle<D>& i, const N& n, std::uint32_t j, const SoilConstants<D, PER>& k) {
        SoilPairGeometry<D> p;
        const Vec<D>&xj = n.x[j], &vj = n.v[j];
        p.r2 = 0.0;
        for (int d = 0; d < D; ++d) {
            p.e[d] = k.image.component(i.x[d], xj[d], d);
            p.r2 += p.e[d] * p.e[d];
        }
        p.in = p.r2 < k.R2 ? 1.0 : 0.0;
        k.kernel->eval(p.r2 < k.R2 ? p.r2 : 0.0, p.wk, p.F);
        p.wk *= p.in;
        p.F *= p.in;
        p.vg = 0.0, p.vr = 0.0;
        for (int d = 0; d < D; ++d) {
            p.gw[d] = p.F * p.e[d];
            p.vij[d] = i.v[d] - vj[d];
            p.vg += p.vij[d] * p.gw[d];
            p.vr += p.vij[d] * p.e[d];
        }
        return p;
    }
};

/// The sums of one soil particle over its neighbours.
template <int D> struct SoilAccumulator {
    std::array<double, D> a{};
    std::array<std::array<double, D>, D> gradV{};
    std::array<std::array<double, D>, D> moment{}; ///< term::KernelMoment's B
    double drho = 0.0, mu = 0.0;                   ///< mu: max |h v.x / (r^2 + eta^2)| (time step)
    std::array<double, 6> dsigma{};                ///< the stress diffusion's rate
    /// Against Coulomb walls (term::CoulombWallStress): their normal push on the particle and mu
    /// times it, summed over the pairs.
    std::array<double, D> push{};
    double frictionBound = 0.0;
};

/// The fused loop of Terms over the `m` neighbours js (of `n`) of soil particle i.
template <int D, bool PER, class Terms, class N>
void soilNeighbours(const SoilParticle<D>& i, const N& n, const std::uint32_t* js, std::size_t m,
                    const SoilConstants<D, PER>& k, SoilAccumulator<D>& acc) {
    gather<Terms, SoilGeometry<D, PER>>(i, n, js, m, k, acc);
}

} // namespace tfsph
