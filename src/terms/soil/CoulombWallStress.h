#pragma once
#include "terms/soil/SoilPair.h"

#include <algorithm>
#include <cmath>

namespace tfsph::term {

/// The stress divergence of Eq. 22 against a wall with Coulomb friction, its normal part: the
/// pair's stress P = sigma_i / rho_i^2 + sigma_w / rho_w^2 (sigma_w the wall's Adami stress)
/// acts through its normal traction on the wall's plane alone, n.P.n (n the wall particle's
/// normal, into the soil), and holds no tension. The wall's dashpot zeta rho c v_n (v_n = n . v_iw;
/// at zeta = 1 the form of Lysmer's absorbing traction; on both sides of the pair as the
/// stresses) acts only while the soil leaves the wall (v_n > 0), as a hysteretic contact: the
/// rebound gives back less than the impact took, while the approach, and so a slow settling, is
/// the elastic contact's (a two-sided dashpot held settling particles at g h / (zeta c)):
/// dv_i/dt += m_w min(n.P.n + 2 zeta c max(v_n, 0) / rho_i, 0) (n . grad_i W) n.
/// The wall's shear is the contact's friction (coulombFriction), bounded by mu times the push
/// summed here: a particle alone on the floor, whose own stress carries no shear, is held by its
/// weight as a block is.
struct CoulombWallStress {
    static constexpr const char* name = "stress divergence, Coulomb wall (Eq. 22)";
    static constexpr unsigned reads = column::mass | column::stress;
    static constexpr unsigned writes = sum::acceleration | sum::wallContact;
    template <int D, bool PER>
    static void add(const SoilParticle<D>& i, const WallNeighbours<D>& n, std::uint32_t j,
                    const SoilPairGeometry<D>& p, const SoilConstants<D, PER>& k,
                    SoilAccumulator<D>& acc) {
        const Vec<D>& nj = n.normal[j];
        const SoilMatrix<D> P = i.S + n.S[j];
        double ng = 0.0, vn = 0.0;
        for (int d = 0; d < D; ++d) {
            ng += nj[d] * p.gw[d];
            vn += nj[d] * p.vij[d];
        }
        const double dashpot = 2.0 * n.normalDamping * k.c * std::max(vn, 0.0) / i.rho;
        const double normal = std::min(nj.dot(P * nj) + dashpot, 0.0); // a contact pulls nothing
        const double push = n.mass(j) * normal * ng;
        for (int d = 0; d < D; ++d) {
            acc.a[d] += push * nj[d];
            acc.push[d] += push * nj[d];
        }
        acc.frictionBound += n.friction * push;
    }
};

/// The Coulomb walls' friction on soil particle i, from its whole acceleration `a` (every term
/// and interaction), its velocity `slip` relative to the (fixed) walls, their normal `push` on it
/// and the bound mu |push|: the tangential acceleration that would stop the slip within h / c,
/// a_t + rate v_t (rate = c / h), is taken away up to the bound. While it sticks the slip relaxes
/// within h / c (a few steps, stable under the acoustic limit); while it slides the friction is
/// mu |push| against a_t + rate v_t, the slip's direction once the slip exceeds |a_t| / rate.
template <int D>
Vec<D> coulombFriction(const Vec<D>& a, const Vec<D>& slip, const Vec<D>& push, double bound,
                       double rate) {
    const double norm = push.norm();
    if (!(norm > 0.0) || !(bound > 0.0)) return Vec<D>::Zero();
    const Vec<D> n = push / norm;
    Vec<D> demand = a + rate * slip;
    demand -= n.dot(demand) * n;
    const double magnitude = demand.norm();
    return magnitude <= bound ? Vec<D>(-demand) : Vec<D>(-(bound / magnitude) * demand);
}

} // namespace tfsph::term
