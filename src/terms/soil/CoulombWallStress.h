#pragma once
#include "terms/soil/SoilPair.h"

#include <algorithm>
#include <cmath>

namespace tfsph::term {

/// The stress divergence of Eq. 22 against a wall with Coulomb friction: dv_i/dt += m_w P .
/// grad_i W with the pair's stress P = sigma_i / rho_i^2 + sigma_w / rho_w^2 (sigma_w the wall's
/// Adami stress) whose shear traction on the wall's plane, tau = P n - (n.P.n) n (n the wall
/// particle's normal, into the soil), is bounded by mu max(-n.P.n, 0): beyond the bound, P loses
/// S(tau - tau_c), S(a) = n a^T + a n^T. Below it the wall is the rough wall of `none`; at
/// mu = 0 the pair carries no shear at all, neither the wall's half nor the soil particle's own
/// (which the symmetric sum would otherwise pass to any wall). A pair in tension (n.P.n > 0)
/// loses its normal part too: the contact holds no tension, which would otherwise let the
/// compressed pairs beside it carry more friction than mu times the net normal force.
struct CoulombWallStress {
    static constexpr const char* name = "stress divergence, Coulomb wall (Eq. 22)";
    static constexpr unsigned reads = column::mass | column::stress;
    static constexpr unsigned writes = sum::acceleration;
    template <int D, bool PER>
    static void add(const SoilParticle<D>& i, const WallNeighbours<D>& n, std::uint32_t j,
                    const SoilPairGeometry<D>& p, const SoilConstants<D, PER>&,
                    SoilAccumulator<D>& acc) {
        const Vec<D>& nj = n.normal[j];
        SoilMatrix<D> P = i.S + n.S[j];
        const Vec<D> traction = P * nj;
        const double normal = nj.dot(traction);
        const Vec<D> tau = traction - normal * nj;
        const double magnitude = tau.norm(), bound = n.friction * std::max(-normal, 0.0);
        if (magnitude > bound) {
            const Vec<D> excess = (1.0 - bound / magnitude) * tau;
            P -= nj * excess.transpose() + excess * nj.transpose();
        }
        if (normal > 0) P -= normal * (nj * nj.transpose()); // a contact pulls nothing
        const double mj = n.mass(j);
        for (int a = 0; a < D; ++a) {
            double s = 0.0;
            for (int b = 0; b < D; ++b) s += P(a, b) * p.gw[b];
            acc.a[a] += mj * s;
        }
    }
};

} // namespace tfsph::term
