// Infinite slope: a cohesionless Drucker-Prager layer (the Bui et al. 2008 material of the
// granular collapse: theta 19.8 deg, psi 0, plane-strain fit) 0.05 m thick on a rough floor,
// periodic along the slope, under gravity tilted by the slope angle beta.
// Reference: in steady simple shear the non-associated (psi = 0) flow keeps the deviator
// parallel to the strain rate, so on planes parallel to the floor tau / sigma_n = 3 alpha =
// tan(theta) / sqrt(1 + 4/3 tan^2 theta) = 0.332 (18.4 deg) (Eqs. 10, 12-13). Below that angle
// the layer must come to rest; above it, it slides no faster than a rigid block on a Coulomb
// plane, a = g (sin beta - 3 alpha cos beta).
// Metrics: beta = 16 deg: max |v| < 1e-3 m/s at t = 0.5 s. beta = 24 deg: the mean velocity
// along the slope at t = 0.5 s within [0.5, 1.1] of a t (measured 0.72: the shear across the
// layer and the artificial viscosity take the rest). A weaker friction fails the first check or
// the upper bound, a stronger one the lower bound.

#include "io/Case.h"
#include "solvers/Scene.h"

#include <gtest/gtest.h>

#include "TestSupport.h"

#include <cmath>

using namespace tfsph;

namespace {

constexpr double kG = 9.81, kTheta = 19.8 * M_PI / 180.0, kEnd = 0.5;

std::string slopeCase(double betaDeg) {
    const std::string dir = test::scratchDir(fmt::format("infiniteSlope{}", betaDeg));
    const double beta = betaDeg * M_PI / 180.0;
    test::writeFile(dir, "system/controlDict",
                    "application: tfsphSolver\nendTime: 0.5\nwriteInterval: 0.5\n");
    test::writeFile(dir, "system/sphSchemes",
                    "kernel: {type: WendlandC2}\nhdx: 1.5\ntimeIntegration: {type: Symplectic}\n"
                    "phases:\n  soil:\n    artificialViscosity: {type: Monaghan, alpha: 0.1}\n");
    test::writeFile(dir, "constant/phaseProperties",
                    fmt::format("gravity: [{}, {}]\nphases:\n  soil:\n    material: elastoPlastic\n"
                                "    rho0: 2040\n    law: {{type: "
                                "DruckerPragerNonAssociated, E: 5.84e6, nu: 0.3, frictionAngle: "
                                "19.8, cohesion: 0, dilatancyAngle: 0}}\n",
                                kG * std::sin(beta), -kG * std::cos(beta)));
    test::writeFile(dir, "constant/geometry",
                    "dimension: 2\nparticleSpacing: 0.005\ndomain: {min: [0, -0.05], max: [0.2, "
                    "0.15]}\nblocks:\n  - {name: layer, phase: soil, shape: box, min: [0, 0], max: "
                    "[0.2, 0.05]}\nwalls:\n  - {name: floor, shape: box, min: [0, -0.02], max: "
                    "[0.2, 0]}\n");
    test::writeFile(dir, "constant/boundaryConditions",
                    "periodic: [x]\nfloor: {type: dynamic, noSlip: true}\n");
    return dir;
}

struct SlopeState {
    double meanVelocity, maxSpeed;
};

SlopeState runSlope(double betaDeg) {
    Case c(slopeCase(betaDeg));
    Scene<2> s(c);
    double t = 0;
    while (t < kEnd) t += s.advance(kEnd - t);
    SlopeState out{0, 0};
    const auto& v = s.phase().vector("velocity");
    for (const auto& vi : v) {
        out.meanVelocity += vi[0] / static_cast<double>(v.size());
        out.maxSpeed = std::max(out.maxSpeed, vi.norm());
    }
    return out;
}

double slidingFriction() {
    const double t = std::tan(kTheta);
    return t / std::sqrt(1.0 + 4.0 / 3.0 * t * t);
}

TEST(InfiniteSlope, RestsBelowTheFrictionAngle) {
    const SlopeState s = runSlope(16);
    std::printf("beta 16 deg (limit %.2f deg): max |v| %.3g m/s at t = %g s\n",
                std::atan(slidingFriction()) * 180 / M_PI, s.maxSpeed, kEnd);
    EXPECT_LT(s.maxSpeed, 1e-3);
}

TEST(InfiniteSlope, SlidesAboveItNoFasterThanACoulombBlock) {
    const double beta = 24 * M_PI / 180.0;
    const double bound = kG * (std::sin(beta) - slidingFriction() * std::cos(beta)) * kEnd;
    const SlopeState s = runSlope(24);
    std::printf("beta 24 deg: mean velocity %.4g m/s at t = %g s, rigid Coulomb block %.4g m/s "
                "(ratio %.3f)\n",
                s.meanVelocity, kEnd, bound, s.meanVelocity / bound);
    EXPECT_GE(s.meanVelocity, 0.5 * bound);
    EXPECT_LE(s.meanVelocity, 1.1 * bound);
}

} // namespace
